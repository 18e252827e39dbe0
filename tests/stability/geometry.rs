//! Transformation, clipping and rasterization where they degenerate: singular
//! matrices, w near 0, vertices behind the eye or at 1e30, NaN and infinity,
//! slivers and zero-area triangles, and the smallest and largest viewports.

use super::lighting::render_lit;
use super::scene::*;
use super::target::*;
use gl_lite::ffi::enums::*;
use gl_lite::ffi::gl::*;
use gl_lite::ffi::osmesa::*;

const YELLOW: [u8; 3] = [255, 255, 0];

/// Renders `draw` unlit in yellow into a fresh `size` x `size` target with the 2D ortho projection.
fn render_flat(size: i32, draw: impl FnOnce()) -> Image {
    let t = Target::new(size, size);
    ortho2d();
    glColor3f(1.0, 1.0, 0.0);
    draw();
    assert_eq!(errors(), vec![], "GL errors while drawing");
    t.finish()
}

/// Normalized device coordinates of pixel (x, y)'s centre in a `size`-pixel square viewport.
fn ndc(size: i32, x: i32, y: i32) -> (f32, f32) {
    let f = |v: i32| (v as f32 + 0.5) / size as f32 * 2.0 - 1.0;
    (f(x), f(y))
}

/// Panics unless the covered pixels are exactly those whose centre satisfies
/// `inside(x, y)` (NDC), except within `margin` (NDC) of the boundary, where
/// `distance(x, y)` measures the signed distance to it (positive inside).
#[track_caller]
fn assert_region(img: &Image, distance: impl Fn(f32, f32) -> f32, margin: f32, what: &str) {
    for (x, y, p) in img.pixels() {
        let (u, v) = ndc(img.w, x, y);
        let d = distance(u, v);
        let covered = p[..3] != BG;
        if d > margin {
            assert!(
                covered,
                "{what}: pixel ({x}, {y}) inside the region is not covered"
            );
        } else if d < -margin {
            assert!(
                !covered,
                "{what}: pixel ({x}, {y}) outside the region is covered: {p:?}"
            );
        }
    }
}

fn tri(a: [f32; 4], b: [f32; 4], c: [f32; 4]) {
    for v in [a, b, c] {
        glVertex4f(v[0], v[1], v[2], v[3]);
    }
}

// ---- singular modelview matrices and the normal matrix (section 2.11.3) ----

#[test]
fn zero_scale_modelview_draws_nothing_and_raises_no_error() {
    let _s = serial();
    let img = render_lit(|| {
        lightv(GL_LIGHT0, GL_POSITION, [0.0, 0.0, 1.0, 1.0]);
        glEnable(GL_NORMALIZE);
        glScalef(0.0, 0.0, 0.0);
        sphere(0.8, 24, 12);
        quad(-1.0, -1.0, 1.0, 1.0, 0.0);
    });
    assert_eq!(img.count_non_bg(), 0, "everything collapses to one point");
}

/// A lit, culled sphere drawn under `modelview` (directional light, infinite viewer).
fn culled_sphere(scale: [f32; 3], normalize: bool) -> Image {
    render_lit(|| {
        glEnable(GL_CULL_FACE);
        if normalize {
            glEnable(GL_NORMALIZE);
        }
        glMaterialf(GL_FRONT, GL_SHININESS, 16.0);
        lightv(GL_LIGHT0, GL_POSITION, [0.4, 0.6, 1.0, 0.0]);
        glScalef(scale[0], scale[1], scale[2]);
        sphere(0.8, 32, 16);
    })
}

#[test]
fn flattening_modelview_uses_an_identity_normal_matrix() {
    let _s = serial();
    // scale(1, 1, 0) has no inverse: normals are then transformed by the identity
    // (Mesa does the same), so the flattened sphere is lit exactly like the round
    // one, whose own normal matrix is the identity too.
    for normalize in [false, true] {
        let round = culled_sphere([1.0, 1.0, 1.0], normalize);
        let flat = culled_sphere([1.0, 1.0, 0.0], normalize);
        assert_eq!(flat, round, "GL_NORMALIZE {normalize}");
        assert!(round.count_non_bg() > 1000);
    }
}

#[test]
fn rotated_flattening_modelview_uses_an_identity_normal_matrix() {
    let _s = serial();
    let draw = |singular: bool| {
        render_lit(|| {
            glEnable(GL_NORMALIZE);
            lightv(GL_LIGHT0, GL_POSITION, [0.3, 0.2, 1.0, 0.0]);
            if singular {
                glRotatef(30.0, 1.0, 1.0, 0.0);
                glScalef(1.0, 1.0, 0.0);
                glRotatef(-30.0, 1.0, 1.0, 0.0);
            }
            glNormal3f(0.6, 0.2, 0.3);
            quad(-1.0, -1.0, 1.0, 1.0, 0.0);
        })
    };
    let (plain, singular) = (draw(false), draw(true));
    assert_rgb(
        singular.rgb(32, 32),
        plain.rgb(32, 32),
        1,
        "normal matrix of a singular modelview",
    );
}

#[test]
fn tiny_but_well_conditioned_modelview_scales_still_invert() {
    let _s = serial();
    // A small scale is not a singular one: its normal matrix is the true inverse
    // transpose, so normals grow by 1/scale. Each case is compared with the same
    // quad drawn under the identity with the normal worked out here by hand; the
    // identity normal matrix (the singular fallback) would give another colour.
    let draw = |scale: [f32; 3], normal: [f32; 3], normalize: bool| {
        render_lit(|| {
            if normalize {
                glEnable(GL_NORMALIZE);
            }
            lightv(GL_LIGHT0, GL_POSITION, [0.3, 0.2, 1.0, 0.0]);
            glScalef(scale[0], scale[1], scale[2]);
            glNormal3f(normal[0], normal[1], normal[2]);
            let (sx, sy) = (1.0 / scale[0], 1.0 / scale[1]);
            quad(-sx, -sy, sx, sy, 0.0);
        })
        .rgb(32, 32)
    };
    // glScalef(1e-3, 1e-3, 1e-3) without GL_NORMALIZE: a normal of length 1e-3
    // comes out as (0.6, 0.2, 0.3) times 1000 / 1000.
    let tiny = draw([1e-3; 3], [0.6e-3, 0.2e-3, 0.3e-3], false);
    let want = draw([1.0; 3], [0.6, 0.2, 0.3], false);
    assert_rgb(tiny, want, 1, "scale(1e-3): normal scaled by 1000");
    let identity_fallback = draw([1.0; 3], [0.6e-3, 0.2e-3, 0.3e-3], false);
    assert!(
        (0..3).any(|c| want[c].abs_diff(identity_fallback[c]) > 20),
        "the case cannot tell the true inverse from the identity: {want:?} {identity_fallback:?}"
    );
    // A non-uniform small scale with GL_NORMALIZE: the normal's direction changes
    // to (nx / sx, ny / sy, nz / sz).
    let tiny = draw([1e-3, 2e-3, 1e-3], [0.6, 0.2, 0.3], true);
    let want = draw([1.0; 3], [0.6, 0.1, 0.3], true);
    assert_rgb(tiny, want, 1, "scale(1e-3, 2e-3, 1e-3) with GL_NORMALIZE");
    let identity_fallback = draw([1.0; 3], [0.6, 0.2, 0.3], true);
    assert_ne!(want, identity_fallback, "the case must tell them apart");
}

// ---- vertices with w near 0, behind the eye, far away ----

#[test]
fn vertex_with_w_near_zero_reaches_to_infinity_without_garbage() {
    let _s = serial();
    for w in [1e-30f32, -1e-30, f32::MIN_POSITIVE, 1e-45] {
        let img = render_flat(64, || {
            glBegin(GL_TRIANGLES);
            tri(
                [0.1, 0.1, 0.0, w],
                [1.0, 0.0, 0.0, 1.0],
                [0.0, 1.0, 0.0, 1.0],
            );
            glEnd();
        });
        img.assert_only(&[YELLOW], 0, "w near 0");
        // The vertex is a point at infinity in direction (1, 1): the triangle becomes
        // the strip x + y >= 1, |x - y| <= 1 (clipped to the viewport).
        let dist = |u: f32, v: f32| (u + v - 1.0).min(1.0 - (u - v).abs()) / 2f32.sqrt();
        assert_region(&img, dist, 0.05, &format!("w = {w:e}"));
    }
}

#[test]
fn colour_towards_a_vertex_with_w_near_zero_is_accurate() {
    let _s = serial();
    for w in [1e-3f32, 3e-4, 1e-4, 1e-6, 1e-30] {
        let img = render_flat(64, || {
            // A constant colour must stay constant, however the triangle is interpolated.
            glColor3f(0.5, 0.25, 0.75);
            glBegin(GL_TRIANGLES);
            tri(
                [0.1, 0.1, 0.0, w],
                [1.0, 0.0, 0.0, 1.0],
                [0.0, 1.0, 0.0, 1.0],
            );
            glEnd();
        });
        assert_uniform(
            &img,
            [128, 64, 191],
            1,
            400,
            &format!("constant colour, w = {w:e}"),
        );
    }
}

#[test]
fn vertex_with_all_coordinates_zero_draws_nothing() {
    let _s = serial();
    let img = render_flat(64, || {
        glBegin(GL_TRIANGLES);
        tri([0.0; 4], [1.0, 0.0, 0.0, 1.0], [0.0, 1.0, 0.0, 1.0]);
        glEnd();
        glBegin(GL_LINES);
        glVertex4f(0.0, 0.0, 0.0, 0.0);
        glVertex3f(1.0, 0.0, 0.0);
        glEnd();
        glBegin(GL_POINTS);
        glVertex4f(0.0, 0.0, 0.0, 0.0);
        glEnd();
    });
    assert_eq!(img.count_non_bg(), 0, "(0, 0, 0, 0) is no point at all");
}

#[test]
fn triangle_with_all_w_negative_is_outside_the_view_volume() {
    let _s = serial();
    let img = render_flat(64, || {
        glBegin(GL_TRIANGLES);
        tri(
            [0.2, 0.2, 0.0, 1.0],
            [1.0, 0.0, 0.0, 1.0],
            [0.0, 1.0, 0.0, 1.0],
        );
        tri(
            [-0.2, -0.2, 0.0, -1.0],
            [-1.0, 0.0, 0.0, -1.0],
            [0.0, -1.0, 0.0, -1.0],
        );
        glEnd();
    });
    let only_positive = render_flat(64, || {
        glBegin(GL_TRIANGLES);
        tri(
            [0.2, 0.2, 0.0, 1.0],
            [1.0, 0.0, 0.0, 1.0],
            [0.0, 1.0, 0.0, 1.0],
        );
        glEnd();
    });
    // -w <= x <= w is empty for w < 0 (section 2.12): the second triangle is not drawn.
    assert_eq!(img, only_positive);
}

#[test]
fn geometry_behind_the_eye_is_cut_at_the_near_plane() {
    let _s = serial();
    let draw = |verts: &[[f32; 3]]| {
        let t = Target::new(64, 64);
        perspective(90.0, 0.5, 10.0);
        glColor3f(1.0, 1.0, 0.0);
        glBegin(GL_POLYGON);
        for v in verts {
            glVertex3f(v[0], v[1], v[2]);
        }
        glEnd();
        assert_eq!(errors(), vec![]);
        t.finish()
    };
    // Entirely behind the eye: nothing.
    let behind = draw(&[[-1.0, -1.0, 1.0], [1.0, -1.0, 1.0], [0.0, 1.0, 2.0]]);
    assert_eq!(behind.count_non_bg(), 0);
    // From 2 in front of the eye to 2 behind it, against the same quad cut by hand at z = -0.5.
    let through = draw(&[
        [-0.4, -0.6, -2.0],
        [0.4, -0.6, -2.0],
        [0.4, -0.6, 2.0],
        [-0.4, -0.6, 2.0],
    ]);
    let by_hand = draw(&[
        [-0.4, -0.6, -2.0],
        [0.4, -0.6, -2.0],
        [0.4, -0.6, -0.5],
        [-0.4, -0.6, -0.5],
    ]);
    through.assert_only(&[YELLOW], 0, "clipped at the near plane");
    let differ = through
        .px
        .iter()
        .zip(&by_hand.px)
        .filter(|(a, b)| a != b)
        .count();
    assert!(by_hand.count_non_bg() > 300);
    assert!(
        differ <= 64,
        "{differ} pixels differ from the hand-clipped quad"
    );
}

#[test]
fn vertex_at_1e30_is_clipped_to_the_viewport() {
    let _s = serial();
    let img = render_flat(64, || {
        glBegin(GL_TRIANGLES);
        glVertex3f(1e30, 0.0, 0.0);
        glVertex3f(1.0, 0.5, 0.0);
        glVertex3f(0.0, 1.0, 0.0);
        glEnd();
    });
    img.assert_only(&[YELLOW], 0, "vertex at 1e30");
    // Within the viewport the triangle is the region y >= 0.5 (edge to the far vertex),
    // right of the edge x + 2y = 2, below y = 1.
    let dist = |u: f32, v: f32| (v - 0.5).min((u + 2.0 * v - 2.0) / 5f32.sqrt());
    assert_region(&img, dist, 0.05, "vertex at 1e30");
}

#[test]
fn triangle_with_every_vertex_near_1e30_leaves_only_its_colour() {
    let _s = serial();
    // Covering the viewport exactly is beyond f32 clipping at this range (Mesa's
    // coverage is off too): the contract is only valid colours, deterministically.
    let draw = || {
        render_flat(64, || {
            glBegin(GL_TRIANGLES);
            glVertex3f(-1e30, -1e30, 0.0);
            glVertex3f(1e30, -1e30, 0.0);
            glVertex3f(0.0, 1e30, 0.0);
            glVertex3f(f32::MAX, f32::MAX, f32::MAX);
            glVertex3f(-f32::MAX, f32::MAX, 0.0);
            glVertex3f(0.0, -f32::MAX, -f32::MAX);
            glEnd();
        })
    };
    let img = draw();
    img.assert_only(&[YELLOW], 0, "huge triangle");
    assert_eq!(img, draw(), "the same huge triangles twice");
}

// ---- NaN and infinity ----

#[test]
fn nan_and_inf_vertices_drop_only_their_primitives() {
    let _s = serial();
    let good = [
        [-1.0, -1.0, 0.0, 1.0],
        [0.0, -1.0, 0.0, 1.0],
        [-1.0, 0.0, 0.0, 1.0],
    ];
    let reference = render_flat(64, || {
        glBegin(GL_TRIANGLES);
        tri(good[0], good[1], good[2]);
        glEnd();
    });
    assert!(reference.count_non_bg() > 400);
    for bad in [f32::NAN, f32::INFINITY, f32::NEG_INFINITY] {
        for k in 0..4 {
            let mut v = [0.5f32, 0.2, 0.0, 1.0];
            v[k] = bad;
            let img = render_flat(64, || {
                glBegin(GL_TRIANGLES);
                tri(v, [1.0, 0.0, 0.0, 1.0], [0.0, 1.0, 0.0, 1.0]);
                tri(good[0], good[1], good[2]);
                glEnd();
                glBegin(GL_LINES);
                glVertex4f(v[0], v[1], v[2], v[3]);
                glVertex3f(0.9, 0.9, 0.0);
                glEnd();
                glBegin(GL_POINTS);
                glVertex4f(v[0], v[1], v[2], v[3]);
                glEnd();
            });
            assert_eq!(img, reference, "component {k} = {bad}");
        }
    }
}

#[test]
fn nan_vertex_in_a_strip_drops_the_three_triangles_that_use_it() {
    let _s = serial();
    let strip = |nan: bool| {
        render_flat(64, || {
            glBegin(GL_TRIANGLE_STRIP);
            for i in 0..8 {
                let x = -1.0 + 0.25 * i as f32;
                let y = if i % 2 == 0 { -0.5 } else { 0.5 };
                if nan && i == 3 {
                    glVertex3f(f32::NAN, y, 0.0);
                } else {
                    glVertex3f(x, y, 0.0);
                }
            }
            glEnd();
        })
    };
    let (whole, holed) = (strip(false), strip(true));
    // Triangles 1, 2 and 3 use vertex 3; triangles 0, 4, 5 remain: x in [-1, -0.5] and [0, 0.75].
    for (x, y, p) in holed.pixels() {
        let (u, _) = ndc(64, x, y);
        if p[..3] != BG {
            assert!(
                !(-0.45..=-0.05).contains(&u),
                "pixel ({x}, {y}) at x = {u} belongs to a dropped triangle"
            );
            assert_eq!(p, whole.at(x, y));
        }
    }
    assert!(holed.count_non_bg() > 500 && holed.count_non_bg() < whole.count_non_bg());
}

#[test]
fn nan_colour_and_normal_do_not_reach_the_image() {
    let _s = serial();
    // A NaN colour component is stored as 0 (Mesa too).
    let img = render_flat(64, || {
        glColor3f(f32::NAN, 0.5, 1.0);
        quad(-1.0, -1.0, 1.0, 1.0, 0.0);
    });
    assert_uniform(&img, [0, 128, 255], 1, 64 * 64, "NaN red");
    // A NaN (or infinite) normal: N.L is not > 0, so no diffuse or specular term.
    for n in [[f32::NAN, 0.0, 1.0], [0.0, f32::NAN, f32::NAN]] {
        for normalize in [false, true] {
            let img = render_lit(|| {
                if normalize {
                    glEnable(GL_NORMALIZE);
                }
                lightv(GL_LIGHT0, GL_POSITION, [0.0, 0.0, 1.0, 0.0]);
                glNormal3f(n[0], n[1], n[2]);
                quad(-1.0, -1.0, 1.0, 1.0, 0.0);
            });
            assert_uniform(&img, rgb8(ambient_only_colour()), 1, 64 * 64, "NaN normal");
        }
    }
    let img = render_lit(|| {
        glEnable(GL_NORMALIZE);
        lightv(GL_LIGHT0, GL_POSITION, [0.0, 0.0, 1.0, 0.0]);
        glNormal3f(f32::INFINITY, 0.0, 1.0);
        quad(-1.0, -1.0, 1.0, 1.0, 0.0);
    });
    assert_uniform(
        &img,
        rgb8(ambient_only_colour()),
        1,
        64 * 64,
        "infinite normal, normalized to zero",
    );
}

// ---- slivers and zero-area triangles ----

#[test]
fn fan_of_slivers_covers_its_rectangle_without_holes_or_spill() {
    let _s = serial();
    let (x0, y0, x1, y1) = (-0.8f32, -0.5f32, 0.8f32, 0.5f32);
    let img = render_flat(64, || {
        // 2000 slivers from the bottom-left corner to points along the top and right edges.
        glBegin(GL_TRIANGLE_FAN);
        glVertex2f(x0, y0);
        for i in 0..=1000 {
            glVertex2f(x0 + (x1 - x0) * i as f32 / 1000.0, y1);
        }
        for i in 1..=1000 {
            glVertex2f(x1, y1 - (y1 - y0) * i as f32 / 1000.0);
        }
        glEnd();
    });
    img.assert_only(&[YELLOW], 0, "slivers");
    let dist = |u: f32, v: f32| (u - x0).min(x1 - u).min(v - y0).min(y1 - v);
    assert_region(&img, dist, 0.02, "sliver fan");
}

#[test]
fn zero_area_triangles_draw_nothing() {
    let _s = serial();
    let img = render_flat(64, || {
        glBegin(GL_TRIANGLES);
        tri(
            [0.1, 0.1, 0.0, 1.0],
            [0.1, 0.1, 0.0, 1.0],
            [0.1, 0.1, 0.0, 1.0],
        );
        tri(
            [-0.9, -0.9, 0.0, 1.0],
            [0.0, 0.0, 0.0, 1.0],
            [0.9, 0.9, 0.0, 1.0],
        );
        tri(
            [-0.9, 0.3, 0.0, 1.0],
            [0.9, 0.3, 0.0, 1.0],
            [-0.9, 0.3, 0.0, 1.0],
        );
        // Collinear in window space only after projection (w scales along the line).
        tri(
            [-0.5, 0.5, 0.0, 1.0],
            [0.5, -0.5, 0.0, 1.0],
            [0.5, -0.5, 0.0, 2.0],
        );
        glEnd();
        glBegin(GL_QUADS);
        for v in [[-0.7, -0.2], [0.7, -0.2], [0.2, -0.2], [-0.1, -0.2]] {
            glVertex2f(v[0], v[1]);
        }
        glEnd();
        glBegin(GL_POLYGON);
        for i in 0..10 {
            glVertex2f(-0.6 + 0.1 * i as f32, 0.6);
        }
        glEnd();
    });
    assert_eq!(img.count_non_bg(), 0);
}

#[test]
fn sliver_thinner_than_the_subpixel_grid_covers_at_most_one_row() {
    let _s = serial();
    let size = 64;
    let t = Target::new(size, size);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0.0, size as f64, 0.0, size as f64, -1.0, 1.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glColor3f(1.0, 1.0, 0.0);
    glBegin(GL_TRIANGLES);
    for (k, h) in [1e-6f32, 1.0 / 512.0, 1.0 / 128.0, 0.3].iter().enumerate() {
        let y = 8.5 + 12.0 * k as f32; // through pixel centres
        glVertex2f(2.0, y);
        glVertex2f(62.0, y);
        glVertex2f(40.0, y + h);
    }
    glEnd();
    let img = t.finish();
    img.assert_only(&[YELLOW], 0, "slivers");
    for k in 0..4 {
        let rows: Vec<i32> = (0..size)
            .filter(|&y| (0..size).any(|x| !img.is_bg(x, y)) && (y - 8 - 12 * k).abs() <= 2)
            .collect();
        assert!(rows.len() <= 1, "sliver {k} covers rows {rows:?}");
    }
    assert!(img.count_non_bg() <= 4 * 61);
}

// ---- 1x1 and maximum viewports ----

#[test]
fn one_by_one_buffer_renders_its_single_pixel() {
    let _s = serial();
    let t = Target::new(1, 1);
    ortho2d();
    glColor3f(1.0, 0.0, 0.0);
    // A triangle that misses the pixel centre (0, 0) in NDC.
    glBegin(GL_TRIANGLES);
    glVertex2f(0.1, 0.1);
    glVertex2f(1.0, 0.1);
    glVertex2f(0.1, 1.0);
    glEnd();
    assert!(t.finish().is_bg(0, 0));
    quad(-1.0, -1.0, 1.0, 1.0, 0.0);
    assert_eq!(t.finish().rgb(0, 0), [255, 0, 0]);
    glColor3f(0.0, 1.0, 0.0);
    glBegin(GL_POINTS);
    glVertex2f(0.0, 0.0);
    glEnd();
    assert_eq!(t.finish().rgb(0, 0), [0, 255, 0]);
    glColor3f(0.0, 0.0, 1.0);
    glBegin(GL_LINES);
    glVertex2f(-1.0, 0.0);
    glVertex2f(1.0, 0.0);
    glEnd();
    assert_eq!(t.finish().rgb(0, 0), [0, 0, 255]);
    assert_eq!(errors(), vec![]);
}

#[test]
fn one_by_one_viewport_touches_only_its_pixel() {
    let _s = serial();
    let t = Target::new(16, 16);
    ortho2d();
    glViewport(5, 7, 1, 1);
    glColor3f(1.0, 1.0, 0.0);
    quad(-1.0, -1.0, 1.0, 1.0, 0.0);
    glBegin(GL_LINES);
    glVertex2f(-1.0, -1.0);
    glVertex2f(1.0, 1.0);
    glEnd();
    let img = t.finish();
    assert_eq!(img.count_non_bg(), 1);
    assert_eq!(img.rgb(5, 7), YELLOW);
    assert_eq!(errors(), vec![]);
}

#[test]
fn maximum_viewport_renders_a_16384_pixel_wide_row_exactly() {
    let _s = serial();
    assert_eq!(gl_lite::core::context::MAX_VIEWPORT_DIM, 16384);
    let t = Target::new(16384, 1);
    assert_eq!(&get_ints(GL_MAX_VIEWPORT_DIMS)[..2], &[16384, 16384]);
    // The buffer's only row is the middle row of a 16384 x 16384 viewport.
    glViewport(0, -8192, 16384, 16384);
    ortho2d();
    glBegin(GL_QUADS);
    glColor3f(0.0, 0.0, 0.0);
    glVertex2f(-1.0, -1.0);
    glColor3f(1.0, 0.0, 0.0);
    glVertex2f(1.0, -1.0);
    glVertex2f(1.0, 1.0);
    glColor3f(0.0, 0.0, 0.0);
    glVertex2f(-1.0, 1.0);
    glEnd();
    let img = t.finish();
    assert_eq!(errors(), vec![]);
    let mut last = 0;
    for x in 0..16384 {
        let p = img.rgb(x, 0);
        let want = unorm8((x as f32 + 0.5) / 16384.0);
        assert!(
            p[0].abs_diff(want) <= 1 && p[1] == 0 && p[2] == 0,
            "pixel {x} = {p:?}, want red {want}"
        );
        assert!(p[0] >= last, "red ramp not monotonic at {x}");
        last = p[0];
    }
}

#[test]
fn oversized_viewport_is_clamped_and_oversized_buffer_refused() {
    let _s = serial();
    let t = Target::new(4, 4);
    glViewport(-3, 2, 100_000, i32::MAX);
    assert_eq!(errors(), vec![]);
    assert_eq!(get_ints(GL_VIEWPORT), [-3, 2, 16384, 16384]);
    // Drawing with it is fine.
    ortho2d();
    quad(-1.0, -1.0, 1.0, 1.0, 0.0);
    let _ = t.finish();
    // A buffer wider than OSMESA_MAX_WIDTH is refused and the old binding stays.
    let mut big = vec![0u8; 16385 * 4];
    // SAFETY: the buffer holds 16385 x 1 RGBA pixels.
    let ok = unsafe {
        OSMesaMakeCurrent(
            t.ctx,
            big.as_mut_ptr() as *mut GLvoid,
            GL_UNSIGNED_BYTE,
            16385,
            1,
        )
    };
    assert_eq!(ok, GL_FALSE);
    assert_eq!(OSMesaGetCurrentContext(), t.ctx);
    glClearColor(1.0, 1.0, 1.0, 1.0);
    glClear(GL_COLOR_BUFFER_BIT);
    assert_eq!(t.finish().rgb(3, 3), [255, 255, 255]);
    assert!(
        big.iter().all(|&b| b == 0),
        "the refused buffer was written"
    );
}

#[test]
fn viewport_far_outside_the_buffer_draws_nothing() {
    let _s = serial();
    for (x, y) in [
        (i32::MAX, 0),
        (i32::MIN, i32::MIN),
        (0, i32::MAX - 3),
        (-20000, 5),
    ] {
        let t = Target::new(16, 16);
        ortho2d();
        glViewport(x, y, 16384, 16384);
        glColor3f(1.0, 1.0, 0.0);
        glBegin(GL_TRIANGLES);
        glVertex2f(-1.0, -1.0);
        glVertex2f(1.0, -1.0);
        glVertex2f(-1.0, 1.0);
        glEnd();
        glBegin(GL_LINES);
        glVertex2f(-1.0, -1.0);
        glVertex2f(1.0, 1.0);
        glEnd();
        glPointSize(64.0);
        glBegin(GL_POINTS);
        glVertex2f(-1.0, -1.0);
        glEnd();
        assert_eq!(errors(), vec![]);
        let img = t.finish();
        let expect_empty =
            x > 16 || y > 16 || x.saturating_add(16384) < 0 || y.saturating_add(16384) < 0;
        if expect_empty {
            assert_eq!(img.count_non_bg(), 0, "viewport at ({x}, {y})");
        }
        img.assert_only(&[YELLOW], 0, "far viewport");
    }
}

// ---- glBitmap far outside the window ----

#[test]
fn bitmap_far_outside_the_window_does_not_overflow() {
    let _s = serial();
    let t = Target::new(16, 16);
    ortho2d();
    glRasterPos2f(0.0, 0.0);
    let bits = [0xFFu8; 8 * 4];
    let ((), panics) = count_panics(|| {
        // SAFETY: 8 rows of 4 bytes hold the 32 x 8 bitmap at the default unpack alignment.
        unsafe { glBitmap(32, 8, -1e30, 1e30, 3.0, 2.0, bits.as_ptr()) };
    });
    assert_eq!(panics, 0, "glBitmap panicked inside the library");
    assert_eq!(errors(), vec![]);
    let pos = get_floats(0x0B07); // GL_CURRENT_RASTER_POSITION
    assert_eq!(
        pos[..2],
        [8.0 + 3.0, 8.0 + 2.0],
        "the raster position moved by (xmove, ymove)"
    );
    assert_eq!(
        t.finish().count_non_bg(),
        0,
        "nothing drawn: the bitmap lies far outside"
    );
}

#[test]
fn bitmap_at_the_ends_of_the_int_range_draws_exactly_its_visible_part() {
    let _s = serial();
    // Checkerboard columns (bits 0xAA: every even column) 32 wide, 8 high.
    let bits = [0xAAu8; 8 * 4];
    let draw = |xorig: f32, yorig: f32| {
        let t = Target::new(16, 16);
        ortho2d();
        glColor3f(1.0, 1.0, 0.0);
        glRasterPos2f(0.0, 0.0); // window (8, 8)
        let ((), panics) = count_panics(|| {
            // SAFETY: 8 rows of 4 bytes hold the 32 x 8 bitmap at the default unpack alignment.
            unsafe { glBitmap(32, 8, xorig, yorig, 0.0, 0.0, bits.as_ptr()) };
        });
        assert_eq!(panics, 0, "glBitmap panicked inside the library");
        assert_eq!(errors(), vec![]);
        t.finish()
    };
    // Origin (8 - 20, 8 - 2) = (-12, 6): columns -12..20 clipped to 0..16, rows 6..14.
    let img = draw(20.0, 2.0);
    for (x, y, p) in img.pixels() {
        let want = x % 2 == 0 && (6..14).contains(&y);
        assert_eq!(p[..3] != BG, want, "pixel ({x}, {y})");
    }
    // Origins whose right or top end passes i32::MAX (x0 + 32 overflows i32) and
    // origins at the bottom of the range: nothing visible, nothing drawn.
    for (xo, yo) in [
        (-(i32::MAX as f32) + 8.0, 0.0),
        (0.0, -(i32::MAX as f32) + 8.0),
        (-3e9, -3e9),
        (3e9, 3e9),
        (f32::MAX, -f32::MAX),
    ] {
        let img = draw(xo, yo);
        assert_eq!(img.count_non_bg(), 0, "xorig {xo:e}, yorig {yo:e}");
    }
}

#[test]
fn outlined_triangle_with_vertices_near_1e24_finishes_quickly() {
    let _s = serial();
    // Found by fuzzing: clipping such a triangle used to leave vertices near -1e17
    // (catastrophic cancellation), and the outline's line loops then ran for hours.
    let start = std::time::Instant::now();
    let img = render_flat(27, || {
        glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
        glBegin(GL_TRIANGLES);
        tri(
            [-1.421875e24, -1.0e-4, 0.0, 2.0],
            [1.875e24, 1.6e-5, 0.0, 2.0],
            [8.4375e23, -1.96e-4, 0.0, 2.0],
        );
        glEnd();
        glBegin(GL_LINES);
        glVertex4f(-1e24, 0.1, 0.0, 1.0);
        glVertex4f(1e24, 0.1, 0.0, 1.0);
        glEnd();
    });
    assert!(
        start.elapsed() < std::time::Duration::from_secs(2),
        "took {:?}",
        start.elapsed()
    );
    img.assert_only(&[YELLOW], 0, "outline of a huge triangle");
}
