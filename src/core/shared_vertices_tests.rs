//! Strips that share vertices with the strip before them
//! (`core::shared_vertices`) draw the same bytes as strips that record and
//! light their own: a sphere by stacks, rows in both orders, under lighting
//! that uses every term (positional, spot, attenuated and directional lights,
//! local viewer, separate specular), lit at once or by the bin, flat and
//! smooth; with what must stop the sharing between strips (a material or a
//! modelview change, a bin flushed, two-sided lighting, colour material); and
//! the sharing happens where it should.

use crate::core::context::MatrixMode;
use crate::core::context::{Cap, Context};
use crate::core::light::{LightParam, MaterialParam};
use crate::core::types::{ColorMaterialMode, Face, Primitive, ShadeModel};
use crate::raster::frame::LightLaterMode;
use glam::{Mat4, Vec3, Vec4};

const SIZE: i32 = 96;

#[derive(Clone, Copy, Debug, Default)]
struct Setup {
    /// Each strip takes the lower row's vertex first (else the upper's).
    lower_first: bool,
    light_later: bool,
    flat: bool,
    two_side: bool,
    color_material: bool,
    /// Change the material (to the same values every other time) before
    /// every third strip.
    material_between: bool,
    /// Rotate the modelview a little before every fourth strip.
    turn_between: bool,
    local_viewer: bool,
    /// Draw a point (which flushes the queued bin) before every fifth strip.
    point_between: bool,
}

/// The point and normal of a unit sphere at stack row `r` of `rows`,
/// slice `s` of `slices`.
fn sphere(r: usize, s: usize, rows: usize, slices: usize) -> Vec3 {
    let phi = std::f32::consts::PI * r as f32 / rows as f32;
    let theta = std::f32::consts::TAU * s as f32 / slices as f32;
    Vec3::new(phi.sin() * theta.cos(), phi.sin() * theta.sin(), phi.cos())
}

/// Draws three spheres (one strip per stack) and returns the image and how
/// many vertices were shared.
fn render(s: Setup, share: bool) -> (Vec<[u8; 4]>, u64) {
    let mut c = Context::new(SIZE, SIZE, 24);
    c.share_strip_vertices = share;
    c.fb.light_mode = if s.light_later {
        LightLaterMode::Always
    } else {
        LightLaterMode::Never
    };
    c.matrix_mode = MatrixMode::Projection;
    c.frustum(-0.6, 0.6, -0.6, 0.6, 1.0, 10.0).unwrap();
    c.matrix_mode = MatrixMode::Modelview;
    c.clear(true, true);
    c.raster.cull_enabled = true;
    c.raster.cull_face = Face::Back;
    c.set_enabled(Cap::DepthTest, true).unwrap();
    if s.flat {
        c.raster.shade_model = ShadeModel::Flat;
    }
    c.set_enabled(Cap::Lighting, true).unwrap();
    let lights = [
        (Vec4::new(2.0, 1.0, 1.0, 1.0), Vec4::new(0.9, 0.4, 0.3, 1.0)),
        (
            Vec4::new(-1.0, 2.0, 0.5, 1.0),
            Vec4::new(0.3, 0.9, 0.4, 1.0),
        ),
        (
            Vec4::new(-0.3, -0.5, 1.0, 0.0),
            Vec4::new(0.4, 0.4, 0.9, 1.0),
        ),
    ];
    for (i, (p, col)) in lights.into_iter().enumerate() {
        c.set_enabled(Cap::Light(i), true).unwrap();
        c.light(i, LightParam::Position(p)).unwrap();
        c.light(i, LightParam::Diffuse(col)).unwrap();
        c.light(i, LightParam::Specular(col)).unwrap();
    }
    c.light(0, LightParam::LinearAttenuation(0.2)).unwrap();
    c.light(1, LightParam::SpotDirection(Vec3::new(1.0, -1.0, -1.0)))
        .unwrap();
    c.light(1, LightParam::SpotCutoff(60.0)).unwrap();
    c.light(1, LightParam::SpotExponent(3.0)).unwrap();
    c.lighting_mut().model.local_viewer = s.local_viewer;
    c.lighting_mut().model.separate_specular = true;
    c.lighting_mut().model.two_side = s.two_side;
    c.material(
        Face::FrontAndBack,
        MaterialParam::Specular(Vec4::splat(0.8)),
    )
    .unwrap();
    c.material(Face::FrontAndBack, MaterialParam::Shininess(23.5))
        .unwrap();
    if s.color_material {
        c.color_material(Face::Front, ColorMaterialMode::Diffuse);
        c.set_enabled(Cap::ColorMaterial, true).unwrap();
    }
    let (rows, slices) = (12, 20);
    let mut strip = 0;
    for (k, centre) in [(-0.9f32, -0.4f32), (0.8, -0.2), (0.0, 0.7)]
        .into_iter()
        .enumerate()
    {
        c.push_matrix().unwrap();
        c.mult_matrix(Mat4::from_translation(Vec3::new(
            centre.0,
            centre.1,
            -3.5 - k as f32,
        )));
        c.mult_matrix(Mat4::from_rotation_x(0.4 + k as f32));
        c.mult_matrix(Mat4::from_scale(Vec3::splat(0.7)));
        for r in 0..rows {
            if s.material_between && strip % 3 == 0 {
                let d = if strip % 2 == 0 { 0.6 } else { 0.7 };
                c.material(
                    Face::Front,
                    MaterialParam::Diffuse(Vec4::new(d, 0.5, 0.4, 1.0)),
                )
                .unwrap();
            }
            if s.turn_between && strip % 4 == 3 {
                c.mult_matrix(Mat4::from_rotation_z(0.05));
            }
            if s.point_between && strip % 5 == 4 {
                c.begin(Primitive::Points).unwrap();
                c.vertex(Vec4::new(0.0, 0.0, 0.0, 1.0));
                c.end().unwrap();
            }
            strip += 1;
            c.begin(Primitive::TriangleStrip).unwrap();
            for sl in 0..=slices {
                let rows_in_order = if s.lower_first {
                    [r + 1, r]
                } else {
                    [r, r + 1]
                };
                for row in rows_in_order {
                    let p = sphere(row, sl, rows, slices);
                    c.set_color(Vec4::new(0.5 + 0.5 * p.x, 0.5, 0.5 - 0.4 * p.y, 1.0));
                    c.set_normal(p);
                    c.vertex(p.extend(1.0));
                }
            }
            c.end().unwrap();
        }
        c.pop_matrix().unwrap();
    }
    assert_eq!(c.take_error(), None);
    let shared = c
        .pipe
        .as_ref()
        .and_then(|p| p.assembly.as_ref())
        .map_or(0, |a| a.shared.shared);
    (c.fb.get().color.to_vec(), shared)
}

fn check(s: Setup) -> u64 {
    let (with, shared) = render(s, true);
    let (without, none) = render(s, false);
    assert_eq!(none, 0, "{s:?}: shared with sharing off");
    let lit = with.iter().filter(|p| p[..3] != [0, 0, 0]).count();
    assert!(lit > 1200, "{s:?}: the spheres cover {lit} pixels");
    let diff = with.iter().zip(&without).filter(|(a, b)| a != b).count();
    assert_eq!(
        diff, 0,
        "{s:?}: {diff} pixels differ when strips share vertices"
    );
    shared
}

#[test]
fn strips_that_share_rows_draw_what_strips_that_do_not_draw() {
    for lower_first in [false, true] {
        for light_later in [false, true] {
            for flat in [false, true] {
                for local_viewer in [false, true] {
                    let s = Setup {
                        lower_first,
                        light_later,
                        flat,
                        local_viewer,
                        ..Setup::default()
                    };
                    // Most drawn vertices of the inner rows: the spheres'
                    // visible sides have about 330 (3 x 11 rows x 10).
                    let shared = check(s);
                    assert!(shared > 200, "{s:?}: only {shared} vertices shared");
                }
            }
        }
    }
}

#[test]
fn what_changes_between_strips_stops_the_sharing_there() {
    for light_later in [false, true] {
        let base = Setup {
            light_later,
            ..Setup::default()
        };
        let all = check(base);
        // A material or modelview change, or a new bin: fewer shared, the
        // same bytes.
        for s in [
            Setup {
                point_between: true,
                ..base
            },
            Setup {
                material_between: true,
                ..base
            },
            Setup {
                turn_between: true,
                ..base
            },
        ] {
            let shared = check(s);
            assert!(
                shared > 0 && shared < all,
                "{s:?}: {shared} shared of {all}"
            );
        }
        // Two-sided lighting and colour material: none shared.
        for s in [
            Setup {
                two_side: true,
                ..base
            },
            Setup {
                color_material: true,
                ..base
            },
        ] {
            assert_eq!(check(s), 0, "{s:?}");
        }
    }
}
