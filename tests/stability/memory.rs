//! Ten million vertices in one glBegin/glEnd: no crash, a correct image, and
//! memory that does not grow with the vertex count.

use super::scene::*;
use super::target::*;
use gl_lite::ffi::enums::*;
use gl_lite::ffi::gl::*;

const VERTICES: usize = 10_000_000;

/// Growth of the process's peak resident set that a batch flushed in bounded
/// chunks stays far below whatever the vertex count; holding all ten million
/// vertices (position, normal, colour, texture coordinate, edge flag: 61 bytes
/// each, plus the pipeline's per-vertex arrays) needs well over a gigabyte.
const PEAK_GROWTH_BOUND_MB: f64 = 64.0;

fn status_kb(key: &str) -> Option<f64> {
    let s = std::fs::read_to_string("/proc/self/status").ok()?;
    let line = s.lines().find(|l| l.starts_with(key))?;
    line.split_whitespace().nth(1)?.parse().ok()
}

/// Resets VmHWM to the current RSS (Linux >= 4.0); false where that is not allowed.
fn reset_peak() -> bool {
    std::fs::write("/proc/self/clear_refs", "5").is_ok()
}

/// Draws VERTICES / 3 lit triangles, each about a quarter pixel across, sweeping the image.
fn ten_million_vertices() -> (Image, f64, f64) {
    let t = Target::new(64, 64);
    ortho2d();
    standard_lighting();
    lightv(GL_LIGHT0, GL_POSITION, [0.3, 0.4, 1.0, 0.0]);
    glNormal3f(0.0, 0.0, 1.0);
    let peak_ok = reset_peak();
    let rss0 = status_kb("VmHWM:").unwrap_or(0.0);
    glBegin(GL_TRIANGLES);
    let n = VERTICES / 3;
    let cols = 1825; // cols * cols ~ n: the triangles sweep the whole image once
    for i in 0..n {
        let (cx, cy) = ((i % cols) as f32, ((i / cols) % cols) as f32);
        let (x, y) = (-1.0 + 2.0 * cx / cols as f32, -1.0 + 2.0 * cy / cols as f32);
        let d = 2.0 / cols as f32 * 0.9;
        glVertex2f(x, y);
        glVertex2f(x + d, y);
        glVertex2f(x, y + d);
    }
    glEnd();
    let img = t.finish();
    let peak = status_kb("VmHWM:").unwrap_or(0.0);
    assert_eq!(errors(), vec![]);
    let growth_mb = (peak - rss0) / 1024.0;
    let rss_mb = status_kb("VmRSS:").unwrap_or(0.0) / 1024.0;
    eprintln!(
        "ten million vertices: peak RSS grew by {growth_mb:.0} MB (VmHWM reset: {peak_ok}); RSS after {rss_mb:.0} MB"
    );
    (img, growth_mb, rss_mb)
}

#[test]
fn ten_million_vertices_in_one_begin_end_render_correctly() {
    let _s = serial();
    let (img, _, _) = ten_million_vertices();
    // A tiny triangle covers the pixel centres that fall in it: a sparse, uniform pattern.
    let (_, _, lit) = img
        .pixels()
        .find(|p| p.2[..3] != BG)
        .expect("the triangles were drawn");
    img.assert_only(
        &[[lit[0], lit[1], lit[2]]],
        0,
        "ten million vertices: one lit colour",
    );
    let n = img.count_non_bg();
    assert!(n > 64 * 64 / 5 && n < 64 * 64, "{n} pixels covered");
    // The lit colour is the directional light's on the standard material.
    assert!(lit[0] > rgb8(ambient_only_colour())[0] + 50);
}

#[test]
fn ten_million_vertices_in_one_begin_end_use_bounded_memory() {
    let _s = serial();
    let (_, growth_mb, _) = ten_million_vertices();
    assert!(
        growth_mb < PEAK_GROWTH_BOUND_MB,
        "peak RSS grew by {growth_mb:.0} MB for one glBegin/glEnd (bound {PEAK_GROWTH_BOUND_MB} MB)"
    );
}
