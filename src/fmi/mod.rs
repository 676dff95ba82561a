//! The FMI 2.0 Co-Simulation and Model Exchange layer: the C API, the state machine, logging and the one
//! variable table from which both `modelDescription.xml` and the value-reference dispatch
//! are produced. It maps the API onto the model and holds no physics.
//!
//! * [`variables`] — the variable table (names, value references, roles, units, accessors);
//! * [`xml`] — `modelDescription.xml` from the table (quick-xml);
//! * [`state`] — the standard's state machine: `ModelState` and the `allowed` table;
//! * [`logging`] — log categories and the host's logger;
//! * [`instance`] — one instance: the safe methods behind the entry points;
//! * [`registry`] — the handles of instances and FMU states, checked before every use;
//! * [`snapshot`] — saved and serialized FMU states;
//! * [`stepping`] — the work bound of one `fmi2DoStep` and the canonical step length;
//! * [`me`] — Model Exchange: states, derivatives, event indicators, the discrete update;
//! * [`export`] — the 44 `extern "C"` functions, each a thin wrapper.
//!
//! # The GUID
//! [`guid`] is derived from the variable table and is the same in `modelDescription.xml`
//! and in the binary, because both call the same function of the same compiled table: a
//! 128-bit FNV-1a hash of the model identifier, the FMU-state format version, the number of
//! continuous states and, for every variable, its value reference, name, type, causality,
//! variability, initial, unit, display unit, min, max and start value (descriptions are left
//! out: they do not change the interface). It therefore changes exactly when the interface
//! changes, with nothing to bump by hand. It is printed as a UUID of version 8 (RFC 9562,
//! "custom") in braces.

pub mod clamps;
pub mod estimate_log;
pub mod export;
pub mod instance;
pub mod logging;
pub mod me;
pub mod registry;
pub mod preset;
pub mod snapshot;
pub mod stepping;
pub mod supply_log;
pub mod state;
pub mod types;
pub mod osp;
pub mod variables;
pub mod vessel_file;
pub mod xml;

pub use export::*;
pub use instance::Instance;
pub use state::{allowed, Function, Interface, ModelState};
pub use types::Status;

use variables::{Value, VARIABLES};

/// `modelIdentifier`: the binary is `binaries/linux64/ElectricShip.so`.
pub const MODEL_IDENTIFIER: &str = "ElectricShip";

/// FNV-1a over 128 bits, fed with length-prefixed fields.
struct Fnv128(u128);

impl Fnv128 {
    const OFFSET: u128 = 0x6c62_272e_07bb_0142_62b8_2175_6295_c58d;
    const PRIME: u128 = 0x0000_0000_0100_0000_0000_0000_0000_013b;
    fn bytes(&mut self, b: &[u8]) {
        for x in (b.len() as u64).to_le_bytes().iter().chain(b) {
            self.0 ^= u128::from(*x);
            self.0 = self.0.wrapping_mul(Self::PRIME);
        }
    }
    fn str(&mut self, s: &str) {
        self.bytes(s.as_bytes());
    }
    fn opt_str(&mut self, s: Option<&str>) {
        self.str(s.unwrap_or("\u{0}none"));
    }
    fn opt_f64(&mut self, x: Option<f64>) {
        match x {
            Some(x) => self.bytes(&x.to_bits().to_le_bytes()),
            None => self.bytes(&[]),
        }
    }
}

/// The GUID of this FMU (see the module documentation), computed once per process. Only
/// its 128 bits are kept, in the library's static memory, not a heap `String`: a host that
/// unloads the library (dlclose, as fmpy does after every simulation) would lose a heap block
/// held by a global (docs/fmi-reference.md, "Memory").
pub fn guid() -> String {
    static GUID: std::sync::OnceLock<u128> = std::sync::OnceLock::new();
    format_guid(*GUID.get_or_init(compute_guid))
}

/// The braced text form `{xxxxxxxx-xxxx-xxxx-xxxx-xxxxxxxxxxxx}` of a GUID's bits.
fn format_guid(x: u128) -> String {
    let s = format!("{x:032x}");
    format!("{{{}-{}-{}-{}-{}}}", &s[0..8], &s[8..12], &s[12..16], &s[16..20], &s[20..32])
}

fn compute_guid() -> u128 {
    let mut h = Fnv128(Fnv128::OFFSET);
    h.str(MODEL_IDENTIFIER);
    h.bytes(&snapshot::FORMAT_VERSION.to_le_bytes());
    h.bytes(&(crate::model::N_STATES as u64).to_le_bytes());
    for v in VARIABLES {
        h.bytes(&v.vr.to_le_bytes());
        h.str(v.name);
        h.str(v.kind().as_str());
        h.str(v.causality.as_str());
        h.str(v.variability.as_str());
        h.opt_str(v.initial.map(|i| i.as_str()));
        h.opt_str(v.unit);
        h.opt_str(v.display_unit);
        h.opt_f64(v.min);
        h.opt_f64(v.max);
        match v.start() {
            Some(Value::Real(x)) => h.bytes(&x.to_bits().to_le_bytes()),
            Some(Value::Integer(i)) => h.bytes(&i.to_le_bytes()),
            Some(Value::Boolean(b)) => h.bytes(&[u8::from(b)]),
            None => h.bytes(&[]),
        }
    }
    // UUID version 8 (custom) and the RFC 9562 variant.
    let mut x = h.0;
    x &= !(0xf_u128 << 76);
    x |= 0x8_u128 << 76;
    x &= !(0x3_u128 << 62);
    x |= 0x2_u128 << 62;
    x
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn guid_is_a_braced_version_8_uuid_and_stable() {
        let g = guid();
        assert_eq!(g.len(), 38);
        assert!(g.starts_with('{') && g.ends_with('}'));
        let parts: Vec<&str> = g[1..37].split('-').collect();
        assert_eq!(parts.iter().map(|p| p.len()).collect::<Vec<_>>(), vec![8, 4, 4, 4, 12]);
        assert!(parts[2].starts_with('8'));
        assert!(matches!(parts[3].chars().next(), Some('8' | '9' | 'a' | 'b')));
        assert_eq!(g, guid());
    }

    #[test]
    fn fnv128_of_nothing_is_the_offset_basis() {
        // FNV-1a-128 of zero bytes is its offset basis (the published constant).
        let h = Fnv128(Fnv128::OFFSET);
        assert_eq!(h.0, 0x6c62272e07bb014262b821756295c58d);
        // One step by hand: (offset ^ 0x61) * prime, for the byte 'a' without length prefix.
        let mut g = Fnv128(Fnv128::OFFSET);
        g.0 ^= 0x61;
        g.0 = g.0.wrapping_mul(Fnv128::PRIME);
        // FNV-1a-128("a") = d228cb696f1a8caf78912b704e4a8964 (published test vector).
        assert_eq!(g.0, 0xd228cb696f1a8caf78912b704e4a8964);
    }
}
