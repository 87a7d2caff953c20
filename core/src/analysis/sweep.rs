//! Parameter sweeps: mean squares over a (stiffness, damping) grid of chosen suspensions with the
//! grid minimum of each variable (thesis Table 3.2, Fig. 3.3–3.7), over speed (with dynamic load
//! coefficients), over roads, and the error of Padé-N delays against exact delays.

use serde::Serialize;

use crate::analysis::scenario::Scenario;
use crate::analysis::summary::{worst_rattle_space, WorstRattleSpace};
use crate::analysis::{dynamic_load_coefficients, mean_squares, root_mean_squares};
use crate::error::{Error, Result};
use crate::model::inputs::{InputModel, RoadInput, MAX_PADE_ORDER};
use crate::model::mechanics::Mechanics;
use crate::model::road::Road;
use crate::model::statics::static_state;
use crate::model::variables::{variable_index, variable_infos, VARIABLE_COUNT};
use crate::model::vehicle::{Vehicle, AXLES};
use crate::parallel::par_map;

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
        let input = RoadInput::new(
            self.inputs,
            self.road,
            self.speed_m_per_s,
            &vehicle.geometry_m,
        );
        Ok(mean_squares(&Mechanics::new(vehicle), &input)?.0)
    }

    /// Mean squares with suspensions `axles` set to (k, c).
    pub fn mean_squares_at(&self, axles: &[usize], k: f64, c: f64) -> Result<Vec<f64>> {
        let mut v = self.vehicle.clone();
        v.set_suspension(axles, k, c);
        self.mean_squares_of(&v)
    }
}

/// Checks that `axles` names one or more suspensions, 0-based; `field` names them in the error.
pub(crate) fn check_axles(field: &str, axles: &[usize]) -> Result<()> {
    if axles.is_empty() || axles.iter().any(|&i| i >= AXLES) {
        return Err(Error::invalid(
            field,
            format!(
                "choose one or more suspensions among 0 to {} (0-based)",
                AXLES - 1
            ),
        ));
    }
    Ok(())
}

/// Mean squares of every variable on the grid `k × c` for suspensions `axles`.
pub fn sweep_suspensions(
    base: &SweepBase,
    axles: &[usize],
    stiffness_n_per_m: &[f64],
    damping_ns_per_m: &[f64],
) -> Result<SuspensionGrid> {
    check_axles("axles", axles)?;
    let points: Vec<(usize, usize)> = (0..stiffness_n_per_m.len())
        .flat_map(|ik| (0..damping_ns_per_m.len()).map(move |ic| (ik, ic)))
        .collect();
    let values = par_map(&points, |&(ik, ic)| {
        base.mean_squares_at(axles, stiffness_n_per_m[ik], damping_ns_per_m[ic])
    })?;
    let mut ms =
        vec![vec![vec![0.0; damping_ns_per_m.len()]; stiffness_n_per_m.len()]; VARIABLE_COUNT];
    for (&(ik, ic), point) in points.iter().zip(values) {
        for (v, value) in point.into_iter().enumerate() {
            ms[v][ik][ic] = value;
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

/// The smallest value of each variable's grid and where it lies.
pub fn grid_minima(ms: &[Vec<Vec<f64>>], k: &[f64], c: &[f64]) -> Vec<GridMinimum> {
    variable_infos()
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
    if let Some(kmh) = speeds_kmh.iter().find(|v| !(v.is_finite() && **v > 0.0)) {
        return Err(Error::invalid(
            "speed_kmh",
            format!("{kmh} km/h must be positive"),
        ));
    }
    let points = par_map(speeds_kmh, |&kmh| {
        SweepBase {
            speed_m_per_s: kmh / 3.6,
            ..base.clone()
        }
        .mean_squares_of(&base.vehicle)
    })?;
    let mut ms = vec![Vec::new(); VARIABLE_COUNT];
    let mut dlc = vec![Vec::new(); AXLES];
    for point in points {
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
        let first = variable_index("suspension_1_deflection").expect("deflection variables exist");
        worst_rattle_space((0..AXLES).map(|i| self.rms[first + i][point]))
    }
}

/// Mean squares of every variable on each road: `result[road index][variable]`.
pub fn sweep_roads(base: &SweepBase, roads: &[Road]) -> Result<Vec<Vec<f64>>> {
    par_map(roads, |&road| {
        SweepBase {
            road,
            ..base.clone()
        }
        .mean_squares_of(&base.vehicle)
    })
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
    let rows = par_map(&pade_table_models(), |&m| pade_error_row(base, m, &exact))?;
    Ok(PadeErrorTable { exact, rows })
}
