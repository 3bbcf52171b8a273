//! Where the robot model comes from: a choice of the controller FMU and of
//! the arm experiments, in the names their users set.

use serde::{Deserialize, Serialize};
use tank_impedance_core::Choice;
#[cfg(doc)]
use tank_impedance_core::{RobotModel, Sample};

/// Where the controller FMU and the runner's arm experiments take the robot
/// model from: the configuration's constant [`RobotModel`] (the FMU's
/// parameters `Lambda`, `mu`), or the model given with each sample
/// ([`Sample::robot`]; the FMU's inputs `Lambda_m`, `mu_m`), for a robot
/// whose `Lambda(x)`, `mu(x, x')` change with its configuration (eq. 11).
/// The core knows only the second as `Sample::robot = Some(..)`.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum RobotModelSource {
    /// The constant `Lambda`, `mu` of the configuration.
    #[default]
    Parameters,
    /// A model given with every sample.
    Inputs,
}

impl Choice for RobotModelSource {
    const SET_NAME: &'static str = "RobotModelSource";
    const SET_DESCRIPTION: &'static str = "Where the controller takes its robot model from";
    const CHOICES: &'static [Self] = &[RobotModelSource::Parameters, RobotModelSource::Inputs];

    fn name(self) -> &'static str {
        match self {
            RobotModelSource::Parameters => "parameters",
            RobotModelSource::Inputs => "inputs",
        }
    }

    fn description(self) -> &'static str {
        match self {
            RobotModelSource::Parameters => "The constant parameters Lambda and mu",
            RobotModelSource::Inputs => {
                "The inputs Lambda_m and mu_m, read every step: a robot whose dynamics change with its configuration"
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_choice_round_trips_through_its_name_and_code() {
        for &c in RobotModelSource::CHOICES {
            assert_eq!(RobotModelSource::from_name(c.name()), Some(c));
            assert_eq!(RobotModelSource::from_code(c.code()), Some(c));
        }
        assert_eq!(RobotModelSource::default().name(), "parameters");
    }
}
