//! `wheelload export`: the full vehicle as an FMI 2.0 co-simulation FMU; with `--subsystem`, one subsystem
//! (tire, corner, steering, chassis) per FMU; with `--split`, all ten and an SSP that reconnects them.

use super::CliError;
use crate::fmu::binaries::{self, Binaries};
use crate::fmu::package;
use crate::fmu::resources::{ResourceFiles, ResourceRoad};
use crate::fmu::ssp;
use crate::model::corner::Corner;
use crate::model::vehicle::Vehicle;
use crate::sim::assembly::{SteeringInput, VehicleModel};
use crate::sim::maneuver;
use crate::sim::subsystem::{split_members, Kind};
use std::path::{Path, PathBuf};

pub struct Args<'a> {
    pub vehicle: Option<&'a Path>,
    pub set: &'a [String],
    /// A manoeuvre (built-in name or file) whose road goes into the FMU's resources.
    pub road_from: Option<&'a str>,
    pub subsystem: Option<&'a str>,
    pub corners: &'a [String],
    /// A tyre file for `--subsystem tire` (without a vehicle file: a tyre on its own).
    pub tire: Option<&'a Path>,
    /// `--protect`, with the keys `--expose` names (empty: the calibration scales).
    pub protect: Option<&'a [String]>,
    pub split: bool,
    pub out: &'a Path,
    pub json: Option<&'a Path>,
}

pub fn run(a: &Args) -> Result<(), CliError> {
    let (fmus, ssp) = export(a)?;
    let Some(j) = a.json else { return Ok(()) };
    let list: Vec<_> = fmus.iter().map(|e| serde_json::json!({ "path": e.path, "guid": e.guid, "variables": e.n_variables })).collect();
    let text = serde_json::to_string_pretty(&serde_json::json!({ "fmus": list, "ssp": ssp }))?;
    crate::sim::record::write_atomic(j, text.as_bytes()).map_err(CliError::from)
}

/// Writes what the arguments ask for; returns the FMUs written and the SSP, if any.
fn export(a: &Args) -> Result<(Vec<package::Exported>, Option<PathBuf>), CliError> {
    let mut vehicle = super::load_vehicle(a.vehicle, a.set)?;
    // A tyre on its own: no car's data, nothing of a car in the FMU (`Mounting::free_standing`).
    let free_tyre = a.tire.is_some() && a.vehicle.is_none();
    if a.protect.is_some() && a.subsystem.is_none() {
        return Err("--protect: only with --subsystem (the full vehicle and the split are exported unprotected)".to_string().into());
    }
    if let Some(tir) = a.tire {
        if a.subsystem != Some("tire") {
            return Err("--tire: only with --subsystem tire (a vehicle's tyre is the file its tire.file names)".to_string().into());
        }
        vehicle.tire_text = crate::input::read_to_string(tir).map_err(CliError::file(tir))?;
        vehicle.tire_source = tir.display().to_string();
    }
    // Built once from the user's files, so what the FMU would refuse is named with them (not with its resources).
    VehicleModel::new(&vehicle, SteeringInput::Angle)?;
    let road = match a.road_from {
        None => None,
        Some(name) => {
            let (m, base) = maneuver::load(name)?;
            let table = m.road.as_ref().ok_or_else(|| format!("manoeuvre '{}' has no [road] table", m.name))?;
            Some(ResourceRoad::of(table, &base).map_err(|e| CliError::RoadFrom { maneuver: name.to_string(), cause: Box::new(e) })?)
        }
    };
    let libraries = &binaries::find()?;
    for note in libraries.notes() {
        eprintln!("note: {note}");
    }
    if a.split {
        let (fmus, ssp) = split(&vehicle, road.as_ref(), libraries, a.out)?;
        return Ok((fmus, Some(ssp)));
    }
    let Some(kind) = a.subsystem else {
        let files = ResourceFiles::for_vehicle(&vehicle, road.as_ref())?;
        let desc = format!("{}: full-vehicle wheel-centre loads (wheelload)", vehicle.params.name);
        let e = package::write_fmu(&files, "wheelload", &desc, vehicle.params.solver.step, libraries, a.out)?;
        println!("FMU written: {} ({} variables, GUID {}; {})", e.path.display(), e.n_variables, e.guid, libraries.summary());
        return Ok((vec![e], None));
    };
    let kind = Kind::parse(kind).ok_or_else(|| format!("--subsystem {kind}: one of tire, corner, steering, chassis"))?;
    let corners: Vec<Option<Corner>> = if !kind.per_corner() {
        if !a.corners.is_empty() {
            return Err(format!("--corner: the {} subsystem is not per wheel", kind.name()).into());
        }
        vec![None]
    } else if a.corners.is_empty() {
        Corner::ALL.map(Some).to_vec()
    } else {
        a.corners.iter().map(|c| Corner::parse(c).map(Some).ok_or_else(|| format!("--corner {c}: one of FL, FR, RL, RR"))).collect::<Result<_, _>>()?
    };
    let write = |c: Option<Corner>, out: &Path| {
        let files = match (free_tyre, c) {
            (true, Some(c)) => ResourceFiles::for_free_tyre(&vehicle, road.as_ref(), c)?,
            _ => ResourceFiles::for_subsystem(&vehicle, road.as_ref(), kind, c)?,
        };
        let files = match a.protect {
            Some(asked) => files.protected(&exposed(&vehicle, kind, c, asked)?)?,
            None => files,
        };
        let owner = match (free_tyre, a.tire.and_then(|t| t.file_stem())) {
            (true, Some(stem)) => stem.to_string_lossy().into_owned(),
            _ => vehicle.params.name.clone(),
        };
        write_files(&files, &owner, kind, c, libraries, out)
    };
    if corners.len() == 1 {
        let e = write(corners[0], a.out)?;
        println!("FMU written: {} ({} variables, GUID {}; {})", e.path.display(), e.n_variables, e.guid, libraries.summary());
        return Ok((vec![e], None));
    }
    crate::output::create_dir_all(a.out).map_err(CliError::file(a.out))?;
    let mut out = Vec::new();
    for c in corners {
        let path = a.out.join(format!("{}.fmu", kind.instance(c)));
        let e = write(c, &path)?;
        println!("FMU written: {} ({} variables; {})", e.path.display(), e.n_variables, libraries.summary());
        out.push(e);
    }
    Ok((out, None))
}

pub fn write_member(
    vehicle: &Vehicle,
    road: Option<&ResourceRoad>,
    kind: Kind,
    corner: Option<Corner>,
    libraries: &Binaries,
    out: &Path,
) -> Result<package::Exported, CliError> {
    write_files(&ResourceFiles::for_subsystem(vehicle, road, kind, corner)?, &vehicle.params.name, kind, corner, libraries, out)
}

/// A subsystem FMU of these resources, described as `owner`'s (the vehicle's name, or a supplier tyre's file).
fn write_files(
    files: &ResourceFiles,
    owner: &str,
    kind: Kind,
    corner: Option<Corner>,
    libraries: &Binaries,
    out: &Path,
) -> Result<package::Exported, CliError> {
    let which = corner.map(|c| format!(" {}", c.name())).unwrap_or_default();
    let desc = format!("{owner}: {}{which} subsystem (wheelload)", kind.name());
    Ok(package::write_fmu(files, "wheelload", &desc, 0.001, libraries, out)?)
}

/// The parameters a protected FMU of `kind` exposes: those `asked` (each one of the subsystem's), or by default
/// its calibration scales (keys ending in `_scale` or `_ratio`, effect amplitudes).
fn exposed(vehicle: &Vehicle, kind: Kind, corner: Option<Corner>, asked: &[String]) -> Result<Vec<String>, CliError> {
    let own: Vec<String> = crate::params::flatten(&mut vehicle.params.clone()).into_iter().map(|f| f.key).filter(|k| kind.exposes(k, corner)).collect();
    if asked.is_empty() {
        return Ok(own.into_iter().filter(|k| k.ends_with("_scale") || k.ends_with("_ratio") || k.ends_with(".amplitude")).collect());
    }
    for key in asked {
        if !own.contains(key) {
            return Err(format!("--expose {key}: not a parameter of the {} subsystem (its parameters: {})", kind.name(), own.join(", ")).into());
        }
    }
    Ok(asked.to_vec())
}

/// All subsystems into `dir`, and `dir/wheelload_split.ssp` holding them, the connections and the parameters.
pub fn split(vehicle: &Vehicle, road: Option<&ResourceRoad>, libraries: &Binaries, dir: &Path) -> Result<(Vec<package::Exported>, PathBuf), CliError> {
    let mut exported = Vec::new();
    crate::output::create_dir_all(dir).map_err(CliError::file(dir))?;
    let mut components = Vec::new();
    for (kind, corner) in split_members() {
        let name = kind.instance(corner);
        let path = dir.join(format!("{name}.fmu"));
        let e = write_member(vehicle, road, kind, corner, libraries, &path)?;
        let fmu = crate::output::read_back(&path).map_err(CliError::file(&path))?;
        println!("FMU written: {} ({} variables)", e.path.display(), e.n_variables);
        components.push(ssp::Component { name, fmu, vars: e.variables.clone() });
        exported.push(e);
    }
    let outputs: Vec<String> = Corner::ALL.iter().flat_map(|c| ["Fx", "Fy", "Fz", "Mx", "My", "Mz"].map(|q| format!("wheel.{}.{q}", c.name()))).collect();
    let ssd = ssp::system_structure("wheelload_split", &components, &outputs, 10.0)?;
    let ssv = ssp::parameter_values(&components, &[])?;
    let out = dir.join("wheelload_split.ssp");
    ssp::write_ssp(&out, &ssd, &ssv, &components)?;
    println!("SSP written: {} ({} components; {})", out.display(), components.len(), libraries.summary());
    Ok((exported, out))
}
