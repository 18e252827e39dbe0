//! The thin bridge from the pure GLU/GLUT generators to the library's own GL entry points
//! (`crate::ffi::gl`). Every GL call the GLU and GLUT subsets make goes through this file.

use super::sink::Sink;
use crate::ffi::gl;

/// Sends a generator's stream to GL as immediate-mode calls (OpenGL 1.5 section 2.6).
pub struct GlSink;

impl Sink for GlSink {
    fn begin(&mut self, mode: u32) {
        gl::glBegin(mode);
    }
    fn normal(&mut self, n: [f32; 3]) {
        gl::glNormal3f(n[0], n[1], n[2]);
    }
    fn texcoord(&mut self, t: [f32; 2]) {
        gl::glTexCoord2f(t[0], t[1]);
    }
    fn vertex(&mut self, v: [f32; 3]) {
        gl::glVertex3f(v[0], v[1], v[2]);
    }
    fn end(&mut self) {
        gl::glEnd();
    }
}

const GL_VIEWPORT: u32 = 0x0BA2;
const GL_CURRENT_NORMAL: u32 = 0x0B02;

pub fn mult_matrix_d(m: &[f64; 16]) {
    // SAFETY: `m` points to 16 readable doubles for the duration of the call.
    unsafe { gl::glMultMatrixd(m.as_ptr()) }
}

pub fn mult_matrix_f(m: &[f32; 16]) {
    // SAFETY: `m` points to 16 readable floats for the duration of the call.
    unsafe { gl::glMultMatrixf(m.as_ptr()) }
}

pub fn translate_d(x: f64, y: f64, z: f64) {
    gl::glTranslated(x, y, z);
}

pub fn translate_f(x: f32, y: f32, z: f32) {
    gl::glTranslatef(x, y, z);
}

pub fn scale_f(x: f32, y: f32, z: f32) {
    gl::glScalef(x, y, z);
}

pub fn ortho(l: f64, r: f64, b: f64, t: f64, n: f64, f: f64) {
    gl::glOrtho(l, r, b, t, n, f);
}

pub fn viewport(x: i32, y: i32, w: i32, h: i32) {
    gl::glViewport(x, y, w, h);
}

pub fn finish() {
    gl::glFinish();
}

/// The current viewport (x, y, width, height).
pub fn current_viewport() -> [i32; 4] {
    let mut v = [0i32; 4];
    // SAFETY: GL_VIEWPORT writes 4 integers into `v`, which has room for 4.
    unsafe { gl::glGetIntegerv(GL_VIEWPORT, v.as_mut_ptr()) };
    v
}

/// The current normal (section 2.7), so that shapes drawn from arrays in freeglut, which
/// leave it unchanged, can restore it after their immediate-mode replay.
pub fn current_normal() -> [f32; 3] {
    let mut n = [0f32; 4];
    // SAFETY: GL_CURRENT_NORMAL writes 3 floats into `n`, which has room for 4.
    unsafe { gl::glGetFloatv(GL_CURRENT_NORMAL, n.as_mut_ptr()) };
    [n[0], n[1], n[2]]
}

pub fn set_normal(n: [f32; 3]) {
    gl::glNormal3f(n[0], n[1], n[2]);
}
