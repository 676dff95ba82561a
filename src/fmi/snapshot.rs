//! Saved FMU states (`fmi2GetFMUstate` …) and their serialized form.
//!
//! In memory, an FMU state is a clone of the instance's [`Core`] (see there for what is left
//! out), kept in the instance that made it under the serial number of its handle (see
//! `registry`).
//!
//! Serialized layout, version [`FORMAT_VERSION`], all numbers little-endian, f64 as their
//! IEEE-754 bits (so a continuation from a deserialized state is bit-identical):
//!
//! | offset | size | content |
//! |---|---|---|
//! | 0 | 8 | magic `b"ESHIPFMU"` |
//! | 8 | 4 | format version (u32) |
//! | 12 | 8 | FNV-1a-64 hash of the GUID (u64): a blob of another interface is refused |
//! | 20 | 8 | payload length in bytes (u64) |
//! | 28 | … | payload |
//! | end − 8 | 8 | FNV-1a-64 checksum of every byte before it (u64) |
//!
//! Payload: state-machine state (u8), flags (u8: bit 0 plant built, bit 1 stopTime
//! defined, bit 2 terminated), status of the last DoStep (u8), time, startTime, stopTime
//! (3 × f64), the continuous state (N_STATES × f64), then every parameter and input of the
//! variable table in table order (Real f64, Integer i32, Boolean u8), then the solver's
//! carried state (see [`write_solver`]), then, if the plant is built, its discrete state
//! (`Plant::discrete`: pitch interlocks, the maneuver tracker, the switchgear — breakers,
//! relay timers, trips, thruster start interlocks, the standby start — and the quality-of-supply
//! tracker, the extremes since `maneuver.start` and the energies since the start of the run,
//! N_DISCRETE × f64; version 3 added the
//! switchgear and the quality tracker; version 4 the extremes, the checksum, the PI step
//! control's memory and the stiff method's kept Jacobian in the solver's carried state;
//! version 5 the stiff method's known Jacobian pattern after it; version 6 the located
//! extremes' windows, the last two samples of every tracked signal, after each tracker's record,
//! and the pattern inside the stiff method's state, without its autonomy flag; version 7 the
//! energy tracker, docs/model.md §16b.2, at the end of the discrete state).
//! Outputs are not stored: they are recomputed from the state. The plant's derived
//! quantities are rebuilt from the parameters. A change of this layout bumps
//! [`FORMAT_VERSION`], which changes the GUID (version 4 added the checksum, together with the extremes).
//!
//! The checksum refuses every blob with one changed byte (so every flipped bit), wherever it
//! is: one step of FNV-1a, `h ← (h ⊕ b)·P` with the odd prime `P`, is injective in the byte
//! `b` for a given `h` and a bijection of `h` for a given `b` (multiplication by an odd number
//! is invertible modulo 2⁶⁴), so two blobs of the same length that differ in one byte reach
//! different hashes; a change of the stored checksum itself no longer matches. More changes
//! at once pass only by a 2⁻⁶⁴ chance.

use crate::model::{Plant, N_DISCRETE, N_STATES};

use super::instance::Core;
use crate::solver::{Method, Rkm};
use super::state::ModelState;
use super::types::Status;
use super::variables::{Access, Data, Value, VARIABLES};

/// Version of the serialized layout (enters the GUID).
pub const FORMAT_VERSION: u32 = 7;
/// First bytes of a serialized state.
pub const MAGIC: [u8; 8] = *b"ESHIPFMU";
/// Header length in bytes.
pub const HEADER_LEN: usize = 28;
/// Checksum length in bytes (at the end of the blob).
pub const CHECKSUM_LEN: usize = 8;

/// FNV-1a, 64 bit.
pub fn fnv1a64(bytes: &[u8]) -> u64 {
    let mut h: u64 = 0xcbf2_9ce4_8422_2325;
    for b in bytes {
        h ^= u64::from(*b);
        h = h.wrapping_mul(0x0000_0100_0000_01b3);
    }
    h
}

fn put_f64(out: &mut Vec<u8>, x: f64) {
    out.extend_from_slice(&x.to_bits().to_le_bytes());
}

/// Serializes `core` for the FMU whose GUID is `guid`.
pub fn serialize(core: &Core, guid: &str) -> Vec<u8> {
    let mut p = Vec::with_capacity(256 + 9 * VARIABLES.len());
    p.push(core.mode.code());
    let flags = u8::from(core.plant.is_some())
        | (u8::from(core.stop_time.is_some()) << 1)
        | (u8::from(core.terminated) << 2);
    p.push(flags);
    p.push(core.last_step.raw() as u8);
    put_f64(&mut p, core.time);
    put_f64(&mut p, core.start_time);
    put_f64(&mut p, core.stop_time.unwrap_or(0.0));
    for x in core.y {
        put_f64(&mut p, x);
    }
    for v in VARIABLES.iter().filter(|v| v.is_settable()) {
        match v.get(&core.data) {
            Value::Real(x) => put_f64(&mut p, x),
            Value::Integer(i) => p.extend_from_slice(&i.to_le_bytes()),
            Value::Boolean(b) => p.push(u8::from(b)),
        }
    }
    write_solver(&core.solver, &mut p);
    // The plant's discrete state (Plant::discrete), when built.
    if let Some(plant) = &core.plant {
        for x in plant.discrete() {
            put_f64(&mut p, x);
        }
    }

    let mut out = Vec::with_capacity(HEADER_LEN + p.len());
    out.extend_from_slice(&MAGIC);
    out.extend_from_slice(&FORMAT_VERSION.to_le_bytes());
    out.extend_from_slice(&fnv1a64(guid.as_bytes()).to_le_bytes());
    out.extend_from_slice(&(p.len() as u64).to_le_bytes());
    out.extend_from_slice(&p);
    let sum = fnv1a64(&out);
    out.extend_from_slice(&sum.to_le_bytes());
    out
}

/// The solver's carried state: its step-size proposal (u8 flag: 1 = defined, then f64), the
/// PI step control's memory (f64, the last accepted error norm) and the stiff method's
/// state (`rosenbrock::Work::save`: flag, age, factored step, f_t, the N × N Jacobian, then
/// its known pattern, `fdpattern::KnownPattern::save`: N row masks, a flag and a counter;
/// N² + 2N + 5 f64).
/// Its tolerances are parameters (already stored); its counters are diagnostics only and
/// start again from zero; its stage buffers are scratch, recomputed by every call.
fn write_solver(s: &Rkm<N_STATES>, out: &mut Vec<u8>) {
    let h = s.step_proposal();
    out.push(u8::from(h.is_some()));
    put_f64(out, h.unwrap_or(0.0));
    put_f64(out, s.controller_memory());
    for w in s.stiff_state() {
        put_f64(out, w);
    }
}

/// Reads back what [`write_solver`] wrote.
fn read_solver(r: &mut Reader<'_>, core: &mut Core) -> Result<(), String> {
    let defined = r.u8()?;
    let h = r.f64()?;
    let proposal = match defined {
        0 => None,
        1 if h.is_finite() && h > 0.0 => Some(h),
        _ => return Err(format!("invalid solver step proposal (flag {defined}, h = {h})")),
    };
    let err_prev = r.f64()?;
    let mut stiff = vec![0.0; Rkm::<N_STATES>::STIFF_WORDS];
    for w in stiff.iter_mut() {
        *w = r.f64()?;
    }
    let mut solver = Rkm::new(core.data.tolerances);
    let method = Method::from_code(core.data.solver_method)?;
    solver.set_method(method);
    solver.set_pi_control(core.data.pi_control_for(method));
    solver.set_step_proposal(proposal);
    solver.set_controller_memory(err_prev);
    solver.set_stiff_state(&stiff)?;
    core.solver = solver;
    Ok(())
}

/// A cursor over the payload.
struct Reader<'a> {
    bytes: &'a [u8],
    pos: usize,
}

impl<'a> Reader<'a> {
    fn take(&mut self, n: usize) -> Result<&'a [u8], String> {
        let end = self.pos.checked_add(n).filter(|e| *e <= self.bytes.len());
        let Some(end) = end else {
            return Err(format!("truncated: needs {n} more bytes at payload offset {}", self.pos));
        };
        let s = &self.bytes[self.pos..end];
        self.pos = end;
        Ok(s)
    }
    fn u8(&mut self) -> Result<u8, String> {
        Ok(self.take(1)?[0])
    }
    fn f64(&mut self) -> Result<f64, String> {
        let mut b = [0u8; 8];
        b.copy_from_slice(self.take(8)?);
        Ok(f64::from_bits(u64::from_le_bytes(b)))
    }
    fn i32(&mut self) -> Result<i32, String> {
        let mut b = [0u8; 4];
        b.copy_from_slice(self.take(4)?);
        Ok(i32::from_le_bytes(b))
    }
}

/// Parses a serialized state made by [`serialize`] for the same GUID; refuses a foreign,
/// truncated, over-long or wrong-version blob, and values that the variables' own checks
/// refuse.
pub fn deserialize(bytes: &[u8], guid: &str) -> Result<Core, String> {
    if bytes.len() < HEADER_LEN + CHECKSUM_LEN {
        return Err(format!(
            "{} bytes: shorter than the {HEADER_LEN}-byte header and the {CHECKSUM_LEN}-byte checksum",
            bytes.len()
        ));
    }
    if bytes[0..8] != MAGIC {
        return Err("not an ElectricShip FMU state (wrong magic)".to_string());
    }
    let mut u4 = [0u8; 4];
    u4.copy_from_slice(&bytes[8..12]);
    let version = u32::from_le_bytes(u4);
    if version != FORMAT_VERSION {
        return Err(format!("format version {version}, this FMU reads version {FORMAT_VERSION}"));
    }
    let mut u8b = [0u8; 8];
    u8b.copy_from_slice(&bytes[12..20]);
    if u64::from_le_bytes(u8b) != fnv1a64(guid.as_bytes()) {
        return Err("made by an FMU with another GUID".to_string());
    }
    u8b.copy_from_slice(&bytes[20..28]);
    let len = u64::from_le_bytes(u8b);
    let actual = (bytes.len() - HEADER_LEN - CHECKSUM_LEN) as u64;
    if len != actual {
        return Err(format!("payload length {len} declared, {actual} bytes present"));
    }
    let (body, sum) = bytes.split_at(bytes.len() - CHECKSUM_LEN);
    u8b.copy_from_slice(sum);
    if u64::from_le_bytes(u8b) != fnv1a64(body) {
        return Err("checksum mismatch: the blob was changed after fmi2SerializeFMUstate".to_string());
    }
    let mut r = Reader { bytes: &body[HEADER_LEN..], pos: 0 };
    let mut core = Core::default();
    let mode = r.u8()?;
    core.mode = ModelState::from_code(mode)
        .filter(|m| !matches!(m, ModelState::StartAndEnd | ModelState::StepInProgress | ModelState::Fatal))
        .ok_or_else(|| format!("invalid state code {mode}"))?;
    let flags = r.u8()?;
    if flags & !0b111 != 0 {
        return Err(format!("invalid flags {flags:#x}"));
    }
    let last = r.u8()?;
    core.last_step = Status::from_raw(i32::from(last))
        .filter(|s| matches!(s, Status::Ok | Status::Discard))
        .ok_or_else(|| format!("invalid step status {last}"))?;
    core.time = r.f64()?;
    core.start_time = r.f64()?;
    let stop = r.f64()?;
    core.stop_time = (flags & 0b10 != 0).then_some(stop);
    core.terminated = flags & 0b100 != 0;
    for (i, x) in core.y.iter_mut().enumerate() {
        *x = r.f64()?;
        if !x.is_finite() {
            return Err(format!("state {i} is not finite"));
        }
    }
    if !core.time.is_finite() || !core.start_time.is_finite() || !stop.is_finite() {
        return Err("a time is not finite".to_string());
    }
    // every value is read first; vessel.preset is written first, so that its replacement of
    // the parameters (preset.rs) cannot touch the saved values written after it
    let mut values = Vec::new();
    for v in VARIABLES.iter().filter(|v| v.is_settable()) {
        let value = match v.access {
            Access::Real { .. } => Value::Real(r.f64()?),
            Access::Integer { .. } => Value::Integer(r.i32()?),
            Access::Boolean { .. } => match r.u8()? {
                0 => Value::Boolean(false),
                1 => Value::Boolean(true),
                b => return Err(format!("{}: invalid Boolean byte {b}", v.name)),
            },
        };
        v.check(value)?;
        values.push((v, value));
    }
    let mut data = Data::default();
    values.sort_by_key(|(v, _)| v.vr != super::preset::VR_PRESET);
    for (v, value) in values {
        v.set(&mut data, value);
    }
    core.data = data;
    read_solver(&mut r, &mut core)?;
    let mut discrete = [0.0; N_DISCRETE];
    if flags & 1 != 0 {
        for x in discrete.iter_mut() {
            *x = r.f64()?;
        }
    }
    if r.pos != r.bytes.len() {
        return Err(format!("{} bytes left over after the payload", r.bytes.len() - r.pos));
    }
    let initialized = matches!(
        core.mode,
        ModelState::StepComplete | ModelState::StepFailed | ModelState::StepCanceled | ModelState::Terminated
    );
    if initialized && flags & 1 == 0 {
        return Err(format!("state {} without a plant", core.mode.name()));
    }
    if flags & 1 != 0 {
        let mut plant = Plant::new(core.data.params).map_err(|e| format!("the model refused the saved parameters: {e}"))?;
        plant.inputs = core.data.inputs;
        plant.set_discrete(&discrete).map_err(|e| e.to_string())?;
        core.plant = Some(plant);
    }
    core.outputs_valid = false;
    Ok(core)
}
