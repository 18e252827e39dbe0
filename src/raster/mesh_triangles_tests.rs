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
