//! Which model an FMU instance runs: built from the FMU's resources at fmi2Instantiate, after the GUID the
//! importer passed is checked against the one this binary derives from those resources. This crate's
//! `fmi2Instantiate` is exported here, on [`instantiate`].

use crate::fmi::model::CoSimModel;
use crate::fmu::resources::ResourceFiles;
use std::path::Path;

pub fn instantiate(resources: &Path, guid: &str) -> Result<Box<dyn CoSimModel>, String> {
    let files = ResourceFiles::read(resources)?;
    let model = files.model(resources)?;
    let expected = files.guid(model.variables());
    if expected != guid {
        return Err(format!(
            "GUID mismatch: the importer passed {guid}, this binary and its resources give {expected} \
             (modelDescription.xml and binary/resources do not belong together)"
        ));
    }
    Ok(model)
}

crate::export_fmi2_instantiate!(instantiate);
