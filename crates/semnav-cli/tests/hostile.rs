//! The `semnav` binary on hostile inputs (grid, depth, size, robot-time and buffer limits, odd files): each is refused with
//! exit status 2 and an error naming the limit or the problem, or ends the mission with a recorded
//! outcome; none panics (101), aborts (134) or crashes (139), and none takes long.
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)]

use std::path::{Path, PathBuf};
use std::process::{Command, Output};
use std::time::{Duration, Instant};

mod common;

use common::semnav_within;

fn semnav(args: &[&str]) -> Output {
    semnav_within(args, Duration::from_secs(60))
}

fn stderr(o: &Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}

fn example(name: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../../examples")
        .join(name)
}

/// Write `text` to `name` in `dir`; its path as a string.
fn write(dir: &Path, name: &str, text: &str) -> String {
    let path = dir.join(name);
    std::fs::write(&path, text).unwrap();
    path.display().to_string()
}

/// `semnav plan`, `run` and `decide` on `file` all exit 2 with `words` in their error.
fn refused_by_all_three(file: &str, words: &str) {
    for args in [
        vec!["plan", file],
        vec!["run", file, "--reasoner", "shortest"],
        vec!["decide", file, "--reasoner", "shortest"],
    ] {
        let o = semnav(&args);
        assert_eq!(o.status.code(), Some(2), "{args:?}: {}", stderr(&o));
        assert!(stderr(&o).contains(words), "{args:?}: {}", stderr(&o));
    }
}

const SMALL: &str = "version: 1
arena: {size_m: [1.0, 1.0], resolution_m: 0.01}
robot: {pose: [0.1, 0.1, 0.0], footprint: {circle: {radius_m: 0.06}}}
obstacles: [{id: rock, circle: {center: [0.5, 0.5], radius_m: 0.05}}]
goals: [{id: A, position: [0.9, 0.9]}]
mission: [{instruction: go to A}]
planner: {buffers_cells: [0, 10], goal_tolerance_m: 0.05}
";

#[test]
fn item_2_a_grid_limit_on_the_rounded_sides() {
    let dir = tempfile::tempdir().unwrap();
    // 1e-9 x 1e7 m at 1 mm: 1 x 1e10 cells once rounded; it asked for 10 GB and aborted.
    let thin = SMALL
        .replace(
            "size_m: [1.0, 1.0], resolution_m: 0.01",
            "size_m: [1.0e-9, 1.0e7], resolution_m: 0.001",
        )
        .replace("pose: [0.1, 0.1, 0.0]", "pose: [0.0, 0.1, 0.0]");
    let file = write(dir.path(), "thin.yaml", &thin);
    refused_by_all_three(&file, "1 x 10000000000 grid");
    refused_by_all_three(&file, "(max_grid_cells)");
    // A Moving AI map whose header asks for more than the limit is refused at its header.
    let map = write(
        dir.path(),
        "big.map",
        "type octile\nheight 100000\nwidth 100000\nmap\n",
    );
    let scen = write(dir.path(), "big.map.scen", "version 1\n");
    let o = semnav(&["movingai", &map, &scen]);
    assert_eq!(o.status.code(), Some(2), "{}", stderr(&o));
    assert!(
        stderr(&o).contains("big.map:3: a 100000 x 100000 grid"),
        "{}",
        stderr(&o)
    );
}

#[test]
fn item_5_deep_nesting_and_huge_polygons_are_refused_quickly() {
    let dir = tempfile::tempdir().unwrap();
    let nested = write(dir.path(), "nested.yaml", &"[".repeat(200_000));
    let started = Instant::now();
    refused_by_all_three(&nested, "nested.yaml:1:");
    let ring = |n: usize| {
        let v: Vec<String> = (0..n)
            .map(|i| {
                let a = i as f64 / n as f64 * std::f64::consts::TAU;
                format!("[{:.6}, {:.6}]", 0.5 + 0.3 * a.cos(), 0.5 + 0.3 * a.sin())
            })
            .collect();
        SMALL.replace(
            "circle: {center: [0.5, 0.5], radius_m: 0.05}",
            &format!("polygon: [{}]", v.join(", ")),
        )
    };
    // A polygon of 100,000 vertices is 300,000 YAML nodes: refused before it is parsed.
    let huge = write(dir.path(), "huge.yaml", &ring(100_000));
    refused_by_all_three(
        &huge,
        "the YAML has more than the limit of 200000 nodes (max_yaml_nodes)",
    );
    let polygon = write(dir.path(), "polygon.yaml", &ring(5_000));
    refused_by_all_three(
        &polygon,
        "obstacles[0].polygon: 5000 vertices exceed the limit of 1000 (max_polygon_vertices)",
    );
    let many: String = (0..1001)
        .map(|i| format!("  - {{id: o{i}, circle: {{center: [0.5, 0.5], radius_m: 0.01}}}}\n"))
        .collect();
    let many = SMALL.replace(
        "obstacles: [{id: rock, circle: {center: [0.5, 0.5], radius_m: 0.05}}]",
        &format!("obstacles:\n{many}"),
    );
    let many = write(dir.path(), "many.yaml", &many);
    refused_by_all_three(
        &many,
        "obstacles: 1001 obstacles exceed the limit of 1000 (max_obstacles)",
    );
    // Twelve refusals; the first two files took 43 s and 54 s before.
    assert!(
        started.elapsed() < Duration::from_secs(30),
        "{:?}",
        started.elapsed()
    );
}

#[test]
fn item_6_a_1000_km_arena_times_out_within_the_stage_time_limit() {
    let dir = tempfile::tempdir().unwrap();
    let big = SMALL
        .replace(
            "size_m: [1.0, 1.0], resolution_m: 0.01",
            "size_m: [1.0e6, 1.0e6], resolution_m: 1000",
        )
        .replace("pose: [0.1, 0.1, 0.0]", "pose: [1500, 1500, 0.0]")
        .replace(
            "circle: {center: [0.5, 0.5], radius_m: 0.05}",
            "circle: {center: [500000, 500000], radius_m: 5000}",
        )
        .replace("position: [0.9, 0.9]", "position: [998500, 998500]");
    let file = write(dir.path(), "big.yaml", &big);
    let o = semnav(&["run", &file, "--reasoner", "shortest", "--json"]);
    assert_eq!(o.status.code(), Some(1), "the mission fails: {}", stderr(&o));
    let v: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    let text = v.to_string();
    assert!(text.contains("\"end\":\"timeout\""), "{text:.2000}");
}

#[test]
fn item_7_large_buffers_are_kept_or_unreachable_and_limited() {
    let dir = tempfile::tempdir().unwrap();
    let toxic = std::fs::read_to_string(example("toxic-spill.yaml")).unwrap();
    let five = toxic.replace("buffers_cells: [0, 10]", "buffers_cells: [0, 10, 20, 30, 40]");
    let file = write(dir.path(), "five.yaml", &five);
    let o = semnav(&["plan", &file, "--json"]);
    assert!(o.status.success(), "{}", stderr(&o));
    let v: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    for goal in ["A", "B"] {
        let planned: Vec<(u64, f64)> = v["candidates"]
            .as_array()
            .unwrap()
            .iter()
            .filter(|c| c["goal_id"] == goal)
            .map(|c| {
                let b = c["buffer_cells"].as_u64().unwrap();
                (b, c["metrics"]["mean_clearance_m"].as_f64().unwrap())
            })
            .collect();
        // Reachability falls with the buffer: the planned buffers are the smallest ones.
        let buffers: Vec<u64> = planned.iter().map(|p| p.0).collect();
        assert_eq!(
            buffers,
            [0, 10, 20, 30, 40][..buffers.len()],
            "goal {goal}: {planned:?}"
        );
        // And a larger buffer never plans with less clearance.
        assert!(
            planned.windows(2).all(|w| w[1].1 >= w[0].1),
            "goal {goal}: {planned:?}"
        );
        assert!(
            !buffers.contains(&30) && !buffers.contains(&40),
            "goal {goal}: {planned:?}"
        );
    }
    let huge = toxic.replace("buffers_cells: [0, 10]", "buffers_cells: [0, 4294967295]");
    let file = write(dir.path(), "huge.yaml", &huge);
    refused_by_all_three(
        &file,
        "buffer 4294967295 exceeds the limit of 1000 cells (max_buffer_cells)",
    );
}

#[test]
fn item_11_bom_devices_fifos_empty_ids_and_tolerance() {
    let dir = tempfile::tempdir().unwrap();
    let bom = write(dir.path(), "bom.yaml", &format!("\u{feff}{SMALL}"));
    let o = semnav(&["plan", &bom]);
    assert!(o.status.success(), "a byte order mark is skipped: {}", stderr(&o));

    refused_by_all_three("/dev/zero", "/dev/zero: not a regular file");
    let fifo = dir.path().join("fifo.yaml");
    assert!(Command::new("mkfifo").arg(&fifo).status().unwrap().success());
    let o = semnav_within(&["plan", fifo.to_str().unwrap()], Duration::from_secs(20));
    assert_eq!(o.status.code(), Some(2), "{}", stderr(&o));
    assert!(stderr(&o).contains("not a regular file"), "{}", stderr(&o));
    let large = write(
        dir.path(),
        "large.yaml",
        &format!("{SMALL}{}", "#\n".repeat(3 << 20)),
    );
    refused_by_all_three(&large, "larger than the max_file_bytes limit of 4194304 bytes");

    let empty = write(dir.path(), "empty.yaml", &SMALL.replace("id: A", "id: ''"));
    refused_by_all_three(&empty, "empty.yaml:5:10: goals[0].id: must not be empty");
    let far = write(
        dir.path(),
        "far.yaml",
        &SMALL.replace("goal_tolerance_m: 0.05", "goal_tolerance_m: 1e308"),
    );
    refused_by_all_three(&far, "far.yaml:7:");
    refused_by_all_three(
        &far,
        "planner.goal_tolerance_m: must be at most the arena's diagonal",
    );
}

#[test]
fn item_11_resuming_a_corrupted_results_file_is_bad_input() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("out");
    let out = out.to_str().unwrap();
    let args = [
        "eval",
        "toxic",
        "--trials",
        "3",
        "--reasoner",
        "shortest",
        "--jobs",
        "1",
        "--out",
        out,
    ];
    let o = semnav(&args);
    assert!(o.status.success(), "{}", stderr(&o));
    let trials = Path::new(out).join("trials.jsonl");
    let text = std::fs::read_to_string(&trials).unwrap();
    let mut lines: Vec<&str> = text.lines().collect();
    assert!(lines.len() >= 3, "{text}");
    lines[1] = "{\"scenario\": 1, garbage";
    std::fs::write(&trials, lines.join("\n") + "\n").unwrap();
    let o = semnav(&[&args[..], &["--resume"]].concat());
    assert_eq!(o.status.code(), Some(2), "{}", stderr(&o));
    assert!(
        stderr(&o).contains("trials.jsonl:2: not a trial record"),
        "{}",
        stderr(&o)
    );
}

#[test]
fn item_11_moving_ai_scenarios_in_the_older_space_separated_layout() {
    let data = Path::new(env!("CARGO_MANIFEST_DIR")).join("../semnav-core/tests/data/movingai");
    let map = data.join("arena.map");
    let scen = data.join("arena-spaces.map.scen");
    let o = semnav(&[
        "movingai",
        map.to_str().unwrap(),
        scen.to_str().unwrap(),
        "--json",
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let v: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    assert_eq!(
        (v["queries"].as_u64(), v["mismatches"].as_u64()),
        (Some(16), Some(0))
    );
}
