//! A simulation checked against the layout's joint limits
//! ([`JointLimits`](crate::layout::JointLimits)): per joint and quantity
//! (position outside `[lower, upper]`, `|q̇|` over `velocity`, `|τ|` over
//! `effort`, τ being the total joint torque of the sample), the samples
//! beyond the limit, the first and last time and the worst value.

use super::Sample;
use crate::Layout;

/// One quantity of one joint beyond its limit during a run.
#[derive(Debug, Clone, PartialEq)]
pub struct Violation {
    /// The coordinate's name.
    pub coordinate: String,
    /// `position`, `velocity` or `effort`.
    pub quantity: &'static str,
    /// The limit passed: the bound of the range that was left, or the speed
    /// or effort limit \[rad, m, rad/s, m/s, N·m or N\].
    pub limit: f64,
    /// The value furthest beyond it (signed for positions, a magnitude otherwise).
    pub worst: f64,
    /// Time of the first sample beyond it \[s\].
    pub first: f64,
    /// Time of the last \[s\].
    pub last: f64,
    /// How many samples are beyond it.
    pub samples: usize,
}

/// Every limit the `samples` of a run at size preset `size` pass, in
/// coordinate order, then position, velocity, effort.
pub fn violations(layout: &Layout, size: usize, samples: &[Sample]) -> Vec<Violation> {
    let params = layout.parameter_values(size);
    let mut out = Vec::new();
    for (i, c) in layout.coordinates.iter().enumerate() {
        let Some(l) = &layout.joints[c.joint].limits else { continue };
        let eval = |e: &Option<crate::layout::ParamExpr>| e.as_ref().map(|e| e.eval(&params));
        let (lower, upper, velocity, effort) = (eval(&l.lower), eval(&l.upper), eval(&l.velocity), eval(&l.effort));
        // (quantity, limit, how far a sample is beyond it (> 0 when it is), the value reported).
        type Check<'a> = (&'static str, f64, Box<dyn Fn(&Sample) -> (f64, f64) + 'a>);
        let mut checks: Vec<Check<'_>> = Vec::new();
        if let Some(lo) = lower {
            checks.push(("position", lo, Box::new(move |s: &Sample| (lo - s.q[i], s.q[i]))));
        }
        if let Some(hi) = upper {
            checks.push(("position", hi, Box::new(move |s: &Sample| (s.q[i] - hi, s.q[i]))));
        }
        if let Some(v) = velocity {
            checks.push(("velocity", v, Box::new(move |s: &Sample| (s.qd[i].abs() - v, s.qd[i].abs()))));
        }
        if let Some(e) = effort {
            checks.push(("effort", e, Box::new(move |s: &Sample| (s.torque[5][i].abs() - e, s.torque[5][i].abs()))));
        }
        for (quantity, limit, beyond) in checks {
            let mut v: Option<Violation> = None;
            let mut furthest = 0.0;
            for s in samples {
                let (by, value) = beyond(s);
                if by <= 0.0 {
                    continue;
                }
                let entry = v.get_or_insert(Violation {
                    coordinate: c.name.clone(),
                    quantity,
                    limit,
                    worst: value,
                    first: s.t,
                    last: s.t,
                    samples: 0,
                });
                entry.last = s.t;
                entry.samples += 1;
                if by > furthest {
                    furthest = by;
                    entry.worst = value;
                }
            }
            out.extend(v);
        }
    }
    out
}
