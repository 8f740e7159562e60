//! The full vehicle's inputs as an FMU (or any master) gives them: declared here, read into the model's
//! [`Inputs`] by [`read`], whose order is the input table. The driver's torques are the corners' inputs too
//! (`sim::interface`).

use crate::model::corner::Corner;
use crate::ports::{InputSource, PortDecl};
use crate::sim::assembly::Inputs;
use crate::sim::interface::{BRAKE_TORQUE, DRIVE_TORQUE};

/// Steering-wheel angle bound (rad): two turns either way, beyond any car's lock (1.2 to 2 turns).
pub const SW_ANGLE_LIMIT: f64 = 4.0 * std::f64::consts::PI;
/// Driver's steering-wheel torque bound (N·m): a driver or a steering robot applies tens of newton-metres.
const SW_TORQUE_LIMIT: f64 = 200.0;
pub const SW_ANGLE: PortDecl =
    PortDecl::new("driver", "sw_angle", "rad", "steering-wheel angle, + left (steering mode 0)").within(-SW_ANGLE_LIMIT, SW_ANGLE_LIMIT);
pub const SW_TORQUE: PortDecl =
    PortDecl::new("driver", "sw_torque", "N.m", "driver's steering-wheel torque (steering mode 1)").within(-SW_TORQUE_LIMIT, SW_TORQUE_LIMIT);
/// The road itself under each wheel, when the vehicle takes its road from outside (`fmu.external_road`).
pub const ROAD_HEIGHT: PortDecl = PortDecl::new("road", "height", "m", "road height under the wheel (external road only)");

/// Which inputs the model uses: the steering channel by the steering mode, the road heights only when the road
/// is external.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct InputUse {
    pub torque_steering: bool,
    pub external_road: bool,
}

/// Reads the full vehicle's inputs (every one, used or not, in table order) into the model's.
pub fn read(src: &mut dyn InputSource, using: InputUse) -> Inputs {
    let angle = src.get(&SW_ANGLE, None, 0.0);
    let torque = src.get(&SW_TORQUE, None, 0.0);
    let drive_torque = src.get(&DRIVE_TORQUE, None, 0.0);
    let brake_torque = src.get(&BRAKE_TORQUE, None, 0.0);
    let road = Corner::ALL.map(|c| src.get(&ROAD_HEIGHT, Some(c), 0.0));
    Inputs {
        steer: if using.torque_steering { torque } else { angle },
        steer_rate: 0.0,
        drive_torque,
        brake_torque,
        road_height: using.external_road.then_some(road),
    }
}
