//! OpenCRG road tests against the third-party files in `tests/data/crg` (Project Chrono's, `tests/data/README.md`): grid sizes/increments parsed by this
//! test from each file's own header, spot heights read by hand from the data blocks of the
//! handmade files (OpenCRG 1.x samples, Daimler/J. Rauh, Apache-2.0), the half-round cleat
//! heights stated in the Chrono files' `$CT` comments, the detrended RMS stated in the RMS-course
//! header, placement (x0, y0, z0, heading) and the "keep" border behaviour. Units: m.

#[path = "common/scratch.rs"]
mod scratch;
use std::path::{Path, PathBuf};

use wheelload::model::road::{CrgRoad, HalfRoundCleat, LateralBand, Road, RoadSpec, Tracks};

fn crg_dir() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/data/crg")
}

fn load(name: &str) -> CrgRoad {
    CrgRoad::load(&crg_dir().join(name), 0.0, 0.0, 0.0, 0.0).unwrap_or_else(|e| panic!("{name}: {e}"))
}

const FILES: [&str; 6] = [
    "detrended_rms_course_1in.crg",
    "halfround_2in.crg",
    "halfround_4in.crg",
    "handmade_curved_banked_sloped.crg",
    "handmade_sloped.crg",
    "handmade_straight.crg",
];

/// Header value `KEY = number` (case-insensitive key, `!` comments stripped) of a CRG file.
fn header_value(text: &str, key: &str) -> Option<f64> {
    text.lines().take_while(|l| !l.starts_with("$$$$")).find_map(|l| {
        let l = l.split('!').next().unwrap();
        let (k, v) = l.split_once('=')?;
        k.trim().eq_ignore_ascii_case(key).then(|| v.trim().parse().ok()).flatten()
    })
}

fn header_text(name: &str) -> String {
    let bytes = std::fs::read(crg_dir().join(name)).unwrap();
    let end = bytes.windows(8).position(|w| w == b"$$$$$$$$").unwrap();
    String::from_utf8_lossy(&bytes[..end]).into_owned()
}

#[test]
fn grid_sizes_and_increments_match_each_file_header() {
    for name in FILES {
        let h = header_text(name);
        let u0 = header_value(&h, "REFERENCE_LINE_START_U").unwrap_or(0.0);
        let u1 = header_value(&h, "REFERENCE_LINE_END_U").unwrap();
        let du = header_value(&h, "REFERENCE_LINE_INCREMENT").unwrap();
        let vr = header_value(&h, "LONG_SECTION_V_RIGHT").unwrap();
        let vl = header_value(&h, "LONG_SECTION_V_LEFT").unwrap();
        // Long sections: the `D:` channels whose name says "long section".
        let n_long = h.lines().filter(|l| l.starts_with("D:") && l.contains("long section")).count();
        if let Some(dv) = header_value(&h, "LONG_SECTION_V_INCREMENT") {
            assert_eq!(((vl - vr) / dv).round() as usize + 1, n_long, "{name}");
        }
        let road = load(name);
        let (nu, nv) = road.grid().dims();
        assert_eq!(nu, ((u1 - u0) / du).round() as usize + 1, "{name}: nu");
        assert_eq!(nv, n_long, "{name}: nv");
        assert!((road.u_increment() - du).abs() < 1e-12, "{name}: du");
        assert_eq!(road.grid().u_range(), (u0, u1), "{name}");
        assert_eq!(road.grid().v_range(), (vr, vl), "{name}");
        eprintln!("{name}: {nu} x {nv}, du = {du}, v = [{vr}, {vl}], straight = {}", road.is_straight());
    }
}

/// Max over the grid nodes: (z, u, [z at each long section]).
fn crest(road: &CrgRoad) -> (f64, f64) {
    let (nu, _) = road.grid().dims();
    let (u0, _) = road.grid().u_range();
    (0..nu)
        .map(|i| {
            let u = u0 + i as f64 * road.u_increment();
            (road.height_uv(u, 0.0), u)
        })
        .fold((f64::MIN, 0.0), |a, b| if b.0 > a.0 { b } else { a })
}

#[test]
fn halfround_cleats_have_the_stated_height_and_circle_shape() {
    // `$CT`: "CRG with traverse halfround obstacle H = 2 in" (resp. 4 in). The header does not
    // give the position; the data put the leading edge at u = 50.00 m (first non-zero node 50.01).
    for (name, h_in) in [("halfround_2in.crg", 2.0), ("halfround_4in.crg", 4.0)] {
        let r = h_in * 0.0254;
        let road = load(name);
        let (zmax, umax) = crest(&road);
        assert!((zmax - r).abs() < 1e-3, "{name}: crest {zmax} vs {r}");
        // Crest within one increment of the circle centre u = 50 + R.
        assert!((umax - (50.0 + r)).abs() <= 0.01, "{name}: crest at {umax}");
        // "Traverse": same height on every long section (v = -3, 0, 3).
        for v in [-3.0, 3.0] {
            assert_eq!(road.height_uv(umax, v), zmax);
        }
        // Every node equals our exact half-round cleat (x_start 50, radius R) to f32 precision.
        let band = LateralBand::new("half_round_cleat", Tracks::Both, None, None).unwrap();
        let cleat = HalfRoundCleat::new(50.0, r, None, band).unwrap();
        for i in 4900..5200 {
            let u = i as f64 * 0.01;
            let (zc, zm) = (road.height_uv(u, 0.0), cleat.profile(u));
            assert!((zc - zm).abs() < 2e-6, "{name} u {u}: crg {zc} vs circle {zm}");
        }
        // World queries equal grid queries (straight line, origin at 0).
        assert!(road.is_straight());
        assert_eq!(road.height(umax, 1.0), road.height_uv(umax, 1.0));
        assert_eq!(road.height(10.0, 0.0), 0.0);
    }
}

#[test]
fn detrended_rms_course_matches_its_header() {
    // Header: "Detrended RMS = 0.96944 in", "Length of undulated surface = 304.8 m",
    // "Undulated surface starts at = 100 m". Our node RMS over [100, 404.8] is 0.957 in; the file's
    // figure was computed before writing the grid (detrending method unknown): tolerance 3 %.
    let road = load("detrended_rms_course_1in.crg");
    let n = (304.8f64 / 0.05).round() as usize;
    let ms: f64 = (0..=n).map(|i| road.height_uv(100.0 + i as f64 * 0.05, 0.0).powi(2)).sum::<f64>() / (n + 1) as f64;
    let rms_in = ms.sqrt() / 0.0254;
    assert!((rms_in / 0.96944 - 1.0).abs() < 0.03, "rms {rms_in} in");
    assert_eq!(road.height(99.95, 0.0), 0.0);
    assert_eq!(road.height(405.0, 0.0), 0.0);
    assert!(road.height(200.0, 0.0) != 0.0);
}

#[test]
fn handmade_straight_values_read_from_the_data_block() {
    // Data block rows are u = 0, 1, …, 22 m; columns v = -1.5, -1.0, -0.5, 0, 0.5, 1.0, 1.5 m
    // (LONG_SECTION_V_RIGHT = -1.5, _INCREMENT = 0.5). Values transcribed from the file:
    let road = load("handmade_straight.crg");
    let cases = [
        (1.0, 0.0, 0.0111111),  // row u=1: 0 0 0 .0111111 0 0 0
        (3.0, -1.0, 0.0111111), // row u=3: 0 .0111111 .0111111 .0111111 .0111111 .0111111 0
        (3.0, 1.5, 0.0),
        (6.0, 1.5, 0.0222222),   // row u=6: .0111111 .0111111 0 0 0 .0111111 .0222222
        (11.0, 0.0, 0.0222222),  // row u=11: 0 .0111111 .0222222 .0222222 .0222222 .0111111 0
        (15.0, 1.5, -0.0333333), // row u=15: .0111111 .0111111 .0111111 0 -.0111111 -.0222222 -.0333333
        (15.0, -1.5, 0.0111111),
        (19.0, 0.0, 0.0333333), // row u=19: 0 .0111111 .0222222 .0333333 .0222222 .0111111 0
        // Row u=7 reads "*missing* .0111111 .0111111 0 .0111111 .0222222 *missing*": OpenCRG's
        // default NaN handling (keep last value in the cross section) fills from the neighbour.
        (7.0, -1.5, 0.0111111),
        (7.0, 1.5, 0.0222222),
        // Bilinear between nodes: (u18, v0) = .0222222 and (u19, v0) = .0333333.
        (18.5, 0.0, 0.5 * (0.0222222 + 0.0333333)),
        // (u19, v0) = .0333333, (u19, v0.5) = .0222222.
        (19.0, 0.25, 0.5 * (0.0333333 + 0.0222222)),
    ];
    for (u, v, z) in cases {
        assert!((road.height(u, v) - z).abs() < 1e-6, "({u}, {v}): {} vs {z}", road.height(u, v));
    }
    // Outside: keep the border value (beyond v = 1.5 the outer long section, beyond u = 22 row 22).
    assert!((road.height(15.0, 4.0) - -0.0333333).abs() < 1e-6);
    assert_eq!(road.height(30.0, 0.0), 0.0);
}

/// Reference-line height from the slope channel: the value on row i is the slope of the segment
/// ending at u_i (row 0 is `**unused**`), increment 1 m, so z_ref(u_i) = Σ_{k ≤ i} slope_k.
const SLOPES: [f64; 23] =
    [0.0, 0.0, 0.011, 0.022, 0.033, 0.044, 0.055, 0.066, 0.077, 0.088, 0.099, 0.110, 0.110, 0.099, 0.088, 0.077, 0.066, 0.055, 0.044, 0.033, 0.022, 0.011, 0.0];

fn zref(i: usize) -> f64 {
    SLOPES[..=i].iter().sum()
}

#[test]
fn handmade_sloped_values_read_from_the_data_block() {
    // Columns: slope, then v = -1.5, -1.25, -1.0, 0, 1.0, 1.25, 1.5 (explicit `D:long section at v = …`).
    let road = load("handmade_sloped.crg");
    let cases = [
        (5, -1.5, 0.0111111), // row u=5: .044 | .0111111 0 0 .0111111 0 0 .0111111
        (5, 0.0, 0.0111111),
        (7, 1.5, 0.0333333), // row u=7: .066 | .0111111 .0111111 .0111111 0 .0111111 .0222222 .0333333
        (7, -1.25, 0.0111111),
        (10, 0.0, 0.0222222),  // row u=10: .099 | 0 0 .0111111 .0222222 .0111111 0 0
        (15, 1.5, -0.0333333), // row u=15: .077 | .0111111 .0111111 .0111111 0 -.0111111 -.0222222 -.0333333
        (22, 0.0, 0.0),
    ];
    for (i, v, g) in cases {
        let z = zref(i) + g;
        let got = road.height(i as f64, v);
        assert!((got - z).abs() < 1e-6, "(u{i}, {v}): {got} vs {z}");
    }
    assert!((zref(22) - 1.21).abs() < 1e-12);
    // Mid-cell: z_ref linear in u, grid bilinear: (5.5, 0) → (0.11 + 0.165)/2 + (.0111111 + 0)/2.
    assert!((road.height(5.5, 0.0) - (0.1375 + 0.5 * 0.0111111)).abs() < 1e-6);
    // Non-uniform v: (u11, v = 0.5) between v = 0 (.0222222) and v = 1.0 (.0222222).
    assert!((road.height(11.0, 0.5) - (zref(11) + 0.0222222)).abs() < 1e-6);
    // Beyond the end the last cross section is kept.
    assert!((road.height(40.0, 0.0) - 1.21).abs() < 1e-6);
}

#[test]
fn handmade_curved_banked_sloped_evaluates_everywhere() {
    // Columns: heading φ (rad), banking (m/m), slope, then the 7 long sections of the sloped file.
    let road = load("handmade_curved_banked_sloped.crg");
    assert!(!road.is_straight());
    // Hand values: z = z_ref(u) + bank(u)·v + grid. Row u=5: φ .044, bank .044, slope .044,
    // grid .0111111 at v = ±1.5.
    for (v, g) in [(1.5, 0.0111111), (-1.5, 0.0111111), (0.0, 0.0111111)] {
        let z = zref(5) + 0.044 * v + g;
        assert!((road.height_uv(5.0, v) - z).abs() < 1e-6, "v {v}");
    }
    // Row u=11 "… *missing* .0111111 …": NaN at v = -1.5 filled from v = -1.25.
    assert!((road.height_uv(11.0, -1.5) - (zref(11) - 0.11 * 1.5 + 0.0111111)).abs() < 1e-6);
    // Reference line: segment 0→1 has φ = 0, segment 1→2 φ = 0.011 (per-segment headings).
    let (x2, y2) = road.world_from_uv(2.0, 0.0);
    assert!((x2 - (1.0 + 0.011f64.cos())).abs() < 1e-9 && (y2 - 0.011f64.sin()).abs() < 1e-9);

    // World evaluation at every grid node equals the grid value there, and is finite on a fine
    // (u, v) sample of the whole grid, visited in an order that jumps around (cold searches too).
    let (nu, _) = road.grid().dims();
    let vs = [-1.5, -1.25, -1.0, 0.0, 1.0, 1.25, 1.5];
    for i in 0..nu {
        for &v in &vs {
            let u = i as f64;
            let (x, y) = road.world_from_uv(u, v);
            let (zw, zg) = (road.height(x, y), road.height_uv(u, v));
            assert!(zw.is_finite() && (zw - zg).abs() < 1e-9, "node ({u}, {v}): {zw} vs {zg}");
        }
    }
    for k in 0..2000 {
        let u = (k * 7919 % 2000) as f64 * 0.011;
        let v = -1.5 + (k * 104_729 % 301) as f64 * 0.01;
        let (x, y) = road.world_from_uv(u, v);
        let zw = road.height(x, y);
        assert!(zw.is_finite() && (zw - road.height_uv(u, v)).abs() < 1e-6, "({u}, {v})");
    }
    // Handmade sloped = the same grid and slope without curvature and banking: equal on v = 0.
    let flat = load("handmade_sloped.crg");
    for i in 0..nu {
        let u = i as f64;
        assert!((road.height_uv(u, 0.0) - flat.height_uv(u, 0.0)).abs() < 1e-6 || i == 11, "u {u}");
    }
}

#[test]
fn placement_offsets_and_spec() {
    let dir = crg_dir();
    let spec: RoadSpec = toml::from_str("kind = \"crg\"\nfile = \"handmade_straight.crg\"\nx0 = 100.0\ny0 = -2.0\nz0 = 0.5\nheading_deg = 90.0\n").unwrap();
    let placed = spec.build(&dir).unwrap();
    let plain = load("handmade_straight.crg");
    // Heading 90°: the file's u axis points along world +y, its v axis along world −x.
    for (u, v) in [(3.0, -1.0), (11.0, 0.0), (19.0, 0.25), (15.0, 1.5)] {
        let (x, y) = (100.0 - v, -2.0 + u);
        assert!((placed.height(x, y) - (plain.height(u, v) + 0.5)).abs() < 1e-9, "({u}, {v})");
    }
    // Absolute path and missing file errors name the file.
    let abs = dir.join("halfround_2in.crg");
    let spec = RoadSpec::Crg { file: abs.to_string_lossy().into(), x0: 0.0, y0: 0.0, z0: 0.0, heading_deg: 0.0 };
    assert!(spec.build(Path::new("/nonexistent")).is_ok());
    let missing = RoadSpec::Crg { file: "nope.crg".into(), x0: 0.0, y0: 0.0, z0: 0.0, heading_deg: 0.0 };
    let e = missing.build(&dir).err().unwrap().to_string();
    assert!(e.contains("nope.crg") && e.contains("not found"), "{e}");
    // A file that is not CRG: the error names it.
    let bad = Path::new(env!("CARGO_MANIFEST_DIR")).join("Cargo.toml");
    let e = CrgRoad::load(&bad, 0.0, 0.0, 0.0, 0.0).unwrap_err().to_string();
    assert!(e.contains("Cargo.toml"), "{e}");
}

/// A small ASCII OpenCRG file (LRFI): 11 cross sections 1 m apart, long sections at v = -1, 0, 1 m, elevations
/// from `z(i, j)` written as 10-character fields.
fn ascii_crg(z: impl Fn(usize, usize) -> String) -> String {
    let mut s = String::from("$CT\nsmall test road\n$\n$ROAD_CRG\nreference_line_start_u = 0.0\nreference_line_end_u = 10.0\nreference_line_increment = 1.0\n");
    s.push_str("long_section_v_right = -1.0\nlong_section_v_left = 1.0\nlong_section_v_increment = 1.0\n$\n");
    s.push_str("$KD_DEFINITION\n#:LRFI\nU:reference line u,m,0.000,1.000\nD:long section 1,m\nD:long section 2,m\nD:long section 3,m\n$\n");
    s.push_str("$$$$$$$$$$$$$$$$$$$$$$$$$$$$$$$$$$$$$$$$$$$$$$$$$$$$$$$$$$$$$$$$$$$$$$$$\n");
    for i in 0..11 {
        s.push_str(&(0..3).map(|j| format!("{:>10}", z(i, j))).collect::<String>());
        s.push('\n');
    }
    s
}

#[test]
fn elevations_no_road_has_are_refused_naming_the_node() {
    let dir = scratch::Scratch::new("crg-values");
    let good = dir.join("good.crg");
    std::fs::write(&good, ascii_crg(|i, _| format!("{:.4}", 0.001 * i as f64))).unwrap();
    let road = CrgRoad::load(&good, 0.0, 0.0, 0.0, 0.0).unwrap();
    assert_eq!(road.grid().dims(), (11, 3));
    for (name, bad) in [("huge", "1.000E+300"), ("one_km", "2000.0000")] {
        let p = dir.join(format!("{name}.crg"));
        std::fs::write(&p, ascii_crg(|i, j| if i == 4 && j == 1 { bad.to_string() } else { "0.0010".to_string() })).unwrap();
        let e = CrgRoad::load(&p, 0.0, 0.0, 0.0, 0.0).unwrap_err().to_string();
        assert!(e.contains(&format!("{name}.crg")) && e.contains("cross section 5, long section 2") && e.contains("is not a road's"), "{name}: {e}");
    }
}

#[test]
fn text_among_the_numbers_all_missing_values_and_missing_rows_are_refused_with_the_line() {
    let dir = scratch::Scratch::new("crg-ascii");
    let load = |name: &str, text: String| {
        let p = dir.join(name);
        std::fs::write(&p, text).unwrap();
        CrgRoad::load(&p, 0.0, 0.0, 0.0, 0.0).map(|_| ()).map_err(|e| e.to_string())
    };
    // The header and definitions take 18 lines, the separator the 19th: cross section i is on line 20 + i.
    let e = load("text.crg", ascii_crg(|i, j| if i == 3 && j == 2 { "road".into() } else { "0.0010".into() })).unwrap_err();
    assert!(e.contains("text.crg") && e.contains("line 23, value 3: `road`"), "{e}");
    let e = load("missing.crg", ascii_crg(|_, _| "*missing*".into())).unwrap_err();
    assert!(e.contains("every one of the 33 values"), "{e}");
    // Five of the eleven cross sections the reference line (0 .. 10 m by 1 m) needs.
    let short: String = ascii_crg(|_, _| "0.0010".into()).lines().take(19 + 5).map(|l| format!("{l}\n")).collect();
    let e = load("short.crg", short).unwrap_err();
    assert!(e.contains("holds 5 cross sections") && e.contains("needs 11"), "{e}");
    // Every file of the OpenCRG distribution in tests/data passes.
    for f in std::fs::read_dir(crg_dir()).unwrap() {
        let p = f.unwrap().path();
        CrgRoad::load(&p, 0.0, 0.0, 0.0, 0.0).unwrap_or_else(|e| panic!("{}: {e}", p.display()));
    }
}
