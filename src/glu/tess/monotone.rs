//! Triangulating one monotone region (de Berg et al., "Computational Geometry", section 3.3):
//! the corners are visited from the top down, merging the two chains; a stack holds the
//! corners still waiting for a triangle, which are all on one chain and form a reflex
//! sequence. A corner on the other chain sees all of them; a corner on the same chain cuts
//! off triangles while the turn it makes with the stack is convex.

use super::faces::Corner;
use super::geometry::{orient, sweep_cmp, P2};

/// Whether the chain `a`, `b`, `c` (in counter-clockwise order along the region boundary)
/// turns left at `b`, so that the diagonal a–c is inside. Exact; collinear corners are not
/// a left turn.
fn left_turn(a: P2, b: P2, c: P2) -> bool {
    orient(a, b, c) > 0
}

/// The triangles of the monotone region `cycle` (corners counter-clockwise), each as three
/// (vertex, edge flag) pairs, counter-clockwise; the edge flag is true when the edge from
/// that vertex to the next one is on the polygon boundary. Triangles of zero area (collinear
/// corners) are left out.
pub fn triangulate(pos: &[P2], cycle: &[Corner]) -> Vec<[(usize, bool); 3]> {
    let n = cycle.len();
    let mut tris = Vec::new();
    if n < 3 {
        return tris;
    }
    let p = |i: usize| pos[cycle[i].vertex];
    let key = |a: &usize, b: &usize| sweep_cmp(p(*a), p(*b)).then(a.cmp(b));
    let mut sorted: Vec<usize> = (0..n).collect();
    sorted.sort_by(|a, b| key(b, a));
    let (top, bottom) = (sorted[0], sorted[n - 1]);
    // Corners from the top forward to the bottom form the left (west) chain.
    let mut left = vec![false; n];
    let mut i = top;
    while i != bottom {
        left[i] = true;
        i = (i + 1) % n;
    }

    let boundary = |a: usize, b: usize| {
        if b == (a + 1) % n {
            !cycle[a].diagonal
        } else if a == (b + 1) % n {
            !cycle[b].diagonal
        } else {
            false
        }
    };
    let mut emit = |a: usize, b: usize, c: usize| {
        let area = orient(p(a), p(b), p(c));
        if area == 0 {
            return;
        }
        let (b, c) = if area > 0 { (b, c) } else { (c, b) };
        tris.push([
            (cycle[a].vertex, boundary(a, b)),
            (cycle[b].vertex, boundary(b, c)),
            (cycle[c].vertex, boundary(c, a)),
        ]);
    };

    let mut stack = vec![sorted[0], sorted[1]];
    for j in 2..n - 1 {
        let u = sorted[j];
        let top_of_stack = stack[stack.len() - 1];
        if left[u] != left[top_of_stack] {
            for w in stack.windows(2) {
                emit(u, w[0], w[1]);
            }
            stack = vec![sorted[j - 1], u];
        } else {
            let mut last = stack.pop().unwrap_or(u);
            while let Some(&t) = stack.last() {
                let convex = if left[u] {
                    left_turn(p(t), p(last), p(u))
                } else {
                    left_turn(p(u), p(last), p(t))
                };
                if !convex {
                    break;
                }
                emit(u, last, t);
                last = t;
                stack.pop();
            }
            stack.push(last);
            stack.push(u);
        }
    }
    let u = sorted[n - 1];
    for w in stack.windows(2) {
        emit(u, w[0], w[1]);
    }
    tris
}

#[cfg(test)]
mod tests {
    use super::*;

    fn corners(n: usize) -> Vec<Corner> {
        (0..n)
            .map(|vertex| Corner {
                vertex,
                diagonal: false,
            })
            .collect()
    }

    /// Twice the total area.
    fn area2(pos: &[P2], tris: &[[(usize, bool); 3]]) -> i128 {
        tris.iter()
            .map(|t| orient(pos[t[0].0], pos[t[1].0], pos[t[2].0]))
            .sum()
    }

    #[test]
    fn square_and_monotone_zigzag() {
        let sq = [[0, 0], [2, 0], [2, 2], [0, 2]];
        let t = triangulate(&sq, &corners(4));
        assert_eq!(t.len(), 2);
        assert_eq!(area2(&sq, &t), 8);
        // A y-monotone polygon with reflex corners on both chains.
        let zig = [
            [0, 0],
            [20, 10],
            [15, 20],
            [25, 30],
            [10, 50],
            [5, 35],
            [-5, 25],
            [2, 15],
        ];
        let t = triangulate(&zig, &corners(zig.len()));
        assert_eq!(t.len(), zig.len() - 2);
        let expected: i128 = (0..zig.len())
            .map(|i| orient([0, 0], zig[i], zig[(i + 1) % zig.len()]))
            .sum();
        assert_eq!(area2(&zig, &t), expected);
        assert!(t
            .iter()
            .all(|tr| orient(zig[tr[0].0], zig[tr[1].0], zig[tr[2].0]) > 0));
    }

    #[test]
    fn collinear_corners_make_no_slivers() {
        // A square with extra corners along its bottom and left sides.
        let p = [
            [0, 0],
            [1, 0],
            [2, 0],
            [3, 0],
            [3, 3],
            [0, 3],
            [0, 2],
            [0, 1],
        ];
        let t = triangulate(&p, &corners(p.len()));
        assert_eq!(area2(&p, &t), 18);
        assert!(t
            .iter()
            .all(|tr| orient(p[tr[0].0], p[tr[1].0], p[tr[2].0]) > 0));
        let flagged = t.iter().flatten().filter(|c| c.1).count();
        assert_eq!(flagged, p.len());
    }

    #[test]
    fn edge_flags_mark_boundary_only() {
        let sq = [[0, 0], [1, 0], [1, 1], [0, 1]];
        let t = triangulate(&sq, &corners(4));
        // 4 boundary edges, 1 internal diagonal seen from both triangles.
        let flags: Vec<bool> = t.iter().flatten().map(|c| c.1).collect();
        assert_eq!(flags.iter().filter(|&&f| f).count(), 4);
        assert_eq!(flags.iter().filter(|&&f| !f).count(), 2);
    }
}
