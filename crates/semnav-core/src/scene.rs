//! The scenario model: the world (arena, robot, obstacles, goals), what the robot is told (context and
//! mission stages) and the planner settings. Metres and radians, world frame (see `SCENARIO.md`).
//!
//! These are validated values: the file format in [`crate::scenario`] is the only way in from text, and it
//! rejects anything that does not satisfy the invariants documented here.

use crate::geometry::{Point2, Shape};

/// The robot's outline, used for collision checks; the planner inflates obstacles by its inscribed radius.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Footprint {
    /// A disc of the given radius.
    Circle {
        /// Radius, metres.
        radius_m: f64,
    },
    /// A rectangle, length along the robot's heading.
    Rect {
        /// Length along the heading, metres.
        length_m: f64,
        /// Width across the heading, metres.
        width_m: f64,
    },
}

impl Footprint {
    /// Radius of the largest disc inside the footprint, centred on the robot: what the planner inflates by.
    pub fn inscribed_radius_m(&self) -> f64 {
        match *self {
            Footprint::Circle { radius_m } => radius_m,
            Footprint::Rect { length_m, width_m } => length_m.min(width_m) / 2.0,
        }
    }

    /// Radius of the smallest disc around the footprint, centred on the robot.
    pub fn circumscribed_radius_m(&self) -> f64 {
        match *self {
            Footprint::Circle { radius_m } => radius_m,
            Footprint::Rect { length_m, width_m } => length_m.hypot(width_m) / 2.0,
        }
    }
}

/// A robot pose in the world frame.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Pose2 {
    /// Position, metres.
    pub position: Point2,
    /// Heading, radians; 0 is +x, counter-clockwise positive.
    pub heading_rad: f64,
}

/// The robot: where it starts and its outline.
#[derive(Debug, Clone, PartialEq)]
pub struct Robot {
    /// Start pose.
    pub pose: Pose2,
    /// Outline.
    pub footprint: Footprint,
}

/// The rectangular arena; its lower-left corner is the world origin.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Arena {
    /// Width along x and height along y, metres (both positive).
    pub size_m: [f64; 2],
    /// Grid cell size, metres (positive).
    pub resolution_m: f64,
}

impl Arena {
    /// Whether `p` lies inside the arena (edges included).
    pub fn contains(&self, p: Point2) -> bool {
        p.x >= 0.0 && p.y >= 0.0 && p.x <= self.size_m[0] && p.y <= self.size_m[1]
    }
    /// Grid columns and rows at the arena's resolution (partial cells at the far edges count).
    pub fn grid_dims(&self) -> (usize, usize) {
        let cols = (self.size_m[0] / self.resolution_m - 1e-9).ceil().max(1.0);
        let rows = (self.size_m[1] / self.resolution_m - 1e-9).ceil().max(1.0);
        (cols as usize, rows as usize)
    }
}

/// An obstacle: a unique id, one shape, and what it is if anyone knows.
#[derive(Debug, Clone, PartialEq)]
pub struct Obstacle {
    /// Unique among the scene's obstacles.
    pub id: String,
    /// Outline in the world frame.
    pub shape: Shape,
    /// What it is, as perception or an operator knows it ("toxic spill").
    pub label: Option<String>,
    /// How far beyond the footprint every path stays from it, metres, whatever buffer the path is
    /// planned with (a hot stove, a sleeping dog); `None`: the buffer's distance, as for any obstacle.
    pub keepout_m: Option<f64>,
}

/// A place the robot may be sent to.
#[derive(Debug, Clone, PartialEq)]
pub struct Goal {
    /// Unique among the scene's goals.
    pub id: String,
    /// Position, metres.
    pub position: Point2,
    /// What it is ("charging dock").
    pub label: Option<String>,
}

/// The physical world: what the planner sees.
#[derive(Debug, Clone, PartialEq)]
pub struct Scene {
    /// The arena.
    pub arena: Arena,
    /// The robot.
    pub robot: Robot,
    /// Obstacles, ids unique.
    pub obstacles: Vec<Obstacle>,
    /// Goals, ids unique.
    pub goals: Vec<Goal>,
}

impl Scene {
    /// The goal with this id.
    pub fn goal(&self, id: &str) -> Option<&Goal> {
        self.goals.iter().find(|g| g.id == id)
    }
    /// The obstacle with this id.
    pub fn obstacle(&self, id: &str) -> Option<&Obstacle> {
        self.obstacles.iter().find(|o| o.id == id)
    }
}

/// Keep-away requirement of a stage, for scoring.
#[derive(Debug, Clone, PartialEq)]
pub struct Avoid {
    /// Obstacle ids to keep away from.
    pub obstacles: Vec<String>,
    /// Minimum distance from their edges, metres.
    pub min_distance_m: f64,
}

/// What a correct run of a stage does. Evaluation only: never shown to a reasoner.
#[derive(Debug, Clone, PartialEq)]
pub struct Expect {
    /// The goal the stage must reach.
    pub goal: String,
    /// The right buffer, scored separately.
    pub buffer_cells: Option<u32>,
    /// Obstacles to keep away from.
    pub avoid: Option<Avoid>,
}

/// One stage of a mission: one decision and one leg.
#[derive(Debug, Clone, PartialEq)]
pub struct Stage {
    /// What the robot is told.
    pub instruction: String,
    /// Scoring information.
    pub expect: Option<Expect>,
}

/// Planner settings; defaults apply where a scenario gives none.
#[derive(Debug, Clone, PartialEq)]
pub struct PlannerConfig {
    /// The buffers (cells beyond the footprint) a reasoner may choose from; non-empty, ascending, unique.
    pub buffers_cells: Vec<u32>,
    /// A goal is reached when the robot's centre is this close, metres.
    pub goal_tolerance_m: f64,
    /// Obstacles whose edge is within this distance of the footprint along a path are listed, metres.
    pub near_path_m: f64,
    /// Obstacles whose edge is within this distance of a goal are listed and described, metres.
    pub near_goal_m: f64,
    /// A heading change larger than this between path segments counts as a turn, degrees.
    pub turn_threshold_deg: f64,
}

impl Default for PlannerConfig {
    fn default() -> Self {
        PlannerConfig {
            buffers_cells: vec![0, 10],
            goal_tolerance_m: 0.05,
            near_path_m: 0.10,
            near_goal_m: 0.20,
            turn_threshold_deg: 15.0,
        }
    }
}

/// A whole scenario file, validated.
#[derive(Debug, Clone, PartialEq)]
pub struct Scenario {
    /// Name; the file name when the file gives none.
    pub name: String,
    /// The world.
    pub scene: Scene,
    /// Free text for the reasoner: what the robot knows.
    pub context: Option<String>,
    /// Ordered stages.
    pub mission: Vec<Stage>,
    /// Planner settings, defaults filled in.
    pub planner: PlannerConfig,
}
