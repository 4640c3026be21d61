// Not a module of modelgen: Rust copied verbatim into every `f32` emitted
// module (`include_str!` in emit/elementary.rs) and `include!`d by its tests.
// The `f32` twin of `elementary.rs`: the same names and structure, with
// reduction constants, polynomial degrees and bit tricks for single precision,
// every operation in `f32` (no `f64` arithmetic, which a single-precision
// FPU runs in software).

/// `(sin x, cos x)` in `f32` within 1 ulp of 1 (`f32::EPSILON`, absolute) of
/// the exact values for `|x| < 1e4` (a test compares them with `f64` at a
/// million points), branch-free so that [`sin_cos_all`] vectorizes; other
/// arguments go to `f32::sin_cos` in [`sin_cos_all`].
///
/// `x = k π/2 + r` with `|r| ≤ π/4` (Cody–Waite: π/2 in three parts, the
/// first two with 11 significant bits so that `k · part` is exact for
/// `|k| < 2¹³`), the Taylor polynomials of sin and cos of `r` to degree 9 and
/// 10 (truncation below 2⁻²⁹; cos with the rounding of `1 − r²/2`
/// recovered), then the quadrant `k mod 4` swaps and negates them.
#[inline(always)]
#[allow(clippy::excessive_precision, clippy::unreadable_literal)]
pub fn sin_cos_reduced(x: f32) -> (f32, f32) {
    const PIO2_1: f32 = 1.5703125;
    const PIO2_2: f32 = 4.837512969970703e-4;
    const PIO2_3: f32 = 7.549790126404332e-8;
    const S: [f32; 4] = [-1.0 / 6.0, 1.0 / 120.0, -1.0 / 5040.0, 1.0 / 362880.0];
    const C: [f32; 4] = [1.0 / 24.0, -1.0 / 720.0, 1.0 / 40320.0, -1.0 / 3628800.0];
    // Adding 1.5 · 2²³ rounds to an integer held in the low mantissa bits: k
    // without a libm `round` call, and k mod 4 from the bits.
    const ROUND: f32 = 12582912.0;
    let shifted = x * ::core::f32::consts::FRAC_2_PI + ROUND;
    let quadrant = shifted.to_bits() & 3;
    let k = shifted - ROUND;
    let r = ((x - k * PIO2_1) - k * PIO2_2) - k * PIO2_3;
    let z = r * r;
    let z2 = z * z;
    let sin_tail = (S[0] + z * S[1]) + z2 * (S[2] + z * S[3]);
    let cos_tail = (C[0] + z * C[1]) + z2 * (C[2] + z * C[3]);
    let s = r + r * z * sin_tail;
    let half = 0.5 * z;
    let w = 1.0 - half;
    let c = w + (((1.0 - w) - half) + z2 * cos_tail);
    let swap = quadrant & 1 == 1;
    let (a, b) = (if swap { c } else { s }, if swap { s } else { c });
    let sin = f32::from_bits(a.to_bits() ^ ((quadrant & 2) << 30));
    let cos = f32::from_bits(b.to_bits() ^ (((quadrant + 1) & 2) << 30));
    (sin, cos)
}

/// Lanes of one [`sin_cos_all`] pass (the last block padded).
const SIN_COS_LANES: usize = 8;

/// `(sin q_i, cos q_i)` of every coordinate at once, for the ISA the crate is
/// compiled for (see `sin_cos_all`). For the usual joint angles (all
/// `|q_i| < 1e4`) vectorizable passes of [`sin_cos_reduced`] over blocks of
/// `SIN_COS_LANES`; otherwise (huge, infinite or NaN angles) `f32::sin_cos`
/// for all.
#[inline(always)]
pub fn sin_cos_portable<const N: usize>(q: &[f32; N]) -> ([f32; N], [f32; N]) {
    let (mut sin, mut cos) = ([0.0; N], [0.0; N]);
    if q.iter().all(|x| x.abs() < 1.0e4) {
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

/// `tanh x` in `f32` within 3 ulp (relative, `3 f32::EPSILON`) of the exact
/// value (a test compares it with `f64` from 1e-30 to 25), branch-free and
/// inlined, for the smooth Coulomb friction law. `tanh x = −m / (2 + m)` with
/// `m = expm1(−2|x|)`, signed like `x`: no cancellation at any `x`. `|x|` is
/// clamped to 10 (where `tanh` is 1 in `f32`); NaN stays NaN.
///
/// `expm1(y) = 2ᵏ expm1(r) + (2ᵏ − 1)` with `y = k ln 2 + r`, `|r| ≤ ln 2 / 2`
/// (ln 2 in two parts, the first with 16 significant bits) and the Taylor
/// series of `expm1 r` to degree 9 (truncation below 2⁻³¹ relative); `2ᵏ` is
/// built from its exponent bits.
#[inline(always)]
#[allow(clippy::excessive_precision, clippy::unreadable_literal)]
pub fn tanh_fast(x: f32) -> f32 {
    const LN2_HI: f32 = 0.693145751953125;
    const LN2_LO: f32 = 1.428606765330187e-6;
    const ROUND: f32 = 12582912.0;
    let a = x.abs();
    let a = if a > 10.0 { 10.0 } else { a };
    let y = -2.0 * a;
    let shifted = y * ::core::f32::consts::LOG2_E + ROUND;
    let k = shifted - ROUND;
    let k_bits = shifted.to_bits().wrapping_sub(ROUND.to_bits());
    let r = (y - k * LN2_HI) - k * LN2_LO;
    let r2 = r * r;
    let r4 = r2 * r2;
    let p01 = 1.0 / 2.0 + r * (1.0 / 6.0);
    let p23 = 1.0 / 24.0 + r * (1.0 / 120.0);
    let p45 = 1.0 / 720.0 + r * (1.0 / 5040.0);
    let p67 = 1.0 / 40320.0 + r * (1.0 / 362880.0);
    let tail = (p01 + r2 * p23) + r4 * (p45 + r2 * p67);
    let expm1_r = r + r * r * tail;
    let two_k = f32::from_bits(k_bits.wrapping_add(127) << 23);
    let m = two_k * expm1_r + (two_k - 1.0);
    (-m / (2.0 + m)).copysign(x)
}

/// [`tanh_fast`] of every value at once, in vectorizable blocks of
/// `SIN_COS_LANES` lanes (the last one padded); the same bits as
/// [`tanh_fast`] lane by lane.
#[inline(always)]
pub fn tanh_all<const N: usize>(x: [f32; N]) -> [f32; N] {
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
