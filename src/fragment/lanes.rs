//! A row of eight fragments' colour writes at once, in AVX2's lanes: for the blocks
//! that compute their colours in lanes (`raster::triangle`'s lane blocks). The
//! conversion to 8 bits is `to_unorm8`'s (c·(255/256) + 2^15, two roundings, NaN to 0),
//! blending is [`Blend::apply_in`]'s 8-bit arithmetic (the unorm8 multiply, saturating
//! sums and differences) for every factor and equation, and the colour mask the same
//! merge, so each pixel gets the bytes [`FragmentOps::write_color`] gives it.

#![cfg(target_arch = "x86_64")]

use super::blend::Blend;
use super::{to_unorm8, CompareFunc, FragmentOps};
use crate::enums::*;
use crate::simd::avx2::saturate;
use crate::types::GLenum;
use std::arch::x86_64::*;

/// Writes the colours `color` (r, g, b, a lanes) of the lanes of `pass` (all bits set
/// or none) into `pixels` through `ops`' blending and colour mask. `ops` has no logic
/// op (the lanes do not do those).
///
/// # Safety
/// The CPU has AVX2 (`simd::avx2()`).
#[target_feature(enable = "avx2")]
#[allow(unsafe_code)] // loads and stores the pixels through pointers
pub fn write_colors(
    ops: &FragmentOps,
    pixels: &mut [[u8; 4]; 8],
    color: [__m256; 4],
    pass: __m256i,
) {
    debug_assert!(ops.logic_op.is_none(), "the lanes do no logic op");
    let src = color.map(|c| unorm8(c));
    // SAFETY: `pixels` is eight readable 4-byte pixels; the load is unaligned.
    let old = unsafe { _mm256_loadu_si256(pixels.as_ptr().cast()) };
    let channels = match &ops.blend {
        None => src,
        Some(blend) => {
            let byte = _mm256_set1_epi32(0xFF);
            let dst = [0, 8, 16, 24].map(|shift| {
                _mm256_and_si256(_mm256_srlv_epi32(old, _mm256_set1_epi32(shift)), byte)
            });
            blend_lanes(blend, &src, &dst)
        }
    };
    let packed = _mm256_or_si256(
        _mm256_or_si256(channels[0], _mm256_slli_epi32::<8>(channels[1])),
        _mm256_or_si256(
            _mm256_slli_epi32::<16>(channels[2]),
            _mm256_slli_epi32::<24>(channels[3]),
        ),
    );
    let kept = u32::from_le_bytes(ops.color_mask.map(|m| if m { 0 } else { 0xFF })) as i32;
    let write = _mm256_andnot_si256(_mm256_set1_epi32(kept), pass);
    let merged = _mm256_or_si256(
        _mm256_and_si256(packed, write),
        _mm256_andnot_si256(write, old),
    );
    // SAFETY: `pixels` is eight writable 4-byte pixels; the store is unaligned.
    unsafe { _mm256_storeu_si256(pixels.as_mut_ptr().cast(), merged) };
}

/// [`CompareFunc::passes`]`(a, b)` in lanes, all bits set where it passes: Rust's float
/// comparisons (NaN fails but for GL_NOTEQUAL).
///
/// # Safety
/// The CPU has AVX2 (`simd::avx2()`).
#[target_feature(enable = "avx2")]
#[inline]
pub fn passes(func: CompareFunc, a: __m256, b: __m256) -> __m256 {
    match func {
        CompareFunc::Never => _mm256_setzero_ps(),
        CompareFunc::Less => _mm256_cmp_ps::<_CMP_LT_OQ>(a, b),
        CompareFunc::Equal => _mm256_cmp_ps::<_CMP_EQ_OQ>(a, b),
        CompareFunc::LessOrEqual => _mm256_cmp_ps::<_CMP_LE_OQ>(a, b),
        CompareFunc::Greater => _mm256_cmp_ps::<_CMP_GT_OQ>(a, b),
        CompareFunc::NotEqual => _mm256_cmp_ps::<_CMP_NEQ_UQ>(a, b),
        CompareFunc::GreaterOrEqual => _mm256_cmp_ps::<_CMP_GE_OQ>(a, b),
        CompareFunc::Always => _mm256_castsi256_ps(_mm256_set1_epi32(-1)),
    }
}

/// `to_unorm8` in lanes: c·(255/256) + 2^15 of the saturated c, its low byte.
#[target_feature(enable = "avx2")]
#[inline]
fn unorm8(c: __m256) -> __m256i {
    let scaled = _mm256_mul_ps(saturate(c), _mm256_set1_ps(255.0 / 256.0));
    let magic = _mm256_castps_si256(_mm256_add_ps(scaled, _mm256_set1_ps(32768.0)));
    _mm256_and_si256(magic, _mm256_set1_epi32(0xFF))
}

/// [`Blend::apply_in`] for 8 bits in lanes: channels `src` and `dst` (0–255 in i32
/// lanes) blended by `blend`'s factors and equations.
#[target_feature(enable = "avx2")]
#[inline]
fn blend_lanes(blend: &Blend, src: &[__m256i; 4], dst: &[__m256i; 4]) -> [__m256i; 4] {
    let one = _mm256_set1_epi32(0xFF);
    let constant = blend
        .constant
        .map(|c| _mm256_set1_epi32(i32::from(to_unorm8(c))));
    let inverse = |x: __m256i| _mm256_sub_epi32(one, x);
    let factor = |factor: GLenum, channel: usize| match factor {
        GL_ZERO => _mm256_setzero_si256(),
        GL_ONE => one,
        GL_SRC_COLOR => src[channel],
        GL_ONE_MINUS_SRC_COLOR => inverse(src[channel]),
        GL_DST_COLOR => dst[channel],
        GL_ONE_MINUS_DST_COLOR => inverse(dst[channel]),
        GL_SRC_ALPHA => src[3],
        GL_ONE_MINUS_SRC_ALPHA => inverse(src[3]),
        GL_DST_ALPHA => dst[3],
        GL_ONE_MINUS_DST_ALPHA => inverse(dst[3]),
        GL_CONSTANT_COLOR => constant[channel],
        GL_ONE_MINUS_CONSTANT_COLOR => inverse(constant[channel]),
        GL_CONSTANT_ALPHA => constant[3],
        GL_ONE_MINUS_CONSTANT_ALPHA => inverse(constant[3]),
        // GL_SRC_ALPHA_SATURATE: min(As, 1 - Ad) for RGB, 1 for alpha.
        _ if channel == 3 => one,
        _ => _mm256_min_epi32(src[3], inverse(dst[3])),
    };
    let mut out = [_mm256_setzero_si256(); 4];
    for (i, out) in out.iter_mut().enumerate() {
        let (sf, df, equation) = if i == 3 {
            (blend.src_alpha, blend.dst_alpha, blend.equation_alpha)
        } else {
            (blend.src_rgb, blend.dst_rgb, blend.equation_rgb)
        };
        let (s, d) = (src[i], dst[i]);
        *out = match equation {
            GL_MIN => _mm256_min_epi32(s, d),
            GL_MAX => _mm256_max_epi32(s, d),
            _ => {
                let a = unorm8_mul(s, factor(sf, i));
                let b = unorm8_mul(d, factor(df, i));
                let zero = _mm256_setzero_si256();
                match equation {
                    GL_FUNC_SUBTRACT => _mm256_max_epi32(_mm256_sub_epi32(a, b), zero),
                    GL_FUNC_REVERSE_SUBTRACT => _mm256_max_epi32(_mm256_sub_epi32(b, a), zero),
                    _ => _mm256_min_epi32(_mm256_add_epi32(a, b), one),
                }
            }
        };
    }
    out
}

/// The unorm8 product of 8-bit lanes: `t = a·b + 128`, `(t + (t >> 8)) >> 8` (t ≤ 65153,
/// so the 16-bit multiply of the low halves is exact).
#[target_feature(enable = "avx2")]
#[inline]
fn unorm8_mul(a: __m256i, b: __m256i) -> __m256i {
    let t = _mm256_add_epi32(_mm256_mullo_epi16(a, b), _mm256_set1_epi32(128));
    _mm256_srli_epi32::<8>(_mm256_add_epi32(t, _mm256_srli_epi32::<8>(t)))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::simd::avx2::{load, load_u32};

    #[test]
    #[allow(unsafe_code)] // calls the AVX2 code once its run-time check passed
    fn lanes_write_what_write_color_writes() {
        if !crate::simd::avx2() {
            return;
        }
        let factors = [
            GL_ZERO,
            GL_ONE,
            GL_SRC_COLOR,
            GL_ONE_MINUS_SRC_COLOR,
            GL_DST_COLOR,
            GL_ONE_MINUS_DST_COLOR,
            GL_SRC_ALPHA,
            GL_ONE_MINUS_SRC_ALPHA,
            GL_DST_ALPHA,
            GL_ONE_MINUS_DST_ALPHA,
            GL_CONSTANT_COLOR,
            GL_ONE_MINUS_CONSTANT_COLOR,
            GL_CONSTANT_ALPHA,
            GL_ONE_MINUS_CONSTANT_ALPHA,
            GL_SRC_ALPHA_SATURATE,
        ];
        let equations = [
            GL_FUNC_ADD,
            GL_FUNC_SUBTRACT,
            GL_FUNC_REVERSE_SUBTRACT,
            GL_MIN,
            GL_MAX,
        ];
        let mut seed = 5u32;
        let mut next = || {
            seed = seed.wrapping_mul(1_664_525).wrapping_add(1_013_904_223);
            seed
        };
        let mut checked = 0;
        for (k, &src) in factors.iter().enumerate() {
            for (j, &dst) in factors.iter().enumerate() {
                let blend = Blend {
                    src_rgb: src,
                    dst_rgb: dst,
                    src_alpha: factors[(k + 3) % factors.len()],
                    dst_alpha: factors[(j + 5) % factors.len()],
                    equation_rgb: equations[(k + j) % equations.len()],
                    equation_alpha: equations[(k * j) % equations.len()],
                    constant: [0.2, 0.7, 1.5, 0.4],
                };
                for blended in [Some(blend), None] {
                    let color_mask = [0, 1, 2, 3].map(|c| (next() >> (8 + c)) & 3 != 0);
                    let ops = FragmentOps {
                        stencil: None,
                        depth_test: None,
                        depth_write: false,
                        color_mask,
                        alpha_test: None,
                        blend: blended,
                        logic_op: None,
                        count: false,
                        multisample: None,
                    };
                    let special = [f32::NAN, -0.5, 1.5, 0.3, 0.5, 1.0, 0.0, f32::INFINITY];
                    let mut channels = [[0.0f32; 8]; 4];
                    for (l, lane) in (0..8).zip(special) {
                        for channel in &mut channels {
                            channel[l] = if next() % 3 == 0 {
                                lane
                            } else {
                                (next() >> 8) as f32 / (1 << 24) as f32
                            };
                        }
                    }
                    let pixels: [[u8; 4]; 8] = std::array::from_fn(|_| next().to_le_bytes());
                    let pass: [u32; 8] =
                        std::array::from_fn(|_| if next() % 4 != 0 { !0 } else { 0 });
                    let mut written = pixels;
                    // SAFETY: simd::avx2() found AVX2 on this CPU.
                    unsafe {
                        let color = channels.map(|c| load(&c));
                        write_colors(&ops, &mut written, color, load_u32(&pass));
                    }
                    for l in 0..8 {
                        let c = [0, 1, 2, 3].map(|k| channels[k][l]);
                        let mut expected = pixels[l];
                        if pass[l] != 0 {
                            let value = match &ops.blend {
                                Some(b) => b.apply(&c, pixels[l]),
                                None => c.map(to_unorm8),
                            };
                            for k in 0..4 {
                                if color_mask[k] {
                                    expected[k] = value[k];
                                }
                            }
                        }
                        assert_eq!(
                            written[l], expected,
                            "{blended:?} {c:?} over {:?}",
                            pixels[l]
                        );
                        checked += 1;
                    }
                }
            }
        }
        assert_eq!(checked, 15 * 15 * 2 * 8);
    }
}
