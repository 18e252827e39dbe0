//! [`Plain`]'s span loop for a flat colour with a depth test, in AVX-512:
//! sixteen pixels per step. This is the depth pass of deferred shading
//! (`raster::deferred`: every layer's fragments are depth-tested and write
//! their triangle's id as a flat colour), where a fill-bound frame spends most
//! of its time, and of flat-shaded triangles (OpenGL 1.5, sections 3.5.1,
//! 4.1.5 and 4.2.2).
//!
//! Every lane is the arithmetic of [`super::avx2`]'s group (the same IEEE
//! operations in the same order, no fused multiply-add), so the bytes are the
//! AVX2 loop's and the general path's:
//! - `vmaxps`/`vminps` return their second operand when one is NaN, as there.
//! - Depth: 16 bits by the same float trick; other sizes by the same `f64`
//!   product, rounded by `vcvtpd2dq` (below 32 bits) or by the 1.5 * 2^52
//!   addition whose low 32 bits `vpmovqd` takes (32 bits).
//! - The depth test compares the same signed values (sign bits flipped for
//!   32 bits) and gives a lane mask; the depth and colour writes are masked
//!   stores of the lanes that pass, which touch no other pixel (a masked-off
//!   lane neither reads nor faults).
//!
//! Runs are taken sixteen pixels at a time from their first pixel, the rest as
//! one masked group.

use super::avx2::{ANY, DEPTH16, DEPTH32, DEPTH_FIXED, LESS, NO_DEPTH};
use super::{Plain, PlainColor, Spans};
use crate::core::types::CompareFunc;
use crate::raster::framebuffer::{depth_max, PixelTarget};
use crate::raster::Rect;
use core::arch::x86_64::*;

/// Whether this CPU runs the loop (`is_x86_feature_detected!` caches its answer).
#[inline]
pub(super) fn available() -> bool {
    std::arch::is_x86_feature_detected!("avx512f")
}

/// The covered runs of rows `r.y0..r.y1` of `p`, whose colour is flat and
/// whose depth kind `D` is not [`NO_DEPTH`]; `F` is [`LESS`] only for
/// `GL_LESS`. Anything else draws nothing (the caller never asks it).
#[target_feature(enable = "avx512f")]
#[inline(never)]
pub(super) fn flat_rows<T: PixelTarget, const D: u8, const F: u8>(
    p: &Plain,
    fb: &mut T,
    spans: &mut Spans,
    r: Rect,
) {
    let (PlainColor::Flat(flat), Some((func, write, bits))) = (p.color, p.depth) else {
        return;
    };
    if D == NO_DEPTH || (F == LESS && func != CompareFunc::Less) {
        return;
    }
    let k = Flat {
        a0: _mm512_set1_ps(p.z.a0),
        dx: _mm512_set1_ps(p.z.dx),
        zmax: _mm512_set1_pd(depth_max(bits) as f64),
        func,
        write,
        rgba: _mm512_set1_epi32(flat as i32),
        mask: p.mask,
    };
    let height = fb.height();
    let iota = _mm512_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15);
    for py in r.y0..r.y1 {
        let (lo, hi) = spans.next_row();
        if lo >= hi {
            continue;
        }
        let (colors, depths) = fb.span_mut(py, lo, hi);
        // The depth pointer is dereferenced for every pixel of `colors`.
        assert!(depths.len() == colors.len());
        // The row term `dy * py` of `Kernel::row`, for the row from the top.
        let row = _mm512_set1_ps(p.z.dy * (height - 1 - py) as f32);
        let n = colors.len();
        let (cp, dp) = (
            colors.as_mut_ptr() as *mut i32,
            depths.as_mut_ptr() as *mut i32,
        );
        let mut px = _mm512_cvtepi32_ps(_mm512_add_epi32(_mm512_set1_epi32(lo), iota));
        let mut i = 0;
        while i < n {
            let lanes: __mmask16 = if n - i >= 16 {
                0xffff
            } else {
                (1u16 << (n - i)) - 1
            };
            // SAFETY: the lanes of `lanes` are pixels i.. of `colors` and `depths`.
            unsafe { k.group::<D, F>(px, row, lanes, cp.add(i), dp.add(i)) };
            // Exact: |x| < 2^24.
            px = _mm512_add_ps(px, _mm512_set1_ps(16.0));
            i += 16;
        }
    }
}

/// A flat triangle's state for the vector registers.
struct Flat {
    /// `a0` and `dx` of the depth plane in every lane.
    a0: __m512,
    dx: __m512,
    /// `2^bits - 1` for the depth sizes other than 16.
    zmax: __m512d,
    func: CompareFunc,
    write: bool,
    rgba: __m512i,
    /// Colour-mask bytes.
    mask: u32,
}

impl Flat {
    /// Sixteen pixels from `c` and `d` on, `px` their columns, `row` the depth
    /// plane's row term; only the lanes of `lanes` exist.
    ///
    /// # Safety
    /// The pixels of the lanes of `lanes` must be valid for reads and writes at
    /// `c` and `d`.
    #[target_feature(enable = "avx512f")]
    #[inline]
    unsafe fn group<const D: u8, const F: u8>(
        &self,
        px: __m512,
        row: __m512,
        lanes: __mmask16,
        c: *mut i32,
        d: *mut i32,
    ) {
        let zero = _mm512_setzero_ps();
        let one = _mm512_set1_ps(1.0);
        // `a0 + dx * px + row` in `Plane::at`'s order, then clamped to [0, 1].
        let z = _mm512_add_ps(_mm512_add_ps(self.a0, _mm512_mul_ps(self.dx, px)), row);
        let z = _mm512_min_ps(_mm512_max_ps(z, zero), one);
        let zf = if D == DEPTH16 {
            // depth_fixed16: z * 65535/65536 + 128, the low 16 mantissa bits.
            let f = _mm512_add_ps(
                _mm512_mul_ps(z, _mm512_set1_ps(65535.0 / 65536.0)),
                _mm512_set1_ps(128.0),
            );
            _mm512_and_si512(_mm512_castps_si512(f), _mm512_set1_epi32(0xffff))
        } else {
            // depth_fixed_scaled: z as f64 * max, rounded.
            let lo = _mm512_cvtps_pd(_mm512_castps512_ps256(z));
            let hi = _mm512_cvtps_pd(_mm256_castpd_ps(_mm512_extractf64x4_pd::<1>(
                _mm512_castps_pd(z),
            )));
            let lo = _mm512_mul_pd(lo, self.zmax);
            let hi = _mm512_mul_pd(hi, self.zmax);
            let (lo, hi) = if D == DEPTH_FIXED {
                (_mm512_cvtpd_epi32(lo), _mm512_cvtpd_epi32(hi))
            } else {
                let magic = _mm512_set1_pd(6_755_399_441_055_744.0); // 1.5 * 2^52
                let low = |v: __m512d| {
                    _mm512_cvtepi64_epi32(_mm512_castpd_si512(_mm512_add_pd(v, magic)))
                };
                (low(lo), low(hi))
            };
            _mm512_inserti64x4::<1>(_mm512_castsi256_si512(lo), hi)
        };
        // SAFETY: the caller's contract for the lanes of `lanes`; the others
        // are not read.
        let old = unsafe { _mm512_maskz_loadu_epi32(lanes, d) };
        let pass = self.test::<D, F>(zf, old) & lanes;
        if pass == 0 {
            return;
        }
        if self.write {
            // SAFETY: `pass` is within `lanes`.
            unsafe { _mm512_mask_storeu_epi32(d, pass, zf) };
        }
        let rgba = if self.mask == u32::MAX {
            self.rgba
        } else {
            let m = _mm512_set1_epi32(self.mask as i32);
            // SAFETY: `pass` is within `lanes`.
            let old = unsafe { _mm512_maskz_loadu_epi32(pass, c) };
            _mm512_or_si512(_mm512_and_si512(self.rgba, m), _mm512_andnot_si512(m, old))
        };
        // SAFETY: `pass` is within `lanes`.
        unsafe { _mm512_mask_storeu_epi32(c, pass, rgba) };
    }

    /// The lanes where the depth test passes (`CompareFunc::test` on the
    /// unsigned values, as `Kernel::test`).
    #[target_feature(enable = "avx512f")]
    #[inline]
    fn test<const D: u8, const F: u8>(&self, zf: __m512i, old: __m512i) -> __mmask16 {
        let (z, d) = if D == DEPTH32 {
            let sign = _mm512_set1_epi32(i32::MIN);
            (_mm512_xor_si512(zf, sign), _mm512_xor_si512(old, sign))
        } else {
            (zf, old) // both below 2^31
        };
        if F == LESS {
            return _mm512_cmpgt_epi32_mask(d, z);
        }
        debug_assert!(F == ANY);
        match self.func {
            CompareFunc::Never => 0,
            CompareFunc::Less => _mm512_cmpgt_epi32_mask(d, z),
            CompareFunc::Equal => _mm512_cmpeq_epi32_mask(z, d),
            CompareFunc::LessEqual => _mm512_cmple_epi32_mask(z, d),
            CompareFunc::Greater => _mm512_cmpgt_epi32_mask(z, d),
            CompareFunc::NotEqual => _mm512_cmpneq_epi32_mask(z, d),
            CompareFunc::GreaterEqual => _mm512_cmpge_epi32_mask(z, d),
            CompareFunc::Always => 0xffff,
        }
    }
}
