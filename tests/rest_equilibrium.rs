//! The car starts in static equilibrium (`sim::equilibrium`): parked for an hour its wheel loads stay within 0.5 N
//! of their values at t = 0 and it moves less than a millimetre; the loads carry the weight exactly (closed form);
//! rolling, the loads start steady. Checked on the default car and on a vehicle file translated from Project
//! Chrono's Sedan (../shared/data/chrono_sedan, written by others, held out of the solver's tuning).

#[path = "common/cli.rs"]
mod common_cli;
#[path = "common/sim.rs"]
mod common_sim;
use common_sim::*;
use wheelload::model::vehicle::Vehicle;
use wheelload::sim::assembly::Inputs;
use wheelload::sim::simulation::Simulation;

const G: f64 = 9.81;
const WHEELS: [&str; 4] = ["FL", "FR", "RL", "RR"];

fn loads(sim: &mut Simulation) -> [f64; 4] {
    let s = Snapshot::take(sim, &Inputs::default());
    WHEELS.map(|c| s.get(&format!("tire.{c}.Fz")))
}

fn position(sim: &mut Simulation) -> [f64; 2] {
    let s = Snapshot::take(sim, &Inputs::default());
    [s.get("body.x"), s.get("body.y")]
}

/// Parks `v` for `duration` seconds with no input; returns the largest load change (N) and distance moved (m).
fn parked(v: &Vehicle, duration: f64) -> (f64, f64) {
    let mut sim = flat_sim(v, 0.0);
    let p = &v.params;
    let start = loads(&mut sim);
    let weight = (p.body.mass + 2.0 * (p.axle.front.unsprung_mass + p.axle.rear.unsprung_mass)) * G;
    let total: f64 = start.iter().sum();
    assert!((total - weight).abs() < 1e-6 * weight, "the loads at t = 0 sum to {total} N, the weight is {weight} N");
    let (mut worst, mut moved) = (0.0f64, 0.0f64);
    let h = sim.step_size();
    let every = (1.0 / h).round() as usize;
    for k in 1..=(duration / h).round() as usize {
        sim.step(&Inputs::default(), h);
        if k % every == 0 {
            let now = loads(&mut sim);
            worst = now.iter().zip(&start).fold(worst, |w, (a, b)| w.max((a - b).abs()));
            let [x, y] = position(&mut sim);
            moved = moved.max(x.hypot(y));
        }
    }
    (worst, moved)
}

/// Parks `v` for `duration` seconds: its loads stay within 0.5 N of t = 0 and it moves less than a millimetre.
fn assert_stays_parked(what: &str, v: &Vehicle, duration: f64) {
    let (worst, moved) = parked(v, duration);
    println!("{what} parked {duration} s: loads within {worst:.2e} N of t = 0, moved {moved:.2e} m");
    assert!(worst < 0.5, "a wheel load changed by {worst} N");
    assert!(moved < 1e-3, "the car moved {moved} m");
}

#[test]
fn the_default_car_parked_for_an_hour_keeps_its_loads_and_its_place() {
    assert_stays_parked("default car", &Vehicle::default_car(), 3600.0);
}

#[test]
fn the_chrono_sedan_parked_keeps_its_loads_and_its_place() {
    let data = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/data");
    let dir = common_cli::scratch_in("rest", "sedan");
    std::fs::copy(data.join("chrono_sedan/sedan.toml"), dir.join("sedan.toml")).unwrap();
    std::fs::copy(data.join("tir/Sedan_Pac02Tire.tir"), dir.join("Sedan_Pac02Tire.tir")).unwrap();
    let v = Vehicle::load(&dir.join("sedan.toml")).unwrap();
    assert_stays_parked("Chrono Sedan", &v, 600.0);
}

#[test]
fn a_car_with_the_ring_carcass_and_strut_friction_parked_keeps_its_loads() {
    let v = vehicle_with(&["effects.carcass.enabled=true", "effects.strut_friction.enabled=true"]);
    assert_stays_parked("ring carcass and strut friction", &v, 60.0);
}

#[test]
fn a_car_released_rolling_starts_with_steady_loads() {
    // Coasting at 80 km/h: the car decelerates by its rolling resistance and drag (about 0.25 m/s^2), which
    // shifts load forward slowly; released off equilibrium the loads jumped by about 57 N in the first 20 ms.
    let mut sim = flat_sim(&Vehicle::default_car(), 22.2222);
    let start = loads(&mut sim);
    let h = sim.step_size();
    let mut worst = 0.0f64;
    for _ in 0..(0.5 / h).round() as usize {
        sim.step(&Inputs::default(), h);
        worst = loads(&mut sim).iter().zip(&start).fold(worst, |w, (a, b)| w.max((a - b).abs()));
    }
    println!("rolling start at 80 km/h: loads within {worst:.2} N over 0.5 s");
    assert!(worst < 2.0, "a wheel load changed by {worst} N in the first 0.5 s");
}
