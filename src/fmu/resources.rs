//! The FMU's resources directory: what the binary builds its model from at fmi2Instantiate.
//!
//! `fmu.toml` names the model kind (vehicle, tire, corner, steering, chassis) and corner, and for a tyre where it
//! sits on its car (`[mounting]`); `vehicle.toml` is the full documented vehicle file (a tyre's: its own keys only),
//! `tire.tir` the tyre property file, `road.toml` (optional) the internal road as a manoeuvre's `[road]` table, with
//! the file it reads beside it (an OpenCRG road's data as `road.crg`).
//! The exporter writes these files and the binary reads the same bytes, so the GUID both derive agrees.

use crate::fmi::model::{CoSimModel, Variable};
use crate::fmu::error::FmuError;
use crate::fmu::guid;
use crate::fmu::subsystem_fmu::{Config, SubsystemFmu};
use crate::fmu::vehicle_fmu::VehicleFmu;
use crate::model::corner::Corner;
use crate::model::road::{RoadError, RoadSpec};
use crate::model::vehicle::Vehicle;
use crate::sim::error::SimError;
use crate::sim::subsystem::{chassis::Support, start_offsets, tire::Mounting, Kind, Neighbours};
use std::path::Path;

pub const CONFIG: &str = "fmu.toml";
pub const VEHICLE: &str = "vehicle.toml";
pub const TIRE: &str = "tire.tir";
pub const ROAD: &str = "road.toml";
pub const ROAD_CRG: &str = "road.crg";

/// A road for the resources: its `[road]` table and the files the table names, by those names.
#[derive(Debug, Clone)]
pub struct ResourceRoad {
    pub table: toml::Table,
    pub files: Vec<(String, Vec<u8>)>,
}

impl ResourceRoad {
    /// The road of a manoeuvre's `[road]` table, whose files are relative to `base_dir`: built once, so a road the
    /// FMU could not build is refused at export; an OpenCRG file is read to be bundled as `road.crg`.
    pub fn of(table: &toml::Table, base_dir: &Path) -> Result<Self, SimError> {
        let spec: RoadSpec = toml::Value::Table(table.clone()).try_into().map_err(SimError::RoadSpec)?;
        spec.build(base_dir)?;
        let mut road = ResourceRoad { table: table.clone(), files: Vec::new() };
        if let RoadSpec::Crg { file, .. } = &spec {
            let path = base_dir.join(file);
            let bytes = crate::input::read(&path).map_err(|e| SimError::Road(RoadError::Crg { path: path.clone(), message: e.to_string() }))?;
            road.table.insert("file".into(), toml::Value::String(ROAD_CRG.into()));
            road.files.push((ROAD_CRG.to_string(), bytes));
        }
        Ok(road)
    }
}

/// A table of `fmu.toml` that tells a subsystem of its neighbours (`[mounting]`, `[support]`), read and checked;
/// None when absent.
fn neighbour_table<T: serde::de::DeserializeOwned>(config: &toml::Table, name: &str, check: fn(&T) -> Result<(), String>) -> Result<Option<T>, FmuError> {
    let Some(value) = config.get(name) else { return Ok(None) };
    let table: T = value.clone().try_into().map_err(|e| resource(CONFIG, format!("[{name}]: {e}")))?;
    check(&table).map_err(|e| resource(CONFIG, e))?;
    Ok(Some(table))
}

/// The vehicle file of the keys `own` accepts (flattened keys, `wheelload params`'): the whole documented file
/// when it accepts every key, else the accepted keys alone (missing keys read as the embedded default's).
fn part_file(v: &mut Vehicle, own: &dyn Fn(&str) -> bool) -> Result<String, FmuError> {
    let whole = v.to_documented_toml();
    let table: toml::Table = whole.parse().map_err(|e| resource(VEHICLE, e))?;
    fn keep(t: &toml::Table, prefix: &str, own: &dyn Fn(&str) -> bool) -> toml::Table {
        let mut out = toml::Table::new();
        for (k, val) in t {
            let key = if prefix.is_empty() { k.clone() } else { format!("{prefix}.{k}") };
            match val {
                toml::Value::Table(sub) => {
                    let kept = keep(sub, &key, own);
                    if !kept.is_empty() {
                        out.insert(k.clone(), toml::Value::Table(kept));
                    }
                }
                _ if own(&key) => {
                    out.insert(k.clone(), val.clone());
                }
                _ => {}
            }
        }
        out
    }
    let part = keep(&table, "", own);
    if part == table {
        return Ok(whole);
    }
    toml::to_string(&part).map_err(|e| resource(VEHICLE, e))
}

/// The files of a vehicle FMU's resources, as (name, bytes).
#[derive(Clone)]
pub struct ResourceFiles(pub Vec<(String, Vec<u8>)>);

fn resource(name: &str, problem: impl std::fmt::Display) -> FmuError {
    FmuError::Resource { name: name.to_string(), problem: problem.to_string() }
}

impl ResourceFiles {
    pub fn for_vehicle(vehicle: &Vehicle, road: Option<&ResourceRoad>) -> Result<Self, FmuError> {
        Self::with_config(vehicle, road, &format!("kind = \"vehicle\"\nroad = {}\n", road.is_some()), &|_| true)
    }

    /// Resources of a subsystem FMU: the vehicle file, the tyre file and, for a tyre, its road; the configuration
    /// holds where the car's static equilibrium puts its states. A tyre's and the steering's vehicle file hold
    /// their own keys only (a tyre's configuration also where it sits on the car and what it carries there,
    /// `Mounting`); a corner and the chassis still read their neighbours' design data from the whole file
    /// (`Kind::needs_the_whole_vehicle_file`).
    pub fn for_subsystem(vehicle: &Vehicle, road: Option<&ResourceRoad>, kind: Kind, corner: Option<Corner>) -> Result<Self, FmuError> {
        let offsets = start_offsets(kind, corner, vehicle).map_err(|e| resource(CONFIG, e))?;
        let model = crate::sim::assembly::VehicleModel::new(vehicle, crate::sim::assembly::SteeringInput::Angle)?;
        let neighbours = Neighbours {
            mounting: match (kind, corner) {
                (Kind::Tire, Some(c)) => Some(Mounting::on(&model, c)),
                _ => None,
            },
            support: (kind == Kind::Chassis).then(|| Support::on(&model)),
        };
        Self::for_part(vehicle, road, kind, corner, offsets, neighbours)
    }

    /// Resources of a tyre FMU from its file alone, with no vehicle (a supplier's): upright on its nominal load.
    pub fn for_free_tyre(vehicle: &Vehicle, road: Option<&ResourceRoad>, corner: Corner) -> Result<Self, FmuError> {
        let model = crate::sim::assembly::VehicleModel::new(vehicle, crate::sim::assembly::SteeringInput::Angle)?;
        let tyre = crate::sim::subsystem::build(Kind::Tire, Some(corner), vehicle, Box::new(crate::model::road::FlatRoad), 0.0);
        let states = tyre.map_err(|e| resource(CONFIG, e))?.vehicle_states();
        let neighbours = Neighbours { mounting: Some(Mounting::free_standing(&model, corner)), support: None };
        Self::for_part(vehicle, road, Kind::Tire, Some(corner), vec![0.0; states.len()], neighbours)
    }

    fn for_part(
        vehicle: &Vehicle,
        road: Option<&ResourceRoad>,
        kind: Kind,
        corner: Option<Corner>,
        offsets: Vec<f64>,
        neighbours: Neighbours,
    ) -> Result<Self, FmuError> {
        let corner_line = corner.map(|c| format!("corner = \"{}\"\n", c.name())).unwrap_or_default();
        let road = if kind == Kind::Tire { road } else { None };
        let offsets = toml::Value::Array(offsets.into_iter().map(toml::Value::Float).collect());
        let table = |name: &str, t: Result<String, toml::ser::Error>| t.map(|t| format!("[{name}]\n{t}")).map_err(|e| resource(CONFIG, e));
        let mut tables = String::new();
        if let Some(m) = &neighbours.mounting {
            tables.push_str(&table("mounting", toml::to_string(m))?);
        }
        if let Some(s) = &neighbours.support {
            tables.push_str(&table("support", toml::to_string(s))?);
        }
        let own = |key: &str| kind.needs_the_whole_vehicle_file() || kind.exposes(key, corner);
        let config = format!("kind = \"{}\"\n{corner_line}start_offset = {offsets}\nroad = {}\n{tables}", kind.name(), road.is_some());
        Self::with_config(vehicle, road, &config, &own)
    }

    fn with_config(vehicle: &Vehicle, road: Option<&ResourceRoad>, config: &str, own: &dyn Fn(&str) -> bool) -> Result<Self, FmuError> {
        let mut v = vehicle.clone();
        v.params.tire.file = TIRE.to_string();
        let mut files = vec![
            (CONFIG.to_string(), format!("# wheelload FMU resources\n{config}").into_bytes()),
            (VEHICLE.to_string(), part_file(&mut v, own)?.into_bytes()),
            (TIRE.to_string(), vehicle.tire_text.clone().into_bytes()),
        ];
        if let Some(r) = road {
            files.push((ROAD.to_string(), toml::to_string(&r.table).map_err(|e| resource(ROAD, e))?.into_bytes()));
            files.extend(r.files.iter().cloned());
        }
        Ok(Self(files))
    }

    /// The same resources protected (`fmu::protect`): packed into one opaque file, the configuration naming the
    /// parameters the FMU exposes (`expose`, flattened keys); nothing else of them is an FMU variable.
    pub fn protected(&self, expose: &[String]) -> Result<Self, FmuError> {
        if self.get(ROAD_CRG).is_some() {
            return Err(resource(
                ROAD_CRG,
                "a road read from an OpenCRG file is not packed into a protected FMU; export the tyre with a road of its own kind or none",
            ));
        }
        let list = toml::Value::Array(expose.iter().map(|k| toml::Value::String(k.clone())).collect());
        let mut files = self.0.clone();
        for (_, bytes) in files.iter_mut().filter(|(n, _)| n == CONFIG) {
            // Before the tables (`[mounting]`), where a key belongs to the top level.
            let text = String::from_utf8(std::mem::take(bytes)).map_err(|_| resource(CONFIG, "not UTF-8"))?;
            let at = text.find("\n[").map_or(text.len(), |i| i + 1);
            *bytes = format!("{}expose = {list}\n{}", &text[..at], &text[at..]).into_bytes();
        }
        let packed = crate::fmu::protect::pack(&files).map_err(|e| resource(crate::fmu::protect::PACKED, e))?;
        Ok(Self(vec![(crate::fmu::protect::PACKED.to_string(), packed)]))
    }

    /// The files a protected FMU's packed resource holds (the files themselves otherwise).
    fn unpacked(&self) -> Result<std::borrow::Cow<'_, Self>, FmuError> {
        use crate::fmu::protect::{unpack, PACKED};
        match self.get(PACKED) {
            Some(bytes) => Ok(std::borrow::Cow::Owned(Self(unpack(bytes).map_err(|e| resource(PACKED, e))?))),
            None => Ok(std::borrow::Cow::Borrowed(self)),
        }
    }

    pub fn read(dir: &Path) -> Result<Self, FmuError> {
        let packed = dir.join(crate::fmu::protect::PACKED);
        if packed.is_file() {
            let bytes = std::fs::read(&packed).map_err(|cause| FmuError::Io { path: packed.clone(), cause })?;
            return Ok(Self(vec![(crate::fmu::protect::PACKED.to_string(), bytes)]));
        }
        let mut files = Vec::new();
        // In the order `with_config` writes them: the GUID is derived from the files in order.
        for name in [CONFIG, VEHICLE, TIRE, ROAD, ROAD_CRG] {
            let p = dir.join(name);
            match std::fs::read(&p) {
                Ok(b) => files.push((name.to_string(), b)),
                Err(_) if name == ROAD || name == ROAD_CRG => {}
                Err(cause) => return Err(FmuError::Io { path: p, cause }),
            }
        }
        Ok(Self(files))
    }

    /// Writes the files into `dir` (an FMU's `resources/` as an importer unpacks it).
    pub fn write_into(&self, dir: &Path) -> Result<(), FmuError> {
        for (name, bytes) in &self.0 {
            let p = dir.join(name);
            std::fs::write(&p, bytes).map_err(|cause| FmuError::Io { path: p, cause })?;
        }
        Ok(())
    }

    fn get(&self, name: &str) -> Option<&[u8]> {
        self.0.iter().find(|(n, _)| n == name).map(|(_, b)| b.as_slice())
    }

    fn text(&self, name: &str) -> Result<&str, FmuError> {
        let b = self.get(name).ok_or_else(|| resource(name, "missing"))?;
        std::str::from_utf8(b).map_err(|_| resource(name, "not UTF-8"))
    }

    /// Builds the model these files describe (unpacked first when protected). `dir` resolves relative paths (CRG
    /// road files).
    pub fn model(&self, dir: &Path) -> Result<Box<dyn CoSimModel>, FmuError> {
        self.unpacked()?.build(dir)
    }

    fn build(&self, dir: &Path) -> Result<Box<dyn CoSimModel>, FmuError> {
        let config: toml::Table = self.text(CONFIG)?.parse().map_err(|e| resource(CONFIG, e))?;
        let vehicle = Vehicle::from_parts(self.text(VEHICLE)?, &format!("resources {VEHICLE}"), self.text(TIRE)?, &format!("resources {TIRE}"))?;
        let road = match self.get(ROAD) {
            Some(_) => Some(self.text(ROAD)?.parse::<toml::Table>().map_err(|e| resource(ROAD, e))?),
            None => None,
        };
        let kind = config.get("kind").and_then(|k| k.as_str());
        if kind == Some("vehicle") {
            return Ok(Box::new(VehicleFmu::new(vehicle, road, dir)?));
        }
        let kind = kind.and_then(Kind::parse).ok_or_else(|| resource(CONFIG, format!("unknown model kind {kind:?}")))?;
        let corner = match config.get("corner").and_then(|c| c.as_str()) {
            Some(c) => Some(Corner::parse(c).ok_or_else(|| resource(CONFIG, format!("unknown corner {c:?}")))?),
            None => None,
        };
        let start_offset = match config.get("start_offset") {
            None => None,
            Some(v) => Some(
                v.as_array()
                    .and_then(|a| a.iter().map(|x| x.as_float().filter(|f| f.is_finite())).collect::<Option<Vec<f64>>>())
                    .ok_or_else(|| resource(CONFIG, "start_offset is not an array of finite numbers"))?,
            ),
        };
        let mounting = neighbour_table(&config, "mounting", Mounting::check)?;
        let support = neighbour_table(&config, "support", Support::check)?;
        let expose = match config.get("expose") {
            None => None,
            Some(v) => Some(
                v.as_array()
                    .and_then(|a| a.iter().map(|k| k.as_str().map(str::to_string)).collect::<Option<Vec<String>>>())
                    .ok_or_else(|| resource(CONFIG, "expose is not a list of parameter keys"))?,
            ),
        };
        Ok(Box::new(SubsystemFmu::new(kind, corner, vehicle, road, dir, Config { start_offset, neighbours: Neighbours { mounting, support }, expose })?))
    }

    /// The model kind named in `fmu.toml` ("vehicle" when unreadable).
    pub fn kind(&self) -> String {
        let Ok(files) = self.unpacked() else { return "vehicle".into() };
        files
            .text(CONFIG)
            .ok()
            .and_then(|t| t.parse::<toml::Table>().ok())
            .and_then(|c| c.get("kind").and_then(|k| k.as_str()).map(str::to_string))
            .unwrap_or_else(|| "vehicle".into())
    }

    /// The FMU's modelIdentifier, which names its library: `wheelload` for the full vehicle,
    /// `wheelload_<kind>[_<corner>]` for a subsystem (`wheelload_tire_FL`), so that a tool holding several FMUs at
    /// once (and Windows, which keys a loaded DLL by its name) tells their libraries apart.
    pub fn model_identifier(&self) -> String {
        let Ok(files) = self.unpacked() else { return "wheelload".into() };
        let config = files.text(CONFIG).ok().and_then(|t| t.parse::<toml::Table>().ok()).unwrap_or_default();
        let field = |k: &str| config.get(k).and_then(|v| v.as_str()).map(str::to_string);
        match (field("kind").filter(|k| k != "vehicle"), field("corner")) {
            (Some(kind), Some(corner)) => format!("wheelload_{kind}_{corner}"),
            (Some(kind), None) => format!("wheelload_{kind}"),
            (None, _) => "wheelload".into(),
        }
    }

    pub fn guid(&self, vars: &[Variable]) -> String {
        let files: Vec<(&str, &[u8])> = self.0.iter().map(|(n, b)| (n.as_str(), b.as_slice())).collect();
        guid::guid(vars, &files)
    }
}
