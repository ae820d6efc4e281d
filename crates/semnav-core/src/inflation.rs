//! Obstacle inflation as a threshold on the distance field, and the start and goal rules of
//! `SCENARIO.md`.
//!
//! A cell is passable for a footprint of inscribed radius `R` with a buffer of `b` cells when its centre is
//! at least `R / resolution + b + sqrt 2` cells from every blocked cell's centre. The `sqrt 2` is the
//! discretisation margin that makes the guarantee hold for the continuous path and not just cell centres:
//! any point of a segment through passable cells is within half a cell diagonal of one of their centres,
//! and any point of an obstacle is within half a cell diagonal of a blocked cell's centre (rasterization
//! marks every partly covered cell).
//!
//! An endpoint (start or goal) may lie inside the inflated zone (a dock next to a wall). Near it a cell is
//! also passable if its clearance is at least the endpoint's own and grows with the distance from the
//! endpoint: a cell `r` cells away needs `own + (r - 2) / sqrt 2` cells, capped at the threshold. So a
//! path climbs out of the zone at least as steeply as out of a right-angled corner, never gets closer to
//! an obstacle than the endpoint is, and keeps the full threshold once it is `2 + sqrt 2 x (threshold -
//! own)` cells away. The relaxation only ever asks less where the endpoint forces it: a larger buffer
//! never makes a cell passable that a smaller one refuses, so a buffer is kept or its path is
//! unreachable. (A zone of fixed shape around the endpoint, as it once was, grew with the buffer
//! until it covered the arena, and a large buffer then planned with less clearance than a small one.)

use crate::astar::Traversable;
use crate::distance::DistanceField;
use crate::grid::Cell;

/// Distance, in cells, that a path's centre line keeps from blocked cells' centres beyond the footprint
/// radius and the buffer (see the module documentation).
pub const DISCRETISATION_MARGIN_CELLS: f64 = std::f64::consts::SQRT_2;

/// The centre-to-centre distance, in cells, that passable cells keep from blocked cells.
pub fn threshold_cells(footprint_radius_m: f64, buffer_cells: u32, resolution_m: f64) -> f64 {
    footprint_radius_m / resolution_m + buffer_cells as f64 + DISCRETISATION_MARGIN_CELLS
}

/// Cells of distance from an endpoint within which its own clearance suffices.
const ESCAPE_SLACK_CELLS: f64 = 2.0;

/// Clearance, in cells, an escaping path must gain per cell of distance from its endpoint: what the
/// diagonal out of a right-angled corner gains.
const ESCAPE_CLIMB_PER_CELL: f64 = std::f64::consts::FRAC_1_SQRT_2;

/// The relaxed rule around one endpoint (see the module documentation).
#[derive(Debug, Clone, Copy)]
struct Escape {
    x: i64,
    y: i64,
    /// The endpoint's squared clearance, cells squared (at most the threshold's): the exact floor.
    own_sq: u32,
    /// Its square root, cells.
    own_cells: f64,
    threshold_cells: f64,
    /// Beyond this squared distance from the endpoint the full threshold applies.
    reach_sq: f64,
}

impl Escape {
    fn new(cell: Cell, field: &DistanceField, threshold_cells: f64, threshold_sq: u32) -> Self {
        let own_sq = field
            .dist_sq_cells(cell.y * field.width() + cell.x)
            .min(threshold_sq);
        let own_cells = f64::from(own_sq).sqrt().min(threshold_cells);
        let reach = ESCAPE_SLACK_CELLS + (threshold_cells - own_cells) / ESCAPE_CLIMB_PER_CELL;
        Escape {
            x: cell.x as i64,
            y: cell.y as i64,
            own_sq,
            own_cells,
            threshold_cells,
            reach_sq: reach * reach,
        }
    }

    fn allows(&self, x: i64, y: i64, dist_sq: u32) -> bool {
        let (dx, dy) = ((x - self.x) as f64, (y - self.y) as f64);
        let r_sq = dx * dx + dy * dy;
        if dist_sq < self.own_sq || r_sq > self.reach_sq {
            return false;
        }
        let climb = (r_sq.sqrt() - ESCAPE_SLACK_CELLS).max(0.0) * ESCAPE_CLIMB_PER_CELL;
        let needed = (self.own_cells + climb).min(self.threshold_cells);
        // The tolerance keeps a cell as clear as the endpoint passable despite the rounding of squares.
        f64::from(dist_sq) + 1e-9 >= needed * needed
    }
}

/// The grid as the planner sees it for one footprint, buffer, start and goal.
#[derive(Debug, Clone, Copy)]
pub struct InflatedMap<'a> {
    field: &'a DistanceField,
    threshold_sq: u32,
    start: Escape,
    goal: Escape,
}

impl<'a> InflatedMap<'a> {
    /// Cells at least `threshold_cells(footprint_radius_m, buffer_cells, ..)` from blocked cells are
    /// passable, and the relaxed rule applies around `start` and `goal`.
    pub fn new(
        field: &'a DistanceField,
        footprint_radius_m: f64,
        buffer_cells: u32,
        start: Cell,
        goal: Cell,
    ) -> Self {
        let t = threshold_cells(footprint_radius_m, buffer_cells, field.resolution_m());
        let threshold_sq = (t * t).ceil().min(u32::MAX as f64) as u32;
        InflatedMap {
            field,
            threshold_sq,
            start: Escape::new(start, field, t, threshold_sq),
            goal: Escape::new(goal, field, t, threshold_sq),
        }
    }
}

impl Traversable for InflatedMap<'_> {
    fn width(&self) -> usize {
        self.field.width()
    }
    fn height(&self) -> usize {
        self.field.height()
    }
    #[inline]
    fn passable(&self, index: usize) -> bool {
        let d = self.field.dist_sq_cells(index);
        if d >= self.threshold_sq {
            return true;
        }
        if d == 0 {
            return false;
        }
        let w = self.field.width();
        let (x, y) = ((index % w) as i64, (index / w) as i64);
        self.start.allows(x, y, d) || self.goal.allows(x, y, d)
    }
}

/// The buffer, in cells, that keeps a path at least `keepout_m` beyond the footprint from an
/// obstacle: the keepout rounded up to whole cells.
pub fn keepout_cells(keepout_m: f64, resolution_m: f64) -> u32 {
    (keepout_m / resolution_m - 1e-9)
        .ceil()
        .clamp(0.0, f64::from(u32::MAX)) as u32
}

/// Several inflated views of one grid at once: a cell is passable when every one lets it pass. With
/// per-obstacle keepout, the scene at the path's buffer and each group of obstacles whose keepout is
/// larger at its own; each view keeps its own guarantee and start and goal rules.
#[derive(Debug, Clone)]
pub struct AllOf<'a> {
    first: InflatedMap<'a>,
    rest: Vec<InflatedMap<'a>>,
}

impl<'a> AllOf<'a> {
    /// `first` and `rest`, which must all be of one grid's size.
    pub fn new(first: InflatedMap<'a>, rest: Vec<InflatedMap<'a>>) -> Self {
        debug_assert!(rest
            .iter()
            .all(|m| m.width() == first.width() && m.height() == first.height()));
        AllOf { first, rest }
    }
}

impl Traversable for AllOf<'_> {
    fn width(&self) -> usize {
        self.first.width()
    }
    fn height(&self) -> usize {
        self.first.height()
    }
    #[inline]
    fn passable(&self, index: usize) -> bool {
        self.first.passable(index) && self.rest.iter().all(|m| m.passable(index))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::astar::SearchArena;
    use crate::distance::Border;

    #[test]
    fn leaves_and_enters_inflated_zones_only_near_endpoints() {
        // 40 x 20 cells at 1 cm, a wall along the bottom (row 0). Start and goal 2 cells above it, well
        // inside a 5 cm footprint's zone; the path must climb out, travel clear, and come back down.
        let (w, h) = (40, 20);
        let field = DistanceField::from_blocked(w, h, 0.01, Border::Open, |i| i / w == 0);
        let start = Cell { x: 2, y: 2 };
        let goal = Cell { x: 37, y: 2 };
        let map = InflatedMap::new(&field, 0.05, 0, start, goal);
        let mut arena = SearchArena::new();
        let mut path = Vec::new();
        arena.search(&map, start, goal, &mut path).unwrap();
        let t = threshold_cells(0.05, 0, 0.01);
        for &i in &path {
            let (x, y) = ((i % w) as f64, (i / w) as f64);
            let r = (x - 2.0).hypot(y - 2.0).min((x - 37.0).hypot(y - 2.0));
            let clearance = (field.dist_sq_cells(i) as f64).sqrt();
            // Both endpoints are 2 cells from the wall; the clearance must grow as the path leaves them.
            let needed = (2.0 + (r - 2.0).max(0.0) / std::f64::consts::SQRT_2).min(t);
            assert!(
                clearance >= needed,
                "cell ({x}, {y}) is {r} cells from an endpoint with clearance {clearance} < {needed}"
            );
            assert!(
                field.dist_sq_cells(i) >= 4,
                "never closer to the wall than the endpoints"
            );
        }
        // The plain inflated grid (no relaxation) cannot even start.
        let strict = |i: usize| (field.dist_sq_cells(i) as f64).sqrt() >= t;
        assert!(!strict(2 * w + 2));
    }

    #[test]
    fn a_goal_in_a_right_angled_corner_is_reachable() {
        // Walls along the bottom and the left; the goal 2 cells from both, the start in the open.
        let (w, h) = (40, 40);
        let field = DistanceField::from_blocked(w, h, 0.01, Border::Open, |i| i / w == 0 || i % w == 0);
        let (start, goal) = (Cell { x: 30, y: 30 }, Cell { x: 2, y: 2 });
        let map = InflatedMap::new(&field, 0.05, 0, start, goal);
        let mut path = Vec::new();
        SearchArena::new().search(&map, start, goal, &mut path).unwrap();
    }

    #[test]
    fn a_large_buffer_relaxes_no_more_than_a_small_one() {
        // Regression: the zone around the endpoints grew with the buffer until it covered the arena, so
        // buffers of 30 and 40 cells planned paths that buffer 20 could not, with less clearance.
        let (w, h) = (100, 100);
        let field = DistanceField::from_blocked(w, h, 0.01, Border::Blocked, |i| {
            let (x, y) = (i % w, i / w);
            (40..50).contains(&x) && (45..55).contains(&y)
        });
        let start = Cell { x: 10, y: 50 };
        let goal = Cell { x: 75, y: 72 };
        let mut arena = SearchArena::new();
        let mut path = Vec::new();
        let mut reachable = Vec::new();
        for b in [0, 10, 20, 30, 40] {
            let map = InflatedMap::new(&field, 0.06, b, start, goal);
            reachable.push(arena.search(&map, start, goal, &mut path).is_ok());
        }
        assert_eq!(reachable, [true, true, false, false, false]);
    }

    proptest::proptest! {
        /// Every cell a buffer refuses, every larger buffer refuses too.
        #[test]
        fn passable_cells_shrink_as_the_buffer_grows(
            blocked in proptest::collection::vec(0usize..400, 1..30),
            ends in proptest::array::uniform4(0usize..20),
            b in 0u32..12,
            extra in 1u32..12,
        ) {
            let (w, h) = (20, 20);
            let field = DistanceField::from_blocked(w, h, 0.01, Border::Blocked, |i| blocked.contains(&i));
            let start = Cell { x: ends[0], y: ends[1] };
            let goal = Cell { x: ends[2], y: ends[3] };
            let small = InflatedMap::new(&field, 0.03, b, start, goal);
            let large = InflatedMap::new(&field, 0.03, b + extra, start, goal);
            for i in 0..w * h {
                proptest::prop_assert!(!large.passable(i) || small.passable(i), "cell {}", i);
            }
        }
    }
}
