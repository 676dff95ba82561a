//! The trackers (docs/model.md §16b): discrete state sampled by the plant at accepted steps,
//! located events and communication points, so reports do not depend on the host's sampling:
//! the extremes of the mode indicators ([`extremes`]), the energies ([`energy`]) and the
//! located peak between samples they share with the quality of supply ([`peak`]).
//!
//! Reads the basics of [`crate::model`] only.

pub mod energy;
pub mod extremes;
pub mod peak;
