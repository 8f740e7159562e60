//! `wheelload sweep` through the command line: the same table whatever the number of workers; an interrupted
//! sweep resumed to the table an uninterrupted one gives; a run that fails recorded with its error while the
//! others go on; bad specs refused before any run with nothing written; and a row's loads equal those of
//! `wheelload simulate` with the same settings, read from its CSV here.

#[path = "common/cli.rs"]
mod common_cli;
use common_cli::{scratch_in, wheelload, Scratch};
use std::path::{Path, PathBuf};

fn scratch(name: &str) -> Scratch {
    scratch_in("sweep", name)
}

/// A spec in `dir` with the `[design]` and factor tables `rest`, over the ride bump.
fn spec(dir: &Path, rest: &str) -> PathBuf {
    let p = dir.join("spec.toml");
    std::fs::write(&p, format!("maneuvers = [\"ride_bump\"]\n{rest}")).unwrap();
    p
}

const LHS: &str = "[design]\nkind = \"latin_hypercube\"\nsamples = 6\nseed = 4\n\
    [factors.\"axle.front.spring.rate\"]\nuniform = [22000.0, 32000.0]\n\
    [factors.\"maneuver.initial_speed\"]\nvalues = [6.0, 9.0]\n";

fn sweep(spec: &Path, out: &Path, extra: &[&str]) -> std::process::Output {
    wheelload().arg("sweep").arg(spec).arg("--out").arg(out).arg("--quiet").args(extra).output().unwrap()
}

fn table(out: &Path) -> String {
    std::fs::read_to_string(out.join("runs.csv")).unwrap()
}

#[test]
fn the_table_is_the_same_on_one_worker_and_on_two() {
    let d = scratch("workers");
    let s = spec(&d, LHS);
    let (one, two) = (d.join("one"), d.join("two"));
    for (out, w) in [(&one, "1"), (&two, "2")] {
        let o = sweep(&s, out, &["--workers", w]);
        assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    }
    let t = table(&one);
    assert_eq!(t.lines().count(), 7, "a header and six runs");
    assert_same_table(&t, &table(&two));
}

#[test]
fn an_interrupted_sweep_resumes_to_the_uninterrupted_table() {
    let d = scratch("resume");
    let s = spec(&d, &LHS.replace("samples = 6", "samples = 40"));
    let whole = d.join("whole");
    assert!(sweep(&s, &whole, &["--workers", "2"]).status.success());
    // Killed once a few runs are done, on one worker.
    let cut = d.join("cut");
    let mut child = wheelload().arg("sweep").arg(&s).arg("--out").arg(&cut).args(["--quiet", "--workers", "1"]).spawn().unwrap();
    let done = |dir: &Path| {
        std::fs::read_dir(dir.join("runs")).map_or(0, |r| r.filter(|e| e.as_ref().unwrap().file_name().to_string_lossy().ends_with(".json")).count())
    };
    while done(&cut) < 5 {
        std::thread::sleep(std::time::Duration::from_millis(5));
    }
    child.kill().unwrap();
    child.wait().unwrap();
    let before = done(&cut);
    assert!(before < 40, "the sweep ended before it was interrupted ({before} runs)");
    assert!(!cut.join("runs.csv").exists(), "no table from an interrupted sweep");
    // Without --resume the directory is refused; with it the rest runs.
    let o = sweep(&s, &cut, &[]);
    assert!(!o.status.success() && String::from_utf8_lossy(&o.stderr).contains("--resume continues it"), "{}", String::from_utf8_lossy(&o.stderr));
    let o = sweep(&s, &cut, &["--resume", "--workers", "2"]);
    let said = String::from_utf8_lossy(&o.stdout);
    assert!(o.status.success() && said.contains(&format!("{} ran now", 40 - before)) && said.contains(&format!("{before} already done")), "{said}");
    assert_same_table(&table(&cut), &table(&whole));
}

/// The two tables are the same, byte for byte (the first line that differs is shown otherwise).
fn assert_same_table(a: &str, b: &str) {
    if let Some((k, (x, y))) = a.lines().zip(b.lines()).enumerate().find(|(_, (x, y))| x != y) {
        panic!("line {} differs:\n{x}\n{y}", k + 1);
    }
    assert_eq!(a.lines().count(), b.lines().count());
}

#[test]
fn a_run_that_fails_is_recorded_with_its_error_and_the_others_run() {
    // A Coulomb level above the default stiction level (150 N) breaks a relation of the friction: each value is
    // within its bounds, the run with it is refused by the model.
    let d = scratch("failed");
    let s = spec(&d, "[design]\nkind = \"full_factorial\"\n[factors.\"effects.strut_friction.enabled\"]\nvalues = [1]\n[factors.\"effects.strut_friction.lugre.coulomb\"]\nvalues = [100.0, 1000.0, 120.0]\n");
    let out = d.join("out");
    let o = sweep(&s, &out, &[]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let mut rows = csv::Reader::from_path(out.join("runs.csv")).unwrap();
    let header = rows.headers().unwrap().clone();
    let col = |n: &str| header.iter().position(|h| h == n).unwrap();
    let rows: Vec<csv::StringRecord> = rows.records().map(Result::unwrap).collect();
    let status: Vec<&str> = rows.iter().map(|r| &r[col("status")]).collect();
    assert_eq!(status, ["ok", "failed", "ok"]);
    assert!(rows[1][col("error")].contains("coulomb") && rows[1][col("wheel.FL.Fz.peak")].is_empty(), "{:?}", rows[1]);
    assert!(rows[2][col("wheel.FL.Fz.peak")].parse::<f64>().unwrap() > 4000.0);
}

#[test]
fn bad_specs_are_refused_before_any_run_naming_what_is_wrong_and_write_nothing() {
    let d = scratch("bad");
    let factorial = "[design]\nkind = \"full_factorial\"\n";
    let cases = [
        ("unknown key", format!("{factorial}[factors.\"axle.front.spring.rat\"]\nvalues = [1.0]\n"), "axle.front.spring.rat"),
        ("out of bounds", format!("{factorial}[factors.\"body.mass\"]\nvalues = [1350.0, -5.0]\n"), "body.mass"),
        ("manoeuvre key", format!("{factorial}[factors.\"maneuver.road.clas\"]\nvalues = [\"C\"]\n"), "maneuver.road.clas"),
        ("negative speed", format!("{factorial}[factors.\"maneuver.initial_speed\"]\nvalues = [-3.0]\n"), "initial_speed"),
        ("distribution in a factorial", format!("{factorial}[factors.\"body.mass\"]\nuniform = [1300.0, 1400.0]\n"), "full factorial design takes lists"),
        (
            "empty range",
            "[design]\nkind = \"monte_carlo\"\nsamples = 3\nseed = 1\n[factors.\"body.mass\"]\nuniform = [1400.0, 1300.0]\n".into(),
            "lower bound must be below",
        ),
        ("no samples", "[design]\nkind = \"latin_hypercube\"\nsamples = 0\nseed = 1\n".into(), "design.samples"),
        ("unknown design", "[design]\nkind = \"sobol\"\n".into(), "sobol"),
        (
            "negative std",
            "[design]\nkind = \"monte_carlo\"\nsamples = 3\nseed = 1\n[factors.\"body.mass\"]\nnormal = { mean = 1350.0, std = -1.0 }\n".into(),
            "std",
        ),
    ];
    for (what, text, said) in cases {
        let s = spec(&d, &text);
        let out = d.join("out");
        let o = sweep(&s, &out, &[]);
        let err = String::from_utf8_lossy(&o.stderr);
        assert!(!o.status.success() && err.contains(said) && err.contains("spec.toml"), "{what}: {err}");
        assert!(!out.exists(), "{what}: {} was created", out.display());
    }
    let o = wheelload().args(["sweep", "no_such_spec.toml", "--out"]).arg(d.join("out")).output().unwrap();
    assert!(!o.status.success() && String::from_utf8_lossy(&o.stderr).contains("no_such_spec.toml"));
    // A directory that holds something else is not a sweep's.
    let busy = d.join("busy");
    std::fs::create_dir_all(&busy).unwrap();
    std::fs::write(busy.join("notes.txt"), "mine").unwrap();
    let o = sweep(&spec(&d, LHS), &busy, &[]);
    assert!(!o.status.success() && String::from_utf8_lossy(&o.stderr).contains("not empty"), "{}", String::from_utf8_lossy(&o.stderr));
    assert_eq!(std::fs::read_dir(&busy).unwrap().count(), 1);
}

/// Peak |x| and RMS about the mean of a column of a `simulate` CSV.
fn peak_and_rms(csv_path: &Path, column: &str) -> (f64, f64) {
    let mut r = csv::Reader::from_path(csv_path).unwrap();
    let i = r.headers().unwrap().iter().position(|h| h == column).unwrap();
    let x: Vec<f64> = r.records().filter_map(|rec| rec.unwrap()[i].parse().ok()).collect();
    let mean = x.iter().sum::<f64>() / x.len() as f64;
    (x.iter().fold(0.0f64, |a, v| a.max(v.abs())), (x.iter().map(|v| (v - mean).powi(2)).sum::<f64>() / x.len() as f64).sqrt())
}

#[test]
fn a_rows_loads_are_those_of_simulate_with_the_same_settings() {
    let d = scratch("simulate");
    let s = spec(
        &d,
        "[design]\nkind = \"full_factorial\"\n[factors.\"axle.front.spring.rate\"]\nvalues = [24000.0]\n[factors.\"maneuver.initial_speed\"]\nvalues = [9.5]\n",
    );
    let out = d.join("out");
    assert!(sweep(&s, &out, &[]).status.success());
    // The same run by hand: the manoeuvre file with the speed changed, the rate set.
    let text = String::from_utf8(wheelload().args(["maneuvers", "ride_bump"]).output().unwrap().stdout).unwrap();
    let edited: String =
        text.lines().map(|l| if l.starts_with("initial_speed") { "initial_speed = 9.5".to_string() } else { l.to_string() }).collect::<Vec<_>>().join("\n");
    std::fs::write(d.join("bump.toml"), edited).unwrap();
    let csv_out = d.join("run.csv");
    let o = wheelload()
        .args(["simulate", "--quiet", "--set", "axle.front.spring.rate=24000", "--maneuver"])
        .arg(d.join("bump.toml"))
        .arg("--out")
        .arg(&csv_out)
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let mut rows = csv::Reader::from_path(out.join("runs.csv")).unwrap();
    let header = rows.headers().unwrap().clone();
    let row = rows.records().next().unwrap().unwrap();
    let get = |n: &str| row[header.iter().position(|h| h == n).unwrap()].parse::<f64>().unwrap();
    for ch in ["wheel.FL.Fz", "wheel.RR.Fz", "wheel.FL.Fx"] {
        let (peak, rms) = peak_and_rms(&csv_out, ch);
        println!("{ch}: peak {peak:.3} (sweep {:.3}), RMS {rms:.4} (sweep {:.4})", get(&format!("{ch}.peak")), get(&format!("{ch}.rms")));
        // The CSV's values are the shortest round-trip decimals of the same samples.
        assert!((get(&format!("{ch}.peak")) - peak).abs() <= 1e-9 * peak, "{ch} peak");
        assert!((get(&format!("{ch}.rms")) - rms).abs() <= 1e-9 * rms.max(1.0), "{ch} rms");
    }
}

#[test]
fn the_example_spec_runs_as_printed() {
    let d = scratch("example");
    let o = wheelload().args(["sweep", "--example"]).output().unwrap();
    assert!(o.status.success());
    let s = d.join("example.toml");
    std::fs::write(&s, &o.stdout).unwrap();
    let out = d.join("out");
    let o = sweep(&s, &out, &[]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let t = table(&out);
    assert_eq!(t.lines().count(), 13, "a header and twelve runs");
    assert!(!t.contains(",failed,"), "a run failed: {}", t.lines().find(|l| l.contains(",failed,")).unwrap_or(""));
}

#[test]
fn a_saltelli_design_gives_the_static_load_to_the_mass_alone() {
    // The static wheel load is the weight's share: the sprung mass sets it, the spring rate does not (closed
    // form: first-order and total index 1 for the mass, 0 for the rate).
    let d = scratch("saltelli");
    let s = spec(
        &d,
        "[design]\nkind = \"saltelli\"\nsamples = 32\nseed = 3\n[factors.\"axle.front.spring.rate\"]\nuniform = [22000.0, 32000.0]\n\
         [factors.\"body.mass\"]\nuniform = [1250.0, 1450.0]\n[factors.\"maneuver.duration\"]\nvalues = [1.5]\n",
    );
    let out = d.join("out");
    let o = sweep(&s, &out, &[]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let mut r = csv::Reader::from_path(out.join("runs.csv")).unwrap();
    let header = r.headers().unwrap().clone();
    let (point, fz) = (header.iter().position(|h| h == "point").unwrap(), header.iter().position(|h| h == "bump.FL.Fz_static").unwrap());
    let mut rows: Vec<(usize, f64)> = r.records().map(|rec| rec.unwrap()).map(|rec| (rec[point].parse().unwrap(), rec[fz].parse().unwrap())).collect();
    rows.sort_by_key(|r| r.0);
    assert_eq!(rows.len(), 32 * (3 + 2), "samples x (factors + 2) points");
    let y: Vec<f64> = rows.iter().map(|r| r.1).collect();
    let ix = wheelload::sweep::sobol::indices(3, &y).unwrap();
    println!("static FL load: S {:?}, ST {:?}", ix.first, ix.total);
    assert!(ix.first[1] > 0.9 && ix.total[1] > 0.9, "the mass: {ix:?}");
    assert!(ix.first[0].abs() < 0.05 && ix.total[0] < 0.05, "the spring rate: {ix:?}");
    let page = std::fs::read_to_string(out.join("summary.html")).unwrap();
    assert!(page.contains("<table class=sobol>"), "the summary shows the indices");
}

#[test]
fn a_cluster_that_cannot_be_reached_is_named_and_leaves_no_sweep_behind() {
    let d = scratch("no_cluster");
    let s = spec(&d, LHS);
    let out = d.join("out");
    let o = sweep(&s, &out, &["--dask", "tcp://127.0.0.1:9", "--python", "/nonexistent/python3"]);
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(!o.status.success() && err.contains("--dask tcp://127.0.0.1:9") && err.contains("/nonexistent/python3"), "{err}");
    assert!(!out.exists(), "{} was left behind", out.display());
    // `--workers` is the local engine's; with --dask it is refused.
    let o = sweep(&s, &out, &["--dask", "tcp://127.0.0.1:9", "--workers", "2"]);
    assert!(!o.status.success() && String::from_utf8_lossy(&o.stderr).contains("--workers"));
}
