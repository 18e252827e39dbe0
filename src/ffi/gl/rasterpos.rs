//! `glRasterPos`, `glBitmap`, `glRect` and the attribute stack entry points
//! (OpenGL 1.5, sections 2.9, 2.13, 3.7, 6.1.14).

use super::fog_blend::unpack_bits;
use super::*;
use crate::core::types::Primitive;
use crate::core::GlError;
use crate::ffi::current::{command, outside};
use glam::Vec4;

fn raster_pos(name: &str, p: [f32; 4]) {
    command(name, move |c| {
        c.raster_pos(Vec4::from_array(p));
        Ok(())
    })
}

macro_rules! raster_pos_fns {
    ($($n2:ident, $n3:ident, $n4:ident, $n2v:ident, $n3v:ident, $n4v:ident, $t:ty);* $(;)?) => {$(
        #[no_mangle]
        pub extern "C" fn $n2(x: $t, y: $t) { raster_pos(stringify!($n2), [x as f32, y as f32, 0.0, 1.0]) }
        #[no_mangle]
        pub extern "C" fn $n3(x: $t, y: $t, z: $t) { raster_pos(stringify!($n3), [x as f32, y as f32, z as f32, 1.0]) }
        #[no_mangle]
        pub extern "C" fn $n4(x: $t, y: $t, z: $t, w: $t) {
            raster_pos(stringify!($n4), [x as f32, y as f32, z as f32, w as f32])
        }
        /// # Safety
        /// `v` must be null or point to 2 values.
        #[no_mangle]
        pub unsafe extern "C" fn $n2v(v: *const $t) {
            // SAFETY: forwarded caller contract.
            match unsafe { crate::ffi::current::read_array::<$t, 2>(v) } {
                Some(a) => $n2(a[0], a[1]),
                None => outside(stringify!($n2v), |_| Err::<(), _>(GlError::InvalidValue)),
            }
        }
        /// # Safety
        /// `v` must be null or point to 3 values.
        #[no_mangle]
        pub unsafe extern "C" fn $n3v(v: *const $t) {
            // SAFETY: forwarded caller contract.
            match unsafe { crate::ffi::current::read_array::<$t, 3>(v) } {
                Some(a) => $n3(a[0], a[1], a[2]),
                None => outside(stringify!($n3v), |_| Err::<(), _>(GlError::InvalidValue)),
            }
        }
        /// # Safety
        /// `v` must be null or point to 4 values.
        #[no_mangle]
        pub unsafe extern "C" fn $n4v(v: *const $t) {
            // SAFETY: forwarded caller contract.
            match unsafe { crate::ffi::current::read_array::<$t, 4>(v) } {
                Some(a) => $n4(a[0], a[1], a[2], a[3]),
                None => outside(stringify!($n4v), |_| Err::<(), _>(GlError::InvalidValue)),
            }
        }
    )*};
}

raster_pos_fns!(
    glRasterPos2s, glRasterPos3s, glRasterPos4s, glRasterPos2sv, glRasterPos3sv, glRasterPos4sv, GLshort;
    glRasterPos2i, glRasterPos3i, glRasterPos4i, glRasterPos2iv, glRasterPos3iv, glRasterPos4iv, GLint;
    glRasterPos2f, glRasterPos3f, glRasterPos4f, glRasterPos2fv, glRasterPos3fv, glRasterPos4fv, GLfloat;
    glRasterPos2d, glRasterPos3d, glRasterPos4d, glRasterPos2dv, glRasterPos3dv, glRasterPos4dv, GLdouble;
);

/// `glBitmap`: the bitmap is unpacked now (a display list keeps the decoded bits).
///
/// # Safety
/// `bitmap` must be null or hold the image the unpack state describes.
#[no_mangle]
pub unsafe extern "C" fn glBitmap(
    width: GLsizei,
    height: GLsizei,
    xorig: GLfloat,
    yorig: GLfloat,
    xmove: GLfloat,
    ymove: GLfloat,
    bitmap: *const GLubyte,
) {
    let rows = outside("glBitmap", |c| {
        if width < 0 || height < 0 {
            return Err(GlError::InvalidValue);
        }
        if bitmap.is_null() || width == 0 || height == 0 {
            return Ok(Some(Vec::new()));
        }
        // SAFETY: forwarded caller contract.
        Ok(Some(unsafe {
            unpack_bits(bitmap, width as usize, height as usize, &c.unpack)
        }))
    });
    if let Some(rows) = rows {
        let (w, h) = (width.max(0) as usize, height.max(0) as usize);
        command("glBitmap", move |c| {
            c.bitmap(w, h, xorig, yorig, xmove, ymove, &rows);
            Ok(())
        })
    }
}

fn rect(name: &str, x1: f32, y1: f32, x2: f32, y2: f32) {
    outside(name, |c| {
        c.begin(Primitive::Polygon)?;
        c.vertex(Vec4::new(x1, y1, 0.0, 1.0));
        c.vertex(Vec4::new(x2, y1, 0.0, 1.0));
        c.vertex(Vec4::new(x2, y2, 0.0, 1.0));
        c.vertex(Vec4::new(x1, y2, 0.0, 1.0));
        c.end()
    })
}

macro_rules! rect_fns {
    ($($n:ident, $nv:ident, $t:ty);* $(;)?) => {$(
        /// `glRect`: a polygon (x1,y1), (x2,y1), (x2,y2), (x1,y2) at z = 0 (section 2.9).
        #[no_mangle]
        pub extern "C" fn $n(x1: $t, y1: $t, x2: $t, y2: $t) {
            rect(stringify!($n), x1 as f32, y1 as f32, x2 as f32, y2 as f32)
        }
        /// # Safety
        /// `v1` and `v2` must be null or point to 2 values each.
        #[no_mangle]
        pub unsafe extern "C" fn $nv(v1: *const $t, v2: *const $t) {
            // SAFETY: forwarded caller contract.
            let (a, b) = unsafe {
                (crate::ffi::current::read_array::<$t, 2>(v1), crate::ffi::current::read_array::<$t, 2>(v2))
            };
            match (a, b) {
                (Some(a), Some(b)) => $n(a[0], a[1], b[0], b[1]),
                _ => outside(stringify!($nv), |_| Err::<(), _>(GlError::InvalidValue)),
            }
        }
    )*};
}

rect_fns!(glRects, glRectsv, GLshort; glRecti, glRectiv, GLint; glRectf, glRectfv, GLfloat; glRectd, glRectdv, GLdouble);

/// `glPushAttrib` is compiled into display lists, as the spec says.
#[no_mangle]
pub extern "C" fn glPushAttrib(mask: GLbitfield) {
    command("glPushAttrib", move |c| c.push_attrib(mask))
}

#[no_mangle]
pub extern "C" fn glPopAttrib() {
    command("glPopAttrib", |c| c.pop_attrib())
}
