//! The named limits on what an input may ask for, and their defaults, in one place (`docs/limits.md`
//! lists them all). Each is checked before the work it bounds starts, and its error names it.
//!
//! The scenario format takes them through [`crate::scenario::ParseOptions`]; the Moving AI reader takes
//! the grid and file-size limits as arguments.

/// Largest grid, in cells (columns x rows after rounding each side up), a scenario or map may build:
/// a 50 m square arena at 1 cm. One byte per cell in the occupancy grid, and about 40 more in the
/// distance field and the search.
pub const MAX_GRID_CELLS: usize = 25_000_000;

/// Largest scenario file, in bytes (YAML is parsed into memory whole, about 100 bytes per node).
pub const MAX_SCENARIO_BYTES: u64 = 4 << 20;

/// Largest Moving AI `.map` or `.scen` file, in bytes: a map of [`MAX_GRID_CELLS`] with its line ends
/// fits.
pub const MAX_MOVINGAI_BYTES: u64 = 32 << 20;

/// Deepest nesting of YAML collections (maps and lists) in a scenario; the format itself needs 6.
pub const MAX_YAML_DEPTH: usize = 32;

/// Most YAML nodes (scalars, maps, lists, aliases) in a scenario.
pub const MAX_YAML_NODES: usize = 200_000;

/// Most obstacles in a scenario.
pub const MAX_OBSTACLES: usize = 1_000;

/// Most vertices of one polygon obstacle (rasterizing and collision checks cost time in proportion).
pub const MAX_POLYGON_VERTICES: usize = 1_000;

/// Largest safety buffer a scenario may list, in cells beyond the footprint.
pub const MAX_BUFFER_CELLS: u32 = 1_000;

/// Most distinct `keepout_m` values in a scenario (the planner keeps a distance field per value).
pub const MAX_KEEPOUTS: usize = 8;

/// A grid's cell count, or why it may not be built: the sides are counted as built (each rounded up to
/// a whole cell) and multiplied without overflow.
pub fn grid_cells(cols: usize, rows: usize, max_cells: usize) -> Result<usize, GridTooLarge> {
    match cols.checked_mul(rows) {
        Some(cells) if cells <= max_cells => Ok(cells),
        cells => Err(GridTooLarge {
            cols,
            rows,
            cells: cells.unwrap_or(usize::MAX),
            limit: max_cells,
        }),
    }
}

/// A grid larger than the grid limit ([`MAX_GRID_CELLS`] by default).
#[derive(Debug, Clone, Copy, PartialEq, Eq, thiserror::Error)]
#[error(
    "a {cols} x {rows} grid ({cells} cells) exceeds the grid limit of {limit} cells (max_grid_cells); use a coarser resolution"
)]
pub struct GridTooLarge {
    /// Columns.
    pub cols: usize,
    /// Rows.
    pub rows: usize,
    /// Cells (saturated at `usize::MAX`).
    pub cells: usize,
    /// The limit in force.
    pub limit: usize,
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn counts_without_overflow() {
        assert_eq!(grid_cells(5_000, 5_000, MAX_GRID_CELLS), Ok(25_000_000));
        let e = grid_cells(usize::MAX, 2, MAX_GRID_CELLS).unwrap_err();
        assert_eq!(e.cells, usize::MAX);
        assert!(grid_cells(5_001, 5_000, MAX_GRID_CELLS).is_err());
    }
}
