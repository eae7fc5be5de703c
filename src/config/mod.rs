//! Configuration: TOML schema, the embedded 205/55R16 default, `--set` overrides, validation.
//!
//! A config is read in three layers: the file given with `--config` (or the embedded default
//! when there is none), then each `--set section.key=value` in order, then validation. The
//! result is a [`Config`] whose every value is finite and physically admissible; errors name the
//! field, the value and what is allowed ([`ConfigError`]).

pub mod plausibility;
mod schema;
mod source;
mod validate;
mod wheel;

use std::path::Path;

pub use schema::*;
pub use validate::ConfigError;
pub use wheel::{Wheel, WheelDisk, WheelImport, WheelMesh, WheelRim};

use crate::analytical::parameterization::{self, SidewallParameters};
use crate::analytical::sidewall_mass::{self, SidewallArc, SidewallMassEstimate};

/// The mass outside the treadband ring as the model lumps it ([`Config::sidewall_mass`]).
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct SidewallMass {
    /// Both sidewall walls (kg).
    pub wall: f64,
    /// Both beads (kg), on the rim.
    pub beads: f64,
    /// Fraction of the wall on the ring edges (-).
    pub ring_fraction: f64,
    /// Where the total comes from: `"sidewall.mass"`, `"tyre.mass"` or `"construction estimate"`.
    pub source: &'static str,
}

impl SidewallMass {
    /// Everything outside the treadband ring (kg).
    pub fn total(&self) -> f64 {
        self.wall + self.beads
    }

    /// Lumped on the two ring edges (kg): the wall's ring share.
    pub fn on_ring(&self) -> f64 {
        self.ring_fraction * self.wall
    }

    /// Lumped on the two bead seats of the rim (kg): the beads and the rest of the wall.
    pub fn on_rim(&self) -> f64 {
        self.total() - self.on_ring()
    }
}

/// The paper's tyre, commented, as `tyrering init` writes it.
pub const DEFAULT_TOML: &str = include_str!("default.toml");

impl Config {
    /// The embedded default: the paper's 205/55R16 at 2.2e5 Pa (Tables 1, 3, 4; Section 3.5).
    pub fn paper_default() -> Config {
        Self::from_toml_str(DEFAULT_TOML, "<embedded default>", &[])
            .expect("the embedded default configuration is valid")
    }

    /// Reads `path` (or the embedded default when `None`), applies the overrides
    /// (`section.key=value` strings) and validates.
    pub fn load(path: Option<&Path>, overrides: &[String]) -> Result<Config, ConfigError> {
        match path {
            None => Self::from_toml_str(DEFAULT_TOML, "<embedded default>", overrides),
            Some(p) => {
                let text = std::fs::read_to_string(p).map_err(|e| ConfigError::Read {
                    path: p.display().to_string(),
                    message: e.to_string(),
                })?;
                Self::from_toml_str(&text, &p.display().to_string(), overrides)
            }
        }
    }

    /// Parses TOML text (named `source` in errors), applies overrides, validates.
    pub fn from_toml_str(
        text: &str,
        source: &str,
        overrides: &[String],
    ) -> Result<Config, ConfigError> {
        let mut table: toml::Table = text
            .parse()
            .map_err(|e: toml::de::Error| source::syntax_error(text, source, &e))?;
        for o in overrides {
            validate::apply_override(&mut table, o)?;
        }
        let checked = validate::deserialize(table).and_then(|config: Config| {
            config.validate()?;
            Ok(config)
        });
        checked.map_err(|e| Self::place_in_file(e, text, source, overrides))
    }

    /// Adds the line and column of the key an error is about when the file (not a `--set`
    /// override, not a default) holds it: of the key for an unknown key, of the value otherwise.
    fn place_in_file(
        e: ConfigError,
        text: &str,
        source: &str,
        overrides: &[String],
    ) -> ConfigError {
        let Some(field) = e.field().map(str::to_string) else {
            return e;
        };
        let overridden = overrides.iter().any(|o| {
            let key = o.split_once('=').map_or(o.as_str(), |(k, _)| k).trim();
            field == key
                || field.starts_with(&format!("{key}."))
                || field.starts_with(&format!("{key}["))
        });
        if overridden || source.starts_with('<') {
            return e;
        }
        let on_value = !matches!(e, ConfigError::UnknownKey { .. });
        match source::locate(text, &field, on_value) {
            Some((line, column)) => ConfigError::InFile {
                file: source.to_string(),
                line,
                column,
                error: Box::new(e),
            },
            None => e,
        }
    }

    /// Checks every value (finite, positive, in range, consistent). Called by the loaders;
    /// call it again after changing fields in code.
    pub fn validate(&self) -> Result<(), ConfigError> {
        validate::validate(self)
    }

    /// Values far outside the range of a car or truck tyre (warnings, not errors; see
    /// [`plausibility`]). Empty for the paper's tyre.
    pub fn plausibility_warnings(&self) -> Vec<plausibility::Warning> {
        plausibility::check(self)
    }

    /// The config as TOML (without comments), readable again by [`Config::load`].
    pub fn to_toml_string(&self) -> String {
        toml::to_string(self).expect("a config always serializes")
    }

    /// Mid-surface radius of the ring R = R_out - h/2 (m), Section 3.2.
    pub fn mid_surface_radius(&self) -> f64 {
        self.tyre.outer_radius - 0.5 * self.treadband.thickness
    }

    /// Ring mass per unit area rho h (kg/m2), the mass of the SDOF models of Eqs. 19-22.
    pub fn ring_mass_per_area(&self) -> f64 {
        self.treadband.density * self.treadband.thickness
    }

    /// Axial edge tension N_yy (N/m): the configured value or p h_s / 2 (Eq. 28).
    pub fn axial_edge_tension(&self) -> f64 {
        self.prestress.axial_edge_tension.unwrap_or_else(|| {
            crate::analytical::ring::axial_edge_tension(
                self.tyre.inflation_pressure,
                self.tyre.sidewall_height,
            )
        })
    }

    /// Mass of the treadband ring `rho h b 2 pi R` (kg), Table 3.
    pub fn treadband_mass(&self) -> f64 {
        sidewall_mass::treadband_mass(
            self.treadband.density,
            self.treadband.thickness,
            self.treadband.width,
            self.mid_surface_radius(),
        )
    }

    /// The cavity's cross-section as configured (Section 3.4): the treadband's inner surface
    /// `R_out - h` over its width, `cavity.rim_profile` (or the simplified 6.5Jx16 rim),
    /// circular sidewalls to `cavity.section_width`.
    pub fn cavity_cross_section(&self) -> crate::geometry::cavity_section::CavityCrossSection {
        crate::geometry::cavity_section::CavityCrossSection::of_tyre(
            self.tyre.outer_radius - self.treadband.thickness,
            self.treadband.width,
            self.cavity.rim_profile.clone(),
            self.cavity.section_width,
        )
    }

    /// The two sidewall arcs of Fig. 8 (left, right), from the cavity cross-section: bead heel
    /// (the rim profile's end points) to the treadband edge `(b/2, R_out - h)`, bulging to
    /// `cavity.section_width / 2`. `None` when the geometry has no such arc (the cavity
    /// validation rejects it).
    pub fn sidewall_arcs(&self) -> Option<[SidewallArc; 2]> {
        let section = self.cavity_cross_section();
        let pts = &section.rim.points;
        let (first, last) = (*pts.first()?, *pts.last()?);
        let ring_r = section.tread_inner_radius;
        let half_b = 0.5 * section.tread_width;
        let half_w = 0.5 * self.cavity.section_width;
        Some([
            SidewallArc::through(first, [half_b, ring_r], half_w)?,
            SidewallArc::through(last, [half_b, ring_r], half_w)?,
        ])
    }

    /// The construction estimate of the mass outside the treadband
    /// ([`sidewall_mass::estimate`]); `None` when the geometry has no sidewall arc.
    pub fn sidewall_mass_estimate(&self) -> Option<SidewallMassEstimate> {
        let arcs = self.sidewall_arcs()?;
        let section = self.cavity_cross_section();
        let pts = &section.rim.points;
        let bead_radius = 0.5 * (pts.first()?[1] + pts.last()?[1]);
        Some(sidewall_mass::estimate(arcs, bead_radius))
    }

    /// The mass outside the treadband ring (kg) and where it comes from: `sidewall.mass`, else
    /// `tyre.mass` less the treadband's, else the construction estimate.
    pub fn sidewall_mass_total(&self) -> (f64, &'static str) {
        match (self.sidewall.mass, self.tyre.mass) {
            (Some(m), _) => (m, "sidewall.mass"),
            (None, Some(t)) => ((t - self.treadband_mass()).max(0.0), "tyre.mass"),
            (None, None) => (
                self.sidewall_mass_estimate().map_or(0.0, |e| e.total()),
                "construction estimate",
            ),
        }
    }

    /// The mass outside the treadband ring and its split (Section 3.3, `analytical::sidewall_mass`):
    /// - total: `sidewall.mass`, else `tyre.mass` less the treadband's, else the construction
    ///   estimate (walls + beads);
    /// - beads: `sidewall.bead_mass`, else the estimate's bead fraction of the total;
    /// - wall on the ring edges: `sidewall.ring_mass_fraction`, else the kinetic-energy-consistent
    ///   share of the Fig. 8 arc.
    ///
    /// For a validated config.
    pub fn sidewall_mass(&self) -> SidewallMass {
        let est = self.sidewall_mass_estimate();
        let s = &self.sidewall;
        let (total, source) = self.sidewall_mass_total();
        let beads = s.bead_mass.unwrap_or_else(|| match est {
            Some(e) if e.total() > 0.0 => total * e.beads() / e.total(),
            _ => 0.0,
        });
        SidewallMass {
            wall: (total - beads).max(0.0),
            beads,
            ring_fraction: s
                .ring_mass_fraction
                .unwrap_or_else(|| est.map_or(1.0 / 3.0, |e| e.ring_share)),
            source,
        }
    }

    /// Sidewall stiffness and damping: the configured values, the rest derived from the
    /// measured modes (Eqs. 19, 21 or 20, 22, 25).
    pub fn sidewall_parameters(&self) -> Result<SidewallParameters, ConfigError> {
        let derived = parameterization::from_config(self)?;
        let s = &self.sidewall;
        Ok(SidewallParameters {
            radial_stiffness: s.radial_stiffness.unwrap_or(derived.radial_stiffness),
            tangential_stiffness: s
                .tangential_stiffness
                .unwrap_or(derived.tangential_stiffness),
            axial_stiffness: s.axial_stiffness.unwrap_or(derived.axial_stiffness),
            radial_damping: s.radial_damping.unwrap_or(derived.radial_damping),
            tangential_damping: s.tangential_damping.unwrap_or(derived.tangential_damping),
            axial_damping: s.axial_damping.unwrap_or(derived.axial_damping),
        })
    }
}

impl Default for Config {
    fn default() -> Self {
        Self::paper_default()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn embedded_default_is_the_paper_tyre() {
        let c = Config::paper_default();
        assert_eq!(c.tyre.outer_radius, 0.316);
        assert_eq!(c.tyre.inflation_pressure, 2.2e5);
        assert_eq!(c.treadband.thickness, 0.0141);
        assert_eq!(c.mesh.circumferential_elements, 90);
        assert!((c.axial_edge_tension() - 8250.0).abs() < 1e-9);
        assert!((c.mid_surface_radius() - 0.30895).abs() < 1e-12);
    }

    #[test]
    fn serialized_config_reads_back_identically() {
        let mut c = Config::paper_default();
        c.sidewall.radial_stiffness = Some(9.1e6);
        let text = c.to_toml_string();
        let back = Config::from_toml_str(&text, "roundtrip", &[]).unwrap();
        assert_eq!(c, back);
    }

    #[test]
    fn syntax_errors_give_line_column_and_key() {
        let text = DEFAULT_TOML.replacen(
            "outer_radius = 0.316",
            "outer_radius = 0.316\nouter_radius = 0.32",
            1,
        );
        let line = text
            .lines()
            .position(|l| l.starts_with("outer_radius = 0.32"))
            .unwrap()
            + 1;
        let e = Config::from_toml_str(&text, "d.toml", &[]).unwrap_err();
        match &e {
            ConfigError::Syntax {
                file,
                line: l,
                column,
                key,
                message,
            } => {
                assert_eq!(file, "d.toml");
                assert_eq!(*l, Some(line));
                assert_eq!(*column, Some(1));
                assert_eq!(key.as_deref(), Some("tyre.outer_radius"));
                assert!(message.contains("duplicate key"), "{message}");
            }
            other => panic!("{other:?}"),
        }
        let shown = e.to_string();
        assert!(
            shown.contains(&format!("line {line}, column 1, key `tyre.outer_radius`")),
            "{shown}"
        );

        let e =
            Config::from_toml_str("[tyre]\nouter_radius = 0.3 0.4\n", "s.toml", &[]).unwrap_err();
        assert!(
            e.to_string().contains(
                "line 2, column 16, key `tyre.outer_radius`: string values must be quoted"
            ),
            "{e}"
        );
    }

    #[test]
    fn schema_errors_from_the_file_name_its_line() {
        let text = DEFAULT_TOML.replacen("loss_factor = 0.15", "los_factor = 0.15", 1);
        let line = text
            .lines()
            .position(|l| l.starts_with("los_factor"))
            .unwrap()
            + 1;
        let e = Config::from_toml_str(&text, "u.toml", &[]).unwrap_err();
        assert!(
            matches!(e.kind(), ConfigError::UnknownKey { field, allowed }
                if field == "treadband.los_factor" && allowed.contains("loss_factor")),
            "{e:?}"
        );
        assert!(
            e.to_string()
                .ends_with(&format!("(`u.toml` line {line}, column 1)")),
            "{e}"
        );
        let text = DEFAULT_TOML.replacen("outer_radius = 0.316", "outer_radius = -0.316", 1);
        let e = Config::from_toml_str(&text, "r.toml", &[]).unwrap_err();
        assert!(matches!(e.kind(), ConfigError::OutOfRange { .. }), "{e:?}");
        assert!(e.to_string().contains("column 16)"), "{e}");
        // the same value from --set is not placed in the file
        let e = Config::from_toml_str(DEFAULT_TOML, "x.toml", &["tyre.outer_radius=-1".into()])
            .unwrap_err();
        assert!(matches!(e, ConfigError::OutOfRange { .. }), "{e:?}");
    }

    #[test]
    fn overrides_change_fields() {
        let c = Config::load(
            None,
            &[
                "treadband.loss_factor=0.1".into(),
                "mesh.circumferential_elements=45".into(),
                "sidewall.placement=distributed".into(),
                "prestress.pressure_surface=\"mid\"".into(),
            ],
        )
        .unwrap();
        assert_eq!(c.treadband.loss_factor, 0.1);
        assert_eq!(c.mesh.circumferential_elements, 45);
        assert_eq!(c.sidewall.placement, SidewallPlacement::Distributed);
        assert_eq!(c.prestress.pressure_surface, PressureSurface::Mid);
    }
}
