//! truckride: frequency-domain ride dynamics of a 9-DOF in-plane tractor-semitrailer.
//!
//! The model, its equations and reference numbers are those of `MODEL.md` (F. Oueslati's 1995
//! thesis, chapters 2 to 5). Everything here is pure computation: no I/O, no printing.
//!
//! ```
//! use truckride::{analysis::analyze, scenario::Scenario};
//! let a = analyze(&Scenario::default()).unwrap();
//! assert!((a.mean_squares[0] / 1.976e-1 - 1.0).abs() < 1e-3); // thesis Table 3.4
//! ```

// Index loops mirror the subscripts of the equations they implement.
#![allow(clippy::needless_range_loop)]

pub mod analysis;
pub mod control;
pub mod covariance;
pub mod dense;
pub mod error;
pub mod frequency;
pub mod inputs;
pub mod integrate;
pub mod lyapunov;
pub mod mechanics;
pub mod modes;
pub mod results;
pub mod road;
pub mod scenario;
pub mod schur;
pub mod state_space;
pub mod statics;
pub mod sweep;
pub mod validation;
pub mod variables;
pub mod vehicle;

pub use error::{Error, Result};
