//! Every file the process reads, by its resolved path: a command's outputs are checked against them
//! (`crate::output`), so no output replaces a file it was computed from, however it was named (a measurement
//! CSV an experiment names, a tyre file a vehicle names, a symlink to either).

use std::io;
use std::path::{Path, PathBuf};
use std::sync::Mutex;

static READ: Mutex<Vec<PathBuf>> = Mutex::new(Vec::new());

/// Notes `path` as an input (resolved; a path that does not resolve is not a file anything could replace). A
/// file the command is to write is refused as an input, so an output named as a file an input names (a
/// measurement an experiment lists) is found when that input is read, before the work.
pub fn note(path: &Path) -> io::Result<()> {
    let Ok(p) = std::fs::canonicalize(path) else { return Ok(()) };
    if crate::output::is_planned(&p) {
        return Err(io::Error::new(io::ErrorKind::InvalidInput, "is also an output of this command: name another output"));
    }
    let mut read = READ.lock().unwrap_or_else(|e| e.into_inner());
    if !read.contains(&p) {
        read.push(p);
    }
    Ok(())
}

/// `std::fs::read_to_string`, noting the file as an input.
pub fn read_to_string(path: &Path) -> io::Result<String> {
    note(path)?;
    std::fs::read_to_string(path)
}

/// `std::fs::read`, noting the file as an input.
pub fn read(path: &Path) -> io::Result<Vec<u8>> {
    note(path)?;
    std::fs::read(path)
}

/// Whether the resolved path `p` was read as an input.
pub fn was_read(p: &Path) -> bool {
    READ.lock().unwrap_or_else(|e| e.into_inner()).iter().any(|r| r == p)
}
