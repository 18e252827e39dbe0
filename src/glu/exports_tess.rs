//! The exported tessellator entry points (GLU 1.3 chapter 5): `gluNewTess`, `gluTessCallback`,
//! `gluTessProperty`, `gluTessVertex`, ... and the GLU 1.1 `gluBeginPolygon` /
//! `gluNextContour` / `gluEndPolygon`. They keep the C-side state (callbacks, vertex data,
//! polygon data) and drive the pure [`super::tess::Tessellator`]; output goes to the
//! application's callbacks, which usually forward it to GL. A panic never unwinds into C.
//!
//! Callback precedence follows the GLU specification: a `_DATA` callback, when set, is called
//! instead of its plain form. With an edge-flag callback set, output is GL_TRIANGLES with an
//! edge flag before every vertex where it changes (the first vertex of each primitive always
//! gets one); without one, no edge flags are sent.

use super::exports::guard;
use super::tess::{self, Output, State, Tessellator, VRef};
use std::os::raw::c_void;

type Generic = extern "C" fn();
type CombineFn = extern "C" fn(*const f64, *const *mut c_void, *const f32, *mut *mut c_void);
type CombineDataFn =
    extern "C" fn(*const f64, *const *mut c_void, *const f32, *mut *mut c_void, *mut c_void);

/// The application's callbacks (all optional).
#[derive(Clone, Copy, Default)]
struct Callbacks {
    begin: Option<extern "C" fn(u32)>,
    begin_data: Option<extern "C" fn(u32, *mut c_void)>,
    vertex: Option<extern "C" fn(*mut c_void)>,
    vertex_data: Option<extern "C" fn(*mut c_void, *mut c_void)>,
    end: Option<extern "C" fn()>,
    end_data: Option<extern "C" fn(*mut c_void)>,
    error: Option<extern "C" fn(u32)>,
    error_data: Option<extern "C" fn(u32, *mut c_void)>,
    edge_flag: Option<extern "C" fn(u8)>,
    edge_flag_data: Option<extern "C" fn(u8, *mut c_void)>,
    combine: Option<CombineFn>,
    combine_data: Option<CombineDataFn>,
}

/// `GLUtesselator`: opaque to C.
pub struct GLUtesselator {
    core: Tessellator,
    /// The data pointer of each vertex of the polygon being defined, by vertex id.
    data: Vec<*mut c_void>,
    polygon_data: *mut c_void,
    cb: Callbacks,
}

/// What a callback needs, copied out of the tessellator so that no borrow of it is held
/// while application code runs.
#[derive(Clone, Copy)]
struct Sender {
    cb: Callbacks,
    polygon_data: *mut c_void,
}

impl Sender {
    fn error(&self, code: u32) {
        if let Some(f) = self.cb.error_data {
            f(code, self.polygon_data);
        } else if let Some(f) = self.cb.error {
            f(code);
        }
    }
    fn errors(&self, codes: &[u32]) {
        for &c in codes {
            self.error(c);
        }
    }
    fn begin(&self, mode: u32) {
        if let Some(f) = self.cb.begin_data {
            f(mode, self.polygon_data);
        } else if let Some(f) = self.cb.begin {
            f(mode);
        }
    }
    fn vertex(&self, data: *mut c_void) {
        if let Some(f) = self.cb.vertex_data {
            f(data, self.polygon_data);
        } else if let Some(f) = self.cb.vertex {
            f(data);
        }
    }
    fn end(&self) {
        if let Some(f) = self.cb.end_data {
            f(self.polygon_data);
        } else if let Some(f) = self.cb.end {
            f();
        }
    }
    fn has_edge_flag(&self) -> bool {
        self.cb.edge_flag.is_some() || self.cb.edge_flag_data.is_some()
    }
    fn edge_flag(&self, flag: bool) {
        if let Some(f) = self.cb.edge_flag_data {
            f(u8::from(flag), self.polygon_data);
        } else if let Some(f) = self.cb.edge_flag {
            f(u8::from(flag));
        }
    }
    /// The combine callback's vertex data, or null when there is no callback or it gave none.
    fn combine(&self, v: &tess::NewVertex, sources: [*mut c_void; 4]) -> *mut c_void {
        let mut out: *mut c_void = std::ptr::null_mut();
        let (c, s, w) = (v.coords.as_ptr(), sources.as_ptr(), v.weights.as_ptr());
        if let Some(f) = self.cb.combine_data {
            f(c, s, w, &mut out, self.polygon_data);
        } else if let Some(f) = self.cb.combine {
            f(c, s, w, &mut out);
        }
        out
    }

    /// Sends one polygon's output: combined vertices first (GLU_TESS_NEED_COMBINE_CALLBACK
    /// and no output if one cannot be made), then the primitives.
    fn output(&self, out: &Output, data: &[*mut c_void]) {
        let input = |id: usize| data.get(id).copied().unwrap_or(std::ptr::null_mut());
        let mut made = Vec::with_capacity(out.new_vertices.len());
        for v in &out.new_vertices {
            let d = self.combine(v, v.sources.map(input));
            if d.is_null() {
                self.error(tess::GLU_TESS_NEED_COMBINE_CALLBACK);
                return;
            }
            made.push(d);
        }
        let flags = self.has_edge_flag();
        for p in &out.primitives {
            self.begin(p.mode);
            let mut current = None;
            for &(v, flag) in &p.vertices {
                if flags && p.mode == tess::GL_TRIANGLES && current != Some(flag) {
                    self.edge_flag(flag);
                    current = Some(flag);
                }
                self.vertex(match v {
                    VRef::Input(id) => input(id),
                    VRef::New(k) => made[k],
                });
            }
            self.end();
        }
    }
}

/// Runs `f` on the tessellator (inside [`guard`]), then reports the errors it raised, with
/// the polygon data as it was before the call (as libGLU does: the errors of a
/// gluTessBeginPolygon that abandons a polygon carry the abandoned polygon's data).
///
/// # Safety
/// `tess` must be null or a live pointer from [`gluNewTess`].
unsafe fn with_tess(name: &str, tess: *mut GLUtesselator, f: impl FnOnce(&mut GLUtesselator)) {
    // SAFETY: guaranteed by the caller; null yields None.
    let Some(t) = (unsafe { tess.as_mut() }) else {
        return;
    };
    let before = Sender {
        cb: t.cb,
        polygon_data: t.polygon_data,
    };
    guard(name, (), || f(t));
    let errors = t.core.take_errors();
    let sender = Sender { cb: t.cb, ..before };
    sender.errors(&errors);
}

/// A call that supplies gluTessBeginPolygon when it is missing gets null polygon data.
fn implicit_polygon(t: &mut GLUtesselator) {
    if t.core.state() == State::Dormant {
        t.polygon_data = std::ptr::null_mut();
    }
}

#[no_mangle]
pub extern "C" fn gluNewTess() -> *mut GLUtesselator {
    guard("gluNewTess", std::ptr::null_mut(), || {
        Box::into_raw(Box::new(GLUtesselator {
            core: Tessellator::default(),
            data: Vec::new(),
            polygon_data: std::ptr::null_mut(),
            cb: Callbacks::default(),
        }))
    })
}

/// # Safety
/// `tess` must be null or a live pointer from [`gluNewTess`]; it is invalid afterwards.
#[no_mangle]
pub unsafe extern "C" fn gluDeleteTess(tess: *mut GLUtesselator) {
    if tess.is_null() {
        return;
    }
    // SAFETY: see the function's contract.
    unsafe { with_tess("gluDeleteTess", tess, |t| t.core.abandon()) };
    // SAFETY: `tess` came from Box::into_raw in gluNewTess and is deleted once.
    drop(unsafe { Box::from_raw(tess) });
}

/// # Safety
/// `tess` must be null or a live pointer from [`gluNewTess`].
#[no_mangle]
pub unsafe extern "C" fn gluTessProperty(tess: *mut GLUtesselator, which: u32, value: f64) {
    // SAFETY: see the function's contract.
    unsafe {
        with_tess("gluTessProperty", tess, |t| {
            t.core.set_property(which, value)
        })
    };
}

/// # Safety
/// `tess` must be null or a live pointer from [`gluNewTess`]; `value` null or writable.
#[no_mangle]
pub unsafe extern "C" fn gluGetTessProperty(tess: *mut GLUtesselator, which: u32, value: *mut f64) {
    let mut v = 0.0;
    // SAFETY: see the function's contract.
    unsafe {
        with_tess("gluGetTessProperty", tess, |t| {
            v = t.core.get_property(which)
        })
    };
    if !value.is_null() {
        // SAFETY: non-null and writable per the contract.
        unsafe { value.write_unaligned(v) };
    }
}

/// # Safety
/// `tess` must be null or a live pointer from [`gluNewTess`].
#[no_mangle]
pub unsafe extern "C" fn gluTessNormal(tess: *mut GLUtesselator, x: f64, y: f64, z: f64) {
    // SAFETY: see the function's contract.
    unsafe { with_tess("gluTessNormal", tess, |t| t.core.normal = [x, y, z]) };
}

/// # Safety
/// `tess` must be null or a live pointer from [`gluNewTess`]; `f` must be null or a function
/// with the signature GLU documents for `which`.
#[no_mangle]
pub unsafe extern "C" fn gluTessCallback(tess: *mut GLUtesselator, which: u32, f: Option<Generic>) {
    // SAFETY (all transmutes): C passes every callback through the generic `_GLUfuncptr`
    // type; GLU documents the real signature for each `which`, and restoring it is what C
    // itself does when calling it.
    macro_rules! set {
        ($field:ident, $ty:ty) => {
            |t: &mut GLUtesselator| {
                t.cb.$field = f.map(|f| unsafe { std::mem::transmute::<Generic, $ty>(f) })
            }
        };
    }
    let apply: Box<dyn FnOnce(&mut GLUtesselator)> = match which {
        tess::GLU_TESS_BEGIN => Box::new(set!(begin, extern "C" fn(u32))),
        tess::GLU_TESS_BEGIN_DATA => Box::new(set!(begin_data, extern "C" fn(u32, *mut c_void))),
        tess::GLU_TESS_VERTEX => Box::new(set!(vertex, extern "C" fn(*mut c_void))),
        tess::GLU_TESS_VERTEX_DATA => {
            Box::new(set!(vertex_data, extern "C" fn(*mut c_void, *mut c_void)))
        }
        tess::GLU_TESS_END => Box::new(|t: &mut GLUtesselator| t.cb.end = f),
        tess::GLU_TESS_END_DATA => Box::new(set!(end_data, extern "C" fn(*mut c_void))),
        tess::GLU_TESS_ERROR => Box::new(set!(error, extern "C" fn(u32))),
        tess::GLU_TESS_ERROR_DATA => Box::new(set!(error_data, extern "C" fn(u32, *mut c_void))),
        tess::GLU_TESS_EDGE_FLAG => Box::new(set!(edge_flag, extern "C" fn(u8))),
        tess::GLU_TESS_EDGE_FLAG_DATA => {
            Box::new(set!(edge_flag_data, extern "C" fn(u8, *mut c_void)))
        }
        tess::GLU_TESS_COMBINE => Box::new(set!(combine, CombineFn)),
        tess::GLU_TESS_COMBINE_DATA => Box::new(set!(combine_data, CombineDataFn)),
        _ => Box::new(|t: &mut GLUtesselator| t.core.raise(tess::GLU_INVALID_ENUM)),
    };
    // SAFETY: see the function's contract.
    unsafe { with_tess("gluTessCallback", tess, apply) };
}

/// # Safety
/// `tess` must be null or a live pointer from [`gluNewTess`].
#[no_mangle]
pub unsafe extern "C" fn gluTessBeginPolygon(tess: *mut GLUtesselator, data: *mut c_void) {
    // SAFETY: see the function's contract.
    unsafe {
        with_tess("gluTessBeginPolygon", tess, |t| {
            t.core.begin_polygon();
            t.polygon_data = data;
            t.data.clear();
        })
    };
}

/// # Safety
/// `tess` must be null or a live pointer from [`gluNewTess`].
#[no_mangle]
pub unsafe extern "C" fn gluTessBeginContour(tess: *mut GLUtesselator) {
    // SAFETY: see the function's contract.
    unsafe {
        with_tess("gluTessBeginContour", tess, |t| {
            implicit_polygon(t);
            t.core.begin_contour();
        })
    };
}

/// # Safety
/// `tess` must be null or a live pointer from [`gluNewTess`]; `location` null or 3 readable
/// doubles. `data` is only handed back to the callbacks.
#[no_mangle]
pub unsafe extern "C" fn gluTessVertex(
    tess: *mut GLUtesselator,
    location: *const f64,
    data: *mut c_void,
) {
    if location.is_null() {
        return;
    }
    // SAFETY: the caller guarantees 3 readable doubles.
    let coords = unsafe { std::ptr::read_unaligned(location as *const [f64; 3]) };
    // SAFETY: see the function's contract.
    unsafe {
        with_tess("gluTessVertex", tess, |t| {
            implicit_polygon(t);
            let id = t.core.vertex(coords);
            t.data.truncate(id);
            t.data.push(data);
        })
    };
}

/// # Safety
/// `tess` must be null or a live pointer from [`gluNewTess`].
#[no_mangle]
pub unsafe extern "C" fn gluTessEndContour(tess: *mut GLUtesselator) {
    // SAFETY: see the function's contract.
    unsafe {
        with_tess("gluTessEndContour", tess, |t| {
            implicit_polygon(t);
            t.core.end_contour();
        })
    };
}

/// # Safety
/// `tess` must be null or a live pointer from [`gluNewTess`].
#[no_mangle]
pub unsafe extern "C" fn gluTessEndPolygon(tess: *mut GLUtesselator) {
    let mut result = None;
    // SAFETY: see the function's contract.
    unsafe {
        with_tess("gluTessEndPolygon", tess, |t| {
            implicit_polygon(t);
            let out = t.core.end_polygon();
            let sender = Sender {
                cb: t.cb,
                polygon_data: t.polygon_data,
            };
            result = Some((out, std::mem::take(&mut t.data), sender));
            // The polygon data belongs to the polygon just ended.
            t.polygon_data = std::ptr::null_mut();
        })
    };
    // The state errors were reported by `with_tess`; now the output, with no borrow of the
    // tessellator held.
    if let Some((out, data, sender)) = result {
        guard("gluTessEndPolygon", (), || sender.output(&out, &data));
    }
}

/// GLU 1.1: `gluTessBeginPolygon(tess, NULL)` and `gluTessBeginContour(tess)`.
///
/// # Safety
/// `tess` must be null or a live pointer from [`gluNewTess`].
#[no_mangle]
pub unsafe extern "C" fn gluBeginPolygon(tess: *mut GLUtesselator) {
    // SAFETY: see the function's contract.
    unsafe {
        gluTessBeginPolygon(tess, std::ptr::null_mut());
        gluTessBeginContour(tess);
    }
}

/// GLU 1.1: ends the current contour and begins the next; the contour type (GLU_CW, GLU_CCW,
/// GLU_INTERIOR, GLU_EXTERIOR, GLU_UNKNOWN) is ignored, as GLU 1.3 allows.
///
/// # Safety
/// `tess` must be null or a live pointer from [`gluNewTess`].
#[no_mangle]
pub unsafe extern "C" fn gluNextContour(tess: *mut GLUtesselator, _contour_type: u32) {
    // SAFETY: see the function's contract.
    unsafe {
        gluTessEndContour(tess);
        gluTessBeginContour(tess);
    }
}

/// GLU 1.1: `gluTessEndContour(tess)` and `gluTessEndPolygon(tess)`.
///
/// # Safety
/// `tess` must be null or a live pointer from [`gluNewTess`].
#[no_mangle]
pub unsafe extern "C" fn gluEndPolygon(tess: *mut GLUtesselator) {
    // SAFETY: see the function's contract.
    unsafe {
        gluTessEndContour(tess);
        gluTessEndPolygon(tess);
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::cell::RefCell;

    thread_local! {
        static LOG: RefCell<Vec<String>> = const { RefCell::new(Vec::new()) };
    }

    fn log(s: String) {
        LOG.with(|l| l.borrow_mut().push(s));
    }
    fn take() -> Vec<String> {
        LOG.with(|l| std::mem::take(&mut *l.borrow_mut()))
    }

    extern "C" fn begin(mode: u32) {
        log(format!("begin {mode}"));
    }
    extern "C" fn begin_data(mode: u32, pd: *mut c_void) {
        log(format!("begin_data {mode} {}", pd as usize));
    }
    extern "C" fn vertex_data(v: *mut c_void, _pd: *mut c_void) {
        // SAFETY: every vertex datum in these tests is a [f64; 3].
        let p = unsafe { *(v as *const [f64; 3]) };
        log(format!("v {} {}", p[0], p[1]));
    }
    extern "C" fn end_data(pd: *mut c_void) {
        log(format!("end {}", pd as usize));
    }
    extern "C" fn error_data(e: u32, pd: *mut c_void) {
        log(format!("error {e} {}", pd as usize));
    }
    extern "C" fn flag_data(f: u8, _pd: *mut c_void) {
        log(format!("flag {f}"));
    }
    extern "C" fn combine_data(
        c: *const f64,
        d: *const *mut c_void,
        w: *const f32,
        out: *mut *mut c_void,
        pd: *mut c_void,
    ) {
        // SAFETY: the tessellator passes 3 coordinates, 4 data pointers and 4 weights.
        let (c, d, w) = unsafe {
            (
                std::ptr::read(c as *const [f64; 3]),
                std::ptr::read(d as *const [*mut c_void; 4]),
                std::ptr::read(w as *const [f32; 4]),
            )
        };
        assert!(d.iter().all(|p| !p.is_null()));
        log(format!("combine {} {} {w:?} {}", c[0], c[1], pd as usize));
        // Leaked: a few bytes per test run.
        let ptr = Box::into_raw(Box::new(c));
        // SAFETY: `out` is the writable result slot.
        unsafe { *out = ptr.cast() };
    }

    fn contour(t: *mut GLUtesselator, pts: &mut [[f64; 3]]) {
        // SAFETY: `t` is live; each point outlives the polygon.
        unsafe {
            gluTessBeginContour(t);
            for p in pts.iter_mut() {
                let ptr: *mut [f64; 3] = p;
                gluTessVertex(t, ptr.cast_const().cast(), ptr.cast());
            }
            gluTessEndContour(t);
        }
    }

    fn set(t: *mut GLUtesselator, which: u32, f: Generic) {
        // SAFETY: `t` is live and `f` has the signature GLU documents for `which`.
        unsafe { gluTessCallback(t, which, Some(f)) };
    }

    #[test]
    fn callbacks_polygon_data_and_errors() {
        let t = gluNewTess();
        // SAFETY (all transmutes): restoring the generic pointer type C callers use.
        unsafe {
            set(
                t,
                tess::GLU_TESS_BEGIN,
                std::mem::transmute::<extern "C" fn(u32), Generic>(begin),
            );
            set(
                t,
                tess::GLU_TESS_BEGIN_DATA,
                std::mem::transmute::<extern "C" fn(u32, *mut c_void), Generic>(begin_data),
            );
            set(
                t,
                tess::GLU_TESS_VERTEX_DATA,
                std::mem::transmute::<extern "C" fn(*mut c_void, *mut c_void), Generic>(
                    vertex_data,
                ),
            );
            set(
                t,
                tess::GLU_TESS_END_DATA,
                std::mem::transmute::<extern "C" fn(*mut c_void), Generic>(end_data),
            );
            set(
                t,
                tess::GLU_TESS_ERROR_DATA,
                std::mem::transmute::<extern "C" fn(u32, *mut c_void), Generic>(error_data),
            );
            set(
                t,
                tess::GLU_TESS_EDGE_FLAG_DATA,
                std::mem::transmute::<extern "C" fn(u8, *mut c_void), Generic>(flag_data),
            );
            set(
                t,
                tess::GLU_TESS_COMBINE_DATA,
                std::mem::transmute::<CombineDataFn, Generic>(combine_data),
            );
        }
        let mut bow = [
            [0.0, 0.0, 0.0],
            [2.0, 2.0, 0.0],
            [2.0, 0.0, 0.0],
            [0.0, 2.0, 0.0],
        ];
        // SAFETY: `t` is live until gluDeleteTess.
        unsafe { gluTessBeginPolygon(t, 7 as *mut c_void) };
        contour(t, &mut bow);
        unsafe { gluTessEndPolygon(t) };
        let l = take();
        // The _DATA form wins over the plain one; the crossing is combined first.
        assert_eq!(l[0], "combine 1 1 [0.25, 0.25, 0.25, 0.25] 7");
        assert_eq!(l[1], "begin_data 4 7");
        assert_eq!(l.last().unwrap(), "end 7");
        assert_eq!(l.iter().filter(|s| s.starts_with("v ")).count(), 6);
        assert!(l.iter().any(|s| s == "v 1 1"));
        assert!(l[2].starts_with("flag "));

        // A vertex outside any polygon: both begins supplied, reported with null data.
        let mut tri = [[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0]];
        unsafe {
            for p in tri.iter_mut() {
                let ptr: *mut [f64; 3] = p;
                gluTessVertex(t, ptr.cast_const().cast(), ptr.cast());
            }
            gluTessEndPolygon(t);
        }
        let l = take();
        assert_eq!(
            l[..3],
            ["error 100151 0", "error 100152 0", "error 100154 0"]
        );
        assert_eq!(l[3], "begin_data 4 0");

        // Without a combine callback a crossing is fatal: an error and no output.
        unsafe {
            gluTessCallback(t, tess::GLU_TESS_COMBINE_DATA, None);
            gluTessBeginPolygon(t, 9 as *mut c_void);
        }
        contour(t, &mut bow);
        unsafe { gluTessEndPolygon(t) };
        assert_eq!(take(), ["error 100156 9"]);

        // Properties and an unknown callback.
        let mut v = 0.0;
        unsafe {
            gluTessProperty(
                t,
                tess::GLU_TESS_WINDING_RULE,
                f64::from(tess::GLU_TESS_WINDING_POSITIVE),
            );
            gluGetTessProperty(t, tess::GLU_TESS_WINDING_RULE, &mut v);
            gluTessCallback(t, 1, None);
            gluTessBeginPolygon(t, 3 as *mut c_void);
            gluTessBeginContour(t);
            gluDeleteTess(t);
        }
        assert_eq!(v, f64::from(tess::GLU_TESS_WINDING_POSITIVE));
        assert_eq!(
            take(),
            ["error 100900 0", "error 100154 3", "error 100153 3"]
        );
    }

    #[test]
    fn old_interface_and_boundary_loops() {
        let t = gluNewTess();
        unsafe {
            set(
                t,
                tess::GLU_TESS_BEGIN,
                std::mem::transmute::<extern "C" fn(u32), Generic>(begin),
            );
            set(
                t,
                tess::GLU_TESS_VERTEX_DATA,
                std::mem::transmute::<extern "C" fn(*mut c_void, *mut c_void), Generic>(
                    vertex_data,
                ),
            );
            set(
                t,
                tess::GLU_TESS_END_DATA,
                std::mem::transmute::<extern "C" fn(*mut c_void), Generic>(end_data),
            );
            gluTessProperty(t, tess::GLU_TESS_BOUNDARY_ONLY, 1.0);
        }
        let mut outer = [
            [0.0, 0.0, 0.0],
            [4.0, 0.0, 0.0],
            [4.0, 4.0, 0.0],
            [0.0, 4.0, 0.0],
        ];
        let mut hole = [
            [1.0, 1.0, 0.0],
            [1.0, 3.0, 0.0],
            [3.0, 3.0, 0.0],
            [3.0, 1.0, 0.0],
        ];
        unsafe {
            gluBeginPolygon(t);
            for p in outer.iter_mut() {
                let ptr: *mut [f64; 3] = p;
                gluTessVertex(t, ptr.cast_const().cast(), ptr.cast());
            }
            gluNextContour(t, 100120);
            for p in hole.iter_mut() {
                let ptr: *mut [f64; 3] = p;
                gluTessVertex(t, ptr.cast_const().cast(), ptr.cast());
            }
            gluEndPolygon(t);
            gluDeleteTess(t);
        }
        let l = take();
        assert_eq!(l.iter().filter(|s| *s == "begin 2").count(), 2);
        assert_eq!(l.iter().filter(|s| *s == "end 0").count(), 2);
        assert_eq!(l.iter().filter(|s| s.starts_with("v ")).count(), 8);
    }
}
