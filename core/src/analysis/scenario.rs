//! The scenario file: which vehicle, at what speed, on which road, with which input model and
//! frequency grid. Parsing names the offending field of any error; unknown fields are errors.
//!
//! ```json
//! { "vehicle": "thesis-optimum", "speed_kmh": 90, "road": "smooth", "inputs": "pade1",
//!   "frequency": { "min_hz": 0.1, "max_hz": 30, "points": 2000, "spacing": "log" },
//!   "gravity_m_per_s2": 9.81 }
//! ```

use serde::{Deserialize, Serialize};
use serde_json::{Map, Value};

use crate::control::ControlSpec;
use crate::design::DesignSpec;
use crate::error::{check_above, Error, Result};
use crate::model::frequency::FrequencyGrid;
use crate::model::inputs::InputModel;
use crate::model::road::{Road, ROAD_PRESETS};
use crate::model::vehicle::Vehicle;
use crate::model::vehicle_form::VehicleForm;

/// Largest scenario file, bytes (a full vehicle object takes about 2 KB).
pub const MAX_SCENARIO_BYTES: usize = 1 << 20;
/// Highest accepted speed, km/h.
pub const MAX_SPEED_KMH: f64 = 300.0;
/// Default speed, km/h.
pub const DEFAULT_SPEED_KMH: f64 = 90.0;
/// Default gravity, m/s².
pub const DEFAULT_GRAVITY: f64 = 9.81;

/// A road given by preset name or by its coefficients.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(untagged)]
pub enum RoadSpec {
    Preset(String),
    Custom(Road),
}

impl RoadSpec {
    /// The road's coefficients; an error naming the presets for an unknown name.
    pub fn resolve(&self) -> Result<Road> {
        match self {
            RoadSpec::Preset(name) => Road::preset(name).ok_or_else(|| {
                let names: Vec<&str> = ROAD_PRESETS.iter().map(|(k, _, _)| *k).collect();
                Error::invalid(
                    "road",
                    format!(
                        "unknown road \"{name}\"; the roads are {}",
                        names.join(", ")
                    ),
                )
            }),
            RoadSpec::Custom(road) => {
                road.validate("road")?;
                Ok(*road)
            }
        }
    }

    /// A short label: the preset name, or `α=…, σ=…`.
    pub fn label(&self) -> String {
        match self {
            RoadSpec::Preset(name) => name.clone(),
            RoadSpec::Custom(r) => format!("α = {} 1/m, σ = {} m", r.alpha_per_m, r.sigma_m),
        }
    }
}

/// A validated scenario with every default filled in.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Scenario {
    pub vehicle: Vehicle,
    pub speed_kmh: f64,
    pub road: RoadSpec,
    pub inputs: InputModel,
    pub frequency: FrequencyGrid,
    pub gravity_m_per_s2: f64,
    /// Active suspension to design and evaluate (see [`crate::control::spec`]); none by default.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub control: Option<ControlSpec>,
    /// Passive suspension design to run (see [`crate::design::spec`]); none by default.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub design: Option<DesignSpec>,
}

impl Default for Scenario {
    /// Thesis-optimum, 90 km/h, smooth road, Padé-1, 0.1–30 Hz at 2000 log points, g = 9.81.
    fn default() -> Self {
        Scenario {
            vehicle: Vehicle::thesis_optimum(),
            speed_kmh: DEFAULT_SPEED_KMH,
            road: RoadSpec::Preset("smooth".into()),
            inputs: InputModel::default(),
            frequency: FrequencyGrid::default(),
            gravity_m_per_s2: DEFAULT_GRAVITY,
            control: None,
            design: None,
        }
    }
}

const FIELDS: [&str; 8] = [
    "vehicle",
    "speed_kmh",
    "road",
    "inputs",
    "frequency",
    "gravity_m_per_s2",
    "control",
    "design",
];

fn field<T: for<'de> Deserialize<'de>>(obj: &Map<String, Value>, name: &str) -> Result<Option<T>> {
    obj.get(name)
        .map(|v| serde_json::from_value(v.clone()).map_err(|e| Error::invalid(name, e.to_string())))
        .transpose()
}

impl Scenario {
    /// Parses and validates a scenario from JSON text.
    pub fn from_json(text: &str) -> Result<Scenario> {
        if text.len() > MAX_SCENARIO_BYTES {
            return Err(Error::invalid(
                "scenario",
                format!(
                    "is {} bytes; at most {MAX_SCENARIO_BYTES} bytes (1 MiB) are allowed",
                    text.len()
                ),
            ));
        }
        let value: Value = serde_json::from_str(text)
            .map_err(|e| Error::invalid("scenario", format!("malformed JSON: {e}")))?;
        Scenario::from_value(&value)
    }

    /// Parses and validates a scenario from a JSON value.
    pub fn from_value(value: &Value) -> Result<Scenario> {
        let obj = value
            .as_object()
            .ok_or_else(|| Error::invalid("scenario", "must be a JSON object"))?;
        if let Some(unknown) = obj.keys().find(|k| !FIELDS.contains(&k.as_str())) {
            return Err(Error::invalid(
                unknown.as_str(),
                format!("unknown field; the fields are {}", FIELDS.join(", ")),
            ));
        }
        let vehicle = match obj.get("vehicle") {
            None => {
                return Err(Error::invalid(
                    "vehicle",
                    "is required (a preset name or a vehicle object)",
                ))
            }
            Some(Value::String(name)) => Vehicle::preset(name)?,
            Some(v @ Value::Object(_)) => {
                let form = serde_json::from_value::<VehicleForm>(v.clone())
                    .map_err(|e| Error::invalid("vehicle", e.to_string()))?;
                Vehicle::try_from(form).map_err(|e| e.within("vehicle"))?
            }
            Some(_) => {
                return Err(Error::invalid(
                    "vehicle",
                    "must be a preset name or a vehicle object",
                ))
            }
        };
        vehicle.validate().map_err(|e| e.within("vehicle"))?;
        let defaults = Scenario::default();
        let axles = vehicle.axle_count();
        let speed_kmh = field(obj, "speed_kmh")?.unwrap_or(defaults.speed_kmh);
        let road: RoadSpec = field(obj, "road")?.unwrap_or(defaults.road);
        let design = match obj.get("design") {
            None | Some(Value::Null) => None,
            Some(v) => Some(DesignSpec::from_value(v, &vehicle, speed_kmh, &road)?),
        };
        let scenario = Scenario {
            vehicle,
            speed_kmh,
            road,
            inputs: field(obj, "inputs")?.unwrap_or(defaults.inputs),
            frequency: field(obj, "frequency")?.unwrap_or(defaults.frequency),
            gravity_m_per_s2: field(obj, "gravity_m_per_s2")?.unwrap_or(defaults.gravity_m_per_s2),
            control: match obj.get("control") {
                None | Some(Value::Null) => None,
                Some(v) => Some(ControlSpec::from_value(v, axles)?),
            },
            design,
        };
        scenario.validate()?;
        Ok(scenario)
    }

    /// Checks every field (the vehicle too).
    pub fn validate(&self) -> Result<()> {
        self.vehicle.validate().map_err(|e| e.within("vehicle"))?;
        check_above("speed_kmh", self.speed_kmh, 0.0, MAX_SPEED_KMH, "km/h")?;
        self.road.resolve()?;
        self.inputs.validate("inputs")?;
        self.frequency.validate("frequency")?;
        check_above(
            "gravity_m_per_s2",
            self.gravity_m_per_s2,
            0.0,
            100.0,
            "m/s²",
        )?;
        if let Some(control) = &self.control {
            control.validate(self.vehicle.axle_count())?;
            if self.inputs == InputModel::Exact {
                return Err(Error::invalid(
                    "control",
                    "needs a finite state-space model, which inputs \"exact\" has not; use \"pade1\" or {\"pade\": N}",
                ));
            }
        }
        Ok(())
    }

    /// Speed in m/s.
    pub fn speed_m_per_s(&self) -> f64 {
        self.speed_kmh / 3.6
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn err(text: &str) -> String {
        Scenario::from_json(text).unwrap_err().to_string()
    }

    #[test]
    fn defaults_and_errors() {
        let s = Scenario::from_json(r#"{"vehicle": "thesis-optimum"}"#).unwrap();
        assert_eq!(s, Scenario::default());
        assert!(err(r#"{"vehicle": "thesis-optimum", "sped_kmh": 3}"#).contains("sped_kmh"));
        assert!(err(r#"{"vehicle": "x"}"#).contains("unknown preset"));
        assert!(err(r#"{}"#).contains("vehicle"));
        assert!(err(r#"{"vehicle": "thesis-optimum", "speed_kmh": -1}"#).contains("speed_kmh"));
        assert!(err(r#"{"vehicle": "thesis-optimum", "road": "bumpy"}"#).contains("unknown road"));
        assert!(
            err(r#"{"vehicle": "thesis-optimum", "road": {"alpha_per_m": 0, "sigma_m": 1}}"#)
                .contains("road.alpha_per_m")
        );
        assert!(
            err(r#"{"vehicle": "thesis-optimum", "frequency": {"min_hz": 5, "max_hz": 1}}"#)
                .contains("frequency.max_hz")
        );
        assert!(
            err(r#"{"vehicle": "thesis-optimum", "frequency": {"points": 100001}}"#)
                .contains("frequency.points")
        );
        assert!(err("{").contains("malformed JSON"));
        let huge = format!(
            r#"{{"vehicle": "thesis-optimum", "road": "{}"}}"#,
            "x".repeat(MAX_SCENARIO_BYTES)
        );
        assert!(
            err(&huge).contains("at most 1048576 bytes"),
            "{}",
            err(&huge)
        );
        let mut v = serde_json::to_value(Vehicle::thesis_optimum()).unwrap();
        v["axles"][1]["unsprung_mass_kg"] = serde_json::json!(0.0);
        let text = serde_json::json!({ "vehicle": v }).to_string();
        assert!(
            err(&text).contains("vehicle.axles[1].unsprung_mass_kg"),
            "{}",
            err(&text)
        );
    }
}
