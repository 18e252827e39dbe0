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

/// Inverse used for normals and clip planes. A singular matrix gives the identity, as Mesa does.
pub fn inverse_or_identity(m: &Mat4) -> Mat4 {
    let det = m.determinant();
    if det == 0.0 || !det.is_finite() {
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
}
