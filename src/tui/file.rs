//! The edited file on disk: atomic writes that keep a file's mode and owner, the recovery file
//! beside it, and what the file held when it was last read or written, so that a save notices
//! a read-only file or one another program changed.

use std::fs;
use std::hash::{DefaultHasher, Hash, Hasher};
use std::io::Write;
use std::os::unix::fs::{MetadataExt, PermissionsExt};
use std::path::{Path, PathBuf};
use std::time::Instant;

use super::app::{App, MessageKind, Overlay};

/// How long after an edit the recovery file is written, so a `kill -9` or a power cut loses at
/// most the last few seconds of work.
pub const AUTOSAVE: std::time::Duration = std::time::Duration::from_secs(2);

/// The recovery file of a file: `FILE.recover` beside it.
pub fn recovery_path(path: &Path) -> PathBuf {
    let mut name = path.as_os_str().to_owned();
    name.push(".recover");
    PathBuf::from(name)
}

/// What a file held when the editor last read or wrote it: a hash of its bytes, or `None` when
/// it did not exist.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Known(Option<u64>);

impl Known {
    pub fn of_bytes(bytes: Option<&[u8]>) -> Known {
        Known(bytes.map(|bytes| {
            let mut hasher = DefaultHasher::new();
            bytes.hash(&mut hasher);
            hasher.finish()
        }))
    }

    /// What `path` holds now (a file that cannot be read counts as absent).
    pub fn now(path: &Path) -> Known {
        Known::of_bytes(fs::read(path).ok().as_deref())
    }
}

/// Why a save should ask first.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Conflict {
    ReadOnly,
    /// Another program changed (or created, or removed) the file since the editor read it.
    ChangedOnDisk,
    /// Saving under a new name would replace a file that exists.
    Exists,
}

impl Conflict {
    /// The question's text about `name`.
    pub fn question(&self, name: &str) -> String {
        match self {
            Conflict::ReadOnly => format!("{name} is read-only."),
            Conflict::ChangedOnDisk => format!(
                "{name} was changed on disk by another program since the editor read it; saving replaces that version."
            ),
            Conflict::Exists => format!("{name} exists; saving replaces it."),
        }
    }
}

/// Whether writing `path` should ask first, given what the editor last knew of it (`None`
/// when the editor never read it: a save under a new name).
pub fn conflict(path: &Path, known: Option<Known>) -> Option<Conflict> {
    let metadata = fs::metadata(path).ok();
    if metadata
        .as_ref()
        .is_some_and(|m| m.permissions().readonly())
    {
        return Some(Conflict::ReadOnly);
    }
    match known {
        None => metadata.is_some().then_some(Conflict::Exists),
        Some(known) => (Known::now(path) != known).then_some(Conflict::ChangedOnDisk),
    }
}

/// Writes `bytes` to `path` so that the file is never half-written: a temporary file with an
/// unpredictable name beside it is written and flushed to disk, then renamed over it. A
/// symbolic link is followed; an existing file keeps its mode and, where the user may set
/// them, its owner and group; a new file gets the usual mode (0666 less the umask).
pub fn write_atomically(path: &Path, bytes: &[u8]) -> std::io::Result<()> {
    let target = fs::canonicalize(path).unwrap_or_else(|_| path.to_path_buf());
    let directory = match target.parent() {
        Some(parent) if !parent.as_os_str().is_empty() => parent.to_path_buf(),
        _ => PathBuf::from("."),
    };
    let name = target
        .file_name()
        .map(|n| n.to_string_lossy().into_owned())
        .unwrap_or_else(|| "file".to_owned());
    let existing = fs::metadata(&target).ok();
    let mut file = tempfile::Builder::new()
        .prefix(&format!(".{name}."))
        .suffix(".tmp")
        .permissions(fs::Permissions::from_mode(0o666))
        .tempfile_in(&directory)?;
    if let Some(metadata) = &existing {
        file.as_file().set_permissions(metadata.permissions())?;
        // Only root may give a file away; a group the user is in can always be kept.
        if std::os::unix::fs::fchown(file.as_file(), Some(metadata.uid()), Some(metadata.gid()))
            .is_err()
        {
            let _ = std::os::unix::fs::fchown(file.as_file(), None, Some(metadata.gid()));
        }
    }
    file.write_all(bytes)?;
    file.as_file().sync_all()?;
    file.persist(&target).map_err(|error| error.error)?;
    // The rename is durable once the directory is flushed too (not possible everywhere).
    if let Ok(dir) = fs::File::open(&directory) {
        let _ = dir.sync_all();
    }
    Ok(())
}

impl App {
    /// Ctrl-S, `:w`: writes the file, or asks first (see [`App::request_save`]); true when it
    /// was written.
    pub fn save(&mut self) -> bool {
        self.request_save(None, false)
    }

    /// Saves to `target` (`None`: the file itself; else `:w FILE`, after which the editor edits
    /// FILE) unless that would replace a read-only file, a file changed on disk since it was
    /// read, or (under a new name) an existing file: then it asks, and quits after the save when
    /// `then_quit`. True when the file was written now.
    pub(super) fn request_save(&mut self, target: Option<PathBuf>, then_quit: bool) -> bool {
        let (path, known) = match &target {
            None => (self.path.clone(), Some(self.known)),
            Some(path) if *path == self.path => (path.clone(), Some(self.known)),
            Some(path) => (path.clone(), None),
        };
        if let Some(conflict) = conflict(&path, known) {
            self.overlay = Some(Overlay::Overwrite {
                conflict,
                path,
                then_quit,
            });
            return false;
        }
        self.write_file(&path)
    }

    /// Writes the buffer to `path` (which becomes the edited file); false (with a message)
    /// when it could not.
    pub(super) fn write_file(&mut self, path: &Path) -> bool {
        let text = self.buffer.text();
        let shown = path.display().to_string();
        if let Err(error) = write_atomically(path, text.as_bytes()) {
            self.say(MessageKind::Error, format!("cannot save {shown}: {error}"));
            return false;
        }
        let bytes = text.len();
        self.known = Known::of_bytes(Some(text.as_bytes()));
        self.buffer.mark_saved();
        self.forget_recovery();
        if path != self.path {
            self.path = path.to_path_buf();
            self.name = shown;
        }
        self.say(
            MessageKind::Info,
            format!("saved {} ({bytes} bytes)", self.name),
        );
        true
    }

    /// Removes the recovery file when this editor wrote it or restored it: its text is saved,
    /// or the user chose to discard it.
    pub fn forget_recovery(&mut self) {
        if self.recovery_written || self.recovery_restored {
            let _ = fs::remove_file(recovery_path(&self.path));
        }
        self.recovery_written = false;
        self.recovery_restored = false;
        self.autosave_due = None;
    }

    /// The unsaved text, if the buffer differs from the file.
    pub fn unsaved_text(&self) -> Option<&str> {
        self.buffer.is_modified().then(|| self.buffer.text())
    }

    /// Writes the buffer to the recovery file beside the file (after a panic or a signal);
    /// returns its path when the buffer had unsaved changes.
    pub fn write_recovery(&self) -> Option<Result<PathBuf, String>> {
        let text = self.unsaved_text()?;
        let path = recovery_path(&self.path);
        Some(
            write_atomically(&path, text.as_bytes())
                .map(|()| path.clone())
                .map_err(|error| format!("cannot write {}: {error}", path.display())),
        )
    }

    /// The autosave: [`AUTOSAVE`] after an edit the unsaved text goes to the recovery file
    /// (an undo back to the saved text removes it).
    pub(super) fn autosave(&mut self, now: Instant) {
        if self.autosave_due.is_none_or(|due| due > now) {
            return;
        }
        self.autosave_due = None;
        match self.write_recovery() {
            Some(Ok(_)) => self.recovery_written = true,
            Some(Err(error)) => self.say(MessageKind::Warning, error),
            None => {
                if self.recovery_written {
                    let _ = fs::remove_file(recovery_path(&self.path));
                    self.recovery_written = false;
                }
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn scratch(name: &str) -> PathBuf {
        let dir = std::env::temp_dir().join(format!("knitc-file-{name}-{}", std::process::id()));
        let _ = fs::remove_dir_all(&dir);
        fs::create_dir_all(&dir).unwrap();
        dir
    }

    #[test]
    fn an_atomic_write_replaces_the_file_keeps_its_mode_and_leaves_no_temporary() {
        let dir = scratch("atomic");
        let path = dir.join("a.knit");
        fs::write(&path, "old").unwrap();
        fs::set_permissions(&path, fs::Permissions::from_mode(0o640)).unwrap();
        write_atomically(&path, b"new").unwrap();
        assert_eq!(fs::read_to_string(&path).unwrap(), "new");
        let mode = fs::metadata(&path).unwrap().permissions().mode() & 0o777;
        assert_eq!(mode, 0o640);
        assert_eq!(fs::read_dir(&dir).unwrap().count(), 1);
        assert_eq!(recovery_path(&path), dir.join("a.knit.recover"));
        fs::remove_dir_all(&dir).unwrap();
    }

    #[test]
    fn a_new_file_is_readable_by_others_as_the_umask_allows() {
        let dir = scratch("new");
        let path = dir.join("b.knit");
        write_atomically(&path, b"x").unwrap();
        let mode = fs::metadata(&path).unwrap().permissions().mode() & 0o777;
        // The temporary file's private 0600 must not leak into the saved file: it gets what
        // any new file gets here, 0666 less the process's umask.
        let status = fs::read_to_string("/proc/self/status").unwrap_or_default();
        let umask = status
            .lines()
            .find_map(|line| line.strip_prefix("Umask:"))
            .and_then(|value| u32::from_str_radix(value.trim(), 8).ok());
        match umask {
            Some(umask) => assert_eq!(mode, 0o666 & !umask, "{mode:o}"),
            None => assert_eq!(mode & 0o600, 0o600, "{mode:o}"),
        }
        fs::remove_dir_all(&dir).unwrap();
    }

    #[test]
    fn a_save_asks_before_replacing_a_read_only_or_changed_file() {
        let dir = scratch("conflict");
        let path = dir.join("c.knit");
        fs::write(&path, "one").unwrap();
        let known = Known::now(&path);
        assert_eq!(conflict(&path, Some(known)), None);
        fs::write(&path, "two").unwrap();
        assert_eq!(conflict(&path, Some(known)), Some(Conflict::ChangedOnDisk));
        assert_eq!(conflict(&path, None), Some(Conflict::Exists));
        fs::set_permissions(&path, fs::Permissions::from_mode(0o444)).unwrap();
        assert_eq!(
            conflict(&path, Some(Known::now(&path))),
            Some(Conflict::ReadOnly)
        );
        assert_eq!(conflict(&dir.join("new.knit"), None), None);
        assert_eq!(
            conflict(&dir.join("gone.knit"), Some(Known::of_bytes(None))),
            None
        );
        fs::remove_dir_all(&dir).unwrap();
    }
}
