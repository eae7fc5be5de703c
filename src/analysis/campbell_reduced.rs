//! The Campbell diagram from a reduced model in the spin (`tyrering campbell`, the default;
//! `--per-speed` runs [`super::campbell::campbell_analysis`], a whole analysis per speed;
//! `docs/rotation.md`, "Cost").
//!
//! Per block (one harmonic on the cyclic path), the equations of the spinning tyre in the
//! co-rotating frame (`crate::model::rotation`) depend on the spin `Omega` only through
//!
//! - the tangent `K_T(Omega)` of the prestate: the centrifugal body force `Omega^2 M_c (X + u)`
//!   is a load of the nonlinear prestate (its hoop tension is the `rho h R^2 Omega^2` term of
//!   the paper's Eq. A.4) and `-Omega^2 M_c` is its load stiffness (spin softening). Both are
//!   proportional to `s = Omega^2`, so `K_T` is an analytic function of `s`, affine up to the
//!   nonlinearity of the prestate;
//! - the gyroscopic matrix `2 Omega G`, `G` fixed (`G = M (I (x) S)`).
//!
//! The mass, the damping, the cavity and its coupling do not depend on the spin. This module
//! builds the whole system ([`TyreSystem::build_reusing`]) at a few sample spins
//! `Omega_i = Omega_max sqrt(i / (p - 1))`, `i = 0 .. p - 1` (equally spaced in `s`), takes per
//! block the union of their bases (the modes and the static corrections of each sample,
//! M-orthonormalized, [`union_extension`]), projects every sample's tangent on it and
//! interpolates the projected stiffness in `s` (Lagrange through the samples):
//!
//! ```text
//!   K_r(s) = sum_i L_i(s) V^T K_T(Omega_i) V,   L_i(s) = prod_{j != i} (s - s_j) / (s_i - s_j)
//!   M_r q'' + Omega (2 G_r) q' + K_r(Omega^2) q = 0,   2 G_r = V^T (2 Omega_g G) V / Omega_g
//! ```
//!
//! This is a parametric reduced-order model with a global (concatenated) basis and
//! interpolated reduced operators (Benner, Gugercin & Willcox, "A survey of projection-based
//! model reduction methods for parametric dynamical systems", SIAM Review 57(4), 2015,
//! Secs. 3.3 and 4.1). Each speed is then only the small dense first-order eigenproblem of
//! every block (Geradin & Rixen, "Mechanical Vibrations", 3rd ed., Sec. 7.4), the same roots
//! and the same wave classification ([`super::rotation::classify`]) as the exact path. The
//! speed `Omega = 0` is a sample: its modes are the stationary ones of that sample's system,
//! exactly as [`super::rotation::rotating_modes`] gives them. The error of the reduction (the
//! union basis and the interpolation in `s`) is measured against the exact per-speed analysis
//! in `tests/campbell_reduced.rs`.

use std::time::Instant;

use faer::{c64, Mat};
use serde::Serialize;

use super::campbell::{check_request, report_of_modes, CampbellReport, CampbellRequest};
use super::modal::{basis_size, m_orthonormal_extension_deflated};
use super::rotation::{classify, ring_equations, rotating_modes, RotatingMode};
use super::system::{add_static_acoustic_corrections, project, SystemOptions, TyreSystem};
use crate::config::Config;
use crate::error::{Error, Result};
use crate::model::rotation::speed_of_spin;
use crate::solve::reduced::sparse_gram;

/// Sample spins of the reduction by default: `Omega = 0`, `Omega_max / sqrt 2` and
/// `Omega_max` (quadratic in `s = Omega^2`; the measured error of this choice is in
/// `docs/rotation.md`).
pub const DEFAULT_SAMPLES: usize = 3;

/// What the reduction in the spin was (the report's `reduction`).
#[derive(Debug, Clone, Serialize)]
pub struct SpinReductionSummary {
    /// Sample spins (rad/s) of the exact builds.
    pub sample_spins_rad_s: Vec<f64>,
    /// Their road speeds (km/h).
    pub sample_speeds_kmh: Vec<f64>,
    /// Per block: its harmonic (`None`: the whole 3-D model) and the size of the union
    /// structural basis.
    pub basis_sizes: Vec<(Option<usize>, usize)>,
    /// Wall time (s) of the exact builds and the projections.
    pub build_s: f64,
    /// Wall time (s) of all speeds' eigen solves and classification together.
    pub speeds_s: f64,
    /// Harmonics left out because no spinning sample solved them (their modes lie above
    /// the basis' threshold there).
    #[serde(skip_serializing_if = "Vec::is_empty")]
    pub dropped_harmonics: Vec<usize>,
}

impl SpinReductionSummary {
    /// One line for the text report.
    pub fn describe(&self) -> String {
        let speeds: Vec<String> = self
            .sample_speeds_kmh
            .iter()
            .map(|v| format!("{v:.1}"))
            .collect();
        let sizes: Vec<String> = self.basis_sizes.iter().map(|b| b.1.to_string()).collect();
        format!(
            "reduced in the spin (`--per-speed`: a whole analysis per speed): exact builds at {} km/h, {:.2} s; union bases {} per block; all speeds {:.2} s{}\n\n",
            speeds.join(", "),
            self.build_s,
            sizes.join("/"),
            self.speeds_s,
            if self.dropped_harmonics.is_empty() {
                String::new()
            } else {
                format!(
                    "; harmonics {:?} left out (solved at rest only)",
                    self.dropped_harmonics
                )
            }
        )
    }
}

/// One block of the reduced model in the spin: `M_r^-1 K_r(Omega_i)` at the samples that
/// solved it and `M_r^-1 2 G_r`.
struct BlockFamily {
    /// `s_i = Omega_i^2` of the samples.
    s: Vec<f64>,
    /// `M_r^-1 K_r(Omega_i)`.
    minv_k: Vec<Mat<f64>>,
    /// `M_r^-1 2 G_r` (per unit spin; structural rows and columns only).
    minv_g: Mat<f64>,
}

impl BlockFamily {
    /// The Lagrange weights `L_i(s)` through the samples.
    fn weights(&self, s: f64) -> Vec<f64> {
        (0..self.s.len())
            .map(|i| {
                (0..self.s.len())
                    .filter(|&j| j != i)
                    .map(|j| (s - self.s[j]) / (self.s[i] - self.s[j]))
                    .product()
            })
            .collect()
    }

    /// The roots `j omega`, `omega > 0.5 Hz`, of the block at `spin`, with their
    /// displacement parts: the eigenpairs of the first-order matrix
    /// `[0 I; -M_r^-1 K_r(s), -Omega M_r^-1 2 G_r]`.
    fn roots(&self, spin: f64) -> Result<Vec<(f64, Vec<c64>)>> {
        let m = self.minv_g.nrows();
        if m == 0 {
            return Ok(Vec::new());
        }
        let w = self.weights(spin * spin);
        // complex arithmetic as `ReducedModel::decompose` (the complex Schur form): faer's
        // real Schur iteration did not terminate on one of these matrices (its 2x2 block swaps
        // in the aggressive early deflation, `--spin-samples 2`)
        let mut a = Mat::<c64>::zeros(2 * m, 2 * m);
        for i in 0..m {
            a[(i, m + i)] = c64::new(1.0, 0.0);
        }
        for j in 0..m {
            for i in 0..m {
                let k: f64 = w
                    .iter()
                    .zip(&self.minv_k)
                    .map(|(wi, mk)| wi * mk[(i, j)])
                    .sum();
                a[(m + i, j)] = c64::new(-k, 0.0);
                a[(m + i, m + j)] = c64::new(-spin * self.minv_g[(i, j)], 0.0);
            }
        }
        if !a.norm_max().is_finite() {
            return Err(Error::Solve(
                "campbell: the reduced model in the spin is not finite".into(),
            ));
        }
        let evd = a
            .eigen()
            .map_err(|e| Error::Solve(format!("gyroscopic eigen solve failed: {e:?}")))?;
        let mut out = Vec::new();
        for k in 0..2 * m {
            let l = evd.S()[k];
            // the roots j omega, omega > 0 (the static uniform-pressure root at 0 out), as in
            // `rotating_modes`
            if l.im <= std::f64::consts::TAU * 0.5 {
                continue;
            }
            out.push((l.im, (0..m).map(|i| evd.U()[(i, k)]).collect()));
        }
        Ok(out)
    }
}

/// Below this squared M-norm of its part outside the union so far (of a unit column) a
/// sample's basis direction adds nothing to the union: the bases of neighbouring spins span
/// nearly the same space, and a direction in it to 1e-4 moves the Rayleigh-Ritz frequencies
/// by about `1e-8` relative (the eigenvalue error is quadratic in the subspace angle; Parlett,
/// "The Symmetric Eigenvalue Problem", 1998, Thm. 11.7.1), while keeping it would only enlarge
/// the dense eigenproblems (and a direction that is mostly round-off carries an arbitrary
/// Rayleigh quotient).
pub const UNION_DEFLATION: f64 = 1e-8;

/// The reduced model in the spin of a config (module docs).
pub struct SpinReducedModel {
    /// The system the modes are classified on: the highest sample's, each block's basis,
    /// acoustic basis and reduced model replaced by the union's.
    host: TyreSystem,
    /// Per block of `host`.
    families: Vec<BlockFamily>,
    /// The stationary modes of the sample at rest (`Omega = 0`).
    at_rest: Vec<RotatingMode>,
    /// Report count of the builds (the truncation of the roots, as the exact path).
    count: usize,
    /// What was done.
    pub summary: SpinReductionSummary,
}

impl SpinReducedModel {
    /// Builds the samples at `p >= 2` spins `Omega_max sqrt(i / (p - 1))` (`Omega_max > 0`)
    /// and the union model.
    pub fn build(
        config: &Config,
        request: &CampbellRequest,
        omega_max: f64,
        p: usize,
    ) -> Result<Self> {
        let t0 = Instant::now();
        if !(omega_max.is_finite() && omega_max > 0.0) || p < 2 {
            return Err(Error::Input(format!(
                "campbell: the reduction in the spin needs a positive highest spin and at least two samples (got {omega_max} rad/s, {p})"
            )));
        }
        let radius = config.tyre.effective_rolling_radius();
        let spins: Vec<f64> = (0..p)
            .map(|i| omega_max * (i as f64 / (p - 1) as f64).sqrt())
            .collect();
        let options = SystemOptions {
            structural_modes: request.count,
            solver: request.solver,
            ..Default::default()
        };
        // every sample's blocks; the samples hand their cavity, cyclic symmetry and rim
        // stations on to the next build (bit-identical to a fresh build), the last one is the
        // host
        let mut sample_blocks: Vec<Vec<super::system::SystemBlock>> = Vec::with_capacity(p);
        let mut previous: Option<TyreSystem> = None;
        let mut at_rest = Vec::new();
        for (k, &spin) in spins.iter().enumerate() {
            let _stage = crate::progress::stage(format!(
                "campbell: sample {:.1} km/h ({} of {p})",
                speed_of_spin(spin, radius),
                k + 1
            ));
            let mut c = config.clone();
            c.tyre.rotation_speed = spin;
            let mut system =
                TyreSystem::build_reusing(&c, request.variant, &options, previous.take())?;
            if k == 0 {
                at_rest = rotating_modes(&system)?
                    .into_iter()
                    .filter(|m| m.frequency_rotating_hz <= request.f_max_hz)
                    .collect();
            }
            sample_blocks.push(std::mem::take(&mut system.blocks));
            previous = Some(system);
        }
        let mut host = previous.expect("p >= 2 samples");
        // the blocks: every harmonic a spinning sample solved (one at rest only lies above
        // the basis' threshold at every spin sampled: left out, and reported)
        let mut keys: Vec<Option<usize>> = sample_blocks[1..]
            .iter()
            .flat_map(|bs| bs.iter().map(|b| b.harmonic))
            .collect();
        keys.sort();
        keys.dedup();
        let mut dropped: Vec<usize> = sample_blocks[0]
            .iter()
            .filter(|b| !keys.contains(&b.harmonic))
            .filter_map(|b| b.harmonic)
            .collect();
        dropped.sort_unstable();
        let mut blocks = Vec::with_capacity(keys.len());
        let mut families = Vec::with_capacity(keys.len());
        let mut sizes = Vec::with_capacity(keys.len());
        for key in keys {
            // the block of the highest sample that solved the key carries the model; the
            // others give their bases and tangents
            let (giver, index) = sample_blocks
                .iter()
                .enumerate()
                .rev()
                .find_map(|(si, bs)| bs.iter().position(|b| b.harmonic == key).map(|bi| (si, bi)))
                .expect("a sample solved the key");
            let mut block = sample_blocks[giver].remove(index);
            let block_spin = spins[giver];
            let others: Vec<(f64, &super::system::SystemBlock)> = sample_blocks
                .iter()
                .zip(&spins)
                .filter_map(|(bs, &w)| bs.iter().find(|b| b.harmonic == key).map(|b| (w, b)))
                .collect();
            // the union basis: the block's own first, then the others' (M-orthonormal)
            let mut union = block.basis.clone();
            for (_, b) in &others {
                union = m_orthonormal_extension_deflated(
                    &block.matrices.mass,
                    &union,
                    &b.basis,
                    UNION_DEFLATION,
                );
            }
            // the acoustic basis: the rigid-wall modes and the quasi-static pressures of the
            // union's wall motions (as `TyreSystem::build` makes them of its own basis)
            let acoustic = match (&block.acoustic, &block.matrices.cavity) {
                (Some(a), Some(c)) => {
                    let k = a.mode_count();
                    let mut modes = super::system::AcousticModes {
                        eigenvalues: a.eigenvalues.clone(),
                        shapes: a.shapes.get(.., 0..k).to_owned(),
                        orders: a.orders.clone(),
                        stiffness: a.stiffness.get(0..k, 0..k).to_owned(),
                    };
                    if a.size() > k {
                        add_static_acoustic_corrections(c, &mut modes, &union)?;
                    }
                    Some(modes)
                }
                (a, _) => a.clone(),
            };
            let own = project(&block.matrices, acoustic.as_ref(), &union)?;
            let lu = own.mass.partial_piv_lu();
            let minv = faer::linalg::solvers::DenseSolveCore::inverse(&lu);
            if !minv.norm_max().is_finite() {
                return Err(Error::Solve(
                    "campbell: the union basis' reduced mass is singular".into(),
                ));
            }
            let mut s = vec![block_spin * block_spin];
            let mut minv_k = vec![&minv * &own.stiffness];
            for (w, b) in &others {
                let r = project(&b.matrices, acoustic.as_ref(), &union)?;
                s.push(w * w);
                minv_k.push(&minv * &r.stiffness);
            }
            // `2 G_r` per unit spin, from the spinning block with the largest spin
            let (g_spin, g) = std::iter::once((block_spin, &block.matrices))
                .chain(others.iter().map(|(w, b)| (*w, &b.matrices)))
                .filter(|(w, m)| *w > 0.0 && m.gyroscopic.is_some())
                .max_by(|a, b| a.0.total_cmp(&b.0))
                .map(|(w, m)| (w, m.gyroscopic.as_ref().expect("filtered")))
                .ok_or_else(|| {
                    Error::Solve("campbell: no spinning sample has a gyroscopic matrix".into())
                })?;
            let ms = union.ncols();
            let m = own.size();
            let gr = sparse_gram(g.as_ref(), union.as_ref(), union.as_ref());
            let mut g2 = Mat::<f64>::zeros(m, m);
            for j in 0..ms {
                for i in 0..ms {
                    g2[(i, j)] = gr[(i, j)] / g_spin;
                }
            }
            let minv_g = &minv * &g2;
            sizes.push((key, ms));
            families.push(BlockFamily { s, minv_k, minv_g });
            block.basis = union;
            block.acoustic = acoustic;
            block.reduced = own;
            blocks.push(block);
        }
        host.blocks = blocks;
        let build_s = t0.elapsed().as_secs_f64();
        Ok(Self {
            host,
            families,
            at_rest,
            count: request.count,
            summary: SpinReductionSummary {
                sample_speeds_kmh: spins.iter().map(|&w| speed_of_spin(w, radius)).collect(),
                sample_spins_rad_s: spins,
                basis_sizes: sizes,
                build_s,
                speeds_s: 0.0,
                dropped_harmonics: dropped,
            },
        })
    }

    /// The modes at `spin` below `f_max_hz`, ascending by rotating-frame frequency: the
    /// lowest roots (as many as the exact path keeps, the basis' margin of the report
    /// count), classified. At `spin = 0` the stationary modes of the sample at rest.
    pub fn modes_at(&self, spin: f64, f_max_hz: f64) -> Result<Vec<RotatingMode>> {
        if spin == 0.0 {
            return Ok(self.at_rest.clone());
        }
        let mut roots: Vec<(f64, usize, Vec<c64>)> = Vec::new();
        for (bi, f) in self.families.iter().enumerate() {
            roots.extend(f.roots(spin)?.into_iter().map(|(w, q)| (w, bi, q)));
        }
        roots.sort_by(|a, b| a.0.total_cmp(&b.0));
        roots.truncate(basis_size(self.count, usize::MAX).min(roots.len()));
        let equations = ring_equations(&self.host);
        Ok(roots
            .into_iter()
            .filter(|r| r.0 / std::f64::consts::TAU <= f_max_hz)
            .map(|(w, bi, q)| classify(&self.host, bi, &q, w, spin, &equations))
            .collect())
    }
}

/// The Campbell diagram of a config from the reduced model in the spin with `samples` sample
/// spins (module docs; [`DEFAULT_SAMPLES`]). A list whose highest speed is 0 is the
/// stationary analysis alone.
pub fn campbell_reduced_analysis(
    config: &Config,
    request: &CampbellRequest,
    samples: usize,
) -> Result<CampbellReport> {
    use rayon::prelude::*;
    let t0 = Instant::now();
    check_request(request)?;
    if !(2..=8).contains(&samples) {
        return Err(Error::Input(format!(
            "--spin-samples {samples}: give between 2 and 8 sample speeds"
        )));
    }
    let omega_max = request.spins.iter().copied().fold(0.0, f64::max);
    if omega_max == 0.0 {
        return super::campbell::campbell_analysis(config, request);
    }
    let mut model = SpinReducedModel::build(config, request, omega_max, samples)?;
    let t1 = Instant::now();
    let _stage = crate::progress::stage(format!(
        "campbell: {} speeds on the reduced model",
        request.spins.len()
    ));
    let per_speed: Vec<Result<(Vec<RotatingMode>, f64)>> = request
        .spins
        .par_iter()
        .map(|&spin| {
            let t = Instant::now();
            let modes = model.modes_at(spin, request.f_max_hz)?;
            Ok((modes, t.elapsed().as_secs_f64()))
        })
        .collect();
    let mut modes = Vec::with_capacity(per_speed.len());
    let mut seconds = Vec::with_capacity(per_speed.len());
    for r in per_speed {
        let (m, s) = r?;
        modes.push(m);
        seconds.push(s);
    }
    model.summary.speeds_s = t1.elapsed().as_secs_f64();
    let radius = config.tyre.effective_rolling_radius();
    let mut report = report_of_modes(request, radius, &modes, model.host.path.clone(), seconds);
    report.reduction = Some(model.summary);
    report.timing_s = t0.elapsed().as_secs_f64();
    Ok(report)
}
