//! What the page's controls offer, taken from core so that the page never hard-codes a preset,
//! a range or a unit.

use serde::Serialize;
use truckride::analysis::scenario::{Scenario, MAX_SCENARIO_BYTES, MAX_SPEED_KMH};
use truckride::control::h2::SENSOR_NOISE_RANGE;
use truckride::control::spec::{DEFAULT_RHO, DEFAULT_SENSOR_NOISE};
use truckride::control::weights::{FIVE_AXLE_PRESETS, RHO_RANGE, WEIGHT_PRESETS};
use truckride::control::Measurements;
use truckride::model::concave::{VALIDATION_ROAD, VALIDATION_SPEED_KMH};
use truckride::model::inputs::{InputModel, MAX_PADE_ORDER};
use truckride::model::mechanics::coordinate_names;
use truckride::model::road::ROAD_PRESETS;
use truckride::model::variables::{performance_count, variable_infos, VariableInfo};
use truckride::model::vehicle::{SuspensionRanges, Vehicle, PRESETS};
use wasm_bindgen::prelude::*;

#[derive(Serialize)]
struct RoadPreset {
    key: &'static str,
    description: &'static str,
    alpha_per_m: f64,
    sigma_m: f64,
}

/// Speed and road of the CONCAVE road test.
#[derive(Serialize)]
struct TestConditions {
    speed_kmh: f64,
    road: &'static str,
}

/// What the `control` field of a scenario accepts.
#[derive(Serialize)]
struct ControlOptions {
    measurements: Vec<&'static str>,
    /// Every weight preset; the thesis' sets (`five_axle_weight_presets`) fit five-axle
    /// vehicles only, `equal` any layout.
    weight_presets: Vec<&'static str>,
    five_axle_weight_presets: Vec<&'static str>,
    default_rho: f64,
    rho_range: (f64, f64),
    default_sensor_noise: f64,
    sensor_noise_range: (f64, f64),
}

#[derive(Serialize)]
struct Catalog {
    /// Built-in vehicles by preset name, as full vehicle objects.
    vehicles: Vec<Vehicle>,
    roads: Vec<RoadPreset>,
    /// The variables of the default (five-axle) vehicle; [`crate::vehicle_info`] gives those of
    /// any vehicle.
    variables: Vec<VariableInfo>,
    performance_count: usize,
    /// Input model labels offered by the input select.
    inputs: Vec<String>,
    max_pade_order: usize,
    /// The coordinates of the default vehicle.
    coordinates: Vec<String>,
    max_speed_kmh: f64,
    /// The design ranges of a vehicle that gives none (thesis Table 2.2).
    default_suspension_ranges: SuspensionRanges,
    concave_test: TestConditions,
    control: ControlOptions,
    default_scenario: Scenario,
    /// Largest scenario file accepted, bytes.
    max_scenario_bytes: usize,
}

fn build() -> Catalog {
    let default_axles = Scenario::default().vehicle.axle_count();
    Catalog {
        vehicles: PRESETS
            .iter()
            .map(|name| Vehicle::preset(name).expect("the built-in presets parse"))
            .collect(),
        roads: ROAD_PRESETS
            .iter()
            .map(|&(key, description, road)| RoadPreset {
                key,
                description,
                alpha_per_m: road.alpha_per_m,
                sigma_m: road.sigma_m,
            })
            .collect(),
        variables: variable_infos(default_axles),
        performance_count: performance_count(default_axles),
        inputs: [
            InputModel::Pade(1),
            InputModel::Exact,
            InputModel::Uncorrelated,
        ]
        .iter()
        .map(InputModel::label)
        .collect(),
        max_pade_order: MAX_PADE_ORDER,
        coordinates: coordinate_names(default_axles),
        max_speed_kmh: MAX_SPEED_KMH,
        default_suspension_ranges: SuspensionRanges::default(),
        concave_test: TestConditions {
            speed_kmh: VALIDATION_SPEED_KMH,
            road: VALIDATION_ROAD,
        },
        control: ControlOptions {
            measurements: Measurements::ALL.iter().map(Measurements::key).collect(),
            weight_presets: WEIGHT_PRESETS.to_vec(),
            five_axle_weight_presets: FIVE_AXLE_PRESETS.to_vec(),
            default_rho: DEFAULT_RHO,
            rho_range: RHO_RANGE,
            default_sensor_noise: DEFAULT_SENSOR_NOISE,
            sensor_noise_range: SENSOR_NOISE_RANGE,
        },
        default_scenario: Scenario::default(),
        max_scenario_bytes: MAX_SCENARIO_BYTES,
    }
}

/// Presets, roads, variables (keys, names, units), input models, coordinate names and the
/// default scenario, as JSON.
#[wasm_bindgen]
pub fn catalog() -> String {
    serde_json::to_string(&build()).expect("the catalog serializes")
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn catalog_lists_core_presets() {
        let v: serde_json::Value = serde_json::from_str(&catalog()).unwrap();
        assert_eq!(v["vehicles"][0]["name"], "thesis-optimum");
        assert_eq!(v["vehicles"][1]["name"], "concave-test-vehicle");
        assert_eq!(v["roads"][2]["key"], "rough");
        assert_eq!(v["variables"].as_array().unwrap().len(), 24);
        assert_eq!(
            v["inputs"],
            serde_json::json!(["pade1", "exact", "uncorrelated"])
        );
        assert_eq!(v["default_scenario"]["speed_kmh"], 90.0);
        assert_eq!(
            v["control"]["measurements"],
            serde_json::json!(["full", "lsm1", "lsm2"])
        );
    }
}
