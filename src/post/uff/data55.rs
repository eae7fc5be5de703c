//! Dataset 55 (data at nodes): a real normal mode, a complex mode, an operating shape — the
//! analysis-type-specific parameters (records 7-8), the writer and the reader.
//!
//! ```text
//!   1-5  ID lines (80A1)
//!   6    Format(6I10)  model type, analysis type, data characteristic, specific data type,
//!        data type (2 real, 5 complex), values per node
//!   7    Format(8I10)  number of integers, number of reals, the analysis-specific integers
//!   8    Format(6E13.5)  the analysis-specific reals
//!   9    Format(I10)  node number
//!   10   Format(6E13.5)  its values (real, or real and imaginary parts), records 9-10 repeated
//! ```

use std::fmt::Write as _;

use faer::c64;

use super::records::{data_type, id_line, id_lines, numbers, record, write_values, Ctx};
use crate::error::{Error, Result};
use crate::geometry::Vec3;

/// Analysis-type-specific parameters of dataset 55 (records 7-8).
#[derive(Debug, Clone, PartialEq)]
pub enum AnalysisParams {
    /// Analysis type 0.
    Unknown {
        /// ID number.
        id: i64,
    },
    /// Analysis type 1.
    Static {
        /// Load case.
        load_case: i64,
    },
    /// Analysis type 2: a real normal mode.
    NormalMode {
        /// Load case.
        load_case: i64,
        /// Mode number.
        mode: i64,
        /// Frequency (Hz).
        frequency_hz: f64,
        /// Modal mass.
        modal_mass: f64,
        /// Modal viscous damping ratio.
        viscous_damping_ratio: f64,
        /// Modal hysteretic damping ratio.
        hysteretic_damping_ratio: f64,
    },
    /// Analysis type 3 (first order) or 7 (second order): a complex mode.
    ComplexEigenvalue {
        /// True for analysis type 7.
        second_order: bool,
        /// Load case.
        load_case: i64,
        /// Mode number.
        mode: i64,
        /// Eigenvalue `lambda = -zeta w + j w sqrt(1 - zeta^2)` (rad/s).
        eigenvalue: c64,
        /// Modal A.
        modal_a: c64,
        /// Modal B.
        modal_b: c64,
    },
    /// Analysis type 4.
    Transient {
        /// Load case.
        load_case: i64,
        /// Time step number.
        step: i64,
        /// Time (s).
        time_s: f64,
    },
    /// Analysis type 5.
    FrequencyResponse {
        /// Load case.
        load_case: i64,
        /// Frequency step number.
        step: i64,
        /// Frequency (Hz).
        frequency_hz: f64,
    },
    /// Any other analysis type, kept as read.
    Other {
        /// Analysis type.
        analysis_type: i32,
        /// Type-specific integers (record 7 fields 3..).
        integers: Vec<i64>,
        /// Type-specific reals (record 8).
        reals: Vec<f64>,
    },
}

/// Dataset 55: data at nodes (a mode shape, an operating shape).
#[derive(Debug, Clone, PartialEq)]
pub struct DataAtNodes {
    /// ID lines 1-5.
    pub id_lines: [String; 5],
    /// Model type (1 = structural).
    pub model_type: i32,
    /// Analysis parameters.
    pub analysis: AnalysisParams,
    /// Data characteristic (1 scalar, 2 3-DOF translation, 3 6-DOF translation and rotation).
    pub data_characteristic: i32,
    /// Specific data type (8 = displacement).
    pub specific_data_type: i32,
    /// Values per node (NDV).
    pub values_per_node: usize,
    /// True for complex data (data type 5).
    pub complex: bool,
    /// Node labels.
    pub nodes: Vec<i64>,
    /// Values, `values_per_node` per node (imaginary parts zero for real data).
    pub values: Vec<c64>,
}

impl DataAtNodes {
    /// A real normal mode (analysis type 2) with 3 translations per node.
    pub fn normal_mode(
        description: &str,
        mode: i64,
        frequency_hz: f64,
        modal_mass: f64,
        viscous_damping_ratio: f64,
        nodes: &[i64],
        shape: &[Vec3],
    ) -> Self {
        DataAtNodes {
            id_lines: [
                description.to_string(),
                "NONE".into(),
                "NONE".into(),
                "NONE".into(),
                format!("Mode {mode:6} Frequency {frequency_hz:13.5E}"),
            ],
            model_type: 1,
            analysis: AnalysisParams::NormalMode {
                load_case: 0,
                mode,
                frequency_hz,
                modal_mass,
                viscous_damping_ratio,
                hysteretic_damping_ratio: 0.0,
            },
            data_characteristic: 2,
            specific_data_type: data_type::DISPLACEMENT,
            values_per_node: 3,
            complex: false,
            nodes: nodes.to_vec(),
            values: shape.iter().flatten().map(|&x| c64::new(x, 0.0)).collect(),
        }
    }

    /// A complex mode (analysis type 3) with 3 translations per node and eigenvalue
    /// `lambda` (rad/s).
    pub fn complex_mode(
        description: &str,
        mode: i64,
        eigenvalue: c64,
        nodes: &[i64],
        shape: &[[c64; 3]],
    ) -> Self {
        DataAtNodes {
            id_lines: [
                description.to_string(),
                "NONE".into(),
                "NONE".into(),
                "NONE".into(),
                "NONE".into(),
            ],
            model_type: 1,
            analysis: AnalysisParams::ComplexEigenvalue {
                second_order: false,
                load_case: 0,
                mode,
                eigenvalue,
                modal_a: c64::new(0.0, 0.0),
                modal_b: c64::new(0.0, 0.0),
            },
            data_characteristic: 2,
            specific_data_type: data_type::DISPLACEMENT,
            values_per_node: 3,
            complex: true,
            nodes: nodes.to_vec(),
            values: shape.iter().flatten().copied().collect(),
        }
    }

    /// The values of node `k` (in the order of [`DataAtNodes::nodes`]).
    pub fn node_values(&self, k: usize) -> &[c64] {
        &self.values[k * self.values_per_node..(k + 1) * self.values_per_node]
    }

    /// Natural frequency (Hz): the normal mode's frequency, or `|lambda| / (2 pi)` of a
    /// complex mode (the undamped natural frequency of `lambda = -zeta w + j w_d`).
    pub fn frequency_hz(&self) -> Option<f64> {
        match &self.analysis {
            AnalysisParams::NormalMode { frequency_hz, .. }
            | AnalysisParams::FrequencyResponse { frequency_hz, .. } => Some(*frequency_hz),
            AnalysisParams::ComplexEigenvalue { eigenvalue, .. } => {
                Some(eigenvalue.norm() / std::f64::consts::TAU)
            }
            _ => None,
        }
    }

    /// Damping ratio: the normal mode's viscous ratio, or `-Re(lambda) / |lambda|`.
    pub fn damping_ratio(&self) -> Option<f64> {
        match &self.analysis {
            AnalysisParams::NormalMode {
                viscous_damping_ratio,
                ..
            } => Some(*viscous_damping_ratio),
            AnalysisParams::ComplexEigenvalue { eigenvalue, .. } if eigenvalue.norm() > 0.0 => {
                Some(-eigenvalue.re / eigenvalue.norm())
            }
            _ => None,
        }
    }

    /// The mode number, if the analysis has one.
    pub fn mode_number(&self) -> Option<i64> {
        match &self.analysis {
            AnalysisParams::NormalMode { mode, .. }
            | AnalysisParams::ComplexEigenvalue { mode, .. } => Some(*mode),
            _ => None,
        }
    }
}

pub(super) fn write55(out: &mut String, d: &DataAtNodes) -> Result<()> {
    let ndv = d.values_per_node;
    if ndv == 0 || d.values.len() != ndv * d.nodes.len() {
        return Err(Error::Input(format!(
            "dataset 55 `{}`: {} values for {} nodes of {ndv} values each",
            d.id_lines[0].trim(),
            d.values.len(),
            d.nodes.len()
        )));
    }
    out.push_str("    -1\n    55\n");
    for l in &d.id_lines {
        out.push_str(&id_line(l));
        out.push('\n');
    }
    let (analysis_type, ints, reals): (i32, Vec<i64>, Vec<f64>) = match &d.analysis {
        AnalysisParams::Unknown { id } => (0, vec![*id], vec![0.0]),
        AnalysisParams::Static { load_case } => (1, vec![*load_case], vec![0.0]),
        AnalysisParams::NormalMode {
            load_case,
            mode,
            frequency_hz,
            modal_mass,
            viscous_damping_ratio,
            hysteretic_damping_ratio,
        } => (
            2,
            vec![*load_case, *mode],
            vec![
                *frequency_hz,
                *modal_mass,
                *viscous_damping_ratio,
                *hysteretic_damping_ratio,
            ],
        ),
        AnalysisParams::ComplexEigenvalue {
            second_order,
            load_case,
            mode,
            eigenvalue,
            modal_a,
            modal_b,
        } => (
            if *second_order { 7 } else { 3 },
            vec![*load_case, *mode],
            vec![
                eigenvalue.re,
                eigenvalue.im,
                modal_a.re,
                modal_a.im,
                modal_b.re,
                modal_b.im,
            ],
        ),
        AnalysisParams::Transient {
            load_case,
            step,
            time_s,
        } => (4, vec![*load_case, *step], vec![*time_s]),
        AnalysisParams::FrequencyResponse {
            load_case,
            step,
            frequency_hz,
        } => (5, vec![*load_case, *step], vec![*frequency_hz]),
        AnalysisParams::Other {
            analysis_type,
            integers,
            reals,
        } => (*analysis_type, integers.clone(), reals.clone()),
    };
    let _ = writeln!(
        out,
        "{:10}{:10}{:10}{:10}{:10}{:10}",
        d.model_type,
        analysis_type,
        d.data_characteristic,
        d.specific_data_type,
        if d.complex { 5 } else { 2 },
        ndv
    );
    let mut r7 = vec![ints.len() as i64, reals.len() as i64];
    r7.extend(&ints);
    for (k, v) in r7.iter().enumerate() {
        let _ = write!(out, "{v:10}");
        if (k + 1) % 8 == 0 || k + 1 == r7.len() {
            out.push('\n');
        }
    }
    write_values(out, &reals, &[(13, 5)], 6)?;
    let mut buf = Vec::with_capacity(2 * ndv);
    for (k, node) in d.nodes.iter().enumerate() {
        let _ = writeln!(out, "{node:10}");
        buf.clear();
        for z in d.node_values(k) {
            buf.push(z.re);
            if d.complex {
                buf.push(z.im);
            }
        }
        write_values(out, &buf, &[(13, 5)], 6)?;
    }
    out.push_str("    -1\n");
    Ok(())
}

pub(super) fn parse55(ctx: &Ctx, body: &[(usize, String)]) -> Result<DataAtNodes> {
    let (ln6, r6) = record(ctx, body, 5, "data definition parameters")?;
    let p: Vec<i64> = r6
        .split_whitespace()
        .map(|t| t.parse().ok())
        .collect::<Option<_>>()
        .filter(|v: &Vec<i64>| v.len() >= 6)
        .ok_or_else(|| ctx.err(*ln6, "record 6 (6I10) is not six integers"))?;
    let (model_type, analysis_type, data_characteristic, specific_data_type, dtype, ndv) = (
        p[0] as i32,
        p[1] as i32,
        p[2] as i32,
        p[3] as i32,
        p[4],
        p[5],
    );
    let complex = match dtype {
        2 | 4 => false,
        5 | 6 => true,
        t => {
            return Err(ctx.err(
                *ln6,
                format!("data type {t}: expected 2 (real) or 5 (complex)"),
            ))
        }
    };
    let ndv = usize::try_from(ndv)
        .ok()
        .filter(|&v| v > 0)
        .ok_or_else(|| ctx.err(*ln6, format!("{ndv} values per node: expected at least 1")))?;
    // records 7 (NINT, NRVAL, ints; 8I10 per line) and 8 (reals, 6E13.5 per line)
    let mut k = 6;
    let mut ints: Vec<i64> = Vec::new();
    let mut wanted = 2usize;
    while ints.len() < wanted {
        let (ln, l) = record(ctx, body, k, "analysis-specific integers")?;
        for t in l.split_whitespace() {
            ints.push(
                t.parse()
                    .map_err(|_| ctx.err(*ln, format!("`{t}` in record 7 is not an integer")))?,
            );
        }
        if ints.len() >= 2 {
            wanted = 2 + ints[0].max(0) as usize;
        }
        k += 1;
    }
    let nrval = ints[1].max(0) as usize;
    let mut reals = Vec::new();
    while reals.len() < nrval {
        let (ln, l) = record(ctx, body, k, "analysis-specific reals")?;
        reals.extend(
            numbers(l, &[13]).ok_or_else(|| ctx.err(*ln, "record 8 is not a row of numbers"))?,
        );
        k += 1;
    }
    let ip = &ints[2..];
    let i = |j: usize| ip.get(j).copied().unwrap_or(0);
    let r = |j: usize| reals.get(j).copied().unwrap_or(0.0);
    let analysis = match analysis_type {
        0 => AnalysisParams::Unknown { id: i(0) },
        1 => AnalysisParams::Static { load_case: i(0) },
        2 => AnalysisParams::NormalMode {
            load_case: i(0),
            mode: i(1),
            frequency_hz: r(0),
            modal_mass: r(1),
            viscous_damping_ratio: r(2),
            hysteretic_damping_ratio: r(3),
        },
        3 | 7 => AnalysisParams::ComplexEigenvalue {
            second_order: analysis_type == 7,
            load_case: i(0),
            mode: i(1),
            eigenvalue: c64::new(r(0), r(1)),
            modal_a: c64::new(r(2), r(3)),
            modal_b: c64::new(r(4), r(5)),
        },
        4 => AnalysisParams::Transient {
            load_case: i(0),
            step: i(1),
            time_s: r(0),
        },
        5 => AnalysisParams::FrequencyResponse {
            load_case: i(0),
            step: i(1),
            frequency_hz: r(0),
        },
        t => AnalysisParams::Other {
            analysis_type: t,
            integers: ip.to_vec(),
            reals: reals.clone(),
        },
    };
    // records 9 (node, I10) and 10 (values, 6E13.5, as many lines as needed)
    let per_node = ndv * if complex { 2 } else { 1 };
    let mut nodes = Vec::new();
    let mut values = Vec::new();
    let mut pending: Vec<f64> = Vec::with_capacity(per_node);
    for (ln, l) in &body[k.min(body.len())..] {
        if l.trim().is_empty() {
            continue;
        }
        if pending.len() == per_node || nodes.is_empty() {
            if !nodes.is_empty() {
                flush(&mut values, &pending, complex);
                pending.clear();
            }
            let node: i64 = l
                .split_whitespace()
                .next()
                .and_then(|t| t.parse().ok())
                .ok_or_else(|| {
                    ctx.err(
                        *ln,
                        format!("expected a node number (record 9), found `{}`", l.trim()),
                    )
                })?;
            nodes.push(node);
            continue;
        }
        pending.extend(
            numbers(l, &[13]).ok_or_else(|| ctx.err(*ln, "record 10 is not a row of numbers"))?,
        );
        if pending.len() > per_node {
            return Err(ctx.err(
                *ln,
                format!(
                    "node {} has more than {per_node} values",
                    nodes.last().unwrap()
                ),
            ));
        }
    }
    if !nodes.is_empty() {
        if pending.len() != per_node {
            return Err(ctx.err(
                body.last().map(|l| l.0).unwrap_or(ctx.line),
                format!(
                    "the last node {} has {} of {per_node} values",
                    nodes.last().unwrap(),
                    pending.len()
                ),
            ));
        }
        flush(&mut values, &pending, complex);
    }
    fn flush(values: &mut Vec<c64>, pending: &[f64], complex: bool) {
        if complex {
            values.extend(pending.chunks(2).map(|c| c64::new(c[0], c[1])));
        } else {
            values.extend(pending.iter().map(|&x| c64::new(x, 0.0)));
        }
    }
    Ok(DataAtNodes {
        id_lines: id_lines(body),
        model_type,
        analysis,
        data_characteristic,
        specific_data_type,
        values_per_node: ndv,
        complex,
        nodes,
        values,
    })
}
