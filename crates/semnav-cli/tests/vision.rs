//! `semnav render-frame`, `semnav perceive` and `semnav run` on the result, end to end.
#![allow(clippy::unwrap_used, clippy::expect_used)]

use std::path::PathBuf;
use std::process::{Command, Output};

mod common;

use common::{assert_says, example, text};

fn semnav(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_semnav"))
        .args(args)
        .output()
        .unwrap()
}

#[test]
fn render_perceive_then_run() {
    let dir = tempfile::tempdir().unwrap();
    let frame: PathBuf = dir.path().join("frame.png");
    let scene: PathBuf = dir.path().join("scene.yaml");
    let (frame_s, scene_s) = (frame.to_str().unwrap(), scene.to_str().unwrap());

    let o = semnav(&[
        "render-frame",
        &example("low-battery.yaml"),
        "-o",
        frame_s,
        "--light",
        "hard",
        "--seed",
        "3",
    ]);
    assert!(o.status.success(), "{}", text(&o.stderr));
    assert_says(&o.stdout, &format!("wrote {frame_s}"));
    assert_eq!(&std::fs::read(&frame).unwrap()[..8], b"\x89PNG\r\n\x1a\n");

    let o = semnav(&[
        "perceive",
        frame_s,
        "-o",
        scene_s,
        "--scenario",
        &example("low-battery.yaml"),
    ]);
    assert!(o.status.success(), "{}", text(&o.stderr));
    let out = text(&o.stdout);
    assert!(out.contains("5 tags"), "{out}");
    assert!(out.contains("obstacle crate: rect"), "{out}");
    assert!(out.contains("goal B at (0.840, 0.750)"), "{out}");
    assert!(out.contains(&format!("wrote {scene_s}")), "{out}");

    // The perceived scenario runs as the original does (the shortest baseline reaches the same goal;
    // whichever the mission expects, with the same exit status).
    let reached = |o: &Output| {
        let out = text(&o.stdout);
        let line = out
            .lines()
            .find(|l| l.starts_with("stage 1:"))
            .unwrap_or_default()
            .to_string();
        line.split("; ")
            .find(|p| p.starts_with("reached"))
            .map(str::to_string)
    };
    let original = semnav(&["run", &example("low-battery.yaml"), "--reasoner", "shortest"]);
    let perceived = semnav(&["run", scene_s, "--reasoner", "shortest"]);
    assert!(reached(&original).is_some(), "{}", text(&original.stdout));
    assert_eq!(
        reached(&perceived),
        reached(&original),
        "{}",
        text(&perceived.stdout)
    );
    assert_eq!(
        perceived.status.code(),
        original.status.code(),
        "{}",
        text(&perceived.stderr)
    );

    // Alone, the scene gets generated ids and a nearest-goal mission, and runs to success.
    let alone = dir.path().join("alone.yaml");
    let o = semnav(&["perceive", frame_s, "-o", alone.to_str().unwrap(), "--json"]);
    assert!(o.status.success(), "{}", text(&o.stderr));
    let v: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    assert_eq!(v["obstacles"].as_array().unwrap().len(), 3);
    assert_eq!(v["goals"].as_array().unwrap().len(), 2);
    assert!(v["reprojection_rms_px"].as_f64().unwrap() < 1.0);
    let o = semnav(&["run", alone.to_str().unwrap(), "--reasoner", "shortest"]);
    assert!(o.status.success(), "{}", text(&o.stderr));
    assert_says(&o.stdout, "mission: success");
}

#[test]
fn perceive_names_a_missing_file() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("s.yaml");
    let o = semnav(&["perceive", "no-such-frame.png", "-o", out.to_str().unwrap()]);
    assert_eq!(o.status.code(), Some(2), "{}", text(&o.stderr));
    assert_says(&o.stderr, "no-such-frame.png");
}

#[test]
fn perceive_reads_a_vision_config() {
    let dir = tempfile::tempdir().unwrap();
    let frame = dir.path().join("frame.png");
    let o = semnav(&[
        "render-frame",
        &example("course-1.yaml"),
        "-o",
        frame.to_str().unwrap(),
        "--light",
        "clean",
    ]);
    assert!(o.status.success(), "{}", text(&o.stderr));
    // A partial set-up: everything else keeps its default.
    let config = dir.path().join("vision.yaml");
    std::fs::write(&config, "segment: {dark_ratio: 0.5}\nrobot: {id: 10, size_m: 0.05, height_m: 0.08, body_m: [0.2, 0.11], footprint_radius_m: 0.07}\n").unwrap();
    let out = dir.path().join("scene.yaml");
    let perceive = || {
        semnav(&[
            "perceive",
            frame.to_str().unwrap(),
            "-o",
            out.to_str().unwrap(),
            "--config",
            config.to_str().unwrap(),
        ])
    };
    let o = perceive();
    assert!(o.status.success(), "{}", text(&o.stderr));
    let written = std::fs::read_to_string(&out).unwrap();
    assert!(written.contains("radius_m: 0.07"), "{written}");

    std::fs::write(&config, "segment: {dark_ration: 0.5}\n").unwrap();
    let o = perceive();
    assert_eq!(o.status.code(), Some(2), "{}", text(&o.stderr));
    let err = text(&o.stderr);
    assert!(
        err.contains("vision.yaml") && err.contains("dark_ration"),
        "{err}"
    );
}

/// `semnav ros camera` rejects what it cannot read before it joins any ROS graph (its publishing is
/// tested in `semnav-ros`'s interop tests, in their own network namespace).
#[test]
fn ros_camera_rejects_bad_input_before_joining_the_graph() {
    let empty = tempfile::tempdir().unwrap();
    let dir = empty.path().to_str().unwrap();
    let cases: [(&[&str], &str); 4] = [
        (&["ros", "camera", "--frames", dir], dir),
        (
            &["ros", "camera", "--frames", dir, "--fps", "0"],
            "--fps must be a positive number",
        ),
        (
            &["ros", "camera", "--frames", dir, "--arena-m", "1", "-2"],
            "--arena-m must be two positive lengths",
        ),
        (
            &["ros", "camera", "--device", "/dev/video-none"],
            "/dev/video-none",
        ),
    ];
    for (args, names) in cases {
        let o = semnav(args);
        let err = text(&o.stderr);
        assert_eq!(o.status.code(), Some(2), "{args:?}: {err}");
        assert!(err.contains(names), "{args:?}: {err}");
    }
    let o = semnav(&["ros", "camera"]);
    assert_eq!(o.status.code(), Some(2));
    assert!(text(&o.stderr).contains("--frames"), "{}", text(&o.stderr));
}
