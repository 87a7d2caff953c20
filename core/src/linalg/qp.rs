//! Dense strictly convex quadratic programmes with inequality constraints,
//!
//! ```text
//! minimise ½ xᵀ G x + aᵀ x   subject to   n_iᵀ x ≥ b_i,  i = 1 … m      (G symmetric positive definite)
//! ```
//!
//! by the dual active-set method of Goldfarb and Idnani (*Math. Programming* 27, 1983): start at
//! the unconstrained minimum x = −G⁻¹ a, then repeatedly add the most violated constraint p and
//! move along the primal direction z = H n_p and the dual direction r = N* n_p, with
//! H = G⁻¹ − G⁻¹N (NᵀG⁻¹N)⁻¹NᵀG⁻¹ and N* = (NᵀG⁻¹N)⁻¹NᵀG⁻¹ for the active normals N, dropping
//! an active constraint whose multiplier would turn negative. Every iterate is the optimum of
//! the constraints added so far and the objective rises monotonically, so the method ends after
//! finitely many steps, either optimal or with a proof of infeasibility (n_p dependent on the
//! active normals and no multiplier to trade: no x satisfies them all).
//!
//! With G = L Lᵀ (Cholesky), V = L⁻¹N and w = L⁻¹n_p, r is the least-squares solution of
//! V r ≈ w (Householder QR of V) and z = L⁻ᵀ(w − V r). The programmes of the optimiser
//! ([`super::sqp`]) have at most a few dozen variables and constraints, so the factorisations
//! are recomputed at each step rather than updated. Written here because no well-kept pure-Rust
//! QP solver builds for wasm32 with the few kilobytes this needs (the candidates bring sparse
//! interior-point machinery for problems a thousand times larger).

use nalgebra::{DMatrix, DVector};

use crate::error::{Error, Result};

const METHOD: &str = "quadratic programme";

/// The optimum of a feasible programme.
#[derive(Debug, Clone, PartialEq)]
pub struct QpSolution {
    pub x: DVector<f64>,
    /// Lagrange multiplier u_i ≥ 0 of every constraint (0 for the inactive ones).
    pub multipliers: Vec<f64>,
}

/// The outcome of [`solve_qp`].
#[derive(Debug, Clone, PartialEq)]
pub enum QpOutcome {
    Solved(QpSolution),
    /// No x satisfies every constraint.
    Infeasible,
}

/// Solves the programme of the module doc; `normals` holds n_iᵀ as rows (m × dim). An error if
/// G is not positive definite, the data are not finite, or the iteration limit is reached.
pub fn solve_qp(
    g: &DMatrix<f64>,
    a: &DVector<f64>,
    normals: &DMatrix<f64>,
    b: &DVector<f64>,
) -> Result<QpOutcome> {
    let (dim, m) = (g.nrows(), normals.nrows());
    if g.ncols() != dim || a.len() != dim || normals.ncols() != dim || b.len() != m {
        return Err(Error::numerical(METHOD, "inconsistent dimensions"));
    }
    let finite = |s: &[f64]| s.iter().all(|v| v.is_finite());
    let data = [g.as_slice(), a.as_slice(), normals.as_slice(), b.as_slice()];
    if !data.iter().all(|d| finite(d)) {
        return Err(Error::numerical(METHOD, "non-finite data"));
    }
    let chol = g
        .clone()
        .cholesky()
        .ok_or_else(|| Error::numerical(METHOD, "G is not positive definite"))?;
    let l_inv = chol
        .l()
        .solve_lower_triangular(&DMatrix::identity(dim, dim))
        .ok_or_else(|| Error::numerical(METHOD, "singular Cholesky factor"))?;
    let mut x = -chol.solve(a);
    let scaled_normals: Vec<DVector<f64>> = (0..m)
        .map(|i| &l_inv * normals.row(i).transpose())
        .collect();
    let row_norm: Vec<f64> = (0..m).map(|i| normals.row(i).norm()).collect();
    let mut active: Vec<usize> = Vec::new();
    let mut u: Vec<f64> = Vec::new();
    let slack = |x: &DVector<f64>, i: usize| normals.row(i).dot(&x.transpose()) - b[i];
    let max_steps = 20 * (m + dim) + 20;
    let mut steps = 0;
    loop {
        // The most violated constraint, measured as a distance (slack over the normal's norm).
        let worst = (0..m)
            .filter(|i| !active.contains(i))
            .map(|i| (i, slack(&x, i)))
            .filter(|&(i, s)| s < -1e-11 * (1.0 + b[i].abs() + row_norm[i] * x.norm()))
            .min_by(|p, q| {
                (p.1 / row_norm[p.0].max(f64::MIN_POSITIVE))
                    .total_cmp(&(q.1 / row_norm[q.0].max(f64::MIN_POSITIVE)))
            });
        let Some((p, _)) = worst else {
            let mut multipliers = vec![0.0; m];
            for (&i, &ui) in active.iter().zip(&u) {
                multipliers[i] = ui;
            }
            return Ok(QpOutcome::Solved(QpSolution { x, multipliers }));
        };
        let mut u_p = 0.0;
        loop {
            steps += 1;
            if steps > max_steps {
                return Err(Error::numerical(
                    METHOD,
                    format!("no optimum after {max_steps} active-set changes"),
                ));
            }
            let w = &scaled_normals[p];
            let r = if active.is_empty() {
                DVector::zeros(0)
            } else {
                let v = DMatrix::from_fn(dim, active.len(), |i, j| scaled_normals[active[j]][i]);
                least_squares(v, w)?
            };
            let mut residual = w.clone();
            for (j, &i) in active.iter().enumerate() {
                residual -= &scaled_normals[i] * r[j];
            }
            let z = l_inv.tr_mul(&residual);
            // Partial step: the first active multiplier to reach zero along −r.
            let blocking = r
                .iter()
                .enumerate()
                .filter(|(_, rj)| **rj > 1e-14)
                .map(|(j, rj)| (j, u[j] / rj))
                .min_by(|p, q| p.1.total_cmp(&q.1));
            let independent = residual.norm() > 1e-10 * w.norm().max(f64::MIN_POSITIVE);
            let full = if independent {
                -slack(&x, p) / z.dot(&normals.row(p).transpose())
            } else {
                f64::INFINITY
            };
            let partial = blocking.map_or(f64::INFINITY, |(_, t)| t);
            let t = full.min(partial);
            if !t.is_finite() {
                return Ok(QpOutcome::Infeasible);
            }
            if independent {
                x += &z * t;
            }
            for (j, uj) in u.iter_mut().enumerate() {
                *uj = (*uj - t * r[j]).max(0.0);
            }
            u_p += t;
            if independent && full <= partial {
                active.push(p);
                u.push(u_p);
                break;
            }
            let (drop, _) = blocking.expect("a finite partial step has a blocking constraint");
            active.remove(drop);
            u.remove(drop);
        }
    }
}

/// The least-squares solution of V r ≈ w for V of full column rank (Householder QR).
fn least_squares(v: DMatrix<f64>, w: &DVector<f64>) -> Result<DVector<f64>> {
    let qr = v.qr();
    let rhs = qr.q().tr_mul(w);
    qr.r()
        .solve_upper_triangular(&rhs)
        .ok_or_else(|| Error::numerical(METHOD, "dependent active constraints"))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn solved(outcome: QpOutcome) -> QpSolution {
        match outcome {
            QpOutcome::Solved(s) => s,
            QpOutcome::Infeasible => panic!("infeasible"),
        }
    }

    /// min (x−2)² + (y−1)² s.t. x + y ≤ 2, x ≥ 0, y ≥ 0: x = 1.5, y = 0.5, u = 1.
    #[test]
    fn textbook_programme() {
        let g = DMatrix::identity(2, 2) * 2.0;
        let a = DVector::from_vec(vec![-4.0, -2.0]);
        let n = DMatrix::from_row_slice(3, 2, &[-1.0, -1.0, 1.0, 0.0, 0.0, 1.0]);
        let b = DVector::from_vec(vec![-2.0, 0.0, 0.0]);
        let s = solved(solve_qp(&g, &a, &n, &b).unwrap());
        assert!((s.x[0] - 1.5).abs() < 1e-14 && (s.x[1] - 0.5).abs() < 1e-14);
        assert!((s.multipliers[0] - 1.0).abs() < 1e-14);
        assert_eq!(&s.multipliers[1..], &[0.0, 0.0]);
    }

    use crate::linalg::test_rng::Lcg;

    /// Random programmes against a second method: every active set enumerated, the KKT system
    /// of each solved, the one that is primal and dual feasible taken.
    #[test]
    fn random_programmes_match_active_set_enumeration() {
        let mut rng = Lcg(5);
        for case in 0..40 {
            let (dim, m) = (3, 5);
            let h = DMatrix::from_fn(dim, dim, |_, _| rng.next());
            let g = &h * h.transpose() + DMatrix::identity(dim, dim) * 0.5;
            let a = DVector::from_fn(dim, |_, _| 2.0 * rng.next());
            let n = DMatrix::from_fn(m, dim, |_, _| rng.next());
            let b = DVector::from_fn(m, |_, _| rng.next());
            let reference = enumerate(&g, &a, &n, &b);
            match (solve_qp(&g, &a, &n, &b).unwrap(), reference) {
                (QpOutcome::Solved(s), Some((x, u))) => {
                    assert!((&s.x - &x).norm() < 1e-9 * (1.0 + x.norm()), "case {case}");
                    for (p, q) in s.multipliers.iter().zip(&u) {
                        assert!((p - q).abs() < 1e-8 * (1.0 + q.abs()), "case {case}");
                    }
                }
                (QpOutcome::Infeasible, None) => {}
                (got, want) => panic!("case {case}: {got:?} vs {want:?}"),
            }
        }
    }

    fn enumerate(
        g: &DMatrix<f64>,
        a: &DVector<f64>,
        n: &DMatrix<f64>,
        b: &DVector<f64>,
    ) -> Option<(DVector<f64>, Vec<f64>)> {
        let (dim, m) = (g.nrows(), n.nrows());
        for mask in 0u32..(1 << m) {
            let set: Vec<usize> = (0..m).filter(|i| mask & (1 << i) != 0).collect();
            if set.len() > dim {
                continue;
            }
            let k = set.len();
            let mut kkt = DMatrix::zeros(dim + k, dim + k);
            kkt.view_mut((0, 0), (dim, dim)).copy_from(g);
            let mut rhs = DVector::zeros(dim + k);
            rhs.rows_mut(0, dim).copy_from(&(-a));
            for (j, &i) in set.iter().enumerate() {
                for c in 0..dim {
                    kkt[(c, dim + j)] = -n[(i, c)];
                    kkt[(dim + j, c)] = n[(i, c)];
                }
                rhs[dim + j] = b[i];
            }
            let Some(sol) = kkt.lu().solve(&rhs) else {
                continue;
            };
            let x = sol.rows(0, dim).into_owned();
            let primal = (0..m).all(|i| (n.row(i) * &x)[0] >= b[i] - 1e-9);
            let dual = (0..k).all(|j| sol[dim + j] >= -1e-9);
            if primal && dual {
                let mut u = vec![0.0; m];
                for (j, &i) in set.iter().enumerate() {
                    u[i] = sol[dim + j].max(0.0);
                }
                return Some((x, u));
            }
        }
        None
    }

    /// x ≥ 1 and x ≤ 0 cannot both hold.
    #[test]
    fn infeasible_programme_is_detected() {
        let g = DMatrix::identity(1, 1);
        let a = DVector::from_vec(vec![0.0]);
        let n = DMatrix::from_row_slice(2, 1, &[1.0, -1.0]);
        let b = DVector::from_vec(vec![1.0, 0.0]);
        assert_eq!(solve_qp(&g, &a, &n, &b).unwrap(), QpOutcome::Infeasible);
        let not_definite = DMatrix::from_row_slice(1, 1, &[-1.0]);
        assert!(solve_qp(&not_definite, &a, &n, &b).is_err());
    }
}
