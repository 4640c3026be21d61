//! modelgen: closed-form kinematics of modular robot arms, generated from YAML.
pub mod expr;
