//! Rasterization on the worker pool (src/raster/bin.rs, pool.rs): every scene
//! gives the same bytes with 1, 2, 3 and 7 rasterizer threads. The scenes are
//! large batches (one glBegin/glEnd each, well above the single-thread
//! threshold) whose triangles cross many screen bands: overlapping depth-tested
//! lit geometry, blending, mipmapped textures, many tiny triangles, scissor,
//! polygon stipple, and filled polygons mixed with lines in one batch.

use super::scene::*;
use super::target::*;
use gl_lite::ffi::enums::*;
use gl_lite::ffi::gl::*;
use gl_lite::ffi::osmesa::*;
use gl_lite::raster::pool::set_thread_count;

const GL_SRC_ALPHA: GLenum = 0x0302;
const GL_ONE_MINUS_SRC_ALPHA: GLenum = 0x0303;
const GL_TEXTURE_2D: GLenum = 0x0DE1;
const GL_TEXTURE_MIN_FILTER: GLenum = 0x2801;
const GL_TEXTURE_MAG_FILTER: GLenum = 0x2800;
const GL_LINEAR: GLint = 0x2601;
const GL_LINEAR_MIPMAP_LINEAR: GLint = 0x2703;
const GL_RGBA: GLenum = 0x1908;
const GL_POLYGON_STIPPLE: GLenum = 0x0B42;
const GL_SCISSOR_TEST: GLenum = 0x0C11;
const GL_BLEND: GLenum = 0x0BE2;
const GL_FILL: GLenum = 0x1B02;
const GL_CULL_FACE: GLenum = 0x0B44;
const GL_SHININESS: GLenum = 0x1601;

const W: i32 = 240;
const H: i32 = 200;

/// A sphere as one GL_TRIANGLES batch (one rasterized batch, unlike [`sphere`]).
fn sphere_batch(r: f32, slices: usize, stacks: usize) {
    use std::f64::consts::PI;
    let vertex = |i: usize, j: usize| {
        let p = -PI / 2.0 + PI * i as f64 / stacks as f64;
        let t = 2.0 * PI * (j % slices) as f64 / slices as f64;
        let (nx, ny, nz) = (p.cos() * t.sin(), p.sin(), p.cos() * t.cos());
        glNormal3f(nx as f32, ny as f32, nz as f32);
        glVertex3f(r * nx as f32, r * ny as f32, r * nz as f32);
    };
    glBegin(GL_TRIANGLES);
    for i in 0..stacks {
        for j in 0..slices {
            for (a, b) in [
                (i, j),
                (i + 1, j),
                (i + 1, j + 1),
                (i, j),
                (i + 1, j + 1),
                (i, j + 1),
            ] {
                vertex(a, b);
            }
        }
    }
    glEnd();
}

/// Overlapping depth-tested lit spheres (nearly screen-covering) and a floor.
fn lit_spheres() {
    perspective(50.0, 1.0, 20.0);
    glEnable(GL_DEPTH_TEST);
    standard_lighting();
    glMaterialf(GL_FRONT, GL_SHININESS, 30.0);
    lightv(GL_LIGHT0, GL_POSITION, [-2.0, 2.0, 1.0, 1.0]);
    glTranslatef(0.0, 0.0, -3.0);
    sphere_batch(1.2, 40, 20);
    glTranslatef(0.7, 0.3, -0.8);
    sphere_batch(1.3, 33, 17);
    glTranslatef(0.0, -1.2, 0.0);
    glRotatef(-80.0, 1.0, 0.0, 0.0);
    glScalef(3.0, 3.0, 3.0);
    grid(20, 0.0);
}

/// Big translucent triangles blended over each other, smooth-shaded.
fn blended() {
    ortho2d();
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    glBegin(GL_TRIANGLES);
    for k in 0..12 {
        let a = k as f32 * 0.53;
        glColor4f(1.0, 0.2 * k as f32 % 1.0, 0.3, 0.35);
        glVertex2f(-1.1 + 0.1 * a.sin(), -1.0);
        glColor4f(0.1, 0.9, 0.5 * a.cos().abs(), 0.6);
        glVertex2f(1.2, -0.9 + 0.15 * k as f32);
        glColor4f(0.3, 0.1, 1.0, 0.2);
        glVertex2f(0.3 * a.cos(), 1.1);
    }
    glEnd();
}

/// A perspective quad with a mipmapped, linearly filtered texture (the level of
/// detail comes from 2x2 quads, which band edges cut through).
fn textured() {
    for level in 0..5 {
        let n = 16 >> level;
        let mut texels = Vec::with_capacity(n * n * 4);
        for y in 0..n {
            for x in 0..n {
                let on = (x + y) % 2 == 0;
                texels.extend_from_slice(&[
                    if on { 255 } else { 30 },
                    (x * 255 / n) as u8,
                    (level * 60) as u8,
                    255,
                ]);
            }
        }
        // SAFETY: an n x n RGBA texture, n * n * 4 bytes.
        unsafe {
            glTexImage2D(
                GL_TEXTURE_2D,
                level as GLint,
                GL_RGBA as GLint,
                n as GLsizei,
                n as GLsizei,
                0,
                GL_RGBA,
                GL_UNSIGNED_BYTE,
                texels.as_ptr() as *const GLvoid,
            )
        };
    }
    glTexParameteri(
        GL_TEXTURE_2D,
        GL_TEXTURE_MIN_FILTER,
        GL_LINEAR_MIPMAP_LINEAR,
    );
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glEnable(GL_TEXTURE_2D);
    perspective(60.0, 0.5, 50.0);
    glTranslatef(0.0, -0.6, -2.0);
    glRotatef(-70.0, 1.0, 0.0, 0.0);
    glBegin(GL_QUADS);
    for (s, t, x, y) in [
        (0.0, 0.0, -3.0, -1.0),
        (8.0, 0.0, 3.0, -1.0),
        (8.0, 12.0, 3.0, 12.0),
        (0.0, 12.0, -3.0, 12.0),
    ] {
        glColor3f(0.9, 0.8, 1.0);
        glTexCoord2f(s, t);
        glVertex3f(x, y, 0.0);
    }
    glEnd();
}

/// Thousands of triangles of a pixel or two, covering the whole target.
fn tiny_triangles() {
    ortho2d();
    let (nx, ny) = (W / 2, H / 2);
    glBegin(GL_TRIANGLES);
    for j in 0..ny {
        for i in 0..nx {
            let x0 = -1.0 + 2.0 * i as f32 / nx as f32;
            let y0 = -1.0 + 2.0 * j as f32 / ny as f32;
            let (dx, dy) = (2.0 / nx as f32, 2.0 / ny as f32);
            let jitter = ((i * 7 + j * 13) % 5) as f32 * 0.13 * dx;
            glColor3f(i as f32 / nx as f32, j as f32 / ny as f32, 0.5);
            glVertex2f(x0 + jitter, y0);
            glVertex2f(x0 + dx, y0 + jitter * 0.5);
            glVertex2f(x0, y0 + dy);
            glColor3f(0.2, i as f32 / nx as f32, j as f32 / ny as f32);
            glVertex2f(x0 + dx, y0 + jitter * 0.5);
            glVertex2f(x0 + dx, y0 + dy);
            glVertex2f(x0, y0 + dy);
        }
    }
    glEnd();
}

/// A screen-covering smooth quad drawn through a scissor box whose edges are not on band edges.
fn scissored() {
    ortho2d();
    glEnable(GL_SCISSOR_TEST);
    glScissor(23, 17, 181, 139);
    glBegin(GL_QUADS);
    glColor3f(1.0, 0.0, 0.0);
    glVertex2f(-1.0, -1.0);
    glColor3f(0.0, 1.0, 0.0);
    glVertex2f(1.0, -1.0);
    glColor3f(0.0, 0.0, 1.0);
    glVertex2f(1.0, 1.0);
    glColor3f(1.0, 1.0, 1.0);
    glVertex2f(-1.0, 1.0);
    glEnd();
}

/// Stippled big triangles.
fn stippled() {
    ortho2d();
    let mut pattern = [0u8; 128];
    for (k, b) in pattern.iter_mut().enumerate() {
        *b = (k as u8).wrapping_mul(37) ^ 0x5a;
    }
    // SAFETY: 32 x 32 bits, 128 bytes.
    unsafe { glPolygonStipple(pattern.as_ptr()) };
    glEnable(GL_POLYGON_STIPPLE);
    glBegin(GL_TRIANGLES);
    glColor3f(0.9, 0.6, 0.1);
    glVertex2f(-1.0, -1.0);
    glVertex2f(1.0, -0.8);
    glVertex2f(-0.2, 1.0);
    glColor3f(0.1, 0.6, 0.9);
    glVertex2f(1.0, 1.0);
    glVertex2f(-1.0, 0.9);
    glVertex2f(0.1, -1.0);
    glEnd();
}

/// Front faces filled, back faces as lines, in one batch: the lines must land
/// between the triangles drawn before and after them.
fn fill_and_lines() {
    ortho2d();
    glDisable(GL_CULL_FACE);
    glPolygonMode(GL_FRONT, GL_FILL);
    glPolygonMode(GL_BACK, GL_LINE);
    glLineWidth(3.0);
    glBegin(GL_TRIANGLES);
    for k in 0..10 {
        let a = k as f32 * 0.7;
        let (c, s) = (a.cos(), a.sin());
        glColor3f(0.5 + 0.5 * c, 0.5 + 0.5 * s, (k % 3) as f32 / 2.0);
        // Alternate windings: front (filled), then back (outlined).
        let p = [(-1.0, -0.9 * c), (1.0, -0.9 * s), (0.4 * s, 1.0)];
        let order: [usize; 3] = if k % 2 == 0 { [0, 1, 2] } else { [0, 2, 1] };
        for i in order {
            glVertex2f(p[i].0, p[i].1);
        }
    }
    glEnd();
}

fn render_with(threads: usize, scene: fn()) -> Image {
    set_thread_count(Some(threads));
    let t = Target::new(W, H);
    warm_up();
    scene();
    assert_eq!(errors(), vec![], "GL errors ({threads} threads)");
    let img = t.finish();
    set_thread_count(None);
    img
}

#[test]
fn every_scene_gives_the_same_bytes_on_1_2_3_and_7_threads() {
    let _s = serial();
    let scenes: [(&str, fn(), usize); 7] = [
        ("lit spheres", lit_spheres, 30000),
        ("blended", blended, 30000),
        ("textured", textured, 15000),
        ("tiny triangles", tiny_triangles, 40000),
        ("scissored", scissored, 20000),
        ("stippled", stippled, 10000),
        ("fill and lines", fill_and_lines, 15000),
    ];
    for (name, scene, min_covered) in scenes {
        let one = render_with(1, scene);
        let covered = one.count_non_bg();
        assert!(
            covered >= min_covered,
            "{name}: only {covered} pixels drawn"
        );
        for threads in [2, 3, 7] {
            let many = render_with(threads, scene);
            let diff = one
                .pixels()
                .filter(|(x, y, p)| many.at(*x, *y) != *p)
                .count();
            assert_eq!(
                diff, 0,
                "{name}: {diff} pixels differ with {threads} threads"
            );
            assert!(many == one, "{name}: {threads} threads");
        }
    }
}

/// Layers of screen-covering triangles drawn back to front, depth-tested:
/// a large-triangle bin that stays queued until `glFinish`, which draws it
/// deferred, in bands, copying each band's rows to the client buffer as the
/// band is done.
fn layers() {
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    ortho2d();
    glBegin(GL_TRIANGLES);
    for k in 0..12 {
        let z = 0.9 - 0.15 * k as f32;
        let c = k as f32 / 12.0;
        // Two triangles over the whole target, their far corners tilted so
        // that every layer's depth varies across it.
        for (x, y, dz) in [(-1.0, -1.0, 0.0), (1.0, -1.0, 0.05), (1.0, 1.0, 0.1)] {
            glColor3f(c, 1.0 - c, 0.5 * (x + 1.0));
            glVertex3f(x, y, -(z + dz));
        }
        for (x, y, dz) in [(-1.0, -1.0, 0.0), (1.0, 1.0, 0.1), (-1.0, 1.0, 0.07)] {
            glColor3f(1.0 - c, 0.5 * (y + 1.0), c);
            glVertex3f(x, y, -(z + dz));
        }
    }
    glEnd();
}

/// 70,000 tiny triangles (more than a context draws before it starts its
/// rasterizer threads), then a clear.
fn warm_up() {
    ortho2d();
    glBegin(GL_TRIANGLES);
    for i in 0..70_000 {
        let (x, y) = (
            (i % 200) as f32 / 100.0 - 1.0,
            (i / 200 % 200) as f32 / 100.0 - 1.0,
        );
        glVertex2f(x, y);
        glVertex2f(x + 0.01, y);
        glVertex2f(x, y + 0.01);
    }
    glEnd();
    glFinish();
}

/// The client buffer holds the framebuffer (as `glReadPixels` reads it) after
/// a frame whose rows are copied band by band as they are drawn: with 1, 2 and
/// 3 threads, rows bottom or top first (`OSMESA_Y_UP`), and a row length past
/// the width (`OSMESA_ROW_LENGTH`), whose extra pixels stay untouched.
#[test]
fn banded_frames_reach_the_client_buffer_in_every_layout() {
    const GL_UNSIGNED_BYTE: GLenum = 0x1401;
    let _s = serial();
    for threads in [1, 2, 3] {
        set_thread_count(Some(threads));
        for (y_up, extra) in [(true, 0), (false, 0), (true, 7), (false, 3)] {
            let row_len = W + extra;
            let t = Target::unbound(row_len, H);
            // SAFETY: ctx is live; the buffer holds row_len * H RGBA pixels and
            // lives as long as the target.
            let ok = unsafe {
                OSMesaMakeCurrent(t.ctx, t.buffer_ptr() as *mut GLvoid, GL_UNSIGNED_BYTE, W, H)
            };
            assert_eq!(ok, GL_TRUE);
            OSMesaPixelStore(OSMESA_Y_UP, y_up as GLint);
            OSMesaPixelStore(OSMESA_ROW_LENGTH, row_len);
            // Enough triangles first that the context hands bins to its
            // queue thread and draws large ones on the pool.
            warm_up();
            layers();
            let img = t.finish();
            let mut read = vec![0u8; (W * H * 4) as usize];
            // SAFETY: W x H RGBA pixels fit `read` (pack alignment 4, rows of 4W bytes).
            unsafe {
                glReadPixels(
                    0,
                    0,
                    W,
                    H,
                    GL_RGBA,
                    GL_UNSIGNED_BYTE,
                    read.as_mut_ptr() as *mut GLvoid,
                )
            };
            assert_eq!(errors(), vec![]);
            let what = format!("{threads} threads, y up {y_up}, row length {row_len}");
            let mut colours = std::collections::HashSet::new();
            for y in 0..H {
                let by = if y_up { y } else { H - 1 - y };
                for x in 0..row_len {
                    let got = img.at(x, by);
                    if x >= W {
                        assert_eq!(got, [GUARD_FILL; 4], "{what}: pixel ({x}, {by}) written");
                        continue;
                    }
                    let i = 4 * (y * W + x) as usize;
                    let want = [read[i], read[i + 1], read[i + 2], read[i + 3]];
                    assert_eq!(got, want, "{what}: pixel ({x}, {y})");
                    colours.insert(want);
                }
            }
            // The frame is the nearest layer's smooth colours, not one value.
            assert!(colours.len() > 100, "{what}: {} colours", colours.len());
        }
    }
    set_thread_count(None);
}
