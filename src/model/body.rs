//! Sprung mass: a 6-DOF rigid body (thesis ch. 2, "sprung mass characteristics model"; docs/physics.md §6).
//!
//! State: CG position in the world frame (m), attitude as a unit quaternion body→world (no singularity at any
//! attitude), CG velocity and angular velocity in body axes (m/s, rad/s). Axes ISO 8855: x forward, y left, z up.
//! Equations (assembled with the unsprung masses in `sim::assembly`):
//!   m (v̇ + ω×v) = ΣF,   I ω̇ + ω×(Iω) = ΣM,   ṗ = R v,   q̇ = ½ q ⊗ (0, ω).
//! Aerodynamic drag F = ½ ρ c_d A |v_x| v_x acts at the CG height (no lift, no pitch moment): an optional term.

use crate::params;
use nalgebra::{Matrix3, Quaternion, UnitQuaternion, Vector3};

params! {
    /// Sprung mass (body) and aerodynamics.
    pub struct BodyParams {
        wheelbase: f64 = 2.65 => real("m", 0.5, 20.0, "wheelbase, front to rear axle at design"),
        mass: f64 = 1350.0 => real("kg", 50.0, 50000.0, "sprung mass (body, without the four unsprung corner masses)"),
        cg_to_front_axle: f64 = 1.0404 => real("m", 0.0, 10.0, "longitudinal distance from the front axle to the sprung-mass CG"),
        cg_lateral: f64 = 0.0 => real("m", -0.5, 0.5, "lateral offset of the sprung-mass CG, + left"),
        cg_height: f64 = 0.55 => real("m", 0.1, 3.0, "height of the sprung-mass CG above flat ground at design ride height"),
        ixx: f64 = 500.0 => real("kg m2", 1.0, 1e6, "sprung-mass roll inertia about its CG"),
        iyy: f64 = 2150.0 => real("kg m2", 1.0, 1e6, "sprung-mass pitch inertia about its CG"),
        izz: f64 = 2400.0 => real("kg m2", 1.0, 1e6, "sprung-mass yaw inertia about its CG"),
        ixz: f64 = 0.0 => real("kg m2", -1e5, 1e5, "sprung-mass roll-yaw product of inertia"),
        aero: AeroParams = AeroParams::default() => group("aerodynamic drag"),
    }
}

params! {
    /// Aerodynamic drag.
    pub struct AeroParams {
        enabled: bool = true => flag("", 0.0, 1.0, "apply aerodynamic drag"),
        drag_area: f64 = 0.66 => real("m2", 0.0, 20.0, "drag coefficient times frontal area c_d A (0.30 x 2.2 m2)"),
        air_density: f64 = 1.2 => real("kg/m3", 0.5, 1.5, "air density"),
    }
}

impl BodyParams {
    pub fn inertia(&self) -> Matrix3<f64> {
        Matrix3::new(self.ixx, 0.0, -self.ixz, 0.0, self.iyy, 0.0, -self.ixz, 0.0, self.izz)
    }

    /// Drag force in body axes for a body-frame velocity (opposes forward motion only; crosswind not modelled).
    pub fn drag(&self, v_body: &Vector3<f64>) -> Vector3<f64> {
        if !self.aero.enabled {
            return Vector3::zeros();
        }
        let vx = v_body.x;
        Vector3::new(-0.5 * self.aero.air_density * self.aero.drag_area * vx.abs() * vx, 0.0, 0.0)
    }
}

/// The attitude quaternion from its four stored components (w, x, y, z), normalised.
pub fn attitude(q: &[f64]) -> UnitQuaternion<f64> {
    UnitQuaternion::from_quaternion(Quaternion::new(q[0], q[1], q[2], q[3]))
}

/// q̇ = ½ q ⊗ (0, ω) for ω in body axes, as (w, x, y, z).
pub fn attitude_rate(q: &[f64], w: &Vector3<f64>) -> [f64; 4] {
    let qq = Quaternion::new(q[0], q[1], q[2], q[3]);
    let d = qq * Quaternion::new(0.0, w.x, w.y, w.z) * 0.5;
    [d.w, d.i, d.j, d.k]
}

/// ISO 8855 Tait-Bryan angles (roll, pitch, yaw) of a body→world attitude (z-y'-x'' sequence). Used only for
/// output and the driver: the integrator never goes through them.
pub fn euler_angles(q: &UnitQuaternion<f64>) -> (f64, f64, f64) {
    q.euler_angles()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn attitude_rate_integrates_to_the_rotation() {
        // Constant yaw rate 0.5 rad/s for 2 s by small Euler steps gives yaw 1.0 rad.
        let mut q = [1.0, 0.0, 0.0, 0.0];
        let w = Vector3::new(0.0, 0.0, 0.5);
        let h = 1e-5;
        for _ in 0..200_000 {
            let d = attitude_rate(&q, &w);
            for k in 0..4 {
                q[k] += h * d[k];
            }
        }
        let (r, p, y) = euler_angles(&attitude(&q));
        assert!(r.abs() < 1e-9 && p.abs() < 1e-9);
        assert!((y - 1.0).abs() < 1e-4, "{y}");
    }
}
