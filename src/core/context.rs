//! The GL context: every piece of state the implemented subset of OpenGL 1.5
//! defines, and the commands that change it.
//!
//! Commands validate first and change state only when valid, returning the
//! [`GlError`] the spec names otherwise; the C layer records it. Derived state
//! (the compiled lighting routine) is marked stale by the commands that affect it
//! and rebuilt at the next draw, as Mesa does: setting a light does no lighting work.

use super::batch::{
    material_state_events, Batch, Carry, FirstVertex, Open, BATCH_CHUNK, MIN_BATCH_CHUNK,
};
use super::clip::MAX_CLIP_PLANES;
use super::dlist::{Compiling, DisplayLists, ListItem, ListMode, RecordedBatch};
use super::error::{GlError, GlResult};
use super::light::{LightParam, LightingState, MaterialParam, MAX_LIGHTS};
use super::lighting::compiled::{CompiledLighting, Scratch};
use super::matrix::{
    self, MatrixStack, MODELVIEW_STACK_DEPTH, PROJECTION_STACK_DEPTH, TEXTURE_STACK_DEPTH,
};
use super::pipeline::PipelineBuffers;
use super::types::*;
use crate::raster::frame::{Clear, FrameSlot};
use crate::raster::Rect;
use glam::{Mat4, Vec3, Vec4};

/// Largest viewport and framebuffer dimension (`GL_MAX_VIEWPORT_DIMS`, OSMesa's max width/height).
pub const MAX_VIEWPORT_DIM: i32 = 16384;

/// `glMatrixMode` targets.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum MatrixMode {
    Modelview,
    Projection,
    Texture,
}

/// Capabilities of `glEnable`/`glDisable` the core models.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Cap {
    Lighting,
    Light(usize),
    Normalize,
    RescaleNormal,
    ColorMaterial,
    DepthTest,
    CullFace,
    ClipPlane(usize),
    /// A capability that is stored and queried but has no effect on rendering yet
    /// (the GL enum value is kept).
    Other(u32),
}

/// Which lighting method draws, chosen at context creation by `GL_LITE_LIGHTING`
/// (see README, "Choosing a lighting method").
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum LightingPath {
    /// The default: per-vertex lighting specialized to the state (section 2.14.1),
    /// bit-identical to `General`.
    Compiled,
    /// The reference per-vertex implementation, every term evaluated (`general`).
    General,
    /// Opt-in approximate per-vertex lighting (`approx`): shininess lookup table and
    /// fast reciprocal square root, with a stated error bound.
    Approx,
    /// Opt-in per-fragment lighting with interpolated normals (`perpixel`).
    PerPixel,
}

impl LightingPath {
    /// Parses a `GL_LITE_LIGHTING` value; unknown values give `None`.
    pub fn from_name(name: &str) -> Option<LightingPath> {
        match name {
            "compiled" | "default" | "" => Some(LightingPath::Compiled),
            "general" => Some(LightingPath::General),
            "approx" => Some(LightingPath::Approx),
            "perpixel" => Some(LightingPath::PerPixel),
            _ => None,
        }
    }
}

/// Current vertex attributes (section 2.7).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Current {
    pub color: Vec4,
    pub normal: Vec3,
    pub texcoord: Vec4,
    pub edge_flag: bool,
}

/// `glViewport` rectangle and `glDepthRange`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Viewport {
    pub x: i32,
    pub y: i32,
    pub width: i32,
    pub height: i32,
    pub near: f32,
    pub far: f32,
}

/// Rasterization state (chapter 3).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RasterState {
    pub shade_model: ShadeModel,
    pub cull_enabled: bool,
    pub cull_face: Face,
    pub front_face: FrontFace,
    pub polygon_mode_front: PolygonMode,
    pub polygon_mode_back: PolygonMode,
    pub point_size: f32,
    pub line_width: f32,
    /// `glLineStipple` factor and pattern.
    pub line_stipple: (i32, u16),
    /// `glPolygonStipple`: 32 rows of 32 bits, row 0 at the bottom, bit 31 at the left... see raster.
    pub polygon_stipple: [u32; 32],
    /// `glPolygonOffset` factor and units.
    pub offset_factor: f32,
    pub offset_units: f32,
}

impl RasterState {
    /// The polygon mode of front- or back-facing polygons (section 3.5.4).
    pub fn polygon_mode(&self, front: bool) -> PolygonMode {
        if front {
            self.polygon_mode_front
        } else {
            self.polygon_mode_back
        }
    }
}

/// Per-fragment and framebuffer state (chapter 4).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FragmentState {
    pub depth_test: bool,
    pub depth_func: CompareFunc,
    pub depth_mask: bool,
    pub color_mask: [bool; 4],
    pub clear_color: Vec4,
    pub clear_depth: f32,
    pub alpha_func: CompareFunc,
    pub alpha_ref: f32,
    pub blend_src: BlendFactor,
    pub blend_dst: BlendFactor,
    pub blend_equation: BlendEquation,
    pub blend_color: Vec4,
    /// `glScissor` box: x, y, width, height.
    pub scissor: [i32; 4],
    pub fog: FogState,
}

/// Fog parameters (`glFog`, section 3.10).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FogState {
    pub mode: FogMode,
    pub density: f32,
    pub start: f32,
    pub end: f32,
    pub color: Vec4,
    pub index: f32,
}

/// Pixel pack or unpack storage modes (`glPixelStore`, section 3.6.1).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct PixelStore {
    pub alignment: i32,
    pub row_length: i32,
    pub skip_rows: i32,
    pub skip_pixels: i32,
    pub swap_bytes: bool,
    pub lsb_first: bool,
}

impl Default for PixelStore {
    fn default() -> Self {
        PixelStore {
            alignment: 4,
            row_length: 0,
            skip_rows: 0,
            skip_pixels: 0,
            swap_bytes: false,
            lsb_first: false,
        }
    }
}

pub struct Context {
    pub current: Current,
    pub matrix_mode: MatrixMode,
    pub modelview: MatrixStack,
    pub projection: MatrixStack,
    pub texture: MatrixStack,
    pub viewport: Viewport,
    lighting: LightingState,
    pub(crate) compiled: Option<std::sync::Arc<CompiledLighting>>,
    /// Bumped wherever `compiled` is marked stale: the approximate lighting path
    /// (`ApproxCache::prepare_at`) rebuilds its reduced state when it changes.
    pub(crate) lighting_generation: u64,
    pub lighting_path: LightingPath,
    pub normalize: bool,
    pub rescale_normal: bool,
    pub raster: RasterState,
    pub fragment: FragmentState,
    /// User clip planes in eye coordinates, and which are enabled.
    pub clip_planes: [Vec4; MAX_CLIP_PLANES],
    pub clip_enabled: u8,
    /// Enabled state of capabilities stored without effect.
    other_caps: Vec<u32>,
    /// `glHint` targets set to something other than `GL_DONT_CARE`.
    hints: Vec<(u32, u32)>,
    pub pack: PixelStore,
    pub unpack: PixelStore,
    pub(crate) open: Option<Open>,
    pub lists: DisplayLists,
    pub(crate) compiling: Option<Compiling>,
    pub(crate) batch: Batch,
    /// Vertices a `glBegin`/`glEnd` collects before a chunk of it is drawn
    /// (`src/core/batch.rs`; default `BATCH_CHUNK`, at least `MIN_BATCH_CHUNK`;
    /// settable so that tests can cross many chunk boundaries).
    pub batch_chunk: usize,
    /// Whether filled triangles without texture or per-fragment lighting are
    /// queued for the frame and drawn on a worker (`raster/frame.rs`); off, each
    /// batch draws its own at its end (tests compare the two).
    pub queue_triangles: bool,
    /// Whether a strip queued as a mesh shares the vertices it has in common
    /// with the strip before it (`core::shared_vertices`); off, every strip
    /// records and lights its own (tests compare the two).
    pub share_strip_vertices: bool,
    /// Boxed, so that `draw_batch` takes it out (and puts it back) as a
    /// pointer, not a copy of every array's header; `None` only while it does.
    pub(crate) pipe: Option<Box<PipelineBuffers>>,
    pub(crate) scratch: Scratch,
    /// The framebuffer, with the triangles queued for it (`raster/frame.rs`).
    pub fb: FrameSlot,
    /// The attribute stack (`glPushAttrib`).
    pub(crate) attrib_stack: Vec<super::attrib::SavedAttribs>,
    /// The current raster position (section 2.13).
    pub raster_pos: super::rasterpos::RasterPos,
    /// Texture objects, bindings and environment (section 3.8).
    pub textures: super::texture::TextureState,
    error: Option<GlError>,
}

impl Context {
    /// A context with the spec's initial state and a framebuffer of the given size.
    pub fn new(width: i32, height: i32, depth_bits: u32) -> Self {
        Context {
            current: Current {
                color: Vec4::ONE,
                normal: Vec3::Z,
                texcoord: Vec4::new(0.0, 0.0, 0.0, 1.0),
                edge_flag: true,
            },
            matrix_mode: MatrixMode::Modelview,
            modelview: MatrixStack::new(MODELVIEW_STACK_DEPTH),
            projection: MatrixStack::new(PROJECTION_STACK_DEPTH),
            texture: MatrixStack::new(TEXTURE_STACK_DEPTH),
            viewport: Viewport {
                x: 0,
                y: 0,
                width,
                height,
                near: 0.0,
                far: 1.0,
            },
            lighting: LightingState::default(),
            compiled: None,
            lighting_generation: 0,
            lighting_path: LightingPath::Compiled,
            normalize: false,
            rescale_normal: false,
            raster: RasterState {
                shade_model: ShadeModel::Smooth,
                cull_enabled: false,
                cull_face: Face::Back,
                front_face: FrontFace::Ccw,
                polygon_mode_front: PolygonMode::Fill,
                polygon_mode_back: PolygonMode::Fill,
                point_size: 1.0,
                line_width: 1.0,
                line_stipple: (1, 0xFFFF),
                polygon_stipple: [u32::MAX; 32],
                offset_factor: 0.0,
                offset_units: 0.0,
            },
            fragment: FragmentState {
                depth_test: false,
                depth_func: CompareFunc::Less,
                depth_mask: true,
                color_mask: [true; 4],
                clear_color: Vec4::ZERO,
                clear_depth: 1.0,
                alpha_func: CompareFunc::Always,
                alpha_ref: 0.0,
                blend_src: BlendFactor::One,
                blend_dst: BlendFactor::Zero,
                blend_equation: BlendEquation::Add,
                blend_color: Vec4::ZERO,
                scissor: [0, 0, width, height],
                fog: FogState {
                    mode: FogMode::Exp,
                    density: 1.0,
                    start: 0.0,
                    end: 1.0,
                    color: Vec4::ZERO,
                    index: 0.0,
                },
            },
            clip_planes: [Vec4::ZERO; MAX_CLIP_PLANES],
            clip_enabled: 0,
            other_caps: vec![0x0BD0], // GL_DITHER is enabled initially
            hints: Vec::new(),
            pack: PixelStore::default(),
            unpack: PixelStore::default(),
            open: None,
            lists: DisplayLists::default(),
            compiling: None,
            batch: Batch::default(),
            batch_chunk: BATCH_CHUNK,
            queue_triangles: true,
            share_strip_vertices: true,
            pipe: Some(Box::default()),
            scratch: Scratch::default(),
            fb: FrameSlot::new(width, height, depth_bits),
            textures: Default::default(),
            raster_pos: Default::default(),
            attrib_stack: Vec::new(),
            error: None,
        }
    }

    // ---- errors (section 2.5) ----

    /// Records `e` unless an earlier error is still pending (the spec keeps the first).
    pub fn record_error(&mut self, e: GlError) {
        if self.error.is_none() {
            self.error = Some(e);
        }
    }

    /// `glGetError`: returns and clears the pending error.
    pub fn take_error(&mut self) -> Option<GlError> {
        self.error.take()
    }

    /// True between `glBegin` and `glEnd`.
    pub fn in_begin_end(&self) -> bool {
        self.open.is_some()
    }

    // ---- lighting state ----

    pub fn lighting(&self) -> &LightingState {
        &self.lighting
    }

    /// Mutable lighting state; marks the compiled lighting stale.
    pub fn lighting_mut(&mut self) -> &mut LightingState {
        self.compiled = None;
        self.lighting_generation = self.lighting_generation.wrapping_add(1);
        &mut self.lighting
    }

    /// Rebuilds the compiled lighting if stale.
    pub(crate) fn ensure_compiled(&mut self) {
        if self.compiled.is_none() {
            self.compiled = Some(std::sync::Arc::new(CompiledLighting::compile(
                &self.lighting,
            )));
        }
    }

    /// `glLight*`.
    pub fn light(&mut self, index: usize, param: LightParam) -> GlResult {
        if index >= MAX_LIGHTS {
            return Err(GlError::InvalidEnum);
        }
        let mv = *self.modelview.top();
        self.lighting_mut().lights[index].set(param, &mv)
    }

    /// `glMaterial*` as executed: inside `glBegin`/`glEnd` it applies from the
    /// next vertex on (the pipeline replays it; the state changes at `glEnd`).
    pub fn material(&mut self, face: Face, param: MaterialParam) -> GlResult {
        param.validate()?;
        if self.open.is_some() {
            let at = self.batch.len();
            self.batch.material_events.push((at, face, param));
            return Ok(());
        }
        // Materials are not part of the compiled lighting: no invalidation needed.
        self.lighting.materials.apply(face, param);
        Ok(())
    }

    /// `glMaterial*` as called: compiled into an open display list outside `glBegin`/`glEnd`.
    pub fn material_command(&mut self, face: Face, param: MaterialParam) -> GlResult {
        if self.open.is_some() {
            return self.material(face, param);
        }
        param.validate()?;
        self.submit(move |c| c.material(face, param))
    }

    /// `glColorMaterial`.
    pub fn color_material(&mut self, face: Face, mode: ColorMaterialMode) {
        let cm = &mut self.lighting_mut().color_material;
        cm.face = face;
        cm.mode = mode;
        self.track_current_color();
    }

    /// With `GL_COLOR_MATERIAL` on, the tracked material properties follow the current colour.
    fn track_current_color(&mut self) {
        let cm = self.lighting.color_material;
        if cm.enabled {
            self.lighting
                .materials
                .apply_color(cm.face, cm.mode, self.current.color);
        }
    }

    // ---- current attributes ----
    //
    // The `*_command` forms are what the API calls: while a display list is being
    // compiled they update the list's view of the current attributes (used for the
    // vertices it records) and record the change outside glBegin/glEnd.

    pub fn set_color(&mut self, c: Vec4) {
        self.batch.settle();
        self.current.color = c;
        if self.open.is_none() {
            self.track_current_color();
        }
    }

    pub fn set_normal(&mut self, n: Vec3) {
        self.current.normal = n;
    }

    pub fn set_texcoord(&mut self, t: Vec4) {
        self.batch.settle();
        self.current.texcoord = t;
    }

    pub fn set_edge_flag(&mut self, e: bool) {
        self.batch.settle();
        self.current.edge_flag = e;
    }

    pub fn color_command(&mut self, v: Vec4) {
        if self.compiling.is_none() {
            return self.set_color(v);
        }
        self.compile_attr(|c| {
            c.current.color = v;
            c.known.color = Some(v);
            &mut c.batch_known.color
        });
        if self.open.is_none() {
            let _ = self.submit(move |c| {
                c.set_color(v);
                Ok(())
            });
        }
    }

    pub fn normal_command(&mut self, v: Vec3) {
        if self.compiling.is_none() {
            return self.set_normal(v);
        }
        self.compile_attr(|c| {
            c.current.normal = v;
            c.known.normal = Some(v);
            &mut c.batch_known.normal
        });
        if self.open.is_none() {
            let _ = self.submit(move |c| {
                c.set_normal(v);
                Ok(())
            });
        }
    }

    pub fn texcoord_command(&mut self, v: Vec4) {
        if self.compiling.is_none() {
            return self.set_texcoord(v);
        }
        self.compile_attr(|c| {
            c.current.texcoord = v;
            c.known.texcoord = Some(v);
            &mut c.batch_known.texcoord
        });
        if self.open.is_none() {
            let _ = self.submit(move |c| {
                c.set_texcoord(v);
                Ok(())
            });
        }
    }

    pub fn edge_flag_command(&mut self, v: bool) {
        if self.compiling.is_none() {
            return self.set_edge_flag(v);
        }
        self.compile_attr(|c| {
            c.current.edge_flag = v;
            c.known.edge_flag = Some(v);
            &mut c.batch_known.edge_flag
        });
        if self.open.is_none() {
            let _ = self.submit(move |c| {
                c.set_edge_flag(v);
                Ok(())
            });
        }
    }

    /// Updates the compiling list's attribute through `f`, which returns the batch's
    /// "known from" index for it: the next vertex of an open batch is the first known.
    fn compile_attr(&mut self, f: impl FnOnce(&mut Compiling) -> &mut usize) {
        let next = self.batch.len();
        let open = self.open.is_some();
        if let Some(c) = &mut self.compiling {
            let k = f(c);
            if open && *k == usize::MAX {
                *k = next;
            }
        }
    }

    // ---- enables ----

    pub fn set_enabled(&mut self, cap: Cap, on: bool) -> GlResult {
        match cap {
            Cap::Lighting => self.lighting_mut().enabled = on,
            Cap::Light(i) if i < MAX_LIGHTS => self.lighting_mut().lights[i].enabled = on,
            Cap::Light(_) => return Err(GlError::InvalidEnum),
            Cap::Normalize => self.normalize = on,
            Cap::RescaleNormal => self.rescale_normal = on,
            Cap::ColorMaterial => {
                self.lighting_mut().color_material.enabled = on;
                self.track_current_color();
            }
            Cap::DepthTest => self.fragment.depth_test = on,
            Cap::CullFace => self.raster.cull_enabled = on,
            Cap::ClipPlane(i) if i < MAX_CLIP_PLANES => {
                if on {
                    self.clip_enabled |= 1 << i;
                } else {
                    self.clip_enabled &= !(1 << i);
                }
            }
            Cap::ClipPlane(_) => return Err(GlError::InvalidEnum),
            Cap::Other(e) => {
                let pos = self.other_caps.iter().position(|&c| c == e);
                match (on, pos) {
                    (true, None) => self.other_caps.push(e),
                    (false, Some(p)) => {
                        self.other_caps.swap_remove(p);
                    }
                    _ => {}
                }
            }
        }
        Ok(())
    }

    pub fn is_enabled(&self, cap: Cap) -> bool {
        match cap {
            Cap::Lighting => self.lighting.enabled,
            Cap::Light(i) => self.lighting.lights.get(i).is_some_and(|l| l.enabled),
            Cap::Normalize => self.normalize,
            Cap::RescaleNormal => self.rescale_normal,
            Cap::ColorMaterial => self.lighting.color_material.enabled,
            Cap::DepthTest => self.fragment.depth_test,
            Cap::CullFace => self.raster.cull_enabled,
            Cap::ClipPlane(i) => i < MAX_CLIP_PLANES && self.clip_enabled & (1 << i) != 0,
            Cap::Other(e) => self.other_caps.contains(&e),
        }
    }

    /// `glHint`: stored for queries; rendering is the same for every hint.
    pub fn set_hint(&mut self, target: u32, mode: u32) {
        self.hints.retain(|h| h.0 != target);
        self.hints.push((target, mode));
    }

    pub(crate) fn hints(&self) -> &[(u32, u32)] {
        &self.hints
    }

    pub(crate) fn set_hints(&mut self, h: Vec<(u32, u32)>) {
        self.hints = h;
    }

    pub(crate) fn other_caps(&self) -> &[u32] {
        &self.other_caps
    }

    pub(crate) fn set_other_caps(&mut self, c: Vec<u32>) {
        self.other_caps = c;
    }

    /// The hint mode of `target` (`GL_DONT_CARE` initially).
    pub fn hint(&self, target: u32) -> u32 {
        self.hints
            .iter()
            .find(|h| h.0 == target)
            .map_or(0x1100, |h| h.1)
    }

    // ---- matrices (section 2.11) ----

    pub fn current_stack(&mut self) -> &mut MatrixStack {
        match self.matrix_mode {
            MatrixMode::Modelview => &mut self.modelview,
            MatrixMode::Projection => &mut self.projection,
            MatrixMode::Texture => &mut self.texture,
        }
    }

    pub fn load_matrix(&mut self, m: Mat4) {
        *self.current_stack().top_mut() = m;
    }

    pub fn mult_matrix(&mut self, m: Mat4) {
        *self.current_stack().top_mut() *= m;
    }

    pub fn push_matrix(&mut self) -> GlResult {
        self.current_stack().push()
    }

    pub fn pop_matrix(&mut self) -> GlResult {
        self.current_stack().pop()
    }

    /// `glFrustum`: `GL_INVALID_VALUE` for non-positive near/far or empty ranges.
    pub fn frustum(&mut self, l: f64, r: f64, b: f64, t: f64, n: f64, f: f64) -> GlResult {
        if n <= 0.0 || f <= 0.0 || l == r || b == t || n == f {
            return Err(GlError::InvalidValue);
        }
        self.mult_matrix(matrix::frustum(l, r, b, t, n, f));
        Ok(())
    }

    /// `glOrtho`: `GL_INVALID_VALUE` for empty ranges.
    pub fn ortho(&mut self, l: f64, r: f64, b: f64, t: f64, n: f64, f: f64) -> GlResult {
        if l == r || b == t || n == f {
            return Err(GlError::InvalidValue);
        }
        self.mult_matrix(matrix::ortho(l, r, b, t, n, f));
        Ok(())
    }

    /// `glViewport`: negative sizes are `GL_INVALID_VALUE`; sizes clamp to the maximum.
    pub fn set_viewport(&mut self, x: i32, y: i32, w: i32, h: i32) -> GlResult {
        if w < 0 || h < 0 {
            return Err(GlError::InvalidValue);
        }
        self.viewport.x = x;
        self.viewport.y = y;
        self.viewport.width = w.min(MAX_VIEWPORT_DIM);
        self.viewport.height = h.min(MAX_VIEWPORT_DIM);
        Ok(())
    }

    /// `glDepthRange`, clamped to [0, 1].
    pub fn depth_range(&mut self, n: f64, f: f64) {
        self.viewport.near = n.clamp(0.0, 1.0) as f32;
        self.viewport.far = f.clamp(0.0, 1.0) as f32;
    }

    /// `glClipPlane`: the plane is transformed to eye space by the inverse modelview.
    pub fn clip_plane(&mut self, i: usize, plane: Vec4) -> GlResult {
        if i >= MAX_CLIP_PLANES {
            return Err(GlError::InvalidEnum);
        }
        let inv = matrix::inverse_or_identity(self.modelview.top());
        // p_eye = p_obj * M^-1 (a row vector times the matrix).
        self.clip_planes[i] = inv.transpose() * plane;
        Ok(())
    }

    // ---- begin / end (section 2.6) ----

    pub fn begin(&mut self, prim: Primitive) -> GlResult {
        if self.open.is_some() {
            return Err(GlError::InvalidOperation);
        }
        self.batch.clear();
        if let Some(c) = &mut self.compiling {
            let k = |known: bool| if known { 0 } else { usize::MAX };
            c.batch_known = super::dlist::KnownFrom {
                color: k(c.known.color.is_some()),
                normal: k(c.known.normal.is_some()),
                texcoord: k(c.known.texcoord.is_some()),
                edge_flag: k(c.known.edge_flag.is_some()),
            };
        }
        self.open = Some(Open::new(prim));
        if self.compiling.is_none() {
            self.arm_batch();
        }
        Ok(())
    }

    /// Arms the open batch with the current colour, texture coordinates and edge
    /// flag (`Batch::arm`): until one of them changes, vertices store only their
    /// position and normal.
    #[inline]
    fn arm_batch(&mut self) {
        let c = &self.current;
        self.batch.arm(c.color, c.texcoord, c.edge_flag);
    }

    /// `glVertex`: outside `glBegin`/`glEnd` it has no effect (the spec leaves it undefined).
    /// A long primitive is drawn in chunks as it goes (`flush_chunk`), except
    /// while a display list is compiled (the list keeps the whole batch).
    #[inline]
    pub fn vertex(&mut self, p: Vec4) {
        if self.open.is_some() {
            let c = match &self.compiling {
                Some(comp) => comp.current,
                None => self.current,
            };
            // Flushed before a vertex is added, never after: a chunk then always
            // has a successor, and glEnd draws the end of the primitive (a
            // polygon's closing edge) with at least one new vertex.
            if self.batch.len() >= self.batch_chunk.max(MIN_BATCH_CHUNK) && self.compiling.is_none()
            {
                self.flush_chunk();
                self.batch
                    .push(p, c.normal, c.color, c.texcoord, c.edge_flag);
                // The rest of the primitive is collected armed again.
                self.arm_batch();
                return;
            }
            self.batch
                .push(p, c.normal, c.color, c.texcoord, c.edge_flag);
        }
    }

    /// The common case of [`Context::vertex`], for the immediate-mode fast path
    /// (`src/ffi/current.rs`): inside `glBegin`/`glEnd`, no display list being
    /// compiled and the chunk not full, the vertex is appended with the current
    /// attributes and true returned; nothing here can fail or panic. Otherwise
    /// nothing happens and false is returned, for `vertex` to handle the call.
    /// In an armed batch (`Batch::arm`) only the position and normal are stored.
    #[inline(always)]
    pub fn vertex_fast(&mut self, p: Vec4) -> bool {
        let limit = self.batch_chunk.max(MIN_BATCH_CHUNK);
        if self.batch.is_armed() {
            // Armed only inside glBegin/glEnd with no list being compiled.
            if self.batch.len() >= limit {
                return false;
            }
            self.batch.push_pn(p, self.current.normal);
            return true;
        }
        if self.open.is_none() || self.compiling.is_some() || self.batch.len() >= limit {
            return false;
        }
        let c = &self.current;
        self.batch
            .push(p, c.normal, c.color, c.texcoord, c.edge_flag);
        true
    }

    /// The common case of `glNormal`: no display list being compiled, so it only
    /// sets the current normal (as [`Context::normal_command`] does then).
    #[inline(always)]
    pub fn normal_fast(&mut self, v: Vec3) -> bool {
        if self.compiling.is_some() {
            return false;
        }
        self.current.normal = v;
        true
    }

    /// The common case of `glColor`: inside `glBegin`/`glEnd` (where the colour
    /// material is applied per vertex, not tracked now) and not compiling a list.
    #[inline(always)]
    pub fn color_fast(&mut self, v: Vec4) -> bool {
        if self.compiling.is_some() || self.open.is_none() {
            return false;
        }
        // The vertices so far keep the colour they were armed with.
        self.batch.settle();
        self.current.color = v;
        true
    }

    /// The common case of `glTexCoord`: not compiling a list.
    #[inline(always)]
    pub fn texcoord_fast(&mut self, v: Vec4) -> bool {
        if self.compiling.is_some() {
            return false;
        }
        // The vertices so far keep the coordinates they were armed with.
        self.batch.settle();
        self.current.texcoord = v;
        true
    }

    /// Draws the vertices collected so far of the open primitive, if it may be
    /// cut after the last one (see `src/core/batch.rs`), and keeps what the rest
    /// of the primitive shares with them.
    #[cold]
    #[inline(never)]
    fn flush_chunk(&mut self) {
        self.batch.settle();
        let Some(mut open) = self.open else {
            return;
        };
        let n = self.batch.len();
        let Some(carry) = Carry::at(open.prim, n) else {
            return;
        };
        let (keep, k) = carry.indices(n);
        let keep = &keep[..k];
        if open.prim == Primitive::LineLoop && open.first.is_none() {
            // The closing segment, drawn at glEnd, needs vertex 0 as it was lit.
            let mut materials = self.lighting.materials;
            for (_, face, param) in self.batch.material_events.iter().filter(|e| e.0 == 0) {
                materials.apply(*face, *param);
            }
            let (position, normal, color, texcoord, edge) = self.batch.vertex(0);
            open.first = Some(FirstVertex {
                position,
                normal,
                color,
                texcoord,
                edge,
                materials,
            });
        }
        // A polygon's closing edge (last vertex to vertex 0) is a diagonal until glEnd.
        let polygon = open.prim == Primitive::Polygon;
        let last_edge = self.batch.edge_flags[n - 1];
        if polygon {
            self.batch.edge_flags[n - 1] = false;
        }
        let draw_as = if open.prim == Primitive::LineLoop {
            Primitive::LineStrip
        } else {
            open.prim
        };
        self.batch.stipple_resume = open.stipple;
        super::pipeline::draw_batch(self, draw_as);
        open.stipple = Some(self.batch.stipple_end);
        self.batch.edge_flags[n - 1] = last_edge;
        let carried = self.carry_materials(keep);
        self.batch.retain_vertices(keep);
        self.batch.material_events = carried;
        if polygon {
            // Vertex 0's edge (to vertex 1) was drawn with the first chunk.
            self.batch.edge_flags[0] = false;
        }
        self.open = Some(open);
    }

    /// After a chunk is drawn: advances the materials to those of the first
    /// carried vertex and returns the `glMaterial` events the carried vertices
    /// `keep` (and the vertices still to come) need, renumbered for the next
    /// chunk and written as full material states so that their number stays
    /// bounded however many chunks pass.
    fn carry_materials(&mut self, keep: &[usize]) -> Vec<(usize, Face, MaterialParam)> {
        let events = std::mem::take(&mut self.batch.material_events);
        let mut ev = events.iter().peekable();
        let mut mats = self.lighting.materials;
        let mut apply_upto = |limit: usize, mats: &mut super::light::Materials| {
            let mut any = false;
            while let Some((_, face, param)) = ev.next_if(|e| e.0 <= limit) {
                mats.apply(*face, *param);
                any = true;
            }
            any
        };
        let mut carried = Vec::new();
        apply_upto(keep.first().copied().unwrap_or(usize::MAX), &mut mats);
        self.lighting.materials = mats;
        if !keep.is_empty() {
            for (j, &k) in keep.iter().enumerate().skip(1) {
                if apply_upto(k, &mut mats) {
                    material_state_events(&mats, j, &mut carried);
                }
            }
            if apply_upto(usize::MAX, &mut mats) {
                material_state_events(&mats, keep.len(), &mut carried);
            }
        }
        carried
    }

    pub fn end(&mut self) -> GlResult {
        let Some(open) = self.open.take() else {
            return Err(GlError::InvalidOperation);
        };
        self.batch.settle();
        if let Some(c) = &mut self.compiling {
            let mut rb = Box::new(RecordedBatch {
                prim: open.prim,
                batch: std::mem::take(&mut self.batch),
                known_from: c.batch_known,
                final_current: c.known,
                filled_with: None,
            });
            if c.mode == ListMode::CompileAndExecute {
                self.run_recorded(&mut rb);
            }
            if let Some(c) = &mut self.compiling {
                c.items.push(ListItem::Batch(rb));
            }
            return Ok(());
        }
        self.batch.stipple_resume = open.stipple;
        if let Some(first) = open.first {
            // A line loop drawn in chunks: the rest as a strip, closed by a segment
            // back to the first vertex (its provoking vertex, as in table 2.2).
            let mut end_state = self.lighting.materials;
            for (_, face, param) in &self.batch.material_events {
                end_state.apply(*face, *param);
            }
            let at = self.batch.len();
            material_state_events(&first.materials, at, &mut self.batch.material_events);
            self.batch.push(
                first.position,
                first.normal,
                first.color,
                first.texcoord,
                first.edge,
            );
            super::pipeline::draw_batch(self, Primitive::LineStrip);
            self.batch.material_events.clear();
            self.lighting.materials = end_state;
            self.track_current_color();
            return Ok(());
        }
        self.draw_current_batch(open.prim);
        Ok(())
    }

    /// Draws `self.batch` as `prim`, then applies its `glMaterial` events and
    /// colour-material tracking to the current state.
    pub(crate) fn draw_current_batch(&mut self, prim: Primitive) {
        self.batch.settle();
        super::pipeline::draw_batch(self, prim);
        for (_, face, param) in std::mem::take(&mut self.batch.material_events) {
            self.lighting.materials.apply(face, param);
        }
        self.track_current_color();
    }

    // ---- framebuffer ----

    /// `glClear` of the colour and/or depth buffer: the whole window, or the
    /// scissor box when the scissor test is enabled.
    pub fn clear(&mut self, color: bool, depth: bool) {
        let mut rect = self.fb.bounds();
        if self.is_enabled(Cap::Other(0x0C11)) {
            // GL_SCISSOR_TEST limits glClear too (section 4.2.3).
            let s = self.fragment.scissor;
            rect = rect.intersect(&Rect {
                x0: s[0],
                y0: s[1],
                x1: s[0].saturating_add(s[2]),
                y1: s[1].saturating_add(s[3]),
            });
        }
        let clear = Clear {
            rect,
            color: color.then(|| {
                (
                    crate::raster::fragment::to_rgba8(self.fragment.clear_color),
                    self.fragment.color_mask,
                )
            }),
            depth: (depth && self.fragment.depth_mask).then_some(self.fragment.clear_depth),
        };
        if clear.color.is_some() || clear.depth.is_some() {
            self.fb.clear(clear);
        }
    }

    /// The viewport rectangle clipped to the framebuffer.
    pub fn viewport_rect(&self) -> Rect {
        let v = &self.viewport;
        Rect {
            x0: v.x,
            y0: v.y,
            x1: v.x.saturating_add(v.width),
            y1: v.y.saturating_add(v.height),
        }
        .intersect(&self.fb.bounds())
    }
}

#[cfg(test)]
#[path = "fast_path_tests.rs"]
mod fast_path_tests;
