//! Decodes bytes into a sequence of GL calls made through the library's C entry
//! points, and checks the invariants every such sequence must keep (issue 7):
//!
//! - no panic, caught or not (the caller installs a panic hook: libFuzzer's
//!   aborts, the replay test's records);
//! - no write outside the client buffer or any output buffer (guard bytes
//!   around each, checked after every call);
//! - `glGetError` only ever returns `GL_NO_ERROR` or one of the six error codes,
//!   and one call empties the error flag;
//! - probes with a known answer (an invalid enum, a NULL pointer, `glEnd`
//!   outside `glBegin`, a command between `glBegin` and `glEnd`, a full matrix
//!   stack) raise the error the spec names and change nothing.
//!
//! Every pointer handed to the library is a valid buffer of the size the call
//! may touch, computed from the pixel-store state the decoder reads back, except
//! deliberate NULLs. Sizes that would need more than the decoder's buffers are
//! not generated: such calls are the caller's error, not the library's.
//!
//! Used by `fuzz/fuzz_targets/gl_calls.rs` (cargo-fuzz) and by
//! `tests/fuzz_replay.rs` (stable Rust, CI), which include this file with `#[path]`.

#![allow(clippy::too_many_lines, dead_code)]

use gl_lite::ffi::gl::*;
use gl_lite::ffi::osmesa::*;
use std::ptr::{null, null_mut};

// ---- enums (values from the OpenGL 1.5 and OSMesa headers) ----

const GL_NO_ERROR: u32 = 0;
const GL_INVALID_ENUM: u32 = 0x0500;
const GL_INVALID_VALUE: u32 = 0x0501;
const GL_INVALID_OPERATION: u32 = 0x0502;
const GL_STACK_OVERFLOW: u32 = 0x0503;
const GL_OUT_OF_MEMORY: u32 = 0x0505;
const GL_LIGHT0: u32 = 0x4000;
const GL_DIFFUSE: u32 = 0x1201;
const GL_LIGHTING: u32 = 0x0B50;
const GL_MATRIX_MODE: u32 = 0x0BA0;
const GL_MODELVIEW: u32 = 0x1700;
const GL_MODELVIEW_STACK_DEPTH: u32 = 0x0BA3;
const GL_MAX_MODELVIEW_STACK_DEPTH: u32 = 0x0D36;
const GL_PACK_ROW_LENGTH: u32 = 0x0D02;
const GL_PACK_SKIP_ROWS: u32 = 0x0D03;
const GL_PACK_SKIP_PIXELS: u32 = 0x0D04;
const GL_PACK_ALIGNMENT: u32 = 0x0D05;
const GL_UNPACK_ROW_LENGTH: u32 = 0x0CF2;
const GL_UNPACK_SKIP_ROWS: u32 = 0x0CF3;
const GL_UNPACK_SKIP_PIXELS: u32 = 0x0CF4;
const GL_UNPACK_ALIGNMENT: u32 = 0x0CF5;
const GL_UNSIGNED_BYTE: u32 = 0x1401;
const GL_UNSIGNED_SHORT: u32 = 0x1403;
const GL_UNSIGNED_INT: u32 = 0x1405;
const GL_UNSIGNED_SHORT_5_6_5: u32 = 0x8363;
const GL_POINTS: u32 = 0;
const GL_POLYGON: u32 = 9;
const GL_COMPILE: u32 = 0x1300;

/// Valid and nearly valid enums of every kind the entry points take; the
/// decoder picks from here most of the time and sends raw values otherwise.
const ENUMS: &[u32] = &[
    // primitives
    0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, // faces, orientation, shading, polygon modes
    0x0404, 0x0405, 0x0408, 0x0900, 0x0901, 0x1D00, 0x1D01, 0x1B00, 0x1B01, 0x1B02,
    // capabilities
    0x0B10, 0x0B20, 0x0B24, 0x0B41, 0x0B42, 0x0B44, 0x0B50, 0x0B57, 0x0B60, 0x0B71, 0x0B90, 0x0BA1,
    0x0BC0, 0x0BD0, 0x0BE2, 0x0C11, 0x0DE1, 0x0DE0, 0x803A, 0x8037, 0x2A01, 0x2A02, 0x0BF2, 0x0C60,
    0x3000, 0x3001, 0x3005, 0x3006, 0x4000, 0x4001, 0x4007, 0x4008,
    // lights and materials
    0x1200, 0x1201, 0x1202, 0x1203, 0x1204, 0x1205, 0x1206, 0x1207, 0x1208, 0x1209, 0x1600, 0x1601,
    0x1602, 0x1603, 0x0B51, 0x0B52, 0x0B53, 0x81F8, 0x81F9, 0x81FA, // matrices
    0x1700, 0x1701, 0x1702, 0x0BA0, 0x0BA6, 0x0BA7, 0x0BA8, 0x0BA3, 0x0BA4, 0x0BA5, 0x0D36, 0x0D38,
    0x0D39, // queries
    0x0B00, 0x0B02, 0x0B03, 0x0B11, 0x0B12, 0x0B21, 0x0B22, 0x0B40, 0x0B45, 0x0B46, 0x0B54, 0x0B55,
    0x0B70, 0x0B72, 0x0B73, 0x0B74, 0x0BA2, 0x0C22, 0x0C23, 0x0D31, 0x0D32, 0x0D33, 0x0D3A, 0x0D50,
    0x0D52, 0x0D55, 0x0D56, 0x0D57, 0x846D, 0x846E, 0x80E8, 0x80E9, 0x0B01, 0x0C10, 0x0B80, 0x0BC1,
    0x0BC2, 0x0BE0, 0x0BE1, 0x0B66, 0x0B65, 0x0B62, 0x0B63, 0x0B64, 0x0B61, 0x8450, 0x8452, 0x8451,
    // hints
    0x0C50, 0x0C51, 0x0C52, 0x0C53, 0x0C54, 0x8192, 0x1100, 0x1101, 0x1102,
    // compare functions, blend factors and equations, fog modes
    0x0200, 0x0201, 0x0202, 0x0203, 0x0204, 0x0205, 0x0206, 0x0207, 0x0300, 0x0301, 0x0302, 0x0303,
    0x0304, 0x0305, 0x0306, 0x0307, 0x0308, 0x8001, 0x8002, 0x8003, 0x8004, 0x8006, 0x8007, 0x8008,
    0x800A, 0x800B, 0x0800, 0x0801, 0x2601, // pixel formats and types, pixel store
    0x1900, 0x1901, 0x1902, 0x1903, 0x1904, 0x1905, 0x1906, 0x1907, 0x1908, 0x1909, 0x190A, 0x80E0,
    0x80E1, 0x1400, 0x1401, 0x1402, 0x1403, 0x1404, 0x1405, 0x1406, 0x140A, 0x1407, 0x1408, 0x1409,
    0x8363, 0x0CF0, 0x0CF1, 0x0CF2, 0x0CF3, 0x0CF4, 0x0CF5, 0x0D00, 0x0D01, 0x0D02, 0x0D03, 0x0D04,
    0x0D05, // strings, lists, arrays
    0x1F00, 0x1F01, 0x1F02, 0x1F03, 0x1300, 0x1301, 0x8074, 0x8075, 0x8076, 0x8077, 0x8078, 0x8079,
    0x2A20, 0x2A21, 0x2A22, 0x2A23, 0x2A24, 0x2A25, 0x2A26, 0x2A27, 0x2A28, 0x2A29, 0x2A2A, 0x2A2B,
    0x2A2C, 0x2A2D, 0x808E, 0x808F, 0x8090, 0x8092, 0x8093, // draw/read buffers
    0x0400, 0x0401, 0x0402, 0x0403, 0x0406, 0x0407, // OSMesa
    0x10, 0x11, 0x20, 0x21, 0x22, 0x23, 0x24, 0x25, 0x30, 0x31, 0x32,
];

const SPECIAL_F32: &[f32] = &[
    0.0,
    -0.0,
    1.0,
    -1.0,
    0.5,
    -0.5,
    2.0,
    0.25,
    0.1,
    0.9,
    3.0,
    10.0,
    45.0,
    90.0,
    90.5,
    128.0,
    129.0,
    180.0,
    255.0,
    1e-6,
    1e-30,
    -1e-30,
    1e30,
    -1e30,
    16384.0,
    f32::MIN_POSITIVE,
    1e-45,
    f32::MAX,
    -f32::MAX,
    f32::INFINITY,
    f32::NEG_INFINITY,
    f32::NAN,
];

const SPECIAL_I32: &[i32] = &[
    0,
    1,
    -1,
    2,
    3,
    4,
    5,
    7,
    8,
    9,
    15,
    16,
    31,
    32,
    33,
    63,
    64,
    65,
    127,
    128,
    255,
    256,
    1000,
    16384,
    16385,
    65535,
    65536,
    i32::MAX,
    i32::MIN,
    -2,
    -16384,
];

// ---- byte source ----

/// A cursor over the input; reads past the end give zeros.
pub struct Bytes<'a> {
    data: &'a [u8],
    pos: usize,
}

impl<'a> Bytes<'a> {
    pub fn new(data: &'a [u8]) -> Self {
        Bytes { data, pos: 0 }
    }

    pub fn done(&self) -> bool {
        self.pos >= self.data.len()
    }

    pub fn u8(&mut self) -> u8 {
        let b = self.data.get(self.pos).copied().unwrap_or(0);
        self.pos += 1;
        b
    }

    fn u16(&mut self) -> u16 {
        u16::from_le_bytes([self.u8(), self.u8()])
    }

    fn u32(&mut self) -> u32 {
        u32::from_le_bytes([self.u8(), self.u8(), self.u8(), self.u8()])
    }

    /// An enum: mostly a listed one, sometimes a neighbour of one, sometimes raw.
    fn gl_enum(&mut self) -> u32 {
        let b = self.u8();
        match b {
            0..=223 => ENUMS[b as usize % ENUMS.len()],
            224..=239 => ENUMS[self.u8() as usize % ENUMS.len()].wrapping_add(1),
            240..=247 => ENUMS[(self.u16() as usize) % ENUMS.len()],
            _ => self.u32(),
        }
    }

    /// One of `choices` (index from a byte).
    fn pick<T: Copy>(&mut self, choices: &[T]) -> T {
        choices[self.u8() as usize % choices.len()]
    }

    fn f32(&mut self) -> f32 {
        let b = self.u8();
        match b {
            0..=127 => SPECIAL_F32[b as usize % SPECIAL_F32.len()],
            128..=199 => (b as f32 - 164.0) / 16.0,
            200..=239 => (self.u16() as i16) as f32 / 256.0,
            _ => f32::from_bits(self.u32()),
        }
    }

    fn f64(&mut self) -> f64 {
        if self.u8() < 240 {
            self.f32() as f64
        } else {
            f64::from_bits(self.u32() as u64 | (self.u32() as u64) << 32)
        }
    }

    fn i32(&mut self) -> i32 {
        let b = self.u8();
        match b {
            0..=159 => SPECIAL_I32[b as usize % SPECIAL_I32.len()],
            160..=239 => b as i32 - 200,
            _ => self.u32() as i32,
        }
    }

    /// A count or size that stays small most of the time.
    fn small(&mut self, max: i32) -> i32 {
        let b = self.u8();
        if b < 250 {
            (b as i32) % (max + 1)
        } else {
            self.i32()
        }
    }

    fn bool(&mut self) -> bool {
        self.u8() & 1 == 1
    }

    fn floats<const N: usize>(&mut self) -> [f32; N] {
        std::array::from_fn(|_| self.f32())
    }

    fn doubles<const N: usize>(&mut self) -> [f64; N] {
        std::array::from_fn(|_| self.f64())
    }

    fn ints<const N: usize>(&mut self) -> [i32; N] {
        std::array::from_fn(|_| self.i32())
    }
}

// ---- guarded buffers ----

const GUARD: usize = 64;
const FILL: u8 = 0xA7;

/// A heap buffer with guard bytes before and after `len` usable bytes.
pub struct Guarded {
    mem: *mut u8,
    len: usize,
}

impl Guarded {
    pub fn new(len: usize) -> Self {
        let total = GUARD + len + GUARD;
        let mem = Box::into_raw(vec![FILL; total].into_boxed_slice()) as *mut u8;
        Guarded { mem, len }
    }

    pub fn ptr(&self) -> *mut u8 {
        self.mem.wrapping_add(GUARD)
    }

    fn all(&self) -> &[u8] {
        // SAFETY: mem is a live allocation of GUARD + len + GUARD bytes.
        unsafe { std::slice::from_raw_parts(self.mem, GUARD + self.len + GUARD) }
    }

    /// Fills the usable bytes from `f`.
    fn fill(&self, mut f: impl FnMut() -> u8) {
        for k in 0..self.len {
            // SAFETY: k < len, inside the usable part.
            unsafe { *self.ptr().add(k) = f() };
        }
    }

    pub fn check(&self, what: &str) -> Result<(), String> {
        let a = self.all();
        let before = a[..GUARD].iter().position(|&b| b != FILL);
        let after = a[GUARD + self.len..].iter().position(|&b| b != FILL);
        match (before, after) {
            (None, None) => Ok(()),
            _ => Err(format!(
                "write outside {what} ({} bytes): guard before {before:?}, after {after:?}",
                self.len
            )),
        }
    }
}

impl Drop for Guarded {
    fn drop(&mut self) {
        // SAFETY: mem came from Box::into_raw of a boxed slice of this length; freed once.
        drop(unsafe {
            Box::from_raw(std::ptr::slice_from_raw_parts_mut(
                self.mem,
                GUARD + self.len + GUARD,
            ))
        });
    }
}

// ---- the run ----

/// Client buffer: room for 64 x 32 pixels of up to 4 bytes, so that any
/// `OSMESA_ROW_LENGTH` up to 64 and any binding up to 64 x 32 stays inside.
const BUF_W: i32 = 64;
const BUF_H: i32 = 32;
/// Vertex-array storage; every array pointer points into it and draws never
/// reference an element past `MAX_INDEX`, with strides of at most `MAX_STRIDE`.
const ARRAY_BYTES: usize = 1 << 17;
const MAX_INDEX: i32 = 1023;
const MAX_STRIDE: i32 = 96;
/// Array pointers start at most this far into the storage.
const MAX_ARRAY_OFFSET: usize = 4096;
// The furthest byte a draw can read: offset, element MAX_INDEX at the largest
// stride (an implicit stride is at most 60 bytes), and one element of 4 doubles.
const _: () =
    assert!(MAX_ARRAY_OFFSET + MAX_INDEX as usize * MAX_STRIDE as usize + 32 <= ARRAY_BYTES);
/// Source bytes for bitmaps and stipples, and the limit of what a read may need.
const SOURCE_BYTES: usize = 1 << 16;
/// Largest glReadPixels destination the decoder allocates.
const MAX_READ_BYTES: usize = 1 << 20;

struct Ctx {
    ctx: OSMesaContext,
    buf: Guarded,
    bytes_per_pixel: usize,
    ty: u32,
    /// Mirror of the spec's begin/end state, or None when not known for sure
    /// (after commands compiled into a display list).
    in_begin: Option<bool>,
}

impl Ctx {
    fn new(b: &mut Bytes) -> Ctx {
        let (format, bpp) = b.pick(&[
            (OSMESA_RGBA, 4),
            (OSMESA_RGBA, 4),
            (OSMESA_BGRA, 4),
            (OSMESA_ARGB, 4),
            (OSMESA_RGB, 3),
            (OSMESA_BGR, 3),
            (OSMESA_RGB_565, 2),
        ]);
        let depth = b.pick(&[0, 16, 24, 32, 24, 16]);
        let ctx = OSMesaCreateContextExt(format, depth, b.pick(&[0, 8]), 0, null_mut());
        assert!(
            !ctx.is_null(),
            "OSMesaCreateContextExt({format:#x}, {depth}) failed"
        );
        let ty = if format == OSMESA_RGB_565 {
            GL_UNSIGNED_SHORT_5_6_5
        } else {
            GL_UNSIGNED_BYTE
        };
        Ctx {
            ctx,
            buf: Guarded::new((BUF_W * BUF_H) as usize * 4),
            bytes_per_pixel: bpp,
            ty,
            in_begin: Some(false),
        }
    }

    /// Binds at `w` x `h` (both within the buffer).
    fn bind(&mut self, w: i32, h: i32) -> bool {
        // SAFETY: the buffer holds BUF_W * BUF_H pixels, at least w * h at any row length <= BUF_W.
        let ok =
            unsafe { OSMesaMakeCurrent(self.ctx, self.buf.ptr() as *mut GLvoid, self.ty, w, h) };
        ok == GL_TRUE
    }
}

impl Drop for Ctx {
    fn drop(&mut self) {
        if OSMesaGetCurrentContext() == self.ctx {
            // SAFETY: a null context unbinds.
            unsafe { OSMesaMakeCurrent(null_mut(), null_mut(), 0, 0, 0) };
        }
        // SAFETY: ctx came from OSMesaCreateContextExt; destroyed once.
        unsafe { OSMesaDestroyContext(self.ctx) };
    }
}

struct Run {
    ctxs: [Ctx; 2],
    /// Index of the current context, if one is current.
    current: Option<usize>,
    arrays: Guarded,
    source: Guarded,
    /// Output buffers of the queries (16 values of 8 bytes at most).
    out: Guarded,
    calls: usize,
    /// A viewport beyond 2^20 pixels was asked for: glBitmap is then left out
    /// (known bug: its pixel positions overflow i32 there, see `stipple_or_bitmap`).
    far_viewport: bool,
}

/// What went wrong, with the call number.
pub type Failure = String;

/// `GL_LITE_FUZZ_TRACE=1` prints every decoded operation (for triaging an input).
fn trace() -> bool {
    static TRACE: std::sync::OnceLock<bool> = std::sync::OnceLock::new();
    *TRACE.get_or_init(|| std::env::var_os("GL_LITE_FUZZ_TRACE").is_some_and(|v| v != "0"))
}

fn valid_error(e: u32) -> bool {
    e == GL_NO_ERROR || (0x0500..=0x0505).contains(&e)
}

/// Runs one input. Returns the first invariant violation.
pub fn run(data: &[u8]) -> Result<(), Failure> {
    let mut b = Bytes::new(data);
    let ctxs = [Ctx::new(&mut b), Ctx::new(&mut b)];
    let mut r = Run {
        ctxs,
        current: None,
        arrays: Guarded::new(ARRAY_BYTES),
        source: Guarded::new(SOURCE_BYTES),
        out: Guarded::new(16 * 8),
        calls: 0,
        far_viewport: false,
    };
    // Array and source contents: a repeating pattern of the first bytes.
    let seed: Vec<u8> = data.iter().take(64).copied().chain([1, 2, 3]).collect();
    let mut k = 0;
    r.arrays.fill(|| {
        k += 1;
        seed[k % seed.len()].wrapping_mul(k as u8 | 1)
    });
    let mut k = 0;
    r.source.fill(|| {
        k += 1;
        seed[(k * 7) % seed.len()]
    });
    let (w, h) = (
        b.small(BUF_W - 1).clamp(1, BUF_W),
        b.small(BUF_H - 1).clamp(1, BUF_H),
    );
    if !r.ctxs[0].bind(w, h) {
        return Err(format!("binding a {w} x {h} buffer failed"));
    }
    r.current = Some(0);
    let result = (|| -> Result<(), Failure> {
        while !b.done() && r.calls < 4096 {
            r.step(&mut b)?;
            r.calls += 1;
            r.check_guards()?;
        }
        // The end of every input: a frame is finished and copied out.
        if r.current.is_some() {
            glFinish();
            r.check_guards()?;
            r.drain_errors()?;
        }
        Ok(())
    })();
    result.map_err(|e| format!("call {}: {e}", r.calls))
}

impl Run {
    fn check_guards(&self) -> Result<(), Failure> {
        for (i, c) in self.ctxs.iter().enumerate() {
            c.buf.check(&format!("the client buffer of context {i}"))?;
        }
        self.out.check("a query's output buffer")?;
        self.arrays.check("the vertex arrays")?;
        self.source.check("the bitmap source")
    }

    fn ctx(&mut self) -> Option<&mut Ctx> {
        self.current.map(|i| &mut self.ctxs[i])
    }

    fn set_in_begin(&mut self, v: Option<bool>) {
        if let Some(c) = self.ctx() {
            c.in_begin = v;
        }
    }

    fn in_begin(&mut self) -> Option<bool> {
        self.ctx().and_then(|c| c.in_begin)
    }

    /// glGetError until it reports no error; every value must be a valid code, and
    /// the flag must be empty after the first call (one error is kept, section 2.5).
    fn drain_errors(&mut self) -> Result<Option<u32>, Failure> {
        let first = glGetError();
        if !valid_error(first) {
            return Err(format!("glGetError returned {first:#x}"));
        }
        let second = glGetError();
        if second != GL_NO_ERROR && self.in_begin() == Some(false) {
            return Err(format!(
                "glGetError returned {first:#x} then {second:#x}: the flag was not cleared"
            ));
        }
        Ok((first != GL_NO_ERROR).then_some(first))
    }

    /// An integer state value, or None when the query failed (no context, inside glBegin).
    fn query_int(&mut self, pname: u32) -> Option<i32> {
        let mut v = [i32::MIN; 16];
        // SAFETY: 16 ints hold any glGetIntegerv answer.
        unsafe { glGetIntegerv(pname, v.as_mut_ptr()) };
        (v[0] != i32::MIN).then_some(v[0])
    }

    /// The 16-value output buffer, preset, for a query to write into.
    fn out_ptr(&self) -> *mut u8 {
        let p = self.out.ptr();
        for k in 0..16 * 8 {
            // SAFETY: inside the usable part of the buffer.
            unsafe { *p.add(k) = 0x5A };
        }
        p
    }

    /// A pointer to `n` values of type T decoded from the input, or NULL (1 in 16).
    fn in_ptr<T: Copy>(&self, b: &mut Bytes, vals: &[T]) -> *const T {
        if b.u8().is_multiple_of(16) {
            return null();
        }
        let p = self.source.ptr() as *mut T;
        for (k, v) in vals.iter().enumerate() {
            // SAFETY: at most 16 values of at most 8 bytes, far inside the source buffer.
            unsafe { p.add(k).write_unaligned(*v) };
        }
        p as *const T
    }

    fn step(&mut self, b: &mut Bytes) -> Result<(), Failure> {
        let op = b.u8() % 72;
        if trace() {
            eprintln!("gl_calls: call {} op {op} at byte {}", self.calls, b.pos);
        }
        match op {
            0 => {
                let mode = if b.u8() < 200 {
                    b.u8() as u32 % 10
                } else {
                    b.gl_enum()
                };
                glBegin(mode);
                if self.in_begin() == Some(false) && mode <= GL_POLYGON {
                    self.set_in_begin(Some(true));
                }
            }
            1 => {
                glEnd();
                if self.in_begin() == Some(true) {
                    self.set_in_begin(Some(false));
                }
            }
            2 => glVertex2f(b.f32(), b.f32()),
            3 => glVertex3f(b.f32(), b.f32(), b.f32()),
            4 => glVertex4f(b.f32(), b.f32(), b.f32(), b.f32()),
            5 => {
                let v = b.floats::<3>();
                let p = self.in_ptr(b, &v);
                // SAFETY: p is NULL or holds 3 floats.
                unsafe { glVertex3fv(p) }
            }
            6 => {
                if b.bool() {
                    glVertex2i(b.i32(), b.i32())
                } else {
                    glVertex4d(b.f64(), b.f64(), b.f64(), b.f64())
                }
            }
            7 => self.burst(b),
            8 => glNormal3f(b.f32(), b.f32(), b.f32()),
            9 => {
                if b.bool() {
                    let v = b.floats::<3>();
                    let p = self.in_ptr(b, &v);
                    // SAFETY: p is NULL or holds 3 floats.
                    unsafe { glNormal3fv(p) }
                } else {
                    glNormal3b(b.u8() as i8, b.u8() as i8, b.u8() as i8)
                }
            }
            10 => match b.u8() % 3 {
                0 => glColor3f(b.f32(), b.f32(), b.f32()),
                1 => glColor4ub(b.u8(), b.u8(), b.u8(), b.u8()),
                _ => {
                    let v = b.floats::<4>();
                    let p = self.in_ptr(b, &v);
                    // SAFETY: p is NULL or holds 4 floats.
                    unsafe { glColor4fv(p) }
                }
            },
            11 => {
                if b.bool() {
                    glTexCoord2f(b.f32(), b.f32())
                } else {
                    glEdgeFlag(b.u8() & 1)
                }
            }
            12 => glMatrixMode(b.gl_enum()),
            13 => glLoadIdentity(),
            14 => {
                let m = b.floats::<16>();
                let p = self.in_ptr(b, &m);
                // SAFETY: p is NULL or holds 16 floats.
                unsafe {
                    if b.bool() {
                        glLoadMatrixf(p)
                    } else {
                        glMultMatrixf(p)
                    }
                }
            }
            15 => {
                let m = b.doubles::<16>();
                let p = self.in_ptr(b, &m);
                // SAFETY: p is NULL or holds 16 doubles.
                unsafe { glMultMatrixd(p) }
            }
            16 => glPushMatrix(),
            17 => glPopMatrix(),
            18 => match b.u8() % 3 {
                0 => glTranslatef(b.f32(), b.f32(), b.f32()),
                1 => glRotatef(b.f32(), b.f32(), b.f32(), b.f32()),
                _ => glScalef(b.f32(), b.f32(), b.f32()),
            },
            19 => {
                let v = b.doubles::<6>();
                if b.bool() {
                    glFrustum(v[0], v[1], v[2], v[3], v[4], v[5])
                } else {
                    glOrtho(v[0], v[1], v[2], v[3], v[4], v[5])
                }
            }
            20 => {
                let v = [b.i32(), b.i32(), b.i32(), b.i32()];
                if v.iter().any(|c| c.unsigned_abs() > 1 << 20) {
                    self.far_viewport = true;
                }
                glViewport(v[0], v[1], v[2], v[3])
            }
            21 => glDepthRange(b.f64(), b.f64()),
            22 => {
                let plane = 0x3000 + b.u8() as u32 % 8;
                let eq = b.doubles::<4>();
                let p = self.in_ptr(b, &eq);
                // SAFETY: p is NULL or holds 4 doubles.
                unsafe { glClipPlane(plane, p) };
                if b.bool() {
                    let out = if b.u8().is_multiple_of(8) {
                        null_mut()
                    } else {
                        self.out_ptr() as *mut f64
                    };
                    // SAFETY: out is NULL or holds 16 doubles.
                    unsafe { glGetClipPlane(b.gl_enum(), out) };
                }
            }
            23 => glEnable(b.gl_enum()),
            24 => glDisable(b.gl_enum()),
            25 => {
                let v = glIsEnabled(b.gl_enum());
                if v > 1 {
                    return Err(format!("glIsEnabled returned {v}"));
                }
            }
            26 => {
                let (light, pname) = (self.light(b), b.gl_enum());
                match b.u8() % 3 {
                    0 => glLightf(light, pname, b.f32()),
                    1 => {
                        let v = b.floats::<4>();
                        let p = self.in_ptr(b, &v);
                        // SAFETY: p is NULL or holds 4 floats, the most any light parameter takes.
                        unsafe { glLightfv(light, pname, p) }
                    }
                    _ => {
                        let v = b.ints::<4>();
                        let p = self.in_ptr(b, &v);
                        // SAFETY: p is NULL or holds 4 ints.
                        unsafe { glLightiv(light, pname, p) }
                    }
                }
            }
            27 => {
                let (face, pname) = (b.gl_enum(), b.gl_enum());
                if b.bool() {
                    glMaterialf(face, pname, b.f32())
                } else {
                    let v = b.floats::<4>();
                    let p = self.in_ptr(b, &v);
                    // SAFETY: p is NULL or holds 4 floats.
                    unsafe { glMaterialfv(face, pname, p) }
                }
            }
            28 => {
                let pname = b.gl_enum();
                if b.bool() {
                    glLightModeli(pname, b.i32())
                } else {
                    let v = b.floats::<4>();
                    let p = self.in_ptr(b, &v);
                    // SAFETY: p is NULL or holds 4 floats.
                    unsafe { glLightModelfv(pname, p) }
                }
            }
            29 => glColorMaterial(b.gl_enum(), b.gl_enum()),
            30 => glShadeModel(b.gl_enum()),
            31 => glPolygonMode(b.gl_enum(), b.gl_enum()),
            32 => {
                if b.bool() {
                    glCullFace(b.gl_enum())
                } else {
                    glFrontFace(b.gl_enum())
                }
            }
            33 => {
                if b.bool() {
                    glPointSize(b.f32())
                } else {
                    glLineWidth(b.f32())
                }
            }
            34 => {
                if b.bool() {
                    glDepthFunc(b.gl_enum())
                } else {
                    glDepthMask(b.u8())
                }
            }
            35 => glClearColor(b.f32(), b.f32(), b.f32(), b.f32()),
            36 => glClearDepth(b.f64()),
            37 => glColorMask(b.u8() & 1, b.u8() & 1, b.u8() & 1, b.u8() % 3),
            38 => {
                let mask = if b.u8() < 200 {
                    ((b.u8() as u32 & 0x7) << 8) | (0x4000 * (b.u8() as u32 & 1))
                } else {
                    b.u32()
                };
                glClear(mask)
            }
            39 => self.read_pixels(b)?,
            40 => {
                let pname = b.gl_enum();
                let v = b.small(72);
                if b.bool() {
                    glPixelStorei(pname, v)
                } else {
                    glPixelStoref(pname, v as f32 + 0.25)
                }
            }
            41 => {
                let pname = b.gl_enum();
                let out = if b.u8().is_multiple_of(16) {
                    null_mut()
                } else {
                    self.out_ptr()
                };
                // SAFETY: out is NULL or holds 16 values of 8 bytes.
                unsafe {
                    match b.u8() % 4 {
                        0 => glGetFloatv(pname, out as *mut f32),
                        1 => glGetIntegerv(pname, out as *mut i32),
                        2 => glGetBooleanv(pname, out),
                        _ => glGetDoublev(pname, out as *mut f64),
                    }
                }
            }
            42 => {
                let (which, pname) = (b.gl_enum(), b.gl_enum());
                let out = if b.u8().is_multiple_of(16) {
                    null_mut()
                } else {
                    self.out_ptr()
                };
                // SAFETY: out is NULL or holds 16 values of 8 bytes (a light or material has 4).
                unsafe {
                    match b.u8() % 4 {
                        0 => glGetLightfv(self.light(b), pname, out as *mut f32),
                        1 => glGetLightiv(which, pname, out as *mut i32),
                        2 => glGetMaterialfv(which, pname, out as *mut f32),
                        _ => glGetMaterialiv(which, pname, out as *mut i32),
                    }
                }
            }
            43 => {
                let s = glGetString(b.gl_enum());
                if !s.is_null() {
                    // SAFETY: a non-null glGetString answer is a NUL-terminated static string.
                    let len = unsafe { std::ffi::CStr::from_ptr(s as *const std::os::raw::c_char) }
                        .to_bytes()
                        .len();
                    if len > 4096 {
                        return Err("glGetString returned an unterminated string".into());
                    }
                }
            }
            44 => glHint(b.gl_enum(), b.gl_enum()),
            45 => {
                self.drain_errors()?;
            }
            46 => {
                if b.bool() {
                    glFlush()
                } else {
                    glFinish()
                }
            }
            47 => {
                let pname = b.gl_enum();
                match b.u8() % 3 {
                    0 => glFogf(pname, b.f32()),
                    1 => glFogi(pname, b.i32()),
                    _ => {
                        let v = b.floats::<4>();
                        let p = self.in_ptr(b, &v);
                        // SAFETY: p is NULL or holds 4 floats.
                        unsafe { glFogfv(pname, p) }
                    }
                }
            }
            48 => match b.u8() % 4 {
                0 => glBlendFunc(b.gl_enum(), b.gl_enum()),
                1 => glBlendEquation(b.gl_enum()),
                2 => glBlendColor(b.f32(), b.f32(), b.f32(), b.f32()),
                _ => glAlphaFunc(b.gl_enum(), b.f32()),
            },
            49 => glScissor(b.i32(), b.i32(), b.i32(), b.i32()),
            50 => {
                if b.bool() {
                    glLineStipple(b.i32(), b.u16())
                } else {
                    glPolygonOffset(b.f32(), b.f32())
                }
            }
            51 => self.stipple_or_bitmap(b),
            52 => glRectf(b.f32(), b.f32(), b.f32(), b.f32()),
            53 => {
                if b.bool() {
                    glRasterPos3f(b.f32(), b.f32(), b.f32())
                } else {
                    glRasterPos4f(b.f32(), b.f32(), b.f32(), b.f32())
                }
            }
            54 => {
                if b.bool() {
                    let mask = if b.bool() { 0xFFFF_FFFF } else { b.u32() };
                    glPushAttrib(mask)
                } else {
                    glPopAttrib()
                }
            }
            55 => self.lists(b)?,
            56 => self.array_pointer(b),
            57 => {
                let cap = b.pick(&[0x8074, 0x8075, 0x8076, 0x8077, 0x8078, 0x8079, 0x0B50]);
                if b.bool() {
                    glEnableClientState(cap)
                } else {
                    glDisableClientState(cap)
                }
            }
            58 => self.draw_arrays(b),
            59 => {
                if b.bool() {
                    glPushClientAttrib(if b.bool() { 0xFFFF_FFFF } else { b.u8() as u32 })
                } else {
                    glPopClientAttrib()
                }
            }
            60 => self.osmesa(b)?,
            61 => self.bind_op(b)?,
            62 => self.probe(b)?,
            63 => glPolygonMode(0x0408, b.pick(&[0x1B00, 0x1B01, 0x1B02])),
            64 => glEnable(b.pick(&[
                0x0B50, 0x4000, 0x4001, 0x0B71, 0x0B44, 0x0BA1, 0x803A, 0x0B57, 0x0B60, 0x0BE2,
                0x0C11, 0x0BC0, 0x3000, 0x0B42, 0x0B24, 0x8037,
            ])),
            65 => {
                let light = self.light(b);
                light_fv(light, b.pick(&[0x1203, 0x1204]), b.floats::<4>());
                glLightf(
                    light,
                    b.pick(&[0x1205, 0x1206, 0x1207, 0x1208, 0x1209]),
                    b.f32(),
                );
            }
            66 => glMaterialf(0x0408, 0x1601, b.f32()),
            67 => {
                let first = b.f32();
                glRectf(first, b.f32(), b.f32(), b.f32())
            }
            68 => glLightModeli(
                b.pick(&[0x0B51, 0x0B52, 0x81F8]),
                b.pick(&[0, 1, 0x81F9, 0x81FA]),
            ),
            69 => glFrontFace(b.pick(&[0x0900, 0x0901])),
            70 => glShadeModel(b.pick(&[0x1D00, 0x1D01])),
            _ => glMatrixMode(b.pick(&[0x1700, 0x1701, 0x1702])),
        }
        Ok(())
    }

    fn light(&self, b: &mut Bytes) -> u32 {
        if b.u8() < 240 {
            GL_LIGHT0 + b.u8() as u32 % 9
        } else {
            b.gl_enum()
        }
    }

    /// Up to 200 vertices (with normals and colours) of one primitive.
    fn burst(&mut self, b: &mut Bytes) {
        let mode = b.u8() as u32 % 10;
        let n = b.u8() as usize % 200;
        let lit = b.bool();
        let scale = b.f32();
        glBegin(mode);
        for i in 0..n {
            let (x, y, z) = (
                (b.u8() as f32 - 128.0) / 64.0,
                (b.u8() as f32 - 128.0) / 64.0,
                (i % 7) as f32 / 7.0,
            );
            if lit {
                glNormal3f(x, y, 1.0);
            }
            glColor3f(x.abs(), y.abs(), z);
            glVertex3f(x * scale, y * scale, z * scale);
        }
        glEnd();
    }

    /// glReadPixels into a destination of exactly the size the pack state asks for.
    fn read_pixels(&mut self, b: &mut Bytes) -> Result<(), Failure> {
        // Near i32::MAX, x + i overflows inside the library (known bug, kept out of the
        // fuzzer's way: tests/stability.rs, api::read_pixels_near_the_end_of_the_int_range_*).
        let (x, y) = (b.u8() as i32 % 48 - 8, b.u8() as i32 % 48 - 8);
        let (w, h) = (b.small(40), b.small(40));
        let format = b.pick(&[
            0x1908, 0x1907, 0x80E1, 0x80E0, 0x1909, 0x190A, 0x1903, 0x1904, 0x1905, 0x1906, 0x1902,
            0x1901, 0x1234,
        ]);
        let ty = b.pick(&[
            0x1401, 0x1400, 0x1402, 0x1403, 0x1404, 0x1405, 0x1406, 0x8363, 0x1234,
        ]);
        let ncomp = match format {
            0x1908 | 0x80E1 => 4,
            0x1907 | 0x80E0 => 3,
            0x190A => 2,
            0x1903..=0x1906 | 0x1909 | 0x1902 => 1,
            _ => 4,
        };
        let size = match ty {
            0x1401 | 0x1400 => 1,
            0x1402 | 0x1403 | 0x8363 => 2,
            0x1404..=0x1406 => 4,
            _ => 4,
        };
        let (Some(row_length), Some(skip_rows), Some(skip_pixels), Some(align)) = (
            self.query_int(GL_PACK_ROW_LENGTH),
            self.query_int(GL_PACK_SKIP_ROWS),
            self.query_int(GL_PACK_SKIP_PIXELS),
            self.query_int(GL_PACK_ALIGNMENT),
        ) else {
            // No context or inside glBegin: the call must write nothing; give it a small buffer.
            let dst = Guarded::new(16);
            // SAFETY: the call must fail before writing (checked by the guard).
            unsafe {
                glReadPixels(
                    x,
                    y,
                    w.clamp(0, 1),
                    h.clamp(0, 1),
                    format,
                    ty,
                    dst.ptr() as *mut GLvoid,
                )
            };
            return dst.check("glReadPixels' destination (call expected to fail)");
        };
        let group = (ncomp * size) as usize;
        let total: u128 = if w > 0 && h > 0 {
            // In u128: the pack state may be anything the library accepted.
            let row_pixels = if row_length > 0 { row_length } else { w } as u128;
            let (a, s, g) = (align.max(1) as u128, size as u128, group as u128);
            let row_bytes = if s >= a {
                row_pixels * g
            } else {
                (row_pixels * g).div_ceil(a) * a
            };
            skip_rows.max(0) as u128 * row_bytes
                + skip_pixels.max(0) as u128 * g
                + (h as u128 - 1) * row_bytes
                + w as u128 * g
        } else {
            0
        };
        if total > MAX_READ_BYTES as u128 {
            return Ok(());
        }
        let dst = Guarded::new((total as usize).max(1));
        let p = if b.u8().is_multiple_of(16) {
            null_mut()
        } else {
            dst.ptr() as *mut GLvoid
        };
        // SAFETY: dst holds the image the pack state describes.
        unsafe { glReadPixels(x, y, w, h, format, ty, p) };
        dst.check("glReadPixels' destination")
    }

    /// glPolygonStipple or glBitmap from a source that holds what the unpack state describes.
    fn stipple_or_bitmap(&mut self, b: &mut Bytes) {
        let stipple = b.bool();
        let (w, h) = if stipple {
            (32, 32)
        } else {
            (b.small(64), b.small(64))
        };
        let (Some(row_length), Some(skip_rows), Some(skip_pixels), Some(align)) = (
            self.query_int(GL_UNPACK_ROW_LENGTH),
            self.query_int(GL_UNPACK_SKIP_ROWS),
            self.query_int(GL_UNPACK_SKIP_PIXELS),
            self.query_int(GL_UNPACK_ALIGNMENT),
        ) else {
            return;
        };
        if w > 0 && h > 0 {
            let row_pixels = if row_length > 0 { row_length } else { w } as u128;
            let a = align.max(1) as u128;
            let row_bytes = row_pixels.div_ceil(8).div_ceil(a) * a;
            let need = (skip_rows.max(0) as u128 + h as u128) * row_bytes
                + (skip_pixels.max(0) as u128 + w as u128) / 8
                + 1;
            if need > SOURCE_BYTES as u128 {
                return;
            }
        }
        let p = if b.u8().is_multiple_of(16) {
            null()
        } else {
            self.source.ptr() as *const u8
        };
        // Known bug, kept out of the fuzzer's way until fixed: bitmap pixel positions
        // beyond i32 overflow (src/core/rasterpos.rs; tests/stability.rs,
        // geometry::bitmap_far_outside_the_window_does_not_overflow). Offsets and moves
        // stay below 2^10 and far viewports go without bitmaps.
        let small = |b: &mut Bytes| (b.u8() as f32 - 128.0) * 4.0;
        // SAFETY: p is NULL or holds the bitmap the unpack state describes (checked above).
        unsafe {
            if stipple {
                glPolygonStipple(p)
            } else if !self.far_viewport {
                glBitmap(w, h, small(b), small(b), small(b), small(b), p)
            }
        }
    }

    /// Display lists with names 1 to 4 (and 0, invalid).
    fn lists(&mut self, b: &mut Bytes) -> Result<(), Failure> {
        let id = b.u8() as u32 % 5;
        match b.u8() % 8 {
            0 => {
                let mode = if b.u8() < 200 {
                    GL_COMPILE + b.u8() as u32 % 2
                } else {
                    b.gl_enum()
                };
                glNewList(id, mode);
                // Until glEndList, commands may be compiled rather than executed.
                self.set_in_begin(None);
            }
            1 => glEndList(),
            2 | 3 => glCallList(id),
            4 => {
                let ty = b.pick(&[
                    0x1400, 0x1401, 0x1402, 0x1403, 0x1404, 0x1405, 0x1406, 0x1407, 0x1408, 0x1409,
                    0x1234,
                ]);
                // At most the 16 names the buffer holds (a larger n would be the caller's error).
                let n = if b.u8() < 240 {
                    b.u8() as i32 % 17
                } else {
                    -(b.u8() as i32) - 1
                };
                // Names 0..4 in every encoding: small bytes, and zero upper bytes.
                let names = Guarded::new(64);
                names.fill(|| 0);
                for k in 0..16 {
                    // SAFETY: 16 bytes of the 64.
                    unsafe { *names.ptr().add(k * 4) = b.u8() % 5 };
                }
                let p = if b.u8().is_multiple_of(16) {
                    null()
                } else {
                    names.ptr() as *const GLvoid
                };
                // SAFETY: names holds 64 bytes, 16 names of up to 4 bytes.
                unsafe { glCallLists(n, ty, p) };
                glListBase(b.u8() as u32 % 3);
                names.check("glCallLists' names")?;
            }
            5 => {
                let range = if b.u8() < 200 {
                    b.u8() as i32 % 6 - 1
                } else {
                    b.i32()
                };
                let first = glGenLists(range);
                if first != 0 && range <= 0 {
                    return Err(format!("glGenLists({range}) returned {first}"));
                }
            }
            6 => glDeleteLists(
                id,
                if b.bool() {
                    b.u8() as i32 % 8 - 1
                } else {
                    b.i32()
                },
            ),
            _ => {
                let v = glIsList(id);
                if v > 1 {
                    return Err(format!("glIsList returned {v}"));
                }
            }
        }
        Ok(())
    }

    /// One array pointer into the array storage, or NULL, with arbitrary size, type and stride.
    fn array_pointer(&mut self, b: &mut Bytes) {
        let size = if b.u8() < 230 {
            b.u8() as i32 % 5 + 1
        } else {
            b.i32()
        };
        let ty = b.pick(&[
            0x1400, 0x1401, 0x1402, 0x1403, 0x1404, 0x1405, 0x1406, 0x140A, 0x1234,
        ]);
        let stride = if b.u8() < 240 {
            b.u8() as i32 % (MAX_STRIDE + 1)
        } else {
            -(b.u8() as i32) - 1
        };
        let offset = b.u16() as usize % MAX_ARRAY_OFFSET;
        let p = if b.u8().is_multiple_of(16) {
            null()
        } else {
            self.arrays.ptr().wrapping_add(offset) as *const GLvoid
        };
        match b.u8() % 6 {
            0 => glVertexPointer(size, ty, stride, p),
            1 => glNormalPointer(ty, stride, p),
            2 => glColorPointer(size, ty, stride, p),
            3 => glTexCoordPointer(size, ty, stride, p),
            4 => glEdgeFlagPointer(stride, p),
            _ => {
                let format = 0x2A20 + b.u8() as u32 % 15;
                // SAFETY: the pointer is kept and read only when drawing, inside the storage.
                unsafe { glInterleavedArrays(format, stride, p) }
            }
        }
    }

    /// glDrawArrays / glDrawElements / glArrayElement referencing elements 0..=MAX_INDEX only.
    fn draw_arrays(&mut self, b: &mut Bytes) {
        let mode = if b.u8() < 220 {
            b.u8() as u32 % 10
        } else {
            b.gl_enum()
        };
        match b.u8() % 4 {
            0 => {
                let first = if b.u8() < 240 {
                    b.u8() as i32 % 64
                } else {
                    -(b.u8() as i32) - 1
                };
                let count = if b.u8() < 240 {
                    b.u8() as i32 % (MAX_INDEX - 64)
                } else {
                    -(b.u8() as i32) - 1
                };
                // SAFETY: first + count <= MAX_INDEX: inside every array's storage.
                unsafe { glDrawArrays(mode, first, count) }
            }
            1 | 2 => {
                let ty = b.pick(&[GL_UNSIGNED_BYTE, GL_UNSIGNED_SHORT, GL_UNSIGNED_INT, 0x1234]);
                let count = if b.u8() < 240 {
                    b.u8() as i32 % 200
                } else {
                    -(b.u8() as i32) - 1
                };
                let idx = Guarded::new(200 * 4);
                let base = idx.ptr();
                for k in 0..200 {
                    let v = (b.u16() as u32) % (MAX_INDEX as u32 + 1);
                    // SAFETY: 200 indices of up to 4 bytes fill the buffer exactly.
                    unsafe {
                        match ty {
                            GL_UNSIGNED_BYTE => *base.add(k) = v as u8,
                            GL_UNSIGNED_SHORT => {
                                (base.add(2 * k) as *mut u16).write_unaligned(v as u16)
                            }
                            _ => (base.add(4 * k) as *mut u32).write_unaligned(v),
                        }
                    }
                }
                let p = if b.u8().is_multiple_of(16) {
                    null()
                } else {
                    base as *const GLvoid
                };
                // SAFETY: count <= 200 indices, each <= MAX_INDEX.
                unsafe {
                    if b.bool() {
                        glDrawElements(mode, count, ty, p)
                    } else {
                        glDrawRangeElements(mode, 0, MAX_INDEX as u32, count, ty, p)
                    }
                }
            }
            _ => {
                let n = b.u8() % 20;
                if b.bool() {
                    glBegin(mode);
                }
                for _ in 0..n {
                    let i = if b.u8() < 250 {
                        b.u16() as i32 % (MAX_INDEX + 1)
                    } else {
                        -1
                    };
                    // SAFETY: i <= MAX_INDEX.
                    unsafe { glArrayElement(i) };
                }
                glEnd();
                if let Some(c) = self.ctx() {
                    if c.in_begin.is_some() {
                        c.in_begin = Some(false);
                    }
                }
            }
        }
    }

    fn osmesa(&mut self, b: &mut Bytes) -> Result<(), Failure> {
        match b.u8() % 4 {
            0 => {
                let pname = b.pick(&[OSMESA_ROW_LENGTH, OSMESA_Y_UP, 0x1234]);
                // Row lengths up to the buffer's 64 pixels only (a longer one needs a
                // larger buffer; a shorter one than the width overlaps rows, as in Mesa).
                let v = if pname == OSMESA_ROW_LENGTH {
                    b.small(BUF_W)
                } else {
                    b.i32()
                };
                if pname != OSMESA_ROW_LENGTH || v <= BUF_W {
                    OSMesaPixelStore(pname, v)
                }
            }
            1 => {
                let mut v = 0x5A5A_5A5A;
                let p = if b.u8().is_multiple_of(16) {
                    null_mut()
                } else {
                    &mut v as *mut i32
                };
                // SAFETY: p is NULL or one int.
                unsafe { OSMesaGetIntegerv(b.gl_enum() as i32, p) };
            }
            2 => {
                let (mut w, mut h, mut bpv) = (0, 0, 0);
                let mut p: *mut GLvoid = null_mut();
                let c = self.current.map_or(null_mut(), |i| self.ctxs[i].ctx);
                // SAFETY: all out pointers are valid; c is NULL or live.
                let ok = unsafe { OSMesaGetDepthBuffer(c, &mut w, &mut h, &mut bpv, &mut p) };
                if ok == GL_TRUE && (p.is_null() || w <= 0 || h <= 0 || !(bpv == 2 || bpv == 4)) {
                    return Err(format!(
                        "OSMesaGetDepthBuffer: {w} x {h}, {bpv} bytes, {p:?}"
                    ));
                }
            }
            _ => {
                let (mut w, mut h, mut f) = (0, 0, 0);
                let mut p: *mut GLvoid = null_mut();
                let c = self.current.map_or(null_mut(), |i| self.ctxs[i].ctx);
                // SAFETY: all out pointers are valid; c is NULL or live.
                unsafe { OSMesaGetColorBuffer(c, &mut w, &mut h, &mut f, &mut p) };
            }
        }
        Ok(())
    }

    /// Bind, rebind at another size, switch context, unbind, or an invalid bind.
    fn bind_op(&mut self, b: &mut Bytes) -> Result<(), Failure> {
        match b.u8() % 5 {
            0 | 1 => {
                let i = b.u8() as usize % 2;
                let (w, h) = (
                    b.small(BUF_W - 1).clamp(1, BUF_W),
                    b.small(BUF_H - 1).clamp(1, BUF_H),
                );
                if !self.ctxs[i].bind(w, h) {
                    return Err(format!("binding context {i} at {w} x {h} failed"));
                }
                self.current = Some(i);
            }
            2 => {
                // SAFETY: a null context unbinds.
                unsafe { OSMesaMakeCurrent(null_mut(), null_mut(), 0, 0, 0) };
                self.current = None;
            }
            _ => {
                // Invalid: refused, binding unchanged.
                let Some(i) = self.current else { return Ok(()) };
                let (w, h, ty, buf) = match b.u8() % 4 {
                    0 => (0, 8, self.ctxs[i].ty, self.ctxs[i].buf.ptr()),
                    1 => (8, -3, self.ctxs[i].ty, self.ctxs[i].buf.ptr()),
                    2 => (16385, 1, self.ctxs[i].ty, self.ctxs[i].buf.ptr()),
                    _ => (8, 8, self.ctxs[i].ty, null_mut()),
                };
                // SAFETY: invalid arguments are refused before the buffer is used.
                let ok =
                    unsafe { OSMesaMakeCurrent(self.ctxs[i].ctx, buf as *mut GLvoid, ty, w, h) };
                if ok != GL_FALSE {
                    return Err(format!(
                        "OSMesaMakeCurrent accepted {w} x {h}, buffer {buf:?}"
                    ));
                }
                if OSMesaGetCurrentContext() != self.ctxs[i].ctx {
                    return Err("a refused OSMesaMakeCurrent changed the current context".into());
                }
            }
        }
        let want = self.current.map_or(null_mut(), |i| self.ctxs[i].ctx);
        if OSMesaGetCurrentContext() != want {
            return Err("OSMesaGetCurrentContext disagrees with the bindings made".into());
        }
        Ok(())
    }

    /// A call whose error the spec names, after bringing the context to a known
    /// state (no display list being compiled, outside glBegin/glEnd, no error).
    fn probe(&mut self, b: &mut Bytes) -> Result<(), Failure> {
        if self.current.is_none() {
            return Ok(());
        }
        glEnd();
        glEndList();
        glEnd();
        for _ in 0..4 {
            let e = glGetError();
            if !valid_error(e) {
                return Err(format!("glGetError returned {e:#x}"));
            }
        }
        if self.query_int(GL_MATRIX_MODE).is_none() {
            return Err(
                "glGetIntegerv(GL_MATRIX_MODE) wrote nothing after glEnd and glEndList".into(),
            );
        }
        self.set_in_begin(Some(false));
        self.drain_errors()?;
        let expect = |what: &str, want: u32| -> Result<(), Failure> {
            let got = glGetError();
            if got != want {
                return Err(format!("{what}: glGetError {got:#x}, expected {want:#x}"));
            }
            let again = glGetError();
            if again != GL_NO_ERROR {
                return Err(format!("{what}: a second glGetError returned {again:#x}"));
            }
            Ok(())
        };
        match b.u8() % 6 {
            0 => {
                glEnable(0xFFFF_0000 | b.u8() as u32);
                expect("glEnable(invalid)", GL_INVALID_ENUM)?;
            }
            1 => {
                let mut before = [0f32; 4];
                let mut after = [1f32; 4];
                // SAFETY: 4 floats each; NULL is the case tested.
                unsafe {
                    glGetLightfv(GL_LIGHT0, GL_DIFFUSE, before.as_mut_ptr());
                    glLightfv(GL_LIGHT0, GL_DIFFUSE, null());
                }
                expect("glLightfv(NULL)", GL_INVALID_VALUE)?;
                // SAFETY: 4 floats.
                unsafe { glGetLightfv(GL_LIGHT0, GL_DIFFUSE, after.as_mut_ptr()) };
                if before.map(f32::to_bits) != after.map(f32::to_bits) {
                    return Err(format!(
                        "glLightfv(NULL) changed the light: {before:?} -> {after:?}"
                    ));
                }
            }
            2 => {
                glEnd();
                expect("glEnd outside glBegin", GL_INVALID_OPERATION)?;
            }
            3 => {
                let before = self.query_int(GL_MATRIX_MODE);
                glMatrixMode(0x1234);
                expect("glMatrixMode(invalid)", GL_INVALID_ENUM)?;
                if self.query_int(GL_MATRIX_MODE) != before {
                    return Err("glMatrixMode(invalid) changed the matrix mode".into());
                }
            }
            4 => {
                let before = glIsEnabled(GL_LIGHTING);
                glBegin(GL_POINTS);
                glEnable(GL_LIGHTING);
                glDisable(GL_LIGHTING);
                glEnd();
                expect("glEnable between glBegin and glEnd", GL_INVALID_OPERATION)?;
                if glIsEnabled(GL_LIGHTING) != before {
                    return Err("glEnable between glBegin and glEnd changed GL_LIGHTING".into());
                }
            }
            _ => {
                let mode = self.query_int(GL_MATRIX_MODE);
                glMatrixMode(GL_MODELVIEW);
                let depth = self.query_int(GL_MODELVIEW_STACK_DEPTH).unwrap_or(1);
                let max = self.query_int(GL_MAX_MODELVIEW_STACK_DEPTH).unwrap_or(32);
                for _ in depth..max {
                    glPushMatrix();
                }
                expect("glPushMatrix up to the maximum depth", GL_NO_ERROR)?;
                glPushMatrix();
                expect("glPushMatrix on a full stack", GL_STACK_OVERFLOW)?;
                if self.query_int(GL_MODELVIEW_STACK_DEPTH) != Some(max) {
                    return Err("an overflowing glPushMatrix changed the depth".into());
                }
                for _ in depth..max {
                    glPopMatrix();
                }
                if let Some(m) = mode {
                    glMatrixMode(m as u32);
                }
                expect("popping back", GL_NO_ERROR)?;
            }
        }
        let _ = GL_OUT_OF_MEMORY;
        Ok(())
    }
}

fn light_fv(light: u32, pname: u32, v: [f32; 4]) {
    // SAFETY: 4 floats, the most a light parameter takes.
    unsafe { glLightfv(light, pname, v.as_ptr()) }
}
