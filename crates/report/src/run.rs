//! The run folder of the end-to-end pipeline (`epicyclic run`,
//! [`epicyclic::pipeline::Pipeline`]) — strain histories (`strain.npy`, gauges × samples,
//! strain as a ratio; `time_s.npy`), the ring mesh forces, `summary.json`
//! and figures like the seed paper's Figs. 12/14 (strain at one root vs
//! time), 16 (strain of teeth 1–25 at chosen instants) and 19/22 (normal vs
//! cracked overlaid).

use crate::error::Error;
use crate::output::{ArrayInfo, OutputDir};
use crate::plot::{LineChart, Series, save_figure, with_config_operating_point};
use epicyclic::config::Config;
use epicyclic::pipeline::{DynamicsSource, Pipeline, RunOutcome, StageTimings, StrainRun};
use serde::Serialize;
use std::path::Path;

/// Strain statistics of one gauge, µε.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct GaugeSummary {
    /// 1-based ring tooth number of the root-space gauge.
    pub tooth: usize,
    /// Largest tensile (positive) strain, µε (0 if never in tension).
    pub max_tensile_microstrain: f64,
    /// Largest compressive strain as a negative number, µε (0 if never in compression).
    pub max_compressive_microstrain: f64,
    /// RMS of the strain history, µε.
    pub rms_microstrain: f64,
}

/// `summary.json` of a run.
#[derive(Debug, Clone, Serialize)]
pub struct RunSummary {
    /// Where the configuration came from.
    pub config: String,
    /// Transient method.
    pub method: &'static str,
    /// Retained ring modes (modal methods).
    pub modes: usize,
    /// Free DOFs of the ring model.
    pub ring_dof: usize,
    /// Lowest and highest retained ring natural frequency, Hz.
    pub ring_mode_range_hz: (f64, f64),
    /// Simulated time, s.
    pub duration_s: f64,
    /// Strain sampling interval, s.
    pub time_step_s: f64,
    /// Mesh period, s.
    pub mesh_period_s: f64,
    /// Planet-pass period at a ring point, s.
    pub planet_pass_period_s: f64,
    /// The configured crack in words, if any (gear, tooth, fillet, depth, angle).
    pub crack: Option<String>,
    /// Where the dynamics came from: `computed`, `memory-cache` or `disk-cache`.
    pub dynamics_source: DynamicsSource,
    /// Per gauge statistics.
    pub gauges: Vec<GaugeSummary>,
    /// The same without the crack, when a crack is configured.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub healthy_gauges: Option<Vec<GaugeSummary>>,
    /// Stage timings, s (the healthy comparison run of a cracked case included).
    pub timing_s: StageTimings,
}

/// Statistics of every gauge of `run`.
pub fn gauge_summaries(run: &StrainRun) -> Vec<GaugeSummary> {
    run.gauge_teeth
        .iter()
        .zip(run.strain.iter())
        .map(|(&tooth, e)| {
            let max = e.iter().fold(0.0f64, |a, &b| a.max(b));
            let min = e.iter().fold(0.0f64, |a, &b| a.min(b));
            let rms = (e.iter().map(|v| v * v).sum::<f64>() / e.len().max(1) as f64).sqrt();
            GaugeSummary {
                tooth,
                max_tensile_microstrain: max * 1e6,
                max_compressive_microstrain: min * 1e6,
                rms_microstrain: rms * 1e6,
            }
        })
        .collect()
}

fn microstrain(e: &[f64]) -> Vec<f64> {
    e.iter().map(|v| v * 1e6).collect()
}

/// Strain at the first gauge vs time (Figs. 12/14), with the healthy run overlaid (Figs. 19/22).
fn time_figure(config: &Config, run: &StrainRun, healthy: Option<&StrainRun>) -> LineChart {
    let tooth = run.gauge_teeth[0];
    let mut series = vec![Series {
        label: if healthy.is_some() {
            "cracked".into()
        } else {
            format!("tooth {tooth} root")
        },
        x: run.time_s.clone(),
        y: microstrain(&run.strain[0]),
    }];
    if let Some(h) = healthy {
        series.insert(
            0,
            Series {
                label: "normal".into(),
                x: h.time_s.clone(),
                y: microstrain(&h.strain[0]),
            },
        );
    }
    LineChart {
        title: with_config_operating_point(&format!("Root strain at ring tooth {tooth}"), config),
        x_label: "time (s)".into(),
        y_label: "strain (µε)".into(),
        series,
        reference_series: Some(0),
        ..LineChart::default()
    }
}

/// Strain of teeth 1–25 (those gauged) at three instants a quarter planet pass apart (Fig. 16).
fn teeth_figure(config: &Config, run: &StrainRun) -> Option<LineChart> {
    let picked: Vec<usize> = (0..run.gauge_teeth.len())
        .filter(|&g| run.gauge_teeth[g] <= 25)
        .collect();
    if picked.len() < 2 {
        return None;
    }
    let dt = run.time_s.get(1).copied().unwrap_or(1.0);
    let series = (0..3)
        .filter_map(|k| {
            let t = k as f64 * run.planet_pass_period_s / 4.0;
            let n = (t / dt).round() as usize;
            (n < run.time_s.len()).then(|| Series {
                label: format!("t = {:.4} s", run.time_s[n]),
                x: picked.iter().map(|&g| run.gauge_teeth[g] as f64).collect(),
                y: picked.iter().map(|&g| run.strain[g][n] * 1e6).collect(),
            })
        })
        .collect();
    Some(LineChart {
        title: with_config_operating_point("Root strain of ring teeth 1–25", config),
        x_label: "ring tooth".into(),
        y_label: "strain (µε)".into(),
        series,
        ..LineChart::default()
    })
}

fn write_strain(
    out: &mut OutputDir,
    prefix: &str,
    what: &str,
    run: &StrainRun,
) -> Result<(), Error> {
    let rate_hz = run.sampling_rate_hz();
    let flat: Vec<f64> = run.strain.iter().flatten().copied().collect();
    out.write_array(
        ArrayInfo::new(
            format!("{prefix}strain"),
            "1",
            format!(
                "{what}: tooth-root strain (a ratio; ×1e6 for µε) at each gauge, \
                 rows in the order of gauge_teeth"
            ),
        )
        .dimensions(&["gauge", "time"])
        .sampled(rate_hz, "time_s"),
        &[run.strain.len(), run.time_s.len()],
        &flat,
    )?;
    Ok(())
}

/// Runs `config` end to end with `pipeline` and writes the run folder `out`
/// (summary last, so an interrupted run has no `summary.json`). With a crack
/// configured the healthy train is run too, for the overlays.
pub fn run_and_write(
    pipeline: &mut Pipeline,
    config: &Config,
    out: &Path,
    progress: &(dyn Fn(usize, usize) + Sync),
) -> Result<(RunOutcome, RunSummary), Error> {
    let outcome = pipeline.run(config, progress)?;
    let healthy = match &config.crack {
        None => None,
        Some(_) => Some(pipeline.run(&config.healthy(), progress)?),
    };
    let mut dir = OutputDir::create(out)?;
    if let Ok(text) = config.to_toml_string() {
        dir.write_config_echo(&text)?;
    }
    let s = &outcome.strain;
    let rate_hz = s.sampling_rate_hz();
    dir.write_array(
        ArrayInfo::new("time_s", "s", "instant of each strain sample")
            .dimensions(&["time"])
            .sampled(rate_hz, "time_s"),
        &[s.time_s.len()],
        &s.time_s,
    )?;
    let what = if config.crack.is_some() {
        "the train with the crack"
    } else {
        "the healthy train"
    };
    write_strain(&mut dir, "", what, s)?;
    let teeth: Vec<i64> = s.gauge_teeth.iter().map(|&t| t as i64).collect();
    dir.write_integer_array(
        ArrayInfo::new(
            "gauge_teeth",
            "",
            "ring tooth (1 to Z_r) whose root space carries each gauge",
        )
        .dimensions(&["gauge"]),
        &[teeth.len()],
        &teeth,
    )?;
    let f = &outcome.forces;
    let force_samples = f.force_n.first().map_or(0, Vec::len);
    let force_rate_hz = 1.0 / f.time_step_s;
    let force_time: Vec<f64> = (0..force_samples)
        .map(|k| f.start_time_s + k as f64 * f.time_step_s)
        .collect();
    dir.write_array(
        ArrayInfo::new(
            "ring_mesh_force_time_s",
            "s",
            "instant of each ring_mesh_force_n sample (the lumped dynamics' output grid)",
        )
        .dimensions(&["time"])
        .sampled(force_rate_hz, "ring_mesh_force_time_s"),
        &[force_samples],
        &force_time,
    )?;
    let flat: Vec<f64> = f.force_n.iter().flatten().copied().collect();
    dir.write_array(
        ArrayInfo::new(
            "ring_mesh_force_n",
            "N",
            "compressive ring–planet mesh force of each planet along its line of action, \
             the load of the ring model",
        )
        .dimensions(&["planet", "time"])
        .sampled(force_rate_hz, "ring_mesh_force_time_s"),
        &[f.force_n.len(), force_samples],
        &flat,
    )?;
    if let Some(h) = &healthy {
        write_strain(
            &mut dir,
            "healthy_",
            "the healthy twin of the cracked train",
            &h.strain,
        )?;
    }
    let tooth = s.gauge_teeth[0];
    save_figure(
        &dir,
        &format!("root_strain_tooth_{tooth}"),
        &time_figure(config, s, healthy.as_ref().map(|h| &h.strain)),
    )?;
    if let Some(fig) = teeth_figure(config, s) {
        save_figure(&dir, "teeth_1_25_strain", &fig)?;
    }
    let ring = &outcome.ring;
    let mut timings = outcome.timings;
    if let Some(h) = &healthy {
        timings.stiffness += h.timings.stiffness;
        timings.dynamics += h.timings.dynamics;
        timings.ring_modes += h.timings.ring_modes;
        timings.response += h.timings.response;
        timings.total += h.timings.total;
    }
    let summary = RunSummary {
        config: config.origin.clone(),
        method: config.ring.method.name(),
        modes: ring.modes.eigenvalues.len(),
        ring_dof: ring.model.dof_count(),
        ring_mode_range_hz: (
            ring.mode_frequency_hz(0),
            ring.mode_frequency_hz(ring.modes.eigenvalues.len() - 1),
        ),
        duration_s: config.duration_s(),
        time_step_s: s.time_s.get(1).copied().unwrap_or(0.0),
        mesh_period_s: s.mesh_period_s,
        planet_pass_period_s: s.planet_pass_period_s,
        crack: config.crack.as_ref().map(|crack| {
            let ring_teeth = config.gearbox.as_ref().map_or(0, |g| g.ring.teeth as usize);
            epicyclic::config::describe_crack(crack, ring_teeth)
        }),
        dynamics_source: outcome.dynamics_source,
        gauges: gauge_summaries(s),
        healthy_gauges: healthy.as_ref().map(|h| gauge_summaries(&h.strain)),
        timing_s: timings,
    };
    dir.finish(&summary)?;
    Ok((outcome, summary))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::plot::svg_check::{frame, inside, polylines, render, texts};
    use epicyclic::config::{ConfigSource, load};

    /// Gauges at teeth 1–25, a strain pulse travelling along them.
    fn strain_run(scale: f64) -> StrainRun {
        let time_s: Vec<f64> = (0..2000).map(|k| k as f64 * 1e-4).collect();
        let strain = (1..=25)
            .map(|tooth| {
                time_s
                    .iter()
                    .map(|t| scale * 1e-5 * (400.0 * t - f64::from(tooth) * 0.3).sin())
                    .collect()
            })
            .collect();
        StrainRun {
            time_s,
            strain,
            gauge_teeth: (1..=25).collect(),
            mesh_period_s: 0.004,
            planet_pass_period_s: 0.1,
        }
    }

    #[test]
    fn the_root_strain_figure_keeps_the_healthy_trace_visible_and_names_the_operating_point() {
        let config = load(&ConfigSource::Preset("wind-testbench".into())).unwrap();
        let healthy = strain_run(1.0);
        let mut cracked = healthy.clone();
        for value in &mut cracked.strain[0][900..1000] {
            *value *= 0.8;
        }
        let chart = time_figure(&config, &cracked, Some(&healthy));
        assert!(
            chart.title.contains("600 r/min") && chart.title.contains("500 N·m"),
            "{}",
            chart.title
        );
        let (svg, _) = render(&chart);
        let plot = frame(&svg);
        let data: Vec<_> = polylines(&svg)
            .into_iter()
            .enumerate()
            .filter(|(_, p)| p.points.len() > 2 && p.points.iter().all(|&q| inside(q, plot, 0.0)))
            .collect();
        let cracked_lines: Vec<_> = data.iter().filter(|(_, p)| p.stroke == "#D62728").collect();
        let healthy_lines: Vec<_> = data.iter().filter(|(_, p)| p.stroke != "#D62728").collect();
        assert!(!cracked_lines.is_empty() && !healthy_lines.is_empty());
        let last_cracked = cracked_lines.iter().map(|(k, _)| *k).max();
        for (k, line) in &healthy_lines {
            assert!(
                Some(*k) > last_cracked,
                "the healthy trace is drawn under the crack trace"
            );
            assert!(line.width < cracked_lines[0].1.width);
        }
    }

    #[test]
    fn the_teeth_figure_numbers_its_teeth_without_decimals() {
        let config = load(&ConfigSource::Preset("wind-testbench".into())).unwrap();
        let chart = teeth_figure(&config, &strain_run(1.0)).unwrap();
        assert!(chart.title.contains("600 r/min"), "{}", chart.title);
        let (svg, _) = render(&chart);
        let plot = frame(&svg);
        let teeth: Vec<String> = texts(&svg)
            .into_iter()
            .filter(|t| t.bounds.1 > plot.3 && t.content.parse::<f64>().is_ok())
            .map(|t| t.content)
            .collect();
        assert!(teeth.len() >= 4, "{teeth:?}");
        assert!(teeth.iter().all(|t| !t.contains('.')), "{teeth:?}");
    }
}
