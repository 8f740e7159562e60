//! Effect study (the thesis's last step): a manoeuvre run with every key-link effect on, then once with each
//! switched off, all else equal; for every wheel-centre load channel the change of peak, RMS (about the
//! mean) and rainflow pseudo-damage (Basquin exponent k) when the effect is removed.

use crate::analysis::error::AnalysisError;
use crate::analysis::rainflow;
use crate::model::vehicle::Vehicle;
use crate::sim::maneuver::Maneuver;
use crate::sim::record::Record;
use crate::sim::run::{run, RunOptions};
use std::path::Path;

/// One effect's influence on one channel.
#[derive(Debug, Clone, serde::Serialize)]
pub struct Influence {
    pub effect: String,
    pub channel: String,
    /// Peak |x| with all effects on, and with this one off.
    pub peak_all: f64,
    pub peak_without: f64,
    pub rms_all: f64,
    pub rms_without: f64,
    /// Pseudo-damage with the effect off over pseudo-damage with all on.
    pub damage_ratio: f64,
}

pub struct Study {
    pub maneuver: String,
    pub effects: Vec<String>,
    pub all_on: Record,
    pub without: Vec<Record>,
    pub rows: Vec<Influence>,
}

/// The wheel-centre load channels of a record.
pub fn wheel_load_channels(rec: &Record) -> Vec<String> {
    rec.names
        .iter()
        .filter(|n| n.starts_with("wheel.") && ["Fx", "Fy", "Fz", "Mx", "My", "Mz"].iter().any(|q| n.ends_with(&format!(".{q}"))))
        .cloned()
        .collect()
}

/// Peak |x| and RMS about the mean.
pub fn peak_and_rms(x: &[f64]) -> (f64, f64) {
    let peak = x.iter().fold(0.0f64, |a, v| a.max(v.abs()));
    let mean = x.iter().sum::<f64>() / x.len().max(1) as f64;
    let rms = (x.iter().map(|v| (v - mean).powi(2)).sum::<f64>() / x.len().max(1) as f64).sqrt();
    (peak, rms)
}

pub fn run_study(vehicle: &Vehicle, m: &Maneuver, base: &Path, effects: &[String], basquin: f64, progress: &dyn Fn(&str)) -> Result<Study, AnalysisError> {
    let opt = RunOptions { sample_rate: None, progress: false };
    let with = |on: &[&String]| -> Result<Record, AnalysisError> {
        let mut v = vehicle.clone();
        for e in effects {
            v.set_value(&format!("effects.{e}.enabled"), if on.contains(&e) { 1.0 } else { 0.0 }).map_err(|err| format!("effect '{e}': {err}"))?;
        }
        Ok(run(&v, m, base, &opt)?)
    };
    progress("all effects on");
    let all: Vec<&String> = effects.iter().collect();
    let all_on = with(&all)?;
    let channels = wheel_load_channels(&all_on);
    let mut without = Vec::new();
    let mut rows = Vec::new();
    for e in effects {
        progress(&format!("without {e}"));
        let on: Vec<&String> = effects.iter().filter(|x| *x != e).collect();
        let rec = with(&on)?;
        for ch in &channels {
            let a = all_on.channel(ch).ok_or("channel")?;
            let b = rec.channel(ch).ok_or("channel")?;
            let (pa, ra) = peak_and_rms(&a);
            let (pb, rb) = peak_and_rms(&b);
            let da = rainflow::pseudo_damage(&a, basquin);
            let db = rainflow::pseudo_damage(&b, basquin);
            rows.push(Influence {
                effect: e.clone(),
                channel: ch.clone(),
                peak_all: pa,
                peak_without: pb,
                rms_all: ra,
                rms_without: rb,
                damage_ratio: if da > 0.0 { db / da } else { f64::NAN },
            });
        }
        without.push(rec);
    }
    Ok(Study { maneuver: m.name.clone(), effects: effects.to_vec(), all_on, without, rows })
}

impl Study {
    /// The table: per effect, the channels whose peak, RMS or damage change most when it is removed.
    pub fn table(&self, per_effect: usize) -> String {
        let mut s = format!(
            "effect study on {}: change of each wheel-centre load when the effect is switched off (all others on)\n{:<18} {:<14} {:>10} {:>10} {:>9} {:>10} {:>10} {:>9} {:>9}\n",
            self.maneuver, "effect", "channel", "peak all", "peak w/o", "Δpeak %", "rms all", "rms w/o", "Δrms %", "D w/o/D"
        );
        for e in &self.effects {
            let mut rows: Vec<&Influence> = self.rows.iter().filter(|r| &r.effect == e).collect();
            let score = |r: &Influence| ((r.rms_without - r.rms_all) / r.rms_all.max(1e-9)).abs().max(r.damage_ratio.ln().abs() / 5.0);
            rows.sort_by(|a, b| score(b).partial_cmp(&score(a)).unwrap_or(std::cmp::Ordering::Equal));
            for r in rows.iter().take(per_effect) {
                s.push_str(&format!(
                    "{:<18} {:<14} {:>10.1} {:>10.1} {:>+9.2} {:>10.1} {:>10.1} {:>+9.2} {:>9.3}\n",
                    r.effect,
                    r.channel,
                    r.peak_all,
                    r.peak_without,
                    100.0 * (r.peak_without / r.peak_all.max(1e-9) - 1.0),
                    r.rms_all,
                    r.rms_without,
                    100.0 * (r.rms_without / r.rms_all.max(1e-9) - 1.0),
                    r.damage_ratio
                ));
            }
        }
        s
    }
}
