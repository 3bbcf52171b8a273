//! The paper's section 5 as scenario files, and the sampled-data runner that
//! closes the loop of a `tank-impedance-core` controller and its plant.
//!
//! * [`scenario`]: the TOML scenario (serde), the presets `free`, `step` and
//!   `random`, the trajectory, the schedules of eq. (22), the external force.
//! * [`runner`]: the loop exactly as a co-simulation runs it (a force held over
//!   each step, the plant integrated exactly under it) and its summary;
//!   [`csv_sink`]: its CSV rows (feature `files`, with the scenario files).
//! * [`studies`]: the named studies docs/results.md publishes.
//! * [`arm_plant`], [`contact`]: an arm as a plant (RK4 over a held step,
//!   its energy books) and the table under its flange.
//! * [`panda`]: the Panda's joint-space experiment (`simulate --scenario
//!   panda-joints`) and the loop both arm experiments share;
//!   [`robot_model`]: where they take the robot model from.
//! * [`panda_cartesian`]: the task-space experiment (`--scenario
//!   panda-cartesian`): a circle, a table, a new goal.
//! * [`panda_pose`]: the pose impedance on the Panda (position and
//!   orientation, joint torques out, the arm's limits).

pub mod arm_plant;
pub mod contact;
#[cfg(feature = "files")]
pub mod csv_sink;
pub mod panda;
pub mod panda_cartesian;
pub mod panda_pose;
pub mod robot_model;
pub mod runner;
pub mod scenario;
pub mod studies;

pub use arm_plant::{
    ArmPlant, ArmState, StepTooLong, SubstepOutOfRange, DEFAULT_SUBSTEP, MAX_STEP,
    REFERENCE_SUBSTEP, SUBSTEP_RANGE,
};
pub use contact::Table;
#[cfg(feature = "files")]
pub use csv_sink::CsvSink;
pub use robot_model::RobotModelSource;
pub use runner::{
    check, run, step_count, step_length, RunResult, RunSpec, Summary, DIVERGENCE_LIMIT,
};
pub use scenario::{Preset, Scenario};

use std::fmt;

/// A scenario key, or a run's setting, that is not what the runner needs:
/// the key as users write it (`tank.T_0`, `impedance.K.amplitude`, `dt_max`)
/// and why.
#[derive(Debug, Clone, PartialEq)]
pub struct ConfigError {
    pub name: String,
    pub reason: String,
}

impl ConfigError {
    pub fn new(name: impl Into<String>, reason: impl Into<String>) -> Self {
        Self {
            name: name.into(),
            reason: reason.into(),
        }
    }
}

impl fmt::Display for ConfigError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}: {}", self.name, self.reason)
    }
}

impl std::error::Error for ConfigError {}

/// A controller's or plant's parameter error, under the name the core gave it.
impl From<tank_impedance_core::ConfigError> for ConfigError {
    fn from(e: tank_impedance_core::ConfigError) -> Self {
        Self::new(e.name, e.reason.as_str())
    }
}
