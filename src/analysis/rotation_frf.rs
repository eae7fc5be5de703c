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
//! The 3-D path has no harmonic blocks, but the same sum applies to its one block once the
//! drive is split into harmonics by the sector map of the (rotationally periodic) 3-D mesh
//! ([`periodicity_of`]): `Pi_{+-n} f = E_n (I +- j J) E_n^T f / 2` with the expansion `E_n` of
//! [`CyclicSymmetry::expand`], each part solved at `w +- n Omega` by the whole model — every
//! harmonic `n = 0 .. N/2` of the drive, so `N + 1` solves per frequency instead of two per
//! harmonic block. A model that is not rotationally periodic has no time-invariant
//! fixed-frame FRF at all and is refused.
//!
//! [`FixedFrameMethod::Direct`] solves the same sum with the unreduced matrices (the sparse
//! LU of `D(w + k Omega)` of each block: the harmonic's real form on the cyclic path, the
//! whole model on the 3-D path) instead of the reduced model: a force `a + j g` with real `a`,
//! `g` is answered by `H a + j H g`, two real right-hand sides, and
//! `H(-|w|) a = conj(H(|w|) a)` below zero.

use faer::c64;
use serde::Serialize;

use super::system::TyreSystem;
use crate::config::Config;
use crate::error::{Error, Result};
use crate::model::sector::{is_doubled, CyclicSymmetry, Side};
use crate::solve::frf::{
    direct_frf, reduced_sweep, FrfData, Observation, ReducedObservation, ResponseKind, SparseVector,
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

/// How the fixed-frame sum is solved.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum FixedFrameMethod {
    /// Each block's reduced damped model ([`TyreSystem::frf_subspace`]'s).
    #[default]
    Subspace,
    /// Each block's unreduced matrices, a sparse LU per shifted frequency
    /// ([`crate::solve::frf::direct_frf`]'s).
    Direct,
}

/// The sector map of the 3-D path's model for [`fixed_frame_frf_by`]: `None` on the cyclic
/// path (its blocks are the harmonics already) or at rest; an input error naming the reason
/// and the fix if a spinning 3-D model is not rotationally periodic.
pub fn periodicity_of(config: &Config, system: &TyreSystem) -> Result<Option<CyclicSymmetry>> {
    if system.cyclic.is_some() || system.structure.spin_speed == 0.0 {
        return Ok(None);
    }
    let pressure_nodes: &[crate::geometry::Vec3] =
        system.cavity.as_ref().map_or(&[], |c| &c.mesh.nodes);
    crate::solve::cyclic::detect(
        &system.structure,
        pressure_nodes,
        &super::system::divisions(config, system.variant),
    )
    .map(Some)
    .map_err(|why| {
        Error::Input(format!(
            "the fixed-frame FRF of a spinning tyre needs a rotationally periodic model (a \
             force fixed in space meets a different tyre at every instant otherwise), and this \
             one is not: {why}; make the parts' circumferential divisions share a divisor, or \
             ask for the rotating frame (--frame rotating)"
        ))
    })
}

/// One travelling part of the drives on a block: the spin multiple `shift` of the frequency
/// shift (`w_rot = w + shift Omega`) and per input the block force `real + j imag` over the
/// block's structural unknowns (`imag` `None`: a real force).
struct TravellingLoad {
    shift: f64,
    real: Vec<Vec<f64>>,
    imag: Option<Vec<Vec<f64>>>,
}

/// The travelling parts of harmonic `n` of the inputs, given their harmonic parts
/// `E_n^T f` (`projected`) and the map of a harmonic vector to block unknowns (`to_block`: the
/// identity on the cyclic path, `E_n` on the 3-D path): `n = 0` at `w`; the Nyquist harmonic,
/// a standing cosine, half at each of `w +- n Omega`; else `Pi_{+-n} f = (f +- j J f) / 2`.
fn harmonic_loads(
    sym: &CyclicSymmetry,
    n: usize,
    projected: &[Vec<f64>],
    to_block: &dyn Fn(&[f64]) -> Vec<f64>,
) -> Vec<TravellingLoad> {
    let scaled = |v: Vec<f64>, s: f64| -> Vec<f64> { v.into_iter().map(|x| s * x).collect() };
    let k = n as f64;
    if n == 0 {
        return vec![TravellingLoad {
            shift: 0.0,
            real: projected.iter().map(|h| to_block(h)).collect(),
            imag: None,
        }];
    }
    if !is_doubled(n, sym.sectors()) {
        let half: Vec<Vec<f64>> = projected.iter().map(|h| scaled(to_block(h), 0.5)).collect();
        return [k, -k]
            .map(|shift| TravellingLoad {
                shift,
                real: half.clone(),
                imag: None,
            })
            .into();
    }
    let real: Vec<Vec<f64>> = projected.iter().map(|h| scaled(to_block(h), 0.5)).collect();
    let turned: Vec<Vec<f64>> = projected
        .iter()
        .map(|h| scaled(to_block(&sym.quarter_turn(n, Side::Structural, h)), 0.5))
        .collect();
    vec![
        TravellingLoad {
            shift: k,
            real: real.clone(),
            imag: Some(turned.clone()),
        },
        TravellingLoad {
            shift: -k,
            real,
            imag: Some(turned.into_iter().map(|g| scaled(g, -1.0)).collect()),
        },
    ]
}

/// The travelling parts of the inputs on block `block` (module docs): per harmonic block its
/// own harmonic, on the 3-D path every harmonic of `periodicity` (or the inputs as they are,
/// at rest).
fn travelling_loads(
    system: &TyreSystem,
    block: usize,
    periodicity: Option<&CyclicSymmetry>,
    inputs: &[(String, SparseVector)],
) -> Vec<TravellingLoad> {
    let ns = system.structure.n();
    let full: Vec<Vec<f64>> = inputs
        .iter()
        .map(|(_, f)| {
            let mut x = vec![0.0; ns];
            for &(i, a) in f {
                if i < ns {
                    x[i] += a;
                }
            }
            x
        })
        .collect();
    let project = |sym: &CyclicSymmetry, n: usize| -> Vec<Vec<f64>> {
        full.iter()
            .map(|f| sym.project(n, Side::Structural, f))
            .collect()
    };
    match (system.blocks[block].harmonic, &system.cyclic, periodicity) {
        (Some(n), Some(sym), _) => harmonic_loads(sym, n, &project(sym, n), &|h| h.to_vec()),
        (None, _, Some(sym)) => sym
            .harmonics()
            .flat_map(|n| {
                harmonic_loads(sym, n, &project(sym, n), &|h| {
                    sym.expand(n, Side::Structural, h, ns)
                })
            })
            .collect(),
        _ => vec![TravellingLoad {
            shift: 0.0,
            real: full,
            imag: None,
        }],
    }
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

/// A dense vector's nonzeros.
fn sparse(x: &[f64]) -> SparseVector {
    x.iter()
        .enumerate()
        .filter(|e| *e.1 != 0.0)
        .map(|(i, &a)| (i, a))
        .collect()
}

/// An observation over the full equations moved to the unknowns of a harmonic block
/// (structural, then pressure): `E_n^T o` of each of its parts.
fn block_observation(system: &TyreSystem, block: usize, o: &Observation) -> Observation {
    let b = &system.blocks[block];
    if b.harmonic.is_none() {
        return o.clone();
    }
    let structural = b.matrices.tangent.nrows();
    let part = |v: &SparseVector| -> SparseVector {
        let (s, p) = system.project_full(block, v);
        let mut out = sparse(&s);
        out.extend(sparse(&p).into_iter().map(|(i, a)| (structural + i, a)));
        out
    };
    Observation {
        name: o.name.clone(),
        stiffness: part(&o.stiffness),
        hysteretic: part(&o.hysteretic),
        viscous: part(&o.viscous),
        mass: part(&o.mass),
    }
}

/// Receptances `[frequency][input][output]`.
type Responses = Vec<Vec<Vec<c64>>>;

/// Adds one travelling load's response to `values[output][input][frequency]`: `solve(f_rot,
/// conjugate)` gives `[frequency][input][output]` receptances at the rotating-frame
/// frequencies `|f + shift_hz|`, the physical ones below zero through `H(-|w|) x =
/// conj(H(|w|) conj(x))` when `conjugate`; the kinds' factors are the fixed frame's.
fn add_shifted(
    values: &mut [Vec<Vec<c64>>],
    frequencies_hz: &[f64],
    shift_hz: f64,
    kinds: &[ResponseKind],
    solve: &dyn Fn(&[f64], bool) -> Result<Responses>,
) -> Result<()> {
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
        let rot_hz: Vec<f64> = set.iter().map(|s| s.1).collect();
        let per_freq = solve(&rot_hz, conjugate)?;
        for (&(k, _), per_input) in set.iter().zip(per_freq) {
            let w = std::f64::consts::TAU * frequencies_hz[k];
            for (i, per_output) in per_input.into_iter().enumerate() {
                for (o, v) in per_output.into_iter().enumerate() {
                    values[o][i][k] += v * kinds[o].factor(w);
                }
            }
        }
    }
    Ok(())
}

/// Fixed-frame subspace FRFs of a force fixed in space on the cyclic path (module docs):
/// [`fixed_frame_frf_by`] with [`FixedFrameMethod::Subspace`] and no 3-D sector map. For a
/// model at rest it is [`TyreSystem::frf_subspace`] (to round-off).
pub fn fixed_frame_frf(
    system: &TyreSystem,
    inputs: &[(String, SparseVector)],
    outputs: &[(Observation, ResponseKind)],
    frequencies_hz: &[f64],
) -> Result<FrfData> {
    fixed_frame_frf_by(
        system,
        None,
        FixedFrameMethod::Subspace,
        inputs,
        outputs,
        frequencies_hz,
    )
}

/// Fixed-frame FRFs of a force fixed in space (module docs):
/// `values[output][input][frequency]`, ground-fixed drives and outputs, the kinds' factors
/// (`j w`, `-w^2`) at the drive's frequency, solved by `method`. On the 3-D path of a spinning
/// model `periodicity` is its sector map ([`periodicity_of`]); without one it is refused.
pub fn fixed_frame_frf_by(
    system: &TyreSystem,
    periodicity: Option<&CyclicSymmetry>,
    method: FixedFrameMethod,
    inputs: &[(String, SparseVector)],
    outputs: &[(Observation, ResponseKind)],
    frequencies_hz: &[f64],
) -> Result<FrfData> {
    let spin = system.structure.spin_speed;
    if system.cyclic.is_none() && periodicity.is_none() && spin != 0.0 {
        return Err(Error::Input(
            "the fixed-frame FRF of a spinning tyre is computed per circumferential harmonic: \
             on the 3-D path give the model's sector map (`periodicity_of`; the model must be \
             rotationally periodic), use the cyclic solver path, or ask for the rotating \
             frame (--frame rotating)"
                .into(),
        ));
    }
    let tau = std::f64::consts::TAU;
    // every output's rotating-frame part, as a receptance: the kind is applied in the ground
    // frame
    let kinds: Vec<ResponseKind> = outputs.iter().map(|o| o.1).collect();
    let mut values =
        vec![vec![vec![c64::new(0.0, 0.0); frequencies_hz.len()]; inputs.len()]; outputs.len()];
    for (bi, b) in system.blocks.iter().enumerate() {
        if b.size() == 0 {
            continue;
        }
        let loads = travelling_loads(system, bi, periodicity, inputs);
        match method {
            FixedFrameMethod::Subspace => {
                let solver = b.reduced.response_solver()?;
                let obs: Vec<ReducedObservation> = outputs
                    .iter()
                    .map(|(o, _)| ReducedObservation::from_parts(system.reduce_observation(bi, o)))
                    .collect();
                let receptances: Vec<(Observation, ResponseKind)> = outputs
                    .iter()
                    .map(|(o, _)| (o.clone(), ResponseKind::Receptance))
                    .collect();
                for load in &loads {
                    let forces: Vec<Vec<c64>> = (0..inputs.len())
                        .map(|i| {
                            let a = reduce_block_vector(system, bi, &load.real[i]);
                            let g = load
                                .imag
                                .as_ref()
                                .map(|g| reduce_block_vector(system, bi, &g[i]));
                            (0..a.len())
                                .map(|r| c64::new(a[r], g.as_ref().map_or(0.0, |g| g[r])))
                                .collect()
                        })
                        .collect();
                    let solve = |rot_hz: &[f64], conjugate: bool| {
                        let f: Vec<Vec<c64>> = if conjugate {
                            forces
                                .iter()
                                .map(|f| f.iter().map(|z| z.conj()).collect())
                                .collect()
                        } else {
                            forces.clone()
                        };
                        let mut r = reduced_sweep(&solver, &f, &obs, &receptances, rot_hz)?;
                        if conjugate {
                            r.iter_mut().flatten().flatten().for_each(|z| *z = z.conj());
                        }
                        Ok(r)
                    };
                    add_shifted(
                        &mut values,
                        frequencies_hz,
                        load.shift * spin / tau,
                        &kinds,
                        &solve,
                    )?;
                }
            }
            FixedFrameMethod::Direct => {
                let sys = match b.harmonic {
                    Some(_) => system.block_system(bi, true)?,
                    None => system.physical_system()?,
                };
                let receptances: Vec<(Observation, ResponseKind)> = outputs
                    .iter()
                    .map(|(o, _)| (block_observation(system, bi, o), ResponseKind::Receptance))
                    .collect();
                for load in &loads {
                    // the real and the imaginary parts as real right-hand sides
                    let mut rhs: Vec<(String, SparseVector)> = load
                        .real
                        .iter()
                        .map(|a| (String::new(), sparse(a)))
                        .collect();
                    if let Some(imag) = &load.imag {
                        rhs.extend(imag.iter().map(|g| (String::new(), sparse(g))));
                    }
                    let n_in = inputs.len();
                    let complex = load.imag.is_some();
                    let solve = |rot_hz: &[f64], conjugate: bool| {
                        let d = direct_frf(&sys, &rhs, &receptances, rot_hz)?;
                        let at = |o: usize, j: usize, k: usize| {
                            let z = d.values[o][j][k];
                            if conjugate {
                                z.conj()
                            } else {
                                z
                            }
                        };
                        Ok((0..rot_hz.len())
                            .map(|k| {
                                (0..n_in)
                                    .map(|i| {
                                        (0..receptances.len())
                                            .map(|o| {
                                                let a = at(o, i, k);
                                                if complex {
                                                    a + c64::new(0.0, 1.0) * at(o, n_in + i, k)
                                                } else {
                                                    a
                                                }
                                            })
                                            .collect()
                                    })
                                    .collect()
                            })
                            .collect())
                    };
                    add_shifted(
                        &mut values,
                        frequencies_hz,
                        load.shift * spin / tau,
                        &kinds,
                        &solve,
                    )?;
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
