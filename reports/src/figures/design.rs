//! Section 10 (only with a `design` in the scenario): the optimised passive suspension
//! (docs/model.md §15) — the Pareto front of the objective against one limit with the optimum and
//! the scenario's vehicle marked, the PSDs of the optimum against the scenario's vehicle, and the
//! tables of suspensions, mean squares, constraint margins and starts. Every number comes from
//! core's `DesignOutcome` and the analysis of the optimised scenario.

use plotters::prelude::*;
use truckride::analysis::Analysis;
use truckride::design::DesignOutcome;

use truckride_chart::palette;

use crate::error::ReportError;
use crate::figures::psd_panel;
use crate::format::{fixed, sci};
use crate::html::Table;
use crate::plot::{self, Axis, Figure, LegendAt, PanelSpec};
use crate::section::{Context, Section};

/// The file of the optimised scenario written next to `results.json`.
pub const OPTIMISED_SCENARIO_FILE: &str = "optimised-scenario.json";

fn pareto_figure(d: &DesignOutcome, key: &str) -> Result<Figure, ReportError> {
    let feasible: Vec<(f64, f64)> = d
        .pareto
        .iter()
        .filter(|p| p.feasible)
        .map(|p| (p.limit, p.objective))
        .collect();
    let infeasible: Vec<(f64, f64)> = d
        .pareto
        .iter()
        .filter(|p| !p.feasible)
        .map(|p| (p.limit, p.objective))
        .collect();
    let optimum = d.largest(key, false).map(|x| (x, d.objective.value));
    let baseline = d
        .largest(key, true)
        .map(|x| (x, d.objective.baseline_value));
    let xs = d
        .pareto
        .iter()
        .map(|p| p.limit)
        .chain(optimum.map(|p| p.0))
        .chain(baseline.map(|p| p.0));
    let ys = d
        .pareto
        .iter()
        .map(|p| p.objective)
        .chain([d.objective.value, d.objective.baseline_value]);
    plot::render(
        "fig12a-design-pareto.svg",
        &format!("Pareto front: {} against {key}", d.objective.name),
        &format!(
            "The smallest objective that the free suspensions reach when the limit of {key} is \
             each value on the horizontal axis (every other limit as in the scenario), from the \
             optimum of the scenario's own limit; hollow points found no feasible suspension. \
             Red: the optimum; black: the scenario's own vehicle at its largest {key}. Below the \
             front nothing is possible; a vehicle above it is not optimal."
        ),
        (900, 560),
        |root| {
            let mut chart = plot::panel(
                root,
                &PanelSpec {
                    title: "objective against the limit",
                    x: Axis::linear_covering(xs, false),
                    y: Axis::linear_covering(ys, false),
                    x_label: &format!(
                        "limit of {key} ({})",
                        if key.ends_with("_m") { "m" } else { "–" }
                    ),
                    y_label: &format!("objective ({})", d.objective.unit),
                },
            )?;
            plot::line(
                &mut chart,
                &feasible,
                plot::color(0).stroke_width(2),
                Some("Pareto front (feasible optima)"),
            )?;
            plot::markers(&mut chart, &feasible, plot::color(0).filled(), 4, None)?;
            plot::markers(
                &mut chart,
                &infeasible,
                plot::color(0).stroke_width(2),
                4,
                Some("no feasible suspension (least violating)"),
            )?;
            if let Some(p) = optimum {
                plot::markers(
                    &mut chart,
                    &[p],
                    plot::rgb(palette::HIGHLIGHT).filled(),
                    7,
                    Some("optimum"),
                )?;
            }
            if let Some(p) = baseline {
                plot::markers(
                    &mut chart,
                    &[p],
                    BLACK.filled(),
                    6,
                    Some("scenario vehicle"),
                )?;
            }
            plot::legend(&mut chart, LegendAt::UpperRight)
        },
    )
}

fn psd_figure(base: &Analysis, optimised: &Analysis) -> Result<Figure, ReportError> {
    let infos = base.variable_infos();
    let freqs = &base.frequency_hz;
    plot::render(
        "fig12b-design-psd.svg",
        "Body-acceleration PSDs: optimum against the scenario's vehicle",
        "PSDs of the four body accelerations of the scenario's vehicle (grey) and of the \
         optimised vehicle (red) at the scenario's speed and road, with its input model.",
        (1100, 740),
        |root| {
            for (v, area) in plot::grid(root, 4, 2).iter().enumerate() {
                let curves = [base.psd[v].as_slice(), optimised.psd[v].as_slice()];
                let mut chart = psd_panel(area, &infos[v], freqs, curves)?;
                plot::line(
                    &mut chart,
                    &plot::xy(freqs, &base.psd[v]),
                    plot::rgb(palette::SCENARIO_MARK).stroke_width(2),
                    Some("scenario vehicle"),
                )?;
                plot::line(
                    &mut chart,
                    &plot::xy(freqs, &optimised.psd[v]),
                    plot::rgb(palette::HIGHLIGHT).stroke_width(2),
                    Some("optimum"),
                )?;
                plot::legend(&mut chart, LegendAt::LowerLeft)?;
            }
            Ok(())
        },
    )
}

fn optional(x: Option<usize>) -> String {
    x.map_or_else(|| "–".into(), |i| i.to_string())
}

/// Section 10, or an error if the context has no design.
pub fn section(ctx: &Context) -> Result<Section, ReportError> {
    let (Some(d), Some(optimised)) = (ctx.design, ctx.optimised) else {
        return Err(ReportError::Render(
            "the design section needs a design".into(),
        ));
    };
    let base = ctx.analysis;
    let mut figures = Vec::new();
    if let Some(key) = &d.pareto_constraint {
        figures.push(pareto_figure(d, key)?);
    }
    figures.push(psd_figure(base, optimised)?);
    let mut suspensions = Table::new(
        "Suspensions: the scenario's vehicle and the optimum",
        &[
            "axle",
            "k scenario (kN/m)",
            "k optimum (kN/m)",
            "c scenario (kN·s/m)",
            "c optimum (kN·s/m)",
        ],
    );
    for (i, a) in base.scenario.vehicle.axles.iter().enumerate() {
        suspensions.row(vec![
            format!("{} {}", i + 1, a.name),
            fixed(a.suspension_stiffness_n_per_m / 1e3, 1),
            fixed(d.stiffness_n_per_m[i] / 1e3, 1),
            fixed(a.suspension_damping_ns_per_m / 1e3, 2),
            fixed(d.damping_ns_per_m[i] / 1e3, 2),
        ]);
    }
    let infos = base.variable_infos();
    let mut mean_squares = Table::new(
        "Mean squares at the scenario's speed and road",
        &["variable", "scenario vehicle", "optimum", "unit"],
    );
    for (v, info) in infos.iter().enumerate().take(base.performance_count()) {
        mean_squares.row(vec![
            info.name.clone(),
            sci(base.mean_squares[v], 4),
            sci(optimised.mean_squares[v], 4),
            info.mean_square_unit.to_string(),
        ]);
    }
    let mut constraints = Table::new(
        "Constraints at the optimum (value, limit, slack, multiplier) and for the scenario's vehicle",
        &[
            "constraint",
            "axle / suspension",
            "condition",
            "scenario vehicle",
            "optimum",
            "limit",
            "slack",
            "active",
            "multiplier (objective units)",
        ],
    );
    for (c, b) in d.constraints.iter().zip(&d.baseline_constraints) {
        constraints.row(vec![
            c.name.to_string(),
            optional(c.axle.or(c.suspension)),
            optional(c.condition),
            sci(b.value, 4),
            sci(c.value, 4),
            format!(
                "{} {}",
                if c.bound == "upper" { "≤" } else { "≥" },
                sci(c.limit, 4)
            ),
            sci(c.slack, 3),
            if c.active { "yes" } else { "" }.into(),
            sci(c.multiplier, 3),
        ]);
    }
    let mut starts = Table::new(
        "Starts of the local method",
        &[
            "start",
            "objective at its end",
            "feasible",
            "converged",
            "iterations",
        ],
    );
    for (i, s) in d.starts.iter().enumerate() {
        starts.row(vec![
            (i + 1).to_string(),
            sci(s.objective, 6),
            s.feasible.to_string(),
            s.converged.to_string(),
            s.iterations.to_string(),
        ]);
    }
    let mut tables = vec![suspensions, mean_squares, constraints, starts];
    if let Some(exact) = &d.exact_delays {
        let mut t = Table::new(
            "Exact delays: the optimum (found on the Padé model) re-evaluated exactly",
            &["", "scenario vehicle", "optimum", "unit"],
        );
        t.row(vec![
            "objective, optimisation model".into(),
            sci(d.objective.baseline_value, 5),
            sci(d.objective.value, 5),
            d.objective.unit.clone(),
        ]);
        t.row(vec![
            "objective, exact delays".into(),
            sci(exact.baseline_objective, 5),
            sci(exact.objective, 5),
            d.objective.unit.clone(),
        ]);
        t.note = format!(
            "With exact delays the optimum is {} every constraint.",
            if exact.feasible {
                "within"
            } else {
                "outside at least one of"
            }
        );
        tables.push(t);
    }
    let verdict = match (d.feasible, d.converged) {
        (true, true) => "converged to a feasible optimum",
        (true, false) => "stopped at a feasible point without meeting the convergence test",
        (false, _) => {
            "found no suspension within every limit: the values shown are the least-violating point"
        }
    };
    Ok(Section {
        id: "design".into(),
        heading: "12. Suspension design optimisation".into(),
        intro: format!(
            "The springs and dampers of the free suspensions (groups {}) minimising {} ({}) \
             over {} operating condition(s), solved by SQP with exact adjoint gradients on the \
             {} model from {} starts: {} after {} iterations and {} model evaluations. Objective \
             {} against {} for the scenario's vehicle ({}). The optimised vehicle is written as \
             {OPTIMISED_SCENARIO_FILE} next to results.json.",
            d.free_suspensions
                .iter()
                .map(|g| g
                    .iter()
                    .map(|i| i.to_string())
                    .collect::<Vec<_>>()
                    .join("+"))
                .collect::<Vec<_>>()
                .join(", "),
            d.objective.name,
            d.objective.unit,
            base.scenario
                .design
                .as_ref()
                .map_or(1, |s| s.conditions.len()),
            d.inputs.label(),
            d.starts.len(),
            verdict,
            d.iterations,
            d.evaluations,
            sci(d.objective.value, 5),
            sci(d.objective.baseline_value, 5),
            crate::format::signed_percent(d.objective.value / d.objective.baseline_value - 1.0, 1),
        ),
        figures,
        tables,
    })
}
