//! The vehicle file: every parameter of the full vehicle in one tree (TOML, SI), with the embedded default
//! C-segment car (docs/physics.md §3.1, §4.2, §5; each default is documented where it is declared).
//!
//! A vehicle file may contain only the keys that differ from the default. `wheelload params` prints the whole
//! default with its documentation. Unknown keys, wrong types and values outside their physical range are errors
//! that name the file and the key.

use crate::model::body::BodyParams;
use crate::model::driveline::DrivelineParams;
use crate::model::effects::EffectsParams;
use crate::model::steering::SteeringParams;
use crate::model::suspension::AxleParams;
use crate::model::tire::enveloping::EnvelopingParams;
use crate::params;
use crate::params::{ParamError, RelationError};
use std::path::{Path, PathBuf};

params! {
    /// Front and rear axle.
    pub struct Axles {
        front: AxleParams = AxleParams::default() => group("front axle corners (MacPherson strut, C-segment)"),
        rear: AxleParams = AxleParams::default_rear() => group("rear axle corners (twist beam, C-segment)"),
    }
}

params! {
    /// Tyres.
    pub struct TireParams {
        file: String = "default_tire.tir".to_string() => text("", 0.0, 0.0, "MF-Tyre/PAC2002 property file (.tir), relative to the vehicle file; the same tyre on all four corners, mirrored for the side"),
        rolling_radius_ratio: f64 = 1.0 => real("-", 0.5, 1.5, "scale on the effective rolling radius of the tyre file (calibration)"),
        vertical_damping_scale: f64 = 1.0 => real("-", 0.0, 10.0, "scale on the tyre file's vertical damping"),
        vertical_stiffness_scale: f64 = 1.0 => real("-", 0.3, 3.0, "scale on the tyre file's vertical stiffness (on its LCZ; calibration, e.g. a rig tyre at another pressure than the file's)"),
        low_speed: f64 = 1.0 => real("m/s", 0.05, 10.0, "speed below which slip damping is blended in (VXLOW idea of MF 6.1)"),
        low_speed_damping: f64 = 770.0 => real("Ns/m", 0.0, 1e5, "slip damping at standstill: force per slip velocity, fading to zero at low_speed"),
        enveloping: EnvelopingParams = EnvelopingParams::default() => group("effective road: tandem elliptical cams (MF-Swift, docs/physics.md §2.4)"),
    }
}

params! {
    /// Integration.
    pub struct SolverParams {
        step: f64 = 0.0025 => real("s", 1e-5, 0.01, "largest fixed integration step; the model divides it by the smallest whole number that keeps stiff effects (the ring carcass) stable"),
        order: f64 = 3.0 => real("-", 2.0, 4.0, "explicit Runge-Kutta method by its order: 2 (midpoint), 3 (Kutta), 4 (classical); as many evaluations per step"),
        static_equilibrium: bool = true => flag("", 0.0, 1.0, "start in static equilibrium with the first inputs; off: at the design state (wheels at design height under the lever-rule loads), as the split vehicle's subsystems start"),
    }
    check(|s: &Self| crate::sim::integrator::Method::from_order(s.order).map(|_| ()))
}

params! {
    /// A full vehicle.
    pub struct VehicleParams {
        name: String = "C-segment hatchback (wheelload default)".to_string() => text("", 0.0, 0.0, "vehicle name"),
        body: BodyParams = BodyParams::default() => group("sprung mass"),
        axle: Axles = Axles::default() => group("axles"),
        steering: SteeringParams = SteeringParams::default() => group("steering"),
        driveline: DrivelineParams = DrivelineParams::default() => group("driveline and brakes"),
        tire: TireParams = TireParams::default() => group("tyres"),
        effects: EffectsParams = EffectsParams::default() => group("effects: the thesis's key-link models, each switchable (`wheelload effects`)"),
        solver: SolverParams = SolverParams::default() => group("integration"),
    }
    check(|s: &Self| s.relations())
}

impl VehicleParams {
    fn relations(&self) -> Result<(), RelationError> {
        let body = &self.body;
        if body.cg_to_front_axle >= body.wheelbase {
            let e = RelationError::Order {
                key: "cg_to_front_axle".into(),
                value: body.cg_to_front_axle,
                must_be: "below",
                limit_key: "wheelbase".into(),
                limit: body.wheelbase,
                unit: "m",
            };
            return Err(e.within("body"));
        }
        params::Params::check(&self.solver).map_err(|e| e.within("solver"))?;
        self.axle.front.check().map_err(|e| e.within("axle.front"))?;
        self.axle.rear.check().map_err(|e| e.within("axle.rear"))?;
        params::Params::check(&self.effects).map_err(|e| e.within("effects"))
    }
}

/// The embedded default tyre file (a PAC2002 file of our own; see its header).
pub const DEFAULT_TIRE: &str = include_str!("../../vehicles/default_tire.tir");
/// The embedded default vehicle file (documented TOML, generated from the parameter table and checked by a test).
pub const DEFAULT_VEHICLE: &str = include_str!("../../vehicles/default.toml");

/// What can be wrong with a vehicle file or a change to it; each names the file, key or path, and keeps what it
/// wraps as its source (`crate::error::chain` prints them on one line).
#[derive(Debug, thiserror::Error)]
pub enum VehicleError {
    #[error("{}: cannot read vehicle file", path.display())]
    Read { path: PathBuf, source: std::io::Error },
    #[error("{file}")]
    Toml { file: String, source: toml::de::Error },
    /// Something wrong inside the named file.
    #[error("{file}")]
    In { file: String, source: Box<VehicleError> },
    #[error("tire.file: {}", path.display())]
    TireRead { path: PathBuf, source: std::io::Error },
    #[error("tire.file: tyre file {} not found", .0.display())]
    TireMissing(PathBuf),
    #[error("--set {0}: expected key=value")]
    Assignment(String),
    #[error("--set {key}: '{value}' is not a number")]
    NotANumber { key: String, value: String },
    #[error(transparent)]
    Param(#[from] ParamError),
}

/// A vehicle ready to build: parameters plus the tyre property text they refer to.
#[derive(Debug, Clone)]
pub struct Vehicle {
    pub params: VehicleParams,
    pub tire_text: String,
    /// Where the tyre text came from (for messages).
    pub tire_source: String,
    /// Directory of the vehicle file (resolves relative paths), None for the embedded default.
    pub base_dir: Option<PathBuf>,
    /// The vehicle file it was read from (for messages), None for the embedded default.
    pub source: Option<String>,
}

impl Vehicle {
    /// The embedded default C-segment car.
    pub fn default_car() -> Self {
        Self {
            params: VehicleParams::default(),
            tire_text: DEFAULT_TIRE.to_string(),
            tire_source: "embedded default_tire.tir".into(),
            base_dir: None,
            source: None,
        }
    }

    /// Reads a vehicle file; the error names the file and the key.
    pub fn load(path: &Path) -> Result<Self, VehicleError> {
        let text = crate::input::read_to_string(path).map_err(|source| VehicleError::Read { path: path.to_path_buf(), source })?;
        let base = path.parent().map(Path::to_path_buf).unwrap_or_default();
        Self::from_toml_str(&text, &path.display().to_string(), Some(base))
    }

    pub fn from_toml_str(text: &str, source: &str, base_dir: Option<PathBuf>) -> Result<Self, VehicleError> {
        let mut v = Self::parse_params(text, source, base_dir)?;
        v.reload_tire().map_err(|e| VehicleError::In { file: source.to_string(), source: Box::new(e) })?;
        Ok(v)
    }

    /// A vehicle whose tyre text is already at hand (e.g. both read from an FMU's resources).
    pub fn from_parts(text: &str, source: &str, tire_text: &str, tire_source: &str) -> Result<Self, VehicleError> {
        let mut v = Self::parse_params(text, source, None)?;
        v.tire_text = tire_text.to_string();
        v.tire_source = tire_source.to_string();
        Ok(v)
    }

    fn parse_params(text: &str, source: &str, base_dir: Option<PathBuf>) -> Result<Self, VehicleError> {
        let table: toml::Table = text.parse().map_err(|e| VehicleError::Toml { file: source.to_string(), source: e })?;
        let mut params = VehicleParams::default();
        params::from_toml(&mut params, &table).map_err(|e| VehicleError::In { file: source.to_string(), source: Box::new(e.into()) })?;
        Ok(Self { params, tire_text: String::new(), tire_source: String::new(), base_dir, source: Some(source.to_string()) })
    }

    /// Reads the tyre file named by `tire.file` (the embedded default when it is the default name and no file
    /// of that name exists next to the vehicle file).
    pub fn reload_tire(&mut self) -> Result<(), VehicleError> {
        let name = self.params.tire.file.clone();
        let candidate = self.base_dir.as_ref().map(|d| d.join(&name)).unwrap_or_else(|| PathBuf::from(&name));
        if candidate.is_file() {
            self.tire_text = crate::input::read_to_string(&candidate).map_err(|source| VehicleError::TireRead { path: candidate.clone(), source })?;
            self.tire_source = candidate.display().to_string();
        } else if name == TireParams::default().file {
            self.tire_text = DEFAULT_TIRE.to_string();
            self.tire_source = "embedded default_tire.tir".into();
        } else {
            return Err(VehicleError::TireMissing(candidate));
        }
        Ok(())
    }

    /// Applies `key=value` overrides (the CLI's `--set`).
    pub fn set(&mut self, assignment: &str) -> Result<(), VehicleError> {
        self.set_all(&[assignment])
    }

    /// Applies `KEY=VALUE` assignments together: each within its bounds, then the relations between parameters
    /// checked once for all, so the order does not matter (two frictions raised together pass whatever their
    /// order); on any error the vehicle is left as it was.
    pub fn set_all<S: AsRef<str>>(&mut self, assignments: &[S]) -> Result<(), VehicleError> {
        let before = self.params.clone();
        let result = (|| {
            for a in assignments {
                self.assign(a.as_ref())?;
            }
            params::Params::check(&self.params).map_err(|e| VehicleError::from(ParamError::Relation(e)))
        })();
        if result.is_err() {
            self.params = before;
        }
        result
    }

    /// One assignment within its bounds, the relations unchecked (`set_all`).
    fn assign(&mut self, assignment: &str) -> Result<(), VehicleError> {
        let (k, v) = assignment.split_once('=').ok_or_else(|| VehicleError::Assignment(assignment.to_string()))?;
        let (k, v) = (k.trim(), v.trim());
        if k == "tire.file" || k == "name" {
            params::set_text(&mut self.params, k, v)?;
            return if k == "tire.file" { self.reload_tire() } else { Ok(()) };
        }
        let x: f64 = match v {
            "true" => 1.0,
            "false" => 0.0,
            _ => v.parse().map_err(|_| VehicleError::NotANumber { key: k.to_string(), value: v.to_string() })?,
        };
        params::assign_flat(&mut self.params, k, x)?;
        Ok(())
    }

    /// Sets one real parameter, switch (0/1) or table element (`key[i]`) by its key; the error names the key and
    /// its bounds.
    pub fn set_value(&mut self, key: &str, value: f64) -> Result<(), ParamError> {
        params::set_flat(&mut self.params, key, value)
    }

    /// Switches the named effect on at `amplitude` (checked against the amplitude's bounds).
    pub fn set_effect(&mut self, name: &str, amplitude: f64) -> Result<(), ParamError> {
        self.set_value(&format!("effects.{name}.enabled"), 1.0)?;
        self.set_value(&format!("effects.{name}.amplitude"), amplitude)
    }

    /// Switches the named effect off.
    pub fn disable_effect(&mut self, name: &str) -> Result<(), ParamError> {
        self.set_value(&format!("effects.{name}.enabled"), 0.0)
    }

    /// Whether the named effect is switched on (false for an unknown name).
    pub fn effect_enabled(&self, name: &str) -> bool {
        self.params.effects.switch_of(name).is_some_and(|s| s.enabled)
    }

    /// The documented TOML of these parameters.
    pub fn to_documented_toml(&mut self) -> String {
        params::to_documented_toml(
            &mut self.params,
            "wheelload vehicle file. SI units; ISO 8855 axes (x forward, y left, z up); travel jounce +.\n\
             Every key is optional: a missing key keeps the default shown here.\n\
             Defaults: a plausible C-segment hatchback (~1490 kg, FWD, MacPherson front, twist-beam rear) from the\n\
             reference set of the shared physics notes: masses, rates, dampers, bump stop and inertias §3.1, K&C\n\
             gradients and compliances §4.2, steering §5; tyre 205/55 R16 in default_tire.tir (its header gives\n\
             the source of every coefficient). Effects are off by default (`wheelload effects`).",
        )
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn any_name_survives_a_round_trip_through_the_written_vehicle_file() {
        for name in ["Golf\u{a0}VIII", "Citroën \"C4\" \\ 1.2", "車 — 試作\t1"] {
            let mut v = Vehicle::default_car();
            v.params.name = name.to_string();
            let text = v.to_documented_toml();
            let back = Vehicle::from_toml_str(&text, "round trip", None).unwrap_or_else(|e| panic!("{name:?}: {e}"));
            assert_eq!(back.params.name, name);
        }
    }

    #[test]
    fn a_relation_names_its_keys_from_the_top_of_the_tree() {
        let mut v = Vehicle::default_car();
        let limit = v.params.axle.rear.unsprung_mass;
        let e = v.set_value("axle.rear.wheel_mass", limit + 1.0).unwrap_err();
        let expected = RelationError::Order {
            key: "axle.rear.wheel_mass".into(),
            value: limit + 1.0,
            must_be: "at most",
            limit_key: "axle.rear.unsprung_mass".into(),
            limit,
            unit: "kg",
        };
        assert_eq!(e, ParamError::Relation(expected));
        assert_eq!(v.params.axle.rear.wheel_mass, Vehicle::default_car().params.axle.rear.wheel_mass, "a refused value is not kept");
        let e = v.set_value("effects.kingpin_friction.lugre.coulomb", 1e4).unwrap_err();
        assert!(
            matches!(&e, ParamError::Relation(RelationError::Order { key, limit_key, .. })
            if key == "effects.kingpin_friction.lugre.coulomb" && limit_key == "effects.kingpin_friction.lugre.stiction"),
            "{e}"
        );
        assert!(!e.to_string().contains("  "), "no unit, no gap: {e}");
    }
}
