//! A seeded stream of numbers for the unit tests that sample many configurations reproducibly.

/// Numbers in [−1, 1) from a 64-bit linear congruential generator (Knuth's MMIX constants).
pub(crate) fn uniform(seed: u64) -> impl FnMut() -> f32 {
    let mut state = seed;
    move || {
        state = state
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        ((state >> 40) as f32 / (1u64 << 24) as f32) * 2.0 - 1.0
    }
}
