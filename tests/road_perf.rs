//! Cost of one `Road::height` call per road kind (ns), measured on a moving 4-wheel pattern
//! (wheelbase 2.7 m, track 1.6 m, 1 mm per step). Ignored by default; run with
//! `cargo test --release --test road_perf -- --ignored --nocapture`. No assertion on time.

use std::hint::black_box;
use std::path::Path;
use std::time::Instant;

use wheelload::model::road::{Road, RoadSpec};

fn time_per_call(road: &dyn Road, x_end: f64) -> f64 {
    let steps = 250_000usize;
    let wheels = [(2.7, 0.8), (2.7, -0.8), (0.0, 0.8), (0.0, -0.8)];
    let t0 = Instant::now();
    let mut acc = 0.0;
    for i in 0..steps {
        let x = (i as f64 * 1e-3) % x_end;
        for (dx, y) in wheels {
            acc += road.height(black_box(x + dx), black_box(y));
        }
    }
    black_box(acc);
    t0.elapsed().as_secs_f64() * 1e9 / (4 * steps) as f64
}

#[test]
#[ignore]
fn height_call_cost() {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/data/crg");
    let specs = [
        ("flat", "kind = \"flat\"", 100.0),
        ("trapezoid_bump", "kind = \"trapezoid_bump\"\nx_start = 20.0\nheight = 0.06", 100.0),
        ("half_round_cleat", "kind = \"half_round_cleat\"\nx_start = 20.0\nradius = 0.05", 100.0),
        ("iso8608 C, 1 km", "kind = \"iso8608\"\nclass = \"C\"", 1000.0),
        ("iso8608 C coherent", "kind = \"iso8608\"\nclass = \"C\"\ncoupling = \"coherent\"", 1000.0),
        ("crg halfround_2in (straight)", "kind = \"crg\"\nfile = \"halfround_2in.crg\"", 95.0),
        ("crg rms course (straight)", "kind = \"crg\"\nfile = \"detrended_rms_course_1in.crg\"", 500.0),
        ("crg curved_banked_sloped", "kind = \"crg\"\nfile = \"handmade_curved_banked_sloped.crg\"", 19.0),
    ];
    for (name, text, x_end) in specs {
        let spec: RoadSpec = toml::from_str(text).unwrap();
        let t0 = Instant::now();
        let road = spec.build(&dir).unwrap();
        let build_ms = t0.elapsed().as_secs_f64() * 1e3;
        let ns = time_per_call(road.as_ref(), x_end);
        eprintln!("{name:32} build {build_ms:8.2} ms   height {ns:6.1} ns/call");
    }
}
