//! The state machines of an FMI 2.0 Co-Simulation slave (FMI 2.0.4 §4.2.4, "State Machine of
//! Calling Sequence from Master to Slave") and of a Model Exchange model (§3.2.3, "State
//! Machine of Calling Sequence"), as one enum of states and one table of the states in which
//! each function may be called. The two machines share Instantiated, InitializationMode,
//! Terminated, Error and Fatal; a Co-Simulation instance never enters EventMode or
//! ContinuousTimeMode, a Model Exchange instance never stepComplete and its kin, and
//! [`Function::interface`] says which interface a function belongs to (the entry points refuse
//! a function of the other one). Every entry point consults [`allowed`] first; the table rows
//! are those of the standard (the same masks as the Modelica Reference-FMUs'
//! `fmi2Functions.c`), with two documented extensions: `fmi2FreeInstance` is also accepted
//! in the `Fatal` state, so that a host can always release the memory, and `fmi2SetInteger` /
//! `fmi2SetBoolean` in continuous-time mode, where a discrete input may be set to the value it
//! has and a change is not made (`fmi2Warning`; `me.rs`: fmpy's CVode root function sets every
//! input at every call).

/// The states of a slave instance (`StartAndEnd` is "no instance": `fmi2Instantiate` is
/// the only function that does not take one).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum ModelState {
    /// Before `fmi2Instantiate` / after `fmi2FreeInstance`.
    StartAndEnd,
    /// After `fmi2Instantiate` or `fmi2Reset`: parameters and start values can be set.
    Instantiated,
    /// Between `fmi2EnterInitializationMode` and `fmi2ExitInitializationMode`.
    InitializationMode,
    /// Initialized, at a communication point: `fmi2DoStep` may be called.
    StepComplete,
    /// An asynchronous step is running. Never entered: `canRunAsynchronuously="false"`.
    StepInProgress,
    /// `fmi2DoStep` returned `fmi2Discard`: the slave stopped inside the step.
    StepFailed,
    /// An asynchronous step was cancelled. Never entered (no asynchronous steps).
    StepCanceled,
    /// After `fmi2Terminate`.
    Terminated,
    /// A call returned `fmi2Error`.
    Error,
    /// A call returned `fmi2Fatal`.
    Fatal,
    /// Model Exchange: event mode (after `fmi2ExitInitializationMode` and
    /// `fmi2EnterEventMode`): the discrete state is updated by `fmi2NewDiscreteStates`.
    EventMode,
    /// Model Exchange: continuous-time mode (after `fmi2EnterContinuousTimeMode`): the host
    /// integrates the continuous states.
    ContinuousTimeMode,
}

impl ModelState {
    /// The standard's name of the state.
    pub fn name(self) -> &'static str {
        match self {
            ModelState::StartAndEnd => "startAndEnd",
            ModelState::Instantiated => "instantiated",
            ModelState::InitializationMode => "initializationMode",
            ModelState::StepComplete => "stepComplete",
            ModelState::StepInProgress => "stepInProgress",
            ModelState::StepFailed => "stepFailed",
            ModelState::StepCanceled => "stepCanceled",
            ModelState::Terminated => "terminated",
            ModelState::Error => "error",
            ModelState::Fatal => "fatal",
            ModelState::EventMode => "eventMode",
            ModelState::ContinuousTimeMode => "continuousTimeMode",
        }
    }

    /// A one-byte code for the serialized FMU state.
    pub const fn code(self) -> u8 {
        match self {
            ModelState::StartAndEnd => 0,
            ModelState::Instantiated => 1,
            ModelState::InitializationMode => 2,
            ModelState::StepComplete => 3,
            ModelState::StepInProgress => 4,
            ModelState::StepFailed => 5,
            ModelState::StepCanceled => 6,
            ModelState::Terminated => 7,
            ModelState::Error => 8,
            ModelState::Fatal => 9,
            ModelState::EventMode => 10,
            ModelState::ContinuousTimeMode => 11,
        }
    }

    /// Inverse of [`ModelState::code`].
    pub fn from_code(c: u8) -> Option<ModelState> {
        ALL_STATES.iter().copied().find(|s| s.code() == c)
    }
}

/// Every state, in the order of the standard's table columns.
pub const ALL_STATES: [ModelState; 12] = [
    ModelState::StartAndEnd,
    ModelState::Instantiated,
    ModelState::InitializationMode,
    ModelState::StepComplete,
    ModelState::StepInProgress,
    ModelState::StepFailed,
    ModelState::StepCanceled,
    ModelState::Terminated,
    ModelState::Error,
    ModelState::Fatal,
    ModelState::EventMode,
    ModelState::ContinuousTimeMode,
];

/// Declares [`Function`], [`ALL_FUNCTIONS`] and [`Function::name`] from one list, so that the
/// three cannot disagree.
macro_rules! functions {
    ($($v:ident => $c:literal),+ $(,)?) => {
        /// The FMI 2.0 common, Co-Simulation and Model Exchange functions.
        #[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
        #[allow(missing_docs)]
        pub enum Function {
            $($v),+
        }

        /// All 44 functions.
        pub const ALL_FUNCTIONS: [Function; 44] = [$(Function::$v),+];

        impl Function {
            /// The C name (`fmi2DoStep`, …).
            pub fn name(self) -> &'static str {
                match self {
                    $(Function::$v => $c),+
                }
            }
        }
    };
}

functions! {
    GetTypesPlatform => "fmi2GetTypesPlatform",
    GetVersion => "fmi2GetVersion",
    SetDebugLogging => "fmi2SetDebugLogging",
    Instantiate => "fmi2Instantiate",
    FreeInstance => "fmi2FreeInstance",
    SetupExperiment => "fmi2SetupExperiment",
    EnterInitializationMode => "fmi2EnterInitializationMode",
    ExitInitializationMode => "fmi2ExitInitializationMode",
    Terminate => "fmi2Terminate",
    Reset => "fmi2Reset",
    GetReal => "fmi2GetReal",
    GetInteger => "fmi2GetInteger",
    GetBoolean => "fmi2GetBoolean",
    GetString => "fmi2GetString",
    SetReal => "fmi2SetReal",
    SetInteger => "fmi2SetInteger",
    SetBoolean => "fmi2SetBoolean",
    SetString => "fmi2SetString",
    GetFMUstate => "fmi2GetFMUstate",
    SetFMUstate => "fmi2SetFMUstate",
    FreeFMUstate => "fmi2FreeFMUstate",
    SerializedFMUstateSize => "fmi2SerializedFMUstateSize",
    SerializeFMUstate => "fmi2SerializeFMUstate",
    DeSerializeFMUstate => "fmi2DeSerializeFMUstate",
    GetDirectionalDerivative => "fmi2GetDirectionalDerivative",
    SetRealInputDerivatives => "fmi2SetRealInputDerivatives",
    GetRealOutputDerivatives => "fmi2GetRealOutputDerivatives",
    DoStep => "fmi2DoStep",
    CancelStep => "fmi2CancelStep",
    GetStatus => "fmi2GetStatus",
    GetRealStatus => "fmi2GetRealStatus",
    GetIntegerStatus => "fmi2GetIntegerStatus",
    GetBooleanStatus => "fmi2GetBooleanStatus",
    GetStringStatus => "fmi2GetStringStatus",
    EnterEventMode => "fmi2EnterEventMode",
    NewDiscreteStates => "fmi2NewDiscreteStates",
    EnterContinuousTimeMode => "fmi2EnterContinuousTimeMode",
    CompletedIntegratorStep => "fmi2CompletedIntegratorStep",
    SetTime => "fmi2SetTime",
    SetContinuousStates => "fmi2SetContinuousStates",
    GetDerivatives => "fmi2GetDerivatives",
    GetEventIndicators => "fmi2GetEventIndicators",
    GetContinuousStates => "fmi2GetContinuousStates",
    GetNominalsOfContinuousStates => "fmi2GetNominalsOfContinuousStates",
}

/// The interface a function belongs to.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Interface {
    /// Both (`fmi2Instantiate`, the getters and setters, the FMU state …).
    Common,
    /// Co-Simulation only (`fmi2DoStep`, the status inquiries, the input and output derivatives).
    CoSimulation,
    /// Model Exchange only (`fmi2SetTime`, `fmi2GetDerivatives` …).
    ModelExchange,
}

impl Interface {
    /// The standard's element name (`CoSimulation`, `ModelExchange`); "common" for both.
    pub fn name(self) -> &'static str {
        match self {
            Interface::Common => "common",
            Interface::CoSimulation => "CoSimulation",
            Interface::ModelExchange => "ModelExchange",
        }
    }

    /// May an instance of this interface be in state `s`? (Each machine's own states.)
    pub fn admits(self, s: ModelState) -> bool {
        use ModelState::*;
        match s {
            EventMode | ContinuousTimeMode => self == Interface::ModelExchange,
            StepComplete | StepInProgress | StepFailed | StepCanceled => self == Interface::CoSimulation,
            _ => true,
        }
    }
}

impl Function {
    /// The interface of the function.
    pub fn interface(self) -> Interface {
        use Function::*;
        match self {
            SetRealInputDerivatives | GetRealOutputDerivatives | DoStep | CancelStep | GetStatus | GetRealStatus
            | GetIntegerStatus | GetBooleanStatus | GetStringStatus => Interface::CoSimulation,
            EnterEventMode | NewDiscreteStates | EnterContinuousTimeMode | CompletedIntegratorStep | SetTime
            | SetContinuousStates | GetDerivatives | GetEventIndicators | GetContinuousStates
            | GetNominalsOfContinuousStates => Interface::ModelExchange,
            _ => Interface::Common,
        }
    }
}

// Bit masks over the states, one bit per state (the columns of the standard's table).
const START: u16 = 1 << 0;
const INST: u16 = 1 << 1;
const INIT: u16 = 1 << 2;
const COMPLETE: u16 = 1 << 3;
const IN_PROGRESS: u16 = 1 << 4;
const FAILED: u16 = 1 << 5;
const CANCELED: u16 = 1 << 6;
const TERMINATED: u16 = 1 << 7;
const ERROR: u16 = 1 << 8;
const FATAL: u16 = 1 << 9;
const EVENT: u16 = 1 << 10;
const CONT: u16 = 1 << 11;

fn bit(s: ModelState) -> u16 {
    match s {
        ModelState::StartAndEnd => START,
        ModelState::Instantiated => INST,
        ModelState::InitializationMode => INIT,
        ModelState::StepComplete => COMPLETE,
        ModelState::StepInProgress => IN_PROGRESS,
        ModelState::StepFailed => FAILED,
        ModelState::StepCanceled => CANCELED,
        ModelState::Terminated => TERMINATED,
        ModelState::Error => ERROR,
        ModelState::Fatal => FATAL,
        ModelState::EventMode => EVENT,
        ModelState::ContinuousTimeMode => CONT,
    }
}

/// The row of the standard's table for `f`: the states in which `f` may be called.
fn mask(f: Function) -> u16 {
    use Function::*;
    // The states of an initialized slave that are not "in progress", and of an initialized model.
    const SLAVE_INITIALIZED: u16 = COMPLETE | FAILED | CANCELED | TERMINATED;
    const MODEL: u16 = EVENT | CONT;
    match f {
        GetTypesPlatform | GetVersion => START
            | INST
            | INIT
            | MODEL
            | COMPLETE
            | IN_PROGRESS
            | FAILED
            | CANCELED
            | TERMINATED
            | ERROR
            | FATAL,
        SetDebugLogging => INST | INIT | MODEL | COMPLETE | IN_PROGRESS | FAILED | CANCELED | TERMINATED | ERROR,
        Instantiate => START,
        // Extension: Fatal too, so that the memory can always be released.
        FreeInstance => INST | INIT | MODEL | SLAVE_INITIALIZED | ERROR | FATAL,
        SetupExperiment | EnterInitializationMode => INST,
        ExitInitializationMode => INIT,
        Terminate => MODEL | COMPLETE | FAILED,
        Reset => INST | INIT | MODEL | SLAVE_INITIALIZED | ERROR,
        GetReal | GetInteger | GetBoolean | GetString => INIT | MODEL | SLAVE_INITIALIZED | ERROR,
        // continuous-time mode: the standard's table has SetReal for continuous inputs only and
        // no SetInteger/SetBoolean; extension: a discrete input set to its own value there is
        // fmi2OK, a change is not made (fmi2Warning; `me.rs`), because fmpy's CVode root
        // function sets every input at every call
        SetReal | SetInteger | SetBoolean => INST | INIT | MODEL | COMPLETE,
        SetString => INST | INIT | EVENT | COMPLETE,
        GetFMUstate | SetFMUstate | FreeFMUstate | SerializedFMUstateSize | SerializeFMUstate
        | DeSerializeFMUstate => INST | INIT | MODEL | SLAVE_INITIALIZED | ERROR,
        GetDirectionalDerivative => INIT | MODEL | SLAVE_INITIALIZED | ERROR,
        SetRealInputDerivatives => INST | INIT | COMPLETE,
        GetRealOutputDerivatives => SLAVE_INITIALIZED | ERROR,
        DoStep => COMPLETE,
        CancelStep => IN_PROGRESS,
        GetStatus | GetRealStatus | GetIntegerStatus | GetBooleanStatus | GetStringStatus => {
            COMPLETE | IN_PROGRESS | FAILED | TERMINATED
        }
        EnterEventMode => MODEL,
        NewDiscreteStates | EnterContinuousTimeMode => EVENT,
        CompletedIntegratorStep | SetContinuousStates => CONT,
        SetTime => MODEL,
        GetEventIndicators | GetContinuousStates => INIT | MODEL | TERMINATED | ERROR,
        GetDerivatives => MODEL | TERMINATED | ERROR,
        GetNominalsOfContinuousStates => INST | MODEL | TERMINATED | ERROR,
    }
}

/// May `f` be called in state `s`?
pub fn allowed(f: Function, s: ModelState) -> bool {
    mask(f) & bit(s) != 0
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn codes_round_trip_and_are_distinct() {
        for (i, s) in ALL_STATES.iter().enumerate() {
            assert_eq!(ModelState::from_code(s.code()), Some(*s));
            assert_eq!(s.code() as usize, i);
        }
        assert_eq!(ModelState::from_code(12), None);
    }

    #[test]
    fn function_names_are_distinct_and_prefixed() {
        let mut names: Vec<&str> = ALL_FUNCTIONS.iter().map(|f| f.name()).collect();
        names.sort();
        names.dedup();
        assert_eq!(names.len(), 44);
        assert!(names.iter().all(|n| n.starts_with("fmi2")));
    }

    /// Spot checks against the standard's table, cell by cell.
    #[test]
    fn table_matches_the_standard() {
        use Function::*;
        use ModelState::*;
        // DoStep only in stepComplete.
        let do_step: Vec<ModelState> = ALL_STATES.iter().copied().filter(|s| allowed(DoStep, *s)).collect();
        assert_eq!(do_step, vec![StepComplete]);
        // Setters: instantiated, initializationMode, stepComplete (and Model Exchange's modes).
        let set: Vec<ModelState> = ALL_STATES.iter().copied().filter(|s| allowed(SetReal, *s)).collect();
        assert_eq!(set, vec![Instantiated, InitializationMode, StepComplete, EventMode, ContinuousTimeMode]);
        // Getters: not in instantiated, not in stepInProgress, yes in error.
        assert!(!allowed(GetReal, Instantiated));
        assert!(!allowed(GetReal, StepInProgress));
        assert!(allowed(GetReal, Error));
        assert!(!allowed(GetReal, Fatal));
        // Terminate: stepComplete and stepFailed only (and Model Exchange's two modes).
        let term: Vec<ModelState> = ALL_STATES.iter().copied().filter(|s| allowed(Terminate, *s)).collect();
        assert_eq!(term, vec![StepComplete, StepFailed, EventMode, ContinuousTimeMode]);
        // After Fatal only FreeInstance (and the two instance-free inquiries).
        let in_fatal: Vec<Function> = ALL_FUNCTIONS.iter().copied().filter(|f| allowed(*f, Fatal)).collect();
        assert_eq!(in_fatal, vec![GetTypesPlatform, GetVersion, FreeInstance]);
        // Status inquiries: not in error, not in terminated? (they are allowed in terminated)
        assert!(allowed(GetBooleanStatus, Terminated));
        assert!(!allowed(GetBooleanStatus, Error));
        assert!(!allowed(GetBooleanStatus, InitializationMode));
        // Setup only in instantiated.
        assert!(allowed(SetupExperiment, Instantiated));
        assert!(!allowed(SetupExperiment, InitializationMode));
        // Reset in error, not in fatal.
        assert!(allowed(Reset, Error));
        assert!(!allowed(Reset, Fatal));
        // Instantiate needs no instance.
        assert!(allowed(Instantiate, StartAndEnd));
        assert!(!allowed(Instantiate, Instantiated));
    }

    /// The Model Exchange rows, cell by cell against the standard's table (FMI 2.0.4 §3.2.3).
    #[test]
    fn model_exchange_rows_match_the_standard() {
        use Function::*;
        use ModelState::*;
        let states = |f: Function| -> Vec<ModelState> { ALL_STATES.iter().copied().filter(|s| allowed(f, *s)).collect() };
        assert_eq!(states(SetTime), vec![EventMode, ContinuousTimeMode]);
        assert_eq!(states(SetContinuousStates), vec![ContinuousTimeMode]);
        assert_eq!(states(CompletedIntegratorStep), vec![ContinuousTimeMode]);
        assert_eq!(states(NewDiscreteStates), vec![EventMode]);
        assert_eq!(states(EnterContinuousTimeMode), vec![EventMode]);
        assert_eq!(states(EnterEventMode), vec![EventMode, ContinuousTimeMode]);
        assert_eq!(states(GetDerivatives), vec![Terminated, Error, EventMode, ContinuousTimeMode]);
        assert_eq!(states(GetEventIndicators), vec![InitializationMode, Terminated, Error, EventMode, ContinuousTimeMode]);
        assert_eq!(states(GetNominalsOfContinuousStates), vec![Instantiated, Terminated, Error, EventMode, ContinuousTimeMode]);
        // discrete inputs not in continuous-time mode, Real ones (continuous inputs) there too
        assert!(!allowed(SetString, ContinuousTimeMode) && allowed(SetInteger, EventMode));
        assert!(allowed(SetReal, ContinuousTimeMode));
        assert!(allowed(Terminate, EventMode) && allowed(Terminate, ContinuousTimeMode));
        // the interfaces: each machine's own states and functions
        assert_eq!(DoStep.interface(), Interface::CoSimulation);
        assert_eq!(GetDerivatives.interface(), Interface::ModelExchange);
        assert_eq!(GetReal.interface(), Interface::Common);
        assert!(!Interface::CoSimulation.admits(EventMode) && !Interface::ModelExchange.admits(StepComplete));
        assert!(Interface::ModelExchange.admits(Terminated) && Interface::CoSimulation.admits(Error));
        let me: Vec<Function> = ALL_FUNCTIONS.iter().copied().filter(|f| f.interface() == Interface::ModelExchange).collect();
        assert_eq!(me.len(), 10);
    }
}
