//! The safe Rust core: GL state, the vertex pipeline and primitive assembly.
//!
//! Nothing in here knows about C: pointers, `GLenum` validation and error
//! reporting to the user live in [`crate::ffi`]. Every operation that can fail
//! returns a [`GlError`] and leaves state untouched when it does.

pub mod assemble;
pub mod attrib;
pub mod batch;
pub mod clip;
pub mod context;
pub mod cull;
pub mod dlist;
mod dlist_merge;
pub mod error;
pub mod light;
pub mod lighting;
pub mod matrix;
pub mod pipeline;
pub mod rasterpos;
mod record;
pub mod shared_vertices;
pub mod texture;
pub mod transform;
pub mod types;
pub mod window;

pub use context::Context;
pub use error::GlError;
