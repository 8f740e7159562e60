//! Value-reference dispatch for a model whose variable table is ordered parameters, then inputs, then outputs
//! (as every wheelload model's is): a value reference is the index in the table, and [`ValueReferences::slot`]
//! says which section it falls in and where within it.

use super::model::{Causality, Variable};
use std::ops::Range;

/// Where a value reference points.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Slot {
    /// The i-th parameter, input or output.
    Parameter(usize),
    Input(usize),
    Output(usize),
}

/// The sections of a variable table.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct ValueReferences {
    parameters: Range<usize>,
    inputs: Range<usize>,
    outputs: Range<usize>,
}

/// A variable table that is not ordered parameters, inputs, outputs (the value references' sections).
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("variable table: {name} (value reference {vr}) is out of the order parameters, inputs, outputs")]
pub struct OutOfOrder {
    pub name: String,
    pub vr: usize,
}

impl ValueReferences {
    /// The sections of `vars`; an error when the table is not ordered parameters, inputs, outputs.
    pub fn of(vars: &[Variable]) -> Result<Self, OutOfOrder> {
        let count = |c: Causality| vars.iter().filter(|v| v.causality == c).count();
        let (np, ni, no) = (count(Causality::Parameter), count(Causality::Input), count(Causality::Output));
        let expected = |k: usize| {
            if k < np {
                Causality::Parameter
            } else if k < np + ni {
                Causality::Input
            } else {
                Causality::Output
            }
        };
        if let Some((k, v)) = vars.iter().enumerate().find(|(k, v)| v.causality != expected(*k)) {
            return Err(OutOfOrder { name: v.name.clone(), vr: k });
        }
        Ok(ValueReferences { parameters: 0..np, inputs: np..np + ni, outputs: np + ni..np + ni + no })
    }

    /// The section and index of a value reference (the FMI layer has checked it is in the table).
    pub fn slot(&self, vr: usize) -> Slot {
        if self.parameters.contains(&vr) {
            Slot::Parameter(vr - self.parameters.start)
        } else if self.inputs.contains(&vr) {
            Slot::Input(vr - self.inputs.start)
        } else {
            Slot::Output(vr - self.outputs.start)
        }
    }

    pub fn n_parameters(&self) -> usize {
        self.parameters.len()
    }

    pub fn n_inputs(&self) -> usize {
        self.inputs.len()
    }

    pub fn n_outputs(&self) -> usize {
        self.outputs.len()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::fmi::model::{VarType, Variability};

    fn var(name: &str, causality: Causality) -> Variable {
        Variable {
            name: name.into(),
            causality,
            variability: Variability::Continuous,
            var_type: VarType::Real,
            unit: String::new(),
            description: String::new(),
            start: None,
            min: None,
            max: None,
            nominal: None,
        }
    }

    #[test]
    fn sections_follow_the_table_and_disorder_is_refused() {
        let t = [var("p", Causality::Parameter), var("q", Causality::Parameter), var("u", Causality::Input), var("y", Causality::Output)];
        let vr = ValueReferences::of(&t).unwrap();
        assert_eq!([vr.slot(0), vr.slot(1), vr.slot(2), vr.slot(3)], [Slot::Parameter(0), Slot::Parameter(1), Slot::Input(0), Slot::Output(0)]);
        let bad = [var("u", Causality::Input), var("p", Causality::Parameter)];
        assert_eq!(ValueReferences::of(&bad).unwrap_err(), OutOfOrder { name: "u".into(), vr: 0 });
    }
}
