//! Entry points of OpenGL 1.1 that this library does not implement: colour-index
//! mode, the accumulation and stencil buffers, logic ops, pixel transfer and
//! `glDrawPixels`/`glCopyPixels`, evaluators, selection and feedback.
//!
//! They are exported so that legacy programs link and run; each prints one line
//! naming itself the first time it is called (to stderr) and otherwise does
//! nothing. `glAccum` also raises `GL_INVALID_OPERATION`, as the spec does for a
//! context without an accumulation buffer; queries return 0. README.md lists them.

use super::*;
use crate::core::GlError;
use crate::ffi::current::with_ctx;
use std::sync::atomic::{AtomicBool, Ordering};

/// Prints the one-line notice for `name` once per process.
pub(crate) fn notice(flag: &AtomicBool, name: &str) {
    if !flag.swap(true, Ordering::Relaxed) {
        eprintln!("gl_lite: {name} is not implemented; the call is ignored");
    }
}

macro_rules! unsupported {
    ($($name:ident $(-> $ret:ty)?;)*) => {$(
        /// Not implemented: prints a notice once and does nothing.
        #[no_mangle]
        pub extern "C" fn $name() $(-> $ret)? {
            static ONCE: AtomicBool = AtomicBool::new(false);
            notice(&ONCE, stringify!($name));
            if stringify!($name) == "glAccum" {
                with_ctx("glAccum", |_| Err::<(), _>(GlError::InvalidOperation));
            }
            $(return <$ret>::default();)?
        }
    )*};
}

unsupported! {
    glIndexs;
    glIndexi;
    glIndexf;
    glIndexd;
    glIndexub;
    glIndexsv;
    glIndexiv;
    glIndexfv;
    glIndexdv;
    glIndexubv;
    glPixelTransferi;
    glPixelTransferf;
    glPixelMapuiv;
    glPixelMapusv;
    glPixelMapfv;
    glDrawPixels;
    glPixelZoom;
    glStencilFunc;
    glStencilOp;
    glLogicOp;
    glIndexMask;
    glStencilMask;
    glClearIndex;
    glClearStencil;
    glClearAccum;
    glAccum;
    glCopyPixels;
    glMap1f;
    glMap1d;
    glMap2f;
    glMap2d;
    glEvalCoord1f;
    glEvalCoord1d;
    glEvalCoord2f;
    glEvalCoord2d;
    glEvalCoord1fv;
    glEvalCoord1dv;
    glEvalCoord2fv;
    glEvalCoord2dv;
    glMapGrid1f;
    glMapGrid1d;
    glMapGrid2f;
    glMapGrid2d;
    glEvalMesh1;
    glEvalMesh2;
    glEvalPoint1;
    glEvalPoint2;
    glInitNames;
    glPopName;
    glPushName;
    glLoadName;
    glRenderMode -> GLint;
    glSelectBuffer;
    glFeedbackBuffer;
    glPassThrough;
    glGetPixelMapuiv;
    glGetPixelMapusv;
    glGetPixelMapfv;
    glGetMapiv;
    glGetMapfv;
    glGetMapdv;
    glGetPolygonStipple;
}

const GL_NONE: GLenum = 0;
const GL_FRONT_LEFT: GLenum = 0x0400;
const GL_AUX3: GLenum = 0x040C;

/// `glDrawBuffer`: the single colour buffer is always the one drawn; valid names are accepted.
#[no_mangle]
pub extern "C" fn glDrawBuffer(mode: GLenum) {
    crate::ffi::current::outside("glDrawBuffer", |_| {
        if mode == GL_NONE || (GL_FRONT_LEFT..=GL_AUX3).contains(&mode) {
            Ok(())
        } else {
            Err(GlError::InvalidEnum)
        }
    })
}

/// `glReadBuffer`: reads always come from the single colour buffer.
#[no_mangle]
pub extern "C" fn glReadBuffer(mode: GLenum) {
    crate::ffi::current::outside("glReadBuffer", |_| {
        if (GL_FRONT_LEFT..=GL_AUX3).contains(&mode) {
            Ok(())
        } else {
            Err(GlError::InvalidEnum)
        }
    })
}
