//! The FMU-state functions of the C API (`fmi2GetFMUstate` … `fmi2DeSerializeFMUstate`): an
//! `fmi2FMUstate` belongs to the instance that made it (see `export.rs`, "FMU states").
#![allow(non_snake_case)]
#![allow(clippy::missing_safety_doc)]

use libc::size_t;

use super::super::instance::{Core, Instance};
use super::super::registry::{self, TAG_STATE};
use super::super::snapshot;
use super::super::state::Function;
use super::super::types::*;
use super::super::guid;
use super::{in_slice, out_slice, with_instance};

/// The serial number of the FMU state behind the handle `s`, if it is one of `inst`'s
/// states (never read through: a freed, foreign or junk handle is refused with a reason).
pub(crate) fn own_state(inst: &Instance, s: fmi2FMUstate, what: &str) -> FmiResult<u64> {
    if s.is_null() {
        return Err(Failure::error(format!("argument {what} is NULL")));
    }
    match registry::serial_of(s, TAG_STATE) {
        Some(serial) if inst.states.contains_key(&serial) => Ok(serial),
        Some(_) => Err(Failure::error(format!(
            "argument {what} = {s:p} is not an FMU state of this instance: freed already, or made by another \
             instance (move a state between instances by serializing it in one and deserializing it in the other)"
        ))),
        None => Err(Failure::error(format!("argument {what} = {s:p} is not an FMU state of this FMU"))),
    }
}

/// Stores `core` as a state of `inst` in `*slot`: a new handle if `*slot` is null, else the
/// state `*slot` of `inst` overwritten.
///
/// # Safety
/// `slot` must be null or point to a writable `fmi2FMUstate`.
pub(crate) unsafe fn store_state(inst: &mut Instance, slot: *mut fmi2FMUstate, core: Core, what: &str) -> FmiResult {
    if slot.is_null() {
        return Err(Failure::error(format!("argument {what} is NULL")));
    }
    // SAFETY: non-null; the caller's contract for the pointer to the host's variable.
    let current = unsafe { *slot };
    let serial = if current.is_null() { registry::next_serial() } else { own_state(inst, current, &format!("*{what}"))? };
    inst.states.insert(serial, core);
    // SAFETY: as above.
    unsafe { *slot = registry::handle(serial, TAG_STATE) };
    Ok(Status::Ok)
}


/// `fmi2GetFMUstate`: a new saved state, or the given one overwritten if `*FMUstate` is a
/// state of this instance.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetFMUstate(c: fmi2Component, FMUstate: *mut fmi2FMUstate) -> fmi2Status {
    with_instance(c, Function::GetFMUstate, |inst| {
        let core = inst.core.clone();
        // SAFETY: the standard's contract for the pointer to the host's variable.
        unsafe { store_state(inst, FMUstate, core, "FMUstate") }
    })
}

/// `fmi2SetFMUstate`: restores everything listed in `Core`, the state of the state machine
/// included.
#[no_mangle]
pub unsafe extern "C" fn fmi2SetFMUstate(c: fmi2Component, FMUstate: fmi2FMUstate) -> fmi2Status {
    with_instance(c, Function::SetFMUstate, |inst| {
        let serial = own_state(inst, FMUstate, "FMUstate")?;
        if let Some(core) = inst.states.get(&serial) {
            inst.core = core.clone();
        }
        inst.log_event(&format!("fmi2SetFMUstate: restored t = {} s, state {}", inst.core.time, inst.core.mode.name()));
        Ok(Status::Ok)
    })
}

/// `fmi2FreeFMUstate`: frees `*FMUstate` (null: nothing) and sets it to null.
#[no_mangle]
pub unsafe extern "C" fn fmi2FreeFMUstate(c: fmi2Component, FMUstate: *mut fmi2FMUstate) -> fmi2Status {
    with_instance(c, Function::FreeFMUstate, |inst| {
        if FMUstate.is_null() {
            return Err(Failure::error("argument FMUstate is NULL"));
        }
        // SAFETY: non-null; the standard's contract for the pointer to the host's variable.
        let s = unsafe { *FMUstate };
        if s.is_null() {
            return Ok(Status::Ok);
        }
        let serial = own_state(inst, s, "*FMUstate")?;
        inst.states.remove(&serial);
        // SAFETY: as above.
        unsafe { *FMUstate = std::ptr::null_mut() };
        Ok(Status::Ok)
    })
}

/// The serialized form of the state `s` of `inst`.
pub(crate) fn serialized(inst: &Instance, s: fmi2FMUstate) -> FmiResult<Vec<u8>> {
    let serial = own_state(inst, s, "FMUstate")?;
    let core = inst.states.get(&serial).ok_or_else(|| Failure::error("FMUstate vanished (internal error)"))?;
    Ok(snapshot::serialize(core, &guid()))
}

/// `fmi2SerializedFMUstateSize`.
#[no_mangle]
pub unsafe extern "C" fn fmi2SerializedFMUstateSize(c: fmi2Component, FMUstate: fmi2FMUstate, size: *mut size_t) -> fmi2Status {
    with_instance(c, Function::SerializedFMUstateSize, |inst| {
        let n = serialized(inst, FMUstate)?.len();
        if size.is_null() {
            return Err(Failure::error("argument size is NULL"));
        }
        // SAFETY: non-null; the standard's contract.
        unsafe { *size = n };
        Ok(Status::Ok)
    })
}

/// `fmi2SerializeFMUstate`: `size` must be at least the size given by
/// `fmi2SerializedFMUstateSize`; that many bytes are written, the rest of a larger buffer is
/// left as it is.
#[no_mangle]
pub unsafe extern "C" fn fmi2SerializeFMUstate(
    c: fmi2Component,
    FMUstate: fmi2FMUstate,
    serializedState: *mut fmi2Byte,
    size: size_t,
) -> fmi2Status {
    with_instance(c, Function::SerializeFMUstate, |inst| {
        let bytes = serialized(inst, FMUstate)?;
        if size < bytes.len() {
            return Err(Failure::error(format!(
                "size = {size}: the serialized state needs {} bytes (fmi2SerializedFMUstateSize)",
                bytes.len()
            )));
        }
        // SAFETY: the standard's contract: `serializedState` has `size` ≥ bytes.len() bytes.
        let out = unsafe { out_slice(serializedState as *mut u8, bytes.len(), "serializedState[]")? };
        out.copy_from_slice(&bytes);
        Ok(Status::Ok)
    })
}

/// `fmi2DeSerializeFMUstate`: refuses a foreign, truncated, changed (checksum) or
/// wrong-version blob; the state belongs to this instance.
#[no_mangle]
pub unsafe extern "C" fn fmi2DeSerializeFMUstate(
    c: fmi2Component,
    serializedState: *const fmi2Byte,
    size: size_t,
    FMUstate: *mut fmi2FMUstate,
) -> fmi2Status {
    with_instance(c, Function::DeSerializeFMUstate, |inst| {
        if FMUstate.is_null() {
            return Err(Failure::error("argument FMUstate is NULL"));
        }
        // SAFETY: the standard's contract: `size` readable bytes.
        let bytes = unsafe { in_slice(serializedState as *const u8, size, "serializedState[]")? };
        let core = snapshot::deserialize(bytes, &guid())
            .map_err(|m| Failure::error(format!("serialized state refused: {m}")))?;
        if !inst.interface.admits(core.mode) {
            return Err(Failure::error(format!(
                "serialized state refused: it is in state {}, which a {} instance never enters",
                core.mode.name(),
                inst.interface.name()
            )));
        }
        // SAFETY: as above.
        unsafe { store_state(inst, FMUstate, core, "FMUstate") }
    })
}
