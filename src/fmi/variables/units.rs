//! The `UnitDefinitions` of the model description: every unit a variable may name.

use crate::units::{M_PER_S_TO_KN, RAD_PER_S_TO_RPM, RAD_TO_DEG};

// ---------------------------------------------------------------------------------------
// Units.

/// Exponents of the SI base units of a unit, and its factor/offset to them.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct BaseUnit {
    /// Exponent of kg.
    pub kg: i32,
    /// Exponent of m.
    pub m: i32,
    /// Exponent of s.
    pub s: i32,
    /// Exponent of A.
    pub a: i32,
    /// Exponent of rad.
    pub rad: i32,
}

/// A display unit: `display = factor * value + offset`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DisplayUnit {
    /// Name (`kn`).
    pub name: &'static str,
    /// Factor from the unit to the display unit.
    pub factor: f64,
}

/// An entry of `UnitDefinitions`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct UnitDef {
    /// Name, as used in a variable's `unit`.
    pub name: &'static str,
    /// SI base-unit exponents.
    pub base: BaseUnit,
    /// Display units.
    pub display: &'static [DisplayUnit],
}

const fn base(kg: i32, m: i32, s: i32, a: i32, rad: i32) -> BaseUnit {
    BaseUnit { kg, m, s, a, rad }
}



/// `UnitDefinitions`.
pub const UNITS: &[UnitDef] = &[
    UnitDef { name: "1", base: base(0, 0, 0, 0, 0), display: &[] },
    UnitDef { name: "m", base: base(0, 1, 0, 0, 0), display: &[] },
    UnitDef { name: "m2", base: base(0, 2, 0, 0, 0), display: &[] },
    UnitDef { name: "m/s", base: base(0, 1, -1, 0, 0), display: &[DisplayUnit { name: "kn", factor: M_PER_S_TO_KN }] },
    UnitDef { name: "rad", base: base(0, 0, 0, 0, 1), display: &[DisplayUnit { name: "deg", factor: RAD_TO_DEG }] },
    UnitDef {
        name: "rad/s",
        base: base(0, 0, -1, 0, 1),
        display: &[
            DisplayUnit { name: "deg/s", factor: RAD_TO_DEG },
            DisplayUnit { name: "rpm", factor: RAD_PER_S_TO_RPM },
        ],
    },
    UnitDef { name: "s", base: base(0, 0, 1, 0, 0), display: &[] },
    UnitDef { name: "Hz", base: base(0, 0, -1, 0, 0), display: &[] },
    UnitDef { name: "N", base: base(1, 1, -2, 0, 0), display: &[DisplayUnit { name: "kN", factor: 1e-3 }] },
    UnitDef { name: "N.m", base: base(1, 2, -2, 0, 0), display: &[DisplayUnit { name: "kN.m", factor: 1e-3 }] },
    UnitDef { name: "J", base: base(1, 2, -2, 0, 0), display: &[DisplayUnit { name: "kWh", factor: 1.0 / 3.6e6 }] },
    UnitDef { name: "W", base: base(1, 2, -3, 0, 0), display: &[DisplayUnit { name: "kW", factor: 1e-3 }] },
    UnitDef { name: "A", base: base(0, 0, 0, 1, 0), display: &[] },
    UnitDef { name: "V", base: base(1, 2, -3, -1, 0), display: &[] },
    UnitDef { name: "S", base: base(-1, -2, 3, 2, 0), display: &[] },
    UnitDef { name: "VA", base: base(1, 2, -3, 0, 0), display: &[DisplayUnit { name: "kVA", factor: 1e-3 }] },
    UnitDef { name: "kg", base: base(1, 0, 0, 0, 0), display: &[DisplayUnit { name: "t", factor: 1e-3 }] },
    UnitDef { name: "kg.m2", base: base(1, 2, 0, 0, 0), display: &[] },
    UnitDef { name: "kg/m3", base: base(1, -3, 0, 0, 0), display: &[] },
    UnitDef { name: "1/s", base: base(0, 0, -1, 0, 0), display: &[] },
    UnitDef { name: "m/s2", base: base(0, 1, -2, 0, 0), display: &[] },
    UnitDef { name: "rad/s2", base: base(0, 0, -2, 0, 1), display: &[] },
    UnitDef { name: "var", base: base(1, 2, -3, 0, 0), display: &[DisplayUnit { name: "kvar", factor: 1e-3 }] },
];


/// The model's field behind a scaled parameter (FMU value `v` = field × `factor`): of `v /
/// factor` and its two neighbouring doubles, those whose product with `factor` gives back `v`
/// exactly, the one with the shortest decimal form; so that writing a parameter the value the
/// FMU reports (its start value, a vessel file's entry) leaves a field typed as a round number
/// unchanged (247.5 rpm is read as 25.918… rad/s, and 25.918… / factor is 247.49999999999997,
/// whose product with the factor is the same 25.918…).
pub(super) fn unscaled(v: f64, factor: f64) -> f64 {
    let x = v / factor;
    [x, x.next_down(), x.next_up()]
        .into_iter()
        .filter(|c| c * factor == v)
        .min_by_key(|c| c.to_string().len())
        .unwrap_or(x)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::units::RPM_TO_RAD_PER_S;

    #[test]
    fn a_scaled_value_read_and_written_back_is_unchanged() {
        // 247.5 rpm (the example vessel's propulsion motor): the plain quotient is 1 ulp off
        let rpm = 247.5;
        assert_ne!(rpm * RPM_TO_RAD_PER_S / RPM_TO_RAD_PER_S, rpm);
        assert_eq!(unscaled(rpm * RPM_TO_RAD_PER_S, RPM_TO_RAD_PER_S), rpm);
        for rpm in [1000.0, 104.7, 247.49999999999997, 0.1, 3.0e4] {
            assert_eq!(unscaled(rpm * RPM_TO_RAD_PER_S, RPM_TO_RAD_PER_S) * RPM_TO_RAD_PER_S, rpm * RPM_TO_RAD_PER_S);
        }
    }
}
