//! The log lines of the external supply's changes (docs/grid-coupling.md §4): a loss by
//! under-voltage and a return in category `logEvents` (status fmi2OK), a value outside the
//! plant's working range as a warning (status fmi2Warning, category `logStatusWarning`).

use super::types::Status;
use crate::model::electrical::grid::{self, Fault, Params};
use crate::numfmt::G;

/// What the drives do on a loss of supply, for the log lines.
const CONSEQUENCE: &str = "converters blocked (flying restart on return), thruster starters dropped out, pms.blackout";

/// The status and the line of the supply state `fault` (None: supplied) newly held at time
/// `t` (s) with the inputs `u`, `f` (per unit).
pub fn message(g: &Params, fault: Option<Fault>, t: f64, u: f64, f: f64) -> (Status, String) {
    let (t, u_min, u, f) = (G(t), G(g.u_min_pu), G(u), G(f));
    match fault {
        None => (
            Status::Ok,
            format!("t = {t} s: external supply restored: grid.U_pu = {u} >= grid.U_min = {u_min}, grid.f_pu = {f}"),
        ),
        Some(Fault::UnderVoltage) => (
            Status::Ok,
            format!("t = {t} s: external supply lost: grid.U_pu = {u} < grid.U_min = {u_min}: {CONSEQUENCE}"),
        ),
        Some(fault) => (
            Status::Warning,
            format!(
                "t = {t} s: external supply outside the plant's working range ({}): grid.U_pu = {u} (at most {}), \
                 grid.f_pu = {f} (within [{}, {}]): counted as lost: {CONSEQUENCE}",
                fault.describe(),
                G(grid::U_MAX_PU),
                G(grid::F_MIN_PU),
                G(grid::F_MAX_PU)
            ),
        ),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn lines_and_statuses() {
        let g = Params { external: true, ..Params::default() };
        let (s, m) = message(&g, Some(Fault::UnderVoltage), 15.0, 0.5, 1.0);
        assert_eq!(s, Status::Ok);
        assert!(m.starts_with("t = 15 s: external supply lost: grid.U_pu = 0.5 < grid.U_min = 0.65: converters blocked"), "{m}");
        let (s, m) = message(&g, Some(Fault::OverFrequency), 1e-5, 1.0, 1.25);
        assert_eq!(s, Status::Warning);
        assert!(m.starts_with("t = 1e-05 s: external supply outside the plant's working range (over-frequency"), "{m}");
        assert!(m.contains("grid.f_pu = 1.25 (within [0.8, 1.2])"), "{m}");
        let (s, m) = message(&g, None, 15.3, 1.0, 1.0);
        assert_eq!(s, Status::Ok);
        assert_eq!(m, "t = 15.3 s: external supply restored: grid.U_pu = 1 >= grid.U_min = 0.65, grid.f_pu = 1");
    }
}
