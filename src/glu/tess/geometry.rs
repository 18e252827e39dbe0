//! Plane geometry for the tessellator: the polygon normal, the projection onto a coordinate
//! plane, and the exact 2D predicates the sweeps use (GLU 1.3 section 5.4, gluTessNormal).
//!
//! Projected positions are integers on a grid of 2^[`GRID_BITS`] steps across the polygon's
//! bounding box ([`super::arrangement`] snaps them), so that every predicate below is exact
//! (i128 arithmetic): the arrangement, the sweeps and the triangulation then agree on every
//! orientation, whatever the degeneracies of the input.

use super::InputVertex;
use std::cmp::Ordering;

/// Grid steps across the bounding box: features closer than 2^-40 of the polygon's size
/// merge.
pub const GRID_BITS: i32 = 40;

/// A projected vertex: (s, t) grid coordinates in the polygon's plane.
pub type P2 = [i64; 2];

/// Twice the signed area of triangle (a, b, c): positive when c is left of a→b. Exact.
pub fn orient(a: P2, b: P2, c: P2) -> i128 {
    let d = |p: P2, q: P2| [i128::from(q[0] - p[0]), i128::from(q[1] - p[1])];
    let (u, v) = (d(a, b), d(a, c));
    u[0] * v[1] - u[1] * v[0]
}

/// The dot product of b - a and c - a. Exact.
pub fn dot(a: P2, b: P2, c: P2) -> i128 {
    let d = |p: P2, q: P2| [i128::from(q[0] - p[0]), i128::from(q[1] - p[1])];
    let (u, v) = (d(a, b), d(a, c));
    u[0] * v[0] + u[1] * v[1]
}

/// The sweep order: by t, then by s. Every edge runs "up" from its lower to its higher end
/// in this order, which is a sweep by a line tilted infinitesimally from horizontal, so no
/// edge is parallel to the sweep line.
pub fn below(a: P2, b: P2) -> bool {
    sweep_cmp(a, b) == Ordering::Less
}

/// The sweep order as an `Ordering`.
pub fn sweep_cmp(a: P2, b: P2) -> Ordering {
    a[1].cmp(&b[1]).then(a[0].cmp(&b[0]))
}

/// Counter-clockwise order of directions from one vertex, starting at +s (east): first the
/// directions going up in the sweep order (angles in [0, pi)), then the others; within each
/// half by the exact cross product. A total order on distinct directions.
pub fn angle_cmp(d1: P2, d2: P2) -> Ordering {
    let half = |d: P2| u8::from(!(d[1] > 0 || (d[1] == 0 && d[0] > 0)));
    half(d1).cmp(&half(d2)).then_with(|| {
        let c = orient([0, 0], d1, d2);
        0.cmp(&c)
    })
}

fn sub(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
}

fn cross(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}

fn norm2(a: [f64; 3]) -> f64 {
    a[0] * a[0] + a[1] * a[1] + a[2] * a[2]
}

/// The normal the tessellation uses: `given` when it is not zero (gluTessNormal); otherwise
/// Newell's normal, the sum over all contour edges of the cross products, whose direction
/// makes the polygon's total signed area positive. When that sum vanishes (all contours
/// cancel, e.g. a symmetric bow tie), the normal of the largest triangle spanned by the
/// extreme vertices; (0, 0, 1) for collinear input.
pub fn choose_normal(contours: &[Vec<InputVertex>], given: [f64; 3]) -> [f64; 3] {
    if norm2(given) > 0.0 {
        return given;
    }
    let Some(origin) = contours.iter().flatten().next().map(|v| v.coords) else {
        return [0.0, 0.0, 1.0];
    };
    let mut newell = [0.0; 3];
    let mut extent2: f64 = 0.0;
    for c in contours {
        for (i, v) in c.iter().enumerate() {
            let a = sub(v.coords, origin);
            let b = sub(c[(i + 1) % c.len()].coords, origin);
            let x = cross(a, b);
            newell = [newell[0] + x[0], newell[1] + x[1], newell[2] + x[2]];
            extent2 = extent2.max(norm2(a));
        }
    }
    if norm2(newell) > (extent2 * 1e-12).powi(2) {
        return newell;
    }
    extreme_triangle_normal(contours)
}

fn extreme_triangle_normal(contours: &[Vec<InputVertex>]) -> [f64; 3] {
    let pts: Vec<[f64; 3]> = contours.iter().flatten().map(|v| v.coords).collect();
    let mut best = (0, 0, -1.0);
    for axis in 0..3 {
        let lo = (0..pts.len()).min_by(|&a, &b| pts[a][axis].total_cmp(&pts[b][axis]));
        let hi = (0..pts.len()).max_by(|&a, &b| pts[a][axis].total_cmp(&pts[b][axis]));
        if let (Some(lo), Some(hi)) = (lo, hi) {
            let d = pts[hi][axis] - pts[lo][axis];
            if d > best.2 {
                best = (lo, hi, d);
            }
        }
    }
    let (lo, hi, _) = best;
    let d1 = sub(pts[hi], pts[lo]);
    let mut n = [0.0, 0.0, 0.0];
    for p in &pts {
        let c = cross(d1, sub(*p, pts[lo]));
        if norm2(c) > norm2(n) {
            n = c;
        }
    }
    if norm2(n) > 0.0 {
        n
    } else {
        [0.0, 0.0, 1.0]
    }
}

/// The coordinate indices (s, t) of the projection for normal `n`: the coordinate along
/// which `n` is largest is dropped, and the remaining two are ordered so that (s, t, n) is
/// right-handed. Winding numbers and orientations are then those seen looking down `n`,
/// and axis-aligned input keeps exact coordinates.
pub fn projection_axes(n: [f64; 3]) -> (usize, usize) {
    let a = n.map(f64::abs);
    let i = if a[0] >= a[1] && a[0] >= a[2] {
        0
    } else if a[1] >= a[2] {
        1
    } else {
        2
    };
    let (j, k) = ((i + 1) % 3, (i + 2) % 3);
    if n[i] >= 0.0 {
        (j, k)
    } else {
        (k, j)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn contour(pts: &[[f64; 3]]) -> Vec<InputVertex> {
        pts.iter()
            .enumerate()
            .map(|(id, &coords)| InputVertex { coords, id })
            .collect()
    }

    #[test]
    fn newell_normal_follows_orientation() {
        let ccw = contour(&[[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0]]);
        let n = choose_normal(std::slice::from_ref(&ccw), [0.0; 3]);
        assert!(n[2] > 0.0 && n[0] == 0.0 && n[1] == 0.0);
        let cw: Vec<_> = ccw.into_iter().rev().collect();
        assert!(choose_normal(&[cw], [0.0; 3])[2] < 0.0);
        assert_eq!(
            choose_normal(&[contour(&[[0.0; 3]])], [0.0, 2.0, 0.0]),
            [0.0, 2.0, 0.0]
        );
    }

    #[test]
    fn projection_is_right_handed() {
        assert_eq!(projection_axes([0.0, 0.0, 1.0]), (0, 1));
        assert_eq!(projection_axes([0.0, 0.0, -1.0]), (1, 0));
        assert_eq!(projection_axes([1.0, 0.1, 0.0]), (1, 2));
        assert_eq!(projection_axes([0.0, -3.0, 0.5]), (0, 2));
    }

    #[test]
    fn collinear_input_gets_a_normal() {
        let line = contour(&[[0.0; 3], [1.0, 1.0, 0.0], [2.0, 2.0, 0.0]]);
        assert_eq!(choose_normal(&[line], [0.0; 3]), [0.0, 0.0, 1.0]);
        assert_eq!(choose_normal(&[], [0.0; 3]), [0.0, 0.0, 1.0]);
    }
}
