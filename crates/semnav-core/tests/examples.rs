#![allow(clippy::unwrap_used, clippy::expect_used)]
//! Every example scenario under `examples/` parses, has a scored mission, and survives write-back.

use std::path::{Path, PathBuf};

use semnav_core::scenario::{self, ParseOptions};

const EXAMPLES_DIR: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/../../examples");

fn example_files() -> Vec<PathBuf> {
    let mut files: Vec<PathBuf> = std::fs::read_dir(EXAMPLES_DIR)
        .expect("the examples directory exists")
        .map(|entry| entry.expect("a readable directory entry").path())
        .filter(|p| p.extension().is_some_and(|e| e == "yaml"))
        .collect();
    files.sort();
    files
}

fn name(path: &Path) -> String {
    path.file_name().unwrap().to_string_lossy().into_owned()
}

#[test]
fn there_are_at_least_seven_examples() {
    let files = example_files();
    assert!(
        files.len() >= 7,
        "expected at least 7 examples, found {}: {files:?}",
        files.len()
    );
}

#[test]
fn every_example_parses_and_has_a_scored_mission() {
    for path in example_files() {
        let s = scenario::load(&path, &ParseOptions::default())
            .unwrap_or_else(|e| panic!("{} does not parse:\n{e}", name(&path)));
        assert!(!s.mission.is_empty(), "{}: no mission stage", name(&path));
        assert!(
            s.mission.iter().any(|stage| stage.expect.is_some()),
            "{}: no mission stage has `expect`",
            name(&path)
        );
        for stage in &s.mission {
            if let Some(expect) = &stage.expect {
                assert!(
                    s.scene.goal(&expect.goal).is_some(),
                    "{}: expect names no goal: {}",
                    name(&path),
                    expect.goal
                );
            }
        }
    }
}

#[test]
fn every_example_survives_write_back() {
    for path in example_files() {
        let file = name(&path);
        let original = scenario::load(&path, &ParseOptions::default()).unwrap();
        let yaml = scenario::to_yaml(&original).unwrap();
        let stem = path.file_stem().unwrap().to_string_lossy();
        let reread = scenario::parse(&yaml, &file, &stem, &ParseOptions::default())
            .unwrap_or_else(|e| panic!("{file}: written-back YAML does not parse:\n{e}\n---\n{yaml}"));
        assert_eq!(reread, original, "{file}: write-back changed the scenario");
    }
}
