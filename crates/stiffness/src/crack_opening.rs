//! Local compliance of an open root crack from linear-elastic fracture
//! mechanics: the crack faces open under the tooth's root bending moment and
//! the tooth turns about the cracked section as about a hinge (the "local
//! flexibility" of a cracked beam, Dimarogonas 1996, Eng. Fract. Mech.
//! 55:831; Chondros, Dimarogonas & Yao 1998, J. Sound Vib. 215:17).
//!
//! Energy balance of a crack growing by `da` across a face width `b` under a
//! force `P` (Irwin–Kies): `d(½ C P²)/da = b G`, with the plane-stress energy
//! release rate `G = K_I² / E`, so the compliance the crack adds is
//! `ΔC(a) = (2 b / E) ∫₀^a (K_I(s) / P)² ds`. The stress intensity factor is
//! that of a single-edge-cracked strip of width `W` carrying a moment `M` and
//! an axial force `N` at its mid-plane (Tada, Paris & Irwin, The Stress
//! Analysis of Cracks Handbook, 3rd ed. 2000, pp. 2.10 and 2.13):
//! `K_I = √(π s) [6 M F_M(s/W) / (b W²) + N F_N(s/W) / (b W)]`, both `F`
//! accurate to 0.5 % for any `s/W`, plus the part the fillet notch adds
//! (`notch`: the excess of the notch stress over the nominal, through the
//! half-plane edge-crack weight function, by superposition).

use crate::notch::FilletNotch;
use crate::simpson::simpson_weight;
use crate::weight_function::EdgeCrackWeightFunction;
use std::f64::consts::{FRAC_PI_2, PI};

/// Geometry factor `F_M(α)` of a single-edge-cracked strip in pure bending,
/// `K_I = σ_M √(π a) F_M(a/W)`, `σ_M = 6 M/(b W²)` (Tada et al. 2000 p. 2.13):
/// `F_M = √(tan β / β) [0.923 + 0.199 (1 − sin β)⁴] / cos β`, `β = π α / 2`.
pub fn edge_crack_bending_factor(relative_depth: f64) -> f64 {
    let beta = FRAC_PI_2 * relative_depth;
    let root = if beta > 0.0 {
        (beta.tan() / beta).sqrt()
    } else {
        1.0
    };
    root * (0.923 + 0.199 * (1.0 - beta.sin()).powi(4)) / beta.cos()
}

/// Geometry factor `F_N(α)` of a single-edge-cracked strip in tension (ends
/// free to turn), `K_I = σ_N √(π a) F_N(a/W)`, `σ_N = N/(b W)` (Tada et al.
/// 2000 p. 2.10): `F_N = √(tan β / β) [0.752 + 2.02 α + 0.37 (1 − sin β)³] / cos β`.
pub fn edge_crack_tension_factor(relative_depth: f64) -> f64 {
    let beta = FRAC_PI_2 * relative_depth;
    let root = if beta > 0.0 {
        (beta.tan() / beta).sqrt()
    } else {
        1.0
    };
    root * (0.752 + 2.02 * relative_depth + 0.37 * (1.0 - beta.sin()).powi(3)) / beta.cos()
}

/// The generalised forces a unit mesh force puts on the cracked section.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SectionLoad {
    /// Bending moment per newton of mesh force, m; positive opens the crack
    /// (tension on the cracked edge).
    pub moment_arm_m: f64,
    /// Axial force along the centreline per newton of mesh force; positive
    /// is tension.
    pub axial_per_n: f64,
}

/// Quadrature steps of the weight-function integral of the notch excess
/// (see [`EdgeCrackWeightFunction`]).
pub const NOTCH_WEIGHT_FUNCTION_STEPS: usize = 48;

/// Compliance added by an open edge crack of depth `crack_depth_m` (measured
/// square to the strip) in a strip of width `strip_width_m` and face width
/// `face_width_m` under `load`, along the mesh force, m/N:
/// `ΔC = (2 b / E) ∫₀^a K_I(s)² ds` per unit force (module docs), with
///
/// `K_I(s) = √(π s)/(b W) [6 m F_M(s/W)/W + n F_N(s/W)] + σ_0 K̂_notch(s)`,
///
/// `m`, `n` from `load`, `σ_0 = (6 m/W + n)/(b W)` the nominal stress at the
/// cracked edge and `K̂_notch` the half-plane weight-function integral
/// ([`crate::edge_crack_stress_intensity`]) of the fillet's excess stress
/// [`FilletNotch::excess_at`] — by superposition, the strip carrying the
/// nominal beam stress plus the notch excess confined within a few fillet
/// radii of the edge, where the back face does not matter. `notch = None`
/// is the plain strip. Where the axial compression would outweigh the
/// bending at the crack tip (`K_I < 0`) the crack is closed and adds
/// nothing there. Composite Simpson with `intervals` steps over the depth.
/// This is the opening of a crack into the tooth ([`crate::CrackPath`]).
pub fn crack_opening_compliance(
    crack_depth_m: f64,
    strip_width_m: f64,
    load: &SectionLoad,
    notch: Option<&FilletNotch>,
    youngs_modulus_pa: f64,
    face_width_m: f64,
    intervals: usize,
) -> f64 {
    let w = strip_width_m;
    let section = face_width_m * w;
    let edge_stress = nominal_stress(load, w, face_width_m, 0.0);
    let notch = notch.map(|n| (n, EdgeCrackWeightFunction::new(NOTCH_WEIGHT_FUNCTION_STEPS)));
    let stress_intensity = |s: f64| {
        let alpha = s / w;
        let strip = (PI * s).sqrt() / section
            * (6.0 * load.moment_arm_m * edge_crack_bending_factor(alpha) / w
                + load.axial_per_n * edge_crack_tension_factor(alpha));
        let notch_term = match &notch {
            Some((notch, wf)) => edge_stress * wf.stress_intensity(|x| notch.excess_at(x), s),
            None => 0.0,
        };
        strip + notch_term
    };
    energy_balance(
        crack_depth_m,
        stress_intensity,
        youngs_modulus_pa,
        face_width_m,
        intervals,
    )
}

/// Compliance added by an open crack of length `crack_length_m` running from
/// the fillet into the root and rim ([`crate::CrackPath::IntoRim`]), along
/// the mesh force, m/N: the same energy balance
/// `ΔC = (2 b / E) ∫₀^q K_I(s)² ds`, with `K_I` of an edge crack in a
/// half-plane under the stress the uncracked tooth carries across the crack
/// path (Bueckner's superposition with the weight function of
/// [`crate::edge_crack_stress_intensity`], Tada et al. 2000 part 8):
///
/// `σ(x) = [6 m (1 − 2x/W)/W + n]/(b W) + σ_0 e_notch(x)`,
///
/// the nominal beam stress of the section of width `W = strip_width_m` at
/// the crack start, `x` below the cracked surface, plus the notch excess
/// [`FilletNotch::excess_at`] (`σ_0` the nominal stress at the surface). The
/// crack follows the fillet normal, so the distance along it is the depth
/// below the surface; the rim behind the tooth root gives it no near back
/// face, hence the half-plane rather than the strip. `K_I < 0` (closed)
/// adds nothing: a contact low on a ring tooth, whose load line passes
/// close to the crack start, barely bends the crack open (on the
/// `wind-testbench` ring tooth a 4 mm crack adds 85–88 % to the tooth
/// compliance for a contact near the tip, 24 % for one 4.0 mm from the root
/// and 0.03 % for one 3.0 mm from it),
/// where the reduced section of a crack into the tooth would still soften
/// the tooth. Composite Simpson with `intervals` steps over the length.
pub fn rim_crack_opening_compliance(
    crack_length_m: f64,
    strip_width_m: f64,
    load: &SectionLoad,
    notch: Option<&FilletNotch>,
    youngs_modulus_pa: f64,
    face_width_m: f64,
    intervals: usize,
) -> f64 {
    let w = strip_width_m;
    let edge_stress = nominal_stress(load, w, face_width_m, 0.0);
    let wf = EdgeCrackWeightFunction::new(NOTCH_WEIGHT_FUNCTION_STEPS);
    let stress = |x: f64| {
        nominal_stress(load, w, face_width_m, x)
            + edge_stress * notch.map_or(0.0, |n| n.excess_at(x))
    };
    energy_balance(
        crack_length_m,
        |s| wf.stress_intensity(stress, s),
        youngs_modulus_pa,
        face_width_m,
        intervals,
    )
}

/// Nominal beam stress per newton of mesh force at depth `depth_m` below the
/// cracked surface of a section of width `w` and face width `b`:
/// `[6 m (1 − 2x/w)/w + n]/(b w)`, Pa/N.
fn nominal_stress(load: &SectionLoad, w: f64, b: f64, depth_m: f64) -> f64 {
    (6.0 * load.moment_arm_m * (1.0 - 2.0 * depth_m / w) / w + load.axial_per_n) / (b * w)
}

/// Irwin–Kies energy balance `ΔC = (2 b / E) ∫₀^a max(K_I(s), 0)² ds` for
/// the stress intensity `stress_intensity(s)` per newton (Pa·√m/N) of a
/// crack of depth `s`, by composite Simpson with about `intervals` steps; 0
/// for zero depth.
fn energy_balance(
    depth_m: f64,
    stress_intensity: impl Fn(f64) -> f64,
    youngs_modulus_pa: f64,
    face_width_m: f64,
    intervals: usize,
) -> f64 {
    if depth_m <= 0.0 {
        return 0.0;
    }
    let n = (intervals.max(2) + 1) & !1;
    let step = depth_m / n as f64;
    let sum: f64 = (0..=n)
        .map(|i| {
            let s = i as f64 * step;
            let k = if s > 0.0 {
                stress_intensity(s).max(0.0)
            } else {
                0.0
            };
            simpson_weight(i, n) * k * k
        })
        .sum();
    2.0 * face_width_m / youngs_modulus_pa * sum * step / 3.0
}

#[cfg(test)]
mod tests {
    use super::*;

    const E: f64 = 2.06e11;
    const B: f64 = 0.03;
    const W: f64 = 0.012;
    /// A fillet notch like the `wind-testbench` ring tooth's.
    const NOTCH: FilletNotch = FilletNotch {
        stress_concentration: 3.3,
        fillet_radius_m: 1.5e-3,
    };
    /// Root moment and axial compression per newton of a mesh force.
    const BENDING_AND_COMPRESSION: SectionLoad = SectionLoad {
        moment_arm_m: 4e-3,
        axial_per_n: -0.35,
    };

    fn bending(moment_arm_m: f64) -> SectionLoad {
        SectionLoad {
            moment_arm_m,
            axial_per_n: 0.0,
        }
    }

    /// `π (1.1215 σ b a)² / (E b)`: the compliance an edge crack of depth
    /// `a` adds to a half-plane under the uniform stress `σ` per newton
    /// (`K_I = 1.1215 σ √(π a)`, Tada et al. 2000 p. 8.1, and the energy
    /// balance `(2b/E) ∫₀^a K_I² ds`).
    fn half_plane_edge_crack(sigma_per_n: f64, a: f64) -> f64 {
        PI * (1.1215 * sigma_per_n * B * a).powi(2) / (E * B)
    }

    #[test]
    fn rim_crack_under_uniform_stress_is_the_half_plane_edge_crack_at_any_depth() {
        // Axial force only: uniform σ = n/(b W) across the path, whatever a/W.
        let tension = SectionLoad {
            moment_arm_m: 0.0,
            axial_per_n: 1.0,
        };
        for a in [1e-4, 2e-3, 6e-3] {
            let expected = half_plane_edge_crack(1.0 / (B * W), a);
            let got = rim_crack_opening_compliance(a, W, &tension, None, E, B, 64);
            assert!(
                (got / expected - 1.0).abs() < 2e-3,
                "a = {a}: {got} vs {expected}"
            );
        }
    }

    #[test]
    fn shallow_crack_matches_the_half_plane_edge_crack() {
        // a ≪ W: the crack sees the edge stress σ = 6 m/(b W²) + n/(b W) per
        // newton, K_I = 1.1215 σ √(π a) (edge crack in a half-plane, Tada et
        // al. 2000 p. 8.1), so ΔC = (2b/E) ∫ K² ds = π (1.1215 σ b a)² / (E b).
        let a = 1e-3 * W;
        for load in [
            bending(4e-3),
            SectionLoad {
                moment_arm_m: 4e-3,
                axial_per_n: -0.35,
            },
            SectionLoad {
                moment_arm_m: 0.0,
                axial_per_n: 1.0,
            },
        ] {
            let sigma = (6.0 * load.moment_arm_m / W + load.axial_per_n) / (B * W);
            let expected = half_plane_edge_crack(sigma, a);
            let got = crack_opening_compliance(a, W, &load, None, E, B, 64);
            assert!(
                (got / expected - 1.0).abs() < 2e-3,
                "{load:?}: {got} vs {expected}"
            );
        }
    }

    #[test]
    fn pure_bending_matches_the_handbook_rotation_due_to_the_crack() {
        // Tada, Paris & Irwin (2000) p. 2.13, single-edge-cracked strip in
        // pure bending: the rotation the crack adds is θ = 24 M V(α)/(E b W²)
        // with V = (α/(1 − α))² (5.93 − 19.69α + 37.14α² − 35.84α³ + 13.12α⁴),
        // a fit of its own, independent of the F_M above. Under the moment
        // m·P the load point moves θ·m, so ΔC = 24 m² V/(E b W²). The two
        // fits agree within 2.3 % up to a/W = 0.5 (3.2 % at 0.6).
        let m = 5e-3;
        for alpha in [0.05f64, 0.1, 0.2, 0.3, 0.4, 0.5] {
            let v = (alpha / (1.0 - alpha)).powi(2)
                * (5.93 - 19.69 * alpha + 37.14 * alpha.powi(2) - 35.84 * alpha.powi(3)
                    + 13.12 * alpha.powi(4));
            let expected = 24.0 * m * m * v / (E * B * W * W);
            let got = crack_opening_compliance(alpha * W, W, &bending(m), None, E, B, 400);
            let error = got / expected - 1.0;
            assert!(error.abs() < 0.03, "α = {alpha}: {:.2} %", 100.0 * error);
        }
    }

    #[test]
    fn shallow_crack_in_a_notch_sees_the_peak_stress() {
        // a ≪ ρ_F: the crack sees the uniform peak stress Y_S σ_0, so the
        // half-plane edge crack (Tada et al. 2000 p. 8.1) gives Y_S² times
        // the plain value π (1.1215 σ_0 b a)² / (E b).
        let notch = FilletNotch {
            stress_concentration: 2.6,
            fillet_radius_m: 1.5e-3,
        };
        let a = 1e-3 * notch.fillet_radius_m;
        let load = BENDING_AND_COMPRESSION;
        let sigma_0 = (6.0 * load.moment_arm_m / W + load.axial_per_n) / (B * W);
        let expected = half_plane_edge_crack(2.6 * sigma_0, a);
        let got = crack_opening_compliance(a, W, &load, Some(&notch), E, B, 64);
        assert!((got / expected - 1.0).abs() < 3e-3, "{got} vs {expected}");
        // Deeper, the excess fades: the notch adds less than Y_S² − 1.
        let deep = 0.3 * W;
        let plain = crack_opening_compliance(deep, W, &load, None, E, B, 200);
        let notched = crack_opening_compliance(deep, W, &load, Some(&notch), E, B, 200);
        assert!(notched > plain && notched < 2.6f64.powi(2) * plain);
    }

    #[test]
    fn notch_weight_function_steps_are_converged() {
        // Doubling the weight-function steps changes the notch K_I by < 0.01 %
        // from a hundredth to ten fillet radii.
        let notch = NOTCH;
        for depth_in_radii in [0.01, 0.3, 1.0, 3.0, 10.0] {
            let a = depth_in_radii * notch.fillet_radius_m;
            let excess = |x: f64| notch.excess_at(x);
            let k = crate::edge_crack_stress_intensity(excess, a, NOTCH_WEIGHT_FUNCTION_STEPS);
            let fine =
                crate::edge_crack_stress_intensity(excess, a, 2 * NOTCH_WEIGHT_FUNCTION_STEPS);
            let change = fine / k - 1.0;
            println!("a/ρ = {depth_in_radii}: {change:.2e}");
            assert!(change.abs() < 1e-3, "a/ρ = {depth_in_radii}: {k} -> {fine}");
        }
    }

    #[test]
    fn closed_crack_and_zero_depth_add_nothing() {
        let compressed = SectionLoad {
            moment_arm_m: 0.0,
            axial_per_n: -1.0,
        };
        assert_eq!(
            crack_opening_compliance(2e-3, W, &compressed, None, E, B, 64),
            0.0
        );
        assert_eq!(
            crack_opening_compliance(0.0, W, &bending(4e-3), None, E, B, 64),
            0.0
        );
    }

    #[test]
    fn opening_grows_with_depth_and_converges_in_the_steps() {
        let load = BENDING_AND_COMPRESSION;
        let mut last = 0.0;
        for k in 1..=8 {
            let a = 0.1 * k as f64 * W;
            let coarse = crack_opening_compliance(a, W, &load, None, E, B, 200);
            let fine = crack_opening_compliance(a, W, &load, None, E, B, 400);
            assert!(coarse > last, "a/W = {}: {coarse} !> {last}", a / W);
            assert!((fine / coarse - 1.0).abs() < 1e-4, "a/W = {}", a / W);
            last = coarse;
        }
    }

    #[test]
    fn shallow_rim_crack_matches_the_crack_into_the_tooth() {
        // a ≪ W, with and without the notch: the half-plane under the beam
        // stress and the strip of Tada et al. both tend to the edge crack
        // under the surface stress, so the two openings agree; deeper, the
        // strip's back face raises K and the two part.
        let notch = NOTCH;
        let load = BENDING_AND_COMPRESSION;
        for notch in [None, Some(&notch)] {
            let a = 0.005 * W;
            let rim = rim_crack_opening_compliance(a, W, &load, notch, E, B, 64);
            let tooth = crack_opening_compliance(a, W, &load, notch, E, B, 64);
            assert!((rim / tooth - 1.0).abs() < 5e-3, "{rim} vs {tooth}");
            let deep = 0.4 * W;
            let rim = rim_crack_opening_compliance(deep, W, &load, notch, E, B, 200);
            let tooth = crack_opening_compliance(deep, W, &load, notch, E, B, 200);
            assert!(rim < tooth, "{rim} !< {tooth}");
        }
    }

    #[test]
    fn rim_crack_opening_grows_with_length_and_converges_in_the_steps() {
        let notch = NOTCH;
        let load = BENDING_AND_COMPRESSION;
        let mut last = 0.0;
        for k in 1..=8 {
            let a = 0.1 * k as f64 * W;
            let coarse = rim_crack_opening_compliance(a, W, &load, Some(&notch), E, B, 200);
            let fine = rim_crack_opening_compliance(a, W, &load, Some(&notch), E, B, 400);
            assert!(coarse > last, "a/W = {}: {coarse} !> {last}", a / W);
            assert!((fine / coarse - 1.0).abs() < 1e-4, "a/W = {}", a / W);
            last = coarse;
        }
        let compressed = SectionLoad {
            moment_arm_m: 0.0,
            axial_per_n: -1.0,
        };
        assert_eq!(
            rim_crack_opening_compliance(2e-3, W, &compressed, None, E, B, 64),
            0.0
        );
    }

    #[test]
    fn geometry_factors_start_at_the_edge_crack_value() {
        // Both strip factors tend to the half-plane edge-crack 1.1215 as a/W → 0.
        assert!((edge_crack_bending_factor(0.0) - 1.1215).abs() < 1e-3);
        assert!((edge_crack_tension_factor(0.0) - 1.1215).abs() < 1e-3);
        // The Brown & Srawley polynomial for pure bending (Tada et al. 2000
        // p. 2.13, for a/W ≤ 0.6), a fit of its own: within 2.2 % of F_M.
        for alpha in [0.1f64, 0.2, 0.3, 0.4, 0.5, 0.6] {
            let polynomial = 1.122 - 1.40 * alpha + 7.33 * alpha.powi(2) - 13.08 * alpha.powi(3)
                + 14.0 * alpha.powi(4);
            let error = edge_crack_bending_factor(alpha) / polynomial - 1.0;
            assert!(error.abs() < 0.025, "a/W = {alpha}: {:.2} %", 100.0 * error);
        }
    }
}
