//! `TankImpedancePose`: the pose impedance with the tank (docs/controller.md
//! §19) as an FMU for a 7-joint arm. It reads what `PandaJoints` (or a
//! torque-controlled arm) gives: `q`, `dq`, the flange's `p`, `R`, `J`, and
//! `M`, `C`, `g`; and outputs the joint torques `tau`. Its start values are
//! the native pose experiment's (`sim::panda_pose`).

use crate::adapter::{
    choice_code, choose, enum_type, input, output, param, restore_state, save_state, Adapter,
};
use fmi_layer::{MatVar, Model, ModelError, Notice, RectVar, Table, Values, Var, VarSpec, VecVar};
use std::collections::VecDeque;
use tank_impedance_arm::nalgebra::{Matrix3, UnitQuaternion, Vector3};
use tank_impedance_arm::panda;
use tank_impedance_core::limits::{JointLimitSpring, TorqueLimits};
use tank_impedance_core::pose::Pose;
use tank_impedance_core::pose_control::{
    PoseConfig, PoseController, PoseFailure, PoseMemory, PoseSample, PoseStep,
};
use tank_impedance_core::{ControllerKind, TankParams, Vector};
use tank_impedance_sim::panda_pose::{PoseExperiment, POSTURE_DAMPING};

const N: usize = panda::DOF;

/// How far a rotation input may be from orthonormal (`|R^T R - I|`).
const ROTATION_TOLERANCE: f64 = 1e-6;

fn table() -> (Table, Vars) {
    let mut t = Table::new(
        "TankImpedancePose",
        "TankImpedancePose",
        "Pose (position and orientation) impedance with an energy tank for a 7-joint torque-controlled arm: from q, dq, the \
         flange's pose p, R and Jacobian J, and M, C, g (PandaJoints' outputs), the joint torques tau that make the flange \
         behave like Lambda_d(t) dv' + D_d(t) dv + g(xi; K_d(t)) = F_ext on SE(3) while the tank keeps the loop passive; \
         the redundant joints follow a posture in the null space; tau within the arm's bounds and rate",
    );
    t.default_experiment = (0.0, 10.0, 1e-3);
    let vars = Vars::declare(&mut t);
    (t, vars)
}

fmi_layer::variables! {
    /// Value references of the pose controller FMU.
    pub(crate) struct Vars in t, writes o: &PoseStep<N> {
        let ex = PoseExperiment::default();
        let d = ex.config(true);
        let limits = panda::limits();
        let kinds = t.enum_type(enum_type::<ControllerKind>());
        controller: Var = t.scalar("controller", VarSpec::enumeration(kinds, 3,
            "Controller: conventional (no tank), quadratic or exponential tank (the same forces under exact books)"));
        controller_code: Var = choice_code::<ControllerKind>(t, "controller");
        lambda_c: MatVar<6> = t.matrix_from("Lambda_c", param(None, 0.0,
            "Constant part of the desired inertia (eq. 22), 6 x 6 SPD: kg on the translation, kg.m2 on the rotation"),
            |i, j| Some(d.lambda_c[(i, j)]));
        d_c: MatVar<6> = t.matrix_from("D_c", param(None, 0.0,
            "Constant part of the desired damping, PSD: its dissipation fills the tank"), |i, j| Some(d.d_c[(i, j)]));
        k_c: MatVar<6> = t.matrix_from("K_c", param(None, 0.0,
            "Constant part of the desired stiffness of the pose spring 1/2 xi^T K xi, xi = [p - p_d; 2 eps], PSD: N/m, N.m/rad"),
            |i, j| Some(d.k_c[(i, j)]));
        t_max: Var = t.scalar("T_max", param(Some("J"), ex.tank.t_max, "Tank capacity").min(0.0));
        t_min: Var = t.scalar("T_min", param(Some("J"), ex.tank.t_min,
            "Tank reserve: the valve plans each step to keep T >= T_min").min(0.0));
        t_0: Var = t.scalar("T_0", param(Some("J"), ex.tank.t_0, "Initial tank energy, in [0, T_max]").min(0.0));
        k_ns: Var = t.scalar("K_ns", param(Some("N.m/rad"), d.k_ns,
            "Posture stiffness toward q_ns, in the null space of the flange's pose").min(0.0));
        d_ns: Var = t.scalar("D_ns", param(Some("N.m.s/rad"), POSTURE_DAMPING,
            "Joint damping in the null space of the flange's pose").min(0.0));
        inertia_floor: Var = t.scalar("inertia_floor", param(None, d.inertia_floor,
            "Smallest realised eigenvalue of Lambda_d, as a fraction of Lambda_c's smallest").min(0.0).max(1.0));
        tau_max: VecVar<N> = t.vector_from("tau_max", param(Some("N.m"), 0.0,
            "Joint torque bound (the URDF's effort limit)").min(0.0), |i| Some(limits[i].effort));
        tau_rate: Var = t.scalar("tau_rate", param(Some("N.m/s"), panda::MAX_TORQUE_RATE,
            "Largest rate of change of each joint torque (libfranka's kMaxTorqueRate)").min(0.0));
        q_min: VecVar<N> = t.vector_from("q_min", param(Some("rad"), 0.0, "Lower joint limit"), |i| Some(limits[i].lower));
        q_max: VecVar<N> = t.vector_from("q_max", param(Some("rad"), 0.0, "Upper joint limit"), |i| Some(limits[i].upper));
        limit_margin: Var = t.scalar("limit_margin", param(Some("rad"), 0.1,
            "A joint-limit spring pushes a joint back within this of its limit").min(0.0));
        limit_stiffness: Var = t.scalar("limit_stiffness", param(Some("N.m/rad"), 20.0,
            "Stiffness of the joint-limit spring (0: none)").min(0.0));
        step_size_hint: Var = t.scalar("step_size_hint", param(Some("s"), 1e-3,
            "Communication step the first step is planned for; later steps plan for the previous step's size").min(0.0));
        q: VecVar<N> = t.vector_of("q", input(Some("rad"), 0.0, "Joint angle"));
        dq: VecVar<N> = t.vector_of("dq", input(Some("rad/s"), 0.0, "Joint velocity"));
        p: VecVar<3> = t.vector_of("p", input(Some("m"), 0.0, "Flange position, base frame"));
        r: MatVar<3> = t.matrix_from("R", input(None, 0.0, "Flange orientation, a rotation matrix (base frame)"),
            |i, j| Some(if i == j { 1.0 } else { 0.0 }));
        jacobian: RectVar<6, N> = t.rect_of("J", input(None, 0.0,
            "The flange's Jacobian in the base frame's axes: rows 1-3 linear, 4-6 angular velocity"));
        m: MatVar<N> = t.matrix_of("M", input(Some("kg.m2"), 0.0,
            "Joint-space inertia M(q), SPD (all zeros: no arm yet, tau holds g)"));
        c: MatVar<N> = t.matrix_of("C", input(Some("N.m.s/rad"), 0.0, "Coriolis matrix C(q, dq)"));
        g: VecVar<N> = t.vector_of("g", input(Some("N.m"), 0.0, "Gravity torque g(q)"));
        f_ext: VecVar<6> = t.vector_of("F_ext", input(None, 0.0,
            "Sensed external wrench on the flange, base frame: force (N), then torque (N.m)"));
        p_d: VecVar<3> = t.vector_of("p_d", input(Some("m"), 0.0, "Goal position, base frame"));
        r_d: MatVar<3> = t.matrix_from("R_d", input(None, 0.0, "Goal orientation, a rotation matrix"),
            |i, j| Some(if i == j { 1.0 } else { 0.0 }));
        v_d: VecVar<6> = t.vector_of("v_d", input(None, 0.0, "Goal twist: velocity (m/s), angular velocity (rad/s), base frame"));
        a_d: VecVar<6> = t.vector_of("a_d", input(None, 0.0, "Goal twist rate (m/s2, rad/s2)"));
        lambda_v: MatVar<6> = t.matrix_of("Lambda_v", input(None, 0.0,
            "Time-varying part of the desired inertia: Lambda_d(t) = Lambda_c + Lambda_v(t)"));
        d_v: MatVar<6> = t.matrix_of("D_v", input(None, 0.0, "Time-varying part of the desired damping"));
        k_v: MatVar<6> = t.matrix_of("K_v", input(None, 0.0, "Time-varying part of the desired stiffness"));
        q_ns: VecVar<N> = t.vector_from("q_ns", input(Some("rad"), 0.0, "Posture the null space follows, as fast as the tank can pay for moving it"),
            |i| Some(panda::READY[i]));
        let inputs: Vec<u32> = [q, dq, g, q_ns].iter().flat_map(|w| w.vrs())
            .chain(p.vrs()).chain(p_d.vrs()).chain(r.vrs()).chain(r_d.vrs()).chain(jacobian.vrs())
            .chain(m.vrs()).chain(c.vrs()).chain(f_ext.vrs()).chain(v_d.vrs()).chain(a_d.vrs())
            .chain([lambda_v, d_v, k_v].iter().flat_map(|w| w.vrs())).collect();
        tau: VecVar<N> = t.vector_of("tau", output(Some("N.m"), "Joint torque, held over the next step")
            .depends_on(inputs.clone())) => &o.tau;
        wrench: VecVar<6> = t.vector_of("F", output(None, "The task wrench on the flange before the null space and the clamps")
            .depends_on(inputs.clone())) => &o.wrench;
        error: VecVar<6> = t.vector_of("xi", output(None, "The pose error [p - p_d; 2 eps] (m, and about rad for small angles)")
            .depends_on(inputs.clone())) => &o.error;
        tank: Var = t.scalar("T", output(Some("J"), "Tank energy (0 without a tank)").depends_on(inputs.clone()))
            => o.tank;
        valve: Var = t.scalar("valve", output(None, "Fraction of the time-varying impedance the tank lets through")
            .depends_on(inputs.clone())) => o.valve;
        margin: Var = t.scalar("passivity_margin", output(Some("J"),
            "The port's work less the storage's increase since the start; >= 0 while passive").depends_on(inputs.clone()))
            => o.passivity_margin;
        clamped: Var = t.scalar("clamped", output(None, "1 if a torque bound or the rate limit clamped tau")
            .depends_on(inputs.clone())) => if o.clamped { 1.0 } else { 0.0 };
        reference_energy: Var = t.scalar("reference_energy", output(Some("J"),
            "Energy the goal's jumps added to the storage (< 0: took), summed since the start: booked here, not charged to the tank; passivity_margin counts it as supplied")
            .depends_on(inputs.clone())) => o.reference_energy;
        posture_energy: Var = t.scalar("posture_energy", output(Some("J"),
            "Energy the posture's moves put into its null-space spring (< 0: returned), summed since the start: paid by the tank, which lets q_ns move only as fast as it can pay")
            .depends_on(inputs.clone())) => o.posture_energy;
        posture: VecVar<N> = t.vector_of("q_ns_applied", output(Some("rad"),
            "The posture the null space pulls toward: q_ns, or as far toward it as the tank could pay")
            .depends_on(inputs.clone())) => &o.posture;
        // (appended: the value references above stay)
        goal_filter: Var = t.scalar("goal_filter", param(Some("rad/s"), ex.goal_filter,
            "The goal used follows p_d, R_d as a critically damped second-order filter of this frequency, with v_d and a_d \
             fed forward: a smooth goal passes unchanged, a jump (a new goal) is approached smoothly (0: off; a jump is \
             then booked as reference_energy)").min(0.0));
        impedance_filter: Var = t.scalar("impedance_filter", param(Some("s"), ex.impedance_filter,
            "Time constant of a first-order filter on K_d and D_d (0: off)").min(0.0));
        model_error_gain: Var = t.scalar("model_error_gain", param(None, ex.model_error_gain,
            "Gain of the model-error observer: the flange's twist rate is measured against what M, C, g, J predicted under the applied torque, and the estimate is cancelled in the next wrench (0: off; 0.5 with a robot in the loop; off by default, since an importer that replays recorded q, dq would wind it up)")
            .min(0.0).max(1.0));
        model_error: VecVar<6> = t.vector_of("model_error", output(None,
            "The model error's estimate: the flange's twist rate beyond the model's prediction (m/s2, rad/s2; 0 without the observer)")
            .depends_on(inputs)) => &o.model_error;
    }
}

/// Refuses `m` unless it is a rotation to within `tolerance`
/// (`|R^T R - I|`, and `det R > 0`); the error names it.
pub(crate) fn check_rotation(
    name: &str,
    m: &Matrix3<f64>,
    tolerance: f64,
) -> Result<(), ModelError> {
    let off = (m.transpose() * m - Matrix3::identity()).amax();
    if !(off <= tolerance && m.determinant() > 0.0) {
        return Err(ModelError(format!(
            "{name} is not a rotation matrix: |R^T R - I| = {off:e}, det R = {}",
            m.determinant()
        )));
    }
    Ok(())
}

/// A rotation matrix input as a quaternion; an error names it if it is
/// not a rotation.
fn rotation(name: &str, m: Matrix3<f64>) -> Result<UnitQuaternion<f64>, ModelError> {
    check_rotation(name, &m, ROTATION_TOLERANCE)?;
    Ok(Pose::from_matrix(Vector3::zeros(), &m).orientation)
}

pub struct PoseFmu {
    vars: Vars,
    controller: Option<PoseController<N>>,
    hint: f64,
    last_step: Option<f64>,
    pending: Option<PoseStep<N>>,
    /// The torque of the outputs written before the latest evaluation, and
    /// whether the master steps without having read the latest (a Jacobi
    /// master: the arm then holds the earlier torque).
    earlier_tau: Option<Vector<N>>,
    late: bool,
    told_late: bool,
    holding: bool,
    told_hold: bool,
    notices: VecDeque<Notice>,
}

impl Adapter for PoseFmu {
    type Vars = Vars;
    fn describe() -> (Table, Vars) {
        table()
    }
    fn fresh(vars: Vars) -> Self {
        Self {
            vars,
            controller: None,
            hint: 1e-3,
            last_step: None,
            pending: None,
            earlier_tau: None,
            late: false,
            told_late: false,
            holding: false,
            told_hold: false,
            notices: VecDeque::new(),
        }
    }
}

impl PoseFmu {
    fn config(&self, v: &Values) -> Result<PoseConfig<N>, ModelError> {
        let w = &self.vars;
        let kind = choose::<ControllerKind>(v, w.controller, w.controller_code, "controller")?;
        let stiffness = v.real(w.limit_stiffness);
        Ok(PoseConfig {
            lambda_c: v.matrix(w.lambda_c),
            d_c: v.matrix(w.d_c),
            k_c: v.matrix(w.k_c),
            tank: (kind != ControllerKind::Conventional).then(|| TankParams {
                t_max: v.real(w.t_max),
                t_min: v.real(w.t_min),
                t_0: v.real(w.t_0),
            }),
            k_ns: v.real(w.k_ns),
            d_ns: v.real(w.d_ns),
            inertia_floor: v.real(w.inertia_floor),
            torque: Some(TorqueLimits {
                max: v.vector(w.tau_max),
                rate: v.real(w.tau_rate),
            }),
            joint_limits: (stiffness > 0.0).then(|| JointLimitSpring {
                lower: v.vector(w.q_min),
                upper: v.vector(w.q_max),
                margin: v.real(w.limit_margin),
                stiffness,
            }),
            goal_filter: v.real(w.goal_filter),
            impedance_filter: v.real(w.impedance_filter),
            model_error_gain: v.real(w.model_error_gain),
        })
    }

    fn sample(&self, v: &Values, t: f64) -> Result<PoseSample<N>, ModelError> {
        let w = &self.vars;
        let dq = v.vector(w.dq);
        Ok(PoseSample {
            t,
            q: v.vector(w.q),
            dq,
            pose: Pose {
                position: v.vector(w.p),
                orientation: rotation("R", v.matrix(w.r))?,
            },
            jacobian: v.rect(w.jacobian),
            mass: v.matrix(w.m),
            coriolis: v.matrix(w.c) * dq,
            gravity: v.vector(w.g),
            wrench: v.vector(w.f_ext),
            goal: Pose {
                position: v.vector(w.p_d),
                orientation: rotation("R_d", v.matrix(w.r_d))?,
            },
            goal_twist: v.vector(w.v_d),
            goal_accel: v.vector(w.a_d),
            // (22): the constant parts plus the variable parts
            lambda_d: v.matrix(w.lambda_c) + v.matrix(w.lambda_v),
            d_d: v.matrix(w.d_c) + v.matrix(w.d_v),
            k_d: v.matrix(w.k_c) + v.matrix(w.k_v),
            posture: v.vector(w.q_ns),
            jacobian_rate_dq: None,
        })
    }
}

fn failure(e: PoseFailure) -> ModelError {
    ModelError(match e {
        PoseFailure::Singular { t } => format!(
            "at t = {t} s M is not positive definite or J M^-1 J^T is singular (the flange at a singularity)"
        ),
        PoseFailure::NotFinite { t } => format!("at t = {t} s an input or the torque is not finite"),
    })
}

impl Model for PoseFmu {
    fn initialize(&mut self, values: &Values, _start_time: f64) -> Result<(), ModelError> {
        let cfg = self.config(values)?;
        self.controller = Some(PoseController::new(cfg)?);
        self.hint = values.real(self.vars.step_size_hint);
        self.last_step = None;
        self.pending = None;
        Ok(())
    }

    fn update_outputs(&mut self, values: &mut Values, t: f64) -> Result<(), ModelError> {
        let c = self
            .controller
            .as_ref()
            .ok_or_else(|| ModelError("not initialized".into()))?;
        // what the outputs say now is what a master read, if it read
        self.earlier_tau = Some(values.vector(self.vars.tau));
        let (m, jacobian) = (values.matrix(self.vars.m), values.rect(self.vars.jacobian));
        if m.iter().all(|x| *x == 0.0) || jacobian.iter().all(|x| *x == 0.0) {
            // a master that starts its connectors at 0 has not passed the
            // arm's model on yet: hold gravity, book nothing
            let g = values.vector(self.vars.g);
            values.set_vector(self.vars.tau, &g);
            self.holding = true;
            self.pending = None;
            return Ok(());
        }
        self.holding = false;
        let sample = self.sample(values, t)?;
        let step = c
            .evaluate(&sample, self.last_step.unwrap_or(self.hint))
            .map_err(failure)?;
        self.vars.write(values, &step);
        self.pending = Some(step);
        Ok(())
    }

    fn do_step(&mut self, values: &mut Values, t: f64, h: f64) -> Result<(), ModelError> {
        if self.pending.is_none() {
            self.update_outputs(values, t)?;
        }
        if self.holding {
            if !self.told_hold {
                self.told_hold = true;
                self.notices.push_back(Notice::Warning(format!(
                    "at t = {t} s M or J is all zeros: no arm has arrived yet (unconnected, or a master whose connectors start at 0); tau holds g and nothing is booked until one does. Told once"
                )));
            }
        } else if let Some(step) = self.pending.take() {
            let c = self.controller.as_mut().expect("initialized");
            match (self.late, self.earlier_tau) {
                // a Jacobi master passes on the torque it read before it set
                // these inputs: the arm holds that one
                (true, Some(applied)) => {
                    if !self.told_late {
                        self.told_late = true;
                        self.notices.push_back(Notice::Info(format!(
                            "at t = {t} s the master stepped without reading tau for the inputs it had just set (a Jacobi master): the arm holds the torque read before, and the rate limit and the books follow that one. Told once"
                        )));
                    }
                    c.commit_applied(&step, &applied)
                }
                _ => c.commit(&step),
            }
        }
        self.last_step = Some(h);
        Ok(())
    }

    fn before_step(&mut self, outputs_read: bool) {
        self.late = !outputs_read;
    }

    fn reset(&mut self) {
        *self = Self::fresh(self.vars);
    }

    fn take_notice(&mut self) -> Option<Notice> {
        self.notices.pop_front()
    }

    fn save(&self) -> Vec<u8> {
        save_state(
            self.controller
                .as_ref()
                .map(|c| (c.state(), self.last_step)),
        )
    }

    fn restore(
        &mut self,
        values: &Values,
        start_time: f64,
        bytes: &[u8],
    ) -> Result<(), ModelError> {
        match restore_state::<(Option<PoseMemory<N>>, Option<f64>)>("pose controller", bytes)? {
            Some((memory, last_step)) => {
                self.initialize(values, start_time)?;
                self.controller
                    .as_mut()
                    .expect("just built")
                    .set_state(memory);
                self.last_step = last_step;
            }
            None => self.reset(),
        }
        Ok(())
    }
}
