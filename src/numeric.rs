//! Rounding the pipeline shares. `f32::round_ties_even` is a libm call (`rintf`) unless
//! the build targets SSE4.1, and it showed up at 2% of a triangle-heavy frame; adding
//! and subtracting 1.5·2^52 in f64 rounds to nearest-even in two instructions.
//! Also the lighting's `powf`: libm's was a tenth of the lit tiny-triangle bench, one call
//! per lane, where this one runs on vector registers.
//! And the order-preserving integer keys float depth buffers store (`FLOAT_DEPTH`), which
//! the framebuffer, the textures and pixel transfer share.

/// 1.5·2^52: adding it pushes every fraction bit of an f64 below 2^51 out of the mantissa.
pub(crate) const MAGIC: f64 = 6_755_399_441_055_744.0;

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

/// Converts a colour component in [0,1] to 8 bits as llvmpipe does (gallium's
/// `float_to_ubyte` and `lp_build_clamped_float_to_unsigned_norm`): c·(255/256) is added
/// to 2^15 in f32, so the float addition rounds c·255 to nearest-even at 1/256 steps and
/// the low mantissa byte is the result. Measured: 0.3 clears to 76 on Mesa, not 77.
#[inline]
pub fn to_unorm8(c: f32) -> u8 {
    if c.is_nan() || c <= 0.0 {
        0
    } else if c >= 1.0 {
        255
    } else {
        ((c * (255.0 / 256.0) + 32768.0).to_bits() & 0xFF) as u8
    }
}

/// `x` rounded to the nearest integer, ties to even, as an i64: [`round_half_even`]
/// then `as i64`, for |x| < 2^51, without a branch or a conversion instruction (the
/// integer is the low mantissa bits of x + 1.5·2^52), so it vectorizes.
#[inline(always)]
pub fn round_half_even_i64(x: f64) -> i64 {
    ((x + MAGIC).to_bits() as i64).wrapping_sub(MAGIC.to_bits() as i64)
}

/// `x^y` for lighting (spot and specular exponents): correctly rounded but for about one
/// result in 10^4 (a last-bit tie after the f64 steps), where libm's powf is off by up
/// to 0.82 ulp. It is computed in f64 with plain operations (no libm, no FMA), so the
/// scalar and the vector copies ([`powf_lanes`]) give the same bits on any CPU. x must
/// be positive and normal and y finite; anything else goes to libm.
#[inline]
pub fn powf(x: f32, y: f32) -> f32 {
    if pow_is_special(x, y) {
        x.powf(y)
    } else {
        pow_core(x, y)
    }
}

/// [`powf`] of each lane where `mask`, else 0: the arithmetic runs on all lanes at once
/// (the compiler vectorizes it in the SIMD copies of its callers), libm only for
/// special lanes.
#[inline(always)]
pub fn powf_lanes<const N: usize>(mask: &[bool; N], x: &[f32; N], y: &[f32; N]) -> [f32; N] {
    let mut out = [0.0; N];
    let mut special = false;
    for l in 0..N {
        let p = pow_core(x[l], y[l]);
        out[l] = if mask[l] { p } else { 0.0 };
        special |= mask[l] & pow_is_special(x[l], y[l]);
    }
    if special {
        fix_special_lanes(mask, x, y, &mut out);
    }
    out
}

/// libm's powf for the masked lanes [`pow_core`] does not cover.
#[cold]
#[inline(never)]
fn fix_special_lanes<const N: usize>(
    mask: &[bool; N],
    x: &[f32; N],
    y: &[f32; N],
    out: &mut [f32; N],
) {
    for l in 0..N {
        if mask[l] && pow_is_special(x[l], y[l]) {
            out[l] = x[l].powf(y[l]);
        }
    }
}

/// Inputs [`pow_core`] does not handle: x zero, negative, subnormal, infinite or NaN;
/// y infinite or NaN.
#[inline(always)]
fn pow_is_special(x: f32, y: f32) -> bool {
    !((f32::MIN_POSITIVE..f32::INFINITY).contains(&x) && y.is_finite())
}

/// x^y = 2^(y·log2 x) for positive normal x and finite y, in f64. log2 x = e + log2 m
/// with x = m·2^e, m in [√½, √2), and log2 m = 2·log2(e)·atanh(s), s = (m−1)/(m+1),
/// |s| ≤ 0.172, summed to s^15 (relative error < 10^-13). 2^t = 2^k·2^f with
/// k = round(t), |f| ≤ ½, the exponential series summed to f^11 (< 10^-14). |t| is
/// clamped at 200, where f32 has long overflowed or underflowed. Branch-free, so it
/// vectorizes; the series are evaluated in Estrin's order (short dependency chains: in
/// Horner's order the vector copy was no faster than libm).
#[inline(always)]
fn pow_core(x: f32, y: f32) -> f32 {
    const SQRT_HALF_BITS: u32 = 0x3f35_04f3;
    let bits = x.to_bits();
    let e = (bits.wrapping_sub(SQRT_HALF_BITS) as i32) >> 23;
    let m = f64::from(f32::from_bits(bits.wrapping_sub((e as u32) << 23)));
    let s = (m - 1.0) / (m + 1.0);
    let z = s * s;
    let c = &LOG2_ATANH;
    let (z2, z4) = (z * z, (z * z) * (z * z));
    let low = (c[0] + c[1] * z) + (c[2] + c[3] * z) * z2;
    let high = (c[4] + c[5] * z) + (c[6] + c[7] * z) * z2;
    let log2x = f64::from(e) + s * (low + high * z4);
    let t = (f64::from(y) * log2x).clamp(-200.0, 200.0);
    let shifted = t + MAGIC;
    let f = t - (shifted - MAGIC);
    let d = &EXP2_SERIES;
    let (f2, f4) = (f * f, (f * f) * (f * f));
    let f8 = f4 * f4;
    let q0 = (d[0] + d[1] * f) + (d[2] + d[3] * f) * f2;
    let q1 = (d[4] + d[5] * f) + (d[6] + d[7] * f) * f2;
    let q2 = (d[8] + d[9] * f) + (d[10] + d[11] * f) * f2;
    let exp2f = (q0 + q1 * f4) + q2 * f8;
    // 2^k from k's two's complement in the low mantissa bits of `shifted`.
    let scale = f64::from_bits(shifted.to_bits().wrapping_add(1023) << 52);
    (exp2f * scale) as f32
}

/// 2·log2(e)/(2i+1): log2 m = s·Σ LOG2_ATANH[i]·s^(2i).
const LOG2_ATANH: [f64; 8] = {
    let mut c = [0.0; 8];
    let mut i = 0;
    while i < 8 {
        c[i] = 2.0 * std::f64::consts::LOG2_E / (2 * i + 1) as f64;
        i += 1;
    }
    c
};

/// (ln 2)^i / i!: 2^f = Σ EXP2_SERIES[i]·f^i.
const EXP2_SERIES: [f64; 12] = {
    let mut c = [0.0; 12];
    let mut term = 1.0;
    let mut i = 0;
    while i < 12 {
        c[i] = term;
        term = term * std::f64::consts::LN_2 / (i + 1) as f64;
        i += 1;
    }
    c
};

/// The `bits` of a depth buffer (and a depth texture's depth bits) of 32-bit floats
/// (ARB_depth_buffer_float's GL_DEPTH_COMPONENT32F and GL_DEPTH32F_STENCIL8, gallium's
/// Z32_FLOAT and Z32_FLOAT_S8X24_UINT). Its values are [`float_depth_key`]s: integers
/// that order as the floats do, so the depth test compares integers as for every other
/// depth buffer. It has 32 bits to the size queries (`framebuffer::depth_size`).
pub const FLOAT_DEPTH: u32 = 33;

/// A float depth as stored in a [`FLOAT_DEPTH`] buffer: its bits with the sign bit set
/// when positive, all bits flipped when negative, so unsigned order is the float order
/// (-0.0 is +0.0; NaN is stored as 0.0).
#[inline]
pub fn float_depth_key(z: f32) -> u32 {
    let bits = if z.is_nan() { 0 } else { (z + 0.0).to_bits() };
    if bits & 0x8000_0000 != 0 {
        !bits
    } else {
        bits | 0x8000_0000
    }
}

/// The float a [`float_depth_key`] stores.
#[inline]
pub fn float_depth(key: u32) -> f32 {
    f32::from_bits(if key & 0x8000_0000 != 0 {
        key & 0x7FFF_FFFF
    } else {
        !key
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Within one ulp of libm everywhere lighting calls it, and mostly equal; exact
    /// at the special points; the lane copy equal to the scalar one.
    #[test]
    fn powf_is_within_an_ulp_of_libm() {
        let mut seed = 0x1234_5678u32;
        let mut next = || {
            seed = seed.wrapping_mul(1_664_525).wrapping_add(1_013_904_223);
            f32::from_bits(0x3f80_0000 | (seed >> 9)) - 1.0
        };
        let mut differing = 0;
        let n = 200_000;
        for i in 0..n {
            let x = if i % 2 == 0 {
                next()
            } else {
                next() * 1e-3 + 1e-30
            };
            let y = next() * 128.0;
            let (ours, libm) = (powf(x, y), x.powf(y));
            let ulps = (ours.to_bits() as i64 - libm.to_bits() as i64).abs();
            assert!(ulps <= 1, "powf({x}, {y}) = {ours}, libm {libm}");
            differing += usize::from(ulps != 0);
            let lanes = powf_lanes(&[true; 8], &[x; 8], &[y; 8]);
            assert_eq!(lanes.map(f32::to_bits), [ours.to_bits(); 8]);
        }
        assert!(differing < n / 100, "{differing} of {n} differ from libm");
        for (x, y) in [
            (1.0, 30.0),
            (0.5, 2.0),
            (2.0, 10.0),
            (0.25, 0.5),
            (3.0, 0.0),
        ] {
            assert_eq!(powf(x, y), x.powf(y), "{x}^{y}");
        }
        for (x, y) in [
            (0.0, 2.0),
            (0.0, 0.0),
            (-1.0, 2.0),
            (f32::NAN, 1.0),
            (1e-40, 1.0),
        ] {
            assert_eq!(powf(x, y).to_bits(), x.powf(y).to_bits(), "{x}^{y}");
        }
        assert_eq!(
            powf_lanes(&[false, true], &[0.5, 0.0], &[2.0, 3.0]),
            [0.0, 0.0]
        );
        assert_eq!(powf(1e-30, 100.0), 0.0);
        assert_eq!(powf(1.5, 300.0), f32::INFINITY);
    }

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
        for x in [
            0.5,
            1.5,
            -0.5,
            -1.5,
            -2.5,
            3.25,
            -7.75,
            1e12 + 0.5,
            -1e12 - 0.5,
            0.0,
            -0.0,
        ] {
            assert_eq!(round_half_even_i64(x), round_half_even(x) as i64, "{x}");
        }
        assert_eq!(round_half_even(1e300), 1e300);
    }
}
