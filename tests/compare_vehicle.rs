//! `analysis::compare` on a vehicle experiment: the "measurement" is the built-in ISO 7401 step run natively
//! with the default car (closed-loop speed hold, step steering), written as CSV; the experiment drives the same
//! manoeuvre by the measured `driver.sw_angle` (table steering) and compares `wheel.FL.Fz`. The same car must
//! reproduce its own record (NRMSE < 1 %, R > 0.9); a car with a 30 % stiffer front spring must score worse. A
//! braking record replayed on its measured speed `body.vx` must give back the speed, a_x and the load transfer.
use std::path::Path;
use wheelload::analysis::compare::compare_experiment;
use wheelload::model::vehicle::Vehicle;
use wheelload::sim::maneuver;
use wheelload::sim::run::{run, RunOptions};

fn experiment(d: &Path, extra: &str) -> std::path::PathBuf {
    let p = d.join("exp.toml");
    std::fs::write(
        &p,
        format!(
            "rig = \"vehicle\"\nmaneuver = \"iso7401_step\"\nmeasurements = \"meas.csv\"\ndrive = [\"driver.sw_angle\"]\ncompare = [\"wheel.FL.Fz\"]\n{extra}"
        ),
    )
    .unwrap();
    p
}

#[test]
fn vehicle_rig_replays_the_measured_steering() {
    let d = std::env::temp_dir().join(format!("wheelload_compare_vehicle_{}", std::process::id()));
    std::fs::create_dir_all(&d).unwrap();
    let car = Vehicle::default_car();
    let (m, base) = maneuver::load("iso7401_step").unwrap();
    let rec = run(&car, &m, &base, &RunOptions { sample_rate: None, progress: false }).unwrap();
    let (sw, fz) = (rec.channel("driver.sw_angle").unwrap(), rec.channel("wheel.FL.Fz").unwrap());
    let mut s = String::from("time,driver.sw_angle,wheel.FL.Fz\n");
    for k in 0..rec.len() {
        s.push_str(&format!("{:?},{:?},{:?}\n", rec.time[k], sw[k], fz[k]));
    }
    std::fs::write(d.join("meas.csv"), s).unwrap();

    let same = compare_experiment(&experiment(&d, "")).unwrap();
    let m0 = &same.channels[0].metrics;
    println!("same car: NRMSE {:.5}, R {:.4}, D ratio {:.4}", m0.nrmse, m0.iso18571.rating, m0.damage_ratio);
    assert!(m0.nrmse < 0.01, "NRMSE {}", m0.nrmse);
    assert!(m0.iso18571.rating > 0.9, "{:?}", m0.iso18571);

    let k = car.params.axle.front.spring.rate * 1.3;
    let stiff = compare_experiment(&experiment(&d, &format!("set = [\"axle.front.spring.rate={k}\"]\n"))).unwrap();
    let m1 = &stiff.channels[0].metrics;
    println!("stiffer front spring: NRMSE {:.5}, R {:.4}, D ratio {:.4}", m1.nrmse, m1.iso18571.rating, m1.damage_ratio);
    assert!(m1.nrmse > m0.nrmse, "{} vs {}", m1.nrmse, m0.nrmse);

    std::fs::write(
        d.join("bad.toml"),
        "rig = \"vehicle\"\nmaneuver = \"iso7401_step\"\nmeasurements = \"meas.csv\"\ndrive = [\"wheel.FL.Fz\"]\ncompare = [\"driver.sw_angle\"]\n",
    )
    .unwrap();
    let e = wheelload::error::chain(&compare_experiment(&d.join("bad.toml")).unwrap_err());
    assert!(e.contains("cannot be driven by 'wheel.FL.Fz'"), "{e}");
    let _ = std::fs::remove_dir_all(&d);
}

#[test]
fn vehicle_rig_follows_the_measured_speed_through_a_braking() {
    // The record: the built-in straight-line braking (closed-loop deceleration target) run natively. The
    // experiment drives the same manoeuvre by the measured forward speed `body.vx` instead of its brake
    // controller: the speed driver must follow it (PI with the history's slope as feed-forward), so the speed
    // and the deceleration, and with them the front wheel's load transfer, come back.
    let d = std::env::temp_dir().join(format!("wheelload_compare_vehicle_speed_{}", std::process::id()));
    std::fs::create_dir_all(&d).unwrap();
    let car = Vehicle::default_car();
    let (m, base) = maneuver::load("braking").unwrap();
    let rec = run(&car, &m, &base, &RunOptions { sample_rate: Some(200.0), progress: false }).unwrap();
    let names = ["body.vx", "body.ax", "wheel.FL.Fz", "driver.drive_torque", "driver.brake_torque"];
    let cols: Vec<Vec<f64>> = names.iter().map(|n| rec.channel(n).unwrap()).collect();
    let mut s = format!("time,{}\n", names.join(","));
    for k in 0..rec.len() {
        let row: Vec<String> = cols.iter().map(|c| format!("{:?}", c[k])).collect();
        s.push_str(&format!("{:?},{}\n", rec.time[k], row.join(",")));
    }
    std::fs::write(d.join("meas.csv"), s).unwrap();
    let exp = d.join("exp.toml");
    let text = "rig = \"vehicle\"\nmaneuver = \"braking\"\nmeasurements = \"meas.csv\"\ndrive = [\"body.vx\"]\ncompare = [\"body.vx\", \"body.ax\", \"wheel.FL.Fz\"]\n";
    std::fs::write(&exp, text).unwrap();
    let c = compare_experiment(&exp).unwrap();
    for ch in &c.channels {
        println!("{}: NRMSE {:.4}", ch.metrics.channel, ch.metrics.nrmse);
    }
    let nrmse = |n: &str| c.channels.iter().find(|ch| ch.metrics.channel == n).unwrap().metrics.nrmse;
    assert!(nrmse("body.vx") < 0.01, "speed NRMSE {}", nrmse("body.vx"));
    assert!(nrmse("body.ax") < 0.05 && nrmse("wheel.FL.Fz") < 0.05, "a_x {}, Fz {}", nrmse("body.ax"), nrmse("wheel.FL.Fz"));
    // The measured speed and the drive torques are two ways to drive the same axle: not both.
    std::fs::write(&exp, text.replace("drive = [\"body.vx\"]", "drive = [\"body.vx\", \"driver.drive_torque\", \"driver.brake_torque\"]")).unwrap();
    let err = wheelload::error::chain(&compare_experiment(&exp).expect_err("both speed drives is an error"));
    assert!(err.contains("body.vx") && err.contains("not both"), "{err}");
    let _ = std::fs::remove_dir_all(&d);
}
