//! A 60 s ISO 8608 class C drive at 80 km/h: the model stays finite and each mean wheel load equals its
//! static load (the road's mean height is zero, so the mean vertical force must carry the weight alone).

use std::path::Path;
use wheelload::model::vehicle::Vehicle;
use wheelload::sim::assembly::{SteeringInput, VehicleModel};
use wheelload::sim::maneuver;
use wheelload::sim::run::{run, RunOptions};

#[test]
fn class_c_drive_is_finite_and_mean_loads_equal_static_loads() {
    let v = Vehicle::default_car();
    let (m, base) = maneuver::load("iso8608_road").unwrap();
    assert!((m.duration - 60.0).abs() < 1e-9 && (m.initial_speed - 80.0 / 3.6).abs() < 0.01);
    let rec = run(&v, &m, Path::new(&base), &RunOptions { sample_rate: Some(500.0), progress: false }).unwrap();
    let model = VehicleModel::new(&v, SteeringInput::Angle).unwrap();
    let t = rec.channel("time").unwrap_or_else(|| rec.time.clone());
    let skip = t.iter().position(|&x| x >= 2.0).unwrap();
    for (i, c) in ["FL", "FR", "RL", "RR"].iter().enumerate() {
        let fz = rec.channel(&format!("tire.{c}.Fz")).unwrap();
        assert!(fz.iter().all(|x| x.is_finite()));
        let mean = fz[skip..].iter().sum::<f64>() / (fz.len() - skip) as f64;
        let stat = model.design[i].static_load;
        let sd = (fz[skip..].iter().map(|x| (x - mean).powi(2)).sum::<f64>() / (fz.len() - skip) as f64).sqrt();
        println!("{c}: mean {mean:.1} N, static {stat:.1} N, dynamic sd {sd:.1} N");
        assert!(sd > 0.03 * stat, "{c}: the road should excite the wheel (sd {sd})");
        assert!((mean / stat - 1.0).abs() < 0.01, "{c}: mean {mean} vs static {stat}");
    }
}

/// Correlation of two equally long series.
fn correlation(a: &[f64], b: &[f64]) -> f64 {
    let n = a.len() as f64;
    let (ma, mb) = (a.iter().sum::<f64>() / n, b.iter().sum::<f64>() / n);
    let cov: f64 = a.iter().zip(b).map(|(x, y)| (x - ma) * (y - mb)).sum();
    let (va, vb): (f64, f64) = (a.iter().map(|x| (x - ma).powi(2)).sum(), b.iter().map(|y| (y - mb).powi(2)).sum());
    cov / (va * vb).sqrt()
}

fn sd(a: &[f64]) -> f64 {
    let m = a.iter().sum::<f64>() / a.len() as f64;
    (a.iter().map(|x| (x - m).powi(2)).sum::<f64>() / a.len() as f64).sqrt()
}

#[test]
fn a_long_straight_run_keeps_its_tracks_with_the_lane_keeping_driver_and_says_so_without_it() {
    use wheelload::sim::maneuver::SteeringSpec;
    use wheelload::sim::run::run_with_info;
    let v = Vehicle::default_car();
    let (mut m, base) = maneuver::load("iso8608_road").unwrap();
    m.duration = 200.0;
    let opt = RunOptions { sample_rate: Some(100.0), progress: false };
    let kept = run_with_info(&v, &m, &base, &opt).unwrap();
    m.steering = SteeringSpec::None;
    let drifted = run_with_info(&v, &m, &base, &opt).unwrap();
    // The last 50 s: the front tyres' deflections, the roll angle, the lateral position.
    let tail = |r: &wheelload::sim::record::Record, name: &str| {
        let (t, x) = (r.time.clone(), r.channel(name).unwrap());
        t.iter().zip(x).filter(|(t, _)| **t >= 150.0).map(|(_, x)| x).collect::<Vec<f64>>()
    };
    let front = |r| correlation(&tail(r, "tire.FL.deflection"), &tail(r, "tire.FR.deflection"));
    let y_kept = kept.record.channel("body.y").unwrap().iter().fold(0.0f64, |a, y| a.max(y.abs()));
    println!(
        "lane keeping: |y| <= {y_kept:.3} m, front correlation {:.3}, roll sd {:.2e} rad; no steering: correlation {:.4}, roll sd {:.2e} rad",
        front(&kept.record),
        sd(&tail(&kept.record, "body.roll")),
        front(&drifted.record),
        sd(&tail(&drifted.record, "body.roll"))
    );
    // Kept on its line, each wheel reads its own track: the two-track road rolls the car.
    assert!(y_kept < 0.05 && front(&kept.record) < 0.5, "{:?}", kept.notes);
    assert!(!kept.notes.iter().any(|n| n.contains("own track")), "{:?}", kept.notes);
    // Drifted across the centre line, both front wheels read the right-hand profile: the same input, no roll.
    assert!(front(&drifted.record) > 0.99 && sd(&tail(&drifted.record, "body.roll")) < 0.01 * sd(&tail(&kept.record, "body.roll")));
    assert!(drifted.notes.iter().any(|n| n.contains("left their own track") && n.contains("FL")), "{:?}", drifted.notes);
    // 200 s at 80 km/h is 4.4 km of a 1000 m road.
    assert!(kept.notes.iter().any(|n| n.contains("repeats every 1000 m")), "{:?}", kept.notes);
}
