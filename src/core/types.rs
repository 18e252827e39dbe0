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
    /// Maps `GL_NEVER` (0x0200) .. `GL_ALWAYS` (0x0207).
    pub fn from_gl(v: u32) -> Option<Self> {
        use CompareFunc::*;
        let all = [
            Never,
            Less,
            Equal,
            LessEqual,
            Greater,
            NotEqual,
            GreaterEqual,
            Always,
        ];
        v.checked_sub(0x0200)
            .and_then(|i| all.get(i as usize).copied())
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
