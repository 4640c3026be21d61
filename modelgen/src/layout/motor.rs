//! A module's `motor:` block: the rotor inertia `I_m` \[kg·m²\] (≥ 0), the
//! gear ratio `k` (> 0: motor turns per joint turn; its sign would not change
//! the joint-side model, which reads `k²` and `k s(k q̇)`), and the motor-side
//! friction in motor units, each a number or an expression over parameters
//! (so a value per size preset). What they add to the dynamics is on
//! [`Motor`].

use super::checker::Checker;
use super::raw::RawMotor;
use super::Motor;
use crate::error::Result;

/// Reads the `motor:` block at `path`.
pub(super) fn read(ctx: &Checker<'_>, path: &str, raw: &RawMotor) -> Result<Motor> {
    let rotor_inertia = ctx.non_negative(
        &format!("{path}.rotor_inertia"),
        &raw.rotor_inertia,
        "a rotor inertia is zero or positive [kg·m²]",
    )?;
    let gear_ratio = ctx.positive(
        &format!("{path}.gear_ratio"),
        &raw.gear_ratio,
        "the gear ratio is positive: motor turns per joint turn (e.g. 100 for a 100:1 gearbox; 1 for a direct drive)",
    )?;
    let friction =
        raw.friction.as_ref().map(|f| super::expand::friction_of(ctx, &format!("{path}.friction"), f)).transpose()?;
    Ok(Motor { rotor_inertia, gear_ratio, friction })
}
