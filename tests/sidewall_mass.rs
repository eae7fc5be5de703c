//! The sidewall mass from the tyre's construction (`analytical::sidewall_mass`) against
//! independent references, and the validation of `tyre.mass` / `sidewall.mass` /
//! `sidewall.bead_mass` / `sidewall.ring_mass_fraction`.
//!
//! - The Fig. 8 arc in closed form against the cavity mesher's arc (found by bisection in
//!   `mesh::cavity`, an independent construction): length, surface of revolution and the
//!   kinetic-energy share from a 2000-segment polyline of its nodes.
//! - The default estimate against a hand calculation from the cited figures (5 mm at 1150
//!   kg/m3 over that surface, 0.2268 kg of wire per 14 in bead scaled to the 16 in bead, a
//!   75 mm2 apex at 1200 kg/m3).
//! - The lumped masses of the built model add up to the configured split.

use std::f64::consts::{PI, TAU};

use tyrering::config::{Config, ConfigError};
use tyrering::mesh::cavity::{from_config, section_mesh};
use tyrering::model::structural::StructuralModel;
use tyrering::model::Variant;

fn load(sets: &[&str]) -> Result<Config, ConfigError> {
    Config::load(
        None,
        &sets.iter().map(|s| s.to_string()).collect::<Vec<_>>(),
    )
}

/// Length, surface area and kinetic-energy ring share of a polyline `(y, r)` from bead to ring.
fn polyline_properties(p: &[[f64; 2]]) -> (f64, f64, f64) {
    let seg: Vec<f64> = p
        .windows(2)
        .map(|w| (w[1][0] - w[0][0]).hypot(w[1][1] - w[0][1]))
        .collect();
    let length: f64 = seg.iter().sum();
    let (mut area, mut num, mut s0) = (0.0, 0.0, 0.0);
    for (w, ds) in p.windows(2).zip(&seg) {
        let rm = 0.5 * (w[0][1] + w[1][1]);
        let sm = (s0 + 0.5 * ds) / length;
        area += TAU * rm * ds;
        num += rm * sm * sm * ds;
        s0 += ds;
    }
    let den: f64 = area / TAU;
    (length, area, num / den)
}

#[test]
fn fig8_arc_matches_the_cavity_meshers_arc() {
    let c = Config::paper_default();
    let arcs = c
        .sidewall_arcs()
        .expect("the paper's tyre has a sidewall arc");
    let (section, _) = from_config(&c);
    let n = 2000;
    let mesh = section_mesh(&section, 12, n).unwrap();
    // left sidewall: axial station 0, radial stations 0 (bead) ..= n (ring edge)
    let left: Vec<[f64; 2]> = (0..=n).map(|j| mesh.nodes[mesh.node(0, j)]).collect();
    let (length, area, share) = polyline_properties(&left);
    let a = arcs[0];
    println!(
        "arc R_s = {:.5} m, theta_s = {:.3} deg, L = {:.5} m (polyline {length:.5}), A = {:.5} m2 (polyline {area:.5}), share {:.5} (polyline {share:.5})",
        a.radius,
        a.angle().to_degrees(),
        a.length(),
        a.surface_area(),
        a.ring_share()
    );
    // chord error of 2000 segments: (dphi)^2 / 24 ~ 1e-8
    assert!((a.length() / length - 1.0).abs() < 1e-6);
    assert!((a.surface_area() / area - 1.0).abs() < 1e-6);
    assert!((a.ring_share() - share).abs() < 1e-6);
    // a uniform wall would give exactly 1/3; the wall's mass grows with r towards the ring
    assert!(a.ring_share() > 1.0 / 3.0 && a.ring_share() < 0.4);
}

#[test]
fn default_estimate_is_the_hand_calculation_from_the_cited_figures() {
    let c = Config::paper_default();
    let arcs = c.sidewall_arcs().unwrap();
    let e = c.sidewall_mass_estimate().unwrap();
    // hand calculation: both walls 5 mm x 1150 kg/m3 over their surfaces of revolution
    let wall = 2.0 * 0.005 * 1150.0 * arcs[0].surface_area();
    // bead heel at r = 0.2032 m (6.5Jx16 bead seat), bundle centre 3 mm above it
    let bead_circ = TAU * (0.2032 + 0.003);
    // 1 lb = 0.2268 kg of wire per bead of a 14 in tyre (bead circumference pi x 14 in)
    let wire = 2.0 * 0.2268 / (PI * 14.0 * 0.0254) * bead_circ;
    let apex = 2.0 * 1200.0 * 0.5 * 0.025 * 0.006 * bead_circ;
    println!(
        "wall {wall:.4} kg, wire {wire:.4} kg, apex {apex:.4} kg; estimate {:.4} + {:.4} + {:.4} = {:.4} kg, ring share {:.4}",
        e.wall,
        e.bead_wire,
        e.apex,
        e.total(),
        e.ring_share
    );
    assert!((e.wall / wall - 1.0).abs() < 1e-12);
    assert!((e.bead_wire / wire - 1.0).abs() < 1e-12);
    assert!((e.apex / apex - 1.0).abs() < 1e-12);
    // the treadband ring: rho h b 2 pi R = 1452 x 0.0141 x 0.185 x 2 pi x 0.30895
    let ring = 1452.0 * 0.0141 * 0.185 * TAU * (0.316 - 0.0141 / 2.0);
    assert!((c.treadband_mass() / ring - 1.0).abs() < 1e-12);
    // the default resolves to the estimate, beads on the rim
    let m = c.sidewall_mass();
    assert_eq!(m.source, "construction estimate");
    assert!((m.total() - e.total()).abs() < 1e-12);
    assert!((m.on_rim() - (e.beads() + (1.0 - e.ring_share) * e.wall)).abs() < 1e-12);
    // the whole tyre against the published range of a 205/55R16 is checked in docs, not here
}

#[test]
fn a_weighed_tyre_gives_the_sidewall_mass_by_difference() {
    let c = load(&["tyre.mass=9.0"]).unwrap();
    let m = c.sidewall_mass();
    assert_eq!(m.source, "tyre.mass");
    assert!((m.total() - (9.0 - c.treadband_mass())).abs() < 1e-12);
    // the beads keep the estimate's fraction
    let e = c.sidewall_mass_estimate().unwrap();
    assert!((m.beads / m.total() - e.beads() / e.total()).abs() < 1e-12);
    // explicit bead mass and split
    let c = load(&[
        "tyre.mass=9.0",
        "sidewall.bead_mass=0.6",
        "sidewall.ring_mass_fraction=0.5",
    ])
    .unwrap();
    let m = c.sidewall_mass();
    assert!((m.beads - 0.6).abs() < 1e-15);
    assert!((m.on_ring() - 0.5 * (9.0 - c.treadband_mass() - 0.6)).abs() < 1e-12);
    // the paper's massless sidewall
    let m = load(&["sidewall.mass=0"]).unwrap().sidewall_mass();
    assert_eq!((m.total(), m.on_ring(), m.on_rim()), (0.0, 0.0, 0.0));
}

#[test]
fn bad_masses_are_errors_naming_the_field() {
    let cases: [(&[&str], &str, &str); 7] = [
        (&["tyre.mass=5"], "tyre.mass", "treadband ring"),
        (&["tyre.mass=-1"], "tyre.mass", "greater than zero"),
        (&["tyre.mass=nan"], "tyre.mass", "not a finite number"),
        (
            &["tyre.mass=9", "sidewall.mass=2"],
            "sidewall.mass",
            "give only one of them",
        ),
        (&["sidewall.mass=-0.1"], "sidewall.mass", "zero or positive"),
        (
            &["sidewall.mass=1", "sidewall.bead_mass=1.5"],
            "sidewall.bead_mass",
            "at most",
        ),
        (
            &["sidewall.ring_mass_fraction=1.2"],
            "sidewall.ring_mass_fraction",
            "in [0, 1]",
        ),
    ];
    for (sets, field, words) in cases {
        let e = load(sets).unwrap_err();
        let text = e.to_string();
        assert_eq!(e.field(), Some(field), "{sets:?}: {text}");
        assert!(text.contains(words), "{sets:?}: {text}");
    }
    // consistent within 1 g: accepted
    let c = Config::paper_default();
    let sw = format!("sidewall.mass={}", 9.0 - c.treadband_mass() + 5e-4);
    assert!(load(&["tyre.mass=9", &sw]).is_ok());
}

#[test]
fn the_built_model_lumps_the_configured_split() {
    let c = load(&[
        "sidewall.mass=2.0",
        "sidewall.bead_mass=0.8",
        "sidewall.ring_mass_fraction=0.25",
    ])
    .unwrap();
    let model = StructuralModel::build(&c, Variant::Full).unwrap();
    let n_ring = model.ring().mesh.nodes.len();
    let (mut ring, mut rim) = (0.0, 0.0);
    for &(node, m) in &model.lumped_masses {
        if node < n_ring {
            ring += m;
        } else {
            rim += m;
        }
    }
    assert!((ring - 0.25 * 1.2).abs() < 1e-12, "{ring}");
    assert!((rim - (0.8 + 0.75 * 1.2)).abs() < 1e-12, "{rim}");
}
