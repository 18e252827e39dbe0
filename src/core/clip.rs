//! Homogeneous clipping (OpenGL 1.5, section 2.12): against the view volume
//! `-w <= x, y, z <= w` and the enabled user planes, before perspective
//! division, so geometry that crosses the near plane or lies behind the eye is
//! cut correctly.
//!
//! Like llvmpipe, x and y are clipped only against a guard band well outside the
//! viewport: inside it the rasterizer's scissor to the viewport does the same job
//! without creating new vertices. Near, far and user planes are always clipped.
//! A new vertex is always interpolated from the inside vertex toward the outside
//! one, so an edge shared by two triangles is cut at bit-identical points.

use glam::Vec4;

/// User clip planes (`GL_MAX_CLIP_PLANES`).
pub const MAX_CLIP_PLANES: usize = 6;
/// Per-vertex interpolated attributes: front primary, front secondary, back
/// primary, back secondary, texture coordinate, fog coordinate (in x).
pub const NUM_ATTRS: usize = 6;
/// [`NUM_ATTRS`] plus what per-fragment lighting interpolates (eye-space position,
/// normal and its length, current colour: `raster::shade::LitVertex`). Only
/// batches lit per fragment carry them; every clipping routine is generic over
/// the attribute count, so other vertices stay as small as before.
pub const NUM_LIT_ATTRS: usize = NUM_ATTRS + 3;

/// A vertex as clipping sees it, with `N` attributes interpolated linearly in
/// clip space (which is perspective-correct: section 2.12, equation 2.3).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ClipVertex<const N: usize = NUM_ATTRS> {
    pub clip: Vec4,
    pub attrs: [Vec4; N],
    /// Signed distances to the enabled user planes (eye space; inside >= 0).
    pub dist: [f32; MAX_CLIP_PLANES],
}

impl<const N: usize> ClipVertex<N> {
    fn lerp(&self, other: &ClipVertex<N>, t: f32) -> ClipVertex<N> {
        let mut out = *self;
        out.clip = self.clip + (other.clip - self.clip) * t;
        for k in 0..N {
            out.attrs[k] = self.attrs[k] + (other.attrs[k] - self.attrs[k]) * t;
        }
        for k in 0..MAX_CLIP_PLANES {
            out.dist[k] = self.dist[k] + (other.dist[k] - self.dist[k]) * t;
        }
        out
    }
}

/// The planes to clip against, as a distance function of a vertex.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ClipPlanes {
    /// Guard-band factors: x is clipped at `|x| <= gx * w`.
    pub guard_x: f32,
    pub guard_y: f32,
    /// Bit k set: user plane k is enabled.
    pub user_mask: u8,
}

/// Number of planes the clipper visits: 6 volume planes then the user planes.
const NUM_PLANES: usize = 6 + MAX_CLIP_PLANES;

impl ClipPlanes {
    #[inline]
    fn distance<const N: usize>(&self, plane: usize, v: &ClipVertex<N>) -> f32 {
        let c = v.clip;
        match plane {
            0 => c.z + c.w,
            1 => c.w - c.z,
            2 => self.guard_x * c.w + c.x,
            3 => self.guard_x * c.w - c.x,
            4 => self.guard_y * c.w + c.y,
            5 => self.guard_y * c.w - c.y,
            k => v.dist[k - 6],
        }
    }

    #[inline]
    fn active(&self, plane: usize) -> bool {
        plane < 6 || self.user_mask & (1 << (plane - 6)) != 0
    }

    /// Puts `v`, just interpolated onto `plane`, exactly on it: the coordinate the
    /// plane bounds is set from `w`. Interpolating between two vertices far apart
    /// (coordinates near 1e24 on either side of the guard band) cancels
    /// catastrophically in that coordinate and can leave the new vertex anywhere
    /// up to `|x| * 2^-24` away, far outside the plane it was clipped against; the
    /// other coordinates and the attributes interpolate with a well-conditioned `t`.
    #[inline]
    fn snap<const N: usize>(&self, plane: usize, v: &mut ClipVertex<N>) {
        let w = v.clip.w;
        match plane {
            0 => v.clip.z = -w,
            1 => v.clip.z = w,
            2 => v.clip.x = -self.guard_x * w,
            3 => v.clip.x = self.guard_x * w,
            4 => v.clip.y = -self.guard_y * w,
            5 => v.clip.y = self.guard_y * w,
            k => v.dist[k - 6] = 0.0,
        }
    }

    /// Inside the six volume planes up to a relative rounding tolerance (what
    /// bounds the window position; user planes only cut within it).
    fn nearly_inside<const N: usize>(&self, v: &ClipVertex<N>) -> bool {
        let tol = (-1e-5 * v.clip.w.abs()).min(-1e-30);
        (0..6).all(|p| self.distance(p, v) >= tol)
    }

    /// Bit mask of the planes `v` is outside of (NaN counts as outside).
    #[inline]
    pub fn outcode<const N: usize>(&self, v: &ClipVertex<N>) -> u16 {
        let c = v.clip;
        // The six volume planes with the arithmetic of `distance` (a - b is
        // a + (-b) exactly, and addition commutes), four lanes at a time: this
        // runs for every vertex.
        let (gx, gy) = (self.guard_x * c.w, self.guard_y * c.w);
        let d = Vec4::new(c.w, c.w, gx, gx) + Vec4::new(c.z, -c.z, c.x, -c.x);
        let e = glam::Vec2::new(gy, gy) + glam::Vec2::new(c.y, -c.y);
        // Lanes not `>= 0` (negative or NaN) are outside.
        let inside = d.cmpge(Vec4::ZERO).bitmask() | e.cmpge(glam::Vec2::ZERO).bitmask() << 4;
        let mut code = (!inside & 0x3F) as u16;
        if self.user_mask != 0 {
            for p in 6..NUM_PLANES {
                if self.active(p) && !(self.distance(p, v) >= 0.0) {
                    code |= 1 << p;
                }
            }
        }
        code
    }
}

/// Maximum vertices of a clipped triangle (3 plus one per plane).
pub const MAX_POLY: usize = 3 + NUM_PLANES;

/// A clipped polygon. `edges[k]` is the edge flag of the edge from vertex k to k+1.
#[derive(Clone, Debug)]
pub struct Polygon<const N: usize = NUM_ATTRS> {
    pub verts: [ClipVertex<N>; MAX_POLY],
    pub edges: [bool; MAX_POLY],
    pub len: usize,
}

impl<const N: usize> Polygon<N> {
    pub fn vertices(&self) -> &[ClipVertex<N>] {
        &self.verts[..self.len]
    }
}

/// Clips a triangle (Sutherland-Hodgman over each active plane the triangle
/// crosses). Returns `None` when nothing is left. `edge_flags` bit k is the flag of
/// the edge from `tri[k]`; edges created along a clip plane are not boundary edges.
pub fn clip_triangle<const N: usize>(
    planes: &ClipPlanes,
    tri: [&ClipVertex<N>; 3],
    edge_flags: u8,
    out: &mut Polygon<N>,
) -> bool {
    let codes = [
        planes.outcode(tri[0]),
        planes.outcode(tri[1]),
        planes.outcode(tri[2]),
    ];
    if codes[0] & codes[1] & codes[2] != 0 {
        return false;
    }
    for (k, v) in tri.iter().enumerate() {
        out.verts[k] = **v;
        out.edges[k] = edge_flags & (1 << k) != 0;
    }
    out.len = 3;
    let crossing = codes[0] | codes[1] | codes[2];
    if crossing == 0 {
        return true;
    }
    let mut tmp = out.clone();
    for plane in 0..NUM_PLANES {
        if crossing & (1 << plane) == 0 {
            continue;
        }
        std::mem::swap(out, &mut tmp);
        out.len = 0;
        let n = tmp.len;
        for i in 0..n {
            let a = &tmp.verts[i];
            let b = &tmp.verts[(i + 1) % n];
            let da = planes.distance(plane, a);
            let db = planes.distance(plane, b);
            let a_in = da >= 0.0;
            let b_in = db >= 0.0;
            if a_in {
                push(out, *a, tmp.edges[i]);
            }
            if a_in != b_in {
                // Interpolate from the inside vertex toward the outside one, unless
                // the crossing is within rounding distance of the outside vertex.
                let (inside, outside, di, d_o) = if a_in { (a, b, da, db) } else { (b, a, db, da) };
                let rest = d_o / (d_o - di);
                let mut v = if rest < FAR_END {
                    outside.lerp(inside, rest)
                } else {
                    inside.lerp(outside, di / (di - d_o))
                };
                planes.snap(plane, &mut v);
                // Entering the inside: the new vertex starts the remainder of the
                // original edge; leaving: it starts an edge along the clip plane.
                push(out, v, if a_in { false } else { tmp.edges[i] });
            }
        }
        if out.len < 3 {
            return false;
        }
    }
    // As for lines: a polygon whose new vertices f32 could not place (they would
    // map to window positions near infinity) is dropped.
    out.vertices().iter().all(|v| planes.nearly_inside(v))
}

fn push<const N: usize>(p: &mut Polygon<N>, v: ClipVertex<N>, edge: bool) {
    if p.len < MAX_POLY {
        p.verts[p.len] = v;
        p.edges[p.len] = edge;
        p.len += 1;
    }
}

/// Clips a line segment; returns the (possibly shortened) endpoints.
pub fn clip_line<const N: usize>(
    planes: &ClipPlanes,
    a: &ClipVertex<N>,
    b: &ClipVertex<N>,
) -> Option<(ClipVertex<N>, ClipVertex<N>)> {
    let (ca, cb) = (planes.outcode(a), planes.outcode(b));
    if ca & cb != 0 {
        return None;
    }
    if ca | cb == 0 {
        return Some((*a, *b));
    }
    // Each end moves towards the other to the deepest crossing of a plane it is
    // outside of: `a` by the fraction `t` of the segment, `b` by `s`, each also
    // kept as measured from the other end (`1 - t`, `1 - s`) straight from the
    // distances, so that a crossing within rounding distance of the far end
    // (where `t` rounds to 1 while the coordinates still differ by orders of
    // magnitude) is still placed exactly.
    let mut ea = End::default();
    let mut eb = End::default();
    for plane in 0..NUM_PLANES {
        if (ca | cb) & (1 << plane) == 0 {
            continue;
        }
        let da = planes.distance(plane, a);
        let db = planes.distance(plane, b);
        if !(da >= 0.0) && !(db >= 0.0) {
            return None;
        }
        if !(da >= 0.0) {
            ea.deeper(da / (da - db), db / (db - da), plane);
        } else if !(db >= 0.0) {
            eb.deeper(db / (db - da), da / (da - db), plane);
        }
        if ea.passes(&eb) {
            return None;
        }
    }
    let mut na = ea.point(a, b);
    let mut nb = eb.point(b, a);
    if let Some(p) = ea.plane {
        planes.snap(p, &mut na);
    }
    if let Some(p) = eb.plane {
        planes.snap(p, &mut nb);
    }
    // Where f32 cannot place the crossings (coordinates spanning ~1e30 and more),
    // an end may still be outside; such a segment is dropped rather than drawn
    // towards a window position near infinity.
    if !(planes.nearly_inside(&na) && planes.nearly_inside(&nb)) {
        return None;
    }
    Some((na, nb))
}

/// How far one end of a clipped segment moves towards the other.
#[derive(Default)]
struct End {
    /// Fraction of the segment, from this end.
    t: f32,
    /// The same crossing as a fraction from the other end (`1 - t`, computed directly).
    rest: f32,
    /// The plane that cut deepest, if any.
    plane: Option<usize>,
}

/// Crossings closer than this fraction of the segment to the far end are
/// interpolated from the far end: from this end they would cancel.
const FAR_END: f32 = 1.0 / 1_048_576.0;

impl End {
    fn deeper(&mut self, t: f32, rest: f32, plane: usize) {
        let deeper = if self.plane.is_some() && t >= 0.5 && self.t >= 0.5 {
            rest < self.rest
        } else {
            t > self.t
        };
        if deeper || self.plane.is_none() {
            *self = End {
                t,
                rest,
                plane: Some(plane),
            };
        }
    }

    /// Whether this end, moved, passes `other` moved: the segment is then empty.
    /// Compared on the side where the fractions are well-conditioned (`t + s > 1`
    /// in exact arithmetic).
    fn passes(&self, other: &End) -> bool {
        if self.t >= 0.5 {
            self.rest < other.t
        } else if other.t >= 0.5 {
            other.rest < self.t
        } else {
            false
        }
    }

    /// The moved end, from `this` towards `other`.
    fn point<const N: usize>(&self, this: &ClipVertex<N>, other: &ClipVertex<N>) -> ClipVertex<N> {
        match self.plane {
            None => *this,
            Some(_) if self.rest < FAR_END => other.lerp(this, self.rest),
            Some(_) => this.lerp(other, self.t),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn v(x: f32, y: f32, z: f32, w: f32) -> ClipVertex {
        ClipVertex {
            clip: Vec4::new(x, y, z, w),
            attrs: [Vec4::ZERO; NUM_ATTRS],
            dist: [0.0; MAX_CLIP_PLANES],
        }
    }

    const PLANES: ClipPlanes = ClipPlanes {
        guard_x: 1.0,
        guard_y: 1.0,
        user_mask: 0,
    };

    /// The branch-free outcode is the definition: bit p set when the vertex is not
    /// on the inner side of active plane p (NaN included), for random and
    /// special coordinates, guard bands and user-plane masks.
    #[test]
    fn outcode_matches_the_plane_distances() {
        let special = [
            0.0,
            -0.0,
            1.0,
            -1.0,
            1e30,
            -1e30,
            f32::NAN,
            f32::INFINITY,
            f32::NEG_INFINITY,
        ];
        let mut s = 12345u64;
        let mut next = move || {
            s = s
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            let r = (s >> 40) as f32 / (1u64 << 24) as f32;
            if s >> 60 == 0 {
                special[(s >> 32) as usize % special.len()]
            } else {
                (r - 0.5) * 6.0
            }
        };
        for i in 0..20000 {
            let mut vert = v(next(), next(), next(), next());
            for d in &mut vert.dist {
                *d = next();
            }
            let planes = ClipPlanes {
                guard_x: [1.0, 32.0, 1e3][i % 3],
                guard_y: [1.0, 7.5, 1e3][i % 3],
                user_mask: ((i as u32).wrapping_mul(2654435761) >> 26) as u8,
            };
            let mut want = 0u16;
            for p in 0..NUM_PLANES {
                if planes.active(p) && !(planes.distance(p, &vert) >= 0.0) {
                    want |= 1 << p;
                }
            }
            assert_eq!(
                planes.outcode(&vert),
                want,
                "{:?} {:?}",
                vert.clip,
                planes.user_mask
            );
        }
    }

    #[test]
    fn triangle_inside_is_untouched() {
        let mut p = Polygon {
            verts: [v(0.0, 0.0, 0.0, 1.0); MAX_POLY],
            edges: [false; MAX_POLY],
            len: 0,
        };
        let (a, b, c) = (
            v(0.0, 0.0, 0.0, 1.0),
            v(0.5, 0.0, 0.0, 1.0),
            v(0.0, 0.5, 0.0, 1.0),
        );
        assert!(clip_triangle(&PLANES, [&a, &b, &c], 7, &mut p));
        assert_eq!(p.len, 3);
    }

    #[test]
    fn triangle_crossing_near_plane_stays_in_front_of_it() {
        let mut p = Polygon {
            verts: [v(0.0, 0.0, 0.0, 1.0); MAX_POLY],
            edges: [false; MAX_POLY],
            len: 0,
        };
        // One vertex behind the eye (w < 0).
        let (a, b, c) = (
            v(0.0, 0.0, 0.5, 1.0),
            v(0.5, 0.0, 0.5, 1.0),
            v(0.0, 0.5, -3.0, -1.0),
        );
        assert!(clip_triangle(&PLANES, [&a, &b, &c], 7, &mut p));
        assert_eq!(p.len, 4);
        for cv in p.vertices() {
            assert!(cv.clip.z + cv.clip.w >= -1e-6);
            assert!(cv.clip.w > 0.0);
        }
    }

    #[test]
    fn triangle_behind_the_eye_is_rejected() {
        let mut p = Polygon {
            verts: [v(0.0, 0.0, 0.0, 1.0); MAX_POLY],
            edges: [false; MAX_POLY],
            len: 0,
        };
        let (a, b, c) = (
            v(0.0, 0.0, 2.0, -1.0),
            v(0.5, 0.0, 2.0, -1.0),
            v(0.0, 0.5, 2.0, -1.0),
        );
        assert!(!clip_triangle(&PLANES, [&a, &b, &c], 7, &mut p));
    }

    #[test]
    fn nan_vertex_is_clipped_away() {
        let mut p = Polygon {
            verts: [v(0.0, 0.0, 0.0, 1.0); MAX_POLY],
            edges: [false; MAX_POLY],
            len: 0,
        };
        let (a, b, c) = (
            v(f32::NAN, 0.0, 0.0, 1.0),
            v(f32::NAN, 0.0, 0.0, 1.0),
            v(f32::NAN, 0.5, 0.0, 1.0),
        );
        assert!(!clip_triangle(&PLANES, [&a, &b, &c], 7, &mut p));
    }

    #[test]
    fn far_apart_vertices_are_clipped_onto_the_guard_band() {
        // Found by fuzzing: the x of the new vertices used to come out near -1.4e17,
        // far outside the guard band, and a polygon-mode line over it never ended.
        let planes = ClipPlanes {
            guard_x: 1213.6296,
            guard_y: 32768.0,
            user_mask: 0,
        };
        let mut p = Polygon {
            verts: [v(0.0, 0.0, 0.0, 1.0); MAX_POLY],
            edges: [false; MAX_POLY],
            len: 0,
        };
        let (a, b, c) = (
            v(-1.421875e24, -1.0e-4, -1.7e-6, 2.000037),
            v(1.875e24, 1.6e-5, -2.1e-6, 2.0000708),
            v(8.4375e23, -1.96e-4, -5.7e-6, 1.9999975),
        );
        assert!(clip_triangle(&planes, [&a, &b, &c], 7, &mut p));
        for cv in p.vertices() {
            let bound = planes.guard_x * cv.clip.w;
            assert!(
                cv.clip.x.abs() <= bound * (1.0 + 1e-6),
                "{:?} outside |x| <= {bound}",
                cv.clip
            );
            assert!(cv.clip.y.abs() <= 1e-3, "{:?}", cv.clip);
        }
        let (na, nb) = clip_line(&planes, &a, &b).unwrap();
        for cv in [na, nb] {
            assert!(
                cv.clip.x.abs() <= planes.guard_x * cv.clip.w * (1.0 + 1e-6),
                "{:?}",
                cv.clip
            );
        }
    }

    #[test]
    fn line_end_far_outside_next_to_a_far_inside_end_is_still_clipped() {
        // Found by fuzzing: t = da / (da - db) rounded to exactly 1, the outside end
        // was kept, and a line to window y ~ 1e30 reached the rasterizer.
        let a = v(-1.0746314e-36, -0.3726249, 787.80743, 1.8896164e37);
        let b = v(60.78453, 1535286.1, -3.1558706e22, 9.090137e-24);
        let (na, nb) = clip_line(&PLANES, &a, &b).unwrap();
        for cv in [na, nb] {
            let c = cv.clip;
            assert!(c.w > 0.0, "{c:?}");
            for k in [c.x, c.y, c.z] {
                assert!(
                    k.abs() <= c.w * (1.0 + 1e-5),
                    "{c:?} outside the view volume"
                );
            }
        }
    }

    #[test]
    fn segment_outside_the_volume_by_a_hair_at_1e36_is_rejected() {
        // Found by fuzzing: t + s rounded to 1 though the crossings had passed each
        // other, and an end at window y ~ 1e10 went to the rasterizer.
        let a = v(-439.18668, 2.8814367e36, -10.599519, 2.0301454e27);
        let b = v(-8.4050887e-13, -1.6977038e-16, 354245080000.0, 8.265195e-39);
        if let Some((na, nb)) = clip_line(&PLANES, &a, &b) {
            for c in [na.clip, nb.clip] {
                for k in [c.x, c.y, c.z] {
                    assert!(
                        k.abs() <= c.w * (1.0 + 1e-5),
                        "{c:?} outside the view volume"
                    );
                }
            }
        }
    }

    #[test]
    fn line_is_cut_at_the_far_plane() {
        let (a, b) = (v(0.0, 0.0, 0.0, 1.0), v(0.0, 0.0, 3.0, 1.0));
        let (_, nb) = clip_line(&PLANES, &a, &b).unwrap();
        assert!((nb.clip.z - 1.0).abs() < 1e-6);
    }
}
