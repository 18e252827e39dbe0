//! Recording a batch's triangles into a queued mesh (`raster/bin.rs`): the
//! triangles of each primitive type in the order of section 2.6.1 (closed
//! forms where there is one, checked against `assemble::triangles`), all of
//! them, or only those the face rule keeps when culling was decided before
//! lighting (`super::cull`), renumbered onto the drawn vertices.

use super::assemble::{triangles, QuadSplit};
use super::types::Primitive;
use crate::raster::bin::MeshTriangles;

/// Records the triangles of `count` vertices of `prim` (through `indices`, for
/// an indexed batch) into a mesh: a small loop of its own, out of line.
#[inline(never)]
pub(super) fn record_triangles(
    tris: &mut MeshTriangles<'_>,
    prim: Primitive,
    count: usize,
    split: QuadSplit,
    indices: Option<&[u32]>,
) {
    match indices {
        None => record_mesh(tris, prim, count, split, count, |k| k),
        Some(ix) if ix.len() >= count => {
            // A bound on the indices in one pass (their bitwise or is at least
            // the largest), so the ids need no saturation.
            let ix = &ix[..count];
            let bound = ix.iter().fold(0, |a, &i| a | i) as usize + 1;
            match prim {
                Primitive::Triangles => tris.extend(
                    bound,
                    ix.chunks_exact(3).map(|c| {
                        let v = [c[0], c[1], c[2]].map(|i| i as usize);
                        (v, v[2])
                    }),
                ),
                _ => record_mesh(tris, prim, count, split, bound, move |k| ix[k] as usize),
            }
        }
        Some(ix) => triangles(prim, count, split, |t, p| {
            tris.push(t.map(|k| ix[k] as usize), ix[p] as usize)
        }),
    }
}

/// Records only the triangles `kept` marks (the face rule culls the others:
/// `drawn_vertices` in [`super::pipeline`]), for the primitives
/// [`super::cull::mark`] decides, each vertex `i` as `remap[i]` (its place
/// among the `drawn` vertices the mesh holds).
#[inline(never)]
#[allow(clippy::too_many_arguments)]
pub(super) fn record_kept(
    tris: &mut MeshTriangles<'_>,
    prim: Primitive,
    count: usize,
    indices: Option<&[u32]>,
    kept: &[u8],
    list: &mut Vec<u32>,
    remap: &[u32],
    drawn: usize,
) {
    let n = count.saturating_sub(2);
    // The kept triangles' numbers first: the records then go in through an
    // iterator of known length (one reservation, no check per triangle).
    let m = if prim == Primitive::Triangles {
        count / 3
    } else {
        n
    };
    list.clear();
    list.extend(Kept::new(kept, m).map(|k| k as u32));
    let ks = |_: usize| list.iter().map(|&k| k as usize);
    // Every vertex is below `remap.len()` (`drawn_vertices` checked the
    // indices; the closed forms stay below the count).
    let to = |(v, p): ([usize; 3], usize)| {
        let r = |i: usize| remap[i] as usize;
        ([r(v[0]), r(v[1]), r(v[2])], r(p))
    };
    match (prim, indices) {
        (Primitive::Triangles, None) => {
            tris.extend(drawn, ks(count / 3).map(list_triangle).map(to))
        }
        (Primitive::Triangles, Some(ix)) => {
            let ix = &ix[..count / 3 * 3];
            tris.extend(
                drawn,
                list.iter().map(|&k| {
                    // (Element by element: `array::map` may stay a call.)
                    let c = &ix[3 * k as usize..3 * k as usize + 3];
                    let r = |i: u32| remap[i as usize] as usize;
                    let v = [r(c[0]), r(c[1]), r(c[2])];
                    (v, v[2])
                }),
            )
        }
        (Primitive::TriangleStrip, None) => tris.extend(drawn, ks(n).map(strip_triangle).map(to)),
        (Primitive::TriangleFan, None) => tris.extend(drawn, ks(n).map(fan_triangle).map(to)),
        (Primitive::Polygon, None) => tris.extend(drawn, ks(n).map(polygon_triangle).map(to)),
        // Not decided before lighting: `drawn_vertices` leaves no marks.
        _ => {}
    }
}

/// The set bits of the first `count` bits of `kept`, in order.
struct Kept<'a> {
    kept: &'a [u8],
    count: usize,
    /// The byte being read, and its bits not yet taken.
    byte: usize,
    bits: u8,
}

impl<'a> Kept<'a> {
    fn new(kept: &'a [u8], count: usize) -> Self {
        Kept {
            kept,
            count,
            byte: 0,
            bits: kept.first().copied().unwrap_or(0),
        }
    }
}

impl Iterator for Kept<'_> {
    type Item = usize;
    #[inline]
    fn next(&mut self) -> Option<usize> {
        while self.bits == 0 {
            self.byte += 1;
            if self.byte * 8 >= self.count {
                return None;
            }
            self.bits = self.kept.get(self.byte).copied().unwrap_or(0);
        }
        let k = self.byte * 8 + self.bits.trailing_zeros() as usize;
        self.bits &= self.bits - 1;
        (k < self.count).then_some(k)
    }
}

/// [`record_triangles`] with the vertex at position `k` of the primitive being
/// mesh vertex `id(k)`, every one below `bound`: the primitives whose triangles
/// have a closed form (section 2.6.1, in [`triangles`]' order) are recorded in
/// one reserved pass, the rest through [`triangles`].
#[inline(always)]
fn record_mesh(
    tris: &mut MeshTriangles<'_>,
    prim: Primitive,
    count: usize,
    split: QuadSplit,
    bound: usize,
    id: impl Fn(usize) -> usize + Copy,
) {
    let n = count.saturating_sub(2);
    let by_id = move |(v, p): ([usize; 3], usize)| (v.map(id), id(p));
    match prim {
        Primitive::Triangles => {
            tris.extend(bound, (0..count / 3).map(move |k| by_id(list_triangle(k))))
        }
        Primitive::TriangleStrip => {
            tris.extend(bound, (0..n).map(move |k| by_id(strip_triangle(k))))
        }
        Primitive::TriangleFan => tris.extend(bound, (0..n).map(move |k| by_id(fan_triangle(k)))),
        Primitive::Polygon => tris.extend(bound, (0..n).map(move |k| by_id(polygon_triangle(k)))),
        _ => triangles(prim, count, split, |t, p| {
            let (v, p) = by_id((t, p));
            tris.push(v, p)
        }),
    }
}

/// Triangle `k` of independent triangles (vertices, provoking vertex).
#[inline(always)]
fn list_triangle(k: usize) -> ([usize; 3], usize) {
    let i = 3 * k;
    ([i, i + 1, i + 2], i + 2)
}

/// Triangle `k` of a strip: odd ones swap their first two vertices.
#[inline(always)]
fn strip_triangle(k: usize) -> ([usize; 3], usize) {
    let odd = k & 1;
    ([k + odd, k + 1 - odd, k + 2], k + 2)
}

/// Triangle `k` of a fan.
#[inline(always)]
fn fan_triangle(k: usize) -> ([usize; 3], usize) {
    ([0, k + 1, k + 2], k + 2)
}

/// Triangle `k` of a polygon (provoking vertex 0).
#[inline(always)]
fn polygon_triangle(k: usize) -> ([usize; 3], usize) {
    ([k + 1, k + 2, 0], 0)
}

#[cfg(test)]
#[path = "record_tests.rs"]
mod record_tests;
