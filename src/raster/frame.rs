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
//! Up to [`MAX_IN_FLIGHT`] full bins may be waiting for or being drawn by the
//! queue thread at once: the framebuffer stays with the queue thread until the
//! last of them is done, and the calling thread blocks only when the pipeline
//! is full (or when something must see the framebuffer). Emptied bins come back
//! through the slot's one channel and are reused, so handing a bin on allocates
//! nothing but the job's box.
//!
//! Bins are drawn one after another, each completely before the next starts (the
//! queue thread runs jobs in the order they are sent), and each in primitive
//! order (see [`super::bin`]), so every pixel receives the same fragments in the
//! same order as when each triangle is drawn at once: the bytes are identical
//! whatever the thread count and wherever the bins are cut (OpenGL 1.5, section
//! 2.1: commands take effect in the order they are issued).

use super::bin::{RowsDone, TriangleBin};
use super::fragment::FragmentOps;
use super::framebuffer::{clear_in, Framebuffer};
pub use super::framebuffer::{Clear, PARALLEL_CLEAR_PIXELS};
use super::{pool, Rect};
use rayon::ThreadPool;
use std::sync::mpsc::{channel, Receiver, Sender, TryRecvError};
use std::sync::{Arc, Mutex};
use std::time::Duration;

/// A queued bin is handed to the queue thread once it holds this many
/// triangles and the queue thread is idle (or, small triangles, fewer than
/// [`MAX_IN_FLIGHT`] jobs are in flight)...
pub const SUBMIT_TRIANGLES: usize = 4096;
/// Before the slot is warm ([`ASYNC_AFTER_TRIANGLES`]), bins of small
/// triangles are drawn on the calling thread at this many.
pub const COLD_SUBMIT_TRIANGLES: usize = 1024;
/// ...or, whatever the worker is doing, this many. While the worker is busy
/// (the frame is fill-bound) bins grow, and each band of the framebuffer then
/// takes more layers of triangles while it is in cache.
pub const MAX_QUEUED_TRIANGLES: usize = 64 * 1024;
/// Bins of small triangles gain nothing from growing (each pixel sees few of
/// them) and stop at this many, waiting for the pipeline if need be.
pub const MAX_QUEUED_SMALL_TRIANGLES: usize = 8 * 1024;
/// Triangles whose bounds average at least this many pixels are large.
pub const LARGE_TRIANGLE_PIXELS: f32 = 64.0;
/// At most this many jobs (bins, clears) handed to the queue thread and not yet
/// done: bins of small triangles go on at [`SUBMIT_TRIANGLES`] while fewer are,
/// so that neither thread waits for the other's every bin.
pub const MAX_IN_FLIGHT: usize = 3;
/// How long the calling thread polls for a job to finish before it sleeps
/// when the pipeline is full: a bin of small triangles is drawn in about
/// 0.15 ms, and waking a sleeping thread would cost the queue thread (then the
/// busier one) a system call and an interrupt.
pub const WAIT_SPIN: Duration = Duration::from_micros(50);

/// Bins are drawn on the calling thread until a framebuffer has had this many
/// triangles: starting the queue thread and the pool costs more than a small
/// frame (about 1.5 ms of a 6 ms process that draws one 256 x 256 frame).
pub const ASYNC_AFTER_TRIANGLES: u64 = 64 * 1024;

/// What a job sends back when it is over: the emptied bin (its storage is
/// reused) if it drew one.
type Done = Option<TriangleBin<'static>>;

/// Lit batches are counted in steps of this many: [`FrameSlot::lights_later`]
/// leaves the lighting of `share` of every `LIGHT_SHARE_STEPS` of them to the
/// queue thread.
pub const LIGHT_SHARE_STEPS: u32 = 16;

/// Who lights the vertices of batches queued as meshes
/// ([`FrameSlot::lights_later`]).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum LightLaterMode {
    /// The queue thread takes a share of them while it would otherwise wait.
    Balance,
    /// Always whoever draws the bin (tests).
    Always,
    /// Always the pipeline, at once.
    Never,
}

/// The framebuffer, shared with the jobs in flight; the slot alone holds it
/// when none is (then it is reached without locking).
type SharedFramebuffer = Arc<Mutex<Framebuffer>>;

/// A job's end, sent when it is dropped: after the job ran, if it panicked, or
/// if the queue thread dropped it unrun. So every job sent reports exactly once,
/// and its hold on the framebuffer is gone by then.
struct Report {
    fb: Option<SharedFramebuffer>,
    bin: Done,
    tx: Sender<Done>,
}

impl Report {
    /// Runs `job` on the framebuffer; reports when it is over.
    fn run(mut self, job: impl FnOnce(&mut Framebuffer) -> Done) {
        if let Some(fb) = &self.fb {
            let mut fb = fb.lock().unwrap_or_else(|e| e.into_inner());
            let bin = job(&mut fb);
            drop(fb);
            self.bin = bin;
        }
    }
}

impl Drop for Report {
    fn drop(&mut self) {
        drop(self.fb.take());
        // The receiver is gone only if the slot was dropped without waiting,
        // which `Drop` does not do.
        let _ = self.tx.send(self.bin.take());
    }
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

/// The framebuffer, the triangles queued for it, and the bins being drawn into
/// it on the queue thread.
pub struct FrameSlot {
    /// The framebuffer; jobs in flight hold it too.
    fb: SharedFramebuffer,
    /// Jobs sent to the queue thread that have not reported back.
    in_flight: usize,
    /// Where the jobs report back.
    done_tx: Sender<Done>,
    done_rx: Receiver<Done>,
    /// Triangles queued, not yet handed to a worker.
    queued: Option<TriangleBin<'static>>,
    /// Emptied bins kept for their storage (at most [`MAX_IN_FLIGHT`] + 1).
    spares: Vec<TriangleBin<'static>>,
    /// Whether the queued bin's triangles are large (measured once it is big).
    large: Option<bool>,
    /// A clear left to the next bin ([`FrameSlot::clear`]); only while no bin
    /// is queued.
    pending_clear: Option<Clear>,
    /// Triangles handed on so far, and how many make the slot use the queue
    /// thread ([`ASYNC_AFTER_TRIANGLES`]; tests lower it).
    submitted: u64,
    async_after: u64,
    /// Who lights queued meshes, the share of lit batches left to the queue
    /// thread (of [`LIGHT_SHARE_STEPS`]) and the running count that spreads
    /// them out.
    pub light_mode: LightLaterMode,
    light_share: u32,
    light_count: u32,
    /// Whether the framebuffer was read since the last bin was handed on:
    /// the queue thread then ran dry because it was waited for.
    drained: bool,
    width: i32,
    height: i32,
    depth_bits: u32,
}

impl FrameSlot {
    pub fn new(width: i32, height: i32, depth_bits: u32) -> Self {
        let fb = Framebuffer::new(width, height, depth_bits);
        let (done_tx, done_rx) = channel();
        FrameSlot {
            width: fb.width,
            height: fb.height,
            depth_bits: fb.depth_bits,
            fb: Arc::new(Mutex::new(fb)),
            in_flight: 0,
            done_tx,
            done_rx,
            queued: None,
            spares: Vec::new(),
            large: None,
            pending_clear: None,
            submitted: 0,
            async_after: ASYNC_AFTER_TRIANGLES,
            light_mode: LightLaterMode::Balance,
            light_share: 0,
            light_count: 0,
            drained: false,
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
        self.get_with(None)
    }

    /// [`FrameSlot::get`], calling `then` for every row of the framebuffer
    /// once it is drawn (as [`TriangleBin::flush_then`]: a queued bin drawn
    /// in bands hands each band's rows to `then` in the band's task). For the
    /// client's copy of the image (`glFinish`): a fill-bound frame's last bin
    /// is drawn here, and its rows are copied while they are in cache.
    pub fn get_then(&mut self, then: RowsDone) -> &mut Framebuffer {
        self.get_with(Some(then))
    }

    fn get_with(&mut self, mut then: Option<RowsDone>) -> &mut Framebuffer {
        self.settle_clear();
        if let Some(bin) = self.queued.take() {
            self.large = None;
            self.submitted = self.submitted.saturating_add(bin.seen() as u64);
            self.draw_here(bin, self.warm(), then.take());
        }
        self.wait();
        self.drained = true;
        let fb = self.fb_here();
        if let Some(then) = then {
            then(0, fb.height, &fb.color);
        }
        fb
    }

    /// The framebuffer, once no job holds it (after [`FrameSlot::wait`]).
    fn fb_here(&mut self) -> &mut Framebuffer {
        if Arc::get_mut(&mut self.fb).is_none() {
            // Only a job that never reported could still hold it; start anew
            // rather than fail.
            self.fb = Arc::new(Mutex::new(Framebuffer::new(
                self.width,
                self.height,
                self.depth_bits,
            )));
        }
        let fb = Arc::get_mut(&mut self.fb).expect("no job holds the framebuffer");
        // A job that panicked leaves what it drew; the framebuffer itself is intact.
        fb.get_mut().unwrap_or_else(|e| e.into_inner())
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
        let mut bin = match self.spares.pop() {
            Some(mut bin) => {
                bin.reset(ops, clip);
                bin
            }
            None => TriangleBin::new(ops, clip, None),
        };
        // A clear waiting for the next bin is that bin's first operation (it
        // came after everything queued: `clear` handed the queued bin on).
        bin.clear_first(self.pending_clear.take());
        bin
    }

    /// Queues the triangles recorded into `bin` (from [`FrameSlot::bin`]); a full
    /// bin goes to a worker.
    pub fn queue(&mut self, mut bin: TriangleBin<'static>) {
        if bin.is_empty() {
            // Its clear (if it took one) waits for the next bin again.
            self.pending_clear = bin.take_clear();
            self.keep(bin);
        } else if self.full(&bin) {
            self.submit(bin);
        } else {
            self.queued = Some(bin);
        }
    }

    /// Keeps an emptied bin for its storage.
    fn keep(&mut self, bin: TriangleBin<'static>) {
        if self.spares.len() <= MAX_IN_FLIGHT {
            self.spares.push(bin);
        }
    }

    /// Whether `bin` is to be handed on now. A bin of large triangles grows
    /// to [`MAX_QUEUED_TRIANGLES`]: each band then takes more layers of them
    /// while it is in cache, and a bin of many layers is drawn deferred
    /// (`TriangleBin::plan`). Other bins: before the slot is warm (drawn on
    /// the calling thread) at [`COLD_SUBMIT_TRIANGLES`], so that a small
    /// program's bin storage stays small; then when they hold
    /// [`SUBMIT_TRIANGLES`] and fewer than [`MAX_IN_FLIGHT`] jobs are in
    /// flight, or at [`MAX_QUEUED_SMALL_TRIANGLES`] (waiting for the pipeline
    /// if need be).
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
        // `idle` first: it takes in the reports of the jobs that are over.
        n >= SUBMIT_TRIANGLES
            && (self.idle() || self.in_flight < MAX_IN_FLIGHT || n >= MAX_QUEUED_SMALL_TRIANGLES)
    }

    /// Clears (after everything queued before) on a worker while the caller goes
    /// on: as the first operation of the next bin, whose bands (when it is drawn
    /// in bands) each clear their rows just before drawing into them, so that a
    /// fill-bound frame's clear costs no pass of its own over memory; or on its
    /// own when something else comes first (a read of the framebuffer, another
    /// clear). On one thread, at once.
    pub fn clear(&mut self, clear: Clear) {
        if let Some(bin) = self.queued.take() {
            self.submit(bin);
        }
        if self.warm() && worker_pool().is_some() {
            // Left to the next bin, whose bands each clear their rows just
            // before drawing into them, while they are in cache (a clear still
            // pending goes first, on its own).
            self.settle_clear();
            self.pending_clear = Some(clear);
            return;
        }
        let r = clear.rect.intersect(&self.bounds());
        let big = !r.is_empty()
            && (r.x1 - r.x0) as usize * (r.y1 - r.y0) as usize >= PARALLEL_CLEAR_PIXELS;
        let pool = if big { worker_pool() } else { None };
        clear_in(self.get(), &clear, pool.as_deref());
    }

    /// Carries out the clear left for the next bin ([`FrameSlot::clear`]) now,
    /// after everything before it: on the queue thread when there is a pool.
    fn settle_clear(&mut self) {
        let Some(clear) = self.pending_clear.take() else {
            return;
        };
        match worker_pool() {
            Some(pool) => self.spawn(pool, move |fb, pool| {
                clear_in(fb, &clear, Some(pool));
                None
            }),
            None => {
                self.wait();
                clear_in(self.fb_here(), &clear, None);
            }
        }
    }

    /// Whether this framebuffer has had enough triangles that the queue thread
    /// pays: a small program (one small frame, then exit) never starts it.
    fn warm(&self) -> bool {
        self.submitted >= self.async_after
    }

    /// Whether the lit batch about to be queued as a mesh is to leave its
    /// lighting to whoever draws its bin (`TriangleBin::light_later`): under
    /// [`LightLaterMode::Balance`] a share of the batches, once the queue
    /// thread runs. The share follows the queue thread's load, from how many
    /// bins are still in flight whenever one is handed on
    /// (`FrameSlot::balance_lighting`). Decides who computes the colours,
    /// never what they are.
    pub fn lights_later(&mut self) -> bool {
        match self.light_mode {
            LightLaterMode::Always => true,
            LightLaterMode::Never => false,
            LightLaterMode::Balance => {
                if self.light_share == 0 || !self.warm() {
                    return false;
                }
                self.light_count += self.light_share;
                if self.light_count >= LIGHT_SHARE_STEPS {
                    self.light_count -= LIGHT_SHARE_STEPS;
                    true
                } else {
                    false
                }
            }
        }
    }

    /// Adjusts the share of lighting left to the queue thread as a bin is
    /// handed to it: the queue thread had run out of work (no job in flight)
    /// — more; a backlog of two or more — less. One bin in flight keeps
    /// both threads busy. The first bin after the framebuffer was read says
    /// nothing (everything was waited for).
    fn balance_lighting(&mut self) {
        if std::mem::take(&mut self.drained) {
            return;
        }
        let busy = if self.idle() { 0 } else { self.in_flight };
        if busy == 0 {
            self.light_share = (self.light_share + 1).min(LIGHT_SHARE_STEPS);
        } else if busy >= 2 {
            self.light_share = self.light_share.saturating_sub(1);
        }
    }

    /// Draws `bin` on a worker while the caller goes on; on one thread (or
    /// without a pool) draws it at once.
    fn submit(&mut self, mut bin: TriangleBin<'static>) {
        self.large = None;
        let warm = self.warm();
        self.submitted = self.submitted.saturating_add(bin.seen() as u64);
        match warm.then(worker_pool).flatten() {
            Some(pool) => {
                self.balance_lighting();
                self.spawn(pool, move |fb, pool| {
                    bin.flush_in(fb, Some(pool));
                    Some(bin)
                })
            }
            None => self.draw_here(bin, self.warm(), None),
        }
    }

    /// Runs `job` on the framebuffer on the queue thread, after the jobs sent
    /// before it (first waiting for one of them if [`MAX_IN_FLIGHT`] are).
    fn spawn<F>(&mut self, pool: Arc<ThreadPool>, job: F)
    where
        F: FnOnce(&mut Framebuffer, &Arc<ThreadPool>) -> Done + Send + 'static,
    {
        while self.in_flight >= MAX_IN_FLIGHT {
            self.wait_one();
        }
        let report = Report {
            fb: Some(self.fb.clone()),
            bin: None,
            tx: self.done_tx.clone(),
        };
        let run: pool::Job = Box::new(move || report.run(|fb| job(fb, &pool)));
        self.in_flight += 1;
        // The queue's own thread, not a pool worker: an idle pool worker would
        // spin for work beside the calling thread. Without it, run here.
        if let Err(run) = pool::send_job(run) {
            run();
        }
    }

    /// Draws `bin` on the calling thread (with the pool for large bins when
    /// `warm`, the slot having had enough triangles with this one), then
    /// `then` as for [`TriangleBin::flush_then`].
    fn draw_here(&mut self, mut bin: TriangleBin<'static>, warm: bool, then: Option<RowsDone>) {
        self.wait();
        let fb = self.fb_here();
        // No pool (no threads started) before the slot is warm.
        if warm {
            bin.flush_then(fb, then);
        } else {
            bin.flush_in_then(fb, None, then);
        }
        self.keep(bin);
    }

    /// Takes in one job's report.
    fn done(&mut self, bin: Done) {
        self.in_flight -= 1;
        if let Some(bin) = bin {
            self.keep(bin);
        }
    }

    /// Whether no job is in flight (taking in the reports of those that are
    /// over).
    fn idle(&mut self) -> bool {
        while self.in_flight > 0 {
            match self.done_rx.try_recv() {
                Ok(bin) => self.done(bin),
                Err(TryRecvError::Empty) => return false,
                // The slot holds a sender: never disconnected.
                Err(TryRecvError::Disconnected) => self.in_flight = 0,
            }
        }
        true
    }

    /// Waits until one more job in flight is over (polling for
    /// [`WAIT_SPIN`] before sleeping).
    fn wait_one(&mut self) {
        if self.in_flight == 0 {
            return;
        }
        match pool::spin_recv(&self.done_rx, WAIT_SPIN) {
            Ok(bin) => self.done(bin),
            // The slot holds a sender: never disconnected.
            Err(_) => self.in_flight = 0,
        }
    }

    /// Waits until every job in flight is over: the framebuffer is then the
    /// slot's alone.
    fn wait(&mut self) {
        while self.in_flight > 0 {
            self.wait_one();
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
            .field("in_flight", &self.in_flight)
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
        let (ops, clip) = depth_tested(w, h);
        (triangles(n, w as f32, h as f32), ops, clip)
    }

    /// A `GL_LESS` depth test, clipped to a `w` x `h` framebuffer.
    fn depth_tested(w: i32, h: i32) -> (FragmentOps, Rect) {
        let clip = Rect {
            x0: 0,
            y0: 0,
            x1: w,
            y1: h,
        };
        (FragmentOps::simple(Some(CompareFunc::Less)), clip)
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
                snapshot = want.color.to_vec();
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
        let (_, ops, clip) = scene(w, h, 0);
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
        let apply = |fb: &mut Framebuffer, c: &Clear| {
            if let Some((v, m)) = c.color {
                fb.clear_color(c.rect, v, m);
            }
            if let Some(d) = c.depth {
                fb.clear_depth(c.rect, d);
            }
        };
        // Small triangles (bins drawn whole) and large ones (in bands, which
        // each clear their rows before drawing them, and deferred).
        for (n, size) in [(9000, 0.0), (4000, 120.0)] {
            let tris = random_triangles(n, w as f32, h as f32, 99, |i| match size {
                0.0 if i % 97 == 0 => 300.0,
                0.0 => 5.0,
                s => s,
            });
            // Per chunk of 2500 triangles: a clear, the second chunk's followed
            // by an empty bin and a second clear; a last clear before the read.
            let mut want = Framebuffer::new(w, h, 24);
            for (k, chunk) in tris.chunks(2500).enumerate() {
                apply(&mut want, &clears[k % 4]);
                if k == 1 {
                    apply(&mut want, &clears[3]);
                }
                for t in chunk {
                    draw_now(&mut want, &ops, clip, t);
                }
            }
            apply(&mut want, &clears[2]);
            for threads in [1, 2, 3] {
                pool::set_thread_count(Some(threads));
                let mut slot = FrameSlot::new(w, h, 24);
                slot.async_after = 0;
                for (k, chunk) in tris.chunks(2500).enumerate() {
                    slot.clear(clears[k % 4]);
                    if k == 1 {
                        let empty = slot.bin(ops, clip);
                        slot.queue(empty);
                        slot.clear(clears[3]);
                    }
                    for part in chunk.chunks(1000) {
                        let mut bin = slot.bin(ops, clip);
                        for t in part {
                            bin.push([&t[0], &t[1], &t[2]], Shading::Smooth, None);
                        }
                        slot.queue(bin);
                    }
                }
                slot.clear(clears[2]);
                let fb = slot.get();
                let same = (fb.color == want.color, fb.depth == want.depth);
                assert_eq!(
                    same,
                    (true, true),
                    "colour, depth: size {size}, {threads} threads"
                );
            }
        }
        pool::set_thread_count(None);
    }

    /// Queues the smooth-shaded triangles `part` in one bin of `slot`.
    fn queue(slot: &mut FrameSlot, ops: FragmentOps, clip: Rect, part: &[[WinVertex; 3]]) {
        let mut bin = slot.bin(ops, clip);
        for t in part {
            bin.push([&t[0], &t[1], &t[2]], Shading::Smooth, None);
        }
        slot.queue(bin);
    }

    /// Sends its message when dropped (also when a test fails).
    struct Release(Option<std::sync::mpsc::Sender<()>>);

    impl Drop for Release {
        fn drop(&mut self) {
            if let Some(tx) = self.0.take() {
                let _ = tx.send(());
            }
        }
    }

    /// With the queue thread held up, [`MAX_IN_FLIGHT`] bins of small triangles
    /// pile up in flight without the caller waiting; reading the framebuffer
    /// then (while they have not even started) waits for all of them and sees
    /// exactly the triangles queued so far, and the frame goes on to the bytes
    /// of drawing every triangle at once.
    #[test]
    fn several_bins_in_flight_then_a_read_back_draw_the_same_bytes() {
        let (w, h) = (96, 80);
        let n = SUBMIT_TRIANGLES;
        let total = (MAX_IN_FLIGHT + 3) * n;
        let mid = MAX_IN_FLIGHT * n + n / 3;
        // Small, heavily overlapping triangles: every pixel sees many, in order.
        let tris = random_triangles(total, w as f32, h as f32, 5, |_| 8.0);
        let (ops, clip) = depth_tested(w, h);
        let mut want = Framebuffer::new(w, h, 16);
        want.clear_depth(want.bounds(), 1.0);
        let mut snapshot = (Vec::new(), Vec::new());
        for (i, t) in tris.iter().enumerate() {
            if i == mid {
                snapshot = (want.color.to_vec(), want.depth.clone());
            }
            draw_now(&mut want, &ops, clip, t);
        }
        pool::set_thread_count(Some(2));
        let mut slot = FrameSlot::new(w, h, 16);
        slot.async_after = 0;
        let b = slot.bounds();
        slot.get().clear_depth(b, 1.0);
        let record = |slot: &mut FrameSlot, part: &[[WinVertex; 3]]| queue(slot, ops, clip, part);
        let (tx, hold) = channel::<()>();
        let release = Release(Some(tx));
        let stall: pool::Job = Box::new(move || {
            let _ = hold.recv();
        });
        assert!(pool::send_job(stall).is_ok(), "no queue thread");
        for part in tris[..MAX_IN_FLIGHT * n].chunks(n) {
            record(&mut slot, part);
        }
        assert_eq!(slot.in_flight, MAX_IN_FLIGHT, "bins in flight");
        record(&mut slot, &tris[MAX_IN_FLIGHT * n..mid]);
        assert_eq!(slot.in_flight, MAX_IN_FLIGHT);
        assert!(slot.queued.is_some());
        // The queue thread goes on a little later, while the caller waits.
        let later = std::thread::spawn(move || {
            std::thread::sleep(std::time::Duration::from_millis(30));
            drop(release);
        });
        let fb = slot.get();
        assert!(fb.color == snapshot.0, "colour mid-frame");
        assert!(fb.depth == snapshot.1, "depth mid-frame");
        assert_eq!(slot.in_flight, 0);
        later.join().unwrap();
        // Batches of odd sizes, so that bins are cut anywhere.
        for part in tris[mid..].chunks(n / 2 + 7) {
            record(&mut slot, part);
        }
        let fb = slot.get();
        assert!(fb.color == want.color, "colour");
        assert!(fb.depth == want.depth, "depth");
        pool::set_thread_count(None);
    }

    /// The share of lit batches left to the queue thread grows by one step
    /// each time a bin is handed on with nothing in flight (the queue thread
    /// ran dry), up to all of them; it falls by one when two are still in
    /// flight; [`FrameSlot::lights_later`] spreads it over the batches. A
    /// frame's first bin after the framebuffer is read changes nothing.
    #[test]
    fn the_lighting_share_follows_the_queue_threads_load() {
        let (w, h) = (96, 80);
        let n = SUBMIT_TRIANGLES;
        let steps = LIGHT_SHARE_STEPS as usize;
        let tris = random_triangles((steps + 7) * n, w as f32, h as f32, 9, |_| 8.0);
        let (ops, clip) = depth_tested(w, h);
        let record = |slot: &mut FrameSlot, part: &[[WinVertex; 3]]| queue(slot, ops, clip, part);
        let share_of = |slot: &mut FrameSlot| (0..steps).filter(|_| slot.lights_later()).count();
        pool::set_thread_count(Some(2));
        let mut slot = FrameSlot::new(w, h, 16);
        slot.async_after = 0;
        assert_eq!(share_of(&mut slot), 0, "a new slot lights at once");
        let mut parts = tris.chunks(n);
        // Each bin drawn before the next is handed on: the share grows.
        for k in 1..=steps + 2 {
            record(&mut slot, parts.next().unwrap());
            slot.wait();
            assert_eq!(slot.light_share as usize, k.min(steps), "bin {k}");
        }
        assert_eq!(share_of(&mut slot), steps);
        // Held up, the queue thread has one bin, then two in flight.
        let (tx, hold) = channel::<()>();
        let release = Release(Some(tx));
        let stall: pool::Job = Box::new(move || {
            let _ = hold.recv();
        });
        assert!(pool::send_job(stall).is_ok(), "no queue thread");
        for want in [steps, steps, steps - 1] {
            record(&mut slot, parts.next().unwrap());
            assert_eq!(slot.light_share as usize, want);
        }
        drop(release);
        slot.wait();
        assert_eq!(share_of(&mut slot), steps - 1);
        // After a read back the first bin says nothing, the next one does.
        slot.get();
        record(&mut slot, parts.next().unwrap());
        assert_eq!(slot.light_share as usize, steps - 1, "after a read back");
        slot.wait();
        record(&mut slot, parts.next().unwrap());
        assert_eq!(slot.light_share as usize, steps);
        // Under the other modes the share does not matter.
        slot.light_mode = LightLaterMode::Never;
        assert_eq!(share_of(&mut slot), 0);
        slot.light_mode = LightLaterMode::Always;
        assert_eq!(share_of(&mut slot), steps);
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
                    slot.in_flight == 0,
                    "handed on after {} triangles",
                    (k + 1) * 500
                );
            }
            went_async |= slot.in_flight > 0;
        }
        assert!(went_async, "never used the queue thread");
        let fb = slot.get();
        assert!(fb.color == want.color && fb.depth == want.depth);
        pool::set_thread_count(None);
    }
}
