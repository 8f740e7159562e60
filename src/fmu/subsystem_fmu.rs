//! A subsystem (`sim::subsystem`) as an FMI co-simulation model. Variables, in value-reference order:
//! 1. parameters: the vehicle parameters of the subsystem's groups (`Kind::exposes`, table elements
//!    as `key[i]`), then `fmu.initial_speed` and `fmu.start_offset[k]`, the offset of each state from the design
//!    state at the start (the export sets the whole car's static equilibrium there: `export::split`);
//! 2. inputs: the subsystem's interface inputs (global names, `sim::subsystem` module doc);
//! 3. outputs: its outputs.
//!
//! The rest of the vehicle file in the resources fixes what the subsystem needs of its neighbours' design
//! (e.g. the static loads that set the design ride height), so every FMU of a split is built from one file.

use crate::fmi::model::{Causality, CoSimModel, ModelError, StepError, VarType, Variability, Variable};
use crate::fmi::state_bytes::{StateReader, StateWriter};
use crate::fmi::table::{Slot, ValueReferences};
use crate::fmu::error::RuntimeError;
use crate::fmu::vehicle_fmu::{flag_keys, initial_speed_out_of_range, input_var, output_var, param_var, resource_road, saved_params};
use crate::model::corner::Corner;
use crate::model::road::{FlatRoad, Road};
use crate::model::vehicle::{Vehicle, VehicleParams};
use crate::params;
use crate::sim::assembly::layout;
use crate::sim::error::SimError;
use crate::sim::integrator::Method;
use crate::sim::subsystem::runner::SubsystemSim;
use crate::sim::subsystem::{build_mounted, Kind, Neighbours, Subsystem};
use std::path::{Path, PathBuf};

const STATE_MAGIC: &[u8; 4] = b"WLSS";
/// Version of the layout of `save_state` (the memory is `EffectState::to_vec`, in catalogue order).
const STATE_VERSION: u32 = 3;

pub struct SubsystemFmu {
    kind: Kind,
    corner: Option<Corner>,
    base: Vehicle,
    road_spec: Option<toml::Table>,
    resources: PathBuf,
    vars: Vec<Variable>,
    vrs: ValueReferences,
    flat_keys: Vec<String>,
    params: VehicleParams,
    param_values: Vec<f64>,
    initial_speed: f64,
    /// Added to the design state at the start (`fmu.start_offset[k]`), and its start value (from the resources).
    start_offset: Vec<f64>,
    start_offset_default: Vec<f64>,
    inputs: Vec<f64>,
    sim: Option<SubsystemSim>,
    /// In Initialization Mode, the subsystem built from the parameters set so far, for outputs read there (the
    /// initial unknowns are computed on request from the inputs set so far); dropped when a parameter changes.
    provisional: Option<SubsystemSim>,
    outputs: Vec<f64>,
    outputs_valid: bool,
    /// The subsystem's declaration of which inputs its outputs read (`Subsystem::feedthrough`).
    feedthrough: crate::ports::Feedthrough,
    /// What it is told of its neighbours (its resources hold its own part only).
    neighbours: Neighbours,
    /// The parameters a protected FMU exposes (None: every one of the subsystem's).
    expose: Option<Vec<String>>,
}

/// What a subsystem FMU's configuration (`fmu.toml`) says beyond its kind and corner.
#[derive(Debug, Clone, Default)]
pub struct Config {
    /// The start's offset from the design state, one per state (None: the design state).
    pub start_offset: Option<Vec<f64>>,
    /// What it is told of its neighbours' design (a tyre's mounting, the chassis' support).
    pub neighbours: Neighbours,
    /// The parameters a protected FMU exposes (None: all of the subsystem's).
    pub expose: Option<Vec<String>>,
}

impl SubsystemFmu {
    /// The FMU of subsystem `kind` (and `corner`) of `base`, its configuration as `fmu.toml` gives it.
    pub fn new(
        kind: Kind,
        corner: Option<Corner>,
        base: Vehicle,
        road_spec: Option<toml::Table>,
        resources: &Path,
        config: Config,
    ) -> Result<Self, RuntimeError> {
        let Config { start_offset, neighbours, expose } = config;
        let mut params = base.params.clone();
        let flags = flag_keys(&mut params);
        // A protected FMU's parameters are the ones its owner exposes, the rest fixed at their values.
        let exposed = |key: &str| kind.exposes(key, corner) && expose.as_ref().is_none_or(|list| list.iter().any(|k| k == key));
        let flat: Vec<_> = params::flatten(&mut params).into_iter().filter(|f| exposed(&f.key)).collect();
        let mut vars: Vec<Variable> = flat.iter().map(|f| param_var(f, flags.contains(&f.key))).collect();
        vars.push(Variable {
            name: "fmu.initial_speed".into(),
            causality: Causality::Parameter,
            variability: Variability::Fixed,
            var_type: VarType::Real,
            unit: "m/s".into(),
            description: "forward speed at the start, rolling straight at design ride height".into(),
            start: Some(0.0),
            min: Some(0.0),
            max: Some(100.0),
            nominal: None,
        });
        let sub = Self::build_subsystem(kind, corner, &base, road_spec.as_ref(), resources, 0.0, &neighbours)?;
        let states = sub.vehicle_states();
        let start_offset = start_offset.unwrap_or_else(|| vec![0.0; states.len()]);
        if start_offset.len() != states.len() {
            return Err(RuntimeError::StartOffsets { expected: states.len(), found: start_offset.len() });
        }
        vars.extend(states.iter().zip(&start_offset).enumerate().map(|(k, (&state, &offset))| Variable {
            name: format!("fmu.start_offset[{k}]"),
            causality: Causality::Parameter,
            variability: Variability::Fixed,
            var_type: VarType::Real,
            unit: String::new(),
            description: format!(
                "{} at the start, from the design state (SI units; the export sets the whole car's static equilibrium at rest)",
                layout::name(state)
            ),
            start: Some(offset),
            min: None,
            max: None,
            nominal: None,
        }));
        let inputs: Vec<f64> = sub.inputs().iter().map(|p| p.start.unwrap_or(0.0)).collect();
        vars.extend(sub.inputs().iter().map(input_var));
        let ports = sub.output_ports();
        vars.extend(ports.iter().map(output_var));
        Ok(Self {
            vrs: ValueReferences::of(&vars)?,
            kind,
            corner,
            flat_keys: flat.iter().map(|f| f.key.clone()).collect(),
            param_values: flat.iter().map(|f| f.value).collect(),
            params,
            base,
            road_spec,
            resources: resources.to_path_buf(),
            vars,
            initial_speed: 0.0,
            start_offset_default: start_offset.clone(),
            start_offset,
            inputs,
            sim: None,
            provisional: None,
            outputs: Vec::new(),
            outputs_valid: false,
            feedthrough: sub.feedthrough(),
            neighbours,
            expose,
        })
    }

    fn build_subsystem(
        kind: Kind,
        corner: Option<Corner>,
        v: &Vehicle,
        road_spec: Option<&toml::Table>,
        dir: &Path,
        speed: f64,
        neighbours: &Neighbours,
    ) -> Result<Box<dyn Subsystem>, RuntimeError> {
        let road: Box<dyn Road> = match road_spec {
            Some(t) => resource_road(t, dir)?,
            None => Box::new(FlatRoad),
        };
        Ok(build_mounted(kind, corner, v, road, speed, neighbours)?)
    }

    fn refresh_outputs(&mut self) -> Result<(), RuntimeError> {
        if self.outputs_valid {
            return Ok(());
        }
        if self.sim.is_none() && self.provisional.is_none() {
            self.provisional = Some(self.build_sim()?);
        }
        let sim = self.sim.as_mut().or(self.provisional.as_mut()).expect("built above");
        sim.u.copy_from_slice(&self.inputs);
        sim.outputs(&mut self.outputs);
        self.outputs_valid = true;
        Ok(())
    }

    fn build_sim(&self) -> Result<SubsystemSim, RuntimeError> {
        let mut v = self.base.clone();
        v.params = self.params.clone();
        let sub = Self::build_subsystem(self.kind, self.corner, &v, self.road_spec.as_ref(), &self.resources, self.initial_speed, &self.neighbours)?;
        let method = Method::from_order(v.params.solver.order).map_err(|e| SimError::from(e.within("solver")))?;
        let mut sim = SubsystemSim::new(sub, method);
        for (x, offset) in sim.x.iter_mut().zip(&self.start_offset) {
            *x += offset;
        }
        Ok(sim)
    }
}

impl CoSimModel for SubsystemFmu {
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
            Slot::Parameter(i) if i == np => {
                (self.provisional, self.outputs_valid) = (None, false);
                if !(0.0..=100.0).contains(&value) {
                    return Err(Box::new(initial_speed_out_of_range(value)));
                }
                self.initial_speed = value;
            }
            Slot::Parameter(i) => {
                (self.provisional, self.outputs_valid) = (None, false);
                self.start_offset[i - np - 1] = value;
            }
            Slot::Input(i) => {
                self.inputs[i] = value;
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
            Slot::Parameter(i) if i == np => self.initial_speed,
            Slot::Parameter(i) => self.start_offset[i - np - 1],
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
        self.outputs_valid = false;
        Ok(())
    }

    fn do_step(&mut self, _t: f64, h: f64) -> Result<(), StepError> {
        let sim = self.sim.as_mut().ok_or_else(|| StepError::Error(Box::new(RuntimeError::NotInitialised)))?;
        sim.u.copy_from_slice(&self.inputs);
        self.outputs_valid = false;
        sim.step(h).map_err(|e| StepError::Discard(Box::new(e)))
    }

    fn reset(&mut self) -> Result<(), ModelError> {
        *self = SubsystemFmu::new(
            self.kind,
            self.corner,
            self.base.clone(),
            self.road_spec.clone(),
            &self.resources.clone(),
            Config { start_offset: Some(self.start_offset_default.clone()), neighbours: self.neighbours, expose: self.expose.clone() },
        )?;
        Ok(())
    }

    fn feedthrough(&self) -> Option<crate::ports::Feedthrough> {
        Some(self.feedthrough.clone())
    }

    fn save_state(&self) -> Vec<u8> {
        let mut w = StateWriter::new(STATE_MAGIC, STATE_VERSION);
        w.put_all(&self.param_values);
        w.put(self.initial_speed);
        w.put_all(&self.start_offset);
        w.put_all(&self.inputs);
        match &self.sim {
            None => w.put(0.0),
            Some(sim) => {
                w.put(1.0);
                w.put(sim.t);
                w.put_all(&sim.x);
                w.put_all(&sim.sub.memory());
            }
        }
        w.finish()
    }

    fn restore_state(&mut self, bytes: &[u8]) -> Result<(), ModelError> {
        self.provisional = None;
        Ok(self.restore(bytes)?)
    }

    fn time(&self) -> f64 {
        self.sim.as_ref().map_or(0.0, |s| s.t)
    }
}

impl SubsystemFmu {
    fn restore(&mut self, bytes: &[u8]) -> Result<(), RuntimeError> {
        let mut r = StateReader::open(bytes, STATE_MAGIC, STATE_VERSION, "subsystem")?;
        let values = r.take(self.flat_keys.len())?.to_vec();
        let initial_speed = r.value()?;
        let start_offset = r.take(self.start_offset.len())?.to_vec();
        // The parameters the instance has: a copy of the states, as `VehicleFmu::restore`.
        let same_model = values == self.param_values && initial_speed == self.initial_speed && start_offset == self.start_offset;
        let params = if same_model { self.params.clone() } else { saved_params(&self.base.params, &self.flat_keys, &values)? };
        let inputs = r.take(self.inputs.len())?.to_vec();
        let running = r.value()? != 0.0;
        self.params = params;
        self.param_values = values;
        self.initial_speed = initial_speed;
        self.start_offset = start_offset;
        self.inputs = inputs;
        self.outputs_valid = false;
        if !running {
            self.sim = None;
            return Ok(());
        }
        let mut sim = match self.sim.take() {
            Some(sim) if same_model => sim,
            _ => self.build_sim()?,
        };
        let (nx, nm) = (sim.x.len(), sim.sub.memory().len());
        let rest = r.rest(1 + nx + nm)?;
        sim.t = rest[0];
        sim.x.copy_from_slice(&rest[1..1 + nx]);
        sim.sub.set_memory(&rest[1 + nx..])?;
        self.sim = Some(sim);
        Ok(())
    }
}
