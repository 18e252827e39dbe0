//! Per-fragment operations and whole-framebuffer operations (OpenGL 1.5, chapter 4).

use super::*;
use crate::core::types::CompareFunc;
use crate::core::GlError;
use crate::ffi::current::command;
use glam::Vec4;

#[no_mangle]
pub extern "C" fn glDepthFunc(func: GLenum) {
    command("glDepthFunc", move |c| {
        c.fragment.depth_func = CompareFunc::from_gl(func).ok_or(GlError::InvalidEnum)?;
        Ok(())
    })
}

#[no_mangle]
pub extern "C" fn glDepthMask(flag: GLboolean) {
    command("glDepthMask", move |c| {
        c.fragment.depth_mask = flag != 0;
        Ok(())
    })
}

#[no_mangle]
pub extern "C" fn glClearDepth(depth: GLclampd) {
    command("glClearDepth", move |c| {
        c.fragment.clear_depth = depth.clamp(0.0, 1.0) as f32;
        Ok(())
    })
}

#[no_mangle]
pub extern "C" fn glClearColor(r: GLclampf, g: GLclampf, b: GLclampf, a: GLclampf) {
    command("glClearColor", move |c| {
        c.fragment.clear_color = Vec4::new(r, g, b, a).clamp(Vec4::ZERO, Vec4::ONE);
        Ok(())
    })
}

#[no_mangle]
pub extern "C" fn glColorMask(r: GLboolean, g: GLboolean, b: GLboolean, a: GLboolean) {
    command("glColorMask", move |c| {
        c.fragment.color_mask = [r != 0, g != 0, b != 0, a != 0];
        Ok(())
    })
}

/// `glClear`: colour and depth; stencil and accumulation bits are accepted (no such buffers are drawn).
#[no_mangle]
pub extern "C" fn glClear(mask: GLbitfield) {
    command("glClear", move |c| {
        let known =
            GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT | GL_ACCUM_BUFFER_BIT;
        if mask & !known != 0 {
            return Err(GlError::InvalidValue);
        }
        c.clear(
            mask & GL_COLOR_BUFFER_BIT != 0,
            mask & GL_DEPTH_BUFFER_BIT != 0,
        );
        Ok(())
    })
}
