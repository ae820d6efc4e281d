//! What the model tests share: finding the model file, or saying how to get it.

use std::path::PathBuf;

use semnav_local::catalog;
use tokio::sync::{Mutex, MutexGuard};

/// Held by each test that runs the model. The tests of one binary run in parallel, and two models
/// decoding on two threads each over two cores run several times slower than one after the other: in a
/// CI run the grammar test's 580-token prompts took 34-60 s each beside the yes/no test, and its
/// first two attempts hit the 60 s answer timeout.
static MODEL_CORES: Mutex<()> = Mutex::const_new(());

/// Waits until no other test of this binary runs the model; hold the guard for the whole test.
#[allow(
    dead_code,
    reason = "grammar.rs (one model test) and the semnav crate's cli tests include this module without it"
)]
pub async fn model_cores() -> MutexGuard<'static, ()> {
    MODEL_CORES.lock().await
}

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
