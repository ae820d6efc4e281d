//! Point-to-point planning on one scene: rasterize once, compute the distance field once, then answer
//! any number of (start, goal, buffer) queries with A* on the inflated view and line-of-sight smoothing.
//! Obstacles with a keepout of their own (`Obstacle::keepout_m`) get a distance field per keepout
//! value; a path keeps the larger of its buffer and an obstacle's keepout from that obstacle.

use crate::astar::{SearchArena, SearchError, SearchStats, Traversable};
use crate::distance::{Border, DistanceField};
use crate::geometry::Point2;
use crate::grid::{Cell, CellState, OccupancyGrid};
use crate::inflation::{keepout_cells, AllOf, InflatedMap};
use crate::raster::{fill_shape, rasterize};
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
    /// Each keepout (cells) some obstacle has, with the distance field of those obstacles alone.
    keepouts: Vec<(u32, DistanceField)>,
    arena: SearchArena,
    scratch: Vec<usize>,
}

/// The keepouts of `scene`'s obstacles, in cells, each with the field of the obstacles that have it.
fn keepout_fields(scene: &Scene, like: &OccupancyGrid) -> Vec<(u32, DistanceField)> {
    let res = scene.arena.resolution_m;
    let cells_of = |k: Option<f64>| k.map_or(0, |k| keepout_cells(k, res));
    let mut values: Vec<u32> = scene
        .obstacles
        .iter()
        .map(|o| cells_of(o.keepout_m))
        .filter(|&c| c > 0)
        .collect();
    values.sort_unstable();
    values.dedup();
    values
        .into_iter()
        .map(|cells| {
            let mut grid =
                OccupancyGrid::new(like.width(), like.height(), res, like.origin_m(), CellState::Free);
            for o in scene.obstacles.iter().filter(|o| cells_of(o.keepout_m) == cells) {
                fill_shape(&mut grid, &o.shape);
            }
            (cells, DistanceField::new(&grid, Border::Open))
        })
        .collect()
}

/// The keepout layer of `scene`: a grid like its occupancy grid where a cell is occupied when it lies
/// within an obstacle's own keepout (`keepout_m`) of that obstacle, the zone the robot's footprint
/// must stay out of; free elsewhere (all free when no obstacle has a keepout). In the convention of a
/// Nav2 keepout filter mask once published (occupied 100, free 0).
pub fn keepout_mask(scene: &Scene) -> OccupancyGrid {
    let like = rasterize(scene);
    let mut mask = OccupancyGrid::new(
        like.width(),
        like.height(),
        like.resolution_m(),
        like.origin_m(),
        CellState::Free,
    );
    for (cells, field) in keepout_fields(scene, &like) {
        let within = cells.saturating_mul(cells);
        for (k, &d) in field.as_slice().iter().enumerate() {
            if d <= within {
                mask.set(k, CellState::Occupied);
            }
        }
    }
    mask
}

impl Planner {
    /// Rasterize `scene` and compute its distance field (the arena's walls are obstacles).
    pub fn new(scene: &Scene) -> Self {
        let grid = rasterize(scene);
        let keepouts = keepout_fields(scene, &grid);
        let mut planner = Self::from_grid(grid, scene.robot.footprint.inscribed_radius_m(), Border::Blocked);
        planner.keepouts = keepouts;
        planner
    }

    /// A planner on an existing grid (a map_server map, say) for a footprint of this inscribed radius.
    pub fn from_grid(grid: OccupancyGrid, footprint_radius_m: f64, border: Border) -> Self {
        let field = DistanceField::new(&grid, border);
        Planner {
            grid,
            field,
            footprint_radius_m,
            keepouts: Vec::new(),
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
    /// Whether some obstacle has a keepout of its own (of a cell or more).
    pub fn has_keepout(&self) -> bool {
        !self.keepouts.is_empty()
    }
    /// The footprint's inscribed radius the planner inflates by, metres.
    pub fn footprint_radius_m(&self) -> f64 {
        self.footprint_radius_m
    }

    /// Plan from `from` to `to` keeping the footprint plus `buffer_cells` clear of obstacles, and plus
    /// its keepout from an obstacle whose keepout is larger.
    pub fn plan(&mut self, from: Point2, to: Point2, buffer_cells: u32) -> Result<PlannedPath, PlanError> {
        let start = self.grid.cell_at(from).ok_or(PlanError::StartBlocked)?;
        let goal = self.grid.cell_at(to).ok_or(PlanError::GoalBlocked)?;
        let map = view(
            &self.field,
            &self.keepouts,
            self.footprint_radius_m,
            buffer_cells,
            (start, goal),
        );
        let mut route = Route {
            grid: &self.grid,
            arena: &mut self.arena,
            scratch: &mut self.scratch,
        };
        let (waypoints_m, search) = route.plan(&map, (start, from), (goal, to))?;
        Ok(PlannedPath {
            buffer_cells,
            waypoints_m,
            cells: self.scratch.clone(),
            search,
        })
    }
}

/// The grid as a path planned with `buffer_cells` between `ends` sees it: `field` inflated by the
/// footprint and the buffer, and each keepout larger than the buffer by its own.
fn view<'f>(
    field: &'f DistanceField,
    keepouts: &'f [(u32, DistanceField)],
    footprint_radius_m: f64,
    buffer_cells: u32,
    (start, goal): (Cell, Cell),
) -> AllOf<'f> {
    let map = InflatedMap::new(field, footprint_radius_m, buffer_cells, start, goal);
    let kept_out = keepouts
        .iter()
        .filter(|(cells, _)| *cells > buffer_cells)
        .map(|(cells, f)| InflatedMap::new(f, footprint_radius_m, *cells, start, goal))
        .collect();
    AllOf::new(map, kept_out)
}

/// What one search needs of the planner, borrowed apart from the distance fields its map borrows.
struct Route<'p> {
    grid: &'p OccupancyGrid,
    arena: &'p mut SearchArena,
    scratch: &'p mut Vec<usize>,
}

impl Route<'_> {
    /// The waypoints from `from` (in cell `start`) to `to` (in cell `goal`) on `map`, and what the
    /// search reported; the cell path is left in `scratch`.
    fn plan<T: Traversable>(
        &mut self,
        map: &T,
        (start, from): (Cell, Point2),
        (goal, to): (Cell, Point2),
    ) -> Result<(Vec<Point2>, SearchStats), PlanError> {
        let search = self
            .arena
            .search(map, start, goal, self.scratch)
            .map_err(|e| match e {
                SearchError::StartBlocked => PlanError::StartBlocked,
                SearchError::GoalBlocked => PlanError::GoalBlocked,
                SearchError::Unreachable { expansions } => PlanError::Unreachable { expansions },
            })?;
        let corners = smooth(map, self.scratch);
        // The exact start, the smoothed corners' centres, the exact goal. The inner segments passed the
        // line-of-sight check; an end segment that would not (the exact point is off its cell's centre)
        // goes through the end cell's centre instead, and that short leg stays inside the end cell.
        let grid = self.grid;
        let centre = |i: usize| grid.center_m(grid.cell(i));
        let res = grid.resolution_m();
        let origin = grid.origin_m();
        let in_cells = |p: Point2| [(p.x - origin.x) / res, (p.y - origin.y) / res];
        let mut waypoints_m = Vec::with_capacity(corners.len() + 2);
        waypoints_m.push(from);
        // Start and goal in one cell leave a single corner and no inner ones.
        let inner = corners.get(1..corners.len().saturating_sub(1)).unwrap_or(&[]);
        let first_inner = inner.first().map_or(to, |&i| centre(i));
        if !segment_clear(map, in_cells(from), in_cells(first_inner)) {
            waypoints_m.push(centre(corners[0]));
        }
        waypoints_m.extend(inner.iter().map(|&i| centre(i)));
        let last_inner = waypoints_m.last().copied().unwrap_or(from);
        if corners.len() > 1 && !segment_clear(map, in_cells(last_inner), in_cells(to)) {
            waypoints_m.push(centre(corners[corners.len() - 1]));
        }
        waypoints_m.push(to);
        waypoints_m.dedup();
        Ok((waypoints_m, search))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geometry::Shape;
    use crate::inflation::threshold_cells;
    use crate::scene::{Arena, Footprint, Obstacle, Pose2, Robot};

    fn scene(obstacles: Vec<Obstacle>, size_m: [f64; 2]) -> Scene {
        Scene {
            arena: Arena {
                size_m,
                resolution_m: 0.01,
            },
            robot: Robot {
                pose: Pose2 {
                    position: Point2::new(0.05, 0.05),
                    heading_rad: 0.0,
                },
                footprint: Footprint::Circle { radius_m: 0.02 },
            },
            obstacles,
            goals: Vec::new(),
        }
    }

    fn square(id: &str, x: f64, y: f64, side: f64, keepout_m: Option<f64>) -> Obstacle {
        Obstacle {
            id: id.into(),
            shape: Shape::Rect {
                center: Point2::new(x, y),
                size: [side, side],
                angle_rad: 0.0,
            },
            label: None,
            keepout_m,
        }
    }

    proptest::proptest! {
        /// Away from the endpoints' relaxation, a cell is passable exactly when its centre is far enough
        /// from every cell of every obstacle (the footprint, the larger of the buffer and the obstacle's
        /// keepout, and the margin) and from the arena's walls (the footprint and the buffer).
        #[test]
        fn each_obstacle_keeps_the_larger_of_the_buffer_and_its_keepout_as_brute_force_finds(
            boxes in proptest::collection::vec((0.02f64..0.28, 0.02f64..0.28, 0.02f64..0.05, 0usize..3), 1..5),
            buffer_cells in 0u32..4,
            ends in proptest::array::uniform4(0usize..30),
        ) {
            let keepouts = [None, Some(0.03), Some(0.055)];
            let obstacles: Vec<Obstacle> = boxes
                .iter()
                .enumerate()
                .map(|(i, &(x, y, side, k))| square(&format!("o{i}"), x, y, side, keepouts[k]))
                .collect();
            let s = scene(obstacles, [0.30, 0.30]);
            let planner = Planner::new(&s);
            let (w, h) = (planner.grid.width(), planner.grid.height());
            let cells_of = |o: &Obstacle| {
                let mut g = OccupancyGrid::new(w, h, 0.01, Point2::default(), CellState::Free);
                fill_shape(&mut g, &o.shape);
                (0..w * h).filter(|&i| g.cells()[i] != CellState::Free).collect::<Vec<_>>()
            };
            let occupied: Vec<(Vec<usize>, f64)> = s
                .obstacles
                .iter()
                .map(|o| {
                    let k = o.keepout_m.map_or(0, |k| keepout_cells(k, 0.01)).max(buffer_cells);
                    (cells_of(o), threshold_cells(0.02, k, 0.01))
                })
                .collect();
            let wall = threshold_cells(0.02, buffer_cells, 0.01);
            let brute = |i: usize| {
                let (x, y) = ((i % w) as f64, (i / w) as f64);
                let to_wall = (x + 1.0).min(y + 1.0).min(w as f64 - x).min(h as f64 - y);
                to_wall >= wall
                    && occupied.iter().all(|(cells, t)| {
                        cells.iter().all(|&q| {
                            let (qx, qy) = ((q % w) as f64, (q / w) as f64);
                            (x - qx).hypot(y - qy) + 1e-9 >= *t
                        })
                    })
            };
            // Endpoints that the strict rule passes need no relaxation, so the rule is all there is:
            // the first and the last such cell from two random places.
            let passing = |from: usize| (0..w * h).map(|k| (from + k) % (w * h)).find(|&i| brute(i));
            let (Some(a), Some(b)) = (passing(ends[0] * w + ends[1]), passing(ends[2] * w + ends[3])) else {
                return Ok(());
            };
            let start = Cell { x: a % w, y: a / w };
            let goal = Cell { x: b % w, y: b / w };
            let map = view(&planner.field, &planner.keepouts, 0.02, buffer_cells, (start, goal));
            for i in 0..w * h {
                proptest::prop_assert_eq!(map.passable(i), brute(i), "cell {}", i);
            }
        }
    }

    /// The continuous clearance of `path` from `o`'s outline, beyond the footprint.
    fn clearance_m(path: &PlannedPath, o: &Obstacle) -> f64 {
        path.waypoints_m
            .windows(2)
            .map(|w| o.shape.distance_to_segment(w[0], w[1]))
            .fold(f64::INFINITY, f64::min)
            - 0.02
    }

    fn rect(id: &str, min: [f64; 2], max: [f64; 2]) -> Obstacle {
        Obstacle {
            id: id.into(),
            shape: Shape::Rect {
                center: Point2::new(0.5 * (min[0] + max[0]), 0.5 * (min[1] + max[1])),
                size: [max[0] - min[0], max[1] - min[1]],
                angle_rad: 0.0,
            },
            label: None,
            keepout_m: None,
        }
    }

    #[test]
    fn a_kept_out_obstacle_gets_its_distance_and_a_door_between_others_stays_open() {
        // A 1 m x 0.6 m room split at x = 0.5 by a wall of two boxes with a 9 cm door; a hazard with a
        // 15 cm keepout on the direct line from the start to the door. Buffer 0: the path goes round the
        // hazard at 15 cm and through the door. Without the keepout it passes the hazard close by; a
        // global buffer of 15 cm closes the door.
        let hazard = Obstacle {
            keepout_m: Some(0.15),
            ..square("hazard", 0.25, 0.40, 0.04, None)
        };
        let wall = [
            rect("lower", [0.48, 0.0], [0.52, 0.22]),
            rect("upper", [0.48, 0.31], [0.52, 0.6]),
        ];
        let mut obstacles = vec![hazard.clone()];
        obstacles.extend(wall.iter().cloned());
        let (from, to) = (Point2::new(0.05, 0.5), Point2::new(0.95, 0.5));
        let plan = |obstacles: &[Obstacle], buffer| {
            Planner::new(&scene(obstacles.to_vec(), [1.0, 0.6])).plan(from, to, buffer)
        };
        let kept = plan(&obstacles, 0).unwrap();
        assert!(
            clearance_m(&kept, &hazard) >= 0.15,
            "{}",
            clearance_m(&kept, &hazard)
        );
        for w in &wall {
            assert!(clearance_m(&kept, w) >= 0.0);
        }
        obstacles[0].keepout_m = None;
        let plain = plan(&obstacles, 0).unwrap();
        assert!(
            clearance_m(&plain, &hazard) < 0.10,
            "{}",
            clearance_m(&plain, &hazard)
        );
        assert!(plain.waypoints_m.len() >= 2 && kept.search.expansions > 0);
        assert!(
            plan(&obstacles, 15).is_err(),
            "the door is closed to a 15 cm buffer"
        );
    }

    #[test]
    fn the_keepout_mask_covers_each_kept_out_obstacle_and_its_distance_only() {
        let hazard = Obstacle {
            keepout_m: Some(0.10),
            ..square("hazard", 0.30, 0.30, 0.04, None)
        };
        let plain = square("box", 0.75, 0.30, 0.04, None);
        let s = scene(vec![hazard.clone(), plain.clone()], [1.0, 0.6]);
        let mask = keepout_mask(&s);
        let grid = rasterize(&s);
        assert_eq!((mask.width(), mask.height()), (grid.width(), grid.height()));
        for k in 0..mask.cells().len() {
            let c = mask.center_m(Cell {
                x: k % mask.width(),
                y: k / mask.width(),
            });
            let (to_hazard, to_box) = (
                hazard.shape.distance_to_point(c),
                plain.shape.distance_to_point(c),
            );
            if to_hazard < 0.09 {
                assert_eq!(mask.cells()[k], CellState::Occupied, "{c:?}");
            }
            if to_hazard > 0.12 {
                assert_eq!(mask.cells()[k], CellState::Free, "{c:?}: the box has no keepout");
            }
            if to_box < 0.01 {
                assert_eq!(mask.cells()[k], CellState::Free, "{c:?}");
            }
        }
        let none = scene(vec![plain], [1.0, 0.6]);
        assert!(keepout_mask(&none).cells().iter().all(|&c| c == CellState::Free));
    }
}
