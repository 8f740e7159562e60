//! Body bounce and wheel-hop frequencies against the quarter-car formulas (closed form).
//!
//! The full model reduces to two independent quarter cars per axle when the pitch inertia equals m a b
//! (dynamic index 1), the K&C curves are purely vertical and damping is removed. The undamped two-mass
//! quarter car m_s, m_u, k_w, k_t has ω² roots of m_s m_u ω⁴ − (m_s (k_w + k_t) + m_u k_w) ω² + k_w k_t = 0.

#[path = "common/sim.rs"]
mod common_sim;
use common_sim::*;
use wheelload::model::corner::Corner;
use wheelload::sim::assembly::{layout, static_deflection, Inputs};

fn quarter_car(ms: f64, mu: f64, kw: f64, kt: f64) -> (f64, f64) {
    let a = ms * mu;
    let b = ms * (kw + kt) + mu * kw;
    let c = kw * kt;
    let d = (b * b - 4.0 * a * c).sqrt();
    let w1 = ((b - d) / (2.0 * a)).sqrt();
    let w2 = ((b + d) / (2.0 * a)).sqrt();
    (w1 / (2.0 * std::f64::consts::PI), w2 / (2.0 * std::f64::consts::PI))
}

/// Frequency of the largest spectral peak of `x` (sampled at `dt`) within [lo, hi] Hz: Hann window, DTFT on a
/// fine grid, then a golden-section refinement.
fn peak_frequency(x: &[f64], dt: f64, lo: f64, hi: f64) -> f64 {
    let n = x.len();
    let mean = x.iter().sum::<f64>() / n as f64;
    let w: Vec<f64> = (0..n).map(|i| (x[i] - mean) * (0.5 - 0.5 * (2.0 * std::f64::consts::PI * i as f64 / (n - 1) as f64).cos())).collect();
    let mag = |f: f64| {
        let (mut re, mut im) = (0.0, 0.0);
        let dphi = 2.0 * std::f64::consts::PI * f * dt;
        let (c, s) = (dphi.cos(), dphi.sin());
        let (mut cr, mut ci) = (1.0, 0.0);
        for v in &w {
            re += v * cr;
            im -= v * ci;
            let nr = cr * c - ci * s;
            ci = cr * s + ci * c;
            cr = nr;
        }
        re * re + im * im
    };
    let steps = 400;
    let best = (0..=steps).map(|k| lo + (hi - lo) * k as f64 / steps as f64).max_by(|a, b| mag(*a).partial_cmp(&mag(*b)).unwrap()).unwrap();
    let (mut a, mut b) = (best - (hi - lo) / steps as f64, best + (hi - lo) / steps as f64);
    for _ in 0..40 {
        let m1 = b - 0.618 * (b - a);
        let m2 = a + 0.618 * (b - a);
        if mag(m1) > mag(m2) {
            b = m2
        } else {
            a = m1
        }
    }
    0.5 * (a + b)
}

#[test]
fn bounce_and_hop_frequencies_match_the_quarter_car() {
    let base = Vehicle0::new();
    let (a, b) = (base.a, base.l - base.a);
    let iyy = format!("body.iyy={}", base.ms * a * b);
    let mut sets: Vec<String> = vec![iyy, "tire.vertical_damping_scale=0".into()];
    for ax in ["front", "rear"] {
        for k in 1..=7 {
            sets.push(format!("axle.{ax}.damper.force[{k}]=0"));
        }
        for g in ["half_track_gradient", "recession_gradient", "spin_gradient", "toe_gradient", "camber_gradient"] {
            sets.push(format!("axle.{ax}.kinematics.{g}=0"));
        }
    }
    let sets_ref: Vec<&str> = sets.iter().map(|s| s.as_str()).collect();
    let v = vehicle_with(&sets_ref);
    let mut sim = flat_sim(&v, 0.0);
    // Wheels free to roll: a braked wheel would tie the wheel centres to the ground fore-aft, which the
    // quarter car does not have. Excite: lift the body 10 mm and let go.
    let inp = Inputs::default();
    sim.x[layout::POS + 2] += 0.01;
    let dt = 0.001;
    let (mut front_body, mut front_travel, mut rear_body, mut rear_travel) = (vec![], vec![], vec![], vec![]);
    for _ in 0..40_000 {
        sim.step(&inp, dt);
        let q = &sim.x[layout::QUAT..layout::QUAT + 4];
        let pitch = 2.0 * (q[0] * q[2] - q[3] * q[1]);
        let z = sim.x[layout::POS + 2];
        front_body.push(z - a * pitch);
        rear_body.push(z + b * pitch);
        front_travel.push(sim.x[layout::corner(0, layout::TRAVEL)]);
        rear_travel.push(sim.x[layout::corner(2, layout::TRAVEL)]);
    }
    assert!(sim.is_finite());
    let model = &sim.model;
    for (c, body, travel) in [(Corner::FL, &front_body, &front_travel), (Corner::RL, &rear_body, &rear_travel)] {
        let ax = if c.is_front() { &v.params.axle.front } else { &v.params.axle.rear };
        let share = if c.is_front() { b / base.l } else { a / base.l };
        let ms = 0.5 * base.ms * share;
        let kw = model.spring(c).wheel_rate(0.0);
        let tire = model.tire(c);
        let d0 = static_deflection(tire, model.design[c.index()].static_load);
        let kt = (tire.vertical_force(d0 + 1e-5, 0.0) - tire.vertical_force(d0 - 1e-5, 0.0)) / 2e-5;
        let (f_body, f_hop) = quarter_car(ms, ax.unsprung_mass, kw, kt);
        let fb = peak_frequency(body, dt, 0.6 * f_body, 1.5 * f_body);
        let fh = peak_frequency(travel, dt, 0.6 * f_hop, 1.5 * f_hop);
        println!("{c:?}: body {fb:.4} Hz (quarter car {f_body:.4}), hop {fh:.3} Hz (quarter car {f_hop:.3})");
        assert!((fb / f_body - 1.0).abs() < 0.03, "{c:?} body {fb} vs {f_body}");
        assert!((fh / f_hop - 1.0).abs() < 0.03, "{c:?} hop {fh} vs {f_hop}");
    }
}

struct Vehicle0 {
    ms: f64,
    a: f64,
    l: f64,
}
impl Vehicle0 {
    fn new() -> Self {
        let p = wheelload::model::vehicle::VehicleParams::default();
        Self { ms: p.body.mass, a: p.body.cg_to_front_axle, l: p.body.wheelbase }
    }
}
