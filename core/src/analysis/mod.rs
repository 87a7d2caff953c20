//! Scenarios in, results out: the scenario file, the passive analysis of one scenario, the
//! parameter sweeps and the `results.json` document.

pub mod json_input;
pub mod passive;
pub mod results;
pub mod scenario;
pub mod sweep;

pub use passive::{
    analyze, dynamic_load_coefficients, mean_squares, mean_squares_by, Analysis, MeanSquareMethod,
    EXACT_REL_TOL,
};
