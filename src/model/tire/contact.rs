//! Tyre contact: single-point contact geometry, slip velocities and first-order relaxation in the deflection
//! form, feeding the Magic Formula (docs/physics.md §2.3; Pacejka 2012 ch. 7).
//!
//! Geometry: the road normal n is taken vertical. With the spin axis y_c, the heading in the road plane is
//! l = (y_c × n)/|…|, the lateral direction s = n × l, the wheel-plane "up" u = l × y_c. The contact point lies
//! on −u at the loaded radius R_l = (z_wc − h)/(u·n); deflection ρ = R0 − R_l, ρ̇ = −(v_wc·n − ḣ)/(u·n),
//! ḣ = ∇h·v_wc. Inclination γ = asin(y_c·n) (ISO: top to the right +).
//! Slip: V_x = v_c·l, V_y = v_c·s at the contact point of the carrier, V_sx = V_x − Ω R_e.
//! Relaxation (deflection form, well-posed at standstill):
//!   u̇ = −V_sx − |V_x|/σ_κ · u,   v̇ = V_sy − |V_x|/σ_α · v,   κ' = u/σ_κ,   α' = atan(v/σ_α),
//! so in steady state κ' = −V_sx/|V_x| and α' = atan(V_sy/|V_x|), the MF inputs. Below `low_speed` a slip
//! damping −c(V)·V_s is added through the slip inputs (c fades as ½(1+cos(πV/V_low)), MF 6.1's VXLOW idea) so
//! the tyre spring does not ring at standstill. σ_κ, σ_α: the tyre file's lengths at its nominal load; the
//! `tire_relaxation` effect blends in their load dependence. Neither is taken below |V_x| h (one integration step of
//! relaxation time, `ContactSettings::min_relaxation_time`).
//! Normal force: the tyre file's F_z(ρ, ρ̇) (`NormalForce::TyreFile`), or with the `carcass` effect on, the rigid ring's
//! residual spring evaluated at the ring ([`evaluate_with`] with [`NormalForce::Ring`]; ρ̇ then unscaled).
//! Limits: no enveloping (short obstacles load the wheel through one point: use the effective-road effect),
//! the road normal is vertical (slopes and banks act through the height only), no turn slip.

use super::magic_formula::{ContactForces, MagicFormula, SlipState};
use super::ring::Ring;
use nalgebra::Vector3;

/// Road under one wheel: height (m) and its gradient (∂h/∂x, ∂h/∂y).
#[derive(Debug, Clone, Copy, Default)]
pub struct RoadSample {
    pub height: f64,
    /// Height gradient (∂h/∂x, ∂h/∂y), for the rate ḣ in the tyre damping.
    pub grad: [f64; 2],
    /// Gradient the contact normal follows: zero for the point contact (normal = world z), the effective
    /// road's slope with the enveloping cams (`tire::enveloping`).
    pub tilt: [f64; 2],
}

/// Kinematic input of one wheel, world frame.
#[derive(Debug, Clone, Copy)]
pub struct WheelKinematics {
    pub centre: Vector3<f64>,
    pub velocity: Vector3<f64>,
    /// Angular velocity of the wheel carrier (not the spin), world frame.
    pub carrier_rate: Vector3<f64>,
    /// Carrier axes in the world frame: x (heading at zero inclination), y (spin axis), z.
    pub axis_y: Vector3<f64>,
    /// Wheel spin relative to the carrier (rad/s, + rolling forward).
    pub spin: f64,
}

/// Tyre settings that are not in the `.tir` file.
#[derive(Debug, Clone, Copy)]
pub struct ContactSettings {
    pub rolling_radius_ratio: f64,
    pub vertical_damping_scale: f64,
    pub low_speed: f64,
    pub low_speed_damping: f64,
    /// Relaxation lengths (σκ, σα) at the nominal load, and the exponent a of the blend towards the
    /// load-dependent lengths of the tyre file, σ = σ_nom (σ(Fz)/σ_nom)^a (the `tire_relaxation` effect's
    /// amplitude; 0 keeps the nominal lengths, 1 gives the file's, any a keeps σ > 0).
    pub nominal_relaxation: (f64, f64),
    pub relaxation_load_blend: f64,
    /// Shortest relaxation time σ/|Vx| (s) the explicit integration follows: one integration step (h|λ| = 1
    /// against the third-order method's bound of 2.5). A shorter lag, a nearly unloaded tyre's, is lengthened
    /// to it: the force then follows the slip within about a step, as it would anyway.
    pub min_relaxation_time: f64,
}

impl ContactSettings {
    /// Relaxation lengths (σκ, σα) (m) at load `fz` (N, already floored for the relaxation), inclination
    /// `gamma` (rad) and forward speed `speed` (m/s): the nominal ones, blended towards the tyre file's
    /// load-dependent ones by the `tire_relaxation` amplitude, never below |Vx| h nor 0.01 m.
    pub fn relaxation_lengths(&self, mf: &MagicFormula, fz: f64, gamma: f64, speed: f64) -> (f64, f64) {
        let (sk0, sa0) = self.nominal_relaxation;
        let (sk, sa) = if self.relaxation_load_blend != 0.0 {
            let (sk, sa) = mf.relaxation_lengths(fz, gamma);
            let a = self.relaxation_load_blend;
            (sk0 * (sk.max(1e-3) / sk0).powf(a), sa0 * (sa.max(1e-3) / sa0).powf(a))
        } else {
            (sk0, sa0)
        };
        let shortest = (speed * self.min_relaxation_time).max(0.01);
        (sk.max(shortest), sa.max(shortest))
    }
}

/// Everything the contact computes for one wheel.
#[derive(Debug, Clone, Copy, Default)]
pub struct ContactResult {
    pub in_contact: bool,
    pub deflection: f64,
    pub loaded_radius: f64,
    pub rolling_radius: f64,
    pub slip: SlipState,
    pub forces: ContactForces,
    pub fz: f64,
    /// Contact point, force and moment (about the contact point) in the world frame.
    pub point: Vector3<f64>,
    pub force: Vector3<f64>,
    pub moment: Vector3<f64>,
    /// Contact axes in the world frame.
    pub heading: Vector3<f64>,
    pub lateral: Vector3<f64>,
    /// Relaxation state derivatives.
    pub du: f64,
    pub dv: f64,
    pub vx: f64,
    pub vsx: f64,
    pub vsy: f64,
}

/// Where the normal force comes from.
#[derive(Debug, Clone, Copy)]
pub enum NormalForce<'a> {
    /// The tyre file's vertical characteristic (rigid tyre).
    TyreFile,
    /// The rigid ring's residual spring-damper (`carcass` effect with amplitude > 0).
    Ring(&'a Ring),
}

/// The contact of one wheel (module doc), with the normal force from `normal`.
pub fn evaluate_with(mf: &MagicFormula, set: &ContactSettings, w: &WheelKinematics, road: &RoadSample, u: f64, v: f64, normal: NormalForce) -> ContactResult {
    let n = if road.tilt == [0.0, 0.0] { Vector3::z() } else { Vector3::new(-road.tilt[0], -road.tilt[1], 1.0).normalize() };
    let mut heading = w.axis_y.cross(&n);
    let hn = heading.norm();
    heading /= if hn > 1e-9 { hn } else { 1.0 };
    let lateral = n.cross(&heading);
    let up = heading.cross(&w.axis_y);
    let cos_up = up.dot(&n).max(0.2);
    let loaded_radius = (w.centre.z - road.height) / cos_up;
    let r0 = mf.unloaded_radius();
    let deflection = r0 - loaded_radius;
    let hdot = road.grad[0] * w.velocity.x + road.grad[1] * w.velocity.y;
    let deflection_rate = -(w.velocity.dot(&n) - hdot) / cos_up;
    let point = w.centre - up * loaded_radius.min(r0);

    // Slip velocities at the carrier's contact point (relaxation runs even when airborne, on zero force).
    let vc = w.velocity + w.carrier_rate.cross(&(point - w.centre));
    let vx = vc.dot(&heading);
    let vy = vc.dot(&lateral);
    let gamma = w.axis_y.dot(&n).clamp(-1.0, 1.0).asin();

    let fz = match normal {
        NormalForce::TyreFile if deflection > 0.0 => mf.vertical_force(deflection, deflection_rate * set.vertical_damping_scale),
        NormalForce::TyreFile => 0.0,
        NormalForce::Ring(ring) => ring.contact_normal_force(deflection, deflection_rate),
    };
    let fz_relax = fz.max(0.05 * mf.nominal_load());
    let rolling_radius = mf.effective_rolling_radius(fz_relax, w.spin) * set.rolling_radius_ratio;
    let vsx = vx - w.spin * rolling_radius;
    let vsy = vy;
    let speed = vx.abs();
    let (sk, sa) = set.relaxation_lengths(mf, fz_relax, gamma, speed);
    let du = -vsx - speed / sk * u;
    let dv = vsy - speed / sa * v;

    let mut kappa = u / sk;
    let mut alpha = (v / sa).atan();
    if speed < set.low_speed && fz > 0.0 {
        let c = set.low_speed_damping * 0.5 * (1.0 + (std::f64::consts::PI * speed / set.low_speed).cos());
        let kx = mf.longitudinal_slip_stiffness(fz).abs().max(1.0);
        let ky = mf.cornering_stiffness(fz, gamma);
        kappa -= c * vsx / kx;
        if ky.abs() > 1.0 {
            alpha -= c * vsy / ky;
        }
    }
    let slip = SlipState { fz, kappa, alpha, gamma, vx };
    let forces = if fz > 0.0 { mf.forces(&slip) } else { ContactForces::default() };
    let force = heading * forces.fx + lateral * forces.fy + n * fz;
    let moment = heading * forces.mx + lateral * forces.my + n * forces.mz;
    ContactResult {
        in_contact: fz > 0.0,
        deflection,
        loaded_radius,
        rolling_radius,
        slip,
        forces,
        fz,
        point,
        force,
        moment,
        heading,
        lateral,
        du,
        dv,
        vx,
        vsx,
        vsy,
    }
}
