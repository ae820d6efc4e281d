//! Golden test: every query of the seven Moving AI maps in `tests/data/movingai` is solved at its
//! published optimal length, within `1e-4 + 5e-6 * optimal` in both directions.
#![allow(clippy::unwrap_used, clippy::expect_used)]

use std::path::{Path, PathBuf};

use semnav_core::movingai::{load_map, load_scen, run_queries};

fn data_dir() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/data/movingai")
}

fn golden(name: &str, expected_queries: usize) {
    let dir = data_dir();
    let grid = load_map(
        &dir.join(format!("{name}.map")),
        semnav_core::limits::MAX_GRID_CELLS,
    )
    .unwrap();
    let queries = load_scen(&dir.join(format!("{name}.map.scen")), &grid).unwrap();
    assert_eq!(queries.len(), expected_queries);
    let results = run_queries(&grid, &queries);
    let bad: Vec<_> = results.iter().filter(|r| !r.matches).collect();
    assert!(
        bad.is_empty(),
        "{name}: {} of {} queries off the optimal length, first: {:?}",
        bad.len(),
        results.len(),
        bad.first()
    );
}

#[test]
fn arena() {
    golden("arena", 160);
}
#[test]
fn brc202d() {
    golden("brc202d", 2519);
}
#[test]
fn berlin_0_512() {
    golden("Berlin_0_512", 1870);
}
#[test]
fn maze512_8_0() {
    golden("maze512-8-0", 6470);
}
#[test]
fn random512_20_0() {
    golden("random512-20-0", 1780);
}
#[test]
fn room32_000() {
    golden("32room_000", 2130);
}
#[test]
fn berlin_0_1024() {
    golden("Berlin_0_1024", 3850);
}

#[test]
fn arena_in_the_older_space_separated_layout() {
    // Regression: a `version 1.0` file with spaces between the fields was refused.
    let dir = data_dir();
    let grid = load_map(&dir.join("arena.map"), semnav_core::limits::MAX_GRID_CELLS).unwrap();
    let spaced = load_scen(&dir.join("arena-spaces.map.scen"), &grid).unwrap();
    let tabbed = load_scen(&dir.join("arena.map.scen"), &grid).unwrap();
    let every_tenth: Vec<_> = tabbed.iter().step_by(10).copied().collect();
    assert_eq!(spaced, every_tenth);
    assert!(run_queries(&grid, &spaced).iter().all(|r| r.matches));
}
