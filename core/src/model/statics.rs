//! Static deflections (docs/model.md §8, thesis Table 3.5) with equal loads on the two axles of each
//! tandem.
//!
//! Semitrailer (weight W_s at its CG, fifth wheel A2 ahead, tandem at B3, B4 behind):
//! T = W_s A2 / (A2 + (B3 + B4)/2), fifth-wheel load P = W_s − T.
//! Tractor (W_t at its CG, P at B5 behind, axle 1 at A1 ahead, drive tandem at B1, B2 behind):
//! D = ((W_t + P) A1 + P B5) / (A1 + (B1 + B2)/2), F1 = W_t + P − D. Each tandem axle carries
//! half its tandem's load; deflection_i = load_i / k_i.

use serde::Serialize;

use crate::error::{Error, Result};
use crate::model::vehicle::{Vehicle, AXLES};

/// The load-sharing groups of axles (0-based) that the statics assumes: the steer axle alone,
/// the drive tandem and the trailer tandem, each tandem's axles carrying equal loads. The
/// design optimiser ties the suspensions of a group together (`"suspensions": "tandems"`).
pub const LOAD_SHARING_GROUPS: [&[usize]; 3] = [&[0], &[1, 2], &[3, 4]];

/// The static-deflection window of thesis Table 3.2, m: below it a suspension is too stiff for
/// a good ride, above it too soft to carry the load within the available travel.
pub const STATIC_DEFLECTION_WINDOW_M: [f64; 2] = [0.05, 0.15];

/// Static loads and deflections.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct StaticState {
    /// Load carried by each suspension, N.
    pub suspension_load_n: [f64; AXLES],
    /// Load of each tire on the road (suspension load + axle weight), N.
    pub tire_load_n: [f64; AXLES],
    /// Fifth-wheel load, N.
    pub fifth_wheel_load_n: f64,
    /// Static deflection of each suspension, m.
    pub suspension_deflection_m: [f64; AXLES],
}

impl StaticState {
    /// The stiffness range (N/m) that puts suspension `i`'s static deflection inside
    /// [`STATIC_DEFLECTION_WINDOW_M`]: [load / 0.15 m, load / 0.05 m].
    pub fn stiffness_for_window_n_per_m(&self, i: usize) -> [f64; 2] {
        let [lo, hi] = STATIC_DEFLECTION_WINDOW_M;
        let load = self.suspension_load_n[i];
        [load / hi, load / lo]
    }
}

/// Static state of `v` under gravity `g` (m/s²); an error if a suspension has no stiffness.
pub fn static_state(v: &Vehicle, gravity_m_per_s2: f64) -> Result<StaticState> {
    let geo = &v.geometry_m;
    let ws = v.semitrailer.mass_kg * gravity_m_per_s2;
    let wt = v.tractor.mass_kg * gravity_m_per_s2;
    let trailer_tandem = ws * geo.A2 / (geo.A2 + 0.5 * (geo.B3 + geo.B4));
    let fifth = ws - trailer_tandem;
    let drive_tandem =
        ((wt + fifth) * geo.A1 + fifth * geo.B5) / (geo.A1 + 0.5 * (geo.B1 + geo.B2));
    let steer = wt + fifth - drive_tandem;
    let suspension_load_n = [
        steer,
        0.5 * drive_tandem,
        0.5 * drive_tandem,
        0.5 * trailer_tandem,
        0.5 * trailer_tandem,
    ];
    let mut suspension_deflection_m = [0.0; AXLES];
    let mut tire_load_n = [0.0; AXLES];
    for (i, axle) in v.axles.iter().enumerate() {
        let k = axle.suspension_stiffness_n_per_m;
        if k <= 0.0 {
            return Err(Error::invalid(
                format!("vehicle.axles[{i}].suspension_stiffness_n_per_m"),
                "a static deflection needs a positive stiffness",
            ));
        }
        suspension_deflection_m[i] = suspension_load_n[i] / k;
        tire_load_n[i] = suspension_load_n[i] + axle.unsprung_mass_kg * gravity_m_per_s2;
    }
    Ok(StaticState {
        suspension_load_n,
        tire_load_n,
        fifth_wheel_load_n: fifth,
        suspension_deflection_m,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Thesis Table 3.5 with g = 10 m/s², within 0.1 %.
    #[test]
    fn table_3_5() {
        let s = static_state(&Vehicle::thesis_optimum(), 10.0).unwrap();
        let expected = [0.1286, 0.1133, 0.1133, 0.1148, 0.1148];
        for (got, want) in s.suspension_deflection_m.iter().zip(expected) {
            assert!((got / want - 1.0).abs() < 1e-3, "{got} vs {want}");
        }
        let [k_lo, k_hi] = s.stiffness_for_window_n_per_m(0);
        assert!((s.suspension_load_n[0] / k_lo - 0.15).abs() < 1e-15);
        assert!((s.suspension_load_n[0] / k_hi - 0.05).abs() < 1e-15);
        let g981 = static_state(&Vehicle::thesis_optimum(), 9.81).unwrap();
        assert!(
            (g981.suspension_deflection_m[0] / s.suspension_deflection_m[0] - 0.981).abs() < 1e-12
        );
    }
}
