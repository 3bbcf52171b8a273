//! The SSP 1.0 packages: `dist/PaperExperiment.ssp`, the paper's experiment
//! as a system of the three FMI 2.0 FMUs, from the same [`Experiment`] the
//! study client runs, and `dist/PandaJointExperiment.ssp`,
//! `dist/PandaCartesianExperiment.ssp`, the Panda's (docs/panda.md), from
//! the experiments the native runner runs. `SystemStructure.ssd` holds the components (with typed, united
//! connectors), the wiring, the units and a default experiment (with OSP's
//! fixed-step annotation, so libcosim needs no step size);
//! `resources/<preset>.ssv` holds one parameter set per preset, with
//! parameter names `<component>.<variable>` as a system-level binding has
//! them. The SSD binds `step.ssv` (what the FMUs start at anyway).
//!
//! Choices are set through their Integer `_code` twins: libcosim drops FMI
//! 2.0 Enumerations, and its SSV reader has no `ssv:Enumeration`.

use fmi_layer::{Causality, Kind, Table};
use serde::Serialize;
use std::io::Write;
use std::path::{Path, PathBuf};
pub use tank_impedance_fmus::experiment::packages::{packages, Package};
use tank_impedance_fmus::experiment::{Connection, Experiment, Value, CONTROLLER, PLANT};
use tank_impedance_fmus::FACTORIES;
use zip::write::SimpleFileOptions;

const NS_SSD: &str = "http://ssp-standard.org/SSP1/SystemStructureDescription";
const NS_SSC: &str = "http://ssp-standard.org/SSP1/SystemStructureCommon";
const NS_SSV: &str = "http://ssp-standard.org/SSP1/SystemStructureParameterValues";
const NS_OSP: &str = "http://opensimulationplatform.com/SSP/OSPAnnotations";
/// OMSimulator's namespace, as its own SSP files declare it.
const NS_OMS: &str =
    "https://raw.githubusercontent.com/OpenModelica/OMSimulator/master/schema/oms.xsd";

/// Outputs that are not wired but worth recording: what the paper plots,
/// and the arm's energy books (each where the component has it).
const MONITORED: &[(&str, &str)] = &[
    (CONTROLLER, "e"),
    (CONTROLLER, "T"),
    (CONTROLLER, "valve"),
    (CONTROLLER, "passivity_margin"),
    (CONTROLLER, "model_error_energy"),
    (CONTROLLER, "reference_energy"),
    (PLANT, "a"),
    (PLANT, "energy_residual"),
];

fn table(identifier: &str) -> Table {
    FACTORIES
        .iter()
        .map(|f| (f.table)())
        .find(|t| t.model_identifier == identifier)
        .unwrap_or_else(|| panic!("{identifier} is one of the FMUs"))
}

fn number(x: f64) -> String {
    // shortest round-trip decimal: the parameter set is exact
    format!("{x}")
}

#[derive(Serialize)]
struct Ssd {
    #[serde(rename = "@xmlns:ssd")]
    ns_ssd: &'static str,
    #[serde(rename = "@xmlns:ssc")]
    ns_ssc: &'static str,
    #[serde(rename = "@xmlns:ssv")]
    ns_ssv: &'static str,
    #[serde(rename = "@xmlns:osp")]
    ns_osp: &'static str,
    #[serde(rename = "@xmlns:oms")]
    ns_oms: &'static str,
    #[serde(rename = "@name")]
    name: &'static str,
    #[serde(rename = "@version")]
    version: &'static str,
    #[serde(rename = "@generationTool")]
    tool: String,
    #[serde(rename = "ssd:System")]
    system: System,
    #[serde(rename = "ssd:Units")]
    units: Units,
    #[serde(rename = "ssd:DefaultExperiment")]
    experiment: DefaultExperiment,
}

#[derive(Serialize)]
struct System {
    #[serde(rename = "@name")]
    name: &'static str,
    #[serde(rename = "@description")]
    description: &'static str,
    #[serde(rename = "ssd:ParameterBindings")]
    bindings: Bindings,
    #[serde(rename = "ssd:Elements")]
    elements: Elements,
    #[serde(rename = "ssd:Connections")]
    connections: Connections,
    #[serde(rename = "ssd:Annotations")]
    annotations: SystemAnnotations,
}

/// OMSimulator decides a system's type only from its own annotation, which
/// SSP 1.0 does not require: without it its command line aborts
/// (`[NewSystem] internal error`). A fixed-step master ("oms-ma") at the
/// experiment's step, as OMSimulator writes it.
#[derive(Serialize)]
struct SystemAnnotations {
    #[serde(rename = "ssc:Annotation")]
    annotation: OmsAnnotation,
}

#[derive(Serialize)]
struct OmsAnnotation {
    #[serde(rename = "@type")]
    kind: &'static str,
    #[serde(rename = "oms:Annotations")]
    annotations: OmsAnnotations,
}

#[derive(Serialize)]
struct OmsAnnotations {
    #[serde(rename = "oms:SimulationInformation")]
    information: OmsSimulationInformation,
}

#[derive(Serialize)]
struct OmsSimulationInformation {
    #[serde(rename = "oms:FixedStepMaster")]
    master: OmsFixedStepMaster,
}

#[derive(Serialize)]
struct OmsFixedStepMaster {
    #[serde(rename = "@description")]
    description: &'static str,
    #[serde(rename = "@stepSize")]
    step: String,
    #[serde(rename = "@absoluteTolerance")]
    absolute_tolerance: &'static str,
    #[serde(rename = "@relativeTolerance")]
    relative_tolerance: &'static str,
}

#[derive(Serialize)]
struct Bindings {
    #[serde(rename = "ssd:ParameterBinding")]
    binding: Vec<Binding>,
}

#[derive(Serialize)]
struct Binding {
    #[serde(rename = "@type")]
    kind: &'static str,
    #[serde(rename = "@source")]
    source: String,
}

#[derive(Serialize)]
struct Elements {
    #[serde(rename = "ssd:Component")]
    components: Vec<Component>,
}

#[derive(Serialize)]
struct Component {
    #[serde(rename = "@name")]
    name: &'static str,
    #[serde(rename = "@type")]
    kind: &'static str,
    #[serde(rename = "@source")]
    source: String,
    #[serde(rename = "ssd:Connectors")]
    connectors: Connectors,
}

#[derive(Serialize)]
struct Connectors {
    #[serde(rename = "ssd:Connector")]
    connector: Vec<Connector>,
}

#[derive(Serialize)]
struct Connector {
    #[serde(rename = "@name")]
    name: String,
    #[serde(rename = "@kind")]
    kind: &'static str,
    #[serde(rename = "$value")]
    ty: Type,
}

#[derive(Serialize)]
enum Type {
    #[serde(rename = "ssc:Real")]
    Real {
        #[serde(rename = "@unit", skip_serializing_if = "Option::is_none")]
        unit: Option<&'static str>,
    },
    #[serde(rename = "ssc:Integer")]
    Integer,
}

#[derive(Serialize)]
struct Connections {
    #[serde(rename = "ssd:Connection")]
    connection: Vec<Wire>,
}

#[derive(Serialize)]
struct Wire {
    #[serde(rename = "@startElement")]
    start_element: &'static str,
    #[serde(rename = "@startConnector")]
    start_connector: String,
    #[serde(rename = "@endElement")]
    end_element: &'static str,
    #[serde(rename = "@endConnector")]
    end_connector: String,
}

#[derive(Serialize)]
struct Units {
    #[serde(rename = "ssc:Unit")]
    unit: Vec<Unit>,
}

#[derive(Serialize)]
struct Unit {
    #[serde(rename = "@name")]
    name: &'static str,
    #[serde(rename = "ssc:BaseUnit")]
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
struct DefaultExperiment {
    #[serde(rename = "@startTime")]
    start: String,
    #[serde(rename = "@stopTime")]
    stop: String,
    #[serde(rename = "ssd:Annotations")]
    annotations: Annotations,
}

#[derive(Serialize)]
struct Annotations {
    #[serde(rename = "ssc:Annotation")]
    annotation: OspAnnotation,
}

#[derive(Serialize)]
struct OspAnnotation {
    #[serde(rename = "@type")]
    kind: &'static str,
    #[serde(rename = "osp:Algorithm")]
    algorithm: OspAlgorithm,
}

#[derive(Serialize)]
struct OspAlgorithm {
    #[serde(rename = "osp:FixedStepAlgorithm")]
    fixed: FixedStep,
}

#[derive(Serialize)]
struct FixedStep {
    #[serde(rename = "@baseStepSize")]
    step: String,
}

#[derive(Serialize)]
struct ParameterSet {
    #[serde(rename = "@xmlns:ssv")]
    ns_ssv: &'static str,
    #[serde(rename = "@xmlns:ssc")]
    ns_ssc: &'static str,
    #[serde(rename = "@version")]
    version: &'static str,
    #[serde(rename = "@name")]
    name: String,
    #[serde(rename = "ssv:Parameters")]
    parameters: Parameters,
    #[serde(rename = "ssv:Units")]
    units: Units,
}

#[derive(Serialize)]
struct Parameters {
    #[serde(rename = "ssv:Parameter")]
    parameter: Vec<Parameter>,
}

#[derive(Serialize)]
struct Parameter {
    #[serde(rename = "@name")]
    name: String,
    #[serde(rename = "$value")]
    value: ParameterValue,
}

#[derive(Serialize)]
enum ParameterValue {
    #[serde(rename = "ssv:Real")]
    Real {
        #[serde(rename = "@value")]
        value: String,
        #[serde(rename = "@unit", skip_serializing_if = "Option::is_none")]
        unit: Option<&'static str>,
    },
    #[serde(rename = "ssv:Integer")]
    Integer {
        #[serde(rename = "@value")]
        value: i32,
    },
}

fn render<T: Serialize>(root: &str, doc: &T) -> String {
    let mut body = String::new();
    let mut ser = quick_xml::se::Serializer::with_root(&mut body, Some(root)).expect("a root name");
    ser.indent(' ', 2);
    doc.serialize(ser).expect("the document serializes");
    format!("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n{body}\n")
}

/// The unit of a Real variable.
fn unit_of(t: &Table, name: &str) -> Option<&'static str> {
    match t.variables.iter().find(|v| v.name == name).map(|v| &v.kind) {
        Some(Kind::Real { unit, .. }) => *unit,
        _ => None,
    }
}

fn units(used: impl IntoIterator<Item = &'static str>) -> Units {
    let mut names: Vec<&'static str> = used.into_iter().collect();
    names.sort_unstable();
    names.dedup();
    Units {
        unit: names
            .into_iter()
            .map(|name| {
                let (kg, m, s) = fmi_layer::xml::si_exponents(name)
                    .unwrap_or_else(|| panic!("unit {name} has SI exponents"));
                Unit {
                    name,
                    base: BaseUnit { kg, m, s },
                }
            })
            .collect(),
    }
}

/// `SystemStructure.ssd` of `package` (the components' FMUs in
/// `resources/`): its default parameter set's system, bound to that set.
pub fn ssd(package: &Package) -> String {
    let (default_set, e) = &package.sets[package.default];
    let tables: Vec<Table> = e
        .components
        .iter()
        .map(|c| table(&c.model_identifier))
        .collect();
    let mut used = Vec::new();
    let components = e
        .components
        .iter()
        .zip(&tables)
        .map(|(c, t)| {
            let ends = e.connections.iter().flat_map(|w: &Connection| {
                [&w.from, &w.to]
                    .into_iter()
                    .filter(|(comp, _)| *comp == c.name)
                    .map(|(_, var)| var.clone())
            });
            // a monitored output's scalars (an N-vector's entries), where the
            // component has it
            let monitored = MONITORED
                .iter()
                .filter(|(comp, _)| *comp == c.name)
                .flat_map(|(_, base)| {
                    t.variables
                        .iter()
                        .filter(move |v| {
                            v.name == *base
                                || v.name
                                    .strip_prefix(base)
                                    .is_some_and(|r| r.starts_with('['))
                        })
                        .map(|v| v.name.clone())
                });
            let mut names: Vec<String> = ends.chain(monitored).collect();
            // in the FMU's order, each once
            names.sort_by_key(|n| t.variables.iter().position(|v| &v.name == n));
            names.dedup();
            let connector = names
                .into_iter()
                .map(|name| {
                    let spec = t
                        .variables
                        .iter()
                        .find(|v| v.name == name)
                        .unwrap_or_else(|| panic!("{}.{name} is a variable", c.name));
                    let ty = match spec.kind {
                        Kind::Real { unit, .. } => {
                            used.extend(unit);
                            Type::Real { unit }
                        }
                        _ => Type::Integer,
                    };
                    Connector {
                        name,
                        kind: match spec.causality {
                            Causality::Input => "input",
                            Causality::Output => "output",
                            _ => "parameter",
                        },
                        ty,
                    }
                })
                .collect();
            Component {
                name: c.name,
                kind: "application/x-fmu-sharedlibrary",
                source: format!("resources/{}.fmu", c.model_identifier),
                connectors: Connectors { connector },
            }
        })
        .collect();
    let doc = Ssd {
        ns_ssd: NS_SSD,
        ns_ssc: NS_SSC,
        ns_ssv: NS_SSV,
        ns_osp: NS_OSP,
        ns_oms: NS_OMS,
        name: package.name,
        version: "1.0",
        tool: format!("tank-impedance {}", env!("CARGO_PKG_VERSION")),
        system: System {
            name: package.name,
            description: package.description,
            bindings: Bindings {
                binding: vec![Binding {
                    kind: "application/x-ssp-parameter-set",
                    source: format!("resources/{default_set}.ssv"),
                }],
            },
            elements: Elements { components },
            connections: Connections {
                connection: e
                    .connections
                    .iter()
                    .map(|w| Wire {
                        start_element: w.from.0,
                        start_connector: w.from.1.clone(),
                        end_element: w.to.0,
                        end_connector: w.to.1.clone(),
                    })
                    .collect(),
            },
            annotations: SystemAnnotations {
                annotation: OmsAnnotation {
                    kind: "org.openmodelica",
                    annotations: OmsAnnotations {
                        information: OmsSimulationInformation {
                            master: OmsFixedStepMaster {
                                description: "oms-ma",
                                step: number(e.dt),
                                absolute_tolerance: "0.0001",
                                relative_tolerance: "0.0001",
                            },
                        },
                    },
                },
            },
        },
        units: units(used),
        experiment: DefaultExperiment {
            start: number(0.0),
            stop: number(e.t_end),
            annotations: Annotations {
                annotation: OspAnnotation {
                    kind: "com.opensimulationplatform",
                    algorithm: OspAlgorithm {
                        fixed: FixedStep { step: number(e.dt) },
                    },
                },
            },
        },
    };
    render("ssd:SystemStructureDescription", &doc)
}

/// `resources/<name>.ssv`: every value `e` sets, `<component>.<variable>`.
pub fn ssv(e: &Experiment, name: &str) -> String {
    let mut used = Vec::new();
    let mut parameter = Vec::new();
    for c in &e.components {
        let t = table(&c.model_identifier);
        for p in &c.parameters {
            let value = match p.value {
                Value::Real(x) => {
                    let unit = unit_of(&t, &p.name);
                    used.extend(unit);
                    ParameterValue::Real {
                        value: number(x),
                        unit,
                    }
                }
                Value::Integer(value) => ParameterValue::Integer { value },
            };
            parameter.push(Parameter {
                name: format!("{}.{}", c.name, p.name),
                value,
            });
        }
    }
    let doc = ParameterSet {
        ns_ssv: NS_SSV,
        ns_ssc: NS_SSC,
        version: "1.0",
        name: name.to_string(),
        parameters: Parameters { parameter },
        units: units(used),
    };
    render("ssv:ParameterSet", &doc)
}

/// Writes every package into `out`, from the FMI 2.0 FMUs already there.
pub fn write(out: &Path) -> Result<Vec<PathBuf>, String> {
    packages().iter().map(|p| write_package(out, p)).collect()
}

/// Writes `out/<package.file>` from the FMI 2.0 FMUs already in `out`.
fn write_package(out: &Path, package: &Package) -> Result<PathBuf, String> {
    let first = &package.sets[package.default].1;
    let mut entries: Vec<(String, Vec<u8>)> =
        vec![("SystemStructure.ssd".into(), ssd(package).into_bytes())];
    for c in &first.components {
        let fmu = out.join(format!("{}.fmu", c.model_identifier));
        let bytes = std::fs::read(&fmu).map_err(|e| format!("{}: {e}", fmu.display()))?;
        entries.push((format!("resources/{}.fmu", c.model_identifier), bytes));
    }
    for (name, e) in &package.sets {
        entries.push((format!("resources/{name}.ssv"), ssv(e, name).into_bytes()));
    }
    let path = out.join(package.file);
    let file = std::fs::File::create(&path).map_err(|e| format!("{}: {e}", path.display()))?;
    let mut zip = zip::ZipWriter::new(file);
    let opts = SimpleFileOptions::default().compression_method(zip::CompressionMethod::Deflated);
    for (name, bytes) in entries {
        zip.start_file(name.as_str(), opts)
            .map_err(|e| e.to_string())?;
        zip.write_all(&bytes).map_err(|e| e.to_string())?;
    }
    zip.finish().map_err(|e| e.to_string())?;
    Ok(path)
}

#[cfg(test)]
mod tests {
    use super::*;
    use tank_impedance_fmus::experiment::packages::{panda_cartesian, panda_joints, paper};

    #[test]
    fn every_preset_is_a_parameter_set_and_the_ssd_wires_what_the_experiment_does() {
        let package = paper();
        let sets = &package.sets;
        let ssd = ssd(&package);
        assert_eq!(ssd.matches("<ssd:Connection ").count(), 11, "{ssd}");
        assert!(
            ssd.contains(r#"<ssd:Connector name="x" kind="output">"#),
            "{ssd}"
        );
        assert!(ssd.contains(r#"<ssc:Real unit="m"/>"#), "{ssd}");
        assert!(ssd.contains(r#"<ssc:Unit name="N.s/m">"#), "{ssd}");
        assert!(ssd.contains(r#"baseStepSize="0.001""#), "{ssd}");
        for (name, e) in sets {
            let ssv = ssv(e, name);
            assert!(ssv.contains(&format!(r#"name="{name}""#)));
            assert!(
                ssv.contains(r#"<ssv:Parameter name="controller.controller_code">"#),
                "{ssv}"
            );
        }
        // the presets differ in the force only
        let random = ssv(&sets[2].1, "random");
        assert!(
            random.contains(
                r#"<ssv:Parameter name="scenario.force.kind_code">
      <ssv:Integer value="3"/>"#
            ),
            "{random}"
        );
    }

    #[test]
    fn the_panda_packages_wire_the_arm_and_hold_four_parameter_sets() {
        for (package, arm, wires) in [
            // 7 + 7 + 7 + 49 x 3 reference, 7 F_ext, 7 + 7 + 49 + 49 + 7 from the
            // arm, 7 + 7 into it
            (panda_joints(), "PandaJoints", 21 + 147 + 7 + 119 + 14),
            // 3 x 3 + 9 x 3 reference, 3 + 3 + 9 + 9 + 3 + 3 from the arm, 3 into it
            (panda_cartesian(), "PandaCartesian", 9 + 27 + 30 + 3),
        ] {
            let ssd = ssd(&package);
            assert_eq!(ssd.matches("<ssd:Connection ").count(), wires, "{arm}");
            assert!(ssd.contains(&format!(r#"source="resources/{arm}.fmu""#)));
            assert!(ssd.contains(r#"source="resources/inputs.ssv""#));
            assert!(ssd.contains(r#"<ssd:Connector name="energy_residual" kind="output">"#));
            let names: Vec<&str> = package.sets.iter().map(|(n, _)| n.as_str()).collect();
            assert_eq!(
                names,
                ["inputs", "frozen", "inputs-payload1", "frozen-payload1"]
            );
            let frozen = ssv(&package.sets[1].1, "frozen");
            assert!(frozen.contains(
                r#"<ssv:Parameter name="controller.robot_model_code">
      <ssv:Integer value="1"/>"#
            ));
            let loaded = ssv(&package.sets[2].1, "inputs-payload1");
            assert!(
                loaded.contains(
                    r#"<ssv:Parameter name="plant.payload">
      <ssv:Real value="1" unit="kg"/>"#
                ),
                "{loaded}"
            );
        }
    }
}
