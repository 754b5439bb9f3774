//! The one bounded reader every input file goes through. It opens the file without
//! blocking (a FIFO opened for reading would otherwise wait for a writer, and hang the
//! command or the workbench), refuses what the opened file is not — a regular file — by
//! the metadata of the opened descriptor (not of the path, which may change in between),
//! and reads at most the limit + 1 bytes, so `/dev/zero`, `/dev/urandom` or a file that
//! grows while it is read cost at most the limit: a size in the metadata is only a hint.

use super::SourceError;
use std::fs::{File, OpenOptions};
use std::io::{self, Read};
use std::path::Path;

/// What an input file is, for its errors ("a map file"), and the most bytes read of it.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Input {
    pub what: &'static str,
    pub limit: u64,
}

impl Input {
    pub const fn new(what: &'static str, limit: u64) -> Input {
        Input { what, limit }
    }
}

/// The bytes of the regular file at `path`, at most `input.limit` of them (else an error
/// naming the limit).
pub fn read_bytes(path: &Path, input: Input) -> Result<Vec<u8>, SourceError> {
    read_bytes_if_exists(path, input)?.ok_or_else(|| SourceError::file(&name(path), "no such file"))
}

/// [`read_bytes`], with `None` when there is no file at `path` (an optional file).
pub fn read_bytes_if_exists(path: &Path, input: Input) -> Result<Option<Vec<u8>>, SourceError> {
    let file = name(path);
    let fail = |message: String| SourceError::file(&file, message);
    let mut handle = match open(path) {
        Ok(f) => f,
        Err(e) if e.kind() == io::ErrorKind::NotFound => return Ok(None),
        Err(e) => return Err(fail(describe(&e))),
    };
    let meta = handle.metadata().map_err(|e| fail(describe(&e)))?;
    if !meta.is_file() {
        return Err(fail(not_regular(&meta, input.what)));
    }
    if meta.len() > input.limit {
        return Err(fail(format!(
            "file is {} bytes; the limit for {} is {} bytes",
            meta.len(),
            input.what,
            input.limit
        )));
    }
    let mut bytes = Vec::new();
    // The size is a hint (the file may grow); the reservation is the limit at most.
    let hint = usize::try_from(meta.len().min(input.limit)).unwrap_or(0);
    bytes
        .try_reserve_exact(hint.saturating_add(1))
        .map_err(|_| fail(format!("not enough memory to read {} bytes", meta.len())))?;
    (&mut handle)
        .take(input.limit.saturating_add(1))
        .read_to_end(&mut bytes)
        .map_err(|e| fail(describe(&e)))?;
    if bytes.len() as u64 > input.limit {
        return Err(fail(format!(
            "more than {} bytes; the limit for {} is {} bytes",
            input.limit, input.what, input.limit
        )));
    }
    Ok(Some(bytes))
}

/// Checks, without reading or blocking, that `path` is a regular file (before it is opened
/// for writing, which would wait on a FIFO).
pub fn check_regular(path: &Path, input: Input) -> Result<(), SourceError> {
    let file = name(path);
    let handle = open(path).map_err(|e| SourceError::file(&file, describe(&e)))?;
    let meta = handle
        .metadata()
        .map_err(|e| SourceError::file(&file, describe(&e)))?;
    if meta.is_file() {
        Ok(())
    } else {
        Err(SourceError::file(&file, not_regular(&meta, input.what)))
    }
}

/// The text of the regular file at `path` (see [`read_bytes`] and [`decode_utf8`]).
pub fn read_text(path: &Path, input: Input) -> Result<String, SourceError> {
    let bytes = read_bytes(path, input)?;
    decode_utf8(&bytes, &name(path), input.what)
}

/// [`read_text`], with `None` when there is no file at `path`.
pub fn read_text_if_exists(path: &Path, input: Input) -> Result<Option<String>, SourceError> {
    match read_bytes_if_exists(path, input)? {
        Some(bytes) => decode_utf8(&bytes, &name(path), input.what).map(Some),
        None => Ok(None),
    }
}

/// Decodes a file's bytes as UTF-8 without its byte-order mark (accepted in every input),
/// naming the line and column of the first byte that is not UTF-8.
pub fn decode_utf8(bytes: &[u8], file: &str, what: &str) -> Result<String, SourceError> {
    match std::str::from_utf8(bytes) {
        Ok(s) => Ok(s.strip_prefix('\u{feff}').unwrap_or(s).to_string()),
        Err(e) => {
            let good = &bytes[..e.valid_up_to()];
            let line = good.iter().filter(|&&b| b == b'\n').count() + 1;
            let line_start = good.iter().rposition(|&b| b == b'\n').map_or(0, |i| i + 1);
            let col = String::from_utf8_lossy(&good[line_start..]).chars().count() + 1;
            Err(SourceError::at(
                file,
                line,
                col,
                format!("invalid UTF-8: expected {what} in UTF-8 text"),
            ))
        }
    }
}

/// How errors name `path`.
fn name(path: &Path) -> String {
    path.display().to_string()
}

/// Opens for reading without waiting: on Unix with `O_NONBLOCK`, which makes opening a FIFO
/// return at once, and `O_NOCTTY`, so a terminal device never becomes the controlling one.
fn open(path: &Path) -> io::Result<File> {
    let mut options = OpenOptions::new();
    options.read(true);
    #[cfg(unix)]
    {
        use std::os::unix::fs::OpenOptionsExt;
        options.custom_flags(libc::O_NONBLOCK | libc::O_NOCTTY);
    }
    options.open(path)
}

/// Why a file that is not a regular file is refused, by what it is.
fn not_regular(meta: &std::fs::Metadata, what: &str) -> String {
    let kind = file_kind(meta);
    if kind == "a directory" {
        format!("is a directory, not {what}")
    } else {
        format!("is {kind}, not a regular file: {what} is read only from a regular file")
    }
}

/// What `meta` is, in words: "a directory", "a FIFO (named pipe)", "a character device"…
pub fn file_kind(meta: &std::fs::Metadata) -> &'static str {
    let t = meta.file_type();
    if t.is_dir() {
        return "a directory";
    }
    #[cfg(unix)]
    {
        use std::os::unix::fs::FileTypeExt;
        if t.is_fifo() {
            return "a FIFO (named pipe)";
        }
        if t.is_char_device() {
            return "a character device";
        }
        if t.is_block_device() {
            return "a block device";
        }
        if t.is_socket() {
            return "a socket";
        }
    }
    "not a file"
}

/// An I/O error in a few words, without the OS's error number.
pub fn describe(e: &io::Error) -> String {
    match e.kind() {
        io::ErrorKind::NotFound => "no such file".into(),
        io::ErrorKind::PermissionDenied => "permission denied".into(),
        _ => {
            let text = e.to_string();
            match text.find(" (os error") {
                Some(i) => text[..i].to_string(),
                None => text,
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::time::{Duration, Instant};

    const SMALL: Input = Input::new("a test file", 16);

    #[test]
    fn a_regular_file_within_the_limit_is_read_whole() {
        let dir = tempfile::tempdir().unwrap();
        let p = dir.path().join("f.txt");
        std::fs::write(&p, "\u{feff}0123456789ab").unwrap();
        assert_eq!(
            read_text(&p, SMALL).unwrap(),
            "0123456789ab",
            "without its BOM"
        );
        std::fs::write(&p, "0123456789abcdef").unwrap();
        assert_eq!(
            read_bytes(&p, SMALL).unwrap().len(),
            16,
            "exactly the limit"
        );
    }

    #[test]
    fn a_file_over_the_limit_is_refused_naming_the_limit() {
        let dir = tempfile::tempdir().unwrap();
        let p = dir.path().join("big.txt");
        std::fs::write(&p, [b'.'; 17]).unwrap();
        let e = read_bytes(&p, SMALL).unwrap_err().to_string();
        assert!(e.ends_with("the limit for a test file is 16 bytes"), "{e}");
        assert!(e.starts_with(&p.display().to_string()), "{e}");
    }

    #[cfg(unix)]
    #[test]
    fn endless_devices_are_refused_before_a_byte_is_read() {
        for dev in ["/dev/zero", "/dev/urandom", "/dev/null"] {
            let e = read_bytes(Path::new(dev), SMALL).unwrap_err().to_string();
            assert_eq!(
                e,
                format!(
                    "{dev}: is a character device, not a regular file: a test file is read \
                     only from a regular file"
                )
            );
        }
    }

    #[cfg(unix)]
    #[test]
    fn a_fifo_with_no_writer_is_refused_at_once() {
        let dir = tempfile::tempdir().unwrap();
        let p = dir.path().join("pipe");
        let status = std::process::Command::new("mkfifo")
            .arg(&p)
            .status()
            .unwrap();
        assert!(status.success());
        let clock = Instant::now();
        let e = read_bytes(&p, SMALL).unwrap_err().to_string();
        assert!(clock.elapsed() < Duration::from_secs(2), "it waited");
        assert!(
            e.contains("is a FIFO (named pipe), not a regular file"),
            "{e}"
        );
    }

    #[test]
    fn a_directory_and_a_missing_file_say_what_they_are() {
        let dir = tempfile::tempdir().unwrap();
        let e = read_bytes(dir.path(), SMALL).unwrap_err();
        assert_eq!(e.message(), "is a directory, not a test file");
        let missing = dir.path().join("nope");
        assert_eq!(
            read_bytes(&missing, SMALL).unwrap_err().message(),
            "no such file"
        );
        assert_eq!(read_text_if_exists(&missing, SMALL).unwrap(), None);
    }

    #[test]
    fn invalid_utf8_names_line_and_column() {
        let err = decode_utf8(b"S..\n.\xff.\n", "bad.txt", "a map file").unwrap_err();
        assert_eq!(
            err.to_string(),
            "bad.txt:2:2: invalid UTF-8: expected a map file in UTF-8 text"
        );
    }
}
