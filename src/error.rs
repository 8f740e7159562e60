//! Errors: each layer has its own error type (`params::ParamError` and `params::RelationError`,
//! `model::vehicle::VehicleError`, `model::tire::tir::TireError`, `sim::error::SimError`,
//! `sim::subsystem::SubsystemError`, `fmu::error::RuntimeError`, ...; docs/architecture.md §10), whose
//! variants say what they add (the file, the key); what they wrap is either part of their message or their
//! `source`, never both. The command line prints the whole chain on one line, outermost first, as [`chain`]
//! joins it.

use std::error::Error;

/// An error and its sources, joined by ": " (`file.toml: tire.file: tyre file x.tir not found`).
pub fn chain(e: &dyn Error) -> String {
    let mut out = e.to_string();
    let mut source = e.source();
    while let Some(s) = source {
        out.push_str(": ");
        out.push_str(&s.to_string());
        source = s.source();
    }
    out
}

/// `From` for each (variant, error type) pair of an error enum whose variant boxes that type (large errors stay
/// out of the enum's own size).
macro_rules! boxed_from {
    ($target:ident: $($variant:ident($ty:ty)),* $(,)?) => {
        $(impl From<$ty> for $target {
            fn from(e: $ty) -> Self {
                $target::$variant(Box::new(e))
            }
        })*
    };
}
pub(crate) use boxed_from;
