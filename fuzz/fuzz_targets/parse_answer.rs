//! Fuzz the answer parser: any text either fails with a typed error or yields an admissible decision.
#![no_main]

use libfuzzer_sys::fuzz_target;
use semnav_reason::answer::{parse_decision, parse_waypoints};
use semnav_reason::decision::DecisionSpace;

fuzz_target!(|data: &[u8]| {
    let Ok(text) = std::str::from_utf8(data) else { return };
    let space = DecisionSpace { candidates: 4, buffers_cells: vec![0, 20] };
    if let Ok(d) = parse_decision(text, &space) {
        assert!(d.candidate < space.candidates);
        assert!(space.buffers_cells.contains(&d.buffer_cells));
    }
    if let Ok(plan) = parse_waypoints(text) {
        assert!(plan.waypoints_m.iter().all(|p| p.x.is_finite() && p.y.is_finite()));
    }
});
