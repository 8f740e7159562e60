//! Where a command's outputs go, and when. An output replaces only what it is meant to: a new path or a regular
//! file. A symlink is followed (its target is replaced, the link kept); a directory, device, FIFO or socket is
//! refused, as is a symlink to nothing, since writing through a temporary file and a rename would replace the node
//! itself (run as root, a character device became a regular file).
//!
//! A command's outputs are one transaction (`begin` … `finish`): `begin` checks every output location before any
//! work (a directory that exists, a new or regular file, none an input the command names, none named twice);
//! each output is then written to a temporary file beside its target, checked once more against every file the
//! command has read (`crate::input`: a measurement CSV its experiment names, too); `finish` renames them all
//! over their targets when the command succeeded, or removes them, and the directories it created, when it
//! failed. Without a transaction (library use) an output is renamed as soon as it is written.
use std::io;
use std::path::{Path, PathBuf};
use std::sync::Mutex;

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

/// The outputs of the command under way: the staged files (temporary, target) and the directories it created.
#[derive(Default)]
struct Pending {
    staged: Vec<(PathBuf, PathBuf)>,
    created: Vec<PathBuf>,
    /// The output files `begin` was given, resolved.
    planned: Vec<PathBuf>,
    /// Files written at once (`write_now`), removed if the command fails.
    written: Vec<PathBuf>,
}

static PENDING: Mutex<Option<Pending>> = Mutex::new(None);

fn pending() -> std::sync::MutexGuard<'static, Option<Pending>> {
    PENDING.lock().unwrap_or_else(|e| e.into_inner())
}

fn invalid(path: &Path, what: String) -> io::Error {
    io::Error::new(io::ErrorKind::InvalidInput, format!("{}: {what}", path.display()))
}

/// That an output is an input, naming the file when the output names it otherwise (a link, another spelling).
fn an_input(path: &Path, resolved: &Path) -> String {
    let link = std::fs::symlink_metadata(path).is_ok_and(|m| m.file_type().is_symlink());
    if !link && path.file_name() == resolved.file_name() {
        "is an input of this command: name another output".into()
    } else {
        format!("is an input of this command ({}): name another output", resolved.display())
    }
}

/// The resolved path an output at `path` writes: its target (`target`) with the directory resolved; the
/// directory must exist.
fn resolved(path: &Path) -> io::Result<PathBuf> {
    let t = target(path).map_err(|e| invalid(path, e.to_string()))?;
    let name = t.file_name().ok_or_else(|| invalid(path, "not a file name".into()))?;
    let dir = match t.parent() {
        Some(d) if !d.as_os_str().is_empty() => d,
        _ => Path::new("."),
    };
    let dir = std::fs::canonicalize(dir).map_err(|e| invalid(path, format!("its directory {}: {e}", dir.display())))?;
    if !dir.is_dir() {
        return Err(invalid(path, format!("{} is not a directory", dir.display())));
    }
    Ok(dir.join(name))
}

/// Opens a command's transaction: every output file and output directory is checked before any work (see the
/// module doc); the inputs named are noted as read (`crate::input`).
pub fn begin(inputs: &[&Path], files: &[&Path], dirs: &[&Path]) -> io::Result<()> {
    *pending() = None;
    for i in inputs {
        crate::input::note(i).map_err(|e| invalid(i, e.to_string()))?;
    }
    let mut seen: Vec<(PathBuf, &Path)> = Vec::new();
    for f in files {
        let r = resolved(f)?;
        if crate::input::was_read(&r) {
            return Err(invalid(f, an_input(f, &r)));
        }
        if let Some((_, other)) = seen.iter().find(|(s, _)| *s == r) {
            return Err(invalid(f, format!("is named twice as an output (also as {})", other.display())));
        }
        seen.push((r, f));
    }
    for d in dirs {
        if d.exists() && !d.is_dir() {
            return Err(invalid(d, "exists and is not a directory: name a new or existing directory".into()));
        }
        let name = d.file_name().map(|n| n.to_os_string()).unwrap_or_default();
        let at = std::fs::canonicalize(d)
            .or_else(|_| std::fs::canonicalize(d.parent().filter(|p| !p.as_os_str().is_empty()).unwrap_or(Path::new("."))).map(|p| p.join(&name)));
        if let Some((_, f)) = at.ok().and_then(|r| seen.iter().find(|(s, _)| *s == r)) {
            return Err(invalid(f, format!("is the output directory {} as well", d.display())));
        }
        if let Ok(r) = std::fs::canonicalize(d) {
            if crate::input::was_read(&r) {
                return Err(invalid(d, an_input(d, &r)));
            }
        }
    }
    *pending() = Some(Pending { planned: seen.into_iter().map(|(r, _)| r).collect(), ..Pending::default() });
    Ok(())
}

/// Whether the resolved path `p` is an output file of the command under way.
pub fn is_planned(p: &Path) -> bool {
    pending().as_ref().is_some_and(|q| q.planned.iter().any(|o| o == p))
}

/// Closes the transaction: on success every staged output is renamed over its target; on failure they are
/// removed, with the directories the command created.
pub fn finish(success: bool) -> io::Result<()> {
    let Some(p) = pending().take() else { return Ok(()) };
    if success {
        for (tmp, to) in &p.staged {
            std::fs::rename(tmp, to).map_err(|e| invalid(to, e.to_string()))?;
        }
        return Ok(());
    }
    for f in p.staged.iter().map(|(tmp, _)| tmp).chain(&p.written) {
        let _ = std::fs::remove_file(f);
    }
    for d in p.created.iter().rev() {
        let _ = std::fs::remove_dir_all(d);
    }
    Ok(())
}

/// `std::fs::create_dir_all`, the directories it makes removed again if the command fails.
pub fn create_dir_all(dir: &Path) -> io::Result<()> {
    let mut missing = Vec::new();
    let mut at = Some(dir);
    while let Some(d) = at.filter(|d| !d.as_os_str().is_empty() && !d.exists()) {
        missing.push(d.to_path_buf());
        at = d.parent();
    }
    std::fs::create_dir_all(dir)?;
    if let Some(p) = pending().as_mut() {
        // The outermost first, so removing it removes the rest.
        p.created.extend(missing.into_iter().rev().take(1));
    }
    Ok(())
}

/// Writes an output at `path`: to a temporary file beside its target, filled by `write`, then (without a
/// transaction) renamed over it, or (in one) staged for `finish`. A target that is an input of the command or
/// already written by it is refused. On any error the temporary file is removed and `path` left as it was.
pub fn write_with(path: &Path, write: impl FnOnce(&mut std::fs::File) -> io::Result<()>) -> io::Result<()> {
    write_as(path, write, true)
}

/// As `write_with`, but renamed over its target at once even in a transaction: an intermediate file the command
/// reads back as an input (the demo's generated bench record); it is removed if the command fails.
pub fn write_now(path: &Path, write: impl FnOnce(&mut std::fs::File) -> io::Result<()>) -> io::Result<()> {
    write_as(path, write, false)
}

fn write_as(path: &Path, write: impl FnOnce(&mut std::fs::File) -> io::Result<()>, stage: bool) -> io::Result<()> {
    let mut out = Staged::open(path, stage)?;
    write(out.file())?;
    out.commit()
}

/// An output being written: a temporary file beside its target, filled through `file`, renamed over the target
/// (or, in a transaction, staged for `finish`) by `commit`, and removed if dropped uncommitted. For an output
/// written while the command runs (a record streamed to disk); `write_with` for one written at once.
pub struct Staged {
    tmp: PathBuf,
    to: PathBuf,
    file: Option<std::fs::File>,
    /// Staged in the transaction (else renamed at once).
    stage: bool,
}

impl Staged {
    /// The output at `path`, checked as `write_with` checks it.
    pub fn create(path: &Path) -> io::Result<Staged> {
        Self::open(path, true)
    }

    fn open(path: &Path, stage: bool) -> io::Result<Staged> {
        // (The caller's error names the path.)
        let refuse = |what: String| io::Error::new(io::ErrorKind::InvalidInput, what);
        let to = resolved(path).map_err(|e| refuse(e.to_string().trim_start_matches(&format!("{}: ", path.display())).to_string()))?;
        if let Some(p) = pending().as_ref() {
            if crate::input::was_read(&to) {
                return Err(refuse(an_input(path, &to)));
            }
            if p.staged.iter().any(|(_, t)| *t == to) {
                return Err(refuse("is written twice by this command".into()));
            }
        }
        let name = to.file_name().map(|n| n.to_string_lossy().into_owned()).unwrap_or_default();
        let tmp = to.with_file_name(format!(".{name}.{}.tmp", std::process::id()));
        let file = std::fs::File::create(&tmp)?;
        Ok(Staged { tmp, to, file: Some(file), stage })
    }

    /// The temporary file.
    pub fn file(&mut self) -> &mut std::fs::File {
        self.file.as_mut().expect("Staged::file after commit")
    }

    /// Synced to disk, then renamed over the target or staged in the transaction; on an error the temporary
    /// file is removed and the target left as it was.
    pub fn commit(mut self) -> io::Result<()> {
        if let Some(f) = self.file.take() {
            f.sync_all()?;
        }
        let mut guard = pending();
        match guard.as_mut() {
            Some(p) if self.stage => p.staged.push((std::mem::take(&mut self.tmp), self.to.clone())),
            pending => {
                std::fs::rename(&self.tmp, &self.to)?;
                self.tmp = PathBuf::new();
                if let Some(p) = pending {
                    p.written.push(self.to.clone());
                }
            }
        }
        Ok(())
    }
}

impl Drop for Staged {
    fn drop(&mut self) {
        if !self.tmp.as_os_str().is_empty() {
            self.file = None;
            let _ = std::fs::remove_file(&self.tmp);
        }
    }
}

/// The bytes an output at `path` holds once committed: the staged file's in a transaction (a command that reads
/// back what it wrote, an SSP embedding its FMUs).
pub fn read_back(path: &Path) -> io::Result<Vec<u8>> {
    let to = resolved(path)?;
    let staged = pending().as_ref().and_then(|p| p.staged.iter().find(|(_, t)| *t == to).map(|(tmp, _)| tmp.clone()));
    std::fs::read(staged.as_deref().unwrap_or(&to))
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
