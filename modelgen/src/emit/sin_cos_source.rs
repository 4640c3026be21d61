/// `(sin x, cos x)` within one ulp of `f64::sin_cos` for `|x| < 1e5` (a test
/// compares them at millions of points), branch-free so that
/// [`sin_cos_all`] vectorizes; other arguments are not reduced accurately
/// here and [`sin_cos_all`] sends them to `f64::sin_cos`.
///
/// `x = k π/2 + r` with `|r| ≤ π/4` (Cody–Waite: π/2 in three parts, the first
/// two with 33 significant bits so that `k · part` is exact for `|k| < 2²⁰`),
/// the Taylor series of sin and cos of `r` to degree 15 and 16 (truncation
/// below 1e-16 at `π/4`), then the quadrant `k mod 4` swaps and negates them.
#[inline(always)]
#[allow(clippy::excessive_precision, clippy::unreadable_literal)]
pub fn sin_cos_reduced(x: f64) -> (f64, f64) {
    const PIO2_1: f64 = 1.5707963267341256;
    const PIO2_2: f64 = 6.077100506303966e-11;
    const PIO2_3: f64 = 2.0222662487959506e-21;
    // Adding 1.5 · 2⁵² rounds to an integer held in the low mantissa bits: k
    // without a libm `round` call, and k mod 4 from the bits.
    const ROUND: f64 = 6755399441055744.0;
    let shifted = x * ::core::f64::consts::FRAC_2_PI + ROUND;
    let quadrant = shifted.to_bits() & 3;
    let k = shifted - ROUND;
    let r = ((x - k * PIO2_1) - k * PIO2_2) - k * PIO2_3;
    let z = r * r;
    let sin_tail = -1.0 / 6.0
        + z * (1.0 / 120.0
            + z * (-1.0 / 5040.0
                + z * (1.0 / 362880.0
                    + z * (-1.0 / 39916800.0 + z * (1.0 / 6227020800.0 + z * (-1.0 / 1307674368000.0))))));
    let cos_tail = 1.0 / 24.0
        + z * (-1.0 / 720.0
            + z * (1.0 / 40320.0
                + z * (-1.0 / 3628800.0
                    + z * (1.0 / 479001600.0 + z * (-1.0 / 87178291200.0 + z * (1.0 / 20922789888000.0))))));
    let s = r + r * z * sin_tail;
    let c = (1.0 - 0.5 * z) + z * z * cos_tail;
    let swap = quadrant & 1 == 1;
    let (a, b) = (if swap { c } else { s }, if swap { s } else { c });
    let sin = f64::from_bits(a.to_bits() ^ ((quadrant & 2) << 62));
    let cos = f64::from_bits(b.to_bits() ^ (((quadrant + 1) & 2) << 62));
    (sin, cos)
}

/// `(sin q_i, cos q_i)` of every coordinate at once: what each emitted
/// function computes first. For the usual joint angles (all `|q_i| < 1e5`)
/// one vectorizable pass of [`sin_cos_reduced`]; otherwise (huge, infinite or
/// NaN angles) `f64::sin_cos` for all.
#[inline(always)]
pub fn sin_cos_all<const N: usize>(q: &[f64; N]) -> ([f64; N], [f64; N]) {
    let (mut sin, mut cos) = ([0.0; N], [0.0; N]);
    let reduce = q.iter().all(|x| x.abs() < 1.0e5);
    for i in 0..N {
        (sin[i], cos[i]) = if reduce { sin_cos_reduced(q[i]) } else { q[i].sin_cos() };
    }
    (sin, cos)
}
