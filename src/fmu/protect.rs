//! Protected FMUs (`export --protect`): the resources (configuration, part of the vehicle file, tyre file) packed
//! into one opaque resource, `resources/data.bin`: a ZIP archive whose entries are deflated and encrypted with
//! WinZip AES-256 (the `zip` crate), with a key this binary holds. No parameter file is left readable in the FMU;
//! the GUID is derived from the packed bytes, so an altered `data.bin` is refused at instantiation (and AES's
//! authentication code refuses it when unpacked).
//!
//! What it protects against: reading the files, and casual inspection of the binary (the data are not in it, and
//! not in clear anywhere). What not: a determined reverse engineer, who can find the key in the binary and unpack
//! the data, as with any protected FMU whose binary must read its own data. docs/fmi.md says so.

use std::io::{Cursor, Read, Write};

/// The packed resource's file name.
pub const PACKED: &str = "data.bin";

/// The key of the packed resources (in the binary by design: it must read them).
const KEY: &str = "wheelload-protected-resources-1:7c1f0e9a4b2d";

/// The files packed into one opaque resource.
pub fn pack(files: &[(String, Vec<u8>)]) -> Result<Vec<u8>, String> {
    let mut w = zip::ZipWriter::new(Cursor::new(Vec::new()));
    let options = zip::write::SimpleFileOptions::default().compression_method(zip::CompressionMethod::Deflated).with_aes_encryption(zip::AesMode::Aes256, KEY);
    for (name, bytes) in files {
        w.start_file(name.as_str(), options).map_err(|e| format!("packing {name}: {e}"))?;
        w.write_all(bytes).map_err(|e| format!("packing {name}: {e}"))?;
    }
    Ok(w.finish().map_err(|e| format!("packing the resources: {e}"))?.into_inner())
}

/// The files of a packed resource; an error when it is not one this binary packed or was altered.
pub fn unpack(bytes: &[u8]) -> Result<Vec<(String, Vec<u8>)>, String> {
    let bad = |e: zip::result::ZipError| format!("{PACKED} is not this FMU's packed data (altered?): {e}");
    let mut archive = zip::ZipArchive::new(Cursor::new(bytes)).map_err(bad)?;
    let mut files = Vec::new();
    for i in 0..archive.len() {
        let mut f = archive.by_index_decrypt(i, KEY.as_bytes()).map_err(bad)?;
        let name = f.name().map_err(bad)?.to_string();
        let mut data = Vec::new();
        f.read_to_end(&mut data).map_err(|e| format!("{PACKED}: {name} does not unpack (altered?): {e}"))?;
        files.push((name, data));
    }
    Ok(files)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn packed_files_unpack_as_they_were_and_an_altered_byte_is_refused() {
        let files = vec![("a.toml".to_string(), b"PDY1 = 0.987654".to_vec()), ("b.tir".to_string(), vec![7; 3000])];
        let packed = pack(&files).unwrap();
        assert!(!packed.windows(6).any(|w| w == b"0.9876"), "the data are not in clear");
        assert_eq!(unpack(&packed).unwrap(), files);
        // A byte of the first entry's encrypted data (after its 30-byte header, its name, the 11-byte AES field,
        // the 16-byte salt and the 2-byte password check): AES's authentication code refuses it. (A byte of a
        // header changes the GUID, which the FMU checks first.)
        let mut altered = packed.clone();
        altered[30 + "a.toml".len() + 11 + 16 + 2 + 3] ^= 1;
        assert!(unpack(&altered).is_err(), "an altered byte is refused");
    }
}
