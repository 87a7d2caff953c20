//! A closed loop ẋ_c = A_c x_c + B_c w, z = C_c x_c, u = K_c x_c driven by independent white
//! noises w_j of intensity s_j: the full-state LQG loop (23 states, A − B_u K, thesis Eq. 4.23,
//! 4.35, 4.36, 4.49) and the H2 loop with its Kalman filter (46 states, Eq. 5.39–5.47) share
//! these computations.
//!
//! - Covariance (4.23, 5.43): A_c X + X A_cᵀ + B_c S B_cᵀ = 0, S = diag(s_j).
//! - Mean squares E[z_i²] = (C_c X C_cᵀ)_ii for every variable of
//!   [`crate::model::variables::variable_infos`]; variants μ_i E[z_i²] (4.35); actuator mean-square
//!   forces E[u_j²] = (K_c X K_cᵀ)_jj and variants ρ_j E[u_j²] (4.36).
//! - PSD per Hz, single-sided (4.49, 5.47): S_z,ii(f) = Σ_j 2 s_j |H_ij(j2πf)|² with
//!   H = C_c (jωI − A_c)⁻¹ B_c, by Laub's Hessenberg method (O(n²) per frequency, no
//!   iteration, no allocation per frequency):
//!   - each diagonal block A = Q H Qᵀ is reduced once to upper Hessenberg form (Householder);
//!     at each ω, jωI − H is factored by n − 1 eliminations between adjacent columns with
//!     partial pivoting and solved for the transformed right-hand sides Qᵀ b; the outputs are
//!     (C Q) x.
//!   - The exact zero blocks of A_c are used. Within a block-triangular chain (the mechanical
//!     states driven by the road-input states) the solve is a block back-substitution, each
//!     diagonal block in its own Hessenberg form, that skips the trailing blocks where the
//!     right-hand side is zero.
//!   - A split A_c = [A₁₁ A₁₂; 0 A₂₂], C_c = [C₁ C₂] (the H2 loop on [x; e]) goes through the
//!     low rank of the coupling, [A₁₂; C₂] = [U₁; U₂] V (truncated SVD; rank 5 for H2, where
//!     A₁₂ = B_u K and C₂ = D K): with R_i = (jωI − A_ii)⁻¹,
//!     H = C₁R₁B₁ + T V R₂ B₂, T = C₁R₁U₁ + U₂. Block 1 is solved for the noise columns that
//!     drive it and the r columns of U₁, block 2 (as A₂₂ᵀ) for the r rows of V. The noise
//!     columns that drive block 2 only (the sensor noises) add ‖T_i W‖² to S_z,ii with
//!     W = V R₂ B₂ S^½, computed as ‖T_i L‖² from the LQ factorisation W = L Q (modified
//!     Gram–Schmidt, whose L is backward stable), after an orthogonal compression of those
//!     columns of B₂ (QR), which changes no such norm. The split, if any, is the one with the
//!     fewest estimated multiply–adds.
//!
//!   For the 46-state H2 loop this is, per frequency, the factorisations of the diagonal blocks
//!   (orders 18, 5 and 23) and 2r + 1 = 11 solves, instead of a 46-state solve for every noise
//!   column (24 with full measurements). The results agree with a dense complex LU per
//!   frequency to a few 1e-12 of Σ_j (Σ_l |C_il| |X_lj|)², the size of the terms rounding
//!   acts on (see the tests).
//! - Modes: the eigenvalues of A_c.

use nalgebra::DMatrix;
use serde::Serialize;

use crate::error::{Error, Result};
use crate::linalg::lyapunov::{solve_lyapunov, LyapunovSolution};
use crate::model::covariance::output_mean_squares;
use crate::model::modes::{check_stable, eigenvalues};

use super::weights::ControlWeights;
use crate::model::variables::PERFORMANCE_COUNT;
use crate::model::vehicle::AXLES;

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
    /// [`crate::linalg::lyapunov`].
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
    /// `psd[variable][point]`, by the method of the module doc. An error if jωI − A_c is
    /// singular at a grid frequency.
    pub fn psd(&self, frequency_hz: &[f64]) -> Result<Vec<Vec<f64>>> {
        let mut psd = vec![Vec::with_capacity(frequency_hz.len()); self.c.nrows()];
        let Some(mut response) = FrequencyResponse::new(self) else {
            for s in &mut psd {
                s.resize(frequency_hz.len(), 0.0);
            }
            return Ok(psd);
        };
        let mut point = vec![0.0; self.c.nrows()];
        for &f in frequency_hz {
            if !response.psd_at(std::f64::consts::TAU * f, &mut point) {
                return Err(Error::Unstable {
                    reason: format!(
                        "the closed loop has an eigenvalue at {f} Hz on the imaginary axis"
                    ),
                });
            }
            if point.iter().any(|v| !v.is_finite()) {
                return Err(Error::numerical(
                    "closed-loop frequency response",
                    format!("the PSD at {f} Hz is not finite"),
                ));
            }
            for (s, &v) in psd.iter_mut().zip(&point) {
                s.push(v);
            }
        }
        Ok(psd)
    }
}

/// A real upper Hessenberg matrix H and, at one ω, the factors of M = jωI − H by Laub's
/// elimination of the subdiagonal with partial pivoting between neighbours, done here between
/// adjacent columns from the last one (his row elimination applied to Mᵀ) so that every loop
/// runs over contiguous column-major memory: step k = n − 2, …, 0 clears M_{k+1,k} by
/// pivoting on the larger of the entries in row k + 1 of columns k and k + 1,
/// M F_{n−2} ⋯ F₀ = U with F_k = Π_k (I − l_k e_{k+1} e_kᵀ) and Π_k swapping columns k and
/// k + 1 or not. Then M⁻¹ = F_{n−2} ⋯ F₀ U⁻¹. When Π_k swaps, column k + 1 of U is column k
/// of M itself (real but for jω in row k) and is read from H. O(n²) per frequency, in place,
/// no allocation; complex arrays hold separate real and imaginary parts.
struct ShiftedHessenberg {
    n: usize,
    /// H, column-major.
    h: Vec<f64>,
    /// U, column-major: U_ik at k n + i (i ≤ k); the columns taken from M are not stored.
    u_re: Vec<f64>,
    u_im: Vec<f64>,
    /// 1 / U_kk.
    pivot_re: Vec<f64>,
    pivot_im: Vec<f64>,
    /// l_k.
    l_re: Vec<f64>,
    l_im: Vec<f64>,
    /// Π_k swaps columns k and k + 1 (and column k + 1 of U is column k of M).
    swap: Vec<bool>,
    /// The column being eliminated.
    w_re: Vec<f64>,
    w_im: Vec<f64>,
    omega: f64,
}

impl ShiftedHessenberg {
    /// `h` must be upper Hessenberg with at least one row.
    fn new(h: &DMatrix<f64>) -> Self {
        let n = h.nrows();
        ShiftedHessenberg {
            n,
            h: column_major(h),
            u_re: vec![0.0; n * n],
            u_im: vec![0.0; n * n],
            pivot_re: vec![0.0; n],
            pivot_im: vec![0.0; n],
            l_re: vec![0.0; n - 1],
            l_im: vec![0.0; n - 1],
            swap: vec![false; n - 1],
            w_re: vec![0.0; n],
            w_im: vec![0.0; n],
            omega: 0.0,
        }
    }

    /// Factors jωI − H; false if it is singular.
    fn factor(&mut self, omega: f64) -> bool {
        let n = self.n;
        self.omega = omega;
        let (w_re, w_im) = (&mut self.w_re[..], &mut self.w_im[..]);
        // The working column starts as the last column of jωI − H.
        for ((wr, wi), &h) in w_re
            .iter_mut()
            .zip(w_im.iter_mut())
            .zip(&self.h[(n - 1) * n..])
        {
            *wr = -h;
            *wi = 0.0;
        }
        w_im[n - 1] = omega;
        for k in (0..n - 1).rev() {
            // Rows 0..=k+1 of column k of jωI − H: −h, plus jω in row k.
            let column = &self.h[k * n..k * n + k + 2];
            let (ar, ai) = (w_re[k + 1], w_im[k + 1]);
            let b = -column[k + 1];
            let (wr, wi) = (&mut w_re[..k + 2], &mut w_im[..k + 2]);
            let (lr, li);
            if b * b > ar * ar + ai * ai {
                // Column k is the pivot; the working column is eliminated against it.
                self.swap[k] = true;
                (lr, li) = (ar / b, ai / b);
                for i in 0..k + 2 {
                    wr[i] += lr * column[i];
                    wi[i] += li * column[i];
                }
                wr[k] += li * omega;
                wi[k] -= lr * omega;
                self.pivot_re[k + 1] = 1.0 / b;
                self.pivot_im[k + 1] = 0.0;
            } else {
                if ar == 0.0 && ai == 0.0 {
                    return false;
                }
                self.swap[k] = false;
                let a2 = ar * ar + ai * ai;
                (lr, li) = (b * ar / a2, -b * ai / a2);
                self.u_re[(k + 1) * n..(k + 1) * n + k + 2].copy_from_slice(wr);
                self.u_im[(k + 1) * n..(k + 1) * n + k + 2].copy_from_slice(wi);
                for i in 0..k + 2 {
                    let (xr, xi) = (wr[i], wi[i]);
                    wr[i] = -column[i] - (lr * xr - li * xi);
                    wi[i] = -(lr * xi + li * xr);
                }
                wi[k] += omega;
                (self.pivot_re[k + 1], self.pivot_im[k + 1]) = (ar / a2, -ai / a2);
            }
            self.l_re[k] = lr;
            self.l_im[k] = li;
        }
        let (ar, ai) = (w_re[0], w_im[0]);
        let a2 = ar * ar + ai * ai;
        self.u_re[0] = ar;
        self.u_im[0] = ai;
        (self.pivot_re[0], self.pivot_im[0]) = (ar / a2, -ai / a2);
        a2 != 0.0
            && self
                .pivot_re
                .iter()
                .chain(&self.pivot_im)
                .all(|v| v.is_finite())
    }

    /// x ← (jωI − H)⁻¹ x for one complex column x of length n, with the factors of the
    /// last [`Self::factor`]: y = U⁻¹ x by columns of U, then x = F_{n−2} ⋯ F₀ y.
    fn solve(&self, x_re: &mut [f64], x_im: &mut [f64]) {
        let n = self.n;
        let (x_re, x_im) = (&mut x_re[..n], &mut x_im[..n]);
        for k in (0..n).rev() {
            let (xr, xi) = (x_re[k], x_im[k]);
            let (pr, pi) = (self.pivot_re[k], self.pivot_im[k]);
            let (yr, yi) = (xr * pr - xi * pi, xr * pi + xi * pr);
            x_re[k] = yr;
            x_im[k] = yi;
            let (cr, ci) = (&mut x_re[..k], &mut x_im[..k]);
            if k > 0 && self.swap[k - 1] {
                // Column k of U is column k − 1 of jωI − H: −h, plus jω in row k − 1.
                let h = &self.h[(k - 1) * n..(k - 1) * n + k];
                for i in 0..k {
                    cr[i] += h[i] * yr;
                    ci[i] += h[i] * yi;
                }
                cr[k - 1] += self.omega * yi;
                ci[k - 1] -= self.omega * yr;
            } else {
                let (ur, ui) = (&self.u_re[k * n..k * n + k], &self.u_im[k * n..k * n + k]);
                for i in 0..k {
                    cr[i] -= ur[i] * yr - ui[i] * yi;
                    ci[i] -= ur[i] * yi + ui[i] * yr;
                }
            }
        }
        // F_k: x_{k+1} −= l_k x_k, then swap x_k and x_{k+1} if Π_k does; the entry moving on
        // to step k + 1 is kept in (cr, ci).
        let (mut cr, mut ci) = (x_re[0], x_im[0]);
        for k in 0..n - 1 {
            let (lr, li) = (self.l_re[k], self.l_im[k]);
            let next_re = x_re[k + 1] - (lr * cr - li * ci);
            let next_im = x_im[k + 1] - (lr * ci + li * cr);
            if self.swap[k] {
                x_re[k] = next_re;
                x_im[k] = next_im;
            } else {
                x_re[k] = cr;
                x_im[k] = ci;
                (cr, ci) = (next_re, next_im);
            }
        }
        x_re[n - 1] = cr;
        x_im[n - 1] = ci;
    }
}

/// jωI − A for a block upper triangular A = Q Ã Qᵀ: Q = diag(Q_i) orthogonal, the diagonal
/// blocks Ã_ii = H_i upper Hessenberg (the finest blocks of [`block_splits`], e.g. the
/// mechanical and the road-input states), solved by block back-substitution
/// x̃_i = (jωI − H_i)⁻¹ (b̃_i + Σ_{j>i} Ã_ij x̃_j), starting at the last block in which b̃ is
/// nonzero.
struct ShiftedBlocks {
    /// First row of each diagonal block, then n.
    starts: Vec<usize>,
    blocks: Vec<ShiftedHessenberg>,
    /// (i, j, Ã_ij column-major) for the nonzero couplings, i < j.
    couplings: Vec<(usize, usize, Vec<f64>)>,
}

impl ShiftedBlocks {
    /// The blocks of the square, nonempty `a`, and Q.
    fn new(a: &DMatrix<f64>) -> (Self, DMatrix<f64>) {
        let n = a.nrows();
        let mut starts = vec![0];
        starts.extend(block_splits(a));
        starts.push(n);
        let mut q = DMatrix::zeros(n, n);
        let mut blocks = Vec::new();
        for w in starts.windows(2) {
            let size = w[1] - w[0];
            let (qi, hi) = hessenberg(a.view((w[0], w[0]), (size, size)).into_owned());
            q.view_mut((w[0], w[0]), (size, size)).copy_from(&qi);
            blocks.push(ShiftedHessenberg::new(&hi));
        }
        let mut couplings = Vec::new();
        for (i, wi) in starts.windows(2).enumerate() {
            for (j, wj) in starts.windows(2).enumerate().skip(i + 1) {
                let (ni, nj) = (wi[1] - wi[0], wj[1] - wj[0]);
                let aij = a.view((wi[0], wj[0]), (ni, nj));
                if aij.iter().any(|&v| v != 0.0) {
                    let qi = q.view((wi[0], wi[0]), (ni, ni));
                    let qj = q.view((wj[0], wj[0]), (nj, nj));
                    couplings.push((i, j, column_major(&(qi.transpose() * aij * qj))));
                }
            }
        }
        (
            ShiftedBlocks {
                starts,
                blocks,
                couplings,
            },
            q,
        )
    }

    fn n(&self) -> usize {
        self.starts[self.starts.len() - 1]
    }

    /// Factors every diagonal block at ω; false if one is singular.
    fn factor(&mut self, omega: f64) -> bool {
        self.blocks.iter_mut().all(|b| b.factor(omega))
    }

    /// x ← (jωI − Ã)⁻¹ x for one complex column of length n; returns the number of leading
    /// rows of the result that can be nonzero (the rest are zero).
    fn solve(&self, x_re: &mut [f64], x_im: &mut [f64]) -> usize {
        let Some(last) = (0..self.n())
            .rev()
            .find(|&i| x_re[i] != 0.0 || x_im[i] != 0.0)
        else {
            return 0;
        };
        let top = self.starts.partition_point(|&s| s <= last) - 1;
        for i in (0..=top).rev() {
            let (start, end) = (self.starts[i], self.starts[i + 1]);
            let (head_re, tail_re) = x_re.split_at_mut(end);
            let (head_im, tail_im) = x_im.split_at_mut(end);
            let (xr, xi) = (&mut head_re[start..], &mut head_im[start..]);
            for (_, j, aij) in self.couplings.iter().filter(|c| c.0 == i && c.1 <= top) {
                let (s, e) = (self.starts[*j] - end, self.starts[j + 1] - end);
                add_real_times_complex(aij, &tail_re[s..e], &tail_im[s..e], xr, xi);
            }
            self.blocks[i].solve(xr, xi);
        }
        self.starts[top + 1]
    }

    /// [`Self::solve`] for every column of the column-major X with n rows; the leading rows
    /// that can be nonzero into `active`.
    fn solve_columns(&self, x_re: &mut [f64], x_im: &mut [f64], active: &mut [usize]) {
        let n = self.n();
        for ((cr, ci), a) in x_re
            .chunks_exact_mut(n)
            .zip(x_im.chunks_exact_mut(n))
            .zip(active.iter_mut())
        {
            *a = self.solve(cr, ci);
        }
    }
}

/// A = Q H Qᵀ with H upper Hessenberg and Q orthogonal (Householder reduction): (Q, H).
fn hessenberg(a: DMatrix<f64>) -> (DMatrix<f64>, DMatrix<f64>) {
    nalgebra::linalg::Hessenberg::new(a).unpack()
}

/// The entries of `m` column by column.
fn column_major(m: &DMatrix<f64>) -> Vec<f64> {
    m.iter().copied().collect()
}

/// Rows of [`add_real_times_complex`] whose sums are held in registers together.
const ROW_BLOCK: usize = 8;

/// z += M x for a real column-major M with `z.len()` rows and a complex x, [`ROW_BLOCK`]
/// rows at a time.
fn add_real_times_complex(
    m: &[f64],
    x_re: &[f64],
    x_im: &[f64],
    z_re: &mut [f64],
    z_im: &mut [f64],
) {
    const BLOCK: usize = ROW_BLOCK;
    let rows = z_re.len();
    if rows == 0 {
        return;
    }
    let columns = || m.chunks_exact(rows).zip(x_re.iter().zip(x_im));
    let blocked = rows - rows % BLOCK;
    for i0 in (0..blocked).step_by(BLOCK) {
        let (mut sr, mut si) = ([0.0; BLOCK], [0.0; BLOCK]);
        sr.copy_from_slice(&z_re[i0..i0 + BLOCK]);
        si.copy_from_slice(&z_im[i0..i0 + BLOCK]);
        for (column, (&xr, &xi)) in columns() {
            let c = &column[i0..i0 + BLOCK];
            for t in 0..BLOCK {
                sr[t] += c[t] * xr;
                si[t] += c[t] * xi;
            }
        }
        z_re[i0..i0 + BLOCK].copy_from_slice(&sr);
        z_im[i0..i0 + BLOCK].copy_from_slice(&si);
    }
    for i in blocked..rows {
        let (mut sr, mut si) = (z_re[i], z_im[i]);
        for (column, (&xr, &xi)) in columns() {
            sr += column[i] * xr;
            si += column[i] * xi;
        }
        z_re[i] = sr;
        z_im[i] = si;
    }
}

/// out_i += |z_i|².
fn add_norm_sqr(z_re: &[f64], z_im: &[f64], out: &mut [f64]) {
    for ((o, &a), &b) in out.iter_mut().zip(z_re).zip(z_im) {
        *o += a * a + b * b;
    }
}

/// Every k with A[k.., ..k] = 0 exactly: A is block upper triangular with a leading block of
/// order k.
fn block_splits(a: &DMatrix<f64>) -> Vec<usize> {
    let n = a.nrows();
    let mut reach = 0;
    let mut splits = Vec::new();
    for k in 1..n {
        let last = (0..n).rev().find(|&r| a[(r, k - 1)] != 0.0).unwrap_or(0);
        reach = reach.max(last);
        if reach < k {
            splits.push(k);
        }
    }
    splits
}

/// The columns of `b` with a nonzero entry, and the others.
fn driving_columns(b: &DMatrix<f64>) -> (Vec<usize>, Vec<usize>) {
    (0..b.ncols()).partition(|&j| b.column(j).iter().any(|&v| v != 0.0))
}

/// Sizes of the per-frequency work (module doc) and its estimated count of complex
/// multiply–adds (a real times a complex number counted as half).
#[derive(Debug, Clone, Copy)]
struct Work {
    /// Order of the leading block (all of A_c without a split).
    n1: usize,
    /// Noise columns that drive the leading block.
    direct: usize,
    outputs: usize,
    /// Order of the trailing block, coupling rank r, and the number of noise columns that
    /// only drive the trailing block after compression (0, 0, 0 without a split).
    n2: usize,
    rank: usize,
    shared: usize,
}

impl Work {
    fn cost(&self) -> f64 {
        let Work {
            n1,
            direct,
            outputs,
            n2,
            rank,
            shared,
        } = *self;
        let [n1, d, p, n2, r, k] = [n1, direct, outputs, n2, rank, shared].map(|v| v as f64);
        let first = 0.5 * n1 * n1 * (1.0 + d + r) + 0.5 * p * n1 * (d + r);
        if r == 0.0 {
            return first;
        }
        let second = 0.5 * n2 * n2 * (1.0 + r) + 0.5 * r * n2 * (d + 0.5 * k);
        first + second + r * r * k + p * r * (d + 0.5 * (r + 1.0))
    }
}

/// A block split A_c = [A₁₁ A₁₂; 0 A₂₂] (order k of A₁₁) with [A₁₂; C₂] = [U₁; U₂] V of
/// numerical rank r: V the right singular vectors of the singular values above
/// max(rows, cols) ε σ_max, [U₁; U₂] = [A₁₂; C₂] Vᵀ.
struct Split {
    k: usize,
    /// [U₁; U₂] ((k + outputs) × r).
    u: DMatrix<f64>,
    /// V (r × (n − k)).
    v: DMatrix<f64>,
    /// Noise columns that drive A₁₁ (nonzero in B₁), and the others.
    direct: Vec<usize>,
    shared: Vec<usize>,
    work: Work,
}

impl Split {
    /// None if the SVD does not converge.
    fn new(cl: &ClosedLoop, b: &DMatrix<f64>, k: usize) -> Option<Split> {
        let (n, p) = (cl.a.nrows(), cl.c.nrows());
        let mut coupling = DMatrix::zeros(k + p, n - k);
        coupling
            .view_mut((0, 0), (k, n - k))
            .copy_from(&cl.a.view((0, k), (k, n - k)));
        coupling
            .view_mut((k, 0), (p, n - k))
            .copy_from(&cl.c.view((0, k), (p, n - k)));
        let size = coupling.nrows().max(coupling.ncols()) as f64;
        let svd = nalgebra::SVD::try_new(coupling.clone(), false, true, f64::EPSILON, 10_000)?;
        let sigma = &svd.singular_values;
        let tolerance = size * f64::EPSILON * sigma.max();
        let r = sigma.iter().filter(|&&s| s > tolerance).count();
        let v = svd.v_t?.rows(0, r).into_owned();
        // [A₁₂; C₂] Vᵀ keeps the zero rows of [A₁₂; C₂] exactly zero.
        let u = coupling * v.transpose();
        let (direct, shared) = driving_columns(&b.rows(0, k).into_owned());
        let work = Work {
            n1: k,
            direct: direct.len(),
            outputs: p,
            n2: n - k,
            rank: r,
            shared: shared.len().min(n - k),
        };
        Some(Split {
            k,
            u,
            v,
            direct,
            shared,
            work,
        })
    }
}

/// The precomputed form of [`ClosedLoop::psd`] (module doc): the leading block A₁₁ (all of
/// A_c when no split pays) and, for a split, the trailing block and the coupling factors.
/// Complex arrays hold separate real and imaginary parts.
struct FrequencyResponse {
    first: ShiftedBlocks,
    /// Q₁ᵀ [B₁ S^½ of the direct noise columns | U₁], column-major.
    first_rhs: Vec<f64>,
    /// Number of direct noise columns (the leading columns of `first_rhs`).
    direct: usize,
    /// C₁ Q₁, column-major (outputs × n₁).
    output: Vec<f64>,
    coupling: Option<Coupling>,
    /// (jωI − Ã₁₁)⁻¹ `first_rhs`, and the leading rows of each column that can be nonzero.
    x_re: Vec<f64>,
    x_im: Vec<f64>,
    active: Vec<usize>,
    /// C₁ Q₁ times x: C₁ R₁ B₁ S^½ of the direct columns, then C₁ R₁ U₁ (+ U₂ once coupled).
    z_re: Vec<f64>,
    z_im: Vec<f64>,
}

/// The trailing block of a split, in the form [`ShiftedBlocks`] of A₂₂ᵀ = Q₂ Ã₂ Q₂ᵀ, so that
/// V R₂ B₂ = Yᵀ (Q₂ᵀ B₂) with Y = (jωI − Ã₂)⁻¹ Q₂ᵀ Vᵀ.
struct Coupling {
    second: ShiftedBlocks,
    rank: usize,
    /// Q₂ᵀ Vᵀ, column-major (n₂ × r).
    rhs: Vec<f64>,
    /// Q₂ᵀ B₂ S^½ of the direct columns, column-major (n₂ × direct).
    direct_input: Vec<f64>,
    /// R of the QR factorisation of (Q₂ᵀ B₂ S^½ of the other columns)ᵀ, padded with zero rows
    /// to whole [`ROW_BLOCK`]s, column-major (shared × n₂): Rᵀ is those columns times an
    /// orthogonal matrix.
    shared_input: Vec<f64>,
    /// Rows of `shared_input`.
    shared: usize,
    /// U₂, column-major (outputs × r).
    output: Vec<f64>,
    y_re: Vec<f64>,
    y_im: Vec<f64>,
    y_active: Vec<usize>,
    /// V R₂ B₂ S^½ of the direct columns, row-major (r × direct).
    wd_re: Vec<f64>,
    wd_im: Vec<f64>,
    /// W = V R₂ Q₂ Rᵀ, row-major (r × shared); overwritten by the Q of its LQ factorisation.
    w_re: Vec<f64>,
    w_im: Vec<f64>,
    /// L of the LQ factorisation, row-major (r × r).
    l_re: Vec<f64>,
    l_im: Vec<f64>,
    /// One column of H.
    h_re: Vec<f64>,
    h_im: Vec<f64>,
}

impl FrequencyResponse {
    /// None for a loop without states, noises or outputs (its PSD is zero).
    fn new(cl: &ClosedLoop) -> Option<Self> {
        let (n, m, p) = (cl.a.nrows(), cl.b.ncols(), cl.c.nrows());
        if n == 0 || m == 0 || p == 0 {
            return None;
        }
        let b = DMatrix::from_fn(n, m, |r, c| cl.b[(r, c)] * (2.0 * cl.intensities[c]).sqrt());
        let (all, _) = driving_columns(&b);
        let whole = Work {
            n1: n,
            direct: all.len(),
            outputs: p,
            n2: 0,
            rank: 0,
            shared: 0,
        };
        let split = block_splits(&cl.a)
            .into_iter()
            .filter_map(|k| Split::new(cl, &b, k))
            .filter(|s| s.work.cost() < whole.cost())
            .min_by(|x, y| x.work.cost().total_cmp(&y.work.cost()));
        let Some(split) = split else {
            let rhs = b.select_columns(&all);
            return Some(Self::assemble(cl.a.clone(), &rhs, all.len(), &cl.c, None));
        };
        let (k, r, d) = (split.k, split.work.rank, split.direct.len());
        let mut rhs = DMatrix::zeros(k, d + r);
        rhs.columns_mut(0, d)
            .copy_from(&b.rows(0, k).select_columns(&split.direct));
        rhs.columns_mut(d, r).copy_from(&split.u.rows(0, k));
        let c1 = cl.c.columns(0, k).into_owned();
        let coupling = (r > 0).then(|| Coupling::new(cl, &b, &split));
        Some(Self::assemble(
            cl.a.view((0, 0), (k, k)).into_owned(),
            &rhs,
            d,
            &c1,
            coupling,
        ))
    }

    /// Reduces `a11` to Hessenberg form and transforms the right-hand sides `rhs` (the
    /// `direct` noise columns first) and the outputs `c1` with it.
    fn assemble(
        a11: DMatrix<f64>,
        rhs: &DMatrix<f64>,
        direct: usize,
        c1: &DMatrix<f64>,
        coupling: Option<Coupling>,
    ) -> Self {
        let (n1, columns, outputs) = (a11.nrows(), rhs.ncols(), c1.nrows());
        let (first, q1) = ShiftedBlocks::new(&a11);
        FrequencyResponse {
            first,
            first_rhs: column_major(&(q1.transpose() * rhs)),
            direct,
            output: column_major(&(c1 * &q1)),
            coupling,
            x_re: vec![0.0; n1 * columns],
            x_im: vec![0.0; n1 * columns],
            active: vec![0; columns],
            z_re: vec![0.0; outputs * columns],
            z_im: vec![0.0; outputs * columns],
        }
    }

    /// S_z,ii(ω/2π) of every output into `out`; false if jωI − A_c is singular.
    fn psd_at(&mut self, omega: f64, out: &mut [f64]) -> bool {
        let p = out.len();
        if !self.first.factor(omega) {
            return false;
        }
        self.x_re.copy_from_slice(&self.first_rhs);
        self.x_im.fill(0.0);
        self.first
            .solve_columns(&mut self.x_re, &mut self.x_im, &mut self.active);
        self.z_re.fill(0.0);
        self.z_im.fill(0.0);
        let n1 = self.first.n();
        for ((((xr, xi), zr), zi), &rows) in self
            .x_re
            .chunks_exact(n1)
            .zip(self.x_im.chunks_exact(n1))
            .zip(self.z_re.chunks_exact_mut(p))
            .zip(self.z_im.chunks_exact_mut(p))
            .zip(&self.active)
        {
            add_real_times_complex(&self.output[..rows * p], &xr[..rows], &xi[..rows], zr, zi);
        }
        out.fill(0.0);
        let (direct_re, t_re) = self.z_re.split_at_mut(self.direct * p);
        let (direct_im, t_im) = self.z_im.split_at_mut(self.direct * p);
        match &mut self.coupling {
            None => {
                for (zr, zi) in direct_re.chunks_exact(p).zip(direct_im.chunks_exact(p)) {
                    add_norm_sqr(zr, zi, out);
                }
                true
            }
            Some(coupling) => coupling.add_psd(omega, (direct_re, direct_im), (t_re, t_im), out),
        }
    }
}

impl Coupling {
    fn new(cl: &ClosedLoop, b: &DMatrix<f64>, split: &Split) -> Coupling {
        let (n, p) = (cl.a.nrows(), cl.c.nrows());
        let (k, r) = (split.k, split.work.rank);
        let n2 = n - k;
        let (second, q2) = ShiftedBlocks::new(&cl.a.view((k, k), (n2, n2)).transpose());
        let q2t = q2.transpose();
        let b2 = b.rows(k, n2);
        // R, padded with zero rows to whole blocks of the product kernel (zero columns of W
        // change no norm).
        let shared = split.work.shared.div_ceil(ROW_BLOCK) * ROW_BLOCK;
        let mut compressed = DMatrix::zeros(shared, n2);
        if !split.shared.is_empty() {
            let r = (&q2t * b2.select_columns(&split.shared))
                .transpose()
                .qr()
                .r();
            compressed.rows_mut(0, r.nrows()).copy_from(&r);
        }
        let shared_input = column_major(&compressed);
        let d = split.direct.len();
        Coupling {
            second,
            rank: r,
            rhs: column_major(&(&q2t * split.v.transpose())),
            direct_input: column_major(&(&q2t * b2.select_columns(&split.direct))),
            shared_input,
            shared,
            output: column_major(&split.u.rows(k, p).into_owned()),
            y_re: vec![0.0; n2 * r],
            y_im: vec![0.0; n2 * r],
            y_active: vec![0; r],
            wd_re: vec![0.0; r * d],
            wd_im: vec![0.0; r * d],
            w_re: vec![0.0; r * shared],
            w_im: vec![0.0; r * shared],
            l_re: vec![0.0; r * r],
            l_im: vec![0.0; r * r],
            h_re: vec![0.0; p],
            h_im: vec![0.0; p],
        }
    }

    /// Adds Σ_j |H_ij|² to `out`, with H = C₁ R₁ B₁ S^½ + (C₁ R₁ U₁ + U₂) V R₂ B₂ S^½:
    /// `direct` holds C₁ R₁ B₁ S^½ of the direct columns, `t` holds C₁ R₁ U₁ (both
    /// column-major with `out.len()` rows; U₂ is added to `t` here). The other columns enter
    /// only through ‖T_i W‖ with W = V R₂ B₂ S^½ (compressed), which equals ‖T_i L‖ for the
    /// LQ factorisation W = L Q (modified Gram–Schmidt, whose L is backward stable).
    /// False if jωI − A₂₂ is singular.
    fn add_psd(
        &mut self,
        omega: f64,
        direct: (&[f64], &[f64]),
        t: (&mut [f64], &mut [f64]),
        out: &mut [f64],
    ) -> bool {
        if !self.second.factor(omega) {
            return false;
        }
        let (n2, r, k, p) = (self.second.n(), self.rank, self.shared, out.len());
        self.y_re.copy_from_slice(&self.rhs);
        self.y_im.fill(0.0);
        self.second
            .solve_columns(&mut self.y_re, &mut self.y_im, &mut self.y_active);
        let (t_re, t_im) = t;
        for (t, &u) in t_re.iter_mut().zip(&self.output) {
            *t += u;
        }
        let d = self.wd_re.len() / r;
        // W of the direct columns, and H of each direct column.
        for (a, (yr, yi)) in self
            .y_re
            .chunks_exact(n2)
            .zip(self.y_im.chunks_exact(n2))
            .enumerate()
        {
            for (s, column) in self.direct_input.chunks_exact(n2).enumerate() {
                let (mut sr, mut si) = (0.0, 0.0);
                for l in 0..n2 {
                    sr += yr[l] * column[l];
                    si += yi[l] * column[l];
                }
                self.wd_re[a * d + s] = sr;
                self.wd_im[a * d + s] = si;
            }
        }
        let (h_re, h_im) = (&mut self.h_re, &mut self.h_im);
        for s in 0..d {
            h_re.copy_from_slice(&direct.0[s * p..(s + 1) * p]);
            h_im.copy_from_slice(&direct.1[s * p..(s + 1) * p]);
            for a in 0..r {
                let (wr, wi) = (self.wd_re[a * d + s], self.wd_im[a * d + s]);
                add_complex_times_complex(
                    &t_re[a * p..(a + 1) * p],
                    &t_im[a * p..(a + 1) * p],
                    (wr, wi),
                    h_re,
                    h_im,
                );
            }
            add_norm_sqr(h_re, h_im, out);
        }
        if k == 0 {
            return true;
        }
        // W of the other columns: row a = (compressed input)ᵀ y_a.
        self.w_re.fill(0.0);
        self.w_im.fill(0.0);
        for (a, ((yr, yi), &rows)) in self
            .y_re
            .chunks_exact(n2)
            .zip(self.y_im.chunks_exact(n2))
            .zip(&self.y_active)
            .enumerate()
        {
            add_real_times_complex(
                &self.shared_input[..rows * k],
                &yr[..rows],
                &yi[..rows],
                &mut self.w_re[a * k..(a + 1) * k],
                &mut self.w_im[a * k..(a + 1) * k],
            );
        }
        lq_in_place(
            &mut self.w_re,
            &mut self.w_im,
            r,
            &mut self.l_re,
            &mut self.l_im,
        );
        // ‖T_i L‖²: column a of T L is Σ_{b ≥ a} T_b L_ba.
        for a in 0..r {
            h_re.fill(0.0);
            h_im.fill(0.0);
            for b in a..r {
                let l = (self.l_re[b * r + a], self.l_im[b * r + a]);
                add_complex_times_complex(
                    &t_re[b * p..(b + 1) * p],
                    &t_im[b * p..(b + 1) * p],
                    l,
                    h_re,
                    h_im,
                );
            }
            add_norm_sqr(h_re, h_im, out);
        }
        true
    }
}

/// h += t · w for a complex vector t and a complex number w.
fn add_complex_times_complex(
    t_re: &[f64],
    t_im: &[f64],
    (wr, wi): (f64, f64),
    h_re: &mut [f64],
    h_im: &mut [f64],
) {
    let n = h_re.len();
    let (t_re, t_im, h_im) = (&t_re[..n], &t_im[..n], &mut h_im[..n]);
    for i in 0..n {
        h_re[i] += t_re[i] * wr - t_im[i] * wi;
        h_im[i] += t_re[i] * wi + t_im[i] * wr;
    }
}

/// W = L Q for the `rows` rows of the row-major complex W (modified Gram–Schmidt): L lower
/// triangular into `l` (row-major rows × rows), Q's orthonormal rows over W. A zero row gives
/// a zero column of L.
fn lq_in_place(
    w_re: &mut [f64],
    w_im: &mut [f64],
    rows: usize,
    l_re: &mut [f64],
    l_im: &mut [f64],
) {
    let k = w_re.len() / rows;
    l_re.fill(0.0);
    l_im.fill(0.0);
    for a in 0..rows {
        let (head_re, tail_re) = w_re.split_at_mut((a + 1) * k);
        let (head_im, tail_im) = w_im.split_at_mut((a + 1) * k);
        let (qr, qi) = (&mut head_re[a * k..], &mut head_im[a * k..]);
        let norm = qr
            .iter()
            .chain(qi.iter())
            .map(|v| v * v)
            .sum::<f64>()
            .sqrt();
        l_re[a * rows + a] = norm;
        if norm == 0.0 {
            continue;
        }
        for v in qr.iter_mut().chain(qi.iter_mut()) {
            *v /= norm;
        }
        for (b, (wr, wi)) in tail_re
            .chunks_exact_mut(k)
            .zip(tail_im.chunks_exact_mut(k))
            .enumerate()
        {
            // l_ba = w_b · conj(q_a).
            let (mut sr, mut si) = (0.0, 0.0);
            for j in 0..k {
                sr += wr[j] * qr[j] + wi[j] * qi[j];
                si += wi[j] * qr[j] - wr[j] * qi[j];
            }
            l_re[(a + 1 + b) * rows + a] = sr;
            l_im[(a + 1 + b) * rows + a] = si;
            for j in 0..k {
                wr[j] -= sr * qr[j] - si * qi[j];
                wi[j] -= sr * qi[j] + si * qr[j];
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use nalgebra::DMatrix;
    use num_complex::Complex64;

    use super::{ClosedLoop, FrequencyResponse};
    use crate::control::h2::{design_h2, H2Spec, Measurements};
    use crate::control::lqg::design_lqg;
    use crate::control::sweeps::log_spaced;
    use crate::control::weights::{preset_mu, ControlWeights};
    use crate::control::Performance;
    use crate::error::Error;
    use crate::model::inputs::{InputModel, RoadInput};
    use crate::model::mechanics::Mechanics;
    use crate::model::road::Road;
    use crate::model::state_space::StateSpace;
    use crate::model::vehicle::Vehicle;

    /// LQG and H2 with each measurement set: the thesis vehicle at 90 km/h on the smooth road,
    /// Padé-1 inputs, Table 4.1 weights, ρ = 1e-8, v = 1e-6.
    fn loops() -> Vec<(&'static str, ClosedLoop, Performance)> {
        let v = Vehicle::thesis_optimum();
        let input = RoadInput::new(
            InputModel::Pade(1),
            Road::preset("smooth").unwrap(),
            25.0,
            &v.geometry_m,
        );
        let ss = StateSpace::new(&Mechanics::new(&v), &input).unwrap();
        let weights = ControlWeights {
            mu: preset_mu("table-4.1", "weights").unwrap(),
            rho: [1e-8; 5],
        };
        let lqg = design_lqg(&ss, &weights).unwrap();
        let mut loops = vec![("lqg", lqg.closed_loop, lqg.performance)];
        for measurements in Measurements::ALL {
            let spec = H2Spec {
                weights,
                measurements,
                sensor_noise: 1e-6,
            };
            let d = design_h2(&ss, &spec).unwrap();
            loops.push((measurements.key(), d.closed_loop, d.performance));
        }
        loops
    }

    /// The reference: H = C_c X with X from a dense complex LU of jωI − A_c at each frequency,
    /// S_z,ii = Σ_j |H_ij|² with the columns of B_c scaled by √(2 s_j); and the size of the
    /// terms rounding acts on, S̄_i = Σ_j (Σ_l |C_il| |X_lj|)² ≥ S_z,ii.
    fn dense_psd(cl: &ClosedLoop, frequency_hz: &[f64]) -> (Vec<Vec<f64>>, Vec<Vec<f64>>) {
        let (n, m) = (cl.a.nrows(), cl.b.ncols());
        let b = DMatrix::from_fn(n, m, |r, c| {
            Complex64::from(cl.b[(r, c)] * (2.0 * cl.intensities[c]).sqrt())
        });
        let (c, c_abs) = (cl.c.map(Complex64::from), cl.c.abs());
        let mut psd = vec![Vec::new(); cl.c.nrows()];
        let mut scale = vec![Vec::new(); cl.c.nrows()];
        for &f in frequency_hz {
            let mut shifted = cl.a.map(|v| Complex64::from(-v));
            for i in 0..n {
                shifted[(i, i)] += Complex64::new(0.0, std::f64::consts::TAU * f);
            }
            let x = shifted.lu().solve(&b).unwrap();
            let h = &c * &x;
            let h_abs = &c_abs * x.map(|v| v.norm());
            for i in 0..cl.c.nrows() {
                psd[i].push(h.row(i).iter().map(|v| v.norm_sqr()).sum());
                scale[i].push(h_abs.row(i).iter().map(|v| v * v).sum());
            }
        }
        (psd, scale)
    }

    /// The Hessenberg method agrees with the dense solve at every variable and frequency from
    /// 1 mHz to 1 kHz to 1e-10 of S̄ (so to 1e-10 relative where S̄ ≈ S, which is nearly
    /// everywhere above 0.3 Hz). Below that the acceleration outputs are tiny differences of
    /// large terms (S̄/S up to 1e9 at 1 mHz), where any two methods differ by rounding of S̄.
    #[test]
    fn psd_matches_a_dense_solve() {
        let f = log_spaced(1e-3, 1e3, 300);
        for (name, cl, _) in loops() {
            let fast = cl.psd(&f).unwrap();
            let (dense, scale) = dense_psd(&cl, &f);
            for i in 0..fast.len() {
                for k in 0..f.len() {
                    let error = (fast[i][k] - dense[i][k]).abs() / scale[i][k];
                    assert!(
                        error < 1e-10,
                        "{name}: z{} at {} Hz: {} vs {} (error {error:e} of S̄)",
                        i + 1,
                        f[k],
                        fast[i][k],
                        dense[i][k]
                    );
                }
            }
        }
    }

    /// Nodes and weights of the q-point Gauss–Legendre rule on [−1, 1] (Newton's method on
    /// the Legendre polynomial P_q from the usual starting values).
    fn gauss_legendre(q: usize) -> Vec<(f64, f64)> {
        let legendre = |x: f64| {
            let (mut p0, mut p1) = (1.0, x);
            for k in 2..=q {
                let k = k as f64;
                (p0, p1) = (p1, ((2.0 * k - 1.0) * x * p1 - (k - 1.0) * p0) / k);
            }
            (p1, q as f64 * (x * p1 - p0) / (x * x - 1.0))
        };
        (0..q)
            .map(|i| {
                let mut x = (std::f64::consts::PI * (i as f64 + 0.75) / (q as f64 + 0.5)).cos();
                for _ in 0..100 {
                    let (p, dp) = legendre(x);
                    x -= p / dp;
                    if (p / dp).abs() < 1e-15 {
                        break;
                    }
                }
                let (_, dp) = legendre(x);
                (x, 2.0 / ((1.0 - x * x) * dp * dp))
            })
            .collect()
    }

    /// ∫₀^∞ S_z,ii df by composite q-point Gauss–Legendre: panels of `width` Hz (growing as 2 %
    /// of f once that is wider) up to F = 200 Hz, and the tail mapped by f = F/t to
    /// t ∈ (0, 1] in eight panels, where S(F/t) F/t² stays bounded since S decays at least as
    /// f⁻² (no feedthrough from the noises).
    fn integral(cl: &ClosedLoop, q: usize, width: f64) -> Vec<f64> {
        const TAIL_HZ: f64 = 200.0;
        let rule = gauss_legendre(q);
        let mut edges = vec![0.0_f64];
        while edges[edges.len() - 1] < TAIL_HZ {
            let f = edges[edges.len() - 1];
            edges.push((f + width.max(0.02 * f)).min(TAIL_HZ));
        }
        let mut points = Vec::new();
        for w in edges.windows(2) {
            let (mid, half) = (0.5 * (w[0] + w[1]), 0.5 * (w[1] - w[0]));
            points.extend(rule.iter().map(|&(x, wt)| (mid + half * x, wt * half)));
        }
        for k in 0..8 {
            let (mid, half) = ((k as f64 + 0.5) / 8.0, 0.5 / 8.0);
            for &(x, wt) in &rule {
                let t = mid + half * x;
                points.push((TAIL_HZ / t, wt * half * TAIL_HZ / (t * t)));
            }
        }
        let f: Vec<f64> = points.iter().map(|p| p.0).collect();
        cl.psd(&f)
            .unwrap()
            .iter()
            .map(|s| s.iter().zip(&points).map(|(v, p)| v * p.1).sum())
            .collect()
    }

    /// Parseval: the closed-loop PSD (with the sensor noise's share for H2) integrates to the
    /// Lyapunov mean squares E[z_i²] = (C_c X C_cᵀ)_ii of all 24 variables. The quadrature is
    /// converged (8 and 16 points, 0.05 and 0.025 Hz panels agree to 1e-12), so the bound is
    /// set by the accuracy of the covariance, far inside the 0.5 % of a fine-grid check.
    #[test]
    fn psd_integrates_to_the_lyapunov_mean_squares() {
        for (name, cl, performance) in loops() {
            let coarse = integral(&cl, 8, 0.05);
            let fine = integral(&cl, 16, 0.025);
            for (i, ((a, b), ms)) in coarse
                .iter()
                .zip(&fine)
                .zip(&performance.mean_squares)
                .enumerate()
            {
                assert!((a - b).abs() < 1e-12 * ms, "{name} z{}: {a} vs {b}", i + 1);
                assert!(
                    (a / ms - 1.0).abs() < 1e-8,
                    "{name} z{}: ∫S df = {a}, E = {ms}",
                    i + 1
                );
            }
        }
    }

    /// The H2 loop is split at the estimation error with the rank-5 actuator coupling, and the
    /// plant block (like the whole LQG loop) is the chain of the 18 mechanical states over the
    /// 5 road-input states.
    #[test]
    fn structure_of_the_loops_is_found() {
        for (name, cl, _) in loops() {
            let response = FrequencyResponse::new(&cl).unwrap();
            assert_eq!(response.first.starts, [0, 18, 23], "{name}");
            match &response.coupling {
                None => assert_eq!(name, "lqg"),
                Some(coupling) => {
                    assert_eq!(coupling.rank, 5, "{name}");
                    assert_eq!(
                        response.direct, 1,
                        "{name}: the road noise drives the plant"
                    );
                    assert_eq!(coupling.second.starts, [0, 23], "{name}");
                }
            }
        }
    }

    /// An undamped mode on a grid frequency is named as an error, not returned as infinity.
    #[test]
    fn eigenvalue_on_the_imaginary_axis_is_an_error() {
        let w = std::f64::consts::TAU;
        let cl = ClosedLoop {
            a: DMatrix::from_row_slice(2, 2, &[0.0, 1.0, -w * w, 0.0]),
            b: DMatrix::from_row_slice(2, 1, &[0.0, 1.0]),
            intensities: vec![1.0],
            c: DMatrix::from_row_slice(1, 2, &[1.0, 0.0]),
            actuator: DMatrix::zeros(0, 2),
        };
        assert!(cl.psd(&[0.5, 2.0]).is_ok());
        assert!(matches!(cl.psd(&[0.5, 1.0]), Err(Error::Unstable { .. })));
    }
}
