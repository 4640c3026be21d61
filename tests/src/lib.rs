//! Integration-test support: an independent numeric reference for kinematics
//! and dynamics that shares no code with modelgen's symbolic path.
pub mod adapter;
pub mod reference;
pub mod standard_torque;
