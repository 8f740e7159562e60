//! The sources a build is made from (`build.rs`), as a mark in the FMU library's data that `wheelload export` reads
//! back from a library built separately (`fmu::binaries`).

/// `wheelload-source-id:` and 16 hexadecimal digits.
pub const PREFIX: &str = "wheelload-source-id:";
pub static MARK: &str = concat!("wheelload-source-id:", env!("WHEELLOAD_SOURCE_ID"));

/// This build's identity.
pub fn own() -> &'static str {
    &MARK[PREFIX.len()..]
}

/// The identity marked in a library's bytes, if any: the prefix followed by 16 hexadecimal digits (the prefix
/// may also stand alone in the data).
pub fn of(bytes: &[u8]) -> Option<String> {
    let n = PREFIX.len();
    (0..bytes.len().saturating_sub(n + 16)).filter(|&i| &bytes[i..i + n] == PREFIX.as_bytes()).find_map(|i| {
        let id = &bytes[i + n..i + n + 16];
        id.iter().all(u8::is_ascii_hexdigit).then(|| String::from_utf8_lossy(id).into_owned())
    })
}
