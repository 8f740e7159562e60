//! Jounce bumper and rebound stop (docs/physics.md §3.1: PU/MCU bumper; thesis ch. 4 "elastic limiters").
//!
//! Jounce: after the free travel z_b the bumper is compressed by s = z − z_b > 0 with the force–compression
//! table F_el(s) (linear interpolation, end slope beyond), and a rate-independent-looking hysteresis by
//! loading/unloading branches F = F_el(s)·(1 + η·tanh(ṡ/v_h)) (η = half the relative loop height, 20–40 % loop).
//! Rebound: below −z_r a stiff linear stop k_r·(−z − z_r). Force at the wheel, positive pushing the wheel down.
//! Both scale with the amplitude; amplitude 0 or travel inside the free range gives exactly zero force.

use crate::params::RelationError;
use super::{BuildContext, Component, CornerMotion, Descriptor, Effect, Grid, Screening, ShapeScan};
use crate::model::table::Table1;
use crate::params;
use crate::rig::Rig;

params! {
    /// Bump and rebound stops.
    pub struct BumpStop {
        enabled: bool = false => flag("", 0.0, 1.0, "switch the effect on"),
        amplitude: f64 = 1.0 => real("-", 0.0, 10.0, "scale on the stop forces (0 = no stops)"),
        stop: BumpStopParams = BumpStopParams::default() => group("stop characteristics"),
    }
}

impl Effect for BumpStop {
    const DESCRIPTOR: Descriptor = Descriptor {
        name: "bump_stop",
        group_doc: "bump stop: jounce bumper with hysteresis and rebound stop (thesis ch. 4)",
        models: "jounce bumper beyond its clearance (table, loading/unloading branches) and a linear rebound stop",
        thesis: "ch. 4, elastic limiters",
        signature: "zero inside the free travel, bursts at peak jounce; only the outer travel bins of the residual map light up",
        isolated_by: "suspension_bench (large-amplitude triangle wave)",
        acts_in: &[Component::Corner],
        split: true,
        acts_with: None,
        screening: Some(Screening {
            shape: &["stop.jounce_clearance", "stop.hysteresis", "stop.rebound_clearance"],
            scan: &[ShapeScan { key: "stop.jounce_clearance", grid: Grid::Factors(&[0.2, 0.35, 0.5, 0.65, 0.8, 1.0, 1.3, 1.6]) }],
            ..Screening::linear(&[Rig::SuspensionBench], 0.2)
        }),
    };
    type Memory = ();
    /// The bumper's force–compression table.
    type Built = Table1;

    crate::effect_switch!();

    fn build(&self, _: &BuildContext) -> Result<Table1, RelationError> {
        self.stop.table().map_err(|e| e.within("effects.bump_stop.stop"))
    }

    fn validate(&self) -> Result<(), RelationError> {
        self.stop.table().map(|_| ()).map_err(|e| e.within("stop"))
    }

    fn wheel_force(&self, a: f64, table: &Table1, _: &(), m: &CornerMotion) -> Option<f64> {
        Some(self.stop.force(table, m.travel, m.rate, a))
    }
}

params! {
    /// Jounce bumper and rebound stop, at the wheel.
    pub struct BumpStopParams {
        jounce_clearance: f64 = 0.06 => real("m", 0.0, 0.5, "free wheel travel before the bumper touches"),
        compression: Vec<f64> = vec![0.0, 0.005, 0.010, 0.015, 0.025] => table("m", 0.0, 0.5, "bumper compression points (rising, from 0)"),
        force: Vec<f64> = vec![0.0, 500.0, 1500.0, 4000.0, 10000.0] => table("N", 0.0, 1e6, "bumper force at the compression points (docs/physics.md §3.1)"),
        hysteresis: f64 = 0.15 => real("-", 0.0, 0.9, "half relative loop height η: loading ×(1+η), unloading ×(1−η)"),
        hysteresis_velocity: f64 = 0.01 => real("m/s", 1e-4, 1.0, "compression rate over which the branch changes"),
        rebound_clearance: f64 = 0.08 => real("m", 0.0, 0.5, "free rebound travel before the rebound stop"),
        rebound_rate: f64 = 2.0e5 => real("N/m", 0.0, 1e8, "rebound stop stiffness"),
    }
}

impl BumpStopParams {
    pub fn table(&self) -> Result<Table1, RelationError> {
        Table1::new(&self.compression, &self.force).map_err(RelationError::table("compression"))
    }

    pub fn force(&self, table: &Table1, z: f64, zdot: f64, amplitude: f64) -> f64 {
        let s = z - self.jounce_clearance;
        let jounce = if s > 0.0 { table.eval(s).max(0.0) * (1.0 + self.hysteresis * (zdot / self.hysteresis_velocity).tanh()) } else { 0.0 };
        let r = -z - self.rebound_clearance;
        let rebound = if r > 0.0 { -self.rebound_rate * r } else { 0.0 };
        amplitude * (jounce + rebound)
    }
}
