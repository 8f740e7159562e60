//! The state a run starts from: the car in static equilibrium on the road, at rest or rolling straight.
//!
//! `VehicleModel::initial_state` puts the wheels at their design positions under the lever-rule loads. The K&C
//! curves, the tyres' load-dependent radii, the compliance under the tyre forces and the kingpin geometry move
//! that slightly, so a car released there settles for a second (the rear loads by about 13 N) and the wheel
//! centres' fore-aft motion while it settles deflects the tyres, which then push the parked car about. Here the
//! positional states whose accelerations must vanish at rest are solved by Newton's method on a central-difference
//! Jacobian:
//! - unknowns: the body's height, roll and pitch (its velocity kept along the road); the four travels; the rack (and the steering wheel when it is
//!   torque-driven); with the `carcass` effect on, each ring's six deflections; rolling, each wheel's spin and
//!   its tyre's two relaxation deflections (steady free rolling: the slip that balances the rolling resistance);
//! - residuals: the accelerations of the same coordinates (body vertical, roll and pitch in body axes), the
//!   spins' accelerations and the deflections' rates;
//! - the tyre forces the compliance holds (`Discrete::held`) are unknowns too, with the residual "held minus the
//!   forces the state gives": they move the wheel centres, which change the forces, so solving them with the
//!   rest keeps Newton's convergence quadratic (iterating them around the Newton steps converges only linearly,
//!   and stops short of a symmetric car's mirror image).
//!
//! Fore-aft, lateral and yaw accelerations are not unknowns. At rest the tyres carry no horizontal force (the
//! Magic Formula's shifts fade out below VXLOW, `tire::magic_formula`), so with every other acceleration zero
//! those are zero too; rolling, the car decelerates by its drag and rolling resistance as it would.
//!
//! The solution is taken only when it is closer to equilibrium than the design state (it always is for a car
//! that can stand; one that cannot is left to the plausibility guard).

use crate::model::road::Road;
use crate::sim::assembly::{layout, Discrete, Eval, Inputs, SteeringInput, VehicleModel};
use nalgebra::{DMatrix, DVector, UnitQuaternion, Vector3};

/// Largest acceleration left (m/s², rad/s²): near what double precision resolves in forces of kilonewtons on
/// masses of tens of kilograms, so the solution keeps a symmetric car's left and right mirror images of each other
/// and a parked car's loads within 1e-9 N. Newton stops earlier where rounding in the residual is larger (a full
/// step that no longer halves it: the ring carcass's stiff modes leave a few 1e-12) or at its iteration limit.
const SETTLED: f64 = 1e-12;
const MAX_ITERATIONS: usize = 40;
/// Step of the Jacobian's central differences (m, rad). Central, not forward: at a kink (the carcass's
/// asymmetric branches meet at zero deflection) a forward difference takes the right branch's slope on one side
/// of the car and the left branch's on the other, so Newton's path, and where it ends within rounding, would
/// differ between a symmetric car's left and right wheels.
const PROBE: f64 = 1e-7;
/// Largest move of a position or deflection per Newton step (m, rad): the design state is near the solution, so a
/// longer step means a Jacobian far from linear, and a shorter step is safer.
const MAX_MOVE: f64 = 0.01;
/// Largest move of a wheel's spin per Newton step (rad/s): rolling, the design spin (speed over the unloaded
/// radius) is within a few per cent of the solution.
const MAX_SPIN_MOVE: f64 = 1.0;
/// Largest move of a held force per Newton step (kN): they enter through the compliance, nearly linearly, and the
/// design state's can be some hundred newtons off (a driven wheel's slip at the design spin).
const MAX_HELD_MOVE: f64 = 1.0;
/// Held forces are solved in kN (residual, probe and move alike), so that their residual compares with the
/// accelerations: 1e-12 kN is far below what the loads resolve.
const PER_KN: f64 = 1e-3;

/// A coordinate of the static solution and where its acceleration is in the derivatives.
#[derive(Debug, Clone, Copy)]
enum Unknown {
    /// A state variable, the derivative that must vanish at `accel` (its acceleration, or its own rate for a
    /// first-order state), and its largest move per Newton step.
    State { at: usize, accel: usize, max_move: f64 },
    /// A small rotation of the body about its own x (roll) or y (pitch) axis.
    Tilt { axis: usize },
    /// A held tyre force (`Discrete::held[corner][k]`, in kN).
    Held { corner: usize, k: usize },
}

impl Unknown {
    /// What must vanish: a derivative of the state, or for a held force its mismatch with the forces the state
    /// gives (`held_forces`, from the same evaluation).
    fn residual(self, dx: &[f64], disc: &Discrete, forces: &[[f64; 3]; 4]) -> f64 {
        match self {
            Unknown::State { accel, .. } => dx[accel],
            Unknown::Tilt { axis } => dx[layout::OMEGA + axis],
            Unknown::Held { corner, k } => (disc.held[corner][k] - forces[corner][k]) * PER_KN,
        }
    }

    fn max_move(self) -> f64 {
        match self {
            Unknown::State { max_move, .. } => max_move,
            Unknown::Held { .. } => MAX_HELD_MOVE,
            Unknown::Tilt { .. } => MAX_MOVE,
        }
    }

    fn shift(self, x: &mut [f64], disc: &mut Discrete, by: f64) {
        match self {
            Unknown::State { at, .. } => x[at] += by,
            Unknown::Held { corner, k } => disc.held[corner][k] += by / PER_KN,
            Unknown::Tilt { axis } => {
                use layout::{QUAT, VEL};
                let q = crate::model::body::attitude(&x[QUAT..QUAT + 4]);
                let mut about = Vector3::zeros();
                about[axis] = by;
                let turn = UnitQuaternion::from_scaled_axis(about);
                let t = q * turn;
                x[QUAT..QUAT + 4].copy_from_slice(&[t.w, t.i, t.j, t.k]);
                // The velocity stays what it is in the world (along the road), so in body axes it turns back.
                let v = turn.inverse() * Vector3::new(x[VEL], x[VEL + 1], x[VEL + 2]);
                x[VEL..VEL + 3].copy_from_slice(v.as_slice());
            }
        }
    }
}

fn unknowns(model: &VehicleModel, rolling: bool) -> Vec<Unknown> {
    use layout::*;
    let position = |at: usize, accel: usize| Unknown::State { at, accel, max_move: MAX_MOVE };
    let mut u = vec![position(POS + 2, VEL + 2), Unknown::Tilt { axis: 0 }, Unknown::Tilt { axis: 1 }];
    u.extend((0..4).map(|i| position(corner(i, TRAVEL), corner(i, TRAVEL_RATE))));
    if rolling {
        for i in 0..4 {
            let spin = corner(i, SPIN);
            u.push(Unknown::State { at: spin, accel: spin, max_move: MAX_SPIN_MOVE });
            u.extend([RELAX_U, RELAX_V].map(|k| position(corner(i, k), corner(i, k))));
        }
    }
    u.push(position(RACK, RACK_RATE));
    if model.steering_input == SteeringInput::Torque {
        u.push(position(SW_ANGLE, SW_RATE));
    }
    for i in (0..4).filter(|&i| !model.rings[i].is_rigid()) {
        u.extend((0..6).map(|k| position(ring(i, k), ring(i, k + 6))));
    }
    u.extend((0..4).flat_map(|corner| (0..3).map(move |k| Unknown::Held { corner, k })));
    u
}

/// Moves the positional states of `x` and the held tyre forces of `disc` to the static equilibrium on `road`
/// under the inputs `inp`; returns the largest residual left.
pub fn settle(model: &VehicleModel, road: &dyn Road, inp: &Inputs, x: &mut [f64], disc: &mut Discrete) -> f64 {
    let unknowns = unknowns(model, x[layout::VEL] != 0.0);
    let mut dx = vec![0.0; x.len()];
    let mut ev = Eval::default();
    // Start the held forces from those of the given state: Newton then starts near them.
    model.evaluate(x, inp, disc, model.step, road, &mut dx, &mut ev);
    disc.held = VehicleModel::held_forces(&ev);
    let mut residual = |x: &[f64], disc: &Discrete| {
        model.evaluate(x, inp, disc, model.step, road, &mut dx, &mut ev);
        let forces = VehicleModel::held_forces(&ev);
        DVector::from_iterator(unknowns.len(), unknowns.iter().map(|u| u.residual(&dx, disc, &forces)))
    };
    let (design, design_disc) = (x.to_vec(), *disc);
    let mut r = residual(x, disc);
    let at_design = r.amax();
    let mut probe = x.to_vec();
    let mut full_step = false;
    for _ in 0..MAX_ITERATIONS {
        if !(r.amax() > SETTLED) {
            break;
        }
        let mut jacobian = DMatrix::zeros(unknowns.len(), unknowns.len());
        for (k, u) in unknowns.iter().enumerate() {
            let mut at = |by: f64| {
                probe.copy_from_slice(x);
                let mut probe_disc = *disc;
                u.shift(&mut probe, &mut probe_disc, by);
                residual(&probe, &probe_disc)
            };
            let (ahead, behind) = (at(PROBE), at(-PROBE));
            jacobian.set_column(k, &((ahead - behind) / (2.0 * PROBE)));
        }
        let Some(step) = jacobian.lu().solve(&-&r) else { break };
        let scale = unknowns.iter().zip(step.iter()).fold(1.0f64, |s, (u, d)| s.min(u.max_move() / d.abs()));
        probe.copy_from_slice(x);
        let mut probe_disc = *disc;
        for (k, u) in unknowns.iter().enumerate() {
            u.shift(&mut probe, &mut probe_disc, step[k] * scale);
        }
        let next = residual(&probe, &probe_disc);
        // After a full Newton step that did not halve the residual, what is left is rounding in the residual: a
        // further step would only move the state about in its least determined directions.
        if full_step && scale == 1.0 && !(next.amax() < 0.5 * r.amax()) {
            break;
        }
        full_step = scale == 1.0;
        x.copy_from_slice(&probe);
        *disc = probe_disc;
        r = next;
    }
    let left = r.amax();
    if !(left < at_design) {
        x.copy_from_slice(&design);
        *disc = design_disc;
        return at_design;
    }
    left
}
