//! Per-fragment operations (OpenGL 1.5, sections 3.9-3.11 and 4.1), in the
//! spec's order: colour sum (primary plus separate specular), fog, polygon
//! stipple, alpha test, depth test, blending, colour mask. Scissoring is applied
//! by the rasterizers' clip rectangle.
//!
//! Blending runs on the 8-bit values (source converted first), as llvmpipe blends
//! 8-bit render targets.

use super::framebuffer::PixelTarget;
use crate::core::types::{BlendEquation, BlendFactor, CompareFunc, FogMode};
use glam::Vec4;

/// Blend state of a primitive.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Blend {
    pub src: BlendFactor,
    pub dst: BlendFactor,
    pub equation: BlendEquation,
    pub constant: Vec4,
}

/// Fog state of a primitive (the fog coordinate comes per fragment).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Fog {
    pub mode: FogMode,
    pub density: f32,
    pub start: f32,
    pub end: f32,
    pub color: Vec4,
}

impl Fog {
    /// The fog factor f of section 3.10 for fog coordinate `c`, clamped to [0, 1].
    #[inline]
    pub fn factor(&self, c: f32) -> f32 {
        let f = match self.mode {
            FogMode::Linear => {
                let d = self.end - self.start;
                if d != 0.0 {
                    (self.end - c) / d
                } else {
                    1.0
                }
            }
            FogMode::Exp => (-self.density * c).exp(),
            FogMode::Exp2 => {
                let dc = self.density * c;
                (-(dc * dc)).exp()
            }
        };
        f.max(0.0).min(1.0)
    }
}

/// Fragment state a primitive is drawn with.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FragmentOps {
    /// `Some(func)` when `GL_DEPTH_TEST` is enabled (and the buffer has depth).
    pub depth_func: Option<CompareFunc>,
    pub depth_write: bool,
    pub color_mask: [bool; 4],
    /// Add the secondary colour (separate specular) to the primary.
    pub color_sum: bool,
    pub fog: Option<Fog>,
    pub alpha_test: Option<(CompareFunc, f32)>,
    pub blend: Option<Blend>,
    /// Polygon stipple rows (bottom row first); `None` when disabled or not a polygon.
    pub stipple: Option<[u32; 32]>,
    /// Polygon offset (factor, units) for this primitive, if enabled for its mode.
    pub offset: Option<(f32, f32)>,
}

impl FragmentOps {
    /// Depth test and plain colour write only.
    pub const fn simple(depth_func: Option<CompareFunc>) -> Self {
        FragmentOps {
            depth_func,
            depth_write: true,
            color_mask: [true; 4],
            color_sum: false,
            fog: None,
            alpha_test: None,
            blend: None,
            stipple: None,
            offset: None,
        }
    }
}

/// Line stipple state along a strip (section 3.4.2): the pattern repeats every
/// 16 * factor fragments, counted along the major axis from the strip's start.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LineStipple {
    pub factor: i32,
    pub pattern: u16,
    /// Stipple counter at the first pixel of the current segment.
    pub counter: i64,
    /// Major-axis pixel coordinate of that first pixel and the direction of travel.
    pub origin: i32,
    pub dir: i32,
}

impl LineStipple {
    pub fn new(factor: i32, pattern: u16) -> Self {
        LineStipple {
            factor: factor.clamp(1, 256),
            pattern,
            counter: 0,
            origin: 0,
            dir: 1,
        }
    }

    /// Whether the fragment at major-axis pixel `m` of the current segment is drawn.
    #[inline]
    pub fn passes(&self, m: i32) -> bool {
        let s = self.counter + ((m - self.origin) * self.dir) as i64;
        let bit = (s.max(0) / self.factor as i64) % 16;
        self.pattern & (1 << bit) != 0
    }
}

/// Float colour component to 8 bits: clamp, scale by 255, round to nearest with
/// ties to even (what Mesa's llvmpipe produces).
#[inline]
pub fn to_unorm8(c: f32) -> u8 {
    super::round::round_even_small(c.max(0.0).min(1.0) * 255.0) as u8
}

/// [`to_unorm8`] of every channel, four at a time: `Vec4::max` and `Vec4::min`
/// give 0 for NaN as `f32::max` does, and the rounding is
/// [`super::round::round_even_small`]'s addition.
#[inline]
pub fn to_rgba8(c: Vec4) -> [u8; 4] {
    const MAGIC: f32 = 12_582_912.0; // 1.5 * 2^23
    let v = c.max(Vec4::ZERO).min(Vec4::ONE) * 255.0 + Vec4::splat(MAGIC);
    v.to_array()
        .map(|x| ((x.to_bits() & 0x007F_FFFF) - (1 << 22)) as u8)
}

/// One fragment's interpolated values.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Fragment {
    pub x: i32,
    pub y: i32,
    pub z: f32,
    pub color: Vec4,
    pub spec: Vec4,
    pub fog: f32,
}

impl FragmentOps {
    /// Whether the depth test may run before the colour is computed: nothing
    /// that comes before it in the spec's order (alpha test) can discard the
    /// fragment, and the stipple test is independent of the colour.
    #[inline]
    pub fn early_depth(&self) -> bool {
        self.alpha_test.is_none()
    }

    /// The depth test alone (for [`FragmentOps::early_depth`]): returns whether the
    /// fragment survives and updates the depth buffer as the full path would.
    #[inline]
    pub fn depth_only<T: PixelTarget>(
        &self,
        fb: &mut T,
        idx: usize,
        x: i32,
        y: i32,
        z: f32,
    ) -> bool {
        if let Some(rows) = &self.stipple {
            if rows[(y & 31) as usize] & (1u32 << (31 - (x & 31))) == 0 {
                return false;
            }
        }
        if let Some(func) = self.depth_func {
            let zf = fb.depth_to_fixed(z);
            let d = fb.depth_mut(idx);
            if !func.test(zf, *d) {
                return false;
            }
            if self.depth_write {
                *d = zf;
            }
        }
        true
    }

    /// Colour operations after an early depth test passed.
    #[inline]
    pub fn write_color<T: PixelTarget>(&self, fb: &mut T, idx: usize, f: &Fragment) {
        let c = self.shade(f);
        self.store(fb, idx, c);
    }

    /// The colour sum (section 3.9): primary plus secondary colour when it is
    /// enabled, clamped to 1.
    #[inline]
    pub fn color_sum_of(&self, color: Vec4, spec: Vec4) -> Vec4 {
        if self.color_sum {
            (color + Vec4::new(spec.x, spec.y, spec.z, 0.0)).min(Vec4::ONE)
        } else {
            color
        }
    }

    /// Colour sum and fog (sections 3.9, 3.10).
    #[inline]
    fn shade(&self, f: &Fragment) -> Vec4 {
        let mut c = self.color_sum_of(f.color, f.spec);
        if let Some(fog) = &self.fog {
            let k = fog.factor(f.fog);
            let rgb = c.truncate() * k + fog.color.truncate() * (1.0 - k);
            c = rgb.extend(c.w);
        }
        c
    }

    /// Blending and the masked write.
    #[inline]
    fn store<T: PixelTarget>(&self, fb: &mut T, idx: usize, c: Vec4) {
        let mut rgba = to_rgba8(c);
        let px = fb.color_mut(idx);
        if let Some(b) = &self.blend {
            rgba = blend(b, rgba, *px);
        }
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

    /// Runs the per-fragment operations for `f` and writes the result.
    #[inline]
    pub fn write<T: PixelTarget>(&self, fb: &mut T, idx: usize, f: &Fragment) {
        if let Some(rows) = &self.stipple {
            if rows[(f.y & 31) as usize] & (1u32 << (31 - (f.x & 31))) == 0 {
                return;
            }
        }
        let mut c = f.color;
        if self.color_sum {
            c = (c + Vec4::new(f.spec.x, f.spec.y, f.spec.z, 0.0)).min(Vec4::ONE);
        }
        if let Some(fog) = &self.fog {
            let k = fog.factor(f.fog);
            let rgb = c.truncate() * k + fog.color.truncate() * (1.0 - k);
            c = rgb.extend(c.w);
        }
        if let Some((func, r)) = self.alpha_test {
            // Compared at the colour buffer's 8-bit precision, as llvmpipe does.
            if !func.test(to_unorm8(c.w), to_unorm8(r)) {
                return;
            }
        }
        if let Some(func) = self.depth_func {
            let zf = fb.depth_to_fixed(f.z);
            let d = fb.depth_mut(idx);
            if !func.test(zf, *d) {
                return;
            }
            if self.depth_write {
                *d = zf;
            }
        }
        let mut rgba = to_rgba8(c);
        let px = fb.color_mut(idx);
        if let Some(b) = &self.blend {
            rgba = blend(b, rgba, *px);
        }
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

/// Blends 8-bit source `s` onto destination `d` (section 4.1.8).
fn blend(b: &Blend, s: [u8; 4], d: [u8; 4]) -> [u8; 4] {
    let sv = Vec4::from_array(s.map(|v| v as f32 / 255.0));
    let dv = Vec4::from_array(d.map(|v| v as f32 / 255.0));
    let factor = |f: BlendFactor| -> Vec4 {
        match f {
            BlendFactor::Zero => Vec4::ZERO,
            BlendFactor::One => Vec4::ONE,
            BlendFactor::SrcColor => sv,
            BlendFactor::OneMinusSrcColor => Vec4::ONE - sv,
            BlendFactor::DstColor => dv,
            BlendFactor::OneMinusDstColor => Vec4::ONE - dv,
            BlendFactor::SrcAlpha => Vec4::splat(sv.w),
            BlendFactor::OneMinusSrcAlpha => Vec4::splat(1.0 - sv.w),
            BlendFactor::DstAlpha => Vec4::splat(dv.w),
            BlendFactor::OneMinusDstAlpha => Vec4::splat(1.0 - dv.w),
            BlendFactor::SrcAlphaSaturate => {
                let f = sv.w.min(1.0 - dv.w);
                Vec4::new(f, f, f, 1.0)
            }
            BlendFactor::ConstantColor => b.constant,
            BlendFactor::OneMinusConstantColor => Vec4::ONE - b.constant,
            BlendFactor::ConstantAlpha => Vec4::splat(b.constant.w),
            BlendFactor::OneMinusConstantAlpha => Vec4::splat(1.0 - b.constant.w),
        }
    };
    let out = match b.equation {
        BlendEquation::Add => sv * factor(b.src) + dv * factor(b.dst),
        BlendEquation::Subtract => sv * factor(b.src) - dv * factor(b.dst),
        BlendEquation::ReverseSubtract => dv * factor(b.dst) - sv * factor(b.src),
        BlendEquation::Min => sv.min(dv),
        BlendEquation::Max => sv.max(dv),
    };
    to_rgba8(out)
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

    #[test]
    fn rgba8_matches_unorm8_of_each_channel() {
        let special = [
            f32::NAN,
            -f32::NAN,
            f32::INFINITY,
            -f32::INFINITY,
            0.0,
            -0.0,
            1.0,
            -1.0,
            f32::MIN_POSITIVE,
            0.5 / 255.0,
            1.5 / 255.0,
            254.5 / 255.0,
            1.0 + f32::EPSILON,
            1.0 - f32::EPSILON / 2.0,
            3.0e38,
        ];
        let mut vals: Vec<f32> = special.to_vec();
        let mut seed = 0x2545_f491_u32;
        for _ in 0..4000 {
            seed ^= seed << 13;
            seed ^= seed >> 17;
            seed ^= seed << 5;
            vals.push(seed as f32 / u32::MAX as f32 * 1.2 - 0.1);
            vals.push((seed % 512) as f32 / 510.0); // near ties
        }
        for w in vals.windows(4) {
            let c = Vec4::new(w[0], w[1], w[2], w[3]);
            let want = [
                to_unorm8(w[0]),
                to_unorm8(w[1]),
                to_unorm8(w[2]),
                to_unorm8(w[3]),
            ];
            assert_eq!(to_rgba8(c), want, "{c:?}");
        }
    }

    #[test]
    fn src_alpha_blend_mixes_half_and_half() {
        let b = Blend {
            src: BlendFactor::SrcAlpha,
            dst: BlendFactor::OneMinusSrcAlpha,
            equation: BlendEquation::Add,
            constant: Vec4::ZERO,
        };
        let out = blend(&b, [255, 0, 0, 128], [0, 0, 255, 255]);
        assert_eq!(out[0], 128);
        assert_eq!(out[2], 127);
    }

    #[test]
    fn linear_fog_factor_runs_from_one_to_zero() {
        let f = Fog {
            mode: FogMode::Linear,
            density: 1.0,
            start: 1.0,
            end: 3.0,
            color: Vec4::ZERO,
        };
        assert_eq!(f.factor(1.0), 1.0);
        assert_eq!(f.factor(2.0), 0.5);
        assert_eq!(f.factor(9.0), 0.0);
        let e = Fog {
            mode: FogMode::Exp2,
            density: 0.5,
            start: 0.0,
            end: 1.0,
            color: Vec4::ZERO,
        };
        assert!((e.factor(2.0) - (-1.0f32).exp()).abs() < 1e-6);
    }
}
