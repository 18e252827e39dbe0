//! Rasterization state (OpenGL 1.5, chapter 3 and section 2.14.7).

use super::*;
use crate::core::types::{FrontFace, PolygonMode, ShadeModel};
use crate::core::GlError;
use crate::ffi::current::command;

#[no_mangle]
pub extern "C" fn glShadeModel(mode: GLenum) {
    command("glShadeModel", move |c| {
        c.raster.shade_model = match mode {
            GL_FLAT => ShadeModel::Flat,
            GL_SMOOTH => ShadeModel::Smooth,
            _ => return Err(GlError::InvalidEnum),
        };
        Ok(())
    })
}

#[no_mangle]
pub extern "C" fn glPolygonMode(face: GLenum, mode: GLenum) {
    command("glPolygonMode", move |c| {
        let face = face_from_gl(face).ok_or(GlError::InvalidEnum)?;
        let mode = PolygonMode::from_gl(mode).ok_or(GlError::InvalidEnum)?;
        if face.includes_front() {
            c.raster.polygon_mode_front = mode;
        }
        if face.includes_back() {
            c.raster.polygon_mode_back = mode;
        }
        Ok(())
    })
}

#[no_mangle]
pub extern "C" fn glCullFace(mode: GLenum) {
    command("glCullFace", move |c| {
        c.raster.cull_face = face_from_gl(mode).ok_or(GlError::InvalidEnum)?;
        Ok(())
    })
}

#[no_mangle]
pub extern "C" fn glFrontFace(mode: GLenum) {
    command("glFrontFace", move |c| {
        c.raster.front_face = match mode {
            GL_CCW => FrontFace::Ccw,
            GL_CW => FrontFace::Cw,
            _ => return Err(GlError::InvalidEnum),
        };
        Ok(())
    })
}

/// Point sizes and line widths above this are clamped (`GL_ALIASED_POINT_SIZE_RANGE`).
pub(crate) const MAX_POINT_SIZE: f32 = 255.0;
pub(crate) const MAX_LINE_WIDTH: f32 = 255.0;

#[no_mangle]
pub extern "C" fn glPointSize(size: GLfloat) {
    command("glPointSize", move |c| {
        if !(size > 0.0) {
            return Err(GlError::InvalidValue);
        }
        c.raster.point_size = size.min(MAX_POINT_SIZE);
        Ok(())
    })
}

#[no_mangle]
pub extern "C" fn glLineWidth(width: GLfloat) {
    command("glLineWidth", move |c| {
        if !(width > 0.0) {
            return Err(GlError::InvalidValue);
        }
        c.raster.line_width = width.min(MAX_LINE_WIDTH);
        Ok(())
    })
}
