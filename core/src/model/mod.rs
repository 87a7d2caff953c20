//! The physics of the tractor-semitrailer (docs/model.md §1–§9): the vehicle's parameters, its
//! equations of motion, the road and how it reaches the wheels, the state-space model and its
//! response variables, covariance, frequency response, modes, statics and the CONCAVE road test.

pub mod concave;
pub mod frequency;
pub mod inputs;
pub mod mechanics;
pub mod modes;
pub mod road;
pub mod state_space;
pub mod statics;
pub mod variables;
pub mod vehicle;
