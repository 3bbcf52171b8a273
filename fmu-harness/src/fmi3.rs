//! The harness as an FMI 3.0 importer: it unpacks `<dist>/fmi3/<id>.fmu`,
//! reads its `modelDescription.xml` with its own types (arrays, the
//! independent variable, Int32 and Enumeration), loads
//! `binaries/x86_64-linux/<id>.so` with fmi-sys's FMI 3.0 binding, and logs
//! through a `logMessage` callback of its own. Like the FMI 2.0 side it
//! imports nothing from the library.

use crate::fmu::dist;
use fmi_sys::fmi3::*;
use serde::Deserialize;
use std::ffi::{CStr, CString};
use std::path::PathBuf;
use std::sync::{Mutex, OnceLock};

#[derive(Debug, Clone, Deserialize)]
pub struct Description {
    #[serde(rename = "@fmiVersion")]
    pub fmi_version: String,
    #[serde(rename = "@instantiationToken")]
    pub token: String,
    #[serde(rename = "CoSimulation")]
    pub co_simulation: CoSimulation,
    #[serde(rename = "ModelVariables")]
    pub model_variables: ModelVariables,
}

#[derive(Debug, Clone, Deserialize)]
pub struct CoSimulation {
    #[serde(rename = "@modelIdentifier")]
    pub model_identifier: String,
    #[serde(rename = "@hasEventMode", default)]
    pub has_event_mode: bool,
    #[serde(rename = "@canGetAndSetFMUState", default)]
    pub can_get_and_set_fmu_state: bool,
}

#[derive(Debug, Clone, Deserialize)]
pub struct ModelVariables {
    #[serde(rename = "$value")]
    pub variables: Vec<Element>,
}

/// One `<Float64>`, `<Int32>` or `<Enumeration>` element.
#[derive(Debug, Clone, Deserialize)]
pub enum Element {
    Float64(Variable),
    Int32(Variable),
    Enumeration(Variable),
}

#[derive(Debug, Clone, Deserialize)]
pub struct Variable {
    #[serde(rename = "@name")]
    pub name: String,
    #[serde(rename = "@valueReference")]
    pub value_reference: u32,
    #[serde(rename = "@causality", default = "local")]
    pub causality: String,
    #[serde(rename = "@variability", default = "continuous")]
    pub variability: String,
    #[serde(rename = "@min")]
    pub min: Option<f64>,
    #[serde(rename = "@max")]
    pub max: Option<f64>,
    #[serde(rename = "@start")]
    pub start: Option<String>,
    #[serde(rename = "Dimension", default)]
    pub dimensions: Vec<Dimension>,
}

fn local() -> String {
    "local".into()
}

fn continuous() -> String {
    "continuous".into()
}

#[derive(Debug, Clone, Deserialize)]
pub struct Dimension {
    #[serde(rename = "@start")]
    pub start: usize,
}

/// What a variable is, with its number of values.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Type {
    Float64,
    Int32,
    Enumeration,
}

#[derive(Debug, Clone)]
pub struct Var {
    pub name: String,
    pub vr: u32,
    pub ty: Type,
    pub causality: String,
    pub variability: String,
    /// How many values the variable holds (the product of its dimensions).
    pub len: usize,
    pub min: Option<f64>,
    pub max: Option<f64>,
    /// The start values, space-separated in the XML.
    pub start: Vec<f64>,
}

impl Description {
    pub fn parse(xml: &str) -> Result<Self, String> {
        quick_xml::de::from_str(xml).map_err(|e| e.to_string())
    }

    pub fn vars(&self) -> Vec<Var> {
        self.model_variables
            .variables
            .iter()
            .map(|e| {
                let (ty, v) = match e {
                    Element::Float64(v) => (Type::Float64, v),
                    Element::Int32(v) => (Type::Int32, v),
                    Element::Enumeration(v) => (Type::Enumeration, v),
                };
                Var {
                    name: v.name.clone(),
                    vr: v.value_reference,
                    ty,
                    causality: v.causality.clone(),
                    variability: v.variability.clone(),
                    len: v.dimensions.iter().map(|d| d.start).product(),
                    min: v.min,
                    max: v.max,
                    start: v
                        .start
                        .as_deref()
                        .unwrap_or("")
                        .split_whitespace()
                        .map(|s| s.parse().expect("a number"))
                        .collect(),
                }
            })
            .collect()
    }
}

/// One unpacked FMI 3.0 FMU with its library loaded.
pub struct Fmu3 {
    pub id: String,
    pub dir: PathBuf,
    pub md: Description,
    pub vars: Vec<Var>,
    pub lib: Fmi3Binding,
}

impl Fmu3 {
    pub fn var(&self, name: &str) -> &Var {
        self.vars
            .iter()
            .find(|v| v.name == name)
            .unwrap_or_else(|| panic!("{}: no variable {name}", self.id))
    }
}

fn open(id: &str) -> Fmu3 {
    let archive = dist().join("fmi3").join(format!("{id}.fmu"));
    let file =
        std::fs::File::open(&archive).unwrap_or_else(|e| panic!("{}: {e}", archive.display()));
    let mut zip =
        zip::ZipArchive::new(file).unwrap_or_else(|e| panic!("{}: {e}", archive.display()));
    let dir = crate::fmu::work_dir()
        .join("unpacked-fmi3")
        .join(format!("{id}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    zip.extract(&dir)
        .unwrap_or_else(|e| panic!("unpacking {}: {e}", archive.display()));
    let xml = std::fs::read_to_string(dir.join("modelDescription.xml")).unwrap();
    let md = Description::parse(&xml).unwrap_or_else(|e| panic!("{id}: {e}"));
    assert_eq!(md.fmi_version, "3.0");
    assert_eq!(md.co_simulation.model_identifier, id);
    let so = dir
        .join("binaries")
        .join("x86_64-linux")
        .join(format!("{id}.so"));
    // SAFETY: loading the FMU under test runs its initialisers
    let lib = unsafe { Fmi3Binding::new(&so) }.unwrap_or_else(|e| panic!("{}: {e}", so.display()));
    Fmu3 {
        id: id.into(),
        dir,
        vars: md.vars(),
        md,
        lib,
    }
}

/// The FMI 3.0 FMU `id`, unpacked and loaded once per process.
pub fn fmu3(id: &str) -> &'static Fmu3 {
    static ALL: OnceLock<Mutex<Vec<&'static Fmu3>>> = OnceLock::new();
    let mut all = ALL.get_or_init(Default::default).lock().unwrap();
    if let Some(f) = all.iter().find(|f| f.id == id) {
        return f;
    }
    let f: &'static Fmu3 = Box::leak(Box::new(open(id)));
    all.push(f);
    f
}

/// Messages per instance: the instance environment is the index into this.
static LOGS: Mutex<Vec<Vec<(fmi3Status, String)>>> = Mutex::new(Vec::new());

unsafe extern "C" fn log_message(
    env: fmi3InstanceEnvironment,
    status: fmi3Status,
    _category: fmi3String,
    message: fmi3String,
) {
    let text = unsafe { CStr::from_ptr(message) }
        .to_string_lossy()
        .into_owned();
    if let Some(log) = LOGS.lock().unwrap().get_mut(env as usize) {
        log.push((status, text));
    }
}

/// An instance with its own log.
pub struct Instance3 {
    pub fmu: &'static Fmu3,
    pub c: fmi3Instance,
    log: usize,
}

// SAFETY: an FMI instance may be used from any one thread at a time
unsafe impl Send for Instance3 {}

impl Instance3 {
    /// `fmi3InstantiateCoSimulation`, as fmpy calls it (no event mode).
    pub fn new(fmu: &'static Fmu3, name: &str) -> Self {
        let log = {
            let mut logs = LOGS.lock().unwrap();
            logs.push(Vec::new());
            logs.len() - 1
        };
        let name = CString::new(name).unwrap();
        let token = CString::new(fmu.md.token.clone()).unwrap();
        let resources = CString::new(format!("{}/resources/", fmu.dir.display())).unwrap();
        let c = unsafe {
            fmu.lib.fmi3InstantiateCoSimulation(
                name.as_ptr(),
                token.as_ptr(),
                resources.as_ptr(),
                false,
                false,
                false,
                false,
                std::ptr::null(),
                0,
                log as fmi3InstanceEnvironment,
                Some(log_message),
                None,
            )
        };
        assert!(!c.is_null(), "{} refused to instantiate", fmu.id);
        Self { fmu, c, log }
    }

    /// How many messages this instance logged with an error status.
    pub fn errors_logged(&self) -> usize {
        LOGS.lock().unwrap()[self.log]
            .iter()
            .filter(|(s, _)| *s == fmi3Status_fmi3Error)
            .count()
    }

    pub fn last_message(&self) -> String {
        LOGS.lock().unwrap()[self.log]
            .last()
            .map(|m| m.1.clone())
            .unwrap_or_default()
    }

    pub fn free(self) {
        unsafe { self.fmu.lib.fmi3FreeInstance(self.c) };
        LOGS.lock().unwrap()[self.log].clear();
    }
}

/// Every `.fmu` in `<dist>/fmi3`.
pub fn all_ids() -> Vec<String> {
    crate::fmu::ids_in(&dist().join("fmi3"))
}
