//! Rounding the pipeline shares. `f32::round_ties_even` is a libm call (`rintf`) unless
//! the build targets SSE4.1, and it showed up at 2% of a triangle-heavy frame; adding
//! and subtracting 1.5·2^52 in f64 rounds to nearest-even in two instructions.

/// 1.5·2^52: adding it pushes every fraction bit of an f64 below 2^51 out of the mantissa.
const MAGIC: f64 = 6_755_399_441_055_744.0;

/// `x` rounded to the nearest integer, ties to even, for |x| < 2^51 (larger values are
/// already integers or saturate in the caller's cast). NaN stays NaN.
#[inline]
pub fn round_half_even(x: f64) -> f64 {
    if x.abs() < 2_251_799_813_685_248.0 {
        (x + MAGIC) - MAGIC
    } else {
        x
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn matches_std() {
        for x in [
            0.5,
            1.5,
            2.5,
            -0.5,
            -1.5,
            76.5,
            1e15 + 0.5,
            3.3,
            -7.7,
            8388607.5,
        ] {
            assert_eq!(round_half_even(x), x.round_ties_even(), "{x}");
        }
        assert!(round_half_even(f64::NAN).is_nan());
        assert_eq!(round_half_even(1e300), 1e300);
    }
}
