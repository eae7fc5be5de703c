//! The record formatting shared by all datasets of a universal file: the Fortran `1PEw.d`
//! number format and the fixed-width text fields of the writer; the line reader, the
//! field parsers (fixed columns or whitespace, `D` exponents) and the error context of the
//! reader; the specific data type codes of datasets 58 and 55.
//!
//! Source: the SDRC I-DEAS record layouts as republished by the Structural Dynamics Research
//! Laboratory, University of Cincinnati ("Universal File Formats for Modal Analysis Testing").

use std::fmt::Write as _;

use crate::error::{Error, Result};

/// Specific data type codes (records 8-11 of dataset 58, record 6 field 4 of dataset 55).
pub mod data_type {
    /// Unknown.
    pub const UNKNOWN: i32 = 0;
    /// General (units given by the exponents).
    pub const GENERAL: i32 = 1;
    /// Displacement.
    pub const DISPLACEMENT: i32 = 8;
    /// Velocity.
    pub const VELOCITY: i32 = 11;
    /// Acceleration.
    pub const ACCELERATION: i32 = 12;
    /// Excitation force.
    pub const EXCITATION_FORCE: i32 = 13;
    /// Pressure.
    pub const PRESSURE: i32 = 15;
    /// Time.
    pub const TIME: i32 = 17;
    /// Frequency.
    pub const FREQUENCY: i32 = 18;
}

/// C-style `%W.De` in upper case (`-1.23450E+02`): the Fortran `1PEW.D` edit descriptor's
/// output. Magnitudes below 1e-99 are written as 0 so the exponent keeps two digits and the
/// field keeps a leading blank; at or above 1e100 it is an error.
pub(super) fn fmt_e(x: f64, width: usize, decimals: usize, out: &mut String) -> Result<()> {
    if !x.is_finite() || x.abs() >= 1e100 {
        return Err(Error::Input(format!(
            "value {x} cannot be written to a universal file (not finite or beyond 1e100)"
        )));
    }
    let x = if x.abs() < 1e-99 { 0.0 } else { x };
    let s = format!("{x:.decimals$E}");
    let (mantissa, exp) = s.split_once('E').expect("E format has an exponent");
    let exp: i32 = exp.parse().expect("integer exponent");
    if exp >= 100 {
        return Err(Error::Input(format!(
            "value {x} cannot be written to a universal file (beyond 1e100)"
        )));
    }
    let sign = if exp < 0 { '-' } else { '+' };
    let body = format!("{mantissa}E{sign}{:02}", exp.abs());
    let _ = write!(out, "{body:>width$}");
    Ok(())
}

pub(super) fn id_line(s: &str) -> String {
    let t: String = s
        .chars()
        .filter(|c| c.is_ascii() && !c.is_ascii_control())
        .collect();
    let t = if t.trim().is_empty() {
        "NONE".to_string()
    } else {
        t
    };
    format!("{:<80.80}", t)
}

pub(super) fn fixed_text(s: &str, width: usize) -> String {
    let t: String = s
        .chars()
        .filter(|c| c.is_ascii() && !c.is_ascii_control())
        .collect();
    let t = if t.trim().is_empty() {
        "NONE".to_string()
    } else {
        t
    };
    format!("{:<width$.width$}", t)
}

/// Writes values `per_line` to a line with the field formats `formats` (cycled).
pub(super) fn write_values(
    out: &mut String,
    values: &[f64],
    formats: &[(usize, usize)],
    per_line: usize,
) -> Result<()> {
    for (k, &v) in values.iter().enumerate() {
        let (w, d) = formats[k % formats.len()];
        fmt_e(v, w, d, out)?;
        if (k + 1) % per_line == 0 {
            out.push('\n');
        }
    }
    if values.len() % per_line != 0 {
        out.push('\n');
    }
    Ok(())
}

pub(super) struct Lines<'a> {
    pub(super) bytes: &'a [u8],
    pub(super) pos: usize,
    pub(super) line: usize,
}

impl<'a> Lines<'a> {
    /// The next line without its end (`\n` or `\r\n`), and its 1-based number.
    pub(super) fn next_line(&mut self) -> Option<(usize, String)> {
        if self.pos >= self.bytes.len() {
            return None;
        }
        let rest = &self.bytes[self.pos..];
        let end = rest.iter().position(|&b| b == b'\n').unwrap_or(rest.len());
        let mut l = &rest[..end];
        if l.last() == Some(&b'\r') {
            l = &l[..l.len() - 1];
        }
        self.pos += (end + 1).min(rest.len());
        self.line += 1;
        Some((self.line, String::from_utf8_lossy(l).into_owned()))
    }

    pub(super) fn take_bytes(&mut self, n: usize) -> Option<&'a [u8]> {
        let b = self.bytes.get(self.pos..self.pos.checked_add(n)?)?;
        self.pos += n;
        self.line += b.iter().filter(|&&c| c == b'\n').count();
        Some(b)
    }
}

pub(super) fn is_delimiter(l: &str) -> bool {
    l.trim() == "-1"
}

pub(super) fn parse_f64(s: &str) -> Option<f64> {
    let t = s.trim();
    if t.is_empty() {
        return None;
    }
    t.parse::<f64>()
        .ok()
        .or_else(|| t.replace(['D', 'd'], "E").parse::<f64>().ok())
}

/// A fixed-column integer field (Fortran reads blanks as 0).
pub(super) fn int_field(line: &str, start: usize, width: usize) -> Option<i64> {
    let f = line
        .get(start..(start + width).min(line.len()))
        .unwrap_or("")
        .trim();
    if f.is_empty() {
        Some(0)
    } else {
        f.parse().ok()
    }
}

pub(super) fn text_field(line: &str, start: usize, width: usize) -> String {
    line.chars()
        .skip(start)
        .take(width)
        .collect::<String>()
        .trim()
        .to_string()
}

pub(super) fn float_field(line: &str, start: usize, width: usize) -> Option<f64> {
    let f = line
        .get(start..(start + width).min(line.len()))
        .unwrap_or("")
        .trim();
    if f.is_empty() {
        Some(0.0)
    } else {
        parse_f64(f)
    }
}

/// The numbers of a line: whitespace-separated, or, if that fails (fields that touch), the
/// fixed-width fields `widths` (cycled).
pub(super) fn numbers(line: &str, widths: &[usize]) -> Option<Vec<f64>> {
    if let Some(v) = line
        .split_whitespace()
        .map(parse_f64)
        .collect::<Option<Vec<_>>>()
    {
        return Some(v);
    }
    let mut out = Vec::new();
    let mut pos = 0;
    let mut k = 0;
    while pos < line.len() {
        let w = widths[k % widths.len()];
        let f = line.get(pos..(pos + w).min(line.len()))?;
        if !f.trim().is_empty() {
            out.push(parse_f64(f)?);
        }
        pos += w;
        k += 1;
    }
    Some(out)
}

pub(super) struct Ctx<'s> {
    pub(super) source: &'s str,
    pub(super) number: String,
    pub(super) line: usize,
}

impl Ctx<'_> {
    pub(super) fn err(&self, line: usize, msg: impl std::fmt::Display) -> Error {
        Error::Input(format!(
            "{}: dataset {} starting at line {}: line {line}: {msg}",
            self.source, self.number, self.line
        ))
    }
}

pub(super) fn record<'b>(
    ctx: &Ctx,
    body: &'b [(usize, String)],
    k: usize,
    what: &str,
) -> Result<&'b (usize, String)> {
    body.get(k).ok_or_else(|| {
        ctx.err(
            body.last().map(|l| l.0).unwrap_or(ctx.line),
            format!("the dataset ends before record {} ({what})", k + 1),
        )
    })
}

pub(super) fn id_lines(body: &[(usize, String)]) -> [String; 5] {
    std::array::from_fn(|k| {
        body.get(k)
            .map(|l| l.1.trim_end().to_string())
            .unwrap_or_default()
    })
}

pub(super) fn data_numbers(
    ctx: &Ctx,
    lines: &[(usize, String)],
    widths: &[usize],
) -> Result<Vec<f64>> {
    let mut out = Vec::new();
    for (ln, l) in lines {
        out.extend(
            numbers(l, widths)
                .ok_or_else(|| ctx.err(*ln, format!("`{}` is not a row of numbers", l.trim())))?,
        );
    }
    Ok(out)
}
