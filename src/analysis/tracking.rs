//! Mode tracking across the runs of a design study: which mode of a run is which mode of the
//! nominal design.
//!
//! Sort order is no identity: two modes whose frequencies cross inside a sweep swap places in
//! the ascending table. A mode is instead followed by what does not change along a smooth path
//! of designs:
//!
//! - its **harmonic**: on the cyclic path the circumferential harmonic `n` of the block it was
//!   solved in is exact (`SystemBlock::harmonic`): modes of different harmonics are orthogonal
//!   for every design of the rotationally periodic tyre, so they can never be confused; on the
//!   3-D path the identified order `n` stands in for it;
//! - its **shape**: the Modal Assurance Criterion (Allemang & Brown 1982; Ewins, *Modal
//!   Testing*, 2nd ed., Eq. 8.3) between the run's and the nominal design's shapes in the
//!   block's own coordinates. A double mode of the axisymmetric tyre is a two-dimensional
//!   eigenspace, whose members are arbitrary combinations: it is compared as a subspace,
//!   `MAC = |A^T B|_F^2 / max(dim A, dim B)` with `A`, `B` orthonormal bases (the subspace
//!   MAC of `TyreSystem::match_complex`), which is 1 for the same plane and 0 for orthogonal
//!   ones;
//! - its **family** breaks ties: a candidate of the nominal mode's family scores
//!   [`FAMILY_BONUS`] more.
//!
//! Each nominal mode takes the best-scoring candidate of its harmonic, best pair first
//! (greedy assignment), as long as the MAC is at least the study's threshold.
//!
//! The shape vector of a mode is `[x / |x| sqrt(1 - e_air), p / |p| sqrt(e_air)]`: the block
//! structural field `x = V q_s` and pressure field `p = Phi_f q_f`, each normalized and weighted
//! by the square root of its energy share (`ModeId::energy_shares`), so the structure and the
//! air count by their share of the mode's energy whatever their units.

use serde::Serialize;

use super::modes::{group_modes, solve_modes, ModeEntry, SolvedModes};
use super::system::TyreSystem;
use crate::error::Result;
use crate::post::identify::ModeFamily;

/// Score added to a candidate of the nominal mode's family (a tie-breaker: MAC decides).
pub const FAMILY_BONUS: f64 = 0.05;

/// Relative frequency tolerance of the double-mode grouping (as `tyrering modes`).
const GROUPING_TOLERANCE: f64 = 1e-4;

/// The shape of one (possibly double) mode for tracking.
#[derive(Debug, Clone)]
pub struct GroupShape {
    /// The block's harmonic (cyclic path), or the identified order `n` (3-D path).
    pub harmonic: usize,
    /// Whether the harmonic is the exact one of a cyclic block.
    pub exact_harmonic: bool,
    /// Orthonormal basis of the mode's shape vectors (one per member of the group).
    pub basis: Vec<Vec<f64>>,
}

/// The mode table of one design with the shapes tracking needs.
#[derive(Debug, Clone)]
pub struct ModeSet {
    /// The table (double modes grouped), as `tyrering modes` gives it.
    pub entries: Vec<ModeEntry>,
    /// The shape of every entry.
    pub shapes: Vec<GroupShape>,
    /// The block each entry's first member was solved in.
    pub blocks: Vec<usize>,
}

/// A nominal mode found in a run.
#[derive(Debug, Clone, Copy, Serialize, PartialEq)]
pub struct Match {
    /// Index of the run's entry.
    pub entry: usize,
    /// Its (subspace) MAC with the nominal mode.
    pub mac: f64,
}

/// The lowest `count` modes of a built system, grouped, with their shapes.
pub fn mode_set(system: &TyreSystem, count: usize, damped: bool) -> Result<ModeSet> {
    let solved = solve_modes(system, count, damped)?;
    Ok(mode_set_of(system, &solved))
}

/// The mode set of modes already solved on `system` ([`solve_modes`]).
pub fn mode_set_of(system: &TyreSystem, solved: &SolvedModes) -> ModeSet {
    let entries = group_modes(&solved.rows, GROUPING_TOLERANCE);
    let mut shapes = Vec::with_capacity(entries.len());
    let mut blocks = Vec::with_capacity(entries.len());
    for e in &entries {
        let members = &solved.modes[e.index - 1..e.index - 1 + e.multiplicity];
        let block = members[0].block;
        let harmonic = system.blocks[block].harmonic;
        let vectors: Vec<Vec<f64>> = members
            .iter()
            .map(|m| shape_vector(system, m.block, &m.q, m.id.energy_shares.air))
            .collect();
        shapes.push(GroupShape {
            harmonic: harmonic.unwrap_or(e.n),
            exact_harmonic: harmonic.is_some(),
            basis: orthonormal(&vectors),
        });
        blocks.push(block);
    }
    ModeSet {
        entries,
        shapes,
        blocks,
    }
}

/// The tracking vector of reduced coordinates `q` of a block (module docs).
fn shape_vector(system: &TyreSystem, block: usize, q: &[f64], air: f64) -> Vec<f64> {
    let b = &system.blocks[block];
    let ms = b.structural_size();
    let mut x = vec![0.0; b.basis.nrows()];
    for (j, &qj) in q.iter().enumerate().take(ms) {
        if qj != 0.0 {
            for (i, xi) in x.iter_mut().enumerate() {
                *xi += b.basis[(i, j)] * qj;
            }
        }
    }
    let mut p = Vec::new();
    if let Some(a) = &b.acoustic {
        p = vec![0.0; a.shapes.nrows()];
        for (k, &qk) in q[ms..].iter().enumerate().take(a.shapes.ncols()) {
            for (i, pi) in p.iter_mut().enumerate() {
                *pi += a.shapes[(i, k)] * qk;
            }
        }
    }
    let air = air.clamp(0.0, 1.0);
    let scale = |v: &mut Vec<f64>, w: f64| {
        let n = v.iter().map(|a| a * a).sum::<f64>().sqrt();
        let s = if n > 0.0 { w / n } else { 0.0 };
        v.iter_mut().for_each(|a| *a *= s);
    };
    scale(&mut x, (1.0 - air).sqrt());
    scale(&mut p, air.sqrt());
    x.extend(p);
    x
}

/// Modified Gram-Schmidt.
fn orthonormal(vectors: &[Vec<f64>]) -> Vec<Vec<f64>> {
    let mut basis: Vec<Vec<f64>> = Vec::new();
    for v in vectors {
        let mut v = v.clone();
        for b in &basis {
            let d: f64 = v.iter().zip(b).map(|(x, y)| x * y).sum();
            v.iter_mut().zip(b).for_each(|(x, y)| *x -= d * y);
        }
        let n = v.iter().map(|x| x * x).sum::<f64>().sqrt();
        if n > 1e-12 {
            v.iter_mut().for_each(|x| *x /= n);
            basis.push(v);
        }
    }
    basis
}

/// Subspace MAC of two groups (module docs); 0 for shapes of different lengths (another
/// block layout).
pub fn subspace_mac(a: &GroupShape, b: &GroupShape) -> f64 {
    let d = a.basis.len().max(b.basis.len());
    if d == 0 {
        return 0.0;
    }
    let mut s = 0.0;
    for u in &a.basis {
        for v in &b.basis {
            if u.len() != v.len() {
                return 0.0;
            }
            let c: f64 = u.iter().zip(v).map(|(x, y)| x * y).sum();
            s += c * c;
        }
    }
    s / d as f64
}

/// For every mode of `nominal`, the mode of `run` that is the same mode (module docs), or
/// `None` when no mode of its harmonic reaches `min_mac`.
pub fn track(nominal: &ModeSet, run: &ModeSet, min_mac: f64) -> Vec<Option<Match>> {
    let mut candidates: Vec<(f64, usize, usize, f64)> = Vec::new();
    for (i, (ne, ns)) in nominal.entries.iter().zip(&nominal.shapes).enumerate() {
        for (j, (re, rs)) in run.entries.iter().zip(&run.shapes).enumerate() {
            if ns.harmonic != rs.harmonic || ns.exact_harmonic != rs.exact_harmonic {
                continue;
            }
            let mac = subspace_mac(ns, rs);
            if mac < min_mac {
                continue;
            }
            let bonus = if same_family(ne.family, re.family) {
                FAMILY_BONUS
            } else {
                0.0
            };
            candidates.push((mac + bonus, i, j, mac));
        }
    }
    candidates.sort_by(|a, b| b.0.total_cmp(&a.0).then(a.1.cmp(&b.1)).then(a.2.cmp(&b.2)));
    let mut out: Vec<Option<Match>> = vec![None; nominal.entries.len()];
    let mut used = vec![false; run.entries.len()];
    for (_, i, j, mac) in candidates {
        if out[i].is_none() && !used[j] {
            out[i] = Some(Match { entry: j, mac });
            used[j] = true;
        }
    }
    out
}

fn same_family(a: ModeFamily, b: ModeFamily) -> bool {
    a == b
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::analysis::modal::EnergyShares;

    fn entry(label: &str, family: ModeFamily, f: f64) -> ModeEntry {
        ModeEntry {
            index: 1,
            label: label.into(),
            family,
            n: 0,
            a: 0,
            frequency_hz: f,
            multiplicity: 1,
            residual: 0.0,
            damped_frequency_hz: None,
            damping_ratio: None,
            energy: EnergyShares::default(),
        }
    }

    fn set(entries: Vec<(ModeEntry, Vec<f64>)>) -> ModeSet {
        ModeSet {
            shapes: entries
                .iter()
                .map(|(_, v)| GroupShape {
                    harmonic: 0,
                    exact_harmonic: true,
                    basis: orthonormal(std::slice::from_ref(v)),
                })
                .collect(),
            blocks: vec![0; entries.len()],
            entries: entries.into_iter().map(|(e, _)| e).collect(),
        }
    }

    #[test]
    fn crossing_modes_are_followed_by_shape_not_order() {
        let nominal = set(vec![
            (
                entry("axial", ModeFamily::Lateral, 45.0),
                vec![1.0, 0.1, 0.0],
            ),
            (
                entry("torsion", ModeFamily::Torsion, 70.0),
                vec![0.0, 0.1, 1.0],
            ),
        ]);
        // after the crossing the torsion mode is first in the table
        let run = set(vec![
            (
                entry("torsion", ModeFamily::Torsion, 70.0),
                vec![0.05, 0.0, 1.0],
            ),
            (
                entry("axial", ModeFamily::Lateral, 80.0),
                vec![1.0, 0.0, 0.05],
            ),
        ]);
        let m = track(&nominal, &run, 0.5);
        assert_eq!(m[0].map(|m| m.entry), Some(1));
        assert_eq!(m[1].map(|m| m.entry), Some(0));
        assert!(m[0].unwrap().mac > 0.98);
    }

    #[test]
    fn a_double_mode_is_compared_as_a_plane() {
        let a = GroupShape {
            harmonic: 2,
            exact_harmonic: true,
            basis: orthonormal(&[vec![1.0, 0.0, 0.0], vec![0.0, 1.0, 0.0]]),
        };
        // another basis of the same plane
        let b = GroupShape {
            harmonic: 2,
            exact_harmonic: true,
            basis: orthonormal(&[vec![1.0, 1.0, 0.0], vec![1.0, -1.0, 0.0]]),
        };
        assert!((subspace_mac(&a, &b) - 1.0).abs() < 1e-12);
        let c = GroupShape {
            harmonic: 2,
            exact_harmonic: true,
            basis: orthonormal(&[vec![0.0, 0.0, 1.0]]),
        };
        assert!(subspace_mac(&a, &c).abs() < 1e-12);
    }
}
