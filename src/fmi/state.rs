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
            guid: i.guid.clone(),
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
            return Err(format!("not an FMU state of this library (format '{}')", self.format));
        }
        if self.version != VERSION {
            return Err(format!("FMU state version {} is not supported (this build reads {VERSION})", self.version));
        }
        if self.guid != i.guid {
            return Err(format!("the FMU state belongs to another model (GUID {}, this is {})", self.guid, i.guid));
        }
        if self.values.reals.len() != i.table.variables.len() || self.values.ints.len() != i.table.variables.len() {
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
        i.model.restore(&self.values, self.start_time, &self.model).map_err(|ModelError(m)| m)?;
        i.phase = self.phase;
        i.time = self.time;
        i.start_time = self.start_time;
        i.stop_time = self.stop_time;
        i.values = self.values.clone();
        i.mark_outputs_stale();
        Ok(())
    }

    pub fn to_bytes(&self) -> Vec<u8> {
        postcard::to_stdvec(self).expect("a snapshot always serializes")
    }

    pub fn from_bytes(bytes: &[u8]) -> Result<Self, String> {
        let (snap, rest): (Snapshot, &[u8]) =
            postcard::take_from_bytes(bytes).map_err(|e| format!("the serialized FMU state is corrupt ({e})"))?;
        if !rest.is_empty() {
            return Err(format!("the serialized FMU state has {} trailing bytes", rest.len()));
        }
        Ok(snap)
    }
}
