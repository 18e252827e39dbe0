//! The chart's pipeline in quick mode against the real library and Mesa's OSMesa: 96x96 pixels,
//! 2 frames, one run, sweeps at 8 and 64 slices, no Xvfb (the GLUT sweep is rendered by gl_lite
//! only). Output in `target/chart_quick/`.
//!
//! Without OSMesa (`apt-get install -y libosmesa6-dev`) it warns and passes outside CI, and fails
//! under `CI=true`.

use chart::harness::{self, Paths};
use chart::run::{self, Options, Results, Row};
use chart::scenes::{Method, Program};

fn row<'a>(r: &'a Results, scene: &str, method: Method, slices: Option<u32>) -> &'a Row {
    r.rows
        .iter()
        .find(|x| x.config.scene == scene && x.method == method && x.config.slices == slices)
        .unwrap_or_else(|| panic!("no row {scene} {} {slices:?}", method.name()))
}

#[test]
fn quick_chart_pipeline() {
    let paths = Paths::discover("chart_quick").unwrap_or_else(|e| panic!("{e}"));
    if let Err(e) = harness::check_osmesa(&paths) {
        if std::env::var("CI").is_ok_and(|v| v == "true") {
            panic!("{e}\nUnder CI the chart's quick test never skips.");
        }
        eprintln!(
            "\n{0}\nWARNING: chart quick test NOT RUN: {e}\n{0}\n",
            "!".repeat(78)
        );
        return;
    }
    let opt = Options::quick();
    let results =
        run::measure(&paths, &opt, &mut |s| eprintln!("{s}")).unwrap_or_else(|e| panic!("{e}"));

    // Every configuration was compared byte for byte, and compiled equals general in all.
    assert_eq!(results.compiled_checked, 3 + 2 * opt.sweep.len());
    assert!(
        results.compiled_differs.is_empty(),
        "compiled != general in {:?}",
        results.compiled_differs
    );

    // Every OSMesa configuration has all six methods; the GLUT sweep (no Xvfb here) gl_lite's four.
    let mesa_rows = results.rows.iter().filter(|r| r.method.is_mesa()).count();
    assert_eq!(mesa_rows, 2 * (3 + opt.sweep.len()));
    assert_eq!(
        results.rows.len(),
        6 * (3 + opt.sweep.len()) + 4 * opt.sweep.len()
    );
    for r in &results.rows {
        assert!(r.ms_per_frame > 0.0 && r.ms_per_frame < 10_000.0, "{r:?}");
        assert!(r.physical.is_some(), "no interior physical error for {r:?}");
        let m = r.coverage_mismatch.expect("coverage mismatch measured");
        assert!((0.0..0.5).contains(&m), "coverage mismatch {m} of {r:?}");
    }

    // The default method conforms: mean <= 0.1 levels against llvmpipe on every OSMesa scene (a
    // fifth of the conformance suite's default bound of 0.5; measured: below 0.001, max 1 level),
    // and the reference against itself is exactly 0.
    for r in results.rows.iter().filter(|r| r.method == Method::Compiled) {
        if r.config.program.is_glut() {
            assert!(
                r.conformance.is_none(),
                "no Mesa GLUT reference in quick mode"
            );
            continue;
        }
        let c = r.conformance.expect("conformance measured");
        assert!(
            c.mean <= 0.1,
            "{} conformance mean {} > 0.1",
            r.config.stem(),
            c.mean
        );
        let l = row(&results, r.config.scene, Method::Llvmpipe, r.config.slices);
        assert_eq!(l.conformance.map(|e| e.max), Some(0));
    }

    // Finer meshes approach the truth: the interior (shading) physical error of per-vertex
    // lighting on the sphere falls by more than half from 8 to 64 slices, for both sphere
    // programs, and so does the silhouette (coverage mismatch) of the mesh.
    for scene in ["sweep_gluSphere", "sweep_glutSolidSphere"] {
        let coarse = row(&results, scene, Method::Compiled, Some(8));
        let fine = row(&results, scene, Method::Compiled, Some(64));
        let (c, f) = (coarse.physical.unwrap(), fine.physical.unwrap());
        assert!(
            f.mean < c.mean / 2.0,
            "{scene}: interior physical error {} at 8 slices, {} at 64",
            c.mean,
            f.mean
        );
        let (cm, fm) = (
            coarse.coverage_mismatch.unwrap(),
            fine.coverage_mismatch.unwrap(),
        );
        assert!(
            fm < cm / 2.0,
            "{scene}: coverage mismatch {cm} at 8 slices, {fm} at 64"
        );
    }

    // Per-pixel lighting shades the plane's interior like the truth: at most 1 level mean
    // (per-vertex lighting misses the spotlight and close highlight between the four quads'
    // vertices, and must be further off than that). The plane's outline is exact in every
    // method, so the mismatch is only the edge pixels' sampling: under 1 % of the image.
    let pp = row(&results, "plane", Method::PerPixel, None);
    let pv = row(&results, "plane", Method::Compiled, None);
    let (pp_e, pv_e) = (pp.physical.unwrap(), pv.physical.unwrap());
    assert!(
        pp_e.mean <= 1.0,
        "plane perpixel interior mean {}",
        pp_e.mean
    );
    assert!(
        pv_e.mean > 1.0 + pp_e.mean,
        "plane: per-vertex interior mean {} not worse than per-pixel {}",
        pv_e.mean,
        pp_e.mean
    );
    for r in [pp, pv] {
        assert!(r.coverage_mismatch.unwrap() < 0.01, "{r:?}");
    }

    // The CSV has every row, and a small chart can be drawn.
    let csv = run::csv(&results);
    assert_eq!(csv.lines().count(), 1 + results.rows.len());
    assert!(csv.starts_with("scene,method,slices,ms_per_frame,conformance_mean,conformance_max,physical_mean,physical_max,coverage_mismatch\n"));
    let png = paths.out.join("speed_vs_accuracy.png");
    let _ = std::fs::remove_file(&png);
    chart::plot::write_png(&results, &png, 900, 400).unwrap_or_else(|e| panic!("{e}"));
    let img = image::open(&png).expect("chart PNG readable");
    assert_eq!((img.width(), img.height()), (900, 400));

    // A scene program refuses bad arguments with status 2 instead of rendering or crashing.
    let bin = harness::binary(&paths, Program::Plane, false);
    for bad in [
        &[][..],
        &["0", "1", "x.ppm"],
        &["64", "-3", "x.ppm"],
        &["64", "1", "x.ppm", "2"],
    ] {
        let status = std::process::Command::new(&bin)
            .args(bad)
            .env_remove("LD_PRELOAD")
            .stdout(std::process::Stdio::null())
            .stderr(std::process::Stdio::null())
            .status()
            .expect("run scene program");
        assert_eq!(status.code(), Some(2), "{bad:?}");
    }
}
