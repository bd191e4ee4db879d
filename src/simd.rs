//! Runtime choice of the CPU's vector width for the hottest loops.
//!
//! The hot loops are plain Rust written so the compiler vectorizes them. Built for the
//! x86-64 baseline they get SSE2 (4 lanes). A loop that pays for it has a second copy
//! compiled with `#[target_feature(enable = "avx2")]` (8 lanes), called when [`avx2`]
//! says the CPU has it. Both copies compute the same bytes: vector instructions are the
//! same IEEE operations, and Rust never fuses a multiply and an add by itself (FMA stays
//! off). Where llvmpipe fuses one (its planes, `fma(dady, y, fma(dadx, x, a0))`), the
//! baseline rounds once in f64 (`raster::line::fused_mul_add`) and a copy compiled with
//! `#[target_feature(enable = "fma")]` runs `f32::mul_add` as one instruction: the
//! same value. `SOFTGL_SIMD=0` (or [`force_baseline`]) runs the baseline copies, so tests can
//! compare the two.
//!
//! The triangle blocks' colour and depth arithmetic is written with `core::arch`
//! ([`avx2`]): the compiler left the 1/w divisions and the saturation scalar in the
//! AVX2 copy of the plain loop. A copy has to be small: an AVX2 copy of a whole
//! rasterizer, or a closure compiled inside a target-feature function, came out scalar.
//! (What each step measured: `bench/README.md`, "Tuning".)
//!
//! `unsafe`: calling a `#[target_feature]` function is unsafe, and sound once the CPU
//! was asked. That is the only `unsafe` allowed outside the C boundary and window-system
//! glue (DESIGN.md confines `unsafe` there, and its performance plan asks for
//! `core::arch` dispatch); each such call says `// SAFETY: simd::avx2()`.

use std::sync::atomic::{AtomicU8, Ordering};

const UNKNOWN: u8 = 0;
const BASELINE: u8 = 1;
const AVX2: u8 = 2;

static CHOICE: AtomicU8 = AtomicU8::new(UNKNOWN);

/// Whether the AVX2 copies run: the CPU has AVX2 and FMA (every AVX2 CPU made has both;
/// the copies use FMA where the baseline emulates one rounding) and neither
/// `SOFTGL_SIMD=0` nor [`force_baseline`] said otherwise.
#[inline]
pub fn avx2() -> bool {
    match CHOICE.load(Ordering::Relaxed) {
        UNKNOWN => {
            let choice = if detected() { AVX2 } else { BASELINE };
            CHOICE.store(choice, Ordering::Relaxed);
            choice == AVX2
        }
        choice => choice == AVX2,
    }
}

fn detected() -> bool {
    let allowed = std::env::var("SOFTGL_SIMD").map_or(true, |v| v.trim() != "0");
    #[cfg(target_arch = "x86_64")]
    {
        allowed
            && std::arch::is_x86_feature_detected!("avx2")
            && std::arch::is_x86_feature_detected!("fma")
    }
    #[cfg(not(target_arch = "x86_64"))]
    {
        let _ = allowed;
        false
    }
}

/// Runs the baseline copies from now on (`true`), or the best the CPU has (`false`).
/// For tests that compare the two; process-wide.
pub fn force_baseline(baseline: bool) {
    let choice = if !baseline && detected() {
        AVX2
    } else {
        BASELINE
    };
    CHOICE.store(choice, Ordering::Relaxed);
}

/// Asks the CPU to bring `slice[index]`'s cache line in (nothing when `index` is past
/// the end, or off x86-64). A hint only: it changes no value.
#[inline(always)]
pub fn prefetch<T>(slice: &[T], index: usize) {
    #[cfg(target_arch = "x86_64")]
    if let Some(item) = slice.get(index) {
        use std::arch::x86_64::{_mm_prefetch, _MM_HINT_T0};
        // SAFETY: SSE (baseline on x86-64) has PREFETCHT0, which reads nothing into
        // registers and never faults; the address is an element of `slice`.
        unsafe { _mm_prefetch::<_MM_HINT_T0>((item as *const T).cast()) }
    }
    #[cfg(not(target_arch = "x86_64"))]
    let _ = (slice, index);
}

/// AVX2 versions of the block loops' arithmetic, written with `core::arch` where the
/// compiler's own vectorization of the plain loops came out scalar (the reciprocal of
/// 1/w and the saturation of the colours in the triangle block: 8 `divss` a block).
/// Each is the same IEEE operations in the same order as the plain loop it replaces.
#[cfg(target_arch = "x86_64")]
pub mod avx2 {
    use std::arch::x86_64::*;

    /// Loads eight floats.
    ///
    /// # Safety
    /// The CPU has AVX2 (see [`super::avx2`]).
    #[inline]
    #[target_feature(enable = "avx2")]
    pub fn load(v: &[f32; 8]) -> __m256 {
        // SAFETY: `v` is eight readable floats; the load is unaligned.
        unsafe { _mm256_loadu_ps(v.as_ptr()) }
    }

    /// Stores eight floats.
    ///
    /// # Safety
    /// The CPU has AVX2 (see [`super::avx2`]).
    #[inline]
    #[target_feature(enable = "avx2")]
    pub fn store(v: __m256, out: &mut [f32; 8]) {
        // SAFETY: `out` is eight writable floats; the store is unaligned.
        unsafe { _mm256_storeu_ps(out.as_mut_ptr(), v) }
    }

    /// `a0 + dadx·cx + dady·cy` at eight x (a multiply and two adds in that order, as the
    /// scalar plane).
    ///
    /// # Safety
    /// The CPU has AVX2 (see [`super::avx2`]).
    #[inline]
    #[target_feature(enable = "avx2")]
    pub fn plane(a0: f32, dadx: f32, dady: f32, cx: __m256, cy: f32) -> __m256 {
        let partial = _mm256_add_ps(_mm256_set1_ps(a0), _mm256_mul_ps(_mm256_set1_ps(dadx), cx));
        _mm256_add_ps(partial, _mm256_set1_ps(dady * cy))
    }

    /// Loads eight integers.
    ///
    /// # Safety
    /// The CPU has AVX2 (see [`super::avx2`]).
    #[inline]
    #[target_feature(enable = "avx2")]
    pub fn load_u32(v: &[u32; 8]) -> __m256i {
        // SAFETY: `v` is eight readable integers; the load is unaligned.
        unsafe { _mm256_loadu_si256(v.as_ptr().cast()) }
    }

    /// Stores eight integers.
    ///
    /// # Safety
    /// The CPU has AVX2 (see [`super::avx2`]).
    #[inline]
    #[target_feature(enable = "avx2")]
    pub fn store_u32(v: __m256i, out: &mut [u32; 8]) {
        // SAFETY: `out` is eight writable integers; the store is unaligned.
        unsafe { _mm256_storeu_si256(out.as_mut_ptr().cast(), v) }
    }

    /// `round_half_even(x) as u32` for x in [0, 2^24), as the scalar
    /// `unorm_below_2_24`: below 2^23 the bits of x + 2^23 less those of 2^23, from
    /// 2^23 on the mantissa with its implicit bit.
    ///
    /// # Safety
    /// The CPU has AVX2 (see [`super::avx2`]).
    #[inline]
    #[target_feature(enable = "avx2")]
    pub fn unorm_below_2_24(x: __m256) -> __m256i {
        let two_23 = _mm256_set1_ps(8_388_608.0);
        let small = _mm256_sub_epi32(
            _mm256_castps_si256(_mm256_add_ps(x, two_23)),
            _mm256_castps_si256(two_23),
        );
        let large = _mm256_or_si256(
            _mm256_and_si256(_mm256_castps_si256(x), _mm256_set1_epi32(0x7F_FFFF)),
            _mm256_set1_epi32(0x80_0000),
        );
        let below = _mm256_castps_si256(_mm256_cmp_ps::<_CMP_LT_OQ>(x, two_23));
        _mm256_or_si256(
            _mm256_and_si256(below, small),
            _mm256_andnot_si256(below, large),
        )
    }

    /// The view-volume outcodes of eight clip positions (`ClipVertex::view_outcode`):
    /// bit p set where the distance to plane p — w + x, w − x, w + y, w − y, w + z,
    /// w − z — is not ≥ 0 (NaN is outside).
    ///
    /// # Safety
    /// The CPU has AVX2 (see [`super::avx2`]).
    #[inline]
    #[target_feature(enable = "avx2")]
    pub fn view_outcodes(x: &[f32; 8], y: &[f32; 8], z: &[f32; 8], w: &[f32; 8]) -> [u16; 8] {
        let (x, y, z, w) = (load(x), load(y), load(z), load(w));
        let distances = [
            _mm256_add_ps(w, x),
            _mm256_sub_ps(w, x),
            _mm256_add_ps(w, y),
            _mm256_sub_ps(w, y),
            _mm256_add_ps(w, z),
            _mm256_sub_ps(w, z),
        ];
        let mut code = _mm256_setzero_si256();
        for (plane, d) in distances.into_iter().enumerate() {
            let outside = _mm256_castps_si256(_mm256_cmp_ps::<_CMP_NGE_UQ>(d, _mm256_setzero_ps()));
            code = _mm256_or_si256(
                code,
                _mm256_and_si256(outside, _mm256_set1_epi32(1 << plane)),
            );
        }
        let mut lanes = [0u32; 8];
        store_u32(code, &mut lanes);
        lanes.map(|c| c as u16)
    }

    /// `x` limited to [0, 1], NaN to 0: `min(x, 1)` then 0 unless `x > 0` (the scalar
    /// `saturate`'s two selects).
    ///
    /// # Safety
    /// The CPU has AVX2 (see [`super::avx2`]).
    #[inline]
    #[target_feature(enable = "avx2")]
    pub fn saturate(x: __m256) -> __m256 {
        let below_one = _mm256_min_ps(x, _mm256_set1_ps(1.0));
        let positive = _mm256_cmp_ps::<_CMP_GT_OQ>(x, _mm256_setzero_ps());
        _mm256_and_ps(below_one, positive)
    }
}
