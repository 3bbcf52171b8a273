//! docs/variables.md: every variable of every FMU, generated from the same
//! tables as the XML (`cargo run -p fmu-build -- --xml-only modelDescription`
//! writes it; `tests/integration/model_description.rs` fails if it is stale).

use crate::FACTORIES;

/// The page's text.
pub fn page() -> String {
    let mut out = String::from(
        "# Variables of the FMUs\n\n\
         Generated from the variable tables, like `modelDescription/`: do not edit; regenerate with\n\
         `cargo run -p fmu-build -- --xml-only modelDescription`. A test fails if this page is stale.\n\n\
         - *FMI 2.0 vr*: the value reference in `dist/<Model>.fmu`. For N = 3 an FMI 2.0 vector `x`\n  \
         is the scalars `x[1]`…`x[3]` and a matrix `K_c` the scalars `K_c[1,1]`…`K_c[3,3]`, row-major,\n  \
         with consecutive value references.\n\
         - *FMI 3.0 vr*: the value reference in `dist/fmi3/<Model>.fmu`, where a vector or matrix is one\n  \
         array variable (its values row-major) and value reference 0 is `time`.\n\
         - *start* is empty for outputs; *range* is the declared `min` … `max`. A real input or\n  \
         parameter without tighter bounds is limited to ±1e15: beyond that its energies would overflow.\n\
         - Enumerations take their integer code (fmpy's `start_values`, an SSP parameter set); each\n  \
         has an Integer twin `<name>_code` (0 defers to the enumeration) for importers that ignore\n  \
         FMI 2.0 Enumerations, such as libcosim.\n\
         - How the FMUs behave (steps, states, logging): docs/fmus.md. How they connect: the README.\n\n",
    );
    for f in FACTORIES {
        out.push_str(&fmi_layer::listing::markdown(&(f.table)()));
    }
    out
}
