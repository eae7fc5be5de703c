//! Cyclic (rotational) symmetry of a model: the sector map and the harmonic matrices.
//!
//! A model is rotationally periodic with `N` sectors when rotating it by `alpha = 2 pi / N`
//! about the spin axis `y` maps every node onto a node, every element onto an element, and the
//! constraints onto themselves. Then every assembled matrix `A` (stiffness, the unsymmetric
//! inflated tangent, mass, damping, the acoustic matrices, the structure-air coupling) commutes
//! with that rotation, and the displacement fields of circumferential harmonic `n`,
//!
//! ```text
//!   u(node g) = e^{i n s alpha} R(s alpha) v(master of g)     (g = the s-th image of its master)
//! ```
//!
//! span invariant subspaces of `A` (`R` the 3x3 rotation of the translations and of the rotation
//! vector; pressures are scalars). The harmonic matrix `A_n = (1/N) E_n^H A E_n` (`E_n` the
//! expansion above) is therefore an exact block of `A` in a new basis: the eigenvalues of
//! `(K, M)` are the union over `n = 0 .. N-1` of those of `(K_n, M_n)`, and `K^-1 f` is the sum
//! of the harmonics' responses. This is the standard cyclic symmetry reduction (Thomas 1979,
//! "Dynamics of rotationally periodic structures", Int. J. Numer. Meth. Eng. 14; the
//! NASTRAN/ANSYS/CalculiX cyclic symmetry); here it is applied to the assembled matrices, so
//! its answers are those of the 3-D mesh, not of an approximation.
//!
//! The harmonic matrices are built from the *circulant blocks* `B_d`: with the entries of `A`
//! rotated into their masters' frames, `B_d` collects those coupling a node of sector `s` to one
//! of sector `s + d`, and `A_n = sum_d e^{i n d alpha} B_d`. Harmonics `n` and `N - n` are
//! complex conjugates, so only `n = 0 ..= N/2` are solved. Each is written in real form over the
//! cosine and sine fields `u_g = R_s (a cos(n s alpha) + b sin(n s alpha))`, normalized so that
//! the expansion `E_n` has orthonormal columns:
//!
//! ```text
//!   n = 0, 2n = N:   A^_n = Re A_n                      (size m)
//!   otherwise:       A^_n = [Re A_n, Im A_n; -Im A_n, Re A_n]   (size 2m)
//! ```
//!
//! For `0 < n < N/2` every eigenvalue of the real form appears twice (the cosine and the sine
//! standing wave of the 3-D model's double mode), exactly.

use std::collections::HashMap;

use faer::sparse::{SparseColMat, SymbolicSparseColMat};

use super::matrices::{AcousticMatrices, SystemMatrices};
use crate::assembly::{DofKind, DofMap};
use crate::geometry::{theta_of, Vec3};

/// Which copy of a master node a node is: `node = R(sector alpha) master`.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
struct NodeImage {
    /// Index of the master node (in the master list of its kind).
    master: usize,
    /// Sector `s` of the node, `0 .. N`.
    sector: usize,
}

/// Where an equation sits in the harmonic numbering.
#[derive(Debug, Clone, Copy)]
struct EquationImage {
    /// Master node index.
    master: usize,
    /// Component (0..6 structural; 0 for a pressure).
    component: usize,
    /// Sector of the node.
    sector: usize,
}

/// The rotation `R(beta)` about `+y` that takes `theta` to `theta + beta` (see
/// [`crate::geometry`]: `x = r cos theta`, `z = -r sin theta`).
pub fn rotation_about_axis(beta: f64) -> [[f64; 3]; 3] {
    let (s, c) = beta.sin_cos();
    [[c, 0.0, s], [0.0, 1.0, 0.0], [-s, 0.0, c]]
}

fn rotate(r: &[[f64; 3]; 3], p: &Vec3) -> Vec3 {
    [
        r[0][0] * p[0] + r[0][1] * p[1] + r[0][2] * p[2],
        r[1][0] * p[0] + r[1][1] * p[1] + r[1][2] * p[2],
        r[2][0] * p[0] + r[2][1] * p[1] + r[2][2] * p[2],
    ]
}

/// The sector map of one kind of node (structural or acoustic).
#[derive(Debug, Clone)]
struct NodeMap {
    images: Vec<NodeImage>,
    masters: Vec<usize>,
}

/// Finds, for each node, its master in sector 0 and its sector, or says why the nodes are not
/// periodic with `sectors` sectors.
fn map_nodes(nodes: &[Vec3], sectors: usize, what: &str) -> Result<NodeMap, String> {
    if nodes.is_empty() {
        return Ok(NodeMap {
            images: Vec::new(),
            masters: Vec::new(),
        });
    }
    let alpha = std::f64::consts::TAU / sectors as f64;
    let scale = nodes
        .iter()
        .map(|p| p[0].abs().max(p[1].abs()).max(p[2].abs()))
        .fold(0.0f64, f64::max)
        .max(f64::MIN_POSITIVE);
    let cell = 1e-6 * scale;
    let tol = 1e-8 * scale;
    let key = |p: &Vec3| -> [i64; 3] { [0, 1, 2].map(|c| (p[c] / cell).round() as i64) };
    // sector of every node: the nodes at theta = k alpha (sector faces) belong to sector k
    let mut sector_of = Vec::with_capacity(nodes.len());
    for p in nodes {
        let r = (p[0] * p[0] + p[2] * p[2]).sqrt();
        if r < 1e-6 * scale {
            return Err(format!(
                "a {what} node lies on the spin axis: it has no sector"
            ));
        }
        let t = theta_of(p) / alpha;
        sector_of.push(((t + 1e-6).floor() as i64).rem_euclid(sectors as i64) as usize);
    }
    let mut masters = Vec::new();
    let mut index: HashMap<[i64; 3], Vec<usize>> = HashMap::new();
    for (g, &s) in sector_of.iter().enumerate() {
        if s == 0 {
            index.entry(key(&nodes[g])).or_default().push(masters.len());
            masters.push(g);
        }
    }
    if masters.len() * sectors != nodes.len() {
        return Err(format!(
            "{} {what} nodes are not {sectors} copies of the {} nodes of one sector",
            nodes.len(),
            masters.len()
        ));
    }
    let mut images = Vec::with_capacity(nodes.len());
    let mut seen = vec![false; masters.len() * sectors];
    for (g, &s) in sector_of.iter().enumerate() {
        let p0 = rotate(&rotation_about_axis(-(s as f64) * alpha), &nodes[g]);
        let k = key(&p0);
        let mut best: Option<(usize, f64)> = None;
        for dx in -1..=1 {
            for dy in -1..=1 {
                for dz in -1..=1 {
                    if let Some(list) = index.get(&[k[0] + dx, k[1] + dy, k[2] + dz]) {
                        for &m in list {
                            let q = nodes[masters[m]];
                            let d = ((q[0] - p0[0]).powi(2)
                                + (q[1] - p0[1]).powi(2)
                                + (q[2] - p0[2]).powi(2))
                            .sqrt();
                            // coincident nodes (two parts sharing DOFs at one point): the
                            // first master of that point not yet taken in this sector, so
                            // the k-th coincident node maps to the k-th coincident master
                            let taken = seen[m * sectors + s];
                            let better = match best {
                                None => true,
                                Some((bm, bd)) => {
                                    let b_taken = seen[bm * sectors + s];
                                    (b_taken && !taken && d <= bd + tol)
                                        || (b_taken == taken && d < bd - tol)
                                }
                            };
                            if d <= tol && better {
                                best = Some((m, d));
                            }
                        }
                    }
                }
            }
        }
        let Some((m, _)) = best else {
            return Err(format!(
                "{what} node {g} rotated back by {s} sectors matches no node of sector 0: the mesh is not periodic with {sectors} sectors"
            ));
        };
        if std::mem::replace(&mut seen[m * sectors + s], true) {
            return Err(format!("two {what} nodes are the same image of one master"));
        }
        images.push(NodeImage {
            master: m,
            sector: s,
        });
    }
    Ok(NodeMap { images, masters })
}

/// The cyclic symmetry of a model: sector count, node and equation maps, and the harmonic
/// equation numbering (the free equations of the master nodes of sector 0: structural ones,
/// then pressures).
#[derive(Debug, Clone)]
pub struct CyclicSymmetry {
    sectors: usize,
    structural: NodeMap,
    pressure: NodeMap,
    /// Harmonic equation of (master node, component).
    master_equation: Vec<[Option<usize>; 6]>,
    /// Per full structural equation.
    structural_equations: Vec<EquationImage>,
    /// Full structural equation of each harmonic structural equation (the master's).
    harmonic_structural: Vec<usize>,
    /// Pressure equation (cavity node) of each harmonic pressure equation.
    harmonic_pressure: Vec<usize>,
}

/// Which rows of a matrix hold its circulant blocks.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Rows {
    /// The matrix is assembled from the elements of one sector: every entry counts.
    Sector,
    /// The matrix is the whole 3-D model's: the rows of sector 0 hold each block once.
    MasterRowsOfFullModel,
}

/// The kind of unknown a matrix side refers to.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Side {
    /// Structural equations (six DOFs per node, global Cartesian components).
    Structural,
    /// Pressure equations (one per cavity node).
    Pressure,
}

/// The circulant blocks `B_d` of one matrix (see the module docs), on one merged sparsity
/// pattern so that every harmonic's real form is a weighted sum of value arrays.
#[derive(Debug, Clone)]
pub struct CirculantBlocks {
    sectors: usize,
    rows: usize,
    cols: usize,
    /// Merged pattern (CSC) of all blocks.
    col_ptr: Vec<usize>,
    row_idx: Vec<usize>,
    /// `(d, values of B_d on the merged pattern)`.
    blocks: Vec<(usize, Vec<f64>)>,
}

impl CirculantBlocks {
    /// The real form `A^_n` of harmonic `n` (module docs), with orthonormal expansions.
    pub fn harmonic(&self, n: usize) -> SparseColMat<usize, f64> {
        let alpha = std::f64::consts::TAU / self.sectors as f64;
        let doubled = is_doubled(n, self.sectors);
        let nnz = self.row_idx.len();
        let mut re = vec![0.0; nnz];
        let mut im = vec![0.0; nnz];
        for (d, v) in &self.blocks {
            let (sn, cs) = (n as f64 * *d as f64 * alpha).sin_cos();
            for k in 0..nnz {
                re[k] += cs * v[k];
                im[k] += sn * v[k];
            }
        }
        let (r, c) = (self.rows, self.cols);
        if !doubled {
            let symbolic = SymbolicSparseColMat::new_checked(
                r,
                c,
                self.col_ptr.clone(),
                None,
                self.row_idx.clone(),
            );
            return SparseColMat::new(symbolic, re);
        }
        // [Re, Im; -Im, Re]: columns j (rows i, then r + i) and c + j (likewise)
        let mut col_ptr = Vec::with_capacity(2 * c + 1);
        let mut row_idx = Vec::with_capacity(4 * nnz);
        let mut val = Vec::with_capacity(4 * nnz);
        col_ptr.push(0);
        for half in 0..2 {
            for j in 0..c {
                let range = self.col_ptr[j]..self.col_ptr[j + 1];
                // upper rows: Re (left half) or Im (right half)
                for k in range.clone() {
                    row_idx.push(self.row_idx[k]);
                    val.push(if half == 0 { re[k] } else { im[k] });
                }
                // lower rows: -Im (left half) or Re (right half)
                for k in range {
                    row_idx.push(r + self.row_idx[k]);
                    val.push(if half == 0 { -im[k] } else { re[k] });
                }
                col_ptr.push(row_idx.len());
            }
        }
        let symbolic = SymbolicSparseColMat::new_checked(2 * r, 2 * c, col_ptr, None, row_idx);
        SparseColMat::new(symbolic, val)
    }
}

/// One entry of a matrix's contribution to its circulant blocks ([`CirculantPlan`]).
#[derive(Debug, Clone, Copy)]
struct CirculantTarget {
    /// Index into [`CirculantPlan::offsets`].
    block: usize,
    /// Position in the merged pattern.
    slot: usize,
    /// Rotation weight of the row component.
    row_weight: f64,
    /// Rotation weight of the column component.
    col_weight: f64,
}

/// The circulant-block map of one sparsity pattern ([`CyclicSymmetry::circulant_plan`]).
#[derive(Debug, Clone)]
pub struct CirculantPlan {
    sectors: usize,
    rows: usize,
    cols: usize,
    /// Merged pattern (CSC) of all blocks.
    col_ptr: Vec<usize>,
    row_idx: Vec<usize>,
    /// The sector offsets `d` that have entries, ascending.
    offsets: Vec<usize>,
    /// The pattern the plan was made for.
    input_shape: (usize, usize),
    input_col_ptr: Vec<usize>,
    input_row_idx: Vec<usize>,
    /// Entry `k` of the input (CSC order) goes to `targets[entry_ptr[k]..entry_ptr[k + 1]]`.
    entry_ptr: Vec<usize>,
    targets: Vec<CirculantTarget>,
}

impl CirculantPlan {
    /// Whether `a` has the sparsity pattern the plan was made for.
    pub fn fits(&self, a: &SparseColMat<usize, f64>) -> bool {
        let ar = a.as_ref();
        (a.nrows(), a.ncols()) == self.input_shape
            && ar.symbolic().col_ptr() == &self.input_col_ptr[..]
            && (0..a.ncols()).all(|j| {
                ar.row_idx_of_col_raw(j)
                    == &self.input_row_idx[self.input_col_ptr[j]..self.input_col_ptr[j + 1]]
            })
    }

    /// The circulant blocks of `a`, which must have the plan's pattern ([`Self::fits`]); the
    /// same sums in the same order as a plan made for `a` itself.
    pub fn blocks(&self, a: &SparseColMat<usize, f64>) -> CirculantBlocks {
        assert!(
            self.fits(a),
            "circulant plan used on another sparsity pattern"
        );
        let nnz = self.row_idx.len();
        let mut values: Vec<Vec<f64>> = vec![vec![0.0; nnz]; self.offsets.len()];
        let ar = a.as_ref();
        let mut k = 0;
        for j in 0..a.ncols() {
            for &v in ar.val_of_col(j) {
                for t in &self.targets[self.entry_ptr[k]..self.entry_ptr[k + 1]] {
                    values[t.block][t.slot] += t.row_weight * v * t.col_weight;
                }
                k += 1;
            }
        }
        CirculantBlocks {
            sectors: self.sectors,
            rows: self.rows,
            cols: self.cols,
            col_ptr: self.col_ptr.clone(),
            row_idx: self.row_idx.clone(),
            blocks: self.offsets.iter().copied().zip(values).collect(),
        }
    }
}

/// True when harmonic `n` of `sectors` has a cosine and a sine part (`0 < n < N/2`), i.e. its
/// eigenvalues are the 3-D model's double ones.
pub fn is_doubled(n: usize, sectors: usize) -> bool {
    n != 0 && 2 * n != sectors
}

impl CyclicSymmetry {
    /// Detects the cyclic symmetry with `sectors` sectors of a model whose structural nodes
    /// (global numbering) are `structural_nodes`, constrained by `dofmap`, with the acoustic
    /// nodes `pressure_nodes` (empty without a cavity). Errors say why the model is not
    /// periodic.
    pub fn detect(
        dofmap: &DofMap,
        structural_nodes: &[Vec3],
        pressure_nodes: &[Vec3],
        sectors: usize,
    ) -> Result<Self, String> {
        if sectors < 3 {
            return Err(format!(
                "{sectors} sectors: cyclic symmetry needs at least 3"
            ));
        }
        let structural = map_nodes(structural_nodes, sectors, "structural")?;
        let pressure = map_nodes(pressure_nodes, sectors, "cavity")?;
        let free = |g: usize| -> [bool; 6] {
            [0, 1, 2, 3, 4, 5].map(|c| dofmap.structural(g, c).is_some())
        };
        for (g, im) in structural.images.iter().enumerate() {
            let f = free(g);
            if f != free(structural.masters[im.master]) {
                return Err(format!(
                    "structural node {g} is constrained differently from its master in sector 0"
                ));
            }
            if f[0] != f[2] || f[3] != f[5] {
                return Err(format!(
                    "structural node {g} has x and z constrained differently: the constraint is not invariant under rotation about the spin axis"
                ));
            }
        }
        let mut master_equation = vec![[None; 6]; structural.masters.len()];
        let mut harmonic_structural = Vec::new();
        for (k, &g) in structural.masters.iter().enumerate() {
            if dofmap.shared_owner(g).is_some() {
                // a node sharing another's DOFs: its equations are its owner's
                continue;
            }
            for (c, slot) in master_equation[k].iter_mut().enumerate() {
                if let Some(eq) = dofmap.structural(g, c) {
                    *slot = Some(harmonic_structural.len());
                    harmonic_structural.push(eq);
                }
            }
        }
        let structural_equations = dofmap
            .kinds()
            .iter()
            .filter_map(|k| match k {
                DofKind::Structural { node, component } => {
                    let im = structural.images[*node];
                    Some(EquationImage {
                        master: im.master,
                        component: *component,
                        sector: im.sector,
                    })
                }
                DofKind::Pressure { .. } => None,
            })
            .collect();
        let harmonic_pressure = pressure.masters.clone();
        Ok(CyclicSymmetry {
            sectors,
            structural,
            pressure,
            master_equation,
            structural_equations,
            harmonic_structural,
            harmonic_pressure,
        })
    }

    /// Number of sectors `N`.
    pub fn sectors(&self) -> usize {
        self.sectors
    }

    /// The sector `0 .. N` of global structural node `node`.
    pub fn structural_sector(&self, node: usize) -> usize {
        self.structural.images[node].sector
    }

    /// Sector angle `2 pi / N` (rad).
    pub fn sector_angle(&self) -> f64 {
        std::f64::consts::TAU / self.sectors as f64
    }

    /// The harmonics solved: `0 ..= N/2`.
    pub fn harmonics(&self) -> std::ops::RangeInclusive<usize> {
        0..=self.sectors / 2
    }

    /// Structural unknowns of one sector (the complex harmonic size).
    pub fn structural_size(&self) -> usize {
        self.harmonic_structural.len()
    }

    /// Pressure unknowns of one sector.
    pub fn pressure_size(&self) -> usize {
        self.harmonic_pressure.len()
    }

    /// Size of the real form of harmonic `n` for `side`.
    pub fn harmonic_size(&self, n: usize, side: Side) -> usize {
        let m = match side {
            Side::Structural => self.structural_size(),
            Side::Pressure => self.pressure_size(),
        };
        if is_doubled(n, self.sectors) {
            2 * m
        } else {
            m
        }
    }

    /// Multiplicity in the 3-D model of each eigenvalue of harmonic `n` (1 or 2).
    pub fn multiplicity(&self, n: usize) -> usize {
        if is_doubled(n, self.sectors) {
            2
        } else {
            1
        }
    }

    /// The full structural equations of the master nodes, in harmonic order.
    pub fn master_structural_equations(&self) -> &[usize] {
        &self.harmonic_structural
    }

    /// (harmonic index, sector, component) of a full structural equation.
    fn structural_image(&self, eq: usize) -> (usize, usize, usize) {
        let e = self.structural_equations[eq];
        (e.master, e.sector, e.component)
    }

    /// The circulant blocks of a matrix with `rows` x `cols` sides.
    pub fn circulant_blocks(
        &self,
        a: &SparseColMat<usize, f64>,
        rows: Side,
        cols: Side,
        which: Rows,
    ) -> CirculantBlocks {
        self.circulant_plan(a, rows, cols, which).blocks(a)
    }

    /// Where each entry of a matrix with `a`'s sparsity pattern goes in its circulant blocks
    /// (the rotations into the masters' frames and the sector offsets, which depend on the
    /// pattern only): [`CirculantPlan::blocks`] then maps any values on that pattern, e.g. the
    /// tangent of every Newton iterate, without sorting triplets again.
    #[allow(clippy::needless_range_loop)] // 3x3 rotation algebra by component index
    pub fn circulant_plan(
        &self,
        a: &SparseColMat<usize, f64>,
        rows: Side,
        cols: Side,
        which: Rows,
    ) -> CirculantPlan {
        let n_sec = self.sectors;
        let alpha = self.sector_angle();
        let rotations: Vec<[[f64; 3]; 3]> = (0..n_sec)
            .map(|s| rotation_about_axis(s as f64 * alpha))
            .collect();
        // (harmonic equation, weight) of the master-frame components of a full equation
        let expand = |side: Side, eq: usize, out: &mut Vec<(usize, f64)>| -> usize {
            out.clear();
            match side {
                Side::Structural => {
                    let (m, s, c) = self.structural_image(eq);
                    let group = 3 * (c / 3);
                    let r = &rotations[s];
                    for cc in 0..3 {
                        let w = r[c - group][cc];
                        if w != 0.0 {
                            if let Some(h) = self.master_equation[m][group + cc] {
                                out.push((h, w));
                            }
                        }
                    }
                    s
                }
                Side::Pressure => {
                    let im = self.pressure.images[eq];
                    out.push((im.master, 1.0));
                    im.sector
                }
            }
        };
        // (offset d, harmonic row, harmonic column, row weight, column weight) per target, in
        // the order of the matrix's entries
        let mut raw: Vec<(usize, usize, usize, f64, f64)> = Vec::new();
        let mut entry_ptr = vec![0usize];
        let (mut ri, mut cj) = (Vec::new(), Vec::new());
        let ar = a.as_ref();
        for j in 0..a.ncols() {
            let sj = expand(cols, j, &mut cj);
            // explicit zeros are kept: the blocks' pattern is the matrix's, whatever its values
            // (a Newton solve reuses one symbolic factorization)
            for &i in ar.row_idx_of_col_raw(j) {
                let si = expand(rows, i, &mut ri);
                if !(which == Rows::MasterRowsOfFullModel && si != 0) {
                    let d = (sj + n_sec - si) % n_sec;
                    for &(hi, wi) in &ri {
                        for &(hj, wj) in &cj {
                            raw.push((d, hi, hj, wi, wj));
                        }
                    }
                }
                entry_ptr.push(raw.len());
            }
        }
        let size = |s: Side| match s {
            Side::Structural => self.structural_size(),
            Side::Pressure => self.pressure_size(),
        };
        let (n_rows, n_cols) = (size(rows), size(cols));
        // merged pattern: the union of the blocks' entries
        let mut all: Vec<(usize, usize)> = raw.iter().map(|t| (t.2, t.1)).collect();
        all.sort_unstable();
        all.dedup();
        let mut col_ptr = vec![0usize; n_cols + 1];
        let mut row_idx = Vec::with_capacity(all.len());
        for &(c, r) in &all {
            col_ptr[c + 1] += 1;
            row_idx.push(r);
        }
        for c in 0..n_cols {
            col_ptr[c + 1] += col_ptr[c];
        }
        let mut offsets: Vec<usize> = raw.iter().map(|t| t.0).collect();
        offsets.sort_unstable();
        offsets.dedup();
        let targets = raw
            .iter()
            .map(|&(d, r, c, wi, wj)| {
                let lo = col_ptr[c];
                CirculantTarget {
                    block: offsets.binary_search(&d).expect("offset listed"),
                    slot: lo
                        + row_idx[lo..col_ptr[c + 1]]
                            .binary_search(&r)
                            .expect("entry in the merged pattern"),
                    row_weight: wi,
                    col_weight: wj,
                }
            })
            .collect();
        CirculantPlan {
            sectors: n_sec,
            rows: n_rows,
            cols: n_cols,
            col_ptr,
            row_idx,
            offsets,
            input_shape: (a.nrows(), a.ncols()),
            input_col_ptr: ar.symbolic().col_ptr().to_vec(),
            input_row_idx: (0..a.ncols())
                .flat_map(|j| ar.row_idx_of_col_raw(j).iter().copied())
                .collect(),
            entry_ptr,
            targets,
        }
    }

    /// `E^_n x^`: the full field (by full equation of `side`) of the real harmonic vector `x`.
    pub fn expand(&self, n: usize, side: Side, x: &[f64], n_full: usize) -> Vec<f64> {
        let mut out = vec![0.0; n_full];
        self.for_each_weight(n, side, (0..n_full).map(|e| (e, e)), |full, h, w| {
            out[full] += w * x[h]
        });
        out
    }

    /// `(E^_n x^)[equations]`: the full structural field of the real harmonic vector `x` on the
    /// listed full structural equations only (a part of the model, e.g. the ring's, at the cost
    /// of those equations).
    pub fn expand_at(&self, n: usize, x: &[f64], equations: &[usize]) -> Vec<f64> {
        let mut out = vec![0.0; equations.len()];
        let slots = equations.iter().copied().enumerate();
        self.for_each_weight(n, Side::Structural, slots, |slot, h, w| {
            out[slot] += w * x[h]
        });
        out
    }

    /// `E^_n^T f`: the harmonic part of a full vector `f` (orthonormal projection).
    pub fn project(&self, n: usize, side: Side, f: &[f64]) -> Vec<f64> {
        let mut out = vec![0.0; self.harmonic_size(n, side)];
        self.for_each_weight(n, side, (0..f.len()).map(|e| (e, e)), |full, h, w| {
            out[h] += w * f[full]
        });
        out
    }

    /// [`Self::project`] of a full vector `f` that vanishes outside the ascending equations
    /// `support`: the same sums in the same order (a point force or a response point touches
    /// a few of the model's equations).
    pub fn project_supported(
        &self,
        n: usize,
        side: Side,
        f: &[f64],
        support: &[usize],
    ) -> Vec<f64> {
        let mut out = vec![0.0; self.harmonic_size(n, side)];
        let equations = support
            .iter()
            .copied()
            .filter(|&e| e < f.len())
            .map(|e| (e, e));
        self.for_each_weight(n, side, equations, |full, h, w| out[h] += w * f[full]);
        out
    }

    /// `J x^`: the quarter turn of the real form of harmonic `n`, `(a, b) -> (-b, a)` over the
    /// cosine and sine halves (zero for `n = 0` and `2n = N`, which have no sine half).
    ///
    /// Turning a field of harmonic `n` by `beta` about the axis,
    /// `(T(beta) u)(theta) = R(beta) u(theta - beta)`, takes `a cos n s alpha + b sin n s alpha`
    /// (module docs) to `a' = a cos n beta - b sin n beta`, `b' = a sin n beta + b cos n beta`:
    /// `T(beta) = cos(n beta) I + sin(n beta) J`, exactly for `beta` a multiple of the sector
    /// angle and as the harmonic's trigonometric interpolation between. `J^2 = -I`; `J` commutes
    /// with every harmonic matrix (they commute with the turns), and its `-j` / `+j`
    /// eigenvectors `(a, j a)` / `(a, -j a)` are the complex harmonics `a e^{+j n theta}` /
    /// `a e^{-j n theta}`.
    pub fn quarter_turn(&self, n: usize, side: Side, x: &[f64]) -> Vec<f64> {
        if !is_doubled(n, self.sectors) {
            return vec![0.0; x.len()];
        }
        let m = x.len() / 2;
        let mut out = vec![0.0; x.len()];
        for i in 0..m {
            out[i] = -x[m + i];
            out[m + i] = x[i];
        }
        debug_assert_eq!(x.len(), self.harmonic_size(n, side));
        out
    }

    /// Calls `visit(slot, harmonic equation, weight)` for every nonzero of `E^_n` in the rows
    /// of the full equations `equations` yields as `(slot, full equation)`, in that order (the
    /// slot is where the caller keeps that equation: the equation itself for a whole field, its
    /// position for a list of equations).
    #[allow(clippy::needless_range_loop)] // 3x3 rotation algebra by component index
    fn for_each_weight(
        &self,
        n: usize,
        side: Side,
        equations: impl Iterator<Item = (usize, usize)>,
        mut visit: impl FnMut(usize, usize, f64),
    ) {
        let doubled = is_doubled(n, self.sectors);
        let alpha = self.sector_angle();
        let norm = if doubled {
            (2.0 / self.sectors as f64).sqrt()
        } else {
            (1.0 / self.sectors as f64).sqrt()
        };
        // per sector: the harmonic's phase and the rotation
        let phase: Vec<(f64, f64)> = (0..self.sectors)
            .map(|s| (n as f64 * s as f64 * alpha).sin_cos())
            .collect();
        let rotations: Vec<[[f64; 3]; 3]> = (0..self.sectors)
            .map(|s| rotation_about_axis(s as f64 * alpha))
            .collect();
        match side {
            Side::Structural => {
                let m = self.structural_size();
                for (slot, full) in equations {
                    let (k, s, c) = self.structural_image(full);
                    let (sn, cs) = phase[s];
                    let r = &rotations[s];
                    let group = 3 * (c / 3);
                    for cc in 0..3 {
                        let w = r[c - group][cc];
                        if w == 0.0 {
                            continue;
                        }
                        if let Some(h) = self.master_equation[k][group + cc] {
                            visit(slot, h, norm * cs * w);
                            if doubled {
                                visit(slot, m + h, norm * sn * w);
                            }
                        }
                    }
                }
            }
            Side::Pressure => {
                let m = self.pressure_size();
                let images = self.pressure.images.len();
                for (slot, full) in equations.take_while(|&(_, e)| e < images) {
                    let im = &self.pressure.images[full];
                    let (sn, cs) = phase[im.sector];
                    visit(slot, im.master, norm * cs);
                    if doubled {
                        visit(slot, m + im.master, norm * sn);
                    }
                }
            }
        }
    }
}

/// The circulant blocks of every matrix of a [`SystemMatrices`]: harmonic `n`'s matrices are
/// then a cheap sum ([`CirculantBlocks::harmonic`]).
#[derive(Debug, Clone)]
pub struct CyclicOperators {
    tangent: CirculantBlocks,
    mass: CirculantBlocks,
    damping: CirculantBlocks,
    hysteretic: CirculantBlocks,
    cavity: Option<AcousticBlocks>,
    gyroscopic: Option<CirculantBlocks>,
}

/// The circulant blocks of a cavity's `K_f`, `M_f` and `S`, and its loss factor.
pub type AcousticBlocks = (CirculantBlocks, CirculantBlocks, CirculantBlocks, f64);

impl CyclicOperators {
    /// The blocks of a model's matrices: the tangent as `tangent_rows` says, the other
    /// structural ones of a sector model ([`Rows::Sector`]), the acoustic ones of the whole
    /// cavity ([`Rows::MasterRowsOfFullModel`]).
    pub fn new(sym: &CyclicSymmetry, full: &SystemMatrices, tangent_rows: Rows) -> Self {
        let acoustic = full
            .cavity
            .as_ref()
            .map(|c| Self::acoustic_blocks(sym, &c.stiffness, &c.mass, &c.coupling, c.loss_factor));
        Self::with_acoustic(sym, full, tangent_rows, None, acoustic)
    }

    /// [`Self::new`] with the acoustic blocks given ([`Self::acoustic_blocks`], e.g. kept
    /// from a previous build of the same cavity; `full.cavity` is then not read) and, when
    /// known, the circulant plan of the sector pattern (the prestate's Newton solve made it
    /// for the sector tangent). The sector model's matrices (tangent, mass, damping,
    /// hysteretic and gyroscopic) all have its one assembly pattern, so one plan maps them
    /// all: the same sums in the same order as a plan made for each ([`CirculantPlan::blocks`]).
    pub fn with_acoustic(
        sym: &CyclicSymmetry,
        full: &SystemMatrices,
        tangent_rows: Rows,
        sector_plan: Option<&CirculantPlan>,
        acoustic: Option<AcousticBlocks>,
    ) -> Self {
        let own_plan;
        let plan = match sector_plan {
            Some(p) if p.fits(&full.mass) => p,
            _ => {
                own_plan = sym.circulant_plan(
                    &full.mass,
                    Side::Structural,
                    Side::Structural,
                    Rows::Sector,
                );
                &own_plan
            }
        };
        let ss = |a: &SparseColMat<usize, f64>| {
            if plan.fits(a) {
                plan.blocks(a)
            } else {
                sym.circulant_blocks(a, Side::Structural, Side::Structural, Rows::Sector)
            }
        };
        CyclicOperators {
            tangent: match tangent_rows {
                Rows::Sector => ss(&full.tangent),
                Rows::MasterRowsOfFullModel => sym.circulant_blocks(
                    &full.tangent,
                    Side::Structural,
                    Side::Structural,
                    tangent_rows,
                ),
            },
            mass: ss(&full.mass),
            damping: ss(&full.damping),
            hysteretic: ss(&full.hysteretic),
            // `G` commutes with the rotations about the axis (`S` is their generator), so it
            // has circulant blocks like every other matrix; its harmonic real forms are skew
            gyroscopic: full.gyroscopic.as_ref().map(ss),
            cavity: acoustic,
        }
    }

    /// The circulant blocks of the whole cavity's `K_f`, `M_f` (one pattern, one plan) and
    /// `S`, with the air's loss factor.
    pub fn acoustic_blocks(
        sym: &CyclicSymmetry,
        stiffness: &SparseColMat<usize, f64>,
        mass: &SparseColMat<usize, f64>,
        coupling: &SparseColMat<usize, f64>,
        loss_factor: f64,
    ) -> AcousticBlocks {
        let plan = sym.circulant_plan(
            stiffness,
            Side::Pressure,
            Side::Pressure,
            Rows::MasterRowsOfFullModel,
        );
        let pp = |a: &SparseColMat<usize, f64>| {
            if plan.fits(a) {
                plan.blocks(a)
            } else {
                sym.circulant_blocks(
                    a,
                    Side::Pressure,
                    Side::Pressure,
                    Rows::MasterRowsOfFullModel,
                )
            }
        };
        (
            pp(stiffness),
            pp(mass),
            sym.circulant_blocks(
                coupling,
                Side::Structural,
                Side::Pressure,
                Rows::MasterRowsOfFullModel,
            ),
            loss_factor,
        )
    }

    /// The acoustic blocks ([`Self::acoustic_blocks`]), to keep for another build.
    pub fn acoustic(&self) -> Option<&AcousticBlocks> {
        self.cavity.as_ref()
    }

    /// The real-form matrices of harmonic `n` (module docs).
    pub fn harmonic(&self, n: usize) -> SystemMatrices {
        SystemMatrices {
            tangent: self.tangent.harmonic(n),
            mass: self.mass.harmonic(n),
            damping: self.damping.harmonic(n),
            hysteretic: self.hysteretic.harmonic(n),
            cavity: self.cavity.as_ref().map(|(k, m, s, eta)| AcousticMatrices {
                stiffness: k.harmonic(n),
                mass: m.harmonic(n),
                coupling: s.harmonic(n),
                loss_factor: *eta,
            }),
            gyroscopic: self.gyroscopic.as_ref().map(|g| g.harmonic(n)),
        }
    }
}

/// The greatest common divisor.
pub fn gcd(a: usize, b: usize) -> usize {
    if b == 0 {
        a
    } else {
        gcd(b, a % b)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn ring_nodes(n: usize, rows: usize) -> Vec<Vec3> {
        let mut v = Vec::new();
        for i in 0..n {
            for j in 0..rows {
                v.push(crate::geometry::point(
                    0.3,
                    std::f64::consts::TAU * i as f64 / n as f64,
                    0.01 * j as f64,
                ));
            }
        }
        v
    }

    #[test]
    fn rotation_takes_theta_to_theta_plus_beta() {
        let p = crate::geometry::point(0.3, 0.4, 0.02);
        let q = rotate(&rotation_about_axis(0.25), &p);
        let r = crate::geometry::point(0.3, 0.65, 0.02);
        for c in 0..3 {
            assert!((q[c] - r[c]).abs() < 1e-15);
        }
    }

    #[test]
    fn expansion_columns_are_orthonormal_and_projection_inverts_them() {
        let nodes = ring_nodes(12, 2);
        let dofmap = DofMap::new(nodes.len(), 0, std::iter::empty());
        let sym = CyclicSymmetry::detect(&dofmap, &nodes, &[], 12).unwrap();
        assert_eq!(sym.structural_size(), 12);
        for n in sym.harmonics() {
            let m = sym.harmonic_size(n, Side::Structural);
            for k in 0..m {
                let mut e = vec![0.0; m];
                e[k] = 1.0;
                let u = sym.expand(n, Side::Structural, &e, dofmap.n_free());
                let back = sym.project(n, Side::Structural, &u);
                for (i, b) in back.iter().enumerate() {
                    let want = if i == k { 1.0 } else { 0.0 };
                    assert!((b - want).abs() < 1e-13, "n {n} column {k}: {b}");
                }
                // orthogonal to every other harmonic
                for n2 in sym.harmonics().filter(|&n2| n2 != n) {
                    let p = sym.project(n2, Side::Structural, &u);
                    assert!(p.iter().all(|v| v.abs() < 1e-13));
                }
            }
        }
    }

    #[test]
    fn not_periodic_meshes_are_refused() {
        let mut nodes = ring_nodes(12, 2);
        nodes[5][0] += 1e-4;
        let dofmap = DofMap::new(nodes.len(), 0, std::iter::empty());
        assert!(CyclicSymmetry::detect(&dofmap, &nodes, &[], 12).is_err());
        let nodes = ring_nodes(12, 2);
        assert!(CyclicSymmetry::detect(&dofmap, &nodes, &[], 5).is_err());
        assert!(CyclicSymmetry::detect(&dofmap, &nodes, &[], 4).is_ok());
    }
}
