//! modelDescription.xml, one writer per FMI version over the same
//! [`Table`](crate::Table), and what the two versions' XML share.

pub mod fmi2;
pub mod fmi3;

use crate::table::{EnumType, Kind, Table};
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
    // a joint's angle, its rates, torques and inertias (the radian is
    // dimensionless, as in rad/s)
    ("rad", 0, 0, 0),
    ("rad/s2", 0, 0, -2),
    ("N.m", 1, 2, -2),
    ("kg.m2", 1, 2, 0),
    ("N.m.s/rad", 1, 2, -1),
    ("N.m/rad", 1, 2, -2),
    ("N.m/s", 1, 2, -3),
];

/// A unit's SI base-unit exponents `(kg, m, s)`, for other formats that
/// define units the same way (SSP).
pub fn si_exponents(unit: &str) -> Option<(i32, i32, i32)> {
    UNITS
        .iter()
        .find(|(u, ..)| *u == unit)
        .map(|&(_, kg, m, s)| (kg, m, s))
}

/// The FMI 3.0 `Float64Type` that carries each unit (FMI 3.0 variables
/// declare their unit through a type; see docs/fmi3.md).
const UNIT_TYPES: &[(&str, &str)] = &[
    ("m", "Position"),
    ("m/s", "Velocity"),
    ("m/s2", "Acceleration"),
    ("kg", "Mass"),
    ("N", "Force"),
    ("N.s/m", "Damping"),
    ("N/m", "Stiffness"),
    ("J", "Energy"),
    ("W", "Power"),
    ("s", "Time"),
    ("Hz", "Frequency"),
    ("rad/s", "AngularVelocity"),
    ("rad", "Angle"),
    ("rad/s2", "AngularAcceleration"),
    ("N.m", "Torque"),
    ("kg.m2", "Inertia"),
    ("N.m.s/rad", "RotationalDamping"),
    ("N.m/rad", "RotationalStiffness"),
    ("N.m/s", "TorqueRate"),
];

/// The name of the type that carries `unit`.
fn unit_type(unit: &str) -> &'static str {
    UNIT_TYPES
        .iter()
        .find(|(u, _)| *u == unit)
        .map(|(_, t)| *t)
        .unwrap_or_else(|| panic!("unit {unit} has no FMI 3.0 type in UNIT_TYPES"))
}

/// The units the table's Reals use, in [`UNITS`] order.
fn used_units(t: &Table, with_seconds: bool) -> Vec<&'static str> {
    let mut used: std::collections::BTreeSet<&str> = t
        .variables
        .iter()
        .filter_map(|v| match v.kind {
            Kind::Real { unit, .. } => unit,
            _ => None,
        })
        .collect();
    if with_seconds {
        used.insert("s");
    }
    UNITS
        .iter()
        .map(|u| u.0)
        .filter(|n| used.contains(n))
        .collect()
}

/// A number as the XML writes it: the shortest form that reads back exactly.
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

/// The units the table's Reals use (and seconds, if `with_seconds`: FMI 3.0's
/// independent variable `time`), or none: an empty UnitDefinitions element is
/// not valid.
fn unit_definitions(t: &Table, with_seconds: bool) -> Option<UnitDefinitions> {
    let used = used_units(t, with_seconds);
    let units: Vec<Unit> = UNITS
        .iter()
        .filter(|(n, ..)| used.contains(n))
        .map(|&(name, kg, m, s)| Unit {
            name,
            base: BaseUnit { kg, m, s },
        })
        .collect();
    (!units.is_empty()).then_some(UnitDefinitions { units })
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

/// An enumeration's items, valued 1, 2, ...
fn enumeration_items(e: &EnumType) -> Vec<Item> {
    e.items
        .iter()
        .enumerate()
        .map(|(i, &(name, description))| Item {
            name,
            value: i as i32 + 1,
            description,
        })
        .collect()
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
    description: String,
}

/// [`crate::LOG_CATEGORIES`], their statuses named as version `prefix` does.
fn categories(prefix: &str) -> LogCategories {
    LogCategories {
        categories: crate::LOG_CATEGORIES
            .iter()
            .map(|&(name, description)| Category {
                name,
                description: description.replace("{fmi}", prefix),
            })
            .collect(),
    }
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

fn default_experiment(t: &Table) -> DefaultExperiment {
    let (start, stop, step) = t.default_experiment;
    DefaultExperiment {
        start: num(start),
        stop: num(stop),
        step: num(step),
    }
}

/// `<?xml ...?>` and the document under `fmiModelDescription`, indented by two.
fn render<T: Serialize>(md: &T) -> String {
    let mut body = String::new();
    let mut ser = quick_xml::se::Serializer::with_root(&mut body, Some("fmiModelDescription"))
        .expect("a valid root name");
    ser.indent(' ', 2);
    md.serialize(ser).expect("the model description serializes");
    format!("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n{body}\n")
}

/// A name-based UUID (v5) of `text`, in braces: a GUID or instantiation token
/// that changes with any change to the description it is computed from.
fn uuid_of(text: &str) -> String {
    let namespace = uuid::Uuid::from_u128(0x6b1f_3c2e_9a4d_4e8b_b0a7_2f5c_8d91_e3a6);
    format!("{{{}}}", uuid::Uuid::new_v5(&namespace, text.as_bytes()))
}
