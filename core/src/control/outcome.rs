//! The active suspension of a scenario: designs the controller its `control` field asks for
//! (tuning the weights first if asked), and collects what `results.json` reports — variants,
//! passive mean squares, improvements, actuator forces, gains, closed-loop modes, residuals,
//! and the closed loop's mean squares and PSDs of every response variable.

use nalgebra::DMatrix;
use serde::Serialize;

use crate::error::Result;
use crate::linalg::system::LinearSystem;
use crate::model::frequency::psd_peaks;
use crate::model::seat::{seat_filters, SeatMeanSquares};
use crate::model::state_space::axles;
use crate::model::variables::performance_count;

use super::closed_loop::{ClosedLoop, Performance};
use super::h2::{design_h2, H2Spec, Measurements};
use super::iterate::{improvement_percent, tune_weights, Tuning};
use super::lqg::design_lqg;
use super::spec::{ControlKind, ControlSpec};
use super::weights::ControlWeights;
use crate::linalg::eigen::Pole;
use crate::linalg::riccati::RiccatiReport;

/// The `control` section of `results.json`, plus the closed loop's mean squares and PSDs
/// (which `results.json` shows in place of the passive ones).
#[derive(Debug, Clone, Serialize)]
pub struct ControlOutcome {
    /// `lqg` or `h2`.
    pub kind: &'static str,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub measurements: Option<Measurements>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub sensor_noise: Option<f64>,
    /// μ used (after tuning, the weights it found), one per performance variable (4 + 2N).
    pub weights: Vec<f64>,
    /// ρ used, one per actuator (N).
    pub rho: Vec<f64>,
    /// μ_i E\[z_i²\], closed loop.
    pub variants: Vec<f64>,
    /// E\[z_i²\] of the passive vehicle.
    pub passive_mean_square: Vec<f64>,
    /// 100 (1 − E\[z_i²\] / E\[z_i²\]_passive): positive is better than passive.
    pub improvement_percent: Vec<f64>,
    /// E\[u_j²\], N².
    pub actuator_mean_square_force_n2: Vec<f64>,
    /// √E\[u_j²\], the RMS actuator forces, N.
    pub actuator_rms_force_n: Vec<f64>,
    /// ρ_j E\[u_j²\].
    pub actuator_variants: Vec<f64>,
    /// K (N × states): u = −K x (LQG) or u = −K x̂ (H2).
    pub gain: Vec<Vec<f64>>,
    /// Kalman gain L (states × measurements), H2 only.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub filter_gain: Option<Vec<Vec<f64>>>,
    /// Eigenvalues of the closed loop (n or 2n states; 23 or 46 for the thesis vehicle).
    pub closed_loop_modes: Vec<Pole>,
    pub control_riccati: RiccatiReport,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub filter_riccati: Option<RiccatiReport>,
    /// Relative residual of the closed-loop covariance.
    pub covariance_residual: f64,
    /// The iterative weighting procedure, if asked for.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub tuning: Option<Tuning>,
    /// E\[z²\] of every response variable (4 + 4N + 2), closed loop.
    #[serde(skip)]
    pub mean_squares: Vec<f64>,
    /// Closed-loop PSD per Hz of every variable on the scenario's grid: `psd\[variable\][point]`.
    #[serde(skip)]
    pub psd: Vec<Vec<f64>>,
    #[serde(skip)]
    pub psd_peaks_hz: Vec<Vec<f64>>,
    /// a_wz², a_wx², pitch a_w² at the driver's seat, closed loop.
    #[serde(skip)]
    pub seat_mean_squares: SeatMeanSquares,
    /// Closed-loop PSD at each of those peaks, in the variable's PSD unit.
    #[serde(skip)]
    pub psd_peak_heights: Vec<Vec<f64>>,
}

fn rows(m: &DMatrix<f64>) -> Vec<Vec<f64>> {
    m.row_iter().map(|r| r.iter().copied().collect()).collect()
}

struct Designed {
    closed_loop: ClosedLoop,
    performance: Performance,
    gain: DMatrix<f64>,
    filter_gain: Option<DMatrix<f64>>,
    control_riccati: RiccatiReport,
    filter_riccati: Option<RiccatiReport>,
}

fn design(ss: &LinearSystem, kind: ControlKind, weights: &ControlWeights) -> Result<Designed> {
    Ok(match kind {
        ControlKind::Lqg => {
            let d = design_lqg(ss, weights)?;
            Designed {
                closed_loop: d.closed_loop,
                performance: d.performance,
                gain: d.gain,
                filter_gain: None,
                control_riccati: d.riccati,
                filter_riccati: None,
            }
        }
        ControlKind::H2 {
            measurements,
            sensor_noise,
        } => {
            let spec = H2Spec {
                weights: weights.clone(),
                measurements,
                sensor_noise,
            };
            let d = design_h2(ss, &spec)?;
            Designed {
                closed_loop: d.closed_loop,
                performance: d.performance,
                gain: d.gain,
                filter_gain: Some(d.filter_gain),
                control_riccati: d.control_riccati,
                filter_riccati: Some(d.filter_riccati),
            }
        }
    })
}

/// Designs and evaluates the controller of `spec` for `ss`; `passive_mean_squares` are the
/// passive vehicle's (at least the 4 + 2N performance variables), `frequency_hz` the PSD grid.
pub fn evaluate_control(
    spec: &ControlSpec,
    ss: &LinearSystem,
    passive_mean_squares: &[f64],
    frequency_hz: &[f64],
) -> Result<ControlOutcome> {
    let axles = axles(ss);
    spec.validate(axles)?;
    let passive = &passive_mean_squares[..performance_count(axles)];
    let mut weights = spec.weights(axles, passive)?;
    let tuning = match &spec.tune {
        Some(t) => {
            let tuning = tune_weights(&weights, passive, t, |w| {
                Ok(design(ss, spec.kind, w)?.performance.mean_squares)
            })?;
            weights.mu = tuning.final_weights();
            Some(tuning)
        }
        None => None,
    };
    let d = design(ss, spec.kind, &weights)?;
    let psd = d.closed_loop.psd(frequency_hz)?;
    let seat = d
        .closed_loop
        .system
        .with_output_filters(&seat_filters(axles))
        .covariance()?;
    let seat_values = &seat.mean_squares[d.closed_loop.system.outputs()..];
    let (psd_peaks_hz, psd_peak_heights) = psd
        .iter()
        .map(|s| {
            let p = psd_peaks(frequency_hz, s);
            (p.frequency_hz, p.height)
        })
        .unzip();
    let (measurements, sensor_noise) = match spec.kind {
        ControlKind::Lqg => (None, None),
        ControlKind::H2 {
            measurements,
            sensor_noise,
        } => (Some(measurements), Some(sensor_noise)),
    };
    let p = &d.performance;
    Ok(ControlOutcome {
        kind: spec.kind_key(),
        measurements,
        sensor_noise,
        weights: weights.mu,
        rho: weights.rho,
        variants: p.variants.clone(),
        passive_mean_square: passive.to_vec(),
        improvement_percent: improvement_percent(&p.mean_squares, passive),
        actuator_mean_square_force_n2: p.actuator_mean_squares.clone(),
        actuator_rms_force_n: p.actuator_mean_squares.iter().map(|m| m.sqrt()).collect(),
        actuator_variants: p.actuator_variants.clone(),
        gain: rows(&d.gain),
        filter_gain: d.filter_gain.as_ref().map(rows),
        closed_loop_modes: d.closed_loop.modes()?,
        control_riccati: d.control_riccati,
        filter_riccati: d.filter_riccati,
        covariance_residual: p.covariance_residual,
        tuning,
        mean_squares: p.mean_squares.clone(),
        psd,
        psd_peaks_hz,
        seat_mean_squares: SeatMeanSquares::from_slice(seat_values),
        psd_peak_heights,
    })
}
