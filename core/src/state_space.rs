//! The state-space model (MODEL.md §4, thesis Eq. 3.8): x = [ṙ; r; x_q],
//! ẋ = A x + B ξ + B_u u, z = C_z x + D u.

use nalgebra::DMatrix;

use crate::error::Result;
use crate::inputs::RoadInput;
use crate::mechanics::{Mechanics, DOF};
use crate::variables::output_maps;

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
    /// C_z (variables × n), all variables of [`crate::variables::variable_infos`].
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
        let inv_mass = mech.mass.map_diagonal(|m| 1.0 / m);
        let minv = DMatrix::from_diagonal(&nalgebra::DVector::from_iterator(
            DOF,
            inv_mass.iter().copied(),
        ));
        let m_c = &minv * DMatrix::from_column_slice(DOF, DOF, mech.damping.as_slice());
        let m_k = &minv * DMatrix::from_column_slice(DOF, DOF, mech.stiffness.as_slice());
        let m_q = &minv * mech.road_stiffness() * &road.c;
        let m_f = &minv * mech.actuator_matrix();

        let mut a = DMatrix::zeros(n, n);
        a.view_mut((0, 0), (DOF, DOF)).copy_from(&(-m_c));
        a.view_mut((0, DOF), (DOF, DOF)).copy_from(&(-m_k));
        a.view_mut((0, MECHANICAL_STATES), (DOF, nq))
            .copy_from(&m_q);
        for i in 0..DOF {
            a[(DOF + i, i)] = 1.0;
        }
        a.view_mut((MECHANICAL_STATES, MECHANICAL_STATES), (nq, nq))
            .copy_from(&road.a);

        let mut b = DMatrix::zeros(n, road.b.ncols());
        b.view_mut((MECHANICAL_STATES, 0), road.b.shape())
            .copy_from(&road.b);
        let mut b_u = DMatrix::zeros(n, m_f.ncols());
        b_u.view_mut((0, 0), m_f.shape()).copy_from(&(-&m_f));

        let maps = output_maps(mech);
        let mut c = DMatrix::zeros(maps.len(), n);
        let mut d = DMatrix::zeros(maps.len(), b_u.ncols());
        let top = a.rows(0, DOF).into_owned();
        let top_u = b_u.rows(0, DOF).into_owned();
        for (row, map) in maps.iter().enumerate() {
            let acc = map.acceleration.transpose();
            let mut r = DMatrix::from_row_slice(1, DOF, acc.as_slice()) * &top;
            for j in 0..DOF {
                r[(0, DOF + j)] += map.displacement[j];
            }
            let road_row = DMatrix::from_row_slice(1, map.road.len(), &map.road) * &road.c;
            for j in 0..nq {
                r[(0, MECHANICAL_STATES + j)] += road_row[(0, j)];
            }
            c.set_row(row, &r.row(0));
            d.set_row(
                row,
                &(DMatrix::from_row_slice(1, DOF, acc.as_slice()) * &top_u).row(0),
            );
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
