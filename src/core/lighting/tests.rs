//! Lighting tests: each term of the equation against values computed by hand,
//! and the compiled routine against the general one on randomized states.

use super::compiled::{CompiledLighting, Scratch};
use super::general::light_vertex;
use super::LitColor;
use crate::core::light::{Light, LightModel, LightingState, Material};
use crate::core::lighting::Vertices;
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
        Vertices::new(&eye, &n, &colors),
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
        Vertices::new(&eye, &n, &colors),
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
            Vertices::new(&eye, &[Vec3::Z], &[color]),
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
        c.fb.get().pixel(1, 1)[0]
    };
    // Material diffuse 0.8 * N.L: 204 with unit normals, 102 with the normal halved.
    assert_eq!(draw(true, false), 204);
    assert_eq!(draw(false, true), 204);
    assert_eq!(draw(false, false), 102);
}

use super::test_rng::Rng;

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
            [Face::Front, Face::Back, Face::FrontAndBack][(rng.unit() * 3.0) as usize % 3];
        s.color_material.mode = [
            ColorMaterialMode::Emission,
            ColorMaterialMode::Ambient,
            ColorMaterialMode::Diffuse,
            ColorMaterialMode::Specular,
            ColorMaterialMode::AmbientAndDiffuse,
        ][(rng.unit() * 5.0) as usize % 5];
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
            compiled.run(
                mat,
                back,
                Vertices::new(&eye, &normals, &colors),
                &mut scratch,
                &mut out,
            );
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

// ---- the approximate path (`approx`): its stated error, and its edge cases ----

mod approx_path {
    use super::super::approx::{
        normalize_fast, rsqrt_fast, ApproxCache, Kernel, Normalize, PowTable, MAX_ERROR_LEVELS,
        MEAN_ERROR_LEVELS, MEAN_HIGHLIGHT_ERROR_LEVELS, TABLE_INTERVALS,
    };
    use super::super::general::light_vertex;
    use super::super::LitColor;
    use super::{random_state, Rng};
    use crate::core::light::{LightModel, LightingState, Material};
    use crate::core::lighting::Vertices;
    use glam::{Vec3, Vec4};

    /// Absolute differences in 8-bit levels over the seven lit channels
    /// (primary RGBA, secondary RGB) of one vertex.
    fn level_diffs(a: &LitColor, b: &LitColor) -> [f32; 7] {
        let (p, q) = (a.primary - b.primary, a.secondary - b.secondary);
        [p.x, p.y, p.z, p.w, q.x, q.y, q.z].map(|d| d.abs() * 255.0)
    }

    /// Error statistics of the approximate path against the exact one.
    #[derive(Default)]
    struct Stats {
        max: f32,
        sum: f64,
        count: usize,
        worst: String,
        /// Largest difference after rounding both to 8 bits, and how many differ.
        max_rounded: f32,
        rounded_off: usize,
    }

    impl Stats {
        fn add(&mut self, approx: &LitColor, exact: &LitColor, what: &dyn Fn() -> String) {
            let (a, b) = (
                [approx.primary.to_array(), approx.secondary.to_array()].concat(),
                [exact.primary.to_array(), exact.secondary.to_array()].concat(),
            );
            for (x, y) in a.iter().zip(&b) {
                let step = ((x * 255.0).round() - (y * 255.0).round()).abs();
                self.max_rounded = self.max_rounded.max(step);
                self.rounded_off += (step != 0.0) as usize;
            }
            for d in level_diffs(approx, exact) {
                assert!(d.is_finite(), "non-finite colour: {approx:?} vs {exact:?}");
                if d > self.max {
                    self.max = d;
                    self.worst = what();
                }
                self.sum += d as f64;
                self.count += 1;
            }
        }
        fn mean(&self) -> f32 {
            (self.sum / self.count.max(1) as f64) as f32
        }
    }

    /// Lights `eye`/`normals` both ways for both faces and adds the differences.
    fn compare(
        s: &LightingState,
        eye: &[Vec4],
        normals: &[Vec3],
        colors: &[Vec4],
        stats: &mut Stats,
    ) {
        let n = eye.len();
        let mut cache = ApproxCache::default();
        cache.prepare(s);
        // Both builds: the portable one (fast reciprocal square root) and, where
        // the CPU has it, AVX2 (hardware square root; falls back otherwise).
        let kernels = [Kernel::Portable, Kernel::Avx2];
        let norms = [Normalize::FastRsqrt, Normalize::SqrtDiv];
        for (kernel, norm, back) in kernels
            .into_iter()
            .flat_map(|k| norms.map(|m| (k, m)))
            .flat_map(|(k, m)| [(k, m, false), (k, m, true)])
        {
            let mat = if back {
                &s.materials.back
            } else {
                &s.materials.front
            };
            let mut out = vec![
                LitColor {
                    primary: Vec4::splat(-1.0),
                    secondary: Vec4::splat(-1.0),
                };
                n
            ];
            cache.run_with(
                kernel,
                norm,
                mat,
                back,
                Vertices::new(eye, normals, colors),
                &mut out,
            );
            for k in 0..n {
                let mut m = s.materials;
                if s.color_material.enabled {
                    m.apply_color(s.color_material.face, s.color_material.mode, colors[k]);
                }
                let mm = if back { &m.back } else { &m.front };
                let nn = if back { -normals[k] } else { normals[k] };
                let g = light_vertex(&s.lights, &s.model, mm, eye[k], nn);
                stats.add(&out[k], &g, &|| {
                    format!(
                        "{kernel:?} {norm:?} back={back} vertex {k}: approx {:?} exact {g:?}",
                        out[k]
                    )
                });
            }
        }
    }

    /// The bound stated in `approx`'s module doc: random states as the
    /// compiled-path test draws them (up to eight lights of every kind, spotlights
    /// with exponents to 128, shininess 0-128, colour material, two-sided, local
    /// viewer, separate specular), half the normals unit length as `GL_NORMALIZE`
    /// makes them, half not.
    #[test]
    fn approx_error_is_within_the_stated_bound() {
        let mut rng = Rng(0x2545_F491_4F6C_DD1D);
        let mut stats = Stats::default();
        for _ in 0..1000 {
            let s = random_state(&mut rng);
            let n = 32;
            let eye: Vec<Vec4> = (0..n)
                .map(|_| (rng.vec3(4.0) - Vec3::Z * 5.0).extend(1.0))
                .collect();
            let normals: Vec<Vec3> = (0..n)
                .map(|k| match k {
                    3 => Vec3::ZERO,
                    _ if k % 2 == 0 => rng.vec3(1.0).normalize_or_zero(),
                    _ => rng.vec3(1.5),
                })
                .collect();
            let colors: Vec<Vec4> = (0..n).map(|_| rng.color()).collect();
            compare(&s, &eye, &normals, &colors, &mut stats);
        }
        eprintln!(
            "approx vs exact, random states: max {:.4} levels, mean {:.6} levels over {} channels; \
             rounded to 8 bits: {} channels differ, by at most {}; worst: {}",
            stats.max,
            stats.mean(),
            stats.count,
            stats.rounded_off,
            stats.max_rounded,
            stats.worst
        );
        assert!(
            stats.max <= MAX_ERROR_LEVELS,
            "max {} levels: {}",
            stats.max,
            stats.worst
        );
        assert!(
            stats.mean() <= MEAN_ERROR_LEVELS,
            "mean {} levels",
            stats.mean()
        );
        assert!(stats.max_rounded <= 1.0);
    }

    /// Where the tables are steepest: highlights (unit normals close to the half
    /// vector, shininess up to 128, white specular) and the inside of spotlight
    /// cones with exponents up to 128, one light at a time so nothing saturates.
    #[test]
    fn approx_error_bound_holds_in_highlights_and_spot_cones() {
        let mut rng = Rng(0xD1B5_4A32_D192_ED03);
        let mut stats = Stats::default();
        for case in 0..600 {
            let mut s = LightingState {
                enabled: true,
                ..Default::default()
            };
            s.model = LightModel {
                ambient: Vec4::ZERO,
                local_viewer: case % 2 == 1,
                two_side: false,
                separate_specular: true,
            };
            let shininess = if case % 3 == 0 {
                128.0
            } else {
                rng.range(1.0, 128.0)
            };
            s.materials.front = Material {
                ambient: Vec4::ZERO,
                diffuse: Vec4::new(0.5, 0.5, 0.5, 1.0),
                specular: Vec4::ONE,
                emission: Vec4::ZERO,
                shininess,
            };
            s.materials.back = s.materials.front;
            let l = &mut s.lights[0];
            l.enabled = true;
            l.diffuse = Vec4::ONE;
            l.specular = Vec4::ONE;
            let spot = case % 4 >= 2;
            if spot {
                // A spotlight straight down -z from above the vertices.
                l.position = Vec4::new(0.0, 0.0, 2.0, 1.0);
                l.spot_direction = Vec3::new(0.0, 0.0, -1.0);
                l.spot_cutoff = rng.range(5.0, 90.0);
                l.spot_exponent = if case % 5 == 0 {
                    128.0
                } else {
                    rng.range(0.0, 128.0)
                };
            } else {
                l.position = rng.vec3(1.0).normalize_or_zero().extend(0.0);
                l.position.z = l.position.z.abs() + 0.2;
            }
            let n = 48;
            let eye: Vec<Vec4> = (0..n)
                .map(|_| {
                    if spot {
                        // Inside a narrow region under the spotlight.
                        Vec3::new(rng.range(-0.5, 0.5), rng.range(-0.5, 0.5), -5.0).extend(1.0)
                    } else {
                        (rng.vec3(1.0) - Vec3::Z * 4.0).extend(1.0)
                    }
                })
                .collect();
            // Normals near the half vector of each vertex (for the infinite-viewer
            // case exactly computable; near it for a local viewer).
            let normals: Vec<Vec3> = eye
                .iter()
                .map(|e| {
                    let p = e.truncate();
                    let lp = s.lights[0].position;
                    let vp = if lp.w == 0.0 {
                        lp.truncate().normalize()
                    } else {
                        (lp.truncate() - p).normalize()
                    };
                    let v = if s.model.local_viewer {
                        (-p).normalize()
                    } else {
                        Vec3::Z
                    };
                    let h = (vp + v).normalize();
                    (h + rng.vec3(0.25)).normalize_or_zero()
                })
                .collect();
            let colors = vec![Vec4::ONE; n];
            compare(&s, &eye, &normals, &colors, &mut stats);
        }
        eprintln!(
            "approx vs exact, highlights and cones: max {:.4} levels, mean {:.6} levels over {} channels; \
             rounded to 8 bits: {} channels differ, by at most {}; worst: {}",
            stats.max,
            stats.mean(),
            stats.count,
            stats.rounded_off,
            stats.max_rounded,
            stats.worst
        );
        assert!(
            stats.max <= MAX_ERROR_LEVELS,
            "max {} levels: {}",
            stats.max,
            stats.worst
        );
        assert!(
            stats.mean() <= MEAN_HIGHLIGHT_ERROR_LEVELS,
            "mean {} levels",
            stats.mean()
        );
        assert!(stats.max_rounded <= 1.0);
    }

    #[test]
    fn power_table_follows_the_exact_power_at_its_edges() {
        for n in [0.0f32, 0.3, 1.0, 2.0, 40.0, 127.5, 128.0] {
            let t = PowTable::new(n);
            // 0^0 is 1 (as spec_power and Mesa); 0^n is 0 for n > 0.
            assert_eq!(t.eval(0.0), if n == 0.0 { 1.0 } else { 0.0 }, "0^{n}");
            assert_eq!(t.eval(-0.0), if n == 0.0 { 1.0 } else { 0.0 }, "(-0)^{n}");
            assert_eq!(t.eval(1.0), 1.0, "1^{n}");
            if n > 0.0 {
                assert_eq!(t.eval(-0.5), 0.0, "x < 0 gives 0 for n = {n}");
            }
            // Above 1 (unnormalized normals) the exact power is used.
            assert_eq!(t.eval(1.5), super::super::spec_power(1.5, n), "1.5^{n}");
        }
    }

    #[test]
    fn powers_left_out_as_negligible_are_below_the_threshold() {
        use super::super::approx::NEGLIGIBLE;
        for q in 4..=512 {
            let n = q as f32 * 0.25;
            let t = PowTable::new(n);
            let x = t.negligible_below();
            assert!(x > 0.0 && x < 1.0, "n = {n}: {x}");
            // Just below the threshold the exact power is at most NEGLIGIBLE.
            assert!(
                (x as f64).powf(n as f64) <= NEGLIGIBLE as f64 * 1.0001,
                "n = {n}"
            );
        }
        assert_eq!(PowTable::new(0.0).negligible_below(), 0.0);
        assert_eq!(PowTable::new(0.5).negligible_below(), 0.0);
    }

    #[test]
    fn power_tables_interpolate_within_their_bound_for_every_exponent() {
        // h^2/8 * m(m-1) with m <= 8 and h = 1/TABLE_INTERVALS, plus float rounding.
        let h = 1.0 / TABLE_INTERVALS as f64;
        let bound = h * h / 8.0 * 56.0 + 2e-6;
        let mut worst = (0.0f64, 0.0f32, 0.0f64);
        let mut exponents: Vec<f32> = (4..=512).map(|q| q as f32 * 0.25).collect();
        exponents.extend([1.0, 1.1, 1.5, 2.5, 8.01, 16.5, 63.9, 64.1, 100.3]);
        for n in exponents {
            let t = PowTable::new(n);
            for k in 0..=20_000 {
                let x = k as f64 / 20_000.0;
                let err = (t.eval(x as f32) as f64 - (x as f32 as f64).powf(n as f64)).abs();
                if err > worst.0 {
                    worst = (err, n, x);
                }
            }
        }
        assert!(
            worst.0 <= bound,
            "table error {} > {bound} at n = {}, x = {}",
            worst.0,
            worst.1,
            worst.2
        );
    }

    #[test]
    fn fast_rsqrt_is_within_its_stated_error() {
        // The bit trick's error repeats every factor of 4: check all floats of
        // [1, 4), then a sweep over the whole normal range.
        let mut worst = 0.0f64;
        let (lo, hi) = (1.0f32.to_bits(), 4.0f32.to_bits());
        for bits in (lo..hi).chain((f32::MIN_POSITIVE.to_bits()..f32::MAX.to_bits()).step_by(4099))
        {
            let x = f32::from_bits(bits);
            let exact = 1.0 / (x as f64).sqrt();
            let rel = ((rsqrt_fast(x) as f64 - exact) / exact).abs();
            worst = worst.max(rel);
        }
        assert!(worst < 1e-6, "relative error {worst}");
    }

    #[test]
    fn fast_normalize_keeps_degenerate_vectors_zero() {
        for v in [
            Vec3::ZERO,
            Vec3::new(f32::INFINITY, 0.0, 0.0),
            Vec3::new(f32::NAN, 1.0, 0.0),
            Vec3::new(1e30, 1e30, 1e30),
            Vec3::new(1e-30, 0.0, 0.0),
        ] {
            let u = normalize_fast(v);
            assert!(
                u == Vec3::ZERO || (u.length() - 1.0).abs() < 1e-6,
                "{v:?} -> {u:?}"
            );
            assert!(u.is_finite(), "{v:?} -> {u:?}");
        }
        assert_eq!(normalize_fast(Vec3::ZERO), Vec3::ZERO);
        assert_eq!(normalize_fast(Vec3::new(f32::NAN, 0.0, 0.0)), Vec3::ZERO);
        let u = normalize_fast(Vec3::new(3.0, 0.0, 4.0));
        assert!((u - Vec3::new(0.6, 0.0, 0.8)).length() < 1e-6);
    }

    /// Bad input never crashes and never leaves NaN: zero, huge, NaN and
    /// infinite normals and positions, a light at the vertex, zero attenuation.
    #[test]
    fn approx_path_survives_degenerate_input() {
        let mut rng = Rng(0x0123_4567_89AB_CDEF);
        for _ in 0..100 {
            let mut s = random_state(&mut rng);
            s.lights[1].enabled = true;
            s.lights[1].position = Vec4::new(0.0, 0.0, -5.0, 1.0); // at vertex 0
            s.lights[1].constant_attenuation = 0.0;
            s.lights[1].linear_attenuation = 0.0;
            s.lights[1].quadratic_attenuation = 0.0;
            let eye = [
                Vec4::new(0.0, 0.0, -5.0, 1.0),
                Vec4::new(1e30, -1e30, 1e30, 1.0),
                Vec4::new(f32::NAN, 0.0, -1.0, 1.0),
                Vec4::new(f32::INFINITY, 0.0, -1.0, 1.0),
                Vec4::new(0.0, 0.0, -1.0, 0.0),
                Vec4::new(1.0, 2.0, -3.0, 1e-30),
            ];
            let normals = [
                Vec3::ZERO,
                Vec3::new(1e30, 0.0, 0.0),
                Vec3::new(f32::NAN, 0.0, 1.0),
                Vec3::new(0.0, f32::INFINITY, 0.0),
                Vec3::new(0.0, 0.0, 1.0),
                Vec3::new(0.0, 1e-30, 0.0),
            ];
            let colors = [Vec4::ONE; 6];
            let mut cache = ApproxCache::default();
            cache.prepare(&s);
            let mut out = [LitColor {
                primary: Vec4::ZERO,
                secondary: Vec4::ZERO,
            }; 6];
            for back in [false, true] {
                let mat = if back {
                    &s.materials.back
                } else {
                    &s.materials.front
                };
                cache.run(mat, back, Vertices::new(&eye, &normals, &colors), &mut out);
                for c in &out {
                    for v in [c.primary, c.secondary] {
                        assert!(
                            v.is_finite() && v.cmpge(Vec4::ZERO).all() && v.cmple(Vec4::ONE).all(),
                            "{c:?}"
                        );
                    }
                }
            }
        }
    }

    /// Whole exponents take the exact path's squaring, bit for bit (no table).
    #[test]
    fn whole_exponents_are_exact() {
        for n in [1.0f32, 2.0, 5.0, 40.0, 127.0, 128.0] {
            let t = PowTable::new(n);
            assert!(!t.is_table(), "n = {n}");
            for k in 0..=4096 {
                let x = k as f32 / 4096.0;
                assert_eq!(
                    t.eval(x).to_bits(),
                    super::super::spec_power(x, n).to_bits(),
                    "{x}^{n}"
                );
            }
        }
        assert!(PowTable::new(40.5).is_table());
    }

    /// `prepare_at` rebuilds only when the generation changes: the same generation
    /// keeps the state it was built from (even if `state` differs), a new one
    /// rebuilds.
    #[test]
    fn approx_cache_rebuilds_only_on_a_new_generation() {
        let mut s = LightingState {
            enabled: true,
            ..Default::default()
        };
        s.lights[0].enabled = true;
        let eye = [Vec4::new(0.0, 0.0, -2.0, 1.0)];
        let (normals, colors) = ([Vec3::Z], [Vec4::ONE]);
        let mut out = [LitColor {
            primary: Vec4::ZERO,
            secondary: Vec4::ZERO,
        }];
        let mut cache = ApproxCache::default();
        let mut lit = |cache: &mut ApproxCache, s: &LightingState, generation| {
            cache.prepare_at(s, generation);
            cache.run(
                &s.materials.front,
                false,
                Vertices::new(&eye, &normals, &colors),
                &mut out,
            );
            out[0].primary.x
        };
        let on = lit(&mut cache, &s, 7);
        s.lights[0].enabled = false;
        assert_eq!(lit(&mut cache, &s, 7), on, "same generation: not rebuilt");
        let off = lit(&mut cache, &s, 8);
        assert!(on > off + 0.5, "{on} {off}");
    }

    /// Every lighting change through the context bumps the generation the
    /// approximate path compares.
    #[test]
    fn lighting_changes_bump_the_generation() {
        let mut c = crate::core::context::Context::new(4, 4, 16);
        let g0 = c.lighting_generation;
        c.lighting_mut().model.local_viewer = true;
        assert_ne!(c.lighting_generation, g0);
        let g1 = c.lighting_generation;
        let _ = c.lighting();
        assert_eq!(c.lighting_generation, g1);
    }

    /// The cache rebuilds when the light state changes and keeps a bounded
    /// number of shininess tables.
    #[test]
    fn approx_cache_follows_state_changes() {
        let mut s = LightingState {
            enabled: true,
            ..Default::default()
        };
        s.lights[0].enabled = true;
        let eye = [Vec4::new(0.0, 0.0, -2.0, 1.0)];
        let normals = [Vec3::Z];
        let colors = [Vec4::ONE];
        let mut out = [LitColor {
            primary: Vec4::ZERO,
            secondary: Vec4::ZERO,
        }];
        let mut cache = ApproxCache::default();
        cache.prepare(&s);
        cache.run(
            &s.materials.front,
            false,
            Vertices::new(&eye, &normals, &colors),
            &mut out,
        );
        let lit = out[0].primary;
        s.lights[0].enabled = false;
        cache.prepare(&s);
        cache.run(
            &s.materials.front,
            false,
            Vertices::new(&eye, &normals, &colors),
            &mut out,
        );
        let dark = out[0].primary;
        assert!(lit.x > dark.x + 0.5, "{lit:?} {dark:?}");
        s.lights[0].enabled = true;
        for k in 0..100 {
            let mut m = s.materials.front;
            m.shininess = k as f32;
            m.specular = Vec4::ONE;
            cache.prepare(&s);
            cache.run(&m, false, Vertices::new(&eye, &normals, &colors), &mut out);
            let g = light_vertex(&s.lights, &s.model, &m, eye[0], normals[0]);
            assert!((out[0].primary - g.primary).abs().max_element() * 255.0 <= MAX_ERROR_LEVELS);
        }
    }
}

/// The specular power never leaves a subnormal (whole and non-integer
/// exponents), stays within about `POWER_FLOOR` of the exact power, and is the
/// plain product chain wherever its base is not cut; 0^0 is still 1.
#[test]
fn specular_powers_are_cut_not_subnormal() {
    use super::{cut, spec_power, whole_power_cutoff, POWER_FLOOR};
    assert_eq!(POWER_FLOOR, 2f32.powi(-60));
    assert_eq!(cut(POWER_FLOOR, POWER_FLOOR), POWER_FLOOR);
    assert_eq!(cut(-POWER_FLOOR, POWER_FLOOR), -POWER_FLOOR);
    assert_eq!(cut(POWER_FLOOR * 0.999, POWER_FLOOR).to_bits(), 0);
    assert_eq!(cut(-1e-30, POWER_FLOOR).to_bits(), 0);
    assert_eq!(cut(-0.0, POWER_FLOOR).to_bits(), 0);
    assert!(cut(f32::NAN, POWER_FLOOR).is_nan());
    assert_eq!(cut(f32::INFINITY, POWER_FLOOR), f32::INFINITY);
    assert_eq!(spec_power(0.0, 0.0), 1.0);
    assert_eq!(whole_power_cutoff(1), POWER_FLOOR);
    assert_eq!(whole_power_cutoff(60), 0.5);
    let mut tiny = 0;
    for n in [1.0f32, 2.0, 5.0, 8.0, 40.0, 127.0, 128.0, 40.5, 3.25] {
        for k in 0..=20_000 {
            // Dense near 0, where the powers underflow.
            let x = (k as f32 / 20_000.0).powi(3);
            let p = spec_power(x, n);
            assert!(p == 0.0 || p.is_normal(), "{x}^{n} = {p:e}");
            let exact = (x as f64).powf(n as f64);
            let floor = POWER_FLOOR as f64 * 1.001;
            assert!((p as f64 - exact).abs() <= floor + exact * 1e-5, "{x}^{n}");
            if exact < POWER_FLOOR as f64 {
                tiny += 1;
            }
            if n == n.trunc() && x >= whole_power_cutoff(n as u32) {
                // The plain chain where the base is not cut.
                let (mut m, mut b, mut r) = (n as u32, x, 1.0f32);
                while m != 0 {
                    if m & 1 != 0 {
                        r *= b;
                    }
                    m >>= 1;
                    b *= b;
                }
                assert_eq!(p.to_bits(), r.to_bits(), "{x}^{n}");
            }
        }
    }
    assert!(tiny > 10_000, "{tiny}");
}
