//! The analytic ground truth: the lighting of OpenGL 1.5 section 2.14.1 evaluated in f64 at every
//! pixel centre on the exact surface (a sphere or a finite plane), quantized to 8 bits.
//!
//! For each pixel centre the exact eye ray is cast (the inverse of `glFrustum` and of the
//! surface's modelview, a translation along -z and a rotation about x), intersected with the
//! exact surface between the near and far planes, and shaded with the exact normal. This is the
//! Phong/Blinn model as the lecture states it, per pixel: where per-vertex (Gouraud) lighting or
//! a coarse mesh departs from it, the physical error shows it.

/// A point or direction in eye coordinates.
pub type V3 = [f64; 3];

fn dot(a: V3, b: V3) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}
fn sub(a: V3, b: V3) -> V3 {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
}
fn add(a: V3, b: V3) -> V3 {
    [a[0] + b[0], a[1] + b[1], a[2] + b[2]]
}
fn scale(a: V3, s: f64) -> V3 {
    [a[0] * s, a[1] * s, a[2] * s]
}
fn norm(a: V3) -> V3 {
    let l = dot(a, a).sqrt();
    if l > 0.0 {
        scale(a, 1.0 / l)
    } else {
        a
    }
}

/// One light source (section 2.14.1, table 2.10), position and spot direction in eye coordinates.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Light {
    pub position: [f64; 4],
    pub ambient: [f64; 4],
    pub diffuse: [f64; 4],
    pub specular: [f64; 4],
    pub spot_direction: V3,
    pub spot_exponent: f64,
    /// Degrees; 180 means no spotlight.
    pub spot_cutoff: f64,
    /// Constant, linear, quadratic attenuation.
    pub attenuation: [f64; 3],
}

impl Light {
    /// From the 24-value LIGHT layout of `scenes/params.h`.
    pub fn from_layout(v: &[f64]) -> Light {
        let q = |i: usize| [v[i], v[i + 1], v[i + 2], v[i + 3]];
        Light {
            position: q(0),
            ambient: q(4),
            diffuse: q(8),
            specular: q(12),
            spot_direction: [v[16], v[17], v[18]],
            spot_exponent: v[19],
            spot_cutoff: v[20],
            attenuation: [v[21], v[22], v[23]],
        }
    }
}

/// Front material (section 2.14.1, table 2.8).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Material {
    pub ambient: [f64; 4],
    pub diffuse: [f64; 4],
    pub specular: [f64; 4],
    pub emission: [f64; 4],
    pub shininess: f64,
}

impl Material {
    /// From the 17-value MATERIAL layout of `scenes/params.h`.
    pub fn from_layout(v: &[f64]) -> Material {
        let q = |i: usize| [v[i], v[i + 1], v[i + 2], v[i + 3]];
        Material {
            ambient: q(0),
            diffuse: q(4),
            specular: q(8),
            emission: q(12),
            shininess: v[16],
        }
    }
}

/// The surface, in object coordinates.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Shape {
    /// A sphere of this radius about the origin.
    Sphere { radius: f64 },
    /// The square |x|, |y| <= half of the plane z = 0, normal +z.
    Plane { half: f64 },
}

/// Everything the truth needs to know about a scene.
#[derive(Clone, Debug, PartialEq)]
pub struct Scene {
    /// `glFrustum(left, right, bottom, top, near, far)`.
    pub frustum: [f64; 6],
    /// The modelview is `glTranslatef(0, 0, -distance)` then `glRotatef(tilt, 1, 0, 0)`.
    pub distance: f64,
    pub tilt_degrees: f64,
    pub shape: Shape,
    pub lights: Vec<Light>,
    pub material: Material,
    /// `GL_LIGHT_MODEL_AMBIENT`.
    pub model_ambient: [f64; 4],
    pub local_viewer: bool,
    pub separate_specular: bool,
}

impl Scene {
    /// Builds a scene from the params.h layouts.
    pub fn from_layouts(
        geom: (f64, f64, Shape),
        lights: &[f64],
        material: &[f64],
        model: &[f64],
    ) -> Scene {
        Scene {
            frustum: crate::params::FRUSTUM,
            distance: geom.0,
            tilt_degrees: geom.1,
            shape: geom.2,
            lights: lights.chunks(24).map(Light::from_layout).collect(),
            material: Material::from_layout(material),
            model_ambient: [model[0], model[1], model[2], model[3]],
            local_viewer: model[4] != 0.0,
            separate_specular: model[5] != 0.0,
        }
    }

    /// Rotation about x by the tilt (`glRotatef(tilt, 1, 0, 0)`), applied to a vector.
    fn rotate(&self, v: V3, inverse: bool) -> V3 {
        let a = self.tilt_degrees.to_radians() * if inverse { -1.0 } else { 1.0 };
        let (s, c) = a.sin_cos();
        [v[0], c * v[1] - s * v[2], s * v[1] + c * v[2]]
    }

    /// Object coordinates to eye coordinates (modelview).
    fn to_eye(&self, p: V3) -> V3 {
        add(self.rotate(p, false), [0.0, 0.0, -self.distance])
    }

    /// Eye coordinates to object coordinates (inverse modelview).
    fn to_object(&self, p: V3) -> V3 {
        self.rotate(add(p, [0.0, 0.0, self.distance]), true)
    }

    /// The eye-space point and unit normal where the ray through window position (`wx`, `wy`)
    /// (origin bottom left, pixels of a `w` x `h` viewport) first meets the surface between the
    /// near and far planes, or `None`.
    pub fn hit(&self, wx: f64, wy: f64, w: usize, h: usize) -> Option<(V3, V3)> {
        let [l, r, b, t, n, f] = self.frustum;
        // The inverse of the frustum: the point of the near plane seen at this window position.
        let dir: V3 = [l + (r - l) * wx / w as f64, b + (t - b) * wy / h as f64, -n];
        // Eye ray origin * (1 - s) ... points are s * dir, s = 1 at the near plane, f/n at far.
        let o = self.to_object([0.0, 0.0, 0.0]);
        let d = self.rotate(dir, true);
        let s = match self.shape {
            Shape::Sphere { radius } => {
                let a = dot(d, d);
                let bq = 2.0 * dot(o, d);
                let c = dot(o, o) - radius * radius;
                let disc = bq * bq - 4.0 * a * c;
                if disc < 0.0 {
                    return None;
                }
                let sq = disc.sqrt();
                let s0 = (-bq - sq) / (2.0 * a);
                let s1 = (-bq + sq) / (2.0 * a);
                if s0 >= 1.0 {
                    s0
                } else {
                    s1
                }
            }
            Shape::Plane { half } => {
                if d[2] == 0.0 {
                    return None;
                }
                let s = -o[2] / d[2];
                let p = add(o, scale(d, s));
                if p[0].abs() > half || p[1].abs() > half {
                    return None;
                }
                s
            }
        };
        if !(1.0..=f / n).contains(&s) {
            return None;
        }
        let p_obj = add(o, scale(d, s));
        let n_obj = match self.shape {
            Shape::Sphere { .. } => norm(p_obj),
            Shape::Plane { .. } => [0.0, 0.0, 1.0],
        };
        Some((self.to_eye(p_obj), norm(self.rotate(n_obj, false))))
    }

    /// The lit colour (RGB, clamped to [0, 1]) at eye-space point `v` with unit normal `n`:
    /// section 2.14.1, front face, with the colour sum of section 3.9 for separate specular.
    // The channel index c runs over several parallel arrays, as in the equation.
    #[allow(clippy::needless_range_loop)]
    pub fn shade(&self, v: V3, n: V3) -> V3 {
        let m = &self.material;
        let mut primary: V3 = [0.0; 3];
        let mut secondary: V3 = [0.0; 3];
        for c in 0..3 {
            primary[c] = m.emission[c] + m.ambient[c] * self.model_ambient[c];
        }
        for light in &self.lights {
            let p = light.position;
            // VP_pli, unit, and the attenuation factor.
            let (vp, att) = if p[3] != 0.0 {
                let pl = [p[0] / p[3], p[1] / p[3], p[2] / p[3]];
                let to_light = sub(pl, v);
                let d = dot(to_light, to_light).sqrt();
                let [k0, k1, k2] = light.attenuation;
                (norm(to_light), 1.0 / (k0 + k1 * d + k2 * d * d))
            } else {
                (norm([p[0], p[1], p[2]]), 1.0)
            };
            // Spotlight factor: (P_pli V) . s_dli, raised to s_rli, zero outside the cone.
            let spot = if light.spot_cutoff == 180.0 {
                1.0
            } else {
                let c = dot(scale(vp, -1.0), norm(light.spot_direction));
                if c >= light.spot_cutoff.to_radians().cos() {
                    c.max(0.0).powf(light.spot_exponent)
                } else {
                    0.0
                }
            };
            let ndl = dot(n, vp).max(0.0);
            let eye_dir = if self.local_viewer {
                norm(scale(v, -1.0))
            } else {
                [0.0, 0.0, 1.0]
            };
            let h = norm(add(vp, eye_dir));
            let f = if ndl != 0.0 { 1.0 } else { 0.0 };
            let spec = f * dot(n, h).max(0.0).powf(m.shininess);
            for c in 0..3 {
                primary[c] += att
                    * spot
                    * (m.ambient[c] * light.ambient[c] + ndl * m.diffuse[c] * light.diffuse[c]);
                secondary[c] += att * spot * spec * m.specular[c] * light.specular[c];
            }
        }
        let clamp = |x: f64| x.clamp(0.0, 1.0);
        let mut out = [0.0; 3];
        for c in 0..3 {
            out[c] = if self.separate_specular {
                clamp(clamp(primary[c]) + clamp(secondary[c]))
            } else {
                clamp(primary[c] + secondary[c])
            };
        }
        out
    }

    /// Renders the truth at `w` x `h` (rows top first, like the PPMs).
    pub fn render(&self, w: usize, h: usize) -> Truth {
        let mut rgb = vec![0u8; w * h * 3];
        let mut covered = vec![false; w * h];
        let bg = crate::params::CLEAR_RGB.map(quantize);
        for row in 0..h {
            let wy = (h - 1 - row) as f64 + 0.5;
            for x in 0..w {
                let i = row * w + x;
                let colour = match self.hit(x as f64 + 0.5, wy, w, h) {
                    Some((p, n)) => {
                        covered[i] = true;
                        self.shade(p, n).map(quantize)
                    }
                    None => bg,
                };
                rgb[3 * i..3 * i + 3].copy_from_slice(&colour);
            }
        }
        Truth {
            width: w,
            height: h,
            rgb,
            covered,
        }
    }
}

/// A colour component in [0, 1] to 8 bits, rounding to nearest (section 2.14.9's conversion).
pub fn quantize(c: f64) -> u8 {
    (c.clamp(0.0, 1.0) * 255.0).round() as u8
}

/// A rendered truth image.
#[derive(Clone, Debug)]
pub struct Truth {
    pub width: usize,
    pub height: usize,
    /// RGB, top row first.
    pub rgb: Vec<u8>,
    /// Whether the exact surface covers each pixel centre.
    pub covered: Vec<bool>,
}

#[cfg(test)]
mod tests {
    use super::*;

    fn white(level: f64) -> [f64; 4] {
        [level, level, level, 1.0]
    }

    fn light(position: [f64; 4], diffuse: f64, specular: f64) -> Light {
        Light {
            position,
            ambient: white(0.0),
            diffuse: white(diffuse),
            specular: white(specular),
            spot_direction: [0.0, 0.0, -1.0],
            spot_exponent: 0.0,
            spot_cutoff: 180.0,
            attenuation: [1.0, 0.0, 0.0],
        }
    }

    fn scene(shape: Shape, lights: Vec<Light>) -> Scene {
        Scene {
            frustum: [-0.5, 0.5, -0.5, 0.5, 1.0, 20.0],
            distance: 3.0,
            tilt_degrees: 0.0,
            shape,
            lights,
            material: Material {
                ambient: white(0.0),
                diffuse: white(0.6),
                specular: white(0.5),
                emission: white(0.0),
                shininess: 10.0,
            },
            model_ambient: white(0.0),
            local_viewer: false,
            separate_specular: false,
        }
    }

    fn px(t: &Truth, x: usize, row: usize) -> [u8; 3] {
        let i = 3 * (row * t.width + x);
        [t.rgb[i], t.rgb[i + 1], t.rgb[i + 2]]
    }

    #[test]
    fn sphere_centre_facing_a_directional_light() {
        // Light along +z, infinite viewer: at the centre n = VP = h = (0,0,1), so the colour is
        // diffuse 0.6 * 1.0 + specular 0.5 * 0.4 * 1^10 = 0.8 -> 204.
        let s = scene(
            Shape::Sphere { radius: 1.0 },
            vec![light([0.0, 0.0, 1.0, 0.0], 1.0, 0.4)],
        );
        let t = s.render(101, 101);
        assert_eq!(px(&t, 50, 50), [204, 204, 204]);
        // Tilting a sphere about its centre changes nothing.
        let mut tilted = s.clone();
        tilted.tilt_degrees = -60.0;
        assert_eq!(px(&tilted.render(101, 101), 50, 50), [204, 204, 204]);
        // The corner sees the background.
        assert!(!t.covered[0]);
        assert_eq!(px(&t, 0, 0), [0, 0, 0]);
    }

    #[test]
    fn sphere_silhouette_is_the_tangent_cone() {
        // A unit sphere at distance 3 covers exactly the rays within asin(1/3) of -z.
        let s = scene(
            Shape::Sphere { radius: 1.0 },
            vec![light([0.0, 0.0, 1.0, 0.0], 1.0, 0.0)],
        );
        let (w, h) = (64, 64);
        let t = s.render(w, h);
        let mut count = 0;
        for row in 0..h {
            for x in 0..w {
                let ex = -0.5 + (x as f64 + 0.5) / w as f64;
                let ey = -0.5 + ((h - 1 - row) as f64 + 0.5) / h as f64;
                // sin^2 of the angle between (ex, ey, -1) and -z.
                let sin2 = (ex * ex + ey * ey) / (ex * ex + ey * ey + 1.0);
                let inside = sin2 < 1.0 / 9.0;
                assert_eq!(t.covered[row * w + x], inside, "pixel {x},{row}");
                count += inside as usize;
            }
        }
        // About pi * (tan(asin(1/3)) * 64)^2 = pi * 22.6^2 = 1608 pixels.
        assert!((1500..1700).contains(&count), "{count}");
    }

    #[test]
    fn plane_under_a_spotlight() {
        // A plane facing the eye at z = -3, a spotlight at the eye pointing down -z, cutoff 20
        // degrees, exponent 2, no attenuation; the diffuse colour is 0.6 * cos^2 * cos where the
        // second cos is n . VP (both equal the angle off the axis), no specular.
        let mut l = light([0.0, 0.0, 0.0, 1.0], 1.0, 0.0);
        l.spot_cutoff = 20.0;
        l.spot_exponent = 2.0;
        let s = scene(Shape::Plane { half: 10.0 }, vec![l]);
        let (w, h) = (101, 101);
        let t = s.render(w, h);
        // The centre: on the axis, 0.6 -> 153.
        assert_eq!(px(&t, 50, 50), [153, 153, 153]);
        // Pixel x = 75 (row 50): eye ray (0.2525, 0, -1): cos = 1/sqrt(1 + 0.2525^2).
        let ex: f64 = -0.5 + 75.5 / 101.0;
        let c = 1.0 / (1.0 + ex * ex).sqrt();
        let want = (0.6 * c * c * c * 255.0).round() as u8;
        assert_eq!(want, 140);
        assert_eq!(px(&t, 75, 50), [want; 3]);
        // The right edge is at atan(0.495) = 26 degrees: outside the cone, black but covered.
        assert!(t.covered[50 * w + 100]);
        assert_eq!(px(&t, 100, 50), [0, 0, 0]);
    }

    #[test]
    fn attenuation_local_viewer_and_separate_specular() {
        // A positional light 1 unit in front of the sphere's front point (0,0,-2): d = 1,
        // attenuation 1 / (0.5 + 0.25 + 0.25) = 1; then with k0 = 1.5: 1 / 2.
        let mut l = light([0.0, 0.0, -1.0, 1.0], 0.8, 1.0);
        l.attenuation = [0.5, 0.25, 0.25];
        let mut s = scene(Shape::Sphere { radius: 1.0 }, vec![l]);
        s.local_viewer = true;
        s.material.diffuse = [0.9, 0.1, 0.1, 1.0];
        s.material.specular = white(0.5);
        let (p, n) = s.hit(50.5, 50.5, 101, 101).expect("centre ray hits");
        assert!((p[2] + 2.0).abs() < 1e-12 && (n[2] - 1.0).abs() < 1e-12);
        // Single colour: red 0.72 + 0.5 = 1.22 clamps to 1; green 0.08 + 0.5 = 0.58.
        let c = s.shade(p, n);
        assert!(
            (c[0] - 1.0).abs() < 1e-12 && (c[1] - 0.58).abs() < 1e-12,
            "{c:?}"
        );
        s.lights[0].attenuation = [1.5, 0.25, 0.25];
        let c = s.shade(p, n);
        assert!(
            (c[0] - 0.61).abs() < 1e-12 && (c[1] - 0.29).abs() < 1e-12,
            "{c:?}"
        );
        // Separate specular (section 3.9: primary and secondary are each clamped, then summed and
        // clamped; without texturing that equals the single colour): attenuation 2 saturates
        // red (1.44 + 1.0), green and blue (0.16 + 1.0) alike.
        s.lights[0].attenuation = [0.25, 0.25, 0.0];
        s.separate_specular = true;
        let c = s.shade(p, n);
        assert_eq!(c.map(quantize), [255, 255, 255]);
        // A point facing away from the light gets no specular (f = 0) and no diffuse.
        let back = s.shade([0.0, 0.0, -4.0], [0.0, 0.0, -1.0]);
        assert_eq!(back, [0.0, 0.0, 0.0]);
    }

    #[test]
    fn quantize_rounds_to_nearest_and_clamps() {
        assert_eq!(quantize(0.0), 0);
        assert_eq!(quantize(1.0), 255);
        assert_eq!(quantize(2.0), 255);
        assert_eq!(quantize(-1.0), 0);
        assert_eq!(quantize(100.4 / 255.0), 100);
        assert_eq!(quantize(100.6 / 255.0), 101);
    }
}
