//! Steering rig: kingpin and rack friction give torque-angle loops of the closed-form widths; the assist lowers the
//! steering-wheel torque by the boost ratio.

use wheelload::model::vehicle::Vehicle;
use wheelload::sim::rigs::{steering_rig, suspension_bench};

#[test]
fn kingpin_friction_loop_width_and_assist_ratio() {
    let dt = 1e-3;
    let (amp, rate) = (0.5, 0.25); // rad, rad/s at the steering wheel
    let sw = suspension_bench::triangle(amp, rate, 2.0, dt);
    let k = 30000.0;
    let run = |sets: &[&str]| {
        let mut v = Vehicle::default_car();
        for s in sets {
            v.set(s).unwrap();
        }
        steering_rig::run(&v, &sw, &[], k, 10.0, dt).unwrap()
    };
    let base = run(&[]);
    let fric = run(&["effects.kingpin_friction.enabled=true"]);
    let p = Vehicle::default_car().params;
    let st = &p.steering;
    // At sw = 0 in the second cycle, going up and going down.
    let period = (4.0 * amp / rate / dt) as usize;
    let (k1, k2) = (period, period + period / 2);
    let width = (fric.sw_torque[k1] - base.sw_torque[k1]) - (fric.sw_torque[k2] - base.sw_torque[k2]);
    // Kingpin rate δ̇ = g1 r_p θ̇; friction g(δ̇) per kingpin, two kingpins, to the rack through g1, to the
    // steering wheel through r_p: width = 2 · 2 g1 r_p g(δ̇).
    let lg = &p.effects.kingpin_friction.lugre;
    let dk = st.steer_gain * st.pinion_radius * rate / lg.stribeck_velocity;
    let g = lg.coulomb + (lg.stiction - lg.coulomb) * (-dk * dk).exp();
    let expected = 4.0 * st.steer_gain * st.pinion_radius * g;
    println!("loop width {width:.4} N.m, closed form {expected:.4} N.m");
    assert!((width / expected - 1.0).abs() < 0.02, "{width} vs {expected}");

    // Rack friction acts on the rack rate r_p θ̇ directly. Quasi-statically at θ = 0 the rack balance
    // T/r_p = k x_r + F_f with x_r = −r_p T/k_tb gives T = F_f/(1/r_p + k r_p/k_tb), so the loop width is twice
    // that. At 1 rad/s (rack at 8.5 mm/s, four Stribeck velocities) the friction is the Coulomb force; slower
    // sweeps near the Stribeck velocity stick-slip against the torsion bar, as real racks do.
    let fast_rate = 1.0;
    let sw_fast = suspension_bench::triangle(amp, fast_rate, 2.0, dt);
    let run_fast = |sets: &[&str]| {
        let mut v = Vehicle::default_car();
        for s in sets {
            v.set(s).unwrap();
        }
        steering_rig::run(&v, &sw_fast, &[], k, 10.0, dt).unwrap()
    };
    let (base_fast, rack) = (run_fast(&[]), run_fast(&["effects.rack_friction.enabled=true"]));
    let period = (4.0 * amp / fast_rate / dt) as usize;
    let (k1, k2) = (period, period + period / 2);
    let width = (rack.sw_torque[k1] - base_fast.sw_torque[k1]) - (rack.sw_torque[k2] - base_fast.sw_torque[k2]);
    let lg = &p.effects.rack_friction.lugre;
    let dk = st.pinion_radius * fast_rate / lg.stribeck_velocity;
    let g = lg.coulomb + (lg.stiction - lg.coulomb) * (-dk * dk).exp();
    let expected = 2.0 * g / (1.0 / st.pinion_radius + k * st.pinion_radius / st.torsion_bar_rate);
    println!("rack friction loop width {width:.4} N.m, closed form {expected:.4} N.m");
    assert!((width / expected - 1.0).abs() < 0.02, "{width} vs {expected}");

    // Assist without dead band at constant speed: the driver's share of the rack load is 1/(1 + G k).
    // Ramp to 0.3 rad in 1 s, hold 2 s: compare in the steady hold (the motor lag has settled).
    let hold: Vec<f64> = (0..3000).map(|k| 0.3 * (k as f64 * dt).min(1.0)).collect();
    let mut v = Vehicle::default_car();
    v.set("effects.steering_assist.enabled=true").unwrap();
    v.set("effects.steering_assist.eps.dead_band=0").unwrap();
    let assisted = steering_rig::run(&v, &hold, &[], k, 10.0, dt).unwrap();
    let e = &p.effects.steering_assist.eps;
    let gain = e.gain_high_speed + (e.gain_parking - e.gain_high_speed) / (1.0 + (10.0 / e.half_gain_speed).powi(2));
    let i = hold.len() - 1;
    let share = assisted.sw_torque[i] / (assisted.sw_torque[i] + assisted.assist_torque[i]);
    println!("driver share {share:.4}, boost curve {:.4}", 1.0 / (1.0 + gain * e.boost_gain));
    assert!((share * (1.0 + gain * e.boost_gain) - 1.0).abs() < 1e-3);
}

#[test]
fn the_tie_rods_carry_the_kingpin_friction_and_not_the_rack_friction() {
    // A slow sweep (0.25 rad/s at the wheel): beyond each reversal's transition the friction slides at its
    // Coulomb level, the tie rods carry the load −k x plus both kingpins' friction through the steer curve,
    // Σ g T_c (g = dδ/dx_r), and nothing of the rack's own friction.
    let dt = 1e-3;
    let sw = suspension_bench::triangle(0.5, 0.25, 2.0, dt);
    let k = 30000.0;
    let run = |sets: &[&str]| {
        let mut v = Vehicle::default_car();
        for s in sets {
            v.set(s).unwrap();
        }
        (steering_rig::run(&v, &sw, &[], k, 10.0, dt).unwrap(), v)
    };
    // Mid-stroke of the first rise (steering left, rack moving +): 1 s into the sweep.
    let at = (1.0 / dt) as usize;
    let (rack, _) = run(&["effects.rack_friction.enabled=true"]);
    let beyond_load = |o: &steering_rig::SteeringRigOutput| o.tie_rod_force[at] + k * o.rack[at];
    // What is left is the kingpins' inertia on the rack's small accelerations: a few per cent of the rack's
    // 150 N friction, which would be all of it if the tie rods carried it.
    assert!(beyond_load(&rack).abs() < 0.03 * 150.0, "rack friction in the tie rods: {} N", beyond_load(&rack));
    let (kingpin, v) = run(&["effects.kingpin_friction.enabled=true"]);
    let s = &v.params.steering;
    let x = kingpin.rack[at];
    let expected = -[1.0, -1.0].iter().map(|&side| s.wheel_angle(x, side).1).sum::<f64>() * v.params.effects.kingpin_friction.lugre.coulomb;
    let got = beyond_load(&kingpin);
    println!("kingpin friction in the tie rods {got:.2} N, closed form {expected:.2} N");
    assert!((got - expected).abs() < 0.03 * expected.abs(), "{got} vs {expected}");
}
