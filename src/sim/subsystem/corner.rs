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

use super::{Kind, Subsystem, SubsystemError};
use crate::model::body;
use crate::model::corner::Corner;
use crate::model::effects::EffectState;
use crate::model::tire::contact::ContactResult;
use crate::ports::{input_table, names, port_name, quantities, DependencyKind, Feedthrough, InputSource, InputValues, OutputSink, Port};
use crate::sim::assembly::corner::{BodyMotion, CornerLoads, CornerPose};
use crate::sim::assembly::{layout, VehicleModel};
use crate::sim::interface::*;
use crate::sim::outputs::{put_alignment, put_suspension, put_wheel_loads, SuspensionForces};
use nalgebra::{Matrix3, Vector3};

pub struct CornerSubsystem {
    model: VehicleModel,
    corner: Corner,
    inputs: Vec<Port>,
    design_body: BodyMotion,
    x0: [f64; 3],
    effects: EffectState,
}

/// The corner's inputs, as `read` gives them.
struct CornerIn {
    /// The body's motion, `BODY_MOTION` order.
    body: [f64; 19],
    /// The tyre's wrench at the wheel centre (world), its contact wrench (contact axes) and the centre wrench's rate.
    centre_wrench: [f64; 6],
    contact: [f64; 6],
    centre_wrench_rate: [f64; 6],
    partner_travel: f64,
    drive_torque: f64,
    brake_torque: f64,
    /// The rack's share of the road-wheel angle and its rate (fronts; 0 at the rears).
    steer: [f64; 2],
}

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

fn v3(a: &[f64]) -> Vector3<f64> {
    Vector3::new(a[0], a[1], a[2])
}

impl CornerSubsystem {
    pub fn new(model: VehicleModel, corner: Corner, initial_speed: f64) -> Self {
        let i = corner.index();
        let design_body = model.initial_body_motion(initial_speed);
        let xs = model.initial_state(initial_speed, 0.0);
        let x0 = [0.0, 0.0, xs[layout::corner(i, layout::SPIN)]];
        let effects = model.initial_effects();
        let mut sub = Self { model, corner, inputs: Vec::new(), design_body, x0, effects };
        sub.inputs = input_table(|src| sub.read(src));
        sub
    }

    /// Reads the inputs in table order (their starts: the design motion rolling straight, the static load).
    fn read(&self, src: &mut dyn InputSource) -> CornerIn {
        let co = Some(self.corner);
        let b = &self.design_body;
        let mut start = [0.0; 19];
        start[BODY_POS..BODY_POS + 3].copy_from_slice(b.pos.as_slice());
        start[BODY_Q] = 1.0;
        start[BODY_V] = b.v.x;
        let body = std::array::from_fn(|k| src.get(&BODY_MOTION[k], None, start[k]));
        let load = self.model.design[self.corner.index()].static_load;
        let vertical = |k: usize| if k == 2 { load } else { 0.0 };
        let centre_wrench = std::array::from_fn(|k| src.get(&CENTRE_WRENCH[k], co, vertical(k)));
        let contact = std::array::from_fn(|k| src.get(&CONTACT_WRENCH[k], co, vertical(k)));
        let centre_wrench_rate = std::array::from_fn(|k| src.get(&CENTRE_WRENCH_RATE[k], co, 0.0));
        let partner_travel = src.get(&TRAVEL, Some(self.corner.partner()), 0.0);
        let drive_torque = src.get(&DRIVE_TORQUE, None, 0.0);
        let brake_torque = src.get(&BRAKE_TORQUE, None, 0.0);
        let steer = if self.corner.is_front() { [src.get(&STEER_ANGLE, co, 0.0), src.get(&STEER_ANGLE_RATE, co, 0.0)] } else { [0.0; 2] };
        CornerIn { body, centre_wrench, contact, centre_wrench_rate, partner_travel, drive_torque, brake_torque, steer }
    }

    fn body(&self, u: &[f64; 19]) -> BodyMotion {
        let q = &u[BODY_Q..BODY_Q + 4];
        let n = q.iter().map(|a| a * a).sum::<f64>().sqrt();
        // Also catches NaN: anything but a near-unit quaternion is no pose.
        if (n - 1.0).abs().partial_cmp(&0.5) != Some(std::cmp::Ordering::Less) {
            return self.design_body;
        }
        let rot: Matrix3<f64> = *body::attitude(q).to_rotation_matrix().matrix();
        BodyMotion { pos: v3(&u[BODY_POS..]), rot, v: v3(&u[BODY_V..]), w: v3(&u[BODY_W..]) }
    }

    fn eval(&self, x: &[f64], u: &[f64], tau: f64) -> CornerEval {
        let m = &self.model;
        let i = self.corner.index();
        let inp = self.read(&mut InputValues::new(u));
        let (z, zd, spin) = (x[0], x[1], x[2]);
        let body = self.body(&inp.body);
        let cp = &inp.contact;
        let held = [cp[0], cp[1], cp[5]];
        let pose = m.corner_pose(i, &body, z, zd, spin, inp.steer[0], inp.steer[1], &held, [0.0; 4]);
        // The tyre wrench extrapolated with its rate over the communication step (first-order hold).
        let (w, wr) = (&inp.centre_wrench, &inp.centre_wrench_rate);
        let wc = (v3(&w[..3]) + v3(&wr[..3]) * tau, v3(&w[3..]) + v3(&wr[3..]) * tau);
        let mut ct = ContactResult::default();
        (ct.forces.fx, ct.forces.fy, ct.fz) = (cp[0], cp[1], cp[2]);
        (ct.forces.mx, ct.forces.my, ct.forces.mz) = (cp[3], cp[4], cp[5]);
        let torques = (inp.drive_torque, inp.brake_torque);
        let loads = m.corner_loads(i, &body, &pose, &ct, wc, (z, zd), inp.partner_travel, spin, torques, &self.effects, m.step);
        let mu = m.unsprung_mass(i);
        let (g_b, c, e, r) = (body.gravity(), pose.velocity_terms(&body, zd), pose.e, pose.r);
        let (v_dot, w_dot) = (v3(&inp.body[BODY_V_DOT..]), v3(&inp.body[BODY_W_DOT..]));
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
    fn inputs(&self) -> &[Port] {
        &self.inputs
    }
    fn initial_state(&self) -> Vec<f64> {
        self.x0.to_vec()
    }
    fn vehicle_states(&self) -> Vec<usize> {
        [layout::TRAVEL, layout::TRAVEL_RATE, layout::SPIN].map(|k| layout::corner(self.corner.index(), k)).to_vec()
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
        for (decls, v) in [(&WHEEL_CENTRE, kin.centre), (&WHEEL_VELOCITY, kin.velocity), (&CARRIER_RATE, kin.carrier_rate), (&SPIN_AXIS, kin.axis_y)] {
            for k in 0..3 {
                out.port(&decls[k], co, v[k]);
            }
        }
        out.port(&WHEEL_SPIN, co, x[2]);
        out.port(&SPIN_ACCEL, co, ev.loads.spin_accel);
        let wrench = [ev.force.x, ev.force.y, ev.force.z, ev.moment.x, ev.moment.y, ev.moment.z];
        for (d, v) in CORNER_WRENCH.iter().zip(wrench) {
            out.port(d, co, v);
        }
        out.port(&KINGPIN_MOMENT, co, ev.loads.kingpin_moment);
        let side = self.corner.side();
        let rot = ev.body.rot;
        let (fc, mc) =
            self.model.transducer_loads(self.corner.index(), &ev.pose.carrier_w, ev.wc, rot * ev.accel, rot * ev.body.gravity(), ev.loads.spin_accel);
        put_wheel_loads(out, self.corner, fc, mc);
        put_alignment(out, self.corner, -side * (ev.pose.steer - ev.pose.delta), -side * ev.pose.inclination);
        let l = &ev.loads;
        let forces = SuspensionForces { spring: l.spring_force, damper: l.damper_force, arb: l.arb_force, effects: l.effects_force };
        put_suspension(out, self.corner, x[0], x[1], &forces);
    }
    /// From `eval`: the wheel's pose follows the body's and, through the compliances, the held contact forces
    /// (positions on Fx and Fy, angles on Fx, Fy and Mz; camber on Fy), and at the fronts the rack's angle and its
    /// rate; the spin acceleration reads the tyre's moment about the spin axis and the torques; the wrench on the
    /// body and the hub transducer's forces read every input but the tyre's wrench rate (extrapolation only) and
    /// the body's position; the anti-roll bar reads the partner's travel through its rate.
    fn feedthrough(&self) -> Feedthrough {
        let co = Some(self.corner);
        let body = |range: std::ops::Range<usize>| names(&BODY_MOTION[range], None);
        let (q, v, w) = (body(BODY_Q..BODY_Q + 4), body(BODY_V..BODY_V + 3), body(BODY_W..BODY_W + 3));
        let (v_dot, w_dot) = (body(BODY_V_DOT..BODY_V_DOT + 3), body(BODY_W_DOT..BODY_W_DOT + 3));
        let contact = |ks: &[usize]| ks.iter().map(|&k| port_name(CONTACT_WRENCH[k].group, co, CONTACT_WRENCH[k].quantity)).collect::<Vec<_>>();
        let front = self.corner.is_front();
        let steer = if front { names([&STEER_ANGLE], co) } else { Vec::new() };
        let steer_rate = if front { names([&STEER_ANGLE_RATE], co) } else { Vec::new() };
        let torques = names([&DRIVE_TORQUE, &BRAKE_TORQUE], None);
        let centre_wrench = names(&CENTRE_WRENCH, co);
        let cat = |parts: &[&[String]]| parts.iter().flat_map(|p| p.iter().cloned()).collect::<Vec<_>>();
        let axis = cat(&[&q, &contact(&[0, 1, 5]), &steer]);
        let moments = cat(&[&axis, &centre_wrench[3..]]);
        let loads = cat(&[&q, &v, &w, &v_dot, &w_dot, &centre_wrench, &contact(&[0, 1, 5]), &names([&TRAVEL], Some(self.corner.partner())), &torques, &steer]);
        let wheel = |qs: &[&str]| quantities("wheel", co, qs);
        let mut f = Feedthrough::default();
        for (k, coordinate) in WHEEL_CENTRE.iter().enumerate() {
            f.reads(names([coordinate], co), cat(&[&body(BODY_POS + k..BODY_POS + k + 1), &q, &contact(&[0, 1])]));
        }
        f.reads(names(&WHEEL_VELOCITY, co), cat(&[&q, &v, &w, &contact(&[0, 1])]))
            .reads(names(&CARRIER_RATE, co), cat(&[&q, &w, &steer_rate]))
            .reads(names(&SPIN_AXIS, co), axis)
            .reads_none(names([&WHEEL_SPIN, &TRAVEL], co))
            .reads_none(quantities("susp", co, &["travel_rate", "spring_force", "damper_force", "effects_force"]))
            .reads(names([&SPIN_ACCEL], co), cat(&[&moments, &torques]))
            .reads(wheel(&["My"]), cat(&[&moments, &torques]))
            .reads(wheel(&["Mx", "Mz"]), moments)
            .reads(names(&CORNER_WRENCH, co), loads.clone())
            .reads(wheel(&["Fx", "Fy", "Fz"]), loads)
            .reads(wheel(&["toe"]), contact(&[0, 1, 5]))
            .reads(wheel(&["camber"]), contact(&[1]))
            .reads_as(quantities("susp", co, &["arb_force"]), names([&TRAVEL], Some(self.corner.partner())), DependencyKind::Fixed);
        // Only a steered corner has a kingpin moment: the contact wrench about the axis.
        f.reads(names([&KINGPIN_MOMENT], co), if front { contact(&[0, 1, 2, 3, 4, 5]) } else { Vec::new() });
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
