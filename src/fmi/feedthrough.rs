//! Which outputs depend directly on which inputs (direct feedthrough: a change of the input changes the output at
//! the same instant, before any step), for ModelStructure's `dependencies` and `dependenciesKind`: the model's
//! own declaration ([`CoSimModel::feedthrough`], rules over its port names from its output equations) resolved
//! to variable indices. A rule naming a variable that is not the model's input or output, or an output no rule
//! names, is an error: the declaration and the port table cannot drift apart silently.

use super::model::{Causality, CoSimModel};
use crate::ports::DependencyKind;

/// Of one output: the variable indices of the inputs it depends on directly, each with its kind, in index order.
pub type Dependencies = Vec<(usize, DependencyKind)>;

/// For each output (in variable order), its dependencies; None when the model declares nothing (every output
/// depends on every input).
pub fn dependencies(model: &dyn CoSimModel) -> Result<Option<Vec<Dependencies>>, String> {
    let Some(rules) = model.feedthrough() else { return Ok(None) };
    let vars = model.variables();
    let index_of = |name: &str, causality: Causality| vars.iter().position(|v| v.name == name && v.causality == causality);
    for name in rules.outputs() {
        index_of(name, Causality::Output).ok_or_else(|| format!("the feedthrough declaration names `{name}`, which is no output of the model"))?;
    }
    let mut all = Vec::new();
    for v in vars.iter().filter(|v| v.causality == Causality::Output) {
        let reads = rules.of(&v.name).ok_or_else(|| format!("the output `{}` is in no rule of the feedthrough declaration", v.name))?;
        let mut on = reads
            .into_iter()
            .map(|(input, kind)| {
                index_of(input, Causality::Input).map(|i| (i, kind)).ok_or_else(|| format!("`{}` reads `{input}`, which is no input of the model", v.name))
            })
            .collect::<Result<Vec<_>, _>>()?;
        on.sort_by_key(|&(i, _)| i);
        all.push(on);
    }
    Ok(Some(all))
}
