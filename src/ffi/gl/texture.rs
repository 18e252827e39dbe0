//! Texturing entry points (OpenGL 1.5, sections 2.11.4 and 3.8, and the queries
//! of 6.1.3 - 6.1.4): texture objects, images, parameters, environment and
//! coordinate generation; also GLU's `gluBuild2DMipmaps`, which only needs this
//! module's internals.
//!
//! Commands that change state are compiled into display lists (`glTexImage*`
//! reads the client's pixels at compile time, as section 5.4 requires);
//! `glGenTextures`, `glDeleteTextures`, `glIsTexture`, `glAreTexturesResident`,
//! proxy-target `glTexImage*` and the queries execute immediately.
//!
//! Not implemented: `GL_COLOR_INDEX` pixel data (`GL_INVALID_ENUM`), depth textures,
//! `GL_COMBINE` (`GL_INVALID_ENUM`), 3D and cube-map textures (`GL_INVALID_ENUM`).

use super::*;
use crate::core::context::PixelStore;
use crate::core::texture::format::{client_layout, unpack, ClientLayout, Packed};
use crate::core::texture::{
    self, mipmap, BaseFormat, ClientImage, EnvMode, Filter, GenMode, MinFilter, PixelFormat,
    PixelType, Pixels, Target, TexFormat, TexParam, Wrap, MAX_LEVELS,
};
use crate::core::{Context, GlError};
use crate::ffi::current::{command, outside, with_os};
use glam::Vec4;

// ---- enums (gl.h) ----
const GL_TEXTURE_ENV: u32 = 0x2300;
const GL_TEXTURE_ENV_MODE: u32 = 0x2200;
const GL_TEXTURE_ENV_COLOR: u32 = 0x2201;
const GL_TEXTURE_FILTER_CONTROL: u32 = 0x8500;
const GL_TEXTURE_LOD_BIAS: u32 = 0x8501;
const GL_MODULATE: u32 = 0x2100;
const GL_DECAL: u32 = 0x2101;
const GL_REPLACE: u32 = 0x1E01;
const GL_ADD: u32 = 0x0104;
const GL_TEXTURE_MAG_FILTER: u32 = 0x2800;
const GL_TEXTURE_MIN_FILTER: u32 = 0x2801;
const GL_TEXTURE_WRAP_S: u32 = 0x2802;
const GL_TEXTURE_WRAP_T: u32 = 0x2803;
const GL_TEXTURE_WRAP_R: u32 = 0x8072;
const GL_TEXTURE_BORDER_COLOR: u32 = 0x1004;
const GL_TEXTURE_PRIORITY: u32 = 0x8066;
const GL_TEXTURE_RESIDENT: u32 = 0x8067;
const GL_TEXTURE_MIN_LOD: u32 = 0x813A;
const GL_TEXTURE_MAX_LOD: u32 = 0x813B;
const GL_TEXTURE_BASE_LEVEL: u32 = 0x813C;
const GL_TEXTURE_MAX_LEVEL: u32 = 0x813D;
const GL_GENERATE_MIPMAP: u32 = 0x8191;
const GL_NEAREST: u32 = 0x2600;
const GL_LINEAR: u32 = 0x2601;
const GL_NEAREST_MIPMAP_NEAREST: u32 = 0x2700;
const GL_LINEAR_MIPMAP_NEAREST: u32 = 0x2701;
const GL_NEAREST_MIPMAP_LINEAR: u32 = 0x2702;
const GL_LINEAR_MIPMAP_LINEAR: u32 = 0x2703;
const GL_CLAMP: u32 = 0x2900;
const GL_REPEAT: u32 = 0x2901;
const GL_CLAMP_TO_BORDER: u32 = 0x812D;
const GL_CLAMP_TO_EDGE: u32 = 0x812F;
const GL_MIRRORED_REPEAT: u32 = 0x8370;
const GL_TEXTURE_WIDTH: u32 = 0x1000;
const GL_TEXTURE_HEIGHT: u32 = 0x1001;
const GL_TEXTURE_INTERNAL_FORMAT: u32 = 0x1003;
const GL_TEXTURE_BORDER: u32 = 0x1005;
const GL_TEXTURE_RED_SIZE: u32 = 0x805C;
const GL_TEXTURE_GREEN_SIZE: u32 = 0x805D;
const GL_TEXTURE_BLUE_SIZE: u32 = 0x805E;
const GL_TEXTURE_ALPHA_SIZE: u32 = 0x805F;
const GL_TEXTURE_LUMINANCE_SIZE: u32 = 0x8060;
const GL_TEXTURE_INTENSITY_SIZE: u32 = 0x8061;
const GL_TEXTURE_DEPTH: u32 = 0x8071;
const GL_PROXY_TEXTURE_1D: u32 = 0x8063;
const GL_PROXY_TEXTURE_2D: u32 = 0x8064;
const GL_S: u32 = 0x2000;
const GL_Q: u32 = 0x2003;
const GL_TEXTURE_GEN_MODE: u32 = 0x2500;
const GL_OBJECT_PLANE: u32 = 0x2501;
const GL_EYE_PLANE: u32 = 0x2502;
const GL_EYE_LINEAR: u32 = 0x2400;
const GL_OBJECT_LINEAR: u32 = 0x2401;
const GL_SPHERE_MAP: u32 = 0x2402;
const GL_NORMAL_MAP: u32 = 0x8511;
const GL_REFLECTION_MAP: u32 = 0x8512;
const GL_INTENSITY: u32 = 0x8049;
const GL_COLOR_INDEX: u32 = 0x1900;
const GL_STENCIL_INDEX: u32 = 0x1901;
const GL_BITMAP: u32 = 0x1A00;

// GLU error codes (glu.h).
const GLU_INVALID_ENUM: GLint = 100900;
const GLU_INVALID_VALUE: GLint = 100901;
const GLU_INVALID_OPERATION: GLint = 100904;

// ---- decoding ----

/// `GL_TEXTURE_1D` / `GL_TEXTURE_2D`.
fn target_of(t: GLenum) -> Result<Target, GlError> {
    match t {
        GL_TEXTURE_1D => Ok(Target::Tex1D),
        GL_TEXTURE_2D => Ok(Target::Tex2D),
        _ => Err(GlError::InvalidEnum),
    }
}

/// The target of a `glTexImage{dims}D` call and whether it is the proxy.
fn image_target(t: GLenum, dims: usize) -> Result<(Target, bool), GlError> {
    match (t, dims) {
        (GL_TEXTURE_1D, 1) => Ok((Target::Tex1D, false)),
        (GL_PROXY_TEXTURE_1D, 1) => Ok((Target::Tex1D, true)),
        (GL_TEXTURE_2D, 2) => Ok((Target::Tex2D, false)),
        (GL_PROXY_TEXTURE_2D, 2) => Ok((Target::Tex2D, true)),
        _ => Err(GlError::InvalidEnum),
    }
}

/// The internal formats of table 3.16 with the precision Mesa 22.3 (llvmpipe) stores them at.
fn internal_format(v: GLint) -> Option<TexFormat> {
    use BaseFormat::*;
    let (base, bits): (BaseFormat, [u8; 4]) = match v as u32 {
        1 | GL_LUMINANCE => (Luminance, [8, 0, 0, 0]),
        2 | GL_LUMINANCE_ALPHA => (LuminanceAlpha, [8, 0, 0, 8]),
        3 | GL_RGB => (Rgb, [8, 8, 8, 0]),
        4 | GL_RGBA => (Rgba, [8; 4]),
        GL_ALPHA => (Alpha, [0, 0, 0, 8]),
        GL_INTENSITY => (Intensity, [8, 0, 0, 0]),
        0x803B | 0x803C => (Alpha, [0, 0, 0, 8]), // ALPHA4, ALPHA8
        0x803D | 0x803E => (Alpha, [0, 0, 0, 16]), // ALPHA12, ALPHA16
        0x803F | 0x8040 => (Luminance, [8, 0, 0, 0]), // LUMINANCE4, 8
        0x8041 | 0x8042 => (Luminance, [16, 0, 0, 0]), // LUMINANCE12, 16
        0x8043 => (LuminanceAlpha, [4, 0, 0, 4]), // LUMINANCE4_ALPHA4
        0x8044 | 0x8045 => (LuminanceAlpha, [8, 0, 0, 8]), // LUMINANCE6_ALPHA2, 8_ALPHA8
        0x8046..=0x8048 => (LuminanceAlpha, [16, 0, 0, 16]), // L12A4, L12A12, L16A16
        0x804A | 0x804B => (Intensity, [8, 0, 0, 0]), // INTENSITY4, 8
        0x804C | 0x804D => (Intensity, [16, 0, 0, 0]), // INTENSITY12, 16
        0x2A10 => (Rgb, [3, 3, 2, 0]),            // R3_G3_B2
        0x804F => (Rgb, [4, 4, 4, 0]),            // RGB4
        0x8050 => (Rgb, [5, 5, 5, 0]),            // RGB5
        0x8051 => (Rgb, [8, 8, 8, 0]),            // RGB8
        0x8052 => (Rgb, [10, 10, 10, 0]),         // RGB10
        0x8053 | 0x8054 => (Rgb, [16, 16, 16, 0]), // RGB12, RGB16
        0x8055 | 0x8056 => (Rgba, [4; 4]),        // RGBA2, RGBA4
        0x8057 => (Rgba, [5, 5, 5, 1]),           // RGB5_A1
        0x8058 => (Rgba, [8; 4]),                 // RGBA8
        0x8059 => (Rgba, [10, 10, 10, 2]),        // RGB10_A2
        0x805A | 0x805B => (Rgba, [16; 4]),       // RGBA12, RGBA16
        _ => return None,
    };
    Some(TexFormat::new(base, bits, v))
}

fn pixel_format(f: GLenum) -> Result<PixelFormat, GlError> {
    Ok(match f {
        GL_RED => PixelFormat::Red,
        GL_GREEN => PixelFormat::Green,
        GL_BLUE => PixelFormat::Blue,
        GL_ALPHA => PixelFormat::Alpha,
        GL_RGB => PixelFormat::Rgb,
        GL_RGBA => PixelFormat::Rgba,
        GL_BGR => PixelFormat::Bgr,
        GL_BGRA => PixelFormat::Bgra,
        GL_LUMINANCE => PixelFormat::Luminance,
        GL_LUMINANCE_ALPHA => PixelFormat::LuminanceAlpha,
        // Valid formats this implementation cannot take texture data in.
        GL_DEPTH_COMPONENT => return Err(GlError::InvalidOperation),
        _ => return Err(GlError::InvalidEnum),
    })
}

fn packed(bytes: u8, fields: [u8; 4], components: u8, rev: bool) -> PixelType {
    PixelType::Packed(Packed {
        bytes,
        fields,
        components,
        rev,
    })
}

/// Component types of table 3.5; packed types must match the format's component count
/// (`GL_INVALID_OPERATION` otherwise).
fn pixel_type(t: GLenum, format: PixelFormat) -> Result<PixelType, GlError> {
    let ty = match t {
        GL_UNSIGNED_BYTE => PixelType::U8,
        GL_BYTE => PixelType::I8,
        GL_UNSIGNED_SHORT => PixelType::U16,
        GL_SHORT => PixelType::I16,
        GL_UNSIGNED_INT => PixelType::U32,
        GL_INT => PixelType::I32,
        GL_FLOAT => PixelType::F32,
        0x8032 => packed(1, [3, 3, 2, 0], 3, false), // UNSIGNED_BYTE_3_3_2
        0x8362 => packed(1, [2, 3, 3, 0], 3, true),  // UNSIGNED_BYTE_2_3_3_REV
        0x8363 => packed(2, [5, 6, 5, 0], 3, false), // UNSIGNED_SHORT_5_6_5
        0x8364 => packed(2, [5, 6, 5, 0], 3, true),  // UNSIGNED_SHORT_5_6_5_REV
        0x8033 => packed(2, [4; 4], 4, false),       // UNSIGNED_SHORT_4_4_4_4
        0x8365 => packed(2, [4; 4], 4, true),        // UNSIGNED_SHORT_4_4_4_4_REV
        0x8034 => packed(2, [5, 5, 5, 1], 4, false), // UNSIGNED_SHORT_5_5_5_1
        0x8366 => packed(2, [1, 5, 5, 5], 4, true),  // UNSIGNED_SHORT_1_5_5_5_REV
        0x8035 => packed(4, [8; 4], 4, false),       // UNSIGNED_INT_8_8_8_8
        0x8367 => packed(4, [8; 4], 4, true),        // UNSIGNED_INT_8_8_8_8_REV
        0x8036 => packed(4, [10, 10, 10, 2], 4, false), // UNSIGNED_INT_10_10_10_2
        0x8368 => packed(4, [2, 10, 10, 10], 4, true), // UNSIGNED_INT_2_10_10_10_REV
        _ => return Err(GlError::InvalidEnum),
    };
    if let PixelType::Packed(p) = ty {
        let ok = match p.components {
            3 => format == PixelFormat::Rgb,
            _ => matches!(format, PixelFormat::Rgba | PixelFormat::Bgra),
        };
        if !ok {
            return Err(GlError::InvalidOperation);
        }
    }
    Ok(ty)
}

/// [`pixel_type`] lists field widths as the type's name does (most significant
/// first); `_REV` types hold the first component in the least significant bits,
/// so their widths in component order are the name's reversed.
fn fix_rev(ty: PixelType) -> PixelType {
    match ty {
        PixelType::Packed(mut p) if p.rev => {
            let n = p.components as usize;
            p.fields[..n].reverse();
            PixelType::Packed(p)
        }
        t => t,
    }
}

/// The client memory of an image at `pixels`, or `GL_INVALID_VALUE` when the
/// image the arguments and pixel-store state describe cannot exist in memory
/// (its layout overflows, or it would run past the end of the address space).
fn client_bytes(
    pixels: *const GLvoid,
    width: usize,
    height: usize,
    format: PixelFormat,
    ty: PixelType,
    store: &PixelStore,
) -> Result<ClientLayout, GlError> {
    let l = client_layout(width, height, format, ty, store).ok_or(GlError::InvalidValue)?;
    (pixels as usize)
        .checked_add(l.len)
        .map(|_| l)
        .ok_or(GlError::InvalidValue)
}

/// Reads and converts a client image.
///
/// # Safety
/// `pixels` must be non-null and hold the image `store` describes.
unsafe fn read_image(
    pixels: *const GLvoid,
    width: usize,
    height: usize,
    format: PixelFormat,
    ty: PixelType,
    store: &PixelStore,
) -> Result<ClientImage, GlError> {
    let l = client_bytes(pixels, width, height, format, ty, store)?;
    // SAFETY: GL's contract: the client buffer holds the image described by the
    // unpack state, which is exactly `l.len` bytes from `pixels`.
    let src = unsafe { std::slice::from_raw_parts(pixels as *const u8, l.len) };
    Ok(unpack(src, width, height, format, ty, store))
}

/// Decoded `glTexImage` arguments.
struct ImageArgs {
    target: Target,
    level: usize,
    format: TexFormat,
    border: usize,
}

/// `glTexImage1D` / `glTexImage2D`.
///
/// # Safety
/// `pixels` must be null or hold the image the arguments and unpack state describe.
#[allow(clippy::too_many_arguments)]
unsafe fn tex_image(
    name: &'static str,
    dims: usize,
    target: GLenum,
    level: GLint,
    internalformat: GLint,
    width: GLsizei,
    height: GLsizei,
    border: GLint,
    format: GLenum,
    ty: GLenum,
    pixels: *const GLvoid,
) {
    with_os(name, |os| {
        if os.gl.in_begin_end() {
            return Err(GlError::InvalidOperation);
        }
        let (t, proxy) = match image_target(target, dims) {
            Ok(v) => v,
            Err(e) => return os.gl.submit(move |_| Err(e)),
        };
        let decoded = (|| {
            if level < 0 || level as usize >= MAX_LEVELS {
                return Err(GlError::InvalidValue);
            }
            if width < 0 || height < 0 || !(0..=1).contains(&border) {
                return Err(GlError::InvalidValue);
            }
            let pf = pixel_format(format)?;
            let pt = fix_rev(pixel_type(ty, pf)?);
            let tf = internal_format(internalformat).ok_or(GlError::InvalidValue)?;
            Ok((pf, pt, tf))
        })();
        if proxy {
            let (_, _, tf) = decoded?;
            let ok = texture::check_image_size(t, level, width, height, border).is_ok();
            let inner = |v: i32| (v - 2 * border).max(0) as usize;
            let h = if t == Target::Tex1D { 1 } else { inner(height) };
            os.gl
                .textures
                .proxy_image(t, level as usize, tf, inner(width), h, ok);
            return Ok(());
        }
        let decoded = decoded.and_then(|(pf, pt, tf)| {
            texture::check_image_size(t, level, width, height, border)?;
            let (w, h) = (width as usize, height as usize);
            let img = if pixels.is_null() {
                ClientImage::zeroed(w, h)
            } else {
                // SAFETY: forwarded caller contract.
                unsafe { read_image(pixels, w, h, pf, pt, &os.gl.unpack) }?
            };
            Ok((
                ImageArgs {
                    target: t,
                    level: level as usize,
                    format: tf,
                    border: border as usize,
                },
                img,
            ))
        });
        os.gl.submit(move |c| {
            let (a, img) = decoded.as_ref().map_err(|e| *e)?;
            c.textures
                .tex_image(a.target, a.level, a.format, a.border, img);
            Ok(())
        })
    })
}

/// # Safety
/// `pixels` must be null or hold the image the arguments and unpack state describe.
#[no_mangle]
#[allow(clippy::too_many_arguments)]
pub unsafe extern "C" fn glTexImage2D(
    target: GLenum,
    level: GLint,
    internalformat: GLint,
    width: GLsizei,
    height: GLsizei,
    border: GLint,
    format: GLenum,
    ty: GLenum,
    pixels: *const GLvoid,
) {
    // SAFETY: forwarded caller contract.
    unsafe {
        tex_image(
            "glTexImage2D",
            2,
            target,
            level,
            internalformat,
            width,
            height,
            border,
            format,
            ty,
            pixels,
        )
    }
}

/// # Safety
/// `pixels` must be null or hold the image the arguments and unpack state describe.
#[no_mangle]
#[allow(clippy::too_many_arguments)]
pub unsafe extern "C" fn glTexImage1D(
    target: GLenum,
    level: GLint,
    internalformat: GLint,
    width: GLsizei,
    border: GLint,
    format: GLenum,
    ty: GLenum,
    pixels: *const GLvoid,
) {
    // SAFETY: forwarded caller contract.
    unsafe {
        tex_image(
            "glTexImage1D",
            1,
            target,
            level,
            internalformat,
            width,
            1,
            border,
            format,
            ty,
            pixels,
        )
    }
}

/// `glTexSubImage1D` / `glTexSubImage2D`.
///
/// # Safety
/// `pixels` must be null or hold the image the arguments and unpack state describe.
#[allow(clippy::too_many_arguments)]
unsafe fn tex_sub_image(
    name: &'static str,
    dims: usize,
    target: GLenum,
    level: GLint,
    xoffset: GLint,
    yoffset: GLint,
    width: GLsizei,
    height: GLsizei,
    format: GLenum,
    ty: GLenum,
    pixels: *const GLvoid,
) {
    with_os(name, |os| {
        if os.gl.in_begin_end() {
            return Err(GlError::InvalidOperation);
        }
        let decoded = (|| {
            let (t, proxy) = image_target(target, dims)?;
            if proxy {
                return Err(GlError::InvalidEnum);
            }
            if level < 0 || level as usize >= MAX_LEVELS || width < 0 || height < 0 {
                return Err(GlError::InvalidValue);
            }
            let pf = pixel_format(format)?;
            let pt = fix_rev(pixel_type(ty, pf)?);
            // Executed now, the region is checked against the texture before the
            // client's memory is read (an error reads nothing, as in Mesa).
            if os.gl.compiling.is_none() {
                os.gl
                    .textures
                    .check_sub_image(t, level, xoffset, yoffset, width, height)?;
            }
            let img = if pixels.is_null() {
                None
            } else {
                // SAFETY: forwarded caller contract.
                Some(unsafe {
                    read_image(
                        pixels,
                        width as usize,
                        height as usize,
                        pf,
                        pt,
                        &os.gl.unpack,
                    )
                }?)
            };
            Ok((t, img))
        })();
        os.gl.submit(move |c| {
            let (t, img) = decoded.as_ref().map_err(|e| *e)?;
            match img {
                Some(img) => c.textures.tex_sub_image(*t, level, xoffset, yoffset, img),
                // A null pointer (no pixel buffer objects): validate, change nothing.
                None => c.textures.tex_sub_image(
                    *t,
                    level,
                    xoffset,
                    yoffset,
                    &ClientImage::zeroed(0, 0),
                ),
            }
        })
    })
}

/// # Safety
/// `pixels` must be null or hold the image the arguments and unpack state describe.
#[no_mangle]
#[allow(clippy::too_many_arguments)]
pub unsafe extern "C" fn glTexSubImage2D(
    target: GLenum,
    level: GLint,
    xoffset: GLint,
    yoffset: GLint,
    width: GLsizei,
    height: GLsizei,
    format: GLenum,
    ty: GLenum,
    pixels: *const GLvoid,
) {
    // SAFETY: forwarded caller contract.
    unsafe {
        tex_sub_image(
            "glTexSubImage2D",
            2,
            target,
            level,
            xoffset,
            yoffset,
            width,
            height,
            format,
            ty,
            pixels,
        )
    }
}

/// # Safety
/// `pixels` must be null or hold the image the arguments and unpack state describe.
#[no_mangle]
#[allow(clippy::too_many_arguments)]
pub unsafe extern "C" fn glTexSubImage1D(
    target: GLenum,
    level: GLint,
    xoffset: GLint,
    width: GLsizei,
    format: GLenum,
    ty: GLenum,
    pixels: *const GLvoid,
) {
    // SAFETY: forwarded caller contract.
    unsafe {
        tex_sub_image(
            "glTexSubImage1D",
            1,
            target,
            level,
            xoffset,
            0,
            width,
            1,
            format,
            ty,
            pixels,
        )
    }
}

/// `glCopyTexImage1D` / `glCopyTexImage2D`: the framebuffer is read when the command executes.
#[allow(clippy::too_many_arguments)]
fn copy_tex_image(
    name: &'static str,
    dims: usize,
    target: GLenum,
    level: GLint,
    internalformat: GLenum,
    x: GLint,
    y: GLint,
    width: GLsizei,
    height: GLsizei,
    border: GLint,
) {
    command(name, move |c| {
        let (t, proxy) = image_target(target, dims)?;
        if proxy {
            return Err(GlError::InvalidEnum);
        }
        if level < 0
            || level as usize >= MAX_LEVELS
            || width < 0
            || height < 0
            || !(0..=1).contains(&border)
        {
            return Err(GlError::InvalidValue);
        }
        let tf = internal_format(internalformat as GLint).ok_or(GlError::InvalidValue)?;
        texture::check_image_size(t, level, width, height, border)?;
        let img = texture::read_framebuffer(c.fb.get(), x, y, width as usize, height as usize);
        c.textures
            .tex_image(t, level as usize, tf, border as usize, &img);
        Ok(())
    })
}

#[no_mangle]
#[allow(clippy::too_many_arguments)]
pub extern "C" fn glCopyTexImage2D(
    target: GLenum,
    level: GLint,
    internalformat: GLenum,
    x: GLint,
    y: GLint,
    width: GLsizei,
    height: GLsizei,
    border: GLint,
) {
    copy_tex_image(
        "glCopyTexImage2D",
        2,
        target,
        level,
        internalformat,
        x,
        y,
        width,
        height,
        border,
    )
}

#[no_mangle]
pub extern "C" fn glCopyTexImage1D(
    target: GLenum,
    level: GLint,
    internalformat: GLenum,
    x: GLint,
    y: GLint,
    width: GLsizei,
    border: GLint,
) {
    copy_tex_image(
        "glCopyTexImage1D",
        1,
        target,
        level,
        internalformat,
        x,
        y,
        width,
        1,
        border,
    )
}

#[allow(clippy::too_many_arguments)]
fn copy_tex_sub_image(
    name: &'static str,
    dims: usize,
    target: GLenum,
    level: GLint,
    xoffset: GLint,
    yoffset: GLint,
    x: GLint,
    y: GLint,
    width: GLsizei,
    height: GLsizei,
) {
    command(name, move |c| {
        let (t, proxy) = image_target(target, dims)?;
        if proxy {
            return Err(GlError::InvalidEnum);
        }
        if width < 0 || height < 0 {
            return Err(GlError::InvalidValue);
        }
        let img = texture::read_framebuffer(c.fb.get(), x, y, width as usize, height as usize);
        c.textures.tex_sub_image(t, level, xoffset, yoffset, &img)
    })
}

#[no_mangle]
#[allow(clippy::too_many_arguments)]
pub extern "C" fn glCopyTexSubImage2D(
    target: GLenum,
    level: GLint,
    xoffset: GLint,
    yoffset: GLint,
    x: GLint,
    y: GLint,
    width: GLsizei,
    height: GLsizei,
) {
    copy_tex_sub_image(
        "glCopyTexSubImage2D",
        2,
        target,
        level,
        xoffset,
        yoffset,
        x,
        y,
        width,
        height,
    )
}

#[no_mangle]
pub extern "C" fn glCopyTexSubImage1D(
    target: GLenum,
    level: GLint,
    xoffset: GLint,
    x: GLint,
    y: GLint,
    width: GLsizei,
) {
    copy_tex_sub_image(
        "glCopyTexSubImage1D",
        1,
        target,
        level,
        xoffset,
        0,
        x,
        y,
        width,
        1,
    )
}

// ---- texture objects (section 3.8.12) ----

/// Reads `n` values from a C array (empty for n = 0).
///
/// # Safety
/// `p` must point to `n` readable values when `n` > 0.
unsafe fn read_vec<T: Copy>(p: *const T, n: GLsizei) -> Result<Vec<T>, GlError> {
    if n < 0 {
        return Err(GlError::InvalidValue);
    }
    if n == 0 {
        return Ok(Vec::new());
    }
    if p.is_null() {
        return Err(GlError::InvalidValue);
    }
    // SAFETY: the caller guarantees n readable values.
    Ok(unsafe { std::slice::from_raw_parts(p, n as usize) }.to_vec())
}

/// # Safety
/// `textures` must be writable for `n` names.
#[no_mangle]
pub unsafe extern "C" fn glGenTextures(n: GLsizei, textures: *mut GLuint) {
    outside("glGenTextures", |c| {
        if n < 0 {
            return Err(GlError::InvalidValue);
        }
        if n == 0 {
            return Ok(());
        }
        if textures.is_null() {
            return Err(GlError::InvalidValue);
        }
        let names = c.textures.gen_names(n as usize);
        // SAFETY: the caller's array holds n names.
        unsafe { std::ptr::copy_nonoverlapping(names.as_ptr(), textures, names.len()) };
        Ok(())
    })
}

/// # Safety
/// `textures` must hold `n` names.
#[no_mangle]
pub unsafe extern "C" fn glDeleteTextures(n: GLsizei, textures: *const GLuint) {
    outside("glDeleteTextures", |c| {
        // SAFETY: forwarded caller contract.
        let names = unsafe { read_vec(textures, n) }?;
        c.textures.delete(&names);
        Ok(())
    })
}

#[no_mangle]
pub extern "C" fn glBindTexture(target: GLenum, texture: GLuint) {
    command("glBindTexture", move |c| {
        c.textures.bind(target_of(target)?, texture)
    })
}

#[no_mangle]
pub extern "C" fn glIsTexture(texture: GLuint) -> GLboolean {
    outside("glIsTexture", |c| {
        Ok(c.textures.is_texture(texture) as GLboolean)
    })
}

/// All textures are resident: returns `GL_TRUE` and leaves `residences` untouched.
///
/// # Safety
/// `textures` must hold `n` names.
#[no_mangle]
pub unsafe extern "C" fn glAreTexturesResident(
    n: GLsizei,
    textures: *const GLuint,
    _residences: *mut GLboolean,
) -> GLboolean {
    outside("glAreTexturesResident", |c| {
        // SAFETY: forwarded caller contract.
        let names = unsafe { read_vec(textures, n) }?;
        Ok(c.textures.are_resident(&names)? as GLboolean)
    })
}

/// # Safety
/// `textures` and `priorities` must hold `n` values.
#[no_mangle]
pub unsafe extern "C" fn glPrioritizeTextures(
    n: GLsizei,
    textures: *const GLuint,
    priorities: *const GLclampf,
) {
    // SAFETY: forwarded caller contract.
    let args = unsafe { read_vec(textures, n).and_then(|t| Ok((t, read_vec(priorities, n)?))) };
    command("glPrioritizeTextures", move |c| {
        let (t, p) = args.as_ref().map_err(|e| *e)?;
        c.textures.prioritize(t, p);
        Ok(())
    })
}

// ---- parameters (section 3.8.4) ----

fn min_filter(v: u32) -> Result<MinFilter, GlError> {
    Ok(match v {
        GL_NEAREST => MinFilter::Nearest,
        GL_LINEAR => MinFilter::Linear,
        GL_NEAREST_MIPMAP_NEAREST => MinFilter::NearestMipmapNearest,
        GL_LINEAR_MIPMAP_NEAREST => MinFilter::LinearMipmapNearest,
        GL_NEAREST_MIPMAP_LINEAR => MinFilter::NearestMipmapLinear,
        GL_LINEAR_MIPMAP_LINEAR => MinFilter::LinearMipmapLinear,
        _ => return Err(GlError::InvalidEnum),
    })
}

fn min_filter_gl(f: MinFilter) -> u32 {
    match f {
        MinFilter::Nearest => GL_NEAREST,
        MinFilter::Linear => GL_LINEAR,
        MinFilter::NearestMipmapNearest => GL_NEAREST_MIPMAP_NEAREST,
        MinFilter::LinearMipmapNearest => GL_LINEAR_MIPMAP_NEAREST,
        MinFilter::NearestMipmapLinear => GL_NEAREST_MIPMAP_LINEAR,
        MinFilter::LinearMipmapLinear => GL_LINEAR_MIPMAP_LINEAR,
    }
}

fn wrap(v: u32) -> Result<Wrap, GlError> {
    Ok(match v {
        GL_REPEAT => Wrap::Repeat,
        GL_CLAMP => Wrap::Clamp,
        GL_CLAMP_TO_EDGE => Wrap::ClampToEdge,
        GL_CLAMP_TO_BORDER => Wrap::ClampToBorder,
        GL_MIRRORED_REPEAT => Wrap::MirroredRepeat,
        _ => return Err(GlError::InvalidEnum),
    })
}

fn wrap_gl(w: Wrap) -> u32 {
    match w {
        Wrap::Repeat => GL_REPEAT,
        Wrap::Clamp => GL_CLAMP,
        Wrap::ClampToEdge => GL_CLAMP_TO_EDGE,
        Wrap::ClampToBorder => GL_CLAMP_TO_BORDER,
        Wrap::MirroredRepeat => GL_MIRRORED_REPEAT,
    }
}

/// A parameter value as given: the enum-valued parameters take it as an integer.
#[derive(Clone, Copy)]
enum Value {
    Int([i32; 4]),
    Float([f32; 4]),
}

impl Value {
    fn int(&self) -> i32 {
        match self {
            Value::Int(v) => v[0],
            Value::Float(v) => v[0] as i32,
        }
    }
    fn float(&self) -> f32 {
        match self {
            Value::Int(v) => v[0] as f32,
            Value::Float(v) => v[0],
        }
    }
    /// A colour: integers map to [-1, 1] as table 2.9 says.
    fn color(&self) -> Vec4 {
        match self {
            Value::Int(v) => Vec4::from_array(v.map(|x| x.unit())),
            Value::Float(v) => Vec4::from_array(*v),
        }
    }
}

/// Number of values a `glTexParameter` name takes, or `None` if unknown.
fn tex_param_len(pname: GLenum) -> Option<usize> {
    match pname {
        GL_TEXTURE_BORDER_COLOR => Some(4),
        GL_TEXTURE_MIN_FILTER
        | GL_TEXTURE_MAG_FILTER
        | GL_TEXTURE_WRAP_S
        | GL_TEXTURE_WRAP_T
        | GL_TEXTURE_WRAP_R
        | GL_TEXTURE_PRIORITY
        | GL_TEXTURE_MIN_LOD
        | GL_TEXTURE_MAX_LOD
        | GL_TEXTURE_BASE_LEVEL
        | GL_TEXTURE_MAX_LEVEL
        | GL_GENERATE_MIPMAP => Some(1),
        _ => None,
    }
}

fn tex_param(pname: GLenum, v: Value) -> Result<TexParam, GlError> {
    Ok(match pname {
        GL_TEXTURE_MIN_FILTER => TexParam::MinFilter(min_filter(v.int() as u32)?),
        GL_TEXTURE_MAG_FILTER => TexParam::MagFilter(match v.int() as u32 {
            GL_NEAREST => Filter::Nearest,
            GL_LINEAR => Filter::Linear,
            _ => return Err(GlError::InvalidEnum),
        }),
        GL_TEXTURE_WRAP_S => TexParam::WrapS(wrap(v.int() as u32)?),
        GL_TEXTURE_WRAP_T => TexParam::WrapT(wrap(v.int() as u32)?),
        GL_TEXTURE_WRAP_R => TexParam::WrapR(wrap(v.int() as u32)?),
        GL_TEXTURE_BORDER_COLOR => TexParam::BorderColor(v.color()),
        GL_TEXTURE_PRIORITY => TexParam::Priority(v.float()),
        GL_TEXTURE_MIN_LOD => TexParam::MinLod(v.float()),
        GL_TEXTURE_MAX_LOD => TexParam::MaxLod(v.float()),
        GL_TEXTURE_BASE_LEVEL => TexParam::BaseLevel(v.int()),
        GL_TEXTURE_MAX_LEVEL => TexParam::MaxLevel(v.int()),
        GL_GENERATE_MIPMAP => TexParam::GenerateMipmap(v.int() != 0),
        _ => return Err(GlError::InvalidEnum),
    })
}

fn set_tex_param(name: &str, target: GLenum, pname: GLenum, v: Result<Value, GlError>) {
    let decoded = v.and_then(|v| tex_param(pname, v));
    command(name, move |c| {
        let t = target_of(target)?;
        c.textures.set_param(t, decoded?)
    })
}

/// Scalar forms accept only single-valued parameters.
fn scalar_param(pname: GLenum) -> Result<(), GlError> {
    match tex_param_len(pname) {
        Some(1) => Ok(()),
        _ => Err(GlError::InvalidEnum),
    }
}

/// Reads the values of a vector parameter.
///
/// # Safety
/// `p` must be null or point to as many values as `len(pname)` says.
unsafe fn read_param<T: Copy + Default>(
    p: *const T,
    pname: GLenum,
    len: impl Fn(GLenum) -> Option<usize>,
) -> Result<[T; 4], GlError> {
    let n = len(pname).ok_or(GlError::InvalidEnum)?;
    if p.is_null() {
        return Err(GlError::InvalidValue);
    }
    let mut out = [T::default(); 4];
    for (k, o) in out.iter_mut().enumerate().take(n) {
        // SAFETY: p holds n values per the caller's contract; k < n.
        *o = unsafe { p.add(k).read_unaligned() };
    }
    Ok(out)
}

#[no_mangle]
pub extern "C" fn glTexParameteri(target: GLenum, pname: GLenum, param: GLint) {
    set_tex_param(
        "glTexParameteri",
        target,
        pname,
        scalar_param(pname).map(|_| Value::Int([param, 0, 0, 0])),
    )
}

#[no_mangle]
pub extern "C" fn glTexParameterf(target: GLenum, pname: GLenum, param: GLfloat) {
    set_tex_param(
        "glTexParameterf",
        target,
        pname,
        scalar_param(pname).map(|_| Value::Float([param, 0.0, 0.0, 0.0])),
    )
}

/// # Safety
/// `params` must be null or point to the values `pname` takes.
#[no_mangle]
pub unsafe extern "C" fn glTexParameteriv(target: GLenum, pname: GLenum, params: *const GLint) {
    // SAFETY: forwarded caller contract.
    let v = unsafe { read_param(params, pname, tex_param_len) }.map(Value::Int);
    set_tex_param("glTexParameteriv", target, pname, v)
}

/// # Safety
/// `params` must be null or point to the values `pname` takes.
#[no_mangle]
pub unsafe extern "C" fn glTexParameterfv(target: GLenum, pname: GLenum, params: *const GLfloat) {
    // SAFETY: forwarded caller contract.
    let v = unsafe { read_param(params, pname, tex_param_len) }.map(Value::Float);
    set_tex_param("glTexParameterfv", target, pname, v)
}

/// A queried value: enums and counts as integers, the rest as floats (colours
/// convert to integers with the `[-1, 1]` mapping).
enum Query {
    Int(i32),
    Float(f32),
    Color(Vec4),
    Plane(Vec4),
}

/// Float to integer for colour queries (section 6.1.2), the conversion every
/// other colour query uses.
fn float_to_int_color(v: f32) -> i32 {
    super::light::color_to_int(v)
}

impl Query {
    /// # Safety
    /// `p` must be writable for the values the query returns (1 or 4).
    unsafe fn write_i(&self, p: *mut GLint) {
        let vals: Vec<i32> = match self {
            Query::Int(v) => vec![*v],
            Query::Float(f) => vec![f.round() as i32],
            Query::Color(c) => c.to_array().map(float_to_int_color).to_vec(),
            Query::Plane(c) => c.to_array().map(|v| v as i32).to_vec(),
        };
        for (k, v) in vals.iter().enumerate() {
            // SAFETY: caller contract.
            unsafe { p.add(k).write_unaligned(*v) };
        }
    }

    /// # Safety
    /// `p` must be writable for the values the query returns (1 or 4).
    unsafe fn write_f<T: From<f32>>(&self, p: *mut T) {
        let vals: Vec<f32> = match self {
            Query::Int(v) => vec![*v as f32],
            Query::Float(f) => vec![*f],
            Query::Color(c) | Query::Plane(c) => c.to_array().to_vec(),
        };
        for (k, v) in vals.iter().enumerate() {
            // SAFETY: caller contract.
            unsafe { p.add(k).write_unaligned(T::from(*v)) };
        }
    }
}

/// The C types a query writes: integers with the integer conversions, floats and
/// doubles as they are.
trait QueryOut: Sized {
    /// # Safety
    /// `p` must be writable for the values `q` holds (1 or 4).
    unsafe fn put(q: &Query, p: *mut Self);
}

impl QueryOut for GLint {
    unsafe fn put(q: &Query, p: *mut Self) {
        // SAFETY: forwarded caller contract.
        unsafe { q.write_i(p) }
    }
}

impl QueryOut for GLfloat {
    unsafe fn put(q: &Query, p: *mut Self) {
        // SAFETY: forwarded caller contract.
        unsafe { q.write_f(p) }
    }
}

impl QueryOut for GLdouble {
    unsafe fn put(q: &Query, p: *mut Self) {
        // SAFETY: forwarded caller contract.
        unsafe { q.write_f(p) }
    }
}

/// A `glGet*` entry point: runs `get` outside Begin/End and writes its answer to
/// `params` (a null `params` is `GL_INVALID_VALUE`, after the enum checks).
///
/// # Safety
/// `params` must be null or writable for the values the query returns.
unsafe fn answer<T: QueryOut>(
    name: &str,
    params: *mut T,
    get: impl FnOnce(&Context) -> Result<Query, GlError>,
) {
    outside(name, |c| {
        let q = get(c)?;
        if params.is_null() {
            return Err(GlError::InvalidValue);
        }
        // SAFETY: forwarded caller contract.
        unsafe { T::put(&q, params) };
        Ok(())
    })
}

fn get_tex_param(c: &Context, target: GLenum, pname: GLenum) -> Result<Query, GlError> {
    let p = c.textures.params(target_of(target)?);
    Ok(match pname {
        GL_TEXTURE_MIN_FILTER => Query::Int(min_filter_gl(p.min_filter) as i32),
        GL_TEXTURE_MAG_FILTER => Query::Int(match p.mag_filter {
            Filter::Nearest => GL_NEAREST,
            Filter::Linear => GL_LINEAR,
        } as i32),
        GL_TEXTURE_WRAP_S => Query::Int(wrap_gl(p.wrap_s) as i32),
        GL_TEXTURE_WRAP_T => Query::Int(wrap_gl(p.wrap_t) as i32),
        GL_TEXTURE_WRAP_R => Query::Int(wrap_gl(p.wrap_r) as i32),
        GL_TEXTURE_BORDER_COLOR => Query::Color(p.border_color),
        GL_TEXTURE_PRIORITY => Query::Color(Vec4::splat(p.priority)),
        GL_TEXTURE_RESIDENT => Query::Int(1),
        GL_TEXTURE_MIN_LOD => Query::Float(p.min_lod),
        GL_TEXTURE_MAX_LOD => Query::Float(p.max_lod),
        GL_TEXTURE_BASE_LEVEL => Query::Int(p.base_level),
        GL_TEXTURE_MAX_LEVEL => Query::Int(p.max_level),
        GL_GENERATE_MIPMAP => Query::Int(p.generate_mipmap as i32),
        _ => return Err(GlError::InvalidEnum),
    })
}

/// # Safety
/// `params` must be writable for the values `pname` returns.
#[no_mangle]
pub unsafe extern "C" fn glGetTexParameteriv(target: GLenum, pname: GLenum, params: *mut GLint) {
    // SAFETY: forwarded caller contract.
    unsafe {
        answer("glGetTexParameteriv", params, |c| {
            Ok(match (pname, get_tex_param(c, target, pname)?) {
                (GL_TEXTURE_PRIORITY, Query::Color(v)) => Query::Int(float_to_int_color(v.x)),
                (_, q) => q,
            })
        })
    }
}

/// # Safety
/// `params` must be writable for the values `pname` returns.
#[no_mangle]
pub unsafe extern "C" fn glGetTexParameterfv(target: GLenum, pname: GLenum, params: *mut GLfloat) {
    // SAFETY: forwarded caller contract.
    unsafe {
        answer("glGetTexParameterfv", params, |c| {
            Ok(match (pname, get_tex_param(c, target, pname)?) {
                (GL_TEXTURE_PRIORITY, Query::Color(v)) => Query::Float(v.x),
                (_, q) => q,
            })
        })
    }
}

fn get_level_param(
    c: &Context,
    target: GLenum,
    level: GLint,
    pname: GLenum,
) -> Result<i32, GlError> {
    let (t, proxy) = match target {
        GL_TEXTURE_1D => (Target::Tex1D, false),
        GL_TEXTURE_2D => (Target::Tex2D, false),
        GL_PROXY_TEXTURE_1D => (Target::Tex1D, true),
        GL_PROXY_TEXTURE_2D => (Target::Tex2D, true),
        _ => return Err(GlError::InvalidEnum),
    };
    if level < 0 || level as usize >= MAX_LEVELS {
        return Err(GlError::InvalidValue);
    }
    let known = matches!(
        pname,
        GL_TEXTURE_WIDTH
            | GL_TEXTURE_HEIGHT
            | GL_TEXTURE_DEPTH
            | GL_TEXTURE_INTERNAL_FORMAT
            | GL_TEXTURE_BORDER
            | GL_TEXTURE_RED_SIZE
            | GL_TEXTURE_GREEN_SIZE
            | GL_TEXTURE_BLUE_SIZE
            | GL_TEXTURE_ALPHA_SIZE
            | GL_TEXTURE_LUMINANCE_SIZE
            | GL_TEXTURE_INTENSITY_SIZE
    );
    if !known {
        return Err(GlError::InvalidEnum);
    }
    let obj = if proxy {
        c.textures.proxy(t)
    } else {
        c.textures.bound(t)
    };
    let Some(img) = obj.level(level as usize) else {
        return Ok(if pname == GL_TEXTURE_INTERNAL_FORMAT {
            1
        } else {
            0
        });
    };
    let f = img.format;
    let bits = f.bits.map(|b| b as i32);
    use BaseFormat::*;
    Ok(match pname {
        GL_TEXTURE_WIDTH => img.width as i32,
        GL_TEXTURE_HEIGHT => img.height as i32,
        GL_TEXTURE_DEPTH => 1,
        GL_TEXTURE_INTERNAL_FORMAT => f.requested,
        GL_TEXTURE_BORDER => 0,
        GL_TEXTURE_RED_SIZE if matches!(f.base, Rgb | Rgba) => bits[0],
        GL_TEXTURE_GREEN_SIZE if matches!(f.base, Rgb | Rgba) => bits[1],
        GL_TEXTURE_BLUE_SIZE if matches!(f.base, Rgb | Rgba) => bits[2],
        GL_TEXTURE_ALPHA_SIZE => bits[3],
        GL_TEXTURE_LUMINANCE_SIZE if matches!(f.base, Luminance | LuminanceAlpha) => bits[0],
        GL_TEXTURE_INTENSITY_SIZE if f.base == Intensity => bits[0],
        _ => 0,
    })
}

/// # Safety
/// `params` must be writable for one value.
#[no_mangle]
pub unsafe extern "C" fn glGetTexLevelParameteriv(
    target: GLenum,
    level: GLint,
    pname: GLenum,
    params: *mut GLint,
) {
    // SAFETY: forwarded caller contract.
    unsafe {
        answer("glGetTexLevelParameteriv", params, |c| {
            Ok(Query::Int(get_level_param(c, target, level, pname)?))
        })
    }
}

/// # Safety
/// `params` must be writable for one value.
#[no_mangle]
pub unsafe extern "C" fn glGetTexLevelParameterfv(
    target: GLenum,
    level: GLint,
    pname: GLenum,
    params: *mut GLfloat,
) {
    // SAFETY: forwarded caller contract.
    unsafe {
        answer("glGetTexLevelParameterfv", params, |c| {
            Ok(Query::Int(get_level_param(c, target, level, pname)?))
        })
    }
}

/// Writes one component `f` in [0, 1] of type `ty` at `dst`.
fn put(dst: &mut [u8], ty: PixelType, f: f32) {
    let f = f.clamp(0.0, 1.0) as f64;
    match ty {
        PixelType::U8 => dst[0] = (f * 255.0).round() as u8,
        PixelType::I8 => dst[0] = ((f * 255.0 - 1.0) / 2.0).round() as i8 as u8,
        PixelType::U16 => dst[..2].copy_from_slice(&((f * 65535.0).round() as u16).to_ne_bytes()),
        PixelType::I16 => {
            dst[..2].copy_from_slice(&(((f * 65535.0 - 1.0) / 2.0).round() as i16).to_ne_bytes())
        }
        PixelType::U32 => {
            dst[..4].copy_from_slice(&((f * 4294967295.0).round() as u32).to_ne_bytes())
        }
        PixelType::I32 => dst[..4]
            .copy_from_slice(&(((f * 4294967295.0 - 1.0) / 2.0).round() as i32).to_ne_bytes()),
        PixelType::F32 | PixelType::Packed(_) => {
            dst[..4].copy_from_slice(&(f as f32).to_ne_bytes())
        }
    }
}

/// `glGetTexImage`: the level's components (table 6.1) packed with the pack state.
/// Packed pixel types are not supported for reading (`GL_INVALID_ENUM`).
///
/// # Safety
/// `pixels` must be writable for the image the pack state describes.
#[no_mangle]
pub unsafe extern "C" fn glGetTexImage(
    target: GLenum,
    level: GLint,
    format: GLenum,
    ty: GLenum,
    pixels: *mut GLvoid,
) {
    outside("glGetTexImage", |c| {
        let t = target_of(target)?;
        if level < 0 || level as usize >= MAX_LEVELS {
            return Err(GlError::InvalidValue);
        }
        let pf = pixel_format(format)?;
        let pt = pixel_type(ty, pf)?;
        if matches!(pt, PixelType::Packed(_)) {
            return Err(GlError::InvalidEnum);
        }
        let Some(img) = c.textures.bound(t).level(level as usize) else {
            return Ok(());
        };
        if pixels.is_null() {
            return Err(GlError::InvalidValue);
        }
        let (w, h) = (img.width, img.height);
        let l = client_bytes(pixels, w, h, pf, pt, &c.pack)?;
        // SAFETY: GL's contract for glGetTexImage: the buffer holds the packed image.
        let out = unsafe { std::slice::from_raw_parts_mut(pixels as *mut u8, l.len) };
        let size = pt.size();
        let lum_is_red = matches!(
            img.format.base,
            BaseFormat::Luminance | BaseFormat::LuminanceAlpha | BaseFormat::Intensity
        );
        for j in 0..h {
            for i in 0..w {
                let v = img.components_f32(i, j);
                let lum = if lum_is_red {
                    v[0]
                } else {
                    (v[0] + v[1] + v[2]).min(1.0)
                };
                let vals: Vec<f32> = match pf {
                    PixelFormat::Red => vec![v[0]],
                    PixelFormat::Green => vec![v[1]],
                    PixelFormat::Blue => vec![v[2]],
                    PixelFormat::Alpha => vec![v[3]],
                    PixelFormat::Rgb => vec![v[0], v[1], v[2]],
                    PixelFormat::Rgba => v.to_vec(),
                    PixelFormat::Bgr => vec![v[2], v[1], v[0]],
                    PixelFormat::Bgra => vec![v[2], v[1], v[0], v[3]],
                    PixelFormat::Luminance => vec![lum],
                    PixelFormat::LuminanceAlpha => vec![lum, v[3]],
                };
                let at = l.start + j * l.row_stride + i * l.group;
                for (k, x) in vals.iter().enumerate() {
                    put(&mut out[at + k * size..at + (k + 1) * size], pt, *x);
                }
            }
        }
        Ok(())
    })
}

// ---- environment (section 3.8.13) ----

fn env_mode(v: i32) -> Result<EnvMode, GlError> {
    Ok(match v as u32 {
        GL_MODULATE => EnvMode::Modulate,
        GL_REPLACE => EnvMode::Replace,
        GL_DECAL => EnvMode::Decal,
        GL_BLEND => EnvMode::Blend,
        GL_ADD => EnvMode::Add,
        _ => return Err(GlError::InvalidEnum),
    })
}

fn env_mode_gl(m: EnvMode) -> u32 {
    match m {
        EnvMode::Modulate => GL_MODULATE,
        EnvMode::Replace => GL_REPLACE,
        EnvMode::Decal => GL_DECAL,
        EnvMode::Blend => GL_BLEND,
        EnvMode::Add => GL_ADD,
    }
}

fn tex_env_len(pname: GLenum) -> Option<usize> {
    match pname {
        GL_TEXTURE_ENV_COLOR => Some(4),
        GL_TEXTURE_ENV_MODE | GL_TEXTURE_LOD_BIAS => Some(1),
        _ => None,
    }
}

fn set_tex_env(name: &str, target: GLenum, pname: GLenum, v: Result<Value, GlError>) {
    command(name, move |c| {
        let v = v?;
        match (target, pname) {
            (GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE) => c.textures.set_env_mode(env_mode(v.int())?),
            (GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR) => c.textures.set_env_color(v.color()),
            (GL_TEXTURE_FILTER_CONTROL, GL_TEXTURE_LOD_BIAS) => c.textures.env.lod_bias = v.float(),
            _ => return Err(GlError::InvalidEnum),
        }
        Ok(())
    })
}

fn scalar_env(pname: GLenum) -> Result<(), GlError> {
    match tex_env_len(pname) {
        Some(1) => Ok(()),
        _ => Err(GlError::InvalidEnum),
    }
}

#[no_mangle]
pub extern "C" fn glTexEnvi(target: GLenum, pname: GLenum, param: GLint) {
    set_tex_env(
        "glTexEnvi",
        target,
        pname,
        scalar_env(pname).map(|_| Value::Int([param, 0, 0, 0])),
    )
}

#[no_mangle]
pub extern "C" fn glTexEnvf(target: GLenum, pname: GLenum, param: GLfloat) {
    set_tex_env(
        "glTexEnvf",
        target,
        pname,
        scalar_env(pname).map(|_| Value::Float([param, 0.0, 0.0, 0.0])),
    )
}

/// # Safety
/// `params` must be null or point to the values `pname` takes.
#[no_mangle]
pub unsafe extern "C" fn glTexEnviv(target: GLenum, pname: GLenum, params: *const GLint) {
    // SAFETY: forwarded caller contract.
    let v = unsafe { read_param(params, pname, tex_env_len) }.map(Value::Int);
    set_tex_env("glTexEnviv", target, pname, v)
}

/// # Safety
/// `params` must be null or point to the values `pname` takes.
#[no_mangle]
pub unsafe extern "C" fn glTexEnvfv(target: GLenum, pname: GLenum, params: *const GLfloat) {
    // SAFETY: forwarded caller contract.
    let v = unsafe { read_param(params, pname, tex_env_len) }.map(Value::Float);
    set_tex_env("glTexEnvfv", target, pname, v)
}

fn get_tex_env(c: &Context, target: GLenum, pname: GLenum) -> Result<Query, GlError> {
    let e = &c.textures.env;
    Ok(match (target, pname) {
        (GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE) => Query::Int(env_mode_gl(e.mode) as i32),
        (GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR) => Query::Color(e.color),
        (GL_TEXTURE_FILTER_CONTROL, GL_TEXTURE_LOD_BIAS) => Query::Float(e.lod_bias),
        _ => return Err(GlError::InvalidEnum),
    })
}

/// # Safety
/// `params` must be writable for the values `pname` returns.
#[no_mangle]
pub unsafe extern "C" fn glGetTexEnviv(target: GLenum, pname: GLenum, params: *mut GLint) {
    // SAFETY: forwarded caller contract.
    unsafe { answer("glGetTexEnviv", params, |c| get_tex_env(c, target, pname)) }
}

/// # Safety
/// `params` must be writable for the values `pname` returns.
#[no_mangle]
pub unsafe extern "C" fn glGetTexEnvfv(target: GLenum, pname: GLenum, params: *mut GLfloat) {
    // SAFETY: forwarded caller contract.
    unsafe { answer("glGetTexEnvfv", params, |c| get_tex_env(c, target, pname)) }
}

// ---- coordinate generation (section 2.11.4) ----

fn gen_coord(coord: GLenum) -> Result<usize, GlError> {
    if (GL_S..=GL_Q).contains(&coord) {
        Ok((coord - GL_S) as usize)
    } else {
        Err(GlError::InvalidEnum)
    }
}

/// A generation mode valid for coordinate `i` (sphere maps only for s and t,
/// reflection and normal maps not for q).
fn gen_mode(v: i32, i: usize) -> Result<GenMode, GlError> {
    Ok(match v as u32 {
        GL_OBJECT_LINEAR => GenMode::ObjectLinear,
        GL_EYE_LINEAR => GenMode::EyeLinear,
        GL_SPHERE_MAP if i < 2 => GenMode::SphereMap,
        GL_REFLECTION_MAP if i < 3 => GenMode::ReflectionMap,
        GL_NORMAL_MAP if i < 3 => GenMode::NormalMap,
        _ => return Err(GlError::InvalidEnum),
    })
}

fn gen_mode_gl(m: GenMode) -> u32 {
    match m {
        GenMode::ObjectLinear => GL_OBJECT_LINEAR,
        GenMode::EyeLinear => GL_EYE_LINEAR,
        GenMode::SphereMap => GL_SPHERE_MAP,
        GenMode::ReflectionMap => GL_REFLECTION_MAP,
        GenMode::NormalMap => GL_NORMAL_MAP,
    }
}

fn tex_gen_len(pname: GLenum) -> Option<usize> {
    match pname {
        GL_TEXTURE_GEN_MODE => Some(1),
        GL_OBJECT_PLANE | GL_EYE_PLANE => Some(4),
        _ => None,
    }
}

fn set_tex_gen(name: &str, coord: GLenum, pname: GLenum, v: Result<[f64; 4], GlError>) {
    command(name, move |c| {
        let i = gen_coord(coord)?;
        let v = v?;
        let plane = Vec4::new(v[0] as f32, v[1] as f32, v[2] as f32, v[3] as f32);
        match pname {
            GL_TEXTURE_GEN_MODE => c.textures.gen.coords[i].mode = gen_mode(v[0] as i32, i)?,
            GL_OBJECT_PLANE => c.textures.gen.coords[i].object_plane = plane,
            GL_EYE_PLANE => {
                let mv = *c.modelview.top();
                c.textures.set_eye_plane(i, plane, &mv);
            }
            _ => return Err(GlError::InvalidEnum),
        }
        Ok(())
    })
}

fn scalar_gen(pname: GLenum, v: f64) -> Result<[f64; 4], GlError> {
    match tex_gen_len(pname) {
        Some(1) => Ok([v, 0.0, 0.0, 0.0]),
        _ => Err(GlError::InvalidEnum),
    }
}

/// # Safety
/// `params` must be null or point to the values `pname` takes.
unsafe fn read_gen<T: Copy + Default + Into<f64>>(
    p: *const T,
    pname: GLenum,
) -> Result<[f64; 4], GlError> {
    // SAFETY: forwarded caller contract.
    unsafe { read_param(p, pname, tex_gen_len) }.map(|v| v.map(Into::into))
}

#[no_mangle]
pub extern "C" fn glTexGeni(coord: GLenum, pname: GLenum, param: GLint) {
    set_tex_gen("glTexGeni", coord, pname, scalar_gen(pname, param as f64))
}

#[no_mangle]
pub extern "C" fn glTexGenf(coord: GLenum, pname: GLenum, param: GLfloat) {
    set_tex_gen("glTexGenf", coord, pname, scalar_gen(pname, param as f64))
}

#[no_mangle]
pub extern "C" fn glTexGend(coord: GLenum, pname: GLenum, param: GLdouble) {
    set_tex_gen("glTexGend", coord, pname, scalar_gen(pname, param))
}

/// # Safety
/// `params` must be null or point to the values `pname` takes.
#[no_mangle]
pub unsafe extern "C" fn glTexGeniv(coord: GLenum, pname: GLenum, params: *const GLint) {
    // SAFETY: forwarded caller contract.
    set_tex_gen("glTexGeniv", coord, pname, unsafe {
        read_gen(params, pname)
    })
}

/// # Safety
/// `params` must be null or point to the values `pname` takes.
#[no_mangle]
pub unsafe extern "C" fn glTexGenfv(coord: GLenum, pname: GLenum, params: *const GLfloat) {
    // SAFETY: forwarded caller contract.
    set_tex_gen("glTexGenfv", coord, pname, unsafe {
        read_gen(params, pname)
    })
}

/// # Safety
/// `params` must be null or point to the values `pname` takes.
#[no_mangle]
pub unsafe extern "C" fn glTexGendv(coord: GLenum, pname: GLenum, params: *const GLdouble) {
    // SAFETY: forwarded caller contract.
    set_tex_gen("glTexGendv", coord, pname, unsafe {
        read_gen(params, pname)
    })
}

fn get_tex_gen(c: &Context, coord: GLenum, pname: GLenum) -> Result<Query, GlError> {
    let g = &c.textures.gen.coords[gen_coord(coord)?];
    Ok(match pname {
        GL_TEXTURE_GEN_MODE => Query::Int(gen_mode_gl(g.mode) as i32),
        GL_OBJECT_PLANE => Query::Plane(g.object_plane),
        GL_EYE_PLANE => Query::Plane(g.eye_plane),
        _ => return Err(GlError::InvalidEnum),
    })
}

/// # Safety
/// `params` must be writable for the values `pname` returns.
#[no_mangle]
pub unsafe extern "C" fn glGetTexGeniv(coord: GLenum, pname: GLenum, params: *mut GLint) {
    // SAFETY: forwarded caller contract.
    unsafe { answer("glGetTexGeniv", params, |c| get_tex_gen(c, coord, pname)) }
}

/// # Safety
/// `params` must be writable for the values `pname` returns.
#[no_mangle]
pub unsafe extern "C" fn glGetTexGenfv(coord: GLenum, pname: GLenum, params: *mut GLfloat) {
    // SAFETY: forwarded caller contract.
    unsafe { answer("glGetTexGenfv", params, |c| get_tex_gen(c, coord, pname)) }
}

/// # Safety
/// `params` must be writable for the values `pname` returns.
#[no_mangle]
pub unsafe extern "C" fn glGetTexGendv(coord: GLenum, pname: GLenum, params: *mut GLdouble) {
    // SAFETY: forwarded caller contract.
    unsafe { answer("glGetTexGendv", params, |c| get_tex_gen(c, coord, pname)) }
}

// ---- gluBuild2DMipmaps (GLU 1.3, section 3.1) ----

/// A GLU level as an RGBA image ("Conversion to RGB" of its client-format groups).
fn glu_level<T: mipmap::GluComponent>(
    lv: &mipmap::GluImage<T>,
    to_rgba: impl Fn(&[T]) -> [T; 4],
    wrap: impl Fn(Vec<[T; 4]>) -> Pixels,
) -> ClientImage {
    let px = lv.data.chunks_exact(lv.components).map(to_rgba).collect();
    ClientImage {
        width: lv.width,
        height: lv.height,
        pixels: wrap(px),
    }
}

/// `gluBuild2DMipmaps`: rescales the image to the closest power-of-two size and
/// loads it and all its box-filtered reductions with `glTexImage2D` (errors of
/// that are GL errors). Returns 0, or a GLU error code for invalid arguments.
///
/// # Safety
/// `data` must hold the image the arguments and unpack state describe.
#[no_mangle]
pub unsafe extern "C" fn gluBuild2DMipmaps(
    target: GLenum,
    internal_format: GLint,
    width: GLsizei,
    height: GLsizei,
    format: GLenum,
    ty: GLenum,
    data: *const GLvoid,
) -> GLint {
    let legal_format = matches!(
        format,
        GL_COLOR_INDEX
            | GL_DEPTH_COMPONENT
            | GL_RED
            | GL_GREEN
            | GL_BLUE
            | GL_ALPHA
            | GL_RGB
            | GL_RGBA
            | GL_LUMINANCE
            | GL_LUMINANCE_ALPHA
            | GL_BGR
            | GL_BGRA
    );
    if !legal_format || ty == GL_BITMAP || format == GL_STENCIL_INDEX {
        return GLU_INVALID_ENUM;
    }
    let Ok(pf) = pixel_format(format) else {
        // Colour-index and depth data: not supported by this implementation.
        return GLU_INVALID_ENUM;
    };
    let pt = match pixel_type(ty, pf) {
        Ok(t) => fix_rev(t),
        Err(GlError::InvalidOperation) => return GLU_INVALID_OPERATION,
        Err(_) => return GLU_INVALID_ENUM,
    };
    if width < 1 || height < 1 {
        return GLU_INVALID_VALUE;
    }
    if data.is_null() {
        return GLU_INVALID_VALUE;
    }
    let (w, h) = (width as usize, height as usize);
    let n = pf.components();
    // The image as components in client format, then GLU's filters on it.
    let levels: Option<Vec<ClientImage>> = with_os("gluBuild2DMipmaps", |os| {
        let store = os.gl.unpack;
        let l = client_bytes(data, w, h, pf, pt, &store)?;
        // SAFETY: the caller's buffer holds the image described by the unpack state.
        let src = unsafe { std::slice::from_raw_parts(data as *const u8, l.len) };
        let out = if pt == PixelType::U8 {
            let mut comps = Vec::with_capacity(w * h * n);
            for j in 0..h {
                let row = l.start + j * l.row_stride;
                comps.extend_from_slice(&src[row..row + w * n]);
            }
            let img = mipmap::GluImage {
                width: w,
                height: h,
                components: n,
                data: comps,
            };
            mipmap::build_mipmaps(&img)
                .iter()
                .map(|lv| glu_level(lv, |g| pf.to_rgba(g, 0, 255), Pixels::U8))
                .collect()
        } else {
            // Other types: unit floats per component (packed types unpacked first).
            let rgba = unpack(src, w, h, pf, pt, &store);
            let Pixels::F32(px) = rgba.pixels else {
                unreachable!("non-byte types unpack to floats")
            };
            let comps: Vec<f32> = px.iter().flat_map(|p| rgba_to_components(pf, *p)).collect();
            let img = mipmap::GluImage {
                width: w,
                height: h,
                components: n,
                data: comps,
            };
            mipmap::build_mipmaps(&img)
                .iter()
                .map(|lv| glu_level(lv, |g| pf.to_rgba(g, 0.0, 1.0), Pixels::F32))
                .collect()
        };
        Ok(Some(out))
    });
    let Some(levels) = levels else { return 0 };
    for (level, img) in levels.into_iter().enumerate() {
        submit_level(target, level, internal_format, img);
    }
    0
}

/// The client-format components of an RGBA value (inverse of "Conversion to RGB").
fn rgba_to_components(f: PixelFormat, p: [f32; 4]) -> Vec<f32> {
    match f {
        PixelFormat::Red | PixelFormat::Luminance => vec![p[0]],
        PixelFormat::Green => vec![p[1]],
        PixelFormat::Blue => vec![p[2]],
        PixelFormat::Alpha => vec![p[3]],
        PixelFormat::LuminanceAlpha => vec![p[0], p[3]],
        PixelFormat::Rgb => vec![p[0], p[1], p[2]],
        PixelFormat::Bgr => vec![p[2], p[1], p[0]],
        PixelFormat::Rgba => p.to_vec(),
        PixelFormat::Bgra => vec![p[2], p[1], p[0], p[3]],
    }
}

/// `glTexImage2D(target, level, internal_format, w, h, 0, ...)` with an already converted image.
fn submit_level(target: GLenum, level: usize, internal_format: GLint, img: ClientImage) {
    with_os("glTexImage2D", |os| {
        if os.gl.in_begin_end() {
            return Err(GlError::InvalidOperation);
        }
        let decoded = (|| {
            let (t, proxy) = image_target(target, 2)?;
            if proxy {
                return Err(GlError::InvalidEnum);
            }
            let tf = internal_format_checked(internal_format)?;
            texture::check_image_size(t, level as i32, img.width as i32, img.height as i32, 0)?;
            Ok((t, tf))
        })();
        os.gl.submit(move |c| {
            let (t, tf) = decoded?;
            c.textures.tex_image(t, level, tf, 0, &img);
            Ok(())
        })
    })
}

fn internal_format_checked(v: GLint) -> Result<TexFormat, GlError> {
    internal_format(v).ok_or(GlError::InvalidValue)
}
