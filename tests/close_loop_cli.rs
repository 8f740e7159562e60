//! The loop from the command line: `demo` names the hidden effect and its error falls; `fit EXPERIMENT --add`
//! writes a vehicle file that, compared again, has the lower error; `report` writes one self-contained page;
//! bad `--add`/`--free` are named and write nothing.

#[path = "common/cli.rs"]
mod common_cli;
use common_cli::{scratch_in, wheelload, Scratch};
use std::path::PathBuf;
use wheelload::analysis::synthetic::BenchData;
use wheelload::model::vehicle::Vehicle;

fn scratch(name: &str) -> Scratch {
    scratch_in("loop", name)
}

#[test]
fn demo_names_the_hidden_effect_and_the_error_falls() {
    let d = scratch("demo");
    let json = d.join("demo.json");
    let o = wheelload().args(["demo", "--out"]).arg(&d).arg("--json").arg(&json).output().unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let v: serde_json::Value = serde_json::from_str(&std::fs::read_to_string(&json).unwrap()).unwrap();
    assert_eq!(v["diagnosis"]["candidates"][0]["name"], "strut_friction");
    // The fields a CI gate reads (docs/json.md): the winner, its look-alikes, the unseeable candidates.
    assert_eq!(v["diagnosis"]["winner"]["name"], "strut_friction");
    assert!(v["diagnosis"]["winner"]["look_alikes"].as_array().is_some_and(|a| a.is_empty()), "{}", v["diagnosis"]["winner"]);
    assert!(v["diagnosis"]["not_identifiable"].is_array() && v["diagnosis"]["verdict"].as_str().unwrap().starts_with("missing effect: strut_friction"));
    let (before, after) = (v["refit"]["nrmse_retuned"].as_f64().unwrap(), v["refit"]["nrmse_after"].as_f64().unwrap());
    assert!(after <= 0.5 * before && after < 0.015, "{before} -> {after}");
    let page = std::fs::read_to_string(d.join("report.html")).unwrap();
    // Self-contained: inline SVG charts, nothing fetched from a network.
    assert!(page.contains("<svg") && page.contains("strut_friction"));
    // The measurement chain as the diagnosis read it: the embedded record has no delay (|τ| within 4σ of 0).
    let delay = &v["diagnosis"]["sensors"]["delays"][0];
    let (tau, sd) = (delay["delay_ms"].as_f64().unwrap(), delay["std_ms"].as_f64().unwrap());
    assert!(tau.abs() < 4.0 * sd + 0.02 && delay["channel"] == "bench.force", "{delay}");
    assert!(page.contains("Sensors and what is left") && page.contains("susp.FL.travel by"), "sensor section missing");
    assert!(!page.contains("src=\"http") && !page.contains("href=\"http") && !page.contains("<script"));
    assert!(d.join("wheelload.fmu").is_file() && d.join("fitted_vehicle.toml").is_file());
}

#[test]
fn fit_add_writes_a_vehicle_whose_comparison_error_is_lower() {
    let d = scratch("fit");
    let exp = BenchData { hidden: &["effects.damper_asymmetry.enabled=true"], seed: 5, ..BenchData::default() }.write(&Vehicle::default_car(), &d).unwrap();
    let car = d.join("fitted.toml");
    let o = wheelload().arg("fit").arg(&exp).args(["--add", "damper_asymmetry", "--out"]).arg(&car).output().unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let nrmse = |vehicle: Option<&PathBuf>| {
        let e = d.join("e2.toml");
        let mut text = std::fs::read_to_string(&exp).unwrap();
        if let Some(v) = vehicle {
            text.push_str(&format!("vehicle = {:?}\n", v.to_str().unwrap()));
        }
        std::fs::write(&e, text).unwrap();
        let j = d.join("c.json");
        let o = wheelload().arg("compare").arg(&e).arg("--json").arg(&j).output().unwrap();
        assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
        let v: serde_json::Value = serde_json::from_str(&std::fs::read_to_string(&j).unwrap()).unwrap();
        v["channels"][0]["metrics"]["nrmse"].as_f64().unwrap()
    };
    let (given, fitted) = (nrmse(None), nrmse(Some(&car)));
    println!("compare NRMSE: default vehicle {given:.4}, fitted vehicle {fitted:.4}");
    assert!(fitted < 0.5 * given && fitted < 0.015, "{given} -> {fitted}");
}

#[test]
fn bad_add_and_free_are_named_and_write_nothing() {
    let d = scratch("bad");
    let exp = BenchData::default().write(&Vehicle::default_car(), &d).unwrap();
    let car = d.join("never.toml");
    for (args, expect) in
        [(&["--add", "carcass"][..], "not identifiable on this rig"), (&["--add", "strut_friction", "--free", "axle.front.nope"][..], "--free axle.front.nope")]
    {
        let o = wheelload().arg("fit").arg(&exp).args(args).arg("--out").arg(&car).output().unwrap();
        let err = String::from_utf8_lossy(&o.stderr);
        assert!(!o.status.success() && err.contains(expect), "{args:?}: {err}");
        assert!(!car.exists());
    }
}

#[test]
fn export_and_rig_write_their_json() {
    let d = scratch("json");
    let (fmu, j) = (d.join("tire_FL.fmu"), d.join("export.json"));
    let o = wheelload().args(["export", "--subsystem", "tire", "--corner", "FL", "--out"]).arg(&fmu).arg("--json").arg(&j).output().unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let v: serde_json::Value = serde_json::from_str(&std::fs::read_to_string(&j).unwrap()).unwrap();
    let guid = v["fmus"][0]["guid"].as_str().unwrap().to_string();
    // The GUID reported is the one in the FMU's modelDescription.xml.
    let mut z = zip::ZipArchive::new(std::fs::File::open(&fmu).unwrap()).unwrap();
    let mut xml = String::new();
    std::io::Read::read_to_string(&mut z.by_name("modelDescription.xml").unwrap(), &mut xml).unwrap();
    assert!(xml.contains(&format!("guid=\"{guid}\"")), "{guid}");
    let (csv, j2) = (d.join("bench.csv"), d.join("rig.json"));
    let o = wheelload().args(["rig", "suspension_bench", "--program", "triangle", "--out"]).arg(&csv).arg("--json").arg(&j2).output().unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let v: serde_json::Value = serde_json::from_str(&std::fs::read_to_string(&j2).unwrap()).unwrap();
    let force = v["channels"].as_array().unwrap().iter().find(|c| c["name"] == "bench.force").expect("bench.force");
    assert!(force["max"].as_f64().unwrap() > force["min"].as_f64().unwrap());
}

#[test]
fn a_candidate_failing_two_identifiability_guards_is_listed_once() {
    // A noise-free slow triangle of a car with strut friction: the damper asymmetry is absorbed by the damper
    // re-tune (κ < 0.1) and would also stay below the noise at its typical size; it is one name in the JSON.
    let d = scratch("not-identifiable-once");
    let rig = wheelload()
        .args(["rig", "suspension_bench", "--program", "triangle", "--set", "effects.strut_friction.enabled=true", "--out"])
        .arg(d.join("tri.csv"))
        .output()
        .unwrap();
    assert!(rig.status.success(), "{}", String::from_utf8_lossy(&rig.stderr));
    let exp = d.join("e.toml");
    std::fs::write(
        &exp,
        "rig = \"suspension_bench\"\nmeasurements = \"tri.csv\"\ncorner = \"FL\"\ndrive = [\"susp.FL.travel\"]\ncompare = [\"bench.force\"]\n",
    )
    .unwrap();
    let out = wheelload().arg("diagnose").arg(&exp).arg("--json").arg(d.join("d.json")).output().unwrap();
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let v: serde_json::Value = serde_json::from_str(&std::fs::read_to_string(d.join("d.json")).unwrap()).unwrap();
    let names: Vec<&str> = v["not_identifiable"].as_array().unwrap().iter().map(|n| n.as_str().unwrap()).collect();
    let mut unique = names.clone();
    unique.sort();
    unique.dedup();
    assert_eq!(names.len(), unique.len(), "{names:?}");
    assert!(names.contains(&"damper_asymmetry"), "{names:?}");
    let _ = std::fs::remove_dir_all(&d);
}
