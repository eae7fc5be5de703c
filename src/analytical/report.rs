//! The `ring` and `params` analyses of a config: the analytical ring's frequencies for every
//! order (Section 2) and the sidewall parameterization (Section 3.3), as serializable reports
//! with tables for the terminal and CSV.

use serde::Serialize;

use super::parameterization::{self, ParameterizationInput, SidewallParameters};
use super::ring::{PretensionModel, RingModel};
use crate::config::{Config, ConfigError};
use crate::post::table::Table;

const HZ: f64 = 1.0 / std::f64::consts::TAU;

/// One circumferential order of the analytical ring.
#[derive(Debug, Clone, Serialize)]
pub struct OrderRow {
    /// Circumferential wavenumber n.
    pub n: u32,
    /// Radial-dominant natural frequency (Hz), Eq. 16 or 17 (the root with the larger |A/B|).
    pub radial_hz: f64,
    /// Tangential-dominant natural frequency (Hz).
    pub tangential_hz: f64,
    /// |A_n/B_n| of the radial-dominant root, Eq. 18 (`null` when B_n = 0, the breathing mode).
    pub amplitude_ratio: Option<f64>,
    /// |A_n/B_n| of the tangential-dominant root.
    pub tangential_amplitude_ratio: Option<f64>,
}

/// `tyrering ring`: the analytical ring of Section 2 for a config.
#[derive(Debug, Clone, Serialize)]
pub struct RingReport {
    /// Orders n = 0..=n_max.
    pub orders: Vec<OrderRow>,
    /// Torsion mode (Hz), Eq. 19 (with the Eq. 1 pretension correction when N != pR).
    pub torsion_hz: f64,
    /// Axial mode (Hz), Eq. 22.
    pub axial_hz: f64,
    /// (1,0) mode (Hz), exact Eq. 20.
    pub translation_hz: f64,
    /// (1,0) mode (Hz), rigid-ring Eq. 21.
    pub translation_approx_hz: f64,
    /// Breathing mode omega_{0,2} (Hz).
    pub breathing_hz: f64,
    /// Pretension of Eq. A.4 (Eq. 5 when not rotating), N/m.
    pub pretension_n_per_m: f64,
    /// The membrane approximation p R (+ rho R^2 h Omega^2), N/m.
    pub pretension_membrane_n_per_m: f64,
    /// Which pretension entered the frequencies.
    pub pretension_model: PretensionModel,
    /// The ring the frequencies belong to.
    pub ring: RingModel,
}

/// Builds the analytical ring of a config (sidewall constants as configured or derived).
pub fn ring_model(c: &Config, model: PretensionModel) -> Result<RingModel, ConfigError> {
    let s = c.sidewall_parameters()?;
    Ok(RingModel::new(
        c.mid_surface_radius(),
        c.treadband.thickness,
        c.treadband.storage_modulus,
        c.treadband.density,
        c.tyre.inflation_pressure,
        s.radial_stiffness,
        s.tangential_stiffness,
        s.axial_stiffness,
        model,
        c.tyre.rotation_speed,
    ))
}

/// The `ring` analysis: orders 0..=n_max.
pub fn ring_report(
    c: &Config,
    n_max: u32,
    model: PretensionModel,
) -> Result<RingReport, ConfigError> {
    let ring = ring_model(c, model)?;
    let exact = ring_model(c, PretensionModel::Equilibrium)?.pretension;
    let membrane = ring_model(c, PretensionModel::Membrane)?.pretension;
    let finite = |x: f64| if x.is_finite() { Some(x) } else { None };
    let orders = (0..=n_max)
        .map(|n| {
            let o = ring.order(n);
            let (radial_hz, tangential_hz) = o.radial_tangential_hz();
            let (ra, ta) = if o.lower_is_radial() {
                (o.lower_amplitude_ratio, o.upper_amplitude_ratio)
            } else {
                (o.upper_amplitude_ratio, o.lower_amplitude_ratio)
            };
            OrderRow {
                n,
                radial_hz,
                tangential_hz,
                amplitude_ratio: finite(ra),
                tangential_amplitude_ratio: finite(ta),
            }
        })
        .collect();
    Ok(RingReport {
        orders,
        torsion_hz: ring.torsion_rad_s() * HZ,
        axial_hz: ring.axial_rad_s() * HZ,
        translation_hz: ring.translation_rad_s() * HZ,
        translation_approx_hz: ring.translation_approx_rad_s() * HZ,
        breathing_hz: ring.breathing_rad_s() * HZ,
        pretension_n_per_m: exact,
        pretension_membrane_n_per_m: membrane,
        pretension_model: model,
        ring,
    })
}

impl RingReport {
    /// The orders as a table.
    pub fn table(&self) -> Table {
        let mut t = Table::new(["n", "radial_hz", "tangential_hz", "amplitude_ratio"]);
        for o in &self.orders {
            t.push([
                o.n.to_string(),
                format!("{:.3}", o.radial_hz),
                format!("{:.3}", o.tangential_hz),
                o.amplitude_ratio
                    .map(|r| format!("{r:.4}"))
                    .unwrap_or_else(|| "inf".into()),
            ]);
        }
        t
    }

    /// Text for the terminal: the rigid-ring modes, the pretension and the order table.
    pub fn to_text(&self) -> String {
        format!(
            "analytical ring (Section 2): R = {:.5} m, pretension model {:?}\n\
             pretension N = {:.1} N/m (Eq. A.4), p R = {:.1} N/m\n\
             axial {:.3} Hz (Eq. 22)   torsion {:.3} Hz (Eq. 19)   (1,0) {:.3} Hz (Eq. 20), {:.3} Hz (Eq. 21)   breathing {:.3} Hz\n\n{}",
            self.ring.radius,
            self.pretension_model,
            self.pretension_n_per_m,
            self.pretension_membrane_n_per_m,
            self.axial_hz,
            self.torsion_hz,
            self.translation_hz,
            self.translation_approx_hz,
            self.breathing_hz,
            self.table().to_text()
        )
    }
}

/// `tyrering params`: the sidewall constants and the inputs they came from.
#[derive(Debug, Clone, Serialize)]
pub struct ParamsReport {
    /// k_3 (N/m3).
    pub radial_stiffness: f64,
    /// k_theta (N/m3).
    pub tangential_stiffness: f64,
    /// k_a (N/m3).
    pub axial_stiffness: f64,
    /// c_3 (N s/m3).
    pub radial_damping: f64,
    /// c_theta (N s/m3).
    pub tangential_damping: f64,
    /// c_a (N s/m3).
    pub axial_damping: f64,
    /// The inputs, echoed.
    pub inputs: ParameterizationInput,
    /// k_3 from the other equation (Eq. 20 when Eq. 21 was used and vice versa), N/m3.
    pub radial_stiffness_other_equation: f64,
    /// The mass outside the treadband as the model lumps it.
    pub sidewall_mass: crate::config::SidewallMass,
    /// The construction estimate it defaults to (`analytical::sidewall_mass`).
    pub sidewall_mass_estimate: Option<super::sidewall_mass::SidewallMassEstimate>,
    /// The treadband ring's mass rho h b 2 pi R (kg).
    pub treadband_mass: f64,
}

impl ParamsReport {
    /// The sidewall mass paragraph of `tyrering params`: the estimate's breakdown and the split.
    pub fn mass_text(&self) -> String {
        let m = &self.sidewall_mass;
        let mut t = String::new();
        if let Some(e) = &self.sidewall_mass_estimate {
            t.push_str(&format!(
                "construction estimate (analytical::sidewall_mass, docs/sidewall.md): walls {:.3} kg (Fig. 8 arc R_s {:.1} mm, theta_s {:.1} deg, length {:.1} mm), bead wire {:.3} kg, apex {:.3} kg: {:.3} kg
",
                e.wall,
                1e3 * e.arc_radius,
                e.arc_angle_deg,
                1e3 * e.arc_length,
                e.bead_wire,
                e.apex,
                e.total()
            ));
        }
        t.push_str(&format!(
            "sidewall mass {:.3} kg (from {}; treadband ring {:.3} kg, tyre {:.3} kg): walls {:.3} + beads {:.3} kg; on the ring edges {:.3} kg ({:.3} of the walls), on the bead seats {:.3} kg
",
            m.total(),
            m.source,
            self.treadband_mass,
            self.treadband_mass + m.total(),
            m.wall,
            m.beads,
            m.on_ring(),
            m.ring_fraction,
            m.on_rim()
        ));
        t
    }
}

/// The `params` analysis. `exact` selects Eq. 20 for k_3 (overriding the config's choice).
pub fn params_report(c: &Config, exact: bool) -> Result<ParamsReport, ConfigError> {
    let mut input = parameterization::input_from_config(c);
    if exact {
        input.equation = parameterization::TranslationEquation::Exact;
    }
    let mut other = input;
    other.equation = match input.equation {
        parameterization::TranslationEquation::Exact => {
            parameterization::TranslationEquation::RigidRing
        }
        parameterization::TranslationEquation::RigidRing => {
            parameterization::TranslationEquation::Exact
        }
    };
    let mut cfg = c.clone();
    cfg.sidewall.exact_translation_equation =
        input.equation == parameterization::TranslationEquation::Exact;
    let p: SidewallParameters = parameterization::from_config(&cfg)?;
    let other_k3 = parameterization::parameterize(&other)
        .map(|o| o.radial_stiffness)
        .unwrap_or(f64::NAN);
    Ok(ParamsReport {
        radial_stiffness: p.radial_stiffness,
        tangential_stiffness: p.tangential_stiffness,
        axial_stiffness: p.axial_stiffness,
        radial_damping: p.radial_damping,
        tangential_damping: p.tangential_damping,
        axial_damping: p.axial_damping,
        inputs: input,
        radial_stiffness_other_equation: other_k3,
        sidewall_mass: c.sidewall_mass(),
        sidewall_mass_estimate: c.sidewall_mass_estimate(),
        treadband_mass: c.treadband_mass(),
    })
}

impl ParamsReport {
    /// The six constants as a table (symbol, value, unit, source).
    pub fn table(&self) -> Table {
        let mut t = Table::new(["parameter", "symbol", "value", "unit", "from"]);
        let eq3 = match self.inputs.equation {
            parameterization::TranslationEquation::Exact => "(1,0) mode, Eq. 20 + 25",
            parameterization::TranslationEquation::RigidRing => "(1,0) mode, Eq. 21 + 25",
        };
        for (name, sym, v, unit, from) in [
            (
                "radial_stiffness",
                "k_3",
                self.radial_stiffness,
                "N/m3",
                eq3,
            ),
            (
                "tangential_stiffness",
                "k_theta",
                self.tangential_stiffness,
                "N/m3",
                "torsion mode, Eq. 19 + 25",
            ),
            (
                "axial_stiffness",
                "k_a",
                self.axial_stiffness,
                "N/m3",
                "axial mode, Eq. 22 + 25",
            ),
            ("radial_damping", "c_3", self.radial_damping, "N s/m3", eq3),
            (
                "tangential_damping",
                "c_theta",
                self.tangential_damping,
                "N s/m3",
                "torsion mode, Eq. 25",
            ),
            (
                "axial_damping",
                "c_a",
                self.axial_damping,
                "N s/m3",
                "axial mode, Eq. 25",
            ),
        ] {
            t.push([
                name.to_string(),
                sym.to_string(),
                format!("{v:.5e}"),
                unit.to_string(),
                from.to_string(),
            ]);
        }
        t
    }
}
