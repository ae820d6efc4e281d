//! Acceptance of the classical pipeline on rendered frames: 30 seeded frames per lighting (the 1 m
//! examples and generated scenes), robot position within 2 mm and heading within 1 degree, every
//! obstacle and goal found with no false detection, the 1 cm grid's IoU with the truth at least 0.9.
//! Prints the worst and mean numbers.
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)]

mod common;

use semnav_vision::render::{render, Light, RenderOptions};
use semnav_vision::Perceiver;

const FRAMES: usize = 30;

fn run(light: Light, seed: u64) {
    let scenes = common::scenes(FRAMES, seed);
    let mut scores = Vec::new();
    for (i, scene) in scenes.iter().enumerate() {
        let config = common::config_for(scene);
        let options = RenderOptions {
            light,
            seed: seed * 100 + i as u64,
            supersample: 2,
            ..RenderOptions::default()
        };
        let frame = render(scene, &config, &options);
        let mut perceiver = Perceiver::new(config).unwrap();
        let seen = perceiver
            .perceive(&frame.image)
            .unwrap_or_else(|e| panic!("{} frame {i}: {e}", light.name()));
        let s = common::score(scene, &seen);
        if s.obstacles_missed + s.obstacles_false + s.goals_missed + s.goals_false > 0
            || s.grid_iou < 0.9
            || s.heading_error_rad.to_degrees() > 0.5
        {
            eprintln!("{} frame {i}: {s:?}", light.name());
        }
        scores.push(s);
    }
    let n = scores.len() as f64;
    let worst = |f: &dyn Fn(&common::Score) -> f64| scores.iter().map(f).fold(f64::NEG_INFINITY, f64::max);
    let least = |f: &dyn Fn(&common::Score) -> f64| scores.iter().map(f).fold(f64::INFINITY, f64::min);
    let mean = |f: &dyn Fn(&common::Score) -> f64| scores.iter().map(f).sum::<f64>() / n;
    let pos = |s: &common::Score| s.position_error_m * 1000.0;
    let head = |s: &common::Score| s.heading_error_rad.to_degrees();
    let sum = |f: &dyn Fn(&common::Score) -> usize| scores.iter().map(f).sum::<usize>();
    let truth_obstacles: usize = scenes.iter().map(|s| s.obstacles.len()).sum();
    let truth_goals: usize = scenes.iter().map(|s| s.goals.len()).sum();
    println!(
        "{}: {} frames; position error worst {:.3} mm mean {:.3} mm; heading error worst {:.3} deg mean {:.3} deg; \
         obstacles {} of {} found, {} false; goals {} of {} found, {} false (worst error {:.2} mm); \
         grid IoU worst {:.3} mean {:.3}; scene-grid IoU worst {:.3} mean {:.3}; pixel-grid IoU worst {:.3} mean {:.3}",
        light.name(),
        scores.len(),
        worst(&pos),
        mean(&pos),
        worst(&head),
        mean(&head),
        truth_obstacles - sum(&|s| s.obstacles_missed),
        truth_obstacles,
        sum(&|s| s.obstacles_false),
        truth_goals - sum(&|s| s.goals_missed),
        truth_goals,
        sum(&|s| s.goals_false),
        worst(&|s| s.goal_error_m * 1000.0),
        least(&|s| s.grid_iou),
        mean(&|s| s.grid_iou),
        least(&|s| s.scene_iou),
        mean(&|s| s.scene_iou),
        least(&|s| s.pixel_iou),
        mean(&|s| s.pixel_iou),
    );
    assert!(worst(&pos) < 2.0, "position error {:.3} mm", worst(&pos));
    assert!(worst(&head) < 1.0, "heading error {:.3} deg", worst(&head));
    assert_eq!(sum(&|s| s.obstacles_missed), 0, "obstacles missed");
    assert_eq!(sum(&|s| s.obstacles_false), 0, "false obstacles");
    assert_eq!(sum(&|s| s.goals_missed), 0, "goals missed");
    assert_eq!(sum(&|s| s.goals_false), 0, "false goals");
    assert!(
        least(&|s| s.grid_iou) >= 0.9,
        "grid IoU {:.3}",
        least(&|s| s.grid_iou)
    );
}

#[test]
fn clean_light() {
    run(Light::Clean, 1);
}

#[test]
fn realistic_light() {
    run(Light::Real, 2);
}

#[test]
fn hard_light() {
    run(Light::Hard, 3);
}
