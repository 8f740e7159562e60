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

/// Reads a model state written by [`StateWriter`].
pub struct StateReader {
    values: Vec<f64>,
    at: usize,
}

impl StateReader {
    /// The values of `bytes`, after checking the magic (`what` names the kind in messages) and the version.
    pub fn open(bytes: &[u8], magic: &[u8; 4], version: u32, what: &str) -> Result<Self, String> {
        if bytes.len() < 8 || &bytes[0..4] != magic {
            return Err(format!("not a wheelload {what} state"));
        }
        let v = u32::from_le_bytes(bytes[4..8].try_into().expect("4 bytes"));
        if v != version {
            return Err(format!("state format version {v}, this FMU reads {version}"));
        }
        let body = &bytes[8..];
        if !body.len().is_multiple_of(8) {
            return Err("state size is not a whole number of values".into());
        }
        let values = body.chunks_exact(8).map(|c| f64::from_le_bytes(c.try_into().expect("8 bytes"))).collect();
        Ok(StateReader { values, at: 0 })
    }

    /// The next `n` values.
    pub fn take(&mut self, n: usize) -> Result<&[f64], String> {
        if self.values.len() - self.at < n {
            return Err(format!("state too short: {} values, at least {} needed", self.values.len(), self.at + n));
        }
        self.at += n;
        Ok(&self.values[self.at - n..self.at])
    }

    pub fn value(&mut self) -> Result<f64, String> {
        Ok(self.take(1)?[0])
    }

    /// What is left: exactly `n` more values, or an error naming both counts.
    pub fn rest(&mut self, n: usize) -> Result<&[f64], String> {
        let left = self.values.len() - self.at;
        if left != n {
            return Err(format!("state holds {left} model values, this model has {n}"));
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
        assert!(r.rest(2).unwrap_err().contains("holds 1"));
        assert_eq!(StateReader::open(&bytes, b"TEST", 2, "test").unwrap().rest(3).unwrap(), &[1.5, -0.0, f64::MAX]);
        assert!(StateReader::open(&bytes, b"XXXX", 2, "test").err().unwrap().contains("not a wheelload test state"));
        assert!(StateReader::open(&bytes, b"TEST", 3, "test").err().unwrap().contains("version 2"));
        assert!(StateReader::open(&bytes[..13], b"TEST", 2, "test").err().unwrap().contains("whole number"));
    }
}
