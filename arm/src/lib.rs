//! Rigid-body dynamics of a fixed-base serial arm read from its URDF, on
//! nalgebra, and the Franka Emika Panda:
//! `M(q) q'' + C(q, q') q' + g(q) = tau` (the joint-space form of the
//! paper's eq. 11).
//!
//! Featherstone's algorithms are written here rather than taken from a
//! crate: no Rust crate we could find computes the joint-space inertia, a
//! Coriolis matrix with `M' - 2C` skew-symmetric and the forward dynamics of
//! a URDF arm with tests against an established library (`k` does
//! kinematics only; physics engines such as rapier integrate in their own
//! coordinates). The quantities are checked against Pinocchio over random
//! configurations (`tests/python/test_panda_dynamics.py`).
//!
//! ```
//! use tank_impedance_arm::panda;
//! let arm = panda::panda(panda::GRAVITY.into()).unwrap();
//! let q = panda::ready();
//! let k = arm.kinematics(&q);
//! let m = arm.mass_matrix(&k);
//! assert!(m.cholesky().is_some());
//! // at rest, holding the arm takes g(q)
//! let g = arm.gravity_torque(&k);
//! let ddq = arm.forward_dynamics(&k, &nalgebra::SVector::zeros(), &g);
//! assert!(ddq.amax() < 1e-9);
//! ```

mod aba;
mod base_frame;
mod coriolis;
mod crba;
pub mod data;
mod energy;
mod jacobian;
pub mod model;
pub mod operational_space;
pub mod panda;
pub mod pose_space;
mod rnea;
pub mod spatial;
pub mod urdf;

pub use data::{Joints, Kinematics};
pub use model::{Chain, JointMatrix, JointVector};
pub use nalgebra;
pub use operational_space::OperationalSpace;
pub use pose_space::PoseSpace;
pub use urdf::{JointLimit, UrdfError};
