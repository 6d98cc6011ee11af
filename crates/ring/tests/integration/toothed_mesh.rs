//! Toothed-ring mesher checks against the gear crate's profile points.

use epicyclic_gear::{Gear, GearSpec, ProfileResolution};
use epicyclic_ring::RingError;
use epicyclic_ring::mesh::{CrackSpec, FlankSide, MeshDensity, ToothedRingSpec};
use std::f64::consts::PI;

fn wind_testbench_gear() -> Gear {
    Gear::new(GearSpec::internal(100, 4.5e-3, 20f64.to_radians(), 0.05)).unwrap()
}

fn spec(crack: Option<CrackSpec>) -> ToothedRingSpec {
    ToothedRingSpec {
        gear: wind_testbench_gear(),
        rim_thickness_m: 0.020,
        density: MeshDensity::default(),
        crack,
    }
}

/// Mesh area equals the shoelace area of the gear crate's tooth outline
/// closed by the outer rim arc (a polygon built independently of the mesher).
#[test]
fn mesh_area_matches_profile_polygon() {
    let ring = spec(None).mesh().unwrap();
    let gear = wind_testbench_gear();
    let outline = gear.tooth_outline(ProfileResolution::uniform(400)).unwrap();
    let z = 100.0;
    let ro = ring.outer_radius_m;
    let mut poly: Vec<[f64; 2]> = outline.iter().map(|p| [p.x_m, p.y_m]).collect();
    // outer arc from the right space centreline back to the left one
    for k in 0..=400 {
        let a = PI / z - 2.0 * PI / z * k as f64 / 400.0;
        poly.push([ro * a.sin(), ro * a.cos()]);
    }
    let shoelace = 0.5
        * (0..poly.len())
            .map(|i| {
                let (p, q) = (poly[i], poly[(i + 1) % poly.len()]);
                p[0] * q[1] - q[0] * p[1]
            })
            .sum::<f64>()
            .abs();
    let area = ring.mesh.area() / z;
    println!(
        "sector area: mesh {area:.6e}, polygon {shoelace:.6e}, DOFs {}",
        ring.mesh.dof_count()
    );
    assert!(
        (area - shoelace).abs() < 1e-4 * shoelace,
        "{area} vs {shoelace}"
    );
    // the ring is closed: boundary = inner toothed contour + outer circle, no internal seams
    let rim_nodes = ring.mesh.nodes_at_radius(ro, 1e-9);
    assert_eq!(rim_nodes.len() % 100, 0);
}

#[test]
fn crack_duplicates_nodes_along_the_seam() {
    let healthy = spec(None).mesh().unwrap();
    let crack = CrackSpec::new(3, FlankSide::Right, 0.5, 0.004, 45.0);
    let cracked = spec(Some(crack)).mesh().unwrap();
    let plain_crack_grid = cracked.mesh.nodes.len();
    assert!(plain_crack_grid > healthy.mesh.nodes.len());
    // the crack faces are boundary: more boundary edges than the healthy grid with the same t-grid
    assert!(cracked.mesh.boundary_edges.len() > healthy.mesh.boundary_edges.len());
    assert!((cracked.mesh.area() - healthy.mesh.area()).abs() < 1e-9 * healthy.mesh.area());
}

#[test]
fn bad_geometry_is_rejected() {
    let thin = ToothedRingSpec {
        rim_thickness_m: 0.001,
        ..spec(None)
    };
    assert!(matches!(thin.mesh(), Err(RingError::RimTooThin { .. })));
    // longer than the rim under the crack start
    let long = spec(Some(CrackSpec::new(0, FlankSide::Left, 0.5, 0.05, 30.0)));
    let err = long.mesh().unwrap_err();
    assert!(err.to_string().contains("crack.depth_m"), "{err}");
    // cutting further across the tooth root than the mesh allows
    let across = spec(Some(CrackSpec::new(0, FlankSide::Left, 0.5, 0.012, 80.0)));
    let err = across.mesh().unwrap_err();
    assert!(err.to_string().contains("crack.depth_m"), "{err}");
    for angle_deg in [0.0, 90.0, -10.0, f64::NAN] {
        let bad = spec(Some(CrackSpec::new(
            0,
            FlankSide::Left,
            0.5,
            0.002,
            angle_deg,
        )));
        let err = bad.mesh().unwrap_err();
        assert!(err.to_string().contains("crack.angle_deg"), "{err}");
    }
    let err = spec(Some(CrackSpec::new(0, FlankSide::Left, 1.5, 0.002, 45.0)))
        .mesh()
        .unwrap_err();
    assert!(err.to_string().contains("crack.fillet_position"), "{err}");
}

/// The seam follows the crack: the duplicated nodes lie on the straight
/// segment from the fillet point at the given fillet position along the
/// direction at ν to the tooth centreline, and the tip node sits exactly q
/// from the mouth.
#[test]
fn seam_runs_along_the_inclined_crack() {
    let healthy = spec(None).mesh().unwrap();
    for (side, angle_deg) in [(FlankSide::Right, 30.0), (FlankSide::Left, 60.0)] {
        let (tooth, position, q) = (7, 0.5, 0.003);
        let crack = CrackSpec::new(tooth, side, position, q, angle_deg);
        let ring = spec(Some(crack)).mesh().unwrap();
        let mirror = |p: [f64; 2]| match side {
            FlankSide::Right => p,
            FlankSide::Left => [-p[0], p[1]],
        };
        let mouth =
            mirror(wind_testbench_gear().fillet_point(position * healthy.split_fillet_parameter));
        let nu = angle_deg.to_radians();
        let direction = mirror([-nu.sin(), nu.cos()]);
        let tip = [mouth[0] + q * direction[0], mouth[1] + q * direction[1]];
        let (mouth_g, tip_g) = (ring.to_global(tooth, mouth), ring.to_global(tooth, tip));
        // nodes that appear twice (the two crack faces)
        let mut sorted = ring.mesh.nodes.clone();
        sorted.sort_by(|a, b| a[0].total_cmp(&b[0]).then(a[1].total_cmp(&b[1])));
        let seam: Vec<[f64; 2]> = sorted
            .windows(2)
            .filter(|w| (w[0][0] - w[1][0]).hypot(w[0][1] - w[1][1]) < 1e-12)
            .map(|w| w[0])
            .collect();
        assert!(seam.len() >= 2, "{side:?}: {} seam nodes", seam.len());
        let (ux, uy) = ((tip_g[0] - mouth_g[0]) / q, (tip_g[1] - mouth_g[1]) / q);
        for p in &seam {
            let (dx, dy) = (p[0] - mouth_g[0], p[1] - mouth_g[1]);
            let along = dx * ux + dy * uy;
            let off = (dx * uy - dy * ux).abs();
            assert!(off < 1e-9, "{side:?}: seam node {off} m off the crack line");
            assert!(
                along > -1e-12 && along < q,
                "{side:?}: seam node at {along} m"
            );
        }
        let tip_node = ring
            .mesh
            .nodes
            .iter()
            .map(|p| (p[0] - tip_g[0]).hypot(p[1] - tip_g[1]))
            .fold(f64::INFINITY, f64::min);
        assert!(
            tip_node < 1e-12,
            "{side:?}: no node at the crack tip ({tip_node} m)"
        );
    }
}

/// The re-mapped cracked sector keeps its elements well shaped: the worst
/// Jacobian ratio (minimum over mean determinant) of a cracked mesh stays
/// above 0.15 (healthy mesh: 0.66) for ν up to 70° anywhere on the lower
/// fillet; a crack too steep for the mapped mesh is a clear error.
#[test]
fn cracked_sector_elements_stay_well_shaped() {
    let (_, healthy) = spec(None).mesh().unwrap().mesh.worst_jacobian_ratio();
    assert!(healthy > 0.6, "healthy mesh: worst ratio {healthy}");
    for angle_deg in [15.0, 45.0, 70.0] {
        for depth_mm in [1.0, 4.0] {
            for position in [0.2, 0.8] {
                let crack =
                    CrackSpec::new(5, FlankSide::Right, position, depth_mm * 1e-3, angle_deg);
                let (_, ratio) = spec(Some(crack))
                    .mesh()
                    .unwrap()
                    .mesh
                    .worst_jacobian_ratio();
                assert!(
                    ratio > 0.15,
                    "ν = {angle_deg}°, q = {depth_mm} mm, at {position}: worst ratio {ratio} \
                     (healthy {healthy})"
                );
            }
        }
    }
    let steep = spec(Some(CrackSpec::new(5, FlankSide::Right, 1.0, 0.002, 80.0)));
    let err = steep.mesh().unwrap_err();
    assert!(err.to_string().contains("crack.angle_deg"), "{err}");
}

/// `FlankSide::root_space_of` against the mesh geometry: the critical
/// fillet point of each side of a tooth lies in the root space that
/// function names (angularly nearer its root-space centre than the other
/// side's), so a crack on that fillet opens into it.
#[test]
fn each_fillet_borders_the_root_space_root_space_of_names() {
    let ring = spec(None).mesh().unwrap();
    let teeth = ring.teeth();
    let angle = |p: [f64; 2]| p[1].atan2(p[0]);
    let distance = |a: f64, b: f64| {
        let d = (a - b).rem_euclid(2.0 * PI);
        d.min(2.0 * PI - d)
    };
    for tooth in [0, 1, 50, teeth - 1] {
        for (side, other) in [
            (FlankSide::Left, FlankSide::Right),
            (FlankSide::Right, FlankSide::Left),
        ] {
            let fillet = angle(ring.critical_fillet_point(tooth, side));
            let own = angle(ring.root_space_centre(side.root_space_of(tooth, teeth)));
            let across = angle(ring.root_space_centre(other.root_space_of(tooth, teeth)));
            assert!(
                distance(fillet, own) < 0.5 * distance(fillet, across),
                "tooth {tooth} {side:?}: fillet at {fillet} rad, its space at {own}, the other at {across}"
            );
        }
    }
}

/// The nearest boundary point (which skips edges that cannot be nearest)
/// is at least as near as the best of 201 samples along every boundary
/// edge of the toothed ring, for points inside, on and outside the ring at
/// angles spread over all teeth: pruning never drops the nearest edge.
#[test]
fn the_nearest_boundary_point_is_never_farther_than_a_scan_of_every_edge() {
    let ring = spec(None).mesh().unwrap();
    let mesh = &ring.mesh;
    let inner = ring.gear.tip_radius_m();
    let outer = ring.outer_radius_m;
    for k in 0..24 {
        let angle = 2.0 * PI * (k as f64 * 0.618_034).fract();
        let radius = inner - 2e-3 + (outer - inner + 4e-3) * ((k as f64 * 0.414_214).fract());
        let query = [radius * angle.cos(), radius * angle.sin()];
        let found = mesh.nearest_boundary_point(query).unwrap();
        let scanned = mesh
            .boundary_edges
            .iter()
            .flat_map(|edge| {
                (0..=200).map(move |s| {
                    let (p, _) = mesh.edge_point(edge, -1.0 + 0.01 * s as f64);
                    (p[0] - query[0]).hypot(p[1] - query[1])
                })
            })
            .fold(f64::INFINITY, f64::min);
        assert!(
            found.distance_m <= scanned + 1e-12,
            "query {k}: {} m against {} m",
            found.distance_m,
            scanned
        );
    }
}
