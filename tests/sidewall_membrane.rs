//! The membrane sidewall (`sidewall.model = "membrane"`, issue 12 item 3): the inflated
//! prestate's sidewall tension against the toroidal membrane and Eq. 27, the closed pressure
//! vessel's symmetric load stiffness, the cyclic path against the 3-D path.

use tyrering::analytical::sidewall_membrane::{
    eq27_sidewall_tension, torus_hoop_tension, torus_meridional_tension,
};
use tyrering::config::Config;
use tyrering::model::prestress;
use tyrering::model::structural::StructuralModel;
use tyrering::model::Variant;

fn config(sets: &[&str]) -> Config {
    let mut o: Vec<String> = vec!["sidewall.model=membrane".into()];
    o.extend(sets.iter().map(|s| s.to_string()));
    Config::from_toml_str(tyrering::config::DEFAULT_TOML, "default", &o).expect("valid config")
}

/// (r, N_meridional, N_hoop) at the Gauss points of the sidewall part's elements of station 0,
/// side y > 0, for the inflated state.
fn sidewall_tension(model: &StructuralModel, pre: &prestress::Prestate) -> Vec<(f64, f64, f64)> {
    let (pi, part) = model
        .parts
        .iter()
        .enumerate()
        .find(|(_, p)| p.name == "sidewall")
        .expect("a sidewall part");
    let res = part.assembly.resultants(&pre.states[pi]);
    let mut out = Vec::new();
    for (e, el) in part.assembly.elements().iter().enumerate() {
        let x = el.coordinates();
        let c: Vec<f64> = (0..3)
            .map(|k| x.iter().map(|p| p[k]).sum::<f64>() / 4.0)
            .collect();
        let theta = c[0].atan2(c[2]);
        if c[1] < 0.0 || theta.abs() > 0.05 {
            continue;
        }
        let r = (c[0] * c[0] + c[2] * c[2]).sqrt();
        // lamina axis 1 circumferential (hoop), 2 meridional; mean of the Gauss points
        let n11: f64 = res[e].iter().map(|g| g.membrane[0]).sum::<f64>() / 4.0;
        let n22: f64 = res[e].iter().map(|g| g.membrane[1]).sum::<f64>() / 4.0;
        out.push((r, n22, n11));
    }
    out.sort_by(|a, b| a.0.total_cmp(&b.0));
    out
}

#[test]
fn print_tension() {
    for sets in [
        vec![],
        vec![
            "sidewall.membrane.circumferential_modulus=1.3e8",
            "sidewall.membrane.shear_modulus=4.5e7",
        ],
    ] {
        let c = config(&sets);
        let model = StructuralModel::build(&c, Variant::RingOnly).unwrap();
        let pre = prestress::inflate(&model, true, true, c.prestress.load_steps).unwrap();
        println!(
            "newton {:?}",
            pre.newton.as_ref().map(|n| n.iterations.clone())
        );
        let m =
            tyrering::model::membrane::MembraneSidewall::build(&c, &model.parts[0].mesh, None, 0)
                .unwrap();
        let arc = m.arcs[1];
        let (pi, part) = model
            .parts
            .iter()
            .enumerate()
            .find(|(_, p)| p.name == "sidewall")
            .unwrap();
        let res = part.assembly.resultants(&pre.states[pi]);
        let mut mins = [f64::MAX; 3];
        let mut maxs = [f64::MIN; 3];
        for e in &res {
            for g in e {
                for k in 0..3 {
                    mins[k] = mins[k].min(g.membrane[k]);
                    maxs[k] = maxs[k].max(g.membrane[k]);
                }
            }
        }
        println!("min {mins:?} max {maxs:?}");
        let umax = pre.displacement.iter().fold(0.0f64, |a, b| a.max(b.abs()));
        println!("max |u| {umax}");
        for (eq, k) in model.dofmap.kinds().iter().enumerate() {
            if pre.displacement[eq].abs() > 0.01 {
                if let tyrering::assembly::DofKind::Structural { node, component } = k {
                    println!("node {node} c {component} u {}", pre.displacement[eq]);
                }
            }
        }
        let p = c.tyre.inflation_pressure;
        for (r, nm, nh) in sidewall_tension(&model, &pre) {
            println!(
                "r {r:.4} N_m {nm:.1} torus {:.1}  N_h {nh:.1} torus {:.1}",
                torus_meridional_tension(p, arc.radius, arc.centre_radius, r),
                torus_hoop_tension(p, arc.radius)
            );
        }
        println!(
            "eq27 chord {:.1}",
            eq27_sidewall_tension(p, 2.0 * arc.radius * (0.5 * arc.angle()).sin(), arc.angle())
        );
    }
}
