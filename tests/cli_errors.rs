//! Bad input to the CLI: a clear message naming the file and field, a non-zero exit, no output file.

#[path = "common/cli.rs"]
mod common_cli;
use common_cli::{scratch_in, wheelload, Scratch};
use std::path::{Path, PathBuf};
use std::process::Command;

fn scratch(name: &str) -> Scratch {
    scratch_in("cli", name)
}

/// Runs `simulate` with a vehicle file of the given text; returns (exit ok, stderr, output exists).
fn simulate_with(name: &str, vehicle_text: Option<&str>, extra: &[&str]) -> (bool, String, bool) {
    let dir = scratch(name);
    let out = dir.join("out.csv");
    let mut cmd = wheelload();
    cmd.args(["simulate", "--maneuver", "ride_bump", "--quiet", "--out"]).arg(&out);
    if let Some(text) = vehicle_text {
        let f = dir.join("car.toml");
        std::fs::write(&f, text).unwrap();
        cmd.arg("--vehicle").arg(&f);
    }
    cmd.args(extra);
    let o = cmd.output().unwrap();
    (o.status.success(), String::from_utf8_lossy(&o.stderr).into_owned(), out.exists())
}

#[test]
fn a_good_run_writes_the_csv() {
    let (ok, err, exists) = simulate_with("good", Some("[body]\nmass = 1300.0\n"), &[]);
    assert!(ok && exists, "{err}");
}

#[test]
fn unknown_key_is_named_with_the_file() {
    let (ok, err, exists) = simulate_with("unknown", Some("[body]\nmas = 1300.0\n"), &[]);
    assert!(!ok && !exists);
    assert!(err.contains("car.toml") && err.contains("unknown key 'body.mas'"), "{err}");
}

#[test]
fn unphysical_values_are_rejected() {
    let (ok, err, exists) = simulate_with("negmass", Some("[body]\nmass = -5.0\n"), &[]);
    assert!(!ok && !exists && err.contains("body.mass") && err.contains("outside its physical range"), "{err}");
    let (ok, err, exists) = simulate_with("zerok", Some("[axle.front.spring]\nrate = 0.0\n"), &[]);
    assert!(!ok && !exists && err.contains("axle.front.spring.rate"), "{err}");
    let (ok, err, _) = simulate_with("cg", Some("[body]\ncg_to_front_axle = 3.0\n"), &[]);
    assert!(!ok && err.contains("cg_to_front_axle"), "{err}");
}

#[test]
fn malformed_and_missing_files_are_errors() {
    let (ok, err, exists) = simulate_with("malformed", Some("[body\nmass = 1\n"), &[]);
    assert!(!ok && !exists && err.contains("car.toml"), "{err}");
    let (ok, err, exists) = simulate_with("wrongtype", Some("[body]\nmass = \"heavy\"\n"), &[]);
    assert!(!ok && !exists && err.contains("body.mass") && err.contains("expected a number"), "{err}");
    let dir = scratch("missing");
    let o = wheelload().args(["simulate", "--maneuver", "ride_bump", "--vehicle", "/nonexistent/car.toml", "--out"]).arg(dir.join("o.csv")).output().unwrap();
    assert!(!o.status.success() && String::from_utf8_lossy(&o.stderr).contains("/nonexistent/car.toml"));
    let (ok, err, _) = simulate_with("tire", Some("[tire]\nfile = \"nope.tir\"\n"), &[]);
    assert!(!ok && err.contains("nope.tir"), "{err}");
}

#[test]
fn bad_flags_are_errors() {
    let (ok, err, exists) = simulate_with("set", None, &["--set", "axle.front.spring.rat=3"]);
    assert!(!ok && !exists && err.contains("axle.front.spring.rat"), "{err}");
    let (ok, err, _) = simulate_with("set2", None, &["--set", "body.mass=abc"]);
    assert!(!ok && err.contains("not a number"), "{err}");
    let (ok, err, _) = simulate_with("rate", None, &["--sample-rate=-1"]);
    assert!(!ok && err.contains("sample-rate"), "{err}");
    let dir = scratch("man");
    let o = wheelload().args(["simulate", "--maneuver", "no_such_maneuver", "--out"]).arg(dir.join("o.csv")).output().unwrap();
    assert!(!o.status.success() && String::from_utf8_lossy(&o.stderr).contains("no_such_maneuver"));
    // --staged belongs to experiment fits; the bench's own fit is staged by its records.
    let o = wheelload().args(["fit", "suspension_bench", "--staged", "--static", "x.csv"]).output().unwrap();
    assert!(!o.status.success() && String::from_utf8_lossy(&o.stderr).contains("--staged is for experiment files"));
}

#[test]
fn bad_driver_keys_in_a_maneuver_are_named_and_write_nothing() {
    let dir = scratch("driver_keys");
    let step = include_str!("../maneuvers/iso7401_step.toml");
    for (key, expect) in [("driver_sample_time = -1", "driver_sample_time"), ("inputs_within_step = \"smooth\"", "expected `ramp` or `hold`")] {
        let file = dir.join("m.toml");
        std::fs::write(&file, step.replacen("\nduration", &format!("\n{key}\nduration"), 1)).unwrap();
        let out = dir.join("o.csv");
        let o = wheelload().args(["simulate", "--quiet", "--maneuver"]).arg(&file).arg("--out").arg(&out).output().unwrap();
        let err = String::from_utf8_lossy(&o.stderr);
        assert!(!o.status.success() && err.contains(expect) && !out.exists(), "{key}: {err}");
    }
}

#[test]
fn params_round_trip_through_a_vehicle_file() {
    let dir = scratch("params");
    let o = wheelload().arg("params").output().unwrap();
    assert!(o.status.success());
    let text = String::from_utf8(o.stdout).unwrap();
    // The embedded default file is the documented parameter table itself.
    assert!(text == include_str!("../vehicles/default.toml"), "vehicles/default.toml is stale: regenerate with `wheelload params > vehicles/default.toml`");
    let f = dir.join("car.toml");
    std::fs::write(&f, &text).unwrap();
    let o = wheelload().args(["params", "--vehicle"]).arg(&f).output().unwrap();
    assert!(o.status.success());
    assert!(String::from_utf8(o.stdout).unwrap() == text, "a vehicle file of the defaults reads back to the same parameters");
}

#[test]
fn rig_runs_programs_and_rejects_bad_input() {
    let dir = scratch("rig");
    let out = dir.join("bench.csv");
    let o = wheelload().args(["rig", "suspension_bench", "--program", "triangle", "--out"]).arg(&out).output().unwrap();
    assert!(o.status.success() && out.exists(), "{}", String::from_utf8_lossy(&o.stderr));
    let bad = dir.join("bad.csv");
    std::fs::write(&bad, "time,susp.FL.travel\n0.0,0.0\n0.001,0.001\n0.003,0.002\n").unwrap();
    let out2 = dir.join("o2.csv");
    let o = wheelload().args(["rig", "suspension_bench", "--input"]).arg(&bad).arg("--out").arg(&out2).output().unwrap();
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(!o.status.success() && !out2.exists() && err.contains("non-uniform time"), "{err}");
    std::fs::write(&bad, "time,travel\n0.0,0.0\n0.001,0.001\n").unwrap();
    let o = wheelload().args(["rig", "suspension_bench", "--input"]).arg(&bad).arg("--out").arg(&out2).output().unwrap();
    assert!(!o.status.success() && String::from_utf8_lossy(&o.stderr).contains("susp.FL.travel"));
    let o = wheelload().args(["rig", "no_rig", "--program", "triangle", "--out"]).arg(&out2).output().unwrap();
    assert!(!o.status.success() && String::from_utf8_lossy(&o.stderr).contains("unknown rig"));
}

#[test]
fn compare_runs_an_experiment_and_writes_json() {
    let dir = scratch("compare");
    let meas = dir.join("meas.csv");
    let o = wheelload()
        .args(["rig", "suspension_bench", "--program", "triangle", "--set", "effects.strut_friction.enabled=true", "--out"])
        .arg(&meas)
        .output()
        .unwrap();
    assert!(o.status.success());
    let exp = dir.join("exp.toml");
    std::fs::write(
        &exp,
        "rig = \"suspension_bench\"\nmeasurements = \"meas.csv\"\ncorner = \"FL\"\ndrive = [\"susp.FL.travel\"]\ncompare = [\"bench.force\"]\n",
    )
    .unwrap();
    let json = dir.join("cmp.json");
    let o = wheelload().arg("compare").arg(&exp).arg("--json").arg(&json).output().unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let v: serde_json::Value = serde_json::from_str(&std::fs::read_to_string(&json).unwrap()).unwrap();
    let nrmse = v["channels"][0]["metrics"]["nrmse"].as_f64().unwrap();
    // The measurement has strut friction, the default model has not: a clear, non-zero error.
    assert!(nrmse > 0.02, "{nrmse}");
    let bad = dir.join("bad.toml");
    std::fs::write(
        &bad,
        "rig = \"suspension_bench\"\nmeasurements = \"nope.csv\"\ncorner = \"FL\"\ndrive = [\"susp.FL.travel\"]\ncompare = [\"bench.force\"]\n",
    )
    .unwrap();
    let o = wheelload().arg("compare").arg(&bad).output().unwrap();
    assert!(!o.status.success() && String::from_utf8_lossy(&o.stderr).contains("nope.csv"));
}

#[test]
fn bad_subsystem_exports_are_named_and_write_nothing() {
    let dir = scratch("subsystem");
    let out = dir.join("x.fmu");
    let cases: [(&[&str], &str); 4] = [
        (&["--subsystem", "wheel"], "--subsystem wheel"),
        (&["--subsystem", "tire", "--corner", "XX"], "--corner XX"),
        (&["--subsystem", "steering", "--corner", "FL"], "not per wheel"),
        (&["--subsystem", "corner", "--corner", "FL", "--set", "effects.carcass.enabled=true"], "effects.carcass"),
    ];
    for (args, expect) in cases {
        let o = wheelload().arg("export").args(args).arg("--out").arg(&out).output().unwrap();
        let err = String::from_utf8_lossy(&o.stderr);
        assert!(!o.status.success() && err.contains(expect), "{args:?}: {err}");
        assert!(!out.exists(), "{args:?} left an output");
    }
}

#[test]
fn a_step_that_does_not_divide_the_driver_period_is_noted() {
    let dir = scratch("driver_note");
    let out = dir.join("o.csv");
    let o = wheelload().args(["simulate", "--quiet", "--maneuver", "iso7401_step", "--set", "solver.step=0.003", "--out"]).arg(&out).output().unwrap();
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(o.status.success() && out.exists(), "{err}");
    assert!(err.contains("the driver samples every 9.0000 ms"), "{err}");
}

#[test]
fn an_output_that_is_not_a_regular_file_is_refused_and_a_symlink_is_followed() {
    let dir = scratch("special_outputs");
    let simulate = |out: &std::path::Path| wheelload().args(["simulate", "--maneuver", "ride_bump", "--quiet", "--out"]).arg(out).output().unwrap();
    // A directory and a FIFO (made by coreutils' mkfifo) stay what they are.
    let sub = dir.join("sub.csv");
    std::fs::create_dir(&sub).unwrap();
    let fifo = dir.join("pipe.csv");
    assert!(Command::new("mkfifo").arg(&fifo).status().unwrap().success());
    for (node, what) in [(&sub, "a directory"), (&fifo, "a FIFO")] {
        let o = simulate(node);
        let err = String::from_utf8_lossy(&o.stderr);
        assert!(!o.status.success() && err.contains(&node.display().to_string()) && err.contains(what), "{err}");
        let t = std::fs::symlink_metadata(node).unwrap().file_type();
        assert!(if what == "a directory" { t.is_dir() } else { !t.is_file() }, "{what} was replaced");
    }
    // A symlink to a regular file: the target gets the CSV, the link stays a link.
    let target = dir.join("target.csv");
    std::fs::write(&target, "old").unwrap();
    let link = dir.join("link.csv");
    std::os::unix::fs::symlink(&target, &link).unwrap();
    let o = simulate(&link);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    assert!(std::fs::symlink_metadata(&link).unwrap().file_type().is_symlink());
    assert!(std::fs::read_to_string(&target).unwrap().starts_with("time,"));
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn sets_are_applied_together_then_checked_whatever_their_order() {
    // The friction's Coulomb level may not exceed its stiction level: raising both to 1 kN is legal in either
    // order, raising the Coulomb level alone is not.
    let c = "effects.strut_friction.lugre.coulomb=1000";
    let s = "effects.strut_friction.lugre.stiction=1000";
    for (name, sets) in [("cs", [c, s]), ("sc", [s, c])] {
        let (ok, err, exists) = simulate_with(name, None, &["--set", sets[0], "--set", sets[1]]);
        assert!(ok && exists, "{sets:?}: {err}");
    }
    let (ok, err, exists) = simulate_with("c_alone", None, &["--set", "effects.strut_friction.lugre.coulomb=2000"]);
    assert!(!ok && !exists && err.contains("lugre.coulomb") && err.contains("lugre.stiction"), "{err}");
}

/// The embedded default tyre file with `edit` applied, as `tire.file` of a vehicle: (exit ok, stderr, output
/// exists) of `simulate`.
fn simulate_with_tire(name: &str, edit: impl Fn(&str) -> String) -> (bool, String, bool) {
    let text = std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/vehicles/default_tire.tir")).unwrap();
    let dir = scratch(name);
    std::fs::write(dir.join("bad.tir"), edit(&text)).unwrap();
    let out = dir.join("out.csv");
    let car = dir.join("car.toml");
    std::fs::write(&car, "[tire]\nfile = \"bad.tir\"\n").unwrap();
    let o = wheelload().args(["simulate", "--maneuver", "ride_bump", "--quiet", "--vehicle"]).arg(&car).arg("--out").arg(&out).output().unwrap();
    (o.status.success(), String::from_utf8_lossy(&o.stderr).into_owned(), out.exists())
}

#[test]
fn a_tyre_file_that_cannot_be_right_is_refused_naming_key_and_line() {
    let cut = |t: &str| t[..t.find("PDX3").unwrap()].to_string();
    let without = |key: &'static str| move |t: &str| t.lines().filter(|l| !l.starts_with(key)).collect::<Vec<_>>().join("\n");
    let duplicate = |t: &str| t.replace("PKY1 ", "PKY1 = -20\nPKY1 ");
    let no_equals = |t: &str| t.replace("PKY1 ", "PKY1 -21.92\nPKY2 = 1.0\nPKYX ");
    let negative_damping = |t: &str| t.replace("VERTICAL_DAMPING         = 50", "VERTICAL_DAMPING         = -50");
    let falling = |t: &str| format!("{t}\n[DEFLECTION_LOAD_CURVE]\n{{pen       fz}}\n0.0 0.0\n0.01 2000\n0.02 1500\n");
    type Edit = Box<dyn Fn(&str) -> String>;
    let cases: Vec<(&str, Edit, &str)> = vec![
        ("cut", Box::new(cut), "required key PKX1 (section [LONGITUDINAL_COEFFICIENTS]) is missing"),
        ("no_pdy1", Box::new(without("PDY1")), "required key PDY1"),
        ("no_pky1", Box::new(without("PKY1")), "required key PKY1"),
        ("duplicate", Box::new(duplicate), "PKY1 appears twice (first at line"),
        ("no_equals", Box::new(no_equals), "not KEY = value nor a row of numbers: PKY1 -21.92"),
        ("damping", Box::new(negative_damping), "VERTICAL_DAMPING: -50 N s/m: a damping must not be negative"),
        ("falling", Box::new(falling), "the load must rise with the deflection"),
    ];
    for (name, edit, said) in cases {
        let (ok, err, exists) = simulate_with_tire(name, edit);
        assert!(!ok && !exists && err.contains("bad.tir") && err.contains(said), "{name}: {err}");
    }
}

#[test]
fn a_constant_compared_channel_is_refused_by_every_command_that_reads_it() {
    // A dead force sensor: the travel moves, the force reads 100 N throughout.
    let (dir, exp) = bench_experiment("constant", "time,susp.FL.travel,bench.force", "", |_| 100.0);
    let out = dir.join("out");
    for args in [&["compare"][..], &["diagnose"], &["fit", "--add", "strut_friction", "--out"], &["report", "--out"]] {
        let mut cmd = wheelload();
        cmd.arg(args[0]).arg(&exp).args(&args[1..]);
        if args.last() == Some(&"--out") {
            cmd.arg(&out);
        }
        let o = cmd.output().unwrap();
        let err = String::from_utf8_lossy(&o.stderr);
        assert!(!o.status.success() && !out.exists() && err.contains("column 'bench.force'") && err.contains("is constant"), "{args:?}: {err}");
    }
}

#[test]
fn a_bad_road_in_a_maneuver_file_is_named_with_the_file_once() {
    let dir = scratch("road");
    let text = String::from_utf8(wheelload().args(["maneuvers", "iso8608_road"]).output().unwrap().stdout).unwrap();
    let m = dir.join("m.toml");
    std::fs::write(&m, text.replace("seed = 1", "seed = -1")).unwrap();
    let out = dir.join("o.csv");
    let o = wheelload().args(["simulate", "--quiet", "--maneuver"]).arg(&m).arg("--out").arg(&out).output().unwrap();
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(!o.status.success() && !out.exists() && err.contains("m.toml") && err.contains("field `road.seed`") && err.contains("-1"), "{err}");
    let text = String::from_utf8(wheelload().args(["maneuvers", "ride_bump"]).output().unwrap().stdout).unwrap();
    std::fs::write(&m, text.replace("height = 0.06", "height = -0.06")).unwrap();
    let o = wheelload().args(["simulate", "--quiet", "--maneuver"]).arg(&m).arg("--out").arg(&out).output().unwrap();
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(!o.status.success() && err.matches("field `height` must be > 0 m").count() == 1, "{err}");
}

/// A bench experiment of a sine travel z and the force `force(z)`, with `channels` text appended and the CSV's
/// header lines `header` (a units row may follow the names): its directory and the experiment file.
fn bench_experiment(name: &str, header: &str, channels: &str, force: impl Fn(f64) -> f64) -> (Scratch, PathBuf) {
    let dir = scratch(name);
    let mut csv = format!("{header}\n");
    for k in 0..3000 {
        let t = k as f64 * 1e-3;
        let z = 0.02 * (2.0 * std::f64::consts::PI * t).sin();
        csv.push_str(&format!("{t},{z},{}\n", force(z)));
    }
    std::fs::write(dir.join("meas.csv"), csv).unwrap();
    let exp = dir.join("exp.toml");
    let text = format!(
        "rig = \"suspension_bench\"\nmeasurements = \"meas.csv\"\ncorner = \"FL\"\ndrive = [\"susp.FL.travel\"]\ncompare = [\"bench.force\"]\n{channels}"
    );
    std::fs::write(&exp, text).unwrap();
    (dir, exp)
}

/// A 30 kN/m spring's force.
fn spring(z: f64) -> f64 {
    30000.0 * z
}

#[test]
fn a_unit_of_another_dimension_than_its_channel_is_refused_naming_both() {
    let cases = [
        ("deg_on_travel", "time,susp.FL.travel,bench.force", "[channels.\"susp.FL.travel\"]\nunit = \"deg\"\n", "channels.susp.FL.travel.unit", "an angle"),
        ("s_on_force", "time,susp.FL.travel,bench.force", "[channels.\"bench.force\"]\nunit = \"s\"\n", "channels.bench.force.unit", "a time"),
        ("units_row", "time,susp.FL.travel,bench.force\ns,m,Nm", "", "units row, column 'bench.force'", "a moment"),
    ];
    for (name, header, channels, field, said) in cases {
        let (_dir, exp) = bench_experiment(name, header, channels, spring);
        let o = wheelload().arg("compare").arg(&exp).output().unwrap();
        let err = String::from_utf8_lossy(&o.stderr);
        assert!(!o.status.success() && err.contains(field) && err.contains(said), "{name}: {err}");
    }
    // The same units in their own dimension are converted: millimetres and kilonewtons from a units row.
    let (_dir, exp) = bench_experiment("mm_kn", "time,susp.FL.travel,bench.force\ns,m,N", "[channels.\"susp.FL.travel\"]\nunit = \"mm\"\n", spring);
    let o = wheelload().arg("compare").arg(&exp).output().unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
}

/// A manoeuvre driving over the OpenCRG road in `file`.
fn crg_maneuver(file: &str) -> String {
    format!("name = \"crg\"\nduration = 1.0\ninitial_speed = 10.0\n[road]\nkind = \"crg\"\nfile = \"{file}\"\n")
}

#[test]
fn export_road_from_refuses_a_road_the_fmu_could_not_build_and_bundles_a_crg_file() {
    let dir = scratch("road_from");
    let fmu = dir.join("car.fmu");
    let export = |maneuver: &Path| wheelload().arg("export").arg("--road-from").arg(maneuver).arg("--out").arg(&fmu).output().unwrap();
    let text = |name: &str| String::from_utf8(wheelload().args(["maneuvers", name]).output().unwrap().stdout).unwrap();
    let bad = [
        ("negative_bump", text("ride_bump").replace("height = 0.06", "height = -0.06"), "height"),
        ("class_z", text("iso8608_road").replace("class = \"C\"", "class = \"Z\""), "unknown class `Z`"),
        ("missing_crg", crg_maneuver("nowhere.crg"), "nowhere.crg"),
    ];
    for (name, maneuver, said) in bad {
        let m = dir.join(format!("{name}.toml"));
        std::fs::write(&m, maneuver).unwrap();
        let o = export(&m);
        let err = String::from_utf8_lossy(&o.stderr);
        // Named with the manoeuvre file (a wrong field where it is read) or with --road-from (a road that cannot be built).
        let named = err.contains("--road-from") || err.contains(&format!("{name}.toml"));
        assert!(!o.status.success() && !fmu.exists() && named && err.contains(said), "{name}: {err}");
    }
    // A CRG road travels inside the FMU: resources/road.crg, named by road.toml.
    let crg_text = std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/tests/data/crg/handmade_straight.crg")).unwrap();
    std::fs::write(dir.join("flat.crg"), &crg_text).unwrap();
    let m = dir.join("crg.toml");
    std::fs::write(&m, crg_maneuver("flat.crg")).unwrap();
    let o = export(&m);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let mut zip = zip::ZipArchive::new(std::fs::File::open(&fmu).unwrap()).unwrap();
    let mut road = String::new();
    std::io::Read::read_to_string(&mut zip.by_name("resources/road.toml").unwrap(), &mut road).unwrap();
    assert!(road.contains("file = \"road.crg\""), "{road}");
    let mut crg = String::new();
    std::io::Read::read_to_string(&mut zip.by_name("resources/road.crg").unwrap(), &mut crg).unwrap();
    assert_eq!(crg, crg_text);
}

#[test]
fn a_duration_no_run_can_mean_is_refused_before_it_allocates() {
    let dir = scratch("duration");
    let text = String::from_utf8(wheelload().args(["maneuvers", "ride_bump"]).output().unwrap().stdout).unwrap();
    let m = dir.join("m.toml");
    let line = text.lines().find(|l| l.starts_with("duration")).unwrap().to_string();
    std::fs::write(&m, text.replace(&line, "duration = 1e300")).unwrap();
    let out = dir.join("o.csv");
    let o = wheelload().args(["simulate", "--quiet", "--maneuver"]).arg(&m).arg("--out").arg(&out).output().unwrap();
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(!o.status.success() && !out.exists() && err.contains("duration") && err.contains("more than a day"), "{err}");
}

#[test]
fn a_wrong_road_value_is_named_by_its_key() {
    let dir = scratch("road_key");
    let text = |name: &str| String::from_utf8(wheelload().args(["maneuvers", name]).output().unwrap().stdout).unwrap();
    let cases = [
        ("seed", text("iso8608_road").replace("seed = 1", "seed = -1"), "field `road.seed`: invalid value: integer `-1`"),
        ("class", text("iso8608_road").replace("class = \"C\"", "class = 7"), "field `road.class`: invalid type: integer `7`"),
        ("typo", text("ride_bump").replace("height = 0.06", "heigth = 0.06"), "field `road.heigth`: unknown field `heigth`"),
        // A missing field is at no key: toml's message names it, with the table's line.
        ("missing", text("ride_bump").replace("height = 0.06", ""), "missing field `height`"),
    ];
    for (name, maneuver, said) in cases {
        let m = dir.join(format!("{name}.toml"));
        std::fs::write(&m, maneuver).unwrap();
        let out = dir.join("o.csv");
        let o = wheelload().args(["simulate", "--quiet", "--maneuver"]).arg(&m).arg("--out").arg(&out).output().unwrap();
        let err = String::from_utf8_lossy(&o.stderr);
        assert!(!o.status.success() && !out.exists() && err.contains(&format!("{name}.toml")) && err.contains(said), "{name}: {err}");
    }
}
