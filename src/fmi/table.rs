//! The variable table: the one place where a variable's name, value reference,
//! causality, variability, unit, start and description are written. The
//! value-reference dispatch and the modelDescription.xml both come from it.

/// Largest magnitude an importer may set on a real input or parameter that
/// declares no tighter bounds. Every energy computation squares its inputs;
/// beyond this they would overflow. Declared as min/max in the XML.
pub const MAGNITUDE_LIMIT: f64 = 1e15;

/// FMI 2.0 causality (the subset these models use).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Causality {
    Parameter,
    Input,
    Output,
}

/// FMI 2.0 variability (the subset these models use).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Variability {
    Fixed,
    Tunable,
    Discrete,
    Continuous,
}

/// An enumeration type: its name and item names (values are 1, 2, ...).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct EnumType {
    pub name: &'static str,
    pub description: &'static str,
    /// (name, description) of each item; item k has value k + 1.
    pub items: Vec<(&'static str, &'static str)>,
}

#[derive(Clone, Debug, PartialEq)]
pub enum Kind {
    Real {
        unit: Option<&'static str>,
        start: f64,
        min: Option<f64>,
        max: Option<f64>,
        /// whether +-inf is an acceptable value (e.g. "unlimited")
        allow_infinite: bool,
    },
    Integer {
        start: i32,
        min: Option<i32>,
        max: Option<i32>,
    },
    /// An enumeration variable of the type at this index of [`Table::enums`].
    Enumeration { type_index: usize, start: i32 },
}

/// One scalar variable. Its value reference is its position in the table.
#[derive(Clone, Debug, PartialEq)]
pub struct VarSpec {
    pub name: String,
    pub causality: Causality,
    pub variability: Variability,
    pub kind: Kind,
    pub description: String,
    /// Outputs: the inputs this output depends on directly.
    pub depends_on: Vec<u32>,
}

/// A scalar variable's value reference.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Var(pub u32);

/// An N-vector of variables `name[1]..name[N]` (just `name` for N = 1), with
/// consecutive value references.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct VecVar<const N: usize>(pub u32);

/// An N x N matrix `name[i,j]`, row-major consecutive value references.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct MatVar<const N: usize>(pub u32);

impl<const N: usize> VecVar<N> {
    pub fn vrs(self) -> impl Iterator<Item = u32> {
        self.0..self.0 + N as u32
    }
}

impl<const N: usize> MatVar<N> {
    pub fn vrs(self) -> impl Iterator<Item = u32> {
        self.0..self.0 + (N * N) as u32
    }
}

/// Everything an FMU declares about itself.
#[derive(Clone, Debug, PartialEq)]
pub struct Table {
    pub model_name: String,
    pub model_identifier: String,
    pub description: String,
    pub variables: Vec<VarSpec>,
    pub enums: Vec<EnumType>,
    /// DefaultExperiment: start, stop, step size.
    pub default_experiment: (f64, f64, f64),
}

impl Table {
    pub fn new(model_identifier: &str, model_name: &str, description: &str) -> Self {
        Self {
            model_name: model_name.into(),
            model_identifier: model_identifier.into(),
            description: description.into(),
            variables: Vec::new(),
            enums: Vec::new(),
            default_experiment: (0.0, 1.0, 1e-3),
        }
    }

    pub fn add(&mut self, spec: VarSpec) -> Var {
        let vr = self.variables.len() as u32;
        self.variables.push(spec);
        Var(vr)
    }

    /// A scalar variable called `name`.
    pub fn scalar(&mut self, name: &str, spec: VarSpec) -> Var {
        self.add(VarSpec {
            name: name.into(),
            ..spec
        })
    }

    pub fn enum_type(&mut self, t: EnumType) -> usize {
        self.enums.push(t);
        self.enums.len() - 1
    }

    /// `name` for N = 1, `name[1]..name[N]` otherwise; `spec(i)` gives the
    /// i-th element's spec (its name is replaced).
    pub fn vector<const N: usize>(
        &mut self,
        name: &str,
        spec: impl Fn(usize) -> VarSpec,
    ) -> VecVar<N> {
        let first = self.variables.len() as u32;
        for i in 0..N {
            let mut s = spec(i);
            s.name = if N == 1 {
                name.to_string()
            } else {
                format!("{name}[{}]", i + 1)
            };
            self.add(s);
        }
        VecVar(first)
    }

    /// `name` for N = 1, `name[i,j]` row-major otherwise.
    pub fn matrix<const N: usize>(
        &mut self,
        name: &str,
        spec: impl Fn(usize, usize) -> VarSpec,
    ) -> MatVar<N> {
        let first = self.variables.len() as u32;
        for i in 0..N {
            for j in 0..N {
                let mut s = spec(i, j);
                s.name = if N == 1 {
                    name.to_string()
                } else {
                    format!("{name}[{},{}]", i + 1, j + 1)
                };
                self.add(s);
            }
        }
        MatVar(first)
    }

    pub fn get(&self, vr: u32) -> Option<&VarSpec> {
        self.variables.get(vr as usize)
    }
}

impl VarSpec {
    /// A real variable; refine with the builder methods.
    pub fn real(
        causality: Causality,
        unit: Option<&'static str>,
        start: f64,
        description: &str,
    ) -> Self {
        let variability = match causality {
            Causality::Parameter => Variability::Fixed,
            _ => Variability::Continuous,
        };
        Self {
            name: String::new(),
            causality,
            variability,
            kind: Kind::Real {
                unit,
                start,
                min: None,
                max: None,
                allow_infinite: false,
            },
            description: description.into(),
            depends_on: Vec::new(),
        }
    }

    pub fn integer(causality: Causality, start: i32, min: Option<i32>, description: &str) -> Self {
        Self {
            name: String::new(),
            causality,
            variability: if causality == Causality::Parameter {
                Variability::Fixed
            } else {
                Variability::Discrete
            },
            kind: Kind::Integer {
                start,
                min,
                max: None,
            },
            description: description.into(),
            depends_on: Vec::new(),
        }
    }

    pub fn enumeration(type_index: usize, start: i32, description: &str) -> Self {
        Self {
            name: String::new(),
            causality: Causality::Parameter,
            variability: Variability::Fixed,
            kind: Kind::Enumeration { type_index, start },
            description: description.into(),
            depends_on: Vec::new(),
        }
    }

    pub fn min(mut self, m: f64) -> Self {
        if let Kind::Real { min, .. } = &mut self.kind {
            *min = Some(m);
        }
        self
    }

    pub fn max(mut self, m: f64) -> Self {
        if let Kind::Real { max, .. } = &mut self.kind {
            *max = Some(m);
        }
        self
    }

    pub fn allow_infinite(mut self) -> Self {
        if let Kind::Real { allow_infinite, .. } = &mut self.kind {
            *allow_infinite = true;
        }
        self
    }

    pub fn depends_on(mut self, vrs: impl IntoIterator<Item = u32>) -> Self {
        self.depends_on = vrs.into_iter().collect();
        self
    }

    /// The bounds enforced on values set by an importer (declared in the XML):
    /// the variable's own, else +-[`MAGNITUDE_LIMIT`] (+-inf where allowed).
    /// Outputs have none.
    pub fn bounds(&self) -> Option<(f64, f64)> {
        match (&self.kind, self.causality) {
            (_, Causality::Output) => None,
            (
                Kind::Real {
                    min,
                    max,
                    allow_infinite,
                    ..
                },
                _,
            ) => {
                let limit = if *allow_infinite {
                    f64::INFINITY
                } else {
                    MAGNITUDE_LIMIT
                };
                Some((min.unwrap_or(-limit), max.unwrap_or(limit)))
            }
            _ => None,
        }
    }

    pub fn is_real(&self) -> bool {
        matches!(self.kind, Kind::Real { .. })
    }
}
