//! K&C rig (docs/physics.md §4.1): the body is held, the wheel pads prescribe wheel travel and apply contact-patch
//! forces; the rig reports toe, camber and wheel-centre displacement of one axle's corners. Inputs per sample:
//! travel of the left and right wheel (bounce: equal; roll: opposite) and the contact forces Fx, Fy, Mz on
//! each wheel (compliance tests). Uses the vehicle's K&C curves, compliance and the K&C hysteresis effect.

use crate::model::corner::Corner;
use crate::model::effects::kc_hysteresis::KcMemory;
use crate::model::effects::Effect;
use crate::model::vehicle::VehicleParams;

/// One sample of the rig's inputs for one corner: travel (m) and contact forces (N, N, N m; carrier frame).
#[derive(Debug, Clone, Copy, Default)]
pub struct KcInput {
    pub travel: f64,
    pub fx: f64,
    pub fy: f64,
    pub mz: f64,
}

/// Rig outputs for one corner: toe (toe-in +), camber (top-out +) in rad; wheel-centre lateral (outward +)
/// and longitudinal (forward +) displacement from design in m.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct KcOutput {
    pub toe: f64,
    pub camber: f64,
    pub lateral: f64,
    pub longitudinal: f64,
}

/// Names of the rig's outputs, in `KcOutput::values` order (channel `wheel.<corner>.<name>`).
pub const OUTPUTS: [&str; 4] = ["toe", "camber", "lateral", "longitudinal"];

impl KcOutput {
    /// (toe, camber, lateral, longitudinal), the order of `OUTPUTS`.
    pub fn values(&self) -> [f64; 4] {
        [self.toe, self.camber, self.lateral, self.longitudinal]
    }
}

/// Runs the rig on corner `c` along a time history of inputs.
pub fn run(p: &VehicleParams, c: Corner, inputs: &[KcInput]) -> Vec<KcOutput> {
    let ax = if c.is_front() { &p.axle.front } else { &p.axle.rear };
    let side = c.side();
    let a = p.effects.kc_hysteresis.active();
    let mut st = KcMemory::default();
    let i = c.index();
    inputs
        .iter()
        .map(|inp| {
            if a != 0.0 {
                let k = &p.effects.kc_hysteresis;
                k.update_travel(a, &mut st, i, inp.travel);
                // Lateral force towards the vehicle centre and longitudinal force, as the compliance takes them.
                k.update_force(a, &mut st, i, [-side * inp.fy, inp.fx]);
            }
            // Radius for the centre/contact conversion: unloaded radius is good enough on a pad rig.
            let pose = ax.kinematics.pose(inp.travel, side, 0.3);
            let mut comp = ax.compliance.deflection(inp.fx, inp.fy, inp.mz, side);
            comp.add_offsets(st.total(i), side);
            // Back from vehicle axes to the per-corner conventions (toe-in +, camber top-out +, outward +).
            KcOutput {
                toe: -side * (pose.steer + comp.steer),
                camber: -side * (pose.inclination + comp.inclination),
                lateral: side * (pose.offset[1] + comp.dy),
                longitudinal: pose.offset[0] + comp.dx,
            }
        })
        .collect()
}
