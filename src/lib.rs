//! ElectricShip: an FMI 2.0 Co-Simulation FMU of an electric ship's propulsion complex
//! with thrusters (Yarovenko et al.), solved with the Runge–Kutta–Merson method.
//!
//! The crate is split as the Modelica Reference-FMUs split theirs:
//! * [`model`] — the physics, plain per-unit Rust that knows nothing of FMI;
//! * [`solver`] — the Runge–Kutta–Merson 4(5) integrator, generic over the state dimension;
//! * [`fmi`] — the thin FMI 2.0 layer: the C API, the state machine, logging and the one
//!   variable table from which both `modelDescription.xml` and the value-reference dispatch
//!   are produced.
#![deny(clippy::all)]

pub mod fmi;
pub mod fmi3;
pub mod model;
pub mod numfmt;
pub mod scenario;
pub mod solver;
pub mod units;
