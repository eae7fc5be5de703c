//! Dataset 58 (function at nodal DOF: an FRF, a spectrum, a time history) and its binary
//! variant 58b: the function, its DOF identification and axis characteristics, the writer and
//! the reader (ASCII and binary).
//!
//! Dataset 58 (written with the full 11 header records):
//!
//! ```text
//!   1-5  ID lines (80A1); "NONE" if unused
//!   6    Format(2(I5,I10),2(1X,10A1,I10,I4))  function type (4 = FRF), function id, version,
//!        load case, response entity/node/direction, reference entity/node/direction
//!   7    Format(3I10,3E13.5)  ordinate data type (2/4 real single/double, 5/6 complex
//!        single/double), number of points, spacing (1 even, 0 uneven), abscissa min,
//!        increment, z-axis value
//!   8-11 Format(I10,3I5,2(1X,20A1))  abscissa, ordinate numerator, ordinate denominator and
//!        z-axis data characteristics: specific data type (8 displacement, 11 velocity,
//!        12 acceleration, 13 excitation force, 18 frequency, ...), length/force/temperature
//!        unit exponents, axis label, units label
//!   12   data: single precision 6E13.5; double: real even 4E20.12, real uneven
//!        2(E13.5,E20.12), complex even 4E20.12, complex uneven E13.5,2E20.12 (the abscissa is
//!        always single precision)
//! ```
//!
//! Directions (record 6): 1/2/3 = +X/+Y/+Z translation, 4/5/6 = rotation, negative for the
//! minus direction, 0 = scalar — see [`direction_code`].

use std::fmt::Write as _;

use faer::c64;

use super::records::{
    data_type, fixed_text, float_field, fmt_e, id_line, id_lines, int_field, parse_f64, record,
    text_field, write_values, Ctx,
};
use crate::error::{Error, Result};
use crate::post::csv_frf::Frf;
use crate::solve::frf::ResponseKind;

/// Function type 4 of dataset 58 record 6: frequency response function.
pub const FUNCTION_TYPE_FRF: i32 = 4;

/// The UFF direction code of a structural DOF component in the crate's order
/// (0..6 = ux, uy, uz, rx, ry, rz): `component + 1`.
pub fn direction_code(component: usize) -> i32 {
    component as i32 + 1
}

/// Data characteristics of one axis (records 8-11 of dataset 58).
#[derive(Debug, Clone, PartialEq, Eq, Default)]
pub struct AxisInfo {
    /// Specific data type (see [`data_type`]).
    pub specific_data_type: i32,
    /// Length units exponent.
    pub length_exponent: i32,
    /// Force units exponent.
    pub force_exponent: i32,
    /// Temperature units exponent.
    pub temperature_exponent: i32,
    /// Axis label (`NONE` if unused).
    pub label: String,
    /// Axis units label (`NONE` if unused).
    pub units: String,
}

impl AxisInfo {
    pub(super) fn new(specific_data_type: i32, label: &str, units: &str) -> Self {
        AxisInfo {
            specific_data_type,
            label: label.into(),
            units: units.into(),
            ..Default::default()
        }
    }

    /// An unused axis (type 0, labels `NONE`).
    pub fn none() -> Self {
        AxisInfo::new(data_type::UNKNOWN, "NONE", "NONE")
    }
}

/// A node and direction of dataset 58 record 6.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct DofId {
    /// Entity name (`NONE` if unused).
    pub entity: String,
    /// Node label.
    pub node: i64,
    /// Direction code (see [`direction_code`]).
    pub direction: i32,
}

impl DofId {
    /// Node `node`, direction `direction`, entity `NONE`.
    pub fn new(node: i64, direction: i32) -> Self {
        DofId {
            entity: "NONE".into(),
            node,
            direction,
        }
    }
}

/// Abscissa of a dataset 58 function.
#[derive(Debug, Clone, PartialEq)]
pub enum Abscissa {
    /// `x_k = start + k increment`.
    Even {
        /// First value.
        start: f64,
        /// Increment.
        increment: f64,
    },
    /// Explicit values.
    Uneven(Vec<f64>),
}

/// Ordinate of a dataset 58 function.
#[derive(Debug, Clone, PartialEq)]
pub enum Ordinate {
    /// Real values.
    Real(Vec<f64>),
    /// Complex values.
    Complex(Vec<c64>),
}

impl Ordinate {
    /// Number of values.
    pub fn len(&self) -> usize {
        match self {
            Ordinate::Real(v) => v.len(),
            Ordinate::Complex(v) => v.len(),
        }
    }

    /// True if empty.
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }
}

/// Floating-point precision of the data values.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Precision {
    /// Single (6E13.5 in ASCII; 4-byte floats in 58b).
    Single,
    /// Double (E20.12 in ASCII; 8-byte floats in 58b).
    #[default]
    Double,
}

/// Dataset 58: a function at a nodal DOF (FRF, spectrum, coherence, time history, ...).
#[derive(Debug, Clone, PartialEq)]
pub struct FunctionAtDof {
    /// ID lines 1-5 (ID line 1 is the function description).
    pub id_lines: [String; 5],
    /// Function type (4 = FRF).
    pub function_type: i32,
    /// Function identification number.
    pub function_id: i64,
    /// Version or sequence number.
    pub version: i64,
    /// Load case (0 = single point excitation).
    pub load_case: i64,
    /// Response DOF.
    pub response: DofId,
    /// Reference (excitation) DOF.
    pub reference: DofId,
    /// Precision of the values (as read; as to be written).
    pub precision: Precision,
    /// Abscissa.
    pub abscissa: Abscissa,
    /// Values.
    pub ordinate: Ordinate,
    /// Z-axis value (0 if unused).
    pub z_axis_value: f64,
    /// Record 8.
    pub abscissa_axis: AxisInfo,
    /// Record 9.
    pub ordinate_numerator: AxisInfo,
    /// Record 10.
    pub ordinate_denominator: AxisInfo,
    /// Record 11.
    pub z_axis: AxisInfo,
}

impl FunctionAtDof {
    /// An FRF (function type 4, complex double precision, SI units) of a response of `kind`
    /// (displacement, velocity or acceleration per force) at `response` to a force at
    /// `reference`. The abscissa is written as even if the frequencies are equally spaced to
    /// 1e-9 of the increment, else explicitly.
    pub fn frf(
        description: &str,
        kind: ResponseKind,
        frequency_hz: &[f64],
        values: &[c64],
        response: DofId,
        reference: DofId,
    ) -> Result<Self> {
        if frequency_hz.len() != values.len() || frequency_hz.is_empty() {
            return Err(Error::Input(format!(
                "FRF `{description}`: {} frequencies and {} values; give one value per frequency",
                frequency_hz.len(),
                values.len()
            )));
        }
        let (numerator, units) = match kind {
            ResponseKind::Receptance => (
                AxisInfo::new(data_type::DISPLACEMENT, "Displacement", "m"),
                "m/N",
            ),
            ResponseKind::Mobility => (
                AxisInfo::new(data_type::VELOCITY, "Velocity", "m/s"),
                "m/s/N",
            ),
            ResponseKind::Inertance => (
                AxisInfo::new(data_type::ACCELERATION, "Acceleration", "m/s^2"),
                "m/s^2/N",
            ),
        };
        Ok(FunctionAtDof {
            id_lines: [
                description.to_string(),
                format!("tyrering FRF {units}"),
                "NONE".into(),
                "NONE".into(),
                "NONE".into(),
            ],
            function_type: FUNCTION_TYPE_FRF,
            function_id: 0,
            version: 0,
            load_case: 0,
            response,
            reference,
            precision: Precision::Double,
            abscissa: abscissa_of(frequency_hz),
            ordinate: Ordinate::Complex(values.to_vec()),
            z_axis_value: 0.0,
            abscissa_axis: AxisInfo::new(data_type::FREQUENCY, "Frequency", "Hz"),
            ordinate_numerator: numerator,
            ordinate_denominator: AxisInfo::new(data_type::EXCITATION_FORCE, "Force", "N"),
            z_axis: AxisInfo::none(),
        })
    }

    /// Number of points.
    pub fn len(&self) -> usize {
        self.ordinate.len()
    }

    /// True if there are no points.
    pub fn is_empty(&self) -> bool {
        self.ordinate.is_empty()
    }

    /// The abscissa values.
    pub fn abscissa_values(&self) -> Vec<f64> {
        match &self.abscissa {
            Abscissa::Even { start, increment } => (0..self.len())
                .map(|k| start + k as f64 * increment)
                .collect(),
            Abscissa::Uneven(x) => x.clone(),
        }
    }

    /// The values as complex numbers (real data get zero imaginary parts).
    pub fn complex_values(&self) -> Vec<c64> {
        match &self.ordinate {
            Ordinate::Real(v) => v.iter().map(|&x| c64::new(x, 0.0)).collect(),
            Ordinate::Complex(v) => v.clone(),
        }
    }

    /// As a plain [`Frf`] named after ID line 1 (or `node:dir/node:dir`).
    pub fn to_frf(&self) -> Frf {
        let id = self.id_lines[0].trim();
        let name = if id.is_empty() || id.eq_ignore_ascii_case("none") {
            format!(
                "{}:{}/{}:{}",
                self.response.node,
                self.response.direction,
                self.reference.node,
                self.reference.direction
            )
        } else {
            id.to_string()
        };
        Frf {
            name,
            frequency_hz: self.abscissa_values(),
            values: self.complex_values(),
        }
    }
}

fn abscissa_of(x: &[f64]) -> Abscissa {
    if x.len() >= 2 {
        let inc = x[1] - x[0];
        let even = inc > 0.0
            && x.windows(2).enumerate().all(|(k, w)| {
                (w[1] - w[0] - inc).abs() <= 1e-9 * inc
                    && (x[0] + (k + 1) as f64 * inc - w[1]).abs() <= 1e-9 * inc
            });
        if even {
            return Abscissa::Even {
                start: x[0],
                increment: inc,
            };
        }
    } else if x.len() == 1 {
        return Abscissa::Even {
            start: x[0],
            increment: 0.0,
        };
    }
    Abscissa::Uneven(x.to_vec())
}

fn write_axis(out: &mut String, a: &AxisInfo) {
    let _ = writeln!(
        out,
        "{:10}{:5}{:5}{:5} {} {}",
        a.specific_data_type,
        a.length_exponent,
        a.force_exponent,
        a.temperature_exponent,
        fixed_text(&a.label, 20),
        fixed_text(&a.units, 20)
    );
}

pub(super) fn write58(out: &mut String, f: &FunctionAtDof) -> Result<()> {
    let n = f.len();
    if let Abscissa::Uneven(x) = &f.abscissa {
        if x.len() != n {
            return Err(Error::Input(format!(
                "dataset 58 `{}`: {} abscissa values for {n} ordinate values",
                f.id_lines[0].trim(),
                x.len()
            )));
        }
    }
    out.push_str("    -1\n    58\n");
    for l in &f.id_lines {
        out.push_str(&id_line(l));
        out.push('\n');
    }
    let _ = writeln!(
        out,
        "{:5}{:10}{:5}{:10} {}{:10}{:4} {}{:10}{:4}",
        f.function_type,
        f.function_id,
        f.version,
        f.load_case,
        fixed_text(&f.response.entity, 10),
        f.response.node,
        f.response.direction,
        fixed_text(&f.reference.entity, 10),
        f.reference.node,
        f.reference.direction
    );
    let complex = matches!(f.ordinate, Ordinate::Complex(_));
    let ord_type = match (complex, f.precision) {
        (false, Precision::Single) => 2,
        (false, Precision::Double) => 4,
        (true, Precision::Single) => 5,
        (true, Precision::Double) => 6,
    };
    let (even, start, inc) = match f.abscissa {
        Abscissa::Even { start, increment } => (1, start, increment),
        Abscissa::Uneven(_) => (0, 0.0, 0.0),
    };
    let _ = write!(out, "{ord_type:10}{n:10}{even:10}");
    fmt_e(start, 13, 5, out)?;
    fmt_e(inc, 13, 5, out)?;
    fmt_e(f.z_axis_value, 13, 5, out)?;
    out.push('\n');
    for a in [
        &f.abscissa_axis,
        &f.ordinate_numerator,
        &f.ordinate_denominator,
        &f.z_axis,
    ] {
        write_axis(out, a);
    }
    // record 12: the value sequence and its formats
    let mut seq = Vec::with_capacity(3 * n);
    let x = match &f.abscissa {
        Abscissa::Uneven(x) => Some(x),
        Abscissa::Even { .. } => None,
    };
    for k in 0..n {
        if let Some(x) = x {
            seq.push(x[k]);
        }
        match &f.ordinate {
            Ordinate::Real(v) => seq.push(v[k]),
            Ordinate::Complex(v) => {
                seq.push(v[k].re);
                seq.push(v[k].im);
            }
        }
    }
    const SINGLE: (usize, usize) = (13, 5);
    const DOUBLE: (usize, usize) = (20, 12);
    match (f.precision, complex, x.is_some()) {
        (Precision::Single, _, _) => write_values(out, &seq, &[SINGLE], 6)?,
        (Precision::Double, _, false) => write_values(out, &seq, &[DOUBLE], 4)?,
        (Precision::Double, false, true) => write_values(out, &seq, &[SINGLE, DOUBLE], 4)?,
        (Precision::Double, true, true) => write_values(out, &seq, &[SINGLE, DOUBLE, DOUBLE], 3)?,
    }
    out.push_str("    -1\n");
    Ok(())
}

fn parse_axis(ctx: &Ctx, (ln, l): &(usize, String)) -> Result<AxisInfo> {
    let fixed = (|| {
        Some(AxisInfo {
            specific_data_type: int_field(l, 0, 10)? as i32,
            length_exponent: int_field(l, 10, 5)? as i32,
            force_exponent: int_field(l, 15, 5)? as i32,
            temperature_exponent: int_field(l, 20, 5)? as i32,
            label: text_field(l, 26, 20),
            units: text_field(l, 47, 20),
        })
    })();
    if let Some(a) = fixed {
        return Ok(a);
    }
    let t: Vec<&str> = l.split_whitespace().collect();
    let int = |k: usize| t.get(k).and_then(|s| s.parse::<i32>().ok());
    match (int(0), int(1), int(2), int(3)) {
        (Some(a), Some(b), Some(c), Some(d)) => Ok(AxisInfo {
            specific_data_type: a,
            length_exponent: b,
            force_exponent: c,
            temperature_exponent: d,
            label: t.get(4).unwrap_or(&"NONE").to_string(),
            units: t.get(5).unwrap_or(&"NONE").to_string(),
        }),
        _ => Err(ctx.err(*ln, "axis record (I10,3I5,2(1X,20A1)) is not readable")),
    }
}

fn parse_dof_record(
    ctx: &Ctx,
    (ln, l): &(usize, String),
) -> Result<(i32, i64, i64, i64, DofId, DofId)> {
    let fixed = (|| {
        Some((
            int_field(l, 0, 5)? as i32,
            int_field(l, 5, 10)?,
            int_field(l, 15, 5)?,
            int_field(l, 20, 10)?,
            DofId {
                entity: text_field(l, 31, 10),
                node: int_field(l, 41, 10)?,
                direction: int_field(l, 51, 4)? as i32,
            },
            DofId {
                entity: text_field(l, 56, 10),
                node: int_field(l, 66, 10)?,
                direction: int_field(l, 76, 4)? as i32,
            },
        ))
    })();
    if let Some(r) = fixed {
        return Ok(r);
    }
    let t: Vec<&str> = l.split_whitespace().collect();
    let int = |k: usize| t.get(k).and_then(|s| s.parse::<i64>().ok());
    match (
        int(0),
        int(1),
        int(2),
        int(3),
        int(5),
        int(6),
        int(8),
        int(9),
    ) {
        (Some(a), Some(b), Some(c), Some(d), Some(rn), Some(rd), Some(fn_), Some(fd)) => Ok((
            a as i32,
            b,
            c,
            d,
            DofId {
                entity: t[4].to_string(),
                node: rn,
                direction: rd as i32,
            },
            DofId {
                entity: t[7].to_string(),
                node: fn_,
                direction: fd as i32,
            },
        )),
        _ => Err(ctx.err(
            *ln,
            "record 6 (DOF identification, 2(I5,I10),2(1X,10A1,I10,I4)) is not readable",
        )),
    }
}

/// Records 1-11 of dataset 58, then the values (given as numbers already).
pub(super) fn parse58(
    ctx: &Ctx,
    header: &[(usize, String)],
    values: Vec<f64>,
    binary: bool,
) -> Result<FunctionAtDof> {
    let (function_type, function_id, version, load_case, response, reference) =
        parse_dof_record(ctx, record(ctx, header, 5, "DOF identification")?)?;
    let (ln7, r7) = record(ctx, header, 6, "data form")?;
    let form = (|| {
        Some((
            int_field(r7, 0, 10)?,
            int_field(r7, 10, 10)?,
            int_field(r7, 20, 10)?,
            float_field(r7, 30, 13)?,
            float_field(r7, 43, 13)?,
            float_field(r7, 56, 13)?,
        ))
    })()
    .or_else(|| {
        let t: Vec<&str> = r7.split_whitespace().collect();
        Some((
            t.first()?.parse().ok()?,
            t.get(1)?.parse().ok()?,
            t.get(2)?.parse().ok()?,
            t.get(3).and_then(|s| parse_f64(s)).unwrap_or(0.0),
            t.get(4).and_then(|s| parse_f64(s)).unwrap_or(0.0),
            t.get(5).and_then(|s| parse_f64(s)).unwrap_or(0.0),
        ))
    })
    .ok_or_else(|| ctx.err(*ln7, "record 7 (data form, 3I10,3E13.5) is not readable"))?;
    let (ord_type, n, spacing, start, increment, z_axis_value) = form;
    let (complex, precision) = match ord_type {
        2 => (false, Precision::Single),
        4 => (false, Precision::Double),
        5 => (true, Precision::Single),
        6 => (true, Precision::Double),
        t => {
            return Err(ctx.err(
                *ln7,
                format!("ordinate data type {t}: expected 2, 4, 5 or 6"),
            ))
        }
    };
    let even = match spacing {
        0 => false,
        1 => true,
        s => {
            return Err(ctx.err(
                *ln7,
                format!("abscissa spacing {s}: expected 0 (uneven) or 1 (even)"),
            ))
        }
    };
    let n =
        usize::try_from(n).map_err(|_| ctx.err(*ln7, format!("negative number of points {n}")))?;
    let per_point = usize::from(!even) + if complex { 2 } else { 1 };
    if values.len() != per_point * n {
        return Err(ctx.err(
            *ln7,
            format!(
                "record 7 announces {n} {} points ({} values), the data has {} values{}",
                if even {
                    "evenly spaced"
                } else {
                    "unevenly spaced"
                },
                per_point * n,
                values.len(),
                if binary { " (binary 58b)" } else { "" }
            ),
        ));
    }
    let mut x = Vec::new();
    let mut re = Vec::with_capacity(n);
    let mut im = Vec::new();
    for chunk in values.chunks(per_point) {
        let mut it = chunk.iter().copied();
        if !even {
            x.push(it.next().expect("chunk"));
        }
        re.push(it.next().expect("chunk"));
        if complex {
            im.push(it.next().expect("chunk"));
        }
    }
    Ok(FunctionAtDof {
        id_lines: id_lines(header),
        function_type,
        function_id,
        version,
        load_case,
        response,
        reference,
        precision,
        abscissa: if even {
            Abscissa::Even { start, increment }
        } else {
            Abscissa::Uneven(x)
        },
        ordinate: if complex {
            Ordinate::Complex(
                re.into_iter()
                    .zip(im)
                    .map(|(a, b)| c64::new(a, b))
                    .collect(),
            )
        } else {
            Ordinate::Real(re)
        },
        z_axis_value,
        abscissa_axis: parse_axis(ctx, record(ctx, header, 7, "abscissa characteristics")?)?,
        ordinate_numerator: parse_axis(ctx, record(ctx, header, 8, "ordinate characteristics")?)?,
        ordinate_denominator: parse_axis(ctx, record(ctx, header, 9, "ordinate denominator")?)?,
        z_axis: parse_axis(ctx, record(ctx, header, 10, "z-axis characteristics")?)?,
    })
}
