//! A closed loop ẋ_c = A_c x_c + B_c w, z = C_c x_c, u = K_c x_c driven by independent white
//! noises w_j of intensity s_j: the full-state LQG loop (23 states, A − B_u K, thesis Eq. 4.23,
//! 4.35, 4.36, 4.49) and the H2 loop with its Kalman filter (46 states, Eq. 5.39–5.47) share
//! these computations.
//!
//! - Covariance (4.23, 5.43): A_c X + X A_cᵀ + B_c S B_cᵀ = 0, S = diag(s_j).
//! - Mean squares E[z_i²] = (C_c X C_cᵀ)_ii for every variable of
//!   [`crate::variables::variable_infos`]; variants μ_i E[z_i²] (4.35); actuator mean-square
//!   forces E[u_j²] = (K_c X K_cᵀ)_jj and variants ρ_j E[u_j²] (4.36).
//! - PSD per Hz, single-sided (4.49, 5.47): S_z,ii(f) = Σ_j 2 s_j |H_ij(j2πf)|² with
//!   H = C_c (jωI − A_c)⁻¹ B_c. A_c is reduced once to complex Schur form A_c = U T U*, so each
//!   frequency costs one triangular solve (jωI − T) Y = U* B_c and one product (C_c U) Y.
//! - Modes: the eigenvalues of A_c.

use nalgebra::DMatrix;
use num_complex::Complex64;
use serde::Serialize;

use crate::covariance::output_mean_squares;
use crate::error::{Error, Result};
use crate::lyapunov::{solve_lyapunov, LyapunovSolution};
use crate::modes::{check_stable, eigenvalues};

use super::weights::ControlWeights;
use crate::variables::PERFORMANCE_COUNT;
use crate::vehicle::AXLES;

/// The closed-loop system.
#[derive(Debug, Clone)]
pub struct ClosedLoop {
    /// A_c.
    pub a: DMatrix<f64>,
    /// B_c, one column per white noise.
    pub b: DMatrix<f64>,
    /// Intensity s_j of each noise (column of `b`).
    pub intensities: Vec<f64>,
    /// C_c: every response variable (24 rows; the first 14 are the performance variables).
    pub c: DMatrix<f64>,
    /// K_c: the actuator forces u = K_c x_c (5 rows).
    pub actuator: DMatrix<f64>,
}

/// A closed-loop eigenvalue: one of each complex pair (Im λ > 0) or a real one.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ClosedLoopMode {
    /// λ as [re, im], 1/s.
    pub eigenvalue: [f64; 2],
    /// |λ| / 2π, Hz.
    pub natural_frequency_hz: f64,
    /// −Re λ / |λ|.
    pub damping_ratio: f64,
    pub overdamped: bool,
}

/// What the closed loop achieves.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Performance {
    /// E[z_i²] of every response variable (24), closed loop.
    pub mean_squares: Vec<f64>,
    /// μ_i E[z_i²] of the 14 performance variables (4.35).
    pub variants: [f64; PERFORMANCE_COUNT],
    /// E[u_j²] of the five actuator forces, N².
    pub actuator_mean_squares: [f64; AXLES],
    /// ρ_j E[u_j²] (4.36).
    pub actuator_variants: [f64; AXLES],
    /// Relative residual of the covariance Lyapunov solution.
    pub covariance_residual: f64,
}

impl ClosedLoop {
    /// B_c S B_cᵀ.
    pub fn noise_covariance(&self) -> DMatrix<f64> {
        let scaled = DMatrix::from_fn(self.b.nrows(), self.b.ncols(), |r, c| {
            self.b[(r, c)] * self.intensities[c]
        });
        scaled * self.b.transpose()
    }

    /// Steady-state covariance of the closed-loop state; an error if the loop is unstable.
    pub fn covariance(&self) -> Result<LyapunovSolution> {
        solve_lyapunov(&self.a, &self.noise_covariance())
    }

    /// Relative residual of a covariance `x`:
    /// ‖A_c X + X A_cᵀ + B_c S B_cᵀ‖_F / (2 ‖A_c‖_F ‖X‖_F + ‖B_c S B_cᵀ‖_F), as in
    /// [`crate::lyapunov`].
    pub fn covariance_residual(&self, x: &DMatrix<f64>) -> f64 {
        let q = self.noise_covariance();
        let ax = &self.a * x;
        let residual = (&ax + ax.transpose() + &q).norm();
        let scale = 2.0 * self.a.norm() * x.norm() + q.norm();
        if scale > 0.0 {
            residual / scale
        } else {
            0.0
        }
    }

    /// Mean squares, variants and actuator forces under `weights`.
    pub fn performance(&self, weights: &ControlWeights) -> Result<Performance> {
        self.performance_with(&self.covariance()?, weights)
    }

    /// [`ClosedLoop::performance`] from a covariance already solved.
    pub fn performance_with(
        &self,
        cov: &LyapunovSolution,
        weights: &ControlWeights,
    ) -> Result<Performance> {
        let mean_squares = output_mean_squares(&self.c, &cov.x);
        let forces = output_mean_squares(&self.actuator, &cov.x);
        let actuator_mean_squares: [f64; AXLES] = std::array::from_fn(|j| forces[j]);
        Ok(Performance {
            variants: std::array::from_fn(|i| weights.mu[i] * mean_squares[i]),
            actuator_variants: std::array::from_fn(|j| weights.rho[j] * actuator_mean_squares[j]),
            actuator_mean_squares,
            mean_squares,
            covariance_residual: cov.relative_residual,
        })
    }

    /// Eigenvalues of A_c sorted by natural frequency; an error if any has Re λ ≥ 0.
    pub fn modes(&self) -> Result<Vec<ClosedLoopMode>> {
        let eig = eigenvalues(&self.a)?;
        check_stable(&eig)?;
        let mut modes: Vec<ClosedLoopMode> = eig
            .iter()
            .filter(|l| l.im >= 0.0)
            .map(|l| {
                let overdamped = l.im == 0.0;
                ClosedLoopMode {
                    eigenvalue: [l.re, l.im],
                    natural_frequency_hz: l.norm() / std::f64::consts::TAU,
                    damping_ratio: -l.re / l.norm(),
                    overdamped,
                }
            })
            .collect();
        modes.sort_by(|a, b| a.natural_frequency_hz.total_cmp(&b.natural_frequency_hz));
        Ok(modes)
    }

    /// Single-sided PSD per Hz of every response variable on `frequency_hz`:
    /// `psd[variable][point]` (module doc).
    pub fn psd(&self, frequency_hz: &[f64]) -> Result<Vec<Vec<f64>>> {
        let method = "closed-loop frequency response";
        let n = self.a.nrows();
        let schur = nalgebra::Schur::try_new(self.a.map(Complex64::from), f64::EPSILON, 10_000)
            .ok_or_else(|| Error::numerical(method, "the Schur iteration did not converge"))?;
        let (u, t) = schur.unpack();
        let scale = t.norm();
        if (0..n).any(|i| (i + 1..n).any(|r| t[(r, i)].norm() > 1e-12 * scale)) {
            return Err(Error::numerical(
                method,
                "the complex Schur form is not triangular",
            ));
        }
        let weighted = DMatrix::from_fn(self.b.nrows(), self.b.ncols(), |r, c| {
            Complex64::from(self.b[(r, c)] * (2.0 * self.intensities[c]).sqrt())
        });
        let input = u.adjoint() * weighted;
        let output = self.c.map(Complex64::from) * &u;
        let mut psd = vec![Vec::with_capacity(frequency_hz.len()); self.c.nrows()];
        let mut shifted = -&t;
        for &f in frequency_hz {
            let jw = Complex64::new(0.0, std::f64::consts::TAU * f);
            for i in 0..n {
                shifted[(i, i)] = jw - t[(i, i)];
            }
            let mut y = input.clone();
            if !shifted.solve_upper_triangular_mut(&mut y) {
                return Err(Error::Unstable {
                    reason: format!(
                        "the closed loop has an eigenvalue at {f} Hz on the imaginary axis"
                    ),
                });
            }
            let h = &output * y;
            for (i, s) in psd.iter_mut().enumerate() {
                s.push(h.row(i).iter().map(|v| v.norm_sqr()).sum());
            }
        }
        Ok(psd)
    }
}
