//! Deferred shading of plain triangles: with several layers of triangles over
//! the same pixels, the depth test runs for every fragment but the colour is
//! computed once per pixel, for the fragment that ends up in the framebuffer.
//!
//! A [`Plain`] triangle's colour write replaces the pixel's colour (under the
//! colour mask), and its colour is a function of the pixel position alone
//! ([`Plain::write_color`]). So after any sequence of plain triangles, a pixel
//! holds the colour of the last fragment that passed the depth test there, or
//! its old colour if none did (OpenGL 1.5, sections 4.1.5 and 4.2.2; with one
//! colour mask for the whole sequence, the masked bits are the last writer's
//! and the others stay). [`Deferred`] draws each plain triangle with its own
//! depth state as before but writes, instead of its colour, its number into a
//! buffer of the target's size ([`Ids`]); [`Deferred::settle`] then runs
//! the colour of each pixel's last triangle, in runs of pixels that share it,
//! without the depth test (already done). The depth buffer and every colour end
//! up exactly as drawing the triangles one after another gives them.
//!
//! Any other fragment (a triangle that needs the general path) first settles
//! what is deferred ([`PixelTarget::settle`]), so primitive order is kept.

use super::framebuffer::PixelTarget;
use super::span::{Plain, PlainColor};
use super::triangle::Covered;
use super::Rect;
use std::cell::RefCell;

/// The id of a pixel no deferred fragment has reached.
const NONE: u32 = u32::MAX;

/// Reusable storage for [`Deferred`]: per pixel, the last plain triangle that
/// wrote it; per triangle, its plain state. Every id is [`NONE`] between uses.
#[derive(Default)]
pub struct Scratch {
    ids: Vec<[u8; 4]>,
    plains: Vec<Plain>,
}

thread_local! {
    static SCRATCH: RefCell<Scratch> = RefCell::new(Scratch::default());
}

/// Runs `draw` with `target` wrapped in a [`Deferred`] (storage kept per
/// thread), and settles what it deferred.
pub fn with<T: PixelTarget, R>(target: &mut T, draw: impl FnOnce(&mut Deferred<'_, T>) -> R) -> R {
    SCRATCH.with(|s| {
        let mut local = Scratch::default();
        // A nested use on this thread (none is made) finds the storage borrowed.
        let mut kept = s.try_borrow_mut();
        let scratch = match kept.as_deref_mut() {
            Ok(s) => s,
            Err(_) => &mut local,
        };
        let mut d = Deferred::new(target, scratch);
        let out = draw(&mut d);
        d.settle();
        out
    })
}

/// A [`PixelTarget`] that defers the colour of plain triangles (see the module
/// docs); every other access goes straight to the wrapped target.
pub struct Deferred<'t, T: PixelTarget> {
    target: &'t mut T,
    ids: &'t mut [[u8; 4]],
    plains: &'t mut Vec<Plain>,
    /// Index (in the whole framebuffer) of the target's first pixel.
    base: usize,
    width: i32,
    /// The target's pixels with a deferred fragment lie in here.
    dirty: Rect,
    /// Whether the AVX2 loops may run ([`Plain::fill`]), as the triangles say.
    simd: bool,
    /// Whether plain triangles are deferred: not when the target's pixels are
    /// not whole rows of the framebuffer (every target there is has them).
    defer: bool,
}

impl<'t, T: PixelTarget> Deferred<'t, T> {
    fn new(target: &'t mut T, scratch: &'t mut Scratch) -> Self {
        let b = target.bounds();
        let width = target.width();
        let defer = !b.is_empty() && b.x0 == 0 && b.x1 == width;
        let n = if defer {
            (b.y1 - b.y0) as usize * width as usize
        } else {
            0
        };
        if scratch.ids.len() < n {
            scratch.ids.resize(n, NONE.to_le_bytes());
        }
        scratch.plains.clear();
        Deferred {
            base: if defer {
                b.y0 as usize * width as usize
            } else {
                0
            },
            width,
            ids: &mut scratch.ids[..n],
            plains: &mut scratch.plains,
            target,
            dirty: Rect::EMPTY,
            simd: true,
            defer,
        }
    }

    /// Runs the colour of every deferred pixel's last triangle into the target,
    /// and forgets them.
    pub fn settle(&mut self) {
        if self.plains.is_empty() {
            return;
        }
        let r = self.dirty;
        let w = self.width as usize;
        let (y0, height) = (self.base / w.max(1), self.target.height());
        for y in r.y0..r.y1 {
            let start = (y as usize - y0) * w;
            let row = &mut self.ids[start + r.x0 as usize..start + r.x1 as usize];
            let (colors, _) = self.target.span_mut(y, r.x0, r.x1);
            let mut i = 0;
            while i < row.len() {
                let id = row[i];
                let end = run_end(row, i);
                if let Some(p) = self.plains.get(u32::from_le_bytes(id) as usize) {
                    let lo = r.x0 + i as i32;
                    p.color_run(height - 1 - y, lo, &mut colors[i..end], self.simd);
                }
                i = end;
            }
            // Every byte of NONE is 0xff: a byte fill (memset).
            row.as_flattened_mut().fill(0xff);
        }
        self.plains.clear();
        self.dirty = Rect::EMPTY;
    }
}

/// The end of the run of ids equal to `ids[i]` from `i` on.
#[inline]
fn run_end(ids: &[[u8; 4]], i: usize) -> usize {
    let id = ids[i];
    let mut end = i + 1;
    // Eight at a time without an early exit, so that they compare in one vector.
    while let Some(group) = ids.get(end..end + 8) {
        if !group.iter().fold(true, |all, v| all & (*v == id)) {
            break;
        }
        end += 8;
    }
    while end < ids.len() && ids[end] == id {
        end += 1;
    }
    end
}

/// The [`PixelTarget`] methods of a wrapper that are its target's: the
/// framebuffer's size, the pixels held and the depth format.
macro_rules! forward_geometry {
    () => {
        #[inline]
        fn width(&self) -> i32 {
            self.target.width()
        }
        #[inline]
        fn height(&self) -> i32 {
            self.target.height()
        }
        #[inline]
        fn bounds(&self) -> Rect {
            self.target.bounds()
        }
        #[inline]
        fn depth_to_fixed(&self, z: f32) -> u32 {
            self.target.depth_to_fixed(z)
        }
        #[inline]
        fn depth_resolution(&self) -> f32 {
            self.target.depth_resolution()
        }
        #[inline]
        fn depth_bits(&self) -> u32 {
            self.target.depth_bits()
        }
    };
}

/// The deferred triangles' ids as a target's colours: fragments that pass the
/// depth test write their triangle's id here and their depth into the target.
struct Ids<'a, T: PixelTarget> {
    target: &'a mut T,
    ids: &'a mut [[u8; 4]],
    base: usize,
}

impl<T: PixelTarget> PixelTarget for Ids<'_, T> {
    forward_geometry!();
    #[inline]
    fn color_mut(&mut self, idx: usize) -> &mut [u8; 4] {
        &mut self.ids[idx - self.base]
    }
    #[inline]
    fn depth_mut(&mut self, idx: usize) -> &mut u32 {
        self.target.depth_mut(idx)
    }
    #[inline]
    fn span_mut(&mut self, y: i32, x0: i32, x1: i32) -> (&mut [[u8; 4]], &mut [u32]) {
        let row = y as usize * self.target.width() as usize - self.base;
        let (_, depths) = self.target.span_mut(y, x0, x1);
        (&mut self.ids[row + x0 as usize..row + x1 as usize], depths)
    }
}

impl<T: PixelTarget> PixelTarget for Deferred<'_, T> {
    forward_geometry!();
    #[inline]
    fn color_mut(&mut self, idx: usize) -> &mut [u8; 4] {
        self.target.color_mut(idx)
    }
    #[inline]
    fn depth_mut(&mut self, idx: usize) -> &mut u32 {
        self.target.depth_mut(idx)
    }
    #[inline]
    fn span_mut(&mut self, y: i32, x0: i32, x1: i32) -> (&mut [[u8; 4]], &mut [u32]) {
        self.target.span_mut(y, x0, x1)
    }

    /// Runs `p`'s depth test and writes, where it passes, `p`'s id.
    #[inline(always)]
    fn fill_plain(&mut self, p: &Plain, covered: &mut Covered, r: Rect, simd: bool) {
        if !self.defer {
            return covered.fill(p, self.target, r, simd);
        }
        // One colour mask for what is pending (a bin has one; any other
        // sequence settles where the mask changes), and ids below NONE.
        let mask_changes = self.plains.first().is_some_and(|q| q.mask != p.mask);
        if mask_changes || self.plains.len() >= NONE as usize {
            self.settle();
        }
        let id = self.plains.len() as u32;
        // The colour pass runs after every depth test: it has none of its own.
        self.plains.push(Plain { depth: None, ..*p });
        self.simd &= simd;
        let marker = Plain {
            color: PlainColor::Flat(id),
            mask: u32::MAX,
            ..*p
        };
        let mut ids = Ids {
            target: &mut *self.target,
            ids: &mut *self.ids,
            base: self.base,
        };
        covered.fill(&marker, &mut ids, r, simd);
        let d = self.dirty;
        self.dirty = if d.is_empty() {
            r
        } else {
            Rect {
                x0: d.x0.min(r.x0),
                y0: d.y0.min(r.y0),
                x1: d.x1.max(r.x1),
                y1: d.y1.max(r.y1),
            }
        };
    }

    #[inline]
    fn settle(&mut self) {
        Deferred::settle(self)
    }
}

impl<T: PixelTarget> Drop for Deferred<'_, T> {
    /// Keeps every id [`NONE`] between uses, even after a panic while drawing
    /// (what was deferred is then dropped; [`with`] settles it otherwise).
    fn drop(&mut self) {
        if self.plains.is_empty() {
            return;
        }
        let (r, w) = (self.dirty, self.width as usize);
        let y0 = self.base / w.max(1);
        for y in r.y0..r.y1 {
            let start = (y as usize - y0) * w;
            self.ids[start + r.x0 as usize..start + r.x1 as usize].fill(NONE.to_le_bytes());
        }
        self.plains.clear();
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::raster::bin::test_support::draw_now;
    use crate::raster::fragment::FragmentOps;
    use crate::raster::framebuffer::Framebuffer;
    use crate::raster::WinVertex;
    use glam::Vec4;

    /// Overlapping triangles whose colour masks differ from one to the next:
    /// deferred, they give the bytes of drawing each at once.
    #[test]
    fn a_change_of_colour_mask_settles_first() {
        let v = |x: f32, y: f32, z: f32, c: f32| WinVertex {
            x,
            y,
            z,
            inv_w: 1.0,
            color: Vec4::new(c, 1.0 - c, 0.5, 1.0),
            spec: Vec4::ZERO,
            fog: 0.0,
            tex: Vec4::ZERO,
        };
        let tris: Vec<[WinVertex; 3]> = (0..6)
            .map(|i| {
                let z = 0.9 - 0.1 * i as f32;
                let c = i as f32 / 6.0;
                [
                    v(-5.0, -5.0, z, c),
                    v(70.0, 2.0, z, 1.0 - c),
                    v(10.0, 60.0, z, c),
                ]
            })
            .collect();
        let masks = [
            [true; 4],
            [true, false, true, true],
            [false, true, false, true],
        ];
        let draw_all = |fb: &mut dyn FnMut(&[WinVertex; 3], &FragmentOps)| {
            for (i, t) in tris.iter().enumerate() {
                let mut ops = FragmentOps::simple(Some(crate::core::types::CompareFunc::Less));
                ops.color_mask = masks[i % 3];
                fb(t, &ops);
            }
        };
        let mut want = Framebuffer::new(64, 64, 24);
        want.clear_depth(want.bounds(), 1.0);
        let clip = want.bounds();
        draw_all(&mut |t, ops| draw_now(&mut want, ops, clip, t));
        let mut got = Framebuffer::new(64, 64, 24);
        got.clear_depth(got.bounds(), 1.0);
        with(&mut got, |d| {
            draw_all(&mut |t, ops| draw_now(d, ops, clip, t))
        });
        assert!(got.color == want.color && got.depth == want.depth);
    }
}
