//! The render target every stability test draws into: an OSMesa RGBA context with
//! 24 depth bits bound to a client buffer that has guard bytes before and after
//! it, so that any write outside the image is caught (checked at every
//! [`Target::finish`] and when the target is dropped).

use gl_lite::ffi::enums::*;
use gl_lite::ffi::gl::*;
use gl_lite::ffi::osmesa::*;
use std::sync::{Mutex, MutexGuard};

/// Guard bytes on each side of the image.
pub const GUARD: usize = 4096;
/// The value the guard bytes hold.
pub const GUARD_FILL: u8 = 0xA7;
/// The standard background key colour (`glClearColor(0.2, 0.0, 0.3, 1.0)` in 8 bits).
pub const BG: [u8; 3] = [51, 0, 76];

/// Tests run one at a time: the memory test reads process-wide figures, and the
/// two-thread test wants the cores to itself.
static SERIAL: Mutex<()> = Mutex::new(());

pub fn serial() -> MutexGuard<'static, ()> {
    SERIAL.lock().unwrap_or_else(|e| e.into_inner())
}

/// An RGBA8 image as OSMesa leaves it: bottom row first.
#[derive(Clone, PartialEq, Eq)]
pub struct Image {
    pub w: i32,
    pub h: i32,
    pub px: Vec<[u8; 4]>,
}

impl std::fmt::Debug for Image {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(
            f,
            "Image {}x{} ({} non-background)",
            self.w,
            self.h,
            self.count_non_bg()
        )
    }
}

impl Image {
    /// Pixel at window position (x, y), y up.
    pub fn at(&self, x: i32, y: i32) -> [u8; 4] {
        self.px[(y * self.w + x) as usize]
    }

    pub fn rgb(&self, x: i32, y: i32) -> [u8; 3] {
        let p = self.at(x, y);
        [p[0], p[1], p[2]]
    }

    pub fn is_bg(&self, x: i32, y: i32) -> bool {
        self.rgb(x, y) == BG
    }

    pub fn count_non_bg(&self) -> usize {
        self.px.iter().filter(|p| p[..3] != BG).count()
    }

    /// Every pixel with its position.
    pub fn pixels(&self) -> impl Iterator<Item = (i32, i32, [u8; 4])> + '_ {
        self.px
            .iter()
            .enumerate()
            .map(|(i, p)| (i as i32 % self.w, i as i32 / self.w, *p))
    }

    /// Largest per-channel difference to `other` (same size).
    pub fn max_diff(&self, other: &Image) -> u8 {
        assert_eq!((self.w, self.h), (other.w, other.h));
        self.px
            .iter()
            .zip(&other.px)
            .flat_map(|(a, b)| (0..4).map(move |c| a[c].abs_diff(b[c])))
            .max()
            .unwrap_or(0)
    }

    /// Panics unless every pixel is the background or within `tol` of one of `allowed`.
    #[track_caller]
    pub fn assert_only(&self, allowed: &[[u8; 3]], tol: u8, what: &str) {
        for (x, y, p) in self.pixels() {
            let rgb = [p[0], p[1], p[2]];
            let ok = rgb == BG
                || allowed
                    .iter()
                    .any(|a| (0..3).all(|c| rgb[c].abs_diff(a[c]) <= tol));
            assert!(
                ok,
                "{what}: pixel ({x}, {y}) = {p:?} is neither background nor one of {allowed:?}"
            );
        }
    }
}

/// An OSMesa context bound to a guarded client buffer.
pub struct Target {
    pub ctx: OSMesaContext,
    /// Guard, image, guard: a leaked boxed slice, freed in `drop`. Kept as a raw
    /// pointer because the library writes through it behind Rust's back.
    mem: *mut u8,
    len: usize,
    pub w: i32,
    pub h: i32,
}

impl Target {
    /// A `w` x `h` target, current, viewport the whole buffer, cleared to the background.
    pub fn new(w: i32, h: i32) -> Target {
        let t = Target::unbound(w, h);
        t.make_current();
        glViewport(0, 0, w, h);
        glClearColor(0.2, 0.0, 0.3, 1.0);
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        assert_eq!(glGetError(), GL_NO_ERROR, "setting up the target");
        t
    }

    /// A context and guarded buffer, not made current.
    pub fn unbound(w: i32, h: i32) -> Target {
        let ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, std::ptr::null_mut());
        assert!(!ctx.is_null(), "OSMesaCreateContextExt failed");
        let len = GUARD + w as usize * h as usize * 4 + GUARD;
        let mem = Box::into_raw(vec![GUARD_FILL; len].into_boxed_slice()) as *mut u8;
        Target {
            ctx,
            mem,
            len,
            w,
            h,
        }
    }

    pub fn buffer_ptr(&self) -> *mut u8 {
        self.mem.wrapping_add(GUARD)
    }

    fn bytes(&self) -> &[u8] {
        // SAFETY: mem is a live allocation of len bytes (freed only in drop).
        unsafe { std::slice::from_raw_parts(self.mem, self.len) }
    }

    pub fn make_current(&self) {
        // SAFETY: ctx is live; the buffer holds w * h RGBA pixels and lives as long as the target.
        let ok = unsafe {
            OSMesaMakeCurrent(
                self.ctx,
                self.buffer_ptr() as *mut GLvoid,
                GL_UNSIGNED_BYTE,
                self.w,
                self.h,
            )
        };
        assert_eq!(ok, GL_TRUE, "OSMesaMakeCurrent failed");
    }

    /// `glFinish`, then the guard check, then a copy of the client buffer.
    #[track_caller]
    pub fn finish(&self) -> Image {
        glFinish();
        self.check_guards();
        self.image()
    }

    /// The client buffer as it is now (no `glFinish`).
    pub fn image(&self) -> Image {
        let n = self.w as usize * self.h as usize;
        let bytes = &self.bytes()[GUARD..GUARD + n * 4];
        Image {
            w: self.w,
            h: self.h,
            px: bytes
                .chunks_exact(4)
                .map(|c| [c[0], c[1], c[2], c[3]])
                .collect(),
        }
    }

    #[track_caller]
    pub fn check_guards(&self) {
        let n = self.w as usize * self.h as usize * 4;
        let mem = self.bytes();
        let before = mem[..GUARD].iter().position(|&b| b != GUARD_FILL);
        let after = mem[GUARD + n..].iter().position(|&b| b != GUARD_FILL);
        assert!(
            before.is_none() && after.is_none(),
            "write outside the client buffer: guard before {before:?}, after {after:?}"
        );
    }
}

impl Drop for Target {
    fn drop(&mut self) {
        if OSMesaGetCurrentContext() == self.ctx {
            // SAFETY: a null context unbinds; nothing is dereferenced.
            unsafe { OSMesaMakeCurrent(std::ptr::null_mut(), std::ptr::null_mut(), 0, 0, 0) };
        }
        // SAFETY: ctx came from OSMesaCreateContextExt and is destroyed once, here.
        unsafe { OSMesaDestroyContext(self.ctx) };
        let guards_ok =
            std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| self.check_guards()));
        // SAFETY: mem/len came from Box::into_raw of a boxed slice of len bytes; freed once.
        drop(unsafe { Box::from_raw(std::ptr::slice_from_raw_parts_mut(self.mem, self.len)) });
        if guards_ok.is_err() && !std::thread::panicking() {
            panic!("write outside the client buffer (found when the target was dropped)");
        }
    }
}

/// Every pending error, oldest first (gl_lite keeps one; the loop is bounded anyway).
pub fn errors() -> Vec<GLenum> {
    let mut v = Vec::new();
    for _ in 0..8 {
        match glGetError() {
            GL_NO_ERROR => break,
            e => v.push(e),
        }
    }
    v
}

/// Float colour to 8 bits as the fragment stage stores it (clamp, ties to even).
pub fn unorm8(c: f32) -> u8 {
    (c.clamp(0.0, 1.0) * 255.0).round_ties_even() as u8
}

pub fn rgb8(c: [f32; 3]) -> [u8; 3] {
    [unorm8(c[0]), unorm8(c[1]), unorm8(c[2])]
}

/// What the query helpers preset their answer buffers to (not NaN, so that answers compare).
pub const SENTINEL: f32 = -7777.0;

pub fn get_floats(pname: GLenum) -> [f32; 16] {
    let mut v = [SENTINEL; 16];
    // SAFETY: 16 floats is the largest answer of any glGetFloatv query.
    unsafe { glGetFloatv(pname, v.as_mut_ptr()) };
    v
}

pub fn get_ints(pname: GLenum) -> [i32; 4] {
    let mut v = [i32::MIN; 4];
    // SAFETY: the integer queries used here return at most 4 values.
    unsafe { glGetIntegerv(pname, v.as_mut_ptr()) };
    v
}

pub fn get_light(light: GLenum, pname: GLenum) -> [f32; 4] {
    let mut v = [SENTINEL; 4];
    // SAFETY: light parameters have at most 4 values.
    unsafe { glGetLightfv(light, pname, v.as_mut_ptr()) };
    v
}

pub fn get_material(face: GLenum, pname: GLenum) -> [f32; 4] {
    let mut v = [SENTINEL; 4];
    // SAFETY: material parameters have at most 4 values.
    unsafe { glGetMaterialfv(face, pname, v.as_mut_ptr()) };
    v
}

/// Runs `f` and counts the panics raised meanwhile, including ones the library
/// catches at its C boundary (it reports those as "internal error" and ignores
/// the call). Tests are serialized (see [`serial`]), so the hook sees only `f`.
pub fn count_panics<R>(f: impl FnOnce() -> R) -> (R, usize) {
    use std::sync::atomic::{AtomicUsize, Ordering};
    static PANICS: AtomicUsize = AtomicUsize::new(0);
    let previous = std::panic::take_hook();
    std::panic::set_hook(Box::new(|_| {
        PANICS.fetch_add(1, Ordering::SeqCst);
    }));
    let before = PANICS.load(Ordering::SeqCst);
    let r = f();
    let n = PANICS.load(Ordering::SeqCst) - before;
    std::panic::set_hook(previous);
    (r, n)
}
