//! The two plane sweeps of the tessellator, bottom to top in the sweep order of
//! [`super::geometry::below`].
//!
//! The sweep keeps the edges crossing the sweep line ordered west to east. At each vertex
//! the edges ending there leave the line and the edges starting there enter it, in angular
//! order. Between two neighbouring edges lies a gap, a part of one region.
//!
//! - [`windings`]: the gap west of every edge has the winding number of the gap east of the
//!   edge before it (0 west of all edges), and crossing an edge of weight w eastwards changes
//!   the winding number by -w. This gives the winding number on both sides of every edge.
//! - [`regularize`]: makes every interior region monotone in the sweep direction by adding
//!   diagonals, the monotone decomposition of de Berg et al., "Computational Geometry",
//!   section 3.2, stated for gaps: each gap remembers its helper, the last vertex seen in
//!   it. A vertex with no edge going down into an interior gap is joined down to the gap's
//!   helper; a vertex where an interior gap closes above its edges (a merge vertex) is joined
//!   up to the next vertex seen in that gap.

use super::arrangement::WeightedEdge;
use super::geometry::{angle_cmp, orient, sweep_cmp, P2};

/// A boundary edge from `lo` to `hi` (`lo` below `hi`): the interior is on the left of the
/// edge when it runs up (`up`), else on the left when it runs down.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct BoundaryEdge {
    pub lo: usize,
    pub hi: usize,
    pub up: bool,
}

/// Vertex ids in sweep order.
fn order(pos: &[P2]) -> Vec<usize> {
    let mut o: Vec<usize> = (0..pos.len()).collect();
    o.sort_by(|&a, &b| sweep_cmp(pos[a], pos[b]));
    o
}

/// For each vertex, the edges (given as (lo, hi) by `ends`) that start there going up,
/// sorted west to east.
fn upward_edges(pos: &[P2], ends: &[(usize, usize)]) -> Vec<Vec<usize>> {
    let mut up: Vec<Vec<usize>> = vec![Vec::new(); pos.len()];
    for (e, &(lo, _)) in ends.iter().enumerate() {
        up[lo].push(e);
    }
    let dir = |e: usize| {
        let (lo, hi) = ends[e];
        [pos[hi][0] - pos[lo][0], pos[hi][1] - pos[lo][1]]
    };
    for list in &mut up {
        // West first: the reverse of counter-clockwise order within the upper half.
        list.sort_by(|&a, &b| angle_cmp(dir(b), dir(a)));
    }
    up
}

/// Where vertex `v` enters the sweep line: the index of the first edge it is west of.
fn locate(pos: &[P2], ends: &[(usize, usize)], status: &[usize], v: usize) -> usize {
    status
        .iter()
        .position(|&e| {
            let (lo, hi) = ends[e];
            orient(pos[lo], pos[hi], pos[v]) > 0
        })
        .unwrap_or(status.len())
}

/// Removes the edges ending at `v` from `status`; returns the index they occupied (or where
/// `v` lies when none ends there) and whether any did.
fn leave(
    pos: &[P2],
    ends: &[(usize, usize)],
    status: &mut Vec<usize>,
    v: usize,
) -> (usize, Vec<usize>) {
    let mut first = None;
    let mut ending = Vec::new();
    for (i, &e) in status.iter().enumerate() {
        if ends[e].1 == v {
            first.get_or_insert(i);
            ending.push(e);
        }
    }
    match first {
        Some(i) => {
            status.retain(|&e| ends[e].1 != v);
            (i.min(status.len()), ending)
        }
        None => (locate(pos, ends, status, v), ending),
    }
}

/// The winding numbers on the left of each edge running up (`[0]`) and running down
/// (`[1]`), i.e. west and east of it.
pub fn windings(pos: &[P2], edges: &[WeightedEdge]) -> Vec<[i32; 2]> {
    let ends: Vec<(usize, usize)> = edges.iter().map(|e| (e.lo, e.hi)).collect();
    let up = upward_edges(pos, &ends);
    let mut result = vec![[0, 0]; edges.len()];
    let mut status: Vec<usize> = Vec::new();
    for v in order(pos) {
        let (at, _) = leave(pos, &ends, &mut status, v);
        let mut w = if at == 0 {
            0
        } else {
            result[status[at - 1]][1]
        };
        for (k, &e) in up[v].iter().enumerate() {
            result[e][0] = w;
            w -= edges[e].w;
            result[e][1] = w;
            status.insert(at + k, e);
        }
    }
    result
}

/// A status entry's helper: the last vertex seen in the gap east of the edge, and whether it
/// still waits for a diagonal going up (a merge vertex).
#[derive(Clone, Copy)]
struct Helper {
    vertex: usize,
    merge: bool,
}

/// Diagonals (lower vertex, upper vertex) that make every interior region of the boundary
/// `edges` monotone.
pub fn regularize(pos: &[P2], edges: &[BoundaryEdge]) -> Vec<(usize, usize)> {
    let ends: Vec<(usize, usize)> = edges.iter().map(|e| (e.lo, e.hi)).collect();
    let up = upward_edges(pos, &ends);
    // The gap east of an edge is interior when the edge runs down with the interior on its
    // left.
    let inside_east = |e: usize| !edges[e].up;
    let mut helper: Vec<Helper> = edges
        .iter()
        .map(|e| Helper {
            vertex: e.lo,
            merge: false,
        })
        .collect();
    let mut status: Vec<usize> = Vec::new();
    let mut diagonals = Vec::new();
    let mut on_boundary = vec![false; pos.len()];
    for e in edges {
        on_boundary[e.lo] = true;
        on_boundary[e.hi] = true;
    }
    for v in order(pos) {
        if !on_boundary[v] {
            continue;
        }
        let (at, ending) = leave(pos, &ends, &mut status, v);
        let west = at.checked_sub(1).map(|i| status[i]);
        if ending.is_empty() {
            // No edge comes up into v: inside an interior gap, v needs a diagonal down.
            if let Some(l) = west.filter(|&l| inside_east(l)) {
                diagonals.push((helper[l].vertex, v));
            }
        } else {
            if let Some(l) = west.filter(|&l| inside_east(l) && helper[l].merge) {
                diagonals.push((helper[l].vertex, v));
            }
            for &e in &ending {
                if inside_east(e) && helper[e].merge {
                    diagonals.push((helper[e].vertex, v));
                }
            }
        }
        let starting = &up[v];
        if let Some(l) = west {
            helper[l] = Helper {
                vertex: v,
                merge: starting.is_empty() && !ending.is_empty() && inside_east(l),
            };
        }
        for (k, &e) in starting.iter().enumerate() {
            helper[e] = Helper {
                vertex: v,
                merge: false,
            };
            status.insert(at + k, e);
        }
    }
    diagonals.retain(|&(a, b)| a != b);
    diagonals
}
