//! Universal File Format (UFF / UNV), the ASCII exchange format of modal-test software.
//!
//! Record layouts after the SDRC I-DEAS specifications as republished by the Structural Dynamics
//! Research Laboratory, University of Cincinnati ("Universal File Formats for Modal Analysis
//! Testing"): "Universal Dataset Number 15" (nodes), "... 55" (data at nodes), "... 58"
//! (function at nodal DOF, and its binary variant 58b), "... 82" (trace lines), "... 2411"
//! (nodes, double precision; read only). Each dataset sits between two lines `    -1` (I6), its
//! first line is the dataset number (I6).
//!
//! The reader is tolerant of what real files do: fields run by whitespace or by fixed columns,
//! `D` exponents, CRLF line ends, single or double precision, even or uneven abscissa, binary
//! 58b data (either byte order, 4- or 8-byte floats), several datasets per file, unknown
//! datasets (skipped and listed), a missing final delimiter.
//!
//! One file per dataset, each with its record layout in its module comment: `function58.rs`
//! (dataset 58 and 58b: [`FunctionAtDof`]), `data55.rs` (dataset 55: [`DataAtNodes`]),
//! `nodes.rs` (datasets 15, 2411 and 82: [`UffNode`], [`TraceLine`]), and `records.rs`, the
//! record formatting they share (the number format, fixed-width fields, the line reader). This
//! module holds the file: [`Dataset`], [`UffFile`], and the writer and reader that dispatch on
//! the dataset number.

mod data55;
mod function58;
mod nodes;
mod records;
#[cfg(test)]
pub(crate) mod tests;

use std::path::Path;

pub use data55::{AnalysisParams, DataAtNodes};
pub use function58::{
    direction_code, Abscissa, AxisInfo, DofId, FunctionAtDof, Ordinate, Precision,
    FUNCTION_TYPE_FRF,
};
pub use nodes::{TraceLine, UffNode};
pub use records::data_type;

use super::output::write_atomic;
use crate::error::{Error, Result};
use data55::{parse55, write55};
use function58::{parse58, write58};
use nodes::{parse15, parse2411, parse82, write15, write82};
use records::{data_numbers, is_delimiter, record, Ctx, Lines};

/// One dataset.
#[derive(Debug, Clone, PartialEq)]
pub enum Dataset {
    /// Dataset 15 (or 2411 when read).
    Nodes(Vec<UffNode>),
    /// Dataset 82.
    TraceLine(TraceLine),
    /// Dataset 55.
    DataAtNodes(Box<DataAtNodes>),
    /// Dataset 58 / 58b.
    FunctionAtDof(Box<FunctionAtDof>),
}

impl From<FunctionAtDof> for Dataset {
    fn from(f: FunctionAtDof) -> Self {
        Dataset::FunctionAtDof(Box::new(f))
    }
}

impl From<DataAtNodes> for Dataset {
    fn from(d: DataAtNodes) -> Self {
        Dataset::DataAtNodes(Box::new(d))
    }
}

/// A dataset the reader does not interpret.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct SkippedDataset {
    /// Its number as written (`151`, `164`, ...).
    pub number: String,
    /// Line of its number in the file.
    pub line: usize,
}

/// The contents of a universal file.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct UffFile {
    /// Datasets in file order.
    pub datasets: Vec<Dataset>,
    /// Datasets skipped.
    pub skipped: Vec<SkippedDataset>,
}

impl UffFile {
    /// The dataset 58 functions.
    pub fn functions(&self) -> impl Iterator<Item = &FunctionAtDof> {
        self.datasets.iter().filter_map(|d| match d {
            Dataset::FunctionAtDof(f) => Some(f.as_ref()),
            _ => None,
        })
    }

    /// The dataset 55 records.
    pub fn data_at_nodes(&self) -> impl Iterator<Item = &DataAtNodes> {
        self.datasets.iter().filter_map(|d| match d {
            Dataset::DataAtNodes(f) => Some(f.as_ref()),
            _ => None,
        })
    }

    /// All nodes of the dataset 15 / 2411 records.
    pub fn nodes(&self) -> Vec<&UffNode> {
        self.datasets
            .iter()
            .filter_map(|d| match d {
                Dataset::Nodes(n) => Some(n.iter()),
                _ => None,
            })
            .flatten()
            .collect()
    }
}

// ---------------------------------------------------------------------------------------------
// writing

/// The universal file of `datasets` (ASCII).
pub fn uff_string(datasets: &[Dataset]) -> Result<String> {
    let mut out = String::new();
    for d in datasets {
        match d {
            Dataset::Nodes(n) => write15(&mut out, n)?,
            Dataset::TraceLine(t) => write82(&mut out, t),
            Dataset::DataAtNodes(d) => write55(&mut out, d)?,
            Dataset::FunctionAtDof(f) => write58(&mut out, f)?,
        }
    }
    Ok(out)
}

/// Writes `datasets` to `path` (atomically).
pub fn write_uff(path: &Path, datasets: &[Dataset]) -> Result<()> {
    write_atomic(path, uff_string(datasets)?.as_bytes())
}

// ---------------------------------------------------------------------------------------------
// reading

/// Parses a universal file. `source` names it in error messages.
pub fn parse_uff(bytes: &[u8], source: &str) -> Result<UffFile> {
    let mut lines = Lines {
        bytes,
        pos: 0,
        line: 0,
    };
    let mut file = UffFile::default();
    let mut open = false;
    loop {
        // find the opening delimiter (unless the previous pass already read it)
        while !open {
            match lines.next_line() {
                Some((_, l)) if is_delimiter(&l) => open = true,
                Some(_) => {}
                None => return Ok(file),
            }
        }
        open = false;
        // dataset number line (blank lines tolerated)
        let (start, head) = loop {
            match lines.next_line() {
                Some((_, l)) if l.trim().is_empty() => continue,
                Some(x) => break x,
                None => return Ok(file),
            }
        };
        if is_delimiter(&head) {
            // an empty "-1 -1" pair: the second opens the next dataset
            open = true;
            continue;
        }
        let mut tokens = head.split_whitespace();
        let number = tokens.next().unwrap_or("").to_string();
        let ctx = Ctx {
            source,
            number: number.clone(),
            line: start,
        };
        let binary = number.ends_with(['b', 'B']);
        if binary {
            if number[..number.len() - 1] != *"58" {
                return Err(ctx.err(start, "binary datasets other than 58b are not supported"));
            }
            let h: Vec<i64> = tokens.filter_map(|t| t.parse().ok()).collect();
            if h.len() < 4 {
                return Err(ctx.err(
                    start,
                    "58b header needs byte order, float format, ASCII lines and byte count",
                ));
            }
            let (order, fp, n_ascii, n_bytes) = (h[0], h[1], h[2], h[3]);
            if fp != 2 {
                return Err(ctx.err(
                    start,
                    format!("58b floating-point format {fp}: only 2 (IEEE 754) is supported"),
                ));
            }
            let mut header = Vec::new();
            for _ in 0..n_ascii.max(0) {
                header.push(
                    lines
                        .next_line()
                        .ok_or_else(|| ctx.err(start, "58b ends in its ASCII header"))?,
                );
            }
            let raw = lines.take_bytes(n_bytes.max(0) as usize).ok_or_else(|| {
                ctx.err(
                    start,
                    format!("58b announces {n_bytes} data bytes, the file is shorter"),
                )
            })?;
            let r7 = &record(&ctx, &header, 6, "data form")?.1;
            let ord_type = r7
                .split_whitespace()
                .next()
                .and_then(|t| t.parse::<i64>().ok())
                .unwrap_or(0);
            let size = if matches!(ord_type, 2 | 5) { 4 } else { 8 };
            if raw.len() % size != 0 {
                return Err(ctx.err(
                    start,
                    format!("58b: {} data bytes is not a multiple of {size}", raw.len()),
                ));
            }
            let big = order == 2;
            let values: Vec<f64> = raw
                .chunks(size)
                .map(|c| match (size, big) {
                    (4, false) => f64::from(f32::from_le_bytes(c.try_into().expect("4 bytes"))),
                    (4, true) => f64::from(f32::from_be_bytes(c.try_into().expect("4 bytes"))),
                    (_, false) => f64::from_le_bytes(c.try_into().expect("8 bytes")),
                    (_, true) => f64::from_be_bytes(c.try_into().expect("8 bytes")),
                })
                .collect();
            file.datasets
                .push(Dataset::from(parse58(&ctx, &header, values, true)?));
            // skip to the closing delimiter
            while let Some((_, l)) = lines.next_line() {
                if is_delimiter(&l) {
                    break;
                }
            }
            continue;
        }
        let mut body = Vec::new();
        while let Some((ln, l)) = lines.next_line() {
            if is_delimiter(&l) {
                break;
            }
            body.push((ln, l));
        }
        match number.as_str() {
            "15" => file.datasets.push(Dataset::Nodes(parse15(&ctx, &body)?)),
            "2411" => file.datasets.push(Dataset::Nodes(parse2411(&ctx, &body)?)),
            "82" => file
                .datasets
                .push(Dataset::TraceLine(parse82(&ctx, &body)?)),
            "55" => file.datasets.push(Dataset::from(parse55(&ctx, &body)?)),
            "58" => {
                let header = &body[..11.min(body.len())];
                let ord_type = header
                    .get(6)
                    .and_then(|l| l.1.split_whitespace().next())
                    .unwrap_or("");
                let even = header
                    .get(6)
                    .and_then(|l| l.1.split_whitespace().nth(2))
                    .unwrap_or("");
                let widths: &[usize] = match (ord_type, even) {
                    ("2" | "5", _) => &[13],
                    ("4", "0") => &[13, 20],
                    ("6", "0") => &[13, 20, 20],
                    _ => &[20],
                };
                let values = data_numbers(&ctx, &body[header.len()..], widths)?;
                file.datasets
                    .push(Dataset::from(parse58(&ctx, header, values, false)?));
            }
            _ => file.skipped.push(SkippedDataset {
                number,
                line: start,
            }),
        }
    }
}

/// Reads a universal file.
pub fn read_uff(path: &Path) -> Result<UffFile> {
    let bytes = std::fs::read(path).map_err(|e| {
        Error::Input(format!(
            "cannot read universal file `{}`: {e}",
            path.display()
        ))
    })?;
    parse_uff(&bytes, &path.display().to_string())
}
