//! A row of eight fragments' colour writes at once, in AVX2's lanes: for the blocks
//! that compute their colours in lanes (`raster::triangle`'s textured blocks). The
//! conversion to 8 bits is `to_unorm8`'s (c·(255/256) + 2^15, two roundings, NaN to 0),
//! the over operator `over8_sse2`'s 8-bit arithmetic, and the colour mask the same merge,
//! so each pixel gets the bytes [`FragmentOps::write_color`] gives it.

#![cfg(target_arch = "x86_64")]

use super::FragmentOps;
use crate::simd::avx2::saturate;
use std::arch::x86_64::*;

/// Writes the colours `color` (r, g, b, a lanes) of the lanes of `pass` (all bits set
/// or none) into `pixels` through `ops`' blending and colour mask; false (nothing
/// written) when `ops` takes what the lanes do not do: a logic op, or blending other
/// than the over operator.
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
) -> bool {
    let over = match &ops.blend {
        _ if ops.logic_op.is_some() => return false,
        None => false,
        Some(blend) if blend.is_over() => true,
        Some(_) => return false,
    };
    let byte = _mm256_set1_epi32(0xFF);
    let src = color.map(|c| {
        let scaled = _mm256_mul_ps(saturate(c), _mm256_set1_ps(255.0 / 256.0));
        _mm256_and_si256(
            _mm256_castps_si256(_mm256_add_ps(scaled, _mm256_set1_ps(32768.0))),
            byte,
        )
    });
    // SAFETY: `pixels` is eight readable 4-byte pixels; the load is unaligned.
    let old = unsafe { _mm256_loadu_si256(pixels.as_ptr().cast()) };
    let channels = if over {
        let alpha = src[3];
        let keep = _mm256_sub_epi32(byte, alpha);
        let mut blended = [_mm256_setzero_si256(); 4];
        for (k, out) in blended.iter_mut().enumerate() {
            let dst = _mm256_and_si256(
                _mm256_srlv_epi32(old, _mm256_set1_epi32(8 * k as i32)),
                byte,
            );
            let sum = _mm256_add_epi32(unorm8_mul(src[k], alpha), unorm8_mul(dst, keep));
            *out = _mm256_min_epi32(sum, byte);
        }
        blended
    } else {
        src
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
    true
}

/// The unorm8 product of 8-bit lanes: `t = a·b + 128`, `(t + (t >> 8)) >> 8` (t ≤ 65153,
/// so the 16-bit multiply of the low halves is exact).
#[target_feature(enable = "avx2")]
#[inline]
fn unorm8_mul(a: __m256i, b: __m256i) -> __m256i {
    let t = _mm256_add_epi32(_mm256_mullo_epi16(a, b), _mm256_set1_epi32(128));
    _mm256_srli_epi32::<8>(_mm256_add_epi32(t, _mm256_srli_epi32::<8>(t)))
}
