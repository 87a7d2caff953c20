//! The equations of motion M r̈ + C ṙ + K r = K_q q (docs/model.md §1, thesis Eq. 2.1, 3.1)
//! for any axle layout.
//!
//! Coordinates r = \[z_t, θ_t, z_s, θ_s, u_1 … u_N\], axles front to back: 4 + N degrees of
//! freedom. A point x ahead of a body's CG moves z + x θ, so suspension i on body b at x_i has
//! the deflection row g_i (d_i = g_i·r) with 1 at z_b, x_i at θ_b and −1 at u_i; the fifth
//! wheel's row g_f has 1, x_f,t at the tractor's z, θ and −1, −x_f,s at the semitrailer's.
//! K = Σ k_i g_i g_iᵀ + k_f g_f g_fᵀ + diag(0,0,0,0,kt), C likewise without tires,
//! M = diag(m_t, I_t, m_s, I_s, m_u).

use nalgebra::{DMatrix, DVector};

use crate::model::seat::DriverSeat;
use crate::model::vehicle::{Vehicle, MAX_AXLES};

/// Number of sprung-body coordinates (z_t, θ_t, z_s, θ_s).
pub const BODY_DOF: usize = 4;
/// Largest number of generalized coordinates (4 + [`MAX_AXLES`]).
pub const MAX_DOF: usize = BODY_DOF + MAX_AXLES;

/// Names of the coordinates of a vehicle with `axles` axles, in the order of r.
pub fn coordinate_names(axles: usize) -> Vec<String> {
    let mut names: Vec<String> = [
        "tractor bounce",
        "tractor pitch",
        "semitrailer bounce",
        "semitrailer pitch",
    ]
    .map(String::from)
    .to_vec();
    names.extend((1..=axles).map(|i| format!("axle {i} bounce")));
    names
}

/// M, C, K, K_q and the deflection rows of one vehicle.
#[derive(Debug, Clone)]
pub struct Mechanics {
    /// M (dof × dof), diagonal.
    pub mass: DMatrix<f64>,
    pub damping: DMatrix<f64>,
    pub stiffness: DMatrix<f64>,
    /// Tire stiffnesses kt_i; K_q\[4+i, i\] = kt_i.
    pub tire_stiffness: Vec<f64>,
    /// Suspension deflection rows g_1..g_N.
    pub suspension_rows: Vec<DVector<f64>>,
    /// Fifth-wheel deflection row g_f.
    pub fifth_wheel_row: DVector<f64>,
    /// Fifth-wheel damping c_f, N·s/m.
    pub fifth_wheel_damping: f64,
    /// Where the driver's seat accelerations are taken.
    pub driver_seat: DriverSeat,
}

impl Mechanics {
    /// Builds the matrices of `v` (which should be validated; at most [`MAX_AXLES`] axles), with
    /// the driver's seat at its default ([`DriverSeat::default_for`]).
    pub fn new(v: &Vehicle) -> Self {
        Mechanics::with_seat(v, DriverSeat::default_for(v))
    }

    /// Builds the matrices of `v` with the driver's seat at `driver_seat`.
    pub fn with_seat(v: &Vehicle, driver_seat: DriverSeat) -> Self {
        let n = v.axles.len();
        assert!(n <= MAX_AXLES, "at most {MAX_AXLES} axles");
        let dof = BODY_DOF + n;
        let suspension_rows: Vec<DVector<f64>> = v
            .axles
            .iter()
            .enumerate()
            .map(|(i, a)| {
                let body = a.body.coordinate();
                let mut r = DVector::zeros(dof);
                r[body] = 1.0;
                r[body + 1] = a.x_m;
                r[BODY_DOF + i] = -1.0;
                r
            })
            .collect();
        let fw = &v.fifth_wheel;
        let mut fifth_wheel_row = DVector::zeros(dof);
        fifth_wheel_row[0] = 1.0;
        fifth_wheel_row[1] = fw.x_on_tractor_m;
        fifth_wheel_row[2] = -1.0;
        fifth_wheel_row[3] = -fw.x_on_semitrailer_m;

        // K = Σ (g gᵀ) k entry by entry, in place (the same operations as forming each outer
        // product and adding it, without the temporaries).
        let fifth = fifth_wheel_row.as_slice();
        let mut stiffness =
            DMatrix::from_fn(dof, dof, |r, c| fifth[r] * fifth[c] * fw.stiffness_n_per_m);
        let mut damping =
            DMatrix::from_fn(dof, dof, |r, c| fifth[r] * fifth[c] * fw.damping_ns_per_m);
        let mut mass = DMatrix::zeros(dof, dof);
        mass[(0, 0)] = v.tractor.mass_kg;
        mass[(1, 1)] = v.tractor.pitch_inertia_kgm2;
        mass[(2, 2)] = v.semitrailer.mass_kg;
        mass[(3, 3)] = v.semitrailer.pitch_inertia_kgm2;
        let mut tire_stiffness = Vec::with_capacity(n);
        for (i, (a, gi)) in v.axles.iter().zip(&suspension_rows).enumerate() {
            let g = gi.as_slice();
            let (k, c) = (
                a.suspension_stiffness_n_per_m,
                a.suspension_damping_ns_per_m,
            );
            for col in 0..dof {
                for row in 0..dof {
                    let outer = g[row] * g[col];
                    stiffness[(row, col)] += outer * k;
                    damping[(row, col)] += outer * c;
                }
            }
            stiffness[(BODY_DOF + i, BODY_DOF + i)] += a.tire_stiffness_n_per_m;
            mass[(BODY_DOF + i, BODY_DOF + i)] = a.unsprung_mass_kg;
            tire_stiffness.push(a.tire_stiffness_n_per_m);
        }
        Mechanics {
            mass,
            damping,
            stiffness,
            tire_stiffness,
            suspension_rows,
            fifth_wheel_row,
            fifth_wheel_damping: fw.damping_ns_per_m,
            driver_seat,
        }
    }

    /// Number of generalized coordinates, 4 + N.
    pub fn dof(&self) -> usize {
        self.mass.nrows()
    }

    /// Number of axles N.
    pub fn axles(&self) -> usize {
        self.tire_stiffness.len()
    }

    /// Names of the coordinates, in the order of r.
    pub fn coordinate_names(&self) -> Vec<String> {
        coordinate_names(self.axles())
    }

    /// K_q (dof × N).
    pub fn road_stiffness(&self) -> DMatrix<f64> {
        let mut kq = DMatrix::zeros(self.dof(), self.axles());
        for (i, kt) in self.tire_stiffness.iter().enumerate() {
            kq[(BODY_DOF + i, i)] = *kt;
        }
        kq
    }

    /// F = \[g_1ᵀ … g_Nᵀ\] (dof × N): how actuator forces in parallel with the suspensions enter.
    pub fn actuator_matrix(&self) -> DMatrix<f64> {
        DMatrix::from_fn(self.dof(), self.axles(), |r, i| self.suspension_rows[i][r])
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn matrices_are_symmetric_and_balanced() {
        let m = Mechanics::new(&Vehicle::thesis_optimum());
        assert_eq!(m.dof(), 9);
        assert_eq!(m.stiffness, m.stiffness.transpose());
        assert_eq!(m.damping, m.damping.transpose());
        // A rigid heave of everything (bodies and axles) stretches no suspension: only tires react.
        let mut heave = DVector::zeros(9);
        for i in [0, 2, 4, 5, 6, 7, 8] {
            heave[i] = 1.0;
        }
        let f = &m.stiffness * heave;
        for i in 0..BODY_DOF {
            assert!(f[i].abs() < 1e-6, "{f}");
        }
        assert_eq!(f[BODY_DOF], 788_000.0);
        assert_eq!(m.coordinate_names()[8], "axle 5 bounce");
    }
}
