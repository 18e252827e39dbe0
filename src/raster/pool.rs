//! The persistent worker pool that rasterizes screen bands on all cores (see
//! [`super::bin`]).
//!
//! The number of threads comes from the environment variable `GL_LITE_THREADS`,
//! read once per process: a positive integer (at most [`MAX_THREADS`]); unset,
//! `0` or anything else means the machine's available parallelism, capped at
//! [`DEFAULT_MAX_THREADS`]. With 1 no worker thread is ever created and everything
//! is drawn on the calling thread. The pool for a given count is created on first
//! use and lives for the rest of the process. Output bytes do not depend on the
//! count: every pixel is written by one worker, in primitive order.

use std::cell::Cell;
use std::sync::mpsc::{Receiver, RecvError, Sender, TryRecvError};
use std::sync::{Arc, Mutex, MutexGuard, OnceLock};
use std::time::{Duration, Instant};

/// Largest thread count honoured (from the environment or [`set_thread_count`]).
pub const MAX_THREADS: usize = 64;
/// Largest default (when `GL_LITE_THREADS` does not set the count).
pub const DEFAULT_MAX_THREADS: usize = 8;

thread_local! {
    /// A per-thread override of the count (tests).
    static OVERRIDE: Cell<Option<usize>> = const { Cell::new(None) };
}

/// Parses a `GL_LITE_THREADS` value: `Some(n)` for a positive count (capped at
/// [`MAX_THREADS`]), `None` for the default.
pub fn parse_threads(value: &str) -> Option<usize> {
    match value.trim().parse::<usize>() {
        Ok(n) if n > 0 => Some(n.min(MAX_THREADS)),
        _ => None,
    }
}

/// The process-wide count: `GL_LITE_THREADS`, or the default.
fn process_threads() -> usize {
    static COUNT: OnceLock<usize> = OnceLock::new();
    *COUNT.get_or_init(|| {
        std::env::var("GL_LITE_THREADS")
            .ok()
            .and_then(|v| parse_threads(&v))
            .unwrap_or_else(|| {
                std::thread::available_parallelism()
                    .map_or(1, |n| n.get())
                    .min(DEFAULT_MAX_THREADS)
            })
    })
}

/// Sets the number of rasterizer threads used by rendering on the calling thread
/// (`None`: back to the process-wide count). For tests and benchmarks; a count
/// of 0 means 1, larger than [`MAX_THREADS`] means [`MAX_THREADS`].
pub fn set_thread_count(n: Option<usize>) {
    OVERRIDE.with(|o| o.set(n.map(|n| n.clamp(1, MAX_THREADS))));
}

/// The number of rasterizer threads rendering on the calling thread uses.
pub fn thread_count() -> usize {
    OVERRIDE.with(|o| o.get()).unwrap_or_else(process_threads)
}

/// The pools made so far, with the process they were made in.
type Pools = (u32, Vec<(usize, Arc<rayon::ThreadPool>)>);
static POOLS: Mutex<Pools> = Mutex::new((0, Vec::new()));

/// The pool of `n` (at least 2) worker threads, created on first use; `None` if
/// the threads cannot be created (then drawing stays on the calling thread).
/// A child process made by `fork` has none of its parent's threads, so it makes
/// its own pools (the parent's are left alone, never waited for).
pub fn pool(n: usize) -> Option<Arc<rayon::ThreadPool>> {
    let mut guard = lock(&POOLS);
    let (pid, pools) = &mut *guard;
    let me = std::process::id();
    if *pid != me {
        std::mem::forget(std::mem::take(pools));
        *pid = me;
    }
    if let Some((_, p)) = pools.iter().find(|(k, _)| *k == n) {
        return Some(p.clone());
    }
    let p = rayon::ThreadPoolBuilder::new()
        .num_threads(n)
        .thread_name(|i| format!("gl_lite-raster-{i}"))
        .build()
        .ok()?;
    let p = Arc::new(p);
    pools.push((n, p.clone()));
    Some(p)
}

/// A unit of work for the queue thread ([`send_job`]).
pub type Job = Box<dyn FnOnce() + Send>;

/// How long the queue thread polls for the next job before it sleeps. Waking a
/// sleeping thread costs the sender about 15 microseconds on a virtual machine
/// (a system call and an interrupt to an idle virtual CPU), paid by the calling
/// thread, which in a vertex-bound frame is the busier one. There the next bin
/// comes every 0.2 ms or so (scene a: about 96 bins in 18 ms, each drawn in
/// about 0.1 ms), so the poll outlasts the gap: 300 against 50 microseconds made
/// scene a's frame about 3.5 % shorter, the others unchanged. The polling yields
/// the processor between rounds, and ends 0.3 ms after the last job.
pub const QUEUE_SPIN: Duration = Duration::from_micros(300);

/// Held while a job is sent, and by [`fork_prepare`] from the moment the queue
/// is idle until the fork is over, so that no job starts in between.
static GATE: Mutex<()> = Mutex::new(());

thread_local! {
    /// The gate (and pool list) [`fork_prepare`] holds through a `fork`, on the
    /// forking thread, until [`fork_done`] (in the parent and in the child).
    static FORK_HELD: std::cell::RefCell<Option<ForkHeld>> = const { std::cell::RefCell::new(None) };
}

type ForkHeld = (MutexGuard<'static, ()>, MutexGuard<'static, Pools>);

fn lock<T>(m: &'static Mutex<T>) -> MutexGuard<'static, T> {
    // A panic elsewhere while a lock was held leaves the data itself intact.
    m.lock().unwrap_or_else(|e| e.into_inner())
}

/// The next message on `rx`: polled for up to `spin` (cheap when it comes
/// soon: the sender makes no system call to wake a sleeper), then waited for
/// asleep. The polling yields the processor between rounds.
pub fn spin_recv<T>(rx: &Receiver<T>, spin: Duration) -> Result<T, RecvError> {
    let start = Instant::now();
    loop {
        // A few dozen polls between clock reads.
        for _ in 0..32 {
            match rx.try_recv() {
                Ok(v) => return Ok(v),
                Err(TryRecvError::Disconnected) => return Err(RecvError),
                Err(TryRecvError::Empty) => std::hint::spin_loop(),
            }
        }
        // Anything else ready to run on this processor goes first: on a busy
        // machine that may be the thread this one is waiting for.
        std::thread::yield_now();
        if start.elapsed() >= spin {
            return rx.recv();
        }
    }
}

/// Runs `job` on the thread that draws the frames' queued triangles
/// (`raster/frame.rs`), after every job sent before it. The thread is created
/// on first use (again in a child made by `fork`, which has none of its
/// parent's threads). Gives the job back if there is no such thread.
pub fn send_job(job: Job) -> Result<(), Job> {
    let _gate = lock(&GATE);
    let Some(queue) = queue_thread(true) else {
        return Err(job);
    };
    queue
        .send(job)
        .map_err(|std::sync::mpsc::SendError(job)| job)
}

/// The queue thread's sender, the thread created if `start` and there is none
/// in this process yet; `None` if there is none.
fn queue_thread(start: bool) -> Option<Sender<Job>> {
    static QUEUE: Mutex<Option<(u32, Sender<Job>)>> = Mutex::new(None);
    let mut guard = lock(&QUEUE);
    let me = std::process::id();
    if let Some((pid, tx)) = &*guard {
        if *pid == me {
            return Some(tx.clone());
        }
    }
    if !start {
        return None;
    }
    let (tx, rx) = std::sync::mpsc::channel::<Job>();
    std::thread::Builder::new()
        .name("gl_lite-queue".into())
        .spawn(move || {
            // Ends when every sender is gone (or a job panics).
            while let Ok(job) = spin_recv(&rx, QUEUE_SPIN) {
                job();
            }
        })
        .ok()?;
    *guard = Some((me, tx.clone()));
    Some(tx)
}

/// Before `fork` (a `pthread_atfork` prepare handler, registered by the C
/// boundary): waits until the queue thread has finished every job sent (jobs
/// run in order, so until a last, empty one has run), and keeps new jobs and
/// pool creation out until [`fork_done`]. A job's results are then in the
/// memory the child inherits, so a child that goes on rendering in a context
/// finds its framebuffer there instead of waiting for a thread it does not
/// have.
pub fn fork_prepare() {
    let gate = lock(&GATE);
    if let Some(queue) = queue_thread(false) {
        let (tx, rx) = std::sync::mpsc::channel::<()>();
        let last: Job = Box::new(move || {
            let _ = tx.send(());
        });
        // A queue thread that is gone (a job panicked) drops the job unrun,
        // and with it the sender: `recv` returns then too.
        if queue.send(last).is_ok() {
            let _ = rx.recv();
        }
    }
    let pools = lock(&POOLS);
    FORK_HELD.with(|h| *h.borrow_mut() = Some((gate, pools)));
}

/// After `fork`, in the parent and in the child: lets jobs through again.
pub fn fork_done() {
    // Dropped outside the borrow: the guards only unlock.
    let held = FORK_HELD.with(|h| h.borrow_mut().take());
    drop(held);
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn thread_counts_parse_and_clamp() {
        assert_eq!(parse_threads("2"), Some(2));
        assert_eq!(parse_threads(" 7 "), Some(7));
        assert_eq!(parse_threads("1"), Some(1));
        assert_eq!(parse_threads("100000"), Some(MAX_THREADS));
        for bad in ["0", "", "-3", "two", "2.5", "99999999999999999999999"] {
            assert_eq!(parse_threads(bad), None, "{bad:?}");
        }
    }

    #[test]
    fn override_is_per_thread_and_clamped() {
        set_thread_count(Some(3));
        assert_eq!(thread_count(), 3);
        std::thread::spawn(|| assert_eq!(thread_count(), process_threads()))
            .join()
            .unwrap();
        set_thread_count(Some(0));
        assert_eq!(thread_count(), 1);
        set_thread_count(Some(1 << 20));
        assert_eq!(thread_count(), MAX_THREADS);
        set_thread_count(None);
        assert_eq!(thread_count(), process_threads());
    }

    #[test]
    fn spin_recv_takes_messages_sent_before_during_and_after_the_spin() {
        let (tx, rx) = std::sync::mpsc::channel();
        tx.send(1).unwrap();
        assert_eq!(spin_recv(&rx, Duration::ZERO), Ok(1));
        let late = std::thread::spawn(move || {
            std::thread::sleep(Duration::from_millis(30));
            tx.send(2).unwrap();
            std::thread::sleep(Duration::from_millis(30));
            tx.send(3).unwrap();
        });
        // 2 comes after the spin, while asleep; 3 during a long spin.
        assert_eq!(spin_recv(&rx, Duration::from_micros(50)), Ok(2));
        assert_eq!(spin_recv(&rx, Duration::from_secs(5)), Ok(3));
        late.join().unwrap();
        // Every sender gone.
        assert_eq!(spin_recv(&rx, Duration::from_micros(50)), Err(RecvError));
    }

    #[test]
    fn jobs_run_in_order_and_fork_prepare_waits_for_them() {
        let (tx, rx) = std::sync::mpsc::channel();
        for i in 0..50 {
            let tx = tx.clone();
            let job: Job = Box::new(move || {
                std::thread::sleep(Duration::from_micros(200));
                tx.send(i).unwrap();
            });
            if let Err(job) = send_job(job) {
                job();
            }
        }
        fork_prepare();
        // Every job is over (all sent) before fork_prepare returns.
        let got: Vec<i32> = rx.try_iter().collect();
        fork_done();
        assert_eq!(got, (0..50).collect::<Vec<_>>());
    }

    #[test]
    fn pools_are_created_once_per_count() {
        let a = pool(2).unwrap();
        let b = pool(2).unwrap();
        assert!(Arc::ptr_eq(&a, &b));
        assert_eq!(a.current_num_threads(), 2);
        assert_eq!(pool(3).unwrap().current_num_threads(), 3);
    }
}
