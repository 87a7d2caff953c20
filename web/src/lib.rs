//! The browser dashboard's WASM interface: thin wrappers that run `truckride` (the core crate)
//! and hand its results to the page as JSON text or `Float64Array`s. No model maths lives here;
//! every number comes from core, and this crate only selects, serializes and formats it.
//!
//! - [`catalog`]: presets, roads, variables and input models for the page's controls.
//! - [`normalize_scenario`]: scenario validation exactly as the `report` binary does it.
//! - [`AnalysisView`]: one passive analysis (tables, PSDs, exports).
//! - [`ContourJob`]: a (k, c) grid of mean squares computed one damping column per call.
//! - [`PadeComparison`]: Padé-N and uncorrelated inputs against exact delays.

mod analysis_view;
mod catalog;
mod contour;
mod csv;
mod pade;

pub use analysis_view::AnalysisView;
pub use catalog::catalog;
pub use contour::ContourJob;
pub use pade::PadeComparison;

use truckride::analysis::scenario::Scenario;
use wasm_bindgen::prelude::*;

/// A core error as a JavaScript `Error` whose message is the core's text (field and range).
pub(crate) fn js_error(e: truckride::Error) -> JsError {
    JsError::new(&e.to_string())
}

/// Parses and validates scenario JSON with the same rules as the `report` binary.
pub(crate) fn parse_scenario(json: &str) -> truckride::Result<Scenario> {
    Scenario::from_json(json)
}

/// Validates scenario JSON and returns it with every default filled in (the vehicle as a full
/// object); throws an `Error` naming the field and its allowed range.
#[wasm_bindgen]
pub fn normalize_scenario(json: &str) -> Result<String, JsError> {
    let scenario = parse_scenario(json).map_err(js_error)?;
    Ok(scenario_json(&scenario))
}

/// The scenario in the format the `report` binary reads, pretty-printed.
pub(crate) fn scenario_json(scenario: &Scenario) -> String {
    serde_json::to_string_pretty(scenario).expect("a scenario serializes")
}
