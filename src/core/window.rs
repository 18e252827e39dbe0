//! Clip codes and window coordinates of a batch's vertices: which clip planes
//! each vertex lies outside of (section 2.12) and, for a vertex inside them
//! all, the perspective division and viewport transformation (section 2.11.1).
//! Queued triangles are drawn from these positions, and culling before lighting
//! decides facing from them.
//!
//! With AVX2 (detected at run time) eight vertices go through at a time when
//! no user clip plane is enabled. Every lane operation is the scalar one (the
//! same IEEE operations in the same order, no fused multiply-add), so both
//! builds give the same bits; the tests check it.

use super::clip::{ClipPlanes, ClipVertex, MAX_CLIP_PLANES};
use glam::{Vec3, Vec4};

/// The viewport transform (section 2.11.1) as scale and offset.
#[derive(Clone, Copy, Debug)]
pub struct WindowMap {
    pub scale: Vec3,
    pub offset: Vec3,
}

impl WindowMap {
    /// Window position and 1/w of clip coordinates `c`.
    #[inline]
    pub fn map(&self, c: Vec4) -> (Vec3, f32) {
        let inv_w = 1.0 / c.w;
        (c.truncate() * inv_w * self.scale + self.offset, inv_w)
    }
}

/// The outcode of `v` against `planes`, all bits for a vertex that is not finite.
#[inline]
pub fn outcode<const N: usize>(planes: &ClipPlanes, v: &ClipVertex<N>) -> u16 {
    if v.clip.is_finite() {
        planes.outcode(v)
    } else {
        u16::MAX
    }
}

/// The outcode against `planes` of every vertex of `clip` (with user plane
/// distances `dist`, empty when no user plane is enabled) into `codes` and,
/// for a vertex inside them all, its window position and 1/w (`x, y, z, 1/w`)
/// into `pos` (zero for the others).
pub fn positions(
    map: &WindowMap,
    planes: &ClipPlanes,
    clip: &[Vec4],
    dist: &[[f32; MAX_CLIP_PLANES]],
    codes: &mut Vec<u16>,
    pos: &mut Vec<Vec4>,
    xy: Option<Xy<'_>>,
) {
    #[cfg(target_arch = "x86_64")]
    if planes.user_mask == 0 && std::arch::is_x86_feature_detected!("avx2") {
        // Every element is overwritten: arrays already of the batch's length
        // (batches repeat their lengths) are not filled first.
        codes.resize(clip.len(), 0);
        pos.resize(clip.len(), Vec4::ZERO);
        let xy = xy.map(|xy| {
            xy.xs.resize(clip.len(), 0.0);
            xy.ys.resize(clip.len(), 0.0);
            (&mut xy.xs[..], &mut xy.ys[..])
        });
        // SAFETY: the CPU supports AVX2 (checked on this line), the only
        // requirement of a `#[target_feature(enable = "avx2")]` function.
        unsafe { avx2::positions(map, planes, clip, codes, pos, xy) };
        return;
    }
    positions_each(map, planes, clip, dist, codes, pos);
    if let Some(xy) = xy {
        xy.xs.clear();
        xy.ys.clear();
        xy.xs.extend(pos.iter().map(|p| p.x));
        xy.ys.extend(pos.iter().map(|p| p.y));
    }
}

/// Where [`positions`] also writes every vertex's window x and y (its
/// position's, in arrays of their own: the facing decided before lighting,
/// `core::cull`, reads them eight at a time).
pub struct Xy<'a> {
    pub xs: &'a mut Vec<f32>,
    pub ys: &'a mut Vec<f32>,
}

/// [`positions`] one vertex at a time.
pub fn positions_each(
    map: &WindowMap,
    planes: &ClipPlanes,
    clip: &[Vec4],
    dist: &[[f32; MAX_CLIP_PLANES]],
    codes: &mut Vec<u16>,
    pos: &mut Vec<Vec4>,
) {
    codes.clear();
    pos.clear();
    for (i, &clip) in clip.iter().enumerate() {
        let v = ClipVertex::<0> {
            clip,
            attrs: [],
            dist: dist.get(i).copied().unwrap_or([0.0; MAX_CLIP_PLANES]),
        };
        let code = outcode(planes, &v);
        codes.push(code);
        pos.push(if code == 0 {
            let (p, inv_w) = map.map(clip);
            p.extend(inv_w)
        } else {
            Vec4::ZERO
        });
    }
}

#[cfg(target_arch = "x86_64")]
mod avx2 {
    use super::*;
    use std::arch::x86_64::*;

    /// Eight vertices at a time (the rest one at a time); no user plane is
    /// enabled. `codes` and `pos` have `clip`'s length.
    #[target_feature(enable = "avx2")]
    pub(super) fn positions(
        map: &WindowMap,
        planes: &ClipPlanes,
        clip: &[Vec4],
        codes: &mut [u16],
        pos: &mut [Vec4],
        mut xy: Option<(&mut [f32], &mut [f32])>,
    ) {
        let n = clip.len().min(codes.len()).min(pos.len());
        let n = xy
            .as_ref()
            .map_or(n, |(xs, ys)| n.min(xs.len()).min(ys.len()));
        let whole = n - n % 8;
        let splat = _mm256_set1_ps;
        let (gx, gy) = (splat(planes.guard_x), splat(planes.guard_y));
        let (sx, sy, sz) = (splat(map.scale.x), splat(map.scale.y), splat(map.scale.z));
        let (ox, oy, oz) = (
            splat(map.offset.x),
            splat(map.offset.y),
            splat(map.offset.z),
        );
        let (zero, one) = (_mm256_setzero_ps(), splat(1.0));
        let inf = splat(f32::INFINITY);
        let sign = splat(-0.0);
        for k in (0..whole).step_by(8) {
            let c: &[Vec4; 8] = clip[k..k + 8].try_into().expect("eight vertices");
            let [x, y, z, w] = transpose_in(c);
            // Volume planes as `ClipPlanes::outcode` computes them: w + z,
            // w + (-z), gx * w + x, gx * w + (-x), gy * w + y, gy * w + (-y);
            // a lane not >= 0 (negative or NaN) is outside.
            let (gxw, gyw) = (_mm256_mul_ps(gx, w), _mm256_mul_ps(gy, w));
            let neg = |v: __m256| _mm256_xor_ps(v, sign);
            let ge = |v: __m256| _mm256_cmp_ps::<_CMP_GE_OQ>(v, zero);
            let mut code = _mm256_setzero_si256();
            for (bit, d) in [
                _mm256_add_ps(w, z),
                _mm256_add_ps(w, neg(z)),
                _mm256_add_ps(gxw, x),
                _mm256_add_ps(gxw, neg(x)),
                _mm256_add_ps(gyw, y),
                _mm256_add_ps(gyw, neg(y)),
            ]
            .into_iter()
            .enumerate()
            {
                let out =
                    _mm256_andnot_si256(_mm256_castps_si256(ge(d)), _mm256_set1_epi32(1 << bit));
                code = _mm256_or_si256(code, out);
            }
            // A vertex with a coordinate that is not finite: all bits.
            let finite = |v: __m256| _mm256_cmp_ps::<_CMP_LT_OQ>(_mm256_andnot_ps(sign, v), inf);
            let all = _mm256_and_ps(
                _mm256_and_ps(finite(x), finite(y)),
                _mm256_and_ps(finite(z), finite(w)),
            );
            let code = _mm256_blendv_epi8(
                _mm256_set1_epi32(u16::MAX as i32),
                code,
                _mm256_castps_si256(all),
            );
            let inside = _mm256_cmpeq_epi32(code, _mm256_setzero_si256());
            // `map`: 1 / w, then (c * (1/w)) * scale + offset per coordinate.
            let inv_w = _mm256_div_ps(one, w);
            let px = _mm256_add_ps(_mm256_mul_ps(_mm256_mul_ps(x, inv_w), sx), ox);
            let py = _mm256_add_ps(_mm256_mul_ps(_mm256_mul_ps(y, inv_w), sy), oy);
            let pz = _mm256_add_ps(_mm256_mul_ps(_mm256_mul_ps(z, inv_w), sz), oz);
            let keep = |v: __m256| _mm256_and_ps(v, _mm256_castsi256_ps(inside));
            let (px, py) = (keep(px), keep(py));
            if let Some((xs, ys)) = &mut xy {
                let xs: &mut [f32; 8] = (&mut xs[k..k + 8]).try_into().expect("eight");
                let ys: &mut [f32; 8] = (&mut ys[k..k + 8]).try_into().expect("eight");
                // SAFETY: `xs` and `ys` are eight floats each, written unaligned.
                unsafe {
                    _mm256_storeu_ps(xs.as_mut_ptr(), px);
                    _mm256_storeu_ps(ys.as_mut_ptr(), py);
                }
            }
            let out: &mut [Vec4; 8] = (&mut pos[k..k + 8]).try_into().expect("eight vertices");
            transpose_out([px, py, keep(pz), keep(inv_w)], out);
            let mut lanes = [0i32; 8];
            // SAFETY: `lanes` is 32 bytes, written unaligned.
            unsafe { _mm256_storeu_si256(lanes.as_mut_ptr() as *mut __m256i, code) };
            for (d, s) in codes[k..k + 8].iter_mut().zip(lanes) {
                *d = s as u16;
            }
        }
        for k in whole..n {
            let v = ClipVertex::<0> {
                clip: clip[k],
                attrs: [],
                dist: [0.0; MAX_CLIP_PLANES],
            };
            let code = outcode(planes, &v);
            codes[k] = code;
            pos[k] = if code == 0 {
                let (p, inv_w) = map.map(clip[k]);
                p.extend(inv_w)
            } else {
                Vec4::ZERO
            };
            if let Some((xs, ys)) = &mut xy {
                xs[k] = pos[k].x;
                ys[k] = pos[k].y;
            }
        }
    }

    /// Eight 4-vectors as four registers of their x, y, z and w.
    #[target_feature(enable = "avx2")]
    fn transpose_in(v: &[Vec4; 8]) -> [__m256; 4] {
        let row = |a: usize| _mm256_set_m128(v[a + 4].into(), v[a].into());
        let (r0, r1, r2, r3) = (row(0), row(1), row(2), row(3));
        let t0 = _mm256_unpacklo_ps(r0, r1); // x0 x1 y0 y1
        let t1 = _mm256_unpackhi_ps(r0, r1); // z0 z1 w0 w1
        let t2 = _mm256_unpacklo_ps(r2, r3);
        let t3 = _mm256_unpackhi_ps(r2, r3);
        let lo = |a: __m256, b: __m256| {
            _mm256_castpd_ps(_mm256_unpacklo_pd(_mm256_castps_pd(a), _mm256_castps_pd(b)))
        };
        let hi = |a: __m256, b: __m256| {
            _mm256_castpd_ps(_mm256_unpackhi_pd(_mm256_castps_pd(a), _mm256_castps_pd(b)))
        };
        [lo(t0, t2), hi(t0, t2), lo(t1, t3), hi(t1, t3)]
    }

    /// [`transpose_in`] backwards: four registers of x, y, z and w as eight 4-vectors.
    #[target_feature(enable = "avx2")]
    fn transpose_out(c: [__m256; 4], out: &mut [Vec4; 8]) {
        let t0 = _mm256_unpacklo_ps(c[0], c[1]); // x0 y0 x1 y1
        let t1 = _mm256_unpackhi_ps(c[0], c[1]); // x2 y2 x3 y3
        let t2 = _mm256_unpacklo_ps(c[2], c[3]); // z0 w0 z1 w1
        let t3 = _mm256_unpackhi_ps(c[2], c[3]);
        let lo = |a: __m256, b: __m256| {
            _mm256_castpd_ps(_mm256_unpacklo_pd(_mm256_castps_pd(a), _mm256_castps_pd(b)))
        };
        let hi = |a: __m256, b: __m256| {
            _mm256_castpd_ps(_mm256_unpackhi_pd(_mm256_castps_pd(a), _mm256_castps_pd(b)))
        };
        let (v0, v1, v2, v3) = (lo(t0, t2), hi(t0, t2), lo(t1, t3), hi(t1, t3));
        for (k, v) in [v0, v1, v2, v3].into_iter().enumerate() {
            out[k] = Vec4::from(_mm256_castps256_ps128(v));
            out[k + 4] = Vec4::from(_mm256_extractf128_ps::<1>(v));
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::raster::test_rng::Rng;

    /// Uniform floats in [0, 1) from `seed`.
    fn rng(seed: u64) -> impl FnMut() -> f32 {
        let mut r = Rng(seed | 1);
        move || r.range(0.0, 1.0)
    }

    /// Clip coordinates inside, outside, on the planes, huge, zero-w and not finite.
    fn vertices(n: usize, seed: u64) -> Vec<Vec4> {
        let mut r = rng(seed);
        let specials = [
            0.0,
            -0.0,
            1.0,
            -1.0,
            f32::NAN,
            f32::INFINITY,
            f32::NEG_INFINITY,
            1e30,
            -1e30,
            f32::MIN_POSITIVE,
        ];
        (0..n)
            .map(|i| {
                let mut c = [0.0f32; 4];
                for x in c.iter_mut() {
                    *x = match (r() * 10.0) as u32 {
                        0 => specials[(r() * specials.len() as f32) as usize % specials.len()],
                        1..=2 => (r() - 0.5) * 1e5,
                        _ => (r() - 0.5) * 4.0,
                    };
                }
                if i % 3 == 0 {
                    // w positive and larger than the rest: mostly inside.
                    c[3] = 2.0 + r();
                }
                Vec4::from(c)
            })
            .collect()
    }

    #[test]
    fn every_build_gives_the_scalar_codes_and_positions() {
        let map = WindowMap {
            scale: Vec3::new(256.0, 128.5, 0.5),
            offset: Vec3::new(256.0, 130.0, 0.5),
        };
        for guard in [1.0, 32.0] {
            let planes = ClipPlanes {
                guard_x: guard,
                guard_y: guard * 1.5,
                user_mask: 0,
            };
            for n in [0, 1, 7, 8, 9, 100, 1003] {
                let clip = vertices(n, n as u64 + 17);
                let (mut c0, mut p0) = (vec![], vec![]);
                positions_each(&map, &planes, &clip, &[], &mut c0, &mut p0);
                let bits = |p: &[Vec4]| -> Vec<[u32; 4]> {
                    p.iter().map(|v| v.to_array().map(f32::to_bits)).collect()
                };
                // Into arrays that hold another batch's values (longer and
                // shorter): every element is overwritten.
                for stale in [n / 2, n + 5] {
                    let (mut c1, mut p1) = (vec![7u16; stale], vec![Vec4::splat(3.0); stale]);
                    let (mut xs, mut ys) = (vec![9.0f32; stale], vec![9.0f32; stale]);
                    let xy = Some(Xy {
                        xs: &mut xs,
                        ys: &mut ys,
                    });
                    positions(&map, &planes, &clip, &[], &mut c1, &mut p1, xy);
                    assert_eq!(c0, c1, "codes, n {n}");
                    assert_eq!(bits(&p0), bits(&p1), "positions, n {n}");
                    let x: Vec<u32> = p0.iter().map(|p| p.x.to_bits()).collect();
                    let y: Vec<u32> = p0.iter().map(|p| p.y.to_bits()).collect();
                    assert_eq!(
                        xs.iter().map(|v| v.to_bits()).collect::<Vec<_>>(),
                        x,
                        "xs, n {n}"
                    );
                    assert_eq!(
                        ys.iter().map(|v| v.to_bits()).collect::<Vec<_>>(),
                        y,
                        "ys, n {n}"
                    );
                    let (mut c2, mut p2) = (vec![1u16; stale], vec![Vec4::ONE; stale]);
                    positions(&map, &planes, &clip, &[], &mut c2, &mut p2, None);
                    assert_eq!((c2, bits(&p2)), (c1, bits(&p1)), "without xy, n {n}");
                }
                if n == 1003 {
                    // The set covers inside, outside and not-finite vertices.
                    assert!(c0.contains(&0) && c0.contains(&u16::MAX));
                    assert!(c0.iter().any(|&c| c != 0 && c != u16::MAX));
                }
            }
        }
    }

    #[test]
    fn positions_are_the_viewport_map_of_inside_vertices() {
        let map = WindowMap {
            scale: Vec3::new(50.0, 25.0, 0.5),
            offset: Vec3::new(50.0, 25.0, 0.5),
        };
        let planes = ClipPlanes {
            guard_x: 1.0,
            guard_y: 1.0,
            user_mask: 0,
        };
        let clip = vec![
            Vec4::new(0.5, -0.5, 0.0, 1.0),
            Vec4::new(3.0, 0.0, 0.0, 1.0),
            Vec4::new(0.0, 0.0, 0.0, f32::NAN),
        ];
        let (mut codes, mut pos) = (vec![], vec![]);
        positions(&map, &planes, &clip, &[], &mut codes, &mut pos, None);
        assert_eq!(codes[0], 0);
        assert_eq!(pos[0], Vec4::new(75.0, 12.5, 0.5, 1.0));
        assert_eq!(codes[1], 1 << 3, "outside x <= w only");
        assert_eq!(pos[1], Vec4::ZERO);
        assert_eq!(codes[2], u16::MAX);
    }
}
