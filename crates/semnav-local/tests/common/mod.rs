//! What the model tests share: finding the model file, or saying how to get it.

use std::path::PathBuf;

use semnav_local::catalog;

/// The default model (or `SEMNAV_MODEL`'s), or `None` after printing the command that fetches it. With
/// `SEMNAV_REQUIRE_MODEL=1` (as `.ci/run` sets) a missing model fails the test instead.
pub fn model_file() -> Option<PathBuf> {
    let problem = match catalog::resolve(None) {
        Ok(file) if file.path.exists() => return Some(file.path),
        Ok(file) => format!("{} is missing; {}", file.path.display(), file.fetch_hint()),
        Err(e) => e.to_string(),
    };
    assert!(
        std::env::var_os("SEMNAV_REQUIRE_MODEL").is_none_or(|v| v != "1"),
        "SEMNAV_REQUIRE_MODEL=1 and {problem}"
    );
    eprintln!("skipped: {problem}");
    None
}
