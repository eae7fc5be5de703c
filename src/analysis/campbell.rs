//! The Campbell diagram of the spinning tyre (`tyrering campbell`, `docs/rotation.md`): the
//! modes of [`super::rotation::rotating_modes`] at a list of speeds, tracked across the speeds
//! by harmonic, direction and MAC of their ring fields (not by sort order), in the rotating
//! and the ground-fixed frame, with the critical (standing-wave) speed of every order: where a
//! backward wave's ground-fixed frequency `f_rot - n Omega / 2 pi` reaches zero, the wave
//! stands still in space (the standing-wave speed of the rolling tyre; Huang & Soedel, J. Sound
//! Vib. 115(2), 1987, whose rotating ring shows the same condition).

use std::time::Instant;

use serde::Serialize;

use super::rotation::{complex_mac, frame_rows, rotating_modes, Direction, FrameRow, RotatingMode};
use super::system::{SolverPath, SystemOptions, TyreSystem};
use crate::config::{Config, SolverChoice};
use crate::error::{Error, Result};
use crate::model::rotation::{speed_of_spin, spin_of_speed};
use crate::model::Variant;
use crate::post::table::Table;

/// Below this MAC of the ring fields a mode does not continue a track (a new track starts).
pub const TRACKING_MAC_LIMIT: f64 = 0.5;

/// What to compute.
#[derive(Debug, Clone)]
pub struct CampbellRequest {
    /// Variant.
    pub variant: Variant,
    /// Spin speeds (rad/s), ascending.
    pub spins: Vec<f64>,
    /// Modes whose rotating-frame frequency is below this (Hz).
    pub f_max_hz: f64,
    /// Structural modes per speed (the basis of [`TyreSystem`]).
    pub count: usize,
    /// Solver path (`None`: the config's).
    pub solver: Option<SolverChoice>,
}

/// A list of values `START:STOP:STEP` (inclusive of `STOP` when the steps land on it) or
/// `A,B,C`; `what` names the option in errors.
pub fn parse_list(spec: &str, what: &str) -> Result<Vec<f64>> {
    let bad = |why: &str| {
        Error::Input(format!(
            "{what} `{spec}`: {why}; give START:STOP:STEP (e.g. 0:200:10) or a comma list (e.g. 0,50,100)"
        ))
    };
    let number = |s: &str| -> Result<f64> {
        s.trim()
            .parse::<f64>()
            .ok()
            .filter(|v| v.is_finite())
            .ok_or_else(|| bad(&format!("`{s}` is not a number")))
    };
    let values: Vec<f64> = if spec.contains(':') {
        let parts: Vec<&str> = spec.split(':').collect();
        if parts.len() != 3 {
            return Err(bad("a range has three parts"));
        }
        let (a, b, step) = (number(parts[0])?, number(parts[1])?, number(parts[2])?);
        if step <= 0.0 || b < a {
            return Err(bad("the step must be positive and STOP not below START"));
        }
        let count = ((b - a) / step + 1e-9).floor() as usize + 1;
        if count > 1000 {
            return Err(bad("more than 1000 values"));
        }
        (0..count).map(|k| a + k as f64 * step).collect()
    } else {
        spec.split(',').map(number).collect::<Result<_>>()?
    };
    if values.is_empty() {
        return Err(bad("no values"));
    }
    if values.iter().any(|v| *v < 0.0) {
        return Err(bad(
            "speeds are not negative (the spin is about +y; give the magnitude)",
        ));
    }
    if values.windows(2).any(|w| w[1] <= w[0]) {
        return Err(bad("the values must increase"));
    }
    Ok(values)
}

/// One mode of a track at one speed.
#[derive(Debug, Clone, Serialize)]
pub struct TrackPoint {
    /// Road speed (km/h).
    pub speed_kmh: f64,
    /// Rotating-frame frequency (Hz).
    pub frequency_rotating_hz: f64,
    /// Ground-fixed frequency (Hz).
    pub frequency_fixed_hz: f64,
    /// MAC of the ring field with the track's previous point (`None` for the first).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub mac_to_previous: Option<f64>,
}

/// One mode followed across the speeds.
#[derive(Debug, Clone, Serialize)]
pub struct Track {
    /// Label at the first speed the mode appears (`(2,0) bwd`, ...).
    pub label: String,
    /// Circumferential order.
    pub n: usize,
    /// Cross-sectional index.
    pub a: usize,
    /// Direction.
    pub direction: Direction,
    /// Family of the first point's identification.
    pub family: crate::post::identify::ModeFamily,
    /// One entry per speed (`None` where the mode is above `--f-max` or not found).
    pub points: Vec<Option<TrackPoint>>,
    #[serde(skip)]
    last_field: Vec<faer::c64>,
    /// The identification label (without direction) of the last point.
    #[serde(skip)]
    last_label: String,
    /// The rotating-frame frequency of the last point (Hz).
    #[serde(skip)]
    last_frequency_hz: f64,
}

/// The critical speed of an order.
#[derive(Debug, Clone, Serialize)]
pub struct CriticalSpeed {
    /// Circumferential order n.
    pub n: usize,
    /// The backward track it belongs to.
    pub label: String,
    /// Speed (km/h) where the ground-fixed backward frequency is 0 (linear interpolation
    /// between the two speeds around the sign change); `None`: above the range.
    pub speed_kmh: Option<f64>,
    /// The last speed (km/h) of the track (the highest speed, or where the wave left
    /// `--f-max`).
    pub last_speed_kmh: f64,
    /// The ground-fixed backward frequency there (Hz).
    pub fixed_frequency_at_last_speed_hz: f64,
}

/// The `campbell` report.
#[derive(Debug, Clone, Serialize)]
pub struct CampbellReport {
    /// Variant name.
    pub variant: String,
    /// Solver path (of the first speed).
    pub solver: SolverPath,
    /// Rolling radius (m) of the km/h scale.
    pub rolling_radius_m: f64,
    /// Speeds (km/h).
    pub speeds_kmh: Vec<f64>,
    /// Spin speeds (rad/s).
    pub spins_rad_s: Vec<f64>,
    /// `--f-max` (Hz).
    pub f_max_hz: f64,
    /// Tracked modes.
    pub tracks: Vec<Track>,
    /// Critical speed of every order n >= 1 with a backward track.
    pub critical_speeds: Vec<CriticalSpeed>,
    /// Every mode at every speed in both frames (issue 13's rows).
    pub rows: Vec<FrameRow>,
    /// Wall time (s) of each speed (build, prestate, reduction, modes).
    pub seconds_per_speed: Vec<f64>,
    /// What each speed's time went to (s): the system's stages
    /// ([`crate::analysis::system::SystemTiming`]; the per-harmonic stages summed over the
    /// harmonics solved in parallel) and the travelling waves (gyroscopic eigen solves and
    /// their classification, wall time).
    pub stage_seconds: Vec<SpeedCost>,
    /// The reduced model in the spin that computed the speeds
    /// ([`super::campbell_reduced`]); `None`: every speed was a whole analysis (`--per-speed`).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub reduction: Option<super::campbell_reduced::SpinReductionSummary>,
    /// Total wall time (s).
    pub timing_s: f64,
}

/// The cost of one speed of a Campbell diagram (s).
#[derive(Debug, Clone, Serialize)]
pub struct SpeedCost {
    /// The system's stages: build, prestate, structural modes, acoustic modes, projection.
    pub system: crate::analysis::system::SystemTiming,
    /// The travelling waves ([`rotating_modes`]), wall time.
    pub waves_s: f64,
}

/// Continues the tracks with the modes of speed index `k`.
fn extend_tracks(
    tracks: &mut Vec<Track>,
    modes: &[RotatingMode],
    k: usize,
    speed: f64,
    count: usize,
) {
    let mut cand: Vec<(f64, usize, usize)> = Vec::new();
    for (t, tr) in tracks.iter().enumerate() {
        if k == 0 || tr.points[k - 1].is_none() {
            continue;
        }
        for (j, m) in modes.iter().enumerate() {
            if m.n == tr.n && m.direction == tr.direction {
                cand.push((complex_mac(&tr.last_field, &m.ring_field), t, j));
            }
        }
    }
    cand.sort_by(|a, b| b.0.total_cmp(&a.0));
    let mut used_track = vec![false; tracks.len()];
    let mut used_mode = vec![false; modes.len()];
    for (mac, t, j) in cand {
        if mac < TRACKING_MAC_LIMIT || used_track[t] || used_mode[j] {
            continue;
        }
        used_track[t] = true;
        used_mode[j] = true;
        let m = &modes[j];
        tracks[t].points[k] = Some(TrackPoint {
            speed_kmh: speed,
            frequency_rotating_hz: m.frequency_rotating_hz,
            frequency_fixed_hz: m.frequency_fixed_hz,
            mac_to_previous: Some(mac),
        });
        tracks[t].last_field = m.ring_field.clone();
        tracks[t].last_label = m.id.label.clone();
        tracks[t].last_frequency_hz = m.frequency_rotating_hz;
    }
    // a mode whose ring field changed too much (an acoustic mode, whose small ring motion
    // follows whichever structural wave it couples to) continues the track of the same order,
    // direction and identification nearest in frequency, within 5 %
    for (j, m) in modes.iter().enumerate() {
        if used_mode[j] || k == 0 {
            continue;
        }
        let best = tracks
            .iter()
            .enumerate()
            .filter(|(t, tr)| {
                !used_track[*t]
                    && tr.points[k - 1].is_some()
                    && tr.n == m.n
                    && tr.direction == m.direction
                    && tr.last_label == m.id.label
                    && (tr.last_frequency_hz / m.frequency_rotating_hz - 1.0).abs() < 0.05
            })
            .min_by(|a, b| {
                (a.1.last_frequency_hz - m.frequency_rotating_hz)
                    .abs()
                    .total_cmp(&(b.1.last_frequency_hz - m.frequency_rotating_hz).abs())
            })
            .map(|(t, _)| t);
        if let Some(t) = best {
            used_track[t] = true;
            used_mode[j] = true;
            tracks[t].points[k] = Some(TrackPoint {
                speed_kmh: speed,
                frequency_rotating_hz: m.frequency_rotating_hz,
                frequency_fixed_hz: m.frequency_fixed_hz,
                mac_to_previous: Some(complex_mac(&tracks[t].last_field, &m.ring_field)),
            });
            tracks[t].last_field = m.ring_field.clone();
            tracks[t].last_frequency_hz = m.frequency_rotating_hz;
        }
    }
    for (j, m) in modes.iter().enumerate() {
        if used_mode[j] {
            continue;
        }
        let mut points = vec![None; count];
        points[k] = Some(TrackPoint {
            speed_kmh: speed,
            frequency_rotating_hz: m.frequency_rotating_hz,
            frequency_fixed_hz: m.frequency_fixed_hz,
            mac_to_previous: None,
        });
        tracks.push(Track {
            label: m.label.clone(),
            n: m.n,
            a: m.a,
            direction: m.direction,
            family: m.id.family,
            points,
            last_field: m.ring_field.clone(),
            last_label: m.id.label.clone(),
            last_frequency_hz: m.frequency_rotating_hz,
        });
    }
}

/// The critical speed of every order from its lowest backward track.
fn critical_speeds(tracks: &[Track]) -> Vec<CriticalSpeed> {
    let mut out: Vec<CriticalSpeed> = Vec::new();
    let mut orders: Vec<usize> = tracks
        .iter()
        .filter(|t| t.direction == Direction::Backward)
        .map(|t| t.n)
        .collect();
    orders.sort_unstable();
    orders.dedup();
    for n in orders {
        // the backward in-plane wave (n,0) of the order (the tyre's standing wave), else the
        // lowest backward track (by its first point's frequency)
        let first = |t: &Track| {
            t.points
                .iter()
                .flatten()
                .next()
                .map_or(f64::INFINITY, |p| p.frequency_rotating_hz)
        };
        let in_plane =
            |t: &Track| t.a == 0 && t.family == crate::post::identify::ModeFamily::Radial;
        let Some(track) = tracks
            .iter()
            .filter(|t| t.n == n && t.direction == Direction::Backward)
            .min_by(|a, b| {
                (!in_plane(a), first(a))
                    .partial_cmp(&(!in_plane(b), first(b)))
                    .unwrap_or(std::cmp::Ordering::Equal)
            })
        else {
            continue;
        };
        let pts: Vec<&TrackPoint> = track.points.iter().flatten().collect();
        let mut speed = None;
        for w in pts.windows(2) {
            let (a, b) = (w[0], w[1]);
            if a.frequency_fixed_hz > 0.0 && b.frequency_fixed_hz <= 0.0 {
                let s = a.frequency_fixed_hz / (a.frequency_fixed_hz - b.frequency_fixed_hz);
                speed = Some(a.speed_kmh + s * (b.speed_kmh - a.speed_kmh));
                break;
            }
        }
        if speed.is_none() && pts.first().is_some_and(|p| p.frequency_fixed_hz <= 0.0) {
            speed = pts.first().map(|p| p.speed_kmh);
        }
        out.push(CriticalSpeed {
            n,
            label: track.label.clone(),
            speed_kmh: speed,
            last_speed_kmh: pts.last().map_or(f64::NAN, |p| p.speed_kmh),
            fixed_frequency_at_last_speed_hz: pts.last().map_or(f64::NAN, |p| p.frequency_fixed_hz),
        });
    }
    out
}

/// Computes the Campbell diagram of a config, every speed a whole analysis (build, prestate,
/// Lanczos, reduction: the exact reference, `campbell --per-speed`; the default is
/// [`super::campbell_reduced::campbell_reduced_analysis`]).
pub fn campbell_analysis(config: &Config, request: &CampbellRequest) -> Result<CampbellReport> {
    let t0 = Instant::now();
    check_request(request)?;
    let radius = config.tyre.effective_rolling_radius();
    let mut per_speed = Vec::new();
    let mut seconds = Vec::new();
    let mut stages = Vec::new();
    let mut solver = None;
    let count = request.spins.len();
    let mut previous: Option<TyreSystem> = None;
    for (k, &spin) in request.spins.iter().enumerate() {
        let t = Instant::now();
        let mut c = config.clone();
        c.tyre.rotation_speed = spin;
        let _stage = crate::progress::stage(format!(
            "campbell: {:.1} km/h ({} of {count})",
            speed_of_spin(spin, radius),
            k + 1
        ));
        // the previous speed's cavity, cyclic symmetry and rim stations serve this one (the
        // spin changes none of them; bit-identical to a fresh build)
        let system = TyreSystem::build_reusing(
            &c,
            request.variant,
            &SystemOptions {
                structural_modes: request.count,
                solver: request.solver,
                ..Default::default()
            },
            previous.take(),
        )?;
        let t_waves = Instant::now();
        let modes: Vec<RotatingMode> = rotating_modes(&system)?
            .into_iter()
            .filter(|m| m.frequency_rotating_hz <= request.f_max_hz)
            .collect();
        stages.push(SpeedCost {
            system: system.timing.clone(),
            waves_s: t_waves.elapsed().as_secs_f64(),
        });
        per_speed.push(modes);
        solver.get_or_insert(system.path.clone());
        previous = Some(system);
        seconds.push(t.elapsed().as_secs_f64());
    }
    let mut report = report_of_modes(
        request,
        radius,
        &per_speed,
        solver.expect("at least one speed"),
        seconds,
    );
    report.stage_seconds = stages;
    report.timing_s = t0.elapsed().as_secs_f64();
    Ok(report)
}

/// The checks of a request both methods share: speeds given, a positive `--f-max`.
pub(crate) fn check_request(request: &CampbellRequest) -> Result<()> {
    if request.spins.is_empty() {
        return Err(Error::Input("campbell: no speeds".into()));
    }
    if !(request.f_max_hz.is_finite() && request.f_max_hz > 0.0) {
        return Err(Error::Input(format!(
            "--f-max {}: give a positive frequency in Hz",
            request.f_max_hz
        )));
    }
    Ok(())
}

/// The report of the modes of every speed (already filtered to `--f-max`): the tracks, the
/// rows of both frames and the critical speeds. `stage_seconds`, `reduction` and `timing_s`
/// are left for the caller.
pub(crate) fn report_of_modes(
    request: &CampbellRequest,
    radius: f64,
    per_speed: &[Vec<RotatingMode>],
    solver: SolverPath,
    seconds: Vec<f64>,
) -> CampbellReport {
    let count = request.spins.len();
    let mut tracks: Vec<Track> = Vec::new();
    let mut rows = Vec::new();
    for (k, (&spin, modes)) in request.spins.iter().zip(per_speed).enumerate() {
        let speed = speed_of_spin(spin, radius);
        for m in modes {
            rows.extend(frame_rows(m, speed));
        }
        extend_tracks(&mut tracks, modes, k, speed, count);
    }
    let critical = critical_speeds(&tracks);
    CampbellReport {
        variant: request.variant.name().to_string(),
        solver,
        rolling_radius_m: radius,
        speeds_kmh: request
            .spins
            .iter()
            .map(|&w| speed_of_spin(w, radius))
            .collect(),
        spins_rad_s: request.spins.clone(),
        f_max_hz: request.f_max_hz,
        tracks,
        critical_speeds: critical,
        rows,
        seconds_per_speed: seconds,
        stage_seconds: Vec::new(),
        reduction: None,
        timing_s: 0.0,
    }
}

/// Spins (rad/s) of road speeds (km/h) on the config's rolling radius.
pub fn spins_of_speeds(config: &Config, speeds_kmh: &[f64]) -> Vec<f64> {
    let r = config.tyre.effective_rolling_radius();
    speeds_kmh.iter().map(|&v| spin_of_speed(v, r)).collect()
}

impl CampbellReport {
    /// The long table (CSV): one row per mode, speed and frame.
    pub fn table(&self) -> Table {
        let mut t = Table::new([
            "label",
            "n",
            "a",
            "speed_kmh",
            "frame",
            "direction",
            "frequency_hz",
        ]);
        for r in &self.rows {
            t.push([
                r.label.clone(),
                r.n.to_string(),
                r.a.to_string(),
                format!("{:.3}", r.speed_kmh),
                r.frame.to_string(),
                format!("{:?}", r.direction).to_lowercase(),
                format!("{:.4}", r.frequency_hz),
            ]);
        }
        t
    }

    /// The Campbell table: one line per track and frame, one column per speed (at most 11
    /// columns in the text; the CSV and JSON carry every speed).
    pub fn to_text(&self) -> String {
        let stride = self.speeds_kmh.len().div_ceil(11).max(1);
        let cols: Vec<usize> = (0..self.speeds_kmh.len()).step_by(stride).collect();
        let mut head = vec!["mode".to_string(), "frame".to_string()];
        head.extend(
            cols.iter()
                .map(|&k| format!("{:.0} km/h", self.speeds_kmh[k])),
        );
        let mut t = Table::new(head);
        let mut order: Vec<usize> = (0..self.tracks.len()).collect();
        let first = |tr: &Track| {
            tr.points
                .iter()
                .flatten()
                .next()
                .map_or(f64::INFINITY, |p| p.frequency_rotating_hz)
        };
        order.sort_by(|&a, &b| first(&self.tracks[a]).total_cmp(&first(&self.tracks[b])));
        for &i in &order {
            let tr = &self.tracks[i];
            for frame in ["rotating", "fixed"] {
                let mut row = vec![
                    if frame == "rotating" {
                        tr.label.clone()
                    } else {
                        String::new()
                    },
                    frame.to_string(),
                ];
                row.extend(cols.iter().map(|&k| match &tr.points[k] {
                    Some(p) => format!(
                        "{:.2}",
                        if frame == "rotating" {
                            p.frequency_rotating_hz
                        } else {
                            p.frequency_fixed_hz
                        }
                    ),
                    None => "-".to_string(),
                }));
                t.push(row);
            }
        }
        let mut s = format!(
            "Campbell diagram, {} model ({}), {} speeds {:.0}-{:.0} km/h (rolling radius {:.4} m), modes below {:.0} Hz (rotating frame), {:.2} s ({:.2} s per speed)\n\n",
            self.variant,
            self.solver.describe(),
            self.speeds_kmh.len(),
            self.speeds_kmh.first().copied().unwrap_or(0.0),
            self.speeds_kmh.last().copied().unwrap_or(0.0),
            self.rolling_radius_m,
            self.f_max_hz,
            self.timing_s,
            self.timing_s / self.speeds_kmh.len().max(1) as f64
        );
        if !self.stage_seconds.is_empty() {
            let k = self.stage_seconds.len() as f64;
            let mean =
                |f: &dyn Fn(&SpeedCost) -> f64| self.stage_seconds.iter().map(f).sum::<f64>() / k;
            s.push_str(&format!(
                "per speed (mean): build {:.2} s, prestate {:.2} s, structural modes {:.2} s, acoustic modes {:.2} s, projection {:.2} s (summed over the harmonics), waves {:.2} s\n\n",
                mean(&|c| c.system.build_s),
                mean(&|c| c.system.prestress_s),
                mean(&|c| c.system.structural_modes_s),
                mean(&|c| c.system.acoustic_modes_s),
                mean(&|c| c.system.projection_s),
                mean(&|c| c.waves_s),
            ));
        }
        if let Some(r) = &self.reduction {
            s.push_str(&r.describe());
        }
        s.push_str(&t.to_text());
        s.push_str(
            "\ncritical (standing-wave) speeds: backward wave fixed at 0 Hz in the ground frame\n",
        );
        for c in &self.critical_speeds {
            match c.speed_kmh {
                Some(v) => s.push_str(&format!("  n = {:>2} ({}): {v:.1} km/h\n", c.n, c.label)),
                None => s.push_str(&format!(
                    "  n = {:>2} ({}): above the range (ground-fixed {:.2} Hz at {:.0} km/h{})\n",
                    c.n,
                    c.label,
                    c.fixed_frequency_at_last_speed_hz,
                    c.last_speed_kmh,
                    if c.last_speed_kmh < self.speeds_kmh.last().copied().unwrap_or(0.0) {
                        ", where it leaves --f-max"
                    } else {
                        ""
                    }
                )),
            }
        }
        s
    }

    /// The Campbell plot (ground-fixed frame and rotating frame side by side).
    pub fn write_plot(&self, path: &std::path::Path) -> Result<()> {
        let curves: Vec<crate::post::plot_campbell::CampbellCurve> = self
            .tracks
            .iter()
            .map(|t| crate::post::plot_campbell::CampbellCurve {
                label: t.label.clone(),
                n: t.n,
                backward: t.direction == Direction::Backward,
                standing: t.direction == Direction::Standing,
                rotating: t
                    .points
                    .iter()
                    .flatten()
                    .map(|p| (p.speed_kmh, p.frequency_rotating_hz))
                    .collect(),
                fixed: t
                    .points
                    .iter()
                    .flatten()
                    .map(|p| (p.speed_kmh, p.frequency_fixed_hz))
                    .collect(),
            })
            .collect();
        let plot = crate::post::plot_campbell::CampbellPlot {
            title: format!("Campbell diagram, {} model", self.variant),
            curves,
            speed_range_kmh: (
                self.speeds_kmh.first().copied().unwrap_or(0.0),
                self.speeds_kmh.last().copied().unwrap_or(1.0),
            ),
            f_max_hz: self.f_max_hz,
            rolling_radius_m: self.rolling_radius_m,
        };
        plot.save(path, (1400, 700))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn speed_lists_parse_and_bad_ones_are_refused() {
        assert_eq!(
            parse_list("0:200:50", "--speed-kmh").unwrap(),
            vec![0.0, 50.0, 100.0, 150.0, 200.0]
        );
        assert_eq!(
            parse_list("0,50,100", "--speed-kmh").unwrap(),
            vec![0.0, 50.0, 100.0]
        );
        assert_eq!(parse_list("0:200:10", "--speed-kmh").unwrap().len(), 21);
        for bad in ["", "a", "0:1", "10:0:1", "0:10:0", "0,0", "-5,1", "1,nan"] {
            assert!(parse_list(bad, "--speed-kmh").is_err(), "{bad}");
        }
    }
}
