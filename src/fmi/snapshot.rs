//! The FMU state behind an `fmi2FMUstate` pointer (FMI 2.0 §2.1.8 "Getting and Setting the Complete FMU
//! State") and its self-contained, versioned byte format for fmi2SerializeFMUstate/fmi2DeSerializeFMUstate.
//!
//! A [`Snapshot`] is the instance part (machine state, time, experiment, last successful time, terminated)
//! plus the model's own `save_state()` bytes. Byte format, version 2, little-endian:
//!
//! | offset | size | content |
//! |---|---|---|
//! | 0  | 5 | magic `"WLFMU"` |
//! | 5  | 4 | format version (u32) = 2 |
//! | 9  | 8 | model fingerprint (u64, FNV-1a of the variable table: a state only fits the same model) |
//! | 17 | 1 | machine state (u8) |
//! | 18 | 1 | flags: bit0 terminated, bit1 stop time defined, bit2 tolerance defined, bit3 experiment set up |
//! | 19 | 8·5 | time, start time, stop time, tolerance, last successful time (f64 bits) |
//! | 59 | 8 | n = length of the model bytes (u64) |
//! | 67 | n | model bytes |
//! | 67 + n | 4 | CRC-32 (IEEE) of all bytes before it |
//!
//! Everything is by value (no pointers), so the bytes work across instances and processes. Decoding rejects
//! a wrong magic or version, then any change to the bytes (the checksum: a flipped bit or byte, a burst of up to
//! 32 bits, always), then a wrong machine state, flags or total size.

use super::instance::MachineState;
use super::model::{Causality, VarType, Variability, Variable};
use super::registry;

pub const FORMAT_MAGIC: &[u8; 5] = b"WLFMU";
pub const FORMAT_VERSION: u32 = 2;
const HEADER_LEN: usize = 67;
const CHECKSUM_LEN: usize = 4;

/// The instance part of a snapshot.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct InstancePart {
    pub fingerprint: u64,
    pub machine: MachineState,
    pub terminated: bool,
    pub experiment_set: bool,
    pub time: f64,
    pub start_time: f64,
    pub stop_time: Option<f64>,
    pub tolerance: Option<f64>,
    pub last_successful_time: f64,
}

/// What an `fmi2FMUstate` points to (a `Box<Snapshot>` recorded in [`registry::FMU_STATES`]).
#[derive(Debug, Clone, PartialEq)]
pub struct Snapshot {
    pub instance: InstancePart,
    pub model: Vec<u8>,
}

impl Snapshot {
    pub fn new(instance: InstancePart, model: Vec<u8>) -> Snapshot {
        Snapshot { instance, model }
    }

    /// Whether `p` is a live FMU state: one that abi.rs handed to C (fmi2GetFMUstate, fmi2DeSerializeFMUstate)
    /// and did not free. Only looks the address up in [`registry::FMU_STATES`]; `p` is never read, so it may be
    /// anything (NULL, freed, foreign, an instance).
    pub fn is_live(p: *const Snapshot) -> bool {
        registry::FMU_STATES.is_live(p)
    }

    pub fn serialized_len(&self) -> usize {
        HEADER_LEN + self.model.len() + CHECKSUM_LEN
    }

    /// The byte format, for a buffer of `size` bytes, which must be exactly [`Snapshot::serialized_len`].
    pub fn serialize(&self, size: usize) -> Result<Vec<u8>, SnapshotError> {
        if size != self.serialized_len() {
            return Err(SnapshotError::BufferSize { size, needed: self.serialized_len() });
        }
        let i = &self.instance;
        let flags = (i.terminated as u8) | (i.stop_time.is_some() as u8) << 1 | (i.tolerance.is_some() as u8) << 2 | (i.experiment_set as u8) << 3;
        let mut w = Vec::with_capacity(size);
        w.extend_from_slice(FORMAT_MAGIC);
        w.extend_from_slice(&FORMAT_VERSION.to_le_bytes());
        w.extend_from_slice(&i.fingerprint.to_le_bytes());
        w.push(i.machine.to_u8());
        w.push(flags);
        for x in [i.time, i.start_time, i.stop_time.unwrap_or(0.0), i.tolerance.unwrap_or(0.0), i.last_successful_time] {
            w.extend_from_slice(&x.to_bits().to_le_bytes());
        }
        w.extend_from_slice(&(self.model.len() as u64).to_le_bytes());
        w.extend_from_slice(&self.model);
        w.extend_from_slice(&crc32fast::hash(&w).to_le_bytes());
        debug_assert_eq!(w.len(), size);
        Ok(w)
    }

    /// Parses the byte format.
    pub fn deserialize(b: &[u8]) -> Result<Snapshot, SnapshotError> {
        if b.len() < HEADER_LEN + CHECKSUM_LEN {
            return Err(SnapshotError::TooShort { bytes: b.len() });
        }
        if &b[0..5] != FORMAT_MAGIC {
            return Err(SnapshotError::Magic);
        }
        let u64_at = |o: usize| u64::from_le_bytes(b[o..o + 8].try_into().expect("8 bytes"));
        let f64_at = |o: usize| f64::from_bits(u64_at(o));
        let version = u32::from_le_bytes(b[5..9].try_into().expect("4 bytes"));
        if version != FORMAT_VERSION {
            return Err(SnapshotError::Version { version });
        }
        let (b, trailer) = b.split_at(b.len() - CHECKSUM_LEN);
        let (stored, computed) = (u32::from_le_bytes(trailer.try_into().expect("4 bytes")), crc32fast::hash(b));
        if stored != computed {
            return Err(SnapshotError::Checksum { stored, computed });
        }
        let machine = MachineState::from_u8(b[17]).filter(|m| *m != MachineState::Fatal).ok_or(SnapshotError::MachineState { code: b[17] })?;
        let flags = b[18];
        if flags & !0b1111 != 0 {
            return Err(SnapshotError::Flags { flags });
        }
        let n = u64_at(59);
        if n != (b.len() - HEADER_LEN) as u64 {
            return Err(SnapshotError::SizeMismatch { bytes: b.len(), header: n.saturating_add(HEADER_LEN as u64) });
        }
        let instance = InstancePart {
            fingerprint: u64_at(9),
            machine,
            terminated: flags & 1 != 0,
            stop_time: (flags & 2 != 0).then(|| f64_at(35)),
            tolerance: (flags & 4 != 0).then(|| f64_at(43)),
            experiment_set: flags & 8 != 0,
            time: f64_at(19),
            start_time: f64_at(27),
            last_successful_time: f64_at(51),
        };
        Ok(Snapshot::new(instance, b[HEADER_LEN..].to_vec()))
    }
}

/// Why bytes are not a serialized FMU state of this FMU, or a buffer does not fit one.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum SnapshotError {
    #[error("size = {size} but the serialized FMU state is {needed} bytes (see fmi2SerializedFMUstateSize)")]
    BufferSize { size: usize, needed: usize },
    #[error("serialized FMU state too short: {bytes} bytes, header and checksum alone are {}", HEADER_LEN + CHECKSUM_LEN)]
    TooShort { bytes: usize },
    #[error("not a serialized FMU state of this FMU (wrong magic, expected \"WLFMU\")")]
    Magic,
    #[error("serialized FMU state has format version {version}; this FMU reads version {FORMAT_VERSION}")]
    Version { version: u32 },
    #[error("serialized FMU state is corrupted: its checksum is {stored:#010x}, its bytes give {computed:#010x}")]
    Checksum { stored: u32, computed: u32 },
    #[error("serialized FMU state has an invalid machine state {code}")]
    MachineState { code: u8 },
    #[error("serialized FMU state has unknown flags {flags:#04x}")]
    Flags { flags: u8 },
    #[error("serialized FMU state size mismatch: {bytes} bytes given, the header says {header}")]
    SizeMismatch { bytes: usize, header: u64 },
}

/// FNV-1a over the variable table (names, causality, variability, type): stable across processes.
pub fn fingerprint(vars: &[Variable]) -> u64 {
    let mut h: u64 = 0xcbf2_9ce4_8422_2325;
    let mut eat = |bytes: &[u8]| {
        for b in bytes {
            h ^= *b as u64;
            h = h.wrapping_mul(0x0000_0100_0000_01b3);
        }
    };
    for v in vars {
        let c = match v.causality {
            Causality::Parameter => 0u8,
            Causality::Input => 1,
            Causality::Output => 2,
        };
        let va = match v.variability {
            Variability::Fixed => 0u8,
            Variability::Tunable => 1,
            Variability::Discrete => 2,
            Variability::Continuous => 3,
        };
        let t = match v.var_type {
            VarType::Real => 0u8,
            VarType::Integer => 1,
            VarType::Boolean => 2,
        };
        eat(v.name.as_bytes());
        eat(&[0, c, va, t, 0xff]);
    }
    h
}

#[cfg(test)]
mod tests {
    use super::*;

    fn sample() -> Snapshot {
        Snapshot::new(
            InstancePart {
                fingerprint: 0x1234_5678_9abc_def0,
                machine: MachineState::Stepping,
                terminated: false,
                experiment_set: true,
                time: 0.1 + 0.2,
                start_time: -1.5,
                stop_time: Some(2.0),
                tolerance: None,
                last_successful_time: 0.3,
            },
            vec![1, 2, 3, 255],
        )
    }

    fn bytes(s: &Snapshot) -> Vec<u8> {
        s.serialize(s.serialized_len()).unwrap()
    }

    #[test]
    fn round_trip_is_exact() {
        let s = sample();
        let b = bytes(&s);
        assert_eq!(&b[..5], b"WLFMU");
        let back = Snapshot::deserialize(&b).unwrap();
        assert_eq!(back, s);
        assert_eq!(back.instance.time.to_bits(), s.instance.time.to_bits());
    }

    #[test]
    fn rejects_corruption() {
        let s = sample();
        let b = bytes(&s);
        let mut wrong_magic = b.clone();
        wrong_magic[0] = b'X';
        assert!(Snapshot::deserialize(&wrong_magic).unwrap_err().to_string().contains("magic"));
        let mut wrong_version = b.clone();
        wrong_version[5] = 1;
        assert!(Snapshot::deserialize(&wrong_version).unwrap_err().to_string().contains("version 1"));
        assert!(Snapshot::deserialize(&b[..b.len() - 1]).unwrap_err().to_string().contains("corrupted"));
        assert!(Snapshot::deserialize(&b[..10]).unwrap_err().to_string().contains("too short"));
        // Bytes that pass the checksum but not the decoding (a state written by something else).
        let resealed = |mut v: Vec<u8>| {
            let n = v.len() - CHECKSUM_LEN;
            let sum = crc32fast::hash(&v[..n]);
            v[n..].copy_from_slice(&sum.to_le_bytes());
            v
        };
        let mut longer = b.clone();
        longer.insert(b.len() - CHECKSUM_LEN, 0);
        assert!(Snapshot::deserialize(&resealed(longer)).unwrap_err().to_string().contains("size mismatch"));
        let mut bad_state = b.clone();
        bad_state[17] = 99;
        assert!(Snapshot::deserialize(&resealed(bad_state)).unwrap_err().to_string().contains("machine state"));
        let mut bad_flags = b.clone();
        bad_flags[18] |= 0x80;
        assert!(Snapshot::deserialize(&resealed(bad_flags)).unwrap_err().to_string().contains("flags"));
        assert!(s.serialize(s.serialized_len() + 1).unwrap_err().to_string().contains("size"));
    }

    #[test]
    fn every_flipped_byte_is_refused() {
        let b = bytes(&sample());
        for at in 0..b.len() {
            for bit in [0x01, 0x80] {
                let mut c = b.clone();
                c[at] ^= bit;
                assert!(Snapshot::deserialize(&c).is_err(), "byte {at} with bit {bit:#04x} flipped was accepted");
            }
        }
    }

    #[test]
    fn liveness() {
        let not_handed_out = Box::new(sample());
        assert!(!Snapshot::is_live(&*not_handed_out), "a Snapshot is live only once handed to C");
        let p = registry::FMU_STATES.into_raw(Box::new(sample()));
        assert!(Snapshot::is_live(p));
        assert!(!Snapshot::is_live(p.cast::<u8>().wrapping_add(8).cast()));
        // SAFETY: p is live and no reference to it is used.
        let back = unsafe { registry::FMU_STATES.take(p) }.expect("live");
        assert!(!Snapshot::is_live(p), "taken back (still allocated in `back`, so the address is not reused)");
        assert_eq!(*back, sample());
        assert!(!Snapshot::is_live(std::ptr::null()));
    }
}
