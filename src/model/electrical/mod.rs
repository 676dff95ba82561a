//! The electrical plant (docs/model.md §3–§7, §15): the generator sets (P22)–(P24)
//! ([`genset`]), the frequency converters and soft starters (P25) ([`converter`], re-exported by
//! [`motor`]), the asynchronous motors (P26)–(P27) ([`motor`]), the external grid ([`grid`]),
//! the protection ([`protection`], its relay table [`relays`] and settings [`relay_settings`]),
//! the power management ([`pms`]) and the quality of supply ([`quality`]).
//!
//! Reads the basics of [`crate::model`] and the trackers' peak location
//! ([`crate::model::tracking::peak`]); nothing above.

pub mod converter;
pub mod genset;
pub mod grid;
pub mod motor;
pub mod pms;
pub mod protection;
pub mod quality;
pub mod relay_settings;
pub mod relays;
