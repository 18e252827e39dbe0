//! Triangle rasterization (OpenGL 1.5, section 3.5.1) with integer edge functions.
//!
//! Vertices snap to 1/256 pixel (llvmpipe's subpixel precision). A pixel is
//! covered when its centre is strictly inside all three edges, or on an edge that
//! is a left edge or a bottom edge (GL window coordinates, y up): this tie rule
//! makes any mesh that tiles the plane write every pixel exactly once. Colours
//! are interpolated perspective-correctly (section 3.5.1, equation 3.9) from plane
//! equations of `c/w` and `1/w`; depth is interpolated linearly in window space.

use super::fragment::{Fragment, FragmentOps};
use super::framebuffer::Framebuffer;
use super::{Rect, Shading, TexStage, WinVertex};
use glam::Vec4;

/// Subpixel bits of the snapped vertex positions.
pub const SUBPIXEL_BITS: u32 = 8;
const ONE: i64 = 1 << SUBPIXEL_BITS;
const HALF: i64 = ONE / 2;

#[inline]
fn snap(v: f32) -> i64 {
    super::round::round_even_f64(v as f64 * ONE as f64)
}

/// A linear function of pixel position in llvmpipe's formulation: set up in the
/// rasterizer's y-down frame from the (unsnapped) vertex positions, with its
/// constant term at the origin, and sampled at integer pixel coordinates
/// `a0 + dadx * x + dady * y`. Using the same arithmetic as the reference keeps
/// rounding identical where it decides ties (depth fighting, nearest texels).
#[derive(Clone, Copy, Debug)]
struct Plane<T> {
    a0: T,
    dx: T,
    dy: T,
}

impl<T> Plane<T>
where
    T: Copy
        + std::ops::Sub<Output = T>
        + std::ops::Mul<f32, Output = T>
        + std::ops::Add<Output = T>,
{
    fn new(a: [T; 3], d: &Deltas) -> Self {
        let (a01, a20) = (a[0] - a[1], a[2] - a[0]);
        let dx = (a01 * d.dy20 - a20 * d.dy01) * d.inv;
        let dy = (a20 * d.dx01 - a01 * d.dx20) * d.inv;
        let a0 = a[0] - (dx * (d.x0 - 0.5) + dy * (d.y0 - 0.5));
        Plane { a0, dx, dy }
    }

    /// The value at pixel `px` of row `py_down` (counted from the top).
    #[inline]
    fn at(&self, px: i32, py_down: i32) -> T {
        self.a0 + self.dx * px as f32 + self.dy * py_down as f32
    }
}

/// Triangle geometry for plane setup, in the y-down frame.
struct Deltas {
    x0: f32,
    y0: f32,
    dx01: f32,
    dy01: f32,
    dx20: f32,
    dy20: f32,
    inv: f32,
}

impl Deltas {
    fn new(v: [&WinVertex; 3], height: f32) -> Self {
        let (x0, y0) = (v[0].x, height - v[0].y);
        let (x1, y1) = (v[1].x, height - v[1].y);
        let (x2, y2) = (v[2].x, height - v[2].y);
        let (dx01, dy01, dx20, dy20) = (x0 - x1, y0 - y1, x2 - x0, y2 - y0);
        let det = dx01 * dy20 - dx20 * dy01;
        Deltas {
            x0,
            y0,
            dx01,
            dy01,
            dx20,
            dy20,
            inv: if det != 0.0 { 1.0 / det } else { 0.0 },
        }
    }
}

/// One edge function `E(p) = a * px + b * py + c`, biased so that covered means `>= 0`.
#[derive(Clone, Copy, Debug)]
struct Edge {
    a: i64,
    b: i64,
    c: i64,
}

impl Edge {
    fn new(xa: i64, ya: i64, xb: i64, yb: i64) -> Self {
        let (dx, dy) = (xb - xa, yb - ya);
        // Left edges go down, bottom edges go right (counter-clockwise, y up).
        let tie_included = dy < 0 || (dy == 0 && dx > 0);
        // E(p) = dx * (py - ya) - dy * (px - xa)
        let c = -dx * ya + dy * xa + if tie_included { 0 } else { -1 };
        Edge { a: -dy, b: dx, c }
    }

    #[inline]
    fn at(&self, px: i64, py: i64) -> i64 {
        self.a * px + self.b * py + self.c
    }
}

/// Rasterizes a triangle into `fb` within `clip`. Winding does not matter here:
/// facing and culling were decided upstream.
pub fn draw_triangle(
    fb: &mut Framebuffer,
    ops: &FragmentOps,
    clip: Rect,
    v: [&WinVertex; 3],
    shading: Shading,
) {
    draw_textured_triangle(fb, ops, clip, v, shading, None)
}

/// [`draw_triangle`] with a texture stage: texture coordinates interpolate
/// perspective-correctly as `(s/w, t/w, q/w)` planes, the level of detail comes
/// from their analytic screen-space derivatives, and the texture function
/// applies before the colour sum and fog (section 3.9).
pub fn draw_textured_triangle(
    fb: &mut Framebuffer,
    ops: &FragmentOps,
    clip: Rect,
    v: [&WinVertex; 3],
    shading: Shading,
    tex: Option<&TexStage>,
) {
    let mut v = v;
    let mut xs = [snap(v[0].x), snap(v[1].x), snap(v[2].x)];
    let mut ys = [snap(v[0].y), snap(v[1].y), snap(v[2].y)];
    let area = (xs[1] - xs[0]) * (ys[2] - ys[0]) - (xs[2] - xs[0]) * (ys[1] - ys[0]);
    if area == 0 {
        return;
    }
    if area < 0 {
        v.swap(1, 2);
        xs.swap(1, 2);
        ys.swap(1, 2);
    }
    let bbox = Rect {
        x0: ((xs.iter().min().unwrap() - HALF) >> SUBPIXEL_BITS) as i32,
        y0: ((ys.iter().min().unwrap() - HALF) >> SUBPIXEL_BITS) as i32,
        x1: (((xs.iter().max().unwrap() - HALF) >> SUBPIXEL_BITS) + 1) as i32,
        y1: (((ys.iter().max().unwrap() - HALF) >> SUBPIXEL_BITS) + 1) as i32,
    };
    let r = bbox.intersect(&clip).intersect(&fb.bounds());
    if r.is_empty() {
        return;
    }
    let edges = [
        Edge::new(xs[0], ys[0], xs[1], ys[1]),
        Edge::new(xs[1], ys[1], xs[2], ys[2]),
        Edge::new(xs[2], ys[2], xs[0], ys[0]),
    ];

    let d = Deltas::new(v, fb.height as f32);
    let mut zplane = Plane::new([v[0].z, v[1].z, v[2].z], &d);
    if let Some((factor, units)) = ops.offset {
        // Section 3.5.5: o = m * factor + r * units, with m the larger depth slope.
        let m = zplane.dx.abs().max(zplane.dy.abs());
        zplane.a0 += m * factor + units * fb.depth_resolution();
    }
    let texp = tex.map(|_| {
        Plane::new(
            [
                v[0].tex * v[0].inv_w,
                v[1].tex * v[1].inv_w,
                v[2].tex * v[2].inv_w,
            ],
            &d,
        )
    });
    let fogp = ops.fog.is_some().then(|| {
        Plane::new(
            [
                v[0].fog * v[0].inv_w,
                v[1].fog * v[1].inv_w,
                v[2].fog * v[2].inv_w,
            ],
            &d,
        )
    });
    let qp = Plane::new([v[0].inv_w, v[1].inv_w, v[2].inv_w], &d);
    let (cp, sp) = match shading {
        Shading::Smooth => (
            Some(Plane::new(
                [
                    v[0].color * v[0].inv_w,
                    v[1].color * v[1].inv_w,
                    v[2].color * v[2].inv_w,
                ],
                &d,
            )),
            ops.color_sum.then(|| {
                Plane::new(
                    [
                        v[0].spec * v[0].inv_w,
                        v[1].spec * v[1].inv_w,
                        v[2].spec * v[2].inv_w,
                    ],
                    &d,
                )
            }),
        ),
        Shading::Flat { .. } => (None, None),
    };
    let (flat_c, flat_s) = match shading {
        Shading::Flat { color, spec } => (color, spec),
        Shading::Smooth => (Vec4::ZERO, Vec4::ZERO),
    };

    let w = fb.width as usize;
    let early = ops.early_depth();
    for py in r.y0..r.y1 {
        let cy = py as i64 * ONE + HALF;
        let cx0 = r.x0 as i64 * ONE + HALF;
        let e = [
            edges[0].at(cx0, cy),
            edges[1].at(cx0, cy),
            edges[2].at(cx0, cy),
        ];
        let step = [edges[0].a * ONE, edges[1].a * ONE, edges[2].a * ONE];
        // The covered span of this row, solved from the three edge functions
        // (a triangle covers one run of pixels per row), so no work is spent on
        // the rest of the bounding box.
        let (mut lo, mut hi) = (r.x0 as i64, r.x1 as i64 - 1);
        for k in 0..3 {
            let (a, e0) = (step[k], e[k]);
            if a > 0 {
                // smallest t with e0 + a t >= 0 is ceil(-e0 / a) = -floor(e0 / a)
                lo = lo.max(r.x0 as i64 - e0.div_euclid(a));
            } else if a < 0 {
                // largest t with e0 + a t >= 0 is floor(e0 / -a)
                hi = hi.min(r.x0 as i64 + e0.div_euclid(-a));
            } else if e0 < 0 {
                hi = lo - 1;
            }
        }
        for px in lo.max(r.x0 as i64) as i32..=hi as i32 {
            {
                let pyd = fb.height - 1 - py;
                let z = zplane.at(px, pyd);
                let idx = py as usize * w + px as usize;
                if early && !ops.depth_only(fb, idx, px, py, z) {
                    continue;
                }
                let needs_q = cp.is_some() || fogp.is_some() || texp.is_some();
                let inv_q = if needs_q { 1.0 / qp.at(px, pyd) } else { 1.0 };
                let (color, spec) = match cp {
                    Some(cp) => {
                        let c = cp.at(px, pyd) * inv_q;
                        let s = sp.map_or(Vec4::ZERO, |sp| sp.at(px, pyd) * inv_q);
                        (c, s)
                    }
                    None => (flat_c, flat_s),
                };
                let fog = fogp.map_or(0.0, |p| p.at(px, pyd) * inv_q);
                let color = match (tex, texp) {
                    (Some(t), Some(tp)) => {
                        let n = tp.at(px, pyd);
                        let inv_tq = 1.0 / n.w;
                        let (s, tt) = (n.x * inv_tq, n.y * inv_tq);
                        let rho2 = if t.sampler.uses_lod() {
                            // llvmpipe takes one level of detail per 2x2 quad (aligned
                            // in its y-down frame) from differences of the coordinates
                            // at the quad's pixels; do the same.
                            let st_at = |x: i32, gy: i32| {
                                let n = tp.at(x, fb.height - 1 - gy);
                                (n.x / n.w, n.y / n.w)
                            };
                            let ry0 = (fb.height - 1 - py) & !1;
                            let qx = px & !1;
                            let g0 = fb.height - 1 - ry0;
                            let (s00, t00) = st_at(qx, g0);
                            let (s10, t10) = st_at(qx + 1, g0);
                            let (s01, t01) = st_at(qx, g0 - 1);
                            t.sampler.rho2(s10 - s00, t10 - t00, s01 - s00, t01 - t00)
                        } else {
                            1.0
                        };
                        let texel = t.sampler.sample_rho2(s, tt, rho2);
                        crate::core::texture::tex_env(
                            t.mode,
                            t.sampler.base_format(),
                            color,
                            texel,
                            t.env_color,
                        )
                    }
                    _ => color,
                };
                let frag = Fragment {
                    x: px,
                    y: py,
                    z,
                    color,
                    spec,
                    fog,
                };
                if early {
                    ops.write_color(fb, idx, &frag);
                } else {
                    ops.write(fb, idx, &frag);
                }
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn wv(x: f32, y: f32) -> WinVertex {
        WinVertex {
            x,
            y,
            z: 0.5,
            inv_w: 1.0,
            color: Vec4::ONE,
            spec: Vec4::ZERO,
            fog: 0.0,
            tex: Vec4::ZERO,
        }
    }

    const OPS: FragmentOps = FragmentOps::simple(None);

    /// Adds 1 to the red channel of every covered pixel by drawing with a colour of 1/255.
    fn count_coverage(tris: &[[WinVertex; 3]], size: i32) -> Vec<u32> {
        let mut counts = vec![0u32; (size * size) as usize];
        for t in tris {
            let mut fb = Framebuffer::new(size, size, 0);
            let r = fb.bounds();
            draw_triangle(&mut fb, &OPS, r, [&t[0], &t[1], &t[2]], Shading::Smooth);
            for (i, p) in fb.color.iter().enumerate() {
                if p[0] != 0 {
                    counts[i] += 1;
                }
            }
        }
        counts
    }

    #[test]
    fn mesh_tiling_the_viewport_writes_every_pixel_exactly_once() {
        // An irregular grid of vertices, off pixel centres and on them, tiles [0,32]^2.
        let n = 7;
        let size = 32;
        let mut pts = vec![];
        for j in 0..=n {
            for i in 0..=n {
                let mut x = i as f32 * size as f32 / n as f32;
                let mut y = j as f32 * size as f32 / n as f32;
                if i > 0 && i < n && j > 0 && j < n {
                    x += ((i * 7 + j * 3) % 5) as f32 * 0.37 - 0.7;
                    y += ((i * 3 + j * 5) % 7) as f32 * 0.21 - 0.6;
                    if (i + j) % 3 == 0 {
                        x = x.round() + 0.5; // exactly on pixel centres
                        y = y.round() + 0.5;
                    }
                }
                pts.push(wv(x, y));
            }
        }
        let idx = |i: usize, j: usize| pts[j * (n + 1) + i];
        let mut tris = vec![];
        for j in 0..n {
            for i in 0..n {
                if (i + j) % 2 == 0 {
                    tris.push([idx(i, j), idx(i + 1, j), idx(i + 1, j + 1)]);
                    tris.push([idx(i, j), idx(i + 1, j + 1), idx(i, j + 1)]);
                } else {
                    tris.push([idx(i, j), idx(i + 1, j), idx(i, j + 1)]);
                    tris.push([idx(i + 1, j), idx(i + 1, j + 1), idx(i, j + 1)]);
                }
            }
        }
        let counts = count_coverage(&tris, size);
        assert!(counts.iter().all(|&c| c == 1), "{:?}", counts);
    }

    #[test]
    fn fan_around_a_pixel_centre_covers_it_once() {
        let c = wv(8.5, 8.5);
        let ring = [
            wv(2.0, 2.0),
            wv(14.0, 2.0),
            wv(14.0, 14.0),
            wv(2.0, 14.0),
            wv(8.5, 1.0),
        ];
        let order = [0, 4, 1, 2, 3, 0];
        let tris: Vec<_> = order
            .windows(2)
            .map(|w| [c, ring[w[0]], ring[w[1]]])
            .collect();
        let counts = count_coverage(&tris, 16);
        assert_eq!(counts[8 * 16 + 8], 1);
        assert!(counts.iter().all(|&k| k <= 1));
    }

    #[test]
    fn ties_include_left_and_bottom_edges() {
        // Axis-aligned square [2,4]x[2,4] with edges through pixel centres... of none:
        // centres at .5 are strictly inside, so exactly 4 pixels.
        let tris = [
            [wv(2.0, 2.0), wv(4.0, 2.0), wv(4.0, 4.0)],
            [wv(2.0, 2.0), wv(4.0, 4.0), wv(2.0, 4.0)],
        ];
        assert_eq!(count_coverage(&tris, 8).iter().sum::<u32>(), 4);
        // Square [2.5,4.5]^2: left edge x=2.5 and bottom edge y=2.5 pass through centres and are included.
        let tris = [
            [wv(2.5, 2.5), wv(4.5, 2.5), wv(4.5, 4.5)],
            [wv(2.5, 2.5), wv(4.5, 4.5), wv(2.5, 4.5)],
        ];
        let counts = count_coverage(&tris, 8);
        assert_eq!(counts[2 * 8 + 2], 1, "bottom-left corner pixel");
        assert_eq!(counts[4 * 8 + 4], 0, "top-right corner pixel");
        assert_eq!(counts.iter().sum::<u32>(), 4);
    }

    #[test]
    fn smooth_colour_interpolates_to_midpoint() {
        let mut a = wv(0.0, 0.0);
        let mut b = wv(64.0, 0.0);
        let mut c = wv(0.0, 64.0);
        a.color = Vec4::new(0.0, 0.0, 0.0, 1.0);
        b.color = Vec4::new(1.0, 0.0, 0.0, 1.0);
        c.color = Vec4::new(0.0, 0.0, 0.0, 1.0);
        let mut fb = Framebuffer::new(64, 64, 0);
        let r = fb.bounds();
        draw_triangle(&mut fb, &OPS, r, [&a, &b, &c], Shading::Smooth);
        // pixel (31, 0) centre x = 31.5 -> red = 31.5/64 * 255 = 125.5 -> 126 (ties to even)
        assert_eq!(fb.pixel(31, 0)[0], 126);
        let _ = (&mut a, &mut b, &mut c);
    }
}
