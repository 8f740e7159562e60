//! Helpers shared by the vehicle tests (included with `#[path = "common/sim.rs"] mod common_sim;`).
#![allow(dead_code)]

use wheelload::model::road::FlatRoad;
use wheelload::model::vehicle::Vehicle;
use wheelload::ports::Port;
use wheelload::sim::assembly::{Inputs, SteeringInput, VehicleModel};
use wheelload::sim::simulation::Simulation;

pub fn vehicle_with(sets: &[&str]) -> Vehicle {
    let mut v = Vehicle::default_car();
    for s in sets {
        v.set(s).unwrap_or_else(|e| panic!("{s}: {e}"));
    }
    v
}

pub fn flat_sim(v: &Vehicle, speed: f64) -> Simulation {
    let model = VehicleModel::new(v, SteeringInput::Angle).expect("model");
    Simulation::new(model, Box::new(FlatRoad), speed)
}

/// Named output values at the current state.
pub struct Snapshot {
    pub ports: Vec<Port>,
    pub values: Vec<f64>,
}

impl Snapshot {
    pub fn take(sim: &mut Simulation, inp: &Inputs) -> Self {
        sim.refresh(inp);
        let mut values = Vec::new();
        sim.output_values(inp, &mut values);
        Self { ports: sim.output_ports(), values }
    }
    pub fn get(&self, name: &str) -> f64 {
        let i = self.ports.iter().position(|p| p.name == name).unwrap_or_else(|| panic!("no output {name}"));
        self.values[i]
    }
}

/// Runs with constant inputs for `duration` seconds.
pub fn hold(sim: &mut Simulation, inp: &Inputs, duration: f64) {
    let h = sim.step_size();
    let n = (duration / h).round() as usize;
    for _ in 0..n {
        sim.step(inp, h);
    }
    assert!(sim.is_finite(), "diverged at t = {}", sim.t);
}
