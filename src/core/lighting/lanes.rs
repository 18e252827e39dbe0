//! Eight `f32` lanes for the block lighting kernel: every operation is the
//! scalar IEEE operation applied lane by lane (add, multiply, divide, square
//! root, `f32::max`/`f32::min`), written as fixed-length loops over arrays that
//! the compiler turns into SIMD instructions (two SSE or one AVX register).
//! Lane results are therefore bit-identical to the scalar code they mirror;
//! conditionals become masks and [`F8::select`] instead of branches.

// Indexed loops over the lanes are the shape the vectorizer is known to handle.
#![allow(clippy::needless_range_loop)]

use std::ops::{Add, AddAssign, BitAnd, Div, Mul, Neg, Sub};

/// Lanes per block.
pub const LANES: usize = 8;

/// Eight `f32` lanes.
#[derive(Clone, Copy, Debug, PartialEq)]
#[repr(C, align(32))]
pub struct F8(pub [f32; LANES]);

/// Eight lane masks: all bits set where a comparison held.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[repr(C, align(32))]
pub struct M8(pub [u32; LANES]);

impl F8 {
    pub const ZERO: F8 = F8([0.0; LANES]);
    pub const ONE: F8 = F8([1.0; LANES]);

    #[inline(always)]
    pub fn splat(x: f32) -> F8 {
        F8([x; LANES])
    }

    /// `f` on every lane (for scalar library calls such as `powf`).
    #[inline(always)]
    pub fn map(self, f: impl Fn(f32) -> f32) -> F8 {
        let mut r = [0.0; LANES];
        for (d, s) in r.iter_mut().zip(self.0) {
            *d = f(s);
        }
        F8(r)
    }

    #[inline(always)]
    fn zip(self, o: F8, f: impl Fn(f32, f32) -> f32) -> F8 {
        let mut r = [0.0; LANES];
        for i in 0..LANES {
            r[i] = f(self.0[i], o.0[i]);
        }
        F8(r)
    }

    #[inline(always)]
    fn test(self, o: F8, f: impl Fn(f32, f32) -> bool) -> M8 {
        let mut r = [0u32; LANES];
        for i in 0..LANES {
            r[i] = (f(self.0[i], o.0[i]) as u32).wrapping_neg();
        }
        M8(r)
    }

    #[inline(always)]
    pub fn sqrt(self) -> F8 {
        self.map(f32::sqrt)
    }

    /// `f32::max` lane by lane (a NaN lane takes the other operand).
    #[inline(always)]
    pub fn max(self, o: F8) -> F8 {
        self.zip(o, f32::max)
    }

    /// `f32::min` lane by lane.
    #[inline(always)]
    pub fn min(self, o: F8) -> F8 {
        self.zip(o, f32::min)
    }

    #[inline(always)]
    pub fn gt(self, o: F8) -> M8 {
        self.test(o, |a, b| a > b)
    }

    /// `a != b` lane by lane (true where either is NaN).
    #[inline(always)]
    pub fn ne(self, o: F8) -> M8 {
        self.test(o, |a, b| a != b)
    }

    #[inline(always)]
    pub fn is_nan(self) -> M8 {
        self.test(self, |a, b| a != b)
    }

    /// [`crate::core::lighting::cut`] lane by lane.
    #[inline(always)]
    pub fn cut(self, cutoff: f32) -> F8 {
        self.map(|x| crate::core::lighting::cut(x, cutoff))
    }

    /// `x > 0 && x.is_finite()` lane by lane, as one integer comparison: the
    /// positive finite non-zero values are exactly the bit patterns
    /// `1..=0x7F7F_FFFF` (written so because the compiler scalarizes the
    /// two-comparison form into a floating-point class test).
    #[inline(always)]
    pub fn positive_finite(self) -> M8 {
        let mut r = [0u32; LANES];
        for i in 0..LANES {
            r[i] = ((self.0[i].to_bits().wrapping_sub(1) < 0x7F7F_FFFF) as u32).wrapping_neg();
        }
        M8(r)
    }

    /// `if m { a } else { b }` lane by lane, as a bitwise blend.
    #[inline(always)]
    pub fn select(m: M8, a: F8, b: F8) -> F8 {
        let mut r = [0.0; LANES];
        for i in 0..LANES {
            r[i] = f32::from_bits((a.0[i].to_bits() & m.0[i]) | (b.0[i].to_bits() & !m.0[i]));
        }
        F8(r)
    }
}

impl BitAnd for M8 {
    type Output = M8;
    #[inline(always)]
    fn bitand(self, o: M8) -> M8 {
        let mut r = [0u32; LANES];
        for i in 0..LANES {
            r[i] = self.0[i] & o.0[i];
        }
        M8(r)
    }
}

macro_rules! lane_op {
    ($tr:ident, $f:ident, $op:tt) => {
        impl $tr for F8 {
            type Output = F8;
            #[inline(always)]
            fn $f(self, o: F8) -> F8 {
                self.zip(o, |a, b| a $op b)
            }
        }
    };
}
lane_op!(Add, add, +);
lane_op!(Sub, sub, -);
lane_op!(Mul, mul, *);
lane_op!(Div, div, /);

impl AddAssign for F8 {
    #[inline(always)]
    fn add_assign(&mut self, o: F8) {
        *self = *self + o;
    }
}

impl Neg for F8 {
    type Output = F8;
    #[inline(always)]
    fn neg(self) -> F8 {
        self.map(|a| -a)
    }
}

/// Eight 4-vectors as four lane sets (`[x, y, z, w]`), by two 4x4 transposes
/// (glam's `Mat4::transpose`: shuffles on x86-64, no arithmetic).
#[inline(always)]
pub fn from_vec4s(v: &[glam::Vec4; LANES]) -> [F8; 4] {
    let mut r = [F8::ZERO; 4];
    for h in 0..2 {
        let t =
            glam::Mat4::from_cols(v[4 * h], v[4 * h + 1], v[4 * h + 2], v[4 * h + 3]).transpose();
        for c in 0..4 {
            r[c].0[4 * h..4 * h + 4].copy_from_slice(&t.col(c).to_array());
        }
    }
    r
}

/// Four lane sets as up to eight 4-vectors (`out.len()` of them).
#[inline(always)]
pub fn to_vec4s(c: &[F8; 4], out: &mut [glam::Vec4]) {
    for h in 0..2 {
        let col = |k: usize| glam::Vec4::from_slice(&c[k].0[4 * h..4 * h + 4]);
        let t = glam::Mat4::from_cols(col(0), col(1), col(2), col(3)).transpose();
        for (k, o) in out.iter_mut().skip(4 * h).take(4).enumerate() {
            *o = t.col(k);
        }
    }
}

/// A 3-vector per lane, with `glam::Vec3`'s operation order.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct V3 {
    pub x: F8,
    pub y: F8,
    pub z: F8,
}

impl V3 {
    pub const ZERO: V3 = V3 {
        x: F8::ZERO,
        y: F8::ZERO,
        z: F8::ZERO,
    };

    #[inline(always)]
    pub fn splat(v: glam::Vec3) -> V3 {
        V3 {
            x: F8::splat(v.x),
            y: F8::splat(v.y),
            z: F8::splat(v.z),
        }
    }

    /// `x * x' + y * y' + z * z'`, left to right (as `Vec3::dot`).
    #[inline(always)]
    pub fn dot(self, o: V3) -> F8 {
        self.x * o.x + self.y * o.y + self.z * o.z
    }

    #[inline(always)]
    pub fn scale(self, s: F8) -> V3 {
        V3 {
            x: self.x * s,
            y: self.y * s,
            z: self.z * s,
        }
    }

    /// `normalize_or_zero` lane by lane: `v * (1 / sqrt(v . v))`, or zero where
    /// `v . v` is not positive and finite.
    #[inline(always)]
    pub fn normalize_or_zero(self) -> V3 {
        let len2 = self.dot(self);
        let ok = len2.positive_finite();
        self.scale(F8::ONE / len2.sqrt()).masked(ok)
    }

    /// The vector where `m` holds, zero elsewhere.
    #[inline(always)]
    pub fn masked(self, m: M8) -> V3 {
        V3 {
            x: F8::select(m, self.x, F8::ZERO),
            y: F8::select(m, self.y, F8::ZERO),
            z: F8::select(m, self.z, F8::ZERO),
        }
    }
}

impl Add for V3 {
    type Output = V3;
    #[inline(always)]
    fn add(self, o: V3) -> V3 {
        V3 {
            x: self.x + o.x,
            y: self.y + o.y,
            z: self.z + o.z,
        }
    }
}

impl Sub for V3 {
    type Output = V3;
    #[inline(always)]
    fn sub(self, o: V3) -> V3 {
        V3 {
            x: self.x - o.x,
            y: self.y - o.y,
            z: self.z - o.z,
        }
    }
}

impl Neg for V3 {
    type Output = V3;
    #[inline(always)]
    fn neg(self) -> V3 {
        V3 {
            x: -self.x,
            y: -self.y,
            z: -self.z,
        }
    }
}

/// Block loads and stores with explicit AVX2 shuffles (array-of-structures to
/// lanes and back). They only move bits, so their results are exactly those of
/// [`from_vec4s`] and [`to_vec4s`]; the tests below compare them.
#[cfg(target_arch = "x86_64")]
pub mod avx2 {
    use super::{F8, LANES};
    use glam::{Vec3, Vec4};
    use std::arch::x86_64::*;

    #[inline]
    #[target_feature(enable = "avx2")]
    fn to_f8(v: __m256) -> F8 {
        // SAFETY: both are 32 bytes of eight `f32`s, every bit pattern valid.
        unsafe { std::mem::transmute::<__m256, F8>(v) }
    }

    #[inline]
    #[target_feature(enable = "avx2")]
    fn from_f8(v: F8) -> __m256 {
        // SAFETY: both are 32 bytes of eight `f32`s, every bit pattern valid.
        unsafe { std::mem::transmute::<F8, __m256>(v) }
    }

    /// A 4x4 transpose within each 128-bit half: rows `r` of two 4-vectors
    /// (low half, high half) become columns.
    #[inline]
    #[target_feature(enable = "avx2")]
    fn transpose(r: [__m256; 4]) -> [__m256; 4] {
        let t0 = _mm256_unpacklo_ps(r[0], r[1]);
        let t1 = _mm256_unpacklo_ps(r[2], r[3]);
        let t2 = _mm256_unpackhi_ps(r[0], r[1]);
        let t3 = _mm256_unpackhi_ps(r[2], r[3]);
        [
            _mm256_shuffle_ps::<0x44>(t0, t1),
            _mm256_shuffle_ps::<0xEE>(t0, t1),
            _mm256_shuffle_ps::<0x44>(t2, t3),
            _mm256_shuffle_ps::<0xEE>(t2, t3),
        ]
    }

    /// [`super::from_vec4s`].
    #[inline]
    #[target_feature(enable = "avx2")]
    pub fn from_vec4s(v: &[Vec4; LANES]) -> [F8; 4] {
        let row = |i: usize| _mm256_set_m128(v[i + 4].into(), v[i].into());
        transpose([row(0), row(1), row(2), row(3)]).map(|v| to_f8(v))
    }

    /// The `x`, `y` and `z` lanes of eight 3-vectors (packed, 12 bytes each):
    /// six overlapping 4-float loads and five shuffles.
    #[inline]
    #[target_feature(enable = "avx2")]
    pub fn from_vec3s(v: &[Vec3; LANES]) -> [F8; 3] {
        let f: &[f32; 3 * LANES] = flat(v);
        // Floats k..k + 4 (all within the 24), for vertices 0-3 and 4-7.
        let load = |k: usize| {
            let q = <&[f32; 4]>::try_from(&f[k..k + 4]).unwrap();
            let h = <&[f32; 4]>::try_from(&f[k + 12..k + 16]).unwrap();
            _mm256_set_m128(Vec4::from_array(*h).into(), Vec4::from_array(*q).into())
        };
        // [x0 y0 z0 x1], [y1 z1 x2 y2], [z2 x3 y3 z3] (and the same for 4-7).
        let (m0, m1, m2) = (load(0), load(4), load(8));
        let xy = _mm256_shuffle_ps::<0x9E>(m1, m2); // x2 y2 x3 y3
        let yz = _mm256_shuffle_ps::<0x49>(m0, m1); // y0 z0 y1 z1
        [
            to_f8(_mm256_shuffle_ps::<0x8C>(m0, xy)),
            to_f8(_mm256_shuffle_ps::<0xD8>(yz, xy)),
            to_f8(_mm256_shuffle_ps::<0xCD>(yz, m2)),
        ]
    }

    /// The 24 coordinates of eight `Vec3`s in order.
    #[inline(always)]
    fn flat(v: &[Vec3; LANES]) -> &[f32; 3 * LANES] {
        // SAFETY: `Vec3` is `#[repr(C)]` `x, y, z` `f32`s (12 bytes, 4-aligned),
        // so eight of them are exactly 24 consecutive `f32`s.
        unsafe { &*(v as *const [Vec3; LANES] as *const [f32; 3 * LANES]) }
    }

    /// [`super::to_vec4s`] of `p` and of `s` for a whole block, as pairs
    /// (`out[i] = (p lane i, s lane i)`).
    #[inline]
    #[target_feature(enable = "avx2")]
    pub fn to_vec4_pairs(p: &[F8; 4], s: &[F8; 4]) -> [(Vec4, Vec4); LANES] {
        let pc = transpose(p.map(|v| from_f8(v)));
        let sc = transpose(s.map(|v| from_f8(v)));
        let mut out = [(Vec4::ZERO, Vec4::ZERO); LANES];
        for k in 0..4 {
            let lo = |v: __m256| Vec4::from(_mm256_castps256_ps128(v));
            let hi = |v: __m256| Vec4::from(_mm256_extractf128_ps::<1>(v));
            out[k] = (lo(pc[k]), lo(sc[k]));
            out[k + 4] = (hi(pc[k]), hi(sc[k]));
        }
        out
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const ODD: [f32; LANES] = [
        0.0,
        -0.0,
        1.5,
        -2.25,
        f32::NAN,
        f32::INFINITY,
        f32::NEG_INFINITY,
        1e-40,
    ];

    #[test]
    fn lane_operations_are_the_scalar_ones_bit_for_bit() {
        let a = F8(ODD);
        let mut rot = ODD;
        rot.rotate_left(3);
        let b = F8(rot);
        let same = |v: F8, f: &dyn Fn(f32, f32) -> f32| {
            for i in 0..LANES {
                let want = f(a.0[i], b.0[i]);
                assert!(
                    v.0[i].to_bits() == want.to_bits() || (v.0[i].is_nan() && want.is_nan()),
                    "lane {i}: {} vs {}",
                    v.0[i],
                    want
                );
            }
        };
        same(a + b, &|x, y| x + y);
        same(a - b, &|x, y| x - y);
        same(a * b, &|x, y| x * y);
        same(a / b, &|x, y| x / y);
        same(a.max(b), &|x, y| x.max(y));
        same(a.min(b), &|x, y| x.min(y));
        same(a.sqrt(), &|x, _| x.sqrt());
        same(-a, &|x, _| -x);
        same(F8::select(a.gt(b), a, b), &|x, y| if x > y { x } else { y });
        same(F8::select(a.is_nan(), b, a), &|x, y| {
            if x.is_nan() {
                y
            } else {
                x
            }
        });
    }

    /// The AVX2 block loads and stores move the same bits as the portable
    /// transposes (NaN payloads, signed zeros and subnormals included).
    #[cfg(target_arch = "x86_64")]
    #[test]
    fn avx2_transposes_match_the_portable_ones() {
        if !std::arch::is_x86_feature_detected!("avx2") {
            return;
        }
        let f = |i: usize| match i % 5 {
            0 => f32::from_bits(0x7FC0_0000 | i as u32),
            1 => -0.0,
            2 => 1e-40 * i as f32,
            _ => i as f32 - 17.5,
        };
        let v4: [glam::Vec4; LANES] = std::array::from_fn(|i| {
            glam::Vec4::new(f(4 * i), f(4 * i + 1), f(4 * i + 2), f(4 * i + 3))
        });
        let v3: [glam::Vec3; LANES] =
            std::array::from_fn(|i| glam::Vec3::new(f(3 * i + 1), f(3 * i + 2), f(3 * i + 3)));
        let bits = |c: &[F8]| c.iter().map(|l| l.0.map(f32::to_bits)).collect::<Vec<_>>();
        // SAFETY: AVX2 support was checked above.
        let (got4, got3) = unsafe { (avx2::from_vec4s(&v4), avx2::from_vec3s(&v3)) };
        assert_eq!(bits(&got4), bits(&from_vec4s(&v4)));
        for i in 0..LANES {
            let want = v3[i].to_array().map(f32::to_bits);
            assert_eq!(
                [got3[0].0[i], got3[1].0[i], got3[2].0[i]].map(f32::to_bits),
                want
            );
        }
        let (mut p, mut q) = ([glam::Vec4::ZERO; LANES], [glam::Vec4::ZERO; LANES]);
        let (pl, ql) = (from_vec4s(&v4), [got3[0], got3[1], got3[2], got4[0]]);
        to_vec4s(&pl, &mut p);
        to_vec4s(&ql, &mut q);
        // SAFETY: AVX2 support was checked above.
        let pairs = unsafe { avx2::to_vec4_pairs(&pl, &ql) };
        for i in 0..LANES {
            let b = |v: glam::Vec4| v.to_array().map(f32::to_bits);
            assert_eq!(
                (b(pairs[i].0), b(pairs[i].1)),
                (b(p[i]), b(q[i])),
                "vertex {i}"
            );
            assert_eq!(b(pairs[i].0), b(v4[i]));
        }
    }

    #[test]
    fn normalize_matches_the_scalar_helper() {
        let vs = [
            glam::Vec3::new(3.0, 4.0, 0.0),
            glam::Vec3::ZERO,
            glam::Vec3::new(f32::NAN, 1.0, 0.0),
            glam::Vec3::new(f32::INFINITY, 0.0, 0.0),
            glam::Vec3::new(1e30, 1e30, 1e30),
            glam::Vec3::new(1e-30, 0.0, 0.0),
            glam::Vec3::new(-0.3, 0.2, 0.9),
            glam::Vec3::new(0.0, -0.0, -5.0),
        ];
        let mut v = V3::ZERO;
        for (i, s) in vs.iter().enumerate() {
            v.x.0[i] = s.x;
            v.y.0[i] = s.y;
            v.z.0[i] = s.z;
        }
        let n = v.normalize_or_zero();
        for (i, s) in vs.iter().enumerate() {
            let want = crate::core::lighting::normalize_or_zero(*s);
            let got = glam::Vec3::new(n.x.0[i], n.y.0[i], n.z.0[i]);
            assert_eq!(
                got.to_array().map(f32::to_bits),
                want.to_array().map(f32::to_bits)
            );
        }
    }
}
