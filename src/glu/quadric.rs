//! GLU quadrics (GLU 1.3 specification, chapter 6): cylinders, disks, partial disks and
//! spheres, tessellated in the same order, with the same normals and winding as the SGI
//! sample implementation that Mesa's libGLU ships, including its float/double evaluation
//! order (so vertex streams agree to the bit with what libGLU emits).
//!
//! Where the sample implementation reads normal caches it never filled (flat normals with
//! GLU_POINT, GLU_SILHOUETTE cylinders, ...), this module fills them with the smooth
//! normals instead, so those combinations give defined results.

use super::sink::{mode, Sink};
use std::f64::consts::PI;

pub const GLU_SMOOTH: u32 = 100000;
pub const GLU_FLAT: u32 = 100001;
pub const GLU_NONE: u32 = 100002;
pub const GLU_POINT: u32 = 100010;
pub const GLU_LINE: u32 = 100011;
pub const GLU_FILL: u32 = 100012;
pub const GLU_SILHOUETTE: u32 = 100013;
pub const GLU_OUTSIDE: u32 = 100020;
pub const GLU_INSIDE: u32 = 100021;
pub const GLU_INVALID_ENUM: u32 = 100900;
pub const GLU_INVALID_VALUE: u32 = 100901;

/// Slices (and sphere stacks) are capped below this, as in the sample implementation.
const CACHE_SIZE: i32 = 240;

/// Quadric state (GLU 1.3 section 6.2); defaults GLU_SMOOTH, no texture coordinates,
/// GLU_OUTSIDE, GLU_FILL.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Quadric {
    pub normals: u32,
    pub texture: bool,
    pub orientation: u32,
    pub draw_style: u32,
}

impl Default for Quadric {
    fn default() -> Self {
        Quadric {
            normals: GLU_SMOOTH,
            texture: false,
            orientation: GLU_OUTSIDE,
            draw_style: GLU_FILL,
        }
    }
}

/// A GLU error code to report through the quadric's GLU_ERROR callback.
pub type GluError = u32;

impl Quadric {
    pub fn set_normals(&mut self, n: u32) -> Result<(), GluError> {
        match n {
            GLU_SMOOTH | GLU_FLAT | GLU_NONE => {
                self.normals = n;
                Ok(())
            }
            _ => Err(GLU_INVALID_ENUM),
        }
    }
    pub fn set_orientation(&mut self, o: u32) -> Result<(), GluError> {
        match o {
            GLU_OUTSIDE | GLU_INSIDE => {
                self.orientation = o;
                Ok(())
            }
            _ => Err(GLU_INVALID_ENUM),
        }
    }
    pub fn set_draw_style(&mut self, s: u32) -> Result<(), GluError> {
        match s {
            GLU_POINT | GLU_LINE | GLU_FILL | GLU_SILHOUETTE => {
                self.draw_style = s;
                Ok(())
            }
            _ => Err(GLU_INVALID_ENUM),
        }
    }
    fn outside(&self) -> bool {
        self.orientation == GLU_OUTSIDE
    }
    fn has_normals(&self) -> bool {
        self.normals != GLU_NONE
    }
}

#[inline]
fn sinf64(a: f32) -> f32 {
    (a as f64).sin() as f32
}
#[inline]
fn cosf64(a: f32) -> f32 {
    (a as f64).cos() as f32
}

/// `gluCylinder` (GLU 1.3 section 6.6): a cylinder along +z from `base` radius at z=0 to
/// `top` radius at z=`height`, `slices` around, `stacks` along z.
pub fn cylinder<S: Sink>(
    q: &Quadric,
    s: &mut S,
    base: f64,
    top: f64,
    height: f64,
    slices: i32,
    stacks: i32,
) -> Result<(), GluError> {
    let slices = slices.min(CACHE_SIZE - 1);
    if slices < 2 || stacks < 1 || base < 0.0 || top < 0.0 || height < 0.0 {
        return Err(GLU_INVALID_VALUE);
    }
    let delta_radius = (base - top) as f32;
    let length = (((delta_radius * delta_radius) as f64) + height * height).sqrt() as f32;
    if length == 0.0 {
        return Err(GLU_INVALID_VALUE);
    }
    let n = slices as usize;
    let z_normal = delta_radius / length;
    let xy_ratio = (height / length as f64) as f32;
    let sign = if q.outside() { 1.0f32 } else { -1.0f32 };
    let mut sin_c = vec![0f32; n + 1];
    let mut cos_c = vec![0f32; n + 1];
    let mut sin_c2 = vec![0f32; n + 1];
    let mut cos_c2 = vec![0f32; n + 1];
    let mut sin_c3 = vec![0f32; n + 1];
    let mut cos_c3 = vec![0f32; n + 1];
    for i in 0..n {
        let angle = (2.0 * PI * i as f64 / slices as f64) as f32;
        let (sa, ca) = ((angle as f64).sin(), (angle as f64).cos());
        sin_c2[i] = ((sign * xy_ratio) as f64 * sa) as f32;
        cos_c2[i] = ((sign * xy_ratio) as f64 * ca) as f32;
        sin_c[i] = sa as f32;
        cos_c[i] = ca as f32;
        let angle3 = (2.0 * PI * (i as f64 - 0.5) / slices as f64) as f32;
        sin_c3[i] = ((sign * xy_ratio) as f64 * (angle3 as f64).sin()) as f32;
        cos_c3[i] = ((sign * xy_ratio) as f64 * (angle3 as f64).cos()) as f32;
    }
    sin_c[n] = sin_c[0];
    cos_c[n] = cos_c[0];
    sin_c2[n] = sin_c2[0];
    cos_c2[n] = cos_c2[0];
    sin_c3[n] = sin_c3[0];
    cos_c3[n] = cos_c3[0];

    let z_at = |j: i32| (j as f64 * height / stacks as f64) as f32;
    let r_at = |j: i32| (base - (delta_radius * (j as f32 / stacks as f32)) as f64) as f32;
    let tex_s = |i: i32| 1.0 - i as f32 / slices as f32;
    let tex_t = |j: i32| j as f32 / stacks as f32;
    // The normal for a vertex of slice `i` on the side, by normal mode.
    let side_normal = |s: &mut S, i: usize| match q.normals {
        GLU_FLAT => s.normal([sin_c3[i], cos_c3[i], z_normal]),
        GLU_SMOOTH => s.normal([sin_c2[i], cos_c2[i], z_normal]),
        _ => {}
    };

    match q.draw_style {
        GLU_FILL => {
            for j in 0..stacks {
                let (z_low, z_high) = (z_at(j), z_at(j + 1));
                let (r_low, r_high) = (r_at(j), r_at(j + 1));
                s.begin(mode::QUAD_STRIP);
                for i in 0..=n {
                    side_normal(s, i);
                    let low = [r_low * sin_c[i], r_low * cos_c[i], z_low];
                    let high = [r_high * sin_c[i], r_high * cos_c[i], z_high];
                    let order = if q.outside() {
                        [(low, j), (high, j + 1)]
                    } else {
                        [(high, j + 1), (low, j)]
                    };
                    for (v, jj) in order {
                        if q.texture {
                            s.texcoord([tex_s(i as i32), tex_t(jj)]);
                        }
                        s.vertex(v);
                    }
                }
                s.end();
            }
        }
        GLU_POINT => {
            s.begin(mode::POINTS);
            for i in 0..n {
                if q.has_normals() {
                    s.normal([sin_c2[i], cos_c2[i], z_normal]);
                }
                for j in 0..=stacks {
                    let (z, r) = (z_at(j), r_at(j));
                    if q.texture {
                        s.texcoord([tex_s(i as i32), tex_t(j)]);
                    }
                    s.vertex([r * sin_c[i], r * cos_c[i], z]);
                }
            }
            s.end();
        }
        GLU_LINE | GLU_SILHOUETTE => {
            // GLU_LINE draws the inner stack rings, then (like GLU_SILHOUETTE) the two end
            // rings and the slice lines.
            let mut rings: Vec<i32> = Vec::new();
            if q.draw_style == GLU_LINE {
                rings.extend(1..stacks);
            }
            rings.push(0);
            rings.push(stacks);
            for j in rings {
                let (z, r) = (z_at(j), r_at(j));
                s.begin(mode::LINE_STRIP);
                for i in 0..=n {
                    side_normal(s, i);
                    if q.texture {
                        s.texcoord([tex_s(i as i32), tex_t(j)]);
                    }
                    s.vertex([r * sin_c[i], r * cos_c[i], z]);
                }
                s.end();
            }
            for i in 0..n {
                if q.has_normals() {
                    s.normal([sin_c2[i], cos_c2[i], 0.0]);
                }
                s.begin(mode::LINE_STRIP);
                for j in 0..=stacks {
                    let (z, r) = (z_at(j), r_at(j));
                    if q.texture {
                        s.texcoord([tex_s(i as i32), tex_t(j)]);
                    }
                    s.vertex([r * sin_c[i], r * cos_c[i], z]);
                }
                s.end();
            }
        }
        _ => {}
    }
    Ok(())
}

/// `gluDisk` (GLU 1.3 section 6.7): `gluPartialDisk` over the full circle.
pub fn disk<S: Sink>(
    q: &Quadric,
    s: &mut S,
    inner: f64,
    outer: f64,
    slices: i32,
    loops: i32,
) -> Result<(), GluError> {
    partial_disk(q, s, inner, outer, slices, loops, 0.0, 360.0)
}

/// `gluPartialDisk` (GLU 1.3 section 6.8): a disk sector in the z=0 plane, angles measured
/// clockwise from +y in degrees.
#[allow(clippy::too_many_arguments)]
pub fn partial_disk<S: Sink>(
    q: &Quadric,
    s: &mut S,
    inner: f64,
    outer: f64,
    slices: i32,
    loops: i32,
    start: f64,
    sweep: f64,
) -> Result<(), GluError> {
    let slices = slices.min(CACHE_SIZE - 1);
    if slices < 2 || loops < 1 || outer <= 0.0 || inner < 0.0 || inner > outer {
        return Err(GLU_INVALID_VALUE);
    }
    let (mut start, mut sweep) = (start, sweep);
    // As the sample implementation: below -360 (sic) and above 360 both clamp to 360.
    if !(-360.0..=360.0).contains(&sweep) {
        sweep = 360.0;
    }
    if sweep < 0.0 {
        start += sweep;
        sweep = -sweep;
    }
    let full = sweep == 360.0;
    let n = slices as usize;
    let slices2 = if full { n } else { n + 1 };
    let delta_radius = (outer - inner) as f32;
    let angle_offset = (start / 180.0 * PI) as f32;
    let mut sin_c = vec![0f32; n + 1];
    let mut cos_c = vec![0f32; n + 1];
    for i in 0..=n {
        let angle = (angle_offset as f64 + (PI * sweep / 180.0) * i as f64 / slices as f64) as f32;
        sin_c[i] = sinf64(angle);
        cos_c[i] = cosf64(angle);
    }
    if full {
        sin_c[n] = sin_c[0];
        cos_c[n] = cos_c[0];
    }
    if q.has_normals() {
        s.normal([0.0, 0.0, if q.outside() { 1.0 } else { -1.0 }]);
    }
    let r_at = |j: i32| (outer - (delta_radius * (j as f32 / loops as f32)) as f64) as f32;
    let tex_r = |r: f32| (r as f64 / outer / 2.0) as f32;
    let tc = |t: f32, i: usize| {
        [
            ((t * sin_c[i]) as f64 + 0.5) as f32,
            ((t * cos_c[i]) as f64 + 0.5) as f32,
        ]
    };

    match q.draw_style {
        GLU_FILL => {
            let finish = if inner == 0.0 {
                s.begin(mode::TRIANGLE_FAN);
                if q.texture {
                    s.texcoord([0.5, 0.5]);
                }
                s.vertex([0.0, 0.0, 0.0]);
                let r = r_at(loops - 1);
                let t = tex_r(r);
                let order: Vec<usize> = if q.outside() {
                    (0..=n).rev().collect()
                } else {
                    (0..=n).collect()
                };
                for i in order {
                    if q.texture {
                        s.texcoord(tc(t, i));
                    }
                    s.vertex([r * sin_c[i], r * cos_c[i], 0.0]);
                }
                s.end();
                loops - 1
            } else {
                loops
            };
            for j in 0..finish {
                let (r_low, r_high) = (r_at(j), r_at(j + 1));
                let (t_low, t_high) = (tex_r(r_low), tex_r(r_high));
                s.begin(mode::QUAD_STRIP);
                for i in 0..=n {
                    let low = ([r_low * sin_c[i], r_low * cos_c[i], 0.0], t_low);
                    let high = ([r_high * sin_c[i], r_high * cos_c[i], 0.0], t_high);
                    let order = if q.outside() {
                        [low, high]
                    } else {
                        [high, low]
                    };
                    for (v, t) in order {
                        if q.texture {
                            s.texcoord(tc(t, i));
                        }
                        s.vertex(v);
                    }
                }
                s.end();
            }
        }
        GLU_POINT => {
            s.begin(mode::POINTS);
            for i in 0..slices2 {
                for j in 0..=loops {
                    let r = r_at(j);
                    if q.texture {
                        s.texcoord(tc(tex_r(r), i));
                    }
                    s.vertex([r * sin_c[i], r * cos_c[i], 0.0]);
                }
            }
            s.end();
        }
        GLU_LINE => {
            if inner == outer {
                s.begin(mode::LINE_STRIP);
                for i in 0..=n {
                    if q.texture {
                        s.texcoord([
                            (sin_c[i] as f64 / 2.0 + 0.5) as f32,
                            (cos_c[i] as f64 / 2.0 + 0.5) as f32,
                        ]);
                    }
                    s.vertex([
                        (inner * sin_c[i] as f64) as f32,
                        (inner * cos_c[i] as f64) as f32,
                        0.0,
                    ]);
                }
                s.end();
                return Ok(());
            }
            for j in 0..=loops {
                let r = r_at(j);
                let t = tex_r(r);
                s.begin(mode::LINE_STRIP);
                for i in 0..=n {
                    if q.texture {
                        s.texcoord(tc(t, i));
                    }
                    s.vertex([r * sin_c[i], r * cos_c[i], 0.0]);
                }
                s.end();
            }
            for i in 0..slices2 {
                s.begin(mode::LINE_STRIP);
                for j in 0..=loops {
                    let r = r_at(j);
                    if q.texture {
                        s.texcoord(tc(tex_r(r), i));
                    }
                    s.vertex([r * sin_c[i], r * cos_c[i], 0.0]);
                }
                s.end();
            }
        }
        GLU_SILHOUETTE => {
            if sweep < 360.0 {
                for i in [0, n] {
                    s.begin(mode::LINE_STRIP);
                    for j in 0..=loops {
                        let r = r_at(j);
                        if q.texture {
                            s.texcoord(tc(tex_r(r), i));
                        }
                        s.vertex([r * sin_c[i], r * cos_c[i], 0.0]);
                    }
                    s.end();
                }
            }
            for j in [0, loops] {
                let r = r_at(j);
                let t = tex_r(r);
                s.begin(mode::LINE_STRIP);
                for i in 0..=n {
                    if q.texture {
                        s.texcoord(tc(t, i));
                    }
                    s.vertex([r * sin_c[i], r * cos_c[i], 0.0]);
                }
                s.end();
                if inner == outer {
                    break;
                }
            }
        }
        _ => {}
    }
    Ok(())
}

/// `gluSphere` (GLU 1.3 section 6.5): a sphere around the origin, `slices` around z,
/// `stacks` from +z to -z. Without texture coordinates the two caps are triangle fans.
pub fn sphere<S: Sink>(
    q: &Quadric,
    s: &mut S,
    radius: f64,
    slices: i32,
    stacks: i32,
) -> Result<(), GluError> {
    let slices = slices.min(CACHE_SIZE - 1);
    let stacks = stacks.min(CACHE_SIZE - 1);
    if slices < 2 || stacks < 1 || radius < 0.0 {
        return Err(GLU_INVALID_VALUE);
    }
    let (n, m) = (slices as usize, stacks as usize);
    let sign = if q.outside() { 1.0f32 } else { -1.0f32 };
    // 1: positions, 2: vertex normals, 3: face normals; a: around z, b: along z.
    let mut sin1a = vec![0f32; n + 1];
    let mut cos1a = vec![0f32; n + 1];
    let mut sin3a = vec![0f32; n + 1];
    let mut cos3a = vec![0f32; n + 1];
    let mut sin1b = vec![0f32; m + 1];
    let mut cos1b = vec![0f32; m + 1];
    let mut sin2b = vec![0f32; m + 1];
    let mut cos2b = vec![0f32; m + 1];
    let mut sin3b = vec![0f32; m + 1];
    let mut cos3b = vec![0f32; m + 1];
    for i in 0..n {
        let angle = (2.0 * PI * i as f64 / slices as f64) as f32;
        sin1a[i] = sinf64(angle);
        cos1a[i] = cosf64(angle);
        let angle3 = (2.0 * PI * (i as f64 - 0.5) / slices as f64) as f32;
        sin3a[i] = sinf64(angle3);
        cos3a[i] = cosf64(angle3);
    }
    for j in 0..=m {
        let angle = (PI * j as f64 / stacks as f64) as f32;
        sin2b[j] = sign * sinf64(angle);
        cos2b[j] = sign * cosf64(angle);
        sin1b[j] = (radius * (angle as f64).sin()) as f32;
        cos1b[j] = (radius * (angle as f64).cos()) as f32;
        let angle3 = (PI * (j as f64 - 0.5) / stacks as f64) as f32;
        sin3b[j] = sign * sinf64(angle3);
        cos3b[j] = sign * cosf64(angle3);
    }
    // Make sure it comes to a point.
    sin1b[0] = 0.0;
    sin1b[m] = 0.0;
    sin1a[n] = sin1a[0];
    cos1a[n] = cos1a[0];
    sin3a[n] = sin3a[0];
    cos3a[n] = cos3a[0];
    // Vertex normals around z are the position directions.
    let (sin2a, cos2a) = (sin1a.clone(), cos1a.clone());
    let smooth = q.normals == GLU_SMOOTH;
    let flat = q.normals == GLU_FLAT;

    match q.draw_style {
        GLU_FILL => {
            let (start, finish) = if !q.texture {
                // Top cap (j == 0).
                let sintemp2 = sin1b[1];
                let z_high = cos1b[1];
                let (sintemp3, costemp3) = if flat {
                    (sin3b[1], cos3b[1])
                } else {
                    (sin2b[1], cos2b[1])
                };
                if smooth {
                    s.normal([sin2a[0] * sin2b[0], cos2a[0] * sin2b[0], cos2b[0]]);
                }
                s.begin(mode::TRIANGLE_FAN);
                s.vertex([0.0, 0.0, radius as f32]);
                let cap = |s: &mut S, i: usize, flat_idx: Option<usize>| {
                    if smooth {
                        s.normal([sin2a[i] * sintemp3, cos2a[i] * sintemp3, costemp3]);
                    } else if let (true, Some(k)) = (flat, flat_idx) {
                        s.normal([sin3a[k] * sintemp3, cos3a[k] * sintemp3, costemp3]);
                    }
                    s.vertex([sintemp2 * sin1a[i], sintemp2 * cos1a[i], z_high]);
                };
                if q.outside() {
                    for i in (0..=n).rev() {
                        cap(s, i, if i != n { Some(i + 1) } else { None });
                    }
                } else {
                    for i in 0..=n {
                        cap(s, i, Some(i));
                    }
                }
                s.end();

                // Bottom cap (j == stacks - 1).
                let sintemp2 = sin1b[m - 1];
                let z_high = cos1b[m - 1];
                let (sintemp3, costemp3) = if flat {
                    (sin3b[m], cos3b[m])
                } else {
                    (sin2b[m - 1], cos2b[m - 1])
                };
                if smooth {
                    // The sample implementation indexes the slice cache with `stacks` here.
                    let (sa, ca) = if m <= n {
                        (sin2a[m], cos2a[m])
                    } else {
                        (0.0, 0.0)
                    };
                    s.normal([sa * sin2b[m], ca * sin2b[m], cos2b[m]]);
                }
                s.begin(mode::TRIANGLE_FAN);
                s.vertex([0.0, 0.0, -radius as f32]);
                let cap = |s: &mut S, i: usize, flat_idx: Option<usize>| {
                    if smooth {
                        s.normal([sin2a[i] * sintemp3, cos2a[i] * sintemp3, costemp3]);
                    } else if let (true, Some(k)) = (flat, flat_idx) {
                        s.normal([sin3a[k] * sintemp3, cos3a[k] * sintemp3, costemp3]);
                    }
                    s.vertex([sintemp2 * sin1a[i], sintemp2 * cos1a[i], z_high]);
                };
                if q.outside() {
                    for i in 0..=n {
                        cap(s, i, Some(i));
                    }
                } else {
                    for i in (0..=n).rev() {
                        cap(s, i, if i != n { Some(i + 1) } else { None });
                    }
                }
                s.end();
                (1, m - 1)
            } else {
                (0, m)
            };
            for j in start..finish {
                let (z_low, z_high) = (cos1b[j], cos1b[j + 1]);
                let (sintemp1, sintemp2) = (sin1b[j], sin1b[j + 1]);
                let (sintemp3, costemp3, sintemp4, costemp4) = if flat {
                    (0.0, 0.0, sin3b[j + 1], cos3b[j + 1])
                } else if q.outside() {
                    (sin2b[j + 1], cos2b[j + 1], sin2b[j], cos2b[j])
                } else {
                    (sin2b[j], cos2b[j], sin2b[j + 1], cos2b[j + 1])
                };
                let tex_s = |i: usize| 1.0 - i as f32 / slices as f32;
                let tex_t = |jj: usize| 1.0 - jj as f32 / stacks as f32;
                s.begin(mode::QUAD_STRIP);
                for i in 0..=n {
                    if smooth {
                        s.normal([sin2a[i] * sintemp3, cos2a[i] * sintemp3, costemp3]);
                    }
                    let high = ([sintemp2 * sin1a[i], sintemp2 * cos1a[i], z_high], j + 1);
                    let low = ([sintemp1 * sin1a[i], sintemp1 * cos1a[i], z_low], j);
                    let (first, second) = if q.outside() {
                        (high, low)
                    } else {
                        (low, high)
                    };
                    if q.texture {
                        s.texcoord([tex_s(i), tex_t(first.1)]);
                    }
                    s.vertex(first.0);
                    if smooth {
                        s.normal([sin2a[i] * sintemp4, cos2a[i] * sintemp4, costemp4]);
                    } else if flat {
                        s.normal([sin3a[i] * sintemp4, cos3a[i] * sintemp4, costemp4]);
                    }
                    if q.texture {
                        s.texcoord([tex_s(i), tex_t(second.1)]);
                    }
                    s.vertex(second.0);
                }
                s.end();
            }
        }
        GLU_POINT => {
            s.begin(mode::POINTS);
            for j in 0..=m {
                for i in 0..n {
                    if q.has_normals() {
                        s.normal([sin2a[i] * sin2b[j], cos2a[i] * sin2b[j], cos2b[j]]);
                    }
                    if q.texture {
                        s.texcoord([
                            1.0 - i as f32 / slices as f32,
                            1.0 - j as f32 / stacks as f32,
                        ]);
                    }
                    s.vertex([sin1b[j] * sin1a[i], sin1b[j] * cos1a[i], cos1b[j]]);
                }
            }
            s.end();
        }
        GLU_LINE | GLU_SILHOUETTE => {
            for j in 1..m {
                s.begin(mode::LINE_STRIP);
                for i in 0..=n {
                    if flat {
                        s.normal([sin3a[i] * sin2b[j], cos3a[i] * sin2b[j], cos2b[j]]);
                    } else if smooth {
                        s.normal([sin2a[i] * sin2b[j], cos2a[i] * sin2b[j], cos2b[j]]);
                    }
                    if q.texture {
                        s.texcoord([
                            1.0 - i as f32 / slices as f32,
                            1.0 - j as f32 / stacks as f32,
                        ]);
                    }
                    s.vertex([sin1b[j] * sin1a[i], sin1b[j] * cos1a[i], cos1b[j]]);
                }
                s.end();
            }
            for i in 0..n {
                s.begin(mode::LINE_STRIP);
                for j in 0..=m {
                    if flat {
                        s.normal([sin2a[i] * sin3b[j], cos2a[i] * sin3b[j], cos3b[j]]);
                    } else if smooth {
                        s.normal([sin2a[i] * sin2b[j], cos2a[i] * sin2b[j], cos2b[j]]);
                    }
                    if q.texture {
                        s.texcoord([
                            1.0 - i as f32 / slices as f32,
                            1.0 - j as f32 / stacks as f32,
                        ]);
                    }
                    s.vertex([sin1a[i] * sin1b[j], cos1a[i] * sin1b[j], cos1b[j]]);
                }
                s.end();
            }
        }
        _ => {}
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::glu::mesh_check::{misoriented, normal_error, proper, unmatched_edges};
    use crate::glu::sink::vec3::dot;
    use crate::glu::sink::Recorder;

    fn q(normals: u32, orientation: u32, style: u32) -> Quadric {
        Quadric {
            normals,
            texture: false,
            orientation,
            draw_style: style,
        }
    }

    fn all_vertices(r: &Recorder) -> impl Iterator<Item = crate::glu::sink::RecordedVertex> + '_ {
        r.prims.iter().flat_map(|p| p.vertices.iter().copied())
    }

    #[test]
    fn sphere_fill_is_closed_outward_with_unit_normals() {
        for orientation in [GLU_OUTSIDE, GLU_INSIDE] {
            let mut r = Recorder::new();
            sphere(&q(GLU_SMOOTH, orientation, GLU_FILL), &mut r, 1.5, 12, 8).unwrap();
            // Two fans of 1 + 13 vertices, six quad strips of 26.
            assert_eq!(r.prims.len(), 8);
            assert_eq!(r.prims[0].mode, mode::TRIANGLE_FAN);
            assert_eq!(r.vertex_count(), 2 * 14 + 6 * 26);
            let tris = r.triangles();
            assert_eq!(unmatched_edges(&tris), 0);
            assert_eq!(misoriented(&tris), 0);
            assert!(normal_error(all_vertices(&r)) < 1e-6);
            let sign = if orientation == GLU_OUTSIDE {
                1.0
            } else {
                -1.0
            };
            for t in proper(&tris) {
                let n = crate::glu::mesh_check::face_normal(&t);
                assert!(sign * dot(n, t[0].position) > 0.0);
            }
        }
    }

    #[test]
    fn sphere_flat_normals_are_unit_and_agree_with_faces() {
        let mut r = Recorder::new();
        sphere(&q(GLU_FLAT, GLU_OUTSIDE, GLU_FILL), &mut r, 1.0, 10, 6).unwrap();
        let tris = proper(&r.triangles());
        // Flat normals point outward for every face away from the caps' first vertex.
        let bad = tris
            .iter()
            .filter(|t| dot(crate::glu::mesh_check::face_normal(t), t[2].normal) <= 0.0)
            .count();
        assert_eq!(bad, 0);
        assert!(normal_error(all_vertices(&r).skip(1)) < 1e-6);
    }

    #[test]
    fn sphere_texture_uses_quad_strips_only() {
        let mut quad = q(GLU_SMOOTH, GLU_OUTSIDE, GLU_FILL);
        quad.texture = true;
        let mut r = Recorder::new();
        sphere(&quad, &mut r, 1.0, 8, 5).unwrap();
        assert_eq!(r.prims.len(), 5);
        assert!(r.prims.iter().all(|p| p.mode == mode::QUAD_STRIP));
        let first = r.prims[0].vertices[0];
        assert_eq!(first.texcoord, [1.0, 1.0 - 1.0 / 5.0]);
        assert_eq!(unmatched_edges(&r.triangles()), 0);
    }

    #[test]
    fn sphere_line_and_point_styles() {
        let mut r = Recorder::new();
        sphere(&q(GLU_SMOOTH, GLU_OUTSIDE, GLU_LINE), &mut r, 1.0, 8, 5).unwrap();
        assert_eq!(r.prims.len(), 4 + 8);
        assert!(r.prims.iter().all(|p| p.mode == mode::LINE_STRIP));
        let mut r = Recorder::new();
        sphere(&q(GLU_NONE, GLU_OUTSIDE, GLU_POINT), &mut r, 1.0, 8, 5).unwrap();
        assert_eq!(r.prims.len(), 1);
        assert_eq!(r.vertex_count(), 6 * 8);
    }

    #[test]
    fn cylinder_orientation_counts_and_styles() {
        for orientation in [GLU_OUTSIDE, GLU_INSIDE] {
            let mut r = Recorder::new();
            cylinder(
                &q(GLU_SMOOTH, orientation, GLU_FILL),
                &mut r,
                1.0,
                0.5,
                2.0,
                10,
                3,
            )
            .unwrap();
            assert_eq!(r.prims.len(), 3);
            assert_eq!(r.vertex_count(), 3 * 22);
            let tris = r.triangles();
            assert_eq!(misoriented(&tris), 0);
            assert!(normal_error(all_vertices(&r)) < 1e-6);
            // z runs from 0 at the base radius to height at the top radius.
            let v0 = r.prims[0].vertices[0].position;
            let v1 = r.prims[0].vertices[1].position;
            let (low, high) = if orientation == GLU_OUTSIDE {
                (v0, v1)
            } else {
                (v1, v0)
            };
            assert_eq!(low, [0.0, 1.0, 0.0]);
            assert_eq!(high[2], 2.0 / 3.0);
        }
        let mut r = Recorder::new();
        cylinder(
            &q(GLU_FLAT, GLU_OUTSIDE, GLU_FILL),
            &mut r,
            1.0,
            1.0,
            1.0,
            8,
            1,
        )
        .unwrap();
        assert_eq!(misoriented(&r.triangles()), 0);
        let mut r = Recorder::new();
        cylinder(
            &q(GLU_NONE, GLU_OUTSIDE, GLU_SILHOUETTE),
            &mut r,
            1.0,
            1.0,
            1.0,
            8,
            3,
        )
        .unwrap();
        assert_eq!(r.prims.len(), 2 + 8);
        let mut r = Recorder::new();
        cylinder(
            &q(GLU_NONE, GLU_OUTSIDE, GLU_LINE),
            &mut r,
            1.0,
            1.0,
            1.0,
            8,
            3,
        )
        .unwrap();
        assert_eq!(r.prims.len(), 2 + 2 + 8);
    }

    #[test]
    fn disks_face_their_orientation() {
        for (orientation, z) in [(GLU_OUTSIDE, 1.0f32), (GLU_INSIDE, -1.0)] {
            for inner in [0.0, 0.4] {
                let mut r = Recorder::new();
                disk(
                    &q(GLU_SMOOTH, orientation, GLU_FILL),
                    &mut r,
                    inner,
                    1.0,
                    12,
                    3,
                )
                .unwrap();
                let tris = proper(&r.triangles());
                assert!(!tris.is_empty());
                for t in &tris {
                    let n = crate::glu::mesh_check::face_normal(t);
                    assert!(n[2] * z > 0.0);
                    assert_eq!(t[0].normal, [0.0, 0.0, z]);
                }
                let strips = if inner == 0.0 { 2 } else { 3 };
                assert_eq!(
                    r.prims
                        .iter()
                        .filter(|p| p.mode == mode::QUAD_STRIP)
                        .count(),
                    strips
                );
            }
        }
    }

    #[test]
    fn partial_disk_starts_at_start_angle_clockwise_from_y() {
        let mut r = Recorder::new();
        partial_disk(
            &q(GLU_NONE, GLU_OUTSIDE, GLU_SILHOUETTE),
            &mut r,
            0.5,
            1.0,
            6,
            2,
            90.0,
            90.0,
        )
        .unwrap();
        // Two radial edges and two arcs.
        assert_eq!(r.prims.len(), 4);
        let p = r.prims[0].vertices[0].position;
        assert!((p[0] - 1.0).abs() < 1e-6 && p[1].abs() < 1e-6, "{p:?}");
        let q_end = r.prims[1].vertices[0].position;
        assert!(
            q_end[0].abs() < 1e-6 && (q_end[1] + 1.0).abs() < 1e-6,
            "{q_end:?}"
        );
        // A negative sweep is the same sector.
        let mut a = Recorder::new();
        let mut b = Recorder::new();
        let quad = q(GLU_SMOOTH, GLU_OUTSIDE, GLU_FILL);
        partial_disk(&quad, &mut a, 0.2, 1.0, 6, 2, 120.0, -90.0).unwrap();
        partial_disk(&quad, &mut b, 0.2, 1.0, 6, 2, 30.0, 90.0).unwrap();
        assert_eq!(a.prims, b.prims);
    }

    #[test]
    fn invalid_values_are_reported_and_draw_nothing() {
        let quad = Quadric::default();
        let mut r = Recorder::new();
        assert_eq!(sphere(&quad, &mut r, 1.0, 1, 4), Err(GLU_INVALID_VALUE));
        assert_eq!(sphere(&quad, &mut r, -1.0, 8, 4), Err(GLU_INVALID_VALUE));
        assert_eq!(
            cylinder(&quad, &mut r, 1.0, 1.0, 0.0, 8, 0),
            Err(GLU_INVALID_VALUE)
        );
        assert_eq!(
            cylinder(&quad, &mut r, 0.0, 0.0, 0.0, 8, 1),
            Err(GLU_INVALID_VALUE)
        );
        assert_eq!(disk(&quad, &mut r, 0.5, 0.2, 8, 1), Err(GLU_INVALID_VALUE));
        assert_eq!(disk(&quad, &mut r, 0.0, 1.0, 8, 0), Err(GLU_INVALID_VALUE));
        assert!(r.prims.is_empty());
        let mut quad = quad;
        assert_eq!(quad.set_normals(7), Err(GLU_INVALID_ENUM));
        assert_eq!(quad.set_draw_style(GLU_SMOOTH), Err(GLU_INVALID_ENUM));
        assert_eq!(quad.set_orientation(GLU_FILL), Err(GLU_INVALID_ENUM));
        assert_eq!(quad, Quadric::default());
    }
}
