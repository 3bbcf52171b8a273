//! The committed modelDescription/*.xml (FMI 2.0) and modelDescription/fmi3/*.xml
//! (FMI 3.0) are exactly what the variable tables generate: any interface
//! change shows up in review as a diff of those files.
//! So is docs/variables.md. Regenerate all of it with
//! `cargo run -p fmu-build -- --xml-only modelDescription`.

use fmi_layer::xml::{fmi2, fmi3};
use fmi_layer::Table;
use std::path::Path;
use tank_impedance_fmus::FACTORIES;

#[test]
fn committed_model_descriptions_match_the_tables() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("../modelDescription");
    committed_match(&root, fmi2::model_description);
    committed_match(&root.join("fmi3"), fmi3::model_description);
}

fn committed_match(dir: &Path, generate: fn(&Table) -> String) {
    let mut ids = Vec::new();
    for f in FACTORIES {
        let t = (f.table)();
        let path = dir.join(format!("{}.xml", t.model_identifier));
        let committed =
            std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
        assert!(
            committed == generate(&t),
            "{} differs from what the table generates; regenerate with \
             `cargo run -p fmu-build -- --xml-only modelDescription` and review the diff",
            path.display()
        );
        ids.push(t.model_identifier);
    }
    let mut files: Vec<String> = std::fs::read_dir(dir)
        .unwrap()
        .filter(|e| e.as_ref().unwrap().path().is_file())
        .map(|e| {
            e.unwrap()
                .file_name()
                .to_string_lossy()
                .trim_end_matches(".xml")
                .to_string()
        })
        .collect();
    files.sort();
    ids.sort();
    assert_eq!(files, ids, "one XML per model, no stale files");
}

/// docs/variables.md, generated from the same tables, is committed too.
#[test]
fn committed_variables_page_matches_the_tables() {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("../docs/variables.md");
    let committed =
        std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    assert!(
        committed == tank_impedance_fmus::variables::page(),
        "docs/variables.md differs from what the tables generate; regenerate with \
         `cargo run -p fmu-build -- --xml-only modelDescription` and review the diff"
    );
}

#[test]
fn guids_differ_between_models() {
    let guids: std::collections::BTreeSet<String> =
        FACTORIES.iter().map(|f| fmi2::guid(&(f.table)())).collect();
    assert_eq!(guids.len(), FACTORIES.len());
}

#[test]
fn instantiation_tokens_differ_between_models_and_from_the_guids() {
    let tokens: std::collections::BTreeSet<String> = FACTORIES
        .iter()
        .map(|f| fmi3::instantiation_token(&(f.table)()))
        .collect();
    assert_eq!(tokens.len(), FACTORIES.len());
    for f in FACTORIES {
        assert!(!tokens.contains(&fmi2::guid(&(f.table)())));
    }
}

/// FMI 3.0 declares each N-vector and N x N matrix once, as an array with the
/// elements' unit and bounds, and every scalar of the table in exactly one.
#[test]
fn fmi3_arrays_cover_every_scalar_once() {
    for f in FACTORIES {
        let t = (f.table)();
        let mut next = 0;
        for g in &t.groups {
            assert_eq!(g.first, next, "{} {}", t.model_identifier, g.name);
            next += g.len() as u32;
            assert!(!g.name.contains('['), "{}", g.name);
        }
        assert_eq!(next as usize, t.variables.len(), "{}", t.model_identifier);
    }
    let t = (FACTORIES[3].table)(); // TankImpedanceController3
    assert_eq!(t.model_identifier, "TankImpedanceController3");
    let xml = fmi3::model_description(&t);
    assert!(xml.contains(r#"<Float64 name="K_c" valueReference="#));
    let k_c = &xml[xml.find(r#"<Float64 name="K_c""#).unwrap()..];
    let k_c = &k_c[..k_c.find("</Float64>").unwrap()];
    // the unit comes with the declared type (docs/fmi3.md)
    assert!(k_c.contains(r#"declaredType="Stiffness""#), "{k_c}");
    assert!(xml.contains(r#"<Float64Type name="Stiffness" unit="N/m"/>"#));
    assert_eq!(k_c.matches(r#"<Dimension start="3"/>"#).count(), 2, "{k_c}");
}
