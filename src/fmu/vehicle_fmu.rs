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

use crate::fmi::model::{Causality, CoSimModel, ModelError, StepError, VarType, Variability, Variable};
use crate::fmi::state_bytes::{StateReader, StateWriter};
use crate::fmi::table::{Slot, ValueReferences};
use crate::fmu::error::RuntimeError;
use crate::model::effects::EffectState;
use crate::model::road::{FlatRoad, Road, RoadSpec};
use crate::model::vehicle::{Vehicle, VehicleParams};
use crate::params::{self, FlatParam};
use crate::ports::{input_table, InputValues, Port};
use crate::sim::assembly::{layout, InputRamp, Inputs, SteeringInput, VehicleModel};
use crate::sim::inputs::{self, InputUse};
use crate::sim::plausibility::Guard;
use crate::sim::simulation::{Checkpoint, Simulation};
use std::path::Path;

/// FMU-specific parameters after the vehicle's.
const FMU_PARAMS: [(&str, &str, &str); 3] = [
    ("fmu.initial_speed", "m/s", "forward speed at the start, rolling straight at design ride height"),
    ("fmu.steering_mode", "", "0: the steering input is driver.sw_angle; 1: driver.sw_torque"),
    ("fmu.external_road", "", "false: the road in the FMU's resources; true: road.<corner>.height inputs"),
];
const STATE_MAGIC: &[u8; 4] = b"WLVH";
/// Version of the layout below (`save_state`): a state of another version is refused, not misread. The effects'
/// memory is `EffectState::to_vec`, in catalogue order.
const STATE_VERSION: u32 = 5;

pub struct VehicleFmu {
    base: Vehicle,
    road_spec: Option<toml::Table>,
    resources: std::path::PathBuf,
    vars: Vec<Variable>,
    vrs: ValueReferences,
    flat_keys: Vec<String>,
    /// Current values of the vehicle parameters (flattened), the FMU parameters and the inputs.
    params: VehicleParams,
    param_values: Vec<f64>,
    fmu_params: [f64; 3],
    /// The inputs in table order (`sim::inputs::read`).
    inputs: Vec<f64>,
    /// First time derivatives of the inputs (1/s times their unit), 0 = held.
    input_rates: Vec<f64>,
    sim: Option<Simulation>,
    /// In Initialization Mode, the simulation built from the parameters set so far, for outputs read there (the
    /// initial unknowns are computed on request); dropped when a parameter changes.
    provisional: Option<Simulation>,
    /// Checks each communication point; reset with the simulation.
    guard: Guard,
    outputs: Vec<f64>,
    outputs_valid: bool,
}

fn output_ports(vehicle: &Vehicle) -> Result<Vec<Port>, RuntimeError> {
    let model = VehicleModel::new(vehicle, SteeringInput::Angle)?;
    Ok(Simulation::at_design(model, Box::new(FlatRoad), 0.0).output_ports())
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
    pub fn new(base: Vehicle, road_spec: Option<toml::Table>, resources: &Path) -> Result<Self, RuntimeError> {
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
        let input_ports = input_table(|src| inputs::read(src, InputUse::default()));
        vars.extend(input_ports.iter().map(input_var));
        let n_inputs = input_ports.len();
        let ports = output_ports(&base)?;
        vars.extend(ports.iter().map(output_var));
        Ok(Self {
            vrs: ValueReferences::of(&vars)?,
            flat_keys: flat.iter().map(|f| f.key.clone()).collect(),
            param_values: flat.iter().map(|f| f.value).collect(),
            params,
            base,
            road_spec,
            resources: resources.to_path_buf(),
            vars,
            fmu_params: fmu_starts,
            inputs: input_ports.iter().map(|p| p.start.unwrap_or(0.0)).collect(),
            input_rates: vec![0.0; n_inputs],
            sim: None,
            provisional: None,
            guard: Guard::default(),
            outputs: Vec::new(),
            outputs_valid: false,
        })
    }

    /// The model inputs `s` seconds after the current communication point (values extrapolated by their rates).
    fn inputs_after(&self, s: f64) -> Inputs {
        let u: Vec<f64> = self.inputs.iter().zip(&self.input_rates).map(|(v, r)| v + r * s).collect();
        let using = InputUse { torque_steering: self.fmu_params[1] == 1.0, external_road: self.fmu_params[2] == 1.0 };
        inputs::read(&mut InputValues::new(&u), using)
    }

    fn current_inputs(&self) -> Inputs {
        self.inputs_after(0.0)
    }

    fn build_sim(&self) -> Result<Simulation, RuntimeError> {
        let mut sim = self.build_sim_at_design()?;
        // In equilibrium with the inputs set so far: those of the start time once initialisation ends.
        sim.settle(&self.current_inputs());
        Ok(sim)
    }

    fn build_sim_at_design(&self) -> Result<Simulation, RuntimeError> {
        let mut v = self.base.clone();
        v.params = self.params.clone();
        let mode = if self.fmu_params[1] == 1.0 { SteeringInput::Torque } else { SteeringInput::Angle };
        let model = VehicleModel::new(&v, mode)?;
        let road: Box<dyn Road> = match (&self.road_spec, self.fmu_params[2] == 1.0) {
            (Some(t), false) => resource_road(t, &self.resources)?,
            _ => Box::new(FlatRoad),
        };
        Ok(Simulation::at_design(model, road, self.fmu_params[0]))
    }

    fn refresh_outputs(&mut self) -> Result<(), RuntimeError> {
        if self.outputs_valid {
            return Ok(());
        }
        let inp = self.current_inputs();
        if self.sim.is_none() && self.provisional.is_none() {
            self.provisional = Some(self.build_sim()?);
        }
        let sim = self.sim.as_mut().or(self.provisional.as_mut()).expect("built above");
        sim.refresh(&inp);
        sim.output_values(&inp, &mut self.outputs);
        self.outputs_valid = true;
        Ok(())
    }

    /// The plausibility guard at a communication point (`sim::plausibility`, as in the native run): a state that
    /// is no longer physical discards the step.
    fn check_state(&mut self) -> Result<(), StepError> {
        let inp = self.current_inputs();
        let Some(sim) = self.sim.as_mut() else { return Ok(()) };
        let discard = |e| StepError::Discard(Box::new(RuntimeError::Implausible(e)));
        self.guard.after_step(sim).map_err(discard)?;
        sim.refresh(&inp);
        self.guard.check(sim, &inp).map_err(discard)?;
        sim.output_values(&inp, &mut self.outputs);
        self.outputs_valid = true;
        Ok(())
    }
}

/// The road an FMU's resources describe (`road.toml`, its files beside it).
pub(crate) fn resource_road(spec: &toml::Table, dir: &Path) -> Result<Box<dyn Road>, RuntimeError> {
    let spec: RoadSpec = toml::Value::Table(spec.clone()).try_into().map_err(RuntimeError::RoadSpec)?;
    spec.build(dir).map_err(RuntimeError::Road)
}

/// The parameters a saved state holds (`keys[i] = values[i]` over `base`), each checked as when it is set.
pub(crate) fn saved_params(base: &VehicleParams, keys: &[String], values: &[f64]) -> Result<VehicleParams, RuntimeError> {
    let mut params = base.clone();
    for (k, v) in keys.iter().zip(values) {
        params::set_flat(&mut params, k, *v).map_err(RuntimeError::StateParameter)?;
    }
    Ok(params)
}

/// `fmu.initial_speed` outside its range (m/s).
pub(crate) fn initial_speed_out_of_range(value: f64) -> RuntimeError {
    RuntimeError::FmuParameter { name: "fmu.initial_speed", value, allowed: "within [0, 100] m/s" }
}

/// An input of the port table as an FMI variable.
pub(crate) fn input_var(p: &Port) -> Variable {
    Variable {
        name: p.name.clone(),
        causality: Causality::Input,
        variability: Variability::Continuous,
        var_type: VarType::Real,
        unit: p.unit.clone(),
        description: p.description.clone(),
        start: Some(p.start.unwrap_or(0.0)),
        min: p.min,
        max: p.max,
        nominal: nominal_for_unit(&p.unit),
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

    fn set_value(&mut self, vr: usize, value: f64) -> Result<(), ModelError> {
        if !value.is_finite() {
            return Err(Box::new(RuntimeError::NotFinite { name: self.vars[vr].name.clone(), value }));
        }
        let np = self.flat_keys.len();
        match self.vrs.slot(vr) {
            Slot::Parameter(i) if i < np => {
                params::set_flat(&mut self.params, &self.flat_keys[i], value).map_err(RuntimeError::from)?;
                self.param_values[i] = value;
                (self.provisional, self.outputs_valid) = (None, false);
            }
            Slot::Parameter(i) => {
                let i = i - np;
                (self.provisional, self.outputs_valid) = (None, false);
                if i == 1 && value != 0.0 && value != 1.0 {
                    return Err(Box::new(RuntimeError::FmuParameter { name: "fmu.steering_mode", value, allowed: "0 (angle) or 1 (torque)" }));
                }
                if i == 0 && !(0.0..=100.0).contains(&value) {
                    return Err(Box::new(initial_speed_out_of_range(value)));
                }
                self.fmu_params[i] = value;
            }
            Slot::Input(i) => {
                self.inputs[i] = value;
                self.input_rates[i] = 0.0;
                self.outputs_valid = false;
            }
            Slot::Output(_) => return Err(Box::new(RuntimeError::Output { name: self.vars[vr].name.clone() })),
        }
        Ok(())
    }

    fn get_value(&mut self, vr: usize) -> Result<f64, ModelError> {
        let np = self.flat_keys.len();
        Ok(match self.vrs.slot(vr) {
            Slot::Parameter(i) if i < np => self.param_values[i],
            Slot::Parameter(i) => self.fmu_params[i - np],
            Slot::Input(i) => self.inputs[i],
            Slot::Output(i) => {
                self.refresh_outputs()?;
                self.outputs[i]
            }
        })
    }

    fn initialize(&mut self, start_time: f64) -> Result<(), ModelError> {
        self.provisional = None;
        let mut sim = self.build_sim()?;
        sim.t = start_time;
        self.sim = Some(sim);
        self.guard = Guard::default();
        self.outputs_valid = false;
        Ok(())
    }

    fn do_step(&mut self, _t: f64, h: f64) -> Result<(), StepError> {
        let sim = self.sim.as_ref().ok_or_else(|| StepError::Error(Box::new(RuntimeError::NotInitialised)))?;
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
            // In the sub-step it happens: a state gone NaN or infinite is not carried into the next one.
            self.guard.after_step(sim).map_err(|e| StepError::Discard(Box::new(RuntimeError::Implausible(e))))?;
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

    fn set_input_derivative(&mut self, vr: usize, value: f64) -> Result<(), ModelError> {
        let Slot::Input(i) = self.vrs.slot(vr) else { return Err(Box::new(RuntimeError::NotAnInput { name: self.vars[vr].name.clone() })) };
        self.input_rates[i] = value;
        Ok(())
    }

    fn reset(&mut self) -> Result<(), ModelError> {
        *self = VehicleFmu::new(self.base.clone(), self.road_spec.clone(), &self.resources.clone())?;
        Ok(())
    }

    fn feedthrough(&self) -> Option<crate::ports::Feedthrough> {
        VehicleModel::new(&self.base, SteeringInput::Angle).ok().map(|m| m.feedthrough())
    }

    fn save_state(&self) -> Vec<u8> {
        let mut w = StateWriter::new(STATE_MAGIC, STATE_VERSION);
        w.put_all(&self.param_values);
        w.put_all(&self.fmu_params);
        w.put_all(&self.inputs);
        w.put_all(&self.input_rates);
        match &self.sim {
            None => w.put(0.0),
            Some(sim) => {
                w.put(1.0);
                w.put(sim.t);
                w.put(sim.yaw_unwrapped);
                w.put_all(sim.disc.held.as_flattened());
                w.put_all(&sim.disc.effects.to_vec());
                w.put_all(&sim.x);
            }
        }
        w.finish()
    }

    fn restore_state(&mut self, bytes: &[u8]) -> Result<(), ModelError> {
        self.provisional = None;
        Ok(self.restore(bytes)?)
    }

    fn time(&self) -> f64 {
        self.sim.as_ref().map(|s| s.t).unwrap_or(0.0)
    }
}

impl VehicleFmu {
    fn restore(&mut self, bytes: &[u8]) -> Result<(), RuntimeError> {
        let mut r = StateReader::open(bytes, STATE_MAGIC, STATE_VERSION, "vehicle")?;
        let values = r.take(self.flat_keys.len())?.to_vec();
        let fmu_params = r.take(FMU_PARAMS.len())?.to_vec();
        // A master that rolls back every step restores the parameters it has: then the model is the one built,
        // and restoring is a copy of the states (no parameter set by name, no model built).
        let same_model = values == self.param_values && fmu_params == self.fmu_params;
        let params = if same_model { self.params.clone() } else { saved_params(&self.base.params, &self.flat_keys, &values)? };
        let inputs = r.take(self.inputs.len())?.to_vec();
        let rates = r.take(self.inputs.len())?.to_vec();
        let running = r.value()? != 0.0;
        self.params = params;
        self.param_values = values;
        self.fmu_params.copy_from_slice(&fmu_params);
        self.inputs = inputs;
        self.input_rates = rates;
        self.outputs_valid = false;
        if !running {
            self.sim = None;
            return Ok(());
        }
        let ne = EffectState::LEN;
        let rest = r.rest(2 + 12 + ne + layout::LEN)?;
        let mut sim = match self.sim.take() {
            Some(sim) if same_model => sim,
            _ => self.build_sim_at_design()?,
        };
        let mut disc = sim.disc;
        disc.held.as_flattened_mut().copy_from_slice(&rest[2..14]);
        disc.effects = EffectState::from_slice(&rest[14..14 + ne]).expect("the rest holds the effects' memory");
        sim.restore(&Checkpoint { x: rest[14 + ne..].to_vec(), t: rest[0], disc, yaw_unwrapped: rest[1] });
        self.sim = Some(sim);
        self.guard = Guard::default();
        Ok(())
    }
}
