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
            let fbw = self.fb.width() as usize;
            // Only the part of the bitmap inside the window: this also keeps
            // x0 + i and y0 + j from overflowing near i32::MAX.
            let cols = visible_span(x0, w, bounds.x0, bounds.x1);
            let rows_in = visible_span(y0, h, bounds.y0, bounds.y1);
            for j in rows_in {
                let Some(row) = rows.get(j) else { break };
                for i in cols.clone() {
                    if !row.get(i).copied().unwrap_or(false) {
                        continue;
                    }
                    // In range by construction: x0 + i lies in [bounds.x0, bounds.x1).
                    let (x, y) = ((x0 as i64 + i as i64) as i32, (y0 as i64 + j as i64) as i32);
                    let f = Fragment {
                        x,
                        y,
                        z: rp.win.z,
                        color: rp.color,
                        spec: Vec4::ZERO,
                        fog: 0.0,
                    };
                    ops.write(self.fb.get(), y as usize * fbw + x as usize, &f);
                }
            }
        }
        self.move_raster(xmove, ymove);
    }
}

/// The indices `k` in `0..len` whose coordinate `origin + k` lies in `lo..hi`,
/// computed in i64 so that no origin or length (up to `i32::MAX` and beyond)
/// overflows. Used by `glBitmap` and `glReadPixels` to visit only the pixels
/// inside the window.
pub fn visible_span(origin: i32, len: usize, lo: i32, hi: i32) -> std::ops::Range<usize> {
    let len = i64::try_from(len).unwrap_or(i64::MAX);
    let (o, lo, hi) = (origin as i64, lo as i64, hi as i64);
    let start = (lo - o).clamp(0, len);
    let end = (hi - o).clamp(start, len);
    start as usize..end as usize
}

#[cfg(test)]
mod tests {
    use super::visible_span;

    #[test]
    fn visible_span_clips_to_the_window() {
        assert_eq!(visible_span(0, 4, 0, 8), 0..4);
        assert_eq!(visible_span(-2, 4, 0, 8), 2..4);
        assert_eq!(visible_span(6, 4, 0, 8), 0..2);
        assert_eq!(visible_span(9, 4, 0, 8), 0..0);
        assert_eq!(visible_span(-9, 4, 0, 8), 4..4);
        assert_eq!(visible_span(3, 0, 0, 8), 0..0);
    }

    #[test]
    fn visible_span_does_not_overflow_at_the_ends_of_the_int_range() {
        // origin + len overflows i32 in each of these.
        assert!(visible_span(i32::MAX, 4, 0, 8).is_empty());
        assert!(visible_span(i32::MAX - 1, usize::MAX, 0, 8).is_empty());
        assert!(visible_span(i32::MIN, 4, 0, 8).is_empty());
        assert_eq!(
            visible_span(i32::MIN, usize::MAX, 0, 8),
            2_147_483_648..2_147_483_656
        );
        assert_eq!(
            visible_span(-5, i32::MAX as usize, i32::MIN, i32::MAX),
            0..i32::MAX as usize
        );
        assert!(visible_span(0, 4, i32::MAX, i32::MIN).is_empty());
    }
}
