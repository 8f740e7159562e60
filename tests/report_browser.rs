//! The report page in a real browser: headless Chromium (the Debian package `scripts/setup.sh` installs) lays the
//! page out and a check appended to a copy of it reads back what was drawn: every figure's chart has a size and
//! drawn strokes, its legend sits below the plotting area (clear of the data), the residual maps have their
//! colour bars, the residual tests have both correlation charts per channel, and the page raised no error; the sweep
//! summary draws a dot per run in each scatter chart (every metric against every factor) and the bars of each damage
//! histogram (every wheel-load channel of every wheel).

#[path = "common/cli.rs"]
mod common_cli;
use common_cli::{scratch_in, wheelload, Scratch};
use std::path::{Path, PathBuf};
use std::process::Command;
use wheelload::analysis::synthetic::BenchData;
use wheelload::model::vehicle::Vehicle;

fn scratch(name: &str) -> Scratch {
    scratch_in("browser", name)
}

/// The browser's measurements of the page, appended as a script to a copy (the page itself has none).
const CHECK: &str = r#"<script>
(() => {
  const errors = [];
  window.addEventListener('error', e => errors.push(String(e.message)));
  const figures = [...document.querySelectorAll('figure')].map(f => {
    const svg = f.querySelector('svg');
    const box = svg ? svg.getBoundingClientRect() : { width: 0, height: 0, bottom: 0 };
    const all = svg ? [...svg.querySelectorAll('polyline')] : [];
    const lines = all.filter(p => p.getTotalLength() > 0);
    // Data curves have many points (axes and ticks two); a correlation chart's stems are its 2-px strokes (one
    // per lag, of zero length where the value is), its band the red dashes.
    const curves = lines.filter(p => p.points.length >= 10).length;
    const stems = all.filter(p => p.getAttribute('stroke-width') === '2').length;
    const dashes = lines.filter(p => p.getAttribute('stroke').toUpperCase() === '#FF0000').length;
    const keys = f.querySelectorAll('.legend .key').length;
    const legend = f.querySelector('.legend');
    const below = legend ? legend.getBoundingClientRect().top >= box.bottom - 0.5 : false;
    const title = svg && svg.querySelector('text') ? svg.querySelector('text').textContent : '';
    // A scatter chart's dots, a histogram's bars (the chart's background is a rectangle too).
    const dots = svg ? svg.querySelectorAll('circle').length : 0;
    const rects = svg ? [...svg.querySelectorAll('rect')].filter(r => r.getBoundingClientRect().height > 0).length : 0;
    return { width: box.width, height: box.height, curves, stems, dashes, keys, legend_below: below, title: title.trim(), dots, rects };
  });
  const bars = [...document.querySelectorAll('.colourbar .bar')].filter(b => b.getBoundingClientRect().width > 0).length;
  const out = document.createElement('pre');
  out.id = 'browser-check';
  out.textContent = JSON.stringify({ figures, bars, errors });
  document.body.appendChild(out);
})();
</script>"#;

fn chromium() -> PathBuf {
    ["chromium", "chromium-browser", "google-chrome"]
        .iter()
        .find_map(|b| which(b))
        .expect("headless Chromium is needed for this test: `bash scripts/setup.sh` installs the Debian package `chromium`")
}

fn which(bin: &str) -> Option<PathBuf> {
    std::env::var_os("PATH").and_then(|p| std::env::split_paths(&p).map(|d| d.join(bin)).find(|f| f.is_file()))
}

/// What Chromium measured on `page`, and its console's error lines.
fn measure(page: &Path) -> (serde_json::Value, Vec<String>) {
    let text = std::fs::read_to_string(page).unwrap();
    let checked = page.with_file_name("checked.html");
    std::fs::write(&checked, text.replace("</body>", &format!("{CHECK}</body>"))).unwrap();
    let o = Command::new(chromium())
        .args(["--headless", "--no-sandbox", "--disable-gpu", "--disable-dev-shm-usage", "--enable-logging=stderr", "--v=0", "--window-size=1400,1000"])
        .arg(format!("--user-data-dir={}", page.with_file_name("profile").display()))
        .arg("--dump-dom")
        .arg(format!("file://{}", checked.display()))
        .output()
        .unwrap();
    assert!(o.status.success(), "chromium: {}", String::from_utf8_lossy(&o.stderr));
    let dom = String::from_utf8_lossy(&o.stdout);
    let start = dom.find("<pre id=\"browser-check\">").expect("the check ran") + "<pre id=\"browser-check\">".len();
    let json = &dom[start..start + dom[start..].find("</pre>").unwrap()];
    let json = json.replace("&quot;", "\"").replace("&amp;", "&").replace("&lt;", "<").replace("&gt;", ">");
    let console: Vec<String> = String::from_utf8_lossy(&o.stderr)
        .lines()
        .filter(|l| l.contains("CONSOLE") && (l.contains("ERROR") || l.contains("Uncaught")))
        .map(str::to_string)
        .collect();
    (serde_json::from_str(&json).unwrap_or_else(|e| panic!("{e}: {json}")), console)
}

#[test]
fn every_figure_of_the_report_is_drawn_with_its_legend_below_it_and_the_page_has_no_errors() {
    let d = scratch("report");
    let exp = BenchData { hidden: &["effects.strut_friction.enabled=true"], seed: 11, ..BenchData::default() }.write(&Vehicle::default_car(), &d).unwrap();
    let page = d.join("report.html");
    let json = d.join("report.json");
    let o = wheelload().arg("report").arg(&exp).arg("--out").arg(&page).arg("--json").arg(&json).output().unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let v: serde_json::Value = serde_json::from_str(&std::fs::read_to_string(&json).unwrap()).unwrap();
    let tests = v["diagnosis"]["residual_tests"].as_array().expect("residual_tests in the JSON");
    let (m, console) = measure(&page);
    println!("{m}");
    let figures = m["figures"].as_array().unwrap();
    // The bench's overlays (whole record, worst window), its force-travel loop, and two correlation charts per channel.
    assert!(figures.len() >= 3 + 2 * tests.len(), "{} figures", figures.len());
    for f in figures {
        assert!(f["width"].as_f64().unwrap() > 300.0 && f["height"].as_f64().unwrap() > 200.0, "a figure without a size: {f}");
        let correlation = f["title"].as_str().unwrap().contains("correlation");
        // Every legend entry is drawn: a curve each, or (correlations) the stems and the two dashed band lines.
        let count = |k: &str| f[k].as_u64().unwrap();
        let drawn = if correlation { count("stems") >= 25 && count("dashes") >= 20 } else { count("curves") >= count("keys") };
        assert!(drawn && f["keys"].as_u64().unwrap() >= 2, "a figure with a series not drawn: {f}");
        assert!(f["legend_below"].as_bool().unwrap(), "a legend over the plotting area: {f}");
        assert!(!f["title"].as_str().unwrap().is_empty(), "a figure without a title: {f}");
    }
    let titled = |what: &str| figures.iter().filter(|f| f["title"].as_str().unwrap().contains(what)).count();
    // The re-tuned baseline's tests, and the refitted model's (the report refits the diagnosed effect).
    assert_eq!(titled("autocorrelation"), 2 * tests.len());
    assert_eq!(titled("cross-correlation"), 2 * tests.len());
    // A correlation chart draws a stem per lag.
    let acf = figures.iter().find(|f| f["title"].as_str().unwrap().contains("autocorrelation")).unwrap();
    assert_eq!(acf["stems"].as_u64().unwrap(), tests[0]["autocorrelation"]["lags"].as_array().unwrap().len() as u64, "{acf}");
    let ccf = figures.iter().find(|f| f["title"].as_str().unwrap().contains("cross-correlation")).unwrap();
    assert_eq!(ccf["stems"].as_u64().unwrap(), tests[0]["cross_correlation"]["lags"].as_array().unwrap().len() as u64, "{ccf}");
    assert!(m["bars"].as_u64().unwrap() >= 1, "residual maps without a colour bar");
    assert!(m["errors"].as_array().unwrap().is_empty() && console.is_empty(), "page errors: {} {console:?}", m["errors"]);
}

#[test]
fn every_figure_of_the_sweep_summary_is_drawn_and_the_page_has_no_errors() {
    let d = scratch("sweep");
    let spec = d.join("spec.toml");
    std::fs::write(&spec, wheelload().args(["sweep", "--example"]).output().unwrap().stdout).unwrap();
    let out = d.join("out");
    let o = wheelload().arg("sweep").arg(&spec).arg("--out").arg(&out).arg("--quiet").output().unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let (m, console) = measure(&out.join("summary.html"));
    let figures = m["figures"].as_array().unwrap();
    // The example: 12 runs, 3 factors. Every metric of the table (the columns after `error`) against each factor
    // in a small scatter chart; each wheel's Fz peak and damage against each factor with axes; a damage histogram
    // per wheel and wheel-load channel.
    let header = std::fs::read_to_string(out.join("runs.csv")).unwrap().lines().next().unwrap().to_string();
    let columns: Vec<&str> = header.split(',').collect();
    let metrics = &columns[columns.iter().position(|c| *c == "error").unwrap() + 1..];
    let damage_channels = metrics.iter().filter(|c| c.starts_with("wheel.") && c.ends_with(".damage")).count();
    assert_eq!(damage_channels, 4 * 6, "{header}");
    let scatters: Vec<_> = figures.iter().filter(|f| f["dots"].as_u64().unwrap() > 0).collect();
    let (small, large): (Vec<&serde_json::Value>, Vec<_>) = scatters.iter().copied().partition(|f| f["width"].as_f64().unwrap() < 150.0);
    let histograms: Vec<_> = figures.iter().filter(|f| f["dots"].as_u64().unwrap() == 0).collect();
    assert_eq!((small.len(), large.len(), histograms.len()), (metrics.len() * 3, 4 * 2 * 3, damage_channels), "{m}");
    for f in &scatters {
        assert!(f["width"].as_f64().unwrap() > 100.0 && f["dots"].as_u64().unwrap() == 12, "a scatter chart with a dot per run: {f}");
    }
    for f in &histograms {
        assert!(
            f["width"].as_f64().unwrap() > 100.0 && f["rects"].as_u64().unwrap() >= 3 && f["title"].as_str().unwrap().ends_with(".damage"),
            "a histogram with its bars: {f}"
        );
    }
    let page = std::fs::read_to_string(out.join("summary.html")).unwrap();
    assert!(page.contains("<table class=ranking>") && page.contains("<td>wheel.FL.Fz.peak</td>"), "the ranking table");
    for factor in ["axle.front.spring.rate", "body.mass", "maneuver.initial_speed"] {
        assert!(page.contains(&format!("<th>{factor}<br>")), "a column for the factor {factor}");
    }
    assert!(m["errors"].as_array().unwrap().is_empty() && console.is_empty(), "page errors: {} {console:?}", m["errors"]);
}
