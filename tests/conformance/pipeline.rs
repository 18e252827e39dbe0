//! The conformance pipeline: compile each C test program against gl_lite and against Mesa,
//! render it four ways, and compare the images pairwise.
//!
//! Renders (all written into `<out>/img/`):
//! - `X.llvmpipe.png`: Mesa OSMesa with `GALLIUM_DRIVER=llvmpipe`, the reference;
//! - `X.softpipe.png`: Mesa OSMesa with `GALLIUM_DRIVER=softpipe`, a second opinion;
//! - `X.gl_lite.png`: the program linked against libgl_lite.so and the project's headers;
//! - `X.preload.png`: the Mesa-linked binary run with `LD_PRELOAD=libgl_lite.so`.
//!
//! In self-check mode the gl_lite and preload renders are made by the Mesa binary under softpipe
//! instead, so that the harness itself can be exercised without the library.

use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::Mutex;
use std::time::{Duration, Instant};

use image::RgbaImage;

use crate::directives::{self, Directives};
use crate::metrics::{self, PairStats, Tolerance};
use crate::process::{self, Run};

/// What to run and where.
pub struct Config {
    /// Directory holding the `*.c` programs (subdirectories are not searched).
    pub programs_dir: PathBuf,
    /// The project's own headers (`include/`, holding `GL/gl.h` and `GL/osmesa.h`).
    pub include_dir: PathBuf,
    /// Directory of `libgl_lite.so`; not used in self-check mode.
    pub libdir: PathBuf,
    /// Output root: `bin/`, `img/`, `log/` and the reports go here.
    pub out_dir: PathBuf,
    pub selfcheck: bool,
    /// Time limit of one run of one program.
    pub timeout: Duration,
    pub workers: usize,
}

impl Config {
    pub fn bin_dir(&self) -> PathBuf {
        self.out_dir.join("bin")
    }
    pub fn img_dir(&self) -> PathBuf {
        self.out_dir.join("img")
    }
    pub fn log_dir(&self) -> PathBuf {
        self.out_dir.join("log")
    }
    pub fn library(&self) -> PathBuf {
        self.libdir.join("libgl_lite.so")
    }
}

/// One of the four renders of a program.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Variant {
    Llvmpipe,
    Softpipe,
    GlLite,
    Preload,
}

impl Variant {
    pub const ALL: [Variant; 4] = [
        Variant::Llvmpipe,
        Variant::Softpipe,
        Variant::GlLite,
        Variant::Preload,
    ];

    pub fn name(self) -> &'static str {
        match self {
            Variant::Llvmpipe => "llvmpipe",
            Variant::Softpipe => "softpipe",
            Variant::GlLite => "gl_lite",
            Variant::Preload => "preload",
        }
    }

    /// File name of this render of program `prog`, relative to the image directory.
    pub fn image_name(self, prog: &str) -> String {
        format!("{prog}.{}.png", self.name())
    }
}

/// File name of the amplified gl_lite-vs-llvmpipe difference image of `prog`.
pub fn diff_image_name(prog: &str) -> String {
    format!("{prog}.diff.png")
}

/// A compared pair of renders.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Pair {
    GlLiteVsLlvmpipe,
    PreloadVsLlvmpipe,
    GlLiteVsSoftpipe,
    /// Mesa's own spread, softpipe vs llvmpipe: reported for information, never checked.
    MesaSpread,
}

impl Pair {
    pub const ALL: [Pair; 4] = [
        Pair::GlLiteVsLlvmpipe,
        Pair::PreloadVsLlvmpipe,
        Pair::GlLiteVsSoftpipe,
        Pair::MesaSpread,
    ];

    pub fn variants(self) -> (Variant, Variant) {
        match self {
            Pair::GlLiteVsLlvmpipe => (Variant::GlLite, Variant::Llvmpipe),
            Pair::PreloadVsLlvmpipe => (Variant::Preload, Variant::Llvmpipe),
            Pair::GlLiteVsSoftpipe => (Variant::GlLite, Variant::Softpipe),
            Pair::MesaSpread => (Variant::Softpipe, Variant::Llvmpipe),
        }
    }

    pub fn label(self) -> String {
        let (a, b) = self.variants();
        format!("{} vs {}", a.name(), b.name())
    }
}

/// The tolerance a pair is checked against, or `None` for the informational Mesa spread.
///
/// - gl_lite/preload vs llvmpipe: [`Tolerance::LLVMPIPE`], or the program's `// TOLERANCE` line.
/// - gl_lite vs softpipe: [`Tolerance::SOFTPIPE`], widened where Mesa's own spread (softpipe vs
///   llvmpipe, `spread`) is larger to that spread plus the llvmpipe-pair tolerance. A gl_lite that
///   renders exactly like llvmpipe is as far from softpipe as llvmpipe is (for lines and quads
///   that can be a mean of 10), and one within its llvmpipe tolerance is at most that much further
///   (exactly so for mean and coverage, by the triangle inequality), so only a gl_lite that strays
///   from both Mesa drivers fails this pair.
/// - In self-check mode the "gl_lite" render is softpipe, so the llvmpipe pairs measure Mesa's own
///   spread and get at least [`Tolerance::SOFTPIPE`] (not the spread itself, which they would
///   trivially meet).
pub fn tolerance_for(
    pair: Pair,
    over: Option<Tolerance>,
    spread: Option<&PairStats>,
    selfcheck: bool,
) -> Option<Tolerance> {
    let llvmpipe = over.unwrap_or(Tolerance::LLVMPIPE);
    match pair {
        Pair::MesaSpread => None,
        Pair::GlLiteVsSoftpipe => Some(match spread {
            Some(s) => Tolerance::SOFTPIPE.loosest(llvmpipe.widened_by(s)),
            None => Tolerance::SOFTPIPE.loosest(llvmpipe),
        }),
        Pair::GlLiteVsLlvmpipe | Pair::PreloadVsLlvmpipe => Some(if selfcheck {
            Tolerance::SOFTPIPE.loosest(llvmpipe)
        } else {
            llvmpipe
        }),
    }
}

/// Result of comparing one pair.
#[derive(Clone, Debug)]
pub enum PairOutcome {
    Compared(PairStats),
    /// The two images could not be compared (different sizes).
    Incomparable(String),
    /// At least one of the two renders is missing; the reason is among the program's problems.
    NotRun,
}

#[derive(Clone, Debug)]
pub struct PairResult {
    pub pair: Pair,
    pub outcome: PairOutcome,
    pub tolerance: Option<Tolerance>,
    /// Exceeded limits with figures; empty when within tolerance or not compared.
    pub exceeded: Vec<String>,
}

impl PairResult {
    pub fn stats(&self) -> Option<&PairStats> {
        match &self.outcome {
            PairOutcome::Compared(s) => Some(s),
            _ => None,
        }
    }

    /// Informational pairs always pass; checked pairs pass when compared and within tolerance.
    pub fn passed(&self) -> bool {
        self.tolerance.is_none()
            || (matches!(self.outcome, PairOutcome::Compared(_)) && self.exceeded.is_empty())
    }

    /// What this pair contributes to the failure list.
    fn failure(&self) -> Option<String> {
        self.tolerance?;
        match &self.outcome {
            PairOutcome::Compared(s) if !self.exceeded.is_empty() => Some(format!(
                "{}: {} (max {}, mean {:.3}, >1 {:.3} %, >2 {:.3} %, PSNR {}, coverage {} px = {:.3} %)",
                self.pair.label(),
                self.exceeded.join(", "),
                s.max,
                s.mean,
                s.over1_pct,
                s.over2_pct,
                fmt_psnr(s.psnr),
                s.coverage,
                s.coverage_pct
            )),
            PairOutcome::Incomparable(e) => Some(format!("{}: {e}", self.pair.label())),
            _ => None,
        }
    }
}

/// PSNR in dB with two decimals, or `inf`.
pub fn fmt_psnr(p: f64) -> String {
    if p.is_infinite() {
        "inf".to_string()
    } else {
        format!("{p:.2}")
    }
}

/// Everything known about one program after the pipeline ran it.
#[derive(Clone, Debug)]
pub struct ProgramResult {
    pub name: String,
    pub directives: Directives,
    /// Compile errors, failed runs, malformed directives (without the program name).
    pub problems: Vec<String>,
    /// Renders that produced a readable image.
    pub rendered: Vec<Variant>,
    pub pairs: Vec<PairResult>,
    /// Whether `<img>/X.diff.png` was written.
    pub diff_written: bool,
    pub seconds: f64,
}

impl ProgramResult {
    pub fn pair(&self, p: Pair) -> &PairResult {
        self.pairs
            .iter()
            .find(|r| r.pair == p)
            .expect("every pair has a result")
    }

    pub fn passed(&self) -> bool {
        self.problems.is_empty() && self.pairs.iter().all(PairResult::passed)
    }

    /// Every reason this program fails (without the program name), problems first.
    pub fn failures(&self) -> Vec<String> {
        let mut out = self.problems.clone();
        out.extend(self.pairs.iter().filter_map(PairResult::failure));
        out
    }
}

/// The `*.c` files directly in `dir`, sorted by name, keeping those whose name contains `filter`.
pub fn discover(dir: &Path, filter: Option<&str>) -> Result<Vec<PathBuf>, String> {
    let entries =
        std::fs::read_dir(dir).map_err(|e| format!("cannot read {}: {e}", dir.display()))?;
    let mut out: Vec<PathBuf> = entries
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| p.is_file() && p.extension().is_some_and(|x| x == "c"))
        .filter(|p| filter.is_none_or(|f| program_name(p).contains(f)))
        .collect();
    out.sort();
    Ok(out)
}

/// The program name of a source file: its file stem.
pub fn program_name(src: &Path) -> String {
    src.file_stem()
        .map(|s| s.to_string_lossy().into_owned())
        .unwrap_or_default()
}

/// Runs every program in `sources` over `cfg.workers` threads; results in the order of `sources`.
pub fn run_all(cfg: &Config, sources: &[PathBuf]) -> Result<Vec<ProgramResult>, String> {
    for d in [cfg.bin_dir(), cfg.img_dir(), cfg.log_dir()] {
        std::fs::create_dir_all(&d).map_err(|e| format!("cannot create {}: {e}", d.display()))?;
    }
    let next = AtomicUsize::new(0);
    let slots: Vec<Mutex<Option<ProgramResult>>> =
        sources.iter().map(|_| Mutex::new(None)).collect();
    std::thread::scope(|s| {
        for _ in 0..cfg.workers.max(1) {
            s.spawn(|| loop {
                let i = next.fetch_add(1, Ordering::Relaxed);
                let Some(src) = sources.get(i) else { break };
                let r = run_program(cfg, src);
                eprintln!(
                    "conformance: {:<32} {} ({:.1} s)",
                    r.name,
                    if r.passed() { "ok" } else { "FAIL" },
                    r.seconds
                );
                *slots[i].lock().unwrap() = Some(r);
            });
        }
    });
    Ok(slots
        .into_iter()
        .map(|m| m.into_inner().unwrap().expect("every program was run"))
        .collect())
}

/// Compiles, renders and compares one program.
pub fn run_program(cfg: &Config, src: &Path) -> ProgramResult {
    let start = Instant::now();
    let name = program_name(src);
    let mut problems = Vec::new();
    let directives = match std::fs::read(src) {
        Ok(bytes) => directives::parse(&String::from_utf8_lossy(&bytes)),
        Err(e) => {
            problems.push(format!("cannot read {}: {e}", src.display()));
            directives::parse("")
        }
    };
    problems.extend(
        directives
            .errors
            .iter()
            .map(|e| format!("{}: {e}", src.display())),
    );

    // Compile.
    let mesa_bin = cfg.bin_dir().join(format!("{name}.mesa"));
    let gl_lite_bin = cfg.bin_dir().join(format!("{name}.gl_lite"));
    // `// LINK -lGLU` and the like: libraries the Mesa build needs beyond OSMesa.
    let link = std::fs::read_to_string(src)
        .map(|s| process::link_libraries(&s))
        .unwrap_or_default();
    let mesa_ok = compile_step(&mut problems, "Mesa", &mesa_bin, || {
        let mut args: Vec<String> = vec!["-O1".into(), src.display().to_string()];
        args.extend(link.iter().cloned());
        args.extend([
            "-lOSMesa".into(),
            "-lm".into(),
            "-o".into(),
            mesa_bin.display().to_string(),
        ]);
        args
    });
    let gl_lite_ok = !cfg.selfcheck
        && compile_step(&mut problems, "gl_lite", &gl_lite_bin, || {
            vec![
                "-O1".into(),
                format!("-I{}", cfg.include_dir.display()),
                src.display().to_string(),
                format!("-L{}", cfg.libdir.display()),
                // DT_RPATH rather than DT_RUNPATH: it is searched before LD_LIBRARY_PATH, which
                // `cargo test` points at `<profile>/` first, where a stale copy of the library
                // from an earlier `cargo build` may lie.
                "-Wl,--disable-new-dtags".into(),
                format!("-Wl,-rpath,{}", cfg.libdir.display()),
                "-lgl_lite".into(),
                "-lm".into(),
                "-o".into(),
                gl_lite_bin.display().to_string(),
            ]
        });

    // Render.
    let mut images: Vec<(Variant, RgbaImage)> = Vec::new();
    for v in Variant::ALL {
        let (bin, ok, driver, preload) = match (v, cfg.selfcheck) {
            (Variant::Llvmpipe, _) => (&mesa_bin, mesa_ok, "llvmpipe", false),
            (Variant::Softpipe, _) | (_, true) => (&mesa_bin, mesa_ok, "softpipe", false),
            (Variant::GlLite, false) => (&gl_lite_bin, gl_lite_ok, "llvmpipe", false),
            (Variant::Preload, false) => (&mesa_bin, mesa_ok, "llvmpipe", true),
        };
        let png = cfg.img_dir().join(v.image_name(&name));
        let _ = std::fs::remove_file(&png);
        if !ok {
            continue;
        }
        let mut set_env = vec![("GALLIUM_DRIVER", driver.to_string())];
        let mut remove_env = vec!["LP_NUM_THREADS"];
        if preload {
            set_env.push(("LD_PRELOAD", cfg.library().display().to_string()));
        } else {
            remove_env.push("LD_PRELOAD");
        }
        let run = Run {
            program: bin,
            args: vec![png.display().to_string()],
            set_env,
            remove_env,
            log_prefix: cfg.log_dir().join(format!("{name}.{}", v.name())),
            timeout: cfg.timeout,
        };
        let what = if cfg.selfcheck && matches!(v, Variant::GlLite | Variant::Preload) {
            format!("{} run (self-check: Mesa softpipe)", v.name())
        } else {
            format!("{} run", v.name())
        };
        if let Err(e) = run.execute() {
            problems.push(format!("{what} {e}"));
            continue;
        }
        match image::open(&png) {
            Ok(img) => images.push((v, img.to_rgba8())),
            Err(e) => problems.push(format!(
                "{what} exited 0 but its image {} is missing or unreadable: {e}",
                png.display()
            )),
        }
    }

    // Compare.
    let get = |v: Variant| images.iter().find(|(w, _)| *w == v).map(|(_, i)| i);
    let over = directives.tolerance.as_ref().map(|t| t.tolerance);
    let compare = |pair: Pair| {
        let (a, b) = pair.variants();
        match (get(a), get(b)) {
            (Some(ia), Some(ib)) => match metrics::compare(ia, ib, directives.background) {
                Ok(s) => PairOutcome::Compared(s),
                Err(e) => PairOutcome::Incomparable(e),
            },
            _ => PairOutcome::NotRun,
        }
    };
    let spread = match compare(Pair::MesaSpread) {
        PairOutcome::Compared(s) => Some(s),
        _ => None,
    };
    let pairs = Pair::ALL
        .iter()
        .map(|&pair| {
            let tolerance = tolerance_for(pair, over, spread.as_ref(), cfg.selfcheck);
            let outcome = compare(pair);
            let exceeded = match (&outcome, &tolerance) {
                (PairOutcome::Compared(s), Some(t)) => t.exceeded_by(s),
                _ => Vec::new(),
            };
            PairResult {
                pair,
                outcome,
                tolerance,
                exceeded,
            }
        })
        .collect();

    // Amplified difference image of gl_lite vs llvmpipe.
    let diff_path = cfg.img_dir().join(diff_image_name(&name));
    let _ = std::fs::remove_file(&diff_path);
    let mut diff_written = false;
    if let (Some(a), Some(b)) = (get(Variant::GlLite), get(Variant::Llvmpipe)) {
        if a.dimensions() == b.dimensions() {
            match metrics::amplified_diff(a, b).save(&diff_path) {
                Ok(()) => diff_written = true,
                Err(e) => problems.push(format!("cannot write {}: {e}", diff_path.display())),
            }
        }
    }

    ProgramResult {
        name,
        rendered: images.iter().map(|(v, _)| *v).collect(),
        directives,
        problems,
        pairs,
        diff_written,
        seconds: start.elapsed().as_secs_f64(),
    }
}

/// Compiles one binary; a failure is recorded in `problems`. Returns whether it succeeded.
fn compile_step(
    problems: &mut Vec<String>,
    what: &str,
    bin: &Path,
    args: impl FnOnce() -> Vec<String>,
) -> bool {
    let _ = std::fs::remove_file(bin);
    match process::compile(&args()) {
        Ok(()) => true,
        Err(e) => {
            problems.push(format!("{what} build failed: {e}"));
            false
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn spread(mean: f64, over2_pct: f64, coverage_pct: f64) -> PairStats {
        PairStats {
            width: 1,
            height: 1,
            max: 255,
            mean,
            over1_pct: over2_pct,
            over2_pct,
            psnr: 20.0,
            coverage: 1,
            coverage_pct,
        }
    }

    #[test]
    fn llvmpipe_pairs_use_the_default_or_the_override() {
        let o = Tolerance {
            mean: 2.0,
            over2_pct: 0.1,
            coverage_pct: 0.01,
        };
        for p in [Pair::GlLiteVsLlvmpipe, Pair::PreloadVsLlvmpipe] {
            assert_eq!(
                tolerance_for(p, None, None, false),
                Some(Tolerance::LLVMPIPE)
            );
            assert_eq!(tolerance_for(p, Some(o), None, false), Some(o));
            // The spread does not affect the llvmpipe pairs.
            let s = spread(9.0, 9.0, 9.0);
            assert_eq!(tolerance_for(p, Some(o), Some(&s), false), Some(o));
            assert_eq!(
                tolerance_for(p, None, None, true),
                Some(Tolerance::SOFTPIPE)
            );
        }
        assert_eq!(tolerance_for(Pair::MesaSpread, Some(o), None, false), None);
    }

    #[test]
    fn softpipe_pair_widens_to_mesa_spread_plus_llvmpipe_tolerance() {
        let p = Pair::GlLiteVsSoftpipe;
        assert_eq!(
            tolerance_for(p, None, None, false),
            Some(Tolerance::SOFTPIPE)
        );
        // A small spread keeps the stated default.
        let small = spread(0.01, 0.01, 0.0);
        assert_eq!(
            tolerance_for(p, None, Some(&small), false),
            Some(Tolerance::SOFTPIPE)
        );
        // A large spread widens each limit to spread + llvmpipe tolerance.
        let large = spread(10.0, 20.0, 0.1);
        assert_eq!(
            tolerance_for(p, None, Some(&large), false),
            Some(Tolerance {
                mean: 10.5,
                over2_pct: 20.2,
                coverage_pct: Tolerance::SOFTPIPE.coverage_pct,
            })
        );
    }
}
