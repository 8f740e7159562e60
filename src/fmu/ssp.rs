//! SSP 1.0 packaging of a split vehicle: `SystemStructure.ssd` (the components, their connectors and the
//! connections derived from port names by `sim::subsystem::connections`), a parameter set
//! `resources/parameters.ssv` bound at the system (names `<component>.<parameter>`, only Real parameters: fmpy
//! 0.3 reads every .ssv value as a string and would set a Boolean "false" to true), and the FMUs under
//! `resources/`. fmpy's `simulate_ssp` validates the SSD against the SSP 1.0 schema and does not apply
//! parameter bindings itself: pass `read_ssv(ssp, 'resources/parameters.ssv')` as its `parameter_set`.

use crate::fmi::model::{Causality, VarType, Variable};
use crate::fmu::error::FmuError;
use crate::fmu::model_description::{close, empty, open, W};
use crate::fmu::package::write_zip_atomic;
use crate::sim::subsystem::connections;
use quick_xml::events::{BytesDecl, Event};
use quick_xml::Writer;
use std::path::Path;

const NS_SSD: &str = "http://ssp-standard.org/SSP1/SystemStructureDescription";
const NS_SSC: &str = "http://ssp-standard.org/SSP1/SystemStructureCommon";
const NS_SSV: &str = "http://ssp-standard.org/SSP1/SystemStructureParameterValues";
pub const PARAMETERS: &str = "resources/parameters.ssv";

/// One component of the system: its instance name, its FMU bytes and variables.
pub struct Component {
    pub name: String,
    pub fmu: Vec<u8>,
    pub vars: Vec<Variable>,
}

impl Component {
    fn source(&self) -> String {
        format!("resources/{}.fmu", self.name)
    }
    fn names(&self, c: Causality) -> Vec<String> {
        self.vars.iter().filter(|v| v.causality == c).map(|v| v.name.clone()).collect()
    }
}

fn connector(w: &mut W, name: &str, kind: &str, unit: &str) -> Result<(), FmuError> {
    open(w, "ssd:Connector", &[("name", name.to_string()), ("kind", kind.to_string())])?;
    let attrs: Vec<(&str, String)> = if unit.is_empty() { vec![] } else { vec![("unit", unit.to_string())] };
    empty(w, "ssc:Real", &attrs)?;
    close(w, "ssd:Connector")
}

/// SystemStructure.ssd for the components; `outputs` are component outputs also exposed by the system.
pub fn system_structure(name: &str, components: &[Component], outputs: &[String], stop_time: f64) -> Result<String, FmuError> {
    let table: Vec<(String, Vec<String>, Vec<String>)> =
        components.iter().map(|c| (c.name.clone(), c.names(Causality::Input), c.names(Causality::Output))).collect();
    let conns = connections(&table)?;
    let unit_of = |n: &str| components.iter().flat_map(|c| c.vars.iter()).find(|v| v.name == n).map(|v| v.unit.clone()).unwrap_or_default();
    let mut system_inputs: Vec<String> = Vec::new();
    for ((from, n), _) in &conns {
        if from.is_none() && !system_inputs.contains(n) {
            system_inputs.push(n.clone());
        }
    }
    let mut w = Writer::new_with_indent(Vec::new(), b' ', 2);
    w.write_event(Event::Decl(BytesDecl::new("1.0", Some("UTF-8"), None))).map_err(FmuError::xml)?;
    open(
        &mut w,
        "ssd:SystemStructureDescription",
        &[("version", "1.0".into()), ("name", name.into()), ("xmlns:ssd", NS_SSD.into()), ("xmlns:ssc", NS_SSC.into()), ("xmlns:ssv", NS_SSV.into())],
    )?;
    open(&mut w, "ssd:System", &[("name", "vehicle".into())])?;
    open(&mut w, "ssd:Connectors", &[])?;
    for n in &system_inputs {
        connector(&mut w, n, "input", &unit_of(n))?;
    }
    for n in outputs {
        connector(&mut w, n, "output", &unit_of(n))?;
    }
    close(&mut w, "ssd:Connectors")?;
    open(&mut w, "ssd:ParameterBindings", &[])?;
    empty(&mut w, "ssd:ParameterBinding", &[("source", PARAMETERS.into())])?;
    close(&mut w, "ssd:ParameterBindings")?;
    open(&mut w, "ssd:Elements", &[])?;
    for c in components {
        open(&mut w, "ssd:Component", &[("name", c.name.clone()), ("type", "application/x-fmu-sharedlibrary".into()), ("source", c.source())])?;
        open(&mut w, "ssd:Connectors", &[])?;
        for v in c.vars.iter().filter(|v| v.causality != Causality::Parameter) {
            connector(&mut w, &v.name, if v.causality == Causality::Input { "input" } else { "output" }, &v.unit)?;
        }
        close(&mut w, "ssd:Connectors")?;
        close(&mut w, "ssd:Component")?;
    }
    close(&mut w, "ssd:Elements")?;
    open(&mut w, "ssd:Connections", &[])?;
    for ((from, out), (to, inp)) in &conns {
        let mut attrs: Vec<(&str, String)> = Vec::new();
        if let Some(f) = from {
            attrs.push(("startElement", f.clone()));
        }
        attrs.extend([("startConnector", out.clone()), ("endElement", to.clone()), ("endConnector", inp.clone())]);
        empty(&mut w, "ssd:Connection", &attrs)?;
    }
    for n in outputs {
        let src = table.iter().find(|(_, _, outs)| outs.contains(n)).ok_or_else(|| FmuError::NoSystemOutput { name: n.clone() })?;
        empty(&mut w, "ssd:Connection", &[("startElement", src.0.clone()), ("startConnector", n.clone()), ("endConnector", n.clone())])?;
    }
    close(&mut w, "ssd:Connections")?;
    close(&mut w, "ssd:System")?;
    empty(&mut w, "ssd:DefaultExperiment", &[("startTime", "0".into()), ("stopTime", format!("{stop_time:?}"))])?;
    close(&mut w, "ssd:SystemStructureDescription")?;
    String::from_utf8(w.into_inner()).map_err(FmuError::xml)
}

/// The parameter set: every Real parameter of every component at its start value, plus `overrides`
/// (`(component, parameter, value)`).
pub fn parameter_values(components: &[Component], overrides: &[(String, String, f64)]) -> Result<String, FmuError> {
    let mut w = Writer::new_with_indent(Vec::new(), b' ', 2);
    w.write_event(Event::Decl(BytesDecl::new("1.0", Some("UTF-8"), None))).map_err(FmuError::xml)?;
    open(&mut w, "ssv:ParameterSet", &[("version", "1.0".into()), ("name", "parameters".into()), ("xmlns:ssv", NS_SSV.into())])?;
    open(&mut w, "ssv:Parameters", &[])?;
    for c in components {
        for v in c.vars.iter().filter(|v| v.causality == Causality::Parameter && v.var_type == VarType::Real) {
            let value = overrides.iter().find(|(i, p, _)| *i == c.name && *p == v.name).map(|o| o.2).or(v.start).unwrap_or(0.0);
            open(&mut w, "ssv:Parameter", &[("name", format!("{}.{}", c.name, v.name))])?;
            let mut attrs = vec![("value", format!("{value:?}"))];
            if !v.unit.is_empty() {
                attrs.push(("unit", v.unit.clone()));
            }
            empty(&mut w, "ssv:Real", &attrs)?;
            close(&mut w, "ssv:Parameter")?;
        }
    }
    close(&mut w, "ssv:Parameters")?;
    close(&mut w, "ssv:ParameterSet")?;
    String::from_utf8(w.into_inner()).map_err(FmuError::xml)
}

/// Writes the .ssp (zip) atomically: SSD, parameter set and the FMUs.
pub fn write_ssp(out: &Path, ssd: &str, ssv: &str, components: &[Component]) -> Result<(), FmuError> {
    let sources: Vec<String> = components.iter().map(|c| c.source()).collect();
    let mut entries: Vec<(String, &[u8])> = vec![("SystemStructure.ssd".into(), ssd.as_bytes()), (PARAMETERS.into(), ssv.as_bytes())];
    entries.extend(sources.into_iter().zip(components).map(|(src, c)| (src, c.fmu.as_slice())));
    write_zip_atomic(out, &entries)
}
