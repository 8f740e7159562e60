//! Manoeuvres (TOML files a user can copy and change) and the drivers that execute them.
//!
//! The integrator calls [`Driver::command`] every control step (e.g. 1 ms) with a [`VehicleView`]; the driver
//! returns steering-wheel angle (or torque), drive and brake torque. A [`Maneuver`] (schema in `spec.rs`, built-ins
//! in `maneuvers/*.toml`, listed by [`builtin`], loaded by name or path with [`load`]) builds its driver with
//! [`Maneuver::driver`]. Standards: ISO 7401 (step clause 10, pulse clause 13), ISO 4138 (constant radius),
//! ISO 3888-1 (double lane change), GB/T 6323 (slalom), GB/T 5902 (ride bump), ISO 8608 (random road); see the
//! built-in files for the numbers chosen. Units SI, axes ISO 8855 (x forward, y left, z up, + steer = left turn).
//! The driver does not see the road: the `[road]` table is only carried for the road module.
use std::path::Path as FsPath;

mod builtin;
mod error;
mod follower;
mod path;
mod signal;
mod spec;
mod speed;

pub use builtin::{builtin, builtin_assets, load, read_input, BUILTIN_DIR};
pub use error::ManeuverError;
pub use follower::PathFollower;
pub use path::{PathLine, Projection};
pub use signal::{Signal, Table1};
pub use spec::*;
pub use speed::{SpeedController, SpeedMode};

/// What the driver sees of the vehicle.
/// x, y world position of the CG (m); yaw (rad, unwrapped); vx, vy body-frame CG velocity (m/s); ax, ay body-frame
/// CG acceleration (m/s^2); sw_angle current steering-wheel angle (rad, + = left turn).
#[derive(Clone, Copy, Debug, Default)]
pub struct VehicleView {
    pub t: f64,
    pub x: f64,
    pub y: f64,
    pub yaw: f64,
    pub vx: f64,
    pub vy: f64,
    pub yaw_rate: f64,
    pub ax: f64,
    pub ay: f64,
    pub sw_angle: f64,
}

/// steer: steering-wheel angle (rad) or, in torque mode, steering-wheel torque (Nm); drive_torque total at the
/// driven wheels (Nm, >= 0); brake_torque total at the wheels (Nm, >= 0).
#[derive(Clone, Copy, Debug, Default)]
pub struct DriverCommand {
    pub steer: f64,
    pub drive_torque: f64,
    pub brake_torque: f64,
}

impl DriverCommand {
    /// Command `to` with the steering input a fraction `c` (0…1) of the way from `self.steer` to it.
    pub fn steer_towards(&self, to: &DriverCommand, c: f64) -> DriverCommand {
        DriverCommand { steer: self.steer + c * (to.steer - self.steer), ..*to }
    }
}

/// Vehicle data a driver needs: wheelbase (m), overall steering ratio (SW angle / road-wheel angle, -), mass (kg),
/// wheel (rolling) radius (m), maximum total drive and brake torque at the wheels (Nm).
#[derive(Clone, Copy, Debug)]
pub struct VehicleInfo {
    pub wheelbase: f64,
    pub steer_ratio: f64,
    pub mass: f64,
    pub wheel_radius: f64,
    pub max_drive_torque: f64,
    pub max_brake_torque: f64,
    /// The run starts in static equilibrium (`solver.static_equilibrium`), so the car's first acceleration is its
    /// coast-down; from the design state it is the settling's.
    pub settled_start: bool,
}

/// A driver: a sampled-data controller plus open-loop signals.
pub trait Driver: Send {
    /// The command at a driver sample (time `v.t`): the closed-loop parts are computed here; the run holds
    /// (torques) or ramps (steering) them until the next sample (`sim::run`).
    fn command(&mut self, v: &VehicleView) -> DriverCommand;
    /// The command at time `t`: open-loop parts (signals and time tables) evaluated at `t` itself, closed-loop
    /// parts as `held` gives them (the run's hold of the samples at `t`).
    fn at(&self, t: f64, held: &DriverCommand) -> DriverCommand;
    /// Whether `command` reads the body acceleration (`VehicleView::ax`, `ay`): the run then evaluates the
    /// model at each sample for it.
    fn reads_acceleration(&self) -> bool {
        false
    }
}

enum Steer {
    Signal(Signal),
    Path(Box<PathFollower>),
}

/// The driver of a manoeuvre: a steering part and a speed part.
pub struct ManeuverDriver {
    steer: Steer,
    speed: SpeedController,
}

impl Driver for ManeuverDriver {
    fn command(&mut self, v: &VehicleView) -> DriverCommand {
        let steer = match &mut self.steer {
            Steer::Signal(s) => s.eval(v.t),
            Steer::Path(p) => p.command(v),
        };
        let (drive_torque, brake_torque) = self.speed.command(v);
        DriverCommand { steer, drive_torque, brake_torque }
    }

    fn reads_acceleration(&self) -> bool {
        self.speed.reads_acceleration()
    }

    fn at(&self, t: f64, held: &DriverCommand) -> DriverCommand {
        let steer = match &self.steer {
            Steer::Signal(s) => s.eval(t),
            Steer::Path(_) => held.steer,
        };
        let (drive_torque, brake_torque) = self.speed.open_loop(t).unwrap_or((held.drive_torque, held.brake_torque));
        DriverCommand { steer, drive_torque, brake_torque }
    }
}

impl Maneuver {
    /// Build the driver. Files named in the manoeuvre are read relative to `base_dir` (the manoeuvre file's
    /// directory, or [`BUILTIN_DIR`] for a built-in: then embedded assets are used).
    pub fn driver(&self, info: &VehicleInfo, base_dir: &FsPath) -> Result<Box<dyn Driver>, ManeuverError> {
        Ok(Box::new(self.maneuver_driver(info, base_dir)?))
    }

    /// Same as [`Maneuver::driver`], concrete type.
    pub fn maneuver_driver(&self, info: &VehicleInfo, base_dir: &FsPath) -> Result<ManeuverDriver, ManeuverError> {
        let torque_mode = self.steering_mode == SteeringMode::Torque;
        let steer = match &self.steering {
            SteeringSpec::None => Steer::Signal(Signal::Zero),
            SteeringSpec::Step { angle, t_start, rise_time } => Steer::Signal(Signal::Step { value: *angle, t_start: *t_start, rise_time: *rise_time }),
            SteeringSpec::Pulse { amplitude, t_start, width } => Steer::Signal(Signal::Pulse { amplitude: *amplitude, t_start: *t_start, width: *width }),
            SteeringSpec::Sine { amplitude, frequency, t_start, cycles } => Steer::Signal(Signal::Sine {
                amplitude: *amplitude,
                frequency: *frequency,
                t_start: *t_start,
                t_end: cycles.map_or(f64::INFINITY, |c| t_start + c / frequency),
            }),
            SteeringSpec::Table(t) => Steer::Signal(Signal::Table(match &t.file {
                Some(f) => Table1::from_csv(base_dir, f, &[(&t.column, true)])?.remove(0).expect("required"),
                None => Table1::new(t.time.clone().unwrap_or_default(), t.value.clone().unwrap_or_default()),
            })),
            SteeringSpec::Path(p) => {
                let geometry = self.path_geometry(p, base_dir)?;
                Steer::Path(Box::new(PathFollower::new(geometry, p, info, torque_mode)))
            }
        };
        let speed = match &self.speed {
            SpeedSpec::Hold { kp, ki } => SpeedController::hold(self.initial_speed, *kp, *ki, info),
            SpeedSpec::Ramp { from, to, rate, over, t_start, kp, ki } => {
                let from = from.unwrap_or(self.initial_speed);
                let rate = rate.unwrap_or_else(|| (to - from).abs() / over.unwrap_or(1.0)).max(1e-12);
                SpeedController::new(SpeedMode::Ramp { from, to: *to, rate, t_start: *t_start }, *kp, *ki, info)
            }
            SpeedSpec::Brake { t_start, decel, torque, ramp_time, hold, kp, ki } => SpeedController::new(
                SpeedMode::Brake { t_start: *t_start, decel: *decel, torque: *torque, ramp_time: *ramp_time, hold: *hold, v_hold: self.initial_speed },
                *kp,
                *ki,
                info,
            ),
            SpeedSpec::Open(t) => {
                let (drive, brake) = match &t.file {
                    Some(f) => {
                        let mut v = Table1::from_csv(base_dir, f, &[(&t.drive_column, true), (&t.brake_column, false)])?;
                        let brake = v.pop().expect("two columns asked");
                        (v.pop().expect("two columns asked").expect("required"), brake)
                    }
                    None => {
                        let time = t.time.clone().unwrap_or_default();
                        let brake = t.brake_torque.clone().map(|b| Table1::new(time.clone(), b));
                        (Table1::new(time, t.drive_torque.clone().unwrap_or_default()), brake)
                    }
                };
                SpeedController::new(SpeedMode::Open { drive, brake }, 0.0, 0.0, info)
            }
            SpeedSpec::Follow { time, speed, kp, ki } => {
                SpeedController::new(SpeedMode::Follow { speed: Table1::new(time.clone(), speed.clone()) }, *kp, *ki, info)
            }
            SpeedSpec::Coast => SpeedController::new(SpeedMode::Coast, 0.0, 0.0, info),
        };
        Ok(ManeuverDriver { steer, speed })
    }

    /// The path of a `path` steering block, before anchoring to the vehicle's start pose.
    pub fn path_geometry(&self, p: &PathSpec, base_dir: &FsPath) -> Result<PathLine, ManeuverError> {
        if let Some(c) = &p.circle {
            return Ok(PathLine::circle(c.radius, c.direction == Turn::Left));
        }
        if let Some(l) = &p.lane_change {
            return Ok(PathLine::lane_change(l));
        }
        if let Some(s) = &p.slalom {
            return Ok(PathLine::slalom(s));
        }
        if p.straight {
            return Ok(PathLine::straight());
        }
        let file = p.file.as_deref().unwrap_or_default();
        let (text, shown) = read_input(base_dir, file)?;
        let pts = PathLine::parse(&text).map_err(|msg| ManeuverError::Parse { file: shown.clone(), msg })?;
        PathLine::from_polyline(&pts).map_err(|problem| ManeuverError::Path { file: shown, problem })
    }

    /// Record rate (Hz) from `[output]`.
    pub fn sample_rate(&self) -> f64 {
        self.output.sample_rate
    }

    /// The metrics request with defaults taken from the manoeuvre (braking start time from `[speed]`).
    pub fn metrics_spec(&self) -> crate::sim::metrics::MetricsSpec {
        use crate::sim::metrics::MetricsSpec;
        let mut m = self.metrics.clone();
        if let (MetricsSpec::Braking { t_start, .. }, SpeedSpec::Brake { t_start: tb, .. }) = (&mut m, &self.speed) {
            if t_start.is_none() {
                *t_start = Some(*tb);
            }
        }
        m
    }
}
