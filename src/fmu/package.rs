//! Writes an FMU: modelDescription.xml, the binary under binaries/<platform>/<modelIdentifier>.so, the
//! resources, and documentation/index.html (from the template in `fmu/`). The zip is written to a temporary
//! file and renamed, so a failed export leaves no partial FMU.

use crate::fmi::model::{Causality, Variable};
use crate::fmu::error::FmuError;
use crate::fmu::model_description::{self, Description};
use crate::fmu::resources::ResourceFiles;
use std::io::Write;
use std::path::{Path, PathBuf};

const DOC_TEMPLATE: &str = include_str!("../../fmu/documentation.html");
const USE_VEHICLE: &str = include_str!("../../fmu/use_vehicle.html");
const USE_SUBSYSTEM: &str = include_str!("../../fmu/use_subsystem.html");
pub const MODEL_IDENTIFIER: &str = "wheelload";

/// What an export produced.
pub struct Exported {
    pub path: PathBuf,
    pub guid: String,
    pub n_variables: usize,
    pub model_description: String,
    pub variables: Vec<Variable>,
}

/// The platform folder of this build, as FMI 2.0 names it.
pub fn platform() -> &'static str {
    if cfg!(target_os = "windows") {
        "win64"
    } else if cfg!(target_os = "macos") {
        "darwin64"
    } else {
        "linux64"
    }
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
    let dir = std::env::temp_dir();
    let model = files.model(&dir)?;
    let vars = model.variables().to_vec();
    let guid = files.guid(&vars);
    let d = Description {
        model_name: name,
        model_identifier: MODEL_IDENTIFIER,
        description,
        guid: &guid,
        stop_time: 10.0,
        step_size: step,
        can_interpolate_inputs: model.can_interpolate_inputs(),
    };
    let xml = model_description::write(&d, &vars)?;
    Ok((xml, guid, vars.len(), vars))
}

/// Writes `out` (an .fmu) from resources and the FMU binary (the crate's cdylib).
pub fn write_fmu(files: &ResourceFiles, name: &str, description: &str, step: f64, binary: &Path, out: &Path) -> Result<Exported, FmuError> {
    let (xml, guid, n, vars) = describe(files, name, description, step)?;
    let so = std::fs::read(binary).map_err(|e| FmuError::Binary(format!("FMU binary {}: {e} (build it with `cargo build --release`)", binary.display())))?;
    let suffix = if cfg!(target_os = "windows") {
        "dll"
    } else if cfg!(target_os = "macos") {
        "dylib"
    } else {
        "so"
    };
    let mut entries: Vec<(String, &[u8])> =
        vec![("modelDescription.xml".into(), xml.as_bytes()), (format!("binaries/{}/{MODEL_IDENTIFIER}.{suffix}", platform()), &so)];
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

/// Where the FMU binary (the crate's cdylib) is: `$WHEELLOAD_FMU_BINARY`, else next to the running executable
/// (or one level up, for test executables in target/<profile>/deps).
pub fn find_binary() -> Result<PathBuf, FmuError> {
    if let Ok(p) = std::env::var("WHEELLOAD_FMU_BINARY") {
        return Ok(PathBuf::from(p));
    }
    let name = if cfg!(target_os = "windows") {
        "wheelload.dll"
    } else if cfg!(target_os = "macos") {
        "libwheelload.dylib"
    } else {
        "libwheelload.so"
    };
    let exe = std::env::current_exe().map_err(|e| FmuError::Binary(format!("the running executable: {e}")))?;
    let mut dir = exe.parent().map(Path::to_path_buf);
    for _ in 0..2 {
        if let Some(d) = &dir {
            for p in [d.join(name), d.join("deps").join(name)] {
                if p.is_file() {
                    return Ok(p);
                }
            }
            dir = d.parent().map(Path::to_path_buf);
        }
    }
    Err(FmuError::Binary(format!(
        "cannot find the FMU binary {name} next to {}: build with `cargo build --release` or set WHEELLOAD_FMU_BINARY",
        exe.display()
    )))
}
