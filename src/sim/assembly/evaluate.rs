//! One evaluation of the full vehicle, as the stages of the data flow in the module doc of `assembly`: the
//! body's motion → each corner (pose from the K&C curves, the rigid ring's contact pose, road, tyre contact, the
//! carcass between contact and rim, the corner's loads) → the mass matrix and its solve (Kane's equations,
//! travels eliminated by the Schur complement) → the state derivatives → the steering.

use super::corner::{self, BodyMotion};
use super::{layout, skew, CornerEval, Discrete, Eval, Inputs, VehicleModel};
use crate::model::body;
use crate::model::corner::Corner;
use crate::model::road::Road;
use crate::model::tire::contact::{self, NormalForce, RoadSample};
use crate::model::tire::ring::{CarcassWrench, RimMotion, Wrench};
use nalgebra::{Matrix3, SMatrix, SVector, Vector3};

/// What a corner gives the mass matrix, the right-hand side and the steering.
struct CornerTerms {
    /// Wheel-centre position, e = ∂r/∂z and the velocity terms of the unsprung acceleration (body axes).
    r: Vector3<f64>,
    e: Vector3<f64>,
    c: Vector3<f64>,
    /// The wrench the corner transmits to the body (body axes) and the travel's generalised force.
    f_b: Vector3<f64>,
    m_b: Vector3<f64>,
    q_z: f64,
    carrier_b: Matrix3<f64>,
    /// The ring's state, carcass wrench and contact wrench, when the carcass is live.
    ring: Option<([f64; 12], CarcassWrench, Wrench)>,
    /// The kingpin moment through the steer curve: its share of the tyres' force on the rack.
    rack_force: f64,
}

/// The solved accelerations: body-axes v̇, ω̇ and the travels' z̈.
struct Accelerations {
    v_dot: Vector3<f64>,
    w_dot: Vector3<f64>,
    z_acc: [f64; 4],
}

fn body_motion(x: &[f64]) -> BodyMotion {
    use layout::*;
    let q = body::attitude(&x[QUAT..QUAT + 4]);
    let rot: Matrix3<f64> = *q.to_rotation_matrix().matrix();
    BodyMotion {
        pos: Vector3::new(x[POS], x[POS + 1], x[POS + 2]),
        rot,
        v: Vector3::new(x[VEL], x[VEL + 1], x[VEL + 2]),
        w: Vector3::new(x[OMEGA], x[OMEGA + 1], x[OMEGA + 2]),
    }
}

impl VehicleModel {
    /// Evaluates the derivatives `dx` of state `x` and fills `ev` with everything the outputs need.
    /// `disc` is the discrete state of the step (held forces, effect memory), `h` the step it is taken over.
    #[allow(clippy::too_many_arguments)]
    pub fn evaluate(&self, x: &[f64], inp: &Inputs, disc: &Discrete, h: f64, road: &dyn Road, dx: &mut [f64], ev: &mut Eval) {
        use layout::*;
        let body = body_motion(x);
        let g_b = body.rot.transpose() * Vector3::new(0.0, 0.0, -super::GRAVITY);
        let terms: [CornerTerms; 4] = std::array::from_fn(|i| self.corner_stage(i, x, inp, disc, h, road, &body, dx, &mut ev.corners[i]));
        let acc = self.accelerations(&body, &g_b, &terms);
        self.write_derivatives(x, &body, &g_b, &terms, &acc, dx, ev);

        // Steering: rack, and the steering wheel when it is torque-driven.
        let mut rack_force = 0.0;
        for t in &terms {
            rack_force += t.rack_force;
        }
        let (d, t_tb) = self.steering_derivatives([x[RACK], x[RACK_RATE], x[SW_ANGLE], x[SW_RATE]], (inp.steer, inp.steer_rate), rack_force, &disc.effects, h);
        dx[RACK..RACK + 4].copy_from_slice(&d);
        ev.sw_torque = t_tb;
        ev.assist_torque = disc.effects.steering_assist;
        ev.rack_force_tyres = rack_force;
    }

    /// Corner i's kinematics, contact and loads: writes its relaxation and spin derivatives and its outputs.
    #[allow(clippy::too_many_arguments)]
    fn corner_stage(
        &self,
        i: usize,
        x: &[f64],
        inp: &Inputs,
        disc: &Discrete,
        h: f64,
        road: &dyn Road,
        body: &BodyMotion,
        dx: &mut [f64],
        ce: &mut CornerEval,
    ) -> CornerTerms {
        use layout::*;
        let c = Corner::ALL[i];
        let side = c.side();
        let (rack, rack_rate) = (x[RACK], x[RACK_RATE]);
        let z = x[corner(i, TRAVEL)];
        let zd = x[corner(i, TRAVEL_RATE)];
        let spin = x[corner(i, SPIN)];
        let (delta, d_delta) = if c.is_front() { self.p.steering.wheel_angle(rack, side) } else { (0.0, 0.0) };
        let pose = self.corner_pose(i, body, z, zd, spin, delta, d_delta * rack_rate, &disc.held[i], disc.effects.kc_total(i));
        let mut kin = pose.kin;
        let carrier_w = pose.carrier_w;
        let rg = &self.rings[i];
        let live = !rg.is_rigid();
        let xr: [f64; 12] = std::array::from_fn(|k| x[ring(i, k)]);
        if live {
            // Contact at the ring: centre, velocity, spin axis and rates shifted by the ring's pose.
            let pose = rg.contact_pose(&xr);
            let cv = |a: [f64; 3]| carrier_w * Vector3::new(a[0], a[1], a[2]);
            kin.centre += cv(pose.offset);
            kin.velocity += cv(pose.velocity);
            kin.axis_y = cv(rg.spin_axis(&xr));
            kin.carrier_rate += cv([pose.rate[0], 0.0, pose.rate[2]]);
            kin.spin += pose.rate[1];
        }
        let road_sample = match inp.road_height {
            Some(h) => RoadSample { height: h[i], grad: [0.0, 0.0], tilt: [0.0, 0.0] },
            None => self.road_under(i, road, &kin),
        };
        let normal = if live { NormalForce::Ring(rg) } else { NormalForce::TyreFile };
        let ct = contact::evaluate_with(&self.tires[i], &self.settings, &kin, &road_sample, x[corner(i, RELAX_U)], x[corner(i, RELAX_V)], normal);
        dx[corner(i, RELAX_U)] = ct.du;
        dx[corner(i, RELAX_V)] = ct.dv;

        // Wrench at the wheel centre (world).
        let (mut wc_force, mut wc_moment) = corner::centre_wrench(&ct, &kin.centre);
        let mut ring_io = None;
        if live {
            // Contact wrench about the ring's evaluation centre in carrier axes → carcass → rim wrench.
            let fc = carrier_w.transpose() * wc_force;
            let mc = carrier_w.transpose() * wc_moment;
            let wr: Wrench = [fc.x, fc.y, fc.z, mc.x, mc.y, mc.z];
            let cw = rg.carcass(&xr, &disc.effects.carcass[i]);
            let rw = rg.rim_wrench(&xr, &cw, &wr);
            wc_force = carrier_w * Vector3::new(rw[0], rw[1], rw[2]);
            wc_moment = carrier_w * Vector3::new(rw[3], rw[4], rw[5]);
            ring_io = Some((xr, cw, wr));
        }
        let zp = x[corner(c.partner().index(), TRAVEL)];
        let torques = (inp.drive_torque, inp.brake_torque);
        let loads = self.corner_loads(i, body, &pose, &ct, (wc_force, wc_moment), (z, zd), zp, spin, torques, &disc.effects, h);
        dx[corner(i, SPIN)] = loads.spin_accel;

        ce.contact = ct;
        ce.centre = kin.centre;
        ce.carrier = carrier_w;
        ce.wc_force = wc_force;
        ce.wc_moment = wc_moment;
        ce.toe = -side * (pose.steer - delta);
        ce.camber = -side * pose.inclination;
        ce.road_wheel_angle = pose.steer;
        ce.spring_force = loads.spring_force;
        ce.damper_force = loads.damper_force;
        ce.arb_force = loads.arb_force;
        ce.effects_force = loads.effects_force;
        ce.spin_accel = loads.spin_accel;
        ce.kingpin_moment = loads.kingpin_moment;
        CornerTerms {
            r: pose.r,
            e: pose.e,
            c: pose.velocity_terms(body, zd),
            f_b: loads.force_b,
            m_b: loads.moment_b,
            q_z: loads.travel_force,
            carrier_b: pose.carrier_b,
            ring: ring_io,
            rack_force: loads.kingpin_moment * d_delta,
        }
    }

    /// The mass matrix and right-hand side (Kane's equations; see the module doc of `assembly`) and their solve.
    fn accelerations(&self, body: &BodyMotion, g_b: &Vector3<f64>, terms: &[CornerTerms; 4]) -> Accelerations {
        let p = &self.p;
        let (v, w) = (body.v, body.w);
        let ms = p.body.mass;
        let inertia = p.body.inertia();
        // Block form M = [A B; Bᵀ D] with D diagonal (one travel per corner): eliminate the travels
        // (Schur complement, A − B D⁻¹ Bᵀ is 6×6 SPD), solve by Cholesky, then back-substitute z̈.
        let mut a_blk = SMatrix::<f64, 6, 6>::zeros();
        let mut b_blk = SMatrix::<f64, 6, 4>::zeros();
        let mut d = [0.0; 4];
        let mut r2 = [0.0; 4];
        let f_aero = p.body.drag(&v);
        let mut f_v = g_b * ms + f_aero - w.cross(&v) * ms;
        let mut m_w = -w.cross(&(inertia * w));
        let mut i_w = inertia;
        let mut m_tot = ms;
        for (i, t) in terms.iter().enumerate() {
            let mu = self.unsprung_mass(i);
            let (r, e, cc) = (t.r, t.e, t.c);
            let sk = skew(&r);
            let rxe = r.cross(&e);
            m_tot += mu;
            i_w -= sk * sk * mu;
            // v̇ row: −m [r]× ω̇ ; ω row: m [r]× v̇
            let mut block = a_blk.fixed_view_mut::<3, 3>(0, 3);
            block -= sk * mu;
            let mut block = a_blk.fixed_view_mut::<3, 3>(3, 0);
            block += sk * mu;
            b_blk.fixed_view_mut::<3, 1>(0, i).copy_from(&(e * mu));
            b_blk.fixed_view_mut::<3, 1>(3, i).copy_from(&(rxe * mu));
            d[i] = mu * e.dot(&e);
            let f_i = t.f_b + g_b * mu;
            f_v += f_i - cc * mu;
            m_w += r.cross(&f_i) + t.m_b - r.cross(&cc) * mu;
            r2[i] = t.q_z + mu * e.dot(g_b) - mu * e.dot(&cc);
        }
        a_blk.fixed_view_mut::<3, 3>(0, 0).copy_from(&(Matrix3::identity() * m_tot));
        a_blk.fixed_view_mut::<3, 3>(3, 3).copy_from(&i_w);
        let mut r1 = SVector::<f64, 6>::zeros();
        r1.fixed_rows_mut::<3>(0).copy_from(&f_v);
        r1.fixed_rows_mut::<3>(3).copy_from(&m_w);
        for i in 0..4 {
            let col = b_blk.column(i).into_owned();
            a_blk -= col * col.transpose() / d[i];
            r1 -= col * (r2[i] / d[i]);
        }
        let a1 = a_blk.cholesky().map(|ch| ch.solve(&r1)).unwrap_or_else(|| SVector::from_element(f64::NAN));
        let z_acc: [f64; 4] = std::array::from_fn(|i| (r2[i] - b_blk.column(i).dot(&a1)) / d[i]);
        Accelerations { v_dot: Vector3::new(a1[0], a1[1], a1[2]), w_dot: Vector3::new(a1[3], a1[4], a1[5]), z_acc }
    }

    /// The body's, travels' and rings' derivatives from the solved accelerations, and the accelerations the
    /// outputs report. The ring is driven by the rim's specific force and angular acceleration (carrier axes;
    /// carrier ω̇ ≈ body ω̇, plus the spin acceleration).
    #[allow(clippy::too_many_arguments)]
    fn write_derivatives(
        &self,
        x: &[f64],
        body: &BodyMotion,
        g_b: &Vector3<f64>,
        terms: &[CornerTerms; 4],
        acc: &Accelerations,
        dx: &mut [f64],
        ev: &mut Eval,
    ) {
        use layout::*;
        let (v, w) = (body.v, body.w);
        let (v_dot, w_dot) = (acc.v_dot, acc.w_dot);
        let pos_dot = body.rot * v;
        dx[POS..POS + 3].copy_from_slice(pos_dot.as_slice());
        dx[QUAT..QUAT + 4].copy_from_slice(&body::attitude_rate(&x[QUAT..QUAT + 4], &w));
        dx[VEL..VEL + 3].copy_from_slice(v_dot.as_slice());
        dx[OMEGA..OMEGA + 3].copy_from_slice(w_dot.as_slice());
        for (i, t) in terms.iter().enumerate() {
            dx[corner(i, TRAVEL)] = x[corner(i, TRAVEL_RATE)];
            dx[corner(i, TRAVEL_RATE)] = acc.z_acc[i];
            // c_i already holds ω×v and the velocity-dependent terms.
            ev.corners[i].accel = v_dot + w_dot.cross(&t.r) + t.c + t.e * acc.z_acc[i];
            match &t.ring {
                None => dx[ring(i, 0)..ring(i, 0) + PER_RING].iter_mut().for_each(|d| *d = 0.0),
                Some((xr, cw, wr)) => {
                    let cb = t.carrier_b.transpose();
                    let sf = cb * (ev.corners[i].accel - g_b);
                    let aa = cb * w_dot + Vector3::new(0.0, ev.corners[i].spin_accel, 0.0);
                    let rim = RimMotion { specific_force: [sf.x, sf.y, sf.z], angular_accel: [aa.x, aa.y, aa.z], spin: x[corner(i, SPIN)] };
                    let d = self.rings[i].derivatives(xr, cw, wr, &rim);
                    dx[ring(i, 0)..ring(i, 0) + PER_RING].copy_from_slice(&d);
                }
            }
        }
        ev.body_accel = v_dot + w.cross(&v);
        ev.omega_dot = w_dot;
    }
}
