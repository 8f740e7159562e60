//! OpenCRG road surface (`kind = "crg"`), read and evaluated with the `opencrg` crate (a Rust
//! port of the ASAM OpenCRG 2.0 C-API: `crgLoader.c`, `crgEvalz.c`, `crgEvalxy2uv.c`).
//!
//! A CRG file holds a regular grid over (u, v): u along a reference line (uniform increment),
//! v to its left (long sections at uniform or listed positions), elevations in metres, plus
//! optional reference-line channels: heading φ(u) (curved line, x/y integrated from φ), slope
//! (reference-line height z_ref(u) integrated from it) and banking b(u) (z += b·v). Elevation at
//! (u, v): z = z_ref(u) + b(u)·v + bilinear grid value. ASCII (LRFI/LDFI) and binary big-endian
//! (KRBI/KDBI) payloads are read; NaN grid points are filled as the C-API does by default (keep
//! the neighbouring value in the same cross section).
//!
//! World placement (our addition, on top of any `$ROAD_CRG_MODS` in the file): the file's own
//! (x_c, y_c, z_c) frame is rotated by `heading` about z and shifted by (x0, y0, z0):
//!   x = x0 + cos ψ·x_c − sin ψ·y_c,  y = y0 + sin ψ·x_c + cos ψ·y_c,  z = z0 + z_c.
//! World (x, y) → (x_c, y_c) → (u, v): for a straight reference line (detected at load: every
//! node on the line through the end nodes within 1e-9 m) by direct projection, O(1); for a
//! curved one by the crate's mitred-normal search starting from the last result of a nearby
//! query (a few search hints kept behind a mutex, so 4 wheels each reuse their own), O(1)
//! amortised along the road, O(nodes/10) for a cold start.
//! Outside the grid the C-API border mode "keep" applies on both axes: the value at the nearest
//! grid edge continues outward (before u_first and after u_last the end cross section, beyond the
//! outer long sections the outer value); beyond the ends of the reference line u and v are
//! measured along its end heading. Units: m, rad internally; `heading_deg` in the spec in degrees.
//! Limits: no closed-track continuation, no x/y/u reference-line data channels (the crate refuses
//! them with an error); a query in a NaN hole left by the file (not possible with the default NaN
//! handling) returns z0.

use std::path::{Path, PathBuf};
use std::sync::Mutex;

use opencrg::{CrgGrid, SearchHint, Uv, Xy};

use super::{Road, RoadError};

/// A previous query kept for reuse as a search start, curved reference lines only.
#[derive(Clone, Copy, Default)]
struct Slot {
    last: Option<Xy>,
    hint: SearchHint,
}

/// Number of kept search hints (one per wheel plus spare).
const SLOTS: usize = 8;
/// The crate ignores a hint farther than this from the new query (m), as the C-API does.
const HINT_RANGE: f64 = 2.2;

#[derive(Debug, Clone, Copy)]
struct Straight {
    p0: Xy,
    t: (f64, f64),
    u0: f64,
}

/// An OpenCRG road placed in the world, see the module doc.
pub struct CrgRoad {
    grid: CrgGrid,
    path: PathBuf,
    x0: f64,
    y0: f64,
    z0: f64,
    cos_h: f64,
    sin_h: f64,
    straight: Option<Straight>,
    slots: Mutex<([Slot; SLOTS], usize)>,
}

impl std::fmt::Debug for CrgRoad {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("CrgRoad")
            .field("path", &self.path)
            .field("dims", &self.grid.dims())
            .field("u_range", &self.grid.u_range())
            .field("v_range", &self.grid.v_range())
            .field("straight", &self.straight.is_some())
            .finish()
    }
}

impl CrgRoad {
    /// Load `path` and place it at (x0, y0, z0) (m) with heading `heading` (rad, about z).
    pub fn load(path: &Path, x0: f64, y0: f64, z0: f64, heading: f64) -> Result<Self, RoadError> {
        for (field, v) in [("x0", x0), ("y0", y0), ("z0", z0), ("heading_deg", heading)] {
            if !v.is_finite() {
                return Err(RoadError::invalid("crg", field, format!("must be finite, got {v}")));
            }
        }
        if !path.is_file() {
            return Err(RoadError::MissingFile { path: path.to_path_buf() });
        }
        crate::input::note(path).map_err(|e| RoadError::Crg { path: path.to_path_buf(), message: e.to_string() })?;
        let grid = CrgGrid::from_path(path).map_err(|e| RoadError::Crg { path: path.to_path_buf(), message: e.to_string() })?;
        let (nu, nv) = grid.dims();
        if nu < 2 || nv < 1 {
            return Err(RoadError::Crg { path: path.to_path_buf(), message: format!("grid of {nu} x {nv} nodes is too small") });
        }
        // An ASCII file is read once more for what the reader lets through (text, all missing, rows short): the
        // crate reads from the path itself, since it resolves the includes a file names relative to it.
        if let Ok(text) = std::str::from_utf8(&std::fs::read(path).unwrap_or_default()) {
            super::crg_ascii::check(text, nu).map_err(|message| RoadError::Crg { path: path.to_path_buf(), message })?;
        }
        // Elevations beyond any road (|z| > 1 km: 1e300 read into the grid's f32 is infinite) or not numbers would
        // make a flat or absurd road silently.
        let z = grid.z_values();
        if let Some(k) = z.iter().position(|v| !v.is_finite() || v.abs() > 1e3) {
            let (i, j) = (k / nv.max(1), k % nv.max(1));
            let message = format!("elevation {} at node {} of {} (cross section {}, long section {}) is not a road's", z[k], k + 1, z.len(), i + 1, j + 1);
            return Err(RoadError::Crg { path: path.to_path_buf(), message });
        }
        let straight = detect_straight(&grid);
        Ok(Self {
            grid,
            path: path.to_path_buf(),
            x0,
            y0,
            z0,
            cos_h: heading.cos(),
            sin_h: heading.sin(),
            straight,
            slots: Mutex::new(([Slot::default(); SLOTS], 0)),
        })
    }

    /// The loaded grid (for inspection: dims, ranges, raw values, uv queries in the file frame).
    pub fn grid(&self) -> &CrgGrid {
        &self.grid
    }

    /// File this road was read from.
    pub fn path(&self) -> &Path {
        &self.path
    }

    /// Whether the reference line was found straight (direct projection is used).
    pub fn is_straight(&self) -> bool {
        self.straight.is_some()
    }

    /// u increment (m) of the grid.
    pub fn u_increment(&self) -> f64 {
        let (nu, _) = self.grid.dims();
        let (a, b) = self.grid.u_range();
        (b - a) / (nu - 1) as f64
    }

    /// World elevation (m, with z0) at grid position (u, v) (m), border mode "keep".
    pub fn height_uv(&self, u: f64, v: f64) -> f64 {
        self.grid.elevation_at_uv(Uv { u, v }).unwrap_or(0.0) + self.z0
    }

    /// World (x, y) (m) of grid position (u, v) (m).
    pub fn world_from_uv(&self, u: f64, v: f64) -> (f64, f64) {
        let p = self.grid.xy_from_uv(Uv { u, v });
        (self.x0 + self.cos_h * p.x - self.sin_h * p.y, self.y0 + self.sin_h * p.x + self.cos_h * p.y)
    }

    /// Grid position (u, v) (m) of world (x, y) (m); `None` for non-finite input.
    pub fn uv_from_world(&self, x: f64, y: f64) -> Option<(f64, f64)> {
        let (dx, dy) = (x - self.x0, y - self.y0);
        let p = Xy { x: self.cos_h * dx + self.sin_h * dy, y: -self.sin_h * dx + self.cos_h * dy };
        if let Some(s) = &self.straight {
            let (ex, ey) = (p.x - s.p0.x, p.y - s.p0.y);
            let u = s.u0 + ex * s.t.0 + ey * s.t.1;
            let v = -ex * s.t.1 + ey * s.t.0;
            return (u.is_finite() && v.is_finite()).then_some((u, v));
        }
        self.search(p).map(|uv| (uv.u, uv.v))
    }

    /// Curved reference line: search from the nearest kept hint.
    fn search(&self, p: Xy) -> Option<Uv> {
        let mut guard = self.slots.lock().unwrap_or_else(|e| e.into_inner());
        let (slots, next) = &mut *guard;
        let mut best: Option<(usize, f64)> = None;
        for (i, s) in slots.iter().enumerate() {
            if let Some(l) = s.last {
                let d2 = (l.x - p.x).powi(2) + (l.y - p.y).powi(2);
                if d2 < HINT_RANGE * HINT_RANGE && best.is_none_or(|(_, b)| d2 < b) {
                    best = Some((i, d2));
                }
            }
        }
        let i = match best {
            Some((i, _)) => i,
            None => {
                let i = *next;
                *next = (*next + 1) % SLOTS;
                slots[i] = Slot::default();
                i
            }
        };
        let mut hint = slots[i].hint;
        drop(guard);
        let uv = self.grid.uv_from_xy_near(p, &mut hint);
        let mut guard = self.slots.lock().unwrap_or_else(|e| e.into_inner());
        guard.0[i] = Slot { last: Some(p), hint };
        uv
    }
}

/// Straight-line parameters if every reference-line node lies on the line through the end
/// nodes (1e-9 m) and the v axis is its left normal.
fn detect_straight(grid: &CrgGrid) -> Option<Straight> {
    let (nu, _) = grid.dims();
    let (u0, u1) = grid.u_range();
    let p0 = grid.xy_from_uv(Uv { u: u0, v: 0.0 });
    let p1 = grid.xy_from_uv(Uv { u: u1, v: 0.0 });
    let len = ((p1.x - p0.x).powi(2) + (p1.y - p0.y).powi(2)).sqrt();
    if len.is_nan() || len <= 0.0 || (len - (u1 - u0)).abs() > 1e-9 * (1.0 + len) {
        return None;
    }
    let t = ((p1.x - p0.x) / len, (p1.y - p0.y) / len);
    let tol = 1e-9 * (1.0 + len);
    for i in 0..nu {
        let u = u0 + (u1 - u0) * i as f64 / (nu - 1) as f64;
        for v in [0.0, 1.0] {
            let q = grid.xy_from_uv(Uv { u, v });
            let ex = p0.x + (u - u0) * t.0 - v * t.1;
            let ey = p0.y + (u - u0) * t.1 + v * t.0;
            if (q.x - ex).abs() > tol || (q.y - ey).abs() > tol {
                return None;
            }
        }
    }
    Some(Straight { p0, t, u0 })
}

impl Road for CrgRoad {
    #[inline]
    fn height(&self, x: f64, y: f64) -> f64 {
        match self.uv_from_world(x, y) {
            Some((u, v)) => self.height_uv(u, v),
            None => self.z0,
        }
    }
}
