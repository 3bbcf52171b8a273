//! What a tank controller plans for the next step: the sample (or the state
//! at which its force will act), the model, the error and the tank there,
//! the horizon, and the two error accelerations the valve blends.

use crate::robot::RobotDynamics;
use crate::sample::Sample;
use crate::Vector;

/// What the valve's search needs to predict the tank over the next step.
pub(crate) struct Plan<'a, const N: usize> {
    pub s: &'a Sample<N>,
    /// The robot model of this step (the sample's, or the configuration's).
    pub robot: &'a RobotDynamics<'a, N>,
    pub e: Vector<N>,
    pub e_dot: Vector<N>,
    pub v_c: f64,
    pub tank: f64,
    pub h: f64,
    /// Jerk of the reference, extrapolated from the previous sample, and the
    /// interval it was measured over.
    pub jerk: (Vector<N>, f64),
    /// Feedforward acceleration held over the step.
    pub a_ff: Vector<N>,
    /// What the force law asks the model for besides `e''`: `a_ff` less the
    /// model error it cancels.
    pub a_cmd: Vector<N>,
    /// `e''` of the constant impedance (22) (the closed valve) and of the
    /// desired one (18) (the open valve).
    pub e_dd_closed: Vector<N>,
    pub e_dd_open: Vector<N>,
}
