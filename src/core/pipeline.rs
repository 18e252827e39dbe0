//! The vertex pipeline over one batch: transform (OpenGL 1.5, section 2.11),
//! normal transformation with `GL_NORMALIZE`/`GL_RESCALE_NORMAL` (2.11.3),
//! lighting (2.14), then primitive assembly, clipping (2.12), facing and culling
//! (3.5.1), and rasterization. Data flows one way; nothing here calls back up
//! into the API layer.
//!
//! Every stage runs over the whole batch in structure-of-arrays form, with
//! buffers that live in the context and are reused across batches (no
//! per-vertex allocation).

use super::assemble::{assemble, triangles, Assembled, QuadSplit};
use super::clip::{
    clip_line, clip_triangle, ClipPlanes, ClipVertex, Polygon, MAX_CLIP_PLANES, MAX_POLY,
    NUM_ATTRS, NUM_LIT_ATTRS,
};
use super::context::{Cap, Context, LightingPath, RasterState};
use super::cull;
use super::light::Materials;
use super::lighting::approx::ApproxCache;
use super::lighting::later::DrawnVertices;
use super::lighting::{clamp01, general, normalize_or_zero, LitColor, Vertices};
use super::matrix::inverse_or_identity;
use super::record::{record_kept, record_triangles};
use super::shared_vertices::{Kept, Probe, SharedVertices};
use super::types::{PolygonMode, Primitive, ShadeModel};
use super::window::{self, outcode, WindowMap};
use crate::raster::bin::{Facing, TriangleBin, VertexId};
use crate::raster::fragment::{Blend, Fog, FragmentOps, LineStipple};
use crate::raster::frame::FrameSlot;
use crate::raster::framebuffer::Framebuffer;
use crate::raster::line::draw_line;
use crate::raster::point::draw_point;
use crate::raster::shade::{FragmentLighting, LitVertex};
use crate::raster::{FaceRule, Rect, Shading, TexStage, WinVertex};
use glam::{Mat3, Vec3, Vec4};

/// Per-batch working arrays, reused across batches.
#[derive(Default, Debug)]
pub struct PipelineBuffers {
    eye: Vec<Vec4>,
    clip: Vec<Vec4>,
    normals: Vec<Vec3>,
    front: Vec<LitColor>,
    back: Vec<LitColor>,
    dist: Vec<[f32; MAX_CLIP_PLANES]>,
    /// Window-space vertices and clip outcodes, computed once per vertex so that
    /// triangles needing no clipping (nearly all) skip the clipper entirely.
    pre: Vec<Win>,
    /// Per-vertex scratch of primitive assembly (boxed and taken out as
    /// [`Context::pipe`] is).
    assembly: Option<Box<AssemblyScratch>>,
    /// Texture coordinates after generation and the texture matrix (section 2.10.2).
    texcoords: Vec<Vec4>,
    /// Per-fragment lighting (`LightingPath::PerPixel`): `pre` with the lighting
    /// attributes, and the materials of each `glMaterial` segment (first vertex, materials).
    pre_lit: Vec<Win<NUM_LIT_ATTRS>>,
    lit_materials: Vec<(usize, Materials)>,
    /// The approximate lighting path's tables and scratch (`LightingPath::Approx`).
    approx: ApproxCache,
}

/// Per-vertex arrays of primitive assembly, reused across batches.
#[derive(Default, Debug)]
struct AssemblyScratch {
    /// Clip outcodes.
    codes: Vec<u16>,
    /// Window position and 1/w of each vertex inside the view volume (the
    /// triangles queued for the frame take their attributes from the pipeline
    /// arrays directly).
    pos: Vec<Vec4>,
    /// Ids of the vertices (front, back face) in the frame's queued bin.
    ids: Vec<[VertexId; 2]>,
    /// Whether `codes` and `pos` hold this batch's values already (computed
    /// with the culling before lighting, [`drawn_vertices`]).
    positioned: bool,
    /// Per vertex: 1 where a triangle that is drawn uses it ([`drawn_vertices`]).
    drawn: Vec<u8>,
    /// The window x and y of each vertex inside the view volume (`pos`'s, for
    /// the facing decided before lighting).
    xs: Vec<f32>,
    ys: Vec<f32>,
    /// Bit `k % 8` of byte `k / 8`: triangle `k` of the batch is drawn, when
    /// `kept_valid` ([`drawn_vertices`] decided it; the others are culled and
    /// not even recorded).
    kept: Vec<u8>,
    kept_valid: bool,
    /// With `kept`: the drawn vertices in order (those the bin records), and
    /// each batch vertex's place among them.
    order: Vec<u32>,
    remap: Vec<u32>,
    /// The kept triangles' numbers (`kept`'s set bits), for [`record_kept`].
    kept_list: Vec<u32>,
    /// Whether the batch's vertices are left unlit, for its bin to light
    /// ([`may_light_later`]), and whether it lights them right away.
    light_later: bool,
    light_now: bool,
    /// The vertices the previous strip recorded, for the next one to share
    /// (`core::shared_vertices`), and whether this batch's are to be kept
    /// (their key is).
    shared: SharedVertices,
    keep_shared: bool,
}

/// A batch vertex not recorded in the queued bin yet.
const NO_ID: VertexId = VertexId::MAX;

/// Largest window coordinate magnitude the guard band lets through unclipped.
const GUARD_BAND_PIXELS: f32 = 16384.0;

/// Transforms, lights and draws the context's current batch as `prim`.
pub fn draw_batch(ctx: &mut Context, prim: Primitive) {
    let n = ctx.batch.len();
    if n == 0 {
        return;
    }
    let mut pipe = ctx.pipe.take().unwrap_or_default();
    let mut scratch = pipe.assembly.take().unwrap_or_default();
    transform(ctx, &mut pipe);
    user_clip_distances(ctx, &mut pipe);
    if ctx.lighting().enabled {
        // Culling decided first: the vertices of culled triangles go unlit.
        let drawn = drawn_vertices(ctx, &pipe, prim, &mut scratch);
        transform_normals(ctx, &mut pipe);
        scratch.light_later = drawn && may_light_later(ctx, &scratch);
        if scratch.light_later {
            // The drawn vertices are lit together into the mesh: before its
            // bin is drawn, or (`light_now`) as soon as it is recorded.
            scratch.light_now = !ctx.fb.lights_later();
            ctx.ensure_compiled();
            unlit(&mut pipe, n, ctx.lighting().model.two_side);
        } else {
            light(ctx, &mut pipe, drawn.then_some(&scratch.drawn[..]));
        }
    } else {
        scratch.positioned = false;
        // Not this batch's: texture generation computes them if it needs them.
        pipe.normals.clear();
        pipe.front.clear();
        pipe.front.extend(ctx.batch.colors.iter().map(|c| LitColor {
            primary: clamp01(*c),
            secondary: Vec4::ZERO,
        }));
    }
    texture_coordinates(ctx, &mut pipe);
    let mut pre = std::mem::take(&mut pipe.pre);
    if per_pixel_lighting(ctx) {
        let mut pre_lit = std::mem::take(&mut pipe.pre_lit);
        rasterize(ctx, &pipe, prim, &mut pre_lit, &mut scratch);
        pipe.pre_lit = pre_lit;
    } else {
        rasterize(ctx, &pipe, prim, &mut pre, &mut scratch);
    }
    pipe.pre = pre;
    if std::mem::take(&mut scratch.keep_shared) {
        let s = &mut scratch;
        s.shared.keep(Kept {
            pos: &mut s.pos,
            eye: &mut pipe.eye,
            normals: &mut pipe.normals,
            drawn: &mut s.drawn,
            remap: &mut s.remap,
        });
    }
    pipe.assembly = Some(scratch);
    ctx.pipe = Some(pipe);
}

fn transform(ctx: &Context, pipe: &mut PipelineBuffers) {
    let mv = *ctx.modelview.top();
    // Clip coordinates from the combined matrix, as Mesa's fixed-function
    // vertex program computes them (the rounding matters to depth ties).
    let mvp = *ctx.projection.top() * mv;
    super::transform::positions(
        &mv,
        &mvp,
        &ctx.batch.positions,
        &mut pipe.eye,
        &mut pipe.clip,
    );
}

/// Section 2.11.3: normals by the inverse transpose of the modelview's upper 3x3,
/// then normalized or rescaled. A zero normal stays zero under `GL_NORMALIZE`
/// (Mesa: lighting then gives emission and ambient terms only).
fn transform_normals(ctx: &Context, pipe: &mut PipelineBuffers) {
    let nm = ctx.scratch.normal_matrix.get(ctx.modelview.top());
    let mode = if ctx.normalize {
        super::transform::NormalMode::Normalize
    } else if ctx.rescale_normal {
        super::transform::NormalMode::Rescale
    } else {
        super::transform::NormalMode::AsIs
    };
    super::transform::normals(&nm, mode, &ctx.batch.normals, &mut pipe.normals);
}

/// Whether a batch whose culling [`drawn_vertices`] decided may leave its
/// lighting to the bin it is queued in (`core::lighting::later`): it is
/// recorded as a mesh of its drawn vertices with colours alone (the kept
/// triangles known, no fog distance, no texture coordinates), lit by the
/// compiled routine with one set of materials (no `glMaterial` inside it).
fn may_light_later(ctx: &Context, scratch: &AssemblyScratch) -> bool {
    scratch.kept_valid
        && ctx.lighting_path == LightingPath::Compiled
        && ctx.batch.material_events.is_empty()
        && !ctx.is_enabled(Cap::Other(GL_FOG))
        && !texturing(ctx)
}

/// Colour arrays of the batch's length for the `n` vertices of a batch lit
/// into its mesh (both faces with two-sided lighting). Their values are not
/// read: the mesh takes its colours from `core::lighting::later`, so they
/// keep whatever they held (no clearing, which cost a pass over them).
fn unlit(pipe: &mut PipelineBuffers, n: usize, two_side: bool) {
    pipe.front.resize(n, LitColor::ZERO);
    pipe.back
        .resize(if two_side { n } else { 0 }, LitColor::ZERO);
}

/// Lights every vertex (only those `drawn` marks, when it is given; the others
/// keep zero colours, which no drawn primitive reads), splitting the batch
/// where `glMaterial` was called inside it.
fn light(ctx: &mut Context, pipe: &mut PipelineBuffers, drawn: Option<&[u8]>) {
    let n = ctx.batch.len();
    let two_side = ctx.lighting().model.two_side;
    pipe.front.clear();
    pipe.front.resize(
        n,
        LitColor {
            primary: Vec4::ZERO,
            secondary: Vec4::ZERO,
        },
    );
    pipe.back.clear();
    if two_side {
        pipe.back.resize(
            n,
            LitColor {
                primary: Vec4::ZERO,
                secondary: Vec4::ZERO,
            },
        );
    }
    // Replay the batch's glMaterial events from the current materials (the
    // context applies them to its state after the batch is drawn).
    let events = std::mem::take(&mut ctx.batch.material_events);
    let mut mats = ctx.lighting().materials;
    let mut start = 0;
    let mut ev = events.iter().peekable();
    while start < n {
        while let Some((_, face, param)) = ev.next_if(|e| e.0 <= start) {
            mats.apply(*face, *param);
        }
        let end = ev.peek().map_or(n, |e| e.0.min(n));
        match drawn {
            None => light_segment(ctx, pipe, &mats, start, end, two_side),
            Some(drawn) => {
                // Runs of drawn vertices (a strip's or a mesh's visible side is
                // mostly one run), each lit as its own segment.
                let mut i = start;
                while i < end {
                    let Some(a) = (i..end).find(|&k| drawn[k] != 0) else {
                        break;
                    };
                    let b = (a..end).find(|&k| drawn[k] == 0).unwrap_or(end);
                    light_segment(ctx, pipe, &mats, a, b, two_side);
                    i = b;
                }
            }
        }
        start = end;
    }
    ctx.batch.material_events = events;
}

fn light_segment(
    ctx: &mut Context,
    pipe: &mut PipelineBuffers,
    mats: &Materials,
    s: usize,
    e: usize,
    two_side: bool,
) {
    if s >= e {
        return;
    }
    ctx.ensure_compiled();
    let eye = &pipe.eye[s..e];
    let normals = &pipe.normals[s..e];
    let colors = &ctx.batch.colors[s..e];
    match ctx.lighting_path {
        LightingPath::Compiled => {
            let compiled = ctx.compiled.as_ref().expect("compiled above");
            let scratch = &mut ctx.scratch;
            compiled.run(
                &mats.front,
                false,
                Vertices::new(eye, normals, colors),
                scratch,
                &mut pipe.front[s..e],
            );
            if two_side {
                compiled.run(
                    &mats.back,
                    true,
                    Vertices::new(eye, normals, colors),
                    scratch,
                    &mut pipe.back[s..e],
                );
            }
        }
        LightingPath::Approx => {
            let approx = &mut pipe.approx;
            approx.prepare_at(ctx.lighting(), ctx.lighting_generation);
            approx.run(
                &mats.front,
                false,
                Vertices::new(eye, normals, colors),
                &mut pipe.front[s..e],
            );
            if two_side {
                approx.run(
                    &mats.back,
                    true,
                    Vertices::new(eye, normals, colors),
                    &mut pipe.back[s..e],
                );
            }
        }
        // PerPixel lights the vertices too (flat shading, lines and points use those
        // colours) and keeps each segment's materials for the per-fragment lighting.
        LightingPath::General | LightingPath::PerPixel => {
            if ctx.lighting_path == LightingPath::PerPixel {
                if s == 0 {
                    pipe.lit_materials.clear();
                }
                pipe.lit_materials.push((s, *mats));
            }
            let st = ctx.lighting();
            let cm = st.color_material;
            for i in 0..e - s {
                let mut m = *mats;
                if cm.enabled {
                    m.apply_color(cm.face, cm.mode, colors[i]);
                }
                pipe.front[s + i] =
                    general::light_vertex(&st.lights, &st.model, &m.front, eye[i], normals[i]);
                if two_side {
                    pipe.back[s + i] =
                        general::light_vertex(&st.lights, &st.model, &m.back, eye[i], -normals[i]);
                }
            }
        }
    }
}

const GL_TEXTURE_1D: u32 = 0x0DE0;
const GL_TEXTURE_2D: u32 = 0x0DE1;
const GL_TEXTURE_GEN_S: u32 = 0x0C60;

/// Whether texturing applies to this batch (an enabled, complete texture).
fn texturing(ctx: &Context) -> bool {
    let (e1, e2) = (
        ctx.is_enabled(Cap::Other(GL_TEXTURE_1D)),
        ctx.is_enabled(Cap::Other(GL_TEXTURE_2D)),
    );
    (e1 || e2) && ctx.textures.active_sampler(e1, e2).is_some()
}

/// Per-vertex texture coordinates: generated where `glTexGen` is enabled
/// (section 2.10.4), then transformed by the texture matrix.
fn texture_coordinates(ctx: &Context, pipe: &mut PipelineBuffers) {
    pipe.texcoords.clear();
    if !texturing(ctx) {
        return;
    }
    let gen: [bool; 4] =
        std::array::from_fn(|k| ctx.is_enabled(Cap::Other(GL_TEXTURE_GEN_S + k as u32)));
    let tm = *ctx.texture.top();
    let identity = tm == glam::Mat4::IDENTITY;
    let any_gen = gen.iter().any(|g| *g);
    let b = &ctx.batch;
    if any_gen && pipe.normals.len() != b.len() {
        // Sphere maps need eye-space normals even without lighting.
        let inv = inverse_or_identity(ctx.modelview.top());
        let m = Mat3::from_mat4(inv).transpose();
        pipe.normals.clear();
        pipe.normals
            .extend(b.normals.iter().map(|n| normalize_or_zero(m * *n)));
    }
    for i in 0..b.len() {
        let mut t = b.texcoords[i];
        if any_gen {
            t = ctx
                .textures
                .texgen(b.positions[i], pipe.eye[i], pipe.normals[i], t, gen);
        }
        if !identity {
            t = tm * t;
        }
        pipe.texcoords.push(t);
    }
}

fn user_clip_distances(ctx: &Context, pipe: &mut PipelineBuffers) {
    pipe.dist.clear();
    if ctx.clip_enabled == 0 {
        return;
    }
    let planes = ctx.clip_planes;
    let mask = ctx.clip_enabled;
    pipe.dist.extend(pipe.eye.iter().map(|e| {
        let mut d = [0.0; MAX_CLIP_PLANES];
        for (k, dk) in d.iter_mut().enumerate() {
            if mask & (1 << k) != 0 {
                *dk = planes[k].dot(*e);
            }
        }
        d
    }));
}

/// The viewport transform of `ctx` (section 2.11.1).
fn window_map(ctx: &Context) -> WindowMap {
    let v = &ctx.viewport;
    let (hw, hh) = (v.width as f32 * 0.5, v.height as f32 * 0.5);
    WindowMap {
        scale: Vec3::new(hw, hh, (v.far - v.near) * 0.5),
        offset: Vec3::new(v.x as f32 + hw, v.y as f32 + hh, (v.far + v.near) * 0.5),
    }
}

/// Whether this batch's filled polygons are lit per fragment (`GL_LITE_LIGHTING=perpixel`):
/// lit and smooth-shaded; flat shading keeps the provoking vertex's colour.
fn per_pixel_lighting(ctx: &Context) -> bool {
    ctx.lighting_path == LightingPath::PerPixel
        && ctx.lighting().enabled
        && ctx.raster.shade_model == ShadeModel::Smooth
}

/// The attributes a vertex is clipped with: the [`NUM_ATTRS`] every vertex has,
/// then, for per-fragment lighting (`N == NUM_LIT_ATTRS`), `lit()`.
#[inline(always)]
fn clip_attrs<const N: usize>(
    base: [Vec4; NUM_ATTRS],
    lit: impl FnOnce() -> [Vec4; 3],
) -> [Vec4; N] {
    let mut out = [Vec4::ZERO; N];
    out[..NUM_ATTRS].copy_from_slice(&base);
    if N == NUM_LIT_ATTRS {
        out[NUM_ATTRS..].copy_from_slice(&lit());
    }
    out
}

/// The materials of the `glMaterial` segment vertex `i` belongs to.
fn materials_at(segments: &[(usize, Materials)], i: usize) -> Option<&Materials> {
    let k = segments.partition_point(|(start, _)| *start <= i);
    segments.get(k.checked_sub(1)?).map(|(_, m)| m)
}

/// A clipped vertex in window space with both faces' colours (and, with
/// `N == NUM_LIT_ATTRS`, the per-fragment lighting attributes).
#[derive(Clone, Copy, Debug)]
struct Win<const N: usize = NUM_ATTRS> {
    pos: Vec3,
    inv_w: f32,
    attrs: [Vec4; N],
}

impl<const N: usize> Win<N> {
    /// The per-fragment lighting attributes (zero without them).
    fn lit_vertex(&self) -> LitVertex {
        self.attrs
            .get(NUM_ATTRS..NUM_LIT_ATTRS)
            .map_or(LitVertex::default(), LitVertex::from_attrs)
    }

    fn for_face(&self, back: bool) -> WinVertex {
        let k = if back { 2 } else { 0 };
        WinVertex {
            x: self.pos.x,
            y: self.pos.y,
            z: self.pos.z,
            inv_w: self.inv_w,
            color: self.attrs[k],
            spec: self.attrs[k + 1],
            fog: self.attrs[5].x,
            tex: self.attrs[4],
        }
    }
}

const GL_FOG: u32 = 0x0B60;
const GL_ALPHA_TEST: u32 = 0x0BC0;
const GL_BLEND: u32 = 0x0BE2;
const GL_SCISSOR_TEST: u32 = 0x0C11;
const GL_LINE_STIPPLE: u32 = 0x0B24;
const GL_POLYGON_STIPPLE: u32 = 0x0B42;
const GL_POLYGON_OFFSET_FILL: u32 = 0x8037;

/// The per-fragment state primitives of this batch are drawn with (chapter 4).
fn fragment_ops(ctx: &Context, lit: bool) -> FragmentOps {
    let f = &ctx.fragment;
    FragmentOps {
        depth_func: (f.depth_test && ctx.fb.has_depth()).then_some(f.depth_func),
        depth_write: f.depth_mask,
        color_mask: f.color_mask,
        color_sum: lit && ctx.lighting().model.separate_specular,
        fog: ctx.is_enabled(Cap::Other(GL_FOG)).then_some(Fog {
            mode: f.fog.mode,
            density: f.fog.density,
            start: f.fog.start,
            end: f.fog.end,
            color: f.fog.color,
        }),
        alpha_test: ctx
            .is_enabled(Cap::Other(GL_ALPHA_TEST))
            .then_some((f.alpha_func, f.alpha_ref)),
        blend: ctx.is_enabled(Cap::Other(GL_BLEND)).then_some(Blend {
            src: f.blend_src,
            dst: f.blend_dst,
            equation: f.blend_equation,
            constant: f.blend_color,
        }),
        stipple: None,
        offset: None,
    }
}

/// The planes triangles are clipped against: the view volume with a guard
/// band in x and y, and the enabled user planes (section 2.12).
fn triangle_planes(ctx: &Context) -> ClipPlanes {
    let vp = &ctx.viewport;
    // Two-sided lighting sends every triangle through Mesa's primitive pipeline,
    // whose clipper cuts x and y at the view volume itself, not at a guard band.
    // The cut moves the shared edges of neighbouring triangles by rounding, which
    // shows as single pixels taking the other triangle's flat colour (2.14.7/2.14.8).
    let guard = if ctx.lighting().enabled && ctx.lighting().model.two_side {
        0.0
    } else {
        GUARD_BAND_PIXELS
    };
    ClipPlanes {
        guard_x: (guard / (vp.width.max(1) as f32 * 0.5)).max(1.0),
        guard_y: (guard / (vp.height.max(1) as f32 * 0.5)).max(1.0),
        user_mask: ctx.clip_enabled,
    }
}

/// The planes points and lines are clipped against: the exact view volume (as
/// Mesa's draw module does) and the enabled user planes.
fn exact_planes(ctx: &Context) -> ClipPlanes {
    ClipPlanes {
        guard_x: 1.0,
        guard_y: 1.0,
        user_mask: ctx.clip_enabled,
    }
}

/// The diagonal quads are split along: Mesa's primitive pipeline (and with it
/// its quad split) is engaged for a batch when any vertex lies outside the view
/// volume (no guard band there), for two-sided lighting and for non-fill
/// polygon modes.
fn quad_split(ctx: &Context, pipe: &PipelineBuffers, prim: Primitive) -> QuadSplit {
    if prim != Primitive::Quads {
        return QuadSplit::Diagonal02;
    }
    let raster = &ctx.raster;
    let exact = exact_planes(ctx);
    let dist = |i: usize| pipe.dist.get(i).copied().unwrap_or([0.0; MAX_CLIP_PLANES]);
    let two_side = ctx.lighting().enabled && ctx.lighting().model.two_side;
    let needs_pipeline = two_side
        || raster.polygon_mode_front != PolygonMode::Fill
        || raster.polygon_mode_back != PolygonMode::Fill
        || (0..ctx.batch.len()).any(|i| {
            let v = ClipVertex {
                clip: pipe.clip[i],
                attrs: [Vec4::ZERO; NUM_ATTRS],
                dist: dist(i),
            };
            exact.outcode(&v) != 0
        });
    if needs_pipeline {
        QuadSplit::Diagonal13
    } else {
        QuadSplit::Diagonal02
    }
}

/// Culling before lighting (sections 2.14 and 3.5.1): when every triangle of
/// the batch will be queued as a mesh (filled, inside the view volume and its
/// guard band, no texture or per-fragment lighting) and culling is enabled,
/// marks in `scratch.drawn` the vertices of the triangles the face rule keeps
/// (each triangle's three and its provoking vertex), from the window positions
/// the bin decides facing from, by the same area and rule
/// ([`crate::raster::area3_xy`], [`FaceRule`]). The bin culls the others when
/// it draws them, so their vertices' colours are never read and need not be
/// computed. Returns whether the marks apply; `codes` and `pos` are computed
/// on the way ([`AssemblyScratch::positioned`]) whenever the batch is queued.
fn drawn_vertices(
    ctx: &Context,
    pipe: &PipelineBuffers,
    prim: Primitive,
    scratch: &mut AssemblyScratch,
) -> bool {
    scratch.positioned = false;
    scratch.kept_valid = false;
    let raster = &ctx.raster;
    let queued = ctx.queue_triangles
        && !per_pixel_lighting(ctx)
        && !texturing(ctx)
        && !matches!(
            prim,
            Primitive::Points | Primitive::Lines | Primitive::LineStrip | Primitive::LineLoop
        );
    if !queued || !raster.cull_enabled {
        return false;
    }
    let fill = raster.polygon_mode(true) == PolygonMode::Fill
        && raster.polygon_mode(false) == PolygonMode::Fill;
    let n = ctx.batch.len();
    if !fill || pipe.clip.len() != n {
        return false;
    }
    let AssemblyScratch {
        codes,
        pos,
        drawn,
        xs,
        ys,
        kept,
        kept_valid,
        ..
    } = scratch;
    // Inside the view volume (every vertex, below): x and y as positioned.
    window::positions(
        &window_map(ctx),
        &triangle_planes(ctx),
        &pipe.clip,
        &pipe.dist,
        codes,
        pos,
        Some(window::Xy { xs, ys }),
    );
    scratch.positioned = true;
    if codes.iter().any(|&c| c != 0) {
        return false;
    }
    let indices = ctx.batch.indices.as_deref();
    let count = indices.map_or(n, |v| v.len());
    if indices.is_some_and(|ix| cull::max_index(ix) as usize >= n) {
        return false;
    }
    let rule = FaceRule::new(raster.front_face, Some(raster.cull_face));
    drawn.clear();
    drawn.resize(n, 0);
    let (xs, ys, drawn) = (&xs[..n], &ys[..n], &mut drawn[..n]);
    let k = count.saturating_sub(2);
    let closed = match (prim, indices) {
        (Primitive::Triangles, None) => Some((cull::Triangles::List, count / 3)),
        (Primitive::Triangles, Some(ix)) => Some((cull::Triangles::Indexed(ix), count / 3)),
        (Primitive::TriangleStrip, None) => Some((cull::Triangles::Strip, k)),
        (Primitive::TriangleFan, None) => Some((cull::Triangles::Fan, k)),
        (Primitive::Polygon, None) => Some((cull::Triangles::Polygon, k)),
        _ => None,
    };
    match closed {
        // The provoking vertex of these is one of the triangle's three.
        Some((tris, count)) => {
            kept.clear();
            kept.resize(count.div_ceil(8), 0);
            cull::mark(tris, count, xs, ys, rule, drawn, kept);
            *kept_valid = true;
        }
        None => {
            let ix = |k: usize| indices.map_or(k, |v| v[k] as usize);
            triangles(prim, count, quad_split(ctx, pipe, prim), |t, p| {
                if cull::mark_one(t.map(ix), xs, ys, rule, drawn) {
                    if let Some(d) = drawn.get_mut(ix(p)) {
                        *d = 1;
                    }
                }
            });
        }
    }
    true
}

fn rasterize<const N: usize>(
    ctx: &mut Context,
    pipe: &PipelineBuffers,
    prim: Primitive,
    pre: &mut Vec<Win<N>>,
    scratch: &mut AssemblyScratch,
) {
    let AssemblyScratch {
        codes,
        pos,
        ids,
        positioned,
        kept,
        kept_valid,
        drawn,
        order,
        remap,
        kept_list,
        light_later,
        light_now,
        shared,
        keep_shared,
        ..
    } = scratch;
    let positioned = std::mem::take(positioned);
    // The compiled lighting and materials the bin lights this batch with.
    let later = std::mem::take(light_later)
        .then(|| Some((ctx.compiled.clone()?, ctx.lighting().materials)))
        .flatten();
    let kept = std::mem::take(kept_valid).then_some(&kept[..]);
    let planes = triangle_planes(ctx);
    let exact = exact_planes(ctx);
    let map = window_map(ctx);
    let lit = ctx.lighting().enabled;
    let two_side = lit && ctx.lighting().model.two_side;
    let ops = fragment_ops(ctx, lit);
    let mut rect = ctx.viewport_rect();
    if ctx.is_enabled(Cap::Other(GL_SCISSOR_TEST)) {
        let sc = ctx.fragment.scissor;
        let r = Rect {
            x0: sc[0],
            y0: sc[1],
            x1: sc[0].saturating_add(sc[2]),
            y1: sc[1].saturating_add(sc[3]),
        };
        rect = rect.intersect(&r);
    }
    let fog_on = ops.fog.is_some();
    let stipple_lines = ctx.is_enabled(Cap::Other(GL_LINE_STIPPLE));
    let mut line_stipple = LineStipple::new(ctx.raster.line_stipple.0, ctx.raster.line_stipple.1);
    // A strip continued from the previous chunk keeps its stipple counter (batch.rs).
    let stipple_resume = ctx.batch.stipple_resume.take();
    if let Some(counter) = stipple_resume {
        line_stipple.counter = counter;
    }
    let mut tri_ops = ops;
    tri_ops.stipple = ctx
        .is_enabled(Cap::Other(GL_POLYGON_STIPPLE))
        .then_some(ctx.raster.polygon_stipple);
    if ctx.is_enabled(Cap::Other(GL_POLYGON_OFFSET_FILL)) {
        tri_ops.offset = Some((ctx.raster.offset_factor, ctx.raster.offset_units));
    }
    let raster = ctx.raster;
    let flat = raster.shade_model == ShadeModel::Flat;
    let batch = &ctx.batch;
    let tex = if pipe.texcoords.is_empty() {
        None
    } else {
        let (e1, e2) = (
            ctx.is_enabled(Cap::Other(GL_TEXTURE_1D)),
            ctx.is_enabled(Cap::Other(GL_TEXTURE_2D)),
        );
        ctx.textures.active_sampler(e1, e2).map(|sampler| TexStage {
            sampler,
            mode: ctx.textures.env.mode,
            env_color: ctx.textures.env.color,
        })
    };
    let dist = |i: usize| pipe.dist.get(i).copied().unwrap_or([0.0; MAX_CLIP_PLANES]);
    let split = quad_split(ctx, pipe, prim);
    // Per-fragment lighting: the state every filled polygon is lit with.
    let lit_state = (N == NUM_LIT_ATTRS).then(|| ctx.lighting().clone());
    let share = ctx.share_strip_vertices;
    let frame = &mut ctx.fb;
    // Filled triangles are recorded and drawn on the worker pool (raster/bin.rs),
    // flushed before any line or point and at the end, so primitive order holds.
    // Those that need nothing but their vertices (no texture, no per-fragment
    // lighting) stay queued across batches and are drawn while the next batches
    // are transformed (raster/frame.rs); the others are drawn when the batch ends.
    let deferred = ctx.queue_triangles && tex.is_none() && N == NUM_ATTRS;
    let mut queued = deferred.then(|| frame.bin(tri_ops, rect));
    let mut local = (!deferred).then(|| TriangleBin::new(tri_ops, rect, tex.as_ref()));
    let clip_vertex = |i: usize| {
        let f = pipe.front[i];
        let b = if two_side { pipe.back[i] } else { f };
        let fog = if fog_on { pipe.eye[i].z.abs() } else { 0.0 };
        let base = [
            f.primary,
            f.secondary,
            b.primary,
            b.secondary,
            pipe.texcoords.get(i).copied().unwrap_or(Vec4::ZERO),
            Vec4::new(fog, 0.0, 0.0, 0.0),
        ];
        ClipVertex {
            clip: pipe.clip[i],
            attrs: clip_attrs::<N>(base, || {
                let eye = general::eye_point(pipe.eye[i]);
                LitVertex::new(eye, pipe.normals[i], batch.colors[i]).to_attrs()
            }),
            dist: dist(i),
        }
    };
    let to_win = |v: &ClipVertex<N>| {
        let (pos, inv_w) = map.map(v.clip);
        Win {
            pos,
            inv_w,
            attrs: v.attrs,
        }
    };
    pre.clear();
    if matches!(
        prim,
        Primitive::Points | Primitive::Lines | Primitive::LineStrip | Primitive::LineLoop
    ) {
        // Lines and points use their own clipping; nothing to precompute.
        codes.clear();
        pos.clear();
    } else if queued.is_some() {
        // Queued triangles: positions and outcodes only (computed before
        // lighting when culling was decided there).
        if !positioned {
            window::positions(&map, &planes, &pipe.clip, &pipe.dist, codes, pos, None);
        }
    } else {
        codes.clear();
        pos.clear();
        for i in 0..batch.len() {
            let v = clip_vertex(i);
            let code = outcode(&planes, &v);
            codes.push(code);
            pre.push(if code == 0 {
                to_win(&v)
            } else {
                Win {
                    pos: Vec3::ZERO,
                    inv_w: 0.0,
                    attrs: v.attrs,
                }
            });
        }
    }
    // A queued vertex straight from the pipeline arrays (the same values as
    // `Win::for_face` of the mapped clip vertex).
    let win_vertex = |i: usize, back: bool| {
        let c = if back { &pipe.back[i] } else { &pipe.front[i] };
        let fog = if fog_on { pipe.eye[i].z.abs() } else { 0.0 };
        queued_vertex(
            pos[i],
            c,
            fog,
            pipe.texcoords.get(i).copied().unwrap_or(Vec4::ZERO),
        )
    };
    let indices = batch.indices.as_deref();
    let ix = |k: usize| indices.map_or(k, |v| v[k] as usize);
    let count = indices.map_or(batch.len(), |v| v.len());
    // A queued batch of filled triangles entirely inside the view volume (and
    // guard band) — nearly every batch — is recorded as a mesh: its vertices
    // once per face, its triangles as indices; facing, culling and the face's
    // colours are decided by whoever draws them (raster/bin.rs).
    if let Some(bin) = queued.as_mut() {
        let fill = raster.polygon_mode(true) == PolygonMode::Fill
            && raster.polygon_mode(false) == PolygonMode::Fill;
        // (Culling decided first, `kept`, found every vertex inside.)
        let inside = kept.is_some() || codes.iter().all(|&c| c == 0);
        if fill && !codes.is_empty() && inside {
            let facing = Facing {
                front_face: raster.front_face,
                cull: raster.cull_enabled.then_some(raster.cull_face),
                two_side,
                flat,
            };
            // Without fog and texture coordinates (nearly always) the vertices are
            // the window positions and colours alone (`win_vertex`'s values then),
            // from arrays cut to the batch so that no index is checked.
            let n = batch.len();
            let plain = !fog_on && pipe.texcoords.is_empty();
            let mesh = if let Some(kept) = kept {
                // Culled before lighting: only the drawn vertices are recorded,
                // and the kept triangles refer to them by their place in order.
                // (Every element is written below, so neither is cleared.)
                remap.resize(n, 0);
                order.resize(n, 0);
                // A one-sided strip lit later without colour material keeps its
                // vertices for the next strip, and shares the previous one's.
                let place = bin.place();
                let front = place.vertices() as VertexId;
                // (Ids stay below `VertexId::MAX`, so none wraps around.)
                let room = place.vertices().saturating_add(n) < VertexId::MAX as usize;
                let key = later.as_ref().filter(|(lighting, _)| {
                    share
                        && prim == Primitive::TriangleStrip
                        && indices.is_none()
                        && room
                        && !two_side
                        && !lighting.reads_colors()
                });
                // Without a branch on `d`: every vertex is written at the end
                // of the list, which only grows past a drawn one.
                let mut len = 0;
                for (i, (&d, r)) in drawn[..n].iter().zip(remap.iter_mut()).enumerate() {
                    *r = len as u32;
                    if let Some(o) = order.get_mut(len) {
                        *o = i as u32;
                    }
                    len += usize::from(d != 0);
                }
                order.truncate(len);
                if key
                    .is_some_and(|(lighting, materials)| shared.admits(place, lighting, materials))
                {
                    let probe = Probe {
                        pos: &pos[..n],
                        eye: &pipe.eye[..n],
                        normals: &pipe.normals[..n],
                    };
                    shared.share(probe, front, order, remap);
                }
                let mesh = if let Some((lighting, materials)) = &later {
                    // Unlit (`may_light_later` made sure the mesh is plain):
                    // positions first, then the colours, now or when the bin
                    // is drawn.
                    let pos = &pos[..n];
                    let mesh = bin.mesh(order.len(), facing, |j, _| {
                        queued_vertex(pos[order[j] as usize], &LitColor::ZERO, 0.0, Vec4::ZERO)
                    });
                    let d = DrawnVertices {
                        lighting,
                        materials,
                        order,
                        eye: &pipe.eye,
                        normals: &pipe.normals,
                        colors: &batch.colors,
                    };
                    if *light_now {
                        bin.light_now(mesh, &d);
                    } else {
                        bin.light_later(mesh, &d);
                    }
                    mesh
                } else if plain {
                    let (pos, front) = (&pos[..n], &pipe.front[..n]);
                    let back = if two_side { &pipe.back[..n] } else { front };
                    bin.mesh(order.len(), facing, |j, b| {
                        let i = order[j] as usize;
                        let c = if b { &back[i] } else { &front[i] };
                        queued_vertex(pos[i], c, 0.0, Vec4::ZERO)
                    })
                } else {
                    bin.mesh(order.len(), facing, |j, b| win_vertex(order[j] as usize, b))
                };
                let before = bin.len();
                if let Some(mut tris) = bin.mesh_triangles(mesh, count) {
                    let drawn = order.len();
                    record_kept(
                        &mut tris, prim, count, indices, kept, kept_list, remap, drawn,
                    );
                }
                let all = match prim {
                    Primitive::Triangles => count / 3,
                    _ => count.saturating_sub(2),
                };
                bin.note_culled(all.saturating_sub(bin.len() - before));
                if let Some((lighting, materials)) = key {
                    // The vertices are kept by `draw_batch`, once it has the arrays.
                    shared.keep_key(bin.place(), lighting, materials, front);
                    *keep_shared = true;
                }
                mesh
            } else if plain {
                let (pos, front) = (&pos[..n], &pipe.front[..n]);
                let back = if two_side { &pipe.back[..n] } else { front };
                bin.mesh(n, facing, |i, b| {
                    let c = if b { &back[i] } else { &front[i] };
                    queued_vertex(pos[i], c, 0.0, Vec4::ZERO)
                })
            } else {
                bin.mesh(n, facing, win_vertex)
            };
            // The triangles straight into the bin, one pass (reserved for the
            // most a primitive of `count` vertices makes).
            if kept.is_none() {
                if let Some(mut tris) = bin.mesh_triangles(mesh, count) {
                    record_triangles(&mut tris, prim, count, split, indices);
                }
            }
            frame.queue(queued.take().expect("checked above"));
            ctx.batch.stipple_end = line_stipple.counter;
            return;
        }
    }
    // No vertex is in the bin yet (a mesh, above, needs no ids).
    ids.clear();
    ids.resize(batch.len(), [NO_ID; 2]);
    // Only a batch recorded as a mesh above is left unlit.
    debug_assert!(
        later.is_none(),
        "a batch left unlit was not queued as a mesh"
    );
    let mut poly = Polygon {
        verts: [clip_vertex(0); MAX_POLY],
        edges: [false; MAX_POLY],
        len: 0,
    };
    let mut wins = [Win {
        pos: Vec3::ZERO,
        inv_w: 0.0,
        attrs: [Vec4::ZERO; N],
    }; MAX_POLY];
    // An indexed batch (glDrawElements) lists each vertex once and assembles
    // primitives through its index stream.
    assemble(
        prim,
        count,
        split,
        |k| batch.edge_flags[ix(k)],
        |a| match a {
            Assembled::Point(i) => {
                let i = ix(i);
                let v = clip_vertex(i);
                if !v.clip.is_finite() || exact.outcode(&v) != 0 {
                    return;
                }
                let fb = flush(frame, &mut queued, &mut local, ids);
                draw_point(
                    fb,
                    &ops,
                    rect,
                    &to_win(&v).for_face(false),
                    raster.point_size,
                );
            }
            Assembled::Line(i, j, p) => {
                let (i0, j0) = (i, j);
                let (i, j, p) = (ix(i), ix(j), ix(p));
                // GL_LINES restarts the stipple pattern at every segment; strips and loops continue it.
                let restart =
                    prim == Primitive::Lines || (i0 == 0 && j0 == 1 && stipple_resume.is_none());
                if restart {
                    line_stipple.counter = 0;
                }
                let (a, b) = (clip_vertex(i), clip_vertex(j));
                if !a.clip.is_finite() || !b.clip.is_finite() {
                    return;
                }
                let Some((a, b)) = clip_line(&exact, &a, &b) else {
                    return;
                };
                let shading = if flat {
                    Shading::Flat {
                        color: pipe.front[p].primary,
                        spec: pipe.front[p].secondary,
                    }
                } else {
                    Shading::Smooth
                };
                let (wa, wb) = (to_win(&a).for_face(false), to_win(&b).for_face(false));
                let st = stipple_lines.then_some(&mut line_stipple);
                let fb = flush(frame, &mut queued, &mut local, ids);
                draw_line(fb, &ops, rect, &wa, &wb, raster.line_width, shading, st);
            }
            Assembled::Triangle(t, p, edges) => {
                let (t, p) = ([ix(t[0]), ix(t[1]), ix(t[2])], ix(p));
                let unclipped = codes[t[0]] | codes[t[1]] | codes[t[2]] == 0;
                let shading_of = |back: bool| {
                    if flat {
                        let c = if back { pipe.back[p] } else { pipe.front[p] };
                        Shading::Flat {
                            color: c.primary,
                            spec: c.secondary,
                        }
                    } else {
                        Shading::Smooth
                    }
                };
                // A queued triangle inside the view volume (nearly all of them):
                // its vertices are recorded once per face, straight from the
                // pipeline arrays, and shared with the triangles next to it.
                if let (true, Some(bin)) = (unclipped, queued.as_mut()) {
                    let [a, b, c] = t.map(|i| pos[i].truncate());
                    let Some(front) = facing(area3(a, b, c), &raster) else {
                        return;
                    };
                    let back = two_side && !front;
                    if raster.polygon_mode(front) == PolygonMode::Fill {
                        let face = back as usize;
                        let mut vid = [NO_ID; 3];
                        for (k, &i) in t.iter().enumerate() {
                            let slot = &mut ids[i][face];
                            if *slot == NO_ID {
                                *slot = bin.vertex(win_vertex(i, back));
                            }
                            vid[k] = *slot;
                        }
                        bin.triangle(vid, shading_of(back));
                        return;
                    }
                }
                // The polygon's window vertices: for a triangle inside the view volume
                // (and guard band), the pre-mapped vertices themselves, not copies (or
                // mapped here when only positions were); else the clipper's output
                // mapped into `wins`.
                let own: [Win<N>; 3];
                let tri: [&Win<N>; 3];
                let clipped: [&Win<N>; MAX_POLY];
                let vs: &[&Win<N>] = if unclipped {
                    tri = if pre.is_empty() {
                        own = t.map(|i| to_win(&clip_vertex(i)));
                        [&own[0], &own[1], &own[2]]
                    } else {
                        [&pre[t[0]], &pre[t[1]], &pre[t[2]]]
                    };
                    &tri
                } else {
                    let v = [clip_vertex(t[0]), clip_vertex(t[1]), clip_vertex(t[2])];
                    if v.iter().any(|v| !v.clip.is_finite()) {
                        return;
                    }
                    if !clip_triangle(&planes, [&v[0], &v[1], &v[2]], edges, &mut poly) {
                        return;
                    }
                    for (w, v) in wins.iter_mut().zip(poly.vertices()) {
                        *w = to_win(v);
                    }
                    clipped = std::array::from_fn(|k| &wins[k]);
                    &clipped[..poly.len]
                };
                let len = vs.len();
                // Facing in window space (section 3.5.1): the sign of the polygon's area.
                let area = if let [a, b, c] = vs {
                    area3(a.pos, b.pos, c.pos)
                } else {
                    let mut area = 0.0f32;
                    for k in 0..len {
                        let next = if k + 1 == len { 0 } else { k + 1 };
                        area += cross(vs[k].pos, vs[next].pos);
                    }
                    area
                };
                // Edge flags: the assembled triangle's, or the clipper's.
                let edge = |k: usize| {
                    if unclipped {
                        edges & (1 << k) != 0
                    } else {
                        poly.edges[k]
                    }
                };
                let Some(front) = facing(area, &raster) else {
                    return;
                };
                let back = two_side && !front;
                let shading = shading_of(back);
                let mode = raster.polygon_mode(front);
                match mode {
                    PolygonMode::Fill => {
                        // Per-fragment lighting with the materials of the provoking vertex.
                        let fl = lit_state.as_ref().map(|st| FragmentLighting {
                            lights: &st.lights,
                            model: &st.model,
                            materials: materials_at(&pipe.lit_materials, p)
                                .unwrap_or(&st.materials),
                            color_material: st.color_material,
                            back,
                        });
                        if let Some(bin) = queued.as_mut() {
                            // A clipped polygon's vertices are its own.
                            let mut vid = [NO_ID; MAX_POLY];
                            for (k, w) in vs.iter().enumerate() {
                                vid[k] = bin.vertex(w.for_face(back));
                            }
                            for k in 1..len - 1 {
                                bin.triangle([vid[0], vid[k], vid[k + 1]], shading);
                            }
                            return;
                        }
                        let w0 = vs[0].for_face(back);
                        for k in 1..len - 1 {
                            let (w1, w2) = (vs[k].for_face(back), vs[k + 1].for_face(back));
                            // The lighting attributes only where they are used.
                            let l = fl.as_ref().map(|f| {
                                let l = [vs[0], vs[k], vs[k + 1]].map(|w| w.lit_vertex());
                                (f, l)
                            });
                            if let Some(bin) = local.as_mut() {
                                bin.push(
                                    [&w0, &w1, &w2],
                                    shading,
                                    l.as_ref().map(|(f, l)| (*f, [&l[0], &l[1], &l[2]])),
                                );
                            }
                        }
                    }
                    PolygonMode::Line => {
                        for k in 0..len {
                            if edge(k) {
                                let (a, b) =
                                    (vs[k].for_face(back), vs[(k + 1) % len].for_face(back));
                                line_stipple.counter = 0;
                                let st = stipple_lines.then_some(&mut line_stipple);
                                let fb = flush(frame, &mut queued, &mut local, ids);
                                draw_line(fb, &ops, rect, &a, &b, raster.line_width, shading, st);
                            }
                        }
                    }
                    PolygonMode::Point => {
                        for (k, win) in vs.iter().enumerate() {
                            if edge(k) {
                                let mut w = win.for_face(back);
                                if let Shading::Flat { color, spec } = shading {
                                    w.color = color;
                                    w.spec = spec;
                                }
                                let fb = flush(frame, &mut queued, &mut local, ids);
                                draw_point(fb, &ops, rect, &w, raster.point_size);
                            }
                        }
                    }
                }
            }
        },
    );
    if let Some(bin) = queued {
        frame.queue(bin);
    }
    if let Some(mut bin) = local {
        bin.flush(frame.get());
    }
    ctx.batch.stipple_end = line_stipple.counter;
}

/// The window vertex queued for a face (section 2.11: window position and
/// 1/w; section 2.14: that face's lit colours), with its fog distance and
/// texture coordinates.
#[inline(always)]
fn queued_vertex(p: Vec4, c: &LitColor, fog: f32, tex: Vec4) -> WinVertex {
    WinVertex {
        x: p.x,
        y: p.y,
        z: p.z,
        inv_w: p.w,
        color: c.primary,
        spec: c.secondary,
        fog,
        tex,
    }
}

/// Twice the signed window-space area of a polygon's edge term `a -> b`.
#[inline]
fn cross(a: Vec3, b: Vec3) -> f32 {
    a.x * b.y - b.x * a.y
}

/// Twice the signed area of triangle `a b c`: the polygon sum `0 + ab + bc + ca`
/// (adding to 0 changes nothing but the sign of a zero, which is discarded).
#[inline]
fn area3(a: Vec3, b: Vec3, c: Vec3) -> f32 {
    cross(a, b) + cross(b, c) + cross(c, a)
}

/// Section 3.5.1: whether a polygon of (twice) signed window area `area` is
/// front-facing; `None` when it is not drawn (zero or non-finite area, or culled).
#[inline]
fn facing(area: f32, raster: &RasterState) -> Option<bool> {
    crate::raster::facing(
        area,
        raster.front_face,
        raster.cull_enabled.then_some(raster.cull_face),
    )
}

/// The framebuffer with every triangle recorded so far drawn into it (before a
/// line or point, which are drawn at once): the frame's queue, then this batch's.
/// The recorded vertex ids are void afterwards.
fn flush<'f>(
    frame: &'f mut FrameSlot,
    queued: &mut Option<TriangleBin<'static>>,
    local: &mut Option<TriangleBin<'_>>,
    ids: &mut [[VertexId; 2]],
) -> &'f mut Framebuffer {
    if let Some(bin) = queued.as_mut() {
        bin.flush(frame.get());
        ids.fill([NO_ID; 2]);
    }
    let fb = frame.get();
    if let Some(bin) = local.as_mut() {
        bin.flush(fb);
    }
    fb
}

#[cfg(test)]
#[path = "shared_vertices_tests.rs"]
mod shared_vertices_tests;
