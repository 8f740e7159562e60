//! Electric power steering, column assist (thesis ch. 2 "power assist"; docs/physics.md §5).
//!
//! Target assist torque T* = G(v)·f(T_tb): boost curve f = sgn(T)·k·(|T| − T0) beyond the dead band T0,
//! saturated at T_max; speed gain G(v) = G∞ + (G0 − G∞)/(1 + (v/v½)²) falls from parking to high speed. The
//! motor follows with a first-order lag τ, T_a⁺ = T* + (T_a − T*)·exp(−h/τ) (exact for T* held over a step,
//! updated after each step). The assist torque acts on the pinion: rack force += amplitude·T_a / r_p.
//! Active damping −c_a θ̇_p (no lag) keeps the loop stable: a lagged assist of stiffness G k k_tb adds negative
//! damping of about G k k_tb τ at the pinion, which c_a must exceed (as real EPS compensators do).
//! In steady state without dead band the driver's torque falls by 1/(1 + G k).
//!
//! Hydraulic variant (`hydraulic = true`, HPS, docs/physics.md §5): an open-centre rotary valve sets the pressure
//! difference Δp(|T_tb|) across the rack piston from the valve curve (linear between its points, held at the
//! last one: the relief valve), the assist force is A_p·Δp at the rack, i.e. T* = sgn(T_tb)·A_p·Δp·r_p at the
//! pinion; no speed gain (constant-flow pump); the lag τ is then the hydraulics' (hoses, oil compliance).

use crate::params::RelationError;
use super::{BuildContext, Component, Descriptor, Effect, RackMotion, Screening};
use crate::params;
use crate::rig::Rig;

params! {
    /// Power steering assist.
    pub struct SteeringAssist {
        enabled: bool = false => flag("", 0.0, 1.0, "switch the effect on"),
        amplitude: f64 = 1.0 => real("-", 0.0, 5.0, "scale on the assist torque"),
        eps: AssistParams = AssistParams::default() => group("EPS boost curve, speed gain, motor lag"),
    }
}

impl Effect for SteeringAssist {
    const DESCRIPTOR: Descriptor = Descriptor {
        name: "steering_assist",
        group_doc: "EPS power assist (thesis ch. 2)",
        models: "EPS boost curve with dead band and speed gain, motor lag, assist torque at the pinion",
        thesis: "ch. 2, power assist",
        signature: "steering-wheel torque too high by the boost ratio beyond the dead band, more so at low speed",
        isolated_by: "steering_rig (angle sweep at several speeds)",
        acts_in: &[Component::Steering],
        split: true,
        acts_with: None,
        screening: Some(Screening { shape: &["eps.dead_band", "eps.motor_lag"], ..Screening::linear(&[Rig::Vehicle, Rig::SteeringRig], 0.2) }),
    };
    /// The motor's torque after its lag (N m).
    type Memory = f64;
    type Built = ();

    crate::effect_switch!();

    fn build(&self, _: &BuildContext) -> Result<(), RelationError> {
        if self.active() != 0.0 {
            self.eps.check().map_err(|e| e.within("effects.steering_assist.eps"))?;
        }
        Ok(())
    }

    /// The lagged motor torque less the active damping on the pinion speed, at the rack.
    fn rack_force(&self, a: f64, torque: &f64, m: &RackMotion) -> Option<f64> {
        let r_p = m.steering.pinion_radius;
        let pinion_rate = m.rate / r_p;
        Some(a * (*torque - self.eps.active_damping * pinion_rate) / r_p)
    }

    fn after_steering_step(&self, _: f64, torque: &mut f64, m: &RackMotion) {
        let target = self.eps.target(m.torsion_bar, m.speed.abs(), m.steering.pinion_radius);
        *torque = self.eps.after_lag(*torque, target, m.step);
    }
}

params! {
    /// EPS assist.
    pub struct AssistParams {
        dead_band: f64 = 0.3 => real("N.m", 0.0, 10.0, "torsion-bar torque below which there is no assist (T0)"),
        boost_gain: f64 = 2.0 => real("-", 0.0, 50.0, "boost slope k beyond the dead band (assist Nm per torsion-bar Nm at G = 1)"),
        max_torque: f64 = 60.0 => real("N.m", 0.0, 500.0, "largest assist torque at the pinion"),
        gain_parking: f64 = 3.0 => real("-", 0.0, 20.0, "speed gain at standstill G0"),
        gain_high_speed: f64 = 1.0 => real("-", 0.0, 20.0, "speed gain at high speed G∞"),
        half_gain_speed: f64 = 15.0 => real("m/s", 0.1, 100.0, "speed at which the gain is halfway (v½)"),
        motor_lag: f64 = 0.01 => real("s", 1e-4, 1.0, "actuator time constant τ: the EPS motor's (5–20 ms) or the hydraulics'"),
        active_damping: f64 = 5.0 => real("N.m s/rad", 0.0, 100.0, "active damping on the pinion speed; it must exceed G k k_tb τ or the lagged assist destabilises the rack"),
        hydraulic: bool = false => flag("", 0.0, 1.0, "hydraulic rotary valve (HPS) instead of the EPS boost curve: assist force A_p Δp(T_tb) at the rack, no speed gain"),
        valve_torque: Vec<f64> = vec![0.0, 1.0, 2.0, 3.0, 5.0] => table("N.m", 0.0, 50.0, "torsion-bar torques of the valve curve (rising, from 0)"),
        valve_pressure: Vec<f64> = vec![0.0, 0.35e6, 2.2e6, 8.0e6, 9.5e6] => table("Pa", 0.0, 3e7, "valve pressure difference at those torques (docs/physics.md §5: 0.2–0.5 MPa at 1 N.m, 1.5–3 at 2, 7–10 at 3–5); held beyond the last point (relief valve)"),
        piston_area: f64 = 1.0e-3 => real("m2", 0.0, 0.01, "rack piston area A_p (8–12 cm2)"),
    }
}

impl AssistParams {
    /// Checks the valve curve when the hydraulic variant is on.
    pub fn check(&self) -> Result<(), RelationError> {
        if !self.hydraulic {
            return Ok(());
        }
        crate::model::table::Table1::new(&self.valve_torque, &self.valve_pressure).map_err(RelationError::table("valve_torque"))?;
        if self.valve_torque[0] != 0.0 {
            return Err(RelationError::NotAllowed { key: "valve_torque[0]".into(), value: self.valve_torque[0], allowed: "0 (the valve curve starts at zero torque)" });
        }
        if self.valve_pressure.windows(2).any(|w| w[1] < w[0]) {
            return Err(RelationError::Falls { key: "valve_pressure".into(), along: "valve_torque".into() });
        }
        Ok(())
    }

    /// Target assist torque at the pinion (N·m) for the torsion-bar torque, the vehicle speed (m/s) and the
    /// pinion radius (m, the hydraulic variant's force → torque).
    pub fn target(&self, torsion_bar: f64, speed: f64, pinion_radius: f64) -> f64 {
        if self.hydraulic {
            return torsion_bar.signum() * self.piston_area * self.valve_pressure_at(torsion_bar.abs()) * pinion_radius;
        }
        let g = self.gain_high_speed + (self.gain_parking - self.gain_high_speed) / (1.0 + (speed / self.half_gain_speed).powi(2));
        let f = self.boost_gain * (torsion_bar.abs() - self.dead_band).max(0.0);
        (g * f).min(self.max_torque) * torsion_bar.signum()
    }

    /// Δp (Pa) of the valve curve at |T_tb| = `t` (linear between the points, the last held); no allocation.
    fn valve_pressure_at(&self, t: f64) -> f64 {
        let (x, y) = (&self.valve_torque, &self.valve_pressure);
        match x.iter().position(|&xi| xi > t) {
            None => *y.last().unwrap_or(&0.0),
            Some(0) => y[0],
            Some(i) => y[i - 1] + (y[i] - y[i - 1]) * (t - x[i - 1]) / (x[i] - x[i - 1]),
        }
    }

    pub fn after_lag(&self, current: f64, target: f64, h: f64) -> f64 {
        target + (current - target) * (-h / self.motor_lag).exp()
    }
}
