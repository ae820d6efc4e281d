//! Recording and watching end to end: `semnav replay` of a `semnav run --record` prints the run's stages
//! and decisions as the run did and draws the same picture; a truncated or malformed recording is bad
//! input (exit 2) with a message, never a panic; `semnav eval --record` writes a recording per trial; and
//! a plain WebSocket client (Python `websockets`, subprotocol `foxglove.websocket.v1`) connected to
//! `--live` on 127.0.0.1 subscribes to /plan and /pose and receives them during a simulated run.
//!
//! The live test needs `SEMNAV_RECORD_PEERS_PYTHON` (`scripts/record-peers` prints it); without it it
//! skips, and fails with `SEMNAV_REQUIRE_RECORD_PEERS=1`.
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)]

use std::io::{BufRead, BufReader};
use std::path::{Path, PathBuf};
use std::process::{Command, Output, Stdio};

use semnav_core::geometry::Point2;
use semnav_ros::channels::from_cdr;
use semnav_ros::{convert, msg};
use serde_json::Value;

mod common;
use common::{example, text};
#[path = "../../semnav-ros/tests/record_peers/mod.rs"]
mod record_peers;

/// `semnav args`, failing on a panic or a crash, killed after 2 minutes.
fn semnav(args: &[&str]) -> Output {
    common::semnav_within(args, std::time::Duration::from_secs(120))
}

/// `two-stage.yaml` run by the shortest-path baseline and recorded to `file`, with `more` flags.
fn recorded(file: &Path, more: &[&str]) -> Output {
    let (file, scenario) = (file.display().to_string(), example("two-stage.yaml"));
    let mut args = vec!["run", &scenario, "--reasoner", "shortest", "--record", &file];
    args.extend_from_slice(more);
    let o = semnav(&args);
    assert!(o.status.success(), "{}", text(&o.stderr));
    o
}

/// The paths the run log says were executed.
fn executed(log: &Path) -> Vec<Vec<Point2>> {
    std::fs::read_to_string(log)
        .unwrap()
        .lines()
        .map(|l| serde_json::from_str::<Value>(l).unwrap())
        .filter(|e| e["event"] == "execute")
        .map(|e| serde_json::from_value(e["path_m"].clone()).unwrap())
        .collect()
}

#[test]
fn replay_prints_and_draws_the_recorded_run_as_the_run_did() {
    let dir = tempfile::tempdir().unwrap();
    let p = |name: &str| dir.path().join(name).display().to_string();
    let run = recorded(&dir.path().join("run.mcap"), &["--png", &p("run.png")]);
    let replay = semnav(&["replay", &p("run.mcap"), "--png", &p("replay.png")]);
    assert!(replay.status.success(), "{}", text(&replay.stderr));
    let (ran, replayed) = (text(&run.stdout), text(&replay.stdout));
    // The same stage lines (each with its decision) and verdict.
    let body = |out: &str| -> Vec<String> {
        out.lines()
            .filter(|l| l.starts_with("stage ") || l.starts_with("mission:"))
            .map(str::to_string)
            .collect()
    };
    assert_eq!(body(&replayed), body(&ran));
    assert_eq!(body(&ran).len(), 3, "{ran}");
    assert!(body(&ran)[0].contains("chose candidate"), "{ran}");
    assert!(
        replayed.contains("/plan (2)") && replayed.contains("/map (1)"),
        "{replayed}"
    );
    // The same picture, pixel for pixel.
    assert_eq!(
        std::fs::read(p("replay.png")).unwrap(),
        std::fs::read(p("run.png")).unwrap()
    );

    let json = semnav(&["replay", &p("run.mcap"), "--json"]);
    let v: Value = serde_json::from_slice(&json.stdout).unwrap();
    assert_eq!(v["summary"]["success"], true);
    assert_eq!(v["run"]["stages"].as_array().unwrap().len(), 2);
}

#[test]
fn a_truncated_or_malformed_recording_is_bad_input_not_a_panic() {
    let dir = tempfile::tempdir().unwrap();
    let file = dir.path().join("run.mcap");
    recorded(&file, &[]);
    let bytes = std::fs::read(&file).unwrap();
    // The first record's length (after the 8-byte magic and its opcode) made to run past the end.
    let mut damaged = bytes.clone();
    damaged[9..17].copy_from_slice(&u64::MAX.to_le_bytes());
    let cases: [(&str, Vec<u8>); 4] = [
        ("truncated", bytes[..bytes.len() * 2 / 3].to_vec()),
        ("malformed", b"\x89MCAP0\r\nnot really".to_vec()),
        ("damaged", damaged),
        ("empty", Vec::new()),
    ];
    for (what, content) in cases {
        let path = dir.path().join(format!("{what}.mcap"));
        std::fs::write(&path, content).unwrap();
        let o = semnav(&["replay", &path.display().to_string()]);
        let err = text(&o.stderr);
        assert_eq!(o.status.code(), Some(2), "{what}: {err}");
        assert!(
            err.starts_with("error: ") && err.contains(&format!("{what}.mcap")),
            "{what}: {err}"
        );
        assert!(!err.contains("panicked"), "{what}: {err}");
    }
    let missing = semnav(&["replay", &dir.path().join("none.mcap").display().to_string()]);
    assert_eq!(missing.status.code(), Some(2));
}

#[test]
fn eval_records_every_trial_to_a_file_of_its_own() {
    let dir = tempfile::tempdir().unwrap();
    let recs = dir.path().join("recs");
    let o = semnav(&[
        "eval",
        "sequential",
        "--trials",
        "2",
        "--reasoner",
        "shortest",
        "--out",
        &dir.path().join("out").display().to_string(),
        "--record",
        &recs.display().to_string(),
    ]);
    assert!(o.status.success(), "{}", text(&o.stderr));
    let mut files: Vec<PathBuf> = std::fs::read_dir(&recs)
        .unwrap()
        .map(|e| e.unwrap().path())
        .collect();
    files.sort();
    assert_eq!(files.len(), 2, "{files:?}");
    for f in &files {
        assert!(f.display().to_string().ends_with("-shortest-000.mcap"), "{f:?}");
        let r = semnav(&["replay", &f.display().to_string()]);
        assert!(r.status.success(), "{}", text(&r.stderr));
        assert!(text(&r.stdout).contains("mission: "), "{}", text(&r.stdout));
    }
}

#[test]
fn a_websocket_client_receives_the_plan_and_the_pose_live_during_a_simulated_run() {
    let Some(python) = record_peers::python() else {
        return;
    };
    let dir = tempfile::tempdir().unwrap();
    let log = dir.path().join("run.jsonl");
    // Port 0: any free one; the run waits for the viewer, then walks at 10 x robot time.
    let mut run = Command::new(env!("CARGO_BIN_EXE_semnav"))
        .args([
            "run",
            &example("two-stage.yaml"),
            "--reasoner",
            "shortest",
            "--log",
            &log.display().to_string(),
            "--live",
            "127.0.0.1:0",
            "--live-pace",
            "10",
            "--live-wait-s",
            "30",
        ])
        .stdout(Stdio::null())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    let mut stderr = BufReader::new(run.stderr.take().unwrap());
    let mut line = String::new();
    stderr.read_line(&mut line).unwrap();
    let url = line
        .split_whitespace()
        .find(|w| w.starts_with("ws://127.0.0.1:"))
        .unwrap_or_else(|| panic!("no address in {line:?}"))
        .to_string();
    let client = Command::new(python)
        .arg(record_peers::script("live_peer.py"))
        .args([&url, "/plan", "/pose"])
        .output()
        .unwrap();
    let status = run.wait().unwrap();
    let mut rest = String::new();
    std::io::Read::read_to_string(&mut stderr, &mut rest).unwrap();
    assert!(
        client.status.success(),
        "client: {}\nsemnav: {line}{rest}",
        text(&client.stderr)
    );
    assert!(status.success(), "semnav: {line}{rest}");

    let out: Value = serde_json::from_slice(&client.stdout).unwrap();
    assert_eq!(out["subprotocol"], "foxglove.websocket.v1");
    let schemas = &out["schemas"];
    assert_eq!(schemas["/plan"], "nav_msgs/msg/Path");
    assert_eq!(schemas["/pose"], "geometry_msgs/msg/PoseStamped");
    let received = |topic: &str| -> Vec<(u64, Vec<u8>)> {
        out["messages"][topic]
            .as_array()
            .unwrap()
            .iter()
            .map(|m| (m[0].as_u64().unwrap(), hex(m[1].as_str().unwrap())))
            .collect()
    };
    // Each plan as the mission executed it.
    let plans: Vec<Vec<Point2>> = received("/plan")
        .iter()
        .map(|(_, data)| convert::path_points_m(&from_cdr::<msg::Path>(data, "nav_msgs/Path").unwrap()))
        .collect();
    assert_eq!(plans, executed(&log));
    // Poses along the way, in robot time, one after another.
    let poses = received("/pose");
    assert!(poses.len() > 20, "{} poses", poses.len());
    assert!(poses.windows(2).all(|w| w[0].0 < w[1].0));
    let last = from_cdr::<msg::PoseStamped>(&poses[poses.len() - 1].1, "geometry_msgs/PoseStamped").unwrap();
    let goal_f = semnav_core::scenario::load(Path::new(&example("two-stage.yaml")), &Default::default())
        .unwrap()
        .scene
        .goal("F")
        .unwrap()
        .position;
    assert!(convert::pose2(&last.pose).position.distance(goal_f) < 0.05);
    // They came while the run went on, not in a burst at its end.
    assert!(out["spread_s"].as_f64().unwrap() > 0.5, "{}", out["spread_s"]);
}

fn hex(s: &str) -> Vec<u8> {
    (0..s.len())
        .step_by(2)
        .map(|k| u8::from_str_radix(&s[k..k + 2], 16).unwrap())
        .collect()
}
