//! The run folder of the mesh-stiffness stage (`epicyclic stiffness`):
//! the per-planet tables, the single-pair curves along the path of
//! contact, the ring per-pair split and the figures of the seed paper's
//! Figs. 4, 5 and 7.

use crate::error::Error;
use crate::output::{ArrayInfo, OutputDir};
use crate::plot::{LineChart, Series, save_figure, with_config_operating_point};
use epicyclic::config::Config;
use epicyclic::pipeline::stiffness::StiffnessRun;
use std::path::Path;

fn flatten(rows: &[Vec<f64>]) -> Vec<f64> {
    rows.iter().flatten().copied().collect()
}

/// The figure of one mesh like the seed paper's Figs. 4, 5 and 7: the mesh
/// stiffness of the planet that meets the cracked tooth first over a few
/// mesh periods around that meeting (healthy only: the first periods).
fn mesh_figure(
    title: &str,
    healthy: &[Vec<f64>],
    cracked: Option<&[Vec<f64>]>,
    dt: f64,
    mesh_period_s: f64,
    crack_label: &str,
) -> LineChart {
    let window = ((6.0 * mesh_period_s / dt).round() as usize).max(2);
    let lead = window / 3;
    // The first cracked stretch (on any planet) that starts at least a third
    // of the window into the tables, so the healthy run-up is visible.
    let (planet, first) = cracked
        .and_then(|c| {
            (0..c.len())
                .filter_map(|i| {
                    (lead.max(1)..c[i].len())
                        .find(|&k| c[i][k] != healthy[i][k] && c[i][k - 1] == healthy[i][k - 1])
                        .map(|k| (k, i))
                })
                .min()
                .map(|(k, i)| (i, k))
        })
        .unwrap_or((0, lead));
    let start = first - lead;
    let end = (start + window).min(healthy[planet].len());
    let x: Vec<f64> = (start..end).map(|k| k as f64 * dt * 1e3).collect();
    let mut series = vec![Series {
        label: "healthy".into(),
        x: x.clone(),
        y: healthy[planet][start..end]
            .iter()
            .map(|k| k * 1e-9)
            .collect(),
    }];
    if let Some(c) = cracked {
        series.push(Series {
            label: crack_label.to_string(),
            x,
            y: c[planet][start..end].iter().map(|k| k * 1e-9).collect(),
        });
    }
    LineChart {
        title: format!("{title}, planet {}", planet + 1),
        x_label: "time (ms)".into(),
        y_label: "mesh stiffness (10⁹ N/m)".into(),
        series,
        reference_series: Some(0),
        ..LineChart::default()
    }
}

/// Writes the run folder `out` of the stiffness stage `result` of
/// `config`: `time_s`, the per-planet
/// tables `sun_planet_stiffness_n_per_m` and `ring_planet_stiffness_n_per_m`
/// (shape planets × samples; with a crack also the `_healthy` versions),
/// the single-pair curves along the path of contact, the ring per-pair
/// split, figures `sun_planet_stiffness` and `ring_planet_stiffness`, the
/// config echo and `summary.json`.
pub fn write_stiffness(config: &Config, result: &StiffnessRun, out: &Path) -> Result<(), Error> {
    let mut dir = OutputDir::create(out)?;
    dir.write_config_echo(&config.to_toml_string()?)?;
    let tables = result.tables();
    let planets = tables.sun_planet_n_per_m.len();
    let samples = tables.sample_count();
    let time: Vec<f64> = (0..samples).map(|k| tables.time_at(k)).collect();
    let rate_hz = 1.0 / tables.time_step_s;
    let over_time = |name: &str, units: &str, description: &str| {
        ArrayInfo::new(name, units, description)
            .dimensions(&["planet", "time"])
            .sampled(rate_hz, "time_s")
    };
    dir.write_array(
        ArrayInfo::new("time_s", "s", "instant of each stiffness sample")
            .dimensions(&["time"])
            .sampled(rate_hz, "time_s"),
        &[samples],
        &time,
    )?;
    let crack_state = if result.cracked.is_some() {
        "with the crack"
    } else {
        "healthy"
    };
    dir.write_array(
        over_time(
            "sun_planet_stiffness_n_per_m",
            "N/m",
            &format!("sun–planet mesh stiffness of each planet, {crack_state}"),
        ),
        &[planets, samples],
        &flatten(&tables.sun_planet_n_per_m),
    )?;
    dir.write_array(
        over_time(
            "ring_planet_stiffness_n_per_m",
            "N/m",
            &format!("ring–planet mesh stiffness of each planet, {crack_state}"),
        ),
        &[planets, samples],
        &flatten(&tables.ring_planet_n_per_m),
    )?;
    if result.cracked.is_some() {
        dir.write_array(
            over_time(
                "sun_planet_stiffness_healthy_n_per_m",
                "N/m",
                "sun–planet mesh stiffness of each planet of the healthy train",
            ),
            &[planets, samples],
            &flatten(&result.healthy.sun_planet_n_per_m),
        )?;
        dir.write_array(
            over_time(
                "ring_planet_stiffness_healthy_n_per_m",
                "N/m",
                "ring–planet mesh stiffness of each planet of the healthy train",
            ),
            &[planets, samples],
            &flatten(&result.healthy.ring_planet_n_per_m),
        )?;
    }
    for (name, mesh, pair) in [
        ("sun_planet", "sun–planet", &result.models.meshes.sun_planet),
        (
            "ring_planet",
            "ring–planet",
            &result.models.meshes.ring_planet,
        ),
    ] {
        let table = pair
            .table(config.stiffness.contact_positions, None)
            .map_err(epicyclic::Error::from)?;
        let n = table.values_n_per_m().len();
        let positions: Vec<f64> = (0..n)
            .map(|i| i as f64 * pair.line_of_action.length_m() / (n - 1) as f64)
            .collect();
        dir.write_array(
            ArrayInfo::new(
                format!("{name}_pair_position_m"),
                "m",
                format!(
                    "position along the {mesh} path of contact, from the start of contact at the driver's root"
                ),
            )
            .dimensions(&["position"]),
            &[n],
            &positions,
        )?;
        dir.write_array(
            ArrayInfo::new(
                format!("{name}_pair_stiffness_n_per_m"),
                "N/m",
                format!(
                    "stiffness of one healthy {mesh} tooth pair at each position of {name}_pair_position_m"
                ),
            )
            .dimensions(&["position"]),
            &[n],
            table.values_n_per_m(),
        )?;
    }
    let split = &tables.ring_planet_pairs;
    if let Some(first) = split.first() {
        let slots = first.pairs_per_sample;
        let stiffness: Vec<f64> = split
            .iter()
            .flat_map(|s| s.stiffness_n_per_m.iter().copied())
            .collect();
        let numbering = &result.models.numbering;
        let teeth: Vec<i64> = split
            .iter()
            .flat_map(|s| s.tooth_index.chunks(slots.max(1)).zip(&s.pairs_in_contact))
            .flat_map(|(sample, &in_contact)| {
                sample.iter().enumerate().map(move |(slot, &t)| {
                    if slot < usize::from(in_contact) {
                        numbering.fe_tooth(i64::from(t)) as i64 + 1
                    } else {
                        0
                    }
                })
            })
            .collect();
        let positions: Vec<f64> = split
            .iter()
            .flat_map(|s| s.contact_position_m.iter().copied())
            .collect();
        let shape = [planets, samples, slots];
        let per_pair = |name: &str, units: &str, description: &str| {
            ArrayInfo::new(name, units, description)
                .dimensions(&["planet", "time", "pair"])
                .sampled(rate_hz, "time_s")
        };
        dir.write_array(
            per_pair(
                "ring_planet_split_stiffness_n_per_m",
                "N/m",
                "stiffness of each ring–planet tooth pair in contact (0 in an empty slot); \
                 the pairs of a sample sum to ring_planet_stiffness_n_per_m",
            ),
            &shape,
            &stiffness,
        )?;
        dir.write_integer_array(
            per_pair(
                "ring_planet_split_ring_tooth",
                "",
                "ring tooth (1 to Z_r, the numbering of the gauges and cracks) of each pair \
                 in contact, 0 in an empty slot",
            ),
            &shape,
            &teeth,
        )?;
        dir.write_array(
            per_pair(
                "ring_planet_split_position_m",
                "m",
                "position of each pair's contact along the ring–planet path of contact",
            ),
            &shape,
            &positions,
        )?;
    }
    let dt = tables.time_step_s;
    let mesh_period = 1.0 / result.summary.mesh_frequency_hz.max(f64::MIN_POSITIVE);
    let label = result.summary.crack.as_ref().map_or(String::new(), |c| {
        format!(
            "{} crack {:.2} mm at {:.0}°",
            c.gear, c.depth_mm, c.angle_deg
        )
    });
    let cracked = result.cracked.as_ref();
    let sun_fig = mesh_figure(
        &with_config_operating_point("Sun–planet mesh stiffness", config),
        &result.healthy.sun_planet_n_per_m,
        cracked.map(|t| t.sun_planet_n_per_m.as_slice()),
        dt,
        mesh_period,
        &label,
    );
    save_figure(&dir, "sun_planet_stiffness", &sun_fig)?;
    let ring_fig = mesh_figure(
        &with_config_operating_point("Ring–planet mesh stiffness", config),
        &result.healthy.ring_planet_n_per_m,
        cracked.map(|t| t.ring_planet_n_per_m.as_slice()),
        dt,
        mesh_period,
        &label,
    );
    save_figure(&dir, "ring_planet_stiffness", &ring_fig)?;
    dir.finish(&result.summary)?;
    Ok(())
}
