//! The FMU libraries an export ships, one per platform: where each is found, what it needs, and why a platform is
//! missing. The portable ones come from scripts/build-fmu-binaries.sh (linux64 for glibc 2.17, win64); without
//! them the build host's own library is shipped, for its platform only.
//!
//! Each platform's library is taken from, in order: `$WHEELLOAD_FMU_BINARY_<PLATFORM>` (`…_LINUX64`, `…_WIN64`);
//! `fmu-binaries/<platform>/` beside the running executable (an installed layout); the cross build in the cargo
//! target directory (`target/<triple>/fmu/`); for the host platform, the library beside the executable
//! (`$WHEELLOAD_FMU_BINARY` names that one). A library built from other sources than the running `wheelload`
//! (`fmi::source_id`) is refused: its variables or parameter layout may differ from the XML the export writes.
use crate::fmi::source_id;
use crate::fmu::error::FmuError;
use std::path::{Path, PathBuf};

/// A platform FMI 2.0 names, and where its library is built.
pub struct Platform {
    /// `binaries/<name>/` in the FMU.
    pub name: &'static str,
    /// The library's file name as cargo builds it, and the extension it has in the FMU.
    file: &'static str,
    pub extension: &'static str,
    /// The cargo target of the portable build.
    triple: &'static str,
    env: &'static str,
}

pub const PLATFORMS: [Platform; 2] = [
    Platform { name: "linux64", file: "libwheelload.so", extension: "so", triple: "x86_64-unknown-linux-gnu", env: "WHEELLOAD_FMU_BINARY_LINUX64" },
    Platform { name: "win64", file: "wheelload.dll", extension: "dll", triple: "x86_64-pc-windows-gnu", env: "WHEELLOAD_FMU_BINARY_WIN64" },
];

/// One platform's library.
pub struct Binary {
    pub platform: &'static Platform,
    pub path: PathBuf,
    pub bytes: Vec<u8>,
    /// The newest GNU C library version it needs (Linux), e.g. (2, 17).
    pub glibc: Option<(u32, u32)>,
}

impl Binary {
    /// "linux64 (glibc 2.17)", "win64".
    pub fn describe(&self) -> String {
        match self.glibc {
            Some((a, b)) => format!("{} (glibc {a}.{b})", self.platform.name),
            None => self.platform.name.to_string(),
        }
    }
}

/// The libraries found, and per platform missing the reason.
pub struct Binaries {
    pub found: Vec<Binary>,
    pub missing: Vec<(&'static str, String)>,
}

impl Binaries {
    /// "binaries: linux64 (glibc 2.17), win64".
    pub fn summary(&self) -> String {
        format!("binaries: {}", self.found.iter().map(Binary::describe).collect::<Vec<_>>().join(", "))
    }

    /// One line per platform not shipped, and per Linux library that needs a newer glibc than 2.17.
    pub fn notes(&self) -> Vec<String> {
        let mut notes: Vec<String> = self.missing.iter().map(|(p, why)| format!("no {p} binary in the FMU: {why}")).collect();
        for b in self.found.iter().filter(|b| b.glibc.is_some_and(|v| v > (2, 17))) {
            let (a, c) = b.glibc.unwrap_or_default();
            notes.push(format!(
                "the {} binary ({}) needs glibc {a}.{c}: it does not load on RHEL 8 or SLES 15; scripts/build-fmu-binaries.sh builds one for glibc 2.17",
                b.platform.name,
                b.path.display()
            ));
        }
        notes
    }
}

/// The platform of this build, when it is one of [`PLATFORMS`].
fn host() -> Option<&'static Platform> {
    let name = if cfg!(target_os = "windows") {
        "win64"
    } else if cfg!(target_os = "linux") {
        "linux64"
    } else {
        return None;
    };
    PLATFORMS.iter().find(|p| p.name == name)
}

/// Finds every platform's library (see the module doc): a library built from other sources is passed over with
/// the reason (named by an environment variable, it is an error); an error too when there is none at all.
pub fn find() -> Result<Binaries, FmuError> {
    let exe = std::env::current_exe().map_err(|e| FmuError::Binary(format!("the running executable: {e}")))?;
    let mut out = Binaries { found: Vec::new(), missing: Vec::new() };
    for p in &PLATFORMS {
        if let Some(path) = given(p) {
            out.found.push(load(p, path)?);
            continue;
        }
        let mut passed_over = Vec::new();
        let mut found = None;
        for path in candidates(p, &exe) {
            match load(p, path) {
                Ok(b) => {
                    found = Some(b);
                    break;
                }
                Err(e) => passed_over.push(e.to_string()),
            }
        }
        match found {
            Some(b) => out.found.push(b),
            None if passed_over.is_empty() => out.missing.push((p.name, format!("not built: run scripts/build-fmu-binaries.sh (or set {})", p.env))),
            None => out.missing.push((p.name, passed_over.join("; "))),
        }
    }
    if out.found.is_empty() {
        let why: Vec<String> = out.missing.iter().map(|(p, why)| format!("{p}: {why}")).collect();
        return Err(FmuError::Binary(format!("no FMU library to ship next to {} ({})", exe.display(), why.join("; "))));
    }
    Ok(out)
}

/// The library an environment variable names for platform `p`.
fn given(p: &Platform) -> Option<PathBuf> {
    let host = host().is_some_and(|h| h.name == p.name);
    std::env::var_os(p.env).or_else(|| std::env::var_os("WHEELLOAD_FMU_BINARY").filter(|_| host)).map(PathBuf::from)
}

/// Where platform `p`'s library may be, in order, of the files that exist.
fn candidates(p: &Platform, exe: &Path) -> Vec<PathBuf> {
    let host = host().is_some_and(|h| h.name == p.name);
    // The executable in target/<profile>/ (or its deps/ for a test), or installed anywhere.
    let dirs: Vec<&Path> = exe.ancestors().skip(1).take(3).collect();
    let portable = dirs.iter().flat_map(|d| [d.join("fmu-binaries").join(p.name).join(p.file), d.join(p.triple).join("fmu").join(p.file)]);
    let own = dirs.iter().take(2).flat_map(|d| [d.join(p.file), d.join("deps").join(p.file)]).filter(|_| host);
    portable.chain(own).filter(|c| c.is_file()).collect()
}

fn load(p: &'static Platform, path: PathBuf) -> Result<Binary, FmuError> {
    let bytes = std::fs::read(&path).map_err(|e| FmuError::Binary(format!("{} ({} FMU library): {e}", path.display(), p.name)))?;
    match source_id::of(&bytes) {
        Some(id) if id == source_id::own() => {}
        found => {
            let what = found.map_or("no source identity".to_string(), |id| format!("sources {id}"));
            return Err(FmuError::Binary(format!(
                "{} was built from other sources ({what}) than this wheelload ({}): rebuild it (scripts/build-fmu-binaries.sh, or `cargo build --release`)",
                path.display(),
                source_id::own()
            )));
        }
    }
    let glibc = (p.name == "linux64").then(|| glibc_needed(&bytes)).flatten();
    Ok(Binary { platform: p, path, bytes, glibc })
}

/// The newest `GLIBC_x.y` version an ELF library's symbol versions name (only the versions it needs are in its
/// dynamic string table).
pub fn glibc_needed(bytes: &[u8]) -> Option<(u32, u32)> {
    const TAG: &[u8] = b"GLIBC_";
    let number = |s: &[u8]| -> Option<(u32, usize)> {
        let n = s.iter().take_while(|b| b.is_ascii_digit()).count();
        std::str::from_utf8(&s[..n]).ok()?.parse().ok().map(|v| (v, n))
    };
    (0..bytes.len().saturating_sub(TAG.len() + 3))
        .filter(|&i| &bytes[i..i + TAG.len()] == TAG)
        .filter_map(|i| {
            let rest = &bytes[i + TAG.len()..];
            let (major, n) = number(rest)?;
            let minor = if rest.get(n) == Some(&b'.') { number(&rest[n + 1..]).map_or(0, |m| m.0) } else { 0 };
            Some((major, minor))
        })
        .max()
}
