//! Texturing (OpenGL 1.5, section 3.8, and texture coordinate generation of
//! section 2.11.4): texture objects and their images, parameters, the texture
//! environment, coordinate generation and sampling.
//!
//! The rasterizer uses three things from here:
//! * [`TextureState::sampler`] (or [`TextureState::active_sampler`]) for the
//!   [`Sampler`] of the enabled, complete texture, and [`Sampler::sample_rho2`] /
//!   [`Sampler::sample`] per fragment;
//! * [`tex_env`] to combine the fragment colour with the texture colour;
//! * [`TextureState::texgen`] per vertex for the generated coordinates.
//!
//! Submodules: [`format`](mod@format) (internal formats, unpacking), [`object`] (texture
//! objects, completeness), [`sample`] (filters with llvmpipe's arithmetic),
//! [`env`](mod@env) (texture functions), [`gen`] (coordinate generation) and [`mipmap`]
//! (`gluBuild2DMipmaps`' filters).

pub mod env;
pub mod format;
pub mod gen;
pub mod mipmap;
pub mod object;
pub mod sample;
#[cfg(test)]
mod tests;

pub use env::{tex_env, EnvMode, TexEnv};
pub use format::{BaseFormat, ClientImage, PixelFormat, PixelType, Pixels, TexFormat, TexImage};
pub use gen::{GenCoord, GenMode, TexGen};
pub use mipmap::{build_mipmaps, GluImage};
pub use object::{
    Filter, MinFilter, MipFilter, Target, TexParams, TextureObject, Wrap, MAX_LEVELS,
    MAX_TEXTURE_SIZE,
};
pub use sample::Sampler;

use super::error::{GlError, GlResult};
use crate::raster::framebuffer::Framebuffer;
use glam::{Mat4, Vec3, Vec4};
use std::collections::HashMap;

/// A `glTexParameter` setting, decoded.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum TexParam {
    MinFilter(MinFilter),
    MagFilter(Filter),
    WrapS(Wrap),
    WrapT(Wrap),
    WrapR(Wrap),
    BorderColor(Vec4),
    Priority(f32),
    MinLod(f32),
    MaxLod(f32),
    BaseLevel(i32),
    MaxLevel(i32),
    GenerateMipmap(bool),
}

/// What `glPushAttrib(GL_TEXTURE_BIT)` saves besides the enables (section 6.1.14):
/// bindings, environment, coordinate generation and the bound objects' parameters.
#[derive(Clone, Debug, PartialEq)]
pub struct TextureAttrib {
    pub binding_1d: u32,
    pub binding_2d: u32,
    pub params_1d: TexParams,
    pub params_2d: TexParams,
    pub env: TexEnv,
    pub gen: TexGen,
}

/// All texture state of a context (one texture unit).
#[derive(Debug)]
pub struct TextureState {
    objects: HashMap<u32, TextureObject>,
    default_1d: TextureObject,
    default_2d: TextureObject,
    /// `GL_PROXY_TEXTURE_1D` / `_2D`: only sizes and formats matter.
    proxy_1d: TextureObject,
    proxy_2d: TextureObject,
    binding_1d: u32,
    binding_2d: u32,
    next_name: u32,
    /// `glTexEnv` state.
    pub env: TexEnv,
    /// `glTexGen` state (the enables are `Cap::Other(GL_TEXTURE_GEN_S..Q)`).
    pub gen: TexGen,
}

impl Default for TextureState {
    fn default() -> Self {
        TextureState {
            objects: HashMap::new(),
            default_1d: TextureObject::new(Some(Target::Tex1D)),
            default_2d: TextureObject::new(Some(Target::Tex2D)),
            proxy_1d: TextureObject::new(Some(Target::Tex1D)),
            proxy_2d: TextureObject::new(Some(Target::Tex2D)),
            binding_1d: 0,
            binding_2d: 0,
            next_name: 1,
            env: TexEnv::default(),
            gen: TexGen::default(),
        }
    }
}

/// Whether `v` is 0 or a power of two.
fn pow2_or_zero(v: usize) -> bool {
    v == 0 || v.is_power_of_two()
}

/// The size checks of `glTexImage` (section 3.8.1) for a level of `width` x `height`
/// including `border` (`height` is 1 for 1D, which has no border rows).
pub fn check_image_size(
    target: Target,
    level: i32,
    width: i32,
    height: i32,
    border: i32,
) -> GlResult {
    if level < 0 || level as usize >= MAX_LEVELS {
        return Err(GlError::InvalidValue);
    }
    if border != 0 && border != 1 {
        return Err(GlError::InvalidValue);
    }
    let max = (MAX_TEXTURE_SIZE >> level) as i32;
    let inner = |v: i32| v - 2 * border;
    let ok = |v: i32| v >= 2 * border && inner(v) <= max && pow2_or_zero(inner(v) as usize);
    if !ok(width) {
        return Err(GlError::InvalidValue);
    }
    if target == Target::Tex2D && !ok(height) {
        return Err(GlError::InvalidValue);
    }
    if target == Target::Tex1D && height != 1 {
        return Err(GlError::InvalidValue);
    }
    Ok(())
}

/// RGBA8 pixels of the framebuffer rectangle at (`x`, `y`) (window coordinates,
/// bottom row first) for `glCopyTexImage`; pixels outside the framebuffer read as 0.
pub fn read_framebuffer(
    fb: &Framebuffer,
    x: i32,
    y: i32,
    width: usize,
    height: usize,
) -> ClientImage {
    let mut px = Vec::with_capacity(width * height);
    for j in 0..height as i32 {
        for i in 0..width as i32 {
            let (fx, fy) = (x + i, y + j);
            if fx < 0 || fy < 0 || fx >= fb.width || fy >= fb.height {
                px.push([0, 0, 0, 0]);
            } else {
                px.push(fb.color[(fy * fb.width + fx) as usize]);
            }
        }
    }
    ClientImage::from_rgba8(width, height, px)
}

/// The next level of `img` for `GL_GENERATE_MIPMAP`: each texel the linear-filtered
/// sample at the centre of the 2x2 block it replaces (two 8-bit lerps of weight 1/2).
fn downsample(img: &TexImage) -> TexImage {
    let (w, h) = (img.width, img.height);
    let (ow, oh) = ((w / 2).max(1), (h / 2).max(1));
    let mut px = Vec::with_capacity(ow * oh);
    for y in 0..oh {
        let (j0, j1) = ((2 * y).min(h - 1), (2 * y + 1).min(h - 1));
        for x in 0..ow {
            let (i0, i1) = ((2 * x).min(w - 1), (2 * x + 1).min(w - 1));
            let t = |i: usize, j: usize| img.rgba8[j * w + i];
            let lerp = |a: [u8; 4], b: [u8; 4]| -> [u8; 4] {
                std::array::from_fn(|c| sample::lerp8(128, a[c], b[c]))
            };
            px.push(lerp(lerp(t(i0, j0), t(i1, j0)), lerp(t(i0, j1), t(i1, j1))));
        }
    }
    TexImage::new(img.format, &ClientImage::from_rgba8(ow, oh, px))
}

impl TextureState {
    // ---- texture objects (section 3.8.12) ----

    /// `glGenTextures`: `n` names not in use. They name no object until bound.
    pub fn gen_names(&mut self, n: usize) -> Vec<u32> {
        let mut out = Vec::with_capacity(n);
        while out.len() < n {
            let name = self.next_name;
            self.next_name = self.next_name.checked_add(1).unwrap_or(1);
            if name != 0 && !self.objects.contains_key(&name) {
                self.objects.insert(name, TextureObject::new(None));
                out.push(name);
            }
        }
        out
    }

    /// `glDeleteTextures`: deleting a bound texture binds the default one instead; 0 is ignored.
    pub fn delete(&mut self, names: &[u32]) {
        for &name in names {
            if name == 0 || self.objects.remove(&name).is_none() {
                continue;
            }
            if self.binding_1d == name {
                self.binding_1d = 0;
            }
            if self.binding_2d == name {
                self.binding_2d = 0;
            }
        }
    }

    /// `glBindTexture`: a new name creates an object of `target`; binding an object
    /// created for the other target is `GL_INVALID_OPERATION`.
    pub fn bind(&mut self, target: Target, name: u32) -> GlResult {
        if name != 0 {
            let obj = self
                .objects
                .entry(name)
                .or_insert_with(|| TextureObject::new(None));
            match obj.target {
                None => obj.target = Some(target),
                Some(t) if t != target => return Err(GlError::InvalidOperation),
                _ => {}
            }
        }
        match target {
            Target::Tex1D => self.binding_1d = name,
            Target::Tex2D => self.binding_2d = name,
        }
        Ok(())
    }

    /// `glIsTexture`: true for names of objects that have been bound.
    pub fn is_texture(&self, name: u32) -> bool {
        name != 0 && self.objects.get(&name).is_some_and(|o| o.target.is_some())
    }

    /// `glAreTexturesResident`: every texture is resident; `GL_INVALID_VALUE` for 0 or unknown names.
    pub fn are_resident(&self, names: &[u32]) -> GlResult<bool> {
        if names.iter().any(|&n| !self.is_texture(n)) {
            return Err(GlError::InvalidValue);
        }
        Ok(true)
    }

    /// `glPrioritizeTextures`: priorities clamped to [0, 1]; 0 and unknown names are ignored.
    pub fn prioritize(&mut self, names: &[u32], priorities: &[f32]) {
        for (&n, &p) in names.iter().zip(priorities) {
            if n == 0 {
                continue;
            }
            if let Some(o) = self.objects.get_mut(&n) {
                if o.target.is_some() {
                    o.params.priority = p.clamp(0.0, 1.0);
                }
            }
        }
    }

    /// The name bound to `target` (`GL_TEXTURE_BINDING_1D` / `_2D`).
    pub fn binding(&self, target: Target) -> u32 {
        match target {
            Target::Tex1D => self.binding_1d,
            Target::Tex2D => self.binding_2d,
        }
    }

    /// The object bound to `target`.
    pub fn bound(&self, target: Target) -> &TextureObject {
        let name = self.binding(target);
        if name != 0 {
            if let Some(o) = self.objects.get(&name) {
                return o;
            }
        }
        match target {
            Target::Tex1D => &self.default_1d,
            Target::Tex2D => &self.default_2d,
        }
    }

    /// The object bound to `target`, mutably.
    pub fn bound_mut(&mut self, target: Target) -> &mut TextureObject {
        let name = self.binding(target);
        if name != 0 && self.objects.contains_key(&name) {
            return self.objects.get_mut(&name).expect("checked above");
        }
        match target {
            Target::Tex1D => &mut self.default_1d,
            Target::Tex2D => &mut self.default_2d,
        }
    }

    /// The proxy object of `target` (`GL_PROXY_TEXTURE_1D` / `_2D`).
    pub fn proxy(&self, target: Target) -> &TextureObject {
        match target {
            Target::Tex1D => &self.proxy_1d,
            Target::Tex2D => &self.proxy_2d,
        }
    }

    // ---- images (sections 3.8.1 - 3.8.3) ----

    /// `glTexImage1D`/`2D`: `img` includes the border (`border` = 0 or 1), already
    /// checked with [`check_image_size`]. Like Mesa's gallium drivers the border
    /// texels are stripped: the level stores the inner image and reports border 0.
    pub fn tex_image(
        &mut self,
        target: Target,
        level: usize,
        format: TexFormat,
        border: usize,
        img: &ClientImage,
    ) {
        let inner = if border > 0 {
            let h = if target == Target::Tex1D {
                img.height
            } else {
                img.height - 2 * border
            };
            let y = if target == Target::Tex1D { 0 } else { border };
            img.crop(border, y, img.width - 2 * border, h)
        } else {
            img.clone()
        };
        let obj = self.bound_mut(target);
        obj.levels[level] = Some(TexImage::new(format, &inner));
        self.after_image_change(target, level);
    }

    /// `glTexImage` on a proxy target: records the size and format, or clears the
    /// level when `valid` is false (the size checks failed).
    pub fn proxy_image(
        &mut self,
        target: Target,
        level: usize,
        format: TexFormat,
        width: usize,
        height: usize,
        valid: bool,
    ) {
        let obj = match target {
            Target::Tex1D => &mut self.proxy_1d,
            Target::Tex2D => &mut self.proxy_2d,
        };
        if level >= MAX_LEVELS {
            return;
        }
        obj.levels[level] = valid.then(|| TexImage {
            width,
            height,
            format,
            rgba8: Vec::new(),
            hi: Vec::new(),
        });
    }

    /// The errors of `glTexSubImage` (section 3.8.2) for a `w` x `h` region at
    /// (`x`, `y`) of `level` of the bound `target`: `GL_INVALID_VALUE` for a bad
    /// level or a region outside the image, `GL_INVALID_OPERATION` for a level
    /// that has no image.
    pub fn check_sub_image(
        &self,
        target: Target,
        level: i32,
        x: i32,
        y: i32,
        w: impl Into<i64>,
        h: impl Into<i64>,
    ) -> GlResult {
        if level < 0 || level as usize >= MAX_LEVELS {
            return Err(GlError::InvalidValue);
        }
        let t = self
            .bound(target)
            .level(level as usize)
            .ok_or(GlError::InvalidOperation)?;
        let (w, h) = (w.into(), h.into());
        if x < 0
            || y < 0
            || w < 0
            || h < 0
            || x as i64 + w > t.width as i64
            || y as i64 + h > t.height as i64
        {
            return Err(GlError::InvalidValue);
        }
        Ok(())
    }

    /// `glTexSubImage`: `GL_INVALID_OPERATION` if the level is not defined,
    /// `GL_INVALID_VALUE` if the rectangle is not inside it.
    pub fn tex_sub_image(
        &mut self,
        target: Target,
        level: i32,
        x: i32,
        y: i32,
        img: &ClientImage,
    ) -> GlResult {
        self.check_sub_image(target, level, x, y, img.width as i64, img.height as i64)?;
        if img.width == 0 || img.height == 0 {
            return Ok(());
        }
        let level = level as usize;
        let t = self.bound_mut(target).levels[level]
            .as_mut()
            .ok_or(GlError::InvalidOperation)?;
        t.store(x as usize, y as usize, img);
        self.after_image_change(target, level);
        Ok(())
    }

    /// `GL_GENERATE_MIPMAP`: a change to the base level recomputes the levels below it.
    fn after_image_change(&mut self, target: Target, level: usize) {
        let obj = self.bound_mut(target);
        let p = obj.params;
        if !p.generate_mipmap || p.base_level < 0 || level != p.base_level as usize {
            return;
        }
        let Some(base) = obj.levels[level].clone() else {
            return;
        };
        let mut prev = base;
        let mut l = level;
        while (prev.width > 1 || prev.height > 1) && l + 1 < MAX_LEVELS && (l as i32) < p.max_level
        {
            let next = downsample(&prev);
            l += 1;
            obj.levels[l] = Some(next.clone());
            prev = next;
        }
    }

    // ---- parameters (section 3.8.4) ----

    /// `glTexParameter`: `GL_INVALID_VALUE` for negative base or maximum levels.
    pub fn set_param(&mut self, target: Target, param: TexParam) -> GlResult {
        let p = &mut self.bound_mut(target).params;
        match param {
            TexParam::MinFilter(f) => p.min_filter = f,
            TexParam::MagFilter(f) => p.mag_filter = f,
            TexParam::WrapS(w) => p.wrap_s = w,
            TexParam::WrapT(w) => p.wrap_t = w,
            TexParam::WrapR(w) => p.wrap_r = w,
            TexParam::BorderColor(c) => p.border_color = c.clamp(Vec4::ZERO, Vec4::ONE),
            TexParam::Priority(v) => p.priority = v.clamp(0.0, 1.0),
            TexParam::MinLod(v) => p.min_lod = v,
            TexParam::MaxLod(v) => p.max_lod = v,
            TexParam::BaseLevel(v) | TexParam::MaxLevel(v) if v < 0 => {
                return Err(GlError::InvalidValue)
            }
            TexParam::BaseLevel(v) => p.base_level = v,
            TexParam::MaxLevel(v) => p.max_level = v,
            TexParam::GenerateMipmap(b) => p.generate_mipmap = b,
        }
        Ok(())
    }

    /// The parameters of the object bound to `target`.
    pub fn params(&self, target: Target) -> &TexParams {
        &self.bound(target).params
    }

    // ---- environment (section 3.8.13) ----

    pub fn set_env_mode(&mut self, mode: EnvMode) {
        self.env.mode = mode;
    }

    /// `GL_TEXTURE_ENV_COLOR`, clamped to [0, 1].
    pub fn set_env_color(&mut self, c: Vec4) {
        self.env.color = c.clamp(Vec4::ZERO, Vec4::ONE);
    }

    // ---- coordinate generation (section 2.11.4) ----

    /// `GL_EYE_PLANE` of coordinate `i` (0..4 = s, t, r, q), given in object
    /// coordinates and stored in eye coordinates with the current modelview.
    pub fn set_eye_plane(&mut self, i: usize, plane: Vec4, modelview: &Mat4) {
        self.gen.coords[i].eye_plane = gen::eye_plane(plane, modelview);
    }

    /// The texture coordinates of a vertex with generation applied to the
    /// coordinates `enabled` (s, t, r, q); see [`TexGen::generate`].
    pub fn texgen(
        &self,
        obj: Vec4,
        eye: Vec4,
        eye_normal: Vec3,
        current: Vec4,
        enabled: [bool; 4],
    ) -> Vec4 {
        self.gen.generate(obj, eye, eye_normal, current, enabled)
    }

    // ---- sampling ----

    /// The sampler of the 2D texture when `GL_TEXTURE_2D` is enabled (`enabled_2d`)
    /// and the bound texture is complete; `None` means texturing is off (section 3.8.15).
    pub fn sampler(&self, enabled_2d: bool) -> Option<Sampler<'_>> {
        if !enabled_2d {
            return None;
        }
        Sampler::new(self.bound(Target::Tex2D), 2, self.env.lod_bias)
    }

    /// The sampler of the 1D texture when `GL_TEXTURE_1D` is enabled and complete.
    pub fn sampler_1d(&self, enabled_1d: bool) -> Option<Sampler<'_>> {
        if !enabled_1d {
            return None;
        }
        Sampler::new(self.bound(Target::Tex1D), 1, self.env.lod_bias)
    }

    /// The texture the unit uses: 2D if enabled, else 1D (section 3.8.15). If the
    /// enabled target of highest precedence is incomplete, texturing is off.
    pub fn active_sampler(&self, enabled_1d: bool, enabled_2d: bool) -> Option<Sampler<'_>> {
        if enabled_2d {
            self.sampler(true)
        } else {
            self.sampler_1d(enabled_1d)
        }
    }

    // ---- attribute stack ----

    /// The state `GL_TEXTURE_BIT` saves (the enables are saved with the other enables).
    pub fn save_attrib(&self) -> TextureAttrib {
        TextureAttrib {
            binding_1d: self.binding_1d,
            binding_2d: self.binding_2d,
            params_1d: *self.params(Target::Tex1D),
            params_2d: *self.params(Target::Tex2D),
            env: self.env,
            gen: self.gen,
        }
    }

    /// Restores [`save_attrib`](Self::save_attrib)'s state; a saved binding whose
    /// object was deleted since binds the default texture.
    pub fn restore_attrib(&mut self, a: &TextureAttrib) {
        self.env = a.env;
        self.gen = a.gen;
        for (target, name, params) in [
            (Target::Tex1D, a.binding_1d, a.params_1d),
            (Target::Tex2D, a.binding_2d, a.params_2d),
        ] {
            let exists = name == 0
                || self
                    .objects
                    .get(&name)
                    .is_some_and(|o| o.target == Some(target));
            let name = if exists { name } else { 0 };
            match target {
                Target::Tex1D => self.binding_1d = name,
                Target::Tex2D => self.binding_2d = name,
            }
            self.bound_mut(target).params = params;
        }
    }
}
