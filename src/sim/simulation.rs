//! A running simulation of the full vehicle: state, time, discrete state and the fixed-step integrator.
//! Shared by the native `simulate` command and the FMU, so both produce the same numbers.

use crate::model::body;
use crate::model::road::Road;
use crate::ports::{OutputSink, Port, PortCollector, ValueCollector};
use crate::sim::assembly::{layout, Discrete, Eval, InputRamp, Inputs, SteeringInput, VehicleModel};
use crate::sim::equilibrium;
use crate::sim::integrator::ExplicitRk;

pub struct Simulation {
    pub model: VehicleModel,
    pub road: Box<dyn Road>,
    pub x: Vec<f64>,
    pub t: f64,
    /// Per-step state: tyre forces held for the compliance (see `suspension::kinematics`) and the effects'
    /// memory (see `model::effects`). Part of the simulation state, saved with it.
    pub disc: Discrete,
    /// Yaw angle continued across ±π.
    pub yaw_unwrapped: f64,
    rk: ExplicitRk,
    ev: Eval,
    dx: Vec<f64>,
    /// What `refresh` last evaluated at (inputs, discrete state, step, state): a step from exactly there takes that
    /// evaluation as its first stage, bit for bit, and saves one evaluation per recorded sample.
    refreshed: Option<(Inputs, Discrete, f64)>,
    refreshed_x: Vec<f64>,
}

impl Simulation {
    /// Starts on the road at rest (or rolling straight at `speed`), in static equilibrium with the driver's inputs
    /// at rest (`settle` moves it to the equilibrium with others).
    pub fn new(model: VehicleModel, road: Box<dyn Road>, speed: f64) -> Self {
        let mut sim = Self::at_design(model, road, speed);
        sim.settle(&Inputs::default());
        sim
    }

    /// Starts at the design state (wheels at design height under the lever-rule loads), not settled: the split
    /// vehicle's start, and the one a restored state overwrites.
    pub fn at_design(model: VehicleModel, road: Box<dyn Road>, speed: f64) -> Self {
        let h0 = road.height(0.0, 0.0);
        let x = model.initial_state(speed, h0);
        let n = x.len();
        let disc = Discrete { effects: model.initial_effects(), ..Discrete::default() };
        // With rigid tyres the ring states (last in the layout) never move: skip them in the stage updates.
        let active = if model.rings.iter().all(|r| r.is_rigid()) { layout::RING0 } else { n };
        let rk = ExplicitRk::new(n, model.method).with_active(active);
        let mut sim =
            Self { model, road, x, t: 0.0, disc, yaw_unwrapped: 0.0, rk, ev: Eval::default(), dx: vec![0.0; n], refreshed: None, refreshed_x: vec![0.0; n] };
        sim.hold_forces_of_the_state(&Inputs::default());
        sim
    }

    /// Moves the car to its static equilibrium under the inputs `inp` (`sim::equilibrium`): the start of a run
    /// whose inputs at its first instant are these; with `solver.static_equilibrium` off it stays at the design
    /// state.
    pub fn settle(&mut self, inp: &Inputs) {
        if self.model.p.solver.static_equilibrium {
            equilibrium::settle(&self.model, self.road.as_ref(), inp, &mut self.x, &mut self.disc);
        }
        self.hold_forces_of_the_state(inp);
    }

    /// The compliance starts from the tyre forces of the initial state (held forces of a step before the first),
    /// not from zero: no spurious jump of toe and wheel-centre offsets after the first step.
    fn hold_forces_of_the_state(&mut self, inp: &Inputs) {
        self.refresh(inp);
        self.disc.held = VehicleModel::held_forces(&self.ev);
        self.refreshed = None;
    }

    /// The step the model integrates (see `VehicleModel::step`).
    pub fn step_size(&self) -> f64 {
        self.model.step
    }

    /// One Runge–Kutta step of `h` with the inputs held.
    pub fn step(&mut self, inp: &Inputs, h: f64) {
        self.step_ramp(&InputRamp::hold(inp), h)
    }

    /// One Runge–Kutta step of `h` with the inputs varying over it as `ramp` says (each stage sees the inputs at
    /// its own time).
    pub fn step_ramp(&mut self, ramp: &InputRamp, h: f64) {
        let model = &self.model;
        let road = self.road.as_ref();
        let disc = self.disc;
        let method = model.method;
        let reuse = self.refreshed == Some((ramp.at(0.0, h), disc, h)) && self.refreshed_x == self.x;
        self.refreshed = None;
        let mut first_stage_forces = if reuse { VehicleModel::held_forces(&self.ev) } else { disc.held };
        let ev = &mut self.ev;
        let first = reuse.then_some(self.dx.as_slice());
        self.rk.step_from(&mut self.x, h, first, |stage, x, dx| {
            model.evaluate(x, &ramp.at(method.stage_fraction(stage), h), &disc, h, road, dx, ev);
            if stage == 0 {
                first_stage_forces = VehicleModel::held_forces(ev);
            }
        });
        self.disc.held = first_stage_forces;
        let end = ramp.at(1.0, h);
        self.model.update_effects(&self.x, &end, h, &mut self.disc.effects);
        self.model.update_kc_force(&self.disc.held, &mut self.disc.effects);
        self.t += h;
        // Keep the attitude quaternion unit length (explicit Runge–Kutta drifts slowly off the unit sphere).
        let q = &mut self.x[layout::QUAT..layout::QUAT + 4];
        let n = (q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]).sqrt();
        q.iter_mut().for_each(|c| *c /= n);
        if self.model.steering_input == SteeringInput::Angle {
            // The prescribed steering-wheel angle and rate are kept in the state so outputs and state saves see them.
            self.x[layout::SW_ANGLE] = end.steer;
            self.x[layout::SW_RATE] = end.steer_rate;
        }
        let (_, _, yaw) = body::euler_angles(&body::attitude(&self.x[layout::QUAT..layout::QUAT + 4]));
        let d = (yaw - self.yaw_unwrapped).rem_euclid(2.0 * std::f64::consts::PI);
        let d = if d > std::f64::consts::PI { d - 2.0 * std::f64::consts::PI } else { d };
        self.yaw_unwrapped += d;
    }

    /// Evaluates the model at the current state (for outputs and the driver's view).
    pub fn refresh(&mut self, inp: &Inputs) -> &Eval {
        let h = self.step_size();
        self.model.evaluate(&self.x, inp, &self.disc, h, self.road.as_ref(), &mut self.dx, &mut self.ev);
        self.refreshed = Some((*inp, self.disc, h));
        self.refreshed_x.copy_from_slice(&self.x);
        &self.ev
    }

    /// Body acceleration (body axes, m/s²) of the latest evaluation: of `refresh`, or of the last stage of the
    /// step just taken (at the step's end for the third- and fourth-order methods, from that stage's state).
    /// What a sampled controller's accelerometer reads, without an extra evaluation.
    pub fn latest_body_accel(&self) -> nalgebra::Vector3<f64> {
        self.ev.body_accel
    }

    /// The output values at the current state, in port-table order (call `refresh` first).
    pub fn output_values(&self, inp: &Inputs, values: &mut Vec<f64>) {
        values.clear();
        self.model.outputs(self.t, &self.x, inp, &self.ev, &mut ValueCollector(values));
    }

    /// What a recording holds at one sample: the driver inputs, then every output (see `record_ports`).
    pub fn record_values(&self, inp: &Inputs, values: &mut Vec<f64>) {
        values.clear();
        let mut sink = ValueCollector(values);
        self.model.driver_channels(inp, &mut sink);
        self.model.outputs(self.t, &self.x, inp, &self.ev, &mut sink);
    }

    /// The channels of a recording: driver inputs, then outputs.
    pub fn record_ports(&self) -> Vec<Port> {
        let mut c = PortCollector::default();
        self.model.driver_channels(&Inputs::default(), &mut c);
        self.model.outputs(self.t, &self.x, &Inputs::default(), &self.ev, &mut c);
        c.0
    }

    pub fn write_outputs(&self, inp: &Inputs, sink: &mut dyn OutputSink) {
        self.model.outputs(self.t, &self.x, inp, &self.ev, sink);
    }

    /// The output port table of this model.
    pub fn output_ports(&self) -> Vec<Port> {
        let mut c = PortCollector::default();
        self.model.outputs(self.t, &self.x, &Inputs::default(), &self.ev, &mut c);
        c.0
    }

    /// True while every state is finite.
    pub fn is_finite(&self) -> bool {
        self.x.iter().all(|v| v.is_finite())
    }

    /// The evaluation of the latest `refresh` (or of the last stage of the latest step).
    pub fn evaluation(&self) -> &Eval {
        &self.ev
    }

    /// Everything a step reads and writes, to come back to (see `restore`).
    pub fn checkpoint(&self) -> Checkpoint {
        Checkpoint { x: self.x.clone(), t: self.t, disc: self.disc, yaw_unwrapped: self.yaw_unwrapped }
    }

    /// As `checkpoint`, into an existing one (no allocation).
    pub fn checkpoint_into(&self, c: &mut Checkpoint) {
        c.x.clone_from(&self.x);
        (c.t, c.disc, c.yaw_unwrapped) = (self.t, self.disc, self.yaw_unwrapped);
    }

    pub fn restore(&mut self, c: &Checkpoint) {
        self.x.copy_from_slice(&c.x);
        (self.t, self.disc, self.yaw_unwrapped) = (c.t, c.disc, c.yaw_unwrapped);
        self.refreshed = None;
    }
}

/// A simulation's state at one instant: continuous states, time, discrete state.
#[derive(Debug, Clone)]
pub struct Checkpoint {
    pub x: Vec<f64>,
    pub t: f64,
    pub disc: Discrete,
    pub yaw_unwrapped: f64,
}
