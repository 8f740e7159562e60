//! ModelStructure `dependencies` and `dependenciesKind` of the full-vehicle FMU and of every subsystem FMU of the
//! split export, which the models declare from their output equations (`ports::Feedthrough`), checked through the
//! Rust `fmi` crate as importer by perturbing each input within one step: at random operating points, at a
//! steering manoeuvre under way, parked with the brake holding the drive, in each steering and road mode, on the
//! default car and on one whose couplings through parameters that are zero in it are live (the declaration holds
//! for every parameter value), and the tyres on a banked, sloped road. Moving an input moves exactly the outputs
//! that list it: none that does not (beyond rounding), and each that does at one point at least. A dependency
//! declared linear ("fixed", "constant") changes in proportion to its input by a factor the state does not set.

#[path = "common/cli.rs"]
mod common_cli;
use common_cli::scratch_in;
use fmi::fmi2::import::Fmi2Import;
use fmi::fmi2::instance::{CoSimulation, Common, InstanceCS};
use fmi::schema::fmi2::ScalarVariableElement;
use fmi::traits::{FmiImport, FmiInstance};
use std::collections::{BTreeMap, BTreeSet};
use std::path::Path;
use wheelload::cli::export;
use wheelload::fmu::package;
use wheelload::fmu::resources::ResourceFiles;
use wheelload::model::vehicle::Vehicle;

/// The `Outputs` of modelDescription.xml: (output index, the input indices it depends on), 1-based as the XML.
fn declared(xml: &str) -> Vec<(usize, Option<BTreeSet<usize>>)> {
    use quick_xml::events::Event;
    let mut reader = quick_xml::Reader::from_str(xml);
    let (mut in_outputs, mut out) = (false, Vec::new());
    loop {
        match reader.read_event().unwrap() {
            Event::Start(e) if e.name().as_ref() == b"Outputs" => in_outputs = true,
            Event::End(e) if e.name().as_ref() == b"Outputs" => in_outputs = false,
            Event::Empty(e) if in_outputs && e.name().as_ref() == b"Unknown" => {
                let attr = |n: &[u8]| e.try_get_attribute(n).unwrap().map(|a| a.unescape_value().unwrap().into_owned());
                let index = attr(b"index").unwrap().parse().unwrap();
                let deps = attr(b"dependencies").map(|d| d.split_whitespace().map(|i| i.parse().unwrap()).collect());
                if let (Some(d), Some(kinds)) = (&deps, attr(b"dependenciesKind")) {
                    let d: &BTreeSet<usize> = d;
                    assert_eq!(kinds.split_whitespace().count(), d.len(), "output {index}: one kind per dependency");
                }
                out.push((index, deps));
            }
            Event::Eof => break,
            _ => {}
        }
    }
    out
}

/// The `Outputs`' (output index, input index, kind) of every dependency whose kind is not "dependent", 1-based.
fn linear_kinds(xml: &str) -> Vec<(usize, usize, String)> {
    use quick_xml::events::Event;
    let mut reader = quick_xml::Reader::from_str(xml);
    let mut out = Vec::new();
    loop {
        match reader.read_event().unwrap() {
            Event::Empty(e) if e.name().as_ref() == b"Unknown" => {
                let attr = |n: &[u8]| e.try_get_attribute(n).unwrap().map(|a| a.unescape_value().unwrap().into_owned());
                let (Some(deps), Some(kinds)) = (attr(b"dependencies"), attr(b"dependenciesKind")) else { continue };
                let index: usize = attr(b"index").unwrap().parse().unwrap();
                for (d, k) in deps.split_whitespace().zip(kinds.split_whitespace()).filter(|(_, k)| *k != "dependent") {
                    out.push((index, d.parse().unwrap(), k.to_string()));
                }
            }
            Event::Eof => break,
            _ => {}
        }
    }
    out
}

/// For each (output, input) pair, the output's change per unit of the input when the input moves by `step`
/// and by twice that, at a state under way from the `setup` (parameters and inputs) after 0.3 s of 10 ms steps.
fn slopes(fmu: &Path, setup: &[(&str, f64)], pairs: &[(usize, usize, String)], step: f64) -> Vec<(f64, f64)> {
    let import: Fmi2Import = fmi::import::from_path(fmu).unwrap();
    let vars: Vec<_> = import.model_description().get_model_variables().collect();
    let vr = |n: &str| vars.iter().find(|v| v.name == n).unwrap_or_else(|| panic!("{n}")).value_reference;
    let mut inst = import.instantiate_cs("kinds", false, true).unwrap();
    let is_input = |n: &str| vars.iter().any(|v| v.name == n && format!("{:?}", v.causality) == "Input");
    for (n, v) in setup.iter().filter(|(n, _)| !is_input(n)) {
        match &vars.iter().find(|x| x.name == *n).unwrap().elem {
            ScalarVariableElement::Integer(_) => inst.set_integer(&[vr(n)], &[*v as i32]).unwrap(),
            ScalarVariableElement::Boolean(_) => inst.set_boolean(&[vr(n)], &[*v as i32]).unwrap(),
            _ => inst.set_real(&[vr(n)], &[*v]).unwrap(),
        };
    }
    FmiInstance::enter_initialization_mode(&mut inst, None, 0.0, None).unwrap();
    FmiInstance::exit_initialization_mode(&mut inst).unwrap();
    for (n, v) in setup.iter().filter(|(n, _)| is_input(n)) {
        inst.set_real(&[vr(n)], &[*v]).unwrap();
    }
    for k in 0..30 {
        inst.do_step(k as f64 * 0.01, 0.01, true).unwrap();
    }
    let get = |inst: &mut InstanceCS, i: usize| {
        let mut y = [0.0];
        inst.get_real(&[vars[i - 1].value_reference], &mut y).unwrap();
        y[0]
    };
    pairs
        .iter()
        .map(|(o, i, _)| {
            let (u, y) = (get(&mut inst, *i), get(&mut inst, *o));
            let slope = |inst: &mut InstanceCS, d: f64| {
                inst.set_real(&[vars[i - 1].value_reference], &[u + d]).unwrap();
                let moved = get(inst, *o);
                inst.set_real(&[vars[i - 1].value_reference], &[u]).unwrap();
                (moved - y) / d
            };
            (slope(&mut inst, step), slope(&mut inst, 2.0 * step))
        })
        .collect()
}

/// An output declared linear in an input ("fixed": a factor the parameters set; "constant": a constant factor)
/// changes in proportion to the input (the same slope for a step and twice it), by a factor that does not depend
/// on the state (the same at two operating points), and "constant" by 1 (the output is the input).
fn check_linear_kinds(fmu: &Path, points: &[Vec<(&str, f64)>], step: f64) -> usize {
    let pairs = linear_kinds(&xml_of(fmu));
    let at: Vec<Vec<(f64, f64)>> = points.iter().map(|p| slopes(fmu, p, &pairs, step)).collect();
    for (k, (o, i, kind)) in pairs.iter().enumerate() {
        let first = at[0][k].0;
        for (a, b) in at.iter().map(|s| s[k]) {
            let close = |x: f64, y: f64| (x - y).abs() <= 1e-6 * x.abs().max(y.abs()).max(1e-12);
            assert!(
                close(a, b) && close(a, first),
                "{}: output {o} on input {i} declared {kind}, slopes {a:e} and {b:e} (first point {first:e})",
                fmu.display()
            );
        }
        if kind == "constant" {
            assert!((first - 1.0).abs() < 1e-9, "output {o} on input {i} declared constant: slope {first}");
        }
    }
    pairs.len()
}

/// The `nominal` of every Real variable that has one, by name.
fn nominals(xml: &str) -> std::collections::HashMap<String, f64> {
    real_attribute(xml, "nominal")
}

/// The attribute `attr` of every Real variable that has it, by name.
fn real_attribute(xml: &str, attr: &str) -> std::collections::HashMap<String, f64> {
    use quick_xml::events::Event;
    let mut reader = quick_xml::Reader::from_str(xml);
    let (mut name, mut out) = (String::new(), std::collections::HashMap::new());
    loop {
        match reader.read_event().unwrap() {
            Event::Start(e) if e.name().as_ref() == b"ScalarVariable" => {
                name = e.try_get_attribute("name").unwrap().unwrap().unescape_value().unwrap().into_owned();
            }
            Event::Empty(e) if e.name().as_ref() == b"Real" => {
                if let Some(n) = e.try_get_attribute(attr).unwrap() {
                    out.insert(name.clone(), n.unescape_value().unwrap().parse().unwrap());
                }
            }
            Event::Eof => break,
            _ => {}
        }
    }
    out
}

fn xml_of(fmu: &Path) -> String {
    let mut zip = zip::ZipArchive::new(std::fs::File::open(fmu).unwrap()).unwrap();
    std::io::read_to_string(zip.by_name("modelDescription.xml").unwrap()).unwrap()
}

/// Runs `fmu` to a state under way (`setup` sets its parameters and inputs, then 0.5 s of 10 ms steps, `drive`
/// moving the inputs), then moves each input alone and compares the outputs that change with the declaration.
/// With `off_start = Some(off)`, every input is first set (before initialisation) to `off(start, nominal)` within
/// its range: away from the design pose (a unit quaternion, zero forces) where some dependencies vanish. Returns,
/// per output, the inputs (1-based indices, as the XML's) that moved it, with the relative change.
fn moved(
    fmu: &Path,
    setup: &[(&str, f64)],
    off_start: Option<&dyn Fn(f64, f64) -> f64>,
    drive: impl Fn(&mut InstanceCS, &dyn Fn(&str) -> u32, f64),
) -> Vec<BTreeMap<usize, f64>> {
    let import: Fmi2Import = fmi::import::from_path(fmu).unwrap();
    let md = import.model_description();
    let vars: Vec<_> = md.get_model_variables().collect();
    let vr = |n: &str| md.model_variable_by_name(n).unwrap_or_else(|_| panic!("{n}")).value_reference;
    // Indices into the variable list (0-based; the XML's are 1-based).
    let by_causality = |c: &str| vars.iter().enumerate().filter(|(_, v)| format!("{:?}", v.causality).to_lowercase() == c).map(|(i, _)| i).collect::<Vec<_>>();
    let (inputs, outputs) = (by_causality("input"), by_causality("output"));
    let declared = declared(&xml_of(fmu));
    assert_eq!(declared.iter().map(|d| d.0 - 1).collect::<Vec<_>>(), outputs, "Outputs lists every output in order");
    let mut inst = import.instantiate_cs("dependencies", false, true).unwrap();
    let nominals = nominals(&xml_of(fmu));
    let is_input = |n: &str| vars.iter().any(|v| v.name == n && format!("{:?}", v.causality) == "Input");
    for (n, v) in setup.iter().filter(|(n, _)| !is_input(n)) {
        let var = vars.iter().find(|x| x.name == *n).unwrap();
        match &var.elem {
            ScalarVariableElement::Integer(_) => inst.set_integer(&[vr(n)], &[*v as i32]).unwrap(),
            ScalarVariableElement::Boolean(_) => inst.set_boolean(&[vr(n)], &[*v as i32]).unwrap(),
            _ => inst.set_real(&[vr(n)], &[*v]).unwrap(),
        };
    }
    if let Some(off) = off_start {
        let (min, max) = (real_attribute(&xml_of(fmu), "min"), real_attribute(&xml_of(fmu), "max"));
        for &i in &inputs {
            if let ScalarVariableElement::Real(r) = &vars[i].elem {
                let name = &vars[i].name;
                let nominal = nominals.get(name).copied().unwrap_or(1.0);
                let value = off(r.start.unwrap_or(0.0), nominal).clamp(min.get(name).copied().unwrap_or(f64::MIN), max.get(name).copied().unwrap_or(f64::MAX));
                inst.set_real(&[vars[i].value_reference], &[value]).unwrap();
            }
        }
    }
    FmiInstance::enter_initialization_mode(&mut inst, None, 0.0, None).unwrap();
    FmiInstance::exit_initialization_mode(&mut inst).unwrap();
    for (n, v) in setup.iter().filter(|(n, _)| is_input(n)) {
        inst.set_real(&[vr(n)], &[*v]).unwrap();
    }
    let h = 0.01;
    for k in 0..50 {
        drive(&mut inst, &vr, k as f64 * h);
        inst.do_step(k as f64 * h, h, true).unwrap();
    }
    let out_vrs: Vec<u32> = outputs.iter().map(|&i| vars[i].value_reference).collect();
    let nominal: Vec<f64> = outputs.iter().map(|&i| nominals.get(&vars[i].name).copied().unwrap_or(1.0)).collect();
    let read = |inst: &mut InstanceCS| {
        let mut y = vec![0.0; out_vrs.len()];
        inst.get_real(&out_vrs, &mut y).unwrap();
        y
    };
    let base = read(&mut inst);
    let mut found = vec![BTreeMap::new(); outputs.len()];
    for &i in &inputs {
        let (mut u, at) = ([0.0], [vars[i].value_reference]);
        inst.get_real(&at, &mut u).unwrap();
        let scale = nominals.get(&vars[i].name).copied().unwrap_or(1.0);
        inst.set_real(&at, &[u[0] + 0.02 * u[0].abs().max(0.5 * scale)]).unwrap();
        let moved = read(&mut inst);
        inst.set_real(&at, &u).unwrap();
        for (j, (a, b)) in base.iter().zip(&moved).enumerate() {
            let change = (a - b).abs() / a.abs().max(b.abs()).max(nominal[j]);
            if change > 0.0 {
                found[j].insert(i + 1, change);
            }
        }
    }
    found
}

/// A relative change of an output (a 2 % move of the input) from which a coupling counts as seen: above the few
/// 1e-12 that rounding makes when a moved input passes through a rotation into another component, or a
/// cancellation amplifies it (a contact point taken relative to a wheel centre metres from the origin).
const SEEN_CHANGE: f64 = 1e-10;
/// A change ten times that is one a master must not miss; below it, rounding and a real but negligible coupling
/// cannot be told apart.
const MISSED_CHANGE: f64 = 10.0 * SEEN_CHANGE;

/// Compares what moving the inputs moved at several operating points with the declaration: at none does an input
/// move an output by `MISSED_CHANGE` or more when that output does not list it (a master relying on the declaration
/// would get the output wrong), and every listed input moves its output by the declaration's threshold at one of
/// them at least, save the couplings of a regime the points do not reach (listed as it runs; at most
/// `unseen_allowed` of the pairs). Returns (inputs, outputs, dependency pairs declared).
fn compare(fmu: &Path, points: &[Vec<BTreeMap<usize, f64>>], unseen_allowed: f64) -> (usize, usize, usize) {
    let import: Fmi2Import = fmi::import::from_path(fmu).unwrap();
    let vars: Vec<_> = import.model_description().get_model_variables().collect();
    let inputs = vars.iter().filter(|v| format!("{:?}", v.causality) == "Input").count();
    let declared = declared(&xml_of(fmu));
    let (mut pairs, mut seen, mut missed) = (0, 0, Vec::new());
    for (j, (index, deps)) in declared.iter().enumerate() {
        let name = &vars[index - 1].name;
        let deps = deps.as_ref().unwrap_or_else(|| panic!("{name}: no dependencies declared"));
        let mut union = BTreeSet::new();
        for found in points {
            for (&input, &change) in &found[j] {
                if change >= MISSED_CHANGE && !deps.contains(&input) {
                    missed.push(format!("{name} moved by {} ({change:.1e}) but does not list it", vars[input - 1].name));
                }
                if change >= SEEN_CHANGE {
                    union.insert(input);
                }
            }
        }
        let unseen: Vec<_> = deps.difference(&union).map(|i| vars[i - 1].name.clone()).collect();
        if !unseen.is_empty() {
            println!("{name}: declared on {unseen:?}, not moved by them here");
        }
        (pairs, seen) = (pairs + deps.len(), seen + deps.intersection(&union).count());
    }
    assert!(missed.is_empty(), "{}: {}", fmu.display(), missed.join("; "));
    println!("{}: {seen} of {pairs} declared pairs moved", fmu.display());
    assert!(seen as f64 >= (1.0 - unseen_allowed) * pairs as f64, "{}: {seen} of {pairs} declared dependencies seen", fmu.display());
    assert!(pairs < inputs * declared.len(), "{}: every output depends on every input", fmu.display());
    (inputs, declared.len(), pairs)
}

#[test]
fn the_full_vehicle_declares_the_inputs_each_output_moves_with() {
    let dir = scratch_in("dependencies", "vehicle");
    let v = Vehicle::default_car();
    let files = ResourceFiles::for_vehicle(&v, None).unwrap();
    let fmu = dir.join("wheelload.fmu");
    package::write_fmu(&files, "wheelload", "test", v.params.solver.step, &wheelload::fmu::binaries::find().unwrap(), &fmu).unwrap();
    // Each input is used in some mode only (the steering channel by the steering mode, the road heights with the
    // external road): the declaration is what any mode moves, and no mode moves more.
    // The declaration holds for every parameter value (it is the equations' structure): so does the check, on the
    // default car and on one whose couplings through parameters that are zero in the default are all active (the
    // rear axle driven, the relaxation lengths following the load).
    let mut points = Vec::new();
    for (mode, road, generic) in [(0.0, 0.0, 0.0), (1.0, 0.0, 0.0), (0.0, 1.0, 0.0), (1.0, 1.0, 0.0), (0.0, 1.0, 1.0), (1.0, 1.0, 1.0)] {
        let mut setup = vec![
            ("fmu.initial_speed", 27.0),
            ("fmu.steering_mode", mode),
            ("fmu.external_road", road),
            ("driver.drive_torque", 150.0),
            ("driver.brake_torque", 40.0),
            ("road.FL.height", 0.004),
            ("road.RR.height", -0.002),
        ];
        if generic == 1.0 {
            setup.extend([("driveline.front_drive_share", 0.6), ("effects.tire_relaxation.enabled", 1.0)]);
        }
        let steer = |inst: &mut InstanceCS, vr: &dyn Fn(&str) -> u32, t: f64| {
            inst.set_real(&[vr("driver.sw_angle"), vr("driver.sw_torque")], &[0.3 * (2.0 * t).sin(), 3.0 * (2.0 * t).sin()]).unwrap();
        };
        points.push(moved(&fmu, &setup, None, steer));
    }
    let (ni, no, pairs) = compare(&fmu, &points, 0.0);
    println!("full vehicle: {pairs} of {} input-output pairs have direct feedthrough", ni * no);
    let linear = check_linear_kinds(
        &fmu,
        &[vec![("fmu.initial_speed", 27.0), ("driver.sw_angle", 0.1)], vec![("fmu.initial_speed", 12.0), ("driver.sw_angle", -0.2)]],
        1e-3,
    );
    assert!(linear > 0, "the steering-wheel angle channel is declared linear in its input");
}

/// Parameters that are zero on the default car and switch couplings on: set at some of the points.
const GENERIC: [(&str, f64); 4] =
    [("body.ixz", 40.0), ("driveline.front_drive_share", 0.6), ("axle.rear.compliance.toe_per_longitudinal_force", 5e-7), ("tire.enveloping.enabled", 1.0)];

/// An input moved off its start: by `share` of its nominal value from zero, by a tenth of that share otherwise.
fn shifted(start: f64, nominal: f64, share: f64) -> f64 {
    if start == 0.0 {
        share * nominal
    } else {
        start * (1.0 + 0.1 * share)
    }
}

/// A random operating point (seeds not used anywhere else): rolling at a speed between 2 and 30 m/s (odd seeds) or
/// at standstill (even ones), every input off its start by up to a tenth of its nominal value either way.
fn random_point(fmu: &Path, seed: u64, parameters: &[(&str, f64)]) -> Vec<BTreeMap<usize, f64>> {
    use rand::{Rng, SeedableRng};
    let rng = std::cell::RefCell::new(rand_chacha::ChaCha8Rng::seed_from_u64(seed));
    let speed = if seed % 2 == 1 { rng.borrow_mut().random_range(2.0..30.0) } else { 0.0 };
    let off = |start: f64, nominal: f64| {
        let share: f64 = rng.borrow_mut().random_range(-0.1..0.1);
        start + share * if start == 0.0 { nominal } else { nominal.min(start.abs()) }
    };
    let setup: Vec<(&str, f64)> = [("fmu.initial_speed", speed)].into_iter().chain(parameters.iter().copied()).collect();
    moved(fmu, &setup, Some(&off), |_, _, _| {})
}

/// At the points the export's probes are drawn like (random) but from other seeds, and at structured ones (a
/// speed and shares of the nominal values the export does not use), every subsystem FMU's outputs move with the
/// inputs they list and no other.
#[test]
fn every_subsystem_fmu_declares_the_inputs_each_output_moves_with() {
    let dir = scratch_in("dependencies", "split");
    // On a banked, sloped OpenCRG road (Chrono's, under the whole car): the tyre's road varies with x and y, so
    // its couplings on the wheel centre's x and y are live.
    let crg = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/data/crg/handmade_curved_banked_sloped.crg");
    let table: toml::Table = toml::from_str(&format!("kind = \"crg\"\nfile = {:?}\nx0 = -10.0", crg.display().to_string())).unwrap();
    let road = wheelload::fmu::resources::ResourceRoad::of(&table, Path::new("/")).unwrap();
    export::split(&Vehicle::default_car(), Some(&road), &wheelload::fmu::binaries::find().unwrap(), &dir).unwrap();
    for (kind, corner) in wheelload::sim::subsystem::split_members() {
        let name = kind.instance(corner);
        let fmu = dir.join(format!("{name}.fmu"));
        let mut points: Vec<_> = (7001u64..7009).map(|seed| random_point(&fmu, seed, &[])).collect();
        // Couplings through parameters that are zero on the default car: the roll-yaw product of inertia, the
        // rear axle driven, the rear toe following the longitudinal force, the tyre feeling the road's tilt through
        // its enveloping cams.
        let xml = xml_of(&fmu);
        let generic: Vec<(&str, f64)> = GENERIC.iter().copied().filter(|(key, _)| xml.contains(&format!("name=\"{key}\""))).collect();
        if !generic.is_empty() {
            points.extend((7101u64..7104).map(|seed| random_point(&fmu, seed, &generic)));
        }
        for share in [0.03, 0.08] {
            points.push(moved(&fmu, &[("fmu.initial_speed", 15.0)], Some(&|start: f64, nominal: f64| shifted(start, nominal, share)), |_, _, _| {}));
        }
        // Parked with the brake holding the drive torque: the brake's reaction, whatever the drive, passes to the
        // wheel centre at once (random points rarely reach this regime), on the default car and the generic one.
        if xml.contains("name=\"driver.drive_torque\"") && xml.contains("name=\"driver.brake_torque\"") {
            let parked = [("fmu.initial_speed", 0.0), ("driver.drive_torque", 100.0), ("driver.brake_torque", 400.0)];
            points.push(moved(&fmu, &parked, None, |_, _, _| {}));
            let parked_generic: Vec<(&str, f64)> = parked.iter().copied().chain(generic.iter().copied()).collect();
            points.push(moved(&fmu, &parked_generic, None, |_, _, _| {}));
        }
        let (ni, no, pairs) = compare(&fmu, &points, 0.0);
        println!("{name}: {pairs} of {} input-output pairs have direct feedthrough", ni * no);
        // The linear kinds, at two operating points (the chassis' accelerations with the corners' forces moved by
        // a newton, the anti-roll bar with the partner's travel moved by a tenth of a millimetre).
        let step = if name == "chassis" { 1.0 } else { 1e-4 };
        let linear = check_linear_kinds(&fmu, &[vec![("fmu.initial_speed", 20.0)], vec![("fmu.initial_speed", 5.0)]], step);
        println!("{name}: {linear} dependencies declared linear checked");
    }
}
