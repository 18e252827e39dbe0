//! Approximate per-vertex lighting (opt-in, `GL_LITE_LIGHTING=approx`): the
//! equation of OpenGL 1.5, section 2.14.1, with the powers approximated where the
//! exact path pays for `powf`, and nothing else changed (same terms, same clamps,
//! same colour sum as [`super::general`]):
//!
//! - **Powers.** The specular power `(n.h)^s` and the spot power `(-VP.s)^e` use a
//!   [`PowTable`] built once per distinct exponent (spot exponents when the light
//!   state changes, shininess values on first use, both cached). A whole exponent
//!   in [1, 128] is exponentiation by squaring, the steps of the exact path's
//!   `spec_power` (exact, and cheaper than any table). A non-integer exponent in
//!   (1, 128), where the exact path calls `powf` lane by lane, is a lookup table
//!   with interpolation: it holds `u^m` at [`TABLE_INTERVALS`]` + 1` points of
//!   `[0, 1]`, linearly interpolated, where `u = x^(2^k)` is `x` squared `k` times
//!   and `m = n / 2^k <= 8`. Sampling in `u` rather than `x` puts the samples where
//!   `x^n` is steep (`x` near 1 for a large `n`): the interpolation error is at most
//!   `h^2/8 * max|f''| = m(m-1) / (8 * 256^2) <= 1.1e-4` for every exponent, about
//!   0.03 of an 8-bit level. `0^0` is 1 and `x <= 0` gives 0 for `n > 0`, as the
//!   exact path; exponents below 1 (steep at 0) and `x >= 1` (unnormalized normals)
//!   use the exact power. (The exact path takes `powf` for every spot exponent, so
//!   whole spot exponents differ from it by the ulp or two between squaring and
//!   `powf`.)
//! - **Small highlights left out**: the specular term of a block of eight vertices
//!   where each power is below [`NEGLIGIBLE`] (`2^-20`, with a factor of at most 1).
//! - **Normalization** of `VP`, the half vector and the direction to the eye, by
//!   one of two methods ([`Normalize`]): the hardware square root and division, or
//!   the **fast reciprocal square root** [`rsqrt_fast`] (the bit-trick initial guess
//!   with Moroz et al.'s tuned constants, then one Newton-Raphson step, relative
//!   error below 1e-6), which leaves the divider free. Zero and non-finite vectors
//!   stay zero, as in the exact path (and subnormal lengths, below 1e-19, under the
//!   fast method). The half vector's length divides `n.h` instead of `h`. Normals
//!   are normalized before lighting, by the transform stage, exactly.
//!
//! The evaluation runs on blocks of eight vertices in structure-of-arrays form
//! (fixed-length loops over `[f32; 8]` that the compiler turns into SIMD; the
//! kernel is compiled for the baseline and for AVX2 and chosen at run time, as
//! [`super::compiled`] does, each in a build for colour material and one without),
//! groups of 16 blocks light-outer, loaded from and stored to the batch directly.
//! It skips the specular term of a block where no vertex faces the light (as the
//! exact path skips it per vertex).
//!
//! **Speed** (callgrind, `GL_LITE_THREADS=1`, first frame of the bench scenes,
//! lighting = the approximate or compiled `run` inclusive): scene a (8 positional
//! lights, local viewer, separate specular, shininess 40) 95.4M lighting
//! instructions against the exact path's 113.2M (0.84x; whole frame 647M against
//! 663M); f_one_light 24.8M against 28.7M (0.87x; frame 565M against 569M); scene a
//! with shininess 40.5, where the exact path calls `powf`, 98.0M against 256.1M
//! (0.38x; frame 650M against 806M). The lighting state is rebuilt only when the
//! context's lighting generation changes ([`ApproxCache::prepare_at`]), one
//! comparison per batch otherwise. The fast reciprocal square root does not pay on
//! the machine measured (an Intel Xeon, 8 lights, best of 30 rounds of a 3,185
//! vertex batch): 20-24 ns per vertex with AVX2 square roots against 26-31 with
//! the fast method, 32-37 against 40-46 for the baseline build. So
//! [`Normalize::preferred`] picks the hardware square root for both builds; the
//! fast method stays selectable through [`ApproxCache::run_with`] and tested (it
//! may win where division is slow).
//!
//! **Stated error** (checked by `tests::approx_path::approx_error_is_within_the_stated_bound`
//! on 1000 random lighting states of up to eight lights, 32 vertices each, both
//! faces, spotlights with exponents up to 128, shininess 0-128, colour material,
//! two-sided and local viewer, half the normals unnormalized, and by
//! `approx_error_bound_holds_in_highlights_and_spot_cones` on 600 states with every
//! vertex in a highlight or a spotlight cone, each for both builds and both
//! normalizations): against the exact path, per colour channel in 8-bit levels
//! (`colour * 255`, before rounding),
//! - the maximum absolute difference is below [`MAX_ERROR_LEVELS`] (0.06; measured
//!   0.020 on random states, 0.048 in highlights),
//! - the mean below [`MEAN_ERROR_LEVELS`] (1e-4; measured 1.8e-5) on random states
//!   and below [`MEAN_HIGHLIGHT_ERROR_LEVELS`] (0.003; measured 0.0012) in highlights,
//! - so after rounding to 8 bits a channel differs by at most one level, and rarely
//!   (30 of 1,792,000 channels on random states, 2,118 of 1,612,800 in highlights).
//!
//! The exception is a vertex within about 1e-6 of the edge of a spotlight's cone,
//! where the rounding of either path may put it on the other side (the cone edge is
//! a discontinuity of the equation itself).

use super::general::eye_point;
use super::{cos_cutoff, normalize_or_zero, spec_power, spot_factor, LitColor, Vertices};
use crate::core::light::{LightingState, Material, MAX_LIGHTS};
use crate::core::types::{ColorMaterialMode, Face};
use glam::{Vec3, Vec4};

/// Intervals of every power table (entries: one more).
pub const TABLE_INTERVALS: usize = 256;

/// 1.5 * 2^23: adding it to a float in (-2^22, 2^22) rounds it to an integer.
const MAGIC: f32 = 12_582_912.0;

/// Largest exponent a table samples directly; larger ones square `x` first.
const MAX_TABLE_EXPONENT: f64 = 8.0;

/// Stated bound on the largest difference from the exact path, in 8-bit levels.
pub const MAX_ERROR_LEVELS: f32 = 0.06;

/// Stated bound on the mean difference from the exact path over random lighting
/// states, in 8-bit levels (most channels: no difference).
pub const MEAN_ERROR_LEVELS: f32 = 1e-4;

/// Stated bound on the mean difference in highlights and spotlight cones (every
/// vertex where a power is steep), in 8-bit levels.
pub const MEAN_HIGHLIGHT_ERROR_LEVELS: f32 = 0.003;

/// How many shininess tables stay cached (a scene alternating a few materials
/// builds each once).
const SHININESS_CACHE: usize = 8;

/// `1/sqrt(x)` for a positive normal `x`: the bit-trick initial guess and first
/// step with the constants of Moroz, Walczyk, Hrynchyshyn, Holimath and Chorniy,
/// "Fast calculation of inverse square root with the use of magic constant" (2018)
/// (relative error 6.5e-4), then one Newton-Raphson step (error ~ 1.5 e^2, below 1e-6).
/// The products are ordered `(x * y) * y` so that no intermediate is subnormal.
#[inline(always)]
pub fn rsqrt_fast(x: f32) -> f32 {
    let y = f32::from_bits(0x5F1F_FFF9_u32.wrapping_sub(x.to_bits() >> 1));
    let y = 0.703_952_25 * y * (2.389_244_6 - (x * y) * y);
    y * (1.5 - 0.5 * ((x * y) * y))
}

/// `1/|v|` from `|v|^2`, or 0 where the exact path leaves the vector zero (zero,
/// non-finite) or where the fast method does not apply (subnormal lengths, below
/// 1e-19: treated as zero too). Branch-free.
#[inline(always)]
fn inv_len(len2: f32) -> f32 {
    let ok = (f32::MIN_POSITIVE..=f32::MAX).contains(&len2);
    let r = rsqrt_fast(len2.max(f32::MIN_POSITIVE));
    f32::from_bits(r.to_bits() & (ok as u32).wrapping_neg())
}

/// `v` normalized with [`rsqrt_fast`]; zero (and non-finite) vectors stay zero.
#[inline]
pub fn normalize_fast(v: Vec3) -> Vec3 {
    scaled_or_zero(v.x, v.y, v.z, inv_len(v.dot(v))).into()
}

/// `(x, y, z) * r`, or zero where `r` is 0 (which [`inv_len`] gives for vectors the
/// exact path leaves zero: an infinite component times 0 would be NaN).
#[inline(always)]
fn scaled_or_zero(x: f32, y: f32, z: f32, r: f32) -> (f32, f32, f32) {
    if r > 0.0 {
        (x * r, y * r, z * r)
    } else {
        (0.0, 0.0, 0.0)
    }
}

#[derive(Clone, Debug, PartialEq)]
enum PowKind {
    /// Exponent 0: 1 everywhere, `0^0` included.
    One,
    /// A whole exponent in [1, 128]: exponentiation by squaring, the steps of the
    /// exact path's `spec_power` (exact and cheaper than any table).
    Whole(u32),
    /// Exponents in (0, 1), where `x^n` is too steep at 0 to interpolate: exact.
    Exact,
    /// `x` squared `squarings` times, then `values` interpolated.
    Table {
        squarings: u32,
        values: Box<[f32; TABLE_INTERVALS + 1]>,
    },
}

/// `x^n` on `[0, 1]` by table lookup with linear interpolation (see the module doc).
#[derive(Clone, Debug, PartialEq)]
pub struct PowTable {
    exponent: f32,
    kind: PowKind,
    /// Below this `x`, `x^n < 2^-20` ([`NEGLIGIBLE`]); 0 (never) for `n < 1`.
    negligible_below: f32,
}

/// A power small enough to leave out: `2^-20`, 2.4e-4 of an 8-bit level (with a
/// factor of at most 1, which is when it is left out).
pub const NEGLIGIBLE: f32 = 1.0 / (1u32 << 20) as f32;

impl PowTable {
    /// Builds the table for exponent `n` (in [0, 128], as `glMaterial` and
    /// `glLight` validate; anything else falls back to the exact power).
    pub fn new(n: f32) -> Self {
        let kind = if n == 0.0 {
            PowKind::One
        } else if n == n.trunc() && (1.0..=128.0).contains(&n) {
            PowKind::Whole(n as u32)
        } else if !(1.0..=128.0).contains(&n) {
            PowKind::Exact
        } else {
            let (mut m, mut squarings) = (n as f64, 0);
            while m > MAX_TABLE_EXPONENT {
                m *= 0.5;
                squarings += 1;
            }
            let values = Box::new(std::array::from_fn(|i| {
                (i as f64 / TABLE_INTERVALS as f64).powf(m) as f32
            }));
            PowKind::Table { squarings, values }
        };
        let negligible_below = if n >= 1.0 {
            (NEGLIGIBLE as f64).powf(1.0 / n as f64) as f32
        } else {
            0.0
        };
        PowTable {
            exponent: n,
            kind,
            negligible_below,
        }
    }

    pub fn exponent(&self) -> f32 {
        self.exponent
    }

    /// Whether the power is interpolated (not exact): a non-integer exponent in (1, 128).
    pub fn is_table(&self) -> bool {
        matches!(self.kind, PowKind::Table { .. })
    }

    /// Below this `x` the power is below [`NEGLIGIBLE`] (0 for `n < 1`: never).
    pub fn negligible_below(&self) -> f32 {
        self.negligible_below
    }

    /// `x^n` for `x >= 0` (what lighting passes: clamped dot products); 0 for
    /// `x <= 0` or NaN when `n > 0`.
    #[inline(always)]
    pub fn eval(&self, x: f32) -> f32 {
        match &self.kind {
            PowKind::One => 1.0,
            _ if !(x > 0.0) => 0.0,
            PowKind::Whole(_) | PowKind::Exact => spec_power(x, self.exponent),
            PowKind::Table { squarings, values } => {
                if x >= 1.0 {
                    return spec_power(x, self.exponent);
                }
                let mut u = x;
                for _ in 0..*squarings {
                    u *= u;
                }
                let f = u * TABLE_INTERVALS as f32;
                let i = (f as usize).min(TABLE_INTERVALS - 1);
                let t = f - i as f32;
                let (a, b) = (values[i], values[i + 1]);
                a + t * (b - a)
            }
        }
    }
}

#[derive(Clone, Debug, PartialEq)]
struct Spot {
    dir: Vec3,
    cos_cut: f32,
    power: PowTable,
}

#[derive(Clone, Debug, PartialEq)]
enum Shape {
    /// Constant unit `vp` and spot factor; a constant unit half vector under an
    /// infinite viewer.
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

#[derive(Clone, Debug, PartialEq)]
struct ApproxLight {
    shape: Shape,
    ambient: Vec4,
    diffuse: Vec4,
    specular: Vec4,
}

impl ApproxLight {
    fn spot(&self) -> Option<&Spot> {
        match &self.shape {
            Shape::Positional { spot, .. } => spot.as_ref(),
            Shape::Directional { .. } => None,
        }
    }
}

/// Working blocks reused across batches: one group, allocated at the first batch
/// (nothing is allocated per batch or per vertex).
#[derive(Default, Debug)]
pub struct Scratch {
    blocks: Vec<Block>,
}

/// How the kernel turns `|v|^2` into `1/|v|` when it normalizes a vector.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Normalize {
    /// Hardware square root and division (`vsqrtps` + `vdivps` under AVX2).
    SqrtDiv,
    /// [`rsqrt_fast`]: the bit trick and one Newton-Raphson step, no divider.
    FastRsqrt,
}

impl Normalize {
    /// The faster method for `kernel` where it was measured (module doc,
    /// "Speed"): the hardware square root and division, for both builds. The fast
    /// reciprocal square root stays selectable ([`ApproxCache::run_with`]) and
    /// tested, for processors whose divider is slower.
    pub fn preferred(kernel: Kernel) -> Normalize {
        match kernel {
            Kernel::Avx2 | Kernel::Portable => Normalize::SqrtDiv,
        }
    }
}

/// Which build of the block kernel runs, with its normalization.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Kernel {
    /// Baseline instructions (SSE2 on x86-64): four lanes per instruction.
    Portable,
    /// AVX2: eight lanes per instruction (falls back to `Portable` without it).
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

/// Lighting state reduced for the approximate evaluation, with its spot tables.
#[derive(Clone, Debug, PartialEq)]
pub struct ApproxLighting {
    lights: Vec<ApproxLight>,
    model_ambient: Vec4,
    local_viewer: bool,
    separate_specular: bool,
    color_material: Option<(Face, ColorMaterialMode)>,
    needs_points: bool,
}

impl ApproxLighting {
    /// Classifies the enabled lights as `compiled` does; `old` lends the spot
    /// tables it already built.
    pub fn build(state: &LightingState, old: Option<&ApproxLighting>) -> Self {
        let model = &state.model;
        let reuse = |e: f32| {
            old.into_iter()
                .flat_map(|o| o.lights.iter())
                .find_map(|l| match &l.shape {
                    Shape::Positional { spot: Some(s), .. }
                        if s.power.exponent.to_bits() == e.to_bits() =>
                    {
                        Some(s.power.clone())
                    }
                    _ => None,
                })
                .unwrap_or_else(|| PowTable::new(e))
        };
        let lights: Vec<ApproxLight> = state
            .lights
            .iter()
            .filter(|l| l.enabled)
            .map(|l| {
                let spot_on = l.spot_cutoff != 180.0;
                let dir = normalize_or_zero(l.spot_direction);
                let cos_cut = cos_cutoff(l.spot_cutoff);
                let shape = if l.position.w != 0.0 {
                    let k = [
                        l.constant_attenuation,
                        l.linear_attenuation,
                        l.quadratic_attenuation,
                    ];
                    Shape::Positional {
                        p: l.position.truncate() / l.position.w,
                        atten: (k != [1.0, 0.0, 0.0]).then_some(k),
                        spot: spot_on.then(|| Spot {
                            dir,
                            cos_cut,
                            power: reuse(l.spot_exponent),
                        }),
                    }
                } else {
                    // Constant per light: computed exactly, once.
                    let vp = normalize_or_zero(l.position.truncate());
                    let spot = if spot_on {
                        spot_factor(vp, dir, cos_cut, l.spot_exponent)
                    } else {
                        1.0
                    };
                    let half = (!model.local_viewer).then(|| normalize_or_zero(vp + Vec3::Z));
                    Shape::Directional { vp, spot, half }
                };
                ApproxLight {
                    shape,
                    ambient: l.ambient,
                    diffuse: l.diffuse,
                    specular: l.specular,
                }
            })
            .collect();
        let needs_points = model.local_viewer
            || lights
                .iter()
                .any(|l| matches!(l.shape, Shape::Positional { .. }));
        ApproxLighting {
            lights,
            model_ambient: model.ambient,
            local_viewer: model.local_viewer,
            separate_specular: model.separate_specular,
            color_material: super::color_material_of(state),
            needs_points,
        }
    }

    /// The colour-material mode that applies to the front or back face, if any.
    fn tracked(&self, back: bool) -> Option<ColorMaterialMode> {
        super::tracked_mode(self.color_material, back)
    }

    /// Lights `eye.len()` vertices for one face with material `mat` and its
    /// shininess table `shininess` (`back` negates the normals). `colors` are
    /// the current colours, used where colour material tracks them.
    #[allow(clippy::too_many_arguments)]
    pub fn run(
        &self,
        mat: &Material,
        shininess: &PowTable,
        back: bool,
        v: Vertices<'_>,
        scratch: &mut Scratch,
        out: &mut [LitColor],
    ) {
        let kernel = Kernel::detect();
        self.run_with(
            kernel,
            Normalize::preferred(kernel),
            mat,
            shininess,
            back,
            v,
            scratch,
            out,
        );
    }

    /// [`Self::run`] with an explicit kernel and normalization (tests and
    /// measurements compare them).
    #[allow(clippy::too_many_arguments)]
    pub fn run_with(
        &self,
        kernel: Kernel,
        norm: Normalize,
        mat: &Material,
        shininess: &PowTable,
        back: bool,
        v: Vertices<'_>,
        scratch: &mut Scratch,
        out: &mut [LitColor],
    ) {
        let n = v.len().min(out.len());
        let (v, out) = (v.cut(n), &mut out[..n]);
        let tracked = self.tracked(back);
        let terms: [Option<Terms>; MAX_LIGHTS] =
            std::array::from_fn(|i| self.lights.get(i).map(|l| Terms::new(l, mat, tracked)));
        if scratch.blocks.len() < GROUP {
            scratch.blocks.resize(GROUP, Block::default());
        }
        let batch = Batch {
            mat,
            tracked,
            sign: if back { -1.0 } else { 1.0 },
            eye: v.eye,
            normals: v.normals,
            colors: v.colors,
        };
        let blocks = &mut scratch.blocks[..GROUP];
        match (kernel, norm) {
            #[cfg(target_arch = "x86_64")]
            (Kernel::Avx2, Normalize::SqrtDiv) if std::arch::is_x86_feature_detected!("avx2") => {
                // SAFETY: the CPU supports AVX2 (checked on this line; the answer is
                // cached), the only requirement of a `#[target_feature(enable = "avx2")]` fn.
                unsafe { self.run_avx2::<false>(&batch, &terms, shininess, blocks, out) }
            }
            #[cfg(target_arch = "x86_64")]
            (Kernel::Avx2, Normalize::FastRsqrt) if std::arch::is_x86_feature_detected!("avx2") => {
                // SAFETY: as above, AVX2 checked on this line.
                unsafe { self.run_avx2::<true>(&batch, &terms, shininess, blocks, out) }
            }
            (_, Normalize::SqrtDiv) => {
                self.run_portable::<false>(&batch, &terms, shininess, blocks, out)
            }
            (_, Normalize::FastRsqrt) => {
                self.run_portable::<true>(&batch, &terms, shininess, blocks, out)
            }
        }
    }

    /// [`Self::run_blocks`] compiled for AVX2 (everything below is inlined into
    /// it), with hardware square roots or (`FAST`) the fast reciprocal square root.
    #[cfg(target_arch = "x86_64")]
    #[target_feature(enable = "avx2")]
    fn run_avx2<const FAST: bool>(
        &self,
        batch: &Batch,
        terms: &[Option<Terms>; MAX_LIGHTS],
        shininess: &PowTable,
        blocks: &mut [Block],
        out: &mut [LitColor],
    ) {
        self.run_portable::<FAST>(batch, terms, shininess, blocks, out)
    }

    /// The kernel for a normalization method (`FAST`: the fast reciprocal square
    /// root), in two builds: with colour material the terms are per vertex, without
    /// it they are constants (no test on what is tracked in the lane loops).
    #[inline(always)]
    fn run_portable<const FAST: bool>(
        &self,
        batch: &Batch,
        terms: &[Option<Terms>; MAX_LIGHTS],
        shininess: &PowTable,
        blocks: &mut [Block],
        out: &mut [LitColor],
    ) {
        let norm = if FAST {
            Normalize::FastRsqrt
        } else {
            Normalize::SqrtDiv
        };
        if batch.tracked.is_some() {
            self.run_blocks::<true>(norm, batch, terms, shininess, blocks, out)
        } else {
            self.run_blocks::<false>(norm, batch, terms, shininess, blocks, out)
        }
    }

    /// Groups of up to `GROUP` blocks: loaded into structure-of-arrays form, lit
    /// light-outer (the blocks are independent, so the processor overlaps their
    /// dependency chains), finished and stored.
    #[inline(always)]
    fn run_blocks<const TRACKED: bool>(
        &self,
        norm: Normalize,
        batch: &Batch,
        terms: &[Option<Terms>; MAX_LIGHTS],
        shininess: &PowTable,
        blocks: &mut [Block],
        out: &mut [LitColor],
    ) {
        let n = batch.eye.len();
        let mut start = 0;
        while start < n {
            let end = (start + LANES * GROUP).min(n);
            let nb = (end - start).div_ceil(LANES);
            for (k, b) in blocks[..nb].iter_mut().enumerate() {
                let (s, e) = (start + k * LANES, (start + (k + 1) * LANES).min(end));
                b.load(self, norm, batch, s, e);
            }
            for (light, t) in self.lights.iter().zip(terms.iter().flatten()) {
                for b in blocks[..nb].iter_mut() {
                    b.light::<TRACKED>(light, t, norm, self.local_viewer, shininess);
                }
            }
            for (k, b) in blocks[..nb].iter().enumerate() {
                let (s, e) = (start + k * LANES, (start + (k + 1) * LANES).min(end));
                b.store(self.separate_specular, &mut out[s..e]);
            }
            start = end;
        }
    }
}

/// One face of a batch, as [`ApproxLighting::run`] received it.
struct Batch<'a> {
    mat: &'a Material,
    tracked: Option<ColorMaterialMode>,
    /// -1 for the back face (negated normals).
    sign: f32,
    eye: &'a [Vec4],
    normals: &'a [Vec3],
    colors: &'a [Vec4],
}

/// Vertices per block: eight `f32` lanes, written as fixed-length loops over
/// arrays that the compiler turns into SIMD instructions.
const LANES: usize = 8;

/// Blocks lit together, light-outer (128 vertices: the working set stays in the
/// first-level cache).
const GROUP: usize = 16;

/// Eight lanes; every operation is the scalar one lane by lane.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
#[repr(C, align(32))]
pub struct F8([f32; LANES]);

impl F8 {
    #[inline(always)]
    fn splat(x: f32) -> F8 {
        F8([x; LANES])
    }
    #[inline(always)]
    fn zip(self, o: F8, f: impl Fn(f32, f32) -> f32) -> F8 {
        let mut r = [0.0; LANES];
        #[allow(clippy::needless_range_loop)]
        for i in 0..LANES {
            r[i] = f(self.0[i], o.0[i]);
        }
        F8(r)
    }
    #[inline(always)]
    fn map(self, f: impl Fn(f32) -> f32) -> F8 {
        let mut r = [0.0; LANES];
        #[allow(clippy::needless_range_loop)]
        for i in 0..LANES {
            r[i] = f(self.0[i]);
        }
        F8(r)
    }
    /// [`super::cut`] lane by lane.
    #[inline(always)]
    fn cut(self, cutoff: f32) -> F8 {
        self.map(|x| super::cut(x, cutoff))
    }
    #[inline(always)]
    fn max(self, o: F8) -> F8 {
        self.zip(o, f32::max)
    }
    #[inline(always)]
    fn min(self, o: F8) -> F8 {
        self.zip(o, f32::min)
    }
    /// Whether some lane is above `t` (NaN lanes: no). Written as an OR of lane
    /// comparisons, which the compiler turns into one vector compare and a mask
    /// move (a fold of `f32::max` stays a scalar chain).
    #[inline(always)]
    fn any_gt(self, t: f32) -> bool {
        let mut m = 0u32;
        for x in self.0 {
            m |= (x > t) as u32;
        }
        m != 0
    }
    /// Whether some lane is at or above `t` (NaN lanes: no).
    #[inline(always)]
    fn any_ge(self, t: f32) -> bool {
        let mut m = 0u32;
        for x in self.0 {
            m |= (x >= t) as u32;
        }
        m != 0
    }
    /// `if self > 0 { a } else { b }` lane by lane.
    #[inline(always)]
    fn positive_then(self, a: F8, b: F8) -> F8 {
        // A bitwise blend on a comparison mask.
        let mut r = [0.0; LANES];
        #[allow(clippy::needless_range_loop)]
        for i in 0..LANES {
            let m = ((self.0[i] > 0.0) as u32).wrapping_neg();
            r[i] = f32::from_bits((a.0[i].to_bits() & m) | (b.0[i].to_bits() & !m));
        }
        F8(r)
    }
    /// `max(self, 0)` then `min(.., 1)`: NaN goes to 0 (as `clamp01`).
    #[inline(always)]
    fn clamp01(self) -> F8 {
        self.max(F8::splat(0.0)).min(F8::splat(1.0))
    }
}

macro_rules! lane_op {
    ($tr:ident, $f:ident, $op:tt) => {
        impl std::ops::$tr for F8 {
            type Output = F8;
            #[inline(always)]
            fn $f(self, o: F8) -> F8 {
                self.zip(o, |a, b| a $op b)
            }
        }
    };
}
lane_op!(Add, add, +);
lane_op!(Sub, sub, -);
lane_op!(Mul, mul, *);
lane_op!(Div, div, /);

/// [`super::attenuation`] on eight lanes: the same operations in the same order (the
/// tests on the coefficients are per light, outside the lanes).
#[inline(always)]
fn attenuation8(k: [f32; 3], d: F8) -> F8 {
    let mut denom = F8::splat(k[0]);
    if k[1] != 0.0 {
        denom = denom + F8::splat(k[1]) * d;
    }
    if k[2] != 0.0 {
        denom = denom + F8::splat(k[2]) * (d * d);
    }
    let a = F8::splat(1.0) / denom;
    a.map(|a| if a.is_nan() { 0.0 } else { a.min(f32::MAX) })
}

/// `inv_len` on eight lanes (branch-free).
#[inline(always)]
fn inv_len8(len2: F8) -> F8 {
    // The operations of `inv_len` and `rsqrt_fast`, in their order, on lanes.
    let x = len2.max(F8::splat(f32::MIN_POSITIVE));
    let y = x.map(|x| f32::from_bits(0x5F1F_FFF9_u32.wrapping_sub(x.to_bits() >> 1)));
    let y = F8::splat(0.703_952_25) * y * (F8::splat(2.389_244_6) - (x * y) * y);
    let y = y * (F8::splat(1.5) - F8::splat(0.5) * ((x * y) * y));
    let mut r = [0.0; LANES];
    for (l, r) in r.iter_mut().enumerate() {
        // len2 in [MIN_POSITIVE, MAX], as one integer comparison (vectorizes).
        let ok = len2.0[l].to_bits().wrapping_sub(0x0080_0000) < 0x7F00_0000;
        *r = f32::from_bits(y.0[l].to_bits() & (ok as u32).wrapping_neg());
    }
    F8(r)
}

/// `1/|v|` from `|v|^2` and `|v|` by the chosen method: 0 (so that the vector
/// becomes zero) where the exact path leaves it zero (zero, non-finite), and for
/// the fast method also at subnormal lengths. The length is the exact path's
/// `sqrt(len2)` (zero and infinite distances keep their value).
#[inline(always)]
fn recip_len8(norm: Normalize, len2: F8) -> (F8, F8) {
    match norm {
        Normalize::FastRsqrt => {
            let r = inv_len8(len2);
            (r, r.positive_then(len2 * r, len2))
        }
        Normalize::SqrtDiv => {
            let len = len2.map(f32::sqrt);
            let r = F8::splat(1.0) / len;
            let mut m = [0.0; LANES];
            for (l, m) in m.iter_mut().enumerate() {
                // len2 positive and finite, as one integer comparison (vectorizes).
                let ok = len2.0[l].to_bits().wrapping_sub(1) < 0x7F7F_FFFF;
                *m = f32::from_bits(r.0[l].to_bits() & (ok as u32).wrapping_neg());
            }
            (F8(m), len)
        }
    }
}

/// Dot product of lane vectors.
#[inline(always)]
fn dot8(a: &[F8; 3], b: &[F8; 3]) -> F8 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

impl PowTable {
    /// [`Self::eval`] on eight lanes; `x >= 0` expected (clamped dot products).
    #[inline(always)]
    fn eval8(&self, x: F8) -> F8 {
        match &self.kind {
            PowKind::One => F8::splat(1.0),
            PowKind::Whole(n) => {
                // spec_power's exponentiation by squaring (of the base cut as
                // there), lane by lane.
                let cutoff = super::whole_power_cutoff(*n);
                let (mut n, mut x, mut r) = (*n, x.cut(cutoff), F8::splat(1.0));
                while n != 0 {
                    if n & 1 != 0 {
                        r = r * x;
                    }
                    n >>= 1;
                    x = x * x;
                }
                r
            }
            PowKind::Exact => x.map(|x| self.eval(x)),
            PowKind::Table { squarings, values } => {
                let mut u = x;
                for _ in 0..*squarings {
                    u = u * u;
                }
                // Straight-line lane loops (index, two gathers, interpolation): lanes
                // at or above 1 (or NaN, or <= 0) are fixed below.
                let (mut idx, mut t) = ([0usize; LANES], [0.0f32; LANES]);
                for l in 0..LANES {
                    let f = u.0[l].max(0.0).min(1.0) * TABLE_INTERVALS as f32;
                    // floor(f) as round-to-nearest of f - 1/2, by adding 1.5 * 2^23:
                    // the integer lands in the low mantissa bits (a tie may give
                    // floor(f) - 1 with t = 1, the same point). Vectorizes, unlike
                    // the saturating float-to-int conversion.
                    let big = (f - 0.5) + MAGIC;
                    let i = ((big.to_bits() & 0x7F_FFFF) as i32 - 0x40_0000)
                        .clamp(0, TABLE_INTERVALS as i32 - 1);
                    t[l] = f - i as f32;
                    idx[l] = i as usize;
                }
                let (mut a, mut b) = ([0.0f32; LANES], [0.0f32; LANES]);
                for l in 0..LANES {
                    a[l] = values[idx[l]];
                    b[l] = values[idx[l] + 1];
                }
                let mut r = [0.0; LANES];
                for l in 0..LANES {
                    r[l] = a[l] + t[l] * (b[l] - a[l]);
                }
                let mut r = x.positive_then(F8(r), F8::splat(0.0));
                if x.any_ge(1.0) {
                    for (r, x) in r.0.iter_mut().zip(x.0) {
                        if x >= 1.0 {
                            *r = spec_power(x, self.exponent);
                        }
                    }
                }
                r
            }
        }
    }
}

/// One light's colour products for one face: constants, or per-vertex where
/// colour material replaces them.
struct Terms {
    /// Material times light ambient, diffuse, specular (RGB).
    products: [[f32; 3]; 3],
    /// Which of the three the tracked colour replaces.
    tracks: [bool; 3],
    light: [[f32; 3]; 3],
}

impl Terms {
    fn new(light: &ApproxLight, mat: &Material, tracked: Option<ColorMaterialMode>) -> Self {
        let rgb = |v: Vec4| [v.x, v.y, v.z];
        let tracks = match tracked {
            None | Some(ColorMaterialMode::Emission) => [false; 3],
            Some(ColorMaterialMode::Ambient) => [true, false, false],
            Some(ColorMaterialMode::Diffuse) => [false, true, false],
            Some(ColorMaterialMode::Specular) => [false, false, true],
            Some(ColorMaterialMode::AmbientAndDiffuse) => [true, true, false],
        };
        Terms {
            products: [
                rgb(mat.ambient * light.ambient),
                rgb(mat.diffuse * light.diffuse),
                rgb(mat.specular * light.specular),
            ],
            tracks,
            light: [rgb(light.ambient), rgb(light.diffuse), rgb(light.specular)],
        }
    }

    /// Term `k` (0 ambient, 1 diffuse, 2 specular), channel `c`, for a block
    /// (`TRACKED`: colour material applies to this face).
    #[inline(always)]
    fn term<const TRACKED: bool>(&self, k: usize, c: usize, color: &[F8; 3]) -> F8 {
        if TRACKED && self.tracks[k] {
            color[c] * F8::splat(self.light[k][c])
        } else {
            F8::splat(self.products[k][c])
        }
    }
}

/// Eight vertices in structure-of-arrays form, with their colour sums. Lanes past
/// the batch's end hold zeros and are never stored.
#[derive(Clone, Copy, Debug, Default)]
pub struct Block {
    /// Eye-space points, normals (negated for the back face), unit vectors to
    /// the eye (local viewer), and the tracked colours.
    p: [F8; 3],
    n: [F8; 3],
    v: [F8; 3],
    color: [F8; 3],
    /// Primary RGB, secondary RGB.
    acc: [F8; 6],
    alpha: F8,
}

impl Block {
    /// Fills the block from vertices `s..e` of the batch (at most `LANES`; the
    /// other lanes zero) and starts each colour sum at the emission plus the
    /// scene-ambient term. Every lane that is read is written, so a reused block
    /// needs no clearing.
    #[inline(always)]
    fn load(
        &mut self,
        lighting: &ApproxLighting,
        norm: Normalize,
        batch: &Batch,
        s: usize,
        e: usize,
    ) {
        let (mat, len) = (batch.mat, e - s);
        if len < LANES {
            // The last block of a batch: the lanes past its end are zero.
            self.n = [F8::default(); 3];
            self.p = [F8::default(); 3];
        }
        // A full block as a fixed-length array: straight-line code, no lane tests.
        let normals = &batch.normals[s..e];
        match <&[Vec3; LANES]>::try_from(normals) {
            Ok(full) => self.put_normals(full, batch.sign),
            Err(_) => self.put_normals(normals, batch.sign),
        }
        if lighting.needs_points {
            let eye = &batch.eye[s..e];
            match <&[Vec4; LANES]>::try_from(eye) {
                Ok(full) => self.put_points(full),
                Err(_) => self.put_points(eye),
            }
        }
        if lighting.local_viewer {
            // The unit vector to the eye, the same for every light (zero stays zero).
            let zero = F8::splat(0.0);
            let e = [zero - self.p[0], zero - self.p[1], zero - self.p[2]];
            let (r, _) = recip_len8(norm, dot8(&e, &e));
            self.v = e.map(|c| r.positive_then(c * r, zero));
        }
        self.acc = [F8::default(); 6];
        match batch.tracked {
            None => {
                let base = mat.emission + mat.ambient * lighting.model_ambient;
                for c in 0..3 {
                    self.acc[c] = F8::splat(base[c]);
                }
                self.alpha = F8::splat(mat.diffuse.w);
            }
            Some(mode) => {
                for l in 0..len {
                    let c = batch.colors[s + l];
                    (self.color[0].0[l], self.color[1].0[l], self.color[2].0[l]) = (c.x, c.y, c.z);
                    let mut m = *mat;
                    m.apply_color(mode, c);
                    let start = m.emission + m.ambient * lighting.model_ambient;
                    (self.acc[0].0[l], self.acc[1].0[l], self.acc[2].0[l]) =
                        (start.x, start.y, start.z);
                    self.alpha.0[l] = match mode {
                        ColorMaterialMode::Diffuse | ColorMaterialMode::AmbientAndDiffuse => c.w,
                        _ => mat.diffuse.w,
                    };
                }
                for l in len..LANES {
                    (self.color[0].0[l], self.color[1].0[l], self.color[2].0[l]) = (0.0, 0.0, 0.0);
                }
            }
        }
    }

    /// Adds one light's terms to the block's sums: the equation of
    /// `general::light_vertex` for that light, with the powers and (by the
    /// method chosen) the normalizations of this module.
    #[inline(always)]
    fn light<const TRACKED: bool>(
        &mut self,
        light: &ApproxLight,
        t: &Terms,
        norm: Normalize,
        local: bool,
        shininess: &PowTable,
    ) {
        let (l, nl, f, spot) = self.light_vector(light, norm);
        for (c, acc) in self.acc[..3].iter_mut().enumerate() {
            let (a, d) = (
                t.term::<TRACKED>(0, c, &self.color),
                t.term::<TRACKED>(1, c, &self.color),
            );
            *acc = *acc + (a + d * nl) * f;
        }
        if !nl.any_gt(0.0) {
            // No lane faces the light: no specular term (as the exact path).
            return;
        }
        let ndoth = self.half_dot(light, &l, norm, local);
        if !ndoth.any_ge(shininess.negligible_below) && !f.any_gt(1.0) {
            // Far from every highlight: each specular term is below NEGLIGIBLE
            // (the exact path adds it; we leave it out).
            return;
        }
        let sp = shininess.eval8(ndoth);
        let mut fs = f;
        if let (Some((c, att)), Some(s)) = (spot, light.spot()) {
            if s.power.is_table() && ndoth.any_ge(1.0) {
                // Only with unnormalized normals: where n.h >= 1 the exact power may
                // be huge and would multiply the table's absolute error of a tiny
                // spot power, so those lanes take the exact spot power.
                for l in 0..LANES {
                    if ndoth.0[l] >= 1.0 && c.0[l] > s.cos_cut {
                        fs.0[l] = att.0[l] * c.0[l].powf(s.power.exponent);
                    }
                }
            }
        }
        // Only where n . VP > 0 (the f_i of equation 2.5).
        let zero = F8::splat(0.0);
        let spf = sp * fs;
        for (c, acc) in self.acc[3..].iter_mut().enumerate() {
            let s = t.term::<TRACKED>(2, c, &self.color);
            *acc = *acc + nl.positive_then(s * spf, zero);
        }
    }

    /// The unit vector to the light, `max(n.VP, 0)`, the attenuation times the
    /// spot factor, and for spotlights the cosine and the attenuation alone.
    #[inline(always)]
    fn light_vector(
        &self,
        light: &ApproxLight,
        norm: Normalize,
    ) -> ([F8; 3], F8, F8, Option<(F8, F8)>) {
        let zero = F8::splat(0.0);
        match &light.shape {
            Shape::Directional { vp, spot, .. } => {
                let l = [F8::splat(vp.x), F8::splat(vp.y), F8::splat(vp.z)];
                let nl = dot8(&self.n, &l).max(zero);
                (l, nl, F8::splat(*spot), None)
            }
            Shape::Positional { p, atten, spot } => {
                let d = [
                    F8::splat(p.x) - self.p[0],
                    F8::splat(p.y) - self.p[1],
                    F8::splat(p.z) - self.p[2],
                ];
                let (r, dist) = recip_len8(norm, dot8(&d, &d));
                // Zero where r is 0 (an infinite component times 0 would be NaN).
                let l = [
                    r.positive_then(d[0] * r, zero),
                    r.positive_then(d[1] * r, zero),
                    r.positive_then(d[2] * r, zero),
                ];
                let nl = dot8(&self.n, &l).max(zero);
                let att = match atten {
                    Some(k) => attenuation8(*k, dist),
                    None => F8::splat(1.0),
                };
                match spot {
                    None => (l, nl, att, None),
                    Some(s) => {
                        let dir = [F8::splat(s.dir.x), F8::splat(s.dir.y), F8::splat(s.dir.z)];
                        let c = zero - dot8(&l, &dir);
                        // c - cos_cut > 0 exactly where c > cos_cut (NaN: neither).
                        let inside = c - F8::splat(s.cos_cut);
                        let sp = inside.positive_then(s.power.eval8(c.max(zero)), zero);
                        (l, nl, att * sp, Some((c, att)))
                    }
                }
            }
        }
    }

    /// `max(n.h, 0)` for the unit vector `l` to the light.
    #[inline(always)]
    fn half_dot(&self, light: &ApproxLight, l: &[F8; 3], norm: Normalize, local: bool) -> F8 {
        let zero = F8::splat(0.0);
        if let Shape::Directional { half: Some(h), .. } = &light.shape {
            let h = [F8::splat(h.x), F8::splat(h.y), F8::splat(h.z)];
            return dot8(&self.n, &h).max(zero);
        }
        let h = if local {
            [l[0] + self.v[0], l[1] + self.v[1], l[2] + self.v[2]]
        } else {
            [l[0], l[1], l[2] + F8::splat(1.0)]
        };
        let (r, _) = recip_len8(norm, dot8(&h, &h));
        (dot8(&self.n, &h) * r).max(zero)
    }

    #[inline(always)]
    fn put_normals(&mut self, normals: &[Vec3], sign: f32) {
        for (l, n) in normals.iter().enumerate() {
            let nk = *n * sign;
            (self.n[0].0[l], self.n[1].0[l], self.n[2].0[l]) = (nk.x, nk.y, nk.z);
        }
    }

    #[inline(always)]
    fn put_points(&mut self, eye: &[Vec4]) {
        for (l, e) in eye.iter().enumerate() {
            let p = eye_point(*e);
            (self.p[0].0[l], self.p[1].0[l], self.p[2].0[l]) = (p.x, p.y, p.z);
        }
    }

    /// `general::finish` lane by lane, stored to `out` (at most `LANES` long).
    #[inline(always)]
    fn store(&self, separate: bool, out: &mut [LitColor]) {
        let (mut p, mut s) = (
            [self.acc[0], self.acc[1], self.acc[2]],
            [self.acc[3], self.acc[4], self.acc[5]],
        );
        if !separate {
            for c in 0..3 {
                p[c] = p[c] + s[c];
                s[c] = F8::default();
            }
        }
        let p = p.map(F8::clamp01);
        let s = s.map(F8::clamp01);
        let a = self.alpha.clamp01();
        let put = |out: &mut [LitColor]| {
            for (i, o) in out.iter_mut().enumerate() {
                o.primary = Vec4::new(p[0].0[i], p[1].0[i], p[2].0[i], a.0[i]);
                o.secondary = Vec4::new(s[0].0[i], s[1].0[i], s[2].0[i], 0.0);
            }
        };
        match <&mut [LitColor; LANES]>::try_from(&mut *out) {
            Ok(full) => put(full),
            Err(_) => put(out),
        }
    }
}

/// The approximate path's state kept in the vertex pipeline between batches:
/// the reduced lighting (rebuilt when the light state changes), the shininess
/// tables of the materials seen recently, and the scratch blocks.
#[derive(Default, Debug)]
pub struct ApproxCache {
    /// The context's lighting generation the reduced lighting was built at
    /// (`None`: built by [`Self::prepare`], or never).
    generation: Option<u64>,
    lighting: Option<ApproxLighting>,
    shininess: Vec<PowTable>,
    scratch: Scratch,
}

impl ApproxCache {
    /// Rebuilds the reduced lighting from `state` (unconditionally).
    pub fn prepare(&mut self, state: &LightingState) {
        let built = ApproxLighting::build(state, self.lighting.as_ref());
        self.lighting = Some(built);
        self.generation = None;
    }

    /// Rebuilds the reduced lighting only if `generation` differs from the one it
    /// was built at: the context bumps its lighting generation wherever it marks
    /// its compiled lighting stale (every change of lights, light model or colour
    /// material; materials are read per batch), so an unchanged state costs one
    /// comparison per batch.
    pub fn prepare_at(&mut self, state: &LightingState, generation: u64) {
        if self.generation != Some(generation) || self.lighting.is_none() {
            self.prepare(state);
            self.generation = Some(generation);
        }
    }

    /// Index of the shininess table for `s`, built on first use.
    fn shininess_table(&mut self, s: f32) -> usize {
        if let Some(i) = self
            .shininess
            .iter()
            .position(|t| t.exponent.to_bits() == s.to_bits())
        {
            return i;
        }
        if self.shininess.len() >= SHININESS_CACHE {
            self.shininess.remove(0);
        }
        self.shininess.push(PowTable::new(s));
        self.shininess.len() - 1
    }

    /// Lights one face of a batch (see [`ApproxLighting::run`]); [`Self::prepare`]
    /// or [`Self::prepare_at`] must have been called for the current state.
    pub fn run(&mut self, mat: &Material, back: bool, v: Vertices<'_>, out: &mut [LitColor]) {
        let kernel = Kernel::detect();
        let norm = Normalize::preferred(kernel);
        self.run_with(kernel, norm, mat, back, v, out);
    }

    /// [`Self::run`] with an explicit kernel and normalization.
    #[allow(clippy::too_many_arguments)]
    pub fn run_with(
        &mut self,
        kernel: Kernel,
        norm: Normalize,
        mat: &Material,
        back: bool,
        v: Vertices<'_>,
        out: &mut [LitColor],
    ) {
        let t = self.shininess_table(mat.shininess);
        let Some(lighting) = self.lighting.as_ref() else {
            return;
        };
        lighting.run_with(
            kernel,
            norm,
            mat,
            &self.shininess[t],
            back,
            v,
            &mut self.scratch,
            out,
        );
    }
}
