//! Rasterization of a scene into an occupancy grid at the arena's resolution.
//!
//! A cell is occupied when any obstacle covers part of its interior (touching its edge only does not
//! count), so the grid always contains every obstacle. Where the arena's size is not a whole number of
//! cells, the partial cells along the far edges reach outside the arena and are occupied too.

use crate::geometry::{point_in_polygon, segment_meets_open_box, Point2, Shape};
use crate::grid::{CellState, OccupancyGrid};
use crate::scene::Scene;

/// The scene's occupancy grid; the world origin is the grid's origin.
pub fn rasterize(scene: &Scene) -> OccupancyGrid {
    let arena = scene.arena;
    let res = arena.resolution_m;
    let (cols, rows) = arena.grid_dims();
    let mut grid = OccupancyGrid::new(cols, rows, res, Point2::default(), CellState::Free);
    for obstacle in &scene.obstacles {
        fill_shape(&mut grid, &obstacle.shape);
    }
    // Partial cells beyond the arena's far edges.
    let overhang = 1e-9 * res;
    if cols as f64 * res > arena.size_m[0] + overhang {
        for y in 0..rows {
            grid.set(y * cols + cols - 1, CellState::Occupied);
        }
    }
    if rows as f64 * res > arena.size_m[1] + overhang {
        for x in 0..cols {
            grid.set((rows - 1) * cols + x, CellState::Occupied);
        }
    }
    grid
}

/// Mark every cell whose interior `shape` meets.
pub fn fill_shape(grid: &mut OccupancyGrid, shape: &Shape) {
    let res = grid.resolution_m();
    let origin = grid.origin_m();
    let bb = shape.aabb();
    let to_cell = |v: f64, o: f64| ((v - o) / res).floor();
    let x0 = to_cell(bb.min.x, origin.x).max(0.0) as usize;
    let y0 = to_cell(bb.min.y, origin.y).max(0.0) as usize;
    let x1 = to_cell(bb.max.x, origin.x).min(grid.width() as f64 - 1.0);
    let y1 = to_cell(bb.max.y, origin.y).min(grid.height() as f64 - 1.0);
    if x1 < 0.0 || y1 < 0.0 {
        return;
    }
    let (x1, y1) = (x1 as usize, y1 as usize);
    let vertices = shape.vertices();
    for y in y0..=y1 {
        for x in x0..=x1 {
            let min = Point2::new(origin.x + x as f64 * res, origin.y + y as f64 * res);
            let max = Point2::new(min.x + res, min.y + res);
            let covered = match shape {
                Shape::Circle { center, radius_m } => {
                    let nearest = Point2::new(center.x.clamp(min.x, max.x), center.y.clamp(min.y, max.y));
                    nearest.distance(*center) < *radius_m
                }
                _ => polygon_meets_open_box(&vertices, min, max),
            };
            if covered {
                grid.set(y * grid.width() + x, CellState::Occupied);
            }
        }
    }
}

fn polygon_meets_open_box(vertices: &[Point2], min: Point2, max: Point2) -> bool {
    let centre = Point2::new((min.x + max.x) / 2.0, (min.y + max.y) / 2.0);
    if point_in_polygon(centre, vertices) {
        return true;
    }
    let n = vertices.len();
    (0..n).any(|i| segment_meets_open_box(vertices[i], vertices[(i + 1) % n], min, max))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::scene::{Arena, Footprint, Obstacle, Pose2, Robot};

    fn scene(size: f64, res: f64, shapes: Vec<Shape>) -> Scene {
        Scene {
            arena: Arena {
                size_m: [size, size],
                resolution_m: res,
            },
            robot: Robot {
                pose: Pose2 {
                    position: Point2::new(0.05, 0.05),
                    heading_rad: 0.0,
                },
                footprint: Footprint::Circle { radius_m: 0.01 },
            },
            obstacles: shapes
                .into_iter()
                .enumerate()
                .map(|(i, shape)| Obstacle {
                    id: format!("o{i}"),
                    shape,
                    label: None,
                    keepout_m: None,
                })
                .collect(),
            goals: vec![],
        }
    }

    fn occupied(g: &OccupancyGrid) -> Vec<(usize, usize)> {
        (0..g.cells().len())
            .filter(|&i| !g.is_free(i))
            .map(|i| (i % g.width(), i / g.width()))
            .collect()
    }

    /// The cells (x, y) that `shape` alone blocks in a 1 m arena of 0.1 m cells.
    fn blocked_by(shape: Shape) -> Vec<(usize, usize)> {
        occupied(&rasterize(&scene(1.0, 0.1, vec![shape])))
    }

    #[test]
    fn aligned_rect_covers_exactly_its_cells() {
        // A 0.2 x 0.1 rect from (0.3, 0.4) to (0.5, 0.5) on a 0.1 grid: cells x 3..=4, y 4; edges touch only.
        let rect = Shape::Rect {
            center: Point2::new(0.4, 0.45),
            size: [0.2, 0.1],
            angle_rad: 0.0,
        };
        assert_eq!(blocked_by(rect), vec![(3, 4), (4, 4)]);
    }

    #[test]
    fn partly_covered_cells_count() {
        let dot = Shape::Circle {
            center: Point2::new(0.5, 0.5),
            radius_m: 0.01,
        };
        // A tiny disc on a grid vertex touches the four cells around it.
        assert_eq!(blocked_by(dot), vec![(4, 4), (5, 4), (4, 5), (5, 5)]);
        let thin = Shape::Rect {
            center: Point2::new(0.55, 0.5),
            size: [0.001, 0.3],
            angle_rad: 0.0,
        };
        assert_eq!(blocked_by(thin).len(), 4, "a 1 mm bar still blocks");
    }

    #[test]
    fn rotated_rect_and_polygon() {
        let diamond = Shape::Rect {
            center: Point2::new(0.55, 0.55),
            size: [0.1, 0.1],
            angle_rad: std::f64::consts::FRAC_PI_4,
        };
        assert_eq!(blocked_by(diamond), vec![(5, 4), (4, 5), (5, 5), (6, 5), (5, 6)]);
        let tri = Shape::Polygon(vec![
            Point2::new(0.0, 0.0),
            Point2::new(0.3, 0.0),
            Point2::new(0.0, 0.3),
        ]);
        // The hypotenuse x + y = 0.3 passes through cell corners, so (0,2), (1,1), (2,0) are in and (1,2) not.
        assert_eq!(
            blocked_by(tri),
            vec![(0, 0), (1, 0), (2, 0), (0, 1), (1, 1), (0, 2)]
        );
    }

    #[test]
    fn shapes_beyond_the_arena_are_clipped_and_partial_cells_blocked() {
        let s = scene(
            0.95,
            0.1,
            vec![Shape::Circle {
                center: Point2::new(-1.0, -1.0),
                radius_m: 0.5,
            }],
        );
        let g = rasterize(&s);
        assert_eq!((g.width(), g.height()), (10, 10));
        assert_eq!(g.blocked_count(), 19, "only the overhanging last row and column");
    }
}
