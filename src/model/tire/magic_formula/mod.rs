//! Steady-state Magic Formula tyre: contact-patch forces and moments from slip, docs/physics.md §2.1
//! (Pacejka, *Tire and Vehicle Dynamics*, 3rd ed. 2012, ch. 4 "4.E" equations = MF-Tyre 6.1) with
//! the MF 5.2 / PAC2002 deltas, relaxation lengths of §2.3, vertical force and radii of §2.1.
//!
//! Axes and inputs (ISO 8855 / TYDEX-W contact frame C: x forward in the wheel plane, y left, z up):
//! `kappa = -Vsx/|Vx|` (-), `alpha = atan(Vsy/|Vx|)` (rad; with PKY1 < 0, alpha > 0 gives Fy < 0),
//! `gamma` = inclination angle (rad, positive = rotation about +x, i.e. wheel top towards -y),
//! `fz` = normal load (N, >= 0), `vx` = forward speed of the wheel centre (m/s). Outputs in N and
//! N m at the contact point, same axes. Reverse driving needs no flip: the slip definitions above
//! already make the forces oppose the slip velocity; My, the pneumatic trail and the residual torque take
//! a smoothed sgn(vx) that is linear-cubic below VXLOW (`s = x(3 - x^2)/2`, `x = vx/VXLOW`), so My = 0
//! at standstill and Mz does not flip sign with the creep of a vehicle held there (below VXLOW the
//! formula is outside its validity anyway; the contact's low-speed slip damping governs). Below VXLOW the
//! shifts SHx, SVx, SHy, SVy and SVyk fade as ½(1 − cos(π|Vx|/VXLOW)) (MF 6.1's low-speed treatment, as in
//! MFeval), so a tyre at standstill gives no force at zero slip.
//!
//! Versions, chosen from the file (`FITTYP` 6/21 or `PROPERTY_FILE_FORMAT` 'PAC2002'/'MF_05' = MF 5.2,
//! `FITTYP` 61/62 = MF 6.1; neither = MF 5.2 with a note):
//! - MF 5.2: slip angle used as is (`alpha`), camber scaled per channel `gamma_x = gamma*LGAX`,
//!   `gamma_y = gamma*LGAY`, `gamma_z = gamma*LGAZ`; `SHy = (PHY1 + PHY2 dfz)LHY + PHY3 gamma_y`;
//!   `Dt` with `QDZ3 gamma_z` (signed); equivalent slips `atan(sqrt(tan^2 a + (Kx/Ky)^2 k^2)) sgn a`;
//!   `Mz = -t (Fy - SVyk) + Mzr + s Fx`; `My = -R0 Fz LMY (QSY1 + QSY2 Fx/Fz0 + QSY3|Vx/V0| + QSY4 (Vx/V0)^4)`;
//!   relaxation lengths from PTX1..3, PTY1..2.
//! - MF 6.1: `alpha* = tan(alpha)`, `gamma* = sin(gamma)`; camber stiffness PKY6/PKY7 in SHy (4.E27);
//!   `Dt` with `QDZ3 |gamma*|` (4.E43); equivalent slips `sqrt(a^2 + (Kx/Ky)^2 k^2) sgn a` (4.E77);
//!   `Mz' = -t Gyk Fy0(gamma = 0)` and `Mz0' = -t0 Fy0(gamma = 0)` (as MFeval, which matches TNO);
//!   `My = -R0 Fz0 LMY (... + (QSY5 + QSY6 Fz/Fz0) gamma^2)(Fz/Fz0)^QSY7 (p/p0)^QSY8` (MFeval / paper
//!   A48: the book's 4.E70 has Fz in place of Fz0); inflation pressure terms with
//!   `dpi = (p - p0)/p0` (p = INFLPRES or IP, p0 = NOMPRES or IP_NOM; dpi = 0 if either is absent);
//!   relaxation lengths `|Kxk|/Cx`, `|Kya|/Cy` with the `[STRUCTURAL]` stiffnesses and PCFX/PCFY.
//! - Both: Chrono's deviations are *not* copied: Kya is scaled by LKY (not LMUY), mu_y uses
//!   `(1 - PDY3 gamma^2)`, sigma_kappa uses `exp(-PTX3 dfz)`. Pressure terms (PPX*, PPY*, PPZ1/QPZ1,
//!   PPZ2/QPZ2, PPMX1/QPX1, PFZ1/QPFZ1) and the MF 6.1 generalisations (PKY4 default 2, PKY5, PEY5,
//!   RBX3, RBY4, QDZ10/11, QSX4..14) are honoured in both versions when a file has them.
//! - Mx (both): TNO manual form `R0 Fz LMX [QSX1 LVMX - QSX2 gamma (1 + PPMX1 dpi) + QSX3 Fy/Fz0
//!   + QSX4 cos(QSX5 atan((QSX6 Fz/Fz0)^2)) sin(QSX7 gamma + QSX8 atan(QSX9 Fy/Fz0))
//!   + QSX10 atan(QSX11 Fz/Fz0) gamma] + R0 LMX (Fy (QSX13 + QSX14|gamma|) - Fz QSX12 gamma|gamma|)`,
//!   which reduces to the MF 5.2 `R0 Fz (QSX1 LVMX - QSX2 gamma + QSX3 Fy/Fz0) LMX`.
//!
//! Defaults: a missing coefficient is 0, a missing scaling factor is 1, except the structural
//! constants PKY4 = 2 (the "2" of the MF 5.2 Kya formula), Q_RE0 = 1, QSY7 = 1 (MF 6.1, My ~ Fz),
//! LONGVL = 16.7 m/s, VXLOW = 1 m/s. FNOMIN and UNLOADED_RADIUS are required.
//!
//! Limits (wheelload choices, each reported by [`MagicFormula::from_tir`] as a note):
//! - Above FZMAX (`[VERTICAL_FORCE_RANGE]`) the coefficients are frozen at FZMAX and all forces and
//!   moments are scaled by Fz/FZMAX (MF load polynomials extrapolate badly: mu can reach 0).
//! - No turn slip (all zeta = 1), no gyroscopic couple (QTZ1, MBELT), no low-speed damping (PTX4,
//!   PTY3), no speed-dependent friction (LMUV), no MF-Swift / MF 6.2 structure, contact patch or
//!   enveloping, no rim bottoming; other slip/camber validity ranges are not enforced.
//! - `forces` is steady state: relaxation (transient slip) is built on top by the contact model
//!   using [`MagicFormula::relaxation_lengths`].
//! - Guards: B = K/(C D + eps sgn(C D)), Ky' = Ky + eps sgn(Ky) with eps = 1e-6 (N), PKY2 + 1e-12;
//!   Fz <= 0 gives zero.
//!
//! Cost: everything that does not depend on the slip state is precomputed when the model is built (`build`,
//! which `from_tir`, `mirrored` and the `with_*` variants call); `forces` allocates nothing and evaluates each
//! transcendental once (measured time per call in `tests/tire_files.rs`, `timing_forces`).
//!
//! Files:
//! - `coefficients`: the model's data: the coefficients as read (named after the file's keys), the
//!   load-independent products precomputed from them, [`Side`], [`MfVersion`], and the accessors of
//!   what was read;
//! - `tir_sections`: reading a `.tir` file into the coefficients ([`MagicFormula::from_tir`]), one routine per
//!   section, with the notes on the fallbacks taken; `unused_keys`: the notes on what the file has and the
//!   model does not use;
//! - `forces`: the pure-slip and combined-slip force and moment equations ([`MagicFormula::forces`]);
//! - `characteristics`: slip and cornering stiffness, curve shifts, relaxation lengths, peak friction;
//! - `vertical`: vertical force from the deflection, static deflection, effective rolling radius;
//! - `variants`: the same tyre with another vertical stiffness or pressure, or mirrored to the other side.

mod characteristics;
mod coefficients;
mod forces;
mod tir_sections;
mod unused_keys;
mod variants;
mod vertical;

#[cfg(test)]
mod tests;

pub use coefficients::{MagicFormula, MfVersion, Side};
pub use forces::{ContactForces, SlipState};
