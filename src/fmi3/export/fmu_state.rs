//! The FMU-state functions of FMI 3.0 (`fmi3GetFMUState` … `fmi3DeserializeFMUState`): the
//! FMI 2.0 layer's own (`crate::fmi::export::fmu_state`), under the FMI 3.0 names. A state is
//! a clone of the instance's `Core` and belongs to the instance that made it; the serialized
//! form is the FMI 2.0 one (same GUID, same format, same checksum), so a state serialized by
//! one FMU's instance deserializes in the other's.
#![allow(non_snake_case)]
#![allow(clippy::missing_safety_doc)]

use libc::size_t;

use crate::fmi::export::fmu_state::{own_state, serialized, store_state};
use crate::fmi::export::{in_slice, out_slice};
use crate::fmi::guid;
use crate::fmi::snapshot;
use crate::fmi::types::{Failure, Status};

use super::super::state;
use super::super::types::*;
use super::{put, with_instance};

/// `fmi3GetFMUState`: a new saved state, or the given one overwritten if `*FMUState` is a
/// state of this instance.
#[no_mangle]
pub unsafe extern "C" fn fmi3GetFMUState(instance: fmi3Instance, FMUState: *mut fmi3FMUState) -> fmi3Status {
    with_instance(instance, state::FMU_STATE.named("fmi3GetFMUState"), |inst| {
        let core = inst.core.clone();
        // SAFETY: the standard's contract for the pointer to the host's variable.
        unsafe { store_state(inst, FMUState, core, "FMUState") }
    })
}

/// `fmi3SetFMUState`: restores everything the state holds, the state of the state machine
/// included.
#[no_mangle]
pub unsafe extern "C" fn fmi3SetFMUState(instance: fmi3Instance, FMUState: fmi3FMUState) -> fmi3Status {
    with_instance(instance, state::FMU_STATE.named("fmi3SetFMUState"), |inst| {
        let serial = own_state(inst, FMUState, "FMUState")?;
        if let Some(core) = inst.states.get(&serial) {
            inst.core = core.clone();
        }
        inst.log_event(&format!("fmi3SetFMUState: restored t = {} s, state {}", inst.core.time, inst.core.mode.name()));
        Ok(Status::Ok)
    })
}

/// `fmi3FreeFMUState`: frees `*FMUState` (null: nothing) and sets it to null.
#[no_mangle]
pub unsafe extern "C" fn fmi3FreeFMUState(instance: fmi3Instance, FMUState: *mut fmi3FMUState) -> fmi3Status {
    with_instance(instance, state::FMU_STATE.named("fmi3FreeFMUState"), |inst| {
        if FMUState.is_null() {
            return Err(Failure::error("argument FMUState is NULL"));
        }
        // SAFETY: non-null; the standard's contract for the pointer to the host's variable.
        let s = unsafe { *FMUState };
        if s.is_null() {
            return Ok(Status::Ok);
        }
        let serial = own_state(inst, s, "*FMUState")?;
        inst.states.remove(&serial);
        // SAFETY: as above.
        unsafe { *FMUState = std::ptr::null_mut() };
        Ok(Status::Ok)
    })
}

/// `fmi3SerializedFMUStateSize`.
#[no_mangle]
pub unsafe extern "C" fn fmi3SerializedFMUStateSize(instance: fmi3Instance, FMUState: fmi3FMUState, size: *mut size_t) -> fmi3Status {
    with_instance(instance, state::FMU_STATE.named("fmi3SerializedFMUStateSize"), |inst| {
        let n = serialized(inst, FMUState)?.len();
        // SAFETY: the standard's contract.
        unsafe { put(size, n, "size")? };
        Ok(Status::Ok)
    })
}

/// `fmi3SerializeFMUState`: `size` must be at least `fmi3SerializedFMUStateSize`'s; that
/// many bytes are written.
#[no_mangle]
pub unsafe extern "C" fn fmi3SerializeFMUState(
    instance: fmi3Instance,
    FMUState: fmi3FMUState,
    serializedState: *mut fmi3Byte,
    size: size_t,
) -> fmi3Status {
    with_instance(instance, state::FMU_STATE.named("fmi3SerializeFMUState"), |inst| {
        let bytes = serialized(inst, FMUState)?;
        if size < bytes.len() {
            return Err(Failure::error(format!(
                "size = {size}: the serialized state needs {} bytes (fmi3SerializedFMUStateSize)",
                bytes.len()
            )));
        }
        // SAFETY: the standard's contract: `serializedState` has `size` ≥ bytes.len() bytes.
        let out = unsafe { out_slice(serializedState, bytes.len(), "serializedState[]")? };
        out.copy_from_slice(&bytes);
        Ok(Status::Ok)
    })
}

/// `fmi3DeserializeFMUState`: refuses a foreign, truncated, changed (checksum) or
/// wrong-version blob; the new state belongs to this instance.
#[no_mangle]
pub unsafe extern "C" fn fmi3DeserializeFMUState(
    instance: fmi3Instance,
    serializedState: *const fmi3Byte,
    size: size_t,
    FMUState: *mut fmi3FMUState,
) -> fmi3Status {
    with_instance(instance, state::FMU_STATE.named("fmi3DeserializeFMUState"), |inst| {
        if FMUState.is_null() {
            return Err(Failure::error("argument FMUState is NULL"));
        }
        // SAFETY: the standard's contract: `size` readable bytes.
        let bytes = unsafe { in_slice(serializedState, size, "serializedState[]")? };
        let core = snapshot::deserialize(bytes, &guid())
            .map_err(|m| Failure::error(format!("serialized state refused: {m}")))?;
        if !state::admits(core.mode) {
            return Err(Failure::error(format!(
                "serialized state refused: it is in state {}, which an FMI 3.0 Co-Simulation instance never enters",
                core.mode.name()
            )));
        }
        // SAFETY: as above.
        unsafe { store_state(inst, FMUState, core, "FMUState") }
    })
}
