//! The Franka Emika Panda: 7 revolute joints, the kinematics and inertial
//! parameters of example-robot-data 6.0.0's `panda.urdf` (`arm/urdf/`), the
//! hand and fingers (held at 0) rigidly on link 7, the flange
//! (`panda_link8`) as the tip.

use crate::model::{Chain, JointVector};
use crate::urdf::{chain, UrdfError};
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

/// The joint limits of the URDF, rad (lower, upper).
pub const LIMITS: [(f64, f64); DOF] = [
    (-2.8973, 2.8973),
    (-1.7628, 1.7628),
    (-2.8973, 2.8973),
    (-3.0718, -0.0698),
    (-2.8973, 2.8973),
    (-0.0175, 3.7525),
    (-2.8973, 2.8973),
];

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
