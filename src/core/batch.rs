//! The vertex batch: what `glBegin`/`glEnd` (and later vertex arrays) collect,
//! in structure-of-arrays form, so that transform and lighting run once over the
//! whole batch when it is flushed instead of once per API call.
//!
//! A long `glBegin`/`glEnd` is drawn in chunks of about [`BATCH_CHUNK`] vertices
//! so that memory stays bounded however many vertices it has (issue 7: ten
//! million in one primitive). A chunk ends where the primitive type allows
//! (section 2.6.1): after a whole primitive for independent points, lines,
//! triangles and quads; after an even number of vertices for triangle and quad
//! strips (so the restarted strip keeps its winding parity, and quad strips
//! their pairs). The vertices the next primitive shares are carried into the
//! next chunk ([`Carry`]): the last one of a line strip or loop, the last two of
//! a strip, and the first and last of a fan or polygon. A line loop also keeps
//! its very first vertex aside for the closing segment ([`FirstVertex`]).
//! `glMaterial` calls inside the primitive, edge flags, provoking vertices and
//! the line stipple counter come out as if the primitive were drawn in one
//! piece (`src/core/context.rs` does the bookkeeping; `chunk_tests.rs` compares
//! framebuffers byte for byte). One thing is decided per chunk, as Mesa's own
//! vertex buffer (which it also flushes when full) decides it per draw: whether
//! quads split along 0-2 or 1-3 (`src/core/assemble.rs`), which depends on
//! whether some vertex of the chunk needs clipping.

use super::light::{MaterialParam, Materials};
use super::types::{Face, Primitive};
use glam::{Vec3, Vec4};

/// Vertices of one primitive batch with their attributes.
#[derive(Clone, Debug, Default)]
pub struct Batch {
    pub positions: Vec<Vec4>,
    pub normals: Vec<Vec3>,
    pub colors: Vec<Vec4>,
    pub texcoords: Vec<Vec4>,
    pub edge_flags: Vec<bool>,
    /// `glMaterial` calls between `glBegin` and `glEnd`: they apply from vertex `.0` on.
    pub material_events: Vec<(usize, Face, MaterialParam)>,
    /// For an indexed draw: the primitive stream as indices into the vertices.
    pub indices: Option<Vec<u32>>,
    /// Set when this batch continues a line strip or loop drawn in chunks: the
    /// line stipple counter to continue from (section 3.4.2: the pattern is not
    /// restarted within a strip). Taken by the pipeline.
    pub stipple_resume: Option<i64>,
    /// The line stipple counter after the batch's last line, left by the pipeline.
    pub stipple_end: i64,
    /// While set, the colours, texture coordinates and edge flags of the
    /// vertices from `colors.len()` on all equal these values and are not
    /// stored yet ([`Batch::push_pn`]); [`Batch::settle`] stores them. Only an
    /// open immediate-mode primitive is armed, and it is settled before anything
    /// but the vertex count is read.
    uniform: Option<Uniform>,
    /// The index vector of the last indexed batch, kept for its allocation.
    spare_indices: Vec<u32>,
}

/// The colour, texture coordinates and edge flag shared by the tail of an armed batch.
#[derive(Clone, Copy, Debug, PartialEq)]
struct Uniform {
    color: Vec4,
    texcoord: Vec4,
    edge: bool,
}

impl Batch {
    pub fn clear(&mut self) {
        self.positions.clear();
        self.normals.clear();
        self.colors.clear();
        self.texcoords.clear();
        self.edge_flags.clear();
        self.material_events.clear();
        if let Some(mut v) = self.indices.take() {
            v.clear();
            self.spare_indices = v;
        }
        self.stipple_resume = None;
        self.uniform = None;
    }

    /// An empty index vector, reusing the allocation of the last indexed batch.
    pub fn take_spare_indices(&mut self) -> Vec<u32> {
        let mut v = std::mem::take(&mut self.spare_indices);
        v.clear();
        v
    }

    /// Arms the batch: the vertices pushed from now on with [`Batch::push_pn`]
    /// take `color`, `texcoord` and `edge`, stored only when the batch is settled.
    /// The batch must be settled (every attribute array as long as `positions`).
    #[inline]
    pub fn arm(&mut self, color: Vec4, texcoord: Vec4, edge: bool) {
        debug_assert!(self.is_settled());
        self.uniform = Some(Uniform {
            color,
            texcoord,
            edge,
        });
    }

    /// True when the batch is armed (see [`Batch::arm`]).
    #[inline(always)]
    pub fn is_armed(&self) -> bool {
        self.uniform.is_some()
    }

    /// Stores the colours, texture coordinates and edge flags an armed batch
    /// left implicit, and disarms it; nothing for a batch not armed.
    #[inline(always)]
    pub fn settle(&mut self) {
        if self.uniform.is_some() {
            self.settle_armed();
        }
    }

    #[cold]
    #[inline(never)]
    fn settle_armed(&mut self) {
        if let Some(u) = self.uniform.take() {
            let n = self.positions.len();
            self.colors.resize(n, u.color);
            self.texcoords.resize(n, u.texcoord);
            self.edge_flags.resize(n, u.edge);
        }
    }

    /// True when every attribute array holds a value for every vertex.
    pub fn is_settled(&self) -> bool {
        let n = self.positions.len();
        self.uniform.is_none()
            && self.normals.len() == n
            && self.colors.len() == n
            && self.texcoords.len() == n
            && self.edge_flags.len() == n
    }

    /// Appends a vertex to an armed batch: its position and normal; the other
    /// attributes are the armed ones.
    #[inline(always)]
    pub fn push_pn(&mut self, pos: Vec4, normal: Vec3) {
        debug_assert!(self.uniform.is_some());
        self.positions.push(pos);
        self.normals.push(normal);
    }

    /// Keeps only the vertices `keep` (ascending indices), moved to the front in
    /// that order; the material events are the caller's to renumber.
    pub fn retain_vertices(&mut self, keep: &[usize]) {
        self.settle();
        fn gather<T: Copy>(v: &mut Vec<T>, keep: &[usize]) {
            for (j, &k) in keep.iter().enumerate() {
                v[j] = v[k];
            }
            v.truncate(keep.len());
        }
        debug_assert!(keep.windows(2).all(|w| w[0] < w[1]));
        gather(&mut self.positions, keep);
        gather(&mut self.normals, keep);
        gather(&mut self.colors, keep);
        gather(&mut self.texcoords, keep);
        gather(&mut self.edge_flags, keep);
    }

    /// The vertex `i` with all its attributes (the batch must be settled).
    pub fn vertex(&self, i: usize) -> (Vec4, Vec3, Vec4, Vec4, bool) {
        (
            self.positions[i],
            self.normals[i],
            self.colors[i],
            self.texcoords[i],
            self.edge_flags[i],
        )
    }

    pub fn len(&self) -> usize {
        self.positions.len()
    }

    pub fn is_empty(&self) -> bool {
        self.positions.is_empty()
    }

    /// Appends a vertex with all its attributes (settling an armed batch first).
    #[inline(always)]
    pub fn push(&mut self, pos: Vec4, normal: Vec3, color: Vec4, texcoord: Vec4, edge: bool) {
        self.settle();
        self.positions.push(pos);
        self.normals.push(normal);
        self.colors.push(color);
        self.texcoords.push(texcoord);
        self.edge_flags.push(edge);
    }
}

/// Vertices a `glBegin`/`glEnd` collects before a chunk is drawn (the default of
/// `Context::batch_chunk`): large enough that the per-batch work is amortized,
/// small enough that the batch and the pipeline's arrays stay a few megabytes.
pub const BATCH_CHUNK: usize = 8192;

/// The smallest chunk size honoured (a chunk must hold more than it carries).
pub const MIN_BATCH_CHUNK: usize = 8;

/// An open `glBegin`: the primitive type being collected and what earlier chunks
/// of it left for the rest.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Open {
    pub prim: Primitive,
    /// A line loop drawn in chunks: its first vertex, for the closing segment.
    pub first: Option<FirstVertex>,
    /// The line stipple counter at the end of the last chunk drawn (None before
    /// the first chunk).
    pub stipple: Option<i64>,
}

impl Open {
    pub fn new(prim: Primitive) -> Self {
        Open {
            prim,
            first: None,
            stipple: None,
        }
    }
}

/// The first vertex of a line loop drawn in chunks, with the materials it was lit with.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FirstVertex {
    pub position: Vec4,
    pub normal: Vec3,
    pub color: Vec4,
    pub texcoord: Vec4,
    pub edge: bool,
    pub materials: Materials,
}

/// Which vertices of a drawn chunk the rest of the primitive still needs.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Carry {
    /// None: the chunk ended at a primitive boundary.
    Nothing,
    /// The last `k` vertices (strips).
    Last(usize),
    /// The first and the last vertex (fans and polygons).
    FirstAndLast,
}

impl Carry {
    /// Where a chunk of `n` vertices of `prim` may end: `None` when it may not
    /// end after vertex `n` (inside an independent primitive, or after an odd
    /// number of strip vertices), else what to carry over.
    pub fn at(prim: Primitive, n: usize) -> Option<Carry> {
        let (period, carry) = match prim {
            Primitive::Points => (1, Carry::Nothing),
            Primitive::Lines => (2, Carry::Nothing),
            Primitive::Triangles => (3, Carry::Nothing),
            Primitive::Quads => (4, Carry::Nothing),
            Primitive::LineStrip | Primitive::LineLoop => (1, Carry::Last(1)),
            Primitive::TriangleStrip | Primitive::QuadStrip => (2, Carry::Last(2)),
            Primitive::TriangleFan | Primitive::Polygon => (1, Carry::FirstAndLast),
        };
        n.is_multiple_of(period).then_some(carry)
    }

    /// The indices of the carried vertices of a chunk of `n` (ascending).
    pub fn indices(self, n: usize) -> ([usize; 2], usize) {
        match self {
            Carry::Nothing => ([0, 0], 0),
            Carry::Last(1) => ([n - 1, 0], 1),
            Carry::Last(_) => ([n - 2, n - 1], 2),
            Carry::FirstAndLast => ([0, n - 1], 2),
        }
    }
}

/// `glMaterial` events that set every front and back property to `m` at vertex `at`
/// (a fixed number, however many events they replace).
pub fn material_state_events(
    m: &Materials,
    at: usize,
    out: &mut Vec<(usize, Face, MaterialParam)>,
) {
    for (face, mat) in [(Face::Front, &m.front), (Face::Back, &m.back)] {
        out.extend([
            (at, face, MaterialParam::Ambient(mat.ambient)),
            (at, face, MaterialParam::Diffuse(mat.diffuse)),
            (at, face, MaterialParam::Specular(mat.specular)),
            (at, face, MaterialParam::Emission(mat.emission)),
            (at, face, MaterialParam::Shininess(mat.shininess)),
        ]);
    }
}

#[cfg(test)]
#[path = "chunk_tests.rs"]
mod chunk_tests;
