//! Runs a manoeuvre natively; outputs are recorded at the manoeuvre's sample rate. The same `Simulation` runs
//! inside the FMU.
//!
//! The driver is a sampled-data controller: every `driver_sample_time` T (rounded to whole integration steps;
//! default 10 ms, 100 Hz) it reads the vehicle (states; and the body acceleration, evaluated at the sample, for a
//! driver that reads it) and sets its closed-loop commands (`SampledCommand`): torques are held until the next
//! sample; the steering input ramps from the previous sample's value to the new one over the next period (a
//! first-order hold, one period late: a hold would put a staircase of T-long steps on the steering wheel, which
//! the column and rack answer with a ripple at 1/T; the torques act through inertias and keep the hold, which
//! adds no delay to the speed and deceleration loops). Its open-loop signals (steering steps, sines, tables,
//! torque tables) are evaluated at both ends of every integration step and ramped linearly in between
//! (`InputRamp`). So the driver behaves the same at any step that divides its period, and the result converges
//! with the integrator's order instead of the first order a per-step hold gives. A manoeuvre with
//! `inputs_within_step = "hold"` holds them instead, as an FMU holds its inputs over a communication step.

use crate::model::road::{FlatRoad, Road, RoadSpec};
use crate::model::vehicle::Vehicle;
use crate::sim::assembly::{InputRamp, Inputs, SteeringInput, VehicleModel};
use crate::sim::error::SimError;
use crate::sim::maneuver::{Driver, DriverCommand, InputsWithinStep, Maneuver, SteeringMode, VehicleInfo, VehicleView};
use crate::sim::plausibility::Guard;
use crate::sim::record::Record;
use crate::sim::record_sink::RecordSink;
use crate::sim::simulation::Simulation;
use crate::sim::track_watch::TrackWatch;
use std::path::Path;

/// Builds the road a manoeuvre names (flat when it names none).
pub fn build_road(m: &Maneuver, base_dir: &Path) -> Result<Box<dyn Road>, SimError> {
    match &m.road {
        None => Ok(Box::new(FlatRoad)),
        Some(t) => {
            let spec: RoadSpec = toml::Value::Table(t.clone()).try_into().map_err(SimError::RoadSpec)?;
            spec.build(base_dir).map_err(|source| SimError::ManeuverRoad { file: m.source.clone(), source })
        }
    }
}

pub fn vehicle_info(model: &VehicleModel) -> VehicleInfo {
    let p = &model.p;
    VehicleInfo {
        wheelbase: p.body.wheelbase,
        steer_ratio: p.steering.overall_ratio(),
        mass: model.total_mass(),
        wheel_radius: model.tire(crate::model::corner::Corner::FL).unloaded_radius(),
        max_drive_torque: p.driveline.max_drive_torque,
        max_brake_torque: p.driveline.max_brake_torque,
        settled_start: p.solver.static_equilibrium,
    }
}

/// What the driver sees of the vehicle now.
pub fn view(sim: &Simulation) -> VehicleView {
    use crate::sim::assembly::layout::*;
    let x = &sim.x;
    VehicleView {
        t: sim.t,
        x: x[POS],
        y: x[POS + 1],
        yaw: sim.yaw_unwrapped,
        vx: x[VEL],
        vy: x[VEL + 1],
        yaw_rate: x[OMEGA + 2],
        ax: 0.0,
        ay: 0.0,
        sw_angle: x[SW_ANGLE],
    }
}

/// Options of a native run.
pub struct RunOptions {
    /// Record rate (Hz); None: the manoeuvre's own.
    pub sample_rate: Option<f64>,
    pub progress: bool,
}

/// Simulates a manoeuvre and records every output channel.
pub fn run(vehicle: &Vehicle, m: &Maneuver, base_dir: &Path, opt: &RunOptions) -> Result<Record, SimError> {
    run_with_info(vehicle, m, base_dir, opt).map(|r| r.record)
}

/// A native run's record, the vehicle summary the driver and the metrics use, and what the run noticed about
/// the road it drove (`track_watch`).
pub struct RunOutput {
    pub record: Record,
    pub info: VehicleInfo,
    pub notes: Vec<String>,
}

/// As [`run`], with the vehicle summary and the notes.
pub fn run_with_info(vehicle: &Vehicle, m: &Maneuver, base_dir: &Path, opt: &RunOptions) -> Result<RunOutput, SimError> {
    let mut record = Record::default();
    let RunSummary { info, notes, .. } = run_into(vehicle, m, base_dir, opt, &mut record)?;
    Ok(RunOutput { record, info, notes })
}

/// What a run tells besides its samples.
pub struct RunSummary {
    pub info: VehicleInfo,
    pub notes: Vec<String>,
    /// The time between recorded samples (s): a whole number of integration steps.
    pub sample_interval: f64,
    /// The integration step (s) and the driver's sample period (s), a whole number of them.
    pub step: f64,
    pub driver_period: f64,
    pub channels: usize,
}

/// Simulates a manoeuvre, every output channel's samples passed to `sink` as they are produced (a run streamed
/// to disk keeps none in memory). A sink's error stops the run (`SimError::Output`).
pub fn run_into(vehicle: &Vehicle, m: &Maneuver, base_dir: &Path, opt: &RunOptions, sink: &mut dyn RecordSink) -> Result<RunSummary, SimError> {
    let mode = match m.steering_mode {
        SteeringMode::Angle => SteeringInput::Angle,
        SteeringMode::Torque => SteeringInput::Torque,
    };
    let model = VehicleModel::new(vehicle, mode)?;
    let info = vehicle_info(&model);
    let road = build_road(m, base_dir)?;
    let mut driver: Box<dyn Driver> = m.driver(&info, base_dir)?;
    let mut sim = Simulation::new(model, road, m.initial_speed);
    let h = sim.step_size();
    let n_steps = (m.duration / h).round() as usize;
    let rate = opt.sample_rate.unwrap_or_else(|| m.sample_rate());
    let every = ((1.0 / rate) / h).round().max(1.0) as usize;
    let driver_every = driver_steps(m.driver_sample_time, h);

    let ports = sim.record_ports();
    let names: Vec<&str> = ports.iter().map(|p| p.name.as_str()).collect();
    let units: Vec<&str> = ports.iter().map(|p| p.unit.as_str()).collect();
    sink.start(&names, &units).map_err(SimError::Output)?;
    let bar = progress_bar(opt.progress, n_steps as u64, &m.name);
    let mut values = Vec::with_capacity(ports.len());
    let mut closed_loop = SampledCommand { period: driver_every as f64 * h, ..SampledCommand::default() };
    // The inputs at the end of the last step: the start of the next one unless the driver sampled in between.
    let mut carried: Option<Inputs> = None;
    let mut guard = Guard::default();
    let mut tracks = TrackWatch::default();
    for k in 0..=n_steps {
        let sampled = k % driver_every == 0;
        if sampled {
            if driver.reads_acceleration() {
                // The accelerometer at the sample itself, with the inputs in effect there.
                sim.refresh(&inputs(&driver.at(sim.t, &closed_loop.at(sim.t))));
            }
            let mut v = view(&sim);
            let a = sim.latest_body_accel();
            (v.ax, v.ay) = (a.x, a.y);
            closed_loop.sample(driver.command(&v), sim.t, k == 0);
        }
        let start = match carried {
            Some(end) if !sampled => end,
            _ => inputs(&driver.at(sim.t, &closed_loop.at(sim.t))),
        };
        if k == 0 {
            // The run starts in equilibrium with the driver's first inputs (a held speed's drive torque).
            sim.settle(&start);
        }
        let ramp = match m.inputs_within_step {
            InputsWithinStep::Ramp => InputRamp { start, end: inputs(&driver.at(sim.t + h, &closed_loop.at(sim.t + h))) },
            InputsWithinStep::Hold => InputRamp::hold(&start),
        };
        if k % every == 0 || k == n_steps {
            let now = ramp.at(0.0, h);
            sim.refresh(&now);
            guard.check(&mut sim, &now)?;
            tracks.observe(&sim);
            sim.record_values(&now, &mut values);
            sink.push(sim.t, &values).map_err(SimError::Output)?;
        }
        if k == n_steps {
            break;
        }
        sim.step_ramp(&ramp, h);
        // A held step's end is its start, not the input at the next step: carry only a ramp's.
        carried = (m.inputs_within_step == InputsWithinStep::Ramp).then_some(ramp.end);
        guard.after_step(&mut sim)?;
        if k % 1000 == 0 {
            bar.set_position(k as u64);
        }
    }
    bar.finish_and_clear();
    Ok(RunSummary { info, notes: tracks.notes(&sim), sample_interval: every as f64 * h, step: h, driver_period: closed_loop.period, channels: names.len() })
}

/// Integration steps of `h` per driver sample: the sample period rounded to whole steps (at least one).
fn driver_steps(sample_time: f64, h: f64) -> usize {
    (sample_time / h).round().max(1.0) as usize
}

/// The driver's closed-loop commands between its samples: torques held, the steering ramped from the previous
/// sample's value to the latest one over one period.
#[derive(Default)]
struct SampledCommand {
    previous: DriverCommand,
    latest: DriverCommand,
    t_sample: f64,
    period: f64,
}

impl SampledCommand {
    /// A new sample at time `t` (the first one starts without a ramp).
    fn sample(&mut self, command: DriverCommand, t: f64, first: bool) {
        self.previous = if first { command } else { self.latest };
        (self.latest, self.t_sample) = (command, t);
    }

    fn at(&self, t: f64) -> DriverCommand {
        self.previous.steer_towards(&self.latest, ((t - self.t_sample) / self.period).clamp(0.0, 1.0))
    }
}

/// The model inputs of a driver command (the model's own road).
fn inputs(cmd: &DriverCommand) -> Inputs {
    Inputs { steer: cmd.steer, drive_torque: cmd.drive_torque, brake_torque: cmd.brake_torque, ..Inputs::default() }
}

fn progress_bar(show: bool, len: u64, name: &str) -> indicatif::ProgressBar {
    if !show {
        return indicatif::ProgressBar::hidden();
    }
    let bar = indicatif::ProgressBar::new(len);
    bar.set_style(
        indicatif::ProgressStyle::with_template("{msg} [{bar:40}] {percent}% ({eta} left)").unwrap_or_else(|_| indicatif::ProgressStyle::default_bar()),
    );
    bar.set_message(name.to_string());
    bar
}
