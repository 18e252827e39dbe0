//! Geometry and lighting set-ups shared by the stability cases, drawn through the
//! C entry points with glBegin/glEnd as a C program would.

use super::target::*;
use gl_lite::ffi::enums::*;
use gl_lite::ffi::gl::*;

// Enums the library's enum table does not list (values from the OpenGL 1.5 headers).
pub const GL_POINTS: GLenum = 0x0000;
pub const GL_LINES: GLenum = 0x0001;
pub const GL_LINE_LOOP: GLenum = 0x0002;
pub const GL_TRIANGLES: GLenum = 0x0004;
pub const GL_TRIANGLE_STRIP: GLenum = 0x0005;
pub const GL_TRIANGLE_FAN: GLenum = 0x0006;
pub const GL_QUADS: GLenum = 0x0007;
pub const GL_POLYGON: GLenum = 0x0009;
pub const GL_INVALID_ENUM: GLenum = 0x0500;
pub const GL_INVALID_VALUE: GLenum = 0x0501;
pub const GL_INVALID_OPERATION: GLenum = 0x0502;
pub const GL_STACK_OVERFLOW: GLenum = 0x0503;
pub const GL_STACK_UNDERFLOW: GLenum = 0x0504;
pub const GL_LESS: GLenum = 0x0201;
pub const GL_LINE: GLenum = 0x1B01;

/// A `w` x `h` texture of `format` (`GL_RGB` or `GL_RGBA`, unsigned bytes,
/// rows tightly packed) as level 0 of `GL_TEXTURE_2D`, filtered `GL_NEAREST`,
/// and `GL_TEXTURE_2D` enabled.
pub fn nearest_texture(format: GLenum, w: usize, h: usize, texels: &[u8]) {
    const GL_TEXTURE_MIN_FILTER: GLenum = 0x2801;
    const GL_TEXTURE_MAG_FILTER: GLenum = 0x2800;
    const GL_NEAREST: GLint = 0x2600;
    const GL_UNPACK_ALIGNMENT: GLenum = 0x0CF5;
    let texel = if format == GL_RGB { 3 } else { 4 };
    assert_eq!(
        texels.len(),
        w * h * texel,
        "the texels of a {w} x {h} texture"
    );
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    // SAFETY: `texels` holds the w x h texels of `format`, rows tightly packed
    // (unpack alignment 1).
    unsafe {
        glTexImage2D(
            GL_TEXTURE_2D,
            0,
            format as GLint,
            w as GLsizei,
            h as GLsizei,
            0,
            format,
            GL_UNSIGNED_BYTE,
            texels.as_ptr() as *const GLvoid,
        )
    };
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glEnable(GL_TEXTURE_2D);
}

/// Material and light colours of the lighting cases (the C programs use the same).
pub const EMISSION: [f32; 3] = [0.1, 0.0, 0.0];
pub const AMBIENT: [f32; 3] = [0.5, 0.5, 0.5];
pub const DIFFUSE: [f32; 3] = [0.6, 0.4, 0.2];
pub const SPECULAR: [f32; 3] = [0.3, 0.3, 0.3];
/// `GL_LIGHT_MODEL_AMBIENT` (the default 0.2 grey).
pub const MODEL_AMBIENT: f32 = 0.2;
pub const LIGHT_AMBIENT: [f32; 3] = [0.2, 0.1, 0.0];

pub fn lightv(light: GLenum, pname: GLenum, v: [f32; 4]) {
    // SAFETY: four floats cover every light parameter.
    unsafe { glLightfv(light, pname, v.as_ptr()) }
}

pub fn matv(face: GLenum, pname: GLenum, v: [f32; 4]) {
    // SAFETY: four floats cover every material parameter.
    unsafe { glMaterialfv(face, pname, v.as_ptr()) }
}

pub fn rgba(c: [f32; 3]) -> [f32; 4] {
    [c[0], c[1], c[2], 1.0]
}

/// `glOrtho(-1, 1, -1, 1, -10, 10)` with an identity modelview.
pub fn ortho2d() {
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(-1.0, 1.0, -1.0, 1.0, -10.0, 10.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
}

/// A symmetric perspective projection looking down -z, identity modelview.
pub fn perspective(fovy_deg: f64, near: f64, far: f64) {
    let t = near * (fovy_deg.to_radians() / 2.0).tan();
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-t, t, -t, t, near, far);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
}

/// The lighting cases' material on both faces, lighting and light 0 on, light 0
/// with [`LIGHT_AMBIENT`] and white diffuse and specular.
pub fn standard_lighting() {
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    matv(GL_FRONT_AND_BACK, GL_EMISSION, rgba(EMISSION));
    matv(GL_FRONT_AND_BACK, GL_AMBIENT, rgba(AMBIENT));
    matv(GL_FRONT_AND_BACK, GL_DIFFUSE, rgba(DIFFUSE));
    matv(GL_FRONT_AND_BACK, GL_SPECULAR, rgba(SPECULAR));
    lightv(GL_LIGHT0, GL_AMBIENT, rgba(LIGHT_AMBIENT));
    lightv(GL_LIGHT0, GL_DIFFUSE, [1.0; 4]);
    lightv(GL_LIGHT0, GL_SPECULAR, [1.0; 4]);
}

/// `e + a * a_model`: what a vertex gets with no light contributing at all.
pub fn base_colour() -> [f32; 3] {
    std::array::from_fn(|c| EMISSION[c] + AMBIENT[c] * MODEL_AMBIENT)
}

/// The base plus light 0's ambient term (attenuation and spot factor 1).
pub fn ambient_only_colour() -> [f32; 3] {
    let b = base_colour();
    std::array::from_fn(|c| b[c] + AMBIENT[c] * LIGHT_AMBIENT[c])
}

/// An axis-aligned quad in the plane z with the current normal.
pub fn quad(x0: f32, y0: f32, x1: f32, y1: f32, z: f32) {
    glBegin(GL_QUADS);
    glVertex3f(x0, y0, z);
    glVertex3f(x1, y0, z);
    glVertex3f(x1, y1, z);
    glVertex3f(x0, y1, z);
    glEnd();
}

/// [-1, 1]^2 in the plane z as n x n cells of triangle strips, normal +z
/// (n even puts a vertex at the origin).
pub fn grid(n: usize, z: f32) {
    glNormal3f(0.0, 0.0, 1.0);
    let at = |i: usize| -1.0 + 2.0 * i as f32 / n as f32;
    for j in 0..n {
        glBegin(GL_TRIANGLE_STRIP);
        for i in 0..=n {
            glVertex3f(at(i), at(j + 1), z);
            glVertex3f(at(i), at(j), z);
        }
        glEnd();
    }
}

/// A sphere of radius r at the origin, outward unit normals, counter-clockwise
/// from outside, as triangle strips (one per stack).
pub fn sphere(r: f32, slices: usize, stacks: usize) {
    use std::f64::consts::PI;
    for i in 0..stacks {
        let lat = |k: usize| -PI / 2.0 + PI * k as f64 / stacks as f64;
        let (p1, p0) = (lat(i + 1), lat(i));
        glBegin(GL_TRIANGLE_STRIP);
        for j in 0..=slices {
            let t = 2.0 * PI * (j % slices) as f64 / slices as f64;
            for p in [p1, p0] {
                let (nx, ny, nz) = (p.cos() * t.sin(), p.sin(), p.cos() * t.cos());
                glNormal3f(nx as f32, ny as f32, nz as f32);
                glVertex3f(r * nx as f32, r * ny as f32, r * nz as f32);
            }
        }
        glEnd();
    }
}

/// Panics unless `got` is within `tol` of `want` in every RGB channel.
#[track_caller]
pub fn assert_rgb(got: [u8; 3], want: [u8; 3], tol: u8, what: &str) {
    assert!(
        (0..3).all(|c| got[c].abs_diff(want[c]) <= tol),
        "{what}: got {got:?}, want {want:?} (tolerance {tol})"
    );
}

/// Panics unless every non-background pixel is within `tol` of `want`, and at
/// least `min_covered` pixels are covered.
#[track_caller]
pub fn assert_uniform(img: &Image, want: [u8; 3], tol: u8, min_covered: usize, what: &str) {
    img.assert_only(&[want], tol, what);
    let n = img.count_non_bg();
    assert!(
        n >= min_covered,
        "{what}: only {n} pixels covered, expected at least {min_covered}"
    );
}

/// Panics unless every pixel is the background or lies channel-wise between `lo`
/// and `hi` (inclusive, widened by `tol`): nothing a NaN or an overflow produced.
#[track_caller]
pub fn assert_between(img: &Image, lo: [u8; 3], hi: [u8; 3], tol: u8, what: &str) {
    for (x, y, p) in img.pixels() {
        if p[..3] == BG {
            continue;
        }
        let ok = (0..3).all(|c| {
            p[c] as i32 >= lo[c] as i32 - tol as i32 && p[c] as i32 <= hi[c] as i32 + tol as i32
        });
        assert!(
            ok,
            "{what}: pixel ({x}, {y}) = {p:?} outside [{lo:?}, {hi:?}]"
        );
    }
}

/// Sends enough (zero-area) triangles that the context's framebuffer hands its
/// bins to the queue thread and the pool from then on, as a long-running
/// program's does (`raster/frame.rs`, `ASYNC_AFTER_TRIANGLES`); draws nothing.
pub fn warm_up() {
    glBegin(GL_TRIANGLE_STRIP);
    for _ in 0..70_000 {
        glVertex2f(0.25, 0.25);
    }
    glEnd();
}
