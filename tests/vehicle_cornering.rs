//! Steady-state cornering in the linear range against closed-form references:
//! - the understeer gradient of the linear bicycle model with effective axle cornering compliances that
//!   include the column torsion bar, compliance steer and camber, roll steer and roll camber
//!   (Gillespie 1992 ch. 6; Milliken 1995 ch. 5), and
//! - lateral load transfer per axle from the roll-centre / roll-stiffness formula (docs/physics.md §4.3).
//!
//! The references use only parameters and the tyre's own Magic Formula derivatives at the static loads.

#[path = "common/sim.rs"]
mod common_sim;
use common_sim::*;
use wheelload::model::corner::Corner;
use wheelload::model::vehicle::Vehicle;
use wheelload::sim::assembly::{layout, Inputs, SteeringInput, VehicleModel};

const G: f64 = 9.81;

/// Linear-range quantities of one axle from the parameters and the tyre at the static load.
struct AxleRef {
    mass: f64,  // axle load / g (kg)
    trail: f64, // pneumatic trail −dMz/dFy (m)
    roll_stiffness: f64,
    rc_height: f64,
    track: f64,
    unsprung: f64, // both corners (kg)
    wc_height: f64,
    tyre_rate: f64, // vertical stiffness of one tyre at the static load (N/m)
}

fn axle_ref(model: &VehicleModel, v: &Vehicle, front: bool) -> AxleRef {
    let p = &v.params;
    let ax = if front { &p.axle.front } else { &p.axle.rear };
    let c = if front { Corner::FL } else { Corner::RL };
    let tire = model.tire(c);
    let fz = model.design[c.index()].static_load;
    let gamma = ax.kinematics.static_camber; // |ISO inclination| at design, both sides mirror each other
    let da = 1e-4;
    let dmz = (tire.pure_mz(fz, da, gamma) - tire.pure_mz(fz, -da, gamma)) / (2.0 * da);
    let dfy = (tire.pure_fy(fz, da, gamma) - tire.pure_fy(fz, -da, gamma)) / (2.0 * da);
    let spring = model.spring(c).wheel_rate(0.0);
    let r_l = tire.unloaded_radius() - model.design[c.index()].static_deflection;
    AxleRef {
        mass: 2.0 * fz / G,
        trail: -dmz / dfy,
        roll_stiffness: spring * ax.track * ax.track / 2.0 + ax.anti_roll_bar_rate * ax.track * ax.track,
        rc_height: 0.5 * ax.track * ax.kinematics.half_track_gradient,
        track: ax.track,
        unsprung: 2.0 * ax.unsprung_mass,
        wc_height: r_l,
        tyre_rate: {
            let d0 = model.design[c.index()].static_deflection;
            (tire.vertical_force(d0 + 1e-5, 0.0) - tire.vertical_force(d0 - 1e-5, 0.0)) / 2e-5
        },
    }
}

struct Reference {
    roll_gradient: f64, // suspension roll per a_y, mean of the axles (rad per m/s²)
    understeer: f64,    // rad per m/s² (road-wheel angle)
    transfer: [f64; 2], // per-wheel load transfer per a_y (N per m/s²), front and rear
}

fn reference(model: &VehicleModel, v: &Vehicle) -> Reference {
    let p = &v.params;
    let f = axle_ref(model, v, true);
    let r = axle_ref(model, v, false);
    let (l, a) = (p.body.wheelbase, p.body.cg_to_front_axle);
    let ms = p.body.mass;
    // Roll axis height under the CG and the roll lever arm h'; the unsprung masses ride with the body in
    // roll (independent suspension), so their lateral inertia above the roll centre loads the springs too.
    let h_ra = f.rc_height + (r.rc_height - f.rc_height) * a / l;
    let lever_mass = ms * (p.body.cg_height - h_ra) + f.unsprung * (f.wc_height - f.rc_height) + r.unsprung * (r.wc_height - r.rc_height);
    // Body roll φ (to the ground) = suspension roll + tyre roll c_a ΔF_a per axle, c_a = 2/(t k_t).
    // Axle: ΔF_a t_a = K_a (φ − c_a ΔF_a) + a_y m_a h_RC,a;  body: Σ K_a (φ − c_a ΔF_a) = A (a_y + g φ).
    let axles = [&f, &r];
    let c = axles.map(|x| 2.0 / (x.track * x.tyre_rate));
    let denom =
        axles.iter().zip(c).map(|(x, c)| x.roll_stiffness - x.roll_stiffness.powi(2) * c / (x.track + x.roll_stiffness * c)).sum::<f64>() - lever_mass * G;
    let numer = lever_mass + axles.iter().zip(c).map(|(x, c)| x.roll_stiffness * c * x.mass * x.rc_height / (x.track + x.roll_stiffness * c)).sum::<f64>();
    let phi = numer / denom;
    let transfer = [0, 1].map(|k| {
        let x = axles[k];
        (x.roll_stiffness * phi + x.mass * x.rc_height) / (x.track + x.roll_stiffness * c[k])
    });
    let roll_susp = [phi - c[0] * transfer[0], phi - c[1] * transfer[1]];
    let roll_gradient = 0.5 * (roll_susp[0] + roll_susp[1]);
    // Axle lateral forces per a_y from the lateral and yaw balance, with the aligning moments
    // ΣMz = −(t_f F_yf + t_r F_yr) taking part of the yaw moment.
    let (b, m_tot) = (l - a, f.mass + r.mass);
    let fy_front = m_tot * (b + r.trail) / (l + r.trail - f.trail);
    let fy_rear = m_tot - fy_front;

    // Steer into the turn per a_y (rad per m/s²), averaged over the axle's two wheels.
    // Slip angle each axle needs at a given a_y, from the tyre itself at the transferred loads and the
    // inclinations to the ground (body roll with the tyres' roll, roll camber, compliance camber): this is
    // the effective axle cornering stiffness of the bicycle model, load sensitivity and camber thrust
    // included. Returns the slip angle and the axle's restoring aligning moment (both > 0 in a left turn).
    let slip = |front: bool, ay: f64| {
        let (ax, x, fy_axle, k, c, c_out) =
            if front { (&p.axle.front, &f, fy_front, 0, Corner::FL, Corner::FR) } else { (&p.axle.rear, &r, fy_rear, 1, Corner::RL, Corner::RR) };
        let (tire_in, tire_out) = (model.tire(c), model.tire(c_out));
        let fz0 = model.design[c.index()].static_load;
        let dfz = transfer[k] * ay;
        let gamma = ay * (phi + ax.kinematics.camber_gradient * 0.5 * x.track * roll_susp[k] + ax.compliance.camber_per_lateral_force * 0.5 * fy_axle);
        let static_incl = ax.kinematics.static_camber; // ISO inclination of the right (outer) wheel; the left mirrors
                                                       // Left turn: the left wheel is inside; the right wheel carries the mirrored tyre.
        let (g_in, g_out) = (-static_incl + gamma, static_incl + gamma);
        let total = |alpha: f64| tire_in.pure_fy(fz0 - dfz, alpha, g_in) + tire_out.pure_fy(fz0 + dfz, alpha, g_out);
        let target = fy_axle * ay;
        let (mut lo, mut hi) = (-0.2, 0.0);
        for _ in 0..100 {
            let mid = 0.5 * (lo + hi);
            if total(mid) > target {
                lo = mid
            } else {
                hi = mid
            }
        }
        let alpha = 0.5 * (lo + hi);
        let mz = tire_in.pure_mz(fz0 - dfz, alpha, g_in) + tire_out.pure_mz(fz0 + dfz, alpha, g_out);
        (-alpha, -mz)
    };
    // Steer into the turn at a given a_y (rad), averaged over the axle's two wheels.
    let steer = |front: bool, ay: f64| {
        let (ax, fy_axle, k) = if front { (&p.axle.front, fy_front, 0) } else { (&p.axle.rear, fy_rear, 1) };
        let x = if front { &f } else { &r };
        let fy_wheel = 0.5 * fy_axle * ay;
        let mz_wheel = -0.5 * slip(front, ay).1;
        // Compliance steer (both wheels steer alike, see kinematics.rs) and bushing steer under Mz.
        let mut eta = ax.compliance.toe_per_lateral_force * fy_wheel + ax.compliance.steer_per_aligning_torque * mz_wheel;
        // Roll steer: toe(z) with z = ∓(t/2) φ_s on the inner/outer wheel.
        eta += ax.kinematics.toe_gradient * 0.5 * x.track * roll_susp[k] * ay;
        if front {
            // Column torsion bar with the steering wheel held: kingpin moments move the rack.
            let st = &p.steering;
            let (tc, tk) = (st.caster.tan(), st.kingpin_inclination.tan());
            let n = (1.0 + tc * tc + tk * tk).sqrt();
            let dfz = 2.0 * transfer[0] * ay; // outer minus inner wheel load
            let m_kp = (-st.caster_trail * fy_axle * ay + 2.0 * mz_wheel + dfz * (tc * st.scrub_radius + tk * st.caster_trail)) / n;
            eta += st.steer_gain.powi(2) * st.pinion_radius.powi(2) * m_kp / st.torsion_bar_rate;
        }
        eta
    };
    let need = |ay: f64| slip(true, ay).0 - slip(false, ay).0 - steer(true, ay) + steer(false, ay);
    let (a1, a2) = (1.0, 2.0);
    let understeer = (need(a2) - need(a1)) / (a2 - a1);
    Reference { roll_gradient, understeer, transfer }
}

/// Quasi-steady cornering: constant speed, steering-wheel angle held, settle, then read the states.
struct Corner0 {
    ay: f64,
    delta_over_ratio: f64,
    l_over_r: f64,
    roll_susp: f64,
    transfer: [f64; 2],
    axle_fy: [f64; 2],
}

fn steady_turn(v: &Vehicle, speed: f64, sw: f64) -> Corner0 {
    let mut sim = flat_sim(v, speed);
    // A speed-holding drive torque: rolling resistance plus drag, found by a slow integral loop.
    let mut torque = 150.0;
    let h = sim.step_size();
    for k in 0..(8.0 / h) as usize {
        let ramp = (k as f64 * h / 1.0).min(1.0);
        let inp = Inputs { steer: sw * ramp, drive_torque: torque, ..Default::default() };
        sim.step(&inp, h);
        torque += 40.0 * (speed - sim.x[layout::VEL]) * h * 50.0;
    }
    let inp = Inputs { steer: sw, drive_torque: torque, ..Default::default() };
    let s = Snapshot::take(&mut sim, &inp);
    assert!(sim.is_finite());
    let vx = s.get("body.vx");
    let r = s.get("body.yaw_rate");
    let ay = s.get("body.ay");
    let p = &v.params;
    let tz = |c: &str| s.get(&format!("susp.{c}.travel"));
    let fz = |c: &str| s.get(&format!("tire.{c}.Fz"));
    let fy = |c: &str| s.get(&format!("tire.{c}.Fy"));
    Corner0 {
        ay,
        delta_over_ratio: sw / p.steering.overall_ratio(),
        l_over_r: p.body.wheelbase * r / vx,
        roll_susp: ((tz("FR") - tz("FL")) / p.axle.front.track + (tz("RR") - tz("RL")) / p.axle.rear.track) / 2.0,
        transfer: [(fz("FR") - fz("FL")) / 2.0, (fz("RR") - fz("RL")) / 2.0],
        axle_fy: [fy("FL") + fy("FR"), fy("RL") + fy("RR")],
    }
}

#[test]
fn understeer_gradient_roll_gradient_and_load_transfer_in_the_linear_range() {
    let v = Vehicle::default_car();
    let model = VehicleModel::new(&v, SteeringInput::Angle).unwrap();
    let reference = reference(&model, &v);
    let speed = 80.0 / 3.6;
    // Two steering-wheel angles that give about 1 and 2 m/s² (right turn: negative left-turn angle).
    let runs: Vec<Corner0> = [0.15, 0.30].iter().map(|&sw| steady_turn(&v, speed, -sw)).collect();
    for c in &runs {
        println!("a_y {:.3} m/s², δ/i {:.5} rad, L/R {:.5}, roll {:.5} rad, transfer {:?}", c.ay, c.delta_over_ratio, c.l_over_r, c.roll_susp, c.transfer);
        assert!(c.ay.abs() > 0.5 && c.ay.abs() < 2.2, "linear range: a_y = {}", c.ay);
    }
    let (c1, c2) = (&runs[0], &runs[1]);
    let dy = c2.ay - c1.ay;
    let k_sim = ((c2.delta_over_ratio - c2.l_over_r) - (c1.delta_over_ratio - c1.l_over_r)) / dy;
    let deg_g = 180.0 / std::f64::consts::PI * G;
    println!("understeer gradient: model {:.3} deg/g, bicycle reference {:.3} deg/g", k_sim * deg_g, reference.understeer * deg_g);

    let roll = (c2.roll_susp - c1.roll_susp) / dy;
    println!("roll gradient: model {:.3} deg/g, reference {:.3} deg/g", roll * deg_g, reference.roll_gradient * deg_g);
    assert!((roll / reference.roll_gradient - 1.0).abs() < 0.05);

    for (k, name) in ["front", "rear"].iter().enumerate() {
        let t_sim = (c2.transfer[k] - c1.transfer[k]) / dy;
        // The formula uses a_y at the CG; the axle's own lateral force gives the same per unit a_y in steady state.
        let t_ref = reference.transfer[k];
        println!("{name} load transfer: model {t_sim:.1} N per m/s², reference {t_ref:.1} (axle Fy {:.0} N)", c2.axle_fy[k]);
        assert!((t_sim.abs() / t_ref - 1.0).abs() < 0.05, "{name}: {t_sim} vs {t_ref}");
    }
    assert!(k_sim > 0.0, "the default car understeers");
    assert!((k_sim / reference.understeer - 1.0).abs() < 0.05, "K {k_sim} vs {}", reference.understeer);
}
