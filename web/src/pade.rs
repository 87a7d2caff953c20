//! Padé-1 against exact delays: core's Padé error table (Padé-1…10 and uncorrelated inputs
//! against exact-delay mean squares) and the PSDs of both input models for one scenario's
//! passive vehicle.

use truckride::analysis::scenario::Scenario;
use truckride::analysis::sweep::{pade_error_table, PadeErrorTable, SweepBase};
use truckride::analysis::{analyze, Analysis};
use truckride::model::inputs::InputModel;
use wasm_bindgen::prelude::*;

use crate::{js_error, parse_scenario};

/// The comparison of input models for one vehicle, road and speed.
#[wasm_bindgen]
pub struct PadeComparison {
    table: PadeErrorTable,
    pade1: Analysis,
    exact: Analysis,
}

impl PadeComparison {
    /// Compares the input models for the passive vehicle of `scenario` (its own input model and
    /// control are ignored: exact delays have no state-space form to control).
    pub fn create(scenario: &Scenario) -> truckride::Result<PadeComparison> {
        let with = |inputs| {
            analyze(&Scenario {
                inputs,
                control: None,
                ..scenario.clone()
            })
        };
        let base = SweepBase {
            vehicle: scenario.vehicle.clone(),
            road: scenario.road.resolve()?,
            speed_m_per_s: scenario.speed_m_per_s(),
            inputs: scenario.inputs,
        };
        Ok(PadeComparison {
            table: pade_error_table(&base)?,
            pade1: with(InputModel::Pade(1))?,
            exact: with(InputModel::Exact)?,
        })
    }
}

#[wasm_bindgen]
impl PadeComparison {
    /// Runs the comparison for `scenario_json`; throws the core's message on invalid input.
    #[wasm_bindgen(constructor)]
    pub fn new(scenario_json: &str) -> Result<PadeComparison, JsError> {
        let scenario = parse_scenario(scenario_json).map_err(js_error)?;
        PadeComparison::create(&scenario).map_err(js_error)
    }

    /// The error table as JSON: `exact` (mean squares of every variable) and `rows`, each with
    /// `inputs` (`pade1` … `pade10`, `uncorrelated`), `mean_squares` and `relative_error`.
    pub fn table(&self) -> String {
        serde_json::to_string(&self.table).expect("the table serializes")
    }

    /// The frequency grid of both PSDs, Hz.
    pub fn frequency_hz(&self) -> Vec<f64> {
        self.exact.frequency_hz.clone()
    }

    /// PSD per Hz of variable `index` with Padé-1 delays; empty for an index out of range.
    pub fn psd_pade1(&self, index: usize) -> Vec<f64> {
        self.pade1.psd.get(index).cloned().unwrap_or_default()
    }

    /// PSD per Hz of variable `index` with exact delays; empty for an index out of range.
    pub fn psd_exact(&self, index: usize) -> Vec<f64> {
        self.exact.psd.get(index).cloned().unwrap_or_default()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn table_rows_agree_with_analyses() {
        let c = PadeComparison::create(&Scenario::default()).unwrap();
        let table: serde_json::Value = serde_json::from_str(&c.table()).unwrap();
        assert_eq!(table["rows"][0]["inputs"], "pade1");
        assert_eq!(table["rows"].as_array().unwrap().len(), 11);
        // The Padé-1 row is the thesis' model, whose mean squares the Padé-1 analysis gives.
        for v in 0..14 {
            let row = table["rows"][0]["mean_squares"][v].as_f64().unwrap();
            assert!((row / c.pade1.mean_squares[v] - 1.0).abs() < 1e-12);
            let exact = table["exact"][v].as_f64().unwrap();
            assert!((exact / c.exact.mean_squares[v] - 1.0).abs() < 1e-12);
        }
        assert_eq!(c.psd_exact(0).len(), c.frequency_hz().len());
    }
}
