//! The `force_transfer` effect (two-force rods, docs/physics.md §4.3): in a quasi-steady state the wheel travel's
//! generalised force balances, Q_z = F_z,body + a·(F_x ∂x_cp/∂z + F_y ∂y_cp/∂z) − F_susp = (unsprung inertia),
//! so switching the rods on (a = 1) against off (a = 0) moves the spring-path force of each corner by the
//! horizontal tyre forces times the contact-patch slopes of the K&C curves — jacking in a turn, anti-dive and
//! anti-lift in braking — and the dive shrinks by the anti-dive share of Gillespie's closed form.
//! The slopes here come from the curve parameters, not from the model's pose code; the forces from the outputs.

#[path = "common/sim.rs"]
mod common_sim;

use common_sim::{flat_sim, hold, vehicle_with, Snapshot};
use wheelload::model::corner::Corner;
use wheelload::model::vehicle::Vehicle;
use wheelload::sim::assembly::Inputs;

/// One corner at the end of a quasi-steady hold.
struct CornerState {
    /// Spring-path force at the wheel (spring + damper + anti-roll bar + suspension effects), N.
    spring_path: f64,
    /// The tyre's contact force along body z (N), from the contact-axis forces and the body attitude.
    body_z_force: f64,
    /// F_x ∂x_cp/∂z + F_y ∂y_cp/∂z + M·∂θ/∂z (N): contact forces in body axes, the tyre's moments and the
    /// spinning parts' reaction, slopes from the curves (no drive torque in these holds).
    rod_force: f64,
    travel: f64,
    tyre_fx: f64,
    tyre_fz: f64,
}

fn settle(v: &Vehicle, inp: &Inputs, speed: f64, duration: f64) -> Vec<CornerState> {
    let mut sim = flat_sim(v, speed);
    hold(&mut sim, inp, duration);
    let s = Snapshot::take(&mut sim, inp);
    let (roll, pitch) = (s.get("body.roll"), s.get("body.pitch"));
    Corner::ALL
        .iter()
        .map(|c| {
            let get = |pre: &str, q: &str| s.get(&format!("{pre}.{}.{q}", c.name()));
            let ax = if c.is_front() { &v.params.axle.front } else { &v.params.axle.rear };
            let k = &ax.kinematics;
            let z = get("susp", "travel");
            // Contact forces in the heading frame (flat road: contact axes yawed by the road-wheel angle).
            let (sd, cd) = get("wheel", "steer").sin_cos();
            let (fx, fy, fz) = (get("tire", "Fx"), get("tire", "Fy"), get("tire", "Fz"));
            let (hx, hy) = (cd * fx - sd * fy, sd * fx + cd * fy);
            // Into body axes (ISO 8855, roll φ then pitch θ): the body axes in the heading frame are
            // x = (cosθ, 0, −sinθ), y = (sinθ sinφ, cosφ, cosθ sinφ), z = (sinθ cosφ, −sinφ, cosθ cosφ).
            let (sp, cp) = pitch.sin_cos();
            let (sr, cr) = roll.sin_cos();
            let body_x_force = cp * hx - sp * fz;
            let body_y_force = sp * sr * hx + cr * hy + cp * sr * fz;
            let body_z_force = sp * cr * hx - sr * hy + cp * cr * fz;
            // Contact-patch slopes: recession less the carrier's pitch rotation times the centre height (ISO +y
            // rotation moves the patch rearward); half-track change outward +, mirrored to body y by the side.
            let centre_height = get("wheel", "z");
            let dx_cp = k.recession_gradient + 2.0 * k.recession_curvature * z - centre_height * k.spin_gradient;
            let dy_cp = c.side() * (k.half_track_gradient + 2.0 * k.half_track_curvature * z);
            // The tyre's own moments on the carrier rotation per travel (camber, spin, toe; body ≈ contact axes)
            // and the spinning parts' reaction I Ω̇ (Ω̇ = a_x/R_e while rolling).
            let d_rot = [-c.side() * k.camber_gradient, k.spin_gradient, -c.side() * k.toe_gradient];
            let spin_accel = s.get("body.ax") / get("tire", "rolling_radius");
            let moments = get("tire", "Mx") * d_rot[0] + (get("tire", "My") - ax.spin_inertia() * spin_accel) * d_rot[1] + get("tire", "Mz") * d_rot[2];
            CornerState {
                spring_path: get("susp", "spring_force") + get("susp", "damper_force") + get("susp", "arb_force") + get("susp", "effects_force"),
                body_z_force,
                rod_force: body_x_force * dx_cp + body_y_force * dy_cp + moments,
                travel: z,
                tyre_fx: fx,
                tyre_fz: fz,
            }
        })
        .collect()
}

/// Runs the hold with the rods on and off; checks each corner's spring-path force moved by its rod force.
fn check_rods(inp: &Inputs, speed: f64, duration: f64, what: &str) -> (Vec<CornerState>, Vec<CornerState>) {
    let on = settle(&vehicle_with(&[]), inp, speed, duration);
    let off = settle(&vehicle_with(&["effects.force_transfer.enabled=false"]), inp, speed, duration);
    let mut bad = Vec::new();
    for (i, c) in Corner::ALL.iter().enumerate() {
        let (a, b) = (&on[i], &off[i]);
        // Q_z = 0 in both: S − F_z,body = a·rod − (unsprung inertia and weight, equal to first order).
        let moved = (a.spring_path - a.body_z_force) - (b.spring_path - b.body_z_force);
        let line = format!("{what} {}: spring path moved {moved:.1} N, the rods carry {:.1} N", c.name(), a.rod_force);
        println!("{line}");
        if (moved - a.rod_force).abs() > 0.03 * a.rod_force.abs() + 5.0 {
            bad.push(line);
        }
    }
    assert!(bad.is_empty(), "{}", bad.join("\n"));
    (on, off)
}

#[test]
fn braking_moves_the_spring_path_by_the_anti_dive_and_anti_lift_of_the_curves() {
    let brake = Inputs { brake_torque: 3000.0, ..Default::default() };
    let (on, off) = check_rods(&brake, 25.0, 1.5, "braking");
    // Dive reduction against Gillespie's anti-dive share: the front load transfer ΔF_z (from the run) is carried
    // by the springs less F_x tan φ, so the front spring-path change shrinks by AD = −F_x tan φ / ΔF_z.
    let v = vehicle_with(&[]);
    let coast = settle(&v, &Inputs::default(), 25.0, 1.5);
    let (fl_on, fl_off, fl_0) = (&on[0], &off[0], &coast[0]);
    let load_transfer = fl_on.tyre_fz - fl_0.tyre_fz;
    let anti_dive = -fl_on.rod_force / load_transfer;
    let dive_ratio = (fl_on.travel - fl_0.travel) / (fl_off.travel - fl_0.travel);
    println!("front: ΔFz {load_transfer:.0} N, Fx {:.0} N, anti-dive {:.1} %, dive ratio {dive_ratio:.3}", fl_on.tyre_fx, 100.0 * anti_dive);
    assert!(anti_dive > 0.05 && anti_dive < 0.5, "anti-dive {anti_dive}: the default front curves give anti-dive");
    assert!((dive_ratio - (1.0 - anti_dive)).abs() < 0.03, "dive ratio {dive_ratio} for 1 − anti-dive {}", 1.0 - anti_dive);
    // The rear lifts less: its rod force pushes it into jounce while braking (anti-lift).
    assert!(on[2].rod_force > 0.0 && on[2].travel > off[2].travel, "rear anti-lift");
}

#[test]
fn a_steady_turn_jacks_each_axle_by_the_half_track_slopes() {
    // Coasting at 20 m/s with the wheel at 0.6 rad (no drive: inboard drive torque would act at the wheel centre).
    let turn = Inputs { steer: 0.6, ..Default::default() };
    let (on, off) = check_rods(&turn, 20.0, 4.0, "turn");
    // Jacking: outer and inner lateral forces point the same way, their rods opposite ways; the axle rises
    // (less jounce in sum) with the rods on when the outer wheel carries more.
    for (axle, (l, r)) in [("front", (0, 1)), ("rear", (2, 3))] {
        let jack = on[l].rod_force + on[r].rod_force;
        let heave_on = on[l].travel + on[r].travel;
        let heave_off = off[l].travel + off[r].travel;
        println!("{axle}: jacking force {jack:.0} N, travel sum {heave_on:.4} m on, {heave_off:.4} m off");
        assert!(jack < 0.0 && heave_on < heave_off, "{axle}: the rods lift the axle in a turn");
    }
}
