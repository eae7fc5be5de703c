//! Physical plausibility: values that validation accepts (finite, of the right sign) but that
//! lie far outside the range of a passenger car or truck tyre on a road wheel. They are
//! warnings, not errors: a researcher may mean them (a parameter study, a test rig, another
//! structure). Every range below cites where it comes from; the bounds are deliberately wide
//! (a factor of about 2 beyond the extremes of real tyres) so that a real tyre never warns.
//!
//! [`check`] returns the warnings of a validated [`Config`]; the `tyrering` binary prints each
//! as `warning: ...` on stderr and carries on.

use super::schema::Config;

/// Highest speed a road tyre is built for: speed symbol Y, 300 km/h, the top of the speed
/// symbol table of the ETRTO Standards Manual (also ISO 4000-1 and UN ECE Regulation 30);
/// tyres rated above it ("(Y)", "ZR") are tested individually, and the tread
/// surface of no road tyre is meant to move faster. Checked as |Omega| R_out.
pub const MAX_TREAD_SPEED_M_PER_S: f64 = 300.0 / 3.6;

/// Inflation pressure (gauge, Pa): passenger car tyres run at 1.8-3.5 bar and truck and bus
/// tyres at up to about 9 bar (the load / inflation tables of the ETRTO Standards Manual); the
/// paper's tyre has 2.2 bar (Section 3.5). Above 15 bar is no road tyre; below 0.5 bar a tyre is
/// flat (the tables start at 1.5 bar). Exactly 0 is the uninflated model of the paper's
/// Section 2 (no pretension) and is not warned about.
pub const INFLATION_PRESSURE_PA: (f64, f64) = (0.5e5, 15e5);

/// Treadband storage modulus E' (Pa) of the ring's equivalent isotropic material (belt and
/// tread smeared over the thickness): never softer than soft rubber, whose Young's modulus is
/// about 1-5 MPa (A. N. Gent (ed.), *Engineering with Rubber*, 3rd ed., Hanser 2012, Ch. 1),
/// and about 2x the paper's 4.5e8 Pa (Table 3, tuned to the measured modes of a steel-belted
/// tyre) at most.
pub const TREADBAND_MODULUS_PA: (f64, f64) = (1e6, 1e9);

/// Treadband density (kg/m3): rubber compounds weigh 930 (natural rubber gum) to about 1200
/// (carbon-black filled tread) kg/m3 (Gent, *Engineering with Rubber*, Ch. 1); the steel cords
/// of the belt raise the treadband's average to the paper's 1452 kg/m3 (Table 3).
pub const TREADBAND_DENSITY_KG_M3: (f64, f64) = (900.0, 2000.0);

/// Treadband loss factor eta = E''/E' (-): tread compounds have 0.1-0.3 at room temperature and
/// road-noise frequencies (the paper takes 0.15 from its Refs. 8, 10, Table 3); above 1 is a
/// rubber at its glass transition, not a tyre.
pub const TREADBAND_LOSS_FACTOR_MAX: f64 = 1.0;

/// Poisson's ratio of the treadband (-): rubber is nearly incompressible (nu close to 0.5; the
/// paper's Table 3 takes 0.45); a negative value is an auxetic material, no tyre's.
pub const TREADBAND_POISSON: (f64, f64) = (0.0, 0.5);

/// Treadband thickness h (m), belt package and tread: 14.1 mm in the paper (Table 3); new
/// truck tyres have tread depths up to about 25 mm over a belt package of about 10 mm.
pub const TREADBAND_THICKNESS_M: (f64, f64) = (0.003, 0.05);

/// Treadband width b (m): about 70-85 % of the section width, and ETRTO section widths run
/// from 125 mm (temporary spares, small cars) to 445 mm (truck "super single" 445/45R19.5);
/// the paper's 205 mm tyre has b = 185 mm (Table 3).
pub const TREADBAND_WIDTH_M: (f64, f64) = (0.05, 0.5);

/// Tyre outer radius R_out (m): from the ETRTO size designation, D = rim diameter + 2 x
/// aspect ratio x section width, passenger tyres have D = 0.5-0.85 m (145/70R13: 0.533 m;
/// 305/30R22: 0.742 m) and truck tyres about 1.1 m (315/80R22.5: 1.076 m); the paper's 0.316 m
/// (Table 3).
pub const OUTER_RADIUS_M: (f64, f64) = (0.2, 0.7);

/// Sidewall height h_s (m) of Eq. 28: below the section height H = aspect ratio x section
/// width, which runs from about 55 mm (245/25R20 -> 61 mm) to about 250 mm (315/80R22.5 ->
/// 252 mm); the paper's 0.075 m (Section 3.5).
pub const SIDEWALL_HEIGHT_M: (f64, f64) = (0.02, 0.3);

/// Mass outside the treadband (kg, sidewalls + beads): passenger car tyres weigh 6-12 kg in
/// all, most of it in the treadband (the default construction estimate: 2.68 kg beside the
/// 7.35 kg ring, `analytical::sidewall_mass`). 0 is the massless sidewall of the paper's
/// analytical model and is not warned about.
pub const SIDEWALL_MASS_MAX_KG: f64 = 10.0;

/// Measured rigid-belt mode frequencies (Hz): the axial, torsion and (1,0) modes of car and
/// truck tyres lie at about 20-150 Hz (the paper's Table 4: 47-91 Hz; the first ring bending
/// modes follow at 100-300 Hz, Section 4.1).
pub const MEASURED_FREQUENCY_HZ: (f64, f64) = (10.0, 300.0);

/// Measured modal damping ratios (-): 1-10 % of critical for tyre modes (the paper's Table 4:
/// 1.9-6.4 %); above 30 % a resonance is hardly identifiable.
pub const MEASURED_DAMPING_RATIO_MAX: f64 = 0.3;

/// Ratio limits of the cavity gas's bulk modulus K to the isentropic bulk modulus of air at
/// the inflation pressure, gamma (p + p_atm) with gamma = 1.4 (ideal diatomic gas; the paper's
/// 450 kPa at 2.2e5 Pa gauge, Section 3.4, is 1.4 x 321 kPa): K does not depend on the
/// temperature, so a K off by more than 25 % belongs to another pressure.
pub const CAVITY_BULK_MODULUS_RATIO: (f64, f64) = (0.75, 1.25);

/// Ratio limits of the cavity gas's density to that of air at the inflation pressure and
/// 20 C, (p + p_atm) / (R_air T) with R_air = 287.05 J/(kg K) (ideal gas law; the paper's
/// 3.818 kg/m3, Section 3.4): -40 C to +100 C changes it by +26 % / -21 %.
pub const CAVITY_DENSITY_RATIO: (f64, f64) = (0.75, 1.3);

/// Standard atmospheric pressure (Pa), ISO 2533.
pub const ATMOSPHERIC_PRESSURE_PA: f64 = 101_325.0;

/// Wheel Young's modulus (Pa): magnesium about 45 GPa, aluminium 70 GPa, steel 210 GPa (the
/// paper's Table 1); handbook values, e.g. M. F. Ashby, *Materials Selection in Mechanical
/// Design*, 4th ed., 2011, Ch. 4.
pub const WHEEL_MODULUS_PA: (f64, f64) = (2e10, 3e11);

/// Wheel density (kg/m3): magnesium 1800, aluminium 2700, steel 7800 (Table 1; Ashby, Ch. 4).
pub const WHEEL_DENSITY_KG_M3: (f64, f64) = (1500.0, 9000.0);

/// One value outside the usual range: which key, its value, the usual range and its source.
#[derive(Debug, Clone, PartialEq)]
pub struct Warning {
    /// The key, `section.key`.
    pub field: String,
    /// Its value (in the unit of the key).
    pub value: f64,
    /// The value in words with its unit (and a derived quantity where that is clearer).
    pub shown: String,
    /// The usual range, in words.
    pub usual: String,
    /// Where the range comes from.
    pub source: &'static str,
}

impl std::fmt::Display for Warning {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(
            f,
            "`{}` = {} is far from what a car or truck tyre has: {} ({}); used as given",
            self.field, self.shown, self.usual, self.source
        )
    }
}

/// A value in a few significant digits: `0.45`, `1452`, `4.5e8`, `3.374e5`.
fn number(v: f64) -> String {
    if v == 0.0 || (1e-3..1e4).contains(&v.abs()) {
        let digits = (4 - v.abs().log10().floor() as i32 - 1).clamp(0, 8) as usize;
        let s = format!("{v:.digits$}");
        if s.contains('.') {
            s.trim_end_matches('0').trim_end_matches('.').to_string()
        } else {
            s
        }
    } else {
        let s = format!("{v:.3e}");
        let (mantissa, exponent) = s.split_once('e').expect("exponent format");
        let mantissa = mantissa.trim_end_matches('0').trim_end_matches('.');
        format!("{mantissa}e{exponent}")
    }
}

/// Collects the warnings of a range check.
struct Checks(Vec<Warning>);

impl Checks {
    fn range(
        &mut self,
        field: &str,
        value: f64,
        unit: &str,
        (lo, hi): (f64, f64),
        source: &'static str,
    ) {
        if value < lo || value > hi {
            self.0.push(Warning {
                field: field.to_string(),
                value,
                shown: format!("{} {unit}", number(value)),
                usual: format!("usually {} to {} {unit}", number(lo), number(hi)),
                source,
            });
        }
    }
}

/// The plausibility warnings of a validated config (empty for the paper's tyre).
pub fn check(c: &Config) -> Vec<Warning> {
    let mut w = Checks(Vec::new());
    let t = &c.tyre;

    let speed = t.rotation_speed.abs() * t.outer_radius;
    if speed > MAX_TREAD_SPEED_M_PER_S {
        w.0.push(Warning {
            field: "tyre.rotation_speed".into(),
            value: t.rotation_speed,
            shown: format!(
                "{} rad/s ({:.0} km/h at the outer radius {} m)",
                t.rotation_speed,
                3.6 * speed,
                t.outer_radius
            ),
            usual: format!(
                "at most {:.1} rad/s here: 300 km/h, speed symbol Y",
                MAX_TREAD_SPEED_M_PER_S / t.outer_radius
            ),
            source: "ETRTO speed symbols, ISO 4000-1",
        });
    }
    if t.inflation_pressure != 0.0 {
        w.range(
            "tyre.inflation_pressure",
            t.inflation_pressure,
            "Pa",
            INFLATION_PRESSURE_PA,
            "ETRTO load/inflation tables: cars 1.8-3.5 bar, trucks up to about 9 bar",
        );
    }
    w.range(
        "tyre.outer_radius",
        t.outer_radius,
        "m",
        OUTER_RADIUS_M,
        "ETRTO tyre sizes: outer diameters 0.5-1.1 m",
    );
    w.range(
        "tyre.sidewall_height",
        t.sidewall_height,
        "m",
        SIDEWALL_HEIGHT_M,
        "ETRTO section heights 55-250 mm",
    );

    let b = &c.treadband;
    w.range(
        "treadband.thickness",
        b.thickness,
        "m",
        TREADBAND_THICKNESS_M,
        "belt package and tread; the paper's Table 3: 0.0141 m",
    );
    w.range(
        "treadband.width",
        b.width,
        "m",
        TREADBAND_WIDTH_M,
        "ETRTO section widths 125-445 mm; the paper's Table 3: 0.185 m",
    );
    w.range(
        "treadband.storage_modulus",
        b.storage_modulus,
        "Pa",
        TREADBAND_MODULUS_PA,
        "soft rubber about 1 MPa (Gent, Engineering with Rubber); the paper's Table 3: 4.5e8 Pa",
    );
    w.range(
        "treadband.density",
        b.density,
        "kg/m3",
        TREADBAND_DENSITY_KG_M3,
        "rubber compounds 930-1200 kg/m3 (Gent), with steel cords the paper's 1452 (Table 3)",
    );
    w.range(
        "treadband.loss_factor",
        b.loss_factor,
        "-",
        (0.0, TREADBAND_LOSS_FACTOR_MAX),
        "tread compounds 0.1-0.3; the paper's Table 3: 0.15",
    );
    w.range(
        "treadband.poisson_ratio",
        b.poisson_ratio,
        "-",
        TREADBAND_POISSON,
        "rubber is nearly incompressible; the paper's Table 3: 0.45",
    );

    let sidewall_mass = c.sidewall_mass().total();
    if sidewall_mass > SIDEWALL_MASS_MAX_KG {
        w.range(
            "sidewall.mass",
            sidewall_mass,
            "kg",
            (0.0, SIDEWALL_MASS_MAX_KG),
            "passenger car tyres weigh 6-12 kg in all, most of it in the treadband",
        );
    }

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
        w.range(
            &format!("measured_modes.{name}_frequency"),
            f,
            "Hz",
            MEASURED_FREQUENCY_HZ,
            "rigid-belt modes of tyres 20-150 Hz; the paper's Table 4: 47-91 Hz",
        );
        w.range(
            &format!("measured_modes.{name}_damping_ratio"),
            zeta,
            "-",
            (0.0, MEASURED_DAMPING_RATIO_MAX),
            "tyre modes 0.01-0.1; the paper's Table 4: 0.019-0.064",
        );
    }

    let absolute = t.inflation_pressure + ATMOSPHERIC_PRESSURE_PA;
    let k_air = 1.4 * absolute;
    let rho_air = absolute / (287.05 * 293.15);
    let cv = &c.cavity;
    let (lo, hi) = CAVITY_BULK_MODULUS_RATIO;
    w.range(
        "cavity.bulk_modulus",
        cv.bulk_modulus,
        "Pa",
        (lo * k_air, hi * k_air),
        "air at the inflation pressure: 1.4 (p + p_atm), the paper's 450 kPa at 2.2 bar",
    );
    let (lo, hi) = CAVITY_DENSITY_RATIO;
    w.range(
        "cavity.density",
        cv.density,
        "kg/m3",
        (lo * rho_air, hi * rho_air),
        "air at the inflation pressure, -40 to +100 C; the paper's 3.818 kg/m3 at 2.2 bar, 20 C",
    );

    let wh = &c.wheel;
    w.range(
        "wheel.youngs_modulus",
        wh.youngs_modulus,
        "Pa",
        WHEEL_MODULUS_PA,
        "magnesium 45, aluminium 70, steel 210 GPa (Ashby; the paper's Table 1)",
    );
    w.range(
        "wheel.density",
        wh.density,
        "kg/m3",
        WHEEL_DENSITY_KG_M3,
        "magnesium 1800, aluminium 2700, steel 7800 kg/m3 (Ashby; the paper's Table 1)",
    );
    w.0
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn numbers_are_short() {
        assert_eq!(number(0.0), "0");
        assert_eq!(number(0.45), "0.45");
        assert_eq!(number(1452.0), "1452");
        assert_eq!(number(4.5e8), "4.5e8");
        assert_eq!(number(337391.25), "3.374e5");
        assert_eq!(number(-0.2), "-0.2");
        assert_eq!(number(1e-4), "1e-4");
    }

    #[test]
    fn the_paper_tyre_has_no_warning() {
        let w = check(&Config::paper_default());
        assert!(w.is_empty(), "{w:?}");
    }

    #[test]
    fn spin_beyond_speed_symbol_y_warns_with_the_speed() {
        let mut c = Config::paper_default();
        // 300 km/h at R_out = 0.316 m is 263.7 rad/s
        c.tyre.rotation_speed = 250.0;
        assert!(check(&c).is_empty());
        c.tyre.rotation_speed = -280.0;
        let w = check(&c);
        assert_eq!(w.len(), 1, "{w:?}");
        assert_eq!(w[0].field, "tyre.rotation_speed");
        let text = w[0].to_string();
        assert!(text.contains("319 km/h"), "{text}");
        assert!(text.contains("263.7 rad/s"), "{text}");
        assert!(text.contains("ETRTO"), "{text}");
    }

    #[test]
    fn each_range_warns_on_its_own_key() {
        for (set, field) in [
            ("tyre.inflation_pressure=2e6", "tyre.inflation_pressure"),
            ("tyre.inflation_pressure=1e4", "tyre.inflation_pressure"),
            ("treadband.storage_modulus=5e5", "treadband.storage_modulus"),
            (
                "treadband.storage_modulus=2e10",
                "treadband.storage_modulus",
            ),
            ("treadband.density=500", "treadband.density"),
            ("treadband.loss_factor=1.5", "treadband.loss_factor"),
            ("treadband.poisson_ratio=-0.2", "treadband.poisson_ratio"),
            ("treadband.thickness=0.002", "treadband.thickness"),
            ("sidewall.mass=30", "sidewall.mass"),
            ("cavity.bulk_modulus=1.42e5", "cavity.bulk_modulus"),
            ("wheel.youngs_modulus=2e9", "wheel.youngs_modulus"),
        ] {
            let c = Config::load(None, &[set.to_string()]).unwrap_or_else(|e| panic!("{set}: {e}"));
            let w = check(&c);
            assert!(w.iter().any(|w| w.field == field), "{set}: {w:?}");
        }
        // a narrow band does not fit the default cavity mesh: checked on the struct
        let mut c = Config::paper_default();
        c.treadband.width = 0.045;
        assert_eq!(check(&c)[0].field, "treadband.width");
        // the uninflated model and massless sidewalls are deliberate, not implausible; the
        // cavity gas then is off (450 kPa is air at 2.2 bar, not at 0 bar)
        let c = Config::load(
            None,
            &["tyre.inflation_pressure=0".into(), "sidewall.mass=0".into()],
        )
        .unwrap();
        let fields: Vec<String> = check(&c).into_iter().map(|w| w.field).collect();
        assert_eq!(fields, ["cavity.bulk_modulus", "cavity.density"]);
    }
}
