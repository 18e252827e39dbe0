//! A GLUT window's framebuffer: an OSMesa context (`crate::ffi::osmesa`) rendering into an
//! RGBA buffer owned here, bottom row first (OSMesa's default). Every OSMesa call the GLUT
//! subset makes is in this file.

use crate::ffi::osmesa::{self, OSMesaContext};

const OSMESA_RGBA: u32 = 0x1908;
const GL_UNSIGNED_BYTE: u32 = 0x1401;

/// The context and the colour buffer it renders into.
pub struct Offscreen {
    ctx: OSMesaContext,
    buf: Vec<u8>,
    width: i32,
    height: i32,
}

impl Offscreen {
    /// A context with the requested depth/stencil/accumulation bits and a `w`x`h` buffer
    /// cleared to black, or `None` when OSMesa refuses.
    pub fn new(depth: i32, stencil: i32, accum: i32, w: i32, h: i32) -> Option<Offscreen> {
        let ctx = osmesa::OSMesaCreateContextExt(
            OSMESA_RGBA,
            depth,
            stencil,
            accum,
            std::ptr::null_mut(),
        );
        if ctx.is_null() {
            return None;
        }
        let (w, h) = (w.max(1), h.max(1));
        Some(Offscreen {
            ctx,
            buf: vec![0u8; w as usize * h as usize * 4],
            width: w,
            height: h,
        })
    }

    /// Binds the context to this buffer on the calling thread.
    pub fn make_current(&mut self) -> bool {
        // SAFETY: `buf` holds width*height RGBA texels and lives (unmoved: it is only
        // replaced by `resize`, which re-binds) as long as the context uses it.
        unsafe {
            osmesa::OSMesaMakeCurrent(
                self.ctx,
                self.buf.as_mut_ptr() as *mut _,
                GL_UNSIGNED_BYTE,
                self.width,
                self.height,
            ) != 0
        }
    }

    /// Replaces the buffer with a `w`x`h` one (contents lost) and re-binds. The
    /// old buffer is freed only once the binding has moved (the drawing queued
    /// into it finished first); when OSMesa refuses the new size the window
    /// keeps the old buffer and size.
    pub fn resize(&mut self, w: i32, h: i32) -> bool {
        let (w, h) = (w.max(1), h.max(1));
        let new = vec![0u8; w as usize * h as usize * 4];
        let old = (
            std::mem::replace(&mut self.buf, new),
            self.width,
            self.height,
        );
        (self.width, self.height) = (w, h);
        if self.make_current() {
            return true;
        }
        (self.buf, self.width, self.height) = old;
        false
    }

    pub fn size(&self) -> (i32, i32) {
        (self.width, self.height)
    }

    /// The RGBA pixels, bottom row first. Call after glFinish.
    pub fn pixels(&self) -> &[u8] {
        &self.buf
    }
}

impl Drop for Offscreen {
    fn drop(&mut self) {
        // SAFETY: `ctx` came from OSMesaCreateContextExt and is destroyed once.
        unsafe { osmesa::OSMesaDestroyContext(self.ctx) };
    }
}
