//! Callback registration (GLUT 3 specification chapter 7) and menus (chapter 6, accepted:
//! a headless window has no menus to show, so menu callbacks never run).

use super::state::{self, Int2Cb, Int3Cb, Int4Cb, IntCb, KeyCb, Menu, VoidCb};
use std::ffi::CStr;
use std::os::raw::{c_char, c_int, c_uint};

macro_rules! window_callback {
    ($(#[$doc:meta])* $name:ident, $field:ident, $ty:ty) => {
        $(#[$doc])*
        #[no_mangle]
        pub extern "C" fn $name(f: Option<$ty>) {
            state::with_current(|w| w.cb.$field = f);
        }
    };
}

window_callback!(
    /// The display callback; called for the first frame and whenever a redisplay is posted.
    glutDisplayFunc, display, VoidCb);
window_callback!(
    /// Called with the window size before the first frame and after glutReshapeWindow.
    glutReshapeFunc, reshape, Int2Cb);
window_callback!(
    /// Receives GL_LITE_KEYS before the first frame.
    glutKeyboardFunc, keyboard, KeyCb);
window_callback!(glutKeyboardUpFunc, keyboard_up, KeyCb);
window_callback!(
    /// Receives the special keys of GL_LITE_KEYS (`<UP>`, `<F1>`, ...).
    glutSpecialFunc, special, Int3Cb);
window_callback!(glutSpecialUpFunc, special_up, Int3Cb);
window_callback!(glutMouseFunc, mouse, Int4Cb);
window_callback!(glutMotionFunc, motion, Int2Cb);
window_callback!(glutPassiveMotionFunc, passive_motion, Int2Cb);
window_callback!(
    /// Called with GLUT_VISIBLE before the first frame.
    glutVisibilityFunc, visibility, IntCb);
window_callback!(
    /// Called with GLUT_FULLY_RETAINED before the first frame.
    glutWindowStatusFunc, window_status, IntCb);
window_callback!(glutEntryFunc, entry, IntCb);
window_callback!(glutCloseFunc, close, VoidCb);
window_callback!(glutWMCloseFunc, close, VoidCb);
window_callback!(glutPositionFunc, position, Int2Cb);
window_callback!(glutMouseWheelFunc, mouse_wheel, Int4Cb);

/// The idle callback: called once between consecutive frames.
#[no_mangle]
pub extern "C" fn glutIdleFunc(f: Option<VoidCb>) {
    state::with(|g| g.idle = f);
}

/// Registers a timer on the deterministic clock (see [`super::clock`]).
#[no_mangle]
pub extern "C" fn glutTimerFunc(msecs: c_uint, f: Option<IntCb>, value: c_int) {
    if let Some(f) = f {
        state::with(|g| g.clock.add(msecs, f, value));
    }
}

#[no_mangle]
pub extern "C" fn glutCreateMenu(f: Option<IntCb>) -> c_int {
    state::with(|g| {
        let id = g.menus.len() as c_int + 1;
        g.menus.push(Menu {
            id,
            data: 0,
            callback: f,
            entries: Vec::new(),
        });
        g.current_menu = id;
        id
    })
}

/// # Safety
/// `s` must be null or a NUL-terminated string.
unsafe fn label(s: *const c_char) -> String {
    if s.is_null() {
        String::new()
    } else {
        // SAFETY: non-null and NUL-terminated per the contract.
        unsafe { CStr::from_ptr(s) }.to_string_lossy().into_owned()
    }
}

fn with_menu(f: impl FnOnce(&mut Menu)) {
    state::with(|g| {
        let id = g.current_menu;
        if let Some(m) = g.menus.iter_mut().find(|m| m.id == id) {
            f(m);
        }
    });
}

/// # Safety
/// `name` must be null or a NUL-terminated string.
#[no_mangle]
pub unsafe extern "C" fn glutAddMenuEntry(name: *const c_char, value: c_int) {
    // SAFETY: forwarded contract of this entry point.
    let l = unsafe { label(name) };
    with_menu(|m| m.entries.push((l, value)));
}

/// # Safety
/// `name` must be null or a NUL-terminated string.
#[no_mangle]
pub unsafe extern "C" fn glutAddSubMenu(name: *const c_char, sub: c_int) {
    // SAFETY: forwarded contract of this entry point.
    let l = unsafe { label(name) };
    with_menu(|m| m.entries.push((l, -sub)));
}

/// # Safety
/// `name` must be null or a NUL-terminated string.
#[no_mangle]
pub unsafe extern "C" fn glutChangeToMenuEntry(item: c_int, name: *const c_char, value: c_int) {
    // SAFETY: forwarded contract of this entry point.
    let l = unsafe { label(name) };
    with_menu(|m| {
        if let Some(e) = m.entries.get_mut((item - 1).max(0) as usize) {
            *e = (l, value);
        }
    });
}

/// # Safety
/// `name` must be null or a NUL-terminated string.
#[no_mangle]
pub unsafe extern "C" fn glutChangeToSubMenu(item: c_int, name: *const c_char, sub: c_int) {
    // SAFETY: forwarded contract of this entry point.
    let l = unsafe { label(name) };
    with_menu(|m| {
        if let Some(e) = m.entries.get_mut((item - 1).max(0) as usize) {
            *e = (l, -sub);
        }
    });
}

#[no_mangle]
pub extern "C" fn glutRemoveMenuItem(item: c_int) {
    with_menu(|m| {
        let i = (item - 1).max(0) as usize;
        if i < m.entries.len() {
            m.entries.remove(i);
        }
    });
}

#[no_mangle]
pub extern "C" fn glutAttachMenu(_button: c_int) {}
#[no_mangle]
pub extern "C" fn glutDetachMenu(_button: c_int) {}

#[no_mangle]
pub extern "C" fn glutDestroyMenu(id: c_int) {
    state::with(|g| {
        g.menus.retain(|m| m.id != id);
        if g.current_menu == id {
            g.current_menu = 0;
        }
    });
}

#[no_mangle]
pub extern "C" fn glutGetMenu() -> c_int {
    state::with(|g| g.current_menu)
}

#[no_mangle]
pub extern "C" fn glutSetMenu(id: c_int) {
    state::with(|g| {
        if g.menus.iter().any(|m| m.id == id) {
            g.current_menu = id;
        }
    });
}

#[no_mangle]
pub extern "C" fn glutMenuStatusFunc(_f: Option<extern "C" fn(c_int, c_int, c_int)>) {}
#[no_mangle]
pub extern "C" fn glutMenuStateFunc(_f: Option<IntCb>) {}

#[no_mangle]
pub extern "C" fn glutSetMenuData(data: *mut std::os::raw::c_void) {
    with_menu(|m| m.data = data as usize);
}

#[no_mangle]
pub extern "C" fn glutGetMenuData() -> *mut std::os::raw::c_void {
    let mut d = 0;
    with_menu(|m| d = m.data);
    d as *mut std::os::raw::c_void
}
