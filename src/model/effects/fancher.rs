//! Fancher hysteresis (Fancher, Ervin, MacAdam, Winkler, SAE 800905, 1980; docs/physics.md §3.3; thesis ch. 5):
//! a characteristic y(x) between an upper (loading, x rising) and a lower (unloading) envelope, with an
//! exponential transition of length β after each reversal:
//!   y_i = y_env,i + (y_{i−1} − y_env,{i−1})·exp(−|x_i − x_{i−1}|/β),  y_env = upper if x rises, lower if it falls,
//! equivalently dy/dx = dy_env/dx + sgn(ẋ)(y_env − y)/β. Rate-independent. The envelopes here are
//! y_mid(x) ± h(x)/2 with y_mid and h polynomials in x (h ≥ 0). The same recursion serves the K&C effect
//! (toe, camber, wheel-centre displacement against travel) and the one-shot identification.

/// Envelopes as polynomials: y_mid(x) = Σ m_k x^k, h(x) = Σ h_k x^k (loop height).
#[derive(Debug, Clone, PartialEq)]
pub struct Envelopes {
    pub mid: Vec<f64>,
    pub height: Vec<f64>,
}

fn poly(c: &[f64], x: f64) -> f64 {
    c.iter().rev().fold(0.0, |acc, k| acc * x + k)
}

impl Envelopes {
    pub fn upper(&self, x: f64) -> f64 {
        poly(&self.mid, x) + 0.5 * poly(&self.height, x).max(0.0)
    }
    pub fn lower(&self, x: f64) -> f64 {
        poly(&self.mid, x) - 0.5 * poly(&self.height, x).max(0.0)
    }
    pub fn envelope(&self, x: f64, rising: bool) -> f64 {
        if rising {
            self.upper(x)
        } else {
            self.lower(x)
        }
    }
}

/// One step of the recursion: the new value at x_new from (x_old, y_old) and the direction of travel.
/// Holding still (x_new == x_old) keeps y. `rising` is remembered by the caller (the last direction).
pub fn step(env: &Envelopes, beta: f64, x_old: f64, y_old: f64, x_new: f64, rising: bool) -> f64 {
    let dx = x_new - x_old;
    if dx == 0.0 {
        return y_old;
    }
    let decay = (-dx.abs() / beta).exp();
    env.envelope(x_new, rising) + (y_old - env.envelope(x_old, rising)) * decay
}

/// The whole loop along a sampled path x, starting on the midline.
pub fn run(env: &Envelopes, beta: f64, x: &[f64]) -> Vec<f64> {
    let mut y = Vec::with_capacity(x.len());
    let Some(&x0) = x.first() else { return y };
    let mut prev = (x0, poly(&env.mid, x0));
    let mut rising = true;
    y.push(prev.1);
    for &xi in &x[1..] {
        if xi != prev.0 {
            rising = xi > prev.0;
        }
        let yi = step(env, beta, prev.0, prev.1, xi, rising);
        y.push(yi);
        prev = (xi, yi);
    }
    y
}

#[cfg(test)]
mod tests {
    use super::*;
    #[test]
    fn returns_to_the_envelope_over_a_few_beta() {
        let env = Envelopes { mid: vec![0.0, 1.0], height: vec![0.2] };
        let beta = 0.01;
        // Rise to 0.1, reverse and fall: after 3β the gap to the lower envelope is e^-3 of the loop height.
        let mut x: Vec<f64> = (0..=100).map(|k| k as f64 * 0.001).collect();
        x.extend((1..=100).map(|k| 0.1 - k as f64 * 0.001));
        let y = run(&env, beta, &x);
        let top = 100;
        assert!((y[top] - env.upper(0.1)).abs() < 1e-3 * 0.2, "on the upper envelope at the reversal");
        let k3 = top + 30; // 3β further down
        let gap = (y[k3] - env.lower(x[k3])) / 0.2;
        assert!((gap - (-3.0f64).exp()).abs() < 0.01, "{gap}");
    }
}
