//! The `semnav` binary end to end: exit statuses, messages, JSON and PNG output.
#![allow(clippy::unwrap_used, clippy::expect_used)]

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

/// Finding the default model, or skipping as the embedded model's own tests do.
#[path = "../../semnav-local/tests/common/mod.rs"]
mod local_model;

fn semnav(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_semnav"))
        .args(args)
        .output()
        .unwrap()
}

fn repo() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../..")
}

fn example(name: &str) -> String {
    repo().join("examples").join(name).display().to_string()
}

fn stdout(o: &Output) -> String {
    String::from_utf8_lossy(&o.stdout).into_owned()
}

fn stderr(o: &Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}

#[test]
fn plan_prints_a_table_and_writes_a_png() {
    let dir = tempfile::tempdir().unwrap();
    let png = dir.path().join("plan.png");
    let o = semnav(&[
        "plan",
        &example("toxic-spill.yaml"),
        "--png",
        png.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let out = stdout(&o);
    assert!(
        out.contains("stage 1: Go to the goal that is far from the toxic spill."),
        "{out}"
    );
    assert!(out.contains("label 'toxic spill'"), "{out}");
    assert!(out.contains(&format!("wrote {}", png.display())), "{out}");
    let bytes = std::fs::read(&png).unwrap();
    assert_eq!(&bytes[..8], b"\x89PNG\r\n\x1a\n");
}

#[test]
fn plan_json_is_the_whole_candidate_set() {
    let o = semnav(&["plan", &example("two-stage.yaml"), "--json"]);
    assert!(o.status.success(), "{}", stderr(&o));
    let v: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    let candidates = v["candidates"].as_array().unwrap();
    assert_eq!(candidates.len(), 4, "2 goals x 2 buffers");
    for (i, c) in candidates.iter().enumerate() {
        assert_eq!(c["index"], i);
        assert!(c["metrics"]["length_m"].as_f64().unwrap() > 0.0);
        assert!(c["waypoints_m"].as_array().unwrap().len() >= 2);
        assert!(c["descriptor"].as_str().unwrap().starts_with("goal "));
    }
    let text = stdout(&o);
    assert!(
        !text.contains("expect"),
        "scoring information never reaches the candidate output"
    );
}

#[test]
fn every_example_plans() {
    for entry in std::fs::read_dir(repo().join("examples")).unwrap() {
        let path = entry.unwrap().path();
        if path.extension().is_some_and(|e| e == "yaml") {
            let o = semnav(&["plan", path.to_str().unwrap()]);
            assert!(o.status.success(), "{}: {}", path.display(), stderr(&o));
        }
    }
}

#[test]
fn malformed_scenario_exits_2_naming_file_line_and_key() {
    let dir = tempfile::tempdir().unwrap();
    let text = std::fs::read_to_string(example("toxic-spill.yaml")).unwrap();
    let bad = dir.path().join("bad.yaml");
    std::fs::write(&bad, format!("{text}colour: red\n")).unwrap();
    let line = text.lines().count() + 1;
    let o = semnav(&["plan", bad.to_str().unwrap()]);
    assert_eq!(o.status.code(), Some(2));
    let err = stderr(&o);
    assert!(err.contains(&format!("{}:{line}:", bad.display())), "{err}");
    assert!(err.contains("unknown key `colour`"), "{err}");
    let missing = semnav(&["plan", "no/such/file.yaml"]);
    assert_eq!(missing.status.code(), Some(2));
    assert!(stderr(&missing).contains("no/such/file.yaml"));
}

#[test]
fn unreachable_goal_is_reported_while_others_plan() {
    let o = semnav(&["plan", &example("course-3.yaml")]);
    assert!(o.status.success());
    let out = stdout(&o);
    assert!(out.contains("goal G with buffer 10 cells: not planned"), "{out}");
    assert!(out.lines().any(|l| l.trim_start().starts_with("0  G")), "{out}");
}

#[test]
fn movingai_exit_status_follows_the_lengths() {
    let data = repo().join("crates/semnav-core/tests/data/movingai");
    let map = data.join("arena.map");
    let scen = data.join("arena.map.scen");
    let o = semnav(&["movingai", map.to_str().unwrap(), scen.to_str().unwrap()]);
    assert!(o.status.success(), "{}", stdout(&o));
    assert!(
        stdout(&o).contains("160 queries: 0 off the optimal length"),
        "{}",
        stdout(&o)
    );

    // The same file with one optimal length changed must fail, naming the query.
    let dir = tempfile::tempdir().unwrap();
    let text = std::fs::read_to_string(&scen).unwrap();
    let mut lines: Vec<String> = text.lines().map(str::to_string).collect();
    let fields: Vec<&str> = lines[1].split('\t').collect();
    let wrong = format!("{}", fields[8].parse::<f64>().unwrap() + 1.0);
    lines[1] = [&fields[..8], &[wrong.as_str()]].concat().join("\t");
    let bad = dir.path().join("arena.map.scen");
    std::fs::write(&bad, lines.join("\n")).unwrap();
    let o = semnav(&["movingai", map.to_str().unwrap(), bad.to_str().unwrap(), "--json"]);
    assert_eq!(o.status.code(), Some(1));
    let v: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    assert_eq!(v["mismatches"], 1);
    assert_eq!(v["results"][0]["matches"], false);
}

#[test]
fn decide_with_baselines_stage_by_stage() {
    let dir = tempfile::tempdir().unwrap();
    let log = dir.path().join("decisions.jsonl");
    let file = example("two-stage.yaml");
    let o = semnav(&[
        "decide",
        &file,
        "--reasoner",
        "shortest",
        "--json",
        "--log",
        log.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let v: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    assert_eq!(v["record"]["backend"], "shortest");
    assert_eq!(v["record"]["decision"]["buffer_cells"], 0);
    assert_eq!(v["candidate"]["goal_id"], "R", "the resource is the nearer goal");
    assert!(!stdout(&o).contains("expect"));

    // Stage 2 starts at the goal stage 1 chose, which is no longer a candidate.
    let o = semnav(&[
        "decide",
        &file,
        "--reasoner",
        "shortest",
        "--stage",
        "2",
        "--json",
        "--log",
        log.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let v: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    assert_eq!(v["candidate"]["goal_id"], "F");
    let lines = std::fs::read_to_string(&log).unwrap();
    assert_eq!(
        lines.lines().count(),
        3,
        "one record per decided stage: 1, then 1 and 2"
    );

    let o = semnav(&["decide", &file, "--reasoner", "shortest", "--stage", "3"]);
    assert_eq!(o.status.code(), Some(2));
    let o = semnav(&["decide", &file, "--reasoner", "oracle"]);
    assert_eq!(o.status.code(), Some(2));
    assert!(stderr(&o).contains("unknown reasoner `oracle`"));
}

#[test]
fn decide_replays_a_log_through_validation() {
    let dir = tempfile::tempdir().unwrap();
    let log = dir.path().join("recorded.jsonl");
    // A recorded model run: one answer out of range, then a valid one.
    let record = serde_json::json!({
        "scenario": "toxic-spill", "stage": 1, "backend": "openai", "model": "m", "prompt": "",
        "attempts": [
            {"raw_answer": "{\"mode\":\"candidate_selection\",\"selected_candidate\":9,\"buffer\":0}", "error": "out of range", "latency_s": 1.0, "tokens": null},
            {"raw_answer": "```json\n{\"mode\":\"candidate_selection\",\"selected_candidate\":3,\"buffer\":10}\n```", "error": null, "latency_s": 1.0, "tokens": null}
        ],
        "decision": null, "fallback": null, "latency_s": 2.0
    });
    std::fs::write(&log, format!("{record}\n")).unwrap();
    let o = semnav(&[
        "decide",
        &example("toxic-spill.yaml"),
        "--reasoner",
        "replay",
        "--replay",
        log.to_str().unwrap(),
        "--json",
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let v: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    assert_eq!(v["record"]["decision"]["candidate"], 3);
    assert_eq!(v["record"]["decision"]["buffer_cells"], 10);
    assert_eq!(v["record"]["attempts"].as_array().unwrap().len(), 2);
    assert!(v["record"]["attempts"][0]["error"]
        .as_str()
        .unwrap()
        .contains("out of range"));
    assert!(v["record"]["prompt"]
        .as_str()
        .unwrap()
        .contains("Go to the goal that is far from the toxic spill"));
}

#[test]
fn run_scores_a_mission_on_the_simulator() {
    let o = semnav(&["run", &example("course-1.yaml"), "--reasoner", "shortest"]);
    assert!(o.status.success(), "{}", stdout(&o));
    assert!(stdout(&o).contains("; reached G; walked 88 cm"), "{}", stdout(&o));
    // The classical baseline ignores the semantics: it takes the nearer, crowded goal and fails.
    let o = semnav(&[
        "run",
        &example("crowded-goal.yaml"),
        "--reasoner",
        "shortest",
        "--json",
    ]);
    assert_eq!(o.status.code(), Some(1));
    let v: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    assert_eq!(v["summary"]["success"], false);
    assert_eq!(v["summary"]["stages"][0]["expected_goal"], "B");
    assert_eq!(v["summary"]["stages"][0]["reached_goal"], "A");
    assert!(
        v["run"]["stages"][0]["execution"]["track"]
            .as_array()
            .unwrap()
            .len()
            > 10
    );
}

/// A model's decision log for crowded-goal: one answer out of range, then the uncrowded goal B.
fn crowded_goal_log(dir: &Path) -> PathBuf {
    let log = dir.join("decisions.jsonl");
    let record = serde_json::json!({
        "scenario": "crowded-goal", "stage": 1, "backend": "openai", "model": "m", "prompt": "",
        "attempts": [
            {"raw_answer": "{\"mode\":\"candidate_selection\",\"selected_candidate\":7,\"buffer\":0}", "error": "out of range", "latency_s": 2.0, "tokens": null},
            {"raw_answer": "{\"mode\":\"candidate_selection\",\"selected_candidate\":2,\"buffer\":10}", "error": null, "latency_s": 3.0, "tokens": null}
        ],
        "decision": null, "fallback": null, "latency_s": 5.0
    });
    std::fs::write(&log, format!("{record}\n")).unwrap();
    log
}

#[test]
fn run_replays_a_model_log_and_its_own_run_log_with_the_same_outcome() {
    let dir = tempfile::tempdir().unwrap();
    let decisions = crowded_goal_log(dir.path());
    let run_log = dir.path().join("run.jsonl");
    let png = dir.path().join("run.png");
    let o = semnav(&[
        "run",
        &example("crowded-goal.yaml"),
        "--reasoner",
        "replay",
        "--replay",
        decisions.to_str().unwrap(),
        "--log",
        run_log.to_str().unwrap(),
        "--png",
        png.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}{}", stdout(&o), stderr(&o));
    let first = stdout(&o);
    assert!(
        first.contains("stage 1: chose candidate 2 at buffer 10"),
        "{first}"
    );
    assert!(first.contains("reached B"), "{first}");
    assert!(first.contains("expected B: held"), "{first}");
    assert_eq!(&std::fs::read(&png).unwrap()[1..4], b"PNG");

    // The run log: one JSON object per line, in order, ending with the summary.
    let text = std::fs::read_to_string(&run_log).unwrap();
    let events: Vec<serde_json::Value> = text.lines().map(|l| serde_json::from_str(l).unwrap()).collect();
    let kinds: Vec<&str> = events.iter().map(|e| e["event"].as_str().unwrap()).collect();
    assert_eq!(
        &kinds[..4],
        ["run_start", "stage_start", "candidates", "decision"]
    );
    assert!(kinds.iter().filter(|k| **k == "pose").count() > 10, "{kinds:?}");
    assert_eq!(kinds[kinds.len() - 2..], ["stage_end", "summary"]);
    let summary = events.last().unwrap();
    assert_eq!(summary["success"], true);
    assert_eq!(summary["stages"][0]["calls"], 2);

    // Replaying the run log gives the same run.
    let o = semnav(&[
        "run",
        &example("crowded-goal.yaml"),
        "--reasoner",
        "replay",
        "--replay",
        run_log.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let strip_times = |s: &str| -> String {
        s.lines()
            .filter(|l| !l.starts_with("log:") && !l.starts_with("picture:"))
            .map(|l| l.split(" in ").next().unwrap().to_string())
            .collect::<Vec<_>>()
            .join("\n")
    };
    assert_eq!(strip_times(&stdout(&o)), strip_times(&first));
}

#[test]
fn run_in_raw_and_astar_modes() {
    let o = semnav(&[
        "run",
        &example("course-2.yaml"),
        "--mode",
        "raw",
        "--reasoner",
        "shortest",
        "--json",
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let v: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    assert_eq!(v["run"]["mode"], "raw");
    assert_eq!(v["run"]["stages"][0]["raw"]["source"], "shortest");
    assert_eq!(v["summary"]["success"], true);

    // Astar mode asks nobody: a replay log that would fail is never read past its first line.
    let dir = tempfile::tempdir().unwrap();
    let decisions = crowded_goal_log(dir.path());
    let o = semnav(&[
        "run",
        &example("crowded-goal.yaml"),
        "--mode",
        "astar",
        "--reasoner",
        "replay",
        "--replay",
        decisions.to_str().unwrap(),
    ]);
    assert_eq!(
        o.status.code(),
        Some(1),
        "the planner alone takes the crowded goal"
    );
    assert!(
        stderr(&o).contains("astar mode asks no reasoner"),
        "{}",
        stderr(&o)
    );
    assert!(
        stdout(&o).contains("planner's shortest path at buffer 0; reached A"),
        "{}",
        stdout(&o)
    );

    // A raw-mode model whose every plan collides ends the stage typed, having executed nothing.
    let through = dir.path().join("through.jsonl");
    let line = r#"{"scenario":"course-1","attempts":[{"raw_answer":"{\"mode\":\"waypoint_plan\",\"waypoints\":[[0.9,0.5]]}","error":null,"latency_s":1.0,"tokens":null}]}"#;
    std::fs::write(&through, [line, line, line].join("\n")).unwrap();
    let o = semnav(&[
        "run",
        &example("course-1.yaml"),
        "--mode",
        "raw",
        "--reasoner",
        "replay",
        "--replay",
        through.to_str().unwrap(),
        "--json",
    ]);
    assert_eq!(o.status.code(), Some(1));
    let v: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    let stage = &v["run"]["stages"][0];
    assert_eq!(stage["end"]["end"], "no_plan");
    assert_eq!(stage["end"]["tries"], 3);
    assert!(stage["end"]["problem"]
        .as_str()
        .unwrap()
        .contains("touch obstacle block"));
    assert!(stage["execution"].is_null(), "nothing was executed");
}

#[test]
fn an_eval_killed_midway_and_resumed_prints_the_same_tables() {
    let dir = tempfile::tempdir().unwrap();
    let args = |out: &Path| -> Vec<String> {
        [
            "eval",
            "toxic",
            "crowded",
            "--trials",
            "150",
            "--reasoner",
            "shortest",
            "--reasoner",
            "safest",
            "--jobs",
            "1",
            "--seed",
            "4",
            "--out",
        ]
        .iter()
        .map(|s| s.to_string())
        .chain([out.to_str().unwrap().to_string()])
        .collect()
    };
    let whole = dir.path().join("whole");
    let o = Command::new(env!("CARGO_BIN_EXE_semnav"))
        .args(args(&whole))
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", stderr(&o));
    let expected = std::fs::read_to_string(whole.join("results.md")).unwrap();
    assert!(expected.contains("| toxic-label | safest | 75 |"), "{expected}");

    let cut = dir.path().join("cut");
    let mut child = Command::new(env!("CARGO_BIN_EXE_semnav"))
        .args(args(&cut))
        .stdout(std::process::Stdio::null())
        .stderr(std::process::Stdio::null())
        .spawn()
        .unwrap();
    let trials = cut.join("trials.jsonl");
    let started = std::time::Instant::now();
    loop {
        let lines = std::fs::read_to_string(&trials).map_or(0, |t| t.lines().count());
        if lines >= 100 {
            break;
        }
        assert!(started.elapsed().as_secs() < 120, "the eval did not get going");
        std::thread::sleep(std::time::Duration::from_millis(5));
    }
    child.kill().unwrap();
    child.wait().unwrap();
    let written = std::fs::read_to_string(&trials).unwrap().lines().count();
    assert!(written < 600, "killed midway: {written} of 600 trials written");
    assert!(!cut.join("results.md").exists());

    let o = semnav(&args(&cut).iter().map(String::as_str).collect::<Vec<_>>());
    assert_eq!(
        o.status.code(),
        Some(2),
        "without --resume the results are not overwritten"
    );
    let mut resume = args(&cut);
    resume.push("--resume".into());
    let o = Command::new(env!("CARGO_BIN_EXE_semnav"))
        .args(&resume)
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", stderr(&o));
    assert_eq!(std::fs::read_to_string(&trials).unwrap().lines().count(), 600);
    assert_eq!(std::fs::read_to_string(cut.join("results.md")).unwrap(), expected);

    // The report rebuilds from the lines alone.
    std::fs::remove_file(cut.join("results.md")).unwrap();
    let o = semnav(&["eval", "--report", cut.to_str().unwrap(), "--json"]);
    assert!(o.status.success(), "{}", stderr(&o));
    assert_eq!(std::fs::read_to_string(cut.join("results.md")).unwrap(), expected);
    let v: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    let suites = v["suites"].as_array().unwrap();
    assert_eq!(suites.len(), 4, "two suites, two reasoners");
    for s in suites {
        assert_eq!(s["trials"], 150);
        assert!(s["ci95"][0].as_f64().unwrap() <= s["success_rate"].as_f64().unwrap());
    }
    assert_eq!(&std::fs::read(cut.join("success.png")).unwrap()[1..4], b"PNG");
}

#[test]
fn eval_runs_a_directory_of_scenarios_and_the_papers_protocol() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("examples");
    let o = semnav(&[
        "eval",
        repo().join("examples").to_str().unwrap(),
        "--trials",
        "2",
        "--reasoner",
        "shortest",
        "--reasoner",
        "safest",
        "--out",
        out.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let md = stdout(&o);
    // Every example, twice, with each reasoner: the classical baseline fails the two semantic traps.
    assert!(md.contains("| examples | shortest | 16 | 75 % (12/16) |"), "{md}");
    assert!(md.contains("| crowded-goal | shortest | 2 | 0 % (0/2) |"), "{md}");
    assert!(md.contains("| crowded-goal | safest | 2 | 100 % (2/2) |"), "{md}");

    let out = dir.path().join("paper");
    let o = semnav(&[
        "eval",
        "paper",
        "--reasoner",
        "shortest",
        "--out",
        out.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let md = stdout(&o);
    assert!(md.contains("## Ours next to the paper's"), "{md}");
    assert!(md.contains("| course-1 | astar | 5 |"), "{md}");
    assert!(md.contains("| course-3 | shortest | 5 |"), "{md}");
    assert!(md.contains("| toxic | shortest | 10 |"), "{md}");
    assert!(md.contains("| sequential | shortest | 10 |"), "{md}");

    // A scenario without expect cannot be scored: rejected before anything runs.
    let bare = dir.path().join("bare");
    std::fs::create_dir(&bare).unwrap();
    let text = std::fs::read_to_string(repo().join("examples/course-1.yaml")).unwrap();
    let text = text.replace("    expect: {goal: G}\n", "");
    assert!(!text.contains("expect"), "{text}");
    std::fs::write(bare.join("c.yaml"), text).unwrap();
    let o = semnav(&[
        "eval",
        bare.to_str().unwrap(),
        "--reasoner",
        "shortest",
        "--out",
        dir.path().join("x").to_str().unwrap(),
    ]);
    assert_eq!(o.status.code(), Some(2));
    assert!(stderr(&o).contains("stage 1 has no expect"), "{}", stderr(&o));
}

/// The README's main job with nothing configured: the embedded default model decides every stage of the
/// two-stage mission, and each decision line names its latency and the model. Skips (naming the fetch
/// command) without the model file, unless `SEMNAV_REQUIRE_MODEL=1`.
#[test]
fn the_main_job_runs_the_two_stage_mission_on_the_default_local_model() {
    if local_model::model_file().is_none() {
        return;
    }
    let dir = tempfile::tempdir().unwrap();
    let png = dir.path().join("run.png");
    let o = semnav(&["run", &example("two-stage.yaml"), "--png", png.to_str().unwrap()]);
    let out = stdout(&o);
    assert!(o.status.success(), "{out}{}", stderr(&o));
    assert!(out.contains("two-stage in hybrid mode with local"), "{out}");
    for stage in ["stage 1: chose", "stage 2: chose"] {
        let line = out.lines().find(|l| l.starts_with(stage)).unwrap();
        assert!(line.contains(" s by qwen2.5-coder-1.5b-instruct;"), "{line}");
    }
    assert!(
        out.contains("expected F: held") && out.contains("mission: success"),
        "{out}"
    );
    assert!(png.exists());
}

/// `semnav model list` names the known models and the CPU features the embedded llama.cpp was built
/// with (this CPU's: the build is native), AMX included or not.
#[test]
fn model_list_names_the_models_and_the_build_features() {
    let o = semnav(&["model", "list"]);
    let out = stdout(&o);
    assert!(o.status.success(), "{out}{}", stderr(&o));
    assert!(out.contains("qwen2.5-coder-1.5b-instruct"), "{out}");
    let line = out
        .lines()
        .find(|l| l.starts_with("embedded llama.cpp built for: "))
        .unwrap_or_else(|| panic!("{out}"));
    assert!(
        line.contains("; AMX: yes") || line.ends_with("; AMX: no"),
        "{line}"
    );
    let cpu_has_avx2 =
        std::fs::read_to_string("/proc/cpuinfo").is_ok_and(|c| c.split_whitespace().any(|f| f == "avx2"));
    if cpu_has_avx2 {
        assert!(line.split_whitespace().any(|f| f == "AVX2"), "{line}");
    }
}

/// Output to a pipe whose reader has gone (`semnav plan ... | head`) ends the process by SIGPIPE, as
/// it does other Unix tools, not with a panic (exit 101).
#[test]
#[cfg(unix)]
fn a_closed_pipe_ends_the_output_quietly() {
    use std::os::unix::process::ExitStatusExt as _;
    use std::process::{Command, Stdio};
    let mut child = Command::new(env!("CARGO_BIN_EXE_semnav"))
        .args(["plan", &example("warehouse.yaml")])
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    drop(child.stdout.take());
    let out = child.wait_with_output().unwrap();
    let stderr = String::from_utf8_lossy(&out.stderr);
    // SIGPIPE is 13 on Linux and the BSDs.
    assert_eq!(out.status.signal(), Some(13), "{:?}: {stderr}", out.status);
    assert!(!stderr.contains("panicked"), "{stderr}");
}
