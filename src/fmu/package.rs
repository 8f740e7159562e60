//! Writes an FMU: modelDescription.xml, the libraries under binaries/<platform>/<modelIdentifier>.<so|dll>, the
//! resources, and documentation/index.html (from the template in `fmu/`). The zip is written to a temporary
//! file and renamed, so a failed export leaves no partial FMU.

use crate::fmi::model::{Causality, Variable};
use crate::fmu::binaries::Binaries;
use crate::fmu::error::FmuError;
use crate::fmu::model_description::{self, Description};
use crate::fmu::resources::ResourceFiles;
use std::io::Write;
use std::path::{Path, PathBuf};

const DOC_TEMPLATE: &str = include_str!("../../fmu/documentation.html");
const USE_VEHICLE: &str = include_str!("../../fmu/use_vehicle.html");
const USE_SUBSYSTEM: &str = include_str!("../../fmu/use_subsystem.html");

/// What an export produced.
pub struct Exported {
    pub path: PathBuf,
    pub guid: String,
    pub n_variables: usize,
    pub model_description: String,
    pub variables: Vec<Variable>,
}

fn escape(s: &str) -> String {
    s.replace('&', "&amp;").replace('<', "&lt;").replace('>', "&gt;")
}

fn documentation(name: &str, description: &str, guid: &str, vars: &[Variable], kind: &str) -> String {
    let rows: String = vars
        .iter()
        .enumerate()
        .map(|(i, v)| {
            let c = match v.causality {
                Causality::Parameter => "parameter",
                Causality::Input => "input",
                Causality::Output => "output",
            };
            let start = v.start.map(|s| format!("{s}")).unwrap_or_default();
            format!(
                "<tr><td>{i}</td><td><code>{}</code></td><td>{c}</td><td>{}</td><td>{start}</td><td>{}</td></tr>\n",
                escape(&v.name),
                escape(&v.unit),
                escape(&v.description)
            )
        })
        .collect();
    DOC_TEMPLATE
        .replace("{{MODEL_NAME}}", &escape(name))
        .replace("{{DESCRIPTION}}", &escape(description))
        .replace("{{VERSION}}", env!("CARGO_PKG_VERSION"))
        .replace("{{GUID}}", guid)
        .replace("{{USE}}", &if kind == "vehicle" { USE_VEHICLE.to_string() } else { USE_SUBSYSTEM.replace("{{KIND}}", kind) })
        .replace("{{ROWS}}", &rows)
}

/// The model description of a set of resources (the XML the snapshot test compares).
pub fn describe(files: &ResourceFiles, name: &str, description: &str, step: f64) -> Result<(String, String, usize, Vec<Variable>), FmuError> {
    // The model is built here (its variables and declared dependencies), reading its road's files from its resources as the
    // importer will: they are unpacked into a directory of their own.
    static DESCRIBED: std::sync::atomic::AtomicUsize = std::sync::atomic::AtomicUsize::new(0);
    let n = DESCRIBED.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
    let dir = std::env::temp_dir().join(format!("wheelload-describe-{}-{n}", std::process::id()));
    std::fs::create_dir_all(&dir).map_err(|cause| FmuError::Io { path: dir.clone(), cause })?;
    let described = describe_in(files, name, description, step, &dir);
    let _ = std::fs::remove_dir_all(&dir);
    described
}

fn describe_in(files: &ResourceFiles, name: &str, description: &str, step: f64, dir: &Path) -> Result<(String, String, usize, Vec<Variable>), FmuError> {
    files.write_into(dir)?;
    let model = files.model(dir)?;
    let vars = model.variables().to_vec();
    let dependencies = crate::fmi::feedthrough::dependencies(model.as_ref()).map_err(FmuError::Feedthrough)?;
    let guid = files.guid(&vars);
    let d = Description {
        model_name: name,
        model_identifier: &files.model_identifier(),
        generated: &generation_time(),
        description,
        guid: &guid,
        stop_time: 10.0,
        step_size: step,
        can_interpolate_inputs: model.can_interpolate_inputs(),
        dependencies: dependencies.as_deref(),
    };
    let xml = model_description::write(&d, &vars)?;
    Ok((xml, guid, vars.len(), vars))
}

/// Now, or `$SOURCE_DATE_EPOCH` (seconds since 1970, the reproducible-builds convention) when it is set, as
/// xs:dateTime in UTC (`2026-12-18T04:40:00Z`).
fn generation_time() -> String {
    let fixed = std::env::var("SOURCE_DATE_EPOCH").ok().and_then(|s| s.trim().parse::<i64>().ok()).and_then(|t| chrono::DateTime::from_timestamp(t, 0));
    fixed.unwrap_or_else(chrono::Utc::now).to_rfc3339_opts(chrono::SecondsFormat::Secs, true)
}

/// Writes `out` (an .fmu) from resources and the FMU libraries (the crate's cdylib, one per platform found).
pub fn write_fmu(files: &ResourceFiles, name: &str, description: &str, step: f64, binaries: &Binaries, out: &Path) -> Result<Exported, FmuError> {
    let (xml, guid, n, vars) = describe(files, name, description, step)?;
    let mut entries: Vec<(String, &[u8])> = vec![("modelDescription.xml".into(), xml.as_bytes())];
    let id = files.model_identifier();
    for b in &binaries.found {
        entries.push((format!("binaries/{}/{id}.{}", b.platform.name, b.platform.extension), &b.bytes));
    }
    entries.extend(files.0.iter().map(|(fname, bytes)| (format!("resources/{fname}"), bytes.as_slice())));
    let doc = documentation(name, description, &guid, &vars, &files.kind());
    entries.push(("documentation/index.html".into(), doc.as_bytes()));
    write_zip_atomic(out, &entries)?;
    Ok(Exported { path: out.to_path_buf(), guid, n_variables: n, model_description: xml, variables: vars })
}

/// Writes a zip of `entries` (path in the archive, bytes) to `out` through a temporary file
/// (`crate::output::write_with`), so a failed write leaves no partial archive (FMUs and SSPs).
pub(crate) fn write_zip_atomic(out: &Path, entries: &[(String, &[u8])]) -> Result<(), FmuError> {
    let zip_err = |e: &dyn std::fmt::Display| FmuError::Zip { path: out.to_path_buf(), problem: e.to_string() };
    let mut archive = zip::ZipWriter::new(std::io::Cursor::new(Vec::new()));
    let opt = zip::write::SimpleFileOptions::default().compression_method(zip::CompressionMethod::Deflated);
    for (path, bytes) in entries {
        archive.start_file(path.as_str(), opt).map_err(|e| zip_err(&e))?;
        archive.write_all(bytes).map_err(|e| zip_err(&e))?;
    }
    let bytes = archive.finish().map_err(|e| zip_err(&e))?.into_inner();
    crate::output::write_with(out, |f| f.write_all(&bytes)).map_err(|cause| FmuError::Io { path: out.to_path_buf(), cause })
}
