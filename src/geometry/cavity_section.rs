//! The tyre air cavity's cross-section in the `(r, y)` half-plane and a structured
//! (transfinite / Coons-patch) quad mesh of it (Section 3.4 and Fig. 6 of the paper). Plain
//! 2-D geometry: `config::validate` checks a configured cavity with it, and
//! [`crate::mesh::cavity`] revolves the quad mesh into the 3-D hex8 mesh.
//!
//! # Geometry (half-plane `theta = const`, `r` up, `y` to the right)
//!
//! ```text
//!   r                 ring  (treadband inner surface, r = R_out - h, |y| <= b/2)
//!   ^       (-b/2, r_t) o==============================o (b/2, r_t)
//!   |                  (                                )
//!   |   sidewall arc  (  <- bulges axially out to        )  sidewall arc (rigid)
//!   |   (rigid)       |      |y| = W/2 (section width)   |
//!   |                  \                                /
//!   |      bead point   o----.                    .----o   bead point (rim profile end)
//!   |     (y_0, r_0)          \__________________/          (y_n, r_n)
//!   |                        rim (outer profile, polyline: bead seats + drop-centre well)
//!   +------------------------------------------------------------------> y   (spin axis)
//! ```
//!
//! * `ring`: the treadband's inner surface `r_t = R_out - h` for `-b/2 <= y <= b/2`. The ring
//!   shell mesh ([`crate::mesh::ring`]) sits at the mid-surface `R_out - h/2`, i.e. `h/2` outside
//!   this surface; the coupling ([`crate::assembly::coupling`]) bridges the offset.
//! * `rim`: the wheel rim's outer profile, a polyline `r(y)` with `y` strictly increasing from
//!   one bead point to the other ([`RimProfile`]). Its end points are where the tyre beads
//!   sit on the rim (the bead heels, at the foot of the flanges).
//! * `sidewall`: two circular arcs, each from a ring edge to a bead point, bulging axially out
//!   to `|y| = W/2` (the section width) as the inflated sidewall of Fig. 8 (a circular
//!   membrane section, Eqs. 26-27). They are acoustically rigid (Section 3.4). A
//!   [`SidewallProfile::Straight`] wall gives the textbook annular cavity of rectangular
//!   cross-section (the [`CavityCrossSection::rectangular`] constructor).
//!
//! # Mesh
//!
//! The cross-section is one four-sided patch: bottom = rim, top = ring, left/right =
//! sidewall arcs. The `axial_elements` bottom divisions are distributed over the rim polyline's
//! segments in proportion to their length (at least one each, so every polyline vertex is a
//! node and the profile is represented exactly); the ring (top) nodes take the same
//! normalized arc-length parameters, the arcs are divided uniformly in angle; interior nodes
//! follow the discrete transfinite (Coons) interpolation (Gordon & Hall 1973, "Construction of
//! curvilinear co-ordinate systems and applications to mesh generation", Int. J. Numer. Meth.
//! Eng. 7):
//!
//! ```text
//!   x(u, v) = (1 - v) B(u) + v T(u) + (1 - u) L(v) + u R(v)
//!             - (1-u)(1-v) B(0) - u (1-v) B(1) - (1-u) v T(0) - u v T(1)
//! ```
//!

use std::f64::consts::TAU;

/// Bead seat radius of a 16 in rim, `16 * 0.0254 / 2` (m) (ETRTO / ISO 4000-2 nominal rim
/// diameter).
pub const RIM_16IN_BEAD_SEAT_RADIUS: f64 = 0.2032;
/// Half the width between the flanges of a 6.5 in rim, `6.5 * 0.0254 / 2` (m).
pub const RIM_6_5IN_HALF_WIDTH: f64 = 0.08255;
/// Height of a J flange above the bead seat (m) (ETRTO J contour). The flanges are covered by
/// the tyre beads and are not part of the cavity boundary; the value documents the default.
pub const RIM_J_FLANGE_HEIGHT: f64 = 0.0175;
/// Depth of the simplified drop-centre well below the bead seats (m).
pub const RIM_DEFAULT_WELL_DEPTH: f64 = 0.017;

/// Invalid cavity geometry or discretization.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum CavityError {
    /// A size that must be positive and finite.
    #[error("cavity {field} = {value} must be positive and finite (m)")]
    NotPositive {
        /// Which value.
        field: &'static str,
        /// The value.
        value: f64,
    },
    /// A coordinate that is not finite.
    #[error("rim profile point {index} = {point:?} is not finite")]
    NotFinite {
        /// Point index.
        index: usize,
        /// (y, r).
        point: [f64; 2],
    },
    /// The rim polyline needs at least two points.
    #[error("the rim profile has {count} points; it needs at least 2 (one per bead point)")]
    TooFewRimPoints {
        /// How many were given.
        count: usize,
    },
    /// The rim polyline must run in strictly increasing y.
    #[error("rim profile point {index} has y = {y} m, not greater than the previous point's; give the profile as r(y) from the y < 0 bead to the y > 0 bead")]
    RimNotIncreasing {
        /// Point index.
        index: usize,
        /// Its y.
        y: f64,
    },
    /// A rim point at or above the treadband's inner surface, or at a non-positive radius.
    #[error("rim profile point {index} has r = {r} m, outside (0, {tread_inner_radius}) m: the rim must lie below the treadband inner surface r = R_out - h")]
    RimOutsideCavity {
        /// Point index.
        index: usize,
        /// Its radius.
        r: f64,
        /// R_out - h.
        tread_inner_radius: f64,
    },
    /// The circular sidewall cannot reach the section width between its end points.
    #[error("the {side} sidewall arc from the ring edge (y = {ring_edge_y} m) to the bead point (y = {bead_y} m) cannot bulge out to |y| = W/2 = {half_width} m: the section width must exceed both the treadband width and the bead spacing, and the arc's widest point must lie between its end points")]
    SidewallCannotBulge {
        /// "left" (y < 0) or "right".
        side: &'static str,
        /// y of the ring edge.
        ring_edge_y: f64,
        /// y of the bead point.
        bead_y: f64,
        /// W / 2.
        half_width: f64,
    },
    /// A count out of range.
    #[error(
        "cavity {field} = {value} is out of range: it must be a whole number from {min} to {max}"
    )]
    CountOutOfRange {
        /// Which count.
        field: &'static str,
        /// The value.
        value: usize,
        /// Minimum.
        min: usize,
        /// Maximum.
        max: usize,
    },
    /// Fewer axial cells than rim polyline segments.
    #[error("axial_elements = {axial_elements} is less than the {segments} segments of the rim profile: each segment needs at least one element")]
    TooFewAxialElements {
        /// Given.
        axial_elements: usize,
        /// Needed.
        segments: usize,
    },
    /// The sweep angle must be in (0, 2 pi].
    #[error("cavity sweep angle {value} rad must be in (0, 2 pi]")]
    BadSweep {
        /// Given.
        value: f64,
    },
    /// The transfinite mesh folded over.
    #[error("cross-section cell (axial {axial}, radial {radial}) is inverted or degenerate (signed area {area:.3e} m2): the cross-section is too distorted for a single Coons patch; change the rim profile or the element counts")]
    InvertedCell {
        /// Axial index.
        axial: usize,
        /// Radial index.
        radial: usize,
        /// Signed corner area.
        area: f64,
    },
}

/// The wheel rim's outer profile as seen by the air: a polyline of `(y, r)` points (m) with
/// `y` strictly increasing, from the bead point at `y < 0` to the one at `y > 0`.
#[derive(Debug, Clone, PartialEq)]
pub struct RimProfile {
    /// `(y, r)` points (m).
    pub points: Vec<[f64; 2]>,
}

impl RimProfile {
    /// A simplified steel 6.5Jx16 rim (the paper's 16 in steel wheel, Section 3.1): bead seats
    /// at the 16 in bead-seat radius 0.2032 m from the flanges (|y| = 0.08255 m, 6.5 in apart)
    /// inwards to |y| = 0.0575 m, walls down to a symmetric drop-centre well 17 mm deep for
    /// |y| <= 0.0425 m. The 17.5 mm J flanges are covered by the beads and not part of the air's
    /// boundary. Bead-seat taper (5 deg), humps and the well's usual offset are left out.
    ///
    /// ```text
    ///   r = 0.2032  o-------o                       o-------o
    ///                        \                     /
    ///   r = 0.1862            o-------------------o
    ///           y = -0.08255 -0.0575 -0.0425  0.0425  0.0575  0.08255
    /// ```
    pub fn steel_6_5jx16() -> RimProfile {
        let r_seat = RIM_16IN_BEAD_SEAT_RADIUS;
        let r_well = r_seat - RIM_DEFAULT_WELL_DEPTH;
        let y_bead = RIM_6_5IN_HALF_WIDTH;
        RimProfile {
            points: vec![
                [-y_bead, r_seat],
                [-0.0575, r_seat],
                [-0.0425, r_well],
                [0.0425, r_well],
                [0.0575, r_seat],
                [y_bead, r_seat],
            ],
        }
    }

    /// A flat rim `r = radius` for `|y| <= half_width`.
    pub fn flat(radius: f64, half_width: f64) -> RimProfile {
        RimProfile {
            points: vec![[-half_width, radius], [half_width, radius]],
        }
    }
}

/// Shape of the two (rigid) sidewalls in the cross-section.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum SidewallProfile {
    /// Straight lines from the ring edges to the bead points.
    Straight,
    /// Circular arcs through the ring edge and the bead point whose widest point is at
    /// `|y| = section_width / 2` (Fig. 8: the inflated sidewall as a circular membrane).
    CircularArc {
        /// Tyre section width W (m); 0.205 m for a 205/55R16.
        section_width: f64,
    },
}

/// The cavity cross-section in the `(r, y)` half-plane (see the module drawing).
#[derive(Debug, Clone, PartialEq)]
pub struct CavityCrossSection {
    /// Treadband inner-surface radius `r_t = R_out - h` (m).
    pub tread_inner_radius: f64,
    /// Treadband width b (m); the ring edges are at `y = +-b/2`.
    pub tread_width: f64,
    /// The rim's outer profile (bottom boundary).
    pub rim: RimProfile,
    /// The sidewalls.
    pub sidewall: SidewallProfile,
}

/// A circular arc in the (y, r) plane, parameterized by the angle `phi` measured so that
/// `r = r_c + radius sin(phi)` and `y = y_c + side * radius cos(phi)` (side = -1 on the left).
#[derive(Debug, Clone, Copy)]
struct Arc {
    y_c: f64,
    r_c: f64,
    radius: f64,
    side: f64,
    phi_bead: f64,
    phi_ring: f64,
}

impl Arc {
    fn point(&self, t: f64) -> [f64; 2] {
        let phi = self.phi_bead + t * (self.phi_ring - self.phi_bead);
        [
            self.y_c + self.side * self.radius * phi.cos(),
            self.r_c + self.radius * phi.sin(),
        ]
    }
}

/// Bisection for a sign change of `f` on `[lo, hi]` (the arc centre radius).
fn bisect(mut lo: f64, mut hi: f64, f: impl Fn(f64) -> f64) -> Option<f64> {
    let mut flo = f(lo);
    let fhi = f(hi);
    if (flo * fhi).is_nan() || flo * fhi > 0.0 {
        return None;
    }
    for _ in 0..200 {
        let mid = 0.5 * (lo + hi);
        let fm = f(mid);
        if fm == 0.0 {
            return Some(mid);
        }
        if (fm < 0.0) == (flo < 0.0) {
            lo = mid;
            flo = fm;
        } else {
            hi = mid;
        }
        if hi - lo <= 1e-15 * hi.abs().max(1.0) {
            break;
        }
    }
    Some(0.5 * (lo + hi))
}

impl CavityCrossSection {
    /// The cavity of a tyre (Section 3.4): the treadband's inner surface at
    /// `tread_inner_radius = R_out - h` over its width `b`, the rim profile `rim_points` (`(y, r)`,
    /// or the simplified 6.5Jx16 rim when `None`), circular sidewalls bulging to
    /// `section_width`.
    pub fn of_tyre(
        tread_inner_radius: f64,
        tread_width: f64,
        rim_points: Option<Vec<[f64; 2]>>,
        section_width: f64,
    ) -> Self {
        Self {
            tread_inner_radius,
            tread_width,
            rim: rim_points
                .map(|points| RimProfile { points })
                .unwrap_or_else(RimProfile::steel_6_5jx16),
            sidewall: SidewallProfile::CircularArc { section_width },
        }
    }
    /// The paper's 205/55R16 on a 6.5Jx16 steel rim: `r_t = R_out - h = 0.316 - 0.0141 m`,
    /// `b = 0.185 m` (Table 3), circular sidewalls bulging to the section width 0.205 m.
    pub fn paper_default() -> CavityCrossSection {
        CavityCrossSection {
            tread_inner_radius: 0.316 - 0.0141,
            tread_width: 0.185,
            rim: RimProfile::steel_6_5jx16(),
            sidewall: SidewallProfile::CircularArc {
                section_width: 0.205,
            },
        }
    }

    /// The annulus `inner_radius <= r <= outer_radius`, `|y| <= width/2` of rectangular
    /// cross-section (flat rim, straight sidewalls): the textbook cavity of
    /// [`crate::analytical::cavity`].
    pub fn rectangular(inner_radius: f64, outer_radius: f64, width: f64) -> CavityCrossSection {
        CavityCrossSection {
            tread_inner_radius: outer_radius,
            tread_width: width,
            rim: RimProfile::flat(inner_radius, 0.5 * width),
            sidewall: SidewallProfile::Straight,
        }
    }

    /// Checks the geometry (see [`CavityError`]).
    pub fn validate(&self) -> Result<(), CavityError> {
        self.arcs().map(|_| ())
    }

    fn positive(field: &'static str, value: f64) -> Result<(), CavityError> {
        if value > 0.0 && value.is_finite() {
            Ok(())
        } else {
            Err(CavityError::NotPositive { field, value })
        }
    }

    /// Validates and builds the two sidewall curves (None = straight).
    fn arcs(&self) -> Result<[Option<Arc>; 2], CavityError> {
        Self::positive("tread_inner_radius", self.tread_inner_radius)?;
        Self::positive("tread_width", self.tread_width)?;
        let pts = &self.rim.points;
        if pts.len() < 2 {
            return Err(CavityError::TooFewRimPoints { count: pts.len() });
        }
        for (index, p) in pts.iter().enumerate() {
            if !(p[0].is_finite() && p[1].is_finite()) {
                return Err(CavityError::NotFinite { index, point: *p });
            }
            if !(p[1] > 0.0 && p[1] < self.tread_inner_radius) {
                return Err(CavityError::RimOutsideCavity {
                    index,
                    r: p[1],
                    tread_inner_radius: self.tread_inner_radius,
                });
            }
            if index > 0 && p[0] <= pts[index - 1][0] {
                return Err(CavityError::RimNotIncreasing { index, y: p[0] });
            }
        }
        let section_width = match self.sidewall {
            SidewallProfile::Straight => return Ok([None, None]),
            SidewallProfile::CircularArc { section_width } => section_width,
        };
        Self::positive("section_width", section_width)?;
        let half = 0.5 * section_width;
        let r_t = self.tread_inner_radius;
        let mut arcs = [None, None];
        for (k, (side, name, bead)) in [(-1.0, "left", pts[0]), (1.0, "right", pts[pts.len() - 1])]
            .into_iter()
            .enumerate()
        {
            let ring_edge_y = side * 0.5 * self.tread_width;
            // distances of the end points from the bulge line |y| = W/2
            let d_ring = half - side * ring_edge_y;
            let d_bead = half - side * bead[0];
            let err = CavityError::SidewallCannotBulge {
                side: name,
                ring_edge_y,
                bead_y: bead[0],
                half_width: half,
            };
            if !(d_ring > 0.0 && d_bead > 0.0) {
                return Err(err);
            }
            // a circle touching |y| = W/2 at r = r_c through a point at distance d and radial
            // offset dr has radius (dr^2 + d^2) / (2 d); both end points give the same radius
            let radius_through = |rc: f64, r: f64, d: f64| ((r - rc).powi(2) + d * d) / (2.0 * d);
            let mismatch =
                |rc: f64| radius_through(rc, r_t, d_ring) - radius_through(rc, bead[1], d_bead);
            let r_c = bisect(bead[1], r_t, mismatch).ok_or(err.clone())?;
            let radius = radius_through(r_c, r_t, d_ring);
            let y_c = side * (half - radius);
            let phi = |p: [f64; 2]| (p[1] - r_c).atan2(side * (p[0] - y_c));
            let arc = Arc {
                y_c,
                r_c,
                radius,
                side,
                phi_bead: phi(bead),
                phi_ring: phi([ring_edge_y, r_t]),
            };
            // the widest point (phi = 0) must lie on the arc
            if !(arc.phi_bead < 0.0 && arc.phi_ring > 0.0) {
                return Err(err);
            }
            arcs[k] = Some(arc);
        }
        Ok(arcs)
    }

    /// Points of the left (`side = 0`, y < 0) or right sidewall at normalized parameters
    /// `t` from the bead point (t = 0) to the ring edge (t = 1), as (y, r).
    fn sidewall_points(&self, arc: Option<Arc>, side: usize, n: usize) -> Vec<[f64; 2]> {
        let pts = &self.rim.points;
        let (bead, ring) = if side == 0 {
            (pts[0], [-0.5 * self.tread_width, self.tread_inner_radius])
        } else {
            (
                pts[pts.len() - 1],
                [0.5 * self.tread_width, self.tread_inner_radius],
            )
        };
        (0..=n)
            .map(|j| {
                let t = j as f64 / n as f64;
                match arc {
                    Some(a) => {
                        let mut p = a.point(t);
                        if j == 0 {
                            p = bead;
                        } else if j == n {
                            p = ring;
                        }
                        p
                    }
                    None => [
                        bead[0] + t * (ring[0] - bead[0]),
                        bead[1] + t * (ring[1] - bead[1]),
                    ],
                }
            })
            .collect()
    }
}

/// How the cavity is divided.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CavityDiscretization {
    /// Bricks around the circumference (over the sweep); the paper uses 90 (Section 3.4).
    pub circumferential_elements: usize,
    /// Cells across the section, bead to bead / ring edge to ring edge.
    pub axial_elements: usize,
    /// Cells from the rim to the ring, along the sidewalls.
    pub radial_elements: usize,
    /// Swept angle (rad), `2 pi` for the closed torus.
    pub sweep_angle: f64,
}

impl Default for CavityDiscretization {
    fn default() -> Self {
        CavityDiscretization {
            circumferential_elements: 90,
            axial_elements: 12,
            radial_elements: 6,
            sweep_angle: TAU,
        }
    }
}

/// The structured quad mesh of the cross-section: nodes `(y, r)` indexed
/// `i * (radial_elements + 1) + j` with `i` the axial station (bead at y < 0 -> other bead,
/// ring edge -> ring edge) and `j` the radial one (rim -> ring).
#[derive(Debug, Clone, PartialEq)]
pub struct SectionMesh {
    /// Node coordinates `(y, r)` (m).
    pub nodes: Vec<[f64; 2]>,
    /// Axial cells.
    pub axial_elements: usize,
    /// Radial cells.
    pub radial_elements: usize,
}

impl SectionMesh {
    /// Node index of axial station `i`, radial station `j`.
    #[inline]
    pub fn node(&self, i: usize, j: usize) -> usize {
        i * (self.radial_elements + 1) + j
    }

    /// Area of the meshed section (m2) and its centroid radius (m): the shoelace formula over
    /// the cells (exact for the straight-sided quads).
    pub fn area_and_centroid_radius(&self) -> (f64, f64) {
        let mut area = 0.0;
        let mut moment = 0.0;
        for i in 0..self.axial_elements {
            for j in 0..self.radial_elements {
                let q = [
                    self.nodes[self.node(i, j)],
                    self.nodes[self.node(i + 1, j)],
                    self.nodes[self.node(i + 1, j + 1)],
                    self.nodes[self.node(i, j + 1)],
                ];
                for k in 0..4 {
                    let (a, b) = (q[k], q[(k + 1) % 4]);
                    let cross = a[0] * b[1] - b[0] * a[1];
                    area += 0.5 * cross;
                    moment += cross * (a[1] + b[1]) / 6.0;
                }
            }
        }
        (area, moment / area)
    }
}

/// Meshes the cross-section with a discrete Coons patch (see the module documentation).
pub fn section_mesh(
    section: &CavityCrossSection,
    axial_elements: usize,
    radial_elements: usize,
) -> Result<SectionMesh, CavityError> {
    let arcs = section.arcs()?;
    count("axial_elements", axial_elements, 1, 2000)?;
    count("radial_elements", radial_elements, 1, 2000)?;
    let rim = &section.rim.points;
    let segments = rim.len() - 1;
    if axial_elements < segments {
        return Err(CavityError::TooFewAxialElements {
            axial_elements,
            segments,
        });
    }
    // divisions per rim segment: one each, the rest by largest remainder in proportion to length
    let lengths: Vec<f64> = rim
        .windows(2)
        .map(|w| (w[1][0] - w[0][0]).hypot(w[1][1] - w[0][1]))
        .collect();
    let total: f64 = lengths.iter().sum();
    let extra = axial_elements - segments;
    let ideal: Vec<f64> = lengths
        .iter()
        .map(|l| l / total * axial_elements as f64)
        .collect();
    let mut div: Vec<usize> = vec![1; segments];
    for _ in 0..extra {
        // give the next division to the segment furthest below its share
        let k = (0..segments)
            .max_by(|&a, &b| {
                (ideal[a] - div[a] as f64)
                    .total_cmp(&(ideal[b] - div[b] as f64))
                    .then(b.cmp(&a))
            })
            .expect("at least one segment");
        div[k] += 1;
    }
    let mut bottom = Vec::with_capacity(axial_elements + 1);
    let mut u = Vec::with_capacity(axial_elements + 1);
    let mut s_acc = 0.0;
    for (k, w) in rim.windows(2).enumerate() {
        for q in 0..div[k] {
            let t = q as f64 / div[k] as f64;
            bottom.push([
                w[0][0] + t * (w[1][0] - w[0][0]),
                w[0][1] + t * (w[1][1] - w[0][1]),
            ]);
            u.push((s_acc + t * lengths[k]) / total);
        }
        s_acc += lengths[k];
    }
    bottom.push(rim[segments]);
    u.push(1.0);
    let half_b = 0.5 * section.tread_width;
    let r_t = section.tread_inner_radius;
    let top: Vec<[f64; 2]> = u
        .iter()
        .map(|&ui| [-half_b + ui * 2.0 * half_b, r_t])
        .collect();
    let left = section.sidewall_points(arcs[0], 0, radial_elements);
    let right = section.sidewall_points(arcs[1], 1, radial_elements);
    let (p00, p10, p01, p11) = (
        bottom[0],
        bottom[axial_elements],
        top[0],
        top[axial_elements],
    );
    let mut nodes = Vec::with_capacity((axial_elements + 1) * (radial_elements + 1));
    for (i, &ui) in u.iter().enumerate() {
        for j in 0..=radial_elements {
            let v = j as f64 / radial_elements as f64;
            let mut p = [0.0; 2];
            for c in 0..2 {
                p[c] = (1.0 - v) * bottom[i][c]
                    + v * top[i][c]
                    + (1.0 - ui) * left[j][c]
                    + ui * right[j][c]
                    - (1.0 - ui) * (1.0 - v) * p00[c]
                    - ui * (1.0 - v) * p10[c]
                    - (1.0 - ui) * v * p01[c]
                    - ui * v * p11[c];
            }
            nodes.push(p);
        }
    }
    let mesh = SectionMesh {
        nodes,
        axial_elements,
        radial_elements,
    };
    // every cell must have positive orientation (y_u r_v - r_u y_v > 0) at all four corners
    for i in 0..axial_elements {
        for j in 0..radial_elements {
            let q = [
                mesh.nodes[mesh.node(i, j)],
                mesh.nodes[mesh.node(i + 1, j)],
                mesh.nodes[mesh.node(i + 1, j + 1)],
                mesh.nodes[mesh.node(i, j + 1)],
            ];
            for k in 0..4 {
                let (a, o, b) = (q[(k + 3) % 4], q[k], q[(k + 1) % 4]);
                let e1 = [b[0] - o[0], b[1] - o[1]];
                let e0 = [a[0] - o[0], a[1] - o[1]];
                let area = e1[0] * e0[1] - e1[1] * e0[0];
                if area.is_nan() || area <= 0.0 {
                    return Err(CavityError::InvertedCell {
                        axial: i,
                        radial: j,
                        area,
                    });
                }
            }
        }
    }
    Ok(mesh)
}

pub(crate) fn count(
    field: &'static str,
    value: usize,
    min: usize,
    max: usize,
) -> Result<(), CavityError> {
    if (min..=max).contains(&value) {
        Ok(())
    } else {
        Err(CavityError::CountOutOfRange {
            field,
            value,
            min,
            max,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn paper_section_area_is_close_to_the_polygon_of_its_boundary() {
        let section = CavityCrossSection::paper_default();
        let coarse = section_mesh(&section, 12, 6).unwrap();
        let fine = section_mesh(&section, 96, 48).unwrap();
        let (a_c, r_c) = coarse.area_and_centroid_radius();
        let (a_f, r_f) = fine.area_and_centroid_radius();
        // the straight-sided cells cut the arcs: 6 radial chords lose ~ (dphi)^2 / 12 of the
        // arc segments, well below 1 % of the area
        assert!((a_c - a_f).abs() < 0.01 * a_f, "{a_c} {a_f}");
        assert!((r_c - r_f).abs() < 1e-3, "{r_c} {r_f}");
        // rough size: ~ 0.2 m x 0.1 m minus the well
        assert!(a_f > 0.015 && a_f < 0.022, "{a_f}");
        assert!(r_f > 0.24 && r_f < 0.26, "{r_f}");
    }

    #[test]
    fn sidewall_arc_passes_through_its_end_points_and_is_tangent_to_the_section_width() {
        let s = CavityCrossSection::paper_default();
        let arcs = s.arcs().unwrap();
        for (k, arc) in arcs.iter().enumerate() {
            let a = arc.unwrap();
            let side = if k == 0 { -1.0 } else { 1.0 };
            let bead = if k == 0 {
                s.rim.points[0]
            } else {
                *s.rim.points.last().unwrap()
            };
            let p0 = a.point(0.0);
            let p1 = a.point(1.0);
            assert!((p0[0] - bead[0]).abs() < 1e-12 && (p0[1] - bead[1]).abs() < 1e-12);
            assert!((p1[0] - side * 0.0925).abs() < 1e-12 && (p1[1] - 0.3019).abs() < 1e-12);
            // the widest point: y = side * W/2 at phi = 0, inside the arc
            assert!((a.y_c + side * a.radius - side * 0.1025).abs() < 1e-12);
        }
    }
}
