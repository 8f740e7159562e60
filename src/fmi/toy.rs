//! A toy [`CoSimModel`] for the tests of the FMI layer (unit tests and `tests/fmi_abi_*.rs`): a damped
//! mass-spring oscillator (m = 1 kg, x(0) = 0.1 m) with fixed internal sub-steps of at most 1 ms
//! (semi-implicit Euler). No physics of the vehicle; not part of any FMU's variable table.
//!
//! | vr | name | causality / variability | type | start |
//! |---|---|---|---|---|
//! | 0 | k | parameter fixed (> 0) | Real | 100 N/m |
//! | 1 | c | parameter tunable (>= 0) | Real | 2 N·s/m |
//! | 2 | x_max | parameter fixed | Real | 10 m: |x| above it → `StepError::Discard` |
//! | 3 | fail_mode | parameter fixed | Integer | 0 (1: do_step → `StepError::Error`, 2: do_step panics) |
//! | 4 | F | input continuous | Real | 0 N, within ±1e12 N |
//! | 5 | brake | input discrete | Boolean | false (adds 50 N·s/m damping) |
//! | 6 | x | output continuous | Real | |
//! | 7 | v | output continuous | Real | |
//! | 8 | substeps | output discrete | Integer | number of internal sub-steps so far |

use super::model::{Causality, CoSimModel, ModelError, StepError, VarType, Variability, Variable};

const DT_MAX: f64 = 1e-3;
const STATE_VERSION: u8 = 1;
const STATE_LEN: usize = 1 + 7 * 8 + 4 + 1 + 8;

/// The toy oscillator.
#[derive(Debug, Clone)]
pub struct Oscillator {
    vars: Vec<Variable>,
    k: f64,
    c: f64,
    x_max: f64,
    fail_mode: i32,
    force: f64,
    brake: bool,
    x: f64,
    v: f64,
    t: f64,
    substeps: u64,
}

fn var(name: &str, causality: Causality, variability: Variability, var_type: VarType, start: Option<f64>) -> Variable {
    Variable {
        name: name.into(),
        causality,
        variability,
        var_type,
        unit: String::new(),
        description: String::new(),
        start,
        min: None,
        max: None,
        nominal: None,
    }
}

impl Default for Oscillator {
    fn default() -> Self {
        Self::new()
    }
}

impl Oscillator {
    pub fn new() -> Oscillator {
        use Causality::*;
        use VarType::*;
        use Variability::*;
        let vars = vec![
            var("k", Parameter, Fixed, Real, Some(100.0)),
            var("c", Parameter, Tunable, Real, Some(2.0)),
            var("x_max", Parameter, Fixed, Real, Some(10.0)),
            var("fail_mode", Parameter, Fixed, Integer, Some(0.0)),
            Variable { min: Some(-1e12), max: Some(1e12), ..var("F", Input, Continuous, Real, Some(0.0)) },
            var("brake", Input, Discrete, Boolean, Some(0.0)),
            var("x", Output, Continuous, Real, None),
            var("v", Output, Continuous, Real, None),
            var("substeps", Output, Discrete, Integer, None),
        ];
        Oscillator { vars, k: 100.0, c: 2.0, x_max: 10.0, fail_mode: 0, force: 0.0, brake: false, x: 0.1, v: 0.0, t: 0.0, substeps: 0 }
    }

    /// The same model with one more variable: its states must not fit an [`Oscillator`].
    pub fn with_extra_variable() -> Oscillator {
        let mut o = Oscillator::new();
        o.vars.push(var("extra", Causality::Output, Variability::Continuous, VarType::Real, None));
        o
    }
}

/// What the oscillator refuses or fails at.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum ToyError {
    #[error("{name} = {value} must be {allowed}")]
    Refused { name: &'static str, value: f64, allowed: &'static str },
    #[error("variable {vr} cannot be set")]
    NotSettable { vr: usize },
    #[error("no variable {vr}")]
    NoVariable { vr: usize },
    #[error("fail_mode = 1")]
    FailMode,
    #[error("|x| = {x} exceeds x_max = {x_max}")]
    Escaped { x: f64, x_max: f64 },
    #[error("toy state: expected {STATE_LEN} bytes of version {STATE_VERSION}")]
    State,
}

impl CoSimModel for Oscillator {
    fn variables(&self) -> &[Variable] {
        &self.vars
    }

    fn set_value(&mut self, vr: usize, value: f64) -> Result<(), ModelError> {
        let refuse = |name: &'static str, allowed: &'static str| Box::new(ToyError::Refused { name, value, allowed });
        match vr {
            0 if value <= 0.0 => return Err(refuse("k", "> 0")),
            0 => self.k = value,
            1 if value < 0.0 => return Err(refuse("c", ">= 0")),
            1 => self.c = value,
            2 => self.x_max = value,
            3 if !(0.0..=2.0).contains(&value) => return Err(refuse("fail_mode", "0, 1 or 2")),
            3 => self.fail_mode = value as i32,
            4 => self.force = value,
            5 => self.brake = value != 0.0,
            _ => return Err(Box::new(ToyError::NotSettable { vr })),
        }
        Ok(())
    }

    fn get_value(&mut self, vr: usize) -> Result<f64, ModelError> {
        Ok(match vr {
            0 => self.k,
            1 => self.c,
            2 => self.x_max,
            3 => self.fail_mode as f64,
            4 => self.force,
            5 => self.brake as u8 as f64,
            6 => self.x,
            7 => self.v,
            8 => self.substeps as f64,
            9 if self.vars.len() > 9 => 0.0,
            _ => return Err(Box::new(ToyError::NoVariable { vr })),
        })
    }

    fn initialize(&mut self, start_time: f64) -> Result<(), ModelError> {
        self.t = start_time;
        self.x = 0.1;
        self.v = 0.0;
        self.substeps = 0;
        Ok(())
    }

    fn do_step(&mut self, t: f64, h: f64) -> Result<(), StepError> {
        match self.fail_mode {
            1 => return Err(StepError::Error(Box::new(ToyError::FailMode))),
            2 => panic!("toy model panics on purpose (fail_mode = 2)"),
            _ => {}
        }
        let n = (h / DT_MAX).ceil().max(1.0) as u64;
        let dt = h / n as f64;
        let c = self.c + if self.brake { 50.0 } else { 0.0 };
        for _ in 0..n {
            let a = self.force - self.k * self.x - c * self.v;
            self.v += a * dt;
            self.x += self.v * dt;
            self.substeps += 1;
            if self.x.is_nan() || self.x.abs() > self.x_max {
                return Err(StepError::Discard(Box::new(ToyError::Escaped { x: self.x.abs(), x_max: self.x_max })));
            }
        }
        self.t = t + h;
        Ok(())
    }

    fn reset(&mut self) -> Result<(), ModelError> {
        let vars = std::mem::take(&mut self.vars);
        *self = Oscillator { vars, ..Oscillator::new() };
        Ok(())
    }

    fn save_state(&self) -> Vec<u8> {
        let mut b = vec![STATE_VERSION];
        for x in [self.k, self.c, self.x_max, self.force, self.x, self.v, self.t] {
            b.extend_from_slice(&x.to_le_bytes());
        }
        b.extend_from_slice(&self.fail_mode.to_le_bytes());
        b.push(self.brake as u8);
        b.extend_from_slice(&self.substeps.to_le_bytes());
        b
    }

    fn restore_state(&mut self, b: &[u8]) -> Result<(), ModelError> {
        if b.len() != STATE_LEN || b[0] != STATE_VERSION {
            return Err(Box::new(ToyError::State));
        }
        let f = |i: usize| f64::from_le_bytes(b[1 + 8 * i..9 + 8 * i].try_into().expect("8 bytes"));
        [self.k, self.c, self.x_max, self.force, self.x, self.v, self.t] = [f(0), f(1), f(2), f(3), f(4), f(5), f(6)];
        self.fail_mode = i32::from_le_bytes(b[57..61].try_into().expect("4 bytes"));
        self.brake = b[61] != 0;
        self.substeps = u64::from_le_bytes(b[62..70].try_into().expect("8 bytes"));
        Ok(())
    }

    fn time(&self) -> f64 {
        self.t
    }
}
