//! Discrete obstacles on an otherwise flat road (z = 0): a trapezoidal bump and a half-round cleat.
//!
//! Longitudinal profiles, s = x − x_start (m):
//! - Trapezoid (ramp r ≥ 0, top length l ≥ 0, height h > 0):
//!   h·s/r on [0, r), h on [r, r + l), h·(2r + l − s)/r on [r + l, 2r + l), 0 elsewhere.
//!   With l = 0 it is the triangular bump of GB/T 5902-1986 (ride pulse input; for cars about
//!   60 mm high on a 400 mm base, i.e. h = 0.06, r = 0.2, l = 0); with r = 0 a rectangular block.
//! - Half-round cleat, exact circle segment of radius R and height h (0 < h ≤ R, h = R is the
//!   half-round of Chrono's `halfround_*in.crg`): chord half-width a = sqrt(h(2R − h)), centre
//!   x_c = x_start + a, z(x) = sqrt(R² − (x − x_c)²) − (R − h) for |x − x_c| < a, 0 elsewhere.
//!
//! Lateral extent: the obstacle exists where y lies in the band selected by [`Tracks`] (left:
//! y > 0, right: y < 0, both: any y; ISO 8855, y to the left) intersected with the optional
//! y_right ≤ y ≤ y_left bounds; elsewhere the road is flat. The lateral edges are sharp steps.
//! Units: metres throughout. Limits: the profile is a point-contact height; tyre enveloping of the
//! sharp corners is the tyre model's business. Heights are continuous in x except for r = 0.

use serde::Deserialize;

use super::{Road, RoadError};

/// Which side(s) of the centre line y = 0 an obstacle spans (ISO 8855: left is y > 0).
#[derive(Deserialize, Debug, Clone, Copy, Default, PartialEq, Eq)]
#[serde(rename_all = "snake_case")]
pub enum Tracks {
    /// Full road width (then bounded only by `y_left`/`y_right`, if given).
    #[default]
    Both,
    /// Only y > 0 (the left wheel track).
    Left,
    /// Only y < 0 (the right wheel track).
    Right,
}

/// Lateral band y_min ≤ y ≤ y_max (m) where an obstacle exists; open ends are ±∞, the centre
/// line itself is excluded for `Tracks::Left`/`Right`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LateralBand {
    y_min: f64,
    y_max: f64,
    exclude_min: bool,
    exclude_max: bool,
}

impl LateralBand {
    /// Band from the track selection and the optional bounds `y_left` (upper, m) and `y_right`
    /// (lower, m). Fails if the band is empty.
    pub fn new(kind: &'static str, tracks: Tracks, y_left: Option<f64>, y_right: Option<f64>) -> Result<Self, RoadError> {
        let (mut band, mut lo_open, mut hi_open) = match tracks {
            Tracks::Both => ((f64::NEG_INFINITY, f64::INFINITY), false, false),
            Tracks::Left => ((0.0, f64::INFINITY), true, false),
            Tracks::Right => ((f64::NEG_INFINITY, 0.0), false, true),
        };
        for (field, v) in [("y_left", y_left), ("y_right", y_right)] {
            if let Some(v) = v {
                if !v.is_finite() {
                    return Err(RoadError::invalid(kind, field, format!("must be finite, got {v}")));
                }
            }
        }
        if let Some(yl) = y_left {
            if yl <= band.1 {
                band.1 = yl;
                hi_open = false;
            }
        }
        if let Some(yr) = y_right {
            if yr >= band.0 {
                band.0 = yr;
                lo_open = false;
            }
        }
        if band.0 > band.1 || (band.0 == band.1 && (lo_open || hi_open)) {
            return Err(RoadError::invalid(kind, "y_left", format!("lateral band is empty: tracks = {tracks:?}, y_left = {y_left:?}, y_right = {y_right:?}")));
        }
        Ok(Self { y_min: band.0, y_max: band.1, exclude_min: lo_open, exclude_max: hi_open })
    }

    /// Whether lateral position `y` (m) is on the obstacle.
    #[inline]
    pub fn contains(&self, y: f64) -> bool {
        let lo = if self.exclude_min { y > self.y_min } else { y >= self.y_min };
        let hi = if self.exclude_max { y < self.y_max } else { y <= self.y_max };
        lo && hi
    }
}

fn check_finite(kind: &'static str, field: &'static str, v: f64) -> Result<(), RoadError> {
    if v.is_finite() {
        Ok(())
    } else {
        Err(RoadError::invalid(kind, field, format!("must be finite, got {v}")))
    }
}

/// Trapezoidal (or triangular, or rectangular) bump, see the module doc.
#[derive(Debug, Clone)]
pub struct TrapezoidBump {
    x_start: f64,
    height: f64,
    ramp: f64,
    length: f64,
    band: LateralBand,
}

impl TrapezoidBump {
    /// `x_start` (m): foot of the up-ramp; `height` (m, > 0); `length` (m, ≥ 0): flat top;
    /// `ramp` (m, ≥ 0): horizontal length of each ramp; `band`: lateral extent.
    pub fn new(x_start: f64, height: f64, length: f64, ramp: f64, band: LateralBand) -> Result<Self, RoadError> {
        const K: &str = "trapezoid_bump";
        check_finite(K, "x_start", x_start)?;
        check_finite(K, "height", height)?;
        check_finite(K, "length", length)?;
        check_finite(K, "ramp", ramp)?;
        if height <= 0.0 {
            return Err(RoadError::invalid(K, "height", format!("must be > 0 m, got {height}")));
        }
        if length < 0.0 {
            return Err(RoadError::invalid(K, "length", format!("must be >= 0 m, got {length}")));
        }
        if ramp < 0.0 {
            return Err(RoadError::invalid(K, "ramp", format!("must be >= 0 m, got {ramp}")));
        }
        if ramp + length <= 0.0 {
            return Err(RoadError::invalid(K, "ramp", "ramp and length are both 0: the bump has no extent".into()));
        }
        Ok(Self { x_start, height, ramp, length, band })
    }

    /// Longitudinal profile z(x) (m) on the obstacle's lateral band.
    #[inline]
    pub fn profile(&self, x: f64) -> f64 {
        let s = x - self.x_start;
        let (r, l) = (self.ramp, self.length);
        if s < 0.0 || s >= 2.0 * r + l {
            0.0
        } else if s < r {
            self.height * s / r
        } else if s < r + l {
            self.height
        } else {
            self.height * (2.0 * r + l - s) / r
        }
    }
}

impl Road for TrapezoidBump {
    #[inline]
    fn height(&self, x: f64, y: f64) -> f64 {
        if self.band.contains(y) {
            self.profile(x)
        } else {
            0.0
        }
    }
}

/// Half-round (circle-segment) cleat, see the module doc.
#[derive(Debug, Clone)]
pub struct HalfRoundCleat {
    radius: f64,
    height: f64,
    x_center: f64,
    half_chord: f64,
    band: LateralBand,
}

impl HalfRoundCleat {
    /// `x_start` (m): leading edge where the circle leaves the ground; `radius` (m, > 0);
    /// `height` (m, 0 < height ≤ radius; `None` = radius, a full half-round); `band`: lateral extent.
    pub fn new(x_start: f64, radius: f64, height: Option<f64>, band: LateralBand) -> Result<Self, RoadError> {
        const K: &str = "half_round_cleat";
        check_finite(K, "x_start", x_start)?;
        check_finite(K, "radius", radius)?;
        if radius <= 0.0 {
            return Err(RoadError::invalid(K, "radius", format!("must be > 0 m, got {radius}")));
        }
        let height = height.unwrap_or(radius);
        check_finite(K, "height", height)?;
        if height <= 0.0 || height > radius {
            return Err(RoadError::invalid(K, "height", format!("must satisfy 0 < height <= radius = {radius} m, got {height}")));
        }
        let half_chord = (height * (2.0 * radius - height)).sqrt();
        Ok(Self { radius, height, x_center: x_start + half_chord, half_chord, band })
    }

    /// Position of the crest (m).
    pub fn x_crest(&self) -> f64 {
        self.x_center
    }

    /// Longitudinal profile z(x) (m) on the obstacle's lateral band.
    #[inline]
    pub fn profile(&self, x: f64) -> f64 {
        let d = x - self.x_center;
        if d.abs() >= self.half_chord {
            0.0
        } else {
            ((self.radius * self.radius - d * d).sqrt() - (self.radius - self.height)).max(0.0)
        }
    }
}

impl Road for HalfRoundCleat {
    #[inline]
    fn height(&self, x: f64, y: f64) -> f64 {
        if self.band.contains(y) {
            self.profile(x)
        } else {
            0.0
        }
    }
}
