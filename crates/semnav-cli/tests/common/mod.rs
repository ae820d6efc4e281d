//! What the `semnav` binary's tests share: running it with a time limit, reading its output as it
//! runs, and failing on a panic (101), an abort (134) or a crash (139 or any signal); the examples'
//! paths; output as text, and what it must say.
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic, dead_code)]

use std::io::Read;
use std::path::Path;
use std::process::{Command, Output, Stdio};
use std::time::{Duration, Instant};

/// Run `semnav args`, killing it after `limit`; panics if it ran that long or did not exit normally.
/// Its output is read while it runs, so that a long output cannot fill the pipe and stall it.
pub fn semnav_within(args: &[&str], limit: Duration) -> Output {
    semnav_env_within(args, &[], limit)
}

/// The same with the variables `env` set, and none of the model server's settings from this
/// environment (`OPENAI_API_KEY`, `SEMNAV_BASE_URL`, `SEMNAV_MODEL`, `SEMNAV_TIMEOUT_S`,
/// `SEMNAV_MAX_RETRIES`).
pub fn semnav_env_within(args: &[&str], env: &[(&str, &str)], limit: Duration) -> Output {
    let mut command = Command::new(env!("CARGO_BIN_EXE_semnav"));
    command.args(args);
    for var in [
        "OPENAI_API_KEY",
        "SEMNAV_BASE_URL",
        "SEMNAV_MODEL",
        "SEMNAV_TIMEOUT_S",
        "SEMNAV_MAX_RETRIES",
    ] {
        command.env_remove(var);
    }
    command.envs(env.iter().copied());
    let mut child = command
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    let drain = |mut pipe: Box<dyn Read + Send>| {
        std::thread::spawn(move || {
            let mut bytes = Vec::new();
            pipe.read_to_end(&mut bytes).unwrap();
            bytes
        })
    };
    let stdout = drain(Box::new(child.stdout.take().unwrap()));
    let stderr = drain(Box::new(child.stderr.take().unwrap()));
    let started = Instant::now();
    let status = loop {
        if let Some(status) = child.try_wait().unwrap() {
            break status;
        }
        if started.elapsed() > limit {
            child.kill().unwrap();
            panic!("semnav {args:?} still running after {limit:?}");
        }
        std::thread::sleep(Duration::from_millis(20));
    };
    let o = Output {
        status,
        stdout: stdout.join().unwrap(),
        stderr: stderr.join().unwrap(),
    };
    let code = o.status.code();
    assert!(
        code.is_some() && ![101, 134, 139].contains(&code.unwrap()),
        "semnav {args:?} ended with {:?}: {}",
        o.status,
        String::from_utf8_lossy(&o.stderr)
    );
    o
}

/// The path of `examples/NAME`.
pub fn example(name: &str) -> String {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../../examples")
        .join(name)
        .display()
        .to_string()
}

/// Output bytes as text.
pub fn text(bytes: &[u8]) -> String {
    String::from_utf8_lossy(bytes).into_owned()
}

/// Asserts that the output `bytes` say `needle`, showing them all where they do not.
pub fn assert_says(bytes: &[u8], needle: &str) {
    let said = text(bytes);
    assert!(said.contains(needle), "expected {needle:?} in:\n{said}");
}
