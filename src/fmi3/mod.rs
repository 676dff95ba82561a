//! The FMI 3.0 Co-Simulation layer: the `fmi3*` functions of the standard's header, exported
//! by the same library as the FMI 2.0 ones (one binary in `ElectricShip.fmu` and
//! `ElectricShip-fmi3.fmu`), and the FMI 3.0 `modelDescription.xml`. It holds no instance
//! code of its own: every function maps onto the FMI 2.0 layer's `Instance` (the same
//! parameters, inputs, plant, integrator, step rules and FMU-state snapshots, so the results
//! are the FMI 2.0 FMU's bit for bit), its registry of handles and its logger; what is FMI
//! 3.0's is here:
//!
//! * [`state`] — the FMI 3.0 Co-Simulation state machine over the instance's states;
//! * [`export`] — the 75 `extern "C"` functions (Co-Simulation without Event Mode; Model
//!   Exchange, Scheduled Execution, clocks and the like present and refusing);
//! * [`xml`] — the FMI 3.0 `modelDescription.xml` from the one variable table;
//! * [`types`] — the C types of `fmi3PlatformTypes.h` / `fmi3FunctionTypes.h`.

pub mod export;
pub mod state;
pub mod types;
pub mod xml;

pub use export::*;

/// Value reference of `time`, the independent variable FMI 3.0 requires (below every block
/// of the variable table, which starts at 100; a test checks that no row uses it).
pub const TIME_VR: u32 = 0;

