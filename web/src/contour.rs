//! The (k, c) contour map computed in steps: each call of [`ContourJob::step`] evaluates one
//! damping column of the grid with `truckride::analysis::sweep::sweep_suspensions`, so the page can draw
//! progress and stay responsive between calls.

use truckride::analysis::scenario::Scenario;
use truckride::analysis::studies::suspension_map::{explorable_ranges, SuspensionMapSpec};
use truckride::analysis::sweep::{grid_minima, sweep_suspensions, SweepBase};
use truckride::model::variables::variable_count;
use wasm_bindgen::prelude::*;

use crate::{js_error, parse_scenario};

/// A suspension grid being computed column by column.
#[wasm_bindgen]
pub struct ContourJob {
    base: SweepBase,
    axles: Vec<usize>,
    stiffness_n_per_m: Vec<f64>,
    damping_ns_per_m: Vec<f64>,
    /// `mean_squares[variable][k index][c index]` for the columns computed so far.
    mean_squares: Vec<Vec<Vec<f64>>>,
    columns_done: usize,
}

impl ContourJob {
    /// A job over the grid of `spec` for the scenario's vehicle, road, speed and input model.
    pub fn create(scenario: &Scenario, spec: &SuspensionMapSpec) -> truckride::Result<ContourJob> {
        spec.validate("contour", &scenario.vehicle)?;
        let nc = spec.damping_points;
        Ok(ContourJob {
            base: SweepBase::from_scenario(scenario)?,
            axles: spec.axles.clone(),
            stiffness_n_per_m: spec.stiffness_grid_n_per_m(),
            damping_ns_per_m: spec.damping_grid_ns_per_m(),
            mean_squares: vec![
                vec![Vec::with_capacity(nc); spec.stiffness_points];
                variable_count(scenario.vehicle.axle_count())
            ],
            columns_done: 0,
        })
    }

    /// Computes the next damping column; `Ok(true)` while columns remain.
    pub fn compute_column(&mut self) -> truckride::Result<bool> {
        if let Some(&c) = self.damping_ns_per_m.get(self.columns_done) {
            let column = sweep_suspensions(&self.base, &self.axles, &self.stiffness_n_per_m, &[c])?;
            for (variable, grid) in column.mean_squares.into_iter().enumerate() {
                for (ik, row) in grid.into_iter().enumerate() {
                    self.mean_squares[variable][ik].extend(row);
                }
            }
            self.columns_done += 1;
        }
        Ok(self.columns_done < self.damping_ns_per_m.len())
    }
}

#[wasm_bindgen]
impl ContourJob {
    /// A job over `nk` × `nc` evenly spaced points of [k_min, k_max] (N/m) × [c_min, c_max]
    /// (N·s/m) for the 0-based suspensions `axles` (see [`ContourJob::create`]).
    #[wasm_bindgen(constructor)]
    #[allow(clippy::too_many_arguments)]
    pub fn new(
        scenario_json: &str,
        axles: Vec<u32>,
        k_min: f64,
        k_max: f64,
        nk: usize,
        c_min: f64,
        c_max: f64,
        nc: usize,
    ) -> Result<ContourJob, JsError> {
        let scenario = parse_scenario(scenario_json).map_err(js_error)?;
        let spec = SuspensionMapSpec {
            axles: axles.into_iter().map(|a| a as usize).collect(),
            stiffness_n_per_m: [k_min, k_max],
            stiffness_points: nk,
            damping_ns_per_m: [c_min, c_max],
            damping_points: nc,
        };
        ContourJob::create(&scenario, &spec).map_err(js_error)
    }

    /// Computes the next damping column; returns true while columns remain.
    pub fn step(&mut self) -> Result<bool, JsError> {
        self.compute_column().map_err(js_error)
    }

    /// Number of damping columns computed so far.
    pub fn columns_done(&self) -> usize {
        self.columns_done
    }

    /// The grid stiffnesses, N/m.
    pub fn stiffness_n_per_m(&self) -> Vec<f64> {
        self.stiffness_n_per_m.clone()
    }

    /// The grid dampings, N·s/m.
    pub fn damping_ns_per_m(&self) -> Vec<f64> {
        self.damping_ns_per_m.clone()
    }

    /// Mean squares of `variable` on the computed columns, column after column:
    /// element `ic * nk + ik` is at `(k[ik], c[ic])`; empty for an index out of range.
    pub fn values(&self, variable: usize) -> Vec<f64> {
        let Some(grid) = self.mean_squares.get(variable) else {
            return Vec::new();
        };
        (0..self.columns_done)
            .flat_map(|ic| grid.iter().map(move |row| row[ic]))
            .collect()
    }

    /// The grid minimum of `variable` as JSON (`key`, `mean_square`, `stiffness_n_per_m`,
    /// `damping_ns_per_m`) once every column is computed; `null` before.
    pub fn minimum(&self, variable: usize) -> String {
        if self.columns_done < self.damping_ns_per_m.len() {
            return "null".into();
        }
        grid_minima(
            &self.mean_squares,
            &self.stiffness_n_per_m,
            &self.damping_ns_per_m,
        )
        .get(variable)
        .map(|m| serde_json::to_string(m).expect("a minimum serializes"))
        .unwrap_or_else(|| "null".into())
    }
}

/// The ranges of the suspension sliders and of the (k, c) map for the vehicle of
/// `scenario_json`, as JSON `{"stiffness_n_per_m": [min, max], "damping_ns_per_m": [min, max]}`
/// (N/m, N·s/m): its design ranges widened to hold its own suspensions, rounded to the slider
/// steps of 1000 N/m and 100 N·s/m.
#[wasm_bindgen]
pub fn suspension_ranges(scenario_json: &str) -> Result<String, JsError> {
    let scenario = parse_scenario(scenario_json).map_err(js_error)?;
    Ok(serde_json::to_string(&explorable_ranges(&scenario.vehicle)).expect("ranges serialize"))
}

/// The (k, c) map the report draws for `scenario_json`, as JSON: `axles` (0-based),
/// `stiffness_n_per_m` and `damping_ns_per_m` ([min, max]) and the points per axis.
#[wasm_bindgen]
pub fn default_contour_map(scenario_json: &str) -> Result<String, JsError> {
    let s = parse_scenario(scenario_json).map_err(js_error)?;
    let spec = SuspensionMapSpec::design_ranges(&s.vehicle);
    Ok(serde_json::to_string(&spec).expect("a map spec serializes"))
}

#[cfg(test)]
mod tests {
    use super::*;
    use truckride::analysis::analyze;

    fn spec(axles: &[usize], k: [f64; 2]) -> SuspensionMapSpec {
        SuspensionMapSpec {
            axles: axles.to_vec(),
            stiffness_n_per_m: k,
            stiffness_points: 3,
            damping_ns_per_m: [1e4, 3e4],
            damping_points: 2,
        }
    }

    #[test]
    fn columns_match_single_analyses() {
        let scenario = Scenario::default();
        let mut job = ContourJob::create(&scenario, &spec(&[0, 1, 2, 3, 4], [1e5, 3e5])).unwrap();
        assert_eq!(job.values(0), Vec::<f64>::new());
        assert!(job.compute_column().unwrap());
        assert!(!job.compute_column().unwrap());
        assert!(!job.compute_column().unwrap());
        let values = job.values(0);
        assert_eq!(values.len(), 6);
        // Element ic * nk + ik is at (k[ik], c[ic]): check (3e5, 3e4) against a full analysis.
        let mut s = scenario.clone();
        s.vehicle.set_suspension(&[0, 1, 2, 3, 4], 3e5, 3e4);
        let direct = analyze(&s).unwrap().mean_squares[0];
        assert!((values[5] / direct - 1.0).abs() < 1e-12);
        let min: serde_json::Value = serde_json::from_str(&job.minimum(0)).unwrap();
        let smallest = values.iter().cloned().fold(f64::INFINITY, f64::min);
        assert_eq!(min["mean_square"].as_f64().unwrap(), smallest);
    }

    #[test]
    fn bad_grids_are_errors() {
        let s = Scenario::default();
        assert!(ContourJob::create(&s, &spec(&[], [1e5, 3e5])).is_err());
        let e = ContourJob::create(&s, &spec(&[5], [1e5, 3e5]))
            .err()
            .unwrap();
        assert!(e.to_string().contains("contour.axles"), "{e}");
        let e = ContourJob::create(&s, &spec(&[0], [3e5, 1e5]))
            .err()
            .unwrap();
        assert!(e.to_string().contains("contour.stiffness"), "{e}");
        let r: serde_json::Value =
            serde_json::from_str(&suspension_ranges(r#"{"vehicle": "thesis-optimum"}"#).unwrap())
                .unwrap();
        assert_eq!(r["damping_ns_per_m"][1], 59_000.0);
    }
}
