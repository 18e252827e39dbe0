//! The reference lighting equation, every term for every enabled light
//! (OpenGL 1.5, section 2.14.1, equation 2.5 and its two-colour form 2.6-2.7).
//!
//! ```text
//! c = e_cm + a_cm * a_cs
//!   + sum_i att_i * spot_i * [ a_cm * a_cli + (n . VP_i) d_cm * d_cli + f_i (n . h_i)^s_rm s_cm * s_cli ]
//! ```
//! with `.` clamped at zero, `f_i = 1` where `n . VP_i > 0`, `h_i = VP_i + (0,0,1)` for an
//! infinite viewer and `VP_i + VP_e` (unit) for a local one. Mesa details followed: spot
//! applies to directional lights too; attenuation only to positional ones; the light's
//! ambient term is scaled by attenuation and spot.

use super::{
    attenuation, clamp01, cos_cutoff, normalize_or_zero, spec_power, spot_factor, to_light,
    LitColor,
};
use crate::core::light::{Light, LightModel, Material};
use glam::{Vec3, Vec4};

/// Lights one vertex for one face. `normal` is the eye-space normal already
/// negated for a back face; `eye` the eye-space position.
pub fn light_vertex(
    lights: &[Light],
    model: &LightModel,
    mat: &Material,
    eye: Vec4,
    normal: Vec3,
) -> LitColor {
    let v = eye_point(eye);
    let mut primary = mat.emission + mat.ambient * model.ambient;
    let mut secondary = Vec4::ZERO;
    for light in lights.iter().filter(|l| l.enabled) {
        let (vp, att) = if light.position.w != 0.0 {
            let p = light.position.truncate() / light.position.w;
            let (vp, dist) = to_light(p - v);
            let k = [
                light.constant_attenuation,
                light.linear_attenuation,
                light.quadratic_attenuation,
            ];
            (vp, attenuation(k, dist))
        } else {
            (normalize_or_zero(light.position.truncate()), 1.0)
        };
        let spot = if light.spot_cutoff == 180.0 {
            1.0
        } else {
            spot_factor(
                vp,
                normalize_or_zero(light.spot_direction),
                cos_cutoff(light.spot_cutoff),
                light.spot_exponent,
            )
        };
        let factor = att * spot;
        let ndotl = normal.dot(vp).max(0.0);
        let ambient = mat.ambient * light.ambient;
        let diffuse = mat.diffuse * light.diffuse;
        primary += (ambient + diffuse * ndotl) * factor;
        if ndotl > 0.0 {
            let h = if model.local_viewer {
                vp + normalize_or_zero(-v)
            } else {
                vp + Vec3::Z
            };
            let ndoth = normal.dot(normalize_or_zero(h)).max(0.0);
            let specular = mat.specular * light.specular;
            secondary += specular * (spec_power(ndoth, mat.shininess) * factor);
        }
    }
    finish(primary, secondary, mat.diffuse.w, model.separate_specular)
}

/// The eye-space point of a homogeneous eye position (w = 0 treated as 1).
#[inline]
pub(crate) fn eye_point(eye: Vec4) -> Vec3 {
    if eye.w != 0.0 && eye.w != 1.0 {
        eye.truncate() / eye.w
    } else {
        eye.truncate()
    }
}

/// Alpha from the diffuse material, single or separate specular, then the clamp.
#[inline]
pub(crate) fn finish(
    mut primary: Vec4,
    mut secondary: Vec4,
    alpha: f32,
    separate: bool,
) -> LitColor {
    if !separate {
        primary += secondary;
        secondary = Vec4::ZERO;
    }
    primary.w = alpha;
    secondary.w = 0.0;
    LitColor {
        primary: clamp01(primary),
        secondary: clamp01(secondary),
    }
}
