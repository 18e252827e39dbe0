//! Texture objects: parameters, mipmap arrays and completeness (OpenGL 1.5,
//! sections 3.8.4, 3.8.10 "Texture Completeness" and 3.8.12 "Texture Objects").

use super::format::TexImage;
use glam::Vec4;

/// Largest texture dimension (`GL_MAX_TEXTURE_SIZE`).
pub const MAX_TEXTURE_SIZE: usize = 2048;
/// Number of mipmap levels a texture can have (`log2(MAX_TEXTURE_SIZE) + 1`).
pub const MAX_LEVELS: usize = 12;

/// Texture targets this implementation supports.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Target {
    Tex1D,
    Tex2D,
}

/// Image filters (`GL_NEAREST`, `GL_LINEAR`).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Filter {
    Nearest,
    Linear,
}

/// How levels are chosen and combined (section 3.8.8).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum MipFilter {
    /// Level-of-detail has no effect on the level: the base level is used.
    None,
    Nearest,
    Linear,
}

/// `GL_TEXTURE_MIN_FILTER` values.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum MinFilter {
    Nearest,
    Linear,
    NearestMipmapNearest,
    LinearMipmapNearest,
    NearestMipmapLinear,
    LinearMipmapLinear,
}

impl MinFilter {
    /// The filter applied within a level.
    pub fn image(self) -> Filter {
        match self {
            MinFilter::Nearest
            | MinFilter::NearestMipmapNearest
            | MinFilter::NearestMipmapLinear => Filter::Nearest,
            _ => Filter::Linear,
        }
    }

    /// The filter between levels.
    pub fn mip(self) -> MipFilter {
        match self {
            MinFilter::Nearest | MinFilter::Linear => MipFilter::None,
            MinFilter::NearestMipmapNearest | MinFilter::LinearMipmapNearest => MipFilter::Nearest,
            MinFilter::NearestMipmapLinear | MinFilter::LinearMipmapLinear => MipFilter::Linear,
        }
    }

    /// Whether the filter needs the mipmap levels (section 3.8.10).
    pub fn uses_mipmaps(self) -> bool {
        self.mip() != MipFilter::None
    }
}

/// Wrap modes (section 3.8.7).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Wrap {
    Repeat,
    Clamp,
    ClampToEdge,
    ClampToBorder,
    MirroredRepeat,
}

impl Wrap {
    /// The modes llvmpipe's 8-bit fixed-point sampler handles (`lp_is_simple_wrap_mode`).
    pub fn is_simple(self) -> bool {
        matches!(self, Wrap::Repeat | Wrap::ClampToEdge)
    }
}

/// Per-object texture parameters (`glTexParameter`, table 6.17), with their initial values.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TexParams {
    pub min_filter: MinFilter,
    pub mag_filter: Filter,
    pub wrap_s: Wrap,
    pub wrap_t: Wrap,
    pub wrap_r: Wrap,
    /// Clamped to [0, 1] when set.
    pub border_color: Vec4,
    pub priority: f32,
    pub min_lod: f32,
    pub max_lod: f32,
    pub base_level: i32,
    pub max_level: i32,
    pub generate_mipmap: bool,
}

impl Default for TexParams {
    fn default() -> Self {
        TexParams {
            min_filter: MinFilter::NearestMipmapLinear,
            mag_filter: Filter::Linear,
            wrap_s: Wrap::Repeat,
            wrap_t: Wrap::Repeat,
            wrap_r: Wrap::Repeat,
            border_color: Vec4::ZERO,
            priority: 1.0,
            min_lod: -1000.0,
            max_lod: 1000.0,
            base_level: 0,
            max_level: 1000,
            generate_mipmap: false,
        }
    }
}

/// A texture object (or one of the default textures, name 0).
#[derive(Clone, Debug, PartialEq)]
pub struct TextureObject {
    /// The target it was first bound to; `None` for a name from `glGenTextures` not yet bound.
    pub target: Option<Target>,
    pub params: TexParams,
    /// Mipmap levels 0 .. `MAX_LEVELS - 1`.
    pub levels: Vec<Option<TexImage>>,
}

impl TextureObject {
    pub fn new(target: Option<Target>) -> Self {
        TextureObject {
            target,
            params: TexParams::default(),
            levels: vec![None; MAX_LEVELS],
        }
    }

    pub fn level(&self, level: usize) -> Option<&TexImage> {
        self.levels.get(level).and_then(|l| l.as_ref())
    }

    /// The levels sampling uses, `(first, last)`, or `None` when the texture is
    /// not complete (section 3.8.10): texturing is then disabled for the unit.
    pub fn complete_range(&self) -> Option<(usize, usize)> {
        let p = &self.params;
        if p.base_level < 0 || p.base_level as usize >= MAX_LEVELS || p.max_level < p.base_level {
            return None;
        }
        let first = p.base_level as usize;
        let base = self.level(first)?;
        if base.width == 0 || base.height == 0 {
            return None;
        }
        if !p.min_filter.uses_mipmaps() {
            return Some((first, first));
        }
        let largest = base.width.max(base.height);
        let levels_below = largest.ilog2() as usize;
        let last = (first + levels_below)
            .min(p.max_level as usize)
            .min(MAX_LEVELS - 1);
        for l in first + 1..=last {
            let img = self.level(l)?;
            let k = l - first;
            if img.width != (base.width >> k).max(1)
                || img.height != (base.height >> k).max(1)
                || img.format.requested != base.format.requested
            {
                return None;
            }
        }
        Some((first, last))
    }
}
