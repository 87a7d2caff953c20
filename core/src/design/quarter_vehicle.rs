//! The EU road-friendly check of one axle (Directive 96/53/EC, Annex II) as a design constraint:
//! the lower mode of the axle's quarter vehicle ([`QuarterVehicle`], docs/model.md §13) and its
//! exact derivatives with respect to the suspension's k and c (docs/model.md §15).
//!
//! Sprung mass m = (static suspension load)/g on the suspension (k, c), over the unsprung mass
//! m_u on the tire k_t. The characteristic polynomial of the 2-DOF system is
//!
//! ```text
//! p(λ) = m m_u λ⁴ + (m + m_u) c λ³ + (m (k + k_t) + m_u k) λ² + c k_t λ + k k_t
//! ```
//!
//! The lower mode is the eigenvalue λ of smallest |λ| (of the state matrix, by the Schur
//! eigenvalues), with f = |λ|/2π and ζ = −Re λ/|λ| (1 for a real λ). As λ is a simple root,
//! dλ/dk = −(∂p/∂k)/p'(λ) with ∂p/∂k = (m + m_u) λ² + k_t, and dλ/dc = −(∂p/∂c)/p'(λ) with
//! ∂p/∂c = (m + m_u) λ³ + k_t λ; then d|λ| = Re(λ̄ dλ)/|λ| and
//! dζ = −Re dλ/|λ| + Re λ · Re(λ̄ dλ)/|λ|³.

use num_complex::Complex64;

use crate::error::Result;
use crate::linalg::eigen::eigenvalues;
use crate::model::pavement::QuarterVehicle;

/// The lower mode's f and ζ with their derivatives with respect to (k, c).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LowerMode {
    pub frequency_hz: f64,
    pub damping_ratio: f64,
    /// [∂f/∂k, ∂f/∂c], Hz per N/m and per N·s/m.
    pub frequency_gradient: [f64; 2],
    /// [∂ζ/∂k, ∂ζ/∂c].
    pub damping_gradient: [f64; 2],
}

impl QuarterVehicle {
    /// The lower mode and its derivatives (module doc).
    pub fn lower_mode_with_gradients(&self) -> Result<LowerMode> {
        let (m, mu) = (self.sprung_mass_kg, self.unsprung_mass_kg);
        let (k, c, kt) = (
            self.suspension_stiffness_n_per_m,
            self.suspension_damping_ns_per_m,
            self.tire_stiffness_n_per_m,
        );
        let eig = eigenvalues(&self.state_matrix())?;
        let l = eig
            .iter()
            .copied()
            .min_by(|a, b| a.norm().total_cmp(&b.norm()))
            .unwrap_or_default();
        let real = l.im.abs() <= crate::linalg::eigen::REAL_TOLERANCE * l.norm();
        let l = if real { Complex64::new(l.re, 0.0) } else { l };
        let dp = 4.0 * m * mu * l.powi(3)
            + 3.0 * (m + mu) * c * l * l
            + 2.0 * (m * (k + kt) + mu * k) * l
            + c * kt;
        let dl_dk = -((m + mu) * l * l + kt) / dp;
        let dl_dc = -((m + mu) * l.powi(3) + kt * l) / dp;
        let r = l.norm();
        let tau = std::f64::consts::TAU;
        let d_norm = |d: Complex64| (l.conj() * d).re / r;
        let d_zeta = |d: Complex64| {
            if real {
                0.0
            } else {
                -d.re / r + l.re * d_norm(d) / (r * r)
            }
        };
        Ok(LowerMode {
            frequency_hz: r / tau,
            damping_ratio: if real { 1.0 } else { -l.re / r },
            frequency_gradient: [d_norm(dl_dk) / tau, d_norm(dl_dc) / tau],
            damping_gradient: [d_zeta(dl_dk), d_zeta(dl_dc)],
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn steer(k: f64, c: f64) -> QuarterVehicle {
        QuarterVehicle {
            sprung_mass_kg: 2300.0,
            unsprung_mass_kg: 270.0,
            suspension_stiffness_n_per_m: k,
            suspension_damping_ns_per_m: c,
            tire_stiffness_n_per_m: 788_000.0,
        }
    }

    /// The derivatives equal central differences of the eigenvalue solution.
    #[test]
    fn derivatives_match_central_differences() {
        for (k, c) in [(180e3, 11e3), (50e3, 5e3), (400e3, 30e3)] {
            let mode = steer(k, c).lower_mode_with_gradients().unwrap();
            for (j, h) in [(0, 1.0), (1, 0.1)] {
                let (kp, cp) = if j == 0 { (k + h, c) } else { (k, c + h) };
                let (km, cm) = if j == 0 { (k - h, c) } else { (k, c - h) };
                let (up, down) = (
                    steer(kp, cp).lower_mode_with_gradients().unwrap(),
                    steer(km, cm).lower_mode_with_gradients().unwrap(),
                );
                let df = (up.frequency_hz - down.frequency_hz) / (2.0 * h);
                let dz = (up.damping_ratio - down.damping_ratio) / (2.0 * h);
                assert!(
                    (mode.frequency_gradient[j] - df).abs() < 1e-6 * df.abs(),
                    "{k} {c} f{j}"
                );
                assert!(
                    (mode.damping_gradient[j] - dz).abs() < 1e-6 * dz.abs(),
                    "{k} {c} ζ{j}"
                );
            }
        }
    }

    /// A soft, lightly damped suspension on a stiff tire is nearly the single oscillator
    /// √(k/m)/2π with ζ ≈ c/(2√(k m)).
    #[test]
    fn soft_suspension_is_the_single_oscillator() {
        let q = QuarterVehicle {
            tire_stiffness_n_per_m: 1e12,
            ..steer(100e3, 2e3)
        };
        let mode = q.lower_mode_with_gradients().unwrap();
        let f = (100e3f64 / 2300.0).sqrt() / std::f64::consts::TAU;
        assert!((mode.frequency_hz / f - 1.0).abs() < 1e-6);
        let zeta = 2e3 / (2.0 * (100e3f64 * 2300.0).sqrt());
        assert!((mode.damping_ratio / zeta - 1.0).abs() < 1e-5);
    }
}
