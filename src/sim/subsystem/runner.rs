//! Runs one subsystem: its state, held inputs and fixed-step integration inside a communication step.

use super::{Subsystem, SubsystemError};
use crate::ports::ValueCollector;
use crate::sim::integrator::{ExplicitRk, Method};

pub struct SubsystemSim {
    pub sub: Box<dyn Subsystem>,
    pub x: Vec<f64>,
    pub t: f64,
    /// Inputs, held over a communication step.
    pub u: Vec<f64>,
    rk: ExplicitRk,
}

impl SubsystemSim {
    pub fn new(sub: Box<dyn Subsystem>, method: Method) -> Self {
        let x = sub.initial_state();
        let u = sub.inputs().iter().map(|p| p.start.unwrap_or(0.0)).collect();
        let rk = ExplicitRk::new(x.len(), method);
        Self { sub, x, t: 0.0, u, rk }
    }

    /// Advances by the communication step `h`: equal sub-steps no longer than the subsystem's step.
    pub fn step(&mut self, h: f64) -> Result<(), SubsystemError> {
        let dt = self.sub.step();
        let n = ((h / dt) * (1.0 - 1e-9)).ceil().max(1.0) as usize;
        let sub_h = h / n as f64;
        let t0 = self.t;
        for k in 0..n {
            let tau0 = k as f64 * sub_h;
            let (sub, u) = (&self.sub, &self.u);
            let method = self.rk.method();
            self.rk.step(&mut self.x, sub_h, |stage, x, dx| {
                sub.derivatives(x, u, tau0 + method.stage_fraction(stage) * sub_h, dx);
            });
            self.sub.after_step(&mut self.x, &self.u, sub_h);
            if !self.x.iter().all(|v| v.is_finite()) {
                return Err(SubsystemError::Diverged { kind: self.sub.kind().name(), t: t0 + tau0 });
            }
        }
        self.t = t0 + h;
        Ok(())
    }

    pub fn outputs(&self, values: &mut Vec<f64>) {
        values.clear();
        self.sub.outputs(&self.x, &self.u, &mut ValueCollector(values));
    }
}
