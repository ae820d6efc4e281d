//! Shared by the vision tests: the scenes (the repository's examples and seeded generated ones) and the
//! comparison of a perception with the truth it was rendered from.
#![allow(dead_code, clippy::unwrap_used, clippy::expect_used, clippy::panic)]

use std::f64::consts::{PI, TAU};
use std::path::{Path, PathBuf};

use semnav_core::geometry::{Point2, Shape};
use semnav_core::grid::OccupancyGrid;
use semnav_core::raster::rasterize;
use semnav_core::rng::SeededRng;
use semnav_core::scenario::{load, ParseOptions};
use semnav_core::scene::{Arena, Footprint, Goal, Obstacle, Pose2, Robot, Scenario, Scene};
use semnav_vision::camera::Intrinsics;
use semnav_vision::render::shape_contains;
use semnav_vision::{Perception, VisionConfig};

pub fn repo() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../..")
}

/// The 1 m examples of the repository (the 20 m warehouse is no overhead-camera scene).
pub fn examples() -> Vec<Scenario> {
    let mut paths: Vec<PathBuf> = std::fs::read_dir(repo().join("examples"))
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|e| e == "yaml"))
        .collect();
    paths.sort();
    paths
        .iter()
        .map(|p| load(p, &ParseOptions::default()).unwrap())
        .filter(|s| s.scene.arena.size_m == [1.0, 1.0])
        .collect()
}

/// The default set-up with the synthetic camera's intrinsics.
pub fn config_for(scene: &Scene) -> VisionConfig {
    let mut c = VisionConfig::for_arena(scene.arena.size_m);
    c.intrinsics = Some(Intrinsics::centred(850.0, 1280, 720));
    c
}

fn bounding_radius(shape: &Shape) -> (Point2, f64) {
    let bb = shape.aabb();
    let c = Point2::new((bb.min.x + bb.max.x) / 2.0, (bb.min.y + bb.max.y) / 2.0);
    (c, bb.max.distance(bb.min) / 2.0)
}

/// A seeded 1 m scene: 2-6 obstacles (boxes, skinny bars, discs, triangles) apart from each other and
/// from the robot, 1-3 goals at least 8 cm from any obstacle (clear of the 6 cm footprint).
pub fn generated(seed: u64) -> Scene {
    let mut rng = SeededRng::new(seed ^ 0x5eed_5ce0e);
    let mut u = |a: f64, b: f64| a + (b - a) * rng.next_f64();
    let robot = Pose2 {
        position: Point2::new(u(0.15, 0.85), u(0.15, 0.85)),
        heading_rad: u(-PI, PI),
    };
    let n_obstacles = 2 + (u(0.0, 5.0) as usize);
    let n_goals = 1 + (u(0.0, 3.0) as usize);
    let mut obstacles: Vec<Obstacle> = Vec::new();
    let mut tries = 0;
    while obstacles.len() < n_obstacles && tries < 500 {
        tries += 1;
        let center = Point2::new(u(0.08, 0.92), u(0.08, 0.92));
        let kind = u(0.0, 4.0) as usize;
        let shape = match kind {
            0 => Shape::Rect {
                center,
                size: [u(0.04, 0.2), u(0.04, 0.2)],
                angle_rad: u(0.0, PI),
            },
            1 => Shape::Rect {
                center,
                size: [u(0.18, 0.35), u(0.02, 0.03)],
                angle_rad: u(0.0, PI),
            },
            2 => Shape::Circle {
                center,
                radius_m: u(0.03, 0.08),
            },
            _ => {
                let r = u(0.05, 0.09);
                let a0 = u(0.0, TAU);
                Shape::Polygon(
                    (0..3)
                        .map(|k| {
                            center
                                .plus(Point2::new(r, 0.0).rotated(a0 + k as f64 * (TAU / 3.0) + u(-0.3, 0.3)))
                        })
                        .collect(),
                )
            }
        };
        let (c, r) = bounding_radius(&shape);
        let bb = shape.aabb();
        let inside = bb.min.x > 0.01 && bb.min.y > 0.01 && bb.max.x < 0.99 && bb.max.y < 0.99;
        let clear_of_robot = c.distance(robot.position) > r + 0.17;
        let clear_of_others = obstacles.iter().all(|o| {
            let (c2, r2) = bounding_radius(&o.shape);
            c.distance(c2) > r + r2 + 0.03
        });
        if inside && clear_of_robot && clear_of_others {
            obstacles.push(Obstacle {
                id: format!("o{}", obstacles.len()),
                shape,
                label: None,
                keepout_m: None,
            });
        }
    }
    let mut goals: Vec<Goal> = Vec::new();
    let mut tries = 0;
    while goals.len() < n_goals && tries < 500 {
        tries += 1;
        let p = Point2::new(u(0.06, 0.94), u(0.06, 0.94));
        let ok = p.distance(robot.position) > 0.2
            && obstacles.iter().all(|o| o.shape.distance_to_point(p) > 0.08)
            && goals.iter().all(|g| g.position.distance(p) > 0.1);
        if ok {
            goals.push(Goal {
                id: format!("g{}", goals.len()),
                position: p,
                label: None,
            });
        }
    }
    Scene {
        arena: Arena {
            size_m: [1.0, 1.0],
            resolution_m: 0.01,
        },
        robot: Robot {
            pose: robot,
            footprint: Footprint::Circle { radius_m: 0.06 },
        },
        obstacles,
        goals,
    }
}

/// The test scenes of one lighting: the examples, then generated ones, `n` in all.
pub fn scenes(n: usize, seed: u64) -> Vec<Scene> {
    let ex = examples();
    let mut out: Vec<Scene> = ex.iter().map(|s| s.scene.clone()).collect();
    out.extend(ex.iter().map(|s| s.scene.clone()));
    out.truncate(n / 2);
    let mut k = 0;
    while out.len() < n {
        out.push(generated(seed * 1000 + k));
        k += 1;
    }
    out
}

/// How one perception compares with its truth.
#[derive(Debug, Clone, PartialEq)]
pub struct Score {
    pub position_error_m: f64,
    pub heading_error_rad: f64,
    pub obstacles_missed: usize,
    pub obstacles_false: usize,
    pub goals_missed: usize,
    pub goals_false: usize,
    pub goal_error_m: f64,
    /// IoU of occupied cells: perception's grid (shapes less 0.5 mm) vs the truth's grid.
    pub grid_iou: f64,
    /// IoU of occupied cells: the grid of obstacle pixels (25 % cover) vs the truth's grid.
    pub pixel_iou: f64,
    /// IoU of occupied cells: the perceived scene rasterised vs the truth's grid.
    pub scene_iou: f64,
}

pub fn iou(a: &OccupancyGrid, b: &OccupancyGrid) -> f64 {
    let (mut inter, mut union) = (0usize, 0usize);
    for i in 0..a.cells().len() {
        let (x, y) = (!a.is_free(i), !b.is_free(i));
        inter += usize::from(x && y);
        union += usize::from(x || y);
    }
    if union == 0 {
        1.0
    } else {
        inter as f64 / union as f64
    }
}

fn centre(shape: &Shape) -> Point2 {
    let bb = shape.aabb();
    Point2::new((bb.min.x + bb.max.x) / 2.0, (bb.min.y + bb.max.y) / 2.0)
}

pub fn score(truth: &Scene, seen: &Perception) -> Score {
    let p = seen.robot.pose;
    let t = truth.robot.pose;
    let dh = (p.heading_rad - t.heading_rad + std::f64::consts::PI).rem_euclid(std::f64::consts::TAU)
        - std::f64::consts::PI;
    // An obstacle is found when a seen one's centroid lies in it (or within 1 cm of it).
    let matches =
        |o: &Obstacle, c: Point2| shape_contains(&o.shape, c) || o.shape.distance_to_point(c) < 0.01;
    let obstacles_missed = truth
        .obstacles
        .iter()
        .filter(|o| !seen.obstacles.iter().any(|s| matches(o, s.centroid_m)))
        .count();
    let obstacles_false = seen
        .obstacles
        .iter()
        .filter(|s| !truth.obstacles.iter().any(|o| matches(o, s.centroid_m)))
        .count()
        + seen.obstacles.len().saturating_sub(truth.obstacles.len());
    let near = |a: Point2, b: Point2| a.distance(b) < 0.01;
    let goals_missed = truth
        .goals
        .iter()
        .filter(|g| !seen.goals.iter().any(|s| near(g.position, s.position_m)))
        .count();
    let goals_false = seen
        .goals
        .iter()
        .filter(|s| !truth.goals.iter().any(|g| near(g.position, s.position_m)))
        .count();
    let goal_error_m = truth
        .goals
        .iter()
        .filter_map(|g| {
            seen.goals
                .iter()
                .map(|s| s.position_m.distance(g.position))
                .min_by(f64::total_cmp)
        })
        .fold(0.0, f64::max);
    let truth_grid = rasterize(truth);
    let _ = centre;
    Score {
        position_error_m: p.position.distance(t.position),
        heading_error_rad: dh.abs(),
        obstacles_missed,
        obstacles_false,
        goals_missed,
        goals_false,
        goal_error_m,
        grid_iou: iou(&seen.grid, &truth_grid),
        pixel_iou: iou(&seen.pixel_grid, &truth_grid),
        scene_iou: iou(&rasterize(&seen.scene), &truth_grid),
    }
}
