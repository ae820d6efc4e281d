//! The independent readers of recordings and of the live view, for the tests of both crates that use
//! them: the Python that `scripts/record-peers` installs them in (`SEMNAV_RECORD_PEERS_PYTHON`), and the
//! peer scripts in `crates/semnav-ros/tests/peers`. Without the variable a test skips, unless
//! `SEMNAV_REQUIRE_RECORD_PEERS=1` makes it fail. The ROS2 interop tests find their own peers'
//! Python the same way ([`python_from`]).
#![allow(clippy::panic, dead_code)]

use std::path::{Path, PathBuf};

/// The peers' Python, or `None` (and a note) to skip.
pub fn python() -> Option<PathBuf> {
    python_from(
        "SEMNAV_RECORD_PEERS_PYTHON",
        "SEMNAV_REQUIRE_RECORD_PEERS",
        "the readers of recordings are not installed: run scripts/record-peers",
    )
}

/// The Python that the environment variable `var` names, or `None` (and `why_skipped` on stderr) to
/// skip; a failure instead when `require` is `1`.
pub fn python_from(var: &str, require: &str, why_skipped: &str) -> Option<PathBuf> {
    match std::env::var_os(var) {
        Some(p) => Some(PathBuf::from(p)),
        None => {
            assert!(
                std::env::var(require).as_deref() != Ok("1"),
                "{require}=1 but {var} is not set: {why_skipped}"
            );
            eprintln!("skipped: {why_skipped}");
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
