//! [`Plain`]'s span loop in AVX2 intrinsics: eight pixels per step, every lane
//! the scalar arithmetic of [`Plain::pixel`] (the same IEEE operations in the
//! same order, no fused multiply-add), so the bytes are the general path's
//! (OpenGL 1.5, sections 3.5.1 and 3.9-4.1 as [`super`] describes them).
//!
//! Where the instructions differ from the scalar code they are exact
//! equivalents, for every input including NaN and infinities:
//! - `maxps`/`minps` return their second operand when one is NaN, as
//!   `f32::max(NaN, 0)` gives 0 and `Vec4::min` (the colour sum) gives its argument.
//! - Colour to 8 bits: `min(1, c) * 255` (NaN stays NaN), converted by `cvtps2dq`
//!   and saturated to 0..=255 by the signed and unsigned packs: values below 0,
//!   NaN and -inf (`cvtps2dq` gives `i32::MIN` for the last two) come out 0, as
//!   the scalar clamp `max(c, 0)` makes them. For values in [0, 255] `cvtps2dq`
//!   rounds as the 1.5 * 2^23 addition of [`crate::raster::round`] does: both
//!   round in the current (default: to nearest even) rounding mode.
//! - Depth: the same `f64` product as the scalar path, rounded by `cvtpd2dq`
//!   (below 32 bits, the value is below 2^31) or by the 1.5 * 2^52 addition
//!   reading the low 32 bits of the sum (32 bits), as
//!   [`crate::raster::round::round_even_f64`] does. Stored depths never exceed
//!   `2^bits - 1` (every write goes through the conversion), so below 32 bits the
//!   signed compare is the unsigned one; for 32 bits the sign bits are flipped.
//!
//! Runs of a wide box are taken eight pixels at a time from their first pixel,
//! the last `n % 8` as one group with masked loads and stores. In a box at most
//! eight pixels wide every run is one masked group over the box's columns, whose
//! `a0 + dx * x` terms are computed once. In a box at most [`TINY`] pixels wide
//! (most triangles of a finely tessellated mesh) the pixels are taken one at a
//! time, a pixel's four channels in one SSE register, with the same equivalents.

use super::{Plain, PlainColor, Spans};
use crate::core::types::CompareFunc;
use crate::raster::framebuffer::{depth_max, PixelTarget};
use crate::raster::triangle::Plane;
use crate::raster::Rect;
use core::arch::x86_64::*;
use glam::Vec4;

/// How the depth value is computed ([`Plain::depth`] and the buffer's size).
pub(super) const NO_DEPTH: u8 = 0;
pub(super) const DEPTH16: u8 = 1;
/// Fewer than 32 bits (and not 16): through `f64`, values below 2^31.
pub(super) const DEPTH_FIXED: u8 = 2;
pub(super) const DEPTH32: u8 = 3;

/// How the colour is computed ([`Plain::color`]).
const FLAT: u8 = 0;
const SMOOTH: u8 = 1;
const SMOOTH_SUM: u8 = 2;

/// Which depth function: `GL_LESS` (the default, compiled on its own), or any
/// (chosen per group).
pub(super) const LESS: u8 = 0;
pub(super) const ANY: u8 = 1;

/// The planes, as indices for [`Kernel::coef`]: depth, `1/w`, the colour's four
/// channels and the secondary colour's three.
const Z: usize = 0;
const Q: usize = 1;
const COLOR: usize = 2;
const SPEC: usize = 6;
const PLANES: usize = 9;

/// Runs [`Plain::fill`]'s rows with the AVX2 loop (wide boxes of a flat
/// colour with a depth test with the AVX-512 one when the CPU has it).
#[target_feature(enable = "avx2")]
pub(super) fn fill<T: PixelTarget>(p: &Plain, fb: &mut T, spans: &mut Spans, r: Rect) {
    fill_with(p, fb, spans, r, super::avx512::available())
}

/// [`fill`], `x512`: whether wide flat boxes with depth take the AVX-512
/// loop (the CPU must have AVX-512F when it is set).
#[target_feature(enable = "avx2")]
pub(super) fn fill_with<T: PixelTarget>(
    p: &Plain,
    fb: &mut T,
    spans: &mut Spans,
    r: Rect,
    x512: bool,
) {
    let has_depth = fb.depth_bits() > 0;
    let (depth, func) = match p.depth {
        Some((CompareFunc::Never, ..)) => return, // no fragment survives: nothing changes
        Some((f, _, bits)) if has_depth => {
            let kind = match bits {
                16 => DEPTH16,
                b if b < 32 => DEPTH_FIXED,
                _ => DEPTH32,
            };
            (kind, if f == CompareFunc::Less { LESS } else { ANY })
        }
        _ => (NO_DEPTH, ANY),
    };
    let color = match p.color {
        PlainColor::Flat(_) => FLAT,
        PlainColor::Smooth { spec: None, .. } => SMOOTH,
        PlainColor::Smooth { spec: Some(_), .. } => SMOOTH_SUM,
    };
    macro_rules! go {
        ($d:expr, $c:expr, $f:expr) => {
            rows::<_, { $d }, { $c }, { $f }>(p, fb, spans, r, x512)
        };
    }
    macro_rules! by_func {
        ($d:expr, $c:expr) => {
            if func == LESS {
                go!($d, $c, LESS)
            } else {
                go!($d, $c, ANY)
            }
        };
    }
    macro_rules! by_color {
        ($d:expr) => {
            match color {
                FLAT => by_func!($d, FLAT),
                SMOOTH => by_func!($d, SMOOTH),
                _ => by_func!($d, SMOOTH_SUM),
            }
        };
    }
    match depth {
        NO_DEPTH => match color {
            FLAT => go!(NO_DEPTH, FLAT, ANY),
            SMOOTH => go!(NO_DEPTH, SMOOTH, ANY),
            _ => go!(NO_DEPTH, SMOOTH_SUM, ANY),
        },
        DEPTH16 => by_color!(DEPTH16),
        DEPTH_FIXED => by_color!(DEPTH_FIXED),
        _ => by_color!(DEPTH32),
    }
}

/// Whether plane `k` is used with depth kind `D` and colour kind `C`.
#[inline(always)]
const fn used<const D: u8, const C: u8>(k: usize) -> bool {
    match k {
        Z => D != NO_DEPTH,
        Q..=5 => C != FLAT,
        _ => C == SMOOTH_SUM,
    }
}

/// The covered runs of rows `r.y0..r.y1`; `x512` as for [`fill_with`].
#[target_feature(enable = "avx2")]
#[inline]
fn rows<T: PixelTarget, const D: u8, const C: u8, const F: u8>(
    p: &Plain,
    fb: &mut T,
    spans: &mut Spans,
    r: Rect,
    x512: bool,
) {
    let w = r.x1 - r.x0;
    if w <= TINY {
        tiny::<_, D, C, F>(p, fb, spans, r)
    } else if w <= 8 {
        narrow::<_, D, C, F>(p, fb, spans, r)
    } else if C == FLAT && D != NO_DEPTH && x512 {
        // SAFETY: `x512` is set only when the CPU has AVX-512F, the only
        // requirement of a `#[target_feature(enable = "avx512f")]` function.
        unsafe { super::avx512::flat_rows::<_, D, F>(p, fb, spans, r) }
    } else {
        wide::<_, D, C, F>(p, fb, spans, r)
    }
}

/// Boxes at most this wide are drawn pixel by pixel ([`tiny`]): for runs this
/// short a group's set-up costs more than it saves.
const TINY: i32 = 5;

/// [`rows`] in a box at most [`TINY`] pixels wide: pixel by pixel, the four
/// channels of a pixel in one SSE register.
#[target_feature(enable = "avx2")]
#[inline(never)]
fn tiny<T: PixelTarget, const D: u8, const C: u8, const F: u8>(
    p: &Plain,
    fb: &mut T,
    spans: &mut Spans,
    r: Rect,
) {
    let height = fb.height();
    let t = Single::new(p);
    for py in r.y0..r.y1 {
        let (lo, hi) = spans.next_row();
        if lo >= hi {
            continue;
        }
        let (colors, depths) = fb.span_mut(py, lo, hi);
        assert!(D == NO_DEPTH || depths.len() == colors.len());
        let row = t.row::<D, C>(height - 1 - py);
        for (i, color) in colors.iter_mut().enumerate() {
            let depth = if D == NO_DEPTH {
                None
            } else {
                depths.get_mut(i)
            };
            t.pixel::<D, C, F>(&row, lo + i as i32, color, depth);
        }
    }
}

/// [`rows`] in a box at most eight pixels wide: one masked group per row over
/// the box's columns, their `a0 + dx * x` terms computed once.
#[target_feature(enable = "avx2")]
#[inline(never)]
fn narrow<T: PixelTarget, const D: u8, const C: u8, const F: u8>(
    p: &Plain,
    fb: &mut T,
    spans: &mut Spans,
    r: Rect,
) {
    let height = fb.height();
    let iota = _mm256_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7);
    let k = Kernel::new(p);
    let px = _mm256_cvtepi32_ps(_mm256_add_epi32(_mm256_set1_epi32(r.x0), iota));
    let cols = k.cols::<D, C>(px);
    for py in r.y0..r.y1 {
        let (lo, hi) = spans.next_row();
        if lo >= hi {
            continue;
        }
        let (colors, depths) = fb.span_mut(py, lo, hi);
        // The depth pointer is only dereferenced with a depth buffer.
        assert!(D == NO_DEPTH || depths.len() == colors.len());
        let row = k.row::<D, C>(height - 1 - py);
        let (first, end) = (_mm256_set1_epi32(lo - r.x0), _mm256_set1_epi32(hi - r.x0));
        let lanes = _mm256_andnot_si256(
            _mm256_cmpgt_epi32(first, iota),
            _mm256_cmpgt_epi32(end, iota),
        );
        let back = (lo - r.x0) as usize;
        let cp = (colors.as_mut_ptr() as *mut i32).wrapping_sub(back);
        let dp = (depths.as_mut_ptr() as *mut i32).wrapping_sub(back);
        // SAFETY: the lanes of `lanes` are the columns lo..hi, the pixels of
        // `colors` (and `depths`); the masked loads and stores touch no others.
        unsafe {
            k.group::<D, C, F, true>(|j| _mm256_add_ps(cols[j], row[j]), lanes, cp, dp);
        }
    }
}

/// [`rows`] in a wider box: groups of eight pixels from each run's first, then
/// a masked group for the rest.
#[target_feature(enable = "avx2")]
#[inline(never)]
fn wide<T: PixelTarget, const D: u8, const C: u8, const F: u8>(
    p: &Plain,
    fb: &mut T,
    spans: &mut Spans,
    r: Rect,
) {
    let height = fb.height();
    let k = Kernel::new(p);
    let planes = k.planes::<D, C>();
    for py in r.y0..r.y1 {
        let (lo, hi) = spans.next_row();
        if lo >= hi {
            continue;
        }
        let (colors, depths) = fb.span_mut(py, lo, hi);
        // The depth pointer is only dereferenced with a depth buffer.
        assert!(D == NO_DEPTH || depths.len() == colors.len());
        let row = k.row::<D, C>(height - 1 - py);
        // SAFETY: `depths` has a pixel for each of `colors` when D has depth.
        unsafe { run::<D, C, F>(&k, &planes, &row, lo, colors, depths.as_mut_ptr()) };
    }
}

/// The pixels `colors` of a row from `lo` on, `row` the row terms of the planes:
/// groups of eight, then a masked group for the rest.
///
/// # Safety
/// When `D` has depth, `depths` must point at a depth value for each pixel of
/// `colors` (valid for reads and writes); otherwise it is not used.
#[target_feature(enable = "avx2")]
#[inline]
unsafe fn run<const D: u8, const C: u8, const F: u8>(
    k: &Kernel,
    planes: &[Wide; PLANES],
    row: &[__m256; PLANES],
    lo: i32,
    colors: &mut [[u8; 4]],
    depths: *mut u32,
) {
    let iota = _mm256_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7);
    let n = colors.len();
    let cp = colors.as_mut_ptr() as *mut i32;
    let dp = depths as *mut i32;
    let mut px = _mm256_cvtepi32_ps(_mm256_add_epi32(_mm256_set1_epi32(lo), iota));
    let full = n & !7;
    let mut i = 0;
    while i < full {
        let at = |j: usize| planes[j].at(px, row[j]);
        // SAFETY: pixels i..i + 8 lie in `colors` (and `depths` when D has depth).
        unsafe {
            k.group::<D, C, F, false>(at, iota, cp.add(i), dp.wrapping_add(i));
        }
        // Exact: |x| < 2^24.
        px = _mm256_add_ps(px, _mm256_set1_ps(8.0));
        i += 8;
    }
    if i < n {
        let lanes = _mm256_cmpgt_epi32(_mm256_set1_epi32((n - i) as i32), iota);
        let at = |j: usize| planes[j].at(px, row[j]);
        // SAFETY: the masked loads and stores touch only the lanes below
        // n - i, pixels inside `colors` (and `depths`).
        unsafe {
            k.group::<D, C, F, true>(at, lanes, cp.add(i), dp.wrapping_add(i));
        }
    }
}

/// The colour of `p` (with its colour mask, without its depth test) at the
/// pixels `colors` of the row `pyd` rows from the top, from `lo` on: what
/// [`fill`] writes there where every fragment passes.
#[target_feature(enable = "avx2")]
pub(super) fn color_run(p: &Plain, pyd: i32, lo: i32, colors: &mut [[u8; 4]]) {
    let k = Kernel::new(p);
    macro_rules! go {
        ($c:expr) => {{
            let planes = k.planes::<NO_DEPTH, { $c }>();
            let row = k.row::<NO_DEPTH, { $c }>(pyd);
            // SAFETY: without depth the depth pointer is not used.
            unsafe {
                run::<NO_DEPTH, { $c }, ANY>(&k, &planes, &row, lo, colors, std::ptr::null_mut())
            }
        }};
    }
    match p.color {
        PlainColor::Flat(_) => go!(FLAT),
        PlainColor::Smooth { spec: None, .. } => go!(SMOOTH),
        PlainColor::Smooth { spec: Some(_), .. } => go!(SMOOTH_SUM),
    }
}

/// A [`crate::raster::triangle::Plane`] in every lane.
#[derive(Clone, Copy)]
struct Wide {
    a0: __m256,
    dx: __m256,
}

impl Wide {
    /// `a0 + dx * px + row` in `Plane::at`'s order, `row` the row's `dy * py`.
    #[target_feature(enable = "avx2")]
    #[inline]
    fn at(&self, px: __m256, row: __m256) -> __m256 {
        _mm256_add_ps(_mm256_add_ps(self.a0, _mm256_mul_ps(self.dx, px)), row)
    }
}

/// No plane: the colour planes of a flat triangle.
const NO_PLANE: Plane<Vec4> = Plane {
    a0: Vec4::ZERO,
    dx: Vec4::ZERO,
    dy: Vec4::ZERO,
};

/// A triangle's [`Plain`] state, for the vector registers.
struct Kernel<'a> {
    z: &'a Plane<f32>,
    q: &'a Plane<f32>,
    color: &'a Plane<Vec4>,
    spec: &'a Plane<Vec4>,
    /// `2^bits - 1` for the depth sizes other than 16.
    zmax: __m256d,
    func: CompareFunc,
    write: bool,
    /// Colour-mask bytes.
    mask: __m256i,
    flat: __m256i,
}

impl<'a> Kernel<'a> {
    #[target_feature(enable = "avx2")]
    #[inline]
    fn new(p: &'a Plain) -> Self {
        let (func, write, bits) = p.depth.unwrap_or((CompareFunc::Always, false, 0));
        let (flat, q, color, spec) = match &p.color {
            PlainColor::Flat(c) => (*c, &p.z, &NO_PLANE, &NO_PLANE),
            PlainColor::Smooth { q, color, spec } => {
                (0, q, color, spec.as_ref().unwrap_or(&NO_PLANE))
            }
        };
        Kernel {
            z: &p.z,
            q,
            color,
            spec,
            zmax: _mm256_set1_pd(depth_max(bits) as f64),
            func,
            write,
            mask: _mm256_set1_epi32(p.mask as i32),
            flat: _mm256_set1_epi32(flat as i32),
        }
    }

    /// `a0`, `dx` and `dy` of plane `k` (of [`Z`], [`Q`], [`COLOR`].., [`SPEC`]..).
    #[inline(always)]
    fn coef(&self, k: usize) -> [f32; 3] {
        match k {
            Z => [self.z.a0, self.z.dx, self.z.dy],
            Q => [self.q.a0, self.q.dx, self.q.dy],
            COLOR..SPEC => {
                let (p, c) = (self.color, k - COLOR);
                [p.a0[c], p.dx[c], p.dy[c]]
            }
            _ => {
                let (p, c) = (self.spec, k - SPEC);
                [p.a0[c], p.dx[c], p.dy[c]]
            }
        }
    }

    /// The planes used, in every lane (zero for the others).
    // Loops over the constant plane count rather than `array::from_fn`, whose
    // closure the compiler may leave out of line (a call per plane).
    #[target_feature(enable = "avx2")]
    #[inline]
    fn planes<const D: u8, const C: u8>(&self) -> [Wide; PLANES] {
        let zero = _mm256_setzero_ps();
        let mut out = [Wide { a0: zero, dx: zero }; PLANES];
        for (k, w) in out.iter_mut().enumerate() {
            if used::<D, C>(k) {
                let [a0, dx, _] = self.coef(k);
                *w = Wide {
                    a0: _mm256_set1_ps(a0),
                    dx: _mm256_set1_ps(dx),
                };
            }
        }
        out
    }

    /// The row terms `dy * py` of the planes used, for the row `pyd` rows from the top.
    #[target_feature(enable = "avx2")]
    #[inline]
    fn row<const D: u8, const C: u8>(&self, pyd: i32) -> [__m256; PLANES] {
        let pyf = pyd as f32;
        let mut out = [_mm256_setzero_ps(); PLANES];
        for (k, r) in out.iter_mut().enumerate() {
            if used::<D, C>(k) {
                *r = _mm256_set1_ps(self.coef(k)[2] * pyf);
            }
        }
        out
    }

    /// The column terms `a0 + dx * px` of the planes used.
    #[target_feature(enable = "avx2")]
    #[inline]
    fn cols<const D: u8, const C: u8>(&self, px: __m256) -> [__m256; PLANES] {
        let mut out = [_mm256_setzero_ps(); PLANES];
        for (k, c) in out.iter_mut().enumerate() {
            if used::<D, C>(k) {
                let [a0, dx, _] = self.coef(k);
                *c = _mm256_add_ps(_mm256_set1_ps(a0), _mm256_mul_ps(_mm256_set1_ps(dx), px));
            }
        }
        out
    }

    /// Eight pixels from `c` and `d` on, `at(k)` the value of plane `k` there;
    /// with `TAIL`, only the lanes of `lanes` exist (else `lanes` is not used).
    ///
    /// # Safety
    /// The eight pixels (with `TAIL`, the lanes of `lanes`) must be valid for reads
    /// and writes at `c` and, when `D` has depth, at `d`.
    #[target_feature(enable = "avx2")]
    #[inline]
    unsafe fn group<const D: u8, const C: u8, const F: u8, const TAIL: bool>(
        &self,
        at: impl Fn(usize) -> __m256,
        lanes: __m256i,
        c: *mut i32,
        d: *mut i32,
    ) {
        let zero = _mm256_setzero_ps();
        let one = _mm256_set1_ps(1.0);
        let mut pass = if TAIL { lanes } else { _mm256_set1_epi32(-1) };
        if D != NO_DEPTH {
            let z = _mm256_min_ps(_mm256_max_ps(at(Z), zero), one);
            let zf = if D == DEPTH16 {
                // depth_fixed16: z * 65535/65536 + 128, the low 16 mantissa bits.
                let f = _mm256_add_ps(
                    _mm256_mul_ps(z, _mm256_set1_ps(65535.0 / 65536.0)),
                    _mm256_set1_ps(128.0),
                );
                _mm256_and_si256(_mm256_castps_si256(f), _mm256_set1_epi32(0xffff))
            } else {
                // depth_fixed_scaled: z as f64 * max, rounded.
                let lo = _mm256_cvtps_pd(_mm256_castps256_ps128(z));
                let hi = _mm256_cvtps_pd(_mm256_extractf128_ps::<1>(z));
                let lo = _mm256_mul_pd(lo, self.zmax);
                let hi = _mm256_mul_pd(hi, self.zmax);
                if D == DEPTH_FIXED {
                    _mm256_set_m128i(_mm256_cvtpd_epi32(hi), _mm256_cvtpd_epi32(lo))
                } else {
                    let magic = _mm256_set1_pd(6_755_399_441_055_744.0); // 1.5 * 2^52
                    let lo = _mm256_add_pd(lo, magic);
                    let hi = _mm256_add_pd(hi, magic);
                    // Low dwords in the order 0 1 4 5 | 2 3 6 7, then 64-bit pairs 0 2 1 3.
                    let s = _mm256_shuffle_ps::<0b10_00_10_00>(
                        _mm256_castpd_ps(lo),
                        _mm256_castpd_ps(hi),
                    );
                    _mm256_permute4x64_epi64::<0b11_01_10_00>(_mm256_castps_si256(s))
                }
            };
            let old = if TAIL {
                // SAFETY: the caller's contract for the lanes of `lanes`.
                unsafe { _mm256_maskload_epi32(d, lanes) }
            } else {
                // SAFETY: the caller's contract.
                unsafe { _mm256_loadu_si256(d as *const __m256i) }
            };
            let t = self.test::<D, F>(zf, old);
            pass = if TAIL { _mm256_and_si256(t, lanes) } else { t };
            if _mm256_testz_si256(pass, pass) != 0 {
                return;
            }
            if self.write {
                if TAIL {
                    // SAFETY: `pass` is within `lanes`.
                    unsafe { _mm256_maskstore_epi32(d, pass, zf) };
                } else {
                    let new = _mm256_blendv_epi8(old, zf, pass);
                    // SAFETY: the caller's contract.
                    unsafe { _mm256_storeu_si256(d as *mut __m256i, new) };
                }
            }
        }
        let rgba = if C == FLAT {
            self.flat
        } else {
            let inv_q = _mm256_div_ps(one, at(Q));
            let mut v: [__m256; 4] = std::array::from_fn(|k| _mm256_mul_ps(at(COLOR + k), inv_q));
            if C == SMOOTH_SUM {
                // Colour sum (section 3.9): (c + (s.rgb, 0)) min 1, as `Vec4::min`;
                // no NaN is left and nothing above 1.
                for k in 0..3 {
                    let s = _mm256_mul_ps(at(SPEC + k), inv_q);
                    v[k] = _mm256_min_ps(_mm256_add_ps(v[k], s), one);
                }
                v[3] = _mm256_min_ps(_mm256_add_ps(v[3], zero), one);
            } else {
                // At most 1, NaN kept (to become 0).
                v = v.map(|c| _mm256_min_ps(one, c));
            }
            let scale = _mm256_set1_ps(255.0);
            let u = v.map(|c| _mm256_cvtps_epi32(_mm256_mul_ps(c, scale)));
            // Saturated to 0..=255: bytes r0..r3 g0..g3 b0..b3 a0..a3 in each
            // half, then reordered pixel by pixel.
            let rg = _mm256_packs_epi32(u[0], u[1]);
            let ba = _mm256_packs_epi32(u[2], u[3]);
            let planar = _mm256_packus_epi16(rg, ba);
            let order = _mm256_setr_epi8(
                0, 4, 8, 12, 1, 5, 9, 13, 2, 6, 10, 14, 3, 7, 11, 15, //
                0, 4, 8, 12, 1, 5, 9, 13, 2, 6, 10, 14, 3, 7, 11, 15,
            );
            _mm256_shuffle_epi8(planar, order)
        };
        let m = _mm256_and_si256(pass, self.mask);
        if TAIL {
            // SAFETY: the caller's contract for the lanes of `lanes`; `pass` is within them.
            unsafe {
                let old = _mm256_maskload_epi32(c, lanes);
                _mm256_maskstore_epi32(c, pass, _mm256_blendv_epi8(old, rgba, m));
            }
        } else {
            // SAFETY: the caller's contract.
            unsafe {
                let old = _mm256_loadu_si256(c as *const __m256i);
                _mm256_storeu_si256(c as *mut __m256i, _mm256_blendv_epi8(old, rgba, m));
            }
        }
    }

    /// The depth test of every lane (`CompareFunc::test` on the unsigned values):
    /// all bits set where it passes. `F` is [`LESS`] only for `GL_LESS`.
    #[target_feature(enable = "avx2")]
    #[inline]
    fn test<const D: u8, const F: u8>(&self, zf: __m256i, old: __m256i) -> __m256i {
        let (z, d) = if D == DEPTH32 {
            let sign = _mm256_set1_epi32(i32::MIN);
            (_mm256_xor_si256(zf, sign), _mm256_xor_si256(old, sign))
        } else {
            (zf, old) // both below 2^31
        };
        if F == LESS {
            return _mm256_cmpgt_epi32(d, z);
        }
        let all = _mm256_set1_epi32(-1);
        match self.func {
            CompareFunc::Never => _mm256_setzero_si256(),
            CompareFunc::Less => _mm256_cmpgt_epi32(d, z),
            CompareFunc::Equal => _mm256_cmpeq_epi32(z, d),
            CompareFunc::LessEqual => _mm256_xor_si256(_mm256_cmpgt_epi32(z, d), all),
            CompareFunc::Greater => _mm256_cmpgt_epi32(z, d),
            CompareFunc::NotEqual => _mm256_xor_si256(_mm256_cmpeq_epi32(z, d), all),
            CompareFunc::GreaterEqual => _mm256_xor_si256(_mm256_cmpgt_epi32(d, z), all),
            CompareFunc::Always => all,
        }
    }
}

/// A triangle's [`Plain`] state for one pixel at a time: depth and `1/w` as
/// scalars, each colour plane's four channels in one SSE register.
struct Single {
    z: [f32; 3],
    q: [f32; 3],
    /// `a0`, `dx`, `dy` of the colour and the secondary colour.
    color: [__m128; 3],
    spec: [__m128; 3],
    zmax: f64,
    func: CompareFunc,
    write: bool,
    mask: u32,
    flat: u32,
}

/// The row terms `dy * py` of a [`Single`].
struct SingleRow {
    z: f32,
    q: f32,
    color: __m128,
    spec: __m128,
}

impl Single {
    #[target_feature(enable = "avx2")]
    #[inline]
    fn new(p: &Plain) -> Self {
        let (func, write, bits) = p.depth.unwrap_or((CompareFunc::Always, false, 0));
        let v = |v: Vec4| _mm_setr_ps(v.x, v.y, v.z, v.w);
        let wide = |p: &Plane<Vec4>| [v(p.a0), v(p.dx), v(p.dy)];
        let (flat, q, color, spec) = match &p.color {
            PlainColor::Flat(c) => (*c, [0.0; 3], wide(&NO_PLANE), wide(&NO_PLANE)),
            PlainColor::Smooth { q, color, spec } => (
                0,
                [q.a0, q.dx, q.dy],
                wide(color),
                wide(spec.as_ref().unwrap_or(&NO_PLANE)),
            ),
        };
        Single {
            z: [p.z.a0, p.z.dx, p.z.dy],
            q,
            color,
            spec,
            zmax: depth_max(bits) as f64,
            func,
            write,
            mask: p.mask,
            flat,
        }
    }

    #[target_feature(enable = "avx2")]
    #[inline]
    fn row<const D: u8, const C: u8>(&self, pyd: i32) -> SingleRow {
        let pyf = pyd as f32;
        let pyv = _mm_set1_ps(pyf);
        SingleRow {
            z: if D != NO_DEPTH { self.z[2] * pyf } else { 0.0 },
            q: if C != FLAT { self.q[2] * pyf } else { 0.0 },
            color: _mm_mul_ps(self.color[2], pyv),
            spec: _mm_mul_ps(self.spec[2], pyv),
        }
    }

    /// [`Plain::pixel`] at column `x`, `depth` the pixel's depth when `D` has depth.
    #[target_feature(enable = "avx2")]
    #[inline]
    fn pixel<const D: u8, const C: u8, const F: u8>(
        &self,
        row: &SingleRow,
        x: i32,
        color: &mut [u8; 4],
        depth: Option<&mut u32>,
    ) {
        let xf = x as f32;
        let zero = _mm_setzero_ps();
        let one = _mm_set1_ps(1.0);
        if let (true, Some(d)) = (D != NO_DEPTH, depth) {
            let z = self.z[0] + self.z[1] * xf + row.z;
            let z = _mm_min_ss(_mm_max_ss(_mm_set_ss(z), zero), one);
            let zf = if D == DEPTH16 {
                let f = _mm_add_ss(
                    _mm_mul_ss(z, _mm_set_ss(65535.0 / 65536.0)),
                    _mm_set_ss(128.0),
                );
                _mm_cvtsi128_si32(_mm_castps_si128(f)) as u32 & 0xffff
            } else {
                // Rounded in the current rounding mode, as round_even_f64's addition.
                let zd = _mm_mul_sd(_mm_cvtss_sd(_mm_setzero_pd(), z), _mm_set_sd(self.zmax));
                _mm_cvtsd_si64(zd) as u32
            };
            let pass = if F == LESS {
                zf < *d
            } else {
                self.func.test(zf, *d)
            };
            if !pass {
                return;
            }
            if self.write {
                *d = zf;
            }
        }
        let rgba = if C == FLAT {
            self.flat
        } else {
            let inv_q = 1.0 / (self.q[0] + self.q[1] * xf + row.q);
            let (xv, iv) = (_mm_set1_ps(xf), _mm_set1_ps(inv_q));
            let at = |p: &[__m128; 3], row: __m128| {
                _mm_mul_ps(_mm_add_ps(_mm_add_ps(p[0], _mm_mul_ps(p[1], xv)), row), iv)
            };
            let mut c = at(&self.color, row.color);
            if C == SMOOTH_SUM {
                // (c + (s.rgb, 0)) min 1: no NaN left, nothing above 1.
                let s = _mm_blend_ps::<0b1000>(at(&self.spec, row.spec), zero);
                c = _mm_min_ps(_mm_add_ps(c, s), one);
            } else {
                c = _mm_min_ps(one, c);
            }
            let u = _mm_cvtps_epi32(_mm_mul_ps(c, _mm_set1_ps(255.0)));
            let w = _mm_packs_epi32(u, u);
            _mm_cvtsi128_si32(_mm_packus_epi16(w, w)) as u32
        };
        let old = u32::from_le_bytes(*color);
        *color = ((old & !self.mask) | (rgba & self.mask)).to_le_bytes();
    }
}

/// [`Spans`]'s covered pixels of a box at most eight pixels wide and 64 pixels
/// large (`Spans::mask_bits_portable`): each row's first eight centres at
/// once, the three edge functions as the same 64-bit integer sums (exact: no
/// value comes near 2^63), a centre covered where the `or` of the three is not
/// negative (`movmskpd` reads the signs), as `Spans::row_bits` tests them.
#[target_feature(enable = "avx2")]
pub(super) fn mask_bits(e: [i64; 3], dx: [i64; 3], dy: [i64; 3], w: i32, h: i32) -> u64 {
    // Pixels t..t + 4 of the first row, per edge.
    let at = |k: usize, t: i64| {
        let v = |i: i64| e[k].wrapping_add(dx[k].wrapping_mul(t + i));
        _mm256_setr_epi64x(v(0), v(1), v(2), v(3))
    };
    let mut lo = [at(0, 0), at(1, 0), at(2, 0)];
    let mut hi = [at(0, 4), at(1, 4), at(2, 4)];
    let step = dy.map(|d| _mm256_set1_epi64x(d));
    let signs = |v: [__m256i; 3]| {
        let or = _mm256_or_si256(_mm256_or_si256(v[0], v[1]), v[2]);
        _mm256_movemask_pd(_mm256_castsi256_pd(or)) as u64
    };
    let cols = (1u64 << w) - 1;
    let mut bits = 0u64;
    for y in 0..h {
        let outside = if w > 4 {
            signs(lo) | signs(hi) << 4
        } else {
            signs(lo)
        };
        bits |= (!outside & cols) << (y * w);
        for k in 0..3 {
            lo[k] = _mm256_add_epi64(lo[k], step[k]);
            hi[k] = _mm256_add_epi64(hi[k], step[k]);
        }
    }
    bits
}
