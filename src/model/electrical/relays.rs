//! The table of relays (docs/protection.md, "Adding a relay"): every definite-time element of
//! the generator sets' relay is one row of [`SET_RELAYS`] — its function number (the last two
//! digits of its trip code) and name, the quantity it measures, its direction, its pick-up and
//! delay settings with their parameter names and bounds. The event functions, the switchgear's
//! timers and their serialization, the trip codes and their names, the checks of the settings
//! all follow the table (`plant/events.rs`, `plant/switchgear.rs`, [`super::protection`]).
//!
//! Also here: the definite-time element itself ([`Element`], [`pickup_g`], [`timer_g`],
//! [`update`]) and the trip codes ([`trip_code`], [`decode`]).

use crate::model::error::ModelError;
use crate::model::math::non_negative;
use crate::model::io::{MAX_SETS, N_PROP};
use super::relay_settings::{Params, RACK_PICKUP_MARGIN};

/// What an element measures (per unit; bases in `protection.rs`'s module doc).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Quantity {
    /// Generator current of one set on the bus (per unit of rated current).
    Current,
    /// Active power of one set (per unit of the set's rated power P_r).
    Power,
    /// Bus frequency (per unit).
    Frequency,
    /// Bus voltage (per unit).
    Voltage,
    /// Fuel-rack position (per unit of rated engine torque).
    Rack,
    /// A propulsion motor's current (per unit of its rated current): the converters'
    /// element, measured per converter by the plant (not part of [`Measured`]).
    MotorCurrent,
}

/// The quantities a set's relay measures, per unit (bases in `protection.rs`'s module doc).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Measured {
    /// Generator current of one set on the bus, per unit of rated current.
    pub i_g: f64,
    /// Active power of one set, per unit of the set's rated power P_r.
    pub p: f64,
    /// Bus frequency, per unit.
    pub f: f64,
    /// Bus voltage, per unit.
    pub u: f64,
    /// Fuel-rack position, per unit of rated engine torque.
    pub xi: f64,
}

impl Quantity {
    /// The value of this quantity in `m` (0 for [`Quantity::MotorCurrent`], which the plant
    /// measures per converter).
    pub fn of(self, m: &Measured) -> f64 {
        match self {
            Quantity::Current => m.i_g,
            Quantity::Power => m.p,
            Quantity::Frequency => m.f,
            Quantity::Voltage => m.u,
            Quantity::Rack => m.xi,
            Quantity::MotorCurrent => 0.0,
        }
    }
}

/// A bound of a pick-up setting beyond its being finite and > 0.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Bound {
    /// None.
    Any,
    /// Below 1 (an under-element of a quantity whose rated value is 1).
    BelowOne,
    /// Above 1 (an over-element of a quantity whose rated value is 1).
    AboveOne,
}

/// A pick-up setting: where it is in the settings, its sign and bound, or the rack limit.
#[derive(Clone, Copy, Debug)]
pub enum Pickup {
    /// A setting parameter: its FMU name, its value, the sign that makes it the element's
    /// level (reverse power is set as a magnitude and picks up at −P_rev), its bound.
    Param { name: &'static str, get: fn(&Params) -> f64, sign: f64, bound: Bound },
    /// The engine's rack limit ξ_max less [`RACK_PICKUP_MARGIN`].
    RackLimit,
}

/// A setting parameter: its FMU name and its value in the settings.
pub type Setting = (&'static str, fn(&Params) -> f64);

/// One element of the generator sets' relay: a row of [`SET_RELAYS`].
#[derive(Clone, Copy, Debug)]
pub struct SetRelay {
    /// Function number: the last two digits of its trip code (unique; 10 and 11 are the trip
    /// command and the converters' element).
    pub number: i32,
    /// Name in the log and the report.
    pub name: &'static str,
    /// The measured quantity.
    pub quantity: Quantity,
    /// true: picks up at `x ≥ setting`; false: at `x ≤ setting`.
    pub over: bool,
    /// The pick-up setting.
    pub pickup: Pickup,
    /// The delay parameter: its FMU name and value (s).
    pub delay: Setting,
}

/// A row of the table: see [`SetRelay`].
const fn row(number: i32, name: &'static str, quantity: Quantity, over: bool, pickup: Pickup, delay: Setting) -> SetRelay {
    SetRelay { number, name, quantity, over, pickup, delay }
}

/// A setting parameter of a pick-up.
const fn set(name: &'static str, get: fn(&Params) -> f64, sign: f64, bound: Bound) -> Pickup {
    Pickup::Param { name, get, sign, bound }
}

/// The elements of a generator set's relay, in the order of the event functions and of the
/// discrete state. Adding a relay is adding a row (and its settings to [`Params`] and the
/// variable table, docs/protection.md).
#[rustfmt::skip]
pub const SET_RELAYS: [SetRelay; 9] = {
    use Bound::*;
    use Quantity::*;
    [
        row(1, "over-current I>", Current, true, set("protection.I1_pu", |p| p.i1_pu, 1.0, Any), ("protection.I1_delay", |p| p.i1_delay_s)),
        row(2, "over-current I>>", Current, true, set("protection.I2_pu", |p| p.i2_pu, 1.0, Any), ("protection.I2_delay", |p| p.i2_delay_s)),
        row(3, "overload P>", Power, true, set("protection.P_over_pu", |p| p.p_over_pu, 1.0, Any), ("protection.P_over_delay", |p| p.p_over_delay_s)),
        row(4, "reverse power", Power, false, set("protection.P_rev_pu", |p| p.p_rev_pu, -1.0, Any), ("protection.P_rev_delay", |p| p.p_rev_delay_s)),
        row(5, "under-frequency f<", Frequency, false, set("protection.f_under_pu", |p| p.f_under_pu, 1.0, BelowOne), ("protection.f_under_delay", |p| p.f_under_delay_s)),
        row(6, "over-frequency f>", Frequency, true, set("protection.f_over_pu", |p| p.f_over_pu, 1.0, AboveOne), ("protection.f_over_delay", |p| p.f_over_delay_s)),
        row(7, "under-voltage U<", Voltage, false, set("protection.U_under_pu", |p| p.u_under_pu, 1.0, BelowOne), ("protection.U_under_delay", |p| p.u_under_delay_s)),
        row(8, "over-voltage U>", Voltage, true, set("protection.U_over_pu", |p| p.u_over_pu, 1.0, AboveOne), ("protection.U_over_delay", |p| p.u_over_delay_s)),
        row(9, "diesel overload (rack at its limit)", Rack, true, Pickup::RackLimit, ("protection.rack_delay", |p| p.rack_delay_s)),
    ]
};

/// Number of elements of the generator sets' relay.
pub const N_SET_ELEMENTS: usize = SET_RELAYS.len();

/// A protection function; its number is the last two digits of a trip code: a row of
/// [`SET_RELAYS`], the trip command or the converters' element.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Function(i32);

impl Function {
    /// 10: trip command (input `genset[k].trip_cmd`): a trip imposed from outside the model.
    pub const COMMAND: Function = Function(10);
    /// 11: converter over-current (the drive's own protection).
    pub const CONVERTER_OVER_CURRENT: Function = Function(11);

    /// The function of row `i` of [`SET_RELAYS`].
    pub fn set_relay(i: usize) -> Option<Function> {
        SET_RELAYS.get(i).map(|r| Function(r.number))
    }

    /// The function's number.
    pub fn number(self) -> i32 {
        self.0
    }

    /// From its number, if it is a function.
    pub fn from_number(n: i32) -> Option<Function> {
        let f = Function(n);
        f.known_name().map(|_| f)
    }

    fn known_name(self) -> Option<&'static str> {
        match self {
            Function::COMMAND => Some("trip command"),
            Function::CONVERTER_OVER_CURRENT => Some("converter over-current"),
            Function(n) => SET_RELAYS.iter().find(|r| r.number == n).map(|r| r.name),
        }
    }

    /// A short name for the log and the report.
    pub fn name(self) -> &'static str {
        self.known_name().unwrap_or("unknown function")
    }
}

/// One definite-time element: function, direction, setting and delay.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Element {
    /// The protection function.
    pub function: Function,
    /// The measured quantity.
    pub quantity: Quantity,
    /// true: picks up at `x ≥ setting`; false: at `x ≤ setting`.
    pub over: bool,
    /// Pick-up setting (per unit; signed: reverse power is −P_rev).
    pub setting: f64,
    /// Delay (s).
    pub delay_s: f64,
}

/// The elements of a generator set's relay, the rows of [`SET_RELAYS`] with their settings
/// from `p`; `xi_max` is the engine's rack limit (per unit).
pub fn set_elements(p: &Params, xi_max: f64) -> [Element; N_SET_ELEMENTS] {
    std::array::from_fn(|i| {
        let r = &SET_RELAYS[i];
        let setting = match r.pickup {
            Pickup::Param { get, sign, .. } => sign * get(p),
            Pickup::RackLimit => xi_max - RACK_PICKUP_MARGIN,
        };
        Element { function: Function(r.number), quantity: r.quantity, over: r.over, setting, delay_s: (r.delay.1)(p) }
    })
}

/// The converter element (one per propulsion converter).
pub fn converter_element(p: &Params) -> Element {
    Element { function: Function::CONVERTER_OVER_CURRENT, quantity: Quantity::MotorCurrent, over: true, setting: p.conv_i_pu, delay_s: p.conv_delay_s }
}

/// The quantity element `e` of a set's relay measures.
pub fn quantity(e: &Element, m: &Measured) -> f64 {
    e.quantity.of(m)
}

/// The reset (drop-out) level of an element: `s − (1 − r)|s|` for an over-element,
/// `s + (1 − r)|s|` for an under-element.
pub fn reset_level(e: &Element, reset_ratio: f64) -> f64 {
    let d = (1.0 - reset_ratio) * e.setting.abs();
    if e.over {
        e.setting - d
    } else {
        e.setting + d
    }
}

/// The pick-up event function: `x − level` (over) or `level − x` (under), with `level` the
/// setting while the element is not picked up and the reset level while it is. So
/// `g ≥ 0` means "picked up (or stays so)" and a sign change is a pick-up or a drop-out.
/// NaN-safe: a NaN quantity gives −1 (not picked up).
pub fn pickup_g(e: &Element, reset_ratio: f64, picked: bool, x: f64) -> f64 {
    let level = if picked { reset_level(e, reset_ratio) } else { e.setting };
    let g = if e.over { x - level } else { level - x };
    if g.is_nan() {
        -1.0
    } else {
        g
    }
}

/// State of one definite-time element: picked up, and since when.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Relay {
    /// The element is picked up.
    pub picked: bool,
    /// Pick-up instant t_p (s); meaningful while picked up.
    pub t_pick: f64,
}

/// The timer event function: `t − t_p − delay` while picked up (it crosses 0 when the element
/// operates), −1 while not (no crossing at a pick-up: −1 and −delay have the same sign).
pub fn timer_g(r: &Relay, delay_s: f64, t: f64) -> f64 {
    if r.picked {
        t - r.t_pick - delay_s
    } else {
        -1.0
    }
}

/// What one update of an element did.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Action {
    /// Nothing changed.
    None,
    /// Picked up now.
    PickedUp,
    /// Dropped out now.
    DroppedOut,
    /// Operates now: open the breaker.
    Operate,
}

/// Updates a relay at time `t` with the measured value `x`: operates if it has been picked
/// up for its delay; otherwise picks up (`pickup_g ≥ 0` while not picked up) or drops out
/// (`pickup_g ≤ 0` while picked up, i.e. the quantity has passed the reset level). An element
/// with zero delay operates at its pick-up instant. `active = false` (the unit is off the
/// bus or the protection is switched off) drops the element out.
pub fn update(r: &mut Relay, e: &Element, reset_ratio: f64, t: f64, x: f64, active: bool) -> Action {
    if !active {
        let was = r.picked;
        *r = Relay::default();
        return if was { Action::DroppedOut } else { Action::None };
    }
    let g = pickup_g(e, reset_ratio, r.picked, x);
    if r.picked {
        if timer_g(r, e.delay_s, t) >= 0.0 {
            *r = Relay::default();
            return Action::Operate;
        }
        if g < 0.0 {
            *r = Relay::default();
            return Action::DroppedOut;
        }
        Action::None
    } else if g >= 0.0 {
        if e.delay_s <= 0.0 {
            return Action::Operate;
        }
        *r = Relay { picked: true, t_pick: t };
        Action::PickedUp
    } else {
        Action::None
    }
}

/// Unit number of propulsion converter `j` (0-based) in a trip code: 11, 12.
pub fn converter_unit(j: usize) -> i32 {
    11 + j as i32
}

/// Trip code `100 · unit + function`: units 1 … MAX_SETS are the generator sets, 11 and 12
/// the propulsion converters; e.g. 205 = set 2 under-frequency, 1111 = converter 1
/// over-current.
pub fn trip_code(unit: i32, f: Function) -> i32 {
    100 * unit + f.number()
}

/// Splits a trip code into (unit, function).
pub fn decode(code: i32) -> Option<(i32, Function)> {
    if code <= 0 {
        return None;
    }
    Function::from_number(code % 100).map(|f| (code / 100, f))
}

/// A human-readable name of a unit in a trip code.
pub fn unit_name(unit: i32) -> String {
    match unit {
        u if (1..=MAX_SETS as i32).contains(&u) => format!("generator set {u}"),
        u if (11..11 + N_PROP as i32).contains(&u) => format!("propulsion converter {}", u - 10),
        u => format!("unit {u}"),
    }
}

/// Checks the settings of the table's rows: finite pick-ups > 0 (then each within its
/// bound) and finite delays ≥ 0, then the converters' element `conv` (pick-up, delay).
pub fn validate_settings(p: &Params, conv: [(&'static str, f64); 2]) -> Result<(), ModelError> {
    let bad = |name, value, reason| Err(ModelError::BadParameter { name, value, reason });
    let params = SET_RELAYS.iter().filter_map(|r| match r.pickup {
        Pickup::Param { name, get, bound, .. } => Some((name, get(p), bound)),
        Pickup::RackLimit => None,
    });
    for (name, v, _) in params.clone().chain([(conv[0].0, conv[0].1, Bound::Any)]) {
        if !(v > 0.0 && v.is_finite()) {
            return bad(name, v, "must be finite and > 0");
        }
    }
    for (name, v) in SET_RELAYS.iter().map(|r| (r.delay.0, (r.delay.1)(p))).chain([conv[1]]) {
        non_negative(name, v)?;
    }
    for (name, v, bound) in params {
        match bound {
            Bound::BelowOne if v >= 1.0 => return bad(name, v, "must be < 1"),
            Bound::AboveOne if v <= 1.0 => return bad(name, v, "must be > 1"),
            _ => {}
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn trip_codes_round_trip() {
        let uf = Function::set_relay(4).unwrap();
        assert_eq!(uf.name(), "under-frequency f<");
        assert_eq!(trip_code(2, uf), 205);
        assert_eq!(trip_code(converter_unit(0), Function::CONVERTER_OVER_CURRENT), 1111);
        assert_eq!(decode(205), Some((2, uf)));
        assert_eq!(decode(1211), Some((12, Function::CONVERTER_OVER_CURRENT)));
        assert_eq!(decode(110), Some((1, Function::COMMAND)));
        assert_eq!(decode(0), None);
        assert_eq!(decode(112), None);
        for n in 1..=11 {
            assert_eq!(Function::from_number(n).map(|f| f.number()), Some(n));
        }
        assert_eq!(unit_name(1), "generator set 1");
        assert_eq!(unit_name(12), "propulsion converter 2");
    }

    #[test]
    fn reset_levels_by_hand() {
        let p = Params::default();
        let els = set_elements(&p, 1.1);
        // I> 1.15: resets at 1.15 − 0.02·1.15 = 1.127
        assert!((reset_level(&els[0], 0.98) - 1.127).abs() < 1e-12);
        // reverse power −0.08 (under): resets above −0.08 + 0.02·0.08 = −0.0784
        assert!((reset_level(&els[3], 0.98) + 0.0784).abs() < 1e-12);
        // under-frequency 0.90: resets above 0.90 + 0.018 = 0.918
        assert!((reset_level(&els[4], 0.98) - 0.918).abs() < 1e-12);
        assert!((els[8].setting - (1.1 - RACK_PICKUP_MARGIN)).abs() < 1e-15);
        // g signs
        assert!(pickup_g(&els[4], 0.98, false, 0.91) < 0.0);
        assert!(pickup_g(&els[4], 0.98, false, 0.89) > 0.0);
        assert!(pickup_g(&els[4], 0.98, true, 0.91) > 0.0, "still picked up inside the hysteresis");
        assert!(pickup_g(&els[4], 0.98, true, 0.92) < 0.0);
        assert_eq!(pickup_g(&els[0], 0.98, false, f64::NAN), -1.0);
        assert!((pickup_g(&els[3], 0.98, false, -0.1) - 0.02).abs() < 1e-12);
    }

    #[test]
    fn definite_time_element_sequence() {
        // Under-voltage 0.8 for 2 s: dips to 0.7 at t = 1, recovers to 0.81 at t = 2 (inside
        // the hysteresis: stays picked up), operates at t = 3.
        let p = Params::default();
        let e = set_elements(&p, 1.1)[6];
        let mut r = Relay::default();
        assert_eq!(update(&mut r, &e, 0.98, 0.5, 0.9, true), Action::None);
        assert_eq!(update(&mut r, &e, 0.98, 1.0, 0.7, true), Action::PickedUp);
        assert_eq!(r.t_pick, 1.0);
        assert_eq!(timer_g(&r, e.delay_s, 2.0), -1.0);
        assert_eq!(update(&mut r, &e, 0.98, 2.0, 0.81, true), Action::None);
        assert!(r.picked);
        assert_eq!(update(&mut r, &e, 0.98, 2.999, 0.7, true), Action::None);
        assert_eq!(update(&mut r, &e, 0.98, 3.0, 0.7, true), Action::Operate);
        assert!(!r.picked);
        // A recovery past the reset level (0.816) drops out and restarts the timer.
        let mut r = Relay::default();
        update(&mut r, &e, 0.98, 1.0, 0.7, true);
        assert_eq!(update(&mut r, &e, 0.98, 1.5, 0.82, true), Action::DroppedOut);
        assert_eq!(update(&mut r, &e, 0.98, 1.6, 0.79, true), Action::PickedUp);
        assert_eq!(r.t_pick, 1.6);
        // inactive: drops out
        assert_eq!(update(&mut r, &e, 0.98, 1.7, 0.5, false), Action::DroppedOut);
        // zero delay operates at pick-up
        let z = Element { delay_s: 0.0, ..e };
        let mut r = Relay::default();
        assert_eq!(update(&mut r, &z, 0.98, 1.0, 0.7, true), Action::Operate);
    }

    #[test]
    fn table_rows_are_consistent() {
        // function numbers unique, not those of the trip command and the converters, two digits
        for (i, r) in SET_RELAYS.iter().enumerate() {
            assert!((1..100).contains(&r.number) && r.number != 10 && r.number != 11, "row {i}: number {}", r.number);
            assert!(SET_RELAYS[i + 1..].iter().all(|o| o.number != r.number && o.name != r.name), "row {i} repeated");
            let f = Function::set_relay(i).unwrap();
            assert_eq!(decode(trip_code(2, f)), Some((2, f)));
            assert_eq!(f.name(), r.name);
            // the element's quantity is one the relay of a set measures
            assert_ne!(r.quantity, Quantity::MotorCurrent, "row {i}");
        }
        assert_eq!(Function::set_relay(N_SET_ELEMENTS), None);
    }

    #[test]
    fn elements_follow_the_table_and_the_settings() {
        let p = Params { p_rev_pu: 0.12, f_under_delay_s: 4.5, ..Params::default() };
        let els = set_elements(&p, 1.1);
        let m = Measured { i_g: 1.0, p: 2.0, f: 3.0, u: 4.0, xi: 5.0 };
        let by_name = |n: &str| els[SET_RELAYS.iter().position(|r| r.name == n).unwrap()];
        assert_eq!(by_name("reverse power").setting, -0.12);
        assert!(!by_name("reverse power").over);
        assert_eq!(by_name("under-frequency f<").delay_s, 4.5);
        assert_eq!(quantity(&by_name("over-voltage U>"), &m), 4.0);
        assert_eq!(quantity(&by_name("overload P>"), &m), 2.0);
        assert_eq!(quantity(&by_name("diesel overload (rack at its limit)"), &m), 5.0);
        // a bad setting is refused by the name the table gives it
        let e = validate_settings(&Params { u_under_pu: 1.2, ..p }, [("c", 1.0), ("d", 1.0)]).unwrap_err();
        assert!(e.to_string().contains("protection.U_under_pu"), "{e}");
        let e = validate_settings(&Params { rack_delay_s: -1.0, ..p }, [("c", 1.0), ("d", 1.0)]).unwrap_err();
        assert!(e.to_string().contains("protection.rack_delay"), "{e}");
    }
}
