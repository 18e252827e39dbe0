//! Round-to-nearest-even conversions without a libm call.
//!
//! `f32::round_ties_even` compiles to a call to `rintf` on baseline x86-64 (no
//! SSE4.1 `roundss`), and the rasterizer rounds several times per pixel. Adding
//! 1.5 * 2^k moves the value into a binade where the spacing of floats is 1, so
//! the hardware's default rounding (to nearest, ties to even) does the work and
//! the integer can be read from the mantissa bits. Results are identical to
//! `round_ties_even` over the documented ranges (tests below).

/// Rounds `x` (|x| < 2^51) to the nearest integer, ties to even.
#[inline(always)]
pub fn round_even_f64(x: f64) -> i64 {
    const MAGIC: f64 = 6_755_399_441_055_744.0; // 1.5 * 2^52
    ((x + MAGIC).to_bits() & 0x000F_FFFF_FFFF_FFFF) as i64 - (1i64 << 51)
}

/// Rounds `x` in [0, 2^22) to the nearest integer, ties to even.
#[inline(always)]
pub fn round_even_small(x: f32) -> u32 {
    const MAGIC: f32 = 12_582_912.0; // 1.5 * 2^23
    ((x + MAGIC).to_bits() & 0x007F_FFFF) - (1 << 22)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn matches_round_ties_even() {
        for i in -4000..4000 {
            let x = i as f64 * 0.25 + 0.001 * (i % 7) as f64;
            assert_eq!(round_even_f64(x), x.round_ties_even() as i64, "{x}");
        }
        for i in 0..20000 {
            let x = i as f32 * 0.0625;
            assert_eq!(round_even_small(x), x.round_ties_even() as u32, "{x}");
        }
        assert_eq!(round_even_f64(-2.5), -2);
        assert_eq!(round_even_f64(3.5), 4);
        assert_eq!(round_even_small(127.5), 128);
        assert_eq!(round_even_small(76.5), 76);
    }
}
