//! The three controllers behind one interface ([`Controller`]). Each turns a
//! [`Sample`](crate::Sample) into the robot force `F_tau` (eqs. 13/29) and
//! books the energy of the step that ended at the sample.
//!
//! - [`interface`]: [`ControllerKind`] and the [`Controller`] trait;
//! - [`step`]: what an evaluation reports ([`Step`]) and what a commit keeps
//!   ([`Memory`]);
//! - [`kept`]: where a controller keeps its memory, and the steps it
//!   evaluates in place to commit them without a copy;
//! - [`sampled`]: what both kinds compute of a sampled step (the inputs'
//!   check, the feedforward, the port's work);
//! - [`conventional`]: (18) applied directly;
//! - [`with_tank`]: the tank controllers, eqs. (22)-(29), generic over their
//!   [`law`] (the exact bookkeeping or the paper's ODE), which plan with
//!   [`plan`] and, when the plant holds forces late, [`delay`];
//! - [`any`]: [`AnyController`], the three as one enum.
//!
//! This module only declares and re-exports: each child imports the
//! siblings it uses, and none imports its parent.

mod any;
mod conventional;
mod delay;
mod interface;
mod kept;
mod law;
mod plan;
mod sampled;
mod step;
mod with_tank;

pub use any::{build_controller, AnyController};
pub use conventional::Conventional;
pub use interface::{Controller, ControllerKind};
pub use law::{ExactUpdate, PaperUpdate, TankLaw};
pub use step::{ControllerState, Memory, StateError, Step, TankLow};
pub use with_tank::TankController;
