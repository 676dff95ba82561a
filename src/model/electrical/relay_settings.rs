//! The settings of the protection (docs/model.md §15, docs/protection.md): the pick-ups and
//! delays of the sets' and converters' relays, per unit as in `protection.rs`'s module doc,
//! with their class-typical defaults (sources there and in the field comments). Read by the
//! relay table (`relays.rs`) and by `protection.rs`, which checks them
//! ([`Params::validate`] is implemented there, with the table's bounds).

/// Settings of the protection (per unit as in `protection.rs`'s module doc, delays in seconds).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Params {
    /// Relays of the sets and converters in service (trip commands act regardless). Default
    /// true.
    pub enabled: bool,
    /// I> pick-up (per unit of rated generator current). Default 1.15 (ABS 4-8-2/9.11.1:
    /// long-time over-current not exceeding 15 % above the full-load rating).
    pub i1_pu: f64,
    /// I> delay (s). Default 15 s (long-time stage, 10–20 s typical).
    pub i1_delay_s: f64,
    /// I>> pick-up (per unit of rated generator current). Default 3.0 (short-time stage,
    /// 2.5–3 I_r typical, above the largest motor-start current).
    pub i2_pu: f64,
    /// I>> delay (s). Default 0.3 s (0.2–0.5 s, selective with the feeders).
    pub i2_delay_s: f64,
    /// Overload pick-up P> (per unit of P_r). Default 1.10 (DEIF PPM-300 default).
    pub p_over_pu: f64,
    /// Overload delay (s). Default 10 s.
    pub p_over_delay_s: f64,
    /// Reverse-power pick-up as a magnitude (per unit of P_r): picks up at P ≤ −P_rev.
    /// Default 0.08 (ABS 4-8-2/9.11.4: 8 %–15 % for diesel engines; DEIF default 8 %).
    pub p_rev_pu: f64,
    /// Reverse-power delay (s). Default 5 s (3–10 s; DEIF default 5 s).
    pub p_rev_delay_s: f64,
    /// Under-frequency pick-up (per unit of rated frequency). Default 0.90 (45 Hz; 0.90–0.95
    /// typical). Not above the class transient limit (−10 %): a set's isochronous governor
    /// lags a propulsion ramp by several per cent on a single set (4 % at the full-telegraph
    /// ramp of 0.1 pu/s), which the class rules allow and a relay must ride through.
    pub f_under_pu: f64,
    /// Under-frequency delay (s). Default 2 s.
    pub f_under_delay_s: f64,
    /// Over-frequency pick-up (per unit). Default 1.08 (54 Hz; below the engine's mechanical
    /// overspeed trip at 1.15).
    pub f_over_pu: f64,
    /// Over-frequency delay (s). Default 3 s.
    pub f_over_delay_s: f64,
    /// Under-voltage pick-up (per unit of rated voltage). Default 0.80 (0.80–0.85).
    pub u_under_pu: f64,
    /// Under-voltage delay (s). Default 2 s (1.5–3 s, longer than a motor start's dip).
    pub u_under_delay_s: f64,
    /// Over-voltage pick-up (per unit). Default 1.20.
    pub u_over_pu: f64,
    /// Over-voltage delay (s). Default 1 s.
    pub u_over_delay_s: f64,
    /// Delay of the diesel-overload trip (s): the rack at its limit ξ_max (picks up at
    /// ξ ≥ ξ_max − [`RACK_PICKUP_MARGIN`]) for this long. Default 10 s.
    pub rack_delay_s: f64,
    /// Converter over-current pick-up (per unit of rated motor current). Default 1.5 (the
    /// drive's short-time overload capability; its current limit holds I_lim = 1.2).
    pub conv_i_pu: f64,
    /// Converter over-current delay (s). Default 1 s.
    pub conv_delay_s: f64,
    /// Reset ratio of every element (1): an over-element drops out below `r ·` its setting,
    /// an under-element above `(2 − r) ·` it. Default 0.98.
    pub reset_ratio: f64,
}

impl Default for Params {
    fn default() -> Self {
        Params {
            enabled: true,
            i1_pu: 1.15,
            i1_delay_s: 15.0,
            i2_pu: 3.0,
            i2_delay_s: 0.3,
            p_over_pu: 1.10,
            p_over_delay_s: 10.0,
            p_rev_pu: 0.08,
            p_rev_delay_s: 5.0,
            f_under_pu: 0.90,
            f_under_delay_s: 2.0,
            f_over_pu: 1.08,
            f_over_delay_s: 3.0,
            u_under_pu: 0.80,
            u_under_delay_s: 2.0,
            u_over_pu: 1.20,
            u_over_delay_s: 1.0,
            rack_delay_s: 10.0,
            conv_i_pu: 1.5,
            conv_delay_s: 1.0,
            reset_ratio: 0.98,
        }
    }
}

/// The rack element picks up at ξ ≥ ξ_max − this (per unit of rated torque): the governor's
/// anti-windup holds the rack on its limit only to within the integrator's tolerance.
pub const RACK_PICKUP_MARGIN: f64 = 1e-3;
