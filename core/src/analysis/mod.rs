//! Scenarios in, results out: the scenario file, the passive analysis of one scenario, the
//! parameter sweeps, the studies behind the report's figures and the `results.json` document.

pub mod passive;
pub mod results;
pub mod scenario;
pub mod studies;
pub mod summary;
pub mod sweep;

pub use passive::{
    analyze, dynamic_load_coefficients, mean_squares, mean_squares_by, root_mean_squares, Analysis,
    MeanSquareMethod, EXACT_REL_TOL,
};
