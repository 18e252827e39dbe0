//! Filled triangles recorded for drawing later, binned into horizontal screen
//! bands and rasterized on the worker pool ([`super::pool`]).
//!
//! Triangles are recorded (vertices after the viewport transform, shading and
//! per-fragment lighting inputs) instead of drawn at once; vertices shared by the
//! triangles of a strip or fan are stored once. [`TriangleBin::flush`] draws them
//! all: with one thread, or little to fill (fewer than [`PARALLEL_MIN_PIXELS`]
//! pixels in the triangles' bounds), one after another on the calling thread;
//! otherwise it lists, for every band of [`BAND_ROWS`] rows, the triangles whose
//! bounds reach into it, and the workers take bands: each draws its band's
//! triangles in primitive order through the same triangle code, clipped to the
//! band. Rasterization rules and every attribute are computed from absolute pixel
//! positions, never from the clip rectangle, and each pixel belongs to exactly one
//! band, so the framebuffer ends up byte-identical to drawing the triangles one
//! after another on one thread, whatever the thread count.
//!
//! A bin of many layers of large triangles (the bounds of those not culled add
//! up to [`DEFER_MIN_LAYERS`] times the clip rectangle) whose fragment state is
//! `Plain` is drawn in bands even on one thread, each band deferred
//! (`raster::deferred`): every fragment's depth test, but one colour per pixel.
//!
//! Lines and points are always drawn on the calling thread; whoever draws them
//! flushes the bin first so that primitive order is kept. The record storage is
//! reused (kept per thread, or by [`super::frame::FrameSlot`]), so recording
//! allocates nothing per triangle once the storage has grown.

use super::deferred;
use super::fragment::FragmentOps;
use super::framebuffer::{clear_in, Band, Clear, Framebuffer, PixelTarget};
use super::shade::{FragmentLighting, LitVertex};
use super::span::Plain;
use super::triangle::{draw_inline, draw_lit_triangle, draw_small, SmallSmooth};
use super::{area3, pool, reject, FaceRule, Rect, Shading, TexStage, WinVertex};
use crate::core::light::{ColorMaterial, Light, LightModel, Materials};
use crate::core::lighting::later::{light_now, DrawnVertices, LightLater, MeshVertices};
use crate::core::types::{Face, FrontFace};
use glam::Vec4;
use rayon::prelude::*;
use std::cell::RefCell;
use std::sync::Arc;

/// Rows per screen band.
pub const BAND_ROWS: i32 = 32;
/// Bins whose triangles' bounds (clipped) add up to fewer pixels are drawn on
/// the calling thread.
pub const PARALLEL_MIN_PIXELS: u64 = 32 * 1024;
/// Bins whose triangles' bounds average fewer pixels are drawn on the calling
/// thread too.
pub const PARALLEL_MIN_MEAN_PIXELS: f32 = 64.0;
/// Bins whose drawn triangles' bounds (those their face rule does not cull)
/// add up to this many times the clip rectangle are drawn deferred
/// (`TriangleBin::plan`). A triangle covers about half its bounds: 4 is
/// about two layers of fragments over every pixel.
pub const DEFER_MIN_LAYERS: f32 = 4.0;
/// How many triangles [`TriangleBin::mean_area`] looks at.
pub const MEAN_SAMPLE: usize = 64;

/// What a flush does with the colour buffer's rows once they are drawn
/// ([`TriangleBin::flush_then`]): called with `y0`, `y1` and the pixels of
/// the whole rows `y0..y1` (bottom first), for disjoint row ranges that
/// together cover the framebuffer once, maybe at once on several threads.
pub type RowsDone<'a> = &'a (dyn Fn(i32, i32, &[[u8; 4]]) + Sync);

/// How a bin is drawn ([`TriangleBin::plan`]).
#[derive(Clone, Copy, Debug, Default)]
struct Plan {
    /// In bands of [`BAND_ROWS`] rows.
    bands: bool,
    /// Deferred ([`super::deferred`]), in bands.
    defer: bool,
}

/// The index of a recorded vertex ([`TriangleBin::vertex`]).
pub type VertexId = u32;

/// One recorded triangle.
#[derive(Clone, Copy, Debug)]
struct Tri {
    /// The vertices (of a mesh triangle: those of the front face).
    v: [VertexId; 3],
    /// Index into [`Storage::flats`] (flat shading), or `u32::MAX` (smooth); of
    /// a mesh triangle, the provoking vertex (front face).
    flat: u32,
    /// Index into [`Storage::lits`], or `u32::MAX` without per-fragment lighting.
    lit: u32,
    /// Index into [`Storage::meshes`] of a triangle whose facing is decided when
    /// it is drawn, or `u32::MAX`.
    mesh: u32,
}

/// How the triangles of a mesh ([`TriangleBin::mesh`]) are drawn: their facing
/// is decided when they are drawn (section 3.5.1), from their window positions.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Facing {
    pub front_face: FrontFace,
    /// The faces culled, when culling is enabled.
    pub cull: Option<Face>,
    /// Two-sided lighting: back-facing triangles take the back-face vertices.
    pub two_side: bool,
    /// Flat shading: a triangle takes the colours of its provoking vertex.
    pub flat: bool,
}

/// The vertices of a mesh: vertex `i` of the front face is `front + i`, of the
/// back face `back + i` (the same without two-sided lighting).
#[derive(Clone, Copy, Debug)]
struct Mesh {
    front: VertexId,
    back: VertexId,
    facing: Facing,
    /// `facing`'s front face and culling.
    rule: FaceRule,
}

/// Records the triangles of one mesh ([`TriangleBin::mesh_triangles`]).
pub struct MeshTriangles<'b> {
    tris: &'b mut Vec<Tri>,
    front: VertexId,
    mesh: u32,
}

impl MeshTriangles<'_> {
    /// Records triangle `v` (vertex indices within the mesh, in drawing order)
    /// with provoking vertex `provoking`, as [`TriangleBin::mesh_triangle`].
    #[inline(always)]
    pub fn push(&mut self, v: [usize; 3], provoking: usize) {
        let front = self.front;
        let id = |i: usize| front.saturating_add(i as VertexId);
        self.tris.push(Tri {
            v: v.map(id),
            flat: id(provoking),
            lit: u32::MAX,
            mesh: self.mesh,
        });
    }

    /// Records the triangles `tris` (each as [`Self::push`] takes it), whose
    /// vertex indices are all below `bound`. When every id fits, that is one
    /// range check for the batch instead of a saturating addition per id, and
    /// (for an iterator of known length) one reservation instead of a capacity
    /// check per triangle.
    #[inline(always)]
    pub fn extend(&mut self, bound: usize, tris: impl Iterator<Item = ([usize; 3], usize)>) {
        let (front, mesh) = (self.front, self.mesh);
        if u64::from(front).saturating_add(bound as u64) <= u64::from(VertexId::MAX) {
            // No id of an index below `bound` saturates: plain additions
            // (wrapping, so that a wrong `bound` could never panic).
            let id = move |i: usize| front.wrapping_add(i as VertexId);
            self.tris.extend(tris.map(move |(v, p)| Tri {
                v: [id(v[0]), id(v[1]), id(v[2])],
                flat: id(p),
                lit: u32::MAX,
                mesh,
            }));
        } else {
            for (v, p) in tris {
                self.push(v, p);
            }
        }
    }
}

#[cfg(test)]
#[path = "mesh_triangles_tests.rs"]
mod mesh_triangles_tests;

/// Per-fragment lighting inputs of a recorded triangle.
#[derive(Clone, Copy, Debug)]
struct LitTri {
    verts: [LitVertex; 3],
    materials: Materials,
    back: bool,
}

/// Where a bin's next recorded vertex goes ([`TriangleBin::place`]): equal
/// places are the same storage between two clears with the same vertices.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct BinPlace {
    epoch: u64,
    vertices: usize,
}

impl BinPlace {
    /// The id the next recorded vertex takes.
    pub fn vertices(&self) -> usize {
        self.vertices
    }
}

/// The next [`Storage::epoch`].
static EPOCH: std::sync::atomic::AtomicU64 = std::sync::atomic::AtomicU64::new(1);

/// Reusable record storage.
#[derive(Default)]
struct Storage {
    /// Unique to the records since the last clear: their vertex ids are valid
    /// while it stays the same.
    epoch: u64,
    /// Triangles culled before they were recorded ([`TriangleBin::note_culled`]).
    culled: usize,
    verts: Vec<WinVertex>,
    /// The window position of every vertex (`verts[i].x`, `.y`), which the
    /// rejection of mesh triangles reads: an eighth of the records' bytes,
    /// written by the recording thread, read by the drawing one.
    xy: Vec<[f32; 2]>,
    tris: Vec<Tri>,
    /// Flat-shaded triangles' colours (primary, secondary).
    flats: Vec<(Vec4, Vec4)>,
    lits: Vec<LitTri>,
    meshes: Vec<Mesh>,
    /// Rows of each triangle (computed when banding).
    bounds: Vec<Rect>,
    /// Triangle indices per band.
    bands: Vec<Vec<u32>>,
    /// Mesh vertices whose colours are computed when the bin is drawn
    /// ([`TriangleBin::light_later`]).
    later: LightLater,
}

/// Vertices and triangles a new storage makes room for at once: a bin is
/// handed on at [`super::frame::SUBMIT_TRIANGLES`] triangles, mostly of shared
/// vertices, so a frame's bins fit. Growing from empty instead copies the
/// records at every doubling and leaves the smaller buffers' pages behind,
/// which costs a short process (one small frame) more than its triangles;
/// room that is never written takes no memory.
const FIRST_ROOM: usize = 8 * 1024;

impl Storage {
    /// Makes [`FIRST_ROOM`] for vertices and triangles in a storage that has none.
    fn make_first_room(&mut self) {
        if self.verts.capacity() == 0 {
            self.verts.reserve_exact(FIRST_ROOM);
            self.xy.reserve_exact(FIRST_ROOM);
        }
        if self.tris.capacity() == 0 {
            self.tris.reserve_exact(FIRST_ROOM);
        }
    }

    fn clear(&mut self) {
        self.epoch = EPOCH.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
        self.culled = 0;
        self.verts.clear();
        self.xy.clear();
        self.tris.clear();
        self.flats.clear();
        self.lits.clear();
        self.meshes.clear();
        self.later.clear();
    }
}

thread_local! {
    static STORAGE: RefCell<Storage> = RefCell::new(Storage::default());
}

/// The lighting state shared by a batch's per-fragment lit triangles.
#[derive(Clone, Copy)]
struct BatchLighting<'a> {
    lights: &'a [Light],
    model: &'a LightModel,
    color_material: ColorMaterial,
}

/// Recorded filled triangles, drawn with one set of fragment operations, one
/// clip rectangle and one texture stage.
pub struct TriangleBin<'a> {
    ops: FragmentOps,
    clip: Rect,
    tex: Option<&'a TexStage<'a>>,
    lighting: Option<BatchLighting<'a>>,
    store: Storage,
    /// A clear to carry out before the bin's triangles (`FrameSlot::clear`):
    /// drawn in bands, each band clears its rows just before drawing them.
    clear: Option<Clear>,
}

impl<'a> TriangleBin<'a> {
    pub fn new(ops: FragmentOps, clip: Rect, tex: Option<&'a TexStage<'a>>) -> Self {
        let mut store = STORAGE.with(|s| std::mem::take(&mut *s.borrow_mut()));
        store.clear();
        store.make_first_room();
        TriangleBin {
            ops,
            clip,
            tex,
            lighting: None,
            store,
            clear: None,
        }
    }

    /// Makes `clear` the bin's first operation (none: no clear).
    pub fn clear_first(&mut self, clear: Option<Clear>) {
        self.clear = clear;
    }

    /// The clear [`TriangleBin::clear_first`] gave, taken back.
    pub fn take_clear(&mut self) -> Option<Clear> {
        self.clear.take()
    }

    /// The fragment operations and clip rectangle the bin draws with.
    pub fn state(&self) -> (FragmentOps, Rect) {
        (self.ops, self.clip)
    }

    /// Empties the bin and sets the state it draws with (keeps the storage).
    pub fn reset(&mut self, ops: FragmentOps, clip: Rect) {
        self.ops = ops;
        self.clip = clip;
        self.clear = None;
        self.store.clear();
    }

    /// Where the next recorded vertex goes. While the bin is at a place, the
    /// ids of every vertex recorded before it are valid (a clear moves the bin
    /// to a place never seen before, `BinPlace::epoch`).
    pub fn place(&self) -> BinPlace {
        BinPlace {
            epoch: self.store.epoch,
            vertices: self.store.verts.len(),
        }
    }

    /// The number of triangles recorded.
    pub fn len(&self) -> usize {
        self.store.tris.len()
    }

    /// Counts `n` triangles of this bin's primitives that were culled before
    /// they could be recorded (`core::cull`): they count towards [`Self::seen`].
    pub fn note_culled(&mut self, n: usize) {
        self.store.culled = self.store.culled.saturating_add(n);
    }

    /// The triangles recorded and those culled before recording: how much of
    /// a program's geometry went through the bin (the frame slot's measure of
    /// how busy a framebuffer is, whatever culling keeps out).
    pub fn seen(&self) -> usize {
        self.store.tris.len().saturating_add(self.store.culled)
    }

    pub fn is_empty(&self) -> bool {
        self.store.tris.is_empty()
    }

    /// Records a vertex for [`TriangleBin::triangle`]; its id is valid until the
    /// bin is flushed or reset.
    #[inline]
    pub fn vertex(&mut self, v: WinVertex) -> VertexId {
        self.store.xy.push([v.x, v.y]);
        self.store.verts.push(v);
        (self.store.verts.len() - 1) as VertexId
    }

    /// Records a triangle of vertices recorded with [`TriangleBin::vertex`] (ids
    /// that are not are ignored when drawing), without per-fragment lighting.
    #[inline]
    pub fn triangle(&mut self, v: [VertexId; 3], shading: Shading) {
        let flat = self.flat(shading);
        self.store.tris.push(Tri {
            v,
            flat,
            lit: u32::MAX,
            mesh: u32::MAX,
        });
    }

    /// Records the `n` vertices of a mesh, `vertex(i, back)` giving vertex `i`
    /// for the front face (and, with two-sided lighting, the back face), for
    /// [`TriangleBin::mesh_triangle`]. Returns the mesh's index.
    pub fn mesh(
        &mut self,
        n: usize,
        facing: Facing,
        mut vertex: impl FnMut(usize, bool) -> WinVertex,
    ) -> u32 {
        let verts = &mut self.store.verts;
        let front = verts.len() as VertexId;
        verts.extend((0..n).map(|i| vertex(i, false)));
        let back = if facing.two_side {
            let back = verts.len() as VertexId;
            verts.extend((0..n).map(|i| vertex(i, true)));
            back
        } else {
            front
        };
        let done = self.store.xy.len().min(verts.len());
        let xy = verts[done..].iter().map(|v| [v.x, v.y]);
        self.store.xy.extend(xy);
        self.store.meshes.push(Mesh {
            front,
            back,
            facing,
            rule: FaceRule::new(facing.front_face, facing.cull),
        });
        (self.store.meshes.len() - 1) as u32
    }

    /// Leaves the colours of mesh `mesh` (recorded by [`TriangleBin::mesh`]
    /// with any colours) to be computed before the bin is drawn: its vertex
    /// `j` is lit as `d` says, for both faces if the mesh is two-sided
    /// (`core::lighting::later`). Each colour is then the one lighting would
    /// have given at once.
    pub fn light_later(&mut self, mesh: u32, d: &DrawnVertices<'_>) {
        if let Some((at, two_side)) = self.mesh_vertices(mesh) {
            self.store.later.push(d, two_side, at);
        }
    }

    /// [`TriangleBin::light_later`], but lit now (the drawn vertices of a
    /// batch together, in full blocks).
    pub fn light_now(&mut self, mesh: u32, d: &DrawnVertices<'_>) {
        if let Some((at, two_side)) = self.mesh_vertices(mesh) {
            let verts = &mut self.store.verts;
            light_now(d, two_side, at, |id, c| set_color(verts, id, c));
        }
    }

    /// Where mesh `mesh`'s vertices are, and whether it is two-sided.
    fn mesh_vertices(&self, mesh: u32) -> Option<(MeshVertices, bool)> {
        let m = self.store.meshes.get(mesh as usize)?;
        let at = MeshVertices {
            front: m.front,
            back: m.back,
        };
        Some((at, m.facing.two_side))
    }

    /// Computes the colours [`TriangleBin::light_later`] left, into the mesh
    /// vertices.
    fn light_pending(&mut self) {
        if self.store.later.is_empty() {
            return;
        }
        let Storage { later, verts, .. } = &mut self.store;
        later.run(|id, c| set_color(verts, id, c));
    }

    /// Records triangle `v` of mesh `mesh` (vertex indices within the mesh, in
    /// drawing order) with provoking vertex `provoking`; its facing, culling and
    /// face are decided when it is drawn.
    #[inline]
    pub fn mesh_triangle(&mut self, mesh: u32, v: [usize; 3], provoking: usize) {
        let Some(m) = self.store.meshes.get(mesh as usize) else {
            return;
        };
        let id = |i: usize| m.front.saturating_add(i as VertexId);
        self.store.tris.push(Tri {
            v: v.map(id),
            flat: id(provoking),
            lit: u32::MAX,
            mesh,
        });
    }

    /// A writer of the triangles of mesh `mesh`, with room reserved for
    /// `count`: [`MeshTriangles::push`] records what [`TriangleBin::mesh_triangle`]
    /// does, the mesh looked up once. `None` for a mesh that is not recorded.
    #[inline]
    pub fn mesh_triangles(&mut self, mesh: u32, count: usize) -> Option<MeshTriangles<'_>> {
        let front = self.store.meshes.get(mesh as usize)?.front;
        self.store.tris.reserve(count);
        Some(MeshTriangles {
            tris: &mut self.store.tris,
            front,
            mesh,
        })
    }

    /// The [`Tri::flat`] index of `shading`.
    #[inline]
    fn flat(&mut self, shading: Shading) -> u32 {
        match shading {
            Shading::Smooth => u32::MAX,
            Shading::Flat { color, spec } => {
                self.store.flats.push((color, spec));
                (self.store.flats.len() - 1) as u32
            }
        }
    }

    /// The shading of a recorded triangle.
    #[inline]
    fn shading(&self, t: &Tri) -> Shading {
        self.store
            .flats
            .get(t.flat as usize)
            .map_or(Shading::Smooth, |&(color, spec)| Shading::Flat {
                color,
                spec,
            })
    }

    /// Records a triangle, as [`draw_lit_triangle`] takes it. All per-fragment lit
    /// triangles of a bin share the lights, light model and colour material of the
    /// first (they are a batch's); each keeps its own materials and facing.
    pub fn push(
        &mut self,
        v: [&WinVertex; 3],
        shading: Shading,
        lit: Option<(&FragmentLighting<'a>, [&LitVertex; 3])>,
    ) {
        let lit = match lit {
            Some((fl, lv)) => {
                self.lighting.get_or_insert(BatchLighting {
                    lights: fl.lights,
                    model: fl.model,
                    color_material: fl.color_material,
                });
                self.store.lits.push(LitTri {
                    verts: lv.map(|l| *l),
                    materials: *fl.materials,
                    back: fl.back,
                });
                (self.store.lits.len() - 1) as u32
            }
            None => u32::MAX,
        };
        let ids = v.map(|w| self.vertex(*w));
        let flat = self.flat(shading);
        self.store.tris.push(Tri {
            v: ids,
            flat,
            lit,
            mesh: u32::MAX,
        });
    }

    /// The vertices of a recorded triangle.
    #[inline]
    fn vertices(&self, t: &Tri) -> Option<[&WinVertex; 3]> {
        let verts = &self.store.verts;
        Some([
            verts.get(t.v[0] as usize)?,
            verts.get(t.v[1] as usize)?,
            verts.get(t.v[2] as usize)?,
        ])
    }

    /// Draws one recorded triangle into `fb`.
    fn draw<T: PixelTarget>(&self, fb: &mut T, t: &Tri) {
        if let Some(m) = self.store.meshes.get(t.mesh as usize) {
            self.draw_mesh_triangle(fb, t, m);
            return;
        }
        let Some(v) = self.vertices(t) else {
            return;
        };
        let shading = self.shading(t);
        match (self.store.lits.get(t.lit as usize), &self.lighting) {
            (Some(l), Some(bl)) => {
                let fl = FragmentLighting {
                    lights: bl.lights,
                    model: bl.model,
                    materials: &l.materials,
                    color_material: bl.color_material,
                    back: l.back,
                };
                let lv = [&l.verts[0], &l.verts[1], &l.verts[2]];
                draw_lit_triangle(
                    fb,
                    &self.ops,
                    self.clip,
                    v,
                    shading,
                    self.tex,
                    Some((&fl, lv)),
                );
            }
            _ => draw_lit_triangle(fb, &self.ops, self.clip, v, shading, self.tex, None),
        }
    }

    /// Draws every recorded triangle into `fb`, in order. Runs of eight
    /// triangles of one mesh first go through [`reject::maybe_drawn`], and
    /// only those it keeps are drawn (the others would draw nothing).
    fn draw_all(&self, fb: &mut Framebuffer) {
        let tris = &self.store.tris;
        // (The positions are every vertex's: recorded together.)
        let simd = reject::available() && self.store.xy.len() == self.store.verts.len();
        let clip = self.clip.intersect(&fb.bounds());
        let smooth = SmallSmooth::new(&self.ops, fb.depth_bits(), self.tex.is_some());
        // Reused from group to group (written in place, not copied).
        let (mut p, mut verdict) = (reject::Positions::default(), reject::Verdict::default());
        let mut i = 0;
        while i < tris.len() {
            let group = tris.get(i..i + reject::LANES).filter(|_| simd);
            let mesh = group.and_then(|g| {
                let m = g[0].mesh;
                let mesh = self.store.meshes.get(m as usize)?;
                g.iter().all(|t| t.mesh == m).then_some((g, mesh))
            });
            let Some((group, mesh)) = mesh else {
                self.draw(fb, &tris[i]);
                i += 1;
                continue;
            };
            let mut ids = [[0; reject::LANES]; 3];
            for (l, t) in group.iter().enumerate() {
                for (ids, &v) in ids.iter_mut().zip(&t.v) {
                    ids[l] = v;
                }
            }
            reject::positions(&self.store.xy, &ids, &mut p);
            reject::maybe_drawn(&p, mesh.rule, !mesh.facing.two_side, clip, &mut verdict);
            // Smooth small triangles by the bin's plain state.
            let smooth = smooth.filter(|_| !mesh.facing.flat);
            let mut keep = verdict.keep;
            while keep != 0 {
                let l = keep.trailing_zeros() as usize;
                keep &= keep - 1;
                if verdict.small & (1 << l) != 0 {
                    self.draw_mesh_small(fb, &group[l], mesh, &verdict, l, smooth.as_ref());
                } else {
                    self.draw_mesh_triangle(fb, &group[l], mesh);
                }
            }
            i += reject::LANES;
        }
    }

    /// [`Self::draw_mesh_triangle`] of small triangle `l` of `verdict`, kept
    /// by [`reject::maybe_drawn`] for a mesh without two-sided lighting (so
    /// it takes its front-face vertices), from the verdict's coverage on; by
    /// `smooth` (the bin's plain state, for a smooth mesh) where it can.
    #[inline(always)]
    fn draw_mesh_small(
        &self,
        fb: &mut Framebuffer,
        t: &Tri,
        m: &Mesh,
        verdict: &reject::Verdict,
        l: usize,
        smooth: Option<&SmallSmooth>,
    ) {
        let Some(v) = self.vertices(t) else {
            return;
        };
        let v = if verdict.cw & (1 << l) != 0 {
            [v[0], v[2], v[1]]
        } else {
            v
        };
        if let Some(k) = smooth {
            let (r, mask) = verdict.small_box(l);
            if k.draw(fb, v, r, mask) {
                return;
            }
        }
        let shading = self.mesh_shading(m, t.flat);
        let small = verdict.small_triangle(l);
        draw_small(fb, &self.ops, v, shading, self.tex, small);
    }

    /// Draws a mesh triangle: facing from the front-face positions (the same
    /// for both faces), then the face's vertices and colours.
    #[inline]
    fn draw_mesh_triangle<T: PixelTarget>(&self, fb: &mut T, t: &Tri, m: &Mesh) {
        let Some(v) = self.vertices(t) else {
            return;
        };
        let f = m.facing;
        let Some(front) = m.rule.facing(area3(v)) else {
            return;
        };
        let verts = &self.store.verts;
        let face = |i: VertexId| i.wrapping_sub(m.front).wrapping_add(m.back);
        let v = if f.two_side && !front {
            let (Some(a), Some(b), Some(c)) = (
                verts.get(face(t.v[0]) as usize),
                verts.get(face(t.v[1]) as usize),
                verts.get(face(t.v[2]) as usize),
            ) else {
                return;
            };
            [a, b, c]
        } else {
            v
        };
        let provoking = if f.two_side && !front {
            face(t.flat)
        } else {
            t.flat
        };
        let shading = self.mesh_shading(m, provoking);
        draw_inline(fb, &self.ops, self.clip, v, shading, self.tex);
    }

    /// A mesh triangle's shading: its provoking vertex's colours when the
    /// mesh is flat-shaded, else smooth.
    #[inline(always)]
    fn mesh_shading(&self, m: &Mesh, provoking: VertexId) -> Shading {
        match self.store.verts.get(provoking as usize) {
            Some(p) if m.facing.flat => Shading::Flat {
                color: p.color,
                spec: p.spec,
            },
            _ => Shading::Smooth,
        }
    }

    /// Draws everything recorded into `fb` and empties the bin; returns whether
    /// the worker pool drew it.
    pub fn flush(&mut self, fb: &mut Framebuffer) -> bool {
        self.flush_then(fb, None)
    }

    /// [`TriangleBin::flush`], then `then` for every row of `fb`: in bands, by
    /// the task that drew the band, right after it (its pixels still in
    /// cache); otherwise for all rows at once when everything is drawn.
    pub fn flush_then(&mut self, fb: &mut Framebuffer, then: Option<RowsDone>) -> bool {
        if self.store.tris.is_empty() {
            if let Some(clear) = self.clear.take() {
                clear_in(fb, &clear, None);
            }
            self.store.clear();
            if let Some(then) = then {
                then(0, fb.height, &fb.color);
            }
            return false;
        }
        // The pool only when banding is wanted (creating it starts its threads).
        let threads = pool::thread_count();
        let plan = self.plan(fb);
        let pool = (threads > 1 && plan.bands)
            .then(|| pool::pool(threads))
            .flatten();
        self.draw_planned(fb, pool.as_ref(), plan, then)
    }

    /// How the bin is to be drawn, from the mean size of its triangles (worked
    /// out once): whether in bands (worth it with many pixels, in triangles
    /// large enough that their band lists cost little beside filling them),
    /// and whether deferred ([`super::deferred`]: when every triangle can be,
    /// no texture, no per-fragment lighting, a fragment state [`Plain`] takes,
    /// and the bounds of the triangles not culled add up to at least
    /// [`DEFER_MIN_LAYERS`] times the clip rectangle). Decides the speed only,
    /// never the bytes.
    fn plan(&self, fb: &Framebuffer) -> Plan {
        let nbands = ((fb.height.max(0) + BAND_ROWS - 1) / BAND_ROWS) as usize;
        let clip = self.clip.intersect(&fb.bounds());
        if nbands <= 1 || self.store.tris.is_empty() || clip.is_empty() {
            return Plan::default();
        }
        let (mean, mean_drawn) = self.mean_areas(fb.bounds());
        let len = self.store.tris.len() as f32;
        let total = mean * len;
        let bands = total >= PARALLEL_MIN_PIXELS as f32 && mean >= PARALLEL_MIN_MEAN_PIXELS;
        let area = (clip.x1 - clip.x0) as f32 * (clip.y1 - clip.y0) as f32;
        let defer = bands
            && self.tex.is_none()
            && self.store.lits.is_empty()
            && Plain::allows(&self.ops, fb.has_depth())
            && mean_drawn * len >= DEFER_MIN_LAYERS * area;
        Plan { bands, defer }
    }

    /// [`TriangleBin::flush`] on `pool` (`None`: on the calling thread); a worker
    /// of the pool may call it.
    pub fn flush_in(
        &mut self,
        fb: &mut Framebuffer,
        pool: Option<&Arc<rayon::ThreadPool>>,
    ) -> bool {
        self.flush_in_then(fb, pool, None)
    }

    /// [`TriangleBin::flush_in`], then `then` as for [`TriangleBin::flush_then`].
    pub fn flush_in_then(
        &mut self,
        fb: &mut Framebuffer,
        pool: Option<&Arc<rayon::ThreadPool>>,
        then: Option<RowsDone>,
    ) -> bool {
        let plan = self.plan(fb);
        self.draw_planned(fb, pool, plan, then)
    }

    /// Draws everything recorded as `plan` says (in bands on `pool` if there
    /// is one), then `then` as for [`TriangleBin::flush_then`]; returns
    /// whether the pool drew it.
    fn draw_planned(
        &mut self,
        fb: &mut Framebuffer,
        pool: Option<&Arc<rayon::ThreadPool>>,
        plan: Plan,
        then: Option<RowsDone>,
    ) -> bool {
        self.light_pending();
        // Bands for the pool, and for deferred drawing (whose per-pixel ids
        // then stay in cache) on one thread too.
        let Plan { bands, defer } = plan;
        let parallel = pool.is_some() && bands;
        let clear = self.clear.take();
        if !(parallel || defer) {
            if let Some(clear) = &clear {
                clear_in(fb, clear, pool.map(|p| &**p));
            }
            self.draw_all(fb);
            self.store.clear();
            if let Some(then) = then {
                then(0, fb.height, &fb.color);
            }
            return false;
        }
        self.measure(fb);
        let nbands = ((fb.height.max(0) + BAND_ROWS - 1) / BAND_ROWS) as usize;
        let mut lists = std::mem::take(&mut self.store.bands);
        lists.resize_with(lists.len().max(nbands), Vec::new);
        for l in &mut lists {
            l.clear();
        }
        for (i, r) in self.store.bounds.iter().enumerate() {
            if r.is_empty() {
                continue;
            }
            let (b0, b1) = (
                (r.y0 / BAND_ROWS) as usize,
                ((r.y1 - 1) / BAND_ROWS) as usize,
            );
            for l in &mut lists[b0..=b1] {
                l.push(i as u32);
            }
        }
        let mut bands = fb.bands(BAND_ROWS);
        let this = &*self;
        let draw_band = |band: &mut Band, list: &Vec<u32>| {
            if let Some(clear) = &clear {
                band.clear(clear);
            }
            if defer {
                deferred::with(band, |d| {
                    for &i in list {
                        this.draw(d, &this.store.tris[i as usize]);
                    }
                })
            } else {
                for &i in list {
                    this.draw(band, &this.store.tris[i as usize]);
                }
            }
            if let Some(then) = then {
                let (y0, y1) = band.rows();
                then(y0, y1, band.colors());
            }
        };
        match pool.filter(|_| parallel) {
            Some(pool) => pool.install(|| {
                bands
                    .par_iter_mut()
                    .zip(lists.par_iter())
                    .with_max_len(1)
                    .for_each(|(band, list)| draw_band(band, list))
            }),
            None => {
                for (band, list) in bands.iter_mut().zip(lists.iter()) {
                    draw_band(band, list);
                }
            }
        }
        drop(bands);
        self.store.bands = lists;
        self.store.clear();
        parallel
    }

    /// About how many pixels the bounds of a triangle cover on average within
    /// the clip rectangle and `bounds` (a framebuffer's), from the unsnapped
    /// vertices of at most [`MEAN_SAMPLE`] triangles spread over the bin (NaN counts as nothing):
    /// decides how to schedule the drawing, never what is drawn.
    pub fn mean_area(&self, bounds: Rect) -> f32 {
        self.mean_areas(bounds).0
    }

    /// [`Self::mean_area`], and the same with the triangles their mesh's face
    /// rule culls counted as nothing (a bin culled before lighting holds
    /// none of those; one culled when drawn holds them all).
    fn mean_areas(&self, bounds: Rect) -> (f32, f32) {
        let clip = self.clip.intersect(&bounds);
        let (cx0, cy0, cx1, cy1) = (
            clip.x0 as f32,
            clip.y0 as f32,
            clip.x1 as f32,
            clip.y1 as f32,
        );
        let verts = &self.store.verts;
        let (mut total, mut drawn) = (0.0f32, 0.0f32);
        // Evenly spread over the bin (a sphere's first triangles are its pole's).
        let tris = &self.store.tris;
        let step = tris.len().div_ceil(MEAN_SAMPLE).max(1);
        let mut count = 0usize;
        for t in tris.iter().step_by(step) {
            count += 1;
            let mut b = [
                f32::INFINITY,
                f32::INFINITY,
                f32::NEG_INFINITY,
                f32::NEG_INFINITY,
            ];
            for &i in &t.v {
                if let Some(v) = verts.get(i as usize) {
                    b = [b[0].min(v.x), b[1].min(v.y), b[2].max(v.x), b[3].max(v.y)];
                }
            }
            let w = (b[2].min(cx1) - b[0].max(cx0) + 1.0).max(0.0);
            let h = (b[3].min(cy1) - b[1].max(cy0) + 1.0).max(0.0);
            total += w * h;
            let culled = self.store.meshes.get(t.mesh as usize).is_some_and(|m| {
                self.vertices(t)
                    .is_none_or(|v| m.rule.facing(area3(v)).is_none())
            });
            if !culled {
                drawn += w * h;
            }
        }
        let n = count.max(1) as f32;
        (total / n, drawn / n)
    }

    /// Computes, for every triangle, rows (within the clip rectangle and `fb`)
    /// holding all it can cover into [`Storage::bounds`] (whole rows: bands are
    /// rows), from its unsnapped vertices; none for a mesh triangle its face
    /// rule culls (the test [`TriangleBin::draw`] makes first, on the same
    /// values), which then no band lists.
    fn measure(&mut self, fb: &Framebuffer) {
        let clip = self.clip.intersect(&fb.bounds());
        let mut bounds = std::mem::take(&mut self.store.bounds);
        bounds.clear();
        let verts = &self.store.verts;
        for t in &self.store.tris {
            if let Some(m) = self.store.meshes.get(t.mesh as usize) {
                let culled = self
                    .vertices(t)
                    .is_none_or(|v| m.rule.facing(area3(v)).is_none());
                if culled {
                    bounds.push(Rect::EMPTY);
                    continue;
                }
            }
            let ys = t.v.map(|i| verts.get(i as usize).map_or(f32::NAN, |v| v.y));
            // Rows a covered pixel centre can lie in: snapping moves a vertex by at
            // most 1/512 of a pixel, so one pixel of margin holds them all. A
            // vertex that is not finite gives the whole clip rectangle.
            let (lo, hi) = (ys[0].min(ys[1]).min(ys[2]), ys[0].max(ys[1]).max(ys[2]));
            let r = if ys.iter().all(|y| y.is_finite()) {
                Rect {
                    x0: clip.x0,
                    y0: ((lo - 1.0).floor() as i32).max(clip.y0),
                    x1: clip.x1,
                    y1: ((hi + 1.0).ceil() as i32).saturating_add(1).min(clip.y1),
                }
            } else {
                clip
            };
            bounds.push(if r.is_empty() { Rect::EMPTY } else { r });
        }
        self.store.bounds = bounds;
    }
}

/// Gives vertex `id` of `verts` (if there is one) the colours `c`.
#[inline(always)]
fn set_color(verts: &mut [WinVertex], id: u32, c: &crate::core::lighting::LitColor) {
    if let Some(v) = verts.get_mut(id as usize) {
        v.color = c.primary;
        v.spec = c.secondary;
    }
}

impl Drop for TriangleBin<'_> {
    /// Hands the storage back for the next batch (whatever was not flushed is dropped).
    fn drop(&mut self) {
        let store = std::mem::take(&mut self.store);
        // During thread teardown the storage may already be gone; then it is freed.
        let _ = STORAGE.try_with(|s| *s.borrow_mut() = store);
    }
}

/// Triangles for the tests of the bins and the frame queue.
#[cfg(test)]
pub(crate) mod test_support {
    use super::*;

    /// `n` deterministic pseudo-random triangles within `w` x `h` (some reaching
    /// outside), triangle `i` about `size(i)` pixels across, from `seed`.
    pub fn triangles(
        n: usize,
        w: f32,
        h: f32,
        seed: u64,
        size: impl Fn(usize) -> f32,
    ) -> Vec<[WinVertex; 3]> {
        let mut s = seed;
        let mut next = move || {
            s = s
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            (s >> 40) as f32 / (1u64 << 24) as f32
        };
        (0..n)
            .map(|i| {
                let size = size(i);
                let (cx, cy) = (next() * w, next() * h);
                [0; 3].map(|_| WinVertex {
                    x: cx + (next() - 0.5) * size,
                    y: cy + (next() - 0.5) * size,
                    z: next(),
                    inv_w: 0.5 + next(),
                    color: Vec4::new(next(), next(), next(), 1.0),
                    spec: Vec4::ZERO,
                    fog: 0.0,
                    tex: Vec4::ZERO,
                })
            })
            .collect()
    }

    /// Draws triangle `t` at once, smooth-shaded, the reference the bins are
    /// compared with.
    pub fn draw_now<T: PixelTarget>(fb: &mut T, ops: &FragmentOps, clip: Rect, t: &[WinVertex; 3]) {
        draw_lit_triangle(
            fb,
            ops,
            clip,
            [&t[0], &t[1], &t[2]],
            Shading::Smooth,
            None,
            None,
        );
    }
}

#[cfg(test)]
mod tests {
    use super::test_support::{draw_now, triangles};
    use super::*;
    use crate::core::types::CompareFunc;

    #[test]
    fn banded_drawing_equals_drawing_each_triangle_in_order() {
        let ops = FragmentOps::simple(Some(CompareFunc::LessEqual));
        let (w, h) = (300, 203);
        // Big overlapping triangles, then many small ones; some reach outside the target.
        let mut tris = triangles(40, w as f32, h as f32, 7, |_| 400.0);
        tris.extend(triangles(3000, w as f32, h as f32, 8, |_| 6.0));
        let clip = Rect {
            x0: -5,
            y0: 3,
            x1: 290,
            y1: 400,
        };
        let mut want = Framebuffer::new(w, h, 24);
        want.clear_depth(want.bounds(), 1.0);
        for t in &tris {
            draw_now(&mut want, &ops, clip, t);
        }
        assert!(want.color.iter().filter(|p| p[3] != 0).count() > 40000);
        for threads in [1, 2, 3, 7] {
            pool::set_thread_count(Some(threads));
            let mut fb = Framebuffer::new(w, h, 24);
            fb.clear_depth(fb.bounds(), 1.0);
            let mut bin = TriangleBin::new(ops, clip, None);
            for t in &tris {
                bin.push([&t[0], &t[1], &t[2]], Shading::Smooth, None);
            }
            assert_eq!(bin.flush(&mut fb), threads > 1, "{threads} threads");
            assert!(fb.color == want.color, "colour, {threads} threads");
            assert!(fb.depth == want.depth, "depth, {threads} threads");
            // Empty now: a second flush draws nothing.
            assert!(!bin.flush(&mut fb));
        }
        pool::set_thread_count(None);
    }

    /// Meshes of every facing (culling, front face, two-sided, flat) drawn
    /// through the eight-at-a-time rejection (`draw_all`) give the bytes of
    /// drawing each of their triangles on its own: tiny, large, degenerate
    /// and non-finite triangles, ids outside the bin, and runs of eight cut by
    /// a plain triangle or by the next mesh.
    #[test]
    fn meshes_drawn_through_rejection_equal_each_triangle_drawn_alone() {
        let (w, h) = (96, 80);
        let clip = Rect {
            x0: 2,
            y0: -3,
            x1: 90,
            y1: 77,
        };
        let culls = [
            None,
            Some(Face::Back),
            Some(Face::Front),
            Some(Face::FrontAndBack),
        ];
        let mut drawn_cases = 0;
        for case in 0..32u64 {
            let facing = Facing {
                front_face: if case & 1 == 0 {
                    FrontFace::Ccw
                } else {
                    FrontFace::Cw
                },
                cull: culls[(case as usize >> 1) % 4],
                two_side: case & 8 != 0,
                flat: case & 16 != 0,
            };
            let mut verts: Vec<WinVertex> =
                triangles(500, w as f32, h as f32, 40 + case, |i| match i % 9 {
                    0 => 40.0,
                    1 => 9.0,
                    _ => 2.5,
                })
                .concat();
            verts[37].x = f32::NAN;
            verts[100].y = f32::INFINITY;
            verts[200] = verts[201];
            // The colour sum with a secondary colour, a colour mask, and 1/w
            // too far apart for planes (the weights) now and then.
            let mut ops = FragmentOps::simple(Some(CompareFunc::Less));
            ops.color_sum = case % 3 != 1;
            if case % 5 == 2 {
                ops.color_mask = [true, false, true, true];
            }
            for (i, v) in verts.iter_mut().enumerate() {
                v.spec = Vec4::new(0.3, 0.1 * (i % 5) as f32, 0.6, 0.0);
                if i % 13 == 4 {
                    v.inv_w *= 3e4;
                }
            }
            let back = |v: WinVertex| WinVertex {
                color: Vec4::new(v.color.z, v.color.x, 0.25, 1.0),
                ..v
            };
            let record = || {
                let mut bin = TriangleBin::new(ops, clip, None);
                for part in [0..700, 700..1500] {
                    let n = verts.len();
                    let m = bin.mesh(n, facing, |i, b| if b { back(verts[i]) } else { verts[i] });
                    for k in part {
                        // Separate triangles, strip-like neighbours and, rarely,
                        // an id past every recorded vertex.
                        let a = (k * 3) % (n - 2);
                        let v = match k % 11 {
                            0 => [a, a + 1, 10 * n],
                            1..=4 => [a / 2, a / 2 + 1, a / 2 + 2],
                            _ => [a, a + 1, a + 2],
                        };
                        bin.mesh_triangle(m, v, v[2].min(n - 1));
                    }
                    let t = &verts[3..6];
                    bin.push([&t[0], &t[1], &t[2]], Shading::Smooth, None);
                }
                bin
            };
            let fresh = || {
                let mut fb = Framebuffer::new(w, h, 24);
                fb.clear_depth(fb.bounds(), 1.0);
                fb
            };
            let mut want = fresh();
            let bin = record();
            for t in &bin.store.tris {
                bin.draw(&mut want, t);
            }
            drop(bin);
            // At once (the rejection), in bands on two threads, deferred.
            let two = pool::pool(2);
            let plans = [
                (Plan::default(), None),
                (
                    Plan {
                        bands: true,
                        defer: false,
                    },
                    two.as_ref(),
                ),
                (
                    Plan {
                        bands: true,
                        defer: true,
                    },
                    None,
                ),
            ];
            for (plan, pool) in plans {
                let mut got = fresh();
                record().draw_planned(&mut got, pool, plan, None);
                assert!(got.color == want.color, "colour, case {case}, {plan:?}");
                assert!(got.depth == want.depth, "depth, case {case}, {plan:?}");
            }
            drawn_cases += (want.color.iter().filter(|p| p[3] != 0).count() > 500) as u32;
        }
        // Every case but those culling both faces draws plenty.
        assert_eq!(drawn_cases, 24);
    }

    /// A bin starts with room for a frame's records, so that recording its first
    /// triangles copies nothing; once the storage has grown it keeps its size.
    #[test]
    fn a_bin_starts_with_room_for_a_frame_of_records() {
        let ops = FragmentOps::simple(None);
        let fb = Framebuffer::new(64, 64, 0);
        let bin = TriangleBin::new(ops, fb.bounds(), None);
        assert!(bin.store.verts.capacity() >= FIRST_ROOM);
        assert!(bin.store.tris.capacity() >= FIRST_ROOM);
        let mut grown = Storage::default();
        grown.verts.reserve_exact(3 * FIRST_ROOM);
        grown.make_first_room();
        assert!(grown.verts.capacity() >= 3 * FIRST_ROOM);
        assert!(grown.tris.capacity() >= FIRST_ROOM);
    }

    /// A bin of many layers of large triangles is drawn deferred, in bands on
    /// any thread count, and gives the bytes of drawing each triangle at once:
    /// flat and smooth, a colour mask, the colour sum, and triangles with
    /// ill-conditioned `1/w` (the general path) among them.
    #[test]
    fn deferred_bins_draw_the_bytes_of_drawing_each_triangle_in_order() {
        let mut ops = FragmentOps::simple(Some(CompareFunc::LessEqual));
        ops.color_mask = [true, false, true, true];
        ops.color_sum = true;
        let (w, h) = (211, 157);
        let mut tris = triangles(90, w as f32, h as f32, 11, |_| 500.0);
        for (i, t) in tris.iter_mut().enumerate() {
            for v in t.iter_mut() {
                v.spec = Vec4::new(0.2, 0.1 * (i % 4) as f32, 0.3, 0.0);
            }
            if i.is_multiple_of(17) {
                t[0].inv_w *= 40.0; // beyond the plane ratio: the general path
            }
            if i % 5 == 1 {
                // Shrunk about its first vertex to a few pixels: a small or
                // medium box (`small`), deferred by the per-pixel path.
                let (x0, y0) = (t[0].x, t[0].y);
                let k = [0.004, 0.008, 0.012][i % 3];
                for v in t.iter_mut() {
                    v.x = x0 + (v.x - x0) * k;
                    v.y = y0 + (v.y - y0) * k;
                }
            }
        }
        let shading = |i: usize| {
            if i.is_multiple_of(3) {
                Shading::Flat {
                    color: Vec4::new(0.9, 0.2, 0.4, 1.0),
                    spec: Vec4::new(0.1, 0.3, 0.0, 0.0),
                }
            } else {
                Shading::Smooth
            }
        };
        let clip = Rect {
            x0: 3,
            y0: -4,
            x1: 205,
            y1: 150,
        };
        let start = |fb: &mut Framebuffer| {
            fb.clear_color(fb.bounds(), [10, 20, 30, 40], [true; 4]);
            fb.clear_depth(fb.bounds(), 0.9);
        };
        let mut want = Framebuffer::new(w, h, 24);
        start(&mut want);
        for (i, t) in tris.iter().enumerate() {
            let v = [&t[0], &t[1], &t[2]];
            draw_lit_triangle(&mut want, &ops, clip, v, shading(i), None, None);
        }
        for threads in [1, 2, 3] {
            pool::set_thread_count(Some(threads));
            let mut fb = Framebuffer::new(w, h, 24);
            start(&mut fb);
            let mut bin = TriangleBin::new(ops, clip, None);
            for (i, t) in tris.iter().enumerate() {
                bin.push([&t[0], &t[1], &t[2]], shading(i), None);
            }
            let plan = bin.plan(&fb);
            assert!(plan.bands && plan.defer, "not deferred: {plan:?}");
            // Each band's finished rows are handed on once, as they end up.
            let seen = std::sync::Mutex::new(vec![Vec::new(); h as usize]);
            let then = |y0: i32, y1: i32, px: &[[u8; 4]]| {
                assert_eq!(px.len(), (y1 - y0) as usize * w as usize);
                let mut seen = seen.lock().unwrap();
                for y in y0..y1 {
                    let at = (y - y0) as usize * w as usize;
                    seen[y as usize].push(px[at..at + w as usize].to_vec());
                }
            };
            assert_eq!(
                bin.flush_then(&mut fb, Some(&then)),
                threads > 1,
                "{threads} threads"
            );
            assert!(fb.color == want.color, "colour, {threads} threads");
            assert!(fb.depth == want.depth, "depth, {threads} threads");
            for (y, rows) in seen.into_inner().unwrap().iter().enumerate() {
                let at = y * w as usize;
                assert_eq!(rows.len(), 1, "row {y} handed on {} times", rows.len());
                assert!(rows[0] == want.color[at..at + w as usize], "row {y}");
            }
        }
        pool::set_thread_count(None);
    }

    /// A bin drawn on the calling thread, and an empty one, hand every row on
    /// once, when it is drawn.
    #[test]
    fn unbanded_and_empty_flushes_hand_every_row_on_once() {
        let ops = FragmentOps::simple(None);
        let (w, h) = (40, 23);
        let t = triangles(4, w as f32, h as f32, 5, |_| 10.0);
        for tris in [&t[..], &[]] {
            let mut fb = Framebuffer::new(w, h, 0);
            let mut bin = TriangleBin::new(ops, fb.bounds(), None);
            for t in tris {
                bin.push([&t[0], &t[1], &t[2]], Shading::Smooth, None);
            }
            let mut want = fb.clone();
            for t in tris {
                let v = [&t[0], &t[1], &t[2]];
                draw_lit_triangle(&mut want, &ops, fb.bounds(), v, Shading::Smooth, None, None);
            }
            let calls = std::sync::Mutex::new(Vec::new());
            let then = |y0: i32, y1: i32, px: &[[u8; 4]]| {
                calls.lock().unwrap().push((y0, y1, px.to_vec()));
            };
            assert!(!bin.flush_then(&mut fb, Some(&then)));
            let calls = calls.into_inner().unwrap();
            assert_eq!(calls.len(), 1);
            assert_eq!((calls[0].0, calls[0].1), (0, h));
            assert!(calls[0].2 == want.color && fb.color == want.color);
            assert_eq!(tris.is_empty(), want.color.iter().all(|p| *p == [0; 4]));
        }
    }

    #[test]
    fn small_batches_and_degenerate_triangles_stay_on_the_calling_thread() {
        pool::set_thread_count(Some(2));
        let ops = FragmentOps::simple(None);
        let mut fb = Framebuffer::new(64, 64, 0);
        let mut bin = TriangleBin::new(ops, fb.bounds(), None);
        let t = triangles(4, 64.0, 64.0, 7, |_| 10.0);
        for t in &t {
            bin.push([&t[0], &t[1], &t[2]], Shading::Smooth, None);
        }
        // Zero area, NaN and infinite positions are dropped or drawn as the triangle code does.
        let mut bad = t[0];
        bad[1] = bad[0];
        bin.push([&bad[0], &bad[1], &bad[2]], Shading::Smooth, None);
        bad[1].x = f32::NAN;
        bin.push([&bad[0], &bad[1], &bad[2]], Shading::Smooth, None);
        bad[1].x = f32::INFINITY;
        bin.push([&bad[0], &bad[1], &bad[2]], Shading::Smooth, None);
        assert!(!bin.flush(&mut fb));
        assert!(fb.color.iter().any(|p| p[3] != 0));
        // A zero-sized framebuffer.
        let mut empty = Framebuffer::new(0, 0, 16);
        let mut bin = TriangleBin::new(ops, empty.bounds(), None);
        bin.push([&t[0][0], &t[0][1], &t[0][2]], Shading::Smooth, None);
        assert!(!bin.flush(&mut empty));
        pool::set_thread_count(None);
    }
}
