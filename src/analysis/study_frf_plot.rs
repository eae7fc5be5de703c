//! The FRF-peak picture of a design study (`tyrering sweep --frf SPEC --plot FILE`): with
//! `--frf` specs, `--plot FILE.svg` writes the modes to `FILE.svg` (`SweepResult::picture`)
//! and the peaks to `FILE-frf.svg` ([`frf_plot_path`]): for a 1-D sweep the peak level and the
//! peak frequency of every spec against the parameter, for a Monte Carlo study one scatter of
//! (frequency, level) per spec with the nominal design's peak marked
//! ([`crate::post::plot_study_frf`]).
//!
//! The values drawn are the output's (`peak_level_db`, `frequency_hz` of the spec's rows): the
//! picture is the CSV, not a second computation.

use std::path::{Path, PathBuf};

use super::study::SweepResult;
use super::study_frf::FrfPeak;
use crate::error::Result;
use crate::post::plot_study_frf::{FrfPeakPicture, PeakPoint, PeakScatter, PeakSeries};

/// The FRF-peak picture's file next to the modes' picture `plot`: `DIR/NAME-frf.EXT`.
pub fn frf_plot_path(plot: &Path) -> PathBuf {
    let stem = plot
        .file_stem()
        .map(|s| s.to_string_lossy().into_owned())
        .unwrap_or_default();
    let name = match plot.extension() {
        Some(ext) => format!("{stem}-frf.{}", ext.to_string_lossy()),
        None => format!("{stem}-frf"),
    };
    plot.with_file_name(name)
}

fn point(p: &FrfPeak) -> PeakPoint {
    PeakPoint {
        frequency_hz: p.frequency_hz,
        level_db: p.level_db,
        at_band_edge: p.at_band_edge,
    }
}

impl SweepResult {
    /// The FRF-peak picture (module docs), or `None` without `--frf` specs; the same studies as
    /// [`SweepResult::picture`] (a 1-D grid or a Monte Carlo study), else an input error.
    pub fn frf_picture(&self) -> Result<Option<FrfPeakPicture>> {
        if self.spec.frf.is_empty() {
            return Ok(None);
        }
        Self::check_plot(&self.spec)?;
        let reference = |k: usize| {
            self.nominal_frf
                .get(k)
                .map(|n| format!("dB {}", n.reference))
                .unwrap_or_else(|| "dB".into())
        };
        let peak = |r: &super::study::RunResult, k: usize| {
            r.frf.get(k).and_then(|x| x.peak.as_ref()).map(point)
        };
        let variant = self.spec.variant.name();
        if self.spec.samples.is_none() {
            let series = self
                .spec
                .frf
                .iter()
                .enumerate()
                .map(|(k, f)| PeakSeries {
                    label: format!("{} ({})", f.name(), reference(k)),
                    points: self
                        .runs
                        .iter()
                        .map(|r| (r.values[0], peak(r, k)))
                        .collect(),
                })
                .collect();
            Ok(Some(FrfPeakPicture::Sweep {
                title: format!("{variant} model: FRF peaks against {}", self.keys[0]),
                x_label: self.keys[0].clone(),
                series,
            }))
        } else {
            let panels = self
                .spec
                .frf
                .iter()
                .enumerate()
                .map(|(k, f)| PeakScatter {
                    label: f.name(),
                    level_label: format!("peak level ({})", reference(k)),
                    points: self.runs.iter().filter_map(|r| peak(r, k)).collect(),
                    nominal: self.nominal_frf.get(k).map(point),
                })
                .collect();
            Ok(Some(FrfPeakPicture::Scatter {
                title: format!(
                    "{variant} model, {} Latin-hypercube samples of {}: FRF peaks",
                    self.runs.len(),
                    self.keys.join(", ")
                ),
                panels,
            }))
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_peak_picture_sits_next_to_the_modes_picture() {
        assert_eq!(
            frf_plot_path(Path::new("out/sweep.png")),
            Path::new("out/sweep-frf.png")
        );
        assert_eq!(frf_plot_path(Path::new("mc.svg")), Path::new("mc-frf.svg"));
    }
}
