//! truckride-chart: what the report's SVG figures and the dashboard's plots share so that both
//! look alike — axis ranges with their ticks and labels ([`ticks`]) and the colours and dash
//! patterns of series, marks and colour maps ([`palette`]). The report uses it directly; the
//! dashboard reaches it through the WASM exports of `truckride-web`.
//!
//! No dependencies: it is a few hundred lines of arithmetic that no plotting crate exposes on
//! its own (plotters computes its own key points and cannot be asked for log-axis decades).
//!
//! ```
//! use truckride_chart::ticks::Axis;
//! let a = Axis::log(0.1, 30.0);
//! assert_eq!(a.major(), &[0.1, 1.0, 10.0]);
//! assert_eq!(truckride_chart::palette::hex(truckride_chart::palette::series_color(0)), "#1f77b4");
//! ```

pub mod palette;
pub mod ticks;
