//! The membrane sidewall (`sidewall.model = "membrane"`, issue 12 item 3): the default wall
//! properties with their sources, and the closed forms its verification tests check the finite
//! element model against.
//!
//! # The wall as a lamina
//!
//! A radial passenger tyre's sidewall is the carcass ply (cords running along the meridian, bead
//! to belt) embedded in sidewall rubber and lined with the inner liner. As a shell it is an
//! orthotropic lamina: stiff along the cords (the meridian), soft across them (around the
//! circumference, the rubber alone), and its bending stiffness comes from the rubber layers on
//! either side of the thin ply. The shell element takes it as an orthotropic membrane law
//! (`E_m` meridional, `E_theta` circumferential, `G` shear, `nu_m-theta`) and an isotropic
//! bending law (`E_b`, the rubber), both over the wall gauge `t`
//! ([`crate::element::shell::OrthotropicLamina`]).
//!
//! The figures below are order-of-magnitude values from general rubber and cord-rubber
//! composite knowledge; the books that tabulate them for a given tyre (Clark (ed.), *Mechanics
//! of Pneumatic Tires*, 1981, Ch. 1 and 7; Gent & Walter (eds.), *The Pneumatic Tire*, NHTSA
//! 2006, Ch. 2 and 5; Gent (ed.), *Engineering with Rubber*, 3rd ed. 2012, Ch. 1) were not
//! reachable from here, and the values have not been checked against them. They are meant to
//! be calibrated against the three measured modes, as the springs are (`tyrering calibrate`).
//!
//! # Closed forms
//!
//! - **The inflated toroidal membrane** (a shell of revolution whose meridian is a circular arc
//!   of radius `R_s` centred at the height `r_c`; Timoshenko & Woinowsky-Krieger, *Theory of
//!   Plates and Shells*, 2nd ed. 1959, Sec. 105 "toroidal shell"; Flügge, *Stresses in Shells*,
//!   2nd ed. 1973, Sec. 2.2.3): axial equilibrium of the zone between the widest point and the
//!   parallel circle at radius `r` gives `N_phi 2 pi r sin(phi) = p pi (r^2 - r_c^2)`, i.e.
//!
//!   ```text
//!     N_phi = p R_s (r + r_c) / (2 r),     N_theta = p R_s / 2
//!   ```
//!
//!   (the second from the normal equilibrium `N_phi / R_s + N_theta sin(phi) / r = p`).
//!   [`torus_meridional_tension`], [`torus_hoop_tension`].
//! - **Eq. 27** of the paper: the sidewall as a two-dimensional circular membrane of chord `h_s`
//!   and angle `theta_s`, `T_s = p h_s / (2 sin(theta_s / 2))`, which is `p R_s` for the chord
//!   `h_s = 2 R_s sin(theta_s / 2)`: the torus's `N_phi` at its widest point `r = r_c`.
//!   [`eq27_sidewall_tension`].
//! - **The end stiffness of a pressurized circular membrane** (two-dimensional, per unit
//!   length; the inextensible circular membrane of the paper's ref. [35] with the meridional
//!   stretch `T / Q_m` added): [`PressurizedArc`].

use std::f64::consts::PI;

/// Wall gauge t (m): the mass gauge of [`super::sidewall_mass::WALL_GAUGE`] (5 mm; passenger
/// car sidewalls are "about 5 mm", "typically 5 to 8 mm").
pub const THICKNESS: f64 = super::sidewall_mass::WALL_GAUGE;

/// Small-strain shear modulus G of a carbon-black filled sidewall compound (Pa). Filled
/// vulcanizates have shear moduli of about 0.5 to 2 MPa (Gent, *Engineering with Rubber*,
/// Ch. 1, not checked here); a soft, flex-resistant sidewall compound sits low: 1.0 MPa.
pub const RUBBER_SHEAR_MODULUS: f64 = 1.0e6;

/// Young's modulus of the sidewall rubber E = 3 G (Pa): rubber is nearly incompressible
/// (nu -> 1/2, E = 2 G (1 + nu)). Used for the circumferential membrane modulus (across the
/// cords the ply is rubber) and for the bending modulus (the rubber layers outside the ply).
pub const RUBBER_MODULUS: f64 = 3.0 * RUBBER_SHEAR_MODULUS;

/// Meridional membrane modulus E_m of the wall (Pa), smeared over [`THICKNESS`]: one
/// polyester carcass ply, rule of mixtures `E_m = phi E_cord + (1 - phi) E_rubber`. A 1100
/// dtex x 2 polyester cord has 0.22 g/m of fibre, a solid section of 0.22e-3 / 1380 = 1.6e-7
/// m2, and a modulus of about 4 GPa on that section; at about 100 cords per dm (1000 per m of
/// circumference) the ply has 1.6e-4 m2 of cord per m, `phi = 1.6e-4 / t = 0.032` of the wall:
/// `E_m = 0.032 x 4e9 + 0.968 x 3e6 = 1.3e8` Pa. At the inflation tension (about 2e4 N/m) the
/// meridian stretches by 3 %; the paper's ref. [35] idealizes it as inextensible. The cord
/// figures are general cord-rubber knowledge, not checked against Clark (1981) or Gent &
/// Walter (2006) here: the weakest of the defaults, to be calibrated.
pub const MERIDIONAL_MODULUS: f64 = 1.3e8;

/// Major Poisson's ratio nu_m-theta (-): the circumferential contraction of the wall under a
/// meridional stress; the rubber (nearly incompressible) controls it across the cords, 0.45 as
/// the treadband's (Table 3).
pub const POISSON_RATIO: f64 = 0.45;

/// Loss factor of the wall (-): the treadband's 0.15 (Table 3) is that of the tread and belt
/// compounds; sidewall compounds are formulated for low hysteresis, tan delta about 0.1 at room
/// temperature and 10-100 Hz (general rubber compounding knowledge, not checked here).
pub const LOSS_FACTOR: f64 = 0.1;

/// Meridional membrane tension of the inflated toroidal membrane at radius `r` (N/m), module
/// docs: `N_phi = p R_s (r + r_c) / (2 r)`.
pub fn torus_meridional_tension(pressure: f64, arc_radius: f64, centre_radius: f64, r: f64) -> f64 {
    pressure * arc_radius * (r + centre_radius) / (2.0 * r)
}

/// Hoop membrane tension of the inflated toroidal membrane (N/m), module docs: `p R_s / 2`.
pub fn torus_hoop_tension(pressure: f64, arc_radius: f64) -> f64 {
    0.5 * pressure * arc_radius
}

/// The sidewall tension of Eq. 27 (N/m): `T_s = p h_s / (2 sin(theta_s / 2))`.
pub fn eq27_sidewall_tension(pressure: f64, sidewall_height: f64, arc_angle: f64) -> f64 {
    pressure * sidewall_height / (2.0 * (0.5 * arc_angle).sin())
}

/// A two-dimensional circular membrane under pressure `p` between a fixed end A and an end B
/// (per unit length normal to its plane): the paper's ref. [35] sidewall, with the meridional
/// stretch.
///
/// A membrane without bending stiffness under a uniform pressure carries a uniform tension
/// `T`, and normal equilibrium makes it a circular arc of radius `R = T / p`. With the chord
/// `c = |B - A|`, the angle `theta` and the stretched length `L = L_0 (1 + T / Q_m)` (`Q_m`
/// the membrane stiffness along the meridian, N/m):
///
/// ```text
///   L = R theta,   c = 2 R sin(theta / 2),   T = p R
/// ```
///
/// fix `R(c)` and `theta(c)`. The force the membrane exerts on B is `T` along its tangent at
/// B, which makes the angle `theta/2` with the chord: in the frame `(e_c, e_n)` (`e_c` from A
/// to B, `e_n` normal to the chord towards the bulge),
/// `F = T (-cos(theta/2) e_c + sin(theta/2) e_n)`. The stiffness `K = -dF/dx_B`: moving B
/// along the chord changes `T` and `theta`; moving it across rotates the arc about A by
/// `delta / c` and `F` with it:
///
/// ```text
///   K_cc = d(T cos(theta/2))/dc,   K_nc = -d(T sin(theta/2))/dc,
///   K_cn = T sin(theta/2) / c,     K_nn = T cos(theta/2) / c
/// ```
///
/// (`K_ij` the force component `i` per displacement component `j`; not symmetric, as the
/// stiffness of an open pressure-loaded surface need not be).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PressurizedArc {
    /// Pressure p (Pa), on the concave side.
    pub pressure: f64,
    /// Unstretched length L_0 (m).
    pub length: f64,
    /// Meridional membrane stiffness Q_m (N/m); `f64::INFINITY` for the inextensible membrane.
    pub membrane_stiffness: f64,
    /// How the tension follows the stretch.
    pub law: StretchLaw,
}

/// The membrane's tension-stretch law (plane strain, `lambda = L / L_0`).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum StretchLaw {
    /// `T = Q_m (lambda - 1)`.
    Linear,
    /// Saint Venant-Kirchhoff, the shell element's: the second Piola-Kirchhoff resultant
    /// `S = Q_m (lambda^2 - 1) / 2` per reference length, the true tension `T = lambda S`
    /// (Bathe, *Finite Element Procedures*, 2nd ed., Sec. 6.6).
    SaintVenantKirchhoff,
}

impl PressurizedArc {
    /// The stretch under tension `T`.
    fn stretch(&self, tension: f64) -> f64 {
        if self.membrane_stiffness.is_infinite() {
            return 1.0;
        }
        let x = tension / self.membrane_stiffness;
        match self.law {
            StretchLaw::Linear => 1.0 + x,
            StretchLaw::SaintVenantKirchhoff => {
                // lambda^3 - lambda - 2 x = 0 by Newton from 1 + x
                let mut l = 1.0 + x;
                for _ in 0..50 {
                    l -= (l * l * l - l - 2.0 * x) / (3.0 * l * l - 1.0);
                }
                l
            }
        }
    }

    /// Radius R (m) and angle theta (rad) of the arc over chord `c` (m): `R theta = L_0
    /// lambda(p R)` fixes `R(theta)` (bisection on R), and `c(theta) = 2 R(theta) sin(theta/2)`
    /// falls monotonically from the straight string (bisection on theta).
    pub fn shape(&self, chord: f64) -> (f64, f64) {
        let radius = |theta: f64| {
            // g(R) = R theta - L_0 lambda(p R), increasing from R = 0 where it is -L_0 lambda(0)
            let (mut lo, mut hi) = (0.0, 1.0);
            while hi * theta - self.length * self.stretch(self.pressure * hi) < 0.0 && hi < 1e9 {
                hi *= 2.0;
            }
            for _ in 0..200 {
                let mid = 0.5 * (lo + hi);
                if mid * theta - self.length * self.stretch(self.pressure * mid) < 0.0 {
                    lo = mid;
                } else {
                    hi = mid;
                }
            }
            0.5 * (lo + hi)
        };
        let chord_of = |theta: f64| 2.0 * radius(theta) * (0.5 * theta).sin();
        let (mut lo, mut hi) = (1e-6, 2.0 * PI - 1e-9);
        for _ in 0..200 {
            let mid = 0.5 * (lo + hi);
            if chord_of(mid) > chord {
                lo = mid;
            } else {
                hi = mid;
            }
        }
        let theta = 0.5 * (lo + hi);
        (radius(theta), theta)
    }

    /// The force on B in the chord frame `[F_c, F_n]` (N/m) for chord `c`.
    pub fn end_force(&self, chord: f64) -> [f64; 2] {
        let (r, theta) = self.shape(chord);
        let t = self.pressure * r;
        [-t * (0.5 * theta).cos(), t * (0.5 * theta).sin()]
    }

    /// The stiffness `[[K_cc, K_cn], [K_nc, K_nn]]` (N/m2) of end B in the chord frame at
    /// chord `c` (the chord derivatives by a central difference of the exact shape, step
    /// 1e-6 c).
    pub fn end_stiffness(&self, chord: f64) -> [[f64; 2]; 2] {
        let h = 1e-6 * chord;
        let (fp, fm) = (self.end_force(chord + h), self.end_force(chord - h));
        let (r, theta) = self.shape(chord);
        let t = self.pressure * r;
        [
            [
                -(fp[0] - fm[0]) / (2.0 * h),
                t * (0.5 * theta).sin() / chord,
            ],
            [
                -(fp[1] - fm[1]) / (2.0 * h),
                t * (0.5 * theta).cos() / chord,
            ],
        ]
    }
}

/// Natural frequencies (Hz) of the inflated wall as a tensioned meridional string: the wall
/// between a still bead and a still belt edge, of length `L` along its meridian, mass `mu` per
/// unit area and meridional tension `T` (N/m), vibrating normal to itself with `k`
/// half-waves across the arc:
///
/// ```text
///   f_k = k / (2 L) sqrt(T / mu)
/// ```
///
/// (the taut string, Rayleigh, *The Theory of Sound*, Vol. 1, 2nd ed. 1894, Sec. 123; a
/// membrane strip with no hoop tension, the radial carcass's `N_theta ~ 0`, has the same
/// frequencies at every circumferential order `n` as long as its bending `D (n/r)^4` stays
/// below `T (k pi / L)^2`). With `T = T_s` of Eq. 27 (`p R_s` on the Fig. 8 arc) it is the
/// closed form the membrane model's wall modes are compared with in docs/sidewall.md. On a
/// curved arc whose meridian does not stretch, the single half-wave `k = 1` changes the
/// arc's length and is pushed up by the meridional stiffness (the inextensible arch: its
/// lowest modes are the antisymmetric ones, Timoshenko, Young & Weaver, *Vibration Problems
/// in Engineering*, 4th ed. 1974, Sec. 5.13), so a stiff wall's lowest wall modes sit near
/// `k = 2`.
pub fn meridional_string_frequency(
    tension: f64,
    mass_per_area: f64,
    meridian_length: f64,
    half_waves: u32,
) -> f64 {
    f64::from(half_waves) / (2.0 * meridian_length) * (tension / mass_per_area).sqrt()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn eq27_is_p_times_the_arc_radius_for_the_chord() {
        let (p, rs, th): (f64, f64, f64) = (2.2e5, 0.09, 1.1);
        let chord = 2.0 * rs * (0.5 * th).sin();
        assert!((eq27_sidewall_tension(p, chord, th) / (p * rs) - 1.0).abs() < 1e-14);
        assert!((torus_meridional_tension(p, rs, 0.25, 0.25) / (p * rs) - 1.0).abs() < 1e-14);
    }

    #[test]
    fn string_frequency_of_a_textbook_string() {
        // a 0.65 m string of 1 g/m under 70 N: 1/(2 x 0.65) sqrt(70 / 1e-3) = 203.52 Hz, and
        // its overtones are harmonic
        let f1 = meridional_string_frequency(70.0, 1e-3, 0.65, 1);
        assert!((f1 - 203.5193).abs() < 1e-3, "{f1}");
        assert!((meridional_string_frequency(70.0, 1e-3, 0.65, 3) / f1 - 3.0).abs() < 1e-14);
    }

    #[test]
    fn inextensible_arc_shape_and_a_half_circle() {
        // a half circle: c = 2R, L = pi R
        let arc = PressurizedArc {
            pressure: 1e5,
            length: PI * 0.05,
            membrane_stiffness: f64::INFINITY,
            law: StretchLaw::Linear,
        };
        let (r, th) = arc.shape(0.1);
        assert!((r - 0.05).abs() < 1e-10 && (th - PI).abs() < 1e-8);
        // at a half circle the end force is normal to the chord: F = T e_n, and K_cn = T / c
        let f = arc.end_force(0.1);
        assert!(f[0].abs() < 1e-3 && (f[1] - 5e3).abs() < 1e-3);
        let k = arc.end_stiffness(0.1);
        assert!((k[0][1] - 5e3 / 0.1).abs() < 1e-6);
    }
}
