//! Path geometry for path-following manoeuvres: a centre line resampled to a uniform 0.25 m polyline with heading
//! and curvature, generators for the standard courses, a file reader, and projection of a point onto the path.
//!
//! Generators (x forward, y left, m): `straight` (lane keeping on a straight-ahead run), `circle` (ISO 4138 constant radius, closed), `lane_change` (ISO 3888-1 section
//! lengths 15/30/25/25/15/15 m with half-cosine transitions; the standard fixes cones, not the driven line, so the
//! centre line through the lanes is used), `slalom` (GB/T 6323 cones at a fixed pitch, sine line with |y| =
//! amplitude at the cones, half-cosine entry and exit over pitch/sqrt 2 so the curvature is continuous at the first
//! and last cone). Files: Chrono `ChBezierCurve` text (`n 3` or `n 9` header, then points, or points with
//! in/out control points, e.g. `data/paths/ISO_double_lane_change.txt`), or plain `x y` columns (whitespace or
//! commas, optional header naming `x` and `y`, `#` comments), interpolated with a uniform Catmull-Rom spline.
//! Open paths continue as straight lines beyond their ends; closed paths (circle) wrap.
//! Curvature comes from heading differences over +-0.25 m, so it is smoothed over about 0.5 m.
use super::spec::{LaneChangeSpec, SlalomSpec};
use std::f64::consts::PI;

/// Resampling step (m).
pub const DS: f64 = 0.25;

pub fn wrap_pi(a: f64) -> f64 {
    let mut a = (a + PI) % (2.0 * PI);
    if a < 0.0 {
        a += 2.0 * PI;
    }
    a - PI
}

/// A centre line: points, arc length, heading (rad) and curvature (1/m, + = turning left) at each point.
#[derive(Clone, Debug)]
pub struct PathLine {
    x: Vec<f64>,
    y: Vec<f64>,
    s: Vec<f64>,
    th: Vec<f64>,
    kappa: Vec<f64>,
    closed: bool,
    length: f64,
}

/// Projection of a point on the path.
#[derive(Clone, Copy, Debug)]
pub struct Projection {
    /// Segment index (hint for the next search).
    pub index: usize,
    /// Arc length of the foot point (m); < 0 or > length on the straight extensions of an open path.
    pub s: f64,
    /// Signed lateral distance of the point from the path (m, + = point left of the path).
    pub e: f64,
    /// Path heading at the foot point (rad).
    pub heading: f64,
}

/// A polyline with too few distinct points to be a path.
#[derive(Debug, Clone, Copy, PartialEq, thiserror::Error)]
#[error("a path needs at least {needed} distinct points, got {distinct}")]
pub struct TooFewPoints {
    pub needed: usize,
    pub distinct: usize,
}

impl PathLine {
    /// From points spaced (nearly) uniformly and densely.
    pub fn from_uniform(pts: &[(f64, f64)], closed: bool) -> Result<PathLine, TooFewPoints> {
        let n = pts.len();
        if n < 3 {
            return Err(TooFewPoints { needed: 3, distinct: n });
        }
        let x: Vec<f64> = pts.iter().map(|p| p.0).collect();
        let y: Vec<f64> = pts.iter().map(|p| p.1).collect();
        let mut s = vec![0.0; n];
        for i in 1..n {
            s[i] = s[i - 1] + (x[i] - x[i - 1]).hypot(y[i] - y[i - 1]);
        }
        let length = if closed { s[n - 1] + (x[0] - x[n - 1]).hypot(y[0] - y[n - 1]) } else { s[n - 1] };
        let nb = |i: usize, d: isize| -> usize {
            let j = i as isize + d;
            if closed {
                j.rem_euclid(n as isize) as usize
            } else {
                j.clamp(0, n as isize - 1) as usize
            }
        };
        let th: Vec<f64> = (0..n)
            .map(|i| {
                let (a, b) = (nb(i, -1), nb(i, 1));
                (y[b] - y[a]).atan2(x[b] - x[a])
            })
            .collect();
        let kappa: Vec<f64> = (0..n)
            .map(|i| {
                let (a, b) = (nb(i, -1), nb(i, 1));
                let mut ds = s[b] - s[a];
                if closed && ds <= 0.0 {
                    ds += length;
                }
                if ds > 0.0 {
                    wrap_pi(th[b] - th[a]) / ds
                } else {
                    0.0
                }
            })
            .collect();
        Ok(PathLine { x, y, s, th, kappa, closed, length })
    }

    /// From any open polyline: spline-densified, then resampled to [`DS`].
    pub fn from_polyline(pts: &[(f64, f64)]) -> Result<PathLine, TooFewPoints> {
        let mut p: Vec<(f64, f64)> = Vec::with_capacity(pts.len());
        for &q in pts {
            if p.last().is_none_or(|l: &(f64, f64)| (l.0 - q.0).hypot(l.1 - q.1) > 1e-9) {
                p.push(q);
            }
        }
        if p.len() < 2 {
            return Err(TooFewPoints { needed: 2, distinct: p.len() });
        }
        PathLine::from_uniform(&resample(&catmull_rom(&p)), false)
    }

    /// Circle through the origin, tangent to +x, turning left (centre (0, R)) or right (centre (0, -R)); closed.
    pub fn circle(radius: f64, left: bool) -> PathLine {
        let n = ((2.0 * PI * radius / DS).ceil() as usize).max(16);
        let sg = if left { 1.0 } else { -1.0 };
        let pts: Vec<(f64, f64)> = (0..n).map(|k| 2.0 * PI * k as f64 / n as f64).map(|a| (radius * a.sin(), sg * radius * (1.0 - a.cos()))).collect();
        PathLine::from_uniform(&pts, true).expect("circle has >= 16 points")
    }

    /// ISO 3888-1 double lane change centre line (see module doc).
    pub fn lane_change(spec: &LaneChangeSpec) -> PathLine {
        let x1 = spec.run_in + 15.0;
        let (x2, x3, x4) = (x1 + 30.0, x1 + 55.0, x1 + 80.0);
        let end = x4 + 30.0 + spec.run_out;
        let o = spec.offset;
        let f = |x: f64| {
            if x <= x1 || x >= x4 {
                0.0
            } else if x < x2 {
                0.5 * o * (1.0 - (PI * (x - x1) / 30.0).cos())
            } else if x <= x3 {
                o
            } else {
                0.5 * o * (1.0 + (PI * (x - x3) / 25.0).cos())
            }
        };
        from_function(f, end)
    }

    /// The straight line along +x (open: it continues beyond its ends).
    pub fn straight() -> PathLine {
        from_function(|_| 0.0, 10.0)
    }

    /// Slalom centre line (see [`SlalomSpec`]).
    pub fn slalom(spec: &SlalomSpec) -> PathLine {
        let (p, a) = (spec.pitch, spec.amplitude);
        let le = p / 2f64.sqrt(); // entry/exit length: curvature continuous at the first and last cone
        let xc0 = spec.run_in + le;
        let xcn = xc0 + (spec.cones - 1) as f64 * p;
        let a_end = a * (PI * (spec.cones - 1) as f64).cos();
        let f = |x: f64| {
            if x <= spec.run_in || x >= xcn + le {
                0.0
            } else if x < xc0 {
                0.5 * a * (1.0 - (PI * (x - spec.run_in) / le).cos())
            } else if x <= xcn {
                a * (PI * (x - xc0) / p).cos()
            } else {
                0.5 * a_end * (1.0 + (PI * (x - xcn) / le).cos())
            }
        };
        from_function(f, xcn + le + spec.run_out)
    }

    /// Parse a path file (see module doc) into its raw points.
    pub fn parse(text: &str) -> Result<Vec<(f64, f64)>, String> {
        let lines: Vec<(usize, Vec<&str>)> = text
            .lines()
            .enumerate()
            .map(|(i, l)| (i + 1, l.split('#').next().unwrap_or("")))
            .map(|(i, l)| (i, l.split(|c: char| c.is_whitespace() || c == ',').filter(|t| !t.is_empty()).collect::<Vec<_>>()))
            .filter(|(_, t)| !t.is_empty())
            .collect();
        if lines.is_empty() {
            return Err("empty path file".into());
        }
        // Chrono ChBezierCurve: "n m" then n lines of m numbers.
        let hdr = &lines[0].1;
        if hdr.len() == 2 {
            if let (Ok(n), Ok(m)) = (hdr[0].parse::<usize>(), hdr[1].parse::<usize>()) {
                if (m == 3 || m == 9) && lines.len() == n + 1 && lines[1..].iter().all(|(_, t)| t.len() == m) {
                    let rows = numbers(&lines[1..])?;
                    if m == 3 {
                        return Ok(rows.iter().map(|r| (r[0], r[1])).collect());
                    }
                    return Ok(bezier(&rows));
                }
            }
        }
        let (mut cx, mut cy, mut start) = (0, 1, 0);
        if lines[0].1.iter().any(|t| t.parse::<f64>().is_err()) {
            let h = &lines[0].1;
            cx = h.iter().position(|t| t.eq_ignore_ascii_case("x")).unwrap_or(0);
            cy = h.iter().position(|t| t.eq_ignore_ascii_case("y")).unwrap_or(1);
            start = 1;
        }
        let rows = numbers(&lines[start..])?;
        rows.iter()
            .zip(&lines[start..])
            .map(|(r, (ln, _))| match (r.get(cx), r.get(cy)) {
                (Some(&x), Some(&y)) => Ok((x, y)),
                _ => Err(format!("line {ln}: needs x and y columns")),
            })
            .collect()
    }

    /// The same path moved rigidly so that its first point is (x0, y0) and its initial heading is `yaw0`.
    pub fn anchored(&self, x0: f64, y0: f64, yaw0: f64) -> PathLine {
        let rot = yaw0 - self.th[0];
        let (c, s) = (rot.cos(), rot.sin());
        let pts: Vec<(f64, f64)> = self
            .x
            .iter()
            .zip(&self.y)
            .map(|(&x, &y)| {
                let (dx, dy) = (x - self.x[0], y - self.y[0]);
                (x0 + c * dx - s * dy, y0 + s * dx + c * dy)
            })
            .collect();
        PathLine::from_uniform(&pts, self.closed).expect("same point count")
    }

    pub fn length(&self) -> f64 {
        self.length
    }

    pub fn is_closed(&self) -> bool {
        self.closed
    }

    pub fn points(&self) -> Vec<(f64, f64)> {
        self.x.iter().copied().zip(self.y.iter().copied()).collect()
    }

    /// Curvature at arc length `s` (linear interpolation; 0 on the extensions of an open path).
    pub fn kappa_at(&self, s: f64) -> f64 {
        let n = self.s.len();
        let s = if self.closed { s.rem_euclid(self.length) } else { s };
        if !self.closed && (s < 0.0 || s > self.length) {
            return 0.0;
        }
        let k = self.s.partition_point(|&v| v <= s).clamp(1, n);
        if k == n {
            return if self.closed {
                let u = (s - self.s[n - 1]) / (self.length - self.s[n - 1]);
                self.kappa[n - 1] + u * (self.kappa[0] - self.kappa[n - 1])
            } else {
                self.kappa[n - 1]
            };
        }
        let u = (s - self.s[k - 1]) / (self.s[k] - self.s[k - 1]);
        self.kappa[k - 1] + u * (self.kappa[k] - self.kappa[k - 1])
    }

    /// Nearest foot point of (px, py). With a `hint` (previous index) a window of 1 m behind and 2 m ahead is
    /// searched first (a vehicle moves a few centimetres per step), accepted when the foot lies inside it; else a
    /// window of 5 m behind and 30 m ahead (the whole path if the point is then farther than 5 m from it);
    /// without a hint, the whole path.
    pub fn project(&self, px: f64, py: f64, hint: Option<usize>) -> Projection {
        let nseg = if self.closed { self.x.len() } else { self.x.len() - 1 };
        if let Some(h) = hint {
            if nseg > 140 {
                let (lo, hi) = (h as isize - 4, h as isize + 8);
                let (d2, p) = self.project_in(px, py, lo, hi);
                let inside = |i: usize| (i as isize - lo).rem_euclid(nseg as isize) > 0 && (hi - i as isize).rem_euclid(nseg as isize) > 0;
                if d2 < 25.0 && inside(p.index) {
                    return p;
                }
                let (d2, p) = self.project_in(px, py, h as isize - 20, h as isize + 120);
                if d2 < 25.0 {
                    return p;
                }
            }
        }
        self.project_in(px, py, 0, nseg as isize - 1).1
    }

    fn project_in(&self, px: f64, py: f64, lo: isize, hi: isize) -> (f64, Projection) {
        let n = self.x.len();
        let nseg = if self.closed { n } else { n - 1 };
        let mut best: Option<(f64, Projection)> = None;
        for j in lo..=hi {
            let i = if self.closed {
                j.rem_euclid(nseg as isize) as usize
            } else if j < 0 || j >= nseg as isize {
                continue;
            } else {
                j as usize
            };
            let k = (i + 1) % n;
            let (dx, dy) = (self.x[k] - self.x[i], self.y[k] - self.y[i]);
            let l2 = dx * dx + dy * dy;
            let mut u = ((px - self.x[i]) * dx + (py - self.y[i]) * dy) / l2;
            let lo_free = !self.closed && i == 0;
            let hi_free = !self.closed && i == nseg - 1;
            if !lo_free {
                u = u.max(0.0);
            }
            if !hi_free {
                u = u.min(1.0);
            }
            let (fx, fy) = (self.x[i] + u * dx, self.y[i] + u * dy);
            let d2 = (px - fx).powi(2) + (py - fy).powi(2);
            if best.as_ref().is_none_or(|b| d2 < b.0) {
                let l = l2.sqrt();
                let e = (dx * (py - self.y[i]) - dy * (px - self.x[i])) / l;
                let uc = u.clamp(0.0, 1.0);
                let heading = self.th[i] + uc * wrap_pi(self.th[k] - self.th[i]);
                best = Some((d2, Projection { index: i, s: self.s[i] + u * l, e, heading }));
            }
        }
        best.expect("path has segments")
    }
}

fn numbers(lines: &[(usize, Vec<&str>)]) -> Result<Vec<Vec<f64>>, String> {
    lines.iter().map(|(ln, toks)| toks.iter().map(|t| t.parse::<f64>().map_err(|_| format!("line {ln}: `{t}` is not a number"))).collect()).collect()
}

/// Chrono Bezier rows (x y z, in x y z, out x y z) sampled about every 5 cm.
fn bezier(rows: &[Vec<f64>]) -> Vec<(f64, f64)> {
    let mut out = vec![(rows[0][0], rows[0][1])];
    for w in rows.windows(2) {
        let p = [(w[0][0], w[0][1]), (w[0][6], w[0][7]), (w[1][3], w[1][4]), (w[1][0], w[1][1])];
        let len: f64 = p.windows(2).map(|q| (q[1].0 - q[0].0).hypot(q[1].1 - q[0].1)).sum();
        let m = ((len / 0.05).ceil() as usize).max(1);
        for k in 1..=m {
            let t = k as f64 / m as f64;
            let b = [(1.0 - t).powi(3), 3.0 * (1.0 - t).powi(2) * t, 3.0 * (1.0 - t) * t * t, t.powi(3)];
            out.push((b.iter().zip(&p).map(|(b, q)| b * q.0).sum(), b.iter().zip(&p).map(|(b, q)| b * q.1).sum()));
        }
    }
    out
}

/// Uniform Catmull-Rom through the points, sampled about every 5 cm (dense input passes through unchanged).
fn catmull_rom(p: &[(f64, f64)]) -> Vec<(f64, f64)> {
    let n = p.len();
    let mut out = vec![p[0]];
    for i in 0..n - 1 {
        let p0 = p[i.saturating_sub(1)];
        let (p1, p2) = (p[i], p[i + 1]);
        let p3 = p[(i + 2).min(n - 1)];
        let m = (((p2.0 - p1.0).hypot(p2.1 - p1.1) / 0.05).ceil() as usize).max(1);
        for k in 1..=m {
            let u = k as f64 / m as f64;
            let c = |a: f64, b: f64, c: f64, d: f64| {
                0.5 * (2.0 * b + (c - a) * u + (2.0 * a - 5.0 * b + 4.0 * c - d) * u * u + (3.0 * b - a - 3.0 * c + d) * u * u * u)
            };
            out.push((c(p0.0, p1.0, p2.0, p3.0), c(p0.1, p1.1, p2.1, p3.1)));
        }
    }
    out
}

/// Linear resampling of a dense polyline to arc-length step [`DS`].
fn resample(p: &[(f64, f64)]) -> Vec<(f64, f64)> {
    let mut out = vec![p[0]];
    let mut acc = 0.0; // arc length from the last emitted point
    for w in p.windows(2) {
        let l = (w[1].0 - w[0].0).hypot(w[1].1 - w[0].1);
        let mut pos = 0.0; // along this segment
        while acc + (l - pos) >= DS {
            pos += DS - acc;
            acc = 0.0;
            let u = pos / l;
            out.push((w[0].0 + u * (w[1].0 - w[0].0), w[0].1 + u * (w[1].1 - w[0].1)));
        }
        acc += l - pos;
    }
    if acc > 0.25 * DS {
        out.push(*p.last().expect("non-empty"));
    }
    out
}

/// y = f(x) for x in [0, end], sampled every 5 cm, resampled to [`DS`].
fn from_function(f: impl Fn(f64) -> f64, end: f64) -> PathLine {
    let n = (end / 0.05).ceil() as usize;
    let pts: Vec<(f64, f64)> = (0..=n).map(|k| k as f64 * end / n as f64).map(|x| (x, f(x))).collect();
    PathLine::from_uniform(&resample(&pts), false).expect("generated path is long enough")
}
