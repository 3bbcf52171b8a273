//! Setting an experiment's components: each value checked against the
//! component's table (name, causality, type, range) as the FMU would, and
//! the connections entry by entry.

use super::{Component, Connection, Parameter, Value};
use fmi_layer::{Causality, Kind, Table};
use tank_impedance_sim::ConfigError;

/// The connections of an experiment, each entry of a vector or matrix
/// signal wired to the same entry of the input.
pub(super) struct Wiring<'a> {
    values: [&'a Values; 3],
    pub wires: Vec<Connection>,
}

impl<'a> Wiring<'a> {
    pub fn new(values: [&'a Values; 3]) -> Self {
        Self {
            values,
            wires: Vec::new(),
        }
    }

    fn table(&self, component: &str) -> &Table {
        let v = self.values.iter().find(|v| v.component == component);
        &v.expect("one of the experiment's components").table
    }

    pub fn wire(&mut self, from: &'static str, out: &str, to: &'static str, input: &str) {
        let outs = names(self.table(from), out);
        let ins = names(self.table(to), input);
        assert_eq!(outs.len(), ins.len(), "{from}.{out} -> {to}.{input}");
        for (a, b) in outs.into_iter().zip(ins) {
            self.wires.push(Connection {
                from: (from, a),
                to: (to, b),
            });
        }
    }
}

pub(super) fn int(
    key: &str,
    v: impl TryInto<i32> + Copy + std::fmt::Display,
) -> Result<i32, ConfigError> {
    v.try_into()
        .map_err(|_| ConfigError::new(key, format!("{v} does not fit an FMU Integer")))
}

/// The scalar variables of `base` in `table`: `base` itself, or its
/// entries `base[..]` in the table's order (a vector's `base[1]`..`base[N]`,
/// a matrix's `base[1,1]`.. row by row, whatever their sizes).
fn names(table: &Table, base: &str) -> Vec<String> {
    if table.variables.iter().any(|v| v.name == base) {
        return vec![base.to_string()];
    }
    let prefix = format!("{base}[");
    let entries: Vec<String> = table
        .variables
        .iter()
        .filter(|v| v.name.starts_with(&prefix))
        .map(|v| v.name.clone())
        .collect();
    if entries.is_empty() {
        vec![base.to_string()] // not a variable: the caller's check names it
    } else {
        entries
    }
}

/// A component's values as they are set, checked against its table.
pub(super) struct Values {
    table: Table,
    component: &'static str,
    set: Vec<Parameter>,
}

impl Values {
    pub fn new(table: Table, component: &'static str) -> Self {
        Self {
            table,
            component,
            set: Vec::new(),
        }
    }

    /// Sets `base` on every axis: a vector's every entry, a matrix's
    /// diagonal (its other entries 0).
    pub fn set(&mut self, base: &str, value: Value) -> Result<(), ConfigError> {
        for name in names(&self.table, base) {
            let off_diagonal = name
                .rsplit_once('[')
                .and_then(|(_, idx)| idx.trim_end_matches(']').split_once(','))
                .is_some_and(|(i, j)| i != j);
            let v = match (value, off_diagonal) {
                (Value::Real(_), true) => Value::Real(0.0),
                _ => value,
            };
            self.push(name, v)?;
        }
        Ok(())
    }

    /// Sets each entry of the vector `base` (or its every scalar, row by row
    /// for a matrix) to the next of `values`.
    pub fn set_each(&mut self, base: &str, values: &[f64]) -> Result<(), ConfigError> {
        let names = names(&self.table, base);
        if names.len() != values.len() {
            return Err(ConfigError::new(
                format!("{}.{base}", self.component),
                format!("{} values for {} entries", values.len(), names.len()),
            ));
        }
        for (name, &x) in names.into_iter().zip(values) {
            self.push(name, Value::Real(x))?;
        }
        Ok(())
    }

    /// Sets the scalar variable `name`, checked against the table.
    fn push(&mut self, name: String, value: Value) -> Result<(), ConfigError> {
        self.check(&name, value)?;
        self.set.push(Parameter { name, value });
        Ok(())
    }

    fn check(&self, name: &str, value: Value) -> Result<(), ConfigError> {
        let full = format!("{}.{name}", self.component);
        let Some(spec) = self.table.variables.iter().find(|v| v.name == name) else {
            return Err(ConfigError::new(full, "no such variable"));
        };
        if !matches!(spec.causality, Causality::Parameter | Causality::Input) {
            return Err(ConfigError::new(full, "not a parameter or an input"));
        }
        match (&spec.kind, value) {
            (Kind::Real { .. }, Value::Real(x)) => {
                let (lo, hi) = spec.bounds().expect("parameters and inputs are bounded");
                if x.is_nan() || x < lo || x > hi {
                    return Err(ConfigError::new(
                        full,
                        format!("{x} is outside the FMU's range [{lo}, {hi}]"),
                    ));
                }
            }
            (Kind::Integer { min, max, .. }, Value::Integer(x)) => {
                let (lo, hi) = (min.unwrap_or(i32::MIN), max.unwrap_or(i32::MAX));
                if x < lo || x > hi {
                    return Err(ConfigError::new(
                        full,
                        format!("{x} is outside the FMU's range [{lo}, {hi}]"),
                    ));
                }
            }
            _ => return Err(ConfigError::new(full, "a value of the wrong type")),
        }
        Ok(())
    }

    pub fn done(mut self) -> Component {
        let order = |p: &Parameter| {
            self.table
                .variables
                .iter()
                .position(|v| v.name == p.name)
                .expect("checked")
        };
        let mut set = std::mem::take(&mut self.set);
        set.sort_by_key(order);
        Component {
            name: self.component,
            model_identifier: self.table.model_identifier.clone(),
            parameters: set,
        }
    }
}
