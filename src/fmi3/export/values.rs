//! `fmi3Get{Type}` / `fmi3Set{Type}`: Float64, Int32 and Boolean are the variable table's
//! Real, Integer and Boolean rows, through the same `Instance::get` / `Instance::set` as FMI
//! 2.0 (the whole batch checked first, NaN and out-of-range values refused); `time` (value
//! reference [`TIME_VR`], the independent variable FMI 3.0 requires) reads the instance
//! time and cannot be set. The other types have no variables: a call with value references
//! is refused, one without any is fmi3OK.
//!
//! Every variable is a scalar, so `nValues` must equal `nValueReferences` (FMI 3.0.2 §2.2.6.2:
//! `nValues` counts the elements of all the variables' arrays).
#![allow(non_snake_case)]
#![allow(clippy::missing_safety_doc)]

use libc::size_t;

use crate::fmi::export::{in_slice, out_slice};
use crate::fmi::types::{Failure, FmiResult, Status};
use crate::fmi::variables::{self, Kind, Value};
use crate::fmi::Instance;

use super::super::state::{self, Call};
use super::super::types::*;
use super::super::TIME_VR;
use super::with_instance;

/// Refuses `nValues != nValueReferences` (every variable is a scalar).
fn check_n_values(nvr: usize, n_values: usize) -> FmiResult<()> {
    if nvr != n_values {
        return Err(Failure::error(format!(
            "nValues = {n_values} but nValueReferences = {nvr}: every variable of this FMU is a scalar, so they must be equal"
        )));
    }
    Ok(())
}

/// `Instance::get` of `vrs`, with the time at every position that holds [`TIME_VR`] (only
/// when `kind` is Real; of another type it is refused as a wrong type).
fn get_values(inst: &mut Instance, vrs: &[u32], kind: Kind, mut put: impl FnMut(usize, Value)) -> FmiResult {
    if !vrs.contains(&TIME_VR) {
        return inst.get(vrs, kind, put);
    }
    if kind != Kind::Real {
        return Err(Failure::error(format!("value reference {TIME_VR} is time (type Float64), not of type {}", fmi3_type(kind))));
    }
    let (at, others): (Vec<usize>, Vec<u32>) = vrs.iter().enumerate().filter(|(_, v)| **v != TIME_VR).map(|(i, v)| (i, *v)).unzip();
    let s = inst.get(&others, kind, |j, v| put(at[j], v))?;
    let t = inst.core.time;
    vrs.iter().enumerate().filter(|(_, v)| **v == TIME_VR).for_each(|(i, _)| put(i, Value::Real(t)));
    Ok(s)
}

/// Refuses a set of `time`.
fn refuse_time(vrs: &[u32]) -> FmiResult<()> {
    if vrs.contains(&TIME_VR) {
        return Err(Failure::error(format!(
            "value reference {TIME_VR} is time, the independent variable: it cannot be set (FMI 3.0 §2.4.7.4)"
        )));
    }
    Ok(())
}

/// FMI 3.0's name of a table type.
fn fmi3_type(kind: Kind) -> &'static str {
    match kind {
        Kind::Real => "Float64",
        Kind::Integer => "Int32",
        Kind::Boolean => "Boolean",
        Kind::String => "String",
    }
}

/// `fmi3GetFloat64`.
#[no_mangle]
pub unsafe extern "C" fn fmi3GetFloat64(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: size_t,
    values: *mut fmi3Float64,
    nValues: size_t,
) -> fmi3Status {
    unsafe {
        with_instance(instance, state::GET.named("fmi3GetFloat64"), |inst| {
            let vrs = in_slice(valueReferences, nValueReferences, "valueReferences[]")?;
            check_n_values(nValueReferences, nValues)?;
            let out = out_slice(values, nValues, "values[]")?;
            get_values(inst, vrs, Kind::Real, |i, v| {
                if let Value::Real(x) = v {
                    out[i] = x;
                }
            })
        })
    }
}

/// `fmi3GetInt32`.
#[no_mangle]
pub unsafe extern "C" fn fmi3GetInt32(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: size_t,
    values: *mut fmi3Int32,
    nValues: size_t,
) -> fmi3Status {
    unsafe {
        with_instance(instance, state::GET.named("fmi3GetInt32"), |inst| {
            let vrs = in_slice(valueReferences, nValueReferences, "valueReferences[]")?;
            check_n_values(nValueReferences, nValues)?;
            let out = out_slice(values, nValues, "values[]")?;
            get_values(inst, vrs, Kind::Integer, |i, v| {
                if let Value::Integer(x) = v {
                    out[i] = x;
                }
            })
        })
    }
}

/// `fmi3GetBoolean`: writes 1 (`fmi3True`) or 0.
#[no_mangle]
pub unsafe extern "C" fn fmi3GetBoolean(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: size_t,
    values: *mut fmi3Boolean,
    nValues: size_t,
) -> fmi3Status {
    unsafe {
        with_instance(instance, state::GET.named("fmi3GetBoolean"), |inst| {
            let vrs = in_slice(valueReferences, nValueReferences, "valueReferences[]")?;
            check_n_values(nValueReferences, nValues)?;
            let out = out_slice(values, nValues, "values[]")?;
            get_values(inst, vrs, Kind::Boolean, |i, v| {
                if let Value::Boolean(b) = v {
                    out[i] = if b { FMI3_TRUE } else { FMI3_FALSE };
                }
            })
        })
    }
}

/// `fmi3GetString`: there are no String variables, so any value reference is refused.
#[no_mangle]
pub unsafe extern "C" fn fmi3GetString(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: size_t,
    values: *mut fmi3String,
    nValues: size_t,
) -> fmi3Status {
    unsafe {
        with_instance(instance, state::GET.named("fmi3GetString"), |inst| {
            let vrs = in_slice(valueReferences, nValueReferences, "valueReferences[]")?;
            check_n_values(nValueReferences, nValues)?;
            let _ = out_slice(values, nValues, "values[]")?;
            get_values(inst, vrs, Kind::String, |_, _| {})
        })
    }
}

/// `fmi3SetFloat64`.
#[no_mangle]
pub unsafe extern "C" fn fmi3SetFloat64(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: size_t,
    values: *const fmi3Float64,
    nValues: size_t,
) -> fmi3Status {
    unsafe {
        with_instance(instance, state::SET.named("fmi3SetFloat64"), |inst| {
            let vrs = in_slice(valueReferences, nValueReferences, "valueReferences[]")?;
            check_n_values(nValueReferences, nValues)?;
            let vals = in_slice(values, nValues, "values[]")?;
            refuse_time(vrs)?;
            inst.set(vrs, Kind::Real, |i| Value::Real(vals[i]))
        })
    }
}

/// `fmi3SetInt32`.
#[no_mangle]
pub unsafe extern "C" fn fmi3SetInt32(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: size_t,
    values: *const fmi3Int32,
    nValues: size_t,
) -> fmi3Status {
    unsafe {
        with_instance(instance, state::SET.named("fmi3SetInt32"), |inst| {
            let vrs = in_slice(valueReferences, nValueReferences, "valueReferences[]")?;
            check_n_values(nValueReferences, nValues)?;
            let vals = in_slice(values, nValues, "values[]")?;
            refuse_time(vrs)?;
            inst.set(vrs, Kind::Integer, |i| Value::Integer(vals[i]))
        })
    }
}

/// `fmi3SetBoolean`: every value must be 0 or 1 (a C `bool`); any other byte is refused,
/// naming the element and the variable, and nothing of the batch is written.
#[no_mangle]
pub unsafe extern "C" fn fmi3SetBoolean(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: size_t,
    values: *const fmi3Boolean,
    nValues: size_t,
) -> fmi3Status {
    unsafe {
        with_instance(instance, state::SET.named("fmi3SetBoolean"), |inst| {
            let vrs = in_slice(valueReferences, nValueReferences, "valueReferences[]")?;
            check_n_values(nValueReferences, nValues)?;
            let vals = in_slice(values, nValues, "values[]")?;
            refuse_time(vrs)?;
            if let Some(i) = vals.iter().position(|&b| b != FMI3_TRUE && b != FMI3_FALSE) {
                let name = variables::find(vrs[i]).map_or("an unknown variable", |v| v.name);
                return Err(Failure::error(format!(
                    "value refused: values[{i}] = {} for {name} (value reference {}): an fmi3Boolean must be \
                     fmi3True (1) or fmi3False (0)",
                    vals[i], vrs[i]
                )));
            }
            inst.set(vrs, Kind::Boolean, |i| Value::Boolean(vals[i] == FMI3_TRUE))
        })
    }
}

/// `fmi3SetString`: there are no String variables, so any value reference is refused.
#[no_mangle]
pub unsafe extern "C" fn fmi3SetString(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: size_t,
    values: *const fmi3String,
    nValues: size_t,
) -> fmi3Status {
    unsafe {
        with_instance(instance, state::SET.named("fmi3SetString"), |inst| {
            let vrs = in_slice(valueReferences, nValueReferences, "valueReferences[]")?;
            check_n_values(nValueReferences, nValues)?;
            let _ = in_slice(values, nValues, "values[]")?;
            refuse_time(vrs)?;
            // every value reference fails its lookup as a String first: no value is read
            inst.set(vrs, Kind::String, |_| Value::Boolean(false))
        })
    }
}

/// The body of a getter or setter of a type without variables: fmi3OK for no value
/// references, else fmi3Error naming the first one (and what it is, if it is one).
///
/// # Safety
/// `vrs` is null or points to `nvr` value references.
unsafe fn no_variables_of(instance: fmi3Instance, call: Call, vrs: *const fmi3ValueReference, nvr: usize, ty: &'static str) -> fmi3Status {
    with_instance(instance, call, |_| {
        // SAFETY: the caller's contract.
        let vrs = unsafe { in_slice(vrs, nvr, "valueReferences[]")? };
        let Some(&vr) = vrs.first() else { return Ok(Status::Ok) };
        let what = match variables::find(vr) {
            Some(v) => format!("{} (type {})", v.name, fmi3_type(v.kind())),
            None if vr == TIME_VR => "time (type Float64)".to_string(),
            None => "unknown".to_string(),
        };
        Err(Failure::error(format!("value reference {vr} is {what}: this FMU has no {ty} variables")))
    })
}

/// Declares `fmi3Get{ty}` and `fmi3Set{ty}` of a type without variables.
macro_rules! no_variables {
    ($get:ident, $set:ident, $t:ty, $ty:literal) => {
        #[doc = concat!("`", stringify!($get), "`: this FMU has no ", $ty, " variables.")]
        #[no_mangle]
        pub unsafe extern "C" fn $get(
            instance: fmi3Instance,
            valueReferences: *const fmi3ValueReference,
            nValueReferences: size_t,
            values: *mut $t,
            nValues: size_t,
        ) -> fmi3Status {
            let _ = (values, nValues);
            unsafe { no_variables_of(instance, state::GET.named(stringify!($get)), valueReferences, nValueReferences, $ty) }
        }

        #[doc = concat!("`", stringify!($set), "`: this FMU has no ", $ty, " variables.")]
        #[no_mangle]
        pub unsafe extern "C" fn $set(
            instance: fmi3Instance,
            valueReferences: *const fmi3ValueReference,
            nValueReferences: size_t,
            values: *const $t,
            nValues: size_t,
        ) -> fmi3Status {
            let _ = (values, nValues);
            unsafe { no_variables_of(instance, state::SET.named(stringify!($set)), valueReferences, nValueReferences, $ty) }
        }
    };
}

no_variables!(fmi3GetFloat32, fmi3SetFloat32, f32, "Float32");
no_variables!(fmi3GetInt8, fmi3SetInt8, i8, "Int8");
no_variables!(fmi3GetUInt8, fmi3SetUInt8, u8, "UInt8");
no_variables!(fmi3GetInt16, fmi3SetInt16, i16, "Int16");
no_variables!(fmi3GetUInt16, fmi3SetUInt16, u16, "UInt16");
no_variables!(fmi3GetUInt32, fmi3SetUInt32, u32, "UInt32");
no_variables!(fmi3GetInt64, fmi3SetInt64, i64, "Int64");
no_variables!(fmi3GetUInt64, fmi3SetUInt64, u64, "UInt64");

/// `fmi3GetBinary`: this FMU has no Binary variables.
#[no_mangle]
pub unsafe extern "C" fn fmi3GetBinary(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: size_t,
    valueSizes: *mut size_t,
    values: *mut fmi3Binary,
    nValues: size_t,
) -> fmi3Status {
    let _ = (valueSizes, values, nValues);
    unsafe { no_variables_of(instance, state::GET.named("fmi3GetBinary"), valueReferences, nValueReferences, "Binary") }
}

/// `fmi3SetBinary`: this FMU has no Binary variables.
#[no_mangle]
pub unsafe extern "C" fn fmi3SetBinary(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: size_t,
    valueSizes: *const size_t,
    values: *const fmi3Binary,
    nValues: size_t,
) -> fmi3Status {
    let _ = (valueSizes, values, nValues);
    unsafe { no_variables_of(instance, state::SET.named("fmi3SetBinary"), valueReferences, nValueReferences, "Binary") }
}

/// `fmi3GetClock`: this FMU has no clocks.
#[no_mangle]
pub unsafe extern "C" fn fmi3GetClock(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: size_t,
    values: *mut fmi3Clock,
) -> fmi3Status {
    let _ = values;
    unsafe { no_variables_of(instance, state::GET.named("fmi3GetClock"), valueReferences, nValueReferences, "Clock") }
}

/// `fmi3SetClock`: this FMU has no clocks.
#[no_mangle]
pub unsafe extern "C" fn fmi3SetClock(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: size_t,
    values: *const fmi3Clock,
) -> fmi3Status {
    let _ = values;
    unsafe { no_variables_of(instance, state::SET.named("fmi3SetClock"), valueReferences, nValueReferences, "Clock") }
}
