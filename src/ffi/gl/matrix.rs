//! Coordinate transformations (OpenGL 1.5, section 2.11).

use super::*;
use crate::core::context::MatrixMode;
use crate::core::matrix;
use crate::core::GlError;
use crate::ffi::current::{command, outside, read_array};
use glam::{Mat4, Vec3, Vec4};

#[no_mangle]
pub extern "C" fn glMatrixMode(mode: GLenum) {
    command("glMatrixMode", move |c| {
        c.matrix_mode = match mode {
            GL_MODELVIEW => MatrixMode::Modelview,
            GL_PROJECTION => MatrixMode::Projection,
            GL_TEXTURE => MatrixMode::Texture,
            _ => return Err(GlError::InvalidEnum),
        };
        Ok(())
    })
}

#[no_mangle]
pub extern "C" fn glLoadIdentity() {
    command("glLoadIdentity", move |c| {
        c.load_matrix(Mat4::IDENTITY);
        Ok(())
    })
}

fn mat_from<T: Copy + Into<f64>>(m: [T; 16]) -> Mat4 {
    Mat4::from_cols_array(&m.map(|v| v.into() as f32))
}

/// `glLoadMatrix*` (`mult` false) and `glMultMatrix*` (true): a null pointer is
/// `GL_INVALID_VALUE` when the command executes.
fn load_or_mult(name: &str, m: Option<Mat4>, mult: bool) {
    command(name, move |c| {
        let m = m.ok_or(GlError::InvalidValue)?;
        if mult {
            c.mult_matrix(m)
        } else {
            c.load_matrix(m)
        }
        Ok(())
    })
}

/// # Safety
/// `m` must be null or point to 16 floats.
#[no_mangle]
pub unsafe extern "C" fn glLoadMatrixf(m: *const GLfloat) {
    // SAFETY: the caller passes 16 floats or null (null is GL_INVALID_VALUE).
    let m = unsafe { read_array::<_, 16>(m) };
    load_or_mult("glLoadMatrixf", m.map(mat_from), false)
}

/// # Safety
/// `m` must be null or point to 16 doubles.
#[no_mangle]
pub unsafe extern "C" fn glLoadMatrixd(m: *const GLdouble) {
    // SAFETY: the caller passes 16 doubles or null.
    let m = unsafe { read_array::<_, 16>(m) };
    load_or_mult("glLoadMatrixd", m.map(mat_from), false)
}

/// # Safety
/// `m` must be null or point to 16 floats.
#[no_mangle]
pub unsafe extern "C" fn glMultMatrixf(m: *const GLfloat) {
    // SAFETY: the caller passes 16 floats or null.
    let m = unsafe { read_array::<_, 16>(m) };
    load_or_mult("glMultMatrixf", m.map(mat_from), true)
}

/// # Safety
/// `m` must be null or point to 16 doubles.
#[no_mangle]
pub unsafe extern "C" fn glMultMatrixd(m: *const GLdouble) {
    // SAFETY: the caller passes 16 doubles or null.
    let m = unsafe { read_array::<_, 16>(m) };
    load_or_mult("glMultMatrixd", m.map(mat_from), true)
}

fn translate(name: &str, x: f64, y: f64, z: f64) {
    command(name, move |c| {
        c.mult_matrix(Mat4::from_translation(Vec3::new(
            x as f32, y as f32, z as f32,
        )));
        Ok(())
    })
}

fn scale(name: &str, x: f64, y: f64, z: f64) {
    command(name, move |c| {
        c.mult_matrix(Mat4::from_scale(Vec3::new(x as f32, y as f32, z as f32)));
        Ok(())
    })
}

fn rotate(name: &str, a: f64, x: f64, y: f64, z: f64) {
    command(name, move |c| {
        c.mult_matrix(matrix::rotate(a, x, y, z));
        Ok(())
    })
}

#[no_mangle]
pub extern "C" fn glTranslatef(x: GLfloat, y: GLfloat, z: GLfloat) {
    translate("glTranslatef", x as f64, y as f64, z as f64)
}
#[no_mangle]
pub extern "C" fn glTranslated(x: GLdouble, y: GLdouble, z: GLdouble) {
    translate("glTranslated", x, y, z)
}
#[no_mangle]
pub extern "C" fn glScalef(x: GLfloat, y: GLfloat, z: GLfloat) {
    scale("glScalef", x as f64, y as f64, z as f64)
}
#[no_mangle]
pub extern "C" fn glScaled(x: GLdouble, y: GLdouble, z: GLdouble) {
    scale("glScaled", x, y, z)
}
#[no_mangle]
pub extern "C" fn glRotatef(a: GLfloat, x: GLfloat, y: GLfloat, z: GLfloat) {
    rotate("glRotatef", a as f64, x as f64, y as f64, z as f64)
}
#[no_mangle]
pub extern "C" fn glRotated(a: GLdouble, x: GLdouble, y: GLdouble, z: GLdouble) {
    rotate("glRotated", a, x, y, z)
}

#[no_mangle]
pub extern "C" fn glFrustum(
    l: GLdouble,
    r: GLdouble,
    b: GLdouble,
    t: GLdouble,
    n: GLdouble,
    f: GLdouble,
) {
    command("glFrustum", move |c| c.frustum(l, r, b, t, n, f))
}

#[no_mangle]
pub extern "C" fn glOrtho(
    l: GLdouble,
    r: GLdouble,
    b: GLdouble,
    t: GLdouble,
    n: GLdouble,
    f: GLdouble,
) {
    command("glOrtho", move |c| c.ortho(l, r, b, t, n, f))
}

#[no_mangle]
pub extern "C" fn glPushMatrix() {
    command("glPushMatrix", move |c| c.push_matrix())
}

#[no_mangle]
pub extern "C" fn glPopMatrix() {
    command("glPopMatrix", move |c| c.pop_matrix())
}

#[no_mangle]
pub extern "C" fn glViewport(x: GLint, y: GLint, w: GLsizei, h: GLsizei) {
    command("glViewport", move |c| c.set_viewport(x, y, w, h))
}

#[no_mangle]
pub extern "C" fn glDepthRange(n: GLclampd, f: GLclampd) {
    command("glDepthRange", move |c| {
        c.depth_range(n, f);
        Ok(())
    })
}

/// # Safety
/// `eq` must be null or point to 4 doubles.
#[no_mangle]
pub unsafe extern "C" fn glClipPlane(plane: GLenum, eq: *const GLdouble) {
    // SAFETY: the caller passes 4 doubles or null.
    let eq = unsafe { read_array::<_, 4>(eq) };
    command("glClipPlane", move |c| {
        let i = plane.wrapping_sub(GL_CLIP_PLANE0) as usize;
        if i >= 6 {
            return Err(GlError::InvalidEnum);
        }
        let e = eq.ok_or(GlError::InvalidValue)?;
        c.clip_plane(
            i,
            Vec4::new(e[0] as f32, e[1] as f32, e[2] as f32, e[3] as f32),
        )
    })
}

/// # Safety
/// `eq` must be null or point to writable storage for 4 doubles.
#[no_mangle]
pub unsafe extern "C" fn glGetClipPlane(plane: GLenum, eq: *mut GLdouble) {
    let v = outside("glGetClipPlane", |c| {
        let i = plane.wrapping_sub(GL_CLIP_PLANE0) as usize;
        if i >= 6 {
            return Err(GlError::InvalidEnum);
        }
        if eq.is_null() {
            return Err(GlError::InvalidValue);
        }
        Ok(Some(c.clip_planes[i]))
    });
    if let Some(v) = v {
        for k in 0..4 {
            // SAFETY: eq is non-null (checked above) and holds 4 doubles per the contract.
            unsafe { *eq.add(k) = v[k] as f64 };
        }
    }
}
