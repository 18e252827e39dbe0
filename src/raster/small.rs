//! Triangles whose snapped bounding box is at most [`SIZE`] x [`SIZE`] pixels
//! (OpenGL 1.5, section 3.5.1), the bulk of a finely tessellated mesh.
//!
//! [`coverage`] tests every pixel centre of the box at once with the edge
//! functions of [`super::triangle`] (same tie rule: a centre on a left or bottom
//! edge is covered), evaluated relative to the box's first pixel centre so that
//! they fit in 32 bits; the result is the set [`super::span::Spans`] yields.
//! Most such triangles cover no pixel centre and end there, before any plane
//! setup. [`fill`] then runs the fragments of the common state
//! ([`super::span::Plain`]) at the covered centres only, through
//! [`super::span::Plain`]'s per-pixel path, so the bytes are the same.
//!
//! A box of up to [`MEDIUM`] x [`MEDIUM`] pixels takes the same path
//! ([`coverage_medium`], [`fill_medium`]): its rows are a few pixels long, and
//! the span loop's set-up per row costs more than those pixels.

use super::framebuffer::PixelTarget;
use super::span::Plain;
use super::triangle::SUBPIXEL_BITS;
use super::Rect;

/// Largest width and height (pixels) of a small triangle's snapped bounding box.
pub const SIZE: i32 = 4;

const ONE: i64 = 1 << SUBPIXEL_BITS;
const HALF: i64 = ONE / 2;

/// Whether snapped bounding box `b` (from `triangle::snapped_bounds`) is small.
#[inline]
pub(crate) fn fits(b: &Rect) -> bool {
    b.x1 - b.x0 <= SIZE && b.y1 - b.y0 <= SIZE
}

/// The covered pixel centres of box `r`: bit `SIZE * j + i` for pixel
/// `(r.x0 + i, r.y0 + j)`. `xs`, `ys` are the snapped vertices of a
/// counter-clockwise triangle whose snapped bounding box [`fits`] and holds `r`.
#[inline(always)]
pub(crate) fn coverage(xs: &[i64; 3], ys: &[i64; 3], r: Rect) -> u32 {
    let rows = edge_rows(xs, ys, r);
    #[cfg(target_arch = "x86_64")]
    let outside = outside_sse2(&rows);
    #[cfg(not(target_arch = "x86_64"))]
    let outside = outside_portable(&rows);
    let (w, h) = (r.x1 - r.x0, r.y1 - r.y0);
    let cols = (1u32 << w) - 1;
    !outside & (cols * 0x1111) & ((1u32 << (4 * h)) - 1)
}

/// Each edge function at the first four centres of the box's first row, and
/// its change from row to row: `(row, dy)` per edge.
///
/// Every vertex lies less than `SIZE + 1` pixels from the box's first pixel
/// centre (the box lies in the triangle's snapped bounding box), so every value
/// in the box is below 2^23 in magnitude and 32 bits hold them.
#[inline(always)]
fn edge_rows(xs: &[i64; 3], ys: &[i64; 3], r: Rect) -> [([i32; 4], i32); 3] {
    let (ox, oy) = (r.x0 as i64 * ONE + HALF, r.y0 as i64 * ONE + HALF);
    let (x0, x1, x2) = (
        (xs[0] - ox) as i32,
        (xs[1] - ox) as i32,
        (xs[2] - ox) as i32,
    );
    let (y0, y1, y2) = (
        (ys[0] - oy) as i32,
        (ys[1] - oy) as i32,
        (ys[2] - oy) as i32,
    );
    [
        edge_row(x0, y0, x1, y1),
        edge_row(x1, y1, x2, y2),
        edge_row(x2, y2, x0, y0),
    ]
}

/// The edge from `(xa, ya)` to `(xb, yb)` (relative to the box's first centre)
/// at the first row's four centres, and its change per row.
#[inline(always)]
fn edge_row(xa: i32, ya: i32, xb: i32, yb: i32) -> ([i32; 4], i32) {
    let (dx, dy) = (xb - xa, yb - ya);
    // Left edges go down, bottom edges go right (as `triangle::Edge`).
    let tie_included = dy < 0 || (dy == 0 && dx > 0);
    // E(p) = dx * (py - ya) - dy * (px - xa), at the first centre.
    let c = dy * xa - dx * ya - (!tie_included) as i32;
    let a = -dy * ONE as i32;
    ([c, c + a, c + a + a, c + a + a + a], dx * ONE as i32)
}

/// Largest width and height (pixels) of a medium triangle's snapped bounding
/// box: one too large for [`fits`] but whose covered centres [`coverage_medium`]
/// still finds at once, for the per-pixel path (rows of a few pixels cost the
/// span loop more per row than their pixels).
pub const MEDIUM: i32 = 6;

/// Whether snapped bounding box `b` is at most [`MEDIUM`] x [`MEDIUM`] pixels.
#[inline]
pub(crate) fn fits_medium(b: &Rect) -> bool {
    b.x1 - b.x0 <= MEDIUM && b.y1 - b.y0 <= MEDIUM
}

/// [`coverage`] of a box that [`fits_medium`]: bit `8 j + i` for pixel
/// `(r.x0 + i, r.y0 + j)`. Every vertex lies less than `MEDIUM + 1` pixels from
/// the box's first pixel centre, so every edge value in the box is below 2^25
/// in magnitude and 32 bits hold them.
#[inline(always)]
pub(crate) fn coverage_medium(xs: &[i64; 3], ys: &[i64; 3], r: Rect) -> u64 {
    let rows = edge_rows(xs, ys, r);
    #[cfg(target_arch = "x86_64")]
    let outside = if std::arch::is_x86_feature_detected!("avx2") {
        // SAFETY: the CPU supports AVX2 (checked on this line), the only
        // requirement of a `#[target_feature(enable = "avx2")]` function.
        unsafe { outside_medium_avx2(&rows) }
    } else {
        outside_medium_portable(&rows)
    };
    #[cfg(not(target_arch = "x86_64"))]
    let outside = outside_medium_portable(&rows);
    let (w, h) = (r.x1 - r.x0, r.y1 - r.y0);
    let cols = (1u64 << w) - 1;
    let rows_in = if h >= 8 {
        u64::MAX
    } else {
        (1u64 << (8 * h)) - 1
    };
    !outside & (cols * 0x0101_0101_0101_0101) & rows_in
}

/// Bit `8 j + i` set where some edge function is negative at centre `(i, j)`
/// of an 8 x 8 box, from [`edge_rows`] (whose four first-row values step by
/// `row[1] - row[0]` from centre to centre).
#[cfg_attr(target_arch = "x86_64", allow(dead_code))]
#[inline(always)]
fn outside_medium_portable(rows: &[([i32; 4], i32); 3]) -> u64 {
    let mut bits = 0u64;
    for j in 0..8 {
        for i in 0..8 {
            let e = rows.map(|(row, dy)| row[0] + (row[1] - row[0]) * i + dy * j);
            bits |= (((e[0] | e[1] | e[2]) < 0) as u64) << (8 * j + i);
        }
    }
    bits
}

/// [`outside_medium_portable`] with AVX2: one row of eight centres per register.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2")]
#[inline]
fn outside_medium_avx2(rows: &[([i32; 4], i32); 3]) -> u64 {
    use std::arch::x86_64::*;
    let steps = _mm256_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7);
    // Edge `k` at the first row's eight centres, and its step per row.
    let first = |k: usize| {
        let (row, dy) = rows[k];
        let dx = _mm256_set1_epi32(row[1] - row[0]);
        (
            _mm256_add_epi32(_mm256_set1_epi32(row[0]), _mm256_mullo_epi32(steps, dx)),
            _mm256_set1_epi32(dy),
        )
    };
    let ((mut e0, d0), (mut e1, d1), (mut e2, d2)) = (first(0), first(1), first(2));
    let mut bits = 0u64;
    for j in 0..8 {
        let or = _mm256_or_si256(_mm256_or_si256(e0, e1), e2);
        bits |= (_mm256_movemask_ps(_mm256_castsi256_ps(or)) as u8 as u64) << (8 * j);
        e0 = _mm256_add_epi32(e0, d0);
        e1 = _mm256_add_epi32(e1, d1);
        e2 = _mm256_add_epi32(e2, d2);
    }
    bits
}

/// Bit `4 j + i` set where some edge function is negative at centre `(i, j)`.
#[cfg_attr(target_arch = "x86_64", allow(dead_code))]
#[inline(always)]
fn outside_portable(rows: &[([i32; 4], i32); 3]) -> u32 {
    let mut bits = 0u32;
    for j in 0..4 {
        for i in 0..4 {
            let e = rows.map(|(row, dy)| row[i] + dy * j as i32);
            // All three are >= 0 exactly when their bitwise or is.
            bits |= (((e[0] | e[1] | e[2]) < 0) as u32) << (4 * j + i);
        }
    }
    bits
}

/// [`outside_portable`] with SSE2 (part of every x86-64 CPU): one row of four
/// centres per register. Not a `#[target_feature]` function, which the
/// compiler would not always inline into its callers (a call per triangle).
#[cfg(target_arch = "x86_64")]
#[inline(always)]
fn outside_sse2(rows: &[([i32; 4], i32); 3]) -> u32 {
    use std::arch::x86_64::*;
    // SAFETY: SSE2 is part of every x86-64 CPU (the target's baseline), the
    // only requirement of these intrinsics.
    unsafe {
        let load = |k: usize| {
            let (row, dy) = rows[k];
            (
                _mm_set_epi32(row[3], row[2], row[1], row[0]),
                _mm_set1_epi32(dy),
            )
        };
        let ((mut e0, d0), (mut e1, d1), (mut e2, d2)) = (load(0), load(1), load(2));
        let mut or = [_mm_setzero_si128(); 4];
        for o in &mut or {
            *o = _mm_or_si128(_mm_or_si128(e0, e1), e2);
            e0 = _mm_add_epi32(e0, d0);
            e1 = _mm_add_epi32(e1, d1);
            e2 = _mm_add_epi32(e2, d2);
        }
        // Saturating packs keep the signs; one bit per centre, row-major.
        let lo = _mm_packs_epi32(or[0], or[1]);
        let hi = _mm_packs_epi32(or[2], or[3]);
        _mm_movemask_epi8(_mm_packs_epi16(lo, hi)) as u32
    }
}

/// The fragments of the covered centres `mask` ([`coverage`] of box `r`) in the
/// plain state `p`, each by [`super::span::Plain`]'s per-pixel path.
#[inline(always)]
pub(crate) fn fill<T: PixelTarget>(p: &Plain, fb: &mut T, r: Rect, mask: u32) {
    fill_bits::<T, 2>(p, fb, r, mask as u64)
}

/// [`fill`] of a medium box's centres `mask` ([`coverage_medium`] of box `r`).
#[inline(always)]
pub(crate) fn fill_medium<T: PixelTarget>(p: &Plain, fb: &mut T, r: Rect, mask: u64) {
    fill_bits::<T, 3>(p, fb, r, mask)
}

/// The pixels of `mask`, whose rows are `1 << ROW_BITS` bits apart.
#[inline(always)]
fn fill_bits<T: PixelTarget, const ROW_BITS: i32>(p: &Plain, fb: &mut T, r: Rect, mut mask: u64) {
    let (width, height) = (fb.width() as usize, fb.height());
    let depth = fb.depth_bits() > 0;
    let col = (1 << ROW_BITS) - 1;
    while mask != 0 {
        let l = mask.trailing_zeros() as i32;
        mask &= mask - 1;
        let (x, y) = (r.x0 + (l & col), r.y0 + (l >> ROW_BITS));
        let pyd = height - 1 - y;
        let idx = y as usize * width + x as usize;
        if depth && !p.depth_pass(pyd, x, fb.depth_mut(idx)) {
            continue;
        }
        p.write_color(pyd, x, fb.color_mut(idx));
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::raster::test_rng::Rng;
    use crate::raster::triangle::{snapped_bounds, Edge};

    /// Every centre of `r` tested with the 64-bit edge functions (written out
    /// independently of [`coverage`]): bit `(j << row_bits) + i` for pixel
    /// `(r.x0 + i, r.y0 + j)`.
    fn brute_force(xs: &[i64; 3], ys: &[i64; 3], r: Rect, row_bits: i32) -> u64 {
        let edges = [0, 1, 2].map(|k| {
            let n = (k + 1) % 3;
            Edge::new(xs[k], ys[k], xs[n], ys[n])
        });
        let mut bits = 0;
        for py in r.y0..r.y1 {
            for px in r.x0..r.x1 {
                let (cx, cy) = (px as i64 * 256 + 128, py as i64 * 256 + 128);
                if edges.iter().all(|e| e.at(cx, cy) >= 0) {
                    bits |= 1 << (((py - r.y0) << row_bits) + (px - r.x0));
                }
            }
        }
        bits
    }

    /// A random counter-clockwise triangle (snapped, 1/256 pixel) whose vertices
    /// lie up to one of `spreads` from a centre, with ties (vertices on pixel
    /// centres and corners, axis-aligned edges) and large coordinates now and
    /// then, if its snapped box passes `fits`: with the whole box, or (the
    /// bool) a part of it starting up to `shift` pixels in and up to `len`
    /// long, which may be empty.
    fn random_case(
        rng: &mut Rng,
        spreads: [i64; 4],
        fits: fn(&Rect) -> bool,
        shift: i64,
        len: i64,
    ) -> Option<([i64; 3], [i64; 3], Rect, bool)> {
        // Far from the origin now and then (large coordinates, negative ones).
        let far = [0i64, 1 << 12, -(1 << 27), 1 << 27][rng.int(0, 3) as usize];
        let (cx, cy) = (far + rng.int(-2000, 2000), far + rng.int(-2000, 2000));
        let spread = spreads[rng.int(0, 3) as usize];
        let mut xs = [0i64; 3];
        let mut ys = [0i64; 3];
        for k in 0..3 {
            xs[k] = cx + rng.int(-spread, spread);
            ys[k] = cy + rng.int(-spread, spread);
            match rng.int(0, 7) {
                // On pixel centres and pixel corners (ties), axis-aligned edges.
                0 => {
                    xs[k] = (xs[k] >> 8 << 8) + 128;
                    ys[k] = (ys[k] >> 8 << 8) + 128;
                }
                1 => ys[k] = (ys[k] >> 8 << 8) + 128,
                2 if k > 0 => xs[k] = xs[k - 1],
                3 if k > 0 => ys[k] = ys[k - 1],
                _ => {}
            }
        }
        let area = (xs[1] - xs[0]) * (ys[2] - ys[0]) - (xs[2] - xs[0]) * (ys[1] - ys[0]);
        if area == 0 {
            return None;
        }
        if area < 0 {
            xs.swap(1, 2);
            ys.swap(1, 2);
        }
        let b = snapped_bounds(&xs, &ys);
        if !fits(&b) {
            return None;
        }
        // The whole box, or a clipped part of it.
        if rng.int(0, 3) == 0 {
            let (x0, y0) = (
                b.x0 + rng.int(0, shift) as i32,
                b.y0 + rng.int(0, shift) as i32,
            );
            let r = Rect {
                x0,
                y0,
                x1: (x0 + rng.int(0, len) as i32).min(b.x1),
                y1: (y0 + rng.int(0, len) as i32).min(b.y1),
            };
            Some((xs, ys, r, true))
        } else {
            Some((xs, ys, b, false))
        }
    }

    #[test]
    fn coverage_matches_the_edge_functions_on_random_small_triangles() {
        let mut rng = Rng(0x2545_f491_4f6c_dd1d);
        let (mut cases, mut covered, mut clipped) = (0, 0, 0);
        for _ in 0..200_000 {
            let Some((xs, ys, r, part)) = random_case(&mut rng, [64, 256, 600, 1100], fits, 2, 3)
            else {
                continue;
            };
            clipped += part as u32;
            if r.is_empty() {
                continue;
            }
            cases += 1;
            let want = brute_force(&xs, &ys, r, 2) as u32;
            covered += (want != 0) as u32;
            assert_eq!(coverage(&xs, &ys, r), want, "{xs:?} {ys:?} box {r:?}");
        }
        assert!(
            cases > 50_000 && covered > 20_000 && clipped > 10_000,
            "{cases} {covered} {clipped}"
        );
    }

    #[test]
    fn medium_coverage_matches_the_edge_functions_with_and_without_avx2() {
        let mut rng = Rng(0x9e37_79b9_7f4a_7c15);
        let (mut cases, mut covered, mut clipped, mut wide) = (0, 0, 0, 0);
        for _ in 0..200_000 {
            let spreads = [300, 700, 1100, 1600];
            let Some((xs, ys, r, part)) = random_case(&mut rng, spreads, fits_medium, 3, 5) else {
                continue;
            };
            clipped += part as u32;
            if r.is_empty() {
                continue;
            }
            cases += 1;
            wide += (r.x1 - r.x0 > SIZE || r.y1 - r.y0 > SIZE) as u32;
            let want = brute_force(&xs, &ys, r, 3);
            covered += (want != 0) as u32;
            assert_eq!(
                coverage_medium(&xs, &ys, r),
                want,
                "{xs:?} {ys:?} box {r:?}"
            );
            // The portable loop alone (the AVX2 one above, where the CPU has it).
            let rows = edge_rows(&xs, &ys, r);
            let (w, h) = (r.x1 - r.x0, r.y1 - r.y0);
            let inside = (((1u64 << w) - 1) * 0x0101_0101_0101_0101) & ((1u64 << (8 * h)) - 1);
            assert_eq!(!outside_medium_portable(&rows) & inside, want);
        }
        assert!(
            cases > 50_000 && covered > 20_000 && clipped > 10_000 && wide > 20_000,
            "{cases} {covered} {clipped} {wide}"
        );
    }
}
