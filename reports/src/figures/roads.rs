//! Figure 1: the road elevation PSDs of the three preset roads (thesis Fig. 2.2–2.3), in
//! temporal frequency at the scenario's speed, Φ(f) = 2π Φ(ω = 2πf) with
//! Φ(ω) = (2αvσ²/π)/(α²v² + ω²), and in wavenumber, Φ(Ω) = (2ασ²/π)/(α² + Ω²).

use plotters::prelude::*;
use truckride::analysis::studies::roads::{road_spectra, WAVENUMBER_RANGE_RAD_PER_M};

use crate::error::ReportError;
use crate::format::{fixed, sci};
use crate::html::Table;
use crate::plot::{self, Axis, LegendAt, PanelSpec};
use crate::section::{Context, Section};

/// Section 1.
pub fn section(ctx: &Context) -> Result<Section, ReportError> {
    let kmh = ctx.speed_kmh();
    let spectra = road_spectra(ctx.analysis);
    let temporal: Vec<Vec<(f64, f64)>> = spectra
        .roads
        .iter()
        .map(|r| plot::xy(&spectra.frequency_hz, &r.temporal_psd_m2_per_hz))
        .collect();
    let spatial: Vec<Vec<(f64, f64)>> = spectra
        .roads
        .iter()
        .map(|r| {
            plot::xy(
                &spectra.wavenumber_rad_per_m,
                &r.spatial_psd_m2_per_rad_per_m,
            )
        })
        .collect();
    let title = format!("Road elevation PSDs (thesis Fig. 2.2–2.3), {kmh} km/h");
    let caption = format!(
        "Left: single-sided PSD of the road elevation seen by the front wheel at {kmh} km/h, per Hz. \
         Right: the same roads in wavenumber, independent of speed. Each spectrum is flat below its \
         corner (αv/2π in time, α in space) and falls as 1/f² above it; rougher roads lie higher \
         everywhere. The response PSDs of section 2 are these inputs filtered by the vehicle."
    );
    let temporal_title = format!("Temporal PSD at {kmh} km/h");
    let panels = [
        PanelSpec {
            title: &temporal_title,
            x: plot::frequency_axis(&ctx.analysis.frequency_hz),
            y: Axis::log_covering(temporal.iter().flatten().map(|p| p.1), 8.0),
            x_label: "frequency f (Hz)",
            y_label: "elevation PSD (m²/Hz)",
        },
        PanelSpec {
            title: "Spatial PSD",
            x: Axis::log(WAVENUMBER_RANGE_RAD_PER_M[0], WAVENUMBER_RANGE_RAD_PER_M[1]),
            y: Axis::log_covering(spatial.iter().flatten().map(|p| p.1), 8.0),
            x_label: "wavenumber Ω (rad/m)",
            y_label: "elevation PSD (m²/(rad/m))",
        },
    ];
    let figure = plot::render("fig1-road-psd.svg", &title, &caption, (1100, 460), |root| {
        let areas = plot::grid(root, 2, 2);
        for ((area, spec), data) in areas.iter().zip(&panels).zip([&temporal, &spatial]) {
            let mut chart = plot::panel(area, spec)?;
            for (i, (road, series)) in spectra.roads.iter().zip(data).enumerate() {
                plot::line(
                    &mut chart,
                    series,
                    plot::color(i).stroke_width(2),
                    Some(&road.case.label),
                )?;
            }
            plot::legend(&mut chart, LegendAt::LowerLeft)?;
        }
        Ok(())
    })?;
    let mut table = Table::new(
        format!("Road parameters (thesis Table 2.3) and their inputs at {kmh} km/h"),
        &[
            "road",
            "α (1/m)",
            "σ (m)",
            "white-noise intensity 2αvσ² (m²/s)",
            "corner frequency αv/2π (Hz)",
        ],
    );
    for r in &spectra.roads {
        let case = &r.case;
        let described = match case.description {
            Some(description) => format!("{} ({description})", case.label),
            None => case.label.clone(),
        };
        table.row(vec![
            described,
            fixed(case.road.alpha_per_m, 2),
            sci(case.road.sigma_m, 3),
            sci(r.noise_intensity_m2_per_s, 3),
            fixed(r.corner_frequency_hz, 3),
        ]);
    }
    Ok(Section {
        id: "roads".into(),
        heading: "1. Road elevation PSDs".into(),
        intro: "The random road of docs/model.md §3: a first-order spectrum with roughness α and RMS \
                elevation σ. Every later wheel sees the front wheel's profile delayed by its distance \
                over the speed."
            .into(),
        figures: vec![figure],
        tables: vec![table],
    })
}
