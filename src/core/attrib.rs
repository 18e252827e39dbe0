//! The server attribute stack: `glPushAttrib`/`glPopAttrib` (OpenGL 1.5,
//! section 6.1.14, table 6.2 and the group of each state variable in 6.2).
//!
//! A push saves a copy of every group the implemented state belongs to (cheap:
//! the state is a few kilobytes); a pop restores only the groups in the mask.
//! The spec restores materials with `GL_LIGHTING_BIT`; Mesa 22.3 does not (it
//! keeps drawing with a material changed inside the push/pop pair). This follows
//! the spec.

use super::context::{Context, Current, FragmentState, MatrixMode, RasterState, Viewport};
use super::error::{GlError, GlResult};
use super::light::LightingState;
use super::rasterpos::RasterPos;
use glam::Vec4;

/// `GL_MAX_ATTRIB_STACK_DEPTH`.
pub const MAX_ATTRIB_STACK_DEPTH: usize = 16;

pub const CURRENT_BIT: u32 = 0x0000_0001;
pub const POINT_BIT: u32 = 0x0000_0002;
pub const LINE_BIT: u32 = 0x0000_0004;
pub const POLYGON_BIT: u32 = 0x0000_0008;
pub const POLYGON_STIPPLE_BIT: u32 = 0x0000_0010;
pub const LIGHTING_BIT: u32 = 0x0000_0040;
pub const FOG_BIT: u32 = 0x0000_0080;
pub const DEPTH_BUFFER_BIT: u32 = 0x0000_0100;
pub const VIEWPORT_BIT: u32 = 0x0000_0800;
pub const TRANSFORM_BIT: u32 = 0x0000_1000;
pub const ENABLE_BIT: u32 = 0x0000_2000;
pub const COLOR_BUFFER_BIT: u32 = 0x0000_4000;
pub const HINT_BIT: u32 = 0x0000_8000;
pub const LIST_BIT: u32 = 0x0002_0000;
pub const SCISSOR_BIT: u32 = 0x0008_0000;
pub const TEXTURE_BIT: u32 = 0x0004_0000;

const GL_POINT_SMOOTH: u32 = 0x0B10;
const GL_LINE_SMOOTH: u32 = 0x0B20;
const GL_LINE_STIPPLE: u32 = 0x0B24;
const GL_POLYGON_SMOOTH: u32 = 0x0B41;
const GL_POLYGON_STIPPLE: u32 = 0x0B42;
const GL_POLYGON_OFFSET: [u32; 3] = [0x2A01, 0x2A02, 0x8037];
const GL_FOG: u32 = 0x0B60;
const GL_SCISSOR_TEST: u32 = 0x0C11;
const GL_ALPHA_TEST: u32 = 0x0BC0;
const GL_BLEND: u32 = 0x0BE2;
const GL_DITHER: u32 = 0x0BD0;
const GL_COLOR_LOGIC_OP: u32 = 0x0BF2;

/// One saved attribute set.
#[derive(Clone)]
pub struct SavedAttribs {
    mask: u32,
    current: Current,
    raster_pos: RasterPos,
    raster: RasterState,
    fragment: FragmentState,
    lighting: LightingState,
    normalize: bool,
    rescale_normal: bool,
    clip_planes: [Vec4; 6],
    clip_enabled: u8,
    matrix_mode: MatrixMode,
    viewport: Viewport,
    other_caps: Vec<u32>,
    hints: Vec<(u32, u32)>,
    list_base: u32,
    texture: crate::core::texture::TextureAttrib,
}

impl Context {
    /// `glPushAttrib`.
    pub fn push_attrib(&mut self, mask: u32) -> GlResult {
        if self.attrib_stack.len() >= MAX_ATTRIB_STACK_DEPTH {
            return Err(GlError::StackOverflow);
        }
        let saved = SavedAttribs {
            mask,
            current: self.current,
            raster_pos: self.raster_pos,
            raster: self.raster,
            fragment: self.fragment,
            lighting: self.lighting().clone(),
            normalize: self.normalize,
            rescale_normal: self.rescale_normal,
            clip_planes: self.clip_planes,
            clip_enabled: self.clip_enabled,
            matrix_mode: self.matrix_mode,
            viewport: self.viewport,
            other_caps: self.other_caps().to_vec(),
            hints: self.hints().to_vec(),
            list_base: self.lists.base,
            texture: self.textures.save_attrib(),
        };
        self.attrib_stack.push(saved);
        Ok(())
    }

    /// `GL_ATTRIB_STACK_DEPTH`.
    pub fn attrib_stack_depth(&self) -> usize {
        self.attrib_stack.len()
    }

    /// `glPopAttrib`.
    pub fn pop_attrib(&mut self) -> GlResult {
        let s = self.attrib_stack.pop().ok_or(GlError::StackUnderflow)?;
        let m = s.mask;
        let has = |bit: u32| m & bit != 0;
        // Enables belonging to a group are restored with it (and all with ENABLE_BIT).
        let restore_caps = |ctx: &mut Context, caps: &[u32]| {
            for &c in caps {
                let on = s.other_caps.contains(&c);
                let _ = ctx.set_enabled(super::context::Cap::Other(c), on);
            }
        };
        if has(CURRENT_BIT) {
            self.current = s.current;
            self.raster_pos = s.raster_pos;
        }
        if has(POINT_BIT) {
            self.raster.point_size = s.raster.point_size;
            restore_caps(self, &[GL_POINT_SMOOTH]);
        }
        if has(LINE_BIT) {
            self.raster.line_width = s.raster.line_width;
            self.raster.line_stipple = s.raster.line_stipple;
            restore_caps(self, &[GL_LINE_SMOOTH, GL_LINE_STIPPLE]);
        }
        if has(POLYGON_BIT) {
            let r = &mut self.raster;
            r.cull_enabled = s.raster.cull_enabled;
            r.cull_face = s.raster.cull_face;
            r.front_face = s.raster.front_face;
            r.polygon_mode_front = s.raster.polygon_mode_front;
            r.polygon_mode_back = s.raster.polygon_mode_back;
            r.offset_factor = s.raster.offset_factor;
            r.offset_units = s.raster.offset_units;
            restore_caps(self, &[GL_POLYGON_SMOOTH, GL_POLYGON_STIPPLE]);
            restore_caps(self, &GL_POLYGON_OFFSET);
        }
        if has(POLYGON_STIPPLE_BIT) {
            self.raster.polygon_stipple = s.raster.polygon_stipple;
        }
        if has(LIGHTING_BIT) {
            *self.lighting_mut() = s.lighting.clone();
            self.raster.shade_model = s.raster.shade_model;
        }
        if has(FOG_BIT) {
            self.fragment.fog = s.fragment.fog;
            restore_caps(self, &[GL_FOG]);
        }
        if has(DEPTH_BUFFER_BIT) {
            let f = &mut self.fragment;
            f.depth_test = s.fragment.depth_test;
            f.depth_func = s.fragment.depth_func;
            f.depth_mask = s.fragment.depth_mask;
            f.clear_depth = s.fragment.clear_depth;
        }
        if has(VIEWPORT_BIT) {
            self.viewport = s.viewport;
        }
        if has(TRANSFORM_BIT) {
            self.matrix_mode = s.matrix_mode;
            self.clip_planes = s.clip_planes;
            self.clip_enabled = s.clip_enabled;
            self.normalize = s.normalize;
            self.rescale_normal = s.rescale_normal;
        }
        if has(COLOR_BUFFER_BIT) {
            let f = &mut self.fragment;
            f.alpha_func = s.fragment.alpha_func;
            f.alpha_ref = s.fragment.alpha_ref;
            f.blend_src = s.fragment.blend_src;
            f.blend_dst = s.fragment.blend_dst;
            f.blend_equation = s.fragment.blend_equation;
            f.blend_color = s.fragment.blend_color;
            f.clear_color = s.fragment.clear_color;
            f.color_mask = s.fragment.color_mask;
            restore_caps(
                self,
                &[GL_ALPHA_TEST, GL_BLEND, GL_DITHER, GL_COLOR_LOGIC_OP],
            );
        }
        if has(HINT_BIT) {
            self.set_hints(s.hints.clone());
        }
        if has(LIST_BIT) {
            self.lists.base = s.list_base;
        }
        if has(TEXTURE_BIT) {
            self.textures.restore_attrib(&s.texture);
            // The texture enables and texgen enables belong to the texture group too.
            let mut caps = vec![0x0DE0, 0x0DE1];
            caps.extend(0x0C60..=0x0C63);
            restore_caps(self, &caps);
        }
        if has(SCISSOR_BIT) {
            self.fragment.scissor = s.fragment.scissor;
            restore_caps(self, &[GL_SCISSOR_TEST]);
        }
        if has(ENABLE_BIT) {
            let enabled = s.lighting.enabled;
            let cm = s.lighting.color_material.enabled;
            let lights: Vec<bool> = s.lighting.lights.iter().map(|l| l.enabled).collect();
            let l = self.lighting_mut();
            l.enabled = enabled;
            l.color_material.enabled = cm;
            for (i, on) in lights.into_iter().enumerate() {
                l.lights[i].enabled = on;
            }
            self.normalize = s.normalize;
            self.rescale_normal = s.rescale_normal;
            self.fragment.depth_test = s.fragment.depth_test;
            self.raster.cull_enabled = s.raster.cull_enabled;
            self.clip_enabled = s.clip_enabled;
            self.set_other_caps(s.other_caps.clone());
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::core::context::Cap;
    use crate::core::light::{LightParam, MaterialParam};
    use crate::core::types::{CompareFunc, Face, PolygonMode};

    #[test]
    fn push_pop_round_trips_the_groups_in_the_mask() {
        let mut c = Context::new(8, 8, 24);
        c.set_enabled(Cap::Lighting, true).unwrap();
        c.push_attrib(ENABLE_BIT | LIGHTING_BIT | DEPTH_BUFFER_BIT)
            .unwrap();
        c.set_enabled(Cap::Lighting, false).unwrap();
        c.set_enabled(Cap::Other(0x0BE2), true).unwrap(); // GL_BLEND
        c.light(0, LightParam::SpotCutoff(45.0)).unwrap();
        c.material(Face::Front, MaterialParam::Shininess(90.0))
            .unwrap();
        c.fragment.depth_func = CompareFunc::Greater;
        c.raster.polygon_mode_front = PolygonMode::Line; // POLYGON_BIT: not saved
        c.pop_attrib().unwrap();
        assert!(c.lighting().enabled);
        assert!(!c.is_enabled(Cap::Other(0x0BE2)));
        assert_eq!(c.lighting().lights[0].spot_cutoff, 180.0);
        assert_eq!(
            c.lighting().materials.front.shininess,
            0.0,
            "the spec restores materials"
        );
        assert_eq!(c.fragment.depth_func, CompareFunc::Less);
        assert_eq!(c.raster.polygon_mode_front, PolygonMode::Line);
    }

    #[test]
    fn stack_overflow_and_underflow() {
        let mut c = Context::new(8, 8, 0);
        assert_eq!(c.pop_attrib(), Err(GlError::StackUnderflow));
        for _ in 0..MAX_ATTRIB_STACK_DEPTH {
            c.push_attrib(ENABLE_BIT).unwrap();
        }
        assert_eq!(c.push_attrib(ENABLE_BIT), Err(GlError::StackOverflow));
        assert_eq!(c.attrib_stack_depth(), MAX_ATTRIB_STACK_DEPTH);
    }
}
