//! The variable table: the one place that names the FMU's variables.
//!
//! Each line of [`VARIABLES`] gives a variable's value reference, name, type and accessor
//! (a getter and, for parameters and inputs, a setter on [`Data`]), causality, variability,
//! initial, unit, display unit, min, max and description. `modelDescription.xml`
//! (`xml.rs`), the value-reference dispatch of `fmi2Get*`/`fmi2Set*`, the checks of a set
//! (type, causality, state, finiteness, range), the serialized FMU state and the GUID are all
//! derived from it. Start values are never typed here: the start of a variable is its getter
//! applied to `Data::default()`, i.e. the model's own default.
//!
//! Adding a variable is one line in `table.rs`: pick the macro of its category (`input_real!`,
//! `param_real!`, `output_real!`, …), a free value reference in the right block, the name and
//! the field path, then chain `.unit()`, `.display()`, `.min()`, `.max()`, `.desc()`.
//!
//! Value references are unique over all types and the table is sorted by them (checked at
//! compile time); blocks: 100–999 inputs, 1000–9999 outputs (1500–1599 protection, PMS and
//! quality of supply), 10000– parameters (10000 ship, 10100 plant, 10200 grid, 13000
//! protection, 13100 PMS, 13200 quality limits, 19000 solver; later components take their
//! own hundreds, e.g. 11000 generator sets).

use crate::model::{Inputs, Outputs, Params, MAX_SETS};

use crate::solver::{Method, Tolerances};

/// The values behind the variables: parameters, solver settings, held inputs and the last
/// computed outputs. Part of the FMU state.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Data {
    /// Model parameters.
    pub params: Params,
    /// Solver settings (`solver.*`).
    pub tolerances: Tolerances,
    /// The bound on the work of one `fmi2DoStep` (`solver.max_steps`).
    pub step_limit: crate::fmi::stepping::StepLimit,
    /// `solver.method`: 0 = Runge–Kutta–Merson (the paper's), 1 = Rosenbrock-W ROS34PW2
    /// (see `crate::solver::Method`).
    pub solver_method: i32,
    /// `solver.pi_control`: PI step-size control of RKM (on by default; off: the I law).
    pub solver_pi_control: bool,
    /// `solver.stiff_pi_control`: PI step-size control of ROS34PW2 (off by default: the I law).
    pub solver_stiff_pi_control: bool,
    /// Inputs, held over a communication step.
    pub inputs: Inputs,
    /// Outputs computed at the current time (recomputed lazily after a set).
    pub outputs: Outputs,
    /// The hull coefficients in use behind `effective.*`, evaluated once per change of the
    /// parameters they depend on (`effective.rs`).
    pub effective: effective::Cache,
    /// The continuous state and its derivatives behind `state.*` and `der(state.*)`, in the
    /// units of the table (`states.rs`), computed with the outputs.
    pub states: states::StateValues,
}

impl Default for Data {
    /// The model's defaults; each method's default step control (`Method::default_pi_control`).
    fn default() -> Self {
        Data {
            params: Params::default(),
            tolerances: Tolerances::default(),
            step_limit: Default::default(),
            solver_method: 0,
            solver_pi_control: Method::Rkm.default_pi_control(),
            solver_stiff_pi_control: Method::Rosenbrock.default_pi_control(),
            inputs: Inputs::default(),
            outputs: Outputs::default(),
            effective: effective::Cache::default(),
            states: states::StateValues::default(),
        }
    }
}

impl Data {
    /// The step control the settings select for `method`: `solver.pi_control` for RKM,
    /// `solver.stiff_pi_control` for ROS34PW2.
    pub fn pi_control_for(&self, method: Method) -> bool {
        match method {
            Method::Rkm => self.solver_pi_control,
            Method::Rosenbrock => self.solver_stiff_pi_control,
        }
    }
}

/// `causality`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Causality {
    /// `parameter`: set by the environment before initialization (or when tunable).
    Parameter,
    /// `calculatedParameter`: computed from parameters.
    CalculatedParameter,
    /// `input`: set by the environment at any communication point.
    Input,
    /// `output`: computed by the FMU.
    Output,
    /// `local`: internal, readable for diagnostics.
    Local,
    /// `independent`: the independent variable (time). Not used in FMI 2.0 CS tables here.
    Independent,
}

impl Causality {
    /// The exact XML string.
    pub fn as_str(self) -> &'static str {
        match self {
            Causality::Parameter => "parameter",
            Causality::CalculatedParameter => "calculatedParameter",
            Causality::Input => "input",
            Causality::Output => "output",
            Causality::Local => "local",
            Causality::Independent => "independent",
        }
    }
}

/// `variability`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Variability {
    /// `constant`: never changes.
    Constant,
    /// `fixed`: fixed after initialization.
    Fixed,
    /// `tunable`: may change at communication points.
    Tunable,
    /// `discrete`: changes only at communication points (CS) or events.
    Discrete,
    /// `continuous`: Real only; may change at any time.
    Continuous,
}

impl Variability {
    /// The exact XML string.
    pub fn as_str(self) -> &'static str {
        match self {
            Variability::Constant => "constant",
            Variability::Fixed => "fixed",
            Variability::Tunable => "tunable",
            Variability::Discrete => "discrete",
            Variability::Continuous => "continuous",
        }
    }
}

/// `initial`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Initial {
    /// `exact`: initialized with the start value.
    Exact,
    /// `approx`: the start value is a guess for an iteration.
    Approx,
    /// `calculated`: computed during initialization; no start value.
    Calculated,
}

impl Initial {
    /// The exact XML string.
    pub fn as_str(self) -> &'static str {
        match self {
            Initial::Exact => "exact",
            Initial::Approx => "approx",
            Initial::Calculated => "calculated",
        }
    }
}

macro_rules! display_as_str {
    ($($t:ty),*) => {$(
        impl std::fmt::Display for $t {
            fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
                f.write_str(self.as_str())
            }
        }
    )*};
}
display_as_str!(Causality, Variability, Initial, Kind);

/// The FMI type of a variable.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Kind {
    /// `Real` (`fmi2Real` = f64).
    Real,
    /// `Integer` (`fmi2Integer` = i32).
    Integer,
    /// `Boolean` (`fmi2Boolean`).
    Boolean,
    /// `String` (no variable of this type exists yet).
    String,
}

impl Kind {
    /// The XML element name (`Real`, `Integer`, …).
    pub fn as_str(self) -> &'static str {
        match self {
            Kind::Real => "Real",
            Kind::Integer => "Integer",
            Kind::Boolean => "Boolean",
            Kind::String => "String",
        }
    }
}

/// A value of one variable.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Value {
    /// Real.
    Real(f64),
    /// Integer.
    Integer(i32),
    /// Boolean.
    Boolean(bool),
}

/// How a variable is read and written.
#[derive(Clone, Copy)]
pub enum Access {
    /// A Real variable.
    Real {
        /// Reads the value.
        get: fn(&Data) -> f64,
        /// Writes the value (parameters and inputs only).
        set: Option<fn(&mut Data, f64)>,
    },
    /// An Integer variable.
    Integer {
        /// Reads the value.
        get: fn(&Data) -> i32,
        /// Writes the value.
        set: Option<fn(&mut Data, i32)>,
    },
    /// A Boolean variable.
    Boolean {
        /// Reads the value.
        get: fn(&Data) -> bool,
        /// Writes the value.
        set: Option<fn(&mut Data, bool)>,
    },
}

/// One line of the variable table.
#[derive(Clone, Copy)]
pub struct Var {
    /// Value reference (unique over all types).
    pub vr: u32,
    /// Structured name (`propulsion[1].alpha_set`).
    pub name: &'static str,
    /// Getter and setter.
    pub access: Access,
    /// `causality`.
    pub causality: Causality,
    /// `variability`.
    pub variability: Variability,
    /// `initial`; `None` = attribute not written (inputs: the standard forbids it).
    pub initial: Option<Initial>,
    /// Unit (a name from [`UNITS`]); Real only.
    pub unit: Option<&'static str>,
    /// Display unit (declared under its unit); Real only.
    pub display_unit: Option<&'static str>,
    /// Smallest allowed value (inclusive); Real and Integer only.
    pub min: Option<f64>,
    /// Largest allowed value (inclusive); Real and Integer only.
    pub max: Option<f64>,
    /// Description.
    pub description: &'static str,
    /// The value reference of the state this variable is the derivative of (`derivative=`).
    pub derivative_of: Option<u32>,
}

impl std::fmt::Debug for Var {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Var").field("vr", &self.vr).field("name", &self.name).finish()
    }
}

impl Var {
    /// A line with the given accessor and roles; the builder methods below add the rest.
    pub const fn new(
        vr: u32,
        name: &'static str,
        access: Access,
        causality: Causality,
        variability: Variability,
        initial: Option<Initial>,
    ) -> Var {
        Var {
            vr,
            name,
            access,
            causality,
            variability,
            initial,
            unit: None,
            display_unit: None,
            min: None,
            max: None,
            description: "",
            derivative_of: None,
        }
    }
    /// Sets the unit.
    pub const fn unit(mut self, unit: &'static str) -> Var {
        self.unit = Some(unit);
        self
    }
    /// Sets the display unit.
    pub const fn display(mut self, display_unit: &'static str) -> Var {
        self.display_unit = Some(display_unit);
        self
    }
    /// Sets the minimum.
    pub const fn min(mut self, min: f64) -> Var {
        self.min = Some(min);
        self
    }
    /// Sets the maximum.
    pub const fn max(mut self, max: f64) -> Var {
        self.max = Some(max);
        self
    }
    /// Sets the description.
    pub const fn desc(mut self, description: &'static str) -> Var {
        self.description = description;
        self
    }
    /// Makes this the derivative of the state with value reference `state_vr`.
    pub const fn derivative(mut self, state_vr: u32) -> Var {
        self.derivative_of = Some(state_vr);
        self
    }

    /// The FMI type.
    pub fn kind(&self) -> Kind {
        match self.access {
            Access::Real { .. } => Kind::Real,
            Access::Integer { .. } => Kind::Integer,
            Access::Boolean { .. } => Kind::Boolean,
        }
    }

    /// Reads the value from `d`.
    pub fn get(&self, d: &Data) -> Value {
        match self.access {
            Access::Real { get, .. } => Value::Real(get(d)),
            Access::Integer { get, .. } => Value::Integer(get(d)),
            Access::Boolean { get, .. } => Value::Boolean(get(d)),
        }
    }

    /// Has a setter (parameter or input)?
    pub fn is_settable(&self) -> bool {
        match self.access {
            Access::Real { set, .. } => set.is_some(),
            Access::Integer { set, .. } => set.is_some(),
            Access::Boolean { set, .. } => set.is_some(),
        }
    }

    /// Is a start value written? (initial exact/approx, or an input.)
    pub fn has_start(&self) -> bool {
        matches!(self.initial, Some(Initial::Exact) | Some(Initial::Approx))
            || self.causality == Causality::Input
    }

    /// The start value: the getter applied to the model's defaults.
    pub fn start(&self) -> Option<Value> {
        self.has_start().then(|| self.get(defaults()))
    }

    /// Checks a value against the variable's type-independent rules (finite, within
    /// min/max) and writes it. The caller has checked type, causality and state.
    pub fn check(&self, v: Value) -> Result<(), String> {
        let x = match v {
            Value::Real(x) => {
                if !x.is_finite() {
                    return Err(format!("{} = {}: not a finite number", self.name, G(x)));
                }
                x
            }
            Value::Integer(i) => f64::from(i),
            Value::Boolean(_) => return Ok(()),
        };
        if let Some(lo) = self.min {
            if x < lo {
                return Err(format!("{} = {}: below the declared min = {}", self.name, G(x), G(lo)));
            }
        }
        if let Some(hi) = self.max {
            if x > hi {
                return Err(format!("{} = {}: above the declared max = {}", self.name, G(x), G(hi)));
            }
        }
        Ok(())
    }

    /// Writes `v` (which has passed [`Var::check`]) into `d` and empties the cache of the
    /// coefficients in use if the variable is one they depend on ([`effective::affects`]).
    /// Returns false if the variable has no setter of that type.
    pub fn set(&self, d: &mut Data, v: Value) -> bool {
        let written = self.write(d, v);
        if written && effective::affects(self) {
            d.effective.clear();
        }
        written
    }

    /// [`Var::set`] without the cache: the raw setter (for setters that set other variables,
    /// and for [`effective::affecting`], which finds what the setters write).
    pub fn write(&self, d: &mut Data, v: Value) -> bool {
        match (self.access, v) {
            (Access::Real { set: Some(s), .. }, Value::Real(x)) => s(d, x),
            (Access::Integer { set: Some(s), .. }, Value::Integer(x)) => s(d, x),
            (Access::Boolean { set: Some(s), .. }, Value::Boolean(x)) => s(d, x),
            _ => return false,
        }
        true
    }
}

// The table itself, the unit definitions and the cache behind `effective.*`, each in its own file.
pub mod effective;
pub mod states;
mod table;
mod units;
pub use table::VARIABLES;
pub use units::{BaseUnit, DisplayUnit, UnitDef, UNITS};

/// The variable with value reference `vr`.
pub fn find(vr: u32) -> Option<&'static Var> {
    VARIABLES.binary_search_by_key(&vr, |v| v.vr).ok().map(|i| &VARIABLES[i])
}

/// The variable named `name` (linear search: for tools and tests).
pub fn find_by_name(name: &str) -> Option<&'static Var> {
    VARIABLES.iter().find(|v| v.name == name)
}


/// The default data (the example vessel), built once: the start values of every variable.
fn defaults() -> &'static Data {
    static DEFAULTS: std::sync::OnceLock<Data> = std::sync::OnceLock::new();
    DEFAULTS.get_or_init(Data::default)
}

use crate::numfmt::G;
pub use crate::units::{M_PER_S_TO_KN, RAD_PER_S_TO_RPM, RAD_TO_DEG, RPM_TO_RAD_PER_S};

#[cfg(test)]
mod tests;
