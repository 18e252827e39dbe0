//! The OSMesa offscreen-context API (Mesa's `GL/osmesa.h`): contexts that render
//! into a buffer the client owns.
//!
//! A client buffer of the framebuffer's own layout (`OSMESA_RGBA`,
//! `GL_UNSIGNED_BYTE`, `OSMESA_Y_UP` 1, rows `width` pixels apart) is the
//! colour buffer itself, as in Mesa's OSMesa: it is drawn into directly
//! (`raster::color_buffer`), and `glFlush`/`glFinish` only wait for the drawing.
//! Any other buffer is filled from the context's own colour buffer at `glFlush`
//! and `glFinish`, converted to the context's pixel format, bottom row first
//! unless `OSMESA_Y_UP` is set to 0, with `OSMESA_ROW_LENGTH` pixels per row; a
//! frame's last bin drawn in bands has each band's rows copied by the task that
//! drew them.

use super::current::{current_ptr, set_current};
use super::enums::*;
use super::types::*;
use crate::core::context::MAX_VIEWPORT_DIM;
use crate::core::Context;
use libc::c_void;

pub const OSMESA_RGBA: GLenum = GL_RGBA;
pub const OSMESA_BGRA: GLenum = 0x1;
pub const OSMESA_ARGB: GLenum = 0x2;
pub const OSMESA_RGB: GLenum = GL_RGB;
pub const OSMESA_BGR: GLenum = 0x4;
pub const OSMESA_RGB_565: GLenum = 0x5;
pub const OSMESA_ROW_LENGTH: GLint = 0x10;
pub const OSMESA_Y_UP: GLint = 0x11;
pub const OSMESA_WIDTH: GLint = 0x20;
pub const OSMESA_HEIGHT: GLint = 0x21;
pub const OSMESA_FORMAT: GLint = 0x22;
pub const OSMESA_TYPE: GLint = 0x23;
pub const OSMESA_MAX_WIDTH: GLint = 0x24;
pub const OSMESA_MAX_HEIGHT: GLint = 0x25;
pub const OSMESA_DEPTH_BITS: GLint = 0x30;
pub const OSMESA_STENCIL_BITS: GLint = 0x31;
pub const OSMESA_ACCUM_BITS: GLint = 0x32;
pub const OSMESA_PROFILE: GLint = 0x33;
pub const OSMESA_CORE_PROFILE: GLint = 0x34;
pub const OSMESA_COMPAT_PROFILE: GLint = 0x35;
pub const OSMESA_CONTEXT_MAJOR_VERSION: GLint = 0x36;
pub const OSMESA_CONTEXT_MINOR_VERSION: GLint = 0x37;

/// An OSMesa context: the GL context plus its binding to a client buffer.
pub struct OsContext {
    pub gl: Context,
    pub format: GLenum,
    pub depth_bits: GLint,
    pub stencil_bits: GLint,
    pub accum_bits: GLint,
    buffer: *mut u8,
    buffer_type: GLenum,
    width: GLint,
    height: GLint,
    row_length: GLint,
    y_up: bool,
    /// The viewport is set to the buffer size the first time the context is bound.
    bound_once: bool,
    /// 16-bit copy of the depth buffer handed out by `OSMesaGetDepthBuffer`.
    depth16: Vec<u16>,
    /// Client vertex arrays (raw client pointers: C-layer state).
    pub arrays: super::gl::arrays::ClientArrays,
    pub client_stack: Vec<super::gl::arrays::ClientAttribs>,
}

pub type OSMesaContext = *mut OsContext;
pub type OSMESAproc = Option<unsafe extern "C" fn()>;

impl OsContext {
    fn bytes_per_pixel(&self) -> usize {
        match self.format {
            OSMESA_RGB | OSMESA_BGR => 3,
            OSMESA_RGB_565 => 2,
            _ => 4,
        }
    }

    /// Whether the client buffer's layout is the framebuffer's, so that it can
    /// be the colour buffer itself.
    fn direct(&self) -> bool {
        !self.buffer.is_null()
            && self.format == OSMESA_RGBA
            && self.buffer_type == GL_UNSIGNED_BYTE
            && self.y_up
            && (self.row_length == 0 || self.row_length == self.width)
    }

    /// Makes the client buffer the colour buffer when its layout allows
    /// ([`OsContext::direct`]), else gives the framebuffer pixels of its own
    /// (kept if it has them): a copy of lent ones while they are the bound
    /// buffer's, fresh ones when `moved` (the binding has moved to other
    /// memory: the old buffer is never read again, the client may have freed
    /// it). Waits for the drawing queued so far.
    fn bind_color(&mut self, moved: bool) {
        let direct = self.direct();
        let n = self.width.max(0) as usize * self.height.max(0) as usize;
        let fb = self.gl.fb.get();
        match std::ptr::NonNull::new(self.buffer as *mut [u8; 4]) {
            // SAFETY: OSMesaMakeCurrent's contract: the buffer holds width *
            // height RGBA8 pixels (`direct`) and outlives the binding; the
            // context waits for its drawing before the binding moves or ends
            // (here, `finish_current`, `FrameSlot`'s drop).
            Some(ptr) if direct => unsafe { fb.color.lend(ptr, n) },
            _ if moved && fb.color.is_lent() => fb.color.zero_fill(n),
            _ => fb.color.keep(),
        }
    }

    /// Brings the client buffer up to date (glFlush/glFinish), once everything
    /// queued is drawn: nothing more when it is the colour buffer, else the
    /// framebuffer copied into it. Rows reach the buffer as they are finished:
    /// a last bin drawn in bands has each band's rows copied by the task that
    /// drew it, while they are in its cache (`FrameSlot::get_then`).
    pub(crate) fn copy_out(&mut self) {
        if self.buffer.is_null() {
            return;
        }
        if self.direct() {
            if !self.gl.fb.get().color.is_lent() {
                // Pixels of its own after all (a framebuffer started anew):
                // lending the buffer copies them there.
                self.bind_color(false);
            }
            return;
        }
        let (fw, fh) = (self.gl.fb.width(), self.gl.fb.height());
        let (w, h) = (fw.min(self.width), fh.min(self.height));
        if w <= 0 || h <= 0 {
            return;
        }
        let row_len = if self.row_length > 0 {
            self.row_length
        } else {
            self.width
        } as usize;
        let rows = ClientRows {
            addr: self.buffer as usize,
            bpp: self.bytes_per_pixel(),
            row_len,
            height: self.height as usize,
            fb_width: fw as usize,
            w: w as usize,
            h,
            y_up: self.y_up,
            format: self.format,
        };
        let copy = |y0: i32, y1: i32, pixels: &[[u8; 4]]| rows.copy(y0, y1, pixels);
        if row_len >= self.width as usize {
            // Rows of the buffer do not overlap: bands may copy theirs at once.
            self.gl.fb.get_then(&copy);
        } else {
            // Rows overlap (OSMESA_ROW_LENGTH below the width, as Mesa allows):
            // one after another, later rows over earlier ones.
            let fb = self.gl.fb.get();
            copy(0, fb.height, &fb.color);
        }
    }
}

/// Where the framebuffer's rows go in the client buffer, and in what format.
struct ClientRows {
    /// The client buffer's address (an integer, so that band tasks may share it).
    addr: usize,
    bpp: usize,
    /// Pixels from one row's start to the next's.
    row_len: usize,
    /// The buffer's rows.
    height: usize,
    /// Pixels per framebuffer row.
    fb_width: usize,
    /// The pixels and rows copied (the framebuffer's within the buffer's).
    w: usize,
    h: i32,
    y_up: bool,
    format: GLenum,
}

impl ClientRows {
    /// Copies rows `y0..y1` (`pixels`: those whole rows of the framebuffer,
    /// bottom first) into the client buffer, converted to its format.
    fn copy(&self, y0: i32, y1: i32, pixels: &[[u8; 4]]) {
        for y in y0.max(0)..y1.min(self.h) {
            let at = (y - y0) as usize * self.fb_width;
            let src = &pixels[at..at + self.w];
            let dy = if self.y_up {
                y as usize
            } else {
                self.height - 1 - y as usize
            };
            // SAFETY: OSMesaMakeCurrent's contract: the client buffer holds at
            // least row_length (or width) * height pixels of this format and
            // outlives the binding, so row dy's first w pixels are in it; each
            // row is written by one caller at a time (bands copy disjoint rows
            // at once only when rows do not overlap).
            let row = unsafe {
                std::slice::from_raw_parts_mut(
                    (self.addr as *mut u8).add(dy * self.row_len * self.bpp),
                    self.w * self.bpp,
                )
            };
            convert_row(self.format, src, row);
        }
    }
}

/// One row of RGBA8 pixels `src` into `dst`, in the client's `format`.
fn convert_row(format: GLenum, src: &[[u8; 4]], dst: &mut [u8]) {
    match format {
        OSMESA_BGRA => dst
            .chunks_exact_mut(4)
            .zip(src)
            .for_each(|(d, s)| d.copy_from_slice(&[s[2], s[1], s[0], s[3]])),
        OSMESA_ARGB => dst
            .chunks_exact_mut(4)
            .zip(src)
            .for_each(|(d, s)| d.copy_from_slice(&[s[3], s[0], s[1], s[2]])),
        OSMESA_RGB => dst
            .chunks_exact_mut(3)
            .zip(src)
            .for_each(|(d, s)| d.copy_from_slice(&s[..3])),
        OSMESA_BGR => dst
            .chunks_exact_mut(3)
            .zip(src)
            .for_each(|(d, s)| d.copy_from_slice(&[s[2], s[1], s[0]])),
        OSMESA_RGB_565 => dst.chunks_exact_mut(2).zip(src).for_each(|(d, s)| {
            let v = ((s[0] as u16 >> 3) << 11) | ((s[1] as u16 >> 2) << 5) | (s[2] as u16 >> 3);
            d.copy_from_slice(&v.to_ne_bytes())
        }),
        _ => dst.copy_from_slice(src.as_flattened()),
    }
}

fn create(
    format: GLenum,
    depth: GLint,
    stencil: GLint,
    accum: GLint,
    share: OSMesaContext,
) -> OSMesaContext {
    let _ = share;
    if !matches!(
        format,
        OSMESA_RGBA | OSMESA_BGRA | OSMESA_ARGB | OSMESA_RGB | OSMESA_BGR | OSMESA_RGB_565
    ) {
        return std::ptr::null_mut();
    }
    let depth_bits = match depth {
        d if d <= 0 => 0,
        d if d <= 16 => 16,
        d if d <= 24 => 24,
        _ => 32,
    };
    super::fork::register();
    let mut gl = Context::new(0, 0, depth_bits as u32);
    // GL_LITE_LIGHTING selects the lighting method (compiled, general, approx,
    // perpixel); an unknown name keeps the default and says so once.
    if let Ok(name) = std::env::var("GL_LITE_LIGHTING") {
        match crate::core::context::LightingPath::from_name(&name) {
            Some(path) => gl.lighting_path = path,
            None => eprintln!(
                "gl_lite: GL_LITE_LIGHTING={name:?} is not one of compiled, general, approx, perpixel; using compiled"
            ),
        }
    }
    let ctx = OsContext {
        gl,
        format,
        depth_bits,
        stencil_bits: if stencil > 0 { 8 } else { 0 },
        accum_bits: if accum > 0 { 16 } else { 0 },
        buffer: std::ptr::null_mut(),
        buffer_type: GL_UNSIGNED_BYTE,
        width: 0,
        height: 0,
        row_length: 0,
        y_up: true,
        bound_once: false,
        depth16: Vec::new(),
        arrays: Default::default(),
        client_stack: Vec::new(),
    };
    Box::into_raw(Box::new(ctx))
}

/// `OSMesaCreateContext(format, sharelist)`: 24 bits of depth and 8 of stencil, as Mesa.
#[no_mangle]
pub extern "C" fn OSMesaCreateContext(format: GLenum, sharelist: OSMesaContext) -> OSMesaContext {
    std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| {
        create(format, 24, 8, 0, sharelist)
    }))
    .unwrap_or(std::ptr::null_mut())
}

#[no_mangle]
pub extern "C" fn OSMesaCreateContextExt(
    format: GLenum,
    depth_bits: GLint,
    stencil_bits: GLint,
    accum_bits: GLint,
    sharelist: OSMesaContext,
) -> OSMesaContext {
    std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| {
        create(format, depth_bits, stencil_bits, accum_bits, sharelist)
    }))
    .unwrap_or(std::ptr::null_mut())
}

/// `OSMesaCreateContextAttribs`: a zero-terminated list of (attribute, value) pairs.
///
/// # Safety
/// `attrib_list` must be null or a zero-terminated array of pairs.
#[no_mangle]
pub unsafe extern "C" fn OSMesaCreateContextAttribs(
    attrib_list: *const GLint,
    sharelist: OSMesaContext,
) -> OSMesaContext {
    let (mut format, mut depth, mut stencil, mut accum) = (OSMESA_RGBA, 24, 8, 0);
    if !attrib_list.is_null() {
        let mut i = 0;
        loop {
            // SAFETY: the caller's list is zero-terminated; we stop at the terminator.
            let attr = unsafe { *attrib_list.add(i) };
            if attr == 0 {
                break;
            }
            // SAFETY: every attribute is followed by its value.
            let val = unsafe { *attrib_list.add(i + 1) };
            match attr {
                OSMESA_FORMAT => format = val as GLenum,
                OSMESA_DEPTH_BITS => depth = val,
                OSMESA_STENCIL_BITS => stencil = val,
                OSMESA_ACCUM_BITS => accum = val,
                OSMESA_PROFILE => {
                    if val != OSMESA_COMPAT_PROFILE {
                        return std::ptr::null_mut();
                    }
                }
                OSMESA_CONTEXT_MAJOR_VERSION => {
                    if val > 1 {
                        return std::ptr::null_mut();
                    }
                }
                OSMESA_CONTEXT_MINOR_VERSION => {}
                _ => return std::ptr::null_mut(),
            }
            i += 2;
        }
    }
    OSMesaCreateContextExt(format, depth, stencil, accum, sharelist)
}

/// Waits for the drawing queued by the calling thread's current context, if it
/// has one.
fn finish_current() {
    let p = current_ptr();
    if !p.is_null() {
        // SAFETY: the current pointer is a live context (see current.rs).
        unsafe { &mut *p }.gl.fb.get();
    }
}

/// # Safety
/// `ctx` must be null or a context from `OSMesaCreateContext*` not yet destroyed.
#[no_mangle]
pub unsafe extern "C" fn OSMesaDestroyContext(ctx: OSMesaContext) {
    if ctx.is_null() {
        return;
    }
    if current_ptr() == ctx {
        set_current(std::ptr::null_mut());
    }
    // SAFETY: ctx came from Box::into_raw in create() and is destroyed once (caller's contract).
    drop(unsafe { Box::from_raw(ctx) });
}

/// Binds `ctx` to the client buffer `buffer` of `width` x `height` pixels of
/// `type` (GL_UNSIGNED_BYTE; GL_UNSIGNED_SHORT_5_6_5 for OSMESA_RGB_565).
///
/// # Safety
/// `ctx` must be null or a live context; `buffer` must hold the image and outlive the binding.
#[no_mangle]
pub unsafe extern "C" fn OSMesaMakeCurrent(
    ctx: OSMesaContext,
    buffer: *mut c_void,
    type_: GLenum,
    width: GLsizei,
    height: GLsizei,
) -> GLboolean {
    if ctx.is_null() {
        finish_current();
        set_current(std::ptr::null_mut());
        return GL_TRUE;
    }
    // SAFETY: ctx is a live context per the caller's contract and not aliased on this thread.
    let os = unsafe { &mut *ctx };
    let type_ok = match os.format {
        OSMESA_RGB_565 => type_ == GL_UNSIGNED_SHORT_5_6_5,
        _ => type_ == GL_UNSIGNED_BYTE,
    };
    if buffer.is_null()
        || !type_ok
        || width < 1
        || height < 1
        || width > MAX_VIEWPORT_DIM
        || height > MAX_VIEWPORT_DIM
    {
        return GL_FALSE;
    }
    // The drawing of the context current so far reaches its buffer before
    // the binding changes (Mesa flushes it too): the client may free the
    // buffer once it is unbound.
    finish_current();
    let moved = os.buffer != buffer as *mut u8;
    let rebound = moved || os.width != width || os.height != height;
    os.buffer = buffer as *mut u8;
    os.buffer_type = type_;
    os.width = width;
    os.height = height;
    // Lent first: a framebuffer resized keeps lent pixels of its new size.
    os.bind_color(moved);
    os.gl.fb.resize(width, height);
    if rebound {
        // Pages the frames will write, faulted in together (see `prefault`);
        // binding the same buffer again finds them there.
        let fb = os.gl.fb.get();
        if !fb.color.is_lent() {
            let _ =
                super::prefault::for_write(fb.color.as_mut_ptr() as *mut u8, 4 * fb.color.len());
        }
        let _ = super::prefault::for_write(fb.depth.as_mut_ptr() as *mut u8, 4 * fb.depth.len());
        let row_len = if os.row_length > 0 {
            os.row_length
        } else {
            width
        } as usize;
        let extent = ((height as usize - 1) * row_len + width as usize) * os.bytes_per_pixel();
        let _ = super::prefault::for_write(os.buffer, extent);
    }
    if !os.bound_once {
        os.bound_once = true;
        let _ = os.gl.set_viewport(0, 0, width, height);
        os.gl.fragment.scissor = [0, 0, width, height];
    }
    set_current(ctx);
    GL_TRUE
}

#[no_mangle]
pub extern "C" fn OSMesaGetCurrentContext() -> OSMesaContext {
    current_ptr()
}

#[no_mangle]
pub extern "C" fn OSMesaPixelStore(pname: GLint, value: GLint) {
    let p = current_ptr();
    if p.is_null() {
        return;
    }
    // SAFETY: the current pointer is a live context (see current.rs).
    let os = unsafe { &mut *p };
    match pname {
        OSMESA_ROW_LENGTH if value >= 0 => {
            os.row_length = value;
            os.bind_color(false);
        }
        OSMESA_Y_UP => {
            os.y_up = value != 0;
            os.bind_color(false);
        }
        _ => super::current::raise(
            &mut os.gl,
            "OSMesaPixelStore",
            crate::core::GlError::InvalidEnum,
        ),
    }
}

/// # Safety
/// `value` must be null or point to writable storage for one GLint.
#[no_mangle]
pub unsafe extern "C" fn OSMesaGetIntegerv(pname: GLint, value: *mut GLint) {
    let p = current_ptr();
    if p.is_null() || value.is_null() {
        return;
    }
    // SAFETY: the current pointer is a live context (see current.rs).
    let os = unsafe { &mut *p };
    let v = match pname {
        OSMESA_WIDTH => os.width,
        OSMESA_HEIGHT => os.height,
        OSMESA_FORMAT => os.format as GLint,
        OSMESA_TYPE => os.buffer_type as GLint,
        OSMESA_ROW_LENGTH => os.row_length,
        OSMESA_Y_UP => os.y_up as GLint,
        OSMESA_MAX_WIDTH | OSMESA_MAX_HEIGHT => MAX_VIEWPORT_DIM,
        OSMESA_DEPTH_BITS => os.depth_bits,
        OSMESA_STENCIL_BITS => os.stencil_bits,
        OSMESA_ACCUM_BITS => os.accum_bits,
        _ => {
            super::current::raise(
                &mut os.gl,
                "OSMesaGetIntegerv",
                crate::core::GlError::InvalidEnum,
            );
            return;
        }
    };
    // SAFETY: value is non-null and writable per the caller's contract.
    unsafe { *value = v };
}

/// The depth buffer: 2 bytes per value for 16-bit depth (a copy made now), else 4
/// (the live buffer, values in the low `depth_bits` bits).
///
/// # Safety
/// Out pointers must be null or writable; `c` null or a live context.
#[no_mangle]
pub unsafe extern "C" fn OSMesaGetDepthBuffer(
    c: OSMesaContext,
    width: *mut GLint,
    height: *mut GLint,
    bytes_per_value: *mut GLint,
    buffer: *mut *mut c_void,
) -> GLboolean {
    if c.is_null()
        || width.is_null()
        || height.is_null()
        || bytes_per_value.is_null()
        || buffer.is_null()
    {
        return GL_FALSE;
    }
    // SAFETY: c is a live context per the caller's contract.
    let os = unsafe { &mut *c };
    let fb = os.gl.fb.get();
    let (w, h, bpv, ptr): (GLint, GLint, GLint, *mut c_void) = if fb.has_depth() {
        if os.depth_bits == 16 {
            os.depth16.clear();
            os.depth16.extend(fb.depth.iter().map(|&d| d as u16));
            (
                fb.width,
                fb.height,
                2,
                os.depth16.as_mut_ptr() as *mut c_void,
            )
        } else {
            (fb.width, fb.height, 4, fb.depth.as_mut_ptr() as *mut c_void)
        }
    } else {
        (0, 0, 0, std::ptr::null_mut())
    };
    // SAFETY: all out pointers were checked non-null and are writable per the contract.
    unsafe {
        *width = w;
        *height = h;
        *bytes_per_value = bpv;
        *buffer = ptr;
    }
    (!ptr.is_null()) as GLboolean
}

/// # Safety
/// Out pointers must be null or writable; `c` null or a live context.
#[no_mangle]
pub unsafe extern "C" fn OSMesaGetColorBuffer(
    c: OSMesaContext,
    width: *mut GLint,
    height: *mut GLint,
    format: *mut GLint,
    buffer: *mut *mut c_void,
) -> GLboolean {
    if c.is_null() || width.is_null() || height.is_null() || format.is_null() || buffer.is_null() {
        return GL_FALSE;
    }
    // SAFETY: c is a live context per the caller's contract.
    let os = unsafe { &*c };
    // SAFETY: all out pointers were checked non-null and are writable per the contract.
    unsafe {
        *width = os.width;
        *height = os.height;
        *format = os.format as GLint;
        *buffer = os.buffer as *mut c_void;
    }
    (!os.buffer.is_null()) as GLboolean
}

/// # Safety
/// `funcname` must be null or a NUL-terminated string.
#[no_mangle]
pub unsafe extern "C" fn OSMesaGetProcAddress(funcname: *const libc::c_char) -> OSMESAproc {
    if funcname.is_null() {
        return None;
    }
    // SAFETY: NUL-terminated per the caller's contract.
    let name = unsafe { std::ffi::CStr::from_ptr(funcname) };
    super::procs::lookup(name.to_bytes())
}

/// Accepted for compatibility; colours are always clamped in this implementation.
#[no_mangle]
pub extern "C" fn OSMesaColorClamp(_enable: GLboolean) {}

/// Accepted for compatibility; no post-processing filters exist.
///
/// # Safety
/// No pointer is dereferenced.
#[no_mangle]
pub unsafe extern "C" fn OSMesaPostprocess(
    _osmesa: OSMesaContext,
    _filter: *const libc::c_char,
    _enable_value: libc::c_uint,
) {
}
