//! The output channels of the vehicle model (the port table): what `simulate` records and the FMU exposes.
//! Declared by the code that computes them, in the order they appear (see `ports`).

use crate::model::body;
use crate::model::corner::Corner;
use crate::model::effects::Effect;
use crate::ports::OutputSink;
use crate::sim::assembly::{layout, Eval, Inputs, SteeringInput, VehicleModel, GRAVITY};
use nalgebra::{Matrix3, Vector3};

impl VehicleModel {
    /// Writes every output of the current evaluation (see `ports`). The order here is the port table.
    pub fn outputs(&self, t: f64, x: &[f64], inp: &Inputs, ev: &Eval, out: &mut dyn OutputSink) {
        use layout::*;
        let _ = t;
        let q = body::attitude(&x[QUAT..QUAT + 4]);
        let (roll, pitch, yaw) = body::euler_angles(&q);
        let rot: Matrix3<f64> = *q.to_rotation_matrix().matrix();
        let v = Vector3::new(x[VEL], x[VEL + 1], x[VEL + 2]);
        let w = Vector3::new(x[OMEGA], x[OMEGA + 1], x[OMEGA + 2]);
        let g_b = rot.transpose() * Vector3::new(0.0, 0.0, -GRAVITY);
        for c in Corner::ALL {
            let i = c.index();
            let ce = &ev.corners[i];
            let (fc, mc) = self.transducer_loads(i, &ce.carrier, (ce.wc_force, ce.wc_moment), rot * ce.accel, rot * g_b, ce.spin_accel);
            let co = Some(c);
            out.put("wheel", co, "Fx", "N", "wheel-centre longitudinal force, carrier frame (WFT)", fc.x);
            out.put("wheel", co, "Fy", "N", "wheel-centre lateral force, carrier frame (WFT)", fc.y);
            out.put("wheel", co, "Fz", "N", "wheel-centre vertical force, carrier frame (WFT)", fc.z);
            out.put("wheel", co, "Mx", "N.m", "wheel-centre overturning moment, carrier frame (WFT)", mc.x);
            out.put("wheel", co, "My", "N.m", "wheel-centre spin-axis moment, carrier frame (WFT)", mc.y);
            out.put("wheel", co, "Mz", "N.m", "wheel-centre vertical-axis moment, carrier frame (WFT)", mc.z);
            out.put("wheel", co, "x", "m", "wheel-centre position x, world", ce.centre.x);
            out.put("wheel", co, "y", "m", "wheel-centre position y, world", ce.centre.y);
            out.put("wheel", co, "z", "m", "wheel-centre position z, world", ce.centre.z);
            out.put("wheel", co, "toe", "rad", "toe angle relative to the body, toe-in +, incl. compliance", ce.toe);
            out.put("wheel", co, "camber", "rad", "camber angle relative to the body, top-out +, incl. compliance", ce.camber);
            out.put("wheel", co, "steer", "rad", "road-wheel angle about body z, + left, incl. toe", ce.road_wheel_angle);
            out.put("wheel", co, "spin", "rad/s", "wheel spin speed", x[corner(i, SPIN)]);
            let ct = &ce.contact;
            out.put("tire", co, "Fx", "N", "contact-patch longitudinal force, contact axes", ct.forces.fx);
            out.put("tire", co, "Fy", "N", "contact-patch lateral force, contact axes", ct.forces.fy);
            out.put("tire", co, "Fz", "N", "contact-patch normal force", ct.fz);
            out.put("tire", co, "Mx", "N.m", "contact-patch overturning moment", ct.forces.mx);
            out.put("tire", co, "My", "N.m", "contact-patch rolling-resistance moment", ct.forces.my);
            out.put("tire", co, "Mz", "N.m", "contact-patch aligning moment", ct.forces.mz);
            out.put("tire", co, "slip_ratio", "1", "longitudinal slip after relaxation", ct.slip.kappa);
            out.put("tire", co, "slip_angle", "rad", "slip angle after relaxation", ct.slip.alpha);
            out.put("tire", co, "inclination", "rad", "inclination angle to the road (ISO)", ct.slip.gamma);
            out.put("tire", co, "deflection", "m", "radial tyre deflection", ct.deflection);
            out.put("tire", co, "rolling_radius", "m", "effective rolling radius", ct.rolling_radius);
            // Rigid-ring carcass: ring − rim deflection in carrier axes (0 with the rigid tyre), `tire::ring`.
            let pose = self.rings[i].contact_pose(&std::array::from_fn(|k| x[ring(i, k)]));
            out.put("tire", co, "carcass_dx", "m", "carcass (ring - rim) longitudinal deflection, carrier axes", pose.offset[0]);
            out.put("tire", co, "carcass_dy", "m", "carcass lateral deflection, carrier axes", pose.offset[1]);
            out.put("tire", co, "carcass_dz", "m", "carcass vertical deflection, carrier axes", pose.offset[2]);
            out.put("tire", co, "carcass_rx", "rad", "carcass camber deflection", pose.rotation[0]);
            out.put("tire", co, "carcass_ry", "rad", "carcass wind-up deflection", pose.rotation[1]);
            out.put("tire", co, "carcass_rz", "rad", "carcass yaw deflection", pose.rotation[2]);
            out.put("susp", co, "travel", "m", "wheel travel relative to the body, jounce +", x[corner(i, TRAVEL)]);
            out.put("susp", co, "travel_rate", "m/s", "wheel travel rate, jounce +", x[corner(i, TRAVEL_RATE)]);
            out.put("susp", co, "spring_force", "N", "spring force at the wheel", ce.spring_force);
            out.put("susp", co, "damper_force", "N", "damper force at the wheel", ce.damper_force);
            out.put("susp", co, "arb_force", "N", "anti-roll bar force at the wheel", ce.arb_force);
            out.put(
                "susp",
                co,
                "effects_force",
                "N",
                "force of the switched-on suspension effects at the wheel (friction, stops, damper asymmetry)",
                ce.effects_force,
            );
        }
        let pos = Vector3::new(x[POS], x[POS + 1], x[POS + 2]);
        out.put("body", None, "x", "m", "CG position x, world", pos.x);
        out.put("body", None, "y", "m", "CG position y, world", pos.y);
        out.put("body", None, "z", "m", "CG position z, world", pos.z);
        out.put("body", None, "roll", "rad", "roll angle (ISO 8855)", roll);
        out.put("body", None, "pitch", "rad", "pitch angle (ISO 8855)", pitch);
        out.put("body", None, "yaw", "rad", "yaw angle (ISO 8855), in (−π, π]", yaw);
        out.put("body", None, "vx", "m/s", "CG velocity, body x", v.x);
        out.put("body", None, "vy", "m/s", "CG velocity, body y", v.y);
        out.put("body", None, "vz", "m/s", "CG velocity, body z", v.z);
        out.put("body", None, "roll_rate", "rad/s", "angular velocity, body x", w.x);
        out.put("body", None, "pitch_rate", "rad/s", "angular velocity, body y", w.y);
        out.put("body", None, "yaw_rate", "rad/s", "angular velocity, body z", w.z);
        out.put("body", None, "ax", "m/s2", "CG acceleration, body x", ev.body_accel.x);
        out.put("body", None, "ay", "m/s2", "CG acceleration, body y", ev.body_accel.y);
        out.put("body", None, "az", "m/s2", "CG acceleration, body z", ev.body_accel.z);
        out.put("body", None, "sideslip", "rad", "sideslip angle at the CG", v.y.atan2(v.x.abs().max(0.1)));
        let sw = match self.steering_input {
            SteeringInput::Angle => inp.steer,
            SteeringInput::Torque => x[SW_ANGLE],
        };
        out.put("steer", None, "sw_angle", "rad", "steering-wheel angle, + left", sw);
        out.put("steer", None, "sw_torque", "N.m", "steering-wheel (torsion-bar) torque", ev.sw_torque);
        out.put("steer", None, "rack", "m", "rack travel, + steers left", x[RACK]);
        out.put("steer", None, "rack_rate", "m/s", "rack velocity", x[RACK_RATE]);
        out.put("steer", None, "rack_force", "N", "rack force from the tyres (kingpin moments through the steer curve)", ev.rack_force_tyres);
        out.put(
            "steer",
            None,
            "assist_torque",
            "N.m",
            "power-assist torque at the pinion (steering_assist effect)",
            self.p.effects.steering_assist.active() * ev.assist_torque,
        );
    }

    /// The driver inputs as channels (the same names as the FMU's inputs), for recording.
    pub fn driver_channels(&self, inp: &Inputs, out: &mut dyn OutputSink) {
        let (angle, torque) = match self.steering_input {
            SteeringInput::Angle => (inp.steer, 0.0),
            SteeringInput::Torque => (0.0, inp.steer),
        };
        out.put("driver", None, "sw_angle", "rad", "steering-wheel angle command (angle mode)", angle);
        out.put("driver", None, "sw_torque", "N.m", "steering-wheel torque command (torque mode)", torque);
        out.put("driver", None, "drive_torque", "N.m", "total drive torque at the driven wheels", inp.drive_torque);
        out.put("driver", None, "brake_torque", "N.m", "total brake torque", inp.brake_torque);
    }
}
