//! FMU state: get/set and (de)serialization. A snapshot holds everything an
//! instance needs to continue bit for bit: the state machine, time, all values
//! and the model's own state. Serialized with serde (postcard), versioned,
//! tagged with the model's GUID.

use crate::instance::{Call, Instance, Interface, Phase};
use crate::model::{ModelError, Values};
use crate::status::{Outcome, Status};
use serde::{Deserialize, Serialize};
use std::ffi::c_void;

/// The format tag of a state saved through `interface`: an FMI 2.0 state is
/// refused by an FMI 3.0 instance and the other way round (their value
/// references and state machines differ).
pub fn format(interface: Interface) -> &'static str {
    match interface {
        Interface::Fmi2 => "tank-impedance/fmi2-state",
        Interface::Fmi3 => "tank-impedance/fmi3-state",
    }
}
/// 2: the controller's memory was split into the paper's tank, the reference and
/// the model-error component (CHANGELOG.md); a version-1 state is refused.
pub const VERSION: u32 = 2;
pub const STATE_MAGIC: u64 = 0x7374_6174_6531_0001;

#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Snapshot {
    pub format: String,
    pub version: u32,
    pub guid: String,
    pub phase: Phase,
    pub time: f64,
    pub start_time: f64,
    pub stop_time: Option<f64>,
    pub values: Values,
    pub model: Vec<u8>,
}

impl Snapshot {
    pub fn of(i: &Instance) -> Self {
        Self {
            format: format(i.interface).into(),
            version: VERSION,
            guid: i.token.to_string(),
            phase: i.phase,
            time: i.time,
            start_time: i.start_time,
            stop_time: i.stop_time,
            values: i.values.clone(),
            model: i.model.save(),
        }
    }

    /// Checks that this snapshot belongs to `i`'s model.
    pub fn check(&self, i: &Instance) -> Result<(), String> {
        if self.format != format(i.interface) {
            let other = [Interface::Fmi2, Interface::Fmi3]
                .into_iter()
                .find(|&v| self.format == format(v));
            return Err(match other {
                Some(v) => format!(
                    "the FMU state was saved through {v:?}; this instance is {:?} (states do not cross FMI versions)",
                    i.interface
                ),
                None => format!("not an FMU state of this library (format '{}')", self.format),
            });
        }
        if self.version != VERSION {
            return Err(format!(
                "FMU state version {} is not supported (this build reads {VERSION})",
                self.version
            ));
        }
        if self.guid != i.token {
            return Err(format!(
                "the FMU state belongs to another model (GUID {}, this is {})",
                self.guid, i.token
            ));
        }
        if self.values.reals.len() != i.table.variables.len()
            || self.values.ints.len() != i.table.variables.len()
        {
            return Err("the FMU state's variable count does not match this model".into());
        }
        if matches!(self.phase, Phase::Fatal) {
            return Err("cannot restore a fatal state".into());
        }
        Ok(())
    }

    /// Restores `i` from this snapshot; on error `i` is unchanged.
    pub fn apply(&self, i: &mut Instance) -> Result<(), String> {
        self.check(i)?;
        i.model
            .restore(&self.values, self.start_time, &self.model)
            .map_err(|ModelError(m)| m)?;
        i.phase = self.phase;
        i.time = self.time;
        i.start_time = self.start_time;
        i.stop_time = self.stop_time;
        i.values = self.values.clone();
        i.mark_outputs_stale();
        Ok(())
    }

    /// `MAGIC_BYTES`, the format version (u32 LE), the CRC-32 of the payload
    /// (u32 LE), then the postcard payload. The checksum makes any corruption
    /// of a stored blob an error instead of a silently different state.
    pub fn to_bytes(&self) -> Vec<u8> {
        let payload = postcard::to_stdvec(self).expect("a snapshot always serializes");
        let mut out = Vec::with_capacity(HEADER + payload.len());
        out.extend_from_slice(MAGIC_BYTES);
        out.extend_from_slice(&VERSION.to_le_bytes());
        out.extend_from_slice(&crc32fast::hash(&payload).to_le_bytes());
        out.extend_from_slice(&payload);
        out
    }

    pub fn from_bytes(bytes: &[u8]) -> Result<Self, String> {
        if bytes.len() < HEADER || &bytes[..4] != MAGIC_BYTES {
            return Err(format!(
                "not a serialized FMU state of this library ({} bytes, no header)",
                bytes.len()
            ));
        }
        let word = |i: usize| u32::from_le_bytes(bytes[i..i + 4].try_into().expect("4 bytes"));
        let (version, crc, payload) = (word(4), word(8), &bytes[HEADER..]);
        if version != VERSION {
            return Err(format!("serialized FMU state version {version} is not supported (this build reads {VERSION})"));
        }
        if crc32fast::hash(payload) != crc {
            return Err(
                "the serialized FMU state is corrupt or truncated (checksum mismatch)".into(),
            );
        }
        let (snap, rest): (Snapshot, &[u8]) = postcard::take_from_bytes(payload)
            .map_err(|e| format!("the serialized FMU state is corrupt ({e})"))?;
        if !rest.is_empty() {
            return Err(format!(
                "the serialized FMU state has {} trailing bytes",
                rest.len()
            ));
        }
        Ok(snap)
    }
}

/// The first bytes of every serialized FMU state.
pub const MAGIC_BYTES: &[u8; 4] = b"TIFS";
const HEADER: usize = 12;

/// What an FMU-state pointer (`fmi2FMUstate`, `fmi3FMUState`) points to.
pub struct StateBox {
    pub magic: u64,
    pub snapshot: Snapshot,
}

/// The snapshot behind an FMU-state pointer, if it is one of ours.
///
/// # Safety
/// `s` is null or points to readable memory at least as large as a
/// [`StateBox`]'s header (one of this module's, or an importer's pointer the
/// magic number refuses).
unsafe fn state_box<'a>(s: *mut c_void) -> Option<&'a mut StateBox> {
    if s.is_null() {
        return None;
    }
    let b = s as *mut StateBox;
    // SAFETY: non-null and readable, as the caller promises; the magic number
    // is read through the raw pointer, before any reference to it is formed
    if unsafe { std::ptr::addr_of!((*b).magic).read() } != STATE_MAGIC {
        return None;
    }
    // SAFETY: an FMU state from get/deserialize (magic-checked)
    Some(unsafe { &mut *b })
}

/// Stores `snapshot` in `*slot`: overwrites the state there (as the
/// standards ask) or boxes a new one when it is null.
///
/// # Safety
/// `slot` is non-null and valid.
unsafe fn store(
    i: &Instance,
    function: &str,
    slot: *mut *mut c_void,
    snapshot: Snapshot,
) -> Outcome {
    // SAFETY: a valid slot
    let slot = unsafe { &mut *slot };
    match unsafe { state_box(*slot) } {
        Some(existing) => existing.snapshot = snapshot,
        None if slot.is_null() => {
            *slot = Box::into_raw(Box::new(StateBox {
                magic: STATE_MAGIC,
                snapshot,
            })) as *mut c_void
        }
        None => {
            return Err(i.fail(
                function,
                "*FMUState is neither null nor a state of this library",
            ))
        }
    }
    Ok(())
}

/// `fmi2GetFMUstate` / `fmi3GetFMUState`.
///
/// # Safety
/// `slot` is null or a valid pointer to an FMU-state slot.
pub unsafe fn get(i: &mut Instance, function: &str, slot: *mut *mut c_void) -> Outcome {
    i.check_phase(function, Call::GetState)?;
    if slot.is_null() {
        return Err(i.fail(function, "FMUstate is null"));
    }
    unsafe { store(i, function, slot, Snapshot::of(i)) }?;
    i.log(
        Status::Ok,
        "logEvents",
        &format!("state saved at t = {}", i.time),
    );
    Ok(())
}

/// `fmi2SetFMUstate` / `fmi3SetFMUState`.
///
/// # Safety
/// `state` is null or an FMU state of this library.
pub unsafe fn set(i: &mut Instance, function: &str, state: *mut c_void) -> Outcome {
    i.check_phase(function, Call::SetState)?;
    let Some(b) = (unsafe { state_box(state) }) else {
        return Err(i.fail(function, "FMUstate is null or not a state of this library"));
    };
    b.snapshot.apply(i).map_err(|m| i.fail(function, m))?;
    i.log(
        Status::Ok,
        "logEvents",
        &format!("state restored to t = {}", i.time),
    );
    Ok(())
}

/// `fmi2FreeFMUstate` / `fmi3FreeFMUState`.
///
/// # Safety
/// `slot` is null or a valid pointer to an FMU-state slot.
pub unsafe fn free(i: &mut Instance, function: &str, slot: *mut *mut c_void) -> Outcome {
    if slot.is_null() {
        return Err(i.fail(function, "FMUstate is null"));
    }
    // SAFETY: a valid slot
    let slot = unsafe { &mut *slot };
    if slot.is_null() {
        return Ok(()); // freeing nothing is fine
    }
    match unsafe { state_box(*slot) } {
        Some(b) => {
            b.magic = 0;
            drop(unsafe { Box::from_raw(*slot as *mut StateBox) });
            *slot = std::ptr::null_mut();
            Ok(())
        }
        None => Err(i.fail(function, "*FMUstate is not a state of this library")),
    }
}

/// `fmi2SerializedFMUstateSize` / `fmi3SerializedFMUStateSize`.
///
/// # Safety
/// `state` is null or an FMU state of this library; `size` null or valid.
pub unsafe fn serialized_size(
    i: &Instance,
    function: &str,
    state: *mut c_void,
    size: *mut usize,
) -> Outcome {
    let Some(b) = (unsafe { state_box(state) }) else {
        return Err(i.fail(function, "FMUstate is null or not a state of this library"));
    };
    if size.is_null() {
        return Err(i.fail(function, "size is null"));
    }
    unsafe { *size = b.snapshot.to_bytes().len() };
    Ok(())
}

/// `fmi2SerializeFMUstate` / `fmi3SerializeFMUState`.
///
/// # Safety
/// `state` is null or an FMU state of this library; `buffer` null or `size`
/// writable bytes.
pub unsafe fn serialize(
    i: &Instance,
    function: &str,
    state: *mut c_void,
    buffer: *mut u8,
    size: usize,
) -> Outcome {
    let Some(b) = (unsafe { state_box(state) }) else {
        return Err(i.fail(function, "FMUstate is null or not a state of this library"));
    };
    let bytes = b.snapshot.to_bytes();
    if buffer.is_null() || size < bytes.len() {
        return Err(i.fail(
            function,
            format!(
                "buffer of {size} bytes (null: {}) cannot hold {} bytes",
                buffer.is_null(),
                bytes.len()
            ),
        ));
    }
    // SAFETY: size >= bytes.len() bytes behind buffer
    unsafe { std::ptr::copy_nonoverlapping(bytes.as_ptr(), buffer, bytes.len()) };
    Ok(())
}

/// `fmi2DeSerializeFMUstate` / `fmi3DeserializeFMUState`: a blob of another
/// model, another FMI version, another format version or a corrupt one is refused.
///
/// # Safety
/// `bytes` null or `size` readable bytes; `slot` null or a valid slot.
pub unsafe fn deserialize(
    i: &Instance,
    function: &str,
    bytes: *const u8,
    size: usize,
    slot: *mut *mut c_void,
) -> Outcome {
    if bytes.is_null() || slot.is_null() {
        return Err(i.fail(function, "serializedState or FMUstate is null"));
    }
    // SAFETY: size bytes behind bytes
    let bytes = unsafe { std::slice::from_raw_parts(bytes, size) };
    let snapshot = Snapshot::from_bytes(bytes)
        .and_then(|s| s.check(i).map(|_| s))
        .map_err(|m| i.fail(function, m))?;
    unsafe { store(i, function, slot, snapshot) }
}
