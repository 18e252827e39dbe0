//! GLU subset (GLU 1.3): quadrics ([`quadric`]), matrix utilities ([`project`]), error
//! strings ([`error`]), exported with the standard C names by [`exports`], and the polygon
//! tessellator ([`tess`]), exported by [`exports_tess`].
//!
//! The generators are pure safe Rust that emit into a [`sink::Sink`]; the exported
//! functions drive them with [`gl_sink::GlSink`], which calls this library's GL entry
//! points. Quadric tessellation order, normals and winding follow the SGI sample
//! implementation used by Mesa's libGLU, so programs render the same as with Mesa's libGLU.
//! The polygon tessellator is this library's own method (see [`tess`]): its triangles differ
//! from libGLU's but cover the same region.

#![allow(non_snake_case)]

pub mod error;
pub mod exports;
pub mod exports_tess;
pub mod gl_sink;
#[cfg(test)]
pub(crate) mod mesh_check;
pub mod project;
pub mod quadric;
pub mod sink;
pub mod tess;
