//! The tyre air cavity's hex8 mesh: the cross-section of [`crate::geometry::cavity_section`]
//! (its geometry, rim profiles, quad mesh and errors, re-exported here) revolved about the spin
//! axis `y` (Section 3.4 and Fig. 6 of the paper: 8-node acoustic bricks, 90 elements around
//! the circumference, acoustically rigid sidewalls), and the cavity section of a model's
//! configuration and wheel.
//!
//! Revolving node `(i, j)` of the section to the angles `theta_k = k * sweep / n_circ` gives
//! the bricks; brick local `xi` runs along the section's `v` (rim -> ring, roughly `e_r`),
//! `eta` along `theta`, `zeta` along `u` (`-y -> +y`), so that `det J = r (y_u r_v - r_u y_v)
//! > 0`. A sweep smaller than `2 pi` gives a sector with the face sets `sector_start` /
//! `sector_end` (natural, i.e. rigid, boundaries: used for symmetric sectors in tests).
//!
//! Named sets (faces outward of the air, node sets likewise named): [`RING`], [`RIM`],
//! [`SIDEWALL`], and for sectors [`SECTOR_START`], [`SECTOR_END`].

use std::f64::consts::TAU;

use super::hex::{HexFace, HexMesh};
use crate::element::acoustic_hex8::HEX8_FACES;
use crate::geometry;
use crate::geometry::cavity_section::count;
pub use crate::geometry::cavity_section::*;

/// Face/node set of the cavity boundary on the treadband's inner surface.
pub const RING: &str = "ring";
/// Face/node set of the cavity boundary on the rim's outer profile.
pub const RIM: &str = "rim";
/// Face/node set of the (rigid) sidewalls.
pub const SIDEWALL: &str = "sidewall";
/// Face set of the cut at `theta = 0` of a sector mesh.
pub const SECTOR_START: &str = "sector_start";
/// Face set of the cut at `theta = sweep` of a sector mesh.
pub const SECTOR_END: &str = "sector_end";

/// Meshes the cavity: the section mesh revolved about `y` (see the module documentation).
pub fn cavity_mesh(
    section: &CavityCrossSection,
    disc: &CavityDiscretization,
) -> Result<HexMesh, CavityError> {
    let s = section_mesh(section, disc.axial_elements, disc.radial_elements)?;
    if !(disc.sweep_angle > 0.0 && disc.sweep_angle <= TAU + 1e-12) {
        return Err(CavityError::BadSweep {
            value: disc.sweep_angle,
        });
    }
    let closed = (disc.sweep_angle - TAU).abs() <= 1e-12;
    let nc = disc.circumferential_elements;
    count(
        "circumferential_elements",
        nc,
        if closed { 3 } else { 1 },
        100_000,
    )?;
    let (na, nr) = (s.axial_elements, s.radial_elements);
    let per_station = (na + 1) * (nr + 1);
    let stations = if closed { nc } else { nc + 1 };
    let mut nodes = Vec::with_capacity(stations * per_station);
    for k in 0..stations {
        let theta = disc.sweep_angle * k as f64 / nc as f64;
        for p in &s.nodes {
            nodes.push(geometry::point(p[1], theta, p[0]));
        }
    }
    let node = |k: usize, i: usize, j: usize| (k % stations) * per_station + s.node(i, j);
    let mut cells = Vec::with_capacity(nc * na * nr);
    let mut faces: [Vec<HexFace>; 5] = Default::default();
    for k in 0..nc {
        for i in 0..na {
            for j in 0..nr {
                let c = cells.len();
                // xi: j (rim -> ring), eta: k (theta), zeta: i (-y -> +y)
                let cell = [
                    node(k, i, j),
                    node(k, i, j + 1),
                    node(k + 1, i, j + 1),
                    node(k + 1, i, j),
                    node(k, i + 1, j),
                    node(k, i + 1, j + 1),
                    node(k + 1, i + 1, j + 1),
                    node(k + 1, i + 1, j),
                ];
                let face = |f: usize| HexFace {
                    cell: c,
                    nodes: HEX8_FACES[f].map(|a| cell[a]),
                };
                if j + 1 == nr {
                    faces[0].push(face(5)); // xi = +1: ring
                }
                if j == 0 {
                    faces[1].push(face(4)); // xi = -1: rim
                }
                if i == 0 {
                    faces[2].push(face(0)); // zeta = -1: sidewall at y < 0
                }
                if i + 1 == na {
                    faces[2].push(face(1)); // zeta = +1: sidewall at y > 0
                }
                if !closed && k == 0 {
                    faces[3].push(face(2)); // eta = -1
                }
                if !closed && k + 1 == nc {
                    faces[4].push(face(3)); // eta = +1
                }
                cells.push(cell);
            }
        }
    }
    let mut mesh = HexMesh {
        nodes,
        cells,
        ..Default::default()
    };
    let names = [RING, RIM, SIDEWALL, SECTOR_START, SECTOR_END];
    for (name, f) in names.into_iter().zip(faces) {
        if f.is_empty() {
            continue;
        }
        let mut set: Vec<usize> = f.iter().flat_map(|f| f.nodes).collect();
        set.sort_unstable();
        set.dedup();
        mesh.node_sets.insert(name.to_string(), set);
        mesh.face_sets.insert(name.to_string(), f);
    }
    Ok(mesh)
}

/// The cavity geometry and discretization of a configuration: the treadband's inner surface
/// `R_out - h`, width `b`, the configured (or default 6.5Jx16) rim, circular sidewalls to
/// `cavity.section_width`, and the `[cavity]` element counts over the full circumference.
pub fn from_config(c: &crate::config::Config) -> (CavityCrossSection, CavityDiscretization) {
    let cv = &c.cavity;
    let section = c.cavity_cross_section();
    let disc = CavityDiscretization {
        circumferential_elements: cv.circumferential_elements,
        axial_elements: cv.axial_elements,
        radial_elements: cv.radial_elements,
        sweep_angle: TAU,
    };
    (section, disc)
}

/// Where the rim boundary of a model's cavity comes from ([`section_for_model`]).
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum RimProfileSource {
    /// `[cavity].rim_profile` of the config, as given.
    Config,
    /// The wetted (tyre-side) surface of the built-in wheel's rim between the bead seats
    /// ([`crate::mesh::wheel::RimCavityProfile::wetted_surface`]), simplified to at most
    /// `[cavity].axial_elements` segments by [`simplify_rim_polyline`].
    Wheel,
    /// The simplified 6.5Jx16 rim ([`RimProfile::steel_6_5jx16`]): used when the wheel is an
    /// imported mesh without a meridian profile and no `[cavity].rim_profile` is given.
    Simplified,
}

/// The cavity of a model: its cross-section, discretization and the origin of its rim
/// boundary.
#[derive(Debug, Clone, PartialEq)]
pub struct ModelCavitySection {
    /// The cross-section (validated).
    pub section: CavityCrossSection,
    /// The `[cavity]` element counts over the full circumference.
    pub discretization: CavityDiscretization,
    /// Where the rim profile came from.
    pub rim_source: RimProfileSource,
    /// Vertices of the rim polyline before simplification (equal to the section's for
    /// [`RimProfileSource::Config`] and [`RimProfileSource::Simplified`]).
    pub rim_vertices_before_simplification: usize,
}

/// Simplifies a rim polyline `(y, r)` to at most `max_segments` segments by Visvalingam-Whyatt
/// elimination (Visvalingam & Whyatt, "Line generalisation by repeated elimination of points",
/// The Cartographic Journal 30 (1993) 46-51): the interior vertex whose triangle with its two
/// neighbours has the smallest area is removed, its neighbours' areas are updated, until the
/// count is reached. Vertices on straight runs (zero area) go first, corners (the well walls,
/// humps, bead-seat heels) stay; the end points always stay. The result is a subset of the
/// input vertices, so every kept point lies on the rim and `y` stays strictly increasing.
/// `max_segments` below 1 is treated as 1.
pub fn simplify_rim_polyline(points: &[[f64; 2]], max_segments: usize) -> Vec<[f64; 2]> {
    let max_points = max_segments.max(1) + 1;
    let mut keep: Vec<usize> = (0..points.len()).collect();
    let area = |a: [f64; 2], b: [f64; 2], c: [f64; 2]| {
        0.5 * ((b[0] - a[0]) * (c[1] - a[1]) - (c[0] - a[0]) * (b[1] - a[1])).abs()
    };
    while keep.len() > max_points {
        // the interior vertex of smallest effective area (ties: the first)
        let (k, _) = (1..keep.len() - 1)
            .map(|k| {
                (
                    k,
                    area(points[keep[k - 1]], points[keep[k]], points[keep[k + 1]]),
                )
            })
            .fold(
                (0, f64::INFINITY),
                |best, (k, a)| {
                    if a < best.1 {
                        (k, a)
                    } else {
                        best
                    }
                },
            );
        keep.remove(k);
    }
    keep.into_iter().map(|i| points[i]).collect()
}

/// The cavity of a configuration, for the cavity analysis and the coupled model:
///
/// - rim boundary: `[cavity].rim_profile` when given ([`RimProfileSource::Config`]);
///   otherwise, for the built-in wheel (no `[wheel.import]`), the wetted surface of its rim
///   between the bead seats ([`RimProfileSource::Wheel`]; the cavity then ends where the
///   sidewall springs attach to the rim), simplified to `[cavity].axial_elements` segments
///   when its polyline has more vertices (one per wheel mesh station); otherwise the
///   simplified 6.5Jx16 rim ([`RimProfileSource::Simplified`]);
/// - ring boundary, sidewall arcs and counts as in [`from_config`].
///
/// Builds the built-in wheel's mesh to get its profile; use [`section_for_wheel`] when the
/// wheel mesh is already built. Errors (bad wheel geometry, a cross-section the Coons patch
/// cannot mesh) are [`crate::Error::Input`] naming the source of the rim.
pub fn section_for_model(c: &crate::config::Config) -> crate::Result<ModelCavitySection> {
    let wheel = if c.cavity.rim_profile.is_none() && c.wheel.import.is_none() {
        Some(crate::mesh::wheel::build_wheel(&c.wheel)?)
    } else {
        None
    };
    section_for_wheel(c, wheel.as_ref())
}

/// [`section_for_model`] with the model's wheel mesh given (`None`: no wheel profile
/// available, e.g. a rigid-wheel variant with an imported wheel).
pub fn section_for_wheel(
    c: &crate::config::Config,
    wheel: Option<&crate::mesh::wheel::WheelMesh>,
) -> crate::Result<ModelCavitySection> {
    let (mut section, discretization) = from_config(c);
    let profile = wheel.and_then(|w| w.cavity_profile.as_ref());
    let (rim_source, before) = match (&c.cavity.rim_profile, profile) {
        (Some(p), _) => (RimProfileSource::Config, p.len()),
        (None, Some(p)) => {
            // (r, y) stations -> (y, r) points
            let pts: Vec<[f64; 2]> = p.wetted_surface.iter().map(|q| [q[1], q[0]]).collect();
            section.rim = RimProfile {
                points: simplify_rim_polyline(&pts, discretization.axial_elements),
            };
            (RimProfileSource::Wheel, pts.len())
        }
        (None, None) => (RimProfileSource::Simplified, section.rim.points.len()),
    };
    let origin = match rim_source {
        RimProfileSource::Config => "[cavity].rim_profile",
        RimProfileSource::Wheel => "the rim profile of the built-in [wheel]",
        RimProfileSource::Simplified => "the simplified 6.5Jx16 rim",
    };
    section_mesh(
        &section,
        discretization.axial_elements,
        discretization.radial_elements,
    )
    .map_err(|e| {
        crate::Error::Input(format!(
            "the cavity cross-section with {origin} cannot be meshed: {e}"
        ))
    })?;
    Ok(ModelCavitySection {
        section,
        discretization,
        rim_source,
        rim_vertices_before_simplification: before,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::element::acoustic_hex8::AcousticHex8;
    use crate::geometry::{cross, radius_of};

    #[test]
    fn rectangular_annulus_volume_converges_to_the_torus_volume() {
        let (a, b, w) = (0.21, 0.3019, 0.185);
        let section = CavityCrossSection::rectangular(a, b, w);
        let exact = std::f64::consts::PI * (b * b - a * a) * w;
        let mut last = f64::INFINITY;
        for nc in [45, 90, 180] {
            let disc = CavityDiscretization {
                circumferential_elements: nc,
                axial_elements: 2,
                radial_elements: 3,
                sweep_angle: TAU,
            };
            let m = cavity_mesh(&section, &disc).unwrap();
            assert_eq!(m.cells.len(), nc * 6);
            assert_eq!(m.nodes.len(), nc * 3 * 4);
            let v = m.volume().unwrap();
            // faceted polygon: V_h = V sin(2 pi/n) / (2 pi/n)
            let t = TAU / nc as f64;
            assert!(
                (v - exact * t.sin() / t).abs() < 1e-12 * exact,
                "{v} {exact}"
            );
            let err = (exact - v).abs();
            assert!(err < last);
            last = err;
        }
    }

    #[test]
    fn paper_cavity_has_named_surfaces_with_outward_normals() {
        let (section, disc) = from_config(&crate::config::Config::paper_default());
        assert_eq!(section, CavityCrossSection::paper_default());
        assert_eq!(disc, CavityDiscretization::default());
        let m = cavity_mesh(&section, &disc).unwrap();
        assert_eq!(m.cells.len(), 90 * 12 * 6);
        assert_eq!(m.face_set(RING).len(), 90 * 12);
        assert_eq!(m.face_set(RIM).len(), 90 * 12);
        assert_eq!(m.face_set(SIDEWALL).len(), 2 * 90 * 6);
        assert!(m.face_set(SECTOR_START).is_empty());
        // every cell is valid
        for c in 0..m.cells.len() {
            AcousticHex8::volume(&m.cell_coords(c)).unwrap();
        }
        // ring nodes lie on the tread inner surface, rim nodes on the rim profile radii
        for &n in m.node_set(RING) {
            assert!((radius_of(&m.nodes[n]) - section.tread_inner_radius).abs() < 1e-12);
        }
        for &n in m.node_set(RIM) {
            let r = radius_of(&m.nodes[n]);
            assert!(r > 0.1861 && r < 0.2033, "{r}");
        }
        // sidewall nodes reach out to the section width, never beyond
        let ymax = m
            .node_set(SIDEWALL)
            .iter()
            .map(|&n| m.nodes[n][1].abs())
            .fold(0.0, f64::max);
        assert!(ymax <= 0.1025 + 1e-12 && ymax > 0.1020, "{ymax}");
        // outward normals: the sum of n dA over the closed boundary vanishes, and each face's
        // normal points away from its cell's centroid
        let mut total = [0.0; 3];
        for name in [RING, RIM, SIDEWALL] {
            for f in m.face_set(name) {
                let x = m.face_coords(f);
                let n = cross(
                    [x[2][0] - x[0][0], x[2][1] - x[0][1], x[2][2] - x[0][2]],
                    [x[3][0] - x[1][0], x[3][1] - x[1][1], x[3][2] - x[1][2]],
                );
                let cc = m.cell_coords(f.cell);
                let centroid: Vec<f64> = (0..3)
                    .map(|k| cc.iter().map(|p| p[k]).sum::<f64>() / 8.0)
                    .collect();
                let fc: Vec<f64> = (0..3)
                    .map(|k| x.iter().map(|p| p[k]).sum::<f64>() / 4.0)
                    .collect();
                let out: f64 = (0..3).map(|k| n[k] * (fc[k] - centroid[k])).sum();
                assert!(out > 0.0, "{name}");
                for k in 0..3 {
                    total[k] += 0.5 * n[k];
                }
            }
        }
        for t in total {
            assert!(t.abs() < 1e-14, "{total:?}");
        }
    }

    #[test]
    fn sector_mesh_has_cut_faces() {
        let section = CavityCrossSection::rectangular(0.2, 0.3, 0.1);
        let disc = CavityDiscretization {
            circumferential_elements: 4,
            axial_elements: 2,
            radial_elements: 2,
            sweep_angle: 0.5,
        };
        let m = cavity_mesh(&section, &disc).unwrap();
        assert_eq!(m.nodes.len(), 5 * 9);
        assert_eq!(m.face_set(SECTOR_START).len(), 4);
        assert_eq!(m.face_set(SECTOR_END).len(), 4);
        let exact = 0.5 * 0.5 * (0.09 - 0.04) * 0.1;
        let t: f64 = 0.125;
        let v = m.volume().unwrap();
        assert!((v - exact * t.sin() / t).abs() < 1e-12 * exact, "{v}");
    }

    #[test]
    fn bad_geometry_is_a_typed_error() {
        let mut s = CavityCrossSection::paper_default();
        s.rim.points[2][0] = -0.07;
        assert!(matches!(
            s.validate(),
            Err(CavityError::RimNotIncreasing { index: 2, .. })
        ));
        let mut s = CavityCrossSection::paper_default();
        s.rim.points[3][1] = 0.31;
        assert!(matches!(
            s.validate(),
            Err(CavityError::RimOutsideCavity { index: 3, .. })
        ));
        let mut s = CavityCrossSection::paper_default();
        s.sidewall = SidewallProfile::CircularArc {
            section_width: 0.18,
        };
        assert!(matches!(
            s.validate(),
            Err(CavityError::SidewallCannotBulge { .. })
        ));
        let mut s = CavityCrossSection::paper_default();
        s.tread_width = f64::NAN;
        assert!(matches!(s.validate(), Err(CavityError::NotPositive { .. })));
        let s = CavityCrossSection::paper_default();
        assert!(matches!(
            section_mesh(&s, 4, 3),
            Err(CavityError::TooFewAxialElements { .. })
        ));
        assert!(matches!(
            cavity_mesh(
                &s,
                &CavityDiscretization {
                    circumferential_elements: 0,
                    ..Default::default()
                }
            ),
            Err(CavityError::CountOutOfRange { .. })
        ));
        assert!(matches!(
            cavity_mesh(
                &s,
                &CavityDiscretization {
                    sweep_angle: 7.0,
                    ..Default::default()
                }
            ),
            Err(CavityError::BadSweep { .. })
        ));
        let mut s = CavityCrossSection::paper_default();
        s.rim.points.truncate(1);
        assert!(matches!(
            s.validate(),
            Err(CavityError::TooFewRimPoints { count: 1 })
        ));
    }

    #[test]
    fn simplification_keeps_corners_and_end_points() {
        // a trapezoidal well sampled densely: 4 corners between 2 end points
        let mut pts = Vec::new();
        for i in 0..=80 {
            let y = -0.08 + 0.002 * i as f64;
            let r = if y.abs() >= 0.05 {
                0.2
            } else if y.abs() >= 0.03 {
                0.2 - (0.05 - y.abs()) * 0.5
            } else {
                0.19
            };
            pts.push([y, r]);
        }
        let s = simplify_rim_polyline(&pts, 5);
        assert_eq!(s.len(), 6);
        assert_eq!(s[0], pts[0]);
        assert_eq!(s[5], pts[80]);
        let corners: Vec<f64> = s[1..5].iter().map(|p| p[0]).collect();
        for (c, e) in corners.iter().zip([-0.05, -0.03, 0.03, 0.05]) {
            assert!((c - e).abs() < 1e-9, "{corners:?}");
        }
        // nothing to do when short enough; a degenerate request keeps the end points
        assert_eq!(simplify_rim_polyline(&pts, 100), pts);
        assert_eq!(simplify_rim_polyline(&pts, 0), vec![pts[0], pts[80]]);
    }

    #[test]
    fn model_section_uses_the_built_in_wheel_rim() {
        let c = crate::config::Config::paper_default();
        let m = section_for_model(&c).unwrap();
        assert_eq!(m.rim_source, RimProfileSource::Wheel);
        let wheel = crate::mesh::wheel::build_wheel(&c.wheel).unwrap();
        let wet = &wheel.cavity_profile.as_ref().unwrap().wetted_surface;
        assert!(m.rim_vertices_before_simplification > c.cavity.axial_elements + 1);
        let pts = &m.section.rim.points;
        assert_eq!(pts.len(), c.cavity.axial_elements + 1);
        // end points are the bead seats' wetted points; every kept point is a wheel station
        assert_eq!(pts[0], [wet[0][1], wet[0][0]]);
        let last = wet.last().unwrap();
        assert_eq!(*pts.last().unwrap(), [last[1], last[0]]);
        for p in pts {
            assert!(wet.iter().any(|q| q[1] == p[0] && q[0] == p[1]));
        }
        // the well floor is kept: the lowest point of the profile is in the section
        let r_min = wet.iter().map(|q| q[0]).fold(f64::INFINITY, f64::min);
        let r_min_kept = pts.iter().map(|p| p[1]).fold(f64::INFINITY, f64::min);
        assert!((r_min_kept - r_min).abs() < 1e-3, "{r_min_kept} {r_min}");
        // the explicit profile wins; an imported wheel falls back to the simplified rim
        let mut c2 = c.clone();
        c2.cavity.rim_profile = Some(RimProfile::steel_6_5jx16().points);
        let m2 = section_for_model(&c2).unwrap();
        assert_eq!(m2.rim_source, RimProfileSource::Config);
        assert_eq!(m2.section, CavityCrossSection::paper_default());
        let m3 = section_for_wheel(&c, None).unwrap();
        assert_eq!(m3.rim_source, RimProfileSource::Simplified);
        assert_eq!(m3.section, CavityCrossSection::paper_default());
    }
}
