//! Reduction of a real square matrix to upper Hessenberg form, H = Qᵀ A Q with Q orthogonal,
//! by Householder reflectors (Golub & Van Loan, *Matrix Computations*, Alg. 7.4.2; LAPACK
//! `dgehd2` for the reduction, `dlarfg` for each reflector, `dorg2r` for Q). Backward stable:
//! the computed H is exactly Qᵀ(A + E)Q with ‖E‖_F ≤ c n² ε ‖A‖_F. The one Hessenberg
//! reduction of the crate: the real Schur form ([`super::schur`]) starts from it and the
//! frequency response ([`super::frequency_response`]) solves (jωI − H) x = b on it.
//!
//! Storage is a flat column-major `Vec<f64>`, so that the column updates are contiguous loops
//! the compiler vectorises; [`hessenberg`] wraps it for `DMatrix`.

use nalgebra::DMatrix;

/// A = Q H Qᵀ with H upper Hessenberg and Q orthogonal: (Q, H).
pub fn hessenberg(a: &DMatrix<f64>) -> (DMatrix<f64>, DMatrix<f64>) {
    let n = a.nrows();
    let mut h = a.as_slice().to_vec();
    let tau = reduce_to_hessenberg(&mut h, n);
    let q = accumulate_reflectors(&h, n, &tau);
    clear_below_subdiagonal(&mut h, n);
    (DMatrix::from_vec(n, n, q), DMatrix::from_vec(n, n, h))
}

/// Σ a_i b_i with four partial sums, so that the loop vectorises.
pub(crate) fn dot(a: &[f64], b: &[f64]) -> f64 {
    let len = a.len().min(b.len());
    let (a, b) = (&a[..len], &b[..len]);
    let mut acc = [0.0; 4];
    let mut ca = a.chunks_exact(4);
    let mut cb = b.chunks_exact(4);
    for (x, y) in (&mut ca).zip(&mut cb) {
        for k in 0..4 {
            acc[k] += x[k] * y[k];
        }
    }
    let tail: f64 = ca
        .remainder()
        .iter()
        .zip(cb.remainder())
        .map(|(x, y)| x * y)
        .sum();
    (acc[0] + acc[2]) + (acc[1] + acc[3]) + tail
}

/// y ← y + α x.
pub(crate) fn axpy(alpha: f64, x: &[f64], y: &mut [f64]) {
    for (yi, xi) in y.iter_mut().zip(x) {
        *yi += alpha * xi;
    }
}

/// Smallest sum of squares that is summed without loss to subnormal numbers.
pub(crate) const SAFE_MIN_SQUARES: f64 = f64::MIN_POSITIVE / f64::EPSILON;

/// ‖x‖₂ with scaling against over- and underflow (used when the plain sum is unsafe).
pub(crate) fn scaled_norm2(x: &[f64]) -> f64 {
    let scale = x.iter().fold(0.0f64, |m, v| m.max(v.abs()));
    if scale == 0.0 {
        return 0.0;
    }
    let sum: f64 = x.iter().map(|v| (v / scale) * (v / scale)).sum();
    scale * sum.sqrt()
}

/// Householder reflector (LAPACK `dlarfg`): for x = [α; x₂] returns τ and overwrites x with
/// [β; v₂] so that (I − τ v vᵀ) x = [β; 0] with v = [1; v₂]. τ = 0 means P = I.
pub(crate) fn householder(x: &mut [f64]) -> f64 {
    let Some((&mut alpha, tail)) = x.split_first_mut() else {
        return 0.0;
    };
    let tail_squares: f64 = tail.iter().map(|v| v * v).sum();
    if tail_squares == 0.0 && tail.iter().all(|&v| v == 0.0) {
        return 0.0;
    }
    let squares = alpha * alpha + tail_squares;
    let (beta, tau) = if tail_squares >= SAFE_MIN_SQUARES && squares < f64::MAX {
        // Fast path: no over- or underflow in the sums of squares.
        let beta = -squares.sqrt().copysign(alpha);
        let scale = 1.0 / (alpha - beta);
        for v in tail.iter_mut() {
            *v *= scale;
        }
        (beta, (beta - alpha) / beta)
    } else {
        careful_householder(alpha, tail)
    };
    x[0] = beta;
    tau
}

/// [`householder`] for a vector whose sums of squares over- or underflow: scaled norms, and
/// a rescaled x while β is below the safe minimum so that 1/(α − β) stays finite.
fn careful_householder(mut alpha: f64, tail: &mut [f64]) -> (f64, f64) {
    let mut beta = -alpha.hypot(scaled_norm2(tail)).copysign(alpha);
    let mut rescaled = 0;
    while beta.abs() < SAFE_MIN_SQUARES && rescaled < 20 {
        rescaled += 1;
        for v in tail.iter_mut() {
            *v /= SAFE_MIN_SQUARES;
        }
        alpha /= SAFE_MIN_SQUARES;
        beta = -alpha.hypot(scaled_norm2(tail)).copysign(alpha);
    }
    let tau = (beta - alpha) / beta;
    let scale = 1.0 / (alpha - beta);
    for v in tail.iter_mut() {
        *v *= scale;
    }
    for _ in 0..rescaled {
        beta *= SAFE_MIN_SQUARES;
    }
    (beta, tau)
}

/// Overwrites `h` (n × n, column-major) with H = Q₀ᵀ A Q₀ upper Hessenberg; the reflector
/// vectors v_k (without their leading 1) are left below the subdiagonal of column k, and
/// τ_k is returned.
pub(crate) fn reduce_to_hessenberg(h: &mut [f64], n: usize) -> Vec<f64> {
    let steps = n.saturating_sub(2);
    let mut tau = vec![0.0; steps];
    let mut v = vec![0.0; n];
    for k in 0..steps {
        let m = n - k - 1;
        let t = householder(&mut h[k * n + k + 1..(k + 1) * n]);
        tau[k] = t;
        if t == 0.0 {
            continue;
        }
        let v = &mut v[..m];
        v[0] = 1.0;
        v[1..].copy_from_slice(&h[k * n + k + 2..(k + 1) * n]);
        // Right: H[:, k+1..] ← H[:, k+1..] (I − τ v vᵀ), all rows, four at a time.
        let block = &mut h[(k + 1) * n..];
        let mut r = 0;
        while r + 4 <= n {
            reflect_row_lanes::<4>(block, n, r, v, t);
            r += 4;
        }
        if r + 2 <= n {
            reflect_row_lanes::<2>(block, n, r, v, t);
            r += 2;
        }
        if r < n {
            reflect_row_lanes::<1>(block, n, r, v, t);
        }
        // Left: H[k+1.., k+1..] ← (I − τ v vᵀ) H[k+1.., k+1..].
        for col in h[(k + 1) * n..].chunks_exact_mut(n) {
            let part = &mut col[k + 1..];
            let s = dot(v, part);
            axpy(-t * s, v, part);
        }
    }
    tau
}

/// Rows r..r + L of `block` (column-major, n rows, one column per entry of v) times
/// (I − τ v vᵀ): y = τ B v accumulated in registers, then B ← B − y vᵀ.
#[inline(always)]
fn reflect_row_lanes<const L: usize>(block: &mut [f64], n: usize, r: usize, v: &[f64], tau: f64) {
    let mut y = [0.0; L];
    for (col, &vj) in block.chunks_exact(n).zip(v) {
        if let Some(x) = col.get(r..).and_then(|c| c.first_chunk::<L>()) {
            for q in 0..L {
                y[q] += vj * x[q];
            }
        }
    }
    let y = y.map(|yq| yq * tau);
    for (col, &vj) in block.chunks_exact_mut(n).zip(v) {
        if let Some(x) = col.get_mut(r..).and_then(|c| c.first_chunk_mut::<L>()) {
            for q in 0..L {
                x[q] -= vj * y[q];
            }
        }
    }
}

/// Q₀ = P₁ ⋯ P_{n−2} from the reflectors stored by [`reduce_to_hessenberg`], accumulated from
/// the last so that each step touches only the trailing block (LAPACK `dorg2r`).
pub(crate) fn accumulate_reflectors(h: &[f64], n: usize, tau: &[f64]) -> Vec<f64> {
    let mut q = vec![0.0; n * n];
    for i in 0..n {
        q[i + i * n] = 1.0;
    }
    let mut v = vec![0.0; n];
    for (k, &t) in tau.iter().enumerate().rev() {
        if t == 0.0 {
            continue;
        }
        let m = n - k - 1;
        let v = &mut v[..m];
        v[0] = 1.0;
        v[1..].copy_from_slice(&h[k * n + k + 2..(k + 1) * n]);
        for col in q[(k + 1) * n..].chunks_exact_mut(n) {
            let part = &mut col[k + 1..];
            let s = dot(v, part);
            axpy(-t * s, v, part);
        }
    }
    q
}

pub(crate) fn clear_below_subdiagonal(h: &mut [f64], n: usize) {
    if n == 0 {
        return;
    }
    for (j, col) in h.chunks_exact_mut(n).enumerate() {
        if j + 2 < n {
            col[j + 2..].fill(0.0);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Q is orthogonal, H is upper Hessenberg and Q H Qᵀ reproduces A, for widely scaled
    /// random matrices of several sizes.
    #[test]
    fn decomposition_reproduces_the_matrix() {
        let mut seed = 0x9e37_79b9_7f4a_7c15u64;
        let mut next = || {
            seed ^= seed << 13;
            seed ^= seed >> 7;
            seed ^= seed << 17;
            (seed >> 11) as f64 / (1u64 << 53) as f64 - 0.5
        };
        for n in [0, 1, 2, 3, 7, 18, 23, 46] {
            let a = DMatrix::from_fn(n, n, |r, c| next() * 10f64.powi((r as i32 - c as i32) % 4));
            let (q, h) = hessenberg(&a);
            for c in 0..n {
                for r in c + 2..n {
                    assert_eq!(h[(r, c)], 0.0);
                }
            }
            let scale = a.norm().max(1.0);
            assert!(
                (&q * q.transpose() - DMatrix::identity(n, n)).norm() < 1e-13 * n.max(1) as f64
            );
            assert!((&q * &h * q.transpose() - &a).norm() < 1e-13 * scale * n.max(1) as f64);
        }
    }
}
