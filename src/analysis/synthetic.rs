//! Measurements with hidden effects, generated from the model with a seed (for the demo and the tests), for
//! every rig and for vehicle manoeuvres: the "truth" is the base vehicle with two base parameters a few per
//! cent off (the ones the identification re-tunes first) and the `hidden` settings (effects switched on); each
//! compared channel gets white noise of `noise` × its range and a slow sensor drift of amplitude `drift` × its
//! range ([`add_noise_and_drift`]: a sine of half to one cycle over the record, seeded frequency and phase — an
//! offset wandering with temperature, unrelated to the vehicle). Written as a measurement CSV and an experiment TOML, both
//! plain files a user can open.
//!
//! Suspension bench ([`BenchData`]): spring rate and damper forces off, a slow triangle to 70 mm (beyond the
//! 60 mm jounce clearance) plus sine sweeps at 5 and 20 mm (0.5 Hz to `sweep_to`, 8 Hz by default).

use crate::analysis::error::AnalysisError;
use crate::analysis::metrics::range;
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
    /// Relative error of every force of the damper table.
    pub damper_mismatch: f64,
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
        Self { hidden: &[], spring_mismatch: 0.03, damper_mismatch: 0.05, noise: 0.01, drift: DRIFT, seed: 1, dt: 2e-3, duration: None, sweep_to: 8.0 }
    }
}

/// The truth of a generated record: `base` with the `mismatch` values set, then the `hidden` settings.
fn truth(base: &Vehicle, mismatch: &[(&str, f64)], hidden: &[&str]) -> Result<Vehicle, AnalysisError> {
    let mut v = base.clone();
    for (k, x) in mismatch {
        v.set_value(k, *x)?;
    }
    v.set_all(hidden)?;
    Ok(v)
}

/// Default sensor drift of the generated records, as a share of each channel's range.
pub const DRIFT: f64 = 0.005;

/// White noise of `noise` × the channel's range and a slow drift of `drift` × the range, added in place: a sine
/// of seeded frequency, half to one cycle over the record, and seeded phase, drift·range·sin(2π f k/n + φ)
/// (a sensor's thermal wander: one or two turning points per record; its mean square is drift²/2 within a third).
pub fn add_noise_and_drift(c: &mut [f64], noise: f64, drift: f64, rng: &mut impl Rng) {
    let r = range(c);
    let n = c.len().max(1) as f64;
    let cycles = 0.5 + 0.5 * rng.random::<f64>();
    let phase = 2.0 * std::f64::consts::PI * rng.random::<f64>();
    for (k, v) in c.iter_mut().enumerate() {
        *v += r * (noise * normal(rng) + drift * (2.0 * std::f64::consts::PI * cycles * k as f64 / n + phase).sin());
    }
}

/// Writes the record as `dir/meas.csv` and the experiment `text` as `dir/exp.toml`; returns the latter.
/// They are written at once, since they are read back as inputs (`crate::output::write_now`).
fn write_files(dir: &Path, rec: &Record, text: &str) -> Result<PathBuf, AnalysisError> {
    crate::output::create_dir_all(dir).map_err(|e| format!("{}: {e}", dir.display()))?;
    let m = dir.join("meas.csv");
    crate::output::write_now(&m, |f| rec.write_csv_into(f)).map_err(|e| format!("{}: {e}", m.display()))?;
    let p = dir.join("exp.toml");
    crate::output::write_now(&p, |f| std::io::Write::write_all(f, text.as_bytes())).map_err(|e| format!("{}: {e}", p.display()))?;
    Ok(p)
}

/// A standard normal draw (Box–Muller).
pub fn normal(rng: &mut impl Rng) -> f64 {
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
    pub fn write(&self, base: &Vehicle, dir: &Path) -> Result<PathBuf, AnalysisError> {
        let front = &base.params.axle.front;
        let mut mismatch = vec![("axle.front.spring.rate".to_string(), front.spring.rate * (1.0 + self.spring_mismatch))];
        mismatch.extend(front.damper.force.iter().enumerate().map(|(j, f)| (format!("axle.front.damper.force[{}]", j + 1), f * (1.0 + self.damper_mismatch))));
        let mismatch: Vec<(&str, f64)> = mismatch.iter().map(|(k, v)| (k.as_str(), *v)).collect();
        let truth = truth(base, &mismatch, self.hidden)?;
        let mut z = travel(self.dt, self.sweep_to);
        if let Some(d) = self.duration {
            let n = (d / self.dt).round() as usize + 1;
            z = z.iter().cycle().take(n).copied().collect();
        }
        let model = VehicleModel::new(&truth, SteeringInput::Angle)?;
        let mut f = suspension_bench::run(&model, Corner::FL, &z, self.dt);
        add_noise_and_drift(&mut f, self.noise, self.drift, &mut ChaCha8Rng::seed_from_u64(self.seed));
        let mut rec = Record::new(&["susp.FL.travel", "bench.force"], &["m", "N"]);
        for (i, (zi, fi)) in z.iter().zip(&f).enumerate() {
            rec.push(i as f64 * self.dt, &[*zi, *fi]);
        }
        let text = "# Suspension-bench experiment: FL corner, measured travel drives the model, bench force compared.\n\
                    rig = \"suspension_bench\"\nmeasurements = \"meas.csv\"\ncorner = \"FL\"\ndrive = [\"susp.FL.travel\"]\ncompare = [\"bench.force\"]\n";
        write_files(dir, &rec, text)
    }
}

/// K&C rig measurements of the FL corner with a hidden effect: the "truth" is `base` with its toe and camber
/// gradients off by `toe_gradient_mismatch` and `camber_gradient_mismatch` (relative) and the `hidden` settings,
/// driven by bounce strokes with minor loops (±45 mm at 0.1 Hz plus ±15 mm at 0.37 Hz, 40 s at 200 Hz), noise
/// and drift on toe, camber, wheel-centre lateral and longitudinal position. Written as `meas.csv` and `exp.toml`.
pub struct KcData<'a> {
    pub hidden: &'a [&'a str],
    pub toe_gradient_mismatch: f64,
    pub camber_gradient_mismatch: f64,
    pub noise: f64,
    pub drift: f64,
    pub seed: u64,
}

impl Default for KcData<'_> {
    fn default() -> Self {
        Self { hidden: &[], toe_gradient_mismatch: 0.05, camber_gradient_mismatch: -0.04, noise: 0.01, drift: DRIFT, seed: 1 }
    }
}

impl KcData<'_> {
    /// Writes `meas.csv` and `exp.toml` into `dir`; returns the experiment file.
    pub fn write(&self, base: &Vehicle, dir: &Path) -> Result<PathBuf, AnalysisError> {
        use crate::sim::rigs::kc_rig::{self, KcInput};
        let k = &base.params.axle.front.kinematics;
        let mismatch = [
            ("axle.front.kinematics.toe_gradient", k.toe_gradient * (1.0 + self.toe_gradient_mismatch)),
            ("axle.front.kinematics.camber_gradient", k.camber_gradient * (1.0 + self.camber_gradient_mismatch)),
        ];
        let truth = truth(base, &mismatch, self.hidden)?;
        let dt = 0.005;
        let tau = 2.0 * std::f64::consts::PI;
        let inputs: Vec<KcInput> = (0..8000)
            .map(|k| {
                let t = k as f64 * dt;
                KcInput { travel: 0.045 * (tau * 0.1 * t).sin() + 0.015 * (tau * 0.37 * t).sin(), ..Default::default() }
            })
            .collect();
        let out = kc_rig::run(&truth.params, Corner::FL, &inputs);
        let mut rng = ChaCha8Rng::seed_from_u64(self.seed);
        let mut cols: Vec<Vec<f64>> = (0..4).map(|c| out.iter().map(|o| [o.toe, o.camber, o.lateral, o.longitudinal][c]).collect()).collect();
        for c in &mut cols {
            add_noise_and_drift(c, self.noise, self.drift, &mut rng);
        }
        let names = ["susp.FL.travel", "wheel.FL.toe", "wheel.FL.camber", "wheel.FL.lateral", "wheel.FL.longitudinal"];
        let mut rec = Record::new(&names, &["m", "rad", "rad", "m", "m"]);
        for (k, i) in inputs.iter().enumerate() {
            rec.push(k as f64 * dt, &[i.travel, cols[0][k], cols[1][k], cols[2][k], cols[3][k]]);
        }
        let text = "# K&C rig experiment: FL corner, measured travel drives the rig, toe, camber and wheel-centre position compared.\n\
                    rig = \"kc_rig\"\nmeasurements = \"meas.csv\"\ncorner = \"FL\"\ndrive = [\"susp.FL.travel\"]\n\
                    compare = [\"wheel.FL.toe\", \"wheel.FL.camber\", \"wheel.FL.lateral\", \"wheel.FL.longitudinal\"]\n";
        write_files(dir, &rec, text)
    }
}

/// Tyre-rig measurements of the FL tyre with a hidden effect: the truth is `base` with its vertical stiffness and
/// damping scales off by `stiffness_mismatch` and `damping_mismatch` (relative) and the `hidden` settings; the pad
/// is pressed to the nominal load in 1 s, held 0.5 s, then swept ±`sweep_amplitude` from `sweep_from` to
/// `sweep_to` in 8 s (2 to 80 Hz by default: through the ring's vertical mode), 1 kHz, noise and drift on the
/// wheel-centre Fz. Written as `meas.csv`, `exp.toml`.
pub struct TireData<'a> {
    pub hidden: &'a [&'a str],
    pub damping_mismatch: f64,
    pub stiffness_mismatch: f64,
    pub sweep_amplitude: f64,
    /// Start and end frequency of the sweep (Hz).
    pub sweep_from: f64,
    pub sweep_to: f64,
    pub noise: f64,
    pub drift: f64,
    pub seed: u64,
}

impl Default for TireData<'_> {
    fn default() -> Self {
        Self {
            hidden: &[],
            damping_mismatch: 0.2,
            stiffness_mismatch: 0.04,
            sweep_amplitude: 0.001,
            sweep_from: 2.0,
            sweep_to: 80.0,
            noise: 0.01,
            drift: DRIFT,
            seed: 1,
        }
    }
}

/// The model of a generated tyre record's truth: `base` with its vertical damping and stiffness scales off by
/// `damping` and `stiffness` (relative) and the `hidden` settings.
fn tire_truth(base: &Vehicle, damping: f64, stiffness: f64, hidden: &[&str]) -> Result<VehicleModel, AnalysisError> {
    let t = &base.params.tire;
    let mismatch = [
        ("tire.vertical_damping_scale", t.vertical_damping_scale * (1.0 + damping)),
        ("tire.vertical_stiffness_scale", t.vertical_stiffness_scale * (1.0 + stiffness)),
    ];
    Ok(VehicleModel::new(&truth(base, &mismatch, hidden)?, SteeringInput::Angle)?)
}

impl TireData<'_> {
    /// Writes `meas.csv` and `exp.toml` into `dir`; returns the experiment file.
    pub fn write(&self, base: &Vehicle, dir: &Path) -> Result<PathBuf, AnalysisError> {
        use crate::sim::rigs::tire_rig::{Pad, TireRig};
        let model = tire_truth(base, self.damping_mismatch, self.stiffness_mismatch, self.hidden)?;
        let rig = TireRig::new(&model, Corner::FL);
        let dt = 1e-3;
        let z0 = rig.nominal_load() / rig.vertical_stiffness();
        let (f0, f1, sweep) = (self.sweep_from, self.sweep_to, 8.0);
        let pads: Vec<Pad> = (0..9500)
            .map(|k| {
                let t = k as f64 * dt;
                let z = if t < 1.0 {
                    z0 * t
                } else if t < 1.5 {
                    z0
                } else {
                    let s = t - 1.5;
                    z0 + self.sweep_amplitude * (2.0 * std::f64::consts::PI * (f0 * s + 0.5 * (f1 - f0) / sweep * s * s)).sin()
                };
                Pad { z, ..Default::default() }
            })
            .collect();
        let mut fz: Vec<f64> = rig.run(&pads, dt).iter().map(|s| s.wheel[2]).collect();
        add_noise_and_drift(&mut fz, self.noise, self.drift, &mut ChaCha8Rng::seed_from_u64(self.seed));
        let mut rec = Record::new(&["pad.z", "wheel.FL.Fz"], &["m", "N"]);
        for (k, (p, f)) in pads.iter().zip(&fz).enumerate() {
            rec.push(k as f64 * dt, &[p.z, *f]);
        }
        let text = "# Tyre-rig experiment: FL tyre on the held rim, measured pad displacement drives the rig, Fz compared.\n\
                    rig = \"tire_rig\"\nmeasurements = \"meas.csv\"\ncorner = \"FL\"\ndrive = [\"pad.z\"]\ncompare = [\"wheel.FL.Fz\"]\n";
        write_files(dir, &rec, text)
    }
}

/// Flat-track measurements of the FL tyre with a hidden effect: the truth is `base` with the `hidden` settings
/// (and the vertical stiffness and damping off, as [`TireData`]), rolling at `belt_speed` (m/s) through
/// the rig's `cornering` program (slip-angle steps at 0.5, 1 and 1.5 FNOMIN), 1 kHz, white noise of `noise` ×
/// the range (and drift) on the wheel-centre Fy, Fz and Mz, those channels sampled `lag_samples` steps after
/// the drives (an acquisition skew: a whole-sample shift, not the diagnosis's interpolation). Written as
/// `meas.csv`, `exp.toml`.
pub struct FlatTrackData<'a> {
    pub hidden: &'a [&'a str],
    pub lag_samples: usize,
    pub damping_mismatch: f64,
    pub stiffness_mismatch: f64,
    pub belt_speed: f64,
    pub noise: f64,
    pub drift: f64,
    pub seed: u64,
}

impl Default for FlatTrackData<'_> {
    fn default() -> Self {
        Self { hidden: &[], lag_samples: 0, damping_mismatch: 0.2, stiffness_mismatch: 0.04, belt_speed: 3.0, noise: 0.01, drift: DRIFT, seed: 1 }
    }
}

impl FlatTrackData<'_> {
    /// Writes `meas.csv` and `exp.toml` into `dir`; returns the experiment file.
    pub fn write(&self, base: &Vehicle, dir: &Path) -> Result<PathBuf, AnalysisError> {
        use crate::sim::rigs::tire_rig::TireRig;
        let model = tire_truth(base, self.damping_mismatch, self.stiffness_mismatch, self.hidden)?;
        let rig = TireRig::new(&model, Corner::FL).rolling(self.belt_speed);
        let dt = 1e-3;
        let pads = rig.program("cornering", dt)?;
        let out = rig.run(&pads, dt);
        let mut rng = ChaCha8Rng::seed_from_u64(self.seed);
        let lag = self.lag_samples;
        let mut cols: [Vec<f64>; 3] = [1, 2, 5].map(|q| (0..out.len()).map(|k| out[k.saturating_sub(lag)].wheel[q]).collect());
        for c in &mut cols {
            add_noise_and_drift(c, self.noise, self.drift, &mut rng);
        }
        let mut rec = Record::new(&["pad.z", "pad.yaw", "wheel.FL.Fy", "wheel.FL.Fz", "wheel.FL.Mz"], &["m", "rad", "N", "N", "N.m"]);
        for (k, p) in pads.iter().enumerate() {
            rec.push(k as f64 * dt, &[p.z, p.yaw, cols[0][k], cols[1][k], cols[2][k]]);
        }
        let text = format!(
            "# Flat-track experiment: FL tyre rolling on the belt, measured load and slip angle drive the rig, Fy, Fz and Mz compared.\n\
             rig = \"tire_rig\"\nmeasurements = \"meas.csv\"\ncorner = \"FL\"\nspeed = {}\n\
             drive = [\"pad.z\", \"pad.yaw\"]\ncompare = [\"wheel.FL.Fy\", \"wheel.FL.Fz\", \"wheel.FL.Mz\"]\n",
            self.belt_speed
        );
        write_files(dir, &rec, &text)
    }
}

/// A vehicle test with wheel-force transducers, generated: the truth is `base` with its yaw inertia 5 % higher,
/// its steer gain 3 % lower and the `hidden` settings, driven through the built-in `maneuver`; the record holds
/// the driver's steering-wheel angle and drive/brake torques (the drive channels) and `COMPARED` with white
/// noise of `noise` × each channel's range and a drift of `drift` × it, recorded at 200 Hz (every second 2.5 ms
/// step). Written as `meas.csv` and `exp.toml`.
pub struct VehicleData<'a> {
    pub maneuver: &'a str,
    pub hidden: &'a [&'a str],
    pub noise: f64,
    pub drift: f64,
    pub seed: u64,
}

impl VehicleData<'_> {
    /// Channels compared: yaw rate, lateral acceleration, steering-wheel torque, front lateral and vertical loads.
    pub const COMPARED: [&'static str; 7] = ["body.yaw_rate", "body.ay", "steer.sw_torque", "wheel.FL.Fy", "wheel.FR.Fy", "wheel.FL.Fz", "wheel.FR.Fz"];
    pub const DRIVE: [&'static str; 3] = ["driver.sw_angle", "driver.drive_torque", "driver.brake_torque"];

    /// Writes `meas.csv` and `exp.toml` into `dir`; returns the experiment file.
    pub fn write(&self, base: &Vehicle, dir: &Path) -> Result<PathBuf, AnalysisError> {
        use crate::sim::maneuver;
        use crate::sim::run::{run, RunOptions};
        let p = &base.params;
        let truth = truth(base, &[("body.izz", p.body.izz * 1.05), ("steering.steer_gain", p.steering.steer_gain * 0.97)], self.hidden)?;
        let (m, mdir) = maneuver::load(self.maneuver).map_err(|e| e.to_string())?;
        let rec = run(&truth, &m, &mdir, &RunOptions { sample_rate: Some(200.0), progress: false })?;
        let mut rng = ChaCha8Rng::seed_from_u64(self.seed);
        let names: Vec<&str> = Self::DRIVE.iter().chain(Self::COMPARED.iter()).copied().collect();
        let mut cols = Vec::new();
        for n in &names {
            let mut c = rec.channel(n).ok_or_else(|| format!("the run has no channel {n}"))?;
            if Self::COMPARED.contains(n) {
                add_noise_and_drift(&mut c, self.noise, self.drift, &mut rng);
            }
            cols.push(c);
        }
        let mut meas = Record::new(&names, &vec![""; names.len()]);
        for (k, t) in rec.time.iter().enumerate() {
            meas.push(*t, &cols.iter().map(|c| c[k]).collect::<Vec<_>>());
        }
        let list = |v: &[&str]| v.iter().map(|s| format!("{s:?}")).collect::<Vec<_>>().join(", ");
        let text = format!(
            "# Vehicle test: the driver's inputs drive the model, yaw rate, a_y, steering torque and front wheel loads compared.\n\
             rig = \"vehicle\"\nmaneuver = \"{}\"\nmeasurements = \"meas.csv\"\ndrive = [{}]\ncompare = [{}]\n",
            self.maneuver,
            list(&Self::DRIVE),
            list(&Self::COMPARED)
        );
        write_files(dir, &meas, &text)
    }
}

/// Steering-rig measurements with a hidden effect: the truth is `base` with its torsion-bar rate and rack
/// damping off by `torsion_bar_mismatch` and `rack_damping_mismatch` (relative) and the `hidden` settings; the
/// steering wheel sweeps ±0.5 rad at 0.25 rad/s (one cycle), then weaves ±0.15 rad from 0.2 to 2 Hz in 20 s,
/// against the rig's 30 kN/m rack spring at 10 m/s; 500 Hz, noise and drift on the steering-wheel torque, the
/// rack travel and the tie-rod force.
pub struct SteeringData<'a> {
    pub hidden: &'a [&'a str],
    pub torsion_bar_mismatch: f64,
    pub rack_damping_mismatch: f64,
    pub noise: f64,
    pub drift: f64,
    pub seed: u64,
}

impl Default for SteeringData<'_> {
    fn default() -> Self {
        Self { hidden: &[], torsion_bar_mismatch: 0.05, rack_damping_mismatch: 0.1, noise: 0.01, drift: DRIFT, seed: 1 }
    }
}

impl SteeringData<'_> {
    /// Writes `meas.csv` and `exp.toml` into `dir`; returns the experiment file.
    pub fn write(&self, base: &Vehicle, dir: &Path) -> Result<PathBuf, AnalysisError> {
        use crate::sim::rigs::steering_rig;
        let s = &base.params.steering;
        let mismatch = [
            ("steering.torsion_bar_rate", s.torsion_bar_rate * (1.0 + self.torsion_bar_mismatch)),
            ("steering.rack_damping", s.rack_damping * (1.0 + self.rack_damping_mismatch)),
        ];
        let truth = truth(base, &mismatch, self.hidden)?;
        let dt = 2e-3;
        let mut sw = suspension_bench::triangle(0.5, 0.25, 1.0, dt);
        let (f0, f1, d) = (0.2, 2.0, 20.0);
        sw.extend((0..(d / dt) as usize).map(|k| {
            let t = k as f64 * dt;
            0.15 * (2.0 * std::f64::consts::PI * (f0 * t + 0.5 * (f1 - f0) / d * t * t)).sin()
        }));
        let out = steering_rig::run(&truth, &sw, &[], 30000.0, 10.0, dt)?;
        let mut rng = ChaCha8Rng::seed_from_u64(self.seed);
        let mut cols = [out.sw_torque, out.rack, out.tie_rod_force];
        for c in &mut cols {
            add_noise_and_drift(c, self.noise, self.drift, &mut rng);
        }
        let mut rec = Record::new(&["steer.sw_angle", "steer.sw_torque", "steer.rack", "steer.tie_rod_force"], &["rad", "N.m", "m", "N"]);
        for (k, a) in sw.iter().enumerate() {
            rec.push(k as f64 * dt, &[*a, cols[0][k], cols[1][k], cols[2][k]]);
        }
        let text = "# Steering-rig experiment: the measured steering-wheel angle drives the rig, torque, rack travel and tie-rod force compared.\n\
                    rig = \"steering_rig\"\nmeasurements = \"meas.csv\"\nrack_stiffness = 30000.0\nspeed = 10.0\n\
                    drive = [\"steer.sw_angle\"]\ncompare = [\"steer.sw_torque\", \"steer.rack\", \"steer.tie_rod_force\"]\n";
        write_files(dir, &rec, text)
    }
}
