//! The FMI 3.0 modelDescription.xml of a [`Table`]: the same variables as
//! FMI 2.0's, grouped into arrays (a table [`Group`](crate::Group) is one
//! `<Float64>` with `<Dimension>`s), Enumerations read as Int64, and the
//! independent variable `time` (value reference 0) that FMI 3.0 requires.

use super::{
    categories, default_experiment, enumeration_items, num, render, unit_definitions, unit_type,
    used_units, uuid_of, DefaultExperiment, Item, LogCategories, UnitDefinitions,
};
use crate::table::{Causality, Group, Kind, Table, VarSpec, TIME_REFERENCE};
use serde::Serialize;

#[derive(Serialize)]
struct ModelDescription {
    #[serde(rename = "@fmiVersion")]
    fmi_version: &'static str,
    #[serde(rename = "@modelName")]
    model_name: String,
    #[serde(rename = "@instantiationToken")]
    token: String,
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
    /// As in FMI 2.0: the commit time, never the build's; not in the token.
    #[serde(
        rename = "@generationDateAndTime",
        skip_serializing_if = "Option::is_none"
    )]
    generated: Option<String>,
    #[serde(rename = "@variableNamingConvention")]
    naming: &'static str,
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

/// The capabilities: what is false here, the ABI refuses with `fmi3Error`.
#[derive(Serialize)]
struct CoSimulation {
    #[serde(rename = "@modelIdentifier")]
    model_identifier: String,
    #[serde(rename = "@needsExecutionTool")]
    needs_execution_tool: bool,
    #[serde(rename = "@canBeInstantiatedOnlyOncePerProcess")]
    only_once: bool,
    #[serde(rename = "@canGetAndSetFMUState")]
    get_set_state: bool,
    #[serde(rename = "@canSerializeFMUState")]
    serialize_state: bool,
    #[serde(rename = "@providesDirectionalDerivatives")]
    directional_derivatives: bool,
    #[serde(rename = "@providesAdjointDerivatives")]
    adjoint_derivatives: bool,
    #[serde(rename = "@providesPerElementDependencies")]
    per_element_dependencies: bool,
    #[serde(rename = "@canHandleVariableCommunicationStepSize")]
    variable_step: bool,
    #[serde(rename = "@maxOutputDerivativeOrder")]
    max_output_derivative_order: u32,
    #[serde(rename = "@providesIntermediateUpdate")]
    intermediate_update: bool,
    #[serde(rename = "@mightReturnEarlyFromDoStep")]
    early_return: bool,
    #[serde(rename = "@canReturnEarlyAfterIntermediateUpdate")]
    early_return_after_update: bool,
    #[serde(rename = "@hasEventMode")]
    event_mode: bool,
    #[serde(rename = "@providesEvaluateDiscreteStates")]
    evaluate_discrete_states: bool,
}

#[derive(Serialize)]
struct TypeDefinitions {
    #[serde(rename = "Float64Type")]
    floats: Vec<Float64Type>,
    #[serde(rename = "EnumerationType")]
    types: Vec<EnumerationType>,
}

/// A unit's type: variables with that unit declare it as their type.
#[derive(Serialize)]
struct Float64Type {
    #[serde(rename = "@name")]
    name: &'static str,
    #[serde(rename = "@unit")]
    unit: &'static str,
}

#[derive(Serialize)]
struct EnumerationType {
    #[serde(rename = "@name")]
    name: &'static str,
    #[serde(rename = "@description")]
    description: &'static str,
    #[serde(rename = "Item")]
    items: Vec<Item>,
}

#[derive(Serialize)]
struct ModelVariables {
    #[serde(rename = "$value")]
    variables: Vec<Variable>,
}

/// One variable's attributes; which element it is, [`Variable`] says.
#[derive(Serialize)]
struct Attributes {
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
    #[serde(rename = "@declaredType", skip_serializing_if = "Option::is_none")]
    declared_type: Option<&'static str>,
    #[serde(rename = "@min", skip_serializing_if = "Option::is_none")]
    min: Option<String>,
    #[serde(rename = "@max", skip_serializing_if = "Option::is_none")]
    max: Option<String>,
    #[serde(rename = "@start", skip_serializing_if = "Option::is_none")]
    start: Option<String>,
    #[serde(rename = "Dimension")]
    dimensions: Vec<Dimension>,
}

#[derive(Serialize)]
enum Variable {
    Float64(Attributes),
    Int32(Attributes),
    Enumeration(Attributes),
}

#[derive(Serialize)]
struct Dimension {
    #[serde(rename = "@start")]
    start: usize,
}

#[derive(Serialize)]
struct ModelStructure {
    #[serde(rename = "Output")]
    outputs: Vec<Unknown>,
    #[serde(rename = "InitialUnknown")]
    initial_unknowns: Vec<Unknown>,
}

#[derive(Serialize)]
struct Unknown {
    #[serde(rename = "@valueReference")]
    value_reference: u32,
    #[serde(rename = "@dependencies")]
    dependencies: String,
}

/// The one spec every element of `g` shares; panics (a bug in a model's
/// table, caught by the XML tests) if the elements differ in anything but
/// name, description and start value.
fn shared_spec<'t>(t: &'t Table, g: &Group) -> &'t VarSpec {
    let first = &t.variables[g.first as usize];
    for vr in g.scalars() {
        let v = &t.variables[vr as usize];
        let same_kind = match (&v.kind, &first.kind) {
            (
                Kind::Real {
                    unit,
                    min,
                    max,
                    allow_infinite,
                    ..
                },
                Kind::Real {
                    unit: u0,
                    min: lo0,
                    max: hi0,
                    allow_infinite: i0,
                    ..
                },
            ) => (unit, min, max, allow_infinite) == (u0, lo0, hi0, i0),
            (Kind::Integer { min, max, .. }, Kind::Integer { min: a, max: b, .. }) => {
                (min, max) == (a, b)
            }
            (Kind::Enumeration { type_index, .. }, Kind::Enumeration { type_index: k, .. }) => {
                type_index == k
            }
            _ => false,
        };
        assert!(
            same_kind
                && v.causality == first.causality
                && v.variability == first.variability
                && v.bounds() == first.bounds(),
            "{}: the elements of array {} differ in type, causality, variability, unit or bounds",
            t.model_identifier,
            g.name
        );
    }
    first
}

/// The start attribute of a group: its elements' starts, row-major.
fn starts(t: &Table, g: &Group, one: impl Fn(&Kind) -> String) -> String {
    g.scalars()
        .map(|vr| one(&t.variables[vr as usize].kind))
        .collect::<Vec<_>>()
        .join(" ")
}

fn variable(t: &Table, k: usize, g: &Group) -> Variable {
    let v = shared_spec(t, g);
    let (causality, initial) = match v.causality {
        Causality::Parameter => ("parameter", Some("exact")),
        Causality::Input => ("input", None),
        Causality::Output => ("output", None),
    };
    let has_start = v.causality != Causality::Output;
    let start = |one: &dyn Fn(&Kind) -> String| has_start.then(|| starts(t, g, one));
    let mut a = Attributes {
        name: g.name.clone(),
        value_reference: Table::group_reference(k),
        description: g.description.clone(),
        causality,
        variability: v.variability.name(),
        initial,
        declared_type: None,
        min: None,
        max: None,
        start: None,
        dimensions: g.shape.iter().map(|&start| Dimension { start }).collect(),
    };
    match &v.kind {
        Kind::Real { unit, .. } => {
            let bounds = v.bounds();
            // the unit comes with the type (FMI 3.0 allows it on the variable
            // too, but rust-fmi's fmi-sim 0.7 refuses that attribute)
            a.declared_type = unit.map(unit_type);
            a.min = bounds.map(|b| num(b.0));
            a.max = bounds.map(|b| b.1).filter(|m| m.is_finite()).map(num);
            a.start = start(&|k| match k {
                Kind::Real { start, .. } => num(*start),
                _ => unreachable!("shared_spec checked the kind"),
            });
            Variable::Float64(a)
        }
        Kind::Integer { min, max, .. } => {
            a.min = min.map(|m| m.to_string());
            a.max = max.map(|m| m.to_string());
            a.start = start(&|k| match k {
                Kind::Integer { start, .. } => start.to_string(),
                _ => unreachable!("shared_spec checked the kind"),
            });
            Variable::Int32(a)
        }
        Kind::Enumeration { type_index, .. } => {
            a.declared_type = Some(t.enums[*type_index].name);
            a.start = start(&|k| match k {
                Kind::Enumeration { start, .. } => start.to_string(),
                _ => unreachable!("shared_spec checked the kind"),
            });
            Variable::Enumeration(a)
        }
    }
}

/// The FMI 3.0 value references of the groups holding `scalars`, each once,
/// in increasing order, space-separated.
fn references(t: &Table, scalars: impl IntoIterator<Item = u32>) -> String {
    let mut refs: Vec<u32> = scalars
        .into_iter()
        .map(|vr| Table::group_reference(t.group_of(vr).expect("every scalar is in a group")))
        .collect();
    refs.sort_unstable();
    refs.dedup();
    refs.iter()
        .map(u32::to_string)
        .collect::<Vec<_>>()
        .join(" ")
}

fn document(t: &Table, token: &str) -> ModelDescription {
    let time = Variable::Float64(Attributes {
        name: "time".into(),
        value_reference: TIME_REFERENCE,
        description: "Simulation time".into(),
        causality: "independent",
        variability: "continuous",
        initial: None,
        declared_type: Some(unit_type("s")),
        min: None,
        max: None,
        start: None,
        dimensions: Vec::new(),
    });
    let variables = std::iter::once(time)
        .chain(t.groups.iter().enumerate().map(|(k, g)| variable(t, k, g)))
        .collect();
    let parameters: Vec<u32> = (0..t.variables.len() as u32)
        .filter(|&vr| t.variables[vr as usize].causality == Causality::Parameter)
        .collect();
    let output_groups: Vec<(usize, &Group)> = t
        .groups
        .iter()
        .enumerate()
        .filter(|(_, g)| t.variables[g.first as usize].causality == Causality::Output)
        .collect();
    // an array output depends on what any of its elements depends on
    let direct = |g: &Group| -> Vec<u32> {
        g.scalars()
            .flat_map(|vr| t.variables[vr as usize].depends_on.iter().copied())
            .collect()
    };
    let outputs = output_groups
        .iter()
        .map(|&(k, g)| Unknown {
            value_reference: Table::group_reference(k),
            dependencies: references(t, direct(g)),
        })
        .collect();
    // in initialization an output depends on its direct inputs and on every parameter
    let initial_unknowns = output_groups
        .iter()
        .map(|&(k, g)| Unknown {
            value_reference: Table::group_reference(k),
            dependencies: references(t, direct(g).into_iter().chain(parameters.iter().copied())),
        })
        .collect();
    let floats: Vec<Float64Type> = used_units(t, true)
        .into_iter()
        .map(|unit| Float64Type {
            name: unit_type(unit),
            unit,
        })
        .collect();
    let types = Some(TypeDefinitions {
        floats,
        types: t
            .enums
            .iter()
            .map(|e| EnumerationType {
                name: e.name,
                description: e.description,
                items: enumeration_items(e),
            })
            .collect(),
    });
    ModelDescription {
        fmi_version: "3.0",
        model_name: t.model_name.clone(),
        token: token.into(),
        description: t.description.clone(),
        author: t.product.authors,
        version: t.product.version,
        copyright: t.product.copyright(),
        license: t.product.license,
        generation_tool: t.product.generation_tool(),
        generated: None,
        naming: "structured",
        co_simulation: CoSimulation {
            model_identifier: t.model_identifier.clone(),
            needs_execution_tool: false,
            only_once: false,
            get_set_state: true,
            serialize_state: true,
            directional_derivatives: false,
            adjoint_derivatives: false,
            per_element_dependencies: false,
            variable_step: true,
            max_output_derivative_order: 0,
            intermediate_update: false,
            early_return: false,
            early_return_after_update: false,
            event_mode: false,
            evaluate_discrete_states: false,
        },
        units: unit_definitions(t, true),
        types,
        log_categories: categories("fmi3"),
        default_experiment: default_experiment(t),
        variables: ModelVariables { variables },
        structure: ModelStructure {
            outputs,
            initial_unknowns,
        },
    }
}

/// The instantiation token: a name-based UUID of the whole FMI 3.0
/// description written with an empty token (so any interface change moves
/// it, as the FMI 2.0 GUID does for its XML).
pub fn instantiation_token(t: &Table) -> String {
    uuid_of(&render(&document(t, "")))
}

/// The FMI 3.0 modelDescription.xml of `t` (committed form: no generation time).
pub fn model_description(t: &Table) -> String {
    model_description_generated_at(t, None)
}

/// As [`model_description`], with `generationDateAndTime` when given.
pub fn model_description_generated_at(t: &Table, generated: Option<&str>) -> String {
    let mut md = document(t, &instantiation_token(t));
    md.generated = generated.map(String::from);
    render(&md)
}
