//! Smooth nonlinear programmes with box bounds by sequential quadratic programming:
//!
//! ```text
//! minimise f(y)   subject to   g_i(y) ≤ 0 (i = 1 … m),   l ≤ y ≤ u
//! ```
//!
//! Each iteration solves the quadratic programme ([`super::qp`])
//! min ½ dᵀB d + ∇fᵀd s.t. g_i + ∇g_iᵀd ≤ 0, l ≤ y + d ≤ u, with B a damped BFGS approximation
//! of the Hessian of the Lagrangian ∇²(f + Σ λ_i g_i) (Powell's damping keeps B positive
//! definite), then searches along d on the exact ℓ1 merit function φ = f + ρ Σ max(0, g_i)
//! (Armijo backtracking with quadratic interpolation; ρ kept above 1.5 max λ_i so that d is a
//! descent direction). A full step that the merit refuses is retried once with a second-order
//! correction (the QP re-solved with the constraint values at y + d), which avoids the slow
//! steps of the Maratos effect near curved active constraints.
//!
//! When the linearised constraints are inconsistent, the elastic programme
//! min ½ dᵀB d + ∇fᵀd + ρ Σ t_i s.t. g_i + ∇g_iᵀd ≤ t_i, t ≥ 0 is solved instead (Fletcher's
//! Sℓ1QP); it always has a solution, and on an infeasible problem the iteration ends at a
//! stationary point of the constraint violation: the least-violating point. Iterates never
//! leave the box, so f and g are only evaluated where the caller's model is valid.
//!
//! The iteration is a value ([`Sqp`]) advanced one step at a time, so that a caller can show
//! progress or stop between steps (the browser), or run several starts in parallel (native).
//! Written here rather than taken from a crate: `argmin` has no constrained method, and
//! `cobyla` (derivative free) would throw away the exact gradients this crate computes; SLSQP
//! exists only as C or Fortran.

use nalgebra::{DMatrix, DVector};

use super::qp::{solve_qp, QpOutcome};
use crate::error::{Error, Result};

/// Values, and gradients where asked, of f and every g_i at one point.
#[derive(Debug, Clone, PartialEq)]
pub struct NlpPoint {
    pub objective: f64,
    pub constraints: Vec<f64>,
    /// ∇f (empty without gradients).
    pub objective_gradient: Vec<f64>,
    /// ∇g_i of every constraint (empty without gradients).
    pub constraint_gradients: Vec<Vec<f64>>,
}

impl NlpPoint {
    /// The largest constraint violation max(0, g_i).
    pub fn violation(&self) -> f64 {
        self.constraints.iter().fold(0.0, |v, g| v.max(*g))
    }
}

/// A programme: f and g at a point inside the bounds.
pub trait Nlp {
    /// f, g and, with `gradients`, ∇f and ∇g at `y`.
    fn evaluate(&self, y: &[f64], gradients: bool) -> Result<NlpPoint>;
}

/// Stopping rules.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SqpOptions {
    pub max_iterations: usize,
    /// Converged when the QP step is at most this long (max norm, in the units of y).
    pub step_tolerance: f64,
    /// A point is feasible when every g_i is at most this.
    pub feasibility_tolerance: f64,
}

impl Default for SqpOptions {
    fn default() -> Self {
        SqpOptions {
            max_iterations: 100,
            step_tolerance: 1e-7,
            feasibility_tolerance: 1e-6,
        }
    }
}

/// Where the iteration stands.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum SqpStatus {
    Running,
    /// The step fell below the tolerance: a KKT point (feasible or least violating).
    Converged,
    /// The iteration limit was reached.
    IterationLimit,
    /// No step along the search direction reduced the merit function.
    LineSearchFailed,
}

/// An SQP iteration in progress (module doc).
#[derive(Debug, Clone)]
pub struct Sqp {
    lower: Vec<f64>,
    upper: Vec<f64>,
    options: SqpOptions,
    y: Vec<f64>,
    point: NlpPoint,
    hessian: DMatrix<f64>,
    multipliers: Vec<f64>,
    penalty: f64,
    scaled_hessian: bool,
    iterations: usize,
    evaluations: usize,
    status: SqpStatus,
}

/// One QP step: d, the multipliers of the g_i, and whether the elastic programme was needed.
struct Step {
    d: DVector<f64>,
    multipliers: Vec<f64>,
    elastic: bool,
}

impl Sqp {
    /// Starts at `y0` (clipped into [`lower`, `upper`]).
    pub fn start(
        problem: &dyn Nlp,
        y0: &[f64],
        lower: &[f64],
        upper: &[f64],
        options: SqpOptions,
    ) -> Result<Sqp> {
        let n = y0.len();
        if lower.len() != n
            || upper.len() != n
            || (0..n).any(|j| lower[j].is_nan() || upper[j].is_nan() || lower[j] > upper[j])
        {
            return Err(Error::numerical("SQP", "inconsistent bounds"));
        }
        let y: Vec<f64> = (0..n).map(|j| y0[j].clamp(lower[j], upper[j])).collect();
        let point = checked(problem.evaluate(&y, true)?, n)?;
        let m = point.constraints.len();
        Ok(Sqp {
            lower: lower.to_vec(),
            upper: upper.to_vec(),
            options,
            y,
            point,
            hessian: DMatrix::identity(n, n),
            multipliers: vec![0.0; m],
            penalty: 1.0,
            scaled_hessian: false,
            iterations: 0,
            evaluations: 1,
            status: SqpStatus::Running,
        })
    }

    /// The current iterate.
    pub fn y(&self) -> &[f64] {
        &self.y
    }

    /// f, g and their gradients at the current iterate.
    pub fn point(&self) -> &NlpPoint {
        &self.point
    }

    /// The multipliers λ_i ≥ 0 of the constraints from the last QP.
    pub fn multipliers(&self) -> &[f64] {
        &self.multipliers
    }

    pub fn iterations(&self) -> usize {
        self.iterations
    }

    /// Calls of [`Nlp::evaluate`] so far.
    pub fn evaluations(&self) -> usize {
        self.evaluations
    }

    pub fn status(&self) -> SqpStatus {
        self.status
    }

    /// Whether the current iterate satisfies every constraint within the tolerance.
    pub fn feasible(&self) -> bool {
        self.point.violation() <= self.options.feasibility_tolerance
    }

    /// Runs to the end and returns the final status.
    pub fn run(&mut self, problem: &dyn Nlp) -> Result<SqpStatus> {
        while self.step(problem)? {}
        Ok(self.status)
    }

    /// One iteration; `Ok(true)` while the iteration goes on.
    pub fn step(&mut self, problem: &dyn Nlp) -> Result<bool> {
        if self.status != SqpStatus::Running {
            return Ok(false);
        }
        if self.iterations >= self.options.max_iterations {
            self.status = SqpStatus::IterationLimit;
            return Ok(false);
        }
        self.iterations += 1;
        let rhs = self.point.constraints.clone();
        let step = self.qp_step(&rhs)?;
        self.multipliers = step.multipliers.clone();
        let largest = self.multipliers.iter().fold(0.0f64, |a, b| a.max(*b));
        self.penalty = self.penalty.max(1.5 * largest + 1e-6);
        let step_length = step.d.amax();
        if step_length <= self.options.step_tolerance {
            self.status = SqpStatus::Converged;
            return Ok(false);
        }
        let merit = self.merit(&self.point);
        let grad = DVector::from_column_slice(&self.point.objective_gradient);
        let linearised: f64 = (0..rhs.len())
            .map(|i| {
                let gi = DVector::from_column_slice(&self.point.constraint_gradients[i]);
                (rhs[i] + gi.dot(&step.d)).max(0.0) - rhs[i].max(0.0)
            })
            .sum();
        let mut slope = grad.dot(&step.d) + self.penalty * linearised;
        if slope.is_nan() || slope >= 0.0 {
            slope = -step.d.dot(&(&self.hessian * &step.d));
        }
        let Some((y_new, alpha)) = self.line_search(problem, &step, merit, slope)? else {
            self.status = SqpStatus::LineSearchFailed;
            return Ok(false);
        };
        let new_point = checked(problem.evaluate(&y_new, true)?, self.y.len())?;
        self.evaluations += 1;
        self.update_hessian(&y_new, &new_point);
        self.y = y_new;
        self.point = new_point;
        if alpha * step_length <= self.options.step_tolerance {
            self.status = SqpStatus::Converged;
            return Ok(false);
        }
        Ok(true)
    }

    /// φ = f + ρ Σ max(0, g_i).
    fn merit(&self, p: &NlpPoint) -> f64 {
        p.objective + self.penalty * p.constraints.iter().map(|g| g.max(0.0)).sum::<f64>()
    }

    /// The QP step with constraint values `rhs` (g at y, or the corrected values of a
    /// second-order correction); elastic if the plain programme is infeasible.
    fn qp_step(&self, rhs: &[f64]) -> Result<Step> {
        let n = self.y.len();
        let m = rhs.len();
        let p = &self.point;
        // Rows: −∇g_iᵀ d ≥ g_i; d_j ≥ l_j − y_j; −d_j ≥ y_j − u_j.
        let bound_rows = 2 * n;
        let plain = |extra: usize| {
            let dim = n + extra;
            let mut normals = DMatrix::zeros(m + bound_rows + extra, dim);
            let mut b = DVector::zeros(m + bound_rows + extra);
            for i in 0..m {
                for j in 0..n {
                    normals[(i, j)] = -p.constraint_gradients[i][j];
                }
                if extra > 0 {
                    normals[(i, n + i)] = 1.0;
                }
                b[i] = rhs[i];
            }
            for j in 0..n {
                normals[(m + 2 * j, j)] = 1.0;
                b[m + 2 * j] = self.lower[j] - self.y[j];
                normals[(m + 2 * j + 1, j)] = -1.0;
                b[m + 2 * j + 1] = self.y[j] - self.upper[j];
            }
            for i in 0..extra {
                normals[(m + bound_rows + i, n + i)] = 1.0;
            }
            (normals, b)
        };
        let (normals, b) = plain(0);
        let a = DVector::from_column_slice(&p.objective_gradient);
        if let QpOutcome::Solved(s) = solve_qp(&self.hessian, &a, &normals, &b)? {
            return Ok(Step {
                d: s.x,
                multipliers: s.multipliers[..m].to_vec(),
                elastic: false,
            });
        }
        // Elastic programme: slacks t_i with cost ρ t_i (and a tiny curvature to keep G
        // positive definite).
        let (normals, b) = plain(m);
        let mut g = DMatrix::zeros(n + m, n + m);
        g.view_mut((0, 0), (n, n)).copy_from(&self.hessian);
        let curvature = 1e-8 * self.hessian.diagonal().amax().max(1.0);
        for i in 0..m {
            g[(n + i, n + i)] = curvature;
        }
        let mut a_elastic = DVector::zeros(n + m);
        a_elastic.rows_mut(0, n).copy_from(&a);
        let penalty = self.penalty.max(10.0);
        a_elastic.rows_mut(n, m).fill(penalty);
        match solve_qp(&g, &a_elastic, &normals, &b)? {
            QpOutcome::Solved(s) => Ok(Step {
                d: s.x.rows(0, n).into_owned(),
                multipliers: s.multipliers[..m].to_vec(),
                elastic: true,
            }),
            QpOutcome::Infeasible => Err(Error::numerical(
                "SQP",
                "the elastic programme is infeasible (bounds inconsistent)",
            )),
        }
    }

    /// y + α d clipped into the bounds.
    fn along(&self, alpha: f64, d: &DVector<f64>) -> Vec<f64> {
        (0..self.y.len())
            .map(|j| (self.y[j] + alpha * d[j]).clamp(self.lower[j], self.upper[j]))
            .collect()
    }

    /// The accepted point and step fraction, or `None` if no fraction reduces the merit.
    fn line_search(
        &mut self,
        problem: &dyn Nlp,
        step: &Step,
        merit: f64,
        slope: f64,
    ) -> Result<Option<(Vec<f64>, f64)>> {
        let mut alpha = 1.0;
        for trial in 0..40 {
            let y = self.along(alpha, &step.d);
            let p = problem.evaluate(&y, false)?;
            self.evaluations += 1;
            let value = if p.objective.is_finite() && p.constraints.iter().all(|g| g.is_finite()) {
                self.merit(&p)
            } else {
                f64::INFINITY
            };
            if value <= merit + 1e-4 * alpha * slope {
                return Ok(Some((y, alpha)));
            }
            if trial == 0 && !step.elastic {
                if let Some(y) = self.second_order_correction(problem, &p, &step.d, merit, slope)? {
                    return Ok(Some((y, 1.0)));
                }
            }
            let interpolated = if value.is_finite() {
                -slope * alpha * alpha / (2.0 * (value - merit - slope * alpha))
            } else {
                0.1 * alpha
            };
            alpha = interpolated.clamp(0.1 * alpha, 0.5 * alpha);
            if alpha < 1e-12 {
                break;
            }
        }
        Ok(None)
    }

    /// The full step corrected for the curvature of the constraints: the QP with constraint
    /// values g(y + d) − ∇gᵀd; accepted if it passes the merit test.
    fn second_order_correction(
        &mut self,
        problem: &dyn Nlp,
        at_full: &NlpPoint,
        d: &DVector<f64>,
        merit: f64,
        slope: f64,
    ) -> Result<Option<Vec<f64>>> {
        if at_full.constraints.iter().all(|g| *g < 0.0) {
            return Ok(None);
        }
        let rhs: Vec<f64> = (0..at_full.constraints.len())
            .map(|i| {
                let gi = DVector::from_column_slice(&self.point.constraint_gradients[i]);
                at_full.constraints[i] - gi.dot(d)
            })
            .collect();
        let corrected = self.qp_step(&rhs)?;
        if corrected.elastic {
            return Ok(None);
        }
        let y = self.along(1.0, &corrected.d);
        let p = problem.evaluate(&y, false)?;
        self.evaluations += 1;
        let ok = p.objective.is_finite() && self.merit(&p) <= merit + 1e-4 * slope;
        Ok(ok.then_some(y))
    }

    /// Damped BFGS update of B with s = y₊ − y and the change of ∇f + Σ λ_i ∇g_i.
    fn update_hessian(&mut self, y_new: &[f64], new_point: &NlpPoint) {
        let n = self.y.len();
        let lagrangian_gradient = |p: &NlpPoint| {
            DVector::from_fn(n, |j, _| {
                p.objective_gradient[j]
                    + self
                        .multipliers
                        .iter()
                        .zip(&p.constraint_gradients)
                        .map(|(l, g)| l * g[j])
                        .sum::<f64>()
            })
        };
        let s = DVector::from_fn(n, |j, _| y_new[j] - self.y[j]);
        let mut change = lagrangian_gradient(new_point) - lagrangian_gradient(&self.point);
        let ss = s.dot(&s);
        if ss <= 0.0 {
            return;
        }
        if !self.scaled_hessian {
            let sy = s.dot(&change);
            if sy > 0.0 {
                self.hessian = DMatrix::identity(n, n) * (change.dot(&change) / sy);
                self.scaled_hessian = true;
            }
        }
        let bs = &self.hessian * &s;
        let sbs = s.dot(&bs);
        let sy = s.dot(&change);
        if sy < 0.2 * sbs {
            let theta = 0.8 * sbs / (sbs - sy);
            change = &change * theta + &bs * (1.0 - theta);
        }
        let sy = s.dot(&change);
        if sy <= 1e-300 || sbs <= 1e-300 {
            return;
        }
        self.hessian += &change * change.transpose() / sy - &bs * bs.transpose() / sbs;
        self.hessian = (&self.hessian + self.hessian.transpose()) * 0.5;
    }
}

/// `p` with finite values and gradients of the right sizes, or an error.
fn checked(p: NlpPoint, n: usize) -> Result<NlpPoint> {
    let finite = p.objective.is_finite()
        && p.constraints.iter().all(|g| g.is_finite())
        && p.objective_gradient.len() == n
        && p.objective_gradient.iter().all(|g| g.is_finite())
        && p.constraint_gradients.len() == p.constraints.len()
        && p.constraint_gradients
            .iter()
            .all(|g| g.len() == n && g.iter().all(|v| v.is_finite()));
    if finite {
        Ok(p)
    } else {
        Err(Error::numerical(
            "SQP",
            "the problem returned a non-finite value or gradient",
        ))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Rosenbrock's function in the disc x² + y² ≤ 1.5 within [−2, 2]²: the optimum is on the
    /// circle near (0.9072, 0.8228) (Hock–Schittkowski style test).
    struct Disc;
    impl Nlp for Disc {
        fn evaluate(&self, y: &[f64], gradients: bool) -> Result<NlpPoint> {
            let (a, b) = (y[0], y[1]);
            let f = (1.0 - a).powi(2) + 100.0 * (b - a * a).powi(2);
            let g = vec![(a * a + b * b) / 1.5 - 1.0];
            let (df, dg) = if gradients {
                (
                    vec![
                        -2.0 * (1.0 - a) - 400.0 * a * (b - a * a),
                        200.0 * (b - a * a),
                    ],
                    vec![vec![2.0 * a / 1.5, 2.0 * b / 1.5]],
                )
            } else {
                (Vec::new(), Vec::new())
            };
            Ok(NlpPoint {
                objective: f,
                constraints: g,
                objective_gradient: df,
                constraint_gradients: dg,
            })
        }
    }

    #[test]
    fn rosenbrock_in_a_disc() {
        let mut sqp = Sqp::start(
            &Disc,
            &[-1.2, 1.0],
            &[-2.0, -2.0],
            &[2.0, 2.0],
            SqpOptions::default(),
        )
        .unwrap();
        assert_eq!(sqp.run(&Disc).unwrap(), SqpStatus::Converged);
        let y = sqp.y();
        // Second method: the optimum on the circle by a fine scan of the angle.
        let best = (0..200_000)
            .map(|i| {
                let t = 0.5 + 0.4 * i as f64 / 200_000.0;
                let (a, b) = (1.5f64.sqrt() * t.cos(), 1.5f64.sqrt() * t.sin());
                ((1.0 - a).powi(2) + 100.0 * (b - a * a).powi(2), a, b)
            })
            .fold(
                (f64::INFINITY, 0.0, 0.0),
                |p, q| if q.0 < p.0 { q } else { p },
            );
        assert!(
            (y[0] - best.1).abs() < 1e-4 && (y[1] - best.2).abs() < 1e-4,
            "{y:?} vs {best:?}"
        );
        assert!(sqp.feasible());
        assert!(sqp.multipliers()[0] > 0.0);
        assert!(sqp.iterations() < 60, "{}", sqp.iterations());
    }

    /// x ≥ 2 and x ≤ 1 cannot both hold. The ℓ1 violation (2 − x) + 2 (x − 1) = x on [1, 2] is
    /// least at x = 1, although the objective −x pulls the other way: the iteration ends there
    /// and reports the point infeasible.
    struct Contradiction;
    impl Nlp for Contradiction {
        fn evaluate(&self, y: &[f64], gradients: bool) -> Result<NlpPoint> {
            let x = y[0];
            Ok(NlpPoint {
                objective: -0.1 * x,
                constraints: vec![2.0 - x, 2.0 * (x - 1.0)],
                objective_gradient: if gradients { vec![-0.1] } else { Vec::new() },
                constraint_gradients: if gradients {
                    vec![vec![-1.0], vec![2.0]]
                } else {
                    Vec::new()
                },
            })
        }
    }

    #[test]
    fn infeasible_problem_ends_least_violating() {
        let mut sqp = Sqp::start(
            &Contradiction,
            &[0.0],
            &[-5.0],
            &[5.0],
            SqpOptions::default(),
        )
        .unwrap();
        assert_eq!(sqp.run(&Contradiction).unwrap(), SqpStatus::Converged);
        assert!(!sqp.feasible());
        assert!((sqp.y()[0] - 1.0).abs() < 1e-6, "{}", sqp.y()[0]);
        assert!((sqp.point().violation() - 1.0).abs() < 1e-6);
    }
}
