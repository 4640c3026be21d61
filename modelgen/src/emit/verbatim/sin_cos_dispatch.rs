// Not a module of modelgen: Rust copied verbatim into every emitted module
// (`include_str!` in emit/elementary.rs) and `include!`d by its tests.

/// `(sin q_i, cos q_i)` of every coordinate at once: what each emitted
/// function computes first. [`sin_cos_portable`], compiled for AVX2 when the
/// crate is built for baseline x86-64 but the CPU running it has it (detected
/// once, cached by `std`): 8 lanes in two registers instead of four SSE2
/// ones, and the same bits (the same IEEE operations, no contraction into
/// FMA). Not AVX-512: alone it is faster still, but its 512-bit stores, read
/// back value by value by the caller, stall store-to-load forwarding, and in
/// a whole function it was slower than AVX2. Built with `-C
/// target-cpu=native`, or on other architectures, it is
/// [`sin_cos_portable`] itself.
#[inline(always)]
pub fn sin_cos_all<const N: usize>(q: &[f64; N]) -> ([f64; N], [f64; N]) {
    #[cfg(all(target_arch = "x86_64", not(target_feature = "avx2")))]
    if ::std::is_x86_feature_detected!("avx2") {
        // SAFETY: the CPU has AVX2, the only feature `sin_cos_avx2` enables.
        return unsafe { sin_cos_avx2(q) };
    }
    sin_cos_portable(q)
}

/// [`sin_cos_portable`] compiled for AVX2.
///
/// # Safety
/// The CPU must have AVX2.
#[cfg(all(target_arch = "x86_64", not(target_feature = "avx2")))]
#[target_feature(enable = "avx2")]
#[inline]
unsafe fn sin_cos_avx2<const N: usize>(q: &[f64; N]) -> ([f64; N], [f64; N]) {
    sin_cos_portable(q)
}
