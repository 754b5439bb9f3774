//! Files in and out. Every input file — map, scenario, preset, tuning log, keys file,
//! snapshot suite, race file, merge part — is read by the one bounded reader ([`read`])
//! and every problem with one is a [`SourceError`]; every file written is written
//! atomically ([`write`]).

mod error;
mod read;
mod write;

pub use error::SourceError;
pub use read::{
    Input, check_regular, decode_utf8, describe, file_kind, read_bytes, read_bytes_if_exists,
    read_text, read_text_if_exists,
};
pub use write::{check_target, write_atomic, write_atomic_with};
