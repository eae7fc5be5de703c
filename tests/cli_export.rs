//! `tyrering export-matrices DIR`: the eigenproblem's matrices as Matrix Market files
//! (Boisvert, Pozo & Remington, "The Matrix Market Exchange Formats: Initial Design", NIST IR
//! 5935, 1996).
//!
//! - Round trip: `K.mtx` and `M.mtx` read back with `post::matrix_market` and solved with the
//!   sparse eigen solver give the symmetric frequencies that `tyrering modes` reports
//!   (`symmetric_frequencies_hz`), i.e. the files are exactly the pencil the solver sees.
//! - `K_antisymmetric.mtx` is antisymmetric, `K.mtx` symmetric.
//! - `M.mtx`: the total translational mass along x is that of the faceted ring band,
//!   `rho h b * n 2 R sin(pi / n)` (the lumped shell mass is `rho h A` per flat element),
//!   plus the part of the sidewall mass lumped on the ring edges (`Config::sidewall_mass`).
//! - `dofs.csv` / `nodes.csv` describe every equation; the flexible-wheel variants have the
//!   wheel's nodes without its clamped ones; `full` says that the cavity is not included.
//! - Errors (DIR an existing file, a missing parent) exit with 2 and leave nothing behind;
//!   a second export into the same directory replaces the files and keeps other files.

use std::f64::consts::PI;
use std::path::Path;

use tyrering::post::matrix_market::{read_matrix_market_file, MmSymmetry};
use tyrering::solve::eigen::{EigenParams, EigenRequest, GeneralizedEigenSolver};

mod common_cli;
use common_cli::{tmpdir, tyrering};

fn ok(out: &std::process::Output) {
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
}

/// Names in `dir` that start with a dot (staging leftovers).
fn hidden(dir: &Path) -> Vec<String> {
    std::fs::read_dir(dir)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().to_string())
        .filter(|n| n.starts_with('.'))
        .collect()
}

#[test]
fn exported_pencil_reproduces_the_symmetric_modes_of_tyrering_modes() {
    let root = tmpdir("roundtrip");
    let dir = root.join("ring-only");
    let out = tyrering()
        .arg("export-matrices")
        .arg(&dir)
        .args(["--json", "-"])
        .output()
        .unwrap();
    ok(&out);
    let summary: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(summary["variant"], "ring-only");
    assert_eq!(summary["cavity_omitted"], false);
    assert!(hidden(&root).is_empty(), "{:?}", hidden(&root));

    let (k, ks) = read_matrix_market_file(dir.join("K.mtx")).unwrap();
    let (m, ms) = read_matrix_market_file(dir.join("M.mtx")).unwrap();
    let (a, as_) = read_matrix_market_file(dir.join("K_antisymmetric.mtx")).unwrap();
    assert_eq!(
        (ks, ms, as_),
        (
            MmSymmetry::Symmetric,
            MmSymmetry::Symmetric,
            MmSymmetry::General
        )
    );
    let n = k.nrows();
    assert_eq!(n, 7020, "90 x 13 nodes x 6 DOFs");
    assert_eq!(summary["equations"].as_u64().unwrap() as usize, n);
    assert_eq!((m.nrows(), a.nrows()), (n, n));

    // A is antisymmetric (to the round-off of the split) and not zero (follower pressure)
    let entries = |a: &faer::sparse::SparseColMat<usize, f64>| {
        let mut map = std::collections::HashMap::new();
        let ar = a.as_ref();
        for j in 0..a.ncols() {
            for (&i, &v) in ar.row_idx_of_col_raw(j).iter().zip(ar.val_of_col(j)) {
                map.insert((i, j), v);
            }
        }
        map
    };
    let ae = entries(&a);
    let amax = ae.values().fold(0.0f64, |m, v| m.max(v.abs()));
    assert!(amax > 0.0);
    for (&(i, j), &v) in &ae {
        let t = ae.get(&(j, i)).copied().unwrap_or(0.0);
        assert!(
            (v + t).abs() <= 1e-12 * amax,
            "A({i},{j}) = {v}, A({j},{i}) = {t}"
        );
    }

    // M: translational mass along x
    let dofs = std::fs::read_to_string(dir.join("dofs.csv")).unwrap();
    let mut lines = dofs.lines();
    assert_eq!(lines.next().unwrap(), "equation,node,part,component");
    let rows: Vec<Vec<String>> = lines
        .map(|l| l.split(',').map(str::to_string).collect())
        .collect();
    assert_eq!(rows.len(), n);
    let comps = ["ux", "uy", "uz", "rx", "ry", "rz"];
    for (eq, r) in rows.iter().enumerate() {
        assert_eq!(r[0], (eq + 1).to_string());
        assert_eq!(r[1], (eq / 6).to_string());
        assert_eq!(r[2], "ring");
        assert_eq!(r[3], comps[eq % 6]);
    }
    let ux: Vec<f64> = rows
        .iter()
        .map(|r| if r[3] == "ux" { 1.0 } else { 0.0 })
        .collect();
    let total: f64 = entries(&m)
        .iter()
        .map(|(&(i, j), &v)| ux[i] * v * ux[j])
        .sum();
    let (rho, h, b, r, nc) = (1452.0, 0.0141, 0.185, 0.316 - 0.0141 / 2.0, 90.0);
    let band = rho * h * b * nc * 2.0 * r * (PI / nc).sin();
    // + the sidewall mass lumped on the ring edges: the walls' kinetic-energy share of the
    // construction estimate (0.367 x 1.906 = 0.699 kg; checked against the cited figures in
    // tests/sidewall_mass.rs)
    let on_ring = tyrering::config::Config::paper_default()
        .sidewall_mass()
        .on_ring();
    assert!((on_ring - 0.699).abs() < 1e-3, "{on_ring}");
    let expected = band + on_ring;
    assert!(
        (total / expected - 1.0).abs() < 1e-10,
        "{total} vs {expected}"
    );
    // nodes.csv: the ring's mid-surface radius
    let nodes = std::fs::read_to_string(dir.join("nodes.csv")).unwrap();
    let mut count = 0;
    for l in nodes.lines().skip(1) {
        let f: Vec<&str> = l.split(',').collect();
        let (x, z): (f64, f64) = (f[2].parse().unwrap(), f[4].parse().unwrap());
        assert!((x.hypot(z) - r).abs() < 1e-12);
        count += 1;
    }
    assert_eq!(count, n / 6);

    // the pencil's lowest modes = tyrering modes' symmetric ones
    let count = 30;
    let out = tyrering()
        .args([
            "modes",
            "--variant",
            "ring-only",
            "--count",
            &count.to_string(),
            "--json",
            "-",
        ])
        .output()
        .unwrap();
    ok(&out);
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    let reference: Vec<f64> = v["symmetric_frequencies_hz"]
        .as_array()
        .unwrap()
        .iter()
        .map(|x| x.as_f64().unwrap())
        .collect();
    assert_eq!(reference.len(), count);
    let sol = GeneralizedEigenSolver::new(k.as_ref(), m.as_ref(), EigenParams::default())
        .unwrap()
        .solve(EigenRequest::lowest(count))
        .unwrap();
    assert!(sol.report.all_modes_found());
    for (i, (f, g)) in sol.frequencies_hz().iter().zip(&reference).enumerate() {
        assert!((f / g - 1.0).abs() < 1e-9, "mode {i}: {f} vs {g}");
    }
    // and they are the modes of an inflated tyre: the rigid axial mode near Eq. 22's 47 Hz
    assert!(
        reference[0] > 40.0 && reference[0] < 50.0,
        "{}",
        reference[0]
    );
    let _ = std::fs::remove_dir_all(&root);
}

#[test]
fn flexible_wheel_export_has_the_wheel_and_full_omits_the_cavity() {
    let root = tmpdir("full");
    let dir = root.join("full");
    let out = tyrering()
        .arg("export-matrices")
        .arg(&dir)
        .args(["--variant", "full", "--json", "-"])
        .args(["--set", "wheel.mesh.circumferential_elements=48"])
        .args(["--set", "wheel.mesh.meridional_element_size=0.012"])
        .output()
        .unwrap();
    ok(&out);
    let summary: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(summary["cavity_omitted"], true);
    let readme = std::fs::read_to_string(dir.join("README.txt")).unwrap();
    assert!(readme.contains("STRUCTURAL part only"), "{readme}");
    let dofs = std::fs::read_to_string(dir.join("dofs.csv")).unwrap();
    let wheel_rows = dofs.lines().filter(|l| l.contains(",wheel,")).count();
    let ring_rows = dofs.lines().filter(|l| l.contains(",ring,")).count();
    assert_eq!(ring_rows, 7020);
    assert!(wheel_rows > 0 && wheel_rows % 6 == 0);
    let nodes = std::fs::read_to_string(dir.join("nodes.csv")).unwrap();
    let wheel_nodes = nodes.lines().filter(|l| l.contains(",wheel,")).count();
    // every wheel node has 6 equations except the clamped ones, which have none
    assert!(wheel_rows < 6 * wheel_nodes);
    let (k, _) = read_matrix_market_file(dir.join("K.mtx")).unwrap();
    assert_eq!(k.nrows(), ring_rows + wheel_rows);
    assert_eq!(summary["equations"].as_u64().unwrap() as usize, k.nrows());
    let _ = std::fs::remove_dir_all(&root);
}

#[test]
fn bad_export_directories_exit_with_2_and_leave_nothing() {
    let root = tmpdir("bad");
    let file = root.join("a_file");
    std::fs::write(&file, b"keep me").unwrap();
    for dir in [
        file.clone(),
        file.join("sub"),
        root.join("missing").join("sub"),
    ] {
        let out = tyrering()
            .arg("export-matrices")
            .arg(&dir)
            .output()
            .unwrap();
        assert_eq!(
            out.status.code(),
            Some(2),
            "{}: {}",
            dir.display(),
            String::from_utf8_lossy(&out.stderr)
        );
        let err = String::from_utf8_lossy(&out.stderr);
        assert!(err.contains("a_file") || err.contains("missing"), "{err}");
    }
    assert_eq!(std::fs::read(&file).unwrap(), b"keep me");
    let names: Vec<String> = std::fs::read_dir(&root)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().to_string())
        .collect();
    assert_eq!(names, vec!["a_file".to_string()]);
    // bad config: exit 2, no directory created
    let dir = root.join("out");
    let out = tyrering()
        .arg("export-matrices")
        .arg(&dir)
        .args(["--set", "treadband.thickness=-1"])
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(2));
    assert!(!dir.exists());
    assert!(hidden(&root).is_empty());
    let _ = std::fs::remove_dir_all(&root);
}

#[test]
fn export_into_an_existing_directory_replaces_the_files_and_keeps_others() {
    let root = tmpdir("existing");
    let dir = root.join("m");
    std::fs::create_dir(&dir).unwrap();
    std::fs::write(dir.join("K.mtx"), b"old").unwrap();
    std::fs::write(dir.join("notes.txt"), b"mine").unwrap();
    let coarse = [
        "--set",
        "mesh.circumferential_elements=24",
        "--set",
        "mesh.axial_elements=2",
    ];
    let out = tyrering()
        .arg("export-matrices")
        .arg(&dir)
        .args(coarse)
        .output()
        .unwrap();
    ok(&out);
    assert_eq!(std::fs::read(dir.join("notes.txt")).unwrap(), b"mine");
    let (k, _) = read_matrix_market_file(dir.join("K.mtx")).unwrap();
    assert_eq!(k.nrows(), 24 * 3 * 6);
    assert!(hidden(&dir).is_empty(), "{:?}", hidden(&dir));
    // a directory where a file goes: refused before any computation
    std::fs::remove_file(dir.join("M.mtx")).unwrap();
    std::fs::create_dir(dir.join("M.mtx")).unwrap();
    let out = tyrering()
        .arg("export-matrices")
        .arg(&dir)
        .args(coarse)
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(2));
    assert!(hidden(&dir).is_empty());
    let _ = std::fs::remove_dir_all(&root);
}
