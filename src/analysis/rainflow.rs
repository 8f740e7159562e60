//! Rainflow counting (ASTM E1049-85 §5.4.4, three-point method) and Basquin/Miner pseudo-damage
//! (docs/physics.md §8; docs/diagnosis.md §4). The residue left at the end is counted as half cycles, as the PyPI
//! `rainflow` package does (the test compares against it).
//!   D = Σ n_i · R_i^k   (R range, k the Basquin exponent, 5 by default; no S-N constant: a ratio is compared).

/// Turning points (local extrema) of a signal, with the first and last samples.
pub fn reversals(x: &[f64]) -> Vec<f64> {
    let mut out: Vec<f64> = Vec::new();
    for &v in x {
        match out.len() {
            0 => out.push(v),
            1 => {
                if v != out[0] {
                    out.push(v)
                }
            }
            _ => {
                let n = out.len();
                let (a, b) = (out[n - 2], out[n - 1]);
                if (b - a) * (v - b) > 0.0 {
                    out[n - 1] = v; // still going the same way
                } else if v != b {
                    out.push(v);
                }
            }
        }
    }
    out
}

/// (range, count) pairs: full cycles count 1, residue half cycles 0.5.
pub fn count_cycles(x: &[f64]) -> Vec<(f64, f64)> {
    let mut stack: Vec<f64> = Vec::new();
    let mut cycles = Vec::new();
    for p in reversals(x) {
        stack.push(p);
        while stack.len() >= 3 {
            let n = stack.len();
            let (x0, x1, x2) = (stack[n - 3], stack[n - 2], stack[n - 1]);
            let r_new = (x2 - x1).abs();
            let r_old = (x1 - x0).abs();
            if r_new < r_old {
                break;
            }
            if n == 3 {
                // The range includes the starting point: half cycle, drop the start.
                cycles.push((r_old, 0.5));
                stack.remove(0);
            } else {
                cycles.push((r_old, 1.0));
                stack.remove(n - 3);
                stack.remove(n - 3);
            }
        }
    }
    for w in stack.windows(2) {
        cycles.push(((w[1] - w[0]).abs(), 0.5));
    }
    cycles
}

/// Pseudo-damage Σ n R^k.
pub fn pseudo_damage(x: &[f64], k: f64) -> f64 {
    count_cycles(x).iter().map(|(r, n)| n * r.powf(k)).sum()
}

#[cfg(test)]
mod tests {
    use super::*;
    #[test]
    fn astm_example_counts() {
        // ASTM E1049-85 Fig. 6 example: -2 1 -3 5 -1 3 -4 4 -2 gives ranges 3 (0.5), 4 (1.5), 6 (0.5), 8 (1.0), 9 (0.5).
        let x = [-2.0, 1.0, -3.0, 5.0, -1.0, 3.0, -4.0, 4.0, -2.0];
        let mut hist = std::collections::BTreeMap::new();
        for (r, n) in count_cycles(&x) {
            *hist.entry((r * 10.0) as i64).or_insert(0.0) += n;
        }
        let want = [(30, 0.5), (40, 1.5), (60, 0.5), (80, 1.0), (90, 0.5)];
        let got: Vec<(i64, f64)> = hist.into_iter().collect();
        assert_eq!(got, want.to_vec());
    }
}
