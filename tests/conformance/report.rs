//! The conformance reports: `index.html` (pictures and figures per program) and `summary.md`
//! (one Markdown table, also printed to stdout and optionally copied to `docs/conformance.md`).

use std::fmt::Write as _;
use std::path::Path;

use crate::metrics::{PairStats, Tolerance, BACKGROUND_SLACK, DEFAULT_BACKGROUND, DIFF_GAIN};
use crate::pipeline::{diff_image_name, fmt_psnr, Pair, PairOutcome, ProgramResult, Variant};

/// Totals over one run.
pub struct Totals<'a> {
    pub programs: usize,
    pub passed: usize,
    /// Programs whose gl_lite render equals the llvmpipe render in every RGB channel.
    pub bit_exact: usize,
    /// The program with the largest gl_lite-vs-llvmpipe mean difference, with its figures.
    pub worst: Option<(&'a str, PairStats)>,
}

impl<'a> Totals<'a> {
    pub fn of(results: &'a [ProgramResult]) -> Self {
        let main = |r: &'a ProgramResult| r.pair(Pair::GlLiteVsLlvmpipe).stats().copied();
        let mut worst: Option<(&str, PairStats)> = None;
        for r in results {
            if let Some(s) = main(r) {
                let worse = match &worst {
                    None => true,
                    Some((_, w)) => (s.mean, s.max) > (w.mean, w.max),
                };
                if worse {
                    worst = Some((&r.name, s));
                }
            }
        }
        Totals {
            programs: results.len(),
            passed: results.iter().filter(|r| r.passed()).count(),
            bit_exact: results
                .iter()
                .filter(|r| main(r).is_some_and(|s| s.bit_exact()))
                .count(),
            worst,
        }
    }

    pub fn headline(&self) -> String {
        let share = if self.programs == 0 {
            0.0
        } else {
            100.0 * self.bit_exact as f64 / self.programs as f64
        };
        let worst = match &self.worst {
            Some((_, s)) if s.bit_exact() => {
                "worst case: none, all compared renders bit-exact".to_string()
            }
            Some((name, s)) => format!(
                "worst case: {name} (max {}, mean {:.3}, >2 {:.3} %, PSNR {} dB, coverage {:.3} %)",
                s.max,
                s.mean,
                s.over2_pct,
                fmt_psnr(s.psnr),
                s.coverage_pct
            ),
            None => "worst case: none compared".to_string(),
        };
        format!(
            "{} programs, {} passed, {} bit-exact with llvmpipe ({share:.1} %); {worst}",
            self.programs, self.passed, self.bit_exact
        )
    }
}

/// Why gl_lite vs softpipe is checked more loosely; stated in both reports.
pub const SOFTPIPE_REASON: &str =
    "softpipe breaks rasterization ties (pixel centres exactly on an \
edge) the other way from llvmpipe and rounds some interpolated values differently, so it is a \
second opinion rather than the reference";

fn tolerance_notes(selfcheck: bool) -> String {
    let mut s = String::new();
    let _ = writeln!(
        s,
        "Reference: Mesa OSMesa with GALLIUM_DRIVER=llvmpipe (LP_NUM_THREADS unset). Figures are over the RGB \
channels on the 0-255 scale (alpha ignored): max and mean absolute difference, share of channels off by \
more than 1 and more than 2 levels, PSNR, and coverage mismatches (pixels where exactly one image is \
background, i.e. within {BACKGROUND_SLACK} levels of the key colour {:?} or the program's `// BACKGROUND`).",
        DEFAULT_BACKGROUND
    );
    let _ = writeln!(s);
    let _ = writeln!(
        s,
        "Tolerances: gl_lite vs llvmpipe and preload (LD_PRELOAD into the Mesa-linked binary) vs llvmpipe: {}, \
unless the program has a `// TOLERANCE` line (listed below). gl_lite vs softpipe: {}, because {SOFTPIPE_REASON}; \
where Mesa's own spread (softpipe vs llvmpipe) is larger, each limit is widened to that spread plus the \
llvmpipe-pair limit, since a gl_lite that matches llvmpipe is exactly as far from softpipe as llvmpipe is. \
Mesa's own spread is otherwise information only.",
        Tolerance::LLVMPIPE.describe(),
        Tolerance::SOFTPIPE.describe()
    );
    if selfcheck {
        let _ = writeln!(s);
        let _ = writeln!(
            s,
            "**SELF-CHECK MODE: the gl_lite and preload renders are Mesa softpipe renders, not gl_lite. The \
llvmpipe pairs are checked against at least the softpipe tolerance. These figures say nothing about gl_lite.**"
        );
    }
    s
}

fn stats_cell_max_mean(r: &ProgramResult, p: Pair) -> String {
    match r.pair(p).stats() {
        Some(s) => format!("{} / {:.3}", s.max, s.mean),
        None => "—".to_string(),
    }
}

fn status_word(r: &ProgramResult) -> &'static str {
    if r.passed() {
        "pass"
    } else {
        "FAIL"
    }
}

/// The Markdown summary. Paths under `root` (the project directory) are shown relative to it, so
/// that the committed copy does not depend on where the project was checked out.
pub fn summary_markdown(results: &[ProgramResult], selfcheck: bool, root: &Path) -> String {
    let mut prefix = root.display().to_string();
    if !prefix.ends_with('/') {
        prefix.push('/');
    }
    let relative = |t: &str| t.replace(&prefix, "");
    let totals = Totals::of(results);
    let mut s = String::new();
    let _ = writeln!(s, "# gl_lite conformance against Mesa");
    let _ = writeln!(s);
    let _ = writeln!(s, "**{}**", totals.headline());
    let _ = writeln!(s);
    s.push_str(&tolerance_notes(selfcheck));
    let _ = writeln!(s);
    let _ = writeln!(
        s,
        "Generated by `cargo test --release --test conformance`; pictures in `target/conformance/index.html`."
    );
    let _ = writeln!(s);
    let _ = writeln!(
        s,
        "| program | max | mean | >1 % | >2 % | PSNR dB | coverage | status | preload max/mean | vs softpipe max/mean | Mesa spread max/mean |"
    );
    let _ = writeln!(s, "|---|---:|---:|---:|---:|---:|---:|---|---:|---:|---:|");
    for r in results {
        let main = match r.pair(Pair::GlLiteVsLlvmpipe).stats() {
            Some(m) => format!(
                "{} | {:.3} | {:.3} | {:.3} | {} | {} ({:.3} %)",
                m.max,
                m.mean,
                m.over1_pct,
                m.over2_pct,
                fmt_psnr(m.psnr),
                m.coverage,
                m.coverage_pct
            ),
            None => "— | — | — | — | — | —".to_string(),
        };
        let _ = writeln!(
            s,
            "| {} | {main} | {} | {} | {} | {} |",
            md_escape(&r.name),
            status_word(r),
            stats_cell_max_mean(r, Pair::PreloadVsLlvmpipe),
            stats_cell_max_mean(r, Pair::GlLiteVsSoftpipe),
            stats_cell_max_mean(r, Pair::MesaSpread)
        );
    }
    let overrides: Vec<&ProgramResult> = results
        .iter()
        .filter(|r| r.directives.tolerance.is_some())
        .collect();
    if !overrides.is_empty() {
        let _ = writeln!(s);
        let _ = writeln!(s, "Tolerance overrides:");
        let _ = writeln!(s);
        for r in overrides {
            let t = r.directives.tolerance.as_ref().unwrap();
            let _ = writeln!(
                s,
                "- {}: {} — {}",
                md_escape(&r.name),
                t.tolerance.describe(),
                md_escape(&t.reason)
            );
        }
    }
    let failing: Vec<&ProgramResult> = results.iter().filter(|r| !r.passed()).collect();
    if !failing.is_empty() {
        let _ = writeln!(s);
        let _ = writeln!(s, "Failures:");
        let _ = writeln!(s);
        for r in failing {
            for f in r.failures() {
                let first = f.lines().next().unwrap_or("");
                let _ = writeln!(
                    s,
                    "- {}: {}",
                    md_escape(&r.name),
                    md_escape(&relative(first))
                );
            }
        }
    }
    s
}

fn md_escape(t: &str) -> String {
    t.replace('|', "\\|")
}

fn html_escape(t: &str) -> String {
    let mut o = String::with_capacity(t.len());
    for c in t.chars() {
        match c {
            '&' => o.push_str("&amp;"),
            '<' => o.push_str("&lt;"),
            '>' => o.push_str("&gt;"),
            '"' => o.push_str("&quot;"),
            _ => o.push(c),
        }
    }
    o
}

/// Relative path of an image from the report's directory.
fn img_src(file: &str) -> String {
    format!("img/{}", html_escape(file))
}

fn html_picture(r: &ProgramResult, v: Variant) -> String {
    if r.rendered.contains(&v) {
        let f = v.image_name(&r.name);
        format!(
            "<a href=\"{0}\"><img src=\"{0}\" alt=\"{1}\"></a>",
            img_src(&f),
            html_escape(&f)
        )
    } else {
        "<span class=\"missing\">no image</span>".to_string()
    }
}

fn html_pair_rows(r: &ProgramResult) -> String {
    let mut s = String::new();
    for p in Pair::ALL {
        let pr = r.pair(p);
        let class = match (&pr.tolerance, pr.passed()) {
            (None, _) => "info",
            (Some(_), true) => "pass",
            (Some(_), false) => "fail",
        };
        let tol = pr
            .tolerance
            .map(|t| t.describe())
            .unwrap_or_else(|| "information".to_string());
        let figures = match &pr.outcome {
            PairOutcome::Compared(m) => format!(
                "<td>{}</td><td>{:.3}</td><td>{:.3}</td><td>{:.3}</td><td>{}</td><td>{} ({:.3} %)</td>",
                m.max,
                m.mean,
                m.over1_pct,
                m.over2_pct,
                fmt_psnr(m.psnr),
                m.coverage,
                m.coverage_pct
            ),
            PairOutcome::Incomparable(e) => format!("<td colspan=\"6\">{}</td>", html_escape(e)),
            PairOutcome::NotRun => "<td colspan=\"6\">not compared (render missing)</td>".to_string(),
        };
        let _ = write!(
            s,
            "<tr class=\"{class}\"><th>{}</th>{figures}<td>{}</td></tr>",
            html_escape(&p.label()),
            html_escape(&tol)
        );
    }
    s
}

/// The HTML report; images are referenced relative to the report (`img/...`).
pub fn index_html(results: &[ProgramResult], selfcheck: bool) -> String {
    let totals = Totals::of(results);
    let mut s = String::new();
    s.push_str(
        "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">\n\
<title>gl_lite conformance</title>\n<style>\n\
body { font-family: sans-serif; margin: 1em; }\n\
table.main { border-collapse: collapse; }\n\
table.main > tbody > tr > td { border-top: 1px solid #999; vertical-align: top; padding: 6px; }\n\
img { width: 256px; image-rendering: pixelated; background: #888; }\n\
table.fig { border-collapse: collapse; font-size: 85%; }\n\
table.fig td, table.fig th { padding: 1px 6px; text-align: right; white-space: nowrap; }\n\
tr.pass > * { background: #d8f5d8; }\n\
tr.fail > * { background: #f8d0d0; }\n\
tr.info > * { background: #eeeeee; }\n\
td.pass { background: #d8f5d8; } td.fail { background: #f8d0d0; }\n\
pre { white-space: pre-wrap; max-width: 40em; font-size: 80%; }\n\
.missing { color: #a00; }\n\
</style></head><body>\n<h1>gl_lite conformance against Mesa</h1>\n",
    );
    let _ = writeln!(s, "<p><b>{}</b></p>", html_escape(&totals.headline()));
    for para in tolerance_notes(selfcheck).split("\n\n") {
        let para = para.trim().trim_matches('*');
        if !para.is_empty() {
            let _ = writeln!(s, "<p>{}</p>", html_escape(para));
        }
    }
    let _ = writeln!(
        s,
        "<p>Difference image: |gl_lite − llvmpipe| × {DIFF_GAIN} per channel, clamped.</p>"
    );
    s.push_str(
        "<table class=\"main\"><thead><tr><th>program</th><th>llvmpipe (reference)</th>\
<th>gl_lite</th><th>difference ×16</th><th>figures</th></tr></thead><tbody>\n",
    );
    for r in results {
        let status = if r.passed() { "pass" } else { "fail" };
        let mut info = format!(
            "<b>{}</b><br>{}<br><b>{}</b>",
            html_escape(&r.name),
            html_escape(&r.directives.description),
            status_word(r)
        );
        if let Some(t) = &r.directives.tolerance {
            let _ = write!(
                info,
                "<br>TOLERANCE {}: {}",
                html_escape(&t.tolerance.describe()),
                html_escape(&t.reason)
            );
        }
        if r.directives.background != DEFAULT_BACKGROUND {
            let _ = write!(info, "<br>background {:?}", r.directives.background);
        }
        let failures = r.failures();
        if !failures.is_empty() {
            let _ = write!(info, "<pre>{}</pre>", html_escape(&failures.join("\n")));
        }
        let diff = if r.diff_written {
            let f = diff_image_name(&r.name);
            format!(
                "<a href=\"{0}\"><img src=\"{0}\" alt=\"{1}\"></a>",
                img_src(&f),
                html_escape(&f)
            )
        } else {
            "<span class=\"missing\">no difference image</span>".to_string()
        };
        let _ = writeln!(
            s,
            "<tr><td class=\"{status}\">{info}</td><td>{}</td><td>{}</td><td>{diff}</td>\
<td><table class=\"fig\"><tr><th>pair</th><th>max</th><th>mean</th><th>&gt;1 %</th><th>&gt;2 %</th>\
<th>PSNR dB</th><th>coverage</th><th>tolerance</th></tr>{}</table></td></tr>",
            html_picture(r, Variant::Llvmpipe),
            html_picture(r, Variant::GlLite),
            html_pair_rows(r)
        );
    }
    s.push_str("</tbody></table>\n</body></html>\n");
    s
}
