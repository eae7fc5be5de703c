//! The Campbell diagram of the reduced model in the spin (`campbell`, the default;
//! `analysis::campbell_reduced`) against the exact reference, a whole analysis per speed
//! (`campbell --per-speed`, `analysis::campbell::campbell_analysis`): the second solver path.
//! At every speed every mode of the exact diagram has its counterpart (same label, order and
//! direction) in both frames, the critical speeds agree, and at rest the modes are the
//! stationary ones. Speeds off the sample spins (0, Omega_max / sqrt 2, Omega_max) are where
//! the interpolation in Omega^2 is tested.

use tyrering::analysis::campbell::{
    campbell_analysis, spins_of_speeds, CampbellReport, CampbellRequest,
};
use tyrering::analysis::campbell_reduced::{campbell_reduced_analysis, DEFAULT_SAMPLES};
use tyrering::analysis::rotation::FrameRow;
use tyrering::config::Config;
use tyrering::model::Variant;

fn request(
    config: &Config,
    variant: Variant,
    speeds: &[f64],
    count: usize,
    f_max: f64,
) -> CampbellRequest {
    CampbellRequest {
        variant,
        spins: spins_of_speeds(config, speeds),
        f_max_hz: f_max,
        count,
        solver: None,
    }
}

/// The rows of one speed and frame.
fn rows<'a>(r: &'a CampbellReport, speed: f64, frame: &str) -> Vec<&'a FrameRow> {
    r.rows
        .iter()
        .filter(|x| (x.speed_kmh - speed).abs() < 1e-9 && x.frame == frame)
        .collect()
}

/// The worst relative frequency difference over the exact modes below `f_edge` of every
/// speed and both frames, each matched to the reduced mode of the same label, order and
/// direction nearest in frequency (the cavity modes or the structural ones); panics on an exact
/// mode without a counterpart.
fn worst_difference(
    exact: &CampbellReport,
    reduced: &CampbellReport,
    f_edge: f64,
    acoustic: bool,
) -> (f64, String) {
    let mut worst = (0.0f64, String::new());
    for &speed in &exact.speeds_kmh {
        for frame in ["rotating", "fixed"] {
            let red = rows(reduced, speed, frame);
            // a mode's rows of the two frames are in the same order (`frame_rows`)
            let rotating = rows(exact, speed, "rotating");
            let mut used = vec![false; red.len()];
            for (i, e) in rows(exact, speed, frame).into_iter().enumerate() {
                let f_rot = rotating[i].frequency_hz;
                if f_rot > f_edge || e.label.starts_with("acoustic") != acoustic {
                    continue;
                }
                let best = red
                    .iter()
                    .enumerate()
                    .filter(|(j, x)| {
                        !used[*j] && x.label == e.label && x.n == e.n && x.direction == e.direction
                    })
                    .min_by(|a, b| {
                        (a.1.frequency_hz - e.frequency_hz)
                            .abs()
                            .total_cmp(&(b.1.frequency_hz - e.frequency_hz).abs())
                    });
                let (j, x) = best.unwrap_or_else(|| {
                    panic!(
                        "{speed} km/h {frame}: the exact {} ({:.3} Hz) has no reduced counterpart",
                        e.label, e.frequency_hz
                    )
                });
                used[j] = true;
                // relative to the rotating-frame frequency (the fixed one passes 0 Hz at a
                // critical speed)
                let d = (x.frequency_hz - e.frequency_hz).abs() / f_rot.max(1.0);
                if d > worst.0 {
                    worst = (
                        d,
                        format!(
                            "{} at {speed} km/h {frame}: {:.4} Hz exact, {:.4} Hz reduced",
                            e.label, e.frequency_hz, x.frequency_hz
                        ),
                    );
                }
            }
        }
    }
    worst
}

/// `tolerance` for the structural waves, `acoustic_tolerance` for the cavity modes.
fn compare(
    exact: &CampbellReport,
    reduced: &CampbellReport,
    f_edge: f64,
    tolerance: f64,
    acoustic_tolerance: f64,
) {
    // at rest: the stationary modes, the same rows
    let (e0, r0) = (rows(exact, 0.0, "rotating"), rows(reduced, 0.0, "rotating"));
    assert_eq!(e0.len(), r0.len(), "modes at rest");
    for (e, r) in e0.iter().zip(&r0) {
        assert_eq!((&e.label, e.n, e.direction), (&r.label, r.n, r.direction));
        assert!(
            (e.frequency_hz - r.frequency_hz).abs() <= 1e-12 * e.frequency_hz,
            "{} at rest: {} against {}",
            e.label,
            e.frequency_hz,
            r.frequency_hz
        );
    }
    for (acoustic, tol) in [(false, tolerance), (true, acoustic_tolerance)] {
        let (d, what) = worst_difference(exact, reduced, f_edge, acoustic);
        eprintln!("worst relative frequency difference (acoustic {acoustic}) {d:.3e}: {what}");
        assert!(d < tol, "{d:.3e} >= {tol:.1e}: {what}");
    }
    // the critical speeds: the same verdict for every order; the ground-fixed backward
    // frequency at the track's last speed within the tolerance
    for c in &exact.critical_speeds {
        let r = reduced
            .critical_speeds
            .iter()
            .find(|x| x.n == c.n)
            .unwrap_or_else(|| panic!("n = {}: no critical speed in the reduced diagram", c.n));
        assert_eq!(c.label, r.label, "n = {}", c.n);
        match (c.speed_kmh, r.speed_kmh) {
            (None, None) => {}
            (Some(a), Some(b)) => assert!((a - b).abs() < 1.0, "n = {}: {a} against {b} km/h", c.n),
            (a, b) => panic!("n = {}: critical speed {a:?} against {b:?}", c.n),
        }
        if c.last_speed_kmh == r.last_speed_kmh {
            let scale = c.fixed_frequency_at_last_speed_hz.abs().max(10.0);
            assert!(
                (c.fixed_frequency_at_last_speed_hz - r.fixed_frequency_at_last_speed_hz).abs()
                    < 2.0 * tolerance * scale,
                "n = {}: {} against {} Hz",
                c.n,
                c.fixed_frequency_at_last_speed_hz,
                r.fixed_frequency_at_last_speed_hz
            );
        }
    }
}

#[test]
fn reduced_campbell_of_the_ring_matches_the_per_speed_analysis() {
    let config = Config::paper_default();
    let speeds: Vec<f64> = (0..=10).map(|k| 25.0 * k as f64).collect();
    let req = request(&config, Variant::RingOnly, &speeds, 60, 300.0);
    let exact = campbell_analysis(&config, &req).expect("exact");
    let reduced = campbell_reduced_analysis(&config, &req, DEFAULT_SAMPLES).expect("reduced");
    assert!(reduced.reduction.is_some() && exact.reduction.is_none());
    // measured: 6.0e-5 ((5,1) bwd at 225 km/h; docs/rotation.md); no cavity
    compare(&exact, &reduced, 290.0, 5e-4, 1e-2);
}

#[test]
fn reduced_campbell_of_the_full_tyre_matches_the_per_speed_analysis() {
    let config = Config::paper_default();
    // 70 and 130 km/h lie between the sample speeds (0, 141.4, 200 km/h)
    let speeds = [0.0, 70.0, 130.0, 200.0];
    let req = request(&config, Variant::Full, &speeds, 80, 300.0);
    let exact = campbell_analysis(&config, &req).expect("exact");
    let reduced = campbell_reduced_analysis(&config, &req, DEFAULT_SAMPLES).expect("reduced");
    // measured at these speeds: structural waves within 1.8e-3, the cavity's n = 1 modes
    // within 6.6e-3 (over 0-200 km/h in steps of 10: 2.6e-3 and 1.2e-2; docs/rotation.md)
    compare(&exact, &reduced, 290.0, 1e-2, 2e-2);
}
