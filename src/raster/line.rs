//! Line segments (OpenGL 1.5, section 3.4), rasterized as llvmpipe does: as a
//! parallelogram `width` pixels thick along the minor axis (vertical for an
//! x-major line, horizontal for a y-major one), through the triangle code and its
//! tie rule. Colours interpolate along the segment and are constant across it.

use super::fragment::FragmentOps;
use super::framebuffer::Framebuffer;
use super::triangle::draw_triangle;
use super::{Rect, Shading, WinVertex};

/// Rasterizes the segment `a`-`b` of the given width (at least 1 pixel).
pub fn draw_line(fb: &mut Framebuffer, ops: &FragmentOps, clip: Rect, a: &WinVertex, b: &WinVertex, width: f32, shading: Shading) {
    let (dx, dy) = (b.x - a.x, b.y - a.y);
    if dx == 0.0 && dy == 0.0 {
        return;
    }
    let half = width.max(1.0) * 0.5;
    let x_major = dx.abs() >= dy.abs();
    let (ox, oy) = if x_major { (0.0, half) } else { (half, 0.0) };
    let corner = |v: &WinVertex, s: f32| WinVertex { x: v.x + ox * s, y: v.y + oy * s, ..*v };
    let (a0, a1, b0, b1) = (corner(a, -1.0), corner(a, 1.0), corner(b, -1.0), corner(b, 1.0));
    draw_triangle(fb, ops, clip, [&a0, &b0, &b1], shading);
    draw_triangle(fb, ops, clip, [&a0, &b1, &a1], shading);
}

#[cfg(test)]
mod tests {
    use super::*;
    use glam::Vec4;

    fn wv(x: f32, y: f32) -> WinVertex {
        WinVertex { x, y, z: 0.0, inv_w: 1.0, color: Vec4::ONE, spec: Vec4::ZERO }
    }

    const OPS: FragmentOps =
        FragmentOps { depth_func: None, depth_write: false, color_mask: [true; 4], color_sum: false };

    #[test]
    fn horizontal_line_covers_one_row_per_column() {
        let mut fb = Framebuffer::new(16, 16, 0);
        draw_line(&mut fb, &OPS, fb.bounds(), &wv(2.0, 5.3), &wv(12.0, 5.3), 1.0, Shading::Smooth);
        for x in 0..16 {
            let n = (0..16).filter(|&y| fb.pixel(x, y)[0] != 0).count();
            assert_eq!(n, if (2..12).contains(&x) { 1 } else { 0 }, "column {x}");
        }
    }

    #[test]
    fn diagonal_line_has_no_gaps() {
        let mut fb = Framebuffer::new(16, 16, 0);
        draw_line(&mut fb, &OPS, fb.bounds(), &wv(1.0, 1.2), &wv(14.0, 9.7), 1.0, Shading::Smooth);
        for x in 1..14 {
            let n = (0..16).filter(|&y| fb.pixel(x, y)[0] != 0).count();
            assert_eq!(n, 1, "column {x}");
        }
    }

    #[test]
    fn wide_line_is_width_pixels_thick() {
        let mut fb = Framebuffer::new(16, 16, 0);
        draw_line(&mut fb, &OPS, fb.bounds(), &wv(2.0, 8.0), &wv(12.0, 8.0), 3.0, Shading::Smooth);
        let n = (0..16).filter(|&y| fb.pixel(5, y)[0] != 0).count();
        assert_eq!(n, 3);
    }
}
