//! The configuration schema. Every field is SI and documented with its unit and source; the
//! embedded default (`default.toml`) is the paper's tyre.
//!
//! Sections whose keys are physical data of the tyre (`tyre`, `treadband`, `measured_modes`)
//! must be complete in a config file; sections of modelling choices have defaults.

use serde::{Deserialize, Serialize};

/// A whole model description.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Config {
    /// Tyre geometry and operating point.
    pub tyre: Tyre,
    /// Treadband ring (belt + tread) properties.
    pub treadband: Treadband,
    /// Sidewall spring-dashpot foundation.
    #[serde(default)]
    pub sidewall: Sidewall,
    /// Measured rigid-belt modes used for the parameterization (Table 4).
    pub measured_modes: MeasuredModes,
    /// Treadband mesh.
    #[serde(default)]
    pub mesh: Mesh,
    /// Static inflation before the dynamic analyses.
    #[serde(default)]
    pub prestress: Prestress,
    /// Air cavity (Section 3.4).
    #[serde(default)]
    pub cavity: Cavity,
    /// The steel wheel (optional: default = the paper's wheel, Table 1).
    #[serde(default)]
    pub wheel: super::wheel::Wheel,
    /// Which solver path the analyses take (the `--solver` flag; not a file key).
    #[serde(skip)]
    pub solver: SolverChoice,
    /// Refine every mode to an exact eigenpair of the u-p equations (the `--exact` flag; not a
    /// file key): `None` on the cyclic path only (cheap there), `Some(true)` on both paths.
    #[serde(skip)]
    pub exact_modes: Option<bool>,
}

/// The solver path of the modal analyses (`--solver`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum SolverChoice {
    /// Cyclic symmetry where the model is rotationally periodic, else the 3-D model.
    #[default]
    Auto,
    /// Cyclic symmetry: one circumferential harmonic at a time (error if not periodic).
    Cyclic,
    /// The whole 3-D model.
    #[serde(rename = "3d")]
    ThreeD,
}

impl SolverChoice {
    /// Parses a command-line name: `auto`, `cyclic` or `3d`.
    pub fn parse(s: &str) -> Option<Self> {
        match s {
            "auto" => Some(Self::Auto),
            "cyclic" => Some(Self::Cyclic),
            "3d" => Some(Self::ThreeD),
            _ => None,
        }
    }
}

/// `[tyre]`: geometry and operating point.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Tyre {
    /// Tyre outer radius R_out (m), Table 3.
    pub outer_radius: f64,
    /// Inflation pressure p (Pa, gauge), Section 3.5.
    pub inflation_pressure: f64,
    /// Sidewall height h_s (m), Eq. 28.
    pub sidewall_height: f64,
    /// Spin speed Omega (rad/s), Eq. A.4; the spinning model of `docs/rotation.md`.
    #[serde(default)]
    pub rotation_speed: f64,
    /// Rolling radius (m) that turns a road speed (`--speed-kmh`) into the spin speed,
    /// `Omega = V / r`; unset: `outer_radius` (the unloaded tyre, see
    /// `model::rotation::spin_of_speed`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub rolling_radius: Option<f64>,
    /// The weighed tyre's mass (kg), optional: the sidewall mass is then the tyre's less the
    /// treadband ring's `rho h b 2 pi R` (`analytical::sidewall_mass::treadband_mass`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub mass: Option<f64>,
}

impl Tyre {
    /// The rolling radius (m): `rolling_radius` if set, else `outer_radius`.
    pub fn effective_rolling_radius(&self) -> f64 {
        self.rolling_radius.unwrap_or(self.outer_radius)
    }
}

/// `[treadband]`: the ring's section and isotropic material (Table 3).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Treadband {
    /// Thickness h (m).
    pub thickness: f64,
    /// Width b (m).
    pub width: f64,
    /// Storage modulus E' (Pa).
    pub storage_modulus: f64,
    /// Hysteretic loss factor eta (-), Eq. 24.
    pub loss_factor: f64,
    /// Poisson's ratio nu (-).
    pub poisson_ratio: f64,
    /// Density rho (kg/m3).
    pub density: f64,
}

/// Where the sidewall foundation acts on the ring.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, Default)]
#[serde(rename_all = "lowercase")]
pub enum SidewallPlacement {
    /// Along the two edge node rows, each carrying half of the ring area's total (the paper).
    #[default]
    Edges,
    /// At every ring node by its tributary area (the analytical ring of Section 2).
    Distributed,
    /// Over the outermost element column on each side (the shoulder, where the carcass runs
    /// from the belt edge into the sidewall), by tributary area within that column, each side
    /// carrying half of the ring area's total: a sidewall joined to the belt over a finite width.
    Band,
}

/// Membrane formulation of the treadband's shell elements (`mesh.shell_formulation`); the wheel
/// keeps MITC4+ with EAS-4, to which it is calibrated (docs/wheel.md).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, Default)]
#[serde(rename_all = "kebab-case")]
pub enum ShellFormulation {
    /// MITC4+ assumed membrane strains with EAS-4 enhancement (Ko, Lee & Bathe 2017; Simo &
    /// Rifai 1990): free of membrane locking on the curved ring.
    #[default]
    #[serde(rename = "mitc4plus-eas")]
    Mitc4PlusEas,
    /// The original MITC4 (Dvorkin & Bathe 1984): displacement-based membrane strains.
    Mitc4,
}

/// `[sidewall]`: spring-dashpot constants per unit ring area. Absent values are derived from
/// `[measured_modes]` (Section 3.3).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Sidewall {
    /// Radial stiffness k_3 (N/m3).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub radial_stiffness: Option<f64>,
    /// Tangential stiffness k_theta (N/m3).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub tangential_stiffness: Option<f64>,
    /// Axial stiffness k_a (N/m3).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub axial_stiffness: Option<f64>,
    /// Radial viscous damping c_3 (N s/m3).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub radial_damping: Option<f64>,
    /// Tangential viscous damping c_theta (N s/m3).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub tangential_damping: Option<f64>,
    /// Axial viscous damping c_a (N s/m3).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub axial_damping: Option<f64>,
    /// Edge or distributed foundation.
    #[serde(default)]
    pub placement: SidewallPlacement,
    /// Derive k_3 from the exact Eq. 20 instead of Eq. 21.
    #[serde(default)]
    pub exact_translation_equation: bool,
    /// Mass of the tyre outside the treadband ring (kg): both sidewall walls and both beads.
    /// Absent: `tyre.mass` less the treadband ring's when the tyre's mass is given, else the
    /// construction estimate of `analytical::sidewall_mass` (2.68 kg for the paper's tyre; the
    /// paper does not give it, Section 3.3). See [`Config::sidewall_mass`](crate::config::Config::sidewall_mass).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub mass: Option<f64>,
    /// Mass of both beads (wire bundles + apexes, kg), part of `mass`, lumped on the rim's
    /// bead seats where the beads sit. Absent: the construction estimate's bead share of
    /// `mass` (0.77 of 2.68 kg for the paper's tyre).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub bead_mass: Option<f64>,
    /// Fraction (-) of the wall mass (`mass - bead_mass`) lumped on the ring edges; the rest
    /// goes to the bead seats. Absent: the kinetic-energy-consistent share of the wall on the
    /// Fig. 8 arc (Rayleigh's effective spring mass, about 0.35; `analytical::sidewall_mass`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub ring_mass_fraction: Option<f64>,
    /// The sidewall model: `"springs"` (the paper's spring-dashpots, Section 3.3) or
    /// `"membrane"` (inflated shells of revolution on the Fig. 8 arc, issue 12 item 3,
    /// [`crate::mesh::sidewall`]).
    #[serde(default)]
    pub model: SidewallModel,
    /// The membrane sidewall's wall (`sidewall.model = "membrane"`).
    #[serde(default)]
    pub membrane: MembraneSidewall,
}

/// Which sidewall model (`sidewall.model`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, Default)]
#[serde(rename_all = "lowercase")]
pub enum SidewallModel {
    /// Massless spring-dashpots on the ring edges (the paper's model, Section 3.3).
    #[default]
    Springs,
    /// Each sidewall a shell of revolution from the bead seat to the ring edge on the circular
    /// arc of Fig. 8, inflated, with its own distributed mass (`docs/sidewall.md`).
    Membrane,
}

/// `[sidewall.membrane]`: the wall of the membrane sidewall, an orthotropic cord-rubber lamina
/// (radial carcass cords along the meridian, rubber around the circumference). The defaults and
/// their sources are those of [`crate::analytical::sidewall_membrane`].
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct MembraneSidewall {
    /// Wall thickness t (m): the mass gauge of `analytical::sidewall_mass` (5 mm).
    #[serde(default = "default_membrane_thickness")]
    pub thickness: f64,
    /// Meridional (cord-direction) membrane modulus E_m (Pa), smeared over the thickness.
    #[serde(default = "default_membrane_meridional_modulus")]
    pub meridional_modulus: f64,
    /// Circumferential membrane modulus E_theta (Pa): the rubber across the cords.
    #[serde(default = "default_membrane_circumferential_modulus")]
    pub circumferential_modulus: f64,
    /// In-plane and transverse shear modulus G (Pa): the rubber.
    #[serde(default = "default_membrane_shear_modulus")]
    pub shear_modulus: f64,
    /// Bending modulus E_b (Pa): the bending stiffness is E_b t^3 / (12 (1 - nu^2)).
    #[serde(default = "default_membrane_bending_modulus")]
    pub bending_modulus: f64,
    /// Major Poisson's ratio nu_m-theta (-): circumferential contraction under meridional stress.
    #[serde(default = "default_membrane_poisson_ratio")]
    pub poisson_ratio: f64,
    /// Hysteretic loss factor of the wall (-), E* = E (1 + j eta).
    #[serde(default = "default_membrane_loss_factor")]
    pub loss_factor: f64,
}

fn default_membrane_thickness() -> f64 {
    crate::analytical::sidewall_membrane::THICKNESS
}
fn default_membrane_meridional_modulus() -> f64 {
    crate::analytical::sidewall_membrane::MERIDIONAL_MODULUS
}
fn default_membrane_circumferential_modulus() -> f64 {
    crate::analytical::sidewall_membrane::RUBBER_MODULUS
}
fn default_membrane_shear_modulus() -> f64 {
    crate::analytical::sidewall_membrane::RUBBER_SHEAR_MODULUS
}
fn default_membrane_bending_modulus() -> f64 {
    crate::analytical::sidewall_membrane::RUBBER_MODULUS
}
fn default_membrane_poisson_ratio() -> f64 {
    crate::analytical::sidewall_membrane::POISSON_RATIO
}
fn default_membrane_loss_factor() -> f64 {
    crate::analytical::sidewall_membrane::LOSS_FACTOR
}

impl Default for MembraneSidewall {
    fn default() -> Self {
        MembraneSidewall {
            thickness: default_membrane_thickness(),
            meridional_modulus: default_membrane_meridional_modulus(),
            circumferential_modulus: default_membrane_circumferential_modulus(),
            shear_modulus: default_membrane_shear_modulus(),
            bending_modulus: default_membrane_bending_modulus(),
            poisson_ratio: default_membrane_poisson_ratio(),
            loss_factor: default_membrane_loss_factor(),
        }
    }
}

impl Default for Sidewall {
    fn default() -> Self {
        Sidewall {
            radial_stiffness: None,
            tangential_stiffness: None,
            axial_stiffness: None,
            radial_damping: None,
            tangential_damping: None,
            axial_damping: None,
            placement: SidewallPlacement::Edges,
            exact_translation_equation: false,
            mass: None,
            bead_mass: None,
            ring_mass_fraction: None,
            model: SidewallModel::Springs,
            membrane: MembraneSidewall::default(),
        }
    }
}

/// `[measured_modes]`: damped natural frequencies (Hz) and damping ratios (-) of Table 4.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct MeasuredModes {
    /// Axial mode, damped natural frequency (Hz).
    pub axial_frequency: f64,
    /// Axial mode, damping ratio (-).
    pub axial_damping_ratio: f64,
    /// Torsion mode, damped natural frequency (Hz).
    pub torsion_frequency: f64,
    /// Torsion mode, damping ratio (-).
    pub torsion_damping_ratio: f64,
    /// (1,0) translation mode, damped natural frequency (Hz).
    pub translation_frequency: f64,
    /// (1,0) translation mode, damping ratio (-).
    pub translation_damping_ratio: f64,
}

/// Shell mass matrix.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, Default)]
#[serde(rename_all = "lowercase")]
pub enum MassMatrix {
    /// Row-sum lumped translational mass with nodal rotary inertia. On the 90-element ring its
    /// dispersion error is +x^2/6 - (shear) i.e. within 0.6 % of the analytical ring up to n = 8.
    #[default]
    Lumped,
    /// Consistent mass: +x^2/2 dispersion (x = pi n / N_circ), 1.9 % high at n = 8 on 90 x 12.
    Consistent,
}

/// `[mesh]`: treadband discretization.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Mesh {
    /// Elements around the circumference.
    pub circumferential_elements: usize,
    /// Elements across the width.
    pub axial_elements: usize,
    /// Shell mass matrix: `"lumped"` or `"consistent"`.
    #[serde(default)]
    pub mass_matrix: MassMatrix,
    /// Treadband shell membrane formulation: `"mitc4plus-eas"` (default) or `"mitc4"`.
    #[serde(default)]
    pub shell_formulation: ShellFormulation,
    /// Elements across each membrane sidewall's arc, bead to ring edge
    /// (`sidewall.model = "membrane"`); around the circumference it takes the ring's division.
    /// Default 8: on the default tyre (ring-only, cyclic path) the axial, torsion and (1,0)
    /// modes converge as O(h^2.3-2.7) and lie within 0.21 % of the extrapolated limit at 8
    /// elements, the (2,2) cross-sectional mode within 0.8 % (at 6: 0.4 % and 1.5 %); test
    /// `sidewall_membrane_convergence`, `docs/sidewall.md`.
    #[serde(default = "default_sidewall_elements")]
    pub sidewall_elements: usize,
}

fn default_sidewall_elements() -> usize {
    8
}

impl Default for Mesh {
    fn default() -> Self {
        Mesh {
            circumferential_elements: 90,
            axial_elements: 12,
            mass_matrix: MassMatrix::Lumped,
            shell_formulation: ShellFormulation::Mitc4PlusEas,
            sidewall_elements: default_sidewall_elements(),
        }
    }
}

/// Surface the inflation pressure acts on.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, Default)]
#[serde(rename_all = "lowercase")]
pub enum PressureSurface {
    /// The ring's inner surface, radius R - h/2 (Section 3.5).
    #[default]
    Inner,
    /// The mid-surface, radius R (Section 2).
    Mid,
}

/// `[prestress]`: static inflation.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Prestress {
    /// Inflate before the dynamic analyses.
    #[serde(default = "yes")]
    pub enabled: bool,
    /// Axial edge tension N_yy (N/m); absent = p h_s / 2 (Eq. 28).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub axial_edge_tension: Option<f64>,
    /// Geometrically nonlinear Newton solve (true) or linearized prestate (false).
    #[serde(default = "yes")]
    pub nonlinear: bool,
    /// Pressure on the inner surface or the mid-surface.
    #[serde(default)]
    pub pressure_surface: PressureSurface,
    /// Load steps of the nonlinear solve.
    #[serde(default = "default_load_steps")]
    pub load_steps: usize,
}

fn yes() -> bool {
    true
}

fn default_load_steps() -> usize {
    2
}

impl Default for Prestress {
    fn default() -> Self {
        Prestress {
            enabled: true,
            axial_edge_tension: None,
            nonlinear: true,
            pressure_surface: PressureSurface::Inner,
            load_steps: default_load_steps(),
        }
    }
}

/// `[cavity]`: the air cavity (Section 3.4 of the paper). The whole section and each key are
/// optional; the defaults are the paper's gas and a 90-element cavity mesh.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct Cavity {
    /// Bulk modulus of the inflation gas K (Pa); 450 kPa = air at 20 C and 2.2e5 Pa gauge
    /// (Section 3.4).
    pub bulk_modulus: f64,
    /// Density of the inflation gas rho (kg/m3); 3.818 kg/m3 (Section 3.4).
    pub density: f64,
    /// Acoustic loss factor (-), K* = K (1 + j eta); the paper uses none (about 1/100 of the
    /// tread's, Section 3.4).
    pub loss_factor: f64,
    /// Acoustic bricks around the circumference (Section 3.4: 90).
    pub circumferential_elements: usize,
    /// Cells across the cross-section, bead to bead.
    pub axial_elements: usize,
    /// Cells from the rim to the treadband.
    pub radial_elements: usize,
    /// Tyre section width W (m): the circular sidewalls bulge axially out to |y| = W/2
    /// (Fig. 8); 0.205 m for a 205/55R16.
    pub section_width: f64,
    /// Rim outer profile as `[y, r]` points (m), y increasing from bead to bead; absent = a
    /// simplified 6.5Jx16 steel rim (`mesh::cavity::RimProfile::steel_6_5jx16`).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub rim_profile: Option<Vec<[f64; 2]>>,
}

impl Default for Cavity {
    fn default() -> Self {
        Cavity {
            bulk_modulus: 450e3,
            density: 3.818,
            loss_factor: 0.0,
            circumferential_elements: 90,
            axial_elements: 12,
            radial_elements: 6,
            section_width: 0.205,
            rim_profile: None,
        }
    }
}
