//! `wheelload rig NAME`: a rig with prescribed inputs from a CSV time history or a built-in program.

use super::error::InputProblem;
use super::CliError;
use crate::model::corner::Corner;
use crate::sim::assembly::{SteeringInput, VehicleModel};
use crate::sim::record::Record;
use crate::sim::rigs::kc_rig::{self, KcInput};
use crate::sim::rigs::tire_rig::{Pad, TireRig};
use crate::sim::rigs::{steering_rig, suspension_bench};
use std::path::Path;

pub struct Args<'a> {
    pub name: &'a str,
    pub vehicle: Option<&'a Path>,
    pub set: &'a [String],
    pub corner: &'a str,
    pub input: Option<&'a Path>,
    pub program: Option<&'a str>,
    /// Steering rig: tyre stand-in stiffness at the rack (N/m) and the vehicle speed for the assist (m/s, default
    /// 10); tyre rig: the flat-track's belt speed (m/s, default 0 = the standing pad).
    pub rack_stiffness: f64,
    pub speed: Option<f64>,
    pub out: &'a Path,
    /// Optional JSON summary of the record written: per channel name, unit, min, max, mean.
    pub json: Option<&'a Path>,
}

pub fn run(a: &Args) -> Result<(), CliError> {
    simulate_rig(a)?;
    let Some(j) = a.json else { return Ok(()) };
    // The record as written (staged until the command ends).
    let written = crate::output::read_back(a.out).map_err(CliError::file(a.out))?;
    let rec = crate::sim::record::parse_csv_with(&String::from_utf8_lossy(&written), a.out, None)?;
    let channels: Vec<_> = rec
        .names
        .iter()
        .enumerate()
        .map(|(i, n)| {
            let c: Vec<f64> = rec.rows.iter().map(|r| r[i]).collect();
            let (lo, hi) = c.iter().fold((f64::INFINITY, f64::NEG_INFINITY), |(l, h), v| (l.min(*v), h.max(*v)));
            serde_json::json!({ "name": n, "unit": rec.units[i], "min": lo, "max": hi, "mean": c.iter().sum::<f64>() / c.len().max(1) as f64 })
        })
        .collect();
    let dt = if rec.time.len() > 1 { rec.time[1] - rec.time[0] } else { 0.0 };
    let v = serde_json::json!({ "rig": a.name, "file": a.out, "samples": rec.len(), "dt": dt, "channels": channels });
    let text = serde_json::to_string_pretty(&v)?;
    crate::sim::record::write_atomic(j, text.as_bytes()).map_err(CliError::from)
}

fn simulate_rig(a: &Args) -> Result<(), CliError> {
    let speed = a.speed.unwrap_or(0.0);
    if !(a.rack_stiffness.is_finite() && a.rack_stiffness >= 0.0 && speed.is_finite() && speed >= 0.0) {
        return Err(format!("--rack-stiffness {} / --speed {speed}: must be finite and not negative", a.rack_stiffness).into());
    }
    let corner = Corner::parse(a.corner).ok_or_else(|| format!("--corner {}: one of FL FR RL RR", a.corner))?;
    let vehicle = super::load_vehicle(a.vehicle, a.set)?;
    match a.name {
        "suspension_bench" => {
            let travel_name = format!("susp.{}.travel", corner.name());
            let dt = 1e-3;
            let (time, travel) = match (a.input, a.program) {
                (Some(f), None) => {
                    let rec = Record::read_csv(f)?;
                    let z = rec.channel(&travel_name).ok_or_else(|| CliError::input(f)(InputProblem::NoColumn { column: travel_name.clone(), unit: "m" }))?;
                    let t = rec.time.clone();
                    uniform_step(&t).map_err(CliError::input(f))?;
                    (t, z)
                }
                (None, Some(p)) => {
                    let z = suspension_bench::program(p, dt)?;
                    ((0..z.len()).map(|k| k as f64 * dt).collect(), z)
                }
                _ => return Err("give either --input FILE.csv or --program NAME".into()),
            };
            let step = if time.len() > 1 { time[1] - time[0] } else { dt };
            let model = VehicleModel::new(&vehicle, SteeringInput::Angle)?;
            let force = suspension_bench::run(&model, corner, &travel, step);
            let mut rec = Record::new(&[travel_name.as_str(), "bench.force"], &["m", "N"]);
            for k in 0..time.len() {
                rec.push(time[k], &[travel[k], force[k]]);
            }
            rec.write_csv(a.out)?;
            println!("suspension_bench {}: {} samples -> {}", corner.name(), time.len(), a.out.display());
            Ok(())
        }
        "kc_rig" => {
            let c = corner.name();
            let dt = 1e-3;
            let inputs: Vec<(f64, KcInput)> = match (a.input, a.program) {
                (Some(f), None) => {
                    let rec = Record::read_csv(f)?;
                    uniform_step(&rec.time).map_err(CliError::input(f))?;
                    let col = |q: &str, required: bool| -> Result<Vec<f64>, CliError> {
                        match rec.channel(q) {
                            Some(v) => Ok(v),
                            None if !required => Ok(vec![0.0; rec.len()]),
                            None => Err(CliError::input(f)(InputProblem::NoColumn { column: q.to_string(), unit: "" })),
                        }
                    };
                    let z = col(&format!("susp.{c}.travel"), true)?;
                    let (fx, fy, mz) = (col(&format!("tire.{c}.Fx"), false)?, col(&format!("tire.{c}.Fy"), false)?, col(&format!("tire.{c}.Mz"), false)?);
                    (0..rec.len()).map(|k| (rec.time[k], KcInput { travel: z[k], fx: fx[k], fy: fy[k], mz: mz[k] })).collect()
                }
                (None, Some("bounce")) => suspension_bench::triangle(0.08, 0.01, 1.0, dt)
                    .into_iter()
                    .enumerate()
                    .map(|(k, z)| (k as f64 * dt, KcInput { travel: z, ..Default::default() }))
                    .collect(),
                (None, Some("lateral_compliance")) => suspension_bench::triangle(3000.0, 1000.0, 1.0, dt)
                    .into_iter()
                    .enumerate()
                    .map(|(k, f)| (k as f64 * dt, KcInput { fy: f, ..Default::default() }))
                    .collect(),
                (None, Some(p)) => return Err(format!("unknown kc_rig program '{p}' (bounce, lateral_compliance)").into()),
                _ => return Err("give either --input FILE.csv or --program NAME".into()),
            };
            let samples: Vec<KcInput> = inputs.iter().map(|(_, i)| *i).collect();
            let out = kc_rig::run(&vehicle.params, corner, &samples);
            let names: Vec<String> = ["susp.{c}.travel", "tire.{c}.Fy", "wheel.{c}.toe", "wheel.{c}.camber", "wheel.{c}.lateral", "wheel.{c}.longitudinal"]
                .iter()
                .map(|n| n.replace("{c}", c))
                .collect();
            let refs: Vec<&str> = names.iter().map(|s| s.as_str()).collect();
            let mut rec = Record::new(&refs, &["m", "N", "rad", "rad", "m", "m"]);
            for ((t, i), o) in inputs.iter().zip(&out) {
                rec.push(*t, &[i.travel, i.fy, o.toe, o.camber, o.lateral, o.longitudinal]);
            }
            rec.write_csv(a.out)?;
            println!("kc_rig {c}: {} samples -> {}", out.len(), a.out.display());
            Ok(())
        }
        "steering_rig" => {
            let dt = 1e-3;
            let (time, sw, force) = match (a.input, a.program) {
                (Some(f), None) => {
                    let rec = Record::read_csv(f)?;
                    uniform_step(&rec.time).map_err(CliError::input(f))?;
                    let sw = rec
                        .channel("steer.sw_angle")
                        .ok_or_else(|| CliError::input(f)(InputProblem::NoColumn { column: "steer.sw_angle".into(), unit: "rad" }))?;
                    let force = rec.channel("steer.rack_load").unwrap_or_else(|| vec![0.0; rec.len()]);
                    (rec.time.clone(), sw, force)
                }
                (None, Some("sweep")) => {
                    // ±90 deg at 30 deg/s, two cycles.
                    let sw = suspension_bench::triangle(std::f64::consts::FRAC_PI_2, std::f64::consts::PI / 6.0, 2.0, dt);
                    ((0..sw.len()).map(|k| k as f64 * dt).collect(), sw.clone(), vec![0.0; sw.len()])
                }
                (None, Some(p)) => return Err(format!("unknown steering_rig program '{p}' (sweep)").into()),
                _ => return Err("give either --input FILE.csv or --program NAME".into()),
            };
            let step = if time.len() > 1 { time[1] - time[0] } else { dt };
            let out = steering_rig::run(&vehicle, &sw, &force, a.rack_stiffness, a.speed.unwrap_or(steering_rig::DEFAULT_SPEED), step)?;
            let names: Vec<&str> = std::iter::once("steer.sw_angle").chain(steering_rig::OUTPUTS.map(|o| o.0)).collect();
            let units: Vec<&str> = std::iter::once("rad").chain(steering_rig::OUTPUTS.map(|o| o.1)).collect();
            let mut rec = Record::new(&names, &units);
            for k in 0..time.len() {
                let row: Vec<f64> = std::iter::once(sw[k]).chain(out.row(k)).collect();
                rec.push(time[k], &row);
            }
            rec.write_csv(a.out)?;
            println!("steering_rig: {} samples -> {}", time.len(), a.out.display());
            Ok(())
        }
        "tire_rig" => {
            let dt = 1e-3;
            let model = VehicleModel::new(&vehicle, SteeringInput::Angle)?;
            let rig = TireRig::new(&model, corner).rolling(a.speed.unwrap_or(0.0));
            let (time, pad) = match (a.input, a.program) {
                (Some(f), None) => {
                    let rec = Record::read_csv(f)?;
                    uniform_step(&rec.time).map_err(CliError::input(f))?;
                    let names = ["pad.z", "pad.x", "pad.y", "pad.yaw"];
                    if names.iter().all(|n| rec.index(n).is_none()) {
                        return Err(CliError::input(f)(InputProblem::NoneOf { columns: names.to_vec(), units: "m, m, m, rad" }));
                    }
                    let col = |q: &str| rec.channel(q).unwrap_or_else(|| vec![0.0; rec.len()]);
                    let (z, x, y, yaw) = (col("pad.z"), col("pad.x"), col("pad.y"), col("pad.yaw"));
                    let pad = (0..rec.len()).map(|k| Pad { z: z[k], x: x[k], y: y[k], yaw: yaw[k] }).collect();
                    (rec.time.clone(), pad)
                }
                (None, Some(p)) => {
                    let pad = rig.program(p, dt)?;
                    ((0..pad.len()).map(|k| k as f64 * dt).collect(), pad)
                }
                _ => return Err("give either --input FILE.csv or --program NAME".into()),
            };
            let step = if time.len() > 1 { time[1] - time[0] } else { dt };
            let out = rig.run(&pad, step);
            let c = corner.name();
            let mut names: Vec<String> = ["pad.z", "pad.x", "pad.y", "pad.yaw"].iter().map(|s| s.to_string()).collect();
            let mut units: Vec<&str> = vec!["m", "m", "m", "rad"];
            for (q, u) in [("Fx", "N"), ("Fy", "N"), ("Fz", "N"), ("Mx", "N.m"), ("My", "N.m"), ("Mz", "N.m")] {
                names.push(format!("wheel.{c}.{q}"));
                units.push(u);
            }
            for (q, u) in [("x", "m"), ("y", "m"), ("z", "m"), ("camber", "rad"), ("windup", "rad"), ("yaw", "rad")] {
                names.push(format!("ring.{c}.{q}"));
                units.push(u);
            }
            for group in ["carcass", "contact"] {
                for (q, u) in [("x", "m"), ("y", "m"), ("z", "m"), ("yaw", "rad")] {
                    names.push(format!("{group}.{c}.{q}"));
                    units.push(u);
                }
            }
            let refs: Vec<&str> = names.iter().map(|s| s.as_str()).collect();
            let mut rec = Record::new(&refs, &units);
            for k in 0..time.len() {
                let (p, o) = (&pad[k], &out[k]);
                let mut row = vec![p.z, p.x, p.y, p.yaw];
                row.extend_from_slice(&o.wheel);
                row.extend_from_slice(&o.ring);
                row.extend_from_slice(&o.carcass);
                row.extend_from_slice(&o.contact);
                rec.push(time[k], &row);
            }
            rec.write_csv(a.out)?;
            let note = if model.ring(corner).is_rigid() { " (carcass effect off: rigid tyre; --set effects.carcass.enabled=true)" } else { "" };
            println!("tire_rig {c}: {} samples -> {}{note}", time.len(), a.out.display());
            Ok(())
        }
        other => Err(format!("unknown rig '{other}' (available: suspension_bench, kc_rig, steering_rig, tire_rig)").into()),
    }
}

/// The rig needs a uniform sample time; the error says where it is not.
fn uniform_step(t: &[f64]) -> Result<(), InputProblem> {
    if t.len() < 2 {
        return Err(InputProblem::TooFewSamples);
    }
    let h = t[1] - t[0];
    if !(h > 0.0) {
        return Err(InputProblem::TimeNotIncreasing);
    }
    if let Some(k) = t.windows(2).position(|w| ((w[1] - w[0]) - h).abs() > 1e-6 * h.max(1e-9) + 1e-12) {
        return Err(InputProblem::NonUniformTime { row: k + 2, t: t[k + 1] });
    }
    Ok(())
}
