//! Reading a user's text file (a knowledge-base file, a scenario, an ablation file) with a
//! size bound and an error that says what is actually wrong: the path does not exist, is a
//! directory, is a device or another non-regular file, is too large, or is not UTF-8.
//!
//! Only regular files are read, so `/dev/zero` or a FIFO cannot make a reader block or grow
//! without bound; the size is checked before reading and again while reading (a file that
//! grows between the two is cut at the bound and refused).
//!
//! It lives here, with the environment contract, because both sides read user files: the
//! agent core its knowledge base, the simulator its scenarios (`vecsra-core` re-exports it as
//! `vecsra_core::textfile`). Like the rest of this crate it needs nothing beyond `std`.

use std::io::Read as _;
use std::path::Path;

/// The largest text file read, bytes (16 MiB: the bundled knowledge base is about 60 KB and
/// the largest bundled scenario about 10 KB).
pub const MAX_TEXT_FILE_BYTES: u64 = 16 << 20;

/// Why a text file could not be read.
#[derive(Debug)]
#[non_exhaustive]
pub enum TextFileError {
    /// Nothing exists at the path.
    NotFound,
    /// The path is a directory.
    Directory,
    /// The path is a device, a FIFO or a socket.
    NotRegular,
    /// The file is larger than the bound.
    TooLarge {
        /// The bound, bytes.
        max: u64,
    },
    /// The file is not UTF-8 text.
    NotUtf8 {
        /// 1-based line of the first invalid byte.
        line: usize,
        /// 1-based column (characters) of the first invalid byte.
        column: usize,
    },
    /// Another I/O error (permissions, ...); shown in the message, so not also a `source`.
    Io(std::io::Error),
}

impl std::fmt::Display for TextFileError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            TextFileError::NotFound => write!(f, "does not exist"),
            TextFileError::Directory => write!(f, "is a directory, not a file"),
            TextFileError::NotRegular => {
                write!(f, "is not a regular file (a device, a FIFO or a socket)")
            }
            TextFileError::TooLarge { max } => write!(f, "is larger than the limit of {max} bytes"),
            TextFileError::NotUtf8 { line, column } => write!(
                f,
                "is not UTF-8 text (invalid byte at line {line}, column {column})"
            ),
            TextFileError::Io(e) => write!(f, "cannot be read: {e}"),
        }
    }
}

impl std::error::Error for TextFileError {}

/// Reads `path` as UTF-8 text of at most `max` bytes; only regular files (symbolic links are
/// followed).
///
/// # Errors
/// See [`TextFileError`].
pub fn read_text(path: &Path, max: u64) -> Result<String, TextFileError> {
    let meta = std::fs::metadata(path).map_err(|e| match e.kind() {
        std::io::ErrorKind::NotFound => TextFileError::NotFound,
        _ => TextFileError::Io(e),
    })?;
    if meta.is_dir() {
        return Err(TextFileError::Directory);
    }
    if !meta.is_file() {
        return Err(TextFileError::NotRegular);
    }
    if meta.len() > max {
        return Err(TextFileError::TooLarge { max });
    }
    let file = std::fs::File::open(path).map_err(TextFileError::Io)?;
    let mut bytes = Vec::with_capacity(meta.len() as usize);
    file.take(max.saturating_add(1))
        .read_to_end(&mut bytes)
        .map_err(TextFileError::Io)?;
    if bytes.len() as u64 > max {
        return Err(TextFileError::TooLarge { max });
    }
    String::from_utf8(bytes).map_err(|e| {
        let valid = &e.as_bytes()[..e.utf8_error().valid_up_to()];
        // The prefix is valid UTF-8 by construction.
        let before = std::str::from_utf8(valid).unwrap_or_default();
        let line = before.matches('\n').count() + 1;
        let column = before.rsplit('\n').next().map_or(0, |l| l.chars().count()) + 1;
        TextFileError::NotUtf8 { line, column }
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn tmp(name: &str) -> std::path::PathBuf {
        let d = std::env::temp_dir().join(format!("vecsra-textfile-{}", std::process::id()));
        std::fs::create_dir_all(&d).unwrap();
        d.join(name)
    }

    #[test]
    fn each_problem_has_its_own_message() {
        let missing = tmp("missing.toml");
        assert!(matches!(
            read_text(&missing, 100),
            Err(TextFileError::NotFound)
        ));
        let dir = tmp("adir");
        std::fs::create_dir_all(&dir).unwrap();
        assert_eq!(
            read_text(&dir, 100).unwrap_err().to_string(),
            "is a directory, not a file"
        );
        assert!(matches!(
            read_text(Path::new("/dev/null"), 100),
            Err(TextFileError::NotRegular)
        ));
        let bad = tmp("bad.pl");
        std::fs::write(&bad, b"ok.\nab\xffc\n").unwrap();
        assert_eq!(
            read_text(&bad, 100).unwrap_err().to_string(),
            "is not UTF-8 text (invalid byte at line 2, column 3)"
        );
        let big = tmp("big.pl");
        std::fs::write(&big, vec![b'a'; 101]).unwrap();
        assert!(matches!(
            read_text(&big, 100),
            Err(TextFileError::TooLarge { max: 100 })
        ));
        assert_eq!(read_text(&big, 101).unwrap().len(), 101);
    }
}
