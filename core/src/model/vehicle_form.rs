//! The two forms a vehicle file may take, and their conversion to [`Vehicle`]:
//!
//! - per axle: each axle has `body` (`tractor` or `semitrailer`), `x_m` (ahead of its body's
//!   CG, negative behind) and `group` (its load-sharing group); the fifth wheel has
//!   `x_on_tractor_m` and `x_on_semitrailer_m`;
//! - the thesis form: `geometry_m` with the distances A1, B1, B2, B5, A2, B3, B4 of thesis
//!   Table 2.2 (all ≥ 0, A1 > 0) and exactly five axles, read as the steer axle at x = A1, the
//!   drive axles at −B1, −B2 (group `drive`), the fifth wheel at −B5 on the tractor and A2 on
//!   the semitrailer, the semitrailer axles at −B3, −B4 (group `trailer`).
//!
//! Plain serde structs, so that a parse error names the field; what serde cannot say (a
//! position missing from the per-axle form, both forms mixed) the conversion says with the
//! field's path.

use serde::Deserialize;

use crate::error::{check_above, check_range, Error, Result};
use crate::model::concave::MeasuredResponse;
use crate::model::layout::MAX_POSITION_M;
use crate::model::vehicle::{Axle, Body, BodyKind, FifthWheel, SuspensionRanges, Vehicle};

/// A vehicle as a file gives it.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct VehicleForm {
    #[serde(default)]
    pub name: String,
    #[serde(default)]
    pub description: String,
    pub tractor: Body,
    pub semitrailer: Body,
    pub axles: Vec<AxleForm>,
    pub fifth_wheel: FifthWheelForm,
    /// The thesis form's distances, if the file uses it.
    #[serde(default)]
    pub geometry_m: Option<Geometry>,
    #[serde(default)]
    pub suspension_ranges: Option<SuspensionRanges>,
    #[serde(default)]
    pub measured: Option<MeasuredResponse>,
    #[serde(default)]
    pub source: String,
}

/// One axle as a file gives it (position fields absent in the thesis form).
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct AxleForm {
    #[serde(default)]
    pub name: String,
    #[serde(default)]
    pub body: Option<BodyKind>,
    #[serde(default)]
    pub x_m: Option<f64>,
    #[serde(default)]
    pub group: Option<String>,
    pub unsprung_mass_kg: f64,
    pub tire_stiffness_n_per_m: f64,
    pub suspension_stiffness_n_per_m: f64,
    pub suspension_damping_ns_per_m: f64,
}

/// The fifth wheel as a file gives it (positions absent in the thesis form).
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct FifthWheelForm {
    #[serde(default)]
    pub x_on_tractor_m: Option<f64>,
    #[serde(default)]
    pub x_on_semitrailer_m: Option<f64>,
    pub stiffness_n_per_m: f64,
    pub damping_ns_per_m: f64,
}

/// The thesis' distances in metres (thesis Table 2.2): axle 1 is `A1` ahead of the tractor CG,
/// axles 2, 3 are `B1`, `B2` behind it, the fifth wheel is `B5` behind the tractor CG and `A2`
/// ahead of the semitrailer CG, axles 4, 5 are `B3`, `B4` behind the semitrailer CG.
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
#[allow(non_snake_case)]
pub struct Geometry {
    pub A1: f64,
    pub B1: f64,
    pub B2: f64,
    pub B5: f64,
    pub A2: f64,
    pub B3: f64,
    pub B4: f64,
}

/// Number of axles of the thesis form.
pub const THESIS_AXLES: usize = 5;

impl Geometry {
    /// Checks A1 in (0, 50] m and the other distances in [0, 50] m.
    fn validate(&self) -> Result<()> {
        check_above("geometry_m.A1", self.A1, 0.0, MAX_POSITION_M, "m")?;
        for (name, v) in [
            ("B1", self.B1),
            ("B2", self.B2),
            ("B5", self.B5),
            ("A2", self.A2),
            ("B3", self.B3),
            ("B4", self.B4),
        ] {
            check_range(&format!("geometry_m.{name}"), v, 0.0, MAX_POSITION_M, "m")?;
        }
        Ok(())
    }

    /// Body, position and group of each of the five axles.
    fn axles(&self) -> [(BodyKind, f64, &'static str); THESIS_AXLES] {
        use BodyKind::{Semitrailer, Tractor};
        [
            (Tractor, self.A1, "steer"),
            (Tractor, -self.B1, "drive"),
            (Tractor, -self.B2, "drive"),
            (Semitrailer, -self.B3, "trailer"),
            (Semitrailer, -self.B4, "trailer"),
        ]
    }
}

fn required<T>(value: Option<T>, field: String) -> Result<T> {
    value.ok_or_else(|| {
        Error::invalid(
            field,
            "is required (or describe the vehicle in the thesis form with geometry_m and five axles)",
        )
    })
}

fn mixed(field: String) -> Error {
    Error::invalid(
        field,
        "is given although geometry_m places the axles; use one form: geometry_m, or body, x_m and group on every axle with the fifth wheel's x_on_tractor_m and x_on_semitrailer_m",
    )
}

impl TryFrom<VehicleForm> for Vehicle {
    type Error = Error;

    /// Converts either form; range and layout checks are [`Vehicle::validate`]'s.
    fn try_from(form: VehicleForm) -> Result<Vehicle> {
        let fw = &form.fifth_wheel;
        let (axles, fifth_wheel) = match &form.geometry_m {
            Some(g) => {
                g.validate()?;
                if form.axles.len() != THESIS_AXLES {
                    return Err(Error::invalid(
                        "axles",
                        format!(
                            "geometry_m (the thesis form) places exactly {THESIS_AXLES} axles (steer, two drive, two semitrailer); got {}: give every axle its body, x_m and group instead",
                            form.axles.len()
                        ),
                    ));
                }
                if fw.x_on_tractor_m.is_some() {
                    return Err(mixed("fifth_wheel.x_on_tractor_m".into()));
                }
                if fw.x_on_semitrailer_m.is_some() {
                    return Err(mixed("fifth_wheel.x_on_semitrailer_m".into()));
                }
                let mut axles = Vec::with_capacity(THESIS_AXLES);
                for (i, (a, (body, x_m, group))) in form.axles.iter().zip(g.axles()).enumerate() {
                    for (name, given) in [
                        ("body", a.body.is_some()),
                        ("x_m", a.x_m.is_some()),
                        ("group", a.group.is_some()),
                    ] {
                        if given {
                            return Err(mixed(format!("axles[{i}].{name}")));
                        }
                    }
                    axles.push(axle(a, body, x_m, group.into()));
                }
                let fifth_wheel = FifthWheel {
                    x_on_tractor_m: -g.B5,
                    x_on_semitrailer_m: g.A2,
                    stiffness_n_per_m: fw.stiffness_n_per_m,
                    damping_ns_per_m: fw.damping_ns_per_m,
                };
                (axles, fifth_wheel)
            }
            None => {
                let axles = form
                    .axles
                    .iter()
                    .enumerate()
                    .map(|(i, a)| {
                        let f = |name: &str| format!("axles[{i}].{name}");
                        Ok(axle(
                            a,
                            required(a.body, f("body"))?,
                            required(a.x_m, f("x_m"))?,
                            required(a.group.clone(), f("group"))?,
                        ))
                    })
                    .collect::<Result<Vec<_>>>()?;
                let fifth_wheel = FifthWheel {
                    x_on_tractor_m: required(
                        fw.x_on_tractor_m,
                        "fifth_wheel.x_on_tractor_m".into(),
                    )?,
                    x_on_semitrailer_m: required(
                        fw.x_on_semitrailer_m,
                        "fifth_wheel.x_on_semitrailer_m".into(),
                    )?,
                    stiffness_n_per_m: fw.stiffness_n_per_m,
                    damping_ns_per_m: fw.damping_ns_per_m,
                };
                (axles, fifth_wheel)
            }
        };
        Ok(Vehicle {
            name: form.name,
            description: form.description,
            tractor: form.tractor,
            semitrailer: form.semitrailer,
            fifth_wheel,
            axles,
            suspension_ranges: form.suspension_ranges,
            measured: form.measured,
            source: form.source,
        })
    }
}

fn axle(a: &AxleForm, body: BodyKind, x_m: f64, group: String) -> Axle {
    Axle {
        name: a.name.clone(),
        body,
        x_m,
        group,
        unsprung_mass_kg: a.unsprung_mass_kg,
        tire_stiffness_n_per_m: a.tire_stiffness_n_per_m,
        suspension_stiffness_n_per_m: a.suspension_stiffness_n_per_m,
        suspension_damping_ns_per_m: a.suspension_damping_ns_per_m,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The thesis vehicle in the thesis form (as `data/thesis-vehicle.json` was written).
    pub(crate) const THESIS_FORM: &str = r#"{
      "name": "thesis-optimum",
      "tractor": { "mass_kg": 2000.0, "pitch_inertia_kgm2": 10000.0 },
      "semitrailer": { "mass_kg": 14000.0, "pitch_inertia_kgm2": 300000.0 },
      "axles": [
        { "name": "steer", "unsprung_mass_kg": 270.0, "tire_stiffness_n_per_m": 788000.0,
          "suspension_stiffness_n_per_m": 180000.0, "suspension_damping_ns_per_m": 11000.0 },
        { "name": "drive 1", "unsprung_mass_kg": 520.0, "tire_stiffness_n_per_m": 1576000.0,
          "suspension_stiffness_n_per_m": 300000.0, "suspension_damping_ns_per_m": 22000.0 },
        { "name": "drive 2", "unsprung_mass_kg": 520.0, "tire_stiffness_n_per_m": 1576000.0,
          "suspension_stiffness_n_per_m": 300000.0, "suspension_damping_ns_per_m": 22000.0 },
        { "name": "trailer 1", "unsprung_mass_kg": 340.0, "tire_stiffness_n_per_m": 1576000.0,
          "suspension_stiffness_n_per_m": 300000.0, "suspension_damping_ns_per_m": 33000.0 },
        { "name": "trailer 2", "unsprung_mass_kg": 340.0, "tire_stiffness_n_per_m": 1576000.0,
          "suspension_stiffness_n_per_m": 300000.0, "suspension_damping_ns_per_m": 33000.0 }
      ],
      "fifth_wheel": { "stiffness_n_per_m": 20000000.0, "damping_ns_per_m": 200000.0 },
      "geometry_m": { "A1": 1.5, "B1": 2.8, "B2": 4.5, "B5": 3.0, "A2": 6.0, "B3": 5.6, "B4": 6.8 },
      "suspension_ranges": { "stiffness_n_per_m": [10000.0, 510000.0],
                             "damping_ns_per_m": [9000.0, 59000.0] },
      "source": "thesis Table 2.2 and Table 3.3"
    }"#;

    fn convert(json: &serde_json::Value) -> Result<Vehicle> {
        Vehicle::try_from(serde_json::from_value::<VehicleForm>(json.clone()).unwrap())
    }

    #[test]
    fn the_thesis_form_converts_to_the_preset() {
        let mut v: Vehicle = serde_json::from_str(THESIS_FORM).unwrap();
        let preset = Vehicle::thesis_optimum();
        v.description = preset.description.clone();
        assert_eq!(v, preset);
        assert_eq!(v.fifth_wheel.x_on_tractor_m, -3.0);
        assert_eq!(v.axles[4].x_m, -6.8);
        assert_eq!(v.axles[3].group, "trailer");
    }

    #[test]
    fn errors_name_the_field() {
        let thesis: serde_json::Value = serde_json::from_str(THESIS_FORM).unwrap();
        let err = |v: &serde_json::Value| convert(v).unwrap_err().to_string();
        let mut v = thesis.clone();
        v["geometry_m"]["B3"] = serde_json::json!(-1.0);
        assert!(err(&v).contains("geometry_m.B3"), "{}", err(&v));
        let mut v = thesis.clone();
        v["axles"].as_array_mut().unwrap().pop();
        assert!(err(&v).contains("exactly 5 axles"), "{}", err(&v));
        let mut v = thesis.clone();
        v["axles"][2]["x_m"] = serde_json::json!(-4.5);
        assert!(err(&v).contains("axles[2].x_m: is given"), "{}", err(&v));
        let mut v = thesis.clone();
        v["fifth_wheel"]["x_on_tractor_m"] = serde_json::json!(-3.0);
        assert!(
            err(&v).contains("fifth_wheel.x_on_tractor_m"),
            "{}",
            err(&v)
        );
        // The per-axle form needs every position.
        let mut general = serde_json::to_value(Vehicle::thesis_optimum()).unwrap();
        general["axles"][1].as_object_mut().unwrap().remove("group");
        assert!(err(&general).contains("axles[1].group: is required"));
        let mut general = serde_json::to_value(Vehicle::thesis_optimum()).unwrap();
        general["fifth_wheel"]
            .as_object_mut()
            .unwrap()
            .remove("x_on_semitrailer_m");
        assert!(err(&general).contains("fifth_wheel.x_on_semitrailer_m: is required"));
        let mut general = serde_json::to_value(Vehicle::thesis_optimum()).unwrap();
        general["axles"][0]["body"] = serde_json::json!("dolly");
        let e = serde_json::from_value::<VehicleForm>(general).unwrap_err();
        assert!(e.to_string().contains("tractor"), "{e}");
    }
}
