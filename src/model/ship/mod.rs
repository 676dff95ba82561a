//! The ship as configured, below the plant that assembles it: the parameter set of the whole
//! complex ([`params`]), the layout of the continuous state ([`state`]), the hull model the
//! plant calls ([`hull_model`]: the paper's or MMG), the estimate of the hull coefficients
//! from the particulars ([`hull_estimate`]) and the vessel presets ([`vessel`], the DP vessel
//! [`vessel_dp`]).
//!
//! Reads the electrical plant, the hydrodynamics, the maneuver and the basics; the plant
//! ([`crate::model::plant`]) reads it.

pub mod hull_estimate;
pub mod hull_model;
pub mod params;
pub mod state;
pub mod vessel;
pub mod vessel_dp;
