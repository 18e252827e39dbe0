//! `MeshTriangles::extend` records what `push` does, ids near the top of the
//! id range (where they saturate) included.

use super::*;

#[test]
fn mesh_triangles_extend_is_push() {
    let tri = |k: usize| ([k + (k & 1), k + 1 - (k & 1), k + 2], k + 2);
    for front in [0, 7, VertexId::MAX - 40, VertexId::MAX - 5, VertexId::MAX] {
        for count in [0, 1, 2, 9, 30] {
            let (mut pushed, mut extended) = (Vec::new(), Vec::new());
            let mut p = MeshTriangles {
                tris: &mut pushed,
                front,
                mesh: 3,
            };
            for k in 0..count {
                let (v, pv) = tri(k);
                p.push(v, pv);
            }
            let mut e = MeshTriangles {
                tris: &mut extended,
                front,
                mesh: 3,
            };
            e.extend(count + 2, (0..count).map(tri));
            let key = |t: &Tri| (t.v, t.flat, t.lit, t.mesh);
            let (p, e): (Vec<_>, Vec<_>) = (
                pushed.iter().map(key).collect(),
                extended.iter().map(key).collect(),
            );
            assert_eq!(p, e, "front {front} count {count}");
            assert_eq!(p.len(), count);
            // Independent expectation: vertex ids are front + index, saturated.
            for (k, t) in p.iter().enumerate() {
                let (v, pv) = tri(k);
                let want = |i: usize| (u64::from(front) + i as u64).min(u64::from(u32::MAX)) as u32;
                assert_eq!((t.0, t.1, t.2, t.3), (v.map(want), want(pv), u32::MAX, 3));
            }
        }
    }
}

/// Triangles culled before recording count towards `seen` until the bin is
/// emptied; the plan's drawn mean counts the triangles a mesh rule culls as
/// nothing, the plain mean counts them all.
#[test]
fn culled_triangles_count_as_seen_and_not_as_drawn() {
    use crate::core::types::{Face, FrontFace};
    let (ops, clip) = square_bin_state(64);
    let mut bin = TriangleBin::new(ops, clip, None);
    let v = white_vertex;
    let verts = [v(0.0, 0.0), v(16.0, 0.0), v(0.0, 16.0)];
    let facing = Facing {
        front_face: FrontFace::Ccw,
        cull: Some(Face::Back),
        two_side: false,
        flat: false,
    };
    let m = bin.mesh(3, facing, |i, _| verts[i]);
    bin.mesh_triangle(m, [0, 1, 2], 2); // counter-clockwise: drawn
    bin.mesh_triangle(m, [0, 2, 1], 1); // clockwise: culled when drawn
    bin.note_culled(5);
    assert_eq!((bin.len(), bin.seen()), (2, 7));
    let (all, drawn) = bin.mean_areas(clip);
    assert!(
        all > 0.0 && (drawn - all / 2.0).abs() < 1e-3,
        "{all} {drawn}"
    );
    bin.store.clear();
    assert_eq!(bin.seen(), 0);
}

/// A bin's place (`core::shared_vertices` keys kept vertex ids on it) moves
/// with every vertex recorded and is never the same after the bin is emptied,
/// even with as many vertices recorded again, nor in another bin.
#[test]
fn a_place_is_not_repeated_once_the_bin_is_emptied() {
    let (ops, clip) = square_bin_state(8);
    let v = white_vertex(1.0, 1.0);
    let mut bin = TriangleBin::new(ops, clip, None);
    let other = TriangleBin::new(ops, clip, None);
    let empty = bin.place();
    assert_eq!(empty.vertices(), 0);
    assert_ne!(empty, other.place());
    bin.vertex(v);
    bin.vertex(v);
    let two = bin.place();
    assert_eq!(two.vertices(), 2);
    assert_ne!(two, empty);
    assert_eq!(bin.place(), two, "the same until something is recorded");
    bin.reset(ops, clip);
    assert_ne!(bin.place(), empty);
    bin.vertex(v);
    bin.vertex(v);
    assert_eq!(bin.place().vertices(), 2);
    assert_ne!(bin.place(), two, "emptied and refilled");
    let (refilled, mut fb) = (bin.place(), Framebuffer::new(8, 8, 24));
    bin.flush(&mut fb);
    assert_ne!(bin.place(), refilled, "flushed");
}

/// The plain fragment operations and a `size` x `size` clip rectangle.
fn square_bin_state(size: i32) -> (crate::raster::fragment::FragmentOps, Rect) {
    let clip = Rect {
        x0: 0,
        y0: 0,
        x1: size,
        y1: size,
    };
    (crate::raster::fragment::FragmentOps::simple(None), clip)
}

/// A white vertex at window `x`, `y`, depth 0.5.
fn white_vertex(x: f32, y: f32) -> WinVertex {
    WinVertex {
        x,
        y,
        z: 0.5,
        inv_w: 1.0,
        color: glam::Vec4::ONE,
        spec: glam::Vec4::ZERO,
        fog: 0.0,
        tex: glam::Vec4::ZERO,
    }
}
