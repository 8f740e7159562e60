//! The FMU runs where OEM tools run: every export carries `binaries/linux64` linked against glibc 2.17 or older
//! and `binaries/win64`, each exporting the fmi2 functions only (read with binutils' objdump, not by this
//! project's code); the win64 DLL needs no library a Windows machine lacks; and a plain C master, built for each
//! platform (gcc; MinGW-w64, run under wine), runs the same step steer on both libraries with results equal within
//! 1e-9. The libraries come from scripts/build-fmu-binaries.sh, which the test command runs first. Debian 12's wine
//! lacks bcryptprimitives.dll (Windows 10 has it; Rust's standard library imports its ProcessPrng), so the test puts
//! a stub of it beside the master (`tests/fmu/bcryptprimitives.c`).

mod common_cli;
use common_cli::{scratch_in, wheelload};
use std::path::{Path, PathBuf};
use std::process::Command;

/// `wheelload export` of the default car into `dir`, unpacked; (unpacked directory, stdout of the export).
fn exported(dir: &Path) -> (PathBuf, String) {
    let fmu = dir.join("car.fmu");
    let o = wheelload().args(["export", "--out"]).arg(&fmu).output().unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let to = dir.join("car");
    zip::ZipArchive::new(std::fs::File::open(&fmu).unwrap()).unwrap().extract(&to).unwrap();
    (to, String::from_utf8_lossy(&o.stdout).into_owned())
}

fn run(cmd: &mut Command) -> String {
    let o = cmd.output().unwrap_or_else(|e| panic!("{cmd:?}: {e} (scripts/setup.sh installs it)"));
    assert!(o.status.success(), "{cmd:?}: {}", String::from_utf8_lossy(&o.stderr));
    String::from_utf8_lossy(&o.stdout).into_owned()
}

/// The defined dynamic symbols of the ELF library and the newest GLIBC version it needs (`objdump -T`).
fn elf_exports_and_glibc(so: &Path) -> (Vec<String>, (u32, u32)) {
    let text = run(Command::new("objdump").arg("-T").arg(so));
    let mut exports = Vec::new();
    let mut newest = (0, 0);
    for line in text.lines() {
        let f: Vec<&str> = line.split_whitespace().collect();
        if let Some(v) = line.split("GLIBC_").nth(1) {
            let v: Vec<u32> = v.split(|c: char| !c.is_ascii_digit() && c != '.').next().unwrap_or("").split('.').filter_map(|x| x.parse().ok()).collect();
            if let [a, b, ..] = v.as_slice() {
                newest = newest.max((*a, *b));
            } else if let [a] = v.as_slice() {
                newest = newest.max((*a, 0));
            }
        }
        // "address flags section size version name"; what the library needs from others is in *UND*.
        let is_symbol = f.first().is_some_and(|a| a.len() == 16 && a.chars().all(|c| c.is_ascii_hexdigit()));
        if is_symbol && f.len() >= 4 && !line.contains("*UND*") {
            exports.push(f[f.len() - 1].to_string());
        }
    }
    (exports, newest)
}

/// The names the DLL exports and the DLLs it imports (`x86_64-w64-mingw32-objdump -p`).
fn dll_exports_and_imports(dll: &Path) -> (Vec<String>, Vec<String>) {
    let text = run(Command::new("x86_64-w64-mingw32-objdump").arg("-p").arg(dll));
    let imports = text.lines().filter_map(|l| l.trim().strip_prefix("DLL Name: ")).map(|s| s.to_ascii_lowercase()).collect();
    let exports = text
        .split("[Ordinal/Name Pointer] Table")
        .nth(1)
        .map(|t| t.lines().skip(1).take_while(|l| l.trim_start().starts_with('[')).filter_map(|l| l.split_whitespace().last()).map(str::to_string).collect())
        .unwrap_or_default();
    (exports, imports)
}

#[test]
fn an_export_carries_linux64_for_glibc_2_17_and_win64_each_exporting_only_fmi2() {
    let dir = scratch_in("platforms", "contents");
    let (fmu, stdout) = exported(&dir);
    assert!(stdout.contains("binaries: linux64 (glibc 2.") && stdout.contains(", win64)"), "the export names its platforms: {stdout}");
    let so = fmu.join("binaries/linux64/wheelload.so");
    let (exports, glibc) = elf_exports_and_glibc(&so);
    println!(
        "linux64: {} exports, newest GLIBC symbol version {}.{}, {:.1} MB",
        exports.len(),
        glibc.0,
        glibc.1,
        std::fs::metadata(&so).unwrap().len() as f64 / 1e6
    );
    assert!(glibc <= (2, 17), "needs GLIBC {}.{}", glibc.0, glibc.1);
    assert!(exports.iter().any(|e| e == "fmi2DoStep") && exports.iter().all(|e| e.starts_with("fmi2")), "{exports:?}");
    let dll = fmu.join("binaries/win64/wheelload.dll");
    let (exports, imports) = dll_exports_and_imports(&dll);
    println!("win64: {} exports, imports {imports:?}", exports.len());
    assert!(exports.iter().any(|e| e == "fmi2DoStep") && exports.iter().all(|e| e.starts_with("fmi2")), "{exports:?}");
    // Windows' own libraries only: no MinGW runtime (libgcc_s, libwinpthread) that a user's machine lacks.
    let system = |d: &str| {
        d.starts_with("api-ms-win-")
            || [
                "kernel32.dll",
                "ntdll.dll",
                "msvcrt.dll",
                "ws2_32.dll",
                "bcrypt.dll",
                "userenv.dll",
                "advapi32.dll",
                "bcryptprimitives.dll",
                "synchronization.dll",
            ]
            .contains(&d)
    };
    assert!(imports.iter().all(|d| system(d)), "imports {imports:?}");
    let _ = std::fs::remove_dir_all(&dir);
}

/// The FMU's value reference of a variable, from its modelDescription.xml.
fn value_reference(xml: &str, name: &str) -> String {
    let at = xml.find(&format!("name=\"{name}\"")).unwrap_or_else(|| panic!("{name}"));
    let tag = &xml[xml[..at].rfind('<').unwrap()..];
    let vr = tag.split("valueReference=\"").nth(1).unwrap();
    vr[..vr.find('"').unwrap()].to_string()
}

#[test]
fn the_win64_library_under_wine_runs_the_step_steer_as_the_linux64_one() {
    let dir = scratch_in("platforms", "wine");
    let (fmu, _) = exported(&dir);
    let xml = std::fs::read_to_string(fmu.join("modelDescription.xml")).unwrap();
    let guid = xml.split("guid=\"").nth(1).unwrap().split('"').next().unwrap().to_string();
    let outputs = ["wheel.FL.Fz", "wheel.FR.Fy", "wheel.RL.Fx", "wheel.RR.Mz", "body.yaw_rate"];
    let vrs: Vec<String> = ["fmu.initial_speed", "driver.sw_angle", "driver.drive_torque"].iter().chain(&outputs).map(|n| value_reference(&xml, n)).collect();
    let (h, steps) = ("0.0025", "1600");
    let master = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/fmu/master.c");
    let (linux_master, windows_master) = (dir.join("master"), dir.join("master.exe"));
    run(Command::new("cc").arg("-O2").arg(&master).arg("-o").arg(&linux_master).arg("-ldl"));
    run(Command::new("x86_64-w64-mingw32-gcc").arg("-O2").arg(&master).arg("-o").arg(&windows_master));
    // Beside the master, where Windows looks first: ProcessPrng for a wine that lacks bcryptprimitives.dll.
    let stub = master.with_file_name("bcryptprimitives.c");
    run(Command::new("x86_64-w64-mingw32-gcc").args(["-shared", "-O2"]).arg(&stub).arg("-o").arg(dir.join("bcryptprimitives.dll")).arg("-ladvapi32"));
    let resources = fmu.join("resources");
    let linux = run(Command::new(&linux_master)
        .arg(fmu.join("binaries/linux64/wheelload.so"))
        .arg(format!("file://{}", resources.display()))
        .args([&guid, h, steps])
        .args(&vrs));
    // Under wine the Linux path /x is the drive Z:\x.
    let on_z = |p: &Path| format!("Z:{}", p.display()).replace('/', "\\");
    let prefix = Path::new(env!("CARGO_TARGET_TMPDIR")).join("wine-prefix");
    let windows = run(Command::new("wine")
        .env("WINEPREFIX", &prefix)
        .env("WINEDEBUG", "-all")
        // No .NET or HTML engine: their installers would ask on the first start of the prefix.
        .env("WINEDLLOVERRIDES", "mscoree,mshtml=")
        .arg(&windows_master)
        .arg(on_z(&fmu.join("binaries/win64/wheelload.dll")))
        .arg(format!("file:///Z:{}", resources.display()))
        .args([&guid, h, steps])
        .args(&vrs));
    let parse = |s: &str| -> Vec<Vec<f64>> { s.lines().map(|l| l.trim().split(',').map(|v| v.parse().unwrap()).collect()).collect() };
    let (a, b) = (parse(&linux), parse(&windows));
    assert_eq!(a.len(), 1601, "linux64 samples");
    assert_eq!(b.len(), a.len(), "win64 samples");
    let mut worst = 0.0f64;
    for j in 1..=outputs.len() {
        let scale = a.iter().fold(1e-9f64, |m, r| m.max(r[j].abs()));
        for (ra, rb) in a.iter().zip(&b) {
            worst = worst.max((ra[j] - rb[j]).abs() / scale);
        }
    }
    let yaw = a.last().unwrap()[outputs.len()];
    println!("win64 under wine vs linux64: worst relative difference {worst:.2e} over {} samples; final yaw rate {yaw:.4} rad/s", a.len());
    assert!(yaw > 0.1, "the step steer turns the car: {yaw}");
    assert!(worst < 1e-9, "{worst}");
    let _ = std::fs::remove_dir_all(&dir);
}
