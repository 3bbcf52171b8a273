//! Which SSP packages exist and which parameter sets each holds, declared
//! once: fmu-build writes them (`dist/*.ssp`), and the Panda's sets are
//! [`tank_impedance_sim::panda::SETS`], which `tank-impedance sets` prints for
//! ./run-paper.sh and scripts/panda_table.py.

use super::Experiment;
use tank_impedance_core::{Choice, ControllerKind};
use tank_impedance_sim::panda::{ArmRun, JointExperiment};
use tank_impedance_sim::panda_cartesian::CartesianExperiment;
use tank_impedance_sim::panda_pose::PoseExperiment;
use tank_impedance_sim::scenario::Preset;
use tank_impedance_sim::RobotModelSource;
use tank_impedance_sim::RunSpec;

/// One SSP package: a system, its parameter sets and what it is.
pub struct Package {
    pub file: &'static str,
    pub name: &'static str,
    pub description: &'static str,
    pub sets: Vec<(String, Experiment)>,
    /// The set the SSD binds.
    pub default: usize,
}

/// The paper's package: the experiment of each preset, the exponential
/// tank, exact update, as the FMUs' start values have it; the SSD binds
/// `step`.
pub fn paper() -> Package {
    let sets: Vec<(String, Experiment)> = Preset::ALL
        .iter()
        .map(|p| {
            let e = Experiment::new(&p.scenario(), RunSpec::new(ControllerKind::Exponential), 1)
                .expect("the presets are valid experiments");
            (p.name().to_string(), e)
        })
        .collect();
    let default = sets
        .iter()
        .position(|(n, _)| n == "step")
        .expect("a step preset");
    Package {
        file: "PaperExperiment.ssp",
        name: "PaperExperiment",
        description: "The paper's section 5 experiment: the scenario drives the tank controller, which drives the robot (plant); x and v close the loop",
        sets,
        default,
    }
}

/// The Panda's runs as the README's tables have them: the exponential
/// tank, `model_error_gain` 0.5, the model from the inputs or frozen, no
/// payload or an unknown 1 kg; `inputs` first.
fn panda_sets(
    make: impl Fn(RobotModelSource, f64, ArmRun) -> Experiment,
) -> Vec<(String, Experiment)> {
    let run = ArmRun {
        model_error_gain: 0.5,
        ..ArmRun::new(ControllerKind::Exponential)
    };
    tank_impedance_sim::panda::SETS
        .iter()
        .map(|set| (set.name.to_string(), make(set.model, set.payload, run)))
        .collect()
}

pub fn panda_joints() -> Package {
    Package {
        file: "PandaJointExperiment.ssp",
        name: "PandaJointExperiment",
        description: "The Panda in joint space (docs/panda.md): each joint tracks a sinusoid about the ready pose under the paper's time-varying impedance; the controller is told M(q), C(q, q'), g(q) every step",
        sets: panda_sets(|model, payload, run| {
            let ex = JointExperiment {
                model,
                payload,
                ..Default::default()
            };
            Experiment::panda_joints(&ex, run).expect("the joint experiment is valid")
        }),
        default: 0,
    }
}

pub fn panda_cartesian() -> Package {
    Package {
        file: "PandaCartesianExperiment.ssp",
        name: "PandaCartesianExperiment",
        description: "The Panda in task space (docs/panda.md): the flange tracks a circle, presses on a table (its sensed force is F_ext) while the stiffness varies, then gets a new goal; the controller is told Lambda_p, mu_p, F_g_p every step",
        sets: panda_sets(|model, payload, run| {
            let ex = CartesianExperiment {
                model,
                payload,
                ..Default::default()
            };
            Experiment::panda_cartesian(&ex, run).expect("the task-space experiment is valid")
        }),
        default: 0,
    }
}

/// The pose experiment (docs/results.md): the three controllers, no
/// payload and an unknown 1 kg one; the SSD binds `exponential`.
pub fn panda_pose() -> Package {
    let sets = [0.0, 1.0]
        .into_iter()
        .flat_map(|payload| {
            ControllerKind::ALL.into_iter().map(move |kind| {
                let ex = PoseExperiment {
                    payload,
                    ..Default::default()
                };
                let name = if payload == 0.0 {
                    kind.name().to_string()
                } else {
                    format!("{}-payload{payload}", kind.name())
                };
                let e = Experiment::panda_pose(&ex, kind).expect("the pose experiment is valid");
                (name, e)
            })
        })
        .collect::<Vec<_>>();
    let default = sets
        .iter()
        .position(|(n, _)| n == "exponential")
        .expect("an exponential set");
    Package {
        file: "PandaPoseExperiment.ssp",
        name: "PandaPoseExperiment",
        description: "The Panda under the pose impedance (docs/results.md): the flange circles while its orientation swings and its stiffness varies, presses on a table, is pushed, moves its null-space posture and gets a new goal; the controller reads q, dq, the flange's pose and Jacobian, M, C, g and the sensed wrench, and gives joint torques",
        sets,
        default,
    }
}

/// Every package fmu-build writes.
pub fn packages() -> Vec<Package> {
    vec![paper(), panda_joints(), panda_cartesian(), panda_pose()]
}
