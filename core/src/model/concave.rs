//! The CONCAVE road test (docs/model.md §9, thesis §3.6): what was measured on the test vehicle at
//! 90 km/h and what the thesis' model gave, as marks to overlay on model PSDs.

use serde::{Deserialize, Serialize};

/// Measured resonances of a road-tested vehicle (the `measured` object of a vehicle file).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct MeasuredResponse {
    /// Test speed, km/h.
    pub speed_kmh: f64,
    /// Road of the test, as described by the source.
    pub road: String,
    /// Tractor cab-floor bounce resonance, Hz.
    pub tractor_cab_floor_bounce_hz: f64,
    /// Tractor cab-floor pitch resonance, Hz.
    pub tractor_cab_floor_pitch_hz: f64,
    /// Further cab-floor peaks (frame bending, axles), Hz.
    pub other_cab_floor_peaks_hz: Vec<f64>,
    /// Band of the measured front-axle resonance, [low, high] Hz.
    pub front_axle_resonance_band_hz: [f64; 2],
    /// The thesis model's tractor bounce peak, Hz.
    pub thesis_model_tractor_bounce_hz: f64,
    /// The thesis model's tractor pitch peak, Hz.
    pub thesis_model_tractor_pitch_hz: f64,
    /// The thesis model's front-axle peak, Hz.
    pub thesis_model_front_axle_hz: f64,
}

/// Speed of the CONCAVE validation, km/h.
pub const VALIDATION_SPEED_KMH: f64 = 90.0;
/// Road of the CONCAVE validation (medium-rough concrete).
pub const VALIDATION_ROAD: &str = "medium";
