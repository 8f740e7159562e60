//! Tyre carcass as a rigid ring on the rim (thesis ch. 3: "pneumatic tyre model considering the nonlinear
//! characteristic of the carcass"; MF-Swift rigid ring, docs/physics.md §2.4; hysteresis docs/physics.md §3.2/§3.3).
//!
//! # What it models
//! The belt and tread are a rigid ring (mass m_b, inertias I_bx = I_bz about x/z and I_by about the spin axis)
//! held on the rim by the carcass (sidewalls + inflation gas) in all six directions. Between ring and road a
//! massless residual vertical spring-damper (c_rz, k_rz) acts in series; the contact model (slip, Magic Formula)
//! is evaluated at the ring and its wrench loads the ring, the carcass wrench loads the rim (wheel centre).
//! Per direction the carcass law is the thesis's nonlinear one: asymmetric (a different stiffness for negative
//! deflection), progressive (cubic term) and hysteretic (rate-independent Dahl element) plus viscous damping.
//! This brings the 40–80 Hz belt modes into the wheel-centre loads and lets the tyre store and dissipate energy
//! in loops the way a K&C rig measures them (static loops: elastic + hysteresis; sweeps: viscous).
//!
//! # Frames, signs, states
//! Carrier frame (non-spinning wheel carrier, ISO 8855 / TYDEX-W like the contact model): x forward in the wheel
//! plane, y along the spin axis (left), z up; rotations right-handed about those axes. Index i = 0..6 is
//! (x, y, z, rot x = camber, rot y = wind-up, rot z = yaw). The continuous state (12, for the vehicle's Runge–Kutta integrator) is
//!   `x[0..6]`  = d = ring − rim: translations (m) and small rotations (rad) of the ring relative to the rim,
//!   `x[6..12]` = ḋ, their rates (m/s, rad/s).
//! d_z > 0: the ring has moved up towards the rim (carcass compressed by the wheel load); θ_y > 0: the ring is
//! turned ahead of the rim in the rolling direction (+y; braking wind-up), θ_y < 0 when the rim drives. Wrenches `[Fx, Fy, Fz, Mx, My, Mz]` are
//! in carrier axes. The carcass force F_b,i is the force the ring exerts on the rim (the rim on the ring: −F_b).
//! The hysteresis memory ([`RingHysteresis`], 12 numbers) is discrete: updated once per step.
//!
//! # Equations (per direction i, deflection d, rate ḋ)
//! * Modal data → linear stiffness and damping (docs/physics.md §2.4, MF-Swift convention: multiply, f is the
//!   *undamped* natural frequency of the ring on a fixed rim with the contact free, per direction, I_i the ring
//!   mass or inertia):  c_i = (2π f_i)² I_i,   k_i = 2 ζ_i (2π f_i) I_i.
//! * Elastic backbone (asymmetric + progressive):  F_el(d) = c_i d + c3_i d³ for d ≥ 0,  r_i c_i d + c3_i d³ for
//!   d < 0  (r_i = `negative_ratio`, c3_i ≥ 0 = `cubic`). The modal frequency sets the d ≥ 0 branch.
//! * Hysteresis (Dahl, α = 1; = Bouc–Wen with n = 1, γ = 0; = Fancher's recursion, docs/physics.md §3.3, with flat
//!   envelopes ±Fh and β = δh):  F_h = Fh·w,  dw/dd = (1 − w·sgn ḋ)/δh,  |w| ≤ 1. Rate-independent: w depends on the deflection path
//!   only. Closed form for a monotone increment Δ (exact, unconditionally stable, keeps |w| ≤ 1):
//!   w(Δ) = s + (w₀ − s)·exp(−|Δ|/δh),  s = sgn Δ. The memory holds w₀ and the deflection d_ref at the start of
//!   the step; inside the Runge–Kutta stages F_h = Fh·w(d − d_ref) (a continuous hysteretic spring, tangent stiffness
//!   ≤ 2Fh/δh right after a reversal, Fh/δh from rest); after the step w₀ ← w(d_end − d_ref), d_ref ← d_end.
//!   A slow cycle of amplitude X ≫ δh gives a loop of width 2Fh and area ≈ 4 Fh X at every rate.
//! * Viscous: F_v = k_i ḋ (adds loop area π k ω X², ∝ frequency).
//! * Carcass:  F_b,i = F_el(d) + F_h + F_v  (ring on rim: +F_b; rim on ring: −F_b).
//! * Ring (relative coordinates in the carrier frame; a_rim = rim specific force a − g, α_rim = angular
//!   acceleration of the rim incl. the spin acceleration about y; Ω = spin + θ̇_y; G = I_by Ω):
//!   m_b (d̈ + a_rim) = F_c − F_b  (x, y, z);
//!   I_bx (θ̈_x + α_x) = M_c,x − M_b,x + G θ̇_z;   I_by (θ̈_y + α_y) = M_c,y − M_b,y;
//!   I_bz (θ̈_z + α_z) = M_c,z − M_b,z − G θ̇_x  (gyroscopic coupling of camber and yaw),
//!   with (F_c, M_c) the contact wrench reduced to the ring centre.
//! * Residual vertical contact:  F_z = max(0, c_r ρ_c + k_rz ρ̇_c) for ρ_c > 0, else 0, with ρ_c the tyre
//!   deflection evaluated at the ring (rim + offset). Series rule: 1/C_z = 1/c_bz + 1/c_rz
//!   ([`RingParams::residual_for_total`] gives c_rz for a tyre file's total C_z).
//!
//! # Amplitude (0..1): how the carcass is blended in
//! Amplitude a treats a fraction a of the ring as free and the rest (1 − a) as rigidly part of the wheel: the
//! ring equations above are a-independent (mass, stiffness and load all scale with a), and
//!   contact evaluated at rim + a·d (rotation a·θ, velocities a·ḋ, spin + a·θ̇_y),   [`Ring::contact_pose`]
//!   wrench on the rim  = (1 − a)·(contact wrench) + a·F_b,                          [`Ring::rim_wrench`]
//!   free ring inertia  = a·(m_b, I_bx, I_by, I_bz), to remove from the unsprung mass / wheel inertia,
//!   residual stiffness c_r(a) = 1/(1/c_rz + (1 − a)/c_bz), so the static series stiffness stays C_z for all a.
//! a = 0 is exactly the rigid tyre: `contact_pose` is zero, `rim_wrench` returns the contact wrench itself
//! (bit for bit), `derivatives` are zero (no ring state evolves), `update_hysteresis` does nothing, the inertia
//! share is zero; the caller then uses the tyre file's own vertical force instead of `contact_normal_force`.
//!
//! # Integration
//! RK4 is stable for ω h < 2√2 and RK3 for ω h < √3, both accurate (phase error ≈ (ωh)⁴/120 for RK4) for
//! ω h ≲ 1. Defaults: highest mode = vertical ring grounded through c_rz, √((c_bz + c_rz)/m_b) = 2π·82 Hz,
//! ω h = 0.52 at 1 ms (0.56 with the hysteresis tangent). [`Ring::max_angular_frequency`] / [`Ring::max_step`]
//! give the largest step for a parameter set (asymmetric branch, cubic term at a given deflection, hysteresis
//! tangent 2Fh/δh, residual); the vehicle divides its step until it is inside (1 ms for the defaults with RK3).
//! Damping ratios here are ≤ 0.1, far from the real-axis limits.
//!
//! # Defaults (205/55R16 C-segment tyre)
//! TNO MF-Swift 205/60R15 data (docs/physics.md §2.4) taken for the 205/55R16 (same width, R0 0.316 vs 0.313 m):
//! m_b = 7.698 kg, I_bx = I_bz = 0.3519, I_by = 0.4889 kg·m². Mapping of the four TNO frequencies, fixed by the
//! stiffnesses docs/physics.md lists (c_by = 5.23e5 N/m needs 41.47 Hz on m_b, c_bθ = 8.85e4 N·m/rad needs 67.73 Hz
//! on I_by; the other assignment would give 1.39e6 and 3.3e4):
//!
//! | direction             | f (Hz) | ζ     | c                 | k              |
//! |-----------------------|--------|-------|-------------------|----------------|
//! | x, z (in-plane)       | 76.63  | 0.049 | 1.785e6 N/m       | 363 N·s/m      |
//! | y (lateral)           | 41.47  | 0.005 | 5.23e5 N/m        | 20 N·s/m       |
//! | rot y (wind-up)       | 67.73  | 0.052 | 8.85e4 N·m/rad    | 21.6 N·m·s/rad |
//! | rot x, z (camber/yaw) | 53.46  | 0.1   | 3.97e4 N·m/rad    | 23.6 N·m·s/rad |
//!
//! c_rz = 2.64e5 N/m makes the series total 230 N/mm (the default tyre file; TNO's own 205/60R15 has
//! c_rz 2.38e5 for 209.7 N/mm), k_rz = 50 N·s/m (the default tyre file's VERTICAL_DAMPING). Asymmetry 1 and
//! cubic 0 (TNO's linear ring) until identified on the K&C rig; hysteresis Fh = 100 N (x, z), 50 N (y),
//! 5 N·m (wind-up), 2 N·m (camber, yaw) with δh = 1 mm / 1 mrad (tangent ≈ 5–10 % of c): illustrative values of
//! the order of quasi-static tyre loops, to be identified (static loops give Fh, δh, r, c3; sweeps give ζ).
//! The modal frequencies are those of the elastic backbone: with hysteresis on, vibration much smaller than δh
//! runs at √((c + Fh/δh)/I) instead (a few % higher), larger vibration at the set frequency.
//!
//! # Wiring into a vehicle (per corner)
//! 1. Continuous state: the 12 ring states; discrete: [`RingHysteresis`]; start from [`Ring::static_state`].
//! 2. [`Ring::contact_pose`] → shift the wheel kinematics given to the contact: centre += C·offset, velocity +=
//!    C·velocity, spin axis → [`Ring::spin_axis`], carrier rate += C·(rate_x, 0, rate_z), spin += rate_y (C =
//!    carrier axes in the world). With a > 0, take the normal force from [`Ring::contact_normal_force`] at the
//!    deflection and rate the contact computes there (residual spring, instead of the tyre file's C_z).
//! 3. Contact wrench about the shifted centre, in carrier axes → [`Ring::carcass`] (state only) →
//!    [`Ring::rim_wrench`]: the wrench the wheel centre carries (replaces the contact wrench there; its My drives
//!    the spin). Remove [`Ring::inertia_share`] from the unsprung mass, the WFT wheel mass and the spin inertia
//!    (hub WFT then reads rim_wrench − (m_w − a m_b)(a_rim − g)).
//! 4. After the vehicle's solve: rim specific force and angular acceleration (carrier axes) →
//!    [`Ring::derivatives`]. There is no algebraic loop: the rim sees only F_b, which depends on state only.
//! 5. After each accepted step: [`Ring::update_hysteresis`] with the end state.
//!
//! # Limits
//! Rigid ring only: no belt flexibility above ≈ 80–100 Hz (no flexible belt modes), no enveloping or effective
//! road (short obstacles still load one point; docs/physics.md §2.4's tandem cams are not here), no contact-patch mass
//! or dynamics beyond the contact model's relaxation (the total relaxation length is not re-split between
//! carcass and patch), linear residual vertical spring (the tyre file's Q_FZ2 / deflection curve is not used
//! when a > 0), small rotations (first order), carrier-rate terms (Coriolis, centripetal, gyroscopic moments of
//! the ring from carrier/steer rates) neglected against the 260–520 rad/s ring modes, no rotating-damping terms
//! of MF-Swift (k_b Ω couplings in the x–z plane), no speed or pressure dependence of the modal data, no
//! rim bottoming, one hysteresis element per direction (no amplitude-dependent stiffness beyond Dahl's).
//! TNO's lateral ζ = 0.005 lets the 41 Hz lateral mode ring for seconds on a fixed rim; rolling, the contact
//! slip damps it.

use crate::params;
use crate::params::RelationError;

/// Six-component wrench `[Fx, Fy, Fz, Mx, My, Mz]` (N, N·m), carrier axes.
pub type Wrench = [f64; 6];

/// Direction names, index order of states and wrenches.
pub const DIRECTIONS: [&str; 6] = ["x", "y", "z", "camber", "windup", "yaw"];

params! {
    /// One translational direction of the carcass (ring relative to rim).
    pub struct TranslationParams {
        frequency: f64 = 76.63 => real("Hz", 5.0, 300.0, "undamped natural frequency of the ring on a fixed rim, contact free: c = (2π f)² m_b"),
        damping_ratio: f64 = 0.049 => real("-", 0.0, 1.0, "viscous damping ratio of that mode: k = 2 ζ (2π f) m_b"),
        negative_ratio: f64 = 1.0 => real("-", 0.2, 5.0, "asymmetry: stiffness for negative deflection / stiffness for positive deflection"),
        cubic: f64 = 0.0 => real("N/m3", 0.0, 1e12, "progressive term c3: F_el = c d + c3 d³"),
        hysteresis_force: f64 = 100.0 => real("N", 0.0, 1e4, "Dahl hysteresis force amplitude Fh (slow-loop width 2 Fh)"),
        hysteresis_deflection: f64 = 1.0e-3 => real("m", 1e-5, 0.01, "Dahl characteristic deflection δh: 63 % of Fh after δh of travel from rest (tangent Fh/δh)"),
    }
}

params! {
    /// One rotational direction of the carcass (ring relative to rim).
    pub struct RotationParams {
        frequency: f64 = 53.46 => real("Hz", 5.0, 300.0, "undamped natural frequency of the ring on a fixed rim, contact free: c = (2π f)² I_b"),
        damping_ratio: f64 = 0.1 => real("-", 0.0, 1.0, "viscous damping ratio of that mode: k = 2 ζ (2π f) I_b"),
        negative_ratio: f64 = 1.0 => real("-", 0.2, 5.0, "asymmetry: stiffness for negative rotation / stiffness for positive rotation"),
        cubic: f64 = 0.0 => real("N.m/rad3", 0.0, 1e10, "progressive term c3: M_el = c θ + c3 θ³"),
        hysteresis_force: f64 = 2.0 => real("N.m", 0.0, 1e3, "Dahl hysteresis moment amplitude Mh (slow-loop width 2 Mh)"),
        hysteresis_deflection: f64 = 1.0e-3 => real("rad", 1e-5, 0.1, "Dahl characteristic rotation δh: 63 % of Mh after δh from rest (tangent Mh/δh)"),
    }
}

params! {
    /// Rigid-ring carcass (thesis ch. 3; MF-Swift ring, docs/physics.md §2.4). Defaults: TNO 205/60R15 modal data
    /// used for the 205/55R16 C-segment tyre; nonlinear terms illustrative until identified on the K&C rig.
    /// Signs are those of a left wheel (ISO axes, +y outward); right wheels get the mirror image (`mirrored`).
    pub struct RingParams {
        mass: f64 = 7.698 => real("kg", 0.5, 50.0, "ring (belt + tread) mass m_b (TNO 205/60R15: 7.698 of 9.3 kg)"),
        inertia_xz: f64 = 0.3519 => real("kg m2", 0.005, 10.0, "ring inertia about the carrier x and z axes I_bx = I_bz"),
        inertia_y: f64 = 0.4889 => real("kg m2", 0.005, 10.0, "ring inertia about the spin axis I_by"),
        longitudinal: TranslationParams = TranslationParams::default() => group("x: in-plane translation (TNO 76.63 Hz, ζ 0.049)"),
        lateral: TranslationParams = TranslationParams {
            frequency: 41.47, damping_ratio: 0.005, hysteresis_force: 50.0, ..TranslationParams::default()
        } => group("y: lateral translation (TNO 41.47 Hz, ζ 0.005)"),
        vertical: TranslationParams = TranslationParams::default() => group("z: in-plane translation, + ring up towards the rim (TNO 76.63 Hz, ζ 0.049; c_bz = c_bx)"),
        camber: RotationParams = RotationParams::default() => group("rotation about x (TNO 53.46 Hz, ζ 0.1)"),
        windup: RotationParams = RotationParams {
            frequency: 67.73, damping_ratio: 0.052, hysteresis_force: 5.0, ..RotationParams::default()
        } => group("rotation about y, wind-up (TNO 67.73 Hz, ζ 0.052)"),
        yaw: RotationParams = RotationParams::default() => group("rotation about z (TNO 53.46 Hz, ζ 0.1; c_bψ = c_bγ)"),
        residual_stiffness: f64 = 2.64e5 => real("N/m", 1e4, 1e8, "residual vertical stiffness c_rz ring→road in series: 1/Cz = 1/c_bz + 1/c_rz (230 N/mm total)"),
        residual_damping: f64 = 50.0 => real("N s/m", 0.0, 1e5, "residual vertical damping k_rz ring→road"),
    }
}

impl RingParams {
    /// Vertical carcass stiffness c_bz (N/m) from the modal data.
    pub fn vertical_stiffness(&self) -> f64 {
        let w = 2.0 * std::f64::consts::PI * self.vertical.frequency;
        w * w * self.mass
    }

    /// The same ring with every Dahl hysteresis force and moment scaled by `a` (the `carcass_hysteresis`
    /// effect: 0 leaves the elastic and viscous carcass without its rate-independent loops).
    pub fn with_hysteresis_scaled(&self, a: f64) -> Self {
        let mut r = self.clone();
        for t in [&mut r.longitudinal, &mut r.lateral, &mut r.vertical] {
            t.hysteresis_force *= a;
        }
        for q in [&mut r.camber, &mut r.windup, &mut r.yaw] {
            q.hysteresis_force *= a;
        }
        r
    }

    /// The residual stiffness c_rz that makes the series total equal `total` (N/m, e.g. a tyre file's vertical
    /// stiffness): 1/c_rz = 1/total − 1/c_bz. Error when the carcass is not stiffer than the total.
    pub fn residual_for_total(&self, total: f64) -> Result<f64, CarcassTooSoft> {
        let carcass = self.vertical_stiffness();
        if total.is_nan() || total <= 0.0 || total >= carcass {
            return Err(CarcassTooSoft { total, carcass });
        }
        Ok(1.0 / (1.0 / total - 1.0 / carcass))
    }
}

/// A tyre whose total vertical stiffness the carcass cannot make in series with a residual spring.
#[derive(Debug, Clone, Copy, PartialEq, thiserror::Error)]
#[error(
    "the tyre's total vertical stiffness {total} N/m must be positive and below the carcass's c_bz = {carcass:.0} N/m (ring.vertical.frequency and ring.mass)"
)]
pub struct CarcassTooSoft {
    pub total: f64,
    pub carcass: f64,
}

/// Derived data of one direction.
#[derive(Debug, Clone, Copy, PartialEq)]
struct Axis {
    inertia: f64,
    c_pos: f64,
    c_neg: f64,
    cubic: f64,
    damping: f64,
    fh: f64,
    delta: f64,
}

impl Axis {
    fn translation(p: &TranslationParams, m: f64) -> Self {
        Self::build(m, p.frequency, p.damping_ratio, p.negative_ratio, p.cubic, p.hysteresis_force, p.hysteresis_deflection)
    }
    fn rotation(p: &RotationParams, i: f64) -> Self {
        Self::build(i, p.frequency, p.damping_ratio, p.negative_ratio, p.cubic, p.hysteresis_force, p.hysteresis_deflection)
    }
    fn build(inertia: f64, f: f64, zeta: f64, ratio: f64, cubic: f64, fh: f64, delta: f64) -> Self {
        let w = 2.0 * std::f64::consts::PI * f;
        let c = w * w * inertia;
        Self { inertia, c_pos: c, c_neg: ratio * c, cubic, damping: 2.0 * zeta * w * inertia, fh, delta }
    }

    fn elastic(&self, d: f64) -> f64 {
        let c = if d >= 0.0 { self.c_pos } else { self.c_neg };
        c * d + self.cubic * d * d * d
    }

    fn elastic_tangent(&self, d: f64) -> f64 {
        let c = if d >= 0.0 { self.c_pos } else { self.c_neg };
        c + 3.0 * self.cubic * d * d
    }

    /// Deflection whose elastic force is f (the backbone is strictly increasing).
    fn elastic_inverse(&self, f: f64) -> f64 {
        let c = if f >= 0.0 { self.c_pos } else { self.c_neg };
        // Newton from the linear guess, which lies beyond the root for c3 ≥ 0 (convex branch): monotone.
        let mut d = f / c;
        for _ in 0..60 {
            let r = self.elastic(d) - f;
            let step = r / self.elastic_tangent(d);
            d -= step;
            if step.abs() <= 1e-15 * (1.0 + d.abs()) {
                break;
            }
        }
        d
    }
}

/// Dahl hysteresis (α = 1) in closed form: normalised state w ∈ [−1, 1] after a monotone deflection increment
/// `dx` with characteristic deflection `delta`: w = s + (w₀ − s)·exp(−|dx|/δ), s = sgn dx. Exact for a monotone
/// path, unconditionally stable, rate-independent.
pub fn dahl(w0: f64, dx: f64, delta: f64) -> f64 {
    if dx == 0.0 {
        return w0;
    }
    let s = dx.signum();
    s + (w0 - s) * (-dx.abs() / delta).exp()
}

/// Memory of the six hysteresis elements (discrete, updated once per step).
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct RingHysteresis {
    /// Normalised Dahl states w ∈ [−1, 1] (F_h = Fh·w) at the start of the step.
    pub w: [f64; 6],
    /// Ring deflections at the start of the step (m, rad): the origin of the in-step increment.
    pub reference: [f64; 6],
}

impl RingHysteresis {
    pub const LEN: usize = 12;

    /// A virgin memory (no hysteresis force) at deflection d.
    pub fn at_rest(d: &[f64; 6]) -> Self {
        Self { w: [0.0; 6], reference: *d }
    }

    pub fn to_array(&self) -> [f64; 12] {
        let mut a = [0.0; 12];
        a[..6].copy_from_slice(&self.w);
        a[6..].copy_from_slice(&self.reference);
        a
    }

    pub fn from_slice(s: &[f64]) -> Option<Self> {
        (s.len() == Self::LEN).then(|| {
            let mut h = Self::default();
            h.w.copy_from_slice(&s[..6]);
            h.reference.copy_from_slice(&s[6..]);
            h
        })
    }
}

/// Motion of the rim (the wheel carrier plus spin), carrier axes.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct RimMotion {
    /// Specific force of the rim centre, a − g (m/s²): (0, 0, +9.81) for a level rim at rest.
    pub specific_force: [f64; 3],
    /// Angular acceleration of the rim (rad/s²): carrier angular acceleration, plus the spin acceleration in y.
    /// (0, spin acceleration, 0) is a good approximation in a vehicle.
    pub angular_accel: [f64; 3],
    /// Rim spin relative to the carrier (rad/s, + rolling forward): the gyroscopic coupling of camber and yaw.
    pub spin: f64,
}

/// The carcass wrench, the ring on the rim (carrier axes), split by mechanism (for outputs and rigs).
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct CarcassWrench {
    pub elastic: Wrench,
    pub hysteretic: Wrench,
    pub viscous: Wrench,
    /// elastic + hysteretic + viscous: F_b.
    pub total: Wrench,
}

/// Where the contact model must evaluate the tyre: the ring relative to the rim, already scaled by the
/// amplitude (zero at amplitude 0), carrier axes.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct RingPose {
    /// Translation of the evaluation centre from the rim centre (m).
    pub offset: [f64; 3],
    /// Small rotation (camber, wind-up, yaw) (rad).
    pub rotation: [f64; 3],
    /// Velocity relative to the rim (m/s).
    pub velocity: [f64; 3],
    /// Angular velocity relative to the rim (rad/s); `rate[1]` adds to the spin.
    pub rate: [f64; 3],
}

/// The ring's inertia that moves with the ring instead of the rim (to remove from the rim side).
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct InertiaShare {
    pub mass: f64,
    /// About carrier x, y (spin), z (kg·m²).
    pub inertia: [f64; 3],
}

/// One-shot results for a rig with prescribed rim motion ([`Ring::evaluate`]).
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct RingEval {
    pub dx: [f64; 12],
    pub carcass: CarcassWrench,
    pub rim_wrench: Wrench,
}

/// The rigid-ring carcass of one wheel, built from [`RingParams`] and an amplitude.
#[derive(Debug, Clone, PartialEq)]
pub struct Ring {
    pub params: RingParams,
    amplitude: f64,
    axes: [Axis; 6],
    /// Blended residual stiffness c_r(a) (N/m).
    residual: f64,
}

fn cross(a: &[f64; 3], b: &[f64; 3]) -> [f64; 3] {
    [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]
}

impl Ring {
    /// Builds the ring; `amplitude` ∈ [0, 1] blends the carcass in (0 = rigid tyre, see the module docs).
    /// The error's keys are relative to the carcass effect (`amplitude`, `ring.<direction>...`).
    pub fn new(p: &RingParams, amplitude: f64) -> Result<Self, RelationError> {
        if !(0.0..=1.0).contains(&amplitude) {
            return Err(RelationError::NotAllowed { key: "amplitude".into(), value: amplitude, allowed: "within [0, 1] (the ring's blend)" });
        }
        params::Params::check(p).map_err(|e| e.within("ring"))?;
        let axes = [
            Axis::translation(&p.longitudinal, p.mass),
            Axis::translation(&p.lateral, p.mass),
            Axis::translation(&p.vertical, p.mass),
            Axis::rotation(&p.camber, p.inertia_xz),
            Axis::rotation(&p.windup, p.inertia_y),
            Axis::rotation(&p.yaw, p.inertia_xz),
        ];
        let residual = 1.0 / (1.0 / p.residual_stiffness + (1.0 - amplitude) / axes[2].c_pos);
        Ok(Self { params: p.clone(), amplitude, axes, residual })
    }

    pub fn amplitude(&self) -> f64 {
        self.amplitude
    }

    /// The ring of the mirror-image tyre (reflection y → −y, for the right wheels): lateral deflection and the
    /// rotations about x (camber) and z (yaw) change sign, so their asymmetric branches swap; x, z and wind-up,
    /// and the odd cubic and hysteresis terms, are unchanged.
    pub fn mirrored(&self) -> Ring {
        let mut m = self.clone();
        for k in [1, 3, 5] {
            let a = &mut m.axes[k];
            (a.c_pos, a.c_neg) = (a.c_neg, a.c_pos);
        }
        m
    }

    /// True at amplitude 0: the rigid tyre (everything passes straight through).
    pub fn is_rigid(&self) -> bool {
        self.amplitude == 0.0
    }

    /// Linear stiffnesses c_i (N/m, N·m/rad) of the positive branch, from the modal data.
    pub fn stiffness(&self) -> [f64; 6] {
        self.axes.map(|a| a.c_pos)
    }

    /// Stiffnesses of the negative branch r_i c_i.
    pub fn negative_stiffness(&self) -> [f64; 6] {
        self.axes.map(|a| a.c_neg)
    }

    /// Viscous damping k_i (N·s/m, N·m·s/rad).
    pub fn damping(&self) -> [f64; 6] {
        self.axes.map(|a| a.damping)
    }

    /// Mass and inertias per direction (kg, kg·m²).
    pub fn inertia(&self) -> [f64; 6] {
        self.axes.map(|a| a.inertia)
    }

    /// The blended residual vertical stiffness c_r(a) = 1/(1/c_rz + (1 − a)/c_bz) (N/m).
    pub fn residual_stiffness(&self) -> f64 {
        self.residual
    }

    /// Static series vertical stiffness of carcass and residual (independent of the amplitude) (N/m).
    pub fn total_vertical_stiffness(&self) -> f64 {
        1.0 / (1.0 / self.params.residual_stiffness + 1.0 / self.axes[2].c_pos)
    }

    /// Highest angular frequency (rad/s) of the linearised ring for deflections up to `d_max` (m, rad):
    /// stiffer branch, cubic term at d_max, hysteresis tangent 2Fh/δh, and the residual in z.
    pub fn max_angular_frequency(&self, d_max: [f64; 6]) -> f64 {
        let mut w: f64 = 0.0;
        for (i, a) in self.axes.iter().enumerate() {
            let mut k = a.c_pos.max(a.c_neg) + 3.0 * a.cubic * d_max[i] * d_max[i] + 2.0 * a.fh / a.delta;
            if i == 2 {
                k += self.amplitude * self.residual;
            }
            w = w.max((k / a.inertia).sqrt());
        }
        w
    }

    /// Largest step for an explicit method whose imaginary-axis stability bound is `bound` (ω h): the ring's
    /// highest mode, for deflections up to 10 mm / 20 mrad, is kept at ω h ≤ 0.53·bound (1.5 for RK4, 0.92 for
    /// RK3), where the phase error is small too. None when the method cannot integrate undamped oscillations.
    pub fn max_step(&self, bound: f64) -> Option<f64> {
        let w = self.max_angular_frequency([0.01, 0.01, 0.01, 0.02, 0.02, 0.02]);
        (bound > 0.0).then(|| 0.53 * bound / w)
    }

    /// The inertia moving with the ring, a·(m_b, I_bx, I_by, I_bz): remove it from the rim side.
    pub fn inertia_share(&self) -> InertiaShare {
        let a = self.amplitude;
        InertiaShare { mass: a * self.params.mass, inertia: [a * self.params.inertia_xz, a * self.params.inertia_y, a * self.params.inertia_xz] }
    }

    /// Where the contact model evaluates the tyre (scaled by the amplitude; zero at amplitude 0).
    pub fn contact_pose(&self, x: &[f64; 12]) -> RingPose {
        let a = self.amplitude;
        let s = |k: usize| [a * x[k], a * x[k + 1], a * x[k + 2]];
        RingPose { offset: s(0), rotation: s(3), velocity: s(6), rate: s(9) }
    }

    /// Spin axis of the ring in carrier axes (first order in the rotation): (−a θ_z, 1, a θ_x), normalised.
    pub fn spin_axis(&self, x: &[f64; 12]) -> [f64; 3] {
        let (ex, ez) = (-self.amplitude * x[5], self.amplitude * x[3]);
        let n = (ex * ex + 1.0 + ez * ez).sqrt();
        [ex / n, 1.0 / n, ez / n]
    }

    /// Residual vertical contact force (N, ≥ 0) at the tyre deflection ρ (m) and rate ρ̇ (m/s, + compressing)
    /// evaluated at the ring: c_r(a) ρ + k_rz ρ̇ for ρ > 0, else 0. Use it for a > 0 (at a = 0 use the tyre file).
    pub fn contact_normal_force(&self, rho: f64, rho_rate: f64) -> f64 {
        if rho.is_nan() || rho <= 0.0 {
            return 0.0;
        }
        (self.residual * rho + self.params.residual_damping * rho_rate).max(0.0)
    }

    /// Carcass wrench F_b (the ring on the rim) from the state and the step's hysteresis memory.
    pub fn carcass(&self, x: &[f64; 12], hyst: &RingHysteresis) -> CarcassWrench {
        let mut c = CarcassWrench::default();
        for (i, a) in self.axes.iter().enumerate() {
            let d = x[i];
            c.elastic[i] = a.elastic(d);
            c.hysteretic[i] = if a.fh != 0.0 { a.fh * dahl(hyst.w[i], d - hyst.reference[i], a.delta) } else { 0.0 };
            c.viscous[i] = a.damping * x[6 + i];
            c.total[i] = c.elastic[i] + c.hysteretic[i] + c.viscous[i];
        }
        c
    }

    /// The wrench the wheel centre (rim) carries, about the rim centre, carrier axes, from the contact wrench
    /// (about the contact evaluation centre rim + a·d): (1 − a)·(F_c, M_c + a d × F_c) + a·F_b. At a = 0 it
    /// returns `contact` itself.
    pub fn rim_wrench(&self, x: &[f64; 12], carcass: &CarcassWrench, contact: &Wrench) -> Wrench {
        let a = self.amplitude;
        if a == 0.0 {
            return *contact;
        }
        let b = 1.0 - a;
        let f = [contact[0], contact[1], contact[2]];
        let m = cross(&[a * x[0], a * x[1], a * x[2]], &f);
        let mut w = [0.0; 6];
        for i in 0..3 {
            w[i] = b * f[i] + a * carcass.total[i];
            w[3 + i] = b * (contact[3 + i] + m[i]) + a * carcass.total[3 + i];
        }
        w
    }

    /// Ring state derivatives from the carcass wrench, the contact wrench (about the contact evaluation centre,
    /// carrier axes) and the rim motion. Zero at amplitude 0.
    pub fn derivatives(&self, x: &[f64; 12], carcass: &CarcassWrench, contact: &Wrench, rim: &RimMotion) -> [f64; 12] {
        let mut dx = [0.0; 12];
        if self.amplitude == 0.0 {
            return dx;
        }
        let b = 1.0 - self.amplitude;
        let f = [contact[0], contact[1], contact[2]];
        // Contact moment about the ring centre: M_e + (e − ring) × F, e − ring = −(1 − a) d.
        let m_shift = cross(&[-b * x[0], -b * x[1], -b * x[2]], &f);
        let fb = &carcass.total;
        for i in 0..3 {
            dx[i] = x[6 + i];
            dx[3 + i] = x[9 + i];
            dx[6 + i] = (f[i] - fb[i]) / self.axes[i].inertia - rim.specific_force[i];
        }
        let g = self.params.inertia_y * (rim.spin + x[10]);
        let mc = [contact[3] + m_shift[0], contact[4] + m_shift[1], contact[5] + m_shift[2]];
        dx[9] = (mc[0] - fb[3] + g * x[11]) / self.axes[3].inertia - rim.angular_accel[0];
        dx[10] = (mc[1] - fb[4]) / self.axes[4].inertia - rim.angular_accel[1];
        dx[11] = (mc[2] - fb[5] - g * x[9]) / self.axes[5].inertia - rim.angular_accel[2];
        dx
    }

    /// Everything at once for a rig whose rim motion is prescribed (in a vehicle the rim motion follows from
    /// `rim_wrench`: call `carcass`, `rim_wrench`, solve, then `derivatives`).
    pub fn evaluate(&self, x: &[f64; 12], hyst: &RingHysteresis, contact: &Wrench, rim: &RimMotion) -> RingEval {
        let carcass = self.carcass(x, hyst);
        RingEval { dx: self.derivatives(x, &carcass, contact, rim), carcass, rim_wrench: self.rim_wrench(x, &carcass, contact) }
    }

    /// The hysteresis memory after a step that ended in state `x_end` (closed-form Dahl update).
    pub fn update_hysteresis(&self, x_end: &[f64; 12], hyst: &mut RingHysteresis) {
        if self.amplitude == 0.0 {
            return;
        }
        for (i, a) in self.axes.iter().enumerate() {
            if a.fh != 0.0 {
                hyst.w[i] = dahl(hyst.w[i], x_end[i] - hyst.reference[i], a.delta);
            }
            hyst.reference[i] = x_end[i];
        }
    }

    /// Static equilibrium of the ring under a constant contact wrench (about the evaluation centre) and rim
    /// motion, on the elastic backbone with a virgin hysteresis memory. Zero state at amplitude 0.
    pub fn static_state(&self, contact: &Wrench, rim: &RimMotion) -> ([f64; 12], RingHysteresis) {
        let mut x = [0.0; 12];
        if self.amplitude == 0.0 {
            return (x, RingHysteresis::default());
        }
        let b = 1.0 - self.amplitude;
        let f = [contact[0], contact[1], contact[2]];
        for i in 0..3 {
            x[i] = self.axes[i].elastic_inverse(f[i] - self.axes[i].inertia * rim.specific_force[i]);
        }
        let m_shift = cross(&[-b * x[0], -b * x[1], -b * x[2]], &f);
        for i in 0..3 {
            let a = &self.axes[3 + i];
            x[3 + i] = a.elastic_inverse(contact[3 + i] + m_shift[i] - a.inertia * rim.angular_accel[i]);
        }
        let d = [x[0], x[1], x[2], x[3], x[4], x[5]];
        (x, RingHysteresis::at_rest(&d))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn rel(a: f64, b: f64) -> f64 {
        ((a - b) / b).abs()
    }

    #[test]
    fn ring_stiffness_from_tno_modal_data_matches_physics_md() {
        let r = Ring::new(&RingParams::default(), 1.0).unwrap();
        let c = r.stiffness();
        let k = r.damping();
        // docs/physics.md §2.4: c_bx = c_bz 1.785e6 (k 362), c_by 5.23e5 (20), c_bθ 8.85e4 (21), c_bγ,ψ 3.97e4 (24).
        for (got, want) in [(c[0], 1.785e6), (c[2], 1.785e6), (c[1], 5.23e5), (c[4], 8.85e4), (c[3], 3.97e4), (c[5], 3.97e4)] {
            assert!(rel(got, want) < 0.002, "{got} vs {want}");
        }
        for (got, want) in [(k[0], 362.0), (k[1], 20.0), (k[4], 21.0), (k[3], 24.0)] {
            assert!(rel(got, want) < 0.04, "{got} vs {want}");
        }
        // Series rule: default c_rz gives the default tyre's 230 N/mm; TNO's own c_rz 2.38e5 gives 2.097e5.
        assert!(rel(r.total_vertical_stiffness(), 2.3e5) < 1e-3);
        let tno = RingParams { residual_stiffness: 2.38e5, ..RingParams::default() };
        assert!(rel(Ring::new(&tno, 1.0).unwrap().total_vertical_stiffness(), 2.097e5) < 2e-3);
        let crz = RingParams::default().residual_for_total(2.3e5).unwrap();
        assert!(rel(crz, 2.64e5) < 1e-3, "{crz}");
        assert!(RingParams::default().residual_for_total(2.0e6).is_err());
        // Highest mode at 1 ms: ω h ≈ 0.5.
        let wh = r.max_angular_frequency([0.0; 6]) * 1e-3;
        assert!(wh > 0.45 && wh < 0.6, "{wh}");
        let rk4 = crate::sim::integrator::Method::Classical4.imaginary_axis_bound();
        assert!(r.max_step(rk4).unwrap() > 1e-3);
    }

    #[test]
    fn residual_blend_keeps_the_static_series_stiffness() {
        let p = RingParams::default();
        let cb = Ring::new(&p, 1.0).unwrap().stiffness()[2];
        for a in [0.0, 0.3, 1.0] {
            let r = Ring::new(&p, a).unwrap();
            // Deflection at the rim = residual deflection + a·(carcass deflection).
            let total = 1.0 / (1.0 / r.residual_stiffness() + a / cb);
            assert!(rel(total, r.total_vertical_stiffness()) < 1e-12, "a = {a}");
        }
        assert!(Ring::new(&p, 1.5).is_err());
    }

    #[test]
    fn the_mirrored_ring_answers_a_mirrored_deflection_with_the_mirrored_force() {
        let mut p = RingParams::default();
        p.lateral.negative_ratio = 2.0;
        p.yaw.negative_ratio = 0.5;
        let left = Ring::new(&p, 1.0).unwrap();
        let right = left.mirrored();
        for (k, d) in [(1, 1e-3), (1, -1e-3), (5, 2e-3), (2, 1e-3)] {
            let mirror = if k == 2 { 1.0 } else { -1.0 };
            assert_eq!(right.axes[k].elastic(mirror * d), mirror * left.axes[k].elastic(d), "axis {k}, d {d}");
        }
        assert_eq!(right.mirrored().axes[1].c_neg, left.axes[1].c_neg);
    }

    #[test]
    fn static_deflection_asymmetry_is_the_stiffness_ratio() {
        let mut p = RingParams::default();
        p.vertical.negative_ratio = 0.6;
        p.windup.negative_ratio = 1.8;
        let r = Ring::new(&p, 1.0).unwrap();
        let rim = RimMotion::default();
        let up = r.static_state(&[0.0, 0.0, 3000.0, 0.0, 200.0, 0.0], &rim).0;
        let dn = r.static_state(&[0.0, 0.0, -3000.0, 0.0, -200.0, 0.0], &rim).0;
        assert!(rel(-dn[2] / up[2], 1.0 / 0.6) < 1e-12, "{} {}", up[2], dn[2]);
        assert!(rel(-dn[4] / up[4], 1.0 / 1.8) < 1e-12);
        // With the cubic term the backbone is inverted exactly.
        p.vertical.cubic = 5e10;
        let r = Ring::new(&p, 1.0).unwrap();
        let d = r.static_state(&[0.0, 0.0, 5000.0, 0.0, 0.0, 0.0], &rim).0[2];
        let c = r.stiffness()[2];
        assert!(rel(c * d + 5e10 * d * d * d, 5000.0) < 1e-12);
        assert!(d < 5000.0 / c);
    }

    #[test]
    fn dahl_closed_form_is_exact_bounded_and_path_only() {
        // One increment equals many small ones (exact solution of dw/dx = (1 − w)/δ on a monotone path).
        let (w0, dx, d) = (-0.3, 2.5e-3, 1e-3);
        let one = dahl(w0, dx, d);
        let mut w = w0;
        for _ in 0..1000 {
            w = dahl(w, dx / 1000.0, d);
        }
        assert!((one - w).abs() < 1e-12);
        assert!((one - (1.0 - 1.3 * (-2.5f64).exp())).abs() < 1e-15);
        // Bounded for any increment.
        for &x in &[1e3, -1e3, 1e-9] {
            assert!(dahl(0.99, x, d).abs() <= 1.0);
        }
        assert_eq!(dahl(0.4, 0.0, d), 0.4);
    }

    #[test]
    fn amplitude_zero_passes_everything_straight_through() {
        let r = Ring::new(&RingParams::default(), 0.0).unwrap();
        let x: [f64; 12] = std::array::from_fn(|i| 1e-3 * (i as f64 + 1.0));
        let mut h = RingHysteresis { w: [0.5; 6], reference: [1e-4; 6] };
        let contact = [123.4, -567.8, 4321.0, 12.3, -45.6, 7.8];
        let rim = RimMotion { specific_force: [1.0, 2.0, 9.81], angular_accel: [0.1, 50.0, 0.2], spin: 80.0 };
        let ev = r.evaluate(&x, &h, &contact, &rim);
        assert_eq!(ev.rim_wrench, contact);
        assert_eq!(ev.dx, [0.0; 12]);
        assert_eq!(r.contact_pose(&x), RingPose::default());
        assert_eq!(r.spin_axis(&x), [0.0, 1.0, 0.0]);
        assert_eq!(r.inertia_share(), InertiaShare::default());
        let before = h;
        r.update_hysteresis(&x, &mut h);
        assert_eq!(h, before);
        assert_eq!(r.static_state(&contact, &rim).0, [0.0; 12]);
        // The residual at a = 0 is the series total.
        assert!(rel(r.residual_stiffness(), r.total_vertical_stiffness()) < 1e-12);
    }

    #[test]
    fn rim_wrench_and_ring_load_balance_momentum() {
        // At any amplitude: rim share + ring share of the contact force = contact force (linear momentum).
        let p = RingParams::default();
        let x: [f64; 12] = std::array::from_fn(|i| if i < 6 { 1e-3 } else { 0.0 });
        let contact = [-2000.0, 800.0, 4000.0, 10.0, 30.0, -20.0];
        let h = RingHysteresis::at_rest(&[1e-3; 6]);
        for a in [0.25, 1.0] {
            let r = Ring::new(&p, a).unwrap();
            let ev = r.evaluate(&x, &h, &contact, &RimMotion::default());
            for (i, fc) in contact.iter().take(3).enumerate() {
                let ring_force = r.inertia()[i] * ev.dx[6 + i]; // = F_c − F_b on the fixed rim
                let sum = ev.rim_wrench[i] + a * ring_force;
                assert!((sum - fc).abs() < 1e-9 * fc.abs(), "a = {a}, i = {i}");
            }
        }
    }
}
