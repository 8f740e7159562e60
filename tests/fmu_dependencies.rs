//! ModelStructure `dependencies` (direct feedthrough) of the full-vehicle FMU and of every subsystem FMU of the
//! split export, checked through the Rust `fmi` crate as importer at operating points other than those the export
//! probed (`fmi::feedthrough`): random points from other seeds, another speed, a steering manoeuvre under way,
//! inputs moved by another amount. Moving one input moves exactly the outputs that list it, within a band of
//! relative change where a negligible coupling and amplified rounding cannot be told apart; and the listing is not
//! "everything" (the point of declaring it: a master can order the split system's members).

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

/// The declaration counts a dependency from a relative change of `feedthrough::DECLARED_CHANGE` on (a 1 % move of
/// the input); a change ten times that is one a master must not miss, a change below it is within the band where
/// rounding amplified by a cancellation and a real but negligible coupling cannot be told apart.
const MISSED_CHANGE: f64 = 10.0 * wheelload::fmi::feedthrough::DECLARED_CHANGE;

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
                if change >= wheelload::fmi::feedthrough::DECLARED_CHANGE {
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
    let mut points = Vec::new();
    for (mode, road) in [(0.0, 0.0), (1.0, 0.0), (0.0, 1.0), (1.0, 1.0)] {
        let setup = [
            ("fmu.initial_speed", 27.0),
            ("fmu.steering_mode", mode),
            ("fmu.external_road", road),
            ("driver.drive_torque", 150.0),
            ("driver.brake_torque", 40.0),
            ("road.FL.height", 0.004),
            ("road.RR.height", -0.002),
        ];
        let steer = |inst: &mut InstanceCS, vr: &dyn Fn(&str) -> u32, t: f64| {
            inst.set_real(&[vr("driver.sw_angle"), vr("driver.sw_torque")], &[0.3 * (2.0 * t).sin(), 3.0 * (2.0 * t).sin()]).unwrap();
        };
        points.push(moved(&fmu, &setup, None, steer));
    }
    let (ni, no, pairs) = compare(&fmu, &points, 0.0);
    println!("full vehicle: {pairs} of {} input-output pairs have direct feedthrough", ni * no);
}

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
fn random_point(fmu: &Path, seed: u64) -> Vec<BTreeMap<usize, f64>> {
    use rand::{Rng, SeedableRng};
    let rng = std::cell::RefCell::new(rand_chacha::ChaCha8Rng::seed_from_u64(seed));
    let speed = if seed % 2 == 1 { rng.borrow_mut().random_range(2.0..30.0) } else { 0.0 };
    let off = |start: f64, nominal: f64| {
        let share: f64 = rng.borrow_mut().random_range(-0.1..0.1);
        start + share * if start == 0.0 { nominal } else { nominal.min(start.abs()) }
    };
    moved(fmu, &[("fmu.initial_speed", speed)], Some(&off), |_, _, _| {})
}

/// At the points the export's probes are drawn like (random) but from other seeds, and at structured ones (a
/// speed and shares of the nominal values the export does not use), every subsystem FMU's outputs move with the
/// inputs they list and no other.
#[test]
fn every_subsystem_fmu_declares_the_inputs_each_output_moves_with() {
    let dir = scratch_in("dependencies", "split");
    export::split(&Vehicle::default_car(), None, &wheelload::fmu::binaries::find().unwrap(), &dir).unwrap();
    for (kind, corner) in wheelload::sim::subsystem::split_members() {
        let name = kind.instance(corner);
        let fmu = dir.join(format!("{name}.fmu"));
        let mut points: Vec<_> = (7001u64..7009).map(|seed| random_point(&fmu, seed)).collect();
        for share in [0.03, 0.08] {
            points.push(moved(&fmu, &[("fmu.initial_speed", 15.0)], Some(&|start: f64, nominal: f64| shifted(start, nominal, share)), |_, _, _| {}));
        }
        // Parked with the brake holding the drive torque: the brake's reaction, whatever the drive, passes to the
        // wheel centre at once (random points rarely reach this regime; the export's probes do).
        let xml = xml_of(&fmu);
        if xml.contains("name=\"driver.drive_torque\"") && xml.contains("name=\"driver.brake_torque\"") {
            let parked = [("fmu.initial_speed", 0.0), ("driver.drive_torque", 100.0), ("driver.brake_torque", 400.0)];
            points.push(moved(&fmu, &parked, None, |_, _, _| {}));
        }
        let (ni, no, pairs) = compare(&fmu, &points, 0.02);
        println!("{name}: {pairs} of {} input-output pairs have direct feedthrough", ni * no);
    }
}
