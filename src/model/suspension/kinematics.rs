//! K&C characteristics of one corner: kinematic curves against wheel travel and linear compliance
//! (thesis ch. 2 and 5; docs/physics.md §4.1–4.3).
//!
//! Conventions (per corner, mirrored left/right so both sides share one parameter set): wheel travel z, jounce +;
//! toe-in +; camber top-out +; half-track change at the contact patch, outward +; wheel recession x of the wheel
//! centre, forward +; carrier spin (pitch) rotation, ISO +y, which moves the contact patch rearward.
//! Curves are quadratic in travel: c(z) = c0 + c1·z + c2·z² (gradient c1 at design, curvature c2).
//! Compliance (the "C" of K&C) is linear in the tyre forces at the contact patch, in the wheel-carrier frame:
//!   Δtoe = c_toe,Fy·F_in + c_toe,Fx·F_x + c_steer,Mz·M_z (as toe),   Δcamber = c_cam,Fy·F_in,
//!   Δy_wc (inward) = c_y·F_in,   Δx_wc = c_x·F_x,
//! with F_in the lateral force pointing to the vehicle centreline. The forces are those at the start of the
//! integration step (sample and hold): this breaks the algebraic loop force → toe → slip → force without
//! iteration, at an error first order in h (about 2e-4 of the wheel-load range at the default 2.5 ms step,
//! `tests/step_accuracy.rs`); the compliance *rate* does not enter the slip velocities. Bushing hysteresis: see
//! the `kc_hysteresis` effect.

use crate::params;

params! {
    /// Kinematic curves against wheel travel (K).
    pub struct KinematicsParams {
        static_toe: f64 = 0.0 => real("rad", -0.1, 0.1, "toe at design, toe-in +"),
        toe_gradient: f64 = -0.035 => real("rad/m", -2.0, 2.0, "bump steer: toe change per wheel travel, toe-in +"),
        toe_curvature: f64 = 0.0 => real("rad/m2", -100.0, 100.0, "quadratic term of the bump-steer curve"),
        static_camber: f64 = -0.0087 => real("rad", -0.1, 0.1, "camber at design, top-out +"),
        camber_gradient: f64 = -0.26 => real("rad/m", -3.0, 3.0, "bump camber: camber change per wheel travel, top-out +"),
        camber_curvature: f64 = 0.0 => real("rad/m2", -100.0, 100.0, "quadratic term of the bump-camber curve"),
        half_track_gradient: f64 = 0.10 => real("m/m", -1.0, 1.0, "half-track change at the contact patch per travel, outward + (sets the roll-centre height (t/2)·gradient and jacking)"),
        half_track_curvature: f64 = 0.0 => real("1/m", -50.0, 50.0, "quadratic term of the half-track curve"),
        recession_gradient: f64 = -0.05 => real("m/m", -1.0, 1.0, "wheel-centre longitudinal displacement per travel, forward + (drive anti-squat/anti-lift for inboard drive)"),
        recession_curvature: f64 = 0.0 => real("1/m", -50.0, 50.0, "quadratic term of the wheel-recession curve"),
        spin_gradient: f64 = -0.30 => real("rad/m", -5.0, 5.0, "wheel-carrier pitch rotation per travel, ISO +y (caster change); with recession it sets the brake anti-dive/anti-lift"),
    }
}

params! {
    /// Linear compliance against tyre forces (C).
    pub struct ComplianceParams {
        toe_per_lateral_force: f64 = -1.75e-6 => real("rad/N", -1e-4, 1e-4, "toe change per lateral force towards the vehicle centre, toe-in + (front: toe-out, 0.1 deg/kN)"),
        toe_per_longitudinal_force: f64 = -8.7e-7 => real("rad/N", -1e-4, 1e-4, "toe change per longitudinal force Fx, toe-in + (braking Fx < 0 gives toe-in)"),
        steer_per_aligning_torque: f64 = 8.7e-6 => real("rad/Nm", -1e-3, 1e-3, "steer of the wheel about z per aligning torque Mz, in the sense of Mz (bushings only; the steering column is modelled separately)"),
        camber_per_lateral_force: f64 = 5.2e-6 => real("rad/N", -1e-4, 1e-4, "camber change per lateral force towards the vehicle centre, top-out + (0.3 deg/kN)"),
        lateral_per_lateral_force: f64 = 5.0e-7 => real("m/N", 0.0, 1e-4, "wheel-centre displacement towards the centre per lateral force towards the centre (0.5 mm/kN)"),
        longitudinal_per_longitudinal_force: f64 = 2.0e-6 => real("m/N", 0.0, 1e-4, "wheel-centre longitudinal displacement per Fx (2 mm/kN)"),
    }
}

/// Side of a corner: +1 left (y > 0), −1 right. Mirrors the per-corner conventions into vehicle axes.
pub type Side = f64;

/// Kinematic state of the wheel carrier in body axes, relative to the design position, for one corner.
#[derive(Debug, Clone, Copy, Default)]
pub struct CarrierPose {
    /// Wheel-centre offset from its design position (body axes, m) and its derivative with travel.
    pub offset: [f64; 3],
    pub d_offset: [f64; 3],
    /// Second derivative of the offset with travel (body axes, 1/m).
    pub dd_offset: [f64; 3],
    /// Steer (rotation about body z, + left) and inclination (rotation about body x, ISO) of the carrier (rad).
    pub steer: f64,
    pub inclination: f64,
    /// Carrier rotation per unit travel about body x, y, z (rad/m), for the generalised force of tyre moments.
    pub d_rotation: [f64; 3],
}

impl KinematicsParams {
    /// Carrier pose for travel z; `loaded_radius` converts the contact-patch half-track curve to the wheel centre.
    pub fn pose(&self, z: f64, side: Side, loaded_radius: f64) -> CarrierPose {
        let toe = self.static_toe + z * (self.toe_gradient + z * self.toe_curvature);
        let d_toe = self.toe_gradient + 2.0 * z * self.toe_curvature;
        let camber = self.static_camber + z * (self.camber_gradient + z * self.camber_curvature);
        let d_camber = self.camber_gradient + 2.0 * z * self.camber_curvature;
        let dd_camber = 2.0 * self.camber_curvature;
        // Wheel centre lateral (outward) = contact-patch half-track + R·camber (top-out tilts the centre outward).
        let y_out = z * (self.half_track_gradient + z * self.half_track_curvature) + loaded_radius * (camber - self.static_camber);
        let d_y_out = self.half_track_gradient + 2.0 * z * self.half_track_curvature + loaded_radius * d_camber;
        let dd_y_out = 2.0 * self.half_track_curvature + loaded_radius * dd_camber;
        let x = z * (self.recession_gradient + z * self.recession_curvature);
        let d_x = self.recession_gradient + 2.0 * z * self.recession_curvature;
        let dd_x = 2.0 * self.recession_curvature;
        CarrierPose {
            offset: [x, side * y_out, z],
            d_offset: [d_x, side * d_y_out, 1.0],
            dd_offset: [dd_x, side * dd_y_out, 0.0],
            // toe-in turns a left wheel to the right (−z) and a right wheel to the left.
            steer: -side * toe,
            // ISO inclination about +x tilts the top to −y: top-out on the left is a negative rotation.
            inclination: -side * camber,
            d_rotation: [-side * d_camber, self.spin_gradient, -side * d_toe],
        }
    }
}

/// Compliance deflection of a corner from the held tyre forces (carrier frame: fx, fy, mz), in body-axes terms.
#[derive(Debug, Clone, Copy, Default)]
pub struct ComplianceDeflection {
    pub dx: f64,
    pub dy: f64,
    pub steer: f64,
    pub inclination: f64,
}

impl ComplianceDeflection {
    /// Adds K&C hysteresis offsets (toe-in, camber top-out, lateral outward, longitudinal; per-corner
    /// conventions) to the deflection in vehicle axes.
    pub fn add_offsets(&mut self, o: [f64; 4], side: Side) {
        self.steer += -side * o[0];
        self.inclination += -side * o[1];
        self.dy += side * o[2];
        self.dx += o[3];
    }
}

impl ComplianceParams {
    pub fn deflection(&self, fx: f64, fy: f64, mz: f64, side: Side) -> ComplianceDeflection {
        let f_in = -side * fy; // lateral force towards the vehicle centre
        let toe = self.toe_per_lateral_force * f_in + self.toe_per_longitudinal_force * fx;
        let camber = self.camber_per_lateral_force * f_in;
        ComplianceDeflection {
            dx: self.longitudinal_per_longitudinal_force * fx,
            dy: -side * self.lateral_per_lateral_force * f_in,
            steer: -side * toe + self.steer_per_aligning_torque * mz,
            inclination: -side * camber,
        }
    }
}
