//! The propulsion complex (docs/model.md §8–§14): plain per-unit Rust that knows nothing of FMI.
//!
//! One file per component, each a set of plain per-unit functions of state and inputs:
//! [`genset`] (P22)–(P24), [`converter`] (P25) and [`motor`] (asynchronous motors (P26)–(P27)),
//! [`propeller`] (docs/model.md §10), [`thruster`] (P1)–(P21), [`rudder`] (P35) and the pods,
//! [`hull`] (P29)–(P34); [`plant`] assembles them into one system; [`maneuver`] measures the
//! maneuvering indicators on the track. The whole model is listed equation by equation in
//! `docs/model.md`.

pub mod complex;
pub mod converter;
pub mod energy;
pub mod error;
pub mod extremes;
pub mod genset;
pub mod grid;
pub mod hull;
pub mod hull_estimate;
pub mod hull_model;
pub mod inflow;
pub mod io;
pub mod maneuver;
pub mod math;
pub mod mmg;
pub mod mmg_regress;
pub mod motor;
pub mod plant;
pub mod peak;
pub mod pms;
pub mod propeller;
pub mod propeller4q;
pub mod protection;
pub mod quality;
pub mod relay_settings;
pub mod relays;
pub mod rudder;
pub mod suction;
pub mod tandem;
pub mod thruster;
pub mod thrust_control;
pub mod zigzag;
pub mod vessel;
pub mod vessel_dp;

pub use io::{Inputs, Outputs, MAX_SETS, N_PROP, N_THR};
pub use plant::{layout, GridParams, Params, Plant, PlantParams, Steady, ShipParams, StateVec, N_DISCRETE, N_STATES};

pub use error::ModelError;
