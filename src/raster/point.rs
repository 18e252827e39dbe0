//! Points (OpenGL 1.5, section 3.3): the legacy non-antialiased rule, as llvmpipe
//! implements it for GL 1.x contexts. The size rounds to a whole number of
//! pixels `w`; an odd-sized point covers the `w x w` square centred on the pixel
//! the point lies in, an even-sized one the square whose centre is the pixel
//! corner nearest the point. The point's colour is constant.
//!
//! Positions are snapped to 1/256 pixel in the rasterizer's y-down frame, where a
//! point exactly on a pixel boundary belongs to the pixel above it in GL terms
//! (llvmpipe's bottom-edge adjustment).

use super::fragment::{Fragment, FragmentOps};
use super::framebuffer::Framebuffer;
use super::{Rect, WinVertex};

const ONE: i64 = 256;

pub fn draw_point(fb: &mut Framebuffer, ops: &FragmentOps, clip: Rect, p: &WinVertex, size: f32) {
    if !(p.x.is_finite() && p.y.is_finite()) {
        return;
    }
    let snap = |v: f32| super::round::round_even_f64(v as f64 * ONE as f64);
    let x0 = snap(p.x);
    let y0 = snap(fb.height as f32 - p.y) - 1;
    let fixed_width = ONE.max((snap(size) + ONE / 2 - 1) & !(ONE - 1));
    let w = fixed_width >> 8;
    let (bx, by) = if w == 1 {
        (x0 >> 8, y0 >> 8)
    } else if w & 1 == 1 {
        ((x0 >> 8) - (w - 1) / 2, (y0 >> 8) - (w - 1) / 2)
    } else {
        (((x0 + ONE / 2) >> 8) - w / 2, ((y0 + ONE / 2) >> 8) - w / 2)
    };
    let fw = fb.width as usize;
    for ry in by..by + w {
        let gy = fb.height as i64 - 1 - ry;
        if gy < clip.y0 as i64 || gy >= clip.y1 as i64 || gy < 0 || gy >= fb.height as i64 {
            continue;
        }
        for gx in bx..bx + w {
            if gx < clip.x0 as i64 || gx >= clip.x1 as i64 || gx < 0 || gx >= fb.width as i64 {
                continue;
            }
            let frag = Fragment {
                x: gx as i32,
                y: gy as i32,
                z: p.z,
                color: p.color,
                spec: p.spec,
                fog: p.fog,
            };
            ops.write(fb, gy as usize * fw + gx as usize, &frag);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use glam::Vec4;

    const OPS: FragmentOps = FragmentOps::simple(None);

    fn lit(x: f32, y: f32, size: f32) -> Vec<usize> {
        let mut fb = Framebuffer::new(8, 8, 0);
        let p = WinVertex {
            x,
            y,
            z: 0.0,
            inv_w: 1.0,
            color: Vec4::ONE,
            spec: Vec4::ZERO,
            fog: 0.0,
            tex: Vec4::ZERO,
        };
        let r = fb.bounds();
        draw_point(&mut fb, &OPS, r, &p, size);
        (0..64).filter(|i| fb.color[*i][0] != 0).collect()
    }

    #[test]
    fn unit_point_covers_the_pixel_it_is_in() {
        assert_eq!(lit(3.3, 4.7, 1.0), vec![4 * 8 + 3]);
    }

    #[test]
    fn odd_point_is_centred_on_its_pixel_and_even_on_the_nearest_corner() {
        assert_eq!(lit(3.3, 4.7, 3.0).len(), 9);
        let even = lit(3.3, 4.7, 2.0);
        // nearest corner to (3.3, 4.7) is (3, 5): pixels x 2..3, y 4..5
        assert_eq!(even, vec![4 * 8 + 2, 4 * 8 + 3, 5 * 8 + 2, 5 * 8 + 3]);
    }
}
