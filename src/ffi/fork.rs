//! `fork` while frames are drawn on the queue thread (`raster/pool.rs`).
//!
//! A child made by `fork` has only the thread that forked. If a bin of a
//! context's triangles were being drawn by the parent's queue thread at that
//! moment, a child that went on rendering in that context would wait for a
//! thread it does not have. The handlers registered here make `fork` first wait
//! until the queue is idle (its results are then in the memory the child
//! inherits) and hold new jobs back until the fork is over.

use std::sync::Once;

extern "C" fn prepare() {
    crate::raster::pool::fork_prepare();
}

extern "C" fn after() {
    crate::raster::pool::fork_done();
}

/// Registers the handlers, once per process (a child inherits them).
pub fn register() {
    static ONCE: Once = Once::new();
    ONCE.call_once(|| {
        // SAFETY: the handlers are plain `extern "C"` functions that take no
        // arguments, never unwind and live for the whole process.
        let rc = unsafe { libc::pthread_atfork(Some(prepare), Some(after), Some(after)) };
        if rc != 0 {
            eprintln!("gl_lite: pthread_atfork failed ({rc}); fork while drawing is not safe");
        }
    });
}
