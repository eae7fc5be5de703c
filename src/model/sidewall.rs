//! The sidewall foundation as spring–dashpot links (Section 3.3): per-unit-area constants
//! (Table 5) turned into nodal links on the ring, to ground (rigid wheel) or to the rim's bead
//! seat at the same angle (flexible wheel), plus the sidewall's mass split between the ring
//! edges and the rim ([`crate::config::Config::sidewall_mass`]).
//!
//! Placement ([`SidewallPlacement`]):
//! - `Edges` (the paper's model): the two edge node rows each carry half of the ring area's
//!   total, `k A_ring / 2` per edge, lumped along the edge by tributary length (the row sums of
//!   the consistent line integral of the linear edge shape functions);
//! - `Distributed` (the analytical ring of Section 2): every node by its tributary area
//!   (the row sums of `int N_i dA`);
//! - `Band`: the nodes of the outermost element column on each side by their tributary area
//!   within that column, each side scaled to half of the ring area's total (the sidewall
//!   joined to the belt over the shoulder's width rather than along a line).
//!
//! Either way the total stiffness is `k A_ring` with `A_ring = 2 pi R b` (mid-surface), so the
//! rigid-belt modes keep Eqs. 19, 21 and 22.

use crate::config::SidewallPlacement;
use crate::element::spring::{DirectionalConstants, SpringLink};
use crate::geometry::{self, cross, norm, sub, Vec3};
use crate::mesh::ShellMesh;

/// Per-unit-area sidewall constants (N/m3 and N s/m3).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SidewallConstants {
    /// k_3, k_theta, k_a (N/m3).
    pub stiffness: DirectionalConstants,
    /// c_3, c_theta, c_a (N s/m3).
    pub damping: DirectionalConstants,
}

/// Where a link's other end goes.
#[derive(Debug, Clone)]
pub enum SidewallAnchor<'a> {
    /// Ground (rigid wheel).
    Ground,
    /// The rim bead seats: for each ring edge (`edge_y_neg`, `edge_y_pos`), the global node
    /// numbers and coordinates of the bead-seat node ring it attaches to.
    BeadSeats {
        /// Bead seat nodes (global numbers) and coordinates on the `y < 0` side.
        y_neg: (&'a [usize], &'a [Vec3]),
        /// On the `y > 0` side.
        y_pos: (&'a [usize], &'a [Vec3]),
    },
}

/// Tributary area of every node of a shell mesh (row sums of `int N_i dA`, exact for
/// parallelograms: a quarter of each adjacent element's area).
pub fn tributary_areas(mesh: &ShellMesh) -> Vec<f64> {
    let mut a = vec![0.0; mesh.nodes.len()];
    for e in &mesh.elements {
        let x: Vec<Vec3> = e.nodes.iter().map(|&n| mesh.nodes[n]).collect();
        let area = quad_area(&x);
        for &n in &e.nodes {
            a[n] += 0.25 * area;
        }
    }
    a
}

/// Area of a (possibly warped) quad: half the norm of the diagonals' cross product.
pub fn quad_area(x: &[Vec3]) -> f64 {
    let d1 = sub(x[2], x[0]);
    let d2 = sub(x[3], x[1]);
    0.5 * norm(cross(d1, d2))
}

/// Tributary lengths of the nodes of a closed edge loop given in circumferential order.
pub fn closed_loop_tributary_lengths(points: &[Vec3]) -> Vec<f64> {
    let n = points.len();
    (0..n)
        .map(|i| {
            let prev = points[(i + n - 1) % n];
            let next = points[(i + 1) % n];
            0.5 * (norm(sub(points[i], prev)) + norm(sub(next, points[i])))
        })
        .collect()
}

/// The two bead-seat nodes bracketing angle `theta` and their linear weights.
fn interpolate_on_loop(theta: f64, nodes: &[usize], coords: &[Vec3]) -> Vec<(usize, f64)> {
    let tau = std::f64::consts::TAU;
    let mut by_angle: Vec<(f64, usize)> = nodes
        .iter()
        .zip(coords)
        .map(|(&n, c)| (geometry::theta_of(c), n))
        .collect();
    by_angle.sort_by(|a, b| a.0.total_cmp(&b.0));
    let k = by_angle.len();
    // first station with angle > theta (cyclically)
    let hi = by_angle.partition_point(|(t, _)| *t <= theta) % k;
    let lo = (hi + k - 1) % k;
    let (t_lo, n_lo) = by_angle[lo];
    let (t_hi, n_hi) = by_angle[hi];
    let span = (t_hi - t_lo).rem_euclid(tau);
    let off = (theta - t_lo).rem_euclid(tau);
    if span < 1e-12 || n_lo == n_hi {
        return vec![(n_lo, 1.0)];
    }
    let w_hi = (off / span).clamp(0.0, 1.0);
    let mut out = vec![(n_lo, 1.0 - w_hi), (n_hi, w_hi)];
    out.retain(|(_, w)| *w > 1e-14);
    out
}

/// Spring–dashpot links of the sidewall foundation on a ring mesh whose nodes are numbered
/// globally from `ring_offset`.
pub fn sidewall_links(
    ring: &ShellMesh,
    ring_offset: usize,
    edges: [&[usize]; 2],
    placement: SidewallPlacement,
    constants: &SidewallConstants,
    anchor: &SidewallAnchor<'_>,
) -> Vec<SpringLink> {
    // (ring node, area it represents, which edge side for the anchor: 0 = y_neg, 1 = y_pos)
    let mut shares: Vec<(usize, f64, usize)> = Vec::new();
    match placement {
        SidewallPlacement::Edges => {
            let total: f64 = tributary_areas(ring).iter().sum();
            for (side, edge) in edges.iter().enumerate() {
                let pts: Vec<Vec3> = edge.iter().map(|&n| ring.nodes[n]).collect();
                let lengths = closed_loop_tributary_lengths(&pts);
                let perimeter: f64 = lengths.iter().sum();
                for (&n, l) in edge.iter().zip(&lengths) {
                    shares.push((n, 0.5 * total * l / perimeter, side));
                }
            }
        }
        SidewallPlacement::Band => {
            // the elements of the outermost column on each side: those with an edge node
            let on_edge = |side: usize, n: usize| edges[side].contains(&n);
            let total: f64 = tributary_areas(ring).iter().sum();
            for side in 0..2 {
                let mut area = vec![0.0; ring.nodes.len()];
                for e in &ring.elements {
                    if e.nodes.iter().any(|&n| on_edge(side, n)) {
                        let x: Vec<Vec3> = e.nodes.iter().map(|&n| ring.nodes[n]).collect();
                        let a = quad_area(&x);
                        for &n in &e.nodes {
                            area[n] += 0.25 * a;
                        }
                    }
                }
                let band: f64 = area.iter().sum();
                for (n, &a) in area.iter().enumerate() {
                    if a > 0.0 {
                        shares.push((n, 0.5 * total * a / band, side));
                    }
                }
            }
        }
        SidewallPlacement::Distributed => {
            let areas = tributary_areas(ring);
            for (n, p) in ring.nodes.iter().enumerate() {
                let side = usize::from(p[1] > 0.0);
                shares.push((n, areas[n], side));
            }
        }
    }
    shares
        .into_iter()
        .map(|(n, area, side)| {
            let p = ring.nodes[n];
            let theta = geometry::theta_of(&p);
            let target = match anchor {
                SidewallAnchor::Ground => Vec::new(),
                SidewallAnchor::BeadSeats { y_neg, y_pos } => {
                    let (nodes, coords) = if side == 0 { y_neg } else { y_pos };
                    interpolate_on_loop(theta, nodes, coords)
                }
            };
            SpringLink {
                node: ring_offset + n,
                target,
                directions: geometry::cylindrical_frame(&p),
                stiffness: constants.stiffness.scaled(area),
                damping: constants.damping.scaled(area),
            }
        })
        .collect()
}

/// Nodal lumped masses (kg, translational): `on_ring` spread over the two ring edges and
/// `on_rim` over the two bead seats, half per side, each half by tributary length (the paper
/// splits the sidewall mass half and half, Section 3.3; the default split is
/// [`crate::config::Config::sidewall_mass`]'s: beads on the rim, the wall by its
/// kinetic-energy-consistent share). Returns `(global node, mass)` pairs; with no bead seats
/// the rim part is dropped (it sits on the rigid wheel).
pub fn sidewall_masses(
    ring: &ShellMesh,
    ring_offset: usize,
    edges: [&[usize]; 2],
    bead_seats: Option<[(&[usize], &[Vec3]); 2]>,
    on_ring: f64,
    on_rim: f64,
) -> Vec<(usize, f64)> {
    let mut out = Vec::new();
    let mut spread = |nodes: &[usize], pts: &[Vec3], mass: f64, offset: usize| {
        let lengths = closed_loop_tributary_lengths(pts);
        let perimeter: f64 = lengths.iter().sum();
        for (&n, l) in nodes.iter().zip(&lengths) {
            out.push((offset + n, mass * l / perimeter));
        }
    };
    if on_ring > 0.0 {
        for edge in edges {
            let pts: Vec<Vec3> = edge.iter().map(|&n| ring.nodes[n]).collect();
            spread(edge, &pts, 0.5 * on_ring, ring_offset);
        }
    }
    match bead_seats {
        Some(seats) if on_rim > 0.0 => {
            for (nodes, coords) in seats {
                spread(nodes, coords, 0.5 * on_rim, 0);
            }
        }
        _ => {}
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::mesh::ring::{ring_mesh, RingMeshParams, EDGE_Y_NEG, EDGE_Y_POS};
    use crate::mesh::ShellMaterial;

    fn ring() -> (ShellMesh, RingMeshParams) {
        let p = RingMeshParams {
            radius: 0.3,
            width: 0.2,
            thickness: 0.01,
            circumferential_elements: 40,
            axial_elements: 4,
            material: ShellMaterial {
                youngs_modulus: 1e8,
                poisson_ratio: 0.3,
                density: 1000.0,
            },
        };
        (ring_mesh(&p), p)
    }

    fn constants() -> SidewallConstants {
        SidewallConstants {
            stiffness: DirectionalConstants {
                radial: 9e6,
                tangential: 4.5e6,
                axial: 1.8e6,
            },
            damping: DirectionalConstants {
                radial: 885.0,
                tangential: 1222.0,
                axial: 227.0,
            },
        }
    }

    #[test]
    fn both_placements_carry_the_whole_ring_area() {
        let (m, _) = ring();
        let area: f64 = tributary_areas(&m).iter().sum();
        let edges = [m.node_set(EDGE_Y_NEG), m.node_set(EDGE_Y_POS)];
        for placement in [
            SidewallPlacement::Edges,
            SidewallPlacement::Distributed,
            SidewallPlacement::Band,
        ] {
            let links = sidewall_links(
                &m,
                0,
                edges,
                placement,
                &constants(),
                &SidewallAnchor::Ground,
            );
            let total_axial: f64 = links.iter().map(|l| l.stiffness.axial).sum();
            assert!(
                (total_axial / (1.8e6 * area) - 1.0).abs() < 1e-12,
                "{placement:?}"
            );
        }
        // the faceted mesh area is within the chord error of 2 pi R b
        let exact = std::f64::consts::TAU * 0.3 * 0.2;
        assert!((area / exact - 1.0).abs() < 3e-3);
    }

    #[test]
    fn bead_seat_interpolation_weights_sum_to_one_and_pick_neighbours() {
        let nodes: Vec<usize> = (100..136).collect();
        let coords: Vec<Vec3> = (0..36)
            .map(|k| geometry::point(0.2, std::f64::consts::TAU * k as f64 / 36.0, -0.08))
            .collect();
        let t = std::f64::consts::TAU * 5.25 / 36.0;
        let w = interpolate_on_loop(t, &nodes, &coords);
        assert_eq!(w.len(), 2);
        assert_eq!(w[0].0, 105);
        assert_eq!(w[1].0, 106);
        assert!((w[0].1 - 0.75).abs() < 1e-12 && (w[1].1 - 0.25).abs() < 1e-12);
        // wrap-around between the last and the first station
        let t = std::f64::consts::TAU * 35.5 / 36.0;
        let w = interpolate_on_loop(t, &nodes, &coords);
        assert_eq!((w[0].0, w[1].0), (135, 100));
        // exactly on a station
        let w = interpolate_on_loop(std::f64::consts::TAU * 7.0 / 36.0, &nodes, &coords);
        let sum: f64 = w.iter().map(|x| x.1).sum();
        assert!((sum - 1.0).abs() < 1e-12);
        assert!(w.iter().any(|&(n, wt)| n == 107 && (wt - 1.0).abs() < 1e-9));
    }

    #[test]
    fn sidewall_mass_is_split_half_and_half() {
        let (m, _) = ring();
        let edges = [m.node_set(EDGE_Y_NEG), m.node_set(EDGE_Y_POS)];
        let ring_only = sidewall_masses(&m, 0, edges, None, 1.0, 1.0);
        let sum: f64 = ring_only.iter().map(|x| x.1).sum();
        assert!((sum - 1.0).abs() < 1e-12);
        let seat_nodes: Vec<usize> = (500..520).collect();
        let seat_coords: Vec<Vec3> = (0..20)
            .map(|k| geometry::point(0.2, std::f64::consts::TAU * k as f64 / 20.0, 0.08))
            .collect();
        let both = sidewall_masses(
            &m,
            0,
            edges,
            Some([(&seat_nodes, &seat_coords), (&seat_nodes, &seat_coords)]),
            1.0,
            1.0,
        );
        let sum: f64 = both.iter().map(|x| x.1).sum();
        assert!((sum - 2.0).abs() < 1e-12);
    }
}
