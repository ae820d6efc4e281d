//! The occupancy grid: a row-major raster of free, occupied and unknown cells with its placement in the
//! world frame. Cell (0, 0) is the lower-left cell; index = `y * width + x`.

use crate::geometry::Point2;

/// What a cell holds.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
#[repr(u8)]
pub enum CellState {
    /// Nothing there.
    Free = 0,
    /// An obstacle covers (part of) the cell.
    Occupied = 1,
    /// Not known (maps from other tools); the planner treats it as occupied.
    Unknown = 2,
}

/// A cell's column and row.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub struct Cell {
    /// Column, 0 at the left.
    pub x: usize,
    /// Row, 0 at the bottom.
    pub y: usize,
}

/// A 2D occupancy grid placed in the world frame.
#[derive(Debug, Clone, PartialEq)]
pub struct OccupancyGrid {
    width: usize,
    height: usize,
    resolution_m: f64,
    origin_m: Point2,
    cells: Vec<CellState>,
}

impl OccupancyGrid {
    /// A grid of `width` x `height` cells, all `fill`; cell (0, 0)'s lower-left corner is at `origin_m`.
    pub fn new(width: usize, height: usize, resolution_m: f64, origin_m: Point2, fill: CellState) -> Self {
        OccupancyGrid {
            width,
            height,
            resolution_m,
            origin_m,
            cells: vec![fill; width * height],
        }
    }

    /// A grid from row-major cells (row 0 at the bottom). `None` if `cells.len() != width * height`.
    pub fn from_cells(
        width: usize,
        height: usize,
        resolution_m: f64,
        origin_m: Point2,
        cells: Vec<CellState>,
    ) -> Option<Self> {
        (cells.len() == width * height).then_some(OccupancyGrid {
            width,
            height,
            resolution_m,
            origin_m,
            cells,
        })
    }

    /// Columns.
    pub fn width(&self) -> usize {
        self.width
    }
    /// Rows.
    pub fn height(&self) -> usize {
        self.height
    }
    /// Cell size, metres.
    pub fn resolution_m(&self) -> f64 {
        self.resolution_m
    }
    /// World position of the lower-left corner of cell (0, 0), metres.
    pub fn origin_m(&self) -> Point2 {
        self.origin_m
    }
    /// All cells, row-major from the bottom row.
    pub fn cells(&self) -> &[CellState] {
        &self.cells
    }
    /// The cell at `index`.
    pub fn state(&self, index: usize) -> CellState {
        self.cells[index]
    }
    /// Set the cell at `index`.
    pub fn set(&mut self, index: usize, state: CellState) {
        self.cells[index] = state;
    }
    /// Index of a cell.
    pub fn index(&self, cell: Cell) -> usize {
        cell.y * self.width + cell.x
    }
    /// Cell of an index.
    pub fn cell(&self, index: usize) -> Cell {
        Cell {
            x: index % self.width,
            y: index / self.width,
        }
    }
    /// The cell containing world point `p`, or `None` outside the grid.
    pub fn cell_at(&self, p: Point2) -> Option<Cell> {
        let fx = (p.x - self.origin_m.x) / self.resolution_m;
        let fy = (p.y - self.origin_m.y) / self.resolution_m;
        if !(fx >= 0.0 && fy >= 0.0) {
            return None;
        }
        // A point on the far edge belongs to the last cell.
        let (x, y) = (fx.floor() as usize, fy.floor() as usize);
        let x = if x == self.width && fx <= self.width as f64 {
            x - 1
        } else {
            x
        };
        let y = if y == self.height && fy <= self.height as f64 {
            y - 1
        } else {
            y
        };
        (x < self.width && y < self.height).then_some(Cell { x, y })
    }
    /// World position of a cell's centre.
    pub fn center_m(&self, cell: Cell) -> Point2 {
        Point2::new(
            self.origin_m.x + (cell.x as f64 + 0.5) * self.resolution_m,
            self.origin_m.y + (cell.y as f64 + 0.5) * self.resolution_m,
        )
    }
    /// Whether the cell at `index` is free.
    pub fn is_free(&self, index: usize) -> bool {
        self.cells[index] == CellState::Free
    }
    /// Number of cells that are not free.
    pub fn blocked_count(&self) -> usize {
        self.cells.iter().filter(|c| **c != CellState::Free).count()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn world_and_cells() {
        let g = OccupancyGrid::new(10, 5, 0.1, Point2::new(1.0, 2.0), CellState::Free);
        assert_eq!(g.cell_at(Point2::new(1.05, 2.05)), Some(Cell { x: 0, y: 0 }));
        assert_eq!(
            g.cell_at(Point2::new(2.0, 2.5)),
            Some(Cell { x: 9, y: 4 }),
            "far edge"
        );
        assert_eq!(g.cell_at(Point2::new(0.99, 2.5)), None);
        assert_eq!(g.cell_at(Point2::new(2.01, 2.5)), None);
        let c = g.center_m(Cell { x: 3, y: 2 });
        assert!((c.x - 1.35).abs() < 1e-12 && (c.y - 2.25).abs() < 1e-12);
        assert_eq!(g.cell(g.index(Cell { x: 7, y: 3 })), Cell { x: 7, y: 3 });
    }
}
