//! The steering as a subsystem: rack and pinion, column torsion bar, kingpin inertia reflected to the rack,
//! steering effects (kingpin friction, power assist), `model::steering` and `VehicleModel::steering_derivatives`.
//! In: the steering-wheel angle (angle-driven, like the full vehicle's default), the front kingpin moments, the
//! vehicle speed (assist). Out: the rack's share of each front road-wheel angle δ = f(x_r) and its rate
//! g(x_r) ẋ_r, rack travel and force, steering-wheel torque. States: rack travel and rate (and, unused in angle
//! mode, the steering-wheel angle and rate, kept for the layout); memory: the steering effects'.

use super::{Kind, Subsystem, SubsystemError};
use crate::model::corner::Corner;
use crate::model::effects::{Effect, EffectState};
use crate::ports::{input_table, names, quantities, DependencyKind, Feedthrough, InputSource, InputValues, OutputSink, Port, PortDecl};
use crate::sim::assembly::{layout, VehicleModel};
use crate::sim::interface::{BODY_MOTION, BODY_V, KINGPIN_MOMENT, STEER_ANGLE, STEER_ANGLE_RATE};
use crate::sim::outputs::{put_steering, SteeringChannels};

/// The steering subsystem is angle-driven only (the full vehicle's also takes a torque, by its steering mode).
const SW_ANGLE: PortDecl = PortDecl::new("driver", "sw_angle", "rad", "steering-wheel angle, + left");

pub struct SteeringSubsystem {
    model: VehicleModel,
    inputs: Vec<Port>,
    initial_speed: f64,
    effects: EffectState,
}

const FRONTS: [Corner; 2] = [Corner::FL, Corner::FR];

/// The steering's inputs, as `read` gives them.
struct SteeringIn {
    sw_angle: f64,
    /// Front left and right kingpin moments (N m).
    kingpin: [f64; 2],
    speed: f64,
}

impl SteeringSubsystem {
    pub fn new(model: VehicleModel, initial_speed: f64) -> Self {
        let effects = model.initial_effects();
        let mut sub = Self { model, inputs: Vec::new(), initial_speed, effects };
        sub.inputs = input_table(|src| sub.read(src));
        sub
    }

    /// Reads the inputs in table order.
    fn read(&self, src: &mut dyn InputSource) -> SteeringIn {
        let sw_angle = src.get(&SW_ANGLE, None, 0.0);
        let kingpin = FRONTS.map(|c| src.get(&KINGPIN_MOMENT, Some(c), 0.0));
        let speed = src.get(&BODY_MOTION[BODY_V], None, self.initial_speed);
        SteeringIn { sw_angle, kingpin, speed }
    }

    /// The tyres' force on the rack: kingpin moments through the steer curves (N).
    fn rack_force(&self, rack: f64, u: &SteeringIn) -> f64 {
        let st = &self.model.p.steering;
        FRONTS.iter().enumerate().map(|(k, c)| u.kingpin[k] * st.wheel_angle(rack, c.side()).1).sum()
    }
}

impl Subsystem for SteeringSubsystem {
    fn kind(&self) -> Kind {
        Kind::Steering
    }
    fn corner(&self) -> Option<Corner> {
        None
    }
    fn inputs(&self) -> &[Port] {
        &self.inputs
    }
    fn initial_state(&self) -> Vec<f64> {
        vec![0.0; 4]
    }
    fn vehicle_states(&self) -> Vec<usize> {
        (layout::STEER..layout::STEER + 4).collect()
    }
    fn derivatives(&self, x: &[f64], u: &[f64], _tau: f64, dx: &mut [f64]) {
        let u = self.read(&mut InputValues::new(u));
        let s = [x[0], x[1], x[2], x[3]];
        let (d, _) = self.model.steering_derivatives(s, (u.sw_angle, 0.0), self.rack_force(x[0], &u), &self.effects, self.model.step);
        dx.copy_from_slice(&d);
    }
    fn after_step(&mut self, x: &mut [f64], u: &[f64], h: f64) {
        let u = self.read(&mut InputValues::new(u));
        // Angle-driven: the steering-wheel states follow the input (as in the full vehicle).
        x[2] = u.sw_angle;
        self.model.update_steering_effects([x[0], x[1], u.sw_angle, 0.0], u.speed, h, &mut self.effects);
    }
    fn outputs(&self, x: &[f64], u: &[f64], out: &mut dyn OutputSink) {
        let u = self.read(&mut InputValues::new(u));
        let st = &self.model.p.steering;
        for c in FRONTS {
            let (delta, g) = st.wheel_angle(x[0], c.side());
            out.port(&STEER_ANGLE, Some(c), delta);
            out.port(&STEER_ANGLE_RATE, Some(c), g * x[1]);
        }
        let s = [x[0], x[1], x[2], x[3]];
        let rack_force = self.rack_force(x[0], &u);
        let (_, t_tb) = self.model.steering_derivatives(s, (u.sw_angle, 0.0), rack_force, &self.effects, self.model.step);
        let channels = SteeringChannels {
            sw_angle: u.sw_angle,
            sw_torque: t_tb,
            rack: x[0],
            rack_rate: x[1],
            rack_force,
            assist_torque: self.model.p.effects.steering_assist.active() * self.effects.steering_assist,
        };
        put_steering(out, &channels);
    }
    /// The road-wheel angles and the rack's motion are states, the assist torque the effect's memory; the
    /// steering-wheel angle is the input itself, its torque the column's torsion against it; the rack force the
    /// kingpin moments through the steer curves' ratio at the rack's travel.
    fn feedthrough(&self) -> Feedthrough {
        let mut f = Feedthrough::default();
        for c in FRONTS {
            f.reads_none(names([&STEER_ANGLE, &STEER_ANGLE_RATE], Some(c)));
        }
        f.reads_none(quantities("steer", None, &["rack", "rack_rate", "assist_torque"]))
            .reads_as(quantities("steer", None, &["sw_angle"]), names([&SW_ANGLE], None), DependencyKind::Constant)
            .reads(quantities("steer", None, &["sw_torque"]), names([&SW_ANGLE], None))
            .reads(quantities("steer", None, &["rack_force"]), FRONTS.map(|c| crate::ports::port_name(KINGPIN_MOMENT.group, Some(c), KINGPIN_MOMENT.quantity)));
        f
    }
    fn memory(&self) -> Vec<f64> {
        self.effects.to_vec()
    }
    fn set_memory(&mut self, m: &[f64]) -> Result<(), SubsystemError> {
        self.effects =
            EffectState::from_slice(m).ok_or(SubsystemError::MemoryLength { kind: self.kind().name(), expected: EffectState::LEN, found: m.len() })?;
        Ok(())
    }
    fn step(&self) -> f64 {
        self.model.step
    }
}
