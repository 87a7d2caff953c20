//! What every part of the report hands to the page: a numbered section with an introduction,
//! its figures (each with a caption) and its tables, and the shared inputs the sections read.

use truckride::analysis::Analysis;
use truckride::design::DesignOutcome;

use crate::html::Table;
use crate::measured::MeasuredCurve;
use crate::plot::Figure;

/// One section of the page.
#[derive(Debug, Clone)]
pub struct Section {
    /// Anchor id, e.g. `roads`.
    pub id: String,
    /// Heading, e.g. `1. Road elevation PSDs`.
    pub heading: String,
    /// Paragraph under the heading.
    pub intro: String,
    pub figures: Vec<Figure>,
    pub tables: Vec<Table>,
}

/// What the sections are computed from.
pub struct Context<'a> {
    /// The passive analysis of the scenario.
    pub analysis: &'a Analysis,
    /// A measured PSD to overlay on the CONCAVE figure, if the user gave one.
    pub measured: Option<&'a MeasuredCurve>,
    /// The scenario's suspension design, if it has one.
    pub design: Option<&'a DesignOutcome>,
    /// The passive analysis of the optimised scenario, with the design.
    pub optimised: Option<&'a Analysis>,
}

impl Context<'_> {
    /// Speed of the scenario, km/h.
    pub fn speed_kmh(&self) -> f64 {
        self.analysis.scenario.speed_kmh
    }
}
