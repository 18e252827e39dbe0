//! gluErrorString and gluGetString (GLU 1.3 sections 2.1 and 3.1): NUL-terminated static
//! strings, worded as Mesa's libGLU words them.

/// The message for a GL or GLU error code, or `None` for an unknown code.
pub fn error_string(code: u32) -> Option<&'static [u8]> {
    Some(match code {
        0 => b"no error\0",
        0x0500 => b"invalid enumerant\0",
        0x0501 => b"invalid value\0",
        0x0502 => b"invalid operation\0",
        0x0503 => b"stack overflow\0",
        0x0504 => b"stack underflow\0",
        0x0505 => b"out of memory\0",
        0x8031 => b"table too large\0",
        0x0506 => b"invalid framebuffer operation\0",
        100900 => b"invalid enumerant\0",
        100901 => b"invalid value\0",
        100902 => b"out of memory\0",
        100903 => b"incompatible gl version\0",
        100904 => b"invalid operation\0",
        // Tessellator errors (GLU 1.3 section 5.6, GLU_TESS_ERROR1..6).
        100151 => b"gluTessBeginPolygon() must precede a gluTessEndPolygon()\0",
        100152 => b"gluTessBeginContour() must precede a gluTessEndContour()\0",
        100153 => b"gluTessEndPolygon() must follow a gluTessBeginPolygon()\0",
        100154 => b"gluTessEndContour() must follow a gluTessBeginContour()\0",
        100155 => b"a coordinate is too large\0",
        100156 => b"need combine callback\0",
        _ => return None,
    })
}

pub const GLU_VERSION: u32 = 100800;
pub const GLU_EXTENSIONS: u32 = 100801;

/// gluGetString: "1.3" for GLU_VERSION, an empty extension list, `None` otherwise.
pub fn get_string(name: u32) -> Option<&'static [u8]> {
    match name {
        GLU_VERSION => Some(b"1.3\0"),
        GLU_EXTENSIONS => Some(b"\0"),
        _ => None,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    #[test]
    fn strings_are_nul_terminated() {
        assert_eq!(error_string(0x0500), Some(&b"invalid enumerant\0"[..]));
        assert_eq!(error_string(100901), Some(&b"invalid value\0"[..]));
        assert_eq!(error_string(12345), None);
        assert_eq!(error_string(100156), Some(&b"need combine callback\0"[..]));
        assert_eq!(get_string(GLU_VERSION), Some(&b"1.3\0"[..]));
        assert_eq!(get_string(7), None);
    }
}
