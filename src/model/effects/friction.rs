//! Dry friction with stick: the LuGre model (Canudas de Wit et al. 1995; docs/physics.md §3.2), used by the strut
//! friction and the kingpin friction effects. It separates static from dynamic friction: below the break-away
//! force the contact sticks on its bristle stiffness σ0 (pre-sliding deflection Fs/σ0), above it slides with
//! the Stribeck curve g(v) = Fc + (Fs − Fc)·exp(−(v/vs)²).
//!   ż = v − σ0 |v| z / g(v),   F = σ0 z + σ2 v   (σ1 = 0: no micro-damping; the structure's damping acts).
//! Integration: the bristle state is updated once per step by backward Euler with v frozen,
//!   z⁺ = (z + h v) / (1 + h σ0 |v| / g(v)),
//! which is unconditionally stable however stiff σ0 is (Chrono's bristle update). Inside the Runge–Kutta stages the
//! force uses the same update with the stage velocity, so it is a smooth function of v and adds no stiffness.
//! Units are generic: force/velocity/deflection, or torque/angular rate/angle for a rotational joint.

/// The shape of a LuGre friction the diagnosis refits with its amplitude (every friction of the catalogue is a
/// LuGre contact).
pub const SHAPE: &[&str] = &["lugre.stiction", "lugre.stribeck_velocity", "lugre.presliding"];
/// The shape scanned before the friction is scored (`analysis::shape_scan`): the pre-sliding deflection, the
/// break-away against the sliding level (the amplitude scales both), then how fast it falls. The strut friction
/// on the bench only: on the steering rig the one-step score picked a rack friction's pre-sliding and Stribeck
/// velocity at a quarter of the truth's, from which the refit stalled at twice the noise floor.
pub const SHAPE_SCAN: &[super::ShapeScan] = &[
    super::ShapeScan { key: "lugre.presliding", grid: super::Grid::Factors(&[0.25, 0.5, 1.0, 2.0, 4.0]) },
    super::ShapeScan { key: "lugre.stiction", grid: super::Grid::Factors(&[0.8, 1.0, 1.25, 1.6, 2.0]) },
    super::ShapeScan { key: "lugre.stribeck_velocity", grid: super::Grid::Factors(&[0.25, 0.5, 1.0, 2.0, 4.0, 8.0]) },
];

use crate::params;
use crate::params::RelationError;

params! {
    /// LuGre friction element.
    pub struct LuGreParams {
        coulomb: f64 = 120.0 => real("N", 0.0, 1e5, "sliding (Coulomb) friction Fc"),
        stiction: f64 = 150.0 => real("N", 0.0, 1e5, "break-away (static) friction Fs >= Fc"),
        stribeck_velocity: f64 = 0.005 => real("m/s", 1e-5, 1.0, "Stribeck velocity vs over which Fs falls to Fc"),
        presliding: f64 = 2.0e-4 => real("m", 1e-6, 0.01, "pre-sliding deflection Fs/σ0 (0.05–0.5 mm for struts)"),
        viscous: f64 = 0.0 => real("N s/m", 0.0, 1e5, "viscous friction σ2"),
    }
    check(|s: &Self| if s.stiction < s.coulomb { Err(s.coulomb_above_stiction()) } else { Ok(()) })
}

impl LuGreParams {
    /// The units are the joint's (N or N m), so the error states none.
    fn coulomb_above_stiction(&self) -> RelationError {
        RelationError::Order { key: "coulomb".into(), value: self.coulomb, must_be: "at most", limit_key: "stiction".into(), limit: self.stiction, unit: "" }
    }

    fn sigma0(&self) -> f64 {
        self.stiction.max(1e-9) / self.presliding
    }

    fn stribeck(&self, v: f64) -> f64 {
        let r = v / self.stribeck_velocity;
        (self.coulomb + (self.stiction - self.coulomb) * (-r * r).exp()).max(1e-9)
    }

    /// Bristle deflection after a step h at velocity v, from z.
    pub fn bristle_after(&self, z: f64, v: f64, h: f64) -> f64 {
        (z + h * v) / (1.0 + h * self.sigma0() * v.abs() / self.stribeck(v))
    }

    /// Friction force over a step h at velocity v from bristle state z, scaled by `amplitude`.
    pub fn force(&self, z: f64, v: f64, h: f64, amplitude: f64) -> f64 {
        amplitude * (self.sigma0() * self.bristle_after(z, v, h) + self.viscous * v)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    #[test]
    fn sliding_force_is_coulomb_and_sticking_holds_below_breakaway() {
        let p = LuGreParams::default();
        let h = 1e-3;
        // Slide at 0.1 m/s long enough: the force settles at g(v) ≈ Fc.
        let mut z = 0.0;
        for _ in 0..1000 {
            z = p.bristle_after(z, 0.1, h);
        }
        assert!((p.force(z, 0.1, h, 1.0) - p.coulomb).abs() < 0.01 * p.coulomb);
        // At rest the deflection and force stay (stick), and never exceed Fs/σ0.
        assert!((p.bristle_after(z, 0.0, h) - z).abs() < 1e-15);
        assert!(z <= p.presliding + 1e-12);
    }
}
