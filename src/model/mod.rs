//! The assembled tyre model of one variant (Section 4.3): mesh parts joined into one
//! structural(-acoustic) system.
//!
//! | variant | wheel | cavity | the sidewall springs go to |
//! |---|---|---|---|
//! | `full` | flexible steel wheel, clamped at the spindle | acoustic elements | the rim bead seats |
//! | `no-cavity` | flexible | none | the rim bead seats |
//! | `rigid-wheel` | rigid | acoustic elements | ground |
//! | `ring-only` | rigid | none | ground |

pub mod cavity;
pub mod matrices;
pub mod membrane;
pub mod prestress;
pub mod reaction;
pub mod rotation;
pub mod sector;
pub mod sidewall;
pub mod structural;

use serde::{Deserialize, Serialize};

/// Which assumptions the model makes about wheel and cavity (Section 4.3, Table 7).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize, Default)]
#[serde(rename_all = "kebab-case")]
pub enum Variant {
    /// Tyre + flexible wheel + air cavity.
    #[default]
    Full,
    /// Tyre + flexible wheel, no cavity.
    NoCavity,
    /// Tyre on a rigid wheel (grounded springs), with the cavity.
    RigidWheel,
    /// Tyre on a rigid wheel, no cavity: the treadband ring on grounded springs.
    RingOnly,
}

impl Variant {
    /// All variants, in the order of the paper's comparison.
    pub const ALL: [Variant; 4] = [
        Variant::Full,
        Variant::NoCavity,
        Variant::RigidWheel,
        Variant::RingOnly,
    ];

    /// True when the wheel is modelled (flexible).
    pub fn has_wheel(&self) -> bool {
        matches!(self, Variant::Full | Variant::NoCavity)
    }

    /// True when the air cavity is modelled.
    pub fn has_cavity(&self) -> bool {
        matches!(self, Variant::Full | Variant::RigidWheel)
    }

    /// The name used on the command line and in outputs.
    pub fn name(&self) -> &'static str {
        match self {
            Variant::Full => "full",
            Variant::NoCavity => "no-cavity",
            Variant::RigidWheel => "rigid-wheel",
            Variant::RingOnly => "ring-only",
        }
    }

    /// Parses a command-line name.
    pub fn parse(s: &str) -> Option<Variant> {
        Variant::ALL.into_iter().find(|v| v.name() == s)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_round_trip() {
        for v in Variant::ALL {
            assert_eq!(Variant::parse(v.name()), Some(v));
        }
        assert_eq!(Variant::parse("rigid"), None);
        assert!(Variant::Full.has_wheel() && Variant::Full.has_cavity());
        assert!(!Variant::RingOnly.has_wheel() && !Variant::RingOnly.has_cavity());
    }
}
