//! Pixel storage modes and `glReadPixels` (OpenGL 1.5, sections 3.6.1 and 4.3.2).

use super::*;
use crate::core::context::PixelStore;
use crate::core::rasterpos::visible_span;
use crate::core::GlError;
use crate::ffi::current::outside;

fn set_store(s: &mut PixelStore, pname: GLenum, v: i32) -> Result<(), GlError> {
    match pname {
        GL_PACK_ALIGNMENT | GL_UNPACK_ALIGNMENT => {
            if !matches!(v, 1 | 2 | 4 | 8) {
                return Err(GlError::InvalidValue);
            }
            s.alignment = v;
        }
        _ if v < 0
            && !matches!(
                pname,
                GL_PACK_SWAP_BYTES | GL_PACK_LSB_FIRST | GL_UNPACK_SWAP_BYTES | GL_UNPACK_LSB_FIRST
            ) =>
        {
            return Err(GlError::InvalidValue)
        }
        GL_PACK_ROW_LENGTH | GL_UNPACK_ROW_LENGTH => s.row_length = v,
        GL_PACK_SKIP_ROWS | GL_UNPACK_SKIP_ROWS => s.skip_rows = v,
        GL_PACK_SKIP_PIXELS | GL_UNPACK_SKIP_PIXELS => s.skip_pixels = v,
        GL_PACK_SWAP_BYTES | GL_UNPACK_SWAP_BYTES => s.swap_bytes = v != 0,
        GL_PACK_LSB_FIRST | GL_UNPACK_LSB_FIRST => s.lsb_first = v != 0,
        _ => return Err(GlError::InvalidEnum),
    }
    Ok(())
}

fn is_pack(pname: GLenum) -> bool {
    (GL_PACK_SWAP_BYTES..=GL_PACK_ALIGNMENT).contains(&pname)
}

fn is_unpack(pname: GLenum) -> bool {
    (GL_UNPACK_SWAP_BYTES..=GL_UNPACK_ALIGNMENT).contains(&pname)
}

#[no_mangle]
pub extern "C" fn glPixelStorei(pname: GLenum, param: GLint) {
    outside("glPixelStorei", |c| {
        if is_pack(pname) {
            let mut s = c.pack;
            set_store(&mut s, pname, param)?;
            c.pack = s;
        } else if is_unpack(pname) {
            let mut s = c.unpack;
            set_store(&mut s, pname, param)?;
            c.unpack = s;
        } else {
            return Err(GlError::InvalidEnum);
        }
        Ok(())
    })
}

#[no_mangle]
pub extern "C" fn glPixelStoref(pname: GLenum, param: GLfloat) {
    glPixelStorei(pname, param.round() as GLint)
}

/// Components per pixel of a `glReadPixels` format.
fn components(format: GLenum) -> Option<usize> {
    Some(match format {
        GL_RGBA | GL_BGRA => 4,
        GL_RGB | GL_BGR => 3,
        GL_LUMINANCE_ALPHA => 2,
        GL_RED | GL_GREEN | GL_BLUE | GL_ALPHA | GL_LUMINANCE | GL_DEPTH_COMPONENT => 1,
        _ => return None,
    })
}

fn type_size(ty: GLenum) -> Option<usize> {
    Some(match ty {
        GL_UNSIGNED_BYTE | GL_BYTE => 1,
        GL_UNSIGNED_SHORT | GL_SHORT => 2,
        GL_UNSIGNED_INT | GL_INT | GL_FLOAT => 4,
        _ => return None,
    })
}

/// Writes one component `f` (in [0, 1]) of type `ty` at `dst`.
fn put(dst: &mut [u8], ty: GLenum, f: f64) {
    let f = f.clamp(0.0, 1.0);
    match ty {
        GL_UNSIGNED_BYTE => dst[0] = (f * 255.0).round() as u8,
        GL_BYTE => dst[0] = ((f * 255.0 - 1.0) / 2.0).round() as i8 as u8,
        GL_UNSIGNED_SHORT => {
            dst[..2].copy_from_slice(&((f * 65535.0).round() as u16).to_ne_bytes())
        }
        GL_SHORT => {
            dst[..2].copy_from_slice(&(((f * 65535.0 - 1.0) / 2.0).round() as i16).to_ne_bytes())
        }
        GL_UNSIGNED_INT => {
            dst[..4].copy_from_slice(&((f * 4294967295.0).round() as u32).to_ne_bytes())
        }
        GL_INT => dst[..4]
            .copy_from_slice(&(((f * 4294967295.0 - 1.0) / 2.0).round() as i32).to_ne_bytes()),
        _ => dst[..4].copy_from_slice(&(f as f32).to_ne_bytes()),
    }
}

/// Where `glReadPixels` puts each pixel in the client buffer (section 4.3.2 with
/// the pack state of table 4.5): the first pixel's offset, the stride between
/// rows, the bytes per pixel and the extent of the whole image, all in bytes.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) struct PackLayout {
    pub start: usize,
    pub row_bytes: usize,
    pub group: usize,
    pub total: usize,
}

impl PackLayout {
    /// `ncomp` components of `size` bytes per pixel. `None` when the extent does
    /// not fit the address space (no client buffer can hold it) instead of
    /// overflowing, or when `width` or `height` is not positive.
    pub fn new(
        p: &PixelStore,
        width: i32,
        height: i32,
        ncomp: usize,
        size: usize,
    ) -> Option<PackLayout> {
        let group = ncomp.checked_mul(size)?;
        let row_pixels = if p.row_length > 0 {
            p.row_length
        } else {
            width
        };
        let row = usize::try_from(row_pixels).ok()?.checked_mul(group)?;
        let align = usize::try_from(p.alignment).ok()?.max(1);
        // Components as large as the alignment keep every row aligned (4.3.2).
        let row_bytes = if size >= align {
            row
        } else {
            row.checked_next_multiple_of(align)?
        };
        let start = usize::try_from(p.skip_rows)
            .ok()?
            .checked_mul(row_bytes)?
            .checked_add(usize::try_from(p.skip_pixels).ok()?.checked_mul(group)?)?;
        let last_row = usize::try_from(height).ok()?.checked_sub(1)?;
        let width = usize::try_from(width).ok().filter(|w| *w > 0)?;
        let total = start
            .checked_add(last_row.checked_mul(row_bytes)?)?
            .checked_add(width.checked_mul(group)?)?;
        // A slice may not be longer than isize::MAX bytes.
        (total <= isize::MAX as usize).then_some(PackLayout {
            start,
            row_bytes,
            group,
            total,
        })
    }
}

/// `glReadPixels`.
///
/// # Safety
/// `pixels` must be null or writable for the image the pack state describes.
#[no_mangle]
pub unsafe extern "C" fn glReadPixels(
    x: GLint,
    y: GLint,
    width: GLsizei,
    height: GLsizei,
    format: GLenum,
    ty: GLenum,
    pixels: *mut GLvoid,
) {
    outside("glReadPixels", |c| {
        if width < 0 || height < 0 {
            return Err(GlError::InvalidValue);
        }
        let ncomp = components(format).ok_or(GlError::InvalidEnum)?;
        let size = type_size(ty).ok_or(GlError::InvalidEnum)?;
        if format == GL_DEPTH_COMPONENT && !c.fb.has_depth() {
            return Err(GlError::InvalidOperation);
        }
        if pixels.is_null() {
            return Err(GlError::InvalidValue);
        }
        if width == 0 || height == 0 {
            return Ok(());
        }
        let layout =
            PackLayout::new(&c.pack, width, height, ncomp, size).ok_or(GlError::InvalidValue)?;
        let (start, row_bytes, group) = (layout.start, layout.row_bytes, layout.group);
        // SAFETY: the caller's buffer holds the image described by the pack state
        // (GL's contract for glReadPixels); `layout.total` is exactly that extent.
        let out = unsafe { std::slice::from_raw_parts_mut(pixels as *mut u8, layout.total) };
        let _ = crate::ffi::prefault::for_write(out.as_mut_ptr(), out.len());
        let fb = c.fb.get();
        let dmax = fb.depth_max() as f64;
        // Only the pixels inside the framebuffer, found without x + i or y + j
        // overflowing near i32::MAX.
        let cols = visible_span(x, width as usize, 0, fb.width);
        if cols.is_empty() {
            return Ok(());
        }
        let fx0 = (x as i64 + cols.start as i64) as usize;
        for j in visible_span(y, height as usize, 0, fb.height) {
            let fy = (y as i64 + j as i64) as usize;
            // The row's visible pixels and where they go.
            let first = fy * fb.width as usize + fx0;
            let at = start + j * row_bytes + cols.start * group;
            let dst = &mut out[at..at + cols.len() * group];
            if format == GL_DEPTH_COMPONENT {
                let src = &fb.depth[first..first + cols.len()];
                for (dst, &d) in dst.chunks_exact_mut(group).zip(src) {
                    if ty == GL_UNSIGNED_INT && fb.depth_bits == 32 {
                        dst.copy_from_slice(&d.to_ne_bytes());
                    } else {
                        put(dst, ty, d as f64 / dmax);
                    }
                }
                continue;
            }
            let src = &fb.color[first..first + cols.len()];
            match (ty, format) {
                (GL_UNSIGNED_BYTE, GL_RGBA) => dst.copy_from_slice(src.as_flattened()),
                (GL_UNSIGNED_BYTE, GL_BGRA) => {
                    for (d, p) in dst.chunks_exact_mut(4).zip(src) {
                        d.copy_from_slice(&[p[2], p[1], p[0], p[3]]);
                    }
                }
                (GL_UNSIGNED_BYTE, GL_RGB) => {
                    for (d, p) in dst.chunks_exact_mut(3).zip(src) {
                        d.copy_from_slice(&p[..3]);
                    }
                }
                (GL_UNSIGNED_BYTE, GL_BGR) => {
                    for (d, p) in dst.chunks_exact_mut(3).zip(src) {
                        d.copy_from_slice(&[p[2], p[1], p[0]]);
                    }
                }
                _ => {
                    for (d, p) in dst.chunks_exact_mut(group).zip(src) {
                        write_generic(d, format, ty, *p);
                    }
                }
            }
        }
        Ok(())
    })
}

fn write_generic(dst: &mut [u8], format: GLenum, ty: GLenum, px: [u8; 4]) {
    let f = px.map(|v| v as f64 / 255.0);
    let lum = (f[0] + f[1] + f[2]).min(1.0);
    let vals: &[f64] = match format {
        GL_RGBA => &f,
        GL_BGRA => &[f[2], f[1], f[0], f[3]],
        GL_RGB => &f[..3],
        GL_BGR => &[f[2], f[1], f[0]],
        GL_RED => &f[..1],
        GL_GREEN => &f[1..2],
        GL_BLUE => &f[2..3],
        GL_ALPHA => &f[3..4],
        GL_LUMINANCE => &[lum],
        _ => &[lum, f[3]],
    };
    let size = dst.len() / vals.len();
    for (k, v) in vals.iter().enumerate() {
        put(&mut dst[k * size..(k + 1) * size], ty, *v);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn store(row_length: i32, skip_rows: i32, skip_pixels: i32, alignment: i32) -> PixelStore {
        PixelStore {
            row_length,
            skip_rows,
            skip_pixels,
            alignment,
            ..PixelStore::default()
        }
    }

    #[test]
    fn pack_layout_follows_the_pack_state() {
        let l = PackLayout::new(&store(0, 0, 0, 4), 3, 2, 3, 1).unwrap();
        // RGB bytes: 9-byte rows padded to 12.
        assert_eq!((l.start, l.row_bytes, l.group, l.total), (0, 12, 3, 21));
        let l = PackLayout::new(&store(5, 2, 1, 1), 3, 2, 4, 1).unwrap();
        assert_eq!((l.start, l.row_bytes, l.total), (44, 20, 44 + 20 + 12));
        // Float components are as large as an alignment of 4: no padding.
        let l = PackLayout::new(&store(0, 0, 0, 4), 3, 1, 1, 4).unwrap();
        assert_eq!(l.row_bytes, 12);
    }

    #[test]
    fn pack_layout_refuses_extents_beyond_the_address_space() {
        let max = i32::MAX;
        // Each of these overflows usize (or isize) arithmetic somewhere.
        assert_eq!(PackLayout::new(&store(0, 0, 0, 4), max, max, 4, 4), None);
        assert_eq!(PackLayout::new(&store(max, max, 0, 8), 1, 1, 4, 1), None);
        assert_eq!(
            PackLayout::new(&store(max, max, max, 8), 1, max, 4, 4),
            None
        );
        assert_eq!(PackLayout::new(&store(0, 0, 0, 4), 0, 4, 4, 1), None);
        // Large but representable: fine.
        let l = PackLayout::new(&store(0, 0, 0, 4), max, 1, 4, 1).unwrap();
        assert_eq!(l.total, max as usize * 4);
    }
}
