//! GLUT bitmap fonts (GLUT 3 specification sections 10.1 and 10.3, with freeglut's
//! glutBitmapString, glutBitmapLength and glutBitmapHeight).
//!
//! A character is drawn with one glBitmap at the current raster position, which then advances
//! by the character's width, with the pixel unpack state set to freeglut's (no byte swapping,
//! MSB first, no row length or skips, alignment 1) and restored afterwards through the client
//! attribute stack: the GL calls freeglut makes. glutBitmapString moves the raster position
//! back to the line start and down one font height at '\n'.

use super::font;
use super::stroke::c_bytes;
use crate::glu::exports::guard;
use crate::glu::gl_sink;
use std::os::raw::{c_int, c_void};

/// A bitmap font: the glyph height, the glyph origin, and 256 glyphs, each its advance
/// width followed by its rows (see [`super::bitmap_fonts`]).
#[derive(Debug)]
pub struct BitmapFont {
    pub height: i32,
    pub xorig: f32,
    pub yorig: f32,
    pub glyphs: &'static [&'static [u8]],
}

impl BitmapFont {
    /// The glyph of `c` (1..=255, as freeglut accepts).
    pub fn glyph(&self, c: i32) -> Option<&'static [u8]> {
        if (1..256).contains(&c) {
            self.glyphs.get(c as usize).copied()
        } else {
            None
        }
    }

    pub fn width(&self, c: i32) -> i32 {
        self.glyph(c).map_or(0, |g| i32::from(g[0]))
    }

    /// The width of the longest line of `s`.
    pub fn length(&self, s: &[u8]) -> i32 {
        let mut longest = 0;
        let mut line = 0;
        for &c in s {
            if c == b'\n' {
                longest = longest.max(line);
                line = 0;
            } else {
                line += self.width(i32::from(c));
            }
        }
        longest.max(line)
    }
}

/// One glBitmap call.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct BitmapCall {
    pub width: i32,
    pub height: i32,
    pub xorig: f32,
    pub yorig: f32,
    pub xmove: f32,
    pub ymove: f32,
    /// The rows (empty for a pure raster position move).
    pub rows: &'static [u8],
}

fn glyph_call(font: &BitmapFont, g: &'static [u8]) -> BitmapCall {
    BitmapCall {
        width: i32::from(g[0]),
        height: font.height,
        xorig: font.xorig,
        yorig: font.yorig,
        xmove: f32::from(g[0]),
        ymove: 0.0,
        rows: &g[1..],
    }
}

/// The glBitmap calls of glutBitmapString.
pub fn string_calls(font: &BitmapFont, s: &[u8]) -> Vec<BitmapCall> {
    let mut calls = Vec::new();
    let mut x: f32 = 0.0;
    for &c in s {
        if c == b'\n' {
            calls.push(BitmapCall {
                width: 0,
                height: 0,
                xorig: 0.0,
                yorig: 0.0,
                xmove: -x,
                ymove: -(font.height as f32),
                rows: &[],
            });
            x = 0.0;
        } else if let Some(g) = font.glyph(i32::from(c)) {
            calls.push(glyph_call(font, g));
            x += f32::from(g[0]);
        }
    }
    calls
}

/// Sends `calls` to GL with freeglut's unpack state, restoring the application's after.
fn run(calls: &[BitmapCall]) {
    if calls.is_empty() {
        return;
    }
    gl_sink::push_unpack_state_for_bitmaps();
    for c in calls {
        gl_sink::bitmap(
            c.width, c.height, c.xorig, c.yorig, c.xmove, c.ymove, c.rows,
        );
    }
    gl_sink::pop_unpack_state();
}

fn bitmap_font(name: &'static str, handle: *mut c_void) -> Option<&'static BitmapFont> {
    let f = font::bitmap(handle);
    if f.is_none() {
        super::state::warn_once(name, "not a bitmap font; ignored");
    }
    f
}

#[no_mangle]
pub extern "C" fn glutBitmapCharacter(font: *mut c_void, character: c_int) {
    guard("glutBitmapCharacter", (), || {
        if let Some(f) = bitmap_font("glutBitmapCharacter", font) {
            if let Some(g) = f.glyph(character) {
                run(&[glyph_call(f, g)]);
            }
        }
    })
}

/// # Safety
/// `string` must be null or NUL-terminated.
#[no_mangle]
pub unsafe extern "C" fn glutBitmapString(font: *mut c_void, string: *const u8) {
    // SAFETY: see the function's contract.
    let s = unsafe { c_bytes(string) };
    guard("glutBitmapString", (), || {
        if let Some(f) = bitmap_font("glutBitmapString", font) {
            run(&string_calls(f, s));
        }
    })
}

#[no_mangle]
pub extern "C" fn glutBitmapWidth(font: *mut c_void, character: c_int) -> c_int {
    bitmap_font("glutBitmapWidth", font).map_or(0, |f| f.width(character))
}

/// # Safety
/// `string` must be null or NUL-terminated.
#[no_mangle]
pub unsafe extern "C" fn glutBitmapLength(font: *mut c_void, string: *const u8) -> c_int {
    // SAFETY: see the function's contract.
    let s = unsafe { c_bytes(string) };
    bitmap_font("glutBitmapLength", font).map_or(0, |f| f.length(s))
}

#[no_mangle]
pub extern "C" fn glutBitmapHeight(font: *mut c_void) -> c_int {
    bitmap_font("glutBitmapHeight", font).map_or(0, |f| f.height)
}

#[cfg(test)]
mod tests {
    use super::super::bitmap_fonts::*;
    use super::*;

    #[test]
    fn fonts_have_freeglut_metrics() {
        let fonts = [
            (&BITMAP_8_BY_13, 14, 3.0),
            (&BITMAP_9_BY_15, 16, 4.0),
            (&BITMAP_TIMES_ROMAN_10, 14, 4.0),
            (&BITMAP_TIMES_ROMAN_24, 29, 7.0),
            (&BITMAP_HELVETICA_10, 14, 3.0),
            (&BITMAP_HELVETICA_12, 16, 4.0),
            (&BITMAP_HELVETICA_18, 23, 5.0),
        ];
        for (f, h, y) in fonts {
            assert_eq!((f.height, f.xorig, f.yorig), (h, 0.0, y));
            assert_eq!(f.glyphs.len(), 256);
            for g in f.glyphs {
                let row = usize::from(g[0]).div_ceil(8);
                assert_eq!(g.len(), 1 + row * h as usize);
            }
        }
        assert!((32..256).all(|c| BITMAP_8_BY_13.width(c) == 8));
        assert_eq!(BITMAP_9_BY_15.width(0), 0);
        assert_eq!(BITMAP_9_BY_15.width(256), 0);
        assert_eq!(BITMAP_8_BY_13.length(b"abc\nde"), 24);
    }

    #[test]
    fn string_moves_back_at_newline() {
        let calls = string_calls(&BITMAP_8_BY_13, b"ab\nc");
        assert_eq!(calls.len(), 4);
        assert_eq!(calls[0].rows.len(), 14);
        assert_eq!((calls[2].xmove, calls[2].ymove), (-16.0, -14.0));
        assert!(calls[2].rows.is_empty() && calls[2].width == 0);
    }
}
