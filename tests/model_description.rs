//! The committed modelDescription/*.xml are exactly what the variable tables
//! generate: any interface change shows up in review as a diff of those files.
//! Regenerate with `cargo run -p fmu-build -- --xml-only modelDescription`.

use tank_impedance::fmi::model_description;
use tank_impedance::models::FACTORIES;

#[test]
fn committed_model_descriptions_match_the_tables() {
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("modelDescription");
    let mut ids = Vec::new();
    for f in FACTORIES {
        let t = (f.table)();
        let path = dir.join(format!("{}.xml", t.model_identifier));
        let committed =
            std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
        assert!(
            committed == model_description(&t),
            "{} differs from what the table generates; regenerate with \
             `cargo run -p fmu-build -- --xml-only modelDescription` and review the diff",
            path.display()
        );
        ids.push(t.model_identifier);
    }
    let mut files: Vec<String> = std::fs::read_dir(&dir)
        .unwrap()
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

#[test]
fn guids_differ_between_models() {
    let guids: std::collections::BTreeSet<String> = FACTORIES
        .iter()
        .map(|f| tank_impedance::fmi::guid(&(f.table)()))
        .collect();
    assert_eq!(guids.len(), FACTORIES.len());
}
