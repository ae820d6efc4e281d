//! Scene, render, perceive, plan: the perceived scene (merged into its scenario, so goal ids carry
//! over) gives the same nearest goal as the original (shortest buffer-0 path), and that path is
//! collision-free in the original scene.
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)]

mod common;

use semnav_core::collision::first_collision;
use semnav_core::geometry::Point2;
use semnav_core::planner::Planner;
use semnav_core::scene::{Scenario, Scene};
use semnav_vision::merge::scenario_of;
use semnav_vision::render::{render, Light, RenderOptions};
use semnav_vision::Perceiver;

fn length(w: &[Point2]) -> f64 {
    w.windows(2).map(|p| p[0].distance(p[1])).sum()
}

/// The goals by the length of their buffer-0 paths, shortest first, with those paths.
fn goals_by_length(scene: &Scene) -> Vec<(String, Vec<Point2>)> {
    let mut planner = Planner::new(scene);
    let start = scene.robot.pose.position;
    let mut paths: Vec<(String, Vec<Point2>)> = scene
        .goals
        .iter()
        .filter_map(|g| {
            let path = planner.plan(start, g.position, 0).ok()?;
            Some((g.id.clone(), path.waypoints_m))
        })
        .collect();
    paths.sort_by(|a, b| length(&a.1).total_cmp(&length(&b.1)));
    paths
}

/// The goal with the shortest buffer-0 path, and that path.
fn nearest_goal(scene: &Scene) -> Option<(String, Vec<Point2>)> {
    goals_by_length(scene).into_iter().next()
}

/// Two goals whose paths differ by less than this are a tie that a millimetre may break, metres.
const TIE_M: f64 = 0.02;

#[test]
fn perceived_scenes_plan_like_the_originals() {
    let mut scenarios: Vec<Scenario> = common::examples();
    for k in 0..10 {
        let scene = common::generated(9000 + k);
        scenarios.push(Scenario {
            name: format!("generated-{k}"),
            scene,
            context: None,
            mission: vec![],
            planner: Default::default(),
        });
    }
    let mut checked = 0;
    for (i, base) in scenarios.iter().enumerate() {
        let truth = &base.scene;
        let ranked = goals_by_length(truth);
        let Some((goal, truth_path)) = ranked.first().cloned() else {
            continue;
        };
        // A goal inside an obstacle's inflated zone is reached by touching it (SCENARIO.md): only scenes
        // whose own path is clear can show that the perceived one is.
        let own = first_collision(
            truth,
            truth.robot.pose.position,
            &truth_path[1..],
            truth.arena.resolution_m,
        );
        if own.is_some() {
            println!(
                "{}: the original's own path touches an obstacle; not compared",
                base.name
            );
            continue;
        }
        if let Some((second, path)) = ranked.get(1) {
            if length(path) - length(&ranked[0].1) < TIE_M {
                println!("{}: goals {goal} and {second} tie; not compared", base.name);
                continue;
            }
        }
        let config = common::config_for(truth);
        let options = RenderOptions {
            light: Light::ALL[i % 3],
            seed: 500 + i as u64,
            supersample: 2,
            ..RenderOptions::default()
        };
        let frame = render(truth, &config, &options);
        let seen = Perceiver::new(config).unwrap().perceive(&frame.image).unwrap();
        let perceived = scenario_of(&seen.scene, Some(base), &base.name);
        let (seen_goal, path) = nearest_goal(&perceived.scene)
            .unwrap_or_else(|| panic!("{}: no goal reachable in the perceived scene", base.name));
        println!(
            "{}: nearest goal {goal}, perceived {seen_goal}, path {:.3} m",
            base.name,
            length(&path)
        );
        assert_eq!(
            seen_goal, goal,
            "{}: the perceived scene chooses another goal",
            base.name
        );
        let hit = first_collision(
            truth,
            truth.robot.pose.position,
            &path[1..],
            truth.arena.resolution_m,
        );
        assert!(
            hit.is_none(),
            "{}: the perceived path collides in the original: {hit:?}",
            base.name
        );
        checked += 1;
    }
    assert!(checked >= 10, "only {checked} scenes had a reachable goal");
}
