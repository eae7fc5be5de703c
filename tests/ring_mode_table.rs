//! The mode table of the ring-only model (`tyrering modes --variant ring-only`, 80
//! modes: the paper's Section 4.1 computes "the first 80 undamped eigenvalues"): complete and
//! well identified by the (n, a) convention of Section 2.3 (Wheeler et al.) and the rigid-belt
//! labels of Section 2.4.
//!
//! What a correct table of an axisymmetric ring on a rigid wheel must look like (Section 2;
//! Soedel, "Vibrations of Shells and Plates", Ch. 5, for the double modes of axisymmetric
//! shells): every mode with n >= 1 is a double mode (two orientations, equal frequencies),
//! every n = 0 mode single; the rigid-belt modes (axial, torsion) and the breathing mode once
//! each; the paper's sidewall model is meant for the (n,0) and (n,1) modes (Section 3.3), so
//! below 300 Hz there are exactly those: (n,0) for n = 1..7, (n,1) for n = 1..6, axial,
//! torsion, breathing. Each (label, family) appears once in the whole table (the two (n,1)
//! branches, out-of-plane- and cross-section-rotation-dominated, carry different families; the
//! two n = 1 in-plane roots of Eq. 13 too: radial = the Eq. 20 translation, tangential = the
//! stretching root Eq. 17). Residuals `|K_T x - lambda M x| / |K_T x|` on the full model.

use std::collections::{BTreeSet, HashSet};

use tyrering::analysis::modes::modes_report;
use tyrering::config::Config;
use tyrering::model::Variant;
use tyrering::post::identify::ModeFamily;

#[test]
fn default_ring_only_table_is_complete_and_well_identified() {
    // the paper's split of 1.2 kg (0.6 kg on the ring edges): with the construction estimate
    // (0.70 kg) the upper (1,1) branch (radial, 303.2 Hz here) falls to 298.7 Hz, inside the
    // 300 Hz set this test enumerates (docs/sidewall.md)
    let o: Vec<String> = [
        "sidewall.mass=1.2",
        "sidewall.bead_mass=0",
        "sidewall.ring_mass_fraction=0.5",
    ]
    .map(String::from)
    .to_vec();
    let config = Config::load(None, &o).expect("valid overrides");
    let count = 80;
    let report = modes_report(&config, Variant::RingOnly, count, false).expect("modes");
    eprintln!("{}", report.table().to_text());
    let modes = &report.modes;
    assert_eq!(report.variant, "ring-only");
    // every mode is accounted for, in ascending order
    assert_eq!(modes.iter().map(|m| m.multiplicity).sum::<usize>(), count);
    for w in modes.windows(2) {
        assert!(w[0].frequency_hz <= w[1].frequency_hz);
        assert_eq!(w[1].index, w[0].index + w[0].multiplicity);
    }
    let mut seen = HashSet::new();
    for m in modes {
        let last = m.index + m.multiplicity - 1 == count;
        // labelled, ring families only
        assert!(
            !matches!(m.family, ModeFamily::Wheel | ModeFamily::Acoustic),
            "{m:?}"
        );
        let expected_label = match m.family {
            ModeFamily::Lateral => "axial".to_string(),
            ModeFamily::Torsion => "torsion".to_string(),
            ModeFamily::Breathing => "breathing".to_string(),
            _ => format!("({},{})", m.n, m.a),
        };
        assert_eq!(m.label, expected_label, "{m:?}");
        // double modes for n >= 1 (the last entry may have lost its partner to the cut)
        if m.n == 0 {
            assert_eq!(m.multiplicity, 1, "{m:?}");
        } else if !last {
            assert_eq!(m.multiplicity, 2, "{m:?}");
        }
        assert!(
            seen.insert((m.label.clone(), format!("{:?}", m.family))),
            "{} ({:?}) twice",
            m.label,
            m.family
        );
        // converged on the full model with the exact unsymmetric tangent
        assert!(m.residual < 1e-3, "{m:?}");
        if m.frequency_hz < 300.0 {
            assert!(m.residual < 5e-4, "{m:?}");
        }
    }
    // below 300 Hz: exactly the (n,0), (n,1) and rigid-belt modes
    let below: BTreeSet<String> = modes
        .iter()
        .filter(|m| m.frequency_hz < 300.0)
        .map(|m| m.label.clone())
        .collect();
    let mut expected: BTreeSet<String> = (1..=7).map(|n| format!("({n},0)")).collect();
    expected.extend((1..=6).map(|n| format!("({n},1)")));
    expected.extend(["axial", "torsion", "breathing"].map(String::from));
    assert_eq!(below, expected);
    assert_eq!(
        modes.iter().filter(|m| m.frequency_hz < 300.0).count(),
        expected.len(),
        "a label below 300 Hz twice"
    );
    // the (n,0) radial modes n = 2..8 each once, ascending in n (Eq. 16)
    let radial: Vec<f64> = (2..=8)
        .map(|n| {
            let e: Vec<_> = modes
                .iter()
                .filter(|m| m.label == format!("({n},0)") && m.family == ModeFamily::Radial)
                .collect();
            assert_eq!(e.len(), 1, "({n},0)");
            e[0].frequency_hz
        })
        .collect();
    assert!(radial.windows(2).all(|w| w[0] < w[1]));
    // the lower (n,1) branch n = 1..6 ascending in n; n = 1, 2 out-of-plane (axial-dominant),
    // n >= 3 dominated by the cross-section rotation (radial, edges in antiphase)
    let branch: Vec<(f64, ModeFamily)> = (1..=6)
        .map(|n| {
            let m = modes
                .iter()
                .find(|m| m.label == format!("({n},1)"))
                .expect("(n,1)");
            (m.frequency_hz, m.family)
        })
        .collect();
    assert!(branch.windows(2).all(|w| w[0].0 < w[1].0));
    assert!(branch
        .iter()
        .all(|(_, f)| matches!(f, ModeFamily::Axial | ModeFamily::Radial)));
    // the rigid-belt modes in the order of Table 4: axial < torsion < (1,0)
    let f = |label: &str, family: ModeFamily| {
        modes
            .iter()
            .find(|m| m.label == label && m.family == family)
            .map(|m| m.frequency_hz)
            .unwrap_or_else(|| panic!("{label} {family:?}"))
    };
    assert!(f("axial", ModeFamily::Lateral) < f("torsion", ModeFamily::Torsion));
    assert!(f("torsion", ModeFamily::Torsion) < f("(1,0)", ModeFamily::Radial));
    // the upper n = 1 root is there, on the tangential branch
    assert!(f("(1,0)", ModeFamily::Tangential) > f("breathing", ModeFamily::Breathing));

    // the JSON of `tyrering modes --json` has the documented fields
    let json = serde_json::to_value(&report).expect("json");
    for key in ["variant", "dof", "modes", "timing_s"] {
        assert!(json.get(key).is_some(), "{key}");
    }
    let first = &json["modes"][0];
    for key in [
        "index",
        "label",
        "family",
        "n",
        "a",
        "frequency_hz",
        "multiplicity",
        "residual",
    ] {
        assert!(first.get(key).is_some(), "{key}");
    }
}
