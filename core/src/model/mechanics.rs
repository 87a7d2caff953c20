//! The 9-DOF equations of motion M r̈ + C ṙ + K r = K_q q (docs/model.md §1, thesis Eq. 2.1, 3.1).
//!
//! Coordinates r = \[z_t, θ_t, z_s, θ_s, u_1..u_5\]. Each suspension i has a deflection row g_i
//! (d_i = g_i·r), the fifth wheel g_f; K = Σ k_i g_i g_iᵀ + k_f g_f g_fᵀ + diag(0,0,0,0,kt),
//! C likewise without tires, M = diag(m_t, I_t, m_s, I_s, m_u).

use nalgebra::{DMatrix, SMatrix, SVector};

use crate::model::seat::DriverSeat;
use crate::model::vehicle::{Vehicle, AXLES};

/// Number of generalized coordinates.
pub const DOF: usize = 9;
/// Number of sprung-body coordinates (z_t, θ_t, z_s, θ_s).
pub const BODY_DOF: usize = 4;

/// Names of the coordinates, thesis order.
pub const COORDINATE_NAMES: [&str; DOF] = [
    "tractor bounce",
    "tractor pitch",
    "semitrailer bounce",
    "semitrailer pitch",
    "axle 1 bounce",
    "axle 2 bounce",
    "axle 3 bounce",
    "axle 4 bounce",
    "axle 5 bounce",
];

/// 9 × 9 matrix.
pub type Mat9 = SMatrix<f64, DOF, DOF>;
/// Deflection row g (as a column vector).
pub type Row9 = SVector<f64, DOF>;

/// M, C, K, K_q and the deflection rows of one vehicle.
#[derive(Debug, Clone)]
pub struct Mechanics {
    pub mass: Mat9,
    pub damping: Mat9,
    pub stiffness: Mat9,
    /// Tire stiffnesses kt_i; K_q\[4+i, i\] = kt_i.
    pub tire_stiffness: [f64; AXLES],
    /// Suspension deflection rows g_1..g_5.
    pub suspension_rows: [Row9; AXLES],
    /// Fifth-wheel deflection row g_f.
    pub fifth_wheel_row: Row9,
    /// Fifth-wheel damping c_f, N·s/m.
    pub fifth_wheel_damping: f64,
    /// Where the driver's seat accelerations are taken.
    pub driver_seat: DriverSeat,
}

impl Mechanics {
    /// Builds the matrices of `v` (which should be validated), with the driver's seat at its
    /// default ([`DriverSeat::default_for`]).
    pub fn new(v: &Vehicle) -> Self {
        Mechanics::with_seat(v, DriverSeat::default_for(v))
    }

    /// Builds the matrices of `v` with the driver's seat at `driver_seat`.
    pub fn with_seat(v: &Vehicle, driver_seat: DriverSeat) -> Self {
        let g = &v.geometry_m;
        let row = |body: usize, lever: f64, axle: usize| {
            let mut r = Row9::zeros();
            r[body] = 1.0;
            r[body + 1] = lever;
            r[BODY_DOF + axle] = -1.0;
            r
        };
        let suspension_rows = [
            row(0, g.A1, 0),
            row(0, -g.B1, 1),
            row(0, -g.B2, 2),
            row(2, -g.B3, 3),
            row(2, -g.B4, 4),
        ];
        let mut fifth_wheel_row = Row9::zeros();
        fifth_wheel_row[0] = 1.0;
        fifth_wheel_row[1] = -g.B5;
        fifth_wheel_row[2] = -1.0;
        fifth_wheel_row[3] = -g.A2;

        let fw = &v.fifth_wheel;
        let mut stiffness = fifth_wheel_row * fifth_wheel_row.transpose() * fw.stiffness_n_per_m;
        let mut damping = fifth_wheel_row * fifth_wheel_row.transpose() * fw.damping_ns_per_m;
        let mut mass = Mat9::zeros();
        mass[(0, 0)] = v.tractor.mass_kg;
        mass[(1, 1)] = v.tractor.pitch_inertia_kgm2;
        mass[(2, 2)] = v.semitrailer.mass_kg;
        mass[(3, 3)] = v.semitrailer.pitch_inertia_kgm2;
        let mut tire_stiffness = [0.0; AXLES];
        for (i, (a, gi)) in v.axles.iter().zip(&suspension_rows).enumerate() {
            let outer = gi * gi.transpose();
            stiffness += outer * a.suspension_stiffness_n_per_m;
            damping += outer * a.suspension_damping_ns_per_m;
            stiffness[(BODY_DOF + i, BODY_DOF + i)] += a.tire_stiffness_n_per_m;
            mass[(BODY_DOF + i, BODY_DOF + i)] = a.unsprung_mass_kg;
            tire_stiffness[i] = a.tire_stiffness_n_per_m;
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

    /// K_q (9 × 5).
    pub fn road_stiffness(&self) -> DMatrix<f64> {
        let mut kq = DMatrix::zeros(DOF, AXLES);
        for (i, kt) in self.tire_stiffness.iter().enumerate() {
            kq[(BODY_DOF + i, i)] = *kt;
        }
        kq
    }

    /// F = \[g_1ᵀ … g_5ᵀ\] (9 × 5): how actuator forces in parallel with the suspensions enter.
    pub fn actuator_matrix(&self) -> DMatrix<f64> {
        DMatrix::from_fn(DOF, AXLES, |r, i| self.suspension_rows[i][r])
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn matrices_are_symmetric_and_balanced() {
        let m = Mechanics::new(&Vehicle::thesis_optimum());
        assert_eq!(m.stiffness, m.stiffness.transpose());
        assert_eq!(m.damping, m.damping.transpose());
        // A rigid heave of everything (bodies and axles) stretches no suspension: only tires react.
        let mut heave = Row9::zeros();
        for i in [0, 2, 4, 5, 6, 7, 8] {
            heave[i] = 1.0;
        }
        let f = m.stiffness * heave;
        for i in 0..BODY_DOF {
            assert!(f[i].abs() < 1e-6, "{f}");
        }
        assert_eq!(f[BODY_DOF], 788_000.0);
    }
}
