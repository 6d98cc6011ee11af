//! The run folder of the lumped dynamics (`epicyclic dynamics`): the
//! responses of the healthy, shallow- and deep-crack cases, the spectra of
//! the sun–planet mesh force and the figures of the seed paper's Figs. 8
//! and 9.

use crate::error::Error;
use crate::output::{ArrayInfo, OutputDir};
use crate::plot::{LineChart, Series, VerticalMarker, save_figure, with_config_operating_point};
use epicyclic::config::Config;
use epicyclic::pipeline::dynamics::{DynamicsRun, analysis_record};
use epicyclic_signal::spectrum::{Window, amplitude_spectrum};
use std::path::Path;

/// Time window of the force figure: 12 mesh periods around the largest
/// departure of the last case from the healthy one (the first 12 periods
/// without a crack), like the seed paper's Fig. 8.
fn force_window(result: &DynamicsRun, series: &[(String, Vec<f64>, Vec<f64>)]) -> (f64, f64) {
    let width = 12.0
        / result
            .summary
            .mesh_frequency_hz
            .unwrap_or(1.0 / (50.0 * result.summary.output_interval_s));
    let time = &series[0].1;
    let start = time.first().copied().unwrap_or(0.0);
    let centre = match series.last() {
        Some((_, _, last)) if series.len() > 1 => {
            let healthy = &series[0].2;
            let worst = last
                .iter()
                .zip(healthy)
                .map(|(c, h)| (c - h).abs())
                .enumerate()
                .fold(
                    (0, 0.0),
                    |best, (k, d)| if d > best.1 { (k, d) } else { best },
                );
            time[worst.0]
        }
        _ => start + 0.5 * width,
    };
    let from = (centre - 0.5 * width).max(start);
    (from, from + width)
}

/// Writes the run folder `out` of the dynamics `result` of `config`:
/// `time_s`, per case
/// `CASE_mesh_force_n` (samples × 2N: sun meshes then ring meshes),
/// `CASE_displacement_m`, `CASE_velocity_m_s`, `CASE_acceleration_m_s2`
/// (samples × (3N + 9)), `CASE_transducer_acceleration_m_s2`,
/// `CASE_spectrum_frequency_hz` / `CASE_spectrum_amplitude_n` (planet 1's
/// sun–planet force), figures `mesh_force` and `mesh_force_spectrum`, the
/// config echo and `summary.json`.
pub fn write_dynamics(config: &Config, result: &DynamicsRun, out: &Path) -> Result<(), Error> {
    let mut dir = OutputDir::create(out)?;
    dir.write_config_echo(&config.to_toml_string()?)?;
    let interval = result.summary.output_interval_s;
    let first = &result.responses[0];
    let rate_hz = 1.0 / interval;
    let signal = |name: String, units: &str, description: String, dimensions: &[&str]| {
        ArrayInfo::new(name, units, description)
            .dimensions(dimensions)
            .sampled(rate_hz, "time_s")
    };
    dir.write_array(
        signal(
            "time_s".into(),
            "s",
            "instant of each output sample of the lumped dynamics".into(),
            &["time"],
        ),
        &[first.sample_count()],
        &first.time_s,
    )?;
    let angle = config.sensor.accelerometer_angle_deg.to_radians();
    let mut force_series = Vec::new();
    let mut spectrum_series = Vec::new();
    for (case, response) in result.summary.cases.iter().zip(&result.responses) {
        let samples = response.sample_count();
        let name = &case.name;
        dir.write_array(
            signal(
                format!("{name}_mesh_force_n"),
                "N",
                format!(
                    "{name}: dynamic mesh force along each line of action \
                     (columns: the sun–planet meshes of planets 1 to N, then the ring–planet meshes)"
                ),
                &["time", "mesh"],
            ),
            &[samples, response.mesh_count],
            &response.mesh_force_n,
        )?;
        for (label, units, quantity, data) in [
            (
                "displacement_m",
                "m",
                "displacement",
                &response.displacement_m,
            ),
            ("velocity_m_s", "m/s", "velocity", &response.velocity_m_s),
            (
                "acceleration_m_s2",
                "m/s^2",
                "acceleration",
                &response.acceleration_m_s2,
            ),
        ] {
            dir.write_array(
                signal(
                    format!("{name}_{label}"),
                    units,
                    format!(
                        "{name}: {quantity} of each degree of freedom of the lumped model \
                         (x, y, u = r·θ of the carrier, ring, sun, then planets 1 to N; Lin & Parker 1999)"
                    ),
                    &["time", "dof"],
                ),
                &[samples, response.dof_count],
                data,
            )?;
        }
        dir.write_array(
            signal(
                format!("{name}_transducer_acceleration_m_s2"),
                "m/s^2",
                format!(
                    "{name}: ring acceleration along the radial direction of an accelerometer \
                     at sensor.accelerometer_angle_deg = {:.1}°",
                    config.sensor.accelerometer_angle_deg
                ),
                &["time"],
            ),
            &[samples],
            &response.ring_transducer_acceleration(angle),
        )?;
        let force = response.mesh_force_history(0);
        let record = analysis_record(&force, interval, result.summary.sun_fault_frequency_hz);
        let spectrum = amplitude_spectrum(&record, 1.0 / interval, Window::Rectangular)
            .map_err(epicyclic::Error::from)?;
        let bins = spectrum.values.len();
        dir.write_array(
            ArrayInfo::new(
                format!("{name}_spectrum_frequency_hz"),
                "Hz",
                format!("{name}: frequency of each line of {name}_spectrum_amplitude_n"),
            )
            .dimensions(&["frequency"]),
            &[bins],
            &spectrum.frequencies_hz,
        )?;
        dir.write_array(
            ArrayInfo::new(
                format!("{name}_spectrum_amplitude_n"),
                "N",
                format!(
                    "{name}: one-sided amplitude spectrum of planet 1's sun–planet mesh force \
                     over whole sun-fault cycles"
                ),
            )
            .dimensions(&["frequency"]),
            &[bins],
            &spectrum.values,
        )?;
        force_series.push((name.replace('_', " "), response.time_s.clone(), force));
        spectrum_series.push((name.replace('_', " "), spectrum));
    }
    let (window_start, window_end) = force_window(result, &force_series);
    let force_series = force_series
        .into_iter()
        .map(|(label, time, force)| {
            let (x, y): (Vec<f64>, Vec<f64>) = time
                .iter()
                .zip(&force)
                .filter(|(t, _)| **t >= window_start && **t <= window_end)
                .map(|(t, f)| (*t, *f))
                .unzip();
            Series { label, x, y }
        })
        .collect();
    save_figure(
        &dir,
        "mesh_force",
        &LineChart {
            title: with_config_operating_point(
                "Sun–planet mesh force, planet 1, around its first meeting with the crack",
                config,
            ),
            x_label: "time (s)".into(),
            y_label: "dynamic mesh force (N)".into(),
            reference_series: Some(0),
            series: force_series,
            ..LineChart::default()
        },
    )?;
    let markers = result
        .summary
        .sun_fault_frequency_hz
        .map(|f| {
            [("f_gs", 1.0), ("2 f_gs", 2.0), ("3 f_gs", 3.0)]
                .iter()
                .map(|(label, h)| VerticalMarker {
                    x: h * f,
                    label: (*label).to_string(),
                })
                .collect()
        })
        .unwrap_or_default();
    let upper = result
        .summary
        .sun_fault_frequency_hz
        .map_or(0.5 / interval, |f| 6.5 * f);
    let spectrum_series = spectrum_series
        .into_iter()
        .map(|(label, spectrum)| {
            let (x, y): (Vec<f64>, Vec<f64>) = spectrum
                .frequencies_hz
                .iter()
                .zip(&spectrum.values)
                .filter(|(f, _)| **f <= upper)
                .map(|(f, v)| (*f, *v))
                .unzip();
            Series { label, x, y }
        })
        .collect();
    save_figure(
        &dir,
        "mesh_force_spectrum",
        &LineChart {
            title: with_config_operating_point(
                "Spectrum of the sun–planet mesh force, planet 1",
                config,
            ),
            x_label: "frequency (Hz)".into(),
            y_label: "amplitude (N)".into(),
            reference_series: Some(0),
            series: spectrum_series,
            markers,
            x_range: Some((0.0, upper)),
            ..LineChart::default()
        },
    )?;
    dir.finish(&result.summary)?;
    Ok(())
}
