//! The exported `glutSolid*` / `glutWire*` shape functions (GLUT 3 specification chapter
//! 11, plus freeglut's cylinder, rhombic dodecahedron and Sierpinski sponge). freeglut draws
//! them from vertex arrays, which leaves GL's current normal unchanged; the immediate-mode
//! replay here restores it afterwards so that later drawing sees the same state.

use super::{platonic, shapes, teapot};
use crate::glu::exports::guard;
use crate::glu::gl_sink::{self, GlSink};
use std::os::raw::c_int;

fn draw(name: &str, f: impl FnOnce(&mut GlSink)) {
    guard(name, (), || {
        let saved = gl_sink::current_normal();
        f(&mut GlSink);
        gl_sink::set_normal(saved);
    })
}

#[no_mangle]
pub extern "C" fn glutSolidSphere(radius: f64, slices: c_int, stacks: c_int) {
    draw("glutSolidSphere", |s| {
        shapes::sphere(s, radius, slices, stacks, false)
    });
}
#[no_mangle]
pub extern "C" fn glutWireSphere(radius: f64, slices: c_int, stacks: c_int) {
    draw("glutWireSphere", |s| {
        shapes::sphere(s, radius, slices, stacks, true)
    });
}
#[no_mangle]
pub extern "C" fn glutSolidCone(base: f64, height: f64, slices: c_int, stacks: c_int) {
    draw("glutSolidCone", |s| {
        shapes::cone(s, base, height, slices, stacks, false)
    });
}
#[no_mangle]
pub extern "C" fn glutWireCone(base: f64, height: f64, slices: c_int, stacks: c_int) {
    draw("glutWireCone", |s| {
        shapes::cone(s, base, height, slices, stacks, true)
    });
}
#[no_mangle]
pub extern "C" fn glutSolidCylinder(radius: f64, height: f64, slices: c_int, stacks: c_int) {
    draw("glutSolidCylinder", |s| {
        shapes::cylinder(s, radius, height, slices, stacks, false)
    });
}
#[no_mangle]
pub extern "C" fn glutWireCylinder(radius: f64, height: f64, slices: c_int, stacks: c_int) {
    draw("glutWireCylinder", |s| {
        shapes::cylinder(s, radius, height, slices, stacks, true)
    });
}
#[no_mangle]
pub extern "C" fn glutSolidTorus(inner: f64, outer: f64, sides: c_int, rings: c_int) {
    draw("glutSolidTorus", |s| {
        shapes::torus(s, inner, outer, sides, rings, false)
    });
}
#[no_mangle]
pub extern "C" fn glutWireTorus(inner: f64, outer: f64, sides: c_int, rings: c_int) {
    draw("glutWireTorus", |s| {
        shapes::torus(s, inner, outer, sides, rings, true)
    });
}
#[no_mangle]
pub extern "C" fn glutSolidCube(size: f64) {
    draw("glutSolidCube", |s| {
        platonic::CUBE.draw_scaled(s, size as f32, false)
    });
}
#[no_mangle]
pub extern "C" fn glutWireCube(size: f64) {
    draw("glutWireCube", |s| {
        platonic::CUBE.draw_scaled(s, size as f32, true)
    });
}
#[no_mangle]
pub extern "C" fn glutSolidTetrahedron() {
    draw("glutSolidTetrahedron", |s| {
        platonic::TETRAHEDRON.draw(s, false)
    });
}
#[no_mangle]
pub extern "C" fn glutWireTetrahedron() {
    draw("glutWireTetrahedron", |s| {
        platonic::TETRAHEDRON.draw(s, true)
    });
}
#[no_mangle]
pub extern "C" fn glutSolidOctahedron() {
    draw("glutSolidOctahedron", |s| {
        platonic::OCTAHEDRON.draw(s, false)
    });
}
#[no_mangle]
pub extern "C" fn glutWireOctahedron() {
    draw("glutWireOctahedron", |s| platonic::OCTAHEDRON.draw(s, true));
}
#[no_mangle]
pub extern "C" fn glutSolidDodecahedron() {
    draw("glutSolidDodecahedron", |s| {
        platonic::DODECAHEDRON.draw(s, false)
    });
}
#[no_mangle]
pub extern "C" fn glutWireDodecahedron() {
    draw("glutWireDodecahedron", |s| {
        platonic::DODECAHEDRON.draw(s, true)
    });
}
#[no_mangle]
pub extern "C" fn glutSolidIcosahedron() {
    draw("glutSolidIcosahedron", |s| {
        platonic::ICOSAHEDRON.draw(s, false)
    });
}
#[no_mangle]
pub extern "C" fn glutWireIcosahedron() {
    draw("glutWireIcosahedron", |s| {
        platonic::ICOSAHEDRON.draw(s, true)
    });
}
#[no_mangle]
pub extern "C" fn glutSolidRhombicDodecahedron() {
    draw("glutSolidRhombicDodecahedron", |s| {
        platonic::RHOMBIC_DODECAHEDRON.draw(s, false)
    });
}
#[no_mangle]
pub extern "C" fn glutWireRhombicDodecahedron() {
    draw("glutWireRhombicDodecahedron", |s| {
        platonic::RHOMBIC_DODECAHEDRON.draw(s, true)
    });
}
#[no_mangle]
pub extern "C" fn glutSolidTeapot(size: f64) {
    draw("glutSolidTeapot", |s| teapot::teapot(s, size, false));
}
#[no_mangle]
pub extern "C" fn glutWireTeapot(size: f64) {
    draw("glutWireTeapot", |s| teapot::teapot(s, size, true));
}

/// # Safety
/// `offset` must be null or point to 3 readable doubles.
#[no_mangle]
pub unsafe extern "C" fn glutSolidSierpinskiSponge(levels: c_int, offset: *const f64, scale: f64) {
    if offset.is_null() {
        return;
    }
    // SAFETY: the caller guarantees 3 readable doubles.
    let o = unsafe { std::ptr::read_unaligned(offset as *const [f64; 3]) };
    draw("glutSolidSierpinskiSponge", |s| {
        platonic::sierpinski_sponge(s, levels, o, scale, false)
    });
}

/// # Safety
/// `offset` must be null or point to 3 readable doubles.
#[no_mangle]
pub unsafe extern "C" fn glutWireSierpinskiSponge(levels: c_int, offset: *const f64, scale: f64) {
    if offset.is_null() {
        return;
    }
    // SAFETY: the caller guarantees 3 readable doubles.
    let o = unsafe { std::ptr::read_unaligned(offset as *const [f64; 3]) };
    draw("glutWireSierpinskiSponge", |s| {
        platonic::sierpinski_sponge(s, levels, o, scale, true)
    });
}
