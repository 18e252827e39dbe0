//! State queries: `glGetBooleanv`, `glGetIntegerv`, `glGetFloatv`, `glGetDoublev`
//! (OpenGL 1.5, section 6.1.2 and the state tables of 6.2), with the spec's type
//! conversions: colours and normals to integers by table 2.9's inverse, other
//! floats rounded, anything non-zero is `GL_TRUE`.

use super::light::color_to_int;
use super::raster::{MAX_LINE_WIDTH, MAX_POINT_SIZE};
use super::*;
use crate::core::context::{MatrixMode, MAX_VIEWPORT_DIM};
use crate::core::types::{FrontFace, ShadeModel};
use crate::core::{Context, GlError};
use crate::ffi::current::outside;
use glam::Mat4;

/// How a queried value converts to the other types.
#[derive(Clone, Copy, PartialEq)]
enum Kind {
    /// Plain number or enum.
    Number,
    /// A colour (or normal) in [0, 1] / [-1, 1]: integers use table 2.9.
    Color,
    Bool,
}

struct Values {
    v: [f64; 16],
    n: usize,
    kind: Kind,
}

impl Values {
    fn new(kind: Kind, vals: &[f64]) -> Self {
        let mut v = [0.0; 16];
        v[..vals.len()].copy_from_slice(vals);
        Values {
            v,
            n: vals.len(),
            kind,
        }
    }
    fn num(vals: &[f64]) -> Self {
        Self::new(Kind::Number, vals)
    }
    fn int(v: i64) -> Self {
        Self::num(&[v as f64])
    }
    fn boolean(b: bool) -> Self {
        Self::new(Kind::Bool, &[b as i32 as f64])
    }
    fn color(c: glam::Vec4) -> Self {
        Self::new(Kind::Color, &c.to_array().map(|x| x as f64))
    }
    fn matrix(m: &Mat4) -> Self {
        Self::num(&m.to_cols_array().map(|x| x as f64))
    }
}

fn query(c: &Context, pname: GLenum) -> Result<Values, GlError> {
    let fb = &c.fb;
    let vp = &c.viewport;
    let l = c.lighting();
    Ok(match pname {
        GL_MATRIX_MODE => Values::int(match c.matrix_mode {
            MatrixMode::Modelview => GL_MODELVIEW,
            MatrixMode::Projection => GL_PROJECTION,
            MatrixMode::Texture => GL_TEXTURE,
        } as i64),
        GL_MODELVIEW_MATRIX => Values::matrix(c.modelview.top()),
        GL_PROJECTION_MATRIX => Values::matrix(c.projection.top()),
        GL_TEXTURE_MATRIX => Values::matrix(c.texture.top()),
        GL_MODELVIEW_STACK_DEPTH => Values::int(c.modelview.depth() as i64),
        GL_PROJECTION_STACK_DEPTH => Values::int(c.projection.depth() as i64),
        GL_TEXTURE_STACK_DEPTH => Values::int(c.texture.depth() as i64),
        GL_MAX_MODELVIEW_STACK_DEPTH => Values::int(c.modelview.max_depth() as i64),
        GL_MAX_PROJECTION_STACK_DEPTH => Values::int(c.projection.max_depth() as i64),
        GL_MAX_TEXTURE_STACK_DEPTH => Values::int(c.texture.max_depth() as i64),
        GL_VIEWPORT => Values::num(&[vp.x as f64, vp.y as f64, vp.width as f64, vp.height as f64]),
        GL_DEPTH_RANGE => Values::new(Kind::Color, &[vp.near as f64, vp.far as f64]),
        GL_MAX_VIEWPORT_DIMS => Values::num(&[MAX_VIEWPORT_DIM as f64, MAX_VIEWPORT_DIM as f64]),
        GL_MAX_LIGHTS => Values::int(8),
        GL_MAX_CLIP_PLANES => Values::int(6),
        GL_MAX_TEXTURE_SIZE => Values::int(2048),
        GL_MAX_ELEMENTS_VERTICES | GL_MAX_ELEMENTS_INDICES => Values::int(1 << 20),
        GL_SUBPIXEL_BITS => Values::int(8),
        0x8068 => Values::int(c.textures.binding(crate::core::texture::Target::Tex1D) as i64),
        0x8069 => Values::int(c.textures.binding(crate::core::texture::Target::Tex2D) as i64),
        0x0B61 => Values::num(&[c.fragment.fog.index as f64]),
        0x0B62 => Values::num(&[c.fragment.fog.density as f64]),
        0x0B63 => Values::num(&[c.fragment.fog.start as f64]),
        0x0B64 => Values::num(&[c.fragment.fog.end as f64]),
        0x0B65 => Values::int(c.fragment.fog.mode.to_gl() as i64),
        0x0B66 => Values::color(c.fragment.fog.color),
        0x0BC1 => Values::int(c.fragment.alpha_func.to_gl() as i64),
        0x0BC2 => Values::new(Kind::Color, &[c.fragment.alpha_ref as f64]),
        0x0BE0 => Values::int(c.fragment.blend_dst.to_gl() as i64),
        0x0BE1 => Values::int(c.fragment.blend_src.to_gl() as i64),
        0x8009 => Values::int(c.fragment.blend_equation.to_gl() as i64),
        0x8005 => Values::color(c.fragment.blend_color),
        0x0C10 => Values::num(&c.fragment.scissor.map(|v| v as f64)),
        0x0B25 => Values::int(c.raster.line_stipple.1 as i64),
        0x0B26 => Values::int(c.raster.line_stipple.0 as i64),
        0x8038 => Values::num(&[c.raster.offset_factor as f64]),
        0x2A00 => Values::num(&[c.raster.offset_units as f64]),
        0x0D35 => Values::int(crate::core::attrib::MAX_ATTRIB_STACK_DEPTH as i64),
        0x0BB0 => Values::int(c.attrib_stack_depth() as i64),
        0x0B07 => Values::num(&[
            c.raster_pos.win.x as f64,
            c.raster_pos.win.y as f64,
            c.raster_pos.win.z as f64,
            1.0,
        ]),
        0x0B04 => Values::color(c.raster_pos.color),
        0x0B08 => Values::boolean(c.raster_pos.valid),
        0x0B30 /* GL_LIST_MODE */ => Values::int(c.list_mode_gl() as i64),
        0x0B31 /* GL_MAX_LIST_NESTING */ => Values::int(crate::core::dlist::MAX_LIST_NESTING as i64),
        0x0B32 /* GL_LIST_BASE */ => Values::int(c.lists.base as i64),
        0x0B33 /* GL_LIST_INDEX */ => Values::int(c.list_index() as i64),
        GL_CURRENT_COLOR => Values::color(c.current.color),
        GL_CURRENT_NORMAL => {
            Values::new(Kind::Color, &c.current.normal.to_array().map(|x| x as f64))
        }
        GL_CURRENT_TEXTURE_COORDS => Values::num(&c.current.texcoord.to_array().map(|x| x as f64)),
        GL_EDGE_FLAG => Values::boolean(c.current.edge_flag),
        GL_SHADE_MODEL => Values::int(if c.raster.shade_model == ShadeModel::Flat {
            GL_FLAT
        } else {
            GL_SMOOTH
        } as i64),
        GL_COLOR_MATERIAL_FACE => Values::int(face_to_gl(l.color_material.face) as i64),
        GL_COLOR_MATERIAL_PARAMETER => Values::int(l.color_material.mode.to_gl() as i64),
        GL_LIGHT_MODEL_AMBIENT => Values::color(l.model.ambient),
        GL_LIGHT_MODEL_LOCAL_VIEWER => Values::boolean(l.model.local_viewer),
        GL_LIGHT_MODEL_TWO_SIDE => Values::boolean(l.model.two_side),
        GL_LIGHT_MODEL_COLOR_CONTROL => Values::int(if l.model.separate_specular {
            GL_SEPARATE_SPECULAR_COLOR
        } else {
            GL_SINGLE_COLOR
        } as i64),
        GL_CULL_FACE_MODE => Values::int(face_to_gl(c.raster.cull_face) as i64),
        GL_FRONT_FACE => Values::int(if c.raster.front_face == FrontFace::Ccw {
            GL_CCW
        } else {
            GL_CW
        } as i64),
        GL_POLYGON_MODE => Values::num(&[
            c.raster.polygon_mode_front.to_gl() as f64,
            c.raster.polygon_mode_back.to_gl() as f64,
        ]),
        GL_POINT_SIZE => Values::num(&[c.raster.point_size as f64]),
        GL_LINE_WIDTH => Values::num(&[c.raster.line_width as f64]),
        GL_POINT_SIZE_RANGE | GL_ALIASED_POINT_SIZE_RANGE => {
            Values::num(&[1.0, MAX_POINT_SIZE as f64])
        }
        GL_LINE_WIDTH_RANGE | GL_ALIASED_LINE_WIDTH_RANGE => {
            Values::num(&[1.0, MAX_LINE_WIDTH as f64])
        }
        GL_POINT_SIZE_GRANULARITY | GL_LINE_WIDTH_GRANULARITY => Values::num(&[0.125]),
        GL_DEPTH_FUNC => Values::int(c.fragment.depth_func.to_gl() as i64),
        GL_DEPTH_WRITEMASK => Values::boolean(c.fragment.depth_mask),
        GL_DEPTH_CLEAR_VALUE => Values::new(Kind::Color, &[c.fragment.clear_depth as f64]),
        GL_COLOR_CLEAR_VALUE => Values::color(c.fragment.clear_color),
        GL_COLOR_WRITEMASK => {
            let m = c.fragment.color_mask;
            Values::new(Kind::Bool, &m.map(|b| b as i32 as f64))
        }
        GL_RED_BITS | GL_GREEN_BITS | GL_BLUE_BITS | GL_ALPHA_BITS => Values::int(8),
        GL_DEPTH_BITS => Values::int(fb.depth_bits() as i64),
        GL_INDEX_BITS => Values::int(0),
        GL_RGBA_MODE => Values::boolean(true),
        GL_INDEX_MODE | GL_DOUBLEBUFFER | GL_STEREO => Values::boolean(false),
        GL_PACK_ALIGNMENT => Values::int(c.pack.alignment as i64),
        GL_PACK_ROW_LENGTH => Values::int(c.pack.row_length as i64),
        GL_PACK_SKIP_ROWS => Values::int(c.pack.skip_rows as i64),
        GL_PACK_SKIP_PIXELS => Values::int(c.pack.skip_pixels as i64),
        GL_PACK_SWAP_BYTES => Values::boolean(c.pack.swap_bytes),
        GL_PACK_LSB_FIRST => Values::boolean(c.pack.lsb_first),
        GL_UNPACK_ALIGNMENT => Values::int(c.unpack.alignment as i64),
        GL_UNPACK_ROW_LENGTH => Values::int(c.unpack.row_length as i64),
        GL_UNPACK_SKIP_ROWS => Values::int(c.unpack.skip_rows as i64),
        GL_UNPACK_SKIP_PIXELS => Values::int(c.unpack.skip_pixels as i64),
        GL_UNPACK_SWAP_BYTES => Values::boolean(c.unpack.swap_bytes),
        GL_UNPACK_LSB_FIRST => Values::boolean(c.unpack.lsb_first),
        GL_PERSPECTIVE_CORRECTION_HINT
        | GL_POINT_SMOOTH_HINT
        | GL_LINE_SMOOTH_HINT
        | GL_POLYGON_SMOOTH_HINT
        | GL_FOG_HINT
        | GL_GENERATE_MIPMAP_HINT => Values::int(c.hint(pname) as i64),
        _ => match cap_from_gl(pname) {
            Some(cap) => Values::boolean(c.is_enabled(cap)),
            None => return Err(GlError::InvalidEnum),
        },
    })
}

/// Context-level values that live outside the core (stencil/accum bits of the OSMesa context).
fn query_os(name: &str, pname: GLenum) -> Option<Values> {
    crate::ffi::current::with_os(name, |os| {
        Ok(match pname {
            GL_STENCIL_BITS => Some(Values::int(os.stencil_bits as i64)),
            c if super::arrays::ClientArrays::default().get(c).is_some() => {
                Some(Values::boolean(os.arrays.get(c).is_some_and(|a| a.enabled)))
            }
            0x807A => Some(Values::int(os.arrays.vertex.size as i64)),
            0x807B => Some(Values::int(os.arrays.vertex.ty as i64)),
            0x807C => Some(Values::int(os.arrays.vertex.stride as i64)),
            0x807E => Some(Values::int(os.arrays.normal.ty as i64)),
            0x807F => Some(Values::int(os.arrays.normal.stride as i64)),
            0x8081 => Some(Values::int(os.arrays.color.size as i64)),
            0x8082 => Some(Values::int(os.arrays.color.ty as i64)),
            0x8083 => Some(Values::int(os.arrays.color.stride as i64)),
            0x8088 => Some(Values::int(os.arrays.texcoord.size as i64)),
            0x8089 => Some(Values::int(os.arrays.texcoord.ty as i64)),
            0x808A => Some(Values::int(os.arrays.texcoord.stride as i64)),
            0x808C => Some(Values::int(os.arrays.edge_flag.stride as i64)),
            0x0BB1 => Some(Values::int(os.client_stack.len() as i64)),
            0x0D3B => Some(Values::int(
                super::arrays::MAX_CLIENT_ATTRIB_STACK_DEPTH as i64,
            )),
            GL_ACCUM_RED_BITS | GL_ACCUM_GREEN_BITS | GL_ACCUM_BLUE_BITS | GL_ACCUM_ALPHA_BITS => {
                Some(Values::int(os.accum_bits as i64))
            }
            _ => None,
        })
    })
}

fn get(name: &str, pname: GLenum, null: bool) -> Option<Values> {
    if let Some(v) = query_os(name, pname) {
        return (!null).then_some(v);
    }
    outside(name, |c| {
        let v = query(c, pname)?;
        if null {
            return Err(GlError::InvalidValue);
        }
        Ok(Some(v))
    })
}

/// # Safety
/// `params` must be null or writable for the values `pname` returns.
#[no_mangle]
pub unsafe extern "C" fn glGetDoublev(pname: GLenum, params: *mut GLdouble) {
    if let Some(v) = get("glGetDoublev", pname, params.is_null()) {
        for k in 0..v.n {
            // SAFETY: params is writable for v.n values per the caller's contract.
            unsafe { params.add(k).write_unaligned(v.v[k]) };
        }
    }
}

/// # Safety
/// `params` must be null or writable for the values `pname` returns.
#[no_mangle]
pub unsafe extern "C" fn glGetFloatv(pname: GLenum, params: *mut GLfloat) {
    if let Some(v) = get("glGetFloatv", pname, params.is_null()) {
        for k in 0..v.n {
            // SAFETY: params is writable for v.n values per the caller's contract.
            unsafe { params.add(k).write_unaligned(v.v[k] as f32) };
        }
    }
}

/// # Safety
/// `params` must be null or writable for the values `pname` returns.
#[no_mangle]
pub unsafe extern "C" fn glGetIntegerv(pname: GLenum, params: *mut GLint) {
    if let Some(v) = get("glGetIntegerv", pname, params.is_null()) {
        for k in 0..v.n {
            let i = match v.kind {
                Kind::Color => color_to_int(v.v[k] as f32),
                _ => v.v[k].round().clamp(i32::MIN as f64, i32::MAX as f64) as GLint,
            };
            // SAFETY: params is writable for v.n values per the caller's contract.
            unsafe { params.add(k).write_unaligned(i) };
        }
    }
}

/// # Safety
/// `params` must be null or writable for the values `pname` returns.
#[no_mangle]
pub unsafe extern "C" fn glGetBooleanv(pname: GLenum, params: *mut GLboolean) {
    if let Some(v) = get("glGetBooleanv", pname, params.is_null()) {
        for k in 0..v.n {
            // SAFETY: params is writable for v.n values per the caller's contract.
            unsafe { params.add(k).write_unaligned((v.v[k] != 0.0) as GLboolean) };
        }
    }
}
