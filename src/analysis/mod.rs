//! Analyses: the top of the data flow, one per command. Each takes a validated config and a
//! variant and returns a serializable report.

pub mod calibrate;
pub mod calibrate_membrane;
pub mod campbell;
pub mod campbell_reduced;
pub mod cavity;
pub mod export;
pub mod frf;
pub mod mac;
pub mod modal;
pub mod modes;
pub mod rotation;
pub mod rotation_damped;
pub mod rotation_frf;
pub mod sensitivity;
pub mod sensitivity_exact;
pub mod sensitivity_matrices;
pub mod study;
pub mod study_frf;
pub mod study_frf_plot;
pub mod study_output;
pub mod system;
pub mod tracking;
pub mod variants;
pub mod visual;
pub mod wheel;
