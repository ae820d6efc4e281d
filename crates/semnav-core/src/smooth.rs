//! Line-of-sight smoothing of a cell path into waypoints.
//!
//! A segment between two cell centres is accepted only if every cell it touches (its supercover: both
//! cells where it passes exactly through a corner) is passable on the same map the search used, so the
//! smoothed path keeps the footprint's and the buffer's clearance wherever the cell path did.
//! Candidates for waypoints are the cell path's corners (where its direction changes), so long straight
//! runs cost one check, not one per cell.

use crate::astar::Traversable;
use crate::grid::Cell;

/// Whether the segment between the centres of `a` and `b` touches only passable cells.
pub fn line_of_sight<T: Traversable>(map: &T, a: Cell, b: Cell) -> bool {
    let w = map.width();
    let passable = |x: i64, y: i64| map.passable(y as usize * w + x as usize);
    let (x0, y0, x1, y1) = (a.x as i64, a.y as i64, b.x as i64, b.y as i64);
    let (nx, ny) = ((x1 - x0).abs(), (y1 - y0).abs());
    let (sx, sy) = ((x1 - x0).signum(), (y1 - y0).signum());
    let (mut x, mut y) = (x0, y0);
    if !passable(x, y) {
        return false;
    }
    let (mut ix, mut iy) = (0i64, 0i64);
    while ix < nx || iy < ny {
        let decision = (1 + 2 * ix) * ny - (1 + 2 * iy) * nx;
        if decision == 0 {
            // Exactly through a corner: both side cells are touched.
            if !passable(x + sx, y) || !passable(x, y + sy) {
                return false;
            }
            x += sx;
            y += sy;
            ix += 1;
            iy += 1;
        } else if decision < 0 {
            x += sx;
            ix += 1;
        } else {
            y += sy;
            iy += 1;
        }
        if !passable(x, y) {
            return false;
        }
    }
    true
}

/// Waypoints (row-major indices, first and last included) of the cell `path` after line-of-sight
/// shortcuts on `map`.
pub fn smooth<T: Traversable>(map: &T, path: &[usize]) -> Vec<usize> {
    let w = map.width();
    let cell = |i: usize| Cell { x: i % w, y: i / w };
    if path.len() <= 2 {
        return path.to_vec();
    }
    // The cell path's corners: where the step direction changes.
    let mut corners = vec![path[0]];
    for k in 1..path.len() - 1 {
        let (a, b, c) = (path[k - 1] as i64, path[k] as i64, path[k + 1] as i64);
        if b - a != c - b {
            corners.push(path[k]);
        }
    }
    corners.push(path[path.len() - 1]);

    let mut out = vec![corners[0]];
    let mut anchor = 0;
    let mut next = 1;
    while next < corners.len() {
        // Extend as far as the anchor still sees; the corner after the last visible one is not tried.
        let mut reach = next;
        while reach + 1 < corners.len() && line_of_sight(map, cell(corners[anchor]), cell(corners[reach + 1]))
        {
            reach += 1;
        }
        out.push(corners[reach]);
        anchor = reach;
        next = reach + 1;
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geometry::Point2;
    use crate::grid::{CellState, OccupancyGrid};

    fn grid(rows: &[&str]) -> OccupancyGrid {
        let h = rows.len();
        let w = rows[0].len();
        let mut cells = Vec::new();
        for r in rows.iter().rev() {
            cells.extend(r.chars().map(|c| {
                if c == '#' {
                    CellState::Occupied
                } else {
                    CellState::Free
                }
            }));
        }
        OccupancyGrid::from_cells(w, h, 1.0, Point2::default(), cells).unwrap()
    }

    #[test]
    fn corner_touch_blocks_sight() {
        let g = grid(&["..", "#."]);
        // (0,1) to (1,0): passes exactly through the corner shared with the blocked (0,0).
        assert!(!line_of_sight(&g, Cell { x: 0, y: 1 }, Cell { x: 1, y: 0 }));
        let open = grid(&["..", ".."]);
        assert!(line_of_sight(&open, Cell { x: 0, y: 1 }, Cell { x: 1, y: 0 }));
    }

    #[test]
    fn smoothing_shortcuts_but_not_through_walls() {
        let g = grid(&[".....", ".###.", "....."]);
        // Around the wall's bottom: (0,2) -> (0,0) -> (4,0) -> (4,2) as cells.
        let w = 5;
        let path: Vec<usize> = [
            (0, 2),
            (0, 1),
            (0, 0),
            (1, 0),
            (2, 0),
            (3, 0),
            (4, 0),
            (4, 1),
            (4, 2),
        ]
        .iter()
        .map(|&(x, y)| y * w + x)
        .collect();
        let s = smooth(&g, &path);
        assert_eq!(s.first(), path.first());
        assert_eq!(s.last(), path.last());
        for pair in s.windows(2) {
            assert!(line_of_sight(
                &g,
                Cell {
                    x: pair[0] % w,
                    y: pair[0] / w
                },
                Cell {
                    x: pair[1] % w,
                    y: pair[1] / w
                }
            ));
        }
        assert!(s.len() < path.len());
    }
}
