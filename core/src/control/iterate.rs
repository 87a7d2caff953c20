//! The thesis' iterative weighting procedure (§4.5.2), automated: starting from given weights,
//! raise μ_i of every variant that is not better than passive and re-solve, until all 4 + 2N
//! (14 for five axles) improve or an iteration bound is reached.
//!
//! One step: μ_i ← f μ_i for every i with E\[z_i²\] ≥ E\[z_i²\]_passive (f = `factor`, default
//! 1.5), then every μ is scaled by one number so that the passive weighted cost
//! Σ μ_i E\[z_i²\]_passive keeps its starting value. Scaling all μ together is the same as
//! dividing ρ by that number; without the rescaling the raised weights would make control ever
//! cheaper, and with cheap control (table-4.1 weights, ρ = 1e-8) the worse set just moves from
//! variant to variant. With it, the thesis-optimum preset reaches all 14 improved within about
//! ten steps for ρ from 1e-12 to 1e-6. The procedure also stops before a step that would take
//! a weight out of its accepted range ([`super::weights::mu_range`]). The result lists every
//! step's weights and improvements, and says why it stopped.

use serde::Serialize;

use crate::error::{number, Error, Result};

use super::weights::ControlWeights;

/// Most re-solves accepted for `max_iterations`.
pub const MAX_TUNE_ITERATIONS: usize = 200;

/// Bounds and step of the procedure.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct TuneSpec {
    /// Most re-solves after the first design (1..=[`MAX_TUNE_ITERATIONS`]).
    pub max_iterations: usize,
    /// Factor f > 1 (at most 10) applied to the weights of the variants not improved.
    pub factor: f64,
}

impl Default for TuneSpec {
    fn default() -> Self {
        TuneSpec {
            max_iterations: 30,
            factor: 1.5,
        }
    }
}

impl TuneSpec {
    /// Checks the bounds; `field` is e.g. `control.tune`.
    pub fn validate(&self, field: &str) -> Result<()> {
        if !(1..=MAX_TUNE_ITERATIONS).contains(&self.max_iterations) {
            return Err(Error::invalid(
                format!("{field}.max_iterations"),
                format!(
                    "{} is outside the allowed range 1 to {MAX_TUNE_ITERATIONS}",
                    self.max_iterations
                ),
            ));
        }
        if !(self.factor.is_finite() && self.factor > 1.0 && self.factor <= 10.0) {
            return Err(Error::invalid(
                format!("{field}.factor"),
                format!(
                    "{} must be greater than 1 and at most 10",
                    number(self.factor)
                ),
            ));
        }
        Ok(())
    }
}

/// One design of the procedure.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct TuningStep {
    /// μ used in this step.
    pub weights: Vec<f64>,
    /// 100 (1 − E\[z_i²\] / E\[z_i²\]_passive).
    pub improvement_percent: Vec<f64>,
}

/// The procedure's record.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Tuning {
    /// Every design, the starting weights first.
    pub steps: Vec<TuningStep>,
    /// True if the last step improves every variant.
    pub all_improved: bool,
    /// Why the procedure stopped.
    pub message: String,
}

impl Tuning {
    /// The weights of the last step.
    pub fn final_weights(&self) -> Vec<f64> {
        self.steps
            .last()
            .map(|s| s.weights.clone())
            .unwrap_or_default()
    }
}

/// 100 (1 − closed / passive) for each of the performance variables (as many as `passive`).
pub fn improvement_percent(closed: &[f64], passive: &[f64]) -> Vec<f64> {
    passive
        .iter()
        .zip(closed)
        .map(|(p, c)| 100.0 * (1.0 - c / p))
        .collect()
}

/// Runs the procedure from `start`; `closed_loop_mean_squares` designs and evaluates the
/// controller of given weights (its first 4 + 2N values are used), `passive` holds the passive
/// mean squares of the 4 + 2N performance variables.
pub fn tune_weights(
    start: &ControlWeights,
    passive: &[f64],
    spec: &TuneSpec,
    mut closed_loop_mean_squares: impl FnMut(&ControlWeights) -> Result<Vec<f64>>,
) -> Result<Tuning> {
    spec.validate("control.tune")?;
    let passive_cost = |mu: &[f64]| -> f64 { mu.iter().zip(passive).map(|(m, p)| m * p).sum() };
    let target = passive_cost(&start.mu);
    let count = start.mu.len();
    let mut weights = start.clone();
    let mut steps = Vec::new();
    loop {
        let closed = closed_loop_mean_squares(&weights)?;
        let improvement = improvement_percent(&closed, passive);
        let worse: Vec<usize> = (0..count).filter(|&i| improvement[i] <= 0.0).collect();
        steps.push(TuningStep {
            weights: weights.mu.clone(),
            improvement_percent: improvement,
        });
        if worse.is_empty() {
            let message = format!(
                "all {count} variants improve after {} re-solves",
                steps.len() - 1
            );
            return Ok(Tuning {
                steps,
                all_improved: true,
                message,
            });
        }
        if steps.len() > spec.max_iterations {
            let names: Vec<String> = worse.iter().map(|i| format!("z{}", i + 1)).collect();
            return Ok(Tuning {
                steps,
                all_improved: false,
                message: format!(
                    "stopped after {} re-solves (max_iterations) with {} still not better than passive",
                    spec.max_iterations,
                    names.join(", ")
                ),
            });
        }
        let mut next = weights;
        for &i in &worse {
            next.mu[i] *= spec.factor;
        }
        let scale = target / passive_cost(&next.mu);
        for m in &mut next.mu {
            *m *= scale;
        }
        if let Err(Error::Invalid { field, .. }) = next.validate("control", start.rho.len()) {
            let message = format!(
                "stopped after {} re-solves: the next step would take {field} out of its accepted range",
                steps.len() - 1
            );
            return Ok(Tuning {
                steps,
                all_improved: false,
                message,
            });
        }
        weights = next;
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::variables::performance_count;

    /// A weight at the top of its range that the next step would raise further: the procedure
    /// stops there and says which weight, instead of designing with a refused weight.
    #[test]
    fn stops_before_a_weight_leaves_its_range() {
        let variables = performance_count(5);
        let mut mu = vec![1.0; variables];
        mu[0] = super::super::weights::MU_RANGE_ACCELERATION.1;
        let start = ControlWeights {
            mu,
            rho: vec![1e-8; 5],
        };
        let passive = vec![1.0; variables];
        let mut closed = vec![0.5; variables];
        closed[0] = 2.0;
        let tuning = tune_weights(&start, &passive, &TuneSpec::default(), |_| {
            Ok(closed.to_vec())
        })
        .unwrap();
        assert!(!tuning.all_improved);
        assert_eq!(tuning.steps.len(), 1);
        assert_eq!(
            tuning.message,
            "stopped after 0 re-solves: the next step would take control.weights[0] out of its accepted range"
        );
    }
}
