//! modelDescription.xml (FMI 2.0, co-simulation) generated from a model's variable table with quick-xml.
//!
//! What importers check (fmpy validation, see docs/fmi.md): units referenced by variables exist in
//! UnitDefinitions; parameters are fixed/tunable + exact with a start value; inputs have a start value and no
//! `initial`; outputs are `initial="calculated"` without start; ModelStructure lists every output in index
//! order in Outputs and InitialUnknowns; no empty `<Derivatives/>`.

use crate::fmi::abi::COSIMULATION_CAPABILITIES;
use crate::fmi::logging::LOG_CATEGORIES;
use crate::fmi::model::{Causality, VarType, Variability, Variable};
use crate::fmu::error::FmuError;
use crate::fmu::units;
use quick_xml::events::{BytesDecl, BytesEnd, BytesStart, Event};
use quick_xml::Writer;
use std::collections::BTreeSet;

/// What the XML says besides the variables.
pub struct Description<'a> {
    pub model_name: &'a str,
    pub model_identifier: &'a str,
    /// When the FMU was generated (xs:dateTime, UTC).
    pub generated: &'a str,
    pub description: &'a str,
    pub guid: &'a str,
    pub stop_time: f64,
    pub step_size: f64,
    /// The model follows input derivatives (`canInterpolateInputs`).
    pub can_interpolate_inputs: bool,
    /// Per output (variable order), the variable indices (0-based) of the inputs it depends on directly, each
    /// with its kind (`fmi::feedthrough`); None: not declared, every output depends on every input.
    pub dependencies: Option<&'a [crate::fmi::feedthrough::Dependencies]>,
}

fn attr_num(x: f64) -> String {
    format!("{x:?}")
}

pub(crate) type W = Writer<Vec<u8>>;

pub(crate) fn empty(w: &mut W, name: &str, attrs: &[(&str, String)]) -> Result<(), FmuError> {
    let mut e = BytesStart::new(name);
    for (k, v) in attrs {
        e.push_attribute((*k, v.as_str()));
    }
    w.write_event(Event::Empty(e)).map_err(FmuError::xml)
}

pub(crate) fn open(w: &mut W, name: &str, attrs: &[(&str, String)]) -> Result<(), FmuError> {
    let mut e = BytesStart::new(name);
    for (k, v) in attrs {
        e.push_attribute((*k, v.as_str()));
    }
    w.write_event(Event::Start(e)).map_err(FmuError::xml)
}

pub(crate) fn close(w: &mut W, name: &str) -> Result<(), FmuError> {
    w.write_event(Event::End(BytesEnd::new(name))).map_err(FmuError::xml)
}

pub fn write(d: &Description, vars: &[Variable]) -> Result<String, FmuError> {
    let mut w = Writer::new_with_indent(Vec::new(), b' ', 2);
    w.write_event(Event::Decl(BytesDecl::new("1.0", Some("UTF-8"), None))).map_err(FmuError::xml)?;
    open(
        &mut w,
        "fmiModelDescription",
        &[
            ("fmiVersion", "2.0".into()),
            ("modelName", d.model_name.into()),
            ("guid", d.guid.into()),
            ("description", d.description.into()),
            ("author", "wheelload".into()),
            ("version", env!("CARGO_PKG_VERSION").into()),
            ("generationTool", format!("wheelload {}", env!("CARGO_PKG_VERSION"))),
            ("generationDateAndTime", d.generated.into()),
            ("variableNamingConvention", "structured".into()),
            ("numberOfEventIndicators", "0".into()),
        ],
    )?;
    // The capabilities are the ones the FMI layer implements (one list, in `fmi::abi`).
    let mut caps: Vec<(&str, String)> = vec![("modelIdentifier", d.model_identifier.into())];
    caps.extend(COSIMULATION_CAPABILITIES.iter().map(|(k, v)| match *k {
        "canInterpolateInputs" => (*k, d.can_interpolate_inputs.to_string()),
        _ => (*k, v.to_string()),
    }));
    empty(&mut w, "CoSimulation", &caps)?;

    // Unit definitions: every unit a variable uses; angles get a deg display unit.
    let used: BTreeSet<&str> = vars.iter().map(|v| v.unit.as_str()).filter(|u| !u.is_empty()).collect();
    open(&mut w, "UnitDefinitions", &[])?;
    const NAMES: [&str; 8] = ["kg", "m", "s", "A", "K", "mol", "cd", "rad"];
    for u in &used {
        let e = units::exponents(u)?;
        open(&mut w, "Unit", &[("name", u.to_string())])?;
        let attrs: Vec<(&str, String)> = NAMES.iter().zip(e).filter(|(_, x)| *x != 0).map(|(n, x)| (*n, x.to_string())).collect();
        empty(&mut w, "BaseUnit", &attrs)?;
        if *u == "rad" {
            empty(&mut w, "DisplayUnit", &[("name", "deg".into()), ("factor", attr_num(180.0 / std::f64::consts::PI))])?;
        } else if *u == "rad/s" {
            empty(&mut w, "DisplayUnit", &[("name", "deg/s".into()), ("factor", attr_num(180.0 / std::f64::consts::PI))])?;
        }
        close(&mut w, "Unit")?;
    }
    close(&mut w, "UnitDefinitions")?;

    open(&mut w, "LogCategories", &[])?;
    for (name, doc) in LOG_CATEGORIES {
        empty(&mut w, "Category", &[("name", name.to_string()), ("description", doc.to_string())])?;
    }
    close(&mut w, "LogCategories")?;

    empty(&mut w, "DefaultExperiment", &[("startTime", "0.0".into()), ("stopTime", attr_num(d.stop_time)), ("stepSize", attr_num(d.step_size))])?;

    open(&mut w, "ModelVariables", &[])?;
    for (vr, v) in vars.iter().enumerate() {
        let (causality, variability, initial) = match (v.causality, v.variability) {
            (Causality::Parameter, Variability::Tunable) => ("parameter", "tunable", Some("exact")),
            (Causality::Parameter, _) => ("parameter", "fixed", Some("exact")),
            (Causality::Input, _) => ("input", "continuous", None),
            (Causality::Output, Variability::Discrete) => ("output", "discrete", Some("calculated")),
            (Causality::Output, _) => ("output", "continuous", Some("calculated")),
        };
        let variability = if v.var_type != VarType::Real && variability == "continuous" { "discrete" } else { variability };
        let mut attrs = vec![
            ("name", v.name.clone()),
            ("valueReference", vr.to_string()),
            ("description", v.description.clone()),
            ("causality", causality.into()),
            ("variability", variability.into()),
        ];
        if let Some(i) = initial {
            attrs.push(("initial", i.into()));
        }
        open(&mut w, "ScalarVariable", &attrs)?;
        let mut t: Vec<(&str, String)> = Vec::new();
        match v.var_type {
            VarType::Real => {
                if !v.unit.is_empty() {
                    t.push(("unit", v.unit.clone()));
                    if v.unit == "rad" || v.unit == "rad/s" {
                        t.push(("displayUnit", if v.unit == "rad" { "deg".into() } else { "deg/s".into() }));
                    }
                }
                if let Some(m) = v.min {
                    t.push(("min", attr_num(m)));
                }
                if let Some(m) = v.max {
                    t.push(("max", attr_num(m)));
                }
                if let Some(n) = v.nominal.filter(|n| *n > 0.0 && n.is_finite()) {
                    t.push(("nominal", attr_num(n)));
                }
                if let Some(s) = v.start {
                    t.push(("start", attr_num(s)));
                }
                empty(&mut w, "Real", &t)?;
            }
            VarType::Integer => {
                if let Some(m) = v.min {
                    t.push(("min", (m as i64).to_string()));
                }
                if let Some(m) = v.max {
                    t.push(("max", (m as i64).to_string()));
                }
                if let Some(s) = v.start {
                    t.push(("start", (s as i64).to_string()));
                }
                empty(&mut w, "Integer", &t)?;
            }
            VarType::Boolean => {
                if let Some(s) = v.start {
                    t.push(("start", if s != 0.0 { "true".into() } else { "false".into() }));
                }
                empty(&mut w, "Boolean", &t)?;
            }
        }
        close(&mut w, "ScalarVariable")?;
    }
    close(&mut w, "ModelVariables")?;

    open(&mut w, "ModelStructure", &[])?;
    let outputs: Vec<usize> = vars.iter().enumerate().filter(|(_, v)| v.causality == Causality::Output).map(|(i, _)| i + 1).collect();
    if !outputs.is_empty() {
        open(&mut w, "Outputs", &[])?;
        for (k, i) in outputs.iter().enumerate() {
            let mut attrs = vec![("index", i.to_string())];
            if let Some(on) = d.dependencies.map(|all| &all[k]) {
                attrs.push(("dependencies", on.iter().map(|(j, _)| (j + 1).to_string()).collect::<Vec<_>>().join(" ")));
                // FMI 2.0 §2.2.8, one kind per dependency; an empty list has none.
                if !on.is_empty() {
                    attrs.push(("dependenciesKind", on.iter().map(|(_, kind)| kind.fmi_name()).collect::<Vec<_>>().join(" ")));
                }
            }
            empty(&mut w, "Unknown", &attrs)?;
        }
        close(&mut w, "Outputs")?;
        open(&mut w, "InitialUnknowns", &[])?;
        for i in &outputs {
            empty(&mut w, "Unknown", &[("index", i.to_string())])?;
        }
        close(&mut w, "InitialUnknowns")?;
    }
    close(&mut w, "ModelStructure")?;
    close(&mut w, "fmiModelDescription")?;
    let mut s = String::from_utf8(w.into_inner()).map_err(FmuError::xml)?;
    s.push('\n');
    Ok(s)
}
