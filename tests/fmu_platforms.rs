//! The FMU runs where OEM tools run: every export carries `binaries/linux64` linked against glibc 2.17 or older
//! and `binaries/win64`, each exporting the fmi2 functions only (read with binutils' objdump, not by this
//! project's code); the win64 DLL needs no library a Windows machine lacks; and a plain C master, built for each
//! platform (gcc; MinGW-w64, run under wine), runs the same step steer on both libraries with results equal within
//! 1e-9; a C master that holds the ten subsystem FMUs of the split export in one process
//! (`tests/fmu/system_master.c`: each member's library known by its own modelIdentifier, connections by port name)
//! runs the composed car alike on both platforms. The libraries come from scripts/build-fmu-binaries.sh, which the test command runs first. Debian 12's wine
//! lacks bcryptprimitives.dll (Windows 10 has it; Rust's standard library imports its ProcessPrng), so the test puts
//! a stub of it beside the master (`tests/fmu/bcryptprimitives.c`).

#[path = "common/cli.rs"]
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
/// wine with a prefix of the tests' own, quiet, without .NET or an HTML engine (their installers would ask on the
/// first start of the prefix).
fn wine() -> Command {
    let mut cmd = Command::new("wine");
    cmd.env("WINEPREFIX", Path::new(env!("CARGO_TARGET_TMPDIR")).join("wine-prefix")).env("WINEDEBUG", "-all").env("WINEDLLOVERRIDES", "mscoree,mshtml=");
    cmd
}

/// A master's output: a row per sample, the time and the outputs.
fn samples(printed: &str) -> Vec<Vec<f64>> {
    printed.lines().map(|l| l.trim().split(',').map(|v| v.parse().unwrap()).collect()).collect()
}

/// The largest difference between two masters' outputs (columns after the time), relative to each output's peak.
fn worst_relative_difference(a: &[Vec<f64>], b: &[Vec<f64>]) -> f64 {
    let mut worst = 0.0f64;
    for j in 1..a[0].len() {
        let scale = a.iter().fold(1e-9f64, |m, r| m.max(r[j].abs()));
        for (ra, rb) in a.iter().zip(b) {
            worst = worst.max((ra[j] - rb[j]).abs() / scale);
        }
    }
    worst
}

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
    let windows = run(wine()
        .arg(&windows_master)
        .arg(on_z(&fmu.join("binaries/win64/wheelload.dll")))
        .arg(format!("file:///Z:{}", resources.display()))
        .args([&guid, h, steps])
        .args(&vrs));
    let (a, b) = (samples(&linux), samples(&windows));
    assert_eq!(a.len(), 1601, "linux64 samples");
    assert_eq!(b.len(), a.len(), "win64 samples");
    let worst = worst_relative_difference(&a, &b);
    let yaw = a.last().unwrap()[outputs.len()];
    println!("win64 under wine vs linux64: worst relative difference {worst:.2e} over {} samples; final yaw rate {yaw:.4} rad/s", a.len());
    assert!(yaw > 0.1, "the step steer turns the car: {yaw}");
    assert!(worst < 1e-9, "{worst}");
    let _ = std::fs::remove_dir_all(&dir);
}

/// A member of the split export, unpacked: its name, directory, modelIdentifier, GUID and variables
/// (name, value reference, causality).
struct Member {
    name: String,
    dir: PathBuf,
    id: String,
    guid: String,
    vars: Vec<(String, String, String)>,
}

fn attribute(tag: &str, key: &str) -> Option<String> {
    let at = tag.find(&format!(" {key}=\""))? + key.len() + 3;
    Some(tag[at..at + tag[at..].find('"')?].to_string())
}

fn unpacked_members(split: &Path) -> Vec<Member> {
    let mut fmus: Vec<PathBuf> = std::fs::read_dir(split).unwrap().map(|e| e.unwrap().path()).filter(|p| p.extension().is_some_and(|x| x == "fmu")).collect();
    fmus.sort();
    fmus.iter()
        .map(|fmu| {
            let name = fmu.file_stem().unwrap().to_str().unwrap().to_string();
            let dir = split.join(&name);
            zip::ZipArchive::new(std::fs::File::open(fmu).unwrap()).unwrap().extract(&dir).unwrap();
            let xml = std::fs::read_to_string(dir.join("modelDescription.xml")).unwrap();
            let head = &xml[xml.find("<fmiModelDescription").unwrap()..];
            let cs = &xml[xml.find("<CoSimulation").unwrap()..];
            let vars = xml
                .split("<ScalarVariable ")
                .skip(1)
                .map(|t| {
                    let tag = format!(" {}", &t[..t.find('>').unwrap()]);
                    (attribute(&tag, "name").unwrap(), attribute(&tag, "valueReference").unwrap(), attribute(&tag, "causality").unwrap_or_default())
                })
                .collect();
            Member { name, id: attribute(cs, "modelIdentifier").unwrap(), guid: attribute(head, "guid").unwrap(), dir, vars }
        })
        .collect()
}

/// The plan of `tests/fmu/system_master.c` for the split system: members with their libraries (`library` gives
/// a member's library path and resource URI), the connections by port name (an input is fed by the member that
/// outputs the same name), the driver's inputs, and `outputs` printed.
fn system_plan(members: &[Member], library: impl Fn(&Member) -> (String, String), outputs: &[&str]) -> String {
    let vr_of = |m: &Member, n: &str, c: &str| m.vars.iter().find(|v| v.0 == n && v.2 == c).map(|v| v.1.clone());
    let source = |n: &str| members.iter().find_map(|m| vr_of(m, n, "output").map(|vr| (m.name.clone(), vr)));
    let mut plan = String::new();
    for m in members {
        let (lib, uri) = library(m);
        plan += &format!("member {} {lib} {uri} {} {}\n", m.name, m.guid, vr_of(m, "fmu.initial_speed", "parameter").unwrap());
    }
    for m in members {
        for (n, vr, _) in m.vars.iter().filter(|v| v.2 == "input") {
            match (source(n), n.as_str()) {
                (Some((from, from_vr)), _) => plan += &format!("link {from} {from_vr} {} {vr}\n", m.name),
                (None, "driver.sw_angle") => plan += &format!("steer {} {vr}\n", m.name),
                (None, "driver.drive_torque") => plan += &format!("input {} {vr} 160\n", m.name),
                _ => {} // brake torque 0, the tyres' own road: the start values
            }
        }
    }
    for n in outputs {
        let (from, vr) = source(n).unwrap_or_else(|| panic!("no member outputs {n}"));
        plan += &format!("output {from} {vr}\n");
    }
    plan + "run 0.001 1500 22.2222 4\n"
}

#[test]
fn the_split_system_in_one_process_runs_alike_on_linux64_and_on_win64_under_wine() {
    let dir = scratch_in("platforms", "split");
    let split = dir.join("split");
    let o = wheelload().args(["export", "--split", "--out"]).arg(&split).output().unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let members = unpacked_members(&split);
    assert_eq!(members.len(), 10);
    let ids: std::collections::BTreeSet<&str> = members.iter().map(|m| m.id.as_str()).collect();
    assert_eq!(ids.len(), 10, "every member has its own modelIdentifier, so its own library name: {ids:?}");
    let outputs = ["wheel.FL.Fz", "wheel.FR.Fy", "wheel.RL.Fx", "wheel.RR.Mz", "body.yaw_rate"];
    let linux_plan = dir.join("linux.plan");
    std::fs::write(
        &linux_plan,
        system_plan(
            &members,
            |m| (m.dir.join(format!("binaries/linux64/{}.so", m.id)).display().to_string(), format!("file://{}", m.dir.join("resources").display())),
            &outputs,
        ),
    )
    .unwrap();
    let on_z = |p: &Path| format!("Z:{}", p.display()).replace('/', "\\");
    let windows_plan = dir.join("windows.plan");
    std::fs::write(
        &windows_plan,
        system_plan(
            &members,
            |m| (on_z(&m.dir.join(format!("binaries/win64/{}.dll", m.id))), format!("file:///Z:{}", m.dir.join("resources").display())),
            &outputs,
        ),
    )
    .unwrap();
    let master = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/fmu/system_master.c");
    let (linux_master, windows_master) = (dir.join("system_master"), dir.join("system_master.exe"));
    run(Command::new("cc").arg("-O2").arg(&master).arg("-o").arg(&linux_master).arg("-ldl"));
    run(Command::new("x86_64-w64-mingw32-gcc").arg("-O2").arg(&master).arg("-o").arg(&windows_master));
    let stub = master.with_file_name("bcryptprimitives.c");
    run(Command::new("x86_64-w64-mingw32-gcc").args(["-shared", "-O2"]).arg(&stub).arg("-o").arg(dir.join("bcryptprimitives.dll")).arg("-ladvapi32"));
    let linux = run(Command::new(&linux_master).arg(&linux_plan));
    let windows = run(wine().arg(&windows_master).arg(on_z(&windows_plan)));
    let (a, b) = (samples(&linux), samples(&windows));
    assert_eq!(a.len(), 1501, "linux64 samples");
    assert_eq!(b.len(), a.len(), "win64 samples");
    let worst = worst_relative_difference(&a, &b);
    // The system is the car: composed, the members start at the design state (plus the offsets of the equilibrium
    // at rest, a newton or two here), where the front-left wheel centre carries what the full vehicle's does there,
    // and the step steer turns it.
    let fz_design = full_vehicle_at_design("wheel.FL.Fz", 22.2222);
    let (fz0, yaw) = (a[0][1], a.last().unwrap()[outputs.len()]);
    println!("split system, ten libraries in one process: win64 under wine vs linux64 worst relative difference {worst:.2e}; FL Fz at t = 0 {fz0:.1} N (full vehicle at design {fz_design:.1} N), final yaw rate {yaw:.4} rad/s");
    assert!((fz0 / fz_design - 1.0).abs() < 1e-3, "FL Fz {fz0} N at t = 0, full vehicle {fz_design} N");
    assert!(yaw > 0.1, "the step steer turns the car: {yaw}");
    assert!(worst < 1e-9, "{worst}");
    let _ = std::fs::remove_dir_all(&dir);
}

/// An output of the full vehicle (native) at the design state rolling at `speed` on a flat road.
fn full_vehicle_at_design(name: &str, speed: f64) -> f64 {
    use wheelload::sim::assembly::{SteeringInput, VehicleModel};
    let model = VehicleModel::new(&wheelload::model::vehicle::Vehicle::default_car(), SteeringInput::Angle).unwrap();
    let mut sim = wheelload::sim::simulation::Simulation::at_design(model, Box::new(wheelload::model::road::FlatRoad), speed);
    let inputs = Default::default();
    sim.refresh(&inputs);
    let mut values = Vec::new();
    sim.output_values(&inputs, &mut values);
    let at = sim.output_ports().iter().position(|p| p.name == name).unwrap();
    values[at]
}
