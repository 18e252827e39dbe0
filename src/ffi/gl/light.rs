//! Lighting entry points (OpenGL 1.5, section 2.14): `glLight*`, `glMaterial*`,
//! `glLightModel*`, `glColorMaterial` and their queries.

use super::*;
use crate::core::light::{LightParam, MaterialParam};
use crate::core::types::ColorMaterialMode;
use crate::core::GlError;
use crate::ffi::current::{command, outside, with_ctx};
use glam::{Vec3, Vec4};

/// Number of values a lighting parameter takes, or `None` for an unknown name.
fn light_param_len(pname: GLenum) -> Option<usize> {
    match pname {
        GL_AMBIENT | GL_DIFFUSE | GL_SPECULAR | GL_POSITION => Some(4),
        GL_SPOT_DIRECTION => Some(3),
        GL_SPOT_EXPONENT
        | GL_SPOT_CUTOFF
        | GL_CONSTANT_ATTENUATION
        | GL_LINEAR_ATTENUATION
        | GL_QUADRATIC_ATTENUATION => Some(1),
        _ => None,
    }
}

fn light_param(pname: GLenum, v: [f32; 4]) -> Result<LightParam, GlError> {
    let c = Vec4::from_array(v);
    Ok(match pname {
        GL_AMBIENT => LightParam::Ambient(c),
        GL_DIFFUSE => LightParam::Diffuse(c),
        GL_SPECULAR => LightParam::Specular(c),
        GL_POSITION => LightParam::Position(c),
        GL_SPOT_DIRECTION => LightParam::SpotDirection(Vec3::new(v[0], v[1], v[2])),
        GL_SPOT_EXPONENT => LightParam::SpotExponent(v[0]),
        GL_SPOT_CUTOFF => LightParam::SpotCutoff(v[0]),
        GL_CONSTANT_ATTENUATION => LightParam::ConstantAttenuation(v[0]),
        GL_LINEAR_ATTENUATION => LightParam::LinearAttenuation(v[0]),
        GL_QUADRATIC_ATTENUATION => LightParam::QuadraticAttenuation(v[0]),
        _ => return Err(GlError::InvalidEnum),
    })
}

fn light_index(light: GLenum) -> Result<usize, GlError> {
    let i = light.wrapping_sub(GL_LIGHT0) as usize;
    if i < 8 {
        Ok(i)
    } else {
        Err(GlError::InvalidEnum)
    }
}

/// Whether integer values of `pname` are colours (mapped by table 2.9) rather than plain numbers.
fn is_color(pname: GLenum) -> bool {
    matches!(
        pname,
        GL_AMBIENT
            | GL_DIFFUSE
            | GL_SPECULAR
            | GL_EMISSION
            | GL_AMBIENT_AND_DIFFUSE
            | GL_LIGHT_MODEL_AMBIENT
    )
}

/// Reads a parameter vector of `len(pname)` values.
///
/// # Safety
/// `p` must be null or point to as many values as `pname` takes.
unsafe fn read_params<T: Copy>(
    p: *const T,
    pname: GLenum,
    len: impl Fn(GLenum) -> Option<usize>,
    conv: impl Fn(T, bool) -> f32,
) -> Result<[f32; 4], GlError> {
    let n = len(pname).ok_or(GlError::InvalidEnum)?;
    if p.is_null() {
        return Err(GlError::InvalidValue);
    }
    let mut out = [0.0, 0.0, 0.0, 1.0];
    for (k, o) in out.iter_mut().enumerate().take(n) {
        // SAFETY: p holds n values per the caller's contract; k < n.
        *o = conv(unsafe { p.add(k).read_unaligned() }, is_color(pname));
    }
    Ok(out)
}

fn int_param(v: GLint, color: bool) -> f32 {
    if color {
        v.unit()
    } else {
        v as f32
    }
}

fn set_light(name: &str, light: GLenum, pname: GLenum, v: Result<[f32; 4], GlError>) {
    command(name, move |c| {
        let i = light_index(light)?;
        let param = light_param(pname, v?)?;
        c.light(i, param)
    })
}

fn scalar_only(pname: GLenum) -> Result<(), GlError> {
    match light_param_len(pname) {
        Some(1) => Ok(()),
        _ => Err(GlError::InvalidEnum),
    }
}

#[no_mangle]
pub extern "C" fn glLightf(light: GLenum, pname: GLenum, param: GLfloat) {
    set_light(
        "glLightf",
        light,
        pname,
        scalar_only(pname).map(|_| [param, 0.0, 0.0, 1.0]),
    )
}

#[no_mangle]
pub extern "C" fn glLighti(light: GLenum, pname: GLenum, param: GLint) {
    set_light(
        "glLighti",
        light,
        pname,
        scalar_only(pname).map(|_| [param as f32, 0.0, 0.0, 1.0]),
    )
}

/// # Safety
/// `params` must be null or point to the values `pname` takes.
#[no_mangle]
pub unsafe extern "C" fn glLightfv(light: GLenum, pname: GLenum, params: *const GLfloat) {
    // SAFETY: forwarded caller contract.
    let v = unsafe { read_params(params, pname, light_param_len, |x, _| x) };
    set_light("glLightfv", light, pname, v)
}

/// # Safety
/// `params` must be null or point to the values `pname` takes.
#[no_mangle]
pub unsafe extern "C" fn glLightiv(light: GLenum, pname: GLenum, params: *const GLint) {
    // SAFETY: forwarded caller contract.
    let v = unsafe { read_params(params, pname, light_param_len, int_param) };
    set_light("glLightiv", light, pname, v)
}

/// The stored value of a light parameter (eye coordinates for position and direction).
fn get_light(
    light: GLenum,
    pname: GLenum,
) -> impl FnOnce(&mut crate::core::Context) -> Result<Option<([f32; 4], usize)>, GlError> {
    move |c| {
        let i = light_index(light)?;
        let n = light_param_len(pname).ok_or(GlError::InvalidEnum)?;
        let l = &c.lighting().lights[i];
        let v = match pname {
            GL_AMBIENT => l.ambient.to_array(),
            GL_DIFFUSE => l.diffuse.to_array(),
            GL_SPECULAR => l.specular.to_array(),
            GL_POSITION => l.position.to_array(),
            GL_SPOT_DIRECTION => l.spot_direction.extend(0.0).to_array(),
            GL_SPOT_EXPONENT => [l.spot_exponent, 0.0, 0.0, 0.0],
            GL_SPOT_CUTOFF => [l.spot_cutoff, 0.0, 0.0, 0.0],
            GL_CONSTANT_ATTENUATION => [l.constant_attenuation, 0.0, 0.0, 0.0],
            GL_LINEAR_ATTENUATION => [l.linear_attenuation, 0.0, 0.0, 0.0],
            _ => [l.quadratic_attenuation, 0.0, 0.0, 0.0],
        };
        Ok(Some((v, n)))
    }
}

/// Float colour to integer for queries (section 6.1.2: the inverse of table 2.9's
/// mapping of [-1, 1] onto the integer range). The spec's `((2^32 - 1) c - 1) / 2`
/// leaves rounding open (it puts 0 at -0.5); Mesa computes `(2^31 - 1) c` truncated
/// towards zero, which keeps 0 at 0 and ±1 at ±(2^31 - 1), and gl_lite answers as
/// Mesa does.
pub(crate) fn color_to_int(c: f32) -> GLint {
    // `as` saturates and maps NaN to 0.
    (2147483647.0 * c as f64) as GLint
}

/// Writes `n` values to `out`.
///
/// # Safety
/// `out` must be null or writable for `n` values.
unsafe fn write_out<T: Copy>(out: *mut T, vals: &[T]) {
    if out.is_null() {
        return;
    }
    for (k, v) in vals.iter().enumerate() {
        // SAFETY: out is writable for vals.len() values per the caller's contract.
        unsafe { out.add(k).write_unaligned(*v) };
    }
}

/// A `glGetLight*`/`glGetMaterial*` entry point: a null `params` is
/// `GL_INVALID_VALUE`; otherwise `get`'s values, converted by `conv`, are written.
///
/// # Safety
/// `params` must be null or writable for the values `get` returns.
unsafe fn answer<T: Copy>(
    name: &str,
    params: *mut T,
    get: impl FnOnce(&mut crate::core::Context) -> Result<Option<([f32; 4], usize)>, GlError>,
    conv: impl Fn(f32) -> T,
) {
    let r = outside(name, |c| {
        if params.is_null() {
            return Err(GlError::InvalidValue);
        }
        get(c)
    });
    if let Some((v, n)) = r {
        let vals: Vec<T> = v[..n].iter().map(|&x| conv(x)).collect();
        // SAFETY: forwarded caller contract.
        unsafe { write_out(params, &vals) };
    }
}

/// Integer form of a queried value: colours with the `[-1, 1]` mapping
/// (section 6.1.2), everything else rounded.
fn int_of(pname: GLenum, x: f32) -> GLint {
    if is_color(pname) {
        color_to_int(x)
    } else {
        x.round() as GLint
    }
}

/// # Safety
/// `params` must be null or writable for the values `pname` returns.
#[no_mangle]
pub unsafe extern "C" fn glGetLightfv(light: GLenum, pname: GLenum, params: *mut GLfloat) {
    // SAFETY: forwarded caller contract.
    unsafe { answer("glGetLightfv", params, get_light(light, pname), |v| v) }
}

/// # Safety
/// `params` must be null or writable for the values `pname` returns.
#[no_mangle]
pub unsafe extern "C" fn glGetLightiv(light: GLenum, pname: GLenum, params: *mut GLint) {
    // SAFETY: forwarded caller contract.
    unsafe {
        answer("glGetLightiv", params, get_light(light, pname), |x| {
            int_of(pname, x)
        })
    }
}

fn material_param_len(pname: GLenum) -> Option<usize> {
    match pname {
        GL_AMBIENT | GL_DIFFUSE | GL_SPECULAR | GL_EMISSION | GL_AMBIENT_AND_DIFFUSE => Some(4),
        GL_SHININESS => Some(1),
        GL_COLOR_INDEXES => Some(3),
        _ => None,
    }
}

fn set_material(name: &str, face: GLenum, pname: GLenum, v: Result<[f32; 4], GlError>) {
    with_ctx(name, |c| {
        let face = face_from_gl(face).ok_or(GlError::InvalidEnum)?;
        let v = v?;
        let col = Vec4::from_array(v);
        let param = match pname {
            GL_AMBIENT => MaterialParam::Ambient(col),
            GL_DIFFUSE => MaterialParam::Diffuse(col),
            GL_SPECULAR => MaterialParam::Specular(col),
            GL_EMISSION => MaterialParam::Emission(col),
            GL_AMBIENT_AND_DIFFUSE => MaterialParam::AmbientAndDiffuse(col),
            GL_SHININESS => MaterialParam::Shininess(v[0]),
            GL_COLOR_INDEXES => return Ok(()), // colour-index lighting: accepted, no effect in RGBA mode
            _ => return Err(GlError::InvalidEnum),
        };
        c.material_command(face, param)
    })
}

#[no_mangle]
pub extern "C" fn glMaterialf(face: GLenum, pname: GLenum, param: GLfloat) {
    let v = if pname == GL_SHININESS {
        Ok([param, 0.0, 0.0, 1.0])
    } else {
        Err(GlError::InvalidEnum)
    };
    set_material("glMaterialf", face, pname, v)
}

#[no_mangle]
pub extern "C" fn glMateriali(face: GLenum, pname: GLenum, param: GLint) {
    glMaterialf(face, pname, param as f32)
}

/// # Safety
/// `params` must be null or point to the values `pname` takes.
#[no_mangle]
pub unsafe extern "C" fn glMaterialfv(face: GLenum, pname: GLenum, params: *const GLfloat) {
    // SAFETY: forwarded caller contract.
    let v = unsafe { read_params(params, pname, material_param_len, |x, _| x) };
    set_material("glMaterialfv", face, pname, v)
}

/// # Safety
/// `params` must be null or point to the values `pname` takes.
#[no_mangle]
pub unsafe extern "C" fn glMaterialiv(face: GLenum, pname: GLenum, params: *const GLint) {
    // SAFETY: forwarded caller contract.
    let v = unsafe { read_params(params, pname, material_param_len, int_param) };
    set_material("glMaterialiv", face, pname, v)
}

fn get_material(
    face: GLenum,
    pname: GLenum,
) -> impl FnOnce(&mut crate::core::Context) -> Result<Option<([f32; 4], usize)>, GlError> {
    move |c| {
        let m = match face {
            GL_FRONT => &c.lighting().materials.front,
            GL_BACK => &c.lighting().materials.back,
            _ => return Err(GlError::InvalidEnum),
        };
        Ok(Some(match pname {
            GL_AMBIENT => (m.ambient.to_array(), 4),
            GL_DIFFUSE => (m.diffuse.to_array(), 4),
            GL_SPECULAR => (m.specular.to_array(), 4),
            GL_EMISSION => (m.emission.to_array(), 4),
            GL_SHININESS => ([m.shininess, 0.0, 0.0, 0.0], 1),
            GL_COLOR_INDEXES => ([0.0, 1.0, 1.0, 0.0], 3),
            _ => return Err(GlError::InvalidEnum),
        }))
    }
}

/// # Safety
/// `params` must be null or writable for the values `pname` returns.
#[no_mangle]
pub unsafe extern "C" fn glGetMaterialfv(face: GLenum, pname: GLenum, params: *mut GLfloat) {
    // SAFETY: forwarded caller contract.
    unsafe { answer("glGetMaterialfv", params, get_material(face, pname), |v| v) }
}

/// # Safety
/// `params` must be null or writable for the values `pname` returns.
#[no_mangle]
pub unsafe extern "C" fn glGetMaterialiv(face: GLenum, pname: GLenum, params: *mut GLint) {
    // SAFETY: forwarded caller contract.
    unsafe {
        answer("glGetMaterialiv", params, get_material(face, pname), |x| {
            int_of(pname, x)
        })
    }
}

fn model_param_len(pname: GLenum) -> Option<usize> {
    match pname {
        GL_LIGHT_MODEL_AMBIENT => Some(4),
        GL_LIGHT_MODEL_LOCAL_VIEWER | GL_LIGHT_MODEL_TWO_SIDE | GL_LIGHT_MODEL_COLOR_CONTROL => {
            Some(1)
        }
        _ => None,
    }
}

fn set_model(name: &str, pname: GLenum, v: Result<[f32; 4], GlError>) {
    command(name, move |c| {
        let v = v?;
        match pname {
            GL_LIGHT_MODEL_AMBIENT => c.lighting_mut().model.ambient = Vec4::from_array(v),
            GL_LIGHT_MODEL_LOCAL_VIEWER => c.lighting_mut().model.local_viewer = v[0] != 0.0,
            GL_LIGHT_MODEL_TWO_SIDE => c.lighting_mut().model.two_side = v[0] != 0.0,
            GL_LIGHT_MODEL_COLOR_CONTROL => {
                let sep = match v[0] as u32 {
                    GL_SINGLE_COLOR => false,
                    GL_SEPARATE_SPECULAR_COLOR => true,
                    _ => return Err(GlError::InvalidEnum),
                };
                c.lighting_mut().model.separate_specular = sep;
            }
            _ => return Err(GlError::InvalidEnum),
        }
        Ok(())
    })
}

fn model_scalar(pname: GLenum, v: f32) -> Result<[f32; 4], GlError> {
    match model_param_len(pname) {
        Some(1) => Ok([v, 0.0, 0.0, 1.0]),
        _ => Err(GlError::InvalidEnum),
    }
}

#[no_mangle]
pub extern "C" fn glLightModelf(pname: GLenum, param: GLfloat) {
    set_model("glLightModelf", pname, model_scalar(pname, param))
}

#[no_mangle]
pub extern "C" fn glLightModeli(pname: GLenum, param: GLint) {
    set_model("glLightModeli", pname, model_scalar(pname, param as f32))
}

/// # Safety
/// `params` must be null or point to the values `pname` takes.
#[no_mangle]
pub unsafe extern "C" fn glLightModelfv(pname: GLenum, params: *const GLfloat) {
    // SAFETY: forwarded caller contract.
    let v = unsafe { read_params(params, pname, model_param_len, |x, _| x) };
    set_model("glLightModelfv", pname, v)
}

/// # Safety
/// `params` must be null or point to the values `pname` takes.
#[no_mangle]
pub unsafe extern "C" fn glLightModeliv(pname: GLenum, params: *const GLint) {
    // SAFETY: forwarded caller contract.
    let v = unsafe { read_params(params, pname, model_param_len, int_param) };
    set_model("glLightModeliv", pname, v)
}

#[no_mangle]
pub extern "C" fn glColorMaterial(face: GLenum, mode: GLenum) {
    command("glColorMaterial", move |c| {
        let face = face_from_gl(face).ok_or(GlError::InvalidEnum)?;
        let mode = ColorMaterialMode::from_gl(mode).ok_or(GlError::InvalidEnum)?;
        c.color_material(face, mode);
        Ok(())
    })
}
