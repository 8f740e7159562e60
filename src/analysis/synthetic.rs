//! Bench measurements with a hidden effect, generated from the model with a seed (for the demo and the
//! tests): the "truth" is a vehicle with its spring rate off by `spring_mismatch` and the `hidden` settings
//! (effects switched on), driven on the suspension bench by a slow triangle to 70 mm (beyond the 60 mm jounce
//! clearance) plus sine sweeps at 5 and 20 mm (0.5 Hz to `sweep_to`, 8 Hz by default), with white force noise of `noise` × the force
//! range and a slow drift (a 0.05 Hz sine of `drift` × the range: sensor offset drift, unrelated to the
//! suspension). Written as a measurement CSV and an experiment TOML, both plain files a user can open.

use crate::model::corner::Corner;
use crate::model::vehicle::Vehicle;
use crate::sim::assembly::{SteeringInput, VehicleModel};
use crate::sim::record::Record;
use crate::sim::rigs::suspension_bench;
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use std::path::{Path, PathBuf};

pub struct BenchData<'a> {
    pub hidden: &'a [&'a str],
    pub spring_mismatch: f64,
    pub noise: f64,
    pub drift: f64,
    pub seed: u64,
    pub dt: f64,
    /// Record length (s): the stroke program (≈ 50 s) is repeated or cut to it; None keeps it as it is.
    pub duration: Option<f64>,
    /// Highest frequency of the sweeps (Hz).
    pub sweep_to: f64,
}

impl Default for BenchData<'_> {
    fn default() -> Self {
        Self { hidden: &[], spring_mismatch: 0.03, noise: 0.01, drift: 0.0, seed: 1, dt: 2e-3, duration: None, sweep_to: 8.0 }
    }
}

fn normal(rng: &mut impl Rng) -> f64 {
    let u1: f64 = rng.random::<f64>().max(1e-300);
    let u2: f64 = rng.random();
    (-2.0 * u1.ln()).sqrt() * (2.0 * std::f64::consts::PI * u2).cos()
}

/// The bench stroke program (m): the triangle, then the sweeps from 0.5 Hz to `sweep_to`.
pub fn travel(dt: f64, sweep_to: f64) -> Vec<f64> {
    let mut z = suspension_bench::triangle(0.07, 0.01, 1.0, dt);
    z.extend(suspension_bench::sweeps(&[0.005, 0.02], 0.5, sweep_to, 10.0, dt));
    z
}

impl BenchData<'_> {
    /// Writes `meas.csv` and `exp.toml` (FL corner of `base`) into `dir`; returns the experiment file.
    pub fn write(&self, base: &Vehicle, dir: &Path) -> Result<PathBuf, String> {
        std::fs::create_dir_all(dir).map_err(|e| format!("{}: {e}", dir.display()))?;
        let mut truth = base.clone();
        let k = base.params.axle.front.spring.rate * (1.0 + self.spring_mismatch);
        truth.set(&format!("axle.front.spring.rate={k:?}"))?;
        for s in self.hidden {
            truth.set(s)?;
        }
        let mut z = travel(self.dt, self.sweep_to);
        if let Some(d) = self.duration {
            let n = (d / self.dt).round() as usize + 1;
            z = z.iter().cycle().take(n).copied().collect();
        }
        let model = VehicleModel::new(&truth, SteeringInput::Angle)?;
        let mut f = suspension_bench::run(&model, Corner::FL, &z, self.dt);
        let lo = f.iter().cloned().fold(f64::INFINITY, f64::min);
        let hi = f.iter().cloned().fold(f64::NEG_INFINITY, f64::max);
        let mut rng = ChaCha8Rng::seed_from_u64(self.seed);
        for (i, v) in f.iter_mut().enumerate() {
            let t = i as f64 * self.dt;
            *v += (hi - lo) * (self.noise * normal(&mut rng) + self.drift * (2.0 * std::f64::consts::PI * 0.05 * t).sin());
        }
        let mut rec = Record::new(&["susp.FL.travel", "bench.force"], &["m", "N"]);
        for (i, (zi, fi)) in z.iter().zip(&f).enumerate() {
            rec.push(i as f64 * self.dt, &[*zi, *fi]);
        }
        rec.write_csv(&dir.join("meas.csv")).map_err(|e| e.to_string())?;
        let p = dir.join("exp.toml");
        let text = "# Suspension-bench experiment: FL corner, measured travel drives the model, bench force compared.\n\
                    rig = \"suspension_bench\"\nmeasurements = \"meas.csv\"\ncorner = \"FL\"\ndrive = [\"susp.FL.travel\"]\ncompare = [\"bench.force\"]\n";
        std::fs::write(&p, text).map_err(|e| format!("{}: {e}", p.display()))?;
        Ok(p)
    }
}
