//! An FMI 2.0 co-simulation instance of one of our FMUs, called through its
//! C ABI in this process, initialised at its start values: what
//! `benches/fmi_cycle.rs` and `examples/fmi_copies.rs` drive.
#![allow(dead_code)]

use fmi_layer::fmi2::{
    fmi2EnterInitializationMode, fmi2ExitInitializationMode, fmi2FreeInstance, fmi2Instantiate,
    fmi2SetupExperiment,
};
use fmi_layer::fmi_sys::fmi2::*;
use fmi_layer::{Causality, Kind, Table, VarSpec};
use std::ffi::CString;
use tank_impedance_fmus::FACTORIES;

pub struct Instance {
    pub comp: fmi2Component,
    pub table: Table,
}

impl Instance {
    /// The FMU `id` (its model identifier), instantiated and initialised.
    pub fn new(id: &str) -> Self {
        let f = FACTORIES
            .iter()
            .find(|f| (f.table)().model_identifier == id)
            .unwrap_or_else(|| panic!("no FMU {id}"));
        let table = (f.table)();
        let guid = CString::new(fmi_layer::xml::fmi2::guid(&table)).unwrap();
        let name = CString::new("bench").unwrap();
        let callbacks = fmi2CallbackFunctions {
            logger: None,
            allocateMemory: None,
            freeMemory: None,
            stepFinished: None,
            componentEnvironment: std::ptr::null_mut(),
        };
        let comp = unsafe {
            fmi2Instantiate(
                name.as_ptr(),
                fmi2Type_fmi2CoSimulation,
                guid.as_ptr(),
                std::ptr::null(),
                &callbacks,
                0,
                0,
            )
        };
        assert!(!comp.is_null());
        unsafe {
            assert_eq!(fmi2SetupExperiment(comp, 0, 0.0, 0.0, 0, 0.0), 0);
            assert_eq!(fmi2EnterInitializationMode(comp), 0);
            assert_eq!(fmi2ExitInitializationMode(comp), 0);
        }
        Self { comp, table }
    }

    /// The value references of the variables `keep` picks.
    pub fn refs(&self, keep: impl Fn(&VarSpec) -> bool) -> Vec<u32> {
        (self.table.variables.iter().enumerate())
            .filter(|(_, v)| keep(v))
            .map(|(i, _)| i as u32)
            .collect()
    }

    pub fn inputs(&self) -> Vec<u32> {
        self.refs(|v| v.causality == Causality::Input)
    }

    pub fn outputs(&self) -> Vec<u32> {
        self.refs(|v| v.causality == Causality::Output)
    }

    /// The start values of `vrs` (0 where a variable has none).
    pub fn starts(&self, vrs: &[u32]) -> Vec<f64> {
        vrs.iter()
            .map(|&vr| match self.table.variables[vr as usize].kind {
                Kind::Real { start, .. } => start,
                _ => 0.0,
            })
            .collect()
    }
}

impl Drop for Instance {
    fn drop(&mut self) {
        unsafe { fmi2FreeInstance(self.comp) };
    }
}
