//! GLUT's polyhedra (GLUT 3 specification section 11; freeglut 3.x geometry): cube,
//! tetrahedron, octahedron, dodecahedron, icosahedron, rhombic dodecahedron and the
//! Sierpinski sponge. Vertex coordinates, face normals and face vertex order are freeglut's
//! (public numeric data); solids with quad or pentagon faces are split into triangles the
//! way freeglut splits them ((0,1,2),(0,2,3) and (0,1,2),(0,2,4),(4,2,3)), wire frames are
//! one line loop per face.

// The tables reproduce freeglut's published decimal values digit for digit, so that they
// round to the same f32 values.
#![allow(clippy::excessive_precision)]

use super::arrays::Arrays;
use crate::glu::sink::{mode, Sink};

/// A polyhedron as freeglut tabulates it: vertices, one normal per face, and the vertex
/// indices of each face (counter-clockwise seen from outside).
pub struct Polyhedron {
    pub vertices: &'static [[f32; 3]],
    pub normals: &'static [[f32; 3]],
    pub faces: &'static [u8],
    pub edges_per_face: usize,
}

pub const CUBE: Polyhedron = Polyhedron {
    vertices: &[
        [0.5, 0.5, 0.5],
        [-0.5, 0.5, 0.5],
        [-0.5, -0.5, 0.5],
        [0.5, -0.5, 0.5],
        [0.5, -0.5, -0.5],
        [0.5, 0.5, -0.5],
        [-0.5, 0.5, -0.5],
        [-0.5, -0.5, -0.5],
    ],
    normals: &[
        [0.0, 0.0, 1.0],
        [1.0, 0.0, 0.0],
        [0.0, 1.0, 0.0],
        [-1.0, 0.0, 0.0],
        [0.0, -1.0, 0.0],
        [0.0, 0.0, -1.0],
    ],
    faces: &[
        0, 1, 2, 3, 0, 3, 4, 5, 0, 5, 6, 1, 1, 6, 7, 2, 7, 4, 3, 2, 4, 7, 6, 5,
    ],
    edges_per_face: 4,
};

const PHI: f32 = 1.61803398875;
const IPHI: f32 = 0.61803398875;
const D_A: f32 = 0.525731112119;
const D_B: f32 = 0.850650808354;

pub const DODECAHEDRON: Polyhedron = Polyhedron {
    vertices: &[
        [0.0, PHI, IPHI],
        [-1.0, 1.0, 1.0],
        [-IPHI, 0.0, PHI],
        [IPHI, 0.0, PHI],
        [1.0, 1.0, 1.0],
        [0.0, PHI, -IPHI],
        [1.0, 1.0, -1.0],
        [IPHI, 0.0, -PHI],
        [-IPHI, 0.0, -PHI],
        [-1.0, 1.0, -1.0],
        [0.0, -PHI, IPHI],
        [1.0, -1.0, 1.0],
        [-1.0, -1.0, 1.0],
        [0.0, -PHI, -IPHI],
        [-1.0, -1.0, -1.0],
        [1.0, -1.0, -1.0],
        [PHI, -IPHI, 0.0],
        [PHI, IPHI, 0.0],
        [-PHI, IPHI, 0.0],
        [-PHI, -IPHI, 0.0],
    ],
    normals: &[
        [0.0, D_A, D_B],
        [0.0, D_A, -D_B],
        [0.0, -D_A, D_B],
        [0.0, -D_A, -D_B],
        [D_B, 0.0, D_A],
        [-D_B, 0.0, D_A],
        [D_B, 0.0, -D_A],
        [-D_B, 0.0, -D_A],
        [D_A, D_B, 0.0],
        [D_A, -D_B, 0.0],
        [-D_A, D_B, 0.0],
        [-D_A, -D_B, 0.0],
    ],
    faces: &[
        0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 3, 2, 12, 13, 14, 8, 7, 15, 3, 11, 16, 17, 4, 2, 1,
        18, 19, 12, 7, 6, 17, 16, 15, 8, 14, 19, 18, 9, 17, 6, 5, 0, 4, 16, 11, 10, 13, 15, 18, 1,
        0, 5, 9, 19, 14, 13, 10, 12,
    ],
    edges_per_face: 5,
};

pub const ICOSAHEDRON: Polyhedron = Polyhedron {
    vertices: &[
        [1.0, 0.0, 0.0],
        [0.447213595500, 0.894427191000, 0.0],
        [0.447213595500, 0.276393202252, 0.850650808354],
        [0.447213595500, -0.723606797748, 0.525731112119],
        [0.447213595500, -0.723606797748, -0.525731112119],
        [0.447213595500, 0.276393202252, -0.850650808354],
        [-0.447213595500, -0.894427191000, 0.0],
        [-0.447213595500, -0.276393202252, 0.850650808354],
        [-0.447213595500, 0.723606797748, 0.525731112119],
        [-0.447213595500, 0.723606797748, -0.525731112119],
        [-0.447213595500, -0.276393202252, -0.850650808354],
        [-1.0, 0.0, 0.0],
    ],
    normals: &[
        [0.760845213037948, 0.470228201835026, 0.341640786498800],
        [0.760845213036861, -0.179611190632978, 0.552786404500000],
        [0.760845213033849, -0.581234022404097, 0.0],
        [0.760845213036861, -0.179611190632978, -0.552786404500000],
        [0.760845213037948, 0.470228201835026, -0.341640786498800],
        [0.179611190628666, 0.760845213037948, 0.552786404498399],
        [0.179611190634277, -0.290617011204044, 0.894427191000000],
        [0.179611190633958, -0.940456403667806, 0.0],
        [0.179611190634278, -0.290617011204044, -0.894427191000000],
        [0.179611190628666, 0.760845213037948, -0.552786404498399],
        [-0.179611190633958, 0.940456403667806, 0.0],
        [-0.179611190634277, 0.290617011204044, 0.894427191000000],
        [-0.179611190628666, -0.760845213037948, 0.552786404498399],
        [-0.179611190628666, -0.760845213037948, -0.552786404498399],
        [-0.179611190634277, 0.290617011204044, -0.894427191000000],
        [-0.760845213036861, 0.179611190632978, -0.552786404500000],
        [-0.760845213033849, 0.581234022404097, 0.0],
        [-0.760845213036861, 0.179611190632978, 0.552786404500000],
        [-0.760845213037948, -0.470228201835026, 0.341640786498800],
        [-0.760845213037948, -0.470228201835026, -0.341640786498800],
    ],
    faces: &[
        0, 1, 2, 0, 2, 3, 0, 3, 4, 0, 4, 5, 0, 5, 1, 1, 8, 2, 2, 7, 3, 3, 6, 4, 4, 10, 5, 5, 9, 1,
        1, 9, 8, 2, 8, 7, 3, 7, 6, 4, 6, 10, 5, 10, 9, 11, 9, 10, 11, 8, 9, 11, 7, 8, 11, 6, 7, 11,
        10, 6,
    ],
    edges_per_face: 3,
};

const S3: f32 = 0.577350269189; // sqrt(1/3)

pub const OCTAHEDRON: Polyhedron = Polyhedron {
    vertices: &[
        [1.0, 0.0, 0.0],
        [0.0, 1.0, 0.0],
        [0.0, 0.0, 1.0],
        [-1.0, 0.0, 0.0],
        [0.0, -1.0, 0.0],
        [0.0, 0.0, -1.0],
    ],
    normals: &[
        [S3, S3, S3],
        [S3, S3, -S3],
        [S3, -S3, S3],
        [S3, -S3, -S3],
        [-S3, S3, S3],
        [-S3, S3, -S3],
        [-S3, -S3, S3],
        [-S3, -S3, -S3],
    ],
    faces: &[
        0, 1, 2, 0, 5, 1, 0, 2, 4, 0, 4, 5, 3, 2, 1, 3, 1, 5, 3, 4, 2, 3, 5, 4,
    ],
    edges_per_face: 3,
};

/// freeglut's 0.707106781187, which is 1/sqrt(2) in f32.
const R7: f32 = std::f32::consts::FRAC_1_SQRT_2;
const R35: f32 = 0.353553390594;

pub const RHOMBIC_DODECAHEDRON: Polyhedron = Polyhedron {
    vertices: &[
        [0.0, 0.0, 1.0],
        [R7, 0.0, 0.5],
        [0.0, R7, 0.5],
        [-R7, 0.0, 0.5],
        [0.0, -R7, 0.5],
        [R7, R7, 0.0],
        [-R7, R7, 0.0],
        [-R7, -R7, 0.0],
        [R7, -R7, 0.0],
        [R7, 0.0, -0.5],
        [0.0, R7, -0.5],
        [-R7, 0.0, -0.5],
        [0.0, -R7, -0.5],
        [0.0, 0.0, -1.0],
    ],
    normals: &[
        [R35, R35, 0.5],
        [-R35, R35, 0.5],
        [-R35, -R35, 0.5],
        [R35, -R35, 0.5],
        [0.0, 1.0, 0.0],
        [-1.0, 0.0, 0.0],
        [0.0, -1.0, 0.0],
        [1.0, 0.0, 0.0],
        [R35, R35, -0.5],
        [-R35, R35, -0.5],
        [-R35, -R35, -0.5],
        [R35, -R35, -0.5],
    ],
    faces: &[
        0, 1, 5, 2, 0, 2, 6, 3, 0, 3, 7, 4, 0, 4, 8, 1, 5, 10, 6, 2, 6, 11, 7, 3, 7, 12, 8, 4, 8,
        9, 5, 1, 5, 9, 13, 10, 6, 10, 13, 11, 7, 11, 13, 12, 8, 12, 13, 9,
    ],
    edges_per_face: 4,
};

const T1: f32 = 0.333333333333;
const T2: f32 = 0.942809041582;
const T3: f32 = 0.471404520791;
const T4: f32 = 0.816496580928;

pub const TETRAHEDRON: Polyhedron = Polyhedron {
    vertices: &[
        [1.0, 0.0, 0.0],
        [-T1, T2, 0.0],
        [-T1, -T3, T4],
        [-T1, -T3, -T4],
    ],
    normals: &[
        [-1.0, 0.0, 0.0],
        [T1, -T2, 0.0],
        [T1, T3, -T4],
        [T1, T3, T4],
    ],
    faces: &[1, 3, 2, 0, 2, 3, 0, 3, 1, 0, 1, 2],
    edges_per_face: 3,
};

impl Polyhedron {
    pub fn num_faces(&self) -> usize {
        self.faces.len() / self.edges_per_face
    }

    /// One vertex+normal pair per face corner, scaled by `scale` and offset by `offset`.
    fn arrays(&self, scale: f32, offset: [f32; 3]) -> Arrays {
        let mut a = Arrays::default();
        for (f, face) in self.faces.chunks_exact(self.edges_per_face).enumerate() {
            for &vi in face {
                let v = self.vertices[vi as usize];
                a.vertices.push(if scale == 1.0 && offset == [0.0; 3] {
                    v
                } else {
                    [
                        offset[0] + scale * v[0],
                        offset[1] + scale * v[1],
                        offset[2] + scale * v[2],
                    ]
                });
                a.normals.push(self.normals[f]);
            }
        }
        a
    }

    /// Triangle indices into [`Self::arrays`] for faces that are not triangles.
    fn triangle_indices(&self) -> Option<Vec<u16>> {
        let split: &[u16] = match self.edges_per_face {
            4 => &[0, 1, 2, 0, 2, 3],
            5 => &[0, 1, 2, 0, 2, 4, 4, 2, 3],
            _ => return None,
        };
        let mut idx = Vec::new();
        for f in 0..self.num_faces() {
            let base = (f * self.edges_per_face) as u16;
            idx.extend(split.iter().map(|k| base + k));
        }
        Some(idx)
    }

    /// Draws the polyhedron solid (triangles) or wire (a line loop per face).
    pub fn draw<S: Sink>(&self, s: &mut S, wire: bool) {
        self.draw_scaled(s, 1.0, wire);
    }

    /// As [`Self::draw`] with every vertex multiplied by `scale` (glutSolidCube's size).
    pub fn draw_scaled<S: Sink>(&self, s: &mut S, scale: f32, wire: bool) {
        let a = if scale == 1.0 {
            self.arrays(1.0, [0.0; 3])
        } else {
            let mut a = self.arrays(1.0, [0.0; 3]);
            for v in a.vertices.iter_mut() {
                *v = [scale * v[0], scale * v[1], scale * v[2]];
            }
            a
        };
        if wire {
            a.draw_wire(
                s,
                None,
                self.num_faces(),
                self.edges_per_face,
                mode::LINE_LOOP,
                None,
                0,
                0,
            );
        } else {
            a.draw_solid(s, self.triangle_indices().as_deref(), 1);
        }
    }
}

/// freeglut's Sierpinski sponge: `4^levels` tetrahedra, recursively halved towards each
/// vertex of the unit tetrahedron.
fn sponge_arrays(levels: i32, offset: [f64; 3], scale: f32, out: &mut Arrays) {
    if levels == 0 {
        let o = [offset[0] as f32, offset[1] as f32, offset[2] as f32];
        let a = TETRAHEDRON.arrays(scale, o);
        out.vertices.extend(a.vertices);
        out.normals.extend(a.normals);
    } else if levels > 0 {
        let scale = scale / 2.0;
        for v in TETRAHEDRON.vertices {
            let local = [
                offset[0] + (scale * v[0]) as f64,
                offset[1] + (scale * v[1]) as f64,
                offset[2] + (scale * v[2]) as f64,
            ];
            sponge_arrays(levels - 1, local, scale, out);
        }
    }
}

/// `glutSolidSierpinskiSponge` / `glutWireSierpinskiSponge`.
pub fn sierpinski_sponge<S: Sink>(
    s: &mut S,
    levels: i32,
    offset: [f64; 3],
    scale: f64,
    wire: bool,
) {
    if levels < 0 {
        return;
    }
    let mut a = Arrays::default();
    sponge_arrays(levels, offset, scale as f32, &mut a);
    if wire {
        let faces = a.vertices.len() / 3;
        a.draw_wire(s, None, faces, 3, mode::LINE_LOOP, None, 0, 0);
    } else {
        a.draw_solid(s, None, 1);
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::glu::mesh_check::{misoriented, normal_error, unmatched_edges};
    use crate::glu::sink::vec3::len;
    use crate::glu::sink::Recorder;

    const ALL: [(&str, &Polyhedron, usize); 6] = [
        ("cube", &CUBE, 12),
        ("tetrahedron", &TETRAHEDRON, 4),
        ("octahedron", &OCTAHEDRON, 8),
        ("dodecahedron", &DODECAHEDRON, 36),
        ("icosahedron", &ICOSAHEDRON, 20),
        ("rhombic dodecahedron", &RHOMBIC_DODECAHEDRON, 24),
    ];

    #[test]
    fn solids_are_closed_outward_with_unit_face_normals() {
        for (name, p, tris) in ALL {
            let mut r = Recorder::new();
            p.draw(&mut r, false);
            assert_eq!(r.prims.len(), 1, "{name}");
            assert_eq!(r.prims[0].mode, mode::TRIANGLES, "{name}");
            let t = r.triangles();
            assert_eq!(t.len(), tris, "{name}");
            assert_eq!(unmatched_edges(&t), 0, "{name}");
            assert_eq!(misoriented(&t), 0, "{name}");
            // freeglut's tabulated icosahedron and rhombic dodecahedron normals are not unit
            // length (0.957 and 0.707); they are reproduced as published.
            let verts = r.prims[0].vertices.iter().copied();
            let tol = match name {
                "icosahedron" => 0.05,
                "rhombic dodecahedron" => 0.3,
                _ => 1e-6,
            };
            assert!(normal_error(verts) < tol, "{name}");
            // Each triangle's normal is its face's normal: all three vertices share it.
            assert!(t
                .iter()
                .all(|t| t[0].normal == t[1].normal && t[1].normal == t[2].normal));
        }
    }

    #[test]
    fn platonic_vertices_lie_on_a_sphere() {
        for (p, radius) in [
            (&TETRAHEDRON, 1.0f32),
            (&OCTAHEDRON, 1.0),
            (&ICOSAHEDRON, 1.0),
            (&DODECAHEDRON, 3f32.sqrt()),
            (&CUBE, 0.75f32.sqrt()),
        ] {
            assert!(p.vertices.iter().all(|v| (len(*v) - radius).abs() < 1e-5));
        }
    }

    #[test]
    fn wire_is_a_loop_per_face_and_cube_scales() {
        let mut r = Recorder::new();
        DODECAHEDRON.draw(&mut r, true);
        assert_eq!(r.prims.len(), 12);
        assert!(r
            .prims
            .iter()
            .all(|p| p.mode == mode::LINE_LOOP && p.vertices.len() == 5));
        let mut r = Recorder::new();
        CUBE.draw_scaled(&mut r, 2.0, false);
        assert!(r.prims[0]
            .vertices
            .iter()
            .all(|v| v.position.iter().all(|c| c.abs() == 1.0)));
        assert_eq!(r.prims[0].vertices.len(), 36);
    }

    #[test]
    fn sponge_has_four_to_the_level_tetrahedra() {
        let mut r = Recorder::new();
        sierpinski_sponge(&mut r, 2, [0.0; 3], 1.0, false);
        assert_eq!(r.vertex_count(), 16 * 12);
        let mut r = Recorder::new();
        sierpinski_sponge(&mut r, 1, [0.0; 3], 1.0, true);
        assert_eq!(r.prims.len(), 16);
        let mut r = Recorder::new();
        sierpinski_sponge(&mut r, -1, [0.0; 3], 1.0, false);
        assert!(r.prims.is_empty());
    }
}
