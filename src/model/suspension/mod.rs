//! Corner suspension: the unsprung mass with one degree of freedom (wheel travel z relative to the body, jounce +)
//! guided by K&C characteristics, the spring, damper and anti-roll bar acting on that travel, and the
//! force transfer to the body (docs/physics.md §3.1, §4.3; thesis ch. 2 "two-force rod").
//!
//! Force transfer: the guiding mechanism is represented by its K&C curves. By virtual work the tyre wrench at
//! the wheel centre (F, M) acts on travel with Q_z = F·∂r_wc/∂z + M·∂θ/∂z − F_susp: the lateral force enters
//! through the half-track slope (jacking; front-view rod angle tan θ = ∂y_cp/∂z, roll-centre height
//! h_RC = (t/2)·∂y_cp/∂z), the longitudinal force through the recession and spin slopes (anti-dive, anti-lift
//! at the contact patch for outboard brakes; anti-squat at the wheel centre for inboard drive). Everything
//! else goes straight into the body. This is exact for small motions about the current travel, and the
//! slopes are re-evaluated at every travel, so the transfer varies with travel as the curves do.
//! The `force_transfer` effect (on by default) scales all but the vertical part, Q_z = F_z ∂z_cp/∂z +
//! a·(F_x ∂x_cp/∂z + F_y ∂y_cp/∂z + M_cp·∂θ/∂z) − F_susp (M_cp the tyre's own moments at the patch, and the
//! spinning parts' reaction): a = 1 is the virtual-work transfer above; a = 0 has the links carry the horizontal forces
//! horizontally (roll and pitch centres at the ground: no jacking, anti-dive or anti-squat, all load transfer
//! through the springs). Limit: the wheel still moves along the measured curves, so at a ≠ 1 the tyre's power
//! on the travel is not the power the travel receives; a ≠ 1 is for diagnosis and effect studies, not a design.
//!
//! Parameters are per axle and mirrored left/right.

pub mod damper;
pub mod kinematics;
pub mod spring;

use crate::params;
use crate::params::RelationError;
use damper::DamperParams;
use kinematics::{ComplianceParams, KinematicsParams};
use spring::SpringParams;

params! {
    /// One axle's corners (left and right share these, mirrored).
    pub struct AxleParams {
        track: f64 = 1.55 => real("m", 0.5, 3.0, "track width at the contact patches at design"),
        unsprung_mass: f64 = 38.0 => real("kg", 1.0, 1000.0, "unsprung mass per corner (wheel, tyre, hub, brake, knuckle, share of links)"),
        wheel_mass: f64 = 20.0 => real("kg", 0.0, 500.0, "rim and tyre mass outboard of a hub wheel-force transducer (part of the unsprung mass; its inertia is removed from the wheel-centre loads as a WFT does)"),
        wheel_spin_inertia: f64 = 0.85 => real("kg m2", 0.01, 100.0, "spin inertia of rim and tyre"),
        hub_spin_inertia: f64 = 0.15 => real("kg m2", 0.0, 100.0, "spin inertia of hub, brake disc and drive shaft share"),
        spring: SpringParams = SpringParams::default() => group("coil spring"),
        damper: DamperParams = DamperParams::default() => group("damper"),
        anti_roll_bar_rate: f64 = 13100.0 => real("N/m", 0.0, 1e7, "anti-roll bar rate at the wheel: force on each wheel per unit travel difference left-right (roll stiffness = rate·t², 550 Nm/deg front)"),
        kinematics: KinematicsParams = KinematicsParams::default() => group("kinematic curves against travel"),
        compliance: ComplianceParams = ComplianceParams::default() => group("compliance against tyre forces"),
    }
}

impl AxleParams {
    /// The rear twist-beam axle of the default C-segment car (docs/physics.md §3.1, §4.2).
    pub fn default_rear() -> Self {
        Self {
            track: 1.53,
            unsprung_mass: 32.0,
            wheel_mass: 20.0,
            // Wheel rate 20 N/mm with motion ratio 0.65: spring 47.3 N/mm.
            spring: SpringParams { rate: 47300.0, motion_ratio: 0.65, ..SpringParams::default() },
            damper: DamperParams {
                motion_ratio: 0.85,
                // About 85 % of the front damper forces at the damper (docs/physics.md §3.1), scaled for the motion ratio.
                force: vec![-2300.0, -1150.0, -550.0, 0.0, 240.0, 460.0, 930.0],
                ..DamperParams::default()
            },
            // Twist beam: about 200 Nm/deg roll stiffness from the beam (rate = K_φ / t²).
            anti_roll_bar_rate: 4900.0,
            kinematics: KinematicsParams {
                static_toe: 0.0017,
                toe_gradient: 0.017,
                toe_curvature: 0.0,
                static_camber: -0.0175,
                camber_gradient: -0.05,
                camber_curvature: 0.0,
                half_track_gradient: 0.20,
                half_track_curvature: 0.0,
                recession_gradient: -0.15,
                recession_curvature: 0.0,
                spin_gradient: 0.30,
            },
            compliance: ComplianceParams {
                toe_per_lateral_force: 8.7e-7,
                toe_per_longitudinal_force: 0.0,
                steer_per_aligning_torque: 3.5e-6,
                camber_per_lateral_force: 5.2e-6,
                lateral_per_lateral_force: 6.0e-7,
                longitudinal_per_longitudinal_force: 4.0e-6,
            },
            ..Self::default()
        }
    }

    pub fn spin_inertia(&self) -> f64 {
        self.wheel_spin_inertia + self.hub_spin_inertia
    }

    pub fn check(&self) -> Result<(), RelationError> {
        if self.wheel_mass > self.unsprung_mass {
            return Err(RelationError::Order {
                key: "wheel_mass".into(),
                value: self.wheel_mass,
                must_be: "at most",
                limit_key: "unsprung_mass".into(),
                limit: self.unsprung_mass,
                unit: "kg",
            });
        }
        self.spring.check().map_err(|e| e.within("spring"))?;
        damper::Damper::new(&self.damper).map(|_| ()).map_err(|e| e.within("damper"))
    }
}
