//! Where a command's output may go. An output replaces only what it is meant to: a new path or a regular file. A
//! symlink is followed (its target is replaced, the link kept); a directory, device, FIFO or socket is refused, as
//! is a symlink to nothing, since writing through a temporary file and a rename would replace the node itself
//! (run as root, a character device became a regular file).

use std::io;
use std::path::{Path, PathBuf};

/// The file an output at `path` replaces: `path` when it is new or a regular file, a symlink's final target when
/// that is a regular file; an `InvalidInput` error naming the path and what it is otherwise.
pub fn target(path: &Path) -> io::Result<PathBuf> {
    let refuse = |what: &str| io::Error::new(io::ErrorKind::InvalidInput, format!("{what}, not a regular file: name a new file or a regular one"));
    let own = match std::fs::symlink_metadata(path) {
        Err(e) if e.kind() == io::ErrorKind::NotFound => return Ok(path.to_path_buf()),
        Err(e) => return Err(e),
        Ok(m) => m,
    };
    if own.file_type().is_symlink() {
        let to = std::fs::canonicalize(path).map_err(|_| refuse("a symlink to nothing"))?;
        let m = std::fs::metadata(&to)?;
        return if m.is_file() { Ok(to) } else { Err(refuse(&format!("a symlink to {} ({})", to.display(), kind(&m)))) };
    }
    if own.is_file() {
        Ok(path.to_path_buf())
    } else {
        Err(refuse(kind(&own)))
    }
}

/// What a file-system node that is not a regular file is, in words.
fn kind(m: &std::fs::Metadata) -> &'static str {
    let t = m.file_type();
    if t.is_dir() {
        return "a directory";
    }
    #[cfg(unix)]
    {
        use std::os::unix::fs::FileTypeExt;
        if t.is_char_device() {
            return "a character device";
        }
        if t.is_block_device() {
            return "a block device";
        }
        if t.is_fifo() {
            return "a FIFO";
        }
        if t.is_socket() {
            return "a socket";
        }
    }
    "a special file"
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn new_and_regular_paths_are_kept_links_followed_and_the_rest_refused() {
        let d = std::env::temp_dir().join(format!("wheelload-output-{}", std::process::id()));
        std::fs::create_dir_all(&d).unwrap();
        let file = d.join("a.csv");
        assert_eq!(target(&file).unwrap(), file, "a new path");
        std::fs::write(&file, "x").unwrap();
        assert_eq!(target(&file).unwrap(), file, "a regular file");
        let err = target(&d).unwrap_err();
        assert!(err.to_string().starts_with("a directory, not a regular file"), "{err}");
        #[cfg(unix)]
        {
            let link = d.join("link.csv");
            std::os::unix::fs::symlink(&file, &link).unwrap();
            assert_eq!(target(&link).unwrap(), std::fs::canonicalize(&file).unwrap(), "a link is followed");
            let dangling = d.join("dangling.csv");
            std::os::unix::fs::symlink(d.join("none"), &dangling).unwrap();
            assert!(target(&dangling).unwrap_err().to_string().starts_with("a symlink to nothing"));
            // /dev/null: a character device on every Linux machine; only inspected here, never written.
            let dev = target(Path::new("/dev/null")).unwrap_err();
            assert!(dev.to_string().starts_with("a character device"), "{dev}");
        }
        let _ = std::fs::remove_dir_all(&d);
    }
}
