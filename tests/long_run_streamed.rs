//! A run is streamed: `simulate` writes its samples as it produces them and keeps only the metrics' running
//! state, so its peak memory does not grow with the duration. Measured on the child process (its maximum
//! resident set, from `wait4`) for the random road over 60 s and over 600 s; the 600 s CSV holds every sample,
//! and the metrics printed are those of the record read back. The metrics computed while running equal those of
//! the whole record for every kind of metric, so no channel a metric reads is left out of what it keeps.

#[path = "common/cli.rs"]
mod common_cli;
use common_cli::{scratch_in, wheelload};
use std::path::Path;
use std::process::{Command, Stdio};
use wheelload::sim::assembly::{SteeringInput, VehicleModel};
use wheelload::sim::metrics::{self, sink::MetricsSink};
use wheelload::sim::record::Record;
use wheelload::sim::record_sink::Tee;
use wheelload::sim::run::{run_into, RunOptions};

/// Runs `cmd` to its end; (exited with 0, the child's peak resident memory in kB). The peak is the kernel's
/// high-water mark of the child's own memory (`VmHWM` in /proc/PID/status), read every 10 ms while it runs
/// (the `wait4` figure would count the test process's memory the child was forked from).
fn run_measured(cmd: &mut Command, log: &Path) -> (bool, u64) {
    let mut child = cmd.stdout(std::fs::File::create(log).unwrap()).stderr(Stdio::null()).spawn().unwrap();
    let status = format!("/proc/{}/status", child.id());
    let mut peak = 0;
    loop {
        let hwm = std::fs::read_to_string(&status)
            .ok()
            .and_then(|s| s.lines().find_map(|l| l.strip_prefix("VmHWM:").and_then(|v| v.trim().trim_end_matches("kB").trim().parse().ok())));
        peak = peak.max(hwm.unwrap_or(0));
        if let Some(exit) = child.try_wait().unwrap() {
            return (exit.success(), peak);
        }
        std::thread::sleep(std::time::Duration::from_millis(10));
    }
}

#[test]
fn a_ten_times_longer_run_needs_no_more_memory() {
    let dir = scratch_in("streamed", "memory");
    let road = wheelload().args(["maneuvers", "iso8608_road"]).output().unwrap();
    let text = String::from_utf8(road.stdout).unwrap();
    assert!(text.contains("\nduration = 60.0"), "{text}");
    let rate = 100.0;
    let mut peaks = Vec::new();
    for duration in [60.0, 600.0] {
        let m = dir.join(format!("road_{duration}.toml"));
        std::fs::write(&m, text.replace("\nduration = 60.0", &format!("\nduration = {duration:.1}"))).unwrap();
        let (out, json) = (dir.join(format!("road_{duration}.csv")), dir.join(format!("road_{duration}.json")));
        let mut cmd = wheelload();
        cmd.args(["simulate", "--quiet", "--maneuver"]).arg(&m).arg("--out").arg(&out).arg("--json").arg(&json).args(["--sample-rate", &rate.to_string()]);
        let (ok, peak_kb) = run_measured(&mut cmd, &dir.join("log.txt"));
        assert!(ok, "simulate of {duration} s failed: {}", std::fs::read_to_string(dir.join("log.txt")).unwrap_or_default());
        println!(
            "{duration:>5} s of iso8608_road at {rate} Hz: peak resident memory {:.1} MB, CSV {:.1} MB",
            peak_kb as f64 / 1024.0,
            std::fs::metadata(&out).unwrap().len() as f64 / 1e6
        );
        peaks.push(peak_kb as f64);
        if duration == 600.0 {
            let rec = Record::read_csv(&out).unwrap();
            assert_eq!(rec.len(), (duration * rate) as usize + 1, "every sample is in the file");
            assert!((rec.time[rec.len() - 1] - duration).abs() < 1e-6, "ends at {}", rec.time[rec.len() - 1]);
            let (m, _) = wheelload::sim::maneuver::load(m.to_str().unwrap()).unwrap();
            let car = VehicleModel::new(&wheelload::model::vehicle::Vehicle::default_car(), SteeringInput::Angle).unwrap();
            let info = wheelload::sim::run::vehicle_info(&car);
            let expected = metrics::compute(&m, &rec, &info).unwrap();
            let printed: serde_json::Value = serde_json::from_str(&std::fs::read_to_string(&json).unwrap()).unwrap();
            for metric in &expected.values {
                let got = printed["values"].as_array().unwrap().iter().find(|v| v["name"] == metric.name.as_str()).unwrap()["value"].as_f64().unwrap();
                assert!((got - metric.value).abs() <= 1e-9 * metric.value.abs().max(1.0), "{}: {got} streamed, {} from the file", metric.name, metric.value);
            }
        }
    }
    // Held in memory, the 600 s record alone (60,001 samples of 170 channels) would add about 80 MB.
    let ratio = peaks[1] / peaks[0];
    println!("peak memory ratio 600 s / 60 s: {ratio:.3}");
    assert!(ratio < 1.15, "the peak memory grows with the duration: {:.1} MB for 60 s, {:.1} MB for 600 s", peaks[0] / 1024.0, peaks[1] / 1024.0);
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn metrics_computed_while_running_equal_those_of_the_whole_record() {
    let vehicle = wheelload::model::vehicle::Vehicle::default_car();
    for name in ["iso7401_step", "iso7401_pulse", "iso4138_circle", "braking", "ride_bump"] {
        let (m, base) = wheelload::sim::maneuver::load(name).unwrap();
        let mut record = Record::default();
        let mut streamed = MetricsSink::new(m.metrics_spec());
        let summary = run_into(&vehicle, &m, &base, &RunOptions { sample_rate: None, progress: false }, &mut Tee(&mut record, &mut streamed)).unwrap();
        let whole = metrics::compute(&m, &record, &summary.info).unwrap();
        assert!(!whole.values.is_empty(), "{name}: no metrics");
        let streamed = streamed.finish(&summary.info).unwrap();
        assert_eq!(streamed.values.len(), whole.values.len(), "{name}");
        for (a, b) in streamed.values.iter().zip(&whole.values) {
            assert!(
                a.name == b.name && (a.value.to_bits() == b.value.to_bits() || (a.value.is_nan() && b.value.is_nan())),
                "{name}: {a:?} streamed, {b:?} from the record"
            );
        }
    }
}
