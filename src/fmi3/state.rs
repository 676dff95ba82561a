//! The FMI 3.0 Co-Simulation state machine (FMI 3.0.2 §4.2, without Event Mode: the FMU
//! declares `hasEventMode="false"`, so `fmi3ExitInitializationMode` leads straight to Step
//! Mode) over the states of the shared instance (`crate::fmi::ModelState`):
//!
//! | FMI 3.0 state | instance state |
//! |---|---|
//! | Instantiated | `Instantiated` |
//! | Initialization Mode | `InitializationMode` |
//! | Step Mode | `StepComplete` |
//! | Terminated | `Terminated` |
//! | (after fmi3Error / fmi3Fatal) | `Error` / `Fatal` |
//!
//! Configuration, Reconfiguration, Event, Intermediate Update and Clock Activation Mode are
//! never entered (no structural parameters, no event mode, no intermediate update, no clocks).
//! `StepFailed` arises only from a deserialized FMI 2.0 state (the two share one format);
//! there it is treated like the Reference FMUs' "StepDiscarded": terminate, reset, get, save
//! and restore. Each entry point is a [`Call`]: its C name and the states it is allowed in,
//! the same masks as the Modelica Reference FMUs' `fmi3Functions.c` restricted to these
//! states, with the FMI 2.0 layer's extension that `fmi3FreeInstance` is accepted in every
//! state (also `Fatal`: the memory can always be released).

use crate::fmi::ModelState;

/// One FMI 3.0 function: its name and the states in which it may be called.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Call {
    /// The C name (`fmi3DoStep`, …).
    pub name: &'static str,
    /// Bit mask over [`ModelState`] ([`bit`]).
    pub states: u16,
}

impl Call {
    /// May this function be called in state `s`?
    pub fn allowed(self, s: ModelState) -> bool {
        self.states & bit(s) != 0
    }
    /// The same states under another name (the getters and setters of the types without
    /// variables, and the functions not provided, share their rows).
    pub const fn named(self, name: &'static str) -> Call {
        Call { name, states: self.states }
    }
}

/// FMI 3.0's name of a state, for messages (a state FMI 3.0 Co-Simulation has no name for:
/// the FMI 2.0 name).
pub fn name(s: ModelState) -> &'static str {
    match s {
        ModelState::Instantiated => "Instantiated",
        ModelState::InitializationMode => "Initialization Mode",
        ModelState::StepComplete => "Step Mode",
        ModelState::StepFailed => "Step Discarded (an FMI 2.0 state's stepFailed)",
        ModelState::Terminated => "Terminated",
        ModelState::Error => "error (after fmi3Error)",
        ModelState::Fatal => "fatal (after fmi3Fatal)",
        other => other.name(),
    }
}

/// Can an FMI 3.0 Co-Simulation instance be in state `s`? (A deserialized FMU state in
/// another, e.g. of an FMI 2.0 Model Exchange instance, is refused.)
pub fn admits(s: ModelState) -> bool {
    LIVE & bit(s) != 0
}

/// The bit of a state in a mask.
pub const fn bit(s: ModelState) -> u16 {
    1 << s.code()
}

const INST: u16 = bit(ModelState::Instantiated);
const INIT: u16 = bit(ModelState::InitializationMode);
const STEP: u16 = bit(ModelState::StepComplete);
const FAILED: u16 = bit(ModelState::StepFailed);
const TERM: u16 = bit(ModelState::Terminated);
const ERROR: u16 = bit(ModelState::Error);
const FATAL: u16 = bit(ModelState::Fatal);

/// Every state but `Fatal` (the standard: after fmi3Fatal nothing may be called).
const LIVE: u16 = INST | INIT | STEP | FAILED | TERM | ERROR;

/// `fmi3SetDebugLogging`.
pub const SET_DEBUG_LOGGING: Call = Call { name: "fmi3SetDebugLogging", states: LIVE };
/// `fmi3FreeInstance` (every state: see the module documentation).
pub const FREE_INSTANCE: Call = Call { name: "fmi3FreeInstance", states: LIVE | FATAL };
/// `fmi3EnterInitializationMode`.
pub const ENTER_INITIALIZATION_MODE: Call = Call { name: "fmi3EnterInitializationMode", states: INST };
/// `fmi3ExitInitializationMode`.
pub const EXIT_INITIALIZATION_MODE: Call = Call { name: "fmi3ExitInitializationMode", states: INIT };
/// `fmi3Terminate`.
pub const TERMINATE: Call = Call { name: "fmi3Terminate", states: STEP | FAILED };
/// `fmi3Reset`.
pub const RESET: Call = Call { name: "fmi3Reset", states: LIVE };
/// `fmi3Get{Type}` (Reference FMUs: also in Instantiated; here also in the error state, for
/// diagnostics, as in the FMI 2.0 layer).
pub const GET: Call = Call { name: "fmi3Get", states: INST | INIT | STEP | FAILED | TERM | ERROR };
/// `fmi3Set{Type}`.
pub const SET: Call = Call { name: "fmi3Set", states: INST | INIT | STEP };
/// The FMU-state functions.
pub const FMU_STATE: Call = Call { name: "fmi3FMUState", states: LIVE };
/// `fmi3DoStep`.
pub const DO_STEP: Call = Call { name: "fmi3DoStep", states: STEP };
/// A function this FMU does not provide: refused (fmi3Error, logged) in every live state.
pub const NOT_PROVIDED: Call = Call { name: "fmi3", states: LIVE };

#[cfg(test)]
mod tests {
    use super::*;
    use crate::fmi::state::ALL_STATES;

    fn states(c: Call) -> Vec<ModelState> {
        ALL_STATES.iter().copied().filter(|s| c.allowed(*s)).collect()
    }

    #[test]
    fn rows_match_the_standard() {
        use ModelState::*;
        assert_eq!(states(DO_STEP), vec![StepComplete]);
        assert_eq!(states(ENTER_INITIALIZATION_MODE), vec![Instantiated]);
        assert_eq!(states(EXIT_INITIALIZATION_MODE), vec![InitializationMode]);
        assert_eq!(states(SET), vec![Instantiated, InitializationMode, StepComplete]);
        assert_eq!(states(TERMINATE), vec![StepComplete, StepFailed]);
        assert!(!GET.allowed(Fatal) && GET.allowed(Terminated) && GET.allowed(Error));
        assert!(!RESET.allowed(Fatal) && RESET.allowed(Error));
        assert!(FREE_INSTANCE.allowed(Fatal));
        // nothing but fmi3FreeInstance in Fatal, nothing at all without an instance
        for c in [SET_DEBUG_LOGGING, ENTER_INITIALIZATION_MODE, EXIT_INITIALIZATION_MODE, TERMINATE, RESET, GET, SET, FMU_STATE, DO_STEP, NOT_PROVIDED] {
            assert!(!c.allowed(Fatal), "{}", c.name);
            assert!(!c.allowed(StartAndEnd), "{}", c.name);
        }
        assert_eq!(GET.named("fmi3GetFloat32").states, GET.states);
        // a deserialized state must be one of these machine's states
        let admitted: Vec<ModelState> = ALL_STATES.iter().copied().filter(|s| admits(*s)).collect();
        assert_eq!(admitted, vec![Instantiated, InitializationMode, StepComplete, StepFailed, Terminated, Error]);
        assert_eq!(name(StepComplete), "Step Mode");
        assert_eq!(name(StepInProgress), "stepInProgress", "no FMI 3.0 name: the FMI 2.0 one");
    }
}
