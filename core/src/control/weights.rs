//! Weights of the quadratic cost J = E[zᵀ Q z + uᵀ R u], Q = diag(μ_1..μ_14),
//! R = diag(ρ_1..ρ_5) (docs/model.md §10, thesis Eq. 4.11–4.14), and the thesis' weight presets:
//! `table-4.1` (μ_i = 1 / E\[z_i²\] of the passive vehicle with every k = 275 kN/m,
//! c = 35 kN·s/m) and `AS1` … `AS5` (Table 4.2, read from a damaged scan: shipped as presets,
//! not expected to reproduce Table 4.3). The numbers are those of `data/control-weights.json`.

use serde::Serialize;

use crate::error::{echo, number, Error, Result};
use crate::model::variables::PERFORMANCE_COUNT;
use crate::model::vehicle::AXLES;

/// Names of the weight presets.
pub const WEIGHT_PRESETS: [&str; 6] = ["table-4.1", "AS1", "AS2", "AS3", "AS4", "AS5"];
/// Smallest and largest accepted ρ (the range the Riccati solver is tested over).
pub const RHO_RANGE: (f64, f64) = (1e-12, 1e4);
/// Smallest and largest accepted μ of the four body accelerations, 1/(m/s²)² or 1/(rad/s²)².
pub const MU_RANGE_ACCELERATION: (f64, f64) = (1e-12, 1e6);
/// Smallest and largest accepted μ of the ten deflections, 1/m².
pub const MU_RANGE_DEFLECTION: (f64, f64) = (1e-12, 1e12);
/// Performance variables (the first ones) whose rows of D are non-zero: the accelerations.
const ACCELERATIONS: usize = 4;

/// The accepted range of μ_i (0-based `i`).
///
/// The gain depends only on the ratios of the weights (J and a positive multiple of it have
/// the same minimiser), so scaling Q and R together changes nothing, and the limits are limits
/// on ratios to ρ: an acceleration weight enters R̃ = R + Dᵀ Q D (D ≈ 1 / mass on the
/// acceleration rows); with ρ = 1e-12, μ_1 = 1e6 makes the condition number of R̃ 7.5e11 and
/// solves, μ_1 = 1e7 makes it 7.5e12 and no iterate meets the residual bound. Deflections do
/// not enter R̃; above 1e12 (with ρ = 1e-12) control is so cheap that the residual stalls.
/// For the thesis vehicle every combination of μ in these ranges with ρ in [`RHO_RANGE`]
/// solves (`tests/control.rs` designs the ends); a vehicle far from it may still meet a
/// numerical limit inside them, which is then reported as the Riccati solver's.
pub fn mu_range(i: usize) -> (f64, f64) {
    if i < ACCELERATIONS {
        MU_RANGE_ACCELERATION
    } else {
        MU_RANGE_DEFLECTION
    }
}

const WEIGHTS_JSON: &str = include_str!("../../data/control-weights.json");

/// Resolved weights: μ (one per performance variable) and ρ (one per actuator).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct ControlWeights {
    pub mu: [f64; PERFORMANCE_COUNT],
    pub rho: [f64; AXLES],
}

impl ControlWeights {
    /// Checks every μ_i within [`mu_range`] and ρ_j within [`RHO_RANGE`]; `field` prefixes
    /// the error paths (`control.weights[3]`, `control.rho[0]`).
    pub fn validate(&self, field: &str) -> Result<()> {
        for (i, &m) in self.mu.iter().enumerate() {
            let (lo, hi) = mu_range(i);
            if !(m.is_finite() && m >= lo && m <= hi) {
                let kind = if i < ACCELERATIONS {
                    "an acceleration"
                } else {
                    "a deflection"
                };
                return Err(Error::invalid(
                    format!("{field}.weights[{i}]"),
                    format!(
                        "{} is outside the allowed range {lo:e} to {hi:e} for the weight of {kind} (larger ratios to ρ are beyond double precision)",
                        number(m)
                    ),
                ));
            }
        }
        for (j, &r) in self.rho.iter().enumerate() {
            if !(r.is_finite() && r >= RHO_RANGE.0 && r <= RHO_RANGE.1) {
                return Err(Error::invalid(
                    format!("{field}.rho[{j}]"),
                    format!(
                        "{} is outside the allowed range {:e} to {:e} (ρ must be positive: only four rows of D are non-zero, so ρ = 0 is singular)",
                        number(r),
                        RHO_RANGE.0,
                        RHO_RANGE.1
                    ),
                ));
            }
        }
        Ok(())
    }
}

/// The μ of preset `name` (one of [`WEIGHT_PRESETS`]), or an error listing the presets.
pub fn preset_mu(name: &str, field: &str) -> Result<[f64; PERFORMANCE_COUNT]> {
    let data: serde_json::Value =
        serde_json::from_str(WEIGHTS_JSON).expect("control-weights.json is valid JSON");
    let values = match name {
        "table-4.1" => &data["table_4_1_mu"],
        other if WEIGHT_PRESETS.contains(&other) => {
            &data["table_4_2_weight_sets_ocr_damaged"][other]
        }
        other => {
            return Err(Error::invalid(
                field,
                format!(
                    "unknown weight preset {}; the presets are {} (or give 14 numbers)",
                    echo(other),
                    WEIGHT_PRESETS.join(", ")
                ),
            ))
        }
    };
    let mu: Vec<f64> = serde_json::from_value(values.clone()).expect("preset weights are numbers");
    Ok(mu.try_into().expect("presets have 14 weights"))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn presets_resolve_and_validate() {
        for name in WEIGHT_PRESETS {
            let mu = preset_mu(name, "w").unwrap();
            let w = ControlWeights {
                mu,
                rho: [1e-8; AXLES],
            };
            w.validate("control").unwrap();
        }
        assert_eq!(preset_mu("table-4.1", "w").unwrap()[0], 2.8752);
        assert_eq!(preset_mu("AS4", "w").unwrap()[8], 1.84);
        assert!(preset_mu("AS6", "control.weights")
            .unwrap_err()
            .to_string()
            .contains("control.weights"));
    }
}
