//! The planar arrangement of the contours (GLU 1.3 section 5.1: contours may intersect
//! themselves and each other; the combine callback creates the intersection vertices).
//!
//! Positions are snapped to an integer grid of 2^[`GRID_BITS`] steps across the bounding box,
//! so vertices closer than a step merge (the first one's data is kept: merging is optional,
//! section 5.3, GLU_TESS_TOLERANCE) and every test below is exact. The contour edges are then
//! snap rounded (Hobby, "Practical segment intersection with finite precision output", 1999):
//! every vertex and every edge crossing, rounded to the grid, makes its grid cell "hot", and
//! each edge is replaced by the path through the centres of the hot cells it passes through.
//! The paths stay within half a cell of the edges and meet only at cell centres, so the
//! result is a consistent planar subdivision. A crossing's vertex is interpolated from the
//! four endpoints of the two crossing contour edges; a final exact pass splits any edge that
//! still touches or crosses another.
//!
//! The result is a set of undirected edges with a signed weight: how many contour edges run
//! along them upwards (in the sweep order) minus how many run downwards. Edges of weight
//! zero separate nothing and are dropped.

use super::geometry::{below, dot, orient, GRID_BITS, P2};
use super::{InputVertex, NewVertex, VRef};
use std::collections::HashMap;

/// Rounds of the final exact splitting pass before the arrangement is taken as it is (after
/// snap rounding it finds nothing, or what one round resolves).
const MAX_ROUNDS: usize = 8;

/// An arrangement edge from `lo` to `hi` (`lo` below `hi` in the sweep order); `w` is the
/// winding number to its left when running up minus the one to its right.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct WeightedEdge {
    pub lo: usize,
    pub hi: usize,
    pub w: i32,
}

/// The arrangement: vertex grid positions and output vertices, edges, and the new vertices
/// the crossings need (indexed by `VRef::New`).
#[derive(Clone, Debug, Default)]
pub struct Graph {
    pub pos: Vec<P2>,
    pub vref: Vec<VRef>,
    pub edges: Vec<WeightedEdge>,
    pub new_vertices: Vec<NewVertex>,
}

/// A vertex while the arrangement is being built.
struct Vertex {
    pos: P2,
    /// Position in the projection plane before snapping.
    exact: [f64; 2],
    /// The input vertex, or the index of the crossing in `Builder::crossings`.
    source: Source,
}

#[derive(Clone, Copy)]
enum Source {
    Input { id: usize, coords: [f64; 3] },
    Crossing(usize),
}

/// A contour edge, between two input vertices.
#[derive(Clone, Copy)]
struct ContourEdge {
    a: usize,
    b: usize,
}

/// A piece of a contour edge, directed as the contour runs.
#[derive(Clone, Copy)]
struct Piece {
    a: usize,
    b: usize,
    edge: usize,
}

struct Builder {
    verts: Vec<Vertex>,
    by_pos: HashMap<P2, usize>,
    crossings: Vec<NewVertex>,
    contour_edges: Vec<ContourEdge>,
}

impl Builder {
    fn crossing(&mut self, p: P2, exact: [f64; 2], i: ContourEdge, j: ContourEdge) -> usize {
        if let Some(&v) = self.by_pos.get(&p) {
            return v;
        }
        // Weights: half for each edge, split between its ends by where the crossing lies.
        let along = |e: ContourEdge| {
            let (a, b) = (self.verts[e.a].exact, self.verts[e.b].exact);
            let d = [b[0] - a[0], b[1] - a[1]];
            let t =
                ((exact[0] - a[0]) * d[0] + (exact[1] - a[1]) * d[1]) / (d[0] * d[0] + d[1] * d[1]);
            if t.is_finite() {
                t.clamp(0.0, 1.0)
            } else {
                0.5
            }
        };
        let (ti, tj) = (along(i), along(j));
        let weights = [0.5 * (1.0 - ti), 0.5 * ti, 0.5 * (1.0 - tj), 0.5 * tj];
        let ends = [i.a, i.b, j.a, j.b];
        let mut coords = [0.0; 3];
        let mut sources = [0; 4];
        for (k, &e) in ends.iter().enumerate() {
            if let Source::Input { id, coords: c } = self.verts[e].source {
                sources[k] = id;
                for m in 0..3 {
                    coords[m] += weights[k] * c[m];
                }
            }
        }
        self.crossings.push(NewVertex {
            coords,
            sources,
            weights: weights.map(|w| w as f32),
        });
        self.verts.push(Vertex {
            pos: p,
            exact,
            source: Source::Crossing(self.crossings.len() - 1),
        });
        self.by_pos.insert(p, self.verts.len() - 1);
        self.verts.len() - 1
    }
}

/// Whether `p` lies strictly inside segment a–b. Exact.
fn on_interior(p: P2, a: P2, b: P2) -> bool {
    orient(a, b, p) == 0 && dot(a, b, p) > 0 && dot(b, a, p) > 0
}

/// Builds the arrangement of `contours`, projected with the coordinate indices `axes`.
pub fn build(contours: &[Vec<InputVertex>], axes: (usize, usize)) -> Graph {
    let all: Vec<&InputVertex> = contours.iter().flatten().collect();
    let mut min = [f64::INFINITY; 2];
    let mut max = [f64::NEG_INFINITY; 2];
    for v in &all {
        let p = [v.coords[axes.0], v.coords[axes.1]];
        for k in 0..2 {
            min[k] = min[k].min(p[k]);
            max[k] = max[k].max(p[k]);
        }
    }
    let extent = (max[0] - min[0]).max(max[1] - min[1]);
    let step = extent / 2f64.powi(GRID_BITS);
    if !(step > 0.0 && step.is_finite()) {
        return Graph::default(); // no input, or all of it at one point
    }
    let snap = |p: [f64; 2]| -> P2 {
        [
            ((p[0] - min[0]) / step).round() as i64,
            ((p[1] - min[1]) / step).round() as i64,
        ]
    };

    let mut b = Builder {
        verts: Vec::new(),
        by_pos: HashMap::new(),
        crossings: Vec::new(),
        contour_edges: Vec::new(),
    };
    let mut pieces: Vec<Piece> = Vec::new();
    for contour in contours {
        let mut ids: Vec<usize> = Vec::with_capacity(contour.len());
        for v in contour {
            let exact = [v.coords[axes.0], v.coords[axes.1]];
            let p = snap(exact);
            let id = *b.by_pos.entry(p).or_insert_with(|| {
                b.verts.push(Vertex {
                    pos: p,
                    exact,
                    source: Source::Input {
                        id: v.id,
                        coords: v.coords,
                    },
                });
                b.verts.len() - 1
            });
            if ids.last() != Some(&id) {
                ids.push(id);
            }
        }
        while ids.len() > 1 && ids.first() == ids.last() {
            ids.pop();
        }
        if ids.len() < 2 {
            continue;
        }
        for i in 0..ids.len() {
            let (a, c) = (ids[i], ids[(i + 1) % ids.len()]);
            pieces.push(Piece {
                a,
                b: c,
                edge: b.contour_edges.len(),
            });
            b.contour_edges.push(ContourEdge { a, b: c });
        }
    }

    pieces = snap_round(&mut b, &pieces);
    for _ in 0..MAX_ROUNDS {
        let splits = find_splits(&mut b, &pieces);
        if splits.iter().all(Vec::is_empty) {
            break;
        }
        pieces = split_pieces(&b, &pieces, splits);
    }

    // Weighted edges.
    let mut weights: HashMap<(usize, usize), i32> = HashMap::new();
    for p in &pieces {
        let (pa, pb) = (b.verts[p.a].pos, b.verts[p.b].pos);
        if below(pa, pb) {
            *weights.entry((p.a, p.b)).or_insert(0) += 1;
        } else {
            *weights.entry((p.b, p.a)).or_insert(0) -= 1;
        }
    }
    let mut kept: Vec<((usize, usize), i32)> = weights.into_iter().filter(|e| e.1 != 0).collect();
    kept.sort_unstable();

    // Compact the vertex numbering to the vertices still in use.
    let mut graph = Graph::default();
    let mut index: HashMap<usize, usize> = HashMap::new();
    let mut number = |v: usize, graph: &mut Graph| -> usize {
        *index.entry(v).or_insert_with(|| {
            let vref = match b.verts[v].source {
                Source::Input { id, .. } => VRef::Input(id),
                Source::Crossing(k) => {
                    graph.new_vertices.push(b.crossings[k]);
                    VRef::New(graph.new_vertices.len() - 1)
                }
            };
            graph.pos.push(b.verts[v].pos);
            graph.vref.push(vref);
            graph.pos.len() - 1
        })
    };
    for ((lo, hi), w) in kept {
        let lo = number(lo, &mut graph);
        let hi = number(hi, &mut graph);
        graph.edges.push(WeightedEdge { lo, hi, w });
    }
    graph
}

/// The pairs of pieces whose bounding boxes overlap, found in order of their smallest s.
fn candidate_pairs(b: &Builder, pieces: &[Piece]) -> Vec<(usize, usize)> {
    let bbox = |p: &Piece| {
        let (x, y) = (b.verts[p.a].pos, b.verts[p.b].pos);
        [
            x[0].min(y[0]),
            x[0].max(y[0]),
            x[1].min(y[1]),
            x[1].max(y[1]),
        ]
    };
    let boxes: Vec<[i64; 4]> = pieces.iter().map(bbox).collect();
    let mut order: Vec<usize> = (0..pieces.len()).collect();
    order.sort_by_key(|&i| boxes[i][0]);
    let mut pairs = Vec::new();
    for (k, &i) in order.iter().enumerate() {
        for &j in &order[k + 1..] {
            if boxes[j][0] > boxes[i][1] {
                break;
            }
            if boxes[j][2] <= boxes[i][3] && boxes[i][2] <= boxes[j][3] {
                pairs.push((i, j));
            }
        }
    }
    pairs
}

/// Whether segment a–b meets the closed grid cell centred on `q` (side 1). Exact: in doubled
/// coordinates the cell's corners are integers; the segment meets the cell when their
/// bounding boxes overlap and the cell's corners are not all strictly on one side of the
/// segment's line.
fn meets_cell(a: P2, b: P2, q: P2) -> bool {
    let (lo, hi) = ([2 * q[0] - 1, 2 * q[1] - 1], [2 * q[0] + 1, 2 * q[1] + 1]);
    let (a2, b2) = ([2 * a[0], 2 * a[1]], [2 * b[0], 2 * b[1]]);
    if a2[0].max(b2[0]) < lo[0] || a2[0].min(b2[0]) > hi[0] {
        return false;
    }
    if a2[1].max(b2[1]) < lo[1] || a2[1].min(b2[1]) > hi[1] {
        return false;
    }
    let sides = [
        [lo[0], lo[1]],
        [hi[0], lo[1]],
        [hi[0], hi[1]],
        [lo[0], hi[1]],
    ]
    .map(|c| orient(a2, b2, c).signum());
    !(sides.iter().all(|&s| s > 0) || sides.iter().all(|&s| s < 0))
}

/// Snap rounding: makes every proper crossing's grid cell hot (creating its vertex), then
/// routes every piece through the centres of the hot cells it meets, in order along it.
fn snap_round(b: &mut Builder, pieces: &[Piece]) -> Vec<Piece> {
    for (i, j) in candidate_pairs(b, pieces) {
        let (pi, pj) = (pieces[i], pieces[j]);
        if [pi.a, pi.b].iter().any(|v| *v == pj.a || *v == pj.b) {
            continue;
        }
        crossing_of(b, pi, pj);
    }
    // Hot cells by s, to find those near each piece.
    let mut hot: Vec<(P2, usize)> = b
        .verts
        .iter()
        .enumerate()
        .map(|(v, x)| (x.pos, v))
        .collect();
    hot.sort_unstable();
    let mut out = Vec::with_capacity(pieces.len());
    for p in pieces {
        let (pa, pb) = (b.verts[p.a].pos, b.verts[p.b].pos);
        let (x0, x1) = (pa[0].min(pb[0]) - 1, pa[0].max(pb[0]) + 1);
        let (y0, y1) = (pa[1].min(pb[1]) - 1, pa[1].max(pb[1]) + 1);
        let start = hot.partition_point(|h| h.0[0] < x0);
        let mut through: Vec<usize> = hot[start..]
            .iter()
            .take_while(|h| h.0[0] <= x1)
            .filter(|h| h.1 != p.a && h.1 != p.b && (y0..=y1).contains(&h.0[1]))
            .filter(|h| meets_cell(pa, pb, h.0))
            .map(|h| h.1)
            .collect();
        through.sort_by_key(|&v| dot(pa, pb, b.verts[v].pos));
        let mut from = p.a;
        for v in through.into_iter().chain(std::iter::once(p.b)) {
            if v != from {
                out.push(Piece {
                    a: from,
                    b: v,
                    edge: p.edge,
                });
                from = v;
            }
        }
    }
    out
}

/// If pieces `pi` and `pj` cross properly, the vertex at the grid point nearest the crossing
/// (an existing vertex there, or a new crossing vertex).
fn crossing_of(b: &mut Builder, pi: Piece, pj: Piece) -> Option<usize> {
    let pos = |v: usize| b.verts[v].pos;
    let (a, c, d, e) = (pi.a, pi.b, pj.a, pj.b);
    let o1 = orient(pos(a), pos(c), pos(d));
    let o2 = orient(pos(a), pos(c), pos(e));
    let o3 = orient(pos(d), pos(e), pos(a));
    let o4 = orient(pos(d), pos(e), pos(c));
    if !(o1.signum() * o2.signum() < 0 && o3.signum() * o4.signum() < 0) {
        return None;
    }
    // The grid point nearest a + (c - a) * o3 / (o3 - o4), exactly: coordinates are at most
    // 2^40 and orientations below 2^82, so the numerators stay below 2^124.
    let (pa, pc) = (pos(a), pos(c));
    let den = o3 - o4;
    let (num, den) = if den < 0 { (-o3, -den) } else { (o3, den) };
    let nearest = |k: usize| -> i64 {
        let n = i128::from(pa[k]) * den + i128::from(pc[k] - pa[k]) * num;
        (2 * n + den).div_euclid(2 * den) as i64
    };
    let p = [nearest(0), nearest(1)];
    let alpha = o3 as f64 / (o3 - o4) as f64;
    // Where the crossing lies in the projection plane, for the combine weights.
    let (ea, ec) = (b.verts[a].exact, b.verts[c].exact);
    let exact = [
        ea[0] + alpha * (ec[0] - ea[0]),
        ea[1] + alpha * (ec[1] - ea[1]),
    ];
    let (ci, cj) = (b.contour_edges[pi.edge], b.contour_edges[pj.edge]);
    Some(b.crossing(p, exact, ci, cj))
}

/// For every piece, the vertices where it must be split: vertices lying on it and crossings
/// with other pieces (created as needed). Pairs are examined in order of their smallest s,
/// skipping pairs whose bounding boxes are apart.
fn find_splits(b: &mut Builder, pieces: &[Piece]) -> Vec<Vec<usize>> {
    let mut splits: Vec<Vec<usize>> = vec![Vec::new(); pieces.len()];
    for (i, j) in candidate_pairs(b, pieces) {
        split_pair(b, pieces, i, j, &mut splits);
    }
    splits
}

fn split_pair(b: &mut Builder, pieces: &[Piece], i: usize, j: usize, splits: &mut [Vec<usize>]) {
    let (pi, pj) = (pieces[i], pieces[j]);
    let (a, c, d, e) = (pi.a, pi.b, pj.a, pj.b);
    if (a == d && c == e) || (a == e && c == d) {
        return;
    }
    let pos = |v: usize| b.verts[v].pos;
    let mut touch = false;
    for x in [d, e] {
        if x != a && x != c && on_interior(pos(x), pos(a), pos(c)) {
            splits[i].push(x);
            touch = true;
        }
    }
    for x in [a, c] {
        if x != d && x != e && on_interior(pos(x), pos(d), pos(e)) {
            splits[j].push(x);
            touch = true;
        }
    }
    if touch || a == d || a == e || c == d || c == e {
        return;
    }
    if let Some(v) = crossing_of(b, pi, pj) {
        if v != a && v != c {
            splits[i].push(v);
        }
        if v != d && v != e {
            splits[j].push(v);
        }
    }
}

/// Replaces each piece by its parts between consecutive split vertices.
fn split_pieces(b: &Builder, pieces: &[Piece], splits: Vec<Vec<usize>>) -> Vec<Piece> {
    let mut out = Vec::with_capacity(pieces.len() + splits.iter().map(Vec::len).sum::<usize>());
    for (p, mut s) in pieces.iter().zip(splits) {
        if s.is_empty() {
            out.push(*p);
            continue;
        }
        let (pa, pb) = (b.verts[p.a].pos, b.verts[p.b].pos);
        s.sort_by_key(|&v| dot(pa, pb, b.verts[v].pos));
        s.dedup();
        let mut from = p.a;
        for v in s.into_iter().chain(std::iter::once(p.b)) {
            if v != from {
                out.push(Piece {
                    a: from,
                    b: v,
                    edge: p.edge,
                });
                from = v;
            }
        }
    }
    out
}
