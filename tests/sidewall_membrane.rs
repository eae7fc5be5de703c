//! The membrane sidewall (`sidewall.model = "membrane"`, issue 12 item 3): the inflated
//! prestate's sidewall tension against the membrane equilibrium of the inflated shape and
//! Eq. 27, the closed pressure vessel's symmetric load stiffness, the cyclic path against the
//! 3-D path.

use tyrering::analytical::sidewall_membrane::eq27_sidewall_tension;
use tyrering::config::Config;
use tyrering::model::prestress::{self, Prestate};
use tyrering::model::structural::StructuralModel;
use tyrering::model::Variant;

fn config(sets: &[&str]) -> Config {
    let mut o: Vec<String> = vec!["sidewall.model=membrane".into()];
    o.extend(sets.iter().map(|s| s.to_string()));
    Config::from_toml_str(tyrering::config::DEFAULT_TOML, "default", &o).expect("valid config")
}

/// The inflated meridian of the `y > 0` wall at theta = 0: per node k = 0 (bead) ..= m (ring
/// edge) the deformed `(|y|, r)`, and per node the meridional and hoop resultants (N/m) averaged
/// over the elements on either side (k - 1, k and stations nc - 1, 0).
struct Meridian {
    points: Vec<[f64; 2]>,
    reference: Vec<[f64; 2]>,
    meridional: Vec<f64>,
    hoop: Vec<f64>,
}

fn inflated_meridian(c: &Config, model: &StructuralModel, pre: &Prestate) -> Meridian {
    let (pi, part) = model
        .parts
        .iter()
        .enumerate()
        .find(|(_, p)| p.name == "sidewall")
        .expect("a sidewall part");
    let nc = c.mesh.circumferential_elements;
    let m = c.mesh.sidewall_elements;
    let node = |i: usize, k: usize| nc * (m + 1) + (i % nc) * (m + 1) + k;
    let st = &pre.states[pi];
    let reference = (0..=m)
        .map(|k| {
            let x = part.mesh.nodes[node(0, k)];
            [x[1].abs(), (x[0] * x[0] + x[2] * x[2]).sqrt()]
        })
        .collect();
    let points = (0..=m)
        .map(|k| {
            let n = node(0, k);
            let x = part.mesh.nodes[n];
            let u = st.displacements[n];
            let p = [x[0] + u[0], x[1] + u[1], x[2] + u[2]];
            [p[1].abs(), (p[0] * p[0] + p[2] * p[2]).sqrt()]
        })
        .collect();
    let res = part.assembly.resultants(st);
    // elements of side 1 are numbered after side 0's, station-major: e = nc m + i m + k
    let element = |i: usize, k: usize| nc * m + (i % nc) * m + k;
    let mean = |e: usize, comp: usize| res[e].iter().map(|g| g.membrane[comp]).sum::<f64>() / 4.0;
    let at = |k: usize, comp: usize| {
        let ks: Vec<usize> = [k.checked_sub(1), (k < m).then_some(k)]
            .into_iter()
            .flatten()
            .collect();
        let mut s = 0.0;
        for &kk in &ks {
            s += mean(element(0, kk), comp) + mean(element(nc - 1, kk), comp);
        }
        s / (2.0 * ks.len() as f64)
    };
    Meridian {
        points,
        reference,
        // lamina axis 1 is circumferential (hoop), 2 meridional
        meridional: (0..=m).map(|k| at(k, 1)).collect(),
        hoop: (0..=m).map(|k| at(k, 0)).collect(),
    }
}

/// Curvature (1/m) of the circle through three points and its centre.
fn circle(a: [f64; 2], b: [f64; 2], c: [f64; 2]) -> (f64, [f64; 2]) {
    let d = 2.0 * (a[0] * (b[1] - c[1]) + b[0] * (c[1] - a[1]) + c[0] * (a[1] - b[1]));
    let sq = |p: [f64; 2]| p[0] * p[0] + p[1] * p[1];
    let ux = (sq(a) * (b[1] - c[1]) + sq(b) * (c[1] - a[1]) + sq(c) * (a[1] - b[1])) / d;
    let uy = (sq(a) * (c[0] - b[0]) + sq(b) * (a[0] - c[0]) + sq(c) * (b[0] - a[0])) / d;
    let r = ((a[0] - ux).powi(2) + (a[1] - uy).powi(2)).sqrt();
    (1.0 / r, [ux, uy])
}

fn inflate(c: &Config, variant: Variant) -> (StructuralModel, Prestate) {
    let model = StructuralModel::build(c, variant).expect("model");
    let pre = prestress::inflate(&model, true, true, c.prestress.load_steps).expect("prestate");
    (model, pre)
}

/// Normal membrane equilibrium of the inflated wall (Laplace's law for a shell of revolution,
/// Timoshenko & Woinowsky-Krieger, *Theory of Plates and Shells*, Sec. 103:
/// `N_phi / R_1 + N_theta / R_2 = p`, `R_1` the meridian's radius of curvature, `R_2 = r /
/// sin(psi)` the normal's distance to the axis) at the interior nodes of the deformed
/// meridian, and the tension at the widest point against Eq. 27 on the inflated arc (its chord
/// `h_s` and angle `theta_s` from the circle through the bead, the widest point and the ring
/// edge).
#[test]
fn inflated_sidewall_tension_satisfies_the_membrane_equilibrium_and_eq_27() {
    let c = config(&["mesh.sidewall_elements=12"]);
    let p = c.tyre.inflation_pressure;
    let (model, pre) = inflate(&c, Variant::RingOnly);
    let mer = inflated_meridian(&c, &model, &pre);
    let m = mer.points.len() - 1;
    let mut worst: f64 = 0.0;
    // away from the bending boundary layers at the clamped bead and the fold at the ring edge
    for k in 3..m - 2 {
        let (k1, centre) = circle(mer.points[k - 1], mer.points[k], mer.points[k + 1]);
        let x = mer.points[k];
        // unit normal, from the centre of curvature through the point (outwards)
        let len = ((x[0] - centre[0]).powi(2) + (x[1] - centre[1]).powi(2)).sqrt();
        let n_r = (x[1] - centre[1]) / len;
        let k2 = n_r / x[1];
        // the element's resultants are per reference length on the reference lamina frames
        // (second Piola-Kirchhoff type); the true (Cauchy) tension per deformed length is
        // N = S lambda_phi / lambda_theta for the meridional one and S lambda_theta /
        // lambda_phi for the hoop one, lambda the principal stretches
        let dist =
            |a: [f64; 2], b: [f64; 2]| ((a[0] - b[0]).powi(2) + (a[1] - b[1]).powi(2)).sqrt();
        let l_phi = dist(mer.points[k + 1], mer.points[k - 1])
            / dist(mer.reference[k + 1], mer.reference[k - 1]);
        let l_theta = x[1] / mer.reference[k][1];
        let n_phi = mer.meridional[k] * l_phi / l_theta;
        let n_theta = mer.hoop[k] * l_theta / l_phi;
        let lhs = n_phi * k1 + n_theta * k2;
        let err = (lhs / p - 1.0).abs();
        println!(
            "node {k}: r {:.4} stretch {l_phi:.4} {l_theta:.4} N_phi {n_phi:.0} N_theta {n_theta:.0} R_1 {:.4}  (N_phi/R_1 + N_theta/R_2)/p = {:.4}",
            x[1],
            1.0 / k1,
            lhs / p
        );
        worst = worst.max(err);
    }
    println!("Laplace: worst relative error {worst:.2e}");
    assert!(
        worst < 0.03,
        "normal membrane equilibrium off by {worst:.3}"
    );
    // Eq. 27 on the inflated arc
    let widest = (0..=m)
        .max_by(|&a, &b| mer.points[a][0].total_cmp(&mer.points[b][0]))
        .unwrap();
    let (kappa, _) = circle(mer.points[0], mer.points[widest], mer.points[m]);
    let chord = ((mer.points[m][0] - mer.points[0][0]).powi(2)
        + (mer.points[m][1] - mer.points[0][1]).powi(2))
    .sqrt();
    let theta_s = 2.0 * (0.5 * chord * kappa).asin();
    let ts = eq27_sidewall_tension(p, chord, theta_s);
    let dist = |a: [f64; 2], b: [f64; 2]| ((a[0] - b[0]).powi(2) + (a[1] - b[1]).powi(2)).sqrt();
    let (w0, w1) = (widest - 1, widest + 1);
    let l_phi = dist(mer.points[w1], mer.points[w0]) / dist(mer.reference[w1], mer.reference[w0]);
    let l_theta = mer.points[widest][1] / mer.reference[widest][1];
    let fe = mer.meridional[widest] * l_phi / l_theta;
    let arc = tyrering::model::membrane::MembraneSidewall::build(&c, &model.parts[0].mesh, None, 0)
        .unwrap()
        .arcs[1];
    println!(
        "reference arc: R_s = {:.4} m, theta_s = {:.2} deg; p R_s = {:.0} N/m",
        arc.radius,
        arc.angle().to_degrees(),
        p * arc.radius
    );
    println!(
        "widest point r = {:.4}: FE N_phi = {fe:.0} N/m, Eq. 27 T_s = {ts:.0} N/m (h_s = {chord:.4} m, theta_s = {:.2} deg), {:+.2} %",
        mer.points[widest][1],
        theta_s.to_degrees(),
        100.0 * (fe / ts - 1.0)
    );
    assert!((fe / ts - 1.0).abs() < 0.12);
}
