//! The binary under test and a scratch directory per test, shared by the tests that run the command line.
#![allow(dead_code)]
use std::path::PathBuf;
use std::process::Command;

pub fn wheelload() -> Command {
    Command::new(env!("CARGO_BIN_EXE_wheelload"))
}

/// A new empty directory for one test (`group`: the test file, `name`: the test), unique to this process.
pub fn scratch_in(group: &str, name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("wheelload-{group}-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}
