//! GLU subset (GLU 1.3): quadrics ([`quadric`]), matrix utilities ([`project`]) and error
//! strings ([`error`]), exported with the standard C names by [`exports`].
//!
//! The generators are pure safe Rust that emit into a [`sink::Sink`]; the exported
//! functions drive them with [`gl_sink::GlSink`], which calls this library's GL entry
//! points. Tessellation order, normals and winding follow the SGI sample implementation
//! used by Mesa's libGLU, so programs render the same as with Mesa's libGLU.

#![allow(non_snake_case)]

pub mod error;
pub mod exports;
pub mod gl_sink;
#[cfg(test)]
pub(crate) mod mesh_check;
pub mod project;
pub mod quadric;
pub mod sink;
pub mod tess;
