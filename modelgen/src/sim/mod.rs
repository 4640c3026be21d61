//! Rehabilitation exercises and their simulation on a model (the paper's
//! Figs. 10, 21–23): see [`exercise`] for the file format and [`run`] for the
//! control modes.

pub mod bounds;
pub mod combined;
pub mod exercise;
pub mod fourier_segment;
pub mod grip;
mod implicit;
pub mod joint_limits;
pub mod run;
mod sample;

pub use exercise::Exercise;
pub use run::{patient_force_applied, simulate, simulate_with, Integrator, Mode, Options, Run, Sample, Summary};
