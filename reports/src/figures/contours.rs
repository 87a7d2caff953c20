//! Figure 5: contour maps of each performance variable's mean square over the suspension design
//! ranges (thesis Fig. 3.3–3.7 and Table 3.2): all five suspensions set to one stiffness k and
//! one damping c, the mean square E\[z²\] of every variable at each grid point by Lyapunov
//! covariance (docs/model.md §5; the closed-form delayed covariance of docs/model.md §14 for
//! exact delays), on a log colour scale, with the scenario's suspensions and the grid minimum
//! marked.

use plotters::prelude::*;
use truckride::analysis::sweep::{sweep_suspensions, SuspensionGrid};
use truckride::linalg::grids::linspace;
use truckride::model::variables::{variable_infos, VariableInfo, PERFORMANCE_COUNT};
use truckride::model::vehicle::AXLES;

use crate::error::ReportError;
use crate::format::{fixed, sci};
use crate::html::Table;
use crate::isolines::isoline;
use crate::plot::{self, Area, Axis, Figure, Key, PanelSpec, FONT};
use crate::section::{Context, Section};

/// Grid points per axis: 41 (1681 covariance solutions, closed-form ones for exact delays).
const GRID_POINTS: usize = 41;

/// Number of contour levels drawn between the grid's smallest and largest value.
const LEVELS: usize = 8;

/// Groups of axles (1-based labels) sharing the same (k, c), with that point in kN/m, kN·s/m.
fn suspension_points(ctx: &Context) -> Vec<((f64, f64), String)> {
    let axles = &ctx.analysis.scenario.vehicle.axles;
    let mut groups: Vec<((f64, f64), Vec<usize>)> = Vec::new();
    for (i, a) in axles.iter().enumerate().take(AXLES) {
        let p = (
            a.suspension_stiffness_n_per_m / 1e3,
            a.suspension_damping_ns_per_m / 1e3,
        );
        match groups.iter_mut().find(|(q, _)| *q == p) {
            Some((_, members)) => members.push(i + 1),
            None => groups.push((p, vec![i + 1])),
        }
    }
    groups
        .into_iter()
        .map(|(p, m)| {
            let names: Vec<String> = m.iter().map(|i| i.to_string()).collect();
            (p, names.join(","))
        })
        .collect()
}

/// Draws the log colour bar of `[lo, hi]` with the contour `levels` on `area`.
fn colorbar(area: &Area, lo: f64, hi: f64, levels: &[f64], unit: &str) -> Result<(), ReportError> {
    let y = Axis::log(lo, hi);
    let mut chart = ChartBuilder::on(area)
        .margin_top(40)
        .margin_bottom(50)
        .margin_left(4)
        .set_label_area_size(LabelAreaPosition::Right, 62)
        .build_cartesian_2d(Axis::linear(0.0, 1.0), y.clone())?;
    chart
        .configure_mesh()
        .disable_mesh()
        .disable_x_axis()
        .y_desc(format!("mean square ({unit})"))
        .label_style((FONT, 13))
        .axis_desc_style((FONT, 14))
        .draw()?;
    let steps = 64;
    chart.draw_series((0..steps).map(|s| {
        let t0 = s as f64 / steps as f64;
        let t1 = (s + 1) as f64 / steps as f64;
        let at = |t: f64| lo * (hi / lo).powf(t);
        Rectangle::new(
            [(0.0, at(t0)), (1.0, at(t1))],
            plot::viridis((t0 + t1) / 2.0).filled(),
        )
    }))?;
    chart.draw_series(
        levels
            .iter()
            .map(|&l| PathElement::new(vec![(0.0, l), (1.0, l)], WHITE.stroke_width(1))),
    )?;
    Ok(())
}

fn contour_figure(
    ctx: &Context,
    grid: &SuspensionGrid,
    v: usize,
    info: &VariableInfo,
) -> Result<Figure, ReportError> {
    let k: Vec<f64> = grid.stiffness_n_per_m.iter().map(|x| x / 1e3).collect();
    let c: Vec<f64> = grid.damping_ns_per_m.iter().map(|x| x / 1e3).collect();
    let ms = &grid.mean_squares[v];
    let log_ms: Vec<Vec<f64>> = ms
        .iter()
        .map(|row| {
            row.iter()
                .map(|x| x.max(f64::MIN_POSITIVE).log10())
                .collect()
        })
        .collect();
    let (lo, hi) = ms
        .iter()
        .flatten()
        .fold((f64::INFINITY, 0.0f64), |(a, b), &x| (a.min(x), b.max(x)));
    let hi = if hi > lo { hi } else { lo * 1.01 };
    let (llo, lhi) = (lo.log10(), hi.log10());
    let level_logs: Vec<f64> = (1..=LEVELS)
        .map(|i| llo + (lhi - llo) * i as f64 / (LEVELS + 1) as f64)
        .collect();
    let minimum = &grid.minima[v];
    let at_minimum = (
        minimum.stiffness_n_per_m / 1e3,
        minimum.damping_ns_per_m / 1e3,
    );
    let scenario_points = suspension_points(ctx);
    let title = format!("Mean square of the {} over k and c", info.name);
    let caption = format!(
        "E[z²] of the {} with all five suspensions set to the stiffness and damping of each \
         point, with {}, on a log colour scale with {LEVELS} contour lines evenly spaced in log \
         between the grid's extremes ({} to {} {}). The red cross is the grid minimum ({} kN/m, \
         {} kN·s/m); white dots are the scenario's own suspensions (axle numbers). Read the \
         direction in which the variable improves and how flat the map is near its minimum.",
        info.name,
        ctx.inputs_phrase(),
        sci(lo, 3),
        sci(hi, 3),
        info.mean_square_unit,
        fixed(at_minimum.0, 0),
        fixed(at_minimum.1, 1),
    );
    plot::render(
        &format!("fig5-{}.svg", info.key),
        &title,
        &caption,
        (680, 540),
        |root| {
            let (upper, lower) = root.split_vertically(440);
            let (map, bar) = upper.split_horizontally(560);
            let mut chart = plot::panel(
                &map,
                &PanelSpec {
                    title: &format!("{} ({})", info.name, info.mean_square_unit),
                    x: Axis::linear(k[0], k[k.len() - 1]),
                    y: Axis::linear(c[0], c[c.len() - 1]),
                    x_label: "suspension stiffness k (kN/m)",
                    y_label: "suspension damping c (kN·s/m)",
                },
            )?;
            let cells = (0..k.len() - 1).flat_map(|i| (0..c.len() - 1).map(move |j| (i, j)));
            chart.draw_series(cells.map(|(i, j)| {
                let mean =
                    (log_ms[i][j] + log_ms[i + 1][j] + log_ms[i][j + 1] + log_ms[i + 1][j + 1])
                        / 4.0;
                let t = (mean - llo) / (lhi - llo);
                Rectangle::new(
                    [(k[i], c[j]), (k[i + 1], c[j + 1])],
                    plot::viridis(t).filled(),
                )
            }))?;
            let line = WHITE.mix(0.75).stroke_width(1);
            for &level in &level_logs {
                chart.draw_series(
                    isoline(&k, &c, &log_ms, level)
                        .into_iter()
                        .map(|[a, b]| PathElement::new(vec![a, b], line)),
                )?;
            }
            let dots: Vec<(f64, f64)> = scenario_points.iter().map(|(p, _)| *p).collect();
            plot::markers(&mut chart, &dots, WHITE.filled(), 5, None)?;
            plot::markers(&mut chart, &dots, BLACK.stroke_width(1), 5, None)?;
            let shown: Vec<((f64, f64), String)> = scenario_points
                .iter()
                .filter(|(p, _)| {
                    p.0 >= k[0] && p.0 <= k[k.len() - 1] && p.1 >= c[0] && p.1 <= c[c.len() - 1]
                })
                .cloned()
                .collect();
            for ((x, y), label) in &shown {
                plot::text(
                    &mut chart,
                    (x + 0.015 * (k[k.len() - 1] - k[0]), *y),
                    label,
                    14,
                    WHITE,
                )?;
            }
            let red = RGBColor(230, 30, 30);
            chart.draw_series(std::iter::once(Cross::new(
                at_minimum,
                7,
                red.stroke_width(3),
            )))?;
            plot::key_box(
                &lower.margin(0, 0, 60, 0),
                &[
                    (
                        Key::OpenDot(5),
                        "scenario suspensions (axle numbers)".into(),
                    ),
                    (Key::Cross(red.stroke_width(3)), "grid minimum".into()),
                ],
                2,
            )?;
            let levels: Vec<f64> = level_logs.iter().map(|l| 10f64.powf(*l)).collect();
            colorbar(&bar, lo, hi, &levels, info.mean_square_unit)
        },
    )
}

/// Section 5.
pub fn section(ctx: &Context) -> Result<Section, ReportError> {
    let vehicle = &ctx.analysis.scenario.vehicle;
    let ranges = vehicle.ranges();
    let n = GRID_POINTS;
    let k = linspace(ranges.stiffness_n_per_m[0], ranges.stiffness_n_per_m[1], n);
    let c = linspace(ranges.damping_ns_per_m[0], ranges.damping_ns_per_m[1], n);
    let grid = sweep_suspensions(&ctx.sweep_base(), &[0, 1, 2, 3, 4], &k, &c)
        .map_err(ReportError::analysis("suspension grid"))?;
    let infos = variable_infos();
    let figures = (0..PERFORMANCE_COUNT)
        .map(|v| contour_figure(ctx, &grid, v, &infos[v]))
        .collect::<Result<Vec<_>, _>>()?;
    let mut table = Table::new(
        format!(
            "Grid minimum of each variable (thesis Table 3.2 style), {n} × {n} grid, all five suspensions together, {}",
            ctx.inputs_phrase()
        ),
        &[
            "variable",
            "scenario mean square",
            "grid minimum",
            "unit",
            "k at minimum (kN/m)",
            "c at minimum (kN·s/m)",
            "scenario / minimum",
        ],
    );
    for (v, info) in infos.iter().enumerate().take(PERFORMANCE_COUNT) {
        let m = &grid.minima[v];
        let own = ctx.analysis.mean_squares[v];
        table.row(vec![
            info.name.clone(),
            sci(own, 4),
            sci(m.mean_square, 4),
            info.mean_square_unit.to_string(),
            fixed(m.stiffness_n_per_m / 1e3, 1),
            fixed(m.damping_ns_per_m / 1e3, 2),
            fixed(own / m.mean_square, 3),
        ]);
    }
    table.note = "A minimum on the edge of the grid means the variable keeps improving beyond the \
                  design range in that direction; the variables disagree on where the best \
                  suspension lies, which is the compromise of thesis Table 3.2."
        .into();
    Ok(Section {
        id: "contours".into(),
        heading: "5. Mean squares over the suspension design ranges".into(),
        intro: format!(
            "Stiffness from {} to {} kN/m and damping from {} to {} kN·s/m (the design ranges), \
             {n} × {n} points, all five suspensions set together, on the scenario's road at its \
             speed with {}.",
            fixed(ranges.stiffness_n_per_m[0] / 1e3, 0),
            fixed(ranges.stiffness_n_per_m[1] / 1e3, 0),
            fixed(ranges.damping_ns_per_m[0] / 1e3, 0),
            fixed(ranges.damping_ns_per_m[1] / 1e3, 0),
            ctx.inputs_phrase()
        ),
        figures,
        tables: vec![table],
    })
}
