//! The paper's printed appendix (eqs. 11–65, 14–16) against `upper_limb.yaml`.
//!
//! Each row transcribes one printed equation as the paper writes it, in its
//! notation: `ω_i = θ̇_i`, `α_i = θ̈_i`. A row is either *consistent* — the
//! derived model reproduces it exactly — or a *typo*: then the test proves the
//! printed form differs from the derivation and that the corrected form (the
//! smallest edit, with its likely cause) equals it. The typos show patterns: a
//! wrong index (`cos θ2` for `cos θ1` in every `x` from B on), a wrong length
//! (`l1`, `l3`, `l4` for `l2`), a dropped square, `sin`/`cos` swapped in every
//! printed `a_y` from D on, and eq. 60 repeating Q's coordinates for R.

use modelgen_generated::upper_limb::{self, Params, Point, DOF};
use nalgebra::SVector;
use rand::{Rng, SeedableRng};

/// One state in the paper's notation.
struct St {
    q: [f64; 7],
    w: [f64; 7],
    a: [f64; 7],
    l: [f64; 16],
}

impl St {
    fn s(&self, i: usize) -> f64 {
        self.q[i - 1].sin()
    }
    fn c(&self, i: usize) -> f64 {
        self.q[i - 1].cos()
    }
    fn w(&self, i: usize) -> f64 {
        self.w[i - 1]
    }
    fn a(&self, i: usize) -> f64 {
        self.a[i - 1]
    }
    fn l(&self, i: usize) -> f64 {
        self.l[i]
    }
}

#[derive(Clone, Copy, Debug)]
enum Quantity {
    Position,
    Velocity,
    Acceleration,
}
use Quantity::*;

type F = fn(&St) -> f64;

struct Row {
    eq: u32,
    point: Point,
    quantity: Quantity,
    axis: usize,
    printed: F,
    /// `None` when the printed row is right; else the corrected row and why.
    typo: Option<(F, &'static str)>,
}

fn row(eq: u32, point: Point, quantity: Quantity, axis: char, printed: F, typo: Option<(F, &'static str)>) -> Row {
    let axis = "xyz".find(axis).unwrap();
    Row { eq, point, quantity, axis, printed, typo }
}

fn rows() -> Vec<Row> {
    use Point::*;
    // Shorthands for the sums the paper groups.
    fn x_e(s: &St) -> f64 {
        s.l(5) + s.l(1) - s.l(2) * s.c(1)
    }
    fn x_m(s: &St) -> f64 {
        x_e(s) + (s.l(6) + s.l(7)) * s.s(3) + (s.l(8) + s.l(9)) * s.c(4)
    }
    fn x_m_typo(s: &St) -> f64 {
        s.l(5) + s.l(1) - s.l(2) * s.c(2) + (s.l(6) + s.l(7)) * s.s(3) + (s.l(8) + s.l(9)) * s.c(4)
    }
    fn y_e(s: &St) -> f64 {
        s.l(2) * s.s(1) + s.l(4) * s.c(2)
    }
    fn z_m(s: &St) -> f64 {
        s.l(3) + s.l(4) * s.s(2) + (s.l(6) + s.l(7)) * s.c(3) + (s.l(8) + s.l(9)) * s.s(4)
    }
    fn vx_m(s: &St) -> f64 {
        s.l(2) * s.w(1) * s.s(1) + (s.l(6) + s.l(7)) * s.w(3) * s.c(3) - (s.l(8) + s.l(9)) * s.w(4) * s.s(4)
    }
    fn vy_e(s: &St) -> f64 {
        s.l(2) * s.w(1) * s.c(1) - s.l(4) * s.w(2) * s.s(2)
    }
    fn vy_e_typo(s: &St) -> f64 {
        s.l(4) * s.w(1) * s.c(1) - s.l(4) * s.w(2) * s.s(2)
    }
    fn vz_m(s: &St) -> f64 {
        s.l(4) * s.w(2) * s.c(2) - (s.l(6) + s.l(7)) * s.w(3) * s.s(3) + (s.l(8) + s.l(9)) * s.w(4) * s.c(4)
    }
    const X2: &str = "wrong index: cos θ2 printed for cos θ1 in the l2 term";
    const Y_SWAP: &str = "sin and cos swapped in the l2 terms (and a wrong index on ω)";
    vec![
        // A (eqs. 24-26) and the origin O (eqs. 11-13) are trivially right.
        row(26, A, Position, 'x', |s| s.l(1), None),
        row(26, A, Position, 'y', |_| 0.0, None),
        row(25, A, Velocity, 'x', |_| 0.0, None),
        row(24, A, Acceleration, 'z', |_| 0.0, None),
        // B
        row(29, B, Position, 'x', |s| s.l(1) - s.l(2) * s.c(2), Some((|s| s.l(1) - s.l(2) * s.c(1), X2))),
        row(29, B, Position, 'y', |s| s.l(2) * s.s(1), None),
        row(29, B, Position, 'z', |_| 0.0, None),
        row(28, B, Velocity, 'x', |s| s.l(2) * s.w(1) * s.s(1), None),
        row(28, B, Velocity, 'y', |s| s.l(2) * s.w(1) * s.c(1), None),
        row(27, B, Acceleration, 'x', |s| s.l(2) * s.a(1) * s.s(1) + s.l(2) * s.w(1).powi(2) * s.c(1), None),
        row(27, B, Acceleration, 'y', |s| s.l(2) * s.a(1) * s.c(1) - s.l(2) * s.w(1).powi(2) * s.s(1), None),
        // C
        row(32, C, Position, 'x', |s| s.l(1) - s.l(2) * s.c(2), Some((|s| s.l(1) - s.l(2) * s.c(1), X2))),
        row(32, C, Position, 'y', |s| s.l(2) * s.s(1), None),
        row(32, C, Position, 'z', |s| s.l(3), None),
        row(31, C, Velocity, 'x', |s| s.l(1) * s.w(1) * s.s(1), Some((|s| s.l(2) * s.w(1) * s.s(1), "wrong length: l1 for l2"))),
        row(31, C, Velocity, 'y', |s| s.l(2) * s.w(1) * s.s(1), Some((|s| s.l(2) * s.w(1) * s.c(1), "sin for cos (B and C share their velocity, eq. 28)"))),
        row(30, C, Acceleration, 'x', |s| s.l(2) * s.a(1) * s.s(1) + s.l(2) * s.w(1).powi(2) * s.c(1), None),
        row(30, C, Acceleration, 'y', |s| s.l(2) * s.a(1) * s.s(1) + s.l(2) * s.w(1).powi(2) * s.c(1), Some((|s| s.l(2) * s.a(1) * s.c(1) - s.l(2) * s.w(1).powi(2) * s.s(1), "a_x copied into a_y (eq. 27 has it right)"))),
        // D
        row(35, D, Position, 'x', |s| s.l(1) - s.l(2) * s.c(1), None),
        row(35, D, Position, 'y', y_e, None),
        row(35, D, Position, 'z', |s| s.l(3) + s.l(4) * s.s(2), None),
        row(34, D, Velocity, 'x', |s| s.l(2) * s.w(1) * s.s(1), None),
        row(34, D, Velocity, 'y', |s| s.l(2) * s.w(1) * s.s(1), Some((vy_e, "printed as a repeat of v_xD; the l4 θ2 term is missing"))),
        row(34, D, Velocity, 'z', |s| s.l(4) * s.w(2) * s.s(1), Some((|s| s.l(4) * s.w(2) * s.c(2), "sin θ1 for cos θ2"))),
        row(33, D, Acceleration, 'z', |s| s.l(4) * s.a(2) * s.s(2) + s.l(4) * s.w(2).powi(2) * s.c(2), Some((|s| s.l(4) * s.a(2) * s.c(2) - s.l(4) * s.w(2).powi(2) * s.s(2), "sin and cos swapped, wrong sign"))),
        // E
        row(38, E, Position, 'x', x_e, None),
        row(38, E, Position, 'y', y_e, None),
        row(37, E, Velocity, 'x', |s| s.l(2) * s.w(1) * s.s(1), None),
        row(37, E, Velocity, 'y', vy_e, None),
        row(37, E, Velocity, 'z', |s| s.l(4) * s.w(2) * s.c(2), None),
        row(36, E, Acceleration, 'y', |s| s.l(2) * s.a(1) * s.s(1) - s.l(2) * s.w(1).powi(2) * s.c(1) - s.l(4) * s.a(2) * s.s(2) - s.l(4) * s.w(2).powi(2) * s.c(2),
            Some((|s| s.l(2) * s.a(1) * s.c(1) - s.l(2) * s.w(1).powi(2) * s.s(1) - s.l(4) * s.a(2) * s.s(2) - s.l(4) * s.w(2).powi(2) * s.c(2), Y_SWAP))),
        row(36, E, Acceleration, 'z', |s| s.l(2) * s.a(2) * s.c(2) - s.l(4) * s.w(2).powi(2) * s.s(2), Some((|s| s.l(4) * s.a(2) * s.c(2) - s.l(4) * s.w(2).powi(2) * s.s(2), "wrong length: l2 for l4"))),
        // F
        row(41, F, Position, 'x', |s| x_e(s) + s.l(6) * s.s(3), None),
        row(41, F, Position, 'z', |s| s.l(3) + s.l(4) * s.s(2) + s.l(6) * s.c(3), None),
        row(40, F, Velocity, 'x', |s| s.l(2) * s.w(1) * s.s(1) + s.l(6) * s.w(3) * s.c(3), None),
        row(40, F, Velocity, 'y', |s| s.l(3) * s.w(1) * s.c(1) - s.l(4) * s.w(2) * s.s(2), Some((vy_e, "wrong length: l3 for l2"))),
        row(40, F, Velocity, 'z', |s| s.l(4) * s.w(2) * s.c(2) - s.l(6) * s.w(3) * s.s(3), None),
        row(39, F, Acceleration, 'x', |s| s.l(2) * s.a(1) * s.s(1) + s.l(2) * s.w(1) * s.c(1) + s.l(6) * s.a(3) * s.c(3) - s.l(6) * s.w(3).powi(2) * s.s(3),
            Some((|s| s.l(2) * s.a(1) * s.s(1) + s.l(2) * s.w(1).powi(2) * s.c(1) + s.l(6) * s.a(3) * s.c(3) - s.l(6) * s.w(3).powi(2) * s.s(3), "dropped square on θ̇1"))),
        row(39, F, Acceleration, 'z', |s| s.l(4) * s.a(2) * s.c(2) - s.l(4) * s.w(2).powi(2) * s.s(2) - s.l(6) * s.a(3) * s.s(3) - s.l(6) * s.w(3).powi(2) * s.c(3), None),
        // G
        row(44, G, Position, 'x', |s| x_e(s) + (s.l(6) + s.l(7)) * s.s(3), None),
        row(44, G, Position, 'y', |s| s.l(2) * s.s(1) + s.l(1) * s.c(2), Some((y_e, "wrong length: l1 for l4"))),
        row(44, G, Position, 'z', |s| s.l(3) + s.l(2) * s.s(2) + (s.l(6) + s.l(7)) * s.c(3), Some((|s| s.l(3) + s.l(4) * s.s(2) + (s.l(6) + s.l(7)) * s.c(3), "wrong length: l2 for l4"))),
        row(43, G, Velocity, 'x', |s| s.l(2) * s.w(1) * s.s(1) + (s.l(6) + s.l(7)) * s.w(3) * s.c(3), None),
        row(43, G, Velocity, 'y', vy_e, None),
        row(42, G, Acceleration, 'z', |s| s.l(4) * s.a(2) * s.c(2) - s.l(4) * s.w(2).powi(2) * s.s(2) - (s.l(6) + s.l(7)) * s.a(3) * s.s(3) - (s.l(6) + s.l(7)) * s.w(3).powi(2) * s.c(3), None),
        // H
        row(45, H, Position, 'x', |s| x_e(s) + (s.l(6) + s.l(7)) * s.s(3) + s.l(4) * s.c(4), Some((|s| x_e(s) + (s.l(6) + s.l(7)) * s.s(3) + s.l(8) * s.c(4), "wrong length: l4 for l8"))),
        row(45, H, Position, 'y', y_e, None),
        row(45, H, Position, 'z', |s| s.l(3) + s.l(4) * s.s(2) + (s.l(6) + s.l(7)) * s.c(3) + s.l(8) * s.s(4), None),
        row(46, H, Velocity, 'x', |s| s.l(2) * s.w(1) * s.s(1) + (s.l(6) + s.l(7)) * s.w(3) * s.c(3) - s.l(2) * s.w(4) * s.s(4),
            Some((|s| s.l(2) * s.w(1) * s.s(1) + (s.l(6) + s.l(7)) * s.w(3) * s.c(3) - s.l(8) * s.w(4) * s.s(4), "wrong length: l2 for l8"))),
        row(46, H, Velocity, 'z', |s| s.l(4) * s.w(2) * s.c(2) - (s.l(6) + s.l(7)) * s.w(3) * s.s(3) + s.l(8) * s.w(4) * s.c(4), None),
        // M
        row(48, M, Position, 'x', x_m, None),
        row(48, M, Position, 'y', y_e, None),
        row(48, M, Position, 'z', z_m, None),
        row(49, M, Velocity, 'x', vx_m, None),
        row(49, M, Velocity, 'y', vy_e, None),
        row(49, M, Velocity, 'z', vz_m, None),
        row(50, M, Acceleration, 'x', |s| s.l(2) * s.a(1) * s.s(1) + s.l(2) * s.w(1).powi(2) * s.c(1) + (s.l(6) + s.l(7)) * (s.a(3) * s.c(3) - s.w(3).powi(2) * s.s(3)) - (s.l(8) + s.l(9)) * (s.a(4) * s.s(4) + s.w(4).powi(2) * s.c(4)), None),
        row(50, M, Acceleration, 'y', |s| s.l(2) * s.a(1) * s.s(1) - s.l(2) * s.w(1).powi(2) * s.c(1) - s.l(4) * s.a(2) * s.s(2) - s.l(4) * s.w(4).powi(2) * s.c(2),
            Some((|s| s.l(2) * s.a(1) * s.c(1) - s.l(2) * s.w(1).powi(2) * s.s(1) - s.l(4) * s.a(2) * s.s(2) - s.l(4) * s.w(2).powi(2) * s.c(2), Y_SWAP))),
        row(50, M, Acceleration, 'z', |s| s.l(4) * (s.a(2) * s.c(2) - s.w(2).powi(2) * s.s(2)) - (s.l(6) + s.l(7)) * (s.a(3) * s.s(3) + s.w(3).powi(2) * s.c(3)) + (s.l(8) + s.l(9)) * (s.a(4) * s.c(4) - s.w(4).powi(2) * s.s(4)), None),
        // N
        row(51, N, Position, 'x', |s| x_m_typo(s) + s.l(10) * s.s(5), Some((|s| x_m(s) + s.l(10) * s.s(5), X2))),
        row(51, N, Position, 'y', y_e, None),
        row(51, N, Position, 'z', |s| s.l(3) + s.l(4) * s.s(2) + (s.l(7) + s.l(8)) * s.c(3) + (s.l(8) + s.l(9)) * s.s(4) + s.l(10) * s.c(5),
            Some((|s| z_m(s) + s.l(10) * s.c(5), "wrong lengths: (l7 + l8) for (l6 + l7)"))),
        row(52, N, Velocity, 'x', |s| vx_m(s) + s.l(10) * s.w(5) * s.c(5), None),
        row(52, N, Velocity, 'z', |s| vz_m(s) - s.l(10) * s.w(5) * s.s(5), None),
        // P
        row(54, P, Position, 'y', |s| y_e(s) + s.l(11), None),
        row(54, P, Position, 'z', |s| z_m(s) + s.l(10) * s.c(5), None),
        row(55, P, Velocity, 'x', |s| vx_m(s) + s.l(10) * s.w(5) * s.c(5), None),
        row(55, P, Velocity, 'y', vy_e_typo, Some((vy_e, "wrong length: l4 for l2 in the θ1 term"))),
        row(55, P, Velocity, 'z', |s| vz_m(s) - s.l(10) * s.w(3) * s.s(5), Some((|s| vz_m(s) - s.l(10) * s.w(5) * s.s(5), "wrong index: ω3 for ω5"))),
        // Q
        row(57, Q, Position, 'x', |s| x_m_typo(s) + s.l(10) * s.s(5) + s.l(12) * s.c(6), Some((|s| x_m(s) + s.l(10) * s.s(5) + s.l(12) * s.c(6), X2))),
        row(57, Q, Position, 'y', |s| y_e(s) + s.l(11) + s.l(12) * s.s(3), Some((|s| y_e(s) + s.l(11) + s.l(12) * s.s(6), "wrong index: sin θ3 for sin θ6"))),
        row(57, Q, Position, 'z', |s| z_m(s) + s.l(10) * s.c(5), None),
        row(58, Q, Velocity, 'x', |s| vx_m(s) + s.l(10) * s.w(5) * s.c(5) - s.l(12) * s.w(6) * s.s(6), None),
        row(58, Q, Velocity, 'y', |s| vy_e_typo(s) + s.l(12) * s.w(6) * s.c(6), Some((|s| vy_e(s) + s.l(12) * s.w(6) * s.c(6), "wrong length: l4 for l2 in the θ1 term"))),
        // R: eq. 60 prints Q's coordinates, labels included.
        row(60, R, Position, 'y', |s| y_e(s) + s.l(11) + s.l(12) * s.s(6), None),
        row(60, R, Position, 'z', |s| z_m(s) + s.l(10) * s.c(5), Some((|s| z_m(s) + s.l(10) * s.c(5) + s.l(13), "Q's row repeated for R (labelled x_Q, y_Q, z_Q): the connector l13 from Q to R is missing, though eq. 63 has it in z_S"))),
        // S
        row(63, S, Position, 'y', |s| y_e(s) + s.l(11) + s.l(12) * s.s(6) + s.l(14) * s.c(7), None),
        row(63, S, Position, 'z', |s| z_m(s) + s.l(10) * s.c(5) + s.l(13) + s.l(14) * s.s(7), None),
        // Printed twice: first in θ̇, cut off after `+ l10 θ̇5 cos` (its complete terms are the
        // printed row here), then whole in ω.
        row(64, S, Velocity, 'x', vx_m, Some((|s| vx_m(s) + s.l(10) * s.w(5) * s.c(5) - s.l(12) * s.w(6) * s.s(6), "the first form is printed cut off after `l10 θ̇5 cos`"))),
        row(64, S, Velocity, 'x', |s| vx_m(s) + s.l(10) * s.w(5) * s.c(5) - s.l(12) * s.w(6) * s.s(6), None),
        row(64, S, Velocity, 'z', |s| vz_m(s) - s.l(10) * s.w(5) * s.s(5) + s.l(14) * s.w(7) * s.c(7), None),
        // T
        row(14, T, Position, 'x', |s| x_m_typo(s) + s.l(10) * s.s(5) + s.l(12) * s.c(6) - s.l(15), Some((|s| x_m(s) + s.l(10) * s.s(5) + s.l(12) * s.c(6) - s.l(15), X2))),
        row(14, T, Position, 'y', |s| y_e(s) + s.l(11) + s.l(12) * s.s(6) + s.l(14) * s.c(7), None),
        row(14, T, Position, 'z', |s| z_m(s) + s.l(10) * s.c(5) + s.l(13) + s.l(14) * s.s(7), None),
        row(15, T, Velocity, 'x', |s| vx_m(s) + s.l(10) * s.w(5) * s.c(5) - s.l(12) * s.w(6) * s.s(6), None),
        row(15, T, Velocity, 'y', |s| vy_e_typo(s) + s.l(12) * s.w(6) * s.c(6) - s.l(14) * s.w(7) * s.s(7),
            Some((|s| vy_e(s) + s.l(12) * s.w(6) * s.c(6) - s.l(14) * s.w(7) * s.s(7), "wrong length: l4 for l2 in the θ1 term"))),
        row(15, T, Velocity, 'z', |s| vz_m(s) - s.l(10) * s.w(5) * s.s(5) + s.l(14) * s.w(7) * s.c(7), None),
        row(16, T, Acceleration, 'x', |s| s.l(2) * s.a(1) * s.s(1) + s.l(2) * s.w(1).powi(2) * s.c(1) + (s.l(6) + s.l(7)) * (s.a(3) * s.c(3) - s.w(3).powi(2) * s.s(3)) - (s.l(8) + s.l(9)) * (s.a(4) * s.s(4) + s.w(4).powi(2) * s.c(4)) + s.l(10) * (s.a(5) * s.c(5) - s.w(5).powi(2) * s.s(5)) - s.l(12) * (s.a(6) * s.s(6) + s.w(6).powi(2) * s.c(6)), None),
        row(16, T, Acceleration, 'z',
            |s| s.l(2) * s.a(1) * s.c(1) - s.l(2) * s.w(1).powi(2) * s.s(1) - (s.l(6) + s.l(7)) * (s.a(3) * s.s(3) + s.w(3).powi(2) * s.c(3)) + (s.l(8) + s.l(9)) * (s.a(4) * s.c(4) - s.w(4).powi(2) * s.s(4)) - s.l(10) * s.a(3) * s.s(3) - s.l(10) * s.w(5).powi(2) * s.c(5) + s.l(12) * s.a(6) * s.c(6) - s.l(12) * s.w(6).powi(2) * s.s(6),
            Some((|s| s.l(4) * (s.a(2) * s.c(2) - s.w(2).powi(2) * s.s(2)) - (s.l(6) + s.l(7)) * (s.a(3) * s.s(3) + s.w(3).powi(2) * s.c(3)) + (s.l(8) + s.l(9)) * (s.a(4) * s.c(4) - s.w(4).powi(2) * s.s(4)) - s.l(10) * (s.a(5) * s.s(5) + s.w(5).powi(2) * s.c(5)) + s.l(14) * (s.a(7) * s.c(7) - s.w(7).powi(2) * s.s(7)),
                "several: the first terms belong to θ2 (l4) not θ1 (printed l_θ), θ̈3 for θ̈5, and the wrist terms belong to θ7 (l14) not θ6 (l12), which turns about z"))),
    ]
}

fn params_array(p: &Params) -> [f64; 16] {
    [0.0, p.l1, p.l2, p.l3, p.l4, p.l5, p.l6, p.l7, p.l8, p.l9, p.l10, p.l11, p.l12, p.l13, p.l14, p.l15]
}

fn derived(row: &Row, s: &St, p: &Params) -> f64 {
    let q = SVector::<f64, DOF>::from(s.q);
    let qd = SVector::<f64, DOF>::from(s.w);
    let qdd = SVector::<f64, DOF>::from(s.a);
    let k = upper_limb::point_kinematics(&q, &qd, &qdd, p);
    let i = row.point.index();
    match row.quantity {
        Position => k.position[i][row.axis],
        Velocity => k.velocity[i][row.axis],
        Acceleration => k.acceleration[i][row.axis],
    }
}

fn states() -> Vec<(St, Params)> {
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(29);
    (0..200)
        .map(|k| {
            // Presets share some lengths (l2 = l4), which would hide a swapped
            // length: half the states draw every length independently.
            let mut p = Params::preset(upper_limb::Size::ALL[k % 3]);
            if k % 2 == 1 {
                let mut len = || rng.gen_range(0.05..0.5);
                p = Params {
                    l1: len(),
                    l2: len(),
                    l3: len(),
                    l4: len(),
                    l5: len(),
                    l6: len(),
                    l7: len(),
                    l8: len(),
                    l9: len(),
                    l10: len(),
                    l11: len(),
                    l12: len(),
                    l13: len(),
                    l14: len(),
                    l15: len(),
                    ..p
                };
            }
            let mut draw = |r: f64| -> [f64; 7] { std::array::from_fn(|_| rng.gen_range(-r..r)) };
            let (q, w, a) = (draw(3.1), draw(2.0), draw(5.0));
            (St { q, w, a, l: params_array(&p) }, p)
        })
        .collect()
}

#[test]
fn consistent_rows_are_reproduced_exactly() {
    for row in rows().iter().filter(|r| r.typo.is_none()) {
        for (s, p) in &states() {
            let (want, got) = ((row.printed)(s), derived(row, s, p));
            assert!(
                (want - got).abs() <= 1e-12 * (1.0 + want.abs()),
                "eq. {} {:?} {:?}[{}]: printed {want}, derived {got}",
                row.eq,
                row.point,
                row.quantity,
                row.axis
            );
        }
    }
}

#[test]
fn typos_differ_from_the_derivation_and_their_corrections_match() {
    for row in rows() {
        let Some((corrected, cause)) = row.typo else { continue };
        let mut worst = 0.0f64;
        for (s, p) in &states() {
            let got = derived(&row, s, p);
            let fixed = corrected(s);
            assert!(
                (fixed - got).abs() <= 1e-12 * (1.0 + got.abs()),
                "eq. {} {:?} {:?}[{}]: the correction ({cause}) gives {fixed}, derived {got}",
                row.eq,
                row.point,
                row.quantity,
                row.axis
            );
            worst = worst.max(((row.printed)(s) - got).abs());
        }
        assert!(
            worst > 1e-3,
            "eq. {} {:?} {:?}[{}] is listed as a typo ({cause}) but matches the derivation",
            row.eq,
            row.point,
            row.quantity,
            row.axis
        );
    }
}

#[test]
fn the_errata_covers_the_known_typos() {
    let typo_eqs: Vec<u32> = rows().iter().filter(|r| r.typo.is_some()).map(|r| r.eq).collect();
    for eq in [29, 31, 40, 44, 55, 57, 60] {
        assert!(typo_eqs.contains(&eq), "eq. {eq} has a known typo");
    }
}
