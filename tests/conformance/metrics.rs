//! Image comparison metrics for the differential conformance harness.
//!
//! All figures are computed over the R, G and B channels of two RGBA8 images of equal size;
//! alpha is ignored (OSMesa's alpha depends on blending state that the test programs do not
//! pin down, and the PNGs are viewed as opaque pictures).

use image::{Rgba, RgbaImage};

/// The standard background key colour of the C test programs: `glClearColor(0.2, 0.0, 0.3, 1.0)`
/// in 8 bits (0.3 * 255 = 76.5 rounds to even, 76, in both Mesa and gl_lite). A program that
/// clears to something else declares it with `// BACKGROUND r g b`.
pub const DEFAULT_BACKGROUND: [u8; 3] = [51, 0, 76];

/// A pixel is "background" when every RGB channel is within this many levels of the key colour.
pub const BACKGROUND_SLACK: u8 = 2;

/// Gain of the amplified difference image written into the report (`|a - b| * 16`, clamped).
pub const DIFF_GAIN: u16 = 16;

/// Comparison figures for one pair of images.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PairStats {
    pub width: u32,
    pub height: u32,
    /// Largest absolute difference of any RGB channel (0-255).
    pub max: u8,
    /// Mean absolute difference over all RGB channels (0-255 scale).
    pub mean: f64,
    /// Percentage of RGB channels that differ by more than 1 level.
    pub over1_pct: f64,
    /// Percentage of RGB channels that differ by more than 2 levels.
    pub over2_pct: f64,
    /// Peak signal-to-noise ratio in dB over the RGB channels; `f64::INFINITY` when identical.
    pub psnr: f64,
    /// Pixels where exactly one of the two images is background.
    pub coverage: u64,
    /// `coverage` as a percentage of all pixels.
    pub coverage_pct: f64,
}

impl PairStats {
    /// True when the two images agree in every RGB channel.
    pub fn bit_exact(&self) -> bool {
        self.max == 0
    }
}

/// Whether `px` is within [`BACKGROUND_SLACK`] of `key` in every RGB channel.
pub fn is_background(px: &Rgba<u8>, key: [u8; 3]) -> bool {
    (0..3).all(|c| px.0[c].abs_diff(key[c]) <= BACKGROUND_SLACK)
}

/// Compares two images; an error when their sizes differ.
pub fn compare(a: &RgbaImage, b: &RgbaImage, key: [u8; 3]) -> Result<PairStats, String> {
    if a.dimensions() != b.dimensions() {
        return Err(format!(
            "image sizes differ: {}x{} vs {}x{}",
            a.width(),
            a.height(),
            b.width(),
            b.height()
        ));
    }
    let mut max = 0u8;
    let mut sum = 0u64;
    let mut sum_sq = 0u64;
    let mut over1 = 0u64;
    let mut over2 = 0u64;
    let mut coverage = 0u64;
    for (pa, pb) in a.pixels().zip(b.pixels()) {
        for c in 0..3 {
            let d = pa.0[c].abs_diff(pb.0[c]);
            max = max.max(d);
            sum += u64::from(d);
            sum_sq += u64::from(d) * u64::from(d);
            over1 += u64::from(d > 1);
            over2 += u64::from(d > 2);
        }
        if is_background(pa, key) != is_background(pb, key) {
            coverage += 1;
        }
    }
    let pixels = u64::from(a.width()) * u64::from(a.height());
    let channels = pixels * 3;
    let ratio = |n: u64, d: u64| if d == 0 { 0.0 } else { n as f64 / d as f64 };
    let percent = |n: u64, d: u64| ratio(100 * n, d);
    let mse = ratio(sum_sq, channels);
    let psnr = if sum_sq == 0 {
        f64::INFINITY
    } else {
        10.0 * (255.0f64 * 255.0 / mse).log10()
    };
    Ok(PairStats {
        width: a.width(),
        height: a.height(),
        max,
        mean: ratio(sum, channels),
        over1_pct: percent(over1, channels),
        over2_pct: percent(over2, channels),
        psnr,
        coverage,
        coverage_pct: percent(coverage, pixels),
    })
}

/// The amplified difference image `|a - b| * DIFF_GAIN` per RGB channel, clamped to 255, opaque.
/// Both images must have the same size (checked by the caller with [`compare`]).
pub fn amplified_diff(a: &RgbaImage, b: &RgbaImage) -> RgbaImage {
    assert_eq!(
        a.dimensions(),
        b.dimensions(),
        "amplified_diff needs equal sizes"
    );
    let mut out = RgbaImage::new(a.width(), a.height());
    for ((pa, pb), po) in a.pixels().zip(b.pixels()).zip(out.pixels_mut()) {
        let ch = |c: usize| (u16::from(pa.0[c].abs_diff(pb.0[c])) * DIFF_GAIN).min(255) as u8;
        *po = Rgba([ch(0), ch(1), ch(2), 255]);
    }
    out
}

/// Pass limits for one comparison pair.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Tolerance {
    /// Largest allowed mean absolute difference (0-255 scale).
    pub mean: f64,
    /// Largest allowed percentage of channels off by more than 2 levels.
    pub over2_pct: f64,
    /// Largest allowed percentage of pixels with a coverage mismatch.
    pub coverage_pct: f64,
}

impl Tolerance {
    /// Default for gl_lite (direct link and LD_PRELOAD) against the llvmpipe reference.
    pub const LLVMPIPE: Tolerance = Tolerance {
        mean: 0.5,
        over2_pct: 0.2,
        coverage_pct: 0.05,
    };

    /// Default for gl_lite against softpipe. Looser because softpipe breaks rasterization ties
    /// (pixels whose centre lies exactly on an edge) the other way from llvmpipe and rounds some
    /// interpolated colour and depth values differently, so it is a second opinion, not a reference.
    pub const SOFTPIPE: Tolerance = Tolerance {
        mean: 1.0,
        over2_pct: 1.0,
        coverage_pct: 0.5,
    };

    /// The element-wise looser of two tolerances.
    pub fn loosest(self, other: Tolerance) -> Tolerance {
        Tolerance {
            mean: self.mean.max(other.mean),
            over2_pct: self.over2_pct.max(other.over2_pct),
            coverage_pct: self.coverage_pct.max(other.coverage_pct),
        }
    }

    /// These limits plus the figures of `s` (mean, >2 and coverage shares).
    pub fn widened_by(self, s: &PairStats) -> Tolerance {
        Tolerance {
            mean: self.mean + s.mean,
            over2_pct: self.over2_pct + s.over2_pct,
            coverage_pct: self.coverage_pct + s.coverage_pct,
        }
    }

    /// The limits that `s` exceeds, each described with its figure; empty when within tolerance.
    pub fn exceeded_by(&self, s: &PairStats) -> Vec<String> {
        let mut out = Vec::new();
        if s.mean > self.mean {
            out.push(format!("mean {:.3} > {}", s.mean, fmt_limit(self.mean)));
        }
        if s.over2_pct > self.over2_pct {
            out.push(format!(
                ">2 {:.3} % > {} %",
                s.over2_pct,
                fmt_limit(self.over2_pct)
            ));
        }
        if s.coverage_pct > self.coverage_pct {
            out.push(format!(
                "coverage {} px = {:.3} % > {} %",
                s.coverage,
                s.coverage_pct,
                fmt_limit(self.coverage_pct)
            ));
        }
        out
    }

    /// Short human-readable form, e.g. `mean<=0.5 >2<=0.2% cov<=0.05%`.
    pub fn describe(&self) -> String {
        format!(
            "mean<={} >2<={}% cov<={}%",
            fmt_limit(self.mean),
            fmt_limit(self.over2_pct),
            fmt_limit(self.coverage_pct)
        )
    }
}

/// A limit with at most three decimals and no trailing zeros: `0.5`, `0.05`, `10.755`, `1`.
pub fn fmt_limit(v: f64) -> String {
    let s = format!("{v:.3}");
    let s = s.trim_end_matches('0').trim_end_matches('.');
    s.to_string()
}

#[cfg(test)]
mod tests {
    use super::*;

    const KEY: [u8; 3] = DEFAULT_BACKGROUND;

    fn filled(w: u32, h: u32, rgb: [u8; 3]) -> RgbaImage {
        RgbaImage::from_pixel(w, h, Rgba([rgb[0], rgb[1], rgb[2], 255]))
    }

    #[test]
    fn identical_images_give_zero_and_infinite_psnr() {
        let a = filled(8, 4, [10, 200, 30]);
        let s = compare(&a, &a.clone(), KEY).unwrap();
        assert_eq!(s.max, 0);
        assert_eq!(s.mean, 0.0);
        assert_eq!(s.over1_pct, 0.0);
        assert_eq!(s.over2_pct, 0.0);
        assert!(s.psnr.is_infinite() && s.psnr > 0.0);
        assert_eq!(s.coverage, 0);
        assert_eq!(s.coverage_pct, 0.0);
        assert!(s.bit_exact());
        assert!(Tolerance::LLVMPIPE.exceeded_by(&s).is_empty());
        let d = amplified_diff(&a, &a);
        assert!(d.pixels().all(|p| p.0 == [0, 0, 0, 255]));
    }

    #[test]
    fn one_channel_change_gives_exact_figures() {
        // 4x4 image = 16 pixels = 48 RGB channels; one green channel off by 10.
        let a = filled(4, 4, [100, 100, 100]);
        let mut b = a.clone();
        b.get_pixel_mut(1, 2).0[1] = 110;
        let s = compare(&a, &b, KEY).unwrap();
        assert_eq!(s.max, 10);
        assert_eq!(s.mean, 10.0 / 48.0);
        assert_eq!(s.over1_pct, 100.0 / 48.0);
        assert_eq!(s.over2_pct, 100.0 / 48.0);
        // MSE = 100 / 48.
        let expected_psnr = 10.0 * (255.0f64 * 255.0 * 48.0 / 100.0).log10();
        assert!((s.psnr - expected_psnr).abs() < 1e-9, "{}", s.psnr);
        assert!((s.psnr - 44.9433).abs() < 1e-3, "{}", s.psnr);
        assert_eq!(s.coverage, 0);
        assert!(!s.bit_exact());
        let d = amplified_diff(&a, &b);
        assert_eq!(d.get_pixel(1, 2).0, [0, 160, 0, 255]);
        assert_eq!(d.get_pixel(0, 0).0, [0, 0, 0, 255]);
    }

    #[test]
    fn small_differences_count_in_the_right_buckets() {
        // 1x3 image: channel differences 1, 2 and 3 in the red channel of each pixel.
        let a = filled(3, 1, [100, 100, 100]);
        let mut b = a.clone();
        for (x, d) in [(0u32, 1u8), (1, 2), (2, 3)] {
            b.get_pixel_mut(x, 0).0[0] = 100 + d;
        }
        let s = compare(&a, &b, KEY).unwrap();
        assert_eq!(s.max, 3);
        assert_eq!(s.mean, 6.0 / 9.0);
        assert_eq!(s.over1_pct, 200.0 / 9.0);
        assert_eq!(s.over2_pct, 100.0 / 9.0);
    }

    #[test]
    fn alpha_is_ignored() {
        let a = filled(2, 2, [1, 2, 3]);
        let mut b = a.clone();
        b.get_pixel_mut(0, 0).0[3] = 0;
        let s = compare(&a, &b, KEY).unwrap();
        assert!(s.bit_exact());
        assert!(s.psnr.is_infinite());
    }

    #[test]
    fn amplified_diff_clamps() {
        let a = filled(1, 1, [0, 0, 255]);
        let b = filled(1, 1, [20, 1, 0]);
        assert_eq!(
            amplified_diff(&a, &b).get_pixel(0, 0).0,
            [255, 16, 255, 255]
        );
    }

    #[test]
    fn coverage_counts_pixels_where_exactly_one_is_background() {
        // 10x10 = 100 pixels, all background in `a`.
        let a = filled(10, 10, KEY);
        let mut b = a.clone();
        // Within the slack of 2 levels in every channel: still background.
        *b.get_pixel_mut(0, 0) = Rgba([53, 2, 75, 255]);
        // 3 levels off in one channel: not background -> mismatch.
        *b.get_pixel_mut(1, 0) = Rgba([54, 0, 77, 255]);
        // Clearly drawn -> mismatch.
        *b.get_pixel_mut(2, 0) = Rgba([255, 255, 255, 255]);
        let s = compare(&a, &b, KEY).unwrap();
        assert_eq!(s.coverage, 2);
        assert_eq!(s.coverage_pct, 2.0);
        // Both drawn (different colours) is not a coverage mismatch.
        let c = filled(10, 10, [200, 0, 0]);
        let mut d = c.clone();
        *d.get_pixel_mut(5, 5) = Rgba([0, 200, 0, 255]);
        let s = compare(&c, &d, KEY).unwrap();
        assert_eq!(s.coverage, 0);
        assert_eq!(s.max, 200);
    }

    #[test]
    fn coverage_uses_the_given_key() {
        let black = [0, 0, 0];
        let a = filled(4, 1, black);
        let mut b = a.clone();
        *b.get_pixel_mut(3, 0) = Rgba([51, 0, 77, 255]);
        // With the black key, the standard key colour counts as drawn.
        assert_eq!(compare(&a, &b, black).unwrap().coverage, 1);
        // With the standard key, the black pixels are drawn and the key pixel is background.
        assert_eq!(compare(&a, &b, KEY).unwrap().coverage, 1);
        // Key that matches nothing: no mismatches.
        assert_eq!(compare(&a, &b, [200, 200, 200]).unwrap().coverage, 0);
        assert!(is_background(&Rgba([2, 2, 2, 0]), black));
        assert!(!is_background(&Rgba([3, 0, 0, 255]), black));
    }

    #[test]
    fn size_mismatch_is_an_error() {
        let a = filled(4, 4, KEY);
        let b = filled(4, 5, KEY);
        let e = compare(&a, &b, KEY).unwrap_err();
        assert!(e.contains("4x4 vs 4x5"), "{e}");
    }

    #[test]
    fn empty_images_compare_as_identical() {
        let a = RgbaImage::new(0, 0);
        let s = compare(&a, &a, KEY).unwrap();
        assert!(s.bit_exact());
        assert_eq!(s.mean, 0.0);
        assert_eq!(s.coverage_pct, 0.0);
    }

    #[test]
    fn tolerance_reports_every_exceeded_limit() {
        let s = PairStats {
            width: 1,
            height: 1,
            max: 9,
            mean: 0.6,
            over1_pct: 1.0,
            over2_pct: 0.3,
            psnr: 40.0,
            coverage: 1,
            coverage_pct: 0.04,
        };
        let e = Tolerance::LLVMPIPE.exceeded_by(&s);
        assert_eq!(e.len(), 2, "{e:?}");
        assert!(e[0].starts_with("mean 0.600 > 0.5"), "{e:?}");
        assert!(e[1].starts_with(">2 0.300 % > 0.2 %"), "{e:?}");
        assert!(Tolerance::SOFTPIPE.exceeded_by(&s).is_empty());
        // Exactly at the limit passes.
        let at = PairStats {
            mean: 0.5,
            over2_pct: 0.2,
            coverage_pct: 0.05,
            ..s
        };
        assert!(Tolerance::LLVMPIPE.exceeded_by(&at).is_empty());
        assert_eq!(
            Tolerance::LLVMPIPE.describe(),
            "mean<=0.5 >2<=0.2% cov<=0.05%"
        );
        assert_eq!(
            Tolerance::LLVMPIPE.widened_by(&s),
            Tolerance {
                mean: 1.1,
                over2_pct: 0.5,
                coverage_pct: 0.05 + 0.04
            }
        );
        assert_eq!(fmt_limit(10.7554), "10.755");
        assert_eq!(fmt_limit(1.0), "1");
        assert_eq!(fmt_limit(0.0), "0");
        let l = Tolerance::LLVMPIPE.loosest(Tolerance {
            mean: 2.0,
            over2_pct: 0.1,
            coverage_pct: 0.0,
        });
        assert_eq!(
            l,
            Tolerance {
                mean: 2.0,
                over2_pct: 0.2,
                coverage_pct: 0.05
            }
        );
    }
}
