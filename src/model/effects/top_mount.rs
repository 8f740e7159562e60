//! Top mount: the rubber bushing between damper rod and body, in series with the damper (thesis ch. 4,
//! suspension bearing characteristic; docs/physics.md §3.1 strut).
//!
//! Model: a Kelvin–Voigt mount (stiffness k_t, damping c_t) carries the damper force F_d(v) of the F–v table.
//! With s the mount deflection along the damper axis (+ compressed by a compression force) and ż the travel
//! rate, the rod moves at the damper velocity v = MR_d·ż − ṡ, and the massless rod end balances
//!     F_d(v) = k_t s + c_t ṡ.
//! Solution, as the other effects with memory (s held over a step, updated once per step):
//! - within a step, with s held, v solves F_d(v) + c_t v = k_t s + c_t MR_d ż (unique: F_d must not fall with v,
//!   which `VehicleModel::new` checks when the effect is on;
//!   `Table1::solve_plus_linear`), and the wheel feels MR_d·F_d(v);
//! - after a step of h, the θ-method on ṡ = MR_d ż − v: with S = s + (1 − θ) h ṡ (the rate at the step's start,
//!   kept with s), v⁺ solves F_d(v⁺) + (c_t + θ k_t h) v⁺ = k_t S + (c_t + θ k_t h) MR_d ż⁺, then
//!   s⁺ = S + θ h (MR_d ż⁺ − v⁺) and ṡ⁺ = MR_d ż⁺ − v⁺. θ = ½ (trapezoidal: second order, no phase lag; a
//!   backward-Euler update, θ = 1, lags the mount by about half a step) while the step is within twice the
//!   series mode's time constant τ = (F_d' + c_t)/k_t; beyond it θ = 1 − τ/h, which keeps the update's
//!   amplification (1 − (1 − θ)h/τ)/(1 + θh/τ) from going negative: no ringing on a stiff mount, and backward
//!   Euler's unconditional stability in the limit.
//!
//! Clearance g (free play in the damper path): the mount is reached only beyond |s| ≥ g/2 and then deflects by
//! s_e = s − sgn(s) g/2; inside the gap nothing is transmitted (F = 0, the rod does not move in the tube: v = the
//! damper velocity of zero force, and s follows MR_d ż), so after each stroke reversal the damper force stays zero
//! for a wheel travel of g/MR_d.
//! Strut-carried mount (`mount.carries_spring`, a MacPherson strut's top mount): the spring sits on the strut
//! and acts through the mount as well. With k_s the spring's rate at design (linearised about it) and the
//! damper's motion ratio for both (coaxial), the spring is compressed by MR_d z − s less than the rigid mount's,
//! and the strut balances k_s(MR_d z − s) + F_d(v) = k_t s + c_t ṡ (s from the static deflection under the
//! preload, which keeps the mount closed: no clearance). The same solve with K = k_t + k_s in place of k_t and
//! the term −k_s MR_d z: F_d(v) + c_t v = K s − k_s MR_d z + c_t MR_d ż, and the damper path gives the wheel
//! MR_d (F_d(v) − k_s s) besides the spring's own force: quasi-statically the wheel rate is the series rate
//! MR_d² k_s k_t/(k_s + k_t).
//! Amplitude a scales the mount's compliance: k = k_t/a, c = c_t/a; a = 0 is the rigid mount, v = MR_d ż
//! exactly, the model without the effect.
//! Linear damper c_d, sine travel at ω: the series impedance Z = Z_d Z_t/(Z_d + Z_t) with Z_d = c_d and
//! Z_t = c_t + k_t/(jω) (force per rod velocity), so the damper force falls and lags as ω grows
//! (corner frequency k_t/(c_d + c_t)).
//! Parameters: stiffness k_t (N/m, axial, damper path), damping c_t (N s/m). Typical: 0.5–3 kN/mm; c_t from a
//! rubber loss factor of 0.1–0.3 at 10–20 Hz, a few hundred N s/m.
//! Limits: linear rubber (no progressive end stops in the mount), the strut friction, damper asymmetry and
//! bump stop act in parallel with the mount (at MR_d ż), not through it; the spring path is rigid unless the
//! mount carries it.
//! Residual signature: damper force too large and early at high frequency; error grows with frequency and with
//! the damper force, ≈ F_d'(v)·Ḟ/k_t; zero in quasi-static strokes.

use crate::params::RelationError;
use super::{BuildContext, Component, CornerMotion, Descriptor, Effect, Grid, LookAlike, Screening, ShapeScan};
use crate::model::corner::Corner;
use crate::model::suspension::damper::Damper;
use crate::params;
use crate::rig::Rig;

params! {
    /// Top-mount bushing in series with the damper.
    pub struct TopMount {
        enabled: bool = false => flag("", 0.0, 1.0, "switch the effect on"),
        amplitude: f64 = 1.0 => real("-", 0.0, 10.0, "scale on the mount's compliance (0 = rigid mount)"),
        mount: TopMountParams = TopMountParams::default() => group("mount stiffness and damping, axial, damper path"),
    }
}

impl Effect for TopMount {
    const DESCRIPTOR: Descriptor = Descriptor {
        name: "top_mount",
        group_doc: "top mount: rubber bushing in series with the damper (thesis ch. 4)",
        models: "Kelvin-Voigt rubber mount (k_t, c_t) in series with the damper: F_d(MR ż − ṡ) = k_t s + c_t ṡ",
        thesis: "ch. 4, suspension bearing characteristic (top mount stiffness and damping)",
        signature: "damper force too large and too early at high frequency, growing with frequency and damper force; nothing in quasi-static strokes",
        isolated_by: "suspension_bench (sine sweeps to high frequency)",
        acts_in: &[Component::Corner],
        split: true,
        acts_with: None,
        screening: Some(Screening {
            shape: &["mount.stiffness", "mount.damping", "mount.clearance", "mount.carries_spring"],
            // The mount's damping is not scanned: on a bench record it trades with the force channel's delay (a
            // damping above the truth with a lag, below it with a lead), and with the delay free the scan and the
            // refit run along that ridge to the damping's bound.
            scan: &[ShapeScan { key: "mount.carries_spring", grid: Grid::Choices(&[0.0, 1.0]) }],
            look_alikes: &[LookAlike {
                other: None,
                separate_by: "sweeps to higher frequency at a fixed damper-velocity amplitude (the mount's share grows with frequency, the other's does not)",
            }],
            trades_with_delay: &["mount.damping"],
            ..Screening::linear(&[Rig::SuspensionBench], 0.2)
        }),
    };
    /// Mount deflection (m, along the damper, + compressed) and its rate (m/s) per corner.
    type Memory = [[f64; 2]; 4];
    type Built = ();

    crate::effect_switch!();

    fn validate(&self) -> Result<(), RelationError> {
        if self.mount.carries_spring && self.mount.clearance > 0.0 {
            return Err(RelationError::Rule {
                key: "mount.clearance".into(),
                rule: "must be 0 when mount.carries_spring is on (the spring's preload keeps a strut-carried mount closed)".into(),
            });
        }
        Ok(())
    }

    /// The series solve of damper and mount needs a unique damper velocity for each force.
    fn build(&self, ctx: &BuildContext) -> Result<(), RelationError> {
        if self.active() == 0.0 {
            return Ok(());
        }
        for c in Corner::ALL {
            if !ctx.dampers[c.index()].table().is_non_decreasing() {
                let axle = if c.is_front() { "front" } else { "rear" };
                let rule = format!("needs axle.{axle}.damper.force not to fall as axle.{axle}.damper.velocity rises (the series solve needs one damper velocity per force)");
                return Err(RelationError::Rule { key: "effects.top_mount".into(), rule });
            }
        }
        Ok(())
    }

    fn damper_force(&self, a: f64, mem: &[[f64; 2]; 4], m: &CornerMotion) -> Option<f64> {
        Some(m.damper.motion_ratio() * self.mount.damper_force(&self.mount.strut(m), a, mem[m.index][0]))
    }

    fn after_corner_step(&self, a: f64, mem: &mut [[f64; 2]; 4], m: &CornerMotion) {
        mem[m.index] = self.mount.deflection_after(&self.mount.strut(m), a, mem[m.index], m.step);
    }
}

params! {
    /// Top-mount bushing in series with the damper.
    pub struct TopMountParams {
        stiffness: f64 = 1.2e6 => real("N/m", 1e4, 1e9, "axial stiffness k_t of the damper-path mount (1.2 kN/mm)"),
        damping: f64 = 300.0 => real("N s/m", 1.0, 1e5, "axial damping c_t of the mount (rubber loss)"),
        clearance: f64 = 0.0 => real("m", 0.0, 0.02, "total axial free play g of the damper path (worn bushing, loose mount): no force while |s| < g/2"),
        carries_spring: bool = false => flag("", 0.0, 1.0, "the mount carries the spring as well (a MacPherson strut's top mount): spring and damper act through it"),
    }
}

/// What the mount is in series with at one instant: the damper, the spring's rate at design along the strut
/// (0 when the mount carries the damper only), and the strut's travel and rate.
pub struct Strut<'a> {
    pub damper: &'a Damper,
    pub spring_rate: f64,
    pub travel: f64,
    pub rate: f64,
}

impl TopMountParams {
    /// Mount stiffness and damping at amplitude a > 0 (a scales the compliance).
    fn scaled(&self, amplitude: f64) -> (f64, f64) {
        (self.stiffness / amplitude, self.damping / amplitude)
    }

    /// Mount deflection beyond the clearance (None inside the gap).
    fn engaged(&self, s: f64) -> Option<f64> {
        let half = 0.5 * self.clearance;
        (s.abs() >= half).then(|| s - half * s.signum())
    }

    /// The strut of a corner's motion, with the spring when the mount carries it.
    fn strut<'a>(&self, m: &CornerMotion<'a>) -> Strut<'a> {
        let spring_rate = if self.carries_spring { m.spring.design_rate() } else { 0.0 };
        Strut { damper: m.damper, spring_rate, travel: m.travel, rate: m.rate }
    }

    /// Damper-path force at the damper (N) through the mount of deflection `s` (held): F_d(v), less the spring's
    /// compression the mount takes (k_s s) when it carries the spring.
    pub fn damper_force(&self, strut: &Strut, amplitude: f64, s: f64) -> f64 {
        let Some(se) = self.engaged(s) else { return 0.0 };
        let (k, c) = self.scaled(amplitude);
        let mr = strut.damper.motion_ratio();
        let ks = strut.spring_rate;
        let v = strut.damper.table().solve_plus_linear(c, (k + ks) * se - ks * mr * strut.travel + c * mr * strut.rate);
        strut.damper.table().eval(v) - ks * se
    }

    /// Mount deflection and its rate, `[s, ṡ]`, after a step of `h` ending at the strut's travel and rate, from
    /// `[s, ṡ]` at its start (the θ-method of the module doc; inside the gap the rod rests in the tube at the
    /// damper's zero-force velocity).
    pub fn deflection_after(&self, strut: &Strut, amplitude: f64, [s, s_rate]: [f64; 2], h: f64) -> [f64; 2] {
        let mr = strut.damper.motion_ratio();
        let table = strut.damper.table();
        let Some(se) = self.engaged(s) else {
            let rate = mr * strut.rate - table.solve_plus_linear(1e-9, 0.0);
            return [s + h * rate, rate];
        };
        let (k, c) = self.scaled(amplitude);
        let stiffness = k + strut.spring_rate;
        // The series mode's time constant at the damper velocity of the step's start.
        let tau = (table.slope(mr * strut.rate - s_rate).max(0.0) + c) / stiffness;
        let theta = (1.0 - tau / h).max(0.5);
        let start = se + (1.0 - theta) * h * s_rate;
        let b = c + theta * stiffness * h;
        let v = table.solve_plus_linear(b, stiffness * start - strut.spring_rate * mr * strut.travel + b * mr * strut.rate);
        let rate = mr * strut.rate - v;
        [s + (1.0 - theta) * h * s_rate + theta * h * rate, rate]
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::suspension::damper::DamperParams;

    #[test]
    fn quasi_static_strokes_leave_the_damper_force_unchanged() {
        // A slow ramp: the mount carries F_d with s = F_d/k, so the force equals the rigid-mount damper's.
        let d = Damper::new(&DamperParams::default()).unwrap();
        let tm = TopMountParams::default();
        let (h, zd) = (1e-3, 0.05);
        let strut = Strut { damper: &d, spring_rate: 0.0, travel: 0.0, rate: zd };
        let mut s = [0.0; 2];
        for _ in 0..2000 {
            s = tm.deflection_after(&strut, 1.0, s, h);
        }
        let s = s[0];
        let rigid = d.table().eval(d.motion_ratio() * zd);
        assert!((tm.damper_force(&strut, 1.0, s) - rigid).abs() < 1e-6 * rigid.abs());
        assert!((s - rigid / tm.stiffness).abs() < 1e-9);
    }

    #[test]
    fn a_strut_carried_mount_held_at_a_travel_gives_the_series_rate_of_spring_and_mount() {
        // Held still at travel z, the mount creeps to s = k_s MR z/(k_s + k_t): the damper path then takes
        // k_s s off the spring's force, and the wheel feels the series rate MR² k_s k_t/(k_s + k_t).
        let d = Damper::new(&DamperParams::default()).unwrap();
        let tm = TopMountParams { carries_spring: true, stiffness: 4e5, ..TopMountParams::default() };
        let (ks, z, mr) = (26600.0, 0.02, d.motion_ratio());
        let strut = Strut { damper: &d, spring_rate: ks, travel: z, rate: 0.0 };
        let mut s = [0.0; 2];
        for _ in 0..20000 {
            s = tm.deflection_after(&strut, 1.0, s, 1e-3);
        }
        let s = s[0];
        let wheel = mr * (ks * mr * z + tm.damper_force(&strut, 1.0, s));
        let series = mr * mr * ks * tm.stiffness / (ks + tm.stiffness) * z;
        assert!((wheel - series).abs() < 1e-6 * series, "{wheel} vs {series}");
    }

    /// The sampled response of a linear damper c_d through the mount to a sine travel rate at `f`, against the
    /// series impedance Z = Z_d Z_t/(Z_d + Z_t) (Z_d = c_d, Z_t = c_t + k_t/(jω)): the worst error of the force
    /// over the last two of four cycles, as a share of its amplitude.
    fn sine_response_error(tm: &TopMountParams, h: f64, f: f64) -> f64 {
        let c_d = 3000.0;
        let d = Damper::new(&DamperParams { motion_ratio: 1.0, velocity: vec![-1.0, 1.0], force: vec![-c_d, c_d] }).unwrap();
        let w = 2.0 * std::f64::consts::PI * f;
        let (zt_re, zt_im) = (tm.damping, -tm.stiffness / w);
        let (num_re, num_im) = (c_d * zt_re, c_d * zt_im);
        let (den_re, den_im) = (c_d + zt_re, zt_im);
        let den = den_re * den_re + den_im * den_im;
        let z = ((num_re * den_re + num_im * den_im) / den, (num_im * den_re - num_re * den_im) / den);
        let (amp, phase) = ((z.0 * z.0 + z.1 * z.1).sqrt(), z.1.atan2(z.0));
        let n = (4.0 / (f * h)).round() as usize;
        let mut s = [0.0; 2];
        let mut worst = 0.0_f64;
        for k in 0..=n {
            let t = k as f64 * h;
            let strut = Strut { damper: &d, spring_rate: 0.0, travel: 0.0, rate: (w * t).cos() };
            if k >= n / 2 {
                worst = worst.max((tm.damper_force(&strut, 1.0, s[0]) - amp * (w * t + phase).cos()).abs() / amp);
            }
            s = tm.deflection_after(&Strut { rate: (w * (t + h)).cos(), ..strut }, 1.0, s, h);
        }
        worst
    }

    #[test]
    fn a_sine_through_the_mount_follows_the_series_impedance_without_the_update_adding_a_lag() {
        // 1 kHz sampling, the mount's corner at k/(c_d + c_t) = 364 1/s (58 Hz). A lag of half a sample, what a
        // backward-Euler update gives, would be an error of 2π f h/2 of the amplitude: 1.6 % at 5 Hz, 4.7 % at
        // 15 Hz (measured with θ = 1: 0.12 % and 1.1 %, the lag partly offset by its damping).
        let tm = TopMountParams::default();
        for (f, bound) in [(5.0, 1e-4), (15.0, 5e-4), (40.0, 5e-3)] {
            let worst = sine_response_error(&tm, 1e-3, f);
            assert!(worst < bound, "{f} Hz: worst error {worst:.2e} of the amplitude");
        }
        // A stiff mount (τ ≈ 3 µs at a 1 ms step): the update leans to backward Euler and does not ring.
        let stiff = TopMountParams { stiffness: 1e9, ..TopMountParams::default() };
        let worst = sine_response_error(&stiff, 1e-3, 15.0);
        assert!(worst < 1e-3, "stiff mount: worst error {worst:.2e}");
    }
}
