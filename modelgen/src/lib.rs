//! modelgen: closed-form kinematics of modular robot arms, generated from YAML.
pub mod error;
pub mod expr;
pub mod layout;
pub mod model;

pub use error::{Error, Result, Site};
pub use layout::Layout;
