//! Point-to-point planning on one scene: rasterize once, compute the distance field once, then answer
//! any number of (start, goal, buffer) queries with A* on the inflated view and line-of-sight smoothing.

use crate::astar::{SearchArena, SearchError, SearchStats};
use crate::distance::{Border, DistanceField};
use crate::geometry::Point2;
use crate::grid::OccupancyGrid;
use crate::inflation::InflatedMap;
use crate::raster::rasterize;
use crate::scene::Scene;
use crate::smooth::{segment_clear, smooth};

/// Why a point-to-point plan failed.
#[derive(Debug, Clone, Copy, PartialEq, Eq, thiserror::Error)]
pub enum PlanError {
    /// The start is outside the grid or inside an obstacle.
    #[error("the start is outside the arena or inside an obstacle")]
    StartBlocked,
    /// The goal is outside the grid or inside an obstacle.
    #[error("the goal is outside the arena or inside an obstacle")]
    GoalBlocked,
    /// No path keeps the footprint and buffer clear of obstacles.
    #[error("no path keeps the footprint and buffer clear ({expansions} cells searched)")]
    Unreachable {
        /// Cells expanded before giving up.
        expansions: usize,
    },
}

impl PlanError {
    /// A short machine-readable name: `start_blocked`, `goal_blocked` or `unreachable`.
    pub fn code(&self) -> &'static str {
        match self {
            PlanError::StartBlocked => "start_blocked",
            PlanError::GoalBlocked => "goal_blocked",
            PlanError::Unreachable { .. } => "unreachable",
        }
    }
}

/// A planned path.
#[derive(Debug, Clone, PartialEq)]
pub struct PlannedPath {
    /// The buffer it was planned with, cells.
    pub buffer_cells: u32,
    /// Waypoints in the world frame: the exact start, the centres of the smoothed path's corner cells,
    /// the exact goal.
    pub waypoints_m: Vec<Point2>,
    /// The A* cell path, row-major indices from start to goal.
    pub cells: Vec<usize>,
    /// What the search reported.
    pub search: SearchStats,
}

/// The planner of one scene.
#[derive(Debug)]
pub struct Planner {
    grid: OccupancyGrid,
    field: DistanceField,
    footprint_radius_m: f64,
    arena: SearchArena,
    scratch: Vec<usize>,
}

impl Planner {
    /// Rasterize `scene` and compute its distance field (the arena's walls are obstacles).
    pub fn new(scene: &Scene) -> Self {
        let grid = rasterize(scene);
        Self::from_grid(grid, scene.robot.footprint.inscribed_radius_m(), Border::Blocked)
    }

    /// A planner on an existing grid (a map_server map, say) for a footprint of this inscribed radius.
    pub fn from_grid(grid: OccupancyGrid, footprint_radius_m: f64, border: Border) -> Self {
        let field = DistanceField::new(&grid, border);
        Planner {
            grid,
            field,
            footprint_radius_m,
            arena: SearchArena::new(),
            scratch: Vec::new(),
        }
    }

    /// The occupancy grid.
    pub fn grid(&self) -> &OccupancyGrid {
        &self.grid
    }
    /// The distance field.
    pub fn field(&self) -> &DistanceField {
        &self.field
    }
    /// The footprint's inscribed radius the planner inflates by, metres.
    pub fn footprint_radius_m(&self) -> f64 {
        self.footprint_radius_m
    }

    /// Plan from `from` to `to` keeping the footprint plus `buffer_cells` clear of obstacles.
    pub fn plan(&mut self, from: Point2, to: Point2, buffer_cells: u32) -> Result<PlannedPath, PlanError> {
        let start = self.grid.cell_at(from).ok_or(PlanError::StartBlocked)?;
        let goal = self.grid.cell_at(to).ok_or(PlanError::GoalBlocked)?;
        let map = InflatedMap::new(&self.field, self.footprint_radius_m, buffer_cells, start, goal);
        let search = self
            .arena
            .search(&map, start, goal, &mut self.scratch)
            .map_err(|e| match e {
                SearchError::StartBlocked => PlanError::StartBlocked,
                SearchError::GoalBlocked => PlanError::GoalBlocked,
                SearchError::Unreachable { expansions } => PlanError::Unreachable { expansions },
            })?;
        let corners = smooth(&map, &self.scratch);
        // The exact start, the smoothed corners' centres, the exact goal. The inner segments passed the
        // line-of-sight check; an end segment that would not (the exact point is off its cell's centre)
        // goes through the end cell's centre instead, and that short leg stays inside the end cell.
        let centre = |i: usize| self.grid.center_m(self.grid.cell(i));
        let res = self.grid.resolution_m();
        let origin = self.grid.origin_m();
        let in_cells = |p: Point2| [(p.x - origin.x) / res, (p.y - origin.y) / res];
        let mut waypoints_m = Vec::with_capacity(corners.len() + 2);
        waypoints_m.push(from);
        // Start and goal in one cell leave a single corner and no inner ones.
        let inner = corners.get(1..corners.len().saturating_sub(1)).unwrap_or(&[]);
        let first_inner = inner.first().map_or(to, |&i| centre(i));
        if !segment_clear(&map, in_cells(from), in_cells(first_inner)) {
            waypoints_m.push(centre(corners[0]));
        }
        waypoints_m.extend(inner.iter().map(|&i| centre(i)));
        let last_inner = waypoints_m.last().copied().unwrap_or(from);
        if corners.len() > 1 && !segment_clear(&map, in_cells(last_inner), in_cells(to)) {
            waypoints_m.push(centre(corners[corners.len() - 1]));
        }
        waypoints_m.push(to);
        waypoints_m.dedup();
        Ok(PlannedPath {
            buffer_cells,
            waypoints_m,
            cells: self.scratch.clone(),
            search,
        })
    }
}
