//! The studies behind the report's figures and tables and the dashboard's views: each takes a
//! passive [`Analysis`](crate::analysis::Analysis) (or a scenario) and computes everything a
//! figure shows — its grids, ranges, variants of the model, RMS values and units — so that the
//! report and the dashboard only draw.
//!
//! - [`roads`]: the road elevation spectra of the preset roads (and the scenario's own).
//! - [`responses`]: the vehicle's PSDs and mean squares on each of those roads.
//! - [`inputs`]: Padé-N, exact and uncorrelated wheel inputs compared (PSDs and error table).
//! - [`suspension_map`]: the (stiffness, damping) grid of the contour maps and its levels.
//! - [`concave`]: the CONCAVE validation run and the comparison with the road test.
//! - [`active`]: the set of active suspensions compared with the passive vehicle, and the
//!   sweeps over sensor noise and actuator weight.
//! - [`design_orders`]: the H2 controllers of [`active`] designed on Padé-N road models and
//!   evaluated with exact delays.

pub mod active;
pub mod concave;
pub mod design_orders;
pub mod inputs;
pub mod responses;
pub mod roads;
pub mod suspension_map;
