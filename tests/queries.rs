//! The `glGet*` entry points of textures and lighting through the C ABI: each
//! integer and float form answers with the conversions section 6.1.2 names
//! (colours map [-1, 1] to the full integer range, other floats round), and a
//! null `params` or a bad enum raises the error the spec names and writes nothing.

use gl_lite::ffi::gl::light::*;
use gl_lite::ffi::gl::state::glGetError;
use gl_lite::ffi::gl::texture::*;
use gl_lite::ffi::osmesa::*;
use std::ptr::{null, null_mut};

const GL_NO_ERROR: u32 = 0;
const GL_INVALID_ENUM: u32 = 0x0500;
const GL_INVALID_VALUE: u32 = 0x0501;
const GL_UNSIGNED_BYTE: u32 = 0x1401;
const GL_RGBA: u32 = 0x1908;
const OSMESA_RGBA: u32 = GL_RGBA;
const GL_TEXTURE_2D: u32 = 0x0DE1;
const GL_TEXTURE_ENV: u32 = 0x2300;
const GL_TEXTURE_ENV_MODE: u32 = 0x2200;
const GL_TEXTURE_ENV_COLOR: u32 = 0x2201;
const GL_DECAL: u32 = 0x2101;
const GL_S: u32 = 0x2000;
const GL_TEXTURE_GEN_MODE: u32 = 0x2500;
const GL_OBJECT_PLANE: u32 = 0x2501;
const GL_SPHERE_MAP: u32 = 0x2402;
const GL_TEXTURE_PRIORITY: u32 = 0x8066;
const GL_TEXTURE_MIN_FILTER: u32 = 0x2801;
const GL_NEAREST: u32 = 0x2600;
const GL_TEXTURE_WIDTH: u32 = 0x1000;
const GL_LIGHT0: u32 = 0x4000;
const GL_DIFFUSE: u32 = 0x1201;
const GL_SPOT_CUTOFF: u32 = 0x1206;
const GL_FRONT: u32 = 0x0404;
const GL_SHININESS: u32 = 0x1601;
const GL_EMISSION: u32 = 0x1600;

/// A current 4x4 RGBA context for the duration of `f`.
fn with_context(f: impl FnOnce()) {
    let mut buf = vec![0u8; 4 * 4 * 4];
    let ctx = OSMesaCreateContextExt(OSMESA_RGBA, 16, 0, 0, null_mut());
    assert!(!ctx.is_null());
    // SAFETY: buf holds 4x4 RGBA8 pixels and outlives the context's use of it.
    let ok = unsafe { OSMesaMakeCurrent(ctx, buf.as_mut_ptr().cast(), GL_UNSIGNED_BYTE, 4, 4) };
    assert_eq!(ok, 1);
    f();
    // SAFETY: ctx came from OSMesaCreateContextExt and is destroyed once.
    unsafe { OSMesaDestroyContext(ctx) };
}

fn error() -> u32 {
    glGetError()
}

#[test]
fn texture_env_queries_convert_per_form() {
    with_context(|| {
        glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_DECAL as i32);
        let color = [0.5f32, 0.0, 1.0, 0.25];
        // SAFETY: four floats.
        unsafe { glTexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, color.as_ptr()) };
        let (mut i, mut f) = ([7i32; 4], [7.0f32; 4]);
        // SAFETY: each buffer holds four values.
        unsafe {
            glGetTexEnviv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, i.as_mut_ptr());
            glGetTexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, f.as_mut_ptr());
        }
        assert_eq!((i[0], f[0]), (GL_DECAL as i32, GL_DECAL as f32));
        assert_eq!(&i[1..], &[7, 7, 7], "a one-value query writes one value");
        // SAFETY: each buffer holds four values.
        unsafe {
            glGetTexEnviv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, i.as_mut_ptr());
            glGetTexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, f.as_mut_ptr());
        }
        assert_eq!(f, color);
        // Section 6.1.2 as Mesa computes it: (2^31 - 1) c truncated, so 1 -> i32::MAX, 0 -> 0.
        assert_eq!(i, [1073741823, 0, 2147483647, 536870911]);
        assert_eq!(error(), GL_NO_ERROR);

        // Bad enum first, then null: both leave the buffer alone.
        let mut j = [9i32; 4];
        // SAFETY: j holds four values; null is the case under test.
        unsafe {
            glGetTexEnviv(GL_TEXTURE_ENV, 0x1234, j.as_mut_ptr());
            assert_eq!(error(), GL_INVALID_ENUM);
            glGetTexEnviv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, null_mut());
            assert_eq!(error(), GL_INVALID_VALUE);
        }
        assert_eq!(j, [9; 4]);
    });
}

#[test]
fn texture_gen_queries_in_three_types() {
    with_context(|| {
        glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_SPHERE_MAP as i32);
        let plane = [1.5f64, -2.0, 0.25, 4.0];
        // SAFETY: four doubles.
        unsafe { glTexGendv(GL_S, GL_OBJECT_PLANE, plane.as_ptr()) };
        let (mut i, mut f, mut d) = ([0i32; 4], [0f32; 4], [0f64; 4]);
        // SAFETY: each buffer holds four values.
        unsafe {
            glGetTexGeniv(GL_S, GL_TEXTURE_GEN_MODE, i.as_mut_ptr());
            glGetTexGendv(GL_S, GL_TEXTURE_GEN_MODE, d.as_mut_ptr());
        }
        assert_eq!((i[0], d[0]), (GL_SPHERE_MAP as i32, GL_SPHERE_MAP as f64));
        // SAFETY: each buffer holds four values.
        unsafe {
            glGetTexGeniv(GL_S, GL_OBJECT_PLANE, i.as_mut_ptr());
            glGetTexGenfv(GL_S, GL_OBJECT_PLANE, f.as_mut_ptr());
            glGetTexGendv(GL_S, GL_OBJECT_PLANE, d.as_mut_ptr());
        }
        assert_eq!(f, [1.5, -2.0, 0.25, 4.0]);
        assert_eq!(d, plane);
        // A plane is not a colour: its integers are the values truncated.
        assert_eq!(i, [1, -2, 0, 4]);
        assert_eq!(error(), GL_NO_ERROR);
        // SAFETY: null is the case under test.
        unsafe { glGetTexGenfv(GL_S, GL_OBJECT_PLANE, null_mut()) };
        assert_eq!(error(), GL_INVALID_VALUE);
    });
}

#[test]
fn texture_parameter_and_level_queries() {
    with_context(|| {
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST as i32);
        glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_PRIORITY, 0.5);
        let texels = [255u8; 8 * 4 * 4];
        // SAFETY: texels holds an 8x4 RGBA8 image.
        unsafe {
            glTexImage2D(
                GL_TEXTURE_2D,
                0,
                GL_RGBA as i32,
                8,
                4,
                0,
                GL_RGBA,
                GL_UNSIGNED_BYTE,
                texels.as_ptr().cast(),
            )
        };
        let (mut i, mut f) = ([0i32; 4], [0f32; 4]);
        // SAFETY: each buffer holds four values.
        unsafe {
            glGetTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, i.as_mut_ptr());
            glGetTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, f.as_mut_ptr());
        }
        assert_eq!((i[0], f[0]), (GL_NEAREST as i32, GL_NEAREST as f32));
        // The priority is a clamped float; its integer form maps [0, 1] as a colour.
        // SAFETY: each buffer holds four values.
        unsafe {
            glGetTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_PRIORITY, i.as_mut_ptr());
            glGetTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_PRIORITY, f.as_mut_ptr());
        }
        assert_eq!((i[0], f[0]), (1073741823, 0.5));
        // SAFETY: each buffer holds four values.
        unsafe {
            glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_WIDTH, i.as_mut_ptr());
            glGetTexLevelParameterfv(GL_TEXTURE_2D, 0, GL_TEXTURE_WIDTH, f.as_mut_ptr());
        }
        assert_eq!((i[0], f[0]), (8, 8.0));
        assert_eq!(error(), GL_NO_ERROR);
        // SAFETY: null is the case under test.
        unsafe { glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_WIDTH, null_mut()) };
        assert_eq!(error(), GL_INVALID_VALUE);
        // SAFETY: i holds four values.
        unsafe { glGetTexLevelParameteriv(GL_TEXTURE_2D, -1, GL_TEXTURE_WIDTH, i.as_mut_ptr()) };
        assert_eq!(error(), GL_INVALID_VALUE);
    });
}

#[test]
fn light_and_material_queries_convert_colours_and_round_scalars() {
    with_context(|| {
        let diffuse = [0.5f32, 0.25, 1.0, -0.5];
        // SAFETY: four floats.
        unsafe { glLightfv(GL_LIGHT0, GL_DIFFUSE, diffuse.as_ptr()) };
        glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 44.6);
        let (mut i, mut f) = ([0i32; 4], [0f32; 4]);
        // SAFETY: each buffer holds four values.
        unsafe {
            glGetLightiv(GL_LIGHT0, GL_DIFFUSE, i.as_mut_ptr());
            glGetLightfv(GL_LIGHT0, GL_DIFFUSE, f.as_mut_ptr());
        }
        assert_eq!(f, diffuse);
        assert_eq!(i, [1073741823, 536870911, 2147483647, -1073741823]);
        // SAFETY: i holds four values.
        unsafe { glGetLightiv(GL_LIGHT0, GL_SPOT_CUTOFF, i.as_mut_ptr()) };
        assert_eq!(i[0], 45, "a non-colour float rounds to the nearest integer");

        glMaterialf(GL_FRONT, GL_SHININESS, 12.4);
        let emission = [0.0f32, 1.0, 0.5, 1.0];
        // SAFETY: four floats.
        unsafe { glMaterialfv(GL_FRONT, GL_EMISSION, emission.as_ptr()) };
        // SAFETY: each buffer holds four values.
        unsafe {
            glGetMaterialiv(GL_FRONT, GL_SHININESS, i.as_mut_ptr());
            glGetMaterialfv(GL_FRONT, GL_EMISSION, f.as_mut_ptr());
        }
        assert_eq!(i[0], 12);
        assert_eq!(f, emission);
        // SAFETY: i holds four values.
        unsafe { glGetMaterialiv(GL_FRONT, GL_EMISSION, i.as_mut_ptr()) };
        assert_eq!(i, [0, 2147483647, 1073741823, 2147483647]);
        assert_eq!(error(), GL_NO_ERROR);

        let mut j = [3i32; 4];
        // SAFETY: j holds four values; null is the case under test.
        unsafe {
            glGetLightiv(GL_LIGHT0 + 8, GL_DIFFUSE, j.as_mut_ptr());
            assert_eq!(error(), GL_INVALID_ENUM);
            glGetMaterialfv(GL_FRONT, GL_DIFFUSE, null_mut());
            assert_eq!(error(), GL_INVALID_VALUE);
        }
        assert_eq!(j, [3; 4]);
        let _ = null::<u8>();
    });
}
