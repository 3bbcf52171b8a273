//! `PoseScenario`: the reference of the Panda's pose experiment as a source
//! FMU (`sim::panda_pose`): the goal's pose, twist and twist rate, the
//! impedance's time-varying parts, the posture and a push, each a function
//! of time; and the wrist sensor's reading, the push plus the table's force
//! (its input), for the pose controller's `F_ext`.

use crate::adapter::{input, output, param, restore_state, save_state, Adapter};
use crate::arm::N;
use fmi_layer::{MatVar, Model, ModelError, Table, Values, Var, VecVar};
use tank_impedance_arm::nalgebra::{Matrix3, Vector3, Vector6};
use tank_impedance_arm::panda;
use tank_impedance_sim::panda_pose::{sensed, PoseExperiment, PoseReference, Start};
use tank_impedance_sim::scenario::Schedule;

/// What the source gives at t.
struct Signals {
    reference: PoseReference,
    sensed: Vector6<f64>,
}

fn table() -> (Table, Vars) {
    let mut t = Table::new(
        "PoseScenario",
        "PoseScenario",
        "The Panda's pose experiment as a source (docs/results.md): a goal pose that circles while its orientation \
         swings, dips onto a table and jumps up at runtime; the stiffness and inertia's time-varying parts; a null-space \
         posture that moves; a push on the flange; and the wrist sensor's reading, the push plus the table's force",
    );
    t.default_experiment = (0.0, 10.0, 1e-3);
    let vars = Vars::declare(&mut t);
    (t, vars)
}

fmi_layer::variables! {
    /// Value references of the pose scenario FMU.
    pub(crate) struct Vars in t, writes o: &Signals {
        let ex = PoseExperiment::default();
        let start = Start::ready(&panda::panda(panda::GRAVITY.into()).expect("the Panda"));
        radius: Var = t.scalar("circle.radius", param(Some("m"), ex.radius, "Radius of the goal's circle").min(0.0));
        omega: Var = t.scalar("circle.omega", param(Some("rad/s"), ex.omega, "Angular rate of the goal's circle"));
        ramp: Var = t.scalar("circle.ramp", param(Some("s"), ex.ramp,
            "The circle and the swing are reached over this from rest (a quintic blend)").min(1e-6));
        swing: Var = t.scalar("swing.amplitude", param(Some("rad"), ex.swing,
            "Amplitude of the goal orientation's swing about a vertical axis tilted toward x"));
        swing_omega: Var = t.scalar("swing.omega", param(Some("rad/s"), ex.swing_omega, "Angular frequency of the swing"));
        stiffness: [Var; 2] = [("amplitude", ex.stiffness.amplitude, "N/m", "Amplitude"), ("omega", ex.stiffness.omega, "rad/s", "Angular frequency")]
            .map(|(k, v, u, what)| t.scalar(&format!("K_v.translation.{k}"), param(Some(u), v,
                &format!("{what} of the translational stiffness' variable part K_v = amplitude sin(omega t) on each axis"))));
        rotational: [Var; 2] = [("amplitude", ex.rotational_stiffness.amplitude, "N.m/rad", "Amplitude"), ("omega", ex.rotational_stiffness.omega, "rad/s", "Angular frequency")]
            .map(|(k, v, u, what)| t.scalar(&format!("K_v.rotation.{k}"), param(Some(u), v,
                &format!("{what} of the rotational stiffness' variable part on each axis"))));
        mass: Var = t.scalar("inertia.mass", param(Some("kg"), ex.mass,
            "Translational part of Lambda_c (the controller's), which Lambda_v swings").min(0.0));
        rotational_inertia: Var = t.scalar("inertia.rotational", param(Some("kg.m2"), ex.rotational_inertia,
            "Rotational part of Lambda_c").min(0.0));
        inertia_swing: Var = t.scalar("inertia.swing", param(None, ex.inertia_swing,
            "Lambda_v = Lambda_c swing sin(omega t)").min(0.0).max(0.99));
        inertia_omega: Var = t.scalar("inertia.omega", param(Some("rad/s"), ex.inertia_omega, "Angular frequency of Lambda_v"));
        push: Var = t.scalar("push.force", param(Some("N"), ex.push, "A push on the flange along x"));
        push_time: Var = t.scalar("push.time", param(Some("s"), ex.push_time, "When the push starts"));
        push_duration: Var = t.scalar("push.duration", param(Some("s"), ex.push_duration, "How long it lasts").min(0.0));
        press_time: Var = t.scalar("press.time", param(Some("s"), ex.press_time, "When the goal starts down onto the table"));
        press_ramp: Var = t.scalar("press.ramp", param(Some("s"), ex.press_ramp, "Down and up each take this").min(1e-6));
        press_hold: Var = t.scalar("press.hold", param(Some("s"), ex.press_hold, "From the press's start to its way up").min(0.0));
        press_depth: Var = t.scalar("press.depth", param(Some("m"), ex.press_depth, "How far the goal goes down"));
        goal_offset: Var = t.scalar("goal.offset", param(Some("m"), ex.goal_offset, "A new goal this much higher (a jump)"));
        goal_time: Var = t.scalar("goal.time", param(Some("s"), ex.goal_time, "When the new goal comes"));
        posture_shift: Var = t.scalar("posture.shift", param(Some("rad"), ex.posture_shift,
            "Joint 1's posture moves by this, over 1 s"));
        posture_time: Var = t.scalar("posture.time", param(Some("s"), ex.posture_time, "When the posture starts to move"));
        p0: VecVar<3> = t.vector_from("p0", param(Some("m"), 0.0, "The flange's start position (the ready pose's)"),
            |i| Some(start.p0[i]));
        r0: MatVar<3> = t.matrix_from("R0", param(None, 0.0, "The flange's start orientation, a rotation matrix"),
            |i, j| Some(start.r0[(i, j)]));
        q0: VecVar<N> = t.vector_from("q0", param(Some("rad"), 0.0, "The posture before it moves (the ready pose)"),
            |i| Some(start.q0[i]));
        f_contact: VecVar<3> = t.vector_of("F_contact", input(Some("N"), 0.0,
            "The table's force on the flange (PandaJoints' F_contact): added to the push in F_ext"));
        p_d: VecVar<3> = t.vector_of("p_d", output(Some("m"), "Goal position")) => &o.reference.p_d;
        r_d: MatVar<3> = t.matrix_of("R_d", output(None, "Goal orientation, a rotation matrix")) => &o.reference.r_d;
        v_d: VecVar<6> = t.vector_of("v_d", output(None, "Goal twist (m/s, rad/s)")) => &o.reference.v_d;
        a_d: VecVar<6> = t.vector_of("a_d", output(None, "Goal twist rate (m/s2, rad/s2)")) => &o.reference.a_d;
        lambda_v: MatVar<6> = t.matrix_of("Lambda_v", output(None, "Time-varying part of the desired inertia")) => &o.reference.lambda_v;
        d_v: MatVar<6> = t.matrix_of("D_v", output(None, "Time-varying part of the desired damping (0)")) => &o.reference.d_v;
        k_v: MatVar<6> = t.matrix_of("K_v", output(None, "Time-varying part of the desired stiffness")) => &o.reference.k_v;
        q_ns: VecVar<N> = t.vector_of("q_ns", output(Some("rad"), "The null space's posture")) => &o.reference.q_ns;
        f_ext: VecVar<6> = t.vector_of("F_ext", output(None,
            "What a wrist sensor reads: the push plus the table's force (to the pose controller's F_ext)")) => &o.sensed;
        f_push: VecVar<6> = t.vector_of("F_push", output(None,
            "The push on the flange, [force; torque] (to PandaJoints' F_flange)")) => &o.reference.push;
    }
}

pub struct PoseScenarioFmu {
    vars: Vars,
    built: Option<(PoseExperiment, Start)>,
}

impl Adapter for PoseScenarioFmu {
    type Vars = Vars;
    fn describe() -> (Table, Vars) {
        table()
    }
    fn fresh(vars: Vars) -> Self {
        Self { vars, built: None }
    }
}

impl Model for PoseScenarioFmu {
    fn initialize(&mut self, v: &Values, _start_time: f64) -> Result<(), ModelError> {
        let w = &self.vars;
        let schedule = |[amplitude, omega]: [Var; 2]| Schedule {
            constant: 0.0,
            amplitude: v.real(amplitude),
            omega: v.real(omega),
        };
        let ex = PoseExperiment {
            radius: v.real(w.radius),
            omega: v.real(w.omega),
            ramp: v.real(w.ramp),
            swing: v.real(w.swing),
            swing_omega: v.real(w.swing_omega),
            stiffness: schedule(w.stiffness),
            rotational_stiffness: schedule(w.rotational),
            mass: v.real(w.mass),
            rotational_inertia: v.real(w.rotational_inertia),
            inertia_swing: v.real(w.inertia_swing),
            inertia_omega: v.real(w.inertia_omega),
            push: v.real(w.push),
            push_time: v.real(w.push_time),
            push_duration: v.real(w.push_duration),
            press_time: v.real(w.press_time),
            press_ramp: v.real(w.press_ramp),
            press_hold: v.real(w.press_hold),
            press_depth: v.real(w.press_depth),
            goal_offset: v.real(w.goal_offset),
            goal_time: v.real(w.goal_time),
            posture_shift: v.real(w.posture_shift),
            posture_time: v.real(w.posture_time),
            ..Default::default()
        };
        let r0: Matrix3<f64> = v.matrix(w.r0);
        crate::pose::check_rotation("R0", &r0, 1e-9)?;
        let start = Start {
            p0: v.vector(w.p0),
            r0,
            q0: v.vector(w.q0),
        };
        self.built = Some((ex, start));
        Ok(())
    }

    fn update_outputs(&mut self, v: &mut Values, t: f64) -> Result<(), ModelError> {
        let (ex, start) = self
            .built
            .as_ref()
            .ok_or_else(|| ModelError("not initialized".into()))?;
        let reference = ex.reference(start, t);
        let contact: Vector3<f64> = v.vector(self.vars.f_contact);
        let signals = Signals {
            sensed: sensed(&reference.push, &contact),
            reference,
        };
        self.vars.write(v, &signals);
        Ok(())
    }

    fn do_step(&mut self, _v: &mut Values, _t: f64, _h: f64) -> Result<(), ModelError> {
        Ok(()) // a pure function of time and its input
    }

    fn reset(&mut self) {
        *self = Self::fresh(self.vars);
    }

    fn save(&self) -> Vec<u8> {
        save_state(self.built.as_ref().map(|_| ()))
    }

    fn restore(
        &mut self,
        values: &Values,
        start_time: f64,
        bytes: &[u8],
    ) -> Result<(), ModelError> {
        match restore_state::<()>("pose scenario", bytes)? {
            Some(()) => self.initialize(values, start_time),
            None => {
                self.reset();
                Ok(())
            }
        }
    }
}
