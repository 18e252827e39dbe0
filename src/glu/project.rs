//! GLU matrix utilities (GLU 1.3 chapter 4): the matrices gluPerspective, gluLookAt and
//! gluPickMatrix multiply onto the current matrix, and gluProject/gluUnProject. Evaluated
//! in the precisions the SGI sample implementation (Mesa's libGLU) uses: perspective and
//! projection in double, the look-at basis in float.
//!
//! Matrices are column-major, as OpenGL stores them (section 2.11.2).

use std::f64::consts::PI;

/// `gluPerspective` (GLU 1.3 section 4.2): the perspective matrix, or `None` when the
/// arguments are degenerate (zero depth range, zero field of view or zero aspect), in which
/// case GLU leaves the current matrix unchanged.
pub fn perspective(fovy: f64, aspect: f64, z_near: f64, z_far: f64) -> Option<[f64; 16]> {
    let radians = fovy / 2.0 * PI / 180.0;
    let delta_z = z_far - z_near;
    let sine = radians.sin();
    if delta_z == 0.0 || sine == 0.0 || aspect == 0.0 {
        return None;
    }
    let cotangent = radians.cos() / sine;
    let mut m = identity_d();
    m[0] = cotangent / aspect;
    m[5] = cotangent;
    m[10] = -(z_far + z_near) / delta_z;
    m[11] = -1.0;
    m[14] = -2.0 * z_near * z_far / delta_z;
    m[15] = 0.0;
    Some(m)
}

fn identity_d() -> [f64; 16] {
    let mut m = [0.0; 16];
    m[0] = 1.0;
    m[5] = 1.0;
    m[10] = 1.0;
    m[15] = 1.0;
    m
}

fn normalize(v: &mut [f32; 3]) {
    let r = ((v[0] * v[0] + v[1] * v[1] + v[2] * v[2]) as f64).sqrt() as f32;
    if r == 0.0 {
        return;
    }
    v[0] /= r;
    v[1] /= r;
    v[2] /= r;
}

fn cross(a: [f32; 3], b: [f32; 3]) -> [f32; 3] {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}

/// `gluLookAt` (GLU 1.3 section 4.2): the rotation matrix (float, for glMultMatrixf) and the
/// translation (for glTranslated) that follows it.
#[allow(clippy::too_many_arguments)]
pub fn look_at(eye: [f64; 3], center: [f64; 3], up: [f64; 3]) -> ([f32; 16], [f64; 3]) {
    let mut forward = [
        (center[0] - eye[0]) as f32,
        (center[1] - eye[1]) as f32,
        (center[2] - eye[2]) as f32,
    ];
    let up_in = [up[0] as f32, up[1] as f32, up[2] as f32];
    normalize(&mut forward);
    let mut side = cross(forward, up_in);
    normalize(&mut side);
    let up2 = cross(side, forward);
    let mut m = [0f32; 16];
    m[15] = 1.0;
    // Rows of the rotation are side, up and -forward.
    for k in 0..3 {
        m[4 * k] = side[k];
        m[4 * k + 1] = up2[k];
        m[4 * k + 2] = -forward[k];
    }
    (m, [-eye[0], -eye[1], -eye[2]])
}

/// `gluPickMatrix` (GLU 1.3 section 4.2): the translation and scale (both for the float
/// entry points) restricting drawing to a pick region, or `None` for an empty region.
pub fn pick_matrix(
    x: f64,
    y: f64,
    dx: f64,
    dy: f64,
    viewport: [i32; 4],
) -> Option<([f32; 3], [f32; 3])> {
    if dx <= 0.0 || dy <= 0.0 {
        return None;
    }
    let vp: [f64; 4] = viewport.map(f64::from);
    let t = [
        ((vp[2] - 2.0 * (x - vp[0])) / dx) as f32,
        ((vp[3] - 2.0 * (y - vp[1])) / dy) as f32,
        0.0,
    ];
    let s = [(vp[2] / dx) as f32, (vp[3] / dy) as f32, 1.0];
    Some((t, s))
}

fn mul_vec(m: &[f64; 16], v: [f64; 4]) -> [f64; 4] {
    let mut out = [0.0; 4];
    for (i, o) in out.iter_mut().enumerate() {
        *o = v[0] * m[i] + v[1] * m[4 + i] + v[2] * m[8 + i] + v[3] * m[12 + i];
    }
    out
}

/// Product `a * b` of two column-major matrices as the sample implementation forms it for
/// gluUnProject (rows of `a` against columns of `b` in storage order, i.e. `b·a` in math
/// notation: modelview first, then projection).
fn mul_mat(a: &[f64; 16], b: &[f64; 16]) -> [f64; 16] {
    let mut r = [0.0; 16];
    for i in 0..4 {
        for j in 0..4 {
            r[i * 4 + j] = a[i * 4] * b[j]
                + a[i * 4 + 1] * b[4 + j]
                + a[i * 4 + 2] * b[8 + j]
                + a[i * 4 + 3] * b[12 + j];
        }
    }
    r
}

/// 4x4 inverse by cofactors; `None` when singular.
pub fn invert(m: &[f64; 16]) -> Option<[f64; 16]> {
    let mut inv = [0.0; 16];
    inv[0] = m[5] * m[10] * m[15] - m[5] * m[11] * m[14] - m[9] * m[6] * m[15]
        + m[9] * m[7] * m[14]
        + m[13] * m[6] * m[11]
        - m[13] * m[7] * m[10];
    inv[4] = -m[4] * m[10] * m[15] + m[4] * m[11] * m[14] + m[8] * m[6] * m[15]
        - m[8] * m[7] * m[14]
        - m[12] * m[6] * m[11]
        + m[12] * m[7] * m[10];
    inv[8] = m[4] * m[9] * m[15] - m[4] * m[11] * m[13] - m[8] * m[5] * m[15]
        + m[8] * m[7] * m[13]
        + m[12] * m[5] * m[11]
        - m[12] * m[7] * m[9];
    inv[12] = -m[4] * m[9] * m[14] + m[4] * m[10] * m[13] + m[8] * m[5] * m[14]
        - m[8] * m[6] * m[13]
        - m[12] * m[5] * m[10]
        + m[12] * m[6] * m[9];
    inv[1] = -m[1] * m[10] * m[15] + m[1] * m[11] * m[14] + m[9] * m[2] * m[15]
        - m[9] * m[3] * m[14]
        - m[13] * m[2] * m[11]
        + m[13] * m[3] * m[10];
    inv[5] = m[0] * m[10] * m[15] - m[0] * m[11] * m[14] - m[8] * m[2] * m[15]
        + m[8] * m[3] * m[14]
        + m[12] * m[2] * m[11]
        - m[12] * m[3] * m[10];
    inv[9] = -m[0] * m[9] * m[15] + m[0] * m[11] * m[13] + m[8] * m[1] * m[15]
        - m[8] * m[3] * m[13]
        - m[12] * m[1] * m[11]
        + m[12] * m[3] * m[9];
    inv[13] = m[0] * m[9] * m[14] - m[0] * m[10] * m[13] - m[8] * m[1] * m[14]
        + m[8] * m[2] * m[13]
        + m[12] * m[1] * m[10]
        - m[12] * m[2] * m[9];
    inv[2] = m[1] * m[6] * m[15] - m[1] * m[7] * m[14] - m[5] * m[2] * m[15]
        + m[5] * m[3] * m[14]
        + m[13] * m[2] * m[7]
        - m[13] * m[3] * m[6];
    inv[6] = -m[0] * m[6] * m[15] + m[0] * m[7] * m[14] + m[4] * m[2] * m[15]
        - m[4] * m[3] * m[14]
        - m[12] * m[2] * m[7]
        + m[12] * m[3] * m[6];
    inv[10] = m[0] * m[5] * m[15] - m[0] * m[7] * m[13] - m[4] * m[1] * m[15]
        + m[4] * m[3] * m[13]
        + m[12] * m[1] * m[7]
        - m[12] * m[3] * m[5];
    inv[14] = -m[0] * m[5] * m[14] + m[0] * m[6] * m[13] + m[4] * m[1] * m[14]
        - m[4] * m[2] * m[13]
        - m[12] * m[1] * m[6]
        + m[12] * m[2] * m[5];
    inv[3] = -m[1] * m[6] * m[11] + m[1] * m[7] * m[10] + m[5] * m[2] * m[11]
        - m[5] * m[3] * m[10]
        - m[9] * m[2] * m[7]
        + m[9] * m[3] * m[6];
    inv[7] = m[0] * m[6] * m[11] - m[0] * m[7] * m[10] - m[4] * m[2] * m[11]
        + m[4] * m[3] * m[10]
        + m[8] * m[2] * m[7]
        - m[8] * m[3] * m[6];
    inv[11] = -m[0] * m[5] * m[11] + m[0] * m[7] * m[9] + m[4] * m[1] * m[11]
        - m[4] * m[3] * m[9]
        - m[8] * m[1] * m[7]
        + m[8] * m[3] * m[5];
    inv[15] = m[0] * m[5] * m[10] - m[0] * m[6] * m[9] - m[4] * m[1] * m[10]
        + m[4] * m[2] * m[9]
        + m[8] * m[1] * m[6]
        - m[8] * m[2] * m[5];
    let det = m[0] * inv[0] + m[1] * inv[4] + m[2] * inv[8] + m[3] * inv[12];
    if det == 0.0 {
        return None;
    }
    let det = 1.0 / det;
    Some(inv.map(|v| v * det))
}

/// `gluProject` (GLU 1.3 section 4.3): object to window coordinates, `None` when w is 0.
pub fn project(
    obj: [f64; 3],
    model: &[f64; 16],
    proj: &[f64; 16],
    viewport: [i32; 4],
) -> Option<[f64; 3]> {
    let eye = mul_vec(model, [obj[0], obj[1], obj[2], 1.0]);
    let mut c = mul_vec(proj, eye);
    if c[3] == 0.0 {
        return None;
    }
    for k in 0..3 {
        c[k] /= c[3];
        c[k] = c[k] * 0.5 + 0.5;
    }
    Some([
        c[0] * viewport[2] as f64 + viewport[0] as f64,
        c[1] * viewport[3] as f64 + viewport[1] as f64,
        c[2],
    ])
}

/// `gluUnProject` (GLU 1.3 section 4.3): window to object coordinates, `None` when the
/// combined matrix is singular or w is 0.
pub fn unproject(
    win: [f64; 3],
    model: &[f64; 16],
    proj: &[f64; 16],
    viewport: [i32; 4],
) -> Option<[f64; 3]> {
    let fin = invert(&mul_mat(model, proj))?;
    let x = (win[0] - viewport[0] as f64) / viewport[2] as f64;
    let y = (win[1] - viewport[1] as f64) / viewport[3] as f64;
    let v = [x * 2.0 - 1.0, y * 2.0 - 1.0, win[2] * 2.0 - 1.0, 1.0];
    let out = mul_vec(&fin, v);
    if out[3] == 0.0 {
        return None;
    }
    Some([out[0] / out[3], out[1] / out[3], out[2] / out[3]])
}

/// `gluUnProject4` (GLU 1.3 section 4.3): window coordinates and clip w to object
/// coordinates and w, with the depth range `near..far`; `None` when singular.
pub fn unproject4(
    win: [f64; 4],
    model: &[f64; 16],
    proj: &[f64; 16],
    viewport: [i32; 4],
    near: f64,
    far: f64,
) -> Option<[f64; 4]> {
    let fin = invert(&mul_mat(model, proj))?;
    let x = (win[0] - viewport[0] as f64) / viewport[2] as f64;
    let y = (win[1] - viewport[1] as f64) / viewport[3] as f64;
    let z = (win[2] - near) / (far - near);
    let out = mul_vec(&fin, [x * 2.0 - 1.0, y * 2.0 - 1.0, z * 2.0 - 1.0, win[3]]);
    if out[3] == 0.0 {
        return None;
    }
    Some(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn mat_mul(a: &[f64; 16], b: &[f64; 16]) -> [f64; 16] {
        // Math product a·b of column-major matrices.
        let mut r = [0.0; 16];
        for c in 0..4 {
            for row in 0..4 {
                r[c * 4 + row] = (0..4).map(|k| a[k * 4 + row] * b[c * 4 + k]).sum();
            }
        }
        r
    }

    #[test]
    fn perspective_matches_frustum() {
        // gluPerspective(90, 1, 1, 10) == glFrustum(-1, 1, -1, 1, 1, 10).
        let m = perspective(90.0, 1.0, 1.0, 10.0).unwrap();
        assert!((m[0] - 1.0).abs() < 1e-12 && (m[5] - 1.0).abs() < 1e-12);
        assert!((m[10] + 11.0 / 9.0).abs() < 1e-12);
        assert!((m[14] + 20.0 / 9.0).abs() < 1e-12);
        assert_eq!(m[11], -1.0);
        assert_eq!(m[15], 0.0);
        assert!(perspective(60.0, 1.0, 1.0, 1.0).is_none());
        assert!(perspective(0.0, 1.0, 1.0, 2.0).is_none());
    }

    #[test]
    fn look_at_maps_eye_to_origin_and_center_to_minus_z() {
        let (r, t) = look_at([3.0, 4.0, 5.0], [0.0, 0.0, 0.0], [0.0, 1.0, 0.0]);
        let rd: [f64; 16] = r.map(f64::from);
        let mut tm = identity_d();
        tm[12] = t[0];
        tm[13] = t[1];
        tm[14] = t[2];
        let m = mat_mul(&rd, &tm);
        let e = mul_vec(&m, [3.0, 4.0, 5.0, 1.0]);
        assert!(e[0].abs() < 1e-5 && e[1].abs() < 1e-5 && e[2].abs() < 1e-5);
        let c = mul_vec(&m, [0.0, 0.0, 0.0, 1.0]);
        let d = (50f64).sqrt();
        assert!(c[0].abs() < 1e-5 && c[1].abs() < 1e-5 && (c[2] + d).abs() < 1e-5);
    }

    #[test]
    fn project_unproject_round_trip() {
        let proj = perspective(45.0, 4.0 / 3.0, 0.5, 20.0).unwrap();
        let (r, t) = look_at([1.0, 2.0, 6.0], [0.0, 0.0, 0.0], [0.0, 1.0, 0.0]);
        let mut tm = identity_d();
        tm[12] = t[0];
        tm[13] = t[1];
        tm[14] = t[2];
        let model = mat_mul(&r.map(f64::from), &tm);
        let vp = [10, 20, 640, 480];
        let p = [0.3, -0.2, 0.7];
        let w = project(p, &model, &proj, vp).unwrap();
        assert!(w[0] > 10.0 && w[0] < 650.0 && w[2] > 0.0 && w[2] < 1.0);
        let back = unproject(w, &model, &proj, vp).unwrap();
        for k in 0..3 {
            assert!((back[k] - p[k]).abs() < 1e-6, "{back:?}");
        }
        let singular = [0.0; 16];
        assert!(unproject(w, &singular, &proj, vp).is_none());
        let b4 = unproject4([w[0], w[1], w[2], 1.0], &model, &proj, vp, 0.0, 1.0).unwrap();
        for k in 0..3 {
            assert!((b4[k] / b4[3] - p[k]).abs() < 1e-6, "{b4:?}");
        }
    }

    #[test]
    fn pick_matrix_maps_region_to_full_viewport() {
        let (t, s) = pick_matrix(50.0, 50.0, 10.0, 10.0, [0, 0, 100, 100]).unwrap();
        // NDC x of the pick centre (0) maps to 0 after the scale and translation.
        assert_eq!(t, [0.0, 0.0, 0.0]);
        assert_eq!(s, [10.0, 10.0, 1.0]);
        assert!(pick_matrix(0.0, 0.0, 0.0, 1.0, [0, 0, 1, 1]).is_none());
    }
}
