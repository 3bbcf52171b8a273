//! A toy model served by the FMI layer in-process: the layer's tests need no
//! built `.so`. `y = gain * u + offset` (a 3-vector input and output), and `s`, the
//! integral of `u`, advanced exactly over each step.

use fmi_layer::{
    Causality, Model, ModelError, ModelFactory, Product, Table, Values, Var, VarSpec, VecVar,
};

/// What the toy computes at a communication point.
pub struct Outputs {
    pub y: nalgebra::SVector<f64, 3>,
    pub s: nalgebra::SVector<f64, 3>,
}

fmi_layer::variables! {
    /// The toy's variables, each declared once (fmi_layer::variables!).
    pub struct Vars in t, writes o: &Outputs {
        gain: Var = t.scalar("gain", VarSpec::real(Causality::Parameter, None, 2.0, "Gain")
            .min(-10.0).max(10.0));
        u: VecVar<3> = t.vector_of("u", VarSpec::real(Causality::Input, Some("m"), 0.0, "Input"));
        y: VecVar<3> = t.vector::<3>("y", |i| VarSpec::real(Causality::Output, Some("m"), 0.0,
            &fmi_layer::axis("Output", 3, i)).depends_on(u.vrs().nth(i))) => &o.y;
        s: VecVar<3> = t.vector_of("s", VarSpec::real(Causality::Output, Some("m"), 0.0, "Integral"))
            => &o.s;
        // one line is all a new variable takes: the tests check that it
        // reaches both XMLs, the listing, the bounds check and the model
        offset: Var = t.scalar("offset", VarSpec::real(Causality::Parameter, Some("m"), 0.0,
            "Added to y").min(-1.0).max(1.0));
    }
}

pub fn describe() -> (Table, Vars) {
    let mut t = Table::new("Toy", "Toy", "y = gain u + offset, s = integral of u");
    t.product = Product {
        name: "fmi-layer-tests",
        version: "0",
        authors: "tests",
        license: "MIT",
        year: 2026,
    };
    let vars = Vars::declare(&mut t);
    (t, vars)
}

pub struct Toy {
    v: Vars,
    gain: Option<f64>,
    s: [f64; 3],
}

impl Model for Toy {
    fn initialize(&mut self, values: &Values, _start: f64) -> Result<(), ModelError> {
        let g = values.real(self.v.gain);
        if g == 0.0 {
            return Err(ModelError("gain = 0 is refused".into()));
        }
        self.gain = Some(g);
        Ok(())
    }
    fn update_outputs(&mut self, values: &mut Values, _t: f64) -> Result<(), ModelError> {
        let g = self.gain.expect("initialized");
        let u = values.vector(self.v.u);
        let offset = values.real(self.v.offset);
        let outputs = Outputs {
            y: u * g + nalgebra::SVector::repeat(offset),
            s: self.s.into(),
        };
        self.v.write(values, &outputs);
        Ok(())
    }
    fn do_step(&mut self, values: &mut Values, _t: f64, h: f64) -> Result<(), ModelError> {
        let u = values.vector(self.v.u);
        for i in 0..3 {
            self.s[i] += h * u[i];
        }
        Ok(())
    }
    fn save(&self) -> Vec<u8> {
        postcard::to_stdvec(&(self.gain, self.s)).unwrap()
    }
    fn reset(&mut self) {
        self.gain = None;
        self.s = [0.0; 3];
    }
    fn restore(&mut self, _v: &Values, _t: f64, bytes: &[u8]) -> Result<(), ModelError> {
        (self.gain, self.s) = postcard::from_bytes(bytes).map_err(|e| ModelError(e.to_string()))?;
        Ok(())
    }
}

pub const FACTORIES: &[ModelFactory] = &[ModelFactory {
    table: || describe().0,
    create: || {
        Box::new(Toy {
            v: describe().1,
            gain: None,
            s: [0.0; 3],
        })
    },
}];
