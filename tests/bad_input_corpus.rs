//! The corpus of bad inputs in tests/bad_inputs/ (one small file per class of defect, with what its error must
//! say in expected.toml), each run through every command that reads that kind of file: the command exits
//! non-zero, its error names the corpus file and the field or line, it leaves no output (nor a temporary file)
//! behind, and the input is byte for byte as it was.

#[path = "common/cli.rs"]
mod common_cli;
use common_cli::{scratch_in, wheelload};
use std::path::{Path, PathBuf};

fn corpus() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/bad_inputs")
}

/// The commands that read a file of `kind`, each as arguments with `{in}` for the file to give and `{out}` for an
/// output path. A tyre or a road reaches a command through a vehicle or a manoeuvre file that names it.
fn commands(kind: &str) -> Vec<Vec<&'static str>> {
    let vehicle = vec![
        vec!["simulate", "--vehicle", "{in}", "--maneuver", "ride_bump", "--quiet", "--out", "{out}"],
        vec!["export", "--vehicle", "{in}", "--out", "{out}"],
        vec!["study", "--vehicle", "{in}", "--maneuver", "study_cleat", "--effects", "strut_friction", "--out", "{out}"],
        vec!["rig", "tire_rig", "--vehicle", "{in}", "--program", "vertical", "--out", "{out}"],
        vec!["params", "--vehicle", "{in}"],
    ];
    let maneuver = vec![
        vec!["simulate", "--maneuver", "{in}", "--quiet", "--out", "{out}"],
        vec!["export", "--road-from", "{in}", "--out", "{out}"],
        vec!["study", "--maneuver", "{in}", "--effects", "strut_friction", "--out", "{out}"],
    ];
    match kind {
        "vehicle" | "tire" => vehicle,
        "maneuver" | "crg" => maneuver,
        "experiment" => vec![
            vec!["compare", "{in}", "--json", "{out}"],
            vec!["diagnose", "{in}", "--json", "{out}"],
            vec!["fit", "{in}", "--add", "strut_friction", "--out", "{out}"],
            vec!["report", "{in}", "--out", "{out}"],
        ],
        _ => panic!("no commands for {kind}"),
    }
}

/// The file a command is given for corpus file `file` of `kind`: the file itself, or a vehicle or manoeuvre file in
/// `dir` that names it.
fn given(kind: &str, file: &Path, dir: &Path) -> PathBuf {
    let wrapper = |name: &str, text: String| {
        let p = dir.join(name);
        std::fs::write(&p, text).unwrap();
        p
    };
    match kind {
        "tire" => wrapper("car.toml", format!("[tire]\nfile = {:?}\n", file.to_str().unwrap())),
        "crg" => {
            wrapper("road.toml", format!("name = \"crg\"\nduration = 1.0\ninitial_speed = 10.0\n[road]\nkind = \"crg\"\nfile = {:?}\n", file.to_str().unwrap()))
        }
        _ => file.to_path_buf(),
    }
}

#[test]
fn every_bad_input_is_refused_by_every_command_that_reads_it() {
    let expected: toml::Table = toml::from_str(&std::fs::read_to_string(corpus().join("expected.toml")).unwrap()).unwrap();
    let mut runs = 0;
    let mut failures = Vec::new();
    for (kind, files) in &expected {
        for (name, said) in files.as_table().unwrap() {
            let file = corpus().join(kind).join(name);
            let before = std::fs::read(&file).unwrap_or_else(|e| panic!("{}: {e}", file.display()));
            let said = said.as_str().unwrap();
            for args in commands(kind) {
                let dir = scratch_in("corpus", &format!("{kind}-{name}-{}", args[0]));
                let input = given(kind, &file, &dir);
                let out = dir.join(if args[0] == "export" { "out.fmu" } else { "out.file" });
                let argv: Vec<String> = args.iter().map(|a| a.replace("{in}", input.to_str().unwrap()).replace("{out}", out.to_str().unwrap())).collect();
                let o = wheelload().args(&argv).output().unwrap();
                let err = String::from_utf8_lossy(&o.stderr);
                let what = format!("{kind}/{name} through `{}`", args[0]);
                // Named by its stem: an experiment's error may name its measurement file (`x.csv` of `x.toml`).
                let stem = file.file_stem().unwrap().to_str().unwrap();
                let left: Vec<_> = std::fs::read_dir(&dir).unwrap().map(|e| e.unwrap().file_name()).filter(|n| *n != *input.file_name().unwrap()).collect();
                if o.status.success() {
                    failures.push(format!("{what}: exit 0\n{err}"));
                } else if !(err.contains(stem) && err.contains(said)) {
                    failures.push(format!("{what}: the error does not name the file and `{said}`:\n{err}"));
                } else if !left.is_empty() {
                    failures.push(format!("{what}: left {left:?}"));
                } else if std::fs::read(&file).unwrap() != before {
                    failures.push(format!("{what}: changed its input"));
                }
                let _ = std::fs::remove_dir_all(&dir);
                runs += 1;
            }
        }
    }
    assert!(failures.is_empty(), "{} of {runs} runs failed:\n\n{}", failures.len(), failures.join("\n"));
    println!("{runs} runs of the bad-input corpus, each refused with its file and cause named");
}
