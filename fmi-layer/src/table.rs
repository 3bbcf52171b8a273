//! The variable table: the one place where a variable's name, value reference,
//! causality, variability, unit, start and description are written. The
//! value-reference dispatch and the modelDescription.xml both come from it.

/// Largest magnitude an importer may set on a real input or parameter that
/// declares no tighter bounds. Every energy computation squares its inputs;
/// beyond this they would overflow. Declared as min/max in the XML.
pub const MAGNITUDE_LIMIT: f64 = 1e15;

/// FMI causality (the subset these models use).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Causality {
    Parameter,
    Input,
    Output,
}

/// FMI variability (the subset these models use).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Variability {
    Fixed,
    Tunable,
    Discrete,
    Continuous,
}

impl Variability {
    /// The attribute value both FMI versions write: `fixed`, `tunable`, ...
    pub fn name(self) -> &'static str {
        match self {
            Variability::Fixed => "fixed",
            Variability::Tunable => "tunable",
            Variability::Discrete => "discrete",
            Variability::Continuous => "continuous",
        }
    }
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

/// An R x C matrix `name[i,j]`, row-major consecutive value references
/// (a Jacobian: 6 x 7).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct RectVar<const R: usize, const C: usize>(pub u32);

impl<const R: usize, const C: usize> RectVar<R, C> {
    pub fn vrs(self) -> impl Iterator<Item = u32> {
        self.0..self.0 + (R * C) as u32
    }
}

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

/// How the scalars of a table group into the variables an importer sees
/// in FMI 3.0: a scalar, an N-vector or an N x N matrix. FMI 2.0 has only
/// scalars (`x[1]`, `x[2]`, ...); FMI 3.0 has one array variable `x` with
/// `<Dimension>`s, its elements in row-major order.
#[derive(Clone, Debug, PartialEq)]
pub struct Group {
    /// The array's name (`x`, not `x[1]`).
    pub name: String,
    /// The array's description (the elements' without their index).
    pub description: String,
    /// Value reference (table position) of the first scalar.
    pub first: u32,
    /// Empty for a scalar, `[N]` for a vector, `[N, N]` for a matrix.
    pub shape: Vec<usize>,
}

impl Group {
    /// How many scalars the group holds.
    pub fn len(&self) -> usize {
        self.shape.iter().product()
    }

    /// Whether the group holds no scalar (never, for a table's groups).
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// The scalars' value references.
    pub fn scalars(&self) -> std::ops::Range<u32> {
        self.first..self.first + self.len() as u32
    }
}

/// `desc` for N = 1, `desc (axis i)` otherwise: an FMI 2.0 element's description.
pub fn axis(desc: &str, n: usize, i: usize) -> String {
    if n == 1 {
        desc.to_string()
    } else {
        format!("{desc} (axis {})", i + 1)
    }
}

/// `desc` for N = 1, `desc (row i, column j)` otherwise.
pub fn entry(desc: &str, n: usize, i: usize, j: usize) -> String {
    if n == 1 {
        desc.to_string()
    } else {
        format!("{desc} (row {}, column {})", i + 1, j + 1)
    }
}

/// Who makes a model: written into every modelDescription.xml. The model's
/// crate fills it from its own Cargo metadata.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Product {
    /// The generating tool's name, e.g. `tank-impedance`.
    pub name: &'static str,
    pub version: &'static str,
    pub authors: &'static str,
    pub license: &'static str,
    /// The copyright year.
    pub year: u32,
}

impl Product {
    pub fn copyright(&self) -> String {
        format!("Copyright (c) {} {}", self.year, self.authors)
    }

    pub fn generation_tool(&self) -> String {
        format!("{} {}", self.name, self.version)
    }
}

/// The FMI 3.0 value reference of the independent variable `time`.
pub const TIME_REFERENCE: u32 = 0;

/// Everything an FMU declares about itself.
#[derive(Clone, Debug, PartialEq)]
pub struct Table {
    pub model_name: String,
    pub model_identifier: String,
    pub description: String,
    pub variables: Vec<VarSpec>,
    /// The variables as FMI 3.0 sees them, in table order, covering every
    /// scalar once.
    pub groups: Vec<Group>,
    pub enums: Vec<EnumType>,
    /// Author, version, license of the XML.
    pub product: Product,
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
            groups: Vec::new(),
            enums: Vec::new(),
            product: Product::default(),
            default_experiment: (0.0, 1.0, 1e-3),
        }
    }

    /// A scalar variable (its name already set).
    pub fn add(&mut self, spec: VarSpec) -> Var {
        let vr = self.push(spec);
        let last = &self.variables[vr as usize];
        self.groups.push(Group {
            name: last.name.clone(),
            description: last.description.clone(),
            first: vr,
            shape: Vec::new(),
        });
        Var(vr)
    }

    fn push(&mut self, spec: VarSpec) -> u32 {
        let vr = self.variables.len() as u32;
        self.variables.push(spec);
        vr
    }

    /// Groups the scalars from `first` on as one array of `shape` (a scalar
    /// when every dimension is 1). Its description is the first element's
    /// without the index suffix of [`axis`] / [`entry`].
    fn group(&mut self, name: &str, first: u32, shape: Vec<usize>, suffix: &str) {
        let scalar = shape.iter().all(|&d| d == 1);
        let description = &self.variables[first as usize].description;
        let description = description
            .strip_suffix(suffix)
            .unwrap_or(description)
            .to_string();
        self.groups.push(Group {
            name: name.into(),
            description,
            first,
            shape: if scalar { Vec::new() } else { shape },
        });
    }

    /// The group holding scalar `vr`.
    pub fn group_of(&self, vr: u32) -> Option<usize> {
        let k = self.groups.partition_point(|g| g.first <= vr);
        (k > 0 && self.groups[k - 1].scalars().contains(&vr)).then(|| k - 1)
    }

    /// Adds `inputs` to what each of `outputs` depends on: for inputs
    /// declared after the outputs (appended, so that earlier value references
    /// stay what they were).
    pub fn add_dependencies(&mut self, outputs: impl IntoIterator<Item = u32>, inputs: &[u32]) {
        for vr in outputs {
            self.variables[vr as usize]
                .depends_on
                .extend_from_slice(inputs);
        }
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
            self.push(s);
        }
        self.group(name, first, vec![N], " (axis 1)");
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
                self.push(s);
            }
        }
        self.group(name, first, vec![N, N], " (row 1, column 1)");
        MatVar(first)
    }

    /// `name` for N = 1, `name[1]..name[N]` otherwise, every element `spec`
    /// with the description of [`axis`].
    pub fn vector_of<const N: usize>(&mut self, name: &str, spec: VarSpec) -> VecVar<N> {
        self.vector_from(name, spec, |_| None)
    }

    /// [`vector_of`](Self::vector_of) with element i starting at `start(i)`
    /// (`None`: the spec's start).
    pub fn vector_from<const N: usize>(
        &mut self,
        name: &str,
        spec: VarSpec,
        start: impl Fn(usize) -> Option<f64>,
    ) -> VecVar<N> {
        self.vector::<N>(name, |i| {
            let mut s = spec.clone().starting_at(start(i));
            s.description = axis(&spec.description, N, i);
            s
        })
    }

    /// `name` for N = 1, `name[i,j]` otherwise, every entry `spec` with the
    /// description of [`entry`].
    pub fn matrix_of<const N: usize>(&mut self, name: &str, spec: VarSpec) -> MatVar<N> {
        self.matrix_from(name, spec, |_, _| None)
    }

    /// [`matrix_of`](Self::matrix_of) with entry (i, j) starting at
    /// `start(i, j)` (`None`: the spec's start).
    pub fn matrix_from<const N: usize>(
        &mut self,
        name: &str,
        spec: VarSpec,
        start: impl Fn(usize, usize) -> Option<f64>,
    ) -> MatVar<N> {
        self.matrix::<N>(name, |i, j| {
            let mut s = spec.clone().starting_at(start(i, j));
            s.description = entry(&spec.description, N, i, j);
            s
        })
    }

    /// `name[i,j]`, row-major, every entry `spec` with its row and column in
    /// the description.
    pub fn rect_of<const R: usize, const C: usize>(
        &mut self,
        name: &str,
        spec: VarSpec,
    ) -> RectVar<R, C> {
        let first = self.variables.len() as u32;
        for i in 0..R {
            for j in 0..C {
                let mut s = spec.clone();
                s.name = format!("{name}[{},{}]", i + 1, j + 1);
                s.description = format!("{} (row {}, column {})", spec.description, i + 1, j + 1);
                self.push(s);
            }
        }
        self.group(name, first, vec![R, C], " (row 1, column 1)");
        RectVar(first)
    }

    pub fn get(&self, vr: u32) -> Option<&VarSpec> {
        self.variables.get(vr as usize)
    }

    /// The FMI 3.0 value reference of group `k`: 0 is the independent
    /// variable `time` ([`TIME_REFERENCE`]), group k is k + 1.
    pub fn group_reference(k: usize) -> u32 {
        k as u32 + 1
    }

    /// The group an FMI 3.0 value reference names (`None` for `time` and
    /// for references this model does not have).
    pub fn group_by_reference(&self, vr: u32) -> Option<&Group> {
        (vr as usize)
            .checked_sub(1)
            .and_then(|k| self.groups.get(k))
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

    /// A real variable's start replaced by `start`, when there is one.
    pub fn starting_at(mut self, start: Option<f64>) -> Self {
        if let (Kind::Real { start: s, .. }, Some(x)) = (&mut self.kind, start) {
            *s = x;
        }
        self
    }

    /// The largest value an Integer variable accepts.
    pub fn max_integer(mut self, m: i32) -> Self {
        if let Kind::Integer { max, .. } = &mut self.kind {
            *max = Some(m);
        }
        self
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
