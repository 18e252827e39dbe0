//! Tracing the interior regions of the boundary (plus diagonals) as cycles of half-edges.
//!
//! Every edge is two half-edges, one per direction. Walking a half-edge with its region on the
//! left, the next half-edge of the same region leaves the end vertex immediately clockwise
//! from the way back. Boundary half-edges with the interior on their left, and both halves of
//! every diagonal, trace the interior regions: exterior boundaries counter-clockwise, holes
//! clockwise.

use super::geometry::{angle_cmp, P2};
use super::sweep::BoundaryEdge;

/// One corner of a traced region: the vertex, and whether the edge to the next corner is an
/// added diagonal rather than part of the polygon boundary.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Corner {
    pub vertex: usize,
    pub diagonal: bool,
}

struct HalfEdge {
    from: usize,
    to: usize,
    interior: bool,
    diagonal: bool,
}

/// The interior regions of `boundary` cut by `diagonals`, each as its cycle of corners with
/// the region on the left. Cycles of fewer than three corners enclose nothing and are left
/// out.
pub fn interior_cycles(
    pos: &[P2],
    boundary: &[BoundaryEdge],
    diagonals: &[(usize, usize)],
) -> Vec<Vec<Corner>> {
    let mut half: Vec<HalfEdge> = Vec::with_capacity(2 * (boundary.len() + diagonals.len()));
    for e in boundary {
        let (a, b) = if e.up { (e.lo, e.hi) } else { (e.hi, e.lo) };
        half.push(HalfEdge {
            from: a,
            to: b,
            interior: true,
            diagonal: false,
        });
        half.push(HalfEdge {
            from: b,
            to: a,
            interior: false,
            diagonal: false,
        });
    }
    for &(a, b) in diagonals {
        for (from, to) in [(a, b), (b, a)] {
            half.push(HalfEdge {
                from,
                to,
                interior: true,
                diagonal: true,
            });
        }
    }
    // Outgoing half-edges of each vertex, counter-clockwise.
    let mut out: Vec<Vec<usize>> = vec![Vec::new(); pos.len()];
    for (h, e) in half.iter().enumerate() {
        out[e.from].push(h);
    }
    let dir = |h: usize| {
        let (a, b) = (pos[half[h].from], pos[half[h].to]);
        [b[0] - a[0], b[1] - a[1]]
    };
    let mut slot = vec![0usize; half.len()];
    for list in &mut out {
        list.sort_by(|&x, &y| angle_cmp(dir(x), dir(y)));
        for (i, &h) in list.iter().enumerate() {
            slot[h] = i;
        }
    }
    let next = |h: usize| {
        let back = h ^ 1;
        let list = &out[half[back].from];
        list[(slot[back] + list.len() - 1) % list.len()]
    };

    let mut seen = vec![false; half.len()];
    let mut cycles = Vec::new();
    for start in 0..half.len() {
        if seen[start] || !half[start].interior {
            continue;
        }
        let mut cycle = Vec::new();
        let mut h = start;
        // `next` is a permutation of the half-edges, so the walk returns to `start`; the
        // bound only guards against inconsistent input.
        for _ in 0..half.len() {
            seen[h] = true;
            cycle.push(Corner {
                vertex: half[h].from,
                diagonal: half[h].diagonal,
            });
            h = next(h);
            if h == start {
                break;
            }
        }
        if cycle.len() >= 3 {
            cycles.push(cycle);
        }
    }
    cycles
}
