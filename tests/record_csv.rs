//! Record CSV reading of hand-written files (not produced by the writer): quoted names holding commas and quotes,
//! a UTF-8 byte-order mark, `;` and tab delimiters found from the header or given, CRLF line ends, empty lines,
//! a units row, duplicate columns; names with commas, quotes and line breaks round-trip through the writer; an
//! experiment file's `delimiter` reaches the reader.
use std::path::{Path, PathBuf};
use wheelload::analysis::experiment;
use wheelload::sim::record::{parse_csv, sniff_delimiter, Record};

fn dir() -> PathBuf {
    let d = std::env::temp_dir().join(format!("wl_record_csv_{}", std::process::id()));
    std::fs::create_dir_all(&d).unwrap();
    d
}

fn file(name: &str, text: &str) -> PathBuf {
    let p = dir().join(name);
    std::fs::write(&p, text).unwrap();
    p
}

fn read(name: &str, text: &str) -> Record {
    Record::read_csv(&file(name, text)).unwrap()
}

fn read_err(name: &str, text: &str) -> String {
    Record::read_csv(&file(name, text)).unwrap_err().to_string()
}

#[test]
fn quoted_names_with_commas_and_quotes() {
    let r = read("quoted.csv", "time,\"wheel.FL.Fz, filtered\",\"say \"\"hi\"\"\", plain \n0.0,1.5,2,3\n0.5,\"-4\",5e-3,6\n");
    assert_eq!(r.names, ["wheel.FL.Fz, filtered", "say \"hi\"", "plain"]);
    assert_eq!(r.time, [0.0, 0.5]);
    assert_eq!(r.rows, [vec![1.5, 2.0, 3.0], vec![-4.0, 5e-3, 6.0]]);
    assert_eq!(r.channel("wheel.FL.Fz, filtered").unwrap(), [1.5, -4.0]);
}

#[test]
fn byte_order_mark_is_dropped() {
    let r = read("bom.csv", "\u{feff}time,x\n0,1\n1,2\n");
    assert_eq!(r.names, ["x"]);
    assert_eq!(r.time, [0.0, 1.0]);
    // also before a quoted first name, and with `;`
    let r = read("bom_quoted.csv", "\u{feff}\"time\";\"x\"\n0;1\n");
    assert_eq!((r.names.as_slice(), r.time.as_slice()), (["x".to_string()].as_slice(), [0.0].as_slice()));
}

#[test]
fn semicolon_and_tab_delimiters_with_decimal_points() {
    let r = read("semi.csv", "time;susp.FL.travel;bench.force\n0.000;-0.0125;1234.5\n0.001;1e-3;-2.25\n");
    assert_eq!(r.names, ["susp.FL.travel", "bench.force"]);
    assert_eq!(r.time, [0.0, 0.001]);
    assert_eq!(r.rows, [vec![-0.0125, 1234.5], vec![1e-3, -2.25]]);
    let r = read("tab.csv", "time\tx\ty\n0.5\t1.25\t-3\n");
    assert_eq!((r.names.len(), r.rows[0].as_slice()), (2, [1.25, -3.0].as_slice()));
    // a `;` file whose name holds a comma: both split the header in two, only `;` splits the data line alike
    let text = "time;F, kN\n0.0;1.5\n";
    assert_eq!(sniff_delimiter(text), b';');
    let r = parse_csv(text, Path::new("comma_in_name.csv")).unwrap();
    assert_eq!((r.names[0].as_str(), r.rows[0][0]), ("F, kN", 1.5));
    assert_eq!(sniff_delimiter("time,a;b\n0,1\n"), b',');
    assert_eq!(sniff_delimiter("time\n0\n"), b',');
}

#[test]
fn delimiter_given_explicitly() {
    let p = file("pipe.csv", "time|x\n0|1\n0.5|2\n");
    let e = Record::read_csv(&p).unwrap_err().to_string();
    assert!(e.contains("pipe.csv:1") && e.contains("no `time` column"), "{e}");
    let r = Record::read_csv_with(&p, Some(b'|')).unwrap();
    assert_eq!((r.names.as_slice(), r.channel("x").unwrap()), (["x".to_string()].as_slice(), vec![1.0, 2.0]));
    // given `;` where the header alone would suggest `,`
    let p = file("forced.csv", "time;a,b\n0;1\n");
    assert_eq!(Record::read_csv_with(&p, Some(b';')).unwrap().names, ["a,b"]);
}

#[test]
fn duplicate_column_is_an_error_naming_it_and_the_file() {
    let e = read_err("dup.csv", "time,susp.FL.travel,bench.force,susp.FL.travel\n0,1,2,3\n");
    assert!(e.contains("dup.csv:1") && e.contains("`susp.FL.travel`") && e.contains("more than once"), "{e}");
    let e = read_err("dup_time.csv", "\n\ntime;x;time\n0;1;2\n");
    assert!(e.contains("dup_time.csv:3") && e.contains("`time`"), "{e}");
    // the same name once quoted, once not, is still the same name
    let e = read_err("dup_quoted.csv", "time,\"a,b\",a,\"a,b\"\n0,1,2,3\n");
    assert!(e.contains("`a,b`"), "{e}");
}

#[test]
fn crlf_line_ends_and_empty_lines() {
    let r = read("crlf.csv", "time,x,y\r\n\r\n0.0,1,2\r\n   \r\n0.5,3,4\r\n");
    assert_eq!(r.names, ["x", "y"]);
    assert_eq!(r.time, [0.0, 0.5]);
    assert_eq!(r.rows, [vec![1.0, 2.0], vec![3.0, 4.0]]);
    // line numbers count the empty lines and the CRLF pairs once
    let e = read_err("crlf_bad.csv", "time,x\r\n0,1\r\n\r\n0.5,abc\r\n");
    assert!(e.contains("crlf_bad.csv:4") && e.contains("`abc`") && e.contains("`x`"), "{e}");
    let e = read_err("crlf_ragged.csv", "time;x\r\n0;1\r\n0.5;2;3\r\n");
    assert!(e.contains("crlf_ragged.csv:3") && e.contains("3 fields, the header has 2"), "{e}");
    assert!(read_err("blank.csv", "\n  \n\n").contains("empty file"));
}

#[test]
fn units_row() {
    let r = read("units.csv", "F_kN;time;\"stroke, mm\"\r\nkN;s;mm\r\n1.5;0.0;-2\r\n2.5;0.01;3\r\n");
    assert_eq!(r.names, ["F_kN", "stroke, mm"]);
    assert_eq!(r.units, ["kN", "mm"]);
    assert_eq!(r.time, [0.0, 0.01]);
    assert_eq!(r.channel("stroke, mm").unwrap(), [-2.0, 3.0]);
    let r = read("units_quoted.csv", "time,M\n\"s\",\"N,m\"\n0,1\n");
    assert_eq!(r.units, ["N,m"]);
    // only the second line can be units
    let e = read_err("units_late.csv", "time,x\n0,1\ns,m\n");
    assert!(e.contains("units_late.csv:3") && e.contains("`s` is not a number"), "{e}");
}

#[test]
fn names_with_commas_quotes_and_line_breaks_round_trip() {
    let mut r = Record::new(&["a,b", "say \"x\"", "two\nlines", "semi;colon", "plain"], &[]);
    r.push(0.0, &[0.1, -1e-300, f64::INFINITY, 3.0, 4.0]);
    r.push(1.0 / 3.0, &[2.5, 0.0, -0.0, f64::MAX, 1e21]);
    let p = dir().join("rt_names.csv");
    r.write_csv(&p).unwrap();
    let text = std::fs::read_to_string(&p).unwrap();
    assert!(text.starts_with("time,\"a,b\",\"say \"\"x\"\"\",\"two\nlines\",semi;colon,plain\n0.0,0.1,-1e-300,inf,3.0,4.0\n"), "{text}");
    let back = Record::read_csv(&p).unwrap();
    assert_eq!(back, r);
    assert!(back.rows[1][2].is_sign_negative());
}

#[test]
fn experiment_delimiter_reaches_the_reader() {
    let d = dir().join("exp_delim");
    std::fs::create_dir_all(&d).unwrap();
    // a `;`-separated bench record in mm and kN, 2 s at 50 Hz, with quoted column names holding `;` and `,`
    let mut csv = String::from("time;\"stroke;mm\";\"F, kN\"\n");
    for k in 0..100 {
        csv.push_str(&format!("{:?};{:?};{:?}\n", k as f64 * 0.02, k as f64 * 0.1, -(k as f64) * 0.001));
    }
    std::fs::write(d.join("meas.csv"), csv).unwrap();
    let exp = |extra: &str| {
        let p = d.join("exp.toml");
        std::fs::write(
            &p,
            format!(
                "rig = \"suspension_bench\"\nmeasurements = \"meas.csv\"\n{extra}\ncorner = \"FL\"\ndrive = [\"susp.FL.travel\"]\n\
                 compare = [\"bench.force\"]\n[channels.\"susp.FL.travel\"]\ncolumn = \"stroke;mm\"\nunit = \"mm\"\n\
                 [channels.\"bench.force\"]\ncolumn = \"F, kN\"\nunit = \"kN\"\n"
            ),
        )
        .unwrap();
        experiment::load(&p)
    };
    for extra in ["delimiter = \";\"", ""] {
        let e = exp(extra).unwrap();
        let z = e.meas.channel("susp.FL.travel").unwrap();
        let f = e.meas.channel("bench.force").unwrap();
        assert_eq!(z.len(), 100);
        assert!((z[10] - 1e-3).abs() < 1e-15 && (f[10] + 10.0).abs() < 1e-12, "{} {}", z[10], f[10]);
    }
    // a wrong delimiter given is used as given: the columns are not found
    let e = wheelload::error::chain(&exp("delimiter = \",\"").unwrap_err());
    assert!(e.contains("no `time` column") || e.contains("no column"), "{e}");
    let e = exp("delimiter = \";;\"").unwrap_err();
    assert!(matches!(&e, experiment::ExperimentError::Field { field, .. } if field == "delimiter") && e.to_string().contains("one ASCII character"), "{e}");
}
