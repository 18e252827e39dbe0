//! The framebuffer together with the filled triangles queued for it.
//!
//! Filled triangles that need nothing but their window vertices and the fragment
//! operations (no texture, no per-fragment lighting) are not drawn when their
//! batch ends: they collect in a frame-level [`TriangleBin`] across batches, and
//! a full bin is drawn on the worker pool ([`super::pool`]) while the calling
//! thread goes on transforming and lighting the next batches. Nothing can see
//! the framebuffer in between: [`FrameSlot::get`] is the only way to it, and it
//! first draws whatever is queued and waits for the worker.
//!
//! Bins are drawn one after another, each completely before the next starts, and
//! each in primitive order (see [`super::bin`]), so every pixel receives the same
//! fragments in the same order as when each triangle is drawn at once: the bytes
//! are identical whatever the thread count and wherever the bins are cut
//! (OpenGL 1.5, section 2.1: commands take effect in the order they are issued).

use super::bin::TriangleBin;
use super::fragment::FragmentOps;
use super::framebuffer::{fill_masked, Framebuffer};
use super::{pool, Rect};
use rayon::prelude::*;
use rayon::ThreadPool;
use std::sync::mpsc::{channel, Receiver};
use std::sync::Arc;

/// A queued bin is handed to the worker once it holds this many triangles and
/// the worker is idle...
pub const SUBMIT_TRIANGLES: usize = 4096;
/// Before the slot is warm ([`ASYNC_AFTER_TRIANGLES`]), bins of small
/// triangles are drawn on the calling thread at this many.
pub const COLD_SUBMIT_TRIANGLES: usize = 1024;
/// ...or, whatever the worker is doing, this many. While the worker is busy
/// (the frame is fill-bound) bins grow, and each band of the framebuffer then
/// takes more layers of triangles while it is in cache.
pub const MAX_QUEUED_TRIANGLES: usize = 64 * 1024;
/// Bins of small triangles gain nothing from growing (each pixel sees few of
/// them) and stop at this many, waiting for the worker if need be.
pub const MAX_QUEUED_SMALL_TRIANGLES: usize = 8 * 1024;
/// Triangles whose bounds average at least this many pixels are large.
pub const LARGE_TRIANGLE_PIXELS: f32 = 64.0;

/// Bins are drawn on the calling thread until a framebuffer has had this many
/// triangles: starting the queue thread and the pool costs more than a small
/// frame (about 1.5 ms of a 6 ms process that draws one 256 x 256 frame).
pub const ASYNC_AFTER_TRIANGLES: u64 = 64 * 1024;

/// A framebuffer region of at least this many pixels is cleared by the workers,
/// band by band.
pub const PARALLEL_CLEAR_PIXELS: usize = 256 * 1024;

/// What the worker sends back: the framebuffer it drew into, and the emptied bin
/// (its storage is reused) if it drew one.
type Done = (Framebuffer, Option<TriangleBin<'static>>);

/// A `glClear` (section 4.2.3): the rectangle, the colour with its mask, the depth.
#[derive(Clone, Copy, Debug)]
pub struct Clear {
    pub rect: Rect,
    pub color: Option<([u8; 4], [bool; 4])>,
    pub depth: Option<f32>,
}

/// The worker pool for the calling thread's thread count, if that is above 1.
fn worker_pool() -> Option<Arc<ThreadPool>> {
    let threads = pool::thread_count();
    if threads > 1 {
        pool::pool(threads)
    } else {
        None
    }
}

/// Carries out `clear` on `fb`; with a pool and a large full-width region, one
/// band of rows per task (each pixel is written once either way).
fn clear_in(fb: &mut Framebuffer, clear: &Clear, pool: Option<&Arc<ThreadPool>>) {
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

/// The framebuffer, the triangles queued for it, and the bin being drawn into it
/// on the worker pool.
pub struct FrameSlot {
    /// The framebuffer, unless a worker holds it.
    fb: Option<Framebuffer>,
    /// The worker drawing a bin, which sends the framebuffer back when done.
    busy: Option<Receiver<Done>>,
    /// Triangles queued, not yet handed to a worker.
    queued: Option<TriangleBin<'static>>,
    /// An emptied bin kept for its storage.
    spare: Option<TriangleBin<'static>>,
    /// Whether the queued bin's triangles are large (measured once it is big).
    large: Option<bool>,
    /// Triangles handed on so far, and how many make the slot use the queue
    /// thread ([`ASYNC_AFTER_TRIANGLES`]; tests lower it).
    submitted: u64,
    async_after: u64,
    width: i32,
    height: i32,
    depth_bits: u32,
}

impl FrameSlot {
    pub fn new(width: i32, height: i32, depth_bits: u32) -> Self {
        let fb = Framebuffer::new(width, height, depth_bits);
        FrameSlot {
            width: fb.width,
            height: fb.height,
            depth_bits: fb.depth_bits,
            fb: Some(fb),
            busy: None,
            queued: None,
            spare: None,
            large: None,
            submitted: 0,
            async_after: ASYNC_AFTER_TRIANGLES,
        }
    }

    pub fn width(&self) -> i32 {
        self.width
    }

    pub fn height(&self) -> i32 {
        self.height
    }

    pub fn depth_bits(&self) -> u32 {
        self.depth_bits
    }

    pub fn has_depth(&self) -> bool {
        self.depth_bits > 0
    }

    pub fn bounds(&self) -> Rect {
        Rect {
            x0: 0,
            y0: 0,
            x1: self.width,
            y1: self.height,
        }
    }

    /// The framebuffer with everything queued drawn into it.
    pub fn get(&mut self) -> &mut Framebuffer {
        if let Some(bin) = self.queued.take() {
            self.large = None;
            self.submitted = self.submitted.saturating_add(bin.len() as u64);
            self.draw_here(bin, self.warm());
        }
        self.wait();
        self.fb
            .get_or_insert_with(|| Framebuffer::new(self.width, self.height, self.depth_bits))
    }

    /// Resizes the framebuffer (contents undefined, as [`Framebuffer::resize`]).
    pub fn resize(&mut self, width: i32, height: i32) {
        let fb = self.get();
        fb.resize(width, height);
        (self.width, self.height) = (fb.width, fb.height);
    }

    /// A bin to record triangles drawn with `ops` within `clip` into: the queued
    /// one when it has the same state, else a fresh one (the queued bin is then
    /// handed to a worker). Give it back with [`FrameSlot::queue`].
    pub fn bin(&mut self, ops: FragmentOps, clip: Rect) -> TriangleBin<'static> {
        if let Some(bin) = self.queued.take() {
            if bin.state() == (ops, clip) {
                return bin;
            }
            self.submit(bin);
        }
        match self.spare.take() {
            Some(mut bin) => {
                bin.reset(ops, clip);
                bin
            }
            None => TriangleBin::new(ops, clip, None),
        }
    }

    /// Queues the triangles recorded into `bin` (from [`FrameSlot::bin`]); a full
    /// bin goes to a worker.
    pub fn queue(&mut self, bin: TriangleBin<'static>) {
        if bin.is_empty() {
            self.spare = Some(bin);
        } else if self.full(&bin) {
            self.submit(bin);
        } else {
            self.queued = Some(bin);
        }
    }

    /// Whether `bin` is to be handed on now. A bin of large triangles grows
    /// to [`MAX_QUEUED_TRIANGLES`]: each band then takes more layers of them
    /// while it is in cache, and a bin of many layers is drawn deferred
    /// (`TriangleBin::plan`). Other bins: before the slot is warm (drawn on
    /// the calling thread) at [`COLD_SUBMIT_TRIANGLES`], so that a small
    /// program's bin storage stays small; then when they hold
    /// [`SUBMIT_TRIANGLES`] and the worker is idle, or at
    /// [`MAX_QUEUED_SMALL_TRIANGLES`] whatever it is doing.
    fn full(&mut self, bin: &TriangleBin<'static>) -> bool {
        let n = bin.len();
        if n < COLD_SUBMIT_TRIANGLES {
            return false;
        }
        if n >= MAX_QUEUED_TRIANGLES {
            return true;
        }
        // Measured once per bin, when it first reaches the cold submit size.
        let bounds = self.bounds();
        if *self
            .large
            .get_or_insert_with(|| bin.mean_area(bounds) >= LARGE_TRIANGLE_PIXELS)
        {
            return false;
        }
        if !self.warm() {
            return true;
        }
        n >= SUBMIT_TRIANGLES && (n >= MAX_QUEUED_SMALL_TRIANGLES || self.idle())
    }

    /// Clears (after everything queued before) on a worker while the caller goes
    /// on; on one thread, at once.
    pub fn clear(&mut self, clear: Clear) {
        if let Some(bin) = self.queued.take() {
            self.submit(bin);
        }
        if self.warm() {
            if let Some(pool) = worker_pool() {
                self.spawn(pool, move |fb, pool| {
                    clear_in(fb, &clear, Some(pool));
                    None
                });
                return;
            }
        }
        let r = clear.rect.intersect(&self.bounds());
        let big = !r.is_empty()
            && (r.x1 - r.x0) as usize * (r.y1 - r.y0) as usize >= PARALLEL_CLEAR_PIXELS;
        let pool = if big { worker_pool() } else { None };
        clear_in(self.get(), &clear, pool.as_ref());
    }

    /// Whether this framebuffer has had enough triangles that the queue thread
    /// pays: a small program (one small frame, then exit) never starts it.
    fn warm(&self) -> bool {
        self.submitted >= self.async_after
    }

    /// Draws `bin` on a worker while the caller goes on; on one thread (or
    /// without a pool) draws it at once.
    fn submit(&mut self, mut bin: TriangleBin<'static>) {
        self.large = None;
        let warm = self.warm();
        self.submitted = self.submitted.saturating_add(bin.len() as u64);
        match warm.then(worker_pool).flatten() {
            Some(pool) => self.spawn(pool, move |fb, pool| {
                bin.flush_in(fb, Some(pool));
                Some(bin)
            }),
            None => self.draw_here(bin, self.warm()),
        }
    }

    /// Runs `job` on the framebuffer on a worker of `pool`, after the previous job.
    fn spawn<F>(&mut self, pool: Arc<ThreadPool>, job: F)
    where
        F: FnOnce(&mut Framebuffer, &Arc<ThreadPool>) -> Option<TriangleBin<'static>>
            + Send
            + 'static,
    {
        self.wait();
        let mut fb = self
            .fb
            .take()
            .unwrap_or_else(|| Framebuffer::new(self.width, self.height, self.depth_bits));
        let (tx, rx) = channel();
        let run: pool::Job = Box::new(move || {
            let bin = job(&mut fb, &pool);
            // The receiver is gone only if the slot was dropped without waiting,
            // which `Drop` does not do.
            let _ = tx.send((fb, bin));
        });
        // The queue's own thread, not a pool worker: an idle pool worker would
        // spin for work beside the calling thread. Without it, run here.
        if let Err(run) = pool::send_job(run) {
            run();
        }
        self.busy = Some(rx);
    }

    /// Draws `bin` on the calling thread (with the pool for large bins when
    /// `warm`, the slot having had enough triangles with this one).
    fn draw_here(&mut self, mut bin: TriangleBin<'static>, warm: bool) {
        self.wait();
        let fb = self
            .fb
            .get_or_insert_with(|| Framebuffer::new(self.width, self.height, self.depth_bits));
        // No pool (no threads started) before the slot is warm.
        if warm {
            bin.flush(fb);
        } else {
            bin.flush_in(fb, None);
        }
        self.spare = Some(bin);
    }

    /// Whether no job is running (taking the framebuffer back from one that
    /// has finished).
    fn idle(&mut self) -> bool {
        let Some(rx) = &self.busy else {
            return true;
        };
        match rx.try_recv() {
            Ok((fb, bin)) => {
                self.busy = None;
                self.fb = Some(fb);
                if bin.is_some() {
                    self.spare = bin;
                }
                true
            }
            Err(std::sync::mpsc::TryRecvError::Empty) => false,
            // The worker panicked; `get` starts a new framebuffer.
            Err(std::sync::mpsc::TryRecvError::Disconnected) => {
                self.busy = None;
                true
            }
        }
    }

    /// Waits for the worker and takes the framebuffer back.
    fn wait(&mut self) {
        if let Some(rx) = self.busy.take() {
            // A worker that panicked drops its sender: the framebuffer it held is
            // lost, and `get` starts a new one rather than failing.
            if let Ok((fb, bin)) = rx.recv() {
                self.fb = Some(fb);
                if bin.is_some() {
                    self.spare = bin;
                }
            }
        }
    }
}

impl Drop for FrameSlot {
    fn drop(&mut self) {
        self.wait();
    }
}

impl std::fmt::Debug for FrameSlot {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("FrameSlot")
            .field("width", &self.width)
            .field("height", &self.height)
            .field("depth_bits", &self.depth_bits)
            .field("busy", &self.busy.is_some())
            .field("queued", &self.queued.as_ref().map_or(0, |b| b.len()))
            .finish()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::core::types::CompareFunc;
    use crate::raster::bin::test_support::{draw_now, triangles as random_triangles};
    use crate::raster::{Shading, WinVertex};

    /// Deterministic triangles: big overlapping ones among many small ones.
    fn triangles(n: usize, w: f32, h: f32) -> Vec<[WinVertex; 3]> {
        random_triangles(n, w, h, 99, |i| if i % 97 == 0 { 300.0 } else { 5.0 })
    }

    /// `n` triangles over a `w` x `h` framebuffer, depth-tested, clipped to it.
    fn scene(w: i32, h: i32, n: usize) -> (Vec<[WinVertex; 3]>, FragmentOps, Rect) {
        let clip = Rect {
            x0: 0,
            y0: 0,
            x1: w,
            y1: h,
        };
        let ops = FragmentOps::simple(Some(CompareFunc::Less));
        (triangles(n, w as f32, h as f32), ops, clip)
    }

    /// Drawing through the slot, in "batches" of varying size with a state change
    /// in the middle and the framebuffer read in between, gives the bytes of
    /// drawing every triangle at once, in order, for any thread count.
    #[test]
    fn queued_bins_draw_the_same_bytes_as_drawing_at_once() {
        let (w, h) = (257, 190);
        let tris = triangles(12000, w as f32, h as f32);
        let less = FragmentOps::simple(Some(CompareFunc::Less));
        let always = FragmentOps::simple(Some(CompareFunc::Always));
        let ops_of = |i: usize| {
            if (5000..5400).contains(&i) {
                always
            } else {
                less
            }
        };
        let clip = Rect {
            x0: 3,
            y0: -4,
            x1: 250,
            y1: 300,
        };
        let mut want = Framebuffer::new(w, h, 16);
        want.clear_depth(want.bounds(), 1.0);
        let mut snapshot = Vec::new();
        for (i, t) in tris.iter().enumerate() {
            draw_now(&mut want, &ops_of(i), clip, t);
            if i == 6999 {
                snapshot = want.color.clone();
            }
        }
        for threads in [1, 2, 3, 7] {
            pool::set_thread_count(Some(threads));
            let mut slot = FrameSlot::new(w, h, 16);
            slot.async_after = 0;
            let b = slot.bounds();
            slot.get().clear_depth(b, 1.0);
            let mut i = 0;
            let mut batch = 1;
            while i < tris.len() {
                let end = (i + batch).min(tris.len());
                // A batch never straddles a state change.
                let end = if i < 5000 { end.min(5000) } else { end };
                let end = if i < 5400 { end.min(5400) } else { end };
                let end = if i < 7000 { end.min(7000) } else { end };
                let mut bin = slot.bin(ops_of(i), clip);
                for t in &tris[i..end] {
                    bin.push([&t[0], &t[1], &t[2]], Shading::Smooth, None);
                }
                slot.queue(bin);
                if end == 7000 {
                    // Reading the framebuffer mid-frame sees everything drawn so far.
                    assert!(slot.get().color == snapshot, "mid-frame, {threads} threads");
                }
                i = end;
                batch = batch * 3 % 2011 + 1;
            }
            let fb = slot.get();
            assert!(fb.color == want.color, "colour, {threads} threads");
            assert!(fb.depth == want.depth, "depth, {threads} threads");
        }
        pool::set_thread_count(None);
    }

    /// Clears through the slot (on the workers, band-parallel for big regions)
    /// give the bytes of clearing the framebuffer directly, in order with the
    /// triangles queued around them.
    #[test]
    fn clears_are_ordered_with_triangles_and_equal_direct_clears() {
        let (w, h) = (700, 500);
        let (tris, ops, clip) = scene(w, h, 9000);
        let clears = [
            Clear {
                rect: clip,
                color: Some(([10, 20, 30, 40], [true; 4])),
                depth: Some(1.0),
            },
            Clear {
                rect: clip,
                color: Some(([200, 0, 99, 7], [true, false, true, false])),
                depth: None,
            },
            Clear {
                rect: Rect {
                    x0: 30,
                    y0: -5,
                    x1: 400,
                    y1: 480,
                },
                color: Some(([1, 2, 3, 4], [true; 4])),
                depth: Some(0.25),
            },
            Clear {
                rect: clip,
                color: None,
                depth: Some(0.6),
            },
        ];
        let mut want = Framebuffer::new(w, h, 24);
        for (k, t) in tris.iter().enumerate() {
            if k % 2500 == 0 {
                let c = clears[k / 2500];
                if let Some((v, m)) = c.color {
                    want.clear_color(c.rect, v, m);
                }
                if let Some(d) = c.depth {
                    want.clear_depth(c.rect, d);
                }
            }
            draw_now(&mut want, &ops, clip, t);
        }
        for threads in [1, 2, 3] {
            pool::set_thread_count(Some(threads));
            let mut slot = FrameSlot::new(w, h, 24);
            slot.async_after = 0;
            for (k, chunk) in tris.chunks(2500).enumerate() {
                slot.clear(clears[k]);
                for part in chunk.chunks(1000) {
                    let mut bin = slot.bin(ops, clip);
                    for t in part {
                        bin.push([&t[0], &t[1], &t[2]], Shading::Smooth, None);
                    }
                    slot.queue(bin);
                }
            }
            let fb = slot.get();
            assert!(fb.color == want.color, "colour, {threads} threads");
            assert!(fb.depth == want.depth, "depth, {threads} threads");
        }
        pool::set_thread_count(None);
    }

    /// A slot draws on the calling thread until it has had
    /// [`ASYNC_AFTER_TRIANGLES`] triangles, then hands bins to the queue thread;
    /// the bytes are those of drawing at once either way. (These triangles count
    /// as large: their bins grow to [`MAX_QUEUED_TRIANGLES`], and the second is
    /// the first handed on.)
    #[test]
    fn small_frames_stay_on_the_calling_thread() {
        let (w, h) = (128, 128);
        let (tris, ops, clip) = scene(w, h, 2 * MAX_QUEUED_TRIANGLES + 4000);
        let mut want = Framebuffer::new(w, h, 16);
        want.clear_depth(want.bounds(), 1.0);
        for t in &tris {
            draw_now(&mut want, &ops, clip, t);
        }
        pool::set_thread_count(Some(2));
        let mut slot = FrameSlot::new(w, h, 16);
        let b = slot.bounds();
        slot.get().clear_depth(b, 1.0);
        let mut went_async = false;
        for (k, part) in tris.chunks(500).enumerate() {
            let mut bin = slot.bin(ops, clip);
            for t in part {
                bin.push([&t[0], &t[1], &t[2]], Shading::Smooth, None);
            }
            slot.queue(bin);
            if (k + 1) * 500 < ASYNC_AFTER_TRIANGLES as usize {
                assert!(
                    slot.busy.is_none(),
                    "handed on after {} triangles",
                    (k + 1) * 500
                );
            }
            went_async |= slot.busy.is_some();
        }
        assert!(went_async, "never used the queue thread");
        let fb = slot.get();
        assert!(fb.color == want.color && fb.depth == want.depth);
        pool::set_thread_count(None);
    }
}
