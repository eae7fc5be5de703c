//! The figures of `docs/rotation.md`'s fixed-frame FRF section: the default full tyre driven
//! at the contact point (`radial@90deg`, the bottom of the tread, pushing down), at rest and
//! spinning at 100 km/h, the drive and the responses fixed in space
//! (`analysis::rotation_frf`). Writes `docs/img/frf_rotating_point.png` (tread point mobility)
//! and `docs/img/frf_rotating_spindle.png` (vertical spindle force) and prints the peaks.
//!
//! ```sh
//! cargo run --release --example rotating_frf [OUT_DIR]
//! ```

use std::path::PathBuf;

use tyrering::analysis::frf::{frf_analysis, parse_point, parse_response, peaks, FrfRequest};
use tyrering::config::Config;
use tyrering::model::rotation::spin_of_speed;
use tyrering::model::Variant;
use tyrering::post::plot::{FrfCurve, FrfPlot, MagnitudeScale, Picture};
use tyrering::solve::frf::ResponseKind;

fn main() -> tyrering::Result<()> {
    let out = PathBuf::from(
        std::env::args()
            .nth(1)
            .unwrap_or_else(|| "docs/img".to_string()),
    );
    let freqs: Vec<f64> = (0..=1120).map(|k| 20.0 + 0.25 * k as f64).collect();
    let speeds = [0.0, 100.0];
    let mut reports = Vec::new();
    for v in speeds {
        let mut config = Config::load(None, &[])?;
        config.tyre.rotation_speed = spin_of_speed(v, config.tyre.effective_rolling_radius());
        let mut req = FrfRequest::new(
            Variant::Full,
            vec![parse_point("radial@90deg")?],
            vec![
                parse_response("radial@90deg")?,
                parse_response("spindle-fz")?,
            ],
            freqs.clone(),
        );
        req.kind = ResponseKind::Mobility;
        let t = std::time::Instant::now();
        let r = frf_analysis(&config, &req)?;
        println!(
            "{v} km/h ({:?} frame, Omega {:.3} rad/s): {:.2} s",
            r.frame,
            r.rotation_speed_rad_s,
            t.elapsed().as_secs_f64()
        );
        reports.push(r);
    }
    for (k, file) in [
        (0, "frf_rotating_point.png"),
        (1, "frf_rotating_spindle.png"),
    ] {
        let first = &reports[0].primary().pairs[k];
        let mut curves = Vec::new();
        for (v, r) in speeds.iter().zip(&reports) {
            let p = &r.primary().pairs[k];
            let label = if *v == 0.0 {
                "at rest".to_string()
            } else {
                format!("{v:.0} km/h, fixed frame")
            };
            let c = if *v == 0.0 {
                FrfCurve::measured(&label, &freqs, &p.values())
            } else {
                FrfCurve::calculated(&label, &freqs, &p.values())
            };
            curves.push(c);
            let pk = peaks(&freqs, &p.values(), 10)
                .iter()
                .map(|(f, m)| format!("{f:.2} ({m:.2e})"))
                .collect::<Vec<_>>()
                .join(", ");
            println!("{} at {v} km/h: peaks {pk}", p.name);
        }
        let fig = FrfPlot {
            title: format!(
                "{}, full tyre, drive and response fixed in space",
                first.name
            ),
            quantity: first.quantity.clone(),
            units: first.units.clone(),
            scale: MagnitudeScale::Log10,
            frequency_range: None,
            curves,
        };
        let path = out.join(file);
        Picture::Frf(&fig).save(&path, (900, 700))?;
        println!("wrote {}", path.display());
    }
    Ok(())
}
