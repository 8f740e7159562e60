//! The port table: every input and output of a model, with name, unit, description, bounds and causality. It is
//! the single source of truth for the CSV columns, the FMU variables and value references, `modelDescription.xml`
//! and the generated documentation.
//!
//! Ports are declared by the code that computes or reads them, so a port and its use cannot drift apart:
//! - outputs are written through an [`OutputSink`], once with a sink that records the names (the table) and then
//!   at every sample with a sink that records only the values, in the same order;
//! - inputs are read through an [`InputSource`] from their [`PortDecl`]s, once with a source that records them
//!   and answers their start values (the table), then with one that answers the values in the same order.
//!
//! Names follow `<group>.<corner>.<quantity>` (`port_name`).

use crate::model::corner::Corner;

/// Receives outputs in declaration order. Name parts are static so writing values allocates nothing.
pub trait OutputSink {
    fn put(&mut self, group: &'static str, corner: Option<Corner>, quantity: &'static str, unit: &'static str, doc: &'static str, value: f64);

    /// An output declared by a [`PortDecl`] (a port another model reads as an input).
    fn port(&mut self, d: &PortDecl, corner: Option<Corner>, value: f64) {
        self.put(d.group, corner, d.quantity, d.unit, d.doc, value);
    }
}

/// Whether a port is read or written by the model (the FMI causality).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Causality {
    Input,
    Output,
}

/// One port of the table.
#[derive(Debug, Clone, PartialEq)]
pub struct Port {
    pub name: String,
    pub unit: String,
    pub description: String,
    pub causality: Causality,
    /// The start value of an input (outputs have none).
    pub start: Option<f64>,
    /// Bounds a value must keep (inputs), None: unbounded.
    pub min: Option<f64>,
    pub max: Option<f64>,
}

pub fn port_name(group: &str, corner: Option<Corner>, quantity: &str) -> String {
    match corner {
        Some(c) => format!("{group}.{}.{quantity}", c.name()),
        None => format!("{group}.{quantity}"),
    }
}

/// Collects the output table.
#[derive(Default)]
pub struct PortCollector(pub Vec<Port>);

impl OutputSink for PortCollector {
    fn put(&mut self, group: &'static str, corner: Option<Corner>, quantity: &'static str, unit: &'static str, doc: &'static str, _: f64) {
        self.0.push(Port {
            name: port_name(group, corner, quantity),
            unit: unit.to_string(),
            // An output's description names its corner (inputs are described as read, without it).
            description: match corner {
                Some(c) => format!("{doc} ({})", c.name()),
                None => doc.to_string(),
            },
            causality: Causality::Output,
            start: None,
            min: None,
            max: None,
        });
    }
}

/// Collects values only.
pub struct ValueCollector<'a>(pub &'a mut Vec<f64>);

impl OutputSink for ValueCollector<'_> {
    fn put(&mut self, _: &'static str, _: Option<Corner>, _: &'static str, _: &'static str, _: &'static str, value: f64) {
        self.0.push(value);
    }
}

/// A port as the code that reads (or writes) it declares it; the corner, if any, and an input's start value come
/// with the read. A port that connects two models (one's output, the other's input) is declared once.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PortDecl {
    pub group: &'static str,
    pub quantity: &'static str,
    pub unit: &'static str,
    pub doc: &'static str,
    pub min: Option<f64>,
    pub max: Option<f64>,
}

impl PortDecl {
    pub const fn new(group: &'static str, quantity: &'static str, unit: &'static str, doc: &'static str) -> Self {
        PortDecl { group, quantity, unit, doc, min: None, max: None }
    }

    /// The same port with the range its value must keep (an input outside it is refused, `fmi::instance`).
    pub const fn within(self, min: f64, max: f64) -> Self {
        PortDecl { min: Some(min), max: Some(max), ..self }
    }
}

/// Answers inputs in declaration order.
pub trait InputSource {
    fn get(&mut self, decl: &PortDecl, corner: Option<Corner>, start: f64) -> f64;

    /// Three inputs in a row (a vector's x, y, z).
    fn get3(&mut self, decls: &[PortDecl; 3], corner: Option<Corner>, start: [f64; 3]) -> [f64; 3] {
        std::array::from_fn(|k| self.get(&decls[k], corner, start[k]))
    }
}

/// Collects the input table; answers the start values.
#[derive(Default)]
pub struct InputCollector(pub Vec<Port>);

impl InputSource for InputCollector {
    fn get(&mut self, d: &PortDecl, corner: Option<Corner>, start: f64) -> f64 {
        self.0.push(Port {
            name: port_name(d.group, corner, d.quantity),
            unit: d.unit.to_string(),
            description: d.doc.to_string(),
            causality: Causality::Input,
            start: Some(start),
            min: d.min,
            max: d.max,
        });
        start
    }
}

/// Answers the values of an input vector in table order.
pub struct InputValues<'a> {
    values: &'a [f64],
    next: usize,
}

impl<'a> InputValues<'a> {
    pub fn new(values: &'a [f64]) -> Self {
        InputValues { values, next: 0 }
    }
}

impl InputSource for InputValues<'_> {
    fn get(&mut self, _: &PortDecl, _: Option<Corner>, _: f64) -> f64 {
        let v = self.values[self.next];
        self.next += 1;
        v
    }
}

/// The input table of a reader: what it reads, in order, with its start values.
pub fn input_table<T>(read: impl FnOnce(&mut dyn InputSource) -> T) -> Vec<Port> {
    let mut c = InputCollector::default();
    read(&mut c);
    c.0
}

/// How an output depends on an input it feeds through to (FMI 2.0 `dependenciesKind`, §2.2.8).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum DependencyKind {
    /// Any function of the input.
    Dependent,
    /// Linear in the input with a factor set by parameters (fixed after initialisation).
    Fixed,
    /// Linear in the input with a constant factor (the output is the input).
    Constant,
}

impl DependencyKind {
    pub fn fmi_name(self) -> &'static str {
        match self {
            DependencyKind::Dependent => "dependent",
            DependencyKind::Fixed => "fixed",
            DependencyKind::Constant => "constant",
        }
    }
}

/// A model's direct feedthrough, declared by the model from its output equations: which inputs each output
/// reads at the same instant (an output computed from the states alone reads none). It holds for every value
/// of the parameters (a coupling through a coefficient that is zero in one vehicle file is declared all the
/// same: a user may set it), so it is the equations' structure, not what one parameter set makes of it. Every
/// output must be in a rule: an output left out is an error where the table is resolved, never a silent
/// "independent of every input".
#[derive(Debug, Clone, Default)]
pub struct Feedthrough {
    rules: Vec<Rule>,
}

/// Outputs and the inputs they read, each with its kind.
type Rule = (Vec<String>, Vec<(String, DependencyKind)>);

impl Feedthrough {
    /// `outputs` read `inputs` (any function of them).
    pub fn reads(&mut self, outputs: impl IntoIterator<Item = String>, inputs: impl IntoIterator<Item = String>) -> &mut Self {
        self.reads_as(outputs, inputs, DependencyKind::Dependent)
    }

    /// `outputs` read `inputs`, each as `kind` says.
    pub fn reads_as(&mut self, outputs: impl IntoIterator<Item = String>, inputs: impl IntoIterator<Item = String>, kind: DependencyKind) -> &mut Self {
        self.rules.push((outputs.into_iter().collect(), inputs.into_iter().map(|i| (i, kind)).collect()));
        self
    }

    /// `outputs` come from the states alone.
    pub fn reads_none(&mut self, outputs: impl IntoIterator<Item = String>) -> &mut Self {
        self.reads(outputs, std::iter::empty())
    }

    /// Every output the rules name.
    pub fn outputs(&self) -> impl Iterator<Item = &str> {
        self.rules.iter().flat_map(|(o, _)| o.iter().map(String::as_str))
    }

    /// The inputs `output` reads, each with its kind (the strongest any rule gives: `Dependent` over the linear
    /// kinds); None when no rule names the output.
    pub fn of(&self, output: &str) -> Option<Vec<(&str, DependencyKind)>> {
        let mut found: Option<Vec<(&str, DependencyKind)>> = None;
        for (_, ins) in self.rules.iter().filter(|(o, _)| o.iter().any(|n| n == output)) {
            let list = found.get_or_insert_with(Vec::new);
            for (name, kind) in ins {
                match list.iter_mut().find(|(n, _)| n == name) {
                    Some(entry) if entry.1 != *kind => entry.1 = DependencyKind::Dependent,
                    Some(_) => {}
                    None => list.push((name.as_str(), *kind)),
                }
            }
        }
        found
    }
}

/// The names of a group of ports: `names(&[&A, &B], corner)`.
pub fn names<'a>(decls: impl IntoIterator<Item = &'a PortDecl>, corner: Option<Corner>) -> Vec<String> {
    decls.into_iter().map(|d| port_name(d.group, corner, d.quantity)).collect()
}

/// The names `<group>.<corner>.<quantity>` of several quantities of one group.
pub fn quantities(group: &str, corner: Option<Corner>, quantities: &[&str]) -> Vec<String> {
    quantities.iter().map(|q| port_name(group, corner, q)).collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn an_output_reads_the_union_of_its_rules_and_a_kind_two_rules_disagree_on_is_dependent() {
        let mut f = Feedthrough::default();
        f.reads_as(["y".to_string()], ["a".to_string(), "b".to_string()], DependencyKind::Fixed)
            .reads(["y".to_string(), "z".to_string()], ["b".to_string()])
            .reads_none(["w".to_string()]);
        assert_eq!(f.of("y").unwrap(), vec![("a", DependencyKind::Fixed), ("b", DependencyKind::Dependent)]);
        assert_eq!(f.of("z").unwrap(), vec![("b", DependencyKind::Dependent)]);
        assert_eq!(f.of("w").unwrap(), vec![], "an output of the states alone reads nothing");
        assert!(f.of("v").is_none(), "an output no rule names is not taken as independent");
    }
}
