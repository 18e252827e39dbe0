//! A list whose triangle batches are merged (`dlist_merge.rs`) must draw the
//! same bytes and leave the same current state as the same list with its
//! batches kept apart (`DisplayLists::keep_batches_apart`), drawn one by one as
//! recorded: under every state that matters to the merge, with attributes
//! unknown at compile time, nested lists and `GL_COMPILE_AND_EXECUTE`.

use crate::core::batch::BATCH_CHUNK;
use crate::core::context::{Cap, Context};
use crate::core::dlist::{ListItem, ListMode};
use crate::core::light::{LightParam, MaterialParam};
use crate::core::types::{ColorMaterialMode, Face, PolygonMode, Primitive, ShadeModel};
use glam::{Vec3, Vec4};

const SIZE: i32 = 48;

/// State under which the list is called.
#[derive(Clone, Copy, Debug, Default)]
struct State {
    /// Lighting off, so that the vertex colours show.
    unlit: bool,
    flat: bool,
    two_side_culled: bool,
    outline: bool,
    color_material: bool,
}

/// How the list specifies its vertices.
#[derive(Clone, Copy, Debug, Default)]
struct Geometry {
    /// Strips of the grid (each shares its vertices with the next).
    rows: usize,
    /// Vertices per strip edge.
    cols: usize,
    /// Set the colour (red, the current colour when the list is compiled) from
    /// the fourth vertex of this strip on (`None`: never), so that the vertices
    /// before take the colour current when the list runs (green).
    color_from: Option<usize>,
    /// Draw the second strip as independent triangles and the third as a fan.
    mixed: bool,
    /// Set texture coordinates and clear edge flags on some vertices.
    extra_attributes: bool,
}

fn grid_vertex(g: &Geometry, row: usize, col: usize) -> (Vec4, Vec3) {
    let x = -0.9 + 1.8 * col as f32 / (g.cols - 1) as f32;
    let y = -0.9 + 1.8 * row as f32 / g.rows as f32;
    let z = 0.3 * (2.0 * x).sin() * (1.5 * y).cos();
    let n = Vec3::new(-0.6 * (2.0 * x).cos(), 0.45 * (1.5 * y).sin(), 1.0);
    (Vec4::new(x, y, z, 1.0), n)
}

/// Compiles list 1 into `c` with the geometry `g` (strip `r` from grid row `r`
/// to `r + 1`; the odd ones wound the other way, so that they face back).
fn compile(c: &mut Context, g: &Geometry, mode: ListMode) {
    c.new_list(1, mode).unwrap();
    for r in 0..g.rows {
        let prim = match (g.mixed, r) {
            (true, 1) => Primitive::Triangles,
            (true, 2) => Primitive::TriangleFan,
            _ => Primitive::TriangleStrip,
        };
        c.begin(prim).unwrap();
        let mut strip = Vec::new();
        let rows = if r % 2 == 0 { [r + 1, r] } else { [r, r + 1] };
        for col in 0..g.cols {
            strip.push(grid_vertex(g, rows[0], col));
            strip.push(grid_vertex(g, rows[1], col));
        }
        let order: Vec<usize> = match prim {
            // The strip's triangles, as independent ones (same shared vertices).
            Primitive::Triangles => (0..strip.len() - 2)
                .flat_map(|i| {
                    if i % 2 == 1 {
                        [i + 1, i, i + 2]
                    } else {
                        [i, i + 1, i + 2]
                    }
                })
                .collect(),
            _ => (0..strip.len()).collect(),
        };
        for (k, &i) in order.iter().enumerate() {
            let (p, n) = strip[i];
            if g.color_from == Some(r) && k == 3 {
                c.color_command(RED);
            }
            if g.extra_attributes {
                if k % 5 == 0 {
                    c.texcoord_command(Vec4::new(p.x, p.y, 0.0, 1.0));
                }
                if k % 7 == 3 {
                    c.edge_flag_command(k % 2 == 0);
                }
            }
            c.normal_command(n);
            c.vertex(p);
        }
        c.end().unwrap();
    }
    c.end_list().unwrap();
}

const RED: Vec4 = Vec4::new(1.0, 0.0, 0.0, 1.0);
const GREEN: Vec4 = Vec4::new(0.0, 1.0, 0.0, 1.0);

/// A lit, depth-tested context with the state `s`, and the current colour red.
fn context(s: &State) -> Context {
    let mut c = Context::new(SIZE, SIZE, 24);
    c.set_enabled(Cap::Lighting, true).unwrap();
    c.set_enabled(Cap::Light(0), true).unwrap();
    c.set_enabled(Cap::Light(1), true).unwrap();
    c.set_enabled(Cap::DepthTest, true).unwrap();
    c.light(0, LightParam::Position(Vec4::new(0.3, 0.5, 1.0, 0.0)))
        .unwrap();
    c.light(1, LightParam::Position(Vec4::new(-0.5, 0.2, 0.8, 1.0)))
        .unwrap();
    c.light(1, LightParam::Specular(Vec4::new(0.8, 0.8, 0.6, 1.0)))
        .unwrap();
    c.material(
        Face::FrontAndBack,
        MaterialParam::Specular(Vec4::splat(0.7)),
    )
    .unwrap();
    c.material(Face::FrontAndBack, MaterialParam::Shininess(20.0))
        .unwrap();
    c.material(
        Face::Back,
        MaterialParam::Diffuse(Vec4::new(0.2, 0.3, 0.9, 1.0)),
    )
    .unwrap();
    if s.unlit {
        c.set_enabled(Cap::Lighting, false).unwrap();
    }
    if s.flat {
        c.raster.shade_model = ShadeModel::Flat;
    }
    if s.two_side_culled {
        c.lighting_mut().model.two_side = true;
        c.raster.cull_enabled = true;
        c.raster.cull_face = Face::Front;
    }
    if s.outline {
        c.raster.polygon_mode_front = PolygonMode::Line;
        c.raster.polygon_mode_back = PolygonMode::Line;
    }
    if s.color_material {
        c.color_material(Face::FrontAndBack, ColorMaterialMode::AmbientAndDiffuse);
        c.set_enabled(Cap::ColorMaterial, true).unwrap();
    }
    c.ortho(-1.0, 1.0, -1.0, 1.0, -1.0, 1.0).unwrap();
    c.clear(true, true);
    c.set_color(RED);
    c.set_normal(Vec3::new(0.0, 1.0, 0.0));
    c
}

/// What a list leaves: the colour and depth buffers and the current attributes.
type Outcome = (Vec<[u8; 4]>, Vec<u32>, String);

fn outcome(c: &mut Context) -> Outcome {
    (
        c.fb.get().color.to_vec(),
        c.fb.get().depth.clone(),
        format!("{:?}", c.current),
    )
}

/// Compiles `g` (merged or apart), calls it twice (rotated between), and
/// returns what it drew and the number of merged runs in the list.
fn run(g: &Geometry, s: &State, merge: bool, mode: ListMode) -> (Outcome, usize) {
    let mut c = context(s);
    c.lists.keep_batches_apart = !merge;
    compile(&mut c, g, mode);
    c.set_color(GREEN);
    c.call_list(1).unwrap();
    c.mult_matrix(glam::Mat4::from_rotation_z(0.4));
    c.call_list(1).unwrap();
    assert_eq!(c.take_error(), None);
    let items = c.lists.take(1).unwrap();
    let merged = items
        .iter()
        .filter(|i| matches!(i, ListItem::Merged(_)))
        .count();
    c.lists.restore(1, items);
    (outcome(&mut c), merged)
}

/// Asserts that the merged list draws as the separate batches do, and that it
/// was merged into `runs` runs.
fn check(g: Geometry, s: State, runs: usize) {
    for mode in [ListMode::Compile, ListMode::CompileAndExecute] {
        let (apart, none) = run(&g, &s, false, mode);
        let (merged, n) = run(&g, &s, true, mode);
        assert_eq!(none, 0, "kept apart");
        assert_eq!(n, runs, "merged runs of {g:?}");
        assert!(
            apart.0.iter().filter(|p| p[..3] != [0, 0, 0]).count() > 200,
            "the list draws"
        );
        assert!(merged == apart, "{g:?} under {s:?}, {mode:?}");
    }
}

const GRID: Geometry = Geometry {
    rows: 6,
    cols: 9,
    color_from: None,
    mixed: false,
    extra_attributes: false,
};

#[test]
fn merged_strips_draw_as_the_separate_strips() {
    check(GRID, State::default(), 1);
}

#[test]
fn merged_strips_share_their_vertices() {
    let mut c = context(&State::default());
    compile(&mut c, &GRID, ListMode::Compile);
    let items = c.lists.take(1).unwrap();
    let [ListItem::Merged(m)] = &items[..] else {
        panic!("one merged run expected");
    };
    // Every grid vertex once: (rows + 1) rows of cols vertices.
    assert_eq!(m.merged.batch.len(), (GRID.rows + 1) * GRID.cols);
    let tris: usize = m.parts.iter().map(|p| p.batch.len() - 2).sum();
    assert_eq!(
        m.merged.batch.indices.as_ref().map(Vec::len),
        Some(3 * tris)
    );
}

#[test]
fn attributes_unknown_at_compile_time_stay_apart_from_known_equal_ones() {
    // The vertices before the list's glColor take the green current colour.
    for from in [Some(0), Some(3), None] {
        for flat in [false, true] {
            let s = State {
                unlit: true,
                flat,
                ..State::default()
            };
            let g = Geometry {
                color_from: from,
                ..GRID
            };
            check(g, s, 1);
        }
    }
}

#[test]
fn triangles_fans_and_strips_merge_together() {
    check(
        Geometry {
            mixed: true,
            ..GRID
        },
        State::default(),
        1,
    );
}

#[test]
fn flat_shading_two_sided_culled_and_extra_attributes_draw_the_same() {
    let s = State {
        flat: true,
        two_side_culled: true,
        ..State::default()
    };
    check(GRID, s, 1);
    let g = Geometry {
        extra_attributes: true,
        color_from: Some(2),
        ..GRID
    };
    check(g, State::default(), 1);
    check(
        g,
        State {
            flat: true,
            unlit: true,
            ..State::default()
        },
        1,
    );
}

#[test]
fn outlines_and_colour_material_draw_the_recorded_batches() {
    let g = Geometry {
        extra_attributes: true,
        mixed: true,
        color_from: Some(1),
        ..GRID
    };
    for s in [
        State {
            outline: true,
            ..State::default()
        },
        State {
            color_material: true,
            ..State::default()
        },
    ] {
        check(g, s, 1);
    }
}

#[test]
fn a_command_between_batches_ends_a_run_and_material_inside_is_never_merged() {
    let build = |c: &mut Context| {
        c.new_list(1, ListMode::Compile).unwrap();
        for r in 0..6 {
            if r == 3 {
                c.material_command(Face::Front, MaterialParam::Shininess(5.0))
                    .unwrap();
            }
            c.begin(Primitive::TriangleStrip).unwrap();
            if r == 5 {
                c.material_command(
                    Face::Front,
                    MaterialParam::Diffuse(Vec4::new(0.9, 0.2, 0.1, 1.0)),
                )
                .unwrap();
            }
            for col in 0..GRID.cols {
                for row in [r + 1, r] {
                    let (p, n) = grid_vertex(&GRID, row, col);
                    c.normal_command(n);
                    c.vertex(p);
                }
            }
            c.end().unwrap();
        }
        c.end_list().unwrap();
    };
    let mut outcomes = Vec::new();
    for merge in [false, true] {
        let mut c = context(&State::default());
        c.lists.keep_batches_apart = !merge;
        build(&mut c);
        c.call_list(1).unwrap();
        let items = c.lists.take(1).unwrap();
        let kinds: Vec<&str> = items
            .iter()
            .map(|i| match i {
                ListItem::Merged(_) => "merged",
                ListItem::Batch(_) => "batch",
                ListItem::Command(_) => "command",
                _ => "other",
            })
            .collect();
        if merge {
            // Strips 0-2 merge; 3 and 4 merge; 5 has a glMaterial inside.
            assert_eq!(kinds, ["merged", "command", "merged", "batch"]);
        }
        c.lists.restore(1, items);
        outcomes.push(outcome(&mut c));
    }
    assert!(outcomes[0] == outcomes[1]);
}

#[test]
fn nested_lists_and_state_after_the_list_match() {
    let mut outcomes = Vec::new();
    for merge in [false, true] {
        let mut c = context(&State::default());
        c.lists.keep_batches_apart = !merge;
        let g = Geometry {
            extra_attributes: true,
            color_from: Some(4),
            ..GRID
        };
        compile(&mut c, &g, ListMode::Compile);
        c.set_color(GREEN);
        c.new_list(2, ListMode::Compile).unwrap();
        c.call_list(1).unwrap();
        c.submit(|c| {
            c.mult_matrix(glam::Mat4::from_scale(Vec3::splat(0.5)));
            Ok(())
        })
        .unwrap();
        c.call_list(1).unwrap();
        c.end_list().unwrap();
        c.call_list(2).unwrap();
        assert_eq!(c.current.color, RED, "the list's colour stays current");
        outcomes.push(outcome(&mut c));
    }
    assert!(outcomes[0] == outcomes[1]);
}

#[test]
fn long_runs_are_split_at_the_chunk_size() {
    // 2 * 120 vertices per strip: 40 strips exceed one chunk of distinct vertices.
    let g = Geometry {
        rows: 40,
        cols: 120,
        ..GRID
    };
    let per_run = BATCH_CHUNK / (2 * g.cols);
    let runs = g.rows.div_ceil(per_run);
    assert!(runs >= 2);
    check(g, State::default(), runs);
}
