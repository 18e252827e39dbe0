//! Exported stand-ins for the freeglut functions a headless run cannot honour (game mode,
//! overlays, devices, ...). Each prints one line naming itself, once, and returns a neutral
//! value, so that a program calling one keeps running instead of crashing. (Text is in
//! [`super::stroke`] and [`super::bitmap`], the font handles in [`super::font`].)

use super::state::warn_once;
use std::os::raw::{c_char, c_int, c_uint, c_void};

macro_rules! stub {
    ($name:ident ( $($arg:ident : $ty:ty),* ) $(-> $ret:ty = $val:expr)?) => {
        #[no_mangle]
        pub extern "C" fn $name($($arg: $ty),*) $(-> $ret)? {
            $(let _ = $arg;)*
            warn_once(stringify!($name), "not supported by gl_lite's headless GLUT; ignored");
            $($val)?
        }
    };
}

stub!(glutGameModeString(s: *const c_char));
stub!(glutEnterGameMode() -> c_int = 0);
stub!(glutLeaveGameMode());
stub!(glutGameModeGet(what: c_uint) -> c_int = 0);
stub!(glutEstablishOverlay());
stub!(glutRemoveOverlay());
stub!(glutUseLayer(layer: c_uint));
stub!(glutPostOverlayRedisplay());
stub!(glutPostWindowOverlayRedisplay(w: c_int));
stub!(glutShowOverlay());
stub!(glutHideOverlay());
stub!(glutOverlayDisplayFunc(f: Option<extern "C" fn()>));
stub!(glutSetColor(i: c_int, r: f32, g: f32, b: f32));
stub!(glutGetColor(i: c_int, c: c_int) -> f32 = 0.0);
stub!(glutCopyColormap(w: c_int));
stub!(glutSpaceballMotionFunc(f: Option<extern "C" fn(c_int, c_int, c_int)>));
stub!(glutSpaceballRotateFunc(f: Option<extern "C" fn(c_int, c_int, c_int)>));
stub!(glutSpaceballButtonFunc(f: Option<extern "C" fn(c_int, c_int)>));
stub!(glutButtonBoxFunc(f: Option<extern "C" fn(c_int, c_int)>));
stub!(glutDialsFunc(f: Option<extern "C" fn(c_int, c_int)>));
stub!(glutTabletMotionFunc(f: Option<extern "C" fn(c_int, c_int)>));
stub!(glutTabletButtonFunc(f: Option<extern "C" fn(c_int, c_int, c_int, c_int)>));
stub!(glutJoystickFunc(f: Option<extern "C" fn(c_uint, c_int, c_int, c_int)>, poll: c_int));
stub!(glutForceJoystickFunc());
stub!(glutVideoResizeGet(what: c_uint) -> c_int = 0);
stub!(glutSetupVideoResizing());
stub!(glutStopVideoResizing());
stub!(glutVideoResize(x: c_int, y: c_int, w: c_int, h: c_int));
stub!(glutVideoPan(x: c_int, y: c_int, w: c_int, h: c_int));
stub!(glutSolidTeacup(size: f64));
stub!(glutWireTeacup(size: f64));
stub!(glutSolidTeaspoon(size: f64));
stub!(glutWireTeaspoon(size: f64));
stub!(glutGetProcAddress(name: *const c_char) -> *mut c_void = std::ptr::null_mut());

stub!(glutGetModeValues(mode: c_uint, size: *mut c_int) -> *mut c_int = std::ptr::null_mut());
stub!(glutSetMenuFont(menu: c_int, font: *mut c_void));
stub!(glutAppStatusFunc(f: Option<extern "C" fn(c_int)>));
stub!(glutMultiEntryFunc(f: Option<extern "C" fn(c_int, c_int)>));
stub!(glutMultiButtonFunc(f: Option<extern "C" fn(c_int, c_int, c_int, c_int, c_int)>));
stub!(glutMultiMotionFunc(f: Option<extern "C" fn(c_int, c_int, c_int)>));
stub!(glutMultiPassiveFunc(f: Option<extern "C" fn(c_int, c_int, c_int)>));
stub!(glutMenuDestroyFunc(f: Option<extern "C" fn()>));
stub!(glutInitContextFunc(f: Option<extern "C" fn()>));
stub!(glutJoystickGetNumAxes(i: c_int) -> c_int = 0);
stub!(glutJoystickGetNumButtons(i: c_int) -> c_int = 0);
stub!(glutJoystickNotWorking(i: c_int) -> c_int = 1);
stub!(glutJoystickGetDeadBand(i: c_int, a: c_int) -> f32 = 0.0);
stub!(glutJoystickSetDeadBand(i: c_int, a: c_int, v: f32));
stub!(glutJoystickGetSaturation(i: c_int, a: c_int) -> f32 = 0.0);
stub!(glutJoystickSetSaturation(i: c_int, a: c_int, v: f32));
stub!(glutJoystickSetMinRange(i: c_int, v: *mut f32));
stub!(glutJoystickSetMaxRange(i: c_int, v: *mut f32));
stub!(glutJoystickSetCenter(i: c_int, v: *mut f32));
stub!(glutJoystickGetMinRange(i: c_int, v: *mut f32));
stub!(glutJoystickGetMaxRange(i: c_int, v: *mut f32));
stub!(glutJoystickGetCenter(i: c_int, v: *mut f32));

// freeglut's user-data ("Ucall") callback variants.
stub!(glutDisplayFuncUcall(f: *mut c_void, data: *mut c_void));
stub!(glutReshapeFuncUcall(f: *mut c_void, data: *mut c_void));
stub!(glutKeyboardFuncUcall(f: *mut c_void, data: *mut c_void));
stub!(glutKeyboardUpFuncUcall(f: *mut c_void, data: *mut c_void));
stub!(glutSpecialFuncUcall(f: *mut c_void, data: *mut c_void));
stub!(glutSpecialUpFuncUcall(f: *mut c_void, data: *mut c_void));
stub!(glutMouseFuncUcall(f: *mut c_void, data: *mut c_void));
stub!(glutMotionFuncUcall(f: *mut c_void, data: *mut c_void));
stub!(glutPassiveMotionFuncUcall(f: *mut c_void, data: *mut c_void));
stub!(glutMouseWheelFuncUcall(f: *mut c_void, data: *mut c_void));
stub!(glutIdleFuncUcall(f: *mut c_void, data: *mut c_void));
stub!(glutTimerFuncUcall(ms: c_uint, f: *mut c_void, value: c_int, data: *mut c_void));
stub!(glutVisibilityFuncUcall(f: *mut c_void, data: *mut c_void));
stub!(glutWindowStatusFuncUcall(f: *mut c_void, data: *mut c_void));
stub!(glutEntryFuncUcall(f: *mut c_void, data: *mut c_void));
stub!(glutCloseFuncUcall(f: *mut c_void, data: *mut c_void));
stub!(glutWMCloseFuncUcall(f: *mut c_void, data: *mut c_void));
stub!(glutPositionFuncUcall(f: *mut c_void, data: *mut c_void));
stub!(glutOverlayDisplayFuncUcall(f: *mut c_void, data: *mut c_void));
stub!(glutCreateMenuUcall(f: *mut c_void, data: *mut c_void) -> c_int = 0);
stub!(glutMenuStatusFuncUcall(f: *mut c_void, data: *mut c_void));
stub!(glutMenuDestroyFuncUcall(f: *mut c_void, data: *mut c_void));
stub!(glutSpaceballMotionFuncUcall(f: *mut c_void, data: *mut c_void));
stub!(glutSpaceballRotateFuncUcall(f: *mut c_void, data: *mut c_void));
stub!(glutSpaceballButtonFuncUcall(f: *mut c_void, data: *mut c_void));
stub!(glutButtonBoxFuncUcall(f: *mut c_void, data: *mut c_void));
stub!(glutDialsFuncUcall(f: *mut c_void, data: *mut c_void));
stub!(glutTabletMotionFuncUcall(f: *mut c_void, data: *mut c_void));
stub!(glutTabletButtonFuncUcall(f: *mut c_void, data: *mut c_void));
stub!(glutJoystickFuncUcall(f: *mut c_void, poll: c_int, data: *mut c_void));
stub!(glutMultiEntryFuncUcall(f: *mut c_void, data: *mut c_void));
stub!(glutMultiButtonFuncUcall(f: *mut c_void, data: *mut c_void));
stub!(glutMultiMotionFuncUcall(f: *mut c_void, data: *mut c_void));
stub!(glutMultiPassiveFuncUcall(f: *mut c_void, data: *mut c_void));
stub!(glutAppStatusFuncUcall(f: *mut c_void, data: *mut c_void));
stub!(glutInitContextFuncUcall(f: *mut c_void, data: *mut c_void));
stub!(glutInitErrorFuncUcall(f: *mut c_void, data: *mut c_void));
stub!(glutInitWarningFuncUcall(f: *mut c_void, data: *mut c_void));

/// `glutInitErrorFunc` / `glutInitWarningFunc`: accepted; gl_lite reports on stderr.
#[no_mangle]
pub extern "C" fn glutInitErrorFunc(_f: Option<extern "C" fn()>) {}
#[no_mangle]
pub extern "C" fn glutInitWarningFunc(_f: Option<extern "C" fn()>) {}
/// freeglut's OpenGL 2 attribute locations: unused by the fixed-function shapes.
#[no_mangle]
pub extern "C" fn glutSetVertexAttribCoord3(_attrib: c_int) {}
#[no_mangle]
pub extern "C" fn glutSetVertexAttribNormal(_attrib: c_int) {}
#[no_mangle]
pub extern "C" fn glutSetVertexAttribTexCoord2(_attrib: c_int) {}
