//! An independent suspension-bench record generator (included with
//! `#[path = "common/independent_bench.rs"] mod common_independent_bench;`), written from the equations and
//! calling none of the model's code: the corner is fixed at the body and an actuator moves the wheel; the force at the wheel is the coil spring (k·MR²·z on a static load), the damper's F–v curve at MR·ż
//! (linear interpolation of the vehicle file's points), and optionally a hidden effect in formulations of its
//! own: a Dahl friction with a Stribeck peak (the model uses LuGre), a top mount in series with the damper
//! integrated by a bisection at every sub-step (the model solves it its own way), the same mount carrying the spring
//! as well (a MacPherson strut's), a digressive damper with a
//! blow-off knee (the model has no such damper), a polynomial bump stop with its own hysteresis, a damper with a
//! hydraulic rebound stop (position-dependent). The physics runs at
//! a tenth of the sample step.
//! The measurement chain: white noise on the travel sensor (the drive) and on the force sensor, a force channel
//! that lags the travel by a sub-sample delay, a gain error, an offset, and a slow drift of a chosen shape.
#![allow(dead_code)]

use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use std::f64::consts::PI;
use std::path::{Path, PathBuf};

/// The default car's front corner as its vehicle file gives it (vehicles/default.toml).
pub const SPRING_RATE: f64 = 26600.0;
pub const MOTION_RATIO: f64 = 0.95;
pub const DAMPER_V: [f64; 7] = [-1.0, -0.3, -0.1, 0.0, 0.1, 0.3, 1.0];
pub const DAMPER_F: [f64; 7] = [-2100.0, -1050.0, -500.0, 0.0, 220.0, 420.0, 850.0];
/// The FL corner's static sprung load (N): body mass 1350 kg, CG 1.0404 m behind the front axle of a 2.65 m
/// wheelbase, half on each side.
pub const STATIC_LOAD: f64 = 1350.0 * 9.80665 * (1.0 - 1.0404 / 2.65) / 2.0;

/// A hidden physical effect, in the generator's own formulation.
#[derive(Clone, Copy, Debug)]
pub enum Hidden {
    None,
    /// Dahl friction at the strut with a Stribeck peak: dF/dx = σ (1 − F/F_ss(v) sgn v), F_ss = Fc + (Fs − Fc)
    /// exp(−(v/vs)²) (N, N, m/s, N/m at the strut).
    DahlStribeck {
        coulomb: f64,
        stiction: f64,
        stribeck: f64,
        stiffness: f64,
    },
    /// A mount of stiffness k and damping c (N/m, N s/m) between the damper and the body.
    DamperMount {
        stiffness: f64,
        damping: f64,
    },
    /// A mount of stiffness k and damping c (N/m, N s/m) carrying spring and damper together (a MacPherson
    /// strut's top mount): the spring is compressed by MR z less the mount's deflection.
    StrutMount {
        stiffness: f64,
        damping: f64,
    },
    /// The damper's force above `knee` (m/s at the damper, both directions) rises with `slope_ratio` times its
    /// slope below it (blow-off valve).
    Digressive {
        knee: f64,
        slope_ratio: f64,
    },
    /// A damper with a hydraulic rebound stop: below `travel` (m of wheel travel, rebound negative) its force is
    /// `factor` times the curve's, blended over 2 mm (a position-dependent damper; neither the catalogue nor a
    /// velocity curve has one).
    ReboundStop {
        travel: f64,
        factor: f64,
    },
    /// A jounce bumper touching at `clearance` of wheel travel (m): F = (k1 s + k3 s³)(1 + h tanh(ż / 0.02 m/s))
    /// at the wheel, s the compression (N/m, N/m³, −).
    PolynomialBumpStop {
        clearance: f64,
        k1: f64,
        k3: f64,
        hysteresis: f64,
    },
}

/// A slow drift of the force sensor's zero (N), as a shape over the record.
#[derive(Clone, Copy, Debug)]
pub enum Drift {
    None,
    /// `cycles` of a sine of amplitude `amplitude` over the record, starting at phase `phase`.
    Sine {
        amplitude: f64,
        cycles: f64,
        phase: f64,
    },
    /// A random walk whose increments have standard deviation `step` per second^½.
    RandomWalk {
        step: f64,
    },
}

#[derive(Clone, Debug)]
pub struct Bench {
    pub hidden: Hidden,
    /// Relative errors of the truth against the vehicle file (spring rate, damper forces).
    pub spring_mismatch: f64,
    pub damper_mismatch: f64,
    /// Sensor noise: travel (m rms) and force (share of the force range, rms).
    pub travel_noise: f64,
    pub force_noise: f64,
    /// The force channel lags the travel by this (s).
    pub delay: f64,
    /// Force sensor gain error (relative) and offset (N).
    pub gain: f64,
    pub offset: f64,
    pub drift: Drift,
    pub duration: f64,
    pub dt: f64,
    pub seed: u64,
}

impl Default for Bench {
    fn default() -> Self {
        Bench {
            hidden: Hidden::None,
            spring_mismatch: 0.03,
            damper_mismatch: 0.05,
            travel_noise: 0.0,
            force_noise: 0.015,
            delay: 0.0,
            gain: 0.0,
            offset: 0.0,
            drift: Drift::None,
            duration: 60.0,
            dt: 1e-3,
            seed: 1,
        }
    }
}

/// Piecewise-linear interpolation with linear extrapolation (the vehicle file's damper points).
fn interpolate(x: &[f64], y: &[f64], v: f64) -> f64 {
    let n = x.len();
    let i = (1..n - 1).find(|&i| v < x[i]).unwrap_or(n - 1);
    y[i - 1] + (y[i] - y[i - 1]) * (v - x[i - 1]) / (x[i] - x[i - 1])
}

/// The stroke (m) at time t: a slow triangle of ±40 mm at 8 mm/s, then a sine sweep 0.5–12 Hz whose amplitude
/// falls so the peak rate stays near 0.35 m/s, repeated over the record.
pub fn stroke(t: f64) -> f64 {
    let (a, v) = (0.04, 0.008);
    let tri = 4.0 * a / v;
    let sweep: f64 = 20.0;
    let tc = t % (tri + sweep);
    if tc < tri {
        let p = (tc / tri + 0.25).fract();
        a * (1.0 - 4.0 * (p - 0.5).abs())
    } else {
        let s = tc - tri;
        let (f0, f1): (f64, f64) = (0.5, 12.0);
        let k = (f1 / f0).ln() / sweep;
        let f = f0 * (k * s).exp();
        let phase = 2.0 * PI * f0 * ((k * s).exp() - 1.0) / k;
        let amp = (0.35 / (2.0 * PI * f)).min(0.02);
        // fade the sweep in and out over 0.5 s so the stroke stays smooth
        let w = (s / 0.5).min((sweep - s) / 0.5).clamp(0.0, 1.0);
        amp * w * phase.sin()
    }
}

fn normal(rng: &mut impl Rng) -> f64 {
    let u1: f64 = rng.random::<f64>().max(1e-300);
    let u2: f64 = rng.random();
    (-2.0 * u1.ln()).sqrt() * (2.0 * PI * u2).cos()
}

/// A sample of the record: the measured travel and the measured force.
pub struct Recorded {
    pub time: Vec<f64>,
    pub travel: Vec<f64>,
    pub force: Vec<f64>,
    /// The true force at the sensor instants, before the measurement chain.
    pub true_force: Vec<f64>,
}

impl Bench {
    /// The damper's true force at damper velocity `v` (m/s), as the generator's physics uses it.
    pub fn damper(&self, v: f64) -> f64 {
        let f: Vec<f64> = DAMPER_F.iter().map(|f| f * (1.0 + self.damper_mismatch)).collect();
        match self.hidden {
            Hidden::Digressive { knee, slope_ratio } if v.abs() > knee => {
                let at = interpolate(&DAMPER_V, &f, knee * v.signum());
                let slope = (at - interpolate(&DAMPER_V, &f, 0.9 * knee * v.signum())) / (0.1 * knee * v.signum());
                at + slope * slope_ratio * (v - knee * v.signum())
            }
            _ => interpolate(&DAMPER_V, &f, v),
        }
    }

    /// The true force at the wheel on a fine grid (step dt/10) over the record.
    fn physics(&self) -> (f64, Vec<f64>) {
        let h = self.dt / 10.0;
        let n = (self.duration / h).round() as usize + 1;
        let k = SPRING_RATE * (1.0 + self.spring_mismatch);
        let mr = MOTION_RATIO;
        let mut friction = 0.0;
        let mut mount = 0.0;
        let mut out = Vec::with_capacity(n);
        for i in 0..n {
            let t = i as f64 * h;
            let z = stroke(t);
            let zd = (stroke(t + 0.5 * h) - stroke(t - 0.5 * h)) / h;
            let vs = mr * zd;
            let damper = match self.hidden {
                Hidden::DamperMount { stiffness, damping } => {
                    // the rod velocity v with Fd(v) = k x + c (vs − v)
                    let v = root_rising(|v: f64| self.damper(v) - stiffness * mount - damping * (vs - v));
                    mount += h * (vs - v);
                    self.damper(v)
                }
                Hidden::StrutMount { stiffness, damping } => {
                    // spring and damper on the mount: k (MR z − s) + Fd(v) = k_t s + c (vs − v); the damper path's
                    // share is Fd(v) less the spring compression the mount takes (k s)
                    let v = root_rising(|v: f64| self.damper(v) + k * (mr * z - mount) - stiffness * mount - damping * (vs - v));
                    let f = self.damper(v) - k * mount;
                    mount += h * (vs - v);
                    f
                }
                Hidden::ReboundStop { travel, factor } => {
                    let inside = 0.5 * (1.0 - ((z - travel) / 1e-3).tanh());
                    self.damper(vs) * (1.0 + (factor - 1.0) * inside)
                }
                _ => self.damper(vs),
            };
            let mut f = mr * (STATIC_LOAD / mr + k * mr * z) + mr * damper;
            if let Hidden::PolynomialBumpStop { clearance, k1, k3, hysteresis } = self.hidden {
                let s = z - clearance;
                if s > 0.0 {
                    f += (k1 * s + k3 * s * s * s) * (1.0 + hysteresis * (zd / 0.02).tanh());
                }
            }
            if let Hidden::DahlStribeck { coulomb, stiction, stribeck, stiffness } = self.hidden {
                let fss = coulomb + (stiction - coulomb) * (-(vs / stribeck).powi(2)).exp();
                // explicit Dahl step on the strut displacement increment, bounded to the steady state
                let dx = vs * h;
                friction += stiffness * dx * (1.0 - friction / fss * dx.signum());
                friction = friction.clamp(-fss.max(coulomb), fss.max(coulomb));
                f += mr * friction;
            }
            out.push(f);
        }
        (h, out)
    }

    /// The record through the measurement chain.
    pub fn record(&self) -> Recorded {
        let (h, fine) = self.physics();
        let n = (self.duration / self.dt).round() as usize + 1;
        let mut rng = ChaCha8Rng::seed_from_u64(self.seed);
        let time: Vec<f64> = (0..n).map(|k| k as f64 * self.dt).collect();
        let true_at = |t: f64| {
            let x = (t / h).clamp(0.0, (fine.len() - 1) as f64);
            let i = (x.floor() as usize).min(fine.len() - 2);
            fine[i] + (fine[i + 1] - fine[i]) * (x - i as f64)
        };
        let true_force: Vec<f64> = time.iter().map(|&t| true_at(t)).collect();
        let range = true_force.iter().cloned().fold(f64::MIN, f64::max) - true_force.iter().cloned().fold(f64::MAX, f64::min);
        let mut walk = 0.0;
        let mut force = Vec::with_capacity(n);
        let mut travel = Vec::with_capacity(n);
        for &t in &time {
            let drift = match self.drift {
                Drift::None => 0.0,
                Drift::Sine { amplitude, cycles, phase } => amplitude * (2.0 * PI * cycles * t / self.duration + phase).sin(),
                Drift::RandomWalk { step } => {
                    walk += step * self.dt.sqrt() * normal(&mut rng);
                    walk
                }
            };
            let f = (1.0 + self.gain) * true_at(t - self.delay) + self.offset + drift + self.force_noise * range * normal(&mut rng);
            force.push(f);
            travel.push(stroke(t) + self.travel_noise * normal(&mut rng));
        }
        Recorded { time, travel, force, true_force }
    }

    /// Writes `meas.csv` (columns named as a bench's acquisition names them, with units mapped in the experiment)
    /// and `exp.toml` for the FL corner of the default car into `dir`; returns the experiment file and the record.
    pub fn write(&self, dir: &Path) -> (PathBuf, Recorded) {
        let r = self.record();
        std::fs::create_dir_all(dir).unwrap();
        let mut csv = String::from("time,stroke_mm,load_N\n");
        for k in 0..r.time.len() {
            csv.push_str(&format!("{:.6},{:.6},{:.4}\n", r.time[k], r.travel[k] * 1e3, r.force[k]));
        }
        std::fs::write(dir.join("meas.csv"), csv).unwrap();
        let exp = "rig = \"suspension_bench\"\nmeasurements = \"meas.csv\"\ncorner = \"FL\"\ndrive = [\"susp.FL.travel\"]\ncompare = [\"bench.force\"]\n\
                   [channels.\"susp.FL.travel\"]\ncolumn = \"stroke_mm\"\nunit = \"mm\"\n[channels.\"bench.force\"]\ncolumn = \"load_N\"\nunit = \"N\"\n";
        let p = dir.join("exp.toml");
        std::fs::write(&p, exp).unwrap();
        (p, r)
    }

    /// The NRMSE floor of the record: the force noise over the force range.
    pub fn floor(&self) -> f64 {
        self.force_noise
    }
}

/// The root in (−10, 10) of a function that rises with its argument, by bisection.
fn root_rising(g: impl Fn(f64) -> f64) -> f64 {
    let (mut lo, mut hi) = (-10.0, 10.0);
    for _ in 0..80 {
        let mid = 0.5 * (lo + hi);
        if g(mid) > 0.0 {
            hi = mid;
        } else {
            lo = mid;
        }
    }
    0.5 * (lo + hi)
}
