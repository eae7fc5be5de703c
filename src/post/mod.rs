//! Post-processing: mode identification, MAC, and outputs (JSON, CSV, VTU, UFF, plots).

pub mod colormap;
pub mod csv_frf;
pub mod field;
pub mod identify;
pub mod identify_wheel;
pub mod mac;
pub mod matrix_market;
pub mod output;
pub mod plot;
pub mod plot_campbell;
pub mod plot_study;
pub mod plot_study_frf;
pub mod table;
pub mod uff;
pub mod vtu;
