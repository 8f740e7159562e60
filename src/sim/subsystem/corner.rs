//! One corner as a subsystem (what a chassis supplier delivers): suspension (K&C curves, compliance, spring,
//! damper, anti-roll-bar share, suspension effects), the unsprung mass guided along its travel, wheel spin,
//! drive and brake torque. In: the body's motion (pose, velocities and their derivatives), the tyre's wrench,
//! the rack's share of the road-wheel angle (fronts), the partner corner's travel (anti-roll bar), the driver's
//! torque totals. Out: the wheel's pose for the tyre, the wrench the corner puts on the body, suspension
//! forces, the kingpin moment, and the wheel-centre loads a hub transducer would measure.
//!
//! Equations (`assembly` module doc, Kane's equations for one travel coordinate z with the body's
//! acceleration given): m_u e·e z̈ = Q_z + m_u e·(g − c) − m_u (e·v̇ + (r×e)·ω̇), with c the velocity terms of
//! the unsprung acceleration a_u = v̇ + ω̇×r + c + e z̈; on the body: F = F_tyre + m_u g − m_u a_u,
//! M = r×F + M_tyre (body axes, about the body reference point). States: z, ż, Ω; memory: the strut-friction
//! bristle. A non-unit body quaternion (an unconnected input) is replaced by the design motion.

use super::{input, InputPort, Kind, Subsystem};
use crate::model::body;
use crate::model::corner::Corner;
use crate::model::effects::EffectState;
use crate::model::tire::contact::ContactResult;
use crate::ports::OutputSink;
use crate::sim::assembly::corner::{BodyMotion, CornerLoads, CornerPose};
use crate::sim::assembly::{layout, VehicleModel};
use nalgebra::{Matrix3, Vector3};

pub struct CornerSubsystem {
    model: VehicleModel,
    corner: Corner,
    inputs: Vec<InputPort>,
    design_body: BodyMotion,
    x0: [f64; 3],
    effects: EffectState,
}

/// Indices of the input groups (see `new`).
const BODY_POS: usize = 0;
const BODY_Q: usize = 3;
const BODY_V: usize = 7;
const BODY_W: usize = 10;
const BODY_VDOT: usize = 13;
const BODY_WDOT: usize = 16;
const TYRE_WC: usize = 19;
const TYRE_CP: usize = 25;
const TYRE_WC_RATE: usize = 31;
const PARTNER: usize = 37;
const DRIVER: usize = 38;
/// Front corners only.
const STEER: usize = 40;

/// Body-motion input names, shared with the chassis's outputs.
pub const BODY_SIGNALS: [(&str, &str, &str); 19] = [
    ("body.x", "m", "body reference (CG) position x, world"),
    ("body.y", "m", "body reference (CG) position y, world"),
    ("body.z", "m", "body reference (CG) position z, world"),
    ("body.q0", "1", "attitude quaternion w (body to world)"),
    ("body.q1", "1", "attitude quaternion x"),
    ("body.q2", "1", "attitude quaternion y"),
    ("body.q3", "1", "attitude quaternion z"),
    ("body.vx", "m/s", "CG velocity, body x"),
    ("body.vy", "m/s", "CG velocity, body y"),
    ("body.vz", "m/s", "CG velocity, body z"),
    ("body.roll_rate", "rad/s", "angular velocity, body x"),
    ("body.pitch_rate", "rad/s", "angular velocity, body y"),
    ("body.yaw_rate", "rad/s", "angular velocity, body z"),
    ("body.v_dot.x", "m/s2", "time derivative of the body-axes velocity x (not the CG acceleration)"),
    ("body.v_dot.y", "m/s2", "time derivative of the body-axes velocity y"),
    ("body.v_dot.z", "m/s2", "time derivative of the body-axes velocity z"),
    ("body.w_dot.x", "rad/s2", "angular acceleration, body x"),
    ("body.w_dot.y", "rad/s2", "angular acceleration, body y"),
    ("body.w_dot.z", "rad/s2", "angular acceleration, body z"),
];

/// What one evaluation of the corner gives.
struct CornerEval {
    body: BodyMotion,
    pose: CornerPose,
    loads: CornerLoads,
    travel_accel: f64,
    /// Unsprung acceleration (body axes) and the wrench on the body (body axes, about the reference point).
    accel: Vector3<f64>,
    force: Vector3<f64>,
    moment: Vector3<f64>,
    wc: (Vector3<f64>, Vector3<f64>),
}

impl CornerSubsystem {
    pub fn new(model: VehicleModel, corner: Corner, initial_speed: f64) -> Self {
        let i = corner.index();
        let design_body = model.initial_body_motion(initial_speed);
        let xs = model.initial_state(initial_speed, 0.0);
        let x0 = [0.0, 0.0, xs[layout::corner(i, layout::SPIN)]];
        let c = corner.name();
        let mut inputs = Vec::new();
        let body_start = [
            design_body.pos.x,
            design_body.pos.y,
            design_body.pos.z,
            1.0,
            0.0,
            0.0,
            0.0,
            design_body.v.x,
            0.0,
            0.0,
            0.0,
            0.0,
            0.0,
            0.0,
            0.0,
            0.0,
            0.0,
            0.0,
            0.0,
        ];
        for ((name, unit, doc), start) in BODY_SIGNALS.iter().zip(body_start) {
            inputs.push(input(name.to_string(), unit, doc, start));
        }
        let load = model.design[i].static_load;
        for (q, unit, start) in [("Fx", "N", 0.0), ("Fy", "N", 0.0), ("Fz", "N", load), ("Mx", "N.m", 0.0), ("My", "N.m", 0.0), ("Mz", "N.m", 0.0)] {
            inputs.push(input(format!("tire.{c}.wc.{q}"), unit, "tyre wrench at the wheel centre, world", start));
        }
        for (q, unit, start) in [("Fx", "N", 0.0), ("Fy", "N", 0.0), ("Fz", "N", load), ("Mx", "N.m", 0.0), ("My", "N.m", 0.0), ("Mz", "N.m", 0.0)] {
            inputs.push(input(format!("tire.{c}.{q}"), unit, "contact-patch force or moment, contact axes (compliance, kingpin)", start));
        }
        for (q, unit) in [("Fx", "N/s"), ("Fy", "N/s"), ("Fz", "N/s"), ("Mx", "N.m/s"), ("My", "N.m/s"), ("Mz", "N.m/s")] {
            inputs.push(input(format!("tire.{c}.wc.{q}_rate"), unit, "time derivative of the tyre wrench (extrapolates it over a communication step)", 0.0));
        }
        inputs.push(input(format!("susp.{}.travel", corner.partner().name()), "m", "partner corner's travel (anti-roll bar)", 0.0));
        inputs.push(input("driver.drive_torque".into(), "N.m", "total drive torque at the driven wheels", 0.0));
        inputs.push(input("driver.brake_torque".into(), "N.m", "total brake torque at the wheels, >= 0", 0.0));
        if corner.is_front() {
            inputs.push(input(format!("steer.{c}.angle"), "rad", "rack share of the road-wheel angle, + left", 0.0));
            inputs.push(input(format!("steer.{c}.angle_rate"), "rad/s", "its rate", 0.0));
        }
        let effects = model.initial_effects();
        Self { model, corner, inputs, design_body, x0, effects }
    }

    fn body(&self, u: &[f64]) -> BodyMotion {
        let q = &u[BODY_Q..BODY_Q + 4];
        let n = q.iter().map(|a| a * a).sum::<f64>().sqrt();
        // Also catches NaN: anything but a near-unit quaternion is no pose.
        if (n - 1.0).abs().partial_cmp(&0.5) != Some(std::cmp::Ordering::Less) {
            return self.design_body;
        }
        let v3 = |k: usize| Vector3::new(u[k], u[k + 1], u[k + 2]);
        let rot: Matrix3<f64> = *body::attitude(q).to_rotation_matrix().matrix();
        BodyMotion { pos: v3(BODY_POS), rot, v: v3(BODY_V), w: v3(BODY_W) }
    }

    fn eval(&self, x: &[f64], u: &[f64], tau: f64) -> CornerEval {
        let m = &self.model;
        let i = self.corner.index();
        let (z, zd, spin) = (x[0], x[1], x[2]);
        let body = self.body(u);
        let held = [u[TYRE_CP], u[TYRE_CP + 1], u[TYRE_CP + 5]];
        let (delta, delta_rate) = if self.corner.is_front() { (u[STEER], u[STEER + 1]) } else { (0.0, 0.0) };
        let pose = m.corner_pose(i, &body, z, zd, spin, delta, delta_rate, &held, [0.0; 4]);
        let v3 = |k: usize| Vector3::new(u[k], u[k + 1], u[k + 2]);
        // The tyre wrench extrapolated with its rate over the communication step (first-order hold).
        let wc = (v3(TYRE_WC) + v3(TYRE_WC_RATE) * tau, v3(TYRE_WC + 3) + v3(TYRE_WC_RATE + 3) * tau);
        let mut ct = ContactResult::default();
        (ct.forces.fx, ct.forces.fy, ct.fz) = (u[TYRE_CP], u[TYRE_CP + 1], u[TYRE_CP + 2]);
        (ct.forces.mx, ct.forces.my, ct.forces.mz) = (u[TYRE_CP + 3], u[TYRE_CP + 4], u[TYRE_CP + 5]);
        let loads = m.corner_loads(i, &body, &pose, &ct, wc, (z, zd), u[PARTNER], spin, (u[DRIVER], u[DRIVER + 1]), &self.effects, m.step);
        let mu = m.unsprung_mass(i);
        let (g_b, c, e, r) = (body.gravity(), pose.velocity_terms(&body, zd), pose.e, pose.r);
        let (v_dot, w_dot) = (v3(BODY_VDOT), v3(BODY_WDOT));
        let travel_accel = (loads.travel_force + mu * e.dot(&(g_b - c)) - mu * (e.dot(&v_dot) + r.cross(&e).dot(&w_dot))) / (mu * e.dot(&e));
        let accel = v_dot + w_dot.cross(&r) + c + e * travel_accel;
        let force = loads.force_b + (g_b - accel) * mu;
        let moment = r.cross(&force) + loads.moment_b;
        CornerEval { body, pose, loads, travel_accel, accel, force, moment, wc }
    }
}

impl Subsystem for CornerSubsystem {
    fn kind(&self) -> Kind {
        Kind::Corner
    }
    fn corner(&self) -> Option<Corner> {
        Some(self.corner)
    }
    fn inputs(&self) -> &[InputPort] {
        &self.inputs
    }
    fn initial_state(&self) -> Vec<f64> {
        self.x0.to_vec()
    }
    fn derivatives(&self, x: &[f64], u: &[f64], tau: f64, dx: &mut [f64]) {
        let ev = self.eval(x, u, tau);
        dx[0] = x[1];
        dx[1] = ev.travel_accel;
        dx[2] = ev.loads.spin_accel;
    }
    fn after_step(&mut self, x: &mut [f64], _u: &[f64], h: f64) {
        self.model.bench_update(self.corner, x[0], x[1], h, &mut self.effects);
    }
    fn outputs(&self, x: &[f64], u: &[f64], out: &mut dyn OutputSink) {
        let ev = self.eval(x, u, 0.0);
        let co = Some(self.corner);
        let kin = &ev.pose.kin;
        let vectors: [([&'static str; 3], &'static str, &'static str, Vector3<f64>); 4] = [
            (["centre.x", "centre.y", "centre.z"], "m", "wheel-centre position, world", kin.centre),
            (["velocity.x", "velocity.y", "velocity.z"], "m/s", "wheel-centre velocity, world", kin.velocity),
            (["carrier_rate.x", "carrier_rate.y", "carrier_rate.z"], "rad/s", "carrier angular velocity, world", kin.carrier_rate),
            (["axis.x", "axis.y", "axis.z"], "1", "spin axis, world unit vector", kin.axis_y),
        ];
        for (names, unit, doc, v) in vectors {
            for k in 0..3 {
                out.put("wheel", co, names[k], unit, doc, v[k]);
            }
        }
        out.put("wheel", co, "spin", "rad/s", "wheel spin speed", x[2]);
        out.put("wheel", co, "spin_accel", "rad/s2", "wheel spin acceleration", ev.loads.spin_accel);
        let wrench: [(&'static str, &'static str, f64); 6] = [
            ("force.x", "N", ev.force.x),
            ("force.y", "N", ev.force.y),
            ("force.z", "N", ev.force.z),
            ("moment.x", "N.m", ev.moment.x),
            ("moment.y", "N.m", ev.moment.y),
            ("moment.z", "N.m", ev.moment.z),
        ];
        for (q, unit, v) in wrench {
            out.put("corner", co, q, unit, "wrench of the corner on the body, body axes, about the body reference point", v);
        }
        out.put("wheel", co, "kingpin_moment", "N.m", "kingpin moment from the contact wrench (0 on a rear corner)", ev.loads.kingpin_moment);
        let side = self.corner.side();
        let rot = ev.body.rot;
        let (fc, mc) =
            self.model.transducer_loads(self.corner.index(), &ev.pose.carrier_w, ev.wc, rot * ev.accel, rot * ev.body.gravity(), ev.loads.spin_accel);
        let wft: [(&'static str, &'static str, f64); 6] =
            [("Fx", "N", fc.x), ("Fy", "N", fc.y), ("Fz", "N", fc.z), ("Mx", "N.m", mc.x), ("My", "N.m", mc.y), ("Mz", "N.m", mc.z)];
        for (q, unit, v) in wft {
            out.put("wheel", co, q, unit, "wheel-centre load, carrier frame (WFT)", v);
        }
        out.put("wheel", co, "toe", "rad", "toe angle relative to the body, toe-in +, incl. compliance", -side * (ev.pose.steer - ev.pose.delta));
        out.put("wheel", co, "camber", "rad", "camber angle relative to the body, top-out +, incl. compliance", -side * ev.pose.inclination);
        out.put("susp", co, "travel", "m", "wheel travel relative to the body, jounce +", x[0]);
        out.put("susp", co, "travel_rate", "m/s", "wheel travel rate, jounce +", x[1]);
        out.put("susp", co, "spring_force", "N", "spring force at the wheel", ev.loads.spring_force);
        out.put("susp", co, "damper_force", "N", "damper force at the wheel", ev.loads.damper_force);
        out.put("susp", co, "arb_force", "N", "anti-roll bar force at the wheel", ev.loads.arb_force);
        out.put("susp", co, "effects_force", "N", "force of the switched-on suspension effects at the wheel", ev.loads.effects_force);
    }
    fn memory(&self) -> Vec<f64> {
        self.effects.to_vec()
    }
    fn set_memory(&mut self, m: &[f64]) -> Result<(), String> {
        self.effects = EffectState::from_slice(m).ok_or("corner memory: wrong length")?;
        Ok(())
    }
    fn step(&self) -> f64 {
        self.model.step
    }
}
