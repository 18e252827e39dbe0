//! Enables, errors, strings, hints, flush and finish (OpenGL 1.5, sections 2.5, 5.6, 6.1).

use super::*;
use crate::core::GlError;
use crate::ffi::current::{command, outside, with_os};

#[no_mangle]
pub extern "C" fn glEnable(cap: GLenum) {
    command("glEnable", move |c| {
        c.set_enabled(cap_from_gl(cap).ok_or(GlError::InvalidEnum)?, true)
    })
}

#[no_mangle]
pub extern "C" fn glDisable(cap: GLenum) {
    command("glDisable", move |c| {
        c.set_enabled(cap_from_gl(cap).ok_or(GlError::InvalidEnum)?, false)
    })
}

#[no_mangle]
pub extern "C" fn glIsEnabled(cap: GLenum) -> GLboolean {
    let client = with_os("glIsEnabled", |os| {
        Ok(os.arrays.get(cap).map(|a| a.enabled as GLboolean))
    });
    if let Some(v) = client {
        return v;
    }
    outside("glIsEnabled", |c| {
        Ok(c.is_enabled(cap_from_gl(cap).ok_or(GlError::InvalidEnum)?) as GLboolean)
    })
}

/// `glGetError`: `GL_INVALID_OPERATION` itself between Begin/End, as the spec says.
#[no_mangle]
pub extern "C" fn glGetError() -> GLenum {
    with_os("glGetError", |os| {
        if os.gl.in_begin_end() {
            return Err(GlError::InvalidOperation);
        }
        Ok(os.gl.take_error().map_or(GL_NO_ERROR, |e| e.code()))
    })
}

/// The strings of `glGetString`.
pub(crate) const VENDOR: &[u8] = b"gl_lite\0";
pub(crate) const RENDERER: &[u8] = b"gl_lite software rasterizer\0";
pub(crate) const VERSION: &[u8] = b"1.2 gl_lite 0.1.0\0";
pub(crate) const EXTENSIONS: &[u8] =
    b"GL_EXT_bgra GL_EXT_rescale_normal GL_EXT_separate_specular_color\0";

#[no_mangle]
pub extern "C" fn glGetString(name: GLenum) -> *const GLubyte {
    let s: Option<&'static [u8]> = outside("glGetString", |_| {
        Ok(Some(match name {
            GL_VENDOR => VENDOR,
            GL_RENDERER => RENDERER,
            GL_VERSION => VERSION,
            GL_EXTENSIONS => EXTENSIONS,
            _ => return Err(GlError::InvalidEnum),
        }))
    });
    s.map_or(std::ptr::null(), |s| s.as_ptr())
}

#[no_mangle]
pub extern "C" fn glHint(target: GLenum, mode: GLenum) {
    command("glHint", move |c| {
        let known = matches!(
            target,
            GL_PERSPECTIVE_CORRECTION_HINT
                | GL_POINT_SMOOTH_HINT
                | GL_LINE_SMOOTH_HINT
                | GL_POLYGON_SMOOTH_HINT
                | GL_FOG_HINT
                | GL_GENERATE_MIPMAP_HINT
        );
        if !known || !matches!(mode, GL_DONT_CARE | GL_FASTEST | GL_NICEST) {
            return Err(GlError::InvalidEnum);
        }
        c.set_hint(target, mode);
        Ok(())
    })
}

/// `glFlush`: rendering is complete at every call here, and the client buffer
/// holds the image (`OsContext::copy_out`).
#[no_mangle]
pub extern "C" fn glFlush() {
    with_os("glFlush", |os| {
        if os.gl.in_begin_end() {
            return Err(GlError::InvalidOperation);
        }
        os.copy_out();
        Ok(())
    })
}

#[no_mangle]
pub extern "C" fn glFinish() {
    with_os("glFinish", |os| {
        if os.gl.in_begin_end() {
            return Err(GlError::InvalidOperation);
        }
        os.copy_out();
        Ok(())
    })
}
