//! Texture sampling: level-of-detail, wrap modes, filters and mipmapping
//! (OpenGL 1.5, sections 3.8.7 - 3.8.9), with llvmpipe's arithmetic.
//!
//! Mesa 22.3's llvmpipe (gallivm) samples in one of two ways, and this module
//! reproduces both bit for bit (checked against OSMesa renders):
//!
//! * **8-bit fixed point** (gallivm's "AoS" path) when every channel of the format
//!   fits 8 bits and the wrap modes are `GL_REPEAT` or `GL_CLAMP_TO_EDGE`. A linear
//!   filter scales the coordinate by `size * 256`, rounds it to an integer, subtracts
//!   128 (half a texel) and splits it into a texel index (`>> 8`) and an 8-bit
//!   weight (`& 255`). Each lerp is `a + round(w * (b - a) / 256)` (the SSSE3
//!   `pmulhrsw` form: `(w * ((b - a) << 7) + 0x4000) >> 15`), first along s, then t.
//!   Between mipmap levels the weight is `trunc(fraction * 256)`.
//! * **Floating point** ("SoA") otherwise, e.g. for `GL_CLAMP` (whose linear filter
//!   blends in the border colour) or 16-bit formats: texels are `q * (1 / max)` and
//!   lerps are fused multiply-adds `a + w * (b - a)`.
//!
//! Level-of-detail follows llvmpipe's defaults (no "brilinear", no rho
//! approximation): the caller gives `rho²`, the larger squared length of the
//! screen-space derivative vectors of (s·width, t·height). The texture is minified
//! when `rho² > 1` (the switch-over constant c is 0; section 3.8.9 allows that).
//! `*_MIPMAP_NEAREST` picks level `(floor(log2 rho²) + 1) >> 1`, i.e. log2(rho)
//! rounded; `*_MIPMAP_LINEAR` uses `lod = 0.5 * fast_log2(rho²)`, gallivm's
//! piecewise-linear logarithm (exponent - 1 + mantissa), and blends levels
//! `floor(lod)` and `floor(lod) + 1` by `fract(lod)`.

use super::format::{max_of, BaseFormat, TexImage};
use super::object::{Filter, MipFilter, TexParams, TextureObject, Wrap};
use glam::Vec4;

/// Reads one texture for the rasterizer. Borrowed from a complete texture object.
#[derive(Clone, Copy, Debug)]
pub struct Sampler<'a> {
    levels: &'a [Option<TexImage>],
    first: usize,
    last: usize,
    params: TexParams,
    dims: usize,
    fixed8: bool,
    base: BaseFormat,
    bits: [u8; 4],
    inv_max: [f32; 4],
    border: [f32; 4],
    lod_bias: f32,
    general_lod: bool,
}

/// `floor(log2(x))` from the float's exponent field (gallivm `lp_build_extract_exponent`).
fn exponent(x: f32) -> i32 {
    ((x.to_bits() >> 23) & 0xff) as i32 - 127
}

/// gallivm's `lp_build_fast_log2`: `(exponent - 1) + mantissa` with the mantissa in [1, 2).
pub fn fast_log2(x: f32) -> f32 {
    let m = f32::from_bits((x.to_bits() & 0x007f_ffff) | 0x3f80_0000);
    (exponent(x) - 1) as f32 + m
}

/// The 8-bit lerp of llvmpipe (`pmulhrsw`): `a + round(w * (b - a) / 256)`, `w` in 0..=255.
#[inline]
pub fn lerp8(w: i32, a: u8, b: u8) -> u8 {
    let d = (b as i32 - a as i32) << 7;
    let r = (w * d + 0x4000) >> 15;
    ((a as i32 + r) & 255) as u8
}

#[inline]
fn lerp8x4(w: i32, a: [u8; 4], b: [u8; 4]) -> [u8; 4] {
    std::array::from_fn(|c| lerp8(w, a[c], b[c]))
}

#[inline]
fn lerpf(w: f32, a: f32, b: f32) -> f32 {
    (b - a).mul_add(w, a)
}

#[inline]
fn lerpf4(w: f32, a: [f32; 4], b: [f32; 4]) -> [f32; 4] {
    std::array::from_fn(|c| lerpf(w, a[c], b[c]))
}

/// Nearest texel index along one axis, fixed-point path (`REPEAT` or `CLAMP_TO_EDGE`).
#[inline]
fn nearest_index_simple(c: f32, size: usize, wrap: Wrap) -> usize {
    let i = (c * size as f32).floor() as i32;
    wrap_simple(i, size, wrap)
}

#[inline]
fn wrap_simple(i: i32, size: usize, wrap: Wrap) -> usize {
    match wrap {
        Wrap::Repeat => i.rem_euclid(size as i32) as usize,
        _ => i.clamp(0, size as i32 - 1) as usize,
    }
}

/// Linear filter setup along one axis, fixed-point path: texel indices and the 8-bit weight.
#[inline]
fn linear_index_simple(c: f32, size: usize, wrap: Wrap) -> (usize, usize, i32) {
    let v = (c * (size * 256) as f32).round_ties_even() as i32 - 128;
    let i0 = v >> 8;
    let w = v & 255;
    (
        wrap_simple(i0, size, wrap),
        wrap_simple(i0.saturating_add(1), size, wrap),
        w,
    )
}

/// Mirrored repeat of an integer texel index (section 3.8.7).
fn mirror(i: i32, size: i32) -> i32 {
    let m = i.rem_euclid(2 * size);
    if m >= size {
        2 * size - 1 - m
    } else {
        m
    }
}

/// Nearest texel index along one axis, floating-point path; `None` selects the border.
fn nearest_index_float(c: f32, size: usize, wrap: Wrap) -> Option<usize> {
    let n = size as f32;
    let s = size as i32;
    let i = match wrap {
        Wrap::Repeat => ((c * n).floor() as i32).rem_euclid(s),
        Wrap::Clamp => ((c.clamp(0.0, 1.0) * n).floor() as i32).clamp(0, s - 1),
        Wrap::ClampToEdge => ((c * n).floor() as i32).clamp(0, s - 1),
        Wrap::ClampToBorder => {
            let i = (c * n).floor() as i32;
            if i < 0 || i >= s {
                return None;
            }
            i
        }
        Wrap::MirroredRepeat => mirror((c * n).floor() as i32, s),
    };
    Some(i as usize)
}

/// Linear filter setup along one axis, floating-point path: two texel indices
/// (`None` for the border) and the weight of the second.
fn linear_index_float(c: f32, size: usize, wrap: Wrap) -> (Option<usize>, Option<usize>, f32) {
    let n = size as f32;
    let s = size as i32;
    let inside = |i: i32| (0..s).contains(&i).then_some(i as usize);
    match wrap {
        Wrap::Repeat => {
            let u = c * n - 0.5;
            let f = u.floor();
            let i0 = f as i32;
            (
                Some(i0.rem_euclid(s) as usize),
                Some(i0.saturating_add(1).rem_euclid(s) as usize),
                u - f,
            )
        }
        Wrap::Clamp => {
            let u = (c * n).clamp(0.0, n) - 0.5;
            let f = u.floor();
            let i0 = f as i32;
            (inside(i0), inside(i0 + 1), u - f)
        }
        Wrap::ClampToEdge => {
            let u = (c * n - 0.5).clamp(0.0, n - 1.0);
            let f = u.floor();
            let i0 = f as i32;
            (Some(i0 as usize), Some((i0 + 1).min(s - 1) as usize), u - f)
        }
        Wrap::ClampToBorder => {
            let u = (c * n).clamp(-0.5, n + 0.5) - 0.5;
            let f = u.floor();
            let i0 = f as i32;
            (inside(i0), inside(i0 + 1), u - f)
        }
        Wrap::MirroredRepeat => {
            let u = c * n - 0.5;
            let f = u.floor();
            let i0 = f as i32;
            (
                Some(mirror(i0, s) as usize),
                Some(mirror(i0.saturating_add(1), s) as usize),
                u - f,
            )
        }
    }
}

/// The border colour as the texture source colour of the base format (tables 3.15, 3.23).
fn border_for(base: BaseFormat, c: Vec4) -> [f32; 4] {
    base.expand(c.clamp(Vec4::ZERO, Vec4::ONE).to_array(), 0.0, 1.0)
}

/// How a sample chooses its level(s).
enum Levels {
    One(usize),
    Two(usize, usize, f32),
}

impl<'a> Sampler<'a> {
    /// The sampler of a complete texture object, `dims` = 1 or 2; `lod_bias` is the
    /// texture unit's `GL_TEXTURE_LOD_BIAS`. `None` if the texture is not complete.
    pub fn new(obj: &'a TextureObject, dims: usize, lod_bias: f32) -> Option<Self> {
        let (first, last) = obj.complete_range()?;
        let img = obj.level(first)?;
        let p = obj.params;
        let fmt = img.format;
        let bits = fmt.expanded_bits();
        let fixed8 = fmt.fits8() && p.wrap_s.is_simple() && (dims < 2 || p.wrap_t.is_simple());
        let min_lod = p.min_lod.max(0.0);
        let max_lod = p.max_lod;
        let bias = lod_bias;
        // st/mesa + gallivm take the special "no lod adjustments" path only when
        // there is no bias and the lod clamps cannot apply.
        let general_lod = bias != 0.0 || min_lod > 0.0 || max_lod < 15.0;
        Some(Sampler {
            levels: &obj.levels,
            first,
            last,
            params: p,
            dims,
            fixed8,
            base: fmt.base,
            bits,
            inv_max: bits.map(|b| 1.0 / max_of(b) as f32),
            border: border_for(fmt.base, p.border_color),
            lod_bias: bias,
            general_lod,
        })
    }

    /// The base internal format (for the texture environment, tables 3.22 and 3.23).
    pub fn base_format(&self) -> BaseFormat {
        self.base
    }

    /// Width and height of the base level, in texels.
    pub fn size(&self) -> (usize, usize) {
        let img = self.image(self.first);
        (img.width, img.height)
    }

    /// Whether the result depends on the level of detail (different minification and
    /// magnification filters, or a mipmap filter). When false any `rho²` gives the same result.
    pub fn uses_lod(&self) -> bool {
        self.params.min_filter.mip() != MipFilter::None
            || self.params.min_filter.image() != self.params.mag_filter
    }

    /// Whether this texture samples with llvmpipe's 8-bit fixed-point path.
    pub fn is_fixed_point(&self) -> bool {
        self.fixed8
    }

    /// `rho²` from the screen-space derivatives of the normalized coordinates, as
    /// llvmpipe computes it: `max((w·ds/dx)² + (h·dt/dx)², (w·ds/dy)² + (h·dt/dy)²)`
    /// with the base level's size (t terms are dropped for 1D textures).
    pub fn rho2(&self, dsdx: f32, dtdx: f32, dsdy: f32, dtdy: f32) -> f32 {
        let (w, h) = self.size();
        let (w, h) = (w as f32, h as f32);
        let (ax, ay) = (dsdx * w, dsdy * w);
        if self.dims < 2 {
            return (ax * ax).max(ay * ay);
        }
        let (bx, by) = (dtdx * h, dtdy * h);
        (ax * ax + bx * bx).max(ay * ay + by * by)
    }

    /// Samples at (`s`, `t`) with level of detail `lod` = log2(rho), the log of the
    /// texel-to-pixel scale (section 3.8.8, λ). Equivalent to
    /// [`sample_rho2`](Self::sample_rho2) with `rho² = 2^(2·lod)`.
    pub fn sample(&self, s: f32, t: f32, lod: f32) -> Vec4 {
        self.sample_rho2(s, t, (2.0 * lod).exp2())
    }

    /// Samples at (`s`, `t`) given `rho²` (see [`rho2`](Self::rho2)). The result is
    /// the texture source colour (table 3.23 expansion: a luminance texel is (L, L, L, 1)).
    pub fn sample_rho2(&self, s: f32, t: f32, rho2: f32) -> Vec4 {
        let p = &self.params;
        let mip = p.min_filter.mip();
        let min_img = p.min_filter.image();
        let (filter, levels) = if mip == MipFilter::None && min_img == p.mag_filter {
            (min_img, Levels::One(self.first))
        } else {
            let (minified, levels) = self.select_levels(rho2, mip);
            if minified {
                (min_img, levels)
            } else {
                (p.mag_filter, Levels::One(self.first))
            }
        };
        if self.fixed8 {
            let c = match levels {
                Levels::One(l) => self.level8(l, filter, s, t),
                Levels::Two(l0, l1, f) => {
                    let c0 = self.level8(l0, filter, s, t);
                    let w = (f * 256.0) as i32;
                    if w > 0 {
                        lerp8x4(w & 255, c0, self.level8(l1, filter, s, t))
                    } else {
                        c0
                    }
                }
            };
            Vec4::from_array(c.map(|v| v as f32 * (1.0 / 255.0)))
        } else {
            let c = match levels {
                Levels::One(l) => self.level_f(l, filter, s, t),
                Levels::Two(l0, l1, f) => {
                    let c0 = self.level_f(l0, filter, s, t);
                    if f > 0.0 {
                        lerpf4(f, c0, self.level_f(l1, filter, s, t))
                    } else {
                        c0
                    }
                }
            };
            Vec4::from_array(c)
        }
    }

    /// Whether the sample is minified, and the levels it uses then.
    fn select_levels(&self, rho2: f32, mip: MipFilter) -> (bool, Levels) {
        let first = self.first as i32;
        let last = self.last as i32;
        let one = |ipart: i32| Levels::One((first + ipart).clamp(first, last) as usize);
        let two = |ipart: i32, fpart: f32| {
            let l0 = first + ipart;
            if l0 < first {
                Levels::One(self.first)
            } else if l0 >= last {
                Levels::One(self.last)
            } else {
                Levels::Two(l0 as usize, l0 as usize + 1, fpart)
            }
        };
        if !self.general_lod {
            let minified = rho2 > 1.0;
            let levels = match mip {
                MipFilter::None => Levels::One(self.first),
                // lp_build_ilog2_sqrt: round(log2(sqrt(rho²))).
                MipFilter::Nearest => one((exponent(rho2) + 1) >> 1),
                MipFilter::Linear => {
                    let lod = fast_log2(rho2) * 0.5;
                    let ip = lod.floor();
                    two(ip as i32, lod - ip)
                }
            };
            return (minified, levels);
        }
        let p = &self.params;
        let min_lod = p.min_lod.max(0.0);
        let (lo, hi) = if p.max_lod < min_lod {
            (p.max_lod, min_lod)
        } else {
            (min_lod, p.max_lod)
        };
        let lod = if lo == hi {
            lo
        } else {
            let mut lod = fast_log2(rho2) * 0.5 + self.lod_bias;
            if hi < 15.0 {
                lod = lod.min(hi);
            }
            if lo > 0.0 {
                lod = lod.max(lo);
            }
            lod
        };
        let levels = match mip {
            MipFilter::None => Levels::One(self.first),
            MipFilter::Nearest => one(lod.round_ties_even() as i32),
            MipFilter::Linear => {
                let ip = lod.floor();
                two(ip as i32, lod - ip)
            }
        };
        (lod > 0.0, levels)
    }

    fn image(&self, level: usize) -> &'a TexImage {
        self.levels[level]
            .as_ref()
            .expect("sampler levels are complete")
    }

    /// One level, 8-bit fixed-point path.
    fn level8(&self, level: usize, filter: Filter, s: f32, t: f32) -> [u8; 4] {
        let img = self.image(level);
        let p = &self.params;
        let (w, h) = (img.width, img.height);
        let px = &img.rgba8;
        match filter {
            Filter::Nearest => {
                let i = nearest_index_simple(s, w, p.wrap_s);
                let j = if self.dims < 2 {
                    0
                } else {
                    nearest_index_simple(t, h, p.wrap_t)
                };
                px[j * w + i]
            }
            Filter::Linear => {
                let (i0, i1, ws) = linear_index_simple(s, w, p.wrap_s);
                if self.dims < 2 {
                    return lerp8x4(ws, px[i0], px[i1]);
                }
                let (j0, j1, wt) = linear_index_simple(t, h, p.wrap_t);
                let r0 = lerp8x4(ws, px[j0 * w + i0], px[j0 * w + i1]);
                let r1 = lerp8x4(ws, px[j1 * w + i0], px[j1 * w + i1]);
                lerp8x4(wt, r0, r1)
            }
        }
    }

    #[inline]
    fn texel_f(&self, img: &TexImage, i: Option<usize>, j: Option<usize>) -> [f32; 4] {
        match (i, j) {
            (Some(i), Some(j)) => {
                let idx = j * img.width + i;
                std::array::from_fn(|c| {
                    img.quantized(idx, c, self.bits[c]) as f32 * self.inv_max[c]
                })
            }
            _ => self.border,
        }
    }

    /// One level, floating-point path.
    fn level_f(&self, level: usize, filter: Filter, s: f32, t: f32) -> [f32; 4] {
        let img = self.image(level);
        let p = &self.params;
        let (w, h) = (img.width, img.height);
        match filter {
            Filter::Nearest => {
                let i = nearest_index_float(s, w, p.wrap_s);
                let j = if self.dims < 2 {
                    Some(0)
                } else {
                    nearest_index_float(t, h, p.wrap_t)
                };
                self.texel_f(img, i, j)
            }
            Filter::Linear => {
                let (i0, i1, ws) = linear_index_float(s, w, p.wrap_s);
                if self.dims < 2 {
                    let j = Some(0);
                    return lerpf4(ws, self.texel_f(img, i0, j), self.texel_f(img, i1, j));
                }
                let (j0, j1, wt) = linear_index_float(t, h, p.wrap_t);
                let r0 = lerpf4(ws, self.texel_f(img, i0, j0), self.texel_f(img, i1, j0));
                let r1 = lerpf4(ws, self.texel_f(img, i0, j1), self.texel_f(img, i1, j1));
                lerpf4(wt, r0, r1)
            }
        }
    }
}
