//! Matrix stacks (OpenGL 1.5, section 2.11.2).

use super::error::{GlError, GlResult};
use glam::Mat4;

/// Stack depths the implementation reports (the spec's minimums are 32 and 2; Mesa has 32 and 32 for projection).
pub const MODELVIEW_STACK_DEPTH: usize = 32;
pub const PROJECTION_STACK_DEPTH: usize = 32;
pub const TEXTURE_STACK_DEPTH: usize = 10;

/// A matrix stack; the top is the current matrix. Never empty.
#[derive(Clone, Debug)]
pub struct MatrixStack {
    stack: Vec<Mat4>,
    max_depth: usize,
}

impl MatrixStack {
    pub fn new(max_depth: usize) -> Self {
        let mut stack = Vec::with_capacity(max_depth);
        stack.push(Mat4::IDENTITY);
        MatrixStack { stack, max_depth }
    }

    pub fn top(&self) -> &Mat4 {
        self.stack.last().expect("matrix stack is never empty")
    }

    pub fn top_mut(&mut self) -> &mut Mat4 {
        self.stack.last_mut().expect("matrix stack is never empty")
    }

    pub fn depth(&self) -> usize {
        self.stack.len()
    }

    pub fn max_depth(&self) -> usize {
        self.max_depth
    }

    /// `glPushMatrix`: duplicates the top; `GL_STACK_OVERFLOW` when full.
    pub fn push(&mut self) -> GlResult {
        if self.stack.len() >= self.max_depth {
            return Err(GlError::StackOverflow);
        }
        let top = *self.top();
        self.stack.push(top);
        Ok(())
    }

    /// `glPopMatrix`: `GL_STACK_UNDERFLOW` when only one matrix is left.
    pub fn pop(&mut self) -> GlResult {
        if self.stack.len() <= 1 {
            return Err(GlError::StackUnderflow);
        }
        self.stack.pop();
        Ok(())
    }
}

/// `glFrustum` (section 2.11.2). Caller validates the arguments.
pub fn frustum(l: f64, r: f64, b: f64, t: f64, n: f64, f: f64) -> Mat4 {
    let m = [
        [2.0 * n / (r - l), 0.0, 0.0, 0.0],
        [0.0, 2.0 * n / (t - b), 0.0, 0.0],
        [
            (r + l) / (r - l),
            (t + b) / (t - b),
            -(f + n) / (f - n),
            -1.0,
        ],
        [0.0, 0.0, -2.0 * f * n / (f - n), 0.0],
    ];
    mat_from_f64_cols(m)
}

/// `glOrtho` (section 2.11.2). Caller validates the arguments.
pub fn ortho(l: f64, r: f64, b: f64, t: f64, n: f64, f: f64) -> Mat4 {
    let m = [
        [2.0 / (r - l), 0.0, 0.0, 0.0],
        [0.0, 2.0 / (t - b), 0.0, 0.0],
        [0.0, 0.0, -2.0 / (f - n), 0.0],
        [
            -(r + l) / (r - l),
            -(t + b) / (t - b),
            -(f + n) / (f - n),
            1.0,
        ],
    ];
    mat_from_f64_cols(m)
}

/// `glRotate` (section 2.11.2): angle in degrees about (x, y, z), normalized here.
pub fn rotate(angle_deg: f64, x: f64, y: f64, z: f64) -> Mat4 {
    let len = (x * x + y * y + z * z).sqrt();
    if len == 0.0 || !len.is_finite() {
        return Mat4::IDENTITY;
    }
    let (x, y, z) = (x / len, y / len, z / len);
    let (s, c) = angle_deg.to_radians().sin_cos();
    let t = 1.0 - c;
    let m = [
        [x * x * t + c, y * x * t + z * s, x * z * t - y * s, 0.0],
        [x * y * t - z * s, y * y * t + c, y * z * t + x * s, 0.0],
        [x * z * t + y * s, y * z * t - x * s, z * z * t + c, 0.0],
        [0.0, 0.0, 0.0, 1.0],
    ];
    mat_from_f64_cols(m)
}

fn mat_from_f64_cols(m: [[f64; 4]; 4]) -> Mat4 {
    let mut cols = [0.0f32; 16];
    for (i, col) in m.iter().enumerate() {
        for (j, v) in col.iter().enumerate() {
            cols[i * 4 + j] = *v as f32;
        }
    }
    Mat4::from_cols_array(&cols)
}

/// Largest ratio |det| / (product of the row lengths) that is taken as "no inverse".
///
/// The ratio is the determinant relative to Hadamard's bound: 1 for a matrix
/// whose rows are orthogonal, whatever their lengths, and 0 for an exactly
/// singular one; it does not change when rows are scaled, so
/// `glScalef(1e-3, 1e-3, 1e-3)` (ratio 1) inverts normally. Rounding the entries
/// of an exactly singular matrix to f32 (relative error ε = 2^-23 ≈ 1.2e-7 each)
/// and evaluating its determinant leaves a ratio of a few ε: R * scale(1, 1, 0) *
/// R^-1 built in f32 gives about 2e-8. 2^-20 ≈ 9.5e-7 (8 ε) separates the two.
pub const SINGULAR_RATIO: f32 = 1.0 / (1u32 << 20) as f32;

/// Whether `m` is singular up to f32 rounding (see [`SINGULAR_RATIO`]). An affine
/// matrix (last row 0, 0, 0, 1) is judged by its upper 3x3, any other by all four rows.
pub fn is_singular(m: &Mat4) -> bool {
    // Dividing each row by its length first gives the ratio directly, without
    // the determinant itself overflowing or underflowing for extreme scales.
    fn unit<V: Copy + std::ops::Div<f32, Output = V>>(r: V, len: f32) -> Option<V> {
        (len > 0.0 && len.is_finite()).then(|| r / len)
    }
    let ratio = if m.row(3) == glam::Vec4::W {
        let m3 = glam::Mat3::from_mat4(*m);
        let rows: Option<Vec<_>> = (0..3)
            .map(|i| unit(m3.row(i), m3.row(i).length()))
            .collect();
        rows.map(|r| glam::Mat3::from_cols(r[0], r[1], r[2]).determinant())
    } else {
        let rows: Option<Vec<_>> = (0..4).map(|i| unit(m.row(i), m.row(i).length())).collect();
        rows.map(|r| Mat4::from_cols(r[0], r[1], r[2], r[3]).determinant())
    };
    // (The determinant of the transpose is the same, so rows may go in as columns.)
    match ratio {
        Some(r) if r.is_finite() => r.abs() <= SINGULAR_RATIO,
        _ => true,
    }
}

/// Inverse used for normals (section 2.11.3) and clip planes (2.11.4). A singular
/// matrix gives the identity, as Mesa does.
///
/// Which matrices count as singular: Mesa 22.3 (`math/m_matrix.c`) inverts an
/// affine, non-angle-preserving modelview from the determinant of its upper 3x3
/// and refuses it when `|det| < 1e-25`, an absolute threshold; a projective
/// modelview it refuses only when the 4x4 determinant is exactly 0. That agrees
/// with gl_lite for exactly singular matrices (scale(1, 1, 0): the identity) and
/// for every reasonably conditioned one. For a matrix that is singular only up to
/// rounding, R * scale(1, 1, 0) * R^-1 (determinant about 1e-8 in f32), Mesa
/// inverts the rounding noise: probed through OSMesa llvmpipe, its normals then
/// come out with lengths far from 1 even under `GL_NORMALIZE`, in directions that
/// depend on the rounding (a lit sphere turns dark) — no behaviour to copy.
/// gl_lite treats such a matrix as the singular matrix it represents
/// ([`is_singular`]: |det| against the product of the row lengths, a
/// scale-aware test) and uses the identity. The one departure the other way:
/// badly scaled but well-conditioned matrices such as scale(1e-9, 1e-9, 1e-8)
/// (det 1e-26), which Mesa refuses and gl_lite inverts.
pub fn inverse_or_identity(m: &Mat4) -> Mat4 {
    if is_singular(m) {
        return Mat4::IDENTITY;
    }
    let inv = m.inverse();
    if inv.is_finite() {
        inv
    } else {
        Mat4::IDENTITY
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn push_past_depth_overflows_and_keeps_stack() {
        let mut s = MatrixStack::new(2);
        assert!(s.push().is_ok());
        assert_eq!(s.push(), Err(GlError::StackOverflow));
        assert_eq!(s.depth(), 2);
    }

    #[test]
    fn pop_last_matrix_underflows() {
        let mut s = MatrixStack::new(4);
        assert_eq!(s.pop(), Err(GlError::StackUnderflow));
        assert_eq!(s.depth(), 1);
    }

    #[test]
    fn rotate_90_about_z_maps_x_to_y() {
        let m = rotate(90.0, 0.0, 0.0, 1.0);
        let v = m.transform_point3(glam::Vec3::X);
        assert!((v - glam::Vec3::Y).length() < 1e-6);
    }

    #[test]
    fn singular_inverse_is_identity() {
        let m = Mat4::from_scale(glam::Vec3::new(0.0, 1.0, 1.0));
        assert_eq!(inverse_or_identity(&m), Mat4::IDENTITY);
    }

    fn rotated_flattening() -> Mat4 {
        rotate(30.0, 1.0, 1.0, 0.0)
            * Mat4::from_scale(glam::Vec3::new(1.0, 1.0, 0.0))
            * rotate(-30.0, 1.0, 1.0, 0.0)
    }

    #[test]
    fn rounded_singular_matrix_is_singular() {
        let m = rotated_flattening();
        // Exactly singular, but f32 rounding leaves a nonzero determinant.
        assert_ne!(m.determinant(), 0.0, "the test needs a rounded determinant");
        assert!(is_singular(&m));
        assert_eq!(inverse_or_identity(&m), Mat4::IDENTITY);
        // The same with a translation, and with a projective last row.
        let t = Mat4::from_translation(glam::Vec3::new(3.0, -2.0, 5.0)) * m;
        assert_eq!(inverse_or_identity(&t), Mat4::IDENTITY);
        let p = frustum(-1.0, 1.0, -1.0, 1.0, 1.0, 10.0) * m;
        assert!(is_singular(&p));
    }

    fn assert_inverse(m: &Mat4, what: &str) {
        let inv = inverse_or_identity(m);
        assert_ne!(inv, Mat4::IDENTITY, "{what}: treated as singular");
        let id = *m * inv;
        for (a, b) in id
            .to_cols_array()
            .iter()
            .zip(Mat4::IDENTITY.to_cols_array())
        {
            assert!((a - b).abs() < 1e-5, "{what}: M * M^-1 = {id:?}");
        }
    }

    #[test]
    fn tiny_but_well_conditioned_scales_invert() {
        assert_inverse(&Mat4::from_scale(glam::Vec3::splat(1e-3)), "scale(1e-3)");
        assert_inverse(
            &Mat4::from_scale(glam::Vec3::new(1e-3, 2e-3, 1e-3)),
            "scale(1e-3, 2e-3, 1e-3)",
        );
        // Mesa's absolute 1e-25 would refuse this one (det 1e-26).
        assert_inverse(
            &Mat4::from_scale(glam::Vec3::new(1e-9, 1e-9, 1e-8)),
            "scale(1e-9, 1e-9, 1e-8)",
        );
        assert_inverse(
            &(rotate(30.0, 1.0, 1.0, 0.0) * Mat4::from_scale(glam::Vec3::splat(1e-3))),
            "rotated scale(1e-3)",
        );
        // Strongly anisotropic but still invertible: rotation around scale(1, 1, 1e-3).
        let m = rotate(30.0, 1.0, 1.0, 0.0)
            * Mat4::from_scale(glam::Vec3::new(1.0, 1.0, 1e-3))
            * rotate(-30.0, 1.0, 1.0, 0.0);
        assert!(!is_singular(&m));
        assert_inverse(&frustum(-1.0, 1.0, -1.0, 1.0, 1.0, 10.0), "frustum");
    }

    #[test]
    fn non_finite_matrices_are_singular() {
        let mut a = Mat4::IDENTITY.to_cols_array();
        a[5] = f32::NAN;
        assert_eq!(
            inverse_or_identity(&Mat4::from_cols_array(&a)),
            Mat4::IDENTITY
        );
        a[5] = f32::INFINITY;
        assert_eq!(
            inverse_or_identity(&Mat4::from_cols_array(&a)),
            Mat4::IDENTITY
        );
        let huge = Mat4::from_scale(glam::Vec3::splat(1e30));
        assert_eq!(inverse_or_identity(&huge), Mat4::IDENTITY);
    }
}
