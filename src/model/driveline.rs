//! Driveline and brakes: drive torque split by an open differential, brake torque by a fixed distribution
//! (docs/physics.md §6: I_w Ω̇ = T_drive − T_brake − F_x R_l + M_y).
//!
//! An open differential gives equal torque to both wheels of a driven axle.
//!
//! The brake is dry friction with stick, in the spirit of Karnopp's model: it applies the torque that would bring
//! the wheel to rest within the hold time τ, T_hold = −(T_ext + I_w Ω/τ), limited to the commanded magnitude,
//! T = clamp(T_hold, −T_b, T_b), with T_ext the other torques on the wheel (drive, tyre). While the wheel slips
//! this is −T_b·sign(Ω) exactly; it differs only in the last τ before the wheel locks, where Ω decays
//! exponentially instead of linearly, and a locked wheel holds (no creep) as long as |T_ext| ≤ T_b. Unlike a
//! smooth sign, tanh(Ω/Ω_ε), whose slope T_b/(Ω_ε I_w) reaches ~2000 1/s, the stiffest rate is 1/τ, so the
//! brake does not limit the integration step.
//! Limits: no engine, gearbox or clutch (the driver commands the torque at the wheels); no ABS; no limited-slip
//! differential; no brake dynamics (the torque follows the command at once).

use crate::params;

params! {
    /// Drive-torque split and brake distribution.
    pub struct DrivelineParams {
        front_drive_share: f64 = 1.0 => real("-", 0.0, 1.0, "share of the drive torque on the front axle (1 = front-wheel drive, 0 = rear, between = AWD)"),
        front_brake_share: f64 = 0.70 => real("-", 0.0, 1.0, "share of the brake torque on the front axle"),
        max_drive_torque: f64 = 3500.0 => real("Nm", 0.0, 1e5, "largest total drive torque at the wheels"),
        max_brake_torque: f64 = 10000.0 => real("Nm", 0.0, 1e5, "largest total brake torque at the wheels"),
        brake_hold_time: f64 = 0.01 => real("s", 1e-3, 1.0, "time constant τ with which a braked wheel is brought to rest once the brake can hold it (stick; rate 1/τ)"),
    }
}

impl DrivelineParams {
    /// Drive and brake torque magnitudes on one wheel of an axle, from the totals.
    pub fn wheel_torques(&self, front: bool, drive_total: f64, brake_total: f64) -> (f64, f64) {
        let d = drive_total.clamp(-self.max_drive_torque, self.max_drive_torque);
        let b = brake_total.clamp(0.0, self.max_brake_torque);
        let (ds, bs) = if front { (self.front_drive_share, self.front_brake_share) } else { (1.0 - self.front_drive_share, 1.0 - self.front_brake_share) };
        (0.5 * d * ds, 0.5 * b * bs)
    }

    /// Signed brake torque on a wheel of spin inertia `inertia` spinning at Ω, with `other_torque` the sum of the
    /// other torques on it (Nm): the holding torque limited to ±`magnitude` (see the module notes).
    pub fn brake_torque(&self, magnitude: f64, omega: f64, other_torque: f64, inertia: f64) -> f64 {
        let hold = -(other_torque + inertia * omega / self.brake_hold_time);
        hold.clamp(-magnitude, magnitude)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn brake_slips_with_full_torque_and_holds_a_wheel_it_can_hold() {
        let d = DrivelineParams::default();
        let (tb, inertia) = (1000.0, 1.2);
        // Spinning wheel, moderate tyre torque: Coulomb friction −T_b·sign(Ω) in both directions.
        assert_eq!(d.brake_torque(tb, 30.0, 400.0, inertia), -tb);
        assert_eq!(d.brake_torque(tb, -30.0, -400.0, inertia), tb);
        // Wheel at rest with 600 Nm of drive: held, the brake cancels it (no creep).
        assert!((d.brake_torque(tb, 0.0, 600.0, inertia) + 600.0).abs() < 1e-12);
        // Nearly at rest: Ω decays with the hold time, I Ω̇ = T + T_ext = −I Ω/τ.
        let (omega, ext) = (0.5, 200.0);
        let accel = (d.brake_torque(tb, omega, ext, inertia) + ext) / inertia;
        assert!((accel + omega / d.brake_hold_time).abs() < 1e-9, "{accel}");
        // More drive than the brake holds: breaks away with (T_ext − T_b)/I.
        let accel = (d.brake_torque(tb, 0.0, 1500.0, inertia) + 1500.0) / inertia;
        assert!((accel - 500.0 / inertia).abs() < 1e-9);
        // No brake command: no torque, whatever the wheel does.
        assert_eq!(d.brake_torque(0.0, 0.01, 100.0, inertia), 0.0);
    }
}
