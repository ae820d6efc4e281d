//! The `semnav` binary against hostile input and misbehaving model servers: every case ends
//! with a documented exit status (0 done, 1 mission failed, 2 bad input, 3 a fallback decided), never a
//! panic (101), an abort (134) or a crash (139); a server that echoes the API key never gets it into an
//! output; text with escape sequences reaches the terminal escaped.
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)]

use std::io::{BufRead, BufReader, Read, Write};
use std::path::{Path, PathBuf};
use std::process::Output;
use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::Arc;
use std::time::{Duration, Instant};

/// The key the echoing servers are sent; its tail must never show.
const KEY: &str = "sk-hostile-0123456789abcdefSECRET";
const KEY_TAIL: &str = "0123456789abcdefSECRET";

mod common;

use common::{assert_says, example, text};

/// `semnav args` with `env`, none of this environment's server settings, killed after 2 minutes.
fn semnav_env(args: &[&str], env: &[(&str, &str)]) -> Output {
    common::semnav_env_within(args, env, Duration::from_secs(120))
}

fn semnav(args: &[&str]) -> Output {
    semnav_env(args, &[])
}

/// A model server on 127.0.0.1: `answer` gets each request's number (from 0) and its `authorization`
/// header and returns the status and body; one connection per request. Returns the base URL and the
/// count of requests.
fn server(answer: impl Fn(usize, &str) -> (u16, String) + Send + 'static) -> (String, Arc<AtomicUsize>) {
    let listener = std::net::TcpListener::bind("127.0.0.1:0").unwrap();
    let port = listener.local_addr().unwrap().port();
    let count = Arc::new(AtomicUsize::new(0));
    let counted = count.clone();
    std::thread::spawn(move || {
        for stream in listener.incoming() {
            let Ok(stream) = stream else { continue };
            let mut reader = BufReader::new(stream.try_clone().unwrap());
            let (mut length, mut auth) = (0usize, String::new());
            let mut line = String::new();
            while reader.read_line(&mut line).unwrap_or(0) > 2 {
                let lower = line.to_ascii_lowercase();
                if let Some(v) = lower.strip_prefix("content-length:") {
                    length = v.trim().parse().unwrap_or(0);
                }
                if lower.starts_with("authorization:") {
                    auth = line["authorization:".len()..].trim().to_string();
                }
                line.clear();
            }
            let mut body = vec![0; length];
            let _ = reader.read_exact(&mut body);
            let n = counted.fetch_add(1, Ordering::SeqCst);
            let (status, body) = answer(n, &auth);
            let mut stream = stream;
            let _ = write!(
                stream,
                "HTTP/1.1 {status} X\r\ncontent-type: application/json\r\ncontent-length: {}\r\nconnection: close\r\n\r\n{body}",
                body.len()
            );
        }
    });
    (format!("http://127.0.0.1:{port}/v1"), count)
}

/// A server that echoes the request's `authorization` header: every other request in a 400's body, the
/// rest in a valid answer's reason and model name.
fn echoing_server() -> String {
    server(|n, auth| {
        if n % 2 == 0 {
            (400, format!("bad request; you sent authorization: {auth}"))
        } else {
            let answer = serde_json::json!({
                "mode": "candidate_selection", "selected_candidate": 0, "buffer": 0,
                "reason": format!("you sent {auth} and the key {}", auth.trim_start_matches("Bearer ")),
            });
            let body = serde_json::json!({
                "model": format!("echo {auth}"),
                "choices": [{"index": 0, "message": {"role": "assistant", "content": answer.to_string()}}],
            });
            (200, body.to_string())
        }
    })
    .0
}

fn assert_no_key(what: &str, text: &str) {
    assert!(!text.contains(KEY_TAIL), "{what} holds the key:\n{text}");
}

#[test]
fn a_server_that_echoes_the_key_never_gets_it_into_an_output() {
    let base = echoing_server();
    let dir = tempfile::tempdir().unwrap();
    let env = [("OPENAI_API_KEY", KEY)];
    let server_args = [
        "--reasoner",
        "openai",
        "--base-url",
        base.as_str(),
        "--retries",
        "0",
    ];
    let toxic = example("toxic-spill.yaml");

    let decisions = dir.path().join("decisions.jsonl");
    let mut args = vec!["decide", toxic.as_str(), "--json", "--log"];
    args.push(decisions.to_str().unwrap());
    args.extend(server_args);
    let o = semnav_env(&args, &env);
    assert_eq!(o.status.code(), Some(0), "{}", text(&o.stderr));
    let out = text(&o.stdout);
    assert!(
        out.contains("Bearer [redacted]"),
        "the echo is recorded, redacted: {out}"
    );
    assert_no_key("decide --json", &out);
    assert_no_key("decide's standard error", &text(&o.stderr));
    assert_no_key("decide --log", &std::fs::read_to_string(&decisions).unwrap());
    // The human-readable output too.
    let mut args = vec!["decide", toxic.as_str()];
    args.extend(server_args);
    let o = semnav_env(&args, &env);
    assert_no_key("decide", &text(&o.stdout));

    let run_log = dir.path().join("run.jsonl");
    let mut args = vec!["run", toxic.as_str(), "--json", "--log"];
    args.push(run_log.to_str().unwrap());
    args.extend(server_args);
    let o = semnav_env(&args, &env);
    assert!(matches!(o.status.code(), Some(0 | 1)), "{}", text(&o.stderr));
    assert_no_key("run --json", &text(&o.stdout));
    assert_no_key("run's standard error", &text(&o.stderr));
    let log = std::fs::read_to_string(&run_log).unwrap();
    assert!(log.contains("[redacted]"), "{log}");
    assert_no_key("the run log", &log);

    let suite = dir.path().join("suite");
    std::fs::create_dir(&suite).unwrap();
    std::fs::copy(example("toxic-spill.yaml"), suite.join("toxic-spill.yaml")).unwrap();
    let out_dir = dir.path().join("eval");
    let mut args = vec!["eval", suite.to_str().unwrap(), "--trials", "1", "--out"];
    args.push(out_dir.to_str().unwrap());
    args.extend(server_args);
    let o = semnav_env(&args, &env);
    assert_eq!(o.status.code(), Some(0), "{}", text(&o.stderr));
    assert_no_key("eval", &text(&o.stdout));
    assert_no_key("eval's standard error", &text(&o.stderr));
    let trials = std::fs::read_to_string(out_dir.join("trials.jsonl")).unwrap();
    assert!(trials.contains("[redacted]"), "{trials}");
    for entry in std::fs::read_dir(&out_dir).unwrap() {
        let path = entry.unwrap().path();
        if let Ok(written) = std::fs::read_to_string(&path) {
            assert_no_key(&path.display().to_string(), &written);
        }
    }
}

#[test]
fn a_server_that_refuses_the_configuration_ends_at_once_with_exit_2() {
    for status in [401, 403, 404] {
        let (base, count) = server(move |_, _| (status, format!("{{\"error\": \"refused {status}\"}}")));
        let started = Instant::now();
        let o = semnav_env(
            &[
                "decide",
                &example("toxic-spill.yaml"),
                "--reasoner",
                "openai",
                "--base-url",
                &base,
            ],
            &[("OPENAI_API_KEY", KEY)],
        );
        assert_eq!(o.status.code(), Some(2), "{}", text(&o.stderr));
        let err = text(&o.stderr);
        assert!(
            err.contains(&format!("HTTP {status}")) && err.contains("refused"),
            "{err}"
        );
        assert_eq!(count.load(Ordering::SeqCst), 1, "HTTP {status} is asked once");
        assert!(
            started.elapsed() < Duration::from_secs(5),
            "{:?}",
            started.elapsed()
        );
    }
    // A whole run stops asking after the first refusal, and ends as bad input.
    let (base, count) = server(|_, _| (401, "bad key".into()));
    let o = semnav(&[
        "run",
        &example("two-stage.yaml"),
        "--reasoner",
        "openai",
        "--base-url",
        &base,
    ]);
    assert_eq!(o.status.code(), Some(2), "{}", text(&o.stderr));
    assert_eq!(count.load(Ordering::SeqCst), 1);
}

#[test]
fn settings_that_cannot_make_a_request_exit_2_before_any_call() {
    let toxic = example("toxic-spill.yaml");
    let decide = |extra: &[&str], env: &[(&str, &str)]| {
        let mut args = vec!["decide", toxic.as_str(), "--reasoner", "openai"];
        args.extend(extra);
        let started = Instant::now();
        let o = semnav_env(&args, env);
        assert!(
            started.elapsed() < Duration::from_secs(5),
            "{extra:?}: {:?}",
            started.elapsed()
        );
        assert_eq!(o.status.code(), Some(2), "{extra:?}: {}", text(&o.stderr));
        text(&o.stderr)
    };
    let err = decide(&["--base-url", "notaurl"], &[]);
    assert!(err.contains("base_url") && err.contains("notaurl"), "{err}");
    let err = decide(&[], &[("SEMNAV_BASE_URL", "ftp://127.0.0.1/v1")]);
    assert!(err.contains("base_url"), "{err}");

    let dir = tempfile::tempdir().unwrap();
    let config = dir.path().join("openai.yaml");
    std::fs::write(&config, "api_key_header: \"api-key\\nX-Injected: 1\"\n").unwrap();
    let err = decide(&["--config", config.to_str().unwrap()], &[]);
    assert!(err.contains("api_key_header"), "{err}");
    let err = decide(&[], &[("OPENAI_API_KEY", "sk-line\nX-Injected: 1")]);
    assert!(err.contains("api_key_env") && !err.contains("sk-line"), "{err}");
}

#[test]
fn durations_out_of_range_exit_2_naming_their_source() {
    let file = example("toxic-spill.yaml");
    for (flag, value) in [
        ("--timeout-s", "1e300"),
        ("--timeout-s", "0"),
        ("--deadline-s", "nan"),
        ("--deadline-s", "inf"),
        ("--deadline-s", "-1"),
    ] {
        // `--flag=value`: a value that starts with `-` is not taken for a flag.
        let arg = format!("{flag}={value}");
        let o = semnav(&["decide", &file, "--reasoner", "openai", &arg]);
        assert_eq!(o.status.code(), Some(2), "{flag} {value}");
        let err = text(&o.stderr);
        assert!(err.contains(flag), "{flag} {value}: {err}");
    }
    let o = semnav_env(
        &["decide", &file, "--reasoner", "openai"],
        &[("SEMNAV_TIMEOUT_S", "nan")],
    );
    assert_eq!(o.status.code(), Some(2));
    assert_says(&o.stderr, "SEMNAV_TIMEOUT_S");

    let dir = tempfile::tempdir().unwrap();
    for (key, value) in [
        ("timeout_s", ".nan"),
        ("backoff_s", "-1"),
        ("backoff_max_s", ".inf"),
        ("timeout_s", "1e300"),
    ] {
        let config = dir.path().join("openai.yaml");
        std::fs::write(&config, format!("{key}: {value}\n")).unwrap();
        let o = semnav(&[
            "decide",
            &file,
            "--reasoner",
            "openai",
            "--config",
            config.to_str().unwrap(),
        ]);
        assert_eq!(o.status.code(), Some(2), "{key}: {value}");
        let err = text(&o.stderr);
        assert!(
            err.contains(key) && err.contains("openai.yaml"),
            "{key}: {value}: {err}"
        );
    }
}

/// A decision log for `scenario` whose every answer is invalid.
fn invalid_log(dir: &Path, scenario: &str) -> PathBuf {
    let log = dir.join(format!("{scenario}.jsonl"));
    let attempt =
        serde_json::json!({"raw_answer": "no idea", "error": null, "latency_s": 1.0, "tokens": null});
    let record = serde_json::json!({
        "scenario": scenario, "stage": 1, "backend": "openai", "model": "m", "prompt": "",
        "attempts": [attempt, attempt, attempt], "decision": null, "fallback": null, "latency_s": 3.0
    });
    std::fs::write(&log, format!("{record}\n")).unwrap();
    log
}

#[test]
fn a_fallback_decision_exits_3_and_says_so() {
    let dir = tempfile::tempdir().unwrap();
    let log = invalid_log(dir.path(), "toxic-spill");
    let scenario = example("toxic-spill.yaml");
    let replayed = |more: &[&str]| {
        let mut args = vec!["decide", scenario.as_str(), "--reasoner", "replay", "--replay"];
        args.push(log.to_str().unwrap());
        args.extend(more);
        semnav(&args)
    };
    let o = replayed(&["--json"]);
    assert_eq!(o.status.code(), Some(3), "{}", text(&o.stderr));
    assert_says(&o.stderr, "the fallback `Safest` decided");
    let v: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    assert_eq!(v["record"]["fallback"], "safest");
    // With the `stop` fallback there is no decision: still exit 3, the record still printed.
    let o = replayed(&["--fallback", "stop", "--json"]);
    assert_eq!(o.status.code(), Some(3), "{}", text(&o.stderr));
    let v: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    assert_eq!(v["record"]["fallback"], "stop");
    assert!(v["candidate"].is_null());

    // A mission the fallback decided: 3 if it held, 1 if it failed.
    let log = invalid_log(dir.path(), "course-1");
    let o = semnav(&[
        "run",
        &example("course-1.yaml"),
        "--reasoner",
        "replay",
        "--replay",
        log.to_str().unwrap(),
    ]);
    assert_eq!(o.status.code(), Some(3), "{}{}", text(&o.stdout), text(&o.stderr));
    assert!(text(&o.stdout).contains("(fallback)"), "{}", text(&o.stdout));
    assert_says(&o.stderr, "decided stage(s) [1]");
}

#[test]
fn a_replay_log_of_another_scenario_is_bad_input() {
    let dir = tempfile::tempdir().unwrap();
    let log = invalid_log(dir.path(), "course-1");
    for command in ["decide", "run"] {
        let o = semnav(&[
            command,
            &example("toxic-spill.yaml"),
            "--reasoner",
            "replay",
            "--replay",
            log.to_str().unwrap(),
        ]);
        assert_eq!(o.status.code(), Some(2), "{command}: {}", text(&o.stderr));
        let err = text(&o.stderr);
        assert!(
            err.contains("no decision of scenario `toxic-spill`") && err.contains("course-1"),
            "{command}: {err}"
        );
    }
}

#[test]
fn escape_sequences_in_a_scenario_reach_the_terminal_escaped() {
    let dir = tempfile::tempdir().unwrap();
    let original = std::fs::read_to_string(example("toxic-spill.yaml")).unwrap();
    let hostile = original
        .replace("name: toxic-spill", "name: \"toxic\\e]0;owned\\a\"")
        .replace(
            "instruction: Go to the goal that is far from the toxic spill.",
            "instruction: \"Go \\e[2J\\e[31mfar\\e[0m from the spill.\"",
        )
        .replace("  - id: rock", "  - id: \"rock\\e[5m\"");
    assert_ne!(hostile, original);
    let file = dir.path().join("hostile.yaml");
    std::fs::write(&file, &hostile).unwrap();
    let file = file.to_str().unwrap();
    for args in [
        vec!["plan", file],
        vec!["decide", file, "--reasoner", "shortest"],
        vec!["run", file, "--reasoner", "shortest"],
    ] {
        let o = semnav(&args);
        assert!(
            matches!(o.status.code(), Some(0 | 1)),
            "{args:?}: {}",
            text(&o.stderr)
        );
        for (what, bytes) in [("stdout", &o.stdout), ("stderr", &o.stderr)] {
            assert!(!bytes.contains(&0x1b), "{args:?} {what}: {}", text(bytes));
        }
        assert!(
            text(&o.stdout).contains("\\u{1b}"),
            "{args:?}: {}",
            text(&o.stdout)
        );
    }
    // Errors quoting the input too.
    let bad = dir.path().join("bad.yaml");
    std::fs::write(&bad, format!("{hostile}\"\\e[31mkey\": 1\n")).unwrap();
    let o = semnav(&["plan", bad.to_str().unwrap()]);
    assert_eq!(o.status.code(), Some(2), "{}", text(&o.stderr));
    assert!(!o.stderr.contains(&0x1b), "{}", text(&o.stderr));
}
