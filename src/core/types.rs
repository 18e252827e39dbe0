//! Plain enums for the GL state the core models. The C layer maps `GLenum`s onto
//! these (rejecting unknown values with `GL_INVALID_ENUM`) and back for queries.

/// The ten primitive types of `glBegin` (OpenGL 1.5, section 2.6.1).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Primitive {
    Points,
    Lines,
    LineLoop,
    LineStrip,
    Triangles,
    TriangleStrip,
    TriangleFan,
    Quads,
    QuadStrip,
    Polygon,
}

impl Primitive {
    pub const ALL: [Primitive; 10] = [
        Primitive::Points,
        Primitive::Lines,
        Primitive::LineLoop,
        Primitive::LineStrip,
        Primitive::Triangles,
        Primitive::TriangleStrip,
        Primitive::TriangleFan,
        Primitive::Quads,
        Primitive::QuadStrip,
        Primitive::Polygon,
    ];

    /// The GL enum value (`GL_POINTS` = 0 .. `GL_POLYGON` = 9).
    pub fn from_gl(v: u32) -> Option<Self> {
        Self::ALL.get(v as usize).copied()
    }
}

/// A polygon face selector (`GL_FRONT`, `GL_BACK`, `GL_FRONT_AND_BACK`).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Face {
    Front,
    Back,
    FrontAndBack,
}

impl Face {
    pub fn includes_front(self) -> bool {
        matches!(self, Face::Front | Face::FrontAndBack)
    }
    pub fn includes_back(self) -> bool {
        matches!(self, Face::Back | Face::FrontAndBack)
    }
}

/// Depth (and alpha) comparison functions (section 4.1.5).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum CompareFunc {
    Never,
    Less,
    Equal,
    LessEqual,
    Greater,
    NotEqual,
    GreaterEqual,
    Always,
}

impl CompareFunc {
    /// Every function, in the order of their GL values.
    pub const ALL: [CompareFunc; 8] = [
        CompareFunc::Never,
        CompareFunc::Less,
        CompareFunc::Equal,
        CompareFunc::LessEqual,
        CompareFunc::Greater,
        CompareFunc::NotEqual,
        CompareFunc::GreaterEqual,
        CompareFunc::Always,
    ];

    /// Maps `GL_NEVER` (0x0200) .. `GL_ALWAYS` (0x0207).
    pub fn from_gl(v: u32) -> Option<Self> {
        v.checked_sub(0x0200)
            .and_then(|i| Self::ALL.get(i as usize).copied())
    }

    pub fn to_gl(self) -> u32 {
        0x0200 + self as u32
    }

    #[inline]
    pub fn test<T: PartialOrd>(self, incoming: T, stored: T) -> bool {
        match self {
            CompareFunc::Never => false,
            CompareFunc::Less => incoming < stored,
            CompareFunc::Equal => incoming == stored,
            CompareFunc::LessEqual => incoming <= stored,
            CompareFunc::Greater => incoming > stored,
            CompareFunc::NotEqual => incoming != stored,
            CompareFunc::GreaterEqual => incoming >= stored,
            CompareFunc::Always => true,
        }
    }
}

/// `glShadeModel` (section 2.14.7).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ShadeModel {
    Flat,
    Smooth,
}

/// `glPolygonMode` (section 3.5.4).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum PolygonMode {
    Point,
    Line,
    Fill,
}

impl PolygonMode {
    pub fn from_gl(v: u32) -> Option<Self> {
        match v {
            0x1B00 => Some(PolygonMode::Point),
            0x1B01 => Some(PolygonMode::Line),
            0x1B02 => Some(PolygonMode::Fill),
            _ => None,
        }
    }
    pub fn to_gl(self) -> u32 {
        match self {
            PolygonMode::Point => 0x1B00,
            PolygonMode::Line => 0x1B01,
            PolygonMode::Fill => 0x1B02,
        }
    }
}

/// `glFrontFace` orientation.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum FrontFace {
    Ccw,
    Cw,
}

/// Which material properties track the current colour (`glColorMaterial`, section 2.14.3).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ColorMaterialMode {
    Emission,
    Ambient,
    Diffuse,
    Specular,
    AmbientAndDiffuse,
}

impl ColorMaterialMode {
    pub fn from_gl(v: u32) -> Option<Self> {
        match v {
            0x1600 => Some(ColorMaterialMode::Emission),
            0x1200 => Some(ColorMaterialMode::Ambient),
            0x1201 => Some(ColorMaterialMode::Diffuse),
            0x1202 => Some(ColorMaterialMode::Specular),
            0x1602 => Some(ColorMaterialMode::AmbientAndDiffuse),
            _ => None,
        }
    }
    pub fn to_gl(self) -> u32 {
        match self {
            ColorMaterialMode::Emission => 0x1600,
            ColorMaterialMode::Ambient => 0x1200,
            ColorMaterialMode::Diffuse => 0x1201,
            ColorMaterialMode::Specular => 0x1202,
            ColorMaterialMode::AmbientAndDiffuse => 0x1602,
        }
    }
}

/// Blend factors of `glBlendFunc` (OpenGL 1.5, section 4.1.8, table 4.2).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum BlendFactor {
    Zero,
    One,
    SrcColor,
    OneMinusSrcColor,
    DstColor,
    OneMinusDstColor,
    SrcAlpha,
    OneMinusSrcAlpha,
    DstAlpha,
    OneMinusDstAlpha,
    SrcAlphaSaturate,
    ConstantColor,
    OneMinusConstantColor,
    ConstantAlpha,
    OneMinusConstantAlpha,
}

impl BlendFactor {
    const TABLE: [(u32, BlendFactor); 15] = [
        (0, BlendFactor::Zero),
        (1, BlendFactor::One),
        (0x0300, BlendFactor::SrcColor),
        (0x0301, BlendFactor::OneMinusSrcColor),
        (0x0302, BlendFactor::SrcAlpha),
        (0x0303, BlendFactor::OneMinusSrcAlpha),
        (0x0304, BlendFactor::DstAlpha),
        (0x0305, BlendFactor::OneMinusDstAlpha),
        (0x0306, BlendFactor::DstColor),
        (0x0307, BlendFactor::OneMinusDstColor),
        (0x0308, BlendFactor::SrcAlphaSaturate),
        (0x8001, BlendFactor::ConstantColor),
        (0x8002, BlendFactor::OneMinusConstantColor),
        (0x8003, BlendFactor::ConstantAlpha),
        (0x8004, BlendFactor::OneMinusConstantAlpha),
    ];

    pub fn from_gl(v: u32) -> Option<Self> {
        Self::TABLE.iter().find(|e| e.0 == v).map(|e| e.1)
    }

    pub fn to_gl(self) -> u32 {
        Self::TABLE.iter().find(|e| e.1 == self).map_or(0, |e| e.0)
    }
}

/// `glBlendEquation` modes (section 4.1.8).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum BlendEquation {
    Add,
    Subtract,
    ReverseSubtract,
    Min,
    Max,
}

impl BlendEquation {
    pub fn from_gl(v: u32) -> Option<Self> {
        Some(match v {
            0x8006 => BlendEquation::Add,
            0x800A => BlendEquation::Subtract,
            0x800B => BlendEquation::ReverseSubtract,
            0x8007 => BlendEquation::Min,
            0x8008 => BlendEquation::Max,
            _ => return None,
        })
    }

    pub fn to_gl(self) -> u32 {
        match self {
            BlendEquation::Add => 0x8006,
            BlendEquation::Subtract => 0x800A,
            BlendEquation::ReverseSubtract => 0x800B,
            BlendEquation::Min => 0x8007,
            BlendEquation::Max => 0x8008,
        }
    }
}

/// `GL_FOG_MODE` (section 3.10).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum FogMode {
    Linear,
    Exp,
    Exp2,
}

impl FogMode {
    pub fn from_gl(v: u32) -> Option<Self> {
        Some(match v {
            0x2601 => FogMode::Linear,
            0x0800 => FogMode::Exp,
            0x0801 => FogMode::Exp2,
            _ => return None,
        })
    }

    pub fn to_gl(self) -> u32 {
        match self {
            FogMode::Linear => 0x2601,
            FogMode::Exp => 0x0800,
            FogMode::Exp2 => 0x0801,
        }
    }
}
