//! The block kernels of [`super`] against the reference equation
//! (`general::light_vertex`), bit for bit: batch lengths that are not a multiple
//! of the block width, homogeneous eye positions, zero and non-finite inputs,
//! and both kernel builds (AVX2 where the CPU has it, and the portable one).

use super::{CompiledLighting, Kernel, Scratch};
use crate::core::light::{Light, LightModel, LightingState, Material};
use crate::core::lighting::general::light_vertex;
use crate::core::lighting::LitColor;
use crate::core::lighting::Vertices;
use crate::core::types::{ColorMaterialMode, Face};
use glam::{Vec3, Vec4};

use crate::core::lighting::test_rng::Rng;

fn material(rng: &mut Rng) -> Material {
    Material {
        ambient: rng.color(),
        diffuse: rng.color(),
        specular: rng.color(),
        emission: rng.color() * 0.3,
        shininess: match (rng.unit() * 4.0) as u32 {
            0 => 0.0,
            1 => (rng.unit() * 128.0).floor(),
            _ => rng.range(0.0, 128.0),
        },
    }
}

fn state(rng: &mut Rng) -> LightingState {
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
    s.materials.front = material(rng);
    s.materials.back = material(rng);
    for (i, l) in s.lights.iter_mut().enumerate() {
        *l = Light::new(i);
        l.enabled = rng.chance(0.7);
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
            l.spot_cutoff = rng.range(0.0, 90.0);
            l.spot_exponent = if rng.chance(0.3) {
                0.0
            } else {
                rng.range(0.0, 128.0)
            };
            l.spot_direction = rng.vec3(1.0);
        }
        if rng.chance(0.5) {
            // Includes the all-zero coefficients (infinite attenuation, kept finite).
            l.constant_attenuation = if rng.chance(0.1) {
                0.0
            } else {
                rng.range(0.0, 2.0)
            };
            l.linear_attenuation = if rng.chance(0.3) {
                0.0
            } else {
                rng.range(0.0, 1.0)
            };
            l.quadratic_attenuation = if rng.chance(0.3) {
                0.0
            } else {
                rng.range(0.0, 0.5)
            };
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

/// An eye-space vertex: mostly ordinary, sometimes homogeneous (w not 1, or 0),
/// at the light, or non-finite.
fn eye_vertex(rng: &mut Rng, lights: &[Light]) -> Vec4 {
    match (rng.unit() * 20.0) as u32 {
        0 => Vec4::new(f32::NAN, 1.0, -3.0, 1.0),
        1 => Vec4::new(f32::INFINITY, 0.0, -3.0, 1.0),
        2 => lights[0].position.truncate().extend(1.0),
        3 => (rng.vec3(4.0) - Vec3::Z * 5.0).extend(0.0),
        4..=6 => (rng.vec3(4.0) - Vec3::Z * 5.0).extend(rng.range(0.25, 3.0)),
        _ => (rng.vec3(4.0) - Vec3::Z * 5.0).extend(1.0),
    }
}

fn normal(rng: &mut Rng) -> Vec3 {
    match (rng.unit() * 20.0) as u32 {
        0 => Vec3::ZERO,
        1 => Vec3::new(f32::NAN, 0.0, 1.0),
        _ => rng.vec3(1.5),
    }
}

fn bits(c: &LitColor) -> [[u32; 4]; 2] {
    [
        c.primary.to_array().map(f32::to_bits),
        c.secondary.to_array().map(f32::to_bits),
    ]
}

fn kernels() -> Vec<Kernel> {
    let mut k = vec![Kernel::Portable];
    if Kernel::detect() == Kernel::Avx2 {
        k.push(Kernel::Avx2);
    }
    k
}

#[test]
fn block_kernels_equal_general_bit_for_bit_on_any_batch_length() {
    let mut rng = Rng(0x2545_F491_4F6C_DD1D);
    let mut checked = 0usize;
    // One scratch for every batch, as the pipeline reuses it.
    let mut scratch = Scratch::default();
    for round in 0..300 {
        let s = state(&mut rng);
        let compiled = CompiledLighting::compile(&s);
        let n = 1 + round % 21;
        let eye: Vec<Vec4> = (0..n).map(|_| eye_vertex(&mut rng, &s.lights)).collect();
        let normals: Vec<Vec3> = (0..n).map(|_| normal(&mut rng)).collect();
        let colors: Vec<Vec4> = (0..n).map(|_| rng.color()).collect();
        for back in [false, true] {
            let mut expect = Vec::with_capacity(n);
            for k in 0..n {
                let mut m = s.materials;
                if s.color_material.enabled {
                    m.apply_color(s.color_material.face, s.color_material.mode, colors[k]);
                }
                let (mm, nn) = if back {
                    (&m.back, -normals[k])
                } else {
                    (&m.front, normals[k])
                };
                expect.push(light_vertex(&s.lights, &s.model, mm, eye[k], nn));
            }
            let mat = if back {
                &s.materials.back
            } else {
                &s.materials.front
            };
            for kernel in kernels() {
                let sentinel = LitColor {
                    primary: Vec4::splat(-7.0),
                    secondary: Vec4::splat(-7.0),
                };
                // One extra slot: the kernel must write exactly `n` colours.
                let mut out = vec![sentinel; n + 1];
                compiled.run_with(
                    kernel,
                    mat,
                    back,
                    Vertices::new(&eye, &normals, &colors),
                    &mut scratch,
                    &mut out,
                );
                for k in 0..n {
                    assert_eq!(
                        bits(&out[k]),
                        bits(&expect[k]),
                        "{kernel:?} round {round} vertex {k} of {n}, back {back}: {:?} vs {:?}",
                        out[k],
                        expect[k]
                    );
                    checked += 1;
                }
                assert_eq!(out[n], sentinel, "{kernel:?} wrote past the batch");
            }
        }
    }
    assert!(checked > 5000, "only {checked} vertices compared");
}

#[test]
fn mismatched_slice_lengths_light_only_the_common_prefix() {
    let mut rng = Rng(7);
    let s = state(&mut rng);
    let compiled = CompiledLighting::compile(&s);
    let eye = vec![Vec4::new(0.0, 0.0, -5.0, 1.0); 9];
    let normals = vec![Vec3::Z; 5];
    let colors = vec![Vec4::ONE; 9];
    let sentinel = LitColor {
        primary: Vec4::splat(-7.0),
        secondary: Vec4::splat(-7.0),
    };
    for kernel in kernels() {
        let mut out = vec![sentinel; 9];
        compiled.run_with(
            kernel,
            &s.materials.front,
            false,
            Vertices::new(&eye, &normals, &colors),
            &mut Scratch::default(),
            &mut out,
        );
        assert!(out[..5].iter().all(|c| *c != sentinel));
        assert!(out[5..].iter().all(|c| *c == sentinel));
    }
}

/// Lights `n` random vertices with both kernels and both faces and compares
/// each colour with the reference equation.
fn check_against_general(s: &LightingState, n: usize, rng: &mut Rng, what: &str) {
    let compiled = CompiledLighting::compile(s);
    let eye: Vec<Vec4> = (0..n).map(|_| eye_vertex(rng, &s.lights)).collect();
    let normals: Vec<Vec3> = (0..n).map(|_| normal(rng)).collect();
    let colors: Vec<Vec4> = (0..n).map(|_| rng.color()).collect();
    let mut scratch = Scratch::default();
    for back in [false, true] {
        let mat = if back {
            &s.materials.back
        } else {
            &s.materials.front
        };
        for kernel in kernels() {
            let mut out = vec![
                LitColor {
                    primary: Vec4::ZERO,
                    secondary: Vec4::ZERO,
                };
                n
            ];
            compiled.run_with(
                kernel,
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
                let (mm, nn) = if back {
                    (&m.back, -normals[k])
                } else {
                    (&m.front, normals[k])
                };
                let want = light_vertex(&s.lights, &s.model, mm, eye[k], nn);
                assert_eq!(
                    bits(&out[k]),
                    bits(&want),
                    "{what}: {kernel:?} vertex {k} of {n}, back {back}: {:?} vs {:?}",
                    out[k],
                    want
                );
            }
        }
    }
}

#[test]
fn every_whole_specular_exponent_matches_general() {
    // The block kernel splits a whole exponent into its trailing zeros and the
    // rest; every exponent from 0 to 128 (and a few real ones) must give the
    // reference's bits.
    let mut rng = Rng(0x5DEE_CE66_D1CE_4E5B);
    let exponents = (0..=128).map(|e| e as f32).chain([0.5, 7.25, 127.9, 128.5]);
    for e in exponents {
        let mut s = state(&mut rng);
        s.materials.front.shininess = e;
        s.materials.back.shininess = e;
        // At least one light, so the specular term is evaluated.
        s.lights[0].enabled = true;
        check_against_general(&s, 11, &mut rng, &format!("shininess {e}"));
    }
}

#[test]
fn long_batches_across_block_groups_match_general() {
    // A strip of a sphere (130 vertices) and batches longer than one group of
    // blocks, under every kind of light the kernel specializes.
    let mut rng = Rng(0xA076_1D64_78BD_642F);
    for round in 0..24 {
        let mut s = state(&mut rng);
        for (i, l) in s.lights.iter_mut().enumerate() {
            // Rounds cycle through directional, positional, attenuated
            // (each coefficient alone and together) and spot lights.
            l.enabled = i <= round % 8;
            match (round + i) % 5 {
                0 => l.position.w = 0.0,
                1 => l.position.w = 1.0,
                2 => {
                    l.position.w = 1.0;
                    (
                        l.constant_attenuation,
                        l.linear_attenuation,
                        l.quadratic_attenuation,
                    ) = (1.0, 0.05, 0.0);
                }
                3 => {
                    l.position.w = 1.0;
                    (
                        l.constant_attenuation,
                        l.linear_attenuation,
                        l.quadratic_attenuation,
                    ) = (0.5, 0.0, 0.2);
                }
                _ => {
                    l.spot_cutoff = 30.0;
                    l.spot_exponent = 2.0;
                }
            }
        }
        let n = [130, 129, 136, 300][round % 4];
        check_against_general(&s, n, &mut rng, &format!("round {round}"));
    }
}
