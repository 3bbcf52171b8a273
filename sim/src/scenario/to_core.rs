//! What a scenario stands for in the core: its controller's configuration,
//! its plant and environment, and the sample the controller reads at t.

use super::{ForceProfile, ModelSpec, Scenario};
use tank_impedance_core::{
    ControllerConfig, Environment, ForceSensing, Matrix, PlantParams, Sample, TankParams, Vector,
    Wall,
};

impl Scenario {
    /// The robot model the controller compensates with: `[model]`, else the
    /// plant (a perfect model).
    pub fn robot_model(&self) -> ModelSpec {
        self.model.unwrap_or(ModelSpec {
            lambda: self.plant.lambda,
            mu: self.plant.mu,
        })
    }

    /// The controller of this scenario: constant parts of the schedule, the
    /// robot model (`[model]`, else the plant: a perfect model), the tank.
    /// `storage` and `update` are the defaults.
    pub fn controller_config<const N: usize>(&self) -> ControllerConfig<N> {
        let imp = &self.impedance;
        let model = self.robot_model();
        let mut c = ControllerConfig::scalar(
            imp.lambda.constant,
            imp.damping.constant,
            imp.stiffness.constant,
            model.lambda,
            model.mu,
            TankParams {
                t_max: self.tank.t_max,
                t_min: self.tank.t_min,
                t_0: self.tank.t_0,
            },
        );
        c.inertia_floor = imp.inertia_floor;
        c.h_max = self.dt_max.unwrap_or(0.0);
        if self.wall.is_some() {
            // the wall's force changes within a step: the controller is told so
            c.force_sensing = ForceSensing::Continuous;
        }
        c
    }

    /// Friction and the wall the plant meets.
    pub fn environment(&self) -> Environment {
        Environment {
            coulomb: self.plant.f_c,
            v_s: self.plant.v_s,
            wall: self.wall.map(|w| Wall {
                x: w.x,
                k: w.k,
                d: w.d,
            }),
        }
    }

    pub fn plant_params<const N: usize>(&self) -> PlantParams<N> {
        PlantParams {
            lambda: Matrix::<N>::identity() * self.plant.lambda,
            mu: Matrix::<N>::identity() * self.plant.mu,
            f_g: Vector::<N>::repeat(self.plant.f_g),
        }
    }

    /// Everything the controller is told at t, for a robot at `(x, v)`.
    /// The time-varying parts of `Lambda_d`, `D_d`, `K_d` at t (eq. 22).
    pub fn variable_parts<const N: usize>(&self, t: f64) -> (Matrix<N>, Matrix<N>, Matrix<N>) {
        let i = Matrix::<N>::identity();
        let imp = &self.impedance;
        (
            i * imp.lambda.variable(t),
            i * imp.damping.variable(t),
            i * imp.stiffness.variable(t),
        )
    }

    pub fn sample<const N: usize>(
        &self,
        t: f64,
        x: Vector<N>,
        v: Vector<N>,
        f_ext: &ForceProfile,
    ) -> Sample<N> {
        let (x_d, v_d, a_d) = self.trajectory.at(t);
        let i = Matrix::<N>::identity();
        let imp = &self.impedance;
        Sample {
            t,
            x,
            v,
            f_ext: Vector::<N>::from_fn(|axis, _| f_ext.at(t, axis)),
            x_d: Vector::<N>::repeat(x_d),
            v_d: Vector::<N>::repeat(v_d),
            a_d: Vector::<N>::repeat(a_d),
            lambda_d: i * imp.lambda.at(t),
            d_d: i * imp.damping.at(t),
            k_d: i * imp.stiffness.at(t),
            f_g: Vector::<N>::repeat(self.plant.f_g),
            robot: None,
        }
    }
}
