//! Display lists and vertex arrays called with bad pointers, counts and types
//! (issue 7): each raises the error the spec names (NULL pointers: the project's
//! rule, GL_INVALID_VALUE for an argument, GL_INVALID_OPERATION for an enabled
//! array without one), changes nothing, and the valid calls around them still
//! render what immediate mode renders.

use super::scene::*;
use super::target::*;
use gl_lite::ffi::enums::*;
use gl_lite::ffi::gl::*;
use std::ptr::{null, null_mut};
use std::time::{Duration, Instant};

const GL_COMPILE: GLenum = 0x1300;
const GL_LIST_INDEX: GLenum = 0x0B33;
const GL_VERTEX_ARRAY: GLenum = 0x8074;
const GL_COLOR_ARRAY: GLenum = 0x8076;
const GL_VERTEX_ARRAY_SIZE: GLenum = 0x807A;
const GL_VERTEX_ARRAY_STRIDE: GLenum = 0x807C;
const GL_CLIENT_ATTRIB_STACK_DEPTH: GLenum = 0x0BB1;
const GL_C3F_V3F: GLenum = 0x2A24;

/// The reference picture: two coloured triangles in immediate mode.
fn immediate() {
    glBegin(GL_TRIANGLES);
    glColor3f(1.0, 0.0, 0.0);
    glVertex2f(-0.9, -0.9);
    glVertex2f(0.9, -0.9);
    glColor3f(0.0, 0.0, 1.0);
    glVertex2f(0.0, 0.9);
    glColor3f(0.0, 1.0, 0.0);
    glVertex2f(-0.9, 0.9);
    glVertex2f(-0.5, 0.9);
    glVertex2f(-0.9, 0.5);
    glEnd();
}

/// The same triangles as interleaved C3F_V3F data.
const INTERLEAVED: [f32; 36] = [
    1.0, 0.0, 0.0, -0.9, -0.9, 0.0, //
    1.0, 0.0, 0.0, 0.9, -0.9, 0.0, //
    0.0, 0.0, 1.0, 0.0, 0.9, 0.0, //
    0.0, 1.0, 0.0, -0.9, 0.9, 0.0, //
    0.0, 1.0, 0.0, -0.5, 0.9, 0.0, //
    0.0, 1.0, 0.0, -0.9, 0.5, 0.0,
];

fn render(draw: impl FnOnce()) -> Image {
    let t = Target::new(48, 48);
    ortho2d();
    draw();
    let img = t.finish();
    assert_eq!(errors(), vec![], "GL errors while drawing");
    img
}

// ---- display lists ----

#[test]
fn display_list_errors_are_raised_and_change_nothing() {
    let _s = serial();
    let _t = Target::new(8, 8);
    glNewList(0, GL_COMPILE);
    assert_eq!(errors(), vec![GL_INVALID_VALUE], "glNewList(0)");
    glNewList(1, 0x1234);
    assert_eq!(errors(), vec![GL_INVALID_ENUM], "glNewList(bad mode)");
    glEndList();
    assert_eq!(
        errors(),
        vec![GL_INVALID_OPERATION],
        "glEndList without glNewList"
    );
    glNewList(1, GL_COMPILE);
    glNewList(2, GL_COMPILE);
    assert_eq!(errors(), vec![GL_INVALID_OPERATION], "nested glNewList");
    assert_eq!(get_ints(GL_LIST_INDEX)[0], 1);
    glEndList();
    glBegin(GL_TRIANGLES);
    glNewList(3, GL_COMPILE);
    glEnd();
    assert_eq!(
        errors(),
        vec![GL_INVALID_OPERATION],
        "glNewList between glBegin and glEnd"
    );
    assert_eq!(get_ints(GL_LIST_INDEX)[0], 0);
    assert_eq!(glGenLists(-1), 0);
    assert_eq!(errors(), vec![GL_INVALID_VALUE], "glGenLists(-1)");
    assert_eq!(glGenLists(0), 0);
    assert_eq!(errors(), vec![]);
    glDeleteLists(1, -1);
    assert_eq!(errors(), vec![GL_INVALID_VALUE], "glDeleteLists(range -1)");
    assert_eq!(glIsList(1), GL_TRUE, "the list survived");
    let names = [1u32];
    // SAFETY (all three): the name array holds one GLuint; NULL is the case tested.
    unsafe {
        glCallLists(-1, GL_UNSIGNED_INT, names.as_ptr() as *const GLvoid);
        assert_eq!(errors(), vec![GL_INVALID_VALUE], "glCallLists(n = -1)");
        glCallLists(1, 0x1234, names.as_ptr() as *const GLvoid);
        assert_eq!(errors(), vec![GL_INVALID_ENUM], "glCallLists(bad type)");
        glCallLists(1, GL_UNSIGNED_INT, null());
        assert_eq!(errors(), vec![GL_INVALID_VALUE], "glCallLists(NULL)");
    }
    // Calling a name that is no list does nothing.
    glCallList(12345);
    glCallList(0);
    assert_eq!(errors(), vec![]);
}

#[test]
fn display_list_replays_like_immediate_mode_and_recursion_terminates() {
    let _s = serial();
    let reference = render(immediate);
    let listed = render(|| {
        let base = glGenLists(3);
        assert_ne!(base, 0);
        glNewList(base, GL_COMPILE);
        immediate();
        glEndList();
        // A list that calls itself (nesting is capped at GL_MAX_LIST_NESTING, 64) and
        // one that calls the drawing list 64 times through the cap.
        glNewList(base + 1, GL_COMPILE);
        glCallList(base + 1);
        glEndList();
        glNewList(base + 2, GL_COMPILE);
        glCallList(base + 2);
        glCallList(base + 1);
        glEndList();
        glCallList(base + 2);
        glClear(GL_COLOR_BUFFER_BIT);
        glCallList(base);
    });
    assert_eq!(listed, reference);
}

#[test]
fn gen_lists_with_a_huge_range_is_fast_and_bounded() {
    let _s = serial();
    let _t = Target::new(8, 8);
    let start = Instant::now();
    let first = glGenLists(1 << 20);
    let e = errors();
    assert!(
        first != 0 || e == vec![0x0505],
        "glGenLists(2^20): {first}, {e:?}"
    );
    glDeleteLists(first, 1 << 20);
    assert!(
        start.elapsed() < Duration::from_secs(5),
        "a million list names took {:?}",
        start.elapsed()
    );
}

#[test]
fn gen_and_delete_lists_over_the_whole_name_space_take_constant_time() {
    let _s = serial();
    let _t = Target::new(8, 8);
    let start = Instant::now();
    glDeleteLists(1, i32::MAX);
    assert!(
        start.elapsed() < Duration::from_secs(1),
        "glDeleteLists(1, 2^31 - 1) took {:?}",
        start.elapsed()
    );
    let first = glGenLists(i32::MAX);
    let e = errors();
    assert!(
        first != 0 || e == vec![0x0505],
        "glGenLists(2^31 - 1): {first}, {e:?}"
    );
    assert!(
        start.elapsed() < Duration::from_secs(1),
        "glGenLists(2^31 - 1) took {:?}",
        start.elapsed()
    );
}

// ---- vertex arrays ----

#[test]
fn vertex_arrays_draw_like_immediate_mode() {
    let _s = serial();
    let reference = render(immediate);
    let arrays = render(|| {
        // SAFETY: INTERLEAVED holds the 6 elements drawn; it outlives the draws.
        unsafe {
            glInterleavedArrays(GL_C3F_V3F, 0, INTERLEAVED.as_ptr() as *const GLvoid);
            glDrawArrays(GL_TRIANGLES, 0, 6);
            let idx: [u16; 6] = [0, 1, 2, 3, 4, 5];
            glClear(GL_COLOR_BUFFER_BIT);
            glDrawElements(
                GL_TRIANGLES,
                6,
                GL_UNSIGNED_SHORT,
                idx.as_ptr() as *const GLvoid,
            );
        }
        glDisableClientState(GL_COLOR_ARRAY);
        glDisableClientState(GL_VERTEX_ARRAY);
    });
    assert_eq!(arrays, reference);
}

#[test]
fn vertex_array_errors_are_raised_and_change_nothing() {
    let _s = serial();
    let t = Target::new(16, 16);
    ortho2d();
    let data = INTERLEAVED;
    let p = data.as_ptr() as *const GLvoid;
    glVertexPointer(3, GL_FLOAT, 24, p);
    assert_eq!(errors(), vec![]);
    for (what, call) in [
        (
            "size 1",
            Box::new(|| glVertexPointer(1, GL_FLOAT, 0, p)) as Box<dyn Fn()>,
        ),
        ("size 5", Box::new(|| glVertexPointer(5, GL_FLOAT, 0, p))),
        (
            "stride -4",
            Box::new(|| glVertexPointer(3, GL_FLOAT, -4, p)),
        ),
    ] {
        call();
        assert_eq!(errors(), vec![GL_INVALID_VALUE], "glVertexPointer {what}");
    }
    glVertexPointer(3, GL_UNSIGNED_BYTE, 0, p);
    assert_eq!(
        errors(),
        vec![GL_INVALID_ENUM],
        "glVertexPointer(GL_UNSIGNED_BYTE)"
    );
    glColorPointer(3, 0x1234, 0, p);
    assert_eq!(errors(), vec![GL_INVALID_ENUM], "glColorPointer(bad type)");
    assert_eq!(get_ints(GL_VERTEX_ARRAY_SIZE)[0], 3);
    assert_eq!(get_ints(GL_VERTEX_ARRAY_STRIDE)[0], 24);
    glEnableClientState(0x1234);
    assert_eq!(errors(), vec![GL_INVALID_ENUM], "glEnableClientState(bad)");
    glEnableClientState(GL_VERTEX_ARRAY);
    // SAFETY (all draws): the arrays hold 6 elements; every call below must fail before reading.
    unsafe {
        glDrawArrays(GL_TRIANGLES, -1, 3);
        assert_eq!(errors(), vec![GL_INVALID_VALUE], "glDrawArrays(first -1)");
        glDrawArrays(GL_TRIANGLES, 0, -3);
        assert_eq!(errors(), vec![GL_INVALID_VALUE], "glDrawArrays(count -3)");
        glDrawArrays(0x1234, 0, 3);
        assert_eq!(errors(), vec![GL_INVALID_ENUM], "glDrawArrays(bad mode)");
        glDrawElements(GL_TRIANGLES, 3, GL_FLOAT, p);
        assert_eq!(
            errors(),
            vec![GL_INVALID_ENUM],
            "glDrawElements(GL_FLOAT indices)"
        );
        glDrawElements(GL_TRIANGLES, 3, GL_UNSIGNED_INT, null());
        assert_eq!(
            errors(),
            vec![GL_INVALID_VALUE],
            "glDrawElements(NULL indices)"
        );
        glDrawElements(GL_TRIANGLES, -1, GL_UNSIGNED_INT, p);
        assert_eq!(errors(), vec![GL_INVALID_VALUE], "glDrawElements(count -1)");
        glDrawRangeElements(GL_TRIANGLES, 5, 2, 3, GL_UNSIGNED_INT, p);
        assert_eq!(
            errors(),
            vec![GL_INVALID_VALUE],
            "glDrawRangeElements(end < start)"
        );
        glMultiDrawArrays(GL_TRIANGLES, null(), null(), 2);
        assert_eq!(errors(), vec![GL_INVALID_VALUE], "glMultiDrawArrays(NULL)");
        glArrayElement(-1);
        assert_eq!(errors(), vec![GL_INVALID_VALUE], "glArrayElement(-1)");
        glInterleavedArrays(0x1234, 0, p);
        assert_eq!(
            errors(),
            vec![GL_INVALID_ENUM],
            "glInterleavedArrays(bad format)"
        );
        glInterleavedArrays(GL_C3F_V3F, -1, p);
        assert_eq!(
            errors(),
            vec![GL_INVALID_VALUE],
            "glInterleavedArrays(stride -1)"
        );
        // An enabled array without a pointer: refused instead of reading address 0.
        glEnableClientState(GL_COLOR_ARRAY);
        glColorPointer(3, GL_FLOAT, 0, null());
        glDrawArrays(GL_TRIANGLES, 0, 3);
        assert_eq!(
            errors(),
            vec![GL_INVALID_OPERATION],
            "glDrawArrays with a NULL colour array"
        );
        glDisableClientState(GL_COLOR_ARRAY);
        // Between glBegin and glEnd.
        glBegin(GL_TRIANGLES);
        glDrawArrays(GL_TRIANGLES, 0, 3);
        glEnd();
        assert_eq!(
            errors(),
            vec![GL_INVALID_OPERATION],
            "glDrawArrays between glBegin and glEnd"
        );
    }
    assert_eq!(get_ints(GL_VERTEX_ARRAY_SIZE)[0], 3);
    assert_eq!(
        t.finish().count_non_bg(),
        0,
        "nothing was drawn by the failed calls"
    );
}

#[test]
fn client_attrib_stack_overflow_and_underflow() {
    let _s = serial();
    let _t = Target::new(8, 8);
    let max = get_ints(0x0D3B)[0];
    assert_eq!(max, 16);
    for _ in 0..max {
        glPushClientAttrib(0xFFFF_FFFF);
    }
    assert_eq!(errors(), vec![]);
    glPushClientAttrib(0xFFFF_FFFF);
    assert_eq!(errors(), vec![GL_STACK_OVERFLOW]);
    assert_eq!(get_ints(GL_CLIENT_ATTRIB_STACK_DEPTH)[0], max);
    for _ in 0..max {
        glPopClientAttrib();
    }
    glPopClientAttrib();
    assert_eq!(errors(), vec![GL_STACK_UNDERFLOW]);
    assert_eq!(get_ints(GL_CLIENT_ATTRIB_STACK_DEPTH)[0], 0);
    let _ = null_mut::<u8>();
}
