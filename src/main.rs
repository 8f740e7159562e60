//! The `wheelload` command line.

use clap::{Parser, Subcommand};
use std::path::{Path, PathBuf};
use std::process::ExitCode;
use wheelload::cli;

#[derive(Parser)]
#[command(name = "wheelload", version, about = "Full-vehicle wheel-centre load model from K&C characteristics, with FMI 2.0 export")]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {
    /// Simulate a manoeuvre and write every output channel as CSV.
    Simulate {
        /// Vehicle file (TOML); the embedded default C-segment car when omitted.
        #[arg(long)]
        vehicle: Option<PathBuf>,
        /// A built-in manoeuvre name (`wheelload maneuvers`) or a manoeuvre file (TOML).
        #[arg(long)]
        maneuver: String,
        /// Override a vehicle parameter, e.g. `--set axle.front.spring.rate=30000` (repeatable).
        #[arg(long = "set", value_name = "KEY=VALUE")]
        set: Vec<String>,
        /// Output CSV file.
        #[arg(long)]
        out: PathBuf,
        /// Also write the manoeuvre's metrics as JSON.
        #[arg(long)]
        json: Option<PathBuf>,
        /// Recording rate in Hz (default: the manoeuvre's).
        #[arg(long)]
        sample_rate: Option<f64>,
        /// No progress bar.
        #[arg(long)]
        quiet: bool,
    },
    /// Export the full vehicle as an FMI 2.0 co-simulation FMU, or subsystem FMUs and an SSP.
    Export {
        /// Vehicle file (TOML); the embedded default when omitted.
        #[arg(long)]
        vehicle: Option<PathBuf>,
        /// Override a vehicle parameter (repeatable).
        #[arg(long = "set", value_name = "KEY=VALUE")]
        set: Vec<String>,
        /// Put this manoeuvre's road (built-in name or file) into the FMU's resources as its internal road.
        #[arg(long)]
        road_from: Option<String>,
        /// Export one subsystem instead of the full vehicle: tire, corner, steering or chassis.
        #[arg(long, value_name = "KIND", conflicts_with = "split")]
        subsystem: Option<String>,
        /// Corner(s) of a per-wheel subsystem (FL FR RL RR); all four when omitted.
        #[arg(long, num_args = 1.., value_name = "CORNER")]
        corner: Vec<String>,
        /// With --subsystem tire: the tyre property file (.tir) to export; without --vehicle, a tyre on its own
        /// (a supplier's, carrying nothing of any car).
        #[arg(long, value_name = "TIR")]
        tire: Option<PathBuf>,
        /// With --subsystem: a protected FMU, its data packed unreadable, only the exposed parameters variables.
        #[arg(long)]
        protect: bool,
        /// With --protect: the parameters (keys) the FMU exposes; default the calibration scales (keys ending in
        /// _scale or _ratio, effect amplitudes).
        #[arg(long, num_args = 1.., value_name = "KEY", requires = "protect")]
        expose: Vec<String>,
        /// Export every subsystem and an .ssp that reconnects them (`--out` is then a directory).
        #[arg(long)]
        split: bool,
        /// Output FMU file (a directory for --split or several corners).
        #[arg(long, default_value = "wheelload.fmu")]
        out: PathBuf,
        /// Also write what was exported (paths, GUIDs, variable counts, the SSP) as JSON.
        #[arg(long)]
        json: Option<PathBuf>,
    },
    /// Print the default vehicle file with every parameter documented.
    Params {
        /// Print this vehicle file's full parameter set instead of the default.
        #[arg(long)]
        vehicle: Option<PathBuf>,
    },
    /// Run a rig with prescribed inputs: suspension_bench (corner fixed at the body, wheel centre moved), kc_rig,
    /// steering_rig or tire_rig (standing pad, or a flat-track with --speed).
    Rig {
        /// Rig name: suspension_bench, kc_rig, steering_rig or tire_rig.
        name: String,
        #[arg(long)]
        vehicle: Option<PathBuf>,
        #[arg(long = "set", value_name = "KEY=VALUE")]
        set: Vec<String>,
        /// Corner on the rig.
        #[arg(long, default_value = "FL")]
        corner: String,
        /// Input time history (CSV with `time` and `susp.<corner>.travel` in m).
        #[arg(long)]
        input: Option<PathBuf>,
        /// Built-in program instead of an input file (suspension_bench: triangle, sweep; kc_rig: bounce,
        /// lateral_compliance; steering_rig: sweep; tire_rig: vertical, longitudinal, lateral, yaw).
        #[arg(long)]
        program: Option<String>,
        /// steering_rig: stiffness of the tyre stand-in at the rack (N/m).
        #[arg(long, default_value_t = 30000.0)]
        rack_stiffness: f64,
        /// steering_rig: vehicle speed for the assist's speed gain (m/s, default 10); tire_rig: belt speed of the
        /// flat-track (m/s, default 0: the standing pad).
        #[arg(long)]
        speed: Option<f64>,
        /// Also write a JSON summary of the record (per channel: unit, min, max, mean).
        #[arg(long)]
        json: Option<PathBuf>,
        /// Output CSV.
        #[arg(long)]
        out: PathBuf,
    },
    /// Effect study: run a manoeuvre with every key-link effect on, then each off, and compare the wheel loads.
    Study {
        #[arg(long)]
        vehicle: Option<PathBuf>,
        #[arg(long = "set", value_name = "KEY=VALUE")]
        set: Vec<String>,
        /// Manoeuvre (built-in name or file); study_cleat, study_slow_rough, study_large_bump, study_weave excite each link.
        #[arg(long)]
        maneuver: String,
        /// Comma-separated effects (default: the whole catalogue).
        #[arg(long)]
        effects: Option<String>,
        /// Basquin exponent of the pseudo-damage.
        #[arg(long, default_value_t = 5.0)]
        basquin: f64,
        /// HTML page with the table and overlays.
        #[arg(long)]
        out: Option<PathBuf>,
        #[arg(long)]
        json: Option<PathBuf>,
    },
    /// Identify parameters from rig records (suspension_bench: static stage from slow triangle waves, then
    /// dynamic stage from sine sweeps); prints values with standard deviations, writes the updated vehicle.
    Fit {
        /// Rig the records come from (suspension_bench with --static/--dynamic, kc_rig with --input), or an
        /// experiment TOML of any rig (with --add EFFECT and/or --free KEY).
        rig: String,
        #[arg(long)]
        vehicle: Option<PathBuf>,
        #[arg(long = "set", value_name = "KEY=VALUE")]
        set: Vec<String>,
        #[arg(long, default_value = "FL")]
        corner: String,
        /// Quasi-static record(s): CSV with time, susp.<corner>.travel (m), bench.force (N).
        #[arg(long = "static")]
        quasi_static: Vec<PathBuf>,
        /// Dynamic record(s) (sine sweeps), same columns.
        #[arg(long)]
        dynamic: Vec<PathBuf>,
        /// kc_rig record: CSV with time, susp.<corner>.travel, optional tire.<corner>.Fx/Fy/Mz and any of
        /// wheel.<corner>.toe/camber/lateral/longitudinal (as `wheelload rig kc_rig` writes).
        #[arg(long)]
        input: Option<PathBuf>,
        /// kc_rig: fit the K&C curves only, without the K&C hysteresis effect.
        #[arg(long)]
        no_hysteresis: bool,
        /// Refit the experiment with this effect of the catalogue added (see `wheelload effects`).
        #[arg(long, value_name = "EFFECT")]
        add: Option<String>,
        /// Further parameters to free in the refit, by key (repeatable).
        #[arg(long = "free", value_name = "KEY")]
        free: Vec<String>,
        /// Experiment fits: the static parameters first on the record's quasi-static part, then the dynamic
        /// ones on all of it (the suspension bench's own fit is staged by its --static/--dynamic records).
        #[arg(long)]
        staged: bool,
        /// Write the vehicle file with the fitted parameters.
        #[arg(long)]
        out: Option<PathBuf>,
        #[arg(long)]
        json: Option<PathBuf>,
    },
    /// One self-contained HTML page for an experiment: metrics, overlays, loops, residual maps, the
    /// diagnosis and the error before and after the refit with the named (or --add) effect.
    Report {
        experiment: PathBuf,
        #[arg(long, default_value = "report.html")]
        out: PathBuf,
        #[arg(long, value_name = "EFFECT")]
        add: Option<String>,
        #[arg(long)]
        json: Option<PathBuf>,
    },
    /// The whole loop on an embedded data set with a hidden effect: export the FMU, compare, diagnose,
    /// refit with the effect, report.
    Demo {
        #[arg(long, default_value = "out/demo")]
        out: PathBuf,
        #[arg(long)]
        json: Option<PathBuf>,
    },
    /// Compare the model with measurements (an experiment TOML): per-channel NRMSE, peak error, correlation,
    /// ISO/TS 18571 rating, pseudo-damage ratio, verdict; worst windows with their events; residual map.
    Compare {
        experiment: PathBuf,
        #[arg(long)]
        json: Option<PathBuf>,
    },
    /// Rank the catalogue's effects by the share of the residual each explains after the base parameters
    /// re-tune (orthogonalised sensitivities), confirm the best by a refit (an experiment of any rig).
    Diagnose {
        experiment: PathBuf,
        #[arg(long)]
        json: Option<PathBuf>,
    },
    /// Run a design of experiments: manoeuvres x factors (vehicle parameters, effect switches, manoeuvre keys),
    /// one row of wheel-load peaks, RMS and pseudo-damage per run in DIR/runs.csv.
    Sweep {
        /// The sweep spec (TOML); `wheelload sweep --example` prints a documented one.
        #[arg(required_unless_present = "example")]
        spec: Option<PathBuf>,
        /// Output directory (new or empty; with --resume, the sweep's own).
        #[arg(long, required_unless_present_any = ["example", "worker_run"])]
        out: Option<PathBuf>,
        /// Runs at once (default: every core).
        #[arg(long, conflicts_with = "dask")]
        workers: Option<usize>,
        /// Run on a dask.distributed cluster at this scheduler address (tcp://host:8786); its workers read the
        /// spec and the files it names at the same paths.
        #[arg(long, value_name = "ADDRESS")]
        dask: Option<String>,
        /// The Python with dask.distributed, for --dask.
        #[arg(long, default_value = "python3", requires = "dask")]
        python: String,
        /// Runs N,M,... of the spec alone, each row printed as a JSON line (what a cluster worker runs).
        #[arg(long, hide = true, value_name = "N,M,...", conflicts_with_all = ["out", "resume", "json", "dask"])]
        worker_run: Option<String>,
        /// Continue the sweep in --out: its finished runs are kept, the rest run.
        #[arg(long)]
        resume: bool,
        /// Also write every run as JSON.
        #[arg(long)]
        json: Option<PathBuf>,
        /// No progress bar.
        #[arg(long)]
        quiet: bool,
        /// Print a documented example spec on the embedded default, to copy and change.
        #[arg(long, conflicts_with_all = ["spec", "out", "workers", "resume", "json", "dask", "worker_run"])]
        example: bool,
    },
    /// List the physical effects (the thesis's key-link models) with their keys and residual signatures.
    Effects,
    /// List the built-in manoeuvres, or print one as a file to copy.
    Maneuvers {
        /// Print this built-in manoeuvre's TOML.
        show: Option<String>,
    },
}

/// The files a command reads as its command line names them, the files it writes and the directories it writes
/// into, for the output transaction (`wheelload::output::begin`).
fn paths(c: &Command) -> (Vec<PathBuf>, Vec<PathBuf>, Vec<PathBuf>) {
    let some = |p: &[&Option<PathBuf>]| -> Vec<PathBuf> { p.iter().filter_map(|p| (*p).clone()).collect() };
    // A manoeuvre, road or rig argument is a file when one of that name exists (else a built-in's name).
    let file = |name: &str| -> Option<PathBuf> { Path::new(name).is_file().then(|| PathBuf::from(name)) };
    match c {
        Command::Simulate { vehicle, maneuver, out, json, .. } => {
            ([some(&[vehicle]), file(maneuver).into_iter().collect()].concat(), [vec![out.clone()], some(&[json])].concat(), vec![])
        }
        Command::Export { vehicle, road_from, split, out, json, tire, .. } => {
            let inputs = [some(&[vehicle, tire]), road_from.as_deref().and_then(file).into_iter().collect()].concat();
            // An export of several FMUs writes into a directory.
            if *split || out.is_dir() {
                (inputs, some(&[json]), vec![out.clone()])
            } else {
                (inputs, [vec![out.clone()], some(&[json])].concat(), vec![])
            }
        }
        Command::Params { vehicle } => (some(&[vehicle]), vec![], vec![]),
        Command::Rig { vehicle, input, out, json, .. } => (some(&[vehicle, input]), [vec![out.clone()], some(&[json])].concat(), vec![]),
        Command::Study { vehicle, maneuver, out, json, .. } => ([some(&[vehicle]), file(maneuver).into_iter().collect()].concat(), some(&[out, json]), vec![]),
        Command::Fit { rig, vehicle, quasi_static, dynamic, input, out, json, .. } => {
            let inputs = [file(rig).into_iter().collect(), some(&[vehicle, input]), quasi_static.clone(), dynamic.clone()].concat();
            (inputs, some(&[out, json]), vec![])
        }
        Command::Report { experiment, out, json, .. } => (vec![experiment.clone()], [vec![out.clone()], some(&[json])].concat(), vec![]),
        Command::Demo { out, json } => (vec![], some(&[json]), vec![out.clone()]),
        Command::Compare { experiment, json } | Command::Diagnose { experiment, json } => (vec![experiment.clone()], some(&[json]), vec![]),
        Command::Sweep { spec, out, json, .. } => (some(&[spec]), some(&[json]), some(&[out])),
        Command::Effects | Command::Maneuvers { .. } => (vec![], vec![], vec![]),
    }
}

fn refs(v: &[PathBuf]) -> Vec<&Path> {
    v.iter().map(PathBuf::as_path).collect()
}

fn main() -> ExitCode {
    let cli = Cli::parse();
    let (inputs, files, dirs) = paths(&cli.command);
    if let Err(e) = wheelload::output::begin(&refs(&inputs), &refs(&files), &refs(&dirs)) {
        eprintln!("error: {e}");
        return ExitCode::FAILURE;
    }
    let result = match cli.command {
        Command::Simulate { vehicle, maneuver, set, out, json, sample_rate, quiet } => cli::simulate::run(&cli::simulate::Args {
            vehicle: vehicle.as_deref(),
            maneuver: &maneuver,
            set: &set,
            out: &out,
            json: json.as_deref(),
            sample_rate,
            progress: !quiet,
        }),
        Command::Export { vehicle, set, road_from, subsystem, corner, tire, protect, expose, split, out, json } => cli::export::run(&cli::export::Args {
            json: json.as_deref(),
            tire: tire.as_deref(),
            protect: protect.then_some(expose.as_slice()),
            vehicle: vehicle.as_deref(),
            set: &set,
            road_from: road_from.as_deref(),
            subsystem: subsystem.as_deref(),
            corners: &corner,
            split,
            out: &out,
        }),
        Command::Params { vehicle } => cli::params(vehicle.as_deref().map(Path::new)),
        Command::Effects => cli::effects(),
        Command::Diagnose { experiment, json } => cli::diagnose(&experiment, json.as_deref()),
        Command::Compare { experiment, json } => {
            wheelload::analysis::compare::compare_command(&experiment, json.as_deref()).map(|report| print!("{report}")).map_err(Into::into)
        }
        Command::Fit { rig, add: Some(effect), free, staged, out, json, .. } => {
            cli::close_loop::fit_experiment(Path::new(&rig), Some(&effect), &free, staged, out.as_deref(), json.as_deref())
        }
        Command::Fit { rig, add: None, free, staged, out, json, .. } if Path::new(&rig).is_file() => {
            cli::close_loop::fit_experiment(Path::new(&rig), None, &free, staged, out.as_deref(), json.as_deref())
        }
        Command::Fit { staged: true, rig, .. } => {
            Err(format!("fit {rig}: --staged is for experiment files (the suspension bench fit is staged by its --static and --dynamic records)").into())
        }
        Command::Fit { rig, vehicle, set, corner, quasi_static, dynamic, input, no_hysteresis, out, json, .. } => cli::fit::run(&cli::fit::Args {
            rig: &rig,
            vehicle: vehicle.as_deref(),
            set: &set,
            corner: &corner,
            quasi_static: &quasi_static,
            dynamic: &dynamic,
            input: input.as_deref(),
            hysteresis: !no_hysteresis,
            out: out.as_deref(),
            json: json.as_deref(),
        }),
        Command::Report { experiment, out, add, json } => cli::close_loop::report_command(&experiment, &out, add.as_deref(), json.as_deref()),
        Command::Demo { out, json } => cli::close_loop::demo(&out, json.as_deref()),
        Command::Study { vehicle, set, maneuver, effects, basquin, out, json } => cli::study::run(&cli::study::Args {
            vehicle: vehicle.as_deref(),
            set: &set,
            maneuver: &maneuver,
            effects: effects.as_deref(),
            basquin,
            html: out.as_deref(),
            json: json.as_deref(),
        }),
        Command::Rig { name, vehicle, set, corner, input, program, rack_stiffness, speed, json, out } => cli::rig::run(&cli::rig::Args {
            json: json.as_deref(),
            rack_stiffness,
            speed,
            name: &name,
            vehicle: vehicle.as_deref(),
            set: &set,
            corner: &corner,
            input: input.as_deref(),
            program: program.as_deref(),
            out: &out,
        }),
        Command::Maneuvers { show } => cli::maneuvers(show.as_deref()),
        Command::Sweep { example: true, .. } => {
            print!("{}", cli::sweep::EXAMPLE);
            Ok(())
        }
        Command::Sweep { spec, worker_run: Some(runs), .. } => cli::sweep::worker_run(spec.as_deref().expect("required without --example"), &runs),
        Command::Sweep { spec, out, workers, dask, python, resume, json, quiet, .. } => cli::sweep::run(&cli::sweep::Args {
            spec: spec.as_deref().expect("required without --example"),
            out: out.as_deref().expect("required without --example or --worker-run"),
            workers,
            dask: dask.as_deref(),
            python: &python,
            resume,
            json: json.as_deref(),
            quiet,
        }),
    };
    // Every output is committed together, or none is.
    let committed = wheelload::output::finish(result.is_ok());
    let result = result.and_then(|()| committed.map_err(|e| e.to_string().into()));
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("error: {}", wheelload::error::chain(&e));
            ExitCode::FAILURE
        }
    }
}
