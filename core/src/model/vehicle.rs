//! Vehicle parameters: the serde form of `data/*-vehicle.json`, the two built-in presets and
//! their validation (docs/model.md §2).

use serde::{Deserialize, Serialize};

use crate::error::{check_above, check_range, check_text, echo, number, Error, Result};
use crate::model::concave::MeasuredResponse;
use crate::model::parameter_ranges::{
    BODY_MASS_KG, FIFTH_WHEEL_DAMPING_NS_PER_M, FIFTH_WHEEL_STIFFNESS_N_PER_M, PITCH_INERTIA_KGM2,
    SUSPENSION_DAMPING_NS_PER_M, SUSPENSION_STIFFNESS_N_PER_M, TIRE_STIFFNESS_N_PER_M,
    UNSPRUNG_MASS_KG,
};

/// Number of axles (and axle suspensions) of the model.
pub const AXLES: usize = 5;

/// A rigid body of the model: sprung mass and pitch inertia about its centre of gravity.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Body {
    pub mass_kg: f64,
    pub pitch_inertia_kgm2: f64,
}

/// One axle: its unsprung mass, tire, and the suspension joining it to its body.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Axle {
    #[serde(default)]
    pub name: String,
    pub unsprung_mass_kg: f64,
    pub tire_stiffness_n_per_m: f64,
    pub suspension_stiffness_n_per_m: f64,
    pub suspension_damping_ns_per_m: f64,
}

/// The fifth-wheel coupling, a stiff vertical spring-damper.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct FifthWheel {
    pub stiffness_n_per_m: f64,
    pub damping_ns_per_m: f64,
}

/// Longitudinal distances in metres (docs/model.md §1): axle 1 is `A1` ahead of the tractor CG, axles
/// 2, 3 are `B1`, `B2` behind it, the fifth wheel is `B5` behind the tractor CG and `A2` ahead of
/// the semitrailer CG, axles 4, 5 are `B3`, `B4` behind the semitrailer CG.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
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

impl Geometry {
    /// Distance of each axle behind axle 1, `L_n` (docs/model.md §3), in metres; `L_1 = 0`.
    pub fn wheel_distances_m(&self) -> [f64; AXLES] {
        let tractor_to_trailer = self.A1 + self.B5 + self.A2;
        [
            0.0,
            self.A1 + self.B1,
            self.A1 + self.B2,
            tractor_to_trailer + self.B3,
            tractor_to_trailer + self.B4,
        ]
    }
}

/// Design range of the suspensions (thesis Table 2.2), used by sweeps and sliders.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SuspensionRanges {
    /// `[min, max]` stiffness in N/m.
    pub stiffness_n_per_m: [f64; 2],
    /// `[min, max]` damping in N·s/m.
    pub damping_ns_per_m: [f64; 2],
}

impl Default for SuspensionRanges {
    fn default() -> Self {
        SuspensionRanges {
            stiffness_n_per_m: [10_000.0, 510_000.0],
            damping_ns_per_m: [9_000.0, 59_000.0],
        }
    }
}

/// A tractor-semitrailer: the parameters of docs/model.md §2.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Vehicle {
    #[serde(default)]
    pub name: String,
    #[serde(default, skip_serializing_if = "String::is_empty")]
    pub description: String,
    pub tractor: Body,
    pub semitrailer: Body,
    pub axles: Vec<Axle>,
    pub fifth_wheel: FifthWheel,
    pub geometry_m: Geometry,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub suspension_ranges: Option<SuspensionRanges>,
    /// Road-test measurements of this vehicle, where there are some (CONCAVE, docs/model.md §9).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub measured: Option<MeasuredResponse>,
    #[serde(default, skip_serializing_if = "String::is_empty")]
    pub source: String,
}

/// Longest vehicle or axle name, characters.
pub const MAX_NAME_CHARS: usize = 100;
/// Longest description, source or other free text, characters.
pub const MAX_TEXT_CHARS: usize = 2000;

/// Names of the built-in presets.
pub const PRESETS: [&str; 2] = ["thesis-optimum", "concave-test-vehicle"];

const THESIS_JSON: &str = include_str!("../../data/thesis-vehicle.json");
const CONCAVE_JSON: &str = include_str!("../../data/concave-vehicle.json");

impl Vehicle {
    /// The built-in preset `name` (one of [`PRESETS`]).
    pub fn preset(name: &str) -> Result<Vehicle> {
        let json = match name {
            "thesis-optimum" => THESIS_JSON,
            "concave-test-vehicle" => CONCAVE_JSON,
            _ => {
                return Err(Error::invalid(
                    "vehicle",
                    format!(
                        "unknown preset {}; the presets are {}",
                        echo(name),
                        PRESETS.join(", ")
                    ),
                ))
            }
        };
        serde_json::from_str(json).map_err(|e| Error::invalid("vehicle", e.to_string()))
    }

    /// The thesis baseline with its optimum passive suspension (Tables 2.2 and 3.3).
    pub fn thesis_optimum() -> Vehicle {
        Vehicle::preset("thesis-optimum").expect("the built-in preset parses")
    }

    /// The CONCAVE road-test vehicle (Table 3.1).
    pub fn concave() -> Vehicle {
        Vehicle::preset("concave-test-vehicle").expect("the built-in preset parses")
    }

    /// The suspension design ranges: the vehicle's own, or those of thesis Table 2.2.
    pub fn ranges(&self) -> SuspensionRanges {
        self.suspension_ranges.clone().unwrap_or_default()
    }

    /// Longitudinal position of each of the tractor's axles, m ahead of the tractor's CG
    /// (behind it negative), steer axle first.
    pub fn tractor_axle_positions_m(&self) -> Vec<f64> {
        let g = &self.geometry_m;
        vec![g.A1, -g.B1, -g.B2]
    }

    /// Sets stiffness `k` (N/m) and damping `c` (N·s/m) of the suspensions whose indices
    /// (0-based) are in `axles`.
    pub fn set_suspension(&mut self, axles: &[usize], k: f64, c: f64) {
        for &i in axles {
            self.axles[i].suspension_stiffness_n_per_m = k;
            self.axles[i].suspension_damping_ns_per_m = c;
        }
    }

    /// Checks every parameter against its range ([`crate::model::parameter_ranges`]); the error
    /// names the field.
    /// Stability is checked separately, by the analysis ([`crate::model::modes`]).
    pub fn validate(&self) -> Result<()> {
        check_text("name", &self.name, MAX_NAME_CHARS)?;
        check_text("description", &self.description, MAX_TEXT_CHARS)?;
        check_text("source", &self.source, MAX_TEXT_CHARS)?;
        if let Some(m) = &self.measured {
            check_text("measured.road", &m.road, MAX_TEXT_CHARS)?;
            if m.other_cab_floor_peaks_hz.len() > 100 {
                return Err(Error::invalid(
                    "measured.other_cab_floor_peaks_hz",
                    format!(
                        "has {} entries; at most 100 are allowed",
                        m.other_cab_floor_peaks_hz.len()
                    ),
                ));
            }
        }
        let check = |field: &str, value: f64, (min, max): (f64, f64), unit: &str| {
            check_range(field, value, min, max, unit)
        };
        for (body, b) in [
            ("tractor", &self.tractor),
            ("semitrailer", &self.semitrailer),
        ] {
            check(&format!("{body}.mass_kg"), b.mass_kg, BODY_MASS_KG, "kg")?;
            check(
                &format!("{body}.pitch_inertia_kgm2"),
                b.pitch_inertia_kgm2,
                PITCH_INERTIA_KGM2,
                "kg·m²",
            )?;
        }
        if self.axles.len() != AXLES {
            return Err(Error::invalid(
                "axles",
                format!(
                    "the model has exactly {AXLES} axles (steer, two drive, two semitrailer); got {}",
                    self.axles.len()
                ),
            ));
        }
        for (i, a) in self.axles.iter().enumerate() {
            let f = |name: &str| format!("axles[{i}].{name}");
            check_text(&f("name"), &a.name, MAX_NAME_CHARS)?;
            check(
                &f("unsprung_mass_kg"),
                a.unsprung_mass_kg,
                UNSPRUNG_MASS_KG,
                "kg",
            )?;
            check(
                &f("tire_stiffness_n_per_m"),
                a.tire_stiffness_n_per_m,
                TIRE_STIFFNESS_N_PER_M,
                "N/m",
            )?;
            check(
                &f("suspension_stiffness_n_per_m"),
                a.suspension_stiffness_n_per_m,
                SUSPENSION_STIFFNESS_N_PER_M,
                "N/m",
            )?;
            check(
                &f("suspension_damping_ns_per_m"),
                a.suspension_damping_ns_per_m,
                SUSPENSION_DAMPING_NS_PER_M,
                "N·s/m",
            )?;
        }
        check(
            "fifth_wheel.stiffness_n_per_m",
            self.fifth_wheel.stiffness_n_per_m,
            FIFTH_WHEEL_STIFFNESS_N_PER_M,
            "N/m",
        )?;
        check(
            "fifth_wheel.damping_ns_per_m",
            self.fifth_wheel.damping_ns_per_m,
            FIFTH_WHEEL_DAMPING_NS_PER_M,
            "N·s/m",
        )?;
        let g = &self.geometry_m;
        check_above("geometry_m.A1", g.A1, 0.0, 50.0, "m")?;
        for (name, v) in [
            ("B1", g.B1),
            ("B2", g.B2),
            ("B5", g.B5),
            ("A2", g.A2),
            ("B3", g.B3),
            ("B4", g.B4),
        ] {
            check_range(&format!("geometry_m.{name}"), v, 0.0, 50.0, "m")?;
        }
        if let Some(r) = &self.suspension_ranges {
            for (name, [lo, hi], (min, max), unit) in [
                (
                    "stiffness_n_per_m",
                    r.stiffness_n_per_m,
                    SUSPENSION_STIFFNESS_N_PER_M,
                    "N/m",
                ),
                (
                    "damping_ns_per_m",
                    r.damping_ns_per_m,
                    SUSPENSION_DAMPING_NS_PER_M,
                    "N·s/m",
                ),
            ] {
                if !(lo.is_finite() && hi.is_finite() && min <= lo && lo < hi && hi <= max) {
                    return Err(Error::invalid(
                        format!("suspension_ranges.{name}"),
                        format!(
                            "[{}, {}] {unit} must satisfy {min} <= min < max <= {max}",
                            number(lo),
                            number(hi)
                        ),
                    ));
                }
            }
        }
        if let Some(m) = &self.measured {
            m.validate().map_err(|e| e.within("measured"))?;
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn presets_parse_and_validate() {
        for name in PRESETS {
            let v = Vehicle::preset(name).unwrap();
            assert_eq!(v.name, name);
            v.validate().unwrap();
        }
    }

    #[test]
    fn bad_values_name_the_field() {
        let mut v = Vehicle::thesis_optimum();
        v.axles[2].tire_stiffness_n_per_m = -1.0;
        let e = v.validate().unwrap_err().to_string();
        assert!(e.contains("axles[2].tire_stiffness_n_per_m"), "{e}");
        assert_eq!(
            e,
            "invalid axles[2].tire_stiffness_n_per_m: -1 N/m is outside the allowed range 10000 to 1000000000 N/m"
        );
        let mut v = Vehicle::thesis_optimum();
        v.axles.pop();
        assert!(v.validate().unwrap_err().to_string().contains("exactly 5"));
        assert!(Vehicle::preset("nope").is_err());
        let mut v = Vehicle::thesis_optimum();
        v.description = "x".repeat(MAX_TEXT_CHARS + 1);
        let e = v.validate().unwrap_err().to_string();
        assert!(
            e.contains("description") && e.contains("at most 2000"),
            "{e}"
        );
        let mut v = Vehicle::thesis_optimum();
        v.axles[3].name = "é".repeat(MAX_NAME_CHARS + 1);
        assert!(v
            .validate()
            .unwrap_err()
            .to_string()
            .contains("axles[3].name"));
    }

    #[test]
    fn wheel_distances() {
        let d = Vehicle::thesis_optimum().geometry_m.wheel_distances_m();
        assert_eq!(d, [0.0, 4.3, 6.0, 16.1, 17.3]);
    }
}
