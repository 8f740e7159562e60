//! Where a run's samples go as they are produced: into memory (a [`Record`]), onto disk as CSV ([`CsvStream`],
//! the format of `Record::write_csv`), or to both ([`Tee`]). A run streamed to disk holds no sample in memory, so
//! its memory does not grow with its duration.
use crate::sim::record::Record;
use std::fmt::Write as _;
use std::io;

/// Receives a run's channels, then its samples in time order.
pub trait RecordSink {
    /// Once, before the first sample: the channels' names and units (`time` not among them).
    fn start(&mut self, names: &[&str], units: &[&str]) -> io::Result<()>;
    /// One sample: `values[j]` of channel `names[j]` at time `t` (s).
    fn push(&mut self, t: f64, values: &[f64]) -> io::Result<()>;
}

impl RecordSink for Record {
    fn start(&mut self, names: &[&str], units: &[&str]) -> io::Result<()> {
        *self = Record::new(names, units);
        Ok(())
    }

    fn push(&mut self, t: f64, values: &[f64]) -> io::Result<()> {
        Record::push(self, t, values);
        Ok(())
    }
}

/// Both sinks, in order.
pub struct Tee<'a>(pub &'a mut dyn RecordSink, pub &'a mut dyn RecordSink);

impl RecordSink for Tee<'_> {
    fn start(&mut self, names: &[&str], units: &[&str]) -> io::Result<()> {
        self.0.start(names, units)?;
        self.1.start(names, units)
    }

    fn push(&mut self, t: f64, values: &[f64]) -> io::Result<()> {
        self.0.push(t, values)?;
        self.1.push(t, values)
    }
}

/// CSV text as `Record::write_csv` writes it: a header of `time` and the names, then a line per sample with
/// numbers in Rust's shortest round-trip form. Buffered; `finish` flushes.
pub struct CsvStream<W: io::Write> {
    writer: csv::Writer<W>,
    cell: String,
}

impl<W: io::Write> CsvStream<W> {
    pub fn new(out: W) -> CsvStream<W> {
        CsvStream { writer: csv::WriterBuilder::new().buffer_capacity(1 << 16).from_writer(out), cell: String::with_capacity(32) }
    }

    /// Flushes what is buffered.
    pub fn finish(mut self) -> io::Result<()> {
        self.writer.flush()
    }
}

impl<W: io::Write> RecordSink for CsvStream<W> {
    fn start(&mut self, names: &[&str], _units: &[&str]) -> io::Result<()> {
        self.writer.write_record(std::iter::once("time").chain(names.iter().copied()))?;
        Ok(())
    }

    fn push(&mut self, t: f64, values: &[f64]) -> io::Result<()> {
        for v in std::iter::once(&t).chain(values) {
            self.cell.clear();
            let _ = write!(self.cell, "{v:?}");
            self.writer.write_field(&self.cell)?;
        }
        self.writer.write_record(None::<&[u8]>)?;
        Ok(())
    }
}
