//! `ImpedancePlant`: the robot of eq. (11) as an FMU. Its start values are
//! the plant of the paper's scenarios (sim's `step` preset).

use crate::adapter::{
    diagonal, identifier, input, output, param, restore_state, save_state, Adapter,
};
use fmi_layer::{MatVar, Model, ModelError, Table, Values, Var, VecVar};
use tank_impedance_core::{Environment, Plant, PlantParams, Vector, Wall};
use tank_impedance_sim::Preset;

/// What the plant shows at a communication point.
struct Outputs<const N: usize> {
    x: Vector<N>,
    v: Vector<N>,
    a: Vector<N>,
    f_env: Vector<N>,
    f_sensed: Vector<N>,
}

fn table<const N: usize>() -> (Table, Vars<N>) {
    let mut t = Table::new(
        &identifier("ImpedancePlant", N),
        &identifier("ImpedancePlant", N),
        &format!(
            "Robot of eq. (11), {N} DOF: Lambda x'' + mu x' + F_g = F_tau + F_ext with constant Lambda, mu; \
             inputs held over each communication step and integrated exactly (matrix exponential); \
             optionally with Coulomb friction and a wall whose contact force F_env is an output (then RK4 sub-steps)"
        ),
    );
    t.default_experiment = (0.0, 100.0, 1e-3);
    let vars = Vars::declare(&mut t);
    (t, vars)
}

fmi_layer::variables! {
    /// Value references of the plant FMU.
    pub(crate) struct Vars<const N: usize> in t, writes o: &Outputs<N> {
        let p = Preset::Step.scenario().plant;
        lambda: MatVar<N> = t.matrix_from("Lambda", param(Some("kg"), 0.0, "Inertia, SPD"),
            |i, j| Some(diagonal(i, j, p.lambda)));
        mu: MatVar<N> = t.matrix_from("mu", param(Some("N.s/m"), 0.0, "Damping / Coriolis matrix"),
            |i, j| Some(diagonal(i, j, p.mu)));
        x0: VecVar<N> = t.vector_of("x0", param(Some("m"), p.x0, "Initial position"));
        v0: VecVar<N> = t.vector_of("v0", param(Some("m/s"), p.v0, "Initial velocity"));
        f_tau: VecVar<N> = t.vector_of("F_tau", input(Some("N"), 0.0, "Actuator force"));
        f_ext: VecVar<N> = t.vector_of("F_ext", input(Some("N"), 0.0, "External force"));
        f_g: VecVar<N> = t.vector_of("F_g", input(Some("N"), 0.0, "Gravity force"));
        x: VecVar<N> = t.vector_of("x", output(Some("m"), "Position")) => &o.x;
        v: VecVar<N> = t.vector_of("v", output(Some("m/s"), "Velocity")) => &o.v;
        let forces: Vec<u32> = f_tau.vrs().chain(f_ext.vrs()).chain(f_g.vrs()).collect();
        a: VecVar<N> = t.vector_of("a", output(Some("m/s2"), "Acceleration under the current inputs")
            .depends_on(forces)) => &o.a;
        // appended, so that the value references above stay what they were
        f_c: Var = t.scalar("F_c", param(Some("N"), p.f_c,
            "Coulomb friction F_c tanh(v / v_s) on every axis (0: none); with it or a wall the plant is integrated by RK4 sub-steps of at most 0.1 ms").min(0.0));
        v_s: Var = t.scalar("v_s", param(Some("m/s"), p.v_s,
            "Velocity below which the Coulomb friction is smoothed").min(1e-9));
        wall_x: Var = t.scalar("wall_x", param(Some("m"), 0.0,
            "Position of a one-sided wall on every axis: in contact while x > wall_x"));
        wall_k: Var = t.scalar("wall_K", param(Some("N/m"), 0.0,
            "Wall stiffness (0: no wall); the wall pushes with max(0, wall_K (x - wall_x) + wall_D v) and never pulls").min(0.0));
        wall_d: Var = t.scalar("wall_D", param(Some("N.s/m"), 0.0, "Wall damping").min(0.0));
        f_env: VecVar<N> = t.vector_of("F_env", output(Some("N"), "Contact force of the wall on the robot"))
            => &o.f_env;
        f_sensed: VecVar<N> = t.vector_of("F_sensed", output(Some("N"),
            "What a force sensor measures, F_ext + F_env: connect it to the controller's F_ext (with force_sensing = continuous when there is a wall)")
            .depends_on(f_ext.vrs())) => &o.f_sensed;
    }
}

pub struct PlantFmu<const N: usize> {
    vars: Vars<N>,
    plant: Option<Plant<N>>,
}

impl<const N: usize> Adapter for PlantFmu<N> {
    type Vars = Vars<N>;
    fn describe() -> (Table, Vars<N>) {
        table::<N>()
    }
    fn fresh(vars: Vars<N>) -> Self {
        Self { vars, plant: None }
    }
}

impl<const N: usize> Model for PlantFmu<N> {
    fn initialize(&mut self, v: &Values, _start_time: f64) -> Result<(), ModelError> {
        let w = &self.vars;
        let params = PlantParams {
            lambda: v.matrix(w.lambda),
            mu: v.matrix(w.mu),
            f_g: v.vector(w.f_g),
        };
        let k = v.real(w.wall_k);
        let env = Environment {
            coulomb: v.real(w.f_c),
            v_s: v.real(w.v_s),
            wall: (k > 0.0).then(|| Wall {
                x: v.real(w.wall_x),
                k,
                d: v.real(w.wall_d),
            }),
        };
        self.plant =
            Some(Plant::new(params, v.vector(w.x0), v.vector(w.v0))?.with_environment(env)?);
        Ok(())
    }

    fn update_outputs(&mut self, v: &mut Values, _t: f64) -> Result<(), ModelError> {
        let w = self.vars;
        let p = self
            .plant
            .as_mut()
            .ok_or_else(|| ModelError("not initialized".into()))?;
        p.set_gravity(v.vector(w.f_g));
        let a = p.acceleration(&v.vector(w.f_tau), &v.vector(w.f_ext));
        let f_env = p.contact_force();
        let outputs = Outputs {
            x: p.x,
            v: p.v,
            a,
            f_env,
            f_sensed: v.vector(w.f_ext) + f_env,
        };
        w.write(v, &outputs);
        Ok(())
    }

    fn do_step(&mut self, v: &mut Values, _t: f64, h: f64) -> Result<(), ModelError> {
        let w = self.vars;
        let p = self
            .plant
            .as_mut()
            .ok_or_else(|| ModelError("not initialized".into()))?;
        p.set_gravity(v.vector(w.f_g));
        p.step(&v.vector(w.f_tau), &v.vector(w.f_ext), h);
        if p.x.iter().chain(p.v.iter()).any(|s| !s.is_finite()) {
            return Err(ModelError(format!(
                "the robot state became non-finite over a step of {h} s"
            )));
        }
        Ok(())
    }

    fn reset(&mut self) {
        *self = Self::fresh(self.vars);
    }

    fn save(&self) -> Vec<u8> {
        save_state(self.plant.as_ref().map(|p| (p.x, p.v)))
    }

    fn restore(
        &mut self,
        values: &Values,
        start_time: f64,
        bytes: &[u8],
    ) -> Result<(), ModelError> {
        match restore_state::<(Vector<N>, Vector<N>)>("plant", bytes)? {
            Some((x, v)) => {
                self.initialize(values, start_time)?;
                let p = self.plant.as_mut().expect("just built");
                p.x = x;
                p.v = v;
            }
            None => self.reset(),
        }
        Ok(())
    }
}
