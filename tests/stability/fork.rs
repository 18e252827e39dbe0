//! `fork` while the queue thread draws a bin of the parent's triangles
//! (`src/ffi/fork.rs`, `src/raster/pool.rs`): a child that goes on rendering in
//! the same context finishes, and gets the image the parent gets.

use super::scene::*;
use super::target::*;
use gl_lite::ffi::enums::*;
use gl_lite::ffi::gl::*;
use gl_lite::raster::pool::set_thread_count;

const W: i32 = 256;

/// `n` large, overlapping, depth-tested smooth triangles: slow enough to draw
/// that the first bin handed to the queue thread is still being drawn when
/// the caller moves on.
fn large_triangles(n: usize, seed: u32) {
    glBegin(GL_TRIANGLES);
    for i in 0..n {
        let k = (i as u32).wrapping_mul(2_654_435_761).wrapping_add(seed);
        let f = |s: u32| ((k >> s) & 0xff) as f32 / 255.0;
        glColor3f(f(0), f(8), f(16));
        glVertex3f(-1.0, -1.0 + f(3), f(5) - 0.5);
        glColor3f(f(16), f(0), f(8));
        glVertex3f(1.0, -1.0 + f(11), 0.5 - f(7));
        glColor3f(f(8), f(16), f(0));
        glVertex3f(f(19) * 2.0 - 1.0, 1.0, f(13) - 0.5);
    }
    glEnd();
}

/// FNV-1a over the image's bytes.
fn hash(img: &Image) -> u64 {
    img.pixels().fold(0xcbf2_9ce4_8422_2325, |h, (_, _, p)| {
        p.iter()
            .fold(h, |h, &b| (h ^ b as u64).wrapping_mul(0x0100_0000_01b3))
    })
}

/// What both processes draw after the fork; the image.
fn go_on(t: &Target) -> Image {
    large_triangles(300, 7);
    glDisable(GL_DEPTH_TEST);
    large_triangles(20, 11);
    t.finish()
}

#[test]
fn a_child_forked_while_a_bin_is_drawn_goes_on_rendering_in_the_context() {
    let _s = serial();
    set_thread_count(Some(2));
    let t = Target::new(W, W);
    warm_up();
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    // Past the 4096 at which a bin goes to the idle queue thread: at the fork
    // that bin (some 130 million fragments) is being drawn.
    large_triangles(6000, 1);
    let mut fds = [0; 2];
    // SAFETY: a valid array of two descriptors for pipe(2) to fill.
    assert_eq!(unsafe { libc::pipe(fds.as_mut_ptr()) }, 0);
    // SAFETY: the child runs only this test's code (GL calls on this thread)
    // and leaves with _exit, never returning into the test harness.
    let pid = unsafe { libc::fork() };
    assert!(pid >= 0, "fork failed");
    if pid == 0 {
        // SAFETY: alarm(2) and _exit(2) have no preconditions; the alarm kills
        // a child that hangs, which the parent sees as a signal.
        unsafe { libc::alarm(20) };
        let sum = std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| {
            let img = go_on(&t);
            (errors().is_empty() && img.count_non_bg() > 10_000).then(|| hash(&img))
        }));
        let bytes = match sum {
            Ok(Some(h)) => h.to_le_bytes(),
            _ => [0; 8],
        };
        // SAFETY: writes 8 bytes from a live array to the pipe, then exits the
        // child without running the parent's destructors or test harness.
        unsafe {
            libc::write(fds[1], bytes.as_ptr().cast(), 8);
            libc::_exit(0)
        }
    }
    // SAFETY: the write end belongs to the child now.
    unsafe { libc::close(fds[1]) };
    let img = go_on(&t);
    set_thread_count(None);
    let mut got = [0u8; 8];
    // SAFETY: reads at most 8 bytes into a live array; waits for our own child.
    let (n, status) = unsafe {
        let n = libc::read(fds[0], got.as_mut_ptr().cast(), 8);
        libc::close(fds[0]);
        let mut status = 0;
        libc::waitpid(pid, &mut status, 0);
        (n, status)
    };
    assert!(
        libc::WIFEXITED(status) && libc::WEXITSTATUS(status) == 0,
        "the child did not finish (status {status:#x}: killed by the alarm if it hung)"
    );
    assert_eq!(n, 8, "the child sent no image");
    assert_eq!(errors(), vec![]);
    assert!(img.count_non_bg() > 10_000);
    assert_eq!(
        u64::from_le_bytes(got),
        hash(&img),
        "the child's image differs"
    );
}
