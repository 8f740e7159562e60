//! A protected tyre FMU of a supplier's own tyre (`export --subsystem tire --tire FILE --protect`): unzipped, no
//! file holds the tyre file's key names or, binaries included, its coefficient values as the file writes them; its parameters are the exposed ones only
//! (a key not exposed is no variable, its value reference refused like any unknown one); through the `fmi`
//! importer it gives bitwise the outputs of the unprotected FMU; an altered byte of its packed data is refused at
//! instantiation.

#[path = "common/cli.rs"]
mod common_cli;
#[path = "common/fmu_files.rs"]
mod common_fmu_files;
use common_cli::{scratch_in, wheelload};
use common_fmu_files::files;
use fmi::fmi2::import::Fmi2Import;
use fmi::fmi2::instance::{CoSimulation, Common};
use fmi::traits::{FmiImport, FmiInstance};
use std::io::Write;
use std::path::Path;

fn export(dir: &Path, name: &str, extra: &[&str]) -> std::path::PathBuf {
    let out = dir.join(name);
    let o = wheelload().args(["export", "--subsystem", "tire", "--corner", "FL"]).args(extra).arg("--out").arg(&out).output().unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    out
}

/// The key names of a `.tir` (`NAME = value` lines) and its values as written, those long enough (six characters
/// or more, e.g. `-0.0101`) not to occur by chance in an XML or a binary.
fn tir_names_and_values(text: &str) -> (Vec<String>, Vec<String>) {
    let (mut names, mut values) = (Vec::new(), Vec::new());
    for line in text.lines().map(|l| l.split('$').next().unwrap_or("").trim()) {
        let Some((k, v)) = line.split_once('=') else { continue };
        let (k, v) = (k.trim(), v.trim().trim_matches('\''));
        if k.len() >= 4 && k.chars().all(|c| c.is_ascii_uppercase() || c.is_ascii_digit() || c == '_') && v.parse::<f64>().is_ok() {
            names.push(k.to_string());
            if v.len() >= 6 && v.parse::<f64>().unwrap() != 0.0 {
                values.push(v.to_string());
            }
        }
    }
    (names, values)
}

/// A supplier's own tyre: Chrono's Sedan file with every decimal coefficient moved by a hundredth of a per cent
/// or more and written with seven significant digits, so that its values as written are its own (wheelload's
/// binaries embed their default tyre, which shares coefficients with the Sedan's).
fn suppliers_tyre(dir: &Path) -> std::path::PathBuf {
    let text = std::fs::read_to_string(Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/data/tir/Sedan_Pac02Tire.tir")).unwrap();
    let mut k = 0;
    let lines: Vec<String> = text
        .lines()
        .map(|line| {
            let (data, comment) = line.split_once('$').map_or((line, ""), |(d, c)| (d, c));
            let Some((key, value)) = data.split_once('=') else { return line.to_string() };
            let v = value.trim();
            match v.parse::<f64>() {
                Ok(x) if v.contains('.') && x != 0.0 && x.abs() < 1e4 => {
                    k += 1;
                    let moved = x * (1.0 + 1e-4 * (1 + k % 7) as f64);
                    format!("{key}= {moved:.7e} ${comment}")
                }
                _ => line.to_string(),
            }
        })
        .collect();
    let path = dir.join("supplier.tir");
    std::fs::write(&path, lines.join("\n")).unwrap();
    path
}

/// Outputs at every 1 ms step of an input sequence that moves every input.
fn run(fmu: &Path) -> Vec<Vec<f64>> {
    let import: Fmi2Import = fmi::import::from_path(fmu).unwrap();
    let vars: Vec<_> = import.model_description().get_model_variables().collect();
    let causality = |c: &str| vars.iter().filter(|v| format!("{:?}", v.causality) == c).collect::<Vec<_>>();
    let (inputs, outputs) = (causality("Input"), causality("Output"));
    let in_vrs: Vec<u32> = inputs.iter().map(|v| v.value_reference).collect();
    let out_vrs: Vec<u32> = outputs.iter().map(|v| v.value_reference).collect();
    let mut inst = import.instantiate_cs("protected", false, true).unwrap();
    FmiInstance::enter_initialization_mode(&mut inst, None, 0.0, None).unwrap();
    FmiInstance::exit_initialization_mode(&mut inst).unwrap();
    let mut start = vec![0.0; in_vrs.len()];
    inst.get_real(&in_vrs, &mut start).unwrap();
    let mut all = Vec::new();
    for k in 0..300 {
        let t = k as f64 * 1e-3;
        let u: Vec<f64> = start.iter().enumerate().map(|(j, s)| s + 0.002 * (7.0 * t + j as f64).sin() * s.abs().max(1.0)).collect();
        inst.set_real(&in_vrs, &u).unwrap();
        inst.do_step(t, 1e-3, true).unwrap();
        let mut y = vec![0.0; out_vrs.len()];
        inst.get_real(&out_vrs, &mut y).unwrap();
        all.push(y);
    }
    all
}

#[test]
fn a_protected_tyre_hides_its_data_exposes_its_scales_and_gives_the_same_outputs() {
    let dir = scratch_in("protected", "tyre");
    let tir = suppliers_tyre(&dir);
    let tir_arg = tir.to_str().unwrap();
    let open = export(&dir, "open.fmu", &["--tire", tir_arg]);
    let protected = export(&dir, "protected.fmu", &["--tire", tir_arg, "--protect"]);
    let packed = files(&protected);
    let names: Vec<&str> = packed.iter().map(|(n, _)| n.as_str()).collect();
    assert!(names.iter().filter(|n| n.starts_with("resources/")).eq(["resources/data.bin"].iter()), "one opaque resource: {names:?}");
    let (keys, values) = tir_names_and_values(&std::fs::read_to_string(&tir).unwrap());
    assert!(keys.len() > 80 && values.len() > 60, "{} keys, {} values", keys.len(), values.len());
    // The search finds them where they are: in the unprotected FMU's resources.
    let in_open = files(&open).into_iter().find(|(n, _)| n == "resources/tire.tir").map(|(_, b)| String::from_utf8(b).unwrap()).unwrap();
    assert!(keys.iter().all(|k| in_open.contains(k.as_str())) && values.iter().all(|v| in_open.contains(v.as_str())));
    for (name, bytes) in &packed {
        let text = String::from_utf8_lossy(bytes);
        // The tyre model in the binary knows the format's key names (any MF reader does); the file's are nowhere
        // else.
        if !name.starts_with("binaries/") {
            for k in &keys {
                assert!(!text.contains(k.as_str()), "{name} holds the key {k}");
            }
        }
        for v in &values {
            assert!(!text.contains(v.as_str()), "{name} holds the value {v} as the tyre file writes it");
        }
    }
    // Only the calibration scales are parameters (and the FMU's own start).
    let xml = String::from_utf8(packed.iter().find(|(n, _)| n == "modelDescription.xml").unwrap().1.clone()).unwrap();
    let params: Vec<&str> = xml
        .split("<ScalarVariable ")
        .filter(|s| s.contains("causality=\"parameter\""))
        .map(|s| s.split('"').nth(1).unwrap())
        .filter(|n| !n.starts_with("fmu."))
        .collect();
    assert_eq!(params, ["tire.rolling_radius_ratio", "tire.vertical_damping_scale", "tire.vertical_stiffness_scale", "effects.tire_relaxation.amplitude"]);
    // Bitwise the unprotected FMU's outputs.
    let (a, b) = (run(&open), run(&protected));
    for (k, (x, y)) in a.iter().zip(&b).enumerate() {
        assert!(x.iter().zip(y).all(|(p, q)| p.to_bits() == q.to_bits()), "step {k}: {x:?} against {y:?}");
    }
    // A key that is not exposed is no variable: its value reference in the open FMU is refused here (beyond the
    // protected FMU's variables).
    let import: Fmi2Import = fmi::import::from_path(&protected).unwrap();
    let n = import.model_description().get_model_variables().count() as u32;
    let mut inst = import.instantiate_cs("unknown", false, true).unwrap();
    assert!(inst.set_real(&[n + 3], &[1.0]).is_err(), "an unknown value reference");
    assert!(import.model_description().model_variable_by_name("tire.low_speed").is_err(), "a key not exposed is no variable");
}

#[test]
fn an_altered_byte_of_the_packed_data_is_refused_at_instantiation() {
    let dir = scratch_in("protected", "altered");
    let protected = export(&dir, "protected.fmu", &["--protect", "--expose", "tire.low_speed"]);
    let altered = dir.join("altered.fmu");
    let mut zout = zip::ZipWriter::new(std::fs::File::create(&altered).unwrap());
    for (name, mut bytes) in files(&protected) {
        if name == "resources/data.bin" {
            let k = bytes.len() / 2;
            bytes[k] ^= 0x20;
        }
        zout.start_file(name, zip::write::SimpleFileOptions::default()).unwrap();
        zout.write_all(&bytes).unwrap();
    }
    zout.finish().unwrap();
    let import: Fmi2Import = fmi::import::from_path(&protected).unwrap();
    assert!(import.model_description().model_variable_by_name("tire.low_speed").is_ok(), "--expose names the parameters");
    assert!(import.instantiate_cs("intact", false, true).is_ok());
    let import: Fmi2Import = fmi::import::from_path(&altered).unwrap();
    assert!(import.instantiate_cs("altered", false, true).is_err(), "fmi2Instantiate must return NULL");
    // An exposed key must be one of the tyre's.
    let o = wheelload()
        .args(["export", "--subsystem", "tire", "--corner", "FL", "--protect", "--expose", "body.mass", "--out"])
        .arg(dir.join("x.fmu"))
        .output()
        .unwrap();
    assert!(!o.status.success() && String::from_utf8_lossy(&o.stderr).contains("body.mass") && !dir.join("x.fmu").exists());
}
