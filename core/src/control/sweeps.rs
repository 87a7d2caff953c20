//! Sweeps of the active suspension over the sensor noise intensity v and the actuator weight ρ
//! for each measurement set, with the full-state LQG alongside (the data of the thesis'
//! Figures 5.1–5.12): at each value, the improvement over passive of the 4 + 2N performance
//! variables and the actuator mean-square forces. K does not depend on the sensors: the
//! sensor-noise sweep solves the control Riccati equation once, the ρ sweep once per point; each
//! point solves one filter equation per set. The points run in parallel
//! (`crate::parallel::par_map`).

use serde::Serialize;

use crate::error::{Error, Result};

use crate::linalg::system::LinearSystem;
use crate::model::state_space::axles;
use crate::model::variables::performance_count;

use super::closed_loop::Performance;
use super::h2::{design_h2_with_gain, H2Spec, Measurements};
use super::iterate::improvement_percent;
use super::lqg::{lqg_closed_loop, lqg_gain};
use super::weights::ControlWeights;
use crate::linalg::riccati::RiccatiSolution;
use crate::parallel::par_map;

/// One controller's results along a sweep.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct SweepCurve {
    /// `None` for the full-state LQG, else the H2 measurement set.
    pub measurements: Option<Measurements>,
    /// `improvement_percent[point][variable]`.
    pub improvement_percent: Vec<Vec<f64>>,
    /// `actuator_mean_square_force_n2[point][actuator]`, N².
    pub actuator_mean_square_force_n2: Vec<Vec<f64>>,
    /// `actuator_rms_force_n[point][actuator]` = √E\[u²\], N.
    pub actuator_rms_force_n: Vec<Vec<f64>>,
}

/// A sweep of one parameter.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ControlSweep {
    /// `sensor_noise` or `rho`.
    pub parameter: &'static str,
    pub values: Vec<f64>,
    /// The full-state LQG first, then one curve per measurement set.
    pub curves: Vec<SweepCurve>,
}

fn check_values(field: &str, values: &[f64]) -> Result<()> {
    if values.is_empty() {
        return Err(Error::invalid(field, "needs at least one value"));
    }
    Ok(())
}

impl SweepCurve {
    fn new(measurements: Option<Measurements>) -> Self {
        SweepCurve {
            measurements,
            improvement_percent: Vec::new(),
            actuator_mean_square_force_n2: Vec::new(),
            actuator_rms_force_n: Vec::new(),
        }
    }

    /// The largest RMS actuator force at each point, N.
    pub fn largest_actuator_rms_force_n(&self) -> Vec<f64> {
        self.actuator_rms_force_n
            .iter()
            .map(|f| f.iter().copied().fold(0.0, f64::max))
            .collect()
    }

    fn push(&mut self, p: &Performance, passive: &[f64]) {
        self.improvement_percent
            .push(improvement_percent(&p.mean_squares, passive));
        self.actuator_mean_square_force_n2
            .push(p.actuator_mean_squares.clone());
        self.actuator_rms_force_n
            .push(p.actuator_mean_squares.iter().map(|m| m.sqrt()).collect());
    }
}

/// One sweep point: the full-state LQG of `weights` with its gain `control` (curve 0) and H2
/// with each set of `sets` at sensor noise `v` (curves 1..).
fn sweep_point(
    ss: &LinearSystem,
    weights: &ControlWeights,
    control: &RiccatiSolution,
    v: f64,
    sets: &[Measurements],
) -> Result<Vec<Performance>> {
    let mut performances = vec![lqg_closed_loop(ss, &control.gain).performance(weights)?];
    for &set in sets {
        let spec = H2Spec {
            weights: weights.clone(),
            measurements: set,
            sensor_noise: v,
        };
        performances
            .push(design_h2_with_gain(ss, &spec, &control.gain, control.report())?.performance);
    }
    Ok(performances)
}

/// The passive mean squares of the performance variables of `ss`.
fn passive_performance(ss: &LinearSystem) -> Result<Vec<f64>> {
    let mut ms = ss.covariance()?.mean_squares;
    ms.truncate(performance_count(axles(ss)));
    Ok(ms)
}

/// The curves of `sets` (LQG first) from the performances of every point.
fn curves(sets: &[Measurements], points: &[Vec<Performance>], passive: &[f64]) -> Vec<SweepCurve> {
    let mut curves: Vec<SweepCurve> = std::iter::once(None)
        .chain(sets.iter().copied().map(Some))
        .map(SweepCurve::new)
        .collect();
    for point in points {
        for (curve, p) in curves.iter_mut().zip(point) {
            curve.push(p, passive);
        }
    }
    curves
}

/// H2 results of `weights` for every sensor noise intensity in `noises` and set in `sets`.
pub fn sensor_noise_sweep(
    ss: &LinearSystem,
    weights: &ControlWeights,
    noises: &[f64],
    sets: &[Measurements],
) -> Result<ControlSweep> {
    check_values("sensor_noise", noises)?;
    let passive = passive_performance(ss)?;
    // K does not depend on the sensors: one control Riccati equation for the whole sweep.
    let control = lqg_gain(ss, weights)?;
    let points = par_map(noises, |&v| sweep_point(ss, weights, &control, v, sets))?;
    Ok(ControlSweep {
        parameter: "sensor_noise",
        values: noises.to_vec(),
        curves: curves(sets, &points, &passive),
    })
}

/// LQG and H2 results for every ρ in `rhos` (the same for all N actuators), weights `mu`,
/// sensor noise `sensor_noise`, sets `sets`.
pub fn rho_sweep(
    ss: &LinearSystem,
    mu: &[f64],
    rhos: &[f64],
    sensor_noise: f64,
    sets: &[Measurements],
) -> Result<ControlSweep> {
    check_values("rho", rhos)?;
    let passive = passive_performance(ss)?;
    let points = par_map(rhos, |&rho| {
        let weights = ControlWeights {
            mu: mu.to_vec(),
            rho: vec![rho; axles(ss)],
        };
        let control = lqg_gain(ss, &weights)?;
        sweep_point(ss, &weights, &control, sensor_noise, sets)
    })?;
    Ok(ControlSweep {
        parameter: "rho",
        values: rhos.to_vec(),
        curves: curves(sets, &points, &passive),
    })
}
