//! The static stiffness of the inflated membrane sidewall against the closed form of the
//! pressurized circular membrane (the paper's ref. [35] sidewall of Section 3.5, with its
//! meridional stretch: `analytical::sidewall_membrane::PressurizedArc`).
//!
//! A strip of the sidewall's wall (the default orthotropic lamina, thickness and pressure) on
//! the model's Fig. 8 arc, bead end clamped, extruded straight along x and held in plane strain
//! (u_x = 0 and the rotations about y and z fixed at every node): the two-dimensional sidewall
//! of Eqs. 26-27. It is inflated by Newton's method with the ring end's translations held,
//! then the tangent (material + initial stress + follower-pressure load stiffness) is condensed
//! onto the ring end's translations (its rotation free): the radial (r) and lateral (y) end
//! stiffness per unit circumferential length, against `PressurizedArc::end_stiffness` at the
//! same chord. Both take the element's Saint Venant-Kirchhoff law (`StretchLaw`): at the
//! 2.5 % stretch of the inflation a linear tension-stretch law is 2.5 % softer along the chord.

use nalgebra::{DMatrix, DVector};
use tyrering::analytical::sidewall_mass::SidewallArc;
use tyrering::analytical::sidewall_membrane::{self as swm, PressurizedArc, StretchLaw};
use tyrering::assembly::DofMap;
use tyrering::element::shell::{
    OrthotropicLamina, PressureSurface, ShellAssembly, ShellMeshState, ShellOptions,
};
use tyrering::mesh::{ShellMaterial, ShellMesh, ShellQuad};

const P: f64 = 2.2e5;
const M: usize = 16;
const NX: usize = 2;
const WIDTH: f64 = 0.01;

fn dense(a: &faer::sparse::SparseColMat<usize, f64>) -> DMatrix<f64> {
    let mut d = DMatrix::zeros(a.nrows(), a.ncols());
    let ar = a.as_ref();
    for j in 0..a.ncols() {
        for (&i, &v) in ar.row_idx_of_col_raw(j).iter().zip(ar.val_of_col(j)) {
            d[(i, j)] += v;
        }
    }
    d
}

#[test]
fn inflated_membrane_end_stiffness_matches_the_pressurized_circular_membrane() {
    // the default tyre's arc (bead heel of the 6.5Jx16 rim to the ring's mid-surface edge)
    let arc = SidewallArc::through([0.08255, 0.2032], [0.0925, 0.30895], 0.1025).unwrap();
    let point = |phi: f64| [0.1025 - arc.radius + arc.radius * phi.cos(), arc.r_at(phi)];
    let node = |j: usize, k: usize| j * (M + 1) + k;
    let mut nodes = Vec::new();
    for j in 0..=NX {
        for k in 0..=M {
            let q = point(arc.phi_bead + arc.angle() * k as f64 / M as f64);
            nodes.push([WIDTH * j as f64 / NX as f64, q[0], q[1]]);
        }
    }
    let t = swm::THICKNESS;
    let mut elements = Vec::new();
    for j in 0..NX {
        for k in 0..M {
            // A_r along -x (lamina axis 1), normal (-e_x) x t_m away from the arc centre
            elements.push(ShellQuad {
                nodes: [
                    node(j + 1, k),
                    node(j, k),
                    node(j, k + 1),
                    node(j + 1, k + 1),
                ],
                thickness: t,
                material: 0,
            });
        }
    }
    let mesh = ShellMesh {
        nodes: nodes.clone(),
        elements,
        materials: vec![ShellMaterial {
            youngs_modulus: swm::RUBBER_MODULUS,
            poisson_ratio: swm::POISSON_RATIO,
            density: 1150.0,
        }],
        ..Default::default()
    };
    // the normal of element 0 must point away from the centre (|y| = W/2 - R_s, r = r_c)
    {
        let x: Vec<_> = mesh.elements[0].nodes.iter().map(|&n| nodes[n]).collect();
        let a: Vec<f64> = (0..3).map(|c| x[1][c] - x[0][c]).collect();
        let b: Vec<f64> = (0..3).map(|c| x[3][c] - x[0][c]).collect();
        // (y, z) components of (x1 - x0) x (x3 - x0)
        let ny = a[2] * b[0] - a[0] * b[2];
        let nz = a[0] * b[1] - a[1] * b[0];
        let c = [0.1025 - arc.radius, arc.centre_radius];
        let out = [x[0][1] - c[0], x[0][2] - c[1]];
        assert!(ny * out[0] + nz * out[1] > 0.0, "inward normal");
    }
    let lamina = OrthotropicLamina {
        modulus_1: swm::RUBBER_MODULUS,
        modulus_2: swm::MERIDIONAL_MODULUS,
        shear_modulus: swm::RUBBER_SHEAR_MODULUS,
        poisson_21: swm::POISSON_RATIO,
    };
    let mut constrained = Vec::new();
    for j in 0..=NX {
        for k in 0..=M {
            let n = node(j, k);
            if k == 0 {
                constrained.extend((0..6).map(|c| DofMap::raw_structural(n, c)));
            } else {
                constrained.extend([0, 4, 5].map(|c| DofMap::raw_structural(n, c)));
            }
        }
    }
    let dofmap = DofMap::new(nodes.len(), 0, constrained);
    let n = dofmap.n_free();
    let asm = ShellAssembly::with_orthotropy(
        &mesh,
        &ShellOptions::default(),
        &dofmap,
        0,
        &[Some(lamina)],
    )
    .unwrap();
    let (pattern, plan) = asm.pattern(n);
    let tangent = |st: &ShellMeshState, load: f64| -> (DVector<f64>, DMatrix<f64>) {
        let mut v = pattern.zeros();
        let mut f_int = vec![0.0; n];
        let mut f_ext = vec![0.0; n];
        asm.add_internal_force_and_tangent(st, &plan, 0, &mut v, &mut f_int);
        asm.add_pressure(
            st,
            load * P,
            PressureSurface::Mid,
            None,
            &plan,
            0,
            &mut v,
            &mut f_ext,
        );
        let r = DVector::from_iterator(n, f_ext.iter().zip(&f_int).map(|(a, b)| a - b));
        (r, dense(&pattern.to_faer(v)))
    };
    // the ring end's translations (y, z), held during the inflation
    let end: Vec<[usize; 2]> = (0..=NX)
        .map(|j| [1, 2].map(|c| dofmap.structural(node(j, M), c).unwrap()))
        .collect();
    let held: Vec<usize> = end.iter().flatten().copied().collect();
    let free: Vec<usize> = (0..n).filter(|i| !held.contains(i)).collect();
    let mut st = ShellMeshState::reference(nodes.len());
    let steps = 8;
    for s in 1..=steps {
        let load = s as f64 / steps as f64;
        for _ in 0..50 {
            let (r, k) = tangent(&st, load);
            let rf = DVector::from_iterator(free.len(), free.iter().map(|&i| r[i]));
            if rf.norm() < 1e-9 * P * WIDTH * 0.1 {
                break;
            }
            let kf = DMatrix::from_fn(free.len(), free.len(), |a, b| k[(free[a], free[b])]);
            let du_f = kf.lu().solve(&rf).expect("tangent regular");
            let mut du = vec![0.0; n];
            for (a, &i) in free.iter().enumerate() {
                du[i] = du_f[a];
            }
            st.update(&dofmap, 0, &du);
        }
    }
    let (r, k) = tangent(&st, 1.0);
    let rf: f64 = free.iter().map(|&i| r[i] * r[i]).sum::<f64>().sqrt();
    assert!(rf < 1e-6 * P * WIDTH * 0.1, "Newton did not converge: {rf}");
    // condensation: unit uniform end displacement along y or z, the rest free
    let kff = DMatrix::from_fn(free.len(), free.len(), |a, b| k[(free[a], free[b])]);
    let lu = kff.lu();
    let mut k_fe = [[0.0; 2]; 2];
    for dir in 0..2 {
        let mut u = DVector::zeros(n);
        for e in &end {
            u[e[dir]] = 1.0;
        }
        let rhs = DVector::from_iterator(free.len(), free.iter().map(|&i| -(&k * &u)[i]));
        let uf = lu.solve(&rhs).unwrap();
        for (a, &i) in free.iter().enumerate() {
            u[i] = uf[a];
        }
        let f = &k * &u;
        for comp in 0..2 {
            k_fe[comp][dir] = end.iter().map(|e| f[e[comp]]).sum::<f64>() / WIDTH;
        }
    }
    // the closed form at the same chord, in the (y, r) frame
    let a = point(arc.phi_bead);
    let b = point(arc.phi_ring);
    let chord = ((b[0] - a[0]).powi(2) + (b[1] - a[1]).powi(2)).sqrt();
    let e_c = [(b[0] - a[0]) / chord, (b[1] - a[1]) / chord];
    let mid = point(0.5 * (arc.phi_bead + arc.phi_ring));
    let mut e_n = [-e_c[1], e_c[0]];
    if (mid[0] - a[0]) * e_n[0] + (mid[1] - a[1]) * e_n[1] < 0.0 {
        e_n = [-e_n[0], -e_n[1]];
    }
    let nu12 = swm::POISSON_RATIO * swm::RUBBER_MODULUS / swm::MERIDIONAL_MODULUS;
    let q22 = swm::MERIDIONAL_MODULUS / (1.0 - nu12 * swm::POISSON_RATIO);
    let closed = PressurizedArc {
        pressure: P,
        length: arc.length(),
        membrane_stiffness: q22 * t,
        law: StretchLaw::SaintVenantKirchhoff,
    };
    let linear = PressurizedArc {
        law: StretchLaw::Linear,
        ..closed
    };
    println!(
        "(a linear tension-stretch law instead: K_cc {:.4e}, the element's law: {:.4e})",
        linear.end_stiffness(chord)[0][0],
        closed.end_stiffness(chord)[0][0]
    );
    let kl = closed.end_stiffness(chord);
    let basis = [e_c, e_n];
    let mut k_cf = [[0.0; 2]; 2];
    for i in 0..2 {
        for j in 0..2 {
            for p in 0..2 {
                for q in 0..2 {
                    k_cf[i][j] += basis[p][i] * kl[p][q] * basis[q][j];
                }
            }
        }
    }
    let (r_inf, th_inf) = closed.shape(chord);
    println!(
        "inflated arc (closed form): R = {:.4} m, theta = {:.2} deg, T = {:.0} N/m (reference R_s {:.4}, theta_s {:.2} deg)",
        r_inf,
        th_inf.to_degrees(),
        P * r_inf,
        arc.radius,
        arc.angle().to_degrees()
    );
    let scale = k_cf.iter().flatten().fold(0.0f64, |m, v| m.max(v.abs()));
    let names = ["y", "r"];
    let mut worst: f64 = 0.0;
    for i in 0..2 {
        for j in 0..2 {
            let e = (k_fe[i][j] - k_cf[i][j]).abs() / scale;
            println!(
                "K_{}{}: FE {:.4e}  closed form {:.4e}  N/m2  (difference {:.2e} of the largest)",
                names[i], names[j], k_fe[i][j], k_cf[i][j], e
            );
            worst = worst.max(e);
        }
    }
    // measured (16 elements across the arc): K_rr 1.3 % of the largest entry, the rest
    // below 0.2 %; K_yy 0.09 % of itself
    assert!(worst < 0.04, "{worst}");
    assert!((k_fe[0][0] / k_cf[0][0] - 1.0).abs() < 5e-3);
}
