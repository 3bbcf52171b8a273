//! modelDescription.xml from a [`Table`], written with serde + quick-xml.
//!
//! `fmi-schema` 0.8 was tried first: its FMI 2.0 `Real` element has no
//! `unit`/`min`/`max` and its `Enumeration` element no `declaredType`/`start`,
//! both needed here, so these few serde structs mirror the FMI 2.0 schema.

use super::table::{Causality, Kind, Table, Variability};
use serde::Serialize;

/// Units used by the tables, as SI base-unit exponents (kg, m, s).
const UNITS: &[(&str, i32, i32, i32)] = &[
    ("m", 0, 1, 0),
    ("m/s", 0, 1, -1),
    ("m/s2", 0, 1, -2),
    ("kg", 1, 0, 0),
    ("N", 1, 1, -2),
    ("N.s/m", 1, 0, -1),
    ("N/m", 1, 0, -2),
    ("J", 1, 2, -2),
    ("W", 1, 2, -3),
    ("s", 0, 0, 1),
    ("Hz", 0, 0, -1),
    ("rad/s", 0, 0, -1),
];

fn num(v: f64) -> String {
    if v == f64::INFINITY {
        "INF".into()
    } else if v == f64::NEG_INFINITY {
        "-INF".into()
    } else {
        format!("{v:?}") // shortest round-trip form
    }
}

#[derive(Serialize)]
struct ModelDescription {
    #[serde(rename = "@fmiVersion")]
    fmi_version: &'static str,
    #[serde(rename = "@modelName")]
    model_name: String,
    #[serde(rename = "@guid")]
    guid: String,
    #[serde(rename = "@description")]
    description: String,
    #[serde(rename = "@author")]
    author: &'static str,
    #[serde(rename = "@version")]
    version: &'static str,
    #[serde(rename = "@copyright")]
    copyright: String,
    #[serde(rename = "@license")]
    license: &'static str,
    #[serde(rename = "@generationTool")]
    generation_tool: String,
    /// When the sources were committed (never the build's wall clock, so that
    /// two builds of one commit are byte-identical); not part of the GUID.
    #[serde(
        rename = "@generationDateAndTime",
        skip_serializing_if = "Option::is_none"
    )]
    generated: Option<String>,
    #[serde(rename = "@variableNamingConvention")]
    naming: &'static str,
    #[serde(rename = "@numberOfEventIndicators")]
    event_indicators: u32,
    #[serde(rename = "CoSimulation")]
    co_simulation: CoSimulation,
    #[serde(rename = "UnitDefinitions", skip_serializing_if = "Option::is_none")]
    units: Option<UnitDefinitions>,
    #[serde(rename = "TypeDefinitions", skip_serializing_if = "Option::is_none")]
    types: Option<TypeDefinitions>,
    #[serde(rename = "LogCategories")]
    log_categories: LogCategories,
    #[serde(rename = "DefaultExperiment")]
    default_experiment: DefaultExperiment,
    #[serde(rename = "ModelVariables")]
    variables: ModelVariables,
    #[serde(rename = "ModelStructure")]
    structure: ModelStructure,
}

#[derive(Serialize)]
struct CoSimulation {
    #[serde(rename = "@modelIdentifier")]
    model_identifier: String,
    #[serde(rename = "@needsExecutionTool")]
    needs_execution_tool: bool,
    #[serde(rename = "@canHandleVariableCommunicationStepSize")]
    variable_step: bool,
    #[serde(rename = "@canInterpolateInputs")]
    interpolate: bool,
    #[serde(rename = "@maxOutputDerivativeOrder")]
    max_output_derivative_order: u32,
    #[serde(rename = "@canRunAsynchronuously")]
    asynchronous: bool,
    #[serde(rename = "@canBeInstantiatedOnlyOncePerProcess")]
    only_once: bool,
    #[serde(rename = "@canNotUseMemoryManagementFunctions")]
    no_memory_functions: bool,
    #[serde(rename = "@canGetAndSetFMUstate")]
    get_set_state: bool,
    #[serde(rename = "@canSerializeFMUstate")]
    serialize_state: bool,
    #[serde(rename = "@providesDirectionalDerivative")]
    directional_derivative: bool,
}

#[derive(Serialize)]
struct UnitDefinitions {
    #[serde(rename = "Unit")]
    units: Vec<Unit>,
}

#[derive(Serialize)]
struct Unit {
    #[serde(rename = "@name")]
    name: &'static str,
    #[serde(rename = "BaseUnit")]
    base: BaseUnit,
}

#[derive(Serialize)]
struct BaseUnit {
    #[serde(rename = "@kg", skip_serializing_if = "is_zero")]
    kg: i32,
    #[serde(rename = "@m", skip_serializing_if = "is_zero")]
    m: i32,
    #[serde(rename = "@s", skip_serializing_if = "is_zero")]
    s: i32,
}

fn is_zero(v: &i32) -> bool {
    *v == 0
}

#[derive(Serialize)]
struct TypeDefinitions {
    #[serde(rename = "SimpleType")]
    types: Vec<SimpleType>,
}

#[derive(Serialize)]
struct SimpleType {
    #[serde(rename = "@name")]
    name: &'static str,
    #[serde(rename = "@description")]
    description: &'static str,
    #[serde(rename = "Enumeration")]
    enumeration: EnumerationType,
}

#[derive(Serialize)]
struct EnumerationType {
    #[serde(rename = "Item")]
    items: Vec<Item>,
}

#[derive(Serialize)]
struct Item {
    #[serde(rename = "@name")]
    name: &'static str,
    #[serde(rename = "@value")]
    value: i32,
    #[serde(rename = "@description")]
    description: &'static str,
}

#[derive(Serialize)]
struct LogCategories {
    #[serde(rename = "Category")]
    categories: Vec<Category>,
}

#[derive(Serialize)]
struct Category {
    #[serde(rename = "@name")]
    name: &'static str,
    #[serde(rename = "@description")]
    description: &'static str,
}

#[derive(Serialize)]
struct DefaultExperiment {
    #[serde(rename = "@startTime")]
    start: String,
    #[serde(rename = "@stopTime")]
    stop: String,
    #[serde(rename = "@stepSize")]
    step: String,
}

#[derive(Serialize)]
struct ModelVariables {
    #[serde(rename = "ScalarVariable")]
    variables: Vec<ScalarVariable>,
}

#[derive(Serialize)]
struct ScalarVariable {
    #[serde(rename = "@name")]
    name: String,
    #[serde(rename = "@valueReference")]
    value_reference: u32,
    #[serde(rename = "@description")]
    description: String,
    #[serde(rename = "@causality")]
    causality: &'static str,
    #[serde(rename = "@variability")]
    variability: &'static str,
    #[serde(rename = "@initial", skip_serializing_if = "Option::is_none")]
    initial: Option<&'static str>,
    #[serde(rename = "Real", skip_serializing_if = "Option::is_none")]
    real: Option<RealElement>,
    #[serde(rename = "Integer", skip_serializing_if = "Option::is_none")]
    integer: Option<IntegerElement>,
    #[serde(rename = "Enumeration", skip_serializing_if = "Option::is_none")]
    enumeration: Option<EnumerationElement>,
}

#[derive(Serialize)]
struct RealElement {
    #[serde(rename = "@unit", skip_serializing_if = "Option::is_none")]
    unit: Option<&'static str>,
    #[serde(rename = "@min", skip_serializing_if = "Option::is_none")]
    min: Option<String>,
    #[serde(rename = "@max", skip_serializing_if = "Option::is_none")]
    max: Option<String>,
    #[serde(rename = "@start", skip_serializing_if = "Option::is_none")]
    start: Option<String>,
}

#[derive(Serialize)]
struct IntegerElement {
    #[serde(rename = "@min", skip_serializing_if = "Option::is_none")]
    min: Option<i32>,
    #[serde(rename = "@max", skip_serializing_if = "Option::is_none")]
    max: Option<i32>,
    #[serde(rename = "@start", skip_serializing_if = "Option::is_none")]
    start: Option<i32>,
}

#[derive(Serialize)]
struct EnumerationElement {
    #[serde(rename = "@declaredType")]
    declared_type: &'static str,
    #[serde(rename = "@start")]
    start: i32,
}

#[derive(Serialize)]
struct ModelStructure {
    #[serde(rename = "Outputs")]
    outputs: Unknowns,
    #[serde(rename = "InitialUnknowns")]
    initial_unknowns: Unknowns,
}

#[derive(Serialize)]
struct Unknowns {
    #[serde(rename = "Unknown")]
    unknowns: Vec<Unknown>,
}

#[derive(Serialize)]
struct Unknown {
    #[serde(rename = "@index")]
    index: u32,
    #[serde(rename = "@dependencies", skip_serializing_if = "Option::is_none")]
    dependencies: Option<String>,
}

/// Log categories every model declares; `fmi2SetDebugLogging` accepts exactly these.
pub const LOG_CATEGORIES: &[(&str, &str)] = &[
    (
        "logStatusError",
        "Calls that return fmi2Error or fmi2Fatal, and why",
    ),
    (
        "logStatusWarning",
        "Calls that return fmi2Warning or fmi2Discard, and why",
    ),
    (
        "logEvents",
        "Lifecycle: instantiation, initialization, reset, state save and restore",
    ),
];

fn document(t: &Table, guid: &str) -> ModelDescription {
    let used: std::collections::BTreeSet<&str> = t
        .variables
        .iter()
        .filter_map(|v| match v.kind {
            Kind::Real { unit, .. } => unit,
            _ => None,
        })
        .collect();
    let units: Vec<Unit> = UNITS
        .iter()
        .filter(|(n, ..)| used.contains(n))
        .map(|&(name, kg, m, s)| Unit {
            name,
            base: BaseUnit { kg, m, s },
        })
        .collect();
    // an empty UnitDefinitions element is not valid FMI 2.0
    let units = (!units.is_empty()).then_some(UnitDefinitions { units });
    let variables = t
        .variables
        .iter()
        .enumerate()
        .map(|(vr, v)| {
            let (causality, initial) = match v.causality {
                Causality::Parameter => ("parameter", Some("exact")),
                Causality::Input => ("input", None),
                Causality::Output => ("output", None),
            };
            let variability = match v.variability {
                Variability::Fixed => "fixed",
                Variability::Tunable => "tunable",
                Variability::Discrete => "discrete",
                Variability::Continuous => "continuous",
            };
            let (mut real, mut integer, mut enumeration) = (None, None, None);
            let has_start = v.causality != Causality::Output;
            match &v.kind {
                Kind::Real { unit, start, .. } => {
                    let bounds = v.bounds();
                    real = Some(RealElement {
                        unit: *unit,
                        min: bounds.map(|b| num(b.0)),
                        max: bounds.map(|b| b.1).filter(|m| m.is_finite()).map(num),
                        start: has_start.then(|| num(*start)),
                    })
                }
                Kind::Integer { start, min, max } => {
                    integer = Some(IntegerElement {
                        min: *min,
                        max: *max,
                        start: has_start.then_some(*start),
                    })
                }
                Kind::Enumeration { type_index, start } => {
                    enumeration = Some(EnumerationElement {
                        declared_type: t.enums[*type_index].name,
                        start: *start,
                    })
                }
            }
            ScalarVariable {
                name: v.name.clone(),
                value_reference: vr as u32,
                description: v.description.clone(),
                causality,
                variability,
                initial,
                real,
                integer,
                enumeration,
            }
        })
        .collect();
    let index = |vr: u32| vr + 1; // ModelVariables order is value-reference order
    let outputs: Vec<Unknown> = t
        .variables
        .iter()
        .enumerate()
        .filter(|(_, v)| v.causality == Causality::Output)
        .map(|(vr, v)| Unknown {
            index: index(vr as u32),
            dependencies: Some(
                v.depends_on
                    .iter()
                    .map(|d| index(*d).to_string())
                    .collect::<Vec<_>>()
                    .join(" "),
            ),
        })
        .collect();
    // in initialization an output depends on its direct inputs and on every parameter
    let parameters: Vec<u32> = (0..t.variables.len() as u32)
        .filter(|&vr| t.variables[vr as usize].causality == Causality::Parameter)
        .collect();
    let initial_unknowns = t
        .variables
        .iter()
        .enumerate()
        .filter(|(_, v)| v.causality == Causality::Output)
        .map(|(vr, v)| {
            let mut deps: Vec<u32> = v.depends_on.iter().chain(&parameters).copied().collect();
            deps.sort_unstable();
            deps.dedup();
            Unknown {
                index: index(vr as u32),
                dependencies: Some(
                    deps.iter()
                        .map(|d| index(*d).to_string())
                        .collect::<Vec<_>>()
                        .join(" "),
                ),
            }
        })
        .collect();
    let types = (!t.enums.is_empty()).then(|| TypeDefinitions {
        types: t
            .enums
            .iter()
            .map(|e| SimpleType {
                name: e.name,
                description: e.description,
                enumeration: EnumerationType {
                    items: e
                        .items
                        .iter()
                        .enumerate()
                        .map(|(i, (name, description))| Item {
                            name,
                            value: i as i32 + 1,
                            description,
                        })
                        .collect(),
                },
            })
            .collect(),
    });
    let (start, stop, step) = t.default_experiment;
    ModelDescription {
        fmi_version: "2.0",
        model_name: t.model_name.clone(),
        guid: guid.into(),
        description: t.description.clone(),
        author: env!("CARGO_PKG_AUTHORS"),
        version: env!("CARGO_PKG_VERSION"),
        copyright: format!("Copyright (c) 2026 {}", env!("CARGO_PKG_AUTHORS")),
        license: env!("CARGO_PKG_LICENSE"),
        generation_tool: format!("tank-impedance {}", env!("CARGO_PKG_VERSION")),
        generated: None,
        naming: "structured",
        event_indicators: 0,
        co_simulation: CoSimulation {
            model_identifier: t.model_identifier.clone(),
            needs_execution_tool: false,
            variable_step: true,
            interpolate: false,
            max_output_derivative_order: 0,
            asynchronous: false,
            only_once: false,
            no_memory_functions: true,
            get_set_state: true,
            serialize_state: true,
            directional_derivative: false,
        },
        units,
        types,
        log_categories: LogCategories {
            categories: LOG_CATEGORIES
                .iter()
                .map(|&(name, description)| Category { name, description })
                .collect(),
        },
        default_experiment: DefaultExperiment {
            start: num(start),
            stop: num(stop),
            step: num(step),
        },
        variables: ModelVariables { variables },
        structure: ModelStructure {
            outputs: Unknowns { unknowns: outputs },
            initial_unknowns: Unknowns {
                unknowns: initial_unknowns,
            },
        },
    }
}

fn render(md: &ModelDescription) -> String {
    let mut body = String::new();
    let mut ser = quick_xml::se::Serializer::with_root(&mut body, Some("fmiModelDescription"))
        .expect("a valid root name");
    ser.indent(' ', 2);
    md.serialize(ser).expect("the model description serializes");
    format!("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n{body}\n")
}

/// The GUID: a name-based UUID (v5) of the whole description written with an
/// empty GUID, so that any change to the interface changes it.
pub fn guid(t: &Table) -> String {
    let text = render(&document(t, ""));
    let namespace = uuid::Uuid::from_u128(0x6b1f_3c2e_9a4d_4e8b_b0a7_2f5c_8d91_e3a6);
    format!("{{{}}}", uuid::Uuid::new_v5(&namespace, text.as_bytes()))
}

/// The complete modelDescription.xml of `t`, with its GUID (the committed
/// form, without a generation time).
pub fn model_description(t: &Table) -> String {
    model_description_generated_at(t, None)
}

/// As [`model_description`], with `generationDateAndTime` (an xs:dateTime such
/// as `2026-12-14T06:20:05Z`) when given. The GUID does not depend on it.
pub fn model_description_generated_at(t: &Table, generated: Option<&str>) -> String {
    let mut md = document(t, &guid(t));
    md.generated = generated.map(String::from);
    render(&md)
}
