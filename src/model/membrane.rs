//! The membrane sidewall of a model (`sidewall.model = "membrane"`, issue 12 item 3): the two
//! sidewall shells of revolution ([`crate::mesh::sidewall`]) as a shell part, how they join
//! the ring and the wheel, their wall law and mass.
//!
//! - **Geometry**: each wall on the circular arc of Fig. 8 (Eqs. 26-27) from its bead point to
//!   the ring's mid-surface edge `(|y|, r) = (b/2, R)`, widest at `|y| = W/2`
//!   (`cavity.section_width`). The bead point is the flexible wheel's bead-seat node ring (the
//!   nodes the springs attach to), else the bead heel of the cavity's rim profile (the point
//!   `analytical::sidewall_mass` starts its arc at).
//! - **Joints**: the ring-edge row shares the six DOFs of the ring's edge nodes; the bead row
//!   shares those of the wheel's bead-seat nodes at the same angle, or is clamped (all six DOFs)
//!   on the rigid wheel (`rigid-wheel`, `ring-only`).
//! - **Wall**: the orthotropic membrane law of `[sidewall.membrane]` (`E_m` along the meridian,
//!   `E_theta` around, `G`, `nu`), the isotropic bending law `E_b`, thickness `t`
//!   ([`crate::analytical::sidewall_membrane`]); hysteretic loss factor of its own.
//! - **Mass**: the wall part of [`crate::config::Config::sidewall_mass`] as the part's
//!   distributed mass, `rho = m_wall / (t A)` with `A` the meshed area of both walls; the beads
//!   stay lumped on the rim's bead seats (dropped on the rigid wheel, as with the springs).

use crate::analytical::sidewall_mass::SidewallArc;
use crate::assembly::DofMap;
use crate::config::Config;
use crate::element::shell::OrthotropicLamina;
use crate::error::{Error, Result};
use crate::mesh::ring::{EDGE_Y_NEG, EDGE_Y_POS};
use crate::mesh::sidewall::{
    sidewall_arcs, sidewall_mesh, SidewallMeshParams, BEAD_Y_NEG, BEAD_Y_POS, RING_EDGE_Y_NEG,
    RING_EDGE_Y_POS,
};
use crate::mesh::{ShellMaterial, ShellMesh};

/// The membrane sidewall part before assembly.
#[derive(Debug, Clone)]
pub struct MembraneSidewall {
    /// Both walls (part-local numbering).
    pub mesh: ShellMesh,
    /// Global number of the part's node 0.
    pub offset: usize,
    /// The orthotropic membrane law (axis 1 circumferential, 2 meridional).
    pub lamina: OrthotropicLamina,
    /// Hysteretic loss factor of the wall.
    pub loss_factor: f64,
    /// `(sidewall node, owner)` global pairs of shared DOFs: ring edge, wheel bead seats.
    pub shared_nodes: Vec<(usize, usize)>,
    /// Global bead nodes clamped on the rigid wheel (empty with the flexible wheel).
    pub clamped_nodes: Vec<usize>,
    /// The arcs (y < 0, y > 0).
    pub arcs: [SidewallArc; 2],
    /// Density of the wall (kg/m3) that carries the wall mass.
    pub density: f64,
    /// Meshed area of both walls (m2).
    pub area: f64,
}

fn bad(msg: String) -> Error {
    Error::Input(msg)
}

impl MembraneSidewall {
    /// Builds the part for a validated `config` on the ring mesh `ring` (global nodes from 0),
    /// the flexible wheel `wheel` (mesh, global offset) if any, the part's nodes numbered from
    /// `offset`.
    pub fn build(
        config: &Config,
        ring: &ShellMesh,
        wheel: Option<(&ShellMesh, usize)>,
        offset: usize,
    ) -> Result<Self> {
        let mw = &config.sidewall.membrane;
        let nc = config.mesh.circumferential_elements;
        let ring_r = config.mid_surface_radius();
        let half_b = 0.5 * config.treadband.width;
        let ring_edge = [[half_b, ring_r]; 2];
        let bead: [[f64; 2]; 2] = match wheel {
            Some((w, _)) => {
                let seat = |name: &str| -> Result<[f64; 2]> {
                    let set = w.node_set(name);
                    let &first = set.first().ok_or_else(|| {
                        bad(format!("the wheel mesh has no `{name}` node set: the membrane sidewall's bead attaches there"))
                    })?;
                    let x = w.nodes[first];
                    Ok([x[1].abs(), (x[0] * x[0] + x[2] * x[2]).sqrt()])
                };
                [
                    seat(crate::mesh::wheel::BEAD_SEAT_Y_NEG)?,
                    seat(crate::mesh::wheel::BEAD_SEAT_Y_POS)?,
                ]
            }
            None => {
                let (section, _) = crate::mesh::cavity::from_config(config);
                let pts = &section.rim.points;
                let (Some(first), Some(last)) = (pts.first(), pts.last()) else {
                    return Err(bad("the cavity rim profile is empty: the membrane sidewall's bead point comes from its end points".into()));
                };
                [[first[0].abs(), first[1]], [last[0].abs(), last[1]]]
            }
        };
        let params = SidewallMeshParams {
            bead,
            ring_edge,
            half_width: 0.5 * config.cavity.section_width,
            circumferential_elements: nc,
            meridional_elements: config.mesh.sidewall_elements,
            thickness: mw.thickness,
            material: ShellMaterial {
                youngs_modulus: mw.bending_modulus,
                poisson_ratio: mw.poisson_ratio,
                density: 0.0,
            },
        };
        let arcs = sidewall_arcs(&params).map_err(|e| {
            bad(format!(
                "sidewall.model = \"membrane\": {e} (check cavity.section_width, treadband.width and the rim)"
            ))
        })?;
        let mut mesh = sidewall_mesh(&params).map_err(bad)?;

        // the ring-edge rows take the ring edge nodes' coordinates exactly and share their DOFs
        let mut shared = Vec::new();
        let edge_of = |name: &str| ring.node_set(name).to_vec();
        for (sw_set, ring_set) in [(RING_EDGE_Y_NEG, EDGE_Y_NEG), (RING_EDGE_Y_POS, EDGE_Y_POS)] {
            let sw = mesh.node_set(sw_set).to_vec();
            let rg = edge_of(ring_set);
            if sw.len() != rg.len() {
                return Err(bad(format!(
                    "the ring edge `{ring_set}` has {} nodes, the membrane sidewall {}",
                    rg.len(),
                    sw.len()
                )));
            }
            for (&a, &b) in sw.iter().zip(&rg) {
                mesh.nodes[a] = ring.nodes[b];
                shared.push((offset + a, b));
            }
        }
        // bead rows: the wheel's bead seat node at the same angle, or clamped
        let mut clamped_nodes = Vec::new();
        for (sw_set, seat_set) in [
            (BEAD_Y_NEG, crate::mesh::wheel::BEAD_SEAT_Y_NEG),
            (BEAD_Y_POS, crate::mesh::wheel::BEAD_SEAT_Y_POS),
        ] {
            let sw = mesh.node_set(sw_set).to_vec();
            match wheel {
                None => clamped_nodes.extend(sw.iter().map(|&a| offset + a)),
                Some((w, w_offset)) => {
                    let seats = w.node_set(seat_set);
                    for &a in &sw {
                        let t = crate::geometry::theta_of(&mesh.nodes[a]);
                        let found = seats.iter().copied().find(|&s| {
                            let d = (crate::geometry::theta_of(&w.nodes[s]) - t)
                                .rem_euclid(std::f64::consts::TAU);
                            d.min(std::f64::consts::TAU - d) < 1e-9
                        });
                        let Some(s) = found else {
                            return Err(bad(format!(
                                "sidewall.model = \"membrane\" needs a wheel bead seat node at every ring station (theta = {:.4} rad has none in `{seat_set}`): set wheel.mesh.circumferential_elements = mesh.circumferential_elements ({nc})",
                                t
                            )));
                        };
                        mesh.nodes[a] = w.nodes[s];
                        shared.push((offset + a, w_offset + s));
                    }
                }
            }
        }
        let area: f64 = crate::model::sidewall::tributary_areas(&mesh).iter().sum();
        let wall = config.sidewall_mass().wall;
        let density = wall / (mw.thickness * area);
        mesh.materials[0].density = density;
        Ok(MembraneSidewall {
            mesh,
            offset,
            lamina: OrthotropicLamina {
                modulus_1: mw.circumferential_modulus,
                modulus_2: mw.meridional_modulus,
                shear_modulus: mw.shear_modulus,
                poisson_21: mw.poisson_ratio,
            },
            loss_factor: mw.loss_factor,
            shared_nodes: shared,
            clamped_nodes,
            arcs,
            density,
            area,
        })
    }

    /// The raw DOFs clamped on the rigid wheel: all six of every bead node.
    pub fn clamped_dofs(&self) -> Vec<usize> {
        self.clamped_nodes
            .iter()
            .flat_map(|&n| (0..6).map(move |c| DofMap::raw_structural(n, c)))
            .collect()
    }
}
