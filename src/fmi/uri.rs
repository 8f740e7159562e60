//! The `fmuResourceLocation` of fmi2Instantiate (FMI 2.0 §2.1.5: a URI per RFC 3986, scheme "file", with
//! or without authority) turned into a local directory path.
//!
//! Accepted: `file:///abs/path`, `file:/abs/path`, `file://localhost/abs/path` (scheme and host
//! case-insensitive), with or without a trailing slash (it is removed), percent-encoded bytes (`%20`,
//! `%25`, UTF-8 sequences) decoded, a `?query` or `#fragment` ignored. On Windows `/C:/x` becomes `C:/x`.
//! Rejected with a message: other schemes, a plain path without scheme, a relative path (`file:x`),
//! a host other than localhost (network shares), invalid or NUL (`%00`) escapes, an empty path.
//! Limits: non-UTF-8 decoded bytes are kept on Unix and rejected on Windows.

use std::path::PathBuf;

/// Why a resource location names no local directory; each variant shows the URI.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum UriError {
    #[error("resource location '{uri}' is not a URI (expected file:///absolute/path)")]
    NotAUri { uri: String },
    #[error("unsupported scheme '{scheme}' in resource location '{uri}': only file: URIs are supported")]
    Scheme { uri: String, scheme: String },
    #[error("resource location '{uri}' names host '{host}': only local files (no host or localhost) are supported")]
    Host { uri: String, host: String },
    #[error("resource location '{uri}' has an empty path")]
    EmptyPath { uri: String },
    #[error("resource location '{uri}' has a relative path (expected file:///absolute/path)")]
    Relative { uri: String },
    #[error("resource location '{uri}': invalid percent escape at byte {at}")]
    BadEscape { uri: String, at: usize },
    #[error("resource location '{uri}': percent escape %00 (NUL) in the path")]
    Nul { uri: String },
    #[error("resource location '{uri}': the decoded path is not UTF-8")]
    NotUtf8 { uri: String },
}

/// What is wrong with the URI's escapes or decoded bytes, before the URI is named.
enum PathProblem {
    BadEscape(usize),
    Nul,
    #[cfg_attr(unix, allow(dead_code))]
    NotUtf8,
}

impl PathProblem {
    fn of(self, uri: &str) -> UriError {
        let uri = uri.to_string();
        match self {
            PathProblem::BadEscape(at) => UriError::BadEscape { uri, at },
            PathProblem::Nul => UriError::Nul { uri },
            PathProblem::NotUtf8 => UriError::NotUtf8 { uri },
        }
    }
}

/// The directory a `file:` resource URI names.
pub fn resource_path(uri: &str) -> Result<PathBuf, UriError> {
    let (scheme, rest) = split_scheme(uri).ok_or_else(|| UriError::NotAUri { uri: uri.to_string() })?;
    if !scheme.eq_ignore_ascii_case("file") {
        return Err(UriError::Scheme { uri: uri.to_string(), scheme: scheme.to_string() });
    }
    let rest = rest.split(['?', '#']).next().unwrap_or("");
    let path = match rest.strip_prefix("//") {
        Some(after) => {
            let (host, path) = after.find('/').map_or((after, ""), |i| after.split_at(i));
            if !host.is_empty() && !host.eq_ignore_ascii_case("localhost") {
                return Err(UriError::Host { uri: uri.to_string(), host: host.to_string() });
            }
            path
        }
        None => rest,
    };
    if path.is_empty() {
        return Err(UriError::EmptyPath { uri: uri.to_string() });
    }
    if !path.starts_with('/') {
        return Err(UriError::Relative { uri: uri.to_string() });
    }
    let mut bytes = percent_decode(path).map_err(|e| e.of(uri))?;
    while bytes.len() > 1 && bytes.ends_with(b"/") {
        bytes.pop();
    }
    to_path(bytes).map_err(|e| e.of(uri))
}

/// Splits "scheme:rest" if the part before ':' is an RFC 3986 scheme (ALPHA *( ALPHA / DIGIT / + - . )).
/// A one-letter scheme is taken as a Windows drive ("C:\x"), i.e. not a URI.
fn split_scheme(uri: &str) -> Option<(&str, &str)> {
    let (scheme, rest) = uri.split_once(':')?;
    let mut chars = scheme.chars();
    let first_ok = chars.next().is_some_and(|c| c.is_ascii_alphabetic());
    let rest_ok = chars.all(|c| c.is_ascii_alphanumeric() || matches!(c, '+' | '-' | '.'));
    (first_ok && rest_ok && scheme.len() > 1).then_some((scheme, rest))
}

fn percent_decode(s: &str) -> Result<Vec<u8>, PathProblem> {
    let b = s.as_bytes();
    let mut out = Vec::with_capacity(b.len());
    let mut i = 0;
    while i < b.len() {
        if b[i] == b'%' {
            let hex = b.get(i + 1..i + 3).and_then(|h| std::str::from_utf8(h).ok());
            let v = hex.filter(|h| h.bytes().all(|c| c.is_ascii_hexdigit())).and_then(|h| u8::from_str_radix(h, 16).ok()).ok_or(PathProblem::BadEscape(i))?;
            if v == 0 {
                return Err(PathProblem::Nul);
            }
            out.push(v);
            i += 3;
        } else {
            out.push(b[i]);
            i += 1;
        }
    }
    Ok(out)
}

/// "/C:/x" or "/C|/x" → "C:/x" (Windows drive letters in file URIs); anything else unchanged.
pub fn strip_drive_slash(path: &str) -> std::borrow::Cow<'_, str> {
    let b = path.as_bytes();
    if b.len() >= 3 && b[0] == b'/' && b[1].is_ascii_alphabetic() && (b[2] == b':' || b[2] == b'|') {
        let mut s = path[1..].to_string();
        s.replace_range(1..2, ":");
        s.into()
    } else {
        path.into()
    }
}

#[cfg(unix)]
fn to_path(bytes: Vec<u8>) -> Result<PathBuf, PathProblem> {
    use std::os::unix::ffi::OsStringExt;
    Ok(PathBuf::from(std::ffi::OsString::from_vec(bytes)))
}

#[cfg(not(unix))]
fn to_path(bytes: Vec<u8>) -> Result<PathBuf, PathProblem> {
    let s = String::from_utf8(bytes).map_err(|_| PathProblem::NotUtf8)?;
    Ok(PathBuf::from(strip_drive_slash(&s).into_owned()))
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::path::Path;

    fn ok(uri: &str) -> PathBuf {
        resource_path(uri).unwrap_or_else(|e| panic!("{uri}: {e}"))
    }

    fn err(uri: &str) -> String {
        resource_path(uri).expect_err(uri).to_string()
    }

    #[cfg(unix)]
    #[test]
    fn all_forms_importers_send() {
        let p = Path::new("/tmp/fmu x/resources");
        for uri in [
            "file:///tmp/fmu%20x/resources",  // fmpy, rust-fmi (no trailing slash)
            "file:///tmp/fmu%20x/resources/", // fmusim (trailing slash)
            "file:/tmp/fmu%20x/resources",    // authority-less form
            "file:/tmp/fmu%20x/resources//",
            "file://localhost/tmp/fmu%20x/resources",
            "FILE://LocalHost/tmp/fmu%20x/resources/",
            "file:///tmp/fmu x/resources", // unencoded space (lenient)
            "file:///tmp/fmu%20x/resources?x=1",
            "file:///tmp/fmu%20x/resources#frag",
        ] {
            assert_eq!(ok(uri), p, "{uri}");
        }
    }

    #[cfg(unix)]
    #[test]
    fn percent_decoding() {
        assert_eq!(ok("file:///a%25b/%C3%A4"), Path::new("/a%b/ä"));
        assert_eq!(ok("file:///a%2fb"), Path::new("/a/b"));
        assert_eq!(ok("file:///"), Path::new("/"));
        assert_eq!(ok("file:////x/y"), Path::new("//x/y"));
        use std::os::unix::ffi::OsStrExt;
        assert_eq!(ok("file:///a%FF").as_os_str().as_bytes(), b"/a\xff");
    }

    #[test]
    fn rejections() {
        assert!(err("http://example.com/resources").contains("unsupported scheme 'http'"));
        assert!(err("fmu:///tmp").contains("'fmu'"));
        assert!(err("/tmp/resources").contains("not a URI"));
        assert!(err("C:\\fmu\\resources").contains("not a URI"));
        assert!(err("").contains("not a URI"));
        assert!(err("file:resources").contains("relative"));
        assert!(err("file://server/share/x").contains("host 'server'"));
        assert!(err("file://").contains("empty path"));
        assert!(err("file:").contains("empty path"));
        assert!(err("file:///a%2").contains("invalid percent escape"));
        assert!(err("file:///a%G0").contains("invalid percent escape"));
        assert!(err("file:///a%00b").contains("NUL"));
        assert_eq!(resource_path("file://server/x"), Err(UriError::Host { uri: "file://server/x".into(), host: "server".into() }));
    }

    #[test]
    fn windows_drive_letters() {
        assert_eq!(strip_drive_slash("/C:/fmu/resources"), "C:/fmu/resources");
        assert_eq!(strip_drive_slash("/c|/fmu"), "c:/fmu");
        assert_eq!(strip_drive_slash("/tmp/fmu"), "/tmp/fmu");
        assert_eq!(strip_drive_slash("/C"), "/C");
    }
}
