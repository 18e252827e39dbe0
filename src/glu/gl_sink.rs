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

const GL_CLIENT_PIXEL_STORE_BIT: u32 = 0x0000_0001;
const GL_UNPACK_SWAP_BYTES: u32 = 0x0CF0;
const GL_UNPACK_LSB_FIRST: u32 = 0x0CF1;
const GL_UNPACK_ROW_LENGTH: u32 = 0x0CF2;
const GL_UNPACK_SKIP_ROWS: u32 = 0x0CF3;
const GL_UNPACK_SKIP_PIXELS: u32 = 0x0CF4;
const GL_UNPACK_ALIGNMENT: u32 = 0x0CF5;

/// Saves the pixel unpack state (glPushClientAttrib, OpenGL 1.5 section 6.1.14) and sets the
/// one GLUT's bitmap fonts are stored in: no swapping, MSB first, tight rows, alignment 1.
pub fn push_unpack_state_for_bitmaps() {
    gl::glPushClientAttrib(GL_CLIENT_PIXEL_STORE_BIT);
    gl::glPixelStorei(GL_UNPACK_SWAP_BYTES, 0);
    gl::glPixelStorei(GL_UNPACK_LSB_FIRST, 0);
    gl::glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
    gl::glPixelStorei(GL_UNPACK_SKIP_ROWS, 0);
    gl::glPixelStorei(GL_UNPACK_SKIP_PIXELS, 0);
    gl::glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
}

/// Restores the state [`push_unpack_state_for_bitmaps`] saved.
pub fn pop_unpack_state() {
    gl::glPopClientAttrib();
}

/// `glBitmap` (section 3.7); `rows` holds the image (ceil(width / 8) bytes per row, `height`
/// rows), or nothing for a pure raster position move.
pub fn bitmap(
    width: i32,
    height: i32,
    xorig: f32,
    yorig: f32,
    xmove: f32,
    ymove: f32,
    rows: &[u8],
) {
    let needed = (width.max(0) as usize).div_ceil(8) * height.max(0) as usize;
    let ptr = if rows.is_empty() {
        std::ptr::null()
    } else if rows.len() >= needed {
        rows.as_ptr()
    } else {
        return;
    };
    // SAFETY: `rows` holds the image the unpack state set above describes, or is null.
    unsafe { gl::glBitmap(width, height, xorig, yorig, xmove, ymove, ptr) }
}
