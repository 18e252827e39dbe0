//! Facing and culling decided before lighting (sections 2.14 and 3.5.1): which
//! vertices a triangle that is drawn uses. A queued mesh's triangles are culled
//! when the bin draws them (`raster/bin.rs`), from their window positions and
//! the face rule; deciding the same thing first, from the same positions by the
//! same operations ([`crate::raster::area3_xy`], [`FaceRule::facing`]), lets the
//! pipeline light only the vertices of the triangles that are kept (a closed
//! surface culls about half). A culled triangle's vertex colours are never read.
//!
//! With AVX2 (detected at run time) eight triangles are decided at a time, their
//! positions gathered; each lane's area is the scalar sum in the scalar order,
//! so both builds mark the same vertices (the tests check it).

use crate::raster::{area3_xy, FaceRule};
use glam::Vec4;

/// The triangles of a batch, in the forms [`mark`] decides eight at a time.
#[derive(Clone, Copy, Debug)]
pub enum Triangles<'a> {
    /// `GL_TRIANGLES`: triangle `k` is vertices `3k, 3k + 1, 3k + 2`.
    List,
    /// `GL_TRIANGLE_STRIP`: `k + odd, k + 1 - odd, k + 2` (`odd = k & 1`).
    Strip,
    /// `GL_TRIANGLE_FAN`: `0, k + 1, k + 2`.
    Fan,
    /// `GL_POLYGON`: `k + 1, k + 2, 0` (as the bin records it).
    Polygon,
    /// `GL_TRIANGLES` through an index list: `ix[3k], ix[3k + 1], ix[3k + 2]`.
    Indexed(&'a [u32]),
}

impl Triangles<'_> {
    /// Vertices of triangle `k`.
    #[inline(always)]
    fn at(&self, k: usize) -> [usize; 3] {
        match self {
            Triangles::List => [3 * k, 3 * k + 1, 3 * k + 2],
            Triangles::Strip => {
                let odd = k & 1;
                [k + odd, k + 1 - odd, k + 2]
            }
            Triangles::Fan => [0, k + 1, k + 2],
            Triangles::Polygon => [k + 1, k + 2, 0],
            Triangles::Indexed(ix) => [ix[3 * k], ix[3 * k + 1], ix[3 * k + 2]].map(|i| i as usize),
        }
    }
}

/// Marks in `drawn` the three vertices of each of the first `count` triangles
/// of `tris` that `rule` draws, by its (twice signed) area from the window
/// positions `pos` (`x`, `y` of each). Every vertex index must be below
/// `pos.len()` and `drawn.len()`, and every triangle must exist (`Indexed`
/// holding `3 * count` indices); the caller checks both.
pub fn mark(tris: Triangles<'_>, count: usize, pos: &[Vec4], rule: FaceRule, drawn: &mut [bool]) {
    #[cfg(target_arch = "x86_64")]
    if pos.len() < (1 << 28) && std::arch::is_x86_feature_detected!("avx2") {
        // SAFETY: the CPU supports AVX2 (checked on this line), the only
        // requirement of a `#[target_feature(enable = "avx2")]` function.
        let done = unsafe { avx2::mark(tris, count, pos, rule, drawn) };
        mark_each(tris, done..count, pos, rule, drawn);
        return;
    }
    mark_each(tris, 0..count, pos, rule, drawn);
}

/// [`mark`] one triangle at a time, for triangles `ks`.
pub fn mark_each(
    tris: Triangles<'_>,
    ks: std::ops::Range<usize>,
    pos: &[Vec4],
    rule: FaceRule,
    drawn: &mut [bool],
) {
    for k in ks {
        mark_one(tris.at(k), pos, rule, drawn);
    }
}

/// Marks triangle `v`'s vertices if `rule` draws it, and says whether it does
/// (a triangle with an index out of range marks nothing).
#[inline(always)]
pub fn mark_one(v: [usize; 3], pos: &[Vec4], rule: FaceRule, drawn: &mut [bool]) -> bool {
    let [i, j, k] = v;
    let (Some(a), Some(b), Some(c)) = (pos.get(i), pos.get(j), pos.get(k)) else {
        return false;
    };
    let kept = rule
        .facing(area3_xy([[a.x, a.y], [b.x, b.y], [c.x, c.y]]))
        .is_some();
    if kept {
        for d in v {
            if let Some(d) = drawn.get_mut(d) {
                *d = true;
            }
        }
    }
    kept
}

#[cfg(target_arch = "x86_64")]
mod avx2 {
    use super::*;
    use std::arch::x86_64::*;

    /// Decides whole groups of eight triangles; returns how many triangles it did.
    #[target_feature(enable = "avx2")]
    pub(super) fn mark(
        tris: Triangles<'_>,
        count: usize,
        pos: &[Vec4],
        rule: FaceRule,
        drawn: &mut [bool],
    ) -> usize {
        let whole = count - count % 8;
        // Indices of the last triangle bound all others; out of range: leave it
        // all to the checked scalar loop.
        if whole == 0 || !in_range(tris, count, pos.len().min(drawn.len())) {
            return 0;
        }
        let (ccw, cw) = (rule.facing(1.0).is_some(), rule.facing(-1.0).is_some());
        let iota = _mm256_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7);
        let one = _mm256_set1_epi32(1);
        let base = pos.as_ptr() as *const f32;
        let zero = _mm256_setzero_ps();
        let (inf, ninf) = (
            _mm256_set1_ps(f32::INFINITY),
            _mm256_set1_ps(f32::NEG_INFINITY),
        );
        for t in (0..whole).step_by(8) {
            let k = _mm256_add_epi32(_mm256_set1_epi32(t as i32), iota);
            let [i0, i1, i2] = match tris {
                Triangles::List => {
                    let k3 = _mm256_add_epi32(_mm256_add_epi32(k, k), k);
                    [
                        k3,
                        _mm256_add_epi32(k3, one),
                        _mm256_add_epi32(k3, _mm256_set1_epi32(2)),
                    ]
                }
                Triangles::Strip => {
                    let odd = _mm256_and_si256(k, one);
                    let k1 = _mm256_add_epi32(k, one);
                    [
                        _mm256_add_epi32(k, odd),
                        _mm256_sub_epi32(k1, odd),
                        _mm256_add_epi32(k1, one),
                    ]
                }
                Triangles::Fan => {
                    let k1 = _mm256_add_epi32(k, one);
                    [_mm256_setzero_si256(), k1, _mm256_add_epi32(k1, one)]
                }
                Triangles::Polygon => {
                    let k1 = _mm256_add_epi32(k, one);
                    [k1, _mm256_add_epi32(k1, one), _mm256_setzero_si256()]
                }
                Triangles::Indexed(ix) => {
                    let k3 = _mm256_add_epi32(_mm256_add_epi32(k, k), k);
                    let p = ix.as_ptr() as *const i32;
                    // SAFETY: triangles t..t + 8 exist, so indices 3k..3k + 2
                    // of every lane are within `ix` (checked by `in_range`).
                    unsafe {
                        [
                            _mm256_i32gather_epi32::<4>(p, k3),
                            _mm256_i32gather_epi32::<4>(p, _mm256_add_epi32(k3, one)),
                            _mm256_i32gather_epi32::<4>(
                                p,
                                _mm256_add_epi32(k3, _mm256_set1_epi32(2)),
                            ),
                        ]
                    }
                }
            };
            // x and y of each vertex: float 4i and 4i + 1 from the positions.
            let xy = |i: __m256i| {
                let i4 = _mm256_slli_epi32::<2>(i);
                // SAFETY: every index is below `pos.len()` (`in_range`), so
                // floats 4i and 4i + 1 lie within `pos`.
                unsafe {
                    (
                        _mm256_i32gather_ps::<4>(base, i4),
                        _mm256_i32gather_ps::<4>(base.add(1), i4),
                    )
                }
            };
            let (a, b, c) = (xy(i0), xy(i1), xy(i2));
            let cross = |p: (__m256, __m256), q: (__m256, __m256)| {
                _mm256_sub_ps(_mm256_mul_ps(p.0, q.1), _mm256_mul_ps(q.0, p.1))
            };
            let area = _mm256_add_ps(_mm256_add_ps(cross(a, b), cross(b, c)), cross(c, a));
            // FaceRule::facing: a positive finite area draws if ccw does, a
            // negative finite one if cw does; zero and NaN never.
            let mut keep = _mm256_setzero_ps();
            if ccw {
                let m = _mm256_and_ps(
                    _mm256_cmp_ps::<_CMP_GT_OQ>(area, zero),
                    _mm256_cmp_ps::<_CMP_LT_OQ>(area, inf),
                );
                keep = _mm256_or_ps(keep, m);
            }
            if cw {
                let m = _mm256_and_ps(
                    _mm256_cmp_ps::<_CMP_LT_OQ>(area, zero),
                    _mm256_cmp_ps::<_CMP_GT_OQ>(area, ninf),
                );
                keep = _mm256_or_ps(keep, m);
            }
            let mut bits = _mm256_movemask_ps(keep) as u32;
            if bits == 0 {
                continue;
            }
            let lanes = |v: __m256i| {
                let mut a = [0u32; 8];
                // SAFETY: `a` is 32 bytes, written unaligned.
                unsafe { _mm256_storeu_si256(a.as_mut_ptr() as *mut __m256i, v) };
                a
            };
            let (v0, v1, v2) = (lanes(i0), lanes(i1), lanes(i2));
            while bits != 0 {
                let l = bits.trailing_zeros() as usize;
                bits &= bits - 1;
                for i in [v0[l], v1[l], v2[l]] {
                    if let Some(d) = drawn.get_mut(i as usize) {
                        *d = true;
                    }
                }
            }
        }
        whole
    }

    /// Whether every vertex index of triangles `0..count` is below `n` (and
    /// an index list holds them all).
    fn in_range(tris: Triangles<'_>, count: usize, n: usize) -> bool {
        match tris {
            Triangles::List => 3 * count <= n,
            Triangles::Strip | Triangles::Fan | Triangles::Polygon => count + 2 <= n,
            Triangles::Indexed(ix) => {
                // The largest index by a fold that vectorizes (no early exit).
                ix.len() >= 3 * count
                    && (ix[..3 * count].iter().fold(0, |m, &i| m.max(i)) as usize) < n
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::core::types::{Face, FrontFace};

    fn rng(seed: u64) -> impl FnMut() -> f32 {
        let mut s = seed;
        move || {
            s = s
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            (s >> 40) as f32 / (1u64 << 24) as f32
        }
    }

    /// Window positions with repeats (zero areas), huge and non-finite values.
    fn positions(n: usize, seed: u64) -> Vec<Vec4> {
        let mut r = rng(seed);
        (0..n)
            .map(|i| {
                let (x, y) = match i % 23 {
                    5 => (f32::NAN, 1.0),
                    11 => (f32::INFINITY, 2.0),
                    17 => (3e38, -3e38),
                    _ => (r() * 64.0, r() * 64.0),
                };
                Vec4::new(x, y, r(), 1.0)
            })
            .collect()
    }

    #[test]
    fn every_build_marks_the_scalar_vertices() {
        let n = 301;
        let pos = positions(n, 5);
        let mut r = rng(9);
        let ix: Vec<u32> = (0..3 * 150)
            .map(|_| (r() * n as f32) as u32 % n as u32)
            .collect();
        let rules = [
            FaceRule::new(FrontFace::Ccw, Some(Face::Back)),
            FaceRule::new(FrontFace::Cw, Some(Face::Back)),
            FaceRule::new(FrontFace::Ccw, Some(Face::Front)),
            FaceRule::new(FrontFace::Ccw, Some(Face::FrontAndBack)),
            FaceRule::new(FrontFace::Ccw, None),
        ];
        for rule in rules {
            for (tris, most) in [
                (Triangles::List, n / 3),
                (Triangles::Strip, n - 2),
                (Triangles::Fan, n - 2),
                (Triangles::Polygon, n - 2),
                (Triangles::Indexed(&ix), 150),
            ] {
                for count in [0, 1, 7, 8, 9, 17, most] {
                    let (mut want, mut got) = (vec![false; n], vec![false; n]);
                    mark_each(tris, 0..count, &pos, rule, &mut want);
                    mark(tris, count, &pos, rule, &mut got);
                    assert_eq!(want, got, "{tris:?} {count} {rule:?}");
                }
            }
        }
    }

    #[test]
    fn culled_and_degenerate_triangles_mark_nothing() {
        let pos = [
            Vec4::new(0.0, 0.0, 0.0, 1.0),
            Vec4::new(4.0, 0.0, 0.0, 1.0),
            Vec4::new(0.0, 4.0, 0.0, 1.0),
            Vec4::new(4.0, 4.0, 0.0, 1.0),
            Vec4::new(8.0, 8.0, 0.0, 1.0),
        ];
        // 0 1 2 is counter-clockwise, 2 1 3 too; 1 0 2 clockwise; 0 3 4 has no area.
        let ix = [0, 1, 2, 1, 0, 2, 0, 3, 4];
        let back = FaceRule::new(FrontFace::Ccw, Some(Face::Back));
        let mut drawn = [false; 5];
        mark(Triangles::Indexed(&ix), 3, &pos, back, &mut drawn);
        assert_eq!(drawn, [true, true, true, false, false]);
        let front = FaceRule::new(FrontFace::Ccw, Some(Face::Front));
        let mut drawn = [false; 5];
        mark(Triangles::Indexed(&ix), 3, &pos, front, &mut drawn);
        assert_eq!(
            drawn,
            [true, true, true, false, false],
            "1 0 2 is the back face"
        );
        let mut drawn = [false; 5];
        mark(Triangles::Indexed(&ix[6..]), 1, &pos, back, &mut drawn);
        assert_eq!(drawn, [false; 5], "zero area");
    }
}
