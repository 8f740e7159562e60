//! Longitudinal driver: speed hold and ramp (PI with feed-forward), a followed speed history (a measured one,
//! PI with its slope as feed-forward), straight-line braking, open-loop torque tables, coasting. Output is (drive torque, brake torque), totals at the wheels (Nm, both >= 0, clamped to the vehicle's
//! maxima); torque = m r a_cmd with m the vehicle mass and r the wheel radius.
//!
//! Speed control: a_cmd = a_ff + kp (v_t - vx) + ki integral(v_t - vx) dt (kp 1/s, ki 1/s^2; defaults 2 and 1 give
//! a critically damped loop with a 1 rad/s natural frequency on a point mass); the integral stops while the torque
//! saturates or the error exceeds 1 m/s (anti-windup) and takes up driving resistances; it starts at the
//! deceleration the car shows at the start when that is its coast-down (a start in static equilibrium), so a held
//! speed needs no wind-up, and at zero from the design state. Braking (from `t_start`): drive torque 0; brake torque
//! ramps linearly over `ramp_time` to m r decel (`hold = true`: held there, open loop, no ABS-like modulation) or is
//! corrected by a PI loop on the measured deceleration -ax (`hold = false`; gains 0.5 and 2 1/s, integral frozen
//! below 1 m/s); a given
//! `torque` is applied as is. Below 0.1 m/s the brake torque in use is kept (the vehicle is held at standstill).
//! Braking follows common practice for straight-line braking tests (e.g. ISO 21994); the mean fully developed
//! deceleration is evaluated in `sim::metrics`.
use super::signal::Table1;
use super::{VehicleInfo, VehicleView};

pub enum SpeedMode {
    Ramp {
        from: f64,
        to: f64,
        rate: f64,
        t_start: f64,
    },
    Brake {
        t_start: f64,
        decel: Option<f64>,
        torque: Option<f64>,
        ramp_time: f64,
        hold: bool,
        v_hold: f64,
    },
    Open {
        drive: Table1,
        brake: Option<Table1>,
    },
    /// Target speed from a table (a measured history): feed-forward its slope over ±`FOLLOW_SLOPE_WINDOW`.
    Follow {
        speed: Table1,
    },
    Coast,
}

pub struct SpeedController {
    mode: SpeedMode,
    kp: f64,
    ki: f64,
    mass: f64,
    radius: f64,
    max_drive: f64,
    max_brake: f64,
    /// Whether the car's first acceleration is its coast-down (`VehicleInfo::settled_start`).
    settled_start: bool,
    integ: f64,
    last_t: Option<f64>,
    stopped_brake: Option<f64>,
    braking: bool,
}

const STOP_SPEED: f64 = 0.1;
/// The speed integral only runs within this error band (m/s): no wind-up on large set-point changes.
const INTEG_BAND: f64 = 1.0;
/// Half-width (s) of the central difference that gives a followed speed history its feed-forward acceleration:
/// wide enough that a measured speed's noise does not reach the torque, short against a braking's build-up.
const FOLLOW_SLOPE_WINDOW: f64 = 0.05;
/// Deceleration loop gains: proportional (-) and integral (1/s).
const DECEL_KP: f64 = 0.5;
const DECEL_KI: f64 = 2.0;

impl SpeedController {
    pub fn new(mode: SpeedMode, kp: f64, ki: f64, info: &VehicleInfo) -> SpeedController {
        SpeedController {
            mode,
            kp,
            ki,
            mass: info.mass,
            radius: info.wheel_radius,
            max_drive: info.max_drive_torque,
            max_brake: info.max_brake_torque,
            settled_start: info.settled_start,
            integ: 0.0,
            last_t: None,
            stopped_brake: None,
            braking: false,
        }
    }

    /// Speed hold: a ramp of zero length.
    pub fn hold(v: f64, kp: f64, ki: f64, info: &VehicleInfo) -> SpeedController {
        SpeedController::new(SpeedMode::Ramp { from: v, to: v, rate: 1.0, t_start: 0.0 }, kp, ki, info)
    }

    /// (drive torque, brake torque) in Nm.
    pub fn command(&mut self, v: &VehicleView) -> (f64, f64) {
        if self.last_t.is_none() && self.ki > 0.0 && self.settled_start {
            // The car starts in equilibrium rolling freely (`sim::equilibrium`), decelerating by its driving
            // resistances: the integral starts there, so a held speed starts without a dip while it winds up.
            self.integ = -v.ax / self.ki;
        }
        let dt = self.last_t.map_or(0.0, |t| (v.t - t).max(0.0));
        self.last_t = Some(v.t);
        match &self.mode {
            SpeedMode::Ramp { from, to, rate, t_start } => {
                let (from, to, rate, t_start) = (*from, *to, *rate, *t_start);
                let sg = if to >= from { 1.0 } else { -1.0 };
                let tr = t_start + (to - from).abs() / rate;
                let (vt, aff) = if v.t <= t_start {
                    (from, 0.0)
                } else if v.t >= tr {
                    (to, 0.0)
                } else {
                    (from + sg * rate * (v.t - t_start), sg * rate)
                };
                self.track(vt, aff, v.vx, dt)
            }
            SpeedMode::Brake { t_start, decel, torque, ramp_time, hold, v_hold } => {
                let (t_start, decel, torque, ramp_time, hold, v_hold) = (*t_start, *decel, *torque, *ramp_time, *hold, *v_hold);
                if v.t < t_start {
                    return self.track(v_hold, 0.0, v.vx, dt);
                }
                if !self.braking {
                    self.braking = true;
                    self.integ = 0.0;
                }
                if let Some(tb) = self.stopped_brake {
                    return (0.0, tb);
                }
                let ramp = if ramp_time > 0.0 { ((v.t - t_start) / ramp_time).min(1.0) } else { 1.0 };
                let tb = match (torque, decel) {
                    (Some(t), _) => t * ramp,
                    (None, Some(d)) => {
                        let target = d * ramp;
                        let mut a = target;
                        if !hold {
                            let err = target - (-v.ax);
                            if v.vx > 1.0 {
                                self.integ += err * dt;
                            }
                            a += DECEL_KP * err + DECEL_KI * self.integ;
                        }
                        self.mass * self.radius * a
                    }
                    (None, None) => 0.0,
                };
                let tb = tb.clamp(0.0, self.max_brake);
                if v.vx < STOP_SPEED {
                    self.stopped_brake = Some(tb);
                }
                (0.0, tb)
            }
            SpeedMode::Follow { speed } => {
                let h = FOLLOW_SLOPE_WINDOW;
                // No reverse: a negative reading (a sensor's zero at standstill) is a target of 0.
                let (vt, aff) = (speed.eval(v.t).max(0.0), (speed.eval(v.t + h) - speed.eval(v.t - h)) / (2.0 * h));
                self.track(vt, aff, v.vx, dt)
            }
            SpeedMode::Open { .. } | SpeedMode::Coast => self.open_loop(v.t).expect("open-loop modes"),
        }
    }

    /// Whether the controller reads the measured deceleration (braking to a target deceleration, closed loop).
    pub fn reads_acceleration(&self) -> bool {
        matches!(self.mode, SpeedMode::Brake { decel: Some(_), torque: None, hold: false, .. })
    }

    /// (drive torque, brake torque) at time `t` of the open-loop modes (torque tables, coasting); None for the
    /// closed-loop ones.
    pub fn open_loop(&self, t: f64) -> Option<(f64, f64)> {
        match &self.mode {
            SpeedMode::Open { drive, brake } => {
                let d = drive.eval(t).clamp(0.0, self.max_drive);
                let b = brake.as_ref().map_or(0.0, |b| b.eval(t)).clamp(0.0, self.max_brake);
                Some((d, b))
            }
            SpeedMode::Coast => Some((0.0, 0.0)),
            SpeedMode::Ramp { .. } | SpeedMode::Brake { .. } | SpeedMode::Follow { .. } => None,
        }
    }

    fn track(&mut self, vt: f64, aff: f64, vx: f64, dt: f64) -> (f64, f64) {
        let err = vt - vx;
        let a = aff + self.kp * err + self.ki * (self.integ + err * dt);
        let t = self.mass * self.radius * a;
        let saturated = (t > self.max_drive && err > 0.0) || (-t > self.max_brake && err < 0.0);
        if !saturated && err.abs() < INTEG_BAND {
            self.integ += err * dt;
        }
        if t >= 0.0 {
            (t.min(self.max_drive), 0.0)
        } else {
            (0.0, (-t).min(self.max_brake))
        }
    }
}
