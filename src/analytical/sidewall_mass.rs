//! The sidewall's mass from the tyre's construction, and how it splits between the ring edge
//! and the rim.
//!
//! The paper does not give the sidewall mass; it only says that "half of the sidewall mass is
//! assigned to both the treadband ring and the wheel rim" (Section 3.3). This module estimates
//! it from the geometry the model already has and a few construction figures:
//!
//! 1. **The sidewall wall** (sidewall rubber, carcass ply, inner liner) is a shell of revolution
//!    on the circular arc of Fig. 8 (the inflated sidewall as a circular membrane, Eqs. 26-27):
//!    the arc from the bead heel `(y_b, r_b)` to the treadband edge `(b/2, R_out - h)` whose
//!    widest point lies on `|y| = W/2` (the same arc as the cavity's sidewall,
//!    [`crate::mesh::cavity`]). Its radius `R_s` and angle `theta_s` follow in closed form
//!    ([`SidewallArc::through`]); its mass is `rho_w t_w A` with the area of the surface of
//!    revolution (Pappus-Guldinus) `A = 2 pi int r ds = 2 pi R_s [r_c theta_s - R_s (cos phi_1 -
//!    cos phi_0)]`.
//! 2. **The beads**: the steel wire bundle (mass per unit length times the bead circumference)
//!    and the apex (bead filler), a rubber ring of cross-section `A_apex`.
//!
//! The figures and their sources are the `const`s below. What could *not* be checked here:
//! Gent & Walter (eds.), *The Pneumatic Tire* (NHTSA, 2006), and Clark (ed.), *Mechanics of
//! Pneumatic Tires* (1981), were not reachable; the numbers are from the public sources named
//! at each constant and cross-checked against the published material shares of a passenger tyre
//! (see `docs/sidewall.md`).
//!
//! # The split (kinetic-energy-consistent lumping)
//!
//! The beads sit on the rim: all their mass goes to the bead seats. The wall spans from the
//! bead (moving with the rim, `u_b`) to the ring edge (`u_r`). With the displacement varying
//! linearly in arc length `s` along the wall, `u(s) = u_b (1 - s/L) + u_r s/L`, its kinetic
//! energy is `T = 1/2 int mu(s) u(s)^2 ds` with the mass per unit arc length `mu = rho_w t_w
//! 2 pi r(s)`. In the tyre modes below 300 Hz the rim hardly moves (`u_b ~ 0`), and then
//! `T = 1/2 m_ring u_r^2` exactly with
//!
//! ```text
//!   m_ring = int mu(s) (s/L)^2 ds                      (Rayleigh's effective mass of a spring)
//! ```
//!
//! which is `m_w / 3` for a uniform wall: Rayleigh's correction for the mass of a spring
//! (Rayleigh, *The Theory of Sound*, Vol. 1, 2nd ed. 1894, Sec. 156; Thomson & Dahleh, *Theory
//! of Vibration with Applications*, 5th ed., Sec. 2.5). The rest, `m_w - m_ring`, goes to the
//! rim so that the total mass (and with it every rigid-body inertia, the spindle's mass line)
//! stays exact. The lumping is exact for `u_b = 0` and for a rigid translation; for a mode that
//! moves the rim alone it puts `m_w - m_ring` (about 2 m_w / 3) on the rim where the kinetic
//! energy would want `m_w / 3` (the wall is then a spring hanging from the rim): an
//! overestimate of about `m_w / 3` ~ 0.3 kg against the rim's 4 kg.

use std::f64::consts::TAU;

/// Mean gauge of the sidewall wall t_w (m): sidewall rubber + carcass ply + inner liner, from
/// the bead heel to the belt edge. Passenger car sidewalls are "about 5 mm" (tread 13 mm) and
/// "typically 5 to 8 mm" thick (public tyre Q&A pages, us.ok.com "How thick is the sidewall of
/// a car tire?", taourl.com read-919528); 5 mm takes the thin end for a 55-series tyre. The
/// weakest figure of the estimate: the wall mass scales with it.
pub const WALL_GAUGE: f64 = 0.005;

/// Density of the sidewall wall rho_w (kg/m3). Rule of mixtures for a carbon-black filled
/// sidewall compound (100 phr NR/BR at 920 kg/m3, 50 phr carbon black at 1800, 5 phr ZnO at
/// 5600, 10 phr oil at 920, 5 phr curatives at ~1000: 170 / 152.8 = 1113 kg/m3; the sidewall
/// recipe of the Scrap Tire Management Council table, p2infohouse.org ref 11/10504, has this
/// make-up), raised to 1150 for the polyester carcass cords (1380 kg/m3) and the halobutyl
/// liner (~1150-1200) that make up part of the wall.
pub const WALL_DENSITY: f64 = 1150.0;

/// Steel bead wire per unit length of one bead bundle (kg/m). A P195/75R14 passenger tyre of
/// about 21 lb carries "1 pound of steel bead wire" (Tire Information World, "Tire
/// components"): 0.2268 kg per bead over the 14 in bead circumference pi x 0.3556 m = 1.117 m,
/// 0.203 kg/m (a 25.9 mm2 steel section, e.g. 5 x 5 wires of 1.15 mm). A 205/55R16 (load index
/// 91) carries the load of a P195/75R14 (index 92), so its bead bundle needs the same section.
pub const BEAD_WIRE_MASS_PER_LENGTH: f64 = 0.2268 / (std::f64::consts::PI * 0.3556);

/// Height of the bead bundle's centre above the bead seat (m): half a 5-row bundle of 1.15 mm
/// wires with its rubber insulation (~6 mm), so the bead ring radius is `r_b + 0.003`.
pub const BEAD_CENTRE_ABOVE_SEAT: f64 = 0.003;

/// Cross-section of one apex (bead filler) A_apex (m2): a triangle of 25 mm height and 6 mm
/// base. Cross-check: the apex is 5.0 % and the sidewall compound 21.9 % of the rubber of a
/// radial passenger tyre (Scrap Tire Management Council, "Rubber weight by tire component",
/// p2infohouse.org ref 11/10504), a ratio of 0.23; this section gives 0.23 kg against about
/// 1.1 kg of sidewall compound (60 % of the 1.9 kg wall), 0.21.
pub const APEX_SECTION: f64 = 0.5 * 0.025 * 0.006;

/// Density of the apex compound (kg/m3): a hard, highly filled compound (80-90 phr carbon
/// black) by the rule of mixtures of [`WALL_DENSITY`]: 1200 kg/m3.
pub const APEX_DENSITY: f64 = 1200.0;

/// One sidewall's circular arc of Fig. 8 in the `(y, r)` half-plane: through the bead heel and
/// the treadband edge, tangent to `|y| = W/2` at its widest point.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SidewallArc {
    /// Arc radius R_s (m), Fig. 8.
    pub radius: f64,
    /// Radius (r coordinate) of the arc's centre r_c (m): the height of the widest point.
    pub centre_radius: f64,
    /// Angle from the widest point to the bead end, phi_0 < 0 (rad).
    pub phi_bead: f64,
    /// Angle from the widest point to the ring end, phi_1 > 0 (rad).
    pub phi_ring: f64,
}

impl SidewallArc {
    /// The arc through `bead` and `ring_edge` (`[|y|, r]`, m) whose widest point lies on
    /// `|y| = half_width`: `None` when no such arc exists (an end point at or beyond the
    /// section width, or the widest point outside the arc).
    ///
    /// A circle tangent to `|y| = W/2` at height `r_c` has its centre at `|y| = W/2 - R_s`; a
    /// point at distance `d = W/2 - |y|` from that line and height `r` lies on it when
    /// `R_s = (d^2 + (r - r_c)^2) / (2 d)`. Equating `R_s` for both end points gives the
    /// quadratic `(d_b - d_r) r_c^2 - 2 (d_b r_r - d_r r_b) r_c + d_b (d_r^2 + r_r^2) - d_r
    /// (d_b^2 + r_b^2) = 0`, whose root between `r_b` and `r_r` is the arc's.
    pub fn through(bead: [f64; 2], ring_edge: [f64; 2], half_width: f64) -> Option<SidewallArc> {
        let (d_b, r_b) = (half_width - bead[0].abs(), bead[1]);
        let (d_r, r_r) = (half_width - ring_edge[0].abs(), ring_edge[1]);
        if !(d_b > 0.0 && d_r > 0.0 && r_r > r_b) {
            return None;
        }
        let a = d_b - d_r;
        let bq = -2.0 * (d_b * r_r - d_r * r_b);
        let cq = d_b * (d_r * d_r + r_r * r_r) - d_r * (d_b * d_b + r_b * r_b);
        let inside = |rc: f64| rc > r_b && rc < r_r;
        let r_c = if a.abs() < 1e-15 * (d_b + d_r) {
            -cq / bq
        } else {
            let disc = bq * bq - 4.0 * a * cq;
            if disc < 0.0 {
                return None;
            }
            let s = disc.sqrt();
            let roots = [(-bq + s) / (2.0 * a), (-bq - s) / (2.0 * a)];
            *roots.iter().find(|&&rc| inside(rc))?
        };
        if !inside(r_c) {
            return None;
        }
        let radius = (d_r * d_r + (r_r - r_c).powi(2)) / (2.0 * d_r);
        let phi = |d: f64, r: f64| (r - r_c).atan2(radius - d);
        Some(SidewallArc {
            radius,
            centre_radius: r_c,
            phi_bead: phi(d_b, r_b),
            phi_ring: phi(d_r, r_r),
        })
    }

    /// The angle the arc subtends, theta_s (rad), Fig. 8 and Eq. 27.
    pub fn angle(&self) -> f64 {
        self.phi_ring - self.phi_bead
    }

    /// Arc length L = R_s theta_s (m).
    pub fn length(&self) -> f64 {
        self.radius * self.angle()
    }

    /// Radius r of the point at angle `phi` (m).
    pub fn r_at(&self, phi: f64) -> f64 {
        self.centre_radius + self.radius * phi.sin()
    }

    /// Area of the surface of revolution of the arc about the spin axis (m2), Pappus-Guldinus:
    /// `2 pi int r ds = 2 pi R_s [r_c theta_s - R_s (cos phi_1 - cos phi_0)]`.
    pub fn surface_area(&self) -> f64 {
        let rs = self.radius;
        TAU * rs
            * (self.centre_radius * self.angle() - rs * (self.phi_ring.cos() - self.phi_bead.cos()))
    }

    /// Kinetic-energy-consistent share of a uniform-gauge wall's mass at the ring edge,
    /// `int r(s) (s/L)^2 ds / int r(s) ds` (module docs), by composite Simpson quadrature over
    /// 512 intervals of the arc angle (error below 1e-12 on the half circle of the tests).
    pub fn ring_share(&self) -> f64 {
        let n = 512;
        let (mut num, mut den) = (0.0, 0.0);
        for k in 0..=n {
            let t = k as f64 / n as f64;
            let w = if k == 0 || k == n {
                1.0
            } else if k % 2 == 1 {
                4.0
            } else {
                2.0
            };
            let r = self.r_at(self.phi_bead + t * self.angle());
            num += w * r * t * t;
            den += w * r;
        }
        num / den
    }
}

/// The construction estimate of the mass outside the treadband ring (both sides).
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct SidewallMassEstimate {
    /// Both sidewall walls, rho_w t_w A (kg).
    pub wall: f64,
    /// Both bead wire bundles (kg).
    pub bead_wire: f64,
    /// Both apexes (kg).
    pub apex: f64,
    /// Kinetic-energy-consistent share of the wall mass at the ring edges (-).
    pub ring_share: f64,
    /// Arc radius R_s (m) of the `y > 0` side.
    pub arc_radius: f64,
    /// Arc angle theta_s (deg) of the `y > 0` side.
    pub arc_angle_deg: f64,
    /// Arc length (m) of the `y > 0` side.
    pub arc_length: f64,
}

impl SidewallMassEstimate {
    /// Bead mass (wire + apex, both sides), all on the rim (kg).
    pub fn beads(&self) -> f64 {
        self.bead_wire + self.apex
    }

    /// Everything outside the treadband ring: walls + beads (kg).
    pub fn total(&self) -> f64 {
        self.wall + self.beads()
    }
}

/// The estimate for the two sidewalls `arcs` (left, right) with the bead heels at radius
/// `bead_radius` (m), from [`WALL_GAUGE`], [`WALL_DENSITY`], [`BEAD_WIRE_MASS_PER_LENGTH`],
/// [`APEX_SECTION`] and [`APEX_DENSITY`].
pub fn estimate(arcs: [SidewallArc; 2], bead_radius: f64) -> SidewallMassEstimate {
    let areas = arcs.map(|a| a.surface_area());
    let wall_masses = areas.map(|a| WALL_DENSITY * WALL_GAUGE * a);
    let wall = wall_masses[0] + wall_masses[1];
    let ring_share = if wall > 0.0 {
        (wall_masses[0] * arcs[0].ring_share() + wall_masses[1] * arcs[1].ring_share()) / wall
    } else {
        1.0 / 3.0
    };
    let bead_circumference = TAU * (bead_radius + BEAD_CENTRE_ABOVE_SEAT);
    SidewallMassEstimate {
        wall,
        bead_wire: 2.0 * BEAD_WIRE_MASS_PER_LENGTH * bead_circumference,
        apex: 2.0 * APEX_DENSITY * APEX_SECTION * bead_circumference,
        ring_share,
        arc_radius: arcs[1].radius,
        arc_angle_deg: arcs[1].angle().to_degrees(),
        arc_length: arcs[1].length(),
    }
}

/// Mass of the treadband ring rho h b 2 pi R (kg), R the mid-surface radius (Table 3).
pub fn treadband_mass(density: f64, thickness: f64, width: f64, mid_radius: f64) -> f64 {
    density * thickness * width * TAU * mid_radius
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_half_circle_arc_has_the_textbook_length_area_and_share() {
        // bead and ring end on |y| = 0 with W/2 = R: a half circle of radius R centred on
        // (0, r_c): length pi R, area 2 pi R * pi r_c (Pappus: centroid at r_c), and the
        // share int (r_c + R sin phi) (t)^2 / int r with t = (phi + pi/2)/pi.
        let (rc, r) = (0.25, 0.05);
        let a = SidewallArc::through([0.0, rc - r], [0.0, rc + r], r).unwrap();
        assert!((a.radius - r).abs() < 1e-12);
        assert!((a.centre_radius - rc).abs() < 1e-12);
        assert!((a.length() - std::f64::consts::PI * r).abs() < 1e-12);
        let pappus = TAU * rc * std::f64::consts::PI * r;
        assert!((a.surface_area() / pappus - 1.0).abs() < 1e-12);
        // int_0^1 (rc + R sin(pi t - pi/2)) t^2 dt = rc/3 - R int cos(pi t) t^2 dt
        //   = rc/3 + R * 2/pi^2;  int_0^1 r dt = rc
        let pi2 = std::f64::consts::PI.powi(2);
        let share = (rc / 3.0 + r * 2.0 / pi2) / rc;
        assert!((a.ring_share() - share).abs() < 1e-9, "{}", a.ring_share());
    }

    #[test]
    fn no_arc_when_an_end_lies_beyond_the_section_width() {
        assert!(SidewallArc::through([0.11, 0.2], [0.09, 0.3], 0.1025).is_none());
        assert!(SidewallArc::through([0.08, 0.3], [0.09, 0.2], 0.1025).is_none());
    }
}
