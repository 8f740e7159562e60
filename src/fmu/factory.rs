//! Which model an FMU instance runs: built from the FMU's resources at fmi2Instantiate, after the GUID the
//! importer passed is checked against the one this binary derives from those resources. This crate's
//! `fmi2Instantiate` is exported here, on [`instantiate`].

use crate::fmi::model::{CoSimModel, ModelError};
use crate::fmu::error::FmuError;
use crate::fmu::resources::ResourceFiles;
use std::path::Path;

/// The model of the FMU whose resources are in `resources`, if its GUID is `guid` (the `fmi::abi::ModelFactory`:
/// its message is what fmi2Instantiate logs).
pub fn instantiate(resources: &Path, guid: &str) -> Result<Box<dyn CoSimModel>, ModelError> {
    Ok(model(resources, guid)?)
}

fn model(resources: &Path, guid: &str) -> Result<Box<dyn CoSimModel>, FmuError> {
    let files = ResourceFiles::read(resources)?;
    let model = files.model(resources)?;
    let expected = files.guid(model.variables());
    if expected != guid {
        return Err(FmuError::Guid { given: guid.to_string(), expected });
    }
    Ok(model)
}

crate::export_fmi2_instantiate!(instantiate);
