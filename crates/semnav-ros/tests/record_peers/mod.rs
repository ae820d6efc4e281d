//! The independent readers of recordings and of the live view, for the tests of both crates that use
//! them: the Python that `scripts/record-peers` installs them in (`SEMNAV_RECORD_PEERS_PYTHON`), and the
//! peer scripts in `crates/semnav-ros/tests/peers`. Without the variable a test skips, unless
//! `SEMNAV_REQUIRE_RECORD_PEERS=1` makes it fail.
#![allow(clippy::panic, dead_code)]

use std::path::{Path, PathBuf};

/// The peers' Python, or `None` (and a note) to skip.
pub fn python() -> Option<PathBuf> {
    match std::env::var_os("SEMNAV_RECORD_PEERS_PYTHON") {
        Some(p) => Some(PathBuf::from(p)),
        None => {
            assert!(
                std::env::var("SEMNAV_REQUIRE_RECORD_PEERS").as_deref() != Ok("1"),
                "SEMNAV_REQUIRE_RECORD_PEERS=1 but SEMNAV_RECORD_PEERS_PYTHON is not set: run scripts/record-peers"
            );
            eprintln!("skipped: the readers of recordings are not installed (scripts/record-peers)");
            None
        }
    }
}

/// The peer script called `name`.
pub fn script(name: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../semnav-ros/tests/peers")
        .join(name)
}
