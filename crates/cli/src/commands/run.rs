//! `epicyclic run`: the end-to-end simulation — mesh stiffness, lumped
//! dynamics and ring tooth-root strain under the moving planet loads — into
//! one run folder. With no arguments it runs the `wind-testbench` default.
//! Ring teeth are numbered 1 to Z_r as in the seed paper (tooth 1 has its
//! centreline on +x); the dynamics is cached beside the run folder.

use super::Global;
use super::common::{
    CrackOption, FlagKeys, GearboxSource, JsonOutput, OutDir, naming_flags, set_duration_s,
    validate_with_flags,
};
use crate::progress::ResponseProgress;
use anyhow::Context;
use clap::Args as ClapArgs;
use epicyclic::config::GaugeSelection;
use epicyclic::pipeline::{DiskCache, Pipeline};
use epicyclic_report::run::run_and_write;
use epicyclic_ring::transient::TransientMethod;

/// Options of `epicyclic run`.
#[derive(Debug, ClapArgs)]
pub struct RunArgs {
    #[command(flatten)]
    source: GearboxSource,
    #[command(flatten)]
    crack: CrackOption,
    /// Simulated time in s (sets operating.duration_s; at least one mesh period).
    #[arg(long, allow_negative_numbers = true)]
    duration_s: Option<f64>,
    /// Gauged tooth roots (sets sensor.gauges): `all` or ring tooth numbers
    /// 1 to Z_r (tooth 1 on +x; gauge k sits in the root space after tooth k), e.g. 1,2,25.
    #[arg(long)]
    gauges: Option<String>,
    /// Transient method (sets ring.method): modal, modal-static (default) or direct.
    #[arg(long, value_parser = parse_method)]
    method: Option<TransientMethod>,
    /// Do not read or write the on-disk cache of the dynamics and the ring
    /// modes (`.epicyclic-cache` beside the run folder).
    #[arg(long)]
    no_cache: bool,
    #[command(flatten)]
    out: OutDir,
    #[command(flatten)]
    output: JsonOutput,
}

fn parse_gauges(text: &str) -> anyhow::Result<GaugeSelection> {
    if text.trim() == "all" {
        return Ok(GaugeSelection::All);
    }
    let teeth = text
        .split(',')
        .map(|item| {
            item.trim().parse::<usize>().with_context(|| {
                format!("--gauges '{text}': '{item}' is not a tooth number; use `all` or numbers like 1,2,25")
            })
        })
        .collect::<anyhow::Result<Vec<_>>>()?;
    Ok(GaugeSelection::Teeth(teeth))
}

/// A transient method by its configuration name.
fn parse_method(text: &str) -> Result<TransientMethod, String> {
    serde_json::from_value(serde_json::Value::String(text.to_string()))
        .map_err(|_| format!("'{text}' is unknown: use modal, modal-static or direct"))
}

/// Runs the command.
pub fn run(args: RunArgs, global: &Global) -> anyhow::Result<()> {
    let mut cfg = args.source.load()?;
    let mut flags = FlagKeys::new();
    args.crack.apply(&mut cfg, &mut flags)?;
    set_duration_s(&mut cfg, args.duration_s, &mut flags)?;
    if let Some(text) = &args.gauges {
        cfg.sensor.gauges = parse_gauges(text)?;
        flags.push(("--gauges", "sensor.gauges"));
    }
    if let Some(method) = args.method {
        cfg.ring.method = method;
    }
    validate_with_flags(&cfg, &flags)?;
    let out = args.out.or("runs/run");
    global.check_run_folder(&out)?;
    let bar = ResponseProgress::new(global.quiet, "ring response");
    let mut pipeline = if args.no_cache {
        Pipeline::default()
    } else {
        Pipeline::with_disk_cache(DiskCache::beside(&out))
    };
    let result = run_and_write(&mut pipeline, &cfg, &out, &|done, total| {
        bar.update(done, total)
    });
    bar.finish();
    let (_, summary) = result
        .map_err(|e| match e {
            epicyclic_report::Error::Engine(e) => naming_flags(e, &flags),
            other => other.into(),
        })
        .with_context(|| format!("run of {}", cfg.origin))?;
    if args.output.json {
        println!("{}", serde_json::to_string_pretty(&summary)?);
    } else {
        let hottest = summary.gauges.iter().max_by(|a, b| {
            a.max_tensile_microstrain
                .total_cmp(&b.max_tensile_microstrain)
        });
        if let Some(g) = hottest {
            println!(
                "{} gauge{}; largest tensile root strain {:.2} µε at tooth {} ({} method, {} modes, {} ring DOF)",
                summary.gauges.len(),
                if summary.gauges.len() == 1 { "" } else { "s" },
                g.max_tensile_microstrain,
                g.tooth,
                summary.method,
                summary.modes,
                summary.ring_dof
            );
        }
        let t = &summary.timing_s;
        println!(
            "timing: stiffness {:.2} s, dynamics {:.2} s ({}), ring modes {:.2} s, response {:.2} s, total {:.2} s",
            t.stiffness,
            t.dynamics,
            serde_json::to_value(summary.dynamics_source)?
                .as_str()
                .unwrap_or("computed"),
            t.ring_modes,
            t.response,
            t.total
        );
        println!("run folder: {}", out.display());
    }
    Ok(())
}
