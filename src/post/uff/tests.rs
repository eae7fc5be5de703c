//! Sources: the dataset 15/55/58/82 record layouts (SDRL "Universal File Formats for Modal
//! Analysis Testing"); C `printf("%13.5E")` output for the number format; the receptance of
//! a 2-DOF spring-mass chain (Ewins, "Modal Testing", 2nd ed., Sec. 2.3) as test data.
use faer::c64;

use super::records::{fmt_e, numbers};
use super::*;
use crate::geometry::Vec3;
use crate::solve::frf::ResponseKind;

/// Receptance H_11 of the chain ground-k1-m1-k2-m2 with hysteretic loss factor eta:
/// H = inverse of (K (1 + j eta) - w^2 M), entry (0, 0).
pub(crate) fn two_dof_receptance(f_hz: f64) -> c64 {
    let (m1, m2, k1, k2, eta) = (1.0, 0.5, 4.0e4, 2.0e4, 0.02);
    let w2 = (std::f64::consts::TAU * f_hz).powi(2);
    let s = c64::new(1.0, eta);
    let a = s * (k1 + k2) - w2 * m1;
    let d = s * k2 - w2 * m2;
    let b = -s * k2;
    d / (a * d - b * b)
}

fn fmt(x: f64, w: usize, d: usize) -> String {
    let mut s = String::new();
    fmt_e(x, w, d, &mut s).unwrap();
    s
}

#[test]
fn number_format_matches_printf_e() {
    assert_eq!(fmt(1.0, 13, 5), "  1.00000E+00");
    assert_eq!(fmt(-1.5e-7, 13, 5), " -1.50000E-07");
    assert_eq!(fmt(0.0, 13, 5), "  0.00000E+00");
    assert_eq!(fmt(123456.7, 20, 12), "  1.234567000000E+05");
    let mut s = String::new();
    assert!(
        fmt_e(-9.999996e99, 13, 5, &mut s).is_err(),
        "rounds to E+100"
    );
    assert_eq!(fmt(1e-120, 13, 5), "  0.00000E+00");
    let mut s = String::new();
    assert!(fmt_e(f64::NAN, 13, 5, &mut s).unwrap_err().is_bad_input());
}

fn frf_case(precision: Precision, complex: bool, even: bool) -> FunctionAtDof {
    let freqs: Vec<f64> = if even {
        (0..37).map(|k| 2.0 + 0.5 * k as f64).collect()
    } else {
        (0..37).map(|k| 2.0 * 1.05f64.powi(k)).collect()
    };
    let values: Vec<c64> = freqs.iter().map(|&f| two_dof_receptance(f)).collect();
    let mut f = FunctionAtDof::frf(
        "H11 2-DOF chain",
        ResponseKind::Receptance,
        &freqs,
        &values,
        DofId::new(1, 3),
        DofId::new(1, -3),
    )
    .unwrap();
    f.precision = precision;
    if !complex {
        f.ordinate = Ordinate::Real(values.iter().map(|z| z.re).collect());
    }
    f
}

#[test]
fn dataset58_round_trips_in_all_eight_cases_of_record12() {
    for precision in [Precision::Single, Precision::Double] {
        for complex in [false, true] {
            for even in [true, false] {
                let f = frf_case(precision, complex, even);
                assert_eq!(matches!(f.abscissa, Abscissa::Even { .. }), even);
                let text = uff_string(&[Dataset::from(f.clone())]).unwrap();
                let back = parse_uff(text.as_bytes(), "test").unwrap();
                let g = back.functions().next().unwrap();
                assert_eq!(g.precision, precision);
                assert_eq!(g.function_type, 4);
                assert_eq!(g.response, DofId::new(1, 3));
                assert_eq!(g.reference, DofId::new(1, -3));
                assert_eq!(g.id_lines[0], "H11 2-DOF chain");
                assert_eq!(g.abscissa_axis, AxisInfo::new(18, "Frequency", "Hz"));
                assert_eq!(
                    g.ordinate_numerator.specific_data_type,
                    data_type::DISPLACEMENT
                );
                assert_eq!(
                    g.ordinate_denominator.specific_data_type,
                    data_type::EXCITATION_FORCE
                );
                assert_eq!(g.ordinate_denominator.units, "N");
                let tol = match precision {
                    Precision::Single => 5e-6,
                    Precision::Double => 5e-13,
                };
                let (a, b) = (f.complex_values(), g.complex_values());
                assert_eq!(a.len(), b.len());
                for (x, y) in a.iter().zip(&b) {
                    assert!(
                        (x.re - y.re).abs() <= tol * x.re.abs(),
                        "{precision:?} {x} {y}"
                    );
                    assert!(
                        (x.im - y.im).abs() <= tol * x.im.abs(),
                        "{precision:?} {x} {y}"
                    );
                }
                // the abscissa is always single precision (E13.5)
                for (x, y) in f.abscissa_values().iter().zip(g.abscissa_values()) {
                    assert!((x - y).abs() <= 5e-6 * x.abs());
                }
            }
        }
    }
}

#[test]
fn record_columns_follow_the_specification() {
    let text = uff_string(&[Dataset::from(frf_case(Precision::Double, true, true))]).unwrap();
    let lines: Vec<&str> = text.lines().collect();
    assert_eq!(lines[0], "    -1");
    assert_eq!(lines[1], "    58");
    assert_eq!(lines[2].len(), 80);
    // record 6: 2(I5,I10),2(1X,10A1,I10,I4)
    assert_eq!(
        lines[7],
        "    4         0    0         0 NONE               1   3 NONE               1  -3"
    );
    // record 7: 3I10,3E13.5
    assert_eq!(&lines[8][..30], "         6        37         1");
    assert_eq!(&lines[8][30..56], "  2.00000E+00  5.00000E-01");
    // record 8: I10,3I5,2(1X,20A1)
    assert_eq!(
        lines[9],
        "        18    0    0    0 Frequency            Hz                  "
    );
    // data: 4E20.12
    assert_eq!(lines[13].len(), 80);
    assert_eq!(*lines.last().unwrap(), "    -1");
}

#[test]
fn datasets_15_55_82_round_trip_and_unknown_datasets_are_skipped() {
    let nodes: Vec<UffNode> = (1..=4)
        .map(|k| UffNode::new(k, [0.1 * k as f64, -0.25, 3e-3]))
        .collect();
    let shape: Vec<Vec3> = (0..4)
        .map(|k| [(k as f64).cos(), 0.0, -(k as f64).sin() / 3.0])
        .collect();
    let labels: Vec<i64> = (1..=4).collect();
    let normal = DataAtNodes::normal_mode("(2,0)", 3, 110.63, 1.25, 0.021, &labels, &shape);
    let cshape: Vec<[c64; 3]> = shape
        .iter()
        .map(|u| u.map(|x| c64::new(x, -0.5 * x)))
        .collect();
    let lambda = c64::new(-14.6, 695.1);
    let complex = DataAtNodes::complex_mode("(2,0) damped", 3, lambda, &labels, &cshape);
    let trace = TraceLine {
        number: 1,
        color: 8,
        id: "ring edge".into(),
        nodes: vec![1, 2, 3, 4, 1, 0, 2, 4],
    };
    let data = vec![
        Dataset::Nodes(nodes.clone()),
        Dataset::TraceLine(trace.clone()),
        Dataset::from(normal.clone()),
        Dataset::from(complex.clone()),
    ];
    let mut text = uff_string(&data).unwrap();
    // a header dataset 151 in the middle, as test software writes it
    text.insert_str(0, "    -1\n   151\nmodel\nNONE\n    -1\n");
    let back = parse_uff(text.as_bytes(), "t").unwrap();
    assert_eq!(
        back.skipped,
        vec![SkippedDataset {
            number: "151".into(),
            line: 2
        }]
    );
    assert_eq!(back.datasets.len(), 4);
    assert_eq!(back.datasets[1], Dataset::TraceLine(trace));
    let got: Vec<_> = back.nodes().into_iter().cloned().collect();
    assert_eq!(got.len(), 4);
    for (a, b) in nodes.iter().zip(&got) {
        assert_eq!(a.label, b.label);
        for c in 0..3 {
            assert!((a.coordinates[c] - b.coordinates[c]).abs() <= 5e-6 * a.coordinates[c].abs());
        }
    }
    let modes: Vec<_> = back.data_at_nodes().collect();
    assert_eq!(modes[0].mode_number(), Some(3));
    assert!((modes[0].frequency_hz().unwrap() - 110.63).abs() < 1e-9);
    assert!((modes[0].damping_ratio().unwrap() - 0.021).abs() < 1e-9);
    assert_eq!(modes[0].nodes, labels);
    assert!(!modes[0].complex && modes[1].complex);
    for (m, orig) in modes.iter().zip([&normal, &complex]) {
        for (x, y) in m.values.iter().zip(&orig.values) {
            assert!((x - y).norm() <= 5e-6 * y.norm().max(1e-30), "{x} {y}");
        }
    }
    let f = modes[1].frequency_hz().unwrap();
    assert!((f - lambda.norm() / std::f64::consts::TAU).abs() < 1e-3);
    assert!((modes[1].damping_ratio().unwrap() - 14.6 / lambda.norm()).abs() < 1e-6);
}

#[test]
fn reader_tolerates_real_world_variants() {
    // CRLF, D exponents, free-format numbers, Fortran-style mantissas, single precision
    // complex data with uneven abscissa, blank record 11, no final delimiter
    let text = "    -1\r\n    58\r\nPoint FRF\r\nNONE\r\n01-JAN-24 12:00:00\r\nNONE\r\nNONE\r\n\
                4 0 0 0 tyre 101 3 tyre 101 3\r\n\
                5 3 0 0.0 0.0 0.0\r\n\
                18 0 0 0 Frequency Hz\r\n\
                12 0 0 0 Acceleration m/s^2\r\n\
                13 0 0 0 Force N\r\n\
                \r\n\
                10.0 0.1D+01 -0.2D+01 20.0 3.0E+00 4.0\r\n\
                0.30000E+02 5 -6\r\n";
    let f = parse_uff(text.as_bytes(), "v").unwrap();
    let g = f.functions().next().unwrap();
    assert_eq!(
        g.response,
        DofId {
            entity: "tyre".into(),
            node: 101,
            direction: 3
        }
    );
    assert_eq!(g.abscissa_values(), vec![10.0, 20.0, 30.0]);
    assert_eq!(g.complex_values()[0], c64::new(1.0, -2.0));
    assert_eq!(g.complex_values()[2], c64::new(5.0, -6.0));
    assert_eq!(g.precision, Precision::Single);
    assert_eq!(g.ordinate_numerator.units, "m/s^2");
    // fields that touch (no blank between fixed-width numbers)
    assert_eq!(
        numbers("-1.00000E+00-2.50000E-01", &[12]).unwrap(),
        vec![-1.0, -0.25]
    );
}

#[test]
fn binary_58b_is_read_in_both_byte_orders_and_precisions() {
    let f = frf_case(Precision::Double, true, true);
    let ascii = uff_string(&[Dataset::from(f.clone())]).unwrap();
    let header: Vec<&str> = ascii.lines().skip(2).take(11).collect();
    for (order, single) in [(1, false), (2, false), (1, true), (2, true)] {
        let mut data = Vec::new();
        for z in f.complex_values() {
            for x in [z.re, z.im] {
                match (order, single) {
                    (1, false) => data.extend(x.to_le_bytes()),
                    (2, false) => data.extend(x.to_be_bytes()),
                    (1, true) => data.extend((x as f32).to_le_bytes()),
                    _ => data.extend((x as f32).to_be_bytes()),
                }
            }
        }
        let mut bytes = format!(
            "    -1\n    58b{order:6}{:6}{:12}{:12}{:6}{:6}{:12}{:12}\n",
            2,
            11,
            data.len(),
            0,
            0,
            0,
            0
        )
        .into_bytes();
        for (k, l) in header.iter().enumerate() {
            let l = if k == 6 && single {
                l.replacen("         6", "         5", 1)
            } else {
                l.to_string()
            };
            bytes.extend(l.as_bytes());
            bytes.push(b'\n');
        }
        bytes.extend(&data);
        bytes.extend(b"\n    -1\n");
        // followed by an ASCII dataset, to check the reader resynchronises
        bytes.extend(ascii.as_bytes());
        let back = parse_uff(&bytes, "b").unwrap();
        let fs: Vec<_> = back.functions().collect();
        assert_eq!(fs.len(), 2);
        let tol = if single { 1e-7 } else { 0.0 };
        for (x, y) in f.complex_values().iter().zip(fs[0].complex_values()) {
            assert!(
                (x - y).norm() <= tol * x.norm(),
                "order {order} single {single}: {x} {y}"
            );
        }
    }
}

#[test]
fn inconsistent_files_are_input_errors_naming_the_place() {
    let f = frf_case(Precision::Double, true, true);
    let text = uff_string(&[Dataset::from(f)]).unwrap();
    let cut: Vec<&str> = text.lines().collect();
    let short = format!("{}\n    -1\n", cut[..cut.len() - 3].join("\n"));
    let e = parse_uff(short.as_bytes(), "short.uff").unwrap_err();
    assert!(e.is_bad_input());
    let msg = e.to_string();
    assert!(
        msg.contains("short.uff") && msg.contains("dataset 58") && msg.contains("announces 37"),
        "{msg}"
    );
    let bad = text.replacen("         6        37", "         9        37", 1);
    assert!(parse_uff(bad.as_bytes(), "x")
        .unwrap_err()
        .to_string()
        .contains("ordinate data type 9"));
    assert!(FunctionAtDof::frf(
        "x",
        ResponseKind::Mobility,
        &[1.0],
        &[],
        DofId::new(1, 1),
        DofId::new(1, 1)
    )
    .is_err());
}

#[test]
fn truncated_and_corrupted_files_give_errors_not_panics() {
    use rand::{Rng, SeedableRng};
    let f = frf_case(Precision::Double, true, false);
    let labels: Vec<i64> = (1..=3).collect();
    let shape = vec![[1.0, -2.0, 0.5]; 3];
    let d = DataAtNodes::normal_mode("m", 1, 10.0, 1.0, 0.01, &labels, &shape);
    let text = uff_string(&[Dataset::from(f), Dataset::from(d)]).unwrap();
    let bytes = text.as_bytes();
    for cut in 0..bytes.len() {
        let _ = parse_uff(&bytes[..cut], "cut");
    }
    let mut rng = rand::rngs::StdRng::seed_from_u64(7);
    for _ in 0..2000 {
        let mut b = bytes.to_vec();
        for _ in 0..rng.random_range(1..8) {
            let k = rng.random_range(0..b.len());
            b[k] = rng.random();
        }
        let _ = parse_uff(&b, "corrupt");
    }
    // a 58b header announcing an absurd byte count
    let bin = b"    -1\n    58b     1     2          11 9223372036854775807     0     0           0           0\n";
    assert!(parse_uff(bin, "b").is_err());
}
