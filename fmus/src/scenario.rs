//! `ImpedanceScenario`: the paper's experiments as a source FMU. Its
//! parameters are the scenario file's keys ([`keys`]): the same names,
//! meanings, ranges and start values (the `step` preset), declared in
//! [`parameters`].

mod parameters;

use crate::adapter::{
    choice_code, choose, enum_type, identifier, output, restore_state, save_state, Adapter,
};
use crate::units::units;
use fmi_layer::{Causality, MatVar, Model, ModelError, Table, Values, Var, VarSpec, VecVar};
use parameters::{AxesVars, KeyVars};
use tank_impedance_core::{Matrix, Sample, Vector};
use tank_impedance_sim::scenario::keys;
use tank_impedance_sim::scenario::{Axes, ForceKind, ForceProfile, Preset, Scenario};

/// What the source gives at t.
struct Signals<const N: usize> {
    sample: Sample<N>,
    reference: (Vector<N>, Vector<N>, Vector<N>),
    variable: (Matrix<N>, Matrix<N>, Matrix<N>),
}

fn table<const N: usize>() -> (Table, Vars<N>) {
    let mut t = Table::new(
        &identifier("ImpedanceScenario", N),
        &identifier("ImpedanceScenario", N),
        &format!(
            "The paper's section 5 as a source ({N} DOF): desired trajectory, time-varying desired impedance and \
             external force, each a function of time (parameters named like the scenario file's keys)"
        ),
    );
    t.default_experiment = (0.0, 100.0, 1e-3);
    let vars = Vars::declare(&mut t);
    (t, vars)
}

fmi_layer::variables! {
    /// Value references of the scenario FMU.
    pub(crate) struct Vars<const N: usize> in t, writes o: &Signals<N> {
        let u = units(N);
        let preset = Preset::Step.scenario();
        trajectory: KeyVars = KeyVars::declare(t, u, &preset, keys::TRAJECTORY_KEYS);
        impedance: [KeyVars; 3] = keys::IMPEDANCE_KEYS.map(|k| KeyVars::declare(t, u, &preset, k));
        let kinds = t.enum_type(enum_type::<ForceKind>());
        kind: Var = t.scalar("force.kind", VarSpec::enumeration(kinds, 2, "External force profile: none, step or random"));
        force: KeyVars = KeyVars::declare(t, u, &preset, keys::FORCE_KEYS);
        seed: Var = t.scalar("force.seed", VarSpec::integer(Causality::Parameter, 0, Some(0),
            "Seed of the random force (reproducible bit for bit)"));
        components: Var = t.scalar("force.components", VarSpec::integer(Causality::Parameter,
            preset.force.components as i32, Some(1), "Number of sinusoids per axis in the random force"));
        x_d: VecVar<N> = t.vector_of("x_d", output(Some(u.position), "Desired position")) => &o.reference.0;
        v_d: VecVar<N> = t.vector_of("v_d", output(Some(u.velocity), "Desired velocity")) => &o.reference.1;
        a_d: VecVar<N> = t.vector_of("a_d", output(Some(u.acceleration), "Desired acceleration")) => &o.reference.2;
        lambda_d: MatVar<N> = t.matrix_of("Lambda_d", output(Some(u.inertia), "Desired inertia Lambda_c + Lambda_v, for plots"))
            => &o.sample.lambda_d;
        d_d: MatVar<N> = t.matrix_of("D_d", output(Some(u.damping), "Desired damping D_c + D_v, for plots"))
            => &o.sample.d_d;
        k_d: MatVar<N> = t.matrix_of("K_d", output(Some(u.stiffness), "Desired stiffness K_c + K_v, for plots"))
            => &o.sample.k_d;
        f_ext: VecVar<N> = t.vector_of("F_ext", output(Some(u.force), "External force")) => &o.sample.f_ext;
        // what the controller's inputs take (its parameters hold the constant parts)
        lambda_v: MatVar<N> = t.matrix_of("Lambda_v", output(Some(u.inertia),
            "Time-varying part of the desired inertia (connect to the controller's Lambda_v)")) => &o.variable.0;
        d_v: MatVar<N> = t.matrix_of("D_v", output(Some(u.damping),
            "Time-varying part of the desired damping (connect to the controller's D_v)")) => &o.variable.1;
        k_v: MatVar<N> = t.matrix_of("K_v", output(Some(u.stiffness),
            "Time-varying part of the desired stiffness (connect to the controller's K_v)")) => &o.variable.2;
        // appended, so that the value references above stay what they were
        kind_code: Var = choice_code::<ForceKind>(t, "force.kind");
        goal: KeyVars = KeyVars::declare(t, u, &preset, keys::GOAL_KEYS);
        axes: AxesVars<N> = AxesVars::declare(t);
    }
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
        for keys in [w.trajectory, w.force, w.goal].iter().chain(&w.impedance) {
            keys.read(v, &mut sc);
        }
        sc.force.kind = choose::<ForceKind>(v, w.kind, w.kind_code, "force.kind")?;
        sc.force.seed = v.int(w.seed) as u64;
        sc.force.components = v.int(w.components) as u32;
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
        let signals = Signals {
            sample: sc.sample::<N>(t, Vector::zeros(), Vector::zeros(), profile),
            reference: sc.trajectory.axes_at(axes, t),
            variable: sc.variable_parts::<N>(t),
        };
        self.vars.write(v, &signals);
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
