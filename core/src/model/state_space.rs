//! The state-space model (docs/model.md §4, thesis Eq. 3.8): x = [ṙ; r; x_q],
//! ẋ = A x + B ξ + B_u u, z = C_z x + D u.

use nalgebra::DMatrix;

use crate::error::Result;
use crate::model::inputs::RoadInput;
use crate::model::mechanics::{Mechanics, DOF};
use crate::model::variables::output_maps;

/// Number of mechanical states [ṙ; r].
pub const MECHANICAL_STATES: usize = 2 * DOF;

/// The linear system of one vehicle on one road input.
#[derive(Debug, Clone)]
pub struct StateSpace {
    /// A (n × n).
    pub a: DMatrix<f64>,
    /// B (n × noises), from the road white noise(s).
    pub b: DMatrix<f64>,
    /// B_u (n × 5), from actuator forces in parallel with the suspensions (Eq. 4.10).
    pub b_u: DMatrix<f64>,
    /// C_z (variables × n), all variables of [`crate::model::variables::variable_infos`].
    pub c: DMatrix<f64>,
    /// D (variables × 5), the actuator feedthrough into the accelerations.
    pub d: DMatrix<f64>,
    /// Intensity W of each white noise, E[ξ(t)ξ(τ)] = W δ(t − τ).
    pub noise_intensity: f64,
}

impl StateSpace {
    /// Assembles the system of `mech` driven by `input` (not `Exact`, which has no realization).
    pub fn new(mech: &Mechanics, input: &RoadInput) -> Result<Self> {
        let road = input.dynamics()?;
        let nq = road.a.nrows();
        let n = MECHANICAL_STATES + nq;
        let inv_mass: [f64; DOF] = std::array::from_fn(|i| 1.0 / mech.mass[(i, i)]);
        let actuators = mech.actuator_matrix();
        let kq = mech.road_stiffness();

        // Top block rows: r̈ = −M⁻¹C ṙ − M⁻¹K r + M⁻¹K_q C_q x_q (+ −M⁻¹F u).
        let mut a = DMatrix::zeros(n, n);
        let mut b_u = DMatrix::zeros(n, actuators.ncols());
        for i in 0..DOF {
            for j in 0..DOF {
                a[(i, j)] = -inv_mass[i] * mech.damping[(i, j)];
                a[(i, DOF + j)] = -inv_mass[i] * mech.stiffness[(i, j)];
            }
            for j in 0..nq {
                let force: f64 = (0..kq.ncols()).map(|w| kq[(i, w)] * road.c[(w, j)]).sum();
                a[(i, MECHANICAL_STATES + j)] = inv_mass[i] * force;
            }
            for j in 0..actuators.ncols() {
                b_u[(i, j)] = -inv_mass[i] * actuators[(i, j)];
            }
            a[(DOF + i, i)] = 1.0;
        }
        a.view_mut((MECHANICAL_STATES, MECHANICAL_STATES), (nq, nq))
            .copy_from(&road.a);
        let mut b = DMatrix::zeros(n, road.b.ncols());
        b.view_mut((MECHANICAL_STATES, 0), road.b.shape())
            .copy_from(&road.b);

        // Output rows: z = a·(top rows of A) + d·r + e·C_q x_q, D = a·(top rows of B_u).
        let maps = output_maps(mech);
        let mut c = DMatrix::zeros(maps.len(), n);
        let mut d = DMatrix::zeros(maps.len(), b_u.ncols());
        for (row, map) in maps.iter().enumerate() {
            for k in (0..DOF).filter(|&k| map.acceleration[k] != 0.0) {
                let w = map.acceleration[k];
                for j in 0..n {
                    c[(row, j)] += w * a[(k, j)];
                }
                for j in 0..b_u.ncols() {
                    d[(row, j)] += w * b_u[(k, j)];
                }
            }
            for j in 0..DOF {
                c[(row, DOF + j)] += map.displacement[j];
            }
            for (w, &e) in map.road.iter().enumerate().filter(|(_, e)| **e != 0.0) {
                for j in 0..nq {
                    c[(row, MECHANICAL_STATES + j)] += e * road.c[(w, j)];
                }
            }
        }
        Ok(StateSpace {
            a,
            b,
            b_u,
            c,
            d,
            noise_intensity: input.noise_intensity(),
        })
    }

    /// Number of states.
    pub fn states(&self) -> usize {
        self.a.nrows()
    }

    /// The 18 × 18 mechanical block of A, whose eigenvalues are the vehicle's modes.
    pub fn mechanical_block(&self) -> DMatrix<f64> {
        self.a
            .view((0, 0), (MECHANICAL_STATES, MECHANICAL_STATES))
            .into_owned()
    }

    /// The noise covariance term W B Bᵀ of the Lyapunov equation (Eq. 3.13).
    pub fn noise_covariance(&self) -> DMatrix<f64> {
        &self.b * self.b.transpose() * self.noise_intensity
    }
}
