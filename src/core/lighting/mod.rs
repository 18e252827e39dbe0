//! Per-vertex lighting: the equation of OpenGL 1.5, section 2.14.1.
//!
//! Two implementations of the same equation live side by side, as tiny-skia keeps
//! its high- and low-precision pipelines:
//! - [`general`] evaluates every term for every light exactly as the spec writes it.
//!   It is the reference: short, obviously right, slow.
//! - [`compiled`] turns the lighting state into a [`compiled::CompiledLighting`]
//!   once per state change (Mesa builds its fixed-function vertex program from a
//!   state key the same way) and then evaluates only the terms that state enables:
//!   no spot math without a spotlight, no attenuation for directional lights or
//!   unit attenuation, a constant half vector for an infinite light with an infinite
//!   viewer, no back colour without two-sided lighting.
//!
//! Both perform the same floating-point operations in the same order for every
//! term they do evaluate (a skipped term is a multiplication by exactly 1 or an
//! addition of exactly 0 in the general path), so their results are bit-identical;
//! `tests` checks that on randomized states.
//!
//! Where the spec leaves room the behaviour follows Mesa 22.3 (see each function).
//!
//! A third, opt-in implementation, [`approx`], trades exactness for speed (power
//! tables, fast reciprocal square root) within an error bound its module states.

pub mod approx;
pub mod compiled;
pub mod general;
pub mod later;

use glam::Vec4;

/// The colours lighting produces for one vertex and one face, clamped to [0, 1]
/// (section 2.14.6). `secondary` is zero unless `GL_SEPARATE_SPECULAR_COLOR`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LitColor {
    pub primary: Vec4,
    pub secondary: Vec4,
}

impl LitColor {
    /// Black, with no secondary colour: the colour of a vertex not lit (yet).
    pub const ZERO: LitColor = LitColor {
        primary: Vec4::ZERO,
        secondary: Vec4::ZERO,
    };
}

/// Colour material as the specialized paths keep it (section 2.14.3): the face
/// and mode when `GL_COLOR_MATERIAL` is enabled.
pub(crate) fn color_material_of(
    state: &crate::core::light::LightingState,
) -> Option<(
    crate::core::types::Face,
    crate::core::types::ColorMaterialMode,
)> {
    let cm = state.color_material;
    cm.enabled.then_some((cm.face, cm.mode))
}

/// The colour-material mode that applies to the front or (`back`) the back face.
pub(crate) fn tracked_mode(
    color_material: Option<(
        crate::core::types::Face,
        crate::core::types::ColorMaterialMode,
    )>,
    back: bool,
) -> Option<crate::core::types::ColorMaterialMode> {
    color_material.and_then(|(face, mode)| {
        let applies = if back {
            face.includes_back()
        } else {
            face.includes_front()
        };
        applies.then_some(mode)
    })
}

/// `1 / (k0 + k1 d + k2 d^2)`, kept finite: all-zero constants give `f32::MAX`
/// rather than infinity so that a black term stays black instead of NaN.
#[inline]
pub(crate) fn attenuation(k: [f32; 3], d: f32) -> f32 {
    // A zero coefficient contributes nothing, even for an infinite distance.
    let mut denom = k[0];
    if k[1] != 0.0 {
        denom += k[1] * d;
    }
    if k[2] != 0.0 {
        denom += k[2] * (d * d);
    }
    let a = 1.0 / denom;
    if a.is_nan() {
        0.0
    } else {
        a.min(f32::MAX)
    }
}

/// Cosine of the spot cutoff, clamped at 0 as Mesa does.
#[inline]
pub(crate) fn cos_cutoff(cutoff_deg: f32) -> f32 {
    ((cutoff_deg as f64).to_radians().cos() as f32).max(0.0)
}

/// The spot factor for a unit vector `vp` from the vertex to the light (section 2.14.1):
/// zero outside the cone (strictly: a vertex exactly on the cone gets nothing, as in Mesa).
#[inline]
pub(crate) fn spot_factor(
    vp: glam::Vec3,
    dir_unit: glam::Vec3,
    cos_cut: f32,
    exponent: f32,
) -> f32 {
    let c = (-vp).dot(dir_unit);
    if c > cos_cut {
        c.powf(exponent)
    } else {
        0.0
    }
}

/// Normalize, with a zero (or non-finite) vector left as zero rather than NaN.
#[inline]
pub(crate) fn normalize_or_zero(v: glam::Vec3) -> glam::Vec3 {
    let len2 = v.dot(v);
    if len2 > 0.0 && len2.is_finite() {
        v * (1.0 / len2.sqrt())
    } else {
        glam::Vec3::ZERO
    }
}

/// Specular powers below about this (2^-60) are taken as 0: a highlight that
/// faint is below 2^-33 of an 8-bit colour level, so no colour changes, and
/// keeping the power's products out of the subnormal range keeps them off the
/// processor's slow path (an x86 multiply that produces a subnormal takes a
/// microcode assist of about a hundred cycles).
pub(crate) const POWER_FLOOR: f32 = 1.0 / (1u64 << 60) as f32;

/// `x`, or +0 where its magnitude is below `cutoff` (positive; NaN stays
/// NaN). Written on the bits (magnitudes order as their bit patterns do,
/// below 2^31), which vectorizes lane by lane as an `and`, a signed compare
/// and an `and`.
#[inline(always)]
pub(crate) fn cut(x: f32, cutoff: f32) -> f32 {
    let bits = x.to_bits();
    let keep = ((bits & 0x7FFF_FFFF) as i32 >= cutoff.to_bits() as i32) as u32;
    f32::from_bits(bits & keep.wrapping_neg())
}

/// The base below which the whole power `x^n` (`n` in 0..=128) is taken as
/// 0: `2^(-60 / n)` (0 for `n = 0`), so that there `x^n` is below about
/// [`POWER_FLOOR`], and elsewhere every product of the squaring is at least
/// about `x^n`, far from the subnormals. Computed once per process.
pub(crate) fn whole_power_cutoff(n: u32) -> f32 {
    static TABLE: std::sync::OnceLock<[f32; 129]> = std::sync::OnceLock::new();
    let table = TABLE.get_or_init(|| {
        std::array::from_fn(|n| {
            if n == 0 {
                0.0
            } else {
                (-60.0 / n as f64).exp2() as f32
            }
        })
    });
    table[n.min(128) as usize]
}

/// Specular power `(n.h)^s`; `0^0` is 1 as in Mesa (and IEEE `pow`). Whole
/// exponents (the common case: 20, 50, 128 ...) use repeated multiplication,
/// which is several times faster than `powf` and within an ulp or two of it,
/// of a base [`cut`] at [`whole_power_cutoff`]; other exponents `powf`, its
/// result cut at [`POWER_FLOOR`].
#[inline]
pub(crate) fn spec_power(ndoth: f32, shininess: f32) -> f32 {
    if shininess == shininess.trunc() && (0.0..=128.0).contains(&shininess) {
        // Exponentiation by squaring, inline (the same steps as `powi`'s runtime call).
        let n = shininess as u32;
        let (mut n, mut x, mut r) = (n, cut(ndoth, whole_power_cutoff(n)), 1.0f32);
        while n != 0 {
            if n & 1 != 0 {
                r *= x;
            }
            n >>= 1;
            x *= x;
        }
        r
    } else {
        cut(ndoth.powf(shininess), POWER_FLOOR)
    }
}

/// Unit vector and distance from a vertex to a positional light, `d` being their
/// difference: the same arithmetic as `normalize_or_zero(d)` and `d.length()`.
#[inline]
pub(crate) fn to_light(d: glam::Vec3) -> (glam::Vec3, f32) {
    let len2 = d.dot(d);
    let dist = len2.sqrt();
    if len2 > 0.0 && len2.is_finite() {
        (d * (1.0 / dist), dist)
    } else {
        (glam::Vec3::ZERO, dist)
    }
}

/// Final per-vertex clamp (section 2.14.6).
#[inline]
pub(crate) fn clamp01(c: Vec4) -> Vec4 {
    // max/min order maps NaN to 0.
    Vec4::new(
        c.x.max(0.0).min(1.0),
        c.y.max(0.0).min(1.0),
        c.z.max(0.0).min(1.0),
        c.w.max(0.0).min(1.0),
    )
}

#[cfg(test)]
pub(crate) mod test_rng;
#[cfg(test)]
mod tests;

/// The per-vertex inputs of a lighting kernel (section 2.14.1): eye-space
/// positions, normals and current colours (for colour material), of one length.
#[derive(Clone, Copy, Debug)]
pub struct Vertices<'a> {
    pub eye: &'a [glam::Vec4],
    pub normals: &'a [glam::Vec3],
    pub colors: &'a [glam::Vec4],
}

impl<'a> Vertices<'a> {
    /// The three arrays, cut to the shortest.
    pub fn new(eye: &'a [glam::Vec4], normals: &'a [glam::Vec3], colors: &'a [glam::Vec4]) -> Self {
        let n = eye.len().min(normals.len()).min(colors.len());
        Vertices {
            eye: &eye[..n],
            normals: &normals[..n],
            colors: &colors[..n],
        }
    }

    pub fn len(&self) -> usize {
        self.eye.len()
    }

    pub fn is_empty(&self) -> bool {
        self.eye.is_empty()
    }

    /// Vertices `r` (within bounds).
    pub fn range(self, r: std::ops::Range<usize>) -> Self {
        let r = r.start.min(self.len())..r.end.min(self.len()).max(r.start.min(self.len()));
        Vertices {
            eye: &self.eye[r.clone()],
            normals: &self.normals[r.clone()],
            colors: &self.colors[r],
        }
    }

    /// The first `n` vertices (all of them if there are fewer).
    pub fn cut(self, n: usize) -> Self {
        let n = n.min(self.len());
        Vertices {
            eye: &self.eye[..n],
            normals: &self.normals[..n],
            colors: &self.colors[..n],
        }
    }
}
