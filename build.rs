//! The identity of the sources a build is made from (`WHEELLOAD_SOURCE_ID`, a hash of every file compiled in):
//! `wheelload export` ships FMU libraries built separately (scripts/build-fmu-binaries.sh), and refuses one built
//! from other sources than itself, whose variables or parameter layout may differ from the XML it writes.
use std::path::Path;

/// Files compiled into the crate: its code, the templates and data it embeds, and what fixes its dependencies.
const SOURCES: [&str; 7] = ["src", "fmu", "vehicles", "maneuvers", "Cargo.toml", "Cargo.lock", "build.rs"];

fn main() {
    let mut files = Vec::new();
    for s in SOURCES {
        println!("cargo:rerun-if-changed={s}");
        collect(Path::new(s), &mut files);
    }
    files.sort();
    // FNV-1a over names and contents: stable across toolchains and hosts (std's hasher is not specified).
    let mut h: u64 = 0xcbf2_9ce4_8422_2325;
    for f in &files {
        for b in f.to_string_lossy().bytes().chain(std::fs::read(f).unwrap_or_default()) {
            h = (h ^ u64::from(b)).wrapping_mul(0x0100_0000_01b3);
        }
    }
    println!("cargo:rustc-env=WHEELLOAD_SOURCE_ID={h:016x}");
}

fn collect(p: &Path, out: &mut Vec<std::path::PathBuf>) {
    if p.is_dir() {
        for e in std::fs::read_dir(p).into_iter().flatten().flatten() {
            collect(&e.path(), out);
        }
    } else if p.is_file() {
        out.push(p.to_path_buf());
    }
}
