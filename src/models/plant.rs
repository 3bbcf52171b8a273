//! `ImpedancePlant`: the robot of eq. (11) as an FMU.

use super::{
    axis, diagonal, entry, identifier, input, output, param, restore_state, save_state, Adapter,
};
use crate::control::{Plant, PlantParams, Vector};
use fmi_layer::{MatVar, Model, ModelError, Table, Values, VecVar};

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
}

fn table<const N: usize>() -> (Table, Vars<N>) {
    let mut t = Table::new(
        &identifier("ImpedancePlant", N),
        &identifier("ImpedancePlant", N),
        &format!(
            "Robot of eq. (11), {N} DOF: Lambda x'' + mu x' + F_g = F_tau + F_ext with constant Lambda, mu; \
             inputs held over each communication step and integrated exactly (matrix exponential)"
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
        self.plant = Some(Plant::new(params, v.vector(w.x0), v.vector(w.v0))?);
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
        let (x, vel) = (p.x, p.v);
        v.set_vector(w.x, &x);
        v.set_vector(w.v, &vel);
        v.set_vector(w.a, &a);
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
