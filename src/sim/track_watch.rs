//! What a run should tell about the road it drove: a wheel that left its own track of a two-track road (from there
//! it reads the other side's profile, and the left-right difference that rolls the car is gone), and a road that
//! repeated within the run.

use crate::model::corner::Corner;
use crate::sim::simulation::Simulation;

/// Watches the wheels' contact points at the recorded samples.
#[derive(Debug, Default)]
pub struct TrackWatch {
    /// Per wheel, where it first left its track: (t, y).
    left_track: [Option<(f64, f64)>; 4],
    start_x: Option<f64>,
    end_x: f64,
}

impl TrackWatch {
    /// At a sample, just after `sim.refresh`.
    pub fn observe(&mut self, sim: &Simulation) {
        let ev = sim.evaluation();
        for c in Corner::ALL {
            let p = ev.corners[c.index()].contact.point;
            let left = c.side() > 0.0;
            if self.left_track[c.index()].is_none() && !sim.road.on_own_track(p.x, p.y, left) {
                self.left_track[c.index()] = Some((sim.t, p.y));
            }
        }
        let x = ev.corners[Corner::FL.index()].contact.point.x;
        self.start_x.get_or_insert(x);
        self.end_x = x;
    }

    /// The notes of the run (none when nothing happened).
    pub fn notes(&self, sim: &Simulation) -> Vec<String> {
        let mut notes = Vec::new();
        let off: Vec<String> =
            Corner::ALL.iter().filter_map(|c| self.left_track[c.index()].map(|(t, y)| format!("{} at t = {t:.1} s (y = {y:.2} m)", c.name()))).collect();
        if !off.is_empty() {
            notes.push(format!(
                "wheels left their own track of the two-track road: {}; from there a wheel reads the other side's profile. \
                 Keep the car on its line with a path driver (`[steering] kind = \"path\"`, `straight = true`)",
                off.join(", ")
            ));
        }
        if let (Some(period), Some(x0)) = (sim.road.repeats_after(), self.start_x) {
            let covered = self.end_x - x0;
            if covered > period {
                notes
                    .push(format!("the road repeats every {period} m and the run covered {covered:.0} m: from {period} m on it drives the same profile again"));
            }
        }
        notes
    }
}
