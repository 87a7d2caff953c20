//! Modes (docs/model.md §7): eigenvalues of the 18 × 18 mechanical block of A, natural frequencies,
//! damping ratios and mode shapes.
//!
//! For λ = −σ ± jω_d: ω_n = |λ|, f_n = ω_n/2π, ζ = σ/|λ|. The shape φ solves
//! (λ²M + λC + K) φ = 0 (two steps of inverse iteration on the 9 × 9 quadratic pencil, as
//! nalgebra offers no non-symmetric eigenvectors). Participation of coordinate j is its share of
//! the mode's kinetic energy, p_j = M_jj |φ_j|² / Σ_k M_kk |φ_k|², which makes metres and
//! radians comparable. The label names the coordinates holding at least half the largest share;
//! a real (overdamped) mode in which the fifth wheel dissipates most of the energy is labelled
//! `fifth wheel (overdamped)`.

use nalgebra::{DMatrix, DVector};
use num_complex::Complex64;
use serde::Serialize;

use crate::error::Result;
use crate::linalg::eigen::{check_stable, damp, distinct_poles, eigenvalues, Damping};
use crate::model::mechanics::{Mechanics, COORDINATE_NAMES, DOF};

/// One mode: a complex pair (reported once, with Im λ > 0) or a real eigenvalue.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Mode {
    /// λ as [re, im] in 1/s.
    pub eigenvalue: [f64; 2],
    /// f_n = |λ|/2π, Hz.
    pub natural_frequency_hz: f64,
    /// ζ = −Re λ / |λ| (1 for real eigenvalues).
    pub damping_ratio: f64,
    /// True for a real eigenvalue.
    pub overdamped: bool,
    /// Dominant coordinates, e.g. `tractor bounce`.
    pub label: String,
    /// Kinetic-energy share of each coordinate (sums to 1), thesis order.
    pub participation: [f64; DOF],
    /// Complex displacement shape φ of each coordinate as [re, im] (m for bounce, rad for
    /// pitch), normalised by [`mode_shape`]: the coordinate of largest kinetic energy is 1 + 0j.
    /// The motion of the mode is r(t) = Re(φ e^{λt}).
    pub shape: Vec<[f64; 2]>,
}

/// All modes of `mech` sorted by natural frequency; an error if any eigenvalue has Re λ ≥ 0.
pub fn modes(mech: &Mechanics, mechanical_block: &DMatrix<f64>) -> Result<Vec<Mode>> {
    let eig = eigenvalues(mechanical_block)?;
    check_stable(&eig)?;
    Ok(distinct_poles(&eig)
        .into_iter()
        .map(|l| describe(mech, l))
        .collect())
}

fn describe(mech: &Mechanics, lambda: Complex64) -> Mode {
    let Damping {
        natural_frequency_hz,
        damping_ratio,
        overdamped,
    } = damp(lambda);
    let shape = mode_shape(mech, lambda);
    let energy: Vec<f64> = (0..DOF)
        .map(|j| mech.mass[(j, j)] * shape[j].norm_sqr())
        .collect();
    let total: f64 = energy.iter().sum();
    let participation: [f64; DOF] = std::array::from_fn(|j| energy[j] / total);
    let largest = participation.iter().cloned().fold(0.0, f64::max);
    let mut names: Vec<&str> = (0..DOF)
        .filter(|&j| participation[j] >= 0.5 * largest)
        .map(|j| COORDINATE_NAMES[j])
        .collect();
    let mut label = names.join(" + ");
    if overdamped {
        let dissipation = |g: &nalgebra::SVector<f64, DOF>| {
            let d: Complex64 = (0..DOF).map(|j| shape[j] * g[j]).sum();
            d.norm_sqr()
        };
        let fifth = mech.fifth_wheel_row;
        let total_dissipation: f64 = (0..DOF)
            .flat_map(|r| (0..DOF).map(move |c| (r, c)))
            .map(|(r, c)| (shape[r].conj() * shape[c] * mech.damping[(r, c)]).re)
            .sum();
        let fifth_share = dissipation(&fifth) * mech.fifth_wheel_damping / total_dissipation;
        if fifth_share > 0.5 {
            names.clear();
            label = "fifth wheel (overdamped)".into();
        } else {
            label = format!("{label} (overdamped)");
        }
    }
    Mode {
        eigenvalue: [lambda.re, lambda.im],
        natural_frequency_hz,
        damping_ratio,
        overdamped,
        label,
        participation,
        shape: shape.iter().map(|x| [x.re, x.im]).collect(),
    }
}

/// Displacement shape φ of eigenvalue λ, normalised to unit largest kinetic-energy component.
pub fn mode_shape(mech: &Mechanics, lambda: Complex64) -> DVector<Complex64> {
    // Shift λ slightly so that the pencil is invertible; two inverse iterations converge.
    let shift = lambda * (1.0 + 1e-10) + Complex64::new(0.0, 1e-12 * lambda.norm());
    let pencil = DMatrix::from_fn(DOF, DOF, |r, c| {
        shift * shift * mech.mass[(r, c)] + shift * mech.damping[(r, c)] + mech.stiffness[(r, c)]
    });
    let lu = pencil.lu();
    let mut v = DVector::from_element(DOF, Complex64::new(1.0, 0.0));
    for _ in 0..2 {
        if let Some(x) = lu.solve(&v) {
            let norm = x.norm();
            if norm.is_finite() && norm > 0.0 {
                v = x / Complex64::new(norm, 0.0);
            }
        }
    }
    let k = (0..DOF)
        .max_by(|&a, &b| {
            (mech.mass[(a, a)] * v[a].norm_sqr()).total_cmp(&(mech.mass[(b, b)] * v[b].norm_sqr()))
        })
        .unwrap_or(0);
    let pivot = v[k];
    v.map(|x| x / pivot)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::inputs::{InputModel, RoadInput};
    use crate::model::road::Road;
    use crate::model::state_space::{mechanical_block, state_space};
    use crate::model::vehicle::Vehicle;

    #[test]
    fn shapes_solve_the_quadratic_pencil() {
        let vehicle = Vehicle::thesis_optimum();
        let mech = Mechanics::new(&vehicle);
        let road = Road::preset("smooth").unwrap();
        let input = RoadInput::new(InputModel::Pade(1), road, 25.0, &vehicle.geometry_m);
        let block = mechanical_block(&state_space(&mech, &input).unwrap());
        for m in modes(&mech, &block).unwrap() {
            assert_eq!(m.shape.len(), DOF);
            let l = Complex64::new(m.eigenvalue[0], m.eigenvalue[1]);
            let phi: Vec<Complex64> = m
                .shape
                .iter()
                .map(|&[re, im]| Complex64::new(re, im))
                .collect();
            // (λ²M + λC + K) φ = 0, relative to the size of the terms.
            let mut worst: f64 = 0.0;
            for r in 0..DOF {
                let (mut sum, mut size) = (Complex64::new(0.0, 0.0), 0.0);
                for c in 0..DOF {
                    let term = (l * l * mech.mass[(r, c)]
                        + l * mech.damping[(r, c)]
                        + mech.stiffness[(r, c)])
                        * phi[c];
                    sum += term;
                    size += term.norm();
                }
                if size > 0.0 {
                    worst = worst.max(sum.norm() / size);
                }
            }
            assert!(worst < 1e-6, "{}: residual {worst}", m.label);
            // The coordinate of largest kinetic energy is 1 + 0j.
            let k = (0..DOF)
                .max_by(|&a, &b| m.participation[a].total_cmp(&m.participation[b]))
                .unwrap();
            assert!(
                (phi[k] - Complex64::new(1.0, 0.0)).norm() < 1e-12,
                "{}",
                m.label
            );
        }
    }

    fn thesis_modes() -> (Mechanics, Vec<Mode>) {
        let vehicle = Vehicle::thesis_optimum();
        let mech = Mechanics::new(&vehicle);
        let road = Road::preset("smooth").unwrap();
        let input = RoadInput::new(InputModel::Pade(1), road, 25.0, &vehicle.geometry_m);
        let block = mechanical_block(&state_space(&mech, &input).unwrap());
        let modes = modes(&mech, &block).unwrap();
        (mech, modes)
    }

    #[test]
    fn participation_is_a_kinetic_energy_share() {
        let (mech, modes) = thesis_modes();
        for m in &modes {
            let total: f64 = m.participation.iter().sum();
            assert!((total - 1.0).abs() < 1e-12, "{}: {total}", m.label);
            assert!(m.participation.iter().all(|p| (0.0..=1.0).contains(p)));
            // p_j = M_jj |φ_j|² / Σ M_kk |φ_k|², from the shape itself.
            let energy: Vec<f64> = (0..DOF)
                .map(|j| mech.mass[(j, j)] * (m.shape[j][0].powi(2) + m.shape[j][1].powi(2)))
                .collect();
            let sum: f64 = energy.iter().sum();
            for j in 0..DOF {
                assert!(
                    (energy[j] / sum - m.participation[j]).abs() < 1e-9,
                    "{}",
                    m.label
                );
            }
        }
    }

    /// The labels of docs/model.md §7.3, in frequency order: body modes, axle hop, and the two
    /// real fifth-wheel modes.
    #[test]
    fn labels_name_the_dominant_coordinates() {
        let (_, modes) = thesis_modes();
        let labels: Vec<(&str, bool)> = modes
            .iter()
            .map(|m| (m.label.as_str(), m.overdamped))
            .collect();
        let body = "tractor bounce + semitrailer bounce + semitrailer pitch";
        let drive = ("axle 2 bounce + axle 3 bounce", false);
        let trailer = ("axle 4 bounce + axle 5 bounce", false);
        let fifth = ("fifth wheel (overdamped)", true);
        assert_eq!(
            labels,
            [
                ("semitrailer bounce", false),
                (body, false),
                ("semitrailer pitch", false),
                ("axle 1 bounce", false),
                drive,
                drive,
                trailer,
                trailer,
                fifth,
                fifth,
            ]
        );
        // A label holds every coordinate with at least half the largest share, and no other.
        for m in modes.iter().filter(|m| !m.overdamped) {
            let largest = m.participation.iter().cloned().fold(0.0, f64::max);
            for (j, name) in COORDINATE_NAMES.iter().enumerate() {
                let named = m.label.split(" + ").any(|part| part == *name);
                assert_eq!(
                    named,
                    m.participation[j] >= 0.5 * largest,
                    "{} / {name}",
                    m.label
                );
            }
        }
    }
}
