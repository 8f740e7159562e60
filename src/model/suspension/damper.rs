//! Damper with a force–velocity table (docs/physics.md §3.1).
//!
//! Damper velocity v_d = MR_d·ż (compression +). Force F_d(v_d) from a table of (velocity, force), linear
//! interpolation, linear extrapolation with the end slopes; rebound (v_d < 0) and compression (v_d > 0) branches
//! are independent, so the usual rebound/compression asymmetry is part of the base characteristic. Force at the
//! wheel: F_w = MR_d·F_d. Limits: no gas force, no frequency dependence, no friction (bearing-model effects).
//! Default table: the C-segment front values of docs/physics.md §3.1 (rebound 500 N at 0.1 m/s, 1050 at 0.3, 2100 at 1;
//! compression 220, 420, 850).

use crate::model::table::Table1;
use crate::params;
use crate::params::RelationError;

params! {
    /// Damper, at the damper.
    pub struct DamperParams {
        motion_ratio: f64 = 0.95 => real("-", 0.05, 2.0, "damper velocity per unit wheel velocity"),
        velocity: Vec<f64> = vec![-1.0, -0.3, -0.1, 0.0, 0.1, 0.3, 1.0] => table("m/s", -20.0, 20.0, "damper velocity points, compression + (rising)"),
        force: Vec<f64> = vec![-2100.0, -1050.0, -500.0, 0.0, 220.0, 420.0, 850.0] => table("N", -1e6, 1e6, "damper force at the velocity points, + resists compression"),
    }
}

#[derive(Debug, Clone)]
pub struct Damper {
    motion_ratio: f64,
    table: Table1,
}

impl Damper {
    pub fn new(p: &DamperParams) -> Result<Self, RelationError> {
        let table = Table1::new(&p.velocity, &p.force).map_err(RelationError::table("velocity"))?;
        Ok(Self { motion_ratio: p.motion_ratio, table })
    }

    pub fn motion_ratio(&self) -> f64 {
        self.motion_ratio
    }

    /// The force–velocity table at the damper (N against m/s).
    pub fn table(&self) -> &Table1 {
        &self.table
    }

    /// Generalised force on wheel travel for a travel rate ż (N), positive pushing the wheel down.
    pub fn wheel_force(&self, zdot: f64) -> f64 {
        self.motion_ratio * self.table.eval(self.motion_ratio * zdot)
    }

    /// Linear wheel damping rate at zero velocity, average of both branches' first segments (Ns/m).
    pub fn wheel_rate_at_zero(&self) -> f64 {
        let h = 1e-4;
        self.motion_ratio * (self.wheel_force(h) - self.wheel_force(-h)) / (2.0 * h)
    }
}
