//! Fuzz the scenario parser: any text either fails with a typed error or yields a scenario that writes
//! back to the same scenario and plans without panicking. The limits are kept small so each input is
//! quick; the limits themselves are what this exercises.
#![no_main]

use libfuzzer_sys::fuzz_target;
use semnav_core::candidates::plan_from_start;
use semnav_core::planner::Planner;
use semnav_core::scenario::{parse, to_yaml, ParseOptions};

fuzz_target!(|data: &[u8]| {
    let Ok(text) = std::str::from_utf8(data) else { return };
    let options = ParseOptions {
        max_grid_cells: 10_000,
        max_obstacles: 20,
        max_polygon_vertices: 20,
        max_buffer_cells: 20,
        ..ParseOptions::default()
    };
    let Ok(scenario) = parse(text, "fuzz.yaml", "fuzz", &options) else { return };
    let written = to_yaml(&scenario).expect("a parsed scenario serializes");
    let again = parse(&written, "again.yaml", "fuzz", &options).expect("what was written parses");
    assert_eq!(format!("{again:?}"), format!("{scenario:?}"), "round trip");
    let mut planner = Planner::new(&scenario.scene);
    let set = plan_from_start(&mut planner, &scenario);
    assert_eq!(
        set.candidates.len() + set.unplanned.len(),
        scenario.scene.goals.len() * scenario.planner.buffers_cells.len()
    );
});
