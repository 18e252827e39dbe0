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
use std::sync::{Arc, Mutex, OnceLock};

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

/// The pool of `n` (at least 2) worker threads, created on first use; `None` if
/// the threads cannot be created (then drawing stays on the calling thread).
/// A child process made by `fork` has none of its parent's threads, so it makes
/// its own pools (the parent's are left alone, never waited for).
pub fn pool(n: usize) -> Option<Arc<rayon::ThreadPool>> {
    static POOLS: Mutex<Pools> = Mutex::new((0, Vec::new()));
    // A panic elsewhere while the lock was held leaves the list itself intact.
    let mut guard = POOLS.lock().unwrap_or_else(|e| e.into_inner());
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

/// A unit of work for [`queue_thread`].
pub type Job = Box<dyn FnOnce() + Send>;

/// The thread that draws the frames' queued triangles (`raster/frame.rs`),
/// one job after another in the order sent; created on first use (again in a
/// child made by `fork`, which has none of its parent's threads). `None` if it
/// cannot be created.
pub fn queue_thread() -> Option<std::sync::mpsc::Sender<Job>> {
    static QUEUE: Mutex<Option<(u32, std::sync::mpsc::Sender<Job>)>> = Mutex::new(None);
    let mut guard = QUEUE.lock().unwrap_or_else(|e| e.into_inner());
    let me = std::process::id();
    if let Some((pid, tx)) = &*guard {
        if *pid == me {
            return Some(tx.clone());
        }
    }
    let (tx, rx) = std::sync::mpsc::channel::<Job>();
    std::thread::Builder::new()
        .name("gl_lite-queue".into())
        .spawn(move || {
            for job in rx {
                job();
            }
        })
        .ok()?;
    *guard = Some((me, tx.clone()));
    Some(tx)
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
    fn pools_are_created_once_per_count() {
        let a = pool(2).unwrap();
        let b = pool(2).unwrap();
        assert!(Arc::ptr_eq(&a, &b));
        assert_eq!(a.current_num_threads(), 2);
        assert_eq!(pool(3).unwrap().current_num_threads(), 3);
    }
}
