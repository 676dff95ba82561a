//! The cache of the hull coefficients in use, behind the calculated parameters `effective.*`
//! (docs/mmg.md §5, `model::hull_estimate`).
//!
//! The coefficients in use are a function of the parameters that enter
//! [`hull_estimate::Key`] (`hull.estimate`, `vessel.preset`, the particulars `ship.*`, the
//! propulsion motor's rating, the hull and MMG coefficients as set). Evaluating them runs the
//! whole estimate when `hull.estimate` is true, so they are kept in [`Data::effective`]:
//! * [`Var::set`] empties the cache when the variable set is one of [`affecting`]: exactly the
//!   settable variables whose setter writes into the key (found once from the table itself, see
//!   there); every other set (inputs, the solver's settings, the other parameters) keeps it;
//! * the FMI layer fills it before it reads an `effective.*` (`Instance::get`) and at
//!   `fmi2ExitInitializationMode`, so the 38 getters of one `fmi2GetReal` read stored values
//!   and the estimate runs once per change, not once per read;
//! * a getter that finds it empty (a [`Data`] outside an instance, e.g. in a test) evaluates
//!   the coefficients itself: the value is the same either way, bit for bit.
//!
//! The cache is part of [`Data`], hence of a saved FMU state (`fmi2GetFMUstate` clones it with
//! the parameters it belongs to); a deserialized state starts with it empty.

use std::sync::OnceLock;

use super::{Data, Value, Var, VARIABLES};
use crate::model::ship::hull_estimate::{InUse, Key};
use crate::model::Params;

/// The coefficients in use, once evaluated for the current parameters (`None`: not yet, or a
/// parameter of the key was set since).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Cache(Option<InUse>);

impl Cache {
    /// `f` of the coefficients in use for `p`: the stored ones, or (cache empty) evaluated now.
    pub fn read(&self, p: &Params, f: fn(&InUse) -> f64) -> f64 {
        match &self.0 {
            Some(u) => f(u),
            None => f(&InUse::of(p)),
        }
    }

    /// Evaluates and stores the coefficients in use for `p` if the cache is empty.
    pub fn fill(&mut self, p: &Params) {
        if self.0.is_none() {
            self.0 = Some(InUse::of(p));
        }
    }

    /// Empties the cache (a parameter of the key changed).
    pub fn clear(&mut self) {
        self.0 = None;
    }

    /// Are the coefficients stored?
    pub fn is_filled(&self) -> bool {
        self.0.is_some()
    }
}

/// Does setting `v` change what the coefficients in use depend on (`v` is one of [`affecting`])?
pub fn affects(v: &Var) -> bool {
    affecting().binary_search(&v.vr).is_ok()
}

/// The value references, sorted, of the settable variables whose setter writes into
/// [`Key`]. Found once per process from the table: each settable variable is set, with its
/// raw setter ([`Var::write`]), from its start value to another one on the model's defaults,
/// and it affects the key or it does not. This is exact because a setter writes its value into
/// one field of [`Data`] (`setter_writes_the_field_the_getter_reads`, variables/tests.rs), so
/// any other value changes that field; `vessel.preset` replaces the parameters and so changes
/// the key. (The setters therefore must not call [`Var::set`], which asks this list.)
///
/// The list is kept in a fixed array in the library's static memory, not on the heap: a host
/// that unloads the library (dlclose) would otherwise lose a heap block held by a global at
/// every load (docs/fmi-reference.md, "Memory").
pub fn affecting() -> &'static [u32] {
    static AFFECTING: OnceLock<([u32; VARIABLES.len()], usize)> = OnceLock::new();
    let (vrs, n) = AFFECTING.get_or_init(|| {
        let d0 = Data::default();
        let k0 = Key::of(&d0.params);
        let mut vrs = [0u32; VARIABLES.len()];
        let mut n = 0;
        for v in VARIABLES.iter().filter(|v| v.is_settable()) {
            let mut d = d0;
            v.write(&mut d, other(v.get(&d0)));
            if Key::of(&d.params) != k0 {
                vrs[n] = v.vr;
                n += 1;
            }
        }
        (vrs, n)
    });
    &vrs[..*n]
}

/// A value of the same type other than `x`.
fn other(x: Value) -> Value {
    match x {
        Value::Real(r) => Value::Real(r + r.abs().max(1.0)),
        Value::Integer(i) => Value::Integer(if i == i32::MAX { i - 1 } else { i + 1 }),
        Value::Boolean(b) => Value::Boolean(!b),
    }
}

#[cfg(test)]
mod tests {
    use super::super::{find_by_name, Causality};
    use super::*;
    use crate::model::ship::hull_estimate;

    /// Every `effective.*` of `d`, as bits.
    fn effective_bits(d: &Data) -> Vec<u64> {
        effective_vars().map(|v| real(v.get(d)).to_bits()).collect()
    }

    fn effective_vars() -> impl Iterator<Item = &'static Var> {
        VARIABLES.iter().filter(|v| v.name.starts_with("effective."))
    }

    fn real(x: Value) -> f64 {
        match x {
            Value::Real(r) => r,
            other => panic!("not a Real: {other:?}"),
        }
    }

    fn set(d: &mut Data, name: &str, x: Value) {
        assert!(find_by_name(name).expect(name).set(d, x), "{name}");
    }

    /// The configurations of the tests: the defaults, the estimate on, the estimate on with
    /// a user's coefficient and other particulars, KVLCC2 with the estimate, refused particulars.
    fn configurations() -> Vec<Data> {
        let mut out = vec![Data::default()];
        let mut d = Data::default();
        set(&mut d, "hull.estimate", Value::Boolean(true));
        out.push(d);
        set(&mut d, "hull.C65", Value::Real(0.123));
        set(&mut d, "ship.B", Value::Real(14.0));
        set(&mut d, "mmg.m_y", Value::Real(-0.0));
        out.push(d);
        let mut k = Data::default();
        set(&mut k, "vessel.preset", Value::Integer(1));
        set(&mut k, "hull.estimate", Value::Boolean(true));
        out.push(k);
        set(&mut k, "ship.displacement", Value::Real(1.0)); // C_B far below any hull: refused
        out.push(k);
        out
    }

    #[test]
    fn the_stored_values_are_bit_for_bit_those_of_the_estimate_per_read() {
        for (i, d) in configurations().into_iter().enumerate() {
            assert!(!d.effective.is_filled());
            // the value of the getters before the cache: the parameter's own getter on the
            // parameters that hull_estimate::effective gives
            let used = Data { params: hull_estimate::effective(&d.params), ..d };
            let want: Vec<u64> = effective_vars()
                .map(|v| real(find_by_name(&v.name["effective.".len()..]).expect(v.name).get(&used)).to_bits())
                .collect();
            assert_eq!(effective_bits(&d), want, "configuration {i}, cache empty");
            let mut filled = d;
            filled.effective.fill(&filled.params);
            assert!(filled.effective.is_filled());
            assert_eq!(effective_bits(&filled), want, "configuration {i}, cache filled");
        }
    }

    #[test]
    fn exactly_the_setters_of_the_key_empty_the_cache() {
        let names: Vec<&str> = affecting().iter().map(|&vr| super::super::find(vr).expect("vr").name).collect();
        for n in ["hull.estimate", "vessel.preset", "ship.L", "ship.B", "ship.draft", "ship.displacement", "ship.v0", "hull.C66", "mmg.N_rrr"] {
            assert!(names.contains(&n), "{n} missing from {names:?}");
        }
        for v in VARIABLES.iter().filter(|v| v.is_settable()) {
            let mut d = Data::default();
            d.effective.fill(&d.params);
            let x = other(v.get(&d));
            assert!(v.set(&mut d, x));
            let key_changed = Key::of(&d.params) != Key::of(&Data::default().params);
            assert_eq!(!d.effective.is_filled(), key_changed, "{}", v.name);
            assert_eq!(affects(v), key_changed, "{}", v.name);
            if v.causality == Causality::Input {
                assert!(!affects(v), "{}", v.name);
            }
        }
        // a set to the value it has empties it too: the rule is by variable, not by value (so a
        // set of -0.0 over 0.0, equal as numbers, cannot leave the old sign stored)
        let mut d = Data::default();
        d.effective.fill(&d.params);
        let l = d.params.ship.length;
        set(&mut d, "ship.L", Value::Real(l));
        assert!(!d.effective.is_filled());
    }
}
