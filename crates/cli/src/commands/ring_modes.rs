//! `epicyclic ring-modes`: natural modes of the ring gear finite element model.

use super::Global;
use super::common::{
    FlagKeys, GearboxSource, JsonOutput, OutDir, RingModelOptions, naming_flags, parse_triple,
    validate_with_flags,
};
use anyhow::Context;
use clap::Args as ClapArgs;
use epicyclic::config::ring::PlainRingConfig;
use epicyclic::pipeline::ring_analysis::ring_modes;
use epicyclic_report::ring::write_ring_modes;

/// Options of `epicyclic ring-modes`.
#[derive(Debug, ClapArgs)]
pub struct RingModesArgs {
    #[command(flatten)]
    source: GearboxSource,
    /// Number of modes (sets ring.modes).
    #[arg(long)]
    modes: Option<usize>,
    /// Plain ring INNER_RADIUS_M,OUTER_RADIUS_M,WIDTH_M instead of the toothed ring (sets ring.plain_ring).
    #[arg(long, value_name = "INNER_M,OUTER_M,WIDTH_M")]
    plain_ring: Option<String>,
    #[command(flatten)]
    ring: RingModelOptions,
    /// Also write the stiffness K and mass M on the free DOFs (supports
    /// applied), as the eigensolver takes them, as the Matrix Market files
    /// stiffness.mtx and mass.mtx of the run folder.
    #[arg(long)]
    export_matrices: bool,
    #[command(flatten)]
    out: OutDir,
    #[command(flatten)]
    output: JsonOutput,
}

/// Runs the command.
pub fn run(args: RingModesArgs, global: &Global) -> anyhow::Result<()> {
    let mut cfg = args.source.load()?;
    let mut flags = FlagKeys::new();
    if let Some(modes) = args.modes {
        cfg.ring.modes = modes;
        flags.push(("--modes", "ring.modes"));
    }
    if let Some(text) = &args.plain_ring {
        let [inner_radius_m, outer_radius_m, width_m] = parse_triple("plain-ring", text)?;
        cfg.ring.plain_ring = Some(PlainRingConfig {
            inner_radius_m,
            outer_radius_m,
            width_m,
        });
        flags.push(("--plain-ring", "ring.plain_ring"));
    }
    args.ring.apply(&mut cfg, &mut flags)?;
    validate_with_flags(&cfg, &flags)?;
    let out = args.out.or("runs/ring-modes");
    global.check_run_folder(&out)?;
    let analysis = ring_modes(&cfg)
        .map_err(|e| naming_flags(e, &flags))
        .with_context(|| format!("ring modes of {}", cfg.origin))?;
    write_ring_modes(&cfg, &analysis, &out, args.export_matrices)?;
    let summary = &analysis.summary;
    if args.output.json {
        println!("{}", serde_json::to_string_pretty(summary)?);
    } else {
        println!(
            "{} DOF, {} modes ({} Lanczos steps)",
            summary.dof,
            summary.modes.len(),
            summary.lanczos_steps
        );
        for (i, m) in summary.modes.iter().enumerate() {
            println!(
                "{:3}  {:12.3} Hz  n = {}",
                i + 1,
                m.frequency_hz,
                m.nodal_diameters
            );
        }
        println!("written to {}", out.display());
    }
    Ok(())
}
