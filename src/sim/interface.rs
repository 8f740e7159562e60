//! The ports between the parts of the vehicle, each declared once: written as an output by the part that
//! computes it and read as an input by the part that needs it when the vehicle is split into subsystems
//! (`sim::subsystem`), and, where the full vehicle reports the same quantity, written by the full vehicle with
//! the same declaration. Units SI; vectors in world axes unless the name says body.

use crate::ports::PortDecl;

const fn p(group: &'static str, quantity: &'static str, unit: &'static str, doc: &'static str) -> PortDecl {
    PortDecl::new(group, quantity, unit, doc)
}

// Driver commands (system inputs): the full vehicle's and the corners'.
/// Torque bound (N·m at the wheels): a car's drive or brake torque is a few thousand newton-metres; 1e5 leaves
/// room for any road vehicle and refuses a value in the wrong unit or scale.
const WHEEL_TORQUE_LIMIT: f64 = 1e5;
pub const DRIVE_TORQUE: PortDecl =
    p("driver", "drive_torque", "N.m", "total drive torque at the driven wheels (negative: engine braking)").within(-WHEEL_TORQUE_LIMIT, WHEEL_TORQUE_LIMIT);
pub const BRAKE_TORQUE: PortDecl = p("driver", "brake_torque", "N.m", "total brake torque at the wheels, >= 0").within(0.0, WHEEL_TORQUE_LIMIT);

/// The body's motion (the body reference point is the sprung mass's CG): chassis → corners (and the speed →
/// steering); position, velocity and angular velocity are also full-vehicle outputs.
pub const BODY_MOTION: [PortDecl; 19] = [
    p("body", "x", "m", "CG position x, world"),
    p("body", "y", "m", "CG position y, world"),
    p("body", "z", "m", "CG position z, world"),
    p("body", "q0", "1", "attitude quaternion w (body to world)"),
    p("body", "q1", "1", "attitude quaternion x"),
    p("body", "q2", "1", "attitude quaternion y"),
    p("body", "q3", "1", "attitude quaternion z"),
    p("body", "vx", "m/s", "CG velocity, body x"),
    p("body", "vy", "m/s", "CG velocity, body y"),
    p("body", "vz", "m/s", "CG velocity, body z"),
    p("body", "roll_rate", "rad/s", "angular velocity, body x"),
    p("body", "pitch_rate", "rad/s", "angular velocity, body y"),
    p("body", "yaw_rate", "rad/s", "angular velocity, body z"),
    p("body", "v_dot.x", "m/s2", "time derivative of the body-axes velocity x (not the CG acceleration)"),
    p("body", "v_dot.y", "m/s2", "time derivative of the body-axes velocity y"),
    p("body", "v_dot.z", "m/s2", "time derivative of the body-axes velocity z"),
    p("body", "w_dot.x", "rad/s2", "angular acceleration, body x"),
    p("body", "w_dot.y", "rad/s2", "angular acceleration, body y"),
    p("body", "w_dot.z", "rad/s2", "angular acceleration, body z"),
];
/// Where position, attitude, velocity, angular velocity and their derivatives start in [`BODY_MOTION`].
pub const BODY_POS: usize = 0;
pub const BODY_Q: usize = 3;
pub const BODY_V: usize = 7;
pub const BODY_W: usize = 10;
pub const BODY_V_DOT: usize = 13;
pub const BODY_W_DOT: usize = 16;

/// The wrench of a corner on the body: corner → chassis.
pub const CORNER_WRENCH: [PortDecl; 6] = {
    const D: &str = "wrench of the corner on the body, body axes, about the body reference point";
    [
        p("corner", "force.x", "N", D),
        p("corner", "force.y", "N", D),
        p("corner", "force.z", "N", D),
        p("corner", "moment.x", "N.m", D),
        p("corner", "moment.y", "N.m", D),
        p("corner", "moment.z", "N.m", D),
    ]
};

/// The wheel's kinematics: corner → tyre.
pub const WHEEL_CENTRE: [PortDecl; 3] = [
    p("wheel", "centre.x", "m", "wheel-centre position, world x"),
    p("wheel", "centre.y", "m", "wheel-centre position, world y"),
    p("wheel", "centre.z", "m", "wheel-centre position, world z"),
];
pub const WHEEL_VELOCITY: [PortDecl; 3] = [
    p("wheel", "velocity.x", "m/s", "wheel-centre velocity, world x"),
    p("wheel", "velocity.y", "m/s", "wheel-centre velocity, world y"),
    p("wheel", "velocity.z", "m/s", "wheel-centre velocity, world z"),
];
pub const CARRIER_RATE: [PortDecl; 3] = [
    p("wheel", "carrier_rate.x", "rad/s", "angular velocity of the wheel carrier (not the spin), world x"),
    p("wheel", "carrier_rate.y", "rad/s", "angular velocity of the wheel carrier (not the spin), world y"),
    p("wheel", "carrier_rate.z", "rad/s", "angular velocity of the wheel carrier (not the spin), world z"),
];
pub const SPIN_AXIS: [PortDecl; 3] = [
    p("wheel", "axis.x", "1", "spin axis (carrier y axis), world unit vector x"),
    p("wheel", "axis.y", "1", "spin axis (carrier y axis), world unit vector y"),
    p("wheel", "axis.z", "1", "spin axis (carrier y axis), world unit vector z"),
];
/// Also a full-vehicle output.
pub const WHEEL_SPIN: PortDecl = p("wheel", "spin", "rad/s", "wheel spin speed");
pub const SPIN_ACCEL: PortDecl =
    p("wheel", "spin_accel", "rad/s2", "wheel spin acceleration (the tyre extrapolates the spin with it inside a communication step)");

/// The tyre's contact forces and moments, contact axes: tyre → corner (compliance, kingpin); also full-vehicle
/// outputs.
pub const CONTACT_WRENCH: [PortDecl; 6] = [
    p("tire", "Fx", "N", "contact-patch longitudinal force, contact axes"),
    p("tire", "Fy", "N", "contact-patch lateral force, contact axes"),
    p("tire", "Fz", "N", "contact-patch normal force"),
    p("tire", "Mx", "N.m", "contact-patch overturning moment"),
    p("tire", "My", "N.m", "contact-patch rolling-resistance moment"),
    p("tire", "Mz", "N.m", "contact-patch aligning moment"),
];
/// The tyre's wrench reduced to the wheel centre, world: tyre → corner.
pub const CENTRE_WRENCH: [PortDecl; 6] = [
    p("tire", "wc.Fx", "N", "tyre force at the wheel centre, world x"),
    p("tire", "wc.Fy", "N", "tyre force at the wheel centre, world y"),
    p("tire", "wc.Fz", "N", "tyre force at the wheel centre, world z"),
    p("tire", "wc.Mx", "N.m", "tyre moment about the wheel centre, world x"),
    p("tire", "wc.My", "N.m", "tyre moment about the wheel centre, world y"),
    p("tire", "wc.Mz", "N.m", "tyre moment about the wheel centre, world z"),
];
/// Its time derivative along the motion: tyre → corner, which extrapolates the wrench over a communication step.
pub const CENTRE_WRENCH_RATE: [PortDecl; 6] = [
    p("tire", "wc.Fx_rate", "N/s", "time derivative of the tyre force at the wheel centre, world x"),
    p("tire", "wc.Fy_rate", "N/s", "time derivative of the tyre force at the wheel centre, world y"),
    p("tire", "wc.Fz_rate", "N/s", "time derivative of the tyre force at the wheel centre, world z"),
    p("tire", "wc.Mx_rate", "N.m/s", "time derivative of the tyre moment about the wheel centre, world x"),
    p("tire", "wc.My_rate", "N.m/s", "time derivative of the tyre moment about the wheel centre, world y"),
    p("tire", "wc.Mz_rate", "N.m/s", "time derivative of the tyre moment about the wheel centre, world z"),
];

/// The rack's share of a front road-wheel angle and its rate: steering → front corners.
pub const STEER_ANGLE: PortDecl = p("steer", "angle", "rad", "rack share of the road-wheel angle, + left");
pub const STEER_ANGLE_RATE: PortDecl = p("steer", "angle_rate", "rad/s", "rate of the rack share of the road-wheel angle");
/// The kingpin moment of a front corner: corner → steering.
pub const KINGPIN_MOMENT: PortDecl = p("wheel", "kingpin_moment", "N.m", "kingpin moment from the contact wrench (0 on a rear corner)");
/// A corner's travel: corner → its partner (anti-roll bar); also a full-vehicle output.
pub const TRAVEL: PortDecl = p("susp", "travel", "m", "wheel travel relative to the body, jounce +");
