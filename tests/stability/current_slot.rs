//! The current context while one thread has one (`src/ffi/current.rs` answers
//! from a process-wide slot tagged with that thread, sparing the thread-local
//! lookup): another thread, with no context or with its own, must never reach
//! it, not even after the thread that held it exits without releasing it.

use super::scene::*;
use super::target::*;
use gl_lite::ffi::enums::*;
use gl_lite::ffi::gl::*;
use gl_lite::ffi::osmesa::*;
use std::ptr::null_mut;

fn clear_color() -> [f32; 4] {
    let mut v = [0.0f32; 4];
    // SAFETY: GL_COLOR_CLEAR_VALUE writes four floats.
    unsafe { glGetFloatv(GL_COLOR_CLEAR_VALUE, v.as_mut_ptr()) };
    v
}

/// Calls from a thread without a current context: all must do nothing.
fn calls_without_a_context() {
    assert!(OSMesaGetCurrentContext().is_null());
    glClearColor(1.0, 0.0, 0.0, 1.0);
    glClear(GL_COLOR_BUFFER_BIT);
    glBegin(GL_TRIANGLES);
    glVertex2f(-1.0, -1.0);
    glVertex2f(1.0, -1.0);
    glVertex2f(0.0, 1.0);
    glEnd();
    assert_eq!(glGetError(), GL_NO_ERROR);
}

#[test]
fn a_thread_without_a_context_does_not_reach_the_only_current_one() {
    let _s = serial();
    let t = Target::new(8, 8);
    let before = t.finish();
    std::thread::spawn(calls_without_a_context)
        .join()
        .expect("thread");
    assert_eq!(t.finish(), before);
    assert_eq!(clear_color(), [0.2, 0.0, 0.3, 1.0]);
    assert_eq!(OSMesaGetCurrentContext(), t.ctx);
}

#[test]
fn a_context_left_current_by_an_exited_thread_is_reached_by_no_later_thread() {
    let _s = serial();
    let mut buf = vec![0u8; 4 * 4 * 4];
    let addr = buf.as_mut_ptr() as usize;
    let ctx = std::thread::spawn(move || {
        let ctx = OSMesaCreateContextExt(OSMESA_RGBA, 16, 0, 0, null_mut());
        // SAFETY: ctx is live; the buffer holds 4 x 4 RGBA pixels and outlives the binding.
        let ok = unsafe { OSMesaMakeCurrent(ctx, addr as *mut GLvoid, GL_UNSIGNED_BYTE, 4, 4) };
        assert_eq!(ok, GL_TRUE);
        glClearColor(0.0, 0.0, 1.0, 1.0);
        // Exits with ctx still current.
        ctx as usize
    })
    .join()
    .expect("thread");
    // Later threads (which may reuse the exited thread's thread pointer) have no context.
    for _ in 0..4 {
        std::thread::spawn(calls_without_a_context)
            .join()
            .expect("thread");
    }
    let ctx = ctx as OSMesaContext;
    // SAFETY: as above; the context is bound here for the check, then destroyed.
    unsafe {
        assert_eq!(
            OSMesaMakeCurrent(ctx, buf.as_mut_ptr() as *mut GLvoid, GL_UNSIGNED_BYTE, 4, 4),
            GL_TRUE
        );
        assert_eq!(
            clear_color(),
            [0.0, 0.0, 1.0, 1.0],
            "no later thread reached it"
        );
        OSMesaMakeCurrent(null_mut(), null_mut(), 0, 0, 0);
        OSMesaDestroyContext(ctx);
    }
}

#[test]
fn the_only_current_context_survives_another_thread_binding_and_releasing_its_own() {
    let _s = serial();
    let t = Target::new(8, 8);
    glClearColor(0.0, 1.0, 0.0, 1.0);
    for _ in 0..3 {
        std::thread::spawn(|| {
            let other = Target::new(8, 8);
            glClearColor(1.0, 1.0, 0.0, 1.0);
            glClear(GL_COLOR_BUFFER_BIT);
            assert_eq!(other.finish().rgb(0, 0), [255, 255, 0]);
        })
        .join()
        .expect("thread");
        assert_eq!(clear_color(), [0.0, 1.0, 0.0, 1.0]);
        assert_eq!(OSMesaGetCurrentContext(), t.ctx);
    }
    glClear(GL_COLOR_BUFFER_BIT);
    assert_eq!(t.finish().rgb(0, 0), [0, 255, 0]);
}
