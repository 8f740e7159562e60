//! The chassis as a subsystem ("the rest"): the sprung body as a 6-DOF rigid body with aerodynamic drag,
//! loaded by the four corners' wrenches. In: each corner's force and moment on the body (body axes, about the
//! reference point = CG). Out: the body's pose, velocities and their derivatives (what the corners need) and
//! the body channels of the full vehicle. Equations (docs/physics.md §6, Newton–Euler in body axes):
//!   m_s (v̇ + ω×v) = m_s g + F_aero + Σ F_i,   I ω̇ + ω×(I ω) = Σ M_i,   q̇ = ½ q ⊗ (0, ω).
//! States: position (world), attitude quaternion, v, ω (the full vehicle's first 13 states).

use super::corner::BODY_SIGNALS;
use super::{input, InputPort, Kind, Subsystem};
use crate::model::body;
use crate::model::corner::Corner;
use crate::ports::OutputSink;
use crate::sim::assembly::{layout, VehicleModel, GRAVITY};
use nalgebra::{Matrix3, Vector3};

pub struct ChassisSubsystem {
    model: VehicleModel,
    inputs: Vec<InputPort>,
    x0: Vec<f64>,
    inertia_inv: Matrix3<f64>,
}

impl ChassisSubsystem {
    pub fn new(model: VehicleModel, initial_speed: f64) -> Self {
        let mut inputs = Vec::new();
        for c in Corner::ALL {
            let load = model.design[c.index()].static_load;
            for (q, unit) in [("force.x", "N"), ("force.y", "N"), ("force.z", "N"), ("moment.x", "N.m"), ("moment.y", "N.m"), ("moment.z", "N.m")] {
                let start = if q == "force.z" { load - model.unsprung_mass(c.index()) * GRAVITY } else { 0.0 };
                inputs.push(input(
                    format!("corner.{}.{q}", c.name()),
                    unit,
                    "wrench of the corner on the body, body axes, about the body reference point",
                    start,
                ));
            }
        }
        let x0 = model.initial_state(initial_speed, 0.0)[..layout::CORNER0].to_vec();
        let inertia_inv = model.p.body.inertia().try_inverse().unwrap_or_else(Matrix3::identity);
        Self { model, inputs, x0, inertia_inv }
    }

    /// (v̇, ω̇) in body axes and the CG acceleration at state x for corner wrenches u.
    fn accelerations(&self, x: &[f64], u: &[f64]) -> (Vector3<f64>, Vector3<f64>) {
        use layout::*;
        let p = &self.model.p.body;
        let rot: Matrix3<f64> = *body::attitude(&x[QUAT..QUAT + 4]).to_rotation_matrix().matrix();
        let v = Vector3::new(x[VEL], x[VEL + 1], x[VEL + 2]);
        let w = Vector3::new(x[OMEGA], x[OMEGA + 1], x[OMEGA + 2]);
        let g_b = rot.transpose() * Vector3::new(0.0, 0.0, -GRAVITY);
        let mut f = g_b * p.mass + p.drag(&v) - w.cross(&v) * p.mass;
        let inertia = p.inertia();
        let mut m = -w.cross(&(inertia * w));
        for k in 0..4 {
            let o = 6 * k;
            f += Vector3::new(u[o], u[o + 1], u[o + 2]);
            m += Vector3::new(u[o + 3], u[o + 4], u[o + 5]);
        }
        (f / p.mass, self.inertia_inv * m)
    }
}

impl Subsystem for ChassisSubsystem {
    fn kind(&self) -> Kind {
        Kind::Chassis
    }
    fn corner(&self) -> Option<Corner> {
        None
    }
    fn inputs(&self) -> &[InputPort] {
        &self.inputs
    }
    fn initial_state(&self) -> Vec<f64> {
        self.x0.clone()
    }
    fn derivatives(&self, x: &[f64], u: &[f64], _tau: f64, dx: &mut [f64]) {
        use layout::*;
        let rot: Matrix3<f64> = *body::attitude(&x[QUAT..QUAT + 4]).to_rotation_matrix().matrix();
        let v = Vector3::new(x[VEL], x[VEL + 1], x[VEL + 2]);
        let w = Vector3::new(x[OMEGA], x[OMEGA + 1], x[OMEGA + 2]);
        let (v_dot, w_dot) = self.accelerations(x, u);
        dx[POS..POS + 3].copy_from_slice((rot * v).as_slice());
        dx[QUAT..QUAT + 4].copy_from_slice(&body::attitude_rate(&x[QUAT..QUAT + 4], &w));
        dx[VEL..VEL + 3].copy_from_slice(v_dot.as_slice());
        dx[OMEGA..OMEGA + 3].copy_from_slice(w_dot.as_slice());
    }
    fn after_step(&mut self, x: &mut [f64], _u: &[f64], _h: f64) {
        let q = &mut x[layout::QUAT..layout::QUAT + 4];
        let n = q.iter().map(|a| a * a).sum::<f64>().sqrt();
        q.iter_mut().for_each(|c| *c /= n);
    }
    fn outputs(&self, x: &[f64], u: &[f64], out: &mut dyn OutputSink) {
        use layout::*;
        let (v_dot, w_dot) = self.accelerations(x, u);
        let values = [
            x[POS],
            x[POS + 1],
            x[POS + 2],
            x[QUAT],
            x[QUAT + 1],
            x[QUAT + 2],
            x[QUAT + 3],
            x[VEL],
            x[VEL + 1],
            x[VEL + 2],
            x[OMEGA],
            x[OMEGA + 1],
            x[OMEGA + 2],
            v_dot.x,
            v_dot.y,
            v_dot.z,
            w_dot.x,
            w_dot.y,
            w_dot.z,
        ];
        for (&(name, unit, doc), v) in BODY_SIGNALS.iter().zip(values) {
            // Names are "body.<quantity>": the sink takes the group and the quantity apart.
            out.put("body", None, &name[5..], unit, doc, v);
        }
        let (roll, pitch, yaw) = body::euler_angles(&body::attitude(&x[QUAT..QUAT + 4]));
        let v = Vector3::new(x[VEL], x[VEL + 1], x[VEL + 2]);
        let w = Vector3::new(x[OMEGA], x[OMEGA + 1], x[OMEGA + 2]);
        let a = v_dot + w.cross(&v);
        out.put("body", None, "roll", "rad", "roll angle (ISO 8855)", roll);
        out.put("body", None, "pitch", "rad", "pitch angle (ISO 8855)", pitch);
        out.put("body", None, "yaw", "rad", "yaw angle (ISO 8855), in (−π, π]", yaw);
        out.put("body", None, "ax", "m/s2", "CG acceleration, body x", a.x);
        out.put("body", None, "ay", "m/s2", "CG acceleration, body y", a.y);
        out.put("body", None, "az", "m/s2", "CG acceleration, body z", a.z);
        out.put("body", None, "sideslip", "rad", "sideslip angle at the CG", v.y.atan2(v.x.abs().max(0.1)));
    }
    fn step(&self) -> f64 {
        self.model.step
    }
}
