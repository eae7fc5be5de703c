//! `tyrering sweep --frf SPEC` (issue 14): every run's FRF peak in a band is the `frf`
//! command's largest magnitude over the same band for the same config, bit for bit; the mode
//! rows are those of the sweep without `--frf`; a bad spec stops the command with exit code 2,
//! the field named, before any run and without an output file.

mod common_cli;
use common_cli::{tmpdir, tyrering};

/// Splits one CSV line (RFC 4180 quoting, as `Table::to_csv` writes it).
fn csv_cells(line: &str) -> Vec<String> {
    let mut cells = Vec::new();
    let mut cur = String::new();
    let mut quoted = false;
    let mut chars = line.chars().peekable();
    while let Some(c) = chars.next() {
        match (c, quoted) {
            ('"', true) if chars.peek() == Some(&'"') => {
                cur.push('"');
                chars.next();
            }
            ('"', _) => quoted = !quoted,
            (',', false) => cells.push(std::mem::take(&mut cur)),
            _ => cur.push(c),
        }
    }
    cells.push(cur);
    cells
}

/// A CSV file as (header, rows).
fn read_csv(path: &std::path::Path) -> (Vec<String>, Vec<Vec<String>>) {
    let text = std::fs::read_to_string(path).unwrap();
    let mut lines = text.lines();
    let header = csv_cells(lines.next().unwrap());
    (header, lines.map(csv_cells).collect())
}

fn run_ok(args: &[&str]) -> String {
    let out = tyrering().args(args).output().unwrap();
    assert!(
        out.status.success(),
        "{args:?}: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    String::from_utf8_lossy(&out.stdout).into_owned()
}

/// The `frf` command's largest magnitude over its grid (the first on a tie) and its frequency.
fn frf_command_max(dir: &std::path::Path, pressure: &str, args: &[&str]) -> (f64, f64, bool) {
    let csv = dir.join(format!("frf-{pressure}-{}.csv", args.join("").len()));
    let set = format!("tyre.inflation_pressure={pressure}");
    let mut all = vec!["frf", "--variant", "ring-only", "--set", &set];
    all.extend_from_slice(args);
    let csv_s = csv.to_str().unwrap().to_string();
    all.extend_from_slice(&["--csv", &csv_s]);
    run_ok(&all);
    let (header, rows) = read_csv(&csv);
    assert_eq!(header.len(), 3, "one FRF pair: {header:?}");
    let mut best = (f64::NAN, f64::NEG_INFINITY, false);
    for (k, r) in rows.iter().enumerate() {
        let m: f64 = r[1].parse().unwrap();
        if m > best.1 {
            best = (r[0].parse().unwrap(), m, k == 0 || k + 1 == rows.len());
        }
    }
    best
}

#[test]
fn sweep_frf_peaks_equal_the_frf_commands_maxima_bit_for_bit() {
    let d = tmpdir("peaks");
    let with = d.join("with.csv");
    let json = d.join("with.json");
    let without = d.join("without.csv");
    let specs = [
        // road to spindle: the vertical drive at the contact patch, the vertical spindle force
        "drive=radial@90deg,response=spindle-fz,band=60:120",
        // a transfer inertance with its own step, an off-centre drive, a stated reference
        "drive=axial@0deg,y=0.03,response=axial@180deg,kind=accelerance,band=40:70,df=0.25,ref=1e-3",
    ];
    let base = [
        "sweep",
        "--variant",
        "ring-only",
        "--vary",
        "tyre.inflation_pressure=2.0e5:2.4e5:2",
        "--count",
        "20",
        "--f-max",
        "150",
    ];
    let mut args: Vec<&str> = base.to_vec();
    for s in &specs {
        args.extend_from_slice(&["--frf", s]);
    }
    let (w, j) = (
        with.to_str().unwrap().to_string(),
        json.to_str().unwrap().to_string(),
    );
    args.extend_from_slice(&["--out", &w, "--json", &j]);
    let text = run_ok(&args);
    assert!(text.contains("FRF peak"), "{text}");
    let mut plain: Vec<&str> = base.to_vec();
    let wo = without.to_str().unwrap().to_string();
    plain.extend_from_slice(&["--out", &wo]);
    run_ok(&plain);

    let (header, rows) = read_csv(&with);
    let col = |name: &str| header.iter().position(|h| h == name).unwrap();
    let (c_run, c_family, c_label, c_hz) =
        (col("run"), col("family"), col("label"), col("frequency_hz"));
    let (c_mag, c_db, c_ref, c_status, c_msg) = (
        col("peak_magnitude"),
        col("peak_level_db"),
        col("db_reference"),
        col("status"),
        col("message"),
    );

    // the mode rows are the sweep's without --frf, cell for cell (the FRF columns aside)
    let (h0, rows0) = read_csv(&without);
    let modes: Vec<&Vec<String>> = rows.iter().filter(|r| r[c_family] != "frf").collect();
    assert_eq!(modes.len(), rows0.len());
    for (a, b) in modes.iter().zip(&rows0) {
        for (k, name) in h0.iter().enumerate() {
            assert_eq!(a[col(name)], b[k], "column {name}");
        }
    }

    let frf_rows: Vec<&Vec<String>> = rows.iter().filter(|r| r[c_family] == "frf").collect();
    assert_eq!(frf_rows.len(), 2 * specs.len(), "one row per run and spec");
    let v: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(&json).unwrap()).unwrap();
    let json_frf: Vec<&serde_json::Value> = v["rows"]
        .as_array()
        .unwrap()
        .iter()
        .filter(|r| r["family"] == "frf")
        .collect();
    assert_eq!(json_frf.len(), frf_rows.len());
    assert_eq!(v["frf"].as_array().unwrap().len(), specs.len());

    let command_args: [Vec<&str>; 2] = [
        vec![
            "--drive",
            "radial@90deg",
            "--response",
            "spindle-fz",
            "--fmin",
            "60",
            "--fmax",
            "120",
        ],
        vec![
            "--drive",
            "axial@0deg,y=0.03",
            "--response",
            "axial@180deg",
            "--kind",
            "inertance",
            "--fmin",
            "40",
            "--fmax",
            "70",
            "--df",
            "0.25",
        ],
    ];
    let references = [1.0, 1e-3];
    for (i, r) in frf_rows.iter().enumerate() {
        let (run, spec) = (i / specs.len(), i % specs.len());
        assert_eq!(r[c_run], (run + 1).to_string());
        let pressure = ["200000", "240000"][run];
        let (f, m, edge) = frf_command_max(&d, pressure, &command_args[spec]);
        let peak_hz: f64 = r[c_hz].parse().unwrap();
        let peak: f64 = r[c_mag].parse().unwrap();
        let level: f64 = r[c_db].parse().unwrap();
        eprintln!(
            "run {} {}: sweep {peak_hz} Hz |H| {peak:e} {level} dB {}; frf command {f} Hz {m:e}",
            run + 1,
            r[c_label],
            r[c_ref]
        );
        assert_eq!(peak.to_bits(), m.to_bits(), "{}: |H|", r[c_label]);
        assert_eq!(peak_hz, f, "{}: frequency", r[c_label]);
        assert!((level - 20.0 * (m / references[spec]).log10()).abs() < 1e-12);
        assert_eq!(r[c_status], "ok");
        assert_eq!(r[c_msg].contains("edge"), edge, "{}", r[c_msg]);
        // the JSON row holds the same numbers (read exactly: serde_json's `float_roundtrip`,
        // Cargo.toml; its default parser may miss the nearest double by one ulp)
        assert_eq!(json_frf[i]["peak_magnitude"].as_f64().unwrap(), peak);
        assert_eq!(json_frf[i]["frequency_hz"].as_f64().unwrap(), peak_hz);
    }
    assert_eq!(frf_rows[0][c_ref], "re 1 N/N");
    assert_eq!(frf_rows[1][c_ref], "re 0.001 m/(N s^2)");

    // an independent check of what the peak is: the vertical road-to-spindle force of the
    // ring on its sidewalls peaks at the ring's rigid vertical translation, the (1,0) mode
    // (Eq. 21), within the 0.5 Hz grid and the shift of the damped resonance
    for run in 0..2 {
        let f10: f64 = modes
            .iter()
            .find(|m| m[c_run] == (run + 1).to_string() && m[c_label] == "(1,0)")
            .unwrap()[c_hz]
            .parse()
            .unwrap();
        let peak_hz: f64 = frf_rows[run * specs.len()][c_hz].parse().unwrap();
        assert!(
            (peak_hz - f10).abs() < 1.0,
            "run {}: peak {peak_hz} Hz, (1,0) {f10} Hz",
            run + 1
        );
    }
}

#[test]
fn bad_frf_specs_exit_2_before_any_run_naming_the_field() {
    let d = tmpdir("bad");
    let out = d.join("out.csv");
    let o = out.to_str().unwrap();
    for (spec, expect) in [
        (
            "drive=radial@90deg,response=spindle-fz",
            "field `band`: missing",
        ),
        ("response=spindle-fz,band=60:120", "field `drive`: missing"),
        (
            "drive=radial@90deg,response=spindle-fz,band=120:60",
            "field `band`",
        ),
        (
            "drive=radiall@90deg,response=spindle-fz,band=60:120",
            "field `drive`",
        ),
        (
            "drive=radial@90deg,response=spindle-fq,band=60:120",
            "field `response`",
        ),
        (
            "drive=radial@90deg,response=radial@0deg,band=60:120,kind=speed",
            "field `kind`",
        ),
        (
            "drive=radial@90deg,response=spindle-fz,band=60:120,kind=inertance",
            "field `kind`",
        ),
        (
            "drive=radial@90deg,response=spindle-fz,band=60:120,df=-1",
            "field `df`",
        ),
        (
            "drive=radial@90deg,response=spindle-fz,band=60:120,ref=0",
            "field `ref`",
        ),
        (
            "drive=radial@90deg,response=spindle-fz,band=60:120,level=3",
            "field `level`",
        ),
        // a point the variant does not have: refused on the nominal design, before the runs
        (
            "drive=radial@90deg,response=pressure@0deg,band=60:120",
            "no air cavity",
        ),
    ] {
        let r = tyrering()
            .args([
                "sweep",
                "--variant",
                "ring-only",
                "--vary",
                "tyre.inflation_pressure=2.0e5:2.4e5:2",
                "--frf",
                spec,
                "--out",
                o,
            ])
            .output()
            .unwrap();
        let err = String::from_utf8_lossy(&r.stderr);
        assert_eq!(r.status.code(), Some(2), "{spec}: {err}");
        assert!(
            err.contains("--frf") && err.contains(expect),
            "{spec}: {err}"
        );
        assert!(!out.exists(), "{spec}: an output was written");
    }
}
