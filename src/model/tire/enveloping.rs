//! Effective road by tandem elliptical cams (MF-Swift; Schmeitz, Besselink & Jansen, VSD 42 (2004); docs/physics.md
//! §2.4): instead of the road height under the wheel centre, the tyre feels the height and slope of the surface
//! that two cams sliding over the profile trace, so short obstacles load the wheel earlier, longer and less
//! sharply, as the enveloping tread does.
//!
//! Cam contour above its lowest point at horizontal offset ξ (|ξ| ≤ a_e): z_c(ξ) = b_e (1 − (1 − |ξ/a_e|^{c_e})^{1/c_e}),
//! from (ξ/a_e)^{c_e} + ((b_e − z)/b_e)^{c_e} = 1. A cam centred at s along the wheel's heading rests at
//!   w(s) = max_{|ξ| ≤ a_e} [h(s + ξ) − z_c(ξ)]                    (sampled at `SAMPLES` offsets),
//! the two cams sit at s = x ± l_s, l_s = shift · a with a = √(2 R0 ρ_static) the static half contact length,
//! and the effective road is  w_eff = (w(x + l_s) + w(x − l_s))/2,  tan β = (w(x + l_s) − w(x − l_s))/(2 l_s)
//! along the heading; the contact normal tilts by β (so an obstacle pushes the wheel back as well as up).
//! Parameters (tyre-file names in brackets): a_e = length·R0 [ELLIPS_LENGTH], b_e = height·R0 [ELLIPS_HEIGHT],
//! c_e = order [ELLIPS_ORDER], shift [ELLIPS_SHIFT]; defaults are the MF-Swift typical values (1, 1, 1.8, 0.8).
//! Limits: one cam row along the heading (no ELLIPS_NWIDTH, so no lateral enveloping or camber on a ridge); the
//! max is taken on a grid of `SAMPLES` offsets refined around the best one (a second, separate maximum narrower
//! than the spacing a_e/30 can be missed); fixed contact length; the effective rolling-radius variation over
//! obstacles is not modelled. Cost: about 2 × 85 road heights per wheel and evaluation, so only when switched on.

use crate::model::road::Road;
use crate::model::tire::contact::RoadSample;
use crate::params;

params! {
    /// Effective road: tandem elliptical cams.
    pub struct EnvelopingParams {
        enabled: bool = false => flag("", 0.0, 1.0, "feel the road through tandem elliptical cams instead of the point under the wheel centre"),
        length: f64 = 1.0 => real("-", 0.1, 2.0, "cam half-length a_e over the unloaded radius (ELLIPS_LENGTH)"),
        height: f64 = 1.0 => real("-", 0.1, 2.0, "cam half-height b_e over the unloaded radius (ELLIPS_HEIGHT)"),
        order: f64 = 1.8 => real("-", 1.0, 10.0, "cam contour exponent c_e (ELLIPS_ORDER)"),
        shift: f64 = 0.8 => real("-", 0.0, 2.0, "half cam spacing l_s over the static half contact length (ELLIPS_SHIFT)"),
    }
}

/// Offsets sampled per cam (odd, so ξ = 0 is one of them).
pub const SAMPLES: usize = 61;

/// The cams of one tyre (radius `r0`, static deflection `rho_static`).
#[derive(Debug, Clone, Copy)]
pub struct Cams {
    a_e: f64,
    b_e: f64,
    c_e: f64,
    l_s: f64,
    /// The contour at the grid offsets (two `powf` each, computed once).
    grid: [f64; SAMPLES],
}

impl Cams {
    pub fn new(p: &EnvelopingParams, r0: f64, rho_static: f64) -> Self {
        let a = (2.0 * r0 * rho_static.max(0.0)).sqrt();
        let mut c = Cams { a_e: p.length * r0, b_e: p.height * r0, c_e: p.order, l_s: p.shift * a, grid: [0.0; SAMPLES] };
        c.grid = std::array::from_fn(|k| c.contour(c.offset(k)));
        c
    }

    fn spacing(&self) -> f64 {
        2.0 * self.a_e / (SAMPLES - 1) as f64
    }

    fn offset(&self, k: usize) -> f64 {
        -self.a_e + k as f64 * self.spacing()
    }

    /// Cam contour height above its lowest point at offset ξ (m).
    pub fn contour(&self, xi: f64) -> f64 {
        let u = (xi / self.a_e).abs().min(1.0);
        self.b_e * (1.0 - (1.0 - u.powf(self.c_e)).powf(1.0 / self.c_e))
    }

    /// Height at which a cam centred at (x, y) rests on the road, sliding along the unit heading `dir`: the
    /// best of the grid, refined by a golden-section search between the best point's neighbours (so a step
    /// edge between two grid points is met to ~1 % of the spacing).
    fn rest(&self, road: &dyn Road, x: f64, y: f64, dir: [f64; 2]) -> f64 {
        let height = |xi: f64| road.height(x + xi * dir[0], y + xi * dir[1]);
        let gap = |xi: f64| height(xi) - self.contour(xi);
        let spacing = self.spacing();
        let (mut best_xi, mut best) = (0.0, f64::NEG_INFINITY);
        for k in 0..SAMPLES {
            let xi = self.offset(k);
            let g = height(xi) - self.grid[k];
            if g > best {
                (best_xi, best) = (xi, g);
            }
        }
        let (mut lo, mut hi) = ((best_xi - spacing).max(-self.a_e), (best_xi + spacing).min(self.a_e));
        let r = 0.5 * (5f64.sqrt() - 1.0);
        for _ in 0..10 {
            let (m1, m2) = (hi - r * (hi - lo), lo + r * (hi - lo));
            let (g1, g2) = (gap(m1), gap(m2));
            best = best.max(g1).max(g2);
            if g1 > g2 {
                hi = m2
            } else {
                lo = m1
            }
        }
        best
    }

    /// Effective height under (x, y) and its gradient along the horizontal heading `heading` (not necessarily
    /// unit); the gradient also tilts the contact normal.
    pub fn effective(&self, road: &dyn Road, x: f64, y: f64, heading: [f64; 2]) -> RoadSample {
        let n = heading[0].hypot(heading[1]);
        let dir = if n > 1e-9 { [heading[0] / n, heading[1] / n] } else { [1.0, 0.0] };
        let front = self.rest(road, x + self.l_s * dir[0], y + self.l_s * dir[1], dir);
        let rear = self.rest(road, x - self.l_s * dir[0], y - self.l_s * dir[1], dir);
        let slope = if self.l_s > 0.0 { (front - rear) / (2.0 * self.l_s) } else { 0.0 };
        let grad = [slope * dir[0], slope * dir[1]];
        RoadSample { height: 0.5 * (front + rear), grad, tilt: grad }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    struct Ramp(f64);
    impl Road for Ramp {
        fn height(&self, x: f64, _: f64) -> f64 {
            self.0 * x
        }
    }
    struct Step(f64);
    impl Road for Step {
        fn height(&self, x: f64, _: f64) -> f64 {
            if x >= 0.0 {
                self.0
            } else {
                0.0
            }
        }
    }

    fn cams() -> Cams {
        Cams::new(&EnvelopingParams::default(), 0.3, 0.02)
    }

    #[test]
    fn flat_and_ramp_roads_are_felt_as_they_are() {
        let c = cams();
        let flat = c.effective(&Ramp(0.0), 1.0, 0.0, [1.0, 0.0]);
        assert_eq!((flat.height, flat.tilt), (0.0, [0.0, 0.0]));
        // A constant slope: both cams rest the same small offset above the ramp, the slope comes out exactly.
        let r = c.effective(&Ramp(0.05), 1.0, 0.0, [1.0, 0.0]);
        assert!((r.tilt[0] - 0.05).abs() < 1e-12 && r.tilt[1].abs() < 1e-15, "{:?}", r.tilt);
        assert!(r.height >= 0.05 && r.height < 0.05 + 0.01);
        // Heading along −x sees the same surface: the gradient in world axes is unchanged.
        let back = c.effective(&Ramp(0.05), 1.0, 0.0, [-2.0, 0.0]);
        assert!((back.tilt[0] - 0.05).abs() < 1e-12);
    }

    #[test]
    fn a_step_is_met_by_the_front_cam_contour_first() {
        // Step of H at x = 0: a cam centred at s < 0 rests at max(0, H − z_c(−s)) (its contour touching the edge),
        // at H once its centre is past the edge; w_eff is the mean of the two cams at x ± l_s.
        let c = cams();
        let h = 0.02;
        let rest = |s: f64| if s >= 0.0 { h } else { (h - c.contour(-s)).max(0.0) };
        for x in [-0.3, -0.2, -0.15, -0.1, -0.05, 0.0, 0.05, 0.2] {
            let e = c.effective(&Step(h), x, 0.0, [1.0, 0.0]);
            let expected = 0.5 * (rest(x + c.l_s) + rest(x - c.l_s));
            assert!((e.height - expected).abs() < 2e-5, "x {x}: {} vs {expected}", e.height);
        }
        // Felt well before the wheel centre reaches the edge, and rising smoothly: not the point contact's jump.
        assert!(c.effective(&Step(h), -0.12, 0.0, [1.0, 0.0]).height > 0.0);
    }
}
