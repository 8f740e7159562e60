//! The steering as a subsystem: rack and pinion, column torsion bar, kingpin inertia reflected to the rack,
//! steering effects (kingpin friction, power assist), `model::steering` and `VehicleModel::steering_derivatives`.
//! In: the steering-wheel angle (angle-driven, like the full vehicle's default), the front kingpin moments, the
//! vehicle speed (assist). Out: the rack's share of each front road-wheel angle δ = f(x_r) and its rate
//! g(x_r) ẋ_r, rack travel and force, steering-wheel torque. States: rack travel and rate (and, unused in angle
//! mode, the steering-wheel angle and rate, kept for the layout); memory: the steering effects'.

use super::{input, InputPort, Kind, Subsystem};
use crate::model::corner::Corner;
use crate::model::effects::{Effect, EffectState};
use crate::ports::OutputSink;
use crate::sim::assembly::VehicleModel;

pub struct SteeringSubsystem {
    model: VehicleModel,
    inputs: Vec<InputPort>,
    effects: EffectState,
}

const FRONTS: [Corner; 2] = [Corner::FL, Corner::FR];

impl SteeringSubsystem {
    pub fn new(model: VehicleModel, initial_speed: f64) -> Self {
        let mut inputs = vec![input("driver.sw_angle".into(), "rad", "steering-wheel angle, + left", 0.0)];
        for c in FRONTS {
            inputs.push(input(format!("wheel.{}.kingpin_moment", c.name()), "N.m", "kingpin moment from the contact wrench", 0.0));
        }
        inputs.push(input("body.vx".into(), "m/s", "vehicle speed (speed-dependent assist)", initial_speed));
        let effects = model.initial_effects();
        Self { model, inputs, effects }
    }

    /// The tyres' force on the rack: kingpin moments through the steer curves (N).
    fn rack_force(&self, rack: f64, u: &[f64]) -> f64 {
        let st = &self.model.p.steering;
        FRONTS.iter().enumerate().map(|(k, c)| u[1 + k] * st.wheel_angle(rack, c.side()).1).sum()
    }
}

impl Subsystem for SteeringSubsystem {
    fn kind(&self) -> Kind {
        Kind::Steering
    }
    fn corner(&self) -> Option<Corner> {
        None
    }
    fn inputs(&self) -> &[InputPort] {
        &self.inputs
    }
    fn initial_state(&self) -> Vec<f64> {
        vec![0.0; 4]
    }
    fn derivatives(&self, x: &[f64], u: &[f64], _tau: f64, dx: &mut [f64]) {
        let s = [x[0], x[1], x[2], x[3]];
        let (d, _) = self.model.steering_derivatives(s, (u[0], 0.0), self.rack_force(x[0], u), &self.effects, self.model.step);
        dx.copy_from_slice(&d);
    }
    fn after_step(&mut self, x: &mut [f64], u: &[f64], h: f64) {
        // Angle-driven: the steering-wheel states follow the input (as in the full vehicle).
        x[2] = u[0];
        self.model.update_steering_effects([x[0], x[1], u[0], 0.0], u[3], h, &mut self.effects);
    }
    fn outputs(&self, x: &[f64], u: &[f64], out: &mut dyn OutputSink) {
        let st = &self.model.p.steering;
        for c in FRONTS {
            let (delta, g) = st.wheel_angle(x[0], c.side());
            out.put("steer", Some(c), "angle", "rad", "rack share of the road-wheel angle, + left", delta);
            out.put("steer", Some(c), "angle_rate", "rad/s", "its rate", g * x[1]);
        }
        let s = [x[0], x[1], x[2], x[3]];
        let (_, t_tb) = self.model.steering_derivatives(s, (u[0], 0.0), self.rack_force(x[0], u), &self.effects, self.model.step);
        out.put("steer", None, "sw_angle", "rad", "steering-wheel angle, + left", u[0]);
        out.put("steer", None, "sw_torque", "N.m", "steering-wheel (torsion-bar) torque", t_tb);
        out.put("steer", None, "rack", "m", "rack travel, + steers left", x[0]);
        out.put("steer", None, "rack_rate", "m/s", "rack velocity", x[1]);
        out.put("steer", None, "rack_force", "N", "rack force from the tyres (kingpin moments through the steer curve)", self.rack_force(x[0], u));
        out.put(
            "steer",
            None,
            "assist_torque",
            "N.m",
            "power-assist torque at the pinion (steering_assist effect)",
            self.model.p.effects.steering_assist.active() * self.effects.steering_assist,
        );
    }
    fn memory(&self) -> Vec<f64> {
        self.effects.to_vec()
    }
    fn set_memory(&mut self, m: &[f64]) -> Result<(), String> {
        self.effects = EffectState::from_slice(m).ok_or("steering memory: wrong length")?;
        Ok(())
    }
    fn step(&self) -> f64 {
        self.model.step
    }
}
