//! The context's framebuffer: an RGBA8 colour buffer and an optional depth
//! buffer of 16, 24 or 32 bits, stored bottom row first (GL window coordinates).
//!
//! The colour pixels are the framebuffer's own or, when its layout is theirs, the
//! client's OSMesa buffer itself ([`ColorBuffer`]); otherwise the context copies
//! them out (`OsContext::copy_out` in `ffi/osmesa.rs`) on `glFlush`/`glFinish`.

use super::color_buffer::ColorBuffer;
use super::span::Plain;
use super::triangle::Covered;
use super::Rect;
use rayon::prelude::*;
use rayon::ThreadPool;

/// A framebuffer region of at least this many pixels is cleared by the workers,
/// band by band ([`clear_in`]).
pub const PARALLEL_CLEAR_PIXELS: usize = 256 * 1024;

/// A `glClear` (section 4.2.3): the rectangle, the colour with its mask, the depth.
#[derive(Clone, Copy, Debug)]
pub struct Clear {
    pub rect: Rect,
    pub color: Option<([u8; 4], [bool; 4])>,
    pub depth: Option<f32>,
}

#[derive(Clone, Debug)]
pub struct Framebuffer {
    pub width: i32,
    pub height: i32,
    /// RGBA8 pixels, row `y` (bottom = 0) at `y * width`.
    pub color: ColorBuffer,
    /// Depth values in `0..=depth_max`; empty when there is no depth buffer.
    pub depth: Vec<u32>,
    pub depth_bits: u32,
}

/// Sets the channels `mask` lets through of every pixel of `pixels` to `value`.
pub fn fill_masked(pixels: &mut [[u8; 4]], value: [u8; 4], mask: [bool; 4]) {
    if mask == [true; 4] {
        pixels.fill(value);
    } else {
        for px in pixels {
            for c in 0..4 {
                if mask[c] {
                    px[c] = value[c];
                }
            }
        }
    }
}

/// Makes `v` `n` zeros. Past its capacity that is a new zeroed allocation
/// (fresh pages from the system are zero already: nothing is written, and
/// nothing touched before the first clear) instead of writing every zero.
fn zero_fill<T: Copy + Default>(v: &mut Vec<T>, n: usize) {
    v.clear();
    if v.capacity() < n {
        *v = Vec::new();
        // `vec!` of zeros allocates zeroed memory (`calloc`).
        *v = vec![T::default(); n];
    } else {
        v.resize(n, T::default());
    }
}

/// Carries out `clear` on `fb`; with a pool and a large full-width region, one
/// band of rows per task (each pixel is written once either way).
pub fn clear_in(fb: &mut Framebuffer, clear: &Clear, pool: Option<&ThreadPool>) {
    let r = clear.rect.intersect(&fb.bounds());
    if r.is_empty() {
        return;
    }
    let w = fb.width as usize;
    let full_rows = r.x0 == 0 && r.x1 == fb.width;
    let big = (r.x1 - r.x0) as usize * (r.y1 - r.y0) as usize >= PARALLEL_CLEAR_PIXELS;
    let rows = r.y0 as usize * w..r.y1 as usize * w;
    match pool {
        Some(pool) if full_rows && big => {
            const BAND: usize = 64;
            let depth = clear
                .depth
                .filter(|_| fb.has_depth())
                .map(|d| fb.depth_to_fixed(d));
            pool.install(|| {
                if let Some((value, mask)) = clear.color {
                    fb.color[rows.clone()]
                        .par_chunks_mut(BAND * w)
                        .for_each(|band| fill_masked(band, value, mask));
                }
                if let Some(v) = depth {
                    fb.depth[rows.clone()]
                        .par_chunks_mut(BAND * w)
                        .for_each(|band| band.fill(v));
                }
            });
        }
        _ => {
            if let Some((value, mask)) = clear.color {
                fb.clear_color(r, value, mask);
            }
            if let Some(d) = clear.depth {
                fb.clear_depth(r, d);
            }
        }
    }
}

impl Framebuffer {
    pub fn new(width: i32, height: i32, depth_bits: u32) -> Self {
        let n = (width.max(0) as usize) * (height.max(0) as usize);
        Framebuffer {
            width,
            height,
            color: ColorBuffer::zeroed(n),
            depth: if depth_bits > 0 {
                vec![0; n]
            } else {
                Vec::new()
            },
            depth_bits,
        }
    }

    /// Resizes (contents undefined afterwards, as after a window resize); keeps allocations.
    pub fn resize(&mut self, width: i32, height: i32) {
        if width == self.width && height == self.height {
            return;
        }
        let n = (width.max(0) as usize) * (height.max(0) as usize);
        self.width = width;
        self.height = height;
        // Lent pixels of the new size are the client's (`ColorBuffer::lend`).
        if !(self.color.is_lent() && self.color.len() == n) {
            self.color.zero_fill(n);
        }
        if self.depth_bits > 0 {
            zero_fill(&mut self.depth, n);
        }
    }

    pub fn has_depth(&self) -> bool {
        self.depth_bits > 0
    }

    /// The largest depth value, `2^bits - 1`.
    pub fn depth_max(&self) -> u32 {
        depth_max(self.depth_bits)
    }

    /// Depth in [0, 1] to a stored value, rounded to nearest. For 16 bits this
    /// follows llvmpipe's float arithmetic exactly (scale by 65535/65536, add 128
    /// so the result lands in the low mantissa bits), which decides the ties
    /// between nearly coincident surfaces.
    #[inline]
    pub fn depth_to_fixed(&self, z: f32) -> u32 {
        depth_to_fixed(self.depth_bits, z)
    }

    /// The minimum resolvable depth difference r of section 3.5.5.
    pub fn depth_resolution(&self) -> f32 {
        depth_resolution(self.depth_bits)
    }

    pub fn bounds(&self) -> Rect {
        Rect {
            x0: 0,
            y0: 0,
            x1: self.width,
            y1: self.height,
        }
    }

    /// `glClear` of colour within `rect`, honouring the colour mask.
    pub fn clear_color(&mut self, rect: Rect, value: [u8; 4], mask: [bool; 4]) {
        let r = rect.intersect(&self.bounds());
        if r.is_empty() {
            return;
        }
        let w = self.width as usize;
        for y in r.y0..r.y1 {
            let row =
                &mut self.color[y as usize * w + r.x0 as usize..y as usize * w + r.x1 as usize];
            fill_masked(row, value, mask);
        }
    }

    /// `glClear` of depth within `rect`.
    pub fn clear_depth(&mut self, rect: Rect, value: f32) {
        if !self.has_depth() {
            return;
        }
        let v = self.depth_to_fixed(value);
        let r = rect.intersect(&self.bounds());
        if r.is_empty() {
            return;
        }
        let w = self.width as usize;
        for y in r.y0..r.y1 {
            self.depth[y as usize * w + r.x0 as usize..y as usize * w + r.x1 as usize].fill(v);
        }
    }

    #[inline]
    pub fn pixel(&self, x: i32, y: i32) -> [u8; 4] {
        self.color[(y * self.width + x) as usize]
    }

    /// The framebuffer as disjoint horizontal bands of `rows` rows each (the last
    /// one shorter), bottom band first, for rasterizing on several threads.
    pub fn bands(&mut self, rows: i32) -> Vec<Band<'_>> {
        let rows = rows.max(1);
        let (width, height, depth_bits) = (self.width, self.height, self.depth_bits);
        let w = width.max(0) as usize;
        let mut color: &mut [[u8; 4]] = &mut self.color;
        let mut depth: &mut [u32] = &mut self.depth;
        let mut out = Vec::with_capacity((height.max(0) / rows + 1) as usize);
        let mut y0 = 0;
        while y0 < height {
            let y1 = (y0 + rows).min(height);
            let n = (y1 - y0) as usize * w;
            let (c, c_rest) = std::mem::take(&mut color).split_at_mut(n);
            color = c_rest;
            let d = if depth.is_empty() {
                &mut [][..]
            } else {
                let (d, d_rest) = std::mem::take(&mut depth).split_at_mut(n);
                depth = d_rest;
                d
            };
            out.push(Band {
                width,
                height,
                depth_bits,
                y0,
                y1,
                base: y0 as usize * w,
                color: c,
                depth: d,
            });
            y0 = y1;
        }
        out
    }
}

/// Rows `[y0, y1)` of a [`Framebuffer`], borrowed mutably so that bands can be
/// rasterized on different threads. Pixels are addressed by their index in the
/// whole framebuffer (`y * width + x`); touching one outside the band panics.
#[derive(Debug)]
pub struct Band<'a> {
    width: i32,
    height: i32,
    depth_bits: u32,
    y0: i32,
    y1: i32,
    /// Index of the band's first pixel in the whole framebuffer.
    base: usize,
    color: &'a mut [[u8; 4]],
    depth: &'a mut [u32],
}

impl Band<'_> {
    /// `clear` within the band's rows (the colour under its mask, the depth
    /// when there is a depth buffer): what [`clear_in`] writes there.
    pub fn clear(&mut self, clear: &Clear) {
        let r = clear.rect.intersect(&PixelTarget::bounds(self));
        if r.is_empty() {
            return;
        }
        let w = self.width as usize;
        let depth = clear
            .depth
            .filter(|_| self.depth_bits > 0)
            .map(|d| depth_to_fixed(self.depth_bits, d));
        for y in r.y0..r.y1 {
            let at = y as usize * w - self.base;
            let (x0, x1) = (at + r.x0 as usize, at + r.x1 as usize);
            if let Some((value, mask)) = clear.color {
                fill_masked(&mut self.color[x0..x1], value, mask);
            }
            if let Some(v) = depth {
                self.depth[x0..x1].fill(v);
            }
        }
    }

    /// The first row and one past the last.
    pub fn rows(&self) -> (i32, i32) {
        (self.y0, self.y1)
    }

    /// The band's colour pixels, its rows bottom first, each whole.
    pub fn colors(&self) -> &[[u8; 4]] {
        self.color
    }
}

/// Where fragments are written: a whole [`Framebuffer`] or one [`Band`] of it.
pub trait PixelTarget {
    /// Size of the whole framebuffer.
    fn width(&self) -> i32;
    fn height(&self) -> i32;
    /// The pixels this target holds.
    fn bounds(&self) -> Rect;
    /// As [`Framebuffer::depth_to_fixed`].
    fn depth_to_fixed(&self, z: f32) -> u32;
    /// As [`Framebuffer::depth_resolution`].
    fn depth_resolution(&self) -> f32;
    /// The colour of the pixel at index `y * width + x`.
    fn color_mut(&mut self, idx: usize) -> &mut [u8; 4];
    /// Its depth value (only when the framebuffer has depth).
    fn depth_mut(&mut self, idx: usize) -> &mut u32;
    /// Bits of the depth buffer (0 without one).
    fn depth_bits(&self) -> u32;
    /// The colours and depths (empty without a depth buffer) of pixels
    /// `x0..x1` of row `y`, which must lie in [`PixelTarget::bounds`].
    fn span_mut(&mut self, y: i32, x0: i32, x1: i32) -> (&mut [[u8; 4]], &mut [u32]);

    /// Runs plain triangle `p`'s fragments at the pixels `covered` of `r`
    /// (`Covered::fill`): at once, unless the target defers them
    /// (`raster::deferred`).
    #[inline(always)]
    fn fill_plain(&mut self, p: &Plain, covered: &mut Covered, r: Rect, simd: bool)
    where
        Self: Sized,
    {
        covered.fill(p, self, r, simd)
    }

    /// Draws whatever plain fragments the target has deferred; called before
    /// any other fragment is written.
    #[inline(always)]
    fn settle(&mut self) {}
}

/// The pixels `[i0, i1)` of `color` and `depth` (when it is not empty).
#[inline]
fn span_of<'a>(
    color: &'a mut [[u8; 4]],
    depth: &'a mut [u32],
    i0: usize,
    i1: usize,
) -> (&'a mut [[u8; 4]], &'a mut [u32]) {
    let d = if depth.is_empty() {
        &mut [][..]
    } else {
        &mut depth[i0..i1]
    };
    (&mut color[i0..i1], d)
}

impl PixelTarget for Framebuffer {
    #[inline]
    fn width(&self) -> i32 {
        self.width
    }
    #[inline]
    fn height(&self) -> i32 {
        self.height
    }
    #[inline]
    fn bounds(&self) -> Rect {
        Framebuffer::bounds(self)
    }
    #[inline]
    fn depth_to_fixed(&self, z: f32) -> u32 {
        Framebuffer::depth_to_fixed(self, z)
    }
    #[inline]
    fn depth_resolution(&self) -> f32 {
        Framebuffer::depth_resolution(self)
    }
    #[inline]
    fn color_mut(&mut self, idx: usize) -> &mut [u8; 4] {
        &mut self.color[idx]
    }
    #[inline]
    fn depth_mut(&mut self, idx: usize) -> &mut u32 {
        &mut self.depth[idx]
    }
    #[inline]
    fn depth_bits(&self) -> u32 {
        self.depth_bits
    }
    #[inline]
    fn span_mut(&mut self, y: i32, x0: i32, x1: i32) -> (&mut [[u8; 4]], &mut [u32]) {
        let row = y as usize * self.width as usize;
        span_of(
            &mut self.color,
            &mut self.depth,
            row + x0 as usize,
            row + x1 as usize,
        )
    }
}

impl PixelTarget for Band<'_> {
    #[inline]
    fn width(&self) -> i32 {
        self.width
    }
    #[inline]
    fn height(&self) -> i32 {
        self.height
    }
    #[inline]
    fn bounds(&self) -> Rect {
        Rect {
            x0: 0,
            y0: self.y0,
            x1: self.width,
            y1: self.y1,
        }
    }
    #[inline]
    fn depth_to_fixed(&self, z: f32) -> u32 {
        depth_to_fixed(self.depth_bits, z)
    }
    #[inline]
    fn depth_resolution(&self) -> f32 {
        depth_resolution(self.depth_bits)
    }
    #[inline]
    fn color_mut(&mut self, idx: usize) -> &mut [u8; 4] {
        &mut self.color[idx - self.base]
    }
    #[inline]
    fn depth_mut(&mut self, idx: usize) -> &mut u32 {
        &mut self.depth[idx - self.base]
    }
    #[inline]
    fn depth_bits(&self) -> u32 {
        self.depth_bits
    }
    #[inline]
    fn span_mut(&mut self, y: i32, x0: i32, x1: i32) -> (&mut [[u8; 4]], &mut [u32]) {
        let row = y as usize * self.width as usize - self.base;
        span_of(self.color, self.depth, row + x0 as usize, row + x1 as usize)
    }
}

/// The largest depth value of a `bits`-bit buffer, `2^bits - 1`.
pub(super) fn depth_max(bits: u32) -> u32 {
    match bits {
        0 => 0,
        32 => u32::MAX,
        b => (1u32 << b) - 1,
    }
}

/// [`Framebuffer::depth_to_fixed`] for a `bits`-bit buffer.
#[inline]
fn depth_to_fixed(bits: u32, z: f32) -> u32 {
    if bits == 16 {
        return depth_fixed16(z);
    }
    depth_fixed_scaled(depth_max(bits) as f64, z)
}

/// [`depth_to_fixed`] for 16 bits (llvmpipe's float arithmetic).
#[inline(always)]
pub(super) fn depth_fixed16(z: f32) -> u32 {
    let z = z.max(0.0).min(1.0);
    let r = z * (65535.0 / 65536.0) + 128.0;
    r.to_bits() & 0xffff
}

/// [`depth_to_fixed`] for other sizes, `max` the largest depth value.
#[inline(always)]
pub(super) fn depth_fixed_scaled(max: f64, z: f32) -> u32 {
    let z = z.max(0.0).min(1.0);
    super::round::round_even_f64(z as f64 * max) as u32
}

/// [`Framebuffer::depth_resolution`] for a `bits`-bit buffer.
fn depth_resolution(bits: u32) -> f32 {
    match bits {
        0 => 0.0,
        b => (0.5f64).powi(b as i32) as f32,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Every colour and depth value of `fb` is zero, and there are width x height of each.
    fn assert_zeros(fb: &Framebuffer, w: i32, h: i32) {
        let n = (w * h) as usize;
        assert_eq!((fb.width, fb.height, fb.color.len()), (w, h, n));
        assert!(fb.color.iter().all(|&p| p == [0; 4]), "{w}x{h} colour");
        if fb.has_depth() {
            assert_eq!(fb.depth.len(), n);
            assert!(fb.depth.iter().all(|&d| d == 0), "{w}x{h} depth");
        } else {
            assert!(fb.depth.is_empty());
        }
    }

    /// Resizing gives zeros (as a new framebuffer), whether it grows past the
    /// allocations (a fresh zeroed one) or fits in them (written).
    #[test]
    fn resize_leaves_zeros_growing_and_shrinking() {
        for bits in [0, 16, 24] {
            let mut fb = Framebuffer::new(3, 2, bits);
            for (w, h) in [
                (64, 48),
                (5, 7),
                (64, 48),
                (1, 1),
                (0, 9),
                (200, 100),
                (200, 99),
            ] {
                let all = fb.bounds();
                fb.clear_color(all, [9, 8, 7, 6], [true; 4]);
                fb.clear_depth(all, 0.5);
                fb.resize(w, h);
                assert_zeros(&fb, w, h);
            }
        }
    }
}
