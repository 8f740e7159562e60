//! The full vehicle as an FMI co-simulation model: the same `Simulation` as `wheelload simulate`, behind the
//! generic [`CoSimModel`] contract. Variables, in value-reference order:
//! 1. parameters: every vehicle parameter (`wheelload params` keys, table elements as `key[i]`), then the FMU's
//!    own: `fmu.initial_speed`, `fmu.steering_mode` (0 angle, 1 torque), `fmu.external_road`;
//! 2. inputs: `driver.sw_angle`, `driver.sw_torque`, `driver.drive_torque`, `driver.brake_torque`,
//!    `road.<corner>.height` (used when `fmu.external_road` is true);
//! 3. outputs: the model's port table (`wheel.FL.Fz`, ...).
//!
//! Inputs are held over a communication step (zero-order hold), or, when the importer sets their first
//! derivatives (fmi2SetRealInputDerivatives; `canInterpolateInputs = true`), follow u(t) = u + u̇ (t − t_c) from
//! the communication point t_c where they were set: each internal step then ramps them as `wheelload simulate`
//! ramps its open-loop inputs (`InputRamp`). Setting an input's value resets its derivative to 0; after a step
//! the value moves on to u(t_c + h), so an importer that sets nothing keeps a continuous input. The model
//! integrates with its own fixed step (`solver.step`), so a communication step that is a multiple of it reproduces
//! `wheelload simulate` exactly (with inputs held natively, `inputs_within_step = "hold"`, or with their
//! derivatives set here).

use crate::fmi::model::{Causality, CoSimModel, StepError, VarType, Variability, Variable};
use crate::model::corner::Corner;
use crate::model::effects::EffectState;
use crate::model::road::{FlatRoad, Road, RoadSpec};
use crate::model::vehicle::{Vehicle, VehicleParams};
use crate::params::{self, FlatParam};
use crate::ports::Port;
use crate::sim::assembly::{layout, InputRamp, Inputs, SteeringInput, VehicleModel};
use crate::sim::simulation::Simulation;
use std::path::Path;

/// Number of input variables (see the module doc).
const N_INPUTS: usize = 8;
/// FMU-specific parameters after the vehicle's.
const FMU_PARAMS: [(&str, &str, &str); 3] = [
    ("fmu.initial_speed", "m/s", "forward speed at the start, rolling straight at design ride height"),
    ("fmu.steering_mode", "", "0: the steering input is driver.sw_angle; 1: driver.sw_torque"),
    ("fmu.external_road", "", "false: the road in the FMU's resources; true: road.<corner>.height inputs"),
];
const STATE_MAGIC: &[u8; 4] = b"WLVH";
/// Version of the layout below (`save_state`): a state of another version is refused, not misread. The effects'
/// memory is `EffectState::to_vec`, in catalogue order.
const STATE_VERSION: u32 = 4;

pub struct VehicleFmu {
    base: Vehicle,
    road_spec: Option<toml::Table>,
    resources: std::path::PathBuf,
    vars: Vec<Variable>,
    flat_keys: Vec<String>,
    /// Current values of the vehicle parameters (flattened), the FMU parameters and the inputs.
    params: VehicleParams,
    param_values: Vec<f64>,
    fmu_params: [f64; 3],
    inputs: [f64; N_INPUTS],
    /// First time derivatives of the inputs (1/s times their unit), 0 = held.
    input_rates: [f64; N_INPUTS],
    n_outputs: usize,
    sim: Option<Simulation>,
    outputs: Vec<f64>,
    outputs_valid: bool,
}

fn output_ports(vehicle: &Vehicle) -> Result<Vec<Port>, String> {
    let model = VehicleModel::new(vehicle, SteeringInput::Angle)?;
    Ok(Simulation::new(model, Box::new(FlatRoad), 0.0).output_ports())
}

pub(crate) fn param_var(f: &FlatParam, is_flag: bool) -> Variable {
    Variable {
        name: f.key.clone(),
        causality: Causality::Parameter,
        variability: Variability::Fixed,
        var_type: if is_flag { VarType::Boolean } else { VarType::Real },
        unit: if is_flag { String::new() } else { normalise_unit(f.meta.unit) },
        description: f.meta.doc.to_string(),
        start: Some(f.value),
        min: if is_flag { None } else { Some(f.meta.min) },
        max: if is_flag { None } else { Some(f.meta.max) },
        nominal: if is_flag || f.value == 0.0 { None } else { Some(f.value.abs()) },
    }
}

/// Parameter units as written in the tables, in the notation of the FMU's UnitDefinitions.
pub fn normalise_unit(u: &str) -> String {
    match u {
        "-" | "1" => String::new(),
        other => other.to_string(),
    }
}

impl VehicleFmu {
    pub fn new(base: Vehicle, road_spec: Option<toml::Table>, resources: &Path) -> Result<Self, String> {
        let mut params = base.params.clone();
        let flat = params::flatten(&mut params);
        let flags = flag_keys(&mut params);
        let mut vars: Vec<Variable> = flat.iter().map(|f| param_var(f, flags.contains(&f.key))).collect();
        let fmu_starts = [0.0, 0.0, 0.0];
        for (i, (name, unit, doc)) in FMU_PARAMS.iter().enumerate() {
            let (var_type, min, max) = match i {
                0 => (VarType::Real, Some(0.0), Some(100.0)),
                1 => (VarType::Integer, Some(0.0), Some(1.0)),
                _ => (VarType::Boolean, None, None),
            };
            vars.push(Variable {
                name: name.to_string(),
                causality: Causality::Parameter,
                variability: Variability::Fixed,
                var_type,
                unit: unit.to_string(),
                description: doc.to_string(),
                start: Some(fmu_starts[i]),
                min,
                max,
                nominal: None,
            });
        }
        let inputs: [(&str, &str, &str); 4] = [
            ("driver.sw_angle", "rad", "steering-wheel angle, + left (steering mode 0)"),
            ("driver.sw_torque", "N.m", "driver's steering-wheel torque (steering mode 1)"),
            ("driver.drive_torque", "N.m", "total drive torque at the driven wheels"),
            ("driver.brake_torque", "N.m", "total brake torque at the wheels, >= 0"),
        ];
        for (name, unit, doc) in inputs {
            vars.push(input_var(name, unit, doc, 0.0));
        }
        for c in Corner::ALL {
            vars.push(input_var(&format!("road.{}.height", c.name()), "m", "road height under the wheel (external road only)", 0.0));
        }
        let ports = output_ports(&base)?;
        vars.extend(ports.iter().map(output_var));
        Ok(Self {
            flat_keys: flat.iter().map(|f| f.key.clone()).collect(),
            param_values: flat.iter().map(|f| f.value).collect(),
            params,
            base,
            road_spec,
            resources: resources.to_path_buf(),
            vars,
            fmu_params: fmu_starts,
            inputs: [0.0; N_INPUTS],
            input_rates: [0.0; N_INPUTS],
            n_outputs: ports.len(),
            sim: None,
            outputs: Vec::new(),
            outputs_valid: false,
        })
    }

    fn n_params(&self) -> usize {
        self.flat_keys.len() + FMU_PARAMS.len()
    }

    /// The model inputs `s` seconds after the current communication point (values extrapolated by their rates).
    fn inputs_after(&self, s: f64) -> Inputs {
        let u: [f64; N_INPUTS] = std::array::from_fn(|i| self.inputs[i] + self.input_rates[i] * s);
        let torque_mode = self.fmu_params[1] == 1.0;
        Inputs {
            steer: if torque_mode { u[1] } else { u[0] },
            steer_rate: 0.0,
            drive_torque: u[2],
            brake_torque: u[3],
            road_height: if self.fmu_params[2] == 1.0 { Some([u[4], u[5], u[6], u[7]]) } else { None },
        }
    }

    fn current_inputs(&self) -> Inputs {
        self.inputs_after(0.0)
    }

    fn build_sim(&self) -> Result<Simulation, String> {
        let mut v = self.base.clone();
        v.params = self.params.clone();
        let mode = if self.fmu_params[1] == 1.0 { SteeringInput::Torque } else { SteeringInput::Angle };
        let model = VehicleModel::new(&v, mode)?;
        let road: Box<dyn Road> = match (&self.road_spec, self.fmu_params[2] == 1.0) {
            (Some(t), false) => {
                let spec: RoadSpec = toml::Value::Table(t.clone()).try_into().map_err(|e| format!("resources road.toml: {e}"))?;
                spec.build(&self.resources).map_err(|e| format!("resources road.toml: {e}"))?
            }
            _ => Box::new(FlatRoad),
        };
        Ok(Simulation::new(model, road, self.fmu_params[0]))
    }

    fn refresh_outputs(&mut self) {
        if self.outputs_valid {
            return;
        }
        let inp = self.current_inputs();
        if let Some(sim) = self.sim.as_mut() {
            sim.refresh(&inp);
            sim.output_values(&inp, &mut self.outputs);
        } else {
            self.outputs = vec![0.0; self.n_outputs];
        }
        self.outputs_valid = true;
    }

    /// The worst wheel position relative to the road: a wheel centre far below the surface means the state
    /// is no longer physical.
    fn check_state(&mut self) -> Result<(), StepError> {
        let inp = self.current_inputs();
        let Some(sim) = self.sim.as_mut() else { return Ok(()) };
        if !sim.is_finite() {
            return Err(StepError::Discard(format!("the state became NaN or infinite at t = {:.4} s", sim.t)));
        }
        let deflections = sim.refresh(&inp).corners.map(|c| c.contact.deflection);
        for c in Corner::ALL {
            let deflection = deflections[c.index()];
            let r0 = sim.model.tire(c).unloaded_radius();
            if deflection > 0.6 * r0 {
                return Err(StepError::Discard(format!(
                    "wheel {} is {:.3} m into the road at t = {:.4} s (tyre deflection beyond 60 % of its radius)",
                    c.name(),
                    deflection,
                    sim.t
                )));
            }
        }
        sim.output_values(&inp, &mut self.outputs);
        self.outputs_valid = true;
        Ok(())
    }
}

pub(crate) fn input_var(name: &str, unit: &str, doc: &str, start: f64) -> Variable {
    Variable {
        name: name.to_string(),
        causality: Causality::Input,
        variability: Variability::Continuous,
        var_type: VarType::Real,
        unit: unit.to_string(),
        description: doc.to_string(),
        start: Some(start),
        min: None,
        max: None,
        nominal: nominal_for_unit(unit),
    }
}

/// An output of the port table as an FMI variable.
pub(crate) fn output_var(p: &Port) -> Variable {
    Variable {
        name: p.name.clone(),
        causality: Causality::Output,
        variability: Variability::Continuous,
        var_type: VarType::Real,
        unit: p.unit.clone(),
        description: p.description.clone(),
        start: None,
        min: None,
        max: None,
        nominal: nominal_for_unit(&p.unit),
    }
}

/// Typical magnitudes of car-level forces and moments, so importers scale the load channels sensibly;
/// other quantities keep FMI's default nominal of 1.
pub(crate) fn nominal_for_unit(unit: &str) -> Option<f64> {
    match unit {
        "N" => Some(1000.0),
        "N.m" => Some(100.0),
        _ => None,
    }
}

/// Keys of the boolean (switch) parameters.
pub(crate) fn flag_keys(p: &mut VehicleParams) -> Vec<String> {
    struct F(Vec<String>, Vec<String>);
    impl params::Visitor for F {
        fn enter(&mut self, key: &str, _: &str) {
            self.1.push(key.to_string());
        }
        fn leave(&mut self) {
            self.1.pop();
        }
        fn real(&mut self, _: &str, _: &mut f64, _: &params::Meta) {}
        fn table(&mut self, _: &str, _: &mut Vec<f64>, _: &params::Meta) {}
        fn flag(&mut self, key: &str, _: &mut bool, _: &params::Meta) {
            let mut k = self.1.join(".");
            if !k.is_empty() {
                k.push('.');
            }
            k.push_str(key);
            self.0.push(k);
        }
        fn text(&mut self, _: &str, _: &mut String, _: &params::Meta) {}
    }
    let mut f = F(Vec::new(), Vec::new());
    params::Params::visit(p, &mut f);
    f.0
}

impl CoSimModel for VehicleFmu {
    fn variables(&self) -> &[Variable] {
        &self.vars
    }

    fn set_value(&mut self, vr: usize, value: f64) -> Result<(), String> {
        let np = self.flat_keys.len();
        if !value.is_finite() {
            return Err(format!("{} = {value}: not a finite number", self.vars[vr].name));
        }
        if vr < np {
            params::set_flat(&mut self.params, &self.flat_keys[vr], value)?;
            self.param_values[vr] = value;
        } else if vr < self.n_params() {
            let i = vr - np;
            if i == 1 && value != 0.0 && value != 1.0 {
                return Err(format!("fmu.steering_mode = {value}: 0 (angle) or 1 (torque)"));
            }
            if i == 0 && !(0.0..=100.0).contains(&value) {
                return Err(format!("fmu.initial_speed = {value} m/s is outside [0, 100]"));
            }
            self.fmu_params[i] = value;
        } else if vr < self.n_params() + N_INPUTS {
            self.inputs[vr - self.n_params()] = value;
            self.input_rates[vr - self.n_params()] = 0.0;
            self.outputs_valid = false;
        } else {
            return Err(format!("{} is an output", self.vars[vr].name));
        }
        Ok(())
    }

    fn get_value(&mut self, vr: usize) -> Result<f64, String> {
        let np = self.flat_keys.len();
        if vr < np {
            Ok(self.param_values[vr])
        } else if vr < self.n_params() {
            Ok(self.fmu_params[vr - np])
        } else if vr < self.n_params() + N_INPUTS {
            Ok(self.inputs[vr - self.n_params()])
        } else {
            self.refresh_outputs();
            Ok(self.outputs[vr - self.n_params() - N_INPUTS])
        }
    }

    fn initialize(&mut self, start_time: f64) -> Result<(), String> {
        let mut sim = self.build_sim()?;
        sim.t = start_time;
        self.sim = Some(sim);
        self.outputs_valid = false;
        Ok(())
    }

    fn do_step(&mut self, _t: f64, h: f64) -> Result<(), StepError> {
        let sim = self.sim.as_ref().ok_or_else(|| StepError::Error("not initialised".into()))?;
        let (dt, t_end) = (sim.step_size(), sim.t + h);
        // Whole internal steps when h is a multiple of the step (bit-identical to the native run), else the
        // communication step is divided into equal sub-steps no longer than the internal step.
        let n = (h / dt).round();
        let (n, sub) = if n >= 1.0 && (n * dt - h).abs() <= 1e-9 * h {
            (n as usize, dt)
        } else {
            let n = (h / dt).ceil().max(1.0) as usize;
            (n, h / n as f64)
        };
        for k in 0..n {
            // Held inputs give equal ends: the ramp is then the hold itself, bit for bit.
            let ramp = InputRamp { start: self.inputs_after(k as f64 * sub), end: self.inputs_after((k + 1) as f64 * sub) };
            let sim = self.sim.as_mut().expect("checked above");
            sim.step_ramp(&ramp, sub);
            if !sim.is_finite() {
                break;
            }
        }
        if let Some(sim) = self.sim.as_mut() {
            sim.t = t_end;
        }
        for (u, r) in self.inputs.iter_mut().zip(&self.input_rates) {
            *u += r * h;
        }
        self.outputs_valid = false;
        self.check_state()
    }

    fn can_interpolate_inputs(&self) -> bool {
        true
    }

    fn set_input_derivative(&mut self, vr: usize, value: f64) -> Result<(), String> {
        let i = vr.checked_sub(self.n_params()).filter(|i| *i < N_INPUTS).ok_or_else(|| format!("{} is not an input", self.vars[vr].name))?;
        self.input_rates[i] = value;
        Ok(())
    }

    fn reset(&mut self) -> Result<(), String> {
        *self = VehicleFmu::new(self.base.clone(), self.road_spec.clone(), &self.resources.clone())?;
        Ok(())
    }

    fn save_state(&self) -> Vec<u8> {
        let mut b = Vec::new();
        b.extend_from_slice(STATE_MAGIC);
        b.extend_from_slice(&STATE_VERSION.to_le_bytes());
        let mut put = |x: f64| b.extend_from_slice(&x.to_le_bytes());
        for v in &self.param_values {
            put(*v);
        }
        for v in self.fmu_params {
            put(v);
        }
        for v in self.inputs {
            put(v);
        }
        for v in self.input_rates {
            put(v);
        }
        match &self.sim {
            None => put(0.0),
            Some(sim) => {
                put(1.0);
                put(sim.t);
                put(sim.yaw_unwrapped);
                for f in sim.disc.held.iter().flatten() {
                    put(*f);
                }
                for f in sim.disc.effects.to_vec() {
                    put(f);
                }
                for x in &sim.x {
                    put(*x);
                }
            }
        }
        b
    }

    fn restore_state(&mut self, bytes: &[u8]) -> Result<(), String> {
        if bytes.len() < 8 || &bytes[0..4] != STATE_MAGIC {
            return Err("not a wheelload vehicle state".into());
        }
        let version = u32::from_le_bytes(bytes[4..8].try_into().unwrap());
        if version != STATE_VERSION {
            return Err(format!("state format version {version}, this FMU reads {STATE_VERSION}"));
        }
        let body = &bytes[8..];
        if !body.len().is_multiple_of(8) {
            return Err("state size is not a whole number of values".into());
        }
        let vals: Vec<f64> = body.chunks_exact(8).map(|c| f64::from_le_bytes(c.try_into().unwrap())).collect();
        let np = self.flat_keys.len();
        let fixed = np + FMU_PARAMS.len() + 2 * N_INPUTS + 1;
        if vals.len() < fixed {
            return Err("state too short".into());
        }
        let mut params = self.base.params.clone();
        for (k, v) in self.flat_keys.iter().zip(&vals[..np]) {
            params::set_flat(&mut params, k, *v).map_err(|e| format!("state: {e}"))?;
        }
        self.params = params;
        self.param_values = vals[..np].to_vec();
        self.fmu_params.copy_from_slice(&vals[np..np + 3]);
        self.inputs.copy_from_slice(&vals[np + 3..np + 3 + N_INPUTS]);
        self.input_rates.copy_from_slice(&vals[np + 3 + N_INPUTS..np + 3 + 2 * N_INPUTS]);
        self.outputs_valid = false;
        if vals[fixed - 1] == 0.0 {
            self.sim = None;
            return Ok(());
        }
        let mut sim = self.build_sim()?;
        let rest = &vals[fixed..];
        let ne = EffectState::LEN;
        let need = 2 + 12 + ne + layout::LEN;
        if rest.len() != need {
            return Err(format!("state holds {} model values, this model has {need}", rest.len()));
        }
        sim.t = rest[0];
        sim.yaw_unwrapped = rest[1];
        for (i, f) in rest[2..14].iter().enumerate() {
            sim.disc.held[i / 3][i % 3] = *f;
        }
        sim.disc.effects = EffectState::from_slice(&rest[14..14 + ne]).ok_or("state: effect memory")?;
        sim.x.copy_from_slice(&rest[14 + ne..]);
        self.sim = Some(sim);
        Ok(())
    }

    fn time(&self) -> f64 {
        self.sim.as_ref().map(|s| s.t).unwrap_or(0.0)
    }
}
