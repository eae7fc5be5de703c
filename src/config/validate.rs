//! Parsing, overrides and validation of a config, with errors that name the field, the value
//! and what is allowed.

use super::schema::Config;

/// Everything that can be wrong with a configuration. Every variant names the offending field
/// (as `section.key`) and says what would be accepted.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum ConfigError {
    /// The config file cannot be read.
    #[error("cannot read config file `{path}`: {message}")]
    Read {
        /// File path.
        path: String,
        /// OS error.
        message: String,
    },
    /// The file is not valid TOML: where (line, column, the key of the statement there) and
    /// the parser's message.
    #[error("`{file}` is not valid TOML{}: {message}", syntax_place(*.line, *.column, .key.as_deref()))]
    Syntax {
        /// File name.
        file: String,
        /// Line of the error (1-based), when the parser gives a place.
        line: Option<usize>,
        /// Column of the error (1-based, in characters).
        column: Option<usize>,
        /// Full dotted key of the statement at that line (`section.key`, or a table header).
        key: Option<String>,
        /// Parser message.
        message: String,
    },
    /// An error about a key that the config file contains (unknown key, wrong type, bad value
    /// of a choice): the error with the key's place in the file.
    #[error("{error} (`{file}` line {line}, column {column})")]
    InFile {
        /// File name.
        file: String,
        /// Line of the key (1-based).
        line: usize,
        /// Column of the key (1-based, in characters).
        column: usize,
        /// The error.
        error: Box<ConfigError>,
    },
    /// A `--set` argument is not of the form `section.key=value`.
    #[error("--set `{argument}`: {message}; write it as section.key=value, e.g. --set treadband.loss_factor=0.12")]
    BadOverride {
        /// The argument.
        argument: String,
        /// What is wrong.
        message: String,
    },
    /// A key the schema does not know.
    #[error("unknown key `{field}`; allowed here: {allowed}")]
    UnknownKey {
        /// Full key.
        field: String,
        /// Allowed keys of that section.
        allowed: String,
    },
    /// A required key is missing.
    #[error("missing key `{field}`: it is required (see `tyrering init` for a complete file)")]
    Missing {
        /// Full key.
        field: String,
    },
    /// A value of the wrong type or an unknown choice.
    #[error("`{field}`: {message}")]
    WrongType {
        /// Full key.
        field: String,
        /// What was found and expected.
        message: String,
    },
    /// NaN or infinite.
    #[error("`{field}` = {value} is not a finite number; give a finite value in {unit}")]
    NotFinite {
        /// Full key.
        field: String,
        /// The value.
        value: f64,
        /// Its unit.
        unit: &'static str,
    },
    /// A value outside its admissible range.
    #[error("`{field}` = {value} is out of range: it must be {allowed}")]
    OutOfRange {
        /// Full key.
        field: String,
        /// The value.
        value: f64,
        /// The admissible range, in words.
        allowed: String,
    },
    /// Treadband thickness not smaller than the outer radius.
    #[error("`treadband.thickness` = {thickness} m is not smaller than `tyre.outer_radius` = {outer_radius} m: the ring would have no inner surface; the thickness must be well below the radius")]
    ThicknessNotSmallerThanRadius {
        /// h (m).
        thickness: f64,
        /// R_out (m).
        outer_radius: f64,
    },
    /// Measured frequencies that make a derived sidewall stiffness non-positive.
    #[error(
        "`{field}` = {value} Hz gives a non-positive {stiffness} ({derived:.4e} N/m3): {hint}"
    )]
    NegativeStiffness {
        /// The measured-mode field to change.
        field: String,
        /// Its value (Hz).
        value: f64,
        /// Which stiffness.
        stiffness: &'static str,
        /// The derived value.
        derived: f64,
        /// What to do.
        hint: String,
    },
}

/// `: line L, column C, key `K`` (what is known of it) for [`ConfigError::Syntax`].
fn syntax_place(line: Option<usize>, column: Option<usize>, key: Option<&str>) -> String {
    let mut parts = Vec::new();
    if let Some(l) = line {
        parts.push(format!("line {l}"));
    }
    if let Some(c) = column {
        parts.push(format!("column {c}"));
    }
    if let Some(k) = key {
        parts.push(format!("key `{k}`"));
    }
    if parts.is_empty() {
        String::new()
    } else {
        format!(" at {}", parts.join(", "))
    }
}

impl ConfigError {
    /// The error itself, without the place in the file that [`ConfigError::InFile`] adds.
    pub fn kind(&self) -> &ConfigError {
        match self {
            ConfigError::InFile { error, .. } => error.kind(),
            e => e,
        }
    }

    /// The key the error is about (`section.key`), when it names one.
    pub fn field(&self) -> Option<&str> {
        match self.kind() {
            ConfigError::UnknownKey { field, .. }
            | ConfigError::Missing { field }
            | ConfigError::WrongType { field, .. }
            | ConfigError::NotFinite { field, .. }
            | ConfigError::OutOfRange { field, .. }
            | ConfigError::NegativeStiffness { field, .. } => Some(field),
            ConfigError::Syntax { key, .. } => key.as_deref(),
            _ => None,
        }
    }
}

/// Applies one `section.key=value` override to the parsed table. The value is read as a TOML
/// value (`0.12`, `true`, `"mid"`); a bare word that is not TOML is taken as a string.
pub(super) fn apply_override(table: &mut toml::Table, arg: &str) -> Result<(), ConfigError> {
    let bad = |message: &str| ConfigError::BadOverride {
        argument: arg.to_string(),
        message: message.to_string(),
    };
    let (path, value) = arg.split_once('=').ok_or_else(|| bad("no `=`"))?;
    let path = path.trim();
    let value = value.trim();
    let keys: Vec<&str> = path.split('.').collect();
    if keys.len() < 2 || keys.iter().any(|k| k.is_empty()) {
        return Err(bad("the key must be section.key"));
    }
    if value.is_empty() {
        return Err(bad("the value is empty"));
    }
    let parsed: toml::Value = match format!("v = {value}").parse::<toml::Table>() {
        Ok(mut t) => t.remove("v").expect("parsed key"),
        Err(_) => toml::Value::String(value.to_string()),
    };
    let mut cur = table;
    for k in &keys[..keys.len() - 1] {
        let entry = cur
            .entry(k.to_string())
            .or_insert_with(|| toml::Value::Table(toml::Table::new()));
        cur = match entry {
            toml::Value::Table(t) => t,
            _ => return Err(bad(&format!("`{k}` is a value, not a section"))),
        };
    }
    cur.insert(keys[keys.len() - 1].to_string(), parsed);
    Ok(())
}

/// Deserializes with the path of any failing key, mapped onto [`ConfigError`] variants.
pub(super) fn deserialize(table: toml::Table) -> Result<Config, ConfigError> {
    let value = toml::Value::Table(table);
    serde_path_to_error::deserialize(value).map_err(|e| {
        let path = e.path().to_string();
        let message = e.inner().to_string();
        classify(&path, &message)
    })
}

fn join(path: &str, key: &str) -> String {
    if path.is_empty() || path == "." {
        key.to_string()
    } else {
        format!("{path}.{key}")
    }
}

/// Turns serde's messages (`missing field `x``, `unknown field `x`, expected one of ...`) into
/// typed errors with full key paths.
fn classify(path: &str, message: &str) -> ConfigError {
    let quoted = |m: &str| -> Option<String> {
        let start = m.find('`')? + 1;
        let end = start + m[start..].find('`')?;
        Some(m[start..end].to_string())
    };
    if let Some(rest) = message.strip_prefix("missing field ") {
        let key = quoted(rest).unwrap_or_default();
        return ConfigError::Missing {
            field: join(path, &key),
        };
    }
    if let Some(rest) = message.strip_prefix("unknown field ") {
        let key = quoted(rest).unwrap_or_default();
        let allowed = rest
            .split_once("expected ")
            .map(|(_, a)| a.to_string())
            .unwrap_or_else(|| "none".into());
        // serde_path_to_error reports the unknown key itself as the last path element
        let field = if path.ends_with(&key) {
            path.to_string()
        } else {
            join(path, &key)
        };
        return ConfigError::UnknownKey { field, allowed };
    }
    ConfigError::WrongType {
        field: path.to_string(),
        message: message.to_string(),
    }
}

fn finite(field: &str, value: f64, unit: &'static str) -> Result<f64, ConfigError> {
    if value.is_finite() {
        Ok(value)
    } else {
        Err(ConfigError::NotFinite {
            field: field.to_string(),
            value,
            unit,
        })
    }
}

fn positive(field: &str, value: f64, unit: &'static str) -> Result<(), ConfigError> {
    finite(field, value, unit)?;
    if value > 0.0 {
        Ok(())
    } else {
        Err(ConfigError::OutOfRange {
            field: field.to_string(),
            value,
            allowed: format!("greater than zero ({unit})"),
        })
    }
}

fn non_negative(field: &str, value: f64, unit: &'static str) -> Result<(), ConfigError> {
    finite(field, value, unit)?;
    if value >= 0.0 {
        Ok(())
    } else {
        Err(ConfigError::OutOfRange {
            field: field.to_string(),
            value,
            allowed: format!("zero or positive ({unit})"),
        })
    }
}

fn in_range(
    field: &str,
    value: f64,
    unit: &'static str,
    lo: f64,
    hi: f64,
    words: &str,
) -> Result<(), ConfigError> {
    finite(field, value, unit)?;
    if value >= lo && value < hi {
        Ok(())
    } else {
        Err(ConfigError::OutOfRange {
            field: field.to_string(),
            value,
            allowed: words.to_string(),
        })
    }
}

fn count(field: &str, value: usize, lo: usize, hi: usize) -> Result<(), ConfigError> {
    if (lo..=hi).contains(&value) {
        Ok(())
    } else {
        Err(ConfigError::OutOfRange {
            field: field.to_string(),
            value: value as f64,
            allowed: format!("a whole number from {lo} to {hi}"),
        })
    }
}

/// All value checks, in the order of the file.
pub(super) fn validate(c: &Config) -> Result<(), ConfigError> {
    let t = &c.tyre;
    positive("tyre.outer_radius", t.outer_radius, "m")?;
    non_negative("tyre.inflation_pressure", t.inflation_pressure, "Pa")?;
    positive("tyre.sidewall_height", t.sidewall_height, "m")?;
    finite("tyre.rotation_speed", t.rotation_speed, "rad/s")?;
    if let Some(r) = t.rolling_radius {
        positive("tyre.rolling_radius", r, "m")?;
    }

    let b = &c.treadband;
    positive("treadband.thickness", b.thickness, "m")?;
    if b.thickness >= t.outer_radius {
        return Err(ConfigError::ThicknessNotSmallerThanRadius {
            thickness: b.thickness,
            outer_radius: t.outer_radius,
        });
    }
    positive("treadband.width", b.width, "m")?;
    positive("treadband.storage_modulus", b.storage_modulus, "Pa")?;
    in_range(
        "treadband.loss_factor",
        b.loss_factor,
        "-",
        0.0,
        2.0,
        "in [0, 2) (a rubber treadband has about 0.1-0.2)",
    )?;
    in_range(
        "treadband.poisson_ratio",
        b.poisson_ratio,
        "-",
        -0.999,
        0.5,
        "in (-1, 0.5) for an isotropic plane-stress material",
    )?;
    positive("treadband.density", b.density, "kg/m3")?;

    let s = &c.sidewall;
    for (name, v, unit) in [
        ("sidewall.radial_stiffness", s.radial_stiffness, "N/m3"),
        (
            "sidewall.tangential_stiffness",
            s.tangential_stiffness,
            "N/m3",
        ),
        ("sidewall.axial_stiffness", s.axial_stiffness, "N/m3"),
        ("sidewall.radial_damping", s.radial_damping, "N s/m3"),
        (
            "sidewall.tangential_damping",
            s.tangential_damping,
            "N s/m3",
        ),
        ("sidewall.axial_damping", s.axial_damping, "N s/m3"),
    ] {
        if let Some(v) = v {
            non_negative(name, v, unit)?;
        }
    }

    validate_sidewall_mass(c)?;
    let mw = &s.membrane;
    positive("sidewall.membrane.thickness", mw.thickness, "m")?;
    positive(
        "sidewall.membrane.meridional_modulus",
        mw.meridional_modulus,
        "Pa",
    )?;
    positive(
        "sidewall.membrane.circumferential_modulus",
        mw.circumferential_modulus,
        "Pa",
    )?;
    positive("sidewall.membrane.shear_modulus", mw.shear_modulus, "Pa")?;
    positive(
        "sidewall.membrane.bending_modulus",
        mw.bending_modulus,
        "Pa",
    )?;
    in_range(
        "sidewall.membrane.poisson_ratio",
        mw.poisson_ratio,
        "-",
        0.0,
        0.5,
        "in [0, 0.5): the rubber's contraction across the cords",
    )?;
    if mw.poisson_ratio * mw.poisson_ratio * mw.circumferential_modulus / mw.meridional_modulus
        >= 1.0
    {
        return Err(ConfigError::OutOfRange {
            field: "sidewall.membrane.poisson_ratio".into(),
            value: mw.poisson_ratio,
            allowed:
                "small enough that nu^2 E_theta / E_m < 1 (a positive-definite orthotropic law)"
                    .into(),
        });
    }
    in_range(
        "sidewall.membrane.loss_factor",
        mw.loss_factor,
        "-",
        0.0,
        2.0,
        "in [0, 2) (sidewall rubber has about 0.1)",
    )?;

    let m = &c.measured_modes;
    for (name, f, zeta) in [
        ("axial", m.axial_frequency, m.axial_damping_ratio),
        ("torsion", m.torsion_frequency, m.torsion_damping_ratio),
        (
            "translation",
            m.translation_frequency,
            m.translation_damping_ratio,
        ),
    ] {
        positive(&format!("measured_modes.{name}_frequency"), f, "Hz")?;
        in_range(
            &format!("measured_modes.{name}_damping_ratio"),
            zeta,
            "-",
            0.0,
            1.0,
            "in [0, 1): a fraction of critical damping, e.g. 0.0187 for 1.87 %",
        )?;
    }

    count(
        "mesh.circumferential_elements",
        c.mesh.circumferential_elements,
        8,
        4000,
    )?;
    count("mesh.axial_elements", c.mesh.axial_elements, 1, 400)?;
    count("mesh.sidewall_elements", c.mesh.sidewall_elements, 1, 200)?;

    if let Some(n) = c.prestress.axial_edge_tension {
        non_negative("prestress.axial_edge_tension", n, "N/m")?;
    }
    count("prestress.load_steps", c.prestress.load_steps, 1, 1000)?;

    validate_cavity(c)?;
    super::wheel::validate(&c.wheel)?;

    // consistency: the derived stiffnesses must be positive (Eqs. 19, 21, 22, 25)
    c.sidewall_parameters()?;
    Ok(())
}

/// Agreement asked of `tyre.mass` less the treadband and `sidewall.mass` when both are given
/// (kg): 1 g, the resolution of a tyre scale.
const MASS_AGREEMENT_KG: f64 = 1e-3;

/// `tyre.mass`, `sidewall.mass`, `sidewall.bead_mass`, `sidewall.ring_mass_fraction`.
fn validate_sidewall_mass(c: &Config) -> Result<(), ConfigError> {
    let s = &c.sidewall;
    if let Some(m) = s.mass {
        non_negative("sidewall.mass", m, "kg")?;
    }
    let treadband = c.treadband_mass();
    if let Some(t) = c.tyre.mass {
        positive("tyre.mass", t, "kg")?;
        if t < treadband {
            return Err(ConfigError::OutOfRange {
                field: "tyre.mass".into(),
                value: t,
                allowed: format!(
                    "at least the treadband ring's mass rho h b 2 pi R = {treadband:.3} kg (the sidewalls and beads weigh the difference); check the tyre mass or the treadband density, thickness and width"
                ),
            });
        }
        if let Some(m) = s.mass {
            let implied = t - treadband;
            if (implied - m).abs() > MASS_AGREEMENT_KG {
                return Err(ConfigError::OutOfRange {
                    field: "sidewall.mass".into(),
                    value: m,
                    allowed: format!(
                        "equal to `tyre.mass` less the treadband ring ({t} - {treadband:.3} = {implied:.3} kg) when both are given; give only one of them"
                    ),
                });
            }
        }
    }
    let (total, source) = c.sidewall_mass_total();
    if let Some(b) = s.bead_mass {
        non_negative("sidewall.bead_mass", b, "kg")?;
        if b > total + 1e-12 {
            return Err(ConfigError::OutOfRange {
                field: "sidewall.bead_mass".into(),
                value: b,
                allowed: format!(
                    "at most the mass outside the treadband ({total:.3} kg, from {source}): the beads are part of it"
                ),
            });
        }
    }
    if let Some(f) = s.ring_mass_fraction {
        finite("sidewall.ring_mass_fraction", f, "-")?;
        if !(0.0..=1.0).contains(&f) {
            return Err(ConfigError::OutOfRange {
                field: "sidewall.ring_mass_fraction".into(),
                value: f,
                allowed: "in [0, 1]: the fraction of the wall mass on the ring edges".into(),
            });
        }
    }
    Ok(())
}

/// `[cavity]`: gas values, counts, and the cross-section geometry (Section 3.4).
fn validate_cavity(c: &Config) -> Result<(), ConfigError> {
    use crate::geometry::cavity_section::{section_mesh, CavityError};
    let cv = &c.cavity;
    positive("cavity.bulk_modulus", cv.bulk_modulus, "Pa")?;
    positive("cavity.density", cv.density, "kg/m3")?;
    in_range(
        "cavity.loss_factor",
        cv.loss_factor,
        "-",
        0.0,
        1.0,
        "in [0, 1) (tyre air: about 0.001, Section 3.4)",
    )?;
    count(
        "cavity.circumferential_elements",
        cv.circumferential_elements,
        8,
        4000,
    )?;
    count("cavity.axial_elements", cv.axial_elements, 1, 400)?;
    count("cavity.radial_elements", cv.radial_elements, 1, 400)?;
    positive("cavity.section_width", cv.section_width, "m")?;
    for p in cv.rim_profile.iter().flatten() {
        finite("cavity.rim_profile", p[0], "m")?;
        finite("cavity.rim_profile", p[1], "m")?;
    }
    let section = c.cavity_cross_section();
    let geometry = |field: &str, value: f64, e: CavityError| ConfigError::OutOfRange {
        field: field.to_string(),
        value,
        allowed: format!("consistent with the cavity geometry: {e}"),
    };
    section_mesh(&section, cv.axial_elements, cv.radial_elements).map_err(|e| match e {
        CavityError::SidewallCannotBulge { .. } => {
            geometry("cavity.section_width", cv.section_width, e)
        }
        CavityError::TooFewAxialElements { .. } | CavityError::InvertedCell { .. } => {
            geometry("cavity.axial_elements", cv.axial_elements as f64, e)
        }
        _ => geometry("cavity.rim_profile", f64::NAN, e),
    })?;
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::config::{Config, DEFAULT_TOML};

    fn load_with(overrides: &[&str]) -> Result<Config, ConfigError> {
        let o: Vec<String> = overrides.iter().map(|s| s.to_string()).collect();
        Config::from_toml_str(DEFAULT_TOML, "test", &o)
    }

    #[test]
    fn unknown_key_is_named_with_its_section() {
        let e = load_with(&["treadband.youngs_modulus=1e8"]).unwrap_err();
        match e {
            ConfigError::UnknownKey { field, allowed } => {
                assert_eq!(field, "treadband.youngs_modulus");
                assert!(allowed.contains("storage_modulus"), "{allowed}");
            }
            other => panic!("{other:?}"),
        }
        assert!(matches!(
            load_with(&["nonsense.key=1"]).unwrap_err(),
            ConfigError::UnknownKey { .. }
        ));
    }

    #[test]
    fn missing_required_key_is_named() {
        let text = DEFAULT_TOML.replace("outer_radius = 0.316", "");
        let e = Config::from_toml_str(&text, "test", &[]).unwrap_err();
        assert_eq!(
            e,
            ConfigError::Missing {
                field: "tyre.outer_radius".into()
            }
        );
    }

    #[test]
    fn non_finite_values_are_rejected() {
        let e = load_with(&["tyre.inflation_pressure=nan"]).unwrap_err();
        assert!(
            matches!(e, ConfigError::NotFinite { ref field, .. } if field == "tyre.inflation_pressure"),
            "{e:?}"
        );
        let e = load_with(&["treadband.storage_modulus=inf"]).unwrap_err();
        assert!(matches!(e, ConfigError::NotFinite { .. }), "{e:?}");
    }

    #[test]
    fn negative_sizes_are_rejected() {
        for key in [
            "tyre.outer_radius",
            "treadband.thickness",
            "treadband.width",
            "tyre.sidewall_height",
            "treadband.density",
        ] {
            let e = load_with(&[&format!("{key}=-0.01")]).unwrap_err();
            assert!(
                matches!(e, ConfigError::OutOfRange { ref field, .. } if field == key),
                "{key}: {e:?}"
            );
        }
        let e = load_with(&["sidewall.radial_stiffness=-5"]).unwrap_err();
        assert!(matches!(e, ConfigError::OutOfRange { .. }), "{e:?}");
    }

    #[test]
    fn thickness_not_smaller_than_radius_is_rejected() {
        let e = load_with(&["treadband.thickness=0.4"]).unwrap_err();
        assert!(
            matches!(e, ConfigError::ThicknessNotSmallerThanRadius { .. }),
            "{e:?}"
        );
    }

    #[test]
    fn damping_ratio_outside_unit_interval_is_rejected() {
        for v in ["1.0", "-0.01", "1.87"] {
            let e = load_with(&[&format!("measured_modes.axial_damping_ratio={v}")]).unwrap_err();
            assert!(
                matches!(e, ConfigError::OutOfRange { ref field, .. } if field == "measured_modes.axial_damping_ratio"),
                "{e:?}"
            );
        }
    }

    #[test]
    fn frequencies_that_make_a_stiffness_negative_are_rejected() {
        // (1,0) far below torsion / sqrt 2: k_3 = 2 m w10^2 - k_theta < 0 (Eq. 21)
        let e = load_with(&["measured_modes.translation_frequency=40"]).unwrap_err();
        assert!(
            matches!(e, ConfigError::NegativeStiffness { ref field, .. } if field == "measured_modes.translation_frequency"),
            "{e:?}"
        );
    }

    #[test]
    fn wrong_types_and_bad_overrides_are_reported() {
        let e = load_with(&["mesh.axial_elements=\"twelve\""]).unwrap_err();
        assert!(
            matches!(e, ConfigError::WrongType { ref field, .. } if field == "mesh.axial_elements"),
            "{e:?}"
        );
        let e = load_with(&["sidewall.placement=everywhere"]).unwrap_err();
        assert!(matches!(e, ConfigError::WrongType { .. }), "{e:?}");
        assert!(matches!(
            load_with(&["loss_factor"]).unwrap_err(),
            ConfigError::BadOverride { .. }
        ));
        assert!(matches!(
            load_with(&["loss_factor=1"]).unwrap_err(),
            ConfigError::BadOverride { .. }
        ));
        assert!(matches!(
            load_with(&["mesh.axial_elements=0"]).unwrap_err(),
            ConfigError::OutOfRange { .. }
        ));
    }

    #[test]
    fn syntax_errors_and_unreadable_files_are_reported() {
        let e = Config::from_toml_str("[tyre\nouter_radius = ", "bad.toml", &[]).unwrap_err();
        assert!(matches!(e, ConfigError::Syntax { .. }), "{e:?}");
        let e = Config::load(Some(std::path::Path::new("/no/such/file.toml")), &[]).unwrap_err();
        assert!(matches!(e, ConfigError::Read { .. }), "{e:?}");
    }

    #[test]
    fn cavity_section_is_optional_and_defaults_to_the_paper() {
        let c = load_with(&[]).unwrap();
        assert_eq!(c.cavity.bulk_modulus, 450e3);
        assert_eq!(c.cavity.density, 3.818);
        assert_eq!(c.cavity.circumferential_elements, 90);
        let start = DEFAULT_TOML.find("[cavity]").unwrap();
        let without = &DEFAULT_TOML[..start];
        let c2 = Config::from_toml_str(without, "test", &[]).unwrap();
        assert_eq!(c2.cavity, c.cavity);
        // a partial section keeps the other defaults
        let partial = format!("{without}\n[cavity]\ndensity = 1.2\n");
        let c3 = Config::from_toml_str(&partial, "test", &[]).unwrap();
        assert_eq!(c3.cavity.density, 1.2);
        assert_eq!(c3.cavity.bulk_modulus, 450e3);
    }

    #[test]
    fn bad_cavity_values_name_their_field() {
        for (o, field) in [
            ("cavity.bulk_modulus=-1", "cavity.bulk_modulus"),
            ("cavity.density=0", "cavity.density"),
            ("cavity.loss_factor=1.5", "cavity.loss_factor"),
            (
                "cavity.circumferential_elements=2",
                "cavity.circumferential_elements",
            ),
            ("cavity.radial_elements=0", "cavity.radial_elements"),
            ("cavity.section_width=0.15", "cavity.section_width"),
            ("cavity.axial_elements=3", "cavity.axial_elements"),
            (
                "cavity.rim_profile=[[0.05, 0.2], [-0.05, 0.2]]",
                "cavity.rim_profile",
            ),
        ] {
            let e = load_with(&[o]).unwrap_err();
            assert!(
                matches!(e, ConfigError::OutOfRange { field: ref f, .. } if f == field),
                "{o}: {e:?}"
            );
        }
        let e = load_with(&["cavity.density=nan"]).unwrap_err();
        assert!(matches!(e, ConfigError::NotFinite { .. }), "{e:?}");
        let e = load_with(&["cavity.rim_profile=[[-0.08, 0.2], [0.08, inf]]"]).unwrap_err();
        assert!(matches!(e, ConfigError::NotFinite { .. }), "{e:?}");
        assert!(matches!(
            load_with(&["cavity.temperature=20"]).unwrap_err(),
            ConfigError::UnknownKey { .. }
        ));
        // a custom rim round-trips
        let c =
            load_with(&["cavity.rim_profile=[[-0.08, 0.2], [0.0, 0.19], [0.08, 0.2]]"]).unwrap();
        let back = Config::from_toml_str(&c.to_toml_string(), "rt", &[]).unwrap();
        assert_eq!(back.cavity, c.cavity);
    }
}
