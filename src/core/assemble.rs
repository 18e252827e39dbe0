//! Primitive assembly: the ten `glBegin` modes decomposed into points, lines and
//! triangles (OpenGL 1.5, section 2.6.1), with the provoking vertex of table 2.2
//! for flat shading and the edge flags of section 2.6.2 for `GL_LINE`/`GL_POINT`
//! polygon modes.
//!
//! The triangle order of quads, quad strips and polygons follows Mesa 22.3
//! llvmpipe as observed, because the diagonal a quad is split along decides how
//! smooth colours interpolate across it. Mesa has two paths: a batch that needs
//! its primitive pipeline (some vertex must be clipped, two-sided lighting, or a
//! non-fill polygon mode) splits quads along 1-3 as (0,1,3) and (1,2,3); any
//! other batch goes straight to the rasterizer, which splits them along 0-2 as
//! (0,1,2) and (0,2,3). Both paths split quad strip quad `i` along i-(i+3) as
//! (i+2,i,i+3) and (i,i+1,i+3), and fan polygons from vertex 0 as (i+1,i+2,0).

use super::types::Primitive;

/// One assembled primitive, by vertex index into the batch.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Assembled {
    Point(usize),
    /// Line from `.0` to `.1`; `.2` is the provoking vertex.
    Line(usize, usize, usize),
    /// Triangle `v`, provoking vertex, and edge flags: bit k set when the edge
    /// from `v[k]` to `v[(k+1)%3]` is a boundary edge to draw in line mode.
    Triangle([usize; 3], usize, u8),
}

/// How quads are split into triangles (see the module documentation).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum QuadSplit {
    /// Along the 0-2 diagonal (Mesa's direct path).
    Diagonal02,
    /// Along the 1-3 diagonal (Mesa's primitive-pipeline path).
    Diagonal13,
}

/// Decomposes `n` vertices of `prim`. `edge(i)` is vertex i's edge flag (used for
/// independent triangles, quads and polygons only, as the spec says).
pub fn assemble(
    prim: Primitive,
    n: usize,
    split: QuadSplit,
    edge: impl Fn(usize) -> bool,
    mut emit: impl FnMut(Assembled),
) {
    let ef = |i: usize, bit: u8| if edge(i) { bit } else { 0 };
    match prim {
        Primitive::Points => (0..n).for_each(|i| emit(Assembled::Point(i))),
        Primitive::Lines => {
            (0..n / 2).for_each(|i| emit(Assembled::Line(2 * i, 2 * i + 1, 2 * i + 1)))
        }
        Primitive::LineStrip | Primitive::LineLoop => {
            if n >= 2 {
                (0..n - 1).for_each(|i| emit(Assembled::Line(i, i + 1, i + 1)));
                if prim == Primitive::LineLoop {
                    emit(Assembled::Line(n - 1, 0, 0));
                }
            }
        }
        Primitive::Triangles => (0..n / 3).for_each(|t| {
            let i = 3 * t;
            let flags = ef(i, 1) | ef(i + 1, 2) | ef(i + 2, 4);
            emit(Assembled::Triangle([i, i + 1, i + 2], i + 2, flags))
        }),
        Primitive::TriangleStrip => {
            for i in 0..n.saturating_sub(2) {
                let v = if i & 1 == 1 {
                    [i + 1, i, i + 2]
                } else {
                    [i, i + 1, i + 2]
                };
                emit(Assembled::Triangle(v, i + 2, 7));
            }
        }
        Primitive::TriangleFan => {
            for i in 0..n.saturating_sub(2) {
                emit(Assembled::Triangle([0, i + 1, i + 2], i + 2, 7));
            }
        }
        Primitive::Quads => {
            for q in 0..n / 4 {
                let i = 4 * q;
                if split == QuadSplit::Diagonal02 {
                    emit(Assembled::Triangle(
                        [i, i + 1, i + 2],
                        i + 3,
                        ef(i, 1) | ef(i + 1, 2),
                    ));
                    emit(Assembled::Triangle(
                        [i, i + 2, i + 3],
                        i + 3,
                        ef(i + 2, 2) | ef(i + 3, 4),
                    ));
                } else {
                    emit(Assembled::Triangle(
                        [i, i + 1, i + 3],
                        i + 3,
                        ef(i, 1) | ef(i + 3, 4),
                    ));
                    emit(Assembled::Triangle(
                        [i + 1, i + 2, i + 3],
                        i + 3,
                        ef(i + 1, 1) | ef(i + 2, 2),
                    ));
                }
            }
        }
        Primitive::QuadStrip => {
            let mut i = 0;
            while i + 3 < n {
                emit(Assembled::Triangle([i + 2, i, i + 3], i + 3, 1 | 4));
                emit(Assembled::Triangle([i, i + 1, i + 3], i + 3, 1 | 2));
                i += 2;
            }
        }
        Primitive::Polygon => {
            for i in 0..n.saturating_sub(2) {
                let mut flags = ef(i + 1, 1);
                if i == 0 {
                    flags |= ef(0, 4);
                }
                if i + 3 == n {
                    flags |= ef(i + 2, 2);
                }
                emit(Assembled::Triangle([i + 1, i + 2, 0], 0, flags));
            }
        }
    }
}

/// The triangles [`assemble`] emits for a polygon primitive `prim` of `n`
/// vertices, in its order, each as its vertices and provoking vertex (edge
/// flags, which only matter to the `GL_LINE` and `GL_POINT` polygon modes,
/// are left out): the one pass that records a filled mesh (section 2.6.1).
/// Points and lines give nothing.
#[inline(always)]
pub fn triangles(
    prim: Primitive,
    n: usize,
    split: QuadSplit,
    mut emit: impl FnMut([usize; 3], usize),
) {
    match prim {
        Primitive::Points | Primitive::Lines | Primitive::LineStrip | Primitive::LineLoop => {}
        Primitive::Triangles => {
            for t in 0..n / 3 {
                let i = 3 * t;
                emit([i, i + 1, i + 2], i + 2);
            }
        }
        Primitive::TriangleStrip => {
            // Odd triangles swap their first two vertices (keeping the winding).
            for i in 0..n.saturating_sub(2) {
                let odd = i & 1;
                emit([i + odd, i + 1 - odd, i + 2], i + 2);
            }
        }
        Primitive::TriangleFan => {
            for i in 0..n.saturating_sub(2) {
                emit([0, i + 1, i + 2], i + 2);
            }
        }
        Primitive::Quads => {
            for q in 0..n / 4 {
                let i = 4 * q;
                if split == QuadSplit::Diagonal02 {
                    emit([i, i + 1, i + 2], i + 3);
                    emit([i, i + 2, i + 3], i + 3);
                } else {
                    emit([i, i + 1, i + 3], i + 3);
                    emit([i + 1, i + 2, i + 3], i + 3);
                }
            }
        }
        Primitive::QuadStrip => {
            let mut i = 0;
            while i + 3 < n {
                emit([i + 2, i, i + 3], i + 3);
                emit([i, i + 1, i + 3], i + 3);
                i += 2;
            }
        }
        Primitive::Polygon => {
            for i in 0..n.saturating_sub(2) {
                emit([i + 1, i + 2, 0], 0);
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn collect(prim: Primitive, n: usize) -> Vec<Assembled> {
        let mut v = Vec::new();
        assemble(prim, n, QuadSplit::Diagonal02, |_| true, |a| v.push(a));
        v
    }

    /// `triangles` is `assemble`'s triangles (vertices, provoking vertex, order)
    /// for every primitive, length and quad split.
    #[test]
    fn triangles_are_the_assembled_triangles() {
        use Primitive::*;
        for prim in [
            Points,
            Lines,
            LineStrip,
            LineLoop,
            Triangles,
            TriangleStrip,
            TriangleFan,
            Quads,
            QuadStrip,
            Polygon,
        ] {
            for split in [QuadSplit::Diagonal02, QuadSplit::Diagonal13] {
                for n in 0..23 {
                    let mut want = Vec::new();
                    assemble(
                        prim,
                        n,
                        split,
                        |_| true,
                        |a| {
                            if let Assembled::Triangle(v, p, _) = a {
                                want.push((v, p));
                            }
                        },
                    );
                    let mut got = Vec::new();
                    triangles(prim, n, split, |v, p| got.push((v, p)));
                    assert_eq!(got, want, "{prim:?} {split:?} {n}");
                }
            }
        }
    }

    #[test]
    fn provoking_vertex_follows_table_2_2() {
        assert_eq!(collect(Primitive::Lines, 4)[1], Assembled::Line(2, 3, 3));
        assert_eq!(collect(Primitive::LineLoop, 3)[2], Assembled::Line(2, 0, 0));
        assert!(matches!(
            collect(Primitive::TriangleStrip, 5)[1],
            Assembled::Triangle([2, 1, 3], 3, _)
        ));
        assert!(matches!(
            collect(Primitive::TriangleFan, 5)[2],
            Assembled::Triangle([0, 3, 4], 4, _)
        ));
        assert!(matches!(
            collect(Primitive::Quads, 4)[0],
            Assembled::Triangle(_, 3, _)
        ));
        assert!(matches!(
            collect(Primitive::QuadStrip, 6)[2],
            Assembled::Triangle(_, 5, _)
        ));
        assert!(matches!(
            collect(Primitive::Polygon, 5)[1],
            Assembled::Triangle(_, 0, _)
        ));
    }

    #[test]
    fn incomplete_primitives_are_dropped() {
        assert_eq!(collect(Primitive::Triangles, 5).len(), 1);
        assert_eq!(collect(Primitive::Quads, 7).len(), 2);
        assert_eq!(collect(Primitive::QuadStrip, 3).len(), 0);
        assert_eq!(collect(Primitive::Lines, 1).len(), 0);
        assert_eq!(collect(Primitive::Polygon, 2).len(), 0);
    }

    #[test]
    fn polygon_boundary_edges_are_flagged_once_and_diagonals_never() {
        let tris = collect(Primitive::Polygon, 5);
        let edges: u32 = tris
            .iter()
            .map(|t| match t {
                Assembled::Triangle(_, _, f) => f.count_ones(),
                _ => 0,
            })
            .sum();
        assert_eq!(edges, 5);
        for split in [QuadSplit::Diagonal02, QuadSplit::Diagonal13] {
            let mut tris = Vec::new();
            assemble(Primitive::Quads, 4, split, |_| true, |a| tris.push(a));
            let quad_edges: u32 = tris
                .iter()
                .map(|t| match t {
                    Assembled::Triangle(_, _, f) => f.count_ones(),
                    _ => 0,
                })
                .sum();
            assert_eq!(quad_edges, 4);
        }
    }
}
