//! The zig-zag test executed inside the model (IMO MSC.137(76) §5.2.2, docs/model.md §16a):
//! when `maneuver.kind` = 1 the model, not the master, commands both pods' azimuth. At
//! `maneuver.start` the pods go to the azimuth δ_z (`maneuver.zigzag_azimuth`, its sign the
//! side of the first turn: + = bow to starboard); each time the heading change from the start,
//! counted towards the current command, reaches ψ_z (`maneuver.zigzag_heading`) the command is
//! reversed. The overshoot angle of a half-cycle is the heading's excess over ψ_z at its
//! extreme after the switch (the yaw rate through zero).
//!
//! Both the switches and the extremes are event functions of the integrator
//! ([`ZigZag::events`]), so they are located inside the step to the solver's bisection width
//! and do not depend on the communication step. Angles in rad, times in relative time
//! T = t v0 / L (converted to seconds at the outputs).

use crate::model::error::ModelError;

/// Number of values in [`ZigZag::to_array`].
pub const N_DISCRETE: usize = 7;

/// Number of event functions of [`ZigZag::events`].
pub const N_EVENTS: usize = 2;

/// The running zig-zag: the phase of the command and the overshoots found so far.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct ZigZag {
    /// Number of command reversals since the start.
    pub switches: u32,
    /// An extreme of the heading is awaited (after a switch, until the yaw rate reverses).
    awaiting: bool,
    /// First and second overshoot angles (rad), valid when `found` says so.
    overshoot: [f64; 2],
    /// Relative time of the first overshoot's extreme, from the start (1).
    t_first: f64,
    /// Overshoots found: bit 0 first, bit 1 second.
    found: u8,
}

/// The zig-zag's settings, taken from `maneuver::Params`.
#[derive(Clone, Copy, Debug)]
pub struct Settings {
    /// Azimuth of the first turn δ_z (rad, sign = side: + turns the bow to starboard).
    pub azimuth: f64,
    /// Heading change that reverses the command ψ_z (rad, > 0).
    pub heading: f64,
}

impl Settings {
    /// Side of the first turn: +1 starboard, −1 port.
    fn side(&self) -> f64 {
        if self.azimuth < 0.0 {
            -1.0
        } else {
            1.0
        }
    }
}

impl ZigZag {
    /// Sign of the current command relative to the first turn: +1 before the first
    /// switch, then alternating.
    fn phase(&self) -> f64 {
        if self.switches.is_multiple_of(2) {
            1.0
        } else {
            -1.0
        }
    }

    /// The azimuth set-point the zig-zag commands now (rad).
    pub fn command(&self, s: &Settings) -> f64 {
        self.phase() * s.azimuth
    }

    /// Event functions at heading change `dpsi` (rad, signed, ψ − ψ0) and yaw rate `r`
    /// (any positive scale, + bow to starboard): `[switch, extreme]`, each crossing zero
    /// upwards when it occurs; −1 while inactive.
    pub fn events(&self, s: &Settings, dpsi: f64, r: f64) -> [f64; N_EVENTS] {
        let dir = self.phase() * s.side();
        let switch = dir * dpsi - s.heading;
        // after a switch the heading still moves against the new command (−dir) until the
        // yaw rate reverses
        let extreme = if self.awaiting { dir * r } else { -1.0 };
        [switch, extreme]
    }

    /// Takes one accepted point (relative time `t_rel` from the start, heading change `dpsi`,
    /// yaw rate `r`): records an extreme, then reverses the command if the heading reached ψ_z.
    pub fn update(&mut self, s: &Settings, t_rel: f64, dpsi: f64, r: f64) {
        let [switch, extreme] = self.events(s, dpsi, r);
        if self.awaiting && extreme >= 0.0 {
            // the former direction of the turn is −dir: the overshoot beyond ψ_z there
            let dir = self.phase() * s.side();
            let os = -dir * dpsi - s.heading;
            match self.switches {
                1 => {
                    self.overshoot[0] = os;
                    self.t_first = t_rel;
                    self.found |= 1;
                }
                2 => {
                    self.overshoot[1] = os;
                    self.found |= 2;
                }
                _ => {}
            }
            self.awaiting = false;
        }
        if switch >= 0.0 {
            self.switches += 1;
            self.awaiting = true;
        }
    }

    /// First overshoot angle (rad), if found.
    pub fn first(&self) -> Option<f64> {
        (self.found & 1 != 0).then_some(self.overshoot[0])
    }

    /// Second overshoot angle (rad), if found.
    pub fn second(&self) -> Option<f64> {
        (self.found & 2 != 0).then_some(self.overshoot[1])
    }

    /// Relative time of the first overshoot from the start (1), if found.
    pub fn time_first(&self) -> Option<f64> {
        (self.found & 1 != 0).then_some(self.t_first)
    }

    /// The zig-zag as numbers (for the FMU state).
    pub fn to_array(&self) -> [f64; N_DISCRETE] {
        [
            f64::from(self.switches),
            if self.awaiting { 1.0 } else { 0.0 },
            self.overshoot[0],
            self.overshoot[1],
            self.t_first,
            f64::from(self.found),
            0.0,
        ]
    }

    /// Inverse of [`ZigZag::to_array`].
    pub fn from_array(a: &[f64; N_DISCRETE]) -> Result<ZigZag, ModelError> {
        let count = |v: f64, max: f64| v >= 0.0 && v <= max && v.fract() == 0.0;
        if !count(a[0], f64::from(u32::MAX)) || !count(a[5], 3.0) || !(a[1] == 0.0 || a[1] == 1.0) {
            return Err(ModelError::BadState { what: "zig-zag", detail: format!("invalid counters {:?}", &a[..6]) });
        }
        Ok(ZigZag {
            switches: a[0] as u32,
            awaiting: a[1] != 0.0,
            overshoot: [a[2], a[3]],
            t_first: a[4],
            found: a[5] as u8,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A heading that follows the command as a first-order lag of the yaw rate: ψ'' = (K δ −
    /// ψ')/τ, integrated with a small explicit step. Returns the zig-zag after `t_end`.
    fn run(s: &Settings, t_end: f64) -> ZigZag {
        let (k, tau, h) = (1.0, 2.0, 1e-4);
        let (mut psi, mut r, mut z) = (0.0, 0.0, ZigZag::default());
        let mut t = 0.0;
        while t < t_end {
            let d = z.command(s);
            r += h * (k * d - r) / tau;
            psi += h * r;
            t += h;
            z.update(s, t, psi, r);
        }
        z
    }

    #[test]
    fn switches_at_the_heading_and_finds_positive_overshoots() {
        let s = Settings { azimuth: 10f64.to_radians(), heading: 10f64.to_radians() };
        let z = run(&s, 60.0);
        assert!(z.switches >= 3, "switches {}", z.switches);
        let (o1, o2) = (z.first().unwrap(), z.second().unwrap());
        // a lagging heading overshoots: the yaw rate at the switch is K δ (1 − e^−t/τ) > 0
        assert!(o1 > 0.0 && o2 > 0.0 && o1 < 10f64.to_radians(), "{o1} {o2}");
        assert!(z.time_first().unwrap() > 0.0);
    }

    #[test]
    fn port_mirrors_starboard() {
        let st = Settings { azimuth: 20f64.to_radians(), heading: 20f64.to_radians() };
        let po = Settings { azimuth: -st.azimuth, ..st };
        let (a, b) = (run(&st, 40.0), run(&po, 40.0));
        assert_eq!(a.switches, b.switches);
        assert!((a.first().unwrap() - b.first().unwrap()).abs() < 1e-12);
        assert!((a.second().unwrap() - b.second().unwrap()).abs() < 1e-12);
    }

    #[test]
    fn round_trip_and_bad_state() {
        let s = Settings { azimuth: 0.2, heading: 0.2 };
        let z = run(&s, 30.0);
        assert_eq!(ZigZag::from_array(&z.to_array()).unwrap(), z);
        let mut bad = z.to_array();
        bad[5] = 9.0;
        assert!(ZigZag::from_array(&bad).is_err());
    }
}
