//! The output channels of the vehicle model (the port table): what `simulate` records and the FMU exposes.
//! Declared by the code that computes them, in the order they appear (see `ports`); the groups of channels the
//! subsystems report too are written by the functions at the end of this file, which both use.

use crate::model::body;
use crate::model::corner::Corner;
use crate::model::effects::Effect;
use crate::model::tire::contact::ContactResult;
use crate::ports::{names, quantities, DependencyKind, Feedthrough, OutputSink};
use crate::sim::assembly::{layout, Eval, Inputs, SteeringInput, VehicleModel, GRAVITY};
use crate::sim::inputs;
use crate::sim::interface::{BODY_MOTION, BODY_POS, BODY_V, BODY_W, CONTACT_WRENCH, TRAVEL, WHEEL_SPIN};
use nalgebra::{Matrix3, Vector3};

impl VehicleModel {
    /// The wheel-centre force and moment of each corner as a hub wheel-force transducer reports them (carrier
    /// frame, the unsprung inertia outboard of the transducer included): the `wheel.<corner>.*` outputs.
    pub fn wheel_loads(&self, x: &[f64], ev: &Eval) -> [(Vector3<f64>, Vector3<f64>); 4] {
        use layout::QUAT;
        let rot: Matrix3<f64> = *body::attitude(&x[QUAT..QUAT + 4]).to_rotation_matrix().matrix();
        let g_b = rot.transpose() * Vector3::new(0.0, 0.0, -GRAVITY);
        std::array::from_fn(|i| {
            let ce = &ev.corners[i];
            self.transducer_loads(i, &ce.carrier, (ce.wc_force, ce.wc_moment), rot * ce.accel, rot * g_b, ce.spin_accel)
        })
    }

    /// Writes every output of the current evaluation (see `ports`). The order here is the port table.
    pub fn outputs(&self, t: f64, x: &[f64], inp: &Inputs, ev: &Eval, out: &mut dyn OutputSink) {
        use layout::*;
        let _ = t;
        let q = body::attitude(&x[QUAT..QUAT + 4]);
        let (roll, pitch, yaw) = body::euler_angles(&q);
        let v = Vector3::new(x[VEL], x[VEL + 1], x[VEL + 2]);
        let w = Vector3::new(x[OMEGA], x[OMEGA + 1], x[OMEGA + 2]);
        let loads = self.wheel_loads(x, ev);
        for c in Corner::ALL {
            let i = c.index();
            let ce = &ev.corners[i];
            let (fc, mc) = loads[i];
            let co = Some(c);
            put_wheel_loads(out, c, fc, mc);
            out.put("wheel", co, "x", "m", "wheel-centre position x, world", ce.centre.x);
            out.put("wheel", co, "y", "m", "wheel-centre position y, world", ce.centre.y);
            out.put("wheel", co, "z", "m", "wheel-centre position z, world", ce.centre.z);
            put_alignment(out, c, ce.toe, ce.camber);
            out.put("wheel", co, "steer", "rad", "road-wheel angle about body z, + left, incl. toe", ce.road_wheel_angle);
            out.port(&WHEEL_SPIN, co, x[corner(i, SPIN)]);
            put_contact(out, c, &ce.contact);
            // Rigid-ring carcass: ring − rim deflection in carrier axes (0 with the rigid tyre), `tire::ring`.
            let pose = self.rings[i].contact_pose(&std::array::from_fn(|k| x[ring(i, k)]));
            out.put("tire", co, "carcass_dx", "m", "carcass (ring - rim) longitudinal deflection, carrier axes", pose.offset[0]);
            out.put("tire", co, "carcass_dy", "m", "carcass lateral deflection, carrier axes", pose.offset[1]);
            out.put("tire", co, "carcass_dz", "m", "carcass vertical deflection, carrier axes", pose.offset[2]);
            out.put("tire", co, "carcass_rx", "rad", "carcass camber deflection", pose.rotation[0]);
            out.put("tire", co, "carcass_ry", "rad", "carcass wind-up deflection", pose.rotation[1]);
            out.put("tire", co, "carcass_rz", "rad", "carcass yaw deflection", pose.rotation[2]);
            let forces = SuspensionForces { spring: ce.spring_force, damper: ce.damper_force, arb: ce.arb_force, effects: ce.effects_force };
            put_suspension(out, c, x[corner(i, TRAVEL)], x[corner(i, TRAVEL_RATE)], &forces);
        }
        for k in 0..3 {
            out.port(&BODY_MOTION[BODY_POS + k], None, x[POS + k]);
        }
        put_euler_angles(out, roll, pitch, yaw);
        for k in 0..3 {
            out.port(&BODY_MOTION[BODY_V + k], None, v[k]);
        }
        for k in 0..3 {
            out.port(&BODY_MOTION[BODY_W + k], None, w[k]);
        }
        put_cg_acceleration(out, &ev.body_accel, &v);
        let sw = match self.steering_input {
            SteeringInput::Angle => inp.steer,
            SteeringInput::Torque => x[SW_ANGLE],
        };
        let steering = SteeringChannels {
            sw_angle: sw,
            sw_torque: ev.sw_torque,
            rack: x[RACK],
            rack_rate: x[RACK_RATE],
            rack_force: ev.rack_force_tyres,
            assist_torque: self.p.effects.steering_assist.active() * ev.assist_torque,
        };
        put_steering(out, &steering);
    }

    /// Which inputs (`sim::inputs`) each output reads at the same instant (ModelStructure `dependencies`), from
    /// `evaluate` and `outputs`: a road height loads its own tyre's contact, and through the contact its kingpin
    /// moment (the rack force at the fronts); the contact forces of every corner and the drive and brake torques
    /// (any axle's, by their shares) enter the generalised forces whose solve gives every acceleration, so the
    /// hub transducers' forces (the unsprung inertia outboard of them) and the CG's accelerations read them all;
    /// a transducer's moments read its own contact, and about the spin axis its spin acceleration, which the
    /// torques drive. The rack is driven by the column apart from that solve, so the steering channels feed the
    /// column torque only; the compliances read the contact forces of the last step (held), the slips the
    /// relaxation states, so poses, travels and suspension forces are states.
    pub fn feedthrough(&self) -> Feedthrough {
        let (sw, torques) = (names([&inputs::SW_ANGLE], None), names([&crate::sim::interface::DRIVE_TORQUE, &crate::sim::interface::BRAKE_TORQUE], None));
        let road = |c: Corner| names([&inputs::ROAD_HEIGHT], Some(c));
        let every_force: Vec<String> = torques.iter().cloned().chain(Corner::ALL.into_iter().flat_map(road)).collect();
        let mut f = Feedthrough::default();
        for c in Corner::ALL {
            let co = Some(c);
            f.reads(quantities("wheel", co, &["Fx", "Fy", "Fz"]), every_force.clone())
                .reads(quantities("wheel", co, &["Mx", "Mz"]), road(c))
                .reads(quantities("wheel", co, &["My"]), torques.iter().cloned().chain(road(c)))
                .reads_none(quantities("wheel", co, &["x", "y", "z", "toe", "camber", "steer"]))
                .reads_none(names([&WHEEL_SPIN], co))
                .reads(contact_wrench_with_couple(self, c), road(c))
                .reads_none(contact_wrench_without_couple(self, c))
                .reads(quantities("tire", co, &["slip_ratio", "slip_angle", "deflection", "rolling_radius"]), road(c))
                .reads_none(quantities("tire", co, &["inclination", "carcass_dx", "carcass_dy", "carcass_dz", "carcass_rx", "carcass_ry", "carcass_rz"]))
                .reads_none(names([&TRAVEL], co))
                .reads_none(quantities("susp", co, &["travel_rate", "spring_force", "damper_force", "arb_force", "effects_force"]));
        }
        f.reads_none(names(&BODY_MOTION[BODY_POS..BODY_POS + 3], None))
            .reads_none(quantities("body", None, &["roll", "pitch", "yaw", "sideslip"]))
            .reads_none(names(&BODY_MOTION[BODY_V..BODY_W + 3], None))
            .reads(quantities("body", None, &["ax", "ay", "az"]), every_force)
            // The input itself in angle mode, the column's state in torque mode: linear with a factor the fixed steering
            // mode sets.
            .reads_as(quantities("steer", None, &["sw_angle"]), sw.clone(), DependencyKind::Fixed)
            .reads(quantities("steer", None, &["sw_torque"]), sw)
            .reads_none(quantities("steer", None, &["rack", "rack_rate", "assist_torque"]))
            .reads(quantities("steer", None, &["rack_force"]), [Corner::FL, Corner::FR].into_iter().flat_map(road));
        f
    }

    /// The driver inputs as channels (the same names as the FMU's inputs), for recording.
    pub fn driver_channels(&self, inp: &Inputs, out: &mut dyn OutputSink) {
        let (angle, torque) = match self.steering_input {
            SteeringInput::Angle => (inp.steer, 0.0),
            SteeringInput::Torque => (0.0, inp.steer),
        };
        out.port(&inputs::SW_ANGLE, None, angle);
        out.port(&inputs::SW_TORQUE, None, torque);
        out.port(&crate::sim::interface::DRIVE_TORQUE, None, inp.drive_torque);
        out.port(&crate::sim::interface::BRAKE_TORQUE, None, inp.brake_torque);
    }
}

/// The contact wrench's channels of corner c that follow the contact: all but Mx when the tyre file gives no
/// overturning couple (it is then 0 whatever the contact).
pub(crate) fn contact_wrench_with_couple(m: &VehicleModel, c: Corner) -> Vec<String> {
    let couple = m.tyre(c.index()).has_overturning_couple();
    CONTACT_WRENCH.iter().filter(|d| couple || d.quantity != "Mx").map(|d| crate::ports::port_name(d.group, Some(c), d.quantity)).collect()
}

/// The rest of the contact wrench's channels (Mx without an overturning couple).
pub(crate) fn contact_wrench_without_couple(m: &VehicleModel, c: Corner) -> Vec<String> {
    let with = contact_wrench_with_couple(m, c);
    names(&CONTACT_WRENCH, Some(c)).into_iter().filter(|n| !with.contains(n)).collect()
}

/// The loads at the wheel centre as a hub wheel-force transducer reports them (carrier frame).
pub(crate) fn put_wheel_loads(out: &mut dyn OutputSink, c: Corner, f: Vector3<f64>, m: Vector3<f64>) {
    let co = Some(c);
    out.put("wheel", co, "Fx", "N", "wheel-centre longitudinal force, carrier frame (WFT)", f.x);
    out.put("wheel", co, "Fy", "N", "wheel-centre lateral force, carrier frame (WFT)", f.y);
    out.put("wheel", co, "Fz", "N", "wheel-centre vertical force, carrier frame (WFT)", f.z);
    out.put("wheel", co, "Mx", "N.m", "wheel-centre overturning moment, carrier frame (WFT)", m.x);
    out.put("wheel", co, "My", "N.m", "wheel-centre spin-axis moment, carrier frame (WFT)", m.y);
    out.put("wheel", co, "Mz", "N.m", "wheel-centre vertical-axis moment, carrier frame (WFT)", m.z);
}

/// Toe and camber relative to the body, per corner conventions.
pub(crate) fn put_alignment(out: &mut dyn OutputSink, c: Corner, toe: f64, camber: f64) {
    out.put("wheel", Some(c), "toe", "rad", "toe angle relative to the body, toe-in +, incl. compliance", toe);
    out.put("wheel", Some(c), "camber", "rad", "camber angle relative to the body, top-out +, incl. compliance", camber);
}

/// The contact patch: forces and moments in contact axes, slips, inclination, deflection, rolling radius.
pub(crate) fn put_contact(out: &mut dyn OutputSink, c: Corner, ct: &ContactResult) {
    let co = Some(c);
    let wrench = [ct.forces.fx, ct.forces.fy, ct.fz, ct.forces.mx, ct.forces.my, ct.forces.mz];
    for (d, v) in CONTACT_WRENCH.iter().zip(wrench) {
        out.port(d, co, v);
    }
    out.put("tire", co, "slip_ratio", "1", "longitudinal slip after relaxation", ct.slip.kappa);
    out.put("tire", co, "slip_angle", "rad", "slip angle after relaxation", ct.slip.alpha);
    out.put("tire", co, "inclination", "rad", "inclination angle to the road (ISO)", ct.slip.gamma);
    out.put("tire", co, "deflection", "m", "radial tyre deflection", ct.deflection);
    out.put("tire", co, "rolling_radius", "m", "effective rolling radius", ct.rolling_radius);
}

/// The forces of a corner's suspension at the wheel (N, + pushes the wheel down).
pub(crate) struct SuspensionForces {
    pub spring: f64,
    pub damper: f64,
    pub arb: f64,
    pub effects: f64,
}

/// A corner's travel, its rate and the suspension forces at the wheel.
pub(crate) fn put_suspension(out: &mut dyn OutputSink, c: Corner, travel: f64, rate: f64, f: &SuspensionForces) {
    let co = Some(c);
    out.port(&TRAVEL, co, travel);
    out.put("susp", co, "travel_rate", "m/s", "wheel travel rate, jounce +", rate);
    out.put("susp", co, "spring_force", "N", "spring force at the wheel", f.spring);
    out.put("susp", co, "damper_force", "N", "damper force at the wheel", f.damper);
    out.put("susp", co, "arb_force", "N", "anti-roll bar force at the wheel", f.arb);
    out.put("susp", co, "effects_force", "N", "force of the switched-on suspension effects at the wheel (friction, stops, damper asymmetry)", f.effects);
}

/// The body's attitude as ISO 8855 angles.
pub(crate) fn put_euler_angles(out: &mut dyn OutputSink, roll: f64, pitch: f64, yaw: f64) {
    out.put("body", None, "roll", "rad", "roll angle (ISO 8855)", roll);
    out.put("body", None, "pitch", "rad", "pitch angle (ISO 8855)", pitch);
    out.put("body", None, "yaw", "rad", "yaw angle (ISO 8855), in (−π, π]", yaw);
}

/// The CG's acceleration in body axes and the sideslip angle from the body-axes velocity `v`.
pub(crate) fn put_cg_acceleration(out: &mut dyn OutputSink, a: &Vector3<f64>, v: &Vector3<f64>) {
    out.put("body", None, "ax", "m/s2", "CG acceleration, body x", a.x);
    out.put("body", None, "ay", "m/s2", "CG acceleration, body y", a.y);
    out.put("body", None, "az", "m/s2", "CG acceleration, body z", a.z);
    out.put("body", None, "sideslip", "rad", "sideslip angle at the CG", v.y.atan2(v.x.abs().max(0.1)));
}

/// What the steering reports.
pub(crate) struct SteeringChannels {
    pub sw_angle: f64,
    pub sw_torque: f64,
    pub rack: f64,
    pub rack_rate: f64,
    pub rack_force: f64,
    pub assist_torque: f64,
}

pub(crate) fn put_steering(out: &mut dyn OutputSink, s: &SteeringChannels) {
    out.put("steer", None, "sw_angle", "rad", "steering-wheel angle, + left", s.sw_angle);
    out.put("steer", None, "sw_torque", "N.m", "steering-wheel (torsion-bar) torque", s.sw_torque);
    out.put("steer", None, "rack", "m", "rack travel, + steers left", s.rack);
    out.put("steer", None, "rack_rate", "m/s", "rack velocity", s.rack_rate);
    out.put("steer", None, "rack_force", "N", "rack force from the tyres (kingpin moments through the steer curve)", s.rack_force);
    out.put("steer", None, "assist_torque", "N.m", "power-assist torque at the pinion (steering_assist effect)", s.assist_torque);
}
