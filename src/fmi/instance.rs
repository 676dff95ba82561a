//! One FMU instance: the safe methods behind the C entry points.
//!
//! The instance is split in two: what is *not* part of the FMU state (the logger with the
//! host's callback and environment pointer, the instance name, the resource directory) and
//! the [`Core`], one plain `Clone` struct holding everything that `fmi2GetFMUstate` saves:
//! the state of the state machine, parameters, held inputs and last outputs, the plant, the
//! continuous state, the integrator, the time, the experiment's start/stop time and the
//! status flags. There is no global state: every instance is independent.

use std::collections::HashMap;
use std::path::PathBuf;

use crate::model::{Plant, StateVec, N_STATES};

use crate::model::electrical::grid;

use super::logging::{LogCategory, Logger};
use crate::solver::{Method, Rkm, SolverError, Tolerances};
use super::stepping::{step_end, StepEnd};
use crate::numfmt::G;
use super::state::{ModelState, Function};
use super::types::{Failure, FmiResult, Status, StatusKind};
use super::variables::{self, Causality, Data, Kind, Value, Var, Variability};

mod step_log;

/// Tolerance for comparing two times `a` and `b` near `t`: 1e-9 · max(1, |t|). Hosts that
/// accumulate `t += h` pass 4.999999999999998 for 5.
pub fn time_tolerance(t: f64) -> f64 {
    1e-9 * t.abs().max(1.0)
}

/// Everything that makes up the FMU state (saved by `fmi2GetFMUstate`, serialized by
/// `fmi2SerializeFMUstate`). Left out, because they belong to the host's session rather
/// than to the simulated state: the logger callback, its environment pointer, the switches
/// of the log categories, the instance name and the resource directory.
#[derive(Clone, Debug)]
pub struct Core {
    /// State of the state machine.
    pub mode: ModelState,
    /// Parameters, solver settings, held inputs, last outputs.
    pub data: Data,
    /// Are `data.outputs` up to date with the state and the inputs?
    pub outputs_valid: bool,
    /// The plant, built from the parameters by `fmi2ExitInitializationMode`.
    pub plant: Option<Plant>,
    /// Continuous state at `time`.
    pub y: StateVec,
    /// The integrator (its settings and carried step size).
    pub solver: Rkm<N_STATES>,
    /// Current time (s): the last communication point, or where a failed step stopped.
    pub time: f64,
    /// `startTime` of `fmi2SetupExperiment` (s).
    pub start_time: f64,
    /// `stopTime` of `fmi2SetupExperiment` if defined (s).
    pub stop_time: Option<f64>,
    /// The slave wants to terminate (`fmi2Terminated`): set when a step failed.
    pub terminated: bool,
    /// Status of the last `fmi2DoStep` (`fmi2DoStepStatus`).
    pub last_step: Status,
}

impl Default for Core {
    fn default() -> Self {
        let data = Data::default();
        Core {
            mode: ModelState::Instantiated,
            data,
            outputs_valid: false,
            plant: None,
            y: [0.0; N_STATES],
            solver: Rkm::new(data.tolerances),
            time: 0.0,
            start_time: 0.0,
            stop_time: None,
            terminated: false,
            last_step: Status::Ok,
        }
    }
}

impl Core {
    /// Brings `data.outputs` up to date. Before `fmi2ExitInitializationMode` they are
    /// computed from a plant built from the current parameters at its initial state.
    pub fn ensure_outputs(&mut self) -> FmiResult<()> {
        if self.outputs_valid {
            return Ok(());
        }
        let inputs = self.data.inputs;
        self.data.outputs = match &mut self.plant {
            Some(p) => {
                p.inputs = inputs;
                p.outputs(self.time, &self.y)
            }
            None => {
                let mut p = Plant::new(self.data.params)
                    .map_err(|e| Failure::error(format!("cannot compute the outputs: {e}")))?;
                p.inputs = inputs;
                let y0 = p
                    .initial_state()
                    .map_err(|e| Failure::error(format!("cannot compute the outputs: {e}")))?;
                p.outputs(self.time, &y0)
            }
        };
        self.outputs_valid = true;
        Ok(())
    }
}

/// One instance.
#[derive(Debug)]
pub struct Instance {
    /// Logger (host callback, instance name, categories).
    pub logger: Logger,
    /// The resource directory, if the host gave a usable `fmuResourceLocation` (the model
    /// needs no resources: kept for diagnostics only).
    pub resource_dir: Option<PathBuf>,
    /// The FMU state.
    pub core: Core,
    /// External grid: the supply state (the reason it is lost, if it is) last reported in the
    /// log, so that a loss, a change of its reason and a return of the supply are logged once
    /// each. Part of the log, not of the FMU state.
    supply_logged: Option<grid::Fault>,
    /// The thrust set-points last warned about as beyond their rating (`clamps.rs`). Part of
    /// the log, not of the FMU state.
    clamps_warned: super::clamps::Warned,
    /// The FMU states this instance handed out and the host has not freed, by the serial
    /// number of their handle (`registry`); freed with the instance.
    pub states: HashMap<u64, Core>,
}

impl Instance {
    /// A fresh instance in state `Instantiated` with the model's defaults.
    pub fn new(logger: Logger, resource_dir: Option<PathBuf>) -> Instance {
        Instance {
            logger,
            resource_dir,
            core: Core::default(),
            supply_logged: None,
            clamps_warned: Default::default(),
            states: HashMap::new(),
        }
    }

    /// Logs a debug message of category `logEvents`.
    pub fn log_event(&self, message: &str) {
        self.logger.log(Status::Ok, LogCategory::Events, message);
    }

    /// Logs the model's events (protective trips, blocked and released thruster starts,
    /// standby starts, connections, blackout, the PMS's power limit) in category `logEvents`
    /// with status fmi2OK: they are the simulated plant's behaviour, not a fault of the FMU,
    /// so the step that produced them still returns fmi2OK (FMI 2.0 §2.1.5: fmi2Warning and
    /// worse report problems of the computation). The outputs `protection.*` and `pms.*`
    /// carry the same information for hosts that log nothing.
    pub fn log_model_events(&self, events: &crate::model::electrical::protection::EventLog) {
        for r in events.records() {
            self.log_event(&format!("model event: {r}"));
        }
        if events.lost > 0 {
            self.log_event(&format!("model event: {} further events in this step were not logged (log full)", events.lost));
        }
    }

    // ---------------------------------------------------------------- life cycle

    /// `fmi2SetupExperiment`.
    pub fn setup_experiment(
        &mut self,
        tolerance: Option<f64>,
        start_time: f64,
        stop_time: Option<f64>,
    ) -> FmiResult {
        if !start_time.is_finite() {
            return Err(Failure::error(format!("startTime = {start_time}: not a finite number")));
        }
        if let Some(stop) = stop_time {
            if !stop.is_finite() || stop < start_time {
                return Err(Failure::error(format!(
                    "stopTime = {stop}: must be finite and not before startTime = {start_time}"
                )));
            }
        }
        if let Some(tol) = tolerance {
            let rtol = variables::find_by_name("solver.rtol")
                .ok_or_else(|| Failure::error("solver.rtol missing from the variable table"))?;
            if tol.is_nan() || tol <= 0.0 {
                return Err(Failure::error(format!("tolerance = {tol}: must be > 0")));
            }
            rtol.check(Value::Real(tol)).map_err(|m| Failure::error(format!("tolerance: {m}")))?;
            self.core.data.tolerances.rtol = tol;
        }
        self.core.start_time = start_time;
        self.core.time = start_time;
        self.core.stop_time = stop_time;
        self.core.outputs_valid = false;
        self.log_event(&format!(
            "fmi2SetupExperiment: startTime = {start_time} s, stopTime = {}, tolerance = {}",
            stop_time.map_or("undefined".to_string(), |s| format!("{s} s")),
            tolerance.map_or("undefined (solver.rtol kept)".to_string(), |t| t.to_string()),
        ));
        Ok(Status::Ok)
    }

    /// `fmi2EnterInitializationMode`.
    pub fn enter_initialization_mode(&mut self) -> FmiResult {
        self.core.mode = ModelState::InitializationMode;
        self.core.outputs_valid = false;
        self.log_event("fmi2EnterInitializationMode");
        Ok(Status::Ok)
    }

    /// `fmi2ExitInitializationMode`: builds the plant from the parameters, computes the
    /// initial state and the outputs.
    pub fn exit_initialization_mode(&mut self) -> FmiResult {
        let tol: Tolerances = self.core.data.tolerances;
        tol.validate().map_err(|m| Failure::error(format!("solver settings refused: {m}")))?;
        Method::from_code(self.core.data.solver_method).map_err(|m| Failure::error(format!("solver settings refused: {m}")))?;
        let mut plant = Plant::new(self.core.data.params)
            .map_err(|e| Failure::error(format!("the model refused its parameters: {e}")))?;
        plant.inputs = self.core.data.inputs;
        for w in plant.warnings() {
            self.logger.log(Status::Warning, crate::fmi::logging::LogCategory::for_status(Status::Warning), w);
        }
        self.core.data.effective.fill(&self.core.data.params);
        for line in super::estimate_log::lines(&self.core.data) {
            self.log_event(&line);
        }
        // the initial state (with init.steady the operating point, `model/plant/steady.rs`)
        // and the discrete state at the start (breakers, start interlocks, the first samples)
        let (y, steady) = plant
            .initialize(self.core.time)
            .map_err(|e| Failure::error(format!("the model has no initial state for its parameters: {e}")))?;
        self.log_steady(&steady);
        let events = plant.take_events();
        self.log_model_events(&events);
        self.core.data.outputs = plant.outputs(self.core.time, &y);
        self.core.outputs_valid = true;
        self.core.y = y;
        self.core.plant = Some(plant);
        self.core.solver = Rkm::new(tol);
        let method = Method::from_code(self.core.data.solver_method).map_err(Failure::error)?;
        self.core.solver.set_method(method);
        self.core.solver.set_pi_control(self.core.data.pi_control_for(method));
        self.core.terminated = false;
        self.core.last_step = Status::Ok;
        self.core.mode = ModelState::StepComplete;
        self.log_event(&format!("fmi2ExitInitializationMode: initialized at t = {} s", self.core.time));
        self.supply_logged = None;
        Ok(self.log_supply_change("fmi2ExitInitializationMode"))
    }

    /// Logs what the steady-state initialisation did (category `logEvents`): its Newton's
    /// figures, or why it kept the old start (a coasting start is the user's choice, not a fault).
    fn log_steady(&self, steady: &crate::model::Steady) {
        use crate::model::Steady;
        match steady {
            Steady::Off => {}
            Steady::Kept(why) => self.log_event(why),
            Steady::Solved { report: r, rounds } => self.log_event(&format!(
                "init.steady: operating point solved in {} {} ({rounds} solve(s), {} right-hand sides), largest derivative {:.3e} -> {:.3e} /s",
                r.iterations,
                if r.continuation { "step(s) of pseudo-transient continuation (the damped Newton found no direction from the first guess)" } else { "Newton iteration(s)" },
                r.n_rhs,
                r.residual_start,
                r.residual
            )),
        }
    }

    /// `fmi2Terminate`.
    pub fn terminate(&mut self) -> FmiResult {
        self.core.mode = ModelState::Terminated;
        self.log_event(&format!("fmi2Terminate at t = {} s", self.core.time));
        Ok(Status::Ok)
    }

    /// `fmi2Reset`: back to `Instantiated` with the model's defaults. The logger and its
    /// category switches are kept.
    pub fn reset(&mut self) -> FmiResult {
        self.core = Core::default();
        self.log_event("fmi2Reset: back to instantiated, defaults restored");
        Ok(Status::Ok)
    }

    // ---------------------------------------------------------------- get / set

    /// Looks up every value reference of a get or set of type `kind` (the whole batch is
    /// checked before anything is read or written).
    fn lookup(vr: u32, kind: Kind) -> FmiResult<&'static Var> {
        let v = variables::find(vr).ok_or_else(|| Failure::error(format!("unknown value reference {vr}")))?;
        if v.kind() != kind {
            return Err(Failure::error(format!(
                "value reference {vr} is {} (type {}), not of type {}",
                v.name,
                v.kind().as_str(),
                kind.as_str()
            )));
        }
        Ok(v)
    }

    /// `fmi2GetReal` / `Integer` / `Boolean`: checks all value references, updates the
    /// outputs and the coefficients in use (`effective.*`) if needed, then hands each value to
    /// `put(index, value)`.
    pub fn get(&mut self, vrs: &[u32], kind: Kind, mut put: impl FnMut(usize, Value)) -> FmiResult {
        let (mut needs_outputs, mut needs_effective) = (false, false);
        for &vr in vrs {
            let v = Self::lookup(vr, kind)?;
            needs_outputs |= v.causality == Causality::Output;
            needs_effective |= v.causality == Causality::CalculatedParameter && v.name.starts_with(super::estimate_log::PREFIX);
        }
        if needs_outputs {
            self.core.ensure_outputs()?;
        }
        if needs_effective {
            self.core.data.effective.fill(&self.core.data.params);
        }
        for (i, &vr) in vrs.iter().enumerate() {
            let v = Self::lookup(vr, kind)?;
            put(i, v.get(&self.core.data));
        }
        Ok(Status::Ok)
    }

    /// May `v` be set now? (Causality, variability and the state of the instance.)
    fn check_settable(&self, v: &Var) -> FmiResult<()> {
        let mode = self.core.mode;
        match v.causality {
            Causality::Input => Ok(()),
            Causality::Parameter => match (v.variability, mode) {
                (_, ModelState::Instantiated | ModelState::InitializationMode) => Ok(()),
                (Variability::Tunable, ModelState::StepComplete) => Ok(()),
                _ => Err(Failure::error(format!(
                    "{} is a fixed parameter: it can be set only before fmi2ExitInitializationMode (state: {})",
                    v.name,
                    mode.name()
                ))),
            },
            other => Err(Failure::error(format!(
                "{} has causality {}: it cannot be set",
                v.name,
                other.as_str()
            ))),
        }
    }

    /// `fmi2SetReal` / `Integer` / `Boolean`: checks the whole batch (value reference, type,
    /// causality, state, finiteness, min/max), then writes all of it; a bad element leaves
    /// every variable unchanged.
    pub fn set(&mut self, vrs: &[u32], kind: Kind, value: impl Fn(usize) -> Value) -> FmiResult {
        for (i, &vr) in vrs.iter().enumerate() {
            let v = Self::lookup(vr, kind)?;
            self.check_settable(v)?;
            v.check(value(i)).map_err(|m| Failure::error(format!("value refused: {m}")))?;
        }
        for (i, &vr) in vrs.iter().enumerate() {
            let v = Self::lookup(vr, kind)?;
            if !v.set(&mut self.core.data, value(i)) {
                return Err(Failure::error(format!("{} has no setter", v.name)));
            }
        }
        if !vrs.is_empty() {
            self.core.outputs_valid = false;
        }
        Ok(Status::Ok)
    }

    // ---------------------------------------------------------------- stepping

    /// `fmi2DoStep`: integrates from the instance time over `h` seconds with the inputs
    /// held. The communication point must equal the instance time within
    /// [`time_tolerance`] (it is then snapped to it); the end of the step is snapped by
    /// [`step_end`](super::stepping::step_end) and the work bounded by `solver.max_steps` (see `stepping.rs`).
    pub fn do_step(&mut self, current: f64, h: f64) -> FmiResult {
        let t = self.core.time;
        if !current.is_finite() || (current - t).abs() > time_tolerance(t) {
            return Err(Failure::error(format!(
                "currentCommunicationPoint = {} s does not match the instance time t = {} s (tolerance {} s)",
                G(current),
                G(t),
                G(time_tolerance(t))
            )));
        }
        if !(h > 0.0 && h.is_finite()) {
            return Err(Failure::error(format!("communicationStepSize = {} s: must be finite and > 0", G(h))));
        }
        // the host's rounding of its step does not reach the integrator; a step too small for
        // a snap is taken as it is (stepping.rs)
        let stop = self.core.stop_time.map(|s| (s, time_tolerance(s)));
        let t_end = match step_end(t, h, stop).map_err(Failure::error)? {
            StepEnd::At(t_end) => t_end,
            StepEnd::Empty => {
                let message = format!(
                    "fmi2DoStep: communicationStepSize = {} s is below the resolution of t = {} s (t + h == t in \
                     double precision): the step is empty, time and state held",
                    G(h),
                    G(t)
                );
                self.logger.log(Status::Warning, LogCategory::StatusWarning, &message);
                return Ok(Status::Warning);
            }
        };
        let supply_status = self.log_supply_change("fmi2DoStep");
        let clamped = self.warn_clamps();
        let core = &mut self.core;
        let Some(plant) = core.plant.as_mut() else {
            return Err(Failure::error("no plant in state stepComplete (internal error)"));
        };
        let mut t_now = t;
        let mut y = core.y;
        // the inputs' discrete consequences at the communication point (a set switched in or
        // out, a trip command, a thruster start request), then the step
        plant.set_inputs(core.data.inputs, t, &mut y);
        let max_steps = core.data.step_limit.max_steps;
        core.solver.set_max_steps(u64::try_from(max_steps).unwrap_or(1).max(1));
        let result = core.solver.integrate(plant, &mut t_now, &mut y, t_end);
        let events = plant.take_events();
        core.outputs_valid = false;
        self.log_model_events(&events);
        let core = &mut self.core;
        match result {
            Ok(stats) => {
                core.time = t_end;
                core.y = y;
                core.last_step = Status::Ok;
                // formatted only when the category is on (else its formatting is work for nothing)
                if self.logger.is_enabled(LogCategory::Solver) {
                    self.logger.log(
                        Status::Ok,
                        LogCategory::Solver,
                        &format!(
                            "fmi2DoStep: t = {} s -> {} s: {} accepted, {} rejected sub-steps, {} rhs calls, {} events, last h = {} s",
                            G(t), G(t_end), stats.n_accepted, stats.n_rejected, stats.n_rhs, stats.n_events, G(stats.h_last)
                        ),
                    );
                }
                Ok(if clamped { Status::Warning } else { supply_status })
            }
            Err(e) => {
                let bound = if matches!(e, SolverError::TooManySteps { .. }) {
                    format!(" (the work bound of one call, solver.max_steps = {max_steps}: take shorter communication steps or raise it)")
                } else {
                    String::new()
                };
                core.time = t_now;
                core.y = y;
                core.terminated = true;
                core.last_step = Status::Discard;
                Err(Failure::discard(format!(
                    "integration from t = {} s to {} s failed: {e}{bound}; the slave stopped at t = {} s \
                     (fmi2LastSuccessfulTime) and asks to terminate (fmi2Terminated)",
                    G(t),
                    G(t_end),
                    G(t_now)
                )))
            }
        }
    }

    // ---------------------------------------------------------------- status

    /// `fmi2GetStatus`.
    pub fn get_status(&self, kind: StatusKind) -> FmiResult<Status> {
        match kind {
            StatusKind::DoStepStatus => Ok(self.core.last_step),
            other => Err(Self::wrong_status_kind(other, "fmi2GetStatus")),
        }
    }

    /// `fmi2GetRealStatus`.
    pub fn get_real_status(&self, kind: StatusKind) -> FmiResult<f64> {
        match kind {
            StatusKind::LastSuccessfulTime => Ok(self.core.time),
            other => Err(Self::wrong_status_kind(other, "fmi2GetRealStatus")),
        }
    }

    /// `fmi2GetBooleanStatus`.
    pub fn get_boolean_status(&self, kind: StatusKind) -> FmiResult<bool> {
        match kind {
            StatusKind::Terminated => Ok(self.core.terminated),
            other => Err(Self::wrong_status_kind(other, "fmi2GetBooleanStatus")),
        }
    }

    /// The answer to a status kind that this function does not deliver: `fmi2Discard`.
    pub fn wrong_status_kind(kind: StatusKind, function: &str) -> Failure {
        let why = match kind {
            StatusKind::PendingStatus => {
                "no asynchronous step is ever pending (canRunAsynchronuously=\"false\")".to_string()
            }
            StatusKind::DoStepStatus => "fmi2DoStepStatus is delivered by fmi2GetStatus".to_string(),
            StatusKind::LastSuccessfulTime => {
                "fmi2LastSuccessfulTime is delivered by fmi2GetRealStatus".to_string()
            }
            StatusKind::Terminated => "fmi2Terminated is delivered by fmi2GetBooleanStatus".to_string(),
        };
        Failure::discard(format!("{function} does not deliver {}: {why}", kind.name()))
    }

    /// The function a failure came from changes the state: an error moves the instance to
    /// `Error`, a fatal to `Fatal`, a discarded step to `StepFailed`.
    pub fn on_failure(&mut self, f: Function, status: Status) {
        match status {
            Status::Fatal => self.core.mode = ModelState::Fatal,
            Status::Error if self.core.mode != ModelState::Fatal => self.core.mode = ModelState::Error,
            Status::Discard if f == Function::DoStep => self.core.mode = ModelState::StepFailed,
            _ => {}
        }
    }
}

/// Parses an `fmuResourceLocation` into a directory path: `file:///abs/path`,
/// `file:/abs/path` and `file://localhost/abs/path`, percent-decoded.
pub fn resource_path(uri: &str) -> Result<PathBuf, String> {
    let rest = if let Some(r) = uri.strip_prefix("file://localhost/") {
        format!("/{r}")
    } else if let Some(r) = uri.strip_prefix("file:///") {
        format!("/{r}")
    } else if let Some(r) = uri.strip_prefix("file://") {
        return Err(format!("resource location \"{uri}\": host \"{}\" is not local", r.split('/').next().unwrap_or("")));
    } else if let Some(r) = uri.strip_prefix("file:/") {
        format!("/{r}")
    } else {
        return Err(format!("resource location \"{uri}\" is not a file: URI"));
    };
    let bytes = rest.as_bytes();
    let mut out = Vec::with_capacity(bytes.len());
    let mut i = 0;
    while i < bytes.len() {
        if bytes[i] == b'%' {
            let hex = bytes.get(i + 1..i + 3).and_then(|h| std::str::from_utf8(h).ok());
            let b = hex
                .and_then(|h| u8::from_str_radix(h, 16).ok())
                .ok_or_else(|| format!("resource location \"{uri}\": bad percent escape at byte {i}"))?;
            out.push(b);
            i += 3;
        } else {
            out.push(bytes[i]);
            i += 1;
        }
    }
    #[cfg(unix)]
    {
        use std::os::unix::ffi::OsStringExt;
        Ok(PathBuf::from(std::ffi::OsString::from_vec(out)))
    }
    #[cfg(not(unix))]
    {
        String::from_utf8(out)
            .map(PathBuf::from)
            .map_err(|_| format!("resource location \"{uri}\": not UTF-8 after decoding"))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn resource_location_forms() {
        let p = |s: &str| resource_path(s).map(|p| p.to_string_lossy().into_owned());
        assert_eq!(p("file:///tmp/x/resources"), Ok("/tmp/x/resources".into()));
        assert_eq!(p("file:/tmp/x/resources/"), Ok("/tmp/x/resources/".into()));
        assert_eq!(p("file://localhost/tmp/x"), Ok("/tmp/x".into()));
        assert_eq!(p("file:///tmp/a%20b/%C3%A9"), Ok("/tmp/a b/\u{e9}".into()));
        assert!(p("file://server/share").is_err());
        assert!(p("http://x/y").is_err());
        assert!(p("/tmp/x").is_err());
        assert!(p("file:///tmp/%2").is_err());
        assert!(p("file:///tmp/%zz").is_err());
    }

    #[test]
    fn time_tolerance_is_relative_and_absolute() {
        assert_eq!(time_tolerance(0.0), 1e-9);
        assert_eq!(time_tolerance(-0.5), 1e-9);
        assert!((time_tolerance(1000.0) - 1e-6).abs() < 1e-21);
        // A host's accumulated 5.0: 50 additions of 0.1.
        let mut t: f64 = 0.0;
        for _ in 0..50 {
            t += 0.1;
        }
        assert_eq!(t, 4.999999999999998);
        assert!((t - 5.0).abs() <= time_tolerance(5.0));
    }
}
