//! Road component: the height of the road surface under each wheel, from a `[road]` table.
//!
//! [`Road::height`] returns z (m, ISO 8855: z up) at world position (x, y) (m, x forward along
//! the track, y to the left); [`Road::friction`] a friction scaling (-), 1.0 unless a road says
//! otherwise. Roads are built once from a [`RoadSpec`] (TOML, `kind = ...`) and then queried
//! 4 times per integrator stage, so every `height` is O(1): closed-form obstacles, a
//! precomputed grid for ISO 8608, a direct projection (or hinted search) for OpenCRG.
//!
//! Kinds (fields and units on each [`RoadSpec`] variant):
//! - `flat`: z = 0 everywhere.
//! - `trapezoid_bump`: trapezoid/triangle/rectangle across one or both tracks ([`obstacles`]),
//!   e.g. the GB/T 5902 triangular bump 60 mm × 400 mm: `height = 0.06, ramp = 0.2, length = 0`.
//! - `half_round_cleat`: exact circle-segment cleat ([`obstacles`]).
//! - `iso8608`: random two-track profile of ISO 8608:2016 ([`iso8608`]).
//! - `crg`: OpenCRG file ([`crg`]).
//!
//! Example (a manoeuvre file):
//! ```toml
//! [road]
//! kind = "trapezoid_bump"
//! x_start = 20.0
//! height = 0.06
//! ramp = 0.2
//! length = 0.0
//! tracks = "left"
//! ```
//! Limits: a road is a single-valued height field z(x, y) (no overhangs, no vertical faces other
//! than the steps of rectangular bumps and track edges); the friction scaling is 1 on every kind.

pub mod crg;
mod crg_ascii;
pub mod iso8608;
pub mod obstacles;

use std::path::{Path, PathBuf};

use serde::Deserialize;

pub use crg::CrgRoad;
pub use iso8608::{psd, psd_class_bounds, psd_class_value, rms_closed_form, Iso8608Class, Iso8608Road, Iso8608Spec};
pub use obstacles::{HalfRoundCleat, LateralBand, Tracks, TrapezoidBump};

/// Height of the road surface (m, ISO 8855 z up) at world position (x, y) in metres, x forward along the track.
pub trait Road: Send + Sync {
    /// Surface height z (m) at (x, y) (m).
    fn height(&self, x: f64, y: f64) -> f64;
    /// Friction scaling (-) at (x, y) (m), multiplies the tyre's friction; 1.0 by default.
    fn friction(&self, _x: f64, _y: f64) -> f64 {
        1.0
    }
    /// Whether a wheel of the left (y > 0) or the right side at (x, y) is on its own track: a two-track road has a
    /// profile per side; a road without tracks is everywhere every wheel's.
    fn on_own_track(&self, _x: f64, _y: f64, _left: bool) -> bool {
        true
    }
    /// The length (m) after which the road repeats itself, if it does.
    fn repeats_after(&self) -> Option<f64> {
        None
    }
}

/// What went wrong building a road; each message names the road kind and field, or the file.
#[derive(Debug, thiserror::Error)]
pub enum RoadError {
    /// A field value is out of range or inconsistent.
    #[error("road `{kind}`: field `{field}` {problem}")]
    InvalidField { kind: &'static str, field: &'static str, problem: String },
    /// Unknown ISO 8608 class letter.
    #[error("road `iso8608`: unknown class `{0}` (expected one of A, B, C, D, E, F, G, H)")]
    UnknownClass(String),
    /// The CRG file does not exist (path as resolved).
    #[error("road `crg`: file {} not found", path.display())]
    MissingFile { path: PathBuf },
    /// The CRG file could not be read or parsed.
    #[error("road `crg`: file {}: {message}", path.display())]
    Crg { path: PathBuf, message: String },
}

impl RoadError {
    pub(crate) fn invalid(kind: &'static str, field: &'static str, problem: String) -> Self {
        Self::InvalidField { kind, field, problem }
    }
}

fn default_ramp() -> f64 {
    0.2
}

/// A road as written in a `[road]` table; `kind` selects the variant.
#[derive(Deserialize, Debug, Clone, PartialEq, Default)]
#[serde(tag = "kind", rename_all = "snake_case", deny_unknown_fields)]
pub enum RoadSpec {
    /// Flat road, z = 0 (no fields; note serde ignores stray keys on this unit variant).
    #[default]
    Flat,
    /// Trapezoidal bump (triangular with `length = 0`, rectangular with `ramp = 0`).
    TrapezoidBump {
        /// Foot of the up-ramp, x (m).
        x_start: f64,
        /// Height of the top (m), > 0.
        height: f64,
        /// Length of the flat top (m), ≥ 0; default 0 (triangle).
        #[serde(default)]
        length: f64,
        /// Horizontal length of each ramp (m), ≥ 0; default 0.2 (400 mm base with length 0).
        #[serde(default = "default_ramp")]
        ramp: f64,
        /// Tracks covered: "both" (default), "left" (y > 0), "right" (y < 0).
        #[serde(default)]
        tracks: Tracks,
        /// Optional left edge of the obstacle, largest y (m).
        #[serde(default)]
        y_left: Option<f64>,
        /// Optional right edge of the obstacle, smallest y (m).
        #[serde(default)]
        y_right: Option<f64>,
    },
    /// Circle-segment (half-round with `height = radius`) cleat.
    HalfRoundCleat {
        /// Leading edge, where the circle leaves the ground, x (m).
        x_start: f64,
        /// Circle radius (m), > 0.
        radius: f64,
        /// Height above the road (m), 0 < height ≤ radius; default = radius (half-round).
        #[serde(default)]
        height: Option<f64>,
        /// Tracks covered: "both" (default), "left" (y > 0), "right" (y < 0).
        #[serde(default)]
        tracks: Tracks,
        /// Optional left edge of the obstacle, largest y (m).
        #[serde(default)]
        y_left: Option<f64>,
        /// Optional right edge of the obstacle, smallest y (m).
        #[serde(default)]
        y_right: Option<f64>,
    },
    /// ISO 8608 random profile; fields (with units) in [`Iso8608Spec`].
    Iso8608(Iso8608Spec),
    /// OpenCRG file placed in the world.
    Crg {
        /// Path of the `.crg` file, relative to the manoeuvre file's directory (`base_dir`) unless absolute.
        file: String,
        /// World x of the file's origin (m).
        #[serde(default)]
        x0: f64,
        /// World y of the file's origin (m).
        #[serde(default)]
        y0: f64,
        /// Height added to the file's elevations (m).
        #[serde(default)]
        z0: f64,
        /// Rotation of the file's x axis from the world x axis, about z, counter-clockwise (deg).
        #[serde(default)]
        heading_deg: f64,
    },
}

/// The flat road z = 0.
#[derive(Debug, Clone, Copy, Default)]
pub struct FlatRoad;

impl Road for FlatRoad {
    #[inline]
    fn height(&self, _x: f64, _y: f64) -> f64 {
        0.0
    }
}

impl RoadSpec {
    /// Build the road; relative file paths resolve against `base_dir`.
    pub fn build(&self, base_dir: &Path) -> Result<Box<dyn Road>, RoadError> {
        Ok(match self {
            Self::Flat => Box::new(FlatRoad),
            Self::TrapezoidBump { x_start, height, length, ramp, tracks, y_left, y_right } => {
                let band = LateralBand::new("trapezoid_bump", *tracks, *y_left, *y_right)?;
                Box::new(TrapezoidBump::new(*x_start, *height, *length, *ramp, band)?)
            }
            Self::HalfRoundCleat { x_start, radius, height, tracks, y_left, y_right } => {
                let band = LateralBand::new("half_round_cleat", *tracks, *y_left, *y_right)?;
                Box::new(HalfRoundCleat::new(*x_start, *radius, *height, band)?)
            }
            Self::Iso8608(spec) => Box::new(Iso8608Road::new(spec)?),
            Self::Crg { file, x0, y0, z0, heading_deg } => {
                let p = Path::new(file);
                let path = if p.is_absolute() { p.to_path_buf() } else { base_dir.join(p) };
                Box::new(CrgRoad::load(&path, *x0, *y0, *z0, heading_deg.to_radians())?)
            }
        })
    }
}
