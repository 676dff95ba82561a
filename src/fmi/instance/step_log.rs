//! What `fmi2DoStep` logs about the inputs it is about to hold: a thrust set-point beyond its
//! rating (thrust control, `clamps.rs`) and a change of the external supply's state
//! (docs/grid-coupling.md §4, `supply_log.rs`). Each is logged once per new value or state.

use super::Instance;
use crate::fmi::logging::LogCategory;
use crate::fmi::supply_log;
use crate::fmi::types::Status;
use crate::model::electrical::grid;
use crate::numfmt::G;

impl Instance {
    /// Thrust control: logs (status fmi2Warning) a thrust set-point beyond its rating, once
    /// per new value (`clamps.rs`); true when it did.
    pub(super) fn warn_clamps(&mut self) -> bool {
        let Some(plant) = self.core.plant.as_ref() else { return false };
        if !self.core.data.params.plant.thrust_control {
            return false;
        }
        let lines = crate::fmi::clamps::warnings(&plant.thrust_ratings(), &self.core.data.inputs, &mut self.clamps_warned);
        for l in &lines {
            let m = format!("t = {} s: {l}", G(self.core.time));
            self.logger.log(Status::Warning, LogCategory::for_status(Status::Warning), &m);
        }
        !lines.is_empty()
    }

    /// External grid: logs a loss, a change of the reason or a return of the supply when the
    /// inputs held for the next step change it (docs/grid-coupling.md §4): an under-voltage
    /// (a dip below `grid.U_min`, a dead bus) in category `logEvents`; a value outside the
    /// plant's working range (over-voltage, frequency outside [0.8, 1.2]) as a warning
    /// (`logStatusWarning`), and then the step returns `fmi2Warning`: the models are not
    /// valid there, the drives are disconnected as on a loss of supply. Returns the status;
    /// `function` prefixes the warning.
    pub(super) fn log_supply_change(&mut self, function: &str) -> Status {
        let g = self.core.data.params.grid;
        let (u, f) = (self.core.data.inputs.grid_u_pu, self.core.data.inputs.grid_f_pu);
        let fault = if self.core.plant.is_some() && g.external { grid::supply(&g, u, f).fault } else { None };
        if fault == self.supply_logged {
            return Status::Ok;
        }
        self.supply_logged = fault;
        let (status, message) = supply_log::message(&g, fault, self.core.time, u, f);
        if status == Status::Ok {
            self.log_event(&message);
        } else {
            self.logger.log(status, LogCategory::StatusWarning, &format!("{function}: {message}"));
        }
        status
    }
}
