//! Prints the tables of `docs/ring-verification.md`: the ring-only FE model under the
//! analytical ring's assumptions (Section 2 of the paper), then the paper's settings switched
//! on one at a time (and off one at a time from the default), against the analytical ring.
//!
//! `cargo run --release --example ring_verification > tables.md` (about a minute).

#[path = "../tests/common_ring/mod.rs"]
mod common_ring;

use common_ring::*;
use tyrering::analytical::ring::PretensionModel;
use tyrering::post::identify::ModeFamily;

/// The analytical ring's assumptions with the pressure on the mid-surface.
const BASE: [&str; 5] = [
    "sidewall.placement=distributed",
    "treadband.poisson_ratio=0",
    "prestress.axial_edge_tension=0",
    "sidewall.mass=0",
    "prestress.pressure_surface=mid",
];

/// The paper's settings: (name, setting, the base's opposite).
const SETTINGS: [(&str, &str, &str); 5] = [
    (
        "inner surface",
        "prestress.pressure_surface=inner",
        "prestress.pressure_surface=mid",
    ),
    (
        "edge springs",
        "sidewall.placement=edges",
        "sidewall.placement=distributed",
    ),
    (
        "nu = 0.45",
        "treadband.poisson_ratio=0.45",
        "treadband.poisson_ratio=0",
    ),
    (
        "N_yy = 8250 N/m",
        "prestress.axial_edge_tension=8250",
        "prestress.axial_edge_tension=0",
    ),
    (
        "sidewall mass 2.665 kg (0.70 kg on the ring edges)",
        "sidewall.mass=2.665",
        "sidewall.mass=0",
    ),
];

/// The modes of the tables: (label, family) — `None` = the lowest entry with the label.
fn modes() -> Vec<(String, Option<ModeFamily>)> {
    let mut m: Vec<(String, Option<ModeFamily>)> = vec![
        ("axial".into(), None),
        ("torsion".into(), None),
        ("(1,0)".into(), Some(ModeFamily::Radial)),
    ];
    m.extend((2..=8).map(|n| (format!("({n},0)"), Some(ModeFamily::Radial))));
    m.extend((1..=4).map(|n| (format!("({n},1)"), None)));
    m.push(("breathing".into(), None));
    m
}

fn analytical(run: &RingRun, label: &str, model: PretensionModel) -> Option<f64> {
    let r = run.analytical(model);
    if let Some(n) = label
        .strip_prefix('(')
        .and_then(|s| s.strip_suffix(",0)"))
        .and_then(|s| s.parse::<u32>().ok())
    {
        return Some(radial_hz(&r, n));
    }
    RIGID_MODES
        .contains(&label)
        .then(|| rigid_mode_hz(&r, label))
}

fn frequency(run: &RingRun, label: &str, family: Option<ModeFamily>) -> f64 {
    run.entries(label, family)
        .first()
        .map(|m| m.frequency_hz)
        .unwrap_or(f64::NAN)
}

fn main() {
    let base = RingRun::new(&BASE, 60);
    let mut one_on = Vec::new();
    for (_, on, _) in SETTINGS {
        let mut o = BASE.to_vec();
        o.push(on);
        one_on.push(RingRun::new(&o, 60));
    }
    let default = RingRun::new(&[], 60);
    let mut one_off = Vec::new();
    for (_, _, off) in SETTINGS {
        one_off.push(RingRun::new(&[off], 60));
    }

    println!("### Prestate\n");
    println!("| model | N_theta FE (N/m) | N_yy FE (N/m) | u_r mean (mm) |");
    println!("|---|---|---|---|");
    let pre = |name: &str, r: &RingRun| {
        println!(
            "| {name} | {:.0} | {:.0} | {:.4} |",
            r.hoop_resultant(),
            r.axial_resultant(),
            1e3 * r.mean_radial_displacement()
        )
    };
    pre("base (analytical assumptions, mid-surface)", &base);
    for ((name, _, _), r) in SETTINGS.iter().zip(&one_on) {
        pre(&format!("base + {name}"), r);
    }
    pre("default (all settings)", &default);
    let a = base.analytical(PretensionModel::Equilibrium);
    println!(
        "\nEq. 5: N = {:.0} N/m (pR = {:.0} N/m).\n",
        a.pretension,
        a.pressure * a.radius
    );

    println!("### One setting at a time, from the analytical configuration\n");
    print!("| mode | Eqs. 1-2, N = pR | Eqs. 1-2, Eq. 5 | base FE |");
    for (name, _, _) in SETTINGS {
        print!(" + {name} |");
    }
    println!(" default FE | default vs Eq. 5 |");
    print!("|---|---|---|---|");
    for _ in SETTINGS {
        print!("---|");
    }
    println!("---|---|");
    for (label, family) in modes() {
        let fb = frequency(&base, &label, family);
        let am = analytical(&base, &label, PretensionModel::Membrane);
        let ae = analytical(&base, &label, PretensionModel::Equilibrium);
        let show = |x: Option<f64>| x.map_or("".to_string(), |v| format!("{v:.2}"));
        print!("| {label} | {} | {} | {fb:.2} |", show(am), show(ae));
        for r in &one_on {
            print!(" {:+.2} % |", 100.0 * rel(frequency(r, &label, family), fb));
        }
        let fd = frequency(&default, &label, family);
        println!(
            " {fd:.2} | {} |",
            ae.map_or("".to_string(), |v| format!("{:+.2} %", 100.0 * rel(fd, v)))
        );
    }

    println!("\n### One setting at a time switched off, from the default\n");
    print!("| mode | default FE |");
    for (name, _, _) in SETTINGS {
        print!(" without {name} |");
    }
    println!();
    print!("|---|---|");
    for _ in SETTINGS {
        print!("---|");
    }
    println!();
    for (label, family) in modes() {
        let fd = frequency(&default, &label, family);
        print!("| {label} | {fd:.2} |");
        for r in &one_off {
            print!(" {:+.2} % |", 100.0 * rel(frequency(r, &label, family), fd));
        }
        println!();
    }
}
