//! One `.fmu` archive: the XML, the icon, the documentation and one binary per
//! platform, in a fixed order with zip's fixed timestamps (1980-01-01), so
//! that one commit always gives the same bytes.

use crate::documentation::documentation;
use crate::platforms::Binary;
use fmi_layer::{xml, Table};
use std::io::Write;
use std::path::{Path, PathBuf};
use std::process::Command;
use zip::write::SimpleFileOptions;

/// When the sources were made: `SOURCE_DATE_EPOCH` if set (the reproducible-
/// builds convention), else the commit time of `HEAD`, else none. Never the
/// wall clock, so that building one commit twice gives the same bytes.
pub fn source_time(root: &Path) -> Result<Option<String>, String> {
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

/// The FMI versions an FMU can be written for.
#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
pub enum FmiVersion {
    #[value(name = "2")]
    Fmi2,
    #[value(name = "3")]
    Fmi3,
}

impl FmiVersion {
    /// `2.0`, `3.0`.
    pub fn number(self) -> &'static str {
        match self {
            FmiVersion::Fmi2 => "2.0",
            FmiVersion::Fmi3 => "3.0",
        }
    }

    /// The committed / generated modelDescription.xml of `t` in this version.
    pub fn model_description(self, t: &Table, generated: Option<&str>) -> String {
        match self {
            FmiVersion::Fmi2 => xml::fmi2::model_description_generated_at(t, generated),
            FmiVersion::Fmi3 => xml::fmi3::model_description_generated_at(t, generated),
        }
    }
}

/// What every FMU of one build and version shares: the library, the icon,
/// the source time.
pub struct Shared<'a> {
    pub version: FmiVersion,
    /// One library per `binaries/<folder>`, in the order they are zipped.
    pub binaries: &'a [Binary],
    pub icon: &'a [u8],
    pub generated: Option<&'a str>,
}

pub fn write_fmu(out: &Path, t: &Table, shared: &Shared) -> Result<PathBuf, String> {
    let path = out.join(format!("{}.fmu", t.model_identifier));
    let file = std::fs::File::create(&path).map_err(|e| format!("{}: {e}", path.display()))?;
    let mut zip = zip::ZipWriter::new(file);
    let opts = SimpleFileOptions::default().compression_method(zip::CompressionMethod::Deflated);
    let (xml, doc) = (
        shared.version.model_description(t, shared.generated),
        documentation(t, shared.version),
    );
    let mut entries: Vec<(String, &[u8])> = vec![
        ("modelDescription.xml".into(), xml.as_bytes()),
        ("model.png".into(), shared.icon),
    ];
    for b in shared.binaries {
        entries.push((
            format!(
                "binaries/{}/{}.{}",
                b.folder, t.model_identifier, b.extension
            ),
            &b.bytes,
        ));
    }
    entries.push(("documentation/index.html".into(), doc.as_bytes()));
    for (name, bytes) in entries {
        zip.start_file(name.as_str(), opts)
            .map_err(|e| e.to_string())?;
        zip.write_all(bytes).map_err(|e| e.to_string())?;
    }
    zip.finish().map_err(|e| e.to_string())?;
    Ok(path)
}
