//! The current raster position and bitmaps (OpenGL 1.5, sections 2.13 and 3.7).
//!
//! `glRasterPos` sends a point through the vertex pipeline: transformed,
//! clip-tested (a point outside the view volume makes the position invalid) and,
//! with lighting on, lit with the current normal and material. `glBitmap` then
//! writes fragments of the raster colour where the bitmap has ones.

use super::context::Context;
use super::lighting::{clamp01, general, normalize_or_zero};
use super::matrix::inverse_or_identity;
use crate::raster::fragment::{Fragment, FragmentOps};
use glam::{Mat3, Vec3, Vec4};

/// The current raster position.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RasterPos {
    pub valid: bool,
    /// Window coordinates (x, y, z) and the clip w.
    pub win: Vec3,
    pub color: Vec4,
    pub texcoord: Vec4,
}

impl Default for RasterPos {
    fn default() -> Self {
        RasterPos {
            valid: true,
            win: Vec3::ZERO,
            color: Vec4::ONE,
            texcoord: Vec4::new(0.0, 0.0, 0.0, 1.0),
        }
    }
}

impl Context {
    /// `glRasterPos`.
    pub fn raster_pos(&mut self, p: Vec4) {
        let mv = *self.modelview.top();
        let eye = mv * p;
        let clip = *self.projection.top() * eye;
        let inside = [clip.x, clip.y, clip.z].iter().all(|v| v.abs() <= clip.w) && clip.w > 0.0;
        let l = self.lighting();
        let color = if l.enabled {
            let n = Mat3::from_mat4(inverse_or_identity(&mv)).transpose() * self.current.normal;
            let n = if self.normalize {
                normalize_or_zero(n)
            } else {
                n
            };
            let mut m = l.materials;
            if l.color_material.enabled {
                m.apply_color(
                    l.color_material.face,
                    l.color_material.mode,
                    self.current.color,
                );
            }
            let c = general::light_vertex(&l.lights, &l.model, &m.front, eye, n);
            (c.primary + Vec4::new(c.secondary.x, c.secondary.y, c.secondary.z, 0.0)).min(Vec4::ONE)
        } else {
            clamp01(self.current.color)
        };
        let v = &self.viewport;
        let inv_w = 1.0 / clip.w;
        let ndc = clip.truncate() * inv_w;
        let win = Vec3::new(
            ndc.x * v.width as f32 * 0.5 + v.x as f32 + v.width as f32 * 0.5,
            ndc.y * v.height as f32 * 0.5 + v.y as f32 + v.height as f32 * 0.5,
            ndc.z * (v.far - v.near) * 0.5 + (v.far + v.near) * 0.5,
        );
        self.raster_pos = RasterPos {
            valid: inside && win.is_finite(),
            win,
            color,
            texcoord: self.current.texcoord,
        };
    }

    /// `glWindowPos`-style direct placement (used by `glBitmap`'s move).
    fn move_raster(&mut self, dx: f32, dy: f32) {
        self.raster_pos.win.x += dx;
        self.raster_pos.win.y += dy;
    }

    /// `glBitmap`: `rows[j][i]` is bit i of row j (row 0 at the bottom).
    #[allow(clippy::too_many_arguments)]
    pub fn bitmap(
        &mut self,
        w: usize,
        h: usize,
        xorig: f32,
        yorig: f32,
        xmove: f32,
        ymove: f32,
        rows: &[Vec<bool>],
    ) {
        if self.raster_pos.valid {
            let rp = self.raster_pos;
            let x0 = (rp.win.x - xorig).floor() as i32;
            let y0 = (rp.win.y - yorig).floor() as i32;
            let ops = FragmentOps {
                depth_func: (self.fragment.depth_test && self.fb.has_depth())
                    .then_some(self.fragment.depth_func),
                depth_write: self.fragment.depth_mask,
                color_mask: self.fragment.color_mask,
                ..FragmentOps::simple(None)
            };
            let bounds = self.fb.bounds();
            let fbw = self.fb.width as usize;
            for (j, row) in rows.iter().enumerate().take(h) {
                for (i, &bit) in row.iter().enumerate().take(w) {
                    let (x, y) = (x0 + i as i32, y0 + j as i32);
                    if !bit || x < bounds.x0 || y < bounds.y0 || x >= bounds.x1 || y >= bounds.y1 {
                        continue;
                    }
                    let f = Fragment {
                        x,
                        y,
                        z: rp.win.z,
                        color: rp.color,
                        spec: Vec4::ZERO,
                        fog: 0.0,
                    };
                    ops.write(&mut self.fb, y as usize * fbw + x as usize, &f);
                }
            }
        }
        self.move_raster(xmove, ymove);
    }
}
