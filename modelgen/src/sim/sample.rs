//! One written sample of a simulation run: what `run` produces and `bounds`
//! checks, in a file of its own so that neither imports the other.

/// One written sample.
#[derive(Debug, Clone)]
pub struct Sample {
    /// Time \[s\].
    pub t: f64,
    /// Desired coordinates.
    pub q_desired: Vec<f64>,
    /// Actual coordinates, rates, accelerations.
    pub q: Vec<f64>,
    /// Rates.
    pub qd: Vec<f64>,
    /// Accelerations.
    pub qdd: Vec<f64>,
    /// Per point: position, velocity, acceleration (9 numbers).
    pub points: Vec<[f64; 9]>,
    /// Torque breakdown per joint: inertial, coriolis, gravity, friction, external, total.
    pub torque: [Vec<f64>; 6],
    /// The grasped object's quantities, for a layout with `grasp:`.
    pub grasp: Option<super::grip::GraspSample>,
}
