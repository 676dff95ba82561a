//! The continuous state as the solver sees it (docs/model.md §2.1): its layout, dimension and
//! vector type, below the plant that integrates it and the hull models that read it.

/// Layout of the continuous state (docs/model.md §2.1 naming).
pub mod layout {
    use crate::model::electrical::genset;
    use crate::model::hydro::hull;
    use crate::model::io::{N_PROP, N_THR};
    /// Generator set (aggregate): ω̄_D, ξ̄_D, y_is, E'_q, E_fd, x_avr.
    pub const GEN: usize = 0;
    /// Converter frequency α_j (per unit).
    pub const ALPHA: usize = GEN + genset::N;
    /// Propulsion motor speed ω̄_Mj (per unit of rated speed).
    pub const OMEGA_M: usize = ALPHA + N_PROP;
    /// Pod azimuth (rad).
    pub const AZIMUTH: usize = OMEGA_M + N_PROP;
    /// Soft-starter voltage ratio γ_Th,h (1).
    pub const GAMMA_TH: usize = AZIMUTH + N_PROP;
    /// Thruster pitch ratio P/D (1, signed).
    pub const PITCH: usize = GAMMA_TH + N_THR;
    /// Thruster motor speed ω̄_Th,h (per unit of rated).
    pub const OMEGA_TH: usize = PITCH + N_THR;
    /// Rudder angle (rad).
    pub const RUDDER: usize = OMEGA_TH + N_THR;
    /// Hull: v̄x, v̄y, Ω̄, X̄1, Ȳ1, ψ.
    pub const HULL: usize = RUDDER + 1;
    /// Dimension.
    pub const N: usize = HULL + hull::N;
}

/// Dimension of the continuous state.
pub const N_STATES: usize = layout::N;
/// A flat state vector as the solver sees it.
pub type StateVec = [f64; N_STATES];
