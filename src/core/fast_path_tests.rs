//! The immediate-mode fast paths (`Context::*_fast`) take a call only where it
//! cannot fail and does the same as the full command; everywhere else they
//! decline (return false) and change nothing, so the full command runs.

use super::Context;
use crate::core::dlist::ListMode;
use crate::core::types::Primitive;
use glam::{Vec3, Vec4};

#[test]
fn vertex_fast_appends_with_the_current_attributes_inside_begin_end() {
    let mut c = Context::new(8, 8, 16);
    assert!(!c.vertex_fast(Vec4::ONE), "outside glBegin/glEnd");
    assert_eq!(c.batch.len(), 0);
    c.begin(Primitive::Triangles).unwrap();
    assert!(c.normal_fast(Vec3::new(0.0, 1.0, 0.0)));
    assert!(c.color_fast(Vec4::new(0.25, 0.5, 0.75, 1.0)));
    assert!(c.texcoord_fast(Vec4::new(1.0, 2.0, 3.0, 4.0)));
    assert!(c.vertex_fast(Vec4::new(1.0, 2.0, 3.0, 1.0)));
    assert_eq!(
        c.batch.vertex(0),
        (
            Vec4::new(1.0, 2.0, 3.0, 1.0),
            Vec3::new(0.0, 1.0, 0.0),
            Vec4::new(0.25, 0.5, 0.75, 1.0),
            Vec4::new(1.0, 2.0, 3.0, 4.0),
            true
        )
    );
}

#[test]
fn vertex_fast_declines_a_full_chunk() {
    let mut c = Context::new(8, 8, 16);
    c.batch_chunk = 9;
    c.begin(Primitive::Triangles).unwrap();
    for _ in 0..9 {
        assert!(c.vertex_fast(Vec4::ONE));
    }
    assert!(
        !c.vertex_fast(Vec4::ONE),
        "the chunk must be flushed by Context::vertex"
    );
    assert_eq!(c.batch.len(), 9);
}

#[test]
fn fast_paths_decline_while_a_list_is_compiled() {
    let mut c = Context::new(8, 8, 16);
    c.new_list(1, ListMode::Compile).unwrap();
    c.begin(Primitive::Triangles).unwrap();
    let before = c.current;
    assert!(!c.normal_fast(Vec3::X));
    assert!(!c.color_fast(Vec4::ZERO));
    assert!(!c.texcoord_fast(Vec4::ZERO));
    assert!(!c.vertex_fast(Vec4::ONE));
    assert_eq!(c.current, before);
    assert_eq!(c.batch.len(), 0);
}

#[test]
fn color_fast_declines_outside_begin_end() {
    // There glColor also updates the colour-material state (section 2.14.3).
    let mut c = Context::new(8, 8, 16);
    assert!(!c.color_fast(Vec4::ZERO));
    assert_eq!(c.current.color, Vec4::ONE);
}

/// One immediate-mode call between `glBegin` and `glEnd`.
#[derive(Clone, Copy, Debug)]
enum Call {
    Vertex(Vec4),
    Normal(Vec3),
    Color(Vec4),
    TexCoord(Vec4),
    EdgeFlag(bool),
}

/// Makes `call` as the C entry points do: the fast path, else the full command.
fn call_fast(c: &mut Context, call: Call) {
    match call {
        Call::Vertex(v) => {
            if !c.vertex_fast(v) {
                c.vertex(v)
            }
        }
        Call::Normal(v) => {
            if !c.normal_fast(v) {
                c.normal_command(v)
            }
        }
        Call::Color(v) => {
            if !c.color_fast(v) {
                c.color_command(v)
            }
        }
        Call::TexCoord(v) => {
            if !c.texcoord_fast(v) {
                c.texcoord_command(v)
            }
        }
        Call::EdgeFlag(e) => c.edge_flag_command(e),
    }
}

/// A deterministic call sequence: vertices with normals, and now and then a
/// colour, texture coordinate or edge flag (every `every`-th vertex; 0: never).
fn calls(n: usize, every: usize) -> Vec<Call> {
    let mut out = Vec::new();
    for i in 0..n {
        let t = i as f32;
        if every > 0 && i % every == every / 2 {
            match (i / every) % 3 {
                0 => out.push(Call::Color(Vec4::new(0.1 * (t % 7.0), 0.5, 0.9, 1.0))),
                1 => out.push(Call::TexCoord(Vec4::new(t, 0.5, 0.0, 1.0))),
                _ => out.push(Call::EdgeFlag(i % 2 == 0)),
            }
        }
        out.push(Call::Normal(Vec3::new(
            (0.3 * t).sin(),
            (0.2 * t).cos(),
            1.0,
        )));
        let r = 0.2 + 0.7 * ((i % 13) as f32 / 13.0);
        out.push(Call::Vertex(Vec4::new(
            r * (0.7 * t).cos(),
            r * (0.7 * t).sin(),
            0.0,
            1.0,
        )));
    }
    out
}

/// The batch the calls must produce, built here from the spec's rule (each
/// vertex takes the current attributes) without the context's fast paths.
fn expected(calls: &[Call]) -> Vec<(Vec4, Vec3, Vec4, Vec4, bool)> {
    let mut cur = (Vec3::Z, Vec4::ONE, Vec4::new(0.0, 0.0, 0.0, 1.0), true);
    let mut out = Vec::new();
    for call in calls {
        match *call {
            Call::Vertex(p) => out.push((p, cur.0, cur.1, cur.2, cur.3)),
            Call::Normal(v) => cur.0 = v,
            Call::Color(v) => cur.1 = v,
            Call::TexCoord(v) => cur.2 = v,
            Call::EdgeFlag(e) => cur.3 = e,
        }
    }
    out
}

#[test]
fn an_armed_batch_holds_every_attribute_once_settled() {
    for every in [0, 1, 5, 40] {
        let seq = calls(60, every);
        let mut c = Context::new(8, 8, 16);
        c.begin(Primitive::Triangles).unwrap();
        assert!(c.batch.is_armed(), "an immediate-mode batch starts armed");
        for &call in &seq {
            call_fast(&mut c, call);
        }
        c.batch.settle();
        assert!(c.batch.is_settled());
        let got: Vec<_> = (0..c.batch.len()).map(|i| c.batch.vertex(i)).collect();
        assert_eq!(
            got,
            expected(&seq),
            "attribute change every {every} vertices"
        );
    }
}

#[test]
fn a_batch_compiled_into_a_list_is_never_armed() {
    let mut c = Context::new(8, 8, 16);
    c.new_list(1, ListMode::Compile).unwrap();
    c.begin(Primitive::Triangles).unwrap();
    assert!(!c.batch.is_armed());
}

/// Draws `seq` as `prim` in a fresh context, through the fast paths or only
/// through the full commands; returns the framebuffer and the current state.
fn draw(
    prim: Primitive,
    seq: &[Call],
    chunk: usize,
    outline: bool,
    fast: bool,
) -> (Vec<[u8; 4]>, String) {
    use crate::core::context::Cap;
    use crate::core::light::LightParam;
    use crate::core::types::PolygonMode;
    let mut c = Context::new(32, 32, 24);
    c.batch_chunk = chunk;
    if outline {
        // Edge flags decide which edges are drawn.
        c.raster.polygon_mode_front = PolygonMode::Line;
        c.raster.polygon_mode_back = PolygonMode::Line;
    }
    c.set_enabled(Cap::Lighting, true).unwrap();
    c.set_enabled(Cap::Light(0), true).unwrap();
    c.light(0, LightParam::Position(Vec4::new(0.3, 0.5, 1.0, 0.0)))
        .unwrap();
    c.begin(prim).unwrap();
    for &call in seq {
        if fast {
            call_fast(&mut c, call);
        } else {
            match call {
                Call::Vertex(v) => c.vertex(v),
                Call::Normal(v) => c.normal_command(v),
                Call::Color(v) => c.color_command(v),
                Call::TexCoord(v) => c.texcoord_command(v),
                Call::EdgeFlag(e) => c.edge_flag_command(e),
            }
        }
    }
    c.end().unwrap();
    (c.fb.get().color.to_vec(), format!("{:?}", c.current))
}

#[test]
fn armed_batches_draw_what_the_full_commands_draw_across_chunks() {
    use crate::core::batch::MIN_BATCH_CHUNK;
    for prim in [
        Primitive::Triangles,
        Primitive::TriangleStrip,
        Primitive::Polygon,
        Primitive::LineLoop,
    ] {
        for every in [0, 3, 17] {
            let seq = calls(90, every);
            for (chunk, outline) in [
                (MIN_BATCH_CHUNK, false),
                (11, true),
                (8192, false),
                (8192, true),
            ] {
                let slow = draw(prim, &seq, chunk, outline, false);
                let fast = draw(prim, &seq, chunk, outline, true);
                assert!(slow.0.iter().any(|p| p[..3] != [0, 0, 0]), "{prim:?} drew");
                assert_eq!(
                    fast, slow,
                    "{prim:?}, change every {every}, chunk {chunk}, outline {outline}"
                );
            }
        }
    }
}
