//! The batch transforms against glam's scalar matrix products, bit for bit:
//! odd batch lengths (the pair loop's tail), non-finite and extreme inputs,
//! every normal mode, and the normal matrix cache across matrix changes.

use super::*;
use crate::core::lighting::test_rng::Rng;

fn matrix(rng: &mut Rng) -> Mat4 {
    let mut m = Mat4::from_cols_array(&std::array::from_fn(|_| rng.range(-3.0, 3.0)));
    if rng.chance(0.5) {
        // An affine matrix, as glTranslate/glRotate/glScale build.
        m = Mat4::from_cols(
            m.x_axis.with_w(0.0),
            m.y_axis.with_w(0.0),
            m.z_axis.with_w(0.0),
            m.w_axis.with_w(1.0),
        );
    }
    m
}

fn point(rng: &mut Rng) -> Vec4 {
    match (rng.unit() * 16.0) as u32 {
        0 => Vec4::new(f32::NAN, 1.0, 2.0, 1.0),
        1 => Vec4::new(f32::INFINITY, -1.0, 0.0, 1.0),
        2 => Vec4::new(1e30, -1e30, 3e38, 1.0),
        3 => Vec4::new(1e-40, -0.0, 0.0, 0.0),
        4 => rng.vec3(10.0).extend(rng.range(-2.0, 2.0)),
        _ => rng.vec3(10.0).extend(1.0),
    }
}

fn bits4(v: Vec4) -> [u32; 4] {
    v.to_array().map(f32::to_bits)
}

fn bits3(v: Vec3) -> [u32; 3] {
    v.to_array().map(f32::to_bits)
}

#[test]
fn positions_equal_glam_products_bit_for_bit() {
    let mut rng = Rng(0x9E37_79B9_7F4A_7C15);
    let (mut eye, mut clip) = (Vec::new(), Vec::new());
    for round in 0..200 {
        let (mv, proj) = (matrix(&mut rng), matrix(&mut rng));
        let mvp = proj * mv;
        let n = round % 19;
        let src: Vec<Vec4> = (0..n).map(|_| point(&mut rng)).collect();
        positions(&mv, &mvp, &src, &mut eye, &mut clip);
        assert_eq!((eye.len(), clip.len()), (n, n));
        // The portable build too (the run-time choice takes AVX2 where it can).
        let (mut eye1, mut clip1) = (vec![Vec4::ZERO; n], vec![Vec4::ZERO; n]);
        positions_each(&mv, &mvp, &src, &mut eye1, &mut clip1);
        for (got, each) in [(&eye, &eye1), (&clip, &clip1)] {
            for i in 0..n {
                let (a, b) = (got[i], each[i]);
                assert!(
                    bits4(a) == bits4(b) || (a.is_nan() && b.is_nan()),
                    "round {round} vertex {i}: builds differ"
                );
            }
        }
        for i in 0..n {
            // The scalar definition: ((m0 x + m1 y) + m2 z) + m3 w per component.
            let want = |m: &Mat4| {
                let p = src[i];
                Vec4::from_array(std::array::from_fn(|r| {
                    let row = m.row(r);
                    row.x * p.x + row.y * p.y + row.z * p.z + row.w * p.w
                }))
            };
            let same = |a: Vec4, b: Vec4| {
                bits4(a) == bits4(b)
                    || (a.is_nan() && b.is_nan() && a.is_nan_mask() == b.is_nan_mask())
            };
            assert!(
                same(eye[i], want(&mv)),
                "round {round} vertex {i}: eye {:?} vs {:?}",
                eye[i],
                want(&mv)
            );
            assert!(
                same(clip[i], want(&mvp)),
                "round {round} vertex {i}: clip {:?} vs {:?}",
                clip[i],
                want(&mvp)
            );
        }
    }
}

#[test]
fn normals_equal_the_scalar_formulas_in_every_mode() {
    let mut rng = Rng(0x1234_5678_9ABC_DEF1);
    let mut out = Vec::new();
    for round in 0..200 {
        let mv = matrix(&mut rng);
        let nm = NormalMatrix::of(&mv);
        let inv = inverse_or_identity(&mv);
        let m = Mat3::from_mat4(inv).transpose();
        let n = round % 13;
        let src: Vec<Vec3> = (0..n)
            .map(|k| match k % 7 {
                0 => Vec3::ZERO,
                1 => Vec3::new(f32::NAN, 0.0, 1.0),
                _ => rng.vec3(2.0),
            })
            .collect();
        for mode in [NormalMode::AsIs, NormalMode::Rescale, NormalMode::Normalize] {
            normals(&nm, mode, &src, &mut out);
            assert_eq!(out.len(), n);
            for i in 0..n {
                let s = src[i];
                let t = Vec3::new(
                    m.x_axis.x * s.x + m.y_axis.x * s.y + m.z_axis.x * s.z,
                    m.x_axis.y * s.x + m.y_axis.y * s.y + m.z_axis.y * s.z,
                    m.x_axis.z * s.x + m.y_axis.z * s.y + m.z_axis.z * s.z,
                );
                let want = match mode {
                    NormalMode::AsIs => t,
                    NormalMode::Rescale => {
                        let len = inv.row(2).truncate().length();
                        t * if len > 0.0 && len.is_finite() {
                            1.0 / len
                        } else {
                            1.0
                        }
                    }
                    NormalMode::Normalize => normalize_or_zero(t),
                };
                let ok = bits3(out[i]) == bits3(want) || (out[i].is_nan() && want.is_nan());
                assert!(
                    ok,
                    "round {round} {mode:?} normal {i}: {:?} vs {:?}",
                    out[i], want
                );
            }
        }
    }
}

#[test]
fn the_normal_matrix_cache_follows_the_modelview() {
    let cache = NormalMatrixCache::default();
    let a = Mat4::from_scale(Vec3::new(2.0, 4.0, 8.0));
    let b = Mat4::from_rotation_z(0.5);
    assert_eq!(cache.get(&a), NormalMatrix::of(&a));
    assert_eq!(cache.get(&a).m.x_axis.x, 0.5);
    assert_eq!(cache.get(&b), NormalMatrix::of(&b));
    assert_eq!(cache.get(&a).m.z_axis.z, 0.125);
    // -0.0 and 0.0 compare equal but are different matrices: the cache
    // answers each with its own normal matrix, bit for bit.
    let mut z = Mat4::IDENTITY;
    z.w_axis.x = 0.0;
    let mut nz = Mat4::IDENTITY;
    nz.w_axis.x = -0.0;
    nz.x_axis.y = -0.0;
    let m_bits = |n: NormalMatrix| (n.m.to_cols_array().map(f32::to_bits), n.rescale.to_bits());
    for m in [z, nz, nz, z, a, z] {
        assert_eq!(m_bits(cache.get(&m)), m_bits(NormalMatrix::of(&m)));
    }
}
