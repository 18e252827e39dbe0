//! The two error measures, in 8-bit levels over the R, G and B channels.

use crate::ppm::Rgb;
use crate::truth::Truth;

/// Mean and largest absolute difference.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Error {
    pub mean: f64,
    pub max: u8,
}

/// Conformance error: every pixel of `a` against `reference` (Mesa llvmpipe's image of the same
/// program). `None` when the sizes differ.
pub fn conformance(a: &Rgb, reference: &Rgb) -> Option<Error> {
    if (a.width, a.height) != (reference.width, reference.height) {
        return None;
    }
    Some(diff(
        a.data.iter().zip(&reference.data).map(|(x, y)| (*x, *y)),
    ))
}

/// Physical error, split in two: the shading error (mean and largest difference from the analytic
/// truth over the pixels that both the exact surface and the rendered image cover, so that it
/// measures the lighting and not the outline) and the coverage mismatch (the silhouette error).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Physical {
    /// Over the pixels covered by both; `None` when no pixel is.
    pub shading: Option<Error>,
    /// Fraction of all the image's pixels covered by exactly one of the truth and the image.
    pub coverage_mismatch: f64,
}

/// Physical error of `a` against the analytic truth. The truth covers a pixel when the exact eye
/// ray meets the surface ([`Truth::covered`]); the image covers it when its colour differs from
/// the scene's background key colour `key` (the clear colour; every lit pixel of the scenes has
/// a non-zero ambient term, so none is drawn in it). `None` when the sizes differ or the truth
/// covers nothing.
pub fn physical(a: &Rgb, truth: &Truth, key: [u8; 3]) -> Option<Physical> {
    let n = truth.width * truth.height;
    if (a.width, a.height) != (truth.width, truth.height)
        || a.data.len() != 3 * n
        || truth.covered.len() != n
        || !truth.covered.contains(&true)
    {
        return None;
    }
    let drawn = |i: usize| a.data[3 * i..3 * i + 3] != key;
    let mismatched = (0..n).filter(|&i| truth.covered[i] != drawn(i)).count();
    let both: Vec<usize> = (0..n).filter(|&i| truth.covered[i] && drawn(i)).collect();
    let shading = (!both.is_empty()).then(|| {
        diff(
            both.iter()
                .flat_map(|&i| (0..3).map(move |k| 3 * i + k))
                .map(|j| (a.data[j], truth.rgb[j])),
        )
    });
    Some(Physical {
        shading,
        coverage_mismatch: mismatched as f64 / n as f64,
    })
}

fn diff(pairs: impl Iterator<Item = (u8, u8)>) -> Error {
    let (mut sum, mut n, mut max) = (0u64, 0u64, 0u8);
    for (x, y) in pairs {
        let d = x.abs_diff(y);
        sum += u64::from(d);
        n += 1;
        max = max.max(d);
    }
    Error {
        mean: if n == 0 { 0.0 } else { sum as f64 / n as f64 },
        max,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn img(data: Vec<u8>) -> Rgb {
        Rgb {
            width: data.len() / 3,
            height: 1,
            data,
        }
    }

    #[test]
    fn conformance_is_mean_and_max_over_all_channels() {
        let a = img(vec![10, 20, 30, 0, 0, 0]);
        let b = img(vec![10, 23, 30, 0, 0, 9]);
        assert_eq!(conformance(&a, &b), Some(Error { mean: 2.0, max: 9 }));
        assert_eq!(conformance(&a, &a), Some(Error { mean: 0.0, max: 0 }));
        assert_eq!(conformance(&a, &img(vec![0, 0, 0])), None);
    }

    /// A 4 x 2 image against a truth: the truth covers pixels 0-3 and 5, the image draws pixels
    /// 1-6 (7 is background in both). Coverage mismatch: pixels 0 (truth only), 4 and 6 (image
    /// only) = 3 of 8. Interior (1, 2, 3, 5): channel differences 0,0,0 | 3,0,0 | 0,0,0 |
    /// 0,0,12, so mean 15 / 12 = 1.25 and max 12 — the 200-level differences at the mismatched
    /// pixels do not count.
    #[test]
    fn physical_shading_error_is_over_pixels_both_cover() {
        let bg = [0, 0, 0];
        let truth = Truth {
            width: 4,
            height: 2,
            #[rustfmt::skip]
            rgb: vec![200, 200, 200,  50, 50, 50,  60, 60, 60,  70, 70, 70,
                      0, 0, 0,  90, 90, 90,  0, 0, 0,  0, 0, 0],
            covered: vec![true, true, true, true, false, true, false, false],
        };
        #[rustfmt::skip]
        let a = Rgb { width: 4, height: 2, data: vec![0, 0, 0,  50, 50, 50,  63, 60, 60,  70, 70, 70,
                                                      200, 200, 200,  90, 90, 102,  1, 0, 0,  0, 0, 0] };
        let p = physical(&a, &truth, bg).unwrap();
        assert_eq!(
            p.shading,
            Some(Error {
                mean: 1.25,
                max: 12
            })
        );
        assert_eq!(p.coverage_mismatch, 3.0 / 8.0);

        // The image against the truth's own pixels: no shading error, no mismatch.
        let same = Rgb {
            width: 4,
            height: 2,
            data: truth.rgb.clone(),
        };
        let p = physical(&same, &truth, bg).unwrap();
        assert_eq!(p.shading, Some(Error { mean: 0.0, max: 0 }));
        assert_eq!(p.coverage_mismatch, 0.0);

        // Nothing drawn: everything the truth covers is a mismatch, and no interior remains.
        let empty = Rgb {
            width: 4,
            height: 2,
            data: vec![0; 24],
        };
        let p = physical(&empty, &truth, bg).unwrap();
        assert_eq!(p.shading, None);
        assert_eq!(p.coverage_mismatch, 5.0 / 8.0);

        // The key colour decides coverage: with a grey key, the black pixels count as drawn.
        let p = physical(&empty, &truth, [128, 128, 128]).unwrap();
        assert_eq!(p.coverage_mismatch, 3.0 / 8.0);
        assert_eq!(p.shading.map(|e| e.max), Some(200));

        // Sizes that differ, or a truth that covers nothing: no measure.
        assert_eq!(physical(&img(vec![0; 24]), &truth, bg), None);
        let none = Truth {
            covered: vec![false; 8],
            ..truth
        };
        assert_eq!(physical(&same, &none, bg), None);
    }
}
