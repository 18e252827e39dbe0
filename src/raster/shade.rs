//! Per-fragment lighting (opt-in, `GL_LITE_LIGHTING=perpixel`): the lighting
//! equation of OpenGL 1.5, section 2.14.1, evaluated at every fragment of a
//! filled, smooth-shaded, lit polygon from its interpolated eye-space position,
//! normal and colour, instead of once per vertex. It brings out highlights that
//! per-vertex (Gouraud) shading misses between the vertices of coarse meshes.
//!
//! The equation is [`crate::core::lighting::general::light_vertex`] itself, so per-fragment and
//! per-vertex lighting agree wherever the interpolated inputs equal a vertex's.
//! The interpolated normal is renormalized to the length the vertex normals have
//! (unit length when `GL_NORMALIZE` is on or the normals are unit; a zero normal
//! stays zero), negated for a back-facing polygon with two-sided lighting, and lit
//! with the back material (section 2.14.1); with `GL_COLOR_MATERIAL` the
//! interpolated current colour replaces the tracked material properties
//! (section 2.14.3). The result feeds the colour sum (section 3.9) exactly as
//! interpolated vertex colours do.
//!
//! Flat-shaded polygons (section 2.14.7 takes the provoking vertex's colour),
//! lines, points and polygons drawn as lines or points keep per-vertex lighting.

use crate::core::light::{ColorMaterial, Light, LightModel, Materials};
use crate::core::lighting::general::light_vertex;
use crate::core::lighting::{normalize_or_zero, LitColor};
use glam::{Vec3, Vec4};

/// What per-fragment lighting interpolates from one vertex.
#[derive(Clone, Copy, Debug, PartialEq, Default)]
pub struct LitVertex {
    /// Eye-space position (already divided by its w).
    pub eye: Vec3,
    /// Eye-space normal after `GL_NORMALIZE`/`GL_RESCALE_NORMAL` (xyz) and its length (w).
    pub normal: Vec4,
    /// The current colour, for `GL_COLOR_MATERIAL`.
    pub color: Vec4,
}

impl LitVertex {
    /// The lighting inputs of a vertex: eye position, transformed normal, current colour.
    pub fn new(eye: Vec3, normal: Vec3, color: Vec4) -> Self {
        LitVertex {
            eye,
            normal: normal.extend(normal.length()),
            color,
        }
    }

    /// As three attributes for clipping to interpolate: position, normal, colour.
    pub fn to_attrs(&self) -> [Vec4; 3] {
        [self.eye.extend(1.0), self.normal, self.color]
    }

    /// Back from [`LitVertex::to_attrs`] (after interpolation).
    pub fn from_attrs(a: &[Vec4]) -> Self {
        LitVertex {
            eye: a[0].truncate(),
            normal: a[1],
            color: a[2],
        }
    }
}

/// The lighting state one polygon is lit with, per fragment.
#[derive(Clone, Copy, Debug)]
pub struct FragmentLighting<'a> {
    pub lights: &'a [Light],
    pub model: &'a LightModel,
    /// The materials in effect for the polygon.
    pub materials: &'a Materials,
    pub color_material: ColorMaterial,
    /// The polygon faces back and two-sided lighting is on: the back material and
    /// the negated normal apply.
    pub back: bool,
}

impl FragmentLighting<'_> {
    /// Lights the fragment whose perspective-correct barycentric weights with
    /// respect to vertices `v` are `b` (summing to 1).
    pub fn shade(&self, v: [&LitVertex; 3], b: [f32; 3]) -> LitColor {
        let eye = v[0].eye * b[0] + v[1].eye * b[1] + v[2].eye * b[2];
        let n = v[0].normal * b[0] + v[1].normal * b[1] + v[2].normal * b[2];
        // n.w is the interpolated length; NaN or negative (from bad weights) means none.
        let len = if n.w > 0.0 { n.w } else { 0.0 };
        let mut normal = normalize_or_zero(n.truncate()) * len;
        if self.back {
            normal = -normal;
        }
        let cm = &self.color_material;
        let eye = eye.extend(1.0);
        if cm.enabled {
            let color = v[0].color * b[0] + v[1].color * b[1] + v[2].color * b[2];
            let mut m = *self.materials;
            m.apply_color(cm.face, cm.mode, color);
            let mat = if self.back { &m.back } else { &m.front };
            light_vertex(self.lights, self.model, mat, eye, normal)
        } else {
            let m = self.materials;
            let mat = if self.back { &m.back } else { &m.front };
            light_vertex(self.lights, self.model, mat, eye, normal)
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::core::light::{LightModel, Material};
    use crate::core::types::{ColorMaterialMode, Face};

    fn light() -> Light {
        let mut l = Light::new(0);
        l.enabled = true;
        l.position = Vec4::new(0.3, -0.2, 2.0, 1.0);
        l
    }

    fn materials() -> Materials {
        let front = Material {
            ambient: Vec4::new(0.2, 0.2, 0.2, 1.0),
            diffuse: Vec4::new(0.6, 0.4, 0.2, 1.0),
            specular: Vec4::new(0.5, 0.5, 0.5, 1.0),
            emission: Vec4::new(0.05, 0.0, 0.0, 1.0),
            shininess: 30.0,
        };
        let mut back = front;
        back.diffuse = Vec4::new(0.1, 0.7, 0.3, 1.0);
        Materials { front, back }
    }

    fn verts() -> [LitVertex; 3] {
        [
            LitVertex::new(
                Vec3::new(-1.0, -1.0, -3.0),
                Vec3::new(0.0, 0.0, 1.0),
                Vec4::new(1.0, 0.0, 0.0, 1.0),
            ),
            LitVertex::new(
                Vec3::new(1.0, -1.0, -3.5),
                Vec3::new(0.6, 0.0, 0.8),
                Vec4::new(0.0, 1.0, 0.0, 1.0),
            ),
            LitVertex::new(
                Vec3::new(0.0, 1.0, -2.5),
                Vec3::new(0.0, 0.6, 0.8),
                Vec4::new(0.0, 0.0, 1.0, 0.5),
            ),
        ]
    }

    #[test]
    fn at_a_vertex_the_fragment_gets_that_vertex_colour_exactly() {
        let (lights, model, mats) = ([light()], LightModel::default(), materials());
        let v = verts();
        for back in [false, true] {
            for cm_on in [false, true] {
                let color_material = ColorMaterial {
                    enabled: cm_on,
                    face: Face::FrontAndBack,
                    mode: ColorMaterialMode::AmbientAndDiffuse,
                };
                let fl = FragmentLighting {
                    lights: &lights,
                    model: &model,
                    materials: &mats,
                    color_material,
                    back,
                };
                for k in 0..3 {
                    let mut b = [0.0; 3];
                    b[k] = 1.0;
                    let mut m = mats;
                    if cm_on {
                        m.apply_color(color_material.face, color_material.mode, v[k].color);
                    }
                    let mat = if back { &m.back } else { &m.front };
                    let n = v[k].normal.truncate();
                    let want = light_vertex(
                        &lights,
                        &model,
                        mat,
                        v[k].eye.extend(1.0),
                        if back { -n } else { n },
                    );
                    assert_eq!(fl.shade([&v[0], &v[1], &v[2]], b), want, "vertex {k}");
                }
            }
        }
    }

    #[test]
    fn interpolated_normal_is_renormalized_and_zero_stays_zero() {
        let (lights, model, mats) = ([light()], LightModel::default(), materials());
        let fl = FragmentLighting {
            lights: &lights,
            model: &model,
            materials: &mats,
            color_material: ColorMaterial::default(),
            back: false,
        };
        let eye = Vec3::new(0.0, 0.0, -3.0);
        let white = Vec4::ONE;
        // Two unit normals 90 degrees apart: their midpoint has length 0.707 and is
        // lit as the unit normal between them.
        let a = LitVertex::new(eye, Vec3::new(0.6, 0.0, 0.8), white);
        let b = LitVertex::new(eye, Vec3::new(-0.8, 0.0, 0.6), white);
        let mid = fl.shade([&a, &b, &b], [0.5, 0.25, 0.25]);
        let unit = (Vec3::new(0.6, 0.0, 0.8) + Vec3::new(-0.8, 0.0, 0.6)).normalize();
        let want = light_vertex(&lights, &model, &mats.front, eye.extend(1.0), unit);
        assert!((mid.primary - want.primary).abs().max_element() < 1e-6);
        assert!((mid.secondary - want.secondary).abs().max_element() < 1e-6);
        // Opposite normals cancel, and zero normals stay zero: no NaN, ambient only.
        let c = LitVertex::new(eye, Vec3::new(-0.6, 0.0, -0.8), white);
        let z = LitVertex::new(eye, Vec3::ZERO, white);
        let ambient = light_vertex(&lights, &model, &mats.front, eye.extend(1.0), Vec3::ZERO);
        assert_eq!(fl.shade([&a, &c, &c], [0.5, 0.25, 0.25]), ambient);
        assert_eq!(fl.shade([&z, &z, &z], [0.2, 0.3, 0.5]), ambient);
        // NaN weights give a valid (clamped) colour.
        let bad = fl.shade([&a, &b, &c], [f32::NAN, 0.5, 0.5]);
        assert!(
            bad.primary.is_finite() && bad.secondary.is_finite(),
            "{bad:?}"
        );
    }
}
