//! The part of an FMI 2.0 `modelDescription.xml` an importer needs, read the
//! way an importer reads it: with its own types, from the XML in the `.fmu`,
//! knowing nothing of the library that wrote it (FMI 2.0, section 2.2).

use serde::Deserialize;

#[derive(Debug, Clone, Deserialize)]
pub struct ModelDescription {
    #[serde(rename = "@fmiVersion")]
    pub fmi_version: String,
    #[serde(rename = "@modelName")]
    pub model_name: String,
    #[serde(rename = "@guid")]
    pub guid: String,
    #[serde(rename = "CoSimulation")]
    pub co_simulation: CoSimulation,
    #[serde(rename = "TypeDefinitions", default)]
    pub type_definitions: TypeDefinitions,
    #[serde(rename = "LogCategories", default)]
    pub log_categories: LogCategories,
    #[serde(rename = "ModelVariables")]
    pub model_variables: ModelVariables,
    #[serde(rename = "ModelStructure")]
    pub model_structure: ModelStructure,
}

#[derive(Debug, Clone, Deserialize)]
pub struct CoSimulation {
    #[serde(rename = "@modelIdentifier")]
    pub model_identifier: String,
    #[serde(rename = "@canGetAndSetFMUstate", default)]
    pub can_get_and_set_fmu_state: bool,
    #[serde(rename = "@canSerializeFMUstate", default)]
    pub can_serialize_fmu_state: bool,
    #[serde(rename = "@providesDirectionalDerivative", default)]
    pub provides_directional_derivative: bool,
    #[serde(rename = "@canInterpolateInputs", default)]
    pub can_interpolate_inputs: bool,
    #[serde(rename = "@maxOutputDerivativeOrder", default)]
    pub max_output_derivative_order: u32,
    #[serde(rename = "@canRunAsynchronuously", default)]
    pub can_run_asynchronuously: bool,
}

#[derive(Debug, Clone, Default, Deserialize)]
pub struct TypeDefinitions {
    #[serde(rename = "SimpleType", default)]
    pub simple_types: Vec<SimpleType>,
}

#[derive(Debug, Clone, Deserialize)]
pub struct SimpleType {
    #[serde(rename = "@name")]
    pub name: String,
    #[serde(rename = "Enumeration")]
    pub enumeration: Option<EnumerationType>,
}

#[derive(Debug, Clone, Deserialize)]
pub struct EnumerationType {
    #[serde(rename = "Item", default)]
    pub items: Vec<Item>,
}

#[derive(Debug, Clone, Deserialize)]
pub struct Item {
    #[serde(rename = "@name")]
    pub name: String,
    #[serde(rename = "@value")]
    pub value: i32,
}

#[derive(Debug, Clone, Default, Deserialize)]
pub struct LogCategories {
    #[serde(rename = "Category", default)]
    pub categories: Vec<Category>,
}

#[derive(Debug, Clone, Deserialize)]
pub struct Category {
    #[serde(rename = "@name")]
    pub name: String,
}

#[derive(Debug, Clone, Deserialize)]
pub struct ModelVariables {
    #[serde(rename = "ScalarVariable", default)]
    pub variables: Vec<ScalarVariable>,
}

#[derive(Debug, Clone, Deserialize)]
pub struct ScalarVariable {
    #[serde(rename = "@name")]
    pub name: String,
    #[serde(rename = "@valueReference")]
    pub value_reference: u32,
    /// Default "local" (FMI 2.0, 2.2.7).
    #[serde(rename = "@causality", default = "local")]
    pub causality: String,
    /// Default "continuous".
    #[serde(rename = "@variability", default = "continuous")]
    pub variability: String,
    /// Absent means the default of the causality/variability table (2.2.7).
    #[serde(rename = "@initial")]
    pub initial: Option<String>,
    #[serde(rename = "Real")]
    pub real: Option<RealAttributes>,
    #[serde(rename = "Integer")]
    pub integer: Option<IntegerAttributes>,
    #[serde(rename = "Enumeration")]
    pub enumeration: Option<EnumerationAttributes>,
    #[serde(rename = "Boolean")]
    pub boolean: Option<Empty>,
    #[serde(rename = "String")]
    pub string: Option<Empty>,
}

fn local() -> String {
    "local".into()
}

fn continuous() -> String {
    "continuous".into()
}

#[derive(Debug, Clone, Deserialize)]
pub struct Empty {}

#[derive(Debug, Clone, Deserialize)]
pub struct RealAttributes {
    #[serde(rename = "@start")]
    pub start: Option<f64>,
    #[serde(rename = "@min")]
    pub min: Option<f64>,
    #[serde(rename = "@max")]
    pub max: Option<f64>,
    #[serde(rename = "@unit")]
    pub unit: Option<String>,
}

#[derive(Debug, Clone, Deserialize)]
pub struct IntegerAttributes {
    #[serde(rename = "@start")]
    pub start: Option<i32>,
    #[serde(rename = "@min")]
    pub min: Option<i32>,
    #[serde(rename = "@max")]
    pub max: Option<i32>,
}

#[derive(Debug, Clone, Deserialize)]
pub struct EnumerationAttributes {
    #[serde(rename = "@declaredType")]
    pub declared_type: String,
    #[serde(rename = "@start")]
    pub start: Option<i32>,
    #[serde(rename = "@min")]
    pub min: Option<i32>,
    #[serde(rename = "@max")]
    pub max: Option<i32>,
}

#[derive(Debug, Clone, Deserialize)]
pub struct ModelStructure {
    #[serde(rename = "Outputs", default)]
    pub outputs: Unknowns,
    #[serde(rename = "InitialUnknowns", default)]
    pub initial_unknowns: Unknowns,
}

#[derive(Debug, Clone, Default, Deserialize)]
pub struct Unknowns {
    #[serde(rename = "Unknown", default)]
    pub unknowns: Vec<Unknown>,
}

#[derive(Debug, Clone, Deserialize)]
pub struct Unknown {
    /// 1-based index into ModelVariables.
    #[serde(rename = "@index")]
    pub index: usize,
}

/// The base type of a variable, as `fmi2Get/SetXXX` sees it: Enumeration
/// variables are read and written with the Integer functions (2.1.7).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum BaseType {
    Real,
    Integer,
    Boolean,
    String,
}

impl ScalarVariable {
    pub fn base_type(&self) -> BaseType {
        if self.real.is_some() {
            BaseType::Real
        } else if self.integer.is_some() || self.enumeration.is_some() {
            BaseType::Integer
        } else if self.boolean.is_some() {
            BaseType::Boolean
        } else {
            BaseType::String
        }
    }

    /// `initial`, or its default from the table of FMI 2.0 section 2.2.7:
    /// parameters "exact", calculated parameters and outputs "calculated",
    /// inputs and independent variables none.
    pub fn initial(&self) -> Option<&str> {
        if let Some(i) = &self.initial {
            return Some(i);
        }
        match (self.causality.as_str(), self.variability.as_str()) {
            ("input", _) | ("independent", _) => None,
            ("parameter", _) => Some("exact"),
            (_, "constant") => Some("exact"),
            ("calculatedParameter", _) | ("output", _) | ("local", _) => Some("calculated"),
            _ => None,
        }
    }
}

impl ModelDescription {
    pub fn parse(xml: &str) -> Result<Self, String> {
        let md: Self =
            quick_xml::de::from_str(xml).map_err(|e| format!("modelDescription.xml: {e}"))?;
        if md.fmi_version != "2.0" {
            return Err(format!("fmiVersion {} is not 2.0", md.fmi_version));
        }
        Ok(md)
    }

    pub fn variables(&self) -> &[ScalarVariable] {
        &self.model_variables.variables
    }

    /// The variable with value reference `vr` of the given base type (the
    /// standard lets value references repeat across types, and alias).
    pub fn by_vr(&self, vr: u32, ty: BaseType) -> Option<&ScalarVariable> {
        self.variables()
            .iter()
            .find(|v| v.value_reference == vr && v.base_type() == ty)
    }

    pub fn by_name(&self, name: &str) -> Option<&ScalarVariable> {
        self.variables().iter().find(|v| v.name == name)
    }

    /// The value reference of `name`; panics naming the model if there is none.
    pub fn vr(&self, name: &str) -> u32 {
        self.by_name(name)
            .unwrap_or_else(|| {
                panic!(
                    "{} has no variable {name}",
                    self.co_simulation.model_identifier
                )
            })
            .value_reference
    }

    /// The value references of `name` (N = 1) or `name[1]`..`name[n]`.
    pub fn vrs(&self, name: &str) -> Vec<u32> {
        match self.by_name(name) {
            Some(v) => vec![v.value_reference],
            None => (1..)
                .map_while(|i| self.by_name(&format!("{name}[{i}]")))
                .map(|v| v.value_reference)
                .collect(),
        }
    }

    /// The items of an Enumeration variable's declared type.
    pub fn items(&self, v: &ScalarVariable) -> Vec<&Item> {
        let Some(e) = &v.enumeration else {
            return Vec::new();
        };
        self.type_definitions
            .simple_types
            .iter()
            .find(|t| t.name == e.declared_type)
            .and_then(|t| t.enumeration.as_ref())
            .map(|t| t.items.iter().collect())
            .unwrap_or_default()
    }

    /// The code of item `item` of enumeration variable `variable`, as the XML
    /// declares it (an importer never assumes the codes).
    pub fn code(&self, variable: &str, item: &str) -> i32 {
        let v = self
            .by_name(variable)
            .unwrap_or_else(|| panic!("no variable {variable}"));
        self.items(v)
            .iter()
            .find(|i| i.name == item)
            .unwrap_or_else(|| panic!("{variable} has no item {item}"))
            .value
    }

    /// The variables listed under `<InitialUnknowns>` or with causality output:
    /// what may be read in Initialization Mode (table footnote 2).
    pub fn readable_in_initialization(&self, v: &ScalarVariable) -> bool {
        v.causality == "output"
            || self
                .model_structure
                .initial_unknowns
                .unknowns
                .iter()
                .any(|u| {
                    self.variables()
                        .get(u.index - 1)
                        .is_some_and(|w| w.name == v.name)
                })
    }
}
