//! What the controller FMU tells its importer, once per event: the words of
//! every info and warning, from what the core reported.

use fmi_layer::Notice;
use tank_impedance_core::numbers::Human;
use tank_impedance_core::{ReferenceJump, TankLow};

/// A jump of the reference, or of the measured state, at `t`.
pub(super) fn jump(t: f64, jump: &ReferenceJump, so_far: f64) -> Notice {
    if jump.measured {
        return Notice::Info(format!(
            "at t = {t} s the measured robot state jumped: x moved by {} where its velocities explain \
             no such move (a master whose connectors start at 0 passing the robot's state on only now, \
             or a re-zeroed sensor). Nothing is booked for that step; the storage's change, {} J, is \
             booked as reference_energy ({} J so far), not charged to the tank. Told once until the \
             inputs are continuous again",
            Human(jump.position),
            Human(jump.energy),
            Human(so_far),
        ));
    }
    Notice::Info(format!(
        "at t = {t} s the reference jumped: x_d and v_d are {} m and {} m/s from where the step \
         assumed them. The error's storage changed by {} J at once; that is booked as \
         reference_energy ({} J so far), not charged to the tank, and the passivity margin counts it \
         as supplied (a new goal, or a master's first step). Told once until the reference is \
         continuous again",
        Human(jump.position),
        Human(jump.velocity),
        Human(jump.energy),
        Human(so_far),
    ))
}

/// What the core says of a tank below `T_min`, and what the FMU knows of
/// its master.
pub(super) struct Low {
    pub t: f64,
    pub t_min: f64,
    pub tank: f64,
    pub why: TankLow,
    /// The master reads the outputs after each step before it sets the
    /// inputs (a Jacobi master).
    pub late_reads: bool,
    pub model_error_energy: f64,
}

/// The tank falling below `T_min`, with why (a warning, once per episode).
pub(super) fn low(l: Low) -> Notice {
    let why = match l.why {
        TankLow::StartsBelow => {
            "it starts there (T_0 < T_min), and the valve stays closed until the damper has refilled it"
                .to_string()
        }
        TankLow::Unplanned { taken } if l.late_reads => format!(
            "the robot did not move over the step as the controller planned, and that took {} J more than \
             the valve planned (model_error_energy = {} J so far). This master reads F_tau after each step \
             before it sets the new inputs (a Jacobi master, as fmpy's SSP loop and libcosim are), so the \
             plant holds each force a step late; the plan is for the state at which it acts, predicted \
             with the robot model (docs/controller.md 16), and what it could not predict (the model's \
             error, a force that changed within the delay) took this",
            Human(taken),
            Human(l.model_error_energy)
        ),
        TankLow::Unplanned { taken } => format!(
            "the robot did not move over the step as the controller's model (Lambda, mu) predicted (model \
             error, friction, a contact force, or a step longer than planned: set h_max), and that took {} J \
             more than the valve planned. model_error_energy = {} J so far; the loop may no longer be passive",
            Human(taken),
            Human(l.model_error_energy)
        ),
        TankLow::Unavoidable { predicted } => format!(
            "even a closed valve could not keep it (planned: {} J), as when the actuator limit F_max binds \
             and the robot cannot follow the reference",
            Human(predicted)
        ),
        TankLow::PaperGate => {
            "the paper's on/off gate (26) let its ODE pass T_min within a step (tank_update = paper)"
                .to_string()
        }
    };
    Notice::Warning(format!(
        "at t = {} s the tank is below T_min = {} J (T = {} J): {why}. Warned once until T is back at T_min",
        l.t,
        Human(l.t_min),
        Human(l.tank),
    ))
}

/// No robot model has arrived yet at `t`.
pub(super) fn holding(t: f64) -> Notice {
    Notice::Warning(format!(
        "at t = {t} s Lambda_m is all zeros: no robot model has arrived yet (a master that \
         starts every connector at 0, as fmpy's SSP loop does). F_tau holds F_g and nothing \
         is booked until a model arrives; the controller starts there with T = T_0. Told once"
    ))
}

/// The master was found to pass `F_tau` on late: the plant holds each force
/// `delay` samples after the one it was computed from.
pub(super) fn jacobi(t: f64, delay: usize) -> Notice {
    Notice::Info(format!(
        "at t = {t} s: this master passes F_tau on from before it set the inputs (a Jacobi master, \
         as fmpy's SSP loop and libcosim are), so the plant holds each force {delay} sample(s) after the \
         one it was computed from. The controller plans each force for the state at which it will \
         act, books the force that acted, and its model-error observer follows at \
         model_error_gain / (1 + delay) (docs/controller.md 16). Told once"
    ))
}
