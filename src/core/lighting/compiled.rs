//! Lighting compiled from state: the terms the state enables and nothing else.
//!
//! [`CompiledLighting::compile`] runs once per lighting-state change (the
//! context caches it until state changes) and classifies every enabled light:
//! directional or positional, spotlight or not, attenuated or not. Per-light
//! constants are computed then: the unit direction of a directional light, its
//! constant half vector under an infinite viewer, its spot factor (constant for a
//! directional light), the eye-space point of a positional one.
//!
//! Evaluation is a block kernel over the batch in structure-of-arrays form:
//! vertices are loaded eight to a block (`lanes::F8`, one AVX2 register), and
//! each light is evaluated over a group of blocks (light-outer, block-inner, so
//! the independent blocks overlap their square-root and division chains). Every
//! lane operation is the scalar IEEE operation, conditionals are lane masks, and
//! `powf` (non-integer exponents) stays a scalar call per lane. The kernel is
//! compiled twice, for the baseline instruction set and with AVX2, and
//! [`Kernel::detect`] picks one at run time.
//!
//! Results are bit-identical to [`super::general`]: every evaluated term uses the
//! same operations in the same order, and every skipped term is one the general
//! path multiplies by exactly 1 or adds as exactly 0, or one `finish` discards
//! (the alpha sums). `compiled_tests.rs` and `tests.rs` check it on randomized
//! states for both kernels.

use super::general::eye_point;
use super::{
    cos_cutoff, normalize_or_zero, spec_power, spot_factor, whole_power_cutoff, LitColor, Vertices,
};
use crate::core::light::{LightingState, Material};
use crate::core::types::{ColorMaterialMode, Face};
use glam::{Vec3, Vec4};

#[derive(Clone, Copy, Debug, PartialEq)]
enum Shape {
    /// Directional light: constant unit `vp`, constant spot factor, and under an
    /// infinite viewer a constant unit half vector.
    Directional {
        vp: Vec3,
        spot: f32,
        half: Option<Vec3>,
    },
    /// Positional light at eye-space point `p`.
    Positional {
        p: Vec3,
        atten: Option<[f32; 3]>,
        spot: Option<Spot>,
    },
}

#[derive(Clone, Copy, Debug, PartialEq)]
struct Spot {
    dir: Vec3,
    cos_cut: f32,
    exponent: f32,
}

#[derive(Clone, Copy, Debug, PartialEq)]
struct CompiledLight {
    shape: Shape,
    ambient: Vec4,
    diffuse: Vec4,
    specular: Vec4,
}

/// Lighting state reduced to what evaluation needs.
#[derive(Clone, Debug)]
pub struct CompiledLighting {
    /// Unique to this compilation (clones share it, being equal): the key of
    /// the per-light terms a [`Scratch`] keeps across batches.
    serial: u64,
    lights: Vec<CompiledLight>,
    model_ambient: Vec4,
    local_viewer: bool,
    separate_specular: bool,
    /// Two-sided lighting: a back colour is computed too.
    pub two_side: bool,
    color_material: Option<(Face, ColorMaterialMode)>,
    needs_eye_point: bool,
}

/// The block kernel's working blocks, reused across batches (allocated once,
/// at the first batch; nothing is allocated per vertex or per batch), and the
/// vertex stage's normal matrix, kept while the modelview matrix stays the same.
#[derive(Default, Debug)]
pub struct Scratch {
    blocks: Vec<Block>,
    /// The per-light terms of the last batch lit for each face (front, back),
    /// with what they were computed from: batches under the same compiled
    /// lighting and the same material (every strip of an object) reuse them.
    terms: [Vec<Terms>; 2],
    terms_of: [Option<TermsKey>; 2],
    pub(crate) normal_matrix: crate::core::transform::NormalMatrixCache,
}

/// What one face's [`Terms`] depend on: the compilation (lights, light model,
/// colour material) and, without colour material, the material's ambient,
/// diffuse and specular colours (bit for bit).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
struct TermsKey {
    serial: u64,
    material: Option<[u32; 12]>,
}

impl TermsKey {
    fn new(serial: u64, constant: Option<&Material>) -> TermsKey {
        TermsKey {
            serial,
            material: constant.map(|m| {
                let mut bits = [0u32; 12];
                for (k, c) in [m.ambient, m.diffuse, m.specular].iter().enumerate() {
                    for (b, x) in bits[4 * k..4 * k + 4].iter_mut().zip(c.to_array()) {
                        *b = x.to_bits();
                    }
                }
                bits
            }),
        }
    }
}

/// The next [`CompiledLighting::serial`].
static SERIAL: std::sync::atomic::AtomicU64 = std::sync::atomic::AtomicU64::new(0);

/// Which build of the block kernel runs (chosen at run time by CPU features).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Kernel {
    /// Baseline instructions (SSE2 on x86-64): four lanes per instruction.
    Portable,
    /// AVX2: eight lanes per instruction.
    Avx2,
}

impl Kernel {
    /// The fastest kernel this CPU runs (`is_x86_feature_detected!` caches its answer).
    pub fn detect() -> Kernel {
        #[cfg(target_arch = "x86_64")]
        if std::arch::is_x86_feature_detected!("avx2") {
            return Kernel::Avx2;
        }
        Kernel::Portable
    }
}

impl CompiledLighting {
    pub fn compile(state: &LightingState) -> Self {
        let model = &state.model;
        let lights: Vec<CompiledLight> = state
            .lights
            .iter()
            .filter(|l| l.enabled)
            .map(|l| {
                let spot_params = (l.spot_cutoff != 180.0).then(|| Spot {
                    dir: normalize_or_zero(l.spot_direction),
                    cos_cut: cos_cutoff(l.spot_cutoff),
                    exponent: l.spot_exponent,
                });
                let shape = if l.position.w != 0.0 {
                    let k = [
                        l.constant_attenuation,
                        l.linear_attenuation,
                        l.quadratic_attenuation,
                    ];
                    Shape::Positional {
                        p: l.position.truncate() / l.position.w,
                        atten: (k != [1.0, 0.0, 0.0]).then_some(k),
                        spot: spot_params,
                    }
                } else {
                    let vp = normalize_or_zero(l.position.truncate());
                    let spot =
                        spot_params.map_or(1.0, |s| spot_factor(vp, s.dir, s.cos_cut, s.exponent));
                    let half = (!model.local_viewer).then(|| normalize_or_zero(vp + Vec3::Z));
                    Shape::Directional { vp, spot, half }
                };
                CompiledLight {
                    shape,
                    ambient: l.ambient,
                    diffuse: l.diffuse,
                    specular: l.specular,
                }
            })
            .collect();
        let needs_eye_point = model.local_viewer
            || lights
                .iter()
                .any(|l| matches!(l.shape, Shape::Positional { .. }));
        CompiledLighting {
            serial: SERIAL.fetch_add(1, std::sync::atomic::Ordering::Relaxed),
            lights,
            model_ambient: model.ambient,
            local_viewer: model.local_viewer,
            separate_specular: model.separate_specular,
            two_side: model.two_side,
            color_material: super::color_material_of(state),
            needs_eye_point,
        }
    }

    /// Whether colour material makes the current colours an input.
    pub fn reads_colors(&self) -> bool {
        self.color_material.is_some()
    }

    /// The colour-material mode that applies to `face`, if any.
    fn tracked(&self, back: bool) -> Option<ColorMaterialMode> {
        super::tracked_mode(self.color_material, back)
    }

    /// Lights `eye.len()` vertices for one face with material `mat` (the back
    /// material and `back = true` negate the normals). `colors` are the per-vertex
    /// current colours, used where colour material tracks them.
    #[allow(clippy::too_many_arguments)]
    pub fn run(
        &self,
        mat: &Material,
        back: bool,
        v: Vertices<'_>,
        scratch: &mut Scratch,
        out: &mut [LitColor],
    ) {
        self.run_with(Kernel::detect(), mat, back, v, scratch, out);
    }

    /// [`Self::run`] with an explicit kernel (tests compare every kernel the CPU has).
    #[allow(clippy::too_many_arguments)]
    pub fn run_with(
        &self,
        kernel: Kernel,
        mat: &Material,
        back: bool,
        v: Vertices<'_>,
        scratch: &mut Scratch,
        out: &mut [LitColor],
    ) {
        let n = v.len().min(out.len());
        let (v, out) = (v.cut(n), &mut out[..n]);
        match kernel {
            #[cfg(target_arch = "x86_64")]
            Kernel::Avx2 if std::arch::is_x86_feature_detected!("avx2") => {
                // SAFETY: the CPU supports AVX2 (checked on this line), the only
                // requirement of a `#[target_feature(enable = "avx2")]` function.
                unsafe { self.run_avx2(mat, back, v, scratch, out) }
            }
            _ => self.run_blocks::<false>(mat, back, v, scratch, out),
        }
    }

    /// The block kernel compiled for AVX2 (everything below is inlined into it).
    #[cfg(target_arch = "x86_64")]
    #[target_feature(enable = "avx2")]
    #[allow(clippy::too_many_arguments)]
    fn run_avx2(
        &self,
        mat: &Material,
        back: bool,
        v: Vertices<'_>,
        scratch: &mut Scratch,
        out: &mut [LitColor],
    ) {
        self.run_blocks::<true>(mat, back, v, scratch, out)
    }

    /// Lights the vertices `LANES` at a time: up to `GROUP` blocks are loaded
    /// into structure-of-arrays form, every light is evaluated over each block
    /// (straight-line loops over the lanes, which the compiler turns into SIMD),
    /// and the blocks are finished and stored. `AVX2`: whether this is the
    /// AVX2 build (set only by [`Self::run_avx2`]), whose whole blocks are
    /// loaded and stored with explicit shuffles.
    #[inline(always)]
    #[allow(clippy::too_many_arguments)]
    fn run_blocks<const AVX2: bool>(
        &self,
        mat: &Material,
        back: bool,
        v: Vertices<'_>,
        scratch: &mut Scratch,
        out: &mut [LitColor],
    ) {
        let eye = v.eye;
        let tracked = self.tracked(back);
        let sign = if back { -1.0 } else { 1.0 };
        // Everything that depends on the light and the material only, once per batch.
        let power = Power::new(mat.shininess);
        let constant = tracked.is_none().then_some(mat);
        let face = back as usize;
        let key = TermsKey::new(self.serial, constant);
        if scratch.terms_of[face] != Some(key) {
            let terms = &mut scratch.terms[face];
            terms.clear();
            terms.extend(
                self.lights
                    .iter()
                    .map(|l| Terms::new(l, constant, self.local_viewer)),
            );
            scratch.terms_of[face] = Some(key);
        }
        let terms = &scratch.terms[face];
        let group_len = LANES * GROUP;
        if scratch.blocks.len() < GROUP {
            scratch.blocks.resize(GROUP, Block::EMPTY);
        }
        let blocks = &mut scratch.blocks[..GROUP];
        let mut start = 0;
        while start < eye.len() {
            let end = (start + group_len).min(eye.len());
            let nb = (end - start).div_ceil(LANES);
            for (k, b) in blocks[..nb].iter_mut().enumerate() {
                let (s, e) = (start + k * LANES, (start + (k + 1) * LANES).min(end));
                b.load::<AVX2>(self, mat, tracked, sign, v.range(s..e));
            }
            // Light-outer, block-inner: the blocks are independent, so the
            // processor overlaps their long square-root and division chains.
            for t in terms {
                t.light_blocks(&mut blocks[..nb], power);
            }
            for (k, b) in blocks[..nb].iter().enumerate() {
                let (s, e) = (start + k * LANES, (start + (k + 1) * LANES).min(end));
                b.store::<AVX2>(self.separate_specular, &mut out[s..e]);
            }
            start = end;
        }
    }
}

/// Blocks lit together (light-outer within the group): 128 vertices, whose
/// working set stays in the first-level cache.
const GROUP: usize = 16;

#[path = "lanes.rs"]
mod lanes;
use lanes::{F8, LANES, M8, V3};

/// The specular exponent, classified once per batch: `spec_power` of every
/// lane as the same squaring steps for a whole exponent, `powf` (scalar, lane
/// by lane) otherwise.
#[derive(Clone, Copy, Debug)]
enum Power {
    /// Exponent 0: `spec_power` gives exactly 1.
    Zero,
    /// A whole exponent `2^tz * (2 * rest + 1)`.
    Whole {
        tz: u32,
        rest: u32,
        /// `whole_power_cutoff` of the exponent.
        cutoff: f32,
    },
    Real(f32),
}

impl Power {
    fn new(shininess: f32) -> Power {
        if shininess == shininess.trunc() && (0.0..=128.0).contains(&shininess) {
            let n = shininess as u32;
            if n == 0 {
                Power::Zero
            } else {
                let tz = n.trailing_zeros();
                Power::Whole {
                    tz,
                    rest: n >> tz >> 1,
                    cutoff: whole_power_cutoff(n),
                }
            }
        } else {
            Power::Real(shininess)
        }
    }

    /// The products of `spec_power` in its order (of the base cut as there),
    /// less its two exact identities: the first product is `1 * x` (x is never
    /// NaN here: it comes from `max(_, 0)`), and the squaring after the last
    /// bit is unused.
    #[inline(always)]
    fn eval(self, x: F8) -> F8 {
        match self {
            Power::Zero => F8::ONE,
            Power::Whole { tz, rest, cutoff } => {
                let mut x = x.cut(cutoff);
                for _ in 0..tz {
                    x = x * x;
                }
                let (mut r, mut n) = (x, rest);
                while n != 0 {
                    x = x * x;
                    if n & 1 != 0 {
                        r = r * x;
                    }
                    n >>= 1;
                }
                r
            }
            Power::Real(s) => x.map(|v| spec_power(v, s)),
        }
    }
}

/// One light's constants for a batch, splatted across the lanes, and which
/// of the block kernel's specializations evaluates it.
#[derive(Clone, Copy, Debug)]
struct Terms {
    positional: bool,
    attenuated: bool,
    spotlight: bool,
    local_viewer: bool,
    /// The material is the same for every vertex (no colour material): `colors`
    /// are its products with the light's colours, else the light's colours.
    constant: bool,
    /// Ambient, diffuse and specular, red to blue.
    colors: [[F8; 3]; 3],
    /// Directional: unit `vp`, spot factor, half vector (infinite viewer).
    vp: V3,
    spot: F8,
    half: V3,
    /// Positional: the light's eye-space point, attenuation, spot cone.
    p: V3,
    k: [F8; 3],
    k1: bool,
    k2: bool,
    spot_dir: V3,
    cos_cut: F8,
    exponent: f32,
}

impl Terms {
    const NONE: Terms = Terms {
        positional: false,
        attenuated: false,
        spotlight: false,
        local_viewer: false,
        constant: false,
        colors: [[F8::ZERO; 3]; 3],
        vp: V3::ZERO,
        spot: F8::ZERO,
        half: V3::ZERO,
        p: V3::ZERO,
        k: [F8::ZERO; 3],
        k1: false,
        k2: false,
        spot_dir: V3::ZERO,
        cos_cut: F8::ZERO,
        exponent: 0.0,
    };

    fn new(light: &CompiledLight, constant: Option<&Material>, local_viewer: bool) -> Terms {
        // Without colour material the material is the same for every vertex:
        // its products with the light's colours are computed once.
        let colors = match constant {
            Some(mat) => [
                mat.ambient * light.ambient,
                mat.diffuse * light.diffuse,
                mat.specular * light.specular,
            ],
            None => [light.ambient, light.diffuse, light.specular],
        }
        .map(|c| [F8::splat(c.x), F8::splat(c.y), F8::splat(c.z)]);
        let mut t = Terms {
            local_viewer,
            constant: constant.is_some(),
            colors,
            ..Terms::NONE
        };
        match light.shape {
            Shape::Directional { vp, spot, half } => {
                t.vp = V3::splat(vp);
                t.spot = F8::splat(spot);
                t.half = V3::splat(half.unwrap_or(Vec3::ZERO));
                // `half` is None exactly under a local viewer.
                t.local_viewer = half.is_none();
            }
            Shape::Positional { p, atten, spot } => {
                t.positional = true;
                t.p = V3::splat(p);
                if let Some(k) = atten {
                    t.attenuated = true;
                    t.k = k.map(F8::splat);
                    t.k1 = k[1] != 0.0;
                    t.k2 = k[2] != 0.0;
                }
                if let Some(s) = spot {
                    t.spotlight = true;
                    t.spot_dir = V3::splat(s.dir);
                    t.cos_cut = F8::splat(s.cos_cut);
                    t.exponent = s.exponent;
                }
            }
        }
        t
    }

    /// Adds this light's terms to every block, through the specialization
    /// for its kind (the tests on the kind run once per light, not per block).
    #[inline(always)]
    fn light_blocks(&self, blocks: &mut [Block], power: Power) {
        if self.positional {
            match (self.attenuated, self.spotlight) {
                (false, false) => self.by_viewer::<true, false, false>(blocks, power),
                (true, false) => self.by_viewer::<true, true, false>(blocks, power),
                (false, true) => self.by_viewer::<true, false, true>(blocks, power),
                (true, true) => self.by_viewer::<true, true, true>(blocks, power),
            }
        } else {
            self.by_viewer::<false, false, false>(blocks, power)
        }
    }

    #[inline(always)]
    fn by_viewer<const POS: bool, const ATT: bool, const SPOT: bool>(
        &self,
        blocks: &mut [Block],
        power: Power,
    ) {
        match (self.local_viewer, self.constant) {
            (false, false) => self.each::<POS, ATT, SPOT, false, false>(blocks, power),
            (false, true) => self.each::<POS, ATT, SPOT, false, true>(blocks, power),
            (true, false) => self.each::<POS, ATT, SPOT, true, false>(blocks, power),
            (true, true) => self.each::<POS, ATT, SPOT, true, true>(blocks, power),
        }
    }

    #[inline(always)]
    fn each<
        const POS: bool,
        const ATT: bool,
        const SPOT: bool,
        const LOCAL: bool,
        const CONST: bool,
    >(
        &self,
        blocks: &mut [Block],
        power: Power,
    ) {
        // A positional light's terms are long (square roots and divisions):
        // their blocks' specular powers run after all of them, where the
        // chains overlap. A directional light's are short: block by block.
        for b in blocks.iter_mut() {
            b.light::<POS, ATT, SPOT, LOCAL, CONST>(self);
            if !POS {
                b.specular::<CONST>(self, power);
            }
        }
        if POS {
            for b in blocks.iter_mut() {
                b.specular::<CONST>(self, power);
            }
        }
    }
}

/// The `x`, `y`, `z` lanes of a whole block of normals (the AVX2 build: `AVX2`).
#[inline(always)]
fn full_normals<const AVX2: bool>(normals: &[Vec3; LANES]) -> [F8; 3] {
    #[cfg(target_arch = "x86_64")]
    if AVX2 {
        // SAFETY: `AVX2` is set only by `run_avx2`, which runs after the CPU's
        // AVX2 support is checked.
        return unsafe { lanes::avx2::from_vec3s(normals) };
    }
    let [x, y, z, _] = lanes::from_vec4s(&normals.map(|n| n.extend(0.0)));
    [x, y, z]
}

/// The four lanes of a whole block of 4-vectors (the AVX2 build: `AVX2`).
#[inline(always)]
fn full_vec4s<const AVX2: bool>(v: &[Vec4; LANES]) -> [F8; 4] {
    #[cfg(target_arch = "x86_64")]
    if AVX2 {
        // SAFETY: `AVX2` is set only by `run_avx2`, which runs after the CPU's
        // AVX2 support is checked.
        return unsafe { lanes::avx2::from_vec4s(v) };
    }
    lanes::from_vec4s(v)
}

/// Up to `LANES` vertices in structure-of-arrays form with their running sums.
/// Lanes past the batch's end hold zeros and are never stored.
#[derive(Clone, Copy, Debug)]
struct Block {
    /// Normals, already negated for a back face.
    n: V3,
    /// Eye-space points (when a light or the viewer needs them).
    p: V3,
    /// Unit vectors to the eye (local viewer only).
    v: V3,
    /// Material ambient, diffuse and specular colours (per lane under colour material).
    ma: [F8; 4],
    md: [F8; 4],
    ms: [F8; 4],
    primary: [F8; 4],
    secondary: [F8; 4],
    alpha: F8,
    /// The light being added: `n . h` (clamped at 0), the attenuation and spot
    /// factor, and where `n . VP > 0` ([`Block::light`] to [`Block::specular`]).
    ndoth: F8,
    factor: F8,
    lit: M8,
}

impl Block {
    const EMPTY: Block = Block {
        n: V3::ZERO,
        p: V3::ZERO,
        v: V3::ZERO,
        ma: [F8::ZERO; 4],
        md: [F8::ZERO; 4],
        ms: [F8::ZERO; 4],
        primary: [F8::ZERO; 4],
        secondary: [F8::ZERO; 4],
        alpha: F8::ZERO,
        ndoth: F8::ZERO,
        factor: F8::ZERO,
        lit: M8([0; LANES]),
    };

    /// The normals and eye points of a block of fewer than `LANES` vertices
    /// (the rest of the lanes zero).
    #[inline(always)]
    fn load_partial(&mut self, cl: &CompiledLighting, sign: f32, eye: &[Vec4], normals: &[Vec3]) {
        let b = self;
        for i in 0..LANES {
            let nn = normals.get(i).map_or(Vec3::ZERO, |n| *n * sign);
            b.n.x.0[i] = nn.x;
            b.n.y.0[i] = nn.y;
            b.n.z.0[i] = nn.z;
        }
        if cl.needs_eye_point {
            for i in 0..LANES {
                let p = eye.get(i).map_or(Vec3::ZERO, |e| eye_point(*e));
                b.p.x.0[i] = p.x;
                b.p.y.0[i] = p.y;
                b.p.z.0[i] = p.z;
            }
        }
    }

    /// Fills the block from up to `LANES` vertices (the rest of the lanes zero).
    #[inline(always)]
    #[allow(clippy::too_many_arguments)]
    fn load<const AVX2: bool>(
        &mut self,
        cl: &CompiledLighting,
        mat: &Material,
        tracked: Option<ColorMaterialMode>,
        sign: f32,
        v: Vertices<'_>,
    ) {
        let Vertices {
            eye,
            normals,
            colors,
        } = v;
        // Every lane that is read is written (zeros past the batch's end), so
        // a reused block needs no clearing first.
        let b = self;
        let len = eye.len();
        if let (Ok(eye), Ok(normals)) = (
            <&[Vec4; LANES]>::try_from(eye),
            <&[Vec3; LANES]>::try_from(normals),
        ) {
            // A full block (all but the last of a batch): straight-line lane loops.
            let n = full_normals::<AVX2>(normals);
            let s = F8::splat(sign);
            b.n = V3 {
                x: n[0] * s,
                y: n[1] * s,
                z: n[2] * s,
            };
            if cl.needs_eye_point {
                // eye_point lane by lane: the division where w is neither 0 nor 1.
                let e = full_vec4s::<AVX2>(eye);
                let divide = e[3].ne(F8::ZERO) & e[3].ne(F8::ONE);
                b.p.x = F8::select(divide, e[0] / e[3], e[0]);
                b.p.y = F8::select(divide, e[1] / e[3], e[1]);
                b.p.z = F8::select(divide, e[2] / e[3], e[2]);
            }
        } else {
            b.load_partial(cl, sign, eye, normals);
        }
        if cl.local_viewer {
            // The same for every light: computed once per vertex.
            b.v = (-b.p).normalize_or_zero();
        }
        b.secondary = [F8::ZERO; 4];
        b.primary = [F8::ZERO; 4];
        b.alpha = F8::ZERO;
        match tracked {
            None if len == LANES => {
                let base = mat.emission + mat.ambient * cl.model_ambient;
                for c in 0..4 {
                    b.primary[c] = F8::splat(base[c]);
                }
                b.alpha = F8::splat(mat.diffuse.w);
            }
            None => {
                // The per-lane material is not read: `light` gets constant products.
                let base = mat.emission + mat.ambient * cl.model_ambient;
                for i in 0..len {
                    for c in 0..4 {
                        b.primary[c].0[i] = base[c];
                    }
                    b.alpha.0[i] = mat.diffuse.w;
                }
            }
            Some(mode) => {
                for i in 0..LANES {
                    let m = match colors.get(i) {
                        Some(col) => {
                            let mut m = *mat;
                            m.apply_color(mode, *col);
                            b.alpha.0[i] = match mode {
                                ColorMaterialMode::Diffuse
                                | ColorMaterialMode::AmbientAndDiffuse => col.w,
                                _ => mat.diffuse.w,
                            };
                            let base = m.emission + m.ambient * cl.model_ambient;
                            for c in 0..4 {
                                b.primary[c].0[i] = base[c];
                            }
                            m
                        }
                        None => Material {
                            ambient: Vec4::ZERO,
                            diffuse: Vec4::ZERO,
                            specular: Vec4::ZERO,
                            emission: Vec4::ZERO,
                            shininess: 0.0,
                        },
                    };
                    for c in 0..4 {
                        b.ma[c].0[i] = m.ambient[c];
                        b.md[c].0[i] = m.diffuse[c];
                        b.ms[c].0[i] = m.specular[c];
                    }
                }
            }
        }
    }

    /// Adds one light's terms to every lane: the operations of
    /// `general::light_vertex` for that light, minus those the state makes exact
    /// identities. The constants say which kind of light `t` is (positional,
    /// attenuated, spotlight), whether the viewer is local, and whether
    /// `t.colors` are the constant material products (no colour material).
    #[inline(always)]
    fn light<
        const POS: bool,
        const ATT: bool,
        const SPOT: bool,
        const LOCAL: bool,
        const CONST: bool,
    >(
        &mut self,
        t: &Terms,
    ) {
        let (vp, factor, half) = if !POS {
            let half = if LOCAL {
                (t.vp + self.v).normalize_or_zero()
            } else {
                t.half
            };
            (t.vp, t.spot, half)
        } else {
            // to_light: unit vector and distance to the light.
            let d = t.p - self.p;
            let len2 = d.dot(d);
            let dist = len2.sqrt();
            let ok = len2.positive_finite();
            let vp = d.scale(F8::ONE / dist).masked(ok);
            let mut factor = F8::ONE;
            if ATT {
                // attenuation(k, dist), its coefficient tests hoisted.
                let mut denom = t.k[0];
                if t.k1 {
                    denom += t.k[1] * dist;
                }
                if t.k2 {
                    denom += t.k[2] * (dist * dist);
                }
                let a = F8::ONE / denom;
                factor = F8::select(a.is_nan(), F8::ZERO, a.min(F8::splat(f32::MAX)));
            }
            if SPOT {
                // spot_factor: zero outside (and on) the cone.
                let c = (-vp).dot(t.spot_dir);
                let inside = c.gt(t.cos_cut);
                let e = t.exponent;
                let sf = F8::select(inside, c.map(|c| c.powf(e)), F8::ZERO);
                factor = factor * sf;
            }
            let h = if LOCAL {
                vp + self.v
            } else {
                // vp + (0, 0, 1), literally (x + 0 turns -0 into +0).
                vp + V3::splat(Vec3::Z)
            };
            (vp, factor, h.normalize_or_zero())
        };
        let ndotl = self.n.dot(vp).max(F8::ZERO);
        // Red, green and blue only: `finish` replaces both alphas (with the
        // diffuse alpha and with 0), so the alpha sums are never used.
        for c in 0..3 {
            let (ambient, diffuse) = if CONST {
                (t.colors[0][c], t.colors[1][c])
            } else {
                (self.ma[c] * t.colors[0][c], self.md[c] * t.colors[1][c])
            };
            self.primary[c] += (ambient + diffuse * ndotl) * factor;
        }
        self.ndoth = self.n.dot(half).max(F8::ZERO);
        self.factor = factor;
        // Only where n . VP > 0 (the f_i of equation 2.5).
        self.lit = ndotl.gt(F8::ZERO);
    }

    /// The specular term of the light [`Block::light`] took in, added where
    /// it lit the lane. Kept apart so that a group's blocks can run their
    /// exponentiations one after another, independent chains of multiplies
    /// the processor overlaps (within one block the chain waits on each
    /// product); the operations, and so the bits, are the same.
    #[inline(always)]
    fn specular<const CONST: bool>(&mut self, t: &Terms, power: Power) {
        let power = power.eval(self.ndoth) * self.factor;
        let lit = self.lit;
        for c in 0..3 {
            let specular = if CONST {
                t.colors[2][c]
            } else {
                self.ms[c] * t.colors[2][c]
            };
            let sum = self.secondary[c] + specular * power;
            self.secondary[c] = F8::select(lit, sum, self.secondary[c]);
        }
    }

    /// `general::finish` lane by lane, then stored to `out` (its length at most `LANES`).
    #[inline(always)]
    fn store<const AVX2: bool>(&self, separate: bool, out: &mut [LitColor]) {
        let (mut p, mut s) = (self.primary, self.secondary);
        if !separate {
            for c in 0..3 {
                p[c] += s[c];
                s[c] = F8::ZERO;
            }
        }
        p[3] = self.alpha;
        s[3] = F8::ZERO;
        for c in 0..4 {
            p[c] = p[c].max(F8::ZERO).min(F8::ONE);
            s[c] = s[c].max(F8::ZERO).min(F8::ONE);
        }
        #[cfg(target_arch = "x86_64")]
        if AVX2 {
            if let Ok(out) = <&mut [LitColor; LANES]>::try_from(&mut *out) {
                // SAFETY: `AVX2` is set only by `run_avx2`, which runs after
                // the CPU's AVX2 support is checked.
                let pairs = unsafe { lanes::avx2::to_vec4_pairs(&p, &s) };
                for (o, (primary, secondary)) in out.iter_mut().zip(pairs) {
                    *o = LitColor { primary, secondary };
                }
                return;
            }
        }
        let (mut po, mut so) = ([Vec4::ZERO; LANES], [Vec4::ZERO; LANES]);
        lanes::to_vec4s(&p, &mut po);
        lanes::to_vec4s(&s, &mut so);
        if let Ok(out) = <&mut [LitColor; LANES]>::try_from(&mut *out) {
            // A full block: fixed-length stores.
            for i in 0..LANES {
                out[i] = LitColor {
                    primary: po[i],
                    secondary: so[i],
                };
            }
        } else {
            for (i, o) in out.iter_mut().enumerate() {
                o.primary = po[i];
                o.secondary = so[i];
            }
        }
    }
}

#[cfg(test)]
#[path = "compiled_tests.rs"]
mod tests;

#[cfg(test)]
#[path = "terms_cache_tests.rs"]
mod terms_cache_tests;
