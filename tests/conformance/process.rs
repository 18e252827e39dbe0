//! Compiling the C test programs and running them with a timeout.

use std::fs::File;
use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

/// The C compiler: `$CC` if set, else `cc`.
pub fn c_compiler() -> String {
    std::env::var("CC")
        .ok()
        .filter(|s| !s.trim().is_empty())
        .unwrap_or_else(|| "cc".to_string())
}

/// The libraries a program's `// LINK -lNAME ...` comment lines add to its Mesa build, in
/// order (`// LINK -lGLU` for a program using GLU: Mesa's libGLU is a separate library, while
/// libgl_lite provides GLU itself, so the gl_lite build needs nothing extra). Only `-l`
/// options naming a library are taken; other words are ignored.
pub fn link_libraries(src: &str) -> Vec<String> {
    let mut libs: Vec<String> = Vec::new();
    for line in src.lines() {
        let Some(body) = line.trim_start().strip_prefix("//") else {
            continue;
        };
        let Some(rest) = body.trim_start().strip_prefix("LINK") else {
            continue;
        };
        if !rest.starts_with(char::is_whitespace) {
            continue;
        }
        for word in rest.split_whitespace() {
            let name = word.strip_prefix("-l").unwrap_or("");
            let ok = !name.is_empty()
                && name
                    .chars()
                    .all(|c| c.is_ascii_alphanumeric() || "_.+-".contains(c));
            if ok && !libs.iter().any(|l| l == word) {
                libs.push(word.to_string());
            }
        }
    }
    libs
}

/// Runs the C compiler with `args`; on failure, the command line and the compiler's output.
pub fn compile(args: &[String]) -> Result<(), String> {
    let cc = c_compiler();
    let shown = format!("{cc} {}", args.join(" "));
    match Command::new(&cc).args(args).stdin(Stdio::null()).output() {
        Err(e) => Err(format!("could not start `{shown}`: {e}")),
        Ok(out) if out.status.success() => Ok(()),
        Ok(out) => Err(format!(
            "`{shown}` failed ({}):\n{}{}",
            out.status,
            String::from_utf8_lossy(&out.stdout),
            String::from_utf8_lossy(&out.stderr)
        )),
    }
}

/// How one run of a test program ended, when it did not succeed.
#[derive(Debug)]
pub enum RunError {
    Spawn(String),
    Timeout(Duration),
    Status { status: String, stderr: String },
}

impl std::fmt::Display for RunError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            RunError::Spawn(e) => write!(f, "could not start: {e}"),
            RunError::Timeout(t) => write!(f, "timed out after {} s (killed)", t.as_secs_f64()),
            RunError::Status { status, stderr } => {
                write!(f, "failed ({status})")?;
                if stderr.trim().is_empty() {
                    write!(f, ", no stderr output")
                } else {
                    write!(f, "; stderr:\n{}", stderr.trim_end())
                }
            }
        }
    }
}

/// One program invocation: `program args...` with environment changes, output sent to log files.
pub struct Run<'a> {
    pub program: &'a Path,
    pub args: Vec<String>,
    pub set_env: Vec<(&'static str, String)>,
    pub remove_env: Vec<&'static str>,
    pub log_prefix: PathBuf,
    pub timeout: Duration,
}

/// Most of a long stderr that is shown in a failure message.
const STDERR_SHOWN: usize = 4000;

impl Run<'_> {
    /// Runs to completion; stdout and stderr go to `<log_prefix>.stdout` / `<log_prefix>.stderr`.
    /// A run that exceeds the timeout is killed and is an error, as is a non-zero exit status.
    pub fn execute(&self) -> Result<(), RunError> {
        let log = |ext: &str| {
            let mut p = self.log_prefix.clone().into_os_string();
            p.push(ext);
            PathBuf::from(p)
        };
        let out_path = log(".stdout");
        let err_path = log(".stderr");
        let open = |p: &Path| {
            File::create(p).map_err(|e| RunError::Spawn(format!("{}: {e}", p.display())))
        };
        let stdout = open(&out_path)?;
        let stderr = open(&err_path)?;
        let mut cmd = Command::new(self.program);
        cmd.args(&self.args)
            .stdin(Stdio::null())
            .stdout(stdout)
            .stderr(stderr);
        for k in &self.remove_env {
            cmd.env_remove(k);
        }
        for (k, v) in &self.set_env {
            cmd.env(k, v);
        }
        let mut child = cmd
            .spawn()
            .map_err(|e| RunError::Spawn(format!("{}: {e}", self.program.display())))?;
        let start = Instant::now();
        let status = loop {
            match child.try_wait() {
                Ok(Some(status)) => break status,
                Ok(None) if start.elapsed() >= self.timeout => {
                    let _ = child.kill();
                    let _ = child.wait();
                    return Err(RunError::Timeout(self.timeout));
                }
                Ok(None) => std::thread::sleep(Duration::from_millis(10)),
                Err(e) => return Err(RunError::Spawn(format!("wait: {e}"))),
            }
        };
        if status.success() {
            return Ok(());
        }
        let text = std::fs::read(&err_path).unwrap_or_default();
        let text = String::from_utf8_lossy(&text);
        let stderr = if text.len() > STDERR_SHOWN {
            let mut cut = text.len() - STDERR_SHOWN;
            while !text.is_char_boundary(cut) {
                cut += 1;
            }
            format!("[... {} bytes cut ...]\n{}", cut, &text[cut..])
        } else {
            text.into_owned()
        };
        Err(RunError::Status {
            status: status.to_string(),
            stderr,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn link_directive() {
        let src = "// Tessellated polygons.\n// LINK -lGLU\n#include <GL/glu.h>\n";
        assert_eq!(link_libraries(src), vec!["-lGLU".to_string()]);
        // Several libraries, repeats, and words that are not -l options.
        let src = "  //  LINK -lGLU -lfoo_1.2 -lGLU\n// LINK -L/tmp -l x;rm\n// LINKED -lbar\n";
        assert_eq!(link_libraries(src), vec!["-lGLU", "-lfoo_1.2"]);
        assert!(link_libraries("int main(void) { return 0; } // -lGLU\n").is_empty());
    }
}
