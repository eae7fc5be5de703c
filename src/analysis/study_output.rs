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

    /// The long-form table: one row per run and nominal mode (one row for a failed run).
    pub fn table(&self) -> Table {
        let mut header: Vec<String> = vec!["run".into()];
        header.extend(self.keys.iter().cloned());
        header.extend(
            ["label", "family", "n", "a", "multiplicity", "frequency_hz"]
                .iter()
                .map(|s| s.to_string()),
        );
        if self.spec.damped {
            header.push("damping_ratio".into());
        }
        header.extend(["mac", "run_label", "status", "message"].map(String::from));
        let mut t = Table::new(header);
        let opt = |v: Option<f64>| v.map_or(String::new(), |x| format!("{x:?}"));
        for r in &self.runs {
            let head: Vec<String> = std::iter::once(r.run.to_string())
                .chain(r.values.iter().map(|v| format!("{v:?}")))
                .collect();
            let status = match r.status {
                RunStatus::Ok => "ok",
                RunStatus::Failed => "failed",
            };
            if r.status == RunStatus::Failed {
                let mut row = head.clone();
                row.extend(std::iter::repeat_n(String::new(), 6));
                if self.spec.damped {
                    row.push(String::new());
                }
                row.extend([
                    String::new(),
                    String::new(),
                    status.to_string(),
                    r.message.clone().unwrap_or_default(),
                ]);
                t.push(row);
                continue;
            }
            for (m, nm) in r.modes.iter().zip(&self.nominal) {
                let mut row = head.clone();
                row.extend([
                    nm.label.clone(),
                    family_name(nm.family),
                    nm.n.to_string(),
                    nm.a.to_string(),
                    nm.multiplicity.to_string(),
                    opt(m.frequency_hz),
                ]);
                if self.spec.damped {
                    row.push(opt(m.damping_ratio));
                }
                row.extend([
                    m.mac.map_or(String::new(), |x| format!("{x:.4}")),
                    m.run_label.clone().unwrap_or_default(),
                    status.to_string(),
                    if m.frequency_hz.is_none() {
                        "not found (no mode of its harmonic with MAC >= min_mac)".into()
                    } else {
                        String::new()
                    },
                ]);
                t.push(row);
            }
        }
        t
    }

    /// The long form as JSON: `{ "keys", "nominal", "solver", "wall_s", "rows": [...] }`,
    /// each row an object with the table's columns (numbers as numbers, absent values null).
    pub fn to_json(&self) -> serde_json::Value {
        use serde_json::{json, Map, Value};
        let mut rows = Vec::new();
        for r in &self.runs {
            let mut head = Map::new();
            head.insert("run".into(), json!(r.run));
            for (k, v) in self.keys.iter().zip(&r.values) {
                head.insert(k.clone(), json!(v));
            }
            if r.status == RunStatus::Failed {
                let mut row = head.clone();
                row.insert("status".into(), json!("failed"));
                row.insert("message".into(), json!(r.message));
                rows.push(Value::Object(row));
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
                rows.push(Value::Object(row));
            }
        }
        json!({
            "keys": self.keys,
            "spec": self.spec,
            "solver": self.solver,
            "nominal": self.nominal,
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
