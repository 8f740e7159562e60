//! `wheelload study`: how each key-link effect changes the wheel loads on a manoeuvre (table, JSON, HTML).

use super::CliError;
use crate::analysis::{plot, study};
use crate::sim::maneuver;
use std::path::Path;

pub struct Args<'a> {
    pub vehicle: Option<&'a Path>,
    pub set: &'a [String],
    pub maneuver: &'a str,
    pub effects: Option<&'a str>,
    pub basquin: f64,
    pub html: Option<&'a Path>,
    pub json: Option<&'a Path>,
}

pub fn run(a: &Args) -> Result<(), CliError> {
    if !(a.basquin.is_finite() && a.basquin > 0.0) {
        return Err(format!("--basquin {}: must be a positive exponent", a.basquin).into());
    }
    let known: Vec<&str> = crate::model::effects::CATALOGUE.iter().map(|e| e.name).collect();
    let effects: Vec<String> = match a.effects {
        None => known.iter().map(|s| s.to_string()).collect(),
        Some(list) => list.split(',').map(|s| s.trim().to_string()).collect(),
    };
    for e in &effects {
        if !known.contains(&e.as_str()) {
            return Err(format!("--effects: unknown effect '{e}' (wheelload effects lists them)").into());
        }
    }
    let vehicle = super::load_vehicle(a.vehicle, a.set)?;
    let (m, base) = maneuver::load(a.maneuver)?;
    let bar = indicatif::ProgressBar::new((effects.len() + 1) as u64);
    let st = study::run_study(&vehicle, &m, &base, &effects, a.basquin, &|msg| {
        bar.set_message(msg.to_string());
        bar.inc(1);
    })?;
    bar.finish_and_clear();
    print!("{}", st.table(3));
    if let Some(j) = a.json {
        let text = serde_json::to_string_pretty(&serde_json::json!({ "maneuver": st.maneuver, "basquin": a.basquin, "rows": st.rows }))?;
        crate::sim::record::write_atomic(j, text.as_bytes())?;
    }
    if let Some(h) = a.html {
        let mut page = format!(
            "<!DOCTYPE html><html><head><meta charset=\"utf-8\"><title>wheelload effect study: {0}</title>\
             <style>body{{font-family:sans-serif;max-width:72em;margin:2em auto}}pre{{font-size:85%}}</style></head><body>\
             <h1>Effect study: {0}</h1><p>{1}. Every effect of the list on, then each switched off with all else equal. \
             Pseudo-damage ratio D(without)/D(all on), Basquin exponent {2}.</p><pre>{3}</pre>",
            st.maneuver,
            m.description,
            a.basquin,
            st.table(24).replace('<', "&lt;")
        );
        let t = st.all_on.time.clone();
        for ch in ["wheel.FL.Fz", "wheel.FL.Fx", "wheel.FL.Fy", "wheel.RL.Fz"] {
            let all = st.all_on.channel(ch).ok_or("channel")?;
            let others: Vec<(String, Vec<f64>)> =
                st.effects.iter().zip(&st.without).map(|(e, r)| (format!("without {e}"), r.channel(ch).unwrap_or_default())).collect();
            let mut series: Vec<(&str, &[f64])> = vec![("all effects on", &all)];
            for (n, y) in &others {
                series.push((n.as_str(), y));
            }
            page.push_str(&plot::overlay(ch, "N", &t, &series)?);
        }
        page.push_str("</body></html>\n");
        crate::sim::record::write_atomic(h, page.as_bytes())?;
        println!("report: {}", h.display());
    }
    Ok(())
}
