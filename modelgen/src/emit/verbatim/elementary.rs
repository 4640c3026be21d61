// Not a module of modelgen: Rust copied verbatim into every emitted module
// (`include_str!` in emit/elementary.rs) and `include!`d by its tests.

/// `(sin x, cos x)` within one ulp of `f64::sin_cos` for `|x| < 1e5` (a test
/// compares them at millions of points), branch-free so that
/// [`sin_cos_all`] vectorizes; other arguments are not reduced accurately
/// here and [`sin_cos_all`] sends them to `f64::sin_cos`.
///
/// `x = k π/2 + r` with `|r| ≤ π/4` (Cody–Waite: π/2 in three parts, the first
/// two with 33 significant bits so that `k · part` is exact for `|k| < 2²⁰`),
/// the minimax polynomials of fdlibm's `__kernel_sin` / `__kernel_cos` for
/// sin and cos of `r` (degree 13 and 14, error below 2⁻⁵⁸; cos with the
/// rounding of `1 − r²/2` recovered), then the quadrant `k mod 4` swaps and
/// negates them.
#[inline(always)]
#[allow(clippy::excessive_precision, clippy::unreadable_literal)]
pub fn sin_cos_reduced(x: f64) -> (f64, f64) {
    const PIO2_1: f64 = 1.5707963267341256;
    const PIO2_2: f64 = 6.077100506303966e-11;
    const PIO2_3: f64 = 2.0222662487959506e-21;
    const S: [f64; 6] = [
        -1.66666666666666324348e-01,
        8.33333333332248946124e-03,
        -1.98412698298579493134e-04,
        2.75573137070700676789e-06,
        -2.50507602534068634195e-08,
        1.58969099521155010221e-10,
    ];
    const C: [f64; 6] = [
        4.16666666666666019037e-02,
        -1.38888888888741095749e-03,
        2.48015872894767294178e-05,
        -2.75573143513906633035e-07,
        2.08757232129817482790e-09,
        -1.13596475577881948265e-11,
    ];
    // Adding 1.5 · 2⁵² rounds to an integer held in the low mantissa bits: k
    // without a libm `round` call, and k mod 4 from the bits.
    const ROUND: f64 = 6755399441055744.0;
    let shifted = x * ::core::f64::consts::FRAC_2_PI + ROUND;
    let quadrant = shifted.to_bits() & 3;
    let k = shifted - ROUND;
    let r = ((x - k * PIO2_1) - k * PIO2_2) - k * PIO2_3;
    let z = r * r;
    // Estrin's scheme: 5 dependent operations from z where Horner's takes 10,
    // and these functions wait on the angles before anything else.
    let (z2, z4) = (z * z, (z * z) * (z * z));
    let sin_tail = ((S[0] + z * S[1]) + z2 * (S[2] + z * S[3])) + z4 * (S[4] + z * S[5]);
    let cos_tail = ((C[0] + z * C[1]) + z2 * (C[2] + z * C[3])) + z4 * (C[4] + z * C[5]);
    let s = r + r * z * sin_tail;
    let half = 0.5 * z;
    let w = 1.0 - half;
    let c = w + (((1.0 - w) - half) + z2 * cos_tail);
    let swap = quadrant & 1 == 1;
    let (a, b) = (if swap { c } else { s }, if swap { s } else { c });
    let sin = f64::from_bits(a.to_bits() ^ ((quadrant & 2) << 62));
    let cos = f64::from_bits(b.to_bits() ^ (((quadrant + 1) & 2) << 62));
    (sin, cos)
}

/// Lanes of one [`sin_cos_all`] pass: a full AVX-512 register, two AVX or
/// four SSE2 ones. Padding 7 coordinates to 8 lanes is 20–25 % faster than
/// 7 with a scalar remainder on baseline x86-64.
const SIN_COS_LANES: usize = 8;

/// `(sin q_i, cos q_i)` of every coordinate at once, for the ISA the crate is
/// compiled for (see `sin_cos_all`). For the usual joint angles (all
/// `|q_i| < 1e5`) vectorizable passes of [`sin_cos_reduced`] over blocks of
/// `SIN_COS_LANES` (the last one padded); otherwise (huge, infinite or NaN
/// angles) `f64::sin_cos` for all.
#[inline(always)]
pub fn sin_cos_portable<const N: usize>(q: &[f64; N]) -> ([f64; N], [f64; N]) {
    let (mut sin, mut cos) = ([0.0; N], [0.0; N]);
    if q.iter().all(|x| x.abs() < 1.0e5) {
        let mut start = 0;
        while start < N {
            let n = (N - start).min(SIN_COS_LANES);
            let mut x = [0.0; SIN_COS_LANES];
            x[..n].copy_from_slice(&q[start..start + n]);
            let (mut s, mut c) = ([0.0; SIN_COS_LANES], [0.0; SIN_COS_LANES]);
            for i in 0..SIN_COS_LANES {
                (s[i], c[i]) = sin_cos_reduced(x[i]);
            }
            sin[start..start + n].copy_from_slice(&s[..n]);
            cos[start..start + n].copy_from_slice(&c[..n]);
            start += SIN_COS_LANES;
        }
    } else {
        for i in 0..N {
            (sin[i], cos[i]) = q[i].sin_cos();
        }
    }
    (sin, cos)
}

/// `tanh x` within a few ulp of `f64::tanh` (relative; a test compares them at
/// millions of points from 1e-300 to 40), branch-free and inlined, for the
/// smooth Coulomb friction law, where libm's `tanh` costs 15–20 ns a call.
/// `tanh x = −m / (2 + m)` with `m = expm1(−2|x|)`, signed like `x`: no
/// cancellation at any `x`. `|x|` is clamped to 20 (where `tanh` is 1 in
/// `f64`); NaN stays NaN.
///
/// `expm1(y) = 2ᵏ expm1(r) + (2ᵏ − 1)` with `y = k ln 2 + r`, `|r| ≤ ln 2 / 2`
/// (ln 2 in two parts, the first with 33 significant bits) and the Taylor
/// series of `expm1 r` to degree 13 (truncation below 2e-17 relative); `2ᵏ`
/// is built from its exponent bits and `2ᵏ − 1` is exact for `k ≥ −53`.
#[inline(always)]
#[allow(clippy::excessive_precision, clippy::unreadable_literal)]
pub fn tanh_fast(x: f64) -> f64 {
    const LN2_HI: f64 = 0.6931471806019545;
    const LN2_LO: f64 = -4.2009150726810846e-11;
    const ROUND: f64 = 6755399441055744.0;
    let a = x.abs();
    let a = if a > 20.0 { 20.0 } else { a };
    let y = -2.0 * a;
    let shifted = y * ::core::f64::consts::LOG2_E + ROUND;
    let k = shifted - ROUND;
    let k_bits = shifted.to_bits().wrapping_sub(ROUND.to_bits());
    let r = (y - k * LN2_HI) - k * LN2_LO;
    // Estrin's scheme (pairs, then powers r², r⁴, r⁸) keeps the dependency
    // chain short, so several calls overlap.
    let r2 = r * r;
    let r4 = r2 * r2;
    let r8 = r4 * r4;
    let p01 = 1.0 / 2.0 + r * (1.0 / 6.0);
    let p23 = 1.0 / 24.0 + r * (1.0 / 120.0);
    let p45 = 1.0 / 720.0 + r * (1.0 / 5040.0);
    let p67 = 1.0 / 40320.0 + r * (1.0 / 362880.0);
    let p89 = 1.0 / 3628800.0 + r * (1.0 / 39916800.0);
    let p1011 = 1.0 / 479001600.0 + r * (1.0 / 6227020800.0);
    let low = (p01 + r2 * p23) + r4 * (p45 + r2 * p67);
    let high = p89 + r2 * p1011;
    let tail = low + r8 * high;
    let expm1_r = r + r * r * tail;
    let two_k = f64::from_bits(k_bits.wrapping_add(1023) << 52);
    let m = two_k * expm1_r + (two_k - 1.0);
    (-m / (2.0 + m)).copysign(x)
}

/// [`tanh_fast`] of every value at once, in vectorizable blocks of
/// `SIN_COS_LANES` lanes (the last one padded): the smooth Coulomb law takes
/// one `tanh` per joint, each from the joint's rate alone, so the emitted
/// functions compute them together first. The same bits as [`tanh_fast`] lane
/// by lane (the same IEEE operations).
#[inline(always)]
pub fn tanh_all<const N: usize>(x: [f64; N]) -> [f64; N] {
    let mut out = [0.0; N];
    let mut start = 0;
    while start < N {
        let n = (N - start).min(SIN_COS_LANES);
        let mut v = [0.0; SIN_COS_LANES];
        v[..n].copy_from_slice(&x[start..start + n]);
        let mut t = [0.0; SIN_COS_LANES];
        for i in 0..SIN_COS_LANES {
            t[i] = tanh_fast(v[i]);
        }
        out[start..start + n].copy_from_slice(&t[..n]);
        start += SIN_COS_LANES;
    }
    out
}
