//! The effective road of tandem elliptical cams (`tire.enveloping`) on the vehicle: over the 25 mm half-round
//! cleat at 40 km/h the front wheel must feel the cleat earlier than the point contact does — the front cam's
//! contour meets the cleat top d ≈ 0.10 m before its centre, which runs l_s ahead of the wheel centre — and with
//! a lower, longer load peak (the enveloping filter of real tyres); on flat road nothing changes.
#[path = "common/sim.rs"]
mod common_sim;
use common_sim::*;
use wheelload::sim::maneuver;
use wheelload::sim::run::{run, RunOptions};

fn front_load(sets: &[&str]) -> (Vec<f64>, Vec<f64>) {
    let (m, dir) = maneuver::load("study_cleat").unwrap();
    let rec = run(&vehicle_with(sets), &m, &dir, &RunOptions { sample_rate: Some(1000.0), progress: false }).unwrap();
    (rec.time.clone(), rec.channel("wheel.FL.Fz").unwrap())
}

/// First time the load leaves its static value by more than 3 %, and the peak.
fn onset_and_peak(t: &[f64], fz: &[f64]) -> (f64, f64) {
    let stat = fz[t.iter().position(|&x| x > 1.0).unwrap()];
    let k = fz.iter().zip(t).position(|(f, &x)| x > 1.0 && (f - stat).abs() > 0.03 * stat).unwrap();
    (t[k], fz.iter().cloned().fold(f64::MIN, f64::max))
}

#[test]
fn cams_feel_the_cleat_earlier_and_softer_than_the_point_contact() {
    let (t, point) = front_load(&[]);
    let (_, cams) = front_load(&["tire.enveloping.enabled=true"]);
    let (t_point, peak_point) = onset_and_peak(&t, &point);
    let (t_cams, peak_cams) = onset_and_peak(&t, &cams);
    let v = 40.0 / 3.6;
    let lead = (t_point - t_cams) * v;
    println!("onset: point {t_point:.4} s, cams {t_cams:.4} s (lead {lead:.3} m); peak Fz {peak_point:.0} N -> {peak_cams:.0} N");
    // The cams feel it l_s (0.8 × the 0.11 m half contact length) plus most of d ≈ 0.10 m earlier.
    assert!(lead > 0.1 && lead < 0.25, "lead {lead} m");
    assert!(peak_cams < 0.9 * peak_point, "peak {peak_cams} vs {peak_point}");
    // Before the cleat (flat road) the two contacts are the same to rounding.
    let k = t.iter().position(|&x| x > 1.0).unwrap();
    assert!((cams[k] - point[k]).abs() < 1e-6 * point[k]);
}
