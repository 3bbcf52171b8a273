//! The Franka Emika Panda: 7 revolute joints, the kinematics and inertial
//! parameters of example-robot-data 6.0.0's `panda.urdf` (`arm/urdf/`), the
//! hand and fingers (held at 0) rigidly on link 7, the flange
//! (`panda_link8`) as the tip.

use crate::model::{Chain, JointVector};
use crate::urdf::{chain, joint_limits, JointLimit, UrdfError};
use nalgebra::Vector3;

/// The URDF, as committed (its licence: `arm/urdf/LICENSE`).
pub const URDF: &str = include_str!("../urdf/panda.urdf");

/// Joints of the arm.
pub const DOF: usize = 7;

/// Gravity in the base frame, m/s^2.
pub const GRAVITY: [f64; 3] = [0.0, 0.0, -9.81];

/// A comfortable pose, rad: the flange in front of the base, the elbow up
/// (Franka's "ready" pose).
pub const READY: [f64; DOF] = [
    0.0,
    -core::f64::consts::FRAC_PI_4,
    0.0,
    -3.0 * core::f64::consts::FRAC_PI_4,
    0.0,
    core::f64::consts::FRAC_PI_2,
    core::f64::consts::FRAC_PI_4,
];

/// The largest rate of change of a commanded joint torque, N m/s
/// (libfranka's `kMaxTorqueRate`; the URDF has no such limit). A faster
/// change trips the robot's torque-discontinuity reflex.
pub const MAX_TORQUE_RATE: f64 = 1000.0;

/// The joints' limits as the URDF states them: position range, torque
/// (87 N m on joints 1-4, 12 N m on 5-7) and speed.
pub fn limits() -> [JointLimit; DOF] {
    let chain = panda(GRAVITY.into()).expect("the committed URDF is a Panda");
    joint_limits(URDF, &chain.joints).expect("the committed URDF states every limit")
}

/// The Panda with `gravity` (m/s^2, base frame).
pub fn panda(gravity: Vector3<f64>) -> Result<Chain<DOF>, UrdfError> {
    chain::<DOF>(
        URDF,
        "panda_link0",
        "panda_link8",
        &["panda_finger_joint1", "panda_finger_joint2"],
        gravity,
    )
}

/// [`READY`] as a vector.
pub fn ready() -> JointVector<DOF> {
    JointVector::<DOF>::from(READY)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_limits_are_the_urdf_s() {
        let l = limits();
        assert_eq!(
            (l[0].lower, l[0].upper, l[0].effort, l[0].velocity),
            (-2.8973, 2.8973, 87.0, 2.175)
        );
        assert_eq!((l[3].lower, l[3].upper), (-3.0718, -0.0698));
        assert_eq!(
            (l[5].lower, l[5].upper, l[5].effort, l[5].velocity),
            (-0.0175, 3.7525, 12.0, 2.61)
        );
        let effort: Vec<f64> = l.iter().map(|j| j.effort).collect();
        assert_eq!(effort, [87.0, 87.0, 87.0, 87.0, 12.0, 12.0, 12.0]);
        // the ready pose is inside every range
        assert!(l.iter().zip(READY).all(|(j, q)| j.lower < q && q < j.upper));
    }
}
