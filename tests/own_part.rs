//! A tyre FMU carries its own part of the car only: its `.tir`, the tyre keys of the vehicle file and where it
//! sits on the car (`Mounting`: design pose and static load), nothing of the suspension, body, steering or
//! driveline, in its resources, its XML or its documentation; a supplier makes one from its `.tir` with no vehicle
//! at all. So do the steering FMU (its keys only) and the chassis (its keys and what the corners carry of it,
//! `Support`). Built from their part, they give bitwise what they give built from the whole car.

#[path = "common/cli.rs"]
mod common_cli;
#[path = "common/fmu_files.rs"]
mod common_fmu_files;
use common_cli::{scratch_in, wheelload};
use common_fmu_files::files;
use std::path::Path;
use wheelload::model::corner::Corner;
use wheelload::model::road::FlatRoad;
use wheelload::model::vehicle::Vehicle;
use wheelload::sim::integrator::Method;
use wheelload::sim::subsystem::runner::SubsystemSim;
use wheelload::sim::subsystem::{build, build_mounted, Kind, Neighbours};

/// The keys of the vehicle file (`wheelload params`) that are not the subsystem's: the others' parameters.
fn foreign_keys(kind: Kind, corner: Option<Corner>) -> Vec<String> {
    let mut p = Vehicle::default_car().params;
    wheelload::params::flatten(&mut p).into_iter().map(|f| f.key).filter(|k| !kind.exposes(k, corner)).collect()
}

/// The flattened keys of a TOML table (`a.b.c`).
fn keys(t: &toml::Table, prefix: &str, out: &mut Vec<String>) {
    for (k, v) in t {
        let key = if prefix.is_empty() { k.clone() } else { format!("{prefix}.{k}") };
        match v {
            toml::Value::Table(sub) => keys(sub, &key, out),
            _ => out.push(key),
        }
    }
}

fn assert_own_part_only(fmu: &Path, kind: Kind, corner: Option<Corner>) {
    let files = files(fmu);
    let vehicle = files.iter().find(|(n, _)| n == "resources/vehicle.toml").expect("the tyre's part of the vehicle file");
    let mut found = Vec::new();
    keys(&std::str::from_utf8(&vehicle.1).unwrap().parse().unwrap(), "", &mut found);
    assert!(!found.is_empty());
    for key in &found {
        assert!(kind.exposes(key, corner), "{}: resources/vehicle.toml holds {key}, not the {}'s", fmu.display(), kind.name());
    }
    // Every text file (resources, XML, documentation), the binary aside: no other subsystem's key by its name,
    // and the configuration names nothing of a vehicle file.
    let foreign = foreign_keys(kind, corner);
    assert!(foreign.len() > 50 && foreign.iter().any(|k| k.starts_with("axle.front.spring")), "{foreign:?}");
    for (name, bytes) in files.iter().filter(|(n, _)| !n.starts_with("binaries/")) {
        let text = String::from_utf8_lossy(bytes);
        for key in &foreign {
            assert!(!text.contains(&format!("{key}\"")) && !text.contains(&format!("{key}<")), "{}: {name} holds `{key}`", fmu.display());
        }
        let own_group = match kind {
            Kind::Steering => "[steering",
            Kind::Chassis => "[body",
            _ => "[tire",
        };
        for header in ["[axle", "[body", "[steering", "[driveline", "[tire"].into_iter().filter(|h| *h != own_group) {
            assert!(!text.contains(header), "{}: {name} holds a `{header}` table", fmu.display());
        }
    }
}

#[test]
fn the_tyres_steering_and_chassis_of_a_split_and_a_suppliers_tyre_hold_their_own_part_only() {
    let dir = scratch_in("own-part", "split");
    let o = wheelload().args(["export", "--split", "--out"]).arg(dir.join("split")).output().unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    for c in Corner::ALL {
        assert_own_part_only(&dir.join("split").join(format!("tire_{}.fmu", c.name())), Kind::Tire, Some(c));
    }
    assert_own_part_only(&dir.join("split").join("steering.fmu"), Kind::Steering, None);
    assert_own_part_only(&dir.join("split").join("chassis.fmu"), Kind::Chassis, None);
    // A supplier's tyre: a third-party file (Chrono's Sedan tyre), no vehicle.
    let tir = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/data/tir/Sedan_Pac02Tire.tir");
    let supplier = dir.join("supplier.fmu");
    let o = wheelload().args(["export", "--subsystem", "tire", "--corner", "FL", "--tire"]).arg(&tir).arg("--out").arg(&supplier).output().unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    assert_own_part_only(&supplier, Kind::Tire, Some(Corner::FL));
    let tir_text = std::fs::read(&tir).unwrap();
    assert!(files(&supplier).iter().any(|(n, b)| n == "resources/tire.tir" && *b == tir_text), "the supplier's file as it is");
    // --tire is for a tyre only.
    let o = wheelload().args(["export", "--subsystem", "corner", "--corner", "FL", "--tire"]).arg(&tir).arg("--out").arg(dir.join("x.fmu")).output().unwrap();
    assert!(!o.status.success() && String::from_utf8_lossy(&o.stderr).contains("--tire") && !dir.join("x.fmu").exists());
}

#[test]
fn a_tyre_the_steering_and_the_chassis_built_from_their_part_give_bitwise_what_the_whole_cars_give() {
    // A car other than the default (Chrono's Sedan and its tyre), so the part's missing keys, read as the
    // default car's, differ from the car's own.
    let data = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/data");
    let dir = scratch_in("own-part", "bitwise");
    std::fs::copy(data.join("chrono_sedan/sedan.toml"), dir.join("sedan.toml")).unwrap();
    std::fs::copy(data.join("tir/Sedan_Pac02Tire.tir"), dir.join("Sedan_Pac02Tire.tir")).unwrap();
    let sedan = Vehicle::load(&dir.join("sedan.toml")).unwrap();
    for (kind, c) in [(Kind::Tire, Some(Corner::FL)), (Kind::Tire, Some(Corner::RR)), (Kind::Steering, None), (Kind::Chassis, None)] {
        let files = wheelload::fmu::resources::ResourceFiles::for_subsystem(&sedan, None, kind, c).unwrap();
        files.write_into(&dir).unwrap();
        let text = |n: &str| std::fs::read_to_string(dir.join(n)).unwrap();
        let part = Vehicle::from_parts(&text("vehicle.toml"), "part", &text("tire.tir"), "tir").unwrap();
        let config: toml::Table = text("fmu.toml").parse().unwrap();
        let given = Neighbours {
            mounting: config.get("mounting").map(|m| m.clone().try_into().unwrap()),
            support: config.get("support").map(|m| m.clone().try_into().unwrap()),
        };
        let method = Method::from_order(sedan.params.solver.order).unwrap();
        let speed = 22.0;
        assert_eq!((given.mounting.is_some(), given.support.is_some()), (kind == Kind::Tire, kind == Kind::Chassis));
        let mut whole = SubsystemSim::new(build(kind, c, &sedan, Box::new(FlatRoad), speed).unwrap(), method);
        let mut from_part = SubsystemSim::new(build_mounted(kind, c, &part, Box::new(FlatRoad), speed, &given).unwrap(), method);
        assert_eq!(whole.u, from_part.u, "{c:?}: the inputs' starts (the design pose)");
        let (mut a, mut b) = (Vec::new(), Vec::new());
        for k in 0..500 {
            let t = k as f64 * 1e-3;
            // Every input moving (the tyre's wheel bouncing, steering, braking; the steering wheel turning and the
            // kingpin moments following).
            let mut u = whole.u.clone();
            for (j, v) in u.iter_mut().enumerate() {
                *v += 0.002 * (1.0 + j as f64 * 0.1) * (7.0 * t + j as f64).sin() * if j < 3 { 1.0 } else { v.abs().max(1.0) };
            }
            whole.u.copy_from_slice(&u);
            from_part.u.copy_from_slice(&u);
            whole.step(1e-3).unwrap();
            from_part.step(1e-3).unwrap();
            whole.outputs(&mut a);
            from_part.outputs(&mut b);
            assert!(a.iter().zip(&b).all(|(x, y)| x.to_bits() == y.to_bits()), "{} {c:?} at {t} s: {a:?} against {b:?}", kind.name());
        }
    }
}

#[test]
fn a_tyre_mounting_that_is_no_pose_is_refused_with_its_reason() {
    let dir = scratch_in("own-part", "bad-mounting");
    let car = Vehicle::default_car();
    let good = wheelload::fmu::resources::ResourceFiles::for_subsystem(&car, None, Kind::Tire, Some(Corner::FL)).unwrap();
    for (bad, reason) in
        [("axis = [0.0, 0.0, 0.0]", "unit axis"), ("static_load = -10.0", "positive static load"), ("centre = [1.0, nan, 0.3]", "finite centre")]
    {
        let field = bad.split(' ').next().unwrap();
        let mut files = good.clone();
        for (_, bytes) in files.0.iter_mut().filter(|(n, _)| n == "fmu.toml") {
            let text = String::from_utf8(bytes.clone()).unwrap();
            *bytes = text.lines().map(|l| if l.starts_with(&format!("{field} =")) { bad } else { l }).collect::<Vec<_>>().join("\n").into_bytes();
        }
        let err = files.model(&dir).err().unwrap_or_else(|| panic!("{bad}: accepted")).to_string();
        assert!(err.contains("fmu.toml") && err.contains(reason), "{bad}: {err}");
    }
}
