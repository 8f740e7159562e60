//! One-dimensional lookup tables: linear interpolation inside, linear extrapolation with the end slopes outside
//! (so a characteristic measured over a finite range continues smoothly instead of clamping).

/// Why a pair of abscissae and ordinates is not a table.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum TableError {
    #[error("{abscissae} abscissae but {ordinates} ordinates")]
    Lengths { abscissae: usize, ordinates: usize },
    #[error("a table needs at least two points, this one has {points}")]
    TooFewPoints { points: usize },
    /// `point` counts from 1.
    #[error("abscissae must rise strictly (point {point} = {value} is not above {previous})")]
    NotRising { point: usize, value: f64, previous: f64 },
}

#[derive(Debug, Clone, PartialEq)]
pub struct Table1 {
    x: Vec<f64>,
    y: Vec<f64>,
}

impl Table1 {
    /// Needs at least two points with strictly rising abscissae.
    pub fn new(x: &[f64], y: &[f64]) -> Result<Self, TableError> {
        if x.len() != y.len() {
            return Err(TableError::Lengths { abscissae: x.len(), ordinates: y.len() });
        }
        if x.len() < 2 {
            return Err(TableError::TooFewPoints { points: x.len() });
        }
        if let Some(i) = x.windows(2).position(|w| !(w[1] > w[0])) {
            return Err(TableError::NotRising { point: i + 2, value: x[i + 1], previous: x[i] });
        }
        Ok(Self { x: x.to_vec(), y: y.to_vec() })
    }

    pub fn eval(&self, x: f64) -> f64 {
        let i = self.segment(x);
        let (x0, x1, y0, y1) = (self.x[i], self.x[i + 1], self.y[i], self.y[i + 1]);
        y0 + (y1 - y0) * (x - x0) / (x1 - x0)
    }

    /// The slope dy/dx of the segment `x` lies on (the end segments' beyond the table).
    pub fn slope(&self, x: f64) -> f64 {
        let i = self.segment(x);
        (self.y[i + 1] - self.y[i]) / (self.x[i + 1] - self.x[i])
    }

    /// Index of the segment `x` lies on: binary search (tables are short, so this is a few comparisons).
    fn segment(&self, x: f64) -> usize {
        match self.x.partition_point(|&xi| xi <= x) {
            0 => 0,
            k if k >= self.x.len() => self.x.len() - 2,
            k => k - 1,
        }
    }

    /// Whether the ordinates never fall (the table is a non-decreasing function).
    pub fn is_non_decreasing(&self) -> bool {
        self.y.windows(2).all(|w| w[1] >= w[0])
    }

    /// The x where y(x) + β·x = r, for a non-decreasing table and β > 0 (the left side then rises strictly, so
    /// the root is unique). Exact: the segment is found from the breakpoints, then solved linearly (the end
    /// segments extend with their slopes, as `eval` does).
    pub fn solve_plus_linear(&self, beta: f64, r: f64) -> f64 {
        let phi = |k: usize| self.y[k] + beta * self.x[k];
        let n = self.x.len();
        // First breakpoint above r: the root lies in the segment before it (left of the table: the first one,
        // right of it: the last one).
        let i = match (0..n).position(|k| phi(k) > r) {
            Some(0) => 0,
            Some(k) => k - 1,
            None => n - 2,
        };
        let slope = (self.y[i + 1] - self.y[i]) / (self.x[i + 1] - self.x[i]);
        self.x[i] + (r - phi(i)) / (slope + beta)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    #[test]
    fn interpolates_and_extrapolates_linearly() {
        let t = Table1::new(&[0.0, 1.0, 3.0], &[0.0, 2.0, 3.0]).unwrap();
        assert_eq!(t.eval(0.5), 1.0);
        assert_eq!(t.eval(2.0), 2.5);
        assert_eq!(t.eval(5.0), 4.0);
        assert_eq!(t.eval(-1.0), -2.0);
        assert_eq!(Table1::new(&[0.0, 0.0], &[1.0, 2.0]), Err(TableError::NotRising { point: 2, value: 0.0, previous: 0.0 }));
        assert_eq!(Table1::new(&[0.0], &[1.0]), Err(TableError::TooFewPoints { points: 1 }));
    }

    #[test]
    fn solves_table_plus_line_on_every_segment_and_beyond() {
        let t = Table1::new(&[-1.0, 0.0, 0.5, 2.0], &[-3.0, 0.0, 0.2, 0.2]).unwrap();
        assert!(t.is_non_decreasing());
        for x in [-2.5, -1.0, -0.3, 0.0, 0.25, 0.5, 1.2, 2.0, 4.0] {
            let beta = 0.7;
            let r = t.eval(x) + beta * x;
            assert!((t.solve_plus_linear(beta, r) - x).abs() < 1e-12, "x = {x}");
        }
        assert!(!Table1::new(&[0.0, 1.0], &[1.0, 0.0]).unwrap().is_non_decreasing());
    }
}
