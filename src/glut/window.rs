//! Window management entry points (GLUT 3 specification chapters 2-4): initialization,
//! creating offscreen windows, the current window, redisplay, swapping, and glutGet.

use super::config::{parse_size, Config};
use super::mainloop;
use super::offscreen::Offscreen;
use super::state::{self, accum_bits, depth_bits, stencil_bits, warn_once, Callbacks, Window};
use crate::glu::exports::guard;
use std::ffi::CStr;
use std::os::raw::{c_char, c_int, c_uint};

/// Options consumed by glutInit with the number of arguments they take.
const GLUT_OPTIONS: &[(&str, usize)] = &[
    ("-display", 1),
    ("-geometry", 1),
    ("-direct", 0),
    ("-indirect", 0),
    ("-iconic", 0),
    ("-gldebug", 0),
    ("-sync", 0),
];

/// A width/height or x/y pair.
type Pair = (i32, i32);

/// Parses `-geometry WxH+X+Y` (any part optional).
fn parse_geometry(g: &str) -> (Option<Pair>, Option<Pair>) {
    let (size_part, pos_part) = match g.find(['+', '-']) {
        Some(i) => (&g[..i], &g[i..]),
        None => (g, ""),
    };
    let size = if size_part.is_empty() {
        None
    } else {
        parse_size(size_part)
    };
    let mut nums = Vec::new();
    let mut rest = pos_part;
    while !rest.is_empty() {
        let sign = if rest.starts_with('-') { -1 } else { 1 };
        rest = &rest[1..];
        let end = rest.find(['+', '-']).unwrap_or(rest.len());
        if let Ok(v) = rest[..end].parse::<i32>() {
            nums.push(sign * v);
        }
        rest = &rest[end..];
    }
    let pos = (nums.len() == 2).then(|| (nums[0], nums[1]));
    (size, pos)
}

/// `glutInit`: consumes the standard GLUT options (-display, -geometry, -direct,
/// -indirect, -iconic, -gldebug, -sync) from `argv`.
///
/// # Safety
/// `argc` must be null or point to the argument count and `argv` to that many valid
/// NUL-terminated strings (plus the conventional trailing null, if any).
#[no_mangle]
pub unsafe extern "C" fn glutInit(argc: *mut c_int, argv: *mut *mut c_char) {
    if state::with(|g| std::mem::replace(&mut g.initialized, true)) {
        warn_once("glutInit", "called again; ignored");
        return;
    }
    if argc.is_null() || argv.is_null() {
        return;
    }
    // SAFETY: the caller passes main's argc/argv; we only read `*argc` entries.
    let n = unsafe { *argc }.max(0) as usize;
    // SAFETY: as above.
    let args: Vec<*mut c_char> = (0..n).map(|i| unsafe { *argv.add(i) }).collect();
    let mut kept: Vec<*mut c_char> = Vec::with_capacity(n);
    let mut i = 0;
    while i < n {
        let p = args[i];
        let s = if p.is_null() || i == 0 {
            None
        } else {
            // SAFETY: non-null argv entries are NUL-terminated strings.
            Some(unsafe { CStr::from_ptr(p) }.to_string_lossy().into_owned())
        };
        match s
            .as_deref()
            .and_then(|s| GLUT_OPTIONS.iter().find(|(o, _)| *o == s))
        {
            Some((opt, nargs)) => {
                if *opt == "-geometry" && i + 1 < n && !args[i + 1].is_null() {
                    // SAFETY: as above.
                    let g = unsafe { CStr::from_ptr(args[i + 1]) }
                        .to_string_lossy()
                        .into_owned();
                    let (size, pos) = parse_geometry(&g);
                    state::with(|st| {
                        if let Some(sz) = size {
                            st.init_size = sz;
                        }
                        if let Some(p) = pos {
                            st.init_pos = p;
                        }
                    });
                }
                i += 1 + nargs;
            }
            None => {
                kept.push(p);
                i += 1;
            }
        }
    }
    for (k, p) in kept.iter().enumerate() {
        // SAFETY: k < n, inside the caller's argv array.
        unsafe { *argv.add(k) = *p };
    }
    if kept.len() < n {
        // SAFETY: kept.len() < n, inside the caller's argv array.
        unsafe { *argv.add(kept.len()) = std::ptr::null_mut() };
    }
    // SAFETY: `argc` is non-null (checked above).
    unsafe { *argc = kept.len() as c_int };
}

#[no_mangle]
pub extern "C" fn glutInitDisplayMode(mode: c_uint) {
    state::with(|g| g.init_mode = mode);
}

/// `glutInitDisplayString`: accepted; the mode from glutInitDisplayMode applies.
#[no_mangle]
pub extern "C" fn glutInitDisplayString(_s: *const c_char) {
    warn_once("glutInitDisplayString", "ignored; use glutInitDisplayMode");
}

#[no_mangle]
pub extern "C" fn glutInitWindowSize(w: c_int, h: c_int) {
    if w > 0 && h > 0 {
        state::with(|g| g.init_size = (w, h));
    }
}

#[no_mangle]
pub extern "C" fn glutInitWindowPosition(x: c_int, y: c_int) {
    state::with(|g| g.init_pos = (x, y));
}

/// `glutCreateWindow`: an offscreen framebuffer of the initial window size (or
/// GL_LITE_SIZE) with the buffers the display mode asks for; it becomes current.
///
/// # Safety
/// `title` must be null or a NUL-terminated string.
#[no_mangle]
pub unsafe extern "C" fn glutCreateWindow(title: *const c_char) -> c_int {
    let title = if title.is_null() {
        String::new()
    } else {
        // SAFETY: NUL-terminated per the contract.
        unsafe { CStr::from_ptr(title) }
            .to_string_lossy()
            .into_owned()
    };
    guard("glutCreateWindow", 0, || create_window(title))
}

fn create_window(title: String) -> c_int {
    let (size, pos, mode, id) = state::with(|g| {
        g.initialized = true;
        let over = *g
            .size_override
            .get_or_insert_with(|| Config::from_env().size);
        let id = g.next_window_id;
        g.next_window_id += 1;
        (over.unwrap_or(g.init_size), g.init_pos, g.init_mode, id)
    });
    let Some(fb) = Offscreen::new(
        depth_bits(mode),
        stencil_bits(mode),
        accum_bits(mode),
        size.0,
        size.1,
    ) else {
        eprintln!("gl_lite: glutCreateWindow: cannot create an offscreen context");
        std::process::exit(1);
    };
    let mut win = Window {
        id,
        title,
        mode,
        x: pos.0.max(0),
        y: pos.1.max(0),
        fb,
        cb: Callbacks::default(),
        redisplay: true,
        pending_size: None,
        frame: None,
        swapped: false,
        data: 0,
    };
    win.fb.make_current();
    state::with(|g| {
        g.windows.push(win);
        g.current = Some(id);
    });
    id
}

/// `glutCreateSubWindow`: unsupported (one line, once); returns 0.
#[no_mangle]
pub extern "C" fn glutCreateSubWindow(
    _w: c_int,
    _x: c_int,
    _y: c_int,
    _wd: c_int,
    _h: c_int,
) -> c_int {
    warn_once(
        "glutCreateSubWindow",
        "not supported by gl_lite's headless GLUT",
    );
    0
}

#[no_mangle]
pub extern "C" fn glutDestroyWindow(id: c_int) {
    let (empty, in_loop) = state::with(|g| {
        g.windows.retain(|w| w.id != id);
        if g.current == Some(id) {
            g.current = g.windows.first().map(|w| w.id);
        }
        (g.windows.is_empty(), g.in_main_loop)
    });
    if let Some(cur) = state::with(|g| g.current) {
        make_current(cur);
    }
    if empty && in_loop {
        std::process::exit(0);
    }
}

#[no_mangle]
pub extern "C" fn glutGetWindow() -> c_int {
    state::with(|g| g.current.unwrap_or(0))
}

/// Makes window `id` current, binding its context.
pub(crate) fn make_current(id: c_int) -> bool {
    state::with(|g| {
        if g.window(id).is_some() {
            g.current = Some(id);
            g.window(id).map(|w| w.fb.make_current()).unwrap_or(false)
        } else {
            false
        }
    })
}

#[no_mangle]
pub extern "C" fn glutSetWindow(id: c_int) {
    make_current(id);
}

/// # Safety
/// `title` must be null or a NUL-terminated string.
#[no_mangle]
pub unsafe extern "C" fn glutSetWindowTitle(title: *const c_char) {
    if title.is_null() {
        return;
    }
    // SAFETY: NUL-terminated per the contract.
    let t = unsafe { CStr::from_ptr(title) }
        .to_string_lossy()
        .into_owned();
    state::with_current(|w| w.title = t);
}

/// # Safety
/// `title` must be null or a NUL-terminated string.
#[no_mangle]
pub unsafe extern "C" fn glutSetIconTitle(_title: *const c_char) {}

/// `glutReshapeWindow`: applied before the next frame, followed by the reshape callback.
#[no_mangle]
pub extern "C" fn glutReshapeWindow(w: c_int, h: c_int) {
    if w > 0 && h > 0 {
        state::with_current(|win| {
            win.pending_size = Some((w, h));
            win.redisplay = true;
        });
    }
}

#[no_mangle]
pub extern "C" fn glutPositionWindow(x: c_int, y: c_int) {
    state::with_current(|w| {
        w.x = x;
        w.y = y;
    });
}

#[no_mangle]
pub extern "C" fn glutShowWindow() {}
#[no_mangle]
pub extern "C" fn glutHideWindow() {}
#[no_mangle]
pub extern "C" fn glutIconifyWindow() {}
#[no_mangle]
pub extern "C" fn glutPopWindow() {}
#[no_mangle]
pub extern "C" fn glutPushWindow() {}

/// `glutFullScreen`: the headless window keeps its size.
#[no_mangle]
pub extern "C" fn glutFullScreen() {
    warn_once(
        "glutFullScreen",
        "ignored; the headless window keeps its size (see GL_LITE_SIZE)",
    );
}
#[no_mangle]
pub extern "C" fn glutLeaveFullScreen() {}
#[no_mangle]
pub extern "C" fn glutFullScreenToggle() {
    glutFullScreen();
}

#[no_mangle]
pub extern "C" fn glutPostRedisplay() {
    state::with_current(|w| w.redisplay = true);
}

#[no_mangle]
pub extern "C" fn glutPostWindowRedisplay(id: c_int) {
    state::with(|g| {
        if let Some(w) = g.window(id) {
            w.redisplay = true;
        }
    });
}

/// `glutSwapBuffers`: ends the frame of a double-buffered window (the image written to the
/// output is the one at this point); a no-op for single-buffered windows, whose frame ends
/// with the display callback.
#[no_mangle]
pub extern "C" fn glutSwapBuffers() {
    guard("glutSwapBuffers", (), mainloop::swap_buffers)
}

// glutGet names (freeglut_std.h).
const GLUT_WINDOW_X: u32 = 0x0064;
const GLUT_WINDOW_Y: u32 = 0x0065;
const GLUT_WINDOW_WIDTH: u32 = 0x0066;
const GLUT_WINDOW_HEIGHT: u32 = 0x0067;
const GLUT_WINDOW_BUFFER_SIZE: u32 = 0x0068;
const GLUT_WINDOW_STENCIL_SIZE: u32 = 0x0069;
const GLUT_WINDOW_DEPTH_SIZE: u32 = 0x006A;
const GLUT_WINDOW_RED_SIZE: u32 = 0x006B;
const GLUT_WINDOW_ALPHA_SIZE: u32 = 0x006E;
const GLUT_WINDOW_ACCUM_RED_SIZE: u32 = 0x006F;
const GLUT_WINDOW_ACCUM_ALPHA_SIZE: u32 = 0x0072;
const GLUT_WINDOW_DOUBLEBUFFER: u32 = 0x0073;
const GLUT_WINDOW_RGBA: u32 = 0x0074;
const GLUT_WINDOW_PARENT: u32 = 0x0075;
const GLUT_WINDOW_NUM_CHILDREN: u32 = 0x0076;
const GLUT_WINDOW_COLORMAP_SIZE: u32 = 0x0077;
const GLUT_WINDOW_NUM_SAMPLES: u32 = 0x0078;
const GLUT_WINDOW_STEREO: u32 = 0x0079;
const GLUT_WINDOW_CURSOR: u32 = 0x007A;
const GLUT_WINDOW_FORMAT_ID: u32 = 0x007B;
const GLUT_SCREEN_WIDTH: u32 = 0x00C8;
const GLUT_SCREEN_HEIGHT: u32 = 0x00C9;
const GLUT_SCREEN_WIDTH_MM: u32 = 0x00CA;
const GLUT_SCREEN_HEIGHT_MM: u32 = 0x00CB;
const GLUT_MENU_NUM_ITEMS: u32 = 0x012C;
const GLUT_DISPLAY_MODE_POSSIBLE: u32 = 0x0190;
const GLUT_INIT_WINDOW_X: u32 = 0x01F4;
const GLUT_INIT_WINDOW_Y: u32 = 0x01F5;
const GLUT_INIT_WINDOW_WIDTH: u32 = 0x01F6;
const GLUT_INIT_WINDOW_HEIGHT: u32 = 0x01F7;
const GLUT_INIT_DISPLAY_MODE: u32 = 0x01F8;
const GLUT_ELAPSED_TIME: u32 = 0x02BC;
const GLUT_WINDOW_BORDER_WIDTH: u32 = 0x01FA;
const GLUT_WINDOW_HEADER_HEIGHT: u32 = 0x01FB;
const GLUT_VERSION: u32 = 0x01FC;
const GLUT_FULL_SCREEN: u32 = 0x01FF;
const GLUT_INIT_STATE: u32 = 0x007C;

/// The screen glutGet reports (and freeglut under a 1024x768 Xvfb would report).
pub const SCREEN_SIZE: (i32, i32) = (1024, 768);

#[no_mangle]
pub extern "C" fn glutGet(what: c_uint) -> c_int {
    guard("glutGet", -1, || {
        state::with(|g| {
            let elapsed = g.clock.elapsed_ms();
            let (init_size, init_pos, init_mode, initialized) =
                (g.init_size, g.init_pos, g.init_mode, g.initialized);
            let menu_items = g
                .menus
                .iter()
                .find(|m| m.id == g.current_menu)
                .map_or(0, |m| m.entries.len() as c_int);
            let win = g.current_window();
            let wget = |f: &dyn Fn(&Window) -> c_int| win.as_ref().map_or(0, |w| f(w));
            match what {
                GLUT_ELAPSED_TIME => elapsed,
                GLUT_WINDOW_X => wget(&|w| w.x),
                GLUT_WINDOW_Y => wget(&|w| w.y),
                GLUT_WINDOW_WIDTH => wget(&|w| w.fb.size().0),
                GLUT_WINDOW_HEIGHT => wget(&|w| w.fb.size().1),
                GLUT_WINDOW_BUFFER_SIZE => wget(&|_| 32),
                GLUT_WINDOW_STENCIL_SIZE => wget(&|w| w.stencil_bits()),
                GLUT_WINDOW_DEPTH_SIZE => wget(&|w| w.depth_bits()),
                GLUT_WINDOW_RED_SIZE..=GLUT_WINDOW_ALPHA_SIZE => wget(&|_| 8),
                GLUT_WINDOW_ACCUM_RED_SIZE..=GLUT_WINDOW_ACCUM_ALPHA_SIZE => {
                    wget(&|w| w.accum_bits())
                }
                GLUT_WINDOW_DOUBLEBUFFER => wget(&|w| w.double_buffered() as c_int),
                GLUT_WINDOW_RGBA => wget(&|_| 1),
                GLUT_WINDOW_PARENT | GLUT_WINDOW_NUM_CHILDREN | GLUT_WINDOW_COLORMAP_SIZE => 0,
                GLUT_WINDOW_NUM_SAMPLES | GLUT_WINDOW_STEREO | GLUT_WINDOW_CURSOR => 0,
                GLUT_WINDOW_FORMAT_ID => wget(&|_| 1),
                GLUT_WINDOW_BORDER_WIDTH | GLUT_WINDOW_HEADER_HEIGHT | GLUT_FULL_SCREEN => 0,
                GLUT_SCREEN_WIDTH => SCREEN_SIZE.0,
                GLUT_SCREEN_HEIGHT => SCREEN_SIZE.1,
                GLUT_SCREEN_WIDTH_MM => 325,
                GLUT_SCREEN_HEIGHT_MM => 244,
                GLUT_MENU_NUM_ITEMS => menu_items,
                GLUT_DISPLAY_MODE_POSSIBLE => 1,
                GLUT_INIT_WINDOW_X => init_pos.0,
                GLUT_INIT_WINDOW_Y => init_pos.1,
                GLUT_INIT_WINDOW_WIDTH => init_size.0,
                GLUT_INIT_WINDOW_HEIGHT => init_size.1,
                GLUT_INIT_DISPLAY_MODE => init_mode as c_int,
                GLUT_INIT_STATE => initialized as c_int,
                GLUT_VERSION => 30400,
                _ => -1,
            }
        })
    })
}

#[no_mangle]
pub extern "C" fn glutGetModifiers() -> c_int {
    0
}

// glutDeviceGet names.
const GLUT_HAS_KEYBOARD: u32 = 0x0258;
const GLUT_HAS_MOUSE: u32 = 0x0259;
const GLUT_NUM_MOUSE_BUTTONS: u32 = 0x025D;

#[no_mangle]
pub extern "C" fn glutDeviceGet(what: c_uint) -> c_int {
    match what {
        GLUT_HAS_KEYBOARD | GLUT_HAS_MOUSE => 1,
        GLUT_NUM_MOUSE_BUTTONS => 3,
        _ => 0,
    }
}

#[no_mangle]
pub extern "C" fn glutLayerGet(_what: c_uint) -> c_int {
    0
}

/// # Safety
/// `name` must be null or a NUL-terminated string.
#[no_mangle]
pub unsafe extern "C" fn glutExtensionSupported(_name: *const c_char) -> c_int {
    0
}

#[no_mangle]
pub extern "C" fn glutSetCursor(_cursor: c_int) {}
#[no_mangle]
pub extern "C" fn glutWarpPointer(_x: c_int, _y: c_int) {}
#[no_mangle]
pub extern "C" fn glutIgnoreKeyRepeat(_ignore: c_int) {}
#[no_mangle]
pub extern "C" fn glutSetKeyRepeat(_mode: c_int) {}
/// `glutSetOption`: GLUT_STROKE_FONT_DRAW_JOIN_DOTS is honoured; the other options concern
/// a window system and are accepted.
#[no_mangle]
pub extern "C" fn glutSetOption(what: c_uint, value: c_int) {
    if what == super::stroke::GLUT_STROKE_FONT_DRAW_JOIN_DOTS {
        super::stroke::set_join_dots(value != 0);
    }
}
#[no_mangle]
pub extern "C" fn glutInitContextVersion(_major: c_int, _minor: c_int) {}
#[no_mangle]
pub extern "C" fn glutInitContextFlags(_flags: c_int) {}
#[no_mangle]
pub extern "C" fn glutInitContextProfile(_profile: c_int) {}
#[no_mangle]
pub extern "C" fn glutReportErrors() {}

#[no_mangle]
pub extern "C" fn glutSetWindowData(data: *mut std::os::raw::c_void) {
    state::with_current(|w| w.data = data as usize);
}

#[no_mangle]
pub extern "C" fn glutGetWindowData() -> *mut std::os::raw::c_void {
    state::with_current(|w| w.data).unwrap_or(0) as *mut std::os::raw::c_void
}

#[cfg(test)]
mod tests {
    use super::*;
    #[test]
    fn geometry() {
        assert_eq!(
            parse_geometry("640x480+10+20"),
            (Some((640, 480)), Some((10, 20)))
        );
        assert_eq!(parse_geometry("320x200"), (Some((320, 200)), None));
        assert_eq!(parse_geometry("+5-7"), (None, Some((5, -7))));
    }
}
