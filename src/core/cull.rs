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

/// Marks in `drawn` (1 for a vertex that is used) the three vertices of each
/// of the first `count` triangles of `tris` that `rule` draws, by its (twice
/// signed) area from the window positions `xs`, `ys`, and sets bit `k % 8` of
/// `kept[k / 8]` for each triangle `k` it draws (`kept` holds at least
/// `count.div_ceil(8)` zero bytes). Every vertex index must be below the
/// length of `xs`, `ys` and `drawn`, and every triangle must exist (`Indexed`
/// holding `3 * count` indices); the caller checks both (a triangle that breaks
/// either marks nothing and is not kept).
pub fn mark(
    tris: Triangles<'_>,
    count: usize,
    xs: &[f32],
    ys: &[f32],
    rule: FaceRule,
    drawn: &mut [u8],
    kept: &mut [u8],
) {
    #[cfg(target_arch = "x86_64")]
    if xs.len() < (1 << 30) && std::arch::is_x86_feature_detected!("avx2") {
        // SAFETY: the CPU supports AVX2 (checked on this line), the only
        // requirement of a `#[target_feature(enable = "avx2")]` function.
        let done = unsafe { avx2::mark(tris, count, xs, ys, rule, drawn, kept) };
        mark_each(tris, done..count, xs, ys, rule, drawn, kept);
        return;
    }
    mark_each(tris, 0..count, xs, ys, rule, drawn, kept);
}

/// [`mark`] one triangle at a time, for triangles `ks`.
pub fn mark_each(
    tris: Triangles<'_>,
    ks: std::ops::Range<usize>,
    xs: &[f32],
    ys: &[f32],
    rule: FaceRule,
    drawn: &mut [u8],
    kept: &mut [u8],
) {
    for k in ks {
        if mark_one(tris.at(k), xs, ys, rule, drawn) {
            if let Some(b) = kept.get_mut(k / 8) {
                *b |= 1 << (k % 8);
            }
        }
    }
}

/// Whether bit `k` of [`mark`]'s `kept` is set (triangle `k` is drawn).
#[inline(always)]
pub fn is_kept(kept: &[u8], k: usize) -> bool {
    kept.get(k / 8).is_some_and(|b| b & (1 << (k % 8)) != 0)
}

/// The largest of the indices `ix` (0 for none): one pass, eight at a time
/// with AVX2 where the CPU has it (the baseline build compares unsigned
/// integers four at a time through sign flips).
pub fn max_index(ix: &[u32]) -> u32 {
    #[cfg(target_arch = "x86_64")]
    if std::arch::is_x86_feature_detected!("avx2") {
        // SAFETY: the CPU supports AVX2 (checked on this line), the only
        // requirement of a `#[target_feature(enable = "avx2")]` function.
        return unsafe { avx2::max_index(ix) };
    }
    max_of(ix)
}

/// [`max_index`] as written, by a fold that vectorizes (no early exit).
#[inline(always)]
fn max_of(ix: &[u32]) -> u32 {
    ix.iter().fold(0, |m, &i| m.max(i))
}

/// Marks triangle `v`'s vertices if `rule` draws it, and says whether it does
/// (a triangle with an index out of range marks nothing).
#[inline(always)]
pub fn mark_one(v: [usize; 3], xs: &[f32], ys: &[f32], rule: FaceRule, drawn: &mut [u8]) -> bool {
    let xy = |i: usize| Some([*xs.get(i)?, *ys.get(i)?]);
    let (Some(a), Some(b), Some(c)) = (xy(v[0]), xy(v[1]), xy(v[2])) else {
        return false;
    };
    let kept = rule.facing(area3_xy([a, b, c])).is_some();
    if kept {
        for d in v {
            if let Some(d) = drawn.get_mut(d) {
                *d = 1;
            }
        }
    }
    kept
}

#[cfg(target_arch = "x86_64")]
mod avx2 {
    use super::*;
    use std::arch::x86_64::*;

    /// Byte `i` of `EXPAND[m]` is bit `i` of `m`: eight vertex marks at once.
    static EXPAND: [u64; 256] = {
        let mut t = [0u64; 256];
        let mut m = 0;
        while m < 256 {
            let mut i = 0;
            while i < 8 {
                if m & (1 << i) != 0 {
                    t[m] |= 1 << (8 * i);
                }
                i += 1;
            }
            m += 1;
        }
        t
    };

    /// Decides whole groups of eight triangles; returns how many triangles it did.
    #[target_feature(enable = "avx2")]
    pub(super) fn mark(
        tris: Triangles<'_>,
        count: usize,
        xs: &[f32],
        ys: &[f32],
        rule: FaceRule,
        drawn: &mut [u8],
        kept: &mut [u8],
    ) -> usize {
        let n = xs.len().min(ys.len()).min(drawn.len());
        let whole = count - count % 8;
        // Out of range: all to the checked scalar loop.
        if whole == 0 || !in_range(tris, count, n) || kept.len() < whole / 8 {
            return 0;
        }
        let (xs, ys, drawn) = (&xs[..n], &ys[..n], &mut drawn[..n]);
        let (ccw, cw) = (rule.facing(1.0).is_some(), rule.facing(-1.0).is_some());
        let iota = _mm256_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7);
        let (one, two) = (_mm256_set1_epi32(1), _mm256_set1_epi32(2));
        let odd = _mm256_setr_epi32(0, -1, 0, -1, 0, -1, 0, -1);
        // Eight consecutive floats from `i` on (in range: `in_range`).
        let load = |v: &[f32], i: usize| {
            let v: &[f32; 8] = v[i..i + 8].try_into().expect("eight floats");
            // SAFETY: `v` is eight floats, read unaligned.
            unsafe { _mm256_loadu_ps(v.as_ptr()) }
        };
        let gather = |v: &[f32], i: __m256i| {
            // SAFETY: every lane of `i` is an index below `n` (`in_range`).
            unsafe { _mm256_i32gather_ps::<4>(v.as_ptr(), i) }
        };
        for t in (0..whole).step_by(8) {
            // x and y of the three vertices of triangles t..t + 8.
            let mut idx = [_mm256_setzero_si256(); 3];
            let (a, b, c) = match tris {
                Triangles::Strip => {
                    // Odd triangles take vertices k + 1, k: swap lanes of the
                    // first two loads there.
                    let (x0, x1, x2) = (load(xs, t), load(xs, t + 1), load(xs, t + 2));
                    let (y0, y1, y2) = (load(ys, t), load(ys, t + 1), load(ys, t + 2));
                    let m = _mm256_castsi256_ps(odd);
                    (
                        (_mm256_blendv_ps(x0, x1, m), _mm256_blendv_ps(y0, y1, m)),
                        (_mm256_blendv_ps(x1, x0, m), _mm256_blendv_ps(y1, y0, m)),
                        (x2, y2),
                    )
                }
                Triangles::Fan => (
                    (_mm256_set1_ps(xs[0]), _mm256_set1_ps(ys[0])),
                    (load(xs, t + 1), load(ys, t + 1)),
                    (load(xs, t + 2), load(ys, t + 2)),
                ),
                Triangles::Polygon => (
                    (load(xs, t + 1), load(ys, t + 1)),
                    (load(xs, t + 2), load(ys, t + 2)),
                    (_mm256_set1_ps(xs[0]), _mm256_set1_ps(ys[0])),
                ),
                Triangles::List | Triangles::Indexed(_) => {
                    idx = indices(tris, t, one, two, iota);
                    let [i0, i1, i2] = idx;
                    (
                        (gather(xs, i0), gather(ys, i0)),
                        (gather(xs, i1), gather(ys, i1)),
                        (gather(xs, i2), gather(ys, i2)),
                    )
                }
            };
            let cross = |p: (__m256, __m256), q: (__m256, __m256)| {
                _mm256_sub_ps(_mm256_mul_ps(p.0, q.1), _mm256_mul_ps(q.0, p.1))
            };
            let area = _mm256_add_ps(_mm256_add_ps(cross(a, b), cross(b, c)), cross(c, a));
            let bits = facing(area, ccw, cw);
            if bits == 0 {
                continue;
            }
            kept[t / 8] = bits as u8;
            match tris {
                Triangles::Strip => {
                    // Vertex t + j is used by triangles t + j - 2 ..= t + j.
                    let v = bits | bits << 1 | bits << 2;
                    let w = &mut drawn[t..t + 8];
                    let old = u64::from_le_bytes(w.try_into().expect("eight marks"));
                    w.copy_from_slice(&(old | EXPAND[(v & 0xff) as usize]).to_le_bytes());
                    for (j, d) in drawn[t + 8..t + 10].iter_mut().enumerate() {
                        *d |= ((v >> (8 + j)) & 1) as u8;
                    }
                }
                Triangles::Fan | Triangles::Polygon => {
                    // Vertex t + 1 + j is used by triangles t + j - 1 and t + j.
                    let v = bits | bits << 1;
                    let w = &mut drawn[t + 1..t + 9];
                    let old = u64::from_le_bytes(w.try_into().expect("eight marks"));
                    w.copy_from_slice(&(old | EXPAND[(v & 0xff) as usize]).to_le_bytes());
                    drawn[t + 9] |= ((v >> 8) & 1) as u8;
                    drawn[0] = 1;
                }
                Triangles::List | Triangles::Indexed(_) => {
                    let [i0, i1, i2] = [lanes(idx[0]), lanes(idx[1]), lanes(idx[2])];
                    let mut bits = bits;
                    while bits != 0 {
                        let l = bits.trailing_zeros() as usize;
                        bits &= bits - 1;
                        for i in [i0[l], i1[l], i2[l]] {
                            drawn[i as usize] = 1;
                        }
                    }
                }
            }
        }
        whole
    }

    /// The vertex indices of triangles `t..t + 8` of a list or an index list.
    #[target_feature(enable = "avx2")]
    #[inline]
    fn indices(
        tris: Triangles<'_>,
        t: usize,
        one: __m256i,
        two: __m256i,
        iota: __m256i,
    ) -> [__m256i; 3] {
        let k = _mm256_add_epi32(_mm256_set1_epi32(t as i32), iota);
        let k3 = _mm256_add_epi32(_mm256_add_epi32(k, k), k);
        let (k31, k32) = (_mm256_add_epi32(k3, one), _mm256_add_epi32(k3, two));
        match tris {
            Triangles::Indexed(ix) => {
                let p = ix.as_ptr() as *const i32;
                // SAFETY: triangles t..t + 8 exist, so indices 3k..3k + 2 of
                // every lane are within `ix` (`in_range`).
                unsafe {
                    [
                        _mm256_i32gather_epi32::<4>(p, k3),
                        _mm256_i32gather_epi32::<4>(p, k31),
                        _mm256_i32gather_epi32::<4>(p, k32),
                    ]
                }
            }
            _ => [k3, k31, k32],
        }
    }

    /// [`super::max_index`] compiled for AVX2.
    #[target_feature(enable = "avx2")]
    pub(super) fn max_index(ix: &[u32]) -> u32 {
        max_of(ix)
    }

    /// The lanes of `v`.
    #[target_feature(enable = "avx2")]
    #[inline]
    fn lanes(v: __m256i) -> [u32; 8] {
        let mut a = [0u32; 8];
        // SAFETY: `a` is 32 bytes, written unaligned.
        unsafe { _mm256_storeu_si256(a.as_mut_ptr() as *mut __m256i, v) };
        a
    }

    /// `FaceRule::facing` of eight areas as a bit mask of the kept ones: a
    /// positive finite area is kept if `ccw` is, a negative finite one if
    /// `cw` is; zero and NaN never.
    #[target_feature(enable = "avx2")]
    #[inline]
    fn facing(area: __m256, ccw: bool, cw: bool) -> u32 {
        let zero = _mm256_setzero_ps();
        let mut keep = zero;
        if ccw {
            let m = _mm256_and_ps(
                _mm256_cmp_ps::<_CMP_GT_OQ>(area, zero),
                _mm256_cmp_ps::<_CMP_LT_OQ>(area, _mm256_set1_ps(f32::INFINITY)),
            );
            keep = _mm256_or_ps(keep, m);
        }
        if cw {
            let m = _mm256_and_ps(
                _mm256_cmp_ps::<_CMP_LT_OQ>(area, zero),
                _mm256_cmp_ps::<_CMP_GT_OQ>(area, _mm256_set1_ps(f32::NEG_INFINITY)),
            );
            keep = _mm256_or_ps(keep, m);
        }
        _mm256_movemask_ps(keep) as u32
    }

    /// Whether every vertex index of triangles `0..count` is below `n` (and an
    /// index list holds them all), with room for the last group's loads.
    fn in_range(tris: Triangles<'_>, count: usize, n: usize) -> bool {
        match tris {
            Triangles::List => 3 * count <= n,
            // The loads of the last group reach vertex count + 1 + 8.
            Triangles::Strip | Triangles::Fan | Triangles::Polygon => count + 2 <= n,
            Triangles::Indexed(ix) => {
                // SAFETY: called only from `mark` above, which runs after the
                // CPU's AVX2 support is checked.
                ix.len() >= 3 * count && (unsafe { max_index(&ix[..3 * count]) } as usize) < n
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::core::types::{Face, FrontFace};
    use crate::raster::test_rng::Rng;

    /// Uniform floats in [0, 1) from `seed`.
    fn rng(seed: u64) -> impl FnMut() -> f32 {
        let mut r = Rng(seed | 1);
        move || r.range(0.0, 1.0)
    }

    /// Window positions with repeats (zero areas), huge and non-finite values.
    fn positions(n: usize, seed: u64) -> (Vec<f32>, Vec<f32>) {
        let mut r = rng(seed);
        (0..n)
            .map(|i| match i % 23 {
                5 => (f32::NAN, 1.0),
                11 => (f32::INFINITY, 2.0),
                17 => (3e38, -3e38),
                19 => (8.0, 8.0),
                _ => (r() * 64.0, r() * 64.0),
            })
            .unzip()
    }

    /// The largest index, unsigned (values past `i32::MAX` too), at every
    /// length around the eight lanes, is the plain fold's.
    #[test]
    fn max_index_is_the_largest_index() {
        let mut r = Rng(0x9e37_79b9_7f4a_7c15);
        assert_eq!(max_index(&[]), 0);
        for n in 0..70 {
            for spread in [10u32, 1 << 20, u32::MAX] {
                let ix: Vec<u32> = (0..n).map(|_| (r.next() as u32) % spread).collect();
                assert_eq!(
                    max_index(&ix),
                    ix.iter().copied().max().unwrap_or(0),
                    "{ix:?}"
                );
            }
        }
        assert_eq!(max_index(&[3, u32::MAX, 7, 1 << 31]), u32::MAX);
    }

    #[test]
    fn every_build_marks_the_scalar_vertices() {
        let n = 301;
        let (xs, ys) = positions(n, 5);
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
                for count in [0, 1, 7, 8, 9, 16, 17, most - 1, most] {
                    let (mut want, mut got) = (vec![0u8; n], vec![0u8; n]);
                    let (mut want_k, mut got_k) = (vec![0u8; n / 8 + 1], vec![0u8; n / 8 + 1]);
                    mark_each(tris, 0..count, &xs, &ys, rule, &mut want, &mut want_k);
                    mark(tris, count, &xs, &ys, rule, &mut got, &mut got_k);
                    assert_eq!(want, got, "{tris:?} {count} {rule:?}");
                    assert_eq!(want_k, got_k, "{tris:?} {count} {rule:?}: kept");
                    // Kept is exactly: a triangle the rule draws.
                    for k in 0..count {
                        let v = tris.at(k);
                        let area = area3_xy(v.map(|i| [xs[i], ys[i]]));
                        assert_eq!(is_kept(&got_k, k), rule.facing(area).is_some());
                    }
                    // Strips and fans exactly fill their vertices: no room past them.
                    let m = match tris {
                        Triangles::List => 3 * count,
                        Triangles::Indexed(_) => n,
                        _ => count + 2,
                    };
                    let mut tight = vec![0u8; m];
                    let mut tight_k = vec![0u8; count.div_ceil(8)];
                    mark(
                        tris,
                        count,
                        &xs[..m],
                        &ys[..m],
                        rule,
                        &mut tight,
                        &mut tight_k,
                    );
                    assert_eq!(want_k[..count.div_ceil(8)], tight_k[..], "{tris:?} {count}");
                    assert_eq!(want[..m], tight[..], "{tris:?} {count}, tight");
                }
            }
        }
    }

    #[test]
    fn culled_and_degenerate_triangles_mark_nothing() {
        let xs = [0.0, 4.0, 0.0, 4.0, 8.0];
        let ys = [0.0, 0.0, 4.0, 4.0, 8.0];
        // The marks of `count` triangles of index list `ix` under `rule`.
        let marks = |ix: &[u32], count: usize, rule: FaceRule| {
            let (mut drawn, mut kept) = ([0; 5], [0; 2]);
            mark(
                Triangles::Indexed(ix),
                count,
                &xs,
                &ys,
                rule,
                &mut drawn,
                &mut kept,
            );
            (drawn, kept)
        };
        // 0 1 2 is counter-clockwise; 1 0 2 clockwise; 0 3 4 has no area.
        let ix = [0, 1, 2, 1, 0, 2, 0, 3, 4];
        let back = FaceRule::new(FrontFace::Ccw, Some(Face::Back));
        assert_eq!(marks(&ix, 3, back), ([1, 1, 1, 0, 0], [0b001, 0]));
        let front = FaceRule::new(FrontFace::Ccw, Some(Face::Front));
        assert_eq!(
            marks(&ix, 3, front),
            ([1, 1, 1, 0, 0], [0b010, 0]),
            "1 0 2 is the back face"
        );
        assert_eq!(marks(&ix[6..], 1, back), ([0; 5], [0; 2]), "zero area");
        // An index out of range marks nothing, in every build.
        assert_eq!(marks(&[0, 1, 9].repeat(9), 9, back), ([0; 5], [0; 2]));
    }
}
