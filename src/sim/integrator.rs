//! Fixed-step explicit Runge–Kutta methods of order 2, 3 and 4. Fixed steps keep the FMU's internal sub-step
//! independent of the communication step and make results bit-identical between the native run and the FMU
//! (and smooth in the parameters for finite-difference Jacobians).
//!
//! The vehicle runs the third-order method by default: at its 2.5 ms step the wheel loads change by less than
//! 0.25 % of their range against a quarter step on every built-in manoeuvre, and three evaluations per step
//! cost a quarter less than four. That needs the inputs to vary within the step as they do in time
//! ([`crate::sim::assembly::InputRamp`]): held over each step they make the error first order in h.
//! The stability bounds below decide the largest step for stiff elements (`VehicleModel::new` divides the step
//! until every enabled element is inside them).

use crate::params::RelationError;

/// An explicit Runge–Kutta method, by its order (= its number of stages here).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Method {
    /// Explicit midpoint rule (order 2).
    Midpoint,
    /// Kutta's third-order method.
    Kutta3,
    /// The classical fourth-order method.
    Classical4,
}

impl Method {
    /// The method of `solver.order`; the error's key is relative to the `solver` group.
    pub fn from_order(order: f64) -> Result<Method, RelationError> {
        if order == 2.0 {
            Ok(Method::Midpoint)
        } else if order == 3.0 {
            Ok(Method::Kutta3)
        } else if order == 4.0 {
            Ok(Method::Classical4)
        } else {
            Err(RelationError::NotAllowed { key: "order".into(), value: order, allowed: "2 (midpoint), 3 (Kutta) or 4 (classical Runge-Kutta)" })
        }
    }

    pub fn stages(self) -> usize {
        match self {
            Method::Midpoint => 2,
            Method::Kutta3 => 3,
            Method::Classical4 => 4,
        }
    }

    /// Largest ω h for which an undamped oscillation e^{iωt} is not amplified (|R(iωh)| ≤ 1): 0 for the
    /// midpoint rule (it amplifies every undamped oscillation, by (ωh)⁴/8 per step), √3 for RK3, 2√2 for RK4
    /// (Hairer & Wanner, Solving ODEs II, §IV.2).
    pub fn imaginary_axis_bound(self) -> f64 {
        match self {
            Method::Midpoint => 0.0,
            Method::Kutta3 => 3f64.sqrt(),
            Method::Classical4 => 2.0 * 2f64.sqrt(),
        }
    }

    /// Largest h|λ| for which a decaying mode e^{λt}, λ < 0 real, stays stable: 2 (midpoint), 2.51 (RK3),
    /// 2.785 (RK4).
    pub fn real_axis_bound(self) -> f64 {
        match self {
            Method::Midpoint => 2.0,
            Method::Kutta3 => 2.512,
            Method::Classical4 => 2.785,
        }
    }

    /// Where stage `s` sits in the step, as a fraction of h (the tableau's c).
    pub fn stage_fraction(self, s: usize) -> f64 {
        self.tableau().0[s]
    }

    /// Butcher tableau: (c, a, b) with a lower triangular.
    fn tableau(self) -> (&'static [f64], &'static [&'static [f64]], &'static [f64]) {
        match self {
            Method::Midpoint => (&[0.0, 0.5], &[&[], &[0.5]], &[0.0, 1.0]),
            Method::Kutta3 => (&[0.0, 0.5, 1.0], &[&[], &[0.5], &[-1.0, 2.0]], &[1.0 / 6.0, 2.0 / 3.0, 1.0 / 6.0]),
            Method::Classical4 => (&[0.0, 0.5, 0.5, 1.0], &[&[], &[0.5], &[0.0, 0.5], &[0.0, 0.0, 1.0]], &[1.0 / 6.0, 1.0 / 3.0, 1.0 / 3.0, 1.0 / 6.0]),
        }
    }
}

/// Work arrays for one step of an n-state system.
#[derive(Debug, Clone)]
pub struct ExplicitRk {
    method: Method,
    k: Vec<Vec<f64>>,
    tmp: Vec<f64>,
    /// States `active..` are known to stay constant (zero derivatives): not updated.
    active: usize,
}

impl ExplicitRk {
    pub fn new(n: usize, method: Method) -> Self {
        Self { method, k: vec![vec![0.0; n]; method.stages()], tmp: vec![0.0; n], active: n }
    }

    /// Declares the states from `active` on constant (their derivatives are zero by construction, e.g. the
    /// ring carcass states of a rigid tyre): the stage updates skip them.
    pub fn with_active(mut self, active: usize) -> Self {
        self.active = active.min(self.tmp.len());
        self
    }

    /// The classical fourth-order method (rigs and tests that integrate small systems).
    pub fn rk4(n: usize) -> Self {
        Self::new(n, Method::Classical4)
    }

    pub fn method(&self) -> Method {
        self.method
    }

    /// Advances `x` by `h`; `f(stage, x, dx)` evaluates the derivatives (stage 0 first, at `x` itself, so the
    /// caller can keep by-products of the first stage).
    pub fn step(&mut self, x: &mut [f64], h: f64, f: impl FnMut(usize, &[f64], &mut [f64])) {
        self.step_from(x, h, None, f)
    }

    /// As [`ExplicitRk::step`], with the derivatives at `x` already known (`first`): stage 0 is not evaluated.
    pub fn step_from(&mut self, x: &mut [f64], h: f64, first: Option<&[f64]>, mut f: impl FnMut(usize, &[f64], &mut [f64])) {
        let (_c, a, b) = self.method.tableau();
        let n = self.active.min(x.len());
        match first {
            Some(k0) => self.k[0].copy_from_slice(k0),
            None => f(0, x, &mut self.k[0]),
        }
        for (s, row) in a.iter().enumerate().skip(1) {
            self.tmp.copy_from_slice(x);
            for (kj, &aij) in self.k.iter().zip(row.iter()) {
                if aij != 0.0 {
                    self.tmp[..n].iter_mut().zip(&kj[..n]).for_each(|(t, k)| *t += h * aij * k);
                }
            }
            f(s, &self.tmp, &mut self.k[s]);
        }
        for (kj, &bj) in self.k.iter().zip(b.iter()) {
            if bj != 0.0 {
                x[..n].iter_mut().zip(&kj[..n]).for_each(|(xj, k)| *xj += h * bj * k);
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Error after one period of x'' = −x with n steps.
    fn period_error(method: Method, n: usize) -> f64 {
        let h = 2.0 * std::f64::consts::PI / n as f64;
        let mut x = [1.0, 0.0];
        let mut rk = ExplicitRk::new(2, method);
        for _ in 0..n {
            rk.step(&mut x, h, |_, x, d| {
                d[0] = x[1];
                d[1] = -x[0];
            });
        }
        ((x[0] - 1.0).powi(2) + x[1].powi(2)).sqrt()
    }

    #[test]
    fn each_method_converges_with_its_order() {
        for (m, order) in [(Method::Midpoint, 2), (Method::Kutta3, 3), (Method::Classical4, 4)] {
            let ratio = period_error(m, 200) / period_error(m, 400);
            let expected = 2f64.powi(order);
            assert!((ratio / expected - 1.0).abs() < 0.1, "{m:?}: ratio {ratio}, expected {expected}");
        }
    }

    #[test]
    fn imaginary_axis_bound_separates_growth_from_decay() {
        // |R(iωh)| for x' = iωx over one step, as a 2-state real system: amplitude after many steps.
        let amplitude = |m: Method, wh: f64| {
            let mut x = [1.0, 0.0];
            let mut rk = ExplicitRk::new(2, m);
            for _ in 0..2000 {
                rk.step(&mut x, wh, |_, x, d| {
                    d[0] = x[1];
                    d[1] = -x[0];
                });
            }
            (x[0] * x[0] + x[1] * x[1]).sqrt()
        };
        for m in [Method::Kutta3, Method::Classical4] {
            let b = m.imaginary_axis_bound();
            assert!(amplitude(m, 0.98 * b) < 1.0, "{m:?} decays inside its bound");
            assert!(amplitude(m, 1.02 * b) > 1.0, "{m:?} grows outside its bound");
        }
        assert!(amplitude(Method::Midpoint, 0.3) > 1.0, "the midpoint rule amplifies undamped oscillations");
        // x' = −x with h = bound(1 ± 2 %): the solution decays inside the real-axis bound and grows outside.
        let decay = |m: Method, h: f64| {
            let mut x = [1.0];
            let mut rk = ExplicitRk::new(1, m);
            for _ in 0..2000 {
                rk.step(&mut x, h, |_, x, d| d[0] = -x[0]);
            }
            x[0].abs()
        };
        for m in [Method::Midpoint, Method::Kutta3, Method::Classical4] {
            let b = m.real_axis_bound();
            assert!(decay(m, 0.98 * b) < 1.0 && decay(m, 1.02 * b) > 1.0, "{m:?}");
        }
    }

    #[test]
    fn order_parameter_maps_to_methods_and_rejects_others() {
        assert_eq!(Method::from_order(3.0).unwrap(), Method::Kutta3);
        let e = Method::from_order(5.0).unwrap_err().within("solver");
        assert!(matches!(&e, RelationError::NotAllowed { key, value, .. } if key == "solver.order" && *value == 5.0), "{e}");
    }
}
