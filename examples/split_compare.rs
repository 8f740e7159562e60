//! Composed split vehicle (in process) against the monolithic model on a manoeuvre with open-loop inputs.
use wheelload::analysis::experiment::interp;
use wheelload::model::vehicle::Vehicle;
use wheelload::sim::maneuver;
use wheelload::sim::run::{build_road, run, RunOptions};
use wheelload::sim::subsystem::master::{LocalMember, Master};
use wheelload::sim::subsystem::runner::SubsystemSim;
use wheelload::sim::subsystem::{build, split_members};

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let name = args.first().map_or("tests/fmu/step_open_loop.toml", |s| s.as_str());
    let h: f64 = args.get(1).map_or(0.001, |s| s.parse().unwrap());
    let v = Vehicle::default_car();
    let (m, dir) = maneuver::load(name).unwrap();
    // The monolithic FMU at a communication step h integrates with sub-steps of h (when h < solver.step).
    let mut vm = v.clone();
    vm.set(&format!("solver.step={}", h.min(v.params.solver.step))).unwrap();
    let mono = run(&vm, &m, &dir, &RunOptions { sample_rate: Some(1.0 / h), progress: false }).unwrap();
    let method = wheelload::sim::integrator::Method::from_order(v.params.solver.order).unwrap();
    let members: Vec<LocalMember> = split_members()
        .into_iter()
        .map(|(k, c)| LocalMember::new(SubsystemSim::new(build(k, c, &v, build_road(&m, &dir).unwrap(), m.initial_speed).unwrap(), method)))
        .collect();
    let mut master = Master::new(members, 4).unwrap();
    println!("system inputs {:?}", master.system_inputs);
    let chans: Vec<String> = mono.names.iter().filter(|n| n.starts_with("wheel.") && ["Fx", "Fy", "Fz", "Mx", "My", "Mz"].iter().any(|q| n.ends_with(&format!(".{q}")))).cloned().collect();
    let extra = ["body.yaw_rate", "body.ay", "susp.FL.travel"];
    let all: Vec<String> = chans.iter().cloned().chain(extra.iter().map(|s| s.to_string())).collect();
    let at: Vec<_> = all.iter().map(|n| master.locate(n).unwrap_or_else(|| panic!("{n}"))).collect();
    let sys: Vec<String> = master.system_inputs.clone();
    let mut rows: Vec<Vec<f64>> = Vec::new();
    let mut t = Vec::new();
    let n = (m.duration / h).round() as usize;
    for k in 0..=n {
        let tk = k as f64 * h;
        let values: Vec<f64> = sys.iter().map(|s| match s.as_str() {
            "driver.sw_angle" => interp(&mono.time, &mono.channel("driver.sw_angle").unwrap(), &[tk])[0],
            "driver.drive_torque" => interp(&mono.time, &mono.channel("driver.drive_torque").unwrap(), &[tk])[0],
            "driver.brake_torque" => interp(&mono.time, &mono.channel("driver.brake_torque").unwrap(), &[tk])[0],
            _ => 0.0,
        }).collect();
        master.exchange(&values).unwrap();
        rows.push(at.iter().map(|&a| master.value(a)).collect());
        t.push(tk);
        if k < n {
            master.step(h).unwrap();
        }
    }
    let mut worst: (f64, String) = (0.0, String::new());
    for (j, name) in all.iter().enumerate() {
        let a: Vec<f64> = rows.iter().map(|r| r[j]).collect();
        let b = interp(&mono.time, &mono.channel(name).unwrap(), &t);
        let range = b.iter().cloned().fold(f64::MIN, f64::max) - b.iter().cloned().fold(f64::MAX, f64::min);
        let rms = (a.iter().zip(&b).map(|(x, y)| (x - y).powi(2)).sum::<f64>() / a.len() as f64).sqrt();
        let kmax = (0..a.len()).max_by(|&i, &j| (a[i] - b[i]).abs().partial_cmp(&(a[j] - b[j]).abs()).unwrap()).unwrap();
        let late = a.iter().zip(&b).skip(a.len() / 5).map(|(x, y)| (x - y).powi(2)).sum::<f64>() / (a.len() - a.len() / 5) as f64;
        print!("max err {:.3} at t = {:.3}, rms after 20 %: {:.2e}  ", (a[kmax] - b[kmax]).abs(), t[kmax], late.sqrt() / range.max(1e-9));
        println!("{name:<16} rms/range {:.2e}  (range {range:.1}) first {:.2} vs {:.2}, mid {:.2} vs {:.2}", rms / range.max(1e-9), a[0], b[0], a[a.len() / 2], b[b.len() / 2]);
        if std::env::var("SHOW").ok().as_deref() == Some(name.as_str()) {
            let from: usize = std::env::var("FROM").ok().and_then(|f| f.parse::<f64>().ok()).map_or(0, |f| (f / h) as usize);
            for k in (from..(from + 60).min(a.len())).step_by(2) {
                println!("  t {:.3}  split {:.3}  mono {:.3}", t[k], a[k], b[k]);
            }
        }
        if j < chans.len() && rms / range > worst.0 {
            worst = (rms / range, name.clone());
        }
    }
    println!("worst wheel load {:.2e} ({})", worst.0, worst.1);
}
