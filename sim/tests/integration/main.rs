//! The simulation's experiments, in one test binary: the published numbers
//! of docs/results.md re-derived, and the Panda's joint- and task-space runs.
//! One module alone: `cargo test --release -p tank-impedance-sim --test integration panda_joints::`.

mod arm_plant;
mod delays;
mod panda_cartesian;
mod panda_joints;
mod panda_pose;
mod published_results;
