//! The chassis as a subsystem ("the rest"): the sprung body as a 6-DOF rigid body with aerodynamic drag,
//! loaded by the four corners' wrenches. In: each corner's force and moment on the body (body axes, about the
//! reference point = CG). Out: the body's pose, velocities and their derivatives (what the corners need) and
//! the body channels of the full vehicle. Equations (docs/physics.md §6, Newton–Euler in body axes):
//!   m_s (v̇ + ω×v) = m_s g + F_aero + Σ F_i,   I ω̇ + ω×(I ω) = Σ M_i,   q̇ = ½ q ⊗ (0, ω).
//! States: position (world), attitude quaternion, v, ω (the full vehicle's first 13 states).

use super::{Kind, Subsystem};
use crate::model::body;
use crate::model::corner::Corner;
use crate::ports::{input_table, names, quantities, DependencyKind, Feedthrough, InputSource, InputValues, OutputSink, Port};
use crate::sim::assembly::{layout, VehicleModel, GRAVITY};
use crate::sim::interface::{BODY_MOTION, BODY_V_DOT, BODY_W_DOT, CORNER_WRENCH};
use crate::sim::outputs::{put_cg_acceleration, put_euler_angles};
use nalgebra::{Matrix3, Vector3};

pub struct ChassisSubsystem {
    model: VehicleModel,
    inputs: Vec<Port>,
    x0: Vec<f64>,
    inertia_inv: Matrix3<f64>,
    support: Support,
}

/// What the corners carry of the body at rest (N, FL FR RL RR): all the chassis needs of them (the start values
/// of its inputs). A chassis FMU keeps it in its `fmu.toml` instead of the corners' data.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Support {
    pub sprung_loads: [f64; 4],
}

impl Support {
    /// The sprung share of each corner's static load on the vehicle `model`.
    pub fn on(model: &VehicleModel) -> Support {
        Support { sprung_loads: Corner::ALL.map(|c| model.design[c.index()].static_load - model.unsprung_mass(c.index()) * GRAVITY) }
    }

    /// Finite loads; the error names the first that is not.
    pub fn check(&self) -> Result<(), String> {
        match self.sprung_loads.iter().position(|l| !l.is_finite()) {
            Some(k) => Err(format!("[support] sprung_loads[{k}] = {}: a corner's load on the body must be finite", self.sprung_loads[k])),
            None => Ok(()),
        }
    }
}

impl ChassisSubsystem {
    /// The chassis of `model` (its body keys), the corners carrying it as `support` says.
    pub fn new(model: VehicleModel, initial_speed: f64, support: Support) -> Self {
        let x0 = model.initial_state(initial_speed, 0.0)[..layout::CORNER0].to_vec();
        let inertia_inv = model.p.body.inertia().try_inverse().unwrap_or_else(Matrix3::identity);
        let mut sub = Self { model, inputs: Vec::new(), x0, inertia_inv, support };
        sub.inputs = input_table(|src| sub.read(src));
        sub
    }

    /// Reads the corners' wrenches on the body in table order (their starts: each corner's sprung static load).
    fn read(&self, src: &mut dyn InputSource) -> [[f64; 6]; 4] {
        Corner::ALL.map(|c| {
            let sprung = self.support.sprung_loads[c.index()];
            std::array::from_fn(|k| src.get(&CORNER_WRENCH[k], Some(c), if k == 2 { sprung } else { 0.0 }))
        })
    }

    /// (v̇, ω̇) in body axes at state x for the corner wrenches in u.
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
        for c in self.read(&mut InputValues::new(u)) {
            f += Vector3::new(c[0], c[1], c[2]);
            m += Vector3::new(c[3], c[4], c[5]);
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
    fn inputs(&self) -> &[Port] {
        &self.inputs
    }
    fn initial_state(&self) -> Vec<f64> {
        self.x0.clone()
    }
    fn vehicle_states(&self) -> Vec<usize> {
        (0..layout::CORNER0).collect()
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
        // The body's motion in `BODY_MOTION` order: position, quaternion, velocity, angular velocity (the first 13
        // states) and their derivatives.
        let motion = x[..OMEGA + 3].iter().copied().chain(v_dot.iter().copied()).chain(w_dot.iter().copied());
        for (d, v) in BODY_MOTION.iter().zip(motion) {
            out.port(d, None, v);
        }
        let (roll, pitch, yaw) = body::euler_angles(&body::attitude(&x[QUAT..QUAT + 4]));
        let v = Vector3::new(x[VEL], x[VEL + 1], x[VEL + 2]);
        let w = Vector3::new(x[OMEGA], x[OMEGA + 1], x[OMEGA + 2]);
        put_euler_angles(out, roll, pitch, yaw);
        put_cg_acceleration(out, &(v_dot + w.cross(&v)), &v);
    }
    /// Newton–Euler: the body's accelerations (and the CG's) are linear in the corners' wrenches, with the mass
    /// and the inertia as factors: v̇ and a_x... on the force components along their own axis, ω̇ on the moments
    /// the inertia tensor couples (roll with yaw through I_xz); the pose and the velocities are states.
    fn feedthrough(&self) -> Feedthrough {
        let mut f = Feedthrough::default();
        f.reads_none(names(&BODY_MOTION[..BODY_V_DOT], None)).reads_none(quantities("body", None, &["roll", "pitch", "yaw", "sideslip"]));
        let wrench = |k: usize| Corner::ALL.map(|c| crate::ports::port_name(CORNER_WRENCH[k].group, Some(c), CORNER_WRENCH[k].quantity));
        for (k, cg) in ["ax", "ay", "az"].into_iter().enumerate() {
            let mut outs = names([&BODY_MOTION[BODY_V_DOT + k]], None);
            outs.push(format!("body.{cg}"));
            f.reads_as(outs, wrench(k), DependencyKind::Fixed);
        }
        let coupled: [&[usize]; 3] = [&[3, 5], &[4], &[3, 5]];
        for (k, on) in coupled.into_iter().enumerate() {
            f.reads_as(names([&BODY_MOTION[BODY_W_DOT + k]], None), on.iter().flat_map(|&m| wrench(m)), DependencyKind::Fixed);
        }
        f
    }
    fn step(&self) -> f64 {
        self.model.step
    }
}
