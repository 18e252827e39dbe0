//! GLUT font handles (GLUT 3 specification chapter 10). As in freeglut on X11, a font is named
//! by the address of a data symbol: `GLUT_STROKE_ROMAN` is `&glutStrokeRoman`. A program built
//! against freeglut's header and run with this library preloaded passes the address of its own
//! copy of the symbol (the executable holds a copy-relocated `glutStrokeRoman`), so a handle is
//! recognised both by this library's own symbol address and by the address the dynamic linker
//! resolves for the name.

use super::bitmap::BitmapFont;
use super::stroke::StrokeFont;
use super::{bitmap_fonts as bf, stroke_mono_roman, stroke_roman};
use std::os::raw::c_void;
use std::sync::OnceLock;

/// A font handle's storage: programs only take its address.
#[repr(C)]
pub struct FontHandle(usize);

macro_rules! handles {
    ($($name:ident),*) => {
        $(
            #[no_mangle]
            #[allow(non_upper_case_globals)]
            pub static $name: FontHandle = FontHandle(0);
        )*
    };
}

handles!(
    glutStrokeRoman,
    glutStrokeMonoRoman,
    glutBitmap9By15,
    glutBitmap8By13,
    glutBitmapTimesRoman10,
    glutBitmapTimesRoman24,
    glutBitmapHelvetica10,
    glutBitmapHelvetica12,
    glutBitmapHelvetica18
);

/// A font a handle names.
#[derive(Clone, Copy)]
pub enum Font {
    Stroke(&'static StrokeFont),
    Bitmap(&'static BitmapFont),
}

/// Every handle: its symbol name (NUL-terminated), its address here, and its font.
fn table() -> [(&'static [u8], *const FontHandle, Font); 9] {
    [
        (
            b"glutStrokeRoman\0",
            &glutStrokeRoman,
            Font::Stroke(&stroke_roman::STROKE_ROMAN),
        ),
        (
            b"glutStrokeMonoRoman\0",
            &glutStrokeMonoRoman,
            Font::Stroke(&stroke_mono_roman::STROKE_MONO_ROMAN),
        ),
        (
            b"glutBitmap9By15\0",
            &glutBitmap9By15,
            Font::Bitmap(&bf::BITMAP_9_BY_15),
        ),
        (
            b"glutBitmap8By13\0",
            &glutBitmap8By13,
            Font::Bitmap(&bf::BITMAP_8_BY_13),
        ),
        (
            b"glutBitmapTimesRoman10\0",
            &glutBitmapTimesRoman10,
            Font::Bitmap(&bf::BITMAP_TIMES_ROMAN_10),
        ),
        (
            b"glutBitmapTimesRoman24\0",
            &glutBitmapTimesRoman24,
            Font::Bitmap(&bf::BITMAP_TIMES_ROMAN_24),
        ),
        (
            b"glutBitmapHelvetica10\0",
            &glutBitmapHelvetica10,
            Font::Bitmap(&bf::BITMAP_HELVETICA_10),
        ),
        (
            b"glutBitmapHelvetica12\0",
            &glutBitmapHelvetica12,
            Font::Bitmap(&bf::BITMAP_HELVETICA_12),
        ),
        (
            b"glutBitmapHelvetica18\0",
            &glutBitmapHelvetica18,
            Font::Bitmap(&bf::BITMAP_HELVETICA_18),
        ),
    ]
}

/// (address, font) pairs: this library's symbols and, where different, the addresses the
/// dynamic linker gives for the same names.
fn addresses() -> &'static [(usize, Font)] {
    struct Table(Vec<(usize, Font)>);
    // SAFETY: the fonts are immutable statics; the table is only read after creation.
    unsafe impl Send for Table {}
    unsafe impl Sync for Table {}
    static TABLE: OnceLock<Table> = OnceLock::new();
    &TABLE
        .get_or_init(|| {
            let mut v = Vec::new();
            for (name, own, font) in table() {
                v.push((own as usize, font));
                // SAFETY: `name` is NUL-terminated; RTLD_DEFAULT searches the global scope.
                let sym = unsafe { libc::dlsym(libc::RTLD_DEFAULT, name.as_ptr().cast()) };
                if !sym.is_null() && !std::ptr::eq(sym.cast_const().cast(), own) {
                    v.push((sym as usize, font));
                }
            }
            Table(v)
        })
        .0
}

/// The font named by `handle`, if any.
pub fn lookup(handle: *const c_void) -> Option<Font> {
    let a = handle as usize;
    addresses().iter().find(|(x, _)| *x == a).map(|(_, f)| *f)
}

/// The stroke font named by `handle`.
pub fn stroke(handle: *const c_void) -> Option<&'static StrokeFont> {
    match lookup(handle) {
        Some(Font::Stroke(f)) => Some(f),
        _ => None,
    }
}

/// The bitmap font named by `handle`.
pub fn bitmap(handle: *const c_void) -> Option<&'static BitmapFont> {
    match lookup(handle) {
        Some(Font::Bitmap(f)) => Some(f),
        _ => None,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn handles_name_their_fonts() {
        let roman = std::ptr::addr_of!(glutStrokeRoman).cast::<c_void>();
        let mono = std::ptr::addr_of!(glutStrokeMonoRoman).cast::<c_void>();
        let h18 = std::ptr::addr_of!(glutBitmapHelvetica18).cast::<c_void>();
        assert!(std::ptr::eq(
            stroke(roman).unwrap(),
            &stroke_roman::STROKE_ROMAN
        ));
        assert!(std::ptr::eq(
            stroke(mono).unwrap(),
            &stroke_mono_roman::STROKE_MONO_ROMAN
        ));
        assert!(std::ptr::eq(bitmap(h18).unwrap(), &bf::BITMAP_HELVETICA_18));
        assert!(bitmap(roman).is_none() && stroke(h18).is_none());
        assert!(lookup(std::ptr::null()).is_none());
        assert!(lookup(8 as *const c_void).is_none());
    }
}
