//! The covered run of pixels of each row of a triangle (OpenGL 1.5, section
//! 3.5.1), and the fragment path along such runs for the common fragment state.
//!
//! [`Spans`] yields, row after row, the pixels whose centres pass all three
//! edge functions of [`super::triangle`]: in a box at most [`NARROW`] pixels wide
//! by testing every centre, in wider boxes from the crossing of each edge with the
//! row, kept as an exact quotient and remainder that advance by a constant per
//! row (no division per row). Either way it is the set the edge functions define:
//! each edge's condition is monotone along a row, so their intersection is one
//! run.
//!
//! [`Plain`] is the fragment state that needs none of texturing, fog, alpha test,
//! stipple, blending or per-fragment lighting: depth test (any function, any
//! depth size), colour mask, colour sum, smooth or flat colour. Its span loop
//! works on [`LANES`] pixels at a time, each lane running exactly the scalar
//! operations of the general per-pixel path (same functions, same order, no fused
//! multiply-add), so results are bit-identical; when the CPU has AVX2 the loop of
//! [`avx2`] runs instead, the same operations written as intrinsics, and with
//! AVX-512F the wide boxes of a flat colour with a depth test (the depth pass of
//! deferred shading) take the sixteen-pixel loop of [`avx512`].

// Indexed loops over the lanes are the shape the vectorizer is known to handle.
#![allow(clippy::needless_range_loop)]

use super::fragment::{to_rgba8, to_unorm8, FragmentOps};
use super::framebuffer::{depth_fixed16, depth_fixed_scaled, depth_max, PixelTarget};
use super::triangle::{Edge, Plane};
use super::{Rect, Shading};
use crate::core::types::CompareFunc;
use glam::Vec4;

/// Widest box whose rows are found by testing every pixel centre.
pub const NARROW: i32 = 8;

/// One edge's crossing with the current row in a wide box: `floor(e / s)` as
/// `quot` and `rem` (`0 <= rem < s`), `e` the edge function at the row's first
/// pixel and `s` its step per pixel (made positive).
#[derive(Clone, Copy, Debug)]
struct Crossing {
    quot: i64,
    rem: i64,
    s: i64,
    /// The per-row change of `e` divided by `s`, as quotient and remainder.
    row_quot: i64,
    row_rem: i64,
}

impl Crossing {
    #[inline(always)]
    fn new(e: i64, s: i64, row: i64) -> Self {
        Crossing {
            quot: e.div_euclid(s),
            rem: e.rem_euclid(s),
            s,
            row_quot: row.div_euclid(s),
            row_rem: row.rem_euclid(s),
        }
    }

    #[inline(always)]
    fn step(&mut self) {
        self.quot += self.row_quot;
        self.rem += self.row_rem;
        if self.rem >= self.s {
            self.rem -= self.s;
            self.quot += 1;
        }
    }
}

/// How [`Spans`] finds the runs.
#[derive(Clone, Copy, Debug)]
enum Rows {
    /// A box of at most 64 pixels, at most [`NARROW`] wide: the covered pixels
    /// of the remaining rows, row-major from the bit 0 (the current row's first pixel).
    Mask(u64),
    /// A narrow box: every pixel centre of the row is tested.
    Narrow,
    /// A wide box: from each edge's crossing with the row (edges with a nonzero
    /// step per pixel; the others are tested at the row's first pixel).
    Wide([Crossing; 3]),
}

/// The covered runs of the rows of box `r`, bottom row first.
#[derive(Clone, Copy, Debug)]
pub struct Spans {
    x0: i32,
    x1: i32,
    /// Edge functions at the centre of the current row's first pixel.
    e: [i64; 3],
    /// Their change per pixel and per row.
    dx: [i64; 3],
    dy: [i64; 3],
    rows: Rows,
}

impl Spans {
    /// Subpixel units per pixel.
    const ONE: i64 = 1 << super::triangle::SUBPIXEL_BITS;

    #[inline(always)]
    pub fn new(edges: &[Edge; 3], r: Rect) -> Self {
        let cx0 = r.x0 as i64 * Self::ONE + Self::ONE / 2;
        let cy0 = r.y0 as i64 * Self::ONE + Self::ONE / 2;
        let e = [
            edges[0].at(cx0, cy0),
            edges[1].at(cx0, cy0),
            edges[2].at(cx0, cy0),
        ];
        let dx = [
            edges[0].a * Self::ONE,
            edges[1].a * Self::ONE,
            edges[2].a * Self::ONE,
        ];
        let dy = [
            edges[0].b * Self::ONE,
            edges[1].b * Self::ONE,
            edges[2].b * Self::ONE,
        ];
        let (w, h) = (r.x1 - r.x0, r.y1 - r.y0);
        let rows = if w > NARROW {
            let mut c = [Crossing {
                quot: 0,
                rem: 0,
                s: 1,
                row_quot: 0,
                row_rem: 0,
            }; 3];
            for k in 0..3 {
                if dx[k] != 0 {
                    c[k] = Crossing::new(e[k], dx[k].abs(), dy[k]);
                }
            }
            Rows::Wide(c)
        } else if (w as i64) * (h as i64) <= 64 {
            Rows::Mask(Self::mask_bits(e, dx, dy, w, h))
        } else {
            Rows::Narrow
        };
        Spans {
            x0: r.x0,
            x1: r.x1,
            e,
            dx,
            dy,
            rows,
        }
    }

    /// The covered pixels of a box `w` (at most [`NARROW`]) by `h` pixels,
    /// `w * h <= 64`, row-major from bit 0: [`Self::row_bits`] of each row,
    /// `e` the edge functions at the box's first pixel centre.
    #[inline(always)]
    fn mask_bits(e: [i64; 3], dx: [i64; 3], dy: [i64; 3], w: i32, h: i32) -> u64 {
        #[cfg(target_arch = "x86_64")]
        if std::arch::is_x86_feature_detected!("avx2") {
            // SAFETY: the CPU supports AVX2 (checked on this line), the only
            // requirement of a `#[target_feature(enable = "avx2")]` function.
            return unsafe { avx2::mask_bits(e, dx, dy, w, h) };
        }
        Self::mask_bits_portable(e, dx, dy, w, h)
    }

    /// [`Self::mask_bits`] one row and one pixel at a time.
    #[inline(always)]
    fn mask_bits_portable(e: [i64; 3], dx: [i64; 3], dy: [i64; 3], w: i32, h: i32) -> u64 {
        let mut bits = 0u64;
        let mut row = e;
        let mut y = 0;
        while y < h {
            bits |= (Self::row_bits(row, dx, w) as u64) << (y * w);
            row = [row[0] + dy[0], row[1] + dy[1], row[2] + dy[2]];
            y += 1;
        }
        bits
    }

    /// Bit `t` set where pixel `t` of a row is covered, `e` the edge functions at
    /// its first pixel, `dx` their step per pixel, `w <= 32` pixels.
    #[inline(always)]
    fn row_bits(e: [i64; 3], dx: [i64; 3], w: i32) -> u32 {
        let (mut e0, mut e1, mut e2) = (e[0], e[1], e[2]);
        let mut bits = 0u32;
        let mut t = 0;
        while t < w {
            // All three are >= 0 exactly when their bitwise or is.
            let inside = (e0 | e1 | e2) >= 0;
            if !inside && bits != 0 {
                break; // the run has ended (the exit also keeps this loop scalar)
            }
            bits |= (inside as u32) << t;
            e0 += dx[0];
            e1 += dx[1];
            e2 += dx[2];
            t += 1;
        }
        bits
    }

    /// The covered pixels `[lo, hi)` of the current row (empty when `lo >= hi`),
    /// and moves on to the next row.
    #[inline]
    pub fn next_row(&mut self) -> (i32, i32) {
        let w = self.x1 - self.x0;
        let bits = match &mut self.rows {
            Rows::Mask(m) => {
                let row = (*m & ((1u64 << w) - 1)) as u32;
                *m >>= w;
                // The mask has what the edge functions would give: leave them.
                return Self::run(self.x0, row);
            }
            Rows::Narrow => Self::row_bits(self.e, self.dx, w),
            Rows::Wide(c) => {
                let run = Self::wide_run(self.x0, self.x1, self.e, self.dx, c);
                for c in c.iter_mut() {
                    c.step();
                }
                for k in 0..3 {
                    self.e[k] += self.dy[k];
                }
                return run;
            }
        };
        for k in 0..3 {
            self.e[k] += self.dy[k];
        }
        Self::run(self.x0, bits)
    }

    /// The covered pixels `[lo, hi)` of the current row of a wide box from
    /// `x0` to `x1`: from the edges' crossings `c` with it.
    #[inline(always)]
    fn wide_run(x0: i32, x1: i32, e: [i64; 3], dx: [i64; 3], c: &[Crossing; 3]) -> (i32, i32) {
        let (x0, x1) = (x0 as i64, x1 as i64);
        let (mut lo, mut hi) = (x0, x1);
        for k in 0..3 {
            let d = dx[k];
            if d > 0 {
                // smallest t with e + d t >= 0: -floor(e / d)
                lo = lo.max(x0 - c[k].quot);
            } else if d < 0 {
                // largest t with e + d t >= 0: floor(e / -d)
                hi = hi.min(x0 + c[k].quot + 1);
            } else if e[k] < 0 {
                hi = x0;
            }
        }
        (lo.min(x1) as i32, hi.max(x0) as i32)
    }

    /// The covered pixels of the current row of a narrow or wide box (what
    /// [`Spans::next_row`] returns), without moving on.
    #[inline(always)]
    fn row(&self) -> (i32, i32) {
        let w = self.x1 - self.x0;
        match &self.rows {
            Rows::Mask(m) => Self::run(self.x0, (*m & ((1u64 << w) - 1)) as u32),
            Rows::Narrow => Self::run(self.x0, Self::row_bits(self.e, self.dx, w)),
            Rows::Wide(c) => Self::wide_run(self.x0, self.x1, self.e, self.dx, c),
        }
    }

    /// Moves a narrow or wide box's edge functions (and crossings) on to the
    /// next row.
    #[inline(always)]
    fn advance(&mut self) {
        if let Rows::Wide(c) = &mut self.rows {
            for c in c.iter_mut() {
                c.step();
            }
        }
        for k in 0..3 {
            self.e[k] += self.dy[k];
        }
    }

    /// The run of set bits of `bits` (one run: the edge conditions are monotone
    /// along a row) as pixels from `x0`.
    #[inline(always)]
    fn run(x0: i32, bits: u32) -> (i32, i32) {
        if bits == 0 {
            (0, 0)
        } else {
            (
                x0 + bits.trailing_zeros() as i32,
                x0 + 32 - bits.leading_zeros() as i32,
            )
        }
    }

    /// Skips the leading rows without a covered pixel, of the `rows` rows left;
    /// returns how many it skipped (`rows` when none is covered). The next
    /// [`Spans::next_row`] is then the first covered row.
    #[inline]
    pub fn skip_empty(&mut self, rows: i32) -> i32 {
        let w = self.x1 - self.x0;
        if let Rows::Mask(m) = &mut self.rows {
            if *m == 0 {
                return rows;
            }
            let row = (1u64 << w) - 1;
            let mut skip = 0;
            while *m & row == 0 {
                *m >>= w;
                skip += 1;
            }
            return skip;
        }
        for skip in 0..rows {
            let (lo, hi) = self.row();
            if lo < hi {
                return skip;
            }
            self.advance();
        }
        rows
    }
}

/// Pixels per step of the span loop.
pub const LANES: usize = 8;

#[cfg(target_arch = "x86_64")]
mod avx2;
#[cfg(target_arch = "x86_64")]
mod avx512;

/// How a [`Plain`] triangle's colour comes about.
#[derive(Clone, Copy, Debug)]
pub enum PlainColor {
    /// The same RGBA8 value at every pixel.
    Flat(u32),
    /// Perspective-correct planes of `c/w` and (for the colour sum) `s/w`, and of `1/w`.
    Smooth {
        q: Plane<f32>,
        color: Plane<Vec4>,
        spec: Option<Plane<Vec4>>,
    },
}

/// A triangle's fragment work in the common state (see the module docs).
#[derive(Clone, Copy, Debug)]
pub struct Plain {
    /// Depth function, whether depth is written, and the depth buffer's size.
    pub depth: Option<(CompareFunc, bool, u32)>,
    pub z: Plane<f32>,
    /// Bytes of the RGBA8 value the colour mask lets through (as a little-endian `u32`).
    pub mask: u32,
    pub color: PlainColor,
}

impl Plain {
    /// The plain state for `ops`, or `None` when a fragment operation needs the
    /// general path. `planes` builds the smooth colour's planes (only asked when
    /// they are needed); `has_depth`: whether the target has a depth buffer.
    #[inline(always)]
    pub fn of(
        ops: &FragmentOps,
        shading: Shading,
        z: Plane<f32>,
        has_depth: bool,
        depth_bits: u32,
        planes: impl FnOnce() -> Option<(Plane<f32>, Plane<Vec4>, Option<Plane<Vec4>>)>,
    ) -> Option<Plain> {
        if !Self::allows(ops, has_depth) {
            return None;
        }
        let color = match shading {
            Shading::Flat { color, spec } => {
                let c = ops.color_sum_of(color, spec);
                PlainColor::Flat(u32::from_le_bytes(to_rgba8(c)))
            }
            Shading::Smooth => {
                let (q, color, spec) = planes()?;
                PlainColor::Smooth { q, color, spec }
            }
        };
        // A byte of 1 per channel let through, times 0xff (no byte carries).
        let mask = u32::from_le_bytes(ops.color_mask.map(u8::from)) * 0xff;
        Some(Plain {
            depth: ops.depth_func.map(|f| (f, ops.depth_write, depth_bits)),
            z,
            mask,
            color,
        })
    }

    /// Whether `ops` leaves a triangle to [`Plain`] (drawn into a target with
    /// a depth buffer or not), when its shading does too.
    #[inline(always)]
    pub fn allows(ops: &FragmentOps, has_depth: bool) -> bool {
        ops.early_depth()
            && ops.stipple.is_none()
            && ops.fog.is_none()
            && ops.blend.is_none()
            && (ops.depth_func.is_none() || has_depth)
    }

    /// The colour (through the colour mask, without the depth test) of pixels
    /// `lo..lo + colors.len()` of the row `pyd` rows from the top: what
    /// [`Plain::write_color`] writes there; `simd` as for [`Plain::fill`].
    pub fn color_run(&self, pyd: i32, lo: i32, colors: &mut [[u8; 4]], simd: bool) {
        #[cfg(target_arch = "x86_64")]
        if simd && std::arch::is_x86_feature_detected!("avx2") {
            // SAFETY: the CPU supports AVX2 (checked on this line), the only
            // requirement of a `#[target_feature(enable = "avx2")]` function.
            unsafe { avx2::color_run(self, pyd, lo, colors) };
            return;
        }
        #[cfg(not(target_arch = "x86_64"))]
        let _ = simd;
        for (i, c) in colors.iter_mut().enumerate() {
            self.write_color(pyd, lo + i as i32, c);
        }
    }

    /// Runs the fragments of the covered runs of rows `r.y0..r.y1` into `fb`;
    /// `simd`: whether the AVX2 loop may run (the bytes are the same without).
    pub fn fill<T: PixelTarget>(&self, fb: &mut T, spans: &mut Spans, r: Rect, simd: bool) {
        #[cfg(target_arch = "x86_64")]
        if simd && std::arch::is_x86_feature_detected!("avx2") {
            // SAFETY: the CPU supports AVX2 (checked on this line), the only
            // requirement of a `#[target_feature(enable = "avx2")]` function.
            unsafe { avx2::fill(self, fb, spans, r) };
            return;
        }
        #[cfg(not(target_arch = "x86_64"))]
        let _ = simd;
        if r.x1 - r.x0 < LANES as i32 {
            // No run is long enough for the lanes: skip their set-up.
            return self.fill_rows::<_, false>(fb, spans, r);
        }
        self.fill_rows::<_, true>(fb, spans, r)
    }

    /// `LANED`: whether runs are taken [`LANES`] pixels at a time.
    #[inline(always)]
    fn fill_rows<T: PixelTarget, const LANED: bool>(&self, fb: &mut T, spans: &mut Spans, r: Rect) {
        let height = fb.height();
        for py in r.y0..r.y1 {
            let (lo, hi) = spans.next_row();
            if lo >= hi {
                continue;
            }
            let pyd = height - 1 - py;
            let (colors, depths) = fb.span_mut(py, lo, hi);
            self.span::<LANED>(pyd, lo, colors, depths);
        }
    }

    /// The fragments of pixels `x0..x0 + colors.len()` of the row `pyd` rows from
    /// the top; `depths` is empty without a depth test.
    #[inline(always)]
    fn span<const LANED: bool>(
        &self,
        pyd: i32,
        x0: i32,
        colors: &mut [[u8; 4]],
        depths: &mut [u32],
    ) {
        let n = colors.len();
        let has_depth = !depths.is_empty();
        let mut i = 0;
        while LANED && i + LANES <= n {
            let c = (&mut colors[i..i + LANES]).try_into().unwrap();
            let d = has_depth.then(|| (&mut depths[i..i + LANES]).try_into().unwrap());
            self.lanes::<LANES>(pyd, x0 + i as i32, c, d);
            i += LANES;
        }
        while i < n {
            let d = has_depth.then(|| &mut depths[i]);
            self.pixel(pyd, x0 + i as i32, &mut colors[i], d);
            i += 1;
        }
    }

    /// One pixel, with the general path's arithmetic on `Vec4`s.
    #[inline(always)]
    fn pixel(&self, pyd: i32, x: i32, color: &mut [u8; 4], depth: Option<&mut u32>) {
        if let Some(d) = depth {
            if !self.depth_pass(pyd, x, d) {
                return;
            }
        }
        self.write_color(pyd, x, color);
    }

    /// The depth test of the pixel against `d`, and the depth write when it
    /// passes (section 4.1.5); true when it passes or there is no test.
    #[inline(always)]
    pub(crate) fn depth_pass(&self, pyd: i32, x: i32, d: &mut u32) -> bool {
        let Some((func, write, bits)) = self.depth else {
            return true;
        };
        let z = self.z.at(x, pyd);
        let zf = if bits == 16 {
            depth_fixed16(z)
        } else {
            depth_fixed_scaled(depth_max(bits) as f64, z)
        };
        if !func.test(zf, *d) {
            return false;
        }
        if write {
            *d = zf;
        }
        true
    }

    /// The pixel's colour (with the colour sum, section 3.9) written through the
    /// colour mask (section 4.2.2).
    #[inline(always)]
    pub(crate) fn write_color(&self, pyd: i32, x: i32, color: &mut [u8; 4]) {
        let rgba = match &self.color {
            PlainColor::Flat(c) => *c,
            PlainColor::Smooth { q, color, spec } => {
                let inv_q = 1.0 / q.at(x, pyd);
                let mut c = color.at(x, pyd) * inv_q;
                if let Some(sp) = spec {
                    let s = sp.at(x, pyd) * inv_q;
                    c = (c + Vec4::new(s.x, s.y, s.z, 0.0)).min(Vec4::ONE);
                }
                u32::from_le_bytes(to_rgba8(c))
            }
        };
        let old = u32::from_le_bytes(*color);
        *color = ((old & !self.mask) | (rgba & self.mask)).to_le_bytes();
    }

    /// `N` pixels from `x` on: each lane is the general path's arithmetic for its pixel.
    #[inline(always)]
    fn lanes<const N: usize>(
        &self,
        pyd: i32,
        x: i32,
        colors: &mut [[u8; 4]; N],
        depths: Option<&mut [u32; N]>,
    ) {
        let pxf: [f32; N] = std::array::from_fn(|l| (x + l as i32) as f32);
        let pyf = pyd as f32;
        // All bits set in the lanes that pass (masks rather than bools, so that
        // the lanes stay in vector registers).
        let mut pass = [u32::MAX; N];
        if let (Some((func, write, bits)), Some(d)) = (self.depth, depths) {
            let zp = &self.z;
            let zy = zp.dy * pyf;
            let z: [f32; N] = std::array::from_fn(|l| zp.a0 + zp.dx * pxf[l] + zy);
            let zf: [u32; N] = if bits == 16 {
                std::array::from_fn(|l| depth_fixed16(z[l]))
            } else {
                let max = depth_max(bits) as f64;
                std::array::from_fn(|l| depth_fixed_scaled(max, z[l]))
            };
            pass = test_lanes(func, &zf, d);
            if pass.iter().fold(0, |a, &m| a | m) == 0 {
                return;
            }
            if write {
                for l in 0..N {
                    d[l] = (zf[l] & pass[l]) | (d[l] & !pass[l]);
                }
            }
        }
        let rgba: [u32; N] = match &self.color {
            PlainColor::Flat(c) => [*c; N],
            PlainColor::Smooth { q, color, spec } => {
                let qy = q.dy * pyf;
                let inv_q: [f32; N] = std::array::from_fn(|l| 1.0 / (q.a0 + q.dx * pxf[l] + qy));
                let ch = |p: &Plane<Vec4>, k: usize| -> [f32; N] {
                    let (a0, dx, dy) = (p.a0[k], p.dx[k], p.dy[k] * pyf);
                    std::array::from_fn(|l| (a0 + dx * pxf[l] + dy) * inv_q[l])
                };
                let mut c = [ch(color, 0), ch(color, 1), ch(color, 2), ch(color, 3)];
                if let Some(sp) = spec {
                    // Colour sum (section 3.9): (c + (s.rgb, 0)) min 1, as `Vec4::min` does it.
                    for k in 0..3 {
                        let s = ch(sp, k);
                        for l in 0..N {
                            c[k][l] = min_ps(c[k][l] + s[l], 1.0);
                        }
                    }
                    for l in 0..N {
                        c[3][l] = min_ps(c[3][l] + 0.0, 1.0);
                    }
                }
                std::array::from_fn(|l| {
                    u32::from_le_bytes([
                        to_unorm8(c[0][l]),
                        to_unorm8(c[1][l]),
                        to_unorm8(c[2][l]),
                        to_unorm8(c[3][l]),
                    ])
                })
            }
        };
        for l in 0..N {
            let m = pass[l] & self.mask;
            let old = u32::from_le_bytes(colors[l]);
            colors[l] = ((old & !m) | (rgba[l] & m)).to_le_bytes();
        }
    }
}

/// `a min b` as SSE's `minps` (and so `glam::Vec4::min`) computes it: `b` unless `a < b`.
#[inline(always)]
fn min_ps(a: f32, b: f32) -> f32 {
    if a < b {
        a
    } else {
        b
    }
}

/// The depth test of every lane (`CompareFunc::test`, the function chosen once):
/// all bits set where it passes.
#[inline(always)]
fn test_lanes<const N: usize>(func: CompareFunc, zf: &[u32; N], d: &[u32; N]) -> [u32; N] {
    #[inline(always)]
    fn each<const N: usize>(zf: &[u32; N], d: &[u32; N], t: impl Fn(u32, u32) -> bool) -> [u32; N] {
        std::array::from_fn(|l| (t(zf[l], d[l]) as u32).wrapping_neg())
    }
    match func {
        CompareFunc::Never => [0; N],
        CompareFunc::Less => each(zf, d, |a, b| a < b),
        CompareFunc::Equal => each(zf, d, |a, b| a == b),
        CompareFunc::LessEqual => each(zf, d, |a, b| a <= b),
        CompareFunc::Greater => each(zf, d, |a, b| a > b),
        CompareFunc::NotEqual => each(zf, d, |a, b| a != b),
        CompareFunc::GreaterEqual => each(zf, d, |a, b| a >= b),
        CompareFunc::Always => [u32::MAX; N],
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::raster::fragment::Fragment;

    /// How many of `changed` are true (pixels written) and false (kept): the
    /// tests check that their cases do both.
    fn tally(changed: impl Iterator<Item = bool>) -> (u64, u64) {
        changed.fold((0, 0), |(w, k), c| if c { (w + 1, k) } else { (w, k + 1) })
    }
    use crate::raster::framebuffer::Framebuffer;
    use crate::raster::test_rng::Rng;
    use crate::raster::triangle::{snapped_bounds, Edge};

    /// The row solve the rasterizer had before [`Spans`]: one floor division per
    /// edge and row, the run as `lo..=hi` (written out independently of `Spans`).
    fn division_solve(edges: &[Edge; 3], r: Rect, py: i32) -> Option<(i32, i32)> {
        let one = 256i64;
        let cy = py as i64 * one + one / 2;
        let cx0 = r.x0 as i64 * one + one / 2;
        let (mut lo, mut hi) = (r.x0 as i64, r.x1 as i64 - 1);
        for ed in edges {
            let (a, e0) = (ed.a * one, ed.at(cx0, cy));
            if a > 0 {
                lo = lo.max(r.x0 as i64 - e0.div_euclid(a));
            } else if a < 0 {
                hi = hi.min(r.x0 as i64 + e0.div_euclid(-a));
            } else if e0 < 0 {
                hi = lo - 1;
            }
        }
        (lo <= hi).then_some((lo as i32, hi as i32 + 1))
    }

    /// Every pixel centre of the row tested against the three edges.
    fn brute_force(edges: &[Edge; 3], r: Rect, py: i32) -> Option<(i32, i32)> {
        let cy = py as i64 * 256 + 128;
        let inside: Vec<i32> = (r.x0..r.x1)
            .filter(|&px| edges.iter().all(|e| e.at(px as i64 * 256 + 128, cy) >= 0))
            .collect();
        let run = inside.first().map(|&lo| (lo, inside.last().unwrap() + 1));
        if let Some((lo, hi)) = run {
            assert_eq!(
                (hi - lo) as usize,
                inside.len(),
                "covered pixels not one run"
            );
        }
        run
    }

    fn run_of((lo, hi): (i32, i32)) -> Option<(i32, i32)> {
        (lo < hi).then_some((lo, hi))
    }

    /// A random triangle in snapped coordinates (counter-clockwise, nonzero area)
    /// and a clipped box with at most 300 rows, or `None`.
    fn random_case(rng: &mut Rng, case: usize) -> Option<([Edge; 3], Rect)> {
        // From sub-pixel triangles to ones reaching far beyond any viewport (the
        // clipper's guard band ends well inside 2^20 pixels).
        let scale = [3i64, 40, 300, 2_000, 40_000, 1 << 22, 1 << 28][case % 7];
        let (cx, cy) = (
            rng.int(-100 * 256, 700 * 256),
            rng.int(-100 * 256, 700 * 256),
        );
        let mut xs = [0i64; 3];
        let mut ys = [0i64; 3];
        for k in 0..3 {
            xs[k] = cx + rng.int(-scale, scale);
            ys[k] = cy + rng.int(-scale, scale);
            match rng.int(0, 9) {
                // On pixel centres (ties), on pixel corners, or sharing a coordinate
                // (axis-aligned edges).
                0 => {
                    xs[k] = (xs[k] >> 8 << 8) + 128;
                    ys[k] = (ys[k] >> 8 << 8) + 128;
                }
                1 => xs[k] = xs[k] >> 8 << 8,
                2 if k > 0 => xs[k] = xs[k - 1],
                3 if k > 0 => ys[k] = ys[k - 1],
                _ => {}
            }
        }
        if rng.int(0, 7) == 0 {
            // Nearly degenerate: the third vertex close to the line through the others.
            let t = rng.int(-4, 4);
            xs[2] = xs[0] + (xs[1] - xs[0]) * t + rng.int(-1, 1);
            ys[2] = ys[0] + (ys[1] - ys[0]) * t + rng.int(-1, 1);
        }
        let lim = 1i64 << 28;
        if xs.iter().chain(&ys).any(|c| c.abs() > lim) {
            return None;
        }
        let area = (xs[1] - xs[0]) * (ys[2] - ys[0]) - (xs[2] - xs[0]) * (ys[1] - ys[0]);
        if area == 0 {
            return None;
        }
        if area < 0 {
            xs.swap(1, 2);
            ys.swap(1, 2);
        }
        let edges = [
            Edge::new(xs[0], ys[0], xs[1], ys[1]),
            Edge::new(xs[1], ys[1], xs[2], ys[2]),
            Edge::new(xs[2], ys[2], xs[0], ys[0]),
        ];
        let (x0, y0) = (rng.int(-200, 600) as i32, rng.int(-200, 600) as i32);
        let clip = Rect {
            x0,
            y0,
            x1: x0 + rng.int(1, 2000) as i32,
            y1: y0 + rng.int(1, 300) as i32,
        };
        let r = snapped_bounds(&xs, &ys).intersect(&clip);
        (!r.is_empty()).then_some((edges, r))
    }

    #[test]
    fn spans_match_the_division_solve_on_random_triangles() {
        let mut rng = Rng(0x9e37_79b9_7f4a_7c15);
        let (mut rows, mut covered, mut narrow) = (0, 0, 0);
        for case in 0..40_000 {
            let Some((edges, r)) = random_case(&mut rng, case) else {
                continue;
            };
            let mut spans = Spans::new(&edges, r);
            let small = r.x1 - r.x0 <= 64;
            for py in r.y0..r.y1 {
                let want = division_solve(&edges, r, py);
                let got = run_of(spans.next_row());
                assert_eq!(got, want, "case {case} row {py} box {r:?} edges {edges:?}");
                if small {
                    assert_eq!(brute_force(&edges, r, py), want, "case {case} row {py}");
                }
                rows += 1;
                covered += want.is_some() as u32;
                narrow += (r.x1 - r.x0 <= NARROW) as u32;
            }
            // Skipping the empty leading rows lands on the first covered one.
            let mut s = Spans::new(&edges, r);
            let h = r.y1 - r.y0;
            let skip = s.skip_empty(h);
            let first = (r.y0..r.y1).position(|py| division_solve(&edges, r, py).is_some());
            assert_eq!(skip, first.map_or(h, |p| p as i32), "case {case}");
            if skip < h {
                let want = division_solve(&edges, r, r.y0 + skip);
                assert_eq!(run_of(s.next_row()), want, "case {case}");
            }
        }
        // The cases reach every mode, with and without coverage.
        assert!(
            rows > 100_000 && covered > 20_000 && narrow > 5_000,
            "{rows} {covered} {narrow}"
        );
        assert!(rows - covered > 10_000, "{rows} {covered}");
    }

    /// The AVX2 mask of a small box's covered centres is the portable one,
    /// for triangles of every scale (edge values up to about 2^58).
    #[cfg(target_arch = "x86_64")]
    #[test]
    fn avx2_box_masks_are_the_portable_ones() {
        if !std::arch::is_x86_feature_detected!("avx2") {
            return;
        }
        let mut rng = Rng(0x2545_f491_4f6c_dd1d);
        let (mut boxes, mut nonzero) = (0, 0);
        for case in 0..200_000 {
            let Some((edges, r)) = random_case(&mut rng, case) else {
                continue;
            };
            let (w, h) = (r.x1 - r.x0, r.y1 - r.y0);
            for (w, h) in [(w, h), (w.min(NARROW), (64 / w.min(NARROW)).min(h))] {
                if w > NARROW || (w as i64) * (h as i64) > 64 || w <= 0 || h <= 0 {
                    continue;
                }
                let s = Spans::new(
                    &edges,
                    Rect {
                        x1: r.x0 + w,
                        y1: r.y0 + h,
                        ..r
                    },
                );
                let want = Spans::mask_bits_portable(s.e, s.dx, s.dy, w, h);
                // SAFETY: AVX2 support was checked above.
                let got = unsafe { avx2::mask_bits(s.e, s.dx, s.dy, w, h) };
                assert_eq!(got, want, "case {case}: {w} x {h}, {edges:?}");
                boxes += 1;
                nonzero += (want != 0) as u32;
            }
        }
        assert!(boxes > 20_000 && nonzero > 5_000, "{boxes} {nonzero}");
    }

    /// The AVX-512 loop of flat colours with a depth test gives the AVX2
    /// loop's bytes, colours and depths, over the covered runs of random
    /// triangles (every scale, boxes wider than eight pixels) in every depth
    /// size and function, with depth writes on and off, colour masks, NaN
    /// depths and depth ties; where AVX-512 is missing there is nothing to test.
    #[cfg(target_arch = "x86_64")]
    #[test]
    fn avx512_flat_runs_are_the_avx2_ones() {
        use crate::core::types::CompareFunc as F;
        if !(std::arch::is_x86_feature_detected!("avx2") && avx512::available()) {
            eprintln!("no AVX-512F on this CPU: nothing to compare");
            return;
        }
        let funcs = F::ALL;
        let (width, height) = (160, 40);
        let bounds = Rect {
            x0: 0,
            y0: 0,
            x1: width,
            y1: height,
        };
        let mut rng = Rng(0x510e_527f_ade6_82d1);
        let (mut cases, mut written, mut kept) = (0u32, 0u64, 0u64);
        for case in 0..40_000 {
            let Some((edges, r)) = random_case(&mut rng, case) else {
                continue;
            };
            // The box moved into the target (the edges keep their pixels).
            let r = r.intersect(&Rect {
                x0: r.x0,
                y0: r.y0,
                x1: r.x0 + width,
                y1: r.y0 + height,
            });
            let (dx, dy) = (r.x0, r.y0);
            let r = Rect {
                x0: 0,
                y0: 0,
                x1: r.x1 - dx,
                y1: r.y1 - dy,
            }
            .intersect(&bounds);
            if r.x1 - r.x0 <= 8 {
                continue;
            }
            let shift = |e: &Edge| {
                let (x, y) = (dx as i64 * 256, dy as i64 * 256);
                Edge {
                    c: e.at(x, y),
                    ..*e
                }
            };
            let edges = edges.map(|e| shift(&e));
            let bits = [16u32, 24, 32][rng.int(0, 2) as usize];
            let mut ops = FragmentOps::simple(Some(if rng.chance(40) {
                F::Less
            } else {
                funcs[rng.int(0, 7) as usize]
            }));
            ops.depth_write = rng.chance(80);
            if rng.chance(25) {
                ops.color_mask = std::array::from_fn(|_| rng.chance(60));
            }
            let z = random_z(&mut rng);
            let color = Vec4::from_array(std::array::from_fn(|_| rng.range(-0.3, 1.3)));
            let shading = Shading::Flat { color, spec: color };
            let plain = Plain::of(&ops, shading, z, true, bits, || None).expect("a plain state");
            let mut start = Framebuffer::new(width, height, bits);
            for p in start.color.iter_mut() {
                *p = std::array::from_fn(|_| rng.int(0, 255) as u8);
            }
            let dmax = start.depth_max() as i64;
            for py in 0..height {
                for x in 0..width {
                    let i = (py * width + x) as usize;
                    start.depth[i] = if rng.chance(40) {
                        // The incoming value, or next to it: the ties.
                        let zf = start.depth_to_fixed(z.at(x, height - 1 - py));
                        zf.wrapping_add(rng.int(-1, 1) as u32) & dmax as u32
                    } else {
                        rng.int(0, dmax) as u32
                    };
                }
            }
            let mut want = start.clone();
            let mut got = start.clone();
            // SAFETY: AVX2 and AVX-512F support were checked above.
            unsafe {
                avx2::fill_with(&plain, &mut want, &mut Spans::new(&edges, r), r, false);
                avx2::fill_with(&plain, &mut got, &mut Spans::new(&edges, r), r, true);
            }
            assert!(
                got.color == want.color && got.depth == want.depth,
                "case {case}: {r:?} {bits} bits {ops:?} z {z:?} edges {edges:?}"
            );
            cases += 1;
            let (w, k) = tally(
                (0..want.color.len())
                    .map(|i| want.depth[i] != start.depth[i] || want.color[i] != start.color[i]),
            );
            (written, kept) = (written + w, kept + k);
        }
        assert!(
            cases > 5_000 && written > 500_000 && kept > 500_000,
            "{cases} {written} {kept}"
        );
    }

    /// A random depth plane: beyond [0, 1] now and then (clamped), NaN now and
    /// then, flat along x or not.
    fn random_z(rng: &mut Rng) -> Plane<f32> {
        Plane {
            a0: if rng.chance(3) {
                f32::NAN
            } else {
                rng.range(-0.3, 1.3)
            },
            dx: rng.range(-0.03, 0.03) * [1.0, 1e-6][rng.int(0, 1) as usize],
            dy: rng.range(-0.03, 0.03),
        }
    }

    /// A random plane of `1/w` for [`Plain`]: well conditioned, crossing zero
    /// (ill-conditioned, negative and infinite `1/q`), exactly 1, or NaN.
    fn random_q(rng: &mut Rng) -> Plane<f32> {
        let slope = |rng: &mut Rng, s: f32| rng.range(-s, s);
        match rng.int(0, 9) {
            0..=4 => Plane {
                a0: rng.range(0.2, 4.0),
                dx: slope(rng, 0.01),
                dy: slope(rng, 0.01),
            },
            5 | 6 => Plane {
                a0: rng.range(-0.3, 0.3),
                dx: slope(rng, 0.03),
                dy: slope(rng, 0.03),
            },
            7 | 8 => Plane {
                a0: 1.0,
                dx: 0.0,
                dy: 0.0,
            },
            _ => Plane {
                a0: f32::NAN,
                dx: 0.01,
                dy: 0.0,
            },
        }
    }

    /// A random colour plane (of `c/w` for `1/w` plane `q`): values beyond [0, 1]
    /// to exercise the clamps, with `q = 1` now and then exact rounding ties
    /// (`(k + 0.5) / 255`), and now and then a NaN channel.
    fn random_color(rng: &mut Rng, q: &Plane<f32>) -> Plane<Vec4> {
        let mut p = Plane {
            a0: Vec4::ZERO,
            dx: Vec4::ZERO,
            dy: Vec4::ZERO,
        };
        let constant = q.dx == 0.0 && q.dy == 0.0 && q.a0 == 1.0;
        for k in 0..4 {
            if constant && rng.chance(50) {
                p.a0[k] = (rng.int(0, 254) as f32 + 0.5) / 255.0;
                continue;
            }
            let q0 = if q.a0.is_finite() { q.a0 } else { 1.0 };
            p.a0[k] = q0 * rng.range(-0.3, 1.3);
            p.dx[k] = rng.range(-0.03, 0.03);
            p.dy[k] = rng.range(-0.03, 0.03);
            if rng.chance(3) {
                p.a0[k] = f32::NAN;
            }
        }
        p
    }

    /// [`Plain::fill`], with and without AVX2, against the general per-pixel
    /// path ([`FragmentOps::write`] of each fragment, its values from the planes as
    /// the general loop interpolates them) on runs of every length from 1 to 40,
    /// at odd and even columns, in random states: each depth function and size,
    /// depth writes on and off, colour masks, flat and smooth colour, the colour
    /// sum, NaN depths and colours, ill-conditioned and invalid `1/w`, depth ties.
    #[test]
    fn plain_runs_match_the_general_per_pixel_path() {
        use crate::core::types::CompareFunc as F;
        let funcs = F::ALL;
        // A triangle far larger than the target: every box is covered whole.
        let big = 1i64 << 24;
        let edges = [
            Edge::new(-big, -big, 3 * big, -big),
            Edge::new(3 * big, -big, -big, 3 * big),
            Edge::new(-big, 3 * big, -big, -big),
        ];
        let (width, height) = (64, 6);
        let mut rng = Rng(0x6a09_e667_f3bc_c908);
        let (mut written, mut kept, mut odd) = (0u64, 0u64, 0u32);
        for case in 0..24_000 {
            let len = 1 + case % 40;
            let x0 = rng.int(0, (width - len) as i64) as i32;
            odd += (x0 % 2) as u32;
            let y0 = rng.int(0, height as i64 - 1) as i32;
            let r = Rect {
                x0,
                y0,
                x1: x0 + len,
                y1: (y0 + rng.int(1, 2) as i32).min(height),
            };
            let bits = [0u32, 16, 24, 32][rng.int(0, 3) as usize];
            let mut ops = FragmentOps::simple(None);
            if bits > 0 && rng.chance(90) {
                ops.depth_func = Some(if rng.chance(40) {
                    F::Less
                } else {
                    funcs[rng.int(0, 7) as usize]
                });
            }
            ops.depth_write = rng.chance(80);
            if rng.chance(25) {
                ops.color_mask = std::array::from_fn(|_| rng.chance(60));
            }
            ops.color_sum = rng.chance(50);
            let shading = if rng.chance(25) {
                let mut c = || Vec4::from_array(std::array::from_fn(|_| rng.range(-0.3, 1.3)));
                Shading::Flat {
                    color: c(),
                    spec: c(),
                }
            } else {
                Shading::Smooth
            };
            let z = random_z(&mut rng);
            let q = random_q(&mut rng);
            let color = random_color(&mut rng, &q);
            let spec = random_color(&mut rng, &q);
            let spec = ops.color_sum.then_some(spec);

            let mut start = Framebuffer::new(width, height, bits);
            for p in start.color.iter_mut() {
                *p = std::array::from_fn(|_| rng.int(0, 255) as u8);
            }
            let dmax = start.depth_max() as i64;
            for d in start.depth.iter_mut() {
                *d = rng.int(0, dmax) as u32;
            }
            if bits > 0 {
                // Stored values equal to (or next to) the incoming ones: the ties.
                for py in r.y0..r.y1 {
                    for x in r.x0..r.x1 {
                        if rng.chance(40) {
                            let zf = start.depth_to_fixed(z.at(x, height - 1 - py));
                            let i = (py * width + x) as usize;
                            start.depth[i] = zf.wrapping_add(rng.int(-1, 1) as u32) & dmax as u32;
                        }
                    }
                }
            }

            let mut general = start.clone();
            for py in r.y0..r.y1 {
                let pyd = height - 1 - py;
                for x in r.x0..r.x1 {
                    let (c, s) = match shading {
                        Shading::Flat { color, spec } => (color, spec),
                        Shading::Smooth => {
                            let inv_q = 1.0 / q.at(x, pyd);
                            let s = spec.map_or(Vec4::ZERO, |sp| sp.at(x, pyd) * inv_q);
                            (color.at(x, pyd) * inv_q, s)
                        }
                    };
                    let f = Fragment {
                        x,
                        y: py,
                        z: z.at(x, pyd),
                        color: c,
                        spec: s,
                        fog: 0.0,
                    };
                    ops.write(&mut general, (py * width + x) as usize, &f);
                }
            }
            let plain = Plain::of(&ops, shading, z, bits > 0, bits, || Some((q, color, spec)))
                .expect("a plain state");
            for simd in [true, false] {
                let mut fb = start.clone();
                let mut spans = Spans::new(&edges, r);
                plain.fill(&mut fb, &mut spans, r, simd);
                for i in 0..fb.color.len() {
                    assert_eq!(
                        (fb.color[i], fb.depth.get(i)),
                        (general.color[i], general.depth.get(i)),
                        "case {case} simd {simd} pixel ({}, {}) of {r:?}, {bits} bits, \
                         {ops:?} {shading:?} z {z:?} q {q:?} color {color:?} spec {spec:?}",
                        i as i32 % width,
                        i as i32 / width,
                    );
                }
            }
            let (w, k) = tally(
                (r.y0..r.y1)
                    .flat_map(|py| (r.x0..r.x1).map(move |x| (py * width + x) as usize))
                    .map(|i| general.color[i] != start.color[i]),
            );
            (written, kept) = (written + w, kept + k);
        }
        // The cases both write and reject many fragments, at odd columns too.
        assert!(
            written > 200_000 && kept > 50_000 && odd > 8_000,
            "{written} {kept} {odd}"
        );
    }
}
