//! Differential conformance test: every C program in `c-tests/` is rendered by gl_lite (linked
//! directly, and by `LD_PRELOAD` into the Mesa-linked binary) and by Mesa's OSMesa (llvmpipe, the
//! reference, and softpipe), and the images are compared against stated tolerances.
//!
//! Run: `cargo test --release --test conformance`. Output in `target/conformance/`:
//! `index.html` (pictures and figures), `summary.md` (table, also printed), `img/`, `bin/`, `log/`.
//!
//! The library tested is `target/<profile>/deps/libgl_lite.so`, the copy `cargo test` has just
//! built (cargo copies it up to `target/<profile>/` only on `cargo build`, so that copy may be
//! stale); `target/<profile>/libgl_lite.so` is the fallback. Programs linked against it get a
//! DT_RPATH to that directory, which wins over cargo's `LD_LIBRARY_PATH`.
//!
//! Environment:
//! - `GL_LITE_CONFORMANCE_FILTER=substring`: only programs whose name contains it.
//! - `GL_LITE_CONFORMANCE_DIR=path`: take the programs from there instead of `c-tests/`.
//! - `GL_LITE_CONFORMANCE_SELFCHECK=1`: the "gl_lite" and "preload" renders are made by the Mesa
//!   binary under softpipe, so the harness runs without the library (for developing the harness).
//! - `GL_LITE_WRITE_DOCS=1`: also copy `summary.md` to `docs/conformance.md` (full, real runs only).
//! - `CI=true`: a missing OSMesa is a failure instead of a warning, and self-check mode is refused.
//!
//! Without OSMesa (`apt-get install -y libosmesa6-dev`) the comparison cannot run: outside CI the
//! test then prints a loud warning and passes without comparing; under CI it fails.

#[path = "conformance/directives.rs"]
mod directives;
#[path = "conformance/metrics.rs"]
mod metrics;
#[path = "conformance/pipeline.rs"]
mod pipeline;
#[path = "conformance/process.rs"]
mod process;
#[path = "conformance/report.rs"]
mod report;
#[path = "conformance/selfcheck.rs"]
mod selfcheck;

use std::io::Write;
use std::path::{Path, PathBuf};
use std::sync::Mutex;
use std::time::Duration;

use pipeline::{Config, Pair, PairOutcome, ProgramResult, Variant};

/// Time limit for one run of one program.
const RUN_TIMEOUT: Duration = Duration::from_secs(60);
/// Worker threads (the machine has 2 cores).
const WORKERS: usize = 2;

/// Keeps the real run and the harness self-check from competing for the two cores.
static PIPELINE_LOCK: Mutex<()> = Mutex::new(());

fn env_is(key: &str, value: &str) -> bool {
    std::env::var(key).is_ok_and(|v| v == value)
}

/// Writes to the real stdout/stderr, past the test harness's output capture.
fn say(to_stderr: bool, text: &str) {
    if to_stderr {
        let _ = std::io::stderr().write_all(text.as_bytes());
    } else {
        let mut out = std::io::stdout();
        let _ = out.write_all(text.as_bytes());
        let _ = out.flush();
    }
}

/// `target/<profile>/`: the directory of the test executable's parent (`.../deps/conformance-*`).
fn profile_dir() -> PathBuf {
    let exe = std::env::current_exe().expect("current_exe");
    exe.parent()
        .and_then(Path::parent)
        .expect("test executable lives in <target>/<profile>/deps/")
        .to_path_buf()
}

/// The directory holding the libgl_lite.so to test. `cargo test` builds the library's cdylib into
/// `<profile>/deps/` next to the test executable but copies it up to `<profile>/` only on
/// `cargo build`, so a `<profile>/libgl_lite.so` may be missing or older than the sources: the
/// copy in `deps/` (built for this very test run) is preferred, `<profile>/` is the fallback.
fn library_dir() -> Option<PathBuf> {
    let profile = profile_dir();
    [profile.join("deps"), profile]
        .into_iter()
        .find(|d| d.join("libgl_lite.so").is_file())
}

/// Checks that Mesa's OSMesa header is installed and that a program can link against it.
fn check_osmesa(work: &Path) -> Result<(), String> {
    let header = Path::new("/usr/include/GL/osmesa.h");
    if !header.is_file() {
        return Err(format!("{} is missing", header.display()));
    }
    std::fs::create_dir_all(work).map_err(|e| format!("cannot create {}: {e}", work.display()))?;
    let src = work.join("osmesa_probe.c");
    let bin = work.join("osmesa_probe");
    std::fs::write(
        &src,
        "#include <GL/osmesa.h>\nint main(void) { return OSMesaGetCurrentContext() != 0; }\n",
    )
    .map_err(|e| format!("cannot write {}: {e}", src.display()))?;
    process::compile(&[
        src.display().to_string(),
        "-lOSMesa".into(),
        "-o".into(),
        bin.display().to_string(),
    ])
    .map_err(|e| format!("cannot link a program with -lOSMesa: {e}"))
}

/// Returns true when the test may go on; handles a missing OSMesa by CI's rules.
fn osmesa_available(work: &Path) -> bool {
    let Err(e) = check_osmesa(work) else {
        return true;
    };
    let msg = format!(
        "OSMesa (Mesa's offscreen GL, the conformance reference) is not usable: {e}\n\
         Install it with: apt-get install -y libosmesa6-dev\n"
    );
    if env_is("CI", "true") {
        panic!("{msg}Under CI the conformance test never skips.");
    }
    say(
        true,
        &format!(
            "\n{bar}\nWARNING: conformance test NOT RUN, nothing was compared.\n{msg}{bar}\n\n",
            bar = "!".repeat(78)
        ),
    );
    false
}

/// Writes `index.html` and `summary.md` into the output directory; returns the summary.
fn write_reports(out_dir: &Path, results: &[ProgramResult], selfcheck: bool) -> String {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let summary = report::summary_markdown(results, selfcheck, root);
    let html = report::index_html(results, selfcheck);
    for (file, text) in [("summary.md", &summary), ("index.html", &html)] {
        let p = out_dir.join(file);
        std::fs::write(&p, text).unwrap_or_else(|e| panic!("cannot write {}: {e}", p.display()));
    }
    summary
}

#[test]
fn conformance() {
    let _guard = PIPELINE_LOCK.lock().unwrap_or_else(|e| e.into_inner());
    let selfcheck = env_is("GL_LITE_CONFORMANCE_SELFCHECK", "1");
    assert!(
        !(selfcheck && env_is("CI", "true")),
        "GL_LITE_CONFORMANCE_SELFCHECK=1 replaces gl_lite by Mesa softpipe (for developing the \
         harness); under CI the real comparison must run"
    );
    let root = PathBuf::from(env!("CARGO_MANIFEST_DIR"));
    let profile = profile_dir();
    let out_dir = profile.parent().unwrap_or(&profile).join("conformance");

    let libdir = match (library_dir(), selfcheck) {
        (Some(d), _) => d,
        (None, true) => profile.clone(),
        (None, false) => panic!(
            "libgl_lite.so not found in {0}/deps/ or {0}/: the conformance test needs the built \
             library. Build it with `cargo build --release` (cargo test builds it too) and run \
             `cargo test --release --test conformance`.",
            profile.display()
        ),
    };
    if !selfcheck {
        say(
            true,
            &format!(
                "conformance: testing {}\n",
                libdir.join("libgl_lite.so").display()
            ),
        );
    }
    if !osmesa_available(&out_dir.join("bin")) {
        return;
    }

    let programs_dir = std::env::var_os("GL_LITE_CONFORMANCE_DIR")
        .map(PathBuf::from)
        .unwrap_or_else(|| root.join("c-tests"));
    let filter = std::env::var("GL_LITE_CONFORMANCE_FILTER")
        .ok()
        .filter(|f| !f.is_empty());
    let sources =
        pipeline::discover(&programs_dir, filter.as_deref()).unwrap_or_else(|e| panic!("{e}"));
    assert!(
        !sources.is_empty(),
        "no C test programs (*.c) in {}{}",
        programs_dir.display(),
        filter
            .as_ref()
            .map(|f| format!(" matching GL_LITE_CONFORMANCE_FILTER={f}"))
            .unwrap_or_default()
    );

    let cfg = Config {
        programs_dir,
        include_dir: root.join("include"),
        libdir,
        out_dir: out_dir.clone(),
        selfcheck,
        timeout: RUN_TIMEOUT,
        workers: WORKERS,
    };
    let results = pipeline::run_all(&cfg, &sources).unwrap_or_else(|e| panic!("{e}"));
    let summary = write_reports(&out_dir, &results, selfcheck);
    say(
        false,
        &format!(
            "\n{summary}\nReport: {}\n",
            out_dir.join("index.html").display()
        ),
    );

    if env_is("GL_LITE_WRITE_DOCS", "1") {
        if selfcheck || filter.is_some() {
            say(
                true,
                "GL_LITE_WRITE_DOCS ignored: docs/conformance.md is only written by a full run \
                 (no GL_LITE_CONFORMANCE_FILTER, no self-check).\n",
            );
        } else {
            let docs = root.join("docs");
            std::fs::create_dir_all(&docs).expect("create docs/");
            std::fs::write(docs.join("conformance.md"), &summary)
                .expect("write docs/conformance.md");
            say(true, "Wrote docs/conformance.md\n");
        }
    }

    let failing: Vec<String> = results
        .iter()
        .filter(|r| !r.passed())
        .map(|r| format!("{}:\n  {}", r.name, r.failures().join("\n  ")))
        .collect();
    assert!(
        failing.is_empty(),
        "{} of {} conformance programs failed (report: {}; {}):\n{}",
        failing.len(),
        results.len(),
        cfg.out_dir.join("index.html").display(),
        cfg.programs_dir.display(),
        failing.join("\n")
    );
}

/// Exercises the whole pipeline in self-check mode on synthetic programs, one per failure kind,
/// and checks that each is judged as it must be.
#[test]
fn harness_selfcheck_judges_synthetic_programs() {
    let _guard = PIPELINE_LOCK.lock().unwrap_or_else(|e| e.into_inner());
    let profile = profile_dir();
    let out_dir = profile
        .parent()
        .unwrap_or(&profile)
        .join("conformance-selfcheck");
    if !osmesa_available(&out_dir.join("bin")) {
        return;
    }
    let src_dir = out_dir.join("src");
    let _ = std::fs::remove_dir_all(&src_dir);
    std::fs::create_dir_all(&src_dir).unwrap();
    std::fs::write(src_dir.join("selfcheck.h"), selfcheck::HEADER).unwrap();
    for p in selfcheck::PROGRAMS {
        std::fs::write(src_dir.join(format!("{}.c", p.name)), p.source).unwrap();
    }
    let sources = pipeline::discover(&src_dir, None).unwrap();
    assert_eq!(
        sources.len(),
        selfcheck::PROGRAMS.len(),
        "headers are not programs"
    );
    let cfg = Config {
        programs_dir: src_dir.clone(),
        include_dir: PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("include"),
        libdir: profile,
        out_dir: out_dir.clone(),
        selfcheck: true,
        timeout: Duration::from_secs(5),
        workers: WORKERS,
    };
    let results = pipeline::run_all(&cfg, &sources).unwrap();
    let summary = write_reports(&out_dir, &results, true);

    let names: Vec<&str> = results.iter().map(|r| r.name.as_str()).collect();
    let mut sorted = names.clone();
    sorted.sort();
    assert_eq!(names, sorted, "results are in name order");

    let get = |n: &str| results.iter().find(|r| r.name == n).unwrap();
    let fails_with = |n: &str, needles: &[&str]| {
        let r = get(n);
        assert!(!r.passed(), "{n} must fail");
        let all = r.failures().join("\n");
        for needle in needles {
            assert!(
                all.contains(needle),
                "{n}: failures lack `{needle}`:\n{all}"
            );
        }
    };

    for n in ["good", "background", "override"] {
        let r = get(n);
        assert!(r.passed(), "{n} must pass: {:?}", r.failures());
        assert_eq!(r.rendered, Variant::ALL.to_vec(), "{n}");
        assert!(r.diff_written, "{n}");
        assert!(out_dir.join("img").join(format!("{n}.diff.png")).is_file());
        for p in Pair::ALL {
            assert!(
                matches!(r.pair(p).outcome, PairOutcome::Compared(_)),
                "{n} {p:?}"
            );
        }
        // In self-check mode gl_lite, preload and softpipe are the same renderer.
        assert!(r.pair(Pair::GlLiteVsSoftpipe).stats().unwrap().bit_exact());
    }
    assert_eq!(get("background").directives.background, [0, 0, 0]);
    assert!(
        get("override")
            .pair(Pair::GlLiteVsLlvmpipe)
            .stats()
            .unwrap()
            .mean
            > 10.0
    );
    assert!(
        get("good")
            .pair(Pair::GlLiteVsLlvmpipe)
            .stats()
            .unwrap()
            .coverage_pct
            < 5.0
    );

    fails_with(
        "diverge",
        &["gl_lite vs llvmpipe: mean", "preload vs llvmpipe: mean"],
    );
    assert!(get("diverge").problems.is_empty());
    assert!(get("diverge").pair(Pair::GlLiteVsSoftpipe).passed());
    fails_with("noreason", &["reason"]);
    fails_with("broken", &["Mesa build failed", "undeclared_symbol"]);
    assert!(get("broken").rendered.is_empty());
    fails_with(
        "crash",
        &["llvmpipe run failed", "status: 3", "deliberate failure"],
    );
    fails_with(
        "hang",
        &["preload run (self-check: Mesa softpipe) timed out after 5 s"],
    );
    assert_eq!(get("hang").rendered.len(), 3);
    fails_with(
        "size",
        &["gl_lite vs llvmpipe: image sizes differ: 32x32 vs 64x64"],
    );
    fails_with("nopng", &["missing or unreadable"]);

    assert!(summary.contains("10 programs, 3 passed"), "{summary}");
    assert!(summary.contains("SELF-CHECK MODE"), "{summary}");
    assert!(summary.contains("| diverge |"), "{summary}");
    let html = std::fs::read_to_string(out_dir.join("index.html")).unwrap();
    assert!(html.contains("src=\"img/good.llvmpipe.png\""));
    assert!(html.contains("src=\"img/good.diff.png\""));
    assert!(html.contains("Self-check: a smooth-shaded triangle."));
}
