//! Lighting tests: each term of the equation against values computed by hand,
//! and the compiled routine against the general one on randomized states.

use super::compiled::{CompiledLighting, Scratch};
use super::general::light_vertex;
use super::LitColor;
use crate::core::light::{Light, LightModel, LightingState, Material};
use crate::core::types::{ColorMaterialMode, Face};
use glam::{Vec3, Vec4};

fn black() -> Vec4 {
    Vec4::new(0.0, 0.0, 0.0, 1.0)
}

/// A material with every term zero, and one white light with every term zero.
fn zero_state() -> LightingState {
    let mut s = LightingState {
        enabled: true,
        ..Default::default()
    };
    s.model.ambient = black();
    s.materials.front = Material {
        ambient: black(),
        diffuse: black(),
        specular: black(),
        emission: black(),
        shininess: 0.0,
    };
    s.materials.back = s.materials.front;
    let mut l = Light::new(0);
    l.enabled = true;
    l.ambient = black();
    l.diffuse = black();
    l.specular = black();
    s.lights[0] = l;
    s
}

fn eval(s: &LightingState, eye: Vec3, n: Vec3) -> LitColor {
    light_vertex(&s.lights, &s.model, &s.materials.front, eye.extend(1.0), n)
}

fn close(a: Vec4, b: Vec4) -> bool {
    (a - b).abs().max_element() < 1e-5
}

#[test]
fn emission_alone_is_the_colour() {
    let mut s = zero_state();
    s.materials.front.emission = Vec4::new(0.25, 0.5, 0.75, 1.0);
    let c = eval(&s, Vec3::new(0.0, 0.0, -5.0), Vec3::Z);
    assert!(
        close(c.primary, Vec4::new(0.25, 0.5, 0.75, 1.0)),
        "{:?}",
        c.primary
    );
}

#[test]
fn global_ambient_scales_material_ambient() {
    let mut s = zero_state();
    s.model.ambient = Vec4::new(0.5, 0.5, 0.5, 1.0);
    s.materials.front.ambient = Vec4::new(0.4, 0.2, 1.0, 1.0);
    s.materials.front.diffuse.w = 0.6;
    let c = eval(&s, Vec3::new(0.0, 0.0, -5.0), Vec3::Z);
    assert!(
        close(c.primary, Vec4::new(0.2, 0.1, 0.5, 0.6)),
        "{:?}",
        c.primary
    );
}

#[test]
fn light_ambient_is_independent_of_the_normal() {
    let mut s = zero_state();
    s.lights[0].ambient = Vec4::new(0.5, 0.25, 1.0, 1.0);
    s.materials.front.ambient = Vec4::new(0.8, 0.8, 0.8, 1.0);
    let c = eval(&s, Vec3::new(0.0, 0.0, -5.0), -Vec3::Z);
    assert!(
        close(c.primary, Vec4::new(0.4, 0.2, 0.8, 1.0)),
        "{:?}",
        c.primary
    );
}

#[test]
fn diffuse_is_lambert_cosine_and_zero_from_behind() {
    let mut s = zero_state();
    s.lights[0].diffuse = Vec4::ONE;
    s.materials.front.diffuse = Vec4::new(1.0, 0.5, 0.25, 1.0);
    // Directional light along (0, 1, 1)/sqrt(2): cos = 1/sqrt(2) for n = +z.
    s.lights[0].position = Vec4::new(0.0, 1.0, 1.0, 0.0);
    let c = eval(&s, Vec3::new(0.0, 0.0, -5.0), Vec3::Z);
    let k = std::f32::consts::FRAC_1_SQRT_2;
    assert!(
        close(c.primary, Vec4::new(k, 0.5 * k, 0.25 * k, 1.0)),
        "{:?}",
        c.primary
    );
    let c = eval(&s, Vec3::new(0.0, 0.0, -5.0), -Vec3::Z);
    assert!(close(c.primary, Vec4::new(0.0, 0.0, 0.0, 1.0)));
}

#[test]
fn specular_infinite_viewer_uses_half_vector_with_z() {
    let mut s = zero_state();
    s.lights[0].specular = Vec4::ONE;
    s.materials.front.specular = Vec4::ONE;
    s.materials.front.shininess = 2.0;
    // L = (1, 0, 1)/sqrt2, h = normalize(L + z); n = z: n.h = cos(22.5 deg).
    s.lights[0].position = Vec4::new(1.0, 0.0, 1.0, 0.0);
    let c = eval(&s, Vec3::new(3.0, 0.0, -5.0), Vec3::Z);
    let e = (22.5f32.to_radians().cos()).powi(2);
    assert!(
        close(c.primary, Vec4::new(e, e, e, 1.0)),
        "{:?} vs {e}",
        c.primary
    );
}

#[test]
fn specular_local_viewer_uses_direction_to_the_eye() {
    let mut s = zero_state();
    s.model.local_viewer = true;
    s.lights[0].specular = Vec4::ONE;
    s.materials.front.specular = Vec4::ONE;
    s.materials.front.shininess = 1.0;
    // Light straight along +z; vertex at (1, 0, -1): V = (-1, 0, 1)/sqrt2.
    s.lights[0].position = Vec4::new(0.0, 0.0, 1.0, 0.0);
    let c = eval(&s, Vec3::new(1.0, 0.0, -1.0), Vec3::Z);
    let h = (Vec3::Z + Vec3::new(-1.0, 0.0, 1.0).normalize()).normalize();
    let e = h.z;
    assert!(
        close(c.primary, Vec4::new(e, e, e, 1.0)),
        "{:?} vs {e}",
        c.primary
    );
    // With the infinite viewer the same vertex gets the full highlight.
    s.model.local_viewer = false;
    assert!(close(
        eval(&s, Vec3::new(1.0, 0.0, -1.0), Vec3::Z).primary,
        Vec4::new(1.0, 1.0, 1.0, 1.0)
    ));
}

#[test]
fn shininess_zero_gives_full_specular_wherever_lit() {
    let mut s = zero_state();
    s.lights[0].specular = Vec4::ONE;
    s.materials.front.specular = Vec4::new(0.5, 0.5, 0.5, 1.0);
    s.lights[0].position = Vec4::new(1.0, 0.0, 0.01, 0.0);
    let c = eval(&s, Vec3::new(0.0, 0.0, -5.0), Vec3::Z);
    assert!(
        close(c.primary, Vec4::new(0.5, 0.5, 0.5, 1.0)),
        "{:?}",
        c.primary
    );
    // Unlit side: nothing, even with 0^0.
    let c = eval(&s, Vec3::new(0.0, 0.0, -5.0), -Vec3::Z);
    assert!(close(c.primary, Vec4::new(0.0, 0.0, 0.0, 1.0)));
}

fn spot_state(cutoff: f32, exponent: f32) -> LightingState {
    let mut s = zero_state();
    s.lights[0].diffuse = Vec4::ONE;
    s.materials.front.diffuse = Vec4::ONE;
    s.lights[0].position = Vec4::new(0.0, 0.0, 0.0, 1.0);
    s.lights[0].spot_direction = Vec3::new(0.0, 0.0, -1.0);
    s.lights[0].spot_cutoff = cutoff;
    s.lights[0].spot_exponent = exponent;
    s
}

#[test]
fn spot_inside_cone_scales_by_cos_to_the_exponent() {
    let s = spot_state(45.0, 2.0);
    // Vertex 30 degrees off axis at distance 1, normal facing the light.
    let p = Vec3::new(30f32.to_radians().sin(), 0.0, -30f32.to_radians().cos());
    let c = eval(&s, p, -p);
    let e = 30f32.to_radians().cos().powi(2);
    assert!(
        close(c.primary, Vec4::new(e, e, e, 1.0)),
        "{:?} vs {e}",
        c.primary
    );
}

#[test]
fn spot_light_outside_cutoff_contributes_nothing() {
    let s = spot_state(20.0, 0.0);
    let p = Vec3::new(30f32.to_radians().sin(), 0.0, -30f32.to_radians().cos());
    let c = eval(&s, p, -p);
    assert!(
        close(c.primary, Vec4::new(0.0, 0.0, 0.0, 1.0)),
        "{:?}",
        c.primary
    );
}

#[test]
fn spot_exactly_on_the_cone_gets_nothing() {
    // cutoff 90: cos = 0 exactly after the clamp; a vertex at 90 degrees has -VP.s = 0, not > 0.
    let mut s = spot_state(90.0, 0.0);
    s.lights[0].ambient = Vec4::ONE;
    s.materials.front.ambient = Vec4::ONE;
    let c = eval(&s, Vec3::new(1.0, 0.0, 0.0), -Vec3::X);
    assert!(
        close(c.primary, Vec4::new(0.0, 0.0, 0.0, 1.0)),
        "{:?}",
        c.primary
    );
}

#[test]
fn attenuation_applies_to_positional_lights_only_and_scales_ambient() {
    let mut s = zero_state();
    s.lights[0].ambient = Vec4::ONE;
    s.materials.front.ambient = Vec4::ONE;
    s.lights[0].position = Vec4::new(0.0, 0.0, 0.0, 1.0);
    s.lights[0].constant_attenuation = 1.0;
    s.lights[0].linear_attenuation = 0.5;
    s.lights[0].quadratic_attenuation = 0.25;
    // d = 2: 1 / (1 + 1 + 1) = 1/3.
    let c = eval(&s, Vec3::new(0.0, 0.0, -2.0), Vec3::Z);
    assert!(
        close(c.primary, Vec4::new(1.0 / 3.0, 1.0 / 3.0, 1.0 / 3.0, 1.0)),
        "{:?}",
        c.primary
    );
    s.lights[0].position = Vec4::new(0.0, 0.0, 1.0, 0.0);
    let c = eval(&s, Vec3::new(0.0, 0.0, -2.0), Vec3::Z);
    assert!(
        close(c.primary, Vec4::new(1.0, 1.0, 1.0, 1.0)),
        "{:?}",
        c.primary
    );
}

#[test]
fn positional_light_direction_depends_on_the_vertex() {
    let mut s = zero_state();
    s.lights[0].diffuse = Vec4::ONE;
    s.materials.front.diffuse = Vec4::ONE;
    s.lights[0].position = Vec4::new(0.0, 0.0, 0.0, 1.0);
    // Vertex at (0, 0, -1) with normal +z sees the light head on; at (1, 0, -1) at 45 degrees.
    let a = eval(&s, Vec3::new(0.0, 0.0, -1.0), Vec3::Z);
    let b = eval(&s, Vec3::new(1.0, 0.0, -1.0), Vec3::Z);
    assert!(close(a.primary, Vec4::ONE));
    let k = std::f32::consts::FRAC_1_SQRT_2;
    assert!(close(b.primary, Vec4::new(k, k, k, 1.0)), "{:?}", b.primary);
}

#[test]
fn two_sided_back_face_uses_negated_normal_and_back_material() {
    let mut s = zero_state();
    s.model.two_side = true;
    s.lights[0].diffuse = Vec4::ONE;
    s.materials.front.diffuse = Vec4::new(1.0, 0.0, 0.0, 1.0);
    s.materials.back.diffuse = Vec4::new(0.0, 1.0, 0.0, 1.0);
    let compiled = CompiledLighting::compile(&s);
    let mut out = [LitColor {
        primary: Vec4::ZERO,
        secondary: Vec4::ZERO,
    }];
    // Normal pointing away from the light (+z light): front unlit, back lit green.
    let n = [-Vec3::Z];
    let eye = [Vec4::new(0.0, 0.0, -3.0, 1.0)];
    let colors = [Vec4::ONE];
    compiled.run(
        &s.materials.back,
        true,
        &eye,
        &n,
        &colors,
        &mut Scratch::default(),
        &mut out,
    );
    assert!(
        close(out[0].primary, Vec4::new(0.0, 1.0, 0.0, 1.0)),
        "{:?}",
        out[0].primary
    );
    compiled.run(
        &s.materials.front,
        false,
        &eye,
        &n,
        &colors,
        &mut Scratch::default(),
        &mut out,
    );
    assert!(close(out[0].primary, Vec4::new(0.0, 0.0, 0.0, 1.0)));
}

#[test]
fn separate_specular_moves_the_highlight_to_the_secondary_colour() {
    let mut s = zero_state();
    s.lights[0].specular = Vec4::ONE;
    s.lights[0].diffuse = Vec4::new(0.5, 0.5, 0.5, 1.0);
    s.materials.front.specular = Vec4::new(0.25, 0.25, 0.25, 1.0);
    s.materials.front.diffuse = Vec4::ONE;
    let single = eval(&s, Vec3::new(0.0, 0.0, -5.0), Vec3::Z);
    assert!(
        close(single.primary, Vec4::new(0.75, 0.75, 0.75, 1.0)),
        "{:?}",
        single.primary
    );
    assert_eq!(single.secondary, Vec4::ZERO);
    s.model.separate_specular = true;
    let sep = eval(&s, Vec3::new(0.0, 0.0, -5.0), Vec3::Z);
    assert!(close(sep.primary, Vec4::new(0.5, 0.5, 0.5, 1.0)));
    assert!(close(sep.secondary, Vec4::new(0.25, 0.25, 0.25, 0.0)));
}

#[test]
fn colours_are_clamped_after_lighting() {
    let mut s = zero_state();
    s.materials.front.emission = Vec4::new(3.0, -1.0, 0.5, 1.0);
    s.materials.front.diffuse.w = 2.0;
    let c = eval(&s, Vec3::new(0.0, 0.0, -5.0), Vec3::Z);
    assert_eq!(c.primary, Vec4::new(1.0, 0.0, 0.5, 1.0));
}

#[test]
fn each_color_material_mode_replaces_its_terms() {
    let color = Vec4::new(0.2, 0.4, 0.6, 0.8);
    for mode in [
        ColorMaterialMode::Emission,
        ColorMaterialMode::Ambient,
        ColorMaterialMode::Diffuse,
        ColorMaterialMode::Specular,
        ColorMaterialMode::AmbientAndDiffuse,
    ] {
        let mut s = zero_state();
        s.model.ambient = Vec4::ONE;
        s.lights[0].diffuse = Vec4::ONE;
        s.lights[0].specular = Vec4::ONE;
        s.color_material.enabled = true;
        s.color_material.face = Face::Front;
        s.color_material.mode = mode;
        let compiled = CompiledLighting::compile(&s);
        let mut out = [LitColor {
            primary: Vec4::ZERO,
            secondary: Vec4::ZERO,
        }];
        let eye = [Vec4::new(0.0, 0.0, -3.0, 1.0)];
        compiled.run(
            &s.materials.front,
            false,
            &eye,
            &[Vec3::Z],
            &[color],
            &mut Scratch::default(),
            &mut out,
        );
        // n = +z, light along +z: N.L = 1, N.H = 1, shininess 0.
        let rgb = color.truncate();
        let (expect_rgb, alpha) = match mode {
            ColorMaterialMode::Emission
            | ColorMaterialMode::Ambient
            | ColorMaterialMode::Specular => (rgb, 1.0),
            ColorMaterialMode::Diffuse => (rgb, color.w),
            ColorMaterialMode::AmbientAndDiffuse => ((rgb * 2.0).min(Vec3::ONE), color.w),
        };
        assert!(
            close(out[0].primary, expect_rgb.extend(alpha)),
            "{mode:?}: {:?}",
            out[0].primary
        );
    }
}

/// Normalize vs rescale under a uniform scale by 2: both give unit normals; neither leaves them at 1/2.
#[test]
fn normalize_and_rescale_under_uniform_scale() {
    use crate::core::context::{Cap, Context};
    use crate::core::light::LightParam;
    use crate::core::types::Primitive;
    let draw = |normalize: bool, rescale: bool| {
        let mut c = Context::new(8, 8, 0);
        c.set_enabled(Cap::Lighting, true).unwrap();
        c.set_enabled(Cap::Light(0), true).unwrap();
        c.set_enabled(Cap::Normalize, normalize).unwrap();
        c.set_enabled(Cap::RescaleNormal, rescale).unwrap();
        c.lighting_mut().model.ambient = black();
        c.light(0, LightParam::Position(Vec4::new(0.0, 0.0, 1.0, 0.0)))
            .unwrap();
        c.mult_matrix(glam::Mat4::from_scale(Vec3::splat(2.0)));
        c.set_normal(Vec3::Z);
        c.begin(Primitive::Triangles).unwrap();
        c.vertex(Vec4::new(-1.0, -1.0, 0.0, 1.0));
        c.vertex(Vec4::new(1.0, -1.0, 0.0, 1.0));
        c.vertex(Vec4::new(-1.0, 1.0, 0.0, 1.0));
        c.end().unwrap();
        c.fb.pixel(1, 1)[0]
    };
    // Material diffuse 0.8 * N.L: 204 with unit normals, 102 with the normal halved.
    assert_eq!(draw(true, false), 204);
    assert_eq!(draw(false, true), 204);
    assert_eq!(draw(false, false), 102);
}

/// A small deterministic generator (xorshift) so the randomized test needs no crate.
struct Rng(u64);

impl Rng {
    fn next(&mut self) -> f32 {
        self.0 ^= self.0 << 13;
        self.0 ^= self.0 >> 7;
        self.0 ^= self.0 << 17;
        (self.0 >> 40) as f32 / (1u64 << 24) as f32
    }
    fn range(&mut self, a: f32, b: f32) -> f32 {
        a + (b - a) * self.next()
    }
    fn vec3(&mut self, r: f32) -> Vec3 {
        Vec3::new(self.range(-r, r), self.range(-r, r), self.range(-r, r))
    }
    fn color(&mut self) -> Vec4 {
        Vec4::new(self.next(), self.next(), self.next(), self.next())
    }
    fn chance(&mut self, p: f32) -> bool {
        self.next() < p
    }
}

fn random_state(rng: &mut Rng) -> LightingState {
    let mut s = LightingState {
        enabled: true,
        ..Default::default()
    };
    s.model = LightModel {
        ambient: rng.color(),
        local_viewer: rng.chance(0.5),
        two_side: rng.chance(0.5),
        separate_specular: rng.chance(0.5),
    };
    for m in [&mut s.materials.front, &mut s.materials.back] {
        *m = Material {
            ambient: rng.color(),
            diffuse: rng.color(),
            specular: rng.color(),
            emission: rng.color() * 0.3,
            shininess: if rng.chance(0.2) {
                0.0
            } else {
                rng.range(0.0, 128.0)
            },
        };
    }
    for (i, l) in s.lights.iter_mut().enumerate() {
        *l = Light::new(i);
        l.enabled = rng.chance(0.6);
        l.ambient = rng.color() * 0.3;
        l.diffuse = rng.color();
        l.specular = rng.color();
        let w = if rng.chance(0.5) {
            0.0
        } else {
            rng.range(0.5, 2.0)
        };
        l.position = rng.vec3(5.0).extend(w);
        if rng.chance(0.4) {
            l.spot_cutoff = if rng.chance(0.2) {
                90.0
            } else {
                rng.range(0.0, 90.0)
            };
            l.spot_exponent = rng.range(0.0, 128.0);
            l.spot_direction = rng.vec3(1.0);
        }
        if rng.chance(0.5) {
            l.constant_attenuation = rng.range(0.0, 2.0);
            l.linear_attenuation = rng.range(0.0, 1.0);
            l.quadratic_attenuation = rng.range(0.0, 0.5);
        }
    }
    if rng.chance(0.4) {
        s.color_material.enabled = true;
        s.color_material.face =
            [Face::Front, Face::Back, Face::FrontAndBack][(rng.next() * 3.0) as usize % 3];
        s.color_material.mode = [
            ColorMaterialMode::Emission,
            ColorMaterialMode::Ambient,
            ColorMaterialMode::Diffuse,
            ColorMaterialMode::Specular,
            ColorMaterialMode::AmbientAndDiffuse,
        ][(rng.next() * 5.0) as usize % 5];
    }
    s
}

#[test]
fn compiled_lighting_equals_general_on_random_states_bit_for_bit() {
    let mut rng = Rng(0x9E37_79B9_7F4A_7C15);
    for _ in 0..400 {
        let s = random_state(&mut rng);
        let compiled = CompiledLighting::compile(&s);
        let n = 16;
        let eye: Vec<Vec4> = (0..n)
            .map(|_| (rng.vec3(4.0) - Vec3::Z * 5.0).extend(1.0))
            .collect();
        let normals: Vec<Vec3> = (0..n)
            .map(|k| if k == 3 { Vec3::ZERO } else { rng.vec3(1.5) })
            .collect();
        let colors: Vec<Vec4> = (0..n).map(|_| rng.color()).collect();
        let mut scratch = Scratch::default();
        for back in [false, true] {
            let mat = if back {
                &s.materials.back
            } else {
                &s.materials.front
            };
            let mut out = vec![
                LitColor {
                    primary: Vec4::ZERO,
                    secondary: Vec4::ZERO
                };
                n
            ];
            compiled.run(mat, back, &eye, &normals, &colors, &mut scratch, &mut out);
            for k in 0..n {
                let mut m = s.materials;
                if s.color_material.enabled {
                    m.apply_color(s.color_material.face, s.color_material.mode, colors[k]);
                }
                let mm = if back { &m.back } else { &m.front };
                let nn = if back { -normals[k] } else { normals[k] };
                let g = light_vertex(&s.lights, &s.model, mm, eye[k], nn);
                assert_eq!(
                    out[k].primary.to_array().map(f32::to_bits),
                    g.primary.to_array().map(f32::to_bits)
                );
                assert_eq!(
                    out[k].secondary.to_array().map(f32::to_bits),
                    g.secondary.to_array().map(f32::to_bits)
                );
            }
        }
    }
}
