//! The binary under test and a scratch directory per test, shared by the tests that run the command line.
#![allow(dead_code)]
use std::process::Command;

#[path = "scratch.rs"]
mod scratch;
pub use scratch::Scratch;

pub fn wheelload() -> Command {
    Command::new(env!("CARGO_BIN_EXE_wheelload"))
}

/// A new empty directory for one test (`group`: the test file, `name`: the test), unique to this process and
/// removed when the test passes.
pub fn scratch_in(group: &str, name: &str) -> Scratch {
    Scratch::new(&format!("{group}-{name}"))
}
