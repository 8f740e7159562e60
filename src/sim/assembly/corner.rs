//! One corner's kinematics and loads: the part of the vehicle's evaluation that depends only on the body's
//! motion, the corner's own states and the tyre. The full vehicle calls these for its four corners inside one
//! evaluation; the corner subsystem FMU calls the same functions with the body's motion as inputs (one model,
//! two packagings, docs/architecture.md §1).

use super::{axle, VehicleModel, GRAVITY};
use crate::model::corner::Corner;
use crate::model::effects::{Effect, EffectState};
use crate::model::tire::contact::{self, ContactResult, NormalForce, RoadSample, WheelKinematics};
use nalgebra::{Matrix3, Vector3};

/// The body's motion as a corner sees it: reference-point position (world), attitude (body → world), velocity
/// and angular velocity (body axes).
#[derive(Debug, Clone, Copy)]
pub struct BodyMotion {
    pub pos: Vector3<f64>,
    pub rot: Matrix3<f64>,
    pub v: Vector3<f64>,
    pub w: Vector3<f64>,
}

impl BodyMotion {
    /// Gravity in body axes (m/s²).
    pub fn gravity(&self) -> Vector3<f64> {
        self.rot.transpose() * Vector3::new(0.0, 0.0, -GRAVITY)
    }
}

/// Pose and velocities of a wheel carrier from the K&C curves at travel z.
#[derive(Debug, Clone, Copy)]
pub struct CornerPose {
    /// What the tyre needs (world frame).
    pub kin: WheelKinematics,
    /// Carrier axes in body and in world axes.
    pub carrier_b: Matrix3<f64>,
    pub carrier_w: Matrix3<f64>,
    /// Wheel-centre position in body axes, its travel derivative e = ∂r/∂z and e' = ∂²r/∂z².
    pub r: Vector3<f64>,
    pub e: Vector3<f64>,
    pub de: Vector3<f64>,
    /// Carrier rotation per unit travel (body axes).
    pub d_rot: Vector3<f64>,
    /// Road-wheel angle (steer curve + compliance + rack) and the rack's share of it (rad).
    pub steer: f64,
    pub delta: f64,
    pub inclination: f64,
}

impl CornerPose {
    /// The velocity-dependent part of the unsprung acceleration (body axes):
    /// ω×v + ω×(ω×r) + 2ω×(e ż) + e' ż² (module doc of `assembly`).
    pub fn velocity_terms(&self, body: &BodyMotion, zd: f64) -> Vector3<f64> {
        let w = body.w;
        w.cross(&body.v) + w.cross(&w.cross(&self.r)) + 2.0 * w.cross(&(self.e * zd)) + self.de * (zd * zd)
    }
}

/// Loads of one corner at its pose, for a tyre wrench at the wheel centre.
#[derive(Debug, Clone, Copy, Default)]
pub struct CornerLoads {
    pub spin_accel: f64,
    /// Tyre force and transmitted moment on the carrier (body axes): the tyre wrench less what accelerates the
    /// spinning parts.
    pub force_b: Vector3<f64>,
    pub moment_b: Vector3<f64>,
    /// Generalised force on the travel coordinate (N): tyre wrench through e and the carrier rotation, less
    /// the suspension force.
    pub travel_force: f64,
    pub spring_force: f64,
    pub damper_force: f64,
    pub arb_force: f64,
    pub effects_force: f64,
    /// Kingpin moment from the contact wrench (N m, fronts only).
    pub kingpin_moment: f64,
}

/// The tyre's wrench reduced to the wheel centre (world): the contact force and its moment about the centre.
pub fn centre_wrench(ct: &ContactResult, centre: &Vector3<f64>) -> (Vector3<f64>, Vector3<f64>) {
    (ct.force, ct.moment + (ct.point - centre).cross(&ct.force))
}

impl VehicleModel {
    /// Pose of corner i at travel z (rate ż), spin Ω, rack share of the road-wheel angle δ and its rate δ̇, with
    /// the compliance from the tyre forces held over the step and the K&C hysteresis offsets.
    #[allow(clippy::too_many_arguments)]
    pub fn corner_pose(
        &self,
        i: usize,
        body: &BodyMotion,
        z: f64,
        zd: f64,
        spin: f64,
        delta: f64,
        delta_rate: f64,
        held: &[f64; 3],
        kc_offset: [f64; 4],
    ) -> CornerPose {
        let c = Corner::ALL[i];
        let ax = axle(&self.p, c);
        let side = c.side();
        let design = &self.design[i];
        let r_l0 = self.tires[i].unloaded_radius() - design.static_deflection;
        let pose = ax.kinematics.pose(z, side, r_l0);
        let mut comp = ax.compliance.deflection(held[0], held[1], held[2], side);
        // K&C hysteresis (Fancher offsets, held over the step like the compliance), mirrored per side.
        comp.add_offsets(kc_offset, side);
        let steer = pose.steer + comp.steer + delta;
        let incl = pose.inclination + comp.inclination;
        let r = design.centre + Vector3::new(pose.offset[0] + comp.dx, pose.offset[1] + comp.dy, pose.offset[2]);
        let e = Vector3::new(pose.d_offset[0], pose.d_offset[1], pose.d_offset[2]);
        let de = Vector3::new(pose.dd_offset[0], pose.dd_offset[1], pose.dd_offset[2]);
        let d_rot = Vector3::new(pose.d_rotation[0], pose.d_rotation[1], pose.d_rotation[2]);
        // Carrier axes: toe/steer about body z, then inclination about the carrier x (Rz(steer) Rx(incl)).
        let (ss, cs) = steer.sin_cos();
        let (si, ci) = incl.sin_cos();
        let carrier_b = Matrix3::new(cs, -ss * ci, ss * si, ss, cs * ci, -cs * si, 0.0, si, ci);
        let carrier_w = body.rot * carrier_b;
        let w_carrier_b = body.w + d_rot * zd + Vector3::new(0.0, 0.0, delta_rate);
        let vel_b = body.v + body.w.cross(&r) + e * zd;
        let kin = WheelKinematics {
            centre: body.pos + body.rot * r,
            velocity: body.rot * vel_b,
            carrier_rate: body.rot * w_carrier_b,
            axis_y: carrier_w.column(1).into_owned(),
            spin,
        };
        CornerPose { kin, carrier_b, carrier_w, r, e, de, d_rot, steer, delta, inclination: incl }
    }

    /// Loads of corner i at `pose` for the tyre wrench (wc_force, wc_moment; world, at the wheel centre) and
    /// contact `ct`: wheel spin acceleration under the drive and brake torque totals, the wrench on the body
    /// side, the travel's generalised force and the suspension forces (partner travel for the anti-roll bar).
    #[allow(clippy::too_many_arguments)]
    pub fn corner_loads(
        &self,
        i: usize,
        body: &BodyMotion,
        pose: &CornerPose,
        ct: &ContactResult,
        wc: (Vector3<f64>, Vector3<f64>),
        travel: (f64, f64),
        z_partner: f64,
        spin: f64,
        torque_totals: (f64, f64),
        effects: &EffectState,
        h: f64,
    ) -> CornerLoads {
        let c = Corner::ALL[i];
        let ax = axle(&self.p, c);
        let dl = &self.p.driveline;
        let (z, zd) = travel;
        let (wc_force, wc_moment) = wc;
        let axis_y_w = pose.carrier_w.column(1).into_owned();
        let (drive, brake_mag) = dl.wheel_torques(c.is_front(), torque_totals.0, torque_totals.1);
        let spin_inertia = ax.spin_inertia() - self.rings[i].inertia_share().inertia[1];
        let other_torque = drive + wc_moment.dot(&axis_y_w);
        let brake = dl.brake_torque(brake_mag, spin, other_torque, spin_inertia);
        let spin_accel = (brake + other_torque) / spin_inertia;
        // Transmitted to the body: the tyre wrench less what accelerates the spinning parts.
        let m_trans_w = wc_moment - axis_y_w * (spin_inertia * spin_accel);
        let force_b = body.rot.transpose() * wc_force;
        let moment_b = body.rot.transpose() * m_trans_w;
        // The part carried by the carrier (inboard drive torque goes straight to the body).
        let m_carrier_b = moment_b + pose.carrier_b.column(1).into_owned() * drive;

        let spring_force = self.springs[i].wheel_force(z);
        let damper_force = self.damper_wheel_force(i, z, zd, effects, h);
        let arb_force = ax.anti_roll_bar_rate * (z - z_partner);
        let effects_force = self.suspension_effects(i, z, zd, effects, h);
        let f_susp = spring_force + damper_force + arb_force + effects_force;
        // Virtual work of the tyre wrench on the travel (`model::suspension`): F·e + M·∂θ/∂z. Its vertical part is
        // the vertical force on the contact patch's vertical motion; the rest (horizontal forces on the patch's
        // horizontal motion, the tyre's own moments on the carrier rotation) goes through the rods and is scaled
        // by the force_transfer effect.
        // At the default amplitude 1 the split is not needed (this runs in every evaluation of every corner).
        let total = force_b.dot(&pose.e) + m_carrier_b.dot(&pose.d_rot);
        let a = self.p.effects.force_transfer.active();
        let transferred = if a == 1.0 {
            total
        } else {
            let lever_b = body.rot.transpose() * (ct.point - pose.kin.centre);
            let vertical = force_b.z * (pose.e + pose.d_rot.cross(&lever_b)).z;
            vertical + a * (total - vertical)
        };
        let travel_force = transferred - f_susp;

        // Kingpin moment from the contact wrench in contact axes (≈ carrier axes).
        let f_cp = [ct.forces.fx, ct.forces.fy, ct.fz];
        let m_cp = [ct.forces.mx, ct.forces.my, ct.forces.mz];
        let kingpin_moment = if c.is_front() { self.p.steering.kingpin_moment(&self.design[i].kingpin_axis, c.side(), f_cp, m_cp) } else { 0.0 };
        CornerLoads { spin_accel, force_b, moment_b, travel_force, spring_force, damper_force, arb_force, effects_force, kingpin_moment }
    }

    /// The rigid tyre's contact at corner i (the tyre file's vertical force).
    pub fn tyre_contact(&self, i: usize, kin: &WheelKinematics, road: &RoadSample, u: f64, v: f64) -> ContactResult {
        contact::evaluate_with(&self.tires[i], &self.settings, kin, road, u, v, NormalForce::TyreFile)
    }

    /// The body's motion in the initial state (level, at design ride height, rolling at `speed`).
    pub fn initial_body_motion(&self, speed: f64) -> BodyMotion {
        let x = self.initial_state(speed, 0.0);
        use super::layout::*;
        BodyMotion {
            pos: Vector3::new(x[POS], x[POS + 1], x[POS + 2]),
            rot: Matrix3::identity(),
            v: Vector3::new(x[VEL], x[VEL + 1], x[VEL + 2]),
            w: Vector3::zeros(),
        }
    }

    /// Wheel-centre loads as a hub wheel-force transducer sees them, in the non-rotating carrier frame:
    /// F = F_tyre − m_w (a − g), M = M_wc − I_w Ω̇ about the spin axis (world accel and gravity).
    #[allow(clippy::too_many_arguments)]
    pub fn transducer_loads(
        &self,
        i: usize,
        carrier_w: &Matrix3<f64>,
        wc: (Vector3<f64>, Vector3<f64>),
        accel_w: Vector3<f64>,
        gravity_w: Vector3<f64>,
        spin_accel: f64,
    ) -> (Vector3<f64>, Vector3<f64>) {
        let ax = axle(&self.p, Corner::ALL[i]);
        let share = self.rings[i].inertia_share();
        let f = wc.0 - (accel_w - gravity_w) * (ax.wheel_mass - share.mass);
        let m = wc.1 - carrier_w.column(1) * ((ax.wheel_spin_inertia - share.inertia[1]) * spin_accel);
        (carrier_w.transpose() * f, carrier_w.transpose() * m)
    }

    /// Unsprung mass of corner i (less the part moving with the ring carcass).
    pub fn unsprung_mass(&self, i: usize) -> f64 {
        axle(&self.p, Corner::ALL[i]).unsprung_mass - self.rings[i].inertia_share().mass
    }
}
