//! Tessellator tests: winding rules, holes, nesting, combine vertices, boundary output, edge
//! flags, degenerate input, the definition state machine, and a randomized coverage check
//! against a point-in-polygon winding count.

use super::*;

/// Builds contours from 2D points (z = 0), numbering vertices consecutively.
fn polygon(contours: &[&[[f64; 2]]]) -> Vec<Vec<InputVertex>> {
    let mut id = 0;
    contours
        .iter()
        .map(|c| {
            c.iter()
                .map(|p| {
                    id += 1;
                    InputVertex {
                        coords: [p[0], p[1], 0.0],
                        id: id - 1,
                    }
                })
                .collect()
        })
        .collect()
}

fn opts(rule: WindingRule) -> Options {
    Options {
        rule,
        boundary_only: false,
        normal: [0.0; 3],
    }
}

fn position(contours: &[Vec<InputVertex>], out: &Output, v: VRef) -> [f64; 3] {
    match v {
        VRef::Input(id) => {
            contours
                .iter()
                .flatten()
                .find(|x| x.id == id)
                .unwrap()
                .coords
        }
        VRef::New(k) => out.new_vertices[k].coords,
    }
}

/// The triangles of `out` as xy-coordinate triples.
fn triangles(contours: &[Vec<InputVertex>], out: &Output) -> Vec<[[f64; 2]; 3]> {
    let mut tris = Vec::new();
    for p in &out.primitives {
        assert_eq!(p.mode, GL_TRIANGLES);
        assert_eq!(p.vertices.len() % 3, 0);
        for t in p.vertices.chunks(3) {
            let q = |i: usize| {
                let c = position(contours, out, t[i].0);
                [c[0], c[1]]
            };
            tris.push([q(0), q(1), q(2)]);
        }
    }
    tris
}

/// Twice the signed area of triangle (a, b, c) in input coordinates.
fn orient2(a: [f64; 2], b: [f64; 2], c: [f64; 2]) -> f64 {
    (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0])
}

fn signed_area(t: &[[f64; 2]; 3]) -> f64 {
    0.5 * orient2(t[0], t[1], t[2])
}

/// Total signed area (z-up) of the output triangles, checking they all face +z or all -z.
fn area(contours: &[Vec<InputVertex>], out: &Output) -> f64 {
    let tris = triangles(contours, out);
    let a: Vec<f64> = tris.iter().map(signed_area).collect();
    assert!(
        a.iter().all(|&x| x > 0.0) || a.iter().all(|&x| x < 0.0),
        "mixed orientations: {a:?}"
    );
    a.iter().sum()
}

fn close(a: f64, b: f64) -> bool {
    (a - b).abs() <= 1e-9 * (1.0 + b.abs())
}

fn star() -> Vec<[f64; 2]> {
    (0..5)
        .map(|k| {
            let a = (90.0 + 144.0 * k as f64).to_radians();
            [a.cos(), a.sin()]
        })
        .collect()
}

#[test]
fn star_under_every_rule() {
    let c = polygon(&[&star()]);
    let r = (3.0 - 5f64.sqrt()) / 2.0; // inner radius of the pentagram
    let s36 = 36f64.to_radians().sin();
    let whole = 5.0 * r * s36; // 10 triangles (centre, outer, inner)
    let pentagon = 2.5 * r * r * 72f64.to_radians().sin();
    let expect = [
        (WindingRule::Odd, whole - pentagon),
        (WindingRule::NonZero, whole),
        (WindingRule::Positive, whole),
        (WindingRule::Negative, 0.0),
        (WindingRule::AbsGeqTwo, pentagon),
    ];
    for (rule, a) in expect {
        let out = tessellate(&c, &opts(rule));
        assert!(close(area(&c, &out), a), "{rule:?}: {}", area(&c, &out));
        // The 5 crossings, each combined from the 4 ends of the crossing edges.
        assert_eq!(out.new_vertices.len(), 5, "{rule:?}");
        for v in &out.new_vertices {
            let sum: f32 = v.weights.iter().sum();
            assert!((sum - 1.0).abs() < 1e-6);
            assert!(v.weights.iter().all(|&w| w > 0.0 && w < 0.5));
            assert!(close(v.coords[0].hypot(v.coords[1]), r));
            let mut ids = v.sources;
            ids.sort_unstable();
            assert!(ids.windows(2).all(|w| w[0] != w[1]) && ids[3] < 5);
        }
    }
}

#[test]
fn star_reversed_normal_swaps_signs() {
    let c = polygon(&[&star()]);
    let mut o = opts(WindingRule::Negative);
    o.normal = [0.0, 0.0, -1.0];
    let out = tessellate(&c, &o);
    // Seen from -z the star winds clockwise: winding -1 / -2, all interior under NEGATIVE,
    // and the output is counter-clockwise seen from -z.
    let a = area(&c, &out);
    assert!(a < 0.0);
    let r = (3.0 - 5f64.sqrt()) / 2.0;
    assert!(close(-a, 5.0 * r * 36f64.to_radians().sin()));
    o.rule = WindingRule::Positive;
    assert!(tessellate(&c, &o).primitives.is_empty());
}

const OUTER: [[f64; 2]; 4] = [[0.0, 0.0], [4.0, 0.0], [4.0, 4.0], [0.0, 4.0]];
const HOLE_CW: [[f64; 2]; 4] = [[1.0, 1.0], [1.0, 3.0], [3.0, 3.0], [3.0, 1.0]];

#[test]
fn square_with_hole() {
    let c = polygon(&[&OUTER, &HOLE_CW]);
    for rule in [
        WindingRule::Odd,
        WindingRule::NonZero,
        WindingRule::Positive,
    ] {
        let out = tessellate(&c, &opts(rule));
        assert!(close(area(&c, &out), 12.0), "{rule:?}");
        assert!(out.new_vertices.is_empty());
    }
    assert!(tessellate(&c, &opts(WindingRule::AbsGeqTwo))
        .primitives
        .is_empty());
    // The hole given counter-clockwise: winding 2 inside it.
    let ccw: Vec<[f64; 2]> = HOLE_CW.iter().rev().copied().collect();
    let c = polygon(&[&OUTER, &ccw]);
    for (rule, a) in [
        (WindingRule::Odd, 12.0),
        (WindingRule::NonZero, 16.0),
        (WindingRule::Positive, 16.0),
        (WindingRule::AbsGeqTwo, 4.0),
    ] {
        assert!(close(area(&c, &tessellate(&c, &opts(rule))), a), "{rule:?}");
    }
}

#[test]
fn nested_contours_windings() {
    let sq = |h: f64| [[-h, -h], [h, -h], [h, h], [-h, h]];
    let (a, b, d) = (sq(3.0), sq(2.0), sq(1.0));
    let c = polygon(&[&a, &b, &d]);
    for (rule, expect) in [
        (WindingRule::Odd, 36.0 - 16.0 + 4.0),
        (WindingRule::NonZero, 36.0),
        (WindingRule::Positive, 36.0),
        (WindingRule::AbsGeqTwo, 16.0),
    ] {
        assert!(
            close(area(&c, &tessellate(&c, &opts(rule))), expect),
            "{rule:?}"
        );
    }
    // Viewed along -z the windings are -1, -2, -3.
    let mut o = opts(WindingRule::Negative);
    o.normal = [0.0, 0.0, -1.0];
    assert!(close(area(&c, &tessellate(&c, &o)), -36.0));
    o.rule = WindingRule::AbsGeqTwo;
    assert!(close(area(&c, &tessellate(&c, &o)), -16.0));
}

#[test]
fn boundary_only_gives_oriented_loops() {
    let c = polygon(&[&OUTER, &HOLE_CW]);
    let mut o = opts(WindingRule::Odd);
    o.boundary_only = true;
    let out = tessellate(&c, &o);
    assert_eq!(out.primitives.len(), 2);
    let mut areas: Vec<f64> = out
        .primitives
        .iter()
        .map(|p| {
            assert_eq!(p.mode, GL_LINE_LOOP);
            let pts: Vec<[f64; 3]> = p.vertices.iter().map(|v| position(&c, &out, v.0)).collect();
            (0..pts.len())
                .map(|i| {
                    let (a, b) = (pts[i], pts[(i + 1) % pts.len()]);
                    0.5 * (a[0] * b[1] - b[0] * a[1])
                })
                .sum()
        })
        .collect();
    areas.sort_by(f64::total_cmp);
    assert_eq!(areas, vec![-4.0, 16.0]);

    // Two squares sharing an edge merge into one loop; the shared edge disappears.
    let left = [[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]];
    let right = [[1.0, 0.0], [2.0, 0.0], [2.0, 1.0], [1.0, 1.0]];
    let c = polygon(&[&left, &right]);
    o.rule = WindingRule::NonZero;
    let out = tessellate(&c, &o);
    assert_eq!(out.primitives.len(), 1);
    assert_eq!(out.primitives[0].vertices.len(), 6);
}

#[test]
fn edge_flags_trace_the_boundary() {
    let c = polygon(&[&OUTER, &HOLE_CW]);
    let out = tessellate(&c, &opts(WindingRule::Odd));
    let p = &out.primitives[0];
    let mut flagged = 0.0;
    let mut unflagged = 0;
    for t in p.vertices.chunks(3) {
        for i in 0..3 {
            let a = position(&c, &out, t[i].0);
            let b = position(&c, &out, t[(i + 1) % 3].0);
            if t[i].1 {
                flagged += (a[0] - b[0]).hypot(a[1] - b[1]);
            } else {
                unflagged += 1;
            }
        }
    }
    assert!(close(flagged, 16.0 + 8.0), "{flagged}");
    // Every diagonal is shared by two triangles.
    assert_eq!(unflagged % 2, 0);
    assert_eq!(p.vertices.len() / 3, 8); // 8 vertices, 2 boundary cycles: n + 2h - 2
}

#[test]
fn bow_tie_combine_weights() {
    let c = polygon(&[&[[0.0, 0.0], [2.0, 2.0], [2.0, 0.0], [0.0, 2.0]]]);
    let out = tessellate(&c, &opts(WindingRule::Odd));
    assert_eq!(out.new_vertices.len(), 1);
    let v = out.new_vertices[0];
    assert_eq!(v.coords, [1.0, 1.0, 0.0]);
    assert_eq!(v.weights, [0.25; 4]);
    let mut s = v.sources;
    s.sort_unstable();
    assert_eq!(s, [0, 1, 2, 3]);
    let tris = triangles(&c, &out);
    let total: f64 = tris.iter().map(|t| signed_area(t).abs()).sum();
    assert!(close(total, 2.0));
    // The lobes wind in opposite senses: one is positive, whichever the normal picked.
    let pos = tessellate(&c, &opts(WindingRule::Positive));
    let neg = tessellate(&c, &opts(WindingRule::Negative));
    let a = |o: &Output| {
        triangles(&c, o)
            .iter()
            .map(|t| signed_area(t).abs())
            .sum::<f64>()
    };
    assert!(close(a(&pos), 1.0) && close(a(&neg), 1.0));
}

#[test]
fn concave_polygon() {
    // A comb: concave with several reflex corners, area 5*1 + 5*... computed by shoelace.
    let comb = [
        [0.0, 0.0],
        [5.0, 0.0],
        [5.0, 3.0],
        [4.0, 3.0],
        [4.0, 1.0],
        [3.0, 1.0],
        [3.0, 3.0],
        [2.0, 3.0],
        [2.0, 1.0],
        [1.0, 1.0],
        [1.0, 3.0],
        [0.0, 3.0],
    ];
    let c = polygon(&[&comb]);
    let out = tessellate(&c, &opts(WindingRule::Odd));
    assert!(close(area(&c, &out), 5.0 + 3.0 * 2.0));
    assert_eq!(triangles(&c, &out).len(), comb.len() - 2);
}

#[test]
fn shared_edges_and_touching_vertex() {
    // Two squares with a common edge, and a triangle whose tip touches the bottom edge.
    let left = [[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]];
    let right = [[1.0, 0.0], [2.0, 0.0], [2.0, 1.0], [1.0, 1.0]];
    let c = polygon(&[&left, &right]);
    assert!(close(
        area(&c, &tessellate(&c, &opts(WindingRule::NonZero))),
        2.0
    ));
    // Under ODD, overlapping copies cancel.
    let c = polygon(&[&left, &left]);
    assert!(tessellate(&c, &opts(WindingRule::Odd))
        .primitives
        .is_empty());
    let c = polygon(&[&OUTER, &[[2.0, 0.0], [3.0, 2.0], [1.0, 2.0]]]);
    assert!(close(
        area(&c, &tessellate(&c, &opts(WindingRule::Odd))),
        16.0 - 2.0
    ));
    assert!(tessellate(&c, &opts(WindingRule::Odd))
        .new_vertices
        .is_empty());
}

#[test]
fn degenerate_input_does_not_panic() {
    let cases: Vec<Vec<Vec<[f64; 2]>>> = vec![
        vec![],
        vec![vec![]],
        vec![vec![[1.0, 1.0]]],
        vec![vec![[0.0, 0.0], [1.0, 1.0]]],
        vec![vec![[0.0, 0.0], [1.0, 1.0], [2.0, 2.0], [3.0, 3.0]]],
        vec![vec![[2.0, 2.0]; 5]],
        vec![vec![[0.0, 0.0], [1.0, 0.0], [2.0, 0.0], [1.0, 0.0]]],
    ];
    for case in &cases {
        let refs: Vec<&[[f64; 2]]> = case.iter().map(|c| c.as_slice()).collect();
        let c = polygon(&refs);
        for rule in [
            WindingRule::Odd,
            WindingRule::NonZero,
            WindingRule::AbsGeqTwo,
        ] {
            for boundary_only in [false, true] {
                let mut o = opts(rule);
                o.boundary_only = boundary_only;
                let out = tessellate(&c, &o);
                assert!(out.primitives.is_empty(), "{case:?}");
            }
        }
    }
    // Repeated and collinear vertices inside an otherwise normal square.
    let sq = [
        [0.0, 0.0],
        [0.0, 0.0],
        [1.0, 0.0],
        [2.0, 0.0],
        [2.0, 0.0],
        [2.0, 2.0],
        [1.0, 2.0],
        [0.0, 2.0],
        [0.0, 0.0],
    ];
    let c = polygon(&[&sq]);
    let out = tessellate(&c, &opts(WindingRule::Odd));
    assert!(close(area(&c, &out), 4.0));
    assert!(out.new_vertices.is_empty());
}

#[test]
fn non_planar_orientation_and_other_planes() {
    // A square in the x = 0 plane, counter-clockwise seen from +x.
    let c = vec![[
        [0.0, 0.0, 0.0],
        [0.0, 1.0, 0.0],
        [0.0, 1.0, 1.0],
        [0.0, 0.0, 1.0],
    ]
    .iter()
    .enumerate()
    .map(|(id, &coords)| InputVertex { coords, id })
    .collect::<Vec<_>>()];
    let out = tessellate(&c, &opts(WindingRule::Odd));
    let p = &out.primitives[0];
    let mut total = 0.0;
    for t in p.vertices.chunks(3) {
        let q: Vec<[f64; 3]> = t.iter().map(|v| position(&c, &out, v.0)).collect();
        // x component of the cross product: the triangles face +x.
        let (u, w) = (
            [q[1][1] - q[0][1], q[1][2] - q[0][2]],
            [q[2][1] - q[0][1], q[2][2] - q[0][2]],
        );
        let nx = u[0] * w[1] - u[1] * w[0];
        assert!(nx > 0.0);
        total += 0.5 * nx;
    }
    assert!(close(total, 1.0));
}

#[test]
fn state_machine_reports_and_recovers() {
    let mut t = Tessellator::default();
    t.vertex([0.0, 0.0, 0.0]);
    assert_eq!(
        t.take_errors(),
        vec![
            GLU_TESS_MISSING_BEGIN_POLYGON,
            GLU_TESS_MISSING_BEGIN_CONTOUR
        ]
    );
    t.vertex([1.0, 0.0, 0.0]);
    t.vertex([0.0, 1.0, 0.0]);
    let out = t.end_polygon();
    assert_eq!(t.take_errors(), vec![GLU_TESS_MISSING_END_CONTOUR]);
    assert_eq!(out.primitives.len(), 1);
    assert_eq!(t.state(), State::Dormant);

    t.begin_polygon();
    t.begin_contour();
    t.vertex([0.0, 0.0, 0.0]);
    t.begin_polygon(); // abandons the unfinished polygon
    assert_eq!(
        t.take_errors(),
        vec![GLU_TESS_MISSING_END_CONTOUR, GLU_TESS_MISSING_END_POLYGON]
    );
    assert_eq!(t.state(), State::InPolygon);
    t.end_contour();
    assert_eq!(t.take_errors(), vec![GLU_TESS_MISSING_BEGIN_CONTOUR]);
    t.end_polygon();
    t.end_polygon();
    assert_eq!(t.take_errors(), vec![GLU_TESS_MISSING_BEGIN_POLYGON]);

    t.begin_polygon();
    t.begin_contour();
    t.vertex([1e200, 0.0, 0.0]);
    assert_eq!(t.take_errors(), vec![GLU_TESS_COORD_TOO_LARGE]);
    t.abandon();
    assert_eq!(
        t.take_errors(),
        vec![GLU_TESS_MISSING_END_CONTOUR, GLU_TESS_MISSING_END_POLYGON]
    );
}

#[test]
fn properties() {
    let mut t = Tessellator::default();
    assert_eq!(
        t.get_property(GLU_TESS_WINDING_RULE),
        GLU_TESS_WINDING_ODD as f64
    );
    assert_eq!(t.get_property(GLU_TESS_BOUNDARY_ONLY), 0.0);
    assert_eq!(t.get_property(GLU_TESS_TOLERANCE), 0.0);
    t.set_property(GLU_TESS_WINDING_RULE, GLU_TESS_WINDING_ABS_GEQ_TWO as f64);
    t.set_property(GLU_TESS_BOUNDARY_ONLY, 1.0);
    t.set_property(GLU_TESS_TOLERANCE, 0.25);
    assert!(t.take_errors().is_empty());
    assert_eq!(t.rule, WindingRule::AbsGeqTwo);
    assert_eq!(t.get_property(GLU_TESS_BOUNDARY_ONLY), 1.0);
    assert_eq!(t.get_property(GLU_TESS_TOLERANCE), 0.25);
    t.set_property(GLU_TESS_WINDING_RULE, 5.0);
    t.set_property(GLU_TESS_WINDING_RULE, GLU_TESS_WINDING_ODD as f64 + 0.5);
    t.set_property(GLU_TESS_TOLERANCE, 2.0);
    t.set_property(12345, 0.0);
    assert_eq!(t.get_property(12345), 0.0);
    assert_eq!(
        t.take_errors(),
        vec![
            GLU_INVALID_VALUE,
            GLU_INVALID_VALUE,
            GLU_INVALID_VALUE,
            GLU_INVALID_ENUM,
            GLU_INVALID_ENUM
        ]
    );
    assert_eq!(t.rule, WindingRule::AbsGeqTwo);
    assert_eq!(t.tolerance, 0.25);
}

/// A small deterministic generator (64-bit LCG).
struct Lcg(u64);
impl Lcg {
    fn next(&mut self) -> f64 {
        self.0 = self
            .0
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        (self.0 >> 11) as f64 / (1u64 << 53) as f64
    }
}

/// Winding number of point `p` with respect to the contours (crossing count).
fn winding_at(contours: &[Vec<[f64; 2]>], p: [f64; 2]) -> i32 {
    let mut w = 0;
    for c in contours {
        for i in 0..c.len() {
            let (a, b) = (c[i], c[(i + 1) % c.len()]);
            if a[1] <= p[1] && b[1] > p[1] && orient2(a, b, p) > 0.0 {
                w += 1;
            } else if a[1] > p[1] && b[1] <= p[1] && orient2(a, b, p) < 0.0 {
                w -= 1;
            }
        }
    }
    w
}

fn in_triangle(t: &[[f64; 2]; 3], p: [f64; 2]) -> bool {
    let o = [
        orient2(t[0], t[1], p),
        orient2(t[1], t[2], p),
        orient2(t[2], t[0], p),
    ];
    o.iter().all(|&x| x > 0.0) || o.iter().all(|&x| x < 0.0)
}

#[test]
fn random_polygons_cover_exactly_the_interior() {
    let mut rng = Lcg(12345);
    let rules = [
        WindingRule::Odd,
        WindingRule::NonZero,
        WindingRule::Positive,
        WindingRule::Negative,
        WindingRule::AbsGeqTwo,
    ];
    for case in 0..300 {
        let ncontours = 1 + case % 3;
        let pts: Vec<Vec<[f64; 2]>> = (0..ncontours)
            .map(|_| {
                let n = 3 + (rng.next() * 20.0) as usize;
                (0..n)
                    .map(|_| {
                        // Half the cases on a coarse grid: many collinear and shared points.
                        let (x, y) = (rng.next() * 8.0, rng.next() * 8.0);
                        if case % 2 == 0 {
                            [x.floor(), y.floor()]
                        } else {
                            [x, y]
                        }
                    })
                    .collect()
            })
            .collect();
        let refs: Vec<&[[f64; 2]]> = pts.iter().map(|c| c.as_slice()).collect();
        let c = polygon(&refs);
        // Winding numbers are taken about the normal: +z given, or the computed one.
        let computed = geometry::choose_normal(&c, [0.0; 3])[2].signum() as i32;
        for (rule, given) in rules.iter().flat_map(|&r| [(r, true), (r, false)]) {
            let mut o = opts(rule);
            let sign = if given {
                o.normal = [0.0, 0.0, 1.0];
                1
            } else {
                computed
            };
            let out = tessellate(&c, &o);
            let tris = triangles(&c, &out);
            for t in &tris {
                // Triangles are made on the snapped grid: a sliver may come out with a
                // rounding-level negative area in input coordinates.
                assert!(
                    signed_area(t) * sign as f64 > -1e-9,
                    "case {case} {rule:?}: clockwise triangle {}",
                    signed_area(t)
                );
            }
            // The boundary loops enclose the same signed area, and the flagged triangle
            // edges add up to their length.
            o.boundary_only = true;
            let loops = tessellate(&c, &o);
            let (mut loop_area, mut loop_len) = (0.0, 0.0);
            for p in &loops.primitives {
                let q: Vec<[f64; 3]> = p
                    .vertices
                    .iter()
                    .map(|v| position(&c, &loops, v.0))
                    .collect();
                for i in 0..q.len() {
                    let (a, b) = (q[i], q[(i + 1) % q.len()]);
                    loop_area += 0.5 * (a[0] * b[1] - b[0] * a[1]);
                    loop_len += (a[0] - b[0]).hypot(a[1] - b[1]);
                }
            }
            let tri_area: f64 = tris.iter().map(signed_area).sum();
            o.boundary_only = false;
            assert!(
                (loop_area - tri_area).abs() < 1e-9,
                "case {case} {rule:?}: {loop_area} vs {tri_area}"
            );
            let mut flagged = 0.0;
            for p in &out.primitives {
                for t in p.vertices.chunks(3) {
                    for i in 0..3 {
                        if t[i].1 {
                            let a = position(&c, &out, t[i].0);
                            let b = position(&c, &out, t[(i + 1) % 3].0);
                            flagged += (a[0] - b[0]).hypot(a[1] - b[1]);
                        }
                    }
                }
            }
            assert!(
                (flagged - loop_len).abs() < 1e-7,
                "case {case} {rule:?}: {flagged} vs {loop_len}"
            );
            for _ in 0..400 {
                let p = [rng.next() * 8.0, rng.next() * 8.0];
                let inside = rule.inside(sign * winding_at(&pts, p));
                let covered = tris.iter().filter(|t| in_triangle(t, p)).count();
                assert!(
                    covered <= 1,
                    "case {case} {rule:?}: {p:?} covered {covered} times"
                );
                assert_eq!(
                    inside,
                    covered == 1,
                    "case {case} {rule:?}: {p:?} (winding {})\n{pts:?}",
                    winding_at(&pts, p)
                );
            }
        }
    }
}

/// Near-degenerate input: vertices on coarse grids (many collinear edges, shared vertices,
/// overlapping edges, crossings on one line), grids perturbed below the snapping step,
/// regular polygons' vertices, and free points; every rule, checked by sampling.
#[test]
fn degenerate_random_polygons_cover_exactly_the_interior() {
    let mut rng = Lcg(99);
    let rules = [
        WindingRule::Odd,
        WindingRule::NonZero,
        WindingRule::Positive,
        WindingRule::Negative,
        WindingRule::AbsGeqTwo,
    ];
    for case in 0..3000 {
        let kind = case % 6;
        let ncontours = 1 + (rng.next() * 3.0) as usize;
        let pts: Vec<Vec<[f64; 2]>> = (0..ncontours)
            .map(|_| {
                let n = 2 + (rng.next() * 16.0) as usize;
                (0..n)
                    .map(|_| {
                        let (x, y) = (rng.next(), rng.next());
                        let jitter = |rng: &mut Lcg| 1e-12 * (rng.next() - 0.5);
                        match kind {
                            0 => [(x * 3.0).floor(), (y * 3.0).floor()],
                            1 => [
                                (x * 4.0).floor() + jitter(&mut rng),
                                (y * 4.0).floor() + jitter(&mut rng),
                            ],
                            2 => {
                                let a = (x * 8.0).floor() * std::f64::consts::TAU / 8.0;
                                [0.1 * a.cos(), 0.1 * a.sin()]
                            }
                            3 => [(x * 10.0).floor() * 0.1, (y * 10.0).floor() * 0.1],
                            4 => {
                                let a = (x * 12.0).floor() * std::f64::consts::TAU / 12.0;
                                let r = 1.0 + (y * 2.0).floor();
                                [1.5 + r * a.cos(), 1.5 + r * a.sin()]
                            }
                            _ => [x * 3.0, y * 3.0],
                        }
                    })
                    .collect()
            })
            .collect();
        let refs: Vec<&[[f64; 2]]> = pts.iter().map(|c| c.as_slice()).collect();
        let c = polygon(&refs);
        for rule in rules {
            let mut o = opts(rule);
            o.normal = [0.0, 0.0, 1.0];
            let tris = triangles(&c, &tessellate(&c, &o));
            o.boundary_only = true;
            let _ = tessellate(&c, &o);
            for _ in 0..20 {
                let p = [rng.next() * 4.0 - 0.5, rng.next() * 4.0 - 0.5];
                let inside = rule.inside(winding_at(&pts, p));
                let covered = tris.iter().filter(|t| in_triangle(t, p)).count();
                assert!(
                    covered <= 1 && inside == (covered == 1),
                    "case {case} {rule:?}: {p:?} covered {covered} times, inside {inside}\n{pts:?}"
                );
            }
        }
    }
}
