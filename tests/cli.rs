//! The command line's contract: exit code 0 on success, 2 on bad input, machine outputs only
//! on success, no partial files.

mod common_cli;
use common_cli::{tmpdir, tyrering};

#[test]
fn ring_json_has_the_documented_keys() {
    let out = tyrering()
        .args(["ring", "--n-max", "6", "--json", "-"])
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    for key in [
        "orders",
        "torsion_hz",
        "axial_hz",
        "translation_hz",
        "pretension_n_per_m",
    ] {
        assert!(v.get(key).is_some(), "missing {key}");
    }
    let orders = v["orders"].as_array().unwrap();
    assert_eq!(orders.len(), 7);
    for key in ["n", "radial_hz", "tangential_hz", "amplitude_ratio"] {
        assert!(orders[3].get(key).is_some(), "missing orders[].{key}");
    }
    // Eq. 22 with Table 5's k_a: sqrt(k_a / rho h) / 2 pi = undamped 47.2 Hz mode
    let axial = v["axial_hz"].as_f64().unwrap();
    assert!((axial - 47.208).abs() < 0.01, "{axial}");
}

#[test]
fn params_json_and_csv_are_written() {
    let d = tmpdir("params");
    let json = d.join("p.json");
    let csv = d.join("p.csv");
    let out = tyrering()
        .args(["params", "--json"])
        .arg(&json)
        .arg("--csv")
        .arg(&csv)
        .output()
        .unwrap();
    assert!(out.status.success());
    let v: serde_json::Value = serde_json::from_slice(&std::fs::read(&json).unwrap()).unwrap();
    for key in [
        "radial_stiffness",
        "tangential_stiffness",
        "axial_stiffness",
        "radial_damping",
        "tangential_damping",
        "axial_damping",
        "inputs",
    ] {
        assert!(v.get(key).is_some(), "missing {key}");
    }
    let text = std::fs::read_to_string(&csv).unwrap();
    assert!(
        text.starts_with("parameter,symbol,value,unit,from\n"),
        "{text}"
    );
    assert_eq!(text.lines().count(), 7);
}

#[test]
fn bad_config_values_exit_with_2_and_write_nothing() {
    let d = tmpdir("bad");
    let json = d.join("out.json");
    for set in [
        "treadband.thickness=-1",
        "tyre.inflation_pressure=nan",
        "treadband.colour=3",
        "measured_modes.torsion_damping_ratio=1.2",
        "measured_modes.translation_frequency=30",
        "tyre.mass=5",
        "sidewall.bead_mass=-1",
    ] {
        let out = tyrering()
            .args(["params", "--set", set, "--json"])
            .arg(&json)
            .output()
            .unwrap();
        assert_eq!(out.status.code(), Some(2), "{set}");
        let err = String::from_utf8_lossy(&out.stderr);
        let field = set.split('=').next().unwrap();
        assert!(
            err.contains(field),
            "{set}: error must name the field: {err}"
        );
        assert!(!json.exists(), "{set}: no output on error");
    }
}

#[test]
fn unreadable_config_and_bad_arguments_exit_with_2() {
    let out = tyrering()
        .args(["ring", "--config", "/no/such.toml"])
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(2));
    let out = tyrering().args(["ring", "--n-max", "-3"]).output().unwrap();
    assert_eq!(out.status.code(), Some(2));
    let out = tyrering()
        .args(["ring", "--json", "/no/such/dir/x.json"])
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(2));
}

#[test]
fn init_writes_a_config_that_loads_and_refuses_to_overwrite() {
    let d = tmpdir("init");
    let p = d.join("tyre.toml");
    assert!(tyrering().arg("init").arg(&p).status().unwrap().success());
    let out = tyrering()
        .args(["ring", "--config"])
        .arg(&p)
        .args(["--set", "tyre.inflation_pressure=1.8e5", "--json", "-"])
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    let n = v["pretension_membrane_n_per_m"].as_f64().unwrap();
    assert!((n - 1.8e5 * 0.30895).abs() < 1e-6, "{n}");
    assert_eq!(
        tyrering().arg("init").arg(&p).status().unwrap().code(),
        Some(2)
    );
    // `init -` writes to stdout (as `--json -`), the same text as the file, and no file `-`
    let out = tyrering()
        .arg("init")
        .arg("-")
        .current_dir(&d)
        .output()
        .unwrap();
    assert!(out.status.success());
    assert_eq!(out.stdout, std::fs::read(&p).unwrap());
    assert!(!d.join("-").exists());
}
