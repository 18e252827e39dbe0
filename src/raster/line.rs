//! Line segments (OpenGL 1.5, section 3.4), rasterized the way llvmpipe does so
//! that edge pixels agree with the reference.
//!
//! The segment becomes a parallelogram `round(width)` pixels thick along the
//! minor axis (vertical for an x-major line, horizontal for a y-major one). Its
//! two ends are moved by up to half a pixel along the line so that the end
//! pixels follow the diamond-exit rule of section 3.4.1: the first pixel is drawn
//! when the segment leaves its diamond, the last one only when the segment
//! leaves its diamond too. Coverage is then decided by four integer edge
//! functions at pixel centres with the same tie rule as triangles.
//!
//! The endpoint tests are evaluated in the rasterizer's y-down frame (row 0 at
//! the top of the image), where llvmpipe evaluates them: their asymmetric
//! comparisons (`<=` on one side, `>` on the other) depend on that orientation.
//! Attributes interpolate along the major axis only, perspective-correctly, and
//! are constant across the line's width.

use super::fragment::{Fragment, FragmentOps, LineStipple};
use super::framebuffer::Framebuffer;
use super::{Rect, Shading, WinVertex};
use glam::Vec4;

const ONE: i64 = 256;

#[inline]
fn snap(v: f32) -> i64 {
    super::round::round_even_f64(v as f64 * ONE as f64)
}

/// The diamond-exit decision for one endpoint along the major axis.
/// `md`/`nd`: offsets of the point from its pixel centre along the major and
/// minor axes; `dm`/`dn`: the direction (start minus end) along them;
/// `frac_n`: the fractional minor coordinate; `slope`: dn / dm.
#[allow(clippy::too_many_arguments)]
fn exits(
    md: f32,
    nd: f32,
    dm: f32,
    dn: f32,
    frac_n: f32,
    slope: f32,
    start: bool,
    inclusive_zero: bool,
) -> bool {
    let sign = |x: f32| x >= 0.0;
    if md.abs() + nd.abs() < 0.5 {
        return start;
    }
    if start {
        if sign(md) == sign(-dm) {
            false
        } else if sign(-nd) != sign(dn) {
            true
        } else {
            let i = frac_n + md * slope;
            i < 1.0 && i > 0.0
        }
    } else if sign(md) != sign(-dm) {
        false
    } else if sign(-nd) == sign(dn) {
        true
    } else {
        let i = frac_n + md * slope;
        i < 1.0 && if inclusive_zero { i >= 0.0 } else { i > 0.0 }
    }
}

/// Rasterizes the segment `a`-`b`. `width` is rounded to whole pixels (at least 1).
/// With `stipple`, the counter continues from the previous segment and is
/// advanced past this one.
#[allow(clippy::too_many_arguments)]
pub fn draw_line(
    fb: &mut Framebuffer,
    ops: &FragmentOps,
    clip: Rect,
    a: &WinVertex,
    b: &WinVertex,
    width: f32,
    shading: Shading,
    stipple: Option<&mut LineStipple>,
) {
    let h = fb.height as f32;
    let x_major_axis = (b.x - a.x).abs() >= (b.y - a.y).abs();
    let stipple = stipple.map(|st| {
        let (ma, mb) = if x_major_axis { (a.x, b.x) } else { (a.y, b.y) };
        st.origin = ma.floor() as i32;
        st.dir = if mb >= ma { 1 } else { -1 };
        let seg = *st;
        st.counter = st
            .counter
            .saturating_add((mb.floor() - ma.floor()).abs() as i64);
        seg
    });
    // Into the rasterizer's frame: y down, samples at integer positions.
    let (x1, y1, x2, y2) = (a.x, h - a.y, b.x, h - b.y);
    let (dx, dy) = (x1 - x2, y1 - y2);
    if dx * dx + dy * dy == 0.0 || !(dx.is_finite() && dy.is_finite()) {
        return;
    }
    let diff = |v: f32| v - v.floor() - 0.5;
    let (x1d, y1d, x2d, mut y2d) = (diff(x1), diff(y1), diff(x2), diff(y2));
    let fixed_width = (width.max(1.0).round() as i64) * ONE;
    let half = fixed_width / 2;
    let frac = |v: f32| v - v.floor();
    // Corner positions (fixed point) in the y-down frame, in the order llvmpipe builds them.
    let (xs, ys): ([i64; 4], [i64; 4]);
    if dx.abs() >= dy.abs() {
        let dydx = dy / dx;
        if y2d == -0.5 && dy < 0.0 {
            y2d = 0.5;
        }
        let draw_start = exits(x1d, y1d, dx, dy, frac(y1), dydx, true, false);
        let draw_end = exits(x2d, y2d, dx, dy, frac(y2), dydx, false, false);
        let (mut xo, mut yo, mut xoe, mut yoe) = (0.0, 0.0, 0.0, 0.0);
        let (p, q) = if dx < 0.0 {
            // v2 is to the right of v1: swap so the first point is the right one.
            if (x1d <= 0.0) != draw_start {
                xoe = -x1d - 0.5;
                yoe = xoe * dydx;
            }
            if (x2d > 0.0) != draw_end {
                xo = -x2d - 0.5;
                yo = xo * dydx;
            }
            ((x2, y2), (x1, y1))
        } else {
            if (x1d > 0.0) != draw_start {
                xo = -x1d + 0.5;
                yo = xo * dydx;
            }
            if (x2d <= 0.0) != draw_end {
                xoe = -x2d + 0.5;
                yoe = xoe * dydx;
            }
            ((x1, y1), (x2, y2))
        };
        let (px, py) = (snap(p.0 + xo - 0.5), snap(p.1 + yo - 0.5));
        let (qx, qy) = (snap(q.0 + xoe - 0.5), snap(q.1 + yoe - 0.5));
        xs = [px, qx, qx, px];
        ys = [py - half, qy - half, qy + half, py + half];
    } else {
        let dxdy = dx / dy;
        let mut x2d = x2d;
        if x2d == -0.5 && dx < 0.0 {
            x2d = 0.5;
        }
        let draw_start = exits(y1d, x1d, dy, dx, frac(x1), dxdy, true, false);
        let draw_end = exits(y2d, x2d, dy, dx, frac(x2), dxdy, false, true);
        let (mut xo, mut yo, mut xoe, mut yoe) = (0.0, 0.0, 0.0, 0.0);
        let (p, q) = if dy > 0.0 {
            if (y1d >= 0.0) != draw_start {
                yoe = -y1d + 0.5;
                xoe = yoe * dxdy;
            }
            if (y2d < 0.0) != draw_end {
                yo = -y2d + 0.5;
                xo = yo * dxdy;
            }
            ((x2, y2), (x1, y1))
        } else {
            if (y1d < 0.0) != draw_start {
                yo = -y1d - 0.5;
                xo = yo * dxdy;
            }
            if (y2d >= 0.0) != draw_end {
                yoe = -y2d - 0.5;
                xoe = yoe * dxdy;
            }
            ((x1, y1), (x2, y2))
        };
        let (px, py) = (snap(p.0 + xo - 0.5), snap(p.1 + yo - 0.5));
        let (qx, qy) = (snap(q.0 + xoe - 0.5), snap(q.1 + yoe - 0.5));
        xs = [px - half, qx - half, qx + half, px + half];
        ys = [py, qy, qy, py];
    }
    let bx0 = (xs.iter().min().unwrap() + ONE - 1) >> 8;
    let bx1 = (xs.iter().max().unwrap() + ONE - 1) >> 8;
    let by0 = (ys.iter().min().unwrap() + ONE) >> 8;
    let by1 = (ys.iter().max().unwrap() + ONE) >> 8;
    // Only the pixels of the clip rectangle (rows run top down here): the segment
    // may reach far beyond it, and its bounding box with it.
    let fbh = fb.height;
    let bx0 = bx0.max(clip.x0.max(0) as i64);
    let bx1 = bx1.min(clip.x1.min(fb.width) as i64);
    let by0 = by0.max((fbh - clip.y1.min(fbh)) as i64);
    let by1 = by1.min((fbh - clip.y0.max(0)) as i64);
    if bx0 >= bx1 || by0 >= by1 {
        // Nothing to draw; also keeps the edge setup below away from segments far
        // outside the window, whose fixed-point products would overflow i64.
        return;
    }
    // Edge functions: the corners run top-right (or top-left), so the inside is
    // where c + dcdy * Y - dcdx * X > 0. Ties are included on left edges and on
    // edges along the image's bottom (large Y), GL's bottom-left convention.
    let mut planes = [(0i64, 0i64, 0i64); 4];
    for i in 0..4 {
        let j = (i + 1) % 4;
        let dcdx = ys[i] - ys[j];
        let dcdy = xs[i] - xs[j];
        let mut c = dcdx * xs[i] - dcdy * ys[i];
        if dcdx < 0 || (dcdx == 0 && dcdy < 0) {
            c += 1;
        }
        planes[i] = (dcdx, dcdy, c);
    }
    // Attribute interpolation along the major axis, in GL window coordinates.
    let x_major = dx.abs() >= dy.abs();
    let (ma, mb) = if x_major { (a.x, b.x) } else { (a.y, b.y) };
    let inv_len = 1.0 / (mb - ma);
    let w = fb.width as usize;
    for ry in by0..by1 {
        let gy = fbh - 1 - ry as i32;
        if gy < clip.y0 || gy >= clip.y1 || gy < 0 || gy >= fbh {
            continue;
        }
        for rx in bx0..bx1 {
            let gx = rx as i32;
            if gx < clip.x0 || gx >= clip.x1 || gx < 0 || gx >= fb.width {
                continue;
            }
            let (sx, sy) = (rx * ONE, ry * ONE);
            let inside = planes
                .iter()
                .all(|&(dcdx, dcdy, c)| c + dcdy * sy - dcdx * sx > 0);
            if !inside {
                continue;
            }
            let m = if x_major {
                gx as f32 + 0.5
            } else {
                gy as f32 + 0.5
            };
            let t = (m - ma) * inv_len;
            let z = a.z + (b.z - a.z) * t;
            let q = a.inv_w + (b.inv_w - a.inv_w) * t;
            let lerp = |u: Vec4, v: Vec4| (u * a.inv_w + (v * b.inv_w - u * a.inv_w) * t) / q;
            let (color, spec) = match shading {
                Shading::Flat { color, spec } => (color, spec),
                Shading::Smooth => (lerp(a.color, b.color), lerp(a.spec, b.spec)),
            };
            let fog = (a.fog * a.inv_w + (b.fog * b.inv_w - a.fog * a.inv_w) * t) / q;
            if let Some(st) = &stipple {
                if !st.passes(if x_major { gx } else { gy }) {
                    continue;
                }
            }
            let frag = Fragment {
                x: gx,
                y: gy,
                z,
                color,
                spec,
                fog,
            };
            ops.write(fb, gy as usize * w + gx as usize, &frag);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn wv(x: f32, y: f32) -> WinVertex {
        WinVertex {
            x,
            y,
            z: 0.0,
            inv_w: 1.0,
            color: Vec4::ONE,
            spec: Vec4::ZERO,
            fog: 0.0,
            tex: Vec4::ZERO,
        }
    }

    const OPS: FragmentOps = FragmentOps::simple(None);

    fn column_counts(a: WinVertex, b: WinVertex, width: f32) -> Vec<usize> {
        let mut fb = Framebuffer::new(16, 16, 0);
        let r = fb.bounds();
        draw_line(&mut fb, &OPS, r, &a, &b, width, Shading::Smooth, None);
        (0..16)
            .map(|x| (0..16).filter(|&y| fb.pixel(x, y)[0] != 0).count())
            .collect()
    }

    #[test]
    fn horizontal_line_covers_one_row_per_column() {
        let c = column_counts(wv(2.0, 5.3), wv(12.0, 5.3), 1.0);
        for (x, n) in c.iter().enumerate() {
            assert_eq!(*n, if (2..12).contains(&x) { 1 } else { 0 }, "column {x}");
        }
    }

    #[test]
    fn diagonal_line_has_no_gaps() {
        let c = column_counts(wv(1.0, 1.2), wv(14.0, 9.7), 1.0);
        for (x, n) in c.iter().enumerate().take(14).skip(1) {
            assert_eq!(*n, 1, "column {x}");
        }
    }

    #[test]
    fn wide_line_is_width_pixels_thick() {
        let c = column_counts(wv(2.0, 8.0), wv(12.0, 8.0), 3.0);
        assert_eq!(c[5], 3);
    }

    #[test]
    fn segment_far_beyond_the_clip_rectangle_only_visits_its_pixels() {
        // Found by fuzzing: the loops ran over the whole bounding box, ~1e15 pixels here.
        let start = std::time::Instant::now();
        let mut fb = Framebuffer::new(27, 1, 0);
        let r = fb.bounds();
        let (a, b) = (wv(-9.727525e17, 0.49998748), wv(-5.7980568e10, 0.49998748));
        draw_line(&mut fb, &OPS, r, &a, &b, 1.0, Shading::Smooth, None);
        let (a, b) = (wv(-1.0e9, 0.5), wv(2.0e9, 0.5));
        draw_line(&mut fb, &OPS, r, &a, &b, 255.0, Shading::Smooth, None);
        assert!(
            start.elapsed() < std::time::Duration::from_secs(1),
            "{:?}",
            start.elapsed()
        );
        assert!(
            fb.color.iter().all(|p| p[0] != 0),
            "the long segment covers the row"
        );
    }

    #[test]
    fn segment_near_the_end_of_the_int_range_is_skipped_without_overflow() {
        // Found by fuzzing: a viewport at x = 2^31 - 1 puts the segment there, and
        // the edge setup's fixed-point products overflowed i64 (debug builds panicked).
        let mut fb = Framebuffer::new(16, 16, 0);
        let r = fb.bounds();
        // |dcdx * x - dcdy * y| = 2 * (34000 * 256) * (2.147e9 * 256) > i64::MAX.
        let (a, b) = (
            wv(2.147e9, 2.147e9),
            wv(2.147e9 - 34000.0, 2.147e9 + 34000.0),
        );
        draw_line(&mut fb, &OPS, r, &a, &b, 255.0, Shading::Smooth, None);
        let (a, b) = (
            wv(-2.147e9, 2.147e9),
            wv(-2.147e9 + 34000.0, 2.147e9 + 34000.0),
        );
        draw_line(&mut fb, &OPS, r, &a, &b, 7.0, Shading::Smooth, None);
        assert!(fb.color.iter().all(|p| p[0] == 0));
    }
}
