//! Figure 7: the CONCAVE validation (docs/model.md §9, thesis §3.6): model PSDs of the tractor-CG
//! bounce and pitch accelerations and of the front-axle acceleration of the CONCAVE test vehicle
//! on the medium-rough road at 90 km/h, with the measured resonances and band and the thesis
//! model's peaks drawn on them; optionally a user's measured PSD curve overlaid.

use plotters::prelude::*;
use truckride::analysis::scenario::{RoadSpec, Scenario};
use truckride::analysis::{analyze, Analysis};
use truckride::model::concave::{MeasuredResponse, VALIDATION_ROAD, VALIDATION_SPEED_KMH};
use truckride::model::frequency::{psd_peaks_hz, FrequencyGrid};
use truckride::model::variables::variable_index;
use truckride::model::vehicle::Vehicle;

use crate::error::ReportError;
use crate::figures::psd_panel;
use crate::format::{fixed, hz_list};
use crate::html::Table;
use crate::measured::MeasuredCurve;
use crate::plot::{self, LegendAt};
use crate::section::{Context, Section};

/// Frequency (Hz) of the highest of `peaks` of `psd` (sampled on `freqs`) within `band`.
pub fn strongest_peak(freqs: &[f64], psd: &[f64], peaks: &[f64], band: (f64, f64)) -> Option<f64> {
    let value_at = |f: f64| {
        let i = freqs.partition_point(|&x| x < f).min(freqs.len() - 1);
        psd[i]
    };
    peaks
        .iter()
        .copied()
        .filter(|&f| f >= band.0 && f <= band.1)
        .max_by(|&a, &b| value_at(a).total_cmp(&value_at(b)))
}

/// The oscillatory mode in which coordinate `j` has the largest share: (f_n, label).
fn mode_of(a: &Analysis, j: usize) -> Option<(f64, String)> {
    a.modes
        .iter()
        .filter(|m| !m.overdamped)
        .max_by(|x, y| x.participation[j].total_cmp(&y.participation[j]))
        .map(|m| (m.natural_frequency_hz, m.label.clone()))
}

/// One panel: variable, the band of its resonance peak search, the measured and thesis marks.
struct Panel {
    key: &'static str,
    coordinate: usize,
    band: (f64, f64),
    measured_hz: Vec<f64>,
    measured_band: Option<[f64; 2]>,
    thesis_hz: f64,
    what: &'static str,
}

fn panels(m: &MeasuredResponse) -> Vec<Panel> {
    vec![
        Panel {
            key: "tractor_bounce_acc",
            coordinate: 0,
            band: (0.5, 5.0),
            measured_hz: vec![m.tractor_cab_floor_bounce_hz],
            measured_band: None,
            thesis_hz: m.thesis_model_tractor_bounce_hz,
            what: "tractor bounce resonance",
        },
        Panel {
            key: "tractor_pitch_acc",
            coordinate: 1,
            band: (0.5, 5.0),
            measured_hz: vec![m.tractor_cab_floor_pitch_hz],
            measured_band: None,
            thesis_hz: m.thesis_model_tractor_pitch_hz,
            what: "tractor pitch resonance",
        },
        Panel {
            key: "axle_1_acc",
            coordinate: 4,
            band: (5.0, 30.0),
            measured_hz: Vec::new(),
            measured_band: Some(m.front_axle_resonance_band_hz),
            thesis_hz: m.thesis_model_front_axle_hz,
            what: "front axle resonance",
        },
    ]
}

/// The CONCAVE scenario: the test vehicle, medium-rough road, 90 km/h, the report scenario's
/// input model and gravity, 0.1–30 Hz, passive.
fn validation_scenario(ctx: &Context) -> Scenario {
    Scenario {
        vehicle: Vehicle::concave(),
        speed_kmh: VALIDATION_SPEED_KMH,
        road: RoadSpec::Preset(VALIDATION_ROAD.into()),
        inputs: ctx.analysis.scenario.inputs,
        frequency: FrequencyGrid::default(),
        gravity_m_per_s2: ctx.analysis.scenario.gravity_m_per_s2,
        control: None,
        design: None,
    }
}

/// Section 7.
pub fn section(ctx: &Context) -> Result<Section, ReportError> {
    let scenario = validation_scenario(ctx);
    let marks = scenario
        .vehicle
        .measured
        .clone()
        .ok_or_else(|| ReportError::Render("the CONCAVE preset has no measured data".into()))?;
    let a = analyze(&scenario).map_err(ReportError::analysis("CONCAVE validation"))?;
    let infos = a.variable_infos();
    let panels = panels(&marks);
    let index = |key: &str| variable_index(a.axles(), key).expect("validation variables exist");
    let mut vars: Vec<usize> = panels.iter().map(|p| index(p.key)).collect();
    let user: Option<&MeasuredCurve> = ctx.measured;
    if let Some(u) = user {
        if !vars.contains(&u.variable) {
            vars.push(u.variable);
        }
    }
    let freqs = &a.frequency_hz;
    let red = RGBColor(214, 39, 40);
    let purple = RGBColor(148, 103, 189);
    let grey = RGBColor(150, 150, 150);
    let user_note = match user {
        Some(u) => format!(
            " The orange curve is the measured PSD of {} given with --measured ({} points).",
            u.key,
            u.frequency_hz.len()
        ),
        None => " A measured PSD curve can be overlaid with --measured FILE.csv.".into(),
    };
    let caption = format!(
        "Model PSDs (blue) of the CONCAVE test vehicle on the medium-rough road at 90 km/h with \
         {} inputs. Red: the road test's resonances (tractor cab-floor bounce {} Hz and pitch {} \
         Hz; front-axle band {}–{} Hz); grey: further measured cab-floor peaks ({} Hz, frame \
         bending and axles, which a rigid-body model cannot show); purple: the thesis model's \
         peaks. The measurements were taken on the cab floor, the model's accelerations are at \
         the tractor's centre of gravity, so read the frequencies, not the levels.{user_note}",
        scenario.inputs.label(),
        marks.tractor_cab_floor_bounce_hz,
        marks.tractor_cab_floor_pitch_hz,
        marks.front_axle_resonance_band_hz[0],
        marks.front_axle_resonance_band_hz[1],
        hz_list(&marks.other_cab_floor_peaks_hz),
    );
    let figure = plot::render(
        "fig7-concave.svg",
        "CONCAVE validation: model against road-test resonances, medium-rough road, 90 km/h",
        &caption,
        (1100, 40 + 340 * vars.len().div_ceil(2) as u32),
        |root| {
            for (area, &v) in plot::grid(root, vars.len(), 2).iter().zip(&vars) {
                let info = &infos[v];
                let own = user.filter(|u| u.variable == v);
                let mut chart = psd_panel(
                    area,
                    info,
                    freqs,
                    std::iter::once(a.psd[v].as_slice()).chain(own.map(|u| u.psd.as_slice())),
                )?;
                if let Some(p) = panels.iter().find(|p| p.key == info.key) {
                    if let Some([lo, hi]) = p.measured_band {
                        plot::vband(&mut chart, lo, hi, red, "measured resonance band")?;
                    }
                    if !p.measured_hz.is_empty() {
                        plot::vlines(
                            &mut chart,
                            &p.measured_hz,
                            red.stroke_width(2),
                            Some("measured resonance"),
                        )?;
                    }
                    if p.coordinate < 2 {
                        plot::vlines(
                            &mut chart,
                            &marks.other_cab_floor_peaks_hz,
                            grey.stroke_width(1),
                            Some("other measured cab-floor peaks"),
                        )?;
                    }
                    plot::vlines(
                        &mut chart,
                        &[p.thesis_hz],
                        purple.stroke_width(2),
                        Some("thesis model peak"),
                    )?;
                }
                plot::line(
                    &mut chart,
                    &plot::xy(freqs, &a.psd[v]),
                    plot::color(0).stroke_width(2),
                    Some("this model"),
                )?;
                if let Some(u) = own {
                    plot::line(
                        &mut chart,
                        &plot::xy(&u.frequency_hz, &u.psd),
                        plot::color(1).stroke_width(2),
                        Some("measured (--measured file)"),
                    )?;
                }
                plot::legend(&mut chart, LegendAt::LowerRight)?;
            }
            Ok(())
        },
    )?;
    let mut table = Table::new(
        "CONCAVE: model against measured resonances (Hz)",
        &[
            "resonance",
            "measured (road test)",
            "thesis model",
            "this model: PSD peak",
            "this model: natural frequency (mode)",
        ],
    );
    for p in &panels {
        let v = index(p.key);
        let measured = match p.measured_band {
            Some([lo, hi]) => format!("{}–{}", fixed(lo, 1), fixed(hi, 1)),
            None => hz_list(&p.measured_hz),
        };
        let peak = strongest_peak(freqs, &a.psd[v], &a.psd_peaks_hz[v], p.band)
            .map(|f| fixed(f, 2))
            .unwrap_or_else(|| "no peak".into());
        let mode = mode_of(&a, p.coordinate)
            .map(|(f, label)| format!("{} ({label})", fixed(f, 2)))
            .unwrap_or_else(|| "—".into());
        table.row(vec![
            p.what.into(),
            measured,
            fixed(p.thesis_hz, 1),
            peak,
            mode,
        ]);
    }
    table.note = format!(
        "PSD peak: the highest peak of the model's PSD between {} and {} Hz (body) or {} and {} Hz \
         (axle). Natural frequency: the oscillatory mode in which that coordinate has the largest \
         kinetic-energy share.",
        panels[0].band.0, panels[0].band.1, panels[2].band.0, panels[2].band.1
    );
    let mut tables = vec![table];
    if let Some(u) = user {
        let mut t = Table::new(
            "Measured curve given with --measured",
            &[
                "variable",
                "points",
                "frequency range (Hz)",
                "measured PSD peaks (Hz)",
                "model PSD peaks (Hz)",
            ],
        );
        t.row(vec![
            format!("{} ({})", infos[u.variable].name, u.unit),
            format!("{}", u.frequency_hz.len()),
            format!(
                "{} to {}",
                fixed(u.frequency_hz[0], 3),
                fixed(u.frequency_hz[u.frequency_hz.len() - 1], 3)
            ),
            hz_list(&psd_peaks_hz(&u.frequency_hz, &u.psd)),
            hz_list(&a.psd_peaks_hz[u.variable]),
        ]);
        tables.push(t);
    }
    Ok(Section {
        id: "concave".into(),
        heading: "7. CONCAVE validation".into(),
        intro: "The thesis validated its model against road tests of a three-axle tractor with a \
                tandem box semitrailer (CONCAVE, Quebec and Ontario highways, 90 km/h). Only the \
                resonance frequencies read off the published figures survive; they are drawn on \
                the model's PSDs."
            .into(),
        figures: vec![figure],
        tables,
    })
}
