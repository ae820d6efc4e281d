//! `semnav decide` through a real OpenAI-compatible server that this test starts and stops:
//! llama-cpp-python's server (llama.cpp) serving a small local GGUF model, structured output included.
//!
//! Needs `SEMNAV_MODEL_SERVER_PYTHON` (the python that `scripts/model-server` prints) and
//! `SEMNAV_TEST_MODEL` (the GGUF that `scripts/fetch-model qwen2.5-coder-0.5b` prints). Without them the
//! test says so and passes, unless `SEMNAV_REQUIRE_MODEL_SERVER=1` (set by `.ci/run`), which makes their
//! absence a failure.
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)]

use std::path::{Path, PathBuf};
use std::process::{Child, Command, Stdio};
use std::time::{Duration, Instant};

struct Server(Child);

impl Drop for Server {
    fn drop(&mut self) {
        let _ = self.0.kill();
        let _ = self.0.wait();
    }
}

fn free_port() -> u16 {
    std::net::TcpListener::bind("127.0.0.1:0")
        .unwrap()
        .local_addr()
        .unwrap()
        .port()
}

fn ready(port: u16) -> bool {
    use std::io::{Read, Write};
    let Ok(mut s) = std::net::TcpStream::connect(("127.0.0.1", port)) else {
        return false;
    };
    let _ = s.set_read_timeout(Some(Duration::from_secs(2)));
    let request = format!("GET /v1/models HTTP/1.1\r\nHost: 127.0.0.1:{port}\r\nConnection: close\r\n\r\n");
    if s.write_all(request.as_bytes()).is_err() {
        return false;
    }
    let mut answer = String::new();
    let _ = s.read_to_string(&mut answer);
    answer.starts_with("HTTP/1.1 200")
}

fn requirements() -> Option<(PathBuf, PathBuf)> {
    let python = std::env::var_os("SEMNAV_MODEL_SERVER_PYTHON")
        .map(PathBuf::from)
        .filter(|p| p.exists());
    let model = std::env::var_os("SEMNAV_TEST_MODEL")
        .map(PathBuf::from)
        .filter(|p| p.exists());
    match (python, model) {
        (Some(p), Some(m)) => Some((p, m)),
        _ => {
            let message =
                "model server test skipped: set SEMNAV_MODEL_SERVER_PYTHON=$(scripts/model-server) and \
                           SEMNAV_TEST_MODEL=$(scripts/fetch-model qwen2.5-coder-0.5b)";
            assert!(
                std::env::var("SEMNAV_REQUIRE_MODEL_SERVER").as_deref() != Ok("1"),
                "{message}"
            );
            eprintln!("{message}");
            None
        }
    }
}

#[test]
fn decide_through_a_real_server_on_every_example() {
    let Some((python, model)) = requirements() else {
        return;
    };
    let port = free_port();
    let child = Command::new(&python)
        .args([
            "-m",
            "llama_cpp.server",
            "--host",
            "127.0.0.1",
            "--port",
            &port.to_string(),
        ])
        .args([
            "--model",
            model.to_str().unwrap(),
            "--model_alias",
            "qwen-test",
            "--n_ctx",
            "4096",
            "--n_threads",
            "2",
        ])
        .env("OMP_WAIT_POLICY", "PASSIVE")
        .stdout(Stdio::null())
        .stderr(Stdio::null())
        .spawn()
        .unwrap();
    let _server = Server(child);
    let started = Instant::now();
    while !ready(port) {
        assert!(
            started.elapsed() < Duration::from_secs(180),
            "the server did not come up in 180 s"
        );
        std::thread::sleep(Duration::from_millis(250));
    }
    let examples = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../examples");
    let base_url = format!("http://127.0.0.1:{port}/v1");
    let examples_dir = std::fs::read_dir(&examples).unwrap();
    let mut names: Vec<String> = examples_dir
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|x| x == "yaml"))
        .map(|p| p.file_stem().unwrap().to_string_lossy().into_owned())
        .collect();
    names.sort();
    assert!(names.len() >= 7, "{names:?}");
    for name in &names {
        let file = examples.join(format!("{name}.yaml"));
        let output = Command::new(env!("CARGO_BIN_EXE_semnav"))
            .args([
                "decide",
                file.to_str().unwrap(),
                "--reasoner",
                "openai",
                "--base-url",
                &base_url,
            ])
            .args([
                "--model",
                "qwen-test",
                "--fallback",
                "stop",
                "--tries",
                "2",
                "--json",
            ])
            .env("OPENAI_API_KEY", "")
            .output()
            .unwrap();
        let stderr = String::from_utf8_lossy(&output.stderr);
        assert!(output.status.success(), "{name}: {stderr}");
        let v: serde_json::Value = serde_json::from_slice(&output.stdout).unwrap();
        let record = &v["record"];
        assert!(record["fallback"].is_null(), "{name}: no valid answer: {record}");
        assert!(record["decision"]["candidate"].is_u64(), "{name}: {record}");
        assert_eq!(record["backend"], "openai");
        assert!(
            record["model"].as_str().is_some_and(|m| !m.is_empty()),
            "{name}: {record}"
        );
        let attempts = record["attempts"].as_array().unwrap();
        eprintln!(
            "{name}: candidate {} buffer {} after {} call(s), {:.1} s",
            record["decision"]["candidate"],
            record["decision"]["buffer_cells"],
            attempts.len(),
            record["latency_s"].as_f64().unwrap()
        );
    }

    // The raw waypoint mode with the real model: every answer goes through the checker; whatever the
    // model proposes, the stage ends typed and nothing unchecked is executed.
    let file = examples.join("course-1.yaml");
    let output = Command::new(env!("CARGO_BIN_EXE_semnav"))
        .args([
            "run",
            file.to_str().unwrap(),
            "--mode",
            "raw",
            "--reasoner",
            "openai",
        ])
        .args([
            "--base-url",
            &base_url,
            "--model",
            "qwen-test",
            "--tries",
            "2",
            "--json",
        ])
        .env("OPENAI_API_KEY", "")
        .output()
        .unwrap();
    let stderr = String::from_utf8_lossy(&output.stderr);
    assert!(matches!(output.status.code(), Some(0 | 1)), "raw run: {stderr}");
    let v: serde_json::Value = serde_json::from_slice(&output.stdout).unwrap();
    let stage = &v["run"]["stages"][0];
    let calls = stage["raw"]["attempts"].as_array().unwrap();
    assert!(!calls.is_empty() && calls.len() <= 2, "{stage}");
    assert!(
        calls.iter().all(|c| c["raw_answer"].is_string()),
        "the server answered: {stage}"
    );
    match stage["end"]["end"].as_str().unwrap() {
        "no_plan" => assert!(stage["execution"].is_null(), "{stage}"),
        "reached" | "collided" | "timeout" => assert!(stage["raw"]["waypoints_m"].is_array(), "{stage}"),
        other => panic!("raw run ended {other}: {stage}"),
    }
    eprintln!(
        "raw course-1: {} after {} call(s)",
        stage["end"]["end"],
        calls.len()
    );
}
