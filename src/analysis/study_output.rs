//! The outputs of a design study ([`super::study::SweepResult`]): the long-form table (CSV),
//! its JSON, the picture and the summary for humans. With `--frf` specs every run adds one row
//! per spec after its mode rows ([`super::study_frf`]).

use super::study::{family_name, RunStatus, StudySpec, SweepResult};
use crate::error::{Error, Result};
use crate::post::table::Table;

impl SweepResult {
    /// Runs that failed.
    pub fn failed(&self) -> usize {
        self.runs
            .iter()
            .filter(|r| r.status == RunStatus::Failed)
            .count()
    }

    /// The columns of the long form: `run`, the keys, `label`, `family`, `n`, `a`,
    /// `multiplicity`, `frequency_hz`, `damping_ratio` (damped), with `--frf` specs
    /// `peak_magnitude`, `peak_level_db`, `db_reference`, then `mac`, `run_label`, `status`,
    /// `message`.
    pub fn columns(&self) -> Vec<String> {
        let mut header: Vec<String> = vec!["run".into()];
        header.extend(self.keys.iter().cloned());
        header.extend(
            ["label", "family", "n", "a", "multiplicity", "frequency_hz"].map(String::from),
        );
        if self.spec.damped {
            header.push("damping_ratio".into());
        }
        if !self.spec.frf.is_empty() {
            header.extend(["peak_magnitude", "peak_level_db", "db_reference"].map(String::from));
        }
        header.extend(["mac", "run_label", "status", "message"].map(String::from));
        header
    }

    /// The rows of the long form as (column, value) pairs, numbers as JSON numbers and absent
    /// values as null: per run one row per nominal mode, then one per `--frf` spec (`label`
    /// the spec's name, `family` `frf`, `frequency_hz` the peak's frequency); a run whose
    /// modal analysis failed has one row, with its reason.
    pub fn rows(&self) -> Vec<serde_json::Map<String, serde_json::Value>> {
        use serde_json::{json, Map};
        let mut rows = Vec::new();
        for r in &self.runs {
            let mut head = Map::new();
            head.insert("run".into(), json!(r.run));
            for (k, v) in self.keys.iter().zip(&r.values) {
                head.insert(k.clone(), json!(v));
            }
            if r.modes.is_empty() {
                let mut row = head.clone();
                row.insert("status".into(), json!("failed"));
                row.insert("message".into(), json!(r.message));
                rows.push(row);
                continue;
            }
            for (m, nm) in r.modes.iter().zip(&self.nominal) {
                let mut row = head.clone();
                row.insert("label".into(), json!(nm.label));
                row.insert("family".into(), json!(family_name(nm.family)));
                row.insert("n".into(), json!(nm.n));
                row.insert("a".into(), json!(nm.a));
                row.insert("multiplicity".into(), json!(nm.multiplicity));
                row.insert("frequency_hz".into(), json!(m.frequency_hz));
                if self.spec.damped {
                    row.insert("damping_ratio".into(), json!(m.damping_ratio));
                }
                row.insert("mac".into(), json!(m.mac));
                row.insert("run_label".into(), json!(m.run_label));
                row.insert("status".into(), json!("ok"));
                if m.frequency_hz.is_none() {
                    row.insert(
                        "message".into(),
                        json!("not found (no mode of its harmonic with MAC >= min_mac)"),
                    );
                }
                rows.push(row);
            }
            for (f, x) in self.spec.frf.iter().zip(&r.frf) {
                let mut row = head.clone();
                row.insert("label".into(), json!(f.name()));
                row.insert("family".into(), json!("frf"));
                match &x.peak {
                    Some(p) => {
                        row.insert("frequency_hz".into(), json!(p.frequency_hz));
                        row.insert("peak_magnitude".into(), json!(p.magnitude));
                        row.insert("peak_level_db".into(), json!(p.level_db));
                        row.insert("db_reference".into(), json!(p.reference));
                        row.insert("status".into(), json!("ok"));
                        if p.at_band_edge {
                            row.insert("message".into(), json!(p.remark()));
                        }
                    }
                    None => {
                        row.insert("status".into(), json!("failed"));
                        row.insert("message".into(), json!(x.message));
                    }
                }
                rows.push(row);
            }
        }
        rows
    }

    /// The long-form table (CSV): [`Self::columns`] and [`Self::rows`], numbers in full
    /// precision (shortest round trip), the MAC to 4 decimals.
    pub fn table(&self) -> Table {
        let header = self.columns();
        let mut t = Table::new(header.clone());
        for row in self.rows() {
            t.push(
                header
                    .iter()
                    .map(|c| match row.get(c) {
                        None | Some(serde_json::Value::Null) => String::new(),
                        Some(serde_json::Value::String(s)) => s.clone(),
                        Some(serde_json::Value::Number(x)) if c == "mac" => {
                            format!("{:.4}", x.as_f64().unwrap_or(f64::NAN))
                        }
                        Some(serde_json::Value::Number(x)) => match x.as_f64() {
                            Some(v) if x.is_f64() => format!("{v:?}"),
                            _ => x.to_string(),
                        },
                        Some(other) => other.to_string(),
                    })
                    .collect::<Vec<_>>(),
            );
        }
        t
    }

    /// The long form as JSON: `{ "keys", "spec", "solver", "nominal", "frf", "runs",
    /// "failed", "wall_s", "rows": [...] }`, each row an object with the table's columns
    /// (numbers as numbers; a column a row does not have is left out), `frf` the specs with
    /// their names and the nominal design's peaks.
    pub fn to_json(&self) -> serde_json::Value {
        use serde_json::{json, Value};
        let rows: Vec<Value> = self.rows().into_iter().map(Value::Object).collect();
        let frf: Vec<Value> = self
            .spec
            .frf
            .iter()
            .zip(&self.nominal_frf)
            .map(|(f, p)| json!({ "name": f.name(), "spec": f, "nominal": p }))
            .collect();
        json!({
            "keys": self.keys,
            "spec": self.spec,
            "solver": self.solver,
            "nominal": self.nominal,
            "frf": frf,
            "runs": self.runs.len(),
            "failed": self.failed(),
            "wall_s": self.wall_s,
            "rows": rows,
        })
    }

    /// Checks that a picture can be drawn for this spec (before any run): a 1-D grid or a
    /// Monte Carlo study.
    pub fn check_plot(spec: &StudySpec) -> Result<()> {
        if spec.samples.is_none() && spec.factors.len() != 1 {
            return Err(Error::Input(format!(
                "--plot draws a 1-D sweep (frequency against the parameter) or a Monte Carlo study; this grid varies {} keys",
                spec.factors.len()
            )));
        }
        Ok(())
    }

    /// The picture: frequency against the parameter (1-D grid), one histogram per mode
    /// (Monte Carlo).
    pub fn picture(&self) -> Result<crate::post::plot_study::StudyPicture> {
        use crate::post::plot_study::{Curve, Histogram, StudyPicture};
        Self::check_plot(&self.spec)?;
        let labels: Vec<String> = self
            .nominal
            .iter()
            .map(|m| format!("{} {:.0} Hz", m.label, m.frequency_hz))
            .collect();
        if self.spec.samples.is_none() {
            let curves = labels
                .iter()
                .enumerate()
                .map(|(k, l)| Curve {
                    label: l.clone(),
                    points: self
                        .runs
                        .iter()
                        .map(|r| (r.values[0], r.modes.get(k).and_then(|m| m.frequency_hz)))
                        .collect(),
                })
                .collect();
            Ok(StudyPicture::Curves {
                title: format!(
                    "{} model: tracked modes against {}",
                    self.spec.variant.name(),
                    self.keys[0]
                ),
                x_label: self.keys[0].clone(),
                curves,
            })
        } else {
            let panels = labels
                .iter()
                .enumerate()
                .map(|(k, l)| Histogram {
                    label: l.clone(),
                    values: self
                        .runs
                        .iter()
                        .filter_map(|r| r.modes.get(k).and_then(|m| m.frequency_hz))
                        .collect(),
                    nominal: self.nominal[k].frequency_hz,
                })
                .collect();
            Ok(StudyPicture::Histograms {
                title: format!(
                    "{} model, {} Latin-hypercube samples of {}: frequency (Hz) per mode",
                    self.spec.variant.name(),
                    self.runs.len(),
                    self.keys.join(", ")
                ),
                panels,
            })
        }
    }

    /// A summary for humans: per nominal mode, its range over the runs.
    pub fn to_text(&self) -> String {
        let mut s = format!(
            "{} study of {} on the {} model ({} runs, {} failed, {:.1} s; {})\n\n",
            if self.spec.samples.is_some() {
                "Monte Carlo (Latin hypercube)"
            } else {
                "grid"
            },
            self.keys.join(", "),
            self.spec.variant.name(),
            self.runs.len(),
            self.failed(),
            self.wall_s,
            self.solver.describe(),
        );
        let mut t = Table::new([
            "label",
            "family",
            "nominal_hz",
            "min_hz",
            "max_hz",
            "mean_hz",
            "sd_hz",
            "found",
        ]);
        for (k, nm) in self.nominal.iter().enumerate() {
            let f: Vec<f64> = self
                .runs
                .iter()
                .filter_map(|r| r.modes.get(k).and_then(|m| m.frequency_hz))
                .collect();
            let n = f.len().max(1) as f64;
            let mean = f.iter().sum::<f64>() / n;
            let sd =
                (f.iter().map(|x| (x - mean).powi(2)).sum::<f64>() / (n - 1.0).max(1.0)).sqrt();
            let (lo, hi) = f
                .iter()
                .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), &x| {
                    (a.min(x), b.max(x))
                });
            t.push([
                nm.label.clone(),
                family_name(nm.family),
                format!("{:.3}", nm.frequency_hz),
                format!("{lo:.3}"),
                format!("{hi:.3}"),
                format!("{mean:.3}"),
                format!("{sd:.3}"),
                format!("{}/{}", f.len(), self.runs.len()),
            ]);
        }
        s.push_str(&t.to_text());
        if !self.spec.frf.is_empty() {
            let mut t = Table::new([
                "FRF peak",
                "reference",
                "nominal_hz",
                "nominal_db",
                "min_db",
                "max_db",
                "min_hz",
                "max_hz",
                "found",
            ]);
            for (k, (f, nominal)) in self.spec.frf.iter().zip(&self.nominal_frf).enumerate() {
                let peaks: Vec<_> = self
                    .runs
                    .iter()
                    .filter_map(|r| r.frf.get(k).and_then(|x| x.peak.as_ref()))
                    .collect();
                let range = |v: &dyn Fn(&crate::analysis::study_frf::FrfPeak) -> f64| {
                    peaks
                        .iter()
                        .map(|p| v(p))
                        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), x| {
                            (a.min(x), b.max(x))
                        })
                };
                let (db_lo, db_hi) = range(&|p| p.level_db);
                let (hz_lo, hz_hi) = range(&|p| p.frequency_hz);
                t.push([
                    f.name(),
                    format!("dB {}", nominal.reference),
                    format!("{:.2}", nominal.frequency_hz),
                    format!("{:.2}", nominal.level_db),
                    format!("{db_lo:.2}"),
                    format!("{db_hi:.2}"),
                    format!("{hz_lo:.2}"),
                    format!("{hz_hi:.2}"),
                    format!("{}/{}", peaks.len(), self.runs.len()),
                ]);
            }
            s.push('\n');
            s.push_str(&t.to_text());
        }
        for r in self.runs.iter().filter(|r| r.status == RunStatus::Failed) {
            s.push_str(&format!(
                "run {} failed: {}\n",
                r.run,
                r.message.as_deref().unwrap_or("")
            ));
        }
        s
    }
}
