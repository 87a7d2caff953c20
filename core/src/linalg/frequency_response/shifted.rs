//! jωI − A solved on Hessenberg forms, the per-frequency kernel of the frequency response
//! (module doc of [`super`]): one Hessenberg block factored by Laub's elimination between
//! adjacent columns ([`ShiftedHessenberg`]), a block upper triangular A solved by block
//! back-substitution over such blocks ([`ShiftedBlocks`]), and the real-by-complex
//! matrix–vector product both use.

use nalgebra::DMatrix;

use crate::linalg::hessenberg::hessenberg;
use crate::linalg::system::triangular_splits;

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
    pub(super) fn solve(&self, x_re: &mut [f64], x_im: &mut [f64]) {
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
/// blocks Ã_ii = H_i upper Hessenberg (the finest blocks of [`triangular_splits`], e.g. the
/// mechanical and the road-input states), solved by block back-substitution
/// x̃_i = (jωI − H_i)⁻¹ (b̃_i + Σ_{j>i} Ã_ij x̃_j), starting at the last block in which b̃ is
/// nonzero.
pub(super) struct ShiftedBlocks {
    /// First row of each diagonal block, then n.
    pub(super) starts: Vec<usize>,
    blocks: Vec<ShiftedHessenberg>,
    /// (i, j, Ã_ij column-major) for the nonzero couplings, i < j.
    couplings: Vec<(usize, usize, Vec<f64>)>,
}

impl ShiftedBlocks {
    /// The blocks of the square, nonempty `a`, and Q.
    pub(super) fn new(a: &DMatrix<f64>) -> (Self, DMatrix<f64>) {
        let n = a.nrows();
        let mut starts = vec![0];
        starts.extend(triangular_splits(a));
        starts.push(n);
        let mut q = DMatrix::zeros(n, n);
        let mut blocks = Vec::new();
        for w in starts.windows(2) {
            let size = w[1] - w[0];
            let (qi, hi) = hessenberg(&a.view((w[0], w[0]), (size, size)).into_owned());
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

    pub(super) fn n(&self) -> usize {
        self.starts[self.starts.len() - 1]
    }

    /// Factors every diagonal block at ω; false if one is singular.
    pub(super) fn factor(&mut self, omega: f64) -> bool {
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
    pub(super) fn solve_columns(&self, x_re: &mut [f64], x_im: &mut [f64], active: &mut [usize]) {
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

/// The entries of `m` column by column.
pub(super) fn column_major(m: &DMatrix<f64>) -> Vec<f64> {
    m.iter().copied().collect()
}

/// Rows of [`add_real_times_complex`] whose sums are held in registers together.
pub(super) const ROW_BLOCK: usize = 8;

/// z += M x for a real column-major M with `z.len()` rows and a complex x, [`ROW_BLOCK`]
/// rows at a time.
pub(super) fn add_real_times_complex(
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
