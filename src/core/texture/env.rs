//! Texture environments and texture functions (OpenGL 1.5, section 3.8.13,
//! tables 3.22 and 3.23).

use super::format::BaseFormat;
use glam::{Vec3, Vec4};

/// `GL_TEXTURE_ENV_MODE` values (`GL_COMBINE` is not implemented).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum EnvMode {
    Modulate,
    Replace,
    Decal,
    Blend,
    Add,
}

/// The texture environment of the unit (`glTexEnv`), with its initial values.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TexEnv {
    pub mode: EnvMode,
    /// `GL_TEXTURE_ENV_COLOR`, clamped to [0, 1] when set.
    pub color: Vec4,
    /// `GL_TEXTURE_LOD_BIAS` of `GL_TEXTURE_FILTER_CONTROL` (OpenGL 1.4).
    pub lod_bias: f32,
}

impl Default for TexEnv {
    fn default() -> Self {
        TexEnv {
            mode: EnvMode::Modulate,
            color: Vec4::ZERO,
            lod_bias: 0.0,
        }
    }
}

/// The texture function (tables 3.22, 3.23): combines the incoming fragment colour
/// `fragment` (Cf, Af) with the texture source colour `tex` (as a [`super::Sampler`]
/// returns it, already expanded: Ct = (L, L, L) for luminance, At = I for intensity)
/// and the environment colour `env_color` (Cc, Ac). The result is clamped to [0, 1].
///
/// `GL_DECAL` with an alpha, luminance, luminance-alpha or intensity texture is
/// undefined in the spec; like Mesa it passes the fragment colour through.
pub fn tex_env(
    mode: EnvMode,
    base: BaseFormat,
    fragment: Vec4,
    tex: Vec4,
    env_color: Vec4,
) -> Vec4 {
    use BaseFormat::*;
    let cf = fragment.truncate();
    let af = fragment.w;
    let ct = tex.truncate();
    let at = tex.w;
    let cc = env_color.truncate();
    let ac = env_color.w;
    let has_alpha = matches!(base, Alpha | LuminanceAlpha | Rgba);
    let has_color = !matches!(base, Alpha);
    // Colour and alpha of the result.
    let (c, a): (Vec3, f32) = match mode {
        EnvMode::Replace => (
            if has_color { ct } else { cf },
            if has_alpha || base == Intensity {
                at
            } else {
                af
            },
        ),
        EnvMode::Modulate => (
            if has_color { cf * ct } else { cf },
            if has_alpha || base == Intensity {
                af * at
            } else {
                af
            },
        ),
        EnvMode::Decal => match base {
            Rgb => (ct, af),
            Rgba => (lerp3(at, cf, ct), af),
            _ => (cf, af),
        },
        EnvMode::Blend => (
            if has_color { lerp3v(ct, cf, cc) } else { cf },
            match base {
                Intensity => lerp1(at, af, ac),
                _ if has_alpha => af * at,
                _ => af,
            },
        ),
        EnvMode::Add => (
            if has_color { cf + ct } else { cf },
            match base {
                Intensity => af + at,
                _ if has_alpha => af * at,
                _ => af,
            },
        ),
    };
    c.extend(a).clamp(Vec4::ZERO, Vec4::ONE)
}

/// `a (1 - t) + b t`.
fn lerp1(t: f32, a: f32, b: f32) -> f32 {
    (b - a).mul_add(t, a)
}

fn lerp3(t: f32, a: Vec3, b: Vec3) -> Vec3 {
    Vec3::new(lerp1(t, a.x, b.x), lerp1(t, a.y, b.y), lerp1(t, a.z, b.z))
}

/// Per-component `a (1 - t) + b t`.
fn lerp3v(t: Vec3, a: Vec3, b: Vec3) -> Vec3 {
    Vec3::new(
        lerp1(t.x, a.x, b.x),
        lerp1(t.y, a.y, b.y),
        lerp1(t.z, a.z, b.z),
    )
}
