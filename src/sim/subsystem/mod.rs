//! Subsystems of the vehicle for supplier–OEM exchange: the tyre, a corner (suspension, wheel spin, brakes),
//! the steering and the chassis (body), each a continuous model with its own states, inputs and outputs, built
//! from the same `VehicleModel` functions the full vehicle evaluates (docs/architecture.md §1).
//! `fmu::subsystem_fmu` wraps one as an FMU, `fmu::ssp` writes the system that reconnects them.
//!
//! # Interface
//! Ports carry global names (`wheel.FL.centre.x`, `tire.FL.wc.Fz`, `body.q0`, ...): an input is fed by the
//! output of the same name of another subsystem, or, for `driver.*`, by the system's input. [`connections`]
//! derives the wiring from the names alone. Vectors are in world axes unless the name says body (`corner.*`,
//! `body.v*`, `body.w*`), units SI.
//!
//! # Coupling and its limits
//! In the full vehicle the unsprung masses, body and steering are solved together (Kane's equations); split,
//! each subsystem holds its inputs over a communication step (zero-order hold), so the inertial coupling of the
//! unsprung masses with the body goes through the body's acceleration of the last communication point (the
//! corner's reaction contains −m_u a_u). Masters should iterate the output → input exchange at a communication
//! point (the FMUs have direct feedthrough) before stepping. The rigid-ring carcass and the K&C hysteresis
//! effects are not available split (their states span corner and tyre); `build` names them if switched on.

pub mod chassis;
pub mod corner;
pub mod error;
pub mod master;
pub mod runner;
pub mod steering;
pub mod tire;

pub use error::{SubsystemError, Unwired};

use crate::model::corner::Corner;
use crate::model::effects::{Component, CATALOGUE};
use crate::model::road::{FlatRoad, Road};
use crate::model::vehicle::Vehicle;
use crate::ports::{Feedthrough, OutputSink, Port, PortCollector};
use crate::sim::assembly::{SteeringInput, VehicleModel};

/// Which subsystem.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Kind {
    Tire,
    Corner,
    Steering,
    Chassis,
}

impl Kind {
    pub const ALL: [Kind; 4] = [Kind::Tire, Kind::Corner, Kind::Steering, Kind::Chassis];

    pub fn name(self) -> &'static str {
        match self {
            Kind::Tire => "tire",
            Kind::Corner => "corner",
            Kind::Steering => "steering",
            Kind::Chassis => "chassis",
        }
    }

    pub fn parse(s: &str) -> Option<Kind> {
        Kind::ALL.into_iter().find(|k| k.name() == s)
    }

    /// True for the subsystems that exist once per wheel.
    pub fn per_corner(self) -> bool {
        matches!(self, Kind::Tire | Kind::Corner)
    }

    /// The part of the vehicle this subsystem is: the effects acting in it are its own (`Descriptor::acts_in`).
    pub fn component(self) -> Option<Component> {
        match self {
            Kind::Tire => Some(Component::Tire),
            Kind::Corner => Some(Component::Corner),
            Kind::Steering => Some(Component::Steering),
            Kind::Chassis => None,
        }
    }

    /// True for the vehicle parameters (flattened keys) this subsystem exposes as FMU parameters: its groups'
    /// and those of every effect that acts in it and is available split; the others are in its resources too
    /// (the vehicle file) but belong to its neighbours.
    pub fn exposes(self, key: &str, corner: Option<Corner>) -> bool {
        let groups: &[&str] = match (self, corner) {
            (Kind::Tire, _) => &["tire."],
            (Kind::Corner, Some(c)) if c.is_front() => &["axle.front.", "driveline."],
            (Kind::Corner, _) => &["axle.rear.", "driveline."],
            (Kind::Steering, _) => &["steering."],
            (Kind::Chassis, _) => &["body."],
        };
        let own_effect = || CATALOGUE.iter().any(|d| d.split && self.component().is_some_and(|c| d.acts_in.contains(&c)) && key.starts_with(&d.prefix()));
        // None holds the whole car, whose equilibrium the switch would solve: the export solves it and gives each
        // its share (`start_offsets`, the FMU's `fmu.start_offset`).
        let solver = key.starts_with("solver.") && key != "solver.static_equilibrium";
        solver || groups.iter().any(|p| key.starts_with(p)) || own_effect()
    }

    /// True for the kinds whose FMU still carries the whole vehicle file: a corner reads the static load at its
    /// wheel (the body's mass and centre of gravity), the tyre's radius and stiffness (its design ride height) and
    /// the kingpin axis (`steering.caster`, ...). A tyre's and the chassis' neighbours reach them as
    /// [`Neighbours`]; the steering reads nothing of its neighbours.
    pub fn needs_the_whole_vehicle_file(self) -> bool {
        matches!(self, Kind::Corner)
    }

    /// Instance name in a system: `tire_FL`, `steering`.
    pub fn instance(self, corner: Option<Corner>) -> String {
        match corner {
            Some(c) => format!("{}_{}", self.name(), c.name()),
            None => self.name().to_string(),
        }
    }
}

/// A continuous subsystem: states integrated by [`runner::SubsystemSim`] with the inputs held over a
/// communication step; `tau` is the time since the start of that step (for extrapolating positions).
pub trait Subsystem: Send {
    fn kind(&self) -> Kind;
    fn corner(&self) -> Option<Corner>;
    /// The input table (`ports`): read by each subsystem's own `read`, in that order, with start values.
    fn inputs(&self) -> &[Port];
    /// The initial continuous state.
    fn initial_state(&self) -> Vec<f64>;
    /// Which state of the full vehicle (`assembly::layout`) each of its states is: how the whole car's static
    /// equilibrium maps onto it.
    fn vehicle_states(&self) -> Vec<usize>;
    fn derivatives(&self, x: &[f64], u: &[f64], tau: f64, dx: &mut [f64]);
    /// After an internal step of `h` that ended in `x`: memory updates (effects), state projections.
    fn after_step(&mut self, _x: &mut [f64], _u: &[f64], _h: f64) {}
    /// Outputs at state x with inputs u, written in port-table order.
    fn outputs(&self, x: &[f64], u: &[f64], out: &mut dyn OutputSink);
    /// Which inputs each output reads at the same instant (`outputs`' equations; ModelStructure `dependencies`).
    fn feedthrough(&self) -> Feedthrough;
    /// The discrete memory (effects) as numbers, for FMU state saving.
    fn memory(&self) -> Vec<f64> {
        Vec::new()
    }
    fn set_memory(&mut self, _m: &[f64]) -> Result<(), SubsystemError> {
        Ok(())
    }
    /// The integration step (the vehicle's).
    fn step(&self) -> f64;
}

impl dyn Subsystem {
    pub fn output_ports(&self) -> Vec<Port> {
        let mut c = PortCollector::default();
        let x = self.initial_state();
        let u: Vec<f64> = self.inputs().iter().map(|p| p.start.unwrap_or(0.0)).collect();
        self.outputs(&x, &u, &mut c);
        c.0
    }
}

/// Builds a subsystem of a vehicle (`corner` for the per-wheel kinds); `road` is the tyre's internal road.
pub fn build(kind: Kind, corner: Option<Corner>, vehicle: &Vehicle, road: Box<dyn Road>, initial_speed: f64) -> Result<Box<dyn Subsystem>, SubsystemError> {
    build_mounted(kind, corner, vehicle, road, initial_speed, &Neighbours::default())
}

/// What a subsystem built from its own part of the vehicle file is told of its neighbours' design (their data
/// stay with them): a tyre where it sits and what it carries, the chassis what each corner carries. None: what
/// the vehicle file says (which then needs to be the whole car's).
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct Neighbours {
    pub mounting: Option<tire::Mounting>,
    pub support: Option<chassis::Support>,
}

/// As [`build`], with what `given` says of the neighbours; `vehicle` then needs to hold the subsystem's part only.
pub fn build_mounted(
    kind: Kind,
    corner: Option<Corner>,
    vehicle: &Vehicle,
    road: Box<dyn Road>,
    initial_speed: f64,
    given: &Neighbours,
) -> Result<Box<dyn Subsystem>, SubsystemError> {
    // Effects whose states span subsystems are not available split; name the first that is on.
    if let Some(d) = CATALOGUE.iter().find(|d| !d.split && vehicle.params.effects.acts(d.name)) {
        return Err(SubsystemError::NotSplit { effect: d.name });
    }
    let need_corner = |c: Option<Corner>| c.ok_or(SubsystemError::NeedsCorner { kind: kind.name() });
    let model = VehicleModel::new(vehicle, SteeringInput::Angle)?;
    Ok(match kind {
        Kind::Tire => {
            let corner = need_corner(corner)?;
            let mounting = given.mounting.unwrap_or_else(|| tire::Mounting::on(&model, corner));
            Box::new(tire::TireSubsystem::new(model, corner, road, initial_speed, &mounting))
        }
        Kind::Corner => Box::new(corner::CornerSubsystem::new(model, need_corner(corner)?, initial_speed)),
        Kind::Steering => Box::new(steering::SteeringSubsystem::new(model, initial_speed)),
        Kind::Chassis => {
            let support = given.support.unwrap_or_else(|| chassis::Support::on(&model));
            Box::new(chassis::ChassisSubsystem::new(model, initial_speed, support))
        }
    })
}

/// Where the whole car's static equilibrium at rest puts a subsystem's states, as offsets from its design state
/// (`fmu.start_offset`): composed, the split vehicle then starts where the full vehicle does. Zero when the
/// vehicle asks for the design start (`solver.static_equilibrium = false`).
pub fn start_offsets(kind: Kind, corner: Option<Corner>, vehicle: &Vehicle) -> Result<Vec<f64>, SubsystemError> {
    let states = build(kind, corner, vehicle, Box::new(FlatRoad), 0.0)?.vehicle_states();
    let model = VehicleModel::new(vehicle, SteeringInput::Angle)?;
    let design = model.initial_state(0.0, 0.0);
    let settled = crate::sim::simulation::Simulation::new(model, Box::new(FlatRoad), 0.0).x;
    Ok(states.iter().map(|&i| settled[i] - design[i]).collect())
}

/// Every subsystem of a split vehicle, in the order a Gauss–Seidel master would step them.
pub fn split_members() -> Vec<(Kind, Option<Corner>)> {
    let mut v = vec![(Kind::Chassis, None), (Kind::Steering, None)];
    v.extend(Corner::ALL.map(|c| (Kind::Corner, Some(c))));
    v.extend(Corner::ALL.map(|c| (Kind::Tire, Some(c))));
    v
}

/// A connection: (from instance, output), (to instance, input); a `None` source instance is the system's input.
pub type Connection = ((Option<String>, String), (String, String));

/// The wiring of a set of subsystems from their port names: each input is fed by the output of the same name,
/// `driver.*` and `road.*` inputs by the system input of that name. An input with neither is an error naming it.
pub fn connections(members: &[(String, Vec<String>, Vec<String>)]) -> Result<Vec<Connection>, Unwired> {
    let mut out = Vec::new();
    for (inst, inputs, _) in members {
        for name in inputs {
            let src = members.iter().find(|(_, _, outs)| outs.contains(name)).map(|(i, _, _)| i.clone());
            match src {
                Some(s) => out.push(((Some(s), name.clone()), (inst.clone(), name.clone()))),
                None if name.starts_with("driver.") || name.starts_with("road.") => out.push(((None, name.clone()), (inst.clone(), name.clone()))),
                None => return Err(Unwired { instance: inst.clone(), input: name.clone() }),
            }
        }
    }
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn connections_follow_the_names_and_name_what_is_missing() {
        let m = |n: &str, i: &[&str], o: &[&str]| (n.to_string(), i.iter().map(|s| s.to_string()).collect(), o.iter().map(|s| s.to_string()).collect());
        let members = vec![m("a", &["x", "driver.sw_angle"], &["y"]), m("b", &["y"], &["x"])];
        let c = connections(&members).unwrap();
        assert!(c.contains(&((Some("b".into()), "x".into()), ("a".into(), "x".into()))));
        assert!(c.contains(&((None, "driver.sw_angle".into()), ("a".into(), "driver.sw_angle".into()))));
        assert!(c.contains(&((Some("a".into()), "y".into()), ("b".into(), "y".into()))));
        assert_eq!(connections(&[m("a", &["z"], &[])]), Err(Unwired { instance: "a".into(), input: "z".into() }));
    }

    #[test]
    fn the_split_members_are_wired_completely() {
        let v = Vehicle::default_car();
        let table: Vec<_> = split_members()
            .into_iter()
            .map(|(k, c)| {
                let s = build(k, c, &v, Box::new(crate::model::road::FlatRoad), 0.0).unwrap();
                let ins = s.inputs().iter().map(|p| p.name.clone()).collect();
                let outs = s.output_ports().into_iter().map(|p| p.name).collect();
                (k.instance(c), ins, outs)
            })
            .collect();
        let c = connections(&table).unwrap();
        let system: std::collections::BTreeSet<_> = c.iter().filter(|((f, _), _)| f.is_none()).map(|((_, n), _)| n.clone()).collect();
        let expected: std::collections::BTreeSet<String> =
            ["driver.sw_angle", "driver.drive_torque", "driver.brake_torque", "road.FL.height", "road.FR.height", "road.RL.height", "road.RR.height"]
                .iter()
                .map(|s| s.to_string())
                .collect();
        assert_eq!(system, expected);
    }
}
