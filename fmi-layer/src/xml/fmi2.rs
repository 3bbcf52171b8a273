//! The FMI 2.0 modelDescription.xml of a [`Table`], written with serde +
//! quick-xml.
//!
//! `fmi-schema` 0.8 was tried first: its FMI 2.0 `Real` element has no
//! `unit`/`min`/`max` and its `Enumeration` element no `declaredType`/`start`,
//! both needed here, so these few serde structs mirror the FMI 2.0 schema.

use super::{
    categories, default_experiment, enumeration_items, num, render, unit_definitions, uuid_of,
    DefaultExperiment, Item, LogCategories, UnitDefinitions,
};
use crate::table::{Causality, Kind, Table};
use serde::Serialize;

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

fn document(t: &Table, guid: &str) -> ModelDescription {
    let units = unit_definitions(t, false);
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
            let variability = v.variability.name();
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
                    items: enumeration_items(e),
                },
            })
            .collect(),
    });
    ModelDescription {
        fmi_version: "2.0",
        model_name: t.model_name.clone(),
        guid: guid.into(),
        description: t.description.clone(),
        author: t.product.authors,
        version: t.product.version,
        copyright: t.product.copyright(),
        license: t.product.license,
        generation_tool: t.product.generation_tool(),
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
        log_categories: categories("fmi2"),
        default_experiment: default_experiment(t),
        variables: ModelVariables { variables },
        structure: ModelStructure {
            outputs: Unknowns { unknowns: outputs },
            initial_unknowns: Unknowns {
                unknowns: initial_unknowns,
            },
        },
    }
}

/// The GUID: a name-based UUID (v5) of the whole description written with an
/// empty GUID, so that any change to the interface changes it.
pub fn guid(t: &Table) -> String {
    uuid_of(&render(&document(t, "")))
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
