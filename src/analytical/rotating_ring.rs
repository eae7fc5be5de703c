//! The rotating ring on an elastic foundation: the in-plane travelling waves of the analytical
//! ring of Section 2 spinning at `Omega` with its foundation, in the co-rotating frame (Huang &
//! Soedel, "Effects of Coriolis acceleration on the free and forced in-plane vibrations of
//! rotating rings on elastic foundation", J. Sound Vib. 115(2), 1987, 253-274; the companion
//! paper on the forced response, J. Sound Vib. 118(2), 1987; Bickford & Reddy, J. Sound Vib.
//! 101(1), 1985, for the free ring).
//!
//! Derivation, from the paper's Eqs. 1-2. A point of the ring at `(R + w) e_r + v e_theta`,
//! in polar axes turning at `Omega` (`theta` increasing with the spin), has the acceleration
//!
//! ```text
//!   [w'' - 2 Omega v' - Omega^2 (R + w)] e_r + [v'' + 2 Omega w' - Omega^2 v] e_theta.
//! ```
//!
//! The steady part `-Omega^2 R` is carried by the hoop tension: Eq. A.4, `N (1 + k_3 R^2 /
//! (h E)) = p R + rho h R^2 Omega^2`. The rest adds to the inertia terms `rho h w''`,
//! `rho h v''` of Eqs. 1-2 the Coriolis terms `-/+ 2 rho h Omega v', w'` and the spin
//! softening `-rho h Omega^2 (w, v)`. With the ansatz of Eqs. 6-7, `(w, v) = (A, B) e^{j(n theta
//! + omega t)}`, the Hermitian system Eq. 8 becomes
//!
//! ```text
//!   | a - m Omega^2 - m omega^2      j (c - 2 m Omega omega) | |A|
//!   | -j (c - 2 m Omega omega)       d - m Omega^2 - m omega^2| |B| = 0,    m = rho h,
//! ```
//!
//! `a`, `c`, `d` those of [`RingModel::stiffness_entries`] with the A.4 pretension (whose
//! `tau = N/R^2 - p/R` now holds `m Omega^2`: the rigid rotation keeps `d - m Omega^2 =
//! k_theta`). Its four real roots `omega` are the waves: a root `omega > 0` is the wave
//! `e^{j(omega t + n theta)}`, travelling backward (against the spin) relative to the ring; a
//! root `omega < 0` is the forward wave of frequency `|omega|`. Without foundation, pressure and
//! extension (`K -> inf`) the radial roots split by `omega_b - omega_f = 4 n Omega / (n^2 + 1)`:
//! the pattern of a standing wave lags the ring at `2 Omega / (n^2 + 1)` (Bryan, "On the beats
//! in the vibrations of a revolving cylinder or bell", Proc. Camb. Phil. Soc. 7, 1890).
//!
//! The same rotation terms are added to the shear-deformable ring
//! ([`RingModel::shear_deformable_stiffness`], Soedel Sec. 2.7) by writing its real cosine/sine
//! form over the complex amplitudes `(A, B, C) = (A_r, -j B_r, -j C_r)` of the ansatz above
//! (the transformation that turns Eq. 8's real form into its Hermitian one); the section
//! rotation's own gyroscopic term (rotary inertia `rho h^3 / 12` about the axle direction) has
//! no centrifugal or Coriolis part for a spin about that same axis.
//!
//! The quadratic eigenproblem `(K - omega^2 M + omega G_c) x = 0` is solved exactly through its
//! first-order form (`lambda = j omega`: `lambda^2 M + lambda (-j G_c) + K = 0`).

use faer::{c64, Mat};

use super::ring::RingModel;

/// The travelling waves of one order: rotating-frame frequencies (rad/s, ascending) of the
/// forward and of the backward waves (one per branch: radial-dominant first for the 2 x 2
/// ring).
#[derive(Debug, Clone, PartialEq)]
pub struct TravellingWaves {
    /// Forward waves (with the spin), rad/s, ascending.
    pub forward_rad_s: Vec<f64>,
    /// Backward waves (against the spin), rad/s, ascending.
    pub backward_rad_s: Vec<f64>,
}

/// The real roots `omega` of `(K - omega^2 M + omega G_c) x = 0` for Hermitian `K`, `G_c`
/// and a diagonal positive mass, split by sign (module docs).
fn hermitian_quadratic_roots(k: &[Vec<c64>], mass: &[f64], gc: &[Vec<c64>]) -> TravellingWaves {
    let m = mass.len();
    // lambda^2 M + lambda C + K = 0 with C = -j G_c: z' = [0 I; -M^-1 K, -M^-1 C] z
    let a = Mat::<c64>::from_fn(2 * m, 2 * m, |i, j| {
        if i < m {
            if j == m + i {
                c64::new(1.0, 0.0)
            } else {
                c64::new(0.0, 0.0)
            }
        } else {
            let r = i - m;
            if j < m {
                -k[r][j] / mass[r]
            } else {
                let c = c64::new(0.0, -1.0) * gc[r][j - m];
                -c / mass[r]
            }
        }
    });
    let evd = a.eigen().expect("small dense eigenproblem");
    let mut forward = Vec::new();
    let mut backward = Vec::new();
    for i in 0..2 * m {
        // the companion form's roots are good to round-off of its largest root; each is
        // refined on the Hermitian pencil itself
        let omega = refine_root(k, mass, gc, evd.S()[i].im);
        if omega > 0.0 {
            backward.push(omega);
        } else if omega < 0.0 {
            forward.push(-omega);
        }
    }
    forward.sort_by(f64::total_cmp);
    backward.sort_by(f64::total_cmp);
    TravellingWaves {
        forward_rad_s: forward,
        backward_rad_s: backward,
    }
}

/// Newton's method on the eigenvalue `mu(omega)` of `H(omega) = K - omega^2 M + omega G_c`
/// nearest zero, `d mu / d omega = x^H (G_c - 2 omega M) x` (Hellmann-Feynman, `x` the unit
/// eigenvector): a root of `det H = 0` to the round-off of `H` at that root.
fn refine_root(k: &[Vec<c64>], mass: &[f64], gc: &[Vec<c64>], start: f64) -> f64 {
    type C = nalgebra::Complex<f64>;
    let m = mass.len();
    let mut omega = start;
    for _ in 0..30 {
        let h = nalgebra::DMatrix::<C>::from_fn(m, m, |i, j| {
            let z = k[i][j] + gc[i][j] * omega;
            let diag = if i == j { mass[i] * omega * omega } else { 0.0 };
            C::new(z.re - diag, z.im)
        });
        let eig = nalgebra::SymmetricEigen::new(h);
        let (idx, mu) =
            eig.eigenvalues
                .iter()
                .enumerate()
                .fold((0, f64::INFINITY), |acc, (i, &v)| {
                    if v.abs() < acc.1.abs() {
                        (i, v)
                    } else {
                        acc
                    }
                });
        let x = eig.eigenvectors.column(idx);
        let mut slope = 0.0;
        for i in 0..m {
            for j in 0..m {
                let g = C::new(gc[i][j].re, gc[i][j].im);
                let diag = if i == j { 2.0 * mass[i] * omega } else { 0.0 };
                slope += (x[i].conj() * (g - C::new(diag, 0.0)) * x[j]).re;
            }
        }
        if slope == 0.0 {
            break;
        }
        let step = mu / slope;
        omega -= step;
        if step.abs() <= 1e-15 * omega.abs().max(1e-300) {
            break;
        }
    }
    omega
}

/// The rotation terms on the `(A, B)` block: `K - m Omega^2` on the diagonal and `G_c`.
fn rotation_terms(k: &mut [Vec<c64>], gc: &mut [Vec<c64>], m: f64, spin: f64) {
    k[0][0] -= m * spin * spin;
    k[1][1] -= m * spin * spin;
    gc[0][1] = c64::new(0.0, -2.0 * m * spin);
    gc[1][0] = c64::new(0.0, 2.0 * m * spin);
}

/// The waves of order `n >= 1` of the ring of Eqs. 1-2 spinning at `spin` (rad/s); the ring's
/// pretension must be the spinning one (Eq. A.4, `RingModel::new` with `rotation_speed`).
pub fn rotating_order(ring: &RingModel, n: u32, spin: f64) -> TravellingWaves {
    let (a, c, d) = ring.stiffness_entries(n);
    let m = ring.mass_per_area();
    let mut k = vec![
        vec![c64::new(a, 0.0), c64::new(0.0, c)],
        vec![c64::new(0.0, -c), c64::new(d, 0.0)],
    ];
    let mut gc = vec![vec![c64::new(0.0, 0.0); 2]; 2];
    rotation_terms(&mut k, &mut gc, m, spin);
    hermitian_quadratic_roots(&k, &[m, m], &gc)
}

/// The waves of order `n >= 1` of the shear-deformable ring (transverse shear with the
/// correction `shear_correction`, rotary inertia) spinning at `spin` (rad/s).
pub fn rotating_shear_deformable_order(
    ring: &RingModel,
    n: u32,
    shear_modulus: f64,
    shear_correction: f64,
    spin: f64,
) -> TravellingWaves {
    let (k, mass, gc) =
        shear_deformable_rotating_pencil(ring, n, shear_modulus, shear_correction, spin);
    hermitian_quadratic_roots(&k, &mass, &gc)
}

/// `K`, the diagonal mass and `G_c` of the spinning shear-deformable ring of order `n` over
/// the complex amplitudes `(A, B, C) = (A_r, -j B_r, -j C_r)` (module docs).
fn shear_deformable_rotating_pencil(
    ring: &RingModel,
    n: u32,
    shear_modulus: f64,
    shear_correction: f64,
    spin: f64,
) -> (Vec<Vec<c64>>, [f64; 3], Vec<Vec<c64>>) {
    let kr = ring.shear_deformable_stiffness(n, shear_modulus, shear_correction);
    let d = [c64::new(1.0, 0.0), c64::new(0.0, -1.0), c64::new(0.0, -1.0)];
    let mut k: Vec<Vec<c64>> = (0..3)
        .map(|i| (0..3).map(|j| d[i] * kr[i][j] * d[j].conj()).collect())
        .collect();
    let m = ring.mass_per_area();
    let mut gc = vec![vec![c64::new(0.0, 0.0); 3]; 3];
    rotation_terms(&mut k, &mut gc, m, spin);
    let mass = [m, m, ring.density * ring.thickness.powi(3) / 12.0];
    (k, mass, gc)
}

/// One damped travelling wave: the root `lambda = -sigma + j omega_d` of the ansatz
/// `e^{j n theta} e^{lambda t}` (rotating frame).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DampedWave {
    /// Damped frequency `|Im lambda|` (rad/s).
    pub frequency_rad_s: f64,
    /// Decay rate `sigma = -Re lambda` (1/s).
    pub decay_rate: f64,
}

impl DampedWave {
    /// Damping ratio `sigma / |lambda|`.
    pub fn damping_ratio(&self) -> f64 {
        self.decay_rate / self.decay_rate.hypot(self.frequency_rad_s)
    }
}

/// The damped travelling waves of one order (forward and backward, each ascending in
/// frequency).
#[derive(Debug, Clone, PartialEq)]
pub struct DampedTravellingWaves {
    /// Forward waves (with the spin).
    pub forward: Vec<DampedWave>,
    /// Backward waves (against the spin).
    pub backward: Vec<DampedWave>,
}

/// The roots of `lambda^2 M + lambda (C_d - j G_c) + K = 0` (module docs, with the
/// foundation's dashpots `C_d` added) through the companion form; a root with `Im lambda > 0`
/// is the wave `e^{j(n theta + omega t)}`, backward relative to the ring, one with `Im lambda
/// < 0` forward (as for the undamped roots).
fn damped_quadratic_roots(
    k: &[Vec<c64>],
    mass: &[f64],
    gc: &[Vec<c64>],
    dashpots: &[f64],
) -> DampedTravellingWaves {
    let m = mass.len();
    let zero = c64::new(0.0, 0.0);
    let a = Mat::<c64>::from_fn(2 * m, 2 * m, |i, j| {
        if i < m {
            if j == m + i {
                c64::new(1.0, 0.0)
            } else {
                zero
            }
        } else {
            let r = i - m;
            if j < m {
                -k[r][j] / mass[r]
            } else {
                let col = j - m;
                let mut c = c64::new(0.0, -1.0) * gc[r][col];
                if r == col {
                    c += c64::new(dashpots[r], 0.0);
                }
                -c / mass[r]
            }
        }
    });
    let evd = a.eigen().expect("small dense eigenproblem");
    let mut forward = Vec::new();
    let mut backward = Vec::new();
    for i in 0..2 * m {
        // the companion form's roots are good to the round-off of its largest root (the
        // shear branch, thousands of times the lowest): each is refined on Q(lambda) itself
        let l = refine_damped_root(k, mass, gc, dashpots, evd.S()[i]);
        let wave = DampedWave {
            frequency_rad_s: l.im.abs(),
            decay_rate: -l.re,
        };
        if l.im > 0.0 {
            backward.push(wave);
        } else if l.im < 0.0 {
            forward.push(wave);
        }
    }
    let by_frequency =
        |a: &DampedWave, b: &DampedWave| a.frequency_rad_s.total_cmp(&b.frequency_rad_s);
    forward.sort_by(by_frequency);
    backward.sort_by(by_frequency);
    DampedTravellingWaves { forward, backward }
}

/// Newton's method on `det Q(lambda) = 0`, `Q = lambda^2 M + lambda (C_d - j G_c) + K`: the
/// step is `1 / tr(Q^-1 dQ/dlambda)` (Jacobi's formula, `(det Q)' = det Q tr(Q^-1 Q')`).
fn refine_damped_root(
    k: &[Vec<c64>],
    mass: &[f64],
    gc: &[Vec<c64>],
    dashpots: &[f64],
    start: c64,
) -> c64 {
    type C = nalgebra::Complex<f64>;
    let m = mass.len();
    let c_entry = |i: usize, j: usize| {
        let mut c = c64::new(0.0, -1.0) * gc[i][j];
        if i == j {
            c += c64::new(dashpots[i], 0.0);
        }
        C::new(c.re, c.im)
    };
    let mut l = C::new(start.re, start.im);
    for _ in 0..30 {
        let q = nalgebra::DMatrix::<C>::from_fn(m, m, |i, j| {
            let diag = if i == j {
                l * l * mass[i]
            } else {
                C::new(0.0, 0.0)
            };
            diag + l * c_entry(i, j) + C::new(k[i][j].re, k[i][j].im)
        });
        let dq = nalgebra::DMatrix::<C>::from_fn(m, m, |i, j| {
            let diag = if i == j {
                l * (2.0 * mass[i])
            } else {
                C::new(0.0, 0.0)
            };
            diag + c_entry(i, j)
        });
        let Some(x) = q.lu().solve(&dq) else { break };
        let trace: C = (0..m).map(|i| x[(i, i)]).sum();
        if trace.norm() == 0.0 || !trace.norm().is_finite() {
            break;
        }
        let step = C::new(1.0, 0.0) / trace;
        l -= step;
        if step.norm() <= 1e-15 * l.norm() {
            break;
        }
    }
    c64::new(l.re, l.im)
}

/// The damped waves of order `n >= 1` of the shear-deformable rotating ring
/// ([`rotating_shear_deformable_order`]) on a foundation with viscous dashpots per unit area
/// `radial_damping` (c_3) and `tangential_damping` (c_theta), N s/m3, which turn with the
/// ring: in the co-rotating frame their forces are `-c_3 dw/dt`, `-c_theta dv/dt`
/// ("rotating damping", Genta, "Dynamics of Rotating Systems", Springer 2005, Sec. 4.6; the
/// paper's Section 2 foundation with its Eq. 23 dashpots), and the equation of the amplitudes
/// is `lambda^2 M + lambda (C_d - j G_c) + K = 0`, `C_d = diag(c_3, c_theta, 0)` (the
/// transformation to the complex amplitudes leaves a diagonal matrix unchanged).
pub fn rotating_shear_deformable_order_damped(
    ring: &RingModel,
    n: u32,
    shear_modulus: f64,
    shear_correction: f64,
    spin: f64,
    radial_damping: f64,
    tangential_damping: f64,
) -> DampedTravellingWaves {
    let (k, mass, gc) =
        shear_deformable_rotating_pencil(ring, n, shear_modulus, shear_correction, spin);
    damped_quadratic_roots(&k, &mass, &gc, &[radial_damping, tangential_damping, 0.0])
}

/// Bryan's factor `2 / (n^2 + 1)`: the rate, per unit spin, at which the pattern of a free
/// thin inextensional ring's standing wave lags the ring (module docs).
pub fn bryan_factor(n: u32) -> f64 {
    2.0 / ((n * n) as f64 + 1.0)
}

/// The pattern's lag rate per unit spin, `(omega_b - omega_f) / (2 n Omega)`, of the lowest
/// pair of an order.
pub fn precession_factor(waves: &TravellingWaves, n: u32, spin: f64) -> f64 {
    (waves.backward_rad_s[0] - waves.forward_rad_s[0]) / (2.0 * n as f64 * spin)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::analytical::ring::PretensionModel;

    fn free_ring(spin: f64, youngs: f64) -> RingModel {
        RingModel::new(
            0.3,
            0.01,
            youngs,
            1100.0,
            0.0,
            0.0,
            0.0,
            0.0,
            PretensionModel::Equilibrium,
            spin,
        )
    }

    #[test]
    fn without_spin_the_waves_are_the_stationary_roots() {
        let r = free_ring(0.0, 4.5e8);
        for n in 2..=6 {
            let w = rotating_order(&r, n, 0.0);
            let o = r.order(n);
            for (f, b) in w.forward_rad_s.iter().zip(&w.backward_rad_s) {
                assert!((f / b - 1.0).abs() < 1e-9);
            }
            assert!((w.forward_rad_s[0] / o.lower_rad_s - 1.0).abs() < 1e-9);
            assert!((w.forward_rad_s[1] / o.upper_rad_s - 1.0).abs() < 1e-9);
        }
    }

    #[test]
    fn without_dashpots_the_damped_waves_are_the_undamped_ones() {
        let r = free_ring(40.0, 4.5e8);
        let g = 4.5e8 / 2.0;
        for n in 2..=6 {
            let u = rotating_shear_deformable_order(&r, n, g, 5.0 / 6.0, 40.0);
            let d = rotating_shear_deformable_order_damped(&r, n, g, 5.0 / 6.0, 40.0, 0.0, 0.0);
            for (a, b) in u.forward_rad_s.iter().zip(&d.forward) {
                assert!(
                    (b.frequency_rad_s / a - 1.0).abs() < 1e-9,
                    "n {n}: {a} vs {b:?}"
                );
                assert!(b.decay_rate.abs() < 1e-9 * a, "n {n}");
            }
            for (a, b) in u.backward_rad_s.iter().zip(&d.backward) {
                assert!((b.frequency_rad_s / a - 1.0).abs() < 1e-9, "n {n}");
            }
        }
    }

    #[test]
    fn a_rigid_ring_on_dashpots_decays_as_one_degree_of_freedom() {
        // a nearly rigid ring on a foundation with equal radial and tangential constants: its
        // n = 1 branch is the rigid translation, the 1-DOF m x'' + c x' + k x = 0 per unit
        // area, which decays at sigma = c / 2m (any vibrations textbook)
        let (k, c) = (1e7, 2e3);
        let mut r = RingModel::new(
            0.3,
            0.01,
            4.5e8,
            1100.0,
            0.0,
            k,
            k,
            0.0,
            PretensionModel::Equilibrium,
            0.0,
        );
        r.membrane_stiffness *= 1e3;
        let d = rotating_shear_deformable_order_damped(&r, 1, 1e12, 5.0 / 6.0, 0.0, c, c);
        let m = r.mass_per_area();
        let low = d.forward[0];
        assert!(
            (low.decay_rate / (c / (2.0 * m)) - 1.0).abs() < 1e-6,
            "{low:?}"
        );
    }

    #[test]
    fn an_inextensible_free_ring_precesses_at_bryans_rate() {
        // inextensible: the membrane stiffness 1e3 times that of E h (the factor does not
        // depend on the bending stiffness)
        for n in 2..=8 {
            let spin = 0.05;
            let mut r = free_ring(spin, 4.5e8);
            r.membrane_stiffness *= 1e3;
            let k = precession_factor(&rotating_order(&r, n, spin), n, spin);
            assert!(
                (k / bryan_factor(n) - 1.0).abs() < 1e-4,
                "n {n}: {k} vs {}",
                bryan_factor(n)
            );
        }
    }
}
