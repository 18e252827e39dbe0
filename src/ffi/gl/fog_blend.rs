//! Fog, alpha test, blending, scissor, stipples and polygon offset
//! (OpenGL 1.5, sections 3.4.2, 3.5.2, 3.5.5, 3.10, 4.1.2, 4.1.4, 4.1.8).

use super::*;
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

/// Unpacks a 32x32 stipple (or any 1-bit image) with the unpack pixel store.
///
/// # Safety
/// `p` must hold the bitmap the unpack state describes.
pub(crate) unsafe fn unpack_bits(
    p: *const u8,
    w: usize,
    h: usize,
    store: &crate::core::context::PixelStore,
) -> Vec<Vec<bool>> {
    let row_pixels = if store.row_length > 0 {
        store.row_length as usize
    } else {
        w
    };
    let row_bytes =
        row_pixels.div_ceil(8).div_ceil(store.alignment as usize) * store.alignment as usize;
    let mut rows = Vec::with_capacity(h);
    for j in 0..h {
        let mut row = Vec::with_capacity(w);
        for i in 0..w {
            let bit = store.skip_pixels as usize + i;
            let at = (store.skip_rows as usize + j) * row_bytes + bit / 8;
            // SAFETY: the caller's bitmap holds h rows of row_bytes.
            let byte = unsafe { *p.add(at) };
            let shift = if store.lsb_first {
                bit % 8
            } else {
                7 - bit % 8
            };
            row.push(byte >> shift & 1 == 1);
        }
        rows.push(row);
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
