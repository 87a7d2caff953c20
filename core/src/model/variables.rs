//! The response variables: the 14 performance variables of thesis Eq. 3.8 (in its order) and
//! the extras (axle accelerations, dynamic tire forces, then the driver's seat accelerations
//! of docs/model.md §12: vertical z̈_t + x·θ̈_t and fore-aft −h·θ̈_t). Each is one linear map
//! z = a·r̈ + d·r + e·q, used both for the state-space output matrix and for the frequency
//! response, so that the two can never disagree.

use serde::Serialize;

use crate::model::mechanics::{Mechanics, Row9, BODY_DOF};
use crate::model::vehicle::AXLES;

/// Number of performance variables (thesis Eq. 3.8a–n).
pub const PERFORMANCE_COUNT: usize = 14;
/// Number of driver's seat variables (vertical and fore-aft acceleration).
pub const DRIVER_VARIABLES: usize = 2;
/// Number of all response variables.
pub const VARIABLE_COUNT: usize = PERFORMANCE_COUNT + 2 * AXLES + DRIVER_VARIABLES;
/// Key of the driver's vertical seat acceleration.
pub const DRIVER_VERTICAL_KEY: &str = "driver_vertical_acc";
/// Key of the driver's fore-aft seat acceleration.
pub const DRIVER_FORE_AFT_KEY: &str = "driver_fore_aft_acc";
/// Key of the tractor pitch acceleration, the driver's rotational input.
pub const TRACTOR_PITCH_KEY: &str = "tractor_pitch_acc";

/// What a variable is called and measured in.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct VariableInfo {
    /// Stable key, e.g. `tractor_bounce_acc`.
    pub key: String,
    /// Human name, e.g. `tractor bounce acceleration`.
    pub name: String,
    /// Unit of the variable, e.g. `m/s²`.
    pub unit: &'static str,
    /// Unit of its mean square, e.g. `(m/s²)²`.
    pub mean_square_unit: &'static str,
    /// Unit of its PSD per Hz, e.g. `(m/s²)²/Hz`.
    pub psd_unit: &'static str,
}

/// z = a·r̈ + d·r + e·q.
#[derive(Debug, Clone)]
pub struct OutputMap {
    pub acceleration: Row9,
    pub displacement: Row9,
    pub road: [f64; AXLES],
}

fn info(key: String, name: String, unit: &'static str) -> VariableInfo {
    let (mean_square_unit, psd_unit) = match unit {
        "m/s²" => ("(m/s²)²", "(m/s²)²/Hz"),
        "rad/s²" => ("(rad/s²)²", "(rad/s²)²/Hz"),
        "m" => ("m²", "m²/Hz"),
        _ => ("N²", "N²/Hz"),
    };
    VariableInfo {
        key,
        name,
        unit,
        mean_square_unit,
        psd_unit,
    }
}

/// Names and units of all variables, performance variables first.
pub fn variable_infos() -> Vec<VariableInfo> {
    let body = [
        ("tractor_bounce_acc", "tractor bounce acceleration", "m/s²"),
        ("tractor_pitch_acc", "tractor pitch acceleration", "rad/s²"),
        (
            "semitrailer_bounce_acc",
            "semitrailer bounce acceleration",
            "m/s²",
        ),
        (
            "semitrailer_pitch_acc",
            "semitrailer pitch acceleration",
            "rad/s²",
        ),
    ];
    // One variable per axle i = 1..5 of each family; `#` stands for i in key and name.
    let per_axle = [
        (
            "suspension_#_deflection",
            "suspension # deflection (rattle space)",
            "m",
        ),
        ("tire_#_deflection", "tire # deflection", "m"),
        ("axle_#_acc", "axle # acceleration", "m/s²"),
        ("tire_#_force", "tire # dynamic force", "N"),
    ];
    let mut v: Vec<VariableInfo> = body
        .iter()
        .map(|&(key, name, unit)| info(key.into(), name.into(), unit))
        .collect();
    for (key, name, unit) in per_axle {
        v.extend((1..=AXLES).map(|i| {
            let n = i.to_string();
            info(key.replace('#', &n), name.replace('#', &n), unit)
        }));
    }
    v.push(info(
        DRIVER_VERTICAL_KEY.into(),
        "driver's seat vertical acceleration".into(),
        "m/s²",
    ));
    v.push(info(
        DRIVER_FORE_AFT_KEY.into(),
        "driver's seat fore-aft acceleration".into(),
        "m/s²",
    ));
    v
}

/// Index of the variable with `key`, if any.
pub fn variable_index(key: &str) -> Option<usize> {
    variable_infos().iter().position(|v| v.key == key)
}

/// The output maps of all variables for `mech`, in the order of [`variable_infos`].
pub fn output_maps(mech: &Mechanics) -> Vec<OutputMap> {
    let unit = |i: usize| {
        let mut r = Row9::zeros();
        r[i] = 1.0;
        r
    };
    let none = Row9::zeros();
    let mut maps = Vec::with_capacity(VARIABLE_COUNT);
    for i in 0..BODY_DOF {
        maps.push(OutputMap {
            acceleration: unit(i),
            displacement: none,
            road: [0.0; AXLES],
        });
    }
    for g in &mech.suspension_rows {
        maps.push(OutputMap {
            acceleration: none,
            displacement: *g,
            road: [0.0; AXLES],
        });
    }
    // Tire deflection e_i = u_i − q_i, scaled by `s` (1 for the deflection, kt_i for the force).
    let tire = |i: usize, s: f64| {
        let mut road = [0.0; AXLES];
        road[i] = -s;
        OutputMap {
            acceleration: none,
            displacement: unit(BODY_DOF + i) * s,
            road,
        }
    };
    maps.extend((0..AXLES).map(|i| tire(i, 1.0)));
    maps.extend((0..AXLES).map(|i| OutputMap {
        acceleration: unit(BODY_DOF + i),
        displacement: none,
        road: [0.0; AXLES],
    }));
    maps.extend((0..AXLES).map(|i| tire(i, mech.tire_stiffness[i])));
    // Driver's seat: z̈_t + x θ̈_t and −h θ̈_t.
    let seat = mech.driver_seat;
    let mut vertical = unit(0);
    vertical[1] = seat.x_m;
    for acceleration in [vertical, unit(1) * -seat.height_m] {
        maps.push(OutputMap {
            acceleration,
            displacement: none,
            road: [0.0; AXLES],
        });
    }
    maps
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::vehicle::Vehicle;

    #[test]
    fn infos_and_maps_line_up() {
        let infos = variable_infos();
        let maps = output_maps(&Mechanics::new(&Vehicle::thesis_optimum()));
        assert_eq!(infos.len(), VARIABLE_COUNT);
        assert_eq!(maps.len(), VARIABLE_COUNT);
        assert_eq!(infos[13].key, "tire_5_deflection");
        assert_eq!(maps[13].road[4], -1.0);
        assert_eq!(infos[14].key, "axle_1_acc");
        assert_eq!(maps[14].acceleration[4], 1.0);
        assert_eq!(infos[23].key, "tire_5_force");
        assert_eq!(maps[23].road[4], -1_576_000.0);
        assert_eq!(variable_index("suspension_3_deflection"), Some(6));
        assert_eq!(infos[24].key, DRIVER_VERTICAL_KEY);
        assert_eq!(maps[24].acceleration[0], 1.0);
        assert_eq!(maps[24].acceleration[1], 1.5);
        assert_eq!(infos[25].key, DRIVER_FORE_AFT_KEY);
        assert_eq!(maps[25].acceleration[1], -1.0);
        assert_eq!(variable_index(TRACTOR_PITCH_KEY), Some(1));
    }
}
