//! A table as a person reads it: one markdown table per model, every
//! variable with its value references in both FMI versions, causality,
//! variability, type, unit, start, range and meaning. The model's crate adds
//! its own introduction; the rows come from the same [`Table`] as the XML.

use crate::numbers::Human;
use crate::table::{Causality, Group, Kind, Table, VarSpec};
use std::fmt::Write;

/// `## <model>`: the model's description and its variables, in table order.
pub fn markdown(t: &Table) -> String {
    let mut out = String::new();
    let _ = writeln!(out, "## {}\n\n{}\n", t.model_identifier, t.description);
    out.push_str(
        "| name | FMI 2.0 vr | FMI 3.0 vr | causality | variability | type | unit | start | range | meaning |\n\
         |---|---|---|---|---|---|---|---|---|---|\n",
    );
    for (k, g) in t.groups.iter().enumerate() {
        out.push_str(&row(t, k, g));
    }
    // enumerations: what their codes mean
    for e in &t.enums {
        let items: Vec<String> = e
            .items
            .iter()
            .enumerate()
            .map(|(k, (name, desc))| format!("`{}` {name} ({desc})", k + 1))
            .collect();
        let _ = writeln!(
            out,
            "\n`{}` ({}): {}.",
            e.name,
            e.description,
            items.join(", ")
        );
    }
    out.push('\n');
    out
}

fn row(t: &Table, k: usize, g: &Group) -> String {
    let v = &t.variables[g.first as usize];
    let (name, fmi2) = match g.shape.as_slice() {
        [] => (format!("`{}`", g.name), g.first.to_string()),
        [n] => (
            format!("`{}` [{n}]", g.name),
            format!(
                "{}-{} (`{}[1]`…`{}[{n}]`)",
                g.first,
                g.scalars().end - 1,
                g.name,
                g.name
            ),
        ),
        [r, c] => (
            format!("`{}` [{r}x{c}]", g.name),
            format!(
                "{}-{} (`{}[1,1]`…`{}[{r},{c}]`, row-major)",
                g.first,
                g.scalars().end - 1,
                g.name,
                g.name
            ),
        ),
        _ => (format!("`{}`", g.name), g.first.to_string()),
    };
    let starts: Vec<String> = g
        .scalars()
        .map(|vr| start(t, &t.variables[vr as usize]))
        .collect();
    let start = if starts.iter().all(|s| s == &starts[0]) {
        starts[0].clone()
    } else {
        starts.join(" ")
    };
    let (ty, unit, range) = match &v.kind {
        Kind::Real {
            unit,
            allow_infinite,
            ..
        } => {
            let shown = |x: f64| x.is_finite().then(|| Human(x).to_string());
            let range = match v.bounds() {
                Some((lo, hi)) => bounds(shown(lo), shown(hi)),
                None => String::new(),
            };
            (
                "Real".to_string(),
                unit.unwrap_or("").to_string(),
                if *allow_infinite {
                    range + ", INF allowed"
                } else {
                    range
                },
            )
        }
        Kind::Integer { min, max, .. } => (
            "Integer".to_string(),
            String::new(),
            bounds(min.map(|m| m.to_string()), max.map(|m| m.to_string())),
        ),
        Kind::Enumeration { type_index, .. } => {
            let e = &t.enums[*type_index];
            (
                format!("Enumeration `{}`", e.name),
                String::new(),
                format!("1…{}", e.items.len()),
            )
        }
    };
    format!(
        "| {name} | {fmi2} | {fmi3} | {causality} | {variability} | {ty} | {unit} | {start} | {range} | {meaning} |\n",
        fmi3 = Table::group_reference(k),
        causality = match v.causality {
            Causality::Parameter => "parameter",
            Causality::Input => "input",
            Causality::Output => "output",
        },
        variability = v.variability.name(),
        meaning = g.description.replace('|', "\\|"),
    )
}

/// A variable's start value as a person reads it (`0.1`, `1e300`,
/// `3 (exponential)`); empty for an output, which has none.
pub fn start(t: &Table, v: &VarSpec) -> String {
    if v.causality == Causality::Output {
        return String::new();
    }
    match &v.kind {
        Kind::Real { start, .. } => Human(*start).to_string(),
        Kind::Integer { start, .. } => start.to_string(),
        Kind::Enumeration { type_index, start } => {
            let e = &t.enums[*type_index];
            match e.items.get((*start as usize).wrapping_sub(1)) {
                Some((name, _)) => format!("{start} ({name})"),
                None => start.to_string(),
            }
        }
    }
}

fn bounds(min: Option<String>, max: Option<String>) -> String {
    match (min, max) {
        (None, None) => String::new(),
        (Some(a), None) => format!("≥ {a}"),
        (None, Some(b)) => format!("≤ {b}"),
        (Some(a), Some(b)) => format!("{a} … {b}"),
    }
}
