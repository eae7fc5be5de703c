//! Mode shapes of the real model made viewable: VTU files read back with our own XML parse
//! (roxmltree; format: Kitware, "VTK File Formats", VTK User's Guide 11th ed., Ch. 19), the
//! fields checked against the (n, a) labels (Section 2.3 of the paper: n circumferential waves
//! of the radial displacement, a nodal lines across the width), pictures written, and the MAC
//! (Allemang & Brown, Proc. 1st IMAC 1982) of computed sets with themselves, across variants,
//! with UFF dataset 55 and with the analytic ring harmonics cos(n theta) at measurement points.

use std::path::{Path, PathBuf};
use std::sync::OnceLock;

use faer::c64;
use tyrering::analysis::mac::{mac_report, parse_measured_csv, shapes_at, MacOptions, ShapeSource};
use tyrering::analysis::visual::{
    ring_modes_uff, variant_modes, write_pictures, write_vtu, PlotOptions, VariantModes, VtuOptions,
};
use tyrering::config::Config;
use tyrering::geometry;
use tyrering::model::Variant;
use tyrering::post::mac::mac;

fn ring_only() -> &'static VariantModes {
    static S: OnceLock<VariantModes> = OnceLock::new();
    S.get_or_init(|| variant_modes(&Config::default(), Variant::RingOnly, 30, false).unwrap())
}

fn rigid_wheel_damped() -> &'static VariantModes {
    static S: OnceLock<VariantModes> = OnceLock::new();
    S.get_or_init(|| variant_modes(&Config::default(), Variant::RigidWheel, 30, true).unwrap())
}

fn tmp(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("tyrering-shapes-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    d
}

fn base64_decode(text: &str) -> Vec<u8> {
    let value = |c: u8| -> u32 {
        match c {
            b'A'..=b'Z' => u32::from(c - b'A'),
            b'a'..=b'z' => u32::from(c - b'a') + 26,
            b'0'..=b'9' => u32::from(c - b'0') + 52,
            b'+' => 62,
            b'/' => 63,
            _ => panic!("not base64: {c}"),
        }
    };
    let clean: Vec<u8> = text.bytes().filter(|c| !c.is_ascii_whitespace()).collect();
    let mut out = Vec::new();
    for chunk in clean.chunks(4) {
        let pad = chunk.iter().filter(|&&c| c == b'=').count();
        let mut n = 0u32;
        for (k, &c) in chunk.iter().enumerate() {
            n |= if c == b'=' { 0 } else { value(c) } << (18 - 6 * k);
        }
        let bytes = [(n >> 16) as u8, (n >> 8) as u8, n as u8];
        out.extend_from_slice(&bytes[..3 - pad]);
    }
    out
}

/// The values of the `DataArray` called `name` (Float64 or Int64, base64 or ASCII).
fn array(doc: &roxmltree::Document, name: &str) -> Vec<f64> {
    let node = doc
        .descendants()
        .find(|n| n.has_tag_name("DataArray") && n.attribute("Name") == Some(name))
        .unwrap_or_else(|| panic!("no array {name}"));
    let text = node.text().unwrap_or("");
    let ty = node.attribute("type").unwrap();
    if node.attribute("format") == Some("ascii") {
        return text
            .split_whitespace()
            .map(|s| s.parse().unwrap())
            .collect();
    }
    let bytes = base64_decode(text);
    let len = u64::from_le_bytes(bytes[..8].try_into().unwrap()) as usize;
    let data = &bytes[8..8 + len];
    match ty {
        "Float64" => data
            .chunks(8)
            .map(|b| f64::from_le_bytes(b.try_into().unwrap()))
            .collect(),
        "Int64" => data
            .chunks(8)
            .map(|b| i64::from_le_bytes(b.try_into().unwrap()) as f64)
            .collect(),
        "Int32" => data
            .chunks(4)
            .map(|b| f64::from(i32::from_le_bytes(b.try_into().unwrap())))
            .collect(),
        "UInt8" => data.iter().map(|&b| f64::from(b)).collect(),
        _ => panic!("type {ty}"),
    }
}

fn field_names(doc: &roxmltree::Document) -> Vec<String> {
    doc.descendants()
        .filter(|n| n.has_tag_name("PointData"))
        .flat_map(|p| p.children().filter(|c| c.has_tag_name("DataArray")))
        .map(|n| n.attribute("Name").unwrap().to_string())
        .collect()
}

/// n and a of a ring displacement field read from a file (flat x, y, z per node), computed
/// here independently of the library's identification: n = the harmonic of the radial
/// displacement with the largest power summed over the axial stations; a = sign changes of
/// the radial profile across the width at the station of largest |u_r|.
fn n_and_a(set: &VariantModes, u: &[f64]) -> (usize, usize) {
    let (nc, na) = (set.circumferential, set.axial_nodes);
    let pts = set.ring_points();
    let ur = |i: usize, j: usize| {
        let k = i * na + j;
        let e = geometry::radial(geometry::theta_of(&pts[k]));
        u[3 * k] * e[0] + u[3 * k + 1] * e[1] + u[3 * k + 2] * e[2]
    };
    let mut best = (0, -1.0);
    for n in 0..=nc / 2 {
        let mut power = 0.0;
        for j in 0..na {
            let (mut c, mut s) = (0.0, 0.0);
            for i in 0..nc {
                let t = std::f64::consts::TAU * i as f64 / nc as f64;
                c += ur(i, j) * (n as f64 * t).cos();
                s += ur(i, j) * (n as f64 * t).sin();
            }
            power += c * c + s * s;
        }
        if n == 0 {
            power *= 2.0;
        }
        if power > best.1 {
            best = (n, power);
        }
    }
    let (i_max, _) = (0..nc)
        .flat_map(|i| (0..na).map(move |j| (i, j)))
        .map(|(i, j)| (i, ur(i, j).abs()))
        .fold((0, -1.0), |a, b| if b.1 > a.1 { b } else { a });
    let profile: Vec<f64> = (0..na).map(|j| ur(i_max, j)).collect();
    let peak = profile.iter().fold(0.0f64, |m, v| m.max(v.abs()));
    let signs: Vec<f64> = profile
        .iter()
        .filter(|v| v.abs() > 1e-3 * peak)
        .map(|v| v.signum())
        .collect();
    let a = signs.windows(2).filter(|w| w[0] != w[1]).count();
    (best.0, a)
}

fn parse_label(label: &str) -> Option<(usize, usize)> {
    let inner = label.strip_prefix('(')?.strip_suffix(')')?;
    let (n, a) = inner.split_once(',')?;
    Some((n.parse().ok()?, a.parse().ok()?))
}

#[test]
fn ring_only_vtu_reads_back_and_every_labelled_field_has_its_n_and_a() {
    let set = ring_only();
    let dir = tmp("vtu");
    let files = write_vtu(
        set,
        &dir,
        &VtuOptions {
            animate: Some(7),
            frames: 12,
            ..Default::default()
        },
    )
    .unwrap();
    assert_eq!(files.len(), 4);
    let text = std::fs::read_to_string(dir.join("ring-only_modes.vtu")).unwrap();
    let doc = roxmltree::Document::parse(&text).unwrap();
    let pts = array(&doc, "Points");
    assert_eq!(pts.len(), 3 * set.ring_nodes);
    assert_eq!(set.ring_nodes, 90 * 13);
    let types = array(&doc, "types");
    assert!(types.iter().all(|&t| t == 9.0) && types.len() == 90 * 12);
    let names = field_names(&doc);
    assert_eq!(
        names.len(),
        set.modes.len(),
        "one real field per undamped mode"
    );
    let mut checked = 0;
    for (k, name) in names.iter().enumerate() {
        let m = &set.modes[k];
        assert_eq!(name, &format!("{}_real", m.field_prefix(k + 1)));
        let u = array(&doc, name);
        // unit largest translation, as documented
        let umax = u
            .chunks(3)
            .map(|v| (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt())
            .fold(0.0, f64::max);
        assert!((umax - 1.0).abs() < 1e-12, "{name}: max |u| = {umax}");
        if let Some((n, a)) = parse_label(&m.label) {
            if set.ids[k].family == tyrering::post::identify::ModeFamily::Radial {
                assert_eq!(n_and_a(set, &u), (n, a), "{name}");
                checked += 1;
            }
        }
    }
    assert!(checked >= 16, "radial modes checked: {checked}");
    // the series and the animation
    let pvd = std::fs::read_to_string(dir.join("ring-only_modes.pvd")).unwrap();
    let pdoc = roxmltree::Document::parse(&pvd).unwrap();
    let sets: Vec<_> = pdoc
        .descendants()
        .filter(|n| n.has_tag_name("DataSet"))
        .collect();
    assert_eq!(sets.len(), set.modes.len());
    let anim = dir.join(format!("ring-only_{}_anim.pvd", set.modes[6].file_stem(7)));
    let adoc_text = std::fs::read_to_string(&anim).unwrap();
    let adoc = roxmltree::Document::parse(&adoc_text).unwrap();
    let frames: Vec<_> = adoc
        .descendants()
        .filter(|n| n.has_tag_name("DataSet"))
        .collect();
    assert_eq!(frames.len(), 12);
    // frame 3 of 12 is a quarter period: Re(u e^{j pi/2}) = 0 for a real mode
    let f3 = std::fs::read_to_string(dir.join(frames[3].attribute("file").unwrap())).unwrap();
    let u3 = array(&roxmltree::Document::parse(&f3).unwrap(), "displacement");
    assert!(u3.iter().all(|v| v.abs() < 1e-12));
    let mesh = std::fs::read_to_string(dir.join("ring-only_mesh.vtu")).unwrap();
    let mdoc = roxmltree::Document::parse(&mesh).unwrap();
    assert!(field_names(&mdoc).is_empty());
    assert!(array(&mdoc, "part").iter().all(|&p| p == 0.0));
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn rigid_wheel_vtu_has_the_cavity_pressure_and_damped_imaginary_parts() {
    let set = rigid_wheel_damped();
    assert_eq!(set.mesh.part_names, vec!["ring", "cavity"]);
    let dir = tmp("rigid");
    write_vtu(set, &dir, &VtuOptions::default()).unwrap();
    let text = std::fs::read_to_string(dir.join("rigid-wheel_modes.vtu")).unwrap();
    let doc = roxmltree::Document::parse(&text).unwrap();
    let names = field_names(&doc);
    assert_eq!(
        names.len(),
        4 * set.modes.len(),
        "real, imag, pressure real, imag"
    );
    let types = array(&doc, "types");
    assert!(types.contains(&12.0) && types.contains(&9.0));
    let ns = set.ring_nodes;
    // the first acoustic mode: pressure of circumferential order 1, zero on the ring nodes
    let k = set
        .ids
        .iter()
        .position(|id| id.family == tyrering::post::identify::ModeFamily::Acoustic)
        .expect("an acoustic mode below the 30th");
    let m = &set.modes[k];
    let p = array(&doc, &format!("{}_pressure_real", m.field_prefix(k + 1)));
    assert!(p[..ns].iter().all(|&v| v == 0.0));
    let cavity_points: Vec<[f64; 3]> = set.mesh.points[ns..].to_vec();
    let mesh = tyrering::mesh::HexMesh {
        nodes: cavity_points,
        ..Default::default()
    };
    assert_eq!(
        tyrering::analysis::system::pressure_order(&mesh, &p[ns..], 12),
        1
    );
    // damped shapes: fitted to the undamped ones, the imaginary part small but present
    let undamped = variant_modes(&Config::default(), Variant::RigidWheel, 30, false).unwrap();
    let mut worst: f64 = 1.0;
    let mut imag_ratio: f64 = 0.0;
    for k in 0..set.modes.len() {
        let a = set.ring_shape(k);
        let b = undamped.ring_shape(k);
        let re: Vec<c64> = a.iter().map(|z| c64::new(z.re, 0.0)).collect();
        worst = worst.min(mac(&re, &b).unwrap());
        let (ni, nr) = a
            .iter()
            .fold((0.0, 0.0), |(i, r), z| (i + z.im * z.im, r + z.re * z.re));
        imag_ratio = imag_ratio.max((ni / nr).sqrt());
    }
    println!("damped vs undamped: worst MAC of the real part {worst:.4}, largest |Im|/|Re| {imag_ratio:.3}");
    assert!(worst > 0.95, "worst MAC {worst}");
    assert!(imag_ratio > 1e-4 && imag_ratio < 0.5, "{imag_ratio}");
    std::fs::remove_dir_all(&dir).unwrap();
}

fn is_png(p: &Path) -> bool {
    std::fs::read(p).is_ok_and(|b| b.starts_with(b"\x89PNG\r\n\x1a\n"))
}

#[test]
fn pictures_one_sheet_per_distinct_mode_and_an_overview() {
    let set = ring_only();
    let dir = tmp("pics");
    let opts = PlotOptions {
        f_max_hz: 200.0,
        size: (600, 450),
        ..Default::default()
    };
    let files = write_pictures(set, &dir, &opts).unwrap();
    let distinct = set.distinct(&set.below(200.0));
    // axial, (1,1), torsion, (1,0), (2,0), (2,1), (3,0), (4,0), (3,1), (5,0), (4,1) below
    // 200 Hz (the (4,1) at 198.8 Hz with the construction-estimate sidewall mass, 0.70 kg on
    // the ring edges; 202.2 Hz with the earlier 0.6 kg)
    assert_eq!(distinct.len(), 11);
    assert_eq!(files.len(), distinct.len() + 1);
    assert!(files.iter().all(|f| is_png(&f.path)));
    let e = write_pictures(
        set,
        &dir,
        &PlotOptions {
            f_max_hz: 1.0,
            ..opts
        },
    )
    .unwrap_err();
    assert!(e.is_bad_input(), "{e}");
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn auto_mac_of_the_ring_modes_is_diagonal_orders_and_pair_members_orthogonal() {
    let src = ShapeSource::Variant(Variant::RingOnly);
    let r = mac_report(
        &Config::default(),
        &src,
        &src,
        &MacOptions {
            count: 30,
            f_max_hz: 250.0,
        },
    )
    .unwrap();
    let n = r.a_modes.len();
    assert!(n >= 20);
    // circumferential order of the "(n,a)" modes
    let order =
        |label: &str| -> Option<usize> { label.strip_prefix('(')?.split(',').next()?.parse().ok() };
    let mut worst_cross = 0.0f64;
    let mut pairs = 0;
    for i in 0..n {
        for j in 0..n {
            let (Some(ni), Some(nj)) = (order(&r.a_modes[i].label), order(&r.a_modes[j].label))
            else {
                continue;
            };
            if ni != nj {
                worst_cross = worst_cross.max(r.matrix[i][j]);
                pairs += 1;
            }
        }
    }
    println!("ring-only auto-MAC: largest between different orders n {worst_cross:.2e} over {pairs} pairs");
    assert!(pairs > 200, "{pairs}");
    // on the uniform ring grid, cos(n theta) patterns of different n are exactly orthogonal
    // (discrete Fourier orthogonality): a mode mixing two orders would show here (measured
    // 4.6e-21, round-off; tolerance 1e-14)
    assert!(
        worst_cross < 1e-14,
        "modes of different n: MAC {worst_cross:e}"
    );
    // the two members of a double mode are the cos and sin patterns of the same n: orthogonal
    // at the ring nodes as well (measured: every off-diagonal entry <= 2.1e-19)
    let max_off = (0..n)
        .flat_map(|i| (0..n).filter(move |&j| j != i).map(move |j| (i, j)))
        .map(|(i, j)| r.matrix[i][j])
        .fold(0.0, f64::max);
    println!("ring-only auto-MAC: largest off-diagonal {max_off:.3e}");
    assert!(max_off < 1e-14, "{max_off:e}");
    assert!(r.matches.iter().all(|m| m.a == m.b));
}

#[test]
fn mac_against_its_own_uff_dataset_55_is_the_identity_on_the_diagonal() {
    let set = ring_only();
    let dir = tmp("uff");
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join("ring.unv");
    // every third station: 30 x 13 points, 3 directions
    tyrering::post::uff::write_uff(&path, &ring_modes_uff(set, 3)).unwrap();
    let r = mac_report(
        &Config::default(),
        &ShapeSource::Variant(Variant::RingOnly),
        &ShapeSource::File(path),
        &MacOptions {
            count: 30,
            f_max_hz: 1e4,
        },
    )
    .unwrap();
    assert_eq!(r.dofs, 30 * 13 * 3);
    assert_eq!(r.b_modes.len(), set.modes.len());
    for i in 0..r.a_modes.len() {
        // UFF stores 13 significant digits
        assert!(
            (r.matrix[i][i] - 1.0).abs() < 1e-9,
            "MAC({i},{i}) = {}",
            r.matrix[i][i]
        );
        assert_eq!(
            r.b_modes[i].label,
            format!("ring-only {}", r.a_modes[i].label)
        );
    }
    std::fs::remove_dir_all(&dir).unwrap();
}

/// Measured radial shapes of the analytic ring: u_r = cos(n theta) f_a(y), f_0 = 1,
/// f_1 = 2y/b, at 36 angles and 3 axial points (edges and centre), as CSV.
fn analytic_csv(modes: &[(usize, usize, f64)], rotation: f64) -> String {
    let b = Config::default().treadband.width;
    let mut s = String::from("mode,frequency_hz,theta_deg,y_m,direction,real,label\n");
    for (m, &(n, a, f)) in modes.iter().enumerate() {
        for k in 0..36 {
            let t = 10.0 * k as f64;
            for y in [-0.4 * b, 0.0, 0.4 * b] {
                let across = if a == 0 { 1.0 } else { 2.0 * y / b };
                let v = (n as f64 * (t.to_radians() + rotation)).cos() * across;
                s.push_str(&format!("{},{f},{t},{y},r,{v},({n};{a})\n", m + 1));
            }
        }
    }
    s
}

#[test]
fn analytic_cos_n_theta_patterns_match_their_computed_modes() {
    let set = ring_only();
    let wanted = [
        (2, 0, 100.0),
        (3, 0, 123.0),
        (4, 0, 153.0),
        (3, 1, 160.0),
        (4, 1, 201.0),
    ];
    // rotated by 7 degrees: no single member of a pair matches, the pair does
    let text = analytic_csv(&wanted, 7f64.to_radians());
    let measured = parse_measured_csv(&text, "analytic.csv").unwrap();
    assert_eq!(measured.dofs.len(), 108);
    let all: Vec<usize> = (0..set.modes.len()).collect();
    let computed = shapes_at(set, &all, &measured.dofs);
    for (m, &(n, a, _)) in wanted.iter().enumerate() {
        let psi = &measured.modes[m].values;
        let label = format!("({n},{a})");
        let members: Vec<usize> = all
            .iter()
            .copied()
            .filter(|&k| set.modes[k].label == label)
            .collect();
        assert_eq!(members.len(), 2, "{label} is a double mode");
        let pair: Vec<&[c64]> = members.iter().map(|&k| computed[k].as_slice()).collect();
        let pair_mac = tyrering::analysis::mac::subspace_mac(psi, &pair);
        let single = members
            .iter()
            .map(|&k| mac(psi, &computed[k]).unwrap())
            .fold(0.0, f64::max);
        // the best other mode
        let other = all
            .iter()
            .filter(|&&k| set.modes[k].label != label)
            .map(|&k| mac(psi, &computed[k]).unwrap())
            .fold(0.0, f64::max);
        println!(
            "{label}: pair MAC {pair_mac:.4}, best member {single:.4}, best other mode {other:.3}"
        );
        assert!(pair_mac > 0.97, "{label}: pair MAC {pair_mac}");
        assert!(other < 0.5, "{label}: another mode reaches {other}");
    }
}

#[test]
fn ring_modes_of_the_rigid_wheel_variant_match_the_ring_only_ones() {
    let r = mac_report(
        &Config::default(),
        &ShapeSource::Variant(Variant::RingOnly),
        &ShapeSource::Variant(Variant::RigidWheel),
        &MacOptions {
            count: 30,
            f_max_hz: 220.0,
        },
    )
    .unwrap();
    for m in &r.matches {
        let (a, b) = (&r.a_modes[m.a], &r.b_modes[m.b]);
        println!(
            "{} {:.1} Hz -> {} {:.1} Hz: MAC {:.3}, pair MAC {:.3}",
            a.label, a.frequency_hz, b.label, b.frequency_hz, m.mac, m.pair_mac
        );
        assert_eq!(a.label, b.label);
        assert!(m.pair_mac > 0.9, "{}: pair MAC {}", a.label, m.pair_mac);
    }
}
