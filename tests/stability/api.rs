//! The API where callers get it wrong: matrix stack overflow and underflow, NULL
//! pointers, invalid enums, commands between glBegin and glEnd that are not
//! allowed there, and calls with no current context. Each raises the error the
//! spec names (section 2.5; NULL is GL_INVALID_VALUE by the project's rule) and
//! leaves the state as it was, which is queried back to check.

use super::scene::*;
use super::target::*;
use gl_lite::ffi::enums::*;
use gl_lite::ffi::gl::*;
use gl_lite::ffi::osmesa::*;
use std::ptr::{null, null_mut};

/// A named API call of a table of cases.
type Call = Box<dyn Fn()>;

// ---- matrix stacks (section 2.11.2) ----

/// Pushes `mode`'s stack until it overflows; checks depth and top are unchanged,
/// then pops down to one matrix and once more (underflow).
fn overflow_and_underflow(mode: GLenum, depth_q: GLenum, matrix_q: GLenum, max: i32) {
    glMatrixMode(mode);
    glLoadIdentity();
    glTranslatef(1.0, 2.0, 3.0);
    for _ in 1..max {
        glPushMatrix();
    }
    assert_eq!(errors(), vec![]);
    assert_eq!(get_ints(depth_q)[0], max);
    glScalef(2.0, 2.0, 2.0);
    let top = get_floats(matrix_q);
    glPushMatrix();
    assert_eq!(errors(), vec![GL_STACK_OVERFLOW], "push on a full stack");
    assert_eq!(get_ints(depth_q)[0], max, "depth after overflow");
    assert_eq!(get_floats(matrix_q), top, "top after overflow");
    for _ in 1..max {
        glPopMatrix();
    }
    assert_eq!(errors(), vec![]);
    let bottom = get_floats(matrix_q);
    assert_eq!(
        bottom[12..15],
        [1.0, 2.0, 3.0],
        "the bottom matrix survived"
    );
    glPopMatrix();
    assert_eq!(errors(), vec![GL_STACK_UNDERFLOW], "pop of the last matrix");
    assert_eq!(get_ints(depth_q)[0], 1);
    assert_eq!(get_floats(matrix_q), bottom);
}

#[test]
fn matrix_stack_overflow_and_underflow_raise_errors_and_keep_the_stack() {
    let _s = serial();
    let _t = Target::new(8, 8);
    assert_eq!(get_ints(GL_MAX_MODELVIEW_STACK_DEPTH)[0], 32);
    assert_eq!(get_ints(GL_MAX_PROJECTION_STACK_DEPTH)[0], 32);
    assert_eq!(get_ints(GL_MAX_TEXTURE_STACK_DEPTH)[0], 10);
    overflow_and_underflow(
        GL_MODELVIEW,
        GL_MODELVIEW_STACK_DEPTH,
        GL_MODELVIEW_MATRIX,
        32,
    );
    overflow_and_underflow(
        GL_PROJECTION,
        GL_PROJECTION_STACK_DEPTH,
        GL_PROJECTION_MATRIX,
        32,
    );
    overflow_and_underflow(GL_TEXTURE, GL_TEXTURE_STACK_DEPTH, GL_TEXTURE_MATRIX, 10);
}

#[test]
fn drawing_after_an_overflow_uses_the_unchanged_top_matrix() {
    let _s = serial();
    let draw = |overflow: bool| {
        let t = Target::new(32, 32);
        ortho2d();
        glTranslatef(0.5, 0.0, 0.0);
        if overflow {
            for _ in 0..40 {
                glPushMatrix();
                glTranslatef(0.0, 0.0, 0.0);
            }
            assert_eq!(errors(), vec![GL_STACK_OVERFLOW]);
        }
        glColor3f(1.0, 1.0, 1.0);
        quad(-0.25, -0.25, 0.25, 0.25, 0.0);
        t.finish()
    };
    assert_eq!(draw(true), draw(false));
}

// ---- NULL pointers ----

/// Runs `call` and expects GL_INVALID_VALUE from it.
#[track_caller]
fn expect_invalid_value(name: &str, call: impl FnOnce()) {
    call();
    assert_eq!(errors(), vec![GL_INVALID_VALUE], "{name}(NULL)");
}

#[test]
fn null_pointers_are_invalid_value_and_change_nothing() {
    let _s = serial();
    let t = Target::new(8, 8);
    lightv(GL_LIGHT0, GL_DIFFUSE, [0.25, 0.5, 0.75, 1.0]);
    matv(GL_FRONT, GL_AMBIENT, [0.1, 0.2, 0.3, 1.0]);
    glColor4f(0.5, 0.25, 0.125, 1.0);
    glNormal3f(0.0, 1.0, 0.0);
    glTranslatef(1.0, 2.0, 3.0);
    let mv = get_floats(GL_MODELVIEW_MATRIX);
    let light = get_light(GL_LIGHT0, GL_DIFFUSE);
    let mat = get_material(GL_FRONT, GL_AMBIENT);
    let model_ambient = get_floats(GL_LIGHT_MODEL_AMBIENT);
    let colour = get_floats(GL_CURRENT_COLOR);
    let normal = get_floats(GL_CURRENT_NORMAL);
    assert_eq!(errors(), vec![]);
    // SAFETY (all calls below): NULL is what is being tested; the library must not dereference it.
    unsafe {
        expect_invalid_value("glLightfv", || glLightfv(GL_LIGHT0, GL_DIFFUSE, null()));
        expect_invalid_value("glLightiv", || glLightiv(GL_LIGHT0, GL_DIFFUSE, null()));
        expect_invalid_value("glMaterialfv", || {
            glMaterialfv(GL_FRONT, GL_AMBIENT, null())
        });
        expect_invalid_value("glMaterialiv", || {
            glMaterialiv(GL_FRONT, GL_AMBIENT, null())
        });
        expect_invalid_value("glLightModelfv", || {
            glLightModelfv(GL_LIGHT_MODEL_AMBIENT, null())
        });
        expect_invalid_value("glLightModeliv", || {
            glLightModeliv(GL_LIGHT_MODEL_AMBIENT, null())
        });
        expect_invalid_value("glLoadMatrixf", || glLoadMatrixf(null()));
        expect_invalid_value("glLoadMatrixd", || glLoadMatrixd(null()));
        expect_invalid_value("glMultMatrixf", || glMultMatrixf(null()));
        expect_invalid_value("glMultMatrixd", || glMultMatrixd(null()));
        expect_invalid_value("glClipPlane", || glClipPlane(GL_CLIP_PLANE0, null()));
        expect_invalid_value("glGetClipPlane", || {
            glGetClipPlane(GL_CLIP_PLANE0, null_mut())
        });
        expect_invalid_value("glGetFloatv", || {
            glGetFloatv(GL_MODELVIEW_MATRIX, null_mut())
        });
        expect_invalid_value("glGetDoublev", || {
            glGetDoublev(GL_MODELVIEW_MATRIX, null_mut())
        });
        expect_invalid_value("glGetIntegerv", || glGetIntegerv(GL_VIEWPORT, null_mut()));
        expect_invalid_value("glGetBooleanv", || glGetBooleanv(GL_LIGHTING, null_mut()));
        expect_invalid_value("glGetLightfv", || {
            glGetLightfv(GL_LIGHT0, GL_DIFFUSE, null_mut())
        });
        expect_invalid_value("glGetLightiv", || {
            glGetLightiv(GL_LIGHT0, GL_DIFFUSE, null_mut())
        });
        expect_invalid_value("glGetMaterialfv", || {
            glGetMaterialfv(GL_FRONT, GL_AMBIENT, null_mut())
        });
        expect_invalid_value("glGetMaterialiv", || {
            glGetMaterialiv(GL_FRONT, GL_AMBIENT, null_mut())
        });
        expect_invalid_value("glReadPixels", || {
            glReadPixels(0, 0, 8, 8, GL_RGBA, GL_UNSIGNED_BYTE, null_mut())
        });
        expect_invalid_value("glReadPixels depth", || {
            glReadPixels(0, 0, 1, 1, GL_DEPTH_COMPONENT, GL_FLOAT, null_mut())
        });
        expect_invalid_value("glVertex3fv", || glVertex3fv(null()));
        expect_invalid_value("glVertex4dv", || glVertex4dv(null()));
        expect_invalid_value("glNormal3fv", || glNormal3fv(null()));
        expect_invalid_value("glColor4fv", || glColor4fv(null()));
        expect_invalid_value("glColor3ubv", || glColor3ubv(null()));
        expect_invalid_value("glTexCoord2fv", || glTexCoord2fv(null()));
        expect_invalid_value("glEdgeFlagv", || glEdgeFlagv(null()));
        // Inside glBegin/glEnd a NULL vertex is skipped too (and the primitive goes on).
        glBegin(GL_TRIANGLES);
        glVertex3fv(null());
        glEnd();
        assert_eq!(
            errors(),
            vec![GL_INVALID_VALUE],
            "glVertex3fv(NULL) in glBegin"
        );
    }
    assert_eq!(get_floats(GL_MODELVIEW_MATRIX), mv);
    assert_eq!(get_light(GL_LIGHT0, GL_DIFFUSE), light);
    assert_eq!(get_material(GL_FRONT, GL_AMBIENT), mat);
    assert_eq!(get_floats(GL_LIGHT_MODEL_AMBIENT), model_ambient);
    assert_eq!(get_floats(GL_CURRENT_COLOR), colour);
    assert_eq!(get_floats(GL_CURRENT_NORMAL), normal);
    assert_eq!(errors(), vec![]);
    let _ = t.finish();
}

#[test]
fn null_pointers_to_osmesa_are_refused_without_a_crash() {
    let _s = serial();
    let t = Target::new(8, 8);
    // SAFETY (all calls below): NULL arguments are what is being tested.
    unsafe {
        OSMesaGetIntegerv(OSMESA_WIDTH, null_mut());
        let (mut w, mut h, mut b) = (0, 0, 0);
        let mut p: *mut GLvoid = null_mut();
        assert_eq!(
            OSMesaGetDepthBuffer(t.ctx, null_mut(), &mut h, &mut b, &mut p),
            GL_FALSE
        );
        assert_eq!(
            OSMesaGetColorBuffer(t.ctx, &mut w, &mut h, &mut b, null_mut()),
            GL_FALSE
        );
        assert_eq!(
            OSMesaGetDepthBuffer(null_mut(), &mut w, &mut h, &mut b, &mut p),
            GL_FALSE
        );
        assert!(OSMesaGetProcAddress(null()).is_none());
        let defaults = OSMesaCreateContextAttribs(null(), null_mut());
        assert!(
            !defaults.is_null(),
            "a NULL attribute list means the defaults"
        );
        OSMesaDestroyContext(defaults);
        assert_eq!(
            OSMesaMakeCurrent(t.ctx, null_mut(), GL_UNSIGNED_BYTE, 8, 8),
            GL_FALSE
        );
        OSMesaDestroyContext(null_mut());
    }
    // The failed bind left the context current on its buffer.
    assert_eq!(OSMesaGetCurrentContext(), t.ctx);
    glClearColor(0.0, 1.0, 0.0, 1.0);
    glClear(GL_COLOR_BUFFER_BIT);
    assert_eq!(t.finish().rgb(0, 0), [0, 255, 0]);
    assert_eq!(errors(), vec![]);
}

// ---- invalid enums ----

#[test]
fn invalid_enums_are_invalid_enum_and_change_nothing() {
    let _s = serial();
    let _t = Target::new(8, 8);
    const BAD: GLenum = 0x1234;
    let v = [1.0f32, 0.5, 0.25, 1.0];
    let state = || {
        (
            get_ints(GL_MATRIX_MODE)[0],
            get_ints(GL_SHADE_MODEL)[0],
            get_ints(GL_DEPTH_FUNC)[0],
            get_ints(GL_CULL_FACE_MODE)[0],
            get_ints(GL_FRONT_FACE)[0],
            get_ints(GL_POLYGON_MODE),
            get_ints(GL_COLOR_MATERIAL_PARAMETER)[0],
            get_ints(GL_LIGHT_MODEL_COLOR_CONTROL)[0],
            get_light(GL_LIGHT0, GL_DIFFUSE),
            get_material(GL_FRONT, GL_DIFFUSE),
            get_ints(GL_PACK_ALIGNMENT)[0],
            glIsEnabled(GL_LIGHTING),
        )
    };
    let before = state();
    let calls: Vec<(&str, Call)> = vec![
        ("glEnable", Box::new(|| glEnable(BAD))),
        (
            "glEnable(GL_LIGHT0 + 8)",
            Box::new(|| glEnable(GL_LIGHT0 + 8)),
        ),
        ("glDisable", Box::new(|| glDisable(BAD))),
        ("glIsEnabled", Box::new(|| assert_eq!(glIsEnabled(BAD), 0))),
        ("glMatrixMode", Box::new(|| glMatrixMode(BAD))),
        ("glShadeModel", Box::new(|| glShadeModel(BAD))),
        ("glDepthFunc", Box::new(|| glDepthFunc(BAD))),
        ("glCullFace", Box::new(|| glCullFace(BAD))),
        ("glFrontFace", Box::new(|| glFrontFace(BAD))),
        (
            "glPolygonMode face",
            Box::new(|| glPolygonMode(BAD, GL_LINE)),
        ),
        (
            "glPolygonMode mode",
            Box::new(|| glPolygonMode(GL_FRONT, BAD)),
        ),
        (
            "glColorMaterial face",
            Box::new(|| glColorMaterial(BAD, GL_DIFFUSE)),
        ),
        (
            "glColorMaterial mode",
            Box::new(|| glColorMaterial(GL_FRONT, BAD)),
        ),
        ("glLightModeli", Box::new(|| glLightModeli(BAD, 1))),
        (
            "glLightModeli colour control",
            Box::new(|| glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, BAD as i32)),
        ),
        // SAFETY: v holds four floats.
        (
            "glLightfv light",
            Box::new(move || unsafe { glLightfv(GL_LIGHT0 + 8, GL_DIFFUSE, v.as_ptr()) }),
        ),
        (
            "glLightfv pname",
            Box::new(move || unsafe { glLightfv(GL_LIGHT0, GL_SHININESS, v.as_ptr()) }),
        ),
        (
            "glLightf vector pname",
            Box::new(|| glLightf(GL_LIGHT0, GL_DIFFUSE, 0.0)),
        ),
        (
            "glMaterialfv face",
            Box::new(move || unsafe { glMaterialfv(BAD, GL_DIFFUSE, v.as_ptr()) }),
        ),
        (
            "glMaterialfv pname",
            Box::new(move || unsafe { glMaterialfv(GL_FRONT, GL_POSITION, v.as_ptr()) }),
        ),
        (
            "glMaterialf vector pname",
            Box::new(|| glMaterialf(GL_FRONT, GL_DIFFUSE, 0.0)),
        ),
        ("glBegin", Box::new(|| glBegin(BAD))),
        (
            "glBegin(GL_POLYGON + 1)",
            Box::new(|| glBegin(GL_POLYGON + 1)),
        ),
        ("glHint target", Box::new(|| glHint(BAD, GL_NICEST))),
        ("glHint mode", Box::new(|| glHint(GL_FOG_HINT, BAD))),
        ("glPixelStorei", Box::new(|| glPixelStorei(BAD, 1))),
        (
            "glGetString",
            Box::new(|| assert!(glGetString(BAD).is_null())),
        ),
        (
            "glGetFloatv",
            Box::new(|| {
                let mut f = [7.0f32; 16];
                // SAFETY: 16 floats.
                unsafe { glGetFloatv(BAD, f.as_mut_ptr()) };
                assert_eq!(f, [7.0; 16], "nothing written");
            }),
        ),
        (
            "glGetLightfv",
            Box::new(|| {
                let mut f = [7.0f32; 4];
                // SAFETY: 4 floats.
                unsafe { glGetLightfv(GL_LIGHT0, BAD, f.as_mut_ptr()) };
                assert_eq!(f, [7.0; 4], "nothing written");
            }),
        ),
        (
            "glGetMaterialfv(GL_FRONT_AND_BACK)",
            Box::new(|| {
                let mut f = [7.0f32; 4];
                // SAFETY: 4 floats.
                unsafe { glGetMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, f.as_mut_ptr()) };
                assert_eq!(f, [7.0; 4], "nothing written");
            }),
        ),
        (
            "glReadPixels format",
            Box::new(|| {
                let mut b = [7u8; 64];
                // SAFETY: 64 bytes, more than one pixel of any format.
                unsafe {
                    glReadPixels(
                        0,
                        0,
                        1,
                        1,
                        BAD,
                        GL_UNSIGNED_BYTE,
                        b.as_mut_ptr() as *mut GLvoid,
                    )
                };
                assert_eq!(b, [7; 64], "nothing written");
            }),
        ),
        (
            "glReadPixels type",
            Box::new(|| {
                let mut b = [7u8; 64];
                // SAFETY: as above.
                unsafe { glReadPixels(0, 0, 1, 1, GL_RGBA, BAD, b.as_mut_ptr() as *mut GLvoid) };
                assert_eq!(b, [7; 64], "nothing written");
            }),
        ),
        (
            "glClipPlane(GL_CLIP_PLANE0 + 6)",
            Box::new(|| {
                let p = [1.0f64; 4];
                // SAFETY: 4 doubles.
                unsafe { glClipPlane(GL_CLIP_PLANE0 + 6, p.as_ptr()) };
            }),
        ),
    ];
    for (name, call) in &calls {
        call();
        assert_eq!(errors(), vec![GL_INVALID_ENUM], "{name}");
        assert_eq!(state(), before, "state after {name}");
    }
    // None of them left a glBegin open.
    glMatrixMode(GL_MODELVIEW);
    assert_eq!(errors(), vec![]);
}

#[test]
fn only_the_first_error_is_kept_until_glgeterror() {
    let _s = serial();
    let _t = Target::new(8, 8);
    glEnable(0x1234);
    glPopMatrix();
    glLineWidth(-1.0);
    assert_eq!(glGetError(), GL_INVALID_ENUM);
    assert_eq!(glGetError(), GL_NO_ERROR);
}

// ---- commands between glBegin and glEnd (section 2.6.3) ----

#[test]
fn commands_not_allowed_between_begin_and_end_are_invalid_operation() {
    let _s = serial();
    let t = Target::new(32, 32);
    ortho2d();
    let v = [0.5f32; 4];
    let mut px = [7u8; 16];
    let pxp = px.as_mut_ptr();
    let calls: Vec<(&str, Call)> = vec![
        ("glEnable", Box::new(|| glEnable(GL_LIGHTING))),
        ("glDisable", Box::new(|| glDisable(GL_DITHER))),
        (
            "glIsEnabled",
            Box::new(|| assert_eq!(glIsEnabled(GL_DITHER), 0)),
        ),
        // SAFETY: v holds four floats.
        (
            "glLightfv",
            Box::new(move || unsafe { glLightfv(GL_LIGHT0, GL_DIFFUSE, v.as_ptr()) }),
        ),
        (
            "glLightModeli",
            Box::new(|| glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, 1)),
        ),
        (
            "glColorMaterial",
            Box::new(|| glColorMaterial(GL_FRONT, GL_EMISSION)),
        ),
        ("glShadeModel", Box::new(|| glShadeModel(GL_FLAT))),
        ("glMatrixMode", Box::new(|| glMatrixMode(GL_PROJECTION))),
        ("glLoadIdentity", Box::new(|| glLoadIdentity())),
        ("glPushMatrix", Box::new(|| glPushMatrix())),
        ("glPopMatrix", Box::new(|| glPopMatrix())),
        ("glTranslatef", Box::new(|| glTranslatef(1.0, 0.0, 0.0))),
        ("glRotatef", Box::new(|| glRotatef(90.0, 0.0, 0.0, 1.0))),
        (
            "glOrtho",
            Box::new(|| glOrtho(-2.0, 2.0, -2.0, 2.0, -1.0, 1.0)),
        ),
        ("glViewport", Box::new(|| glViewport(0, 0, 1, 1))),
        ("glDepthRange", Box::new(|| glDepthRange(0.5, 0.5))),
        (
            "glClearColor",
            Box::new(|| glClearColor(1.0, 1.0, 1.0, 1.0)),
        ),
        ("glClear", Box::new(|| glClear(GL_COLOR_BUFFER_BIT))),
        ("glPointSize", Box::new(|| glPointSize(4.0))),
        (
            "glPolygonMode",
            Box::new(|| glPolygonMode(GL_FRONT_AND_BACK, GL_LINE)),
        ),
        ("glCullFace", Box::new(|| glCullFace(GL_FRONT))),
        ("glDepthFunc", Box::new(|| glDepthFunc(GL_LESS))),
        ("glColorMask", Box::new(|| glColorMask(0, 0, 0, 0))),
        ("glHint", Box::new(|| glHint(GL_FOG_HINT, GL_NICEST))),
        (
            "glPixelStorei",
            Box::new(|| glPixelStorei(GL_PACK_ALIGNMENT, 1)),
        ),
        ("glBegin", Box::new(|| glBegin(GL_POINTS))),
        ("glFlush", Box::new(|| glFlush())),
        ("glFinish", Box::new(|| glFinish())),
        (
            "glGetString",
            Box::new(|| assert!(glGetString(GL_VENDOR).is_null())),
        ),
        (
            "glGetFloatv",
            Box::new(|| {
                let mut f = [7.0f32; 16];
                // SAFETY: 16 floats.
                unsafe { glGetFloatv(GL_CURRENT_COLOR, f.as_mut_ptr()) };
                assert_eq!(f, [7.0; 16], "nothing written");
            }),
        ),
        (
            "glReadPixels",
            Box::new(move || {
                // SAFETY: 16 bytes hold one RGBA pixel.
                unsafe { glReadPixels(0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, pxp as *mut GLvoid) };
            }),
        ),
        (
            "glGetError",
            Box::new(|| assert_eq!(glGetError(), GL_NO_ERROR)),
        ),
    ];
    glClear(GL_COLOR_BUFFER_BIT);
    let reference = t.finish();
    for (name, call) in &calls {
        // A white triangle over the left half, with the forbidden call in the middle of it.
        glColor3f(1.0, 1.0, 1.0);
        glBegin(GL_TRIANGLES);
        glVertex2f(-1.0, -1.0);
        glVertex2f(0.0, -1.0);
        call();
        glVertex2f(-1.0, 1.0);
        glEnd();
        assert_eq!(
            errors(),
            vec![GL_INVALID_OPERATION],
            "{name} between glBegin and glEnd"
        );
        // The state is unchanged and the triangle was drawn as if the call had not been made.
        assert_eq!(get_ints(GL_MATRIX_MODE)[0], GL_MODELVIEW as i32, "{name}");
        assert_eq!(get_ints(GL_MODELVIEW_STACK_DEPTH)[0], 1, "{name}");
        assert_eq!(get_ints(GL_VIEWPORT), [0, 0, 32, 32], "{name}");
        assert_eq!(get_ints(GL_SHADE_MODEL)[0], GL_SMOOTH as i32, "{name}");
        assert_eq!(glIsEnabled(GL_LIGHTING), 0, "{name}");
        assert_eq!(get_light(GL_LIGHT0, GL_DIFFUSE), [1.0; 4], "{name}");
        assert_eq!(
            get_floats(GL_COLOR_CLEAR_VALUE)[..4],
            [0.2, 0.0, 0.3, 1.0],
            "{name}"
        );
        let img = t.finish();
        assert_eq!(img.rgb(4, 16), [255, 255, 255], "{name}: triangle drawn");
        assert!(img.is_bg(28, 16), "{name}: right half untouched");
        glClear(GL_COLOR_BUFFER_BIT);
        assert_eq!(t.finish(), reference);
        assert_eq!(errors(), vec![]);
    }
    assert_eq!(px, [7; 16], "glReadPixels inside glBegin wrote");
}

#[test]
fn attributes_and_material_are_allowed_between_begin_and_end() {
    let _s = serial();
    let _t = Target::new(8, 8);
    glBegin(GL_POINTS);
    glColor3f(1.0, 0.0, 0.0);
    glNormal3f(0.0, 0.0, 1.0);
    glTexCoord2f(0.0, 0.0);
    glEdgeFlag(0);
    glMaterialf(GL_FRONT, GL_SHININESS, 3.0);
    glVertex2f(0.0, 0.0);
    glEnd();
    assert_eq!(errors(), vec![]);
    assert_eq!(get_material(GL_FRONT, GL_SHININESS)[0], 3.0);
}

#[test]
fn end_without_begin_is_invalid_operation() {
    let _s = serial();
    let _t = Target::new(8, 8);
    glEnd();
    assert_eq!(errors(), vec![GL_INVALID_OPERATION]);
    glBegin(GL_TRIANGLES);
    glEnd();
    glEnd();
    assert_eq!(errors(), vec![GL_INVALID_OPERATION]);
}

// ---- no current context ----

#[test]
fn calls_without_a_current_context_do_nothing() {
    let _s = serial();
    let t = Target::new(8, 8);
    glClearColor(0.0, 0.0, 1.0, 1.0);
    glClear(GL_COLOR_BUFFER_BIT);
    let before = t.finish();
    // SAFETY: a null context unbinds.
    unsafe { OSMesaMakeCurrent(null_mut(), null_mut(), 0, 0, 0) };
    assert!(OSMesaGetCurrentContext().is_null());
    let mut f = [7.0f32; 16];
    let mut px = [7u8; 4 * 64];
    glClearColor(1.0, 0.0, 0.0, 1.0);
    glClear(GL_COLOR_BUFFER_BIT);
    glEnable(0x1234);
    glBegin(GL_TRIANGLES);
    glVertex2f(-1.0, -1.0);
    glVertex2f(1.0, -1.0);
    glVertex2f(0.0, 1.0);
    glEnd();
    glPushMatrix();
    glViewport(0, 0, 1, 1);
    lightv(GL_LIGHT0, GL_DIFFUSE, [0.0; 4]);
    // SAFETY: the buffers are large enough for the answers; nothing should be written at all.
    unsafe {
        glGetFloatv(GL_MODELVIEW_MATRIX, f.as_mut_ptr());
        glReadPixels(
            0,
            0,
            8,
            8,
            GL_RGBA,
            GL_UNSIGNED_BYTE,
            px.as_mut_ptr() as *mut GLvoid,
        );
        let mut v = 7;
        OSMesaGetIntegerv(OSMESA_WIDTH, &mut v);
        assert_eq!(v, 7);
    }
    OSMesaPixelStore(OSMESA_Y_UP, 0);
    assert_eq!(glGetError(), GL_NO_ERROR);
    assert!(glGetString(GL_VERSION).is_null());
    assert_eq!(glIsEnabled(GL_DITHER), 0);
    glFinish();
    glFlush();
    assert_eq!(f, [7.0; 16]);
    assert!(px.iter().all(|&b| b == 7));
    assert_eq!(
        t.image(),
        before,
        "the client buffer was written with no context current"
    );
    // Bound again: none of those calls had any effect.
    t.make_current();
    assert_eq!(errors(), vec![]);
    assert_eq!(get_floats(GL_COLOR_CLEAR_VALUE)[..4], [0.0, 0.0, 1.0, 1.0]);
    assert_eq!(get_ints(GL_MODELVIEW_STACK_DEPTH)[0], 1);
    assert_eq!(get_ints(GL_VIEWPORT), [0, 0, 8, 8]);
    assert_eq!(get_light(GL_LIGHT0, GL_DIFFUSE), [1.0; 4]);
    assert_eq!(t.finish(), before);
}

#[test]
fn destroying_the_current_context_leaves_no_context_current() {
    let _s = serial();
    let ctx = OSMesaCreateContextExt(OSMESA_RGBA, 16, 0, 0, null_mut());
    let mut buf = vec![0u8; 4 * 4 * 4];
    // SAFETY: ctx is live; the buffer holds 4 x 4 RGBA pixels and outlives the binding.
    unsafe {
        assert_eq!(
            OSMesaMakeCurrent(ctx, buf.as_mut_ptr() as *mut GLvoid, GL_UNSIGNED_BYTE, 4, 4),
            GL_TRUE
        );
        OSMesaDestroyContext(ctx);
    }
    assert!(OSMesaGetCurrentContext().is_null());
    glClearColor(1.0, 1.0, 1.0, 1.0);
    glClear(GL_COLOR_BUFFER_BIT);
    glFinish();
    assert_eq!(glGetError(), GL_NO_ERROR);
    assert!(buf.iter().all(|&b| b == 0));
}

// ---- OSMesa row length ----

#[test]
fn osmesa_row_length_below_the_width_overlaps_rows_like_mesa() {
    let _s = serial();
    // The row length set before anything is drawn: with the default one the
    // buffer is the colour buffer itself, drawn into at once.
    let t = Target::unbound(8, 4);
    t.make_current();
    OSMesaPixelStore(OSMESA_ROW_LENGTH, 4);
    glViewport(0, 0, 8, 4);
    glClearColor(1.0, 0.0, 0.0, 1.0);
    glClear(GL_COLOR_BUFFER_BIT);
    let ((), panics) = count_panics(|| glFinish());
    assert_eq!(panics, 0, "glFinish panicked inside the library");
    assert_eq!(errors(), vec![]);
    // Mesa writes row y at y * row_length, 8 pixels each: pixels 0..20 red, the rest untouched.
    let img = t.image();
    for (i, p) in img.px.iter().enumerate() {
        let want = if i < 3 * 4 + 8 {
            [255, 0, 0, 255]
        } else {
            [GUARD_FILL; 4]
        };
        assert_eq!(*p, want, "pixel {i}");
    }
}

/// A viewport-wide quad of `rgb` from `y0` to `y1` (normalized device
/// coordinates, identity matrices): triangles that wait in the frame's queue.
fn band(y0: f32, y1: f32, rgb: [f32; 3]) {
    glColor3f(rgb[0], rgb[1], rgb[2]);
    glBegin(GL_QUADS);
    for (x, y) in [(-1.0, y0), (1.0, y0), (1.0, y1), (-1.0, y1)] {
        glVertex2f(x, y);
    }
    glEnd();
}

/// The current framebuffer's pixel at window position (`x`, `y`).
fn read_pixel(x: i32, y: i32) -> [u8; 4] {
    let mut px = [0u8; 4];
    // SAFETY: one RGBA pixel.
    unsafe {
        glReadPixels(
            x,
            y,
            1,
            1,
            GL_RGBA,
            GL_UNSIGNED_BYTE,
            px.as_mut_ptr().cast(),
        )
    };
    px
}

/// `img`'s pixel at column `x` of the `row`th row of memory (bottom first
/// unless the rows were stored top first).
fn stored(img: &Image, x: i32, row: i32) -> [u8; 4] {
    img.px[(row * img.w + x) as usize]
}

#[test]
fn an_rgba_client_buffer_is_the_colour_buffer_and_its_image_moves_with_the_binding() {
    let _s = serial();
    let (blue, bg, mark) = ([0, 0, 255, 255], [BG[0], BG[1], BG[2], 255], [1, 2, 3, 4]);
    let t = Target::new(8, 4);
    // The bottom row blue.
    glEnable(GL_SCISSOR_TEST);
    glScissor(0, 0, 8, 1);
    glClearColor(0.0, 0.0, 1.0, 1.0);
    glClear(GL_COLOR_BUFFER_BIT);
    glDisable(GL_SCISSOR_TEST);
    let img = t.finish();
    assert_eq!((stored(&img, 5, 0), stored(&img, 5, 1)), (blue, bg));
    // A pixel the client writes is in the colour buffer (as in Mesa's OSMesa,
    // whose colour buffer is the client's memory).
    let at = 4 * (2 * 8 + 3);
    // SAFETY: pixel (3, 2) of the 8 x 4 RGBA buffer; nothing draws meanwhile.
    unsafe { std::ptr::copy_nonoverlapping(mark.as_ptr(), t.buffer_ptr().add(at), 4) };
    assert_eq!(read_pixel(3, 2), mark, "the client's pixel read back");
    // Rows stored top first (the image copied out at glFinish, flipped), then
    // bottom first again (the buffer is the colour buffer again, with the image).
    for (y_up, rows) in [(0, [3, 0, 1]), (1, [0, 3, 2])] {
        OSMesaPixelStore(OSMESA_Y_UP, y_up);
        let img = t.finish();
        let got = [
            stored(&img, 5, rows[0]),
            stored(&img, 5, rows[1]),
            stored(&img, 3, rows[2]),
        ];
        assert_eq!(got, [blue, bg, mark], "OSMESA_Y_UP {y_up}");
    }
    // The top row green, not waited for: binding another buffer finishes it
    // into this one first.
    let green = [0, 255, 0, 255];
    band(0.5, 1.0, [0.0, 1.0, 0.0]);
    // Another buffer: its contents are the colour buffer's now, and what is
    // drawn next reaches only it.
    let mut other = vec![0xEEu8; 8 * 4 * 4];
    // SAFETY: `other` holds 8 x 4 RGBA pixels and outlives the binding (it is
    // unbound below before it is freed).
    let ok = unsafe { OSMesaMakeCurrent(t.ctx, other.as_mut_ptr().cast(), GL_UNSIGNED_BYTE, 8, 4) };
    assert_eq!(ok, GL_TRUE);
    let img = t.image();
    assert_eq!(
        (stored(&img, 6, 3), stored(&img, 6, 2)),
        (green, bg),
        "finished before the move"
    );
    assert_eq!(
        read_pixel(3, 2),
        [0xEE; 4],
        "the new buffer's pixel read back"
    );
    band(-1.0, 1.0, [1.0, 0.0, 0.0]);
    // Unbinding waits for the drawing: the buffer may be freed right after,
    // and is never touched again.
    // SAFETY: a null context unbinds.
    unsafe { OSMesaMakeCurrent(null_mut(), null_mut(), 0, 0, 0) };
    assert!(
        other.chunks_exact(4).all(|p| p == [255, 0, 0, 255]),
        "drawn once unbound"
    );
    drop(other);
    let img = t.image();
    assert_eq!(
        (stored(&img, 5, 0), stored(&img, 3, 2)),
        (blue, mark),
        "the old buffer left alone"
    );
    t.make_current();
    let img = t.finish();
    assert_eq!(
        (stored(&img, 5, 0), stored(&img, 3, 2)),
        (blue, mark),
        "bound again"
    );
    glClearColor(1.0, 0.0, 0.0, 1.0);
    glClear(GL_COLOR_BUFFER_BIT);
    assert!(t.finish().px.iter().all(|p| *p == [255, 0, 0, 255]));
    assert_eq!(errors(), vec![]);
}

#[test]
fn a_buffer_of_another_layout_is_filled_at_glfinish_and_rebinding_keeps_the_image() {
    let _s = serial();
    let ctx = OSMesaCreateContextExt(OSMESA_BGRA, 16, 0, 0, null_mut());
    assert!(!ctx.is_null());
    let (mut a, mut b) = (vec![7u8; 4 * 4 * 4], vec![9u8; 4 * 4 * 4]);
    // SAFETY: `a` holds 4 x 4 BGRA pixels and outlives the binding (rebound
    // to `b` below, which outlives the context).
    assert_eq!(
        unsafe { OSMesaMakeCurrent(ctx, a.as_mut_ptr().cast(), GL_UNSIGNED_BYTE, 4, 4) },
        GL_TRUE
    );
    glClearColor(1.0, 0.0, 0.0, 1.0);
    glClear(GL_COLOR_BUFFER_BIT);
    assert!(a.iter().all(|&v| v == 7), "untouched before glFinish");
    glFinish();
    assert!(
        a.chunks_exact(4).all(|p| p == [0, 0, 255, 255]),
        "red as BGRA"
    );
    // SAFETY: as above, for `b`.
    assert_eq!(
        unsafe { OSMesaMakeCurrent(ctx, b.as_mut_ptr().cast(), GL_UNSIGNED_BYTE, 4, 4) },
        GL_TRUE
    );
    glFinish();
    assert!(
        b.chunks_exact(4).all(|p| p == [0, 0, 255, 255]),
        "the image in the new buffer"
    );
    // SAFETY: unbinds, then destroys the context once.
    unsafe {
        OSMesaMakeCurrent(null_mut(), null_mut(), 0, 0, 0);
        OSMesaDestroyContext(ctx);
    }
    assert_eq!(errors(), vec![]);
}

// ---- glReadPixels at the end of the int range ----

#[test]
fn read_pixels_near_the_end_of_the_int_range_reads_nothing_and_does_not_overflow() {
    let _s = serial();
    let _t = Target::new(8, 8);
    let mut px = [7u8; 4 * 16];
    let ((), panics) = count_panics(|| {
        // SAFETY: 16 RGBA pixels fit the 4 x 4 read.
        unsafe {
            glReadPixels(
                i32::MAX - 1,
                0,
                4,
                4,
                GL_RGBA,
                GL_UNSIGNED_BYTE,
                px.as_mut_ptr() as *mut GLvoid,
            );
            glReadPixels(
                0,
                i32::MAX - 2,
                4,
                4,
                GL_RGBA,
                GL_UNSIGNED_BYTE,
                px.as_mut_ptr() as *mut GLvoid,
            );
        }
    });
    assert_eq!(panics, 0, "glReadPixels panicked inside the library");
    assert_eq!(errors(), vec![]);
    assert!(
        px.iter().all(|&b| b == 7),
        "pixels outside the window were written"
    );
}

#[test]
fn read_pixels_at_extreme_positions_reads_exactly_the_window_part() {
    let _s = serial();
    let t = Target::new(8, 8);
    glClearColor(1.0, 0.0, 0.0, 1.0);
    glClear(GL_COLOR_BUFFER_BIT);
    for (x, y) in [
        (i32::MIN, i32::MIN),
        (i32::MIN, 0),
        (0, i32::MIN),
        (i32::MAX, i32::MAX),
        (i32::MIN + 1, i32::MAX - 3),
    ] {
        let mut px = [7u8; 4 * 16];
        let ((), panics) = count_panics(|| {
            // SAFETY: 16 RGBA pixels fit the 4 x 4 read.
            unsafe {
                glReadPixels(
                    x,
                    y,
                    4,
                    4,
                    GL_RGBA,
                    GL_UNSIGNED_BYTE,
                    px.as_mut_ptr() as *mut GLvoid,
                )
            };
        });
        assert_eq!(panics, 0, "glReadPixels at ({x}, {y}) panicked");
        assert_eq!(errors(), vec![]);
        assert!(
            px.iter().all(|&b| b == 7),
            "({x}, {y}): pixels outside the window were written"
        );
    }
    // Partly inside: (-2, 6) to (2, 10) covers window pixels x 0..2, y 6..8.
    let mut px = [7u8; 4 * 16];
    // SAFETY: 16 RGBA pixels fit the 4 x 4 read.
    unsafe {
        glReadPixels(
            -2,
            6,
            4,
            4,
            GL_RGBA,
            GL_UNSIGNED_BYTE,
            px.as_mut_ptr() as *mut GLvoid,
        )
    };
    for j in 0..4 {
        for i in 0..4 {
            let inside = i >= 2 && j < 2;
            let got = &px[(j * 4 + i) * 4..][..4];
            let want: &[u8] = if inside { &[255, 0, 0, 255] } else { &[7; 4] };
            assert_eq!(got, want, "pixel ({i}, {j}) of the read");
        }
    }
    drop(t);
}

#[test]
fn read_pixels_whose_image_exceeds_the_address_space_raises_invalid_value() {
    let _s = serial();
    let _t = Target::new(8, 8);
    // GL_PACK_ROW_LENGTH and GL_PACK_SKIP_ROWS near i32::MAX put the first pixel
    // about 2^64 bytes into the client buffer: no buffer can be that large, and
    // computing the offset overflows. Nothing is written.
    let mut px = [7u8; 64];
    for (pname, value) in [
        (GL_PACK_ROW_LENGTH, i32::MAX),
        (GL_PACK_SKIP_ROWS, i32::MAX),
    ] {
        glPixelStorei(pname, value);
    }
    let ((), panics) = count_panics(|| {
        // SAFETY: the call is refused before anything is written.
        unsafe {
            glReadPixels(
                0,
                0,
                2,
                2,
                GL_RGBA,
                GL_FLOAT,
                px.as_mut_ptr() as *mut GLvoid,
            )
        };
    });
    assert_eq!(panics, 0);
    assert_eq!(errors(), vec![GL_INVALID_VALUE]);
    assert!(px.iter().all(|&b| b == 7), "nothing written");
    glPixelStorei(GL_PACK_ROW_LENGTH, 0);
    glPixelStorei(GL_PACK_SKIP_ROWS, 0);
    // Width and height at i32::MAX with GL_FLOAT RGBA: 2^66 bytes.
    let ((), panics) = count_panics(|| {
        // SAFETY: the call is refused before anything is written.
        unsafe {
            glReadPixels(
                0,
                0,
                i32::MAX,
                i32::MAX,
                GL_RGBA,
                GL_FLOAT,
                px.as_mut_ptr() as *mut GLvoid,
            )
        };
    });
    assert_eq!(panics, 0);
    assert_eq!(errors(), vec![GL_INVALID_VALUE]);
    assert!(px.iter().all(|&b| b == 7), "nothing written");
}

// ---- texture images the client memory cannot hold (section 3.8.1) ----

#[test]
fn texture_uploads_never_read_past_what_the_arguments_describe() {
    let _s = serial();
    let t = Target::new(8, 8);
    let px = [255u8; 4 * 4 * 4];
    // SAFETY (all calls below): `px` holds a 4x4 RGBA8 image; the other pointers are
    // never dereferenced when the errors are raised first, which is what is tested.
    unsafe {
        glTexImage2D(
            GL_TEXTURE_2D,
            0,
            GL_RGBA as i32,
            4,
            4,
            0,
            GL_RGBA,
            GL_UNSIGNED_BYTE,
            px.as_ptr().cast(),
        );
    }
    assert_eq!(errors(), vec![]);
    // A region outside the texture is an error before the client memory is read:
    // the pointer is near the end of the address space, so a read would crash.
    let far = (usize::MAX - 16) as *const std::ffi::c_void;
    unsafe {
        glTexSubImage2D(
            GL_TEXTURE_2D,
            0,
            0,
            0,
            1 << 20,
            1,
            GL_RGBA,
            GL_UNSIGNED_BYTE,
            far,
        )
    };
    assert_eq!(
        errors(),
        vec![GL_INVALID_VALUE],
        "region outside the texture"
    );
    unsafe { glTexSubImage2D(GL_TEXTURE_2D, 0, 3, 3, 2, 2, GL_RGBA, GL_UNSIGNED_BYTE, far) };
    assert_eq!(errors(), vec![GL_INVALID_VALUE], "region past the corner");
    unsafe {
        glTexSubImage2D(
            GL_TEXTURE_2D,
            0,
            -1,
            0,
            1,
            1,
            GL_RGBA,
            GL_UNSIGNED_BYTE,
            far,
        )
    };
    assert_eq!(errors(), vec![GL_INVALID_VALUE], "negative offset");
    // An image whose layout runs past the end of the address space.
    unsafe { glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, 4, 4, GL_RGBA, GL_UNSIGNED_BYTE, far) };
    assert_eq!(
        errors(),
        vec![GL_INVALID_VALUE],
        "image past the end of memory"
    );
    // Unpack state whose layout overflows: 2^31 rows of 2^31 pixels are skipped.
    glPixelStorei(GL_UNPACK_ROW_LENGTH, i32::MAX);
    glPixelStorei(GL_UNPACK_SKIP_ROWS, i32::MAX);
    unsafe {
        glTexImage2D(
            GL_TEXTURE_2D,
            0,
            GL_RGBA as i32,
            1,
            1,
            0,
            GL_RGBA,
            GL_UNSIGNED_BYTE,
            px.as_ptr().cast(),
        );
    }
    assert_eq!(
        errors(),
        vec![GL_INVALID_VALUE],
        "overflowing unpack layout"
    );
    unsafe {
        glTexSubImage2D(
            GL_TEXTURE_2D,
            0,
            0,
            0,
            1,
            1,
            GL_RGBA,
            GL_UNSIGNED_BYTE,
            px.as_ptr().cast(),
        )
    };
    assert_eq!(
        errors(),
        vec![GL_INVALID_VALUE],
        "overflowing unpack layout, sub-image"
    );
    glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
    glPixelStorei(GL_UNPACK_SKIP_ROWS, 0);
    // The 4x4 texture is still intact and usable.
    unsafe {
        glTexSubImage2D(
            GL_TEXTURE_2D,
            0,
            1,
            1,
            2,
            2,
            GL_RGBA,
            GL_UNSIGNED_BYTE,
            px.as_ptr().cast(),
        )
    };
    assert_eq!(errors(), vec![]);
    t.check_guards();
}
