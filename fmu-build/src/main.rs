//! Packaging: builds the shared library in release mode, writes every model's
//! modelDescription.xml from its variable table, and zips `dist/<id>.fmu`.
//!
//! `cargo run -p fmu-build --release -- --out dist`
//! `cargo run -p fmu-build -- --xml-only modelDescription` (regenerate the committed XML)

use clap::Parser;
use std::io::Write;
use std::path::{Path, PathBuf};
use std::process::{Command, ExitCode};
use tank_impedance::fmi::{
    model_description, model_description_generated_at, Causality, Kind, Table, Variability,
};
use tank_impedance::models::FACTORIES;
use zip::write::SimpleFileOptions;

#[derive(Parser)]
#[command(about = "Build the tank-impedance FMUs")]
struct Args {
    /// Where the .fmu files go.
    #[arg(long, default_value = "dist")]
    out: PathBuf,
    /// Only write <id>.xml for every model into this folder (no build, no zip).
    #[arg(long)]
    xml_only: Option<PathBuf>,
    /// Use the already-built library instead of running cargo build.
    #[arg(long)]
    no_build: bool,
}

fn workspace_root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .parent()
        .expect("fmu-build lives in the workspace")
        .to_path_buf()
}

fn build_library(root: &Path) -> Result<PathBuf, String> {
    let cargo = std::env::var("CARGO").unwrap_or_else(|_| "cargo".into());
    let status = Command::new(cargo)
        .args(["build", "--release", "--locked", "-p", "tank-impedance"])
        .current_dir(root)
        .status()
        .map_err(|e| format!("cannot run cargo: {e}"))?;
    if !status.success() {
        return Err(format!("cargo build failed ({status})"));
    }
    library_path(root)
}

fn library_path(root: &Path) -> Result<PathBuf, String> {
    let target = std::env::var_os("CARGO_TARGET_DIR")
        .map(PathBuf::from)
        .unwrap_or_else(|| root.join("target"));
    let lib = target.join("release").join("libtank_impedance.so");
    if lib.is_file() {
        Ok(lib)
    } else {
        Err(format!(
            "{} not found (build it, or drop --no-build)",
            lib.display()
        ))
    }
}

fn html_escape(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
}

/// documentation/index.html: what the FMU does, its variables, an example.
fn documentation(t: &Table) -> String {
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

/// When the sources were made: `SOURCE_DATE_EPOCH` if set (the reproducible-
/// builds convention), else the commit time of `HEAD`, else none. Never the
/// wall clock, so that building one commit twice gives the same bytes.
fn source_time(root: &Path) -> Result<Option<String>, String> {
    let epoch = match std::env::var("SOURCE_DATE_EPOCH") {
        Ok(s) => Some(
            s.trim()
                .parse::<i64>()
                .map_err(|e| format!("SOURCE_DATE_EPOCH = {s:?}: {e}"))?,
        ),
        Err(_) => Command::new("git")
            .args(["log", "-1", "--format=%ct"])
            .current_dir(root)
            .output()
            .ok()
            .filter(|o| o.status.success())
            .and_then(|o| {
                String::from_utf8_lossy(&o.stdout)
                    .trim()
                    .parse::<i64>()
                    .ok()
            }),
    };
    let Some(epoch) = epoch else { return Ok(None) };
    let when = time::OffsetDateTime::from_unix_timestamp(epoch)
        .map_err(|e| format!("time {epoch}: {e}"))?;
    let format =
        time::macros::format_description!("[year]-[month]-[day]T[hour]:[minute]:[second]Z");
    when.format(&format).map(Some).map_err(|e| e.to_string())
}

/// `model.png`, the icon tools show on the FMU's block (FMI 2.0, 2.3): an
/// energy tank, partly filled, over a spring and a damper between two walls.
fn icon() -> Vec<u8> {
    const W: usize = 128;
    let mut px = vec![[255u8, 255, 255, 0]; W * W];
    let mut put = |x: i32, y: i32, c: [u8; 4]| {
        if (0..W as i32).contains(&x) && (0..W as i32).contains(&y) {
            px[y as usize * W + x as usize] = c;
        }
    };
    let (ink, water, paper) = ([40, 48, 64, 255], [52, 120, 220, 255], [250, 250, 252, 255]);
    // the card
    for y in 4..124 {
        for x in 4..124 {
            put(x, y, paper);
        }
    }
    // the tank: an outline, two thirds full
    for y in 12..64 {
        for x in 40..88 {
            if !(43..85).contains(&x) || y >= 61 {
                put(x, y, ink);
            } else if y >= 30 {
                put(x, y, water);
            }
        }
    }
    // two walls, a spring (zigzag) above and a damper (piston) below
    for y in 76..120 {
        for x in [12, 13, 14, 113, 114, 115] {
            put(x, y, ink);
        }
    }
    for x in 15..113 {
        let y = 84 + ((x - 15i32) % 12 - 6).abs() - 3;
        put(x, y, ink);
        put(x, y + 1, ink);
    }
    for x in (15..60).chain(89..113) {
        put(x, 108, ink);
        put(x, 109, ink);
    }
    for y in 100..118 {
        put(60, y, ink);
        put(61, y, ink);
    }
    for x in 56..90 {
        put(x, 99, ink);
        put(x, 118, ink);
    }
    for y in 99..119 {
        put(89, y, ink);
    }
    let mut bytes = Vec::new();
    {
        let mut enc = png::Encoder::new(&mut bytes, W as u32, W as u32);
        enc.set_color(png::ColorType::Rgba);
        enc.set_depth(png::BitDepth::Eight);
        let mut w = enc.write_header().expect("a PNG header");
        w.write_image_data(&px.concat()).expect("the icon's pixels");
    }
    bytes
}

/// What every FMU of one build shares: the library, the icon, the source time.
struct Shared<'a> {
    lib: &'a [u8],
    icon: &'a [u8],
    generated: Option<&'a str>,
}

fn write_fmu(out: &Path, t: &Table, shared: &Shared) -> Result<PathBuf, String> {
    let path = out.join(format!("{}.fmu", t.model_identifier));
    let file = std::fs::File::create(&path).map_err(|e| format!("{}: {e}", path.display()))?;
    let mut zip = zip::ZipWriter::new(file);
    let opts = SimpleFileOptions::default().compression_method(zip::CompressionMethod::Deflated);
    let (xml, doc) = (
        model_description_generated_at(t, shared.generated),
        documentation(t),
    );
    let entries: [(String, &[u8]); 4] = [
        ("modelDescription.xml".into(), xml.as_bytes()),
        ("model.png".into(), shared.icon),
        (
            format!("binaries/linux64/{}.so", t.model_identifier),
            shared.lib,
        ),
        ("documentation/index.html".into(), doc.as_bytes()),
    ];
    for (name, bytes) in entries {
        zip.start_file(name.as_str(), opts)
            .map_err(|e| e.to_string())?;
        zip.write_all(bytes).map_err(|e| e.to_string())?;
    }
    zip.finish().map_err(|e| e.to_string())?;
    Ok(path)
}

fn run(args: Args) -> Result<(), String> {
    if let Some(dir) = args.xml_only {
        std::fs::create_dir_all(&dir).map_err(|e| format!("{}: {e}", dir.display()))?;
        for f in FACTORIES {
            let t = (f.table)();
            let path = dir.join(format!("{}.xml", t.model_identifier));
            std::fs::write(&path, model_description(&t))
                .map_err(|e| format!("{}: {e}", path.display()))?;
            println!("wrote {}", path.display());
        }
        return Ok(());
    }
    let root = workspace_root();
    let lib_path = if args.no_build {
        library_path(&root)?
    } else {
        build_library(&root)?
    };
    let lib = std::fs::read(&lib_path).map_err(|e| format!("{}: {e}", lib_path.display()))?;
    std::fs::create_dir_all(&args.out).map_err(|e| format!("{}: {e}", args.out.display()))?;
    let generated = source_time(&root)?;
    let icon = icon();
    let shared = Shared {
        lib: &lib,
        icon: &icon,
        generated: generated.as_deref(),
    };
    for f in FACTORIES {
        let t = (f.table)();
        let path = write_fmu(&args.out, &t, &shared)?;
        println!("wrote {}", path.display());
    }
    Ok(())
}

fn main() -> ExitCode {
    match run(Args::parse()) {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("fmu-build: {e}");
            ExitCode::FAILURE
        }
    }
}
