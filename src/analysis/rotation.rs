//! Modes of the spinning tyre (`docs/rotation.md`): forward and backward travelling waves in
//! the co-rotating frame and as a ground-fixed observer sees them.
//!
//! The reduced model of every block ([`super::system::TyreSystem`]) is
//! `M_r q'' + 2 Omega G_r q' + K_r q = 0` in the rotating frame (`crate::model::rotation`; the
//! damping left out: these are the gyroscopic "undamped" modes). `G_r` is skew, so it enters
//! the first-order form like a damping matrix but keeps the roots on the imaginary axis,
//! `lambda = j omega` (Geradin & Rixen, "Mechanical Vibrations", 3rd ed., Sec. 7.4). On the
//! cyclic path a harmonic `0 < n < N/2` is the real form over its cosine and sine fields;
//! `G_r` couples them, and the double root of the stationary tyre splits into two roots whose
//! complex shapes `a cos n theta + b sin n theta` have `b = -/+ j a`: waves `e^{j(omega t -/+ n
//! theta)}` travelling forward (with the spin, `+theta`) or backward relative to the tyre.
//!
//! The direction is read from the complex mode's ring field: with
//! `w(theta) = A e^{-j n theta} + B e^{j n theta}` (all three displacement components,
//! summed), the travelling index `tau = (|A|^2 - |B|^2) / (|A|^2 + |B|^2)` is `+1` for a pure
//! forward wave, `-1` for a pure backward one. A ground-fixed observer sees the pattern of a
//! wave `e^{j(omega t - n theta)}` at `theta = theta_ground - Omega t`, i.e. at
//! `omega + n Omega`: `f_fixed = f_rot + n Omega / 2 pi` (forward) and
//! `f_rot - n Omega / 2 pi` (backward; it reaches 0 at the critical, standing-wave speed, and
//! is negative above it: the wave then travels forward in the ground frame). `n = 0` modes
//! are standing (`f_fixed = f_rot`).
//!
//! The cavity's air co-rotates rigidly with the tyre: in the rotating frame its acoustic
//! equations keep their stationary form (the Coriolis and centrifugal terms of the air are of
//! relative order `Omega / omega` ~ 0.1 at 200 km/h for the ~220 Hz mode only through the
//! mean flow, which vanishes for rigid co-rotation, and `rho_a Omega^2 R^2 / p ~ 1 %` of the
//! inflation pressure), so the cavity modes of the rotating frame are the stationary ones
//! (coupled to the spinning structure), while a ground-fixed observer (the spindle) sees each
//! `acoustic n` mode split into `f +/- n Omega / 2 pi` (Thompson, "Plane wave resonance in the
//! tire air cavity as a vehicle interior noise source", Tire Sci. Technol. 23(1), 1995; Feng &
//! Gu, "Modeling and experimental verification of vibration and noise caused by the cavity
//! modes of a rolling tire under static loading", SAE 2011-01-1581: the two spindle peaks of
//! the rolling tyre). That is what is implemented: the acoustic matrices are unchanged and the
//! acoustic modes get the same frame transformation as the structural ones.

use faer::{c64, Mat};
use serde::Serialize;

use super::modal::{basis_size, ModeId};
use super::system::TyreSystem;
use crate::error::{Error, Result};
use crate::geometry;
use crate::solve::reduced::{sparse_gram, ReducedModel};

/// Direction of a wave relative to the spin.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum Direction {
    /// Travelling with the spin (`+theta`).
    Forward,
    /// Travelling against the spin.
    Backward,
    /// `n = 0`: no travelling direction.
    Standing,
}

impl Direction {
    /// The label suffix (`fwd`, `bwd`, empty).
    pub fn suffix(self) -> &'static str {
        match self {
            Direction::Forward => " fwd",
            Direction::Backward => " bwd",
            Direction::Standing => "",
        }
    }

    /// `+1` forward, `-1` backward, `0` standing: the sign of `n Omega` in `f_fixed`.
    pub fn sign(self) -> f64 {
        match self {
            Direction::Forward => 1.0,
            Direction::Backward => -1.0,
            Direction::Standing => 0.0,
        }
    }
}

/// One mode of the spinning tyre.
#[derive(Debug, Clone, Serialize)]
pub struct RotatingMode {
    /// `(2,0) fwd`, `(2,0) bwd`, `torsion`, `acoustic 1 fwd`, ...
    pub label: String,
    /// Circumferential order (the harmonic on the cyclic path).
    pub n: usize,
    /// Cross-sectional index.
    pub a: usize,
    /// Direction relative to the spin.
    pub direction: Direction,
    /// Frequency in the co-rotating frame (Hz).
    pub frequency_rotating_hz: f64,
    /// Frequency a ground-fixed observer sees (Hz): `f_rot + sign n Omega / 2 pi` (negative
    /// for a backward wave above its critical speed).
    pub frequency_fixed_hz: f64,
    /// Travelling index `tau` (module docs): `+1` pure forward, `-1` pure backward.
    pub travelling_index: f64,
    /// Identification of the mode's (real part of the) shape.
    pub id: ModeId,
    /// The block of the system.
    #[serde(skip)]
    pub block: usize,
    /// The ring's complex displacement field (3 components per ring node, global Cartesian),
    /// for tracking across speeds by MAC.
    #[serde(skip)]
    pub ring_field: Vec<c64>,
}

/// One row of the rotating-mode JSON (issue 13's fields).
#[derive(Debug, Clone, Serialize)]
pub struct FrameRow {
    /// `(2,0) fwd`, ...
    pub label: String,
    /// Circumferential order.
    pub n: usize,
    /// Cross-sectional index.
    pub a: usize,
    /// Road speed (km/h).
    pub speed_kmh: f64,
    /// `"rotating"` or `"fixed"`.
    pub frame: &'static str,
    /// `"forward"`, `"backward"` or `"standing"`.
    pub direction: Direction,
    /// Frequency in that frame (Hz).
    pub frequency_hz: f64,
}

/// The rotating-frame and the ground-frame rows of a mode at road speed `speed_kmh`.
pub fn frame_rows(m: &RotatingMode, speed_kmh: f64) -> [FrameRow; 2] {
    let row = |frame, f| FrameRow {
        label: m.label.clone(),
        n: m.n,
        a: m.a,
        speed_kmh,
        frame,
        direction: m.direction,
        frequency_hz: f,
    };
    [
        row("rotating", m.frequency_rotating_hz),
        row("fixed", m.frequency_fixed_hz),
    ]
}

/// The full structural equation of the x, y, z translation of every ring node (`None`:
/// constrained), node by node.
pub(crate) fn ring_equations(system: &TyreSystem) -> Vec<Option<usize>> {
    let ring = system.structure.ring();
    (0..ring.mesh.nodes.len())
        .flat_map(|node| {
            (0..3).map(move |c| system.structure.dofmap.structural(ring.offset + node, c))
        })
        .collect()
}

/// The ring's complex displacement (x, y, z of every ring node) of complex reduced
/// coordinates `q` of a block: the block vector expanded on the ring's equations only (on the
/// cyclic path, [`crate::model::sector::CyclicSymmetry::expand_at`]; the whole model's
/// expansion per mode cost more than the rest of the classification).
fn ring_field(
    system: &TyreSystem,
    block: usize,
    q: &[c64],
    equations: &[Option<usize>],
) -> Vec<c64> {
    let b = &system.blocks[block];
    let x = system.reduced_block_vector(block, q);
    let xs = &x[..b.basis.nrows()];
    let zero = c64::new(0.0, 0.0);
    match (b.harmonic, &system.cyclic) {
        (Some(n), Some(sym)) => {
            let free: Vec<usize> = equations.iter().flatten().copied().collect();
            let re: Vec<f64> = xs.iter().map(|z| z.re).collect();
            let im: Vec<f64> = xs.iter().map(|z| z.im).collect();
            let (re, im) = (sym.expand_at(n, &re, &free), sym.expand_at(n, &im, &free));
            let mut k = 0;
            equations
                .iter()
                .map(|eq| match eq {
                    Some(_) => {
                        k += 1;
                        c64::new(re[k - 1], im[k - 1])
                    }
                    None => zero,
                })
                .collect()
        }
        _ => equations
            .iter()
            .map(|eq| eq.map_or(zero, |e| xs[e]))
            .collect(),
    }
}

/// `(|A|^2, |B|^2)` of order `n` of a ring field (module docs), summed over the radial,
/// tangential and axial components.
fn wave_powers(system: &TyreSystem, field: &[c64], n: usize) -> (f64, f64) {
    let nodes = &system.structure.ring().mesh.nodes;
    let zero = c64::new(0.0, 0.0);
    let (mut a, mut b) = ([zero; 3], [zero; 3]);
    for (k, p) in nodes.iter().enumerate() {
        let theta = geometry::theta_of(p);
        let (s, c) = (n as f64 * theta).sin_cos();
        let u = [field[3 * k], field[3 * k + 1], field[3 * k + 2]];
        let frames = [
            geometry::radial(theta),
            geometry::circumferential(theta),
            [0.0, 1.0, 0.0],
        ];
        for (comp, e) in frames.iter().enumerate() {
            let w = u[0] * e[0] + u[1] * e[1] + u[2] * e[2];
            // A: coefficient of e^{-j n theta}, B: of e^{+j n theta}
            a[comp] += w * c64::new(c, s);
            b[comp] += w * c64::new(c, -s);
        }
    }
    (
        a.iter().map(|z| z.norm_sqr()).sum(),
        b.iter().map(|z| z.norm_sqr()).sum(),
    )
}

/// The dominant circumferential order (0 ..= n_max) of a ring field.
fn dominant_order(system: &TyreSystem, field: &[c64], n_max: usize) -> usize {
    (0..=n_max)
        .map(|n| {
            let (a, b) = wave_powers(system, field, n);
            (n, if n == 0 { 0.5 * (a + b) } else { a + b })
        })
        .fold((0, -1.0), |acc, x| if x.1 > acc.1 { x } else { acc })
        .0
}

/// The real shape `Re(q e^{-j phi})` whose structural part has the largest norm among the
/// phases, `phi = arg(sum_{k < ms} q_k^2) / 2` over the `ms` structural coordinates only: they
/// are mass-orthonormal, so this is the phase of largest structural kinetic energy, whereas
/// the acoustic coordinates (scaled by the cavity's own energy norm) would pull the phase
/// towards the air's part of a coupled mode.
fn real_part_at_best_phase(q: &[c64], ms: usize) -> Vec<f64> {
    let s: c64 = q[..ms.min(q.len())].iter().map(|z| z * z).sum();
    let phi = 0.5 * s.im.atan2(s.re);
    let rot = c64::new(phi.cos(), -phi.sin());
    q.iter().map(|z| (z * rot).re).collect()
}

/// Classifies one complex mode `q` (reduced coordinates of `block`) at `omega_mode` (rad/s).
pub(crate) fn classify(
    system: &TyreSystem,
    block: usize,
    q: &[c64],
    omega_mode: f64,
    spin: f64,
    equations: &[Option<usize>],
) -> RotatingMode {
    let b = &system.blocks[block];
    let field = ring_field(system, block, q, equations);
    let n = match b.harmonic {
        Some(n) => n,
        None => dominant_order(system, &field, 24),
    };
    let (pa, pb) = wave_powers(system, &field, n);
    let tau = if pa + pb > 0.0 {
        (pa - pb) / (pa + pb)
    } else {
        0.0
    };
    let direction = if n == 0 {
        Direction::Standing
    } else if tau >= 0.0 {
        Direction::Forward
    } else {
        Direction::Backward
    };
    let id = system.identify(
        block,
        &real_part_at_best_phase(q, b.structural_size()),
        omega_mode,
    );
    let f_rot = omega_mode / std::f64::consts::TAU;
    RotatingMode {
        label: format!("{}{}", id.label, direction.suffix()),
        n,
        a: id.a,
        direction,
        frequency_rotating_hz: f_rot,
        frequency_fixed_hz: f_rot + direction.sign() * n as f64 * spin / std::f64::consts::TAU,
        travelling_index: tau,
        id,
        block,
        ring_field: field,
    }
}

/// The gyroscopic modes of a spinning system (module docs), ascending by rotating-frame
/// frequency: as many as [`TyreSystem::undamped_modes`] gives (the basis' margin). At
/// `Omega = 0` they are those undamped modes, each double pair written as its two travelling
/// waves `q_1 -/+ j q_2` (same frequency).
pub fn rotating_modes(system: &TyreSystem) -> Result<Vec<RotatingMode>> {
    let spin = system.structure.spin_speed;
    let tau = std::f64::consts::TAU;
    let equations = ring_equations(system);
    if spin == 0.0 {
        let undamped = system.undamped_modes()?;
        let mut out = Vec::new();
        let mut k = 0;
        while k < undamped.len() {
            let m = &undamped[k];
            let w = tau * m.frequency_hz;
            let partner = undamped.get(k + 1).filter(|p| {
                p.block == m.block
                    && match (m.pair, p.pair) {
                        (Some(a), Some(b)) => a == b,
                        _ => {
                            m.pair.is_none()
                                && p.id.label == m.id.label
                                && (p.frequency_hz / m.frequency_hz - 1.0).abs() < 1e-4
                        }
                    }
            });
            match partner {
                Some(p) => {
                    // an orthonormal pair of the double mode's plane (the reduced coordinates
                    // are M-orthonormal): then the quarter turn maps one onto +/- the other
                    // and q_1 -/+ j q_2 are the two travelling waves
                    let norm = |v: &[f64]| v.iter().map(|x| x * x).sum::<f64>().sqrt();
                    let q1: Vec<f64> = m.q.iter().map(|x| x / norm(&m.q)).collect();
                    let d: f64 = q1.iter().zip(&p.q).map(|(a, b)| a * b).sum();
                    let mut q2: Vec<f64> = p.q.iter().zip(&q1).map(|(b, a)| b - d * a).collect();
                    let n2 = norm(&q2);
                    q2.iter_mut().for_each(|x| *x /= n2);
                    let wave = |s: f64| -> Vec<c64> {
                        q1.iter()
                            .zip(&q2)
                            .map(|(a, b)| c64::new(*a, s * b))
                            .collect()
                    };
                    let first = classify(system, m.block, &wave(1.0), w, 0.0, &equations);
                    // the other combination travels the other way
                    let mut second = classify(
                        system,
                        m.block,
                        &wave(-1.0),
                        tau * p.frequency_hz,
                        0.0,
                        &equations,
                    );
                    if first.n > 0 && second.direction == first.direction {
                        second.direction = match first.direction {
                            Direction::Forward => Direction::Backward,
                            _ => Direction::Forward,
                        };
                        second.label = format!("{}{}", second.id.label, second.direction.suffix());
                    }
                    out.push(first);
                    out.push(second);
                    k += 2;
                }
                None => {
                    let q: Vec<c64> = m.q.iter().map(|&a| c64::new(a, 0.0)).collect();
                    let mut r = classify(system, m.block, &q, w, 0.0, &equations);
                    if r.n == 0 || m.pair.is_none() {
                        // a single standing mode (n = 0, or n = N/2)
                        r.direction = Direction::Standing;
                        r.label = r.id.label.clone();
                    }
                    out.push(r);
                    k += 1;
                }
            }
        }
        sort_modes(&mut out);
        return Ok(out);
    }
    use rayon::prelude::*;
    let per_block: Vec<Result<Vec<RotatingMode>>> = system
        .blocks
        .par_iter()
        .enumerate()
        .map(|(bi, b)| {
            let m = b.size();
            if m == 0 {
                return Ok(Vec::new());
            }
            let d = gyroscopic_model(system, bi)?.decompose()?;
            let mut out = Vec::new();
            for (k, l) in d.eigenvalues.iter().enumerate() {
                // the roots j omega, omega > 0 (the static uniform-pressure root at 0 out)
                if l.im <= tau * 0.5 {
                    continue;
                }
                let q: Vec<c64> = (0..m).map(|i| d.displacement_modes[(i, k)]).collect();
                out.push(classify(system, bi, &q, l.im, spin, &equations));
            }
            Ok(out)
        })
        .collect();
    let mut all = Vec::new();
    for r in per_block {
        all.extend(r?);
    }
    sort_modes(&mut all);
    all.truncate(basis_size(system.report_count, usize::MAX).min(all.len()));
    Ok(all)
}

/// The undamped gyroscopic reduced model of block `block` (module docs): `M_r`, `K_r` and
/// `2 Omega G_r` as its viscous matrix, no damping.
fn gyroscopic_model(system: &TyreSystem, block: usize) -> Result<ReducedModel> {
    let b = &system.blocks[block];
    let m = b.size();
    let ms = b.structural_size();
    let g =
        b.matrices.gyroscopic.as_ref().ok_or_else(|| {
            Error::Solve("a spinning model's block has no gyroscopic matrix".into())
        })?;
    let gr = sparse_gram(g.as_ref(), b.basis.as_ref(), b.basis.as_ref());
    let mut viscous = Mat::<f64>::zeros(m, m);
    viscous.get_mut(0..ms, 0..ms).copy_from(&gr);
    Ok(ReducedModel {
        mass: b.reduced.mass.clone(),
        stiffness: b.reduced.stiffness.clone(),
        viscous,
        hysteretic: Mat::<f64>::zeros(m, m),
    })
}

/// Every root `lambda` of every block's undamped gyroscopic model `M_r q'' + 2 Omega G_r q' +
/// K_r q = 0` (both signs of `Im lambda`), with its block. With `M` and `K` symmetric positive
/// definite and `G` skew, every root is on the imaginary axis: `q^H (lambda^2 M + 2 lambda
/// Omega G + K) q = 0` has `q^H G q` imaginary, so `lambda` solves a real-coefficient
/// quadratic in `j lambda` with a positive discriminant (Geradin & Rixen, "Mechanical
/// Vibrations", 3rd ed., Sec. 7.4; the Kelvin-Tait-Chetaev theorem of gyroscopic stability).
/// A root off the axis below the critical speed would be a spurious flutter pair.
pub fn gyroscopic_roots(system: &TyreSystem) -> Result<Vec<(usize, c64)>> {
    use rayon::prelude::*;
    let per_block: Vec<Result<Vec<(usize, c64)>>> = (0..system.blocks.len())
        .into_par_iter()
        .map(|bi| {
            if system.blocks[bi].size() == 0 || system.structure.spin_speed == 0.0 {
                return Ok(Vec::new());
            }
            let d = gyroscopic_model(system, bi)?.decompose()?;
            Ok(d.eigenvalues.iter().map(|&l| (bi, l)).collect())
        })
        .collect();
    let mut out = Vec::new();
    for r in per_block {
        out.extend(r?);
    }
    Ok(out)
}

fn sort_modes(modes: &mut [RotatingMode]) {
    modes.sort_by(|a, b| a.frequency_rotating_hz.total_cmp(&b.frequency_rotating_hz));
}

/// Complex MAC `|a^H b|^2 / (|a|^2 |b|^2)` of two ring fields.
pub fn complex_mac(a: &[c64], b: &[c64]) -> f64 {
    let ab: c64 = a.iter().zip(b).map(|(x, y)| x.conj() * y).sum();
    let aa: f64 = a.iter().map(|x| x.norm_sqr()).sum();
    let bb: f64 = b.iter().map(|x| x.norm_sqr()).sum();
    if aa == 0.0 || bb == 0.0 {
        0.0
    } else {
        ab.norm_sqr() / (aa * bb)
    }
}

/// The `modes` report of a spinning tyre (`modes --speed-kmh V` or `tyre.rotation_speed`).
#[derive(Debug, Clone, Serialize)]
pub struct RotatingModesReport {
    /// Variant name.
    pub variant: String,
    /// Solver path.
    pub solver: super::system::SolverPath,
    /// Spin speed Omega (rad/s).
    pub rotation_speed_rad_s: f64,
    /// Road speed (km/h) on the rolling radius.
    pub speed_kmh: f64,
    /// Rolling radius (m).
    pub rolling_radius_m: f64,
    /// The modes (both frequencies, travelling index, identification).
    pub modes: Vec<RotatingMode>,
    /// Every mode in both frames (issue 13's rows).
    pub rows: Vec<FrameRow>,
    /// Wall time (s).
    pub timing_s: f64,
}

/// Builds the system of a spinning config and reports its modes (at most `count`).
pub fn rotating_modes_report(
    config: &crate::config::Config,
    variant: crate::model::Variant,
    count: usize,
) -> Result<RotatingModesReport> {
    let t0 = std::time::Instant::now();
    let run = SpinningRun::build(config, variant, count)?;
    let mut modes = rotating_modes(&run.system)?;
    modes.truncate(count);
    let rows = modes
        .iter()
        .flat_map(|m| frame_rows(m, run.speed_kmh))
        .collect();
    Ok(RotatingModesReport {
        variant: variant.name().to_string(),
        solver: run.system.path.clone(),
        rotation_speed_rad_s: run.rotation_speed_rad_s,
        speed_kmh: run.speed_kmh,
        rolling_radius_m: run.rolling_radius_m,
        modes,
        rows,
        timing_s: t0.elapsed().as_secs_f64(),
    })
}

/// The system of a spinning config and its speed on the rolling radius (the reports of the
/// undamped and the damped waves).
pub(crate) struct SpinningRun {
    /// The built system (`count` structural modes).
    pub system: TyreSystem,
    /// Spin Omega (rad/s).
    pub rotation_speed_rad_s: f64,
    /// Road speed (km/h) on the rolling radius.
    pub speed_kmh: f64,
    /// Rolling radius (m).
    pub rolling_radius_m: f64,
}

impl SpinningRun {
    /// Builds the system of `config` (spinning at `tyre.rotation_speed`).
    pub(crate) fn build(
        config: &crate::config::Config,
        variant: crate::model::Variant,
        count: usize,
    ) -> Result<Self> {
        let system = TyreSystem::build(
            config,
            variant,
            &super::system::SystemOptions {
                structural_modes: count,
                ..Default::default()
            },
        )?;
        let radius = config.tyre.effective_rolling_radius();
        let omega = config.tyre.rotation_speed;
        Ok(Self {
            system,
            rotation_speed_rad_s: omega,
            speed_kmh: crate::model::rotation::speed_of_spin(omega, radius),
            rolling_radius_m: radius,
        })
    }
}

impl RotatingModesReport {
    /// The mode table (text and CSV).
    pub fn table(&self) -> crate::post::table::Table {
        let mut t = crate::post::table::Table::new([
            "#",
            "mode",
            "n",
            "a",
            "direction",
            "rotating_hz",
            "fixed_hz",
            "tau",
            "ring",
            "wheel",
            "air",
        ]);
        for (k, m) in self.modes.iter().enumerate() {
            t.push([
                (k + 1).to_string(),
                m.label.clone(),
                m.n.to_string(),
                m.a.to_string(),
                format!("{:?}", m.direction).to_lowercase(),
                format!("{:.3}", m.frequency_rotating_hz),
                format!("{:.3}", m.frequency_fixed_hz),
                format!("{:+.3}", m.travelling_index),
                format!("{:.2}", m.id.energy_shares.ring),
                format!("{:.2}", m.id.energy_shares.wheel),
                format!("{:.2}", m.id.energy_shares.air),
            ]);
        }
        t
    }

    /// The human text.
    pub fn to_text(&self) -> String {
        format!(
            "{} model spinning at {:.3} rad/s ({:.1} km/h on r = {:.4} m), {} modes in {:.3} s ({})\nrotating frame: the co-rotating tyre; fixed: a ground observer, f_rot +/- n Omega / 2 pi (forward +, backward -)\n\n{}",
            self.variant,
            self.rotation_speed_rad_s,
            self.speed_kmh,
            self.rolling_radius_m,
            self.modes.len(),
            self.timing_s,
            self.solver.describe(),
            self.table().to_text()
        )
    }
}
