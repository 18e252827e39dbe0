//! The whole measurement: build, render every configuration with every method, compare.

use std::collections::BTreeMap;
use std::fmt::Write as _;

use crate::harness::{self, Paths, Xvfb};
use crate::metrics::{self, Error};
use crate::ppm::{self, Rgb};
use crate::scenes::{self, Config, Method, Program};

/// What to measure.
#[derive(Clone, Debug)]
pub struct Options {
    /// Image width and height in pixels.
    pub size: u32,
    /// Frames each program renders per run (the first is not timed when there are two or more).
    pub frames: u32,
    /// Runs per configuration and method; the time is their median.
    pub runs: u32,
    /// Slice counts of the tessellation sweep.
    pub sweep: Vec<u32>,
    /// Start Xvfb for the Mesa (freeglut) references of the GLUT sweep.
    pub glut_reference: bool,
}

impl Options {
    /// The full chart.
    pub fn full() -> Options {
        Options {
            size: 256,
            frames: 30,
            runs: 5,
            sweep: vec![8, 16, 32, 64, 128],
            glut_reference: true,
        }
    }

    /// The quick mode of the integration test.
    pub fn quick() -> Options {
        Options {
            size: 96,
            frames: 2,
            runs: 1,
            sweep: vec![8, 64],
            glut_reference: false,
        }
    }
}

/// One point of the chart: a configuration rendered with a method.
#[derive(Clone, Debug)]
pub struct Row {
    pub config: Config,
    pub method: Method,
    pub ms_per_frame: f64,
    pub conformance: Option<Error>,
    /// Interior physical (shading) error: over the pixels both the truth and the image cover.
    pub physical: Option<Error>,
    /// Fraction of the image's pixels covered by exactly one of the truth and the image (the
    /// silhouette error of the tessellation, kept out of `physical`).
    pub coverage_mismatch: Option<f64>,
}

/// Everything measured.
#[derive(Clone, Debug)]
pub struct Results {
    pub rows: Vec<Row>,
    /// Configurations whose compiled and general images differ (must be empty).
    pub compiled_differs: Vec<String>,
    /// Configurations compared byte for byte (compiled vs general).
    pub compiled_checked: usize,
    /// What could not be measured, said on stdout and in the report.
    pub notes: Vec<String>,
}

/// Builds, runs and compares. `say` receives progress lines.
pub fn measure(paths: &Paths, opt: &Options, say: &mut dyn FnMut(&str)) -> Result<Results, String> {
    harness::check_osmesa(paths)?;
    let mut notes = Vec::new();
    let xvfb = if opt.glut_reference {
        match Xvfb::start() {
            Ok(x) => Some(x),
            Err(e) => {
                let n = format!(
                    "Mesa references of the glutSolidSphere sweep skipped: {e} (needs xvfb and freeglut3-dev)"
                );
                say(&n);
                notes.push(n);
                None
            }
        }
    } else {
        notes.push(
            "Mesa references of the glutSolidSphere sweep not made (quick mode: no Xvfb)".into(),
        );
        None
    };

    // Build every program both ways.
    let mut bins: BTreeMap<(&str, bool), std::path::PathBuf> = BTreeMap::new();
    for program in Program::ALL {
        bins.insert(
            (program.name(), false),
            harness::build(paths, program, false)?,
        );
        if program.is_glut() && xvfb.is_none() {
            continue;
        }
        match harness::build(paths, program, true) {
            Ok(b) => {
                bins.insert((program.name(), true), b);
            }
            Err(e) if program.is_glut() => {
                let n = format!(
                    "Mesa build of {} failed, its references skipped: {e}",
                    program.name()
                );
                say(&n);
                notes.push(n);
            }
            Err(e) => return Err(e),
        }
    }

    let configs = scenes::configs(&opt.sweep);
    let mut rows = Vec::new();
    let mut compiled_differs = Vec::new();
    let mut compiled_checked = 0;
    for config in &configs {
        let stem = config.stem();
        let glut = config.program.is_glut();
        let methods: Vec<Method> = Method::ALL
            .into_iter()
            .filter(|m| bins.contains_key(&(config.program.name(), m.is_mesa())))
            .collect();
        let mut methods = methods;
        let mut times: BTreeMap<Method, Vec<f64>> = BTreeMap::new();
        // Round robin over the methods, so that a slow moment of the machine spreads over all.
        for run in 0..opt.runs {
            for m in methods.clone() {
                let bin = &bins[&(config.program.name(), m.is_mesa())];
                let out = paths.img().join(format!("{stem}.{}.ppm", m.name()));
                let result = harness::run_once(
                    paths,
                    bin,
                    m,
                    glut,
                    xvfb.as_ref().map(|x| x.display.as_str()),
                    opt.size,
                    opt.frames,
                    config.slices,
                    &out,
                    &format!("{stem}.{}.{run}", m.name()),
                );
                let ms = match result {
                    Ok(ms) => ms,
                    // A reference that needs the X server is skipped, not fatal.
                    Err(e) if glut && m.is_mesa() => {
                        let n = format!("{stem}: {} reference skipped: {e}", m.name());
                        say(&n);
                        notes.push(n);
                        methods.retain(|x| *x != m);
                        times.remove(&m);
                        continue;
                    }
                    Err(e) => return Err(e),
                };
                times.entry(m).or_default().push(ms);
            }
        }
        let mut images: BTreeMap<Method, Rgb> = BTreeMap::new();
        for &m in &methods {
            let out = paths.img().join(format!("{stem}.{}.ppm", m.name()));
            let img = ppm::read(&out)?;
            if (img.width, img.height) != (opt.size as usize, opt.size as usize) {
                return Err(format!(
                    "{}: {}x{} image, expected {}",
                    out.display(),
                    img.width,
                    img.height,
                    opt.size
                ));
            }
            ppm::save_png(&out.with_extension("png"), img.width, img.height, &img.data)?;
            images.insert(m, img);
        }
        // "compiled == general", byte for byte.
        match (images.get(&Method::Compiled), images.get(&Method::General)) {
            (Some(c), Some(g)) => {
                compiled_checked += 1;
                if c != g {
                    compiled_differs.push(stem.clone());
                }
            }
            _ => return Err(format!("{stem}: compiled or general image missing")),
        }
        let truth = config
            .program
            .truth()
            .render(opt.size as usize, opt.size as usize);
        ppm::save_png(
            &paths.img().join(format!("{stem}.truth.png")),
            truth.width,
            truth.height,
            &truth.rgb,
        )?;
        let reference = images.get(&Method::Llvmpipe);
        let key = crate::params::CLEAR_RGB.map(crate::truth::quantize);
        for &m in &methods {
            let img = &images[&m];
            let physical = metrics::physical(img, &truth, key);
            rows.push(Row {
                config: config.clone(),
                method: m,
                ms_per_frame: harness::median(&times[&m]),
                conformance: reference.and_then(|r| metrics::conformance(img, r)),
                physical: physical.and_then(|p| p.shading),
                coverage_mismatch: physical.map(|p| p.coverage_mismatch),
            });
        }
        say(&format!(
            "{stem:<26} {}",
            rows.iter()
                .filter(|r| r.config == *config)
                .map(|r| format!("{} {:.3} ms", r.method.name(), r.ms_per_frame))
                .collect::<Vec<_>>()
                .join(", ")
        ));
    }
    drop(xvfb);
    Ok(Results {
        rows,
        compiled_differs,
        compiled_checked,
        notes,
    })
}

fn fmt_err(e: Option<Error>, mean: bool) -> String {
    match e {
        Some(e) if mean => format!("{:.4}", e.mean),
        Some(e) => e.max.to_string(),
        None => String::new(),
    }
}

fn fmt_fraction(f: Option<f64>) -> String {
    f.map(|f| format!("{f:.6}")).unwrap_or_default()
}

/// The CSV: one line per configuration and method.
pub fn csv(results: &Results) -> String {
    let mut s = String::from(
        "scene,method,slices,ms_per_frame,conformance_mean,conformance_max,physical_mean,physical_max,coverage_mismatch\n",
    );
    for r in &results.rows {
        let _ = writeln!(
            s,
            "{},{},{},{:.4},{},{},{},{},{}",
            r.config.scene,
            r.method.name(),
            r.config.slices.map(|v| v.to_string()).unwrap_or_default(),
            r.ms_per_frame,
            fmt_err(r.conformance, true),
            fmt_err(r.conformance, false),
            fmt_err(r.physical, true),
            fmt_err(r.physical, false),
            fmt_fraction(r.coverage_mismatch),
        );
    }
    s
}

/// A Markdown table of the same numbers.
pub fn table(results: &Results) -> String {
    let mut s = String::from(
        "| scene | method | slices | ms/frame | conformance mean | conformance max | interior physical mean | interior physical max | coverage mismatch |\n\
         | --- | --- | --- | --- | --- | --- | --- | --- | --- |\n",
    );
    for r in &results.rows {
        let _ = writeln!(
            s,
            "| {} | {} | {} | {:.3} | {} | {} | {} | {} | {} |",
            r.config.scene,
            r.method.name(),
            r.config.slices.map(|v| v.to_string()).unwrap_or_default(),
            r.ms_per_frame,
            fmt_err(r.conformance, true),
            fmt_err(r.conformance, false),
            fmt_err(r.physical, true),
            fmt_err(r.physical, false),
            fmt_fraction(r.coverage_mismatch),
        );
    }
    s
}
