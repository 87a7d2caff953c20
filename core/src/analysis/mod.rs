//! Scenarios in, results out: the scenario file, the passive analysis of one scenario, the
//! parameter sweeps, the studies behind the report's figures and the `results.json` document.

pub mod assessment;
pub mod comfort;
pub(crate) mod json_input;
pub(crate) mod passive;
pub mod quantity;
pub mod results;
pub mod road_damage;
pub mod scenario;
pub mod studies;
pub mod summary;
pub mod sweep;
pub(crate) mod warnings;
pub use warnings::{LIFT_OFF_WARNING_PROBABILITY, SUSPENSION_TRAVEL_M};

pub use passive::{
    analyze, dynamic_load_coefficients, mean_squares, mean_squares_by, mean_squares_with_seat,
    root_mean_squares, Analysis, MeanSquareMethod, MeanSquares, VariableMeanSquares, EXACT_REL_TOL,
};
