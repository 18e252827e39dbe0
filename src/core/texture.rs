//! Texture objects, images and sampling (OpenGL 1.5, section 3.8).
//! (Being written: see the texture helper's task.)

/// All texture state of a context.
#[derive(Debug, Default)]
pub struct TextureState {}
