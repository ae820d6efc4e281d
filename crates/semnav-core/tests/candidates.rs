//! Candidate sets on the example scenarios and on purpose-built scenes: every path is collision-free for
//! the footprint by the exact checker, metrics are finite, unreachable goals are reported per goal.
#![allow(clippy::unwrap_used, clippy::expect_used)]

use std::path::{Path, PathBuf};

use semnav_core::candidates::{plan_from_start, CandidateSet};
use semnav_core::collision::first_collision;
use semnav_core::planner::Planner;
use semnav_core::scenario::{self, ParseOptions};
use semnav_core::scene::Scenario;

fn examples() -> Vec<PathBuf> {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../examples");
    let mut files: Vec<PathBuf> = std::fs::read_dir(&dir)
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|e| e == "yaml"))
        .collect();
    files.sort();
    files
}

fn plan(s: &Scenario) -> (Planner, CandidateSet) {
    let mut planner = Planner::new(&s.scene);
    let set = plan_from_start(&mut planner, s);
    (planner, set)
}

fn parse(text: &str) -> Scenario {
    scenario::parse(text, "t.yaml", "t", &ParseOptions::default()).unwrap()
}

/// The candidates of `s`'s first stage, checked by [`assert_sound`].
fn sound_candidates(s: &Scenario) -> CandidateSet {
    let (planner, set) = plan(s);
    assert_sound(s, &planner, &set);
    set
}

fn assert_sound(s: &Scenario, planner: &Planner, set: &CandidateSet) {
    let json = serde_json::to_string(set).unwrap();
    assert!(
        !json.contains("Infinity") && !json.contains("NaN") && !json.contains("null,\"mean"),
        "{json}"
    );
    for c in &set.candidates {
        let start = c.waypoints_m[0];
        let collision = first_collision(&s.scene, start, &c.waypoints_m[1..], s.scene.arena.resolution_m);
        assert_eq!(
            collision, None,
            "{}: candidate {} (goal {}, buffer {}) collides",
            s.name, c.index, c.goal_id, c.buffer_cells
        );
        let m = &c.metrics;
        assert!(m.length_m.is_finite() && m.length_m > 0.0);
        let min = m.min_clearance_m.unwrap();
        // The planner keeps sqrt 2 cells beyond footprint and buffer from occupied cells' centres; the
        // metric measures from their edges less half a cell, so at least (sqrt 2 - 0.5) cells remain.
        // Near the start and goal a path may be as close as they are (they may lie in the inflated zone).
        let endpoint_clearance = |p: semnav_core::geometry::Point2| {
            let cell = planner.grid().cell_at(p).unwrap();
            planner.field().clearance_m(planner.grid().index(cell)).unwrap() - planner.footprint_radius_m()
        };
        let floor = ((c.buffer_cells as f64 + std::f64::consts::SQRT_2 - 0.5) * s.scene.arena.resolution_m)
            .min(endpoint_clearance(start))
            .min(endpoint_clearance(*c.waypoints_m.last().unwrap()));
        assert!(
            min >= floor - 1e-9,
            "{}: candidate {} min clearance {min} < {floor}",
            s.name,
            c.index
        );
        assert!(m.mean_clearance_m.unwrap() >= min);
        assert!(c.descriptor.starts_with(&format!("goal {}", c.goal_id)));
    }
}

#[test]
fn every_example_plans_every_goal_and_is_collision_free() {
    let files = examples();
    assert!(files.len() >= 7, "examples: {files:?}");
    for file in files {
        let s = scenario::load(&file, &ParseOptions::default()).unwrap();
        let set = sound_candidates(&s);
        for goal in &s.scene.goals {
            assert!(
                set.candidates
                    .iter()
                    .any(|c| c.goal_id == goal.id && c.buffer_cells == 0),
                "{}: goal {} has no buffer-0 candidate: {:?}",
                file.display(),
                goal.id,
                set.unplanned
            );
        }
        for stage in s.mission.iter().filter_map(|st| st.expect.as_ref()) {
            let buffer = stage.buffer_cells.unwrap_or(0);
            assert!(
                set.candidates
                    .iter()
                    .any(|c| c.goal_id == stage.goal && c.buffer_cells == buffer),
                "{}: the expected goal {} has no candidate with buffer {buffer}",
                file.display(),
                stage.goal
            );
        }
    }
}

const WALLED: &str = "\
version: 1
arena: {size_m: [1.0, 1.0], resolution_m: 0.01}
robot: {pose: [0.15, 0.5, 0.0], footprint: {circle: {radius_m: 0.06}}}
obstacles:
  - id: cage-left
    rect: {center: [0.65, 0.5], size: [0.02, 0.30]}
  - id: cage-right
    rect: {center: [0.95, 0.5], size: [0.02, 0.30]}
  - id: cage-top
    rect: {center: [0.8, 0.64], size: [0.32, 0.02]}
  - id: cage-bottom
    rect: {center: [0.8, 0.36], size: [0.32, 0.02]}
goals:
  - {id: inside, position: [0.8, 0.5]}
  - {id: open, position: [0.15, 0.85]}
  - {id: dock, position: [0.5, 0.07], label: charging dock}
";

#[test]
fn unreachable_goal_is_reported_and_the_others_still_plan() {
    let s = parse(WALLED);
    let set = sound_candidates(&s);
    let inside: Vec<_> = set.unplanned.iter().filter(|u| u.goal_id == "inside").collect();
    assert_eq!(inside.len(), 2, "both buffers: {:?}", set.unplanned);
    assert!(inside.iter().all(|u| u.reason == "unreachable"));
    assert!(set.candidates.iter().any(|c| c.goal_id == "open"));
    // The dock is 7 cm from the bottom wall, inside the 6 cm footprint's inflated zone: still reached.
    assert!(
        set.candidates
            .iter()
            .any(|c| c.goal_id == "dock" && c.buffer_cells == 0),
        "{:?}",
        set.unplanned
    );
}

#[test]
fn goal_inside_an_obstacle_is_goal_blocked() {
    let text = WALLED.replace("position: [0.8, 0.5]", "position: [0.65, 0.5]");
    let (_, set) = plan(&parse(&text));
    assert!(set
        .unplanned
        .iter()
        .any(|u| u.goal_id == "inside" && u.reason == "goal_blocked"));
}

#[test]
fn buffer_changes_the_route_through_a_narrow_gap() {
    // A wall across the arena with a 25 cm gap (x 0.35 to 0.60) and a 50 cm opening at the right end.
    let text = "\
version: 1
arena: {size_m: [1.5, 1.0], resolution_m: 0.01}
robot: {pose: [0.475, 0.15, 1.57], footprint: {circle: {radius_m: 0.06}}}
obstacles:
  - {id: wall-left, rect: {center: [0.175, 0.5], size: [0.35, 0.04]}}
  - {id: wall-right, rect: {center: [0.8, 0.5], size: [0.4, 0.04]}}
goals:
  - {id: G, position: [0.475, 0.85]}
planner: {buffers_cells: [0, 4, 10]}
";
    let s = parse(text);
    let set = sound_candidates(&s);
    let by_buffer = |b: u32| set.candidates.iter().find(|c| c.buffer_cells == b).unwrap();
    let tight = by_buffer(0);
    let gap = tight.metrics.narrowest_passage.unwrap();
    assert!((gap.width_m - 0.25).abs() < 0.02, "narrowest passage {gap:?}");
    assert!(tight
        .metrics
        .obstacles_near_path
        .iter()
        .any(|o| o.id == "wall-left"));
    assert_eq!(
        tight.metrics.route_changed_by_buffer, None,
        "the tightest buffer is the reference"
    );
    // 2 x (6 + 4 + 1.4) cm = 23 cm fits the gap; 2 x (6 + 10 + 1.4) cm = 35 cm does not.
    assert_eq!(by_buffer(4).metrics.route_changed_by_buffer, Some(false));
    let around = by_buffer(10);
    assert_eq!(around.metrics.route_changed_by_buffer, Some(true));
    assert!(around.metrics.length_m > tight.metrics.length_m + 0.5);
    assert!(
        around.waypoints_m.iter().any(|p| p.x > 1.0),
        "goes round the right end"
    );
}

#[test]
fn empty_arena_has_finite_metrics() {
    let s = parse(
        "version: 1\narena: {size_m: [1.0, 1.0], resolution_m: 0.01}\nrobot: {pose: [0.2, 0.2, 0], footprint: {circle: {radius_m: 0.05}}}\ngoals: [{id: A, position: [0.8, 0.8]}]\n",
    );
    let set = sound_candidates(&s);
    assert_eq!(set.candidates.len(), 2);
    assert_eq!(set.candidates[0].metrics.turns, 0, "a straight diagonal");
    assert!(set.candidates[0].descriptor.contains("no obstacle within 20 cm"));
}

#[test]
fn a_goal_in_the_start_cell_plans_a_path_of_its_two_points() {
    // The robot stands on goal A (a later stage may start where an earlier one ended).
    let s = parse(
        "version: 1\narena: {size_m: [1.0, 1.0], resolution_m: 0.01}\nrobot: {pose: [0.502, 0.503, 0], footprint: {circle: {radius_m: 0.05}}}\ngoals: [{id: A, position: [0.505, 0.505]}, {id: B, position: [0.8, 0.8]}]\n",
    );
    let set = sound_candidates(&s);
    let a = set.candidates.iter().find(|c| c.goal_id == "A").unwrap();
    assert_eq!(a.waypoints_m.len(), 2, "{:?}", a.waypoints_m);
    assert!(a.metrics.length_m < 0.01);
}

#[test]
fn a_planned_path_the_robot_would_touch_something_on_is_not_offered() {
    // Goal B 3 cm from a box, inside the 6 cm footprint standing there: the grid planner reaches it (a
    // goal may lie in the inflated zone), the exact check refuses every path to it. Goal A is clear.
    let s = parse(
        "version: 1\narena: {size_m: [1.0, 1.0], resolution_m: 0.01}\nrobot: {pose: [0.2, 0.5, 0], footprint: {circle: {radius_m: 0.06}}}\nobstacles: [{id: box, rect: {center: [0.87, 0.5], size: [0.08, 0.08]}}]\ngoals: [{id: A, position: [0.5, 0.85]}, {id: B, position: [0.8, 0.5]}]\n",
    );
    let set = sound_candidates(&s);
    assert!(
        set.candidates.iter().all(|c| c.goal_id == "A"),
        "{:?}",
        set.candidates
    );
    assert_eq!(set.candidates.len(), 2);
    let refused: Vec<_> = set.unplanned.iter().filter(|u| u.goal_id == "B").collect();
    assert_eq!(refused.len(), 2, "both buffers: {:?}", set.unplanned);
    for u in refused {
        assert_eq!(u.reason, "would_collide");
        assert!(
            u.message
                .starts_with("the planned path would touch obstacle 'box' on segment "),
            "{}",
            u.message
        );
    }
}

/// toxic-spill with a 15 cm keepout on the spill: every path to B keeps it, at either buffer; a path
/// to A (whose goal point lies inside the keepout) may only come nearer at the end, and its metrics
/// say how near. Without a keepout the metrics list none.
#[test]
fn candidates_report_their_clearance_from_each_kept_out_obstacle() {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../examples/toxic-spill.yaml");
    let mut s = scenario::load(&path, &ParseOptions::default()).unwrap();
    let (_, plain) = plan(&s);
    assert!(plain.candidates.iter().all(|c| c.metrics.kept_out.is_empty()));
    s.scene
        .obstacles
        .iter_mut()
        .find(|o| o.id == "spill")
        .unwrap()
        .keepout_m = Some(0.15);
    let set = sound_candidates(&s);
    let to = |goal: &'static str| set.candidates.iter().filter(move |c| c.goal_id == goal);
    assert_eq!(to("B").count(), 2);
    for c in to("B") {
        let [k] = &c.metrics.kept_out[..] else {
            panic!("{:?}", c.metrics.kept_out)
        };
        assert_eq!((k.id.as_str(), k.keepout_m), ("spill", 0.15));
        assert!(k.clearance_m >= 0.15, "{k:?}");
    }
    for c in to("A") {
        assert!(
            c.metrics.kept_out[0].clearance_m < 0.15,
            "{:?}",
            c.metrics.kept_out
        );
    }
    let json = serde_json::to_string(&set).unwrap();
    assert!(
        json.contains("\"kept_out\":[{\"id\":\"spill\",\"keepout_m\":0.15,"),
        "{json}"
    );
}
