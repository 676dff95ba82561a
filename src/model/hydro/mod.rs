//! The hydrodynamics (docs/model.md §9–§14, docs/mmg.md): the paper's hull (P29)–(P34)
//! ([`hull`]) and the MMG standard method ([`mmg`], its coefficient regressions
//! [`mmg_regress`]), the propellers ([`propeller`], four-quadrant [`propeller4q`], the
//! tandem shaft [`tandem`]), the tunnel thrusters (P1)–(P21) ([`thruster`], the suction
//! curves [`suction`]) and their thrust control ([`thrust_control`]), the rudder (P35) and the
//! pods ([`rudder`]) and the inflow they share ([`inflow`]).
//!
//! Reads the basics of [`crate::model`] only.

pub mod hull;
pub mod inflow;
pub mod mmg;
pub mod mmg_regress;
pub mod propeller;
pub mod propeller4q;
pub mod rudder;
pub mod suction;
pub mod tandem;
pub mod thrust_control;
pub mod thruster;
