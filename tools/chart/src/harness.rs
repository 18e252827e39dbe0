//! Building the scene programs against gl_lite and against Mesa, and running them: the approach
//! of the conformance harness (`tests/conformance/pipeline.rs`, `tests/glut.rs`), whose process
//! helpers this crate includes.

use std::path::{Path, PathBuf};
use std::process::{Child, Command, Stdio};
use std::time::{Duration, Instant};

use crate::process::{self, Run};
use crate::scenes::{Method, Program};

/// Time limit of one run of one scene program.
pub const RUN_TIMEOUT: Duration = Duration::from_secs(120);

/// Where things are.
#[derive(Clone, Debug)]
pub struct Paths {
    /// The repository root (holding `include/`).
    pub root: PathBuf,
    /// Directory of the `libgl_lite.so` under test.
    pub libdir: PathBuf,
    /// `target/chart/`.
    pub out: PathBuf,
}

impl Paths {
    pub fn scenes_dir(&self) -> PathBuf {
        self.root.join("tools/chart/scenes")
    }
    pub fn bin(&self) -> PathBuf {
        self.out.join("bin")
    }
    pub fn img(&self) -> PathBuf {
        self.out.join("img")
    }
    pub fn log(&self) -> PathBuf {
        self.out.join("log")
    }

    /// Finds the library next to the running executable: `target/<profile>/deps/` (what cargo
    /// has just built, preferred) or `target/<profile>/`; the output goes to `target/<out_name>/`.
    pub fn discover(out_name: &str) -> Result<Paths, String> {
        let exe = std::env::current_exe().map_err(|e| format!("current_exe: {e}"))?;
        let mut dir = exe
            .parent()
            .ok_or("executable has no directory")?
            .to_path_buf();
        if dir.file_name().is_some_and(|n| n == "deps") {
            dir.pop();
        }
        let libdir = [dir.join("deps"), dir.clone()]
            .into_iter()
            .find(|d| d.join("libgl_lite.so").is_file())
            .ok_or_else(|| {
                format!(
                    "libgl_lite.so not found in {0}/deps/ or {0}/: run `cargo run --release -p chart`, \
                     which builds it",
                    dir.display()
                )
            })?;
        let target = dir.parent().unwrap_or(&dir).to_path_buf();
        let root = PathBuf::from(env!("CARGO_MANIFEST_DIR"))
            .join("../..")
            .canonicalize()
            .map_err(|e| format!("repository root: {e}"))?;
        let paths = Paths {
            root,
            libdir,
            out: target.join(out_name),
        };
        for d in [paths.bin(), paths.img(), paths.log()] {
            std::fs::create_dir_all(&d).map_err(|e| format!("{}: {e}", d.display()))?;
        }
        Ok(paths)
    }
}

/// Checks that Mesa's OSMesa can be compiled and linked against.
pub fn check_osmesa(paths: &Paths) -> Result<(), String> {
    let src = paths.bin().join("osmesa_probe.c");
    std::fs::write(
        &src,
        "#include <GL/osmesa.h>\nint main(void) { return OSMesaGetCurrentContext() != 0; }\n",
    )
    .map_err(|e| format!("{}: {e}", src.display()))?;
    process::compile(&[
        src.display().to_string(),
        "-lOSMesa".into(),
        "-o".into(),
        paths.bin().join("osmesa_probe").display().to_string(),
    ])
    .map_err(|e| {
        format!("OSMesa is not usable ({e}); install it with apt-get install -y libosmesa6-dev")
    })
}

/// The binary of `program` for gl_lite (`mesa` false) or for Mesa.
pub fn binary(paths: &Paths, program: Program, mesa: bool) -> PathBuf {
    let side = if mesa { "mesa" } else { "gl_lite" };
    paths.bin().join(format!("{}.{side}", program.name()))
}

/// Compiles `program` against the project's headers and libgl_lite (DT_RPATH to the library
/// under test, which wins over any `LD_LIBRARY_PATH`), or against Mesa's headers and libraries.
pub fn build(paths: &Paths, program: Program, mesa: bool) -> Result<PathBuf, String> {
    let bin = binary(paths, program, mesa);
    let src = paths.scenes_dir().join(format!("{}.c", program.name()));
    let mut args: Vec<String> = vec![
        "-O2".into(),
        "-Wall".into(),
        format!("-I{}", paths.scenes_dir().display()),
    ];
    if mesa {
        args.push(src.display().to_string());
        if program.is_glut() {
            args.extend(["-lglut".into(), "-lGLU".into(), "-lGL".into()]);
        } else {
            if program.needs_glu() {
                args.push("-lGLU".into());
            }
            args.push("-lOSMesa".into());
        }
    } else {
        args.push(format!("-I{}", paths.root.join("include").display()));
        args.push(src.display().to_string());
        args.extend([
            format!("-L{}", paths.libdir.display()),
            "-Wl,--disable-new-dtags".into(),
            format!("-Wl,-rpath,{}", paths.libdir.display()),
            "-lgl_lite".into(),
        ]);
    }
    args.extend(["-lm".into(), "-o".into(), bin.display().to_string()]);
    process::compile(&args)?;
    Ok(bin)
}

/// An Xvfb server this tool started, stopped (by its own child handle) when dropped.
pub struct Xvfb {
    child: Child,
    pub display: String,
}

impl Xvfb {
    /// Starts `Xvfb :N` on the first free display number from 90, waiting for its socket.
    pub fn start() -> Result<Xvfb, String> {
        let n = (90..190)
            .find(|n| {
                !Path::new(&format!("/tmp/.X11-unix/X{n}")).exists()
                    && !Path::new(&format!("/tmp/.X{n}-lock")).exists()
            })
            .ok_or("no free X display number in 90..190")?;
        let display = format!(":{n}");
        let mut child = Command::new("Xvfb")
            .args([
                display.as_str(),
                "-screen",
                "0",
                "1024x768x24",
                "-nolisten",
                "tcp",
            ])
            .stdin(Stdio::null())
            .stdout(Stdio::null())
            .stderr(Stdio::null())
            .spawn()
            .map_err(|e| format!("cannot start Xvfb (apt-get install -y xvfb): {e}"))?;
        let socket = PathBuf::from(format!("/tmp/.X11-unix/X{n}"));
        let start = Instant::now();
        while !socket.exists() {
            if let Ok(Some(status)) = child.try_wait() {
                return Err(format!("Xvfb {display} exited at start ({status})"));
            }
            if start.elapsed() > Duration::from_secs(10) {
                let _ = child.kill();
                let _ = child.wait();
                return Err(format!("Xvfb {display} did not come up within 10 s"));
            }
            std::thread::sleep(Duration::from_millis(50));
        }
        Ok(Xvfb { child, display })
    }
}

impl Drop for Xvfb {
    /// SIGTERM first (so that Xvfb removes its lock file and socket), SIGKILL after 5 s.
    fn drop(&mut self) {
        let _ = Command::new("kill")
            .args(["-TERM", &self.child.id().to_string()])
            .stdout(Stdio::null())
            .stderr(Stdio::null())
            .status();
        let start = Instant::now();
        while start.elapsed() < Duration::from_secs(5) {
            if let Ok(Some(_)) = self.child.try_wait() {
                return;
            }
            std::thread::sleep(Duration::from_millis(20));
        }
        let _ = self.child.kill();
        let _ = self.child.wait();
    }
}

/// Variables of gl_lite's headless GLUT that would change what a scene program renders.
const GL_LITE_VARS: [&str; 6] = [
    "GL_LITE_OUTPUT",
    "GL_LITE_FRAMES",
    "GL_LITE_KEYS",
    "GL_LITE_SIZE",
    "GL_LITE_REF_OUTPUT",
    "GL_LITE_DEBUG",
];

/// One timed run: `bin SIZE FRAMES OUT [SLICES]` with `method`'s environment. Returns the
/// program's ms per frame.
#[allow(clippy::too_many_arguments)]
pub fn run_once(
    paths: &Paths,
    bin: &Path,
    method: Method,
    glut: bool,
    display: Option<&str>,
    size: u32,
    frames: u32,
    slices: Option<u32>,
    out: &Path,
    log_stem: &str,
) -> Result<f64, String> {
    let mut args = vec![
        size.to_string(),
        frames.to_string(),
        out.display().to_string(),
    ];
    if let Some(s) = slices {
        args.push(s.to_string());
    }
    let mut set_env: Vec<(&'static str, String)> = Vec::new();
    let mut remove_env: Vec<&'static str> = vec!["LD_PRELOAD", "LP_NUM_THREADS"];
    remove_env.extend(GL_LITE_VARS);
    match method {
        Method::Llvmpipe | Method::Softpipe => {
            set_env.push(("GALLIUM_DRIVER", method.name().to_string()));
            remove_env.push("GL_LITE_LIGHTING");
            if glut {
                let d = display.ok_or("no X display for the Mesa GLUT run")?;
                set_env.push(("DISPLAY", d.to_string()));
                set_env.push(("LIBGL_ALWAYS_SOFTWARE", "1".into()));
            }
        }
        _ => {
            set_env.push(("GL_LITE_LIGHTING", method.name().to_string()));
            remove_env.extend(["DISPLAY", "WAYLAND_DISPLAY"]);
        }
    }
    let _ = std::fs::remove_file(out);
    let log_prefix = paths.log().join(log_stem);
    Run {
        program: bin,
        args,
        set_env,
        remove_env,
        log_prefix: log_prefix.clone(),
        timeout: RUN_TIMEOUT,
    }
    .execute()
    .map_err(|e| format!("{} {log_stem}: {e}", bin.display()))?;
    let mut stdout = log_prefix.into_os_string();
    stdout.push(".stdout");
    let text = std::fs::read_to_string(&stdout).unwrap_or_default();
    parse_ms(&text).ok_or_else(|| format!("{log_stem}: no `ms_per_frame` line in its output"))
}

/// The value of the `ms_per_frame X` line a scene program prints.
pub fn parse_ms(stdout: &str) -> Option<f64> {
    stdout
        .lines()
        .filter_map(|l| l.trim().strip_prefix("ms_per_frame "))
        .filter_map(|v| v.trim().parse::<f64>().ok())
        .find(|v| v.is_finite() && *v >= 0.0)
}

/// The median of a non-empty list.
pub fn median(v: &[f64]) -> f64 {
    let mut s = v.to_vec();
    s.sort_by(f64::total_cmp);
    let n = s.len();
    if n % 2 == 1 {
        s[n / 2]
    } else {
        (s[n / 2 - 1] + s[n / 2]) / 2.0
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ms_line_and_median() {
        assert_eq!(parse_ms("hello\nms_per_frame 1.25\n"), Some(1.25));
        assert_eq!(parse_ms("ms_per_frame nan\nms_per_frame -1\n"), None);
        assert_eq!(parse_ms(""), None);
        assert_eq!(median(&[3.0, 1.0, 2.0]), 2.0);
        assert_eq!(median(&[4.0, 1.0, 2.0, 3.0]), 2.5);
    }
}
