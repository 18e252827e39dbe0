//! GLUT's state: initial window parameters, windows with their callbacks, the idle callback,
//! the clock and timers, menus. GLUT is single-threaded; the state is per thread and only
//! borrowed briefly, never while a user callback runs (callbacks may call back into GLUT).

use super::clock::Clock;
use super::offscreen::Offscreen;
use std::cell::RefCell;
use std::collections::HashSet;
use std::os::raw::{c_int, c_uchar};

pub type VoidCb = extern "C" fn();
pub type IntCb = extern "C" fn(c_int);
pub type Int2Cb = extern "C" fn(c_int, c_int);
pub type Int3Cb = extern "C" fn(c_int, c_int, c_int);
pub type Int4Cb = extern "C" fn(c_int, c_int, c_int, c_int);
pub type KeyCb = extern "C" fn(c_uchar, c_int, c_int);

/// Per-window callbacks (GLUT 3 specification chapter 7).
#[derive(Clone, Copy, Default)]
pub struct Callbacks {
    pub display: Option<VoidCb>,
    pub reshape: Option<Int2Cb>,
    pub keyboard: Option<KeyCb>,
    pub keyboard_up: Option<KeyCb>,
    pub special: Option<Int3Cb>,
    pub special_up: Option<Int3Cb>,
    pub mouse: Option<Int4Cb>,
    pub motion: Option<Int2Cb>,
    pub passive_motion: Option<Int2Cb>,
    pub visibility: Option<IntCb>,
    pub window_status: Option<IntCb>,
    pub entry: Option<IntCb>,
    pub close: Option<VoidCb>,
    pub position: Option<Int2Cb>,
    pub mouse_wheel: Option<Int4Cb>,
}

pub const GLUT_DOUBLE: u32 = 0x0002;
pub const GLUT_ACCUM: u32 = 0x0004;
pub const GLUT_DEPTH: u32 = 0x0010;
pub const GLUT_STENCIL: u32 = 0x0020;

/// A window: an offscreen framebuffer plus its callbacks.
pub struct Window {
    pub id: i32,
    pub title: String,
    pub mode: u32,
    pub x: i32,
    pub y: i32,
    pub fb: Offscreen,
    pub cb: Callbacks,
    /// A redisplay was posted (initially true, like the first expose).
    pub redisplay: bool,
    /// A size requested by glutReshapeWindow, applied before the next frame.
    pub pending_size: Option<(i32, i32)>,
    /// The frame as it ended (at glutSwapBuffers or after the display callback), RGBA
    /// bottom row first.
    pub frame: Option<Vec<u8>>,
    /// Whether the current display callback already ended its frame with glutSwapBuffers.
    pub swapped: bool,
    /// glutSetWindowData's pointer (kept as an address; never dereferenced here).
    pub data: usize,
}

/// Depth bits for a display mode: 24 with GLUT_DEPTH (what Mesa's GLX visuals offer).
pub fn depth_bits(mode: u32) -> i32 {
    if mode & GLUT_DEPTH != 0 {
        24
    } else {
        0
    }
}

/// Stencil bits for a display mode.
pub fn stencil_bits(mode: u32) -> i32 {
    if mode & GLUT_STENCIL != 0 {
        8
    } else {
        0
    }
}

/// Accumulation bits per channel for a display mode.
pub fn accum_bits(mode: u32) -> i32 {
    if mode & GLUT_ACCUM != 0 {
        16
    } else {
        0
    }
}

impl Window {
    pub fn double_buffered(&self) -> bool {
        self.mode & GLUT_DOUBLE != 0
    }
    pub fn depth_bits(&self) -> i32 {
        depth_bits(self.mode)
    }
    pub fn stencil_bits(&self) -> i32 {
        stencil_bits(self.mode)
    }
    pub fn accum_bits(&self) -> i32 {
        accum_bits(self.mode)
    }
}

/// A menu: accepted and remembered, never shown.
#[derive(Clone, Default)]
pub struct Menu {
    pub id: i32,
    /// glutSetMenuData's pointer (kept as an address; never dereferenced here).
    pub data: usize,
    pub callback: Option<IntCb>,
    pub entries: Vec<(String, i32)>,
}

pub struct Glut {
    pub initialized: bool,
    pub init_size: (i32, i32),
    pub init_pos: (i32, i32),
    pub init_mode: u32,
    pub windows: Vec<Window>,
    pub next_window_id: i32,
    pub current: Option<i32>,
    pub idle: Option<VoidCb>,
    pub clock: Clock<IntCb>,
    pub menus: Vec<Menu>,
    pub current_menu: i32,
    pub in_main_loop: bool,
    pub leave_main_loop: bool,
    pub warned: HashSet<&'static str>,
    /// GL_LITE_SIZE, read when the first window is created.
    pub size_override: Option<Option<(i32, i32)>>,
}

impl Default for Glut {
    fn default() -> Self {
        Glut {
            initialized: false,
            init_size: (300, 300),
            init_pos: (-1, -1),
            init_mode: 0,
            windows: Vec::new(),
            next_window_id: 1,
            current: None,
            idle: None,
            clock: Clock::default(),
            menus: Vec::new(),
            current_menu: 0,
            in_main_loop: false,
            leave_main_loop: false,
            warned: HashSet::new(),
            size_override: None,
        }
    }
}

impl Glut {
    pub fn window(&mut self, id: i32) -> Option<&mut Window> {
        self.windows.iter_mut().find(|w| w.id == id)
    }
    pub fn current_window(&mut self) -> Option<&mut Window> {
        let id = self.current?;
        self.window(id)
    }
    /// True the first time `name` is passed (for print-once messages).
    pub fn first_warning(&mut self, name: &'static str) -> bool {
        self.warned.insert(name)
    }
}

thread_local! {
    static GLUT: RefCell<Glut> = RefCell::new(Glut::default());
}

/// Runs `f` on this thread's GLUT state. `f` must not call user callbacks.
pub fn with<R>(f: impl FnOnce(&mut Glut) -> R) -> R {
    GLUT.with(|g| f(&mut g.borrow_mut()))
}

/// Runs `f` on the current window, if any.
pub fn with_current<R>(f: impl FnOnce(&mut Window) -> R) -> Option<R> {
    with(|g| g.current_window().map(f))
}

/// Prints `message` once per `name` (unsupported or ignored functions).
pub fn warn_once(name: &'static str, message: &str) {
    if with(|g| g.first_warning(name)) {
        eprintln!("gl_lite: {name}: {message}");
    }
}
