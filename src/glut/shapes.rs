//! GLUT's round shapes (GLUT 3 specification section 11; freeglut 3.x geometry): sphere,
//! cone, cylinder and torus, with freeglut's vertex layout, normals, triangle-strip order and
//! wire-frame line order, evaluated in the same float precision as freeglut so that the
//! vertex streams agree with what freeglut hands to GL.

use super::arrays::Arrays;
use crate::glu::sink::{mode, Sink};

/// freeglut's circle table: `|n|+1` samples of sin/cos around a full (or half) circle, the
/// last sample repeating the first (or exactly pi); a negative `n` runs clockwise.
pub fn circle_table(n: i32, half: bool) -> (Vec<f32>, Vec<f32>) {
    let size = n.unsigned_abs() as usize;
    let k: f32 = if half { 1.0 } else { 2.0 };
    let angle = k * std::f32::consts::PI / (if n == 0 { 1 } else { n }) as f32;
    let mut sint = vec![0f32; size + 1];
    let mut cost = vec![0f32; size + 1];
    cost[0] = 1.0;
    for i in 1..size {
        let a = (angle * i as f32) as f64;
        sint[i] = a.sin() as f32;
        cost[i] = a.cos() as f32;
    }
    if half {
        sint[size] = 0.0;
        cost[size] = -1.0;
    } else {
        sint[size] = sint[0];
        cost[size] = cost[0];
    }
    (sint, cost)
}

/// Sphere vertices: the top pole, `stacks-1` rings of `slices`, the bottom pole.
fn sphere_arrays(radius: f32, slices: i32, stacks: i32) -> Option<Arrays> {
    if slices <= 0 || stacks < 2 {
        return None;
    }
    let (sint1, cost1) = circle_table(-slices, false);
    let (sint2, cost2) = circle_table(stacks, true);
    let mut a = Arrays::default();
    a.vertices.push([0.0, 0.0, radius]);
    a.normals.push([0.0, 0.0, 1.0]);
    for i in 1..stacks as usize {
        for j in 0..slices as usize {
            let x = cost1[j] * sint2[i];
            let y = sint1[j] * sint2[i];
            let z = cost2[i];
            a.vertices.push([x * radius, y * radius, z * radius]);
            a.normals.push([x, y, z]);
        }
    }
    a.vertices.push([0.0, 0.0, -radius]);
    a.normals.push([0.0, 0.0, -1.0]);
    Some(a)
}

/// `glutSolidSphere` / `glutWireSphere`.
pub fn sphere<S: Sink>(s: &mut S, radius: f64, slices: i32, stacks: i32, wire: bool) {
    let Some(a) = sphere_arrays(radius as f32, slices, stacks) else {
        return;
    };
    let (sl, st) = (slices as u16, stacks as u16);
    let n_vert = a.vertices.len() as u16;
    if wire {
        let mut stack_idx = Vec::new();
        for i in 0..st - 1 {
            let offset = 1 + i * sl;
            stack_idx.extend((0..sl).map(|j| offset + j));
        }
        let mut slice_idx = Vec::new();
        for i in 0..sl {
            let offset = 1 + i;
            slice_idx.push(0);
            slice_idx.extend((0..st - 1).map(|j| offset + j * sl));
            slice_idx.push(n_vert - 1);
        }
        a.draw_wire(
            s,
            Some(&slice_idx),
            sl as usize,
            st as usize + 1,
            mode::LINE_STRIP,
            Some(&stack_idx),
            st as usize - 1,
            sl as usize,
        );
    } else {
        let mut idx: Vec<u16> = Vec::new();
        // Top stack: around the pole.
        for j in 0..sl {
            idx.extend([j + 1, 0]);
        }
        idx.extend([1, 0]);
        for i in 0..st - 2 {
            let offset = 1 + i * sl;
            for j in 0..sl {
                idx.extend([offset + j + sl, offset + j]);
            }
            idx.extend([offset + sl, offset]);
        }
        let offset = 1 + (st - 2) * sl;
        for j in 0..sl {
            idx.extend([n_vert - 1, offset + j]);
        }
        idx.extend([n_vert - 1, offset]);
        a.draw_solid(s, Some(&idx), st as usize);
    }
}

/// `glutSolidCone` / `glutWireCone`: base in the z=0 plane, apex at z=height.
pub fn cone<S: Sink>(s: &mut S, base: f64, height: f64, slices: i32, stacks: i32, wire: bool) {
    let (base, height) = (base as f32, height as f32);
    if slices <= 0 || stacks < 1 {
        return;
    }
    let mut z = 0f32;
    let mut r = base;
    let z_step = height / stacks as f32;
    let r_step = base / stacks as f32;
    let hyp = ((height * height + base * base) as f64).sqrt();
    let cosn = (height as f64 / hyp) as f32;
    let sinn = (base as f64 / hyp) as f32;
    let (sint, cost) = circle_table(-slices, false);
    let (n, sl, st) = (slices as usize, slices as u16, stacks as u16);
    let mut a = Arrays::default();
    a.vertices.push([0.0, 0.0, z]);
    a.normals.push([0.0, 0.0, -1.0]);
    for j in 0..n {
        a.vertices.push([cost[j] * r, sint[j] * r, z]);
        a.normals.push([0.0, 0.0, -1.0]);
    }
    for _ in 0..stacks + 1 {
        for j in 0..n {
            a.vertices.push([cost[j] * r, sint[j] * r, z]);
            a.normals.push([cost[j] * cosn, sint[j] * cosn, sinn]);
        }
        z += z_step;
        r -= r_step;
    }
    if wire {
        let mut stack_idx = Vec::new();
        for i in 0..st {
            let offset = 1 + (i + 1) * sl;
            stack_idx.extend((0..sl).map(|j| offset + j));
        }
        let mut slice_idx = Vec::new();
        for i in 0..sl {
            let offset = 1 + i;
            slice_idx.extend([offset + sl, offset + (st + 1) * sl]);
        }
        a.draw_wire(
            s,
            Some(&slice_idx),
            1,
            n * 2,
            mode::LINES,
            Some(&stack_idx),
            stacks as usize,
            n,
        );
    } else {
        let mut idx: Vec<u16> = Vec::new();
        for j in 0..sl {
            idx.extend([0, j + 1]);
        }
        idx.extend([0, 1]);
        for i in 0..st {
            let offset = 1 + (i + 1) * sl;
            for j in 0..sl {
                idx.extend([offset + j, offset + j + sl]);
            }
            idx.extend([offset, offset + sl]);
        }
        a.draw_solid(s, Some(&idx), stacks as usize + 1);
    }
}

/// `glutSolidCylinder` / `glutWireCylinder` (freeglut extension): z from 0 to height.
pub fn cylinder<S: Sink>(
    s: &mut S,
    radius: f64,
    height: f64,
    slices: i32,
    stacks: i32,
    wire: bool,
) {
    let (radius, height) = (radius as f32, height as f32);
    if slices <= 0 || stacks < 1 {
        return;
    }
    let z_step = height / stacks as f32;
    let (sint, cost) = circle_table(-slices, false);
    let (n, sl, st) = (slices as usize, slices as u16, stacks as u16);
    let mut a = Arrays::default();
    let mut z = 0f32;
    a.vertices.push([0.0, 0.0, 0.0]);
    a.normals.push([0.0, 0.0, -1.0]);
    for j in 0..n {
        a.vertices.push([cost[j] * radius, sint[j] * radius, z]);
        a.normals.push([0.0, 0.0, -1.0]);
    }
    for _ in 0..stacks + 1 {
        for j in 0..n {
            a.vertices.push([cost[j] * radius, sint[j] * radius, z]);
            a.normals.push([cost[j], sint[j], 0.0]);
        }
        z += z_step;
    }
    z -= z_step;
    for j in 0..n {
        a.vertices.push([cost[j] * radius, sint[j] * radius, z]);
        a.normals.push([0.0, 0.0, 1.0]);
    }
    a.vertices.push([0.0, 0.0, height]);
    a.normals.push([0.0, 0.0, 1.0]);
    let n_vert = a.vertices.len() as u16;
    if wire {
        let mut stack_idx = Vec::new();
        for i in 0..st + 1 {
            let offset = 1 + (i + 1) * sl;
            stack_idx.extend((0..sl).map(|j| offset + j));
        }
        let mut slice_idx = Vec::new();
        for i in 0..sl {
            let offset = 1 + i;
            slice_idx.extend([offset + sl, offset + (st + 1) * sl]);
        }
        a.draw_wire(
            s,
            Some(&slice_idx),
            1,
            n * 2,
            mode::LINES,
            Some(&stack_idx),
            stacks as usize + 1,
            n,
        );
    } else {
        let mut idx: Vec<u16> = Vec::new();
        for j in 0..sl {
            idx.extend([0, j + 1]);
        }
        idx.extend([0, 1]);
        for i in 0..st {
            let offset = 1 + (i + 1) * sl;
            for j in 0..sl {
                idx.extend([offset + j, offset + j + sl]);
            }
            idx.extend([offset, offset + sl]);
        }
        let offset = 1 + (st + 2) * sl;
        for j in 0..sl {
            idx.extend([offset + j, n_vert - 1]);
        }
        idx.extend([offset, n_vert - 1]);
        a.draw_solid(s, Some(&idx), stacks as usize + 2);
    }
}

/// `glutSolidTorus` / `glutWireTorus`: around the z axis, `rings` around it, `sides` around
/// the tube.
pub fn torus<S: Sink>(s: &mut S, inner: f64, outer: f64, sides: i32, rings: i32, wire: bool) {
    let (iradius, oradius) = (inner as f32, outer as f32);
    if sides < 2 || rings < 2 {
        return;
    }
    let (spsi, cpsi) = circle_table(rings, false);
    let (sphi, cphi) = circle_table(-sides, false);
    let (ns, nr) = (sides as usize, rings as usize);
    let mut a = Arrays::default();
    for j in 0..nr {
        for i in 0..ns {
            a.vertices.push([
                cpsi[j] * (oradius + cphi[i] * iradius),
                spsi[j] * (oradius + cphi[i] * iradius),
                sphi[i] * iradius,
            ]);
            a.normals
                .push([cpsi[j] * cphi[i], spsi[j] * cphi[i], sphi[i]]);
        }
    }
    let (ns16, nr16) = (sides as u16, rings as u16);
    if wire {
        let mut ring_idx = Vec::new();
        for j in 0..nr16 {
            ring_idx.extend((0..ns16).map(|i| j * ns16 + i));
        }
        let mut side_idx = Vec::new();
        for i in 0..ns16 {
            side_idx.extend((0..nr16).map(|j| j * ns16 + i));
        }
        a.draw_wire(
            s,
            Some(&ring_idx),
            nr,
            ns,
            mode::LINE_LOOP,
            Some(&side_idx),
            ns,
            nr,
        );
    } else {
        let mut idx: Vec<u16> = Vec::new();
        for i in 0..ns16 {
            let ioff: i32 = if i == ns16 - 1 { -(i as i32) } else { 1 };
            for j in 0..nr16 {
                let offset = j * ns16 + i;
                idx.extend([offset, (offset as i32 + ioff) as u16]);
            }
            idx.extend([i, (i as i32 + ioff) as u16]);
        }
        a.draw_solid(s, Some(&idx), ns);
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::glu::mesh_check::{misoriented, normal_error, unmatched_edges};
    use crate::glu::sink::Recorder;

    fn record(f: impl FnOnce(&mut Recorder)) -> Recorder {
        let mut r = Recorder::new();
        f(&mut r);
        r
    }

    fn all(r: &Recorder) -> impl Iterator<Item = crate::glu::sink::RecordedVertex> + '_ {
        r.prims.iter().flat_map(|p| p.vertices.iter().copied())
    }

    #[test]
    fn circle_table_closes_the_loop() {
        let (s, c) = circle_table(-8, false);
        assert_eq!(s.len(), 9);
        assert_eq!((s[8], c[8]), (s[0], c[0]));
        assert!(s[2] < -0.99, "negative n runs clockwise");
        let (s, c) = circle_table(4, true);
        assert_eq!((s[4], c[4]), (0.0, -1.0));
    }

    #[test]
    fn solid_sphere_strips() {
        let r = record(|r| sphere(r, 2.0, 12, 7, false));
        assert_eq!(r.prims.len(), 7);
        assert!(r
            .prims
            .iter()
            .all(|p| p.mode == mode::TRIANGLE_STRIP && p.vertices.len() == 26));
        let t = r.triangles();
        assert_eq!(unmatched_edges(&t), 0);
        assert_eq!(misoriented(&t), 0);
        assert!(normal_error(all(&r)) < 1e-6);
        assert!(all(&r).all(|v| (crate::glu::sink::vec3::len(v.position) - 2.0).abs() < 1e-5));
    }

    #[test]
    fn wire_sphere_lines() {
        let r = record(|r| sphere(r, 1.0, 10, 6, true));
        let strips = r
            .prims
            .iter()
            .filter(|p| p.mode == mode::LINE_STRIP)
            .count();
        let loops = r.prims.iter().filter(|p| p.mode == mode::LINE_LOOP).count();
        assert_eq!((strips, loops), (10, 5));
        assert!(r
            .prims
            .iter()
            .all(|p| p.mode != mode::LINE_STRIP || p.vertices.len() == 7));
    }

    #[test]
    fn solid_cone_is_closed() {
        let r = record(|r| cone(r, 1.0, 2.0, 14, 3, false));
        assert_eq!(r.prims.len(), 4);
        let t = r.triangles();
        assert_eq!(misoriented(&t), 0);
        assert_eq!(unmatched_edges(&t), 0);
        assert!(normal_error(all(&r)) < 1e-6);
        let r = record(|r| cone(r, 1.0, 2.0, 14, 3, true));
        assert_eq!(r.prims[0].mode, mode::LINES);
        assert_eq!(r.prims[0].vertices.len(), 28);
        assert_eq!(r.prims.len(), 1 + 3);
    }

    #[test]
    fn solid_cylinder_is_closed() {
        let r = record(|r| cylinder(r, 0.5, 1.5, 9, 2, false));
        assert_eq!(r.prims.len(), 4);
        let t = r.triangles();
        assert_eq!(misoriented(&t), 0);
        assert_eq!(unmatched_edges(&t), 0);
    }

    #[test]
    fn solid_torus_is_closed_and_outward() {
        let r = record(|r| torus(r, 0.3, 1.0, 8, 12, false));
        assert_eq!(r.prims.len(), 8);
        assert!(r.prims.iter().all(|p| p.vertices.len() == 26));
        let t = r.triangles();
        assert_eq!(unmatched_edges(&t), 0);
        assert_eq!(misoriented(&t), 0);
        assert!(normal_error(all(&r)) < 1e-6);
        let r = record(|r| torus(r, 0.3, 1.0, 8, 12, true));
        assert_eq!(r.prims.len(), 12 + 8);
        assert!(r.prims.iter().all(|p| p.mode == mode::LINE_LOOP));
    }

    #[test]
    fn degenerate_arguments_draw_nothing() {
        assert!(record(|r| sphere(r, 1.0, 0, 5, false)).prims.is_empty());
        assert!(record(|r| sphere(r, 1.0, 5, 1, false)).prims.is_empty());
        assert!(record(|r| cone(r, 1.0, 1.0, 5, 0, false)).prims.is_empty());
        assert!(record(|r| torus(r, 1.0, 1.0, 1, 5, false)).prims.is_empty());
    }
}
