//! Vertex and normal transformation over a batch (OpenGL 1.5, section 2.11):
//! object coordinates to eye coordinates by the modelview matrix and to clip
//! coordinates by the combined projection-modelview matrix (as Mesa's
//! fixed-function vertex program does), and normals by the inverse transpose
//! of the modelview's upper 3x3, then normalized or rescaled (section 2.11.3).
//!
//! The arithmetic is exactly glam's `Mat4 * Vec4` and `Mat3 * Vec3`: for every
//! output component `((m0 x + m1 y) + m2 z) + m3 w`, each product and sum
//! rounded to `f32`. With AVX2 (detected at run time) positions go two to a
//! register; otherwise, and for normals, glam's SSE products run per vertex.
//! A lane operation is the scalar IEEE operation (no fused multiply-add), so
//! every build gives the bits of the scalar formula; `transform_tests` checks it.

use super::lighting::normalize_or_zero;
use super::matrix::inverse_or_identity;
use glam::{Mat3, Mat3A, Mat4, Vec3, Vec3A, Vec4};
use std::cell::Cell;

/// How normals are adjusted after the matrix (section 2.11.3).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum NormalMode {
    /// Neither `GL_NORMALIZE` nor `GL_RESCALE_NORMAL`.
    AsIs,
    /// `GL_RESCALE_NORMAL`: multiplied by one factor from the matrix.
    Rescale,
    /// `GL_NORMALIZE`: unit length (a zero normal stays zero).
    Normalize,
}

/// The normal matrix of one modelview matrix: the inverse transpose of its
/// upper 3x3 and the `GL_RESCALE_NORMAL` factor.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct NormalMatrix {
    pub m: Mat3,
    pub rescale: f32,
}

impl NormalMatrix {
    /// Computes the normal matrix of `modelview` (identity when it is singular).
    pub fn of(modelview: &Mat4) -> NormalMatrix {
        let inv = inverse_or_identity(modelview);
        let row = inv.row(2).truncate();
        let len = row.length();
        let rescale = if len > 0.0 && len.is_finite() {
            1.0 / len
        } else {
            1.0
        };
        NormalMatrix {
            m: Mat3::from_mat4(inv).transpose(),
            rescale,
        }
    }
}

/// The last normal matrix computed, with the modelview it belongs to: batches
/// drawn under one modelview (every strip of an object) invert it once.
#[derive(Debug, Default)]
pub struct NormalMatrixCache {
    last: Cell<Option<(Mat4, NormalMatrix)>>,
}

impl NormalMatrixCache {
    /// The normal matrix of `modelview`, recomputed only when the matrix
    /// differs (bit for bit) from the last one.
    pub fn get(&self, modelview: &Mat4) -> NormalMatrix {
        if let Some((m, n)) = self.last.get() {
            if bits(&m) == bits(modelview) {
                return n;
            }
        }
        let n = NormalMatrix::of(modelview);
        self.last.set(Some((*modelview, n)));
        n
    }
}

fn bits(m: &Mat4) -> [u32; 16] {
    m.to_cols_array().map(f32::to_bits)
}

/// Eye coordinates `mv * p` into `eye` and clip coordinates `mvp * p` into
/// `clip` for every position (both resized to the batch).
pub fn positions(mv: &Mat4, mvp: &Mat4, src: &[Vec4], eye: &mut Vec<Vec4>, clip: &mut Vec<Vec4>) {
    // Every element is overwritten: a buffer already of the batch's length
    // (batches repeat their lengths) is not filled first.
    eye.resize(src.len(), Vec4::ZERO);
    clip.resize(src.len(), Vec4::ZERO);
    #[cfg(target_arch = "x86_64")]
    if std::arch::is_x86_feature_detected!("avx2") {
        // SAFETY: the CPU supports AVX2 (checked on this line), the only
        // requirement of a `#[target_feature(enable = "avx2")]` function.
        unsafe { positions_avx2(mv, mvp, src, eye, clip) };
        return;
    }
    positions_each(mv, mvp, src, eye, clip);
}

/// Two vertices per AVX register: `[p0 | p1]`, each lane of a half multiplied
/// by the matching column entry after broadcasting the vertex's x, y, z, w
/// within its half (`Mat4::mul_vec4`'s products and sums, in its order).
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2")]
fn positions_avx2(mv: &Mat4, mvp: &Mat4, src: &[Vec4], eye: &mut [Vec4], clip: &mut [Vec4]) {
    use std::arch::x86_64::*;
    let cols = |m: &Mat4| -> [__m256; 4] {
        std::array::from_fn(|k| {
            let c: __m128 = m.col(k).into();
            _mm256_set_m128(c, c)
        })
    };
    let (a, b) = (cols(mv), cols(mvp));
    let mul = |m: &[__m256; 4], x: __m256, y: __m256, z: __m256, w: __m256| {
        let r = _mm256_add_ps(_mm256_mul_ps(m[0], x), _mm256_mul_ps(m[1], y));
        let r = _mm256_add_ps(r, _mm256_mul_ps(m[2], z));
        _mm256_add_ps(r, _mm256_mul_ps(m[3], w))
    };
    let halves = |v: __m256| -> (Vec4, Vec4) {
        (
            Vec4::from(_mm256_castps256_ps128(v)),
            Vec4::from(_mm256_extractf128_ps::<1>(v)),
        )
    };
    let n = src.len().min(eye.len()).min(clip.len());
    let (src, eye, clip) = (&src[..n], &mut eye[..n], &mut clip[..n]);
    let pairs = src
        .chunks_exact(2)
        .zip(eye.chunks_exact_mut(2))
        .zip(clip.chunks_exact_mut(2));
    for ((s, e), c) in pairs {
        let p = _mm256_set_m128(s[1].into(), s[0].into());
        let x = _mm256_permute_ps::<0b00_00_00_00>(p);
        let y = _mm256_permute_ps::<0b01_01_01_01>(p);
        let z = _mm256_permute_ps::<0b10_10_10_10>(p);
        let w = _mm256_permute_ps::<0b11_11_11_11>(p);
        (e[0], e[1]) = halves(mul(&a, x, y, z, w));
        (c[0], c[1]) = halves(mul(&b, x, y, z, w));
    }
    if n % 2 == 1 {
        eye[n - 1] = *mv * src[n - 1];
        clip[n - 1] = *mvp * src[n - 1];
    }
}

/// One vertex at a time: glam's product itself.
fn positions_each(mv: &Mat4, mvp: &Mat4, src: &[Vec4], eye: &mut [Vec4], clip: &mut [Vec4]) {
    for ((s, e), c) in src.iter().zip(eye.iter_mut()).zip(clip.iter_mut()) {
        *e = *mv * *s;
        *c = *mvp * *s;
    }
}

/// Eye-space normals `nm * n` into `out` (resized to the batch), adjusted by `mode`.
pub fn normals(nm: &NormalMatrix, mode: NormalMode, src: &[Vec3], out: &mut Vec<Vec3>) {
    out.resize(src.len(), Vec3::ZERO);
    #[cfg(target_arch = "x86_64")]
    if std::arch::is_x86_feature_detected!("avx2") {
        // SAFETY: the CPU supports AVX2 (checked on this line), the only
        // requirement of a `#[target_feature(enable = "avx2")]` function.
        unsafe { normals_avx2(nm, mode, src, out) };
        return;
    }
    normals_each(nm, mode, src, out);
}

#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2")]
fn normals_avx2(nm: &NormalMatrix, mode: NormalMode, src: &[Vec3], out: &mut [Vec3]) {
    normals_each(nm, mode, src, out)
}

/// `Mat3A * Vec3A` is `Mat3 * Vec3` (the same products and sums, in the same
/// order) with the vector in one SSE register.
#[inline(always)]
fn normals_each(nm: &NormalMatrix, mode: NormalMode, src: &[Vec3], out: &mut [Vec3]) {
    let m = Mat3A::from(nm.m);
    let f = nm.rescale;
    let n = src.len().min(out.len());
    let (src, out) = (&src[..n], &mut out[..n]);
    match mode {
        NormalMode::AsIs => {
            for (o, s) in out.iter_mut().zip(src) {
                *o = Vec3::from(m * Vec3A::from(*s));
            }
        }
        NormalMode::Rescale => {
            for (o, s) in out.iter_mut().zip(src) {
                *o = Vec3::from((m * Vec3A::from(*s)) * f);
            }
        }
        NormalMode::Normalize => {
            for (o, s) in out.iter_mut().zip(src) {
                *o = normalize_or_zero(Vec3::from(m * Vec3A::from(*s)));
            }
        }
    }
}

#[cfg(test)]
#[path = "transform_tests.rs"]
mod tests;
