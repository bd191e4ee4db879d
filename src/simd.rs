//! Runtime choice of the CPU's vector width for the hottest loops.
//!
//! The hot loops are plain Rust written so the compiler vectorizes them. Built for the
//! x86-64 baseline they get SSE2 (4 lanes). A loop that pays for it has a second copy
//! compiled with `#[target_feature(enable = "avx2")]` (8 lanes), called when [`avx2`]
//! says the CPU has it. Both copies compute the same bytes: vector instructions are the
//! same IEEE operations, and Rust never fuses a multiply and an add by itself (FMA stays
//! off). `SOFTGL_SIMD=0` (or [`force_baseline`]) runs the baseline copies, so tests can
//! compare the two.
//!
//! Measured (callgrind, 1 thread, 1024×768): triangle blocks, fill bench, 3 frames:
//! 1.89 G instructions on SSE2, 1.36 G with the AVX2 copy of the per-row block loop;
//! lighting 8 vertices at a time (`LightSetup::shade_lanes`), tiny bench, 2 frames:
//! 1.94 G with the SSE2 copy, 1.79 G with the AVX2 one. (A copy has to be small: an
//! AVX2 copy of the whole `rasterize`, or a closure compiled inside a target-feature
//! function, came out scalar — 3.07 G.)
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

/// Whether the AVX2 copies run: the CPU has AVX2 and neither `SOFTGL_SIMD=0` nor
/// [`force_baseline`] said otherwise.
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
        allowed && std::arch::is_x86_feature_detected!("avx2")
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
