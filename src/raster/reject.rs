//! Trivial rejection of mesh triangles, eight at a time: most triangles of a
//! finely tessellated mesh draw nothing at all (OpenGL 1.5, section 3.5.1:
//! culled, or covering no pixel centre), and finding that out one triangle at
//! a time costs more than drawing the rest.
//!
//! [`maybe_drawn`] takes the window positions of eight triangles and clears the
//! bit of each one that `triangle::draw_inline`, after the facing decision of
//! its mesh, provably draws nothing for. It runs the scalar path's own early
//! exits lane by lane, with the same arithmetic, so it decides as they do:
//! - facing: the same products and sums as [`super::area3`] (no fused
//!   multiply-add), then [`FaceRule::facing`]'s ordered comparisons;
//! - a vertex beyond [`MAX_COORD`] or NaN (`triangle`'s `placeable`);
//! - snapped bounds (1/256 pixel, `cvtps2dq` as `snap_vertices`) that miss the
//!   clip rectangle;
//! - for a snapped box of at most [`small::SIZE`] x [`small::SIZE`] pixels:
//!   zero snapped area, or no pixel centre passing the three edge functions
//!   (with the same tie rule as `small::coverage`), evaluated relative to the
//!   box's first pixel centre, where 32 bits hold them exactly.
//!
//! A triangle whose bit stays set is drawn by the scalar path from the start,
//! so the bytes never depend on this module: it only skips triangles that the
//! scalar path would skip (tested against it below). Without AVX2 every bit is
//! set.

// Indexed loops over the lanes and vertices read as the arrays are laid out.
#![allow(clippy::needless_range_loop)]

use super::small;
use super::triangle::{MAX_COORD, SUBPIXEL_BITS};
use super::{FaceRule, Rect};

/// Triangles per call.
pub const LANES: usize = 8;

/// The window positions of eight triangles: `x[k][l]`, `y[k][l]` of vertex `k`
/// of triangle `l`, in drawing order.
#[derive(Clone, Copy, Debug, Default)]
pub struct Positions {
    pub x: [[f32; LANES]; 3],
    pub y: [[f32; LANES]; 3],
}

/// What [`maybe_drawn`] found out about eight triangles.
#[derive(Clone, Copy, Debug, Default)]
pub struct Verdict {
    /// Bit `l` set unless triangle `l` draws nothing.
    pub keep: u8,
    /// The kept triangles whose snapped box is small: for them the fields
    /// below hold what the scalar path computes before its plane set-up.
    pub small: u8,
    /// Clockwise after snapping: the scalar path swaps vertices 1 and 2.
    pub cw: u8,
    /// The snapped vertices (after that swap), 1/256 pixel.
    pub xs: [[i32; LANES]; 3],
    pub ys: [[i32; LANES]; 3],
    /// The snapped box within the clip rectangle.
    pub x0: [i32; LANES],
    pub y0: [i32; LANES],
    pub x1: [i32; LANES],
    pub y1: [i32; LANES],
    /// `small::coverage` of the box.
    pub mask: [u16; LANES],
}

impl Verdict {
    /// Keeps the triangles `keep`, none of them small.
    #[inline]
    fn keep(&mut self, keep: u8) {
        self.keep = keep;
        self.small = 0;
        self.cw = 0;
    }

    /// The scalar path's snapped vertices (counter-clockwise), box within the
    /// clip rectangle and covered centres of small kept triangle `l`.
    #[inline]
    pub fn small_triangle(&self, l: usize) -> ([i64; 3], [i64; 3], Rect, u32) {
        let (r, mask) = self.small_box(l);
        // Element by element (`array::map` here was a call per array).
        let (xs, ys) = (&self.xs, &self.ys);
        (
            [xs[0][l] as i64, xs[1][l] as i64, xs[2][l] as i64],
            [ys[0][l] as i64, ys[1][l] as i64, ys[2][l] as i64],
            r,
            mask,
        )
    }

    /// The box within the clip rectangle and covered centres of small kept
    /// triangle `l` (of [`Verdict::small_triangle`]).
    #[inline]
    pub fn small_box(&self, l: usize) -> (Rect, u32) {
        let r = Rect {
            x0: self.x0[l],
            y0: self.y0[l],
            x1: self.x1[l],
            y1: self.y1[l],
        };
        (r, self.mask[l] as u32)
    }
}

/// Which of the triangles of `p`, of a mesh whose facing `rule` decides, draw
/// nothing into `clip` (the clip rectangle within the target's bounds).
/// `coverage`: whether the positions are those the triangles are drawn with
/// (not so for the back-facing triangles of a two-sided mesh, which take the
/// back-face vertices), which the bounds and coverage tests need.
///
/// The verdict goes into `out` (reused from group to group: its 340 bytes are
/// not copied), whose per-lane fields are set for the `small` lanes only.
#[inline]
pub fn maybe_drawn(p: &Positions, rule: FaceRule, coverage: bool, clip: Rect, out: &mut Verdict) {
    #[cfg(target_arch = "x86_64")]
    if std::arch::is_x86_feature_detected!("avx2") {
        // SAFETY: the CPU supports AVX2 (checked on this line), the only
        // requirement of a `#[target_feature(enable = "avx2")]` function.
        return unsafe { avx2::maybe_drawn(p, rule, coverage, clip, out) };
    }
    let _ = (p, rule, coverage, clip);
    // Every triangle kept, knowing nothing more.
    out.keep(0xff);
}

/// Whether [`maybe_drawn`] rejects anything on this CPU (else it need not be called).
#[inline]
pub fn available() -> bool {
    #[cfg(target_arch = "x86_64")]
    {
        std::arch::is_x86_feature_detected!("avx2")
    }
    #[cfg(not(target_arch = "x86_64"))]
    {
        false
    }
}

/// The positions of the vertices `ids` (`ids[k][l]`: vertex `k` of triangle
/// `l`) among `xy` (every vertex's window `x`, `y`); NaN for an id that is
/// not in `xy` ([`maybe_drawn`] rejects such a triangle, and the scalar path
/// draws nothing for it either). Into `p` (reused: not copied).
#[inline]
pub fn positions(xy: &[[f32; 2]], ids: &[[u32; LANES]; 3], p: &mut Positions) {
    #[cfg(target_arch = "x86_64")]
    if std::arch::is_x86_feature_detected!("avx2") {
        // SAFETY: the CPU supports AVX2 (checked on this line), the only
        // requirement of a `#[target_feature(enable = "avx2")]` function.
        if unsafe { avx2::positions(xy, ids, p) } {
            return;
        }
    }
    for k in 0..3 {
        for l in 0..LANES {
            let v = xy.get(ids[k][l] as usize);
            p.x[k][l] = v.map_or(f32::NAN, |v| v[0]);
            p.y[k][l] = v.map_or(f32::NAN, |v| v[1]);
        }
    }
}

#[cfg(target_arch = "x86_64")]
mod avx2 {
    use super::*;
    use std::arch::x86_64::*;

    /// Sub-pixel units per pixel, and half of it (a pixel centre).
    const ONE: i32 = 1 << SUBPIXEL_BITS;
    const HALF: i32 = ONE / 2;

    #[inline]
    #[target_feature(enable = "avx2")]
    fn load(a: &[f32; LANES]) -> __m256 {
        _mm256_setr_ps(a[0], a[1], a[2], a[3], a[4], a[5], a[6], a[7])
    }

    #[target_feature(enable = "avx2")]
    pub fn maybe_drawn(
        p: &Positions,
        rule: FaceRule,
        coverage: bool,
        clip: Rect,
        out: &mut Verdict,
    ) {
        let x = [load(&p.x[0]), load(&p.x[1]), load(&p.x[2])];
        let y = [load(&p.y[0]), load(&p.y[1]), load(&p.y[2])];
        let zero = _mm256_setzero_ps();
        let none = _mm256_setzero_si256();
        let ones = _mm256_set1_epi32(-1);
        // area3: cross(0, 1) + cross(1, 2) + cross(2, 0), left to right.
        let cross = |a: usize, b: usize| {
            _mm256_sub_ps(_mm256_mul_ps(x[a], y[b]), _mm256_mul_ps(x[b], y[a]))
        };
        let area = _mm256_add_ps(_mm256_add_ps(cross(0, 1), cross(1, 2)), cross(2, 0));
        // FaceRule::facing: ordered comparisons (false for NaN).
        let inf = _mm256_set1_ps(f32::INFINITY);
        let ccw = _mm256_and_ps(
            _mm256_cmp_ps::<_CMP_GT_OQ>(area, zero),
            _mm256_cmp_ps::<_CMP_LT_OQ>(area, inf),
        );
        let cw = _mm256_and_ps(
            _mm256_cmp_ps::<_CMP_LT_OQ>(area, zero),
            _mm256_cmp_ps::<_CMP_GT_OQ>(area, _mm256_set1_ps(f32::NEG_INFINITY)),
        );
        let drawn = |sign: f32, m: __m256| {
            if rule.facing(sign).is_some() {
                m
            } else {
                zero
            }
        };
        let mut keep = _mm256_or_ps(drawn(1.0, ccw), drawn(-1.0, cw));
        if !coverage || _mm256_movemask_ps(keep) == 0 {
            return out.keep(_mm256_movemask_ps(keep) as u8);
        }
        // placeable: |v| <= MAX_COORD (ordered: false for NaN).
        let abs = _mm256_castsi256_ps(_mm256_set1_epi32(0x7fff_ffff));
        let lim = _mm256_set1_ps(MAX_COORD);
        for v in x.iter().chain(&y) {
            keep = _mm256_and_ps(
                keep,
                _mm256_cmp_ps::<_CMP_LE_OQ>(_mm256_and_ps(*v, abs), lim),
            );
        }
        let mut keep = _mm256_castps_si256(keep);
        // snap_vertices: exact scaling, rounded to nearest even (|v| <= 2^28
        // in the lanes kept; the others are never read).
        let scale = _mm256_set1_ps(ONE as f32);
        let xi = x.map(|v| _mm256_cvtps_epi32(_mm256_mul_ps(v, scale)));
        let yi = y.map(|v| _mm256_cvtps_epi32(_mm256_mul_ps(v, scale)));
        // snapped_bounds, then within the clip rectangle.
        let half = _mm256_set1_epi32(HALF);
        let one = _mm256_set1_epi32(1);
        let lo = |v: [__m256i; 3]| {
            _mm256_srai_epi32::<{ SUBPIXEL_BITS as i32 }>(_mm256_sub_epi32(
                _mm256_min_epi32(_mm256_min_epi32(v[0], v[1]), v[2]),
                half,
            ))
        };
        let hi = |v: [__m256i; 3]| {
            _mm256_add_epi32(
                _mm256_srai_epi32::<{ SUBPIXEL_BITS as i32 }>(_mm256_sub_epi32(
                    _mm256_max_epi32(_mm256_max_epi32(v[0], v[1]), v[2]),
                    half,
                )),
                one,
            )
        };
        let (bx0, bx1, by0, by1) = (lo(xi), hi(xi), lo(yi), hi(yi));
        let rx0 = _mm256_max_epi32(bx0, _mm256_set1_epi32(clip.x0));
        let ry0 = _mm256_max_epi32(by0, _mm256_set1_epi32(clip.y0));
        let rx1 = _mm256_min_epi32(bx1, _mm256_set1_epi32(clip.x1));
        let ry1 = _mm256_min_epi32(by1, _mm256_set1_epi32(clip.y1));
        keep = _mm256_and_si256(
            keep,
            _mm256_and_si256(_mm256_cmpgt_epi32(rx1, rx0), _mm256_cmpgt_epi32(ry1, ry0)),
        );
        // small::fits (the snapped box, not its clipped part).
        let size = _mm256_set1_epi32(small::SIZE + 1);
        let fits = _mm256_and_si256(
            _mm256_cmpgt_epi32(size, _mm256_sub_epi32(bx1, bx0)),
            _mm256_cmpgt_epi32(size, _mm256_sub_epi32(by1, by0)),
        );
        let bits = |m: __m256i| _mm256_movemask_ps(_mm256_castsi256_ps(m)) as u8;
        if bits(_mm256_and_si256(keep, fits)) == 0 {
            // No small box among the triangles kept so far.
            return out.keep(bits(keep));
        }
        // Relative to the clipped box's first pixel centre (small in the
        // lanes that fit).
        let ox = _mm256_add_epi32(_mm256_slli_epi32::<{ SUBPIXEL_BITS as i32 }>(rx0), half);
        let oy = _mm256_add_epi32(_mm256_slli_epi32::<{ SUBPIXEL_BITS as i32 }>(ry0), half);
        let mut px = xi.map(|v| _mm256_sub_epi32(v, ox));
        let mut py = yi.map(|v| _mm256_sub_epi32(v, oy));
        let mul = |a, b| _mm256_mullo_epi32(a, b);
        let sub = |a, b| _mm256_sub_epi32(a, b);
        let area = sub(
            mul(sub(px[1], px[0]), sub(py[2], py[0])),
            mul(sub(px[2], px[0]), sub(py[1], py[0])),
        );
        let flat = _mm256_cmpeq_epi32(area, none);
        // Clockwise: vertices 1 and 2 swapped, as the scalar path does.
        let cw = _mm256_cmpgt_epi32(none, area);
        let swap = |v: &mut [__m256i; 3]| {
            let (a, b) = (v[1], v[2]);
            v[1] = _mm256_blendv_epi8(a, b, cw);
            v[2] = _mm256_blendv_epi8(b, a, cw);
        };
        swap(&mut px);
        swap(&mut py);
        // small::edge_row for edges 0-1, 1-2, 2-0: the value at the first
        // centre, the step per pixel and per row.
        let edge = |a: usize, b: usize| {
            let (dx, dy) = (sub(px[b], px[a]), sub(py[b], py[a]));
            let tie = _mm256_or_si256(
                _mm256_cmpgt_epi32(none, dy),
                _mm256_and_si256(_mm256_cmpeq_epi32(dy, none), _mm256_cmpgt_epi32(dx, none)),
            );
            // c - (!tie as i32): tie is -1 where the tie is included, else 0.
            let c = sub(sub(mul(dy, px[a]), mul(dx, py[a])), one);
            let c = sub(c, tie);
            let step = _mm256_set1_epi32(ONE);
            (c, sub(none, mul(dy, step)), mul(dx, step))
        };
        let edges = [edge(0, 1), edge(1, 2), edge(2, 0)];
        let (w, h) = (sub(rx1, rx0), sub(ry1, ry0));
        // AND over the box's centres of (e0 | e1 | e2), with every bit set at
        // centres outside the clipped box: its sign bit is clear exactly where
        // some centre is covered.
        // Byte `4 j + i`: the lanes (bit l) where centre (i, j) is covered.
        // Only the columns and rows some small box kept has (a square of 2, 3
        // or 4, each loop unrolled): every centre past them is outside all of
        // those boxes, and the other lanes' centres are not used.
        let small_kept = _mm256_and_si256(keep, fits);
        let widest = |v: __m256i| {
            let v = _mm256_and_si256(v, small_kept);
            let m = _mm_max_epi32(_mm256_castsi256_si128(v), _mm256_extracti128_si256::<1>(v));
            let m = _mm_max_epi32(m, _mm_shuffle_epi32::<0b01_00_11_10>(m));
            let m = _mm_max_epi32(m, _mm_shuffle_epi32::<0b10_11_00_01>(m));
            _mm_cvtsi128_si32(m)
        };
        let side = widest(w).max(widest(h));
        let (all, centres) = match side {
            ..=2 => centres_of::<2>(&edges, w, h),
            3 => centres_of::<3>(&edges, w, h),
            _ => centres_of::<{ small::SIZE }>(&edges, w, h),
        };
        let covered = _mm256_cmpgt_epi32(all, ones);
        // A small box is drawn only with a nonzero area and a covered centre.
        let small_drawn = _mm256_andnot_si256(flat, covered);
        keep = _mm256_and_si256(
            keep,
            _mm256_or_si256(_mm256_andnot_si256(fits, ones), small_drawn),
        );
        let small = bits(_mm256_and_si256(keep, fits));
        out.keep = bits(keep);
        out.small = small;
        out.cw = bits(cw);
        if small == 0 {
            return;
        }
        let store = |d: &mut [i32; LANES], v: __m256i| {
            // SAFETY: an unaligned 32-byte store into eight `i32`s.
            unsafe { _mm256_storeu_si256(d.as_mut_ptr().cast(), v) }
        };
        // Absolute again, after the swap.
        for k in 0..3 {
            store(&mut out.xs[k], _mm256_add_epi32(px[k], ox));
            store(&mut out.ys[k], _mm256_add_epi32(py[k], oy));
        }
        store(&mut out.x0, rx0);
        store(&mut out.y0, ry0);
        store(&mut out.x1, rx1);
        store(&mut out.y1, ry1);
        // Bit l of every byte, as one bit per centre.
        let c = _mm_setr_epi8(
            centres[0] as i8,
            centres[1] as i8,
            centres[2] as i8,
            centres[3] as i8,
            centres[4] as i8,
            centres[5] as i8,
            centres[6] as i8,
            centres[7] as i8,
            centres[8] as i8,
            centres[9] as i8,
            centres[10] as i8,
            centres[11] as i8,
            centres[12] as i8,
            centres[13] as i8,
            centres[14] as i8,
            centres[15] as i8,
        );
        let mut left = small;
        while left != 0 {
            let l = left.trailing_zeros();
            left &= left - 1;
            let at_top = _mm_sll_epi64(c, _mm_cvtsi32_si128(7 - l as i32));
            out.mask[l as usize] = _mm_movemask_epi8(at_top) as u16;
        }
    }

    /// The centres of the first `N` columns and rows of every lane's box (`w`
    /// by `h` pixels, `edges` its edge functions at the first centre with their
    /// steps per column and row): the AND over them of `e0 | e1 | e2`, with
    /// every bit set at centres outside the box (its sign bit is clear exactly
    /// where some centre is covered), and per centre `4 j + i` the lanes (bit
    /// `l`) where it is covered.
    #[target_feature(enable = "avx2")]
    #[inline]
    fn centres_of<const N: i32>(
        edges: &[(__m256i, __m256i, __m256i); 3],
        w: __m256i,
        h: __m256i,
    ) -> (__m256i, [u8; 16]) {
        let ones = _mm256_set1_epi32(-1);
        let mut all = ones;
        let mut centres = [0u8; 16];
        let mut row = edges.map(|(c, _, _)| c);
        for j in 0..N {
            let out_row = _mm256_cmpgt_epi32(_mm256_set1_epi32(j + 1), h);
            let mut e = row;
            for i in 0..N {
                let out = _mm256_or_si256(out_row, _mm256_cmpgt_epi32(_mm256_set1_epi32(i + 1), w));
                let v = _mm256_or_si256(_mm256_or_si256(_mm256_or_si256(e[0], e[1]), e[2]), out);
                all = _mm256_and_si256(all, v);
                let covered = _mm256_cmpgt_epi32(v, ones);
                centres[(small::SIZE * j + i) as usize] =
                    _mm256_movemask_ps(_mm256_castsi256_ps(covered)) as u8;
                for k in 0..3 {
                    e[k] = _mm256_add_epi32(e[k], edges[k].1);
                }
            }
            for k in 0..3 {
                row[k] = _mm256_add_epi32(row[k], edges[k].2);
            }
        }
        (all, centres)
    }

    /// [`super::positions`] by gathers into `p`, once every id is known to
    /// be in `xy`; false, and `p` untouched, when one is not.
    #[target_feature(enable = "avx2")]
    pub fn positions(xy: &[[f32; 2]], ids: &[[u32; LANES]; 3], p: &mut Positions) -> bool {
        // SAFETY: unaligned 32-byte loads of eight `u32`s each.
        let id = unsafe {
            [
                _mm256_loadu_si256(ids[0].as_ptr().cast()),
                _mm256_loadu_si256(ids[1].as_ptr().cast()),
                _mm256_loadu_si256(ids[2].as_ptr().cast()),
            ]
        };
        // Unsigned: every id below the count, and every index below 2^31.
        let len = xy.len().min(i32::MAX as usize / 2) as i32;
        let max = _mm256_max_epu32(_mm256_max_epu32(id[0], id[1]), id[2]);
        let over = _mm256_cmpeq_epi32(_mm256_max_epu32(max, _mm256_set1_epi32(len)), max);
        if _mm256_movemask_epi8(over) != 0 {
            return false;
        }
        let base = xy.as_ptr().cast::<f32>();
        for k in 0..3 {
            let at = _mm256_slli_epi32::<1>(id[k]);
            // SAFETY: every id is below `xy.len()` (checked above), so floats
            // `2 id` and `2 id + 1` lie within `xy` (pairs of `f32`), and `at`
            // does not overflow.
            unsafe {
                let x = _mm256_i32gather_ps::<4>(base, at);
                let y = _mm256_i32gather_ps::<4>(base.add(1), at);
                _mm256_storeu_ps(p.x[k].as_mut_ptr(), x);
                _mm256_storeu_ps(p.y[k].as_mut_ptr(), y);
            }
        }
        true
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::core::types::{Face, FrontFace};
    use crate::raster::fragment::FragmentOps;
    use crate::raster::framebuffer::Framebuffer;
    use crate::raster::test_rng::Rng;
    use crate::raster::triangle::{draw_inline, draw_small, snapped_bounds};
    use crate::raster::{area3, Shading, WinVertex};
    use glam::Vec4;

    fn vertex(x: f32, y: f32) -> WinVertex {
        WinVertex {
            x,
            y,
            z: 0.5,
            inv_w: 1.0,
            // Varied (so that the smooth colour's vertex order shows), alpha 1
            // (so that every drawn pixel changes).
            color: Vec4::new((x * 0.37).fract().abs(), (y * 0.61).fract().abs(), 0.3, 1.0),
            spec: Vec4::ZERO,
            fog: 0.0,
            tex: Vec4::ZERO,
        }
    }

    /// A coordinate: mostly within a few pixels of the 16 x 16 target (tiny
    /// triangles near pixel centres and edges, on exact centres for ties),
    /// sometimes far, huge, infinite or NaN.
    fn coord(rng: &mut Rng, base: f32) -> f32 {
        match rng.int(0, 99) {
            0 => f32::NAN,
            1 => f32::INFINITY,
            2 => -3e7,
            3 => MAX_COORD,
            4 => rng.range(-40.0, 60.0),
            5..=14 => (base + rng.int(-3, 3) as f32 + 0.5).max(-4.0),
            15..=24 => base + rng.int(-12, 12) as f32 / 256.0,
            _ => base + rng.range(-2.5, 2.5),
        }
    }

    /// The bits of the triangles that the scalar path (facing by `rule`, then
    /// `draw_inline` into a cleared 16 x 16 target clipped to `clip`) draws
    /// something for; `fits[l]`: whether triangle `l`'s snapped box is small.
    fn scalar(p: &Positions, rule: FaceRule, clip: Rect) -> (u8, [bool; LANES]) {
        let mut drawn = 0u8;
        let mut fits = [false; LANES];
        let ops = FragmentOps::simple(None);
        for l in 0..LANES {
            let v: [WinVertex; 3] = std::array::from_fn(|k| vertex(p.x[k][l], p.y[k][l]));
            let snap = |c: f32| (c as f64 * 256.0).round_ties_even() as i64;
            let (xs, ys) = (v.map(|v| snap(v.x)), v.map(|v| snap(v.y)));
            let cells = |s: [i64; 3]| {
                let lo = (s.iter().min().unwrap() - 128) >> 8;
                let hi = ((s.iter().max().unwrap() - 128) >> 8) + 1;
                hi - lo
            };
            fits[l] = v
                .iter()
                .all(|v| v.x.abs() <= MAX_COORD && v.y.abs() <= MAX_COORD)
                && cells(xs) <= small::SIZE as i64
                && cells(ys) <= small::SIZE as i64;
            if rule.facing(area3([&v[0], &v[1], &v[2]])).is_none() {
                continue;
            }
            let mut fb = Framebuffer::new(16, 16, 0);
            let before = fb.color.to_vec();
            draw_inline(
                &mut fb,
                &ops,
                clip,
                [&v[0], &v[1], &v[2]],
                Shading::Smooth,
                None,
            );
            if fb.color != before {
                drawn |= 1 << l;
            }
        }
        (drawn, fits)
    }

    /// The small kept triangles' data is the scalar path's, and drawing from
    /// it gives the scalar path's bytes.
    fn check_small(p: &Positions, verdict: &Verdict, clip: Rect, case: usize) {
        let ops = FragmentOps::simple(None);
        for l in 0..LANES {
            if verdict.small & (1 << l) == 0 {
                continue;
            }
            assert!(verdict.keep & (1 << l) != 0, "case {case} lane {l}");
            let v: [WinVertex; 3] = std::array::from_fn(|k| vertex(p.x[k][l], p.y[k][l]));
            let snap = |c: f32| (c as f64 * 256.0).round_ties_even() as i64;
            let (mut xs, mut ys) = (v.map(|v| snap(v.x)), v.map(|v| snap(v.y)));
            let area = (xs[1] - xs[0]) * (ys[2] - ys[0]) - (xs[2] - xs[0]) * (ys[1] - ys[0]);
            let cw = area < 0;
            if cw {
                xs.swap(1, 2);
                ys.swap(1, 2);
            }
            let r = snapped_bounds(&xs, &ys).intersect(&clip);
            let want = (xs, ys, r, small::coverage(&xs, &ys, r));
            assert_eq!(verdict.small_triangle(l), want, "case {case} lane {l}");
            assert_eq!(verdict.cw & (1 << l) != 0, cw, "case {case} lane {l}");
            let (mut a, mut b) = (Framebuffer::new(16, 16, 0), Framebuffer::new(16, 16, 0));
            let (v0, v1, v2) = if cw {
                (&v[0], &v[2], &v[1])
            } else {
                (&v[0], &v[1], &v[2])
            };
            draw_small(&mut a, &ops, [v0, v1, v2], Shading::Smooth, None, want);
            draw_inline(
                &mut b,
                &ops,
                clip,
                [&v[0], &v[1], &v[2]],
                Shading::Smooth,
                None,
            );
            assert!(a.color == b.color, "case {case} lane {l}");
        }
    }

    /// The gathered positions are the vertices' (NaN payloads and signed
    /// zeros included), NaN for ids past the vertices.
    #[test]
    fn positions_are_the_vertices_own() {
        let mut rng = Rng(0x1234_5678_9abc_def1);
        let special = [f32::from_bits(0x7FC0_1234), -0.0, 1e-40, f32::INFINITY];
        for n in [0usize, 1, 7, 300] {
            let xy: Vec<[f32; 2]> = (0..n)
                .map(|i| [special[i % 4], rng.range(-9.0, 9.0)])
                .collect();
            let mut p = Positions::default();
            for case in 0..200 {
                let wild = case % 3 == 0;
                let ids: [[u32; LANES]; 3] = std::array::from_fn(|_| {
                    std::array::from_fn(|_| match rng.int(0, 19) {
                        0 if wild => u32::MAX,
                        1 if wild => n as u32,
                        _ => rng.int(0, n.max(1) as i64 - 1) as u32,
                    })
                });
                // Over what an earlier case left (every position is written).
                positions(&xy, &ids, &mut p);
                for k in 0..3 {
                    for l in 0..LANES {
                        let want = xy.get(ids[k][l] as usize).map_or([f32::NAN; 2], |v| *v);
                        let got = [p.x[k][l], p.y[k][l]];
                        if want[0].is_nan() && xy.get(ids[k][l] as usize).is_none() {
                            assert!(got[0].is_nan() && got[1].is_nan(), "n {n} case {case}");
                        } else {
                            assert_eq!(got.map(f32::to_bits), want.map(f32::to_bits), "n {n}");
                        }
                    }
                }
            }
        }
    }

    #[test]
    fn rejects_only_what_the_scalar_path_draws_nothing_for() {
        if !available() {
            return;
        }
        let mut rng = Rng(0x9e37_79b9_7f4a_7c15);
        let rules = [
            FaceRule::new(FrontFace::Ccw, None),
            FaceRule::new(FrontFace::Ccw, Some(Face::Back)),
            FaceRule::new(FrontFace::Cw, Some(Face::Back)),
            FaceRule::new(FrontFace::Ccw, Some(Face::Front)),
            FaceRule::new(FrontFace::Ccw, Some(Face::FrontAndBack)),
        ];
        let (mut small_empty, mut rejected) = (0, 0);
        let mut verdict = Verdict::default();
        for case in 0..3000 {
            let rule = rules[case % rules.len()];
            let clip = if rng.chance(70) {
                Rect {
                    x0: 0,
                    y0: 0,
                    x1: 16,
                    y1: 16,
                }
            } else {
                let (x0, y0) = (rng.int(0, 8) as i32, rng.int(0, 8) as i32);
                Rect {
                    x0,
                    y0,
                    x1: x0 + rng.int(0, 8) as i32,
                    y1: y0 + rng.int(0, 8) as i32,
                }
            };
            let mut p = Positions::default();
            // Every third group all tiny (boxes of 1 to 3 pixels: the coverage
            // loops of 2 and 3 columns), the others of any size.
            let tiny = case % 3 == 1;
            for l in 0..LANES {
                let (bx, by) = (rng.range(-2.0, 18.0), rng.range(-2.0, 18.0));
                let collinear = rng.chance(4);
                for k in 0..3 {
                    let mut at = |base: f32| {
                        if tiny {
                            base + rng.range(-0.9, 0.9)
                        } else {
                            coord(&mut rng, base)
                        }
                    };
                    p.x[k][l] = at(bx);
                    p.y[k][l] = if collinear {
                        p.x[k][l] * 0.5 + 1.0
                    } else {
                        at(by)
                    };
                }
            }
            let (want, fits) = scalar(&p, rule, clip);
            for coverage in [true, false] {
                // Over the last case's verdict (only the small lanes' fields are read).
                maybe_drawn(&p, rule, coverage, clip, &mut verdict);
                let got = verdict.keep;
                check_small(&p, &verdict, clip, case);
                assert_eq!(
                    got & want,
                    want,
                    "case {case}: rejected a drawn triangle ({p:?})"
                );
                if !coverage {
                    continue;
                }
                for l in 0..LANES {
                    if fits[l] && want & (1 << l) == 0 {
                        small_empty += 1;
                        // A small box's triangle that draws nothing is always found out.
                        assert_eq!(got & (1 << l), 0, "case {case} lane {l}: {p:?}");
                    }
                    rejected += ((got >> l) & 1 == 0) as u32;
                }
            }
        }
        // The cases exercise what they claim to.
        assert!(
            small_empty > 3000 && rejected > 8000,
            "{small_empty} {rejected}"
        );
    }
}
