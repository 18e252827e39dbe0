//! `glutMainLoop` for a headless run (semantics documented in README and in
//! [`super`]): reshape, keys, then frames; each frame ends at glutSwapBuffers
//! (double-buffered) or at the end of the display callback (single-buffered); the image is
//! written as PNG; between frames the clock advances, due timers fire and the idle callback
//! runs; after the last frame the process exits with status 0.

use super::config::{Config, Key};
use super::state::{self, Callbacks};
use super::window::make_current;
use crate::glu::exports::guard;
use crate::glu::gl_sink;
use std::os::raw::c_int;

const GLUT_VISIBLE: c_int = 1;
const GLUT_FULLY_RETAINED: c_int = 1;

/// Ends the current window's frame: finishes rendering and keeps a copy of the pixels.
pub(crate) fn capture_current() {
    gl_sink::finish();
    state::with_current(|w| {
        w.frame = Some(w.fb.pixels().to_vec());
        w.swapped = true;
    });
}

pub(crate) fn swap_buffers() {
    let double = state::with_current(|w| w.double_buffered()).unwrap_or(false);
    if double {
        capture_current();
    } else {
        // Single-buffered: GLUT ignores glutSwapBuffers; the frame ends with display.
        gl_sink::finish();
    }
}

fn callbacks(id: c_int) -> Option<Callbacks> {
    state::with(|g| g.window(id).map(|w| w.cb))
}

fn window_ids() -> Vec<c_int> {
    state::with(|g| g.windows.iter().map(|w| w.id).collect())
}

/// Calls the reshape callback with the window size (or sets the viewport, GLUT's default).
fn reshape(id: c_int) {
    let Some((w, h)) = state::with(|g| g.window(id).map(|w| w.fb.size())) else {
        return;
    };
    make_current(id);
    match callbacks(id).and_then(|c| c.reshape) {
        Some(f) => f(w, h),
        None => gl_sink::viewport(0, 0, w, h),
    }
}

/// Applies a pending glutReshapeWindow.
fn apply_pending_size(id: c_int) {
    let resized = state::with(|g| {
        let w = g.window(id)?;
        let (nw, nh) = w.pending_size.take()?;
        w.fb.resize(nw, nh);
        Some(())
    });
    if resized.is_some() {
        reshape(id);
    }
}

/// Runs the display callback of window `id` if a redisplay is pending.
fn display(id: c_int) {
    let pending = state::with(|g| {
        g.window(id)
            .map(|w| std::mem::replace(&mut w.redisplay, false))
            .unwrap_or(false)
    });
    if !pending {
        return;
    }
    make_current(id);
    state::with_current(|w| w.swapped = false);
    match callbacks(id).and_then(|c| c.display) {
        Some(f) => f(),
        None => {
            eprintln!("gl_lite: glutMainLoop: no display callback registered for window {id}");
            std::process::exit(1);
        }
    }
    // The display callback may have changed the current window; end this window's frame.
    make_current(id);
    let swapped = state::with_current(|w| w.swapped).unwrap_or(true);
    if !swapped {
        capture_current();
    }
}

fn deliver_keys(id: c_int, keys: &[Key]) {
    if keys.is_empty() {
        return;
    }
    let Some((w, h)) = state::with(|g| g.window(id).map(|w| w.fb.size())) else {
        return;
    };
    let (x, y) = (w / 2, h / 2);
    for k in keys {
        make_current(id);
        let cb = callbacks(id).unwrap_or_default();
        match *k {
            Key::Ascii(c) => {
                if let Some(f) = cb.keyboard {
                    f(c, x, y);
                }
                if let Some(f) = cb.keyboard_up {
                    f(c, x, y);
                }
            }
            Key::Special(c) => {
                if let Some(f) = cb.special {
                    f(c, x, y);
                }
                if let Some(f) = cb.special_up {
                    f(c, x, y);
                }
            }
        }
    }
}

fn any_redisplay() -> bool {
    state::with(|g| {
        g.windows
            .iter()
            .any(|w| w.redisplay || w.pending_size.is_some())
    })
}

fn fire_due_timers() {
    let due = state::with(|g| g.clock.take_due());
    for t in due {
        (t.func)(t.value);
    }
}

/// Between two frames: advance the clock, fire timers, call idle; if nothing asked for a
/// redisplay, jump to the next timers until one does (bounded).
fn between_frames() {
    state::with(|g| g.clock.advance_frame());
    fire_due_timers();
    if let Some(idle) = state::with(|g| g.idle) {
        idle();
    }
    for _ in 0..1000 {
        if any_redisplay() {
            break;
        }
        let Some(next) = state::with(|g| g.clock.next_due()) else {
            break;
        };
        state::with(|g| g.clock.jump_to(next));
        fire_due_timers();
    }
}

/// Writes `rgba` (bottom row first) as an 8-bit RGB PNG, top row first.
pub fn write_png(path: &str, width: i32, height: i32, rgba: &[u8]) -> Result<(), String> {
    let (w, h) = (width as usize, height as usize);
    let mut rgb = Vec::with_capacity(w * h * 3);
    for row in (0..h).rev() {
        for px in rgba[row * w * 4..(row + 1) * w * 4].chunks_exact(4) {
            rgb.extend_from_slice(&px[..3]);
        }
    }
    image::save_buffer(
        path,
        &rgb,
        width as u32,
        height as u32,
        image::ColorType::Rgb8,
    )
    .map_err(|e| e.to_string())
}

fn save_frame(cfg: &Config, frame: u32, last: bool, id: c_int) {
    if !cfg.per_frame() && !last {
        return;
    }
    let img = state::with(|g| {
        g.window(id)
            .and_then(|w| w.frame.clone().map(|f| (f, w.fb.size())))
    });
    if let Some((pixels, (w, h))) = img {
        if pixels.len() != (w * h * 4) as usize {
            return;
        }
        let path = cfg.frame_path(frame);
        if let Err(e) = write_png(&path, w, h, &pixels) {
            eprintln!("gl_lite: cannot write {path}: {e}");
            std::process::exit(1);
        }
    }
}

fn run() {
    let cfg = Config::from_env();
    state::with(|g| g.in_main_loop = true);
    let ids = window_ids();
    let Some(&primary) = ids.first() else {
        eprintln!("gl_lite: glutMainLoop: no window was created");
        std::process::exit(1);
    };
    for &id in &ids {
        reshape(id);
        let cb = callbacks(id).unwrap_or_default();
        if let Some(f) = cb.window_status {
            f(GLUT_FULLY_RETAINED);
        }
        if let Some(f) = cb.visibility {
            f(GLUT_VISIBLE);
        }
    }
    deliver_keys(primary, &cfg.keys);
    for frame in 1..=cfg.frames {
        for id in window_ids() {
            apply_pending_size(id);
            display(id);
        }
        let primary_alive = window_ids().contains(&primary);
        let last = frame == cfg.frames || state::with(|g| g.leave_main_loop);
        if primary_alive {
            save_frame(&cfg, frame, last, primary);
        }
        if last || !primary_alive {
            break;
        }
        between_frames();
    }
}

/// Runs the headless main loop and exits the process with status 0 (1 after an internal
/// error).
#[no_mangle]
pub extern "C" fn glutMainLoop() {
    let ok = guard("glutMainLoop", false, || {
        run();
        true
    });
    std::process::exit(if ok { 0 } else { 1 });
}

/// `glutMainLoopEvent`: unsupported (one line, once); programs should use glutMainLoop.
#[no_mangle]
pub extern "C" fn glutMainLoopEvent() {
    state::warn_once(
        "glutMainLoopEvent",
        "not supported by gl_lite's headless GLUT; use glutMainLoop",
    );
}

/// Ends the main loop after the current frame (which is written).
#[no_mangle]
pub extern "C" fn glutLeaveMainLoop() {
    state::with(|g| g.leave_main_loop = true);
}

#[no_mangle]
pub extern "C" fn glutExit() {}
