//! Declaring a model's variables once, with [`variables!`](crate::variables).
//!
//! A model writes each variable in one line of a `variables!` block: its
//! handle's name and type, and the [`Table`](crate::Table) call that declares
//! it (name, causality, variability, unit, start, range, description). The
//! macro turns the block into the struct of typed value references and the
//! function that adds them to a table in declaration order, so the value
//! references, both XMLs, the variable listing and the bounds checks all come
//! from that line. An output may also name where its value comes from
//! (`=> expression`); the macro then writes the function that copies every
//! such output from the model's result. Nothing else has to list it again.

use crate::model::Values;
use crate::table::{MatVar, RectVar, Var, VecVar};
use nalgebra::{SMatrix, SVector};

/// A handle that an output value can be written through: a scalar takes an
/// `f64`, an N-vector an `SVector`, an N x N matrix an `SMatrix`.
pub trait Output<T> {
    fn write(self, values: &mut Values, value: T);
}

impl Output<f64> for Var {
    fn write(self, values: &mut Values, value: f64) {
        values.set_real(self, value);
    }
}

impl<const N: usize> Output<&SVector<f64, N>> for VecVar<N> {
    fn write(self, values: &mut Values, value: &SVector<f64, N>) {
        values.set_vector(self, value);
    }
}

impl<const R: usize, const C: usize> Output<&SMatrix<f64, R, C>> for RectVar<R, C> {
    fn write(self, values: &mut Values, value: &SMatrix<f64, R, C>) {
        values.set_rect(self, value);
    }
}

impl<const N: usize> Output<&SMatrix<f64, N, N>> for MatVar<N> {
    fn write(self, values: &mut Values, value: &SMatrix<f64, N, N>) {
        values.set_matrix(self, value);
    }
}

/// Declares a model's variables once.
///
/// ```
/// use fmi_layer::{Table, Var, VarSpec, VecVar, Causality, Values};
///
/// struct Result { y: f64 }
///
/// fmi_layer::variables! {
///     /// The toy's value references.
///     pub struct Toy in t, writes r: &Result {
///         gain: Var = t.scalar("gain", VarSpec::real(Causality::Parameter, None, 2.0, "Gain"));
///         let inputs = [gain.0];
///         u: VecVar<2> = t.vector_of("u", VarSpec::real(Causality::Input, None, 0.0, "Input"));
///         y: Var = t.scalar("y", VarSpec::real(Causality::Output, None, 0.0, "Output")
///             .depends_on(u.vrs().chain(inputs))) => r.y;
///     }
/// }
///
/// let mut t = Table::new("Toy", "Toy", "A toy");
/// let vars = Toy::declare(&mut t);
/// assert_eq!(t.variables.len(), 4);
/// let mut values = Values::start(&t);
/// vars.write(&mut values, &Result { y: 3.0 });
/// assert_eq!(values.real(vars.y), 3.0);
/// ```
///
/// Each line of the block is one of
/// * `field: Type = expression;` - a handle (`Var`, `VecVar<N>`, `MatVar<N>`
///   or any `Copy` struct of them) and the call that declares it;
/// * `field: Type = expression => source;` - an output and where its value
///   comes from (an expression in the `writes` binding);
/// * `let name = expression;` or `{ statements }` - what later lines use
///   (an enumeration type, a dependency list, the table's other fields).
///
/// The struct may take `<const N: usize>`. `in t` names the table inside the
/// block (`in t(name: Type, ...)`: `declare` takes these too); `writes r: &Type`
/// names the value the outputs are read from.
#[macro_export]
macro_rules! variables {
    (
        $(#[$meta:meta])*
        $vis:vis struct $name:ident $(<const $n:ident: usize>)?
            in $t:ident $(($($a:ident: $aty:ty),*))? $(, writes $o:ident: $src:ty)? {
            $($body:tt)*
        }
    ) => {
        $crate::variables!(@munch
            [[$(#[$meta])*] [$vis] $name [$($n)?] $t [$($($a: $aty),*)?] [$($o $src)?]]
            [] [] []
            $($body)*
        );
    };

    // a statement for later lines
    (@munch $h:tt [$($f:tt)*] [$($s:tt)*] [$($w:tt)*]
        let $p:ident $(: $lty:ty)? = $e:expr; $($rest:tt)*) => {
        $crate::variables!(@munch $h [$($f)*] [$($s)* let $p $(: $lty)? = $e;] [$($w)*] $($rest)*);
    };
    (@munch $h:tt [$($f:tt)*] [$($s:tt)*] [$($w:tt)*]
        { $($block:tt)* } $($rest:tt)*) => {
        $crate::variables!(@munch $h [$($f)*] [$($s)* $($block)*] [$($w)*] $($rest)*);
    };
    // an output and its source
    (@munch $h:tt [$($f:tt)*] [$($s:tt)*] [$($w:tt)*]
        $field:ident : $ty:ty = $e:expr => $get:expr; $($rest:tt)*) => {
        $crate::variables!(@munch $h
            [$($f)* $field: $ty,] [$($s)* let $field: $ty = $e;] [$($w)* ($field $get)] $($rest)*);
    };
    // a handle
    (@munch $h:tt [$($f:tt)*] [$($s:tt)*] [$($w:tt)*]
        $field:ident : $ty:ty = $e:expr; $($rest:tt)*) => {
        $crate::variables!(@munch $h [$($f)* $field: $ty,] [$($s)* let $field: $ty = $e;] [$($w)*] $($rest)*);
    };

    // the end: the struct, its declaration, and the outputs' writer
    (@munch [[$($meta:tt)*] [$vis:vis] $name:ident [$($n:ident)?] $t:ident [$($a:ident: $aty:ty),*] [$($o:ident $src:ty)?]]
        [$($field:ident: $ty:ty,)*] [$($s:tt)*] [$(($wf:ident $wg:expr))*]) => {
        $($meta)*
        #[derive(Clone, Copy, Debug)]
        $vis struct $name $(<const $n: usize>)? {
            $($vis $field: $ty,)*
        }

        impl $(<const $n: usize>)? $name $(<$n>)? {
            /// Adds the variables to the table in declaration order (which
            /// gives their value references) and returns their handles.
            #[allow(clippy::redundant_locals)]
            $vis fn declare($t: &mut $crate::Table $(, $a: $aty)*) -> Self {
                $($s)*
                Self { $($field,)* }
            }

            $crate::variables!(@writer [$vis] [$($o $src)?] $(($wf $wg))*);
        }
    };
    (@writer [$vis:vis] []) => {};
    (@writer [$vis:vis] [$o:ident $src:ty] $(($wf:ident $wg:expr))*) => {
        /// Writes every output that names its source, from `$o`.
        $vis fn write(&self, values: &mut $crate::Values, $o: $src) {
            $($crate::declare::Output::write(self.$wf, values, $wg);)*
        }
    };
}
