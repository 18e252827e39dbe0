//! Points (OpenGL 1.5, section 3.3): a `size` x `size` square centred on the
//! point, rasterized through the triangle code, as llvmpipe draws non-smooth points.

use super::fragment::FragmentOps;
use super::framebuffer::Framebuffer;
use super::triangle::draw_triangle;
use super::{Rect, Shading, WinVertex};

pub fn draw_point(fb: &mut Framebuffer, ops: &FragmentOps, clip: Rect, p: &WinVertex, size: f32) {
    let h = size.max(1.0) * 0.5;
    let c = |dx: f32, dy: f32| WinVertex { x: p.x + dx, y: p.y + dy, ..*p };
    let (v0, v1, v2, v3) = (c(-h, -h), c(h, -h), c(h, h), c(-h, h));
    let flat = Shading::Flat { color: p.color, spec: p.spec };
    draw_triangle(fb, ops, clip, [&v0, &v1, &v2], flat);
    draw_triangle(fb, ops, clip, [&v0, &v2, &v3], flat);
}

#[cfg(test)]
mod tests {
    use super::*;
    use glam::Vec4;

    #[test]
    fn unit_point_covers_the_pixel_it_is_in() {
        let ops = FragmentOps { depth_func: None, depth_write: false, color_mask: [true; 4], color_sum: false };
        let mut fb = Framebuffer::new(8, 8, 0);
        let p = WinVertex { x: 3.3, y: 4.7, z: 0.0, inv_w: 1.0, color: Vec4::ONE, spec: Vec4::ZERO };
        draw_point(&mut fb, &ops, fb.bounds(), &p, 1.0);
        let lit: Vec<_> = (0..64).filter(|i| fb.color[*i][0] != 0).collect();
        assert_eq!(lit, vec![4 * 8 + 3]);
        let mut fb = Framebuffer::new(8, 8, 0);
        draw_point(&mut fb, &ops, fb.bounds(), &p, 3.0);
        assert_eq!(fb.color.iter().filter(|c| c[0] != 0).count(), 9);
    }
}
