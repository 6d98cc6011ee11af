//! The straight root crack of a ring tooth and the re-mapped rim block of the
//! cracked sector that carries it as an open seam along one of its grid lines.
//!
//! Crack convention (shared with `epicyclic-stiffness`'s `RootCrack`): a
//! straight crack of length q (`depth_m`, measured along the crack path)
//! starting on the root fillet and running at angle ν (`angle_rad`) to the
//! tooth centreline, towards the centreline, so that it cuts q·sin ν across
//! the tooth section (ν = 90° is square to the centreline). In the ring the
//! crack runs from the fillet into the root and rim (away from the tooth
//! tip): on the lower fillet of an internal tooth the surface tangent makes
//! 40°–90° with the centreline, and a crack leaning towards the tip enters
//! the material only where ν exceeds that angle (for ν = 45° only as a 5°
//! sliver at the top of the lower fillet); the potential-energy model of the
//! stiffness crate runs its ring crack the same way (`CrackPath::IntoRim`).
//!
//! Mesh: the crack mouth is made a node of the cracked sector's lower-fillet
//! contour; node row b of every radial grid line of the sector's rim block
//! is moved by w(θ)·φ(τ_b)·V, where V is the crack tip's offset across the
//! mouth's radial line, φ is the hat function of the seam line's radial
//! parameter τ_b (0 at the fillet and the outer rim, 1 at the tip row, so its
//! kink lies on a node row) and w falls linearly in polar angle from 1 at the
//! mouth's grid line to 0 at the sector edges. The mouth's grid line then
//! runs exactly along the crack to the tip node and straight on to its outer
//! rim node; the sector edges, the outer rim and the fillet contour stay where
//! they were, so the sector still conforms with its neighbours and the tooth.

use super::builder::{geometric_parameters, graded_parameters, piecewise_parameters};
use super::toothed::FlankSide;
use crate::error::{RingError, require_positive};
use serde::{Deserialize, Serialize};
use std::f64::consts::FRAC_PI_2;

/// A straight root crack of a ring tooth, modelled as an open seam
/// (duplicated nodes on the two crack faces).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct CrackSpec {
    /// Cracked tooth (0-based).
    pub tooth: usize,
    /// Which fillet of the tooth the crack starts from.
    pub side: FlankSide,
    /// Where on the lower fillet it starts: 0 = root-circle end, 1 = split end
    /// (fillet parameter `fillet_position · split_fillet_parameter` of
    /// `Gear::fillet_point`).
    pub fillet_position: f64,
    /// Crack length q along its path in metres; 0 gives the healthy mesh exactly.
    pub depth_m: f64,
    /// Angle ν between the crack and the tooth centreline in radians, in (0, π/2).
    pub angle_rad: f64,
}

impl CrackSpec {
    /// A crack of `depth_m` at `angle_deg` to the tooth centreline (validated
    /// when the ring is meshed).
    pub fn new(
        tooth: usize,
        side: FlankSide,
        fillet_position: f64,
        depth_m: f64,
        angle_deg: f64,
    ) -> Self {
        CrackSpec {
            tooth,
            side,
            fillet_position,
            depth_m,
            angle_rad: angle_deg.to_radians(),
        }
    }

    /// Checks the angle and the fillet position.
    pub(super) fn validate(&self, teeth: usize) -> Result<(), RingError> {
        if self.tooth >= teeth {
            return Err(RingError::InvalidCount {
                field: "crack.tooth",
                value: self.tooth,
                allowed: format!("must be below the number of ring teeth {teeth}"),
            });
        }
        if !(self.fillet_position.is_finite() && (0.0..=1.0).contains(&self.fillet_position)) {
            return Err(RingError::InvalidValue {
                field: "crack.fillet_position",
                value: self.fillet_position,
                allowed: "must be in [0, 1] (0 = root-circle end of the fillet)".to_string(),
            });
        }
        if !(self.angle_rad.is_finite() && self.angle_rad > 0.0 && self.angle_rad < FRAC_PI_2) {
            return Err(RingError::InvalidValue {
                field: "crack.angle_deg",
                value: self.angle_rad.to_degrees(),
                allowed: "must be between 0 and 90 degrees (exclusive) to the tooth centreline"
                    .to_string(),
            });
        }
        require_positive("crack.depth_m", self.depth_m)?;
        Ok(())
    }

    /// Unit direction of the crack from its mouth in the tooth frame
    /// (centreline +y, tooth tip towards −y, right flank at x > 0).
    pub fn direction(&self) -> [f64; 2] {
        let (s, c) = self.angle_rad.sin_cos();
        match self.side {
            FlankSide::Right => [-s, c],
            FlankSide::Left => [s, c],
        }
    }
}

/// Number of lower-fillet elements between the root-circle end of the fillet
/// and the crack mouth (at least one on each side of a mouth inside the fillet).
pub(super) fn mouth_index(crack: &CrackSpec, lower_fillet: usize) -> Result<usize, RingError> {
    let p = crack.fillet_position;
    let interior = p > 0.0 && p < 1.0;
    if interior && lower_fillet < 2 {
        return Err(RingError::InvalidCount {
            field: "mesh.lower_fillet",
            value: lower_fillet,
            allowed: "a crack inside the fillet needs at least 2 lower-fillet elements".to_string(),
        });
    }
    let along = (p * lower_fillet as f64).round() as usize;
    Ok(if interior {
        along.clamp(1, lower_fillet - 1)
    } else {
        along
    })
}

/// Lower-fillet parameters (fraction of the lower fillet from the segment's
/// start) with a node exactly at `mouth_fraction`, `before` elements ahead of it.
pub(super) fn fillet_parameters(elements: usize, before: usize, mouth_fraction: f64) -> Vec<f64> {
    if before == 0 || before == elements {
        return graded_parameters(elements, 1.0);
    }
    piecewise_parameters(
        &[0.0, mouth_fraction, 1.0],
        &[
            graded_parameters(before, 1.0),
            graded_parameters(elements - before, 1.0),
        ],
    )
}

/// The re-mapping of the cracked sector's rim block.
#[derive(Debug, Clone)]
pub(super) struct CrackLayout {
    /// Half-index of the seam grid line in the contour.
    pub column: usize,
    /// Half-index of the tip node along the seam.
    pub tip_row: usize,
    /// Radial grid parameters of the seam line (node at the tip).
    pub seam_parameters: Vec<f64>,
    /// Radial parameter τ of the tip.
    pub tip_parameter: f64,
    /// Offset of the tip across the mouth's radial line, m (tooth frame).
    pub offset_m: [f64; 2],
}

impl CrackLayout {
    /// Lays out the crack from `mouth` (a contour node at half-index
    /// `column`) in a rim of outer radius `ro` with `rim_rows` element rows;
    /// `edge_distance_m` is the distance from the mouth to the sector edge the
    /// crack leans towards and `first_element_m` the element length at the fillet.
    pub fn new(
        crack: &CrackSpec,
        mouth: [f64; 2],
        column: usize,
        ro: f64,
        rim_rows: usize,
        edge_distance_m: f64,
        first_element_m: f64,
    ) -> Result<Self, RingError> {
        if rim_rows < 2 {
            return Err(RingError::InvalidCount {
                field: "mesh.rim",
                value: rim_rows,
                allowed: "a cracked ring needs at least 2 elements through the rim".to_string(),
            });
        }
        let q = crack.depth_m;
        let d = crack.direction();
        let r_mouth = mouth[0].hypot(mouth[1]);
        let e_r = [mouth[0] / r_mouth, mouth[1] / r_mouth];
        let along = q * (d[0] * e_r[0] + d[1] * e_r[1]);
        let offset_m = [q * d[0] - along * e_r[0], q * d[1] - along * e_r[1]];
        let rim_below = ro - r_mouth;
        let tip_parameter = along / rim_below;
        if !(tip_parameter > 0.0 && tip_parameter < 0.9) {
            let max_q = 0.9 * rim_below * q / along.max(f64::MIN_POSITIVE);
            return Err(RingError::InvalidValue {
                field: "crack.depth_m",
                value: q,
                allowed: format!(
                    "must be below {max_q:.6} m: the crack tip must stay inside the inner 90 % \
                     of the {rim_below:.6} m of rim under the crack start"
                ),
            });
        }
        let across = offset_m[0].hypot(offset_m[1]);
        if across > 0.5 * edge_distance_m {
            return Err(RingError::InvalidValue {
                field: "crack.depth_m",
                value: q,
                allowed: format!(
                    "must be below {:.6} m at this angle: the crack may cut across the tooth \
                     root (q·sin ν) at most half the {edge_distance_m:.6} m from its start to \
                     the middle of the neighbouring root space",
                    q * 0.5 * edge_distance_m / across
                ),
            });
        }
        let crack_rows = rim_rows.div_ceil(2).clamp(1, rim_rows - 1);
        let rest_length = (rim_below - along).hypot(across);
        let seam_parameters = piecewise_parameters(
            &[0.0, tip_parameter, 1.0],
            &[
                geometric_parameters(crack_rows, first_element_m / q)
                    .iter()
                    .rev()
                    .map(|p| 1.0 - p)
                    .collect(),
                geometric_parameters(rim_rows - crack_rows, first_element_m / rest_length),
            ],
        );
        Ok(CrackLayout {
            column,
            tip_row: 2 * crack_rows,
            seam_parameters,
            tip_parameter,
            offset_m,
        })
    }

    /// Hat function φ(τ): 0 at the fillet and the outer rim, 1 at the tip.
    pub fn hat(&self, tau: f64) -> f64 {
        let t = self.tip_parameter;
        if tau <= t {
            tau / t
        } else {
            (1.0 - tau) / (1.0 - t)
        }
    }
}
