//! Rigid-ring carcass (src/model/tire/ring.rs): modes on a fixed rim, asymmetry, hysteresis loops, the
//! amplitude-0 pass-through and RK4 stability at the vehicle's 1 ms step.

use std::f64::consts::PI;
use wheelload::model::tire::ring::{RimMotion, Ring, RingHysteresis, RingParams, Wrench};
use wheelload::sim::integrator::ExplicitRk;

const H: f64 = 1e-3;

/// Default parameters without hysteresis: the modal data describe the elastic backbone.
fn linear() -> RingParams {
    let mut p = RingParams::default();
    p.longitudinal.hysteresis_force = 0.0;
    p.lateral.hysteresis_force = 0.0;
    p.vertical.hysteresis_force = 0.0;
    p.camber.hysteresis_force = 0.0;
    p.windup.hysteresis_force = 0.0;
    p.yaw.hysteresis_force = 0.0;
    p
}

fn first6(x: &[f64; 12]) -> [f64; 6] {
    std::array::from_fn(|i| x[i])
}

/// RK4 at 1 ms of the ring on a rim with prescribed motion; `contact(t, x)` is the contact wrench on the ring.
fn run(ring: &Ring, x0: [f64; 12], steps: usize, rim: RimMotion, contact: impl Fn(f64, &[f64; 12]) -> Wrench) -> Vec<[f64; 12]> {
    let mut rk = ExplicitRk::rk4(12);
    let mut x = x0;
    let mut hyst = RingHysteresis::at_rest(&first6(&x0));
    let mut out = vec![x0];
    for k in 0..steps {
        let t = k as f64 * H;
        rk.step(&mut x, H, |_, s, d| {
            let s: [f64; 12] = s.try_into().unwrap();
            let ev = ring.evaluate(&s, &hyst, &contact(t, &s), &rim);
            d.copy_from_slice(&ev.dx);
        });
        ring.update_hysteresis(&x, &mut hyst);
        out.push(x);
    }
    out
}

/// Frequency (Hz) from the mean period between upward zero crossings of y − eq (linear interpolation).
fn crossing_frequency(y: &[f64], eq: f64, max_crossings: usize) -> f64 {
    let mut t = Vec::new();
    for k in 1..y.len() {
        let (a, b) = (y[k - 1] - eq, y[k] - eq);
        if a < 0.0 && b >= 0.0 {
            t.push(((k - 1) as f64 + a / (a - b)) * H);
            if t.len() == max_crossings {
                break;
            }
        }
    }
    assert!(t.len() >= 10, "only {} crossings", t.len());
    (t.len() - 1) as f64 / (t[t.len() - 1] - t[0])
}

/// Damped frequency (Hz) of m ẍ + k ẋ + c x = 0.
fn damped(c: f64, k: f64, m: f64) -> (f64, f64) {
    let wn = (c / m).sqrt();
    let zeta = k / (2.0 * (c * m).sqrt());
    (wn / (2.0 * PI), wn * (1.0 - zeta * zeta).sqrt() / (2.0 * PI))
}

#[test]
fn modes_on_a_fixed_rim_match_the_modal_data() {
    let p = linear();
    let ring = Ring::new(&p, 1.0).unwrap();
    let set = [p.longitudinal.frequency, p.lateral.frequency, p.vertical.frequency, p.camber.frequency, p.windup.frequency, p.yaw.frequency];
    let (c, k, m) = (ring.stiffness(), ring.damping(), ring.inertia());
    println!("direction  set (Hz)  expected damped (Hz)  measured (Hz)  error vs set");
    for i in 0..6 {
        // Contact free, gravity-free rim: release from a deflection (1 mm or 2 mrad).
        let mut x0 = [0.0; 12];
        x0[i] = if i < 3 { 1e-3 } else { 2e-3 };
        let xs = run(&ring, x0, 600, RimMotion::default(), |_, _| [0.0; 6]);
        let y: Vec<f64> = xs.iter().map(|x| x[i]).collect();
        let f = crossing_frequency(&y, 0.0, 30);
        let (fnat, fd) = damped(c[i], k[i], m[i]);
        println!("{:9}  {:8.3}  {:20.3}  {:13.3}  {:+.3} %", wheelload::model::tire::ring::DIRECTIONS[i], set[i], fd, f, 100.0 * (f / set[i] - 1.0));
        assert!((fnat / set[i] - 1.0).abs() < 1e-12);
        assert!((f / set[i] - 1.0).abs() < 0.02, "{i}: {f} vs {}", set[i]);
        assert!((f / fd - 1.0).abs() < 2e-3, "{i}: {f} vs damped {fd}");
    }
}

#[test]
fn vertical_mode_grounded_through_the_residual_stiffness() {
    // Rim fixed 10 mm into the road: the residual spring c_rz acts in parallel with c_bz on the ring,
    // ω² = (c_bz + c_rz)/m_b (≈ 82 Hz, the highest mode), damping k_bz + k_rz.
    let p = linear();
    let ring = Ring::new(&p, 1.0).unwrap();
    let rho0 = 0.010;
    let contact = |_: f64, x: &[f64; 12]| -> Wrench {
        let pose = ring.contact_pose(x);
        [0.0, 0.0, ring.contact_normal_force(rho0 - pose.offset[2], -pose.velocity[2]), 0.0, 0.0, 0.0]
    };
    let (cb, cr) = (ring.stiffness()[2], ring.residual_stiffness());
    let eq = cr * rho0 / (cb + cr);
    let mut x0 = [0.0; 12];
    x0[2] = eq + 5e-4;
    let xs = run(&ring, x0, 600, RimMotion::default(), contact);
    let y: Vec<f64> = xs.iter().map(|x| x[2]).collect();
    let f = crossing_frequency(&y, eq, 30);
    let (fnat, fd) = damped(cb + cr, ring.damping()[2] + p.residual_damping, p.mass);
    println!("grounded vertical: closed form {fnat:.3} Hz (damped {fd:.3}), measured {f:.3} Hz, ω h = {:.3}", 2.0 * PI * fnat * H);
    assert!((f / fnat - 1.0).abs() < 0.02);
    assert!((f / fd - 1.0).abs() < 2e-3);
    // The static deflection is the series split of the load: ring and residual carry the same force.
    let last = xs.last().unwrap()[2];
    assert!((last - eq).abs() < 1e-9);
}

#[test]
fn camber_and_yaw_split_by_the_gyroscopic_coupling_when_spinning() {
    // I ω² ± G ω − c = 0 with G = I_by Ω: circular modes θx = A cos ωt, θz = ±A sin ωt.
    let mut p = linear();
    p.camber.damping_ratio = 0.0;
    p.yaw.damping_ratio = 0.0;
    let ring = Ring::new(&p, 1.0).unwrap();
    let spin = 90.0; // ≈ 100 km/h
    let (i, c, g) = (p.inertia_xz, ring.stiffness()[3], p.inertia_y * spin);
    for s in [1.0, -1.0] {
        let w = (-g * s + (g * g + 4.0 * i * c).sqrt()) / (2.0 * i);
        let mut x0 = [0.0; 12];
        x0[3] = 1e-3;
        x0[11] = s * 1e-3 * w;
        let xs = run(&ring, x0, 600, RimMotion { spin, ..RimMotion::default() }, |_, _| [0.0; 6]);
        let y: Vec<f64> = xs.iter().map(|x| x[3]).collect();
        let f = crossing_frequency(&y, 0.0, 30);
        println!("spin {spin} rad/s, mode {s:+}: closed form {:.3} Hz, measured {f:.3} Hz (non-spinning {:.3})", w / (2.0 * PI), p.camber.frequency);
        assert!((f * 2.0 * PI / w - 1.0).abs() < 2e-3);
    }
}

#[test]
fn asymmetric_stiffness_static_deflection_ratio() {
    let mut p = linear();
    p.vertical.negative_ratio = 0.6;
    p.longitudinal.negative_ratio = 1.5;
    let ring = Ring::new(&p, 1.0).unwrap();
    let settle = |f: f64| {
        let xs = run(&ring, [0.0; 12], 1500, RimMotion::default(), move |_, _| [f, 0.0, f, 0.0, 0.0, 0.0]);
        *xs.last().unwrap()
    };
    let (up, dn) = (settle(3000.0), settle(-3000.0));
    let c = ring.stiffness();
    println!("z: +3 kN → {:.4} mm, −3 kN → {:.4} mm (ratio {:.4}, set 0.6)", up[2] * 1e3, dn[2] * 1e3, up[2] / -dn[2]);
    assert!((up[2] - 3000.0 / c[2]).abs() < 1e-9);
    assert!((up[2] / -dn[2] - 0.6).abs() < 1e-6);
    assert!((up[0] / -dn[0] - 1.5).abs() < 1e-6);
    // The same as the closed-form static state.
    let st = ring.static_state(&[-3000.0, 0.0, -3000.0, 0.0, 0.0, 0.0], &RimMotion::default()).0;
    assert!((st[2] - dn[2]).abs() < 1e-9 && (st[0] - dn[0]).abs() < 1e-9);
}

/// A prescribed vertical deflection cycle d = X sin ωt at 1 ms steps (second cycle): loop width at d = 0
/// (rising minus falling force), loop area of the total force and of the hysteretic part alone.
fn loop_of(ring: &Ring, x_amp: f64, freq: f64) -> (f64, f64, f64) {
    let w = 2.0 * PI * freq;
    let n = (1.0 / (freq * H)).round() as usize;
    let state = |t: f64| {
        let mut x = [0.0; 12];
        x[2] = x_amp * (w * t).sin();
        x[8] = x_amp * w * (w * t).cos();
        x
    };
    let mut hyst = RingHysteresis::default();
    let (mut area, mut area_h) = (0.0, 0.0);
    let (mut f_up, mut f_dn) = (0.0, 0.0);
    let mut prev: Option<(f64, f64, f64)> = None;
    for k in 0..=2 * n {
        let t = k as f64 * H;
        let x = state(t);
        let cw = ring.carcass(&x, &hyst);
        let (f, fh) = (cw.total[2], cw.hysteretic[2]);
        if k >= n {
            if let Some((d0, f0, fh0)) = prev {
                area += 0.5 * (f + f0) * (x[2] - d0);
                area_h += 0.5 * (fh + fh0) * (x[2] - d0);
            }
            prev = Some((x[2], f, fh));
            if k == n {
                f_up = f;
            }
            if k == n + n / 2 {
                f_dn = f;
            }
        }
        ring.update_hysteresis(&x, &mut hyst);
    }
    (f_up - f_dn, area, area_h)
}

#[test]
fn hysteresis_loop_is_rate_independent_and_viscous_area_grows_with_frequency() {
    let mut p = RingParams::default();
    p.vertical.hysteresis_force = 150.0;
    p.vertical.hysteresis_deflection = 0.5e-3;
    p.vertical.negative_ratio = 0.7; // the elastic backbone, however asymmetric, adds no loop area
    p.vertical.cubic = 2e10;
    let ring = Ring::new(&p, 1.0).unwrap();
    let (fh, k, x_amp) = (150.0, ring.damping()[2], 5e-3);

    // Quasi-static: width 2 Fh (+ the viscous 2 k ω X, tiny here), the same at two slow rates.
    let mut widths = Vec::new();
    for freq in [0.05, 0.1] {
        let (width, _, area_h) = loop_of(&ring, x_amp, freq);
        let hyst_width = width - 2.0 * k * 2.0 * PI * freq * x_amp;
        println!("{freq} Hz: loop width {width:.3} N, hysteretic {hyst_width:.3} N (2 Fh = {}), hysteretic area {area_h:.5} J", 2.0 * fh);
        assert!((hyst_width / (2.0 * fh) - 1.0).abs() < 1e-3, "{hyst_width}");
        widths.push((hyst_width, area_h));
    }
    assert!((widths[0].0 - widths[1].0).abs() < 1e-6 * fh);
    assert!((widths[0].1 / widths[1].1 - 1.0).abs() < 1e-4);
    // Dahl loop area: 4 Fh X less the rounding at the reversals (≈ 4 Fh δh).
    // Dahl loop area: 4 Fh (X − δh) (the rounding after each reversal costs 4 Fh δh).
    let a_h = widths[0].1;
    assert!((a_h / (4.0 * fh * (x_amp - 0.5e-3)) - 1.0).abs() < 1e-3, "{a_h}");

    // Faster cycles: the area grows by π k ω X² (viscous), the hysteretic part stays.
    let areas: Vec<(f64, f64, f64)> = [0.5, 1.0, 2.0]
        .iter()
        .map(|&f| {
            let (_, a, ah) = loop_of(&ring, x_amp, f);
            (f, a, ah)
        })
        .collect();
    for &(f, a, ah) in &areas {
        let visc = PI * k * 2.0 * PI * f * x_amp * x_amp;
        println!("{f} Hz: area {a:.5} J = hysteretic {ah:.5} + viscous {:.5} (π k ω X² = {visc:.5})", a - ah);
        assert!((ah / a_h - 1.0).abs() < 1e-3, "{ah} vs {a_h}");
        assert!(((a - ah) / visc - 1.0).abs() < 1e-3);
    }
    let ratio = (areas[2].1 - areas[1].1) / (areas[1].1 - areas[0].1);
    assert!((ratio - 2.0).abs() < 0.01, "{ratio}");
}

#[test]
fn hysteresis_stiffens_vibration_smaller_than_its_deflection() {
    // Documented: modal data set the backbone; vibration ≪ δh runs on c + Fh/δh.
    let p = RingParams::default();
    let ring = Ring::new(&p, 1.0).unwrap();
    let (c, m) = (ring.stiffness()[2], p.mass);
    let kh = p.vertical.hysteresis_force / p.vertical.hysteresis_deflection;
    let w = ((c + kh) / m).sqrt();
    let mut x0 = [0.0; 12];
    x0[8] = 1e-3 * p.vertical.hysteresis_deflection * w; // amplitude 0.1 % of δh
    let xs = run(&ring, x0, 400, RimMotion::default(), |_, _| [0.0; 6]);
    let y: Vec<f64> = xs.iter().map(|x| x[2]).collect();
    let f = crossing_frequency(&y, 0.0, 20);
    println!("small vibration with hysteresis: {f:.3} Hz, √((c + Fh/δh)/m)/2π = {:.3} Hz, backbone {:.3} Hz", w / (2.0 * PI), p.vertical.frequency);
    assert!((f * 2.0 * PI / w - 1.0).abs() < 0.01);
}

/// A quarter car in z: rim (1 DOF) on a suspension spring, ring between rim and road. Returns the rim
/// trajectory and the ring states. With `tyre` the rigid-tyre normal force of the tyre file (used at a = 0).
struct QuarterCar {
    unsprung: f64,
    k_susp: f64,
    c_susp: f64,
    rho0: f64,
}

impl QuarterCar {
    fn run(&self, ring: &Ring, steps: usize, spin: f64, tyre: impl Fn(f64, f64) -> f64, load: impl Fn(f64) -> ([f64; 6], f64)) -> Vec<[f64; 14]> {
        let g = 9.81;
        let m_rim = self.unsprung - ring.inertia_share().mass;
        // Start: static equilibrium of the rim at z = 0 on the tyre's static load.
        let fz0 = if ring.is_rigid() { tyre(self.rho0, 0.0) } else { ring.contact_normal_force(self.rho0, 0.0) };
        let rim0 = RimMotion { specific_force: [0.0, 0.0, g], angular_accel: [0.0; 3], spin };
        let (ring0, mut hyst) = ring.static_state(&[0.0, 0.0, fz0, 0.0, 0.0, 0.0], &rim0);
        let rho_start = self.rho0 + ring.contact_pose(&ring0).offset[2]; // same contact force at the start
        let preload = fz0 - self.unsprung * g;
        let mut x = [0.0; 14];
        x[..12].copy_from_slice(&ring0);
        let mut rk = ExplicitRk::rk4(14);
        let mut out = vec![x];
        for n in 0..steps {
            let t = n as f64 * H;
            let (extra, f_body) = load(t);
            let mut xv = x.to_vec();
            rk.step(&mut xv, H, |_, s, d| {
                let r: [f64; 12] = s[..12].try_into().unwrap();
                let (z, vz) = (s[12], s[13]);
                let pose = ring.contact_pose(&r);
                let rho = rho_start - z - pose.offset[2];
                let rho_rate = -(vz + pose.velocity[2]);
                let fz = if ring.is_rigid() { tyre(rho, rho_rate) } else { ring.contact_normal_force(rho, rho_rate) };
                let mut contact = extra;
                contact[2] += fz;
                let carcass = ring.carcass(&r, &hyst);
                let wheel = ring.rim_wrench(&r, &carcass, &contact);
                let f_susp = -self.k_susp * z - self.c_susp * vz - preload + f_body;
                let az = (wheel[2] + f_susp) / m_rim - g;
                let rim = RimMotion { specific_force: [0.0, 0.0, az + g], angular_accel: [0.0; 3], spin };
                let dr = ring.derivatives(&r, &carcass, &contact, &rim);
                d[..12].copy_from_slice(&dr);
                d[12] = vz;
                d[13] = az;
            });
            x.copy_from_slice(&xv);
            ring.update_hysteresis(&x[..12].try_into().unwrap(), &mut hyst);
            out.push(x);
        }
        out
    }
}

const QC: QuarterCar = QuarterCar { unsprung: 38.0, k_susp: 24e3, c_susp: 1800.0, rho0: 0.0174 };

#[test]
fn amplitude_zero_is_exactly_the_rigid_tyre() {
    // The rigid tyre: rim on the tyre file's normal force (here linear 230 N/mm, 50 N s/m).
    let tyre = |rho: f64, rate: f64| if rho > 0.0 { (2.3e5 * rho + 50.0 * rate).max(0.0) } else { 0.0 };
    let load = |t: f64| ([-1500.0 * (t > 0.05) as i32 as f64, 0.0, 0.0, 0.0, 0.0, 0.0], -3000.0 * (t > 0.1) as i32 as f64);
    let ring = Ring::new(&RingParams::default(), 0.0).unwrap();
    let with_ring = QC.run(&ring, 800, 80.0, tyre, load);
    // Reference without any ring: the same quarter car, written directly.
    let g = 9.81;
    let preload = tyre(QC.rho0, 0.0) - QC.unsprung * g;
    let mut x = vec![0.0, 0.0];
    let mut rk = ExplicitRk::rk4(2);
    for (n, row) in with_ring.iter().enumerate().skip(1) {
        let t = (n - 1) as f64 * H;
        let (_, f_body) = load(t);
        rk.step(&mut x, H, |_, s, d| {
            let fz = tyre(QC.rho0 - s[0], -s[1]);
            let f_susp = -QC.k_susp * s[0] - QC.c_susp * s[1] - preload + f_body;
            d[0] = s[1];
            d[1] = (fz + f_susp) / QC.unsprung - g;
        });
        assert_eq!([row[12], row[13]], [x[0], x[1]], "step {n}");
        assert_eq!(&row[..12], &[0.0; 12], "ring state moved at step {n}");
    }
    // Small amplitudes approach the rigid tyre continuously (same static stiffness for every amplitude).
    let near = QC.run(&Ring::new(&RingParams::default(), 1e-4).unwrap(), 800, 80.0, tyre, load);
    let dev = near.iter().zip(&with_ring).map(|(a, b)| (a[12] - b[12]).abs()).fold(0.0, f64::max);
    let range = with_ring.iter().map(|r| r[12].abs()).fold(0.0, f64::max);
    println!("amplitude 1e-4 vs rigid: max rim-height deviation {dev:.3e} m of {range:.3e} m");
    assert!(dev < 1e-3 * range);
}

#[test]
fn rk4_at_1ms_is_stable_with_every_nonlinearity_under_5kn_steps() {
    let mut p = RingParams::default(); // hysteresis on in all six directions
    p.vertical.negative_ratio = 0.7;
    p.vertical.cubic = 2e10;
    p.longitudinal.negative_ratio = 1.4;
    p.longitudinal.cubic = 2e10;
    p.lateral.negative_ratio = 0.8;
    p.lateral.cubic = 1e10;
    p.camber.cubic = 1e8;
    p.windup.negative_ratio = 1.3;
    p.windup.cubic = 1e8;
    p.yaw.cubic = 1e8;
    let ring = Ring::new(&p, 1.0).unwrap();
    assert!(ring.max_step(wheelload::sim::integrator::Method::Classical4.imaginary_axis_bound()).unwrap() >= H);
    println!("ω_max h = {:.3} (for 10 mm / 20 mrad)", ring.max_angular_frequency([0.01, 0.01, 0.01, 0.02, 0.02, 0.02]) * H);
    let step = |t: f64, t0: f64| if t >= t0 { 1.0 } else { 0.0 };
    // 5 kN steps: braking Fx, lateral Fy on the ring and a downward 5 kN on the rim; moments from the contact.
    let load = move |t: f64| {
        let s = step(t, 0.1);
        ([-5000.0 * s, 5000.0 * step(t, 0.2), 0.0, 150.0 * s, 5000.0 * 0.3 * s, -100.0 * step(t, 0.2)], -5000.0 * step(t, 0.3))
    };
    let xs = QC.run(&ring, 4000, 90.0, |_, _| unreachable!(), load); // lateral ζ = 0.005 rings for seconds
    let mut peak = [0.0f64; 14];
    for x in &xs {
        for i in 0..14 {
            assert!(x[i].is_finite());
            peak[i] = peak[i].max(x[i].abs());
        }
    }
    println!("peak |d| (mm, mrad): {:?}", peak[..6].iter().map(|v| (v * 1e4).round() / 10.0).collect::<Vec<_>>());
    // Bounded by twice the static deflection under the step (plus the hysteresis offset Fh/c).
    let last = xs.last().unwrap();
    let c = ring.stiffness();
    assert!(peak[0] < 2.0 * 5000.0 / (1.4 * c[0]) + 1e-3, "{}", peak[0]);
    assert!(peak[1] < 2.0 * 5000.0 / c[1] + 1e-3, "{}", peak[1]);
    assert!(peak[2] < 0.02, "{}", peak[2]);
    // Settled at the end: rates gone, deflections at the static state within the hysteresis band.
    for (i, rate) in last.iter().enumerate().take(12).skip(6) {
        assert!(rate.abs() < 1e-3, "rate {i}: {rate}");
    }
    // Static state under the final contact wrench (at a = 1 the normal force does not enter x, y or the moments).
    let st = ring.static_state(&[-5000.0, 5000.0, 0.0, 150.0, 1500.0, -100.0], &RimMotion { specific_force: [0.0, 0.0, 9.81], ..RimMotion::default() }).0;
    let fh = [100.0, 50.0, 100.0, 2.0, 5.0, 2.0];
    let c_min: Vec<f64> = c.iter().zip(ring.negative_stiffness()).map(|(a, b)| a.min(b)).collect();
    for i in [0, 1, 3, 4, 5] {
        println!("settled d[{i}] = {:.5e}, static {:.5e}", last[i], st[i]);
        assert!((last[i] - st[i]).abs() < 1.01 * fh[i] / c_min[i], "{i}: {} vs {}", last[i], st[i]);
    }
}
