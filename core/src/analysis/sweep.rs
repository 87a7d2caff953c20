//! Parameter sweeps: mean squares over a (stiffness, damping) grid of chosen suspensions with the
//! grid minimum of each variable (thesis Table 3.2, Fig. 3.3–3.7), over speed (with dynamic load
//! coefficients), over roads, and the error of Padé-N delays against exact delays. A "suspension"
//! is any axle's; [`axle_selections`] lists the usual choices of a vehicle: all axles, each
//! load-sharing group of two or more, each axle.

use serde::Serialize;

use crate::analysis::scenario::Scenario;
use crate::analysis::summary::{worst_rattle_space, WorstRattleSpace};
use crate::analysis::{dynamic_load_coefficients, mean_squares, root_mean_squares};
use crate::error::{Error, Result};
use crate::model::inputs::{InputModel, RoadInput, MAX_PADE_ORDER};
use crate::model::layout::groups;
use crate::model::mechanics::Mechanics;
use crate::model::road::Road;
use crate::model::statics::static_state;
use crate::model::variables::{
    axles_of_variables, suspension_deflections, variable_count, variable_infos,
};
use crate::model::vehicle::Vehicle;

/// Where a variable's mean square is smallest on a grid.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct GridMinimum {
    pub key: String,
    pub mean_square: f64,
    pub stiffness_n_per_m: f64,
    pub damping_ns_per_m: f64,
}

/// Mean squares over a (k, c) grid.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct SuspensionGrid {
    /// Suspensions set to each grid point's (k, c), 0-based.
    pub axles: Vec<usize>,
    pub stiffness_n_per_m: Vec<f64>,
    pub damping_ns_per_m: Vec<f64>,
    /// `mean_squares[variable][k index][c index]`.
    pub mean_squares: Vec<Vec<Vec<f64>>>,
    /// The grid minimum of every variable.
    pub minima: Vec<GridMinimum>,
}

/// The vehicle and road of a sweep.
#[derive(Debug, Clone)]
pub struct SweepBase {
    pub vehicle: Vehicle,
    pub road: Road,
    pub speed_m_per_s: f64,
    pub inputs: InputModel,
}

impl SweepBase {
    /// The vehicle, road, speed and input model of `scenario` (its road resolved here).
    pub fn from_scenario(scenario: &Scenario) -> Result<SweepBase> {
        Ok(SweepBase::on_road(scenario, scenario.road.resolve()?))
    }

    /// The vehicle, speed and input model of `scenario` on the already resolved `road`.
    pub(crate) fn on_road(scenario: &Scenario, road: Road) -> SweepBase {
        SweepBase {
            vehicle: scenario.vehicle.clone(),
            road,
            speed_m_per_s: scenario.speed_m_per_s(),
            inputs: scenario.inputs,
        }
    }

    /// Mean squares of all variables of `vehicle` (a variant of the base vehicle).
    pub fn mean_squares_of(&self, vehicle: &Vehicle) -> Result<Vec<f64>> {
        let input = RoadInput::new(self.inputs, self.road, self.speed_m_per_s, vehicle);
        Ok(mean_squares(&Mechanics::new(vehicle), &input)?.0)
    }

    /// Mean squares with suspensions `axles` set to (k, c).
    pub fn mean_squares_at(&self, axles: &[usize], k: f64, c: f64) -> Result<Vec<f64>> {
        let mut v = self.vehicle.clone();
        v.set_suspension(axles, k, c);
        self.mean_squares_of(&v)
    }
}

/// Checks that `axles` names one or more suspensions of `vehicle`, 0-based; `field` names them
/// in the error.
pub(crate) fn check_axles(field: &str, axles: &[usize], vehicle: &Vehicle) -> Result<()> {
    let n = vehicle.axle_count();
    if axles.is_empty() || axles.iter().any(|&i| i >= n) {
        return Err(Error::invalid(
            field,
            format!(
                "choose one or more suspensions among 0 to {} (0-based; the vehicle has {n} axles)",
                n.saturating_sub(1)
            ),
        ));
    }
    Ok(())
}

/// A choice of suspensions swept together.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct AxleSelection {
    /// `all`, `group:NAME` or `axle:I` (I 1-based).
    pub key: String,
    /// What it is, e.g. `all 5 axles`, `group drive (axles 2, 3)`, `axle 1 (steer)`.
    pub label: String,
    /// The axles, 0-based.
    pub axles: Vec<usize>,
}

/// The selections of `vehicle`: all axles, each load-sharing group of two or more axles, each
/// axle.
pub fn axle_selections(vehicle: &Vehicle) -> Vec<AxleSelection> {
    let numbers = |axles: &[usize]| {
        axles
            .iter()
            .map(|i| (i + 1).to_string())
            .collect::<Vec<_>>()
            .join(", ")
    };
    let mut out = vec![AxleSelection {
        key: "all".into(),
        label: format!("all {} axles", vehicle.axle_count()),
        axles: vehicle.all_axles(),
    }];
    out.extend(
        groups(vehicle)
            .into_iter()
            .filter(|g| g.axles.len() > 1)
            .map(|g| AxleSelection {
                key: format!("group:{}", g.name),
                label: format!(
                    "group {} on the {} (axles {})",
                    g.name,
                    g.body.key(),
                    numbers(&g.axles)
                ),
                axles: g.axles,
            }),
    );
    out.extend(
        vehicle
            .axles
            .iter()
            .enumerate()
            .map(|(i, a)| AxleSelection {
                key: format!("axle:{}", i + 1),
                label: if a.name.is_empty() {
                    format!("axle {}", i + 1)
                } else {
                    format!("axle {} ({})", i + 1, a.name)
                },
                axles: vec![i],
            }),
    );
    out
}

/// The axles of the selection `key` of `vehicle` (one of [`axle_selections`]); `field` names
/// the input in the error.
pub fn resolve_selection(vehicle: &Vehicle, key: &str, field: &str) -> Result<Vec<usize>> {
    let all = axle_selections(vehicle);
    all.iter()
        .find(|s| s.key == key)
        .map(|s| s.axles.clone())
        .ok_or_else(|| {
            let keys: Vec<&str> = all.iter().map(|s| s.key.as_str()).collect();
            Error::invalid(
                field,
                format!(
                    "unknown selection \"{key}\"; this vehicle has {}",
                    keys.join(", ")
                ),
            )
        })
}

/// Mean squares of every variable on the grid `k × c` for suspensions `axles`.
pub fn sweep_suspensions(
    base: &SweepBase,
    axles: &[usize],
    stiffness_n_per_m: &[f64],
    damping_ns_per_m: &[f64],
) -> Result<SuspensionGrid> {
    check_axles("axles", axles, &base.vehicle)?;
    let mut ms = vec![
        vec![vec![0.0; damping_ns_per_m.len()]; stiffness_n_per_m.len()];
        variable_count(base.vehicle.axle_count())
    ];
    for (ik, &k) in stiffness_n_per_m.iter().enumerate() {
        for (ic, &c) in damping_ns_per_m.iter().enumerate() {
            let point = base.mean_squares_at(axles, k, c)?;
            for (v, value) in point.into_iter().enumerate() {
                ms[v][ik][ic] = value;
            }
        }
    }
    let minima = grid_minima(&ms, stiffness_n_per_m, damping_ns_per_m);
    Ok(SuspensionGrid {
        axles: axles.to_vec(),
        stiffness_n_per_m: stiffness_n_per_m.to_vec(),
        damping_ns_per_m: damping_ns_per_m.to_vec(),
        mean_squares: ms,
        minima,
    })
}

/// The smallest value of each variable's grid and where it lies (`ms` holds every variable of
/// a vehicle, 4 + 4N grids).
pub fn grid_minima(ms: &[Vec<Vec<f64>>], k: &[f64], c: &[f64]) -> Vec<GridMinimum> {
    variable_infos(axles_of_variables(ms.len()))
        .into_iter()
        .zip(ms)
        .map(|(info, grid)| {
            let mut best = (f64::INFINITY, 0, 0);
            for (ik, row) in grid.iter().enumerate() {
                for (ic, &v) in row.iter().enumerate() {
                    if v < best.0 {
                        best = (v, ik, ic);
                    }
                }
            }
            GridMinimum {
                key: info.key,
                mean_square: best.0,
                stiffness_n_per_m: k.get(best.1).copied().unwrap_or(f64::NAN),
                damping_ns_per_m: c.get(best.2).copied().unwrap_or(f64::NAN),
            }
        })
        .collect()
}

/// The speeds of the standard speed sweep, km/h: 10 to 120 in steps of 5.
pub fn standard_speeds_kmh() -> Vec<f64> {
    (2..=24).map(|i| 5.0 * i as f64).collect()
}

/// Mean squares, RMS values and dynamic load coefficients over speed.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct SpeedSweep {
    pub speed_kmh: Vec<f64>,
    /// `mean_squares[variable][speed index]`, in the variable's mean-square unit.
    pub mean_squares: Vec<Vec<f64>>,
    /// `rms[variable][speed index]` = √E\[z²\], in the variable's unit.
    pub rms: Vec<Vec<f64>>,
    /// `dynamic_load_coefficient[axle][speed index]`.
    pub dynamic_load_coefficient: Vec<Vec<f64>>,
}

/// Sweeps speed (km/h) for `base` (its own speed is ignored), gravity `g` for the DLC.
pub fn sweep_speed(
    base: &SweepBase,
    speeds_kmh: &[f64],
    gravity_m_per_s2: f64,
) -> Result<SpeedSweep> {
    let statics = static_state(&base.vehicle, gravity_m_per_s2)?;
    let mut ms = vec![Vec::new(); variable_count(base.vehicle.axle_count())];
    let mut dlc = vec![Vec::new(); base.vehicle.axle_count()];
    for &kmh in speeds_kmh {
        if !(kmh.is_finite() && kmh > 0.0) {
            return Err(Error::invalid(
                "speed_kmh",
                format!("{kmh} km/h must be positive"),
            ));
        }
        let at = SweepBase {
            speed_m_per_s: kmh / 3.6,
            ..base.clone()
        };
        let point = at.mean_squares_of(&base.vehicle)?;
        for (axle, d) in dynamic_load_coefficients(&point, &statics)
            .into_iter()
            .enumerate()
        {
            dlc[axle].push(d);
        }
        for (v, value) in point.into_iter().enumerate() {
            ms[v].push(value);
        }
    }
    Ok(SpeedSweep {
        speed_kmh: speeds_kmh.to_vec(),
        rms: ms.iter().map(|m| root_mean_squares(m)).collect(),
        mean_squares: ms,
        dynamic_load_coefficient: dlc,
    })
}

impl SpeedSweep {
    /// The largest RMS suspension deflection at speed index `point`.
    pub fn worst_rattle_space(&self, point: usize) -> WorstRattleSpace {
        let axles = self.dynamic_load_coefficient.len();
        worst_rattle_space(suspension_deflections(axles).map(|v| self.rms[v][point]))
    }
}

/// Mean squares of every variable on each road: `result[road index][variable]`.
pub fn sweep_roads(base: &SweepBase, roads: &[Road]) -> Result<Vec<Vec<f64>>> {
    roads
        .iter()
        .map(|&road| {
            SweepBase {
                road,
                ..base.clone()
            }
            .mean_squares_of(&base.vehicle)
        })
        .collect()
}

/// One input model's mean squares against the exact-delay ones.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct InputModelRow {
    /// `pade1` … `pade10`, `uncorrelated`.
    pub inputs: String,
    pub mean_squares: Vec<f64>,
    /// (model − exact) / exact of every variable.
    pub relative_error: Vec<f64>,
}

/// Mean squares under exact delays and the error of Padé-1..10 and uncorrelated inputs.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct PadeErrorTable {
    pub exact: Vec<f64>,
    pub rows: Vec<InputModelRow>,
}

/// The input models of the Padé error table, in its row order: Padé-1..10, uncorrelated.
pub fn pade_table_models() -> Vec<InputModel> {
    (1..=MAX_PADE_ORDER)
        .map(InputModel::Pade)
        .chain([InputModel::Uncorrelated])
        .collect()
}

/// The mean squares of `base` (vehicle, road, speed) under input model `inputs`.
pub fn mean_squares_with(base: &SweepBase, inputs: InputModel) -> Result<Vec<f64>> {
    SweepBase {
        inputs,
        ..base.clone()
    }
    .mean_squares_of(&base.vehicle)
}

/// The row of input model `model` against the exact-delay mean squares `exact`.
pub fn pade_error_row(base: &SweepBase, model: InputModel, exact: &[f64]) -> Result<InputModelRow> {
    let ms = mean_squares_with(base, model)?;
    let relative_error = ms.iter().zip(exact).map(|(a, e)| (a - e) / e).collect();
    Ok(InputModelRow {
        inputs: model.label(),
        mean_squares: ms,
        relative_error,
    })
}

/// The Padé error table of `base` (its input model is ignored). The error need not fall
/// monotonically with N: it is a ratio of truncated series evaluated far beyond ωΔ ≈ 2N.
pub fn pade_error_table(base: &SweepBase) -> Result<PadeErrorTable> {
    let exact = mean_squares_with(base, InputModel::Exact)?;
    let rows = pade_table_models()
        .into_iter()
        .map(|m| pade_error_row(base, m, &exact))
        .collect::<Result<_>>()?;
    Ok(PadeErrorTable { exact, rows })
}
