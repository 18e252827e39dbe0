//! Vertices a queued strip shares with the strip recorded just before it.
//!
//! A surface drawn as one `GL_TRIANGLE_STRIP` per row (a sphere by stacks, a
//! height field by rows) sends every inner row twice: as the lower row of one
//! strip and the upper row of the next, with the same position and normal. A
//! recorded mesh vertex is a function of its window position, its eye-space
//! point and normal, the compiled lighting and the materials (section 2.14;
//! without colour material the current colour is not read). So when the next
//! strip is recorded into the same bin, under the same compiled lighting and
//! materials, a drawn vertex whose window position, eye point and normal are
//! the bits of one of the previous strip's recorded vertices is that vertex:
//! its triangles refer to it, and it is neither recorded nor lit again. The
//! bytes drawn are the same, with about half the lighting of such a surface.
//! The previous strip's neighbours `i + 1` and `i - 1` are the only candidates
//! (the two orders a strip takes its rows in).
//!
//! Only one-sided meshes share: a two-sided mesh finds a vertex's back face
//! from its own front ones.

use super::light::{Material, Materials};
use super::lighting::compiled::CompiledLighting;
use crate::raster::bin::{BinPlace, VertexId};
use glam::{Vec3, Vec4};
use std::sync::Arc;

/// What the vertices of a recorded mesh were recorded and lit with.
#[derive(Clone, Debug)]
struct SharedKey {
    /// Where the next vertex of the bin goes after the mesh (a vertex recorded
    /// there since, or a new bin, makes the key differ).
    place: BinPlace,
    /// Held, so that a later compilation cannot take its address.
    lighting: Arc<CompiledLighting>,
    materials: Materials,
}

/// Whether `a` and `b` are the same bits (so `-0.0` is not `0.0`, and a NaN
/// is itself), without a branch per lane.
#[inline(always)]
fn same4(a: Vec4, b: Vec4) -> bool {
    ((a.x.to_bits() ^ b.x.to_bits())
        | (a.y.to_bits() ^ b.y.to_bits())
        | (a.z.to_bits() ^ b.z.to_bits())
        | (a.w.to_bits() ^ b.w.to_bits()))
        == 0
}

/// [`same4`] of three lanes.
#[inline(always)]
fn same3(a: Vec3, b: Vec3) -> bool {
    ((a.x.to_bits() ^ b.x.to_bits())
        | (a.y.to_bits() ^ b.y.to_bits())
        | (a.z.to_bits() ^ b.z.to_bits()))
        == 0
}

fn same_material(a: &Material, b: &Material) -> bool {
    same4(a.ambient, b.ambient)
        && same4(a.diffuse, b.diffuse)
        && same4(a.specular, b.specular)
        && same4(a.emission, b.emission)
        && a.shininess.to_bits() == b.shininess.to_bits()
}

/// Whether kept vertex `j` (of `kept` and `drawn`) is drawn and has the
/// position, eye point and normal of vertex `i` of `cur` (read only as far
/// as they agree).
#[inline(always)]
fn same(kept: Probe<'_>, drawn: &[u8], j: usize, cur: Probe<'_>, i: usize) -> bool {
    let at = |v: Probe<'_>, k: usize| Some((*v.pos.get(k)?, *v.eye.get(k)?, *v.normals.get(k)?));
    drawn.get(j).is_some_and(|&d| d != 0)
        && match (at(kept, j), at(cur, i)) {
            (Some(a), Some(b)) => same4(a.0, b.0) && same4(a.1, b.1) && same3(a.2, b.2),
            _ => false,
        }
}

/// The previous mesh's vertices, kept by swapping arrays with the pipeline's
/// (no copy): window positions, eye points, normals, which were drawn, and
/// each one's id less `front` (as the pipeline's `remap`).
#[derive(Debug, Default)]
pub struct SharedVertices {
    key: Option<SharedKey>,
    pos: Vec<Vec4>,
    eye: Vec<Vec4>,
    normals: Vec<Vec3>,
    drawn: Vec<u8>,
    remap: Vec<u32>,
    front: VertexId,
    /// How many vertices have been shared (tests check that some are).
    pub shared: u64,
}

/// A batch's vertices as [`SharedVertices`] compares them.
#[derive(Clone, Copy)]
pub struct Probe<'a> {
    pub pos: &'a [Vec4],
    pub eye: &'a [Vec4],
    pub normals: &'a [Vec3],
}

/// The pipeline's arrays [`SharedVertices::keep`] swaps with its own.
pub struct Kept<'a> {
    pub pos: &'a mut Vec<Vec4>,
    pub eye: &'a mut Vec<Vec4>,
    pub normals: &'a mut Vec<Vec3>,
    pub drawn: &'a mut Vec<u8>,
    pub remap: &'a mut Vec<u32>,
}

impl SharedVertices {
    /// Whether a mesh about to be recorded at `place` (where its first vertex
    /// goes), lit by `lighting` with `materials`, may share the kept vertices:
    /// the same bin place and compilation, the same materials bit for bit.
    pub fn admits(
        &self,
        place: BinPlace,
        lighting: &Arc<CompiledLighting>,
        materials: &Materials,
    ) -> bool {
        self.key.as_ref().is_some_and(|k| {
            k.place == place
                && Arc::ptr_eq(&k.lighting, lighting)
                && same_material(&k.materials.front, &materials.front)
                && same_material(&k.materials.back, &materials.back)
        })
    }

    /// Takes out of a batch's `order` (its drawn vertices, to be recorded
    /// and lit, with `remap[i]` vertex `i`'s place in it: its id less
    /// `front`, the id of the mesh's first vertex) every vertex with the bits
    /// of a drawn kept vertex `i + 1` or `i - 1`: its `remap` is then that
    /// one's id less `front` (wrapping below it), and the others' places move
    /// up. Only after [`Self::admits`] said yes.
    pub fn share(
        &mut self,
        cur: Probe<'_>,
        front: VertexId,
        order: &mut Vec<u32>,
        remap: &mut [u32],
    ) {
        let m = self
            .pos
            .len()
            .min(self.eye.len())
            .min(self.normals.len())
            .min(self.drawn.len())
            .min(self.remap.len());
        let kept = Probe {
            pos: &self.pos[..m],
            eye: &self.eye[..m],
            normals: &self.normals[..m],
        };
        let (kd, kr) = (&self.drawn[..m], &self.remap[..m]);
        // Until a vertex has matched, kept vertices `i + 1` and `i - 1` are
        // tried; after that only vertices of its parity, and only the kept
        // vertex at its step (a strip takes its rows in one order, and every
        // other vertex is on the shared row). That decides only how much is
        // shared, never what is drawn.
        let mut pattern: Option<(usize, usize)> = None;
        let mut q = 0;
        for k in 0..order.len() {
            let i = order[k] as usize;
            let j = match pattern {
                Some((parity, step)) => {
                    let j = i.wrapping_add(step);
                    (i & 1 == parity && same(kept, kd, j, cur, i)).then_some(j)
                }
                None => {
                    let j = [i + 1, i.wrapping_sub(1)]
                        .into_iter()
                        .find(|&j| same(kept, kd, j, cur, i));
                    if let Some(j) = j {
                        pattern = Some((i & 1, j.wrapping_sub(i)));
                    }
                    j
                }
            };
            let r = match j {
                // A vertex of an earlier mesh: `front` plus this (wrapping) is its id.
                Some(j) => self.front.wrapping_add(kr[j]).wrapping_sub(front),
                None => {
                    order[q] = i as u32;
                    q += 1;
                    (q - 1) as u32
                }
            };
            if let Some(d) = remap.get_mut(i) {
                *d = r;
            }
        }
        self.shared += (order.len() - q) as u64;
        order.truncate(q);
    }

    /// Keeps the key of the mesh just recorded, lit by `lighting` with
    /// `materials`: `place` is where the bin's next vertex goes after it,
    /// `front` its first vertex's id. Its arrays follow ([`Self::keep`]).
    pub fn keep_key(
        &mut self,
        place: BinPlace,
        lighting: &Arc<CompiledLighting>,
        materials: &Materials,
        front: VertexId,
    ) {
        match &mut self.key {
            Some(k) if Arc::ptr_eq(&k.lighting, lighting) => {
                k.place = place;
                k.materials = *materials;
            }
            key => {
                *key = Some(SharedKey {
                    place,
                    lighting: lighting.clone(),
                    materials: *materials,
                })
            }
        }
        self.front = front;
    }

    /// Keeps the arrays of the mesh whose key [`Self::keep_key`] kept, by
    /// swapping them in: the caller's then hold the previous mesh's, to be
    /// overwritten.
    pub fn keep(&mut self, kept: Kept<'_>) {
        std::mem::swap(&mut self.pos, kept.pos);
        std::mem::swap(&mut self.eye, kept.eye);
        std::mem::swap(&mut self.normals, kept.normals);
        std::mem::swap(&mut self.drawn, kept.drawn);
        std::mem::swap(&mut self.remap, kept.remap);
    }
}
