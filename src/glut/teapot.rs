//! The Utah teapot (Martin Newell's Bezier patches, public data as tabulated by freeglut:
//! 10 unique bicubic patches, the rim, body, lid and bottom rotated into all four quadrants
//! and the handle and spout mirrored across the x-y plane, 32 patches in all).
//!
//! Evaluated as freeglut 3.x evaluates it: the control points are rotated 270 degrees about
//! x, scaled by size/2 and centred (z offset 1.575); each patch is sampled on an 8x8 grid
//! (solid, two triangles per cell, texture coordinates u,v in \[0,1\]) or 10x10 grid (wire,
//! line strips along both parameter directions), with normals from the cross product of
//! the two partial derivatives, and the degenerate normals at the top of the lid and the
//! centre of the bottom replaced by +y and -y. Like freeglut's, the triangles wind
//! clockwise around their outward normals.

#![allow(clippy::excessive_precision)]

use super::arrays::Arrays;
use crate::glu::sink::{mode, Sink};
use std::sync::Mutex;

const SOLID_SUBDIV: usize = 8;
const WIRE_SUBDIV: usize = 10;

/// Control point indices of the 10 input patches (rim, body x2, lid x2, bottom, handle x2,
/// spout x2).
pub const PATCHES: [[u8; 16]; 10] = [
    [0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15],
    [
        12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27,
    ],
    [
        24, 25, 26, 27, 28, 29, 30, 31, 32, 33, 34, 35, 36, 37, 38, 39,
    ],
    [
        40, 41, 42, 40, 43, 44, 45, 46, 47, 47, 47, 47, 48, 49, 50, 51,
    ],
    [
        48, 49, 50, 51, 52, 53, 54, 55, 56, 57, 58, 59, 60, 61, 62, 63,
    ],
    [
        64, 64, 64, 64, 65, 66, 67, 68, 69, 70, 71, 72, 39, 38, 37, 36,
    ],
    [
        73, 74, 75, 76, 77, 78, 79, 80, 81, 82, 83, 84, 85, 86, 87, 88,
    ],
    [
        85, 86, 87, 88, 89, 90, 91, 92, 93, 94, 95, 96, 97, 98, 99, 100,
    ],
    [
        101, 102, 103, 104, 105, 106, 107, 108, 109, 110, 111, 112, 113, 114, 115, 116,
    ],
    [
        113, 114, 115, 116, 117, 118, 119, 120, 121, 122, 123, 124, 125, 126, 127, 128,
    ],
];

/// The 129 control points.
pub const CONTROL_POINTS: [[f32; 3]; 129] = [
    [1.40000, 0.00000, 2.40000],
    [1.40000, -0.78400, 2.40000],
    [0.78400, -1.40000, 2.40000],
    [0.00000, -1.40000, 2.40000],
    [1.33750, 0.00000, 2.53125],
    [1.33750, -0.74900, 2.53125],
    [0.74900, -1.33750, 2.53125],
    [0.00000, -1.33750, 2.53125],
    [1.43750, 0.00000, 2.53125],
    [1.43750, -0.80500, 2.53125],
    [0.80500, -1.43750, 2.53125],
    [0.00000, -1.43750, 2.53125],
    [1.50000, 0.00000, 2.40000],
    [1.50000, -0.84000, 2.40000],
    [0.84000, -1.50000, 2.40000],
    [0.00000, -1.50000, 2.40000],
    [1.75000, 0.00000, 1.87500],
    [1.75000, -0.98000, 1.87500],
    [0.98000, -1.75000, 1.87500],
    [0.00000, -1.75000, 1.87500],
    [2.00000, 0.00000, 1.35000],
    [2.00000, -1.12000, 1.35000],
    [1.12000, -2.00000, 1.35000],
    [0.00000, -2.00000, 1.35000],
    [2.00000, 0.00000, 0.90000],
    [2.00000, -1.12000, 0.90000],
    [1.12000, -2.00000, 0.90000],
    [0.00000, -2.00000, 0.90000],
    [2.00000, 0.00000, 0.45000],
    [2.00000, -1.12000, 0.45000],
    [1.12000, -2.00000, 0.45000],
    [0.00000, -2.00000, 0.45000],
    [1.50000, 0.00000, 0.22500],
    [1.50000, -0.84000, 0.22500],
    [0.84000, -1.50000, 0.22500],
    [0.00000, -1.50000, 0.22500],
    [1.50000, 0.00000, 0.15000],
    [1.50000, -0.84000, 0.15000],
    [0.84000, -1.50000, 0.15000],
    [0.00000, -1.50000, 0.15000],
    [0.00000, 0.00000, 3.15000],
    [0.00000, -0.00200, 3.15000],
    [0.00200, 0.00000, 3.15000],
    [0.80000, 0.00000, 3.15000],
    [0.80000, -0.45000, 3.15000],
    [0.45000, -0.80000, 3.15000],
    [0.00000, -0.80000, 3.15000],
    [0.00000, 0.00000, 2.85000],
    [0.20000, 0.00000, 2.70000],
    [0.20000, -0.11200, 2.70000],
    [0.11200, -0.20000, 2.70000],
    [0.00000, -0.20000, 2.70000],
    [0.40000, 0.00000, 2.55000],
    [0.40000, -0.22400, 2.55000],
    [0.22400, -0.40000, 2.55000],
    [0.00000, -0.40000, 2.55000],
    [1.30000, 0.00000, 2.55000],
    [1.30000, -0.72800, 2.55000],
    [0.72800, -1.30000, 2.55000],
    [0.00000, -1.30000, 2.55000],
    [1.30000, 0.00000, 2.40000],
    [1.30000, -0.72800, 2.40000],
    [0.72800, -1.30000, 2.40000],
    [0.00000, -1.30000, 2.40000],
    [0.00000, 0.00000, 0.00000],
    [0.00000, -1.42500, 0.00000],
    [0.79800, -1.42500, 0.00000],
    [1.42500, -0.79800, 0.00000],
    [1.42500, 0.00000, 0.00000],
    [0.00000, -1.50000, 0.07500],
    [0.84000, -1.50000, 0.07500],
    [1.50000, -0.84000, 0.07500],
    [1.50000, 0.00000, 0.07500],
    [-1.60000, 0.00000, 2.02500],
    [-1.60000, -0.30000, 2.02500],
    [-1.50000, -0.30000, 2.25000],
    [-1.50000, 0.00000, 2.25000],
    [-2.30000, 0.00000, 2.02500],
    [-2.30000, -0.30000, 2.02500],
    [-2.50000, -0.30000, 2.25000],
    [-2.50000, 0.00000, 2.25000],
    [-2.70000, 0.00000, 2.02500],
    [-2.70000, -0.30000, 2.02500],
    [-3.00000, -0.30000, 2.25000],
    [-3.00000, 0.00000, 2.25000],
    [-2.70000, 0.00000, 1.80000],
    [-2.70000, -0.30000, 1.80000],
    [-3.00000, -0.30000, 1.80000],
    [-3.00000, 0.00000, 1.80000],
    [-2.70000, 0.00000, 1.57500],
    [-2.70000, -0.30000, 1.57500],
    [-3.00000, -0.30000, 1.35000],
    [-3.00000, 0.00000, 1.35000],
    [-2.50000, 0.00000, 1.12500],
    [-2.50000, -0.30000, 1.12500],
    [-2.65000, -0.30000, 0.93750],
    [-2.65000, 0.00000, 0.93750],
    [-2.00000, 0.00000, 0.90000],
    [-2.00000, -0.30000, 0.90000],
    [-1.90000, -0.30000, 0.60000],
    [-1.90000, 0.00000, 0.60000],
    [1.70000, 0.00000, 1.42500],
    [1.70000, -0.66000, 1.42500],
    [1.70000, -0.66000, 0.60000],
    [1.70000, 0.00000, 0.60000],
    [2.60000, 0.00000, 1.42500],
    [2.60000, -0.66000, 1.42500],
    [3.10000, -0.66000, 0.82500],
    [3.10000, 0.00000, 0.82500],
    [2.30000, 0.00000, 2.10000],
    [2.30000, -0.25000, 2.10000],
    [2.40000, -0.25000, 2.02500],
    [2.40000, 0.00000, 2.02500],
    [2.70000, 0.00000, 2.40000],
    [2.70000, -0.25000, 2.40000],
    [3.30000, -0.25000, 2.40000],
    [3.30000, 0.00000, 2.40000],
    [2.80000, 0.00000, 2.47500],
    [2.80000, -0.25000, 2.47500],
    [3.52500, -0.25000, 2.49375],
    [3.52500, 0.00000, 2.49375],
    [2.90000, 0.00000, 2.47500],
    [2.90000, -0.15000, 2.47500],
    [3.45000, -0.15000, 2.51250],
    [3.45000, 0.00000, 2.51250],
    [2.80000, 0.00000, 2.40000],
    [2.80000, -0.15000, 2.40000],
    [3.20000, -0.15000, 2.40000],
    [3.20000, 0.00000, 2.40000],
];

/// Cubic Bernstein basis and its derivative at `n` evenly spaced parameters in \[0, 1\].
fn bernstein(n: usize) -> (Vec<[f32; 4]>, Vec<[f32; 4]>) {
    let mut b0 = vec![[0f32; 4]; n];
    let mut b1 = vec![[0f32; 4]; n];
    for s in 0..n {
        let x = s as f32 / (n as f32 - 1.0);
        let inv = 1.0 - x;
        let (ii, xx) = (inv * inv, x * x);
        b0[s] = [inv * ii, 3.0 * x * ii, 3.0 * xx * inv, x * xx];
        b1[s] = [
            -3.0 * ii,
            3.0 * ii - 6.0 * x * inv,
            6.0 * x * inv - 3.0 * xx,
            3.0 * xx,
        ];
    }
    (b0, b1)
}

/// Appends copies of the first `count` values: three rotations about y (flag 4) or a
/// reflection across z=0 with the rows reversed to keep the winding (flag 2).
fn rotate_or_reflect(flag: usize, n: usize, vals: &mut Vec<[f32; 3]>, start: usize) {
    let count = n * n;
    let base: Vec<[f32; 3]> = vals[start..start + count].to_vec();
    if flag == 4 {
        vals.extend(base.iter().map(|v| [v[2], v[1], -v[0]]));
        vals.extend(base.iter().map(|v| [-v[0], v[1], -v[2]]));
        vals.extend(base.iter().map(|v| [-v[2], v[1], v[0]]));
    } else if flag == 2 {
        for u in 0..n {
            let row = &base[(n - u - 1) * n..(n - u) * n];
            vals.extend(row.iter().map(|v| [v[0], v[1], -v[2]]));
        }
    }
}

/// Evaluates all 32 patches on an `n`x`n` grid: positions and unit normals.
fn evaluate(scale: f32, n: usize) -> Arrays {
    let (b0, b1) = bernstein(n);
    let z_offset = 1.575f32;
    let mut a = Arrays::default();
    for (p, patch) in PATCHES.iter().enumerate() {
        let flag = if p < 6 { 4 } else { 2 };
        let normal_fix = match p {
            3 => 1.0,
            5 => -1.0,
            _ => 0.0,
        };
        let mut cp = [[[0f32; 3]; 4]; 4];
        for (i, &k) in patch.iter().enumerate() {
            let c = CONTROL_POINTS[k as usize];
            cp[i / 4][i % 4] = [
                c[0] * scale / 2.0,
                (c[2] - z_offset) * scale / 2.0,
                -c[1] * scale / 2.0,
            ];
        }
        let start = a.vertices.len();
        for u in 0..n {
            for v in 0..n {
                let mut pos = [0f32; 3];
                let mut tan1 = [0f32; 3];
                let mut tan2 = [0f32; 3];
                for i in 0..4 {
                    let mut v0 = [0f32; 3];
                    let mut v1 = [0f32; 3];
                    for j in 0..4 {
                        for k in 0..3 {
                            v0[k] += b0[v][j] * cp[i][j][k];
                            v1[k] += b1[v][j] * cp[i][j][k];
                        }
                    }
                    for k in 0..3 {
                        pos[k] += b0[u][i] * v0[k];
                        tan1[k] += b0[u][i] * v1[k];
                        tan2[k] += b1[u][i] * v0[k];
                    }
                }
                let mut nrm = [
                    tan1[1] * tan2[2] - tan1[2] * tan2[1],
                    tan1[2] * tan2[0] - tan1[0] * tan2[2],
                    tan1[0] * tan2[1] - tan1[1] * tan2[0],
                ];
                let len =
                    ((nrm[0] * nrm[0] + nrm[1] * nrm[1] + nrm[2] * nrm[2]) as f64).sqrt() as f32;
                for c in nrm.iter_mut() {
                    *c /= len;
                }
                a.vertices.push(pos);
                a.normals.push(nrm);
            }
        }
        if normal_fix != 0.0 {
            for nrm in &mut a.normals[start..start + n] {
                *nrm = [0.0, normal_fix, 0.0];
            }
        }
        rotate_or_reflect(flag, n, &mut a.vertices, start);
        rotate_or_reflect(flag, n, &mut a.normals, start);
    }
    a
}

/// Number of patches after rotation and reflection.
pub const NUM_PATCHES: usize = 6 * 4 + 4 * 2;

/// Normals of the first solid and wire teapot drawn. freeglut computes normals once, at the
/// size of the first call, and reuses them for every size; keeping them reproduces its
/// normals to the bit (they differ from freshly computed ones only by rounding).
static FIRST_NORMALS: Mutex<[Option<Vec<[f32; 3]>>; 2]> = Mutex::new([None, None]);

/// `glutSolidTeapot` / `glutWireTeapot`.
pub fn teapot<S: Sink>(s: &mut S, size: f64, wire: bool) {
    let scale = size as f32;
    let n = if wire { WIRE_SUBDIV } else { SOLID_SUBDIV };
    let mut a = evaluate(scale, n);
    if let Ok(mut cache) = FIRST_NORMALS.lock() {
        match &cache[wire as usize] {
            Some(first) => a.normals.clone_from(first),
            None => cache[wire as usize] = Some(a.normals.clone()),
        }
    }
    if wire {
        let mut idx: Vec<u16> = Vec::new();
        for p in 0..NUM_PATCHES {
            let base = n * n * p;
            for c in 0..n {
                idx.extend((0..n).map(|r| (base + r * n + c) as u16));
            }
        }
        for p in 0..NUM_PATCHES {
            let base = n * n * p;
            idx.extend((0..n * n).map(|k| (base + k) as u16));
        }
        a.draw_wire(
            s,
            Some(&idx),
            NUM_PATCHES * n * 2,
            n,
            mode::LINE_STRIP,
            None,
            0,
            0,
        );
    } else {
        let mut tex = Vec::with_capacity(a.vertices.len());
        for _ in 0..NUM_PATCHES {
            for r in 0..n {
                for c in 0..n {
                    tex.push([r as f32 / (n as f32 - 1.0), c as f32 / (n as f32 - 1.0)]);
                }
            }
        }
        a.texcoords = Some(tex);
        let mut idx: Vec<u16> = Vec::new();
        for p in 0..NUM_PATCHES {
            let base = n * n * p;
            for r in 0..n - 1 {
                for c in 0..n - 1 {
                    let row1 = (base + r * n + c) as u16;
                    let row2 = row1 + n as u16;
                    idx.extend([row1, row2, row2 + 1, row1, row2 + 1, row1 + 1]);
                }
            }
        }
        a.draw_solid(s, Some(&idx), 1);
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::glu::mesh_check::{misoriented, proper};
    use crate::glu::sink::Recorder;

    #[test]
    fn solid_teapot_counts_normals_and_extent() {
        let mut r = Recorder::new();
        teapot(&mut r, 1.0, false);
        assert_eq!(r.prims.len(), 1);
        let v = &r.prims[0].vertices;
        assert_eq!(v.len(), NUM_PATCHES * 7 * 7 * 6);
        assert!(v.iter().all(|v| {
            let l = crate::glu::sink::vec3::len(v.normal);
            (l - 1.0).abs() < 1e-5
        }));
        let ys: Vec<f32> = v.iter().map(|v| v.position[1]).collect();
        let (lo, hi) = ys
            .iter()
            .fold((f32::MAX, f32::MIN), |(a, b), &y| (a.min(y), b.max(y)));
        assert!(
            (lo + 0.7875).abs() < 1e-5 && (hi - 0.7875).abs() < 1e-5,
            "{lo} {hi}"
        );
        let xs = v.iter().map(|v| v.position[0]);
        let (xl, xh) = xs.fold((f32::MAX, f32::MIN), |(a, b), x| (a.min(x), b.max(x)));
        assert!(
            (xl + 1.5).abs() < 1e-5 && xh > 1.7 && xh < 1.725,
            "{xl} {xh}"
        );
        // As in freeglut (and the original GLUT teapot, drawn with glFrontFace(GL_CW)), the
        // triangles wind clockwise around their outward normals.
        let t = r.triangles();
        let n = proper(&t).len();
        assert!(n > 3000);
        assert!(
            misoriented(&t) * 100 >= n * 99,
            "{} of {n}",
            misoriented(&t)
        );
        assert!(v.iter().all(|v| (0.0..=1.0).contains(&v.texcoord[0])));
    }

    #[test]
    fn wire_teapot_line_strips() {
        let mut r = Recorder::new();
        teapot(&mut r, 0.5, true);
        assert_eq!(r.prims.len(), NUM_PATCHES * 10 * 2);
        assert!(r
            .prims
            .iter()
            .all(|p| p.mode == mode::LINE_STRIP && p.vertices.len() == 10));
    }
}
