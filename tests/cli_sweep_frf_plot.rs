//! `tyrering sweep --frf SPEC --plot FILE` (issue 14): besides the modes' picture FILE.svg the
//! command writes FILE-frf.svg, the FRF peaks — for a 1-D sweep one curve per spec in the
//! level panel and in the frequency panel, one marker per run that has a peak; for a Monte
//! Carlo study one scatter panel per spec with one marker per run and the nominal peak's
//! cross. The markers are counted per spec colour in the SVG against the peak rows of the
//! command's own CSV; without --frf no peak picture is written.

mod common_cli;
use common_cli::{tmpdir, tyrering};

/// The first two colours of `post::plot::PALETTE` (tab10 blue and red), as the SVG writes them.
const SPEC_COLOURS: [&str; 2] = ["#1F77B4", "#D62728"];

const SPECS: [&str; 2] = [
    "drive=radial@90deg,response=spindle-fz,band=60:120",
    "drive=radial@0deg,response=radial@0deg,kind=inertance,band=40:70",
];

fn run_ok(args: &[&str]) {
    let out = tyrering().args(args).output().unwrap();
    assert!(
        out.status.success(),
        "{args:?}: {}",
        String::from_utf8_lossy(&out.stderr)
    );
}

/// Markers (`<circle>`) of one colour, filled or stroked.
fn circles(doc: &roxmltree::Document, colour: &str) -> usize {
    doc.descendants()
        .filter(|n| n.has_tag_name("circle"))
        .filter(|n| {
            [n.attribute("fill"), n.attribute("stroke")]
                .iter()
                .flatten()
                .any(|c| c.eq_ignore_ascii_case(colour))
        })
        .count()
}

/// The FRF rows of the long-form CSV with a peak level, per spec (by the label, in order of
/// the specs as the CSV names them).
fn peak_rows(csv: &std::path::Path) -> Vec<(String, usize)> {
    let text = std::fs::read_to_string(csv).unwrap();
    let mut lines = text.lines();
    let header: Vec<&str> = lines.next().unwrap().split(',').collect();
    let col = |name: &str| header.iter().position(|h| *h == name).unwrap();
    let (family, db) = (col("family"), col("peak_level_db"));
    let mut out: Vec<(String, usize)> = Vec::new();
    for l in lines {
        // the FRF rows' labels hold no commas (response / drive kind band)
        let cells: Vec<&str> = l.split(',').collect();
        if cells.get(family) != Some(&"frf") {
            continue;
        }
        let label = cells[col("label")].to_string();
        let has_peak = cells.get(db).is_some_and(|v| v.parse::<f64>().is_ok());
        match out.iter_mut().find(|(k, _)| *k == label) {
            Some(e) => e.1 += usize::from(has_peak),
            None => out.push((label, usize::from(has_peak))),
        }
    }
    out
}

fn sweep_args<'a>(base: &[&'a str], csv: &'a str, plot: &'a str) -> Vec<&'a str> {
    let mut args: Vec<&str> = base.to_vec();
    for s in &SPECS {
        args.extend_from_slice(&["--frf", s]);
    }
    args.extend_from_slice(&["--out", csv, "--plot", plot]);
    args
}

#[test]
fn a_1d_sweep_plots_every_specs_peak_level_and_frequency_per_run() {
    let d = tmpdir("sweep");
    let (csv, plot) = (d.join("s.csv"), d.join("s.svg"));
    let (c, p) = (csv.to_str().unwrap(), plot.to_str().unwrap());
    let base = [
        "sweep",
        "--variant",
        "ring-only",
        "--vary",
        "tyre.inflation_pressure=2.0e5:2.4e5:3",
        "--count",
        "20",
        "--f-max",
        "150",
    ];
    run_ok(&sweep_args(&base, c, p));
    assert!(plot.exists(), "the modes' picture");
    let svg = std::fs::read_to_string(d.join("s-frf.svg")).unwrap();
    let doc = roxmltree::Document::parse(&svg).unwrap();
    let rows = peak_rows(&csv);
    assert_eq!(rows.len(), 2, "{rows:?}");
    for (k, (label, peaks)) in rows.iter().enumerate() {
        assert_eq!(*peaks, 3, "{label}: one peak per run");
        assert_eq!(
            circles(&doc, SPEC_COLOURS[k]),
            2 * peaks,
            "{label}: one marker per run in the level and in the frequency panel"
        );
        assert!(svg.contains(label.as_str()), "legend names `{label}`");
    }
    for t in [
        "peak level (dB)",
        "peak frequency (Hz)",
        "tyre.inflation_pressure",
    ] {
        assert!(svg.contains(t), "`{t}` missing");
    }
    assert!(
        svg.contains("dB re 1 N/N"),
        "the spindle force's dB reference"
    );

    // without --frf: the modes' picture only
    let plain = d.join("plain.svg");
    let mut args: Vec<&str> = base.to_vec();
    args.extend_from_slice(&["--plot", plain.to_str().unwrap()]);
    run_ok(&args);
    assert!(plain.exists() && !d.join("plain-frf.svg").exists());
}

#[test]
fn a_monte_carlo_plots_one_scatter_per_spec_with_the_nominal_peak() {
    let d = tmpdir("mc");
    let (csv, plot) = (d.join("m.csv"), d.join("m.svg"));
    let (c, p) = (csv.to_str().unwrap(), plot.to_str().unwrap());
    let base = [
        "sweep",
        "--variant",
        "ring-only",
        "--samples",
        "4",
        "--seed",
        "3",
        "--vary",
        "tyre.inflation_pressure=uniform(2.0e5,2.4e5)",
        "--count",
        "20",
        "--f-max",
        "150",
    ];
    run_ok(&sweep_args(&base, c, p));
    let svg = std::fs::read_to_string(d.join("m-frf.svg")).unwrap();
    let doc = roxmltree::Document::parse(&svg).unwrap();
    let rows = peak_rows(&csv);
    assert_eq!(rows.len(), 2, "{rows:?}");
    for (k, (label, peaks)) in rows.iter().enumerate() {
        assert_eq!(*peaks, 4, "{label}: one peak per sample");
        assert_eq!(circles(&doc, SPEC_COLOURS[k]), *peaks, "{label}");
        assert!(svg.contains(label.as_str()), "panel title `{label}`");
    }
}
