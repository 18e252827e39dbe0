//! Light sources, materials and the lighting model: the state of OpenGL 1.5,
//! section 2.14.1 (table 2.10 gives the defaults used here).
//!
//! Setting a parameter does no lighting work: it stores the value (already
//! transformed to eye coordinates where the spec says so) and the compiled
//! lighting routine in [`crate::core::lighting`] is rebuilt at the next draw.

use super::error::{GlError, GlResult};
use super::types::{ColorMaterialMode, Face};
use glam::{Mat4, Vec3, Vec4};

/// Number of light sources (`GL_MAX_LIGHTS`).
pub const MAX_LIGHTS: usize = 8;

/// One light source, in eye coordinates.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Light {
    pub enabled: bool,
    pub ambient: Vec4,
    pub diffuse: Vec4,
    pub specular: Vec4,
    /// Eye-space position; `w == 0` is a directional light.
    pub position: Vec4,
    /// Eye-space spot direction (not normalized; normalized when lighting is compiled).
    pub spot_direction: Vec3,
    pub spot_exponent: f32,
    pub spot_cutoff: f32,
    pub constant_attenuation: f32,
    pub linear_attenuation: f32,
    pub quadratic_attenuation: f32,
}

impl Light {
    /// Defaults of table 2.10: light 0 is white in diffuse and specular, others black.
    pub fn new(index: usize) -> Self {
        let white = if index == 0 {
            Vec4::ONE
        } else {
            Vec4::new(0.0, 0.0, 0.0, 1.0)
        };
        Light {
            enabled: false,
            ambient: Vec4::new(0.0, 0.0, 0.0, 1.0),
            diffuse: white,
            specular: white,
            position: Vec4::new(0.0, 0.0, 1.0, 0.0),
            spot_direction: Vec3::new(0.0, 0.0, -1.0),
            spot_exponent: 0.0,
            spot_cutoff: 180.0,
            constant_attenuation: 1.0,
            linear_attenuation: 0.0,
            quadratic_attenuation: 0.0,
        }
    }
}

/// A `glLight` parameter with its value, validated by [`Light::set`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum LightParam {
    Ambient(Vec4),
    Diffuse(Vec4),
    Specular(Vec4),
    /// Object-space position; transformed by the modelview at call time.
    Position(Vec4),
    /// Object-space direction; transformed by the modelview's upper 3x3 at call time.
    SpotDirection(Vec3),
    SpotExponent(f32),
    SpotCutoff(f32),
    ConstantAttenuation(f32),
    LinearAttenuation(f32),
    QuadraticAttenuation(f32),
}

impl Light {
    /// `glLight*` (section 2.14.2): range checks raise `GL_INVALID_VALUE` and change nothing.
    pub fn set(&mut self, param: LightParam, modelview: &Mat4) -> GlResult {
        match param {
            LightParam::Ambient(c) => self.ambient = c,
            LightParam::Diffuse(c) => self.diffuse = c,
            LightParam::Specular(c) => self.specular = c,
            LightParam::Position(p) => self.position = *modelview * p,
            LightParam::SpotDirection(d) => {
                self.spot_direction = glam::Mat3::from_mat4(*modelview) * d;
            }
            LightParam::SpotExponent(e) => {
                if !(0.0..=128.0).contains(&e) {
                    return Err(GlError::InvalidValue);
                }
                self.spot_exponent = e;
            }
            LightParam::SpotCutoff(c) => {
                if !((0.0..=90.0).contains(&c) || c == 180.0) {
                    return Err(GlError::InvalidValue);
                }
                self.spot_cutoff = c;
            }
            LightParam::ConstantAttenuation(a) => {
                if !(a >= 0.0) {
                    return Err(GlError::InvalidValue);
                }
                self.constant_attenuation = a;
            }
            LightParam::LinearAttenuation(a) => {
                if !(a >= 0.0) {
                    return Err(GlError::InvalidValue);
                }
                self.linear_attenuation = a;
            }
            LightParam::QuadraticAttenuation(a) => {
                if !(a >= 0.0) {
                    return Err(GlError::InvalidValue);
                }
                self.quadratic_attenuation = a;
            }
        }
        Ok(())
    }
}

/// Material properties of one face.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Material {
    pub ambient: Vec4,
    pub diffuse: Vec4,
    pub specular: Vec4,
    pub emission: Vec4,
    pub shininess: f32,
}

impl Default for Material {
    /// Defaults of table 2.10.
    fn default() -> Self {
        Material {
            ambient: Vec4::new(0.2, 0.2, 0.2, 1.0),
            diffuse: Vec4::new(0.8, 0.8, 0.8, 1.0),
            specular: Vec4::new(0.0, 0.0, 0.0, 1.0),
            emission: Vec4::new(0.0, 0.0, 0.0, 1.0),
            shininess: 0.0,
        }
    }
}

/// A `glMaterial` parameter with its value.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum MaterialParam {
    Ambient(Vec4),
    Diffuse(Vec4),
    Specular(Vec4),
    Emission(Vec4),
    Shininess(f32),
    AmbientAndDiffuse(Vec4),
}

impl MaterialParam {
    /// Range check of section 2.14.2: shininess in [0, 128].
    pub fn validate(&self) -> GlResult {
        if let MaterialParam::Shininess(s) = *self {
            if !(0.0..=128.0).contains(&s) {
                return Err(GlError::InvalidValue);
            }
        }
        Ok(())
    }
}

impl Material {
    pub fn apply(&mut self, param: MaterialParam) {
        match param {
            MaterialParam::Ambient(c) => self.ambient = c,
            MaterialParam::Diffuse(c) => self.diffuse = c,
            MaterialParam::Specular(c) => self.specular = c,
            MaterialParam::Emission(c) => self.emission = c,
            MaterialParam::Shininess(s) => self.shininess = s,
            MaterialParam::AmbientAndDiffuse(c) => {
                self.ambient = c;
                self.diffuse = c;
            }
        }
    }

    /// The current colour replacing the properties that `glColorMaterial` tracks.
    pub fn apply_color(&mut self, mode: ColorMaterialMode, color: Vec4) {
        match mode {
            ColorMaterialMode::Emission => self.emission = color,
            ColorMaterialMode::Ambient => self.ambient = color,
            ColorMaterialMode::Diffuse => self.diffuse = color,
            ColorMaterialMode::Specular => self.specular = color,
            ColorMaterialMode::AmbientAndDiffuse => {
                self.ambient = color;
                self.diffuse = color;
            }
        }
    }
}

/// Front and back materials.
#[derive(Clone, Copy, Debug, PartialEq, Default)]
pub struct Materials {
    pub front: Material,
    pub back: Material,
}

impl Materials {
    pub fn apply(&mut self, face: Face, param: MaterialParam) {
        if face.includes_front() {
            self.front.apply(param);
        }
        if face.includes_back() {
            self.back.apply(param);
        }
    }

    pub fn apply_color(&mut self, face: Face, mode: ColorMaterialMode, color: Vec4) {
        if face.includes_front() {
            self.front.apply_color(mode, color);
        }
        if face.includes_back() {
            self.back.apply_color(mode, color);
        }
    }
}

/// `glLightModel` state (section 2.14.1, table 2.11).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LightModel {
    pub ambient: Vec4,
    pub local_viewer: bool,
    pub two_side: bool,
    pub separate_specular: bool,
}

impl Default for LightModel {
    fn default() -> Self {
        LightModel {
            ambient: Vec4::new(0.2, 0.2, 0.2, 1.0),
            local_viewer: false,
            two_side: false,
            separate_specular: false,
        }
    }
}

/// `glColorMaterial` state (section 2.14.3).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ColorMaterial {
    pub enabled: bool,
    pub face: Face,
    pub mode: ColorMaterialMode,
}

impl Default for ColorMaterial {
    fn default() -> Self {
        ColorMaterial {
            enabled: false,
            face: Face::FrontAndBack,
            mode: ColorMaterialMode::AmbientAndDiffuse,
        }
    }
}

/// All lighting state: what [`crate::core::lighting`] compiles from.
#[derive(Clone, Debug, PartialEq)]
pub struct LightingState {
    pub enabled: bool,
    pub lights: [Light; MAX_LIGHTS],
    pub materials: Materials,
    pub model: LightModel,
    pub color_material: ColorMaterial,
}

impl Default for LightingState {
    fn default() -> Self {
        LightingState {
            enabled: false,
            lights: std::array::from_fn(Light::new),
            materials: Materials::default(),
            model: LightModel::default(),
            color_material: ColorMaterial::default(),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn light_zero_is_white_others_black() {
        assert_eq!(Light::new(0).diffuse, Vec4::ONE);
        assert_eq!(Light::new(0).specular, Vec4::ONE);
        assert_eq!(Light::new(3).diffuse, Vec4::new(0.0, 0.0, 0.0, 1.0));
    }

    #[test]
    fn cutoff_out_of_range_is_invalid_value_and_keeps_state() {
        let mut l = Light::new(0);
        assert_eq!(
            l.set(LightParam::SpotCutoff(91.0), &Mat4::IDENTITY),
            Err(GlError::InvalidValue)
        );
        assert_eq!(l.spot_cutoff, 180.0);
        assert!(l.set(LightParam::SpotCutoff(90.0), &Mat4::IDENTITY).is_ok());
    }

    #[test]
    fn nan_attenuation_is_rejected() {
        let mut l = Light::new(1);
        assert!(l
            .set(LightParam::LinearAttenuation(f32::NAN), &Mat4::IDENTITY)
            .is_err());
        assert!(l
            .set(LightParam::LinearAttenuation(-1.0), &Mat4::IDENTITY)
            .is_err());
    }

    #[test]
    fn position_is_transformed_by_modelview_at_call_time() {
        let mut l = Light::new(0);
        let mv = Mat4::from_translation(Vec3::new(1.0, 2.0, 3.0));
        l.set(LightParam::Position(Vec4::new(0.0, 0.0, 0.0, 1.0)), &mv)
            .unwrap();
        assert_eq!(l.position, Vec4::new(1.0, 2.0, 3.0, 1.0));
        l.set(LightParam::SpotDirection(Vec3::new(0.0, 0.0, -1.0)), &mv)
            .unwrap();
        assert_eq!(l.spot_direction, Vec3::new(0.0, 0.0, -1.0));
    }
}
