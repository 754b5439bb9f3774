//! Atomic file writes shared by every file antlab saves: write a temporary file beside the
//! target, flush it to disk, then rename it over the target, so a crash or a failed write
//! never leaves a half-written file behind.

use std::io::{self, Write};
use std::path::Path;

/// Writes `contents` to `path` atomically (temporary file in the same directory + rename).
pub fn write_atomic(path: &Path, contents: &[u8]) -> io::Result<()> {
    write_atomic_with(path, contents, |tmp, dest| std::fs::rename(tmp, dest))
}

/// As [`write_atomic`], with the final rename supplied by the caller; tests use it to
/// simulate a crash between the write and the rename.
pub fn write_atomic_with(
    path: &Path,
    contents: &[u8],
    rename: impl FnOnce(&Path, &Path) -> io::Result<()>,
) -> io::Result<()> {
    check_target(path)?;
    let dir = match path.parent() {
        Some(p) if !p.as_os_str().is_empty() => p,
        _ => Path::new("."),
    };
    let name = path
        .file_name()
        .map_or_else(|| "file".into(), |n| n.to_string_lossy().into_owned());
    remove_stale(dir, &name);
    let prefix = format!("{}{}.", temp_prefix(&name), std::process::id());
    let mut tmp = tempfile::Builder::new()
        .prefix(&prefix)
        .suffix(".tmp")
        .tempfile_in(dir)
        .map_err(plain)?;
    // Through the `File`, not the `NamedTempFile`, whose errors carry the temporary path.
    tmp.as_file_mut().write_all(contents).map_err(plain)?;
    tmp.as_file().sync_all().map_err(plain)?;
    // Keep the permissions of the file it replaces; a new file gets the usual 0644 rather
    // than the temporary file's private 0600.
    match std::fs::metadata(path) {
        Ok(meta) => {
            let _ = std::fs::set_permissions(tmp.path(), meta.permissions());
        }
        Err(_) => {
            #[cfg(unix)]
            {
                use std::os::unix::fs::PermissionsExt;
                let _ =
                    std::fs::set_permissions(tmp.path(), std::fs::Permissions::from_mode(0o644));
            }
        }
    }
    let tmp_path = tmp.into_temp_path();
    rename(&tmp_path, path).map_err(plain)?;
    // The rename consumed the temporary file; forget it so its drop does not delete `path`.
    let _ = tmp_path.keep();
    Ok(())
}

/// Refuses a target that exists and is not a regular file (followed through a link), the
/// check every save makes and commands make on their outputs before any work: the rename
/// would put a file in place of a device, a FIFO or a socket (for root, in place of
/// `/dev/null` itself), and a folder cannot be renamed over.
pub fn check_target(path: &Path) -> io::Result<()> {
    let Ok(meta) = std::fs::metadata(path) else {
        return Ok(());
    };
    if meta.is_file() {
        return Ok(());
    }
    let what = super::read::file_kind(&meta);
    Err(io::Error::new(
        io::ErrorKind::InvalidInput,
        format!("is {what}, not a regular file: antlab writes its files only as regular files"),
    ))
}

/// An I/O error as the few words of [`super::describe`], without the OS's error number or
/// the temporary file's path that `tempfile` adds: the caller names the file it saves.
fn plain(e: io::Error) -> io::Error {
    io::Error::new(e.kind(), super::describe(&e))
}

/// What the temporary files of saves of `name` start with; then the writer's process id,
/// `.`, six random characters and `.tmp`.
fn temp_prefix(name: &str) -> String {
    format!(".antlab-{name}.")
}

/// Removes the temporary files a save of `name` in `dir` left when its process was killed
/// between writing and renaming (`kill -9`, a full disk): those whose process is gone. A
/// save under way in another process keeps its file.
fn remove_stale(dir: &Path, name: &str) {
    let Ok(entries) = std::fs::read_dir(dir) else {
        return;
    };
    let prefix = temp_prefix(name);
    for entry in entries.flatten() {
        let file = entry.file_name();
        let Some(rest) = file.to_str().and_then(|f| f.strip_prefix(&prefix)) else {
            continue;
        };
        if let Some(pid) = writer_of(rest)
            && !alive(pid)
        {
            let _ = std::fs::remove_file(entry.path());
        }
    }
}

/// The process id in `PID.XXXXXX.tmp`, the rest of a temporary file's name; `None` for
/// any other name.
fn writer_of(rest: &str) -> Option<u32> {
    let (pid, random) = rest.strip_suffix(".tmp")?.split_once('.')?;
    let random_ok = random.len() == 6 && random.chars().all(|c| c.is_ascii_alphanumeric());
    let pid_ok = !pid.is_empty() && pid.chars().all(|c| c.is_ascii_digit());
    (random_ok && pid_ok).then(|| pid.parse().ok()).flatten()
}

/// Whether process `pid` still runs (on other systems: assumed so, nothing is removed).
fn alive(pid: u32) -> bool {
    #[cfg(unix)]
    {
        let Ok(pid) = i32::try_from(pid) else {
            return true;
        };
        // SAFETY: signal 0 only asks whether the process exists; nothing is sent.
        let r = unsafe { libc::kill(pid, 0) };
        r == 0 || std::io::Error::last_os_error().raw_os_error() != Some(libc::ESRCH)
    }
    #[cfg(not(unix))]
    {
        let _ = pid;
        true
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn failed_rename_leaves_old_file_intact_and_no_temp_behind() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("map.txt");
        std::fs::write(&path, "old").unwrap();
        let err = write_atomic_with(&path, b"new contents", |_, _| {
            Err(io::Error::other("simulated crash before rename"))
        });
        assert!(err.is_err());
        assert_eq!(std::fs::read_to_string(&path).unwrap(), "old");
        let leftovers: Vec<_> = std::fs::read_dir(dir.path()).unwrap().collect();
        assert_eq!(
            leftovers.len(),
            1,
            "temporary file left behind: {leftovers:?}"
        );
    }

    #[cfg(unix)]
    #[test]
    fn new_files_are_readable_by_others_and_old_modes_are_kept() {
        use std::os::unix::fs::PermissionsExt;
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("new.ron");
        write_atomic(&path, b"x").unwrap();
        let mode = |p: &Path| std::fs::metadata(p).unwrap().permissions().mode() & 0o777;
        assert_eq!(mode(&path), 0o644);
        std::fs::set_permissions(&path, std::fs::Permissions::from_mode(0o600)).unwrap();
        write_atomic(&path, b"y").unwrap();
        assert_eq!(mode(&path), 0o600);
    }

    #[test]
    fn stale_temporary_files_of_a_dead_writer_are_removed_on_the_next_save() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("map.txt");
        // A process id no process has (above the kernel's largest), one that runs (ours),
        // and the files of another target.
        let dead = dir.path().join(".antlab-map.txt.4194305.Ab3dE9.tmp");
        let live = dir
            .path()
            .join(format!(".antlab-map.txt.{}.Zz9yY8.tmp", std::process::id()));
        let other = dir.path().join(".antlab-map.txt.2.4194305.Ab3dE9.tmp");
        for p in [&dead, &live, &other] {
            std::fs::write(p, "half").unwrap();
        }
        write_atomic(&path, b"new").unwrap();
        assert!(!dead.exists(), "a dead writer's file is removed");
        assert!(live.exists() && other.exists(), "others are kept");
        assert_eq!(writer_of("12.abcdef.tmp"), Some(12));
        assert_eq!(writer_of("12.abc.tmp"), None);
        assert_eq!(writer_of("x.abcdef.tmp"), None);
    }

    #[cfg(unix)]
    #[test]
    fn a_device_a_fifo_or_a_folder_is_never_replaced_by_a_save() {
        let dir = tempfile::tempdir().unwrap();
        let fifo = dir.path().join("pipe");
        let status = std::process::Command::new("mkfifo")
            .arg(&fifo)
            .status()
            .unwrap();
        assert!(status.success());
        let folder = dir.path().join("folder");
        std::fs::create_dir(&folder).unwrap();
        let link = dir.path().join("null-link");
        std::os::unix::fs::symlink("/dev/null", &link).unwrap();
        for (target, what) in [
            (&fifo, "a FIFO (named pipe)"),
            (&folder, "a directory"),
            (&link, "a character device"),
        ] {
            let e = write_atomic(target, b"x").unwrap_err().to_string();
            assert_eq!(
                e,
                format!(
                    "is {what}, not a regular file: antlab writes its files only as regular files"
                )
            );
        }
        use std::os::unix::fs::FileTypeExt;
        assert!(std::fs::metadata(&fifo).unwrap().file_type().is_fifo());
        assert!(
            std::fs::symlink_metadata(&link)
                .unwrap()
                .file_type()
                .is_symlink()
        );
        assert_eq!(
            std::fs::read_dir(dir.path()).unwrap().count(),
            3,
            "no temporary file left"
        );
    }

    #[test]
    fn a_failed_save_says_why_without_the_temporary_path_or_an_error_number() {
        let dir = tempfile::tempdir().unwrap();
        let e = write_atomic(&dir.path().join("missing/x.txt"), b"x").unwrap_err();
        assert_eq!(e.to_string(), "no such file");
        let e = write_atomic_with(&dir.path().join("x.txt"), b"x", |_, _| {
            Err(io::Error::from_raw_os_error(27))
        })
        .unwrap_err();
        assert_eq!(e.to_string(), "File too large");
    }

    #[test]
    fn write_replaces_contents() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("p.ron");
        write_atomic(&path, b"one").unwrap();
        write_atomic(&path, b"two").unwrap();
        assert_eq!(std::fs::read_to_string(&path).unwrap(), "two");
    }
}
