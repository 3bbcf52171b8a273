//! FMU state: get/set and (de)serialization. A snapshot holds everything an
//! instance needs to continue bit for bit: the state machine, time, all values
//! and the model's own state. Serialized with serde (postcard), versioned,
//! tagged with the model's GUID.

use super::instance::{Instance, Phase};
use super::model::{ModelError, Values};
use serde::{Deserialize, Serialize};

pub const FORMAT: &str = "tank-impedance/fmi2-state";
pub const VERSION: u32 = 1;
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

/// What an `fmi2FMUstate` points to.
pub struct StateBox {
    pub magic: u64,
    pub snapshot: Snapshot,
}

impl Snapshot {
    pub fn of(i: &Instance) -> Self {
        Self {
            format: FORMAT.into(),
            version: VERSION,
            guid: i.guid.to_string(),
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
        if self.format != FORMAT {
            return Err(format!(
                "not an FMU state of this library (format '{}')",
                self.format
            ));
        }
        if self.version != VERSION {
            return Err(format!(
                "FMU state version {} is not supported (this build reads {VERSION})",
                self.version
            ));
        }
        if self.guid != i.guid {
            return Err(format!(
                "the FMU state belongs to another model (GUID {}, this is {})",
                self.guid, i.guid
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
