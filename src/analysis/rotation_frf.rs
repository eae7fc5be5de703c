//! FRFs of the spinning tyre for a force fixed in space: ground-fixed drive, ground-fixed
//! responses, the spindle loads included (`docs/rotation.md`).
//!
//! The tyre's equations are written in the frame turning with it ([`crate::model::rotation`]):
//! `D(w) x = f`, `D(w) = K_T - Omega^2 M_c + j H - w^2 M + j w (C + 2 Omega G)`. Their
//! operators commute with the turns `T(beta)` about the axle, `(T(beta) u)(theta) = R(beta)
//! u(theta - beta)`, so the rotating-frame response operator `H(w) = D(w)^-1` does too. Let
//! `Pi_k` be the projector on the complex harmonic `e^{j k theta}` (`T(beta) Pi_k = e^{-j k
//! beta} Pi_k`).
//!
//! A force fixed in space, `f_0 e^{j w t}` (the ground-fixed point and direction of the drive at
//! `t = 0`, when the frames coincide), is seen in the rotating frame turned back by the spin:
//! `f_rot(t) = T(-Omega t) f_0 e^{j w t} = sum_k Pi_k f_0 e^{j (w + k Omega) t}`, a sum of
//! travelling loads, harmonic `k` at the rotating-frame frequency `w + k Omega`. Each is
//! answered by `H(w + k Omega) Pi_k f_0 e^{j (w + k Omega) t}`. A ground observer sees the field
//! turned forward, `u_fix(t) = T(Omega t) u_rot(t)`, and `T(Omega t)` takes the phase `e^{j k
//! Omega t}` off harmonic `k` again:
//!
//! ```text
//!   u_fix(t) = H_fix(w) f_0 e^{j w t},     H_fix(w) = sum_k H(w + k Omega) Pi_k
//! ```
//!
//! The fixed-frame response has the drive's frequency alone (the tyre is axisymmetric, so the
//! ground-fixed system is time invariant); each harmonic's response is taken at its shifted
//! rotating-frame frequency and mapped back, so a ground-fixed point sees the resonances at the
//! fixed-frame frequencies `f_rot +/- n Omega / 2 pi` of [`super::rotation`]. Huang & Soedel,
//! "Effects of Coriolis acceleration on the free and forced in-plane vibrations of rotating
//! rings on elastic foundation", J. Sound Vib. 115(2), 1987, solve the free and forced rotating
//! ring in the co-rotating frame, and Soedel, "Vibrations of Shells and Plates", 3rd ed., 2004,
//! chapter on rotating structures, derives the Coriolis terms for shells; the derivation above
//! needs nothing of the ring but the commutation with `T(beta)`.
//! Outputs follow the same rule: an output that is a field value or an equivariant functional
//! of the field (a displacement at a ground-fixed point along a ground-fixed direction, a
//! cavity pressure there, the spindle force and moment vectors) is `o^T u_fix`. Terms of an
//! output that depend on the rotating-frame motion (the spindle's reactions through the
//! sidewall dashpots and the hub's inertia, which turn with the tyre) are evaluated at the
//! rotating-frame frequency `w + k Omega` of each harmonic. The response kind (mobility,
//! inertance) is the time derivative of the fixed-frame signal: `j w` and `-w^2`, at the drive's
//! `w`. The spindle force (`Fx`, `Fz`) and the moments `Mx`, `Mz` are carried by `n = 1`,
//! `Fy` and the drive torque `My` by `n = 0`, so the spindle sees the `n = 1` waves at `f_rot
//! +/- Omega / 2 pi`.
//!
//! On the cyclic path ([`super::system`]) harmonic `n` is one block in real form over its
//! cosine and sine halves, with the quarter turn `J`
//! ([`crate::model::sector::CyclicSymmetry::quarter_turn`]):
//! `Pi_{+n} = (I + j J) / 2` and `Pi_{-n} = (I - j J) / 2` on that block, and
//!
//! ```text
//!   H_fix(w) = sum_blocks o_n^T [ H_n(w + n Omega) (I + j J) / 2 + H_n(w - n Omega) (I - j J) / 2 ] f_n
//! ```
//!
//! (`n = 0`: `H_0(w)`; the Nyquist harmonic `2n = N`, a standing cosine, is taken half at
//! each of `w +/- n Omega`). At `Omega = 0` the two halves add up to today's `H_n(w) f_n`. A
//! rotating-frame frequency below zero is a physical one: the block matrices are real, and the
//! FRF of a real system is `H(-w) = conj(H(w))`, so `H(-|w|) f = conj(H(|w|) conj(f))`; for the
//! hysteretic `j H` this is the loss factor taken with the sign of the frequency,
//! `K (1 + j eta sign w)`, the form whose impulse response is real. The reduced basis holds the static responses of both
//! halves of every drive and response point (their quarter turns are added when the tyre
//! spins, [`TyreSystem::build`]).
//!
//! The 3-D path has no harmonic blocks: the fixed-frame FRF of a spinning model needs the
//! cyclic path (a model that is not rotationally periodic has no time-invariant fixed-frame
//! FRF at all).

use faer::c64;
use serde::Serialize;

use super::system::TyreSystem;
use crate::error::{Error, Result};
use crate::model::sector::{is_doubled, Side};
use crate::solve::frf::{
    reduced_sweep, FrfData, Observation, ReducedObservation, ResponseKind, SparseVector,
};

/// The frame an FRF's drive and responses are fixed in.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Default)]
#[serde(rename_all = "lowercase")]
pub enum FrfFrame {
    /// The ground: a force fixed in space, responses at ground-fixed points (module docs).
    #[default]
    Fixed,
    /// The frame turning with the tyre: a drive and responses that turn with it.
    Rotating,
}

impl FrfFrame {
    /// Parses `fixed` / `rotating`.
    pub fn parse(s: &str) -> Option<Self> {
        match s {
            "fixed" | "ground" => Some(FrfFrame::Fixed),
            "rotating" => Some(FrfFrame::Rotating),
            _ => None,
        }
    }

    /// `"fixed"` or `"rotating"`.
    pub fn name(self) -> &'static str {
        match self {
            FrfFrame::Fixed => "fixed",
            FrfFrame::Rotating => "rotating",
        }
    }
}

/// One travelling part of a block's drive: the spin multiple `k` of the frequency shift
/// (`w_rot = w + k Omega`) and the reduced forces (one per input).
struct HarmonicPart {
    shift: f64,
    forces: Vec<Vec<c64>>,
}

/// `V^T x` over the structural coordinates of a block, zero on the acoustic ones.
fn reduce_block_vector(system: &TyreSystem, block: usize, x: &[f64]) -> Vec<f64> {
    let b = &system.blocks[block];
    let mut out = vec![0.0; b.size()];
    for (k, o) in out.iter_mut().enumerate().take(b.structural_size()) {
        *o = (0..x.len()).map(|i| x[i] * b.basis[(i, k)]).sum();
    }
    out
}

/// The travelling parts of the inputs on block `block` (module docs).
fn harmonic_parts(
    system: &TyreSystem,
    block: usize,
    inputs: &[(String, SparseVector)],
) -> Vec<HarmonicPart> {
    let b = &system.blocks[block];
    let real = |v: Vec<f64>| -> Vec<c64> { v.into_iter().map(|x| c64::new(x, 0.0)).collect() };
    let (n, sym) = match (b.harmonic, &system.cyclic) {
        (Some(n), Some(sym)) if n > 0 => (n, sym),
        _ => {
            return vec![HarmonicPart {
                shift: 0.0,
                forces: inputs
                    .iter()
                    .map(|(_, f)| real(system.reduce_force(block, f)))
                    .collect(),
            }]
        }
    };
    let k = n as f64;
    if !is_doubled(n, sym.sectors()) {
        // the Nyquist harmonic: a standing cosine, half of it at each shift
        let half: Vec<Vec<c64>> = inputs
            .iter()
            .map(|(_, f)| {
                system
                    .reduce_force(block, f)
                    .into_iter()
                    .map(|x| c64::new(0.5 * x, 0.0))
                    .collect()
            })
            .collect();
        return vec![
            HarmonicPart {
                shift: k,
                forces: half.clone(),
            },
            HarmonicPart {
                shift: -k,
                forces: half,
            },
        ];
    }
    let ns = system.structure.n();
    let mut plus = Vec::new();
    let mut minus = Vec::new();
    for (_, f) in inputs {
        let mut full = vec![0.0; ns];
        for &(i, a) in f {
            if i < ns {
                full[i] += a;
            }
        }
        let part = sym.project(n, Side::Structural, &full);
        let turned = sym.quarter_turn(n, Side::Structural, &part);
        let fr = reduce_block_vector(system, block, &part);
        let gr = reduce_block_vector(system, block, &turned);
        // Pi_{+-n} f = (f +- j J f) / 2
        plus.push(
            fr.iter()
                .zip(&gr)
                .map(|(a, g)| c64::new(0.5 * a, 0.5 * g))
                .collect(),
        );
        minus.push(
            fr.iter()
                .zip(&gr)
                .map(|(a, g)| c64::new(0.5 * a, -0.5 * g))
                .collect(),
        );
    }
    vec![
        HarmonicPart {
            shift: k,
            forces: plus,
        },
        HarmonicPart {
            shift: -k,
            forces: minus,
        },
    ]
}

/// Fixed-frame subspace FRFs of a force fixed in space (module docs):
/// `values[output][input][frequency]`, ground-fixed drives and outputs, the kinds' factors
/// (`j w`, `-w^2`) at the drive's frequency. For a model at rest it is
/// [`TyreSystem::frf_subspace`] (to round-off).
pub fn fixed_frame_frf(
    system: &TyreSystem,
    inputs: &[(String, SparseVector)],
    outputs: &[(Observation, ResponseKind)],
    frequencies_hz: &[f64],
) -> Result<FrfData> {
    let spin = system.structure.spin_speed;
    if system.cyclic.is_none() && spin != 0.0 {
        return Err(Error::Input(
            "the fixed-frame FRF of a spinning tyre is computed per circumferential harmonic: \
             use the cyclic solver path (--solver auto or cyclic; the model must be \
             rotationally periodic), or ask for the rotating frame (--frame rotating)"
                .into(),
        ));
    }
    let tau = std::f64::consts::TAU;
    // every output's rotating-frame part, as a receptance: the kind is applied in the ground
    // frame below
    let receptances: Vec<(Observation, ResponseKind)> = outputs
        .iter()
        .map(|(o, _)| (o.clone(), ResponseKind::Receptance))
        .collect();
    let mut values =
        vec![vec![vec![c64::new(0.0, 0.0); frequencies_hz.len()]; inputs.len()]; outputs.len()];
    for (bi, b) in system.blocks.iter().enumerate() {
        if b.size() == 0 {
            continue;
        }
        let solver = b.reduced.response_solver()?;
        let obs: Vec<ReducedObservation> = outputs
            .iter()
            .map(|(o, _)| ReducedObservation::from_parts(system.reduce_observation(bi, o)))
            .collect();
        for part in harmonic_parts(system, bi, inputs) {
            let shift_hz = part.shift * spin / tau;
            // rotating-frame frequencies: those >= 0 directly, those < 0 through
            // H(-|w|) f = conj(H(|w|) conj(f))
            let (mut ahead, mut behind) = (Vec::new(), Vec::new());
            for (k, f) in frequencies_hz.iter().enumerate() {
                let f_rot = f + shift_hz;
                if f_rot >= 0.0 {
                    ahead.push((k, f_rot));
                } else {
                    behind.push((k, -f_rot));
                }
            }
            for (set, conjugate) in [(ahead, false), (behind, true)] {
                if set.is_empty() {
                    continue;
                }
                let forces: Vec<Vec<c64>> = if conjugate {
                    part.forces
                        .iter()
                        .map(|f| f.iter().map(|z| z.conj()).collect())
                        .collect()
                } else {
                    part.forces.clone()
                };
                let rot_hz: Vec<f64> = set.iter().map(|s| s.1).collect();
                let per_freq = reduced_sweep(&solver, &forces, &obs, &receptances, &rot_hz)?;
                for (&(k, _), per_input) in set.iter().zip(per_freq) {
                    let w = tau * frequencies_hz[k];
                    for (i, per_output) in per_input.into_iter().enumerate() {
                        for (o, v) in per_output.into_iter().enumerate() {
                            let v = if conjugate { v.conj() } else { v };
                            values[o][i][k] += v * outputs[o].1.factor(w);
                        }
                    }
                }
            }
        }
    }
    Ok(FrfData {
        frequencies_hz: frequencies_hz.to_vec(),
        outputs: outputs.iter().map(|(o, _)| o.name.clone()).collect(),
        inputs: inputs.iter().map(|(n, _)| n.clone()).collect(),
        values,
    })
}
