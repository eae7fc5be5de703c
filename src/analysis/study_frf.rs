//! FRF peak levels of a design study (`tyrering sweep --frf SPEC`): for every run, the largest
//! magnitude of one frequency response function inside a frequency band, its frequency, and
//! its level in dB.
//!
//! A spec is a comma-separated list of `field=value`:
//!
//! ```text
//!   drive=radial@0deg,response=spindle-fz,band=180:260
//!   drive=radial@0deg,response=radial@180deg,kind=inertance,band=60:120,df=0.25
//!   drive=axial@0deg,y=0.03,response=pressure@0deg,band=200:250,ref=2e-5
//! ```
//!
//! | field | meaning | default |
//! |---|---|---|
//! | `drive` | drive point, as `tyrering frf --drive` | required |
//! | `response` | response, as `tyrering frf --response` | required |
//! | `band` | `LO:HI` (Hz), both ends on the grid when `HI - LO` is a multiple of `df` | required |
//! | `kind` | `receptance`, `mobility`, `inertance` (`accelerance`): point responses only | `mobility`, as `frf --kind` |
//! | `df` | frequency step (Hz) | 0.5, as `frf --df` |
//! | `modes` | structural modes of the subspace | 80, as `frf --modes` |
//! | `ref` | reference of the dB level, in the FRF's units | 1 |
//!
//! A `y=...` piece right after `drive=` or `response=` belongs to that point
//! (`drive=axial@0deg,y=0.03`), as in the `frf` command's point syntax.
//!
//! Every run's FRF is the `frf` command's: [`super::frf::frf_analysis`] on the run's config
//! with the drive, the response, the kind, the frequency grid
//! `frequency_grid(LO, HI, df)` (the grid of `frf --fmin LO --fmax HI --df df`) and the
//! number of modes of the spec, so a one-run study's peak is the `frf` command's largest
//! magnitude over the band, bit for bit. The peak is the grid point of the largest `|H|`
//! (the first one on a tie); a maximum on the band's first or last point is flagged, since it
//! is no resonance peak inside the band.
//!
//! The level is `L = 20 lg(|H| / H_ref)` dB, the level of a root-power (field) quantity
//! (ISO 80000-3:2006 item 3-21 / IEC 60027-3): `ref = 1` gives dB re 1 unit of the FRF (re
//! 1 m/(N s^2) for an inertance, re 1 N/N for a spindle force); `ref=2e-5` on a cavity
//! pressure gives dB re 20 uPa/N, the reference sound pressure of ISO 1683:2015 per newton.

use faer::c64;
use serde::{Deserialize, Serialize};

use super::frf::{self, FrfRequest, ResponseSpec};
use crate::config::Config;
use crate::error::{Error, Result};
use crate::model::Variant;
use crate::solve::frf::ResponseKind;

/// The `frf` command's default `--df` (Hz).
pub const DEFAULT_DF_HZ: f64 = 0.5;
/// The `frf` command's default `--modes`.
pub const DEFAULT_MODES: usize = 80;

const SPEC_HELP: &str = "use e.g. `drive=radial@90deg,response=spindle-fz,band=180:260` \
(fields drive, response, band=LO:HI Hz; optional kind, df, modes, ref)";

/// One `--frf` spec, canonical (the points as their labels, which parse back to the same
/// points).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct FrfPeakSpec {
    /// Drive point (`frf --drive`).
    pub drive: String,
    /// Response (`frf --response`).
    pub response: String,
    /// Receptance, mobility or inertance (point responses).
    pub kind: ResponseKind,
    /// The band `[LO, HI]` (Hz).
    pub band_hz: [f64; 2],
    /// Frequency step (Hz).
    pub df_hz: f64,
    /// Structural modes of the subspace.
    pub modes: usize,
    /// Reference of the dB level, in the FRF's units.
    pub reference: f64,
}

/// Parses `kind` as the `frf` command's `--kind` does.
fn parse_kind(arg: &str, value: &str) -> Result<ResponseKind> {
    frf::parse_kind(value).map_err(|e| Error::Input(format!("--frf `{arg}`: field `kind`: {e}")))
}

impl FrfPeakSpec {
    /// Parses a spec (module docs); an error names the spec and the field.
    pub fn parse(arg: &str) -> Result<FrfPeakSpec> {
        let bad = |field: &str, why: &str| {
            Error::Input(format!(
                "--frf `{arg}`: field `{field}`: {why}; {SPEC_HELP}"
            ))
        };
        // split on commas; a `y=` piece belongs to the point before it
        let mut fields: Vec<(String, String)> = Vec::new();
        for piece in arg.split(',') {
            let piece = piece.trim();
            if piece.is_empty() {
                continue;
            }
            let (key, value) = piece
                .split_once('=')
                .ok_or_else(|| bad(piece, "not a `field=value` pair"))?;
            let key = key.trim().to_ascii_lowercase();
            if key == "y" {
                match fields.last_mut() {
                    Some((k, v)) if k == "drive" || k == "response" => {
                        v.push(',');
                        v.push_str(piece);
                        continue;
                    }
                    _ => return Err(bad("y", "`y=` must follow `drive=` or `response=`")),
                }
            }
            if fields.iter().any(|(k, _)| *k == key) {
                return Err(bad(&key, "given twice"));
            }
            fields.push((key, value.trim().to_string()));
        }
        let mut drive = None;
        let mut response = None;
        let mut kind = None;
        let mut band = None;
        let mut df_hz = DEFAULT_DF_HZ;
        let mut modes = DEFAULT_MODES;
        let mut reference = 1.0;
        let positive = |field: &str, v: &str| -> Result<f64> {
            match v.parse::<f64>() {
                Ok(x) if x.is_finite() && x > 0.0 => Ok(x),
                _ => Err(bad(field, &format!("`{v}` is not a positive number"))),
            }
        };
        for (key, value) in &fields {
            match key.as_str() {
                "drive" => {
                    let p = frf::parse_point(value).map_err(|e| bad("drive", &e.to_string()))?;
                    drive = Some(p.label());
                }
                "response" => {
                    let r =
                        frf::parse_response(value).map_err(|e| bad("response", &e.to_string()))?;
                    response = Some(r);
                }
                "kind" => kind = Some(parse_kind(arg, value)?),
                "band" => {
                    let (lo, hi) = value
                        .split_once(':')
                        .ok_or_else(|| bad("band", &format!("`{value}` is not LO:HI (Hz)")))?;
                    let num = |s: &str| match s.trim().parse::<f64>() {
                        Ok(x) if x.is_finite() && x >= 0.0 => Ok(x),
                        _ => Err(bad(
                            "band",
                            &format!("`{}` is not a frequency of 0 Hz or more", s.trim()),
                        )),
                    };
                    let (lo, hi) = (num(lo)?, num(hi)?);
                    if hi <= lo {
                        return Err(bad("band", &format!("LO {lo} Hz must be below HI {hi} Hz")));
                    }
                    band = Some([lo, hi]);
                }
                "df" => df_hz = positive("df", value)?,
                "modes" => {
                    modes = match value.parse::<usize>() {
                        Ok(m) if m > 0 => m,
                        _ => {
                            return Err(bad(
                                "modes",
                                &format!("`{value}` is not a whole number of at least 1"),
                            ))
                        }
                    }
                }
                "ref" => reference = positive("ref", value)?,
                other => {
                    return Err(bad(
                        other,
                        "unknown field (known: drive, response, band, kind, df, modes, ref)",
                    ))
                }
            }
        }
        let drive = drive.ok_or_else(|| bad("drive", "missing"))?;
        let response = response.ok_or_else(|| bad("response", "missing"))?;
        let band_hz = band.ok_or_else(|| bad("band", "missing"))?;
        if kind.is_some() && !matches!(response, ResponseSpec::Point(_)) {
            return Err(bad(
                "kind",
                &format!(
                    "`{}` is not a point motion, its FRF has one kind (Pa/N, N/N or N m/N); drop `kind`",
                    response.label()
                ),
            ));
        }
        frf::frequency_grid(band_hz[0], band_hz[1], df_hz)
            .map_err(|e| bad("band", &e.to_string()))?;
        Ok(FrfPeakSpec {
            drive,
            response: response.label(),
            kind: kind.unwrap_or(ResponseKind::Mobility),
            band_hz,
            df_hz,
            modes,
            reference,
        })
    }

    /// A short name: `RESPONSE / DRIVE KIND LO-HI Hz` (the kind only for point motions).
    pub fn name(&self) -> String {
        let point_motion =
            frf::parse_response(&self.response).is_ok_and(|r| matches!(r, ResponseSpec::Point(_)));
        let kind = if point_motion {
            format!(" {}", kind_name(self.kind))
        } else {
            String::new()
        };
        format!(
            "{} / {}{kind} {}-{} Hz",
            self.response, self.drive, self.band_hz[0], self.band_hz[1]
        )
    }

    /// The frequencies of the band (Hz): the `frf --fmin LO --fmax HI --df df` grid.
    pub fn frequencies_hz(&self) -> Result<Vec<f64>> {
        frf::frequency_grid(self.band_hz[0], self.band_hz[1], self.df_hz)
    }

    /// The `frf` command's request for this spec on `variant`.
    pub fn request(&self, variant: Variant) -> Result<FrfRequest> {
        let mut r = FrfRequest::new(
            variant,
            vec![frf::parse_point(&self.drive)?],
            vec![frf::parse_response(&self.response)?],
            self.frequencies_hz()?,
        );
        r.kind = self.kind;
        r.structural_modes = self.modes;
        Ok(r)
    }
}

/// `receptance`, `mobility`, `inertance`.
pub fn kind_name(kind: ResponseKind) -> &'static str {
    match kind {
        ResponseKind::Receptance => "receptance",
        ResponseKind::Mobility => "mobility",
        ResponseKind::Inertance => "inertance",
    }
}

/// The peak of one FRF in its band.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct FrfPeak {
    /// Frequency of the largest `|H|` on the band's grid (Hz).
    pub frequency_hz: f64,
    /// The largest `|H|` (in `units`).
    pub magnitude: f64,
    /// `20 lg(magnitude / reference)` (dB).
    pub level_db: f64,
    /// Units of the magnitude (`m/(N s^2)`, `N/N`, `Pa/N`, ...).
    pub units: String,
    /// The reference of the level: `"re 1 N/N"`.
    pub reference: String,
    /// The maximum lies on the band's first or last frequency: no resonance peak inside.
    pub at_band_edge: bool,
}

impl FrfPeak {
    /// A remark for the output's message column (empty when the peak is inside the band).
    pub fn remark(&self) -> String {
        if self.at_band_edge {
            "largest |H| on the band's edge (no resonance peak inside the band)".into()
        } else {
            String::new()
        }
    }
}

/// Index of the largest `|H|` (the first on a tie), `None` for an empty or all-NaN FRF.
pub fn peak_index(values: &[c64]) -> Option<usize> {
    let mut best: Option<(usize, f64)> = None;
    for (k, z) in values.iter().enumerate() {
        let m = z.norm();
        if m.is_nan() {
            continue;
        }
        if best.is_none_or(|(_, b)| m > b) {
            best = Some((k, m));
        }
    }
    best.map(|(k, _)| k)
}

/// A number as short as it reads back: `1`, `0.001`, `2e-5`.
fn short(v: f64) -> String {
    if v == 0.0 || (1e-3..1e6).contains(&v.abs()) {
        format!("{v}")
    } else {
        format!("{v:e}")
    }
}

/// The `frf` command's FRF of `spec` on `config` and its peak in the band.
pub fn frf_peak(config: &Config, variant: Variant, spec: &FrfPeakSpec) -> Result<FrfPeak> {
    let request = spec.request(variant)?;
    let report = frf::frf_analysis(config, &request)?;
    let v = report.primary();
    let pair = v
        .pairs
        .first()
        .ok_or_else(|| Error::Solve(format!("the FRF `{}` gave no pair", spec.name())))?;
    let values = pair.values();
    let k = peak_index(&values).ok_or_else(|| {
        Error::Solve(format!(
            "the FRF `{}` has no finite value in the band",
            spec.name()
        ))
    })?;
    let magnitude = pair.magnitude[k];
    Ok(FrfPeak {
        frequency_hz: report.frequencies_hz[k],
        magnitude,
        level_db: 20.0 * (magnitude / spec.reference).log10(),
        units: pair.units.clone(),
        reference: format!("re {} {}", short(spec.reference), pair.units),
        at_band_edge: k == 0 || k + 1 == values.len(),
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn specs_parse_with_the_frf_commands_defaults_and_points() {
        let s = FrfPeakSpec::parse("drive=radial@0deg,response=spindle-fz,band=180:260").unwrap();
        assert_eq!(s.drive, "radial@0deg");
        assert_eq!(s.response, "spindle-fz");
        assert_eq!(s.kind, ResponseKind::Mobility);
        assert_eq!(s.band_hz, [180.0, 260.0]);
        assert_eq!((s.df_hz, s.modes, s.reference), (0.5, 80, 1.0));
        assert_eq!(s.frequencies_hz().unwrap().len(), 161);
        let s = FrfPeakSpec::parse(
            "drive=axial@0deg,y=0.03, response=radial@180deg , kind=accelerance,band=60:120,df=0.25,modes=60,ref=1e-3",
        )
        .unwrap();
        assert_eq!(s.drive, "axial@0deg,y=0.03");
        assert_eq!(s.kind, ResponseKind::Inertance);
        assert_eq!((s.df_hz, s.modes, s.reference), (0.25, 60, 1e-3));
        assert_eq!(
            s.name(),
            "radial@180deg / axial@0deg,y=0.03 inertance 60-120 Hz"
        );
        // the canonical spec parses back to itself
        let again = FrfPeakSpec::parse(&format!(
            "drive={},response={},kind={},band={}:{},df={},modes={},ref={}",
            s.drive,
            s.response,
            kind_name(s.kind),
            s.band_hz[0],
            s.band_hz[1],
            s.df_hz,
            s.modes,
            s.reference
        ))
        .unwrap();
        assert_eq!(again, s);
    }

    #[test]
    fn bad_specs_name_the_field() {
        for (spec, field) in [
            ("response=spindle-fz,band=180:260", "`drive`: missing"),
            ("drive=radial@0deg,band=180:260", "`response`: missing"),
            ("drive=radial@0deg,response=spindle-fz", "`band`: missing"),
            (
                "drive=radial@0deg,response=spindle-fz,band=260:180",
                "`band`",
            ),
            ("drive=radial@0deg,response=spindle-fz,band=180", "`band`"),
            ("drive=radial@0deg,response=spindle-fz,band=a:260", "`band`"),
            (
                "drive=radiall@0deg,response=spindle-fz,band=180:260",
                "`drive`",
            ),
            (
                "drive=radial@0deg,response=spindle-fq,band=180:260",
                "`response`",
            ),
            (
                "drive=radial@0deg,response=radial@0deg,band=1:2,kind=velocity",
                "`kind`",
            ),
            (
                "drive=radial@0deg,response=spindle-fz,band=1:2,kind=inertance",
                "`kind`",
            ),
            (
                "drive=radial@0deg,response=spindle-fz,band=1:2,df=0",
                "`df`",
            ),
            (
                "drive=radial@0deg,response=spindle-fz,band=1:2,modes=0",
                "`modes`",
            ),
            (
                "drive=radial@0deg,response=spindle-fz,band=1:2,ref=-1",
                "`ref`",
            ),
            (
                "drive=radial@0deg,response=spindle-fz,band=1:2,colour=red",
                "`colour`",
            ),
            (
                "drive=radial@0deg,drive=axial@0deg,response=spindle-fz,band=1:2",
                "given twice",
            ),
            (
                "y=0.1,drive=radial@0deg,response=spindle-fz,band=1:2",
                "`y`",
            ),
            (
                "drive=radial@0deg,response=spindle-fz,band=0:1000000",
                "`band`",
            ),
        ] {
            let e = FrfPeakSpec::parse(spec).unwrap_err();
            assert!(e.is_bad_input(), "{spec}: {e}");
            let m = e.to_string();
            assert!(m.contains("--frf") && m.contains(field), "{spec}: {m}");
        }
    }

    #[test]
    fn the_peak_is_the_first_largest_magnitude() {
        let v: Vec<c64> = [1.0, 3.0, -3.0, 2.0, f64::NAN]
            .iter()
            .map(|&x| c64::new(x, 0.0))
            .collect();
        assert_eq!(peak_index(&v), Some(1));
        assert_eq!(peak_index(&[]), None);
        assert_eq!(peak_index(&[c64::new(f64::NAN, 0.0)]), None);
    }
}
