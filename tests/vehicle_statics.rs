//! Static equilibrium: wheel loads against the lever rule from the CG position (closed form).

#[path = "common/sim.rs"]
mod common_sim;
use common_sim::*;
use wheelload::sim::assembly::Inputs;

const G: f64 = 9.81;

#[test]
fn static_wheel_loads_sum_to_weight_and_split_by_the_cg() {
    let v = vehicle_with(&["body.cg_lateral=0.02"]);
    let p = &v.params;
    let mut sim = flat_sim(&v, 0.0);
    let inp = Inputs { brake_torque: 2000.0, ..Default::default() };
    hold(&mut sim, &inp, 4.0);
    let s = Snapshot::take(&mut sim, &inp);
    let fz = |c: &str| s.get(&format!("tire.{c}.Fz"));
    let total = fz("FL") + fz("FR") + fz("RL") + fz("RR");
    let (muf, mur) = (p.axle.front.unsprung_mass, p.axle.rear.unsprung_mass);
    let m = p.body.mass + 2.0 * (muf + mur);
    assert!((total / (m * G) - 1.0).abs() < 1e-3, "sum {total} vs m g {}", m * G);

    // Lever rule: sprung mass at (a from front axle, y_cg), unsprung masses over their axles.
    let (l, a, y) = (p.body.wheelbase, p.body.cg_to_front_axle, p.body.cg_lateral);
    let front = p.body.mass * G * (l - a) / l + 2.0 * muf * G;
    let rear = p.body.mass * G * a / l + 2.0 * mur * G;
    let front_sim = fz("FL") + fz("FR");
    let rear_sim = fz("RL") + fz("RR");
    assert!((front_sim / front - 1.0).abs() < 1e-3, "front {front_sim} vs {front}");
    assert!((rear_sim / rear - 1.0).abs() < 1e-3, "rear {rear_sim} vs {rear}");
    // Left/right: moment of the sprung weight about the centreline, carried over each axle's track.
    let left_front = 0.5 * (p.body.mass * G * (l - a) / l) * (1.0 + 2.0 * y / p.axle.front.track) + muf * G;
    assert!((fz("FL") / left_front - 1.0).abs() < 1e-3, "FL {} vs {left_front}", fz("FL"));

    // The wheel-centre (WFT) load is the contact load less the weight of rim and tyre outboard of the WFT.
    let wft = s.get("wheel.FL.Fz");
    assert!((wft - (fz("FL") - p.axle.front.wheel_mass * G)).abs() < 1e-3 * wft, "wft {wft}");
    // The car sits at design ride height, within what the static equilibrium moves it from the lever-rule
    // design (the K&C curves and the tyre radii: a fraction of a millimetre).
    for c in ["FL", "FR", "RL", "RR"] {
        let z = s.get(&format!("susp.{c}.travel"));
        assert!(z.abs() < 1e-3, "{c} travel {z}");
    }
}
