//! Lighting compiled from state: the terms the state enables and nothing else.
//!
//! [`CompiledLighting::compile`] runs once per lighting-state change (the
//! context caches it until state changes) and classifies every enabled light:
//! directional or positional, spotlight or not, attenuated or not. Per-light
//! constants are computed then: the unit direction of a directional light, its
//! constant half vector under an infinite viewer, its spot factor (constant for a
//! directional light), the eye-space point of a positional one. The evaluation
//! loops light-outer and vertex-inner over a batch, so each inner loop is one
//! specialized, branch-free shape (`eval_light` is generic over those shapes).
//!
//! Results are bit-identical to [`super::general`]: every evaluated term uses the
//! same operations in the same order, and every skipped term is one the general
//! path multiplies by exactly 1 or adds as exactly 0.

use super::general::{eye_point, finish};
use super::{
    attenuation, cos_cutoff, normalize_or_zero, spec_power, spot_factor, to_light, LitColor,
};
use crate::core::light::{LightingState, Material};
use crate::core::types::{ColorMaterialMode, Face};
use glam::{Vec3, Vec4};

#[derive(Clone, Copy, Debug, PartialEq)]
enum Shape {
    /// Directional light: constant unit `vp`, constant spot factor, and under an
    /// infinite viewer a constant unit half vector.
    Directional {
        vp: Vec3,
        spot: f32,
        half: Option<Vec3>,
    },
    /// Positional light at eye-space point `p`.
    Positional {
        p: Vec3,
        atten: Option<[f32; 3]>,
        spot: Option<Spot>,
    },
}

#[derive(Clone, Copy, Debug, PartialEq)]
struct Spot {
    dir: Vec3,
    cos_cut: f32,
    exponent: f32,
}

#[derive(Clone, Copy, Debug, PartialEq)]
struct CompiledLight {
    shape: Shape,
    ambient: Vec4,
    diffuse: Vec4,
    specular: Vec4,
}

/// Lighting state reduced to what evaluation needs.
#[derive(Clone, Debug, PartialEq)]
pub struct CompiledLighting {
    lights: Vec<CompiledLight>,
    model_ambient: Vec4,
    local_viewer: bool,
    separate_specular: bool,
    /// Two-sided lighting: a back colour is computed too.
    pub two_side: bool,
    color_material: Option<(Face, ColorMaterialMode)>,
    needs_eye_point: bool,
}

/// Scratch buffers reused across batches (no per-vertex allocation).
#[derive(Default, Debug)]
pub struct Scratch {
    points: Vec<Vec3>,
    /// Unit vectors from each vertex to the eye (local viewer only).
    views: Vec<Vec3>,
    acc_primary: Vec<Vec4>,
    acc_secondary: Vec<Vec4>,
}

impl CompiledLighting {
    pub fn compile(state: &LightingState) -> Self {
        let model = &state.model;
        let lights: Vec<CompiledLight> = state
            .lights
            .iter()
            .filter(|l| l.enabled)
            .map(|l| {
                let spot_params = (l.spot_cutoff != 180.0).then(|| Spot {
                    dir: normalize_or_zero(l.spot_direction),
                    cos_cut: cos_cutoff(l.spot_cutoff),
                    exponent: l.spot_exponent,
                });
                let shape = if l.position.w != 0.0 {
                    let k = [
                        l.constant_attenuation,
                        l.linear_attenuation,
                        l.quadratic_attenuation,
                    ];
                    Shape::Positional {
                        p: l.position.truncate() / l.position.w,
                        atten: (k != [1.0, 0.0, 0.0]).then_some(k),
                        spot: spot_params,
                    }
                } else {
                    let vp = normalize_or_zero(l.position.truncate());
                    let spot =
                        spot_params.map_or(1.0, |s| spot_factor(vp, s.dir, s.cos_cut, s.exponent));
                    let half = (!model.local_viewer).then(|| normalize_or_zero(vp + Vec3::Z));
                    Shape::Directional { vp, spot, half }
                };
                CompiledLight {
                    shape,
                    ambient: l.ambient,
                    diffuse: l.diffuse,
                    specular: l.specular,
                }
            })
            .collect();
        let needs_eye_point = model.local_viewer
            || lights
                .iter()
                .any(|l| matches!(l.shape, Shape::Positional { .. }));
        CompiledLighting {
            lights,
            model_ambient: model.ambient,
            local_viewer: model.local_viewer,
            separate_specular: model.separate_specular,
            two_side: model.two_side,
            color_material: state
                .color_material
                .enabled
                .then_some((state.color_material.face, state.color_material.mode)),
            needs_eye_point,
        }
    }

    /// The colour-material mode that applies to `face`, if any.
    fn tracked(&self, back: bool) -> Option<ColorMaterialMode> {
        self.color_material.and_then(|(face, mode)| {
            let applies = if back {
                face.includes_back()
            } else {
                face.includes_front()
            };
            applies.then_some(mode)
        })
    }

    /// Lights `eye.len()` vertices for one face with material `mat` (the back
    /// material and `back = true` negate the normals). `colors` are the per-vertex
    /// current colours, used where colour material tracks them.
    #[allow(clippy::too_many_arguments)]
    pub fn run(
        &self,
        mat: &Material,
        back: bool,
        eye: &[Vec4],
        normals: &[Vec3],
        colors: &[Vec4],
        scratch: &mut Scratch,
        out: &mut [LitColor],
    ) {
        let n = eye.len();
        debug_assert!(normals.len() >= n && colors.len() >= n && out.len() >= n);
        let tracked = self.tracked(back);
        let Scratch {
            points,
            views,
            acc_primary,
            acc_secondary,
        } = scratch;
        if self.needs_eye_point {
            points.clear();
            points.extend(eye.iter().map(|e| eye_point(*e)));
        }
        if self.local_viewer {
            // The same for every light: computed once per vertex.
            views.clear();
            views.extend(points.iter().map(|p| normalize_or_zero(-*p)));
        }
        acc_primary.clear();
        acc_secondary.clear();
        acc_secondary.resize(n, Vec4::ZERO);
        match tracked {
            None => {
                let base = mat.emission + mat.ambient * self.model_ambient;
                acc_primary.resize(n, base);
            }
            Some(mode) => acc_primary.extend(colors[..n].iter().map(|c| {
                let mut m = *mat;
                m.apply_color(mode, *c);
                m.emission + m.ambient * self.model_ambient
            })),
        }
        let sign = if back { -1.0 } else { 1.0 };
        let ctx = EvalCtx {
            mat,
            tracked,
            colors,
            normals,
            points,
            views,
            sign,
        };
        for light in &self.lights {
            match light.shape {
                Shape::Directional {
                    vp,
                    spot,
                    half: Some(h),
                } => ctx.eval_light(light, acc_primary, acc_secondary, |_| (vp, spot), |_, _| h),
                Shape::Directional {
                    vp,
                    spot,
                    half: None,
                } => ctx.eval_light(
                    light,
                    acc_primary,
                    acc_secondary,
                    |_| (vp, spot),
                    |i, vp| normalize_or_zero(vp + ctx.views[i]),
                ),
                Shape::Positional { p, atten, spot } => {
                    let geom = |i: usize| {
                        let (vp, dist) = to_light(p - ctx.points[i]);
                        let att = match atten {
                            Some(k) => attenuation(k, dist),
                            None => 1.0,
                        };
                        let s = match spot {
                            Some(s) => spot_factor(vp, s.dir, s.cos_cut, s.exponent),
                            None => 1.0,
                        };
                        (vp, att * s)
                    };
                    if self.local_viewer {
                        ctx.eval_light(light, acc_primary, acc_secondary, geom, |i, vp| {
                            normalize_or_zero(vp + ctx.views[i])
                        })
                    } else {
                        ctx.eval_light(light, acc_primary, acc_secondary, geom, |_, vp| {
                            normalize_or_zero(vp + Vec3::Z)
                        })
                    }
                }
            }
        }
        for i in 0..n {
            let alpha = match tracked {
                Some(ColorMaterialMode::Diffuse | ColorMaterialMode::AmbientAndDiffuse) => {
                    colors[i].w
                }
                _ => mat.diffuse.w,
            };
            out[i] = finish(
                acc_primary[i],
                acc_secondary[i],
                alpha,
                self.separate_specular,
            );
        }
    }
}

struct EvalCtx<'a> {
    mat: &'a Material,
    tracked: Option<ColorMaterialMode>,
    colors: &'a [Vec4],
    normals: &'a [Vec3],
    points: &'a [Vec3],
    views: &'a [Vec3],
    sign: f32,
}

impl EvalCtx<'_> {
    /// One light over all vertices. `geom(i)` gives the unit vector to the light
    /// and the attenuation-times-spot factor; `half(i, vp)` the unit half vector.
    #[inline(always)]
    fn eval_light(
        &self,
        light: &CompiledLight,
        acc_primary: &mut [Vec4],
        acc_secondary: &mut [Vec4],
        geom: impl Fn(usize) -> (Vec3, f32),
        half: impl Fn(usize, Vec3) -> Vec3,
    ) {
        let constant = self.tracked.is_none().then(|| {
            (
                self.mat.ambient * light.ambient,
                self.mat.diffuse * light.diffuse,
                self.mat.specular * light.specular,
            )
        });
        for i in 0..acc_primary.len() {
            let (ambient, diffuse, specular) = match constant {
                Some(p) => p,
                None => {
                    let mut m = *self.mat;
                    if let Some(mode) = self.tracked {
                        m.apply_color(mode, self.colors[i]);
                    }
                    (
                        m.ambient * light.ambient,
                        m.diffuse * light.diffuse,
                        m.specular * light.specular,
                    )
                }
            };
            let normal = self.normals[i] * self.sign;
            let (vp, factor) = geom(i);
            let ndotl = normal.dot(vp).max(0.0);
            acc_primary[i] += (ambient + diffuse * ndotl) * factor;
            if ndotl > 0.0 {
                let ndoth = normal.dot(half(i, vp)).max(0.0);
                acc_secondary[i] += specular * (spec_power(ndoth, self.mat_shininess(i)) * factor);
            }
        }
    }

    #[inline(always)]
    fn mat_shininess(&self, _i: usize) -> f32 {
        self.mat.shininess
    }
}
