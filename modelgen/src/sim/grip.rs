//! The grasp along a simulation (the paper's eqs. 7–8, `model::grasp`): the
//! grip force the object needs at each sample, and whether a given grip
//! holds it.
//!
//! ## The grip
//! A gripper squeezes the object with a grip force `N` \[N\]: the mean of the
//! two jaws' normal forces, `(N_L + N_R) / 2`. The object's motion needs
//! `N_L − N_R = ΔN` (eq. 8's first row), so the less loaded jaw pushes with
//! `N − |ΔN| / 2`, and the object is held for every friction coefficient in
//! the layout's range when that is at least `N_min` (eq. 8's other rows and
//! Coulomb's law). The grip needed is therefore `N_min + |ΔN| / 2`; a grip
//! below it *may* slip (it does for the coefficients near μ_min), and a grip
//! whose less loaded jaw is below `sqrt(F_y² + F_z²) / μ_max` slips for every
//! coefficient.

use super::sample::Sample;
use crate::expr::ExprId;
use crate::model::GraspTerms;

/// The grasp quantities at one sample (see [`GraspTerms`] for each).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct GraspSample {
    /// The object's acceleration \[m/s²\], jaw frame.
    pub object_acceleration: [f64; 3],
    /// `[F_y, F_z]` each jaw supplies \[N\], jaw frame.
    pub friction_per_jaw: [f64; 2],
    /// `N_L − N_R` \[N\].
    pub normal_force_difference: f64,
    /// `N_min` \[N\]: the least normal force on the less loaded jaw.
    pub normal_force_min: f64,
    /// Below this on the less loaded jaw, the object slips for every μ \[N\].
    pub normal_force_slip: f64,
    /// `N_min / k` \[m\].
    pub squeeze_min: f64,
}

/// The column names of [`GraspSample::values`], with units.
pub const GRASP_COLUMNS: [&str; 9] = [
    "object_acceleration_x [m/s^2]",
    "object_acceleration_y [m/s^2]",
    "object_acceleration_z [m/s^2]",
    "friction_per_jaw_y [N]",
    "friction_per_jaw_z [N]",
    "normal_force_difference [N]",
    "normal_force_min [N]",
    "normal_force_slip [N]",
    "squeeze_min [m]",
];

impl GraspSample {
    /// The roots [`GraspSample::from_values`] reads, in its order.
    pub(crate) fn roots(terms: &GraspTerms) -> Vec<ExprId> {
        let mut out = terms.object_acceleration.to_vec();
        out.extend(terms.friction_per_jaw);
        out.extend([terms.normal_force_difference, terms.normal_force_min, terms.normal_force_slip, terms.squeeze_min]);
        out
    }

    /// The sample from the values of [`GraspSample::roots`].
    pub(crate) fn from_values(v: &[f64]) -> GraspSample {
        GraspSample {
            object_acceleration: [v[0], v[1], v[2]],
            friction_per_jaw: [v[3], v[4]],
            normal_force_difference: v[5],
            normal_force_min: v[6],
            normal_force_slip: v[7],
            squeeze_min: v[8],
        }
    }

    /// Every value, in [`GRASP_COLUMNS`] order.
    pub fn values(&self) -> [f64; 9] {
        let a = self.object_acceleration;
        let f = self.friction_per_jaw;
        [
            a[0],
            a[1],
            a[2],
            f[0],
            f[1],
            self.normal_force_difference,
            self.normal_force_min,
            self.normal_force_slip,
            self.squeeze_min,
        ]
    }

    /// The grip force (mean jaw normal force) that holds the object for
    /// every μ in the range: `N_min + |N_L − N_R| / 2` \[N\].
    pub fn grip_needed(&self) -> f64 {
        self.normal_force_min + self.normal_force_difference.abs() / 2.0
    }

    /// The grip force below which the object slips for every μ in the range.
    pub fn grip_slipping(&self) -> f64 {
        self.normal_force_slip + self.normal_force_difference.abs() / 2.0
    }
}

/// A given grip force checked along a run.
#[derive(Debug, Clone, PartialEq)]
pub struct SlipReport {
    /// The grip force \[N\] checked.
    pub grip: f64,
    /// The largest grip needed over the run \[N\] and its time \[s\].
    pub peak_grip_needed: (f64, f64),
    /// Samples where the grip is below the grip needed (the object may slip).
    pub may_slip_samples: usize,
    /// The first such time \[s\].
    pub first_may_slip: Option<f64>,
    /// Samples where the object slips whatever μ in the range.
    pub slip_samples: usize,
    /// The first such time \[s\].
    pub first_slip: Option<f64>,
}

impl SlipReport {
    /// Whether the grip is too low at any sample (for the worst μ).
    pub fn slips(&self) -> bool {
        self.may_slip_samples > 0
    }
}

/// The largest grip force needed over `samples` and its time, or `None`
/// for a run without grasp quantities.
pub fn peak_grip_needed(samples: &[Sample]) -> Option<(f64, f64)> {
    samples.iter().filter_map(|s| s.grasp.map(|g| (g.grip_needed(), s.t))).fold(None, |best, x| match best {
        Some(b) if b.0 >= x.0 => Some(b),
        _ => Some(x),
    })
}

/// `grip` \[N\] checked at every sample of a run with grasp quantities.
pub fn check_grip(samples: &[Sample], grip: f64) -> Option<SlipReport> {
    let peak_grip_needed = peak_grip_needed(samples)?;
    let mut report = SlipReport {
        grip,
        peak_grip_needed,
        may_slip_samples: 0,
        first_may_slip: None,
        slip_samples: 0,
        first_slip: None,
    };
    for s in samples {
        let Some(g) = s.grasp else { continue };
        if grip < g.grip_needed() {
            report.may_slip_samples += 1;
            report.first_may_slip.get_or_insert(s.t);
        }
        if grip < g.grip_slipping() {
            report.slip_samples += 1;
            report.first_slip.get_or_insert(s.t);
        }
    }
    Some(report)
}
