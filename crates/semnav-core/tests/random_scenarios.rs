//! Property: random scenarios, valid or not, never panic the parser or the planner. A scenario that
//! parses plans one candidate or one `unplanned` entry per goal and buffer, and every candidate passes
//! the exact collision check.
#![allow(clippy::unwrap_used, clippy::expect_used)]

use proptest::prelude::*;
use semnav_core::candidates::plan_from_start;
use semnav_core::collision::first_collision;
use semnav_core::planner::Planner;
use semnav_core::scenario::{parse, ParseOptions};

/// A coordinate, mostly inside a 1 m arena, sometimes outside or on its edge.
fn coord() -> impl Strategy<Value = f64> {
    prop_oneof![8 => -0.2..1.2f64, 1 => Just(0.0), 1 => Just(1.0)]
}

fn shape() -> impl Strategy<Value = String> {
    prop_oneof![
        (coord(), coord(), 0.001..0.6f64, 0.001..0.6f64, -7.0..7.0f64).prop_map(|(x, y, w, h, a)| format!(
            "rect: {{center: [{x}, {y}], size: [{w}, {h}], angle_rad: {a}}}"
        )),
        (coord(), coord(), 0.001..0.4f64)
            .prop_map(|(x, y, r)| format!("circle: {{center: [{x}, {y}], radius_m: {r}}}")),
        proptest::collection::vec((coord(), coord()), 3..8).prop_map(|v| {
            let v: Vec<String> = v.iter().map(|(x, y)| format!("[{x}, {y}]")).collect();
            format!("polygon: [{}]", v.join(", "))
        }),
    ]
}

/// The text of a scenario: a 0.2 to 1.5 m arena at 1 to 5 cm, random shapes, goals and buffers.
fn scenario() -> impl Strategy<Value = String> {
    (
        (0.2..1.5f64, 0.2..1.5f64, 0.01..0.05f64),
        (coord(), coord(), 0.01..0.15f64),
        proptest::collection::vec(shape(), 0..6),
        proptest::collection::vec((coord(), coord()), 1..4),
        proptest::collection::btree_set(0u32..40, 1..4),
    )
        .prop_map(|((w, h, res), (x, y, r), shapes, goals, buffers)| {
            let obstacles: String = shapes
                .iter()
                .enumerate()
                .map(|(i, s)| format!("  - id: o{i}\n    {s}\n"))
                .collect();
            let goals: String = goals
                .iter()
                .enumerate()
                .map(|(i, (gx, gy))| format!("  - id: g{i}\n    position: [{gx}, {gy}]\n"))
                .collect();
            let buffers: Vec<String> = buffers.iter().map(u32::to_string).collect();
            format!(
                "version: 1\narena: {{size_m: [{w}, {h}], resolution_m: {res}}}\n\
                 robot: {{pose: [{x}, {y}, 0.0], footprint: {{circle: {{radius_m: {r}}}}}}}\n\
                 obstacles:\n{obstacles}goals:\n{goals}\
                 mission: [{{instruction: go}}]\nplanner: {{buffers_cells: [{}]}}\n",
                buffers.join(", ")
            )
        })
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(128))]

    #[test]
    fn random_scenarios_never_panic_the_planner(text in scenario()) {
        let Ok(s) = parse(&text, "random.yaml", "random", &ParseOptions::default()) else {
            // Invalid (the robot outside the arena, say): a typed error is all that is asked.
            return Ok(());
        };
        let mut planner = Planner::new(&s.scene);
        let set = plan_from_start(&mut planner, &s);
        prop_assert_eq!(
            set.candidates.len() + set.unplanned.len(),
            s.scene.goals.len() * s.planner.buffers_cells.len()
        );
        for c in &set.candidates {
            let collision = first_collision(
                &s.scene,
                c.waypoints_m[0],
                &c.waypoints_m[1..],
                s.scene.arena.resolution_m,
            );
            prop_assert!(collision.is_none(), "candidate {} collides: {:?}", c.index, collision);
        }
    }
}
