//! What the FMI layer asks of a model.

use crate::table::{Kind, MatVar, RectVar, Table, Var, VecVar};
use nalgebra::{SMatrix, SVector};

/// The current value of every variable, indexed by value reference (reals
/// and integers/enumerations each in their own array; the other is unused).
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Values {
    pub reals: Vec<f64>,
    pub ints: Vec<i32>,
}

impl Values {
    /// Every variable at its start value.
    pub fn start(table: &Table) -> Self {
        let n = table.variables.len();
        let mut v = Self {
            reals: vec![0.0; n],
            ints: vec![0; n],
        };
        for (i, var) in table.variables.iter().enumerate() {
            match var.kind {
                Kind::Real { start, .. } => v.reals[i] = start,
                Kind::Integer { start, .. } | Kind::Enumeration { start, .. } => v.ints[i] = start,
            }
        }
        v
    }

    pub fn real(&self, v: Var) -> f64 {
        self.reals[v.0 as usize]
    }
    pub fn int(&self, v: Var) -> i32 {
        self.ints[v.0 as usize]
    }
    pub fn set_real(&mut self, v: Var, x: f64) {
        self.reals[v.0 as usize] = x;
    }
    pub fn vector<const N: usize>(&self, v: VecVar<N>) -> SVector<f64, N> {
        SVector::from_fn(|i, _| self.reals[v.0 as usize + i])
    }
    pub fn set_vector<const N: usize>(&mut self, v: VecVar<N>, x: &SVector<f64, N>) {
        self.reals[v.0 as usize..v.0 as usize + N].copy_from_slice(x.as_slice());
    }
    pub fn matrix<const N: usize>(&self, m: MatVar<N>) -> SMatrix<f64, N, N> {
        SMatrix::from_fn(|i, j| self.reals[m.0 as usize + i * N + j])
    }
    pub fn rect<const R: usize, const C: usize>(&self, m: RectVar<R, C>) -> SMatrix<f64, R, C> {
        SMatrix::from_fn(|i, j| self.reals[m.0 as usize + i * C + j])
    }
    pub fn set_rect<const R: usize, const C: usize>(
        &mut self,
        m: RectVar<R, C>,
        x: &SMatrix<f64, R, C>,
    ) {
        for i in 0..R {
            for j in 0..C {
                self.reals[m.0 as usize + i * C + j] = x[(i, j)];
            }
        }
    }
    pub fn set_matrix<const N: usize>(&mut self, m: MatVar<N>, x: &SMatrix<f64, N, N>) {
        for i in 0..N {
            for j in 0..N {
                self.reals[m.0 as usize + i * N + j] = x[(i, j)];
            }
        }
    }
}

/// A failure the model reports; the layer logs it and returns an error status.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct ModelError(pub String);

impl<E: std::fmt::Display> From<E> for ModelError {
    fn from(e: E) -> Self {
        ModelError(e.to_string())
    }
}

/// A model as the FMI layer drives it. The layer owns the [`Values`]; it
/// enforces causality, variability, bounds, finiteness and the state machine,
/// and calls these methods in a valid order only.
pub trait Model: Send {
    /// Exit from initialization mode: read and validate parameters, build.
    fn initialize(&mut self, values: &Values, start_time: f64) -> Result<(), ModelError>;
    /// Write every output for time `t` from the current values. Called before
    /// outputs are read whenever an input changed, and before every step.
    /// Must not advance the model.
    fn update_outputs(&mut self, values: &mut Values, t: f64) -> Result<(), ModelError>;
    /// Called before each step, before the outputs for `t` are brought up
    /// to date: whether the master read an output after it last set the
    /// inputs. When it did not, the outputs it passes on are ones it read
    /// earlier, for earlier inputs (a Jacobi master reads every output after
    /// a step and then sets every input): a model whose outputs drive
    /// another FMU may then want to know that they act late.
    fn before_step(&mut self, _outputs_read: bool) {}
    /// Advance from `t` to `t + h` (the outputs for `t` are up to date).
    fn do_step(&mut self, values: &mut Values, t: f64, h: f64) -> Result<(), ModelError>;
    /// The model's own state beyond the values, for FMU state save/restore.
    fn save(&self) -> Vec<u8>;
    /// Back to the state right after creation (`fmi2Reset`, `fmi3Reset`): forget the
    /// initialization and everything since.
    fn reset(&mut self);
    /// Restores what [`Model::save`] wrote; `values` are the snapshot's, so a
    /// model saved after initialization can rebuild itself from them first.
    fn restore(&mut self, values: &Values, start_time: f64, bytes: &[u8])
        -> Result<(), ModelError>;
    /// The next thing the last [`Model::do_step`] has to tell the importer,
    /// taken once; the layer takes them until `None`. It logs a
    /// [`Notice::Warning`] with status warning (category `logStatusWarning`)
    /// and a [`Notice::Info`] with status OK (category `logEvents`); the call
    /// itself still succeeds.
    fn take_notice(&mut self) -> Option<Notice> {
        None
    }
}

/// A message a step raises without failing.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Notice {
    /// Something the importer should know happened (logged with status OK).
    Info(String),
    /// Something that may make the results wrong (logged with status warning).
    Warning(String),
}

/// A model the shared library can instantiate.
#[derive(Clone, Copy)]
pub struct ModelFactory {
    pub table: fn() -> Table,
    pub create: fn() -> Box<dyn Model>,
}

/// A model's variable table, FMI 2.0 GUID and FMI 3.0 instantiation token,
/// computed once per process (the first instantiation) and shared by all its
/// instances.
pub struct Described {
    pub table: Table,
    pub guid: String,
    pub token: String,
    pub create: fn() -> Box<dyn Model>,
}

impl Described {
    /// Every factory's table and GUID.
    pub fn all(factories: &[ModelFactory]) -> Vec<Described> {
        factories
            .iter()
            .map(|f| {
                let table = (f.table)();
                let guid = crate::xml::fmi2::guid(&table);
                let token = crate::xml::fmi3::instantiation_token(&table);
                Described {
                    table,
                    guid,
                    token,
                    create: f.create,
                }
            })
            .collect()
    }
}
