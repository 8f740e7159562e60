//! The byte format of a model's part of an FMU state (`CoSimModel::save_state`): a 4-byte magic naming the
//! model kind, a format version (u32), then f64 values, all little-endian. A state of another kind or version
//! is refused with a message, never misread; the reader checks every length it is given.

/// Writes a model state.
pub struct StateWriter(Vec<u8>);

impl StateWriter {
    pub fn new(magic: &[u8; 4], version: u32) -> Self {
        let mut b = magic.to_vec();
        b.extend_from_slice(&version.to_le_bytes());
        StateWriter(b)
    }

    pub fn put(&mut self, x: f64) {
        self.0.extend_from_slice(&x.to_le_bytes());
    }

    pub fn put_all(&mut self, xs: &[f64]) {
        xs.iter().for_each(|&x| self.put(x));
    }

    pub fn finish(self) -> Vec<u8> {
        self.0
    }
}

/// Why saved bytes are not a state this model can continue from.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum StateError {
    #[error("not a wheelload {what} state")]
    NotThisKind { what: &'static str },
    #[error("state format version {found}, this FMU reads {reads}")]
    Version { found: u32, reads: u32 },
    #[error("state size is not a whole number of values ({bytes} bytes after the header)")]
    PartValue { bytes: usize },
    #[error("state too short: {values} values, at least {needed} needed")]
    TooShort { values: usize, needed: usize },
    #[error("state holds {holds} model values, this model has {model}")]
    ModelSize { holds: usize, model: usize },
}

/// Reads a model state written by [`StateWriter`].
pub struct StateReader {
    values: Vec<f64>,
    at: usize,
}

impl StateReader {
    /// The values of `bytes`, after checking the magic (`what` names the kind in messages) and the version.
    pub fn open(bytes: &[u8], magic: &[u8; 4], version: u32, what: &'static str) -> Result<Self, StateError> {
        if bytes.len() < 8 || &bytes[0..4] != magic {
            return Err(StateError::NotThisKind { what });
        }
        let v = u32::from_le_bytes(bytes[4..8].try_into().expect("4 bytes"));
        if v != version {
            return Err(StateError::Version { found: v, reads: version });
        }
        let body = &bytes[8..];
        if !body.len().is_multiple_of(8) {
            return Err(StateError::PartValue { bytes: body.len() });
        }
        let values = body.chunks_exact(8).map(|c| f64::from_le_bytes(c.try_into().expect("8 bytes"))).collect();
        Ok(StateReader { values, at: 0 })
    }

    /// The next `n` values.
    pub fn take(&mut self, n: usize) -> Result<&[f64], StateError> {
        if self.values.len() - self.at < n {
            return Err(StateError::TooShort { values: self.values.len(), needed: self.at + n });
        }
        self.at += n;
        Ok(&self.values[self.at - n..self.at])
    }

    pub fn value(&mut self) -> Result<f64, StateError> {
        Ok(self.take(1)?[0])
    }

    /// What is left: exactly `n` more values, or an error naming both counts.
    pub fn rest(&mut self, n: usize) -> Result<&[f64], StateError> {
        let left = self.values.len() - self.at;
        if left != n {
            return Err(StateError::ModelSize { holds: left, model: n });
        }
        self.take(n)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn values_round_trip_and_a_wrong_kind_version_or_length_is_refused() {
        let mut w = StateWriter::new(b"TEST", 2);
        w.put_all(&[1.5, -0.0, f64::MAX]);
        let bytes = w.finish();
        let mut r = StateReader::open(&bytes, b"TEST", 2, "test").unwrap();
        assert_eq!(r.take(2).unwrap(), &[1.5, -0.0]);
        assert_eq!(r.rest(2).unwrap_err(), StateError::ModelSize { holds: 1, model: 2 });
        assert_eq!(StateReader::open(&bytes, b"TEST", 2, "test").unwrap().rest(3).unwrap(), &[1.5, -0.0, f64::MAX]);
        assert_eq!(StateReader::open(&bytes, b"XXXX", 2, "test").err(), Some(StateError::NotThisKind { what: "test" }));
        assert_eq!(StateReader::open(&bytes, b"TEST", 3, "test").err(), Some(StateError::Version { found: 2, reads: 3 }));
        assert_eq!(StateReader::open(&bytes[..13], b"TEST", 2, "test").err(), Some(StateError::PartValue { bytes: 5 }));
    }
}
