//! Candidate paths: for each goal and each allowed buffer, the planned path with its metrics and a
//! description of the goal's surroundings. This is the menu a reasoner chooses from; a goal or buffer
//! that cannot be planned is reported, and the others still are. A planned path that the exact
//! collision check would refuse is reported the same way (the grid inflates by the footprint's
//! inscribed radius and lets a goal lie in the inflated zone; the robot turns in its circumscribed disc),
//! so the menu holds only paths the mission will execute.

use std::borrow::Cow;

use serde::{Deserialize, Serialize};

use crate::collision::first_collision;
use crate::descriptor::{describe_goal, wall_distance_m};
use crate::geometry::Point2;
use crate::metrics::{self, KeptOut, NearbyObstacle, Passage};
use crate::planner::{PlanError, PlannedPath, Planner};
use crate::scene::{Goal, PlannerConfig, Scenario, Scene};

/// A path's measurements.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct PathMetrics {
    /// Length of the smoothed path, metres.
    pub length_m: f64,
    /// Heading changes larger than the configured threshold; a bend of segments shorter than the
    /// footprint's diameter counts once.
    pub turns: usize,
    /// Smallest clearance from the footprint's edge along the path, metres (`None`: no obstacle at all).
    pub min_clearance_m: Option<f64>,
    /// Length-weighted mean clearance from the footprint's edge, metres.
    pub mean_clearance_m: Option<f64>,
    /// Obstacles within `near_path_m` of the footprint's edge along the path, nearest first.
    pub obstacles_near_path: Vec<NearbyObstacle>,
    /// Obstacles within `near_goal_m` of the goal point, nearest first.
    pub obstacles_near_goal: Vec<NearbyObstacle>,
    /// Each obstacle with a keepout of its own, and the path's clearance from it.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub kept_out: Vec<KeptOut>,
    /// The narrowest gap the path goes through.
    pub narrowest_passage: Option<Passage>,
    /// Whether this buffer sent the path a different way than the smallest buffer did (its largest
    /// distance from that path exceeds 1.5 x the buffer plus two cells); `None` for the smallest buffer
    /// or when that one could not be planned.
    pub route_changed_by_buffer: Option<bool>,
    /// Largest distance from the smallest buffer's path to the same goal, metres.
    pub deviation_from_tightest_m: Option<f64>,
    /// Cells A* expanded.
    pub expansions: usize,
}

/// One admissible choice for a reasoner.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Candidate {
    /// Position in the candidate list, from 0: what a decision names.
    pub index: usize,
    /// The goal it reaches.
    pub goal_id: String,
    /// The goal's label.
    pub goal_label: Option<String>,
    /// Buffer beyond the footprint, cells.
    pub buffer_cells: u32,
    /// The same in metres.
    pub buffer_m: f64,
    /// Waypoints, world frame, from the start to the goal.
    pub waypoints_m: Vec<Point2>,
    /// Measurements.
    pub metrics: PathMetrics,
    /// The goal's surroundings in words.
    pub descriptor: String,
}

/// A goal and buffer that could not be planned.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Unplanned {
    /// The goal.
    pub goal_id: String,
    /// The buffer, cells.
    pub buffer_cells: u32,
    /// `start_blocked`, `goal_blocked`, `unreachable` or `would_collide` (planned, but the robot
    /// following the path would touch something: see [`first_collision`]).
    pub reason: Cow<'static, str>,
    /// The same in words.
    pub message: String,
}

/// All candidates from one start.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct CandidateSet {
    /// Where the paths start, world frame.
    pub from_m: Point2,
    /// The footprint radius the planner inflated by, metres.
    pub footprint_radius_m: f64,
    /// Grid cell size, metres.
    pub resolution_m: f64,
    /// The settings used.
    pub settings: CandidateSettings,
    /// The plannable candidates, goal by goal, buffers ascending.
    pub candidates: Vec<Candidate>,
    /// The goal and buffer pairs that could not be planned.
    pub unplanned: Vec<Unplanned>,
}

/// The thresholds the metrics used, so that a reader of the output knows them.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct CandidateSettings {
    /// Buffers tried, cells.
    pub buffers_cells: Vec<u32>,
    /// Obstacles this close to the footprint along a path are listed, metres.
    pub near_path_m: f64,
    /// Obstacles this close to a goal are listed and described, metres.
    pub near_goal_m: f64,
    /// Heading changes above this count as turns, degrees.
    pub turn_threshold_deg: f64,
}

impl CandidateSet {
    /// Each goal's first candidate (planned at its smallest buffer), in the order of the goals.
    pub fn tightest_per_goal(&self) -> Vec<&Candidate> {
        let mut goals: Vec<&Candidate> = Vec::new();
        for c in &self.candidates {
            if !goals.iter().any(|g| g.goal_id == c.goal_id) {
                goals.push(c);
            }
        }
        goals
    }
}

/// Plan every (goal, buffer) pair from `from` and measure each path.
pub fn plan_candidates<'g>(
    planner: &mut Planner,
    scene: &Scene,
    config: &PlannerConfig,
    from: Point2,
    goals: impl IntoIterator<Item = &'g Goal>,
) -> CandidateSet {
    let res = scene.arena.resolution_m;
    let mut candidates = Vec::new();
    let mut unplanned = Vec::new();
    for goal in goals {
        let near_goal = metrics::obstacles_near_point(&scene.obstacles, goal.position, config.near_goal_m);
        let descriptor = describe_goal(
            goal,
            &near_goal,
            wall_distance_m(&scene.arena, goal),
            config.near_goal_m,
        );
        let mut tightest: Option<Vec<Point2>> = None;
        for (k, &buffer_cells) in config.buffers_cells.iter().enumerate() {
            match planner.plan(from, goal.position, buffer_cells) {
                Ok(path) => {
                    if let Some(refused) = refusal(scene, goal, buffer_cells, &path) {
                        unplanned.push(refused);
                        continue;
                    }
                    let metrics = measure(
                        planner,
                        scene,
                        config,
                        &path,
                        near_goal.clone(),
                        tightest.as_deref(),
                        k == 0,
                    );
                    if k == 0 {
                        tightest = Some(path.waypoints_m.clone());
                    }
                    candidates.push(Candidate {
                        index: candidates.len(),
                        goal_id: goal.id.clone(),
                        goal_label: goal.label.clone(),
                        buffer_cells,
                        buffer_m: buffer_cells as f64 * res,
                        waypoints_m: path.waypoints_m,
                        metrics,
                        descriptor: descriptor.clone(),
                    });
                }
                Err(e) => unplanned.push(unplanned_entry(goal, buffer_cells, e)),
            }
        }
    }
    CandidateSet {
        from_m: from,
        footprint_radius_m: planner.footprint_radius_m(),
        resolution_m: res,
        settings: CandidateSettings {
            buffers_cells: config.buffers_cells.clone(),
            near_path_m: config.near_path_m,
            near_goal_m: config.near_goal_m,
            turn_threshold_deg: config.turn_threshold_deg,
        },
        candidates,
        unplanned,
    }
}

/// The candidates of a scenario's first stage: every goal, from the robot's start pose, with the
/// scenario's planner settings.
pub fn plan_from_start(planner: &mut Planner, scenario: &Scenario) -> CandidateSet {
    let scene = &scenario.scene;
    plan_candidates(
        planner,
        scene,
        &scenario.planner,
        scene.robot.pose.position,
        &scene.goals,
    )
}

/// The entry of a planned path the robot could not follow without touching something, or `None` if
/// it can.
fn refusal(scene: &Scene, goal: &Goal, buffer_cells: u32, path: &PlannedPath) -> Option<Unplanned> {
    let [from, rest @ ..] = &path.waypoints_m[..] else {
        return None;
    };
    let collision = first_collision(scene, *from, rest, scene.arena.resolution_m)?;
    Some(Unplanned {
        goal_id: goal.id.clone(),
        buffer_cells,
        reason: Cow::Borrowed("would_collide"),
        message: format!(
            "the planned path would touch {} on segment {} (at {:.2}, {:.2} m)",
            collision.hit, collision.segment, collision.at_m.x, collision.at_m.y
        ),
    })
}

fn unplanned_entry(goal: &Goal, buffer_cells: u32, e: PlanError) -> Unplanned {
    Unplanned {
        goal_id: goal.id.clone(),
        buffer_cells,
        reason: Cow::Borrowed(e.code()),
        message: e.to_string(),
    }
}

fn measure(
    planner: &Planner,
    scene: &Scene,
    config: &PlannerConfig,
    path: &PlannedPath,
    obstacles_near_goal: Vec<NearbyObstacle>,
    tightest: Option<&[Point2]>,
    is_tightest: bool,
) -> PathMetrics {
    let res = scene.arena.resolution_m;
    let r = planner.footprint_radius_m();
    let wp = &path.waypoints_m;
    let clearance = metrics::clearance_m(planner.grid(), planner.field(), wp, r);
    let deviation = match (is_tightest, tightest) {
        (false, Some(t)) => Some(metrics::deviation_m(wp, t, res)),
        _ => None,
    };
    let buffer_m = path.buffer_cells as f64 * res;
    PathMetrics {
        length_m: metrics::length_m(wp),
        turns: metrics::turns(wp, config.turn_threshold_deg, 2.0 * r),
        min_clearance_m: clearance.map(|c| c.0),
        mean_clearance_m: clearance.map(|c| c.1),
        obstacles_near_path: metrics::obstacles_near_path(&scene.obstacles, wp, r, config.near_path_m),
        obstacles_near_goal,
        kept_out: metrics::kept_out(&scene.obstacles, wp, r),
        narrowest_passage: metrics::narrowest_passage(planner.grid(), planner.field(), wp),
        route_changed_by_buffer: deviation.map(|d| d > 1.5 * buffer_m + 2.0 * res),
        deviation_from_tightest_m: deviation,
        expansions: path.search.expansions,
    }
}
