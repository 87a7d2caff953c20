//! The `results.json` document: the resolved scenario and every result of the analysis, with
//! units in the field names or beside the values. Its schema is documented in `docs/results.md`.

use serde::Serialize;

use crate::analysis::{Analysis, MeanSquareMethod};
use crate::modes::Mode;
use crate::scenario::Scenario;
use crate::variables::variable_infos;
use crate::vehicle::AXLES;

/// One response variable in `results.json`.
#[derive(Debug, Clone, Serialize)]
pub struct VariableResult {
    pub key: String,
    pub name: String,
    pub unit: String,
    pub mean_square_unit: String,
    pub psd_unit: String,
    pub mean_square: f64,
    pub rms: f64,
    /// PSD per Hz on `frequency_hz`.
    pub psd: Vec<f64>,
    pub psd_peaks_hz: Vec<f64>,
}

/// The whole `results.json`.
#[derive(Debug, Clone, Serialize)]
pub struct Results {
    pub scenario: Scenario,
    pub modes: Vec<Mode>,
    pub frequency_hz: Vec<f64>,
    pub mean_square_method: MeanSquareMethod,
    /// Lyapunov relative residual, or largest relative error estimate of the PSD integral.
    pub mean_square_accuracy: f64,
    pub variables: Vec<VariableResult>,
    pub static_deflection_m: [f64; AXLES],
    pub static_tire_load_n: [f64; AXLES],
    pub dynamic_load_coefficient: [f64; AXLES],
}

impl Results {
    /// The document for `analysis`.
    pub fn new(analysis: &Analysis) -> Self {
        let variables = variable_infos()
            .into_iter()
            .enumerate()
            .map(|(i, info)| VariableResult {
                key: info.key,
                name: info.name,
                unit: info.unit.into(),
                mean_square_unit: info.mean_square_unit.into(),
                psd_unit: info.psd_unit.into(),
                mean_square: analysis.mean_squares[i],
                rms: analysis.mean_squares[i].sqrt(),
                psd: analysis.psd[i].clone(),
                psd_peaks_hz: analysis.psd_peaks_hz[i].clone(),
            })
            .collect();
        Results {
            scenario: analysis.scenario.clone(),
            modes: analysis.modes.clone(),
            frequency_hz: analysis.frequency_hz.clone(),
            mean_square_method: analysis.mean_square_method,
            mean_square_accuracy: analysis.mean_square_accuracy,
            variables,
            static_deflection_m: analysis.statics.suspension_deflection_m,
            static_tire_load_n: analysis.statics.tire_load_n,
            dynamic_load_coefficient: analysis.dynamic_load_coefficient,
        }
    }
}
