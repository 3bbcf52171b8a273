//! `documentation/index.html`: what the FMU does, its variables, its
//! enumeration codes, an example.

use tank_impedance::fmi::{Causality, Kind, Table, Variability};

fn html_escape(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
}

/// documentation/index.html: what the FMU does, its variables, an example.
pub fn documentation(t: &Table) -> String {
    let mut rows = String::new();
    for (vr, v) in t.variables.iter().enumerate() {
        let (unit, start) = match &v.kind {
            Kind::Real { unit, start, .. } => (
                unit.unwrap_or(""),
                if v.causality == Causality::Output {
                    String::new()
                } else {
                    format!("{start}")
                },
            ),
            Kind::Integer { start, .. } => ("", start.to_string()),
            Kind::Enumeration { type_index, start } => {
                let e = &t.enums[*type_index];
                (
                    "",
                    format!(
                        "{} ({})",
                        start,
                        e.items.get(*start as usize - 1).map(|i| i.0).unwrap_or("?")
                    ),
                )
            }
        };
        let causality = format!("{:?}", v.causality).to_lowercase();
        let variability = match v.variability {
            Variability::Fixed => "fixed",
            Variability::Tunable => "tunable",
            Variability::Discrete => "discrete",
            Variability::Continuous => "continuous",
        };
        rows.push_str(&format!(
            "<tr><td><code>{}</code></td><td>{vr}</td><td>{causality}</td><td>{variability}</td><td>{}</td><td>{}</td><td>{}</td></tr>\n",
            html_escape(&v.name),
            html_escape(unit),
            html_escape(&start),
            html_escape(&v.description)
        ));
    }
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
<p>FMI 2.0 Co-Simulation, part of <b>tank-impedance</b> {version}. Three FMUs work together:
<code>ImpedanceScenario</code> feeds <code>TankImpedanceController</code> the desired trajectory
(<code>x_d</code>, <code>v_d</code>, <code>a_d</code>), the external force <code>F_ext</code> and the
time-varying parts of the desired impedance (<code>Lambda_v</code>, <code>D_v</code>, <code>K_v</code>;
the controller adds them to its constant parameters <code>Lambda_c</code>, <code>D_c</code>,
<code>K_c</code>, eq. 22, so left unconnected or grounded they give the constant impedance). The
controller's force <code>F_tau</code> drives <code>ImpedancePlant</code>, whose <code>x</code>,
<code>v</code> go back to the controller.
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
<table><tr><th>name</th><th>value reference</th><th>causality</th><th>variability</th><th>unit</th><th>start</th><th>description</th></tr>
{rows}</table>
</body></html>
"#,
        desc = html_escape(&t.description),
        version = env!("CARGO_PKG_VERSION"),
    )
}
