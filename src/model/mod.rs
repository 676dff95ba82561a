//! The propulsion complex (docs/model.md §8–§14): plain per-unit Rust that knows nothing of FMI.
//!
//! One file per component, each a set of plain per-unit functions of state and inputs, in rooms
//! that name what they hold (docs/architecture.md), each reading only the rooms below it:
//! * [`plant`] — the assembly of everything into one system for the solver;
//! * [`ship`] — the parameter set, the state layout, the hull model, the estimate, the presets;
//! * [`electrical`] — generator sets (P22)–(P24), converters (P25), motors (P26)–(P27), the
//!   grid, protection and relays, power management, quality of supply;
//! * [`hydro`] — hulls (P29)–(P34) and MMG, propellers, thrusters (P1)–(P21), rudder (P35) and
//!   pods;
//! * [`maneuver`] — the maneuvering indicators on the track and the zig-zag;
//! * [`tracking`] — the extremes, the energies and their located peaks;
//! * the basics here: [`io`] (inputs, outputs and their sizes), [`complex`], [`math`],
//!   [`error`].
//!
//! The whole model is listed equation by equation in `docs/model.md`.

pub mod complex;
pub mod electrical;
pub mod error;
pub mod hydro;
pub mod io;
pub mod maneuver;
pub mod math;
pub mod plant;
pub mod ship;
pub mod tracking;

pub use io::{Inputs, Outputs, MAX_SETS, N_PROP, N_THR};
pub use plant::{N_DISCRETE, Plant, Steady};
pub use ship::params::{GridParams, Params, PlantParams, ShipParams};
pub use ship::state::{layout, StateVec, N_STATES};

pub use error::ModelError;
