//! GLUT stroke fonts (GLUT 3 specification sections 10.2 and 10.3, with freeglut's
//! glutStrokeString, glutStrokeLength, glutStrokeHeight and the `f` variants).
//!
//! A character is a set of line strips in font units plus an advance; drawing it draws each
//! strip with GL_LINE_STRIP and then translates the modelview matrix by the advance along x
//! (glTranslatef), exactly the GL calls freeglut makes, so the result is the same.
//! glutStrokeString moves back to the line start and down one font height at '\n'. With
//! freeglut's GLUT_STROKE_FONT_DRAW_JOIN_DOTS option set, glutStrokeCharacter also draws
//! every strip's vertices as GL_POINTS.

use super::font;
use crate::glu::exports::guard;
use crate::glu::gl_sink::{self, GlSink};
use crate::glu::sink::{mode, Sink};
use std::os::raw::{c_int, c_void};
use std::sync::atomic::{AtomicBool, Ordering};

/// One character: its advance (`right`) and line strips.
#[derive(Debug)]
pub struct StrokeChar {
    pub right: f32,
    pub strips: &'static [&'static [[f32; 2]]],
}

/// A stroke font: its line height and its characters by code (missing ones are `None`).
#[derive(Debug)]
pub struct StrokeFont {
    pub height: f32,
    pub chars: &'static [Option<StrokeChar>],
}

impl StrokeFont {
    /// The character for code `c`, if the font has one.
    pub fn char(&self, c: i32) -> Option<&StrokeChar> {
        usize::try_from(c)
            .ok()
            .and_then(|i| self.chars.get(i))
            .and_then(Option::as_ref)
    }

    /// The advance of `c`, 0 for a character the font does not have.
    pub fn width(&self, c: i32) -> f32 {
        self.char(c).map_or(0.0, |ch| ch.right)
    }

    /// The advance of the longest line of `s` (lines end at '\n').
    pub fn length(&self, s: &[u8]) -> f32 {
        let mut longest: f32 = 0.0;
        let mut line: f32 = 0.0;
        for &c in s {
            if c == b'\n' {
                longest = longest.max(line);
                line = 0.0;
            } else {
                line += self.width(i32::from(c));
            }
        }
        longest.max(line)
    }
}

/// What drawing text does, as GL calls.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Op {
    /// GL_LINE_STRIP through the vertices.
    Strip(&'static [[f32; 2]]),
    /// GL_POINTS at the vertices.
    Dots(&'static [[f32; 2]]),
    /// glTranslatef(x, y, 0).
    Translate(f32, f32),
}

/// The operations of glutStrokeCharacter.
pub fn character_ops(font: &StrokeFont, c: i32, join_dots: bool) -> Vec<Op> {
    let Some(ch) = font.char(c) else {
        return Vec::new();
    };
    let mut ops = Vec::new();
    for &s in ch.strips {
        ops.push(Op::Strip(s));
        if join_dots {
            ops.push(Op::Dots(s));
        }
    }
    ops.push(Op::Translate(ch.right, 0.0));
    ops
}

/// The operations of glutStrokeString.
pub fn string_ops(font: &StrokeFont, s: &[u8]) -> Vec<Op> {
    let mut ops = Vec::new();
    let mut line: f32 = 0.0;
    for &c in s {
        if c == b'\n' {
            ops.push(Op::Translate(-line, -font.height));
            line = 0.0;
        } else if let Some(ch) = font.char(i32::from(c)) {
            ops.extend(ch.strips.iter().map(|&s| Op::Strip(s)));
            ops.push(Op::Translate(ch.right, 0.0));
            line += ch.right;
        }
    }
    ops
}

/// Sends `ops` to GL.
fn run(ops: &[Op]) {
    let mut sink = GlSink;
    for op in ops {
        let (prim, pts) = match *op {
            Op::Strip(p) => (mode::LINE_STRIP, p),
            Op::Dots(p) => (mode::POINTS, p),
            Op::Translate(x, y) => {
                gl_sink::translate_f(x, y, 0.0);
                continue;
            }
        };
        sink.begin(prim);
        for v in pts {
            sink.vertex([v[0], v[1], 0.0]);
        }
        sink.end();
    }
}

static JOIN_DOTS: AtomicBool = AtomicBool::new(false);

/// freeglut's `GLUT_STROKE_FONT_DRAW_JOIN_DOTS` (glutSetOption).
pub const GLUT_STROKE_FONT_DRAW_JOIN_DOTS: u32 = 0x0206;

pub fn set_join_dots(on: bool) {
    JOIN_DOTS.store(on, Ordering::Relaxed);
}

/// The bytes of a NUL-terminated string, empty for null.
///
/// # Safety
/// `s` must be null or NUL-terminated.
pub(super) unsafe fn c_bytes<'a>(s: *const u8) -> &'a [u8] {
    if s.is_null() {
        return &[];
    }
    // SAFETY: NUL-terminated per the contract.
    unsafe { std::ffi::CStr::from_ptr(s.cast()) }.to_bytes()
}

fn stroke_font(name: &'static str, handle: *mut c_void) -> Option<&'static StrokeFont> {
    let f = font::stroke(handle);
    if f.is_none() {
        super::state::warn_once(name, "not a stroke font; ignored");
    }
    f
}

#[no_mangle]
pub extern "C" fn glutStrokeCharacter(font: *mut c_void, character: c_int) {
    guard("glutStrokeCharacter", (), || {
        if let Some(f) = stroke_font("glutStrokeCharacter", font) {
            run(&character_ops(
                f,
                character,
                JOIN_DOTS.load(Ordering::Relaxed),
            ));
        }
    })
}

/// # Safety
/// `string` must be null or NUL-terminated.
#[no_mangle]
pub unsafe extern "C" fn glutStrokeString(font: *mut c_void, string: *const u8) {
    // SAFETY: see the function's contract.
    let s = unsafe { c_bytes(string) };
    guard("glutStrokeString", (), || {
        if let Some(f) = stroke_font("glutStrokeString", font) {
            run(&string_ops(f, s));
        }
    })
}

#[no_mangle]
pub extern "C" fn glutStrokeWidthf(font: *mut c_void, character: c_int) -> f32 {
    stroke_font("glutStrokeWidth", font).map_or(0.0, |f| f.width(character))
}

/// The advance rounded to the nearest integer (freeglut: `(int)(width + 0.5)`).
#[no_mangle]
pub extern "C" fn glutStrokeWidth(font: *mut c_void, character: c_int) -> c_int {
    (glutStrokeWidthf(font, character) + 0.5) as c_int
}

/// # Safety
/// `string` must be null or NUL-terminated.
#[no_mangle]
pub unsafe extern "C" fn glutStrokeLengthf(font: *mut c_void, string: *const u8) -> f32 {
    // SAFETY: see the function's contract.
    let s = unsafe { c_bytes(string) };
    stroke_font("glutStrokeLength", font).map_or(0.0, |f| f.length(s))
}

/// # Safety
/// `string` must be null or NUL-terminated.
#[no_mangle]
pub unsafe extern "C" fn glutStrokeLength(font: *mut c_void, string: *const u8) -> c_int {
    // SAFETY: see the function's contract.
    (unsafe { glutStrokeLengthf(font, string) } + 0.5) as c_int
}

#[no_mangle]
pub extern "C" fn glutStrokeHeight(font: *mut c_void) -> f32 {
    stroke_font("glutStrokeHeight", font).map_or(0.0, |f| f.height)
}

#[cfg(test)]
mod tests {
    use super::super::{stroke_mono_roman::STROKE_MONO_ROMAN, stroke_roman::STROKE_ROMAN};
    use super::*;

    #[test]
    fn font_metrics_match_freeglut() {
        assert_eq!(STROKE_ROMAN.height, 152.381);
        assert_eq!(STROKE_MONO_ROMAN.height, 152.381);
        assert_eq!(STROKE_ROMAN.chars.len(), 128);
        // Printable ASCII is present, control characters are not.
        assert!((32..127).all(|c| STROKE_ROMAN.char(c).is_some()));
        assert!((0..32).all(|c| STROKE_ROMAN.char(c).is_none()));
        assert!(STROKE_ROMAN.char(128).is_none() && STROKE_ROMAN.char(-1).is_none());
        assert_eq!(STROKE_ROMAN.width(i32::from(b'A')), 80.4905);
        assert_eq!(STROKE_MONO_ROMAN.width(i32::from(b'A')), 104.762);
        // Mono Roman: every character has the same advance.
        let w = STROKE_MONO_ROMAN.width(i32::from(b'i'));
        assert!((32..127).all(|c| STROKE_MONO_ROMAN.width(c) == w));
        assert_eq!(STROKE_MONO_ROMAN.length(b"ab\nxyz"), 3.0 * w);
        assert_eq!(STROKE_ROMAN.length(b""), 0.0);
    }

    #[test]
    fn ops_follow_freeglut() {
        let a = STROKE_ROMAN.char(i32::from(b'A')).unwrap();
        let ops = character_ops(&STROKE_ROMAN, i32::from(b'A'), false);
        assert_eq!(ops.len(), a.strips.len() + 1);
        assert_eq!(ops.last(), Some(&Op::Translate(80.4905, 0.0)));
        let dots = character_ops(&STROKE_ROMAN, i32::from(b'A'), true);
        assert_eq!(dots.len(), 2 * a.strips.len() + 1);
        assert!(character_ops(&STROKE_ROMAN, 7, false).is_empty());

        let ops = string_ops(&STROKE_MONO_ROMAN, b"Hi\n!\x07");
        let w = STROKE_MONO_ROMAN.width(i32::from(b'H'));
        let moves: Vec<Op> = ops
            .iter()
            .copied()
            .filter(|o| matches!(o, Op::Translate(..)))
            .collect();
        assert_eq!(
            moves,
            vec![
                Op::Translate(w, 0.0),
                Op::Translate(w, 0.0),
                Op::Translate(-2.0 * w, -152.381),
                Op::Translate(w, 0.0),
            ]
        );
    }
}
