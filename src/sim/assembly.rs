//! The full vehicle: components connected and integrated together (monolithic), docs/physics.md §6.
//!
//! Generalised speeds: body velocity v and angular velocity ω (body axes), the four wheel-travel rates ż_i;
//! with Kane's equations the unsprung masses (point masses at the wheel centres, guided along the K&C curves
//! r_i(z_i) in the body) couple with the body through a 10×10 symmetric mass matrix, solved by Cholesky at every
//! evaluation. The wheel spins, the tyre relaxation states and the steering rack are integrated alongside
//! (their small inertial coupling with the body is neglected). The travels are eliminated first (Schur
//! complement), which leaves a 6×6 system. Unsprung acceleration:
//!   a_i = v̇ + ω×v + ω̇×r_i + ω×(ω×r_i) + 2ω×(e_i ż_i) + e_i z̈_i + e_i' ż_i²,   e_i = ∂r_i/∂z_i.
//! Order of work in one evaluation (the data flow, rapier-style): kinematics of each corner → road → tyre
//! contact → suspension forces → steering → mass matrix and solve → state derivatives and outputs.
//! Carcass effect (`model::tire::ring`, amplitude a > 0): the contact is evaluated at the rigid ring (rim + a·d),
//! its normal force from the ring's residual spring; the wheel centre carries the ring's `rim_wrench`; a·m_b and
//! a·I_b leave the unsprung mass, WFT wheel mass and spin inertia; after the solve the rim's specific force and
//! angular acceleration (carrier axes; carrier ω̇ ≈ body ω̇, plus the spin acceleration) drive the ring. The 12
//! ring states per corner are always in the state vector (after the steering) and stay exactly 0 at a = 0.

use crate::model::body::BodyParams;
use crate::model::corner::Corner;
use crate::model::effects::{BuildContext, BuiltEffects, CornerMotion, Effect, EffectState, RackMotion};
use crate::model::road::Road;
use crate::model::suspension::damper::Damper;
use crate::model::suspension::spring::Spring;
use crate::model::suspension::AxleParams;
use crate::model::tire::contact::{ContactResult, ContactSettings, RoadSample, WheelKinematics};
use crate::model::tire::enveloping::Cams;
use crate::model::tire::magic_formula::MagicFormula;
use crate::model::tire::ring::{RimMotion, Ring, RingHysteresis};
use crate::model::vehicle::{Vehicle, VehicleParams};
use crate::sim::error::SimError;
use crate::sim::integrator::Method;

pub mod corner;
mod evaluate;
use nalgebra::{Matrix3, Vector3};

pub const GRAVITY: f64 = 9.81;

/// Where each state lives in the state vector.
pub mod layout {
    pub const POS: usize = 0;
    pub const QUAT: usize = 3;
    pub const VEL: usize = 7;
    pub const OMEGA: usize = 10;
    pub const CORNER0: usize = 13;
    pub const PER_CORNER: usize = 5;
    /// Offsets within a corner block.
    pub const TRAVEL: usize = 0;
    pub const TRAVEL_RATE: usize = 1;
    pub const SPIN: usize = 2;
    pub const RELAX_U: usize = 3;
    pub const RELAX_V: usize = 4;
    pub const STEER: usize = CORNER0 + 4 * PER_CORNER;
    pub const RACK: usize = STEER;
    pub const RACK_RATE: usize = STEER + 1;
    pub const SW_ANGLE: usize = STEER + 2;
    pub const SW_RATE: usize = STEER + 3;
    /// Rigid-ring carcass states per corner: ring − rim deflections (6) and their rates (6), see `tire::ring`.
    pub const RING0: usize = STEER + 4;
    pub const PER_RING: usize = 12;
    pub const LEN: usize = RING0 + 4 * PER_RING;

    pub fn corner(i: usize, k: usize) -> usize {
        CORNER0 + i * PER_CORNER + k
    }

    pub fn ring(i: usize, k: usize) -> usize {
        RING0 + i * PER_RING + k
    }

    /// What state `i` is, in words (for messages).
    pub fn name(i: usize) -> String {
        const CORNER_STATES: [&str; PER_CORNER] = ["travel", "travel rate", "spin", "longitudinal relaxation", "lateral relaxation"];
        const STEERING_STATES: [&str; 4] = ["rack", "rack rate", "steering-wheel angle", "steering-wheel rate"];
        let corner = |k: usize| crate::model::corner::Corner::ALL[k].name();
        match i {
            POS..QUAT => format!("body position {}", ["x", "y", "z"][i - POS]),
            QUAT..VEL => format!("body attitude quaternion {}", i - QUAT),
            VEL..OMEGA => format!("body velocity {}", ["x", "y", "z"][i - VEL]),
            OMEGA..CORNER0 => format!("body angular velocity {}", ["x", "y", "z"][i - OMEGA]),
            CORNER0..STEER => format!("wheel {} {}", corner((i - CORNER0) / PER_CORNER), CORNER_STATES[(i - CORNER0) % PER_CORNER]),
            STEER..RING0 => STEERING_STATES[i - STEER].to_string(),
            RING0..LEN => {
                let k = (i - RING0) % PER_RING;
                let what = if k < 6 { "deflection" } else { "deflection rate" };
                format!("wheel {} ring {what} {}", corner((i - RING0) / PER_RING), ["x", "y", "z", "rx", "ry", "rz"][k % 6])
            }
            _ => format!("state {i}"),
        }
    }
}

/// How the steering is driven.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum SteeringInput {
    /// The input is the steering-wheel angle (rad).
    Angle,
    /// The input is the driver's steering-wheel torque (Nm).
    Torque,
}

/// The inputs at one instant (one Runge–Kutta stage; see [`InputRamp`] for how they vary over a step).
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct Inputs {
    /// Steering-wheel angle (rad) or torque (Nm), by the steering mode.
    pub steer: f64,
    /// Rate of the prescribed steering-wheel angle (rad/s, angle mode only): the column's torsion-bar damping
    /// acts on the twist rate, steering-wheel rate minus pinion rate. 0 when the angle is held over a step.
    pub steer_rate: f64,
    /// Total drive torque at the driven wheels (Nm).
    pub drive_torque: f64,
    /// Total brake torque (Nm, ≥ 0).
    pub brake_torque: f64,
    /// Road height under each wheel when the road is external (FMU input); None: the model's own road.
    pub road_height: Option<[f64; 4]>,
}

/// How the inputs vary over one integration step: linearly from `start` to `end` (a first-order hold; equal
/// ends are the zero-order hold of an FMU's communication step). Open-loop inputs (time tables, steps, sines)
/// evaluated at both ends of the step keep the integrator's order, where holding them over the step makes the
/// error first order in h (they would lag h/2 on average).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct InputRamp {
    pub start: Inputs,
    pub end: Inputs,
}

impl InputRamp {
    /// The same inputs over the whole step.
    pub fn hold(inp: &Inputs) -> Self {
        Self { start: *inp, end: *inp }
    }

    /// The inputs at fraction `c` (0…1) of a step of `h`; a ramped steering-wheel angle gets the ramp's rate.
    pub fn at(&self, c: f64, h: f64) -> Inputs {
        let (a, b) = (&self.start, &self.end);
        if a == b {
            return *a;
        }
        let lerp = |x: f64, y: f64| x + c * (y - x);
        let road_height = match (a.road_height, b.road_height) {
            (Some(ra), Some(rb)) => Some(std::array::from_fn(|i| lerp(ra[i], rb[i]))),
            (ra, _) => ra,
        };
        let ramped = b.steer != a.steer;
        Inputs {
            steer: lerp(a.steer, b.steer),
            steer_rate: if ramped { (b.steer - a.steer) / h } else { a.steer_rate },
            drive_torque: lerp(a.drive_torque, b.drive_torque),
            brake_torque: lerp(a.brake_torque, b.brake_torque),
            road_height,
        }
    }
}

/// The discrete (per-step) state: held tyre forces for the compliance and the effects' memory.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct Discrete {
    /// Tyre forces (carrier Fx, Fy, Mz) of the last step, for compliance (sample and hold).
    pub held: [[f64; 3]; 4],
    pub effects: EffectState,
}

/// Design (static) data of a corner, solved from the static equilibrium at build time.
#[derive(Debug, Clone, Copy, Default)]
pub struct CornerDesign {
    /// Wheel-centre position in body axes at design.
    pub centre: Vector3<f64>,
    pub static_load: f64,
    pub static_deflection: f64,
    /// Kingpin axis unit vector in carrier axes (`SteeringParams::kingpin_axis`).
    pub kingpin_axis: [f64; 3],
}

/// Per-corner results of one evaluation (kept for outputs).
#[derive(Debug, Clone, Copy, Default)]
pub struct CornerEval {
    pub contact: ContactResult,
    /// Wheel-centre position (world), carrier axes (world).
    pub centre: Vector3<f64>,
    pub carrier: Matrix3<f64>,
    /// Tyre force and moment reduced to the wheel centre (world).
    pub wc_force: Vector3<f64>,
    pub wc_moment: Vector3<f64>,
    pub toe: f64,
    pub camber: f64,
    pub road_wheel_angle: f64,
    pub spring_force: f64,
    pub damper_force: f64,
    pub arb_force: f64,
    /// Sum of the switched-on suspension effects at the wheel (friction, stops, damper asymmetry).
    pub effects_force: f64,
    pub spin_accel: f64,
    pub kingpin_moment: f64,
    /// Unsprung-mass acceleration, body axes.
    pub accel: Vector3<f64>,
}

/// Results of one evaluation besides the derivatives.
#[derive(Debug, Clone, Default)]
pub struct Eval {
    pub corners: [CornerEval; 4],
    pub body_accel: Vector3<f64>,
    pub omega_dot: Vector3<f64>,
    pub sw_torque: f64,
    pub rack_force_tyres: f64,
    pub assist_torque: f64,
}

/// The assembled vehicle model: parameters, built components, design state.
pub struct VehicleModel {
    pub p: VehicleParams,
    tires: [MagicFormula; 4],
    springs: [Spring; 4],
    dampers: [Damper; 4],
    pub design: [CornerDesign; 4],
    settings: ContactSettings,
    pub steering_input: SteeringInput,
    /// What the effects precomputed from their parameters.
    built_effects: BuiltEffects,
    /// Rigid-ring carcass per corner (amplitude 0 unless the `carcass` effect is on).
    pub(crate) rings: [Ring; 4],
    /// Enveloping cams per corner when `tire.enveloping` is on.
    cams: [Option<Cams>; 4],
    /// Notes about unsupported parts of the tyre file.
    pub tire_notes: Vec<String>,
    /// The step integrated (s): `solver.step`, divided where a stiff effect needs it.
    pub step: f64,
    /// The explicit Runge–Kutta method (`solver.order`).
    pub method: Method,
}

pub(crate) fn axle(p: &VehicleParams, c: Corner) -> &AxleParams {
    if c.is_front() {
        &p.axle.front
    } else {
        &p.axle.rear
    }
}

fn skew(p: &Vector3<f64>) -> Matrix3<f64> {
    Matrix3::new(0.0, -p.z, p.y, p.z, 0.0, -p.x, -p.y, p.x, 0.0)
}

/// The step actually integrated: the largest step divided by the smallest whole number that keeps the ring
/// carcass's highest mode inside the method's stability bound (see `tire::ring`, "Integration").
fn integration_step(largest: f64, method: Method, ring: Option<&Ring>) -> Result<f64, SimError> {
    let Some(ring) = ring else { return Ok(largest) };
    let limit = ring.max_step(method.imaginary_axis_bound()).ok_or(SimError::RingNeedsOrder { order: method.stages() })?;
    Ok(largest / (largest / limit).ceil().max(1.0))
}

impl VehicleModel {
    /// The model of vehicle `v`; an error names the vehicle file when the vehicle came from one.
    pub fn new(v: &Vehicle, steering_input: SteeringInput) -> Result<Self, SimError> {
        Self::assemble(v, steering_input).map_err(|e| match &v.source {
            Some(file) => SimError::InVehicle { file: file.clone(), source: Box::new(e) },
            None => e,
        })
    }

    fn assemble(v: &Vehicle, steering_input: SteeringInput) -> Result<Self, SimError> {
        let p = v.params.clone();
        let (mf, notes) = MagicFormula::from_tir_str(&v.tire_text, &v.tire_source)?;
        let mf = if p.tire.vertical_stiffness_scale != 1.0 { mf.with_vertical_stiffness_scaled(p.tire.vertical_stiffness_scale) } else { mf };
        let left_file = matches!(mf.tyre_side(), crate::model::tire::magic_formula::Side::Left);
        let mirrored = mf.mirrored();
        let tires = Corner::ALL.map(|c| if (c.side() > 0.0) == left_file { mf.clone() } else { mirrored.clone() });
        let mut springs = Vec::new();
        let mut dampers = Vec::new();
        for c in Corner::ALL {
            let axle_name = if c.is_front() { "front" } else { "rear" };
            springs.push(Spring::new(&axle(&p, c).spring).map_err(|e| e.within(&format!("axle.{axle_name}.spring")))?);
            dampers.push(Damper::new(&axle(&p, c).damper).map_err(|e| e.within(&format!("axle.{axle_name}.damper")))?);
        }
        let dampers: [Damper; 4] = dampers.try_into().expect("one damper per corner");
        let springs: [Spring; 4] = springs.try_into().expect("one spring per corner");
        // The effects' own errors name their keys.
        let built_effects = p.effects.build(&BuildContext { dampers: &dampers })?;
        let nominal_relaxation = mf.relaxation_lengths(mf.nominal_load(), 0.0);
        let a_ring = p.effects.carcass.active();
        let mut ring_p = p.effects.carcass.ring.with_hysteresis_scaled(p.effects.carcass_hysteresis.active());
        if a_ring != 0.0 {
            ring_p.residual_stiffness = ring_p.residual_for_total(mf.vertical_stiffness())?;
        }
        let ring = Ring::new(&ring_p, a_ring).map_err(|e| e.within("effects.carcass"))?;
        let method = Method::from_order(p.solver.order).map_err(|e| e.within("solver"))?;
        let step = integration_step(p.solver.step, method, (a_ring != 0.0).then_some(&ring))?;
        if a_ring != 0.0 {
            for c in Corner::ALL {
                let ax = axle(&p, c);
                let sh = ring.inertia_share();
                if sh.mass >= ax.wheel_mass || sh.inertia[1] >= ax.wheel_spin_inertia {
                    return Err(SimError::RingHeavierThanWheel {
                        ring_mass: sh.mass,
                        ring_spin_inertia: sh.inertia[1],
                        wheel_mass: ax.wheel_mass,
                        wheel_spin_inertia: ax.wheel_spin_inertia,
                    });
                }
            }
        }
        // The ring's data are a left wheel's; right wheels get its mirror image.
        let rings = Corner::ALL.map(|c| if c.side() > 0.0 { ring.clone() } else { ring.mirrored() });
        let mut m = Self {
            step,
            method,
            built_effects,
            rings,
            settings: ContactSettings {
                nominal_relaxation,
                relaxation_load_blend: p.effects.tire_relaxation.active(),
                min_relaxation_time: step,
                rolling_radius_ratio: p.tire.rolling_radius_ratio,
                vertical_damping_scale: p.tire.vertical_damping_scale,
                low_speed: p.tire.low_speed,
                low_speed_damping: p.tire.low_speed_damping,
            },
            p,
            tires,
            springs,
            dampers,
            design: [CornerDesign::default(); 4],
            steering_input,
            tire_notes: notes,
            cams: [None; 4],
        };
        m.solve_design();
        m.check_tyres_carry_the_car()?;
        // The cams' spacing follows the static contact length, known once the design loads are.
        let env = &m.p.tire.enveloping;
        if env.enabled {
            m.cams = std::array::from_fn(|i| Some(Cams::new(env, m.tires[i].unloaded_radius(), m.design[i].static_deflection)));
        }
        Ok(m)
    }

    /// Every tyre carries its static load within half its radius of deflection (the static solution's range; the
    /// plausibility guard stops a run at 60 %).
    fn check_tyres_carry_the_car(&self) -> Result<(), SimError> {
        for c in Corner::ALL {
            let tire = &self.tires[c.index()];
            let capacity = tire.vertical_force(STATIC_DEFLECTION_RANGE * tire.unloaded_radius(), 0.0);
            let load = self.design[c.index()].static_load;
            if load > capacity {
                return Err(SimError::Overloaded { wheel: c.name(), load, capacity });
            }
        }
        Ok(())
    }

    pub fn total_mass(&self) -> f64 {
        self.p.body.mass + 2.0 * (self.p.axle.front.unsprung_mass + self.p.axle.rear.unsprung_mass)
    }

    /// Static wheel loads from the CG position (sprung share by the lever rule, plus the unsprung weight), the
    /// static tyre deflections, the design wheel-centre positions and the spring preloads that hold the car at
    /// design ride height.
    fn solve_design(&mut self) {
        let b: &BodyParams = &self.p.body;
        let l = b.wheelbase;
        let a = b.cg_to_front_axle;
        for c in Corner::ALL {
            let ax = axle(&self.p, c);
            let axle_share = if c.is_front() { (l - a) / l } else { a / l };
            let side_share = 0.5 + c.side() * b.cg_lateral / ax.track;
            let sprung = b.mass * GRAVITY * axle_share * side_share;
            let load = sprung + ax.unsprung_mass * GRAVITY;
            let tire = &self.tires[c.index()];
            let defl = static_deflection(tire, load);
            let r_l = tire.unloaded_radius() - defl;
            let camber_out = ax.kinematics.static_camber;
            let x = if c.is_front() { a } else { a - l };
            // Body axes have their origin at the sprung-mass CG, which sits cg_lateral left of the centreline.
            let y = c.side() * (0.5 * ax.track + r_l * camber_out.sin()) - b.cg_lateral;
            let z = -b.cg_height + r_l * camber_out.cos();
            self.design[c.index()] = CornerDesign {
                centre: Vector3::new(x, y, z),
                static_load: load,
                static_deflection: defl,
                kingpin_axis: self.p.steering.kingpin_axis(c.side()),
            };
            let spring = &mut self.springs[c.index()];
            spring.preload = sprung / spring.motion_ratio(0.0);
        }
    }

    /// The state at rest on level ground (road height `h0`) rolling straight at `speed`.
    pub fn initial_state(&self, speed: f64, h0: f64) -> Vec<f64> {
        use layout::*;
        let mut x = vec![0.0; LEN];
        x[POS + 2] = self.p.body.cg_height + h0;
        x[QUAT] = 1.0;
        x[VEL] = speed;
        for c in Corner::ALL {
            let i = c.index();
            let tire = &self.tires[i];
            let re = tire.effective_rolling_radius(self.design[i].static_load, speed / tire.unloaded_radius()) * self.p.tire.rolling_radius_ratio;
            x[corner(i, SPIN)] = speed / re;
            let (xr, _) = self.ring_static(i);
            x[ring(i, 0)..ring(i, 0) + PER_RING].copy_from_slice(&xr);
        }
        x
    }

    /// Static ring state of corner i under its static load on a level rim at rest (zero at amplitude 0).
    fn ring_static(&self, i: usize) -> ([f64; 12], RingHysteresis) {
        let rim = RimMotion { specific_force: [0.0, 0.0, GRAVITY], ..RimMotion::default() };
        self.rings[i].static_state(&[0.0, 0.0, self.design[i].static_load, 0.0, 0.0, 0.0], &rim)
    }

    /// The effects' memory at the start (the ring hysteresis at rest in its static state).
    pub fn initial_effects(&self) -> EffectState {
        EffectState { carcass: std::array::from_fn(|i| self.ring_static(i).1), ..EffectState::default() }
    }

    pub fn ring(&self, c: Corner) -> &Ring {
        &self.rings[c.index()]
    }

    /// The tyre contact settings (relaxation, low-speed damping, …) the corners use.
    pub fn contact_settings(&self) -> &ContactSettings {
        &self.settings
    }

    /// Derivatives of the steering states (rack, rack rate, steering-wheel angle, its rate) and the
    /// torsion-bar torque, for a steering input `steer` = (angle or torque by the mode, the angle's rate in angle
    /// mode) and the tyres' force on the rack. Shared by the vehicle and the steering rig.
    pub fn steering_derivatives(&self, s: [f64; 4], steer: (f64, f64), tyre_rack_force: f64, st: &EffectState, h: f64) -> ([f64; 4], f64) {
        let p = &self.p.steering;
        let [rack, rack_rate, sw_state, sw_rate_state] = s;
        let (steer_input, steer_rate) = steer;
        let (sw, sw_rate) = match self.steering_input {
            SteeringInput::Angle => (steer_input, steer_rate),
            SteeringInput::Torque => (sw_state, sw_rate_state),
        };
        let t_tb = p.torsion_bar_torque(sw, sw_rate, rack, rack_rate, self.p.effects.steering_freeplay.active());
        let m_eff = p.rack_mass + self.kingpin_inertia_at_rack(rack);
        let effects_rack = self.steering_effects(rack, rack_rate, st, h);
        let rack_acc = (t_tb / p.pinion_radius + tyre_rack_force + effects_rack - p.rack_damping * rack_rate) / m_eff;
        let d = match self.steering_input {
            SteeringInput::Angle => [rack_rate, rack_acc, 0.0, 0.0],
            SteeringInput::Torque => [rack_rate, rack_acc, sw_rate, (steer_input - t_tb) / p.wheel_inertia],
        };
        (d, t_tb)
    }

    /// The road as corner i's tyre feels it at the wheel kinematics `kin`: the point under the wheel centre, or
    /// the effective road of the enveloping cams along the wheel's heading (`tire.enveloping`).
    /// Corner i's tyre carries `load` at design (its static deflection, the enveloping cams' spacing and the
    /// rolling radius at the start follow): how a tyre built without the rest of its car learns what it carries.
    pub(crate) fn mount_tyre(&mut self, i: usize, load: f64) {
        self.design[i].static_load = load;
        self.design[i].static_deflection = static_deflection(&self.tires[i], load);
        if self.p.tire.enveloping.enabled {
            self.cams[i] = Some(Cams::new(&self.p.tire.enveloping, self.tires[i].unloaded_radius(), self.design[i].static_deflection));
        }
    }

    /// Corner i's tyre model (what its file makes of the contact, for the feedthrough declarations).
    pub(crate) fn tyre(&self, i: usize) -> &MagicFormula {
        &self.tires[i]
    }

    pub(crate) fn road_under(&self, i: usize, road: &dyn Road, kin: &WheelKinematics) -> RoadSample {
        match &self.cams[i] {
            None => sample_road(road, kin.centre.x, kin.centre.y),
            Some(cams) => {
                let heading = kin.axis_y.cross(&Vector3::z());
                cams.effective(road, kin.centre.x, kin.centre.y, [heading.x, heading.y])
            }
        }
    }

    /// Vertical force of one corner on a uniaxial bench (corner fixed at the body, anti-roll bar disconnected):
    /// spring, damper and suspension effects at the wheel for travel z and rate ż (N, + pushes the wheel down).
    pub fn bench_force(&self, c: Corner, z: f64, zd: f64, st: &EffectState, h: f64) -> f64 {
        let i = c.index();
        self.springs[i].wheel_force(z) + self.damper_wheel_force(i, z, zd, st, h) + self.suspension_effects(i, z, zd, st, h)
    }

    /// What the suspension effects of corner i see at travel z, rate ż, over a step h.
    fn corner_motion(&self, i: usize, z: f64, zd: f64, h: f64) -> CornerMotion<'_> {
        CornerMotion { index: i, travel: z, rate: zd, damper: &self.dampers[i], spring: &self.springs[i], step: h }
    }

    /// Damper force at the wheel (N, + pushes the wheel down): the F–v table at MR·ż, or the damper path of an
    /// effect that replaces it (a top mount in series, `effects::top_mount`).
    pub(crate) fn damper_wheel_force(&self, i: usize, z: f64, zd: f64, st: &EffectState, h: f64) -> f64 {
        self.p.effects.damper_force(st, &self.corner_motion(i, z, zd, h)).unwrap_or_else(|| self.dampers[i].wheel_force(zd))
    }

    /// A corner's suspension-effect memory after a step ending at travel z and rate ż (strut-friction bristle,
    /// top-mount deflection); the bench, the corner subsystem and the full vehicle all advance it here.
    pub fn bench_update(&self, c: Corner, z: f64, zd: f64, h: f64, st: &mut EffectState) {
        self.p.effects.after_corner_step(st, &self.corner_motion(c.index(), z, zd, h));
    }

    /// Suspension effects at corner i (force at the wheel, + pushes the wheel down). See `model::effects`.
    fn suspension_effects(&self, i: usize, z: f64, zd: f64, st: &EffectState, h: f64) -> f64 {
        self.p.effects.wheel_force(&self.built_effects, st, &self.corner_motion(i, z, zd, h))
    }

    /// Steering effects: force on the rack (N, + steers left). Kingpin friction acts on each front wheel's
    /// kingpin rate δ̇ = g ẋ_r and reaches the rack through the steer curve; rack friction acts on the rack rate
    /// itself; the assist torque acts on the pinion.
    fn steering_effects(&self, rack: f64, rack_rate: f64, st: &EffectState, h: f64) -> f64 {
        let m = RackMotion { rack, rate: rack_rate, steering: &self.p.steering, step: h, torsion_bar: 0.0, speed: 0.0 };
        self.p.effects.rack_force(st, &m)
    }

    /// Both kingpins' friction reflected to the rack through the steer curve (N, + steers left): it reaches the
    /// rack through the tie rods, where the rack friction does not.
    pub fn kingpin_friction_at_rack(&self, rack: f64, rack_rate: f64, st: &EffectState, h: f64) -> f64 {
        let k = &self.p.effects.kingpin_friction;
        let a = k.active();
        if a == 0.0 {
            return 0.0;
        }
        k.at_rack(a, &st.kingpin_friction, &self.p.steering, rack, rack_rate, h)
    }

    /// Kingpin inertia of both front wheels reflected to the rack through the steer curve (kg).
    pub fn kingpin_inertia_at_rack(&self, rack: f64) -> f64 {
        let p = &self.p.steering;
        [1.0, -1.0].iter().map(|&side| p.kingpin_inertia * p.wheel_angle(rack, side).1.powi(2)).sum()
    }

    /// The K&C force hysteresis after a step that ended with the carrier-frame contact forces `held` (fx, fy, mz
    /// per corner, as the compliance holds them).
    pub fn update_kc_force(&self, held: &[[f64; 3]; 4], st: &mut EffectState) {
        let kc = &self.p.effects.kc_hysteresis;
        let a = kc.active();
        if a == 0.0 {
            return;
        }
        for (i, c) in Corner::ALL.into_iter().enumerate() {
            kc.update_force(a, &mut st.kc_hysteresis, i, [-c.side() * held[i][1], held[i][0]]);
        }
    }

    /// The effects' memory after a step that ended in state `x` (closed-form updates, see `model::effects`).
    pub fn update_effects(&self, x: &[f64], inp: &Inputs, h: f64, st: &mut EffectState) {
        use layout::*;
        let e = &self.p.effects;
        for (i, c) in Corner::ALL.into_iter().enumerate() {
            self.bench_update(c, x[corner(i, TRAVEL)], x[corner(i, TRAVEL_RATE)], h, st);
        }
        let a = e.kc_hysteresis.active();
        if a != 0.0 {
            for i in 0..4 {
                e.kc_hysteresis.update_travel(a, &mut st.kc_hysteresis, i, x[corner(i, TRAVEL)]);
            }
        }
        if e.carcass.active() != 0.0 {
            for i in 0..4 {
                let xr: [f64; 12] = std::array::from_fn(|k| x[ring(i, k)]);
                self.rings[i].update_hysteresis(&xr, &mut st.carcass[i]);
            }
        }
        let (sw, sw_rate) = match self.steering_input {
            SteeringInput::Angle => (inp.steer, inp.steer_rate),
            SteeringInput::Torque => (x[SW_ANGLE], x[SW_RATE]),
        };
        self.update_steering_effects([x[RACK], x[RACK_RATE], sw, sw_rate], x[VEL], h, st);
    }

    /// The steering effects' memory after a step that ended at rack travel and rate, steering-wheel angle and
    /// rate `s`, vehicle speed `speed` (m/s): kingpin-friction bristles, rack-friction bristle, assist torque
    /// (motor lag).
    pub fn update_steering_effects(&self, s: [f64; 4], speed: f64, h: f64, st: &mut EffectState) {
        let p = &self.p.steering;
        let [rack, rack_rate, sw, sw_rate] = s;
        let torsion_bar = p.torsion_bar_torque(sw, sw_rate, rack, rack_rate, self.p.effects.steering_freeplay.active());
        self.p.effects.after_steering_step(st, &RackMotion { rack, rate: rack_rate, steering: p, step: h, torsion_bar, speed });
    }

    /// The tyre forces to hold for compliance: carrier-frame Fx, Fy and Mz at the contact patch.
    pub fn held_forces(ev: &Eval) -> [[f64; 3]; 4] {
        ev.corners.map(|c| [c.contact.forces.fx, c.contact.forces.fy, c.contact.forces.mz])
    }

    pub fn tire(&self, c: Corner) -> &MagicFormula {
        &self.tires[c.index()]
    }

    pub fn spring(&self, c: Corner) -> &Spring {
        &self.springs[c.index()]
    }

    pub fn damper(&self, c: Corner) -> &Damper {
        &self.dampers[c.index()]
    }
}

pub(crate) fn sample_road(road: &dyn Road, x: f64, y: f64) -> RoadSample {
    // Central differences over ±1 cm for the height gradient (used only for ḣ in the tyre damping).
    let d = 0.01;
    let h = road.height(x, y);
    let gx = (road.height(x + d, y) - road.height(x - d, y)) / (2.0 * d);
    let gy = (road.height(x, y + d) - road.height(x, y - d)) / (2.0 * d);
    RoadSample { height: h, grad: [gx, gy], tilt: [0.0, 0.0] }
}

/// Deflections a static solution searches, as a share of the unloaded radius.
const STATIC_DEFLECTION_RANGE: f64 = 0.5;

/// Static tyre deflection under a load, by bisection on the tyre's vertical characteristic.
pub fn static_deflection(tire: &MagicFormula, load: f64) -> f64 {
    let (mut lo, mut hi) = (0.0, STATIC_DEFLECTION_RANGE * tire.unloaded_radius());
    for _ in 0..100 {
        let mid = 0.5 * (lo + hi);
        if tire.vertical_force(mid, 0.0) < load {
            lo = mid
        } else {
            hi = mid
        }
    }
    0.5 * (lo + hi)
}
