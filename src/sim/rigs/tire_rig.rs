//! Tyre K&C rig (docs/physics.md §2.4, thesis ch. 3): one tyre with its wheel centre held, standing on a pad that is
//! prescribed in vertical displacement z (+ pushes into the tyre), x, y (carrier axes, m) and rotation about z
//! (rad), at zero rolling speed and zero spin; or, with a belt speed V > 0, a flat-track: the pad is a belt
//! running at V under the freely rolling tyre and its rotation about z is the slip angle (`rolling`). Reports
//! the wheel-centre wrench (what a hub WFT on the fixed rim reads: the ring's `rim_wrench`, no rim inertia) and
//! splits the pad displacement into the carcass deflection (ring relative to rim, at the contact point) and the
//! contact(-patch) deflection, as the thesis does.
//!
//! # Model (carrier axes; a = the `carcass` amplitude, 0 = rigid tyre; d, θ = ring − rim, `tire::ring`)
//! * Ring contact point displacement (first order, R_l = R0 − ρ_c):
//!   e_x = a (d_x − θ_y R_l),  e_y = a (d_y + θ_x R_l),  e_z = a d_z,  e_ψ = a θ_z.
//! * Contact deflections: ρ_c = p_z − e_z (vertical), u = p_x − e_x, v = p_y − e_y, ψ_c = p_ψ − e_ψ, so
//!   carcass + contact deflection = pad displacement in every direction (identity of the rig's kinematics).
//! * Normal force: a > 0: the ring's residual spring `contact_normal_force(ρ_c, ρ̇_c)` (c_rz from the tyre
//!   file's C_z by the series rule, so the static total stays C_z); a = 0: the tyre file's F_z(ρ_c, ρ̇_c) with
//!   its damping scaled by `tire.vertical_damping_scale`, as the vehicle's contact has it.
//! * Tangential: at zero speed the MF slip forces are not meaningful; the deflection form of `contact.rs`
//!   reduces to u̇ = −V_sx, v̇ = V_sy (no |V_x| decay), i.e. u, v are the pad's displacement relative to the
//!   ring's contact point, computed here algebraically. Forces are the tyre's linearised slip springs:
//!   F_x = (C_κ(F_z)/σ_κ) u,  F_y = (|C_α(F_z)|/σ_α) v  (σ at the nominal load, like the vehicle's default),
//!   M_z = k_ψ ψ_c with the brush model's patch torsion k_ψ = k_y a_c²/3, a_c = √(2 R0 ρ) the half contact
//!   length at the total deflection ρ = p_z (an estimate; the tyre file has no patch torsion stiffness).
//! * Contact wrench on the ring about its centre: (F_x, F_y, F_z, R_l F_y, −R_l F_x, M_z); rim held, spin 0,
//!   gravity tared (the rig zeroes the unloaded tyre, so the ring's weight m_b g is not applied).
//! * Flat-track (V > 0): the contact deflections u, v become the states of the vehicle's relaxation
//!   (`tire::contact`, deflection form, in this rig's signs: v > 0 is the pad displaced +y from the ring):
//!   u̇ = (ṗ_x − ė_x) − (V/σκ) u,  v̇ = (ṗ_y − ė_y) − V sin ψ_c − (V/σα) v, with σ from the contact settings
//!   (nominal lengths, blended to the load-dependent ones by the `tire_relaxation` effect); forces and aligning
//!   torque are the Magic Formula's at κ = u/σκ, α = atan(−v/σα), γ = 0, Vx = V (steady state: α = ψ_c for a
//!   yawed belt, the vehicle's slip angle; the force builds up over the relaxation length). No wheel spin
//!   dynamics (free rolling: κ only from the pad's x motion); V should exceed `tire.low_speed`.
//! * RK4 at the sample step; pad position interpolated linearly inside a step, its rate piecewise constant.
//!
//! # Limits
//! Standing pad: no sliding (tangential springs without friction limit: keep |F_x|, |F_y| < μ F_z). Both: no
//! camber of the pad, small rotations; the MF's Q_FZ2 nonlinearity is not used when a > 0 (linear residual).

use crate::model::corner::Corner;
use crate::model::tire::contact::ContactSettings;
use crate::model::tire::magic_formula::{ContactForces, MagicFormula, SlipState};
use crate::model::tire::ring::{RimMotion, Ring, RingHysteresis, Wrench};
use crate::sim::assembly::VehicleModel;
use crate::sim::integrator::ExplicitRk;

/// Names of the wheel-centre wrench components, in `TireRigSample::wheel` order (channel `wheel.<corner>.<name>`).
pub const WRENCH: [&str; 6] = ["Fx", "Fy", "Fz", "Mx", "My", "Mz"];

/// Pad displacement: z (+ into the tyre), x, y (m), rotation about z (rad).
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct Pad {
    pub z: f64,
    pub x: f64,
    pub y: f64,
    pub yaw: f64,
}

/// One output sample of the rig.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct TireRigSample {
    /// Wheel-centre wrench (Fx, Fy, Fz, Mx, My, Mz), carrier axes (N, N·m): the tyre on the held rim.
    pub wheel: Wrench,
    /// Ring − rim deflections (x, y, z, camber, wind-up, yaw), scaled by the amplitude (m, rad).
    pub ring: [f64; 6],
    /// Carcass deflection at the contact point (x, y, z, yaw): e = (e_x, e_y, e_z, e_ψ).
    pub carcass: [f64; 4],
    /// Contact deflection (x, y, z, yaw): (u, v, ρ_c, ψ_c).
    pub contact: [f64; 4],
}

/// The tyre on the rig: one corner's tyre and ring of a vehicle model.
pub struct TireRig<'a> {
    mf: &'a MagicFormula,
    ring: &'a Ring,
    sigma: (f64, f64),
    damping_scale: f64,
    settings: ContactSettings,
    /// Belt speed (m/s): 0 = the standing pad, > 0 = the flat-track.
    speed: f64,
}

/// States: the ring's 12, then the contact deflections u, v of the flat-track.
const N_STATES: usize = 14;

struct Eval {
    sample: TireRigSample,
    dx: [f64; N_STATES],
}

impl<'a> TireRig<'a> {
    pub fn new(model: &'a VehicleModel, c: Corner) -> Self {
        let mf = model.tire(c);
        let sigma = mf.relaxation_lengths(mf.nominal_load(), 0.0);
        let damping_scale = model.p.tire.vertical_damping_scale;
        let settings = *model.contact_settings();
        Self { mf, ring: model.ring(c), sigma: (sigma.0.max(0.01), sigma.1.max(0.01)), damping_scale, settings, speed: 0.0 }
    }

    /// The same tyre on a flat-track belt running at `speed` (m/s; 0 = the standing pad).
    pub fn rolling(mut self, speed: f64) -> Self {
        self.speed = speed;
        self
    }

    /// Nominal load FNOMIN of the tyre file (N).
    pub fn nominal_load(&self) -> f64 {
        self.mf.nominal_load()
    }

    /// Static vertical stiffness of the tyre file (N/m).
    pub fn vertical_stiffness(&self) -> f64 {
        self.mf.vertical_stiffness()
    }

    fn eval(&self, x: &[f64], hyst: &RingHysteresis, p: &Pad, pd: &Pad) -> Eval {
        let xr: [f64; 12] = std::array::from_fn(|k| x[k]);
        let a = self.ring.amplitude();
        let r0 = self.mf.unloaded_radius();
        let rho_c = p.z - a * xr[2];
        let rho_rate = pd.z - a * xr[8];
        let r_l = r0 - rho_c.max(0.0);
        let fz = if a > 0.0 {
            self.ring.contact_normal_force(rho_c, rho_rate)
        } else if rho_c > 0.0 {
            self.mf.vertical_force(rho_c, rho_rate * self.damping_scale).max(0.0)
        } else {
            0.0
        };
        let e = [a * (xr[0] - xr[4] * r_l), a * (xr[1] + xr[3] * r_l), a * xr[2], a * xr[5]];
        let psi = p.yaw - e[3];
        let mut dx = [0.0; N_STATES];
        let (u, v, fx, fy, mz) = if self.speed > 0.0 {
            let (u, v, speed) = (x[12], x[13], self.speed);
            let (sk, sa) = self.settings.relaxation_lengths(self.mf, fz.max(0.05 * self.mf.nominal_load()), 0.0, speed);
            let slip = SlipState { fz, kappa: u / sk, alpha: (-v / sa).atan(), gamma: 0.0, vx: speed };
            let f = if fz > 0.0 { self.mf.forces(&slip) } else { ContactForces::default() };
            // Velocity of the ring's contact point (the carcass deflection's rate).
            let e_rate = [a * (xr[6] - xr[10] * r_l), a * (xr[7] + xr[9] * r_l)];
            dx[12] = (pd.x - e_rate[0]) - speed / sk * u;
            dx[13] = (pd.y - e_rate[1]) - speed * psi.sin() - speed / sa * v;
            (u, v, f.fx, f.fy, f.mz)
        } else {
            let (u, v) = (p.x - e[0], p.y - e[1]);
            let (kx, ky) = if fz > 0.0 {
                (self.mf.longitudinal_slip_stiffness(fz).abs() / self.sigma.0, self.mf.cornering_stiffness(fz, 0.0).abs() / self.sigma.1)
            } else {
                (0.0, 0.0)
            };
            let half = (2.0 * r0 * p.z.max(0.0)).sqrt();
            let kpsi = ky * half * half / 3.0;
            (u, v, kx * u, ky * v, kpsi * psi)
        };
        let contact: Wrench = [fx, fy, fz, r_l * fy, -r_l * fx, mz];
        let ev = self.ring.evaluate(&xr, hyst, &contact, &RimMotion::default());
        dx[..12].copy_from_slice(&ev.dx);
        let sample = TireRigSample { wheel: ev.rim_wrench, ring: std::array::from_fn(|k| a * xr[k]), carcass: e, contact: [u, v, rho_c, psi] };
        Eval { sample, dx }
    }

    /// Runs the rig along a pad history sampled at `dt`; one output per input sample.
    pub fn run(&self, pad: &[Pad], dt: f64) -> Vec<TireRigSample> {
        let n = pad.len();
        let mut x = vec![0.0; N_STATES];
        let mut hyst = RingHysteresis::default();
        let mut rk = ExplicitRk::rk4(N_STATES);
        let mut out = Vec::with_capacity(n);
        let rate = |k: usize| -> Pad {
            if n < 2 {
                return Pad::default();
            }
            let (i, j) = if k + 1 < n { (k, k + 1) } else { (k - 1, k) };
            let (p, q) = (pad[i], pad[j]);
            Pad { z: (q.z - p.z) / dt, x: (q.x - p.x) / dt, y: (q.y - p.y) / dt, yaw: (q.yaw - p.yaw) / dt }
        };
        for (k, &p0) in pad.iter().enumerate() {
            let pd = rate(k);
            out.push(self.eval(&x, &hyst, &p0, &pd).sample);
            if k + 1 == n {
                break;
            }
            let h0 = hyst;
            rk.step(&mut x, dt, |stage, y, d| {
                let c = [0.0, 0.5, 0.5, 1.0][stage.min(3)] * dt;
                let p = Pad { z: p0.z + c * pd.z, x: p0.x + c * pd.x, y: p0.y + c * pd.y, yaw: p0.yaw + c * pd.yaw };
                d.copy_from_slice(&self.eval(y, &h0, &p, &pd).dx);
            });
            let xe: [f64; 12] = std::array::from_fn(|i| x[i]);
            self.ring.update_hysteresis(&xe, &mut hyst);
        }
        out
    }

    /// Built-in programs at step `dt`: `vertical` (quasi-static load-unload 0 → 2·FNOMIN → 0 at 5 mm/s),
    /// `longitudinal` (±3 mm at 3 mm/s), `lateral` (±5 mm at 5 mm/s), `yaw` (±2° at 2°/s), the last three at
    /// the nominal load (pad pressed to FNOMIN/C_z in 1 s, held 0.5 s, two cycles); on the flat-track only,
    /// `cornering`: at 0.5, 1 and 1.5 FNOMIN (pressed in 0.5 s, held 0.3 s) slip-angle steps 0 → +2° → −2° → 0
    /// (each within 20 ms, held 0.4 s): the force's build-up over the relaxation length at each load.
    pub fn program(&self, name: &str, dt: f64) -> Result<Vec<Pad>, String> {
        use super::suspension_bench::triangle;
        let cz = self.vertical_stiffness();
        let fnom = self.nominal_load();
        let z_nom = fnom / cz;
        let pressed = |cycle: Vec<f64>, set: fn(&mut Pad, f64)| -> Vec<Pad> {
            let n_press = (1.0 / dt).round() as usize;
            let n_hold = (0.5 / dt).round() as usize;
            let mut v: Vec<Pad> = (0..n_press).map(|k| Pad { z: z_nom * k as f64 / n_press as f64, ..Pad::default() }).collect();
            v.extend(std::iter::repeat_n(Pad { z: z_nom, ..Pad::default() }, n_hold));
            v.extend(cycle.into_iter().map(|q| {
                let mut p = Pad { z: z_nom, ..Pad::default() };
                set(&mut p, q);
                p
            }));
            v
        };
        match name {
            "vertical" => {
                let zmax = 2.0 * fnom / cz;
                // Half a triangle cycle: 0 → +A → 0.
                Ok(triangle(zmax, 0.005, 0.5, dt).into_iter().map(|z| Pad { z: z.max(0.0), ..Pad::default() }).collect())
            }
            "longitudinal" => Ok(pressed(triangle(0.003, 0.003, 2.0, dt), |p, q| p.x = q)),
            "lateral" => Ok(pressed(triangle(0.005, 0.005, 2.0, dt), |p, q| p.y = q)),
            "yaw" => Ok(pressed(triangle(2f64.to_radians(), 2f64.to_radians(), 2.0, dt), |p, q| p.yaw = q)),
            "cornering" if self.speed > 0.0 => Ok(cornering_program(z_nom, dt)),
            "cornering" => Err("the tire_rig program 'cornering' runs on the flat-track: give a belt speed (--speed, m/s)".into()),
            other => Err(format!("unknown tire_rig program '{other}' (vertical, longitudinal, lateral, yaw, cornering)")),
        }
    }
}

/// The flat-track `cornering` program (see [`TireRig::program`]); `z_nom` the pad travel to the nominal load.
fn cornering_program(z_nom: f64, dt: f64) -> Vec<Pad> {
    let n = |t: f64| (t / dt).round() as usize;
    let step = 2f64.to_radians();
    let mut pads = Vec::new();
    let mut z_prev = 0.0;
    for load in [0.5, 1.0, 1.5] {
        let z = load * z_nom;
        let press = n(0.5);
        pads.extend((1..=press).map(|k| Pad { z: z_prev + (z - z_prev) * k as f64 / press as f64, ..Pad::default() }));
        pads.extend(std::iter::repeat_n(Pad { z, ..Pad::default() }, n(0.3)));
        let mut yaw = 0.0;
        for target in [step, -step, 0.0] {
            let ramp = n(0.02);
            pads.extend((1..=ramp).map(|k| Pad { z, yaw: yaw + (target - yaw) * k as f64 / ramp as f64, ..Pad::default() }));
            pads.extend(std::iter::repeat_n(Pad { z, yaw: target, ..Pad::default() }, n(0.4)));
            yaw = target;
        }
        z_prev = z;
    }
    pads
}
