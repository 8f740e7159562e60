//! Rack-and-pinion steering with column torsion bar (thesis ch. 2; docs/physics.md §5).
//!
//! Degrees of freedom: rack travel x_r (+ steers left) and, when the input is a steering-wheel torque, the
//! steering-wheel angle θ_sw (with an angle input θ_sw is prescribed). The pinion is rigid on the rack,
//! θ_p = x_r / r_p. Equations:
//!   torsion bar     T_tb = k_tb (θ_sw − θ_p) + c_tb (θ̇_sw − θ̇_p)                      (= steering-wheel torque)
//!   steering wheel  J_sw θ̈_sw = T_drv − T_tb                                           (torque input only)
//!   rack            m_eff ẍ_r = T_tb / r_p + Σ_i M_kp,i ∂δ_i/∂x_r − c_r ẋ_r,   m_eff = m_r + Σ_i I_kp (∂δ_i/∂x_r)²
//!   kingpin moment  M_kp = e_kp · [(r_cp − r_kp) × F_cp + M_cp]   (scrub·Fx, trail·Fy, the tyre Mz; the
//!                   weight-jacking moment of Fz from KPI and caster is included through the same cross product)
//! Road-wheel angles from the K&C steer curve (Ackermann): δ_L = g1 x_r + g2 x_r², δ_R = g1 x_r − g2 x_r², so the
//! inner wheel steers more. Overall ratio at centre i_s = 1/(g1 r_p).
//! Power assist, kingpin friction and freeplay are effects (`steering_assist`, `kingpin_friction`,
//! `steering_freeplay`).
//! Limits: no rack end stops; kingpin axis fixed in the carrier (no caster/KPI change with travel).

use crate::params;

params! {
    /// Rack-and-pinion steering, column and kingpin geometry.
    pub struct SteeringParams {
        pinion_radius: f64 = 0.0085 => real("m", 0.001, 0.1, "pinion pitch radius r_p (C-factor 2π r_p = 53 mm/rev)"),
        steer_gain: f64 = 7.84 => real("rad/m", 0.1, 100.0, "road-wheel angle per rack travel at centre g1 (1/steering-arm length; i_s = 1/(g1 r_p) = 15)"),
        ackermann: f64 = 10.0 => real("rad/m2", -1000.0, 1000.0, "quadratic term g2 of the steer curve: the inner wheel steers more for g2 > 0"),
        rack_mass: f64 = 4.0 => real("kg", 0.1, 100.0, "rack and tie-rod mass"),
        kingpin_inertia: f64 = 1.2 => real("kg m2", 0.0, 50.0, "inertia of wheel and knuckle about the kingpin axis, per side"),
        rack_damping: f64 = 600.0 => real("Ns/m", 0.0, 1e6, "viscous damping of the rack (seals, gear)"),
        torsion_bar_rate: f64 = 115.0 => real("Nm/rad", 1.0, 1e5, "column torsion-bar stiffness k_tb (2 Nm/deg)"),
        torsion_bar_damping: f64 = 0.2 => real("Nm s/rad", 0.0, 100.0, "column torsion-bar damping c_tb"),
        wheel_inertia: f64 = 0.04 => real("kg m2", 0.001, 10.0, "steering-wheel inertia J_sw (torque input only)"),
        caster: f64 = 0.087 => real("rad", -0.5, 0.5, "caster angle of the kingpin axis (top rearward +)"),
        kingpin_inclination: f64 = 0.21 => real("rad", -0.5, 0.5, "kingpin inclination (top inward +)"),
        scrub_radius: f64 = 0.01 => real("m", -0.2, 0.2, "kingpin ground point inboard of the contact centre +"),
        caster_trail: f64 = 0.02 => real("m", -0.2, 0.2, "kingpin ground point ahead of the contact centre +"),
    }
}

/// Side of a corner: +1 left, −1 right.
pub type Side = f64;

impl SteeringParams {
    /// Road-wheel angle (about body z, + left) of a steered wheel for rack travel x_r, and ∂δ/∂x_r.
    pub fn wheel_angle(&self, rack: f64, side: Side) -> (f64, f64) {
        let q = side * self.ackermann;
        (rack * (self.steer_gain + q * rack), self.steer_gain + 2.0 * q * rack)
    }

    pub fn overall_ratio(&self) -> f64 {
        1.0 / (self.steer_gain * self.pinion_radius)
    }

    /// Unit vector of the kingpin axis (carrier axes, pointing up) on `side`: tilted rearward by the caster and
    /// inward by the kingpin inclination. Constant per vehicle; the model computes it once.
    pub fn kingpin_axis(&self, side: Side) -> [f64; 3] {
        let (tc, tk) = (self.caster.tan(), self.kingpin_inclination.tan());
        let n = (1.0 + tc * tc + tk * tk).sqrt();
        [-tc / n, -side * tk / n, 1.0 / n]
    }

    /// Kingpin moment about `axis` (`kingpin_axis(side)`) from the contact-patch wrench (force and moment in the
    /// carrier frame at the contact centre).
    pub fn kingpin_moment(&self, axis: &[f64; 3], side: Side, f: [f64; 3], m: [f64; 3]) -> f64 {
        let e = axis;
        // r = r_cp − r_kp: the contact centre seen from the kingpin ground point.
        let r = [-self.caster_trail, side * self.scrub_radius, 0.0];
        let rxf = [r[1] * f[2] - r[2] * f[1], r[2] * f[0] - r[0] * f[2], r[0] * f[1] - r[1] * f[0]];
        e[0] * (rxf[0] + m[0]) + e[1] * (rxf[1] + m[1]) + e[2] * (rxf[2] + m[2])
    }

    /// Torsion-bar torque (= steering-wheel torque felt by the driver), Nm, with a total angular freeplay `lash`
    /// (rad at the steering wheel, 0 = none; the `steering_freeplay` effect) in series with the bar: while the
    /// twist Δθ = θ_sw − x_r/r_p is inside ±lash/2 nothing is transmitted, beyond it the bar twists by the excess.
    /// The flanks take up over ±w = ±lash/8 around the band edge (the engaged twist e(|Δθ|) rises as
    /// (|Δθ| − lash/2 + w)²/(4w) there, C¹ with the dead band and the line |Δθ| − lash/2), and the bar's damping
    /// engages with the slope e'. Without that take-up the torque would jump by the damping force at each
    /// contact: the rack would bounce in the gap with a response that changes by a chaotic amount with the lash,
    /// which no fit can follow. At lash 0 this is the bar alone, exactly.
    pub fn torsion_bar_torque(&self, sw_angle: f64, sw_rate: f64, rack: f64, rack_rate: f64, lash: f64) -> f64 {
        let r = self.pinion_radius;
        let twist = sw_angle - rack / r;
        let damping = self.torsion_bar_damping * (sw_rate - rack_rate / r);
        if lash == 0.0 {
            return self.torsion_bar_rate * twist + damping;
        }
        let (half, w) = (0.5 * lash, 0.125 * lash);
        let a = twist.abs();
        let (engaged, slope) = if a <= half - w {
            return 0.0;
        } else if a >= half + w {
            (a - half, 1.0)
        } else {
            let x = a - half + w;
            (x * x / (4.0 * w), x / (2.0 * w))
        };
        self.torsion_bar_rate * engaged * twist.signum() + slope * damping
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    #[test]
    fn ackermann_inner_wheel_steers_more_and_ratio_is_fifteen() {
        let s = SteeringParams::default();
        let (dl, _) = s.wheel_angle(0.05, 1.0);
        let (dr, _) = s.wheel_angle(0.05, -1.0);
        assert!(dl > dr && dr > 0.0);
        assert!((s.overall_ratio() - 15.0).abs() < 0.01);
    }
    #[test]
    fn trail_times_lateral_force_is_the_kingpin_moment() {
        // Pure lateral force Fy at the contact centre, no caster/KPI: M_kp = −trail·Fy about z.
        let s = SteeringParams { caster: 0.0, kingpin_inclination: 0.0, ..Default::default() };
        let m = s.kingpin_moment(&s.kingpin_axis(1.0), 1.0, [0.0, 1000.0, 0.0], [0.0; 3]);
        assert!((m - (-s.caster_trail * 1000.0)).abs() < 1e-9);
    }
}
