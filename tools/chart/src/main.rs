//! `cargo run --release -p chart [-- --quick] [--frames N] [--runs N] [--size N]`: measures and
//! writes `target/chart/speed_vs_accuracy.{png,csv}` and `results.md`. Exits non-zero when the
//! compiled and general methods' images differ anywhere, or when a measurement cannot be made.

use std::process::ExitCode;

use chart::harness::Paths;
use chart::run::{self, Options};

/// The options, and whether `--docs` asks for copies in `docs/`.
fn parse_args(args: impl IntoIterator<Item = String>) -> Result<(Options, bool), String> {
    let mut opt = Options::full();
    let mut docs = false;
    let mut args = args.into_iter();
    while let Some(a) = args.next() {
        let mut num = |what: &str| -> Result<u32, String> {
            args.next()
                .and_then(|v| v.parse::<u32>().ok())
                .filter(|v| (1..=4096).contains(v))
                .ok_or_else(|| format!("{what} needs a number from 1 to 4096"))
        };
        match a.as_str() {
            "--quick" => opt = Options::quick(),
            "--frames" => opt.frames = num("--frames")?,
            "--runs" => opt.runs = num("--runs")?,
            "--size" => opt.size = num("--size")?,
            "--no-glut-reference" => opt.glut_reference = false,
            "--docs" => docs = true,
            "-h" | "--help" => return Err(
                "usage: chart [--quick] [--frames N] [--runs N] [--size N] [--no-glut-reference] [--docs]"
                    .into(),
            ),
            other => return Err(format!("unknown argument {other:?} (try --help)")),
        }
    }
    Ok((opt, docs))
}

fn main() -> ExitCode {
    let (opt, docs) = match parse_args(std::env::args().skip(1)) {
        Ok(o) => o,
        Err(e) => {
            eprintln!("{e}");
            return ExitCode::from(2);
        }
    };
    let paths = match Paths::discover("chart") {
        Ok(p) => p,
        Err(e) => {
            eprintln!("chart: {e}");
            return ExitCode::FAILURE;
        }
    };
    println!(
        "chart: {}x{} px, {} frames per run, median of {} runs, library {}",
        opt.size,
        opt.size,
        opt.frames,
        opt.runs,
        paths.libdir.join("libgl_lite.so").display()
    );
    let results = match run::measure(&paths, &opt, &mut |s| println!("{s}")) {
        Ok(r) => r,
        Err(e) => {
            eprintln!("chart: {e}");
            return ExitCode::FAILURE;
        }
    };
    let csv_path = paths.out.join("speed_vs_accuracy.csv");
    let png_path = paths.out.join("speed_vs_accuracy.png");
    let table = run::table(&results);
    let mut failed = false;
    for (p, text) in [
        (&csv_path, run::csv(&results)),
        (&paths.out.join("results.md"), table.clone()),
    ] {
        if let Err(e) = std::fs::write(p, text) {
            eprintln!("chart: {}: {e}", p.display());
            failed = true;
        }
    }
    match chart::plot::write_png(&results, &png_path, 1800, 800) {
        Ok(()) => println!("wrote {}", png_path.display()),
        Err(e) => {
            eprintln!("chart: {e}");
            failed = true;
        }
    }
    println!("wrote {}\n\n{table}", csv_path.display());
    if docs && !failed {
        for (from, name) in [
            (&png_path, "speed_vs_accuracy.png"),
            (&csv_path, "speed_vs_accuracy.csv"),
        ] {
            let to = paths.root.join("docs").join(name);
            match std::fs::copy(from, &to) {
                Ok(_) => println!("copied to {}", to.display()),
                Err(e) => {
                    eprintln!("chart: {}: {e}", to.display());
                    failed = true;
                }
            }
        }
    }
    for n in &results.notes {
        println!("note: {n}");
    }
    if results.compiled_differs.is_empty() {
        println!(
            "compiled == general: identical ({} configurations compared byte for byte)",
            results.compiled_checked
        );
    } else {
        println!(
            "compiled == general: DIFFERENT in {}",
            results.compiled_differs.join(", ")
        );
        failed = true;
    }
    if failed {
        ExitCode::FAILURE
    } else {
        ExitCode::SUCCESS
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn args(v: &[&str]) -> Vec<String> {
        v.iter().map(|s| s.to_string()).collect()
    }

    #[test]
    fn arguments() {
        let (o, docs) = parse_args(args(&[])).unwrap();
        assert_eq!(
            (o.size, o.frames, o.runs, o.sweep.len(), docs),
            (256, 30, 5, 5, false)
        );
        let (o, docs) = parse_args(args(&["--quick", "--frames", "3", "--docs"])).unwrap();
        assert_eq!((o.size, o.frames, o.runs, docs), (96, 3, 1, true));
        for bad in [
            &["--frames"][..],
            &["--frames", "0"],
            &["--size", "100000"],
            &["--runs", "x"],
            &["--bogus"],
            &["--help"],
        ] {
            assert!(parse_args(args(bad)).is_err(), "{bad:?}");
        }
    }
}
