//! A command's outputs never replace one of its inputs nor each other, and a command that fails leaves nothing:
//! each case of the corpus below is run through the binary, and must exit non-zero with an error naming the
//! output, leave every input byte for byte as it was, and leave no output (nor a temporary file) behind.

#[path = "common/cli.rs"]
mod common_cli;
use common_cli::{scratch_in, wheelload, Scratch};
use std::path::{Path, PathBuf};
use std::process::Command;

fn scratch(name: &str) -> Scratch {
    scratch_in("outputs", name)
}

/// A suspension-bench experiment (its measurement from the rig) and a vehicle file in `dir`.
fn inputs(dir: &Path) {
    let o = wheelload().current_dir(dir).args(["rig", "suspension_bench", "--program", "triangle", "--out", "meas.csv"]).output().unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    std::fs::write(
        dir.join("exp.toml"),
        "rig = \"suspension_bench\"\nmeasurements = \"meas.csv\"\ncorner = \"FL\"\ndrive = [\"susp.FL.travel\"]\ncompare = [\"bench.force\"]\n",
    )
    .unwrap();
    let o = wheelload().current_dir(dir).arg("params").output().unwrap();
    std::fs::write(dir.join("car.toml"), o.stdout).unwrap();
    #[cfg(unix)]
    std::os::unix::fs::symlink("meas.csv", dir.join("link.csv")).unwrap();
}

/// Every file under `dir` with its bytes (symlinks as their target's name).
fn snapshot(dir: &Path) -> Vec<(PathBuf, Vec<u8>)> {
    let mut out = Vec::new();
    let mut stack = vec![dir.to_path_buf()];
    while let Some(d) = stack.pop() {
        for e in std::fs::read_dir(&d).unwrap() {
            let p = e.unwrap().path();
            let m = std::fs::symlink_metadata(&p).unwrap();
            if m.file_type().is_symlink() {
                out.push((p.clone(), std::fs::read_link(&p).unwrap().to_string_lossy().as_bytes().to_vec()));
            } else if m.is_dir() {
                out.push((p.clone(), b"<dir>".to_vec()));
                stack.push(p);
            } else {
                out.push((p.clone(), std::fs::read(&p).unwrap()));
            }
        }
    }
    out.sort();
    out
}

/// Runs `args` in `dir`: it must fail with `said` in its error and change nothing in `dir`.
fn refused(dir: &Path, args: &[&str], said: &str) {
    let before = snapshot(dir);
    let o = wheelload().current_dir(dir).args(args).output().unwrap();
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(!o.status.success(), "{args:?} succeeded");
    assert!(err.contains(said), "{args:?}: {err}");
    let after = snapshot(dir);
    assert!(before == after, "{args:?} changed {:?}", after.iter().filter(|f| !before.contains(f)).map(|f| &f.0).collect::<Vec<_>>());
}

#[test]
fn an_output_that_is_an_input_or_another_output_is_refused_before_any_work() {
    let dir = scratch("inputs");
    inputs(&dir);
    let input = "is an input of this command";
    // The measurement an experiment names is refused as an input when it is read, before the work.
    let nested = "measurements: meas.csv: is also an output of this command";
    for (args, said) in [
        // The measurement an experiment names, by name, by another spelling and through a symlink.
        (&["report", "exp.toml", "--out", "meas.csv"][..], nested),
        (&["diagnose", "exp.toml", "--json", "./meas.csv"][..], nested),
        (&["report", "exp.toml", "--out", "link.csv"][..], nested),
        (&["compare", "exp.toml", "--json", "exp.toml"][..], input),
        (&["fit", "exp.toml", "--add", "strut_friction", "--out", "exp.toml"][..], input),
        (&["rig", "suspension_bench", "--input", "meas.csv", "--out", "meas.csv"][..], input),
        (&["simulate", "--vehicle", "car.toml", "--maneuver", "ride_bump", "--quiet", "--out", "car.toml"][..], input),
        (&["study", "--vehicle", "car.toml", "--maneuver", "ride_bump", "--out", "car.toml"][..], input),
        (&["export", "--vehicle", "car.toml", "--out", "car.toml"][..], input),
        // Two outputs of one name, the directory of an output that does not exist, a file that is the output
        // directory.
        (&["simulate", "--maneuver", "ride_bump", "--quiet", "--out", "b.csv", "--json", "b.csv"][..], "named twice as an output"),
        (&["simulate", "--maneuver", "ride_bump", "--quiet", "--out", "b.csv", "--json", "no/such/b.json"][..], "no/such"),
        (&["demo", "--out", "d", "--json", "d"][..], "is the output directory d as well"),
        (&["export", "--split", "--out", "meas.csv"][..], "is not a directory"),
    ] {
        refused(&dir, args, said);
    }
}

#[test]
fn a_command_that_fails_late_leaves_none_of_its_outputs() {
    // The split export writes ten FMUs, then the SSP; with the SSP's name taken by a directory, the last write
    // fails and none of the FMUs written before it is left.
    let dir = scratch("late");
    std::fs::create_dir_all(dir.join("split/wheelload_split.ssp")).unwrap();
    refused(&dir, &["export", "--split", "--out", "split"], "wheelload_split.ssp: a directory");
    // A directory the command creates goes too.
    let o = wheelload().current_dir(&dir).args(["export", "--split", "--out", "new/split", "--json", "new"]).output().unwrap();
    assert!(!o.status.success() && !dir.join("new/split").exists(), "{}", String::from_utf8_lossy(&o.stderr));
}

#[test]
fn on_a_full_disk_nothing_is_left() {
    // A 2 MB tmpfs: the step steer's CSV, the demo and the split export do not fit. (Mounting needs root, which
    // the CI machine is; elsewhere the case cannot be made and is said so.)
    let dir = scratch("full");
    let mounted = Command::new("mount").args(["-t", "tmpfs", "-o", "size=2m", "tmpfs"]).arg(&dir).output().map(|o| o.status.success()).unwrap_or(false);
    if !mounted {
        eprintln!("cannot mount a small tmpfs here (not root): the full-disk case is not run");
        return;
    }
    let cases: [&[&str]; 3] = [
        &["simulate", "--maneuver", "iso8608_road", "--quiet", "--out", "b.csv", "--json", "b.json"],
        &["demo", "--out", "d"],
        &["export", "--split", "--out", "s"],
    ];
    for args in cases {
        let o = wheelload().current_dir(&dir).args(args).output().unwrap();
        let err = String::from_utf8_lossy(&o.stderr);
        let left: Vec<_> = std::fs::read_dir(&dir).unwrap().map(|e| e.unwrap().file_name()).collect();
        assert!(!o.status.success() && err.contains("No space left on device") && left.is_empty(), "{args:?}: {err} {left:?}");
    }
    let _ = Command::new("umount").arg(&dir).status();
}
