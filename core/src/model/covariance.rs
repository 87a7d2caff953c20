//! Covariance analysis (docs/model.md §5, thesis Eq. 3.13, 3.18): the steady-state covariance X of
//! the state from A X + X Aᵀ + W B Bᵀ = 0, and the mean squares E[z_i²] = (C_z X C_zᵀ)_ii.

use nalgebra::DMatrix;

use crate::error::Result;
use crate::linalg::lyapunov::{solve_lyapunov, solve_lyapunov_block_triangular};
use crate::model::state_space::{StateSpace, MECHANICAL_STATES};

/// Steady-state covariance and the mean squares of every variable.
#[derive(Debug, Clone)]
pub struct Covariance {
    /// X, symmetric positive semidefinite (n × n).
    pub state: DMatrix<f64>,
    /// E[z_i²] of every variable, in the order of [`crate::model::variables::variable_infos`].
    pub mean_squares: Vec<f64>,
    /// Relative residual of the Lyapunov solution.
    pub relative_residual: f64,
}

/// Mean squares of the rows of `c` for covariance `x`: diag(C X Cᵀ).
pub fn output_mean_squares(c: &DMatrix<f64>, x: &DMatrix<f64>) -> Vec<f64> {
    let cx = c * x;
    (0..c.nrows())
        .map(|i| cx.row(i).dot(&c.row(i)).max(0.0))
        .collect()
}

/// Covariance of the open-loop (passive) system. The road states drive the mechanics and not
/// the reverse, and the noise enters the road states only, so the block-triangular solver
/// applies; a system without that structure gets the dense one.
pub fn covariance(ss: &StateSpace) -> Result<Covariance> {
    let (n, split) = (ss.states(), MECHANICAL_STATES);
    let road_driven =
        ss.a.view((split, 0), (n - split, split))
            .iter()
            .all(|v| *v == 0.0)
            && ss.b.rows(0, split).iter().all(|v| *v == 0.0);
    let solution = if road_driven {
        let b_road = ss.b.rows(split, n - split);
        let q22 = b_road * b_road.transpose() * ss.noise_intensity;
        solve_lyapunov_block_triangular(&ss.a, split, &q22)?
    } else {
        solve_lyapunov(&ss.a, &ss.noise_covariance())?
    };
    Ok(Covariance {
        mean_squares: output_mean_squares(&ss.c, &solution.x),
        state: solution.x,
        relative_residual: solution.relative_residual,
    })
}
