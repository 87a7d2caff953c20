//! The scenario file: which vehicle, at what speed, on which road, with which input model and
//! frequency grid. Parsing names the JSON path of the offending value in every error; unknown
//! fields and duplicate keys are errors (see [`crate::analysis::json_input`]).
//!
//! ```json
//! { "vehicle": "thesis-optimum", "speed_kmh": 90, "road": "smooth", "inputs": "pade1",
//!   "frequency": { "min_hz": 0.1, "max_hz": 30, "points": 2000, "spacing": "log" },
//!   "gravity_m_per_s2": 9.81 }
//! ```

use serde::de::DeserializeOwned;
use serde::Serialize;
use serde_json::{Map, Value};

use crate::analysis::json_input::{parse_strict, typed};
use crate::control::ControlSpec;
use crate::design::DesignSpec;
use crate::error::{check_above, check_range, echo, echo_value, join_key, Error, Result};
use crate::model::frequency::FrequencyGrid;
use crate::model::inputs::InputModel;
use crate::model::road::{Road, ROAD_PRESETS};
use crate::model::vehicle::Vehicle;

pub use crate::analysis::json_input::MAX_SCENARIO_BYTES;

/// Lowest accepted speed, km/h. The model's tire touches the road at a point; a truck tire's
/// contact patch (about 0.25 m long) averages out road wavelengths shorter than itself. At
/// 10 km/h the axle-hop resonances (9–12 Hz) are excited by wavelengths of 0.23–0.31 m, the
/// patch length: below it the point-contact model no longer describes the wheel input (and the
/// wheel delays, over 6 s, outgrow every time scale of the vehicle).
pub const MIN_SPEED_KMH: f64 = 10.0;
/// Highest accepted speed, km/h.
pub const MAX_SPEED_KMH: f64 = 300.0;
/// Default speed, km/h.
pub const DEFAULT_SPEED_KMH: f64 = 90.0;
/// Default gravity, m/s².
pub const DEFAULT_GRAVITY: f64 = 9.81;

/// Checks a speed against [`MIN_SPEED_KMH`] and [`MAX_SPEED_KMH`], saying why the lower bound.
pub fn check_speed(field: &str, speed_kmh: f64) -> Result<()> {
    check_range(field, speed_kmh, MIN_SPEED_KMH, MAX_SPEED_KMH, "km/h").map_err(|e| match e {
        Error::Invalid { field, reason } => Error::invalid(
            field,
            format!(
                "{reason} (below {MIN_SPEED_KMH} km/h the road wavelengths that excite the axle hop are shorter than a tire's contact patch, which the point-contact tire model does not describe)"
            ),
        ),
        other => other,
    })
}

/// The accepted forms of `road`, for errors.
const ROAD_FORMS: &str =
    "a preset name (\"smooth\", \"medium\", \"rough\") or {\"alpha_per_m\": α, \"sigma_m\": σ}";

/// A road given by preset name or by its coefficients.
#[derive(Debug, Clone, PartialEq, Serialize)]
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
                        "unknown road {}; the roads are {}, or give {{\"alpha_per_m\": α, \"sigma_m\": σ}}",
                        echo(name),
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

    /// Reads the `road` field: a preset name or an object of the two coefficients; other forms
    /// are refused with the accepted ones listed.
    pub fn from_value(value: &Value) -> Result<RoadSpec> {
        match value {
            Value::String(name) => Ok(RoadSpec::Preset(name.clone())),
            Value::Object(obj) => {
                for key in obj.keys() {
                    if !["alpha_per_m", "sigma_m"].contains(&key.as_str()) {
                        return Err(Error::invalid(
                            join_key("road", key),
                            format!("unknown field; the road is {ROAD_FORMS}"),
                        ));
                    }
                }
                for key in ["alpha_per_m", "sigma_m"] {
                    if !obj.contains_key(key) {
                        return Err(Error::invalid(
                            format!("road.{key}"),
                            format!("is required; the road is {ROAD_FORMS}"),
                        ));
                    }
                }
                typed(value, "road").map(RoadSpec::Custom)
            }
            other => Err(Error::invalid(
                "road",
                format!("must be {ROAD_FORMS}, not {}", echo_value(other)),
            )),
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

fn field<T: DeserializeOwned>(obj: &Map<String, Value>, name: &str) -> Result<Option<T>> {
    obj.get(name).map(|v| typed(v, name)).transpose()
}

impl Scenario {
    /// Parses and validates a scenario from JSON text (at most [`MAX_SCENARIO_BYTES`]; a UTF-8
    /// byte-order mark is skipped; duplicate keys are refused).
    pub fn from_json(text: &str) -> Result<Scenario> {
        Scenario::from_value(&parse_strict(text)?)
    }

    /// Parses and validates a scenario from a JSON value.
    pub fn from_value(value: &Value) -> Result<Scenario> {
        let obj = value.as_object().ok_or_else(|| {
            Error::invalid(
                "scenario",
                format!(
                    "must be a JSON object such as {{\"vehicle\": \"thesis-optimum\"}}, not {}",
                    echo_value(value)
                ),
            )
        })?;
        if let Some(unknown) = obj.keys().find(|k| !FIELDS.contains(&k.as_str())) {
            return Err(Error::invalid(
                join_key("", unknown),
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
            Some(v @ Value::Object(_)) => typed::<Vehicle>(v, "vehicle")?,
            Some(other) => {
                return Err(Error::invalid(
                    "vehicle",
                    format!(
                        "must be a preset name or a vehicle object, not {}",
                        echo_value(other)
                    ),
                ))
            }
        };
        vehicle.validate().map_err(|e| e.within("vehicle"))?;
        let defaults = Scenario::default();
        let mut scenario = Scenario {
            vehicle,
            speed_kmh: field(obj, "speed_kmh")?.unwrap_or(defaults.speed_kmh),
            road: obj
                .get("road")
                .map(RoadSpec::from_value)
                .transpose()?
                .unwrap_or(defaults.road),
            inputs: field(obj, "inputs")?.unwrap_or(defaults.inputs),
            frequency: field(obj, "frequency")?.unwrap_or(defaults.frequency),
            gravity_m_per_s2: field(obj, "gravity_m_per_s2")?.unwrap_or(defaults.gravity_m_per_s2),
            control: match obj.get("control") {
                None | Some(Value::Null) => None,
                Some(v) => Some(ControlSpec::from_value(v)?),
            },
            design: None,
        };
        scenario.validate()?;
        // The design's defaults are the scenario's own vehicle, speed and road, checked above.
        scenario.design = match obj.get("design") {
            None | Some(Value::Null) => None,
            Some(v) => Some(DesignSpec::from_value(
                v,
                &scenario.vehicle,
                scenario.speed_kmh,
                &scenario.road,
            )?),
        };
        Ok(scenario)
    }

    /// Checks every field (the vehicle too).
    pub fn validate(&self) -> Result<()> {
        self.vehicle.validate().map_err(|e| e.within("vehicle"))?;
        check_speed("speed_kmh", self.speed_kmh)?;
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
        if let Some(design) = &self.design {
            // The parser is the design's validator: the resolved design, written out, must parse.
            let value = serde_json::to_value(design)
                .map_err(|e| Error::invalid("design", e.to_string()))?;
            DesignSpec::from_value(&value, &self.vehicle, self.speed_kmh, &self.road)?;
        }
        if let Some(control) = &self.control {
            control.validate()?;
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
