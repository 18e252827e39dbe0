//! A `glBegin`/`glEnd` drawn in chunks (`batch.rs`) must give the same bytes as
//! the same primitive drawn in one piece: every primitive type, with vertex
//! counts that cross many chunk boundaries at every offset, under smooth and flat
//! shading, lighting (one- and two-sided, colour material), `glMaterial` inside
//! the primitive, outlined and point polygon modes with edge flags, and line
//! stipple.

use super::{BATCH_CHUNK, MIN_BATCH_CHUNK};
use crate::core::context::{Cap, Context};
use crate::core::light::{LightParam, MaterialParam};
use crate::core::types::{ColorMaterialMode, Face, PolygonMode, Primitive, ShadeModel};
use crate::raster::frame::LightLaterMode;
use glam::{Vec3, Vec4};

const SIZE: i32 = 64;
const GL_LINE_STIPPLE: u32 = 0x0B24;

/// One way of drawing the scene.
#[derive(Clone, Copy, Debug, Default)]
struct Setup {
    flat: bool,
    lit: bool,
    two_side: bool,
    color_material: bool,
    /// Call glMaterial inside the primitive every this many vertices (0: never).
    material_every: usize,
    polygon_mode: Option<PolygonMode>,
    /// Clear the edge flag of every this many vertices (0: never).
    edge_off_every: usize,
    stipple: bool,
    /// Zoom in so that primitives cross the view volume and get clipped, and
    /// mirror so that they face backwards.
    zoom: bool,
    /// Cull this face.
    cull: Option<Face>,
    /// Leave the lighting of every batch that can to its bin
    /// (`core::lighting::later`).
    light_later: bool,
}

/// Vertex `i` of `n` of a primitive of type `prim`: spirals around the centre,
/// so that consecutive primitives have visible, varied area and overlap.
fn position(prim: Primitive, i: usize) -> Vec4 {
    let t = i as f32;
    let (r, a) = match prim {
        // Fans and polygons: vertex 0 is the hub.
        Primitive::TriangleFan | Primitive::Polygon if i == 0 => (0.05, 0.0),
        Primitive::TriangleFan | Primitive::Polygon => (0.3 + 0.002 * t, 0.21 * t),
        // Strips: alternately inner and outer edge of a band.
        Primitive::TriangleStrip | Primitive::QuadStrip => {
            let outer = i % 2 == 1;
            let step = (i / 2) as f32;
            (
                if outer { 0.9 } else { 0.5 } - 0.0015 * step,
                0.19 * step + if outer { 0.05 } else { 0.0 },
            )
        }
        // Independent primitives: small shapes around a spiral.
        Primitive::Triangles | Primitive::Quads => {
            let k = match prim {
                Primitive::Triangles => 3,
                _ => 4,
            };
            let (shape, corner) = ((i / k) as f32, (i % k) as f32);
            let centre_r = 0.2 + 0.008 * shape;
            let centre_a = 0.7 * shape;
            let c = Vec4::new(
                centre_r * centre_a.cos(),
                centre_r * centre_a.sin(),
                0.0,
                1.0,
            );
            let ca = corner * std::f32::consts::TAU / k as f32 + 0.3 * shape;
            return c + Vec4::new(0.25 * ca.cos(), 0.25 * ca.sin(), 0.0, 0.0);
        }
        _ => (0.1 + 0.003 * t, 0.53 * t),
    };
    Vec4::new(r * a.cos(), r * a.sin(), 0.1 * (0.37 * t).sin(), 1.0)
}

fn colour(i: usize) -> Vec4 {
    let t = i as f32;
    Vec4::new(
        0.5 + 0.5 * (0.31 * t).sin(),
        0.5 + 0.5 * (0.17 * t + 1.0).sin(),
        0.5 + 0.5 * (0.23 * t + 2.0).sin(),
        1.0,
    )
}

fn normal(i: usize) -> Vec3 {
    let t = i as f32;
    Vec3::new(0.6 * (0.29 * t).sin(), 0.6 * (0.41 * t).cos(), 1.0)
}

/// Renders `n` vertices of `prim` with `chunk` as the context's chunk size;
/// returns the framebuffer, the largest batch seen, and the state after glEnd.
fn render(prim: Primitive, n: usize, s: Setup, chunk: usize) -> (Vec<[u8; 4]>, usize, String) {
    render_queued(prim, n, s, chunk, true)
}

/// [`render`], with filled triangles queued for the frame (`raster/frame.rs`) or
/// drawn at the end of each batch.
fn render_queued(
    prim: Primitive,
    n: usize,
    s: Setup,
    chunk: usize,
    queue: bool,
) -> (Vec<[u8; 4]>, usize, String) {
    let mut c = Context::new(SIZE, SIZE, 24);
    c.queue_triangles = queue;
    c.batch_chunk = chunk;
    c.fb.light_mode = if s.light_later {
        LightLaterMode::Always
    } else {
        LightLaterMode::Never
    };
    if s.zoom {
        // Mirrored, so that the polygons face backwards.
        c.ortho(0.45, -0.45, -0.45, 0.45, -1.0, 1.0).unwrap();
    } else {
        c.ortho(-1.0, 1.0, -1.0, 1.0, -1.0, 1.0).unwrap();
    }
    if s.flat {
        c.raster.shade_model = ShadeModel::Flat;
    }
    if let Some(face) = s.cull {
        c.raster.cull_enabled = true;
        c.raster.cull_face = face;
    }
    if let Some(m) = s.polygon_mode {
        c.raster.polygon_mode_front = m;
        c.raster.polygon_mode_back = m;
    }
    if s.stipple {
        c.raster.line_stipple = (2, 0x3F1D);
        c.set_enabled(Cap::Other(GL_LINE_STIPPLE), true).unwrap();
    }
    if s.lit {
        c.set_enabled(Cap::Lighting, true).unwrap();
        c.set_enabled(Cap::Light(0), true).unwrap();
        c.set_enabled(Cap::Normalize, true).unwrap();
        c.light(0, LightParam::Position(Vec4::new(0.3, 0.5, 1.0, 0.0)))
            .unwrap();
        c.light(0, LightParam::Specular(Vec4::new(0.8, 0.8, 0.6, 1.0)))
            .unwrap();
        c.material(
            Face::FrontAndBack,
            MaterialParam::Specular(Vec4::splat(0.7)),
        )
        .unwrap();
        c.material(Face::FrontAndBack, MaterialParam::Shininess(12.0))
            .unwrap();
        c.material(
            Face::Back,
            MaterialParam::Diffuse(Vec4::new(0.2, 0.3, 0.9, 1.0)),
        )
        .unwrap();
        c.lighting_mut().model.two_side = s.two_side;
        if s.color_material {
            c.color_material(Face::FrontAndBack, ColorMaterialMode::AmbientAndDiffuse);
            c.set_enabled(Cap::ColorMaterial, true).unwrap();
        }
    }
    c.begin(prim).unwrap();
    let mut largest = 0;
    for i in 0..n {
        c.set_color(colour(i));
        c.set_normal(normal(i));
        if s.edge_off_every > 0 {
            c.set_edge_flag(i % s.edge_off_every != 0);
        }
        if s.material_every > 0 && i % s.material_every == 2 {
            let t = i as f32 * 0.13;
            let face = [Face::Front, Face::Back, Face::FrontAndBack][i % 3];
            c.material(
                face,
                MaterialParam::Diffuse(Vec4::new(t.sin().abs(), 0.5, t.cos().abs(), 1.0)),
            )
            .unwrap();
            if i % 4 == 0 {
                c.material(face, MaterialParam::Shininess(1.0 + (i % 100) as f32))
                    .unwrap();
            }
        }
        c.vertex(position(prim, i));
        largest = largest.max(c.batch.len());
    }
    if s.material_every > 0 {
        // One more after the last vertex: it applies from glEnd on.
        c.material(
            Face::Front,
            MaterialParam::Emission(Vec4::new(0.1, 0.0, 0.2, 1.0)),
        )
        .unwrap();
    }
    c.end().unwrap();
    assert_eq!(c.take_error(), None);
    let state = format!("{:?} {:?}", c.lighting().materials, c.current.color);
    (c.fb.get().color.to_vec(), largest, state)
}

fn covered(img: &[[u8; 4]]) -> usize {
    img.iter().filter(|p| p[..3] != [0, 0, 0]).count()
}

/// Vertex counts for `prim` that end a chunk at different offsets and stop in
/// the middle of a primitive.
fn counts(prim: Primitive) -> Vec<usize> {
    match prim {
        Primitive::Points | Primitive::Lines | Primitive::LineStrip | Primitive::LineLoop => {
            vec![301, 302]
        }
        _ => vec![203, 204, 206],
    }
}

fn check(prim: Primitive, s: Setup) {
    for n in counts(prim) {
        let (whole, largest, state) = render(prim, n, s, usize::MAX);
        assert_eq!(largest, n, "{prim:?}: one piece");
        assert!(
            covered(&whole) > 60,
            "{prim:?} {s:?}: the scene draws little ({} pixels)",
            covered(&whole)
        );
        let (unqueued, _, unqueued_state) = render_queued(prim, n, s, usize::MAX, false);
        let diff = whole.iter().zip(&unqueued).filter(|(a, b)| a != b).count();
        assert_eq!(
            diff, 0,
            "{prim:?}, {n} vertices, {s:?}: {diff} pixels differ between queued and not"
        );
        assert_eq!(state, unqueued_state, "{prim:?}: state after glEnd, queued");
        for chunk in [MIN_BATCH_CHUNK, 9, 13, 64] {
            let (chunked, largest, chunked_state) = render(prim, n, s, chunk);
            assert!(
                largest <= chunk + 3,
                "{prim:?}: the batch grew to {largest} with chunks of {chunk}"
            );
            let diff = whole.iter().zip(&chunked).filter(|(a, b)| a != b).count();
            assert_eq!(
                diff, 0,
                "{prim:?}, {n} vertices, chunks of {chunk}, {s:?}: {diff} pixels differ"
            );
            assert_eq!(
                state, chunked_state,
                "{prim:?} chunks of {chunk}: state after glEnd"
            );
        }
    }
}

fn all_primitives(s: Setup) {
    for prim in Primitive::ALL {
        check(prim, s);
    }
}

/// Culling and two-sided lighting decided when queued triangles are drawn give
/// the bytes of deciding them per batch, inside the view volume and clipped.
/// Queued and lit, the vertices of culled triangles are not lit at all
/// (`pipeline::drawn_vertices`); drawn per batch, every vertex is. Queued
/// with the lighting left to the bin (`core::lighting::later`: every batch
/// that can, colour material among them), the bytes are the same again.
#[test]
fn culled_two_sided_primitives_are_identical_queued_or_not() {
    for cull in [Face::Front, Face::Back, Face::FrontAndBack] {
        for zoom in [false, true] {
            for flat in [false, true] {
                for (two_side, material_every, color_material) in [
                    (true, 0, false),
                    (false, 0, false),
                    (false, 7, false),
                    (true, 5, false),
                    (true, 0, true),
                    (false, 0, true),
                ] {
                    let s = Setup {
                        zoom,
                        flat,
                        cull: Some(cull),
                        lit: true,
                        two_side,
                        material_every,
                        color_material,
                        ..Setup::default()
                    };
                    let later = Setup {
                        light_later: true,
                        ..s
                    };
                    for prim in Primitive::ALL {
                        let (queued, _, _) = render_queued(prim, 206, s, usize::MAX, true);
                        let (lit_later, _, _) = render_queued(prim, 206, later, usize::MAX, true);
                        let (unqueued, _, _) = render_queued(prim, 206, s, usize::MAX, false);
                        let diff = queued.iter().zip(&unqueued).filter(|(a, b)| a != b).count();
                        assert_eq!(diff, 0, "{prim:?} {s:?}: {diff} pixels differ");
                        let diff = lit_later
                            .iter()
                            .zip(&unqueued)
                            .filter(|(a, b)| a != b)
                            .count();
                        assert_eq!(diff, 0, "{prim:?} {later:?}: {diff} pixels differ");
                        if cull == Face::Back && !zoom && prim == Primitive::Triangles {
                            assert!(covered(&queued) > 60, "{prim:?} {s:?}: too little drawn");
                        }
                    }
                }
            }
        }
    }
}

/// Clipped primitives, queued for the frame or drawn per batch, give the same
/// bytes. (Chunks are not compared here: whether a batch holds a vertex outside
/// the view volume decides how its quads are split, as in Mesa.)
#[test]
fn clipped_primitives_are_identical_queued_or_not() {
    for s in [
        Setup {
            zoom: true,
            ..Setup::default()
        },
        Setup {
            zoom: true,
            lit: true,
            two_side: true,
            flat: true,
            ..Setup::default()
        },
        Setup {
            zoom: true,
            lit: true,
            two_side: true,
            ..Setup::default()
        },
    ] {
        for prim in Primitive::ALL {
            let n = 206;
            let (queued, _, _) = render_queued(prim, n, s, usize::MAX, true);
            let (unqueued, _, _) = render_queued(prim, n, s, usize::MAX, false);
            assert!(
                covered(&queued) > 60,
                "{prim:?} {s:?}: the scene draws little"
            );
            let diff = queued.iter().zip(&unqueued).filter(|(a, b)| a != b).count();
            assert_eq!(diff, 0, "{prim:?} {s:?}: {diff} pixels differ");
        }
    }
}

#[test]
fn smooth_unlit_primitives_are_identical_in_chunks() {
    all_primitives(Setup::default());
}

#[test]
fn flat_shaded_lit_primitives_are_identical_in_chunks() {
    all_primitives(Setup {
        flat: true,
        lit: true,
        ..Setup::default()
    });
}

#[test]
fn two_sided_lighting_with_material_changes_inside_is_identical_in_chunks() {
    for flat in [false, true] {
        all_primitives(Setup {
            flat,
            lit: true,
            two_side: true,
            material_every: 5,
            ..Setup::default()
        });
    }
}

#[test]
fn material_changes_at_every_vertex_are_identical_in_chunks() {
    all_primitives(Setup {
        lit: true,
        two_side: true,
        material_every: 1,
        ..Setup::default()
    });
}

#[test]
fn colour_material_is_identical_in_chunks() {
    all_primitives(Setup {
        lit: true,
        color_material: true,
        material_every: 7,
        ..Setup::default()
    });
}

#[test]
fn outlined_polygons_with_edge_flags_are_identical_in_chunks() {
    for mode in [PolygonMode::Line, PolygonMode::Point] {
        for flat in [false, true] {
            all_primitives(Setup {
                flat,
                polygon_mode: Some(mode),
                edge_off_every: 3,
                ..Setup::default()
            });
        }
    }
}

#[test]
fn stippled_lines_and_loops_are_identical_in_chunks() {
    for flat in [false, true] {
        all_primitives(Setup {
            flat,
            stipple: true,
            ..Setup::default()
        });
        all_primitives(Setup {
            flat,
            stipple: true,
            polygon_mode: Some(PolygonMode::Line),
            edge_off_every: 4,
            ..Setup::default()
        });
    }
}

#[test]
fn the_default_chunk_is_used_and_bounds_the_batch() {
    let mut c = Context::new(8, 8, 24);
    assert_eq!(c.batch_chunk, BATCH_CHUNK);
    c.begin(Primitive::TriangleStrip).unwrap();
    let mut largest = 0;
    for i in 0..5 * BATCH_CHUNK + 1 {
        c.vertex(Vec4::new((i % 2) as f32, (i / 2) as f32 * 1e-4, 0.0, 1.0));
        largest = largest.max(c.batch.len());
    }
    c.end().unwrap();
    assert!(largest <= BATCH_CHUNK + 1, "batch grew to {largest}");
}

#[test]
fn a_display_list_keeps_a_long_primitive_whole_and_replays_it_identically() {
    use crate::core::dlist::ListMode;
    let draw = |c: &mut Context| {
        c.begin(Primitive::TriangleStrip).unwrap();
        for i in 0..203 {
            c.color_command(colour(i));
            c.vertex(position(Primitive::TriangleStrip, i));
        }
        c.end().unwrap();
    };
    let immediate = {
        let mut c = Context::new(SIZE, SIZE, 24);
        c.batch_chunk = MIN_BATCH_CHUNK;
        draw(&mut c);
        c.fb.get().color.to_vec()
    };
    let mut c = Context::new(SIZE, SIZE, 24);
    c.batch_chunk = MIN_BATCH_CHUNK;
    c.new_list(1, ListMode::CompileAndExecute).unwrap();
    draw(&mut c);
    c.end_list().unwrap();
    assert_eq!(c.fb.get().color, immediate, "GL_COMPILE_AND_EXECUTE");
    c.fb.get().color.iter_mut().for_each(|p| *p = [0; 4]);
    c.call_list(1).unwrap();
    assert_eq!(c.fb.get().color, immediate, "glCallList");
    assert!(covered(&immediate) > 60);
}
