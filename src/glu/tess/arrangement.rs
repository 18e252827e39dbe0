//! The planar arrangement of the contours (GLU 1.3 section 5.1: contours may intersect
//! themselves and each other; the combine callback creates the intersection vertices).
//!
//! Vertices closer than a tolerance (1e-10 of the polygon's extent) are merged, the first
//! one's data being kept (merging is optional, section 5.3: GLU_TESS_TOLERANCE). Every edge is split wherever another vertex lies on it and
//! wherever another edge crosses it; a crossing is a new vertex, interpolated from the four
//! endpoints of the two crossing edges. The resulting edges are undirected with a signed
//! weight: how many contour edges run along them upwards (in the sweep order) minus how
//! many run downwards. Edges of weight zero separate nothing and are dropped.

use super::geometry::{below, orient, P2};
use super::{InputVertex, NewVertex, VRef};
use std::collections::HashMap;

/// An arrangement edge from `lo` to `hi` (`lo` below `hi` in the sweep order); `w` is the
/// winding number to its left when running up minus the one to its right.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct WeightedEdge {
    pub lo: usize,
    pub hi: usize,
    pub w: i32,
}

/// The arrangement: vertex positions and output vertices, edges, and the new vertices the
/// crossings need (indexed by `VRef::New`).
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
    coords: [f64; 3],
    /// The input vertex, or `None` for a crossing (whose data is in `crossings`).
    input: Option<usize>,
}

struct Segment {
    a: usize,
    b: usize,
    /// Vertices found on the segment's interior.
    splits: Vec<usize>,
}

/// Union-find over vertex ids; the representative of a set is its smallest id, so a merged
/// set that contains an input vertex is represented by one.
struct Merge(Vec<usize>);

impl Merge {
    fn find(&mut self, mut v: usize) -> usize {
        while self.0[v] != v {
            self.0[v] = self.0[self.0[v]];
            v = self.0[v];
        }
        v
    }
    fn union(&mut self, a: usize, b: usize) {
        let (ra, rb) = (self.find(a), self.find(b));
        let (lo, hi) = (ra.min(rb), ra.max(rb));
        self.0[hi] = lo;
    }
}

/// Input vertices by position, on a grid of cells `eps` wide, so that a vertex within `eps`
/// of an earlier one is merged into it (exactly equal positions when `eps` is 0).
struct NearbyVertices {
    eps: f64,
    cells: HashMap<[i64; 2], Vec<usize>>,
}

impl NearbyVertices {
    fn new(eps: f64) -> Self {
        NearbyVertices {
            eps,
            cells: HashMap::new(),
        }
    }
    fn cell(&self, p: P2) -> [i64; 2] {
        if self.eps > 0.0 {
            [
                (p[0] / self.eps).floor() as i64,
                (p[1] / self.eps).floor() as i64,
            ]
        } else {
            [0, 0]
        }
    }
    fn find(&self, verts: &[Vertex], p: P2) -> Option<usize> {
        let c = self.cell(p);
        for dx in -1..=1 {
            for dy in -1..=1 {
                let Some(list) = self.cells.get(&[c[0] + dx, c[1] + dy]) else {
                    continue;
                };
                if let Some(&v) = list.iter().find(|&&v| dist(verts[v].pos, p) <= self.eps) {
                    return Some(v);
                }
            }
        }
        None
    }
    fn insert(&mut self, p: P2, v: usize) {
        let c = self.cell(p);
        self.cells.entry(c).or_default().push(v);
    }
}

fn dist(a: P2, b: P2) -> f64 {
    (a[0] - b[0]).hypot(a[1] - b[1])
}

/// Builds the arrangement of `contours`, projected with the coordinate indices `axes`.
pub fn build(contours: &[Vec<InputVertex>], axes: (usize, usize)) -> Graph {
    // Projected positions relative to the bounding box corner (exact for grid input, and
    // rounding errors then scale with the polygon's size rather than its position).
    let all: Vec<&InputVertex> = contours.iter().flatten().collect();
    if all.is_empty() {
        return Graph::default();
    }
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
    // Features closer than this are taken as touching.
    let eps = extent * 1e-10;

    let mut verts: Vec<Vertex> = Vec::new();
    let mut nearby = NearbyVertices::new(eps);
    let mut segments: Vec<Segment> = Vec::new();
    for contour in contours {
        let mut ids: Vec<usize> = Vec::with_capacity(contour.len());
        for v in contour {
            let p = [v.coords[axes.0] - min[0], v.coords[axes.1] - min[1]];
            let id = nearby.find(&verts, p).unwrap_or_else(|| {
                verts.push(Vertex {
                    pos: p,
                    coords: v.coords,
                    input: Some(v.id),
                });
                nearby.insert(p, verts.len() - 1);
                verts.len() - 1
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
            segments.push(Segment {
                a: ids[i],
                b: ids[(i + 1) % ids.len()],
                splits: Vec::new(),
            });
        }
    }

    let mut crossings: Vec<NewVertex> = Vec::new();
    // Crossing vertex id -> index in `crossings`.
    let mut crossing_of: HashMap<usize, usize> = HashMap::new();
    intersect_all(
        &mut verts,
        &mut segments,
        &mut crossings,
        &mut crossing_of,
        eps,
    );

    // Merge vertices that end up (nearly) coincident along a segment.
    let mut merge = Merge((0..verts.len()).collect());
    let mut chains: Vec<Vec<usize>> = Vec::with_capacity(segments.len());
    for s in &segments {
        let (pa, pb) = (verts[s.a].pos, verts[s.b].pos);
        let d = [pb[0] - pa[0], pb[1] - pa[1]];
        let len2 = d[0] * d[0] + d[1] * d[1];
        let param = |v: usize| {
            let p = verts[v].pos;
            ((p[0] - pa[0]) * d[0] + (p[1] - pa[1]) * d[1]) / len2
        };
        let mut chain: Vec<(f64, usize)> = vec![(0.0, s.a), (1.0, s.b)];
        chain.extend(s.splits.iter().map(|&v| (param(v), v)));
        chain.sort_by(|x, y| x.0.total_cmp(&y.0));
        for w in chain.windows(2) {
            if dist(verts[w[0].1].pos, verts[w[1].1].pos) <= eps {
                merge.union(w[0].1, w[1].1);
            }
        }
        chains.push(chain.into_iter().map(|(_, v)| v).collect());
    }

    // Weighted edges between representatives.
    let mut weights: HashMap<(usize, usize), i32> = HashMap::new();
    for chain in &chains {
        let reps: Vec<usize> = chain.iter().map(|&v| merge.find(v)).collect();
        for w in reps.windows(2) {
            let (u, v) = (w[0], w[1]);
            let (pu, pv) = (verts[u].pos, verts[v].pos);
            if u == v || pu == pv {
                continue;
            }
            if below(pu, pv) {
                *weights.entry((u, v)).or_insert(0) += 1;
            } else {
                *weights.entry((v, u)).or_insert(0) -= 1;
            }
        }
    }
    let mut kept: Vec<((usize, usize), i32)> = weights.into_iter().filter(|e| e.1 != 0).collect();
    kept.sort_unstable();

    // Compact the vertex numbering to the vertices still in use.
    let mut graph = Graph::default();
    let mut index: HashMap<usize, usize> = HashMap::new();
    let mut number = |v: usize, graph: &mut Graph| -> usize {
        *index.entry(v).or_insert_with(|| {
            let vref = match verts[v].input {
                Some(id) => VRef::Input(id),
                None => {
                    graph.new_vertices.push(crossings[crossing_of[&v]]);
                    VRef::New(graph.new_vertices.len() - 1)
                }
            };
            graph.pos.push(verts[v].pos);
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

/// Whether `p` lies on the interior of segment a–b (within `eps`, and farther than `eps`
/// from both ends).
fn on_interior(p: P2, a: P2, b: P2, eps: f64) -> bool {
    let d = [b[0] - a[0], b[1] - a[1]];
    let len2 = d[0] * d[0] + d[1] * d[1];
    if len2 == 0.0 {
        return false;
    }
    let len = len2.sqrt();
    let t = ((p[0] - a[0]) * d[0] + (p[1] - a[1]) * d[1]) / len2;
    t * len > eps && (1.0 - t) * len > eps && orient(a, b, p).abs() / len <= eps
}

/// Finds every vertex lying on a segment and every crossing of two segments. Pairs are
/// examined in order of their smallest s, skipping pairs whose bounding boxes are apart.
fn intersect_all(
    verts: &mut Vec<Vertex>,
    segments: &mut [Segment],
    crossings: &mut Vec<NewVertex>,
    crossing_of: &mut HashMap<usize, usize>,
    eps: f64,
) {
    let bbox = |s: &Segment, verts: &[Vertex]| {
        let (a, b) = (verts[s.a].pos, verts[s.b].pos);
        [
            a[0].min(b[0]),
            a[0].max(b[0]),
            a[1].min(b[1]),
            a[1].max(b[1]),
        ]
    };
    let boxes: Vec<[f64; 4]> = segments.iter().map(|s| bbox(s, verts)).collect();
    let mut order: Vec<usize> = (0..segments.len()).collect();
    order.sort_by(|&x, &y| boxes[x][0].total_cmp(&boxes[y][0]));
    for (k, &i) in order.iter().enumerate() {
        for &j in &order[k + 1..] {
            if boxes[j][0] > boxes[i][1] + eps {
                break;
            }
            if boxes[j][2] > boxes[i][3] + eps || boxes[i][2] > boxes[j][3] + eps {
                continue;
            }
            intersect_pair(verts, segments, i, j, crossings, crossing_of, eps);
        }
    }
}

fn intersect_pair(
    verts: &mut Vec<Vertex>,
    segments: &mut [Segment],
    i: usize,
    j: usize,
    crossings: &mut Vec<NewVertex>,
    crossing_of: &mut HashMap<usize, usize>,
    eps: f64,
) {
    let (a, b, c, d) = (segments[i].a, segments[i].b, segments[j].a, segments[j].b);
    if (a == c && b == d) || (a == d && b == c) {
        return;
    }
    let (pa, pb, pc, pd) = (verts[a].pos, verts[b].pos, verts[c].pos, verts[d].pos);
    let mut touch = false;
    for (x, px) in [(c, pc), (d, pd)] {
        if x != a && x != b && on_interior(px, pa, pb, eps) {
            segments[i].splits.push(x);
            touch = true;
        }
    }
    for (x, px) in [(a, pa), (b, pb)] {
        if x != c && x != d && on_interior(px, pc, pd, eps) {
            segments[j].splits.push(x);
            touch = true;
        }
    }
    if touch || a == c || a == d || b == c || b == d {
        return;
    }
    let o1 = orient(pa, pb, pc);
    let o2 = orient(pa, pb, pd);
    let o3 = orient(pc, pd, pa);
    let o4 = orient(pc, pd, pb);
    let opposite = |x: f64, y: f64| (x > 0.0 && y < 0.0) || (x < 0.0 && y > 0.0);
    if !(opposite(o1, o2) && opposite(o3, o4)) {
        return;
    }
    let alpha = o3 / (o3 - o4);
    let beta = o1 / (o1 - o2);
    let pos = [
        pa[0] + alpha * (pb[0] - pa[0]),
        pa[1] + alpha * (pb[1] - pa[1]),
    ];
    let weights = [
        0.5 * (1.0 - alpha),
        0.5 * alpha,
        0.5 * (1.0 - beta),
        0.5 * beta,
    ];
    let ends = [a, b, c, d];
    let mut coords = [0.0; 3];
    for (k, &e) in ends.iter().enumerate() {
        for (m, c) in coords.iter_mut().enumerate() {
            *c += weights[k] * verts[e].coords[m];
        }
    }
    let sources = ends.map(|e| verts[e].input.unwrap_or(0));
    verts.push(Vertex {
        pos,
        coords,
        input: None,
    });
    let id = verts.len() - 1;
    crossing_of.insert(id, crossings.len());
    crossings.push(NewVertex {
        coords,
        sources,
        weights: weights.map(|w| w as f32),
    });
    segments[i].splits.push(id);
    segments[j].splits.push(id);
}
