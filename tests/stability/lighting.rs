//! Lighting where the equation of OpenGL 1.5 section 2.14.1 degenerates: zero
//! vectors, zero denominators, `0^0`, extreme spot parameters, grazing light.

use super::scene::*;
use super::target::*;
use gl_lite::ffi::enums::*;
use gl_lite::ffi::gl::*;

/// Renders `draw` into a fresh 64 x 64 target with the 2D ortho projection and
/// the standard lighting set up.
pub fn render_lit(draw: impl FnOnce()) -> Image {
    let t = Target::new(64, 64);
    ortho2d();
    standard_lighting();
    draw();
    assert_eq!(errors(), vec![], "GL errors while drawing");
    t.finish()
}

fn full_quad() {
    quad(-1.0, -1.0, 1.0, 1.0, 0.0);
}

/// The most a vertex can get from light 0 with the standard material: everything saturated below 1.
fn brightest() -> [u8; 3] {
    let a = ambient_only_colour();
    rgb8(std::array::from_fn(|c| a[c] + DIFFUSE[c] + SPECULAR[c]))
}

// ---- zero-length normals (section 2.11.3) ----

#[test]
fn zero_normal_without_normalize_gives_emission_and_ambient_only() {
    let _s = serial();
    let img = render_lit(|| {
        lightv(GL_LIGHT0, GL_POSITION, [0.0, 0.0, 1.0, 1.0]);
        glNormal3f(0.0, 0.0, 0.0);
        full_quad();
    });
    assert_uniform(&img, rgb8(ambient_only_colour()), 1, 64 * 64, "zero normal");
    // Control: with a real normal the light adds a lot, so the test above is not vacuous.
    let lit = render_lit(|| {
        lightv(GL_LIGHT0, GL_POSITION, [0.0, 0.0, 1.0, 1.0]);
        glNormal3f(0.0, 0.0, 1.0);
        full_quad();
    });
    assert!(lit.rgb(32, 32)[1] as i32 - img.rgb(32, 32)[1] as i32 > 50);
}

#[test]
fn zero_normal_with_normalize_stays_zero_and_gives_emission_and_ambient_only() {
    let _s = serial();
    let img = render_lit(|| {
        glEnable(GL_NORMALIZE);
        lightv(GL_LIGHT0, GL_POSITION, [0.0, 0.0, 1.0, 1.0]);
        glScalef(4.0, 4.0, 4.0);
        glNormal3f(0.0, 0.0, 0.0);
        quad(-0.25, -0.25, 0.25, 0.25, 0.0);
    });
    assert_uniform(
        &img,
        rgb8(ambient_only_colour()),
        1,
        64 * 64,
        "zero normal, GL_NORMALIZE",
    );
}

#[test]
fn zero_normal_with_rescale_normal_gives_emission_and_ambient_only() {
    let _s = serial();
    let img = render_lit(|| {
        glEnable(GL_RESCALE_NORMAL);
        lightv(GL_LIGHT0, GL_POSITION, [0.0, 0.0, 1.0, 1.0]);
        glScalef(4.0, 4.0, 4.0);
        glNormal3f(0.0, 0.0, 0.0);
        quad(-0.25, -0.25, 0.25, 0.25, 0.0);
    });
    assert_uniform(
        &img,
        rgb8(ambient_only_colour()),
        1,
        64 * 64,
        "zero normal, GL_RESCALE_NORMAL",
    );
}

#[test]
fn sphere_with_some_zero_normals_under_normalize_has_no_garbage_pixels() {
    let _s = serial();
    let img = render_lit(|| {
        glEnable(GL_NORMALIZE);
        glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 10.0);
        lightv(GL_LIGHT0, GL_POSITION, [1.0, 1.0, 2.0, 0.0]);
        // Every third vertex has a zero normal.
        let mut k = 0;
        for i in 0..12 {
            glBegin(GL_TRIANGLE_STRIP);
            for j in 0..=24 {
                for di in [1, 0] {
                    let p = std::f32::consts::PI * ((i + di) as f32 / 12.0 - 0.5);
                    let t = std::f32::consts::TAU * j as f32 / 24.0;
                    let n = [p.cos() * t.sin(), p.sin(), p.cos() * t.cos()];
                    k += 1;
                    if k % 3 == 0 {
                        glNormal3f(0.0, 0.0, 0.0);
                    } else {
                        glNormal3f(n[0], n[1], n[2]);
                    }
                    glVertex3f(0.9 * n[0], 0.9 * n[1], 0.9 * n[2]);
                }
            }
            glEnd();
        }
    });
    assert_between(
        &img,
        rgb8(base_colour()),
        brightest(),
        1,
        "sphere with zero normals",
    );
    assert!(img.count_non_bg() > 2000);
}

// ---- a positional light exactly at a vertex (VP = 0) ----

/// A fan of 16 triangles around an apex at the origin, ring of radius 2 at z = -0.5,
/// normal +z; each triangle lists the apex last (its provoking vertex).
fn apex_fan() {
    glNormal3f(0.0, 0.0, 1.0);
    glBegin(GL_TRIANGLES);
    for i in 0..16 {
        let a = |k: i32| std::f32::consts::TAU * k as f32 / 16.0;
        glVertex3f(2.0 * a(i).cos(), 2.0 * a(i).sin(), -0.5);
        glVertex3f(2.0 * a(i + 1).cos(), 2.0 * a(i + 1).sin(), -0.5);
        glVertex3f(0.0, 0.0, 0.0);
    }
    glEnd();
}

#[test]
fn light_exactly_at_a_vertex_gives_that_vertex_its_ambient_term_only() {
    let _s = serial();
    let img = render_lit(|| {
        glShadeModel(GL_FLAT);
        lightv(GL_LIGHT0, GL_POSITION, [0.0, 0.0, 0.0, 1.0]);
        glLightf(GL_LIGHT0, GL_LINEAR_ATTENUATION, 1.0); // d = 0: attenuation 1/(1 + 0)
        apex_fan();
    });
    assert_uniform(
        &img,
        rgb8(ambient_only_colour()),
        1,
        64 * 64,
        "light at the provoking vertex",
    );
}

#[test]
fn light_exactly_at_a_vertex_smooth_shading_stays_between_ambient_and_lit() {
    let _s = serial();
    for local_viewer in [0, 1] {
        let img = render_lit(|| {
            glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, local_viewer);
            lightv(GL_LIGHT0, GL_POSITION, [0.0, 0.0, 0.0, 1.0]);
            apex_fan();
        });
        let a = rgb8(ambient_only_colour());
        assert_between(&img, a, brightest(), 1, "light at the apex");
        for (x, y) in [(31, 31), (32, 31), (31, 32), (32, 32)] {
            assert_rgb(img.rgb(x, y), a, 2, "pixel next to the apex");
        }
        // The ring, lit from above, is brighter.
        assert!(img.rgb(1, 32)[0] > a[0] + 20);
    }
}

#[test]
fn spotlight_exactly_at_a_vertex_contributes_nothing_there() {
    let _s = serial();
    let img = render_lit(|| {
        glShadeModel(GL_FLAT);
        lightv(GL_LIGHT0, GL_POSITION, [0.0, 0.0, 0.0, 1.0]);
        lightv(GL_LIGHT0, GL_SPOT_DIRECTION, [0.0, 0.0, -1.0, 0.0]);
        glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 45.0);
        apex_fan();
    });
    // No direction to the light: outside every cone, so not even the light's ambient (Mesa agrees).
    assert_uniform(
        &img,
        rgb8(base_colour()),
        1,
        64 * 64,
        "spotlight at the vertex",
    );
}

// ---- attenuation ----

#[test]
fn all_attenuation_constants_zero_saturates_lit_terms_and_keeps_black_terms_black() {
    let _s = serial();
    let img = render_lit(|| {
        lightv(GL_LIGHT0, GL_POSITION, [0.0, 0.0, 1.0, 1.0]);
        glLightf(GL_LIGHT0, GL_CONSTANT_ATTENUATION, 0.0);
        glLightf(GL_LIGHT0, GL_LINEAR_ATTENUATION, 0.0);
        glLightf(GL_LIGHT0, GL_QUADRATIC_ATTENUATION, 0.0);
        lightv(GL_LIGHT0, GL_AMBIENT, [0.0, 0.0, 0.0, 1.0]);
        matv(GL_FRONT, GL_DIFFUSE, [0.0, 0.4, 0.0, 1.0]);
        matv(GL_FRONT, GL_SPECULAR, [0.0, 0.0, 0.0, 1.0]);
        glNormal3f(0.0, 0.0, 1.0);
        full_quad();
    });
    // 1/0 is kept finite (f32::MAX): a lit term saturates, a term whose colour is 0 stays 0.
    // (Mesa multiplies 0 by infinity: NaN, stored as 255 - not followed, see the file comment.)
    let b = rgb8(base_colour());
    assert_uniform(&img, [b[0], 255, b[2]], 1, 64 * 64, "attenuation 1/0");
    assert_eq!(errors(), vec![]);
}

#[test]
fn zero_constant_attenuation_with_the_light_at_a_vertex_saturates_without_nan() {
    let _s = serial();
    let img = render_lit(|| {
        glShadeModel(GL_FLAT);
        lightv(GL_LIGHT0, GL_POSITION, [0.0, 0.0, 0.0, 1.0]);
        glLightf(GL_LIGHT0, GL_CONSTANT_ATTENUATION, 0.0);
        glLightf(GL_LIGHT0, GL_QUADRATIC_ATTENUATION, 1.0);
        apex_fan();
    });
    // d = 0: 1/0 again; the light's ambient term (all channels but blue non-zero) saturates.
    let b = rgb8(base_colour());
    assert_uniform(
        &img,
        [255, 255, b[2]],
        1,
        64 * 64,
        "light at the vertex, 1/d^2",
    );
}

// ---- shininess ----

/// Directional light along +x and a normal at 45 degrees between +x and -z: N.L = 0.7071
/// and, with an infinite viewer, H = (1, 0, 1)/sqrt 2, so N.H = 0 exactly.
fn n_dot_h_zero(shininess: f32) -> Image {
    render_lit(|| {
        lightv(GL_LIGHT0, GL_POSITION, [1.0, 0.0, 0.0, 0.0]);
        glMaterialf(GL_FRONT, GL_SHININESS, shininess);
        glNormal3f(
            std::f32::consts::FRAC_1_SQRT_2,
            0.0,
            -std::f32::consts::FRAC_1_SQRT_2,
        );
        full_quad();
    })
}

fn diffuse_45() -> [f32; 3] {
    let a = ambient_only_colour();
    std::array::from_fn(|c| a[c] + DIFFUSE[c] * std::f32::consts::FRAC_1_SQRT_2)
}

#[test]
fn shininess_zero_with_n_dot_h_zero_gives_full_specular() {
    let _s = serial();
    // 0^0 = 1 (Mesa and IEEE pow): the whole specular colour is added.
    let d = diffuse_45();
    let want = rgb8(std::array::from_fn(|c| d[c] + SPECULAR[c]));
    assert_uniform(&n_dot_h_zero(0.0), want, 1, 64 * 64, "0^0");
}

#[test]
fn shininess_128_with_n_dot_h_zero_gives_no_specular() {
    let _s = serial();
    assert_uniform(
        &n_dot_h_zero(128.0),
        rgb8(diffuse_45()),
        1,
        64 * 64,
        "0^128",
    );
}

#[test]
fn shininess_128_highlight_is_finite_and_peaks_where_n_equals_h() {
    let _s = serial();
    let img = render_lit(|| {
        glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, 1);
        glMaterialf(GL_FRONT, GL_SHININESS, 128.0);
        lightv(GL_LIGHT0, GL_POSITION, [0.0, 0.0, 1.0, 1.0]);
        matv(GL_FRONT, GL_SPECULAR, [1.0, 1.0, 1.0, 1.0]);
        matv(GL_FRONT, GL_DIFFUSE, [0.0, 0.0, 0.0, 1.0]);
        glTranslatef(0.0, 0.0, -1.0);
        grid(32, 0.0);
    });
    let a = rgb8(ambient_only_colour());
    assert_between(&img, a, [255, 255, 255], 1, "shininess 128");
    // Light and eye on the axis: N = H at the centre vertex only, so the four pixels
    // around it are the brightest; the corners get nothing.
    let sum = |p: [u8; 3]| p.iter().map(|&c| c as u32).sum::<u32>();
    let peak = img
        .pixels()
        .map(|(_, _, p)| sum([p[0], p[1], p[2]]))
        .max()
        .unwrap();
    let centre: Vec<u32> = [(31, 31), (32, 31), (31, 32), (32, 32)]
        .iter()
        .map(|&(x, y)| sum(img.rgb(x, y)))
        .collect();
    assert!(
        centre.contains(&peak),
        "peak {peak} not at the centre {centre:?}"
    );
    assert!(
        centre.iter().all(|&s| s >= 3 * 240),
        "highlight centre too dim: {centre:?}"
    );
    assert_rgb(img.rgb(0, 0), a, 1, "far from the highlight");
}

// ---- spotlights ----

/// The grid at z = 0 under a spotlight at (0, 0, 1) pointing down.
fn spot_scene(cutoff: f32, exponent: f32, dir: [f32; 4]) -> Image {
    render_lit(|| {
        lightv(GL_LIGHT0, GL_POSITION, [0.0, 0.0, 1.0, 1.0]);
        lightv(GL_LIGHT0, GL_SPOT_DIRECTION, dir);
        glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, cutoff);
        glLightf(GL_LIGHT0, GL_SPOT_EXPONENT, exponent);
        grid(16, 0.0);
    })
}

const DOWN: [f32; 4] = [0.0, 0.0, -1.0, 0.0];

#[test]
fn spot_cutoff_0_lights_nothing_even_on_its_axis() {
    let _s = serial();
    // The cone test is strict (cos angle > cos cutoff), so a zero cone is empty.
    assert_uniform(
        &spot_scene(0.0, 0.0, DOWN),
        rgb8(base_colour()),
        1,
        64 * 64,
        "cutoff 0",
    );
}

#[test]
fn spot_cutoff_90_lights_the_whole_half_space_like_no_spot() {
    let _s = serial();
    let spot = spot_scene(90.0, 0.0, DOWN);
    let plain = spot_scene(180.0, 0.0, DOWN);
    assert_eq!(
        spot, plain,
        "every vertex is below the light: inside a 90 degree cone"
    );
    assert!(plain.rgb(32, 32)[0] > rgb8(ambient_only_colour())[0] + 50);
}

#[test]
fn spot_cutoff_90_leaves_vertices_level_with_the_light_dark() {
    let _s = serial();
    let img = render_lit(|| {
        lightv(GL_LIGHT0, GL_POSITION, [0.0, 0.0, 0.0, 1.0]);
        lightv(GL_LIGHT0, GL_SPOT_DIRECTION, DOWN);
        glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 90.0);
        grid(16, 0.0);
    });
    // Every vertex is exactly at 90 degrees (or at the light): on the cone, so outside it.
    assert_uniform(
        &img,
        rgb8(base_colour()),
        1,
        64 * 64,
        "vertices on the 90 degree cone",
    );
}

#[test]
fn spot_cutoff_180_ignores_direction_and_exponent() {
    let _s = serial();
    let spot = spot_scene(180.0, 128.0, [1.0, 0.0, 0.0, 0.0]);
    let plain = render_lit(|| {
        lightv(GL_LIGHT0, GL_POSITION, [0.0, 0.0, 1.0, 1.0]);
        grid(16, 0.0);
    });
    assert_eq!(spot, plain);
}

/// The grid and spotlight of [`spot_scene`] shifted by half a pixel, so that the
/// vertex under the light is exactly at the centre of pixel (32, 32).
fn centred_spot_scene(cutoff: f32, exponent: f32) -> Image {
    render_lit(|| {
        glTranslatef(1.0 / 64.0, 1.0 / 64.0, 0.0);
        lightv(GL_LIGHT0, GL_POSITION, [0.0, 0.0, 1.0, 1.0]);
        lightv(GL_LIGHT0, GL_SPOT_DIRECTION, DOWN);
        glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, cutoff);
        glLightf(GL_LIGHT0, GL_SPOT_EXPONENT, exponent);
        grid(16, 0.0);
    })
}

#[test]
fn spot_exponent_128_is_finite_and_falls_off_from_the_axis() {
    let _s = serial();
    let spot = centred_spot_scene(90.0, 128.0);
    let plain = centred_spot_scene(180.0, 0.0);
    let base = rgb8(base_colour());
    for (x, y, p) in spot.pixels() {
        let q = plain.at(x, y);
        for c in 0..3 {
            let (p, q, b) = (p[c] as i32, q[c] as i32, base[c] as i32);
            assert!(
                p + 1 >= b && p <= q + 1,
                "pixel ({x}, {y}) channel {c} = {p}: outside [base {b}, unspotted {q}]"
            );
        }
    }
    // On the axis cos^128 = 1; 45 degrees off it cos^128 = 2^-64.
    assert_rgb(spot.rgb(32, 32), plain.rgb(32, 32), 1, "on the axis");
    assert_rgb(spot.rgb(63, 63), base, 1, "45+ degrees off the axis");
}

#[test]
fn zero_spot_direction_lights_nothing_for_any_finite_cutoff() {
    let _s = serial();
    for cutoff in [45.0, 90.0] {
        let img = spot_scene(cutoff, 0.0, [0.0, 0.0, 0.0, 0.0]);
        assert_uniform(&img, rgb8(base_colour()), 1, 64 * 64, "zero spot direction");
    }
    // With cutoff 180 the direction is not used at all.
    let img = spot_scene(180.0, 0.0, [0.0, 0.0, 0.0, 0.0]);
    assert!(img.rgb(32, 32)[0] > rgb8(ambient_only_colour())[0] + 50);
}

#[test]
fn out_of_range_spot_and_shininess_values_are_invalid_value_and_change_nothing() {
    let _s = serial();
    let _t = Target::new(8, 8);
    glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 30.0);
    glLightf(GL_LIGHT0, GL_SPOT_EXPONENT, 5.0);
    glMaterialf(GL_FRONT, GL_SHININESS, 7.0);
    assert_eq!(errors(), vec![]);
    for bad in [90.5, 91.0, 179.9, 180.1, -1.0, f32::NAN, f32::INFINITY] {
        glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, bad);
        assert_eq!(errors(), vec![GL_INVALID_VALUE], "cutoff {bad}");
    }
    for bad in [128.5, -0.5, f32::NAN, f32::INFINITY] {
        glLightf(GL_LIGHT0, GL_SPOT_EXPONENT, bad);
        assert_eq!(errors(), vec![GL_INVALID_VALUE], "exponent {bad}");
        glMaterialf(GL_FRONT, GL_SHININESS, bad);
        assert_eq!(errors(), vec![GL_INVALID_VALUE], "shininess {bad}");
    }
    for bad in [-1.0, f32::NAN, f32::NEG_INFINITY] {
        glLightf(GL_LIGHT0, GL_QUADRATIC_ATTENUATION, bad);
        assert_eq!(errors(), vec![GL_INVALID_VALUE], "attenuation {bad}");
    }
    assert_eq!(get_light(GL_LIGHT0, GL_SPOT_CUTOFF)[0], 30.0);
    assert_eq!(get_light(GL_LIGHT0, GL_SPOT_EXPONENT)[0], 5.0);
    assert_eq!(get_light(GL_LIGHT0, GL_QUADRATIC_ATTENUATION)[0], 0.0);
    assert_eq!(get_material(GL_FRONT, GL_SHININESS)[0], 7.0);
}

// ---- directional light of zero direction ----

#[test]
fn directional_light_of_zero_direction_gives_ambient_only() {
    let _s = serial();
    for local_viewer in [0, 1] {
        let img = render_lit(|| {
            glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, local_viewer);
            glMaterialf(GL_FRONT, GL_SHININESS, 0.0);
            lightv(GL_LIGHT0, GL_POSITION, [0.0, 0.0, 0.0, 0.0]);
            grid(8, 0.0);
        });
        assert_uniform(
            &img,
            rgb8(ambient_only_colour()),
            1,
            64 * 64,
            "direction (0,0,0,0)",
        );
    }
}

#[test]
fn directional_spotlight_of_zero_direction_lights_nothing() {
    let _s = serial();
    let img = render_lit(|| {
        lightv(GL_LIGHT0, GL_POSITION, [0.0, 0.0, 0.0, 0.0]);
        glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 45.0);
        grid(8, 0.0);
    });
    assert_uniform(
        &img,
        rgb8(base_colour()),
        1,
        64 * 64,
        "zero direction, cutoff 45",
    );
}

// ---- grazing light ----

/// A sphere and a floor lit by a directional light almost in the floor's plane,
/// turned by `angle_deg` about an oblique axis.
fn grazing_frame(angle_deg: f32, shininess: f32) -> Image {
    let t = Target::new(96, 96);
    ortho2d();
    standard_lighting();
    glEnable(GL_DEPTH_TEST);
    glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, shininess);
    glPushMatrix();
    glRotatef(angle_deg, 0.3, 1.0, 0.2);
    lightv(GL_LIGHT0, GL_POSITION, [1.0, 0.25, 1e-4, 0.0]);
    glPopMatrix();
    // Floor: the light grazes it (N.L = 1e-4).
    grid(24, -0.9);
    glPushMatrix();
    glTranslatef(0.0, 0.0, 0.0);
    sphere(0.7, 40, 20);
    glPopMatrix();
    assert_eq!(errors(), vec![]);
    t.finish()
}

#[test]
fn grazing_light_does_not_flicker_between_neighbouring_frames() {
    let _s = serial();
    // Shininess 20: where N.L changes sign the specular switch f_i can only add
    // (N.H)^20 <= 2^-10 of the specular colour, less than half a level.
    let a = grazing_frame(0.0, 20.0);
    for step in [1e-6, -1e-6, 2e-6] {
        let b = grazing_frame(step, 20.0);
        let d = a.max_diff(&b);
        assert!(
            d <= 1,
            "rotating the light by {step} degrees changed a pixel by {d} levels"
        );
    }
    assert!(a.count_non_bg() > 4000);
    let base = rgb8(base_colour());
    assert_between(&a, base, brightest(), 1, "grazing frame");
}

// ---- texture coordinates from normals (section 2.10.4) ----

// Section 2.10.4 (not in the project's gl.h subset of enums).
const GL_S: GLenum = 0x2000;
const GL_T: GLenum = 0x2001;
const GL_TEXTURE_GEN_MODE: GLenum = 0x2500;
const GL_SPHERE_MAP: GLint = 0x2402;
const GL_TEXTURE_GEN_T: GLenum = 0x0C61;

/// Sphere-map texture coordinates of an unlit batch come from its own
/// normals, also right after a lit batch of as many vertices (whose
/// transformed normals the pipeline kept).
#[test]
fn sphere_map_of_an_unlit_batch_after_a_lit_one_takes_its_own_normals() {
    let _s = serial();
    let draw = |lit_first: bool| {
        let t = Target::new(32, 32);
        ortho2d();
        // A 16 x 16 ramp: s in red, t in green.
        let mut texels = Vec::with_capacity(16 * 16 * 4);
        for y in 0..16u8 {
            for x in 0..16u8 {
                texels.extend_from_slice(&[x * 16, y * 16, 128, 255]);
            }
        }
        nearest_texture(GL_RGBA, 16, 16, &texels);
        glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_SPHERE_MAP);
        glTexGeni(GL_T, GL_TEXTURE_GEN_MODE, GL_SPHERE_MAP);
        glEnable(GL_TEXTURE_GEN_S);
        glEnable(GL_TEXTURE_GEN_T);
        let triangle = |x: f32, n: [f32; 3]| {
            glBegin(GL_TRIANGLES);
            for (dx, y) in [(-0.8, -0.8), (0.8, -0.8), (0.0, 0.8)] {
                glNormal3f(n[0], n[1], n[2]);
                glVertex2f(x + dx, y);
            }
            glEnd();
        };
        if lit_first {
            // Off screen, facing the viewer.
            standard_lighting();
            triangle(5.0, [0.0, 0.0, 1.0]);
            glDisable(GL_LIGHTING);
        }
        triangle(0.0, [0.6, 0.3, 0.74]);
        assert_eq!(errors(), vec![], "GL errors while drawing");
        t.finish()
    };
    let (after, alone) = (draw(true), draw(false));
    assert!(
        alone.count_non_bg() > 200,
        "the triangle covers {} pixels",
        alone.count_non_bg()
    );
    assert_eq!(
        after.max_diff(&alone),
        0,
        "the lit batch's normals were used"
    );
}
