//! GLUT and GLU integration test (issue 4): unmodified GLUT programs, headless.
//!
//! For every program in `c-tests/glut/*.c`:
//! - `link`: built with the project's headers and linked with `-lgl_lite`, run without `DISPLAY`
//!   with `GL_LITE_OUTPUT` set;
//! - `preload`: built against Mesa + freeglut (`cc prog.c -lglut -lGLU -lGL -lm`), run with
//!   `LD_PRELOAD=libgl_lite.so` and no `DISPLAY`;
//! - `reference`: the same Mesa-built binary under real freeglut and Mesa on Xvfb
//!   (`xvfb-run -a -s "-screen 0 1024x768x24"`, `LIBGL_ALWAYS_SOFTWARE=1`: llvmpipe through GLX),
//!   where the program's test-only hook (`c-tests/glut/glut_common.h`) reads the frame back with
//!   glReadPixels when `GL_LITE_REF_OUTPUT` is set.
//!
//! `link` and `preload` are compared with `reference` using the conformance suite's metrics and
//! tolerances (`tests/conformance/metrics.rs`, `directives.rs`: mean <= 0.5, <= 0.2 % of channels
//! off by more than 2, coverage mismatch <= 0.05 %, or the program's `// TOLERANCE` line).
//! A program's `// ENV NAME=VALUE` lines set GL_LITE_FRAMES / GL_LITE_KEYS for all three runs.
//!
//! The `streams` test records the vertex streams (positions, normals, texture coordinates, bit
//! for bit) that real freeglut and libGLU send to GL for every shape and quadric variant
//! (`c-tests/glut/streams/`) and compares them with gl_lite's generators.
//!
//! Further tests check the main-loop contract: per-frame output patterns, the default output
//! file, GL_LITE_SIZE, exit status 0, and the one-line message of an unsupported function.
//!
//! Without xvfb-run or freeglut (`apt-get install -y xvfb freeglut3-dev`) the reference parts are
//! skipped with a loud warning; under `CI=true` that is a failure. Output: `target/glut/`
//! (`img/`, `bin/`, `log/`, `summary.md`).

#[path = "conformance/directives.rs"]
#[allow(dead_code)]
mod directives;
#[path = "conformance/metrics.rs"]
#[allow(dead_code)]
mod metrics;
#[path = "conformance/process.rs"]
#[allow(dead_code)]
mod process;

use std::collections::BTreeMap;
use std::io::Write;
use std::path::{Path, PathBuf};
use std::sync::Mutex;
use std::time::Duration;

use metrics::{PairStats, Tolerance};
use process::Run;

const RUN_TIMEOUT: Duration = Duration::from_secs(60);

/// One Xvfb at a time: `xvfb-run -a` picks a free display number racily.
static XVFB_LOCK: Mutex<()> = Mutex::new(());

fn env_is(key: &str, value: &str) -> bool {
    std::env::var(key).is_ok_and(|v| v == value)
}

fn say(text: &str) {
    let mut out = std::io::stdout();
    let _ = out.write_all(text.as_bytes());
    let _ = out.flush();
}

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

/// `target/<profile>/`.
fn profile_dir() -> PathBuf {
    let exe = std::env::current_exe().expect("current_exe");
    exe.parent()
        .and_then(Path::parent)
        .expect("test executable lives in <target>/<profile>/deps/")
        .to_path_buf()
}

/// The directory holding the libgl_lite.so under test (`deps/` is the copy built for this run).
fn library_dir() -> PathBuf {
    let profile = profile_dir();
    [profile.join("deps"), profile.clone()]
        .into_iter()
        .find(|d| d.join("libgl_lite.so").is_file())
        .unwrap_or_else(|| {
            panic!(
                "libgl_lite.so not found in {0}/deps/ or {0}/; build it with `cargo build --release`",
                profile.display()
            )
        })
}

fn out_dir() -> PathBuf {
    let profile = profile_dir();
    let d = profile.parent().unwrap_or(&profile).join("glut");
    for sub in ["img", "bin", "log"] {
        std::fs::create_dir_all(d.join(sub)).expect("create target/glut");
    }
    d
}

/// Whether the reference tools are present (checked once per test run); a failure under CI
/// when they are not.
fn reference_tools(work: &Path) -> bool {
    static PRESENT: std::sync::OnceLock<bool> = std::sync::OnceLock::new();
    *PRESENT.get_or_init(|| probe_reference_tools(work))
}

fn probe_reference_tools(work: &Path) -> bool {
    let mut missing = Vec::new();
    if which("xvfb-run").is_none() {
        missing.push("xvfb-run (apt-get install -y xvfb)".to_string());
    }
    let probe = work.join("freeglut_probe.c");
    std::fs::write(
        &probe,
        "#include <GL/freeglut.h>\n#include <GL/glu.h>\nint main(void) { return glutGet(0) + (gluNewQuadric() == 0); }\n",
    )
    .expect("write probe");
    if let Err(e) = process::compile(&[
        probe.display().to_string(),
        "-lglut".into(),
        "-lGLU".into(),
        "-lGL".into(),
        "-o".into(),
        work.join("freeglut_probe").display().to_string(),
    ]) {
        missing.push(format!(
            "freeglut + libGLU (apt-get install -y freeglut3-dev): {e}"
        ));
    }
    if missing.is_empty() {
        return true;
    }
    let msg = format!("GLUT reference tools missing: {}\n", missing.join("; "));
    if env_is("CI", "true") {
        panic!("{msg}Under CI the GLUT reference comparison never skips.");
    }
    say(&format!(
        "\n{bar}\nWARNING: GLUT reference images NOT made, nothing compared with freeglut.\n{msg}{bar}\n\n",
        bar = "!".repeat(78)
    ));
    false
}

fn which(tool: &str) -> Option<PathBuf> {
    std::env::var_os("PATH").and_then(|paths| {
        std::env::split_paths(&paths)
            .map(|p| p.join(tool))
            .find(|p| p.is_file())
    })
}

/// The `// ENV NAME=VALUE` lines of a program.
fn program_env(src: &str) -> Vec<(&'static str, String)> {
    let mut out = Vec::new();
    for line in src.lines() {
        let Some(rest) = line.trim().strip_prefix("// ENV ") else {
            continue;
        };
        let (k, v) = rest
            .trim()
            .split_once('=')
            .expect("ENV line needs NAME=VALUE");
        let key: &'static str = match k {
            "GL_LITE_FRAMES" => "GL_LITE_FRAMES",
            "GL_LITE_KEYS" => "GL_LITE_KEYS",
            "GL_LITE_SIZE" => "GL_LITE_SIZE",
            other => panic!("unknown ENV variable {other}"),
        };
        out.push((key, v.to_string()));
    }
    out
}

fn programs() -> Vec<PathBuf> {
    let dir = root().join("c-tests/glut");
    let mut v: Vec<PathBuf> = std::fs::read_dir(&dir)
        .unwrap_or_else(|e| panic!("{}: {e}", dir.display()))
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| p.is_file() && p.extension().is_some_and(|x| x == "c"))
        .collect();
    v.sort();
    v
}

fn name_of(p: &Path) -> String {
    p.file_stem().unwrap().to_string_lossy().into_owned()
}

/// Builds `src` linked with gl_lite and the project's headers.
fn build_linked(src: &Path, bin: &Path, libdir: &Path) -> Result<(), String> {
    process::compile(&[
        "-O1".into(),
        "-Wall".into(),
        format!("-I{}", root().join("include").display()),
        format!("-I{}", root().join("c-tests/glut").display()),
        src.display().to_string(),
        format!("-L{}", libdir.display()),
        "-lgl_lite".into(),
        "-lm".into(),
        "-o".into(),
        bin.display().to_string(),
    ])
}

/// Builds `src` against Mesa's headers, freeglut and libGLU.
fn build_mesa(src: &Path, bin: &Path) -> Result<(), String> {
    process::compile(&[
        "-O1".into(),
        "-Wall".into(),
        src.display().to_string(),
        "-lglut".into(),
        "-lGLU".into(),
        "-lGL".into(),
        "-lm".into(),
        "-o".into(),
        bin.display().to_string(),
    ])
}

const GL_LITE_VARS: [&str; 5] = [
    "GL_LITE_OUTPUT",
    "GL_LITE_FRAMES",
    "GL_LITE_KEYS",
    "GL_LITE_SIZE",
    "GL_LITE_REF_OUTPUT",
];

/// A headless gl_lite run: no DISPLAY, no inherited GL_LITE_* or LD_PRELOAD.
fn headless_run(
    bin: &Path,
    log: PathBuf,
    libdir: &Path,
    preload: bool,
    mut set_env: Vec<(&'static str, String)>,
) -> Result<(), String> {
    set_env.push(("LD_LIBRARY_PATH", libdir.display().to_string()));
    let mut remove_env = vec!["DISPLAY", "WAYLAND_DISPLAY", "LD_PRELOAD"];
    if preload {
        set_env.push((
            "LD_PRELOAD",
            libdir.join("libgl_lite.so").display().to_string(),
        ));
        remove_env.retain(|v| *v != "LD_PRELOAD");
    }
    for v in GL_LITE_VARS {
        if !set_env.iter().any(|(k, _)| *k == v) {
            remove_env.push(v);
        }
    }
    Run {
        program: bin,
        args: vec![],
        set_env,
        remove_env,
        log_prefix: log,
        timeout: RUN_TIMEOUT,
    }
    .execute()
    .map_err(|e| e.to_string())
}

/// The reference run under Xvfb + freeglut + Mesa llvmpipe.
fn reference_run(
    bin: &Path,
    log: PathBuf,
    out: &Path,
    env: &[(&'static str, String)],
) -> Result<(), String> {
    let _x = XVFB_LOCK.lock().unwrap_or_else(|e| e.into_inner());
    let xvfb = which("xvfb-run").ok_or("xvfb-run not found")?;
    let mut set_env = env.to_vec();
    set_env.push(("GL_LITE_REF_OUTPUT", out.display().to_string()));
    set_env.push(("LIBGL_ALWAYS_SOFTWARE", "1".into()));
    set_env.push(("GALLIUM_DRIVER", "llvmpipe".into()));
    let mut remove_env = vec!["LD_PRELOAD", "GL_LITE_OUTPUT"];
    for v in ["GL_LITE_FRAMES", "GL_LITE_KEYS", "GL_LITE_SIZE"] {
        if !env.iter().any(|(k, _)| *k == v) {
            remove_env.push(v);
        }
    }
    Run {
        program: &xvfb,
        args: vec![
            "-a".into(),
            "-s".into(),
            "-screen 0 1024x768x24".into(),
            bin.display().to_string(),
        ],
        set_env,
        remove_env,
        log_prefix: log,
        timeout: RUN_TIMEOUT,
    }
    .execute()
    .map_err(|e| e.to_string())
}

fn load(p: &Path) -> Result<image::RgbaImage, String> {
    image::open(p)
        .map(|i| i.to_rgba8())
        .map_err(|e| format!("{}: {e}", p.display()))
}

fn fmt_stats(s: &PairStats) -> String {
    format!(
        "max {:>3}  mean {:.4}  >2 {:.4} %  coverage {:.4} %",
        s.max, s.mean, s.over2_pct, s.coverage_pct
    )
}

#[test]
fn glut_programs_match_freeglut_and_mesa() {
    let libdir = library_dir();
    let out = out_dir();
    let (img, bin, log) = (out.join("img"), out.join("bin"), out.join("log"));
    let have_ref = reference_tools(&bin);
    let progs = programs();
    assert!(
        progs.len() >= 10,
        "expected at least 10 GLUT programs, found {}",
        progs.len()
    );

    let mut failures = Vec::new();
    let mut rows = Vec::new();
    for src in &progs {
        let name = name_of(src);
        let text = std::fs::read_to_string(src).expect("read program");
        let dirs = directives::parse(&text);
        for e in &dirs.errors {
            failures.push(format!("{name}: {e}"));
        }
        let tol = dirs
            .tolerance
            .as_ref()
            .map(|t| t.tolerance)
            .unwrap_or(Tolerance::LLVMPIPE);
        let env = program_env(&text);

        let link_bin = bin.join(format!("{name}.link"));
        let mesa_bin = bin.join(format!("{name}.mesa"));
        let link_png = img.join(format!("{name}.link.png"));
        let pre_png = img.join(format!("{name}.preload.png"));
        let ref_png = img.join(format!("{name}.reference.png"));
        for p in [&link_png, &pre_png, &ref_png] {
            let _ = std::fs::remove_file(p);
        }

        let mut renders: BTreeMap<&str, PathBuf> = BTreeMap::new();
        match build_linked(src, &link_bin, &libdir) {
            Err(e) => failures.push(format!("{name}: build (link): {e}")),
            Ok(()) => {
                let mut e = env.clone();
                e.push(("GL_LITE_OUTPUT", link_png.display().to_string()));
                match headless_run(
                    &link_bin,
                    log.join(format!("{name}.link")),
                    &libdir,
                    false,
                    e,
                ) {
                    Err(e) => failures.push(format!("{name}: link run: {e}")),
                    Ok(()) => {
                        renders.insert("link", link_png.clone());
                    }
                }
            }
        }
        let mesa_built = if have_ref {
            match build_mesa(src, &mesa_bin) {
                Err(e) => {
                    failures.push(format!("{name}: build (Mesa + freeglut): {e}"));
                    false
                }
                Ok(()) => true,
            }
        } else {
            false
        };
        if mesa_built {
            let mut e = env.clone();
            e.push(("GL_LITE_OUTPUT", pre_png.display().to_string()));
            match headless_run(
                &mesa_bin,
                log.join(format!("{name}.preload")),
                &libdir,
                true,
                e,
            ) {
                Err(e) => failures.push(format!("{name}: preload run: {e}")),
                Ok(()) => {
                    renders.insert("preload", pre_png.clone());
                }
            }
            if let Err(e) = reference_run(
                &mesa_bin,
                log.join(format!("{name}.reference")),
                &ref_png,
                &env,
            ) {
                failures.push(format!("{name}: reference run (Xvfb + freeglut): {e}"));
            }
        }
        for (variant, path) in &renders {
            if !path.is_file() {
                failures.push(format!("{name}: {variant} run wrote no {}", path.display()));
            }
        }
        if !ref_png.is_file() {
            continue;
        }
        let reference = match load(&ref_png) {
            Ok(r) => r,
            Err(e) => {
                failures.push(format!("{name}: {e}"));
                continue;
            }
        };
        for (variant, path) in &renders {
            let got = match load(path) {
                Ok(g) => g,
                Err(e) => {
                    failures.push(format!("{name}: {e}"));
                    continue;
                }
            };
            match metrics::compare(&got, &reference, dirs.background) {
                Err(e) => failures.push(format!("{name} {variant}: {e}")),
                Ok(s) => {
                    let over = tol.exceeded_by(&s);
                    let verdict = if over.is_empty() { "ok" } else { "FAIL" };
                    rows.push(format!(
                        "| {name} | {variant} | {}x{} | {} | {verdict} |",
                        s.width,
                        s.height,
                        fmt_stats(&s)
                    ));
                    if !over.is_empty() {
                        failures.push(format!(
                            "{name} {variant} vs reference: {} ({})",
                            over.join(", "),
                            tol.describe()
                        ));
                    }
                }
            }
        }
    }
    let table = format!(
        "# GLUT programs: gl_lite vs freeglut + Mesa (llvmpipe, Xvfb)\n\n\
         | program | run | size | figures | verdict |\n|---|---|---|---|---|\n{}\n",
        rows.join("\n")
    );
    let _ = std::fs::write(out.join("summary.md"), &table);
    say(&format!("\n{table}\n"));
    assert!(
        failures.is_empty(),
        "GLUT failures:\n{}",
        failures.join("\n")
    );
}

// ---------------------------------------------------------------------------------------------
// Vertex streams against real freeglut and libGLU.

use gl_lite::glu::quadric::{self, Quadric};
use gl_lite::glu::sink::Sink;
use gl_lite::glut::{platonic, shapes, teapot};

/// Writes the stream in the recorder's format.
struct TextSink {
    out: String,
    normal: [f32; 3],
    texcoord: [f32; 2],
}

impl Sink for TextSink {
    fn begin(&mut self, mode: u32) {
        self.out.push_str(&format!("B {mode}\n"));
    }
    fn normal(&mut self, n: [f32; 3]) {
        self.normal = n;
    }
    fn texcoord(&mut self, t: [f32; 2]) {
        self.texcoord = t;
    }
    fn vertex(&mut self, v: [f32; 3]) {
        let b = |f: f32| format!("{:08x}", f.to_bits());
        self.out.push_str(&format!(
            "V {} {} {} {} {} {} {} {}\n",
            b(v[0]),
            b(v[1]),
            b(v[2]),
            b(self.normal[0]),
            b(self.normal[1]),
            b(self.normal[2]),
            b(self.texcoord[0]),
            b(self.texcoord[1])
        ));
    }
    fn end(&mut self) {
        self.out.push_str("E\n");
    }
}

/// gl_lite's side of `c-tests/glut/streams/driver.c`, section by section, with the sections
/// where libGLU reads normal caches it never filled (so its normals are whatever was in memory).
fn own_streams() -> (BTreeMap<i32, String>, Vec<i32>) {
    let mut s = TextSink {
        out: String::new(),
        normal: [0.0, 0.0, 1.0],
        texcoord: [0.0, 0.0],
    };
    let mut sections = BTreeMap::new();
    let mut undefined_normals = Vec::new();
    let mut k = 0;
    let mark = |s: &mut TextSink, k: &mut i32, sections: &mut BTreeMap<i32, String>| {
        if *k > 0 {
            sections.insert(*k, std::mem::take(&mut s.out));
        }
        s.out.clear();
        *k += 1;
    };
    type Draw = Box<dyn Fn(&mut TextSink)>;
    let glut: Vec<Draw> = vec![
        Box::new(|s| shapes::sphere(s, 1.0, 16, 12, false)),
        Box::new(|s| shapes::sphere(s, 0.7, 10, 7, true)),
        Box::new(|s| shapes::cone(s, 0.8, 1.5, 13, 4, false)),
        Box::new(|s| shapes::cone(s, 0.8, 1.5, 13, 4, true)),
        Box::new(|s| shapes::cylinder(s, 0.6, 1.2, 11, 3, false)),
        Box::new(|s| shapes::cylinder(s, 0.6, 1.2, 11, 3, true)),
        Box::new(|s| shapes::torus(s, 0.3, 1.0, 12, 20, false)),
        Box::new(|s| shapes::torus(s, 0.3, 1.0, 8, 9, true)),
        Box::new(|s| platonic::CUBE.draw_scaled(s, 1.0, false)),
        Box::new(|s| platonic::CUBE.draw_scaled(s, 1.7, false)),
        Box::new(|s| platonic::CUBE.draw_scaled(s, 0.9, true)),
        Box::new(|s| platonic::TETRAHEDRON.draw(s, false)),
        Box::new(|s| platonic::TETRAHEDRON.draw(s, true)),
        Box::new(|s| platonic::OCTAHEDRON.draw(s, false)),
        Box::new(|s| platonic::OCTAHEDRON.draw(s, true)),
        Box::new(|s| platonic::DODECAHEDRON.draw(s, false)),
        Box::new(|s| platonic::DODECAHEDRON.draw(s, true)),
        Box::new(|s| platonic::ICOSAHEDRON.draw(s, false)),
        Box::new(|s| platonic::ICOSAHEDRON.draw(s, true)),
        Box::new(|s| platonic::RHOMBIC_DODECAHEDRON.draw(s, false)),
        Box::new(|s| platonic::RHOMBIC_DODECAHEDRON.draw(s, true)),
        Box::new(|s| platonic::sierpinski_sponge(s, 2, [0.1, -0.2, 0.3], 1.3, false)),
        Box::new(|s| teapot::teapot(s, 1.0, false)),
        Box::new(|s| teapot::teapot(s, 0.6, false)),
        Box::new(|s| teapot::teapot(s, 1.0, true)),
    ];
    for d in &glut {
        mark(&mut s, &mut k, &mut sections);
        d(&mut s);
    }
    let norms = [quadric::GLU_SMOOTH, quadric::GLU_FLAT, quadric::GLU_NONE];
    let orient = [quadric::GLU_OUTSIDE, quadric::GLU_INSIDE];
    let styles = [
        quadric::GLU_FILL,
        quadric::GLU_LINE,
        quadric::GLU_SILHOUETTE,
        quadric::GLU_POINT,
    ];
    for t in [false, true] {
        for n in norms {
            for o in orient {
                for st in styles {
                    let q = Quadric {
                        normals: n,
                        texture: t,
                        orientation: o,
                        draw_style: st,
                    };
                    // libGLU leaves the normal caches of flat POINT/SILHOUETTE spheres and
                    // cylinders unfilled, and reads one past the slice cache for a filled,
                    // untextured smooth sphere with more stacks than slices.
                    let unfilled = n == quadric::GLU_FLAT
                        && (st == quadric::GLU_POINT || st == quadric::GLU_SILHOUETTE);
                    let smooth_fill = n == quadric::GLU_SMOOTH && st == quadric::GLU_FILL && !t;
                    s.normal([0.0, 0.0, 1.0]);
                    mark(&mut s, &mut k, &mut sections);
                    let _ = quadric::sphere(&q, &mut s, 1.3, 14, 9);
                    if unfilled {
                        undefined_normals.push(k);
                    }
                    s.normal([0.0, 0.0, 1.0]);
                    mark(&mut s, &mut k, &mut sections);
                    let _ = quadric::sphere(&q, &mut s, 0.5, 5, 7);
                    if unfilled || smooth_fill {
                        undefined_normals.push(k);
                    }
                    s.normal([0.0, 0.0, 1.0]);
                    mark(&mut s, &mut k, &mut sections);
                    let _ = quadric::cylinder(&q, &mut s, 0.7, 0.3, 1.4, 12, 3);
                    if unfilled {
                        undefined_normals.push(k);
                    }
                    mark(&mut s, &mut k, &mut sections);
                    let _ = quadric::cylinder(&q, &mut s, 0.5, 0.5, 2.0, 9, 1);
                    if unfilled {
                        undefined_normals.push(k);
                    }
                    mark(&mut s, &mut k, &mut sections);
                    let _ = quadric::disk(&q, &mut s, 0.0, 1.0, 14, 3);
                    mark(&mut s, &mut k, &mut sections);
                    let _ = quadric::disk(&q, &mut s, 0.3, 1.0, 10, 2);
                    mark(&mut s, &mut k, &mut sections);
                    let _ = quadric::partial_disk(&q, &mut s, 0.2, 1.1, 12, 3, 30.0, 135.0);
                    mark(&mut s, &mut k, &mut sections);
                    let _ = quadric::partial_disk(&q, &mut s, 0.0, 1.1, 7, 2, 200.0, -90.0);
                }
            }
        }
    }
    sections.insert(k, std::mem::take(&mut s.out));
    (sections, undefined_normals)
}

fn parse_sections(text: &str) -> BTreeMap<i32, String> {
    let mut out = BTreeMap::new();
    let mut cur: Option<i32> = None;
    let mut buf = String::new();
    for line in text.lines() {
        if let Some(k) = line.strip_prefix("# ") {
            if let Some(c) = cur {
                out.insert(c, std::mem::take(&mut buf));
            }
            cur = Some(k.trim().parse().expect("section number"));
        } else if cur.is_some() {
            buf.push_str(line);
            buf.push('\n');
        }
    }
    if let Some(c) = cur {
        out.insert(c, buf);
    }
    out
}

/// A stream without the normal columns.
fn without_normals(s: &str) -> String {
    s.lines()
        .map(|l| {
            let f: Vec<&str> = l.split(' ').collect();
            if f[0] == "V" && f.len() == 9 {
                format!("V {} {} {} {} {}", f[1], f[2], f[3], f[7], f[8])
            } else {
                l.to_string()
            }
        })
        .collect::<Vec<_>>()
        .join("\n")
}

#[test]
fn streams_match_freeglut_and_glu() {
    let out = out_dir();
    let bin = out.join("bin");
    if !reference_tools(&bin) {
        return;
    }
    let dir = root().join("c-tests/glut/streams");
    let recorder = bin.join("recorder.so");
    process::compile(&[
        "-O1".into(),
        "-shared".into(),
        "-fPIC".into(),
        dir.join("recorder.c").display().to_string(),
        "-o".into(),
        recorder.display().to_string(),
    ])
    .unwrap_or_else(|e| panic!("{e}"));
    let driver = bin.join("streams_driver");
    build_mesa(&dir.join("driver.c"), &driver).unwrap_or_else(|e| panic!("{e}"));
    let log = out.join("log/streams.reference.txt");
    {
        let _x = XVFB_LOCK.lock().unwrap_or_else(|e| e.into_inner());
        Run {
            program: &which("xvfb-run").expect("xvfb-run"),
            args: vec![
                "-a".into(),
                "-s".into(),
                "-screen 0 1024x768x24".into(),
                driver.display().to_string(),
            ],
            set_env: vec![
                ("LD_PRELOAD", recorder.display().to_string()),
                ("RECORDER_OUT", log.display().to_string()),
                ("LIBGL_ALWAYS_SOFTWARE", "1".into()),
            ],
            remove_env: vec![],
            log_prefix: out.join("log/streams_driver"),
            timeout: RUN_TIMEOUT,
        }
        .execute()
        .unwrap_or_else(|e| panic!("streams driver under freeglut: {e}"));
    }
    let reference = parse_sections(&std::fs::read_to_string(&log).expect("recorder output"));
    let (own, undefined) = own_streams();
    assert_eq!(
        reference.len(),
        own.len(),
        "section counts differ (driver.c and own_streams out of step?)"
    );
    let mut exact = 0;
    let mut positions_only = 0;
    let mut vertices = 0;
    let mut failures = Vec::new();
    for (k, r) in &reference {
        let mine = own.get(k).map(String::as_str).unwrap_or("");
        vertices += r.lines().filter(|l| l.starts_with('V')).count();
        if r == mine {
            exact += 1;
        } else if undefined.contains(k) && without_normals(r) == without_normals(mine) {
            positions_only += 1;
        } else {
            let first = r
                .lines()
                .zip(mine.lines())
                .position(|(a, b)| a != b)
                .unwrap_or(0);
            failures.push(format!(
                "section {k}: first difference at line {first}: freeglut/GLU `{}` vs gl_lite `{}`",
                r.lines().nth(first).unwrap_or("<end>"),
                mine.lines().nth(first).unwrap_or("<end>")
            ));
        }
    }
    say(&format!(
        "\nstreams: {} sections, {vertices} vertices; {exact} bit-identical, {positions_only} \
         identical but for normals libGLU leaves undefined\n",
        reference.len()
    ));
    assert!(failures.is_empty(), "{}", failures.join("\n"));
    assert!(exact >= reference.len() - undefined.len());
}

// ---------------------------------------------------------------------------------------------
// Main-loop contract.

fn build_program(name: &str) -> PathBuf {
    let libdir = library_dir();
    let bin = out_dir().join("bin").join(format!("{name}.contract"));
    build_linked(
        &root().join(format!("c-tests/glut/{name}.c")),
        &bin,
        &libdir,
    )
    .unwrap_or_else(|e| panic!("{e}"));
    bin
}

#[test]
fn every_frame_is_written_for_a_pattern_and_the_last_otherwise() {
    let libdir = library_dir();
    let out = out_dir();
    let bin = build_program("idle_spin");
    let dir = out.join("img/frames");
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    let pattern = dir.join("spin_%03d.png");
    headless_run(
        &bin,
        out.join("log/frames"),
        &libdir,
        false,
        vec![
            ("GL_LITE_OUTPUT", pattern.display().to_string()),
            ("GL_LITE_FRAMES", "5".into()),
        ],
    )
    .unwrap_or_else(|e| panic!("{e}"));
    let frames: Vec<image::RgbaImage> = (1..=5)
        .map(|i| load(&dir.join(format!("spin_{i:03}.png"))).unwrap_or_else(|e| panic!("{e}")))
        .collect();
    assert!(!dir.join("spin_006.png").exists());
    for w in frames.windows(2) {
        assert_ne!(
            w[0], w[1],
            "consecutive frames of an idle animation must differ"
        );
    }
    let single = dir.join("last.png");
    headless_run(
        &bin,
        out.join("log/frames_last"),
        &libdir,
        false,
        vec![
            ("GL_LITE_OUTPUT", single.display().to_string()),
            ("GL_LITE_FRAMES", "5".into()),
        ],
    )
    .unwrap_or_else(|e| panic!("{e}"));
    assert_eq!(load(&single).unwrap(), frames[4]);
}

#[test]
fn default_output_size_override_and_keys() {
    let libdir = library_dir();
    let out = out_dir();
    let bin = build_program("keys_mode");
    let cwd = out.join("img/default_out");
    let _ = std::fs::remove_dir_all(&cwd);
    std::fs::create_dir_all(&cwd).unwrap();
    // Default output in the current directory; GL_LITE_SIZE resizes the window.
    let status = std::process::Command::new(&bin)
        .current_dir(&cwd)
        .env_remove("DISPLAY")
        .env_remove("GL_LITE_OUTPUT")
        .env_remove("GL_LITE_FRAMES")
        .env_remove("GL_LITE_KEYS")
        .env_remove("LD_PRELOAD")
        .env("LD_LIBRARY_PATH", &libdir)
        .env("GL_LITE_SIZE", "120x90")
        .status()
        .expect("run");
    assert!(status.success(), "exit status {status}");
    let img = load(&cwd.join("gl_lite_out.png")).unwrap_or_else(|e| panic!("{e}"));
    assert_eq!(img.dimensions(), (120, 90));
    // Keys switch the mode: the torus ("2") differs from the default sphere.
    let a = cwd.join("sphere.png");
    let b = cwd.join("torus.png");
    for (png, keys) in [(&a, ""), (&b, "2")] {
        headless_run(
            &bin,
            out.join("log/keys"),
            &libdir,
            false,
            vec![
                ("GL_LITE_OUTPUT", png.display().to_string()),
                ("GL_LITE_KEYS", keys.to_string()),
            ],
        )
        .unwrap_or_else(|e| panic!("{e}"));
    }
    assert_ne!(load(&a).unwrap(), load(&b).unwrap());
}

#[test]
fn unsupported_function_prints_one_line_and_runs_on() {
    let libdir = library_dir();
    let out = out_dir();
    let src = out.join("bin/unsupported.c");
    std::fs::write(
        &src,
        r#"#include <GL/glut.h>
static void display(void)
{
    glClearColor(0.2f, 0.0f, 0.3f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glutShowOverlay();
    glutShowOverlay();
    glutSwapBuffers();
}
int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB);
    glutCreateWindow("text");
    glutDisplayFunc(display);
    glutMainLoop();
    return 3;
}
"#,
    )
    .unwrap();
    let bin = out.join("bin/unsupported");
    build_linked(&src, &bin, &libdir).unwrap_or_else(|e| panic!("{e}"));
    let png = out.join("img/unsupported.png");
    let o = std::process::Command::new(&bin)
        .env_remove("DISPLAY")
        .env_remove("LD_PRELOAD")
        .env("LD_LIBRARY_PATH", &libdir)
        .env("GL_LITE_OUTPUT", &png)
        .env("GL_LITE_FRAMES", "2")
        .output()
        .expect("run");
    let stderr = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(0), "stderr: {stderr}");
    let lines: Vec<&str> = stderr
        .lines()
        .filter(|l| l.contains("glutShowOverlay"))
        .collect();
    assert_eq!(lines.len(), 1, "stderr: {stderr}");
    assert!(png.is_file());
}
