//! The `motors:` entries of an identified file applied to a layout: each
//! replaces the rotor inertia and the motor-side friction coefficients of one
//! joint's motor (its gear ratio and smoothing scale stay the layout's). A
//! motor without friction in the layout takes zero friction coefficients
//! only; every joint with a motor must be listed once.

use super::Identified;
use crate::error::{Error, Result, Site};
use crate::layout::{Layout, ParamExpr};
use std::collections::HashMap;

/// Replaces the motor values of `out` by `id`'s; `site` locates a key path.
pub(super) fn apply(out: &mut Layout, id: &Identified, site: &dyn Fn(&str) -> Site) -> Result<()> {
    let with_motor: Vec<String> = out.joints.iter().filter(|j| j.motor.is_some()).map(|j| j.name.clone()).collect();
    let known: Vec<&str> = with_motor.iter().map(String::as_str).collect();
    let mut seen: HashMap<usize, usize> = HashMap::new();
    for (k, m) in id.motors.iter().enumerate() {
        let path = format!("motors[{k}].joint");
        let Some(j) = out.joints.iter().position(|joint| joint.name == m.joint) else {
            return Err(Error::Unknown {
                site: site(&path),
                what: "joint",
                name: m.joint.clone(),
                known: known.join(", "),
                hint: super::apply::guess(&m.joint, &known, "name a joint whose module has `motor:`"),
            });
        };
        let Some(motor) = &mut out.joints[j].motor else {
            return Err(Error::IdentifiedNoMotor { site: site(&path), joint: m.joint.clone() });
        };
        if let Some(first) = seen.insert(j, k) {
            return Err(Error::Duplicate {
                site: site(&path),
                what: "motor entry",
                name: m.joint.clone(),
                first_line: site(&format!("motors[{first}].joint")).line,
            });
        }
        motor.rotor_inertia = ParamExpr::Number(m.rotor_inertia);
        match &mut motor.friction {
            Some(f) => {
                f.viscous = ParamExpr::Number(m.viscous);
                f.coulomb = ParamExpr::Number(m.coulomb);
            }
            None if m.viscous == 0.0 && m.coulomb == 0.0 => {}
            None => {
                return Err(Error::IdentifiedNoFriction {
                    site: site(&format!("motors[{k}].viscous")),
                    joint: m.joint.clone(),
                })
            }
        }
    }
    if let Some(name) = known.iter().find(|n| !id.motors.iter().any(|m| m.joint == **n)) {
        return Err(Error::IdentifiedMissing {
            site: site("motors"),
            what: "joint with a motor",
            name: name.to_string(),
            hint: format!("add `- {{ joint: {name}, rotor_inertia: …, viscous: …, coulomb: … }}`"),
        });
    }
    Ok(())
}
