//! How much of an H2 controller's promised improvement survives exact delays, for each Padé
//! order N of the road model it is designed on (docs/model.md §14.6): the controller of one
//! `control` spec is designed on Padé-N (its weights tuned there, if the spec asks), its design
//! model's own closed loop gives the promised improvement over the passive vehicle on the same
//! Padé-N road, and its loop on the truck with exact delays the improvement that survives,
//! against the passive truck with exact delays. The orders run in parallel
//! ([`crate::parallel::par_map`]).
//!
//! Per variable, the surviving fraction is exact / promised improvement, given where the
//! design promises an improvement (promised > 0); the performance index
//! J = Σ_i μ_i E\[z_i²\] (thesis Eq. 3.15, the 4 + 2N performance variables) summarises all of them.

use serde::Serialize;

use crate::error::{Error, Result};
use crate::linalg::delayed::DelayedInputs;
use crate::model::inputs::{InputModel, RoadInput};
use crate::model::mechanics::Mechanics;
use crate::model::road::Road;
use crate::model::state_space::{delayed_wheel_inputs, state_space};
use crate::model::variables::performance_count;
use crate::model::vehicle::Vehicle;
use crate::parallel::par_map;

use super::h2::Measurements;
use super::iterate::improvement_percent;
use super::outcome::{design_and_evaluate_exactly, ExactPlant};
use super::spec::ControlSpec;

/// One design order: the promise of the Padé-N design model and what survives exactly.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct DesignOrderRow {
    /// The design model's road: `{"pade": N}` (`"pade1"` for N = 1).
    pub design_inputs: InputModel,
    /// μ of the design (after tuning on this design model, if asked).
    pub weights: Vec<f64>,
    /// 100 (1 − E\[z_i²\] / E\[z_i²\]_passive) on the design model, %.
    pub promised_improvement_percent: Vec<f64>,
    /// The same on the truck with exact delays, %.
    pub exact_improvement_percent: Vec<f64>,
    /// exact / promised improvement where the design promises one (> 0), else None.
    pub surviving_fraction: Vec<Option<f64>>,
    /// Improvement of J = Σ μ_i E\[z_i²\] over passive on the design model, %.
    pub promised_index_improvement_percent: f64,
    /// The same with exact delays, %.
    pub exact_index_improvement_percent: f64,
    /// exact / promised improvement of J, where J is promised to improve, else None.
    pub surviving_index_fraction: Option<f64>,
    /// E\[u_j²\] on the design model and with exact delays, N² (one per axle).
    pub promised_actuator_mean_square_force_n2: Vec<f64>,
    pub exact_actuator_mean_square_force_n2: Vec<f64>,
}

/// The controller of one spec designed on each Padé order and evaluated with exact delays.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct DesignOrderSweep {
    pub measurements: Measurements,
    /// Sensor noise intensity v of V = v I.
    pub sensor_noise: f64,
    /// E\[z_i²\] of the passive truck with exact delays.
    pub exact_passive_mean_square: Vec<f64>,
    /// One row per design order, in the order asked.
    pub rows: Vec<DesignOrderRow>,
}

/// 100 (1 − J_closed / J_passive) with J = Σ μ_i E\[z_i²\].
fn index_improvement(mu: &[f64], closed: &[f64], passive: &[f64]) -> f64 {
    let j = |ms: &[f64]| -> f64 { mu.iter().zip(ms).map(|(m, e)| m * e).sum() };
    100.0 * (1.0 - j(closed) / j(passive))
}

/// exact / promised where something is promised.
fn fraction(exact: f64, promised: f64) -> Option<f64> {
    (promised > 0.0).then(|| exact / promised)
}

/// The H2 controller of `spec` (measuring LSM1 or LSM2) designed on Padé-N for every N of
/// `orders` and evaluated on `vehicle` at `speed_m_per_s` on `road` with exact delays.
pub fn design_order_sweep(
    vehicle: &Vehicle,
    road: Road,
    speed_m_per_s: f64,
    spec: &ControlSpec,
    orders: &[usize],
) -> Result<DesignOrderSweep> {
    spec.validate(vehicle.axle_count())?;
    spec.validate_with_inputs(InputModel::Exact)?;
    let Some((measurements, sensor_noise)) = spec.h2_measurements() else {
        return Err(Error::invalid(
            "control.kind",
            "the design-order sweep evaluates H2 controllers (lsm1 or lsm2)",
        ));
    };
    if orders.is_empty() {
        return Err(Error::invalid(
            "control.design_order_sweep",
            "needs at least one Padé order",
        ));
    }
    let input = |model| RoadInput::new(model, road, speed_m_per_s, vehicle);
    for (i, &n) in orders.iter().enumerate() {
        InputModel::Pade(n).validate(&format!("control.design_order_sweep[{i}]"))?;
    }
    let mech = Mechanics::new(vehicle);
    let exact = input(InputModel::Exact);
    let plant = delayed_wheel_inputs(&mech, &exact);
    let inputs = DelayedInputs::one_noise(&exact.delays_s);
    let passive = plant.delayed_covariance(&inputs)?.mean_squares;
    let exact_plant = ExactPlant {
        system: &plant,
        inputs: &inputs,
        passive_mean_squares: &passive,
    };
    let performance = performance_count(vehicle.axle_count());
    let passive = &passive[..performance];
    let rows = par_map(orders, |&n| {
        let design_inputs = InputModel::Pade(n);
        let design_ss = state_space(&mech, &input(design_inputs))?;
        let design_passive = design_ss.covariance()?.mean_squares;
        let e = design_and_evaluate_exactly(spec, &design_ss, &design_passive, &exact_plant)?;
        let design_passive = &design_passive[..performance];
        let promised = improvement_percent(&e.promised.mean_squares, design_passive);
        let exact = improvement_percent(&e.exact.mean_squares, passive);
        let mu = &e.weights.mu;
        let promised_index = index_improvement(mu, &e.promised.mean_squares, design_passive);
        let exact_index = index_improvement(mu, &e.exact.mean_squares, passive);
        let surviving_fraction = exact
            .iter()
            .zip(&promised)
            .map(|(e, p)| fraction(*e, *p))
            .collect();
        Ok(DesignOrderRow {
            design_inputs,
            weights: mu.clone(),
            promised_improvement_percent: promised,
            exact_improvement_percent: exact,
            surviving_fraction,
            promised_index_improvement_percent: promised_index,
            exact_index_improvement_percent: exact_index,
            surviving_index_fraction: fraction(exact_index, promised_index),
            promised_actuator_mean_square_force_n2: e.promised.actuator_mean_squares,
            exact_actuator_mean_square_force_n2: e.exact.actuator_mean_squares,
        })
    })?;
    Ok(DesignOrderSweep {
        measurements,
        sensor_noise,
        exact_passive_mean_square: passive.to_vec(),
        rows,
    })
}
