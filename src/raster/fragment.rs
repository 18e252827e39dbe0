//! Per-fragment operations (OpenGL 1.5, chapter 4.1): the depth test and the
//! masked colour write, plus the colour sum of section 3.9 (primary plus
//! secondary colour when separate specular is on).

use super::framebuffer::Framebuffer;
use crate::core::types::CompareFunc;
use glam::Vec4;

/// Fragment state a primitive is drawn with.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FragmentOps {
    /// `Some(func)` when `GL_DEPTH_TEST` is enabled (and the buffer has depth).
    pub depth_func: Option<CompareFunc>,
    pub depth_write: bool,
    pub color_mask: [bool; 4],
    /// Add the secondary colour (separate specular) to the primary.
    pub color_sum: bool,
}

/// Float colour component to 8 bits: clamp, scale by 255, round to nearest with
/// ties to even (what Mesa's llvmpipe produces).
#[inline]
pub fn to_unorm8(c: f32) -> u8 {
    (c.max(0.0).min(1.0) * 255.0).round_ties_even() as u8
}

#[inline]
pub fn to_rgba8(c: Vec4) -> [u8; 4] {
    [
        to_unorm8(c.x),
        to_unorm8(c.y),
        to_unorm8(c.z),
        to_unorm8(c.w),
    ]
}

impl FragmentOps {
    /// Depth test and colour write for the fragment at buffer index `idx`.
    #[inline]
    pub fn write(&self, fb: &mut Framebuffer, idx: usize, z: f32, color: Vec4, spec: Vec4) {
        if let Some(func) = self.depth_func {
            let zf = fb.depth_to_fixed(z);
            let stored = fb.depth[idx];
            if !func.test(zf, stored) {
                return;
            }
            if self.depth_write {
                fb.depth[idx] = zf;
            }
        }
        let c = if self.color_sum {
            let s = color + Vec4::new(spec.x, spec.y, spec.z, 0.0);
            s.min(Vec4::ONE)
        } else {
            color
        };
        let rgba = to_rgba8(c);
        let px = &mut fb.color[idx];
        if self.color_mask == [true; 4] {
            *px = rgba;
        } else {
            for k in 0..4 {
                if self.color_mask[k] {
                    px[k] = rgba[k];
                }
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn unorm8_rounds_ties_to_even() {
        assert_eq!(to_unorm8(0.5), 128); // 127.5 -> 128 (even)
        assert_eq!(to_unorm8(1.5 / 255.0), 2);
        assert_eq!(to_unorm8(2.5 / 255.0), 2);
        assert_eq!(to_unorm8(-1.0), 0);
        assert_eq!(to_unorm8(f32::NAN), 0);
        assert_eq!(to_unorm8(7.0), 255);
    }
}
