//! Lighting run later, by whoever draws a queued mesh (section 2.14.1).
//!
//! A batch whose triangles all go into the frame's queued bin
//! (`raster/frame.rs`) as a mesh may leave its vertices unlit: the bin keeps
//! their eye-space positions, normals and current colours with the compiled
//! lighting and the materials of the batch, and [`LightLater::run`] computes
//! their colours just before the bin is drawn — on the queue thread, which in a
//! vertex-bound frame would otherwise wait for the next bin. It is the same
//! routine ([`CompiledLighting::run`]) on the same values as lighting the batch
//! at once, so the colours are bit for bit the same whichever thread computes
//! them and whenever; only the work moves.
//!
//! A bin keeps only the vertices waiting; the lighting routine's working
//! storage (its blocks, the colours of one job, a batch's drawn vertices
//! gathered for [`light_now`]) is kept per thread, grown once.

use super::compiled::{CompiledLighting, Scratch};
use super::{LitColor, Vertices};
use crate::core::light::Materials;
use glam::{Vec3, Vec4};
use std::cell::RefCell;
use std::sync::Arc;

/// One mesh's vertices to light: `len` of them from `start` in the arrays of
/// [`LightLater`], whose colours go to the mesh's vertices `front + i` (and,
/// two-sided, `back + i` for the back face).
#[derive(Clone, Debug)]
struct Job {
    lighting: Arc<CompiledLighting>,
    materials: Materials,
    two_side: bool,
    /// Where the job's current colours start in `colors`, when the lighting
    /// reads them (colour material).
    colors: Option<usize>,
    start: usize,
    len: usize,
    front: u32,
    back: u32,
}

/// Eye points, normals and current colours of vertices picked out of a
/// batch, run by run.
#[derive(Default, Debug)]
struct Gathered {
    eye: Vec<Vec4>,
    normals: Vec<Vec3>,
    colors: Vec<Vec4>,
}

/// [`Gathered::gather`] copies runs of vertices as slices when they are this
/// long on average, else vertex by vertex.
const MIN_MEAN_RUN: usize = 8;

impl Gathered {
    fn clear(&mut self) {
        self.eye.clear();
        self.normals.clear();
        self.colors.clear();
    }

    /// Appends the eye points, normals and (`reads_colors`) current colours
    /// of the vertices `order`, run by run or, where runs are short, vertex by
    /// vertex; appends nothing and says so if an index is past any of the arrays.
    fn gather(
        &mut self,
        reads_colors: bool,
        order: &[u32],
        eye: &[Vec4],
        normals: &[Vec3],
        colors: &[Vec4],
    ) -> bool {
        let n = eye.len().min(normals.len());
        let n = if reads_colors { n.min(colors.len()) } else { n };
        if order.iter().any(|&i| i as usize >= n) {
            return false;
        }
        // Runs of consecutive vertices (the visible side of a mesh is mostly
        // a few) are copied as slices; short runs (a strip that shares every
        // other vertex with the one before, `core::shared_vertices`) vertex by
        // vertex instead, not a `memcpy` call each. (The runs are counted in
        // one vectorized pass, a sum over two shifted slices.)
        let breaks: usize = order
            .iter()
            .zip(order.get(1..).unwrap_or_default())
            .map(|(&a, &b)| usize::from(b != a.wrapping_add(1)))
            .sum();
        if breaks.saturating_mul(MIN_MEAN_RUN) >= order.len() {
            self.eye.extend(order.iter().map(|&i| eye[i as usize]));
            self.normals
                .extend(order.iter().map(|&i| normals[i as usize]));
            if reads_colors {
                self.colors
                    .extend(order.iter().map(|&i| colors[i as usize]));
            }
            return true;
        }
        let mut j = 0;
        while j < order.len() {
            let a = order[j] as usize;
            let mut k = j + 1;
            while k < order.len() && order[k] as usize == a + (k - j) {
                k += 1;
            }
            let r = a..a + (k - j);
            self.eye.extend_from_slice(&eye[r.clone()]);
            self.normals.extend_from_slice(&normals[r.clone()]);
            if reads_colors {
                self.colors.extend_from_slice(&colors[r]);
            }
            j = k;
        }
        true
    }

    /// The `len` vertices from `start` (colours from `colors`, or none read).
    fn vertices(&self, start: usize, len: usize, colors: Option<usize>) -> Vertices<'_> {
        let (eye, normals) = (
            &self.eye[start..start + len],
            &self.normals[start..start + len],
        );
        Vertices::new(eye, normals, colors_or_unread(&self.colors, colors, eye))
    }
}

/// `len` current colours from `colors[c..]`, or, for lighting that does not
/// read them (no colour material), any `len` values: `unread` (the kernel
/// takes colours of the vertices' count and looks at them only to track them).
fn colors_or_unread<'a>(colors: &'a [Vec4], c: Option<usize>, unread: &'a [Vec4]) -> &'a [Vec4] {
    match c {
        Some(c) => &colors[c..c + unread.len()],
        None => unread,
    }
}

/// The vertices of a bin's meshes waiting for their colours (reused with the
/// bin: nothing is allocated per vertex, and per batch only until the arrays
/// have grown to a bin's worth).
#[derive(Default, Debug)]
pub struct LightLater {
    jobs: Vec<Job>,
    vertices: Gathered,
}

/// Where a mesh's vertices are in its bin: the front face's from `front`,
/// the back face's from `back` (the same without two-sided lighting).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct MeshVertices {
    pub front: u32,
    pub back: u32,
}

/// A batch's drawn vertices and what they are lit with: vertex `j` is
/// `order[j]` of `eye` (eye-space points), `normals` (as the vertex stage
/// leaves them) and `colors` (current colours, read under colour material).
#[derive(Clone, Copy, Debug)]
pub struct DrawnVertices<'a> {
    pub lighting: &'a Arc<CompiledLighting>,
    pub materials: &'a Materials,
    pub order: &'a [u32],
    pub eye: &'a [Vec4],
    pub normals: &'a [Vec3],
    pub colors: &'a [Vec4],
}

/// A thread's working storage for lighting: the kernel's blocks and terms,
/// one face's colours of a job, and a batch's gathered vertices.
#[derive(Default)]
struct Working {
    scratch: Scratch,
    lit: Vec<LitColor>,
    gathered: Gathered,
}

thread_local! {
    static WORKING: RefCell<Working> = RefCell::new(Working::default());
}

/// Runs `f` with this thread's working storage (a fresh one if it is in use
/// further up the stack, or gone at thread exit).
fn with_working<R>(f: impl FnOnce(&mut Working) -> R) -> R {
    let mut f = Some(f);
    let ran = WORKING.try_with(|w| {
        let mut w = w.try_borrow_mut().ok()?;
        f.take().map(|f| f(&mut w))
    });
    match (ran, f) {
        (Ok(Some(r)), _) => r,
        (_, Some(f)) => f(&mut Working::default()),
        // `f` is taken only when it runs, and then its result is kept.
        (_, None) => unreachable!("the working storage's closure ran without a result"),
    }
}

impl LightLater {
    /// Whether no vertex waits for its colours.
    pub fn is_empty(&self) -> bool {
        self.jobs.is_empty()
    }

    /// Forgets every job (their vertices are drawn or dropped).
    pub fn clear(&mut self) {
        self.jobs.clear();
        self.vertices.clear();
    }

    /// Adds the drawn vertices `d` (`order` ascending) of a batch, to be lit
    /// into the mesh at `at`, one- or two-sided. Nothing is added if an index
    /// is past any of the arrays (the pipeline never passes one).
    pub fn push(&mut self, d: &DrawnVertices<'_>, two_side: bool, at: MeshVertices) {
        let reads_colors = d.lighting.reads_colors();
        let g = &mut self.vertices;
        let (start, color_start) = (g.eye.len(), g.colors.len());
        if !g.gather(reads_colors, d.order, d.eye, d.normals, d.colors) {
            return;
        }
        self.jobs.push(Job {
            lighting: Arc::clone(d.lighting),
            materials: *d.materials,
            two_side,
            colors: reads_colors.then_some(color_start),
            start,
            len: d.order.len(),
            front: at.front,
            back: at.back,
        });
    }

    /// Lights every job's vertices, handing each colour to `set` with the id
    /// of the mesh vertex it belongs to, then forgets the jobs.
    pub fn run(&mut self, mut set: impl FnMut(u32, &LitColor)) {
        with_working(|w| {
            for job in &self.jobs {
                let v = self.vertices.vertices(job.start, job.len, job.colors);
                let at = MeshVertices {
                    front: job.front,
                    back: job.back,
                };
                let Working { scratch, lit, .. } = w;
                let (lighting, materials) = (&*job.lighting, &job.materials);
                light_vertices(
                    lighting,
                    materials,
                    job.two_side,
                    v,
                    at,
                    lit,
                    scratch,
                    &mut set,
                );
            }
        });
        self.clear();
    }
}

/// Lights the drawn vertices `d` of a batch at once, into `set` (ids as
/// [`LightLater::run`] gives them): gathered into full blocks first (this
/// thread's working storage) unless they are consecutive already. (An index
/// past the arrays, which the pipeline never passes, lights nothing.)
pub fn light_now(
    d: &DrawnVertices<'_>,
    two_side: bool,
    at: MeshVertices,
    mut set: impl FnMut(u32, &LitColor),
) {
    let DrawnVertices {
        lighting,
        materials,
        order,
        eye,
        normals,
        colors,
    } = *d;
    let (Some(&a), Some(&b)) = (order.first(), order.last()) else {
        return;
    };
    let (a, b) = (a as usize, b as usize);
    let n = eye.len().min(normals.len()).min(colors.len());
    with_working(|w| {
        let Working {
            scratch,
            lit,
            gathered,
        } = w;
        if b >= a && b - a + 1 == order.len() && b < n {
            // One run: lit where it is.
            let v = Vertices::new(&eye[a..=b], &normals[a..=b], &colors[a..=b]);
            light_vertices(lighting, materials, two_side, v, at, lit, scratch, &mut set);
            return;
        }
        gathered.clear();
        let reads_colors = lighting.reads_colors();
        if gathered.gather(reads_colors, order, eye, normals, colors) {
            let v = gathered.vertices(0, order.len(), reads_colors.then_some(0));
            light_vertices(lighting, materials, two_side, v, at, lit, scratch, &mut set);
        }
    })
}

/// Lights `v` with `lighting` and `materials` for the front face (and the back
/// one, two-sided), handing vertex `i`'s colours to `set` with id `at.front + i`
/// (`at.back + i`). `lit` is working storage.
#[allow(clippy::too_many_arguments)]
fn light_vertices(
    lighting: &CompiledLighting,
    materials: &Materials,
    two_side: bool,
    v: Vertices<'_>,
    at: MeshVertices,
    lit: &mut Vec<LitColor>,
    scratch: &mut Scratch,
    set: &mut impl FnMut(u32, &LitColor),
) {
    let len = v.len();
    if lit.len() < len {
        lit.resize(len, LitColor::ZERO);
    }
    let lit = &mut lit[..len];
    let faces = [
        Some((&materials.front, false, at.front)),
        two_side.then_some((&materials.back, true, at.back)),
    ];
    for (mat, back, first) in faces.into_iter().flatten() {
        // Every colour is written (`run` lights all `len` vertices).
        lighting.run(mat, back, v, scratch, lit);
        for (i, c) in lit.iter().enumerate() {
            set(first.wrapping_add(i as u32), c);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::core::light::{LightingState, MaterialParam};
    use crate::core::types::{ColorMaterialMode, Face};

    /// A lit state with two positional lights, local viewer, separate
    /// specular and two-sided lighting, and distinct front and back materials.
    fn state() -> (LightingState, Materials) {
        let mut s = LightingState {
            enabled: true,
            ..LightingState::default()
        };
        s.model.local_viewer = true;
        s.model.two_side = true;
        s.model.separate_specular = true;
        for (k, p) in [
            Vec4::new(1.0, 2.0, 3.0, 1.0),
            Vec4::new(-2.0, 0.5, 1.0, 1.0),
        ]
        .into_iter()
        .enumerate()
        {
            let l = &mut s.lights[k];
            l.enabled = true;
            l.position = p;
            l.specular = Vec4::new(0.9, 0.8, 0.7, 1.0);
            l.linear_attenuation = 0.1;
        }
        let mut m = s.materials;
        m.apply(
            Face::FrontAndBack,
            MaterialParam::Specular(Vec4::new(0.6, 0.6, 0.5, 1.0)),
        );
        m.apply(Face::Front, MaterialParam::Shininess(17.0));
        m.apply(
            Face::Back,
            MaterialParam::Diffuse(Vec4::new(0.2, 0.9, 0.3, 1.0)),
        );
        (s, m)
    }

    /// Colours lit later, through the jobs of several meshes with vertices
    /// picked out of order (or lit now, some while others wait), are the
    /// colours of lighting each mesh's vertices at once, bit for bit, front
    /// and back, with the meshes' lighting
    /// alternating between colour material and none (jobs that read the
    /// current colours among jobs that do not).
    #[test]
    fn later_colours_are_the_colours_of_lighting_at_once() {
        let (s, m) = state();
        let mut tracking = s.clone();
        tracking.color_material.enabled = true;
        tracking.color_material.face = Face::FrontAndBack;
        tracking.color_material.mode = ColorMaterialMode::AmbientAndDiffuse;
        let cls = [s, tracking].map(|s| Arc::new(CompiledLighting::compile(&s)));
        for first in 0..2 {
            compare(&[&cls[first], &cls[1 - first]], &m);
        }
    }

    /// Lights three meshes later with lightings `cls` in turn and compares.
    fn compare(cls: &[&Arc<CompiledLighting>; 2], m: &Materials) {
        let m = *m;
        let n = 37;
        let eye: Vec<Vec4> = (0..n)
            .map(|i| {
                Vec4::new(
                    i as f32 * 0.1 - 1.5,
                    (i % 5) as f32 * 0.3,
                    -3.0 - i as f32 * 0.05,
                    1.0,
                )
            })
            .collect();
        let normals: Vec<Vec3> = (0..n)
            .map(|i| Vec3::new((i as f32).sin(), (i as f32 * 0.7).cos(), 0.5).normalize())
            .collect();
        let colors: Vec<Vec4> = (0..n)
            .map(|i| {
                Vec4::new(
                    0.2 + (i % 4) as f32 * 0.2,
                    0.5,
                    1.0 - (i % 7) as f32 * 0.1,
                    1.0,
                )
            })
            .collect();
        let orders: [Vec<u32>; 4] = [
            (0..n as u32).collect(),
            (0..n as u32).filter(|i| i % 3 != 1).collect(),
            vec![5, 2, 30, 31, 0],
            (3..20).collect(),
        ];
        let mut next = 0u32;
        let mut meshes = Vec::new();
        for (k, order) in orders.iter().enumerate() {
            let two_side = k != 1;
            let len = order.len() as u32;
            let at = MeshVertices {
                front: next,
                back: if two_side { next + len } else { next },
            };
            next += if two_side { 2 * len } else { len };
            meshes.push((cls[k % 2], order, two_side, at));
        }
        let drawn = |lighting, order| DrawnVertices {
            lighting,
            materials: &m,
            order,
            eye: &eye,
            normals: &normals,
            colors: &colors,
        };
        // Every mesh later; then every other one now, among pending ones.
        let mut got = vec![None; next as usize];
        let mut now = vec![None; next as usize];
        let mut later = LightLater::default();
        for &(cl, order, two_side, at) in &meshes {
            later.push(&drawn(cl, order), two_side, at);
        }
        later.run(|id, c| got[id as usize] = Some(*c));
        assert!(later.is_empty());
        for (k, &(cl, order, two_side, at)) in meshes.iter().enumerate() {
            if k % 2 == 0 {
                later.push(&drawn(cl, order), two_side, at);
            } else {
                let set = |id: u32, c: &LitColor| now[id as usize] = Some(*c);
                light_now(&drawn(cl, order), two_side, at, set);
            }
        }
        later.run(|id, c| now[id as usize] = Some(*c));
        let mut scratch = Scratch::default();
        let bits = |v: Vec4| v.to_array().map(f32::to_bits);
        for (cl, order, two_side, at) in meshes {
            let pick = |v: &[Vec4]| order.iter().map(|&i| v[i as usize]).collect::<Vec<_>>();
            let (e, c) = (pick(&eye), pick(&colors));
            let nn: Vec<Vec3> = order.iter().map(|&i| normals[i as usize]).collect();
            let faces = [(&m.front, false, at.front), (&m.back, true, at.back)];
            for (mat, back, first) in faces.into_iter().take(1 + two_side as usize) {
                let mut want = vec![LitColor::ZERO; order.len()];
                cl.run(
                    mat,
                    back,
                    Vertices::new(&e, &nn, &c),
                    &mut scratch,
                    &mut want,
                );
                for (i, w) in want.iter().enumerate() {
                    for g in [got[first as usize + i], now[first as usize + i]] {
                        let g = g.expect("every vertex lit");
                        assert_eq!(bits(g.primary), bits(w.primary), "vertex {i} back {back}");
                        assert_eq!(
                            bits(g.secondary),
                            bits(w.secondary),
                            "vertex {i} back {back}"
                        );
                    }
                }
                assert!(
                    want.iter().any(|w| w.secondary != Vec4::ZERO),
                    "no highlight to compare"
                );
            }
        }
    }
}
