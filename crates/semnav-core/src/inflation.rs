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
//! An endpoint (start or goal) may lie inside the inflated zone: near it (within the inflation radius plus
//! two cells) a cell is also passable if it is at least as far from obstacles as the endpoint itself, so a
//! path can leave or enter the zone without ever getting closer to an obstacle than the endpoint is.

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

#[derive(Debug, Clone, Copy)]
struct Escape {
    x: i64,
    y: i64,
    radius_sq: i64,
    min_dist_sq: u32,
}

impl Escape {
    fn new(cell: Cell, field: &DistanceField, threshold_cells: f64, threshold_sq: u32) -> Self {
        let own = field.dist_sq_cells(cell.y * field.width() + cell.x);
        let radius = threshold_cells.ceil() as i64 + 2;
        Escape {
            x: cell.x as i64,
            y: cell.y as i64,
            radius_sq: radius * radius,
            min_dist_sq: own.min(threshold_sq),
        }
    }

    fn allows(&self, x: i64, y: i64, dist_sq: u32) -> bool {
        let (dx, dy) = (x - self.x, y - self.y);
        dist_sq >= self.min_dist_sq && dx * dx + dy * dy <= self.radius_sq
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
        let radius = t.ceil() + 2.0;
        for &i in &path {
            let (x, y) = ((i % w) as f64, (i / w) as f64);
            let near = (x - 2.0).hypot(y - 2.0) <= radius || (x - 37.0).hypot(y - 2.0) <= radius;
            let clear = (field.dist_sq_cells(i) as f64).sqrt() >= t;
            assert!(
                near || clear,
                "cell ({x}, {y}) is inflated and far from both endpoints"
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
}
