//! Damped modes of the spinning tyre (`modes --speed-kmh V --damped`): the complex roots of
//! every block's reduced model `M_r q'' + (C_r + 2 Omega G_r) q' + (K_r + j H_r) q = 0` in the
//! co-rotating frame, each read as a forward or backward travelling wave
//! ([`super::rotation`]) and seen from the ground.
//!
//! Damping under rotation. The treadband's hysteretic loss and the sidewall dashpots turn
//! with the tyre, so in the co-rotating frame they keep their stationary form ("rotating
//! damping", Genta, "Dynamics of Rotating Systems", Springer 2005, Sec. 4.6); the reduced
//! model above is then exact in that frame, and its roots `lambda = -sigma + j omega_d` are
//! the damped waves.
//!
//! The ground frame. A wave `e^{lambda t} e^{-/+ j n theta}` of the tyre, seen at the fixed
//! angle `theta_g = theta + Omega t`, is `e^{(lambda +/- j n Omega) t}`: the frame change is
//! a pure phase, so the **decay rate `sigma` is the same in both frames** and only the
//! frequency moves, `f_fixed = f_rot +/- n Omega / 2 pi` (as for the undamped waves). The
//! fixed-frame damping ratio is therefore `zeta_fixed = sigma / |-sigma + j 2 pi f_fixed|`:
//! a backward wave, whose ground frequency falls with speed, shows a *larger* damping ratio
//! to a ground observer (it tends to 1 at the critical speed, where the pattern stands still
//! and only decays), a forward wave a smaller one. The half-power bandwidth of a peak of the
//! fixed-frame FRF is `sigma / pi` (Hz) in either frame.

use serde::Serialize;

use super::rotation::{
    classify, frame_rows, ring_equations, Direction, FrameRow, RotatingMode, SpinningRun,
};
use super::system::TyreSystem;
use crate::error::Result;

/// One damped wave of the spinning tyre.
#[derive(Debug, Clone, Serialize)]
pub struct DampedRotatingMode {
    /// Label, order, direction, frequencies in both frames (the damped frequency `Im lambda`
    /// in the rotating frame), identification.
    #[serde(flatten)]
    pub wave: RotatingMode,
    /// Decay rate `sigma = -Re lambda` (1/s), the same in both frames (module docs).
    pub decay_rate_per_s: f64,
    /// Damping ratio in the co-rotating frame, `sigma / |lambda|`.
    pub damping_ratio_rotating: f64,
    /// Damping ratio a ground observer sees, `sigma / |-sigma + j 2 pi f_fixed|`.
    pub damping_ratio_fixed: f64,
}

/// The ground-frame damping ratio of a wave of decay rate `sigma` (1/s) seen at `f_fixed`
/// (Hz) (module docs).
pub fn fixed_frame_damping_ratio(decay_rate: f64, frequency_fixed_hz: f64) -> f64 {
    let w = std::f64::consts::TAU * frequency_fixed_hz;
    decay_rate / decay_rate.hypot(w)
}

/// The damped waves of a spinning system (module docs), ascending by rotating-frame damped
/// frequency, from the reduced complex modes of every block ([`TyreSystem::complex_modes`],
/// whose viscous matrix holds `2 Omega G_r`). Roots below 0.5 Hz (the static root of the
/// uniform pressure) are left out.
pub fn damped_rotating_modes(system: &TyreSystem) -> Result<Vec<DampedRotatingMode>> {
    let spin = system.structure.spin_speed;
    let equations = ring_equations(system);
    let complex = system.complex_modes()?;
    let tau = std::f64::consts::TAU;
    let mut out: Vec<DampedRotatingMode> = complex
        .iter()
        .filter(|c| c.eigenvalue.im > tau * 0.5)
        .map(|c| {
            let wave = classify(system, c.block, &c.shape, c.eigenvalue.im, spin, &equations);
            let sigma = -c.eigenvalue.re;
            DampedRotatingMode {
                damping_ratio_fixed: fixed_frame_damping_ratio(sigma, wave.frequency_fixed_hz),
                damping_ratio_rotating: c.damping_ratio,
                decay_rate_per_s: sigma,
                wave,
            }
        })
        .collect();
    out.sort_by(|a, b| {
        a.wave
            .frequency_rotating_hz
            .total_cmp(&b.wave.frequency_rotating_hz)
    });
    Ok(out)
}

/// One row of the damped rotating-mode JSON: issue 13's fields plus the frame's damping ratio.
#[derive(Debug, Clone, Serialize)]
pub struct DampedFrameRow {
    /// Label, order, speed, frame, direction, frequency.
    #[serde(flatten)]
    pub row: FrameRow,
    /// Damping ratio in that frame.
    pub damping_ratio: f64,
}

/// The `modes --damped` report of a spinning tyre.
#[derive(Debug, Clone, Serialize)]
pub struct DampedRotatingModesReport {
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
    /// The damped waves.
    pub modes: Vec<DampedRotatingMode>,
    /// Every wave in both frames.
    pub rows: Vec<DampedFrameRow>,
    /// Wall time (s).
    pub timing_s: f64,
}

/// Builds the system of a spinning config and reports its damped waves (at most `count`).
pub fn damped_rotating_modes_report(
    config: &crate::config::Config,
    variant: crate::model::Variant,
    count: usize,
) -> Result<DampedRotatingModesReport> {
    let t0 = std::time::Instant::now();
    let run = SpinningRun::build(config, variant, count)?;
    let mut modes = damped_rotating_modes(&run.system)?;
    modes.truncate(count);
    let rows = modes
        .iter()
        .flat_map(|m| {
            let [rot, fix] = frame_rows(&m.wave, run.speed_kmh);
            [
                DampedFrameRow {
                    row: rot,
                    damping_ratio: m.damping_ratio_rotating,
                },
                DampedFrameRow {
                    row: fix,
                    damping_ratio: m.damping_ratio_fixed,
                },
            ]
        })
        .collect();
    Ok(DampedRotatingModesReport {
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

impl DampedRotatingModesReport {
    /// The mode table (text and CSV).
    pub fn table(&self) -> crate::post::table::Table {
        let mut t = crate::post::table::Table::new([
            "#",
            "mode",
            "n",
            "a",
            "direction",
            "rotating_hz",
            "zeta_rotating",
            "fixed_hz",
            "zeta_fixed",
            "tau",
            "ring",
            "wheel",
            "air",
        ]);
        for (k, m) in self.modes.iter().enumerate() {
            let w = &m.wave;
            t.push([
                (k + 1).to_string(),
                w.label.clone(),
                w.n.to_string(),
                w.a.to_string(),
                match w.direction {
                    Direction::Forward => "forward",
                    Direction::Backward => "backward",
                    Direction::Standing => "standing",
                }
                .to_string(),
                format!("{:.3}", w.frequency_rotating_hz),
                format!("{:.4}", m.damping_ratio_rotating),
                format!("{:.3}", w.frequency_fixed_hz),
                format!("{:.4}", m.damping_ratio_fixed),
                format!("{:+.3}", w.travelling_index),
                format!("{:.2}", w.id.energy_shares.ring),
                format!("{:.2}", w.id.energy_shares.wheel),
                format!("{:.2}", w.id.energy_shares.air),
            ]);
        }
        t
    }

    /// The human text.
    pub fn to_text(&self) -> String {
        format!(
            "{} model spinning at {:.3} rad/s ({:.1} km/h on r = {:.4} m), {} damped modes in {:.3} s ({})\nrotating frame: the co-rotating tyre; fixed: a ground observer, f_rot +/- n Omega / 2 pi (forward +, backward -); the decay rate is the same in both frames, zeta = sigma / |lambda| in each\n\n{}",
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
