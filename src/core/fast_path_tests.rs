//! The immediate-mode fast paths (`Context::*_fast`) take a call only where it
//! cannot fail and does the same as the full command; everywhere else they
//! decline (return false) and change nothing, so the full command runs.

use super::Context;
use crate::core::dlist::ListMode;
use crate::core::types::Primitive;
use glam::{Vec3, Vec4};

#[test]
fn vertex_fast_appends_with_the_current_attributes_inside_begin_end() {
    let mut c = Context::new(8, 8, 16);
    assert!(!c.vertex_fast(Vec4::ONE), "outside glBegin/glEnd");
    assert_eq!(c.batch.len(), 0);
    c.begin(Primitive::Triangles).unwrap();
    assert!(c.normal_fast(Vec3::new(0.0, 1.0, 0.0)));
    assert!(c.color_fast(Vec4::new(0.25, 0.5, 0.75, 1.0)));
    assert!(c.texcoord_fast(Vec4::new(1.0, 2.0, 3.0, 4.0)));
    assert!(c.vertex_fast(Vec4::new(1.0, 2.0, 3.0, 1.0)));
    assert_eq!(
        c.batch.vertex(0),
        (
            Vec4::new(1.0, 2.0, 3.0, 1.0),
            Vec3::new(0.0, 1.0, 0.0),
            Vec4::new(0.25, 0.5, 0.75, 1.0),
            Vec4::new(1.0, 2.0, 3.0, 4.0),
            true
        )
    );
}

#[test]
fn vertex_fast_declines_a_full_chunk() {
    let mut c = Context::new(8, 8, 16);
    c.batch_chunk = 9;
    c.begin(Primitive::Triangles).unwrap();
    for _ in 0..9 {
        assert!(c.vertex_fast(Vec4::ONE));
    }
    assert!(
        !c.vertex_fast(Vec4::ONE),
        "the chunk must be flushed by Context::vertex"
    );
    assert_eq!(c.batch.len(), 9);
}

#[test]
fn fast_paths_decline_while_a_list_is_compiled() {
    let mut c = Context::new(8, 8, 16);
    c.new_list(1, ListMode::Compile).unwrap();
    c.begin(Primitive::Triangles).unwrap();
    let before = c.current;
    assert!(!c.normal_fast(Vec3::X));
    assert!(!c.color_fast(Vec4::ZERO));
    assert!(!c.texcoord_fast(Vec4::ZERO));
    assert!(!c.vertex_fast(Vec4::ONE));
    assert_eq!(c.current, before);
    assert_eq!(c.batch.len(), 0);
}

#[test]
fn color_fast_declines_outside_begin_end() {
    // There glColor also updates the colour-material state (section 2.14.3).
    let mut c = Context::new(8, 8, 16);
    assert!(!c.color_fast(Vec4::ZERO));
    assert_eq!(c.current.color, Vec4::ONE);
}
