//! Triangle rasterization (OpenGL 1.5, section 3.5.1) with integer edge functions.
//!
//! Vertices snap to 1/256 pixel (llvmpipe's subpixel precision). A pixel is
//! covered when its centre is strictly inside all three edges, or on an edge that
//! is a left edge or a bottom edge (GL window coordinates, y up): this tie rule
//! makes any mesh that tiles the plane write every pixel exactly once.
//!
//! Attributes are interpolated perspective-correctly (section 3.5.1, equation 3.9)
//! one of two ways, chosen per triangle:
//! - `Planes`: plane equations of `a/w` and `1/w` in llvmpipe's formulation, so
//!   that rounding matches the reference where it decides ties. Their values at a
//!   pixel are sums of terms as large as the largest `a/w` of the triangle, so
//!   they lose precision where the vertices' `1/w` differ by orders of magnitude.
//! - `Weights`: when the vertices' `1/w` differ by more than [`MAX_PLANE_RATIO`],
//!   each pixel's barycentric weights `b_i = λ_i q_i / Σ λ_j q_j` (λ the screen-space
//!   barycentrics, `q = 1/w`, in f64), and each attribute as `Σ b_i a_i`.
//!   Every term is non-negative inside the triangle, so nothing cancels and a
//!   constant attribute stays constant to within rounding, whatever the `1/w`.
//!
//! Depth is interpolated linearly in window space. Per-fragment lighting (see
//! [`super::shade`]) interpolates its attributes through `Weights` always.

use super::fragment::{Fragment, FragmentOps};
use super::framebuffer::{Framebuffer, PixelTarget};
use super::shade::{FragmentLighting, LitVertex};
use super::small;
use super::span::{Plain, PlainColor, Spans, NARROW};
use super::{Rect, Shading, TexStage, WinVertex};
use glam::Vec4;

/// Subpixel bits of the snapped vertex positions.
pub const SUBPIXEL_BITS: u32 = 8;
const ONE: i64 = 1 << SUBPIXEL_BITS;
const HALF: i64 = ONE / 2;

/// Largest ratio between the vertices' `1/w` for which attributes are
/// interpolated through `Planes` (and round exactly as llvmpipe's). Up to it a
/// constant colour stays within a few hundredths of a level through them
/// (measured on random triangles); beyond it their error grows with the ratio (12
/// levels at 10^4 with the near vertex far outside the viewport, where a vertex
/// close to w = 0 lands), and `Weights` take over.
pub const MAX_PLANE_RATIO: f32 = 16.0;

/// Largest window coordinate magnitude a triangle may have (far beyond the
/// clipper's guard band): it keeps every edge-function product well inside i64.
/// Triangles with a vertex beyond it, or not finite, are not drawn.
pub const MAX_COORD: f32 = (1 << 20) as f32;

/// Whether every vertex lies within [`MAX_COORD`] (false for NaN).
fn placeable(v: &[&WinVertex; 3]) -> bool {
    v.iter()
        .all(|v| v.x.abs() <= MAX_COORD && v.y.abs() <= MAX_COORD)
}

#[inline]
fn snap(v: f32) -> i64 {
    super::round::round_even_f64(v as f64 * ONE as f64)
}

/// The vertices' positions snapped to 1/256 pixel ([`snap`]), or `None` when
/// they are not [`placeable`].
#[inline(always)]
fn snap_vertices(v: &[&WinVertex; 3]) -> Option<([i64; 3], [i64; 3])> {
    #[cfg(target_arch = "x86_64")]
    {
        // SAFETY: SSE2 is part of every x86-64 CPU (the target's baseline), the
        // only requirement of the `#[target_feature(enable = "sse2")]` function.
        unsafe { snap_vertices_sse2(v) }
    }
    #[cfg(not(target_arch = "x86_64"))]
    snap_vertices_portable(v)
}

/// [`snap_vertices`] one coordinate at a time.
#[cfg_attr(target_arch = "x86_64", allow(dead_code))]
#[inline(always)]
fn snap_vertices_portable(v: &[&WinVertex; 3]) -> Option<([i64; 3], [i64; 3])> {
    placeable(v).then(|| (v.map(|v| snap(v.x)), v.map(|v| snap(v.y))))
}

/// [`snap_vertices`] with SSE2, the three x and the three y in one register each:
/// scaling by 256 is exact in `f32` within [`MAX_COORD`], and `cvtps2dq` rounds
/// to nearest, ties to even, as [`snap`]'s addition does.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "sse2")]
#[inline]
fn snap_vertices_sse2(v: &[&WinVertex; 3]) -> Option<([i64; 3], [i64; 3])> {
    use std::arch::x86_64::*;
    let x = _mm_set_ps(0.0, v[2].x, v[1].x, v[0].x);
    let y = _mm_set_ps(0.0, v[2].y, v[1].y, v[0].y);
    let abs = _mm_castsi128_ps(_mm_set1_epi32(0x7fff_ffff));
    let lim = _mm_set1_ps(MAX_COORD);
    // Ordered comparisons: false for NaN.
    let ok = _mm_and_ps(
        _mm_cmple_ps(_mm_and_ps(x, abs), lim),
        _mm_cmple_ps(_mm_and_ps(y, abs), lim),
    );
    if _mm_movemask_ps(ok) != 0xf {
        return None;
    }
    let scale = _mm_set1_ps(ONE as f32);
    let mut xi = [0i32; 4];
    let mut yi = [0i32; 4];
    // SAFETY: unaligned stores of 16 bytes into 16-byte arrays.
    unsafe {
        _mm_storeu_si128(
            xi.as_mut_ptr().cast(),
            _mm_cvtps_epi32(_mm_mul_ps(x, scale)),
        );
        _mm_storeu_si128(
            yi.as_mut_ptr().cast(),
            _mm_cvtps_epi32(_mm_mul_ps(y, scale)),
        );
    }
    Some((
        [xi[0] as i64, xi[1] as i64, xi[2] as i64],
        [yi[0] as i64, yi[1] as i64, yi[2] as i64],
    ))
}

/// A linear function of pixel position in llvmpipe's formulation: set up in the
/// rasterizer's y-down frame from the (unsnapped) vertex positions, with its
/// constant term at the origin, and sampled at integer pixel coordinates
/// `a0 + dadx * x + dady * y`. Using the same arithmetic as the reference keeps
/// rounding identical where it decides ties (depth fighting, nearest texels).
#[derive(Clone, Copy, Debug)]
pub struct Plane<T> {
    pub(crate) a0: T,
    pub(crate) dx: T,
    pub(crate) dy: T,
}

impl<T> Plane<T>
where
    T: Copy
        + std::ops::Sub<Output = T>
        + std::ops::Mul<f32, Output = T>
        + std::ops::Add<Output = T>,
{
    fn new(a: [T; 3], d: &Deltas) -> Self {
        let (a01, a20) = (a[0] - a[1], a[2] - a[0]);
        let dx = (a01 * d.dy20 - a20 * d.dy01) * d.inv;
        let dy = (a20 * d.dx01 - a01 * d.dx20) * d.inv;
        let a0 = a[0] - (dx * (d.x0 - 0.5) + dy * (d.y0 - 0.5));
        Plane { a0, dx, dy }
    }

    /// The value at pixel `px` of row `py_down` (counted from the top).
    #[inline]
    pub(crate) fn at(&self, px: i32, py_down: i32) -> T {
        self.a0 + self.dx * px as f32 + self.dy * py_down as f32
    }
}

impl Plane<Vec4> {
    /// [`Plane::new`] of four lanes, from [`Deltas::splat`]: the same
    /// operations (glam's `Vec4 * f32` multiplies by the splatted scalar).
    #[inline(always)]
    fn new4(a: [Vec4; 3], d: &Deltas) -> Self {
        let s = &d.splat;
        let (a01, a20) = (a[0] - a[1], a[2] - a[0]);
        let dx = (a01 * s.dy20 - a20 * s.dy01) * s.inv;
        let dy = (a20 * s.dx01 - a01 * s.dx20) * s.inv;
        let a0 = a[0] - (dx * s.x0h + dy * s.y0h);
        Plane { a0, dx, dy }
    }

    /// The plane of lane `k`.
    #[inline(always)]
    fn lane(&self, k: usize) -> Plane<f32> {
        Plane {
            a0: self.a0[k],
            dx: self.dx[k],
            dy: self.dy[k],
        }
    }
}

/// Triangle geometry for plane setup, in the y-down frame.
struct Deltas {
    x0: f32,
    y0: f32,
    dx01: f32,
    dy01: f32,
    dx20: f32,
    dy20: f32,
    inv: f32,
    /// The same in every lane, for [`Plane::new4`]: each a whole register
    /// stored and loaded as one (built from the scalars, the compiler would
    /// load four neighbouring scalar stores as one vector, which the processor
    /// cannot forward from the stores and waits for).
    splat: Splats,
}

/// [`Deltas`]' values splatted (`x0h`, `y0h`: `x0 - 0.5`, `y0 - 0.5`).
struct Splats {
    x0h: Vec4,
    y0h: Vec4,
    dx01: Vec4,
    dy01: Vec4,
    dx20: Vec4,
    dy20: Vec4,
    inv: Vec4,
}

impl Deltas {
    fn new(v: [&WinVertex; 3], height: f32) -> Self {
        let (x0, y0) = (v[0].x, height - v[0].y);
        let (x1, y1) = (v[1].x, height - v[1].y);
        let (x2, y2) = (v[2].x, height - v[2].y);
        let (dx01, dy01, dx20, dy20) = (x0 - x1, y0 - y1, x2 - x0, y2 - y0);
        let det = dx01 * dy20 - dx20 * dy01;
        let inv = if det != 0.0 { 1.0 / det } else { 0.0 };
        Deltas {
            x0,
            y0,
            dx01,
            dy01,
            dx20,
            dy20,
            inv,
            splat: Splats {
                x0h: Vec4::splat(x0 - 0.5),
                y0h: Vec4::splat(y0 - 0.5),
                dx01: Vec4::splat(dx01),
                dy01: Vec4::splat(dy01),
                dx20: Vec4::splat(dx20),
                dy20: Vec4::splat(dy20),
                inv: Vec4::splat(inv),
            },
        }
    }
}

/// One edge function `E(p) = a * px + b * py + c`, biased so that covered means `>= 0`.
#[derive(Clone, Copy, Debug)]
pub struct Edge {
    pub(crate) a: i64,
    pub(crate) b: i64,
    pub(crate) c: i64,
}

impl Edge {
    pub(crate) fn new(xa: i64, ya: i64, xb: i64, yb: i64) -> Self {
        let (dx, dy) = (xb - xa, yb - ya);
        // Left edges go down, bottom edges go right (counter-clockwise, y up).
        let tie_included = dy < 0 || (dy == 0 && dx > 0);
        // E(p) = dx * (py - ya) - dy * (px - xa)
        let c = -dx * ya + dy * xa + if tie_included { 0 } else { -1 };
        Edge { a: -dy, b: dx, c }
    }

    #[inline]
    pub(crate) fn at(&self, px: i64, py: i64) -> i64 {
        self.a * px + self.b * py + self.c
    }
}

/// Perspective-correct barycentric weights of the pixel centres (section 3.5.1,
/// equation 3.9): `b_i = λ_i q_i / Σ λ_j q_j` with `q_i = 1/w_i` and `λ_i`
/// proportional to the signed area of the pixel centre and the edge opposite
/// vertex `i`, from the unsnapped vertex positions (as the planes are set up).
/// Evaluated in f64 relative to the pixel centre, from terms of one sign inside
/// the triangle, it has no cancellation.
#[derive(Clone, Copy, Debug)]
struct Weights {
    /// Vertex positions in window coordinates (y up).
    x: [f64; 3],
    y: [f64; 3],
    q: [f64; 3],
    height: i32,
}

impl Weights {
    fn new(v: [&WinVertex; 3], height: i32) -> Self {
        Weights {
            x: v.map(|v| v.x as f64),
            y: v.map(|v| v.y as f64),
            q: v.map(|v| v.inv_w as f64),
            height,
        }
    }

    /// The weights at pixel `px` of row `py_down` (counted from the top); they sum
    /// to 1. Where `Σ λ q` is zero or not finite (a vertex at w = 0), the
    /// screen-space weights `λ` are used instead. Beyond the horizon of the
    /// triangle's plane (only ever asked for as a texture-LOD neighbour) some are
    /// negative.
    #[inline]
    fn at(&self, px: i32, py_down: i32) -> [f32; 3] {
        let cx = px as f64 + 0.5;
        let cy = (self.height - 1 - py_down) as f64 + 0.5;
        let dx = self.x.map(|x| x - cx);
        let dy = self.y.map(|y| y - cy);
        let l = [
            dx[1] * dy[2] - dx[2] * dy[1],
            dx[2] * dy[0] - dx[0] * dy[2],
            dx[0] * dy[1] - dx[1] * dy[0],
        ];
        let p = [l[0] * self.q[0], l[1] * self.q[1], l[2] * self.q[2]];
        let s = p[0] + p[1] + p[2];
        if s != 0.0 && s.is_finite() {
            let inv = 1.0 / s;
            p.map(|x| (x * inv) as f32)
        } else {
            let s = l[0] + l[1] + l[2];
            if s != 0.0 && s.is_finite() {
                l.map(|x| (x / s) as f32)
            } else {
                [1.0 / 3.0; 3]
            }
        }
    }
}

/// `Σ b_i a_i`.
#[inline]
fn mix<T>(b: [f32; 3], a: [T; 3]) -> T
where
    T: Copy + std::ops::Mul<f32, Output = T> + std::ops::Add<Output = T>,
{
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

/// How the perspective-correct attributes of one triangle are evaluated at a pixel.
trait Interp {
    /// Whatever evaluation at one pixel shares between the attributes.
    type At: Copy;
    fn at(&self, px: i32, py_down: i32) -> Self::At;
    /// Primary and secondary colour; `None` when they do not interpolate.
    fn color(&self, at: &Self::At) -> Option<(Vec4, Vec4)>;
    fn fog(&self, at: &Self::At) -> f32;
    /// The texture coordinate up to a positive factor (`(s, t, r, q) / w`, up to scale).
    fn tex(&self, at: &Self::At) -> Vec4;
    /// [`Interp::tex`] at another pixel (the texture LOD's quad neighbours).
    fn tex_at(&self, px: i32, py_down: i32) -> Vec4;
    /// Perspective-correct barycentric weights (for per-fragment lighting).
    fn weights(&self, at: &Self::At) -> [f32; 3];
}

/// Plane equations of `a/w` and `1/w` (llvmpipe's arithmetic).
struct Planes {
    q: Plane<f32>,
    color: Option<Plane<Vec4>>,
    spec: Option<Plane<Vec4>>,
    fog: Option<Plane<f32>>,
    tex: Option<Plane<Vec4>>,
    needs_q: bool,
    /// For per-fragment lighting only.
    weights: Option<Weights>,
}

impl Interp for Planes {
    /// The pixel and `1 / (1/w)` there.
    type At = (i32, i32, f32);

    #[inline]
    fn at(&self, px: i32, pyd: i32) -> Self::At {
        let inv_q = if self.needs_q {
            1.0 / self.q.at(px, pyd)
        } else {
            1.0
        };
        (px, pyd, inv_q)
    }

    #[inline]
    fn color(&self, &(px, pyd, inv_q): &Self::At) -> Option<(Vec4, Vec4)> {
        self.color.map(|cp| {
            let c = cp.at(px, pyd) * inv_q;
            let s = self.spec.map_or(Vec4::ZERO, |sp| sp.at(px, pyd) * inv_q);
            (c, s)
        })
    }

    #[inline]
    fn fog(&self, &(px, pyd, inv_q): &Self::At) -> f32 {
        self.fog.map_or(0.0, |p| p.at(px, pyd) * inv_q)
    }

    #[inline]
    fn tex(&self, &(px, pyd, _): &Self::At) -> Vec4 {
        self.tex_at(px, pyd)
    }

    #[inline]
    fn tex_at(&self, px: i32, pyd: i32) -> Vec4 {
        self.tex.map_or(Vec4::ZERO, |p| p.at(px, pyd))
    }

    #[inline]
    fn weights(&self, &(px, pyd, _): &Self::At) -> [f32; 3] {
        self.weights.map_or([1.0 / 3.0; 3], |w| w.at(px, pyd))
    }
}

/// Every attribute as `Σ b_i a_i` from [`Weights`].
struct Weighted {
    weights: Weights,
    /// Primary and secondary colours, when they interpolate.
    colors: Option<([Vec4; 3], [Vec4; 3])>,
    fog: [f32; 3],
    tex: [Vec4; 3],
}

impl Interp for Weighted {
    type At = [f32; 3];

    #[inline]
    fn at(&self, px: i32, pyd: i32) -> Self::At {
        self.weights.at(px, pyd)
    }

    #[inline]
    fn color(&self, b: &Self::At) -> Option<(Vec4, Vec4)> {
        self.colors.map(|(c, s)| (mix(*b, c), mix(*b, s)))
    }

    #[inline]
    fn fog(&self, b: &Self::At) -> f32 {
        mix(*b, self.fog)
    }

    #[inline]
    fn tex(&self, b: &Self::At) -> Vec4 {
        mix(*b, self.tex)
    }

    #[inline]
    fn tex_at(&self, px: i32, pyd: i32) -> Vec4 {
        mix(self.weights.at(px, pyd), self.tex)
    }

    #[inline]
    fn weights(&self, b: &Self::At) -> [f32; 3] {
        *b
    }
}

/// Rasterizes a triangle into `fb` within `clip`. Winding does not matter here:
/// facing and culling were decided upstream.
pub fn draw_triangle(
    fb: &mut Framebuffer,
    ops: &FragmentOps,
    clip: Rect,
    v: [&WinVertex; 3],
    shading: Shading,
) {
    draw_lit_triangle(fb, ops, clip, v, shading, None, None)
}

/// [`draw_triangle`] with a texture stage: texture coordinates interpolate
/// perspective-correctly as `(s/w, t/w, q/w)`, the level of detail comes from
/// their screen-space differences, and the texture function applies before the
/// colour sum and fog (section 3.9).
pub fn draw_textured_triangle(
    fb: &mut Framebuffer,
    ops: &FragmentOps,
    clip: Rect,
    v: [&WinVertex; 3],
    shading: Shading,
    tex: Option<&TexStage>,
) {
    draw_lit_triangle(fb, ops, clip, v, shading, tex, None)
}

/// [`draw_textured_triangle`] with optional per-fragment lighting: with `lit`, the
/// vertices' eye-space positions, normals and colours (`lit.1`, in the order of
/// `v`) are interpolated and each fragment's primary and secondary colours come
/// from [`FragmentLighting::shade`] instead of the vertex colours (`shading` is
/// then ignored); texturing, colour sum and fog apply on top as usual.
pub fn draw_lit_triangle<T: PixelTarget>(
    fb: &mut T,
    ops: &FragmentOps,
    clip: Rect,
    v: [&WinVertex; 3],
    shading: Shading,
    tex: Option<&TexStage>,
    lit: Option<(&FragmentLighting, [&LitVertex; 3])>,
) {
    draw(fb, ops, clip, v, shading, tex, lit, Path::Fastest)
}

/// Which pixel loop [`draw`] runs (each gives the same bytes; the choice is for tests).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[cfg_attr(not(test), allow(dead_code))]
enum Path {
    /// [`small`]'s path for small triangles and [`Plain`]'s span loop where the
    /// state allows, with SIMD where the CPU has it.
    Fastest,
    /// [`Path::Fastest`] without the AVX2 build.
    Portable,
    /// [`Plain`]'s span loop where the state allows, for small triangles too.
    Spans,
    /// The general per-pixel loop always.
    General,
}

/// [`draw_lit_triangle`] without per-fragment lighting and texturing, inlined
/// into the caller's loop (a bin's), so that the common early exits cost no call.
#[inline(always)]
pub(crate) fn draw_inline<T: PixelTarget>(
    fb: &mut T,
    ops: &FragmentOps,
    clip: Rect,
    v: [&WinVertex; 3],
    shading: Shading,
    tex: Option<&TexStage>,
) {
    draw(fb, ops, clip, v, shading, tex, None, Path::Fastest)
}

/// [`draw_inline`] of a small triangle whose early steps are done: `v`
/// counter-clockwise, snapped to `xs`, `ys`, its small box within the clip
/// rectangle and the target `r`, and the centres it covers there `mask`
/// (nonzero), as `draw` computes them (`super::reject` does, eight at a time).
#[inline]
pub(crate) fn draw_small<T: PixelTarget>(
    fb: &mut T,
    ops: &FragmentOps,
    v: [&WinVertex; 3],
    shading: Shading,
    tex: Option<&TexStage>,
    small: ([i64; 3], [i64; 3], Rect, u32),
) {
    let (xs, ys, r, mask) = small;
    draw_covered(
        fb,
        ops,
        v,
        shading,
        tex,
        None,
        Path::Fastest,
        &mut Covered::Small(mask),
        r,
        &xs,
        &ys,
    );
}

/// The part of a small smooth triangle's [`Plain`] state that is the same for
/// every triangle of a bin (what `Plain::of` works out from the fragment
/// operations), found once: [`SmallSmooth::draw`] then builds each triangle's
/// plain state as [`draw_small`] does, without deciding it all again.
#[derive(Clone, Copy, Debug)]
pub(crate) struct SmallSmooth {
    depth: Option<(crate::core::types::CompareFunc, bool, u32)>,
    mask: u32,
    color_sum: bool,
}

impl SmallSmooth {
    /// The state for `ops` into a target with `depth_bits` of depth, or `None`
    /// where [`draw_small`]'s triangles would not take the plain path (a
    /// texture, polygon offset, or an operation [`Plain`] leaves to the
    /// general path).
    pub(crate) fn new(ops: &FragmentOps, depth_bits: u32, textured: bool) -> Option<SmallSmooth> {
        let plain = !textured && ops.offset.is_none() && Plain::allows(ops, depth_bits > 0);
        plain.then(|| SmallSmooth {
            depth: ops.depth_func.map(|f| (f, ops.depth_write, depth_bits)),
            // As `Plain::of`: a byte of 1 per channel let through, times 0xff.
            mask: u32::from_le_bytes(ops.color_mask.map(u8::from)) * 0xff,
            color_sum: ops.color_sum,
        })
    }

    /// [`draw_small`] of smooth-shaded `v` (its box `r` within the clip
    /// rectangle and the target, covered centres `mask`), with the planes and
    /// state `draw_covered` builds; false, and nothing drawn, where the
    /// vertices' 1/w are not well conditioned (the caller then draws it by
    /// [`draw_small`], which takes the weights).
    #[inline]
    pub(crate) fn draw<T: PixelTarget>(
        &self,
        fb: &mut T,
        v: [&WinVertex; 3],
        r: Rect,
        mask: u32,
    ) -> bool {
        let q = [v[0].inv_w, v[1].inv_w, v[2].inv_w];
        let (qmin, qmax) = (q[0].min(q[1]).min(q[2]), q[0].max(q[1]).max(q[2]));
        if !(qmin > 0.0 && qmax <= qmin * MAX_PLANE_RATIO) {
            return false;
        }
        let d = Deltas::new(v, fb.height() as f32);
        let zq = Plane::new4(zq_of(v), &d);
        let planes_of = |a: [Vec4; 3]| {
            Plane::new4(
                [a[0] * v[0].inv_w, a[1] * v[1].inv_w, a[2] * v[2].inv_w],
                &d,
            )
        };
        let p = Plain {
            depth: self.depth,
            z: zq.lane(0),
            mask: self.mask,
            color: PlainColor::Smooth {
                q: zq.lane(1),
                color: planes_of([v[0].color, v[1].color, v[2].color]),
                spec: self
                    .color_sum
                    .then(|| planes_of([v[0].spec, v[1].spec, v[2].spec])),
            },
        };
        fb.fill_plain(&p, &mut Covered::Small(mask), r, true);
        true
    }
}

/// Depth and 1/w of the three vertices, one lane each, for a joint plane set-up
/// (element by element: `array::map` here was a call per triangle).
#[inline(always)]
fn zq_of(v: [&WinVertex; 3]) -> [Vec4; 3] {
    [
        Vec4::new(v[0].z, v[0].inv_w, 0.0, 0.0),
        Vec4::new(v[1].z, v[1].inv_w, 0.0, 0.0),
        Vec4::new(v[2].z, v[2].inv_w, 0.0, 0.0),
    ]
}

/// [`draw_lit_triangle`] through the pixel loops `path` allows.
#[allow(clippy::too_many_arguments)]
#[inline(always)]
fn draw<T: PixelTarget>(
    fb: &mut T,
    ops: &FragmentOps,
    clip: Rect,
    v: [&WinVertex; 3],
    shading: Shading,
    tex: Option<&TexStage>,
    lit: Option<(&FragmentLighting, [&LitVertex; 3])>,
    path: Path,
) {
    let Some((mut xs, mut ys)) = snap_vertices(&v) else {
        return;
    };
    let mut v = v;
    let mut lit = lit;
    let area = (xs[1] - xs[0]) * (ys[2] - ys[0]) - (xs[2] - xs[0]) * (ys[1] - ys[0]);
    if area == 0 {
        return;
    }
    if area < 0 {
        v.swap(1, 2);
        xs.swap(1, 2);
        ys.swap(1, 2);
        if let Some((_, lv)) = lit.as_mut() {
            lv.swap(1, 2);
        }
    }
    let bbox = snapped_bounds(&xs, &ys);
    let r = bbox.intersect(&clip).intersect(&fb.bounds());
    if r.is_empty() {
        return;
    }
    // Most triangles of a finely tessellated mesh cover no pixel centre at all:
    // they end here, before any plane setup.
    let fast = matches!(path, Path::Fastest | Path::Portable);
    let mut r = r;
    // Built in place and lent on: the spans are large, and each move of them a copy.
    let mut covered = if fast && small::fits(&bbox) {
        let mask = small::coverage(&xs, &ys, r);
        if mask == 0 {
            return;
        }
        Covered::Small(mask)
    } else if fast && small::fits_medium(&bbox) {
        let mask = small::coverage_medium(&xs, &ys, r);
        if mask == 0 {
            return;
        }
        Covered::Medium(mask)
    } else {
        Covered::Spans(Spans::new(&edges_of(&xs, &ys), r))
    };
    if let Covered::Spans(spans) = &mut covered {
        let skipped = spans.skip_empty(r.y1 - r.y0);
        if skipped == r.y1 - r.y0 {
            return;
        }
        r.y0 += skipped;
    }
    draw_covered(
        fb,
        ops,
        v,
        shading,
        tex,
        lit,
        path,
        &mut covered,
        r,
        &xs,
        &ys,
    );
}

/// The rest of [`draw`] for a triangle that covers some pixel centre of `r`:
/// `covered` (counter-clockwise vertices `v`, snapped to `xs`, `ys`). Kept apart
/// so that the common early exits of [`draw`] stay short.
#[allow(clippy::too_many_arguments)]
#[inline(never)]
fn draw_covered<T: PixelTarget>(
    fb: &mut T,
    ops: &FragmentOps,
    v: [&WinVertex; 3],
    shading: Shading,
    tex: Option<&TexStage>,
    lit: Option<(&FragmentLighting, [&LitVertex; 3])>,
    path: Path,
    covered: &mut Covered,
    r: Rect,
    xs: &[i64; 3],
    ys: &[i64; 3],
) {
    let d = Deltas::new(v, fb.height() as f32);
    let q = [v[0].inv_w, v[1].inv_w, v[2].inv_w];
    // Depth and 1/w set up together, one lane each: the operations of two
    // scalar set-ups, so their values.
    let zq = Plane::new4(zq_of(v), &d);
    let (mut zplane, qplane) = (zq.lane(0), zq.lane(1));
    if let Some((factor, units)) = ops.offset {
        // Section 3.5.5: o = m * factor + r * units, with m the larger depth slope.
        let m = zplane.dx.abs().max(zplane.dy.abs());
        zplane.a0 += m * factor + units * fb.depth_resolution();
    }
    let (qmin, qmax) = (q[0].min(q[1]).min(q[2]), q[0].max(q[1]).max(q[2]));
    // A NaN, zero or negative 1/w fails this too and takes the weights.
    let well_conditioned = qmin > 0.0 && qmax <= qmin * MAX_PLANE_RATIO;
    let planes_of = |a: [Vec4; 3]| {
        Plane::new4(
            [a[0] * v[0].inv_w, a[1] * v[1].inv_w, a[2] * v[2].inv_w],
            &d,
        )
    };
    if path != Path::General && tex.is_none() && lit.is_none() {
        let smooth_planes = || {
            well_conditioned.then(|| {
                (
                    qplane,
                    planes_of([v[0].color, v[1].color, v[2].color]),
                    ops.color_sum
                        .then(|| planes_of([v[0].spec, v[1].spec, v[2].spec])),
                )
            })
        };
        let bits = fb.depth_bits();
        let simd = path != Path::Portable;
        let plain = || Plain::of(ops, shading, zplane, bits > 0, bits, smooth_planes);
        // A small triangle's `Plain` of its own, which no out-of-line call
        // sees: it stays in registers (the spans' is written to memory, and
        // reading it back field by field stalls on the stores).
        if let Covered::Small(mask) = *covered {
            if let Some(p) = plain() {
                fb.fill_plain(&p, &mut Covered::Small(mask), r, simd);
                return;
            }
        } else if let Covered::Medium(mask) = *covered {
            if let Some(p) = plain() {
                fb.fill_plain(&p, &mut Covered::Medium(mask), r, simd);
                return;
            }
        } else if let Some(p) = plain() {
            fb.fill_plain(&p, covered, r, simd);
            return;
        }
    }
    // The general path writes now: a target that defers plain triangles
    // (`super::deferred`) first draws what it holds, to keep primitive order.
    fb.settle();
    let spans = match covered {
        Covered::Spans(spans) => *spans,
        Covered::Small(_) | Covered::Medium(_) => Spans::new(&edges_of(xs, ys), r),
    };
    let (flat_c, flat_s) = match shading {
        Shading::Flat { color, spec } => (color, spec),
        Shading::Smooth => (Vec4::ZERO, Vec4::ZERO),
    };
    // Vertex colours interpolate for smooth shading unless lighting is per fragment.
    let smooth = shading == Shading::Smooth && lit.is_none();
    let px = Pixels {
        r,
        spans,
        z: zplane,
        flat: (flat_c, flat_s),
        tex,
        lit,
    };
    if well_conditioned {
        let color = smooth.then(|| planes_of([v[0].color, v[1].color, v[2].color]));
        let spec = (smooth && ops.color_sum).then(|| planes_of([v[0].spec, v[1].spec, v[2].spec]));
        let texp = tex.map(|_| planes_of([v[0].tex, v[1].tex, v[2].tex]));
        let fogp = ops.fog.is_some().then(|| {
            Plane::new(
                [
                    v[0].fog * v[0].inv_w,
                    v[1].fog * v[1].inv_w,
                    v[2].fog * v[2].inv_w,
                ],
                &d,
            )
        });
        let planes = Planes {
            q: qplane,
            needs_q: color.is_some() || fogp.is_some(),
            color,
            spec,
            fog: fogp,
            tex: texp,
            weights: lit.map(|_| Weights::new(v, fb.height())),
        };
        if lit.is_some() {
            px.fill::<_, _, true>(fb, ops, &planes);
        } else {
            px.fill::<_, _, false>(fb, ops, &planes);
        }
    } else {
        let weighted = Weighted {
            weights: Weights::new(v, fb.height()),
            colors: smooth.then(|| {
                let spec = if ops.color_sum {
                    [v[0].spec, v[1].spec, v[2].spec]
                } else {
                    [Vec4::ZERO; 3]
                };
                ([v[0].color, v[1].color, v[2].color], spec)
            }),
            fog: [v[0].fog, v[1].fog, v[2].fog],
            tex: [v[0].tex, v[1].tex, v[2].tex],
        };
        if lit.is_some() {
            px.fill::<_, _, true>(fb, ops, &weighted);
        } else {
            px.fill::<_, _, false>(fb, ops, &weighted);
        }
    }
}

/// The pixel centres a triangle covers, as `draw` finds them.
// On the stack for one triangle: boxing the larger variant would allocate.
#[allow(clippy::large_enum_variant)]
pub enum Covered {
    /// A `small` triangle's, in its box.
    Small(u32),
    /// A medium triangle's (`small::fits_medium`), in its box.
    Medium(u64),
    /// A larger one's runs, from the first row with a covered centre on.
    Spans(Spans),
}

impl Covered {
    /// Runs the fragments of plain triangle `p` at these pixels of `r` into
    /// `fb`; `simd`: whether the AVX2 loop may run (same bytes without).
    #[inline(always)]
    pub(crate) fn fill<T: PixelTarget>(&mut self, p: &Plain, fb: &mut T, r: Rect, simd: bool) {
        match self {
            Covered::Small(mask) => small::fill(p, fb, r, *mask),
            Covered::Medium(mask) => small::fill_medium(p, fb, r, *mask),
            Covered::Spans(spans) => p.fill(fb, spans, r, simd),
        }
    }
}

/// The pixels whose centres the snapped vertices `xs`, `ys` can cover.
pub(crate) fn snapped_bounds(xs: &[i64; 3], ys: &[i64; 3]) -> Rect {
    let (x_min, x_max) = (xs[0].min(xs[1]).min(xs[2]), xs[0].max(xs[1]).max(xs[2]));
    let (y_min, y_max) = (ys[0].min(ys[1]).min(ys[2]), ys[0].max(ys[1]).max(ys[2]));
    Rect {
        x0: ((x_min - HALF) >> SUBPIXEL_BITS) as i32,
        y0: ((y_min - HALF) >> SUBPIXEL_BITS) as i32,
        x1: (((x_max - HALF) >> SUBPIXEL_BITS) + 1) as i32,
        y1: (((y_max - HALF) >> SUBPIXEL_BITS) + 1) as i32,
    }
}

/// The pixel rectangle [`draw_lit_triangle`] rasterizes for vertices `v` (before
/// clipping to its clip rectangle); `None` when it draws nothing at all (zero area
/// after snapping, or, for a box of at most [`SMALL_BOX`] pixels, no pixel centre
/// covered). A triangle never touches a pixel outside it.
pub fn pixel_bounds(v: [&WinVertex; 3]) -> Option<Rect> {
    if !placeable(&v) {
        return None;
    }
    let mut xs = [snap(v[0].x), snap(v[1].x), snap(v[2].x)];
    let mut ys = [snap(v[0].y), snap(v[1].y), snap(v[2].y)];
    let area = (xs[1] - xs[0]) * (ys[2] - ys[0]) - (xs[2] - xs[0]) * (ys[1] - ys[0]);
    if area == 0 {
        return None;
    }
    let b = snapped_bounds(&xs, &ys);
    let (w, h) = (b.x1 - b.x0, b.y1 - b.y0);
    if w <= NARROW && w * h <= SMALL_BOX {
        // Most triangles of a finely tessellated mesh cover no pixel centre: a
        // batch need not record them. (The test is cheap only for small boxes.)
        if area < 0 {
            xs.swap(1, 2);
            ys.swap(1, 2);
        }
        let mut spans = Spans::new(&edges_of(&xs, &ys), b);
        if spans.skip_empty(h) == h {
            return None;
        }
    }
    Some(b)
}

/// Largest box (in pixels, and at most 8 wide) for which [`pixel_bounds`] tests
/// whether any pixel centre is covered.
pub const SMALL_BOX: i32 = 16;

/// The edge functions of a counter-clockwise triangle of snapped vertices.
#[inline]
fn edges_of(xs: &[i64; 3], ys: &[i64; 3]) -> [Edge; 3] {
    [
        Edge::new(xs[0], ys[0], xs[1], ys[1]),
        Edge::new(xs[1], ys[1], xs[2], ys[2]),
        Edge::new(xs[2], ys[2], xs[0], ys[0]),
    ]
}

/// What the pixel loop of one triangle needs besides its attribute interpolation.
struct Pixels<'a> {
    r: Rect,
    spans: Spans,
    z: Plane<f32>,
    flat: (Vec4, Vec4),
    tex: Option<&'a TexStage<'a>>,
    lit: Option<(&'a FragmentLighting<'a>, [&'a LitVertex; 3])>,
}

impl Pixels<'_> {
    /// The pixel loop; `LIT`: whether `self.lit` is set (a separate instance keeps
    /// the per-vertex colour path free of the per-fragment lighting test).
    fn fill<T: PixelTarget, I: Interp, const LIT: bool>(
        &self,
        fb: &mut T,
        ops: &FragmentOps,
        interp: &I,
    ) {
        let (r, zplane, tex) = (self.r, self.z, self.tex);
        let mut spans = self.spans;
        let (w, height) = (fb.width() as usize, fb.height());
        let early = ops.early_depth();
        for py in r.y0..r.y1 {
            let (lo, hi) = spans.next_row();
            let pyd = height - 1 - py;
            for px in lo..hi {
                let z = zplane.at(px, pyd);
                let idx = py as usize * w + px as usize;
                if early && !ops.depth_only(fb, idx, px, py, z) {
                    continue;
                }
                let at = interp.at(px, pyd);
                let (color, spec) = match self.lit {
                    Some((l, lv)) if LIT => {
                        let c = l.shade(lv, interp.weights(&at));
                        (c.primary, c.secondary)
                    }
                    _ => interp.color(&at).unwrap_or(self.flat),
                };
                let fog = interp.fog(&at);
                let color = match tex {
                    Some(t) => {
                        let n = interp.tex(&at);
                        let inv_tq = 1.0 / n.w;
                        let (s, tt) = (n.x * inv_tq, n.y * inv_tq);
                        let rho2 = if t.sampler.uses_lod() {
                            // llvmpipe takes one level of detail per 2x2 quad (aligned
                            // in its y-down frame) from differences of the coordinates
                            // at the quad's pixels; do the same.
                            let st_at = |x: i32, gy: i32| {
                                let n = interp.tex_at(x, height - 1 - gy);
                                (n.x / n.w, n.y / n.w)
                            };
                            let ry0 = pyd & !1;
                            let qx = px & !1;
                            let g0 = height - 1 - ry0;
                            let (s00, t00) = st_at(qx, g0);
                            let (s10, t10) = st_at(qx + 1, g0);
                            let (s01, t01) = st_at(qx, g0 - 1);
                            t.sampler.rho2(s10 - s00, t10 - t00, s01 - s00, t01 - t00)
                        } else {
                            1.0
                        };
                        let texel = t.sampler.sample_rho2(s, tt, rho2);
                        crate::core::texture::tex_env(
                            t.mode,
                            t.sampler.base_format(),
                            color,
                            texel,
                            t.env_color,
                        )
                    }
                    None => color,
                };
                let frag = Fragment {
                    x: px,
                    y: py,
                    z,
                    color,
                    spec,
                    fog,
                };
                if early {
                    ops.write_color(fb, idx, &frag);
                } else {
                    ops.write(fb, idx, &frag);
                }
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn wv(x: f32, y: f32) -> WinVertex {
        WinVertex {
            x,
            y,
            z: 0.5,
            inv_w: 1.0,
            color: Vec4::ONE,
            spec: Vec4::ZERO,
            fog: 0.0,
            tex: Vec4::ZERO,
        }
    }

    const OPS: FragmentOps = FragmentOps::simple(None);

    /// Adds 1 to the red channel of every covered pixel by drawing with a colour of 1/255.
    fn count_coverage(tris: &[[WinVertex; 3]], size: i32) -> Vec<u32> {
        let mut counts = vec![0u32; (size * size) as usize];
        for t in tris {
            let mut fb = Framebuffer::new(size, size, 0);
            let r = fb.bounds();
            draw_triangle(&mut fb, &OPS, r, [&t[0], &t[1], &t[2]], Shading::Smooth);
            for (i, p) in fb.color.iter().enumerate() {
                if p[0] != 0 {
                    counts[i] += 1;
                }
            }
        }
        counts
    }

    /// Depth and 1/w are set up as the lanes of one [`Plane<Vec4>`]: each lane
    /// must hold exactly the bits of the scalar set-up of that attribute.
    #[test]
    fn vector_plane_lanes_are_the_scalar_planes() {
        let mut rng = crate::raster::test_rng::Rng(0x9e37_79b9_7f4a_7c15);
        for case in 0..2000 {
            let scale = [1.0, 300.0, 1e5][case % 3];
            let mut v = [0, 1, 2].map(|_| wv(rng.range(-scale, scale), rng.range(-scale, scale)));
            for w in &mut v {
                w.z = rng.range(-0.5, 1.5);
                w.inv_w = rng.range(1e-4, 4.0);
            }
            if case % 7 == 0 {
                v[2] = v[1]; // degenerate: the inverse determinant is 0
            }
            let v = [&v[0], &v[1], &v[2]];
            let d = Deltas::new(v, 480.0);
            let lanes = [0, 1, 2].map(|i| Vec4::new(v[i].z, v[i].inv_w, 0.0, 0.0));
            let bits = |p: Plane<f32>| [p.a0, p.dx, p.dy].map(f32::to_bits);
            let z = Plane::new([v[0].z, v[1].z, v[2].z], &d);
            let q = Plane::new([v[0].inv_w, v[1].inv_w, v[2].inv_w], &d);
            // The generic set-up and the splatted one the triangles use.
            for zq in [Plane::new(lanes, &d), Plane::new4(lanes, &d)] {
                assert_eq!(bits(zq.lane(0)), bits(z), "case {case}: depth");
                assert_eq!(bits(zq.lane(1)), bits(q), "case {case}: 1/w");
            }
        }
    }

    #[test]
    fn mesh_tiling_the_viewport_writes_every_pixel_exactly_once() {
        // An irregular grid of vertices, off pixel centres and on them, tiles [0,32]^2.
        let n = 7;
        let size = 32;
        let mut pts = vec![];
        for j in 0..=n {
            for i in 0..=n {
                let mut x = i as f32 * size as f32 / n as f32;
                let mut y = j as f32 * size as f32 / n as f32;
                if i > 0 && i < n && j > 0 && j < n {
                    x += ((i * 7 + j * 3) % 5) as f32 * 0.37 - 0.7;
                    y += ((i * 3 + j * 5) % 7) as f32 * 0.21 - 0.6;
                    if (i + j) % 3 == 0 {
                        x = x.round() + 0.5; // exactly on pixel centres
                        y = y.round() + 0.5;
                    }
                }
                pts.push(wv(x, y));
            }
        }
        let idx = |i: usize, j: usize| pts[j * (n + 1) + i];
        let mut tris = vec![];
        for j in 0..n {
            for i in 0..n {
                if (i + j) % 2 == 0 {
                    tris.push([idx(i, j), idx(i + 1, j), idx(i + 1, j + 1)]);
                    tris.push([idx(i, j), idx(i + 1, j + 1), idx(i, j + 1)]);
                } else {
                    tris.push([idx(i, j), idx(i + 1, j), idx(i, j + 1)]);
                    tris.push([idx(i + 1, j), idx(i + 1, j + 1), idx(i, j + 1)]);
                }
            }
        }
        let counts = count_coverage(&tris, size);
        assert!(counts.iter().all(|&c| c == 1), "{:?}", counts);
    }

    #[test]
    fn fan_around_a_pixel_centre_covers_it_once() {
        let c = wv(8.5, 8.5);
        let ring = [
            wv(2.0, 2.0),
            wv(14.0, 2.0),
            wv(14.0, 14.0),
            wv(2.0, 14.0),
            wv(8.5, 1.0),
        ];
        let order = [0, 4, 1, 2, 3, 0];
        let tris: Vec<_> = order
            .windows(2)
            .map(|w| [c, ring[w[0]], ring[w[1]]])
            .collect();
        let counts = count_coverage(&tris, 16);
        assert_eq!(counts[8 * 16 + 8], 1);
        assert!(counts.iter().all(|&k| k <= 1));
    }

    #[test]
    fn ties_include_left_and_bottom_edges() {
        // Axis-aligned square [2,4]x[2,4] with edges through pixel centres... of none:
        // centres at .5 are strictly inside, so exactly 4 pixels.
        let tris = [
            [wv(2.0, 2.0), wv(4.0, 2.0), wv(4.0, 4.0)],
            [wv(2.0, 2.0), wv(4.0, 4.0), wv(2.0, 4.0)],
        ];
        assert_eq!(count_coverage(&tris, 8).iter().sum::<u32>(), 4);
        // Square [2.5,4.5]^2: left edge x=2.5 and bottom edge y=2.5 pass through centres and are included.
        let tris = [
            [wv(2.5, 2.5), wv(4.5, 2.5), wv(4.5, 4.5)],
            [wv(2.5, 2.5), wv(4.5, 4.5), wv(2.5, 4.5)],
        ];
        let counts = count_coverage(&tris, 8);
        assert_eq!(counts[2 * 8 + 2], 1, "bottom-left corner pixel");
        assert_eq!(counts[4 * 8 + 4], 0, "top-right corner pixel");
        assert_eq!(counts.iter().sum::<u32>(), 4);
    }

    #[test]
    fn smooth_colour_interpolates_to_midpoint() {
        let mut a = wv(0.0, 0.0);
        let mut b = wv(64.0, 0.0);
        let mut c = wv(0.0, 64.0);
        a.color = Vec4::new(0.0, 0.0, 0.0, 1.0);
        b.color = Vec4::new(1.0, 0.0, 0.0, 1.0);
        c.color = Vec4::new(0.0, 0.0, 0.0, 1.0);
        let mut fb = Framebuffer::new(64, 64, 0);
        let r = fb.bounds();
        draw_triangle(&mut fb, &OPS, r, [&a, &b, &c], Shading::Smooth);
        // pixel (31, 0) centre x = 31.5 -> red = 31.5/64 * 255 = 125.5 -> 126 (ties to even)
        assert_eq!(fb.pixel(31, 0)[0], 126);
        let _ = (&mut a, &mut b, &mut c);
    }

    /// A triangle with one vertex far outside the 64 x 64 target at `1/w = q0`
    /// (where a vertex near w = 0 lands, clipped to the guard band) and the others
    /// inside it at 1/w = 1, constant colour.
    fn constant_colour_image(q0: f32, color: Vec4) -> Framebuffer {
        let mut a = wv(12000.0, 9000.0);
        let mut b = wv(61.0, 5.0);
        let mut c = wv(20.0, 60.0);
        for v in [&mut a, &mut b, &mut c] {
            v.color = color;
        }
        a.inv_w = q0;
        let mut fb = Framebuffer::new(64, 64, 0);
        let r = fb.bounds();
        draw_triangle(&mut fb, &OPS, r, [&a, &b, &c], Shading::Smooth);
        fb
    }

    #[test]
    fn constant_colour_stays_constant_whatever_the_vertices_w() {
        // Not dyadic (a power-of-two colour would scale the 1/w plane exactly) and no
        // channel is a rounding tie.
        let color = Vec4::new(0.33, 0.61, 0.87, 1.0);
        let want = to_rgba8_for_test(color);
        for q0 in [1.0f32, 4.0, 15.0, 17.0, 1e3, 1e4, 1e6, 1e12, 1e30, 1e-4] {
            let fb = constant_colour_image(q0, color);
            let covered = fb.color.iter().filter(|p| p[3] != 0).count();
            assert!(covered > 1000, "q0 = {q0}: {covered} pixels");
            for p in fb.color.iter().filter(|p| p[3] != 0) {
                for k in 0..3 {
                    assert!(
                        p[k].abs_diff(want[k]) <= 1,
                        "q0 = {q0}: pixel {p:?}, want {want:?}"
                    );
                }
            }
        }
    }

    fn to_rgba8_for_test(c: Vec4) -> [u8; 4] {
        super::super::fragment::to_rgba8(c)
    }

    #[test]
    fn weights_match_planes_on_a_well_conditioned_perspective_triangle() {
        // Colour varying across a triangle whose 1/w differ 3x: the plane path and
        // the weights agree to well under a level at every pixel.
        let mut v = [wv(3.0, 2.0), wv(61.0, 5.0), wv(20.0, 60.0)];
        v[0].inv_w = 3.0;
        v[0].color = Vec4::new(1.0, 0.0, 0.2, 1.0);
        v[1].color = Vec4::new(0.0, 1.0, 0.4, 1.0);
        v[2].color = Vec4::new(0.0, 0.0, 0.9, 1.0);
        let vr = [&v[0], &v[1], &v[2]];
        let d = Deltas::new(vr, 64.0);
        let cp = Plane::new(vr.map(|v| v.color * v.inv_w), &d);
        let qp = Plane::new(vr.map(|v| v.inv_w), &d);
        let w = Weights::new(vr, 64);
        for (px, pyd) in [(28, 41), (15, 50), (40, 55), (22, 20)] {
            let plane = cp.at(px, pyd) / qp.at(px, pyd);
            let b = w.at(px, pyd);
            assert!((b[0] + b[1] + b[2] - 1.0).abs() < 1e-6);
            assert!(b.iter().all(|&x| x >= 0.0), "{b:?} at ({px}, {pyd})");
            let weighted = mix(b, vr.map(|v| v.color));
            let err = (plane - weighted).abs().max_element() * 255.0;
            assert!(err < 0.05, "{err} levels at ({px}, {pyd})");
        }
    }

    #[test]
    fn weights_survive_a_vertex_at_w_zero_and_pixels_beyond_the_horizon() {
        let mut v = [wv(3.0, 2.0), wv(61.0, 5.0), wv(20.0, 60.0)];
        v[0].inv_w = f32::INFINITY;
        v[1].inv_w = -1.0;
        let vr = [&v[0], &v[1], &v[2]];
        let w = Weights::new(vr, 64);
        for (px, pyd) in [(20, 30), (0, 0), (63, 63), (-100, 1000)] {
            let b = w.at(px, pyd);
            assert!(b.iter().all(|x| x.is_finite()), "{b:?}");
            assert!((b[0] + b[1] + b[2] - 1.0).abs() < 1e-5, "{b:?}");
        }
        let mut fb = Framebuffer::new(64, 64, 0);
        let r = fb.bounds();
        draw_triangle(&mut fb, &OPS, r, vr, Shading::Smooth);
        assert!(fb.color.iter().any(|p| p[3] != 0));
    }

    #[test]
    fn vertices_not_finite_or_beyond_max_coord_draw_nothing() {
        let mut fb = Framebuffer::new(16, 16, 16);
        let r = fb.bounds();
        for bad in [
            f32::NAN,
            f32::INFINITY,
            -f32::INFINITY,
            3.0e9,
            MAX_COORD * 2.0,
        ] {
            let (a, mut b, c) = (wv(1.0, 1.0), wv(15.0, 2.0), wv(3.0, 14.0));
            b.x = bad;
            draw_triangle(&mut fb, &OPS, r, [&a, &b, &c], Shading::Smooth);
            assert!(fb.color.iter().all(|p| p[3] == 0), "x = {bad}");
            assert_eq!(pixel_bounds([&a, &b, &c]), None);
            b.x = 15.0;
            b.y = bad;
            draw_triangle(&mut fb, &OPS, r, [&a, &b, &c], Shading::Smooth);
            assert!(fb.color.iter().all(|p| p[3] == 0), "y = {bad}");
        }
        // Just inside the limit it is drawn (clipped to the target).
        let (a, b, c) = (wv(1.0, 1.0), wv(MAX_COORD, 2.0), wv(3.0, 14.0));
        draw_triangle(&mut fb, &OPS, r, [&a, &b, &c], Shading::Smooth);
        assert!(fb.color.iter().any(|p| p[3] != 0));
    }

    /// xorshift64: deterministic cases without a crate.
    struct Rng(u64);

    impl Rng {
        fn unit(&mut self) -> f32 {
            self.0 ^= self.0 << 13;
            self.0 ^= self.0 >> 7;
            self.0 ^= self.0 << 17;
            (self.0 >> 40) as f32 / (1u64 << 24) as f32
        }
        fn range(&mut self, a: f32, b: f32) -> f32 {
            a + (b - a) * self.unit()
        }
        fn chance(&mut self, p: f32) -> bool {
            self.unit() < p
        }
        fn pick<T: Copy>(&mut self, xs: &[T]) -> T {
            xs[((self.unit() * xs.len() as f32) as usize).min(xs.len() - 1)]
        }
        fn color(&mut self) -> Vec4 {
            // Beyond [0, 1] now and then, to exercise the clamps.
            let mut c = || self.range(-0.3, 1.3);
            Vec4::new(c(), c(), c(), c())
        }
    }

    /// A random triangle for a `w` x `h` target: sub-pixel, small, or reaching
    /// beyond the target; depths beyond [0, 1], ill-conditioned and invalid
    /// `1/w`, and now and then a NaN depth or colour.
    fn random_triangle(rng: &mut Rng, w: f32, h: f32) -> [WinVertex; 3] {
        let size = rng.pick(&[0.7, 2.5, 12.0, 60.0, 400.0]);
        let (cx, cy) = (rng.range(-5.0, w + 5.0), rng.range(-5.0, h + 5.0));
        let q_spread = rng.pick(&[1.0, 3.0, 15.0, 40.0, 1e4]);
        std::array::from_fn(|_| {
            let mut v = WinVertex {
                x: cx + rng.range(-size, size),
                y: cy + rng.range(-size, size),
                z: rng.range(-0.2, 1.2),
                inv_w: rng.range(1.0, q_spread),
                color: rng.color(),
                spec: rng.color(),
                fog: 0.0,
                tex: Vec4::ZERO,
            };
            if rng.chance(0.3) {
                // On pixel centres: coverage ties.
                v.x = v.x.round() + 0.5;
                v.y = v.y.round() + 0.5;
            }
            if rng.chance(0.01) {
                v.z = f32::NAN;
            }
            if rng.chance(0.02) {
                let k = rng.pick(&[0usize, 1, 2, 3]);
                if rng.chance(0.5) {
                    v.color[k] = f32::NAN;
                } else {
                    v.spec[k] = f32::NAN;
                }
            }
            if rng.chance(0.01) {
                v.inv_w = -v.inv_w;
            }
            v
        })
    }

    fn random_ops(rng: &mut Rng, depth_bits: u32) -> FragmentOps {
        use crate::core::types::CompareFunc as F;
        let funcs = F::ALL;
        let mut ops = FragmentOps::simple(None);
        if depth_bits > 0 && rng.chance(0.85) {
            ops.depth_func = Some(if rng.chance(0.5) {
                F::Less
            } else {
                rng.pick(&funcs)
            });
        }
        ops.depth_write = rng.chance(0.8);
        if rng.chance(0.25) {
            ops.color_mask = std::array::from_fn(|_| rng.chance(0.6));
        }
        ops.color_sum = rng.chance(0.5);
        if rng.chance(0.2) {
            ops.offset = Some((rng.range(-2.0, 2.0), rng.range(-4.0, 4.0)));
        }
        ops
    }

    /// A `w` x `h` framebuffer with `bits` of depth, random colours and depths.
    fn random_start(rng: &mut Rng, w: i32, h: i32, bits: u32) -> Framebuffer {
        let mut start = Framebuffer::new(w, h, bits);
        for p in start.color.iter_mut() {
            *p = [0, 1, 2, 3].map(|_| (rng.unit() * 256.0) as u8);
        }
        let dmax = start.depth_max() as f32;
        for d in start.depth.iter_mut() {
            *d = (rng.unit() * dmax) as u32;
        }
        start
    }

    /// Flat shading with random colours (30 %), else smooth.
    fn random_shading(rng: &mut Rng) -> Shading {
        if rng.chance(0.3) {
            Shading::Flat {
                color: rng.color(),
                spec: rng.color(),
            }
        } else {
            Shading::Smooth
        }
    }

    /// A random clip rectangle of up to `size` pixels a side starting at most
    /// `margin` pixels before the target `all` (30 %), else `all`.
    fn random_clip(rng: &mut Rng, all: Rect, margin: f32, size: f32) -> Rect {
        if rng.chance(0.3) {
            let (x0, y0) = (
                rng.range(-margin, all.x1 as f32),
                rng.range(-margin, all.y1 as f32),
            );
            Rect {
                x0: x0 as i32,
                y0: y0 as i32,
                x1: (x0 + rng.range(0.0, size)) as i32,
                y1: (y0 + rng.range(0.0, size)) as i32,
            }
        } else {
            all
        }
    }

    /// Every triangle of `tris` (with its shading and clip rectangle) in order
    /// into `fb` through `path`.
    fn draw_into<T: PixelTarget>(
        fb: &mut T,
        tris: &[([WinVertex; 3], Shading, Rect)],
        ops: &FragmentOps,
        path: Path,
    ) {
        for (t, shading, clip) in tris {
            let v = [&t[0], &t[1], &t[2]];
            draw(fb, ops, *clip, v, *shading, None, None, path);
        }
    }

    #[test]
    fn span_path_matches_the_general_path_on_random_triangles_and_states() {
        let mut rng = Rng(0x2545_f491_4f6c_dd1d);
        for case in 0..400 {
            let (w, h) = (rng.range(1.0, 90.0) as i32, rng.range(1.0, 70.0) as i32);
            let bits = rng.pick(&[0u32, 16, 24, 32]);
            let ops = random_ops(&mut rng, bits);
            let start = random_start(&mut rng, w, h, bits);
            let tris: Vec<_> = (0..24)
                .map(|_| {
                    let shading = random_shading(&mut rng);
                    let clip = random_clip(&mut rng, start.bounds(), 4.0, 40.0);
                    (random_triangle(&mut rng, w as f32, h as f32), shading, clip)
                })
                .collect();
            let mut general = start.clone();
            draw_into(&mut general, &tris, &ops, Path::General);
            let check = |fb: &Framebuffer, what: &str| {
                assert!(
                    fb.color == general.color,
                    "case {case} {what} {ops:?}: colours"
                );
                assert!(
                    fb.depth == general.depth,
                    "case {case} {what} {ops:?}: depths"
                );
            };
            for path in [Path::Fastest, Path::Portable, Path::Spans] {
                let mut fb = start.clone();
                draw_into(&mut fb, &tris, &ops, path);
                check(&fb, &format!("{path:?}"));
            }
            // Deferred (`super::deferred`); the ill-conditioned triangles take
            // the general path in between.
            for path in [Path::Fastest, Path::Portable] {
                let mut fb = start.clone();
                super::super::deferred::with(&mut fb, |d| draw_into(d, &tris, &ops, path));
                check(&fb, &format!("deferred {path:?}"));
            }
            // And into bands of the framebuffer (the worker pool's targets),
            // each triangle clipped to the band, directly and deferred.
            for deferred in [false, true] {
                let mut banded = start.clone();
                for mut band in banded.bands(8) {
                    let (y0, y1) = band.rows();
                    let rows = Rect {
                        x0: 0,
                        y0,
                        x1: w,
                        y1,
                    };
                    let clipped: Vec<_> = tris
                        .iter()
                        .map(|&(t, shading, clip)| (t, shading, clip.intersect(&rows)))
                        .collect();
                    if deferred {
                        super::super::deferred::with(&mut band, |d| {
                            draw_into(d, &clipped, &ops, Path::Fastest)
                        });
                    } else {
                        draw_into(&mut band, &clipped, &ops, Path::Fastest);
                    }
                }
                check(&banded, &format!("banded, deferred {deferred}"));
            }
        }
    }

    /// A triangle of at most a few pixels (the [`small`] path's), often with
    /// vertices on pixel centres or pixel edges (coverage ties), sharing
    /// coordinates (axis-aligned edges, zero area), now and then with a vertex
    /// not finite or beyond [`MAX_COORD`], far from the target (huge
    /// coordinates), or with ill-conditioned `1/w`. Either winding.
    fn random_small_triangle(rng: &mut Rng, w: f32, h: f32) -> [WinVertex; 3] {
        let size = rng.pick(&[0.3, 0.8, 1.5, 2.5, 3.5, 5.0]);
        let (mut cx, mut cy) = (rng.range(-3.0, w + 3.0), rng.range(-3.0, h + 3.0));
        if rng.chance(0.03) {
            // Far away: snapped coordinates near 2^28.
            cx = rng.pick(&[-1.0, 1.0]) * (MAX_COORD - 8.0);
            cy = rng.pick(&[-1.0, 1.0]) * (MAX_COORD - 8.0);
        }
        let q_spread = rng.pick(&[1.0, 2.0, 15.0, 1e4]);
        let mut t: [WinVertex; 3] = std::array::from_fn(|_| WinVertex {
            x: cx + rng.range(-size, size),
            y: cy + rng.range(-size, size),
            z: rng.range(-0.2, 1.2),
            inv_w: rng.range(1.0, q_spread),
            color: rng.color(),
            spec: rng.color(),
            fog: 0.0,
            tex: Vec4::ZERO,
        });
        for k in 0..3 {
            match (rng.unit() * 8.0) as u32 {
                // On a pixel centre, on a pixel edge, on a subpixel grid point.
                0 => {
                    t[k].x = t[k].x.round() + 0.5;
                    t[k].y = t[k].y.round() + 0.5;
                }
                1 => t[k].x = t[k].x.round(),
                2 => t[k].y = (t[k].y * 256.0).round() / 256.0,
                // Sharing a coordinate with the previous vertex.
                3 if k > 0 => t[k].x = t[k - 1].x,
                4 if k > 0 => t[k].y = t[k - 1].y,
                _ => {}
            }
        }
        if rng.chance(0.03) {
            t[2] = t[rng.pick(&[0usize, 1])]; // zero area
        }
        if rng.chance(0.03) {
            let bad = rng.pick(&[f32::NAN, f32::INFINITY, -f32::INFINITY, MAX_COORD * 1.5]);
            let k = rng.pick(&[0usize, 1, 2]);
            if rng.chance(0.5) {
                t[k].x = bad;
            } else {
                t[k].y = bad;
            }
        }
        if rng.chance(0.02) {
            t[rng.pick(&[0usize, 1, 2])].z = f32::NAN;
        }
        if rng.chance(0.02) {
            t[0].inv_w = -t[0].inv_w;
        }
        if rng.chance(0.5) {
            t.swap(1, 2); // the other winding
        }
        t
    }

    #[test]
    fn small_and_medium_paths_match_the_span_and_general_paths_on_random_small_triangles() {
        let mut rng = Rng(0x6a09_e667_f3bc_c908);
        let (mut small, mut medium, mut drawn) = (0u32, 0u32, 0u32);
        for case in 0..1500 {
            let (w, h) = (rng.range(1.0, 40.0) as i32, rng.range(1.0, 30.0) as i32);
            let bits = rng.pick(&[0u32, 16, 24, 32]);
            let ops = random_ops(&mut rng, bits);
            let start = random_start(&mut rng, w, h, bits);
            let tris: Vec<_> = (0..40)
                .map(|_| {
                    let shading = random_shading(&mut rng);
                    let clip = random_clip(&mut rng, start.bounds(), 2.0, 6.0);
                    let t = random_small_triangle(&mut rng, w as f32, h as f32);
                    if let Some((xs, ys)) = snap_vertices_portable(&[&t[0], &t[1], &t[2]]) {
                        let b = snapped_bounds(&xs, &ys);
                        small += small::fits(&b) as u32;
                        medium += (!small::fits(&b) && small::fits_medium(&b)) as u32;
                    }
                    (t, shading, clip)
                })
                .collect();
            let draw_all = |fb: &mut Framebuffer, path: Path| draw_into(fb, &tris, &ops, path);
            let mut general = start.clone();
            draw_all(&mut general, Path::General);
            let mut spans = start.clone();
            draw_all(&mut spans, Path::Spans);
            drawn += general
                .color
                .iter()
                .zip(start.color.iter())
                .filter(|(a, b)| a != b)
                .count() as u32;
            for path in [Path::Fastest, Path::Portable] {
                let mut fb = start.clone();
                draw_all(&mut fb, path);
                for (name, want) in [("general", &general), ("spans", &spans)] {
                    assert!(
                        fb.color == want.color,
                        "case {case} {path:?} vs {name} {ops:?}: colours"
                    );
                    assert!(
                        fb.depth == want.depth,
                        "case {case} {path:?} vs {name} {ops:?}: depths"
                    );
                }
            }
        }
        assert!(
            small > 30_000 && medium > 5_000 && drawn > 15_000,
            "{small} small, {medium} medium, {drawn} pixels"
        );
    }

    #[test]
    fn sse2_snapping_matches_snap() {
        let mut rng = Rng(0xbb67_ae85_84ca_a73b);
        let mut special = vec![
            0.0,
            -0.0,
            0.5 / 256.0,
            -0.5 / 256.0,
            1.5 / 256.0,
            -1.5 / 256.0,
            2.5 / 256.0,
            1e-40,
            -1e-40,
            MAX_COORD,
            -MAX_COORD,
            MAX_COORD - 0.5 / 256.0,
            f32::from_bits(MAX_COORD.to_bits() + 1),
            f32::NAN,
            f32::INFINITY,
            -f32::INFINITY,
            3e9,
        ];
        for _ in 0..20_000 {
            let scale = rng.pick(&[1.0, 64.0, 4096.0, MAX_COORD]);
            let mut x = rng.range(-scale, scale);
            if rng.chance(0.3) {
                // Ties: an odd number of half subpixels.
                x = ((x * 256.0).floor() + 0.5) / 256.0;
            }
            special.push(x);
        }
        let mut placed = 0;
        for i in 0..special.len() {
            let c = [0, 1, 2, 3, 4, 5].map(|k| special[(i * 7 + k * 13) % special.len()]);
            let t: [WinVertex; 3] = std::array::from_fn(|k| WinVertex {
                x: c[2 * k],
                y: c[2 * k + 1],
                ..wv(0.0, 0.0)
            });
            let v = [&t[0], &t[1], &t[2]];
            let want = snap_vertices_portable(&v);
            placed += want.is_some() as u32;
            assert_eq!(snap_vertices(&v), want, "{c:?}");
        }
        assert!(placed > 10_000, "{placed}");
    }

    #[test]
    fn pixel_bounds_hold_every_drawn_pixel_and_none_means_nothing_drawn() {
        let mut rng = Rng(0x51_7cc1_b727_220a);
        let (mut none, mut drawn) = (0, 0);
        for case in 0..3000 {
            let size = rng.pick(&[0.4, 1.0, 2.0, 5.0, 30.0]);
            let (cx, cy) = (rng.range(-2.0, 34.0), rng.range(-2.0, 34.0));
            let mut t = [wv(0.0, 0.0); 3];
            for v in &mut t {
                v.x = cx + rng.range(-size, size);
                v.y = cy + rng.range(-size, size);
                if rng.chance(0.3) {
                    v.x = v.x.round() + 0.5;
                    v.y = v.y.round() + 0.5;
                }
            }
            let v = [&t[0], &t[1], &t[2]];
            let mut fb = Framebuffer::new(32, 32, 0);
            let r = fb.bounds();
            draw_triangle(&mut fb, &OPS, r, v, Shading::Smooth);
            let bounds = pixel_bounds(v);
            none += bounds.is_none() as u32;
            for y in 0..32 {
                for x in 0..32 {
                    if fb.pixel(x, y)[3] != 0 {
                        drawn += 1;
                        let b = bounds.unwrap_or_else(|| panic!("case {case}: drawn, no bounds"));
                        assert!(
                            x >= b.x0 && x < b.x1 && y >= b.y0 && y < b.y1,
                            "case {case}: ({x}, {y}) outside {b:?}"
                        );
                    }
                }
            }
        }
        assert!(none > 300 && drawn > 3000, "{none} {drawn}");
    }
}
