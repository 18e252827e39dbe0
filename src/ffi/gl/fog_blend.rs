//! Fog, alpha test, blending, scissor, stipples and polygon offset
//! (OpenGL 1.5, sections 3.4.2, 3.5.2, 3.5.5, 3.10, 4.1.2, 4.1.4, 4.1.8).

use super::*;
use crate::core::context::PixelStore;
use crate::core::types::{BlendEquation, BlendFactor, CompareFunc, FogMode};
use crate::core::GlError;
use crate::ffi::current::{command, outside};
use glam::Vec4;

const GL_FOG_INDEX: GLenum = 0x0B61;
const GL_FOG_DENSITY: GLenum = 0x0B62;
const GL_FOG_START: GLenum = 0x0B63;
const GL_FOG_END: GLenum = 0x0B64;
const GL_FOG_MODE: GLenum = 0x0B65;
const GL_FOG_COLOR: GLenum = 0x0B66;
const GL_FOG_COORDINATE_SOURCE: GLenum = 0x8450;

fn fog_len(pname: GLenum) -> Option<usize> {
    match pname {
        GL_FOG_COLOR => Some(4),
        GL_FOG_INDEX
        | GL_FOG_DENSITY
        | GL_FOG_START
        | GL_FOG_END
        | GL_FOG_MODE
        | GL_FOG_COORDINATE_SOURCE => Some(1),
        _ => None,
    }
}

fn set_fog(name: &str, pname: GLenum, v: Result<[f32; 4], GlError>) {
    command(name, move |c| {
        let v = v?;
        let f = &mut c.fragment.fog;
        match pname {
            GL_FOG_MODE => f.mode = FogMode::from_gl(v[0] as u32).ok_or(GlError::InvalidEnum)?,
            GL_FOG_DENSITY => {
                if v[0] < 0.0 {
                    return Err(GlError::InvalidValue);
                }
                f.density = v[0];
            }
            GL_FOG_START => f.start = v[0],
            GL_FOG_END => f.end = v[0],
            GL_FOG_INDEX => f.index = v[0],
            GL_FOG_COLOR => f.color = Vec4::from_array(v).clamp(Vec4::ZERO, Vec4::ONE),
            // Only the fragment-depth source is implemented; the default is accepted.
            GL_FOG_COORDINATE_SOURCE => {
                if v[0] as u32 != 0x8452 {
                    return Err(GlError::InvalidEnum);
                }
            }
            _ => return Err(GlError::InvalidEnum),
        }
        Ok(())
    })
}

fn fog_scalar(pname: GLenum, v: f32) -> Result<[f32; 4], GlError> {
    match fog_len(pname) {
        Some(1) => Ok([v, 0.0, 0.0, 0.0]),
        _ => Err(GlError::InvalidEnum),
    }
}

#[no_mangle]
pub extern "C" fn glFogf(pname: GLenum, param: GLfloat) {
    set_fog("glFogf", pname, fog_scalar(pname, param))
}

#[no_mangle]
pub extern "C" fn glFogi(pname: GLenum, param: GLint) {
    set_fog("glFogi", pname, fog_scalar(pname, param as f32))
}

/// Reads the values of a fog parameter.
///
/// # Safety
/// `p` must be null or hold the values `pname` takes.
unsafe fn read_fog<T: Copy>(
    p: *const T,
    pname: GLenum,
    conv: impl Fn(T, bool) -> f32,
) -> Result<[f32; 4], GlError> {
    let n = fog_len(pname).ok_or(GlError::InvalidEnum)?;
    if p.is_null() {
        return Err(GlError::InvalidValue);
    }
    let mut out = [0.0; 4];
    for (k, o) in out.iter_mut().enumerate().take(n) {
        // SAFETY: p holds n values per the caller's contract.
        *o = conv(unsafe { p.add(k).read_unaligned() }, pname == GL_FOG_COLOR);
    }
    Ok(out)
}

/// # Safety
/// `params` must be null or hold the values `pname` takes.
#[no_mangle]
pub unsafe extern "C" fn glFogfv(pname: GLenum, params: *const GLfloat) {
    // SAFETY: forwarded caller contract.
    let v = unsafe { read_fog(params, pname, |x, _| x) };
    set_fog("glFogfv", pname, v)
}

/// # Safety
/// `params` must be null or hold the values `pname` takes.
#[no_mangle]
pub unsafe extern "C" fn glFogiv(pname: GLenum, params: *const GLint) {
    // SAFETY: forwarded caller contract.
    let v = unsafe {
        read_fog(
            params,
            pname,
            |x: GLint, color| if color { x.unit() } else { x as f32 },
        )
    };
    set_fog("glFogiv", pname, v)
}

#[no_mangle]
pub extern "C" fn glAlphaFunc(func: GLenum, reference: GLclampf) {
    command("glAlphaFunc", move |c| {
        c.fragment.alpha_func = CompareFunc::from_gl(func).ok_or(GlError::InvalidEnum)?;
        c.fragment.alpha_ref = reference.clamp(0.0, 1.0);
        Ok(())
    })
}

#[no_mangle]
pub extern "C" fn glBlendFunc(sfactor: GLenum, dfactor: GLenum) {
    command("glBlendFunc", move |c| {
        let s = BlendFactor::from_gl(sfactor).ok_or(GlError::InvalidEnum)?;
        let d = BlendFactor::from_gl(dfactor).ok_or(GlError::InvalidEnum)?;
        if d == BlendFactor::SrcAlphaSaturate {
            return Err(GlError::InvalidEnum);
        }
        c.fragment.blend_src = s;
        c.fragment.blend_dst = d;
        Ok(())
    })
}

#[no_mangle]
pub extern "C" fn glBlendEquation(mode: GLenum) {
    command("glBlendEquation", move |c| {
        c.fragment.blend_equation = BlendEquation::from_gl(mode).ok_or(GlError::InvalidEnum)?;
        Ok(())
    })
}

#[no_mangle]
pub extern "C" fn glBlendColor(r: GLclampf, g: GLclampf, b: GLclampf, a: GLclampf) {
    command("glBlendColor", move |c| {
        c.fragment.blend_color = Vec4::new(r, g, b, a).clamp(Vec4::ZERO, Vec4::ONE);
        Ok(())
    })
}

#[no_mangle]
pub extern "C" fn glScissor(x: GLint, y: GLint, width: GLsizei, height: GLsizei) {
    command("glScissor", move |c| {
        if width < 0 || height < 0 {
            return Err(GlError::InvalidValue);
        }
        c.fragment.scissor = [x, y, width, height];
        Ok(())
    })
}

#[no_mangle]
pub extern "C" fn glLineStipple(factor: GLint, pattern: GLushort) {
    command("glLineStipple", move |c| {
        c.raster.line_stipple = (factor.clamp(1, 256), pattern);
        Ok(())
    })
}

#[no_mangle]
pub extern "C" fn glPolygonOffset(factor: GLfloat, units: GLfloat) {
    command("glPolygonOffset", move |c| {
        c.raster.offset_factor = factor;
        c.raster.offset_units = units;
        Ok(())
    })
}

/// Where a `w` x `h` 1-bit image lies in client memory under the unpack state
/// (OpenGL 1.5, sections 3.6.1 and 3.6.4): rows of `row_bytes`, the first bit read
/// `skip_rows` rows and `skip_pixels` bits in, `len` bytes from the start in all.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
struct BitmapLayout {
    row_bytes: usize,
    skip_rows: usize,
    skip_pixels: usize,
    len: usize,
}

/// The layout of a `w` x `h` bitmap, or `None` when it cannot exist: a negative
/// store value, arithmetic that overflows, or more than `limit` bytes (a Rust
/// slice, like any object, is at most `isize::MAX` bytes).
fn bitmap_layout(w: usize, h: usize, store: &PixelStore, limit: u64) -> Option<BitmapLayout> {
    let skip_rows = u64::try_from(store.skip_rows).ok()?;
    let skip_pixels = u64::try_from(store.skip_pixels).ok()?;
    let align = u64::try_from(store.alignment).ok().filter(|a| *a > 0)?;
    let (w64, h64) = (u64::try_from(w).ok()?, u64::try_from(h).ok()?);
    let row_pixels = match store.row_length {
        0 => w64,
        r => u64::try_from(r).ok()?,
    };
    let row_bytes = row_pixels.div_ceil(8).checked_next_multiple_of(align)?;
    let len = if w == 0 || h == 0 {
        0
    } else {
        let last_row = skip_rows.checked_add(h64 - 1)?;
        let last_bit = skip_pixels.checked_add(w64 - 1)?;
        last_row
            .checked_mul(row_bytes)?
            .checked_add(last_bit / 8)?
            .checked_add(1)?
    };
    if len > limit {
        return None;
    }
    Some(BitmapLayout {
        row_bytes: usize::try_from(row_bytes).ok()?,
        skip_rows: usize::try_from(skip_rows).ok()?,
        skip_pixels: usize::try_from(skip_pixels).ok()?,
        len: usize::try_from(len).ok()?,
    })
}

/// Unpacks a 32x32 stipple (or any 1-bit image) with the unpack pixel store.
/// An image that cannot exist in memory (see [`bitmap_layout`], or one that would
/// run past the end of the address space) is not read: the result is empty.
///
/// # Safety
/// `p` must hold the bitmap the unpack state describes.
pub(crate) unsafe fn unpack_bits(
    p: *const u8,
    w: usize,
    h: usize,
    store: &PixelStore,
) -> Vec<Vec<bool>> {
    let Some(l) = bitmap_layout(w, h, store, isize::MAX as u64) else {
        return Vec::new();
    };
    if p.is_null() || (p as usize).checked_add(l.len).is_none() {
        return Vec::new();
    }
    // SAFETY: the caller's bitmap holds the image the unpack state describes, which
    // is exactly `l.len` bytes from `p` (at most isize::MAX, not wrapping around).
    let bytes = unsafe { std::slice::from_raw_parts(p, l.len) };
    let mut rows = Vec::with_capacity(h);
    for j in 0..h {
        // Every index below is under `l.len`, so none of this arithmetic overflows.
        let row = &bytes[(l.skip_rows + j) * l.row_bytes..];
        rows.push(
            (0..w)
                .map(|i| {
                    let bit = l.skip_pixels + i;
                    let shift = if store.lsb_first {
                        bit % 8
                    } else {
                        7 - bit % 8
                    };
                    row[bit / 8] >> shift & 1 == 1
                })
                .collect(),
        );
    }
    rows
}

/// # Safety
/// `mask` must be null or hold a 32x32 bitmap as the unpack state describes.
#[no_mangle]
pub unsafe extern "C" fn glPolygonStipple(mask: *const GLubyte) {
    let rows = outside("glPolygonStipple", |c| {
        if mask.is_null() {
            return Err(GlError::InvalidValue);
        }
        // SAFETY: forwarded caller contract.
        let bits = unsafe { unpack_bits(mask, 32, 32, &c.unpack) };
        if bits.is_empty() {
            // An unpack state no client memory can satisfy: nothing is read.
            return Ok(None);
        }
        let mut rows = [0u32; 32];
        for (j, r) in bits.iter().enumerate() {
            rows[j] = r
                .iter()
                .enumerate()
                .fold(0u32, |acc, (i, &b)| acc | ((b as u32) << (31 - i)));
        }
        Ok(Some(rows))
    });
    if let Some(rows) = rows {
        command("glPolygonStipple", move |c| {
            c.raster.polygon_stipple = rows;
            Ok(())
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn store(row_length: i32, skip_rows: i32, skip_pixels: i32, alignment: i32) -> PixelStore {
        PixelStore {
            alignment,
            row_length,
            skip_rows,
            skip_pixels,
            swap_bytes: false,
            lsb_first: false,
        }
    }

    #[test]
    fn skips_row_length_and_alignment_select_the_bits() {
        // Rows of 16 pixels padded to 4 bytes; skip 1 row and 3 pixels; read 2x2.
        let mut buf = [0u8; 12];
        buf[4] = 0b0001_0000; // row 1, bit 3 (MSB first)
        buf[8] = 0b0000_1000; // row 2, bit 4
                              // SAFETY: the 12-byte buffer holds the 3 rows of 4 bytes the store describes.
        let bits = unsafe { unpack_bits(buf.as_ptr(), 2, 2, &store(16, 1, 3, 4)) };
        assert_eq!(bits, vec![vec![true, false], vec![false, true]]);
    }

    #[test]
    fn huge_store_values_give_the_exact_extent_without_overflow() {
        let m = i32::MAX;
        let l = bitmap_layout(m as usize, m as usize, &store(m, m, m, 8), u64::MAX).unwrap();
        // Worked independently in u128: rows of ceil(m / 8) = 268435456 bytes (a
        // multiple of 8), last row skip_rows + h - 1, last bit skip_pixels + w - 1.
        let row: u128 = (m as u128).div_ceil(8).div_ceil(8) * 8;
        let len = (2 * m as u128 - 1) * row + (2 * m as u128 - 1) / 8 + 1;
        assert_eq!(row, 268_435_456);
        assert_eq!(l.row_bytes as u128, row);
        assert_eq!(l.len as u128, len);
    }

    #[test]
    fn impossible_layouts_are_rejected() {
        let m = i32::MAX;
        // Negative values (glPixelStorei refuses them, but the state is plain data).
        for s in [
            store(-1, 0, 0, 4),
            store(0, -1, 0, 4),
            store(0, 0, -1, 4),
            store(0, 0, 0, 0),
        ] {
            assert_eq!(bitmap_layout(8, 8, &s, u64::MAX), None, "{s:?}");
        }
        // What a 32-bit address space allows: the same request as above is refused
        // rather than wrapping, and a small one still fits.
        let limit = i32::MAX as u64;
        assert_eq!(bitmap_layout(1, 1, &store(m, m, m, 8), limit), None);
        assert_eq!(
            bitmap_layout(m as usize, 16, &store(0, 0, 0, 1), limit),
            None
        );
        assert!(bitmap_layout(32, 32, &store(0, 0, 0, 4), limit).is_some());
        // Widths and heights past u64 cannot come from GLsizei, but stay safe.
        assert_eq!(
            bitmap_layout(usize::MAX, 8, &store(0, 0, 0, 1), u64::MAX),
            None
        );
    }

    #[test]
    fn an_image_past_the_end_of_the_address_space_is_not_read() {
        // The skips put the first bit 2^59 bytes past a pointer near the top of the
        // address space: such an image cannot exist, so nothing may be dereferenced
        // (the unchecked offset wrapped around and read from an unrelated address).
        let m = i32::MAX;
        let p = (usize::MAX - 64) as *const u8;
        // SAFETY: the layout check refuses this image before any byte is read.
        let bits = unsafe { unpack_bits(p, 32, 32, &store(m, m, m, 8)) };
        assert!(bits.is_empty());
        // SAFETY: a null pointer is refused before any byte is read.
        let bits = unsafe { unpack_bits(std::ptr::null(), 32, 32, &store(0, 0, 0, 4)) };
        assert!(bits.is_empty());
    }
}
