//! Pictures of synthetic data whose appearance is known: ring modes with the analytical
//! radial field `u_r = cos(n theta) * (a = 0: 1, a = 1: 2y/b)` and the 2-DOF receptance.
use super::mode_sheet::{angle_of_extreme, cross_section};
use super::*;
use crate::geometry::{self, Vec3};
use crate::mesh::ring::{ring_mesh, RingMeshParams};
use crate::mesh::ShellMaterial;
use crate::post::colormap::{Colormap, Rgb};
use crate::post::field::PostMesh;
use faer::c64;

pub(crate) fn test_ring() -> PostMesh {
    let p = RingMeshParams {
        radius: 0.30895,
        width: 0.185,
        thickness: 0.0141,
        circumferential_elements: 72,
        axial_elements: 8,
        material: ShellMaterial {
            youngs_modulus: 4.5e8,
            poisson_ratio: 0.45,
            density: 1452.0,
        },
    };
    PostMesh::from_shell_mesh("ring", &ring_mesh(&p))
}

pub(crate) fn ring_mode(mesh: &PostMesh, n: usize, a: usize) -> Vec<Vec3> {
    mesh.points
        .iter()
        .map(|p| {
            let t = geometry::theta_of(p);
            let across = if a == 0 { 1.0 } else { 2.0 * p[1] / 0.185 };
            let ur = (n as f64 * t).cos() * across;
            let e = geometry::radial(t);
            [ur * e[0], ur * e[1], ur * e[2]]
        })
        .collect()
}

fn view(mesh: &PostMesh, n: usize, a: usize) -> ModeShapeView<'_> {
    ModeShapeView {
        mesh,
        displacement: ring_mode(mesh, n, a),
        label: format!("({n},{a})"),
        frequency_hz: 100.0 + 10.0 * n as f64,
        scale: None,
        ring_part: None,
    }
}

#[test]
fn circumferential_pattern_shows_n_waves_and_a_as_edge_phase() {
    let mesh = test_ring();
    for (n, a) in [(2, 0), (3, 0), (4, 1)] {
        let v = view(&mesh, n, a);
        let st = circumferential_pattern(&v);
        assert_eq!(st.len(), 9);
        let first = &st[0];
        // 2n sign changes around the closed circumference
        let vals: Vec<f64> = first.points.iter().map(|p| p.1).collect();
        let changes = (0..vals.len())
            .filter(|&k| vals[k] * vals[(k + 1) % vals.len()] < 0.0)
            .count();
        assert_eq!(changes, 2 * n, "({n},{a})");
        let last = &st[8];
        let same_sign = first
            .points
            .iter()
            .zip(&last.points)
            .all(|(p, q)| p.1 * q.1 >= 0.0);
        assert_eq!(same_sign, a == 0, "edges in phase iff a = 0");
    }
}

#[test]
fn cross_section_is_at_an_extreme_and_spans_the_width() {
    let mesh = test_ring();
    let v = view(&mesh, 3, 1);
    let theta = angle_of_extreme(&v);
    // extremes of cos(3 theta) at multiples of 60 deg
    let k = theta.to_degrees() / 60.0;
    assert!(
        (k - k.round()).abs() < 1e-9,
        "theta = {}",
        theta.to_degrees()
    );
    let segs = cross_section(&v, theta);
    assert_eq!(segs.len(), 8, "one segment per axial element");
    let ymin = segs
        .iter()
        .flatten()
        .map(|s| s.0)
        .fold(f64::INFINITY, f64::min);
    assert!((ymin + 0.0925).abs() < 1e-12);
    // (3,1): the edges move in opposite radial directions
    let edge = |y: f64| {
        segs.iter()
            .flatten()
            .find(|s| (s.0 - y).abs() < 1e-12)
            .unwrap()
            .3
    };
    assert!(edge(-0.0925) * edge(0.0925) < 0.0);
}

fn frf_plot() -> FrfPlot {
    let f: Vec<f64> = (0..=600).map(|k| 0.5 * k as f64).collect();
    let h: Vec<c64> = f
        .iter()
        .map(|&x| crate::post::uff::tests::two_dof_receptance(x))
        .collect();
    let measured: Vec<c64> = h.iter().map(|z| z * 1.1).collect();
    FrfPlot {
        title: "Point receptance, 2-DOF chain".into(),
        quantity: "Receptance".into(),
        units: "m/N".into(),
        scale: MagnitudeScale::Decibel,
        frequency_range: Some((0.0, 300.0)),
        curves: vec![
            FrfCurve::measured("measured", &f, &measured),
            FrfCurve::calculated("calculated", &f, &h),
        ],
    }
}

fn count_near(rgb: &[u8], c: Rgb, tol: i32) -> usize {
    rgb.chunks(3)
        .filter(|p| {
            (i32::from(p[0]) - i32::from(c.0)).abs() <= tol
                && (i32::from(p[1]) - i32::from(c.1)).abs() <= tol
                && (i32::from(p[2]) - i32::from(c.2)).abs() <= tol
        })
        .count()
}

fn decode_png(bytes: &[u8]) -> (u32, u32, Vec<u8>) {
    let dec = png::Decoder::new(bytes);
    let mut reader = dec.read_info().unwrap();
    let mut buf = vec![0; reader.output_buffer_size()];
    let info = reader.next_frame(&mut buf).unwrap();
    assert_eq!(info.color_type, png::ColorType::Rgb);
    buf.truncate(info.buffer_size());
    (info.width, info.height, buf)
}

#[test]
fn frf_plot_is_valid_svg_and_png_with_both_curve_colours() {
    let p = frf_plot();
    let svg = Picture::Frf(&p).svg((900, 650)).unwrap();
    let doc = roxmltree::Document::parse(&svg).unwrap();
    let texts: Vec<String> = doc
        .descendants()
        .filter(|n| n.has_tag_name("text"))
        .filter_map(|n| n.text().map(|t| t.trim().to_string()))
        .collect();
    for t in [
        "Frequency (Hz)",
        "Phase (deg)",
        "measured",
        "calculated",
        "Receptance (dB re 1 m/N)",
    ] {
        assert!(
            texts.iter().any(|x| x == t),
            "SVG text `{t}` missing: {texts:?}"
        );
    }
    let png_bytes = Picture::Frf(&p).png((900, 650)).unwrap();
    let (w, h, rgb) = decode_png(&png_bytes);
    assert_eq!((w, h), (900, 650));
    // both curves are drawn in their palette colours, in magnitude and phase
    assert!(
        count_near(&rgb, PALETTE[0], 40) > 2000,
        "measured (blue) curve"
    );
    assert!(
        count_near(&rgb, PALETTE[1], 40) > 1000,
        "calculated (red, dashed) curve"
    );
    // the resonance peaks of the 2-DOF chain sit in the upper half of the magnitude plot:
    // the blue curve reaches the top 20 % of the figure
    let top_blue = (0..h as usize / 5)
        .flat_map(|y| (0..w as usize).map(move |x| (x, y)))
        .filter(|&(x, y)| {
            let k = 3 * (y * w as usize + x);
            count_near(&rgb[k..k + 3], PALETTE[0], 40) == 1
        })
        .count();
    assert!(top_blue > 10, "peaks reach the top of the magnitude axis");
}

#[test]
fn mac_plot_shows_the_diagonal_of_an_identity() {
    let set: Vec<Vec<f64>> = (2..6)
        .map(|n| {
            (0..72)
                .map(|k| (n as f64 * k as f64 * 0.0872664626).cos())
                .collect()
        })
        .collect();
    let m = crate::post::mac::mac_matrix_real(&set, &set).unwrap();
    let labels: Vec<String> = (2..6).map(|n| format!("({n},0)")).collect();
    let p = MacPlot {
        title: "auto-MAC".into(),
        matrix: m,
        row_labels: labels.clone(),
        col_labels: labels,
        row_title: "calculated".into(),
        col_title: "calculated".into(),
    };
    let svg = Picture::Mac(&p).svg((600, 520)).unwrap();
    roxmltree::Document::parse(&svg).unwrap();
    assert!(svg.contains("(4,0)") && svg.contains("1.00") && svg.contains("0.00"));
    let (_, _, rgb) = decode_png(&Picture::Mac(&p).png((600, 520)).unwrap());
    let yellow = Colormap::Viridis.at(1.0);
    let violet = Colormap::Viridis.at(0.0);
    let (ny, nv) = (count_near(&rgb, yellow, 6), count_near(&rgb, violet, 6));
    assert!(
        ny > 1000 && nv > 3 * ny / 2,
        "4 diagonal cells yellow ({ny}), 12 off-diagonal violet ({nv})"
    );
}

#[test]
fn mode_sheet_and_overview_render() {
    let mesh = test_ring();
    let v = view(&mesh, 2, 0);
    let svg = Picture::Mode(&v).svg((1000, 760)).unwrap();
    let doc = roxmltree::Document::parse(&svg).unwrap();
    assert!(doc
        .descendants()
        .any(|n| n.text().map(str::trim) == Some("Mode (2,0)   120.0 Hz")));
    let (w, h, rgb) = decode_png(&Picture::Mode(&v).png((1000, 760)).unwrap());
    assert_eq!((w, h), (1000, 760));
    // the 3-D view shows both ends of the magnitude colour map: antinodes (red) and the
    // nodal lines of cos(2 theta) (blue)
    let count = |pred: &dyn Fn(i32, i32, i32) -> bool| {
        rgb.chunks(3)
            .filter(|p| pred(i32::from(p[0]), i32::from(p[1]), i32::from(p[2])))
            .count()
    };
    let red = count(&|r, g, b| r > 110 && g < 60 && b < 60);
    let blue = count(&|r, g, b| b > 110 && r < 60 && g < 110);
    assert!(red > 2000 && blue > 500, "red {red}, blue {blue}");
    let views: Vec<_> = [(2, 0), (3, 0), (2, 1), (3, 1)]
        .iter()
        .map(|&(n, a)| view(&mesh, n, a))
        .collect();
    let o = ModeOverview {
        title: "ring modes".into(),
        views,
        columns: 2,
    };
    let (w, h, _) = decode_png(&Picture::Overview(&o).png((800, 700)).unwrap());
    assert_eq!((w, h), (800, 700));
}

#[test]
fn bad_requests_are_input_errors() {
    let mesh = test_ring();
    let mut v = view(&mesh, 2, 0);
    v.displacement.pop();
    assert!(Picture::Mode(&v)
        .svg((400, 300))
        .unwrap_err()
        .is_bad_input());
    assert!(ImageFormat::from_path(Path::new("x.jpg"))
        .unwrap_err()
        .is_bad_input());
    let mut p = frf_plot();
    p.curves.clear();
    assert!(Picture::Frf(&p).png((400, 300)).unwrap_err().is_bad_input());
}
