//! Reuse across builds (issue 14, speed): a system built taking over an earlier build's parts
//! ([`TyreSystem::build_with_parts`]) equals a system built from scratch bit for bit, for a
//! key of every class, and takes over only what the key leaves unchanged: a mass, a modulus
//! or the pressure keep the meshes and the gas (symmetry, rim stations, cavity), the gas keeps
//! only the meshes, a length keeps nothing. And a sweep of the full model with reuse gives
//! the output of the same sweep without it, bit for bit, the runs handing their parts on.

use tyrering::analysis::study::{run_study, Factor, StudySpec};
use tyrering::analysis::system::{Reused, SystemOptions, TyreSystem};
use tyrering::config::Config;
use tyrering::model::Variant;

const COUNT: usize = 20;

fn options() -> SystemOptions {
    SystemOptions {
        structural_modes: COUNT,
        ..Default::default()
    }
}

fn config_with(set: &str) -> Config {
    Config::load(None, &[set.to_string()]).unwrap()
}

/// Every reported mode's frequency and reduced coordinates, as bits.
fn fingerprint(system: &TyreSystem) -> Vec<(u64, usize, Vec<u64>)> {
    system
        .reported_modes(COUNT)
        .unwrap()
        .iter()
        .map(|m| {
            (
                m.frequency_hz.to_bits(),
                m.block,
                m.q.iter().map(|x| x.to_bits()).collect(),
            )
        })
        .collect()
}

fn sparse_bits(a: &faer::sparse::SparseColMat<usize, f64>) -> (Vec<usize>, Vec<usize>, Vec<u64>) {
    let s = a.symbolic();
    (
        s.col_ptr().to_vec(),
        s.row_idx().to_vec(),
        a.val().iter().map(|x| x.to_bits()).collect(),
    )
}

#[test]
fn a_reusing_build_equals_a_fresh_build_bit_for_bit_and_takes_over_only_what_its_key_allows() {
    let nominal = TyreSystem::build(&Config::paper_default(), Variant::Full, &options()).unwrap();
    assert!(nominal.cavity.is_some() && nominal.cyclic.is_some() && nominal.rim.is_some());
    let all = Reused {
        meshes: true,
        cavity: true,
    };
    let meshes_only = Reused {
        meshes: true,
        cavity: false,
    };
    let cases = [
        ("sidewall.mass=1.9", all),
        ("treadband.density=1300", all),
        ("treadband.storage_modulus=5e8", all),
        ("treadband.loss_factor=0.08", all),
        ("wheel.youngs_modulus=1.9e11", all),
        ("tyre.inflation_pressure=1.9e5", all),
        ("sidewall.radial_stiffness=1.2e6", all),
        ("cavity.bulk_modulus=4e5", meshes_only),
        ("cavity.density=3.5", meshes_only),
        ("treadband.thickness=0.0145", Reused::default()),
        ("wheel.rim.thickness=0.0025", Reused::default()),
        ("cavity.radial_elements=5", Reused::default()),
    ];
    for (set, expected) in cases {
        let config = config_with(set);
        let fresh = TyreSystem::build(&config, Variant::Full, &options()).unwrap();
        let reusing = TyreSystem::build_with_parts(
            &config,
            Variant::Full,
            &options(),
            Some(nominal.reusable_parts()),
        )
        .unwrap();
        assert_eq!(reusing.reused(), expected, "{set}");
        assert_eq!(fresh.reused(), Reused::default());
        let (f, r) = (fingerprint(&fresh), fingerprint(&reusing));
        assert_eq!(f.len(), r.len(), "{set}");
        assert!(
            f == r,
            "{set}: the reusing build differs from the fresh one"
        );
        // the parts themselves: the cavity's matrices as a fresh build makes them
        let (fc, rc) = (
            fresh.cavity.as_ref().unwrap(),
            reusing.cavity.as_ref().unwrap(),
        );
        for (a, b) in [
            (&fc.stiffness, &rc.stiffness),
            (&fc.mass, &rc.mass),
            (&fc.coupling, &rc.coupling),
        ] {
            assert!(sparse_bits(a) == sparse_bits(b), "{set}: cavity matrices");
        }
        assert_eq!(fc.loss_factor.to_bits(), rc.loss_factor.to_bits());
        // and the key is not too loose: where the cavity is not taken over it does differ
        let nc = nominal.cavity.as_ref().unwrap();
        let cavity_same = sparse_bits(&nc.stiffness) == sparse_bits(&fc.stiffness)
            && sparse_bits(&nc.mass) == sparse_bits(&fc.mass)
            && sparse_bits(&nc.coupling) == sparse_bits(&fc.coupling);
        assert_eq!(cavity_same, expected.cavity, "{set}: cavity vs nominal");
        eprintln!(
            "{set}: reused {expected:?}, {} modes equal; build {:.3} s fresh, {:.3} s reusing",
            f.len(),
            fresh.timing.build_s,
            reusing.timing.build_s
        );
    }
    // another variant or solver path takes over nothing
    let ring = TyreSystem::build_with_parts(
        &Config::paper_default(),
        Variant::RingOnly,
        &options(),
        Some(nominal.reusable_parts()),
    )
    .unwrap();
    assert_eq!(ring.reused(), Reused::default());
}

#[test]
fn a_full_model_sweep_with_reuse_equals_the_sweep_without_bit_for_bit() {
    // a 2-D grid: the thickness changes the meshes (nothing reused from the nominal design,
    // the mass runs of one thickness may reuse each other's), the mass does not
    let spec = StudySpec {
        factors: vec![
            Factor::parse("treadband.thickness=0.0141:0.0148:2").unwrap(),
            Factor::parse("sidewall.mass=1.6:2.6:3").unwrap(),
        ],
        variant: Variant::Full,
        count: COUNT,
        f_max_hz: 200.0,
        ..Default::default()
    };
    let base = Config::paper_default();
    // with reuse on one worker (the runs in order, so the second and third runs of the other
    // thickness find the first one's parts), without on the default pool
    let with = rayon::ThreadPoolBuilder::new()
        .num_threads(1)
        .build()
        .unwrap()
        .install(|| run_study(&base, &spec).unwrap());
    let without = run_study(
        &base,
        &StudySpec {
            reuse_parts: false,
            ..spec.clone()
        },
    )
    .unwrap();
    assert_eq!(with.runs.len(), 6);
    assert_eq!(with.table().to_csv(), without.table().to_csv());
    for (a, b) in with.runs.iter().zip(&without.runs) {
        assert_eq!(b.reused, Reused::default());
        assert_eq!(a.modes.len(), b.modes.len());
        for (x, y) in a.modes.iter().zip(&b.modes) {
            assert_eq!(
                x.frequency_hz.map(f64::to_bits),
                y.frequency_hz.map(f64::to_bits)
            );
            assert_eq!(x.mac.map(f64::to_bits), y.mac.map(f64::to_bits));
            assert_eq!(x.run_entry, y.run_entry);
        }
        // the runs of the nominal thickness take over the nominal design's symmetry and
        // cavity, the first run of the other thickness nothing, the next ones its parts
        let all = a.run != 4;
        assert_eq!(
            a.reused,
            Reused {
                meshes: all,
                cavity: all
            },
            "run {}",
            a.run
        );
        eprintln!(
            "run {} {:?}: {:.2} s with reuse ({:?}), {:.2} s without",
            a.run, a.values, a.time_s, a.reused, b.time_s
        );
    }
}
