//! Continuous algebraic Riccati equation with cross term, for a stable A:
//!
//! ```text
//! Aᵀ X + X A + Q − (X B + N) R⁻¹ (Bᵀ X + Nᵀ) = 0,   K = R⁻¹ (Bᵀ X + Nᵀ)      (4.20)
//! ```
//!
//! and its dual, the filter equation A P + P Aᵀ − P Cᵀ V⁻¹ C P + Q = 0, L = P Cᵀ V⁻¹ (5.27).
//!
//! # Method
//!
//! Newton–Kleinman iteration with exact line search (Kleinman 1968; Benner & Byers 1998),
//! started from the gain K₀ = 0. The truck's open-loop A is asymptotically stable, so K₀ = 0 is
//! stabilizing and the iteration converges globally to the stabilizing solution; it needs no
//! controllability (the five road states are uncontrollable but stable) and no partition of X.
//!
//! 1. X₁ is the cost of K₀ = 0: Aᵀ X₁ + X₁ A + Q = 0.
//! 2. For k ≥ 1, with K_k = R⁻¹ (Bᵀ X_k + Nᵀ) and the residual R(X_k), the Newton correction
//!    Δ solves the Lyapunov equation (A − B K_k)ᵀ Δ + Δ (A − B K_k) + R(X_k) = 0, and
//!    X_{k+1} = X_k + t Δ with the step t ∈ (0, 2] that minimises ‖R(X_k + t Δ)‖_F, using the
//!    exact identity R(X + t Δ) = (1 − t) R(X) − t² (Δ B) R⁻¹ (Δ B)ᵀ. The line search cuts the
//!    many halving steps plain Newton takes from K₀ = 0 when control is cheap (ρ = 1e-12) or
//!    sensors are precise (V = 1e-10).
//!
//! Each step is one Lyapunov solve ([`crate::lyapunov::solve_lyapunov`]). Two choices keep the
//! accuracy over the whole range the toolkit meets (ρ from 1e-12 to 1e4, V from 1e-10 to 1e2):
//! the iteration solves for the correction Δ (whose right-hand side, the residual, is small)
//! rather than for X_{k+1} itself, and B R⁻¹ Bᵀ is never formed: every product goes through
//! X B first and a Cholesky solve with R. (Forming it loses all digits when R⁻¹ is 1e10 and
//! X tiny: with LSM2 sensors at V = 1e-10 the plain form stalls at a residual of 3e-7, the
//! factored form reaches 3e-12.)
//!
//! # Accuracy and limits
//!
//! The relative residual is
//!
//! ```text
//! ‖Aᵀ X + X A + Q − Fᵀ R⁻¹ F‖_F / (‖Q‖_F + 2 ‖Aᵀ X‖_F + ‖Fᵀ R⁻¹ F‖_F),   F = Bᵀ X + Nᵀ,
//! ```
//!
//! the residual relative to the size of the terms that cancel in it. The iteration stops when it
//! falls below 1e-14, or once below 1e-10 when a step no longer reduces it fourfold (rounding
//! floor); the best iterate is returned. A result whose residual exceeds
//! [`MAX_RELATIVE_RESIDUAL`], or whose closed loop A − B K is not asymptotically stable, is an
//! [`Error::Numerical`], never a gain. Over the thesis' ranges the residuals measured are below
//! 1e-11 (see `tests/control.rs`). Limits: A must be asymptotically stable (the start K₀ = 0);
//! R must be symmetric positive definite; Q, and the joint weight [Q N; Nᵀ R], positive
//! semidefinite; a small residual bounds the backward error, not the forward error of an
//! ill-conditioned equation.

use nalgebra::DMatrix;
use serde::Serialize;

use crate::error::{Error, Result};
use crate::lyapunov::solve_lyapunov;
use crate::modes::{check_stable, eigenvalues};

/// Relative residual above which a Riccati solution is refused.
pub const MAX_RELATIVE_RESIDUAL: f64 = 1e-10;
/// Residual at which the iteration stops.
const TARGET_RESIDUAL: f64 = 1e-14;
/// Most Newton steps taken.
pub const MAX_ITERATIONS: usize = 60;

/// The stabilizing solution of a Riccati equation and how it was reached.
#[derive(Debug, Clone)]
pub struct RiccatiSolution {
    /// X (or P for the filter equation), symmetric.
    pub x: DMatrix<f64>,
    /// K = R⁻¹ (Bᵀ X + Nᵀ) for the control equation; L = P Cᵀ V⁻¹ for the filter equation.
    pub gain: DMatrix<f64>,
    /// Relative residual (module doc).
    pub relative_residual: f64,
    /// Lyapunov solves used.
    pub iterations: usize,
}

/// How accurately a Riccati equation was solved, for reports.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct RiccatiReport {
    pub relative_residual: f64,
    pub iterations: usize,
}

impl RiccatiSolution {
    /// The residual and iteration count.
    pub fn report(&self) -> RiccatiReport {
        RiccatiReport {
            relative_residual: self.relative_residual,
            iterations: self.iterations,
        }
    }
}

/// The control Riccati equation with cross term (module doc); `a` must be asymptotically
/// stable, `r` symmetric positive definite. `n` is the cross weight N (states × inputs).
pub fn solve_control_riccati(
    a: &DMatrix<f64>,
    b: &DMatrix<f64>,
    q: &DMatrix<f64>,
    n: &DMatrix<f64>,
    r: &DMatrix<f64>,
) -> Result<RiccatiSolution> {
    let method = "Riccati solver (Newton–Kleinman)";
    let chol = r.clone().cholesky().ok_or_else(|| {
        Error::numerical(
            method,
            "the input weight R is not symmetric positive definite",
        )
    })?;
    let at = a.transpose();
    // Residual R(X), gain K and relative residual of an iterate.
    let evaluate = |x: &DMatrix<f64>| {
        let f = b.transpose() * x + n.transpose();
        let k = chol.solve(&f);
        let atx = &at * x;
        let fk = f.transpose() * &k;
        let res = &atx + atx.transpose() + q - &fk;
        let res = (&res + res.transpose()) * 0.5;
        let scale = q.norm() + 2.0 * atx.norm() + fk.norm();
        let rel = if scale > 0.0 { res.norm() / scale } else { 0.0 };
        (res, k, rel)
    };
    let start = solve_lyapunov(&at, q).map_err(|e| match e {
        Error::Unstable { reason } => Error::Unstable {
            reason: format!("the Riccati solver starts from K = 0 and needs a stable A: {reason}"),
        },
        other => other,
    })?;
    let mut x = start.x;
    let mut iterations = 1;
    let (mut res, mut k, mut rel) = evaluate(&x);
    let mut best = (rel, x.clone(), k.clone());
    while rel > TARGET_RESIDUAL && iterations <= MAX_ITERATIONS {
        let closed = a - b * &k;
        let delta = solve_lyapunov(&closed.transpose(), &res)?.x;
        iterations += 1;
        let db = &delta * b;
        let curvature = &db * chol.solve(&db.transpose());
        let t = exact_line_search(&res, &curvature);
        x += delta * t;
        x = (&x + x.transpose()) * 0.5;
        let previous = rel;
        (res, k, rel) = evaluate(&x);
        if !rel.is_finite() {
            break;
        }
        if rel < best.0 {
            best = (rel, x.clone(), k.clone());
        }
        if rel < MAX_RELATIVE_RESIDUAL && rel > 0.25 * previous {
            break;
        }
    }
    let (relative_residual, x, gain) = best;
    if relative_residual.is_nan() || relative_residual > MAX_RELATIVE_RESIDUAL {
        return Err(Error::numerical(
            method,
            format!(
                "relative residual {relative_residual:.2e} after {iterations} Lyapunov solves exceeds {MAX_RELATIVE_RESIDUAL:.0e} (weights too extreme for double precision?)"
            ),
        ));
    }
    check_stable(&eigenvalues(&(a - b * &gain))?).map_err(|_| {
        Error::numerical(method, "the iteration ended at a non-stabilizing solution")
    })?;
    Ok(RiccatiSolution {
        x,
        gain,
        relative_residual,
        iterations,
    })
}

/// The filter Riccati equation A P + P Aᵀ − P Cᵀ V⁻¹ C P + Q = 0 by duality (Aᵀ, Cᵀ for A, B;
/// no cross term); `gain` is the Kalman gain L = P Cᵀ V⁻¹ (states × measurements).
pub fn solve_filter_riccati(
    a: &DMatrix<f64>,
    c: &DMatrix<f64>,
    q: &DMatrix<f64>,
    v: &DMatrix<f64>,
) -> Result<RiccatiSolution> {
    let n = DMatrix::zeros(a.nrows(), c.nrows());
    let dual = solve_control_riccati(&a.transpose(), &c.transpose(), q, &n, v)?;
    Ok(RiccatiSolution {
        gain: dual.gain.transpose(),
        ..dual
    })
}

/// The t ∈ (0, 2] minimising f(t) = ‖(1 − t) R − t² V‖²_F
/// = α (1 − t)² − 2 β (1 − t) t² + γ t⁴ with α = ‖R‖², β = ⟨R, V⟩, γ = ‖V‖² (Benner–Byers).
/// f′(0) = −2α < 0, so a minimiser lies inside or at t = 2; the stationary points are the roots
/// of f′(t) = 4γ t³ + 6β t² + (2α − 4β) t − 2α, bracketed on a grid and bisected.
fn exact_line_search(res: &DMatrix<f64>, curvature: &DMatrix<f64>) -> f64 {
    let alpha = res.norm_squared();
    let beta = res.dot(curvature);
    let gamma = curvature.norm_squared();
    if !(alpha > 0.0 && alpha.is_finite() && beta.is_finite() && gamma.is_finite()) {
        return 1.0;
    }
    let f = |t: f64| alpha * (1.0 - t).powi(2) - 2.0 * beta * (1.0 - t) * t * t + gamma * t.powi(4);
    let df =
        |t: f64| ((4.0 * gamma * t + 6.0 * beta) * t + 2.0 * alpha - 4.0 * beta) * t - 2.0 * alpha;
    const GRID: usize = 32;
    let mut best = (f(2.0), 2.0);
    let mut lo = 0.0;
    for i in 1..=GRID {
        let hi = 2.0 * i as f64 / GRID as f64;
        if df(lo) < 0.0 && df(hi) >= 0.0 {
            let (mut l, mut h) = (lo, hi);
            for _ in 0..60 {
                let m = 0.5 * (l + h);
                if df(m) < 0.0 {
                    l = m;
                } else {
                    h = m;
                }
            }
            let t = 0.5 * (l + h);
            if f(t) < best.0 {
                best = (f(t), t);
            }
        }
        lo = hi;
    }
    if best.1 > 0.0 {
        best.1
    } else {
        1.0
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Scalar equation 2 a x − (b x + n)² / r + q = 0 against its closed form.
    #[test]
    fn scalar_with_cross_term() {
        let (a, b, q, n, r) = (-1.0, 2.0, 3.0, 0.5, 0.1);
        let m = |v: f64| DMatrix::from_element(1, 1, v);
        let s = solve_control_riccati(&m(a), &m(b), &m(q), &m(n), &m(r)).unwrap();
        // Ā = a − b n / r, q̄ = q − n² / r: b² x² / r − 2 Ā x − q̄ = 0, positive root.
        let abar = a - b * n / r;
        let qbar = q - n * n / r;
        let g = b * b / r;
        let x = (abar + (abar * abar + g * qbar).sqrt()) / g;
        assert!(
            (s.x[(0, 0)] / x - 1.0).abs() < 1e-13,
            "{} vs {x}",
            s.x[(0, 0)]
        );
        assert!((s.gain[(0, 0)] - (b * x + n) / r).abs() < 1e-12);
        assert!(s.relative_residual < 1e-14);
    }

    /// An uncontrollable stable mode is left alone; the controllable part is solved.
    #[test]
    fn stabilizable_not_controllable() {
        let a = DMatrix::from_row_slice(2, 2, &[-0.5, 1.0, 0.0, -2.0]);
        let b = DMatrix::from_row_slice(2, 1, &[1.0, 0.0]);
        let q = DMatrix::identity(2, 2);
        let s = solve_control_riccati(&a, &b, &q, &DMatrix::zeros(2, 1), &DMatrix::identity(1, 1))
            .unwrap();
        assert!(s.relative_residual < 1e-13);
        let closed = &a - &b * &s.gain;
        assert!(eigenvalues(&closed).unwrap().iter().all(|l| l.re < 0.0));
        // x11 from the scalar equation of the controllable mode: −x11 − x11² + 1 = 0.
        let x11 = (-1.0 + 5f64.sqrt()) / 2.0;
        assert!((s.x[(0, 0)] - x11).abs() < 1e-12);
    }

    #[test]
    fn filter_is_dual_and_errors_are_named() {
        let a = DMatrix::from_row_slice(2, 2, &[0.0, 1.0, -4.0, -0.4]);
        let c = DMatrix::from_row_slice(1, 2, &[1.0, 0.0]);
        let q = DMatrix::from_row_slice(2, 2, &[0.0, 0.0, 0.0, 1.0]);
        for v in [1e-10, 1e-4, 1e2] {
            let s = solve_filter_riccati(&a, &c, &q, &DMatrix::from_element(1, 1, v)).unwrap();
            let p = &s.x;
            let res = &a * p + p * a.transpose() - p * c.transpose() * &c * p / v + &q;
            assert!(
                res.norm() <= 1e-9 * (p.norm() * a.norm() + q.norm()),
                "{v}: {res}"
            );
            assert!((&s.gain - p * c.transpose() / v).norm() <= 1e-9 * s.gain.norm());
        }
        let one = DMatrix::from_element(1, 1, 1.0);
        let e = solve_control_riccati(&-&one, &one, &one, &DMatrix::zeros(1, 1), &-&one);
        assert!(e.unwrap_err().to_string().contains("positive definite"));
    }
}
