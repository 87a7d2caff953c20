//! Warnings where a result rests on a linear-model assumption that the result itself shows to
//! fail (listed in `results.json` and on the report page): each a short sentence naming the
//! axle or suspension, the quantity and its value.
//!
//! - A wheel lifts off when the Gaussian tire force falls below −F_static: above a 1 %
//!   probability (DLC above 0.43; already 0.13 % at DLC = 1/3) the model's tire, which pulls
//!   on the road as readily as it pushes, no longer describes the truck.
//! - A suspension has a travel of [`SUSPENSION_TRAVEL_M`] (0.15 m, the upper end of the
//!   static-deflection window of thesis Table 3.2) before its stops: a static deflection beyond
//!   it, or a dynamic one whose 3 × RMS exceeds it (stops reached more than 0.3 % of the time),
//!   leaves the linear spring.

use crate::analysis::road_damage::AxleRoadDamage;
use crate::model::statics::StaticState;

/// Lift-off probability above which a warning is given.
pub const LIFT_OFF_WARNING_PROBABILITY: f64 = 0.01;
/// Travel of every suspension before its stops, m.
pub const SUSPENSION_TRAVEL_M: f64 = 0.15;

/// The warnings of one result: `axles` its pavement loading, `statics` the static state and
/// `rms_suspension_deflection_m` the RMS deflection of each suspension.
pub fn warnings(
    axles: &[AxleRoadDamage],
    statics: &StaticState,
    rms_suspension_deflection_m: &[f64],
) -> Vec<String> {
    let mut out = Vec::new();
    for a in axles {
        if a.lift_off_probability > LIFT_OFF_WARNING_PROBABILITY {
            out.push(format!(
                "axle {}: the wheel lifts off the road {:.1} % of the time (dynamic load coefficient {:.3}); the linear tire model, which also pulls on the road, does not hold above {} %",
                a.axle,
                100.0 * a.lift_off_probability,
                a.dlc,
                100.0 * LIFT_OFF_WARNING_PROBABILITY
            ));
        }
    }
    for (i, d) in statics.suspension_deflection_m.iter().enumerate() {
        if *d > SUSPENSION_TRAVEL_M {
            out.push(format!(
                "suspension {}: static deflection {d:.3} m exceeds the {SUSPENSION_TRAVEL_M} m suspension travel; the suspension would rest on its stops",
                i + 1
            ));
        }
    }
    for (i, rms) in rms_suspension_deflection_m.iter().enumerate() {
        if 3.0 * rms > SUSPENSION_TRAVEL_M {
            out.push(format!(
                "suspension {}: RMS deflection {rms:.3} m, 3 × RMS beyond the {SUSPENSION_TRAVEL_M} m suspension travel; the suspension would reach its stops more than 0.3 % of the time",
                i + 1
            ));
        }
    }
    out
}
