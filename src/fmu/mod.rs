//! FMU packaging: the models the FMU binary can instantiate (from its resources), modelDescription.xml,
//! the GUID, and the zip. The FMI C ABI itself is in `src/fmi/`.
pub mod binaries;
pub mod error;
pub mod factory;
pub mod guid;
pub mod model_description;
pub mod package;
pub mod protect;
pub mod resources;
pub mod ssp;
pub mod subsystem_fmu;
pub mod units;
pub mod vehicle_fmu;
