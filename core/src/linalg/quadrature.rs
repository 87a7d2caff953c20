//! ∫₀^∞ S_i(f) df of a vector of spectra S_i at once by adaptive Gauss–Kronrod quadrature: the
//! mean squares E\[z_i²\] = ∫₀^∞ S_i(f) df of the PSD of every variable, the cross-check of the
//! covariance methods (exact delays have a closed form, [`crate::linalg::delayed`]), for any
//! input model.
//!
//! [0, F_tail] with F_tail = 256 Hz is first cut into panels no wider than 0.25 Hz below 8 Hz and
//! a doubling sequence above, so that each panel holds well under one period of the wheelbase
//! oscillations of a vehicle's PSD (period 1/(Δ_N − Δ_1) Hz); the tail [F_tail, ∞) is mapped to
//! t ∈ (0, 1] by f = F_tail/t, where every integrand decaying at least as f⁻² stays bounded. Each
//! panel gets a 7-point Gauss / 15-point Kronrod pair; the panel with the largest error estimate,
//! relative to the running total of each component, is bisected until for every component the
//! sum of the estimates |K15 − G7| is at most `rel_tol` of its integral. That sum is an estimate,
//! not a bound: against the closed-form exact-delay mean squares the true error of single
//! variables was up to 6 times their estimate (thesis vehicle at 90 and 200 km/h, the
//! accelerations), all still below 3.5e-5 relative at `rel_tol` = 1e-4; the tests check the
//! result against the Lyapunov mean squares of Padé-N inputs, against the closed form and
//! against known integrals. A sum that is no longer finite is reported as a divergence.

use std::collections::BinaryHeap;

use crate::error::{Error, Result};

const XGK: [f64; 8] = [
    0.991_455_371_120_812_6,
    0.949_107_912_342_758_5,
    0.864_864_423_359_769_1,
    0.741_531_185_599_394_4,
    0.586_087_235_467_691_1,
    0.405_845_151_377_397_2,
    0.207_784_955_007_898_5,
    0.0,
];
const WGK: [f64; 8] = [
    0.022_935_322_010_529_22,
    0.063_092_092_629_978_55,
    0.104_790_010_322_250_2,
    0.140_653_259_715_525_9,
    0.169_004_726_639_267_9,
    0.190_350_578_064_785_4,
    0.204_432_940_075_298_9,
    0.209_482_141_084_727_8,
];
const WG: [f64; 4] = [
    0.129_484_966_168_869_7,
    0.279_705_391_489_276_7,
    0.381_830_050_505_118_9,
    0.417_959_183_673_469_4,
];

/// Start of the mapped tail, Hz.
const TAIL_HZ: f64 = 256.0;
/// Largest number of panels before giving up.
const MAX_PANELS: usize = 20_000;

/// Result of an adaptive integration.
#[derive(Debug, Clone)]
pub struct Integral {
    /// ∫₀^∞ S_i df for every component.
    pub values: Vec<f64>,
    /// Summed Gauss–Kronrod error estimate of each.
    pub error_estimates: Vec<f64>,
    /// Number of integrand evaluations used.
    pub evaluations: usize,
}

/// A panel [a, b] in the integration variable; `tail` means t ∈ (0, 1] with f = F/t.
#[derive(Clone)]
struct Panel<const N: usize> {
    a: f64,
    b: f64,
    tail: bool,
    value: [f64; N],
    error: [f64; N],
    priority: f64,
}

impl<const N: usize> PartialEq for Panel<N> {
    fn eq(&self, other: &Self) -> bool {
        self.priority == other.priority
    }
}
impl<const N: usize> Eq for Panel<N> {}
impl<const N: usize> PartialOrd for Panel<N> {
    fn partial_cmp(&self, other: &Self) -> Option<std::cmp::Ordering> {
        Some(self.cmp(other))
    }
}
impl<const N: usize> Ord for Panel<N> {
    fn cmp(&self, other: &Self) -> std::cmp::Ordering {
        self.priority.total_cmp(&other.priority)
    }
}

/// ∫₀^∞ S_i(f) df of the first `count` (at most N) components of `integrand` (which writes S(f)
/// into its array of capacity N) to relative accuracy `rel_tol` (e.g. 1e-4) for every component;
/// `method` names the integral in an error.
pub fn integrate_spectrum<const N: usize>(
    method: &str,
    count: usize,
    mut integrand: impl FnMut(f64, &mut [f64; N]) -> Result<()>,
    rel_tol: f64,
) -> Result<Integral> {
    let count = count.min(N);
    let mut evaluations = 0usize;
    let mut eval = |a: f64, b: f64, tail: bool| -> Result<Panel<N>> {
        let (mid, half) = (0.5 * (a + b), 0.5 * (b - a));
        let mut k15 = [0.0; N];
        let mut g7 = [0.0; N];
        let mut s = [0.0; N];
        for (i, &x) in XGK.iter().enumerate() {
            let signs: &[f64] = if x == 0.0 { &[1.0] } else { &[1.0, -1.0] };
            for &sign in signs {
                let t = mid + sign * half * x;
                let (f, jac) = if tail {
                    (TAIL_HZ / t, TAIL_HZ / (t * t))
                } else {
                    (t, 1.0)
                };
                integrand(f, &mut s)?;
                evaluations += 1;
                for v in 0..count {
                    let y = s[v] * jac;
                    k15[v] += WGK[i] * y;
                    if i % 2 == 1 {
                        g7[v] += WG[i / 2] * y;
                    }
                }
            }
        }
        let value = k15.map(|k| k * half);
        let error = std::array::from_fn(|v| ((k15[v] - g7[v]) * half).abs());
        Ok(Panel {
            a,
            b,
            tail,
            value,
            error,
            priority: 0.0,
        })
    };

    let mut edges = Vec::new();
    let mut f = 0.0;
    while f < TAIL_HZ {
        edges.push(f);
        f += if f < 8.0 { 0.25 } else { f / 16.0 };
    }
    edges.push(TAIL_HZ);
    let mut panels: Vec<Panel<N>> = edges
        .windows(2)
        .map(|w| eval(w[0], w[1], false))
        .collect::<Result<_>>()?;
    // t ∈ (0, 1]: the Gauss–Kronrod nodes never touch t = 0.
    panels.push(eval(0.0, 1.0, true)?);

    let mut totals = [0.0; N];
    let mut errors = [0.0; N];
    for p in &panels {
        for v in 0..count {
            totals[v] += p.value[v];
            errors[v] += p.error[v];
        }
    }
    let priority = |p: &Panel<N>, totals: &[f64; N]| {
        (0..count)
            .map(|v| p.error[v] / totals[v].abs().max(f64::MIN_POSITIVE))
            .fold(0.0, f64::max)
    };
    let mut heap: BinaryHeap<Panel<N>> = panels
        .into_iter()
        .map(|mut p| {
            p.priority = priority(&p, &totals);
            p
        })
        .collect();
    let converged = |totals: &[f64; N], errors: &[f64; N]| {
        (0..count).all(|v| errors[v] <= rel_tol * totals[v].abs())
    };
    let finite = |totals: &[f64; N], errors: &[f64; N]| {
        totals[..count]
            .iter()
            .chain(&errors[..count])
            .all(|x| x.is_finite())
    };
    loop {
        // An infinite sum would pass the relative test (∞ ≤ tol · ∞): it is a divergence.
        if !finite(&totals, &errors) {
            return Err(Error::numerical(
                method,
                "the integral is not finite (the integrand diverges or does not decay)",
            ));
        }
        if converged(&totals, &errors) {
            break;
        }
        if heap.len() >= MAX_PANELS {
            return Err(Error::numerical(
                method,
                format!("no convergence to {rel_tol:.0e} within {MAX_PANELS} panels"),
            ));
        }
        let worst = heap.pop().expect("at least one panel");
        let mid = 0.5 * (worst.a + worst.b);
        for (a, b) in [(worst.a, mid), (mid, worst.b)] {
            let mut p = eval(a, b, worst.tail)?;
            for v in 0..count {
                totals[v] += p.value[v];
                errors[v] += p.error[v];
            }
            p.priority = priority(&p, &totals);
            heap.push(p);
        }
        for v in 0..count {
            totals[v] -= worst.value[v];
            errors[v] -= worst.error[v];
        }
    }
    // Sum again from the panels to shed the rounding of the running updates.
    let (mut values, mut error_estimates) = (vec![0.0; count], vec![0.0; count]);
    for p in heap.iter() {
        for v in 0..count {
            values[v] += p.value[v];
            error_estimates[v] += p.error[v];
        }
    }
    Ok(Integral {
        values,
        error_estimates,
        evaluations,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::PI;

    /// Four spectra with known integrals: a Lorentzian, an exponential, a narrow resonance
    /// at 3 Hz and a broad one whose area lies mostly in the mapped tail beyond 256 Hz.
    fn spectra(f: f64, out: &mut [f64; 4]) -> Result<()> {
        let (f0, gamma, a) = (3.0, 0.01, 1000.0);
        out[0] = 1.0 / (1.0 + f * f);
        out[1] = (-f).exp();
        out[2] = gamma / PI / ((f - f0) * (f - f0) + gamma * gamma);
        out[3] = 1.0 / a / (1.0 + (f / a) * (f / a));
        Ok(())
    }

    #[test]
    fn known_integrals_to_the_asked_accuracy_with_honest_estimates() {
        let exact = [PI / 2.0, 1.0, 0.5 + (3.0f64 / 0.01).atan() / PI, PI / 2.0];
        for rel_tol in [1e-4, 1e-8] {
            let r = integrate_spectrum("test integral", 4, spectra, rel_tol).unwrap();
            for i in 0..4 {
                let error = (r.values[i] - exact[i]).abs();
                assert!(
                    error <= rel_tol * exact[i],
                    "{i} at {rel_tol:e}: error {error:e}"
                );
                // The estimate bounds the true error from above (apart from rounding, which it
                // does not count), and met the tolerance itself.
                let rounding = 8.0 * f64::EPSILON * exact[i];
                assert!(
                    error <= r.error_estimates[i] + rounding,
                    "{i}: {error:e} > estimate {:e}",
                    r.error_estimates[i]
                );
                assert!(
                    r.error_estimates[i] <= rel_tol * exact[i],
                    "{i}: estimate too large"
                );
            }
            assert!(r.evaluations >= 15 * 70, "{}", r.evaluations);
        }
    }

    #[test]
    fn the_tail_beyond_256_hz_is_integrated() {
        // ∫_256^∞ of 1/f² is 1/256: a spectrum that vanishes below 256 Hz.
        let r = integrate_spectrum(
            "tail",
            1,
            |f, out: &mut [f64; 1]| {
                out[0] = if f >= TAIL_HZ { 1.0 / (f * f) } else { 0.0 };
                Ok(())
            },
            1e-10,
        )
        .unwrap();
        assert!(
            (r.values[0] * TAIL_HZ - 1.0).abs() < 1e-10,
            "{}",
            r.values[0]
        );
    }

    #[test]
    fn divergence_and_failing_integrands_are_errors() {
        // ∫ 1/f df diverges at 0: the bisection gives up with an error naming the integral.
        let e = integrate_spectrum(
            "divergent integral",
            1,
            |f, out: &mut [f64; 1]| {
                out[0] = 1.0 / (f * (1.0 + f * f));
                Ok(())
            },
            1e-6,
        )
        .unwrap_err();
        assert!(e.to_string().contains("divergent integral"), "{e}");
        let e = integrate_spectrum(
            "x",
            1,
            |_, _: &mut [f64; 1]| Err(Error::numerical("integrand", "broken")),
            1e-6,
        )
        .unwrap_err();
        assert!(e.to_string().contains("broken"), "{e}");
    }
}
