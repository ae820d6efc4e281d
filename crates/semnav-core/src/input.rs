//! Reading an input file as text, safely: only a regular file (not a directory, a device such as
//! `/dev/zero`, or a FIFO that would block forever), no larger than a named limit, and read with that
//! cap so a file that grows while it is read cannot exceed it.

use std::io::Read;
use std::path::Path;

/// Why an input file could not be read.
#[derive(Debug, thiserror::Error)]
pub enum ReadError {
    /// The operating system's error (no such file, no permission, ...).
    #[error(transparent)]
    Io(#[from] std::io::Error),
    /// A directory, device, FIFO or socket.
    #[error("not a regular file ({0})")]
    NotAFile(&'static str),
    /// Larger than the limit.
    #[error("the file is larger than the {name} limit of {limit} bytes ({found})")]
    TooLarge {
        /// The limit's name, as `docs/limits.md` lists it.
        name: &'static str,
        /// The limit, bytes.
        limit: u64,
        /// What was found: `N bytes`, or `more` when the file grew while it was read.
        found: String,
    },
    /// Not UTF-8 text.
    #[error("not UTF-8 text: {0}")]
    NotUtf8(#[from] std::string::FromUtf8Error),
}

/// What kind of non-regular file `meta` describes.
fn kind(meta: &std::fs::Metadata) -> Option<&'static str> {
    let t = meta.file_type();
    if t.is_file() {
        None
    } else if t.is_dir() {
        Some("a directory")
    } else {
        Some("a device, FIFO or socket")
    }
}

/// The text of the regular file at `path`, at most `max_bytes` long; `limit_name` names the limit in
/// the error.
pub fn read_text(path: &Path, max_bytes: u64, limit_name: &'static str) -> Result<String, ReadError> {
    let too_large = |found: String| ReadError::TooLarge {
        name: limit_name,
        limit: max_bytes,
        found,
    };
    // Checked before opening: opening a FIFO for reading blocks until a writer comes.
    let meta = std::fs::metadata(path)?;
    if let Some(k) = kind(&meta) {
        return Err(ReadError::NotAFile(k));
    }
    if meta.len() > max_bytes {
        return Err(too_large(format!("{} bytes", meta.len())));
    }
    let file = std::fs::File::open(path)?;
    // The path may have been replaced between the two looks.
    if let Some(k) = kind(&file.metadata()?) {
        return Err(ReadError::NotAFile(k));
    }
    let mut bytes = Vec::with_capacity(meta.len() as usize);
    file.take(max_bytes.saturating_add(1)).read_to_end(&mut bytes)?;
    if bytes.len() as u64 > max_bytes {
        return Err(too_large("more: it grew while it was read".into()));
    }
    Ok(String::from_utf8(bytes)?)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn reads_a_small_file_and_refuses_a_large_one() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("a.txt");
        std::fs::write(&path, "hello").unwrap();
        assert_eq!(read_text(&path, 5, "test").unwrap(), "hello");
        let e = read_text(&path, 4, "test").unwrap_err();
        assert_eq!(
            e.to_string(),
            "the file is larger than the test limit of 4 bytes (5 bytes)"
        );
    }

    #[test]
    fn refuses_directories_devices_and_fifos_without_reading() {
        let dir = tempfile::tempdir().unwrap();
        assert!(matches!(
            read_text(dir.path(), 10, "test"),
            Err(ReadError::NotAFile("a directory"))
        ));
        if Path::new("/dev/zero").exists() {
            assert!(matches!(
                read_text(Path::new("/dev/zero"), 10, "test"),
                Err(ReadError::NotAFile(_))
            ));
        }
        let fifo = dir.path().join("fifo");
        let made = std::process::Command::new("mkfifo").arg(&fifo).status();
        if made.is_ok_and(|s| s.success()) {
            // Opening it would block forever; the check comes first.
            assert!(matches!(
                read_text(&fifo, 10, "test"),
                Err(ReadError::NotAFile(_))
            ));
        }
    }

    #[test]
    fn refuses_invalid_utf8() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("b.txt");
        std::fs::write(&path, [0xff, 0xfe]).unwrap();
        assert!(matches!(read_text(&path, 10, "test"), Err(ReadError::NotUtf8(_))));
    }
}
