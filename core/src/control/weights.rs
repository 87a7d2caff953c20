//! Weights of the quadratic cost J = E[zᵀ Q z + uᵀ R u], Q = diag(μ_1..μ_{4+2N}),
//! R = diag(ρ_1..ρ_N) (docs/model.md §10, thesis Eq. 4.11–4.14), and the weight presets:
//!
//! - `table-4.1` (μ_i = 1 / E\[z_i²\] of the thesis' passive vehicle with every k = 275 kN/m,
//!   c = 35 kN·s/m) and `AS1` … `AS5` (Table 4.2, read from a damaged scan: shipped as presets,
//!   not expected to reproduce Table 4.3), the numbers of `data/control-weights.json`. They have
//!   14 weights, one per performance variable of a five-axle vehicle, and exist for five-axle
//!   vehicles only.
//! - `equal`: μ_i = 1 / E\[z_i²\] of the passive vehicle on the scenario's road and speed, so that
//!   every variant of the passive vehicle equals 1 — the rule by which the thesis built
//!   Table 4.1 (Eq. 4.48), for any layout. The default for vehicles without five axles.

use serde::Serialize;

use crate::error::{echo, number, Error, Result};
use crate::model::variables::performance_count;

/// The thesis' weight sets, for five-axle vehicles.
pub const FIVE_AXLE_PRESETS: [&str; 6] = ["table-4.1", "AS1", "AS2", "AS3", "AS4", "AS5"];
/// The preset for any layout.
pub const EQUAL_WEIGHTS: &str = "equal";
/// Names of all weight presets.
pub const WEIGHT_PRESETS: [&str; 7] = [
    "table-4.1",
    "AS1",
    "AS2",
    "AS3",
    "AS4",
    "AS5",
    EQUAL_WEIGHTS,
];
/// Number of axles of the vehicles the thesis' weight sets are for.
pub const FIVE_AXLES: usize = 5;
/// Smallest and largest accepted ρ (the range the Riccati solver is tested over).
pub const RHO_RANGE: (f64, f64) = (1e-12, 1e4);
/// Smallest and largest accepted μ of the four body accelerations, 1/(m/s²)² or 1/(rad/s²)².
pub const MU_RANGE_ACCELERATION: (f64, f64) = (1e-12, 1e6);
/// Smallest and largest accepted μ of the 2N deflections (ten for five axles), 1/m².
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

/// Resolved weights: μ (one per performance variable, 4 + 2N) and ρ (one per actuator, N).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ControlWeights {
    pub mu: Vec<f64>,
    pub rho: Vec<f64>,
}

impl ControlWeights {
    /// Checks 4 + 2N weights μ_i within [`mu_range`] and N weights ρ_j within [`RHO_RANGE`]
    /// for a vehicle with `axles` axles; `field` prefixes the error paths
    /// (`control.weights[3]`, `control.rho[0]`).
    pub fn validate(&self, field: &str, axles: usize) -> Result<()> {
        check_count(&format!("{field}.weights"), self.mu.len(), axles)?;
        if self.rho.len() != axles {
            return Err(Error::invalid(
                format!("{field}.rho"),
                format!(
                    "has {} numbers; the vehicle has {axles} axles, one actuator each",
                    self.rho.len()
                ),
            ));
        }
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

/// Checks that `count` weights μ fit a vehicle with `axles` axles (4 + 2N).
pub fn check_count(field: &str, count: usize, axles: usize) -> Result<()> {
    let want = performance_count(axles);
    if count == want {
        Ok(())
    } else {
        Err(Error::invalid(
            field,
            format!(
                "has {count} weights; a vehicle with {axles} axles has {want} performance variables (4 + 2N), one weight μ_i each"
            ),
        ))
    }
}

/// The default weight preset of a vehicle with `axles` axles: `table-4.1` for five axles,
/// else `equal`.
pub fn default_preset(axles: usize) -> &'static str {
    if axles == FIVE_AXLES {
        "table-4.1"
    } else {
        EQUAL_WEIGHTS
    }
}

/// Checks that preset `name` exists and fits a vehicle with `axles` axles; the error says what
/// to use instead.
pub fn check_preset(name: &str, field: &str, axles: usize) -> Result<()> {
    if name == EQUAL_WEIGHTS {
        return Ok(());
    }
    if !FIVE_AXLE_PRESETS.contains(&name) {
        return Err(Error::invalid(
            field,
            format!(
                "unknown weight preset {}; the presets are {} (or give {} numbers)",
                echo(name),
                WEIGHT_PRESETS.join(", "),
                performance_count(axles)
            ),
        ));
    }
    if axles != FIVE_AXLES {
        return Err(Error::invalid(
            field,
            format!(
                "\"{name}\" is one of the thesis' weight sets for five-axle vehicles (14 weights); this vehicle has {axles} axles: use \"{EQUAL_WEIGHTS}\" (μ_i = 1/E[z_i²] of the passive vehicle) or give {} numbers",
                performance_count(axles)
            ),
        ));
    }
    Ok(())
}

/// The μ of the five-axle preset `name` (one of [`FIVE_AXLE_PRESETS`], 14 weights), or an
/// error listing the presets.
pub fn preset_mu(name: &str, field: &str) -> Result<Vec<f64>> {
    check_preset(name, field, FIVE_AXLES)?;
    let data: serde_json::Value =
        serde_json::from_str(WEIGHTS_JSON).expect("control-weights.json is valid JSON");
    let values = match name {
        "table-4.1" => &data["table_4_1_mu"],
        EQUAL_WEIGHTS => {
            return Err(Error::invalid(
                field,
                "\"equal\" weights come from the passive vehicle's mean squares: use equal_variant_weights",
            ))
        }
        other => &data["table_4_2_weight_sets_ocr_damaged"][other],
    };
    let mu: Vec<f64> = serde_json::from_value(values.clone()).expect("preset weights are numbers");
    assert_eq!(
        mu.len(),
        performance_count(FIVE_AXLES),
        "presets have 14 weights"
    );
    Ok(mu)
}

/// The `equal` weights: μ_i = 1 / E\[z_i²\] of the passive mean squares `passive` (the first
/// 4 + 2N, those of the performance variables).
pub fn equal_variant_weights(passive: &[f64], field: &str) -> Result<Vec<f64>> {
    passive
        .iter()
        .enumerate()
        .map(|(i, &m)| {
            let mu = 1.0 / m;
            let (lo, hi) = mu_range(i);
            if mu.is_finite() && mu >= lo && mu <= hi {
                Ok(mu)
            } else {
                Err(Error::invalid(
                    field,
                    format!(
                        "\"equal\" weights need the passive mean square of variable {} within {:e} to {:e} (μ = 1/E[z²] within {lo:e} to {hi:e}); it is {}",
                        i + 1,
                        1.0 / hi,
                        1.0 / lo,
                        number(m)
                    ),
                ))
            }
        })
        .collect()
}

/// The μ of preset `name` for a vehicle with `axles` axles whose passive performance mean
/// squares are `passive`.
pub fn resolve_preset(name: &str, field: &str, axles: usize, passive: &[f64]) -> Result<Vec<f64>> {
    check_preset(name, field, axles)?;
    if name == EQUAL_WEIGHTS {
        equal_variant_weights(&passive[..performance_count(axles)], field)
    } else {
        preset_mu(name, field)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn presets_resolve_and_validate() {
        for name in FIVE_AXLE_PRESETS {
            let mu = preset_mu(name, "w").unwrap();
            let w = ControlWeights {
                mu,
                rho: vec![1e-8; 5],
            };
            w.validate("control", 5).unwrap();
        }
        assert_eq!(preset_mu("table-4.1", "w").unwrap()[0], 2.8752);
        assert_eq!(preset_mu("AS4", "w").unwrap()[8], 1.84);
        assert!(preset_mu("AS6", "control.weights")
            .unwrap_err()
            .to_string()
            .contains("control.weights"));
        let e = check_preset("AS2", "control.weights", 6)
            .unwrap_err()
            .to_string();
        assert!(e.contains("five-axle") && e.contains("16 numbers"), "{e}");
        let passive: Vec<f64> = (1..=16).map(|i| i as f64).collect();
        let mu = resolve_preset("equal", "w", 6, &passive).unwrap();
        assert_eq!(mu[3], 0.25);
        let w = ControlWeights {
            mu: mu.clone(),
            rho: vec![1e-8; 5],
        };
        assert!(w
            .validate("control", 6)
            .unwrap_err()
            .to_string()
            .contains("control.rho"));
        assert!(check_count("w", 14, 6)
            .unwrap_err()
            .to_string()
            .contains("16 performance"));
    }
}
