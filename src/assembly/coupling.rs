//! Structural-acoustic coupling matrix `S` between shell structures (treadband ring, rim) and
//! the air cavity, for non-matching meshes.
//!
//! # Formulation (u-p, Zienkiewicz & Taylor vol. 1 ch. 19; Everstine 1981, "A symmetric
//! potential formulation for fluid-structure interaction", J. Sound Vib. 79; Sandberg &
//! Ohayon, "Computational Aspects of Structural Acoustics and Vibration", 2008)
//!
//! Let `n` be the unit normal of the fluid boundary `Gamma` pointing OUT of the air, INTO the
//! structure. On the wetted wall the normal acceleration of the air equals the wall's, and by
//! the linear Euler equation `rho u''_f = -grad p`:
//!
//! ```text
//!   -(1/rho) dp/dn = u''. n        on Gamma
//! ```
//!
//! The weak Helmholtz equation ([`crate::element::acoustic_hex8`]) has the boundary term
//! `int_Gamma w (1/rho) dp/dn dGamma = -int_Gamma w n . u'' dGamma`. With `p = N_f p`,
//! `u = N_s u` (structural shape functions evaluated at the wetted points) this is
//! `-S^T u''`, with
//!
//! ```text
//!   S = int_Gamma N_s^T n N_f dGamma          (structural DOFs x pressure DOFs)
//! ```
//!
//! The gas pushes the wall along `n` (outward of the air) with the traction `p n`; its virtual
//! work `int_Gamma du . n p dGamma = du^T S p` is the load `S p` on the structure. Together:
//!
//! ```text
//!   [ M_s   0  ] [u'']   [ K_s  -S  ] [u]   [f]
//!   [ S^T  M_f ] [p''] + [  0   K_f ] [p] = [0]
//! ```
//!
//! an unsymmetric pencil with real spectrum. For a closed (rigid-walled apart from the
//! coupled surfaces) cavity it keeps one zero eigenvalue: a uniform pressure `p = 1 p0` with
//! the static structural response `K_s u = S 1 p0` solves `K x = 0` (the u-p formulation's
//! well-known static mode, physically the inflation load case); it must be skipped, or
//! removed by the mass-conservation constraint `1^T M_f p = -1^T S^T u` (Morand & Ohayon,
//! "Fluid Structure Interaction", 1995, ch. 8). For a symmetric eigenproblem use Everstine's
//! velocity potential (`p = -rho phi'`, giving symmetric mass/stiffness and a symmetric
//! gyroscopic-like coupling in the damping position), or Morand & Ohayon's symmetric (u, p,
//! phi) form; the dense tests here solve the unsymmetric pencil with QZ
//! ([`crate::solve::cavity_modes::dense_unsymmetric_modes`]).
//!
//! # Non-matching meshes
//!
//! The fluid faces need not coincide with the shell elements: the cavity boundary is the ring's
//! inner surface (`R_out - h`) while the ring shell is at its mid-surface (`R_out - h/2`), and
//! the divisions differ. `S` is integrated on the FLUID side: on every wetted fluid face, an
//! `n_g x n_g` Gauss-Legendre rule (default 4 x 4: exact for matching bilinear meshes, whose
//! integrand `N_s n N_f dA` is of degree 3 in each direction); each Gauss point is projected
//! onto the shell surface (candidate elements from a uniform bucket grid of inflated bounding
//! boxes, then the closest point on each bilinear element by projected Gauss-Newton on
//! `(r, s)` clamped to `[-1, 1]^2`), and the structural bilinear shape functions are evaluated
//! there. Because they form a partition of unity, rigid translations are transferred exactly
//! whatever the mismatch: `sum_j (S^T t)_j = t . int_Gamma n dGamma`.
//!
//! Translations couple directly. The rotations (6-DOF shell nodes) enter only through the
//! offset between the shell surface and the wetted point, `r_off = x_gamma - x_shell`
//! (rigid-normal kinematics: `u(x_gamma) = u + theta x r_off`): `n . (theta x r_off) =
//! theta . (r_off x n)`. For the ring, `r_off = -(h/2) e_r` is parallel to `n = e_r`, so this
//! term vanishes identically (and it is second order wherever the normals nearly agree); it is
//! therefore off by default ([`CouplingOptions::include_rotations`]).

use std::collections::{BTreeMap, HashMap};

use faer::sparse::{SparseColMat, Triplet};
use rayon::prelude::*;

use super::{BlockDofs, DofMap, SparsityPattern, STRUCTURAL_DOFS_PER_NODE};
use crate::geometry::{cross, dot, sub, Vec3};
use crate::mesh::{HexFace, HexMesh, ShellMesh};

/// How the coupling is integrated.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CouplingOptions {
    /// Gauss points per direction on each fluid face (1..=10).
    pub gauss_points: usize,
    /// Couple the shell rotations through the offset of the wetted surface (see the module
    /// documentation; zero for the ring).
    pub include_rotations: bool,
    /// Largest accepted distance (m) from a wetted point to the shell surface; `None` =
    /// per shell element, its thickness plus a quarter of its longest diagonal.
    pub max_distance: Option<f64>,
}

impl Default for CouplingOptions {
    fn default() -> Self {
        CouplingOptions {
            gauss_points: 4,
            include_rotations: false,
            max_distance: None,
        }
    }
}

/// Why a coupling matrix cannot be built.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum CouplingError {
    /// A wetted point found no shell element near enough.
    #[error("wetted fluid face {face}: Gauss point {point:?} is {distance:.4e} m from the nearest shell element (allowed {allowed:.4e} m): the structure does not cover this part of the wetted surface; check the face set, the node offset or CouplingOptions::max_distance")]
    NoStructureNear {
        /// Face index in the given face list.
        face: usize,
        /// The point (m).
        point: Vec3,
        /// Distance to the closest element found (infinite if none in range).
        distance: f64,
        /// The tolerance.
        allowed: f64,
    },
    /// Unusable options.
    #[error("coupling option {field} = {value} is invalid: {allowed}")]
    BadOption {
        /// Which option.
        field: &'static str,
        /// The value.
        value: f64,
        /// What is allowed.
        allowed: &'static str,
    },
    /// A node number outside the DOF map.
    #[error("{what} node {node} is outside the DOF map ({available} nodes): check the node offset of the structural part and the acoustic numbering")]
    NodeOutsideDofMap {
        /// "structural" or "acoustic".
        what: &'static str,
        /// The node.
        node: usize,
        /// Nodes of that kind in the map.
        available: usize,
    },
    /// An empty structural mesh.
    #[error("the structural shell mesh has no elements")]
    EmptyStructure,
}

/// The coupling of one wetted fluid face: a dense block, column-major, rows = the six DOFs of
/// each touched structural node (in `structural_nodes` order), columns = the face's four
/// pressures.
#[derive(Debug, Clone, PartialEq)]
pub struct CouplingBlock {
    /// Global structural node numbers (offset applied), ascending.
    pub structural_nodes: Vec<usize>,
    /// Equations of the rows (6 per node, `None` = constrained).
    pub structural_dofs: Vec<Option<usize>>,
    /// Equations of the four face pressures.
    pub pressure_dofs: [Option<usize>; 4],
    /// Values (`structural_dofs.len() x 4`, column-major).
    pub values: Vec<f64>,
}

impl CouplingBlock {
    /// The block transposed (`4 x structural_dofs.len()`, column-major), for `S^T`.
    pub fn transposed_values(&self) -> Vec<f64> {
        let nr = self.structural_dofs.len();
        let mut t = vec![0.0; nr * 4];
        for j in 0..4 {
            for i in 0..nr {
                t[j + 4 * i] = self.values[i + nr * j];
            }
        }
        t
    }
}

/// The assembled coupling `S` in the equation numbering of a [`DofMap`] (structural equations
/// are numbered before the pressures).
#[derive(Debug, Clone)]
pub struct Coupling {
    blocks: Vec<CouplingBlock>,
    n_free: usize,
    n_free_structural: usize,
}

impl Coupling {
    /// The per-face blocks.
    pub fn blocks(&self) -> &[CouplingBlock] {
        &self.blocks
    }

    /// Blocks of `S` (rows structural, columns pressure) for [`SparsityPattern::from_blocks`]
    /// of the coupled stiffness `[K_s -S; 0 K_f]`.
    pub fn block_dofs(&self) -> impl Iterator<Item = BlockDofs<'_>> + Clone {
        self.blocks.iter().map(|b| BlockDofs {
            rows: &b.structural_dofs,
            cols: &b.pressure_dofs,
        })
    }

    /// Blocks of `S^T` (rows pressure, columns structural) for the coupled mass
    /// `[M_s 0; S^T M_f]`.
    pub fn transposed_block_dofs(&self) -> impl Iterator<Item = BlockDofs<'_>> + Clone {
        self.blocks.iter().map(|b| BlockDofs {
            rows: &b.pressure_dofs,
            cols: &b.structural_dofs,
        })
    }

    /// Adds `scale * S` into the values of a pattern that contains [`Self::block_dofs`]
    /// (`scale = -1` for the coupled stiffness).
    pub fn add_to(&self, pattern: &SparsityPattern, values: &mut [f64], scale: f64) {
        for (b, d) in self.blocks.iter().zip(self.block_dofs()) {
            let v: Vec<f64> = b.values.iter().map(|x| scale * x).collect();
            pattern.add_block(values, d, &v);
        }
    }

    /// Adds `scale * S^T` into the values of a pattern that contains
    /// [`Self::transposed_block_dofs`] (`scale = 1` for the coupled mass).
    pub fn add_transpose_to(&self, pattern: &SparsityPattern, values: &mut [f64], scale: f64) {
        for (b, d) in self.blocks.iter().zip(self.transposed_block_dofs()) {
            let v: Vec<f64> = b.transposed_values().iter().map(|x| scale * x).collect();
            pattern.add_block(values, d, &v);
        }
    }

    /// `out += S p` in the full equation numbering (`p` and `out` of length `n_free`; only the
    /// pressure entries of `p` are read).
    pub fn apply(&self, p: &[f64], out: &mut [f64]) {
        for b in &self.blocks {
            let nr = b.structural_dofs.len();
            for (j, pj) in b.pressure_dofs.iter().enumerate() {
                let Some(pj) = *pj else { continue };
                for (i, ri) in b.structural_dofs.iter().enumerate() {
                    if let Some(ri) = *ri {
                        out[ri] += b.values[i + nr * j] * p[pj];
                    }
                }
            }
        }
    }

    /// `out += S^T u` in the full equation numbering.
    pub fn apply_transpose(&self, u: &[f64], out: &mut [f64]) {
        for b in &self.blocks {
            let nr = b.structural_dofs.len();
            for (j, pj) in b.pressure_dofs.iter().enumerate() {
                let Some(pj) = *pj else { continue };
                let mut s = 0.0;
                for (i, ri) in b.structural_dofs.iter().enumerate() {
                    if let Some(ri) = *ri {
                        s += b.values[i + nr * j] * u[ri];
                    }
                }
                out[pj] += s;
            }
        }
    }

    /// Number of free equations of the DOF map.
    pub fn n_free(&self) -> usize {
        self.n_free
    }

    /// Number of free structural equations.
    pub fn n_free_structural(&self) -> usize {
        self.n_free_structural
    }

    /// `S` as a sparse `n_free_structural x n_free_pressure` matrix (rows: structural
    /// equations; columns: pressure equation minus `n_free_structural`).
    pub fn to_sparse(&self) -> SparseColMat<usize, f64> {
        let ns = self.n_free_structural;
        let mut trip = Vec::new();
        for b in &self.blocks {
            let nr = b.structural_dofs.len();
            for (j, pj) in b.pressure_dofs.iter().enumerate() {
                let Some(pj) = *pj else { continue };
                for (i, ri) in b.structural_dofs.iter().enumerate() {
                    if let Some(ri) = *ri {
                        let v = b.values[i + nr * j];
                        if v != 0.0 {
                            trip.push(Triplet::new(ri, pj - ns, v));
                        }
                    }
                }
            }
        }
        SparseColMat::try_new_from_triplets(ns, self.n_free - ns, &trip)
            .expect("coupling triplets are within the DOF map")
    }
}

/// Gauss-Legendre abscissas and weights on [-1, 1] (Newton on the Legendre recurrence,
/// Press et al., "Numerical Recipes", 3rd ed., Sec. 4.6 `gauleg`).
pub fn gauss_legendre(n: usize) -> (Vec<f64>, Vec<f64>) {
    let mut x = vec![0.0; n];
    let mut w = vec![0.0; n];
    for i in 0..n.div_ceil(2) {
        let mut z = (std::f64::consts::PI * (i as f64 + 0.75) / (n as f64 + 0.5)).cos();
        let mut pp = 0.0;
        for _ in 0..100 {
            let (mut p1, mut p2) = (1.0, 0.0);
            for j in 0..n {
                let p3 = p2;
                p2 = p1;
                p1 = ((2 * j + 1) as f64 * z * p2 - j as f64 * p3) / (j + 1) as f64;
            }
            pp = n as f64 * (z * p1 - p2) / (z * z - 1.0);
            let z1 = z;
            z = z1 - p1 / pp;
            if (z - z1).abs() < 1e-15 {
                break;
            }
        }
        x[i] = -z;
        x[n - 1 - i] = z;
        w[i] = 2.0 / ((1.0 - z * z) * pp * pp);
        w[n - 1 - i] = w[i];
    }
    (x, w)
}

/// Bilinear quad shape functions at `(r, s)`, node order `(-1,-1), (1,-1), (1,1), (-1,1)`.
#[inline]
pub fn quad_shape_functions(r: f64, s: f64) -> [f64; 4] {
    [
        0.25 * (1.0 - r) * (1.0 - s),
        0.25 * (1.0 + r) * (1.0 - s),
        0.25 * (1.0 + r) * (1.0 + s),
        0.25 * (1.0 - r) * (1.0 + s),
    ]
}

/// Point and tangents `(x, dx/dr, dx/ds)` of a bilinear quad.
#[inline]
pub fn quad_map(x: &[Vec3; 4], r: f64, s: f64) -> (Vec3, Vec3, Vec3) {
    let n = quad_shape_functions(r, s);
    let dr = [
        -0.25 * (1.0 - s),
        0.25 * (1.0 - s),
        0.25 * (1.0 + s),
        -0.25 * (1.0 + s),
    ];
    let ds = [
        -0.25 * (1.0 - r),
        -0.25 * (1.0 + r),
        0.25 * (1.0 + r),
        0.25 * (1.0 - r),
    ];
    let mut p = [0.0; 3];
    let mut tr = [0.0; 3];
    let mut ts = [0.0; 3];
    for a in 0..4 {
        for c in 0..3 {
            p[c] += n[a] * x[a][c];
            tr[c] += dr[a] * x[a][c];
            ts[c] += ds[a] * x[a][c];
        }
    }
    (p, tr, ts)
}

/// Closest point of a bilinear quad to `p`: projected Gauss-Newton on `(r, s)` clamped to
/// `[-1, 1]^2`. Returns `(r, s, closest point)`.
fn project_on_quad(x: &[Vec3; 4], p: Vec3) -> (f64, f64, Vec3) {
    let (mut r, mut s) = (0.0f64, 0.0f64);
    let mut q = quad_map(x, r, s).0;
    for _ in 0..50 {
        let (xq, tr, ts) = quad_map(x, r, s);
        q = xq;
        let d = sub(p, xq);
        let (a11, a12, a22) = (dot(tr, tr), dot(tr, ts), dot(ts, ts));
        let (b1, b2) = (dot(tr, d), dot(ts, d));
        let det = a11 * a22 - a12 * a12;
        if det <= 0.0 {
            break;
        }
        let dr = (a22 * b1 - a12 * b2) / det;
        let ds = (a11 * b2 - a12 * b1) / det;
        let (rn, sn) = ((r + dr).clamp(-1.0, 1.0), (s + ds).clamp(-1.0, 1.0));
        let step = (rn - r).abs() + (sn - s).abs();
        r = rn;
        s = sn;
        if step < 1e-14 {
            q = quad_map(x, r, s).0;
            break;
        }
    }
    (r, s, q)
}

/// Uniform bucket grid over the shell elements' bounding boxes, inflated by each element's
/// search distance.
struct ShellLocator<'a> {
    mesh: &'a ShellMesh,
    allowed: Vec<f64>,
    origin: Vec3,
    cell: f64,
    buckets: HashMap<[i64; 3], Vec<usize>>,
}

impl<'a> ShellLocator<'a> {
    fn new(mesh: &'a ShellMesh, max_distance: Option<f64>) -> Self {
        let coords = |e: usize| mesh.elements[e].nodes.map(|n| mesh.nodes[n]);
        let mut allowed = Vec::with_capacity(mesh.elements.len());
        let mut boxes = Vec::with_capacity(mesh.elements.len());
        let mut size_sum = 0.0;
        let mut origin = [f64::INFINITY; 3];
        for (e, el) in mesh.elements.iter().enumerate() {
            let x = coords(e);
            let diag = sub(x[2], x[0]).map(f64::abs);
            let diag2 = sub(x[3], x[1]).map(f64::abs);
            let size = dot(diag, diag).sqrt().max(dot(diag2, diag2).sqrt());
            size_sum += size;
            let d = max_distance.unwrap_or(el.thickness + 0.25 * size);
            allowed.push(d);
            let mut lo = [f64::INFINITY; 3];
            let mut hi = [f64::NEG_INFINITY; 3];
            for p in &x {
                for c in 0..3 {
                    lo[c] = lo[c].min(p[c] - d);
                    hi[c] = hi[c].max(p[c] + d);
                    origin[c] = origin[c].min(lo[c]);
                }
            }
            boxes.push((lo, hi));
        }
        let cell = (size_sum / mesh.elements.len().max(1) as f64).max(1e-9);
        let mut buckets: HashMap<[i64; 3], Vec<usize>> = HashMap::new();
        for (e, (lo, hi)) in boxes.iter().enumerate() {
            let a = Self::index(origin, cell, *lo);
            let b = Self::index(origin, cell, *hi);
            for i in a[0]..=b[0] {
                for j in a[1]..=b[1] {
                    for k in a[2]..=b[2] {
                        buckets.entry([i, j, k]).or_default().push(e);
                    }
                }
            }
        }
        ShellLocator {
            mesh,
            allowed,
            origin,
            cell,
            buckets,
        }
    }

    fn index(origin: Vec3, cell: f64, p: Vec3) -> [i64; 3] {
        [0, 1, 2].map(|c| ((p[c] - origin[c]) / cell).floor() as i64)
    }

    /// The closest element within its allowed distance: `(element, r, s, closest point,
    /// distance)`, or the smallest distance seen and its tolerance.
    fn locate(&self, p: Vec3) -> Result<(usize, f64, f64, Vec3), (f64, f64)> {
        let key = Self::index(self.origin, self.cell, p);
        let mut best: Option<(usize, f64, f64, Vec3, f64)> = None;
        let mut nearest_rejected = (f64::INFINITY, 0.0);
        if let Some(cands) = self.buckets.get(&key) {
            for &e in cands {
                let x = self.mesh.elements[e].nodes.map(|n| self.mesh.nodes[n]);
                let (r, s, q) = project_on_quad(&x, p);
                let dv = sub(p, q);
                let dist = dot(dv, dv).sqrt();
                if dist > self.allowed[e] {
                    if dist < nearest_rejected.0 {
                        nearest_rejected = (dist, self.allowed[e]);
                    }
                    continue;
                }
                if best.is_none_or(|b| dist < b.4) {
                    best = Some((e, r, s, q, dist));
                }
            }
        }
        match best {
            Some((e, r, s, q, _)) => Ok((e, r, s, q)),
            None => Err(nearest_rejected),
        }
    }
}

/// Builds `S` for the wetted fluid `faces` of `fluid` (outward-oriented, see
/// [`crate::mesh::HexFace`]) against the shell `structure`, whose node `i` is global structural
/// node `node_offset + i` of `dofs`; fluid node `j` is acoustic node `j` of `dofs`.
pub fn coupling_matrix(
    fluid: &HexMesh,
    faces: &[HexFace],
    structure: &ShellMesh,
    node_offset: usize,
    dofs: &DofMap,
    options: &CouplingOptions,
) -> Result<Coupling, CouplingError> {
    if !(1..=10).contains(&options.gauss_points) {
        return Err(CouplingError::BadOption {
            field: "gauss_points",
            value: options.gauss_points as f64,
            allowed: "1 to 10 points per direction",
        });
    }
    if let Some(d) = options.max_distance {
        if !(d > 0.0 && d.is_finite()) {
            return Err(CouplingError::BadOption {
                field: "max_distance",
                value: d,
                allowed: "a positive, finite distance in m",
            });
        }
    }
    if structure.elements.is_empty() {
        return Err(CouplingError::EmptyStructure);
    }
    let last_structural = node_offset + structure.nodes.len();
    if last_structural > dofs.structural_nodes() {
        return Err(CouplingError::NodeOutsideDofMap {
            what: "structural",
            node: last_structural - 1,
            available: dofs.structural_nodes(),
        });
    }
    if let Some(&n) = faces
        .iter()
        .flat_map(|f| f.nodes.iter())
        .find(|&&n| n >= dofs.pressure_nodes() || n >= fluid.nodes.len())
    {
        return Err(CouplingError::NodeOutsideDofMap {
            what: "acoustic",
            node: n,
            available: dofs.pressure_nodes().min(fluid.nodes.len()),
        });
    }
    let locator = ShellLocator::new(structure, options.max_distance);
    let (gx, gw) = gauss_legendre(options.gauss_points);
    let rot = options.include_rotations;
    let blocks: Result<Vec<CouplingBlock>, CouplingError> = faces
        .par_iter()
        .enumerate()
        .map(|(fi, face)| {
            let xf = fluid.face_coords(face);
            // per touched structural node: 6 x 4 entries
            let mut acc: BTreeMap<usize, [[f64; 4]; 6]> = BTreeMap::new();
            for (a, &s) in gx.iter().enumerate() {
                for (b, &t) in gx.iter().enumerate() {
                    let (p, ts, tt) = quad_map(&xf, s, t);
                    // n dA = (x_s x x_t) ds dt, outward by the face orientation
                    let nda = cross(ts, tt);
                    let w = gw[a] * gw[b];
                    let nf = quad_shape_functions(s, t);
                    let (e, r, q, xs) = locator.locate(p).map_err(|(distance, allowed)| {
                        CouplingError::NoStructureNear {
                            face: fi,
                            point: p,
                            distance,
                            allowed,
                        }
                    })?;
                    let ns = quad_shape_functions(r, q);
                    let moment = if rot {
                        cross(sub(p, xs), nda)
                    } else {
                        [0.0; 3]
                    };
                    for (k, &node) in structure.elements[e].nodes.iter().enumerate() {
                        let entry = acc.entry(node_offset + node).or_insert([[0.0; 4]; 6]);
                        for c in 0..3 {
                            for (j, nfj) in nf.iter().enumerate() {
                                entry[c][j] += w * ns[k] * nda[c] * nfj;
                                if rot {
                                    entry[3 + c][j] += w * ns[k] * moment[c] * nfj;
                                }
                            }
                        }
                    }
                }
            }
            let structural_nodes: Vec<usize> = acc.keys().copied().collect();
            let mut structural_dofs = Vec::with_capacity(6 * structural_nodes.len());
            dofs.structural_element_dofs(&structural_nodes, &mut structural_dofs);
            let nr = structural_dofs.len();
            let mut values = vec![0.0; nr * 4];
            for (i, v) in acc.values().enumerate() {
                for c in 0..STRUCTURAL_DOFS_PER_NODE {
                    for j in 0..4 {
                        values[6 * i + c + nr * j] = v[c][j];
                    }
                }
            }
            Ok(CouplingBlock {
                structural_nodes,
                structural_dofs,
                pressure_dofs: face.nodes.map(|n| dofs.pressure(n)),
                values,
            })
        })
        .collect();
    Ok(Coupling {
        blocks: blocks?,
        n_free: dofs.n_free(),
        n_free_structural: dofs.n_free_structural(),
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn gauss_legendre_integrates_polynomials_exactly() {
        for n in 1..=10 {
            let (x, w) = gauss_legendre(n);
            for deg in 0..(2 * n) {
                let q: f64 = x.iter().zip(&w).map(|(x, w)| w * x.powi(deg as i32)).sum();
                let exact = if deg % 2 == 0 {
                    2.0 / (deg + 1) as f64
                } else {
                    0.0
                };
                assert!((q - exact).abs() < 1e-14, "n {n} deg {deg}: {q}");
            }
        }
    }

    #[test]
    fn projection_finds_the_closest_point_of_a_warped_quad() {
        let x = [
            [0.0, 0.0, 0.0],
            [1.0, 0.0, 0.1],
            [1.2, 1.0, -0.05],
            [0.0, 0.9, 0.0],
        ];
        let (r0, s0) = (0.3, -0.4);
        let (p0, tr, ts) = quad_map(&x, r0, s0);
        let n = cross(tr, ts);
        let len = dot(n, n).sqrt();
        let p = [0, 1, 2].map(|c| p0[c] + 0.05 * n[c] / len);
        let (r, s, q) = project_on_quad(&x, p);
        assert!((r - r0).abs() < 1e-10 && (s - s0).abs() < 1e-10, "{r} {s}");
        assert!(dot(sub(q, p0), sub(q, p0)) < 1e-20);
        // outside the element: clamped to the edge
        let (r, _, _) = project_on_quad(&x, [3.0, 0.5, 0.0]);
        assert_eq!(r, 1.0);
    }
}
