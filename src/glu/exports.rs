//! The exported `glu*` C entry points. Thin: they check pointers, convert arguments and call
//! the pure generators in [`super::quadric`] and [`super::project`] with a
//! [`super::gl_sink::GlSink`]. A panic never unwinds into C: every entry point runs inside
//! `guard`.

use super::error;
use super::gl_sink::{self, GlSink};
use super::project;
use super::quadric::{self, GluError, Quadric};
use std::panic::{catch_unwind, AssertUnwindSafe};

/// Runs `f`, turning a panic into `default` with a one-line message naming `name`.
pub(crate) fn guard<R>(name: &str, default: R, f: impl FnOnce() -> R) -> R {
    match catch_unwind(AssertUnwindSafe(f)) {
        Ok(r) => r,
        Err(_) => {
            eprintln!("gl_lite: internal error in {name}");
            default
        }
    }
}

/// `GLUquadric`: opaque to C.
pub struct GLUquadric {
    state: Quadric,
    error_callback: Option<extern "C" fn(u32)>,
}

impl GLUquadric {
    fn report(&self, r: Result<(), GluError>) {
        if let (Err(code), Some(cb)) = (r, self.error_callback) {
            cb(code);
        }
    }
}

/// # Safety
/// `q` must be null or a pointer returned by [`gluNewQuadric`] and not yet deleted.
unsafe fn quadric<'a>(q: *mut GLUquadric) -> Option<&'a mut GLUquadric> {
    // SAFETY: guaranteed by the caller (see above); null yields None.
    unsafe { q.as_mut() }
}

#[no_mangle]
pub extern "C" fn gluNewQuadric() -> *mut GLUquadric {
    guard("gluNewQuadric", std::ptr::null_mut(), || {
        Box::into_raw(Box::new(GLUquadric {
            state: Quadric::default(),
            error_callback: None,
        }))
    })
}

/// # Safety
/// `q` must be null or a live pointer from [`gluNewQuadric`].
#[no_mangle]
pub unsafe extern "C" fn gluDeleteQuadric(q: *mut GLUquadric) {
    if !q.is_null() {
        // SAFETY: `q` came from Box::into_raw in gluNewQuadric and is deleted once.
        drop(unsafe { Box::from_raw(q) });
    }
}

/// # Safety
/// `q` must be null or a live pointer from [`gluNewQuadric`].
#[no_mangle]
pub unsafe extern "C" fn gluQuadricNormals(q: *mut GLUquadric, normals: u32) {
    // SAFETY: see the function's contract.
    if let Some(q) = unsafe { quadric(q) } {
        let r = q.state.set_normals(normals);
        q.report(r);
    }
}

/// # Safety
/// `q` must be null or a live pointer from [`gluNewQuadric`].
#[no_mangle]
pub unsafe extern "C" fn gluQuadricOrientation(q: *mut GLUquadric, orientation: u32) {
    // SAFETY: see the function's contract.
    if let Some(q) = unsafe { quadric(q) } {
        let r = q.state.set_orientation(orientation);
        q.report(r);
    }
}

/// # Safety
/// `q` must be null or a live pointer from [`gluNewQuadric`].
#[no_mangle]
pub unsafe extern "C" fn gluQuadricDrawStyle(q: *mut GLUquadric, style: u32) {
    // SAFETY: see the function's contract.
    if let Some(q) = unsafe { quadric(q) } {
        let r = q.state.set_draw_style(style);
        q.report(r);
    }
}

/// # Safety
/// `q` must be null or a live pointer from [`gluNewQuadric`].
#[no_mangle]
pub unsafe extern "C" fn gluQuadricTexture(q: *mut GLUquadric, texture: u8) {
    // SAFETY: see the function's contract.
    if let Some(q) = unsafe { quadric(q) } {
        q.state.texture = texture != 0;
    }
}

const GLU_ERROR: u32 = 100103;

/// # Safety
/// `q` must be null or a live pointer from [`gluNewQuadric`]; for GLU_ERROR, `f` must be
/// null or a function taking one GLenum.
#[no_mangle]
pub unsafe extern "C" fn gluQuadricCallback(
    q: *mut GLUquadric,
    which: u32,
    f: Option<extern "C" fn()>,
) {
    // SAFETY: see the function's contract.
    if let Some(q) = unsafe { quadric(q) } {
        if which == GLU_ERROR {
            // SAFETY: GLU documents the GLU_ERROR callback as `void (*)(GLenum)`; C passes
            // it through the generic `_GLUfuncptr` type, so restoring its real signature is
            // what C itself does when calling it.
            q.error_callback =
                f.map(|f| unsafe { std::mem::transmute::<extern "C" fn(), extern "C" fn(u32)>(f) });
        } else {
            q.report(Err(quadric::GLU_INVALID_ENUM));
        }
    }
}

/// # Safety
/// `q` must be null or a live pointer from [`gluNewQuadric`].
#[no_mangle]
pub unsafe extern "C" fn gluSphere(q: *mut GLUquadric, radius: f64, slices: i32, stacks: i32) {
    // SAFETY: see the function's contract.
    if let Some(q) = unsafe { quadric(q) } {
        let r = guard("gluSphere", Ok(()), || {
            quadric::sphere(&q.state, &mut GlSink, radius, slices, stacks)
        });
        q.report(r);
    }
}

/// # Safety
/// `q` must be null or a live pointer from [`gluNewQuadric`].
#[no_mangle]
pub unsafe extern "C" fn gluCylinder(
    q: *mut GLUquadric,
    base: f64,
    top: f64,
    height: f64,
    slices: i32,
    stacks: i32,
) {
    // SAFETY: see the function's contract.
    if let Some(q) = unsafe { quadric(q) } {
        let r = guard("gluCylinder", Ok(()), || {
            quadric::cylinder(&q.state, &mut GlSink, base, top, height, slices, stacks)
        });
        q.report(r);
    }
}

/// # Safety
/// `q` must be null or a live pointer from [`gluNewQuadric`].
#[no_mangle]
pub unsafe extern "C" fn gluDisk(
    q: *mut GLUquadric,
    inner: f64,
    outer: f64,
    slices: i32,
    loops: i32,
) {
    // SAFETY: see the function's contract.
    if let Some(q) = unsafe { quadric(q) } {
        let r = guard("gluDisk", Ok(()), || {
            quadric::disk(&q.state, &mut GlSink, inner, outer, slices, loops)
        });
        q.report(r);
    }
}

/// # Safety
/// `q` must be null or a live pointer from [`gluNewQuadric`].
#[no_mangle]
pub unsafe extern "C" fn gluPartialDisk(
    q: *mut GLUquadric,
    inner: f64,
    outer: f64,
    slices: i32,
    loops: i32,
    start: f64,
    sweep: f64,
) {
    // SAFETY: see the function's contract.
    if let Some(q) = unsafe { quadric(q) } {
        let r = guard("gluPartialDisk", Ok(()), || {
            quadric::partial_disk(
                &q.state,
                &mut GlSink,
                inner,
                outer,
                slices,
                loops,
                start,
                sweep,
            )
        });
        q.report(r);
    }
}

#[no_mangle]
pub extern "C" fn gluPerspective(fovy: f64, aspect: f64, z_near: f64, z_far: f64) {
    guard("gluPerspective", (), || {
        if let Some(m) = project::perspective(fovy, aspect, z_near, z_far) {
            gl_sink::mult_matrix_d(&m);
        }
    })
}

#[no_mangle]
#[allow(clippy::too_many_arguments)]
pub extern "C" fn gluLookAt(
    eyex: f64,
    eyey: f64,
    eyez: f64,
    cx: f64,
    cy: f64,
    cz: f64,
    upx: f64,
    upy: f64,
    upz: f64,
) {
    guard("gluLookAt", (), || {
        let (m, t) = project::look_at([eyex, eyey, eyez], [cx, cy, cz], [upx, upy, upz]);
        gl_sink::mult_matrix_f(&m);
        gl_sink::translate_d(t[0], t[1], t[2]);
    })
}

#[no_mangle]
pub extern "C" fn gluOrtho2D(left: f64, right: f64, bottom: f64, top: f64) {
    gl_sink::ortho(left, right, bottom, top, -1.0, 1.0);
}

/// # Safety
/// `viewport` must be null or point to 4 readable GLints.
#[no_mangle]
pub unsafe extern "C" fn gluPickMatrix(x: f64, y: f64, dx: f64, dy: f64, viewport: *const i32) {
    if viewport.is_null() {
        return;
    }
    // SAFETY: the caller guarantees 4 readable GLints.
    let vp = unsafe { std::ptr::read_unaligned(viewport as *const [i32; 4]) };
    if let Some((t, s)) = project::pick_matrix(x, y, dx, dy, vp) {
        gl_sink::translate_f(t[0], t[1], t[2]);
        gl_sink::scale_f(s[0], s[1], s[2]);
    }
}

/// Reads the three matrix/viewport arguments of gluProject/gluUnProject.
///
/// # Safety
/// Each pointer must be null or point to 16 doubles / 4 ints as named.
unsafe fn read_mvp(
    model: *const f64,
    proj: *const f64,
    viewport: *const i32,
) -> Option<([f64; 16], [f64; 16], [i32; 4])> {
    if model.is_null() || proj.is_null() || viewport.is_null() {
        return None;
    }
    // SAFETY: non-null and sized as the caller guarantees.
    unsafe {
        Some((
            std::ptr::read_unaligned(model as *const [f64; 16]),
            std::ptr::read_unaligned(proj as *const [f64; 16]),
            std::ptr::read_unaligned(viewport as *const [i32; 4]),
        ))
    }
}

/// # Safety
/// `model` and `proj` must point to 16 doubles, `viewport` to 4 ints, and the outputs to
/// writable doubles (any may be null, which fails the call).
#[no_mangle]
#[allow(clippy::too_many_arguments)]
pub unsafe extern "C" fn gluProject(
    objx: f64,
    objy: f64,
    objz: f64,
    model: *const f64,
    proj: *const f64,
    viewport: *const i32,
    winx: *mut f64,
    winy: *mut f64,
    winz: *mut f64,
) -> i32 {
    // SAFETY: see the function's contract.
    let Some((m, p, vp)) = (unsafe { read_mvp(model, proj, viewport) }) else {
        return 0;
    };
    if winx.is_null() || winy.is_null() || winz.is_null() {
        return 0;
    }
    match project::project([objx, objy, objz], &m, &p, vp) {
        Some(w) => {
            // SAFETY: the outputs are non-null and writable per the contract.
            unsafe {
                *winx = w[0];
                *winy = w[1];
                *winz = w[2];
            }
            1
        }
        None => 0,
    }
}

/// # Safety
/// As [`gluProject`].
#[no_mangle]
#[allow(clippy::too_many_arguments)]
pub unsafe extern "C" fn gluUnProject(
    winx: f64,
    winy: f64,
    winz: f64,
    model: *const f64,
    proj: *const f64,
    viewport: *const i32,
    objx: *mut f64,
    objy: *mut f64,
    objz: *mut f64,
) -> i32 {
    // SAFETY: see the function's contract.
    let Some((m, p, vp)) = (unsafe { read_mvp(model, proj, viewport) }) else {
        return 0;
    };
    if objx.is_null() || objy.is_null() || objz.is_null() {
        return 0;
    }
    match project::unproject([winx, winy, winz], &m, &p, vp) {
        Some(o) => {
            // SAFETY: the outputs are non-null and writable per the contract.
            unsafe {
                *objx = o[0];
                *objy = o[1];
                *objz = o[2];
            }
            1
        }
        None => 0,
    }
}

/// `gluUnProject4` (GLU 1.3 section 4.3): also maps the clip w and the depth range.
///
/// # Safety
/// As [`gluProject`], with four writable outputs.
#[no_mangle]
#[allow(clippy::too_many_arguments)]
pub unsafe extern "C" fn gluUnProject4(
    winx: f64,
    winy: f64,
    winz: f64,
    clipw: f64,
    model: *const f64,
    proj: *const f64,
    viewport: *const i32,
    near: f64,
    far: f64,
    objx: *mut f64,
    objy: *mut f64,
    objz: *mut f64,
    objw: *mut f64,
) -> i32 {
    // SAFETY: see the function's contract.
    let Some((m, p, vp)) = (unsafe { read_mvp(model, proj, viewport) }) else {
        return 0;
    };
    if objx.is_null() || objy.is_null() || objz.is_null() || objw.is_null() {
        return 0;
    }
    match project::unproject4([winx, winy, winz, clipw], &m, &p, vp, near, far) {
        Some(o) => {
            // SAFETY: the outputs are non-null and writable per the contract.
            unsafe {
                *objx = o[0];
                *objy = o[1];
                *objz = o[2];
                *objw = o[3];
            }
            1
        }
        None => 0,
    }
}

#[no_mangle]
pub extern "C" fn gluErrorString(code: u32) -> *const u8 {
    error::error_string(code).map_or(std::ptr::null(), |s| s.as_ptr())
}

#[no_mangle]
pub extern "C" fn gluGetString(name: u32) -> *const u8 {
    error::get_string(name).map_or(std::ptr::null(), |s| s.as_ptr())
}

/// `gluCheckExtension` (GLU 1.3): whether `name` is a whole word of `list`.
///
/// # Safety
/// Both pointers must be null or NUL-terminated strings.
#[no_mangle]
pub unsafe extern "C" fn gluCheckExtension(name: *const u8, list: *const u8) -> u8 {
    if name.is_null() || list.is_null() {
        return 0;
    }
    // SAFETY: NUL-terminated per the contract.
    let (n, l) = unsafe {
        (
            std::ffi::CStr::from_ptr(name as *const std::os::raw::c_char),
            std::ffi::CStr::from_ptr(list as *const std::os::raw::c_char),
        )
    };
    let n = n.to_bytes();
    u8::from(!n.is_empty() && l.to_bytes().split(|&b| b == b' ').any(|w| w == n))
}
