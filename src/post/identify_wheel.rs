//! Identification of the clamped wheel's modes (Table 2 of the paper, Fig. 4b): the
//! circumferential order `n` from a Fourier analysis of the rim's displacement, the type from
//! the dominant displacement component, and the double modes of the axisymmetric wheel
//! grouped.
//!
//! For each meridian station of the rim (rim nodes binned by their `(r, y)`), the radial,
//! tangential and axial displacements `u_c(theta_j)` at the station's `N` nodes are expanded in
//! the discrete Fourier series `c_n = (2 / N) sum_j u_c(theta_j) exp(-i n theta_j)` (`1 / N` for
//! `n = 0`); the power of order `n` is `sum_stations sum_c |c_n|^2 / 2` (`|c_0|^2` for `n = 0`),
//! and the mode's order is the `n` of largest power. Labels (the names of the paper's Table 2):
//!
//! | order | dominant rim motion | label |
//! |---|---|---|
//! | 0 | axial | `rim axial` |
//! | 0 | tangential | `rim torsion` |
//! | 0 | radial | `rim breathing` |
//! | 1 | axial (rocking about a diameter) | `rim pitch` |
//! | 1 | radial / tangential | `rim translation` |
//! | n >= 2 | any (ovalization, trefoil, ...) | `rim bending K`, `K = n - 1` |
//!
//! A second, higher family of the same order gets ` (family 2)` appended, and so on. Modes of
//! order `n >= 1` whose frequencies agree within a relative tolerance are one double mode.

use serde::Serialize;

use crate::geometry::{self, Vec3};

/// Identification of one mode shape.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct RimMotion {
    /// Circumferential order of largest power.
    pub order: usize,
    /// Share of that order in the total power (0..1).
    pub order_share: f64,
    /// Power of the radial, tangential and axial components at that order.
    pub component_power: [f64; 3],
}

/// A mode (or double mode) of the wheel with its label.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct WheelModeLabel {
    /// Group index, from 1 in ascending frequency.
    pub index: usize,
    /// Label, e.g. `rim bending 1`.
    pub label: String,
    /// Circumferential order.
    pub n: usize,
    /// Frequency (Hz): the mean of the group.
    pub frequency_hz: f64,
    /// 1, or 2 for a double mode.
    pub multiplicity: usize,
    /// Indices of the modes of the group (into the input list).
    pub modes: Vec<usize>,
}

/// Rim stations: rim nodes binned by `(r, y)`, with their angles.
#[derive(Debug, Clone)]
pub struct RimStations {
    stations: Vec<Vec<(usize, f64)>>,
}

impl RimStations {
    /// Bins `rim_nodes` of `nodes` into stations of equal `(r, y)` within `tolerance` (m).
    pub fn new(nodes: &[Vec3], rim_nodes: &[usize], tolerance: f64) -> RimStations {
        let mut keyed: Vec<((i64, i64), usize, f64)> = rim_nodes
            .iter()
            .map(|&n| {
                let p = &nodes[n];
                let r = geometry::radius_of(p);
                (
                    (
                        (r / tolerance).round() as i64,
                        (p[1] / tolerance).round() as i64,
                    ),
                    n,
                    geometry::theta_of(p),
                )
            })
            .collect();
        keyed.sort_by_key(|a| a.0);
        let mut stations: Vec<Vec<(usize, f64)>> = Vec::new();
        let mut last = None;
        for (k, n, t) in keyed {
            if last != Some(k) {
                stations.push(Vec::new());
                last = Some(k);
            }
            stations.last_mut().expect("pushed").push((n, t));
        }
        // a station needs enough nodes to resolve the orders
        stations.retain(|s| s.len() >= 8);
        RimStations { stations }
    }

    /// Number of stations.
    pub fn len(&self) -> usize {
        self.stations.len()
    }

    /// True when no station has enough nodes.
    pub fn is_empty(&self) -> bool {
        self.stations.is_empty()
    }

    /// Fourier analysis of the translations `u` (one per mesh node, global frame).
    pub fn analyse(&self, u: &[[f64; 3]], max_order: usize) -> RimMotion {
        let mut power = vec![[0.0f64; 3]; max_order + 1];
        for st in &self.stations {
            let nn = st.len() as f64;
            let top = max_order.min(st.len() / 2 - 1);
            // the cylindrical components of each station node's translation (the same for
            // every order: computed once per node)
            let cylindrical: Vec<(f64, [f64; 3])> = st
                .iter()
                .map(|&(node, t)| {
                    let e = [
                        geometry::radial(t),
                        geometry::circumferential(t),
                        geometry::AXIAL,
                    ];
                    let v = [0, 1, 2].map(|k| {
                        u[node][0] * e[k][0] + u[node][1] * e[k][1] + u[node][2] * e[k][2]
                    });
                    (t, v)
                })
                .collect();
            for (n, pw) in power.iter_mut().enumerate().take(top + 1) {
                let mut re = [0.0; 3];
                let mut im = [0.0; 3];
                for &(t, v) in &cylindrical {
                    let (c, s) = ((n as f64 * t).cos(), (n as f64 * t).sin());
                    for k in 0..3 {
                        re[k] += v[k] * c;
                        im[k] -= v[k] * s;
                    }
                }
                let scale = if n == 0 { 1.0 / nn } else { 2.0 / nn };
                let half = if n == 0 { 1.0 } else { 0.5 };
                for k in 0..3 {
                    pw[k] += half * scale * scale * (re[k] * re[k] + im[k] * im[k]);
                }
            }
        }
        let total: f64 = power.iter().map(|p| p.iter().sum::<f64>()).sum();
        let (order, best) = power
            .iter()
            .enumerate()
            .map(|(n, p)| (n, p.iter().sum::<f64>()))
            .fold((0, -1.0), |acc, x| if x.1 > acc.1 { x } else { acc });
        RimMotion {
            order,
            order_share: if total > 0.0 { best / total } else { 0.0 },
            component_power: power[order],
        }
    }
}

/// The Table 2 name of a rim motion (`rim bending K`, `rim pitch`, `rim axial`, ...).
pub fn base_label(m: &RimMotion) -> String {
    let [r, t, y] = m.component_power;
    match m.order {
        0 if y >= r && y >= t => "rim axial".into(),
        0 if t >= r => "rim torsion".into(),
        0 => "rim breathing".into(),
        1 if y >= r + t => "rim pitch".into(),
        1 => "rim translation".into(),
        n => format!("rim bending {}", n - 1),
    }
}

/// Groups and labels modes. `motions[i]` belongs to `frequencies_hz[i]` (ascending);
/// `double_tolerance` is the relative frequency difference below which two modes of the same
/// order `n >= 1` are one double mode (e.g. 0.01).
pub fn label_wheel_modes(
    frequencies_hz: &[f64],
    motions: &[RimMotion],
    double_tolerance: f64,
) -> Vec<WheelModeLabel> {
    let mut groups: Vec<WheelModeLabel> = Vec::new();
    let mut i = 0;
    while i < frequencies_hz.len() {
        let m = motions[i];
        let mut members = vec![i];
        if m.order >= 1 {
            // the partner of a double mode: the next mode of the same order within tolerance
            if let Some(j) = (i + 1..frequencies_hz.len())
                .take_while(|&j| {
                    (frequencies_hz[j] - frequencies_hz[i]).abs()
                        <= double_tolerance * frequencies_hz[i].abs()
                })
                .find(|&j| motions[j].order == m.order)
            {
                members.push(j);
            }
        }
        let f = members.iter().map(|&k| frequencies_hz[k]).sum::<f64>() / members.len() as f64;
        let base = base_label(&m);
        let family = groups
            .iter()
            .filter(|g| g.label == base || g.label.starts_with(&format!("{base} (family")))
            .count();
        let label = if family == 0 {
            base
        } else {
            format!("{base} (family {})", family + 1)
        };
        groups.push(WheelModeLabel {
            index: groups.len() + 1,
            label,
            n: m.order,
            frequency_hz: f,
            multiplicity: members.len(),
            modes: members.clone(),
        });
        // skip the partner (it may not be adjacent)
        i += 1;
        while i < frequencies_hz.len() && groups.iter().any(|g| g.modes.contains(&i)) {
            i += 1;
        }
    }
    groups
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::TAU;

    /// Two stations of 48 nodes, at (0.2, -0.05) and (0.2, 0.05).
    fn stations() -> (Vec<Vec3>, Vec<usize>) {
        let mut nodes = Vec::new();
        for y in [-0.05, 0.05] {
            for i in 0..48 {
                nodes.push(geometry::point(0.2, TAU * i as f64 / 48.0, y));
            }
        }
        let rim = (0..nodes.len()).collect();
        (nodes, rim)
    }

    fn field(nodes: &[Vec3], f: impl Fn(f64, f64) -> [f64; 3]) -> Vec<[f64; 3]> {
        // f(theta, y) -> (u_r, u_theta, u_y)
        nodes
            .iter()
            .map(|p| {
                let t = geometry::theta_of(p);
                let [ur, ut, uy] = f(t, p[1]);
                let (er, et) = (geometry::radial(t), geometry::circumferential(t));
                [ur * er[0] + ut * et[0], uy, ur * er[2] + ut * et[2]]
            })
            .collect()
    }

    #[test]
    fn synthetic_shapes_get_their_order_and_label() {
        let (nodes, rim) = stations();
        let st = RimStations::new(&nodes, &rim, 1e-4);
        assert_eq!(st.len(), 2);
        let cases: Vec<(Vec<[f64; 3]>, usize, &str)> = vec![
            (field(&nodes, |_, _| [0.0, 0.0, 1.0]), 0, "rim axial"),
            (field(&nodes, |_, _| [0.0, 1.0, 0.1]), 0, "rim torsion"),
            (
                field(&nodes, |t, y| [0.2 * y * t.cos(), 0.0, t.cos()]),
                1,
                "rim pitch",
            ),
            (
                field(&nodes, |t, _| [t.cos(), -t.sin(), 0.0]),
                1,
                "rim translation",
            ),
            (
                field(&nodes, |t, y| {
                    [
                        (2.0 * t + 0.3).cos(),
                        -0.5 * (2.0 * t + 0.3).sin(),
                        3.0 * y * (2.0 * t).cos(),
                    ]
                }),
                2,
                "rim bending 1",
            ),
            (
                field(&nodes, |t, _| [(3.0 * t).sin(), 0.0, 0.0]),
                3,
                "rim bending 2",
            ),
        ];
        for (u, n, label) in cases {
            let m = st.analyse(&u, 10);
            assert_eq!(m.order, n, "{label}");
            assert!(m.order_share > 0.99, "{label}: {}", m.order_share);
            assert_eq!(base_label(&m), label);
        }
    }

    #[test]
    fn double_modes_are_grouped_and_families_numbered() {
        let m = |order: usize, y: f64| RimMotion {
            order,
            order_share: 1.0,
            component_power: [1.0, 0.0, y],
        };
        let f = [
            166.0, 166.3, 209.0, 209.1, 368.0, 454.0, 454.2, 900.0, 901.0,
        ];
        let motions = [
            m(2, 0.0),
            m(2, 0.0),
            m(1, 5.0),
            m(1, 5.0),
            m(0, 5.0),
            m(3, 0.0),
            m(3, 0.0),
            m(2, 0.0),
            m(2, 0.0),
        ];
        let g = label_wheel_modes(&f, &motions, 0.01);
        let labels: Vec<(&str, usize)> = g
            .iter()
            .map(|x| (x.label.as_str(), x.multiplicity))
            .collect();
        assert_eq!(
            labels,
            vec![
                ("rim bending 1", 2),
                ("rim pitch", 2),
                ("rim axial", 1),
                ("rim bending 2", 2),
                ("rim bending 1 (family 2)", 2)
            ]
        );
        assert!((g[0].frequency_hz - 166.15).abs() < 1e-9);
        // an interleaved partner: orders 2, 3, 2 within tolerance
        let f = [100.0, 100.1, 100.2];
        let g = label_wheel_modes(&f, &[m(2, 0.0), m(3, 0.0), m(2, 0.0)], 0.01);
        assert_eq!(g.len(), 2);
        assert_eq!(g[0].modes, vec![0, 2]);
        assert_eq!(g[1].modes, vec![1]);
    }
}
