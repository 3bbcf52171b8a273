//! `ImpedancePlant`: the robot of eq. (11) as an FMU.

use crate::adapter::{
    axis, diagonal, entry, identifier, input, output, param, restore_state, save_state, Adapter,
};
use fmi_layer::{MatVar, Model, ModelError, Table, Values, Var, VecVar};
use tank_impedance_core::{Environment, Plant, PlantParams, Vector, Wall};

#[derive(Clone, Copy, Debug)]
pub(super) struct Vars<const N: usize> {
    lambda: MatVar<N>,
    mu: MatVar<N>,
    x0: VecVar<N>,
    v0: VecVar<N>,
    f_tau: VecVar<N>,
    f_ext: VecVar<N>,
    f_g: VecVar<N>,
    x: VecVar<N>,
    v: VecVar<N>,
    a: VecVar<N>,
    f_c: Var,
    v_s: Var,
    wall_x: Var,
    wall_k: Var,
    wall_d: Var,
    f_env: VecVar<N>,
    f_sensed: VecVar<N>,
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
    let lambda = t.matrix::<N>("Lambda", |i, j| {
        param(
            Some("kg"),
            diagonal(i, j, 10.0),
            &entry("Inertia, SPD", N, i, j),
        )
    });
    let mu = t.matrix::<N>("mu", |i, j| {
        param(
            Some("N.s/m"),
            diagonal(i, j, 0.05),
            &entry("Damping / Coriolis matrix", N, i, j),
        )
    });
    let x0 = t.vector::<N>("x0", |i| {
        param(Some("m"), 0.0, &axis("Initial position", N, i))
    });
    let v0 = t.vector::<N>("v0", |i| {
        param(Some("m/s"), 0.0, &axis("Initial velocity", N, i))
    });
    let f_tau = t.vector::<N>("F_tau", |i| {
        input(Some("N"), 0.0, &axis("Actuator force", N, i))
    });
    let f_ext = t.vector::<N>("F_ext", |i| {
        input(Some("N"), 0.0, &axis("External force", N, i))
    });
    let f_g = t.vector::<N>("F_g", |i| {
        input(Some("N"), 0.0, &axis("Gravity force", N, i))
    });
    let x = t.vector::<N>("x", |i| output(Some("m"), &axis("Position", N, i)));
    let v = t.vector::<N>("v", |i| output(Some("m/s"), &axis("Velocity", N, i)));
    let forces: Vec<u32> = f_tau.vrs().chain(f_ext.vrs()).chain(f_g.vrs()).collect();
    let a = t.vector::<N>("a", |i| {
        output(
            Some("m/s2"),
            &axis("Acceleration under the current inputs", N, i),
        )
        .depends_on(forces.clone())
    });
    // appended, so that the value references above stay what they were
    let f_c = t.scalar(
        "F_c",
        param(Some("N"), 0.0, "Coulomb friction F_c tanh(v / v_s) on every axis (0: none); with it or a wall the plant is integrated by RK4 sub-steps of at most 0.1 ms").min(0.0),
    );
    let v_s = t.scalar(
        "v_s",
        param(
            Some("m/s"),
            1e-3,
            "Velocity below which the Coulomb friction is smoothed",
        )
        .min(1e-9),
    );
    let wall_x = t.scalar(
        "wall_x",
        param(
            Some("m"),
            0.0,
            "Position of a one-sided wall on every axis: in contact while x > wall_x",
        ),
    );
    let wall_k = t.scalar(
        "wall_K",
        param(Some("N/m"), 0.0, "Wall stiffness (0: no wall); the wall pushes with max(0, wall_K (x - wall_x) + wall_D v) and never pulls").min(0.0),
    );
    let wall_d = t.scalar("wall_D", param(Some("N.s/m"), 0.0, "Wall damping").min(0.0));
    let f_env = t.vector::<N>("F_env", |i| {
        output(
            Some("N"),
            &axis("Contact force of the wall on the robot", N, i),
        )
    });
    let f_sensed = t.vector::<N>("F_sensed", |i| {
        output(
            Some("N"),
            &axis("What a force sensor measures, F_ext + F_env: connect it to the controller's F_ext (with force_sensing = continuous when there is a wall)", N, i),
        )
        .depends_on(f_ext.vrs())
    });
    (
        t,
        Vars {
            lambda,
            mu,
            x0,
            v0,
            f_tau,
            f_ext,
            f_g,
            x,
            v,
            a,
            f_c,
            v_s,
            wall_x,
            wall_k,
            wall_d,
            f_env,
            f_sensed,
        },
    )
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
        let (x, vel, f_env) = (p.x, p.v, p.contact_force());
        v.set_vector(w.x, &x);
        v.set_vector(w.v, &vel);
        v.set_vector(w.a, &a);
        v.set_vector(w.f_env, &f_env);
        v.set_vector(w.f_sensed, &(v.vector(w.f_ext) + f_env));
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
