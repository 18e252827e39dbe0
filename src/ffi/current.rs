//! The thread's current context and the wrapper every GL entry point runs in.
//!
//! A context is current on at most one thread at a time (OSMesaMakeCurrent), so a
//! thread-local pointer is enough: two threads with two contexts never share state.
//! While only one thread has a current context, a process-wide slot tagged with
//! that thread's identity answers first, sparing the thread-local lookup.
//! The wrapper does what every entry point must: nothing without a current context,
//! `GL_INVALID_OPERATION` between `glBegin`/`glEnd` for commands not allowed there,
//! recording (and with `GL_LITE_DEBUG` printing) errors, and catching panics.

use super::osmesa::OsContext;
use crate::core::{Context, GlError};
use std::cell::Cell;
use std::panic::{catch_unwind, AssertUnwindSafe};
use std::sync::OnceLock;

thread_local! {
    static CURRENT: Cell<*mut OsContext> = const { Cell::new(std::ptr::null_mut()) };
}

/// The current context of the calling thread.
///
/// A `cdylib` reaches its thread-locals through `__tls_get_addr` (general-dynamic
/// TLS), a call of about a dozen instructions on every entry point; the
/// [`sole`] slot answers without it while a single thread has a current context.
#[inline(always)]
pub(crate) fn current_ptr() -> *mut OsContext {
    let p = sole::get();
    if !p.is_null() {
        return p;
    }
    CURRENT.with(|c| c.get())
}

/// Makes `p` (or nothing, for null) the calling thread's current context.
pub(crate) fn set_current(p: *mut OsContext) {
    CURRENT.with(|c| c.set(p));
    sole::publish(p);
}

/// A process-wide copy of the current context, valid while exactly one thread
/// has one: it names that thread by its thread pointer, so every other thread
/// (with a context of its own or none) takes the thread-local path.
#[cfg(all(
    target_arch = "x86_64",
    any(target_os = "linux", target_os = "android")
))]
mod sole {
    use super::OsContext;
    use std::sync::atomic::{AtomicPtr, AtomicUsize, Ordering};
    use std::sync::Mutex;

    /// The thread pointer of the only thread with a current context, or 0.
    static OWNER: AtomicUsize = AtomicUsize::new(0);
    /// Its context while `OWNER` is set (null otherwise).
    static CONTEXT: AtomicPtr<OsContext> = AtomicPtr::new(std::ptr::null_mut());
    /// Every thread with a current context: (thread pointer, context).
    static HOLDERS: Mutex<Vec<(usize, usize)>> = Mutex::new(Vec::new());

    /// Takes the thread out of `HOLDERS` when it exits with a context still
    /// current, so that a later thread reusing its thread pointer is not taken
    /// for it.
    struct ExitGuard;

    impl Drop for ExitGuard {
        fn drop(&mut self) {
            publish(std::ptr::null_mut());
        }
    }

    thread_local! {
        static EXIT: ExitGuard = const { ExitGuard };
    }

    /// The calling thread's thread pointer: unique among live threads.
    #[inline(always)]
    fn thread_pointer() -> usize {
        let tp: usize;
        // SAFETY: the x86-64 ELF TLS ABI makes the word at %fs:0 the thread
        // pointer itself, on every thread; the load has no side effects.
        unsafe {
            std::arch::asm!(
                "mov {}, qword ptr fs:[0]",
                out(reg) tp,
                options(nostack, readonly, preserves_flags, pure)
            )
        };
        tp
    }

    /// The current context if the calling thread is the only one with one, else null.
    #[inline(always)]
    pub(super) fn get() -> *mut OsContext {
        // Only the owner's own context is ever published with its thread
        // pointer, and while it holds that context no other thread's context
        // can be published; a racing change can only clear the slot (then null
        // is read and the thread-local answers). The acquire load (a plain load
        // on x86-64) pairs with the release store of the owner.
        if OWNER.load(Ordering::Acquire) == thread_pointer() {
            CONTEXT.load(Ordering::Relaxed)
        } else {
            std::ptr::null_mut()
        }
    }

    /// Records that the calling thread's current context is now `p`.
    pub(super) fn publish(p: *mut OsContext) {
        let tp = thread_pointer();
        if !p.is_null() {
            // Registers the exit guard's destructor (ignored while the thread exits).
            let _ = EXIT.try_with(|_| ());
        }
        let mut holders = HOLDERS.lock().unwrap_or_else(|e| e.into_inner());
        holders.retain(|h| h.0 != tp);
        if !p.is_null() {
            holders.push((tp, p as usize));
        }
        // Clear before changing, publish the context before its owner.
        OWNER.store(0, Ordering::Relaxed);
        CONTEXT.store(std::ptr::null_mut(), Ordering::Relaxed);
        if let [(owner, ctx)] = holders[..] {
            CONTEXT.store(ctx as *mut OsContext, Ordering::Relaxed);
            OWNER.store(owner, Ordering::Release);
        }
    }
}

/// Elsewhere the thread-local alone names the current context.
#[cfg(not(all(
    target_arch = "x86_64",
    any(target_os = "linux", target_os = "android")
)))]
mod sole {
    use super::OsContext;

    #[inline(always)]
    pub(super) fn get() -> *mut OsContext {
        std::ptr::null_mut()
    }

    pub(super) fn publish(_: *mut OsContext) {}
}

fn debug_enabled() -> bool {
    static DEBUG: OnceLock<bool> = OnceLock::new();
    *DEBUG.get_or_init(|| {
        std::env::var_os("GL_LITE_DEBUG").is_some_and(|v| !v.is_empty() && v != "0")
    })
}

/// Records `e` on `ctx`, printing it with `name` when `GL_LITE_DEBUG` is set.
pub(crate) fn raise(ctx: &mut Context, name: &str, e: GlError) {
    if debug_enabled() {
        eprintln!("gl_lite: {} in {}", e.name(), name);
    }
    ctx.record_error(e);
}

/// Runs `f` on the current OSMesa context (binding information included).
pub(crate) fn with_os<R: Default>(
    name: &str,
    f: impl FnOnce(&mut OsContext) -> Result<R, GlError>,
) -> R {
    let p = current_ptr();
    if p.is_null() {
        return R::default();
    }
    // SAFETY: a non-null current pointer came from Box::into_raw in OSMesaCreateContext*
    // and is cleared on this thread before the box is freed in OSMesaDestroyContext; a
    // context is current on one thread only, so this is the only live reference.
    guarded(unsafe { &mut *p }, name, f)
}

/// The body of [`with_os`] once the current context is known: runs `f` under the
/// panic guard and records the error it returns.
#[inline]
fn guarded<R: Default>(
    os: &mut OsContext,
    name: &str,
    f: impl FnOnce(&mut OsContext) -> Result<R, GlError>,
) -> R {
    match catch_unwind(AssertUnwindSafe(|| f(os))) {
        Ok(Ok(r)) => r,
        Ok(Err(e)) => {
            raise(&mut os.gl, name, e);
            R::default()
        }
        Err(_) => {
            eprintln!("gl_lite: internal error in {name}; the call was ignored");
            R::default()
        }
    }
}

/// Runs `f` on the current GL context. Allowed between `glBegin` and `glEnd`.
#[inline]
pub(crate) fn with_ctx<R: Default>(
    name: &str,
    f: impl FnOnce(&mut Context) -> Result<R, GlError>,
) -> R {
    with_os(name, |os| f(&mut os.gl))
}

/// The immediate-mode fast path (section 2.7: the attribute and vertex calls made
/// between `glBegin` and `glEnd`, hundreds of thousands a frame): one current
/// context lookup, then `fast`, which handles the call and returns true when it
/// can do so without any error or panic possible (it only stores values and
/// appends to the batch below its chunk size). False means the caller runs the
/// full command (through [`with_ctx`], from a function of its own kept out of
/// line, so that this path stays small). With no current context the call does
/// nothing and true is returned.
#[inline(always)]
pub(crate) fn try_fast(fast: impl FnOnce(&mut Context) -> bool) -> bool {
    let p = current_ptr();
    if p.is_null() {
        return true;
    }
    // SAFETY: as in `with_os`: a non-null current pointer is a live boxed context,
    // current on this thread only, so this is the only live reference.
    let os = unsafe { &mut *p };
    fast(&mut os.gl)
}

/// Runs `f` on the current GL context; `GL_INVALID_OPERATION` between `glBegin` and `glEnd`.
#[inline]
pub(crate) fn outside<R: Default>(
    name: &str,
    f: impl FnOnce(&mut Context) -> Result<R, GlError>,
) -> R {
    with_os(name, |os| {
        if os.gl.in_begin_end() {
            return Err(GlError::InvalidOperation);
        }
        f(&mut os.gl)
    })
}

/// Runs a state-changing command on the current context, or compiles it into the
/// display list being defined (section 5.4); `GL_INVALID_OPERATION` between
/// `glBegin` and `glEnd`. Its arguments are decoded already, so `f` owns them.
#[inline]
pub(crate) fn command(
    name: &str,
    f: impl Fn(&mut Context) -> Result<(), GlError> + Send + 'static,
) {
    with_os(name, |os| {
        if os.gl.in_begin_end() {
            return Err(GlError::InvalidOperation);
        }
        os.gl.submit(f)
    })
}

/// Reads `n` values from a C array, or `None` for a null pointer.
///
/// # Safety
/// `p` must be null or point to at least `n` readable values.
#[inline]
pub(crate) unsafe fn read_array<T: Copy, const N: usize>(p: *const T) -> Option<[T; N]> {
    if p.is_null() {
        return None;
    }
    // SAFETY: the caller guarantees N readable values behind a non-null p.
    Some(unsafe { std::ptr::read_unaligned(p as *const [T; N]) })
}
