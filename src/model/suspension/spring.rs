//! Coil spring with motion ratio (docs/physics.md §3.1).
//!
//! Spring deflection from the design position d(z) = ∫MR dz = MR0·z + ½·MR'·z² for wheel travel z (jounce +).
//! Spring force F_s(d) = F_preload + f(d), f from a table (deflection → force change, linear interpolation and
//! linear extrapolation with the end slopes) when one is given, else the polynomial k1 d + k2 d² + k3 d³.
//! Force at the wheel (generalised force on travel, virtual work): F_w = MR(z)·F_s(d(z)).
//! The preload is not a parameter: it is solved so the car sits at design ride height (z = 0) under its own
//! weight (`sim::assembly`). Limits: no coil bind, no spring seat friction (see the bearing-model effects).

use crate::model::table::Table1;
use crate::params;
use crate::params::RelationError;

params! {
    /// Coil spring, at the spring.
    pub struct SpringParams {
        rate: f64 = 26600.0 => real("N/m", 1.0, 1e7, "linear spring rate k1 at the spring (wheel rate = k1 MR^2)"),
        quadratic: f64 = 0.0 => real("N/m2", -1e9, 1e9, "quadratic rate k2 (progressive spring) at the spring"),
        cubic: f64 = 0.0 => real("N/m3", -1e12, 1e12, "cubic rate k3 at the spring"),
        motion_ratio: f64 = 0.95 => real("-", 0.05, 2.0, "spring deflection per unit wheel travel at design"),
        motion_ratio_slope: f64 = 0.0 => real("1/m", -50.0, 50.0, "change of the spring motion ratio per unit wheel travel"),
        table_deflection: Vec<f64> = vec![] => table("m", -1.0, 1.0, "optional spring table: deflection from design (rising; overrides the polynomial)"),
        table_force: Vec<f64> = vec![] => table("N", -1e6, 1e6, "optional spring table: force change from the design force"),
    }
}

impl SpringParams {
    pub fn check(&self) -> Result<(), RelationError> {
        Spring::new(self).map(|_| ())
    }
}

/// A spring ready to evaluate (table pre-built).
#[derive(Debug, Clone)]
pub struct Spring {
    p: SpringParams,
    table: Option<Table1>,
    /// Spring force at design position (N), set by the static equilibrium.
    pub preload: f64,
}

impl Spring {
    pub fn new(p: &SpringParams) -> Result<Self, RelationError> {
        let table = if p.table_deflection.is_empty() && p.table_force.is_empty() {
            None
        } else {
            Some(Table1::new(&p.table_deflection, &p.table_force).map_err(RelationError::table("table_deflection"))?)
        };
        Ok(Self { p: p.clone(), table, preload: 0.0 })
    }

    pub fn motion_ratio(&self, z: f64) -> f64 {
        self.p.motion_ratio + self.p.motion_ratio_slope * z
    }

    pub fn deflection(&self, z: f64) -> f64 {
        self.p.motion_ratio * z + 0.5 * self.p.motion_ratio_slope * z * z
    }

    /// Spring force change from design for a deflection d (N).
    fn force_change(&self, d: f64) -> f64 {
        match &self.table {
            Some(t) => t.eval(d),
            None => d * (self.p.rate + d * (self.p.quadratic + d * self.p.cubic)),
        }
    }

    /// Generalised force on wheel travel (N), positive pushing the wheel down (away from the body).
    pub fn wheel_force(&self, z: f64) -> f64 {
        self.motion_ratio(z) * (self.preload + self.force_change(self.deflection(z)))
    }

    /// The spring's rate at design (N/m of its own deflection), by central difference: what a mount in series
    /// with it sees (`effects::top_mount`).
    pub fn design_rate(&self) -> f64 {
        let h = 1e-5;
        (self.force_change(h) - self.force_change(-h)) / (2.0 * h)
    }

    /// Wheel rate dF_w/dz at travel z (N/m), by central difference (used for reference formulas and docs).
    pub fn wheel_rate(&self, z: f64) -> f64 {
        let h = 1e-5;
        (self.wheel_force(z + h) - self.wheel_force(z - h)) / (2.0 * h)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn linear_wheel_rate_is_k_mr_squared() {
        let p = SpringParams::default();
        let mut s = Spring::new(&p).unwrap();
        s.preload = 3000.0;
        let kw = s.wheel_rate(0.0);
        assert!((kw - p.rate * p.motion_ratio.powi(2)).abs() < 1e-3 * kw);
    }
}
