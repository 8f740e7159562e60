//! The kinds of experiment (docs/architecture.md §7): the test rigs and the vehicle on a manoeuvre.
//! Vocabulary shared by the effect descriptors (which records reveal an effect), the experiment files and the
//! analysis; the rigs themselves are in `sim::rigs`.

use serde::{Deserialize, Serialize};

#[derive(Clone, Copy, Debug, Deserialize, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Rig {
    /// Uniaxial suspension bench (`sim::rigs::suspension_bench`): drive one travel channel, compare `bench.force`.
    SuspensionBench,
    /// K&C rig (`sim::rigs::kc_rig`): drive `susp.<c>.travel` and optionally `tire.<c>.Fx/Fy/Mz`; compare any of
    /// `wheel.<c>.toe/camber/lateral/longitudinal`.
    KcRig,
    /// Tyre rig (`sim::rigs::tire_rig`): drive any of `pad.z`, `pad.x`, `pad.y`, `pad.yaw`; compare any of
    /// `wheel.<c>.Fx` … `wheel.<c>.Mz` (the wrench on the held rim).
    TireRig,
    /// Steering rig (`sim::rigs::steering_rig`): drive `steer.sw_angle` (and optionally `steer.rack_load`, N);
    /// compare any of `steer.sw_torque`, `steer.rack`, `steer.assist_torque`; the rig's tyre stand-in
    /// `rack_stiffness` (N/m) and the vehicle `speed` (m/s) are fields of the experiment.
    SteeringRig,
    /// The full vehicle on a manoeuvre driven by measured inputs.
    Vehicle,
}

impl Rig {
    /// The name experiment files use (`rig = "..."`).
    pub fn name(self) -> &'static str {
        match self {
            Rig::SuspensionBench => "suspension_bench",
            Rig::KcRig => "kc_rig",
            Rig::TireRig => "tire_rig",
            Rig::SteeringRig => "steering_rig",
            Rig::Vehicle => "vehicle",
        }
    }

    /// The experiment in words, for reports.
    pub fn title(self) -> &'static str {
        match self {
            Rig::SuspensionBench => "suspension bench",
            Rig::KcRig => "K&C rig",
            Rig::TireRig => "tyre rig",
            Rig::SteeringRig => "steering rig",
            Rig::Vehicle => "vehicle test",
        }
    }
}
