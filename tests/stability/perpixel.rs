//! Per-fragment lighting (`GL_LITE_LIGHTING=perpixel`, src/raster/shade.rs): the
//! highlight Gouraud shading misses, agreement with per-vertex lighting where the
//! two must agree, and no garbage where the lighting equation degenerates.

use super::scene::*;
use super::target::*;
use gl_lite::ffi::enums::*;
use gl_lite::ffi::gl::*;

const GL_LIGHT_MODEL_TWO_SIDE: GLenum = 0x0B52;
const GL_LIGHT_MODEL_COLOR_CONTROL: GLenum = 0x81F8;
const GL_SEPARATE_SPECULAR_COLOR: GLint = 0x81FA;
const GL_COLOR_MATERIAL: GLenum = 0x0B57;
const GL_FLAT: GLenum = 0x1D00;
const GL_RGB: GLenum = 0x1907;
const GL_FOG_MODE: GLenum = 0x0B65;
const GL_FOG_START: GLenum = 0x0B63;
const GL_FOG_END: GLenum = 0x0B64;
const GL_LINEAR: GLint = 0x2601;
const GL_CW: GLenum = 0x0900;
const GL_SMOOTH: GLenum = 0x1D01;
const GL_SHININESS: GLenum = 0x1601;

/// A `size` x `size` target whose context lights by `method` (a `GL_LITE_LIGHTING`
/// value), read when the context is created. Call with the serial lock held.
fn target(method: &str, size: i32) -> Target {
    std::env::set_var("GL_LITE_LIGHTING", method);
    let t = Target::new(size, size);
    std::env::remove_var("GL_LITE_LIGHTING");
    t
}

/// Renders `draw` once per vertex (`compiled`) and once per fragment.
fn both(size: i32, draw: impl Fn()) -> (Image, Image) {
    let render = |method: &str| {
        let t = target(method, size);
        draw();
        assert_eq!(errors(), vec![], "GL errors while drawing ({method})");
        t.finish()
    };
    (render("compiled"), render("perpixel"))
}

/// Light 0 alone, no ambient anywhere, the given material on both faces.
fn plain_lighting(diffuse: [f32; 3], specular: [f32; 3], shininess: f32) {
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    let zero = [0.0, 0.0, 0.0, 1.0];
    // SAFETY: four floats.
    unsafe { glLightModelfv(GL_LIGHT_MODEL_AMBIENT, zero.as_ptr()) };
    lightv(GL_LIGHT0, GL_AMBIENT, zero);
    lightv(GL_LIGHT0, GL_DIFFUSE, [1.0; 4]);
    lightv(GL_LIGHT0, GL_SPECULAR, [1.0; 4]);
    matv(GL_FRONT_AND_BACK, GL_EMISSION, zero);
    matv(GL_FRONT_AND_BACK, GL_AMBIENT, zero);
    matv(GL_FRONT_AND_BACK, GL_DIFFUSE, rgba(diffuse));
    matv(GL_FRONT_AND_BACK, GL_SPECULAR, rgba(specular));
    glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, shininess);
}

/// Window x or y of pixel `i`'s centre in `glOrtho(-1, 1, ...)` on `size` pixels.
fn centre(i: i32, size: i32) -> f32 {
    (i as f32 + 0.5) * 2.0 / size as f32 - 1.0
}

#[test]
fn per_pixel_lighting_finds_the_highlight_gouraud_misses() {
    let _s = serial();
    let size = 64;
    let (cx, cy) = (centre(32, size), centre(40, size));
    let (diffuse, specular) = ([0.25, 0.2, 0.1], [0.6, 0.4, 0.5]);
    let (gouraud, phong) = both(size, || {
        ortho2d();
        plain_lighting(diffuse, specular, 100.0);
        // A close positional light straight above the centre of pixel (32, 40).
        lightv(GL_LIGHT0, GL_POSITION, [cx, cy, 0.5, 1.0]);
        glNormal3f(0.0, 0.0, 1.0);
        quad(-1.0, -1.0, 1.0, 1.0, 0.0);
    });
    // At that pixel VP = (0, 0, 1), N.L = 1, H = (0, 0, 1), N.H = 1: diffuse + specular.
    let want = rgb8(std::array::from_fn(|c| diffuse[c] + specular[c]));
    assert_rgb(phong.rgb(32, 40), want, 1, "per-pixel highlight centre");
    // The brightest pixel is that one.
    let brightest = phong
        .pixels()
        .max_by_key(|(_, _, p)| p[0] as u32 + p[1] as u32 + p[2] as u32)
        .unwrap();
    assert!(
        (brightest.0 - 32).abs() <= 1 && (brightest.1 - 40).abs() <= 1,
        "brightest per-pixel fragment at {:?}",
        (brightest.0, brightest.1)
    );
    // Gouraud: the corners see the light at a grazing angle with N.H^100 ~ 0, and
    // their interpolation has no highlight (the diffuse term alone stays below 0.25).
    let g = gouraud.rgb(32, 40);
    assert!(g[0] < 70, "Gouraud has no highlight there: {g:?}");
    assert!(phong.rgb(32, 40)[0] as i32 - g[0] as i32 > 140);
}

#[test]
fn per_pixel_and_per_vertex_agree_on_a_finely_tessellated_sphere() {
    let _s = serial();
    let (pv, pp) = both(128, || {
        perspective(40.0, 1.0, 10.0);
        plain_lighting([0.6, 0.4, 0.2], [0.5, 0.5, 0.5], 20.0);
        glEnable(GL_DEPTH_TEST);
        glEnable(GL_NORMALIZE);
        lightv(GL_LIGHT0, GL_POSITION, [2.0, 2.0, 0.0, 1.0]);
        glTranslatef(0.0, 0.0, -4.0);
        sphere(1.0, 128, 128);
    });
    assert!(pv.count_non_bg() > 5000, "the sphere is drawn");
    let n = pv.pixels().count();
    let diffs: Vec<u8> = pv
        .px
        .iter()
        .zip(&pp.px)
        .map(|(a, b)| (0..3).map(|c| a[c].abs_diff(b[c])).max().unwrap())
        .collect();
    let max = *diffs.iter().max().unwrap();
    let mean = diffs.iter().map(|&d| d as f64).sum::<f64>() / n as f64;
    // Stated tolerance: at most 6 levels anywhere (measured: 4, where the highlight's
    // curvature is largest), under 0.15 levels on average (measured: 0.064).
    assert!(max <= 6 && mean < 0.15, "max {max}, mean {mean}");
}

/// A constant-normal scene lit by an infinite light with an infinite viewer:
/// every vertex and every fragment get the same colour.
fn constant_normal_scene(extra: impl Fn()) -> (Image, Image) {
    both(64, || {
        ortho2d();
        plain_lighting([0.5, 0.3, 0.2], [0.4, 0.4, 0.4], 10.0);
        lightv(GL_LIGHT0, GL_POSITION, [0.3, 0.4, 1.0, 0.0]);
        extra();
        glNormal3f(0.2, -0.1, 0.9);
        glBegin(GL_TRIANGLES);
        glTexCoord2f(0.0, 0.0);
        glVertex3f(-0.9, -0.8, 0.0);
        glTexCoord2f(1.0, 0.0);
        glVertex3f(0.9, -0.9, 0.5);
        glTexCoord2f(0.0, 1.0);
        glVertex3f(-0.2, 0.9, -0.5);
        glEnd();
    })
}

#[test]
fn constant_normal_with_infinite_light_and_viewer_gives_per_vertex_colours() {
    let _s = serial();
    let (pv, pp) = constant_normal_scene(|| {});
    assert!(pv.count_non_bg() > 1000);
    assert!(pv.max_diff(&pp) <= 1, "max diff {}", pv.max_diff(&pp));
}

#[test]
fn constant_normal_agrees_with_separate_specular_colour_material_texture_and_fog() {
    let _s = serial();
    let (pv, pp) = constant_normal_scene(|| {
        glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SEPARATE_SPECULAR_COLOR);
        glEnable(GL_COLOR_MATERIAL);
        glColor3f(0.2, 0.7, 0.4);
        let texels: [u8; 12] = [255, 128, 0, 0, 255, 128, 128, 0, 255, 255, 255, 255];
        nearest_texture(GL_RGB, 2, 2, &texels);
        glEnable(GL_FOG);
        glFogi(GL_FOG_MODE, GL_LINEAR);
        glFogf(GL_FOG_START, -1.0);
        glFogf(GL_FOG_END, 1.5);
    });
    let distinct: std::collections::HashSet<[u8; 3]> = pv
        .pixels()
        .filter(|(x, y, _)| !pv.is_bg(*x, *y))
        .map(|(x, y, _)| pv.rgb(x, y))
        .collect();
    assert!(distinct.len() > 8, "texture and fog vary the colour");
    assert!(pv.max_diff(&pp) <= 1, "max diff {}", pv.max_diff(&pp));
}

#[test]
fn back_faces_with_two_sided_lighting_use_the_back_material_and_negated_normal() {
    let _s = serial();
    let (pv, pp) = both(64, || {
        ortho2d();
        plain_lighting([0.5, 0.3, 0.2], [0.4, 0.4, 0.4], 10.0);
        glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, 1);
        matv(GL_BACK, GL_DIFFUSE, [0.1, 0.5, 0.2, 1.0]);
        lightv(GL_LIGHT0, GL_POSITION, [0.0, 0.0, 1.0, 0.0]);
        // The quad is counter-clockwise, so with GL_CW front faces it is a back face;
        // its normal points away from the light, and negated it points at it.
        glFrontFace(GL_CW);
        glNormal3f(0.0, 0.0, -1.0);
        quad(-0.5, -0.5, 0.5, 0.5, 0.0);
    });
    // Back diffuse with N.L = 1, plus the specular with N.H = 1.
    let want = rgb8([0.1 + 0.4, 0.5 + 0.4, 0.2 + 0.4]);
    assert_rgb(pp.rgb(32, 32), want, 1, "back face lit per fragment");
    assert!(pv.max_diff(&pp) <= 1, "max diff {}", pv.max_diff(&pp));
}

#[test]
fn flat_shading_lines_and_points_keep_per_vertex_lighting() {
    let _s = serial();
    let (pv, pp) = both(64, || {
        ortho2d();
        plain_lighting([0.25, 0.2, 0.1], [0.6, 0.4, 0.5], 100.0);
        lightv(GL_LIGHT0, GL_POSITION, [0.0, 0.0, 0.5, 1.0]);
        glNormal3f(0.0, 0.0, 1.0);
        glShadeModel(GL_FLAT);
        quad(-1.0, -1.0, 0.0, 0.0, 0.0);
        glShadeModel(GL_SMOOTH);
        glBegin(GL_LINES);
        glVertex3f(0.1, 0.1, 0.0);
        glVertex3f(0.9, 0.8, 0.0);
        glEnd();
        glPointSize(3.0);
        glBegin(GL_POINTS);
        glVertex3f(-0.5, 0.5, 0.0);
        glVertex3f(0.05, 0.05, 0.0);
        glEnd();
    });
    assert!(pv.count_non_bg() > 1000);
    assert_eq!(pv, pp, "flat polygons, lines and points are lit per vertex");
}

#[test]
fn per_pixel_lighting_has_no_garbage_where_the_equation_degenerates() {
    let _s = serial();
    let size = 64;
    let (cx, cy) = (centre(20, size), centre(20, size));
    let t = target("perpixel", size);
    ortho2d();
    standard_lighting();
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, 1);
    glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 0.0);
    // The light exactly on the surface, at the centre of pixel (20, 20).
    lightv(GL_LIGHT0, GL_POSITION, [cx, cy, 0.0, 1.0]);
    glEnable(GL_NORMALIZE);
    // Left half: zero normals (stay zero: ambient only).
    glNormal3f(0.0, 0.0, 0.0);
    quad(-1.0, -1.0, 0.0, 1.0, 0.0);
    // Right half: opposite normals at its corners interpolate through zero.
    glBegin(GL_QUADS);
    glNormal3f(1.0, 0.0, 0.0);
    glVertex3f(0.0, -1.0, 0.0);
    glNormal3f(-1.0, 0.0, 0.0);
    glVertex3f(1.0, -1.0, 0.0);
    glNormal3f(-1.0, 0.0, 0.0);
    glVertex3f(1.0, 1.0, 0.0);
    glNormal3f(1.0, 0.0, 0.0);
    glVertex3f(0.0, 1.0, 0.0);
    glEnd();
    // A triangle towards a vertex with w near 0, drawn over it all.
    glBegin(GL_TRIANGLES);
    glNormal3f(0.0, 0.0, 1.0);
    glVertex4f(0.1, 0.1, 0.0, 1e-6);
    glVertex3f(1.0, 0.0, 0.0);
    glVertex3f(0.0, 1.0, 0.0);
    glEnd();
    assert_eq!(errors(), vec![]);
    let img = t.finish();
    assert_eq!(
        img.count_non_bg(),
        (size * size) as usize,
        "every pixel drawn"
    );
    // Every colour lies between ambient-only and the brightest the light can give.
    let lo = rgb8(ambient_only_colour());
    let b = ambient_only_colour();
    let hi = rgb8(std::array::from_fn(|c| b[c] + DIFFUSE[c] + SPECULAR[c]));
    assert_between(&img, lo, hi, 1, "degenerate per-pixel lighting");
    // Zero normals and the light at the fragment: ambient only (attenuation 1 at d = 0).
    assert_rgb(img.rgb(20, 20), lo, 1, "light at the fragment");
    assert_rgb(img.rgb(5, 50), lo, 1, "zero normal");
}
