//! Determinism: the same scene gives the same bytes every time, in the same
//! context, in a fresh one, and while another thread renders something else in
//! its own context at the same time (a context is current on one thread only and
//! shares no state with another).

use super::scene::*;
use super::target::*;
use gl_lite::ffi::enums::*;
use gl_lite::ffi::gl::*;
use std::sync::{Arc, Barrier};

/// Scene A: a lit, depth-tested sphere and floor under perspective, two lights.
fn scene_a() {
    perspective(50.0, 1.0, 20.0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    standard_lighting();
    glEnable(GL_LIGHT0 + 1);
    lightv(GL_LIGHT0, GL_POSITION, [-2.0, 2.0, 1.0, 1.0]);
    lightv(GL_LIGHT0 + 1, GL_POSITION, [1.0, 0.5, 1.0, 0.0]);
    lightv(GL_LIGHT0 + 1, GL_DIFFUSE, [0.2, 0.3, 0.9, 1.0]);
    glMaterialf(GL_FRONT, GL_SHININESS, 30.0);
    glTranslatef(0.0, 0.0, -4.0);
    sphere(1.0, 48, 24);
    glTranslatef(0.0, -1.0, 0.0);
    glRotatef(-80.0, 1.0, 0.0, 0.0);
    glScalef(3.0, 3.0, 3.0);
    grid(20, 0.0);
}

/// Scene B: unlit, flat-shaded coloured fan and wide lines, two-sided, culled.
fn scene_b() {
    ortho2d();
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glShadeModel(GL_FLAT);
    glBegin(GL_TRIANGLE_FAN);
    glVertex2f(0.0, 0.0);
    for i in 0..=64 {
        let a = std::f32::consts::TAU * i as f32 / 64.0;
        glColor3f(
            0.5 + 0.5 * a.cos(),
            0.5 + 0.5 * a.sin(),
            (i % 3) as f32 / 2.0,
        );
        glVertex2f(0.9 * a.cos(), 0.9 * (2.0 * a).sin());
    }
    glEnd();
    glLineWidth(3.0);
    glBegin(GL_LINE_LOOP);
    for i in 0..7 {
        let a = std::f32::consts::TAU * i as f32 / 7.0;
        glColor3f(1.0, 1.0, (i % 2) as f32);
        glVertex2f(0.7 * a.sin(), 0.7 * a.cos());
    }
    glEnd();
}

fn render(scene: fn()) -> Image {
    let t = Target::new(96, 96);
    scene();
    assert_eq!(errors(), vec![]);
    t.finish()
}

#[test]
fn the_same_scene_rendered_twice_gives_identical_bytes() {
    let _s = serial();
    for scene in [scene_a as fn(), scene_b] {
        let t = Target::new(96, 96);
        scene();
        let first = t.finish();
        glLoadIdentity();
        scene();
        assert_eq!(t.finish(), first, "again in the same context");
        assert_eq!(render(scene), first, "in a fresh context");
        assert!(first.count_non_bg() > 1000);
    }
}

#[test]
fn two_contexts_in_two_threads_render_as_they_do_alone() {
    let _s = serial();
    let alone = [render(scene_a), render(scene_b)];
    assert_ne!(alone[0], alone[1]);
    let barrier = Arc::new(Barrier::new(2));
    let handles: Vec<_> = [scene_a as fn(), scene_b]
        .into_iter()
        .map(|scene| {
            let barrier = Arc::clone(&barrier);
            std::thread::spawn(move || {
                let t = Target::new(96, 96);
                let mut images = Vec::new();
                for _ in 0..6 {
                    barrier.wait();
                    glLoadIdentity();
                    scene();
                    images.push(t.finish());
                }
                assert_eq!(errors(), vec![]);
                images
            })
        })
        .collect();
    for (k, h) in handles.into_iter().enumerate() {
        for (i, img) in h.join().expect("render thread panicked").iter().enumerate() {
            assert_eq!(
                img, &alone[k],
                "scene {k}, frame {i} rendered beside the other thread"
            );
        }
    }
}
