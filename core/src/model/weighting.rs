//! The frequency weightings of ISO 2631-1 (as realised in ISO 8041-1) for whole-body vibration
//! (docs/model.md §12): Wk (vertical), Wd (horizontal) and We (rotational).
//!
//! Each is H(s) = Hh·Hl·Ht·Hs with ωᵢ = 2πfᵢ:
//! - band limits, Butterworth (Q = 1/√2): high-pass Hh = s²/(s² + ω₁s/Q₁ + ω₁²), f₁ = 0.4 Hz,
//!   and low-pass Hl = ω₂²/(s² + ω₂s/Q₂ + ω₂²), f₂ = 100 Hz;
//! - acceleration–velocity transition Ht = (1 + s/ω₃)/(1 + s/(Q₄ω₄) + s²/ω₄²)
//!   = (ω₄²/ω₃)(s + ω₃)/(s² + ω₄s/Q₄ + ω₄²);
//! - upward step (Wk only) Hs = (s² + ω₅s/Q₅ + ω₅²)/(s² + ω₆s/Q₆ + ω₆²), which tends to
//!   (f₅/f₆)² at low frequency and to 1 at high frequency.
//!
//! | weighting | f₃ = f₄ (Hz) | Q₄ | f₅, Q₅, f₆, Q₆ |
//! |---|---|---|---|
//! | Wk | 12.5 | 0.63 | 2.37 Hz, 0.91, 3.35 Hz, 0.91 |
//! | Wd | 2.0 | 0.63 | — |
//! | We | 1.0 | 0.63 | — |
//!
//! Each factor is one second-order section ([`crate::linalg::sections`]), so a weighting is a
//! cascade of three or four sections with its own state space.

use serde::Serialize;

use crate::linalg::sections::{Cascade, Section};

/// One of the three weightings.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
pub enum Weighting {
    /// Vertical acceleration (z), seat surface.
    Wk,
    /// Horizontal acceleration (x, y), seat surface.
    Wd,
    /// Rotational acceleration (pitch, roll, yaw), seat surface.
    We,
}

/// f₁, f₂ (Hz) of the band limits and their Butterworth Q.
const BAND_HZ: [f64; 2] = [0.4, 100.0];
const BUTTERWORTH_Q: f64 = std::f64::consts::FRAC_1_SQRT_2;

fn omega(f_hz: f64) -> f64 {
    std::f64::consts::TAU * f_hz
}

impl Weighting {
    /// The three weightings, in the order of the comfort results (Wk, Wd, We).
    pub const ALL: [Weighting; 3] = [Weighting::Wk, Weighting::Wd, Weighting::We];

    /// `Wk`, `Wd`, `We`.
    pub fn name(&self) -> &'static str {
        match self {
            Weighting::Wk => "Wk",
            Weighting::Wd => "Wd",
            Weighting::We => "We",
        }
    }

    /// (f₃ = f₄ in Hz, Q₄) of the transition, and the step's (f₅, Q₅, f₆, Q₆) if any.
    fn parameters(&self) -> ((f64, f64), Option<[f64; 4]>) {
        match self {
            Weighting::Wk => ((12.5, 0.63), Some([2.37, 0.91, 3.35, 0.91])),
            Weighting::Wd => ((2.0, 0.63), None),
            Weighting::We => ((1.0, 0.63), None),
        }
    }

    /// The weighting as a cascade: Hh, Hl, Ht and, for Wk, Hs.
    pub fn cascade(&self) -> Cascade {
        let (w1, w2) = (omega(BAND_HZ[0]), omega(BAND_HZ[1]));
        let ((f34, q4), step) = self.parameters();
        let (w3, w4) = (omega(f34), omega(f34));
        let mut sections = vec![
            Section {
                numerator: [1.0, 0.0, 0.0],
                omega: w1,
                q: BUTTERWORTH_Q,
            },
            Section {
                numerator: [0.0, 0.0, w2 * w2],
                omega: w2,
                q: BUTTERWORTH_Q,
            },
            Section {
                numerator: [0.0, w4 * w4 / w3, w4 * w4],
                omega: w4,
                q: q4,
            },
        ];
        if let Some([f5, q5, f6, q6]) = step {
            let w5 = omega(f5);
            sections.push(Section {
                numerator: [1.0, w5 / q5, w5 * w5],
                omega: omega(f6),
                q: q6,
            });
        }
        Cascade { sections }
    }

    /// |W(j2πf)| at each of `frequencies_hz`.
    pub fn magnitudes(&self, frequencies_hz: &[f64]) -> Vec<f64> {
        let cascade = self.cascade();
        frequencies_hz
            .iter()
            .map(|&f| cascade.magnitude_hz(f))
            .collect()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn at(w: Weighting, f: f64) -> f64 {
        w.cascade().magnitude_hz(f)
    }

    /// The reference values of ISO 2631-1 / ISO 8041-1 (four significant digits).
    #[test]
    fn reference_values() {
        assert!(
            (at(Weighting::Wk, 1.0) - 0.4825).abs() < 5e-5,
            "{}",
            at(Weighting::Wk, 1.0)
        );
        assert!((at(Weighting::Wk, 6.310) - 1.054).abs() < 5e-4);
        assert!(
            (at(Weighting::Wd, 1.0) - 1.011).abs() < 5e-4,
            "{}",
            at(Weighting::Wd, 1.0)
        );
    }

    /// Far below f₁ the high-pass falls as (f/f₁)² onto the pass-band gain ((f₅/f₆)² for Wk);
    /// far above f₂ the low-pass falls as (f₂/f)² onto the transition's f₄²/(f₃ f) decay.
    #[test]
    fn high_and_low_frequency_limits() {
        for w in Weighting::ALL {
            let ((f34, _), step) = w.parameters();
            let low_gain = step.map_or(1.0, |[f5, _, f6, _]| (f5 / f6).powi(2));
            let f = 1e-4;
            let low = at(w, f) / ((f / BAND_HZ[0]).powi(2) * low_gain);
            assert!((low - 1.0).abs() < 1e-3, "{} low {low}", w.name());
            let f = 1e6;
            let high = at(w, f) / ((BAND_HZ[1] / f).powi(2) * f34 / f);
            assert!((high - 1.0).abs() < 1e-3, "{} high {high}", w.name());
        }
        // The step of Wk tends to 1 at high frequency: in the band above it Wk is near 1.
        assert!((at(Weighting::Wk, 8.0) - 1.0).abs() < 0.1);
    }

    #[test]
    fn realisations_match_the_factors() {
        for w in Weighting::ALL {
            let c = w.cascade();
            let ss = c.state_space();
            assert_eq!(ss.a.nrows(), c.states());
            for f in [0.05, 0.4, 1.0, 6.31, 100.0, 2000.0] {
                let s = num_complex::Complex64::new(0.0, std::f64::consts::TAU * f);
                let (got, want) = (ss.response(s), c.response(s));
                assert!(
                    (got - want).norm() <= 1e-9 * want.norm(),
                    "{} {f}",
                    w.name()
                );
            }
        }
        assert_eq!(Weighting::Wk.cascade().states(), 8);
        assert_eq!(Weighting::We.cascade().states(), 6);
    }
}
