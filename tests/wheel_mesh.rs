//! The built-in wheel mesh: mass from geometry (Pappus' theorem, `m = rho t 2 pi int r ds`,
//! the limit of `sum rho t A` over the quads; the chord error of a revolved polygon falls as
//! `1/n_c^2`), node sets, the rim normals pointing away from the air cavity, element quality,
//! and the cavity profile.

use tyrering::config::Wheel;
use tyrering::geometry;
use tyrering::mesh::wheel::*;

#[test]
fn mesh_mass_converges_to_the_pappus_mass_of_the_meridian_polygon_at_rate_2() {
    let mut w = Wheel::default();
    let masses: Vec<f64> = [24, 48, 96]
        .iter()
        .map(|&n| {
            w.mesh.circumferential_elements = n;
            shell_mass(&build_wheel(&w).unwrap().shell)
        })
        .collect();
    // the limit for a fixed meridian polygon: Pappus on its chords
    let mesh = build_wheel(&w).unwrap();
    let mm = mesh.meridian.as_ref().unwrap();
    let materials = &mesh.shell.materials;
    let limit: f64 = mm
        .elements
        .iter()
        .map(|e| {
            let (a, b) = (mm.nodes[e.nodes[0]], mm.nodes[e.nodes[1]]);
            let len = (b[0] - a[0]).hypot(b[1] - a[1]);
            let (t, mat) = revolve::region_section(&w, e.region);
            materials[mat].density * t * std::f64::consts::TAU * 0.5 * (a[0] + b[0]) * len
        })
        .sum();
    let e: Vec<f64> = masses.iter().map(|m| (m - limit).abs()).collect();
    let rate = [(e[0] / e[1]).log2(), (e[1] / e[2]).log2()];
    println!("masses {masses:?}, limit {limit}, rates {rate:?}");
    assert!((rate[1] - 2.0).abs() < 0.05, "{rate:?}");
    // and the polygon is close to the exact profile (fillet chords)
    let exact = profile_mass(&w, &WheelProfile::new(&w).unwrap());
    assert!((limit / exact - 1.0).abs() < 0.005, "{limit} vs {exact}");
    // Table 1: 8.34 kg within 2 %
    assert!((masses[2] / 8.34 - 1.0).abs() < 0.02, "{}", masses[2]);
}

#[test]
fn node_sets_are_rings_at_the_right_places() {
    let w = Wheel::default();
    let m = build_wheel(&w).unwrap();
    let nc = w.mesh.circumferential_elements;
    let s = &m.shell;
    for (set, sign) in [(BEAD_SEAT_Y_NEG, -1.0), (BEAD_SEAT_Y_POS, 1.0)] {
        let nodes = s.node_set(set);
        assert_eq!(nodes.len(), nc, "{set}");
        for &n in nodes {
            let p = s.nodes[n];
            let r = geometry::radius_of(&p);
            // on the seat: just below the bead seat radius, between flange face and hump
            assert!((r - w.rim.bead_seat_radius).abs() < 0.003, "{set}: r = {r}");
            let y = sign * p[1];
            assert!(
                y > 0.5 * w.rim.width - w.rim.bead_seat_width && y < 0.5 * w.rim.width,
                "{set}: y = {y}"
            );
        }
    }
    let clamp = s.node_set(CLAMP);
    assert!(clamp
        .iter()
        .all(|&n| geometry::radius_of(&s.nodes[n]) <= w.disk.mount_radius + 1e-9));
    assert!(clamp
        .iter()
        .any(|&n| (geometry::radius_of(&s.nodes[n]) - w.disk.bore_radius).abs() < 1e-9));
    assert!(clamp.iter().any(
        |&n| (geometry::radius_of(&s.nodes[n]) - w.disk.bolt_circle_radius).abs()
            < w.mesh.meridional_element_size
    ));
    // the junction ring is shared by rim and disk elements (a fold, no duplicate nodes)
    let junction = s.node_set(JUNCTION);
    assert_eq!(junction.len(), nc);
    let j0 = junction[0];
    let touching: Vec<Region> = s
        .elements
        .iter()
        .zip(&m.regions)
        .filter(|(e, _)| e.nodes.contains(&j0))
        .map(|(_, r)| *r)
        .collect();
    assert!(
        touching.iter().any(|r| r.is_rim()) && touching.iter().any(|r| !r.is_rim()),
        "{touching:?}"
    );
    // every node is used
    let mut used = vec![false; s.nodes.len()];
    for e in &s.elements {
        for &n in &e.nodes {
            used[n] = true;
        }
    }
    assert!(used.iter().all(|&u| u));
}

#[test]
fn rim_normals_point_away_from_the_cavity_on_the_wetted_surface() {
    let w = Wheel::default();
    let m = build_wheel(&w).unwrap();
    let s = &m.shell;
    assert!(!m.wetted_elements.is_empty());
    let mut checked = 0;
    for &e in &m.wetted_elements {
        let x = s.elements[e].nodes.map(|n| s.nodes[n]);
        let n = geometry::cross(geometry::sub(x[1], x[0]), geometry::sub(x[3], x[0]));
        let c: Vec<f64> = (0..3)
            .map(|k| 0.25 * x.iter().map(|p| p[k]).sum::<f64>())
            .collect();
        let t = geometry::theta_of(&[c[0], c[1], c[2]]);
        let er = geometry::radial(t);
        let nl = geometry::norm(n);
        let nr = (n[0] * er[0] + n[2] * er[2]) / nl;
        // the cavity is radially outside the rim: where the surface is mostly axial (seats,
        // well floor), the normal points inwards
        if nr.abs() > 0.9 {
            assert!(nr < 0.0, "element {e}: n_r = {nr}");
            checked += 1;
        }
    }
    assert!(checked > m.wetted_elements.len() / 2);
    // wetted elements lie between the bead seats
    let yb = 0.5 * w.rim.width;
    assert!(m.wetted_elements.iter().all(|&e| s.elements[e]
        .nodes
        .iter()
        .all(|&n| s.nodes[n][1].abs() < yb)));
}

#[test]
fn element_quality_is_acceptable_for_the_shell() {
    let q = mesh_quality(&build_wheel(&Wheel::default()).unwrap().shell);
    println!("{q:?}");
    assert!(q.min_area > 0.0);
    assert!(
        q.max_warp < 1e-10,
        "revolved straight segments give flat quads"
    );
    assert!(q.min_corner_ratio > 0.5);
    assert!(q.max_aspect_ratio < 8.0);
}

#[test]
fn cavity_profile_runs_between_the_bead_seats_outside_the_mid_surface() {
    let w = Wheel::default();
    let m = build_wheel(&w).unwrap();
    let p = m.cavity_profile.as_ref().unwrap();
    let mm = m.meridian.as_ref().unwrap();
    assert_eq!(p.mid_surface.first().unwrap(), &mm.nodes[mm.bead_seat_neg]);
    assert_eq!(p.mid_surface.last().unwrap(), &mm.nodes[mm.bead_seat_pos]);
    for k in 1..p.mid_surface.len() {
        assert!(p.mid_surface[k][1] > p.mid_surface[k - 1][1], "y increases");
    }
    for (k, (a, b)) in p.mid_surface.iter().zip(&p.wetted_surface).enumerate() {
        let d = (b[0] - a[0]).hypot(b[1] - a[1]);
        assert!((d - 0.5 * p.thickness[k]).abs() < 1e-12);
        assert!(b[0] >= a[0] - 1e-12, "the wetted face is on the tyre side");
    }
}
