//! Effects: the thesis's key-link models as named, switchable physical mechanisms (DESIGN.md "Effects").
//!
//! Each effect has a switch (`effects.<name>.enabled`), one amplitude whose zero gives exactly the model
//! without it, its own parameters with units and bounds (all of them vehicle-file keys, `--set` keys and FMU
//! parameters, because they live in the parameter table), documentation and a residual signature
//! (`catalogue()`, printed by `wheelload effects`). Effects with memory keep it in [`EffectState`], updated
//! once per integration step (stable closed-form updates), so the continuous state vector does not change —
//! except for `carcass`, whose 12 ring states per corner always sit in the state vector (`layout::RING0..`) and
//! stay exactly zero when it is off or at amplitude 0.
//!
//! Adding an effect: one file here with its parameters and equations, one group in [`EffectsParams`], one
//! entry in [`catalogue`], and its term at the site it acts on (suspension force, rack, tyre).

pub mod bump_stop;
pub mod fancher;
pub mod friction;
pub mod steering_assist;
pub mod top_mount;

use crate::model::tire::ring::{RingHysteresis, RingParams};
use crate::params;
use bump_stop::BumpStopParams;
use friction::LuGreParams;
use steering_assist::AssistParams;
use top_mount::TopMountParams;

params! {
    /// Strut and bushing dry friction (LuGre), per corner at the damper.
    pub struct StrutFriction {
        enabled: bool = false => flag("", 0.0, 1.0, "switch the effect on"),
        amplitude: f64 = 1.0 => real("-", 0.0, 10.0, "scale on the friction force (0 = no friction)"),
        lugre: LuGreParams = LuGreParams::default() => group("LuGre friction at the damper rod"),
    }
}

params! {
    /// Bump and rebound stops.
    pub struct BumpStop {
        enabled: bool = false => flag("", 0.0, 1.0, "switch the effect on"),
        amplitude: f64 = 1.0 => real("-", 0.0, 10.0, "scale on the stop forces (0 = no stops)"),
        stop: BumpStopParams = BumpStopParams::default() => group("stop characteristics"),
    }
}

params! {
    /// Damper asymmetry beyond the F-v table.
    pub struct DamperAsymmetry {
        enabled: bool = false => flag("", 0.0, 1.0, "switch the effect on"),
        amplitude: f64 = 600.0 => real("N s/m", -1e4, 1e4, "extra compression damping Δc at the damper, F = Δc·max(v, 0)"),
    }
}

params! {
    /// Top-mount bushing in series with the damper.
    pub struct TopMount {
        enabled: bool = false => flag("", 0.0, 1.0, "switch the effect on"),
        amplitude: f64 = 1.0 => real("-", 0.0, 10.0, "scale on the mount's compliance (0 = rigid mount)"),
        mount: TopMountParams = TopMountParams::default() => group("mount stiffness and damping, axial, damper path"),
    }
}

params! {
    /// Load-dependent tyre relaxation lengths.
    pub struct TireRelaxation {
        enabled: bool = false => flag("", 0.0, 1.0, "switch the effect on"),
        amplitude: f64 = 1.0 => real("-", 0.0, 5.0, "exponent a of sigma = sigma_nom (sigma(Fz)/sigma_nom)^a: 0 the nominal-load lengths, 1 the tyre file's load-dependent lengths"),
    }
}

params! {
    /// Kingpin dry friction (top-mount bearing, ball joints).
    pub struct KingpinFriction {
        enabled: bool = false => flag("", 0.0, 1.0, "switch the effect on"),
        amplitude: f64 = 1.0 => real("-", 0.0, 10.0, "scale on the friction torque"),
        lugre: LuGreParams = LuGreParams { coulomb: 3.0, stiction: 4.0, stribeck_velocity: 0.01, presliding: 5e-4, viscous: 0.0 } => group("LuGre friction per kingpin (torque N.m, rate rad/s, deflection rad)"),
    }
}

params! {
    /// Rack dry friction (rack-and-pinion mesh, rack bushes and seals).
    pub struct RackFriction {
        enabled: bool = false => flag("", 0.0, 1.0, "switch the effect on"),
        amplitude: f64 = 1.0 => real("-", 0.0, 10.0, "scale on the friction force"),
        lugre: LuGreParams = LuGreParams { coulomb: 150.0, stiction: 200.0, stribeck_velocity: 0.002, presliding: 5e-5, viscous: 0.0 } => group("LuGre friction at the rack (force N, rate m/s, deflection m)"),
    }
}

params! {
    /// Power steering assist.
    pub struct SteeringAssist {
        enabled: bool = false => flag("", 0.0, 1.0, "switch the effect on"),
        amplitude: f64 = 1.0 => real("-", 0.0, 5.0, "scale on the assist torque"),
        eps: AssistParams = AssistParams::default() => group("EPS boost curve, speed gain, motor lag"),
    }
}

params! {
    /// Freeplay (lash) in the steering column and rack mesh.
    pub struct SteeringFreeplay {
        enabled: bool = false => flag("", 0.0, 1.0, "switch the effect on"),
        amplitude: f64 = 0.017 => real("rad", 0.0, 0.5, "total angular freeplay at the steering wheel (1 deg; 0 = none)"),
    }
}

params! {
    /// K&C hysteresis: Fancher loops of toe, camber and wheel-centre position against travel and force.
    pub struct KcHysteresis {
        enabled: bool = false => flag("", 0.0, 1.0, "switch the effect on"),
        amplitude: f64 = 1.0 => real("-", 0.0, 10.0, "scale on the loop heights"),
        toe_loop: f64 = 0.0015 => real("rad", 0.0, 0.05, "height of the toe-travel loop (upper minus lower envelope)"),
        camber_loop: f64 = 0.0015 => real("rad", 0.0, 0.05, "height of the camber-travel loop"),
        lateral_loop: f64 = 0.0008 => real("m", 0.0, 0.05, "height of the loop of wheel-centre lateral position against travel"),
        longitudinal_loop: f64 = 0.0010 => real("m", 0.0, 0.05, "height of the loop of wheel-centre longitudinal position against travel"),
        beta: f64 = 0.004 => real("m", 1e-5, 0.2, "Fancher transition length β: travel after a reversal to reach the other envelope within e^-1"),
        toe_force_loop: f64 = 0.0005 => real("rad", 0.0, 0.05, "height of the toe loop against the lateral force towards the vehicle centre"),
        camber_force_loop: f64 = 0.0005 => real("rad", 0.0, 0.05, "height of the camber loop against the lateral force"),
        lateral_force_loop: f64 = 0.0002 => real("m", 0.0, 0.05, "height of the loop of wheel-centre lateral position against the lateral force"),
        longitudinal_force_loop: f64 = 0.0003 => real("m", 0.0, 0.05, "height of the loop of wheel-centre longitudinal position against the longitudinal force"),
        beta_force: f64 = 300.0 => real("N", 1.0, 1e5, "Fancher transition in force: force change after a reversal to reach the other envelope within e^-1"),
    }
}

params! {
    /// Tyre carcass as a rigid ring on the rim (`model::tire::ring`): belt modes, nonlinear hysteretic carcass.
    pub struct Carcass {
        enabled: bool = false => flag("", 0.0, 1.0, "switch the effect on"),
        amplitude: f64 = 1.0 => real("-", 0.0, 1.0, "fraction of the ring that is free (0 = rigid tyre, 1 = full rigid-ring carcass)"),
        ring: RingParams = RingParams::default() => group("rigid-ring data (the residual stiffness is recomputed from the tyre file's vertical stiffness)"),
    }
}

params! {
    /// The rate-independent (Dahl) hysteresis of the ring carcass, as an effect of its own so its absence can be
    /// diagnosed; acts only where the `carcass` effect is on. On by default: the ring's data include it.
    pub struct CarcassHysteresis {
        enabled: bool = true => flag("", 0.0, 1.0, "switch the effect on (on by default; no effect without the carcass)"),
        amplitude: f64 = 1.0 => real("-", 0.0, 10.0, "scale on the ring's Dahl hysteresis forces and moments in all six directions (0 = elastic and viscous carcass only)"),
    }
}

params! {
    /// Force transfer through the guiding mechanism (two-force rods), varying with travel, with the anti-dive /
    /// anti-squat split: the virtual-work coupling of the horizontal tyre forces and the tyre moments into the
    /// wheel travel (`model::suspension` module doc, physics.md §4.3). On by default: it is part of the thesis's
    /// core model; switching it off gives a model whose links carry the horizontal forces horizontally.
    pub struct ForceTransfer {
        enabled: bool = true => flag("", 0.0, 1.0, "switch the effect on (on by default: part of the core model)"),
        amplitude: f64 = 1.0 => real("-", 0.0, 2.0, "scale on the rod angles tan θ = ∂y_cp/∂z, tan φ = ∂x_cp/∂z (1 = the K&C curves' slopes; 0 = roll and pitch centres at the ground: no jacking, anti-dive or anti-squat)"),
    }
}

params! {
    /// The effect catalogue's parameters.
    pub struct EffectsParams {
        strut_friction: StrutFriction = StrutFriction::default() => group("strut friction: LuGre dry friction in strut and bushings (thesis ch. 4)"),
        bump_stop: BumpStop = BumpStop::default() => group("bump stop: jounce bumper with hysteresis and rebound stop (thesis ch. 4)"),
        damper_asymmetry: DamperAsymmetry = DamperAsymmetry::default() => group("damper asymmetry: extra compression damping (thesis ch. 4)"),
        top_mount: TopMount = TopMount::default() => group("top mount: rubber bushing in series with the damper (thesis ch. 4)"),
        tire_relaxation: TireRelaxation = TireRelaxation::default() => group("tyre relaxation length varying with load (thesis ch. 3)"),
        kingpin_friction: KingpinFriction = KingpinFriction::default() => group("kingpin dry friction with stick (thesis ch. 2)"),
        rack_friction: RackFriction = RackFriction::default() => group("rack dry friction with stick (thesis ch. 2)"),
        steering_assist: SteeringAssist = SteeringAssist::default() => group("EPS power assist (thesis ch. 2)"),
        steering_freeplay: SteeringFreeplay = SteeringFreeplay::default() => group("steering freeplay: lash in series with the torsion bar (thesis ch. 2)"),
        kc_hysteresis: KcHysteresis = KcHysteresis::default() => group("K&C correction with Fancher hysteresis against travel (thesis ch. 5)"),
        carcass: Carcass = Carcass::default() => group("tyre carcass: rigid ring with nonlinear hysteretic carcass (thesis ch. 3)"),
        carcass_hysteresis: CarcassHysteresis = CarcassHysteresis::default() => group("carcass hysteresis: the ring's Dahl loops in six directions (thesis ch. 3)"),
        force_transfer: ForceTransfer = ForceTransfer::default() => group("force transfer through the guiding mechanism: jacking, anti-dive, anti-squat, varying with travel (thesis ch. 2)"),
    }
}

impl EffectsParams {
    /// Amplitude of an effect that is on, else 0 (so "off" and "amplitude 0" are the same model).
    pub fn strut_friction(&self) -> f64 {
        if self.strut_friction.enabled { self.strut_friction.amplitude } else { 0.0 }
    }
    pub fn bump_stop(&self) -> f64 {
        if self.bump_stop.enabled { self.bump_stop.amplitude } else { 0.0 }
    }
    pub fn damper_asymmetry(&self) -> f64 {
        if self.damper_asymmetry.enabled { self.damper_asymmetry.amplitude } else { 0.0 }
    }
    pub fn top_mount(&self) -> f64 {
        if self.top_mount.enabled { self.top_mount.amplitude } else { 0.0 }
    }
    pub fn tire_relaxation(&self) -> f64 {
        if self.tire_relaxation.enabled { self.tire_relaxation.amplitude } else { 0.0 }
    }
    pub fn kingpin_friction(&self) -> f64 {
        if self.kingpin_friction.enabled { self.kingpin_friction.amplitude } else { 0.0 }
    }
    pub fn rack_friction(&self) -> f64 {
        if self.rack_friction.enabled { self.rack_friction.amplitude } else { 0.0 }
    }
    pub fn steering_assist(&self) -> f64 {
        if self.steering_assist.enabled { self.steering_assist.amplitude } else { 0.0 }
    }
    pub fn steering_freeplay(&self) -> f64 {
        if self.steering_freeplay.enabled { self.steering_freeplay.amplitude } else { 0.0 }
    }
    pub fn kc_hysteresis(&self) -> f64 {
        if self.kc_hysteresis.enabled { self.kc_hysteresis.amplitude } else { 0.0 }
    }
    pub fn carcass(&self) -> f64 {
        if self.carcass.enabled { self.carcass.amplitude } else { 0.0 }
    }
    pub fn carcass_hysteresis(&self) -> f64 {
        if self.carcass_hysteresis.enabled { self.carcass_hysteresis.amplitude } else { 0.0 }
    }
    pub fn force_transfer(&self) -> f64 {
        if self.force_transfer.enabled { self.force_transfer.amplitude } else { 0.0 }
    }
}

/// The memory of the effects, updated once per integration step (part of the simulation and FMU state).
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct EffectState {
    /// LuGre bristle deflection of the strut friction per corner (m, at the damper).
    pub strut_bristle: [f64; 4],
    /// LuGre bristle deflection of the kingpin friction, front left and right (rad).
    pub kingpin_bristle: [f64; 2],
    /// EPS motor torque after its lag (N.m).
    pub assist_torque: f64,
    /// K&C hysteresis offsets from the midline per corner: toe, camber (rad), lateral, longitudinal (m).
    pub kc_offset: [[f64; 4]; 4],
    /// Travel at the last update and its direction (+1 rising, −1 falling) per corner.
    pub kc_travel: [f64; 4],
    pub kc_direction: [f64; 4],
    /// Rigid-ring carcass hysteresis memory per corner (Dahl states and reference deflections).
    pub ring: [RingHysteresis; 4],
    /// Top-mount deflection per corner (m, along the damper, + compressed).
    pub top_mount: [f64; 4],
    /// LuGre bristle deflection of the rack friction (m).
    pub rack_bristle: f64,
    /// K&C hysteresis against force per corner: offsets (toe, camber, lateral, longitudinal), the last lateral
    /// (towards the centre) and longitudinal contact force (N) and their directions of change.
    pub kc_force_offset: [[f64; 4]; 4],
    pub kc_force: [[f64; 2]; 4],
    pub kc_force_direction: [[f64; 2]; 4],
}

impl EffectState {
    /// K&C hysteresis offsets of corner i, against travel and against force together.
    pub fn kc_total(&self, i: usize) -> [f64; 4] {
        std::array::from_fn(|j| self.kc_offset[i][j] + self.kc_force_offset[i][j])
    }

    pub const LEN: usize = 7 + 16 + 8 + 4 * RingHysteresis::LEN + 4 + 1 + 32;

    pub fn to_vec(&self) -> Vec<f64> {
        let mut v = self.strut_bristle.to_vec();
        v.extend_from_slice(&self.kingpin_bristle);
        v.push(self.assist_torque);
        v.extend(self.kc_offset.iter().flatten());
        v.extend_from_slice(&self.kc_travel);
        v.extend_from_slice(&self.kc_direction);
        for r in &self.ring {
            v.extend_from_slice(&r.to_array());
        }
        v.extend_from_slice(&self.top_mount);
        v.push(self.rack_bristle);
        v.extend(self.kc_force_offset.iter().flatten());
        v.extend(self.kc_force.iter().flatten());
        v.extend(self.kc_force_direction.iter().flatten());
        v
    }

    /// The inverse of `to_vec` (None for a slice of another length).
    pub fn from_slice(s: &[f64]) -> Option<Self> {
        if s.len() != Self::LEN {
            return None;
        }
        // Read the fields in `to_vec`'s order.
        let mut at = 0;
        let mut take = |n: usize| {
            at += n;
            &s[at - n..at]
        };
        let arr = |v: &[f64]| -> [f64; 4] { std::array::from_fn(|j| v[j]) };
        let pair = |v: &[f64]| -> [f64; 2] { [v[0], v[1]] };
        let strut_bristle = arr(take(4));
        let kingpin_bristle = pair(take(2));
        let assist_torque = take(1)[0];
        let kc_offset = std::array::from_fn(|_| arr(take(4)));
        let kc_travel = arr(take(4));
        let kc_direction = arr(take(4));
        let ring = std::array::from_fn(|_| RingHysteresis::from_slice(take(RingHysteresis::LEN)).unwrap_or_default());
        let top_mount = arr(take(4));
        let rack_bristle = take(1)[0];
        let kc_force_offset = std::array::from_fn(|_| arr(take(4)));
        let kc_force = std::array::from_fn(|_| pair(take(2)));
        let kc_force_direction = std::array::from_fn(|_| pair(take(2)));
        Some(Self {
            strut_bristle,
            kingpin_bristle,
            assist_torque,
            kc_offset,
            kc_travel,
            kc_direction,
            ring,
            top_mount,
            rack_bristle,
            kc_force_offset,
            kc_force,
            kc_force_direction,
        })
    }
}

impl KcHysteresis {
    /// Loop heights (toe, camber, lateral, longitudinal) scaled by the amplitude.
    pub fn heights(&self, amplitude: f64) -> [f64; 4] {
        [self.toe_loop, self.camber_loop, self.lateral_loop, self.longitudinal_loop].map(|h| amplitude * h)
    }

    /// Fancher update of one corner's offsets (from the midline, envelopes ±h/2) for travel z_old → z_new.
    pub fn update(&self, amplitude: f64, offsets: &mut [f64; 4], z_old: f64, z_new: f64, direction: &mut f64) {
        fancher_step(offsets, &self.heights(amplitude), self.beta, z_new - z_old, direction);
    }

    /// Fancher update of one corner's force-driven offsets for the carrier-frame contact forces (lateral towards
    /// the vehicle centre, longitudinal) going from `f_old` to `f_new`: toe, camber and lateral position loop
    /// against the lateral force, longitudinal position against the longitudinal force (transition `beta_force`).
    pub fn update_force(&self, amplitude: f64, offsets: &mut [f64; 4], f_old: [f64; 2], f_new: [f64; 2], direction: &mut [f64; 2]) {
        let lateral = [self.toe_force_loop, self.camber_force_loop, self.lateral_force_loop].map(|h| amplitude * h);
        fancher_step(&mut offsets[..3], &lateral, self.beta_force, f_new[0] - f_old[0], &mut direction[0]);
        fancher_step(&mut offsets[3..], &[amplitude * self.longitudinal_force_loop], self.beta_force, f_new[1] - f_old[1], &mut direction[1]);
    }
}

/// One Fancher step (physics.md §3.3) of offsets from the midline, envelopes ±h/2, for an input change dx:
/// o ← e + (o − e)·exp(−|dx|/β), e = ±h/2 by the direction of motion (kept through dx = 0).
fn fancher_step(offsets: &mut [f64], heights: &[f64], beta: f64, dx: f64, direction: &mut f64) {
    if dx == 0.0 {
        return;
    }
    *direction = dx.signum();
    let decay = (-dx.abs() / beta).exp();
    for (o, h) in offsets.iter_mut().zip(heights) {
        let env = 0.5 * h * *direction;
        *o = env + (*o - env) * decay;
    }
}

/// What `wheelload effects` prints about one effect.
pub struct EffectInfo {
    pub name: &'static str,
    pub models: &'static str,
    pub thesis: &'static str,
    pub signature: &'static str,
    pub rig: &'static str,
}

pub fn catalogue() -> Vec<EffectInfo> {
    vec![
        EffectInfo {
            name: "strut_friction",
            models: "dry friction of strut seals, guides and bushings with stick (LuGre): F = σ0 z, ż = v − σ0|v|z/g(v)",
            thesis: "ch. 4, suspension bearing characteristic, transient model with friction",
            signature: "step of 2Fc at every velocity reversal; force-travel loop a rectangle of height 2Fc; largest relative error at small amplitude",
            rig: "suspension_bench (quasi-static triangle wave)",
        },
        EffectInfo {
            name: "bump_stop",
            models: "jounce bumper beyond its clearance (table, loading/unloading branches) and a linear rebound stop",
            thesis: "ch. 4, elastic limiters",
            signature: "zero inside the free travel, bursts at peak jounce; only the outer travel bins of the residual map light up",
            rig: "suspension_bench (large-amplitude triangle wave)",
        },
        EffectInfo {
            name: "damper_asymmetry",
            models: "extra compression damping Δc·max(v, 0) at the damper",
            thesis: "ch. 4, damper characteristic",
            signature: "residual proportional to velocity in one half-plane only; non-zero mean force under a symmetric sine",
            rig: "suspension_bench (sine sweeps)",
        },
        EffectInfo {
            name: "top_mount",
            models: "Kelvin-Voigt rubber mount (k_t, c_t) in series with the damper: F_d(MR ż − ṡ) = k_t s + c_t ṡ",
            thesis: "ch. 4, suspension bearing characteristic (top mount stiffness and damping)",
            signature: "damper force too large and too early at high frequency, growing with frequency and damper force; nothing in quasi-static strokes",
            rig: "suspension_bench (sine sweeps to high frequency)",
        },
        EffectInfo {
            name: "tire_relaxation",
            models: "relaxation lengths σ = σ_nom (σ(Fz)/σ_nom)^a from the tyre file's σκ(Fz), σα(Fz) (a = amplitude; 1 = the file's load dependence)",
            thesis: "ch. 3, transient tyre response",
            signature: "residual ≈ −τ dF/dt that changes with wheel load; phase error growing with frequency",
            rig: "tire_rig / vehicle step steer",
        },
        EffectInfo {
            name: "kingpin_friction",
            models: "dry friction with stick at each kingpin (LuGre in rotation), reacted through the steer curve at the rack",
            thesis: "ch. 2, kingpin dry friction",
            signature: "torque steps at steering-rate reversals; flat on-centre dead band; loop width 2Tf in torque-angle",
            rig: "steering_rig (on-centre weave)",
        },
        EffectInfo {
            name: "rack_friction",
            models: "dry friction with stick at the rack (LuGre in translation): mesh, bushes and seals",
            thesis: "ch. 2, rack dry friction",
            signature: "steering-torque steps of 2 F_c r_p at steering reversals, independent of the steer curve; torque-angle loop of that width",
            rig: "steering_rig (on-centre weave)",
        },
        EffectInfo {
            name: "kc_hysteresis",
            models: "Fancher loops of toe, camber and wheel-centre position against travel and against the contact forces, between upper and lower envelopes (midline = the K&C curve and compliance)",
            thesis: "ch. 5, K&C correction model with hysteresis (Fancher formula, one-shot fit)",
            signature: "rate-independent loop of toe/camber against travel; after a reversal the error decays over a travel β (exponential, not a step)",
            rig: "kc_rig (bounce)",
        },
        EffectInfo {
            name: "steering_assist",
            models: "EPS boost curve with dead band and speed gain, motor lag, assist torque at the pinion",
            thesis: "ch. 2, power assist",
            signature: "steering-wheel torque too high by the boost ratio beyond the dead band, more so at low speed",
            rig: "steering_rig (angle sweep at several speeds)",
        },
        EffectInfo {
            name: "steering_freeplay",
            models: "angular lash b in series with the torsion bar: T_tb = k_tb (Δθ − sgn(Δθ) b/2) + c_tb Δθ̇ beyond |Δθ| = b/2 + b/8, 0 inside b/2 − b/8, C¹ flank take-up between",
            thesis: "ch. 2, steering system (freeplay)",
            signature: "flat zero-torque band of width b around each steering reversal in torque against angle; the rack lags the wheel by b/2",
            rig: "steering_rig (slow angle sweep)",
        },
        EffectInfo {
            name: "carcass",
            models: "rigid ring (belt + tread) on the rim in six directions: asymmetric, progressive, Dahl-hysteretic and viscous carcass; residual vertical spring to the road; contact evaluated at the ring",
            thesis: "ch. 3, pneumatic tyre model considering the nonlinear characteristic of the carcass",
            signature: "peak wheel-load error on short obstacles; resonance near 40–80 Hz in the wheel-load spectrum; load-unload loop",
            rig: "tire_rig",
        },
        EffectInfo {
            name: "carcass_hysteresis",
            models: "Dahl hysteresis of the ring carcass in all six directions, F_h = a·Fh·z, dz/dd = (1 − z sgn ḋ)/δh: a load-unload loop of width 2 a Fh independent of rate (with the carcass on)",
            thesis: "ch. 3, nonlinear hysteretic carcass",
            signature: "wheel-load error in phase with the deflection rate's sign, not its size: the same loop width at every frequency of a sweep (viscous damping's grows with frequency)",
            rig: "tire_rig (vertical sweep, load-unload)",
        },
        EffectInfo {
            name: "force_transfer",
            models: "two-force-rod transfer of the tyre wrench into the travel by virtual work, Q_z = F_z + a (F_x ∂x_cp/∂z + F_y ∂y_cp/∂z + M_tyre·∂θ/∂z), slopes re-evaluated at every travel; brake force at the contact patch (anti-dive, anti-lift), inboard drive at the wheel centre (anti-squat)",
            thesis: "ch. 2, suspension guiding-mechanism model (roll-centre theory)",
            signature: "spring-path force off by F_y tan θ in cornering (jacking: body heave growing with a_y) and by F_x tan φ in braking and traction (dive and squat too large by the anti-dive / anti-squat share); nothing at constant speed straight ahead",
            rig: "vehicle braking and steady cornering (pitch, heave); kc_rig lateral and longitudinal force compliance",
        },
    ]
}

#[cfg(test)]
mod state_tests {
    use super::EffectState;

    #[test]
    fn effect_state_round_trips_through_its_flat_form() {
        let v: Vec<f64> = (0..EffectState::LEN).map(|k| k as f64 * 0.5 - 3.0).collect();
        let s = EffectState::from_slice(&v).unwrap();
        assert_eq!(s.to_vec(), v);
        assert!(EffectState::from_slice(&v[1..]).is_none());
    }
}
