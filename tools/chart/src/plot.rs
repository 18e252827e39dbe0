//! The chart: time per frame against error, one panel per error measure.

use std::path::Path;

use plotters::coord::Shift;
use plotters::prelude::*;
use plotters::style::{register_font, FontStyle};

use crate::metrics::Error;
use crate::run::{Results, Row};
use crate::scenes::Method;

/// The font the chart's text is drawn with (Debian package fonts-dejavu-core).
pub const FONT: &str = "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf";

fn colour(m: Method) -> RGBColor {
    match m {
        Method::General => RGBColor(31, 119, 180),
        Method::Compiled => RGBColor(255, 127, 14),
        Method::Approx => RGBColor(44, 160, 44),
        Method::PerPixel => RGBColor(214, 39, 40),
        Method::Llvmpipe => RGBColor(148, 103, 189),
        Method::Softpipe => RGBColor(120, 80, 60),
    }
}

/// Errors below this are drawn at it on the logarithmic error axis (the CSV has the exact values).
pub const ERROR_FLOOR: f64 = 0.001;

fn y(e: Error) -> f64 {
    e.mean.max(ERROR_FLOOR)
}

/// Which error a panel shows.
#[derive(Clone, Copy)]
enum Measure {
    Conformance,
    Physical,
}

impl Measure {
    fn of(self, r: &Row) -> Option<Error> {
        match self {
            Measure::Conformance => r.conformance,
            Measure::Physical => r.physical,
        }
    }
    /// Where the legend covers no points: the exact methods sit on the floor of the
    /// conformance panel, and the physical errors fall to the lower right.
    fn legend_position(self) -> SeriesLabelPosition {
        match self {
            Measure::Conformance => SeriesLabelPosition::UpperRight,
            Measure::Physical => SeriesLabelPosition::LowerLeft,
        }
    }
    fn y_desc(self) -> &'static str {
        match self {
            Measure::Conformance => {
                "mean absolute error, all pixels (8-bit levels, log; < 0.001 drawn at 0.001)"
            }
            Measure::Physical => {
                "mean abs. error, pixels both cover (8-bit levels, log; < 0.001 drawn at 0.001)"
            }
        }
    }
    fn caption(self) -> &'static str {
        match self {
            Measure::Conformance => {
                "Conformance error: vs Mesa llvmpipe's image of the same program"
            }
            Measure::Physical => {
                "Physical shading error: vs analytic f64 Phong/Blinn truth, silhouette excluded"
            }
        }
    }
}

/// Loads the TTF once (plotters' ab_glyph backend keeps `&'static` font data).
fn load_font() -> Result<(), String> {
    static LOADED: std::sync::OnceLock<Result<(), String>> = std::sync::OnceLock::new();
    LOADED
        .get_or_init(|| {
            let bytes = std::fs::read(FONT).map_err(|e| {
                format!("{FONT}: {e} (install it with apt-get install -y fonts-dejavu-core)")
            })?;
            let bytes: &'static [u8] = Box::leak(bytes.into_boxed_slice());
            register_font("sans-serif", FontStyle::Normal, bytes)
                .map_err(|_| format!("{FONT}: not a usable TrueType font"))
        })
        .clone()
}

type DrawResult = Result<(), Box<dyn std::error::Error>>;

/// Draws the chart into a PNG of `width` x `height`.
pub fn write_png(results: &Results, path: &Path, width: u32, height: u32) -> Result<(), String> {
    load_font()?;
    let mut buf = vec![0u8; width as usize * height as usize * 3];
    draw(results, &mut buf, width, height).map_err(|e| format!("drawing the chart: {e}"))?;
    crate::ppm::save_png(path, width as usize, height as usize, &buf)
}

fn draw(results: &Results, buf: &mut [u8], width: u32, height: u32) -> DrawResult {
    let root = BitMapBackend::with_buffer(buf, (width, height)).into_drawing_area();
    root.fill(&WHITE)?;
    let root = root.titled(
        "gl_lite lighting methods: time per frame against error",
        ("sans-serif", 26),
    )?;
    let (left, right) = root.split_horizontally(width / 2);
    panel(results, &left, Measure::Conformance)?;
    panel(results, &right, Measure::Physical)?;
    root.present()?;
    Ok(())
}

fn panel(
    results: &Results,
    area: &DrawingArea<BitMapBackend, Shift>,
    measure: Measure,
) -> DrawResult {
    let points: Vec<(f64, f64)> = results
        .rows
        .iter()
        .filter_map(|r| measure.of(r).map(|e| (r.ms_per_frame, y(e))))
        .collect();
    let xmin = points
        .iter()
        .map(|p| p.0)
        .fold(f64::INFINITY, f64::min)
        .max(1e-3);
    let xmax = points
        .iter()
        .map(|p| p.0)
        .fold(0.0, f64::max)
        .max(xmin * 2.0);
    let ymax = points.iter().map(|p| p.1).fold(0.0, f64::max).max(1.0) * 1.6;
    let mut chart = ChartBuilder::on(area)
        .caption(measure.caption(), ("sans-serif", 17))
        .margin(12)
        .x_label_area_size(48)
        .y_label_area_size(64)
        .build_cartesian_2d(
            (xmin / 1.25..xmax * 1.25).log_scale(),
            (ERROR_FLOOR / 1.5..ymax).log_scale(),
        )?;
    chart
        .configure_mesh()
        .x_desc("time per frame (ms, log scale)")
        .y_desc(measure.y_desc())
        .axis_desc_style(("sans-serif", 16))
        .label_style(("sans-serif", 13))
        .draw()?;

    // Tessellation sweeps as lines: solid with dots for gluSphere, thin with crosses for
    // glutSolidSphere; the default method's points carry their slice counts.
    for (scene, thick) in [("sweep_gluSphere", 2), ("sweep_glutSolidSphere", 1)] {
        for m in [
            Method::Compiled,
            Method::Approx,
            Method::PerPixel,
            Method::Llvmpipe,
        ] {
            let mut line: Vec<(f64, f64, u32)> = results
                .rows
                .iter()
                .filter(|r| r.config.scene == scene && r.method == m)
                .filter_map(|r| {
                    measure
                        .of(r)
                        .map(|e| (r.ms_per_frame, y(e), r.config.slices.unwrap_or(0)))
                })
                .collect();
            line.sort_by_key(|p| p.2);
            if line.is_empty() {
                continue;
            }
            let c = colour(m);
            chart.draw_series(LineSeries::new(
                line.iter().map(|p| (p.0, p.1)),
                c.stroke_width(thick),
            ))?;
            if thick == 2 {
                chart.draw_series(line.iter().map(|p| Circle::new((p.0, p.1), 3, c.filled())))?;
            } else {
                chart.draw_series(
                    line.iter()
                        .map(|p| Cross::new((p.0, p.1), 4, c.stroke_width(1))),
                )?;
            }
            if m == Method::Compiled {
                chart.draw_series(line.iter().map(|p| {
                    Text::new(
                        format!("{}", p.2),
                        (p.0, p.1),
                        ("sans-serif", 12).into_font().color(&BLACK),
                    )
                }))?;
            }
        }
    }

    // The fixed scenes: one marker shape per scene, one colour per method. General is a large
    // ring so that compiled (identical, a dot inside it) stays visible.
    for m in Method::ALL {
        let c = colour(m);
        let mut first = true;
        for scene in ["sphere", "plane", "eight_lights"] {
            let pts: Vec<(f64, f64)> = results
                .rows
                .iter()
                .filter(|r| r.config.scene == scene && r.method == m)
                .filter_map(|r| measure.of(r).map(|e| (r.ms_per_frame, y(e))))
                .collect();
            let size = if m == Method::General { 9 } else { 5 };
            let style = if m == Method::General {
                c.stroke_width(2)
            } else {
                c.filled()
            };
            let anno = match scene {
                "sphere" => chart.draw_series(pts.iter().map(|&p| Circle::new(p, size, style)))?,
                "plane" => chart.draw_series(pts.iter().map(|&p| {
                    EmptyElement::at(p) + Rectangle::new([(-size, -size), (size, size)], style)
                }))?,
                _ => chart
                    .draw_series(pts.iter().map(|&p| TriangleMarker::new(p, size + 2, style)))?,
            };
            if first {
                first = false;
                anno.label(m.label()).legend(move |(x, y)| {
                    Rectangle::new([(x, y - 5), (x + 14, y + 5)], c.filled())
                });
            }
        }
    }
    // Legend entries for the marker shapes and the sweep lines.
    let grey = RGBColor(60, 60, 60);
    chart
        .draw_series(std::iter::empty::<Circle<(f64, f64), i32>>())?
        .label("scene (a) sphere, 16 slices")
        .legend(move |(x, y)| Circle::new((x + 7, y), 5, grey.filled()));
    chart
        .draw_series(std::iter::empty::<Circle<(f64, f64), i32>>())?
        .label("scene (b) plane, 4 quads, spotlight")
        .legend(move |(x, y)| Rectangle::new([(x + 2, y - 5), (x + 12, y + 5)], grey.filled()));
    chart
        .draw_series(std::iter::empty::<Circle<(f64, f64), i32>>())?
        .label("scene (c) eight lights")
        .legend(move |(x, y)| TriangleMarker::new((x + 7, y), 7, grey.filled()));
    chart
        .draw_series(std::iter::empty::<Circle<(f64, f64), i32>>())?
        .label("sweep gluSphere 8..128 slices (labels)")
        .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 16, y)], grey.stroke_width(2)));
    chart
        .draw_series(std::iter::empty::<Circle<(f64, f64), i32>>())?
        .label("sweep glutSolidSphere 8..128 slices")
        .legend(move |(x, y)| Cross::new((x + 8, y), 4, grey.stroke_width(1)));
    chart
        .configure_series_labels()
        .label_font(("sans-serif", 13))
        .background_style(WHITE.mix(0.85))
        .border_style(BLACK)
        .position(measure.legend_position())
        .draw()?;
    Ok(())
}
