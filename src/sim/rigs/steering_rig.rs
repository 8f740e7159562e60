//! Steering rig (docs/physics.md §5): the steering system alone on a test stand. The steering-wheel angle follows a
//! prescribed history; the rack works against a load that stands in for the tyres, a linear spring at the
//! rack F = −k·x_r (the steering stiffness of the tyres at the vehicle speed) plus an optional prescribed
//! force. Outputs: steering-wheel (torsion-bar) torque, rack travel, assist torque and the tie-rod force (the
//! force the wheels put on the rack: the load, the kingpins' friction and inertia — not the rack's own friction,
//! which is how a rig tells the two frictions apart). The rack dynamics and the steering effects are the
//! vehicle's own (`VehicleModel::steering_derivatives`, `update_effects`).

use crate::model::effects::{Effect, EffectState};
use crate::model::vehicle::Vehicle;
use crate::sim::assembly::{layout, Inputs, SteeringInput, VehicleModel};
use crate::sim::error::SimError;
use crate::sim::integrator::ExplicitRk;

/// Vehicle speed (m/s, for the assist's speed gain) of a steering rig record that gives none.
pub const DEFAULT_SPEED: f64 = 10.0;

/// The rig's output channels and their units, as `wheelload rig steering_rig` writes them and experiments
/// compare them (in the order of [`SteeringRigOutput::row`]).
pub const OUTPUTS: [(&str, &str); 4] = [("steer.sw_torque", "N.m"), ("steer.rack", "m"), ("steer.assist_torque", "N.m"), ("steer.tie_rod_force", "N")];

pub struct SteeringRigOutput {
    pub sw_torque: Vec<f64>,
    pub rack: Vec<f64>,
    pub assist_torque: Vec<f64>,
    /// Sum of both tie rods' force on the rack (N, + steers left): F_tr = F_load + F_kp − m_kp·ẍ_r, the rig's load,
    /// both kingpins' friction torque reflected to the rack through the steer-curve slope g = dδ/dx_r (rad/m),
    /// F_kp = −Σ_sides g·T_kp(g ẋ_r) (`VehicleModel::kingpin_friction_at_rack`), and their inertia reflected the
    /// same way, m_kp = Σ J_kp g² (`kingpin_inertia_at_rack`, kg), times the rack's acceleration. The rack's own
    /// friction and damping act between the rack and its housing, not in the rods.
    pub tie_rod_force: Vec<f64>,
}

impl SteeringRigOutput {
    /// Sample k of the `OUTPUTS` channels.
    pub fn row(&self, k: usize) -> [f64; 4] {
        [self.sw_torque[k], self.rack[k], self.assist_torque[k], self.tie_rod_force[k]]
    }
}

/// Runs the rig: `sw_angle` and `rack_force` sampled at `dt`; `rack_stiffness` (N/m) and the vehicle
/// speed (m/s, for the assist's speed gain) fixed.
pub fn run(vehicle: &Vehicle, sw_angle: &[f64], rack_force: &[f64], rack_stiffness: f64, speed: f64, dt: f64) -> Result<SteeringRigOutput, SimError> {
    let model = VehicleModel::new(vehicle, SteeringInput::Angle)?;
    let mut x = vec![0.0; layout::LEN];
    x[layout::VEL] = speed;
    let mut st = EffectState::default();
    let mut rk = ExplicitRk::rk4(4);
    let mut s = [0.0; 4];
    let mut out = SteeringRigOutput { sw_torque: Vec::new(), rack: Vec::new(), assist_torque: Vec::new(), tie_rod_force: Vec::new() };
    let a = vehicle.params.effects.steering_assist.active();
    for k in 0..sw_angle.len() {
        let (sw, f_ext) = (sw_angle[k], rack_force.get(k).copied().unwrap_or(0.0));
        // The angle ramps to the next sample over the step (as the vehicle's open-loop inputs do): the
        // torsion-bar damping sees the steering-wheel rate.
        let sw_next = sw_angle.get(k + 1).copied().unwrap_or(sw);
        let sw_rate = (sw_next - sw) / dt;
        let load = f_ext - rack_stiffness * s[0];
        let (d, t_tb) = model.steering_derivatives(s, (sw, sw_rate), load, &st, dt);
        out.sw_torque.push(t_tb);
        out.tie_rod_force.push(load + model.kingpin_friction_at_rack(s[0], s[1], &st, dt) - model.kingpin_inertia_at_rack(s[0]) * d[1]);
        out.rack.push(s[0]);
        out.assist_torque.push(a * st.steering_assist);
        let stc = st;
        let method = rk.method();
        rk.step(&mut s, dt, |stage, y, d| {
            let y4 = [y[0], y[1], y[2], y[3]];
            let angle = sw + method.stage_fraction(stage) * (sw_next - sw);
            let (dd, _) = model.steering_derivatives(y4, (angle, sw_rate), f_ext - rack_stiffness * y[0], &stc, dt);
            d.copy_from_slice(&dd);
        });
        x[layout::RACK..layout::RACK + 4].copy_from_slice(&s);
        model.update_effects(&x, &Inputs { steer: sw_next, steer_rate: sw_rate, ..Default::default() }, dt, &mut st);
    }
    Ok(out)
}
