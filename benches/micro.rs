//! Rust-side micro-benchmarks of the vertex and raster stages (issue 6).
//!
//! ```sh
//! cargo bench --bench micro            # all stages
//! cargo bench --bench micro -- light   # only benchmarks whose name contains "light"
//! ```
//!
//! Standard library only (no harness crate, so `cargo test --release` builds
//! nothing extra): each benchmark runs a warm-up, then `ROUNDS` timed rounds,
//! and prints the median and the fastest round per item. The vertex stage is
//! the benchmark scenes' state (benches/scenes/sphere_grid.h: eight positional
//! lights with linear attenuation, local viewer, separate specular, shininess
//! 40) over the vertices of one 64 x 48 sphere; the raster stage draws many
//! small triangles and a few big ones into a 512 x 512 buffer with a depth test.

use gl_lite::core::light::{Light, LightModel, LightingState, Material};
use gl_lite::core::lighting::compiled::{CompiledLighting, Kernel, Scratch};
use gl_lite::core::lighting::general::light_vertex;
use gl_lite::core::lighting::{LitColor, Vertices};
use gl_lite::core::types::CompareFunc;
use gl_lite::raster::fragment::FragmentOps;
use gl_lite::raster::framebuffer::Framebuffer;
use gl_lite::raster::triangle::draw_triangle;
use gl_lite::raster::{Shading, WinVertex};
use glam::{Mat4, Vec3, Vec4};
use std::hint::black_box;
use std::time::Instant;

const ROUNDS: usize = 15;

/// Runs `f` (which processes `items` items) and prints ns per item.
fn bench(filter: &Option<String>, name: &str, items: usize, mut f: impl FnMut()) {
    if filter.as_ref().is_some_and(|s| !name.contains(s.as_str())) {
        return;
    }
    for _ in 0..3 {
        f();
    }
    let mut t: Vec<f64> = (0..ROUNDS)
        .map(|_| {
            let t0 = Instant::now();
            f();
            t0.elapsed().as_secs_f64()
        })
        .collect();
    t.sort_by(f64::total_cmp);
    let per = |s: f64| s * 1e9 / items as f64;
    println!(
        "{name:<44} {:>10.2} ns/item (median)  {:>10.2} ns/item (best)  {items} items",
        per(t[ROUNDS / 2]),
        per(t[0])
    );
}

/// The eight-light state of the vertex-bound scenes, in eye space.
fn eight_lights() -> LightingState {
    let col = [
        [1.0, 0.3, 0.3],
        [1.0, 0.7, 0.2],
        [0.9, 0.9, 0.3],
        [0.3, 1.0, 0.3],
        [0.2, 0.9, 0.9],
        [0.3, 0.4, 1.0],
        [0.7, 0.3, 1.0],
        [1.0, 0.4, 0.8],
    ];
    let mut s = LightingState {
        enabled: true,
        ..Default::default()
    };
    s.model = LightModel {
        ambient: Vec4::new(0.08, 0.08, 0.08, 1.0),
        local_viewer: true,
        two_side: false,
        separate_specular: true,
    };
    for (i, l) in s.lights.iter_mut().enumerate() {
        *l = Light::new(i);
        let a = std::f32::consts::TAU * (i as f32 + 0.5) / 8.0;
        let z = if i % 2 == 1 { 1.5 } else { 3.0 };
        l.position = Vec4::new(4.5 * a.cos(), 4.5 * a.sin(), z - 12.0, 1.0);
        let c = Vec3::from(col[i]);
        l.diffuse = (c * 0.4).extend(1.0);
        l.specular = (c * 0.7).extend(1.0);
        l.linear_attenuation = 0.05;
        l.enabled = true;
    }
    s.materials.front = Material {
        ambient: Vec4::new(0.6, 0.5, 0.7, 1.0),
        diffuse: Vec4::new(0.6, 0.5, 0.7, 1.0),
        specular: Vec4::new(0.8, 0.8, 0.8, 1.0),
        shininess: 40.0,
        ..Material::default()
    };
    s
}

/// Object-space positions and normals of a 64 x 48 sphere of radius 0.42.
fn sphere() -> (Vec<Vec4>, Vec<Vec3>) {
    let (slices, stacks) = (64, 48);
    let mut p = Vec::new();
    let mut n = Vec::new();
    for i in 0..=stacks {
        let phi = std::f32::consts::PI * i as f32 / stacks as f32;
        for j in 0..=slices {
            let th = std::f32::consts::TAU * j as f32 / slices as f32;
            let d = Vec3::new(phi.sin() * th.cos(), phi.sin() * th.sin(), phi.cos());
            n.push(d);
            p.push((d * 0.42).extend(1.0));
        }
    }
    (p, n)
}

fn vertex_stage(filter: &Option<String>) {
    let state = eight_lights();
    let compiled = CompiledLighting::compile(&state);
    let (pos, nrm) = sphere();
    let n = pos.len();
    let mv = Mat4::from_translation(Vec3::new(0.5, -0.5, -12.0))
        * Mat4::from_axis_angle(Vec3::new(0.3, 1.0, 0.2).normalize(), 0.7);
    let top = 5.0 * (20f64).to_radians().tan();
    let proj = gl_lite::core::matrix::frustum(-top, top, -top, top, 5.0, 30.0);
    let mvp = proj * mv;
    let normal_m = glam::Mat3::from_mat4(mv.inverse()).transpose();
    let mut eye = vec![Vec4::ZERO; n];
    let mut clip = vec![Vec4::ZERO; n];
    let mut normals = vec![Vec3::ZERO; n];
    let colors = vec![Vec4::ONE; n];
    let mut out = vec![
        LitColor {
            primary: Vec4::ZERO,
            secondary: Vec4::ZERO,
        };
        n
    ];
    let mut scratch = Scratch::default();
    let transform = |eye: &mut [Vec4], clip: &mut [Vec4], normals: &mut [Vec3]| {
        for i in 0..n {
            eye[i] = mv * pos[i];
            clip[i] = mvp * pos[i];
            normals[i] = normal_m * nrm[i];
        }
    };
    bench(filter, "vertex/transform (eye, clip, normal)", n, || {
        transform(&mut eye, &mut clip, &mut normals);
        black_box((&eye, &clip, &normals));
    });
    transform(&mut eye, &mut clip, &mut normals);
    let mat = state.materials.front;
    let mut kernels = vec![("light/8 lights compiled portable", Kernel::Portable)];
    if Kernel::detect() == Kernel::Avx2 {
        kernels.push(("light/8 lights compiled avx2", Kernel::Avx2));
    }
    for (name, kernel) in kernels {
        bench(filter, name, n, || {
            compiled.run_with(
                kernel,
                &mat,
                false,
                Vertices::new(&eye, &normals, &colors),
                &mut scratch,
                &mut out,
            );
            black_box(&out);
        });
    }
    bench(filter, "light/8 lights general (reference)", n, || {
        for i in 0..n {
            out[i] = light_vertex(&state.lights, &state.model, &mat, eye[i], normals[i]);
        }
        black_box(&out);
    });
    bench(
        filter,
        "vertex/transform + light (default kernel)",
        n,
        || {
            transform(&mut eye, &mut clip, &mut normals);
            compiled.run(
                &mat,
                false,
                Vertices::new(&eye, &normals, &colors),
                &mut scratch,
                &mut out,
            );
            black_box((&clip, &out));
        },
    );
}

fn vertex(x: f32, y: f32, z: f32, c: Vec4) -> WinVertex {
    WinVertex {
        x,
        y,
        z,
        inv_w: 1.0,
        color: c,
        spec: Vec4::new(0.1, 0.1, 0.1, 0.0),
        fog: 0.0,
        tex: Vec4::ZERO,
    }
}

fn raster_stage(filter: &Option<String>) {
    let mut fb = Framebuffer::new(512, 512, 24);
    let mut ops = FragmentOps::simple(Some(CompareFunc::Less));
    ops.color_sum = true;
    let rect = fb.bounds();
    // Small triangles: a 3-pixel grid of pairs covering the buffer, like a
    // finely tessellated mesh (two triangles per 3 x 3 cell).
    let mut small = Vec::new();
    let step = 3.0f32;
    let mut y = 0.3f32;
    while y + step < 512.0 {
        let mut x = 0.2f32;
        while x + step < 512.0 {
            let z = 0.5 + 0.3 * ((x * 0.01).sin() * (y * 0.013).cos());
            let c = Vec4::new(x / 512.0, y / 512.0, 0.5, 1.0);
            let (a, b, cc, d) = (
                vertex(x, y, z, c),
                vertex(x + step, y, z, c * 0.9),
                vertex(x + step, y + step, z, c * 0.8),
                vertex(x, y + step, z, c * 0.7),
            );
            small.push([a, b, cc]);
            small.push([a, cc, d]);
            x += step;
        }
        y += step;
    }
    let big: Vec<[WinVertex; 3]> = (0..8)
        .map(|k| {
            let o = k as f32 * 20.0;
            let c = Vec4::new(0.2, 0.4, 0.9, 1.0);
            [
                vertex(10.0 + o, 5.0, 0.9 - o * 0.001, c),
                vertex(500.0, 40.0 + o, 0.2, c * 0.5),
                vertex(60.0, 505.0 - o, 0.6, c * 0.8),
            ]
        })
        .collect();
    bench(
        filter,
        "raster/small triangles (3x3 px cells)",
        small.len(),
        || {
            fb.clear_depth(rect, 1.0);
            for t in &small {
                draw_triangle(&mut fb, &ops, rect, [&t[0], &t[1], &t[2]], Shading::Smooth);
            }
            black_box(&fb);
        },
    );
    bench(
        filter,
        "raster/big triangles (~120k px each)",
        big.len(),
        || {
            fb.clear_depth(rect, 1.0);
            for t in &big {
                draw_triangle(&mut fb, &ops, rect, [&t[0], &t[1], &t[2]], Shading::Smooth);
            }
            black_box(&fb);
        },
    );
}

fn main() {
    // `cargo bench` passes `--bench`; any other argument filters by name.
    let filter = std::env::args().skip(1).find(|a| !a.starts_with("--"));
    vertex_stage(&filter);
    raster_stage(&filter);
}
