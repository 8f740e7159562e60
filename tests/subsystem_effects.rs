//! Every effect's parameters are in the modelDescription of each subsystem FMU it acts in, and in no other.
//! "Acts in" is measured, not read from the descriptors: the split vehicle runs natively (the same subsystems
//! the FMUs wrap) through a weave on a wavy road with brake pulses, every member's inputs are recorded, and each
//! member is replayed open loop on its own inputs with one effect switched (on, or for an effect on by default,
//! at another amplitude). A member whose outputs move acts with that effect; the exported FMU of that member must
//! expose the effect's parameters as FMI variables.

use quick_xml::events::Event;
use std::collections::BTreeSet;
use std::io::Read;
use wheelload::cli::export;
use wheelload::model::corner::Corner;
use wheelload::model::effects::CATALOGUE;
use wheelload::model::road::FlatRoad;
use wheelload::model::vehicle::Vehicle;
use wheelload::sim::integrator::Method;
use wheelload::sim::subsystem::master::{LocalMember, Master};
use wheelload::sim::subsystem::runner::SubsystemSim;
use wheelload::sim::subsystem::{build, split_members, Kind};

const H: f64 = 1e-3;
const STEPS: usize = 1500;
const SPEED: f64 = 15.0;

fn sim(kind: Kind, corner: Option<Corner>, v: &Vehicle) -> SubsystemSim {
    SubsystemSim::new(build(kind, corner, v, Box::new(FlatRoad), SPEED).unwrap(), Method::from_order(v.params.solver.order).unwrap())
}

/// The vehicle of the base run: the bump stop touches at the design height, so any jounce engages it.
fn base_vehicle() -> Vehicle {
    let mut v = Vehicle::default_car();
    v.set_value("effects.bump_stop.stop.jounce_clearance", 0.0).unwrap();
    v
}

/// Each member's inputs at every communication point of the composed run.
fn recorded_inputs(v: &Vehicle) -> Vec<Vec<Vec<f64>>> {
    let members: Vec<LocalMember> = split_members().into_iter().map(|(k, c)| LocalMember::new(sim(k, c, v))).collect();
    let mut master = Master::new(members, 4).unwrap();
    let sys = master.system_inputs.clone();
    let mut rec = vec![Vec::new(); master.members.len()];
    for k in 0..STEPS {
        let t = k as f64 * H;
        let values: Vec<f64> = sys
            .iter()
            .map(|s| match s.as_str() {
                "driver.sw_angle" => 0.08 * (2.0 * std::f64::consts::PI * 1.5 * t).sin(),
                "driver.brake_torque" => {
                    if (t * 2.0).fract() < 0.3 {
                        1500.0
                    } else {
                        0.0
                    }
                }
                "driver.drive_torque" => 0.0,
                // A wavy road, out of phase left and right: heave, roll and travel rates of ±0.1 m/s.
                road => {
                    let side = if road.contains("FL") || road.contains("RL") { 1.0 } else { -1.0 };
                    0.006 * (2.0 * std::f64::consts::PI * 4.0 * t + side).sin()
                }
            })
            .collect();
        master.exchange(&values).unwrap();
        for (m, r) in master.members.iter().zip(rec.iter_mut()) {
            r.push(m.sim.u.clone());
        }
        master.step(H).unwrap();
    }
    rec
}

/// One member run open loop on recorded inputs: its outputs at every communication point.
fn replay(mut s: SubsystemSim, inputs: &[Vec<f64>]) -> Vec<Vec<f64>> {
    let mut rows = Vec::new();
    for u in inputs {
        s.u.copy_from_slice(u);
        let mut y = Vec::new();
        s.outputs(&mut y);
        rows.push(y);
        s.step(H).unwrap();
    }
    rows
}

/// The largest output change relative to the output's own range (0 when nothing moves).
fn largest_change(a: &[Vec<f64>], b: &[Vec<f64>]) -> f64 {
    (0..a[0].len())
        .map(|j| {
            let col = |r: &[Vec<f64>]| r.iter().map(|row| row[j]).collect::<Vec<f64>>();
            let (x, y) = (col(a), col(b));
            let range = (y.iter().cloned().fold(f64::MIN, f64::max) - y.iter().cloned().fold(f64::MAX, f64::min)).max(1e-9);
            x.iter().zip(&y).map(|(p, q)| (p - q).abs()).fold(0.0, f64::max) / range
        })
        .fold(0.0, f64::max)
}

/// The parameter names of an exported FMU's modelDescription.xml.
fn fmu_parameters(fmu: &std::path::Path) -> BTreeSet<String> {
    let mut zip = zip::ZipArchive::new(std::fs::File::open(fmu).unwrap()).unwrap();
    let mut xml = String::new();
    zip.by_name("modelDescription.xml").unwrap().read_to_string(&mut xml).unwrap();
    let mut reader = quick_xml::Reader::from_str(&xml);
    let mut names = BTreeSet::new();
    loop {
        match reader.read_event().unwrap() {
            Event::Start(e) | Event::Empty(e) if e.name().as_ref() == b"ScalarVariable" => {
                let attr = |k: &[u8]| e.attributes().flatten().find(|a| a.key.as_ref() == k).map(|a| String::from_utf8(a.value.to_vec()).unwrap());
                if attr(b"causality").as_deref() == Some("parameter") {
                    names.insert(attr(b"name").unwrap());
                }
            }
            Event::Eof => break,
            _ => {}
        }
    }
    names
}

#[test]
fn each_subsystem_fmu_exposes_exactly_the_effects_that_act_in_it() {
    let base = base_vehicle();
    let inputs = recorded_inputs(&base);
    let dir = std::env::temp_dir().join(format!("wheelload-subsystem-effects-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let binary = wheelload::fmu::binaries::find().unwrap();
    let members = split_members();
    let exposed: Vec<BTreeSet<String>> = members
        .iter()
        .map(|&(k, c)| {
            let path = dir.join(format!("{}.fmu", k.instance(c)));
            export::write_member(&base, None, k, c, &binary, &path).unwrap();
            fmu_parameters(&path)
        })
        .collect();
    let baseline: Vec<Vec<Vec<f64>>> = members.iter().zip(&inputs).map(|(&(k, c), u)| replay(sim(k, c, &base), u)).collect();
    let mut acting_somewhere = 0;
    for d in CATALOGUE.iter().filter(|d| d.split) {
        let mut v = base.clone();
        let on = v.effect_enabled(d.name);
        // An effect on by default is moved to half its amplitude; the others switched on at their default.
        let amplitude = v.params.effects.switch_of(d.name).unwrap().amplitude;
        v.set_effect(d.name, if on { 0.5 * amplitude } else { amplitude }).unwrap();
        if d.acts_with.is_some_and(|other| !v.params.effects.acts(other)) {
            continue; // it modifies an effect the split does not have
        }
        let keys: Vec<String> = {
            let mut p = v.params.clone();
            wheelload::params::flatten(&mut p).into_iter().map(|f| f.key).filter(|k| k.starts_with(&d.prefix())).collect()
        };
        for (m, &(k, c)) in members.iter().enumerate() {
            let change = largest_change(&replay(sim(k, c, &v), &inputs[m]), &baseline[m]);
            let acts = change > 1e-6;
            acting_somewhere += acts as usize;
            let has = keys.iter().filter(|key| exposed[m].contains(*key)).count();
            let who = k.instance(c);
            println!("{:<20} {who:<10} output change {change:.2e}, {has}/{} parameters exposed", d.name, keys.len());
            if acts {
                assert_eq!(has, keys.len(), "{} acts in {who} (outputs move by {change:.2e} of range) but {who}.fmu lacks some of {keys:?}", d.name);
            } else {
                assert_eq!(has, 0, "{who}.fmu exposes {} although it does not act there", d.name);
            }
        }
    }
    assert!(acting_somewhere >= 9, "the run excites every split effect somewhere ({acting_somewhere} pairs)");
    let _ = std::fs::remove_dir_all(&dir);
}
