//! A closed loop with arbitrary (non-diagonal) matrices, for tests that the
//! scalar scenario files cannot express.
#![allow(dead_code)]

use tank_impedance_core::{
    build_controller, ControlError, ControllerConfig, ControllerKind, Matrix, Plant, PlantParams,
    Sample, Step, TankParams, Vector,
};

pub type Schedule<const N: usize> = Box<dyn Fn(f64) -> Matrix<N>>;

pub struct Loop<const N: usize> {
    pub cfg: ControllerConfig<N>,
    pub plant: PlantParams<N>,
    pub lambda_d: Schedule<N>,
    pub d_d: Schedule<N>,
    pub k_d: Schedule<N>,
    pub f_ext: Box<dyn Fn(f64) -> Vector<N>>,
    /// x_d = amp * sin(w t) on every axis, with a phase per axis
    pub amp: f64,
    pub w: f64,
    pub dt: f64,
    pub steps: usize,
    pub x0: Vector<N>,
    pub v0: Vector<N>,
}

pub struct Trace<const N: usize> {
    pub outputs: Vec<Step<N>>,
    pub x: Vec<Vector<N>>,
    pub error: Option<ControlError>,
}

/// A symmetric positive definite matrix from a seed-like set of numbers.
pub fn spd<const N: usize>(scale: f64, coupling: f64, seed: u64) -> Matrix<N> {
    let mut state = seed
        .wrapping_mul(6364136223846793005)
        .wrapping_add(1442695040888963407);
    let mut next = move || {
        state = state
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        ((state >> 11) as f64 / (1u64 << 53) as f64) * 2.0 - 1.0
    };
    let a = Matrix::<N>::from_fn(|_, _| next());
    let sym = (a + a.transpose()) * (0.5 * coupling);
    // diagonally dominant: SPD with eigenvalues in [scale - ..., scale + ...]
    let mut m = sym;
    for i in 0..N {
        let off: f64 = (0..N).filter(|&j| j != i).map(|j| sym[(i, j)].abs()).sum();
        m[(i, i)] = scale + off;
    }
    m
}

impl<const N: usize> Loop<N> {
    /// The paper's 1-DOF values on N coupled axes: constant parts `base`, a
    /// time-varying part `sin(t) * var`, a robot `Lambda = 10 I`, `mu = 0.05 I`.
    pub fn paper_like(seed: u64, tank: TankParams) -> Self {
        let lambda_c = spd::<N>(10.0, 2.0, seed);
        let d_c = spd::<N>(1.0, 0.3, seed + 1);
        let k_c = spd::<N>(12.0, 3.0, seed + 2);
        let robot = spd::<N>(10.0, 1.0, seed + 3);
        let mu = Matrix::<N>::identity() * 0.05;
        let mut cfg = ControllerConfig::<N>::scalar(1.0, 1.0, 1.0, 1.0, 0.05, tank);
        cfg.lambda_c = lambda_c;
        cfg.d_c = d_c;
        cfg.k_c = k_c;
        cfg.robot.lambda = robot;
        cfg.robot.mu = mu;
        let lv = spd::<N>(4.0, 1.0, seed + 4);
        let dv = spd::<N>(0.6, 0.1, seed + 5);
        let kv = spd::<N>(10.0, 2.0, seed + 6);
        Self {
            cfg,
            plant: PlantParams {
                lambda: robot,
                mu,
                f_g: Vector::<N>::repeat(1.5),
            },
            lambda_d: Box::new(move |t| lambda_c + lv * (0.3 * t).sin()),
            d_d: Box::new(move |t| d_c + dv * t.sin()),
            k_d: Box::new(move |t| k_c + kv * t.sin()),
            f_ext: Box::new(|t| {
                Vector::<N>::from_fn(|i, _| if t > 2.0 { 2.0 + i as f64 } else { 0.0 })
            }),
            amp: 1.0,
            w: 0.5,
            dt: 1e-3,
            steps: 10_000,
            x0: Vector::<N>::zeros(),
            v0: Vector::<N>::zeros(),
        }
    }

    pub fn sample(&self, t: f64, x: Vector<N>, v: Vector<N>) -> Sample<N> {
        let ph = |i: usize| i as f64 * 0.7;
        Sample {
            t,
            x,
            v,
            f_ext: (self.f_ext)(t),
            x_d: Vector::<N>::from_fn(|i, _| self.amp * (self.w * t + ph(i)).sin()),
            v_d: Vector::<N>::from_fn(|i, _| self.amp * self.w * (self.w * t + ph(i)).cos()),
            a_d: Vector::<N>::from_fn(|i, _| {
                -self.amp * self.w * self.w * (self.w * t + ph(i)).sin()
            }),
            lambda_d: (self.lambda_d)(t),
            d_d: (self.d_d)(t),
            k_d: (self.k_d)(t),
            f_g: self.plant.f_g,
            robot: None,
        }
    }

    pub fn run(&self, kind: ControllerKind) -> Trace<N> {
        let mut c = build_controller(kind, &self.cfg).expect("valid config");
        let mut plant = Plant::new(self.plant, self.x0, self.v0).expect("valid plant");
        let mut trace = Trace {
            outputs: Vec::new(),
            x: Vec::new(),
            error: None,
        };
        for k in 0..=self.steps {
            let t = k as f64 * self.dt;
            let s = self.sample(t, plant.x, plant.v);
            match c.evaluate(&s, self.dt) {
                Ok(step) => {
                    trace.outputs.push(step);
                    trace.x.push(plant.x);
                    if step.e().amax() > 1e3 {
                        break;
                    }
                    plant.step(step.f_tau(), &s.f_ext, self.dt);
                    c.commit(&step);
                }
                Err(e) => {
                    trace.error = Some(e);
                    break;
                }
            }
        }
        trace
    }
}
