//! Log categories (declared in `modelDescription.xml`) and the per-instance logger.
//!
//! All messages go through the host's `fmi2CallbackLogger`, always as the argument of a
//! `"%s"` format (a `%` in a message is never interpreted), with interior NUL bytes removed.
//! A null logger means "log nothing".
//!
//! Which categories are on: at `fmi2Instantiate` the status categories (`logStatusWarning`,
//! `logStatusDiscard`, `logStatusError`, `logStatusFatal`) are on, so that a refusal is
//! always explained, and the debug categories (`logEvents`, `logSolver`) follow `loggingOn`.
//! `fmi2SetDebugLogging(loggingOn, 0, NULL)` switches every category to `loggingOn`;
//! with a list it switches only the listed ones (`logAll` stands for all of them); a name the
//! FMU does not declare is ignored with a warning (`fmi2Warning`), the instance stays usable.

use std::ffi::CString;

use libc::{c_char, c_int};

use super::types::{fmi2CallbackLogger, fmi2ComponentEnvironment, Status};

/// FMI 3.0's `fmi3LogMessageCallback` (`fmi3FunctionTypes.h`): instance environment, status,
/// category, message; not variadic. The FMI 3.0 layer (`crate::fmi3`) hands it to
/// [`Logger::new_fmi3`].
pub type Fmi3LogMessage = unsafe extern "C" fn(fmi2ComponentEnvironment, c_int, *const c_char, *const c_char);

/// Where an instance's messages go: the host's FMI 2.0 or FMI 3.0 callback.
#[derive(Clone, Copy, Debug)]
enum Sink {
    Fmi2(Option<fmi2CallbackLogger>),
    Fmi3(Option<Fmi3LogMessage>),
}

/// A log category.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum LogCategory {
    /// Calls of the FMI functions that change the state of the instance, and the model's
    /// events: protective trips, power-management actions, blackout (debug).
    Events,
    /// Statistics of the Runge–Kutta–Merson integrator per communication step (debug).
    Solver,
    /// Messages of status fmi2Warning.
    StatusWarning,
    /// Messages of status fmi2Discard.
    StatusDiscard,
    /// Messages of status fmi2Error.
    StatusError,
    /// Messages of status fmi2Fatal.
    StatusFatal,
}

/// The categories in the order of `LogCategories`; `logAll` is declared after them.
pub const CATEGORIES: [LogCategory; 6] = [
    LogCategory::Events,
    LogCategory::Solver,
    LogCategory::StatusWarning,
    LogCategory::StatusDiscard,
    LogCategory::StatusError,
    LogCategory::StatusFatal,
];

/// The name that stands for every category in `fmi2SetDebugLogging`.
pub const LOG_ALL: &str = "logAll";
/// Description of `logAll` in `LogCategories`.
pub const LOG_ALL_DESCRIPTION: &str = "All of the categories above";

impl LogCategory {
    /// The name as declared in `LogCategories`.
    pub fn name(self) -> &'static str {
        match self {
            LogCategory::Events => "logEvents",
            LogCategory::Solver => "logSolver",
            LogCategory::StatusWarning => "logStatusWarning",
            LogCategory::StatusDiscard => "logStatusDiscard",
            LogCategory::StatusError => "logStatusError",
            LogCategory::StatusFatal => "logStatusFatal",
        }
    }

    /// The description written to `LogCategories`.
    pub fn description(self) -> &'static str {
        match self {
            LogCategory::Events => "Calls of the FMI functions that change the state of the instance, and the model's events (protective trips, power-management actions, blackout)",
            LogCategory::Solver => "Statistics of the Runge-Kutta-Merson integrator per communication step",
            LogCategory::StatusWarning => "Messages with status fmi2Warning",
            LogCategory::StatusDiscard => "Messages with status fmi2Discard",
            LogCategory::StatusError => "Messages with status fmi2Error",
            LogCategory::StatusFatal => "Messages with status fmi2Fatal",
        }
    }

    fn index(self) -> usize {
        CATEGORIES.iter().position(|c| *c == self).unwrap_or(0)
    }

    /// The category of a message of the given status (debug messages: [`LogCategory::Events`]).
    pub fn for_status(s: Status) -> LogCategory {
        match s {
            Status::Ok | Status::Pending => LogCategory::Events,
            Status::Warning => LogCategory::StatusWarning,
            Status::Discard => LogCategory::StatusDiscard,
            Status::Error => LogCategory::StatusError,
            Status::Fatal => LogCategory::StatusFatal,
        }
    }

    fn c_name(self) -> &'static std::ffi::CStr {
        match self {
            LogCategory::Events => c"logEvents",
            LogCategory::Solver => c"logSolver",
            LogCategory::StatusWarning => c"logStatusWarning",
            LogCategory::StatusDiscard => c"logStatusDiscard",
            LogCategory::StatusError => c"logStatusError",
            LogCategory::StatusFatal => c"logStatusFatal",
        }
    }
}

/// Turns a Rust string into a C string, dropping interior NUL bytes.
pub fn to_c_string(s: &str) -> CString {
    let bytes: Vec<u8> = s.bytes().filter(|b| *b != 0).collect();
    CString::new(bytes).unwrap_or_default()
}

/// The logger of one instance: the host's callback, its environment pointer, the instance
/// name and the switches of the categories. Not part of the FMU state.
#[derive(Debug)]
pub struct Logger {
    callback: Sink,
    env: fmi2ComponentEnvironment,
    instance_name: CString,
    enabled: [bool; CATEGORIES.len()],
}

impl Logger {
    /// A logger for `instance_name`; debug categories on iff `logging_on`.
    pub fn new(
        callback: Option<fmi2CallbackLogger>,
        env: fmi2ComponentEnvironment,
        instance_name: &str,
        logging_on: bool,
    ) -> Logger {
        let mut enabled = [true; CATEGORIES.len()];
        enabled[LogCategory::Events.index()] = logging_on;
        enabled[LogCategory::Solver.index()] = logging_on;
        Logger { callback: Sink::Fmi2(callback), env, instance_name: to_c_string(instance_name), enabled }
    }

    /// A logger for an FMI 3.0 instance (`fmi3LogMessageCallback`; the instance name is not
    /// one of its arguments); the same categories and switches as [`Logger::new`].
    pub fn new_fmi3(
        callback: Option<Fmi3LogMessage>,
        env: fmi2ComponentEnvironment,
        instance_name: &str,
        logging_on: bool,
    ) -> Logger {
        let mut l = Logger::new(None, env, instance_name, logging_on);
        l.callback = Sink::Fmi3(callback);
        l
    }

    /// Does this logger call an FMI 3.0 callback (the instance was made by
    /// `fmi3InstantiateCoSimulation`)?
    pub fn is_fmi3(&self) -> bool {
        matches!(self.callback, Sink::Fmi3(_))
    }

    /// The instance name.
    pub fn instance_name(&self) -> &str {
        self.instance_name.to_str().unwrap_or("?")
    }

    /// Is `c` switched on?
    pub fn is_enabled(&self, c: LogCategory) -> bool {
        self.enabled[c.index()]
    }

    /// `fmi2SetDebugLogging`: switches the listed categories, or all of them for an empty
    /// list. A name this FMU does not declare (hosts pass their own, e.g. `logFmiCalls`) is
    /// skipped; the skipped names are returned, for the caller to warn about.
    pub fn set_debug_logging<'a>(&mut self, on: bool, categories: &[&'a str]) -> Vec<&'a str> {
        let mut unknown = Vec::new();
        if categories.is_empty() {
            self.enabled = [on; CATEGORIES.len()];
        }
        for name in categories {
            if *name == LOG_ALL {
                self.enabled = [on; CATEGORIES.len()];
            } else if let Some(c) = CATEGORIES.iter().find(|c| c.name() == *name) {
                self.enabled[c.index()] = on;
            } else {
                unknown.push(*name);
            }
        }
        unknown
    }

    /// The declared category names, for messages.
    pub fn declared_names() -> String {
        let known: Vec<&str> = CATEGORIES.iter().map(|c| c.name()).chain([LOG_ALL]).collect();
        known.join(", ")
    }

    /// Sends `message` in category `category` with `status`, if that category is on and
    /// there is a callback.
    pub fn log(&self, status: Status, category: LogCategory, message: &str) {
        if !self.is_enabled(category) {
            return;
        }
        match self.callback {
            Sink::Fmi2(cb) => log_raw(cb, self.env, &self.instance_name, status, category, message),
            Sink::Fmi3(cb) => log_raw_fmi3(cb, self.env, status, category, message),
        }
    }
}

// SAFETY: the logger holds the host's callback and environment pointer and never reads
// through the pointer; it only hands it back to the callback. FMI 2.0 lets a host call an
// instance from different threads one at a time (the registry's per-instance lock enforces
// "one at a time"), so the logger may move with its instance.
unsafe impl Send for Logger {}

/// Calls the host's logger once (no category filter): used by [`Logger::log`] and by
/// `fmi2Instantiate` before an instance exists.
pub(crate) fn log_raw(
    callback: Option<fmi2CallbackLogger>,
    env: fmi2ComponentEnvironment,
    instance_name: &CString,
    status: Status,
    category: LogCategory,
    message: &str,
) {
    let Some(cb) = callback else { return };
    let msg = to_c_string(message);
    let fmt: *const c_char = c"%s".as_ptr();
    // SAFETY: the callback is the host's fmi2CallbackLogger; every pointer passed is a valid
    // NUL-terminated string that outlives the call, and the format "%s" consumes exactly the
    // one variadic argument given.
    unsafe {
        cb(env, instance_name.as_ptr(), status.raw(), category.c_name().as_ptr(), fmt, msg.as_ptr());
    }
}

/// Calls the host's `fmi3LogMessageCallback` once (no category filter): used by
/// [`Logger::log`] and by the FMI 3.0 instantiation functions before an instance exists.
pub(crate) fn log_raw_fmi3(
    callback: Option<Fmi3LogMessage>,
    env: fmi2ComponentEnvironment,
    status: Status,
    category: LogCategory,
    message: &str,
) {
    let Some(cb) = callback else { return };
    let msg = to_c_string(message);
    // SAFETY: the callback is the host's fmi3LogMessageCallback; both strings are valid,
    // NUL-terminated and outlive the call. fmi3Status has the values of fmi2Status 0..=4.
    unsafe {
        cb(env, status.raw(), category.c_name().as_ptr(), msg.as_ptr());
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn nul_bytes_are_stripped() {
        assert_eq!(to_c_string("a\0b\0").as_bytes(), b"ab");
    }

    #[test]
    fn defaults_follow_logging_on() {
        let l = Logger::new(None, std::ptr::null_mut(), "x", false);
        assert!(!l.is_enabled(LogCategory::Events));
        assert!(!l.is_enabled(LogCategory::Solver));
        assert!(l.is_enabled(LogCategory::StatusError));
        let l = Logger::new(None, std::ptr::null_mut(), "x", true);
        assert!(l.is_enabled(LogCategory::Events));
    }

    #[test]
    fn set_debug_logging_lists_all_and_unknown() {
        let mut l = Logger::new(None, std::ptr::null_mut(), "x", false);
        assert!(l.set_debug_logging(true, &["logSolver"]).is_empty());
        assert!(l.is_enabled(LogCategory::Solver));
        assert!(!l.is_enabled(LogCategory::Events));
        // An unknown name is skipped and reported; the known ones of the list still switch.
        let unknown = l.set_debug_logging(true, &["logFmiCalls", "logEvents", "logNonsense"]);
        assert_eq!(unknown, vec!["logFmiCalls", "logNonsense"]);
        assert!(l.is_enabled(LogCategory::Events));
        assert!(l.set_debug_logging(false, &[LOG_ALL]).is_empty());
        assert!(CATEGORIES.iter().all(|c| !l.is_enabled(*c)));
        assert!(l.set_debug_logging(true, &[]).is_empty());
        assert!(CATEGORIES.iter().all(|c| l.is_enabled(*c)));
    }
}
