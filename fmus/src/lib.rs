//! The tank-impedance FMUs: one shared library (this crate's cdylib) holds
//! every model, for FMI 2.0 and FMI 3.0 co-simulation alike.
//!
//! | model | adapter | what it is |
//! |---|---|---|
//! | `TankImpedanceController` (`…3` for N = 3) | [`ControllerFmu`] | the controller of `tank-impedance-core` |
//! | `ImpedancePlant` (`…3`) | [`PlantFmu`] | the point-mass robot (11), with friction and a wall |
//! | `ImpedanceScenario` (`…3`) | [`ScenarioFmu`] | the paper's experiments as a source |
//! | `TankImpedanceController7`, `ImpedanceScenario7` | the same, N = 7 | joint-space control of a 7-joint arm |
//! | `PandaJoints` | [`PandaJointsFmu`] | the Franka Emika Panda in joint space (`tank-impedance-arm`) |
//! | `PandaCartesian` | [`PandaCartesianFmu`] | the Panda seen from its flange, with Khatib's operational-space quantities |
//! | `TankImpedancePose` | [`PoseFmu`] | the pose impedance with the tank, joint torques out (7 joints) |
//! | `NullModel` | [`NullFmu`] | does nothing: a master's own cost |
//!
//! Each adapter maps a core type onto its variable table (the one source of
//! both XMLs and of the value-reference dispatch); the FMI layer
//! (`fmi-layer`) serves the tables and knows no tanks. [`experiment`] is the
//! paper's experiment as data: the SSP package and the study's FMU runs.

mod adapter;
mod arm;
mod controller;
pub mod experiment;
mod null;
mod panda_cartesian;
mod panda_joints;
mod plant;
mod pose;
mod pose_scenario;
mod scenario;
mod units;
pub mod variables;

use adapter::factory;
pub use controller::{ControllerFmu, NO_FORCE_LIMIT};
use fmi_layer::ModelFactory;
pub use null::NullFmu;
pub use panda_cartesian::PandaCartesianFmu;
pub use panda_joints::PandaJointsFmu;
pub use plant::PlantFmu;
pub use pose::PoseFmu;
pub use pose_scenario::PoseScenarioFmu;
pub use scenario::ScenarioFmu;

/// Every model in the shared library; `fmi2Instantiate` picks one by GUID,
/// `fmi3InstantiateCoSimulation` by instantiation token.
pub const FACTORIES: &[ModelFactory] = &[
    factory::<ControllerFmu<1>>(),
    factory::<PlantFmu<1>>(),
    factory::<ScenarioFmu<1>>(),
    factory::<ControllerFmu<3>>(),
    factory::<PlantFmu<3>>(),
    factory::<ScenarioFmu<3>>(),
    factory::<NullFmu>(),
    factory::<ControllerFmu<7>>(),
    factory::<ScenarioFmu<7>>(),
    factory::<PandaJointsFmu>(),
    factory::<PandaCartesianFmu>(),
    factory::<PoseFmu>(),
    factory::<PoseScenarioFmu>(),
];

fmi_layer::models!(FACTORIES);
