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

use super::{Kind, Subsystem};
use crate::model::corner::Corner;
use crate::model::road::Road;
use crate::model::tire::contact::{ContactResult, RoadSample, WheelKinematics};
use crate::ports::{input_table, names, quantities, Feedthrough, InputSource, InputValues, OutputSink, Port, PortDecl};
use crate::sim::assembly::corner::centre_wrench;
use crate::sim::assembly::{layout, VehicleModel};
use crate::sim::interface::{CARRIER_RATE, CENTRE_WRENCH, CENTRE_WRENCH_RATE, CONTACT_WRENCH, SPIN_ACCEL, SPIN_AXIS, WHEEL_CENTRE, WHEEL_SPIN, WHEEL_VELOCITY};
use crate::sim::outputs::{contact_wrench_with_couple, contact_wrench_without_couple, put_contact};
use nalgebra::Vector3;

/// Unlike the full vehicle's road input, the tyre's adds to its own road.
const ROAD_HEIGHT: PortDecl = PortDecl::new("road", "height", "m", "road height added to the tyre's own road under the wheel");

pub struct TireSubsystem {
    model: VehicleModel,
    corner: Corner,
    road: Box<dyn Road>,
    inputs: Vec<Port>,
    design: WheelKinematics,
}

/// The tyre's inputs, as `read` gives them.
struct TireIn {
    centre: [f64; 3],
    velocity: [f64; 3],
    carrier_rate: [f64; 3],
    axis: [f64; 3],
    spin: f64,
    spin_accel: f64,
    road_height: f64,
}

fn v3(a: [f64; 3]) -> Vector3<f64> {
    Vector3::new(a[0], a[1], a[2])
}

/// Where a tyre sits on its vehicle at design and what it carries there: all a tyre needs of its car (the start
/// of its inputs, its static deflection and with it the enveloping cams' spacing and the start's rolling radius).
/// A tyre FMU keeps it in its `fmu.toml` instead of the car's data.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Mounting {
    /// Wheel centre at design, world (m).
    pub centre: [f64; 3],
    /// Spin axis at design, world (unit).
    pub axis: [f64; 3],
    /// Vertical load at design, at rest (N).
    pub static_load: f64,
}

impl Mounting {
    /// Corner c of the vehicle `model`, at rest at design.
    pub fn on(model: &VehicleModel, c: Corner) -> Mounting {
        let i = c.index();
        let kin = model.corner_pose(i, &model.initial_body_motion(0.0), 0.0, 0.0, 0.0, 0.0, 0.0, &[0.0; 3], [0.0; 4]).kin;
        Mounting { centre: kin.centre.into(), axis: kin.axis_y.into(), static_load: model.design[i].static_load }
    }

    /// A tyre on its own, with no vehicle (a supplier's): upright at the origin on its file's nominal load.
    pub fn free_standing(model: &VehicleModel, c: Corner) -> Mounting {
        let tyre = model.tyre(c.index());
        let load = tyre.nominal_load();
        let loaded_radius = tyre.unloaded_radius() - crate::sim::assembly::static_deflection(tyre, load);
        Mounting { centre: [0.0, 0.0, loaded_radius], axis: [0.0, 1.0, 0.0], static_load: load }
    }

    /// The mounting is a pose: a finite centre, a unit axis, a positive static load; the error names what is not.
    pub fn check(&self) -> Result<(), String> {
        let norm = self.axis.iter().map(|a| a * a).sum::<f64>().sqrt();
        if !self.centre.iter().all(|v| v.is_finite()) {
            return Err(format!("[mounting] centre {:?}: a tyre mounting needs a finite centre", self.centre));
        }
        if !((norm - 1.0).abs() <= 1e-6) {
            return Err(format!("[mounting] axis {:?}: a tyre mounting needs a unit axis", self.axis));
        }
        if !(self.static_load > 0.0 && self.static_load.is_finite()) {
            return Err(format!("[mounting] static_load {}: a tyre mounting needs a positive static load", self.static_load));
        }
        Ok(())
    }
}

impl TireSubsystem {
    /// The tyre of `corner` of `model` (its file and tyre keys), mounted as `mounting` says.
    pub fn new(mut model: VehicleModel, corner: Corner, road: Box<dyn Road>, initial_speed: f64, mounting: &Mounting) -> Self {
        let i = corner.index();
        model.mount_tyre(i, mounting.static_load);
        let x0 = model.initial_state(initial_speed, 0.0);
        // At design, rolling straight: the centre moves forward with the car, the carrier does not turn.
        let design = WheelKinematics {
            centre: v3(mounting.centre),
            velocity: Vector3::new(initial_speed, 0.0, 0.0),
            carrier_rate: Vector3::zeros(),
            axis_y: v3(mounting.axis),
            spin: x0[layout::corner(i, layout::SPIN)],
        };
        let mut sub = Self { model, corner, road, inputs: Vec::new(), design };
        sub.inputs = input_table(|src| sub.read(src));
        sub
    }

    /// Reads the inputs in table order (their starts: the design pose rolling straight).
    fn read(&self, src: &mut dyn InputSource) -> TireIn {
        let (co, d) = (Some(self.corner), &self.design);
        let arr = |v: Vector3<f64>| [v.x, v.y, v.z];
        TireIn {
            centre: src.get3(&WHEEL_CENTRE, co, arr(d.centre)),
            velocity: src.get3(&WHEEL_VELOCITY, co, arr(d.velocity)),
            carrier_rate: src.get3(&CARRIER_RATE, co, arr(d.carrier_rate)),
            axis: src.get3(&SPIN_AXIS, co, arr(d.axis_y)),
            spin: src.get(&WHEEL_SPIN, co, d.spin),
            spin_accel: src.get(&SPIN_ACCEL, co, 0.0),
            road_height: src.get(&ROAD_HEIGHT, co, 0.0),
        }
    }

    /// Wheel kinematics from the inputs, `tau` after the start of the communication step.
    fn kinematics(&self, u: &TireIn, tau: f64) -> WheelKinematics {
        let axis = v3(u.axis);
        // Also catches NaN: anything but a near-unit axis is no pose.
        if (axis.norm() - 1.0).abs().partial_cmp(&0.5) != Some(std::cmp::Ordering::Less) {
            return self.design;
        }
        let velocity = v3(u.velocity);
        WheelKinematics {
            centre: v3(u.centre) + velocity * tau,
            velocity,
            carrier_rate: v3(u.carrier_rate),
            axis_y: axis / axis.norm(),
            spin: u.spin + u.spin_accel * tau,
        }
    }

    fn contact(&self, x: &[f64], u: &TireIn, tau: f64) -> (WheelKinematics, ContactResult) {
        let kin = self.kinematics(u, tau);
        let mut road: RoadSample = self.model.road_under(self.corner.index(), self.road.as_ref(), &kin);
        road.height += u.road_height;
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
    fn inputs(&self) -> &[Port] {
        &self.inputs
    }
    fn initial_state(&self) -> Vec<f64> {
        vec![0.0, 0.0]
    }
    fn vehicle_states(&self) -> Vec<usize> {
        [layout::RELAX_U, layout::RELAX_V].map(|k| layout::corner(self.corner.index(), k)).to_vec()
    }
    fn derivatives(&self, x: &[f64], u: &[f64], tau: f64, dx: &mut [f64]) {
        let (_, ct) = self.contact(x, &self.read(&mut InputValues::new(u)), tau);
        dx[0] = ct.du;
        dx[1] = ct.dv;
    }
    fn outputs(&self, x: &[f64], u: &[f64], out: &mut dyn OutputSink) {
        let u = self.read(&mut InputValues::new(u));
        let (kin, ct) = self.contact(x, &u, 0.0);
        let (f, m) = centre_wrench(&ct, &kin.centre);
        // Rate of the wrench along the motion (states by their derivatives, inputs extrapolated), so the corner
        // can extrapolate it over a communication step: a forward difference over 0.1 ms.
        let eps = 1e-4;
        let x1 = [x[0] + eps * ct.du, x[1] + eps * ct.dv];
        let (kin1, ct1) = self.contact(&x1, &u, eps);
        let (f1, m1) = centre_wrench(&ct1, &kin1.centre);
        let (df, dm) = ((f1 - f) / eps, (m1 - m) / eps);
        let co = Some(self.corner);
        put_contact(out, self.corner, &ct);
        let wrench = [f.x, f.y, f.z, m.x, m.y, m.z];
        let rate = [df.x, df.y, df.z, dm.x, dm.y, dm.z];
        for k in 0..6 {
            out.port(&CENTRE_WRENCH[k], co, wrench[k]);
        }
        for k in 0..6 {
            out.port(&CENTRE_WRENCH_RATE[k], co, rate[k]);
        }
    }
    /// From `tire::contact`: the road is sampled under the centre (its height, gradient and normal vary with x
    /// and y), the contact point lies below the centre along the wheel plane, the deflection rate reads the
    /// centre's velocity, the slip velocities the contact point's (velocity and carrier rate), the longitudinal
    /// slip the spin; the wrench at the centre adds the lever from the contact point; only its rate reads the spin
    /// acceleration (it extrapolates the spin). Where the tyre file leaves a term out (an overturning couple, a
    /// radius growing with the spin, a rolling resistance following Fx), its coupling is not declared: the file
    /// is the FMU's own and fixed.
    fn feedthrough(&self) -> Feedthrough {
        let co = Some(self.corner);
        let centre = names(&WHEEL_CENTRE, co);
        let (velocity, rate, axis) = (names(&WHEEL_VELOCITY, co), names(&CARRIER_RATE, co), names(&SPIN_AXIS, co));
        let (spin, road) = (names([&WHEEL_SPIN], co), names([&ROAD_HEIGHT], co));
        let cat = |parts: &[&Vec<String>]| parts.iter().flat_map(|p| p.iter().cloned()).collect::<Vec<_>>();
        let deflection = cat(&[&centre, &axis, &road]);
        let normal_force = cat(&[&centre, &velocity, &axis, &road]);
        let lateral_slip = cat(&[&centre, &velocity, &rate, &axis, &road]);
        let every_slip = cat(&[&lateral_slip, &spin]);
        let mf = self.model.tyre(self.corner.index());
        let mut f = Feedthrough::default();
        f.reads(quantities("tire", co, &["inclination"]), cat(&[&centre[..2].to_vec(), &axis]))
            .reads(quantities("tire", co, &["deflection"]), deflection)
            .reads(names([&CONTACT_WRENCH[2]], co), normal_force.clone())
            .reads(quantities("tire", co, &["rolling_radius"]), if mf.radius_follows_spin() { cat(&[&normal_force, &spin]) } else { normal_force.clone() })
            .reads(quantities("tire", co, &["slip_angle"]), lateral_slip.clone())
            .reads(quantities("tire", co, &["slip_ratio"]), every_slip.clone())
            // My reads the load, inclination and speed, and the spin only through Fx (QSY2).
            .reads(names([&CONTACT_WRENCH[4]], co), if mf.rolling_resistance_follows_fx() { every_slip.clone() } else { lateral_slip.clone() })
            .reads(contact_wrench_with_couple(&self.model, self.corner).into_iter().filter(|n| !n.ends_with(".Fz") && !n.ends_with(".My")), every_slip.clone())
            .reads_none(contact_wrench_without_couple(&self.model, self.corner))
            .reads(names(&CENTRE_WRENCH, co), every_slip.clone())
            .reads(names(&CENTRE_WRENCH_RATE, co), cat(&[&every_slip, &names([&SPIN_ACCEL], co)]));
        f
    }
    fn step(&self) -> f64 {
        self.model.step
    }
}
