//! The run folders of the ring finite element model on its own: its modes
//! (`epicyclic ring-modes`: frequencies, nodal diameters, mode shapes as
//! VTK, and on request the stiffness and mass matrices as Matrix Market
//! files) and a static tooth load (`epicyclic ring-static`: displacement,
//! gauge strains, VTK and the deformed-mesh figure).

use crate::error::Error;
use crate::matrix_market;
use crate::output::{ArrayInfo, OutputDir};
use crate::plot::{DeformedMeshFigure, save_figure};
use epicyclic::config::Config;
use epicyclic::pipeline::ring_analysis::{RingModeAnalysis, RingStaticAnalysis};
use epicyclic_ring::RingModel;
use epicyclic_ring::io::vtk::{PointField, vtu_string};
use epicyclic_ring::mesh::ToothedRingMesh;
use std::path::Path;

/// Mode shapes written to `mode_shapes.vtu`.
const VTK_MODE_SHAPES: usize = 10;

/// Writes `frequencies_hz.npy`, `nodal_diameters.npy`, `mode_shapes.vtu`
/// (the first ten modes) and `summary.json` of `analysis` into `out`; with
/// `export_matrices` also `stiffness.mtx` and `mass.mtx`, the matrices the
/// eigensolver was given.
pub fn write_ring_modes(
    config: &Config,
    analysis: &RingModeAnalysis,
    out: &Path,
    export_matrices: bool,
) -> Result<(), Error> {
    let modes = &analysis.modes;
    let model = &analysis.elements.model;
    let count = modes.frequencies_hz.len();
    let mut dir = OutputDir::create(out)?;
    dir.write_config_echo(&config.to_toml_string()?)?;
    dir.write_array(
        ArrayInfo::new(
            "frequencies_hz",
            "Hz",
            "natural frequency of each ring mode, ascending",
        )
        .dimensions(&["mode"]),
        &[count],
        &modes.frequencies_hz,
    )?;
    let nd: Vec<i64> = modes.nodal_diameters.iter().map(|&n| n as i64).collect();
    dir.write_integer_array(
        ArrayInfo::new(
            "nodal_diameters",
            "",
            "dominant nodal-diameter number of each ring mode (0 for breathing)",
        )
        .dimensions(&["mode"]),
        &[count],
        &nd,
    )?;
    let fields: Vec<PointField> = modes
        .pairs
        .vectors
        .iter()
        .take(VTK_MODE_SHAPES)
        .enumerate()
        .map(|(i, v)| PointField {
            name: format!("mode_{}_{:.1}_hz", i + 1, modes.frequencies_hz[i]),
            components: 2,
            values: model.system.dofs.expand(v),
        })
        .collect();
    dir.write_bytes(
        "mode_shapes.vtu",
        vtu_string(&model.mesh, &fields).as_bytes(),
    )?;
    if export_matrices {
        write_system_matrices(&dir, model)?;
    }
    dir.finish(&analysis.summary)?;
    Ok(())
}

/// Writes the stiffness K (N/m) and consistent mass M (kg) of `model` on
/// its free degrees of freedom (supports applied: their springs are in K,
/// their fixed DOFs removed), as the eigensolver takes them, as the Matrix
/// Market files `stiffness.mtx` and `mass.mtx` of `dir`.
fn write_system_matrices(dir: &OutputDir, model: &RingModel) -> Result<(), Error> {
    let system = &model.system;
    let numbering = format!(
        "on the {} free DOFs of {} nodes: equations in node order, x then y, \
         fixed DOFs skipped",
        system.dofs.free_count,
        model.mesh.nodes.len()
    );
    for (name, matrix, what) in [
        ("stiffness.mtx", &system.stiffness, "stiffness K, N/m"),
        ("mass.mtx", &system.mass, "consistent mass M, kg"),
    ] {
        let comment = format!("ring finite element model: {what},\n{numbering}");
        matrix_market::write_symmetric(dir, name, matrix, &comment)?;
    }
    Ok(())
}

/// Writes `displacement.npy`, `gauge_microstrain.npy`, `ring_static.vtu`,
/// the deformed-mesh figure `deformed_mesh.png/svg` and `summary.json` of
/// `analysis` into `out`.
pub fn write_ring_static(
    config: &Config,
    analysis: &RingStaticAnalysis,
    out: &Path,
) -> Result<(), Error> {
    let model = &analysis.elements.model;
    let u = &analysis.displacement_m;
    let mut dir = OutputDir::create(out)?;
    dir.write_config_echo(&config.to_toml_string()?)?;
    dir.write_array(
        ArrayInfo::new(
            "displacement",
            "m",
            "static displacement (x, y) of each node of the ring mesh",
        )
        .dimensions(&["node", "component"]),
        &[model.mesh.nodes.len(), 2],
        u,
    )?;
    let strains: Vec<f64> = analysis
        .summary
        .gauges
        .iter()
        .map(|r| r.microstrain)
        .collect();
    dir.write_array(
        ArrayInfo::new(
            "gauge_microstrain",
            "1e-6",
            "static strain (µε) of each gauge, in the order of the gauges of summary.json",
        )
        .dimensions(&["gauge"]),
        &[strains.len()],
        &strains,
    )?;
    let field = PointField {
        name: "displacement".to_string(),
        components: 2,
        values: u.clone(),
    };
    dir.write_bytes(
        "ring_static.vtu",
        vtu_string(&model.mesh, &[field]).as_bytes(),
    )?;
    save_figure(
        &dir,
        "deformed_mesh",
        &deformed_figure(&analysis.toothed, model, u, analysis.summary.load.tooth - 1),
    )?;
    dir.finish(&analysis.summary)?;
    Ok(())
}

/// Element edges within ±2.5 pitches of the loaded tooth, undeformed and
/// deformed with the largest displacement drawn as 2 % of the window.
fn deformed_figure(
    ring: &ToothedRingMesh,
    model: &RingModel,
    u: &[f64],
    tooth: usize,
) -> DeformedMeshFigure {
    let centre = ring.to_global(tooth, [0.0, ring.gear.root_radius_m()]);
    let half = 2.5 * ring.gear.angular_pitch_rad() * ring.gear.root_radius_m();
    let window = (
        centre[0] - half,
        centre[0] + half,
        centre[1] - half,
        centre[1] + half,
    );
    let inside = |p: [f64; 2]| (p[0] - centre[0]).abs() < half && (p[1] - centre[1]).abs() < half;
    let u_max = u.chunks(2).map(|d| d[0].hypot(d[1])).fold(0.0, f64::max);
    let scale = if u_max > 0.0 {
        0.02 * 2.0 * half / u_max
    } else {
        0.0
    };
    let mut undeformed = Vec::new();
    let mut deformed = Vec::new();
    for conn in &model.mesh.elements {
        if !conn.iter().any(|&n| inside(model.mesh.nodes[n])) {
            continue;
        }
        for edge in epicyclic_ring::element::QUAD8_EDGES {
            let nodes = edge.map(|l| conn[l]);
            let curve = |s: f64| -> Vec<(f64, f64)> {
                (0..=6)
                    .map(|k| {
                        let r = -1.0 + k as f64 / 3.0;
                        let w = epicyclic_ring::element::quad8::edge_shape_functions(r);
                        let mut p = (0.0, 0.0);
                        for (n, wk) in nodes.iter().zip(w.iter()) {
                            let x = model.mesh.nodes[*n];
                            p.0 += wk * (x[0] + s * u[2 * n]);
                            p.1 += wk * (x[1] + s * u[2 * n + 1]);
                        }
                        p
                    })
                    .collect()
            };
            undeformed.push(curve(0.0));
            deformed.push(curve(scale));
        }
    }
    DeformedMeshFigure {
        title: format!(
            "Ring tooth {} under load, displacement ×{scale:.0}",
            tooth + 1
        ),
        undeformed,
        deformed,
        window,
    }
}
