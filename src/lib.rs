//! gl_lite: a software implementation of the OpenGL 1.x fixed-function pipeline,
//! centred on lighting (OpenGL 1.5, section 2.14), with an OSMesa-compatible
//! offscreen context, exported through a C ABI.
//!
//! Layers, upstream to downstream (a module may call downstream, never back up):
//! - [`ffi`]: the `extern "C"` entry points. Converts pointers and enums, records GL
//!   errors, forwards into the core. All `unsafe` lives here.
//! - [`core`]: safe Rust. State ([`core::context`]), vertex batches, transform and
//!   lighting ([`core::light`], [`core::lighting`]), primitive assembly and clipping
//!   ([`core::assemble`], [`core::clip`]).
//! - [`raster`]: triangle, line and point rasterization into a [`raster::framebuffer`].
//! - [`glu`], [`glut`]: GLU and GLUT subsets built on the GL entry points.

// NaN-aware comparisons are deliberate throughout: `!(x >= 0.0)` is true for NaN,
// and `x.max(0.0).min(1.0)` maps NaN to 0 where `clamp` would keep it.
#![allow(clippy::neg_cmp_op_on_partial_ord, clippy::manual_clamp)]

pub mod core;
pub mod ffi;
pub mod glu;
pub mod glut;
pub mod raster;
