//! The C ABI: `extern "C"` entry points with the standard OpenGL and OSMesa names.
//!
//! Each entry point is thin and mechanical: it finds the thread's current
//! context ([`current`]), converts pointers and `GLenum`s into core types
//! (rejecting bad ones with the GL error the spec names), and forwards into
//! [`crate::core`]. All `unsafe` of the crate lives in this layer, each block
//! with a `SAFETY:` line; panics are caught here and never cross into C.
//!
//! Set `GL_LITE_DEBUG=1` to print every GL error with the entry point that raised it.

pub mod current;
pub mod enums;
pub mod fork;
pub mod gl;
pub mod osmesa;
pub mod prefault;
pub mod procs;
pub mod types;
