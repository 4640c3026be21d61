//! 3-vectors and 3×3 matrices of expression ids, built through the smart
//! constructors so structural zeros and ones fold away.

use crate::expr::{ExprId, Pool};

/// A column 3-vector of expressions.
pub type V3 = [ExprId; 3];
/// A 3×3 matrix of expressions, row-major: `m[row][col]`.
pub type M3 = [[ExprId; 3]; 3];

/// The zero vector.
pub(crate) fn zero(pool: &mut Pool) -> V3 {
    let z = pool.zero();
    [z; 3]
}

/// The identity matrix.
pub(crate) fn identity(pool: &mut Pool) -> M3 {
    let (z, o) = (pool.zero(), pool.one());
    [[o, z, z], [z, o, z], [z, z, o]]
}

/// `a + b`.
pub(crate) fn add(pool: &mut Pool, a: V3, b: V3) -> V3 {
    [pool.add(a[0], b[0]), pool.add(a[1], b[1]), pool.add(a[2], b[2])]
}

/// `s · a`.
pub(crate) fn scale(pool: &mut Pool, s: ExprId, a: V3) -> V3 {
    [pool.mul(s, a[0]), pool.mul(s, a[1]), pool.mul(s, a[2])]
}

/// `a × b`.
pub(crate) fn cross(pool: &mut Pool, a: V3, b: V3) -> V3 {
    let mut component = |i: usize, j: usize| {
        let (x, y) = (pool.mul(a[i], b[j]), pool.mul(a[j], b[i]));
        pool.sub(x, y)
    };
    [component(1, 2), component(2, 0), component(0, 1)]
}

/// `U = [α]× + [ω]×[ω]×`, so that `U r = α × r + ω × (ω × r)`: the
/// acceleration of a point at `r` on a body, relative to its origin. Built once
/// per body and applied to every offset (the next joint's origin, the first
/// moment of mass), it costs 9 products and 6 sums instead of 15 and 9 per
/// offset (Khalil and Kleinfinger's customized Newton–Euler).
pub(crate) fn spin(pool: &mut Pool, w: V3, dw: V3) -> M3 {
    let sq: [ExprId; 3] = std::array::from_fn(|k| pool.mul(w[k], w[k]));
    let mut out = identity(pool);
    for (r, row) in out.iter_mut().enumerate() {
        for (c, entry) in row.iter_mut().enumerate() {
            *entry = if r == c {
                let (a, b) = ((r + 1) % 3, (r + 2) % 3);
                let s = pool.add(sq[a], sq[b]);
                pool.neg(s)
            } else {
                // [α]×[r][c] = −ε_rck α_k; ([ω]×[ω]×)[r][c] = ω_r ω_c off the diagonal.
                let k = 3 - r - c;
                let outer = pool.mul(w[r], w[c]);
                if (r + 1) % 3 == c {
                    pool.sub(outer, dw[k])
                } else {
                    pool.add(outer, dw[k])
                }
            };
        }
    }
    out
}

/// `m · v`.
pub(crate) fn mat_vec(pool: &mut Pool, m: &M3, v: V3) -> V3 {
    let mut row = |r: usize| {
        let terms: Vec<ExprId> = (0..3).map(|k| pool.mul(m[r][k], v[k])).collect();
        pool.sum(terms)
    };
    [row(0), row(1), row(2)]
}

/// `a · b` (matrix product).
pub(crate) fn mat_mul(pool: &mut Pool, a: &M3, b: &M3) -> M3 {
    let mut out = [[pool.zero(); 3]; 3];
    for (r, row) in out.iter_mut().enumerate() {
        for (c, entry) in row.iter_mut().enumerate() {
            let terms: Vec<ExprId> = (0..3).map(|k| pool.mul(a[r][k], b[k][c])).collect();
            *entry = pool.sum(terms);
        }
    }
    out
}

/// A constant vector.
pub(crate) fn constant(pool: &mut Pool, v: &nalgebra::Vector3<f64>) -> V3 {
    [pool.constant(v.x), pool.constant(v.y), pool.constant(v.z)]
}

/// `Rot(axis, q_i)` by Rodrigues' formula, `R = a aᵀ + (I − a aᵀ) cos q + [a]× sin q`,
/// with numeric coefficients folded so a basis axis leaves five structural zeros/ones.
pub(crate) fn rotation(pool: &mut Pool, axis: &nalgebra::Vector3<f64>, coordinate: u32) -> M3 {
    let (s, c) = (pool.sin(coordinate), pool.cos(coordinate));
    let a = axis;
    let skew = [[0.0, -a.z, a.y], [a.z, 0.0, -a.x], [-a.y, a.x, 0.0]];
    let snap = |x: f64| if x.abs() < 1e-15 { 0.0 } else { x };
    let mut out = identity(pool);
    for r in 0..3 {
        for col in 0..3 {
            let outer = a[r] * a[col];
            let delta = if r == col { 1.0 } else { 0.0 };
            let k0 = pool.constant(snap(outer));
            let kc = pool.constant(snap(delta - outer));
            let ks = pool.constant(snap(skew[r][col]));
            let (tc, ts) = (pool.mul(kc, c), pool.mul(ks, s));
            let sum = pool.add(k0, tc);
            out[r][col] = pool.add(sum, ts);
        }
    }
    out
}

pub(super) fn sym3(pool: &mut Pool, i: &[ExprId; 6], v: V3) -> V3 {
    // [xx yy zz xy xz yz]
    let m = [[i[0], i[3], i[4]], [i[3], i[1], i[5]], [i[4], i[5], i[2]]];
    mat_vec(pool, &m, v)
}

pub(super) fn transpose(m: &M3) -> M3 {
    [[m[0][0], m[1][0], m[2][0]], [m[0][1], m[1][1], m[2][1]], [m[0][2], m[1][2], m[2][2]]]
}

pub(super) fn dot(pool: &mut Pool, a: V3, b: V3) -> ExprId {
    let terms: Vec<ExprId> = (0..3).map(|k| pool.mul(a[k], b[k])).collect();
    pool.sum(terms)
}
