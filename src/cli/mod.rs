//! Command implementations behind `src/main.rs`: each returns an error message for the user, never panics,
//! and writes no partial output.

pub mod close_loop;
pub mod error;
pub mod export;
pub mod fit;
pub mod rig;
pub mod simulate;
pub mod study;
pub mod sweep;

pub use error::CliError;

use crate::model::vehicle::Vehicle;
use std::path::Path;

/// The vehicle a command works on: a file or the embedded default, with `--set` overrides.
pub fn load_vehicle(path: Option<&Path>, sets: &[String]) -> Result<Vehicle, CliError> {
    let mut v = match path {
        Some(p) => Vehicle::load(p)?,
        None => Vehicle::default_car(),
    };
    v.set_all(sets)?;
    Ok(v)
}

/// What the tyre file holds that the model does not use (printed so nothing is silently ignored).
pub fn tire_notes(v: &Vehicle) -> Result<Vec<String>, CliError> {
    crate::model::tire::magic_formula::MagicFormula::from_tir_str(&v.tire_text, &v.tire_source).map(|(_, notes)| notes).map_err(CliError::from)
}

/// `wheelload params`: the vehicle's parameters as a documented file. The model is built from them first, so a
/// vehicle that cannot run (its tyre file, an overload) is refused here rather than at the first run.
pub fn params(path: Option<&Path>) -> Result<(), CliError> {
    let mut v = load_vehicle(path, &[])?;
    let model = crate::sim::assembly::VehicleModel::new(&v, crate::sim::assembly::SteeringInput::Angle)?;
    for note in &model.tire_notes {
        eprintln!("note: {}: {note}", v.tire_source);
    }
    print!("{}", v.to_documented_toml());
    Ok(())
}

/// `wheelload diagnose`: which effect of the catalogue the model lacks, for an experiment.
pub fn diagnose(experiment: &Path, json: Option<&Path>) -> Result<(), CliError> {
    let exp = crate::analysis::experiment::load(experiment)?;
    let spinner = crate::progress::Spinner::start(&format!("diagnose {}", experiment.display()), true);
    let d = crate::analysis::diagnose::diagnose_reporting(&exp, &|s| spinner.stage(s))?;
    drop(spinner);
    print!("{}", crate::analysis::diagnose::report(&d));
    if let Some(j) = json {
        let text = serde_json::to_string_pretty(&d)?;
        crate::sim::record::write_atomic(j, text.as_bytes())?;
    }
    Ok(())
}

/// `wheelload effects`: the catalogue, with each effect's keys.
pub fn effects() -> Result<(), CliError> {
    use crate::model::effects::{Component, CATALOGUE};
    let mut p = crate::model::vehicle::VehicleParams::default();
    let flat = crate::params::flatten(&mut p);
    for e in CATALOGUE {
        println!("{}\n  models:    {}\n  thesis:    {}\n  signature: {}\n  rig:       {}", e.name, e.models, e.thesis, e.signature, e.isolated_by);
        let parts: Vec<&str> = e
            .acts_in
            .iter()
            .map(|c| match c {
                Component::Corner => "corner",
                Component::Steering => "steering",
                Component::Tire => "tyre",
            })
            .collect();
        let split = if e.split { "" } else { " (full-vehicle FMU only)" };
        println!("  acts in:   {}{split}", parts.join(", "));
        if let Some(s) = e.screening {
            let rigs: Vec<&str> = s.revealed_by.iter().map(|r| r.name()).collect();
            println!("  diagnosed: from {} records", rigs.join(", "));
            if !s.shape.is_empty() {
                let shape: Vec<String> = s.shape.iter().map(|k| format!("{}{k}", e.prefix())).collect();
                println!("  shape:     {} (free them in a refit with --free)", shape.join(", "));
            }
        }
        let prefix = e.prefix();
        let keys: Vec<String> = flat.iter().filter(|f| f.key.starts_with(&prefix)).map(|f| format!("{} = {} {}", f.key, f.value, f.meta.unit)).collect();
        println!("  keys:      {}\n", keys.join("\n             "));
    }
    println!("Switch one on in a vehicle file ([effects.NAME] enabled = true), with --set effects.NAME.enabled=true,");
    println!("or as the FMU parameter effects.NAME.enabled. Amplitude 0 gives exactly the model without the effect.");
    Ok(())
}

pub fn maneuvers(show: Option<&str>) -> Result<(), CliError> {
    let list = crate::sim::maneuver::builtin();
    match show {
        Some(name) => {
            let (_, text) = list.iter().find(|(n, _)| *n == name).ok_or_else(|| format!("no built-in manoeuvre '{name}' (see `wheelload maneuvers`)"))?;
            print!("{text}");
        }
        None => {
            for (name, text) in &list {
                let m = crate::sim::maneuver::Maneuver::from_toml(text, name)?;
                println!("{name:<22} {}", m.description);
            }
            println!("\n`wheelload maneuvers NAME` prints one as a file to copy and change.");
        }
    }
    Ok(())
}
