//! Units of an experiment's columns: the factor to SI of each unit name, and a check that a column's unit is of
//! its channel's dimension (a `deg` on a travel, an `s` on a force would scale the record by a number and compare
//! the wrong quantity).

use crate::fmu::units::exponents;
use crate::model::vehicle::Vehicle;
use crate::rig::Rig;
use crate::sim::assembly::{SteeringInput, VehicleModel};
use crate::sim::simulation::Simulation;
use std::collections::BTreeMap;

/// Factor to SI and the SI unit of a unit name ("", "-" and "1": SI as is, no unit to check). Besides the names
/// listed, any unit of SI symbols in the port tables' notation (`1/s`, `kg m2`) is taken as SI.
pub fn to_si(u: &str) -> Option<(f64, Option<String>)> {
    use std::f64::consts::PI;
    let (factor, si) = match u.trim() {
        "" | "-" | "1" => return Some((1.0, None)),
        "m" => (1.0, "m"),
        "mm" => (1e-3, "m"),
        "cm" => (1e-2, "m"),
        "km" => (1e3, "m"),
        "N" => (1.0, "N"),
        "kN" => (1e3, "N"),
        "rad" => (1.0, "rad"),
        "deg" => (PI / 180.0, "rad"),
        "s" => (1.0, "s"),
        "ms" => (1e-3, "s"),
        "m/s" => (1.0, "m/s"),
        "mm/s" => (1e-3, "m/s"),
        "km/h" => (1.0 / 3.6, "m/s"),
        "rad/s" => (1.0, "rad/s"),
        "deg/s" => (PI / 180.0, "rad/s"),
        "m/s^2" | "m/s2" => (1.0, "m/s2"),
        "g" => (9.80665, "m/s2"),
        "N.m" | "Nm" => (1.0, "N.m"),
        "kN.m" | "kNm" => (1e3, "N.m"),
        "Pa" => (1.0, "Pa"),
        "kPa" => (1e3, "Pa"),
        "bar" => (1e5, "Pa"),
        other if exponents(other).is_ok() => return Some((1.0, Some(other.to_string()))),
        _ => return None,
    };
    Some((factor, Some(si.to_string())))
}

/// The SI unit of each channel a rig reads or writes, by its canonical name: a vehicle's from its record ports
/// (driver inputs and every output), a rig's from its quantity (the name's last part).
pub struct ChannelUnits {
    vehicle: BTreeMap<String, String>,
    rig: Rig,
}

impl ChannelUnits {
    /// The units of `rig`'s channels; a vehicle's need its model (None if it cannot be built: the run reports why).
    pub fn of(rig: Rig, vehicle: &Vehicle) -> Self {
        let mut ports = BTreeMap::new();
        if rig == Rig::Vehicle {
            if let Ok(model) = VehicleModel::new(vehicle, SteeringInput::Angle) {
                let sim = Simulation::new(model, Box::new(crate::model::road::FlatRoad), 0.0);
                ports.extend(sim.record_ports().into_iter().map(|p| (p.name, p.unit)));
            }
        }
        ChannelUnits { vehicle: ports, rig }
    }

    /// The SI unit of `channel`, where known.
    pub fn of_channel(&self, channel: &str) -> Option<&str> {
        if self.rig == Rig::Vehicle {
            return self.vehicle.get(channel).map(String::as_str);
        }
        Some(match channel.rsplit('.').next()? {
            "travel" | "x" | "y" | "z" | "lateral" | "longitudinal" | "rack" => "m",
            "Fx" | "Fy" | "Fz" | "force" | "rack_load" | "tie_rod_force" => "N",
            "Mx" | "My" | "Mz" | "sw_torque" | "assist_torque" => "N.m",
            "toe" | "camber" | "yaw" | "sw_angle" => "rad",
            _ => return None,
        })
    }

    /// Why `unit` cannot be `channel`'s (None when it can, or when either unit is not known).
    pub fn mismatch(&self, channel: &str, unit: &str) -> Option<String> {
        let (_, Some(si)) = to_si(unit)? else { return None };
        let expected = self.of_channel(channel)?;
        let (a, b) = (exponents(&si).ok()?, exponents(&normalise(expected)).ok()?);
        (a != b).then(|| format!("unit '{unit}' is {}, but {channel} is {} ({expected})", dimension_name(&si), dimension_name(expected)))
    }
}

/// Port-table notation in the FMU's (`N.m` → `N m`, `-` → dimensionless).
fn normalise(unit: &str) -> String {
    match unit {
        "-" | "" => "1".into(),
        u => u.replace("^", ""),
    }
}

/// The quantity a unit measures, in words.
fn dimension_name(unit: &str) -> String {
    let Ok(e) = exponents(&normalise(unit)) else { return format!("'{unit}'") };
    let known: [(&str, &str); 10] = [
        ("m", "a length"),
        ("N", "a force"),
        ("N.m", "a moment"),
        ("rad", "an angle"),
        ("s", "a time"),
        ("m/s", "a speed"),
        ("rad/s", "an angular rate"),
        ("m/s2", "an acceleration"),
        ("Pa", "a pressure"),
        ("1", "dimensionless"),
    ];
    known.iter().find(|(u, _)| exponents(&normalise(u)).ok() == Some(e)).map(|(_, d)| d.to_string()).unwrap_or_else(|| format!("in {unit}"))
}
