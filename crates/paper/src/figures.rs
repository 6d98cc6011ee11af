//! The report's figures, one builder per paper figure, drawn with the
//! crate's plot types ([`LineChart`], [`Heatmap`]) and [`BarChart`], each
//! saved as PNG + SVG with a caption saying what the paper shows and what we get.

use super::analyse::{PaperAnalysis, sensor_microstrain};
use super::bar_chart::BarChart;
use super::cases::{DEEP_CRACK_MM, SENSOR_TOOTH, SHALLOW_CRACK_MM};
use super::content::{ReportFigure, ReportSection, significant};
use super::error::ReproduceError;
use super::signals::{BandEnvelopeSpectrum, PaperKurtogram};
use super::simulate::{Simulations, StrainCase};
use epicyclic_report::OutputDir;
use epicyclic_report::plot::Figure;
use epicyclic_report::plot::{
    Heatmap, HighlightedCells, LineChart, Series, VerticalMarker, save_figure,
};
use epicyclic_signal::kurtogram::RowKind;
use epicyclic_stiffness::TrainStiffness;

const CASE_LABELS: [&str; 3] = ["normal", "shallow crack", "deep crack"];

fn depth_labels() -> [String; 3] {
    [
        "normal".to_string(),
        format!("shallow crack {SHALLOW_CRACK_MM} mm"),
        format!("deep crack {DEEP_CRACK_MM} mm"),
    ]
}

/// The samples of (x, y) with x in [from, to], as a series.
fn windowed(label: &str, x: &[f64], y: &[f64], from: f64, to: f64, scale: f64) -> Series {
    let (xs, ys) = x
        .iter()
        .zip(y)
        .filter(|(t, _)| **t >= from && **t <= to)
        .map(|(t, v)| (*t, v * scale))
        .unzip();
    Series {
        label: label.to_string(),
        x: xs,
        y: ys,
    }
}

fn marker(x: f64, label: String) -> VerticalMarker {
    VerticalMarker { x, label }
}

/// Index of the largest |a − b|.
fn largest_difference(a: &[f64], b: &[f64]) -> usize {
    a.iter()
        .zip(b)
        .map(|(x, y)| (x - y).abs())
        .enumerate()
        .fold((0, f64::NEG_INFINITY), |best, (k, d)| {
            if d > best.1 { (k, d) } else { best }
        })
        .0
}

struct Saver<'a> {
    dir: &'a OutputDir,
}

impl Saver<'_> {
    fn save<F: Figure>(
        &self,
        stem: &str,
        figure: &F,
        caption: String,
    ) -> Result<ReportFigure, ReproduceError> {
        save_figure(self.dir, stem, figure)?;
        Ok(ReportFigure {
            stem: stem.to_string(),
            caption,
        })
    }
}

fn stiffness_times(table: &TrainStiffness) -> Vec<f64> {
    (0..table.sample_count())
        .map(|k| table.time_at(k))
        .collect()
}

/// Healthy sun–planet and ring–planet stiffness of planet 1 over three mesh
/// periods (Figs. 4, 5), and the cracked meshes around the largest drop (Fig. 7).
fn stiffness_section(s: &Saver, sims: &Simulations) -> Result<ReportSection, ReproduceError> {
    let mesh_period = 1.0 / sims.frequencies.mesh;
    let healthy = &sims.sun_stiffness[0].healthy;
    let t = stiffness_times(healthy);
    let from = t.first().copied().unwrap_or(0.0);
    let to = from + 3.0 * mesh_period;
    let scale = 1e-8;
    let sun_summary = &sims.sun_stiffness[0].summary.sun_planet;
    let ring_summary = &sims.sun_stiffness[0].summary.ring_planet;
    let chart = |title: &str, row: &[f64]| LineChart {
        title: title.to_string(),
        x_label: "time (s)".into(),
        y_label: "mesh stiffness (10⁸ N/m)".into(),
        series: vec![windowed("planet 1", &t, row, from, to, scale)],
        ..LineChart::default()
    };
    let mut figures = vec![
        s.save(
            "fig04_sun_planet_stiffness",
            &chart("Sun–planet mesh stiffness, normal", &healthy.sun_planet_n_per_m[0]),
            format!(
                "Paper Fig. 4 (ANSYS contact model): stiffness alternating between double and single tooth contact, dropping sharply in single contact. \
                 Ours (potential-energy method): {} N/m in single contact, {} N/m in double contact, mean {} N/m, contact ratio {}.",
                significant(sun_summary.single_contact_mean_n_per_m, 3),
                significant(sun_summary.double_contact_mean_n_per_m, 3),
                significant(sun_summary.mean_n_per_m, 3),
                significant(sun_summary.contact_ratio, 4)
            ),
        )?,
        s.save(
            "fig05_ring_planet_stiffness",
            &chart("Ring–planet mesh stiffness, normal", &healthy.ring_planet_n_per_m[0]),
            format!(
                "Paper Fig. 5: the same alternation for the internal mesh. Ours: {} N/m single, {} N/m double, mean {} N/m, contact ratio {}.",
                significant(ring_summary.single_contact_mean_n_per_m, 3),
                significant(ring_summary.double_contact_mean_n_per_m, 3),
                significant(ring_summary.mean_n_per_m, 3),
                significant(ring_summary.contact_ratio, 4)
            ),
        )?,
    ];
    for (gear, runs, sun_mesh) in [
        ("sun", &sims.sun_stiffness, true),
        ("ring", &sims.ring_stiffness, false),
    ] {
        let rows = |table: &TrainStiffness| {
            if sun_mesh {
                table.sun_planet_n_per_m.clone()
            } else {
                table.ring_planet_n_per_m.clone()
            }
        };
        let healthy_rows = rows(&runs[1].healthy);
        let cracked: Vec<Vec<Vec<f64>>> = runs
            .iter()
            .map(|r| rows(r.cracked.as_ref().unwrap_or(&r.healthy)))
            .collect();
        let t = stiffness_times(&runs[1].healthy);
        let drops_at: Vec<(usize, usize, f64)> = (0..healthy_rows.len())
            .map(|p| {
                let k = largest_difference(&healthy_rows[p], &cracked[1][p]);
                (p, k, healthy_rows[p][k] - cracked[1][p][k])
            })
            .collect();
        // Every planet meets the cracked tooth alike: the first planet whose
        // drop equals the largest up to round-off, so that the choice does
        // not depend on the last digit.
        let top = drops_at
            .iter()
            .map(|d| d.2)
            .fold(f64::NEG_INFINITY, f64::max);
        let (planet, sample) = drops_at
            .iter()
            .find(|d| d.2 >= top - 1e-9 * top.abs())
            .map_or((0, 0), |d| (d.0, d.1));
        let centre = t.get(sample).copied().unwrap_or(0.0);
        let (from, to) = (centre - 2.5 * mesh_period, centre + 2.5 * mesh_period);
        let labels = depth_labels();
        let series = vec![
            windowed(&labels[0], &t, &healthy_rows[planet], from, to, scale),
            windowed(&labels[1], &t, &cracked[0][planet], from, to, scale),
            windowed(&labels[2], &t, &cracked[1][planet], from, to, scale),
        ];
        let drops: Vec<String> = runs
            .iter()
            .map(|r| {
                r.summary.crack.as_ref().map_or("0".to_string(), |c| {
                    significant(c.max_stiffness_drop_percent, 3)
                })
            })
            .collect();
        let mesh = if sun_mesh {
            "sun–planet"
        } else {
            "ring–planet"
        };
        figures.push(s.save(
            &format!("fig07_{gear}_crack_stiffness"),
            &LineChart {
                title: format!("{mesh} mesh stiffness of planet {}, {gear} tooth crack", planet + 1),
                x_label: "time (s)".into(),
                y_label: "mesh stiffness (10⁸ N/m)".into(),
                series,
                reference_series: Some(0),
                ..LineChart::default()
            },
            format!(
                "Paper Fig. 7: the stiffness falls while the cracked tooth is in mesh, more for a deeper crack. \
                 Ours ({gear} crack at 45°): largest drop {} % (shallow, {SHALLOW_CRACK_MM} mm) and {} % (deep, {DEEP_CRACK_MM} mm).",
                drops[0], drops[1]
            ),
        )?);
    }
    Ok(ReportSection {
        heading: "Mesh stiffness, normal and cracked".into(),
        paper_figures: "Figs. 4, 5, 7".into(),
        figures,
    })
}

/// Sun–planet mesh force of planet 1, normal / shallow / deep (Fig. 8), and its spectra (Fig. 9).
fn force_section(
    s: &Saver,
    sims: &Simulations,
    analysis: &PaperAnalysis,
) -> Result<ReportSection, ReproduceError> {
    let d = &sims.dynamics;
    let f = &sims.frequencies;
    let f_gs = f.sun_fault_per_planet;
    let t = &d.responses[0].time_s;
    let forces: Vec<Vec<f64>> = d
        .responses
        .iter()
        .map(|r| r.mesh_force_history(0))
        .collect();
    let start = t.first().copied().unwrap_or(0.0);
    let labels = depth_labels();
    let series_in = |from: f64, to: f64| {
        forces
            .iter()
            .zip(&labels)
            .map(|(y, label)| windowed(label, t, y, from, to, 1.0))
            .collect::<Vec<_>>()
    };
    let m = &analysis.measurements;
    let cases = &d.summary.cases;
    let to = (start + 3.0 / f_gs).min(t.last().copied().unwrap_or(start));
    let change = |c: usize| {
        let difference: Vec<f64> = forces[c]
            .iter()
            .zip(&forces[0])
            .map(|(a, b)| a - b)
            .collect();
        windowed(
            &format!("{} − normal", labels[c]),
            t,
            &difference,
            start,
            to,
            1.0,
        )
    };
    let mut figures = vec![s.save(
        "fig08_mesh_force",
        &LineChart {
            title: "Change of the sun–planet mesh force of planet 1 by the crack".into(),
            x_label: "time (s)".into(),
            y_label: "mesh force change (N)".into(),
            series: vec![change(1), change(2)],
            ..LineChart::default()
        },
        format!(
            "Paper Fig. 8: the force fluctuates about 2145 N with period 0.00457 s and amplitude 25 N; a sun crack adds a dip every T_g = 0.128 s, deeper for a deeper crack, with the mean unchanged (2145.61 N). \
             Ours (the cracked force minus the normal one, three fault cycles): mean {} N normal and {} N deep crack, half peak-to-peak {} N, mesh period {} s, dips every {} s.",
            significant(m.mean_force_healthy_n, 5),
            significant(m.mean_force_deep_n, 5),
            significant(m.force_amplitude_healthy_n, 3),
            significant(m.mesh_period_s, 3),
            significant(m.fault_cycle_s, 3)
        ),
    )?];
    let worst = largest_difference(&forces[2], &forces[0]);
    let centre = t.get(worst).copied().unwrap_or(start);
    let mesh_period = 1.0 / f.mesh;
    figures.push(s.save(
        "fig08_mesh_force_zoom",
        &LineChart {
            title: "Sun–planet mesh force as the cracked tooth meshes (12 mesh periods)".into(),
            x_label: "time (s)".into(),
            y_label: "mesh force (N)".into(),
            series: series_in(centre - 6.0 * mesh_period, centre + 6.0 * mesh_period),
            reference_series: Some(0),
            ..LineChart::default()
        },
        format!(
            "Paper Fig. 8b/c: an instantaneous decrease while the cracked tooth meshes. Ours: largest departure from the normal force {} N at t = {} s.",
            significant((forces[2][worst] - forces[0][worst]).abs(), 3),
            significant(centre, 4)
        ),
    )?);
    let spectrum_series = |range: f64| {
        analysis
            .force_spectra
            .iter()
            .zip(&labels)
            .map(|(sp, label)| windowed(label, &sp.frequencies_hz, &sp.values, 0.0, range, 1.0))
            .collect::<Vec<_>>()
    };
    figures.push(s.save(
        "fig09a_mesh_force_spectrum",
        &LineChart {
            title: "Sun–planet mesh force spectrum, planet 1".into(),
            x_label: "frequency (Hz)".into(),
            y_label: "amplitude (N)".into(),
            series: spectrum_series(4.5 * f.mesh),
            reference_series: Some(0),
            markers: (1..=4).map(|k| marker(k as f64 * f.mesh, format!("{k} f_m"))).collect(),
            x_range: Some((0.0, 4.5 * f.mesh)),
            ..LineChart::default()
        },
        format!(
            "Paper Fig. 9a: the normal force's spectrum is made of the mesh frequency and its harmonics. Ours: f_m = {} Hz; strongest normal line {} Hz.",
            significant(f.mesh, 5),
            cases[0]
                .dominant_lines
                .first()
                .map_or("none".to_string(), |l| significant(l.frequency_hz, 5))
        ),
    )?);
    figures.push(s.save(
        "fig09b_mesh_force_fault_lines",
        &LineChart {
            title: "Mesh force spectrum below 5 f_gs".into(),
            x_label: "frequency (Hz)".into(),
            y_label: "amplitude (N)".into(),
            series: spectrum_series(5.0 * f_gs),
            reference_series: Some(0),
            markers: (1..=4)
                .map(|k| marker(k as f64 * f_gs, if k == 1 { "f_gs".into() } else { format!("{k}f_gs") }))
                .collect(),
            x_range: Some((0.0, 5.0 * f_gs)),
            ..LineChart::default()
        },
        format!(
            "Paper Fig. 9b: a sun crack brings f_gs = 7.81 Hz, 2 f_gs and 3 f_gs (4 f_gs small), growing with depth. \
             Ours: lines at {} Hz; f_gs amplitude {} N normal, {} N shallow, {} N deep.",
            m.fault_lines_hz.map(|x| significant(x, 4)).join(", "),
            significant(m.fault_line_amplitude_n[0], 3),
            significant(m.fault_line_amplitude_n[1], 3),
            significant(m.fault_line_amplitude_n[2], 3)
        ),
    )?);
    Ok(ReportSection {
        heading: "Dynamic mesh force and its spectrum".into(),
        paper_figures: "Figs. 8, 9".into(),
        figures,
    })
}

fn strain_chart(
    title: &str,
    cases: &[(&str, &StrainCase)],
    from: f64,
    to: f64,
) -> Result<LineChart, ReproduceError> {
    let series = cases
        .iter()
        .map(|(label, case)| {
            Ok(windowed(
                label,
                &case.strain.time_s,
                &sensor_microstrain(case)?,
                from,
                to,
                1.0,
            ))
        })
        .collect::<Result<Vec<_>, ReproduceError>>()?;
    Ok(LineChart {
        title: title.to_string(),
        x_label: "time (s)".into(),
        y_label: "root strain (µε)".into(),
        reference_series: Some(0),
        series,
        ..LineChart::default()
    })
}

/// The change of the sensor strain by each crack: per (label, time,
/// strain) case, its strain minus the `normal` one (the companion of Fig. 14).
fn strain_change_chart(normal: &[f64], cases: Vec<(String, Vec<f64>, Vec<f64>)>) -> LineChart {
    LineChart {
        title: format!("Change of the root strain at ring tooth {SENSOR_TOOTH} by the sun crack"),
        x_label: "time (s)".into(),
        y_label: "strain change (µε)".into(),
        series: cases
            .into_iter()
            .map(|(label, time, strain)| Series {
                label: format!("{label} − normal"),
                x: time,
                y: strain.iter().zip(normal).map(|(a, b)| a - b).collect(),
            })
            .collect(),
        ..LineChart::default()
    }
}

/// Strain of the studied teeth at the instant the crack changes it most.
fn teeth_chart(title: &str, cases: [&StrainCase; 3]) -> (LineChart, f64) {
    let [healthy, _, deep] = cases;
    let gauges = healthy.strain.strain.len();
    let samples = healthy.strain.time_s.len();
    let mut best = (0, f64::NEG_INFINITY);
    for k in 0..samples {
        for g in 0..gauges {
            let d = (deep.strain.strain[g].get(k).copied().unwrap_or(0.0)
                - healthy.strain.strain[g][k])
                .abs();
            if d > best.1 {
                best = (k, d);
            }
        }
    }
    let k = best.0;
    let labels = depth_labels();
    let series = cases
        .iter()
        .zip(&labels)
        .map(|(case, label)| Series {
            label: label.clone(),
            x: case.strain.gauge_teeth.iter().map(|&t| t as f64).collect(),
            y: case
                .strain
                .strain
                .iter()
                .map(|row| row.get(k).copied().unwrap_or(f64::NAN) * 1e6)
                .collect(),
        })
        .collect();
    let time = healthy.strain.time_s.get(k).copied().unwrap_or(0.0);
    (
        LineChart {
            title: format!("{title} at t = {time:.4} s"),
            x_label: "ring tooth".into(),
            y_label: "root strain (µε)".into(),
            series,
            reference_series: Some(0),
            ..LineChart::default()
        },
        time,
    )
}

fn peak(x: &[f64]) -> f64 {
    x.iter().copied().fold(f64::NEG_INFINITY, f64::max)
}

fn trough(x: &[f64]) -> f64 {
    x.iter().copied().fold(f64::INFINITY, f64::min)
}

/// Experimental-condition strain (Fig. 12).
fn experiment_section(
    s: &Saver,
    sims: &Simulations,
    analysis: &PaperAnalysis,
) -> Result<ReportSection, ReproduceError> {
    let case = &sims.experiment;
    let e = sensor_microstrain(case)?;
    let t = &case.strain.time_s;
    let (from, to) = (
        t.first().copied().unwrap_or(0.0),
        t.last().copied().unwrap_or(0.0),
    );
    let level = |label: &str, v: f64| Series {
        label: label.to_string(),
        x: vec![from, to],
        y: vec![v, v],
    };
    let chart = LineChart {
        title: format!("Root strain at ring tooth {SENSOR_TOOTH}, 52.2 r/min, 59 N·m"),
        x_label: "time (s)".into(),
        y_label: "root strain (µε)".into(),
        series: vec![
            windowed("simulated (ours)", t, &e, from, to, 1.0),
            level("paper: simulated maximum 29 µε", 29.0),
            level("paper: measured maximum 26 µε", 26.0),
        ],
        ..LineChart::default()
    };
    let m = &analysis.measurements;
    let figure = s.save(
        "fig12_experiment_strain",
        &chart,
        format!(
            "Paper Fig. 12: as a planet passes the sensor the root is first compressed, then stretched; largest tensile strain 29 µε simulated, 26 µε measured (10.3 %), near zero away from the mesh. \
             Ours at tooth {SENSOR_TOOTH}: largest tensile {} µε, largest compressive {} µε over one planet pass ({} s); the largest tensile strain over teeth 1–25 is {} µε, at tooth {}.",
            significant(m.experiment_max_tensile_microstrain, 3),
            significant(trough(&e), 3),
            significant(case.strain.planet_pass_period_s, 4),
            significant(m.experiment_max_tensile_studied_teeth_microstrain, 3),
            m.experiment_max_tensile_tooth
        ),
    )?;
    Ok(ReportSection {
        heading: "Strain at the experimental condition".into(),
        paper_figures: "Fig. 12".into(),
        figures: vec![figure],
    })
}

/// Root strain, normal against sun crack (Figs. 14, 16) and ring crack (Figs. 19, 22).
fn strain_sections(
    s: &Saver,
    sims: &Simulations,
    analysis: &PaperAnalysis,
) -> Result<[ReportSection; 2], ReproduceError> {
    let [healthy, sun_shallow, sun_deep, ring_shallow, ring_deep] = sims.strain.as_slice() else {
        return Err(ReproduceError::Record {
            what: "root strain cases".into(),
            problem: format!("{} cases, expected 5", sims.strain.len()),
        });
    };
    let t = &healthy.strain.time_s;
    let (from, to) = (
        t.first().copied().unwrap_or(0.0),
        t.last().copied().unwrap_or(0.0),
    );
    let m = &analysis.measurements;
    let labels = depth_labels();
    let sun_chart = strain_chart(
        &format!("Root strain at ring tooth {SENSOR_TOOTH}, sun tooth crack"),
        &[(&labels[0], healthy), (&labels[2], sun_deep)],
        from,
        to,
    )?;
    let e0 = sensor_microstrain(healthy)?;
    let e_sun = sensor_microstrain(sun_deep)?;
    let fig14 = s.save(
        "fig14_root_strain_sun_crack",
        &sun_chart,
        format!(
            "Paper Fig. 14: one compression–tension pulse per planet pass (T_r = 0.1142 s); with the sun crack the tensile strain weakens when the cracked tooth meshes near the sensor. \
             Ours: T_r = {} s; largest tensile strain {} µε normal, {} µε deep crack; in the planet pass where the crack weakens it most, the tensile peak is {} of normal.",
            significant(m.planet_pass_period_s, 4),
            significant(peak(&e0), 4),
            significant(peak(&e_sun), 4),
            significant(m.sun_crack_tensile_ratio, 4)
        ),
    )?;
    let changes = [sun_shallow, sun_deep]
        .iter()
        .zip(&labels[1..])
        .map(|(case, label)| {
            Ok((
                label.clone(),
                case.strain.time_s.clone(),
                sensor_microstrain(case)?,
            ))
        })
        .collect::<Result<Vec<_>, ReproduceError>>()?;
    let fig14b = s.save(
        "fig14_root_strain_change_sun_crack",
        &strain_change_chart(&e0, changes),
        "Paper Figs. 14–15: the crack shows in the root strain only while the cracked sun tooth meshes with the planet passing the sensor. Ours: the cracked strain minus the normal one at the sensor.".to_string(),
    )?;
    let (chart16, t16) = teeth_chart(
        "Root strain of ring teeth 1–25, sun crack",
        [healthy, sun_shallow, sun_deep],
    );
    let fig16 = s.save(
        "fig16_teeth_strain_sun_crack",
        &chart16,
        format!(
            "Paper Fig. 16: strain along teeth 1–25 as the planet meshes the cracked sun tooth; the teeth in mesh are compressed less and stretched less, the span between supports stays near zero. \
             Ours: the instant of the largest change by the deep crack, t = {} s.",
            significant(t16, 4)
        ),
    )?;
    let pass = healthy.strain.planet_pass_period_s;
    let ring_chart = strain_chart(
        &format!("Root strain at ring tooth {SENSOR_TOOTH}, ring tooth crack at that root"),
        &[
            (&labels[0], healthy),
            (&labels[1], ring_shallow),
            (&labels[2], ring_deep),
        ],
        from,
        from + 2.0 * pass,
    )?;
    let fig19 = s.save(
        "fig19_root_strain_ring_crack",
        &ring_chart,
        format!(
            "Paper Fig. 19: at the cracked root the tension–compression amplitude falls. Ours (two planet passes): peak-to-peak {} µε normal, {} µε shallow, {} µε deep; RMS {} / {} / {} µε.",
            significant(peak(&e0) - trough(&e0), 4),
            significant(sensor_microstrain(ring_shallow).map(|e| peak(&e) - trough(&e))?, 4),
            significant(sensor_microstrain(ring_deep).map(|e| peak(&e) - trough(&e))?, 4),
            significant(m.rms_microstrain[0], 4),
            significant(m.rms_microstrain[1], 4),
            significant(m.rms_microstrain[2], 4)
        ),
    )?;
    let (chart22, t22) = teeth_chart(
        "Root strain of ring teeth 1–25, ring crack",
        [healthy, ring_shallow, ring_deep],
    );
    let fig22 = s.save(
        "fig22_teeth_strain_ring_crack",
        &chart22,
        format!(
            "Paper Fig. 22: along teeth 1–25 the cracked root's tension and compression are lower in every meshing state. Ours: the instant of the largest change by the deep crack, t = {} s.",
            significant(t22, 4)
        ),
    )?;
    Ok([
        ReportSection {
            heading: "Root strain, normal and sun tooth crack".into(),
            paper_figures: "Figs. 14, 16".into(),
            figures: vec![fig14, fig14b, fig16],
        },
        ReportSection {
            heading: "Root strain, ring tooth crack".into(),
            paper_figures: "Figs. 19, 22".into(),
            figures: vec![fig19, fig22],
        },
    ])
}

fn level_label(level: f64) -> String {
    if level.fract() == 0.0 {
        format!("{level:.0}")
    } else {
        format!("{level:.1}")
    }
}

fn kurtogram_heatmap(analysis: &PaperKurtogram) -> Heatmap {
    let k = &analysis.kurtogram;
    let optimum = k.optimum;
    let width = k.columns() / RowKind::of_row(optimum.band.row).band_count();
    Heatmap {
        title: format!(
            "Fast kurtogram of the sun-crack strain: Kmax {:.2}, fc {:.0} Hz, bw {:.0} Hz",
            optimum.kmax, optimum.band.center_frequency_hz, optimum.band.bandwidth_hz
        ),
        x_label: "frequency (Hz)".into(),
        y_label: "level k".into(),
        value_label: "spectral kurtosis".into(),
        x_range: (0.0, 0.5 * k.sampling_rate_hz),
        row_labels: k.levels.iter().map(|&l| level_label(l)).collect(),
        columns: k.columns(),
        values: k.matrix.clone(),
        highlight: Some(HighlightedCells {
            row: optimum.band.row,
            first_column: optimum.column,
            end_column: optimum.column + width,
            label: "Kmax".into(),
        }),
    }
}

fn envelope_chart(title: &str, envelope: &BandEnvelopeSpectrum, sims: &Simulations) -> LineChart {
    let f = &sims.frequencies;
    let f_gs = f.sun_fault_per_planet;
    let range = 5.0 * f_gs;
    let markers: Vec<VerticalMarker> = (1..=4)
        .map(|k| {
            let label = if k == 1 {
                "f_gs".to_string()
            } else {
                format!("{k}f_gs")
            };
            marker(k as f64 * f_gs, label)
        })
        .collect();
    let floor_db = -100.0;
    LineChart {
        title: format!(
            "{title} (band {:.0} ± {:.0} Hz)",
            envelope.band.center_frequency_hz,
            0.5 * envelope.band.bandwidth_hz
        ),
        x_label: "frequency (Hz)".into(),
        y_label: "squared-envelope spectrum (dB re strongest line)".into(),
        series: vec![windowed(
            "",
            &envelope.frequencies_hz,
            &envelope.relative_db(floor_db),
            0.0,
            range,
            1.0,
        )],
        markers,
        x_range: Some((0.0, range)),
        y_range: Some((floor_db, 5.0)),
        ..LineChart::default()
    }
}

/// Kurtogram (Fig. 24) and envelope spectra (Fig. 25).
fn kurtogram_section(
    s: &Saver,
    sims: &Simulations,
    analysis: &PaperAnalysis,
) -> Result<[ReportSection; 2], ReproduceError> {
    let m = &analysis.measurements;
    let fig24 = s.save(
        "fig24_kurtogram",
        &kurtogram_heatmap(&analysis.sun_kurtogram),
        format!(
            "Paper Fig. 24: fast kurtogram of the sun-crack strain, Kmax = 12.6 at 815 Hz with a 328 Hz band. \
             Ours (deep sun crack, tooth {SENSOR_TOOTH}, {} levels, {} Hz sampling): Kmax = {} at {} Hz, bandwidth {} Hz.",
            analysis.sun_kurtogram.kurtogram.nlevel,
            significant(analysis.sun_kurtogram.kurtogram.sampling_rate_hz, 4),
            significant(m.kmax, 3),
            significant(m.kurtogram_center_hz, 4),
            significant(m.kurtogram_bandwidth_hz, 4)
        ),
    )?;
    let fig25a = s.save(
        "fig25a_envelope_sun_crack",
        &envelope_chart("Envelope spectrum, sun crack", &analysis.sun_envelope, sims),
        format!(
            "Paper Fig. 25a: in the envelope of the filtered sun-crack signal the fault frequency f_gs and its multiples are obvious. \
             Ours: the f_gs line is {} dB below the strongest line (the planet-pass family 4 f_c, 8 f_c, … at {} Hz, {} Hz, …).",
            significant(m.sun_envelope_fault_level_db, 3),
            significant(sims.frequencies.planet_pass, 4),
            significant(2.0 * sims.frequencies.planet_pass, 4)
        ),
    )?;
    let fig25b = s.save(
        "fig25b_envelope_ring_crack",
        &envelope_chart("Envelope spectrum, ring crack", &analysis.ring_envelope, sims),
        format!(
            "Paper Fig. 25b: the filtered ring-crack signal shows four times the carrier frequency and its multiples and the mesh frequency, no fault component. \
             Ours: strongest line {} Hz = {} f_c; the f_gs line is {} dB below it (band of the ring-crack signal's own kurtogram: Kmax {}).",
            significant(m.ring_envelope_strongest_hz, 4),
            significant(m.ring_envelope_strongest_hz / m.carrier_hz, 3),
            significant(m.ring_envelope_fault_level_db, 3),
            significant(analysis.ring_kurtogram.kurtogram.optimum.kmax, 3)
        ),
    )?;
    Ok([
        ReportSection {
            heading: "Fast kurtogram of the sun-crack strain".into(),
            paper_figures: "Fig. 24".into(),
            figures: vec![fig24],
        },
        ReportSection {
            heading: "Envelope spectra of the filtered signals".into(),
            paper_figures: "Fig. 25".into(),
            figures: vec![fig25a, fig25b],
        },
    ])
}

/// Lempel–Ziv of the sun-crack states (Fig. 26) and RMS of the ring-crack states (Fig. 27).
fn index_section(s: &Saver, analysis: &PaperAnalysis) -> Result<ReportSection, ReproduceError> {
    let m = &analysis.measurements;
    let bars = |values: [f64; 3]| {
        CASE_LABELS
            .iter()
            .zip(values)
            .map(|(l, v)| (l.to_string(), v))
            .collect::<Vec<_>>()
    };
    let lz = s.save(
        "fig26_lempel_ziv",
        &BarChart {
            title: "Lempel–Ziv index at the sensor, sun tooth crack".into(),
            y_label: "normalised LZ76 complexity".into(),
            bars: bars(m.lempel_ziv),
            decimals: 4,
        },
        format!(
            "Paper Fig. 26: the complexity of the strain rises from normal (1) to shallow (2) to deep (3) sun crack. \
             Ours ({SHALLOW_CRACK_MM} and {DEEP_CRACK_MM} mm): {}.",
            m.lempel_ziv.map(|v| significant(v, 4)).join(" → ")
        ),
    )?;
    let rms = s.save(
        "fig27_rms",
        &BarChart {
            title: "RMS at the cracked root, ring tooth crack".into(),
            y_label: "RMS root strain (µε)".into(),
            bars: bars(m.rms_microstrain),
            decimals: 3,
        },
        format!(
            "Paper Fig. 27: the RMS of the strain falls from normal (1) to shallow (2) to deep (3) ring crack. Ours: {} µε.",
            m.rms_microstrain.map(|v| significant(v, 4)).join(" → ")
        ),
    )?;
    Ok(ReportSection {
        heading: "Damage indices: Lempel–Ziv (sun crack) and RMS (ring crack)".into(),
        paper_figures: "Figs. 26, 27".into(),
        figures: vec![lz, rms],
    })
}

/// Draws every figure into `dir` and returns the report sections in the paper's order.
pub fn draw_all(
    dir: &OutputDir,
    sims: &Simulations,
    analysis: &PaperAnalysis,
) -> Result<Vec<ReportSection>, ReproduceError> {
    let s = Saver { dir };
    let [sun, ring] = strain_sections(&s, sims, analysis)?;
    let [kurtogram, envelope] = kurtogram_section(&s, sims, analysis)?;
    Ok(vec![
        stiffness_section(&s, sims)?,
        force_section(&s, sims, analysis)?,
        experiment_section(&s, sims, analysis)?,
        sun,
        ring,
        kurtogram,
        envelope,
        index_section(&s, analysis)?,
    ])
}

#[cfg(test)]
mod tests {
    use super::*;

    type Box = (f64, f64, f64, f64);

    fn number(tag: &str, name: &str) -> f64 {
        let key = format!(" {name}=\"");
        let start = tag.find(&key).unwrap() + key.len();
        tag[start..start + tag[start..].find('"').unwrap()]
            .parse()
            .unwrap()
    }

    fn tags<'a>(svg: &'a str, name: &str) -> Vec<&'a str> {
        svg.match_indices(&format!("<{name} "))
            .map(|(at, _)| &svg[at..at + svg[at..].find('>').unwrap()])
            .collect()
    }

    fn inside(p: (f64, f64), b: Box, slack: f64) -> bool {
        p.0 >= b.0 - slack && p.0 <= b.2 + slack && p.1 >= b.1 - slack && p.1 <= b.3 + slack
    }

    /// The plotting frame (left, top, right, bottom) from the light grid
    /// lines that span it.
    fn frame(svg: &str) -> Box {
        tags(svg, "line")
            .into_iter()
            .filter(|tag| tag.contains("stroke=\"#EBEBEB\""))
            .fold(
                (
                    f64::INFINITY,
                    f64::INFINITY,
                    f64::NEG_INFINITY,
                    f64::NEG_INFINITY,
                ),
                |f, tag| {
                    let (x1, y1) = (number(tag, "x1"), number(tag, "y1"));
                    let (x2, y2) = (number(tag, "x2"), number(tag, "y2"));
                    (
                        f.0.min(x1.min(x2)),
                        f.1.min(y1.min(y2)),
                        f.2.max(x1.max(x2)),
                        f.3.max(y1.max(y2)),
                    )
                },
            )
    }

    /// The legend box: the white rectangle around the text `label`.
    fn legend_box(svg: &str, label: &str) -> Box {
        let at = svg.find(&format!("\n{label}\n")).unwrap();
        let tag = tags(&svg[..at], "text").pop().unwrap();
        let anchor = (number(tag, "x") + 1.0, number(tag, "y") + 1.0);
        tags(svg, "rect")
            .into_iter()
            .filter(|tag| tag.contains("fill=\"#FFFFFF\""))
            .map(|tag| {
                let (x, y) = (number(tag, "x"), number(tag, "y"));
                (x, y, x + number(tag, "width"), y + number(tag, "height"))
            })
            .find(|b| b.2 - b.0 < 900.0 && inside(anchor, *b, 0.0))
            .unwrap()
    }

    #[test]
    fn fig14_strain_change_stays_inside_its_frame() {
        let samples = 26880;
        let time: Vec<f64> = (0..samples).map(|k| k as f64 * 1.144e-4).collect();
        let normal: Vec<f64> = time.iter().map(|t| 20.0 * (55.0 * t).sin()).collect();
        // Sample-to-sample spikes where the cracked tooth meshes, noise elsewhere.
        let cracked = |depth: f64| -> Vec<f64> {
            normal
                .iter()
                .enumerate()
                .map(|(k, n)| {
                    let jitter = if k % 2 == 0 { 1.0 } else { -1.0 };
                    let spike = if k % 1123 < 4 { 4.0 * depth } else { 0.1 };
                    n + jitter * spike * (1.0 + (k % 7) as f64 / 7.0)
                })
                .collect()
        };
        let chart = strain_change_chart(
            &normal,
            vec![
                ("shallow crack 2 mm".into(), time.clone(), cracked(0.5)),
                ("deep crack 4 mm".into(), time, cracked(1.0)),
            ],
        );
        let folder = tempfile::tempdir().unwrap();
        let dir = OutputDir::create(folder.path().join("report")).unwrap();
        save_figure(&dir, "fig14", &chart).unwrap();
        let svg = std::fs::read_to_string(dir.file("fig14.svg").unwrap()).unwrap();
        let png = image::open(dir.file("fig14.png").unwrap())
            .unwrap()
            .to_rgb8();
        let plot = frame(&svg);
        assert!(plot.0 < plot.2 && plot.1 < plot.3);
        // The legend's line samples are the curves' colours too.
        let legend = legend_box(&svg, "deep crack 4 mm − normal");
        let strays = png
            .enumerate_pixels()
            .filter(|(_, _, p)| p.0 == [31, 119, 180] || p.0 == [214, 39, 40])
            .map(|(x, y, _)| (f64::from(x), f64::from(y)))
            .filter(|&p| !inside(p, plot, 1.0) && !inside(p, legend, 0.0))
            .count();
        assert_eq!(strays, 0, "pixels of the curves outside the frame");
    }
}
