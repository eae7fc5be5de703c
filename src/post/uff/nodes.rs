//! The geometry of a universal file: dataset 15 (nodes, single precision; written and read),
//! dataset 2411 (nodes, double precision; read only) and dataset 82 (trace lines, the
//! wireframe that modal software animates).
//!
//! ```text
//!   15    Format(4I10,1P3E13.5)  node label, definition and displacement coordinate
//!         systems, colour, x y z — one line per node
//!   2411  Format(4I10) then Format(1P3D25.16)  the same in two lines per node
//!   82    Format(3I10)  trace line number, number of nodes, colour; Format(80A1) its
//!         identification; Format(8I10) the node labels (0 lifts the pen)
//! ```

use std::fmt::Write as _;

use super::records::{float_field, fmt_e, id_line, int_field, numbers, parse_f64, record, Ctx};
use crate::error::Result;
use crate::geometry::Vec3;

/// Dataset 15 / 2411: a node.
#[derive(Debug, Clone, PartialEq)]
pub struct UffNode {
    /// Node label.
    pub label: i64,
    /// Definition coordinate system.
    pub definition_cs: i64,
    /// Displacement coordinate system.
    pub displacement_cs: i64,
    /// Colour.
    pub color: i64,
    /// Coordinates.
    pub coordinates: Vec3,
}

impl UffNode {
    /// A node in the global system (0), colour 11.
    pub fn new(label: i64, coordinates: Vec3) -> Self {
        UffNode {
            label,
            definition_cs: 0,
            displacement_cs: 0,
            color: 11,
            coordinates,
        }
    }
}

/// Dataset 82: a trace line (wireframe for animation in modal software).
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct TraceLine {
    /// Trace line number.
    pub number: i64,
    /// Colour.
    pub color: i64,
    /// Identification line.
    pub id: String,
    /// Node labels; 0 lifts the pen (the next node is a move, not a line).
    pub nodes: Vec<i64>,
}

pub(super) fn write15(out: &mut String, nodes: &[UffNode]) -> Result<()> {
    out.push_str("    -1\n    15\n");
    for n in nodes {
        let _ = write!(
            out,
            "{:10}{:10}{:10}{:10}",
            n.label, n.definition_cs, n.displacement_cs, n.color
        );
        for c in n.coordinates {
            fmt_e(c, 13, 5, out)?;
        }
        out.push('\n');
    }
    out.push_str("    -1\n");
    Ok(())
}

pub(super) fn write82(out: &mut String, t: &TraceLine) {
    out.push_str("    -1\n    82\n");
    let _ = writeln!(out, "{:10}{:10}{:10}", t.number, t.nodes.len(), t.color);
    out.push_str(&id_line(&t.id));
    out.push('\n');
    for chunk in t.nodes.chunks(8) {
        for n in chunk {
            let _ = write!(out, "{n:10}");
        }
        out.push('\n');
    }
    out.push_str("    -1\n");
}

pub(super) fn parse15(ctx: &Ctx, body: &[(usize, String)]) -> Result<Vec<UffNode>> {
    body.iter()
        .filter(|(_, l)| !l.trim().is_empty())
        .map(|(ln, l)| {
            let t: Vec<&str> = l.split_whitespace().collect();
            let fixed = || -> Option<UffNode> {
                Some(UffNode {
                    label: int_field(l, 0, 10)?,
                    definition_cs: int_field(l, 10, 10)?,
                    displacement_cs: int_field(l, 20, 10)?,
                    color: int_field(l, 30, 10)?,
                    coordinates: [
                        float_field(l, 40, 13)?,
                        float_field(l, 53, 13)?,
                        float_field(l, 66, 13)?,
                    ],
                })
            };
            let free = || -> Option<UffNode> {
                if t.len() != 7 {
                    return None;
                }
                Some(UffNode {
                    label: t[0].parse().ok()?,
                    definition_cs: t[1].parse().ok()?,
                    displacement_cs: t[2].parse().ok()?,
                    color: t[3].parse().ok()?,
                    coordinates: [parse_f64(t[4])?, parse_f64(t[5])?, parse_f64(t[6])?],
                })
            };
            free()
                .or_else(fixed)
                .ok_or_else(|| ctx.err(*ln, "node record (4I10,1P3E13.5) is not readable"))
        })
        .collect()
}

pub(super) fn parse2411(ctx: &Ctx, body: &[(usize, String)]) -> Result<Vec<UffNode>> {
    let lines: Vec<&(usize, String)> = body.iter().filter(|(_, l)| !l.trim().is_empty()).collect();
    lines
        .chunks(2)
        .map(|pair| {
            let (ln, a) = pair[0];
            let ints: Vec<i64> = a
                .split_whitespace()
                .filter_map(|t| t.parse().ok())
                .collect();
            let coords = pair
                .get(1)
                .and_then(|(_, b)| numbers(b, &[25]))
                .filter(|c| c.len() == 3 && ints.len() == 4)
                .ok_or_else(|| ctx.err(*ln, "node records (4I10 / 1P3D25.16) are not readable"))?;
            Ok(UffNode {
                label: ints[0],
                definition_cs: ints[1],
                displacement_cs: ints[2],
                color: ints[3],
                coordinates: [coords[0], coords[1], coords[2]],
            })
        })
        .collect()
}

pub(super) fn parse82(ctx: &Ctx, body: &[(usize, String)]) -> Result<TraceLine> {
    let (ln, r1) = record(ctx, body, 0, "trace line header")?;
    let h: Vec<i64> = r1
        .split_whitespace()
        .map(|t| t.parse().ok())
        .collect::<Option<_>>()
        .filter(|v: &Vec<i64>| v.len() >= 3)
        .ok_or_else(|| ctx.err(*ln, "record 1 (3I10) is not three integers"))?;
    let id = record(ctx, body, 1, "identification")?
        .1
        .trim_end()
        .to_string();
    let mut nodes = Vec::new();
    for (ln, l) in &body[2.min(body.len())..] {
        for t in l.split_whitespace() {
            nodes.push(
                t.parse()
                    .map_err(|_| ctx.err(*ln, format!("node `{t}` is not an integer")))?,
            );
        }
    }
    if nodes.len() as i64 != h[1] {
        return Err(ctx.err(
            *ln,
            format!(
                "record 1 announces {} nodes, the trace line has {}",
                h[1],
                nodes.len()
            ),
        ));
    }
    Ok(TraceLine {
        number: h[0],
        color: h[2],
        id,
        nodes,
    })
}
