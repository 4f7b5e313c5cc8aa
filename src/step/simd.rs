//! The vector extensions the hot loops are compiled for, chosen when the program runs.
//!
//! The release binary targets baseline x86-64 (SSE2), so that it runs on any node of a
//! cluster; the contact, bond and integration loops are compiled a second time for AVX2 + FMA
//! and that copy runs where the CPU has them. The numbers are the same to the bit: Rust
//! never contracts a multiply and an add into a fused one on its own (no `mul_add` is
//! written in these loops) and never reorders a floating-point sum, so the wider
//! instructions compute the same IEEE operations in the same order; what they save is
//! the register copies of two-operand SSE code. `SHEARBOX_SIMD=baseline` in the
//! environment, or `set_wide(false)`, runs the baseline copy (`shearbox bench` measures
//! both side by side).

use std::sync::atomic::{AtomicU8, Ordering};

const UNKNOWN: u8 = 0;
const BASELINE: u8 = 1;
const WIDE: u8 = 2;

static MODE: AtomicU8 = AtomicU8::new(UNKNOWN);

/// Whether the CPU has what the wide copies need.
pub fn available() -> bool {
    #[cfg(target_arch = "x86_64")]
    {
        std::arch::is_x86_feature_detected!("avx2") && std::arch::is_x86_feature_detected!("fma")
    }
    #[cfg(not(target_arch = "x86_64"))]
    {
        false
    }
}

/// Whether the hot loops run their AVX2 + FMA copies.
#[inline]
pub fn wide() -> bool {
    match MODE.load(Ordering::Relaxed) {
        WIDE => true,
        BASELINE => false,
        _ => {
            let baseline = std::env::var("SHEARBOX_SIMD").is_ok_and(|v| v == "baseline");
            let wide = available() && !baseline;
            MODE.store(if wide { WIDE } else { BASELINE }, Ordering::Relaxed);
            wide
        }
    }
}

/// Chooses the copies (the wide ones only where the CPU has them); returns the choice.
pub fn set_wide(enabled: bool) -> bool {
    let wide = enabled && available();
    MODE.store(if wide { WIDE } else { BASELINE }, Ordering::Relaxed);
    wide
}

/// What the hot loops run on, for reports.
pub fn describe() -> &'static str {
    if wide() {
        "AVX2 + FMA"
    } else {
        "baseline x86-64 (SSE2)"
    }
}

/// Defines a hot loop once and compiles it twice: `fn NAME(args) -> T { body }` becomes a
/// function that runs the body's AVX2 + FMA copy where `wide()` says so and its baseline
/// copy elsewhere. The body is inlined into both copies, with what it calls that is
/// inlined too.
macro_rules! hot_loop {
    ($(#[$attr:meta])* fn $name:ident($($arg:ident: $ty:ty),* $(,)?) -> $ret:ty $body:block) => {
        $(#[$attr])*
        #[inline]
        fn $name($($arg: $ty),*) -> $ret {
            #[inline(always)]
            fn body($($arg: $ty),*) -> $ret $body
            #[cfg(target_arch = "x86_64")]
            #[target_feature(enable = "avx2,fma")]
            fn wide($($arg: $ty),*) -> $ret {
                body($($arg),*)
            }
            #[cfg(target_arch = "x86_64")]
            if $crate::step::simd::wide() {
                // SAFETY: `wide()` is true only where the CPU has AVX2 and FMA.
                return unsafe { wide($($arg),*) };
            }
            body($($arg),*)
        }
    };
}
pub(crate) use hot_loop;
