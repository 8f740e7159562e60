//! The tyre of one wheel as a subsystem: the interface a tyre supplier delivers (cf. the STI/TYDEX wheel
//! interface). In: wheel-centre position, velocity, carrier angular velocity, spin axis (world) and spin
//! speed; an extra road height. Out: contact forces and moments (contact axes), slips, and the wrench reduced
//! to the wheel centre (world). States: the relaxation deflections (u, v), `tire::contact`.
//!
//! The road is the tyre's own (from the FMU's resources, as tyre models read road files) plus the
//! `road.<corner>.height` input. Inside a communication step the wheel centre is extrapolated with its
//! velocity (the road is sampled where the wheel is) and the spin with its acceleration (the spin–slip
//! oscillation, ~40 Hz, would otherwise lose its damping to the hold); the wrench's time derivative is an
//! output, for the corner to extrapolate the wrench in turn (first-order hold both ways). An input spin axis that is not a unit vector (an
//! unconnected input, e.g. a master that starts every connection at 0) is replaced by the design pose.

use super::{input, InputPort, Kind, Subsystem};
use crate::model::corner::Corner;
use crate::model::road::Road;
use crate::model::tire::contact::{ContactResult, RoadSample, WheelKinematics};
use crate::ports::OutputSink;
use crate::sim::assembly::corner::centre_wrench;
use crate::sim::assembly::{layout, VehicleModel};
use nalgebra::Vector3;

pub struct TireSubsystem {
    model: VehicleModel,
    corner: Corner,
    road: Box<dyn Road>,
    inputs: Vec<InputPort>,
    design: WheelKinematics,
}

const XYZ: [&str; 3] = ["x", "y", "z"];

impl TireSubsystem {
    pub fn new(model: VehicleModel, corner: Corner, road: Box<dyn Road>, initial_speed: f64) -> Self {
        let i = corner.index();
        let body = model.initial_body_motion(initial_speed);
        let x0 = model.initial_state(initial_speed, 0.0);
        let spin = x0[layout::corner(i, layout::SPIN)];
        let design = model.corner_pose(i, &body, 0.0, 0.0, spin, 0.0, 0.0, &[0.0; 3], [0.0; 4]).kin;
        let c = corner.name();
        let mut inputs = Vec::new();
        let vectors: [(&str, &'static str, &str, Vector3<f64>); 4] = [
            ("centre", "m", "wheel-centre position, world", design.centre),
            ("velocity", "m/s", "wheel-centre velocity, world", design.velocity),
            ("carrier_rate", "rad/s", "angular velocity of the wheel carrier (not the spin), world", design.carrier_rate),
            ("axis", "1", "spin axis (carrier y axis), world unit vector", design.axis_y),
        ];
        for (q, unit, doc, v) in vectors {
            for (k, a) in XYZ.iter().enumerate() {
                inputs.push(input(format!("wheel.{c}.{q}.{a}"), unit, &format!("{doc}, {a}"), v[k]));
            }
        }
        inputs.push(input(format!("wheel.{c}.spin"), "rad/s", "wheel spin speed relative to the carrier", spin));
        inputs.push(input(format!("wheel.{c}.spin_accel"), "rad/s2", "wheel spin acceleration (extrapolates the spin inside a communication step)", 0.0));
        inputs.push(input(format!("road.{c}.height"), "m", "road height added to the tyre's own road under the wheel", 0.0));
        Self { model, corner, road, inputs, design }
    }

    /// Wheel kinematics from the inputs, `tau` after the start of the communication step.
    fn kinematics(&self, u: &[f64], tau: f64) -> WheelKinematics {
        let v3 = |k: usize| Vector3::new(u[k], u[k + 1], u[k + 2]);
        let axis = v3(9);
        // Also catches NaN: anything but a near-unit axis is no pose.
        if (axis.norm() - 1.0).abs().partial_cmp(&0.5) != Some(std::cmp::Ordering::Less) {
            return self.design;
        }
        WheelKinematics { centre: v3(0) + v3(3) * tau, velocity: v3(3), carrier_rate: v3(6), axis_y: axis / axis.norm(), spin: u[12] + u[13] * tau }
    }

    fn contact(&self, x: &[f64], u: &[f64], tau: f64) -> (WheelKinematics, ContactResult) {
        let kin = self.kinematics(u, tau);
        let mut road: RoadSample = self.model.road_under(self.corner.index(), self.road.as_ref(), &kin);
        road.height += u[14];
        (kin, self.model.tyre_contact(self.corner.index(), &kin, &road, x[0], x[1]))
    }
}

impl Subsystem for TireSubsystem {
    fn kind(&self) -> Kind {
        Kind::Tire
    }
    fn corner(&self) -> Option<Corner> {
        Some(self.corner)
    }
    fn inputs(&self) -> &[InputPort] {
        &self.inputs
    }
    fn initial_state(&self) -> Vec<f64> {
        vec![0.0, 0.0]
    }
    fn derivatives(&self, x: &[f64], u: &[f64], tau: f64, dx: &mut [f64]) {
        let (_, ct) = self.contact(x, u, tau);
        dx[0] = ct.du;
        dx[1] = ct.dv;
    }
    fn outputs(&self, x: &[f64], u: &[f64], out: &mut dyn OutputSink) {
        let (kin, ct) = self.contact(x, u, 0.0);
        let (f, m) = centre_wrench(&ct, &kin.centre);
        // Rate of the wrench along the motion (states by their derivatives, inputs extrapolated), so the corner
        // can extrapolate it over a communication step: a forward difference over 0.1 ms.
        let eps = 1e-4;
        let mut dx = [0.0; 2];
        self.derivatives(x, u, 0.0, &mut dx);
        let x1 = [x[0] + eps * dx[0], x[1] + eps * dx[1]];
        let (kin1, ct1) = self.contact(&x1, u, eps);
        let (f1, m1) = centre_wrench(&ct1, &kin1.centre);
        let (df, dm) = ((f1 - f) / eps, (m1 - m) / eps);
        let co = Some(self.corner);
        out.put("tire", co, "Fx", "N", "contact-patch longitudinal force, contact axes", ct.forces.fx);
        out.put("tire", co, "Fy", "N", "contact-patch lateral force, contact axes", ct.forces.fy);
        out.put("tire", co, "Fz", "N", "contact-patch normal force", ct.fz);
        out.put("tire", co, "Mx", "N.m", "contact-patch overturning moment", ct.forces.mx);
        out.put("tire", co, "My", "N.m", "contact-patch rolling-resistance moment", ct.forces.my);
        out.put("tire", co, "Mz", "N.m", "contact-patch aligning moment", ct.forces.mz);
        let wrench: [(&'static str, &'static str, &'static str, f64); 12] = [
            ("wc.Fx", "N", "tyre force at the wheel centre, world x", f.x),
            ("wc.Fy", "N", "tyre force at the wheel centre, world y", f.y),
            ("wc.Fz", "N", "tyre force at the wheel centre, world z", f.z),
            ("wc.Mx", "N.m", "tyre moment about the wheel centre, world x", m.x),
            ("wc.My", "N.m", "tyre moment about the wheel centre, world y", m.y),
            ("wc.Mz", "N.m", "tyre moment about the wheel centre, world z", m.z),
            ("wc.Fx_rate", "N/s", "time derivative of wc.Fx along the motion", df.x),
            ("wc.Fy_rate", "N/s", "time derivative of wc.Fy", df.y),
            ("wc.Fz_rate", "N/s", "time derivative of wc.Fz", df.z),
            ("wc.Mx_rate", "N.m/s", "time derivative of wc.Mx", dm.x),
            ("wc.My_rate", "N.m/s", "time derivative of wc.My", dm.y),
            ("wc.Mz_rate", "N.m/s", "time derivative of wc.Mz", dm.z),
        ];
        for (q, unit, doc, v) in wrench {
            out.put("tire", co, q, unit, doc, v);
        }
        out.put("tire", co, "slip_ratio", "1", "longitudinal slip after relaxation", ct.slip.kappa);
        out.put("tire", co, "slip_angle", "rad", "slip angle after relaxation", ct.slip.alpha);
        out.put("tire", co, "inclination", "rad", "inclination angle to the road (ISO)", ct.slip.gamma);
        out.put("tire", co, "deflection", "m", "radial tyre deflection", ct.deflection);
        out.put("tire", co, "rolling_radius", "m", "effective rolling radius", ct.rolling_radius);
    }
    fn step(&self) -> f64 {
        self.model.step
    }
}
