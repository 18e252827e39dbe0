//! The OpenGL entry points, one file per area of the spec.

pub mod arrays;
pub mod fog_blend;
pub mod fragment;
pub mod get;
pub mod light;
pub mod lists;
pub mod matrix;
pub mod pixels;
pub mod raster;
pub mod rasterpos;
pub mod state;
pub mod texture;
pub mod unsupported;
pub mod vertex;

pub use arrays::*;
pub use fog_blend::*;
pub use fragment::*;
pub use get::*;
pub use light::*;
pub use lists::*;
pub use matrix::*;
pub use pixels::*;
pub use raster::*;
pub use rasterpos::*;
pub use state::*;
pub use texture::*;
pub use unsupported::*;
pub use vertex::*;

pub use super::types::*;

use super::enums::*;
use crate::core::context::Cap;
use crate::core::types::Face;

/// Decodes a `glEnable` capability.
pub(crate) fn cap_from_gl(cap: GLenum) -> Option<Cap> {
    Some(match cap {
        GL_LIGHTING => Cap::Lighting,
        c if (GL_LIGHT0..GL_LIGHT0 + 8).contains(&c) => Cap::Light((c - GL_LIGHT0) as usize),
        GL_NORMALIZE => Cap::Normalize,
        GL_RESCALE_NORMAL => Cap::RescaleNormal,
        GL_COLOR_MATERIAL => Cap::ColorMaterial,
        GL_DEPTH_TEST => Cap::DepthTest,
        GL_CULL_FACE => Cap::CullFace,
        c if (GL_CLIP_PLANE0..GL_CLIP_PLANE0 + 6).contains(&c) => {
            Cap::ClipPlane((c - GL_CLIP_PLANE0) as usize)
        }
        GL_POINT_SMOOTH
        | GL_LINE_SMOOTH
        | GL_LINE_STIPPLE
        | GL_POLYGON_SMOOTH
        | GL_POLYGON_STIPPLE
        | GL_FOG
        | GL_STENCIL_TEST
        | GL_ALPHA_TEST
        | GL_DITHER
        | GL_BLEND
        | GL_INDEX_LOGIC_OP
        | GL_COLOR_LOGIC_OP
        | GL_SCISSOR_TEST
        | GL_AUTO_NORMAL
        | GL_TEXTURE_1D
        | GL_TEXTURE_2D
        | GL_TEXTURE_3D
        | GL_POLYGON_OFFSET_POINT
        | GL_POLYGON_OFFSET_LINE
        | GL_POLYGON_OFFSET_FILL
        | GL_MULTISAMPLE => Cap::Other(cap),
        c if (GL_TEXTURE_GEN_S..=GL_TEXTURE_GEN_Q).contains(&c) => Cap::Other(c),
        c if (GL_MAP1_COLOR_4..=GL_MAP1_VERTEX_4).contains(&c) => Cap::Other(c),
        c if (GL_MAP2_COLOR_4..=GL_MAP2_VERTEX_4).contains(&c) => Cap::Other(c),
        _ => return None,
    })
}

/// Decodes a face selector.
pub(crate) fn face_from_gl(face: GLenum) -> Option<Face> {
    match face {
        GL_FRONT => Some(Face::Front),
        GL_BACK => Some(Face::Back),
        GL_FRONT_AND_BACK => Some(Face::FrontAndBack),
        _ => None,
    }
}

pub(crate) fn face_to_gl(face: Face) -> GLenum {
    match face {
        Face::Front => GL_FRONT,
        Face::Back => GL_BACK,
        Face::FrontAndBack => GL_FRONT_AND_BACK,
    }
}

/// Signed integer to float colour/normal conversion of OpenGL 1.5, table 2.9: `(2c + 1) / (2^b - 1)`.
pub(crate) trait ToUnitFloat: Copy {
    fn unit(self) -> f32;
}

impl ToUnitFloat for i8 {
    fn unit(self) -> f32 {
        (2.0 * self as f32 + 1.0) / 255.0
    }
}
impl ToUnitFloat for i16 {
    fn unit(self) -> f32 {
        (2.0 * self as f32 + 1.0) / 65535.0
    }
}
impl ToUnitFloat for i32 {
    fn unit(self) -> f32 {
        ((2.0 * self as f64 + 1.0) / 4294967295.0) as f32
    }
}
impl ToUnitFloat for u8 {
    fn unit(self) -> f32 {
        self as f32 / 255.0
    }
}
impl ToUnitFloat for u16 {
    fn unit(self) -> f32 {
        self as f32 / 65535.0
    }
}
impl ToUnitFloat for u32 {
    fn unit(self) -> f32 {
        (self as f64 / 4294967295.0) as f32
    }
}
impl ToUnitFloat for f32 {
    fn unit(self) -> f32 {
        self
    }
}
impl ToUnitFloat for f64 {
    fn unit(self) -> f32 {
        self as f32
    }
}
