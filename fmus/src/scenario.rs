//! `ImpedanceScenario`: the paper's experiments as a source FMU. Its
//! parameters are the scenario file's keys, with the same names and meanings.

use crate::adapter::{
    axis, choice_code, choose, entry, enum_type, identifier, output, param, restore_state,
    save_state, Adapter,
};
use crate::units::units;
use fmi_layer::{Causality, MatVar, Model, ModelError, Table, Values, Var, VarSpec, VecVar};
use tank_impedance_core::Vector;
use tank_impedance_sim::scenario::{
    Axes, Force, ForceKind, ForceProfile, Preset, Scenario, Schedule,
};

#[derive(Clone, Copy, Debug)]
pub(super) struct Vars<const N: usize> {
    amplitude: Var,
    omega: Var,
    goal_offset: Var,
    goal_time: Var,
    schedules: [[Var; 3]; 3],
    kind: Var,
    kind_code: Var,
    magnitude: Var,
    time: Var,
    bandwidth: Var,
    seed: Var,
    components: Var,
    x_d: VecVar<N>,
    v_d: VecVar<N>,
    a_d: VecVar<N>,
    lambda_d: MatVar<N>,
    d_d: MatVar<N>,
    k_d: MatVar<N>,
    lambda_v: MatVar<N>,
    d_v: MatVar<N>,
    k_v: MatVar<N>,
    f_ext: VecVar<N>,
    axes: AxesVars<N>,
}

/// The reference's per-axis shape ([`Axes`]): appended after every earlier
/// variable, its defaults giving the earlier bits.
#[derive(Clone, Copy, Debug)]
struct AxesVars<const N: usize> {
    offset: VecVar<N>,
    scale: VecVar<N>,
    phase: VecVar<N>,
    omega_step: Var,
    shift: VecVar<N>,
    shift_time: Var,
    shift_duration: Var,
}

impl<const N: usize> AxesVars<N> {
    fn declare(t: &mut Table) -> Self {
        let u = units(N);
        let d = Axes::<N>::default();
        let offset = t.vector::<N>("trajectory.offset", |i| {
            param(
                Some(u.position),
                d.offset[i],
                &axis(
                    "Centre of axis i's sinusoid (a joint's pose, a circle's centre)",
                    N,
                    i,
                ),
            )
        });
        let scale = t.vector::<N>("trajectory.scale", |i| {
            param(
                None,
                d.scale[i],
                &axis(
                    "Axis i's amplitude as a fraction of trajectory.amplitude (0: no sinusoid)",
                    N,
                    i,
                ),
            )
        });
        let phase = t.vector::<N>("trajectory.phase", |i| {
            param(
                Some("rad"),
                d.phase[i],
                &axis(
                    "Phase of axis i's sinusoid: amplitude sin(omega_i t + phase_i)",
                    N,
                    i,
                ),
            )
        });
        let omega_step = t.scalar(
            "trajectory.omega_step",
            param(
                Some("rad/s"),
                d.omega_step,
                "Axis i (from 0) runs at omega_i = trajectory.omega + i trajectory.omega_step",
            ),
        );
        let shift = t.vector::<N>("trajectory.shift", |i| {
            param(
                Some(u.position),
                d.shift[i],
                &axis("A smooth move of axis i's centre by this, over trajectory.shift_duration from trajectory.shift_time (a quintic blend: no jump)", N, i),
            )
        });
        let shift_time = t.scalar(
            "trajectory.shift_time",
            param(
                Some("s"),
                d.shift_time,
                "When the move by trajectory.shift starts",
            )
            .min(0.0),
        );
        let shift_duration = t.scalar(
            "trajectory.shift_duration",
            param(
                Some("s"),
                d.shift_duration,
                "How long the move by trajectory.shift takes",
            )
            .min(1e-6),
        );
        Self {
            offset,
            scale,
            phase,
            omega_step,
            shift,
            shift_time,
            shift_duration,
        }
    }

    fn read(&self, v: &Values) -> Axes<N> {
        let array = |var: VecVar<N>| -> [f64; N] { v.vector(var).into() };
        Axes {
            offset: array(self.offset),
            scale: array(self.scale),
            phase: array(self.phase),
            omega_step: v.real(self.omega_step),
            shift: array(self.shift),
            shift_time: v.real(self.shift_time),
            shift_duration: v.real(self.shift_duration),
        }
    }
}

fn table<const N: usize>() -> (Table, Vars<N>) {
    let u = units(N);
    let mut t = Table::new(
        &identifier("ImpedanceScenario", N),
        &identifier("ImpedanceScenario", N),
        &format!(
            "The paper's section 5 as a source ({N} DOF): desired trajectory, time-varying desired impedance and \
             external force, each a function of time (parameters named like the scenario file's keys)"
        ),
    );
    t.default_experiment = (0.0, 100.0, 1e-3);
    let preset = Preset::Step.scenario();
    let amplitude = t.scalar(
        "trajectory.amplitude",
        param(
            Some(u.position),
            preset.trajectory.amplitude,
            "x_d = amplitude sin(omega t)",
        ),
    );
    let omega = t.scalar(
        "trajectory.omega",
        param(
            Some("rad/s"),
            preset.trajectory.omega,
            "x_d = amplitude sin(omega t)",
        ),
    );
    let imp = &preset.impedance;
    let mut schedules = [[Var(0); 3]; 3];
    for (k, (key, unit, s)) in [
        ("Lambda", "kg", imp.lambda),
        ("D", "N.s/m", imp.damping),
        ("K", "N/m", imp.stiffness),
    ]
    .into_iter()
    .enumerate()
    {
        let desc = |what: &str| {
            format!("{key}_d(t) = constant + amplitude sin(omega t), every diagonal entry: {what}")
        };
        schedules[k] = [
            t.scalar(
                &format!("impedance.{key}.constant"),
                param(Some(unit), s.constant, &desc("constant part (eq. 22)")),
            ),
            t.scalar(
                &format!("impedance.{key}.amplitude"),
                param(Some(unit), s.amplitude, &desc("amplitude")),
            ),
            t.scalar(
                &format!("impedance.{key}.omega"),
                param(Some("rad/s"), s.omega, &desc("angular frequency")),
            ),
        ];
    }
    let kinds = t.enum_type(enum_type::<ForceKind>());
    let kind = t.scalar(
        "force.kind",
        VarSpec::enumeration(kinds, 2, "External force profile: none, step or random"),
    );
    let f = &preset.force;
    let magnitude = t.scalar(
        "force.magnitude",
        param(
            Some(u.force),
            f.magnitude,
            "Step height, or RMS of the random force",
        )
        .min(0.0),
    );
    let time = t.scalar("force.time", param(Some("s"), f.time, "Step time").min(0.0));
    let bandwidth = t.scalar(
        "force.bandwidth",
        param(
            Some("Hz"),
            f.bandwidth,
            "Upper band edge of the random force",
        ),
    );
    let seed = t.scalar(
        "force.seed",
        VarSpec::integer(
            Causality::Parameter,
            0,
            Some(0),
            "Seed of the random force (reproducible bit for bit)",
        ),
    );
    let components = t.scalar(
        "force.components",
        VarSpec::integer(
            Causality::Parameter,
            f.components as i32,
            Some(1),
            "Number of sinusoids per axis in the random force",
        ),
    );
    let x_d = t.vector::<N>("x_d", |i| {
        output(Some(u.position), &axis("Desired position", N, i))
    });
    let v_d = t.vector::<N>("v_d", |i| {
        output(Some(u.velocity), &axis("Desired velocity", N, i))
    });
    let a_d = t.vector::<N>("a_d", |i| {
        output(Some(u.acceleration), &axis("Desired acceleration", N, i))
    });
    let lambda_d = t.matrix::<N>("Lambda_d", |i, j| {
        output(
            Some(u.inertia),
            &entry("Desired inertia Lambda_c + Lambda_v, for plots", N, i, j),
        )
    });
    let d_d = t.matrix::<N>("D_d", |i, j| {
        output(
            Some(u.damping),
            &entry("Desired damping D_c + D_v, for plots", N, i, j),
        )
    });
    let k_d = t.matrix::<N>("K_d", |i, j| {
        output(
            Some(u.stiffness),
            &entry("Desired stiffness K_c + K_v, for plots", N, i, j),
        )
    });
    let f_ext = t.vector::<N>("F_ext", |i| {
        output(Some(u.force), &axis("External force", N, i))
    });
    // what the controller's inputs take (its parameters hold the constant parts)
    let lambda_v = t.matrix::<N>("Lambda_v", |i, j| {
        output(
            Some(u.inertia),
            &entry(
                "Time-varying part of the desired inertia (connect to the controller's Lambda_v)",
                N,
                i,
                j,
            ),
        )
    });
    let d_v = t.matrix::<N>("D_v", |i, j| {
        output(
            Some(u.damping),
            &entry(
                "Time-varying part of the desired damping (connect to the controller's D_v)",
                N,
                i,
                j,
            ),
        )
    });
    let k_v = t.matrix::<N>("K_v", |i, j| {
        output(
            Some(u.stiffness),
            &entry(
                "Time-varying part of the desired stiffness (connect to the controller's K_v)",
                N,
                i,
                j,
            ),
        )
    });
    // appended, so that the value references above stay what they were
    let kind_code = choice_code::<ForceKind>(&mut t, "force.kind");
    let goal_offset = t.scalar(
        "trajectory.goal_offset",
        param(
            Some(u.position),
            0.0,
            "A new goal at runtime: from trajectory.goal_time on, x_d is offset by this (a jump of the reference)",
        ),
    );
    let goal_time = t.scalar(
        "trajectory.goal_time",
        param(Some("s"), 0.0, "When x_d jumps by trajectory.goal_offset").min(0.0),
    );
    let axes = AxesVars::declare(&mut t);
    (
        t,
        Vars {
            amplitude,
            omega,
            goal_offset,
            goal_time,
            schedules,
            kind,
            kind_code,
            magnitude,
            time,
            bandwidth,
            seed,
            components,
            x_d,
            v_d,
            a_d,
            lambda_d,
            d_d,
            k_d,
            f_ext,
            lambda_v,
            d_v,
            k_v,
            axes,
        },
    )
}

pub struct ScenarioFmu<const N: usize> {
    vars: Vars<N>,
    built: Option<(Scenario, ForceProfile, Axes<N>)>,
}

impl<const N: usize> Adapter for ScenarioFmu<N> {
    type Vars = Vars<N>;
    fn describe() -> (Table, Vars<N>) {
        table::<N>()
    }
    fn fresh(vars: Vars<N>) -> Self {
        Self { vars, built: None }
    }
}

impl<const N: usize> Model for ScenarioFmu<N> {
    fn initialize(&mut self, v: &Values, _start_time: f64) -> Result<(), ModelError> {
        let w = &self.vars;
        let mut sc = Preset::Step.scenario();
        sc.trajectory.amplitude = v.real(w.amplitude);
        sc.trajectory.omega = v.real(w.omega);
        sc.trajectory.goal_offset = v.real(w.goal_offset);
        sc.trajectory.goal_time = v.real(w.goal_time);
        let sched = |k: usize| Schedule {
            constant: v.real(w.schedules[k][0]),
            amplitude: v.real(w.schedules[k][1]),
            omega: v.real(w.schedules[k][2]),
        };
        sc.impedance.lambda = sched(0);
        sc.impedance.damping = sched(1);
        sc.impedance.stiffness = sched(2);
        sc.force = Force {
            kind: choose::<ForceKind>(v, w.kind, w.kind_code, "force.kind")?,
            magnitude: v.real(w.magnitude),
            time: v.real(w.time),
            bandwidth: v.real(w.bandwidth),
            seed: v.int(w.seed) as u64,
            components: v.int(w.components) as u32,
        };
        sc.validate()?;
        let axes = w.axes.read(v);
        axes.validate()?;
        let profile = ForceProfile::new(&sc.force, N);
        self.built = Some((sc, profile, axes));
        Ok(())
    }

    fn update_outputs(&mut self, v: &mut Values, t: f64) -> Result<(), ModelError> {
        let (sc, profile, axes) = self
            .built
            .as_ref()
            .ok_or_else(|| ModelError("not initialized".into()))?;
        let s = sc.sample::<N>(t, Vector::zeros(), Vector::zeros(), profile);
        let (x_d, v_d, a_d) = sc.trajectory.axes_at(axes, t);
        let w = &self.vars;
        v.set_vector(w.x_d, &x_d);
        v.set_vector(w.v_d, &v_d);
        v.set_vector(w.a_d, &a_d);
        v.set_matrix(w.lambda_d, &s.lambda_d);
        v.set_matrix(w.d_d, &s.d_d);
        v.set_matrix(w.k_d, &s.k_d);
        v.set_vector(w.f_ext, &s.f_ext);
        let (lambda_v, d_v, k_v) = sc.variable_parts::<N>(t);
        v.set_matrix(w.lambda_v, &lambda_v);
        v.set_matrix(w.d_v, &d_v);
        v.set_matrix(w.k_v, &k_v);
        Ok(())
    }

    fn do_step(&mut self, _v: &mut Values, _t: f64, _h: f64) -> Result<(), ModelError> {
        Ok(()) // a pure function of time
    }

    fn reset(&mut self) {
        *self = Self::fresh(self.vars);
    }

    /// The scenario is a pure function of time and its parameters: all it
    /// remembers is whether it was initialized.
    fn save(&self) -> Vec<u8> {
        save_state(self.built.as_ref().map(|_| ()))
    }

    fn restore(
        &mut self,
        values: &Values,
        start_time: f64,
        bytes: &[u8],
    ) -> Result<(), ModelError> {
        match restore_state::<()>("scenario", bytes)? {
            Some(()) => self.initialize(values, start_time),
            None => {
                self.reset();
                Ok(())
            }
        }
    }
}
