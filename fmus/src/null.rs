//! `NullModel`: an FMU that does nothing (16 inputs, 16 outputs held at 0).
//! It exists to measure what an importer's master costs per step by itself,
//! as the baseline of `benchmarks/fmpy_cosim.py`.

use crate::adapter::{input, output, Adapter};
use fmi_layer::{Model, ModelError, Table, Values};

fn table() -> Table {
    let mut t = Table::new("NullModel", "NullModel", "Does nothing: 16 inputs, 16 outputs held at 0 (a baseline for measuring a master's own cost per step)");
    t.vector::<16>("u", |_| input(None, 0.0, "Ignored input"));
    t.vector::<16>("y", |_| output(None, "Always 0"));
    t
}

pub struct NullFmu;

impl Adapter for NullFmu {
    type Vars = ();
    fn describe() -> (Table, ()) {
        (table(), ())
    }
    fn fresh(_: ()) -> Self {
        NullFmu
    }
}

impl Model for NullFmu {
    fn initialize(&mut self, _: &Values, _: f64) -> Result<(), ModelError> {
        Ok(())
    }
    fn update_outputs(&mut self, _: &mut Values, _: f64) -> Result<(), ModelError> {
        Ok(())
    }
    fn do_step(&mut self, _: &mut Values, _: f64, _: f64) -> Result<(), ModelError> {
        Ok(())
    }
    fn reset(&mut self) {}

    fn save(&self) -> Vec<u8> {
        Vec::new()
    }
    fn restore(&mut self, _: &Values, _: f64, _: &[u8]) -> Result<(), ModelError> {
        Ok(())
    }
}
