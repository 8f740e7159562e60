//! Time-history record: named channels sampled at common instants, with CSV read and write (the `csv` crate).
//!
//! Format (docs/architecture.md §3): a header line of channel names, the first column named `time` (s), then one
//! line per sample. Values are SI (rad, m/s, N ...); units are not stored in the file, the channel name is the key.
//!
//! Writing: comma separated, `\n` line ends; a name holding a comma, a quote or a line break is quoted (`"a,b"`, an
//! inner quote doubled). Numbers are written in Rust's shortest round-trip form (`{:?}`, e.g. `0.1`, `1e-7`,
//! `-3.25`, `NaN`, `inf`), so `read_csv(write_csv(r)) == r` bit for bit (names, time and values; a NaN comes back as
//! the canonical NaN). Writing goes to a temporary file in the target directory which is then renamed: an error
//! leaves no partial output.
//!
//! Reading: RFC 4180 quoting, a leading UTF-8 byte-order mark dropped, `\n` or `\r\n` line ends, empty lines
//! skipped, white space around a cell trimmed. The delimiter is given ([`Record::read_csv_with`]) or found from the
//! header line ([`sniff_delimiter`]: of `,`, `;` and tab, the one that splits the header into the most fields and
//! the first data line into as many). An optional second line whose first cell is not a number (e.g. `s,rad/s,N`)
//! is taken as a units row; the `time` column may be anywhere; a column name given twice is an error. Errors name
//! the file and the 1-based line.
//! Limits: a `Record` is held in memory (a run streams to disk through `record_sink` instead); numbers need a
//! decimal point (`0.5`, not `0,5`, also in `;`-separated files); names lose surrounding white space.
use std::collections::HashSet;
use std::io::Write as _;
use std::path::{Path, PathBuf};

/// Errors of CSV reading and writing; each names the file and, for content errors, the line (1-based).
#[derive(Debug, thiserror::Error)]
pub enum RecordError {
    #[error("{path}: {cause}")]
    Io { path: PathBuf, cause: std::io::Error },
    #[error("{path}:{line}: {msg}")]
    Parse { path: PathBuf, line: usize, msg: String },
}

/// Sampled channels: `rows[k][j]` is channel `names[j]` (unit `units[j]`) at `time[k]` (s). `time` is not in `names`.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Record {
    pub names: Vec<String>,
    pub units: Vec<String>,
    pub time: Vec<f64>,
    pub rows: Vec<Vec<f64>>,
}

impl Record {
    /// Empty record with the given channel names and units (`units` may be empty: all units become "").
    pub fn new(names: &[&str], units: &[&str]) -> Record {
        let units = if units.is_empty() { vec![""; names.len()] } else { units.to_vec() };
        assert_eq!(names.len(), units.len(), "Record::new: names and units differ in length");
        Record {
            names: names.iter().map(|s| s.to_string()).collect(),
            units: units.iter().map(|s| s.to_string()).collect(),
            time: Vec::new(),
            rows: Vec::new(),
        }
    }

    /// Number of samples.
    pub fn len(&self) -> usize {
        self.time.len()
    }

    pub fn is_empty(&self) -> bool {
        self.time.is_empty()
    }

    /// Column index of a channel (not `time`).
    pub fn index(&self, name: &str) -> Option<usize> {
        self.names.iter().position(|n| n == name)
    }

    /// Append one sample. Panics if `values.len() != names.len()` (a programming error, not an input error).
    pub fn push(&mut self, t: f64, values: &[f64]) {
        assert_eq!(values.len(), self.names.len(), "Record::push: {} values for {} channels", values.len(), self.names.len());
        self.time.push(t);
        self.rows.push(values.to_vec());
    }

    /// Copy of one channel's samples; `"time"` gives the time vector.
    /// The unit a channel's units row gives ("" without one).
    pub fn unit(&self, name: &str) -> Option<&str> {
        self.index(name).map(|j| self.units[j].as_str())
    }

    pub fn channel(&self, name: &str) -> Option<Vec<f64>> {
        if name == "time" {
            return Some(self.time.clone());
        }
        let j = self.index(name)?;
        Some(self.rows.iter().map(|r| r[j]).collect())
    }

    /// The worst change of the wheel loads (`wheel.*.Fx` … `Mz`) against a `reference` run of the same
    /// manoeuvre: (RMS difference over the channel's range, channel). Compared at this record's instants (the
    /// reference interpolated where it does not sample there); channels with a range below 1 N (or N·m) are
    /// skipped. The measure of how much a step size changes the result.
    pub fn wheel_load_change(&self, reference: &Record) -> (f64, String) {
        let loads = self.names.iter().filter(|n| n.starts_with("wheel.") && [".Fx", ".Fy", ".Fz", ".Mx", ".My", ".Mz"].iter().any(|s| n.ends_with(s)));
        loads.map(|n| (self.wheel_load_change_of(reference, n), n.clone())).fold((0.0, String::new()), |w, c| if c.0 > w.0 { c } else { w })
    }

    /// RMS difference over range of one channel against a `reference` run (see [`Record::wheel_load_change`]);
    /// 0 for a channel of range below 1 or missing in either record.
    pub fn wheel_load_change_of(&self, reference: &Record, name: &str) -> f64 {
        let (Some(a), Some(r)) = (self.channel(name), reference.channel(name)) else { return 0.0 };
        let b = interp(&reference.time, &r, &self.time);
        let range = a.iter().cloned().fold(f64::MIN, f64::max) - a.iter().cloned().fold(f64::MAX, f64::min);
        if !(range > 1.0) {
            return 0.0;
        }
        (a.iter().zip(&b).map(|(x, y)| (x - y).powi(2)).sum::<f64>() / a.len() as f64).sqrt() / range
    }

    /// Write as CSV (temporary file in the same directory, then rename; `crate::output::write_with`).
    pub fn write_csv(&self, path: &Path) -> Result<(), RecordError> {
        write_atomic_with(path, |f| self.write_csv_into(f))
    }

    /// The CSV text into an open file (`record_sink::CsvStream`).
    pub fn write_csv_into(&self, f: &mut std::fs::File) -> std::io::Result<()> {
        use crate::sim::record_sink::{CsvStream, RecordSink};
        let mut w = CsvStream::new(f);
        let names: Vec<&str> = self.names.iter().map(String::as_str).collect();
        w.start(&names, &[])?;
        for (t, row) in self.time.iter().zip(&self.rows) {
            w.push(*t, row)?;
        }
        w.finish()
    }

    /// Read a CSV written by [`Record::write_csv`] or any CSV with a header line and a `time` column, its delimiter
    /// found from the header (see the module doc).
    pub fn read_csv(path: &Path) -> Result<Record, RecordError> {
        Self::read_csv_with(path, None)
    }

    /// As [`Record::read_csv`] with the delimiter given (`Some(b';')`) or found from the header (`None`).
    pub fn read_csv_with(path: &Path, delimiter: Option<u8>) -> Result<Record, RecordError> {
        let text = crate::input::read_to_string(path).map_err(|cause| RecordError::Io { path: path.to_path_buf(), cause })?;
        parse_csv_with(&text, path, delimiter)
    }
}

/// Delimiters [`sniff_delimiter`] chooses from, the first preferred on a tie.
pub const DELIMITERS: [u8; 3] = [b',', b';', b'\t'];

fn reader(text: &str, delimiter: u8) -> csv::Reader<&[u8]> {
    csv::ReaderBuilder::new().delimiter(delimiter).has_headers(false).flexible(true).trim(csv::Trim::All).from_reader(text.as_bytes())
}

/// A line of white space only (the csv reader itself skips lines that are empty).
fn is_blank(r: &csv::StringRecord) -> bool {
    r.len() == 1 && r[0].is_empty()
}

/// The delimiter of a CSV text (without byte-order mark): of [`DELIMITERS`], the one that splits the first
/// non-empty line (the header) into the most fields while splitting the next one into as many; when none
/// does, the one giving the header the most fields; `,` for a single column.
pub fn sniff_delimiter(text: &str) -> u8 {
    let mut best = (DELIMITERS[0], false, 0);
    for d in DELIMITERS {
        let mut counts = reader(text, d).into_records().filter_map(Result::ok).filter(|r| !is_blank(r)).take(2).map(|r| r.len());
        let Some(header) = counts.next() else { return DELIMITERS[0] };
        let consistent = counts.next().is_none_or(|n| n == header);
        if (consistent, header) > (best.1, best.2) {
            best = (d, consistent, header);
        }
    }
    best.0
}

/// The 1-based line of a record from its position, counted in `text` (positions ascending). The reader's own
/// position points before the empty lines it skipped, so they are stepped over first.
fn line_counter(text: &str) -> impl FnMut(Option<&csv::Position>) -> usize + '_ {
    let (mut at, mut line) = (0, 1);
    move |pos| {
        let Some(pos) = pos else { return line };
        let bytes = text.as_bytes();
        let mut start = (pos.byte() as usize).clamp(at, bytes.len());
        while start < bytes.len() && matches!(bytes[start], b'\r' | b'\n') {
            start += 1;
        }
        line += bytes[at..start].iter().filter(|&&b| b == b'\n').count();
        at = start;
        line
    }
}

/// Parse CSV text, its delimiter found from the header; `path` is only used in error messages.
pub fn parse_csv(text: &str, path: &Path) -> Result<Record, RecordError> {
    parse_csv_with(text, path, None)
}

/// Parse CSV text with the delimiter given or (`None`) found from the header; `path` is only used in error messages.
pub fn parse_csv_with(text: &str, path: &Path, delimiter: Option<u8>) -> Result<Record, RecordError> {
    let err = |line: usize, msg: String| RecordError::Parse { path: path.to_path_buf(), line, msg };
    let text = text.strip_prefix('\u{feff}').unwrap_or(text);
    let delimiter = delimiter.unwrap_or_else(|| sniff_delimiter(text));
    let mut line_of = line_counter(text);
    let mut records = reader(text, delimiter).into_records().filter(|r| !r.as_ref().is_ok_and(is_blank)).map(|r| match r {
        Ok(r) => Ok((line_of(r.position()), r)),
        Err(e) => Err(err(line_of(e.position()), e.to_string())),
    });
    let (hl, header) = records.next().transpose()?.ok_or_else(|| err(1, "empty file, expected a header line of channel names".into()))?;
    let header: Vec<&str> = header.iter().collect();
    let mut seen = HashSet::new();
    if let Some(dup) = header.iter().find(|h| !seen.insert(**h)) {
        return Err(err(hl, format!("column `{dup}` appears more than once in the header")));
    }
    let tcol = header.iter().position(|h| *h == "time").ok_or_else(|| err(hl, "no `time` column in the header".into()))?;
    let names: Vec<String> = header.iter().enumerate().filter(|(j, _)| *j != tcol).map(|(_, h)| h.to_string()).collect();
    let mut rec = Record { names, units: vec![String::new(); header.len() - 1], time: Vec::new(), rows: Vec::new() };
    let mut first = true;
    for r in records {
        let (ln, cells) = r?;
        if cells.len() != header.len() {
            return Err(err(ln, format!("{} fields, the header has {}", cells.len(), header.len())));
        }
        if first && cells[0].parse::<f64>().is_err() {
            // units row
            rec.units = cells.iter().enumerate().filter(|(j, _)| *j != tcol).map(|(_, c)| c.to_string()).collect();
            first = false;
            continue;
        }
        first = false;
        let mut row = Vec::with_capacity(cells.len() - 1);
        let mut t = 0.0;
        for (j, c) in cells.iter().enumerate() {
            let v: f64 = c.parse().map_err(|_| err(ln, format!("column `{}`: `{}` is not a number", header[j], c)))?;
            if j == tcol {
                t = v;
            } else {
                row.push(v);
            }
        }
        rec.time.push(t);
        rec.rows.push(row);
    }
    Ok(rec)
}

/// Write bytes to `path` through a temporary file in the same directory and a rename.
pub fn write_atomic(path: &Path, bytes: &[u8]) -> Result<(), RecordError> {
    write_atomic_with(path, |f| f.write_all(bytes))
}

/// Write to `path` through a temporary file beside it, filled by `write` (`crate::output::write_with`: renamed
/// over it at once, or with the command's other outputs); on any error `path` is left as it was.
pub fn write_atomic_with(path: &Path, write: impl FnOnce(&mut std::fs::File) -> std::io::Result<()>) -> Result<(), RecordError> {
    crate::output::write_with(path, write).map_err(|cause| RecordError::Io { path: path.to_path_buf(), cause })
}

/// Linear interpolation of (t, y) at the instants `at` (end values held outside).
pub fn interp(t: &[f64], y: &[f64], at: &[f64]) -> Vec<f64> {
    let mut j = 0;
    at.iter()
        .map(|&x| {
            if x <= t[0] {
                return y[0];
            }
            if x >= t[t.len() - 1] {
                return y[y.len() - 1];
            }
            while j + 1 < t.len() && t[j + 1] < x {
                j += 1;
            }
            while j > 0 && t[j] > x {
                j -= 1;
            }
            let (t0, t1) = (t[j], t[j + 1]);
            y[j] + (y[j + 1] - y[j]) * (x - t0) / (t1 - t0)
        })
        .collect()
}
