//! Deterministic random numbers for the tests of the numerical kernel: Knuth's MMIX linear
//! congruential generator, its top 53 bits as a uniform number in [−1, 1).

use nalgebra::DMatrix;

/// The generator; the seed is its state.
pub(crate) struct Lcg(pub(crate) u64);

impl Lcg {
    /// The next uniform number in [−1, 1).
    pub(crate) fn next(&mut self) -> f64 {
        self.0 = self
            .0
            .wrapping_mul(6_364_136_223_846_793_005)
            .wrapping_add(1_442_695_040_888_963_407);
        (self.0 >> 11) as f64 / (1u64 << 52) as f64 - 1.0
    }

    /// A `rows` × `cols` matrix of uniform entries, filled column by column.
    pub(crate) fn matrix(&mut self, rows: usize, cols: usize) -> DMatrix<f64> {
        DMatrix::from_fn(rows, cols, |_, _| self.next())
    }

    /// A random orthogonal matrix (Q of a QR factorisation).
    pub(crate) fn orthogonal(&mut self, n: usize) -> DMatrix<f64> {
        self.matrix(n, n).qr().q()
    }
}
