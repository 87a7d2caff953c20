//! truckride: frequency-domain ride dynamics of an in-plane tractor-semitrailer (the thesis' 9-DOF
//! 3 + 2 vehicle by default, any layout of 1 to 4 axles per body).
//!
//! The model, its equations and reference numbers are documented in `docs/model.md` (after F. Oueslati's 1995
//! thesis, chapters 2 to 5). Everything here is pure computation: no I/O, no printing.
//!
//! The public surface: [`analyze`], [`Scenario`] and [`Results`] at the top; [`analysis`]
//! (sweeps, studies, comfort, road damage, summaries), [`control`] (LQG, H2, exact-delay
//! evaluation, sweeps), [`design`] (the suspension optimiser), [`model`] (vehicle, road, inputs,
//! mechanics, state space, frequency response, modes) and [`linalg`] (the numerical kernel) for
//! those who build on the pieces; [`Error`] is `#[non_exhaustive]`. Internals (the JSON input
//! helpers, the passive analysis' module, closed-loop assembly and tuning, the design
//! programme, the vehicle-file reader, the warnings' checks, the parallel map) are
//! crate-private; what they produce is reached through the public types re-exported beside
//! them.
//!
//! ```
//! use truckride::{analyze, Scenario};
//! let a = analyze(&Scenario::default()).unwrap();
//! assert!((a.mean_squares[0] / 1.976e-1 - 1.0).abs() < 1e-3); // thesis Table 3.4
//! ```

// Index loops mirror the subscripts of the equations they implement.
#![allow(clippy::needless_range_loop)]

pub mod analysis;
pub mod control;
pub mod design;
pub mod error;
pub mod linalg;
pub mod model;
pub(crate) mod parallel;

pub use analysis::results::Results;
pub use analysis::scenario::Scenario;
pub use analysis::{analyze, Analysis};
pub use error::{Error, Result};
