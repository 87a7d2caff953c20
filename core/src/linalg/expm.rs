//! The matrix exponential e^{T h} of an upper quasi-triangular T (the factor of a real Schur
//! form A = U T Uᵀ, [`crate::linalg::schur`]) by scaling and squaring with the [13/13] Padé approximant
//! (N. J. Higham, "The scaling and squaring method for the matrix exponential revisited",
//! SIAM J. Matrix Anal. Appl. 26 (2005), Algorithm 2.3 with m = 13).
//!
//! With X = T h and s = max(0, ⌈log₂(‖X‖₁ / θ₁₃)⌉), θ₁₃ = 5.371920351148152, the approximant
//! r₁₃(Y) = q₁₃(Y)⁻¹ p₁₃(Y) at Y = 2⁻ˢ X, squared s times, equals e^{X + ΔX} with
//! ‖ΔX‖₁ ≤ u ‖X‖₁, u = 2⁻⁵³ (Higham 2005, §3: the backward error of the approximant in exact
//! arithmetic; θ₁₃ is the largest norm for which the bound holds). The rounding errors of forming
//! p₁₃ and q₁₃, of the solve and of the squarings come on top; they grow with s, so a badly
//! scaled T should come from a balanced matrix (as in [`crate::linalg::delayed`]).
//!
//! Products of quasi-triangular matrices with the same 1×1 / 2×2 block pattern keep that pattern
//! exactly (every entry below it is a sum of products with an exact zero), so the products are
//! plain dense ones (nalgebra's, fast at this size) and q₁₃(Y)⁻¹ p₁₃(Y) is a block back
//! substitution rather than an LU factorisation.
//!
//! Why not nalgebra's `Matrix::exp` (Al-Mohy & Higham 2009 on a dense matrix)? Measured on the
//! Schur factors of the 23-state exact-delay truck (fastest pole −292 1/s) at 5, 90 and 200 km/h,
//! for the twelve gaps h between its wheel delays (0.02 s to 7.3 s), against a 40-digit
//! reference (mpmath), relative error in the 1-norm:
//!
//! | Schur factor of | this module | nalgebra `exp` |
//! |---|---|---|
//! | A as assembled (‖T‖₁ = 1.1·10⁵ 1/s, s = 9–18) | ≤ 7.4e-12 | ≤ 2.5e-13 |
//! | A balanced (‖T‖₁ = 606 1/s, s = 2–10) | ≤ 5.2e-14 | ≤ 5.2e-14 |
//!
//! and per exponential about 260 000 instructions here against 435 000 for nalgebra's on the
//! balanced factor (356 000 against 449 000 unbalanced; callgrind, x86-64 release build):
//! nalgebra's treats the matrix as dense, factors q₁₃ by LU and estimates ‖|X|^{27}‖ for its
//! overscaling guard. On the balanced factors it uses, the two are equally accurate, so the
//! cheaper one is kept; the tests compare them on a Schur factor and check the closed forms of
//! 1×1 and 2×2 blocks.

use nalgebra::DMatrix;

use crate::error::{Error, Result};
use crate::linalg::lyapunov::diagonal_blocks;

const METHOD: &str = "matrix exponential (Padé-13 scaling and squaring)";

/// θ₁₃ of Higham (2005), Table 2.3: ‖2⁻ˢ T h‖₁ ≤ θ₁₃ keeps the backward error below u.
const THETA_13: f64 = 5.371_920_351_148_152;

/// Coefficients b_0 … b_13 of the [13/13] Padé approximant, p₁₃(Y) = Σ b_k Yᵏ, q₁₃(Y) = p₁₃(−Y).
const PADE_13: [f64; 14] = [
    64_764_752_532_480_000.0,
    32_382_376_266_240_000.0,
    7_771_770_303_897_600.0,
    1_187_353_796_428_800.0,
    129_060_195_264_000.0,
    10_559_470_521_600.0,
    670_442_572_800.0,
    33_522_128_640.0,
    1_323_241_920.0,
    40_840_800.0,
    960_960.0,
    16_380.0,
    182.0,
    1.0,
];

/// e^{T h} for an upper quasi-triangular `t` (zero below the subdiagonal, no two consecutive
/// non-zero subdiagonal entries) and a finite `h`; an error if `t` is not of that form, has a
/// non-finite entry, or the result overflows.
pub fn expm_quasi_triangular(t: &DMatrix<f64>, h: f64) -> Result<DMatrix<f64>> {
    let n = check_quasi_triangular(t)?;
    if !h.is_finite() {
        return Err(Error::numerical(
            METHOD,
            format!("the time step {h} is not finite"),
        ));
    }
    if n == 0 {
        return Ok(DMatrix::zeros(0, 0));
    }
    let norm = t.column_iter().map(|c| c.lp_norm(1)).fold(0.0, f64::max) * h.abs();
    let squarings = if norm > THETA_13 {
        (norm / THETA_13).log2().ceil() as i32
    } else {
        0
    };
    let y = t * (h * 2f64.powi(-squarings));
    let b = &PADE_13;
    let y2 = &y * &y;
    let y4 = &y2 * &y2;
    let y6 = &y4 * &y2;
    // U = Y [Y⁶ (b13 Y⁶ + b11 Y⁴ + b9 Y²) + b7 Y⁶ + b5 Y⁴ + b3 Y² + b1 I]
    // V = Y⁶ (b12 Y⁶ + b10 Y⁴ + b8 Y²) + b6 Y⁶ + b4 Y⁴ + b2 Y² + b0 I
    let combination = |c: [f64; 3], d: f64| {
        let mut m = DMatrix::zeros(n, n);
        let (s6, s4, s2) = (y6.as_slice(), y4.as_slice(), y2.as_slice());
        for (k, v) in m.as_mut_slice().iter_mut().enumerate() {
            *v = c[0] * s6[k] + c[1] * s4[k] + c[2] * s2[k];
        }
        for i in 0..n {
            m[(i, i)] += d;
        }
        m
    };
    let odd = &y6 * combination([b[13], b[11], b[9]], 0.0) + combination([b[7], b[5], b[3]], b[1]);
    let u = &y * odd;
    let v = &y6 * combination([b[12], b[10], b[8]], 0.0) + combination([b[6], b[4], b[2]], b[0]);
    // r₁₃ = (V − U)⁻¹ (V + U), then squared.
    let mut r = solve_quasi_triangular(&(&v - &u), &v + &u, &diagonal_blocks(t))?;
    let mut square = DMatrix::zeros(n, n);
    for _ in 0..squarings {
        square.gemm(1.0, &r, &r, 0.0);
        std::mem::swap(&mut r, &mut square);
    }
    if !r.iter().all(|v| v.is_finite()) {
        return Err(Error::numerical(
            METHOD,
            format!("e^(T h) overflows for h = {h}"),
        ));
    }
    Ok(r)
}

/// The order of `t` if it is square, finite and upper quasi-triangular.
fn check_quasi_triangular(t: &DMatrix<f64>) -> Result<usize> {
    let n = t.nrows();
    if t.ncols() != n {
        return Err(Error::numerical(
            METHOD,
            format!("the matrix is {} × {}, not square", n, t.ncols()),
        ));
    }
    if !t.iter().all(|v| v.is_finite()) {
        return Err(Error::numerical(
            METHOD,
            "the matrix has a non-finite entry",
        ));
    }
    let below = (0..n).any(|j| (j + 2..n).any(|i| t[(i, j)] != 0.0));
    let chained = (1..n.saturating_sub(1)).any(|i| t[(i, i - 1)] != 0.0 && t[(i + 1, i)] != 0.0);
    if below || chained {
        return Err(Error::numerical(
            METHOD,
            "the matrix is not upper quasi-triangular (1×1 and 2×2 diagonal blocks)",
        ));
    }
    Ok(n)
}

/// X = Q⁻¹ P for quasi-triangular Q with diagonal blocks `blocks` and P of the same pattern, by
/// block back substitution of each column of P (2×2 blocks with partial pivoting).
fn solve_quasi_triangular(
    q: &DMatrix<f64>,
    mut p: DMatrix<f64>,
    blocks: &[(usize, usize)],
) -> Result<DMatrix<f64>> {
    let n = q.nrows();
    let q = q.as_slice();
    let singular = || Error::numerical(METHOD, "the Padé denominator is singular");
    for (j, x) in p.as_mut_slice().chunks_exact_mut(n).enumerate() {
        // Rows below j + 1 of column j are zero: start at the block holding row j + 1.
        for &(k0, size) in blocks.iter().rev().filter(|(k0, _)| *k0 <= j + 1) {
            if size == 1 {
                let d = q[k0 * (n + 1)];
                if d == 0.0 {
                    return Err(singular());
                }
                x[k0] /= d;
            } else {
                let (m00, m10) = (q[k0 + k0 * n], q[k0 + 1 + k0 * n]);
                let (m01, m11) = (q[k0 + (k0 + 1) * n], q[k0 + 1 + (k0 + 1) * n]);
                // Rows interchanged when the lower entry of the first column is larger.
                let (a, b, c, d, r0, r1) = if m10.abs() > m00.abs() {
                    (m10, m11, m00, m01, x[k0 + 1], x[k0])
                } else {
                    (m00, m01, m10, m11, x[k0], x[k0 + 1])
                };
                let l = c / a;
                let pivot = d - l * b;
                if a == 0.0 || pivot == 0.0 {
                    return Err(singular());
                }
                x[k0 + 1] = (r1 - l * r0) / pivot;
                x[k0] = (r0 - b * x[k0 + 1]) / a;
            }
            for col in k0..k0 + size {
                let xc = x[col];
                for (xi, qi) in x[..k0].iter_mut().zip(&q[col * n..col * n + k0]) {
                    *xi -= qi * xc;
                }
            }
        }
    }
    Ok(p)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::linalg::schur::real_schur;

    fn relative_error(a: &DMatrix<f64>, b: &DMatrix<f64>) -> f64 {
        (a - b).norm() / b.norm()
    }

    /// 1×1 and 2×2 standardised blocks have closed-form exponentials.
    #[test]
    fn blocks_match_their_closed_forms() {
        let scalar = DMatrix::from_element(1, 1, -3.0);
        let e = expm_quasi_triangular(&scalar, 0.7).unwrap();
        assert!((e[(0, 0)] / (-2.1f64).exp() - 1.0).abs() < 1e-15);
        // [a b; c a] with b c < 0: e^{ta} [cos ωt, b sin ωt / ω; c sin ωt / ω, cos ωt], ω = √(−bc).
        let (a, b, c, t): (f64, f64, f64, f64) = (-2.0, 30.0, -0.3, 1.3);
        let block = DMatrix::from_row_slice(2, 2, &[a, b, c, a]);
        let w = (-b * c).sqrt();
        let want = DMatrix::from_row_slice(
            2,
            2,
            &[
                (w * t).cos(),
                b * (w * t).sin() / w,
                c * (w * t).sin() / w,
                (w * t).cos(),
            ],
        ) * (a * t).exp();
        let got = expm_quasi_triangular(&block, t).unwrap();
        assert!(relative_error(&got, &want) < 1e-14, "{got} {want}");
        assert_eq!(
            expm_quasi_triangular(&block, 0.0).unwrap(),
            DMatrix::identity(2, 2)
        );
    }

    /// The Schur factor of a random matrix with real and complex eigenvalues and a large norm:
    /// against nalgebra's dense exponential, and the semigroup property e^{T 2h} = (e^{T h})².
    #[test]
    fn matches_nalgebra_on_a_schur_factor() {
        let n = 9;
        let mut state = 12345u64;
        let mut next = || {
            state = state
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            ((state >> 11) as f64 / (1u64 << 53) as f64) * 2.0 - 1.0
        };
        let mut a = DMatrix::from_fn(n, n, |_, _| 40.0 * next());
        for i in 0..n {
            a[(i, i)] -= 60.0;
        }
        let schur = real_schur(&a).unwrap();
        assert!(
            (1..n).any(|i| schur.t[(i, i - 1)] != 0.0),
            "a 2×2 block is tested"
        );
        for h in [0.0, 1e-3, 0.05, 0.4] {
            let got = expm_quasi_triangular(&schur.t, h).unwrap();
            let want = (&schur.t * h).exp();
            assert!(relative_error(&got, &want) < 1e-12, "h {h}");
            let dense = &schur.u * &got * schur.u.transpose();
            assert!(relative_error(&dense, &(&a * h).exp()) < 1e-11, "h {h}");
            let double = expm_quasi_triangular(&schur.t, 2.0 * h).unwrap();
            assert!(relative_error(&double, &(&got * &got)) < 1e-12, "h {h}");
        }
    }

    #[test]
    fn refuses_a_full_matrix_and_non_finite_input() {
        let full = DMatrix::from_row_slice(3, 3, &[1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0, 8.0, 9.0]);
        assert!(expm_quasi_triangular(&full, 1.0).is_err());
        let t = DMatrix::from_row_slice(2, 2, &[-1.0, 1.0, 0.0, -2.0]);
        assert!(expm_quasi_triangular(&t, f64::NAN).is_err());
        assert!(expm_quasi_triangular(&t, -1e6).is_err());
    }
}
