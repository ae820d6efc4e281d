//! Line-of-sight smoothing of a cell path into waypoints.
//!
//! A segment between two cell centres is accepted only if every cell it touches (its supercover: both
//! cells where it passes exactly through a corner) is passable on the same map the search used, so the
//! smoothed path keeps the footprint's and the buffer's clearance wherever the cell path did.
//! The search for shortcuts visits the cell path's corners (where its direction changes) and bisects the
//! straight runs between them, so long straight runs cost a few checks, not one per cell.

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

/// Whether the segment from `a` to `b`, given in cell units (cell (x, y) spans `[x, x + 1) x [y, y + 1)`),
/// touches only passable cells; where it passes exactly through a corner, both side cells count.
/// (Amanatides and Woo's traversal.) Points outside the grid are not passable.
pub fn segment_clear<T: Traversable>(map: &T, a: [f64; 2], b: [f64; 2]) -> bool {
    let (w, h) = (map.width() as i64, map.height() as i64);
    let passable = |x: i64, y: i64| x >= 0 && y >= 0 && x < w && y < h && map.passable((y * w + x) as usize);
    let (mut x, mut y) = (a[0].floor() as i64, a[1].floor() as i64);
    let (end_x, end_y) = (b[0].floor() as i64, b[1].floor() as i64);
    let (dx, dy) = (b[0] - a[0], b[1] - a[1]);
    let (step_x, step_y) = (dx.signum() as i64, dy.signum() as i64);
    let first_boundary = |p: f64, cell: i64, d: f64| {
        if d > 0.0 {
            (cell as f64 + 1.0 - p) / d
        } else if d < 0.0 {
            (cell as f64 - p) / d
        } else {
            f64::INFINITY
        }
    };
    let (mut t_x, mut t_y) = (first_boundary(a[0], x, dx), first_boundary(a[1], y, dy));
    let (dt_x, dt_y) = (1.0 / dx.abs(), 1.0 / dy.abs());
    if !passable(x, y) {
        return false;
    }
    while (x, y) != (end_x, end_y) && t_x.min(t_y) <= 1.0 {
        if (t_x - t_y).abs() < 1e-12 {
            if !passable(x + step_x, y) || !passable(x, y + step_y) {
                return false;
            }
            x += step_x;
            y += step_y;
            t_x += dt_x;
            t_y += dt_y;
        } else if t_x < t_y {
            x += step_x;
            t_x += dt_x;
        } else {
            y += step_y;
            t_y += dt_y;
        }
        if !passable(x, y) {
            return false;
        }
    }
    true
}

/// Waypoints (row-major indices, first and last included) of the cell `path` after line-of-sight
/// shortcuts on `map`.
///
/// From each waypoint, the farthest corner of the cell path still in sight is found; then, on the
/// straight run toward the first corner out of sight, a bisection finds the farthest cell still in sight,
/// which becomes the next waypoint. Every accepted segment has passed [`line_of_sight`].
pub fn smooth<T: Traversable>(map: &T, path: &[usize]) -> Vec<usize> {
    let n = path.len();
    if n <= 2 {
        return path.to_vec();
    }
    let w = map.width();
    let cell = |i: usize| Cell { x: i % w, y: i / w };
    let visible = |a: usize, b: usize| line_of_sight(map, cell(path[a]), cell(path[b]));
    // Positions in `path` of its corners (where the step changes), with both ends.
    let corners: Vec<usize> = std::iter::once(0)
        .chain(
            (1..n - 1)
                .filter(|&k| path[k] as i64 - path[k - 1] as i64 != path[k + 1] as i64 - path[k] as i64),
        )
        .chain(std::iter::once(n - 1))
        .collect();
    let mut out = vec![path[0]];
    let mut anchor = 0;
    while anchor < n - 1 {
        // The next corner lies on the same straight run as the anchor, so it is always in sight.
        let mut next = corners.partition_point(|&p| p <= anchor);
        while next + 1 < corners.len() && visible(anchor, corners[next + 1]) {
            next += 1;
        }
        let mut best = corners[next];
        if let Some(&hidden) = corners.get(next + 1) {
            let (mut seen, mut unseen) = (best, hidden);
            while unseen - seen > 1 {
                let mid = (seen + unseen) / 2;
                if visible(anchor, mid) {
                    seen = mid;
                } else {
                    unseen = mid;
                }
            }
            best = seen;
        }
        out.push(path[best]);
        anchor = best;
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
    fn real_segments_check_every_touched_cell() {
        let g = grid(&["...", ".#.", "..."]);
        assert!(
            !segment_clear(&g, [0.2, 0.5], [2.8, 2.5]),
            "crosses the centre cell"
        );
        assert!(
            segment_clear(&g, [0.2, 0.5], [0.8, 2.5]),
            "stays in the left column"
        );
        assert!(
            !segment_clear(&g, [0.5, 0.5], [2.5, 2.5]),
            "exactly through the blocked cell's corners"
        );
        assert!(
            !segment_clear(&g, [0.5, 2.5], [1.5, 1.5]),
            "ends in the blocked cell"
        );
        let open = grid(&["...", "...", "..."]);
        assert!(segment_clear(&open, [0.5, 0.5], [2.5, 2.5]));
        assert!(!segment_clear(&open, [0.5, 0.5], [3.5, 0.5]), "leaves the grid");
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
