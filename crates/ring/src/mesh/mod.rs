//! Meshes of 8-node quadrilaterals: the mesh data structure, a node-merging
//! builder for mapped (structured) blocks, the plain-ring and toothed-ring
//! generators and the crack seam.

pub mod builder;
pub mod crack;
pub mod frame;
pub mod plain;
pub mod toothed;

pub use builder::{MeshBuilder, StructuredGrid};
pub use plain::PlainRingSpec;
pub use toothed::{CrackSpec, FlankSide, MeshDensity, ToothedRingMesh, ToothedRingSpec};

use crate::element::quad8::edge_shape_functions;
use crate::element::{QUAD8_EDGES, Quad8};
use std::collections::HashMap;

/// An edge of an element that lies on the mesh boundary.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct BoundaryEdge {
    /// Element index.
    pub element: usize,
    /// Local edge number (see [`QUAD8_EDGES`]).
    pub local_edge: usize,
}

/// The nearest boundary point to a query point.
#[derive(Debug, Clone, Copy)]
pub struct BoundaryPoint {
    /// Index into [`Mesh::boundary_edges`].
    pub edge: usize,
    /// Edge parameter r ∈ [−1, 1].
    pub r: f64,
    /// Position of the point in metres.
    pub position: [f64; 2],
    /// Unit tangent of the boundary at the point (element edge direction, counter-clockwise about the element).
    pub tangent: [f64; 2],
    /// Distance from the query point in metres.
    pub distance_m: f64,
}

/// A 2D mesh of 8-node serendipity quadrilaterals.
#[derive(Debug, Clone, PartialEq)]
pub struct Mesh {
    /// Node coordinates in metres.
    pub nodes: Vec<[f64; 2]>,
    /// Element connectivity in the node order of [`crate::element::quad8`].
    pub elements: Vec<[usize; 8]>,
    /// Edges on the boundary (those used by exactly one element).
    pub boundary_edges: Vec<BoundaryEdge>,
}

impl Mesh {
    /// Builds a mesh from nodes and elements and finds its boundary edges.
    pub fn new(nodes: Vec<[f64; 2]>, elements: Vec<[usize; 8]>) -> Self {
        let mut count: HashMap<(usize, usize, usize), (usize, BoundaryEdge)> = HashMap::new();
        for (e, conn) in elements.iter().enumerate() {
            for (local_edge, edge) in QUAD8_EDGES.iter().enumerate() {
                let a = conn[edge[0]];
                let b = conn[edge[2]];
                let key = (a.min(b), conn[edge[1]], a.max(b));
                count.entry(key).and_modify(|c| c.0 += 1).or_insert((
                    1,
                    BoundaryEdge {
                        element: e,
                        local_edge,
                    },
                ));
            }
        }
        let mut boundary_edges: Vec<BoundaryEdge> = count
            .into_values()
            .filter(|c| c.0 == 1)
            .map(|c| c.1)
            .collect();
        boundary_edges.sort_by_key(|b| (b.element, b.local_edge));
        Mesh {
            nodes,
            elements,
            boundary_edges,
        }
    }

    /// Number of degrees of freedom (two per node).
    pub fn dof_count(&self) -> usize {
        2 * self.nodes.len()
    }

    /// The geometry of element `e`.
    pub fn element(&self, e: usize) -> Quad8 {
        Quad8 {
            coords: self.elements[e].map(|n| self.nodes[n]),
        }
    }

    /// Global node numbers (start, mid, end) of a boundary edge.
    pub fn edge_nodes(&self, edge: &BoundaryEdge) -> [usize; 3] {
        QUAD8_EDGES[edge.local_edge].map(|l| self.elements[edge.element][l])
    }

    /// Position and tangent (d x / d r) on a boundary edge at parameter r.
    pub fn edge_point(&self, edge: &BoundaryEdge, r: f64) -> ([f64; 2], [f64; 2]) {
        let nodes = self.edge_nodes(edge).map(|n| self.nodes[n]);
        let n = edge_shape_functions(r);
        let dn = [r - 0.5, -2.0 * r, r + 0.5];
        let mut p = [0.0; 2];
        let mut t = [0.0; 2];
        for k in 0..3 {
            p[0] += n[k] * nodes[k][0];
            p[1] += n[k] * nodes[k][1];
            t[0] += dn[k] * nodes[k][0];
            t[1] += dn[k] * nodes[k][1];
        }
        (p, t)
    }

    /// Nearest point of the mesh boundary to `query` (sampling each edge, then
    /// refining the edge parameter by golden-section search on the four best
    /// candidate edges).
    pub fn nearest_boundary_point(&self, query: [f64; 2]) -> Option<BoundaryPoint> {
        self.nearest_boundary_points(query, 0.0).into_iter().next()
    }

    /// All refined candidate boundary points within `tie_m` of the nearest one,
    /// nearest first (a point on a node shared by two edges gives both).
    ///
    /// Only edges that can be among the four best candidates are sampled: an
    /// edge's three nodes lie on it (its samples at r = −1, 0, 1), so the
    /// fourth-smallest nearest-node distance over all edges bounds the fourth
    /// best sampled distance from above; a quadratic edge lies inside the
    /// triangle of its Bézier control points (the end nodes and
    /// 2·mid − (start + end)/2), so the distance to that triangle's bounding
    /// box bounds its samples from below. Edges whose lower bound exceeds the
    /// upper one cannot be chosen and are skipped, which leaves the result
    /// exactly that of sampling every edge.
    pub fn nearest_boundary_points(&self, query: [f64; 2], tie_m: f64) -> Vec<BoundaryPoint> {
        let dist2 = |p: [f64; 2]| (p[0] - query[0]).powi(2) + (p[1] - query[1]).powi(2);
        let nodes_of = |edge: &BoundaryEdge| self.edge_nodes(edge).map(|n| self.nodes[n]);
        let mut nearest_node: Vec<f64> = self
            .boundary_edges
            .iter()
            .map(|edge| {
                nodes_of(edge)
                    .into_iter()
                    .map(dist2)
                    .fold(f64::INFINITY, f64::min)
            })
            .collect();
        let upper = if nearest_node.len() > 4 {
            *nearest_node
                .select_nth_unstable_by(3, |a, b| a.total_cmp(b))
                .1
        } else {
            f64::INFINITY
        };
        let below_upper = |edge: &BoundaryEdge| {
            let [a, m, b] = nodes_of(edge);
            let control = [
                2.0 * m[0] - 0.5 * (a[0] + b[0]),
                2.0 * m[1] - 0.5 * (a[1] + b[1]),
            ];
            let gap = |axis: usize| {
                let low = a[axis].min(b[axis]).min(control[axis]);
                let high = a[axis].max(b[axis]).max(control[axis]);
                (low - query[axis]).max(query[axis] - high).max(0.0)
            };
            gap(0).powi(2) + gap(1).powi(2) <= upper
        };
        let mut candidates: Vec<(usize, f64, f64)> = self
            .boundary_edges
            .iter()
            .enumerate()
            .filter(|(_, edge)| below_upper(edge))
            .map(|(i, edge)| {
                (0..=8)
                    .map(|k| {
                        let r = -1.0 + 0.25 * k as f64;
                        (i, r, dist2(self.edge_point(edge, r).0))
                    })
                    .fold(
                        (i, 0.0, f64::INFINITY),
                        |a, b| if b.2 < a.2 { b } else { a },
                    )
            })
            .collect();
        candidates.sort_by(|a, b| a.2.total_cmp(&b.2));
        let mut refined: Vec<BoundaryPoint> = candidates
            .iter()
            .take(4)
            .map(|&(i, r0, _)| {
                let edge = self.boundary_edges[i];
                let (mut lo, mut hi) = ((r0 - 0.25).max(-1.0), (r0 + 0.25).min(1.0));
                let g = 0.618_033_988_749_894_9;
                for _ in 0..60 {
                    let a = hi - g * (hi - lo);
                    let b = lo + g * (hi - lo);
                    if dist2(self.edge_point(&edge, a).0) < dist2(self.edge_point(&edge, b).0) {
                        hi = b;
                    } else {
                        lo = a;
                    }
                }
                let r = 0.5 * (lo + hi);
                let (position, t) = self.edge_point(&edge, r);
                let norm = t[0].hypot(t[1]);
                BoundaryPoint {
                    edge: i,
                    r,
                    position,
                    tangent: [t[0] / norm, t[1] / norm],
                    distance_m: dist2(position).sqrt(),
                }
            })
            .collect();
        refined.sort_by(|a, b| a.distance_m.total_cmp(&b.distance_m));
        let best = refined.first().map_or(0.0, |b| b.distance_m);
        refined.retain(|p| p.distance_m <= best + tie_m);
        refined
    }

    /// Indices of nodes whose distance from the origin is within `tolerance_m` of `radius_m`.
    pub fn nodes_at_radius(&self, radius_m: f64, tolerance_m: f64) -> Vec<usize> {
        (0..self.nodes.len())
            .filter(|&i| (self.nodes[i][0].hypot(self.nodes[i][1]) - radius_m).abs() <= tolerance_m)
            .collect()
    }

    /// Smallest element Jacobian determinant and the element where it occurs.
    pub fn worst_element(&self) -> (usize, f64) {
        (0..self.elements.len())
            .map(|e| (e, self.element(e).min_det_j()))
            .fold((0, f64::INFINITY), |a, b| if b.1 < a.1 { b } else { a })
    }

    /// Worst shape quality over the elements: the smallest ratio of an
    /// element's minimum Jacobian determinant to its mean (area / 4); 1 for
    /// parallelograms with straight edges, ≤ 0 for folded elements. Returns
    /// the element and the ratio.
    pub fn worst_jacobian_ratio(&self) -> (usize, f64) {
        (0..self.elements.len())
            .map(|e| {
                let q = self.element(e);
                (e, 4.0 * q.min_det_j() / q.area())
            })
            .fold((0, f64::INFINITY), |a, b| if b.1 < a.1 { b } else { a })
    }

    /// Element and natural coordinates (ξ, η) of an interior or boundary point,
    /// by Newton inversion of the element map in the elements whose bounding
    /// box contains it.
    pub fn locate(&self, point: [f64; 2]) -> Option<(usize, f64, f64)> {
        for (e, conn) in self.elements.iter().enumerate() {
            let (mut x0, mut x1, mut y0, mut y1) = (
                f64::INFINITY,
                f64::NEG_INFINITY,
                f64::INFINITY,
                f64::NEG_INFINITY,
            );
            for &n in conn {
                let p = self.nodes[n];
                x0 = x0.min(p[0]);
                x1 = x1.max(p[0]);
                y0 = y0.min(p[1]);
                y1 = y1.max(p[1]);
            }
            let pad = 1e-3 * ((x1 - x0) + (y1 - y0));
            if point[0] < x0 - pad
                || point[0] > x1 + pad
                || point[1] < y0 - pad
                || point[1] > y1 + pad
            {
                continue;
            }
            let q = self.element(e);
            let (mut xi, mut eta) = (0.0, 0.0);
            for _ in 0..30 {
                let p = q.position(xi, eta);
                let d = crate::element::quad8::shape_derivatives(xi, eta);
                let mut j = [[0.0; 2]; 2];
                for (di, c) in d.iter().zip(q.coords.iter()) {
                    j[0][0] += di[0] * c[0];
                    j[0][1] += di[1] * c[0];
                    j[1][0] += di[0] * c[1];
                    j[1][1] += di[1] * c[1];
                }
                let det = j[0][0] * j[1][1] - j[0][1] * j[1][0];
                let (rx, ry) = (point[0] - p[0], point[1] - p[1]);
                xi += (j[1][1] * rx - j[0][1] * ry) / det;
                eta += (-j[1][0] * rx + j[0][0] * ry) / det;
            }
            let p = q.position(xi, eta);
            let close = (p[0] - point[0]).hypot(p[1] - point[1]) < 1e-9 * (x1 - x0 + y1 - y0);
            if close && xi.abs() <= 1.0 + 1e-9 && eta.abs() <= 1.0 + 1e-9 {
                return Some((e, xi, eta));
            }
        }
        None
    }

    /// Displacement Σ N_i u_i at a point from the full-DOF vector, if the point is in the mesh.
    pub fn displacement_at(&self, point: [f64; 2], displacement: &[f64]) -> Option<[f64; 2]> {
        let (e, xi, eta) = self.locate(point)?;
        let n = crate::element::quad8::shape_functions(xi, eta);
        let mut u = [0.0; 2];
        for (ni, &node) in n.iter().zip(self.elements[e].iter()) {
            u[0] += ni * displacement[2 * node];
            u[1] += ni * displacement[2 * node + 1];
        }
        Some(u)
    }

    /// Total area ∫ dA of the mesh in m².
    pub fn area(&self) -> f64 {
        (0..self.elements.len())
            .map(|e| self.element(e).area())
            .sum()
    }
}
