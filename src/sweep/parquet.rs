//! The sweep table as Parquet (`DIR/runs.parquet`), the columns of `runs.csv` with types: `run` and `point`
//! INT64; the manoeuvre, status, error and text factors UTF-8 strings; numeric factors and metrics DOUBLE, null
//! where a run has none (a failed run's metrics). One row group, uncompressed.

use super::case::Row;
use super::error::SweepError;
use super::table::metric_columns;
use parquet::basic::{LogicalType, Repetition, Type as Physical};
use parquet::data_type::{ByteArray, ByteArrayType, DoubleType, Int64Type};
use parquet::file::properties::WriterProperties;
use parquet::file::writer::SerializedFileWriter;
use parquet::schema::types::Type;
use std::io::Write;
use std::path::Path;
use std::sync::Arc;

/// A column's values, None for null.
enum Column {
    Int(Vec<i64>),
    Text(Vec<Option<String>>),
    Real(Vec<Option<f64>>),
}

pub fn write(path: &Path, factors: &[String], rows: &[Row]) -> Result<(), SweepError> {
    let bytes = encode(factors, rows).map_err(|e| SweepError::Io { path: path.to_path_buf(), cause: std::io::Error::other(e.to_string()) })?;
    crate::output::write_with(path, |f| f.write_all(&bytes)).map_err(|cause| SweepError::Io { path: path.to_path_buf(), cause })
}

fn columns(factors: &[String], rows: &[Row]) -> Vec<(String, Column)> {
    let text = |f: &dyn Fn(&Row) -> Option<String>| Column::Text(rows.iter().map(f).collect());
    let mut cols = vec![
        ("run".to_string(), Column::Int(rows.iter().map(|r| r.run as i64).collect())),
        ("point".to_string(), Column::Int(rows.iter().map(|r| r.point as i64).collect())),
        ("maneuver".to_string(), text(&|r| Some(r.maneuver.clone()))),
    ];
    for (j, key) in factors.iter().enumerate() {
        let value = |r: &Row| r.values.get(j).cloned();
        let is_text = rows.iter().any(|r| value(r).is_some_and(|v| v.is_string()));
        let col = if is_text {
            text(&|r| value(r).map(|v| v.as_str().map(str::to_string).unwrap_or_else(|| v.to_string())))
        } else {
            Column::Real(rows.iter().map(|r| value(r).and_then(|v| v.as_f64())).collect())
        };
        cols.push((key.clone(), col));
    }
    cols.push(("status".into(), text(&|r| Some(r.status.clone()))));
    cols.push(("error".into(), text(&|r| Some(r.error.clone()))));
    for m in metric_columns(rows) {
        let col = Column::Real(rows.iter().map(|r| r.metrics.iter().find(|(n, _)| *n == m).and_then(|(_, v)| *v)).collect());
        cols.push((m, col));
    }
    cols
}

fn encode(factors: &[String], rows: &[Row]) -> parquet::errors::Result<Vec<u8>> {
    let cols = columns(factors, rows);
    let fields = cols
        .iter()
        .map(|(name, c)| {
            let b = match c {
                Column::Int(_) => Type::primitive_type_builder(name, Physical::INT64).with_repetition(Repetition::REQUIRED),
                Column::Text(_) => {
                    Type::primitive_type_builder(name, Physical::BYTE_ARRAY).with_logical_type(Some(LogicalType::String)).with_repetition(Repetition::OPTIONAL)
                }
                Column::Real(_) => Type::primitive_type_builder(name, Physical::DOUBLE).with_repetition(Repetition::OPTIONAL),
            };
            b.build().map(Arc::new)
        })
        .collect::<parquet::errors::Result<Vec<_>>>()?;
    let schema = Arc::new(Type::group_type_builder("wheelload_sweep").with_fields(fields).build()?);
    let mut out = Vec::new();
    let mut writer = SerializedFileWriter::new(&mut out, schema, Arc::new(WriterProperties::builder().build()))?;
    let mut group = writer.next_row_group()?;
    let mut k = 0;
    while let Some(mut col) = group.next_column()? {
        match &cols[k].1 {
            Column::Int(v) => {
                col.typed::<Int64Type>().write_batch(v, None, None)?;
            }
            Column::Text(v) => {
                let (values, defined) = present(v, |s| ByteArray::from(s.as_str()));
                col.typed::<ByteArrayType>().write_batch(&values, Some(&defined), None)?;
            }
            Column::Real(v) => {
                let (values, defined) = present(v, |x| *x);
                col.typed::<DoubleType>().write_batch(&values, Some(&defined), None)?;
            }
        }
        col.close()?;
        k += 1;
    }
    group.close()?;
    writer.close()?;
    Ok(out)
}

/// The non-null values and the definition level of every row (1 present, 0 null).
fn present<T, U>(v: &[Option<T>], to: impl Fn(&T) -> U) -> (Vec<U>, Vec<i16>) {
    (v.iter().flatten().map(to).collect(), v.iter().map(|x| x.is_some() as i16).collect())
}
