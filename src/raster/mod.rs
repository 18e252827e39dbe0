//! Rasterization (OpenGL 1.5, chapter 3): triangles, lines and points in window
//! coordinates, turned into fragments that [`fragment`] tests and writes into a
//! [`framebuffer::Framebuffer`].
//!
//! Rules follow llvmpipe, the reference this project is compared with: vertex
//! positions snap to 1/256 pixel, coverage is sampled at pixel centres with
//! integer edge functions, and on a tie a pixel belongs to a triangle when it lies
//! on a left edge or a bottom edge (in GL's bottom-up window coordinates), so
//! triangles sharing an edge neither overlap nor leave a crack. Lines and points
//! are rasterized as the parallelograms and squares llvmpipe draws, through the
//! same triangle code. Every routine takes a clip rectangle, so the framebuffer
//! can be split into tiles that are rasterized independently: [`bin`] records a
//! batch's filled triangles and draws them in horizontal bands on the worker pool
//! of [`pool`] (`GL_LITE_THREADS`), with bytes identical for any thread count;
//! bands of many layers of overdraw run their colours once per pixel
//! (`deferred`).
//! Lines and points are drawn on the calling thread.

pub mod bin;
pub mod color_buffer;
mod deferred;
pub mod fragment;
pub mod frame;
pub mod framebuffer;
pub mod line;
pub mod point;
pub mod pool;
mod reject;
pub mod round;
pub mod shade;
mod small;
mod span;
#[cfg(test)]
pub(crate) mod test_rng;
pub mod triangle;

use glam::Vec4;

/// A vertex after the viewport transform, ready for rasterization.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct WinVertex {
    /// Window x, y (pixels, y up), depth in [0, 1], and 1/w_clip.
    pub x: f32,
    pub y: f32,
    pub z: f32,
    pub inv_w: f32,
    /// Primary colour (RGBA) and secondary colour (RGB, separate specular).
    pub color: Vec4,
    pub spec: Vec4,
    /// Fog coordinate (eye-space distance).
    pub fog: f32,
    /// Texture coordinate (s, t, r, q).
    pub tex: Vec4,
}

/// An inclusive-exclusive pixel rectangle `[x0, x1) x [y0, y1)`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Rect {
    pub x0: i32,
    pub y0: i32,
    pub x1: i32,
    pub y1: i32,
}

impl Rect {
    pub fn intersect(&self, o: &Rect) -> Rect {
        Rect {
            x0: self.x0.max(o.x0),
            y0: self.y0.max(o.y0),
            x1: self.x1.min(o.x1),
            y1: self.y1.min(o.y1),
        }
    }
    pub fn is_empty(&self) -> bool {
        self.x0 >= self.x1 || self.y0 >= self.y1
    }

    /// The empty rectangle at the origin.
    pub const EMPTY: Rect = Rect {
        x0: 0,
        y0: 0,
        x1: 0,
        y1: 0,
    };
}

/// The texture unit as the rasterizer applies it (OpenGL 1.5, sections 3.8.8-3.8.13):
/// the sampler of the enabled, complete texture and the texture environment.
#[derive(Clone, Copy, Debug)]
pub struct TexStage<'a> {
    pub sampler: crate::core::texture::Sampler<'a>,
    pub mode: crate::core::texture::EnvMode,
    pub env_color: Vec4,
}

/// How the colours of a primitive are interpolated.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Shading {
    /// Perspective-correct interpolation of the vertex colours.
    Smooth,
    /// One colour for the whole primitive (the provoking vertex's).
    Flat { color: Vec4, spec: Vec4 },
}

/// Twice the signed window-space area of triangle `v` (counter-clockwise
/// positive): the polygon sum `0 + ab + bc + ca` of section 3.5.1 (adding to 0
/// changes nothing but the sign of a zero area, which is discarded).
#[inline]
pub fn area3(v: [&WinVertex; 3]) -> f32 {
    area3_xy(v.map(|v| [v.x, v.y]))
}

/// [`area3`] of the window positions `xy` (the same operations, so the same value).
#[inline]
pub fn area3_xy(xy: [[f32; 2]; 3]) -> f32 {
    let cross = |a: [f32; 2], b: [f32; 2]| a[0] * b[1] - b[0] * a[1];
    cross(xy[0], xy[1]) + cross(xy[1], xy[2]) + cross(xy[2], xy[0])
}

/// Section 3.5.1: whether a polygon of (twice) signed window area `area` is
/// front-facing; `None` when it is not drawn (zero or non-finite area, or
/// culled: `cull` is the culled face when culling is enabled).
#[inline]
pub fn facing(
    area: f32,
    front_face: crate::core::types::FrontFace,
    cull: Option<crate::core::types::Face>,
) -> Option<bool> {
    use crate::core::types::{Face, FrontFace};
    if area == 0.0 || !area.is_finite() {
        return None;
    }
    let front = (area > 0.0) == (front_face == FrontFace::Ccw);
    let culled = match cull {
        None => false,
        Some(Face::Front) => front,
        Some(Face::Back) => !front,
        Some(Face::FrontAndBack) => true,
    };
    (!culled).then_some(front)
}

/// [`facing`] for one front face and cull mode, decided once for many polygons.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct FaceRule {
    /// Whether polygons of positive (counter-clockwise) and negative area are drawn.
    draw_ccw: bool,
    draw_cw: bool,
    /// Whether a counter-clockwise polygon is front-facing.
    ccw_front: bool,
}

impl FaceRule {
    pub fn new(
        front_face: crate::core::types::FrontFace,
        cull: Option<crate::core::types::Face>,
    ) -> Self {
        let ccw_front = facing(1.0, front_face, None) == Some(true);
        FaceRule {
            draw_ccw: facing(1.0, front_face, cull).is_some(),
            draw_cw: facing(-1.0, front_face, cull).is_some(),
            ccw_front,
        }
    }

    /// [`facing`] of a polygon of (twice) signed area `area`.
    #[inline]
    pub fn facing(&self, area: f32) -> Option<bool> {
        if area > 0.0 && area < f32::INFINITY {
            self.draw_ccw.then_some(self.ccw_front)
        } else if area < 0.0 && area > f32::NEG_INFINITY {
            self.draw_cw.then_some(!self.ccw_front)
        } else {
            None
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::core::types::{Face, FrontFace};

    #[test]
    fn face_rule_decides_as_facing_does() {
        let areas = [
            0.0,
            -0.0,
            1e-30,
            -1e-30,
            f32::MIN_POSITIVE / 4.0,
            -f32::MIN_POSITIVE / 4.0,
            2.5,
            -7.0,
            f32::MAX,
            f32::MIN,
            f32::INFINITY,
            f32::NEG_INFINITY,
            f32::NAN,
            -f32::NAN,
        ];
        let culls = [
            None,
            Some(Face::Front),
            Some(Face::Back),
            Some(Face::FrontAndBack),
        ];
        let mut drawn = 0;
        for front_face in [FrontFace::Ccw, FrontFace::Cw] {
            for cull in culls {
                let rule = FaceRule::new(front_face, cull);
                for a in areas {
                    let want = facing(a, front_face, cull);
                    assert_eq!(rule.facing(a), want, "{a} {front_face:?} {cull:?}");
                    drawn += want.is_some() as u32;
                }
            }
        }
        assert!(drawn > 20, "{drawn}");
    }
}
