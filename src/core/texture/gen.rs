//! Texture coordinate generation (OpenGL 1.5, section 2.11.4 "Generating Texture
//! Coordinates"; numbered 2.10.4 in some editions).

use glam::{Mat4, Vec3, Vec4};

/// `GL_TEXTURE_GEN_MODE` values.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum GenMode {
    ObjectLinear,
    EyeLinear,
    SphereMap,
    /// `GL_REFLECTION_MAP` (OpenGL 1.3).
    ReflectionMap,
    /// `GL_NORMAL_MAP` (OpenGL 1.3).
    NormalMap,
}

/// Generation state of one coordinate (s, t, r or q).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct GenCoord {
    pub mode: GenMode,
    pub object_plane: Vec4,
    /// Stored in eye coordinates (transformed by the inverse modelview when set).
    pub eye_plane: Vec4,
}

/// Texture coordinate generation state for s, t, r and q (the enables are `glEnable` capabilities).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TexGen {
    pub coords: [GenCoord; 4],
}

impl Default for TexGen {
    fn default() -> Self {
        let plane = |i: usize| {
            let mut p = Vec4::ZERO;
            if i < 2 {
                p[i] = 1.0;
            }
            p
        };
        TexGen {
            coords: std::array::from_fn(|i| GenCoord {
                mode: GenMode::EyeLinear,
                object_plane: plane(i),
                eye_plane: plane(i),
            }),
        }
    }
}

/// The eye-space plane of `plane` given in object coordinates under `modelview`:
/// `p_eye = p M^-1` (a row vector times the matrix).
pub fn eye_plane(plane: Vec4, modelview: &Mat4) -> Vec4 {
    let inv = crate::core::matrix::inverse_or_identity(modelview);
    inv.transpose() * plane
}

/// The sphere-map reflection vector `r = u - 2 n (n·u)` and `m = 2 sqrt(rx² + ry² + (rz + 1)²)`.
fn reflection(eye: Vec4, eye_normal: Vec3) -> Vec3 {
    let u = eye.truncate().normalize_or_zero();
    u - 2.0 * eye_normal * eye_normal.dot(u)
}

impl TexGen {
    /// The texture coordinates of a vertex: each enabled coordinate is generated
    /// from the object-space position `obj`, eye-space position `eye` and eye-space
    /// normal `eye_normal` (normalized as the lighting pipeline has it); disabled
    /// ones keep the vertex's `current` value.
    pub fn generate(
        &self,
        obj: Vec4,
        eye: Vec4,
        eye_normal: Vec3,
        current: Vec4,
        enabled: [bool; 4],
    ) -> Vec4 {
        let mut out = current;
        let mut refl: Option<Vec3> = None;
        for (i, g) in self.coords.iter().enumerate() {
            if !enabled[i] {
                continue;
            }
            out[i] = match g.mode {
                GenMode::ObjectLinear => g.object_plane.dot(obj),
                GenMode::EyeLinear => g.eye_plane.dot(eye),
                GenMode::SphereMap => {
                    let r = *refl.get_or_insert_with(|| reflection(eye, eye_normal));
                    let m = 2.0 * (r.x * r.x + r.y * r.y + (r.z + 1.0) * (r.z + 1.0)).sqrt();
                    let v = if i == 0 { r.x } else { r.y };
                    if m == 0.0 {
                        0.5
                    } else {
                        v / m + 0.5
                    }
                }
                GenMode::ReflectionMap => {
                    let r = *refl.get_or_insert_with(|| reflection(eye, eye_normal));
                    r[i.min(2)]
                }
                GenMode::NormalMap => eye_normal[i.min(2)],
            };
        }
        out
    }
}
