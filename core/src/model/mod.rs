//! The physics of the tractor-semitrailer (docs/model.md §1–§9): the vehicle's parameters and
//! axle layout, its equations of motion, the road and how it reaches the wheels, the
//! state-space model and its response variables, covariance, frequency response, modes, statics,
//! the CONCAVE road test, the side view of the vehicle and its simulated ride over a sampled road
//! (§16).

pub mod concave;
pub mod frequency;
pub mod inputs;
pub mod iso8608;
pub mod layout;
pub mod mechanics;
pub mod modes;
pub mod parameter_ranges;
pub mod pavement;
pub mod ride;
pub mod road;
pub mod seat;
pub mod side_view;
pub mod state_space;
pub mod statics;
pub mod variables;
pub mod vehicle;
pub(crate) mod vehicle_form;
pub mod weighting;
