//! `documentation/index.html`: what the FMU does, its variables, its
//! enumeration codes, an example.

use crate::package::FmiVersion;
use fmi_layer::{Kind, Table, VarSpec, TIME_REFERENCE};

fn html_escape(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
}

/// One row of the variables table.
struct Row {
    name: String,
    value_reference: u32,
    /// `3`, `3x3`, empty for a scalar (FMI 3.0 arrays).
    shape: String,
    causality: String,
    variability: &'static str,
    unit: &'static str,
    start: String,
    description: String,
}

/// A scalar's unit and start as the table shows them (the start as
/// docs/variables.md writes it).
fn unit_and_start(t: &Table, v: &VarSpec) -> (&'static str, String) {
    let unit = match &v.kind {
        Kind::Real { unit, .. } => unit.unwrap_or(""),
        _ => "",
    };
    (unit, fmi_layer::listing::start(t, v))
}

/// FMI 2.0: every scalar with its own value reference.
fn fmi2_rows(t: &Table) -> Vec<Row> {
    t.variables
        .iter()
        .enumerate()
        .map(|(vr, v)| {
            let (unit, start) = unit_and_start(t, v);
            Row {
                name: v.name.clone(),
                value_reference: vr as u32,
                shape: String::new(),
                causality: format!("{:?}", v.causality).to_lowercase(),
                variability: v.variability.name(),
                unit,
                start,
                description: v.description.clone(),
            }
        })
        .collect()
}

/// FMI 3.0: `time`, then one row per array, its starts row-major.
fn fmi3_rows(t: &Table) -> Vec<Row> {
    let time = Row {
        name: "time".into(),
        value_reference: TIME_REFERENCE,
        shape: String::new(),
        causality: "independent".into(),
        variability: "continuous",
        unit: "s",
        start: String::new(),
        description: "Simulation time".into(),
    };
    let groups = t.groups.iter().enumerate().map(|(k, g)| {
        let v = &t.variables[g.first as usize];
        let (unit, _) = unit_and_start(t, v);
        let starts: Vec<String> = g
            .scalars()
            .map(|vr| unit_and_start(t, &t.variables[vr as usize]).1)
            .collect();
        Row {
            name: g.name.clone(),
            value_reference: Table::group_reference(k),
            shape: g
                .shape
                .iter()
                .map(usize::to_string)
                .collect::<Vec<_>>()
                .join("x"),
            causality: format!("{:?}", v.causality).to_lowercase(),
            variability: v.variability.name(),
            unit,
            start: if starts.iter().all(String::is_empty) {
                String::new()
            } else {
                starts.join(" ")
            },
            description: g.description.clone(),
        }
    });
    std::iter::once(time).chain(groups).collect()
}

/// documentation/index.html: what the FMU does, its variables, an example.
pub fn documentation(t: &Table, version: FmiVersion) -> String {
    let rows: String = match version {
        FmiVersion::Fmi2 => fmi2_rows(t),
        FmiVersion::Fmi3 => fmi3_rows(t),
    }
    .iter()
    .map(|r| {
        format!(
            "<tr><td><code>{}</code></td><td>{}</td>{}<td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td></tr>\n",
            html_escape(&r.name),
            r.value_reference,
            // FMI 2.0 has scalars only: no dimensions column
            match version {
                FmiVersion::Fmi2 => String::new(),
                FmiVersion::Fmi3 => format!("<td>{}</td>", r.shape),
            },
            r.causality,
            r.variability,
            html_escape(r.unit),
            html_escape(&r.start),
            html_escape(&r.description)
        )
    })
    .collect();
    let id = &t.model_identifier;
    // enumerations: fmpy's start_values take the integer code, so list them
    let mut codes = String::new();
    for v in &t.variables {
        if let Kind::Enumeration { type_index, .. } = v.kind {
            let e = &t.enums[type_index];
            let items: Vec<String> = e
                .items
                .iter()
                .enumerate()
                .map(|(k, (name, desc))| {
                    format!(
                        "<li><code>{}</code> = <code>{}</code>: {}</li>",
                        k + 1,
                        html_escape(name),
                        html_escape(desc)
                    )
                })
                .collect();
            codes.push_str(&format!(
                "<p><code>{}</code> ({}):</p><ul>{}</ul>\n",
                html_escape(&v.name),
                html_escape(e.name),
                items.join("")
            ));
        }
    }
    if !codes.is_empty() {
        codes = format!(
            "<h2>Enumeration codes</h2>\n<p>Set these with their integer code (fmpy: <code>start_values={{\"name\": code}}</code>); \
             a code outside the list is refused with a message that lists the valid ones.</p>\n{codes}"
        );
    }
    format!(
        r#"<!DOCTYPE html>
<html lang="en"><head><meta charset="utf-8"><title>{id}</title>
<style>body{{font-family:sans-serif;max-width:70em;margin:2em auto}}table{{border-collapse:collapse}}td,th{{border:1px solid #ccc;padding:2px 6px;text-align:left}}</style>
</head><body>
<h1>{id}</h1>
<p>{desc}</p>
<p>FMI {fmi} Co-Simulation, part of <b>tank-impedance</b> {version}. Three FMUs work together:
<code>ImpedanceScenario</code> feeds <code>TankImpedanceController</code> the desired trajectory
(<code>x_d</code>, <code>v_d</code>, <code>a_d</code>), the external force <code>F_ext</code> and the
time-varying parts of the desired impedance (<code>Lambda_v</code>, <code>D_v</code>, <code>K_v</code>;
the controller adds them to its constant parameters <code>Lambda_c</code>, <code>D_c</code>,
<code>K_c</code>, eq. 22, so left unconnected or grounded they give the constant impedance). The
controller's force <code>F_tau</code> drives <code>ImpedancePlant</code>, whose <code>x</code>,
<code>v</code> go back to the controller.
For the Franka Emika Panda, <code>PandaJoints</code> (joint space, with <code>TankImpedanceController7</code>
and <code>ImpedanceScenario7</code>) or <code>PandaCartesian</code> (the flange, with the N = 3 models) takes
the plant's place: set the controller's <code>robot_model</code> to <code>inputs</code> and connect the arm's
<code>M</code>, <code>C</code>, <code>g</code> (or <code>Lambda_p</code>, <code>mu_p</code>, <code>F_g_p</code>) to
<code>Lambda_m</code>, <code>mu_m</code>, <code>F_g</code>, its <code>q</code>, <code>dq</code> (or <code>p</code>,
<code>dp</code>) to <code>x</code>, <code>v</code>, and the sensed force (<code>PandaCartesian</code>'s
<code>F_contact</code> with a table) to <code>F_ext</code>. The repository's
<code>PandaJointExperiment.ssp</code> and <code>PandaCartesianExperiment.ssp</code> hold that wiring.
The pose controller <code>TankImpedancePose</code> reads <code>PandaJoints</code>' <code>q</code>, <code>dq</code>,
<code>p</code>, <code>R</code>, <code>J</code>, <code>M</code>, <code>C</code>, <code>g</code> and gives its
<code>tau</code>; <code>PandaPoseExperiment.ssp</code> wires the two with <code>PoseScenario</code>, the reference.
Inputs are held over each communication step; outputs at a communication point describe that
point (the controller's <code>F_tau</code> depends directly on its inputs, so read it after setting them).
Variable step sizes, FMU state get/set/serialize and several instances per process are supported.</p>
<h2>Example (Python, fmpy)</h2>
<pre>from fmpy import simulate_fmu
result = simulate_fmu("{id}.fmu", stop_time=10.0, output_interval=1e-3)
print(result.dtype.names)</pre>
<p>The repository's <code>examples/paper_scenarios.py</code> couples all three FMUs in a scripted master
and reproduces the paper's figures.</p>
{codes}<h2>Variables</h2>
<table><tr><th>name</th><th>value reference</th>{dimensions}<th>causality</th><th>variability</th><th>unit</th><th>start</th><th>description</th></tr>
{rows}</table>
</body></html>
"#,
        desc = html_escape(&t.description),
        version = env!("CARGO_PKG_VERSION"),
        fmi = version.number(),
        dimensions = match version {
            FmiVersion::Fmi2 => "",
            FmiVersion::Fmi3 => "<th>dimensions</th>",
        },
    )
}
